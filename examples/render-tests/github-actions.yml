# An example GitHub Actions workflow (copy it to .github/workflows/ in your repository): the
# suite rendered in four shards on four runners, then one JUnit file and one HTML report merged
# from their results. Each step that runs something calls ci.sh, so the same commands run on your
# machine: `ci.sh shard 1 2 out; ci.sh shard 2 2 out; ci.sh merge out` (Obscura's own test
# Package.CiExampleRunsTheWorkflowsCommands runs them from this file).
#
# The jobs run in the image the Dockerfile of Obscura's sources builds (obscura-render and
# lavapipe on Debian 12): build it once and push it to your registry, e.g.
#   docker build -t ghcr.io/YOUR-ORG/obscura:0.1 . && docker push ghcr.io/YOUR-ORG/obscura:0.1
# Shards are chosen by a stable hash of each scene's name, so adding a scene moves only that scene.
name: render-tests
on: [push, pull_request]

jobs:
  render:
    runs-on: ubuntu-latest
    container: ghcr.io/YOUR-ORG/obscura:0.1
    strategy:
      fail-fast: false # every shard reports, whatever another finds
      matrix:
        shard: [1, 2, 3, 4]
    steps:
      - uses: actions/checkout@v4
      - name: Render shard ${{ matrix.shard }} of ${{ strategy.job-total }}
        run: examples/render-tests/ci.sh shard ${{ matrix.shard }} ${{ strategy.job-total }} out
      - uses: actions/upload-artifact@v4
        if: always() # the images of a failing shard are what the report shows
        with:
          name: render-shard-${{ matrix.shard }}
          path: out/

  report:
    needs: render
    if: always() # merge whether or not a shard failed
    runs-on: ubuntu-latest
    container: ghcr.io/YOUR-ORG/obscura:0.1
    steps:
      - uses: actions/checkout@v4
      - uses: actions/download-artifact@v4
        with:
          pattern: render-shard-*
          path: out/
          merge-multiple: true # out/shard-1/, out/shard-2/, ...
      - name: Merge the shards' reports
        run: examples/render-tests/ci.sh merge out
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: render-report # open index.html
          path: out/report/
