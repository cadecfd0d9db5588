# spinet optimize networks/b4lc.yaml: min 1.594e-4*robot.ankle_torque_cycle + 8.207e-5*robot.hip_torque_cycle + 1.3750*robot.xcom_path_cycle + 59.86*robot.speed_sq_error + 0.8059*robot.speed_dev_pct = 6.923767 after 10 iterations of 12 particles (PSO)
# stage 1 of RAMP=1 scripts/b4lc_speed_steps.sh 12 10 1 (docs/b4lc.md "Upward from the ramp"): seed 1, 12 × 10 rollouts of 60 s, each from the fit's ramp (v_cmd 0.625 → 1.25 m/s over 10–70 s, then 10 s at 1.25 m/s); its 60 s check: no fall, 1.294 m/s (−0.5 %)
brain.v_cmd.value: 1.3000036720448627
propel_amp: 40.04884376494221 N·m
propel_t1: 197.32317696521383 ms
propel_t2: 285.7761376012875 ms
propel_t3: 435.7741511652775 ms
lift_amp: -102.91302360004285 N·m
lift_t1: 68.58166938579873 ms
lift_t2: 166.96820962831438 ms
lift_t3: 295.93626841495325 ms
wa_amp: -22.700781411705513 N·m
wa_t1: 30.467995521834727 ms
wa_t2: 98.02573349132146 ms
wa_t3: 180.2492970077808 ms
psi0: 0.03768200956398159 rad
place_kv: 0.20084638394787366 rad·s/m
place_kd: 0.5209140817448923 rad/m
fv_gain: -98.98844880868579 N
propel_com: 6.198588639197282 cm
trunk_lean: -0.018745136737581318 rad
