#!/usr/bin/env bash
# Panel against headless on the paper's system, in P H H P rounds (a drift of the
# host's speed cancels within a round).
# usage: docs/panel-cost/abba.sh BIN [ROUNDS] [STEPS]   (DISPLAY as for panel_cpu.sh)
set -u
BIN=$1; ROUNDS=${2:-3}; STEPS=${3:-6000}
SCENE=$(dirname "$0")/../../configs/regimes/mixed.toml
OUT=$(mktemp -d)
panel() {
  rm -rf "$OUT/p"
  "$BIN" gui "$SCENE" --steps "$STEPS" --exit-at-end --out "$OUT/p" > "$OUT/p.log" 2>&1
  grep -o "[0-9.e+]* particle-steps/s" "$OUT/p.log" | head -1 | cut -d' ' -f1
}
headless() {
  rm -rf "$OUT/h"
  "$BIN" run "$SCENE" --steps "$STEPS" --headless -q --out "$OUT/h" > /dev/null 2>&1
  python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['particle_steps_per_second'])" "$OUT/h/status.json"
}
for k in $(seq "$ROUNDS"); do
  p1=$(panel); h1=$(headless); h2=$(headless); p2=$(panel)
  python3 -c "import sys; p1,h1,h2,p2=map(float,sys.argv[1:]); print(f'round $k: panel {p1:.3e} {p2:.3e}, headless {h1:.3e} {h2:.3e}, panel/headless {(p1+p2)/(h1+h2):.3f}')" "$p1" "$h1" "$h2" "$p2"
done
