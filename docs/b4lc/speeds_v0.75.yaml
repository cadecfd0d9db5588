# spinet optimize networks/b4lc.yaml: min 1.594e-4*robot.ankle_torque_cycle + 8.207e-5*robot.hip_torque_cycle + 1.3750*robot.xcom_path_cycle + 59.86*robot.speed_sq_error + 0.8059*robot.speed_dev_pct = 2.980611 after 14 iterations of 20 particles (PSO)
propel_amp: 27.781997079797122 N·m
propel_t1: 208.3740117267605 ms
propel_t2: 265.0 ms
propel_t3: 475.46831528336253 ms
lift_amp: -110.7746193293038 N·m
lift_t1: 24.2889280640415 ms
lift_t2: 125.44359766160451 ms
lift_t3: 330.31629881290695 ms
wa_amp: -8.414131240083158 N·m
wa_t1: 20.543773249046154 ms
wa_t2: 75.0 ms
wa_t3: 221.72191940347705 ms
psi0: 0.05281323546906888 rad
place_kv: 0.267966305662681 rad·s/m
place_kd: 0.5484104262259613 rad/m
fv_gain: -249.6345937323836 N
propel_com: 6.790785268656236 cm
trunk_lean: 0.01909357980691927 rad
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
