#!/usr/bin/env python3
"""Carry translations over to strings that moved to another context.

When code moves between classes, lupdate files its strings under the new context as
unfinished and keeps the old entries as vanished. This gives each unfinished message the
finished translation of the same source text found elsewhere in the file, drops vanished and
obsolete messages and contexts left empty, and says what is still to translate by hand.

    cmake --build build --target update_translations
    scripts/carry-translations.py translations/motionsketch_ja.ts
    cmake --build build --target update_translations   # lupdate's own layout again
"""
import re
import sys

MESSAGE = re.compile(r'(<message(?: numerus="yes")?>.*?</message>)', re.S)
SOURCE = re.compile(r'<source>(.*?)</source>', re.S)
TRANSLATION = re.compile(r'<translation(?P<attr>[^>]*)>(?P<body>.*?)</translation>', re.S)


def carry(text):
    known = {}
    for m in MESSAGE.finditer(text):
        t, s = TRANSLATION.search(m.group(1)), SOURCE.search(m.group(1))
        if t and s and 'unfinished' not in t.group('attr') and t.group('body').strip():
            known.setdefault(s.group(1), t.group('body'))
    counts = {'carried': 0, 'dropped': 0, 'left': []}

    def fix(m):
        block = m.group(1)
        t = TRANSLATION.search(block)
        if not t:
            return block
        if 'vanished' in t.group('attr') or 'obsolete' in t.group('attr'):
            counts['dropped'] += 1
            return '\x00'
        if 'unfinished' in t.group('attr'):
            source = SOURCE.search(block).group(1)
            if source in known:
                counts['carried'] += 1
                return (block[:t.start()] + '<translation>' + known[source] + '</translation>' +
                        block[t.end():])
            counts['left'].append(source)
        return block

    text = MESSAGE.sub(fix, text)
    text = re.sub(r'\n\s*\x00', '', text)
    text = re.sub(r'<context>\s*<name>[^<]*</name>\s*</context>\s*', '', text)
    return text, counts


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    path = sys.argv[1]
    with open(path, encoding='utf-8') as f:
        text, counts = carry(f.read())
    with open(path, 'w', encoding='utf-8') as f:
        f.write(text)
    print(f"{path}: {counts['carried']} carried over, {counts['dropped']} vanished dropped, "
          f"{len(counts['left'])} to translate")
    for source in counts['left']:
        print(f'  {source}')


if __name__ == '__main__':
    main()
