# A project of your own with render tests, through the installed Obscura (docs/render-tests.md):
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/usr/local   # where Obscura was installed
#   ctest --test-dir build -j4                           # every scene of suite/, four at a time
#   ctest --test-dir build -L texgen                     # the scenes the manifest labels texgen
# No compiler is needed: the tests run the installed obscura-render.
cmake_minimum_required(VERSION 3.25)
project(RenderTestsExample LANGUAGES NONE)
enable_testing()
find_package(Obscura 0.1 REQUIRED)
obscura_add_render_tests(SUITE suite)
