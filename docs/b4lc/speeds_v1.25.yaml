# spinet optimize networks/b4lc.yaml: min 1.594e-4*robot.ankle_torque_cycle + 8.207e-5*robot.hip_torque_cycle + 1.3750*robot.xcom_path_cycle + 59.86*robot.speed_sq_error + 0.8059*robot.speed_dev_pct = 5.25256 after 14 iterations of 20 particles (PSO)
propel_amp: 45.50524027961826 N·m
propel_t1: 204.45554882691567 ms
propel_t2: 279.88962028953256 ms
propel_t3: 455.2809271292572 ms
lift_amp: -129.05619397113418 N·m
lift_t1: 86.91550592887066 ms
lift_t2: 114.2779607783605 ms
lift_t3: 331.78612963564177 ms
wa_amp: -28.378669577930786 N·m
wa_t1: 32.58755738596626 ms
wa_t2: 115.54742925183893 ms
wa_t3: 149.48544965110375 ms
psi0: 0.0022152924887677145 rad
place_kv: 0.2144344114221745 rad·s/m
place_kd: 0.4518228013488832 rad/m
fv_gain: -174.6055479105278 N
propel_com: 6.9877926893268105 cm
trunk_lean: 0.0065541609264520495 rad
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
