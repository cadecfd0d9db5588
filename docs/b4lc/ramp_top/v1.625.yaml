# spinet optimize networks/b4lc.yaml: min 1.594e-4*robot.ankle_torque_cycle + 8.207e-5*robot.hip_torque_cycle + 1.3750*robot.xcom_path_cycle + 59.86*robot.speed_sq_error + 0.8059*robot.speed_dev_pct = 7.878727 after 10 iterations of 12 particles (PSO)
# the top of the continuous ramp: RAMP="0.625 1.575 10 105" HOLD0=0 ABOVE=docs/b4lc/ramp_steps/fit.yaml CENTRE="docs/b4lc/ramp_steps/fit.yaml 1.625" ROOT=out/b4lc/ramp_top DURATION=60s scripts/b4lc_speed_steps.sh 12 10 1 1.625 (docs/b4lc.md "Upward from the ramp"): seed 1, 12 × 10 rollouts of 60 s, each from the fits ramped 0.625 → 1.575 m/s over 10–105 s (docs/b4lc/speeds_fit.yaml, docs/b4lc/ramp_steps/fit.yaml above 1.25 m/s), centred on ramp_steps/fit.yaml at 1.625 m/s ± 15 % of each range; 116 of 120 fell; its 60 s check: no fall, 1.524 m/s (−6.2 %)
brain.v_cmd.value: 1.6250028852485052
propel_amp: 55.439580445691114 N·m
propel_t1: 237.24693268681122 ms
propel_t2: 243.29248174512537 ms
propel_t3: 408.65020064824853 ms
lift_amp: -80.90633282918857 N·m
lift_t1: 58.39658409324866 ms
lift_t2: 192.33146202328703 ms
lift_t3: 295.8698176282466 ms
wa_amp: -29.20378474067135 N·m
wa_t1: 15.772896031111394 ms
wa_t2: 105.59595737765102 ms
wa_t3: 164.79833734554055 ms
psi0: 0.005193749999999955 rad
place_kv: 0.23587795390797506 rad·s/m
place_kd: 0.41941311671485365 rad/m
fv_gain: -91.2212506112143 N
propel_com: 7.595197144239178 cm
trunk_lean: -0.041226818361864294 rad
