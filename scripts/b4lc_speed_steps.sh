#!/usr/bin/env bash
# Issue 16, result 2, the upper range by continuation: PSO of the 18 gait parameters at speeds
# that rise in small stages, each stage's search centred on the stage before's best point and
# started from a walk that already runs it.
#
#   bash scripts/b4lc_speed_steps.sh [PARTICLES] [ITERATIONS] [SEED] [SPEEDS…]
#
# The walk every rollout of stage k starts from (`optimize --from`, changes by `--at`): the fit
# (docs/b4lc/speeds_fit.yaml) at v_cmd 1.25 m/s for 25 s, then each earlier stage's best point
# at its own speed for HOLD (15 s) in turn. Stage k's rollouts then run its speed and their own
# 18 values for DURATION (30 s). The ranges are the stage before's best ± WIDTH (0.15) of
# scripts/b4lc_ranges.txt's ranges, kept apart where a pattern's T1 < T2 < T3 must hold; the
# first stage is centred on the fit at 1.25 m/s. Objective and constraint as b4lc_speeds.sh.
# Writes out/b4lc/speed_steps/v<V>/ (log, best.yaml, and walk.txt: that stage's best walked
# 60 s after the same warm-up, its 5 s windows' speed and the plant's falls and gait figures).
# A stage whose best.yaml is already there is not searched again (the chain goes on from it), so
# a run can be continued with more speeds, or a stage redone by deleting its folder.
# RAMP=1 starts the chain from the fit's ramp instead: v_cmd 0.625 m/s, up to 1.25 m/s over
# 10–70 s (changes every 0.5 s, as scripts/b4lc_ramp.sh 0.625 1.25 10 70), 10 s at 1.25 m/s, the
# first stage at 80 s; it writes out/b4lc/ramp_steps/ (committed points: docs/b4lc/ramp_steps).
# RAMP="V0 V1 T0 T1" is another ramp, HOLD0 the time at V1 before the first stage (10 s), ABOVE
# a set-file in force from the ramp's first step above 1.25 m/s, CENTRE="FILE V" the fit the
# first stage is centred on and its speed (docs/b4lc/speeds_fit.yaml 1.25), ROOT the output folder.
# BEST=docs/b4lc/steps takes every stage's point from that folder's v<V>[_n].yaml (the committed
# ones) and only walks the chain and its 60 s checks (~45 s per stage).
# Measured (seed 1, 12 × 10, DURATION=60s): docs/b4lc.md, "Upward by continuation" (from
# standing) and "Upward from the ramp" (RAMP).
set -euo pipefail
cd "$(dirname "$0")/.."
particles=${1:-12}
iterations=${2:-10}
seed=${3:-1}
shift $(( $# < 3 ? $# : 3 ))
speeds=("$@")
[ ${#speeds[@]} -gt 0 ] || speeds=(1.3 1.35 1.4 1.45 1.5 1.55 1.6 1.625)
spinet=${SPINET:-target/release/spinet}
duration=${DURATION:-30s}
hold=${HOLD:-15}
width=${WIDTH:-0.15}
objective=${OBJECTIVE:-"$(cat scripts/b4lc_objective22.txt)"}
root=out/b4lc/speed_steps
[ -z "${RAMP:-}" ] || root=out/b4lc/ramp_steps
root=${ROOT:-$root}
mkdir -p "$root"
# The first stage's centre: the fit in FILE at V m/s.
read -r centre_fit centre_v <<< "${CENTRE:-docs/b4lc/speeds_fit.yaml 1.25}"

# NAME=LO:HI of the 18, as scripts/b4lc_speeds.sh searches them from standing.
ranges=$(grep -v '^#' scripts/b4lc_ranges.txt)

# The 18 values of that fit at that speed, `name: value unit` lines.
python3 - "$centre_fit" "$centre_v" > "$root/start.yaml" <<'EOF'
import re, sys
at = float(sys.argv[2])
for line in open(sys.argv[1]):
    m = re.match(r'(\w+): "(\S+) (\S+) ([+-]) (\S+) \S+ \* \$v_cmd"', line)
    if m:
        name, a, unit, sign, b = m.groups()
        v = float(a) + (1 if sign == "+" else -1) * float(b) * at
        print(f"{name}: {v!r} {unit}")
EOF

# --param options centred on the values in $1, one per line.
centred() {
  RANGES="$ranges" WIDTH="$width" python3 - "$1" <<'EOF'
import os, re, sys
best = {}
for line in open(sys.argv[1]):
    m = re.match(r'(\w+): (\S+)', line)
    if m and not line.startswith('#'):
        best[m.group(1)] = float(m.group(2))
rows = []
for r in os.environ["RANGES"].splitlines():
    name, span = r.split("=")
    lo, hi = span.split(":")
    unit = lo.split()[1]
    rows.append((name, float(lo.split()[0]), float(hi.split()[0]), unit))
w = float(os.environ["WIDTH"])
for name, lo, hi, unit in rows:
    c = best[name]
    h = w * (hi - lo)
    # T1 < T2 < T3 of one pattern: no range reaches past the midpoint to its neighbour.
    m = re.match(r'(\w+)_t(\d)$', name)
    if m:
        for d in (-1, 1):
            n = f"{m.group(1)}_t{int(m.group(2)) + d}"
            if n in best:
                h = min(h, 0.45 * abs(best[n] - c))
    print(f"--param\n{name}={c - h!r} {unit}:{c + h!r} {unit}")
EOF
}

warm=(--set v_cmd=1.25 --set-file docs/b4lc/speeds_fit.yaml)
t=25
if [ -n "${RAMP:-}" ]; then
  # The fit's ramp instead (as scripts/b4lc_ramp.sh V0 V1 T0 T1): v_cmd V0 until T0 s, up to V1
  # by T1 s in changes every 0.5 s, then HOLD0 s at V1 before the first stage; the changes from
  # the first stage's start on are left out (they would be the rollouts' own). ABOVE=FILE puts
  # that set-file in force from the first change above 1.25 m/s, as b4lc_ramp.sh does.
  [ "$RAMP" != 1 ] || RAMP="0.625 1.25 10 70"
  read -r v0 v1 t0 t1 <<< "$RAMP"
  t=$(awk -v a="$t1" -v h="${HOLD0:-10}" 'BEGIN { print a + h }')
  warm=(--set "v_cmd=$v0" --set-file docs/b4lc/speeds_fit.yaml)
  items=$(awk -v v0="$v0" -v v1="$v1" -v t0="$t0" -v t1="$t1" -v end="$t" -v above="${ABOVE:-}" \
    -f scripts/b4lc_ramp_items.awk)
  while read -r at; do warm+=(--at "$at"); done <<< "$items"
fi
changes=()
centre=$root/start.yaml
seen=()
for v in "${speeds[@]}"; do
  # a speed given again is a further stage at it, centred on the last: v<V>_2, v<V>_3, …
  name=v$v
  seen+=("$v")
  n=$(printf '%s\n' "${seen[@]}" | grep -cxF "$v")
  [ "$n" = 1 ] || name=v${v}_$n
  out=$root/$name
  echo "== stage $name (v_cmd $v m/s), from the walk at $t s"
  mapfile -t params < <(centred "$centre")
  if [ -n "${BEST:-}" ]; then
    mkdir -p "$out"
    cp "$BEST/$name.yaml" "$out/best.yaml"
  elif [ -f "$out/best.yaml" ]; then
    echo "$name: $out/best.yaml is there, reused (delete it to search this stage again)"
  else
    nice -n 10 "$spinet" optimize networks/b4lc.yaml --method pso "${warm[@]}" "${changes[@]}" \
      --from "${t}s" --param "brain.v_cmd.value=$v:$(awk -v v="$v" 'BEGIN { print v + 1e-5 }')" \
      "${params[@]}" --minimize "$objective" --constraint "robot.steps>=35" \
      --duration "$duration" --particles "$particles" --iterations "$iterations" --seed "$seed" \
      --jobs 2 --out "$out"
  fi
  "$spinet" run networks/b4lc.yaml "${warm[@]}" "${changes[@]}" --at "$t s:@$out/best.yaml" \
    --duration "$(( t + 60 ))s" --plot "$out/walk" --trace-every 10 > "$out/walk.txt"
  awk -F, -v from="$t" 'NR == 1 { for (i = 1; i <= NF; i++) { if ($i == "time") ct = i; if ($i == "robot.com_vx") cv = i } next }
    $ct >= from { w = int(($ct - from) / 5); n[w]++; v[w] += $cv; if (w > last) last = w }
    END { for (w = 0; w <= last; w++) if (n[w] > 0) { printf "%3d-%3d s after the change  speed %.3f\n", 5 * w, 5 * w + 5, v[w] / n[w]; s += v[w] / n[w]; k++ }
          if (k) printf "mean of the %d windows %.3f\n", k, s / k }' "$out/walk/trace.csv" | tee -a "$out/walk.txt"
  grep -E '^robot: (falls|fall_time|steps|step_length_mean|step_length_left|step_length_right|step_time_mean) ' "$out/walk.txt" || true
  changes+=(--at "$t s:@$out/best.yaml")
  t=$(( t + hold ))
  centre=$out/best.yaml
done
