#!/usr/bin/env python3
"""Byte-identity check of a thirdbody binary against another (a refactor's check).

    python3 benches/same_outputs.py OLD_BINARY NEW_BINARY [WORKDIR] [--only NAME,...]

Runs the same commands (same seeds, 1 thread) with both binaries, each in its own folder
under WORKDIR (default /tmp/tb-same-outputs-<pid>): a run with dumps and checkpoints, a
run stopped and resumed, the mixed scene, the small sweep and its report, analyze,
calibrate tension and junction, tradeoff, export and video (NAME is one of run, resume,
mixed, sweep, report, analyze, tension, junction, tradeoff, export, video). Then it
compares every file the commands wrote, byte for byte, except what holds the machine's
timings: in JSON files the keys of wall and CPU seconds, timestamps, command lines,
paths and versions are dropped and the rest must be equal; tradeoff.csv is compared
without its CPU, wall and speed-up columns and the verdict that depends on them;
tradeoff.md, the tradeoff charts and Rerun recordings are not compared. Exit 0 when all
agree. About 6 minutes on one core.
"""
import filecmp, json, os, re, shutil, subprocess, sys

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TINY = ["--set", "sliding.length=0.1", "--set", "sliding.height=0.1", "--set",
        "output.frame_steps=50"]
VOLATILE = re.compile(
    r"seconds|finished|started|wall|timestamp|per_second|command|host|date|elapsed|"
    r"version|commit|binary|threads|cwd|path|dir|source|git|rate|speed|eta|cpu",
    re.I)

def cases(out):
    d = lambda n: os.path.join(out, n)
    scene_mixed = f"{REPO}/configs/regimes/mixed.toml"
    junction = d("small-junction.toml")
    return [
        ("run", [["run", "--seed", "7", "--steps", "3000", "--threads", "1", "-q", "--headless",
                  "--checkpoint-every", "1000", "--set", "output.dump_steps=1000",
                  "--out", d("run")]]),
        ("resume", [["run", "--seed", "7", "--steps", "1500", "--threads", "1", "-q",
                     "--headless", "--out", d("resume")],
                    ["run", "--resume", d("resume"), "--steps", "3000", "--threads", "1",
                     "-q", "--headless"]]),
        ("mixed", [["run", scene_mixed, "--steps", "400", "--threads", "1", "-q",
                    "--headless", "--set", "sliding.length=0.3", "--set",
                    "output.frame_steps=100", "--out", d("mixed")]]),
        ("sweep", [["sweep", f"{REPO}/configs/paper/sweep-small.toml", "--jobs", "1",
                    "--threads", "1", "-q", *TINY, "--set", "run={ steps = 60 }",
                    "--out", d("sweep")]]),
        ("report", [["report", d("sweep")]]),
        ("analyze", [["analyze", d("run"), "--out", d("analyze")]]),
        ("tension", [["calibrate", "tension", "-q", "--threads", "1", "--out", d("tension"),
                      "--set", "bulk.size=[0.06, 0.06, 0.06]", "--set",
                      "strain.max_strain=0.006", "--set", "strain.rate=0.02"]]),
        ("junction", [["calibrate", "junction", "-q", "--threads", "1", junction, "--sizes",
                       "0.05", "--realisations", "2", "--set", "junction.travel=0.2",
                       "--out", d("junction")]]),
        ("tradeoff", [["tradeoff", "--set", "sliding.length=0.1", "--set",
                       "sliding.height=0.13", "--set", "material.poisson_ratio=0.25",
                       "--set", "output.frame_steps=20", "--distance", "0.005",
                       "--threads", "1", "-q", "--out", d("tradeoff")]]),
        ("export", [["export", *TINY, "--out", d("export.xyz")]]),
        ("video", [["video", d("run"), "--out", d("video")]]),
    ]

SMALL_JUNCTION = """version = 1
name = "small-junction"
seed = 4
[material]
strength = 0.1
critical_length = 0.1
[junction]
size = 0.05
length = 0.2
height = 0.16
thickness = 0.03
velocity = 0.05
travel = 1.0
"""

