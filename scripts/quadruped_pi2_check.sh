#!/usr/bin/env bash
# The learned gaits of `scripts/quadruped_pi2.sh` checked for long: each stage's θ, from the
# last stage back, run for CHECK (80 s) at its stage's value; prints every stage tried and
# stops at the first that walks the whole run without a fall (docs/rabbit.md "PI²-WG").
#
#   bash scripts/quadruped_pi2_check.sh SCENARIO...   (push-60, push+80, slope-15, slope+15)
set -euo pipefail
cd "$(dirname "$0")/.."
CHECK=${CHECK:-80s}
OUT=${OUT:-out/quadruped_pi2}
[ -n "${NO_BUILD:-}" ] || cargo build --release --quiet
SPINET=target/release/spinet
# As scripts/quadruped_pi2.sh's runs were made (LEAN, PUSH_KNOWN).
COMMON=(--set "lean=${LEAN:-0 rad}" --set "push_known=${PUSH_KNOWN:-1}")

for name in "$@"; do
  case $name in
    push-60) err=E1 mu=0.75 ;;
    push+80) err=E2 mu=0.75 ;;
    slope-15) err=E3 mu=0.6 ;;
    slope+15) err=E3 mu=0.75 ;;
    *) echo "unknown scenario $name" >&2; exit 2 ;;
  esac
  dir=$OUT/$name
  for k in $(ls "$dir" | sed -n 's/^stage\([0-9]*\)$/\1/p' | sort -rn); do
    [ -f "$dir/stage$k/theta.yaml" ] && [ -f "$dir/stage$k/from" ] || continue
    value=$(cut -d' ' -f1 "$dir/stage$k/from" | sed -E 's/([0-9])([A-Za-z]+)$/\1 \2/')
    out=$("$SPINET" run networks/quadruped.yaml --duration "$CHECK" --no-plot "${COMMON[@]}" --set "$value" \
      --set "friction=$mu" --set-file "scripts/quadruped_pi2/$err.yaml" \
      --set-file "$dir/stage$k/theta.yaml" 2>&1) || true
    echo "$name stage $k, $value: $(grep -E '^robot: (b1_steps|b2_steps|b1_speed|b2_speed|b1_mu_required|b1_peak_torque_between_impacts|b1_fall_time|b2_fall_time|falls) =' <<<"$out" | sed 's/robot: //' | tr '\n' ' ')"
    grep -q '^robot: falls = 0$' <<<"$out" && break
  done
done
