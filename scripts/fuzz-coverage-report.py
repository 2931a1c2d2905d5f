#!/usr/bin/env python3
"""Summarises an `llvm-cov export` JSON (scripts/fuzz-coverage.sh) as Markdown: per source file
the lines covered, then per function its runs, its libFuzzer edges covered (from a
-print_coverage=1 log of the same corpus, when given) and the lines that never ran, functions
never reached marked. Usage: fuzz-coverage-report.py EXPORT.json ROOT/ FILE_REGEX [PRINT_COVERAGE.log]"""
import json, os, re, subprocess, sys


def demangle(names):
    out = subprocess.run(['c++filt'], input='\n'.join(names), capture_output=True, text=True).stdout
    return out.splitlines()


def short(name):
    """The demangled name without namespaces and parameter lists (lambdas keep their parent)."""
    name = re.sub(r'\bcatoptric::(\w+::)*?(?=\w+(::|\())', '', name)
    name = name.replace('(anonymous namespace)::', '')
    depth, out = 0, ''
    for c in name:  # drop every parenthesised parameter list
        if c == '(':
            depth += 1
            if depth == 1:
                out += '()'
        elif c == ')':
            depth -= 1
        elif depth == 0:
            out += c
    return re.sub(r'\s*const$', '', out).replace('()::', '::')


def ranges(lines):
    lines, out = sorted(lines), []
    for n in lines:
        if out and n <= out[-1][1] + 1:
            out[-1][1] = max(out[-1][1], n)
        else:
            out.append([n, n])
    return ', '.join(f'{a}' if a == b else f'{a}-{b}' for a, b in out)


def lines_never_run(segments):
    """Lines holding code that never ran: llvm-cov's line rule (a line is mapped when a region
    starts on it or one spans it), plus lines where some region starting on them has count 0
    (an error branch on the line of its test)."""
    out, wrapped, k = set(), None, 0
    last = max((s[0] for s in segments), default=0)
    for line in range(1, last + 1):
        on_line = []
        while k < len(segments) and segments[k][0] == line:
            on_line.append(segments[k])
            k += 1
        starts = [s for s in on_line if s[3] and s[4] and not s[5]]
        mapped = starts or (wrapped is not None and wrapped[3])
        count = max([wrapped[2] if wrapped is not None and wrapped[3] else 0] + [s[2] for s in starts])
        if mapped and (count == 0 or any(s[2] == 0 for s in starts)):
            out.add(line)
        if on_line:
            wrapped = on_line[-1]
    return out


def fuzzer_edges(log, root):
    """(file, short name) -> [covered, total] edges from libFuzzer's -print_coverage=1 output."""
    out = {}
    pat = re.compile(r'^(?:UN)?COVERED_FUNC: hits: \d+ edges: (\d+)/(\d+) (.*) (\S+):\d+$')
    for line in open(log, errors='replace'):
        m = pat.match(line.strip())
        if not m:
            continue
        path = os.path.normpath(m.group(4))
        e = out.setdefault((path, short(m.group(3))), [0, 0])
        e[0] += int(m.group(1))
        e[1] += int(m.group(2))
    return out


def edges_by_area(edges, root):
    """Covered / instrumented edges per folder of the project (system headers together)."""
    areas = {}
    for (path, _), (c, t) in edges.items():
        rel = path[len(root):] if path.startswith(root) else '(system and library headers)'
        area = os.path.dirname(rel) or rel
        a = areas.setdefault(area, [0, 0])
        a[0] += c
        a[1] += t
    print('| code | edges covered |\n| --- | --- |')
    for area, (c, t) in sorted(areas.items(), key=lambda kv: -kv[1][1]):
        print(f'| {area} | {c}/{t} |')
    c, t = sum(a[0] for a in areas.values()), sum(a[1] for a in areas.values())
    print(f'| all | {c}/{t} |\n')


def main():
    data = json.load(open(sys.argv[1]))['data'][0]
    root, pattern = sys.argv[2], re.compile(sys.argv[3])
    edges = fuzzer_edges(sys.argv[4], root) if len(sys.argv) > 4 else {}
    rel = lambda f: f[len(root):] if f.startswith(root) else f
    if edges:
        edges_by_area(edges, root)
    files = sorted((f for f in data['files'] if pattern.search(rel(f['filename']))), key=lambda f: f['filename'])
    print('| file | lines covered | functions reached |\n| --- | --- | --- |')
    never = {}
    for f in files:
        l, fn = f['summary']['lines'], f['summary']['functions']
        never[f['filename']] = lines_never_run(f['segments'])
        print(f"| {rel(f['filename'])} | {l['covered']}/{l['count']} ({l['percent']:.0f} %) "
              f"| {fn['covered']}/{fn['count']} |")
    funcs = [g for g in data['functions'] if g['filenames'][0] in never]
    merged = {}
    for g, name in zip(funcs, demangle([g['name'].split(':')[-1] for g in funcs])):
        key = (g['filenames'][0], short(name))
        m = merged.setdefault(key, {'count': 0, 'first': 1 << 30, 'last': 0})
        m['count'] += g['count']
        for r in g['regions']:
            if r[5] == 0 and r[7] == 0:  # code regions in the function's own file
                m['first'], m['last'] = min(m['first'], r[0]), max(m['last'], r[2])
    print('\n| file | function (line) | runs | edges | lines with code never run |\n| --- | --- | --- | --- | --- |')
    for (path, name), m in sorted(merged.items(), key=lambda kv: (kv[0][0], kv[1]['first'])):
        # A function's lines, less those of the functions (lambdas) inside it, listed on their own.
        own = set(range(m['first'], m['last'] + 1))
        for (p2, n2), m2 in merged.items():
            if p2 == path and n2 != name and m['first'] < m2['first'] and m2['last'] <= m['last']:
                own -= set(range(m2['first'], m2['last'] + 1))
        lines = ranges(never[path] & own) if m['count'] else 'NOT REACHED'
        e = edges.get((os.path.normpath(path), name))
        e = f'{e[0]}/{e[1]}' if e else ''
        print(f"| {rel(path).split('/')[-1]} | {name} ({m['first']}) | {m['count']} | {e} | {lines} |")


main()