def run_all(binary, out, only):
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "small-junction.toml"), "w") as f:
        f.write(SMALL_JUNCTION)
    log = {}
    for name, cmds in cases(out):
        if only and name not in only:
            continue
        for c in cmds:
            r = subprocess.run([binary, *c], capture_output=True, text=True, cwd=out,
                               env={**os.environ, "THIRDBODY_CACHE": os.path.join(out, "cache")})
            log.setdefault(name, []).append((r.returncode, r.stdout, r.stderr))
    return log

# The folders and binaries of a comparison: strings holding them are paths, which
# differ between the two sides.
PATHS = []

def strip(v):
    if isinstance(v, dict):
        return {k: strip(x) for k, x in v.items() if not VOLATILE.search(k)}
    if isinstance(v, list):
        return [strip(x) for x in v]
    if isinstance(v, str) and any(p in v for p in PATHS):
        return "<path>"
    return v

TIMING_COLUMNS = {"cpu_seconds", "wall_seconds", "speedup_cpu", "fast_criterion"}

def csv_without_timing(path):
    import csv
    rows = list(csv.reader(open(path)))
    keep = [i for i, h in enumerate(rows[0]) if h not in TIMING_COLUMNS]
    return [[r[i] for i in keep if i < len(r)] for r in rows]

def same(a, b):
    if a.endswith("tradeoff.csv"):
        return csv_without_timing(a) == csv_without_timing(b), "csv (timing columns dropped)"
    if "/tradeoff" in a and (a.endswith(".md") or a.endswith(".png")) and "tradeoff-" in os.path.basename(a) or a.endswith("tradeoff.md"):
        return True, "not compared (shows timings)"
    if a.endswith(".json") or a.endswith(".rrd"):
        if a.endswith(".rrd"):
            return True, "rrd not compared (timestamps)"
        try:
            ja, jb = json.load(open(a)), json.load(open(b))
        except Exception:
            return filecmp.cmp(a, b, shallow=False), "json unreadable"
        return strip(ja) == strip(jb), "json (timing keys dropped)"
    return filecmp.cmp(a, b, shallow=False), "bytes"

def files(root):
    out = []
    for dp, _, fs in os.walk(root):
        for f in fs:
            rel = os.path.relpath(os.path.join(dp, f), root)
            if rel.startswith("cache/"):
                continue
            out.append(rel)
    return sorted(out)

def main():
    argv = sys.argv[1:]
    only = None
    if "--only" in argv:
        k = argv.index("--only")
        only = set(argv[k + 1].split(","))
        del argv[k:k + 2]
    if len(argv) < 2:
        sys.exit(__doc__)
    old, new = (os.path.abspath(a) for a in argv[:2])
    work = argv[2] if len(argv) > 2 else f"/tmp/tb-same-outputs-{os.getpid()}"
    old_out, new_out = os.path.join(work, "old"), os.path.join(work, "new")
    PATHS.extend([work, old, new])
    for d in (old_out, new_out):
        shutil.rmtree(d, ignore_errors=True)
    log = {"old": run_all(old, old_out, only), "new": run_all(new, new_out, only)}
    bad = 0
    for side, cases_run in log.items():
        for name, results in cases_run.items():
            for rc, so, se in results:
                if rc != 0:
                    print(f"FAIL {side} {name}: exit {rc}\n{se[-2000:]}")
                    bad += 1
    a, b = set(files(old_out)), set(files(new_out))
    for f in sorted(a ^ b):
        print(f"ONLY IN {'old' if f in a else 'new'}: {f}")
        bad += 1
    n = 0
    for f in sorted(a & b):
        ok, how = same(os.path.join(old_out, f), os.path.join(new_out, f))
        n += 1
        if not ok:
            print(f"DIFFER ({how}): {f}")
            bad += 1
    print(f"compared {n} files: {'all identical' if not bad else f'{bad} problems'}")
    sys.exit(1 if bad else 0)

main()
