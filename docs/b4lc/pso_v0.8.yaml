# spinet optimize networks/b4lc.yaml: min 1.679e-4*robot.ankle_torque_cycle + 8.425e-5*robot.hip_torque_cycle + 1.3985*robot.xcom_path_cycle + 44.25*robot.speed_sq_error = 3.073196 after 14 iterations of 16 particles (PSO)
propel_amp: 32.86824374484167 N·m
propel_t1: 161.79846709192242 ms
propel_t2: 302.5594821064472 ms
propel_t3: 424.76589881530913 ms
lift_amp: -110.45994124977167 N·m
lift_t1: 50.146878123977714 ms
lift_t2: 145.7224034281222 ms
lift_t3: 340.1366073462631 ms
wa_amp: -21.781537149477415 N·m
wa_t1: 57.6200535767473 ms
wa_t2: 111.62163764452997 ms
wa_t3: 260.0 ms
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
