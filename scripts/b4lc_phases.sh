#!/usr/bin/env bash
# One leg's walking phases in a B4LC trace (the default `spinet run … --plot DIR` trace.csv, or
# the walk/trace.csv that the speed scripts write): per phase, its mean duration and the hip Y
# and knee angles on entering it, over the phase changes between T0 and T1 s.
#   bash scripts/b4lc_phases.sh TRACE.csv T0 T1 [l|r]
# Shows where the swing's time goes and how the leg arrives at the strike (phase 1 entry =
# the strike: the knee still flexed there means the foot lands under the hip, a short step).
set -euo pipefail
trace=$1 t0=$2 t1=$3 side=${4:-l}
leg=$([ "$side" = l ] && echo left || echo right)
awk -F, -v t0="$t0" -v t1="$t1" -v s="$side" -v leg="$leg" '
  NR == 1 { for (i = 1; i <= NF; i++) { if ($i == "time") ct = i; if ($i == "robot.q_" s "_knee") ck = i
              if ($i == "robot.q_" s "_hip_y") ch = i; if ($i == "walking_phase." leg ".phase") cp = i }
            if (!ct || !ck || !ch || !cp) { print "b4lc_phases: the trace lacks time, robot.q_" s "_knee, robot.q_" s "_hip_y or walking_phase." leg ".phase" > "/dev/stderr"; exit 2 }
            next }
  $ct >= t0 && $ct <= t1 {
    p = $cp
    if (p != prev) {
      if (prev != "" && seen) { d[prev] += $ct - start; n[prev]++ }
      if (prev != "") { seen = 1; k[p] += $ck; h[p] += $ch; m[p]++ }
      start = $ct
    }
    prev = p
  }
  END {
    names[0] = "1 weight acceptance"; names[1] = "2 loading / propulsion"; names[2] = "3 double support"
    names[3] = "4 swing"; names[4] = "5 terminal swing"
    printf "%-24s %10s %12s %12s\n", "phase (" leg ")", "duration", "knee entry", "hip_y entry"
    for (q = 0; q < 5; q++) if (m[q])
      printf "%-24s %8.3f s %8.3f rad %8.3f rad\n", names[q], n[q] ? d[q] / n[q] : 0, k[q] / m[q], h[q] / m[q]
  }' "$trace"
