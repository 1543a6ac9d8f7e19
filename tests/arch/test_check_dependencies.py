#!/usr/bin/env python3
"""scripts/check-dependencies.py on small trees made here: an allowed include passes; a crossing,
a forbidden external header, an include that climbs out, a file of no module and a table naming an
unknown module each fail with a line that says where and why. Then the repository itself passes."""
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, '..', '..', 'scripts', 'check-dependencies.py')
TABLE = """# Architecture
## Modules
| folder | library | may use | external |
| --- | --- | --- | --- |
| `core/` | core | — | C++ only |
| `sim/` | sim | core | C++ only |
| `ui/` | ui | core, sim | Qt Core, Qt Widgets |
"""


def run(files, table=TABLE):
    with tempfile.TemporaryDirectory() as root:
        with open(os.path.join(root, 'ARCHITECTURE.md'), 'w') as f:
            f.write(table)
        for path, text in files.items():
            os.makedirs(os.path.join(root, os.path.dirname(path)), exist_ok=True)
            with open(os.path.join(root, path), 'w') as f:
                f.write(text)
        p = subprocess.run([sys.executable, SCRIPT, '--root', root], capture_output=True, text=True)
        return p.returncode, p.stdout + p.stderr


failures = []
checks = 0


def expect(name, files, rc, *needles, table=TABLE):
    global checks
    checks += 1
    got_rc, out = run(files, table)
    missing = [n for n in needles if n not in out]
    if got_rc != rc or missing:
        failures.append(f'{name}: rc {got_rc} (wanted {rc}), missing {missing} in:\n{out}')


base = {'core/Volume.h': '#pragma once\n#include <vector>\n', 'sim/Drill.h': '#include "core/Volume.h"\n'}
expect('allowed', base, 0)
expect('crossing', {**base, 'core/Bad.cpp': '#include "sim/Drill.h"\n'}, 1,
       'core/Bad.cpp:1: core/ may not include sim/')
expect('not transitive', {**base, 'ui/W.h': '#include "sim/Drill.h"\n', 'sim/X.cpp': '#include "ui/W.h"\n'}, 1,
       'sim/X.cpp:1: sim/ may not include ui/')
expect('same folder by name', {**base, 'sim/Drill.cpp': '#include "Drill.h"\n'}, 0)
expect('relative into another module', {**base, 'core/R.cpp': '#include "../sim/Drill.h"\n'}, 1, 'climbs out')
expect('a subfolder module by a relative path', {**base, 'sim/streams/P.h': 'int p;\n', 'sim/D.cpp': '#include "streams/P.h"\n'}, 1,
       'include it by its path in the repository ("sim/streams/P.h")',
       table=TABLE + '| `sim/streams/` | streams | core | C++ only |\n'.replace('| --- |', ''))
expect('unresolved', {**base, 'sim/U.cpp': '#include "sim/Nothing.h"\n'}, 1, 'names no file')
expect('vtk outside its layer', {**base, 'sim/V.cpp': '#include <vtkRenderer.h>\n'}, 1,
       'sim/ may not include VTK')
expect('module of no row', {**base, 'extra/E.cpp': 'int x;\n'}, 1, 'in no module')
expect('tests use anything', {**base, 'tests/T.cpp': '#include "sim/Drill.h"\n#include <vtkRenderer.h>\n'}, 0)
expect('table names an unknown module', base, 2, 'not a module of the table',
       table=TABLE.replace('| core, sim |', '| core, sim, gui |'))
qt_gui = '/usr/include/x86_64-linux-gnu/qt6/QtGui/QImage'
if os.path.exists(qt_gui):  # the Qt module of a header comes from where Qt installs it
    expect('qt gui below widgets', {**base, 'core/Q.cpp': '#include <QImage>\n'}, 1, 'core/ may not include Qt Gui')
    expect('qt allowed', {**base, 'ui/Q.cpp': '#include <QWidget>\n#include <QString>\n'}, 0)

checks += 1
if subprocess.run([sys.executable, SCRIPT], capture_output=True, text=True).returncode != 0:
    failures.append('the repository itself crosses its table: run scripts/check-dependencies.py')

for f in failures:
    print('FAIL', f)
print(f'{checks - len(failures)} passed, {len(failures)} failed')
sys.exit(1 if failures else 0)
