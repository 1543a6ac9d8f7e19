#!/usr/bin/env python3
"""Checks every #include of the sources against the dependency table in ARCHITECTURE.md.

The table is the one in ARCHITECTURE.md ("## Modules"), so the document and the check cannot
disagree. Each row names a module's folder, the modules it may include (directly; a module may
always include itself) and the external libraries among Qt's modules and VTK it may include.
A source belongs to the module with the longest folder that contains it; tests/ and bench/ may
include anything. Quoted includes are resolved as the compiler does (the including file's folder
first, then the repository root that each module's include root mirrors) and must resolve; angle
includes of Qt headers are classified by the Qt module folder they live in, vtk*.h as VTK.

  scripts/check-dependencies.py [--root DIR] [--edges]

Exit status 0 when every include is allowed, 1 with one line per crossing otherwise, 2 when the
table cannot be read.
"""
import argparse
import glob
import os
import re
import subprocess
import sys

SOURCE_ENDINGS = ('.h', '.hpp', '.cpp', '.cc')
FREE_FOLDERS = ('tests', 'bench')       # fronts of their own: they may use any module
EXTRA_INCLUDE_ROOTS = ('tests',)  # the include path the test targets add
QUOTED = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
ANGLED = re.compile(r'^\s*#\s*include\s+<([^>]+)>')
CHECKED_EXTERNALS = {'Qt Core', 'Qt Gui', 'Qt Widgets', 'Qt OpenGL', 'Qt OpenGLWidgets',
                     'Qt Network', 'Qt Multimedia', 'Qt Charts', 'Qt Test', 'Qt Sql', 'VTK'}


def table_error(message):
    print(message, file=sys.stderr)
    sys.exit(2)


def read_table(path):
    """{folder: (allowed folders, allowed externals)} from ARCHITECTURE.md's module table."""
    rows = {}
    in_section = False
    with open(path, encoding='utf-8') as f:
        for line in f:
            if line.startswith('## '):
                in_section = line.strip() == '## Modules'
                continue
            if not in_section or not line.startswith('|'):
                continue
            cells = [c.strip() for c in line.strip().strip('|').split('|')]
            if len(cells) < 4 or not cells[0].startswith('`'):
                continue  # the header row and its rule
            folder = cells[0].strip('`').rstrip('/')
            uses = {u.strip().strip('`').rstrip('/') for u in cells[2].split(',')} - {'', '-', '—'}
            externals = {e.strip() for e in cells[3].split(',')} - {'', '-', '—'}
            unknown = externals - CHECKED_EXTERNALS - {'C++ only'}
            if unknown:
                table_error(f'{path}: module {folder}: unknown external(s) {sorted(unknown)}; '
                         f'use {sorted(CHECKED_EXTERNALS)}')
            rows[folder] = (uses, externals)
    if not rows:
        table_error(f'{path}: no "## Modules" table found (rows start with | `folder/` |)')
    for folder, (uses, _) in rows.items():
        for u in uses - set(rows):
            table_error(f'{path}: module {folder} may use "{u}", which is not a module of the table')
    return rows


def module_of(path, folders):
    best = None
    for folder in folders:
        if path == folder or path.startswith(folder + '/'):
            if best is None or len(folder) > len(best):
                best = folder
    return best


def qt_header_modules():
    """{header name: 'Qt Gui', ...} from the installed Qt 6 include folders."""
    found = {}
    for qt_root in glob.glob('/usr/include/*/qt6') + glob.glob('/usr/include/qt6'):
        for module_dir in glob.glob(os.path.join(qt_root, 'Qt*')):
            name = os.path.basename(module_dir)
            label = 'Qt ' + name[2:]
            for header in os.listdir(module_dir):
                found.setdefault(header, label)
                found.setdefault(name + '/' + header, label)
    return found


