# spinet optimize networks/b4lc.yaml: min 1.594e-4*robot.ankle_torque_cycle + 8.207e-5*robot.hip_torque_cycle + 1.3750*robot.xcom_path_cycle + 59.86*robot.speed_sq_error + 0.8059*robot.speed_dev_pct = 3.97141 after 14 iterations of 16 particles (PSO)
propel_amp: 37.58517731566976 N·m
propel_t1: 202.97065129397183 ms
propel_t2: 320.2091376747043 ms
propel_t3: 432.5577865427705 ms
lift_amp: -90.25485985946932 N·m
lift_t1: 79.57012457854947 ms
lift_t2: 100.0 ms
lift_t3: 334.781766370955 ms
wa_amp: -6.423425368400501 N·m
wa_t1: 26.30712937825581 ms
wa_t2: 104.40624946405896 ms
wa_t3: 191.91042211404076 ms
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
