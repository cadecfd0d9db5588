# spinet optimize networks/b4lc.yaml: min 1.594e-4*robot.ankle_torque_cycle + 8.207e-5*robot.hip_torque_cycle + 1.3750*robot.xcom_path_cycle + 59.86*robot.speed_sq_error + 0.8059*robot.speed_dev_pct = 10.042084 after 10 iterations of 12 particles (PSO)
# stage 2 of scripts/b4lc_speed_steps.sh: seed 1, 12 × 10 rollouts of 60 s, each from the fit walked 25 s at 1.25 m/s, then v1.3.yaml for 15 s; its 60 s check: no fall, 1.315 m/s (−4.4 %)
brain.v_cmd.value: 1.3750074683659408
propel_amp: 35.96037581743437 N·m
propel_t1: 129.47875 ms
propel_t2: 286.61291956225244 ms
propel_t3: 433.94994305383125 ms
lift_amp: -113.45616096986636 N·m
lift_t1: 62.68189813250874 ms
lift_t2: 177.97130531167772 ms
lift_t3: 354.90917296381616 ms
wa_amp: -18.580856635292147 N·m
wa_t1: 30.773661556610723 ms
wa_t2: 86.87379769200626 ms
wa_t3: 174.24412528302943 ms
psi0: 0.08087687607965209 rad
place_kv: 0.17593095725626717 rad·s/m
place_kd: 0.5021861098095559 rad/m
fv_gain: -173.26623620299213 N
propel_com: 8.176055558097424 cm
trunk_lean: -0.03110889862231876 rad
