# spinet optimize networks/b4lc.yaml: min 1.594e-4*robot.ankle_torque_cycle + 8.207e-5*robot.hip_torque_cycle + 1.3750*robot.xcom_path_cycle + 59.86*robot.speed_sq_error + 0.8059*robot.speed_dev_pct = 4.068727 after 14 iterations of 16 particles (PSO)
propel_amp: 33.723325143534 N·m
propel_t1: 147.27979698278793 ms
propel_t2: 344.68383426433763 ms
propel_t3: 485.3813360728855 ms
lift_amp: -98.56223445294937 N·m
lift_t1: 69.6779717252884 ms
lift_t2: 158.89046982612092 ms
lift_t3: 278.0382246379926 ms
wa_amp: -33.300489222219824 N·m
wa_t1: 35.84266826748979 ms
wa_t2: 140.0 ms
wa_t3: 207.19465987576922 ms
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
