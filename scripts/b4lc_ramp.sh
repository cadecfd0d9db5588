#!/usr/bin/env bash
# Issue 16, result 2: the fitted B4LC network (docs/b4lc/speeds_fit.yaml: the 18 motor-pattern and
# placement parameters as functions of v_cmd) follows a speed ramp while it walks.
#   bash scripts/b4lc_ramp.sh [V0 V1 T0 T1 [DURATION [STEP]]]
# v_cmd is V0 until T0 s, moves linearly to V1 by T1 s in `--at` changes every STEP s (each change
# recompiles the network with the new v_cmd and writes every bindable parameter it moves —
# the motor patterns' T1–T3 take effect at their next trigger), then holds V1. With
# DOWN=1 it comes back to V0 over the same time after holding V1 for HOLD s (default 10).
# FIT= (empty) runs the hand-tuned network instead of the fit, for comparison.
# ABOVE=docs/b4lc/steps/fit.yaml puts that set-file's expressions in force (an `--at` change)
# from the first step whose command exceeds SWITCH m/s (default 1.25) on the way up.
# Prints, per 5 s window of the plant's trace, the mean command and the CoM's mean forward
# speed (robot.com_vx) with the error, then the plant's falls. EXTRA adds options; OUT sets
# the output folder (default out/b4lc_ramp).
set -euo pipefail
cd "$(dirname "$0")/.."
v0=${1:-0.625} v1=${2:-1.25} t0=${3:-10} t1=${4:-70}
step=${6:-0.5}
hold=${HOLD:-10}
down=${DOWN:-0}
span=$(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }')
default_end=$(awk -v b="$t1" -v h="$hold" -v s="$span" -v d="$down" 'BEGIN { print b + h + d * (s + h) }')
duration=${5:-${default_end}s}
spinet=${SPINET:-target/release/spinet}
fit=${FIT-docs/b4lc/speeds_fit.yaml}   # FIT= (empty): the hand-tuned network
out=${OUT:-out/b4lc_ramp}
# (set -e stops here if ABOVE is given and the ramp never exceeds SWITCH)
items=$(awk -v v0="$v0" -v v1="$v1" -v t0="$t0" -v t1="$t1" -v dt="$step" -v hold="$hold" -v down="$down" \
  -v above="${ABOVE:-}" -v over="${SWITCH:-1.25}" -f scripts/b4lc_ramp_items.awk)
ats=()
while read -r at; do ats+=(--at "$at"); done <<< "$items"
mkdir -p "$out"
# shellcheck disable=SC2086
"$spinet" run networks/b4lc.yaml ${fit:+--set-file "$fit"} --set "v_cmd=$v0" \
  --duration "$duration" --plot "$out" "${ats[@]}" ${EXTRA:-} > "$out/report.txt" 2> "$out/stderr.txt"
awk -F, -v t0="$t0" '
  NR == 1 { for (i = 1; i <= NF; i++) { if ($i == "time") ct = i; if ($i == "robot.com_vx") cv = i; if ($i == "brain.v_cmd.y") cc = i } next }
  { w = int($ct / 5); n[w]++; v[w] += $cv; c[w] += $cc; if (w > last) last = w }
  END {
    printf "%8s %10s %10s %8s\n", "window", "v_cmd", "speed", "error"
    for (w = 0; w <= last; w++) if (n[w] > 0)
      printf "%3d-%3d s %10.3f %10.3f %7.1f%%\n", 5 * w, 5 * w + 5, c[w] / n[w], v[w] / n[w], (c[w] > 0 ? 100 * (v[w] - c[w]) / c[w] : 0)
    # From T0 on: how the speed follows the command (least-squares slope, correlation) and
    # its error (RMS over the windows, how many within 10 %).
    for (w = 0; w <= last; w++) if (n[w] > 0 && 5 * w >= t0) {
      x = c[w] / n[w]; y = v[w] / n[w]; e = (y - x) / x
      N++; sx += x; sy += y; sxx += x * x; sxy += x * y; syy += y * y; se += e * e; if (e * e <= 0.01) k++
    }
    if (N > 2 && N * sxx > sx * sx && N * syy > sy * sy)
      printf "from %s s: speed per command %.2f, correlation %.2f, RMS error %.1f%%, %d of %d windows within 10%%\n",
        t0, (N * sxy - sx * sy) / (N * sxx - sx * sx), (N * sxy - sx * sy) / sqrt((N * sxx - sx * sx) * (N * syy - sy * sy)), 100 * sqrt(se / N), k, N
  }' "$out/trace.csv"
grep -E '^robot: (falls|fall_time|steps|distance) ' "$out/report.txt" || true
