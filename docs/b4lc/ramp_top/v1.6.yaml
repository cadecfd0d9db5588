# spinet optimize networks/b4lc.yaml: min 1.594e-4*robot.ankle_torque_cycle + 8.207e-5*robot.hip_torque_cycle + 1.3750*robot.xcom_path_cycle + 59.86*robot.speed_sq_error + 0.8059*robot.speed_dev_pct = 7.25144 after 10 iterations of 12 particles (PSO)
# the continuous ramp held at 1.6 m/s: RAMP="0.625 1.575 10 105" HOLD0=0 ABOVE=docs/b4lc/ramp_steps/fit.yaml CENTRE="docs/b4lc/ramp_steps/fit.yaml 1.6" ROOT=out/b4lc/ramp_top DURATION=60s scripts/b4lc_speed_steps.sh 12 10 1 1.6 (docs/b4lc.md "Upward from the ramp"): seed 1, 12 × 10 rollouts of 60 s, each from the fits ramped 0.625 → 1.575 m/s over 10–105 s (docs/b4lc/speeds_fit.yaml, docs/b4lc/ramp_steps/fit.yaml above 1.25 m/s), centred on ramp_steps/fit.yaml at 1.6 m/s ± 15 % of each range; 108 of 120 fell; its 60 s check: no fall, 1.531 m/s (−4.3 %)
brain.v_cmd.value: 1.6000033754362992
propel_amp: 52.40498814692877 N·m
propel_t1: 237.32725972621395 ms
propel_t2: 259.4361047975891 ms
propel_t3: 416.3310169566488 ms
lift_amp: -82.17887083049334 N·m
lift_t1: 61.55424000226405 ms
lift_t2: 190.1032167016168 ms
lift_t3: 268.37644765465086 ms
wa_amp: -27.27649675419314 N·m
wa_t1: 20.205953194717445 ms
wa_t2: 106.10902365337638 ms
wa_t3: 157.9639723809929 ms
psi0: -0.03261283151794928 rad
place_kv: 0.256975334903055 rad·s/m
place_kd: 0.42483583539035996 rad/m
fv_gain: -71.78706084826364 N
propel_com: 7.216116158573326 cm
trunk_lean: -0.03494098443146524 rad
