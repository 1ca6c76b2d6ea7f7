#!/usr/bin/env bash
# CPU time per thread of the panel's process over a run of the paper's system.
# usage: docs/panel-cost/panel_cpu.sh BIN [STEPS]   (BIN built with --features gui;
# DISPLAY must name an X server, e.g. `Xvfb :95 &` then DISPLAY=:95)
# Prints CPU seconds per thread name (`main` is the window thread; the simulation's
# rayon workers carry the binary's name) and the panel's own summary lines.
set -u
BIN=$1; STEPS=${2:-6000}
SCENE=$(dirname "$0")/../../configs/regimes/mixed.toml
OUT=$(mktemp -d)
"$BIN" gui "$SCENE" --steps "$STEPS" --exit-at-end --out "$OUT/run" > "$OUT/log" 2>&1 &
PID=$!
declare -A cpu
while kill -0 $PID 2>/dev/null; do
  for t in /proc/$PID/task/*; do
    tid=${t##*/}
    s=$(cat "$t/stat" 2>/dev/null) || continue
    name=$(cat "$t/comm" 2>/dev/null); [ "$tid" = "$PID" ] && name=main
    rest=${s#*) }
    set -- $rest
    cpu[$tid]="$name $(( ${12} + ${13} ))"   # utime + stime, in clock ticks
  done
  sleep 0.5
done
for k in "${!cpu[@]}"; do echo "${cpu[$k]}"; done |
  awk -v hz="$(getconf CLK_TCK)" '{a[$1]+=$2} END {for (n in a) printf "%-20s %8.2f s\n", n, a[n]/hz}' |
  sort -k2 -n -r
grep -E "panel:|simulation:" "$OUT/log"
