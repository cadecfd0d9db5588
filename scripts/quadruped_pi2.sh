#!/usr/bin/env bash
# Seed 001's Table 4 scenarios on the decomposed quadruped, learned by `spinet optimize
# --method pi2` (docs/rabbit.md "PI²-WG"), then checked by a long run in the physics world.
#
#   bash scripts/quadruped_pi2.sh SCENARIO...     (default: all four)
#   bash scripts/quadruped_pi2.sh curves          (learning curve of the first stage, 10 runs)
#
# Scenarios (the seed's, l. 407): push-60 (flat, μ 0.75, −60 N, E1), push+80 (flat, μ 0.75,
# +80 N, E2), slope-15 (−15°, μ 0.6, E3), slope+15 (+15°, μ 0.75, E3). The seed learned each
# from its initial gait; here a scenario is reached by continuation: PI² runs at a fraction of
# the force or slope, starting from the flat gait, and each next stage starts from the θ the
# last one learned (docs/rabbit.md says why); the continuation stops at the first stage whose θ
# falls. Environment: UPDATES (per stage, 30), DURATION (per rollout, 8s), CHECK (the final
# runs, 80s), JOBS (2), OUT (out/quadruped_pi2), FRESH (learn stages again that exist),
# NO_BUILD (use the release binary as it is, e.g. while a test run holds cargo's lock),
# RETRY (how often a stage whose θ fell is approached again through the halfway value, 2),
# LEAN (the controllers' torso lean, `lean` of quadruped.yaml, e.g. `0.8 rad`; 0), FIRST (the
# first stage's force in N or slope in deg; 10 or 1.5), STEP (between stages; 5 or 1.5), START
# (a θ set-file the first stage learns from instead of the flat gait), PUSH_KNOWN (1: the
# controllers' model includes the push, the seed's reading; 0: as the table before Dec 2026 was
# measured), FEATURES (a set-file of the cost's feature weights, e.g.
# scripts/quadruped_pi2/features.yaml: the seed's required-friction and peak-torque features
# beside the speed; none: the speed alone), RHO and RHO_END (PI²'s ρ at a stage's start and
# after two thirds of its updates; 1e-3 and 1e-4).
set -euo pipefail
cd "$(dirname "$0")/.."
UPDATES=${UPDATES:-30}
DURATION=${DURATION:-8s}
CHECK=${CHECK:-80s}
JOBS=${JOBS:-2}
OUT=${OUT:-out/quadruped_pi2}
[ -n "${NO_BUILD:-}" ] || cargo build --release --quiet
SPINET=target/release/spinet
# Every run of a scenario gets these (quadruped.yaml's parameters).
COMMON=(--set "lean=${LEAN:-0 rad}" --set "push_known=${PUSH_KNOWN:-1}")
[ -z "${FEATURES:-}" ] || COMMON+=(--set-file "$FEATURES")

# The seed's set-up: every Bezier coefficient of both controllers; Σ_d = (2, 3, 1, 5)·ρ for
# stance hip, swing hip, stance knee, swing knee; each biped's noise projected on its phase.
PI2=(--method pi2 --minimize robot.falls --cost-rate cost.y --rho "${RHO:-1e-3}" --rho-end "${RHO_END:-1e-4}"
     --duration "$DURATION" --iterations "$UPDATES" --jobs "$JOBS")
for v in vc1 vc2; do
  for b in 1:2 2:3 3:1 4:5; do
    PI2+=(--param "$v.b${b%%:*}.coefficients[*]" --noise "$v.b${b%%:*}=${b##*:}")
  done
  PI2+=(--phase "$v.=$v.phase.s")
done

# name: the --set of each stage (the last is the scenario), and its model-error file.
# Stages of 5 N or 1.5°: a learned gait carries over to the next stage only if the step is
# small (20 N steps lost the gait: the next stage's θ fell and PI² settled on standing still).
stages() {
  case $1 in
    push-60) seq -f "push=-%gN" "${FIRST:-10}" "${STEP:-5}" 60 ;;
    push+80) seq -f "push=%gN" "${FIRST:-10}" "${STEP:-5}" 80 ;;
    slope-15) seq -f "slope=-%gdeg" "${FIRST:-1.5}" "${STEP:-1.5}" 15 ;;
    slope+15) seq -f "slope=%gdeg" "${FIRST:-1.5}" "${STEP:-1.5}" 15 ;;
    *) echo "unknown scenario $1 (push-60, push+80, slope-15, slope+15, curves)" >&2; exit 2 ;;
  esac
}
errors() {
  case $1 in push-60) echo E1 ;; push+80) echo E2 ;; *) echo E3 ;; esac
}
friction() {
  case $1 in slope-15) echo 0.6 ;; *) echo 0.75 ;; esac
}
# A stage's --set value with a space before its unit (`push=-10 N`).
spaced() { sed -E 's/([0-9])([A-Za-z]+)$/\1 \2/' <<<"$1"; }

