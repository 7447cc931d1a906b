#!/usr/bin/env python3
"""The include structure of lib/ and opencl/ stays layered:
  1. no cycle among the project's own #include "..." edges;
  2. the kernel headers (eval_kernels.h and what it includes: the text the
     OpenCL program is made of) include only kernel headers, all at their
     top (before any code), and each compiles alone as C99, so none relies
     on what its includer defined.

    include_check.py SOURCE_ROOT CC [CC args...]
"""
import os
import re
import subprocess
import sys
import tempfile

root = os.path.abspath(sys.argv[1])
cc = sys.argv[2:]
dirs = [os.path.join(root, d) for d in ('lib', 'opencl')]
search = [os.path.join(root, 'lib'), os.path.join(root, 'include')]
inc_re = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
failures = []


def resolve(path, name):
    for d in [os.path.dirname(path)] + search:
        p = os.path.normpath(os.path.join(d, name))
        if os.path.isfile(p):
            return p
    return None  # generated (ccs_config.h, ...) or outside the project


files = [os.path.join(d, f) for d in dirs for f in sorted(os.listdir(d)) if f.endswith(('.c', '.h', '.cl'))]
graph = {}
for f in files:
    with open(f, encoding='utf-8') as fh:
        graph[f] = [r for r in (resolve(f, m.group(1)) for m in map(inc_re.match, fh) if m) if r]
for f in list(graph):
    for g in graph[f]:
        if g not in graph:
            with open(g, encoding='utf-8') as fh:
                graph[g] = [r for r in (resolve(g, m.group(1)) for m in map(inc_re.match, fh) if m) if r]

# 1. cycles (depth-first search with colours)
colour, stack = {}, []


def visit(f):
    colour[f] = 1
    stack.append(f)
    for g in graph.get(f, []):
        if colour.get(g) == 1:
            cyc = stack[stack.index(g):] + [g]
            failures.append('include cycle: ' + ' -> '.join(os.path.relpath(x, root) for x in cyc))
        elif not colour.get(g):
            visit(g)
    stack.pop()
    colour[f] = 2


for f in sorted(graph):
    if not colour.get(f):
        visit(f)

# 2. the kernel headers
kernel, todo = set(), [os.path.join(root, 'lib', 'eval_kernels.h')]
while todo:
    f = todo.pop()
    if f not in kernel:
        kernel.add(f)
        todo += graph.get(f, [])
for f in sorted(kernel):
    rel = os.path.relpath(f, root)
    for g in graph.get(f, []):
        if g not in kernel:
            failures.append(f'{rel} includes {os.path.relpath(g, root)}, not a kernel header')
    code_seen = False
    in_comment = False
    with open(f, encoding='utf-8') as fh:
        for n, line in enumerate(fh, 1):
            s = line.strip()
            if in_comment:
                if '*/' in s:
                    in_comment = False
                continue
            if s.startswith('/*'):
                in_comment = '*/' not in s
                continue
            if not s or s.startswith('//'):
                continue
            if inc_re.match(line):
                if code_seen:
                    failures.append(f'{rel}:{n}: #include after code')
            elif not s.startswith('#'):
                code_seen = True
    with tempfile.TemporaryDirectory() as tmp:
        src = os.path.join(tmp, 'alone.c')
        with open(src, 'w') as fh:
            fh.write(f'#include "{f}"\nint ccs_include_check_dummy;\n')
        r = subprocess.run(cc + ['-std=c99', '-Wall', '-Werror', '-fsyntax-only', src], capture_output=True, text=True)
        if r.returncode:
            failures.append(f'{rel} does not compile alone:\n{r.stderr[:2000]}')

for x in failures:
    print('FAIL', x)
print(f'{len(graph)} files, {sum(map(len, graph.values()))} includes, kernel headers: '
      + ', '.join(sorted(os.path.basename(k) for k in kernel)))
sys.exit(1 if failures else 0)
