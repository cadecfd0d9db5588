# spinet optimize networks/b4lc.yaml: min 1.679e-4*robot.ankle_torque_cycle + 8.425e-5*robot.hip_torque_cycle + 1.3985*robot.xcom_path_cycle + 44.25*robot.speed_sq_error = 4.324975 after 14 iterations of 16 particles (PSO)
propel_amp: 36.40759989594144 N·m
propel_t1: 259.5142996515496 ms
propel_t2: 270.0 ms
propel_t3: 435.85492729743396 ms
lift_amp: -101.64690513498219 N·m
lift_t1: 50.77018785800063 ms
lift_t2: 226.98511279286262 ms
lift_t3: 310.6069479390022 ms
wa_amp: -35.0 N·m
wa_t1: 25.0 ms
wa_t2: 116.23883006111167 ms
wa_t3: 231.73984695106682 ms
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
