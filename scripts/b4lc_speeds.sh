#!/usr/bin/env bash
# Issue 16, result 2: PSO of B4LC's motor patterns at several commanded walking speeds, one PSO
# per speed (seed 000: "Various Speed Locomotion", T1–T3 of Leg Propel and Active Hip Swing
# searched per velocity, then a linear least-squares fit of each parameter against speed).
# The parameters (docs/b4lc.md, "Speed range"), both legs sharing them: amplitude, T1, T2, T3 of
# Leg Propel, Lift Leg (the seed's Active Hip Swing) and Weight Acceptance (12), and with
# PARAMS=18 (the default) six more that set the step at a speed: psi0, place_kv, place_kd (swing
# foot placement), fv_gain (Forward Velocity), propel_com (when Leg Propel starts), trunk_lean.
# PARAMS=12 searches the motor patterns alone (measured: not enough at 1.625 m/s).
# Objective (minimised), the result-1 terms plus the mean-speed term, each normalised on the
# hand-tuned network at 1 m/s (scripts/b4lc_objective22.txt); V_ref = v_cmd (robot.v_ref is
# wired to the speed command), so speed_sq_error and speed_dev_pct measure the tracking of the
# commanded speed. A fall fails the rollout; fewer than MIN_STEPS steps breaks a constraint.
#   bash scripts/b4lc_speeds.sh [PARTICLES] [ITERATIONS] [SEED] [SPEEDS…]
# writes out/b4lc/speeds/v<V>/ (log, best.yaml) and docs/b4lc/speeds_v<V>.yaml (PARAMS=12:
# out/b4lc/speeds12/, docs/b4lc/speeds/speeds12_v<V>.yaml); then
#   python3 scripts/b4lc_speed_fit.py docs/b4lc/speeds_v*.yaml
# FROM_V=1.25 (docs/b4lc.md, "A speed change upwards"): every rollout starts instead from the
# fit (docs/b4lc/speeds_fit.yaml) walking at v_cmd FROM_V for FROM (25s) and runs at v_cmd V from
# then on (rollouts of DURATION 30s): the command is `brain.v_cmd.value`, given a range 1e-5 wide so that the warm-up runs
# at FROM_V and each rollout at V. Writes out/b4lc/speeds_from<FROM_V>/v<V>/ only, then walks
# the best point 60 s after the same warm-up (`--at`) and prints the 5 s windows' command and
# speed and the plant's falls and gait figures.
set -euo pipefail
cd "$(dirname "$0")/.."
particles=${1:-16}
iterations=${2:-14}
seed=${3:-1}
shift $(( $# < 3 ? $# : 3 ))
speeds=("$@")
[ ${#speeds[@]} -gt 0 ] || speeds=(0.625 0.875 1.125 1.375 1.625)
spinet=${SPINET:-target/release/spinet}
duration=${DURATION:-$([ -z "${FROM_V:-}" ] && echo 16s || echo 30s)}
min_steps=${MIN_STEPS:-35}
objective=${OBJECTIVE:-"$(cat scripts/b4lc_objective22.txt)"}
nparams=${PARAMS:-18}
# the ranges: scripts/b4lc_ranges.txt, its first 12 (motor patterns) or all 18
ranges=()
while read -r r; do ranges+=(--param "$r"); done < <(grep -v '^#' scripts/b4lc_ranges.txt | head -n "$nparams")
tag=speeds
dest=docs/b4lc
if [ "$nparams" != 18 ]; then
  tag=speeds$nparams
  dest=docs/b4lc/speeds
fi
from_v=${FROM_V:-}
from=${FROM:-25s}
[ -z "$from_v" ] || tag=speeds_from$from_v
for v in "${speeds[@]}"; do
  out=out/b4lc/$tag/v$v
  if [ -n "$from_v" ]; then
    start=(--set "v_cmd=$from_v" --set-file docs/b4lc/speeds_fit.yaml --from "$from"
      --param "brain.v_cmd.value=$v:$(awk -v v="$v" 'BEGIN { print v + 1e-5 }')")
  else
    start=(--set "v_cmd=$v" --set-file docs/b4lc/push_untrained.yaml)
  fi
  # (on the network without its push-recovery reflexes; the set-file written keeps them off.
  # FROM_V: with them, but they act only up to pr_v_max 1 m/s)
  nice -n 10 "$spinet" optimize networks/b4lc.yaml --method pso "${start[@]}" "${ranges[@]}" \
    --minimize "$objective" \
    --constraint "robot.steps>=$min_steps" \
    --duration "$duration" --particles "$particles" --iterations "$iterations" --seed "$seed" \
    --jobs 2 --out "$out"
  if [ -n "$from_v" ]; then
    changes="${from%s} s:@$out/best.yaml"
    "$spinet" run networks/b4lc.yaml "${start[@]:0:4}" --at "$changes" \
      --duration "$(( ${from%s} + 60 ))s" --plot "$out/walk" --trace-every 10 > "$out/walk.txt"
    awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) { if ($i == "time") ct = i; if ($i == "robot.com_vx") cv = i; if ($i == "brain.v_cmd.y") cc = i } next }
      { w = int($ct / 5); n[w]++; v[w] += $cv; c[w] += $cc; if (w > last) last = w }
      END { for (w = 0; w <= last; w++) if (n[w] > 0) printf "%3d-%3d s  v_cmd %.3f  speed %.3f\n", 5 * w, 5 * w + 5, c[w] / n[w], v[w] / n[w] }' \
      "$out/walk/trace.csv"
    grep -E '^robot: (falls|fall_time|steps|step_length_mean|step_length_left|step_length_right|step_time_mean) ' "$out/walk.txt" || true
    continue
  fi
  { cat "$out/best.yaml"; echo "# searched with the push-recovery reflexes off (scripts pass docs/b4lc/push_untrained.yaml), so they stay off:"
    grep '^push_recovery\.' docs/b4lc/push_untrained.yaml; } > "$dest/${tag}_v$v.yaml"
done
