# spinet optimize networks/b4lc.yaml: min 1.594e-4*robot.ankle_torque_cycle + 8.207e-5*robot.hip_torque_cycle + 1.3750*robot.xcom_path_cycle + 59.86*robot.speed_sq_error + 0.8059*robot.speed_dev_pct = 6.552337 after 10 iterations of 12 particles (PSO)
# stage 2 of RAMP=1 scripts/b4lc_speed_steps.sh 12 10 1 (docs/b4lc.md "Upward from the ramp"): seed 1, 12 × 10 rollouts of 60 s, each from the fit's ramp (v_cmd 0.625 → 1.25 m/s over 10–70 s, then 10 s at 1.25 m/s), then v1.3.yaml for 15 s; its 60 s check: no fall, 1.373 m/s (−0.1 %)
brain.v_cmd.value: 1.3750011268963893
propel_amp: 46.04884376494221 N·m
propel_t1: 190.8419512149776 ms
propel_t2: 265.5261376012875 ms
propel_t3: 437.9461268056279 ms
lift_amp: -97.4249661114638 N·m
lift_t1: 61.79392059679586 ms
lift_t2: 188.18819177521505 ms
lift_t3: 300.8382896480145 ms
wa_amp: -21.309899398634908 N·m
wa_t1: 25.275407250364257 ms
wa_t2: 97.49656248045298 ms
wa_t3: 175.0260746776994 ms
psi0: -0.0033634466679853155 rad
place_kv: 0.2204607796889471 rad·s/m
place_kd: 0.476776377480246 rad/m
fv_gain: -120.34471146203727 N
propel_com: 6.036389992695355 cm
trunk_lean: -0.02458931331679349 rad
