#!/usr/bin/env bash
# Issue 16, result 2: PSO of B4LC's motor patterns at several commanded walking speeds, one PSO
# per speed (seed 000: "Various Speed Locomotion", T1–T3 of Leg Propel and Active Hip Swing
# searched per velocity, then a linear least-squares fit of each parameter against speed).
# The 12 parameters: amplitude, T1, T2, T3 of Leg Propel, Lift Leg (the seed's Active Hip Swing)
# and Weight Acceptance, both legs sharing them (docs/b4lc.md, "Speed range").
# Objective (minimised), the result-1 terms plus the mean-speed term, each normalised on the
# hand-tuned network at 1 m/s (scripts/b4lc_objective22.txt); V_ref = v_cmd (robot.v_ref is
# wired to the speed command), so speed_sq_error and speed_dev_pct measure the tracking of the
# commanded speed. A fall fails the rollout; fewer than MIN_STEPS steps breaks a constraint.
#   bash scripts/b4lc_speeds.sh [PARTICLES] [ITERATIONS] [SEED] [SPEEDS…]
# writes out/b4lc/speeds/v<V>/ (log, best.yaml) and docs/b4lc/speeds_v<V>.yaml; then
#   python3 scripts/b4lc_speed_fit.py docs/b4lc/speeds_v*.yaml
set -euo pipefail
cd "$(dirname "$0")/.."
particles=${1:-16}
iterations=${2:-14}
seed=${3:-1}
shift $(( $# < 3 ? $# : 3 ))
speeds=("$@")
[ ${#speeds[@]} -gt 0 ] || speeds=(0.625 0.875 1.125 1.375 1.625)
spinet=${SPINET:-target/release/spinet}
duration=${DURATION:-16s}
min_steps=${MIN_STEPS:-35}
objective=${OBJECTIVE:-"$(cat scripts/b4lc_objective22.txt)"}
for v in "${speeds[@]}"; do
  out=out/b4lc/speeds/v$v
  # ranges: result 1's widened downwards (T's) and upwards (amplitudes) for the speed range,
  # the T's of each pattern kept ordered by disjoint ranges
  nice -n 10 "$spinet" optimize networks/b4lc.yaml --method pso --set "v_cmd=$v" \
    --param "propel_amp=20 N·m:60 N·m" --param "propel_t1=100 ms:260 ms" \
    --param "propel_t2=265 ms:400 ms" --param "propel_t3=405 ms:560 ms" \
    --param "lift_amp=-140 N·m:-60 N·m" --param "lift_t1=20 ms:90 ms" \
    --param "lift_t2=100 ms:245 ms" --param "lift_t3=250 ms:400 ms" \
    --param "wa_amp=-40 N·m:-5 N·m" --param "wa_t1=20 ms:70 ms" \
    --param "wa_t2=75 ms:140 ms" --param "wa_t3=145 ms:260 ms" \
    --minimize "$objective" \
    --constraint "robot.steps>=$min_steps" \
    --duration "$duration" --particles "$particles" --iterations "$iterations" --seed "$seed" \
    --jobs 2 --out "$out"
  cp "$out/best.yaml" "docs/b4lc/speeds_v$v.yaml"
done
