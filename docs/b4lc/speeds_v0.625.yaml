# spinet optimize networks/b4lc.yaml: min 1.594e-4*robot.ankle_torque_cycle + 8.207e-5*robot.hip_torque_cycle + 1.3750*robot.xcom_path_cycle + 59.86*robot.speed_sq_error + 0.8059*robot.speed_dev_pct = 3.028017 after 14 iterations of 20 particles (PSO)
propel_amp: 30.164090208582447 N·m
propel_t1: 242.54907137736546 ms
propel_t2: 302.18930640512093 ms
propel_t3: 417.80141803569114 ms
lift_amp: -96.11534964068993 N·m
lift_t1: 77.27973556406272 ms
lift_t2: 100.0 ms
lift_t3: 400.0 ms
wa_amp: -5.46372174492711 N·m
wa_t1: 52.133863372294655 ms
wa_t2: 105.52911983877244 ms
wa_t3: 164.7529891340898 ms
psi0: 0.22454372347149595 rad
place_kv: 0.2679266289680472 rad·s/m
place_kd: 0.5791416214422208 rad/m
fv_gain: -126.18519119518825 N
propel_com: 3.2844596499780163 cm
trunk_lean: 0.05 rad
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
