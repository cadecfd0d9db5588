#!/usr/bin/env bash
# Issue 16, result 1: the seed's table, before (networks/b4lc.yaml as committed, without its
# push-recovery reflexes, as the PSO started from: docs/b4lc/push_untrained.yaml) and after
# (with a PSO set-file, which keeps them off), over 60 s runs started at three walk_at times.
#   bash scripts/b4lc_compare.sh [SET_FILE] [DURATION] [EXTRA spinet options for both…]
#   bash scripts/b4lc_compare.sh docs/b4lc/pso_seed1.yaml 60s | python3 scripts/b4lc_table.py
set -euo pipefail
cd "$(dirname "$0")/.."
best=${1:-docs/b4lc/pso_seed1.yaml}
dur=${2:-60s}
shift $(( $# < 2 ? $# : 2 ))
spinet=${SPINET:-target/release/spinet}
keys='falls|fall_time|steps|step_time_mean|cycles|mean_speed|ankle_torque_cycle|hip_torque_cycle|xcom_path_cycle|speed_sq_error|speed_dev_pct'
for case in before after; do
  for at in 1.0 1.1 1.2; do
    extra=(--set-file docs/b4lc/push_untrained.yaml "$@")
    [ "$case" = after ] && extra=(--set-file docs/b4lc/push_untrained.yaml "$@" --set-file "$best")
    printf '%s walk_at=%s s ' "$case" "$at"
    nice -n 10 "$spinet" run networks/b4lc.yaml --duration "$dur" --no-plot \
        --set "walk_at=$at s" "${extra[@]}" 2>&1 |
      grep -E "^robot: ($keys) =" | sed 's/^robot: //; s/ = /=/' | tr '\n' ' '
    echo
  done
done
