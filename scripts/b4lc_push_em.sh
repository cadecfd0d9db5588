#!/usr/bin/env bash
# Issue 16, result 3: EM-based RL (seed 000, L780–L800 and L863–L876) of the B4LC biped's
# push-recovery reflexes. Three RBF policies of the CoM's forward overspeed (networks/b4lc.yaml,
# group push_recovery: stance hip Y, knee and ankle Y torques, five weights each) are learnt
# with the seed's reward over a series of pushes from behind.
#   bash scripts/b4lc_push_em.sh [ITERATIONS [SEED]]   (OUT, FORCE, JOBS, RANGE, SIGMA, PERIOD, DURATION)
# Each rollout starts from the walk's state at 19.9 s (one warm-up, `--from`) and walks DURATION
# s (30) with a FORCE N (300), 0.1 s push from behind every PERIOD s (3.058: 10 pushes, each at
# a different moment of the stride, 3.058 s being 5.2 strides). The return is R = ∫ r dt from the
# first push, r = exp(−½((v − v_cmd)/σ_s)² − ½(v_y/σ_l)²); a fall ends the rollout and keeps
# the return earned until then (`--score-falls`), so surviving more pushes scores more.
# The warm-up walks untrained (docs/b4lc/push_untrained.yaml: every weight 0), as it did when
# the network's default θ (docs/b4lc/push_em_theta.yaml) was learnt; θ₀ = 0, the ranges' middle.
# Writes OUT/theta.yaml (θ after the last update; a --set-file) and OUT/best.yaml.
set -euo pipefail
cd "$(dirname "$0")/.."
iterations=${1:-30}
seed=${2:-1}
out=${OUT:-out/b4lc_push_em}
force=${FORCE:-300}
range=${RANGE:-150}
spinet=${SPINET:-target/release/spinet}
params=()
for joint in hip knee ankle; do
  for w in 0 1 2 3 4; do params+=(--param "push_recovery.$joint.w$w=-$range:$range"); done
done
"$spinet" optimize networks/b4lc.yaml --method em "${params[@]}" \
  --maximize push_recovery.return.y --score-falls --set-file docs/b4lc/push_untrained.yaml \
  --set "push_x=$force" --set "push_period=${PERIOD:-3.058}s" \
  --from 19.9s --duration "${DURATION:-30}s" \
  --iterations "$iterations" --rollouts-per-iteration 8 --best 4 --sigma "${SIGMA:-0.05}" --sigma-decay 0.95 \
  --seed "$seed" --jobs "${JOBS:-2}" --out "$out" ${EXTRA:-}
