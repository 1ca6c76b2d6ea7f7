#!/usr/bin/env python3
"""Module graph of src/: folder-level and file-level imports (use crate::X, super::X,
crate::X:: paths in code), non-test code only (stops at `#[cfg(test)]` + `mod tests`).
Prints each folder's imports, folder cycles, and file-level cycles inside folders."""
import os, re, sys, collections
root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "src")
def code_of(path):
    text = open(path).read()
    m = re.search(r'#\[cfg\(test\)\]\s*mod \w+\s*\{', text)
    if m: text = text[:m.start()]
    return "\n".join(l for l in text.split("\n") if not l.strip().startswith("//"))
def unit(path):
    rel = os.path.relpath(path, root)
    parts = rel[:-3].split("/")
    return parts[0] if len(parts) > 1 else parts[0]
test_only = set()
for dp, _, fs in os.walk(root):
    for f in fs:
        if f.endswith(".rs"):
            t = open(os.path.join(dp, f)).read()
            for m in re.finditer(r'#\[cfg\(test\)\]\s*(?:pub(?:\([^)]*\))? )?mod (\w+);', t):
                base = dp if f in ("mod.rs", "lib.rs") else os.path.join(dp, f[:-3])
                test_only.add(os.path.join(base, m.group(1) + ".rs"))
files = {}
for dp, _, fs in os.walk(root):
    for f in fs:
        if f.endswith(".rs"):
            p = os.path.join(dp, f)
            if p not in test_only: files[p] = code_of(p)
tops = {unit(p) for p in files} - {"lib", "main"}
folder = collections.defaultdict(set)
filedeps = collections.defaultdict(set)
for p, text in files.items():
    u = unit(p)
    for m in re.finditer(r'crate::(\w+)', text):
        t = m.group(1)
        if t in tops and t != u: folder[u].add(t)
    # file-level inside a folder: super::name or crate::folder::name
    rel = os.path.relpath(p, root)[:-3].split("/")
    if len(rel) == 2:
        fol, me = rel
        sibs = {os.path.basename(q)[:-3] for q in files if os.path.dirname(q) == os.path.join(root, fol)}
        modtext = files.get(os.path.join(root, fol, "mod.rs"), "")
        reexp = {}
        for m in re.finditer(r'pub use (\w+)::\{([^}]*)\}', modtext):
            for n in m.group(2).replace("\n", " ").split(","):
                n = n.strip().split(" as ")[-1].strip()
                if n: reexp[n] = m.group(1)
        for m in re.finditer(r'pub use (\w+)::(\w+);', modtext):
            reexp[m.group(2)] = m.group(1)
        names = []
        for m in re.finditer(r'(?:super|crate::' + fol + r')::(\w+)', text):
            names.append(m.group(1))
        for m in re.finditer(r'(?:super|crate::' + fol + r')::\{([^}]*)\}', text):
            names += [n.strip().split("::")[0] for n in m.group(1).replace("\n", " ").split(",") if n.strip()]
        for t in names:
            t = reexp.get(t, t)
            if t in sibs and t != me and t != "mod": filedeps[(fol, me)].add(t)
def cycles(graph):
    out = []; idx = {}; low = {}; stack = []; on = set(); c = [0]
    def sc(v):
        idx[v] = low[v] = c[0]; c[0] += 1; stack.append(v); on.add(v)
        for w in graph.get(v, ()):
            if w not in idx: sc(w); low[v] = min(low[v], low[w])
            elif w in on: low[v] = min(low[v], idx[w])
        if low[v] == idx[v]:
            comp = []
            while True:
                w = stack.pop(); on.discard(w); comp.append(w)
                if w == v: break
            if len(comp) > 1: out.append(sorted(comp))
    for v in list(graph): 
        if v not in idx: sc(v)
    return out
print("folder imports:")
for u in sorted(tops):
    print(f"  {u:15} -> {', '.join(sorted(folder[u])) or '-'}")
print("folder cycles:", cycles({k: v for k, v in folder.items()}) or "none")
byfol = collections.defaultdict(dict)
for (fol, me), deps in filedeps.items(): byfol[fol][me] = deps
fc = {fol: cycles(g) for fol, g in byfol.items()}
print("file cycles:", {k: v for k, v in fc.items() if v} or "none")
