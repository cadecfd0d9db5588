#!/usr/bin/env bash
# Issue 15: walking again after a termination, surveyed across the gait cycle. Each run walks,
# sets `walk=0` at a stop time (Walking Termination → Stand), sets `walk=1` again RESTART s
# later (default 15) and runs WALK s more (default 20); judged from the plant's signals:
# WALKS = not fallen and Walking Cyclic active at the end, with the CoM's travel over the last
# WALK s (WALKS needs a mean of ≥ 0.5 m/s); FELL (in the termination, or the time after the
# restart); NOT WALKING (standing, or stepping in place).
#   bash scripts/b4lc_restart.sh [FIRST_STOP_S] [N] [STEP_S] [EXTRA spinet options…]
#   bash scripts/b4lc_restart.sh 10 10 0.059      # 10 stop times over one stride (0.59 s)
# NETWORK= runs a variant of the file (a copy needs lib/ beside it); JOBS=2 runs in parallel.
set -euo pipefail
cd "$(dirname "$0")/.."
first=${1:-10}
n=${2:-10}
step=${3:-0.059}
shift $(( $# < 3 ? $# : 3 ))
spinet=${SPINET:-target/release/spinet}
network=${NETWORK:-networks/b4lc.yaml}
restart=${RESTART:-15}
walk=${WALK:-20}
jobs=${JOBS:-2}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
signals=robot.fallen,robot.distance,brain.walking_cyclic.a

one() {
  local t=$1; shift
  local again end
  again=$(python3 -c "print($t + $restart)")
  end=$(python3 -c "print($t + $restart + $walk)")
  nice -n 10 "$spinet" run "$network" --duration "${end}s" --no-plot \
      --at "$t s:walk=0" --at "$again s:walk=1" --trace "$tmp/$t.csv" --trace-every 10 \
      --signals "$signals" "$@" > "$tmp/$t.log" 2>&1 ||
    { echo "stop $t: spinet failed"; cat "$tmp/$t.log"; return; }
  python3 - "$tmp/$t.csv" "$t" "$again" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
t, again = float(sys.argv[2]), float(sys.argv[3])
f = lambda r, k: float(r[k])
end = rows[-1]
at_restart = next(r for r in rows if f(r, 'time') >= again)
fell = next((f(r, 'time') for r in rows if f(r, 'robot.fallen') > 0.5), None)
if fell is not None and fell < again:
    print(f"stop {t:.3f} s: FELL in the termination, +{fell - t:.2f} s after the stop")
elif fell is not None:
    print(f"stop {t:.3f} s: FELL +{fell - again:.2f} s after the restart")
else:
    d = f(end, 'robot.distance') - f(at_restart, 'robot.distance')
    walking = f(end, 'brain.walking_cyclic.a') > 0.5
    span = f(end, 'time') - again
    print(f"stop {t:.3f} s: {'WALKS' if walking and d > 0.5 * span else 'NOT WALKING'}"
          f" {d:.1f} m in the {span:.0f} s after the restart")
PY
}
export -f one
export spinet network restart walk tmp signals
for k in $(seq 0 $((n - 1))); do python3 -c "print(round($first + $k * $step, 3))"; done |
  xargs -P "$jobs" -I{} bash -c 'one "$@"' _ {} "$@" | sort -k2 -n | tee "$tmp/all.txt"
echo "walking again: $(grep -c WALKS "$tmp/all.txt") of $n; fell after the restart: $(grep -c "FELL +" "$tmp/all.txt"), in the termination: $(grep -c "FELL in" "$tmp/all.txt")"
