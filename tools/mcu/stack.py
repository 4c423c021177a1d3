#!/usr/bin/env python3
"""stack.py [--only NAMES_FILE] [--indirect FILE] DIR... : worst-case stack depth of each public library function.

Reads the call-graph files GCC writes with -fcallgraph-info=su (one .ci file
per object, in each DIR), which give every function's own frame ("N bytes
(static)") and its direct calls, and prints for every external function the
deepest chain of frames below it, with the chain.

What the figure covers: the library's own frames, including what calls
through a pointer can reach when --indirect names the targets of each such
call (tools/mcu/stack_indirect.txt: the pixel-format table; a call through
a pointer it does not list is an error). Not included, and said so in the
output: the flush callback (the firmware's: add its own stack), and
the compiler's runtime helpers that GCC calls without a call-graph edge
(64-bit division, libgcc's __aeabi_* routines); a frame GCC reports as
"dynamic" (not bounded) makes the result a lower bound, and is flagged.
Recursion would make the depth unbounded: it is reported as an error.
"""
import glob
import os
import re
import sys

NODE = re.compile(r'node: \{ title: "([^"]+)" label: "([^"]*)"')
EDGE = re.compile(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"')
FRAME = re.compile(r'\\n(\d+) bytes \(([a-z,]+)\)')


def load(dirs):
    frame, kind, calls = {}, {}, {}
    for d in dirs:
        files = sorted(glob.glob(os.path.join(d, '**', '*.ci'), recursive=True))
        if not files:
            sys.exit('stack.py: no .ci files in %s (build with -fcallgraph-info=su)' % d)
        for f in files:
            for line in open(f):
                m = NODE.match(line)
                if m:
                    fm = FRAME.search(m.group(2))
                    if fm:
                        frame[m.group(1)] = int(fm.group(1))
                        kind[m.group(1)] = fm.group(2)
                    continue
                m = EDGE.match(line)
                if m:
                    calls.setdefault(m.group(1), set()).add(m.group(2))
    return frame, kind, calls


INDIRECT_ON = [False]
INDIRECT = {}  # caller (short name) -> targets (short names) or ['callback']


def load_indirect(path, frame):
    names = {short(f): f for f in frame}
    for n, line in enumerate(open(path), 1):
        line = line.split('#', 1)[0].strip()
        if not line:
            continue
        caller, _, targets = line.partition(':')
        targets = targets.split()
        for t in targets:
            if t != 'callback' and t not in names:
                sys.exit('%s:%d: %s is not a function of the library' % (path, n, t))
        INDIRECT[caller.strip()] = [names.get(t, t) for t in targets]


def indirect(fn, frame, kind, calls, memo, stack):
    if short(fn) not in INDIRECT:
        sys.exit('stack.py: %s calls through a pointer, and the annotation file '
                 'does not say what it can reach (--indirect)' % short(fn))
    best = (0, [], set())
    for t in INDIRECT[short(fn)]:
        sub = (0, ['(callback)'], {'callback'}) if t == 'callback' else \
            worst(t, frame, kind, calls, memo, stack)
        if sub[0] > best[0] or not best[1]:
            best = (sub[0], sub[1], best[2] | sub[2])
        else:
            best = (best[0], best[1], best[2] | sub[2])
    return best


def worst(fn, frame, kind, calls, memo, stack):
    """(depth, chain, flags) of the deepest path from fn."""
    if fn in memo:
        return memo[fn]
    if fn in stack:
        sys.exit('stack.py: recursion through %s: depth unbounded' % fn)
    stack.add(fn)
    best = (0, [], set())
    for callee in sorted(calls.get(fn, ())):
        if callee == '__indirect_call':
            sub = indirect(fn, frame, kind, calls, memo, stack) if INDIRECT_ON[0] else \
                (0, ['(callback)'], {'callback'})
        elif callee in frame:
            sub = worst(callee, frame, kind, calls, memo, stack)
        else:
            continue  # a builtin (memcpy, memset) or a function outside the library
        if sub[0] > best[0] or (sub[0] == best[0] and not best[1]):
            best = sub
        best = (best[0], best[1], best[2] | sub[2])
    stack.discard(fn)
    flags = set(best[2])
    if kind.get(fn, 'static') != 'static' and kind.get(fn) != 'dynamic,bounded':
        flags.add('dynamic')
    res = (frame.get(fn, 0) + best[0], [fn] + best[1], flags)
    memo[fn] = res
    return res


def short(name):
    return name.rsplit(':', 1)[-1]


def main():
    args = sys.argv[1:]
    only = None
    ind = None
    while len(args) >= 2 and args[0] in ('--only', '--indirect'):
        if args[0] == '--only':
            only = set(open(args[1]).read().split())
        else:
            ind = args[1]
        args = args[2:]
    dirs = args
    if not dirs:
        sys.exit('usage: stack.py [--only NAMES_FILE] [--indirect FILE] DIR...')
    frame, kind, calls = load(dirs)
    if ind:
        INDIRECT_ON[0] = True
        load_indirect(ind, frame)
    memo = {}
    # static functions carry FILE: in their title
    public = sorted(f for f in frame if ':' not in f and (only is None or f in only))
    for fn in public:
        depth, chain, flags = worst(fn, frame, kind, calls, memo, set())
        note = ''
        if 'callback' in flags:
            note += ' +callback'
        if 'dynamic' in flags:
            note += ' (lower bound: dynamic frame)'
        print('%-28s %6d B%s  %s' % (fn, depth, note, ' > '.join(short(c) for c in chain)))


if __name__ == '__main__':
    main()
