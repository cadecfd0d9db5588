# spinet optimize networks/b4lc.yaml: min 1.594e-4*robot.ankle_torque_cycle + 8.207e-5*robot.hip_torque_cycle + 1.3750*robot.xcom_path_cycle + 59.86*robot.speed_sq_error + 0.8059*robot.speed_dev_pct = 17.773401 after 10 iterations of 12 particles (PSO)
# stage 4 of scripts/b4lc_speed_steps.sh: seed 1, 12 × 10 rollouts of 60 s, from the walk of stage 3 (… v1.375, then v1.5 for 15 s each); its 60 s check: no fall, 1.331 m/s (−18.1 %)
brain.v_cmd.value: 1.6250080081734513
propel_amp: 40.14260746740217 N·m
propel_t1: 114.63964654191744 ms
propel_t2: 283.91136628134694 ms
propel_t3: 406.2309734428469 ms
lift_amp: -120.40751361496899 N·m
lift_t1: 50.18070935020266 ms
lift_t2: 186.3032438251052 ms
lift_t3: 358.6911414765123 ms
wa_amp: -17.40696488465319 N·m
wa_t1: 27.10137384773144 ms
wa_t2: 101.26256701481658 ms
wa_t3: 165.8629047657665 ms
psi0: 0.099941369096702 rad
place_kv: 0.17668080796749755 rad·s/m
place_kd: 0.5681444973375788 rad/m
fv_gain: -137.69695932579694 N
propel_com: 6.802703292180364 cm
trunk_lean: -0.031888822752062305 rad