# Does the stage's θ after its last update (theta.yaml) walk the rollout's length at the
# stage's value? (The log's θ rollouts are θ before each update; the last update can break it.)
theta_walks() {
  local dir=$1 value=$2 err=$3 mu=$4
  local out
  out=$("$SPINET" run networks/quadruped.yaml --duration "$DURATION" --no-plot "${COMMON[@]}" \
    --set "$(spaced "$value")" --set "friction=$mu" --set-file "$err" \
    --set-file "$dir/theta.yaml" 2>&1) || return 1
  grep -q '^robot: falls = 0$' <<<"$out"
}

report() {
  grep -E 'robot: (b1_steps|b2_steps|b1_speed|b2_speed|b1_mu_required|b2_mu_required|b1_peak_torque_between_impacts|b2_peak_torque_between_impacts|b1_fall_time|b2_fall_time|falls) =' "$1" |
    sed 's/robot: //' | tr '\n' ' '
}

# The value halfway between two stages (`push=-25N`, `push=-30N` → `push=-27.5N`).
halfway() {
  awk -v a="$1" -v b="$2" 'BEGIN {
    split(a, p, "="); match(p[2], /^-?[0-9.]+/); x = substr(p[2], 1, RLENGTH); unit = substr(p[2], RLENGTH + 1)
    split(b, q, "="); match(q[2], /^-?[0-9.]+/); y = substr(q[2], 1, RLENGTH)
    printf "%s=%g%s\n", p[1], (x + y) / 2, unit }'
}

scenario() {
  local name=$1 err dir prev=() k=0 reached="" retries=${RETRY:-2}
  [ -z "${START:-}" ] || prev=(--set-file "$START")
  err=scripts/quadruped_pi2/$(errors "$name").yaml
  dir=$OUT/$name
  mkdir -p "$dir"
  local queue
  read -r -a queue <<<"$(stages "$name" | tr '\n' ' ')"
  while [ ${#queue[@]} -gt 0 ]; do
    local s=${queue[0]}
    queue=("${queue[@]:1}")
    echo "== $name: stage $k, $(spaced "$s"), $(basename "$err" .yaml), μ $(friction "$name")"
    # A stage is kept only if it was learned at the same value from the same θ; else it and
    # every later stage (learned from it) are learned again.
    local from="$s $DURATION $UPDATES ${COMMON[*]} ${prev[*]}"
    if [ -f "$dir/stage$k/theta.yaml" ] && [ -z "${FRESH:-}" ] &&
      [ "$(cat "$dir/stage$k/from" 2>/dev/null)" = "$from" ]; then
      echo "(kept from an earlier run; FRESH=1 learns it again)"
    else
      local d
      for d in "$dir"/stage*; do
        if [ -d "$d" ] && [ "${d##*stage}" -ge "$k" ]; then rm -rf "$d"; fi
      done
      "$SPINET" optimize networks/quadruped.yaml "${PI2[@]}" "${COMMON[@]}" --set "$(spaced "$s")" \
        --set "friction=$(friction "$name")" --set-file "$err" "${prev[@]}" \
        --out "$dir/stage$k" | tail -1 || true
      echo "$from" > "$dir/stage$k/from"
    fi
    if [ -f "$dir/stage$k/theta.yaml" ] && theta_walks "$dir/stage$k" "$s" "$err" "$(friction "$name")"; then
      prev=(--set-file "$dir/stage$k/theta.yaml")
      reached=$s
    elif [ "$retries" -gt 0 ] && [ -n "$reached" ]; then
      # RETRY: a stage whose θ fell is approached again through the value halfway to it.
      retries=$((retries - 1))
      queue=("$(halfway "$reached" "$s")" "$s" "${queue[@]}")
      echo "-- stage $k's θ falls within $DURATION: halfway first ($retries retries left)"
    else
      echo "-- stage $k's θ falls within $DURATION: the continuation stops here"
      k=$((k + 1))
      break
    fi
    k=$((k + 1))
  done
  local target
  target=$(stages "$name" | tail -1)
  echo "== $name: reached $(spaced "${reached:-none}"); $CHECK runs (learned θ, and the flat gait)"
  local at_list=("$target")
  if [ -n "$reached" ] && [ "$reached" != "$target" ]; then
    at_list=("$reached" "$target")
  fi
  for at in "${at_list[@]}"; do
    for run in learned flat; do
      local extra=("${prev[@]}") tag
      [ "$run" = flat ] && extra=()
      tag=$run-$(tr -c 'A-Za-z0-9.+-' _ <<<"$at")
      "$SPINET" run networks/quadruped.yaml --duration "$CHECK" "${COMMON[@]}" --set "$(spaced "$at")" \
        --set "friction=$(friction "$name")" --set-file "$err" "${extra[@]}" \
        --plot "$dir/check-$tag" > "$dir/check-$tag.txt" 2>&1 || true
      echo "-- $run at $(spaced "$at"): $(report "$dir/check-$tag.txt")"
    done
  done
}

if [ "${1:-}" = curves ]; then
  # The first stage of push-60 (−10 N from the flat gait, E1) learned 10 times.
  "$SPINET" optimize networks/quadruped.yaml "${PI2[@]}" "${COMMON[@]}" --set "push=-10 N" \
    --set-file scripts/quadruped_pi2/E1.yaml --repeat 10 --out "$OUT/curves" | tail -1
  exit
fi
for name in "${@:-push-60 push+80 slope-15 slope+15}"; do
  for n in $name; do scenario "$n"; done
done
