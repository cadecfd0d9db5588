# spinet optimize networks/b4lc.yaml: min 1.594e-4*robot.ankle_torque_cycle + 8.207e-5*robot.hip_torque_cycle + 1.3750*robot.xcom_path_cycle + 59.86*robot.speed_sq_error + 0.8059*robot.speed_dev_pct = 30.681871 after 14 iterations of 20 particles (PSO)
propel_amp: 37.222885703588496 N·m
propel_t1: 148.3691895840712 ms
propel_t2: 265.0 ms
propel_t3: 460.94276211917713 ms
lift_amp: -111.19166309116103 N·m
lift_t1: 73.9343671098935 ms
lift_t2: 108.12378766821244 ms
lift_t3: 348.6376309014539 ms
wa_amp: -5.024353974735924 N·m
wa_t1: 32.33032303283769 ms
wa_t2: 88.88613885608869 ms
wa_t3: 186.01964926577074 ms
psi0: 0.06012074501925821 rad
place_kv: 0.20105939933037592 rad·s/m
place_kd: 0.3645649156618315 rad/m
fv_gain: -56.9841434423337 N
propel_com: 8.296123847162196 cm
trunk_lean: -0.022672236871221316 rad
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