def external_of(header, qt_headers):
    if header.startswith('vtk'):
        return 'VTK'
    if header in qt_headers:
        return qt_headers[header]
    if re.match(r'Q[A-Z]\w*$', header) or header.startswith('Qt'):
        return 'Qt ?'  # a Qt header that is not installed here: reported, never let through
    return None


def sources(root):
    try:
        # Tracked and new files alike (not the ignored build folders); a file moved but not yet
        # committed is listed where it is now.
        out = subprocess.run(['git', 'ls-files', '--cached', '--others', '--exclude-standard'],
                             cwd=root, capture_output=True, text=True, check=True).stdout
        files = [f for f in set(out.split()) if os.path.isfile(os.path.join(root, f))]
    except (OSError, subprocess.CalledProcessError):
        files = [os.path.relpath(os.path.join(d, f), root) for d, _, fs in os.walk(root) for f in fs]
    return sorted(f for f in files if f.endswith(SOURCE_ENDINGS) and not f.startswith('build'))


def resolve(root, path, include):
    """(repository path, whether it was found beside the including file) or (None, False)."""
    here = os.path.dirname(path)
    for base in (here, '') + EXTRA_INCLUDE_ROOTS:
        candidate = os.path.normpath(os.path.join(base, include))
        if os.path.isfile(os.path.join(root, candidate)):
            return candidate, base == here and here != ''
    return None, False


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--root', default=os.path.join(os.path.dirname(os.path.abspath(__file__)), '..'))
    parser.add_argument('--edges', action='store_true', help='print the module edges the sources use')
    args = parser.parse_args()
    root = os.path.abspath(args.root)
    table = read_table(os.path.join(root, 'ARCHITECTURE.md'))
    qt_headers = qt_header_modules()
    problems = []
    edges = set()
    for path in sources(root):
        own = module_of(path, table)
        free = path.split('/')[0] in FREE_FOLDERS
        if own is None and not free:
            problems.append(f'{path}: in no module of ARCHITECTURE.md\'s table (add its folder)')
            continue
        with open(os.path.join(root, path), encoding='utf-8', errors='replace') as f:
            lines = f.read().split('\n')
        for number, line in enumerate(lines, 1):
            where = f'{path}:{number}'
            m = QUOTED.match(line)
            if m:
                include = m.group(1)
                if include.endswith('.moc') or include.startswith('moc_') or include.endswith('ShaderSources.h'):
                    continue  # generated at build time
                if '..' in include.split('/'):
                    if not free:
                        problems.append(f'{where}: "{include}" climbs out of its folder; include it by its path in the repository')
                    continue
                target, beside = resolve(root, path, include)
                if target is None:
                    problems.append(f'{where}: "{include}" names no file of the repository')
                    continue
                used = module_of(target, table)
                if free or used is None or used == own:
                    continue
                edges.add((own, used))
                if beside and include != target:
                    # Found only from the including file's folder: through a module's include
                    # root (a header included elsewhere) the same line would not resolve.
                    problems.append(f'{where}: "{include}" is in {used}/: include it by its path in the repository ("{target}")')
                if used not in table[own][0]:
                    problems.append(f'{where}: {own}/ may not include {used}/ ("{include}"); '
                                    f'{own}/ may use: {", ".join(sorted(table[own][0])) or "nothing"}')
                continue
            m = ANGLED.match(line)
            if m and not free:
                external = external_of(m.group(1), qt_headers)
                if external and external not in table[own][1]:
                    problems.append(f'{where}: {own}/ may not include {external} (<{m.group(1)}>); '
                                    f'{own}/ may use: {", ".join(sorted(table[own][1])) or "C++ only"}')
    if args.edges:
        for a, b in sorted(edges):
            print(f'{a} -> {b}')
    for p in problems:
        print(p)
    if problems:
        print(f'{len(problems)} include(s) cross the dependency table in ARCHITECTURE.md: '
              'fix the include, or change the table (and the CMake links) on purpose.')
        return 1
    return 0


if __name__ == '__main__':
    sys.exit(main())
