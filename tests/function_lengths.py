#!/usr/bin/env python3
"""Lists the C++ functions longer than a limit, longest first.

Usage: python3 tests/function_lengths.py [--over N] PATH...   (default N: 80; folders are searched
for .cpp and .h). A row: `LINES file:first-last name`.

Written because Debian's pmccabe reads nothing inside a C++17 nested namespace
(`namespace fa::render {`), which holds most of engine/: it saw no function there at all. This is a
brace-counting reading, not a compiler's: comments, strings, character literals and preprocessor
lines are blanked first, then a block whose opening brace follows a closing parenthesis (with
const, noexcept, override, a trailing return type or a constructor's initialiser list between) at
namespace or class level is a function; a lambda inside a function counts as part of it. A
function's lines run from the first line of its declaration to its closing brace, as pmccabe counts
them.
"""
import os
import re
import sys

_TOKEN = re.compile(r'//[^\n]*|/\*.*?\*/|R"([^(\s]*)\(.*?\)\1"|"(?:\\.|[^"\\\n])*"|\'(?:\\.|[^\'\\\n])*\'',
                    re.S)


def _blank(match):
    text = match.group(0)
    if text.startswith('"') or text.startswith("'") or text.startswith('R"'):
        return text[0] + re.sub(r'[^\n]', ' ', text[1:-1]) + text[-1]
    return re.sub(r'[^\n]', ' ', text)


def strip(source):
    """The source with comments, literals and preprocessor lines blanked, line breaks kept."""
    code = _TOKEN.sub(_blank, source)
    lines = code.split('\n')
    continued = False
    for i, line in enumerate(lines):
        if continued or line.lstrip().startswith('#'):
            continued = line.rstrip().endswith('\\')
            lines[i] = ''
    return '\n'.join(lines)


# What may stand between a function's parameter list and its body.
_TAIL = re.compile(r'\)\s*(?:const|noexcept(?:\([^()]*\))?|override|final|mutable|&&?|->[^;{}]*|\s)*'
                   r'(?::[^;{}]*)?$', re.S)
_SCOPE = re.compile(r'\b(?:namespace|class|struct|union|enum)\b[^;{}()]*$|extern\s+"\s*"\s*$', re.S)
_CONTROL = re.compile(r'\b(?:if|for|while|switch|catch)\s*\(')


def _name(head):
    """The name before the parameter list: the first ( outside template brackets."""
    angle = 0
    for k, ch in enumerate(head):
        angle += {'<': 1, '>': -1}.get(ch, 0)
        if ch == '(' and angle <= 0:
            words = re.findall(r'[~\w:]+(?:operator\s*\S+?)?', head[:k])
            return words[-1] if words else '?'
    return '?'


def functions(path):
    """(first line, last line, name) of each function defined in the file."""
    with open(path, encoding='utf-8') as f:
        code = strip(f.read())
    found = []
    stack = []  # for each open brace: 'scope' (namespace, class) or 'body'
    start = 0   # where the current declaration began (after the last ; { or })
    i = 0
    n = len(code)
    while i < n:
        c = code[i]
        if c == ';' and (not stack or stack[-1] == 'scope'):
            start = i + 1
        elif c == '{':
            if stack and stack[-1] == 'body':
                stack.append('body')
            else:
                head = code[start:i]
                if _SCOPE.search(head) or not _TAIL.search(head) or _CONTROL.search(head):
                    stack.append('scope' if _SCOPE.search(head) else 'other')
                else:
                    depth, j = 1, i + 1
                    while j < n and depth:
                        depth += {'{': 1, '}': -1}.get(code[j], 0)
                        j += 1
                    first_char = start + len(head) - len(head.lstrip())
                    first = code.count('\n', 0, first_char) + 1
                    last = code.count('\n', 0, j) + 1
                    found.append((first, last, _name(head)))
                    i = j
                    start = i
                    continue
            start = i + 1
        elif c == '}':
            if stack:
                stack.pop()
            start = i + 1
        i += 1
    return found


def main(argv):
    limit = 80
    if len(argv) >= 2 and argv[0] == '--over':
        limit = int(argv[1])
        argv = argv[2:]
    if not argv:
        sys.exit(__doc__)
    files = []
    for p in argv:
        if os.path.isdir(p):
            for root, _, names in os.walk(p):
                files += [os.path.join(root, x) for x in sorted(names) if x.endswith(('.cpp', '.h'))]
        else:
            files.append(p)
    rows = []
    for path in files:
        for first, last, name in functions(path):
            if last - first + 1 > limit:
                rows.append((last - first + 1, f'{path}:{first}-{last}', name))
    for length, where, name in sorted(rows, key=lambda r: (-r[0], r[1])):
        print(f'{length:5d} {where} {name}')


if __name__ == '__main__':
    main(sys.argv[1:])
