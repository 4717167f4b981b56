"""docs/tutorial.md shows the commands that made its pictures: every obscura-scene and
obscura-render command in it is a command of tools/dev/make-tutorial.sh, in the same order, and
every picture it shows is one the script writes and is committed in docs/tutorial/.
Usage: python3 check_tutorial.py SOURCE_DIR"""
import os
import re
import sys

root = sys.argv[1]
doc = open(os.path.join(root, 'docs/tutorial.md')).read()
script = open(os.path.join(root, 'tools/dev/make-tutorial.sh')).read()
shown = [line.strip() for line in re.findall(r'^(build/bin/obscura-(?:scene|render) .*)$', doc, re.M)
         if 'tutorial/x.gltf' not in line]  # the bad-arguments example writes nothing
run = [line.strip() for line in re.findall(r'^(build/bin/obscura-(?:scene|render) .*)$', script, re.M)]
problems = []
if shown != run:
    for i, (a, b) in enumerate(zip(shown, run)):
        if a != b:
            problems.append(f'command {i + 1} differs:\n  tutorial: {a}\n  script:   {b}')
            break
    if len(shown) != len(run):
        problems.append(f'the tutorial shows {len(shown)} commands, the script runs {len(run)}')
for picture in re.findall(r'!\[[^\]]*\]\((tutorial/[^)]+\.png)\)', doc):
    if not any(f'-o {picture}' in c for c in run):
        problems.append(f'{picture}: no command of the script writes it')
    if not os.path.exists(os.path.join(root, 'docs', picture)):
        problems.append(f'docs/{picture} is not committed (bash tools/dev/make-tutorial.sh)')
if not shown:
    problems.append('no command found in docs/tutorial.md')
print('\n'.join(problems) if problems else f'{len(shown)} commands, all run by tools/dev/make-tutorial.sh')
sys.exit(1 if problems else 0)
