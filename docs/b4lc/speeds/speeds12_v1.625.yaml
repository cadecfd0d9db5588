# spinet optimize networks/b4lc.yaml: min 1.594e-4*robot.ankle_torque_cycle + 8.207e-5*robot.hip_torque_cycle + 1.3750*robot.xcom_path_cycle + 59.86*robot.speed_sq_error + 0.8059*robot.speed_dev_pct = 30.416495 after 14 iterations of 16 particles (PSO)
propel_amp: 37.052601579151776 N·m
propel_t1: 114.78318882937181 ms
propel_t2: 350.12035363009323 ms
propel_t3: 460.41281344404837 ms
lift_amp: -107.96393905863309 N·m
lift_t1: 86.67146115329152 ms
lift_t2: 245.0 ms
lift_t3: 359.5641418879898 ms
wa_amp: -25.98024513020413 N·m
wa_t1: 31.594243038298657 ms
wa_t2: 140.0 ms
wa_t3: 216.70234973792842 ms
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
