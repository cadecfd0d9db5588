# spinet optimize networks/b4lc.yaml: min 1.594e-4*robot.ankle_torque_cycle + 8.207e-5*robot.hip_torque_cycle + 1.3750*robot.xcom_path_cycle + 59.86*robot.speed_sq_error + 0.8059*robot.speed_dev_pct = 3.907884 after 14 iterations of 20 particles (PSO)
propel_amp: 38.982813095069865 N·m
propel_t1: 176.2202234596712 ms
propel_t2: 295.95806028825695 ms
propel_t3: 498.548358443938 ms
lift_amp: -86.9072246238638 N·m
lift_t1: 47.376046167984654 ms
lift_t2: 190.57637073817645 ms
lift_t3: 280.8775209632865 ms
wa_amp: -21.63178718328863 N·m
wa_t1: 20.0 ms
wa_t2: 89.79840150835139 ms
wa_t3: 225.3313663799122 ms
psi0: 0.1490436615559119 rad
place_kv: 0.1 rad·s/m
place_kd: 0.6879342920698532 rad/m
fv_gain: -241.4699084022533 N
propel_com: 9.0 cm
trunk_lean: 0.012306770190719952 rad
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
