# spinet optimize networks/b4lc.yaml: min 1.594e-4*robot.ankle_torque_cycle + 8.207e-5*robot.hip_torque_cycle + 1.3750*robot.xcom_path_cycle + 59.86*robot.speed_sq_error + 0.8059*robot.speed_dev_pct = 13.075419 after 10 iterations of 12 particles (PSO)
# stage 4 of scripts/b4lc_speed_steps.sh 12 10 4 1.3 1.375 1.5 1.5 (a second stage at 1.5 m/s, WIDTH=0.075: v1.5.yaml ± 7.5 % of each range of scripts/b4lc_ranges.txt): seed 4, 12 × 10 rollouts of 60 s, from the walk of stage 3 (… v1.375, then v1.5 for 15 s each); its 60 s check: no fall, 1.354 m/s (−9.7 %)
brain.v_cmd.value: 1.500008919514912
propel_amp: 37.179520877658504 N·m
propel_t1: 144.4343543837751 ms
propel_t2: 292.8103273399474 ms
propel_t3: 412.9934527891381 ms
lift_amp: -116.07956485975232 N·m
lift_t1: 59.00702954697461 ms
lift_t2: 182.1924402794717 ms
lift_t3: 360.23495784362035 ms
wa_amp: -19.483990288799042 N·m
wa_t1: 31.14141337703383 ms
wa_t2: 100.18743990356846 ms
wa_t3: 167.33386610243576 ms
psi0: 0.09719932550719393 rad
place_kv: 0.17548760297565896 rad·s/m
place_kd: 0.5953850083165256 rad/m
fv_gain: -174.56667537733975 N
propel_com: 7.506431222908056 cm
trunk_lean: -0.030031228467413226 rad
