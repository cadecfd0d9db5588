#!/usr/bin/env bash
# Issue 15, skill 2: walking termination back to standing, surveyed across the gait cycle.
# Each run walks at the network's speed command, sets `walk=0` at a stop time (Walking
# Termination), runs AFTER (16) s more and is judged from the plant's signals in the physics world:
# standing = not fallen and Stand active for the last ≥ 10 s; the final foot separation (ankle to
# ankle, sagittal and lateral), CoM speed and foot loads at the end.
#   bash scripts/b4lc_terminate.sh [FIRST_STOP_S] [N] [STEP_S] [EXTRA spinet options…]
#   bash scripts/b4lc_terminate.sh 10 10 0.059      # 10 stop times over one stride (0.59 s)
# Two runs at a time (JOBS=2); a run takes ~2 s of wall time. AFTER=30 runs 30 s after each
# stop (docs/b4lc.md's survey: late takeovers need it); NETWORK= runs a variant of the file.
set -euo pipefail
cd "$(dirname "$0")/.."
first=${1:-10}
n=${2:-10}
step=${3:-0.059}
shift $(( $# < 3 ? $# : 3 ))
spinet=${SPINET:-target/release/spinet}
network=${NETWORK:-networks/b4lc.yaml}   # a variant of the network (a copy needs lib/ beside it)
after=${AFTER:-16}                       # seconds run after the stop
jobs=${JOBS:-2}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
signals=robot.com_vx,robot.com_vy,robot.com_x_l,robot.com_x_r,robot.com_y_l,robot.com_y_r,robot.load_l,robot.load_r,robot.fallen,brain.stand.a,walking_phase.closing_step.a

one() {
  local t=$1; shift
  local end
  end=$(python3 -c "print($t + $after)")
  nice -n 10 "$spinet" run "$network" --duration "${end}s" --no-plot \
      --at "$t s:walk=0" --trace "$tmp/$t.csv" --trace-every 10 --signals "$signals" "$@" \
      > "$tmp/$t.log" 2>&1 || { echo "stop $t: spinet failed"; cat "$tmp/$t.log"; return; }
  python3 - "$tmp/$t.csv" "$t" <<'PY'
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
t = float(sys.argv[2])
f = lambda r, k: float(r[k])
end = rows[-1]
closing = next((f(r, 'time') for r in rows if f(r, 'walking_phase.closing_step.a') > 0.5), None)
stand = next((f(r, 'time') for r in rows if f(r, 'time') > t and f(r, 'brain.stand.a') > 0.5), None)
fell = next((f(r, 'time') for r in rows if f(r, 'robot.fallen') > 0.5), None)
fallen = f(end, 'robot.fallen') > 0.5
held = f(end, 'time') - stand if stand is not None else 0.0
up = not fallen and stand is not None and held >= 10.0
gx = f(end, 'robot.com_x_r') - f(end, 'robot.com_x_l')   # left ankle ahead of the right
gy = f(end, 'robot.com_y_r') - f(end, 'robot.com_y_l')   # left ankle left of the right
v = math.hypot(f(end, 'robot.com_vx'), f(end, 'robot.com_vy'))
c = f"{closing - t:.2f}" if closing is not None else "-"
s = f"{stand - t:.2f}" if stand is not None else "-"
print(f"stop {t:.3f} s: {'STANDS' if up else 'FELL' if fallen else 'NOT STANDING'}"
      f" closing step +{c} s, Stand +{s} s" + (f", fell +{fell - t:.2f} s;" if fallen else f" (held {held:.1f} s);") +
      f" end: feet {gx*100:+.1f} cm ahead / {gy*100:.1f} cm apart, CoM speed {v*1000:.1f} mm/s,"
      f" loads {f(end, 'robot.load_l'):.0f}/{f(end, 'robot.load_r'):.0f} N")
PY
}
export -f one
export spinet network after tmp signals
for k in $(seq 0 $((n - 1))); do python3 -c "print(round($first + $k * $step, 3))"; done |
  xargs -P "$jobs" -I{} bash -c 'one "$@"' _ {} "$@" | sort -k2 -n | tee "$tmp/all.txt"
echo "standing ≥ 10 s: $(grep -c STANDS "$tmp/all.txt") of $n; fell: $(grep -c FELL "$tmp/all.txt")"
