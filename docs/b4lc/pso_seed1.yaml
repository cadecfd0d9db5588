# spinet optimize networks/b4lc.yaml: min 1.679e-4*robot.ankle_torque_cycle + 8.425e-5*robot.hip_torque_cycle + 1.3985*robot.xcom_path_cycle + 44.25*robot.speed_sq_error = 3.682663 after 14 iterations of 16 particles (PSO)
propel_amp: 30.510785439552805 N·m
propel_t1: 153.9067302711376 ms
propel_t2: 327.8531759625732 ms
propel_t3: 460.9528612356899 ms
lift_amp: -120.0 N·m
lift_t1: 78.59282086467641 ms
lift_t2: 185.29506500490382 ms
lift_t3: 268.4809169651008 ms
wa_amp: -29.869285698815766 N·m
wa_t1: 52.71063546909577 ms
wa_t2: 97.62299039378523 ms
wa_t3: 222.6736685325154 ms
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
