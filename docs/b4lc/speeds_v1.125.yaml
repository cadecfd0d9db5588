# spinet optimize networks/b4lc.yaml: min 1.594e-4*robot.ankle_torque_cycle + 8.207e-5*robot.hip_torque_cycle + 1.3750*robot.xcom_path_cycle + 59.86*robot.speed_sq_error + 0.8059*robot.speed_dev_pct = 4.489938 after 14 iterations of 20 particles (PSO)
propel_amp: 34.69230105738624 N·m
propel_t1: 224.84593462831432 ms
propel_t2: 302.7133959203759 ms
propel_t3: 473.85351509853473 ms
lift_amp: -104.60087070506377 N·m
lift_t1: 90.0 ms
lift_t2: 225.46243554977107 ms
lift_t3: 324.13946290549256 ms
wa_amp: -29.952158092286787 N·m
wa_t1: 48.52011836160331 ms
wa_t2: 99.80322010407983 ms
wa_t3: 228.64367791840948 ms
psi0: 0.12219744977565312 rad
place_kv: 0.2136240590590784 rad·s/m
place_kd: 0.19742043529938083 rad/m
fv_gain: -274.92263296634275 N
propel_com: 6.164702203531067 cm
trunk_lean: -0.007172249179164636 rad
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
