# spinet optimize networks/b4lc.yaml: min 1.679e-4*robot.ankle_torque_cycle + 8.425e-5*robot.hip_torque_cycle + 1.3985*robot.xcom_path_cycle + 44.25*robot.speed_sq_error = 3.707683 after 14 iterations of 16 particles (PSO)
propel_amp: 34.215988341266296 N·m
propel_t1: 196.0726329417185 ms
propel_t2: 340.77916956655605 ms
propel_t3: 427.1524546455221 ms
lift_amp: -110.21186152621472 N·m
lift_t1: 66.20768029114583 ms
lift_t2: 173.64992801496652 ms
lift_t3: 287.1912666931726 ms
wa_amp: -35.0 N·m
wa_t1: 43.44976697881159 ms
wa_t2: 104.13647773380356 ms
wa_t3: 182.5163170452629 ms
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
