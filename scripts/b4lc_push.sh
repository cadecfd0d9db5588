#!/usr/bin/env bash
# Issue 15, skill 4: push recovery while walking. A push of FORCE N for 0.1 s on the torso's CoM
# at N times across one stride (from START s, default 20.0, STEP_S apart), from DIRECTION (front: −x, behind:
# +x, left: +y, right: −y); each run walks 30 s and the plant's report says whether it fell.
#   bash scripts/b4lc_push.sh behind [FORCE] [N] [STEP_S] [EXTRA spinet options…]
#   bash scripts/b4lc_push.sh behind 300 10 0.058
# NETWORK: the network file (default networks/b4lc.yaml; a variant for a survey); JOBS: runs in
# parallel (default 2). Prints one line per push time, then the count that did not fall.
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:?front, behind, left or right}
force=${2:-300}
n=${3:-10}
step=${4:-0.058}
shift $(( $# < 4 ? $# : 4 ))
case $dir in
  front) set_push=(--set "push_x=-$force") ;;
  behind) set_push=(--set "push_x=$force") ;;
  left) set_push=(--set "push_y=$force") ;;
  right) set_push=(--set "push_y=-$force") ;;
  *) echo "direction: front, behind, left or right" >&2; exit 2 ;;
esac
spinet=${SPINET:-target/release/spinet}
network=${NETWORK:-networks/b4lc.yaml}
jobs=${JOBS:-2}
one() {
  local at=$1; shift
  local r
  r=$(nice -n 10 "$spinet" run "$network" --duration 30s --no-plot --set "push_at=$at s" "$@" 2>&1 |
      grep -E "^robot: (falls|fall_time) =" | sed 's/^robot: //; s/ = /=/' | tr '\n' ' ')
  echo "push at $at s: $r"
}
export -f one
export spinet network
for k in $(seq 0 $((n - 1))); do python3 -c "print(round(${START:-20} + $k * $step, 3))"; done |
  xargs -P "$jobs" -I{} bash -c 'one "$@"' _ {} "${set_push[@]}" "$@" | sort -k3 -n |
  awk -v what="$dir $force N" -v n="$n" '{ print } /falls=0/ { k++ } END { printf "%s: survived %d of %d\n", what, k, n }'
