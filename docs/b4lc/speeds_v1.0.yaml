# spinet optimize networks/b4lc.yaml: min 1.594e-4*robot.ankle_torque_cycle + 8.207e-5*robot.hip_torque_cycle + 1.3750*robot.xcom_path_cycle + 59.86*robot.speed_sq_error + 0.8059*robot.speed_dev_pct = 4.223053 after 14 iterations of 20 particles (PSO)
propel_amp: 32.14364038201195 N·m
propel_t1: 201.0640653856334 ms
propel_t2: 265.0 ms
propel_t3: 455.9287088700291 ms
lift_amp: -119.35749821260528 N·m
lift_t1: 66.72598272914657 ms
lift_t2: 223.73129301674993 ms
lift_t3: 272.6210044786607 ms
wa_amp: -40.0 N·m
wa_t1: 32.74593083676483 ms
wa_t2: 123.64509482803842 ms
wa_t3: 186.17996732623342 ms
psi0: 0.015736566914740673 rad
place_kv: 0.25663528814182485 rad·s/m
place_kd: 0.5109386083860605 rad/m
fv_gain: -97.54550224366444 N
propel_com: 4.880584662700201 cm
trunk_lean: -0.0719786686856726 rad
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
