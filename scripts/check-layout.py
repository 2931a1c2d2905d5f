#!/usr/bin/env python3
"""Checks the layout rules of docs/architecture.md on src/, drivers/ and cli/:
  1. no include from src/ into drivers/ (the engine never sees the drivers);
  2. no include cycle between folders (a folder is the directory a file is in);
  3. no file over 600 lines, no function over 100 lines (--sizes; a brace-matching scan),
     apart from the files of SIZE_EXEMPT.
Prints every violation and exits 1 if there is one. Usage: scripts/check-layout.py [--sizes]"""
import os, re, sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..'))
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)
MAX_FILE_LINES, MAX_FUNCTION_LINES = 600, 100
# Temporary: files over the size rules that another engineer is splitting right now. Each entry
# says who and why; remove it when that work lands (the check then holds for the file again).
SIZE_EXEMPT = {
    # The forest file reader/writer: its split along the file's sections (HEAD, NAME, NODE,
    # CHNS, STAT, SUBP, YIDX) is the vector work's (issue 15 leaves src/forest/file/ to it).
    'src/forest/file/forest_file.cpp',
}


def sources(top):
    for d, _, names in os.walk(os.path.join(ROOT, top)):
        for n in sorted(names):
            if n.endswith(('.cpp', '.hpp')) and not n.endswith('_test.cpp'):
                yield os.path.relpath(os.path.join(d, n), ROOT)


def resolve(path, inc):
    """The repository path an include names: beside the file, then under src/, then drivers/."""
    for base in (os.path.dirname(path), 'src', 'drivers', '.'):
        cand = os.path.normpath(os.path.join(base, inc))
        if os.path.isfile(os.path.join(ROOT, cand)):
            return cand
    return None


def folder_graph(files):
    errors, edges = [], {}
    for f in files:
        text = open(os.path.join(ROOT, f)).read()
        for inc in INCLUDE.findall(text):
            target = resolve(f, inc)
            if target is None:
                errors.append(f'{f}: include "{inc}" names no file of the project')
                continue
            if f.startswith('src/') and target.startswith('drivers/'):
                errors.append(f'{f}: the engine includes a driver header "{inc}"')
            a, b = os.path.dirname(f), os.path.dirname(target)
            if a != b:
                edges.setdefault(a, {}).setdefault(b, (f, inc))
    return errors, edges


def cycles(edges):
    """Strongly connected components of more than one folder (Tarjan)."""
    index, low, stack, on, out, counter = {}, {}, [], set(), [], [0]
    def visit(v):
        index[v] = low[v] = counter[0]; counter[0] += 1
        stack.append(v); on.add(v)
        for w in edges.get(v, {}):
            if w not in index:
                visit(w); low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop(); on.discard(w); comp.append(w)
                if w == v: break
            if len(comp) > 1: out.append(sorted(comp))
    for v in sorted(edges):
        if v not in index: visit(v)
    return out


def strip(text):
    """Source without comments, strings and character literals (newlines kept)."""
    text = re.sub(r'//[^\n]*', '', text)
    text = re.sub(r'/\*.*?\*/', lambda m: '\n' * m.group(0).count('\n'), text, flags=re.S)
    text = re.sub(r'R"(\w*)\(.*?\)\1"', lambda m: '""' + '\n' * m.group(0).count('\n'), text, flags=re.S)
    text = re.sub(r'"(\\.|[^"\\\n])*"', '""', text)
    return re.sub(r"'(\\.|[^'\\\n])+'", "''", text)


NOT_FUNCTION = re.compile(r'^\s*(namespace|class|struct|union|enum|extern|if|for|while|switch|do|else|try|catch)\b')


def long_functions(path):
    text = strip(open(os.path.join(ROOT, path)).read())
    found, stack, header_start = [], [], 0
    for i, ch in enumerate(text):
        if ch in ';}':
            if ch == '}' and stack:
                kind, start, name = stack.pop()
                lines = text.count('\n', start, i) + 1
                if kind == 'function' and lines > MAX_FUNCTION_LINES:
                    found.append((text.count('\n', 0, start) + 1, lines, name))
            header_start = i + 1
        elif ch == '{':
            header = ' '.join(text[header_start:i].split())
            inside_function = any(k == 'function' or k == 'block' for k, _, _ in stack)
            if inside_function:
                kind = 'block'
            elif '(' in header and not NOT_FUNCTION.match(header) and not header.rstrip().endswith('='):
                kind = 'function'
            else:
                kind = 'scope'
            stack.append((kind, i, header[:80]))
            header_start = i + 1
    return found


def main():
    files = list(sources('src')) + list(sources('drivers')) + list(sources('cli'))
    errors, edges = folder_graph(files)
    for comp in cycles(edges):
        detail = '; '.join(f'{a} -> {b} ({edges[a][b][0]} includes "{edges[a][b][1]}")'
                           for a in comp for b in edges.get(a, {}) if b in comp)
        errors.append('include cycle between folders ' + ', '.join(comp) + ': ' + detail)
    if '--sizes' in sys.argv:
        for f in files:
            if f in SIZE_EXEMPT:
                continue
            n = open(os.path.join(ROOT, f)).read().count('\n')
            if n > MAX_FILE_LINES:
                errors.append(f'{f}: {n} lines (at most {MAX_FILE_LINES})')
            for line, lines, name in long_functions(f):
                errors.append(f'{f}:{line}: function of {lines} lines (at most {MAX_FUNCTION_LINES}): {name}')
    for e in errors:
        print(e)
    print(f'check-layout: {len(files)} files, {sum(len(v) for v in edges.values())} folder edges, '
          f'{len(errors)} problems')
    return 1 if errors else 0


if __name__ == '__main__':
    sys.exit(main())
