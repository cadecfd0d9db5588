#!/usr/bin/env bash
# Issue 16, result 2: 60 s walks of networks/b4lc.yaml (the motor patterns as the fitted
# functions of v_cmd) at commanded speeds, measured by the plant:
#   bash scripts/b4lc_speed_check.sh [DURATION] [SPEEDS…]   (EXTRA="--set-file F" adds options)
# One line per speed: falls, fall time, mean speed over the run (the 1 s stand included), its
# error against v_cmd, the walking speed (distance / (T − walk_at)) and its error, and
# speed_dev_pct (|window mean − V_ref|/V_ref over the complete 10 s windows from the first strike).
set -euo pipefail
cd "$(dirname "$0")/.."
duration=${1:-60s}
shift $(( $# < 1 ? $# : 1 ))
speeds=("$@")
[ ${#speeds[@]} -gt 0 ] || speeds=(0.625 0.875 1.125 1.375 1.625)
spinet=${SPINET:-target/release/spinet}
t=${duration%s}
for v in "${speeds[@]}"; do
  # shellcheck disable=SC2086
  nice -n 10 "$spinet" run networks/b4lc.yaml --duration "$duration" --set "v_cmd=$v" ${EXTRA:-} 2>&1 |
    awk -v v="$v" -v T="$t" '
      /^robot: / { r[$2] = $4 }
      END {
        walk = r["distance"] / (T - 1.0)
        printf "v_cmd=%s falls=%d fall_time=%s steps=%d mean_speed=%.3f err_mean=%.1f%% walk_speed=%.3f err_walk=%.1f%% speed_dev_pct=%.1f\n",
          v, r["falls"], (r["falls"] > 0 ? r["fall_time"] : "-"), r["steps"], r["mean_speed"],
          100 * (r["mean_speed"] - v) / v, walk, 100 * (walk - v) / v, r["speed_dev_pct"]
      }'
done
