#!/usr/bin/env python3
"""Writes the fenced code blocks of one language from a Markdown file into
one source file, so that the examples users copy from README.md are built
and run by the tests.

    readme_code.py README.md c OUT.c
"""
import sys

src, lang, out = sys.argv[1:4]
blocks, cur = [], None
with open(src, encoding='utf-8') as f:
    for line in f:
        if cur is None and line.strip() == '```' + lang:
            cur = []
        elif cur is not None and line.strip() == '```':
            blocks.append(''.join(cur))
            cur = None
        elif cur is not None:
            cur.append(line)
if not blocks:
    sys.exit(f'{src}: no ```{lang} block')
with open(out, 'w', encoding='utf-8') as f:
    f.write(f'/* Generated from {src} by readme_code.py: do not edit. */\n')
    f.write('\n'.join(blocks))
