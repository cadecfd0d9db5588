# spinet optimize networks/b4lc.yaml: min 1.594e-4*robot.ankle_torque_cycle + 8.207e-5*robot.hip_torque_cycle + 1.3750*robot.xcom_path_cycle + 59.86*robot.speed_sq_error + 0.8059*robot.speed_dev_pct = 13.170624 after 10 iterations of 12 particles (PSO)
# stage 3 of scripts/b4lc_speed_steps.sh: seed 1, 12 × 10 rollouts of 60 s, from the walk of stage 2 (… v1.3, then v1.375 for 15 s each); its 60 s check: no fall, 1.345 m/s (−10.3 %)
brain.v_cmd.value: 1.5
propel_amp: 38.63986304921005 N·m
propel_t1: 138.63964654191744 ms
propel_t2: 290.76849210364406 ms
propel_t3: 421.4829088560905 ms
lift_amp: -121.259172799397 N·m
lift_t1: 56.68627579680639 ms
lift_t2: 183.7439517810958 ms
lift_t3: 352.86020268351353 ms
wa_amp: -17.942542069200496 N·m
wa_t1: 30.1231159706763 ms
wa_t2: 96.62379769200626 ms
wa_t3: 167.72918042444502 ms
psi0: 0.08860921105909315 rad
place_kv: 0.17150830881320447 rad·s/m
place_kd: 0.5900988727611506 rad/m
fv_gain: -170.5257036787782 N
propel_com: 7.826507318734712 cm
trunk_lean: -0.020290819163570003 rad
