#!/usr/bin/env python3
"""Longest functions in src/ (lines from `fn` to its closing brace), test modules excluded."""
import os, re, sys
root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "src")
under = sys.argv[2] if len(sys.argv) > 2 else ""
out = []
for dp, _, fs in os.walk(root):
    for f in fs:
        if not f.endswith(".rs"): continue
        p = os.path.join(dp, f)
        if under and not os.path.relpath(p, root).startswith(under): continue
        lines = open(p).read().split("\n")
        stop = len(lines)
        for i, l in enumerate(lines):
            if re.match(r'\s*#\[cfg\(test\)\]', l) and i + 1 < len(lines) and re.match(r'\s*mod \w+ \{', lines[i+1]):
                stop = i; break
        i = 0
        while i < stop:
            m = re.match(r'\s*(pub(\([^)]*\))? )?(const )?(unsafe )?(async )?fn (\w+)', lines[i])
            if m:
                depth = 0; started = False; j = i
                while j < stop:
                    depth += lines[j].count("{") - lines[j].count("}")
                    if "{" in lines[j]: started = True
                    if started and depth <= 0: break
                    if not started and lines[j].rstrip().endswith(";"): break
                    j += 1
                if started: out.append((j - i + 1, os.path.relpath(p, root), m.group(6)))
            i += 1
out.sort(reverse=True)
for n, p, name in out[:int(os.environ.get("TOP", "25"))]:
    print(f"{n:5}  {p}  {name}")
