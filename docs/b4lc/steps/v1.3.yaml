# spinet optimize networks/b4lc.yaml: min 1.594e-4*robot.ankle_torque_cycle + 8.207e-5*robot.hip_torque_cycle + 1.3750*robot.xcom_path_cycle + 59.86*robot.speed_sq_error + 0.8059*robot.speed_dev_pct = 11.484581 after 10 iterations of 12 particles (PSO)
# stage 1 of scripts/b4lc_speed_steps.sh (docs/b4lc.md "Upward by continuation"): seed 1, 12 particles × 10 iterations of 30 s rollouts (DURATION=30s), each from the fit (docs/b4lc/speeds_fit.yaml) walked 25 s at 1.25 m/s; its 60 s check: no fall, 1.276 m/s (−1.8 %)
brain.v_cmd.value: 1.3
propel_amp: 36.97673101413806 N·m
propel_t1: 153.47875 ms
propel_t2: 286.6497286502178 ms
propel_t3: 446.27142885062744 ms
lift_amp: -111.09343780305805 N·m
lift_t1: 60.95036146478568 ms
lift_t2: 175.7531521158879 ms
lift_t3: 336.1600463160205 ms
wa_amp: -17.457810535689134 N·m
wa_t1: 31.50725036400476 ms
wa_t2: 91.26774999999999 ms
wa_t3: 181.26066629900586 ms
psi0: 0.08592174026087664 rad
place_kv: 0.18054709718840098 rad·s/m
place_kd: 0.47033620419676203 rad/m
fv_gain: -155.82790455490903 N
propel_com: 7.039438935994117 cm
trunk_lean: -0.022391877233267427 rad
