# spinet optimize networks/b4lc.yaml: min 1.594e-4*robot.ankle_torque_cycle + 8.207e-5*robot.hip_torque_cycle + 1.3750*robot.xcom_path_cycle + 59.86*robot.speed_sq_error + 0.8059*robot.speed_dev_pct = 7.197096 after 10 iterations of 12 particles (PSO)
# stage 4 of RAMP=1 scripts/b4lc_speed_steps.sh 12 10 1 (docs/b4lc.md "Upward from the ramp"): seed 1, 12 × 10 rollouts of 60 s, each from the fit's ramp (v_cmd 0.625 → 1.25 m/s over 10–70 s, then 10 s at 1.25 m/s), then v1.3.yaml, v1.375.yaml and v1.5.yaml for 15 s each; its 60 s check: no fall, 1.559 m/s (−4.1 %)
brain.v_cmd.value: 1.6250047615153456
propel_amp: 50.5194458254636 N·m
propel_t1: 225.88012628227838 ms
propel_t2: 263.29933314441547 ms
propel_t3: 414.2450892777381 ms
lift_amp: -87.52268015774689 N·m
lift_t1: 60.04954649628984 ms
lift_t2: 185.24908557610684 ms
lift_t3: 272.7453242402129 ms
wa_amp: -29.23749580533844 N·m
wa_t1: 20.844412349252305 ms
wa_t2: 105.19307074634746 ms
wa_t3: 159.8299508933895 ms
psi0: -0.022802164271282416 rad
place_kv: 0.23398196724709547 rad·s/m
place_kd: 0.45942536061012285 rad/m
fv_gain: -63.07508705404976 N
propel_com: 6.738022362023326 cm
trunk_lean: -0.04091349183711123 rad
