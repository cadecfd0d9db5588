# The `--at` changes of a B4LC speed ramp, one per line, for scripts/b4lc_ramp.sh and
# scripts/b4lc_speed_steps.sh (so that a search's warm-up is the ramp the other walks):
#   awk -v v0=V0 -v v1=V1 -v t0=T0 -v t1=T1 [-v dt=0.5] [-v end=T] [-v down=1 -v hold=H]
#       [-v above=FILE [-v over=1.25]] -f scripts/b4lc_ramp_items.awk
# v_cmd from v0 at t0 s to v1 at t1 s in steps of dt s, only those before `end` s; with down=1
# back to v0 over the same time after holding v1 for `hold` s; with `above`, that set-file in
# force from the first step up whose command exceeds `over` m/s (exit 2 if none does).
BEGIN {
  if (dt == "") dt = 0.5
  if (over == "") over = 1.25
  n = int((t1 - t0) / dt + 0.5)
  for (i = 1; i <= n; i++)
    if (end == "" || t0 + i * dt < end) printf "%.4f s:v_cmd=%.5f\n", t0 + i * dt, v0 + (v1 - v0) * i / n
  if (down) for (i = 1; i <= n; i++) printf "%.4f s:v_cmd=%.5f\n", t1 + hold + i * dt, v1 + (v0 - v1) * i / n
  if (above != "") {
    for (i = 1; i <= n; i++) if (v0 + (v1 - v0) * i / n > over) { printf "%.4f s:@%s\n", t0 + i * dt, above; exit }
    print "ABOVE: the ramp never exceeds " over " m/s" > "/dev/stderr"
    exit 2
  }
}
