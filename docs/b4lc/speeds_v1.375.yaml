# spinet optimize networks/b4lc.yaml: min 1.594e-4*robot.ankle_torque_cycle + 8.207e-5*robot.hip_torque_cycle + 1.3750*robot.xcom_path_cycle + 59.86*robot.speed_sq_error + 0.8059*robot.speed_dev_pct = 24.297607 after 14 iterations of 20 particles (PSO)
propel_amp: 25.618797109096384 N·m
propel_t1: 128.3489564950024 ms
propel_t2: 277.0111299401691 ms
propel_t3: 424.3397858003478 ms
lift_amp: -126.89271121326516 N·m
lift_t1: 45.75190354049345 ms
lift_t2: 239.33499368207814 ms
lift_t3: 272.5671184219943 ms
wa_amp: -5.0 N·m
wa_t1: 55.682115362598225 ms
wa_t2: 103.61678162224203 ms
wa_t3: 198.6139185353119 ms
psi0: 0.11555986419348278 rad
place_kv: 0.1 rad·s/m
place_kd: 0.5045275012282668 rad/m
fv_gain: -57.89164979700724 N
propel_com: 5.4691549190957485 cm
trunk_lean: -0.06252435882958142 rad
# searched with the push-recovery reflexes off (scripts pass docs/b4lc/push_untrained.yaml), so they stay off:
push_recovery.hip.w0: 0
push_recovery.hip.w1: 0
push_recovery.hip.w2: 0
push_recovery.hip.w3: 0
push_recovery.hip.w4: 0
push_recovery.knee.w0: 0
push_recovery.knee.w1: 0
push_recovery.knee.w2: 0
push_recovery.knee.w3: 0
push_recovery.knee.w4: 0
push_recovery.ankle.w0: 0
push_recovery.ankle.w1: 0
push_recovery.ankle.w2: 0
push_recovery.ankle.w3: 0
push_recovery.ankle.w4: 0
