#!/usr/bin/env bash
# Long-run soak (benchmark suite, not CI): a run killed with SIGKILL twice at random
# moments and resumed each time ends in the bytes of an uninterrupted run.
#
#   benches/soak.sh [SCENE] [DISTANCE] [CHECKPOINT_EVERY] [-- extra `run` arguments]
#
# Defaults: the paper's system (configs/paper/p0.01-dstar0.1-sigma0.1.toml, 3.3e4
# particles), 10 L of sliding, checkpoints every 2 L. On 2026-12-22 (binary of 49c0cbc,
# THREADS=2 THREADS_RESUMED=1 SEED=20261224) it ended identical after two kills,
# resumed from steps 40007 and 80014, in 1 h 45 min on a shared 2-core machine
# (docs/stability.md).
# A quick check on a small scene:
#
#   benches/soak.sh configs/regimes/mixed.toml 1 0.2L -- --set sliding.length=0.3
#
# Environment: THIRDBODY (the binary; default target/release/thirdbody, built with
# `cargo build --release` if missing), THREADS (default 1; the killed run's resumes use
# THREADS_RESUMED, default 2, so the thread count changes across the kills too), OUT
# (the work folder; default a new folder under /tmp), SEED (for the kill moments;
# default from the clock, printed). Each kill waits for a new checkpoint of the run it
# kills, then comes after a uniform random delay of up to 0.15 × the reference's wall
# time (with checkpoints every fifth of the run, both kills fall before its end, even
# when the resumed run is twice as fast on more threads). Prints the steps the resumes
# started from and `soak: identical` (exit 0), the files that differ (exit 1), or that
# a kill came after the run's end and the soak is incomplete (exit 2).
set -euo pipefail

scene=${1:-configs/paper/p0.01-dstar0.1-sigma0.1.toml}
distance=${2:-10}
every=${3:-2L}
shift $(($# < 3 ? $# : 3))
[[ ${1:-} == -- ]] && shift
extra=("$@")

root=$(cd "$(dirname "$0")/.." && pwd)
bin=${THIRDBODY:-$root/target/release/thirdbody}
if [[ ! -x $bin ]]; then
    (cd "$root" && cargo build --release)
fi
threads=${THREADS:-1}
threads_resumed=${THREADS_RESUMED:-2}
out=${OUT:-$(mktemp -d /tmp/thirdbody-soak.XXXXXX)}
seed=${SEED:-$(date +%s)}
RANDOM=$seed
echo "soak: $scene, $distance L, checkpoints every $every, ${extra[*]:-no extra arguments}; seed $seed; in $out"

run=("$bin" run "$scene" --distance "$distance" --checkpoint-every "$every" -q "${extra[@]}")

t0=$(date +%s.%N)
"${run[@]}" --threads "$threads" --out "$out/reference"
wall=$(echo "$(date +%s.%N) - $t0" | bc)
echo "reference: $wall s"

# Waits until the run in $1 has a checkpoint newer than $2 (a file's mtime), then
# kills process $3 with SIGKILL after a random delay.
kill_later() {
    local dir=$1 since=$2 pid=$3
    while [[ ! -f $dir/checkpoint.bin ]] || [[ $(stat -c %y "$dir/checkpoint.bin" 2>/dev/null || echo 0) == "$since" ]]; do
        kill -0 "$pid" 2>/dev/null || return 0
        sleep 0.2
    done
    local delay
    delay=$(echo "scale=3; $wall * $RANDOM / 32768 * 0.15" | bc)
    sleep "$delay"
    kill -KILL "$pid" 2>/dev/null || true
}

killed=$out/killed
kills=0
for k in 1 2; do
    before=$(stat -c %y "$killed/checkpoint.bin" 2>/dev/null || echo 0)
    if [[ $k == 1 ]]; then
        "${run[@]}" --threads "$threads" --out "$killed" &
    else
        "$bin" run --resume "$killed" --checkpoint-every "$every" -q --threads "$threads_resumed" &
    fi
    pid=$!
    kill_later "$killed" "$before" "$pid"
    if wait "$pid"; then
        echo "kill $k: the run ended before the kill came; no kill"
    else
        kills=$((kills + 1))
        echo "kill $k: SIGKILL with $(($(wc -l <"$killed/series.csv") - 1)) rows in series.csv"
    fi
done
"$bin" run --resume "$killed" --checkpoint-every "$every" -q --threads "$threads_resumed"
# run.json lists each resume with the step of the checkpoint it started from.
echo "resumed from the checkpoints of steps: $(grep -o '"at_step": [0-9]*' "$killed/run.json" | grep -o '[0-9]*$' | tr '\n' ' ')"

status=0
for f in checkpoint.bin series.csv profiles.csv wear_particles.csv events.csv summary.json; do
    if [[ -f $out/reference/$f ]] && ! cmp -s "$out/reference/$f" "$killed/$f"; then
        echo "differs: $f"
        status=1
    fi
done
if [[ $status == 0 ]]; then
    echo "soak: identical (checkpoint.bin, $(stat -c %s "$killed/checkpoint.bin") bytes, and every table) after $kills kills"
    [[ $kills == 2 ]] || { echo "soak: incomplete, a kill came after the run's end (another SEED)"; status=2; }
fi
exit $status
