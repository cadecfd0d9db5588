#!/usr/bin/env bash
# Issue 16, result 1: PSO of B4LC's motor-pattern parameters (Leg Propel, Lift Leg, Weight
# Acceptance: amplitude, T1, T2, T3 each) for seed 000's four fitness terms on even ground.
# Objective (minimised): each term divided by its value for the hand-tuned network over the same
# 13 s rollout (so the start scores 4.0):
#   f4 energy    ankle_torque_cycle / 5955 + hip_torque_cycle / 11870   (Σ|τ| per stride)
#   f2 stability xcom_path_cycle / 0.715                                 (accumulated ΔXcoM)
#   f3 speed     speed_sq_error / 0.0226                                 (∫(V_ref − V)²dt / T)
#   f1 s_w       a fall fails the rollout; fewer than 30 steps in 13 s breaks a constraint
# Then: spinet run networks/b4lc.yaml --set-file docs/b4lc/pso_seed1.yaml --duration 60s
#   bash scripts/b4lc_pso.sh [PARTICLES] [ITERATIONS] [SEED] [NAME] [EXTRA spinet options…]
# (NAME, default pso_seed<SEED>: out/b4lc/NAME and docs/b4lc/NAME.yaml; e.g. a speed:
#   bash scripts/b4lc_pso.sh 16 14 1 pso_v0.8 --set v_cmd=0.8)
set -euo pipefail
cd "$(dirname "$0")/.."
particles=${1:-16}
iterations=${2:-14}
seed=${3:-1}
name=${4:-pso_seed$seed}
shift $(( $# < 4 ? $# : 4 ))
out=out/b4lc/$name
spinet=${SPINET:-target/release/spinet}
# The 13 s objective above; DURATION, OBJECTIVE and MIN_STEPS replace it, e.g. the 22 s variant
# with a mean-speed term (two 10 s windows; each term normalised on the hand-tuned network):
#   DURATION=22s MIN_STEPS=55 OBJECTIVE="$(cat scripts/b4lc_objective22.txt)" \
#     bash scripts/b4lc_pso.sh 16 14 1 pso22_seed1
duration=${DURATION:-13s}
min_steps=${MIN_STEPS:-30}
objective=${OBJECTIVE:-'1.679e-4*robot.ankle_torque_cycle + 8.425e-5*robot.hip_torque_cycle + 1.3985*robot.xcom_path_cycle + 44.25*robot.speed_sq_error'}
# The motor patterns are searched on the network without its push-recovery reflexes (as when
# the committed points were found); the set-file written keeps them off.
nice -n 10 "$spinet" optimize networks/b4lc.yaml --method pso --set-file docs/b4lc/push_untrained.yaml \
  --param "propel_amp=23 N·m:43 N·m" --param "propel_t1=140 ms:260 ms" \
  --param "propel_t2=270 ms:400 ms" --param "propel_t3=410 ms:560 ms" \
  --param "lift_amp=-120 N·m:-65 N·m" --param "lift_t1=25 ms:90 ms" \
  --param "lift_t2=130 ms:245 ms" --param "lift_t3=255 ms:400 ms" \
  --param "wa_amp=-35 N·m:-5 N·m" --param "wa_t1=25 ms:70 ms" \
  --param "wa_t2=75 ms:140 ms" --param "wa_t3=150 ms:260 ms" \
  --minimize "$objective" \
  --constraint "robot.steps>=$min_steps" \
  --duration "$duration" --particles "$particles" --iterations "$iterations" --seed "$seed" \
  --jobs 2 --out "$out" "$@"
{ cat "$out/best.yaml"; echo "# searched with the push-recovery reflexes off (scripts pass docs/b4lc/push_untrained.yaml), so they stay off:"
  grep '^push_recovery\.' docs/b4lc/push_untrained.yaml; } > "docs/b4lc/$name.yaml"
