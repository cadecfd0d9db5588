# spinet optimize networks/b4lc.yaml: min 1.594e-4*robot.ankle_torque_cycle + 8.207e-5*robot.hip_torque_cycle + 1.3750*robot.xcom_path_cycle + 59.86*robot.speed_sq_error + 0.8059*robot.speed_dev_pct = 6.472364 after 10 iterations of 12 particles (PSO)
# stage 3 of RAMP=1 scripts/b4lc_speed_steps.sh 12 10 1 (docs/b4lc.md "Upward from the ramp"): seed 1, 12 × 10 rollouts of 60 s, each from the fit's ramp (v_cmd 0.625 → 1.25 m/s over 10–70 s, then 10 s at 1.25 m/s), then v1.3.yaml and v1.375.yaml for 15 s each; its 60 s check: no fall, 1.492 m/s (−0.5 %)
brain.v_cmd.value: 1.5000047324276273
propel_amp: 47.59326725462732 N·m
propel_t1: 207.1211123414245 ms
propel_t2: 265.6688540046483 ms
propel_t3: 414.9953567816836 ms
lift_amp: -92.93708818362924 N·m
lift_t1: 54.61827022775934 ms
lift_t2: 204.35940202300634 ms
lift_t3: 291.37424798338395 ms
wa_amp: -26.559899398634908 N·m
wa_t1: 17.775407250364257 ms
wa_t2: 102.08957029715047 ms
wa_t3: 157.7760746776994 ms
psi0: -0.04034599368969031 rad
place_kv: 0.23119343543745874 rad·s/m
place_kd: 0.5494253606101228 rad/m
fv_gain: -99.05092178084143 N
propel_com: 5.84138498061888 cm
trunk_lean: -0.039786618319923694 rad
