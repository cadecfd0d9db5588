# PI²-WG's cost with the seed's three gait features (seed 001: speed, required friction, peak
# torque; networks/lib/gait_cost.yaml): per biped and time step
# q = (v − v_des)² + w_mu·max(0, μ − mu_des)² + w_tau·max(0, (τ − tau_des)/tau_des)².
# The weights put each feature's mean near the speed term's on the −12° gait
# (docs/rabbit/slope-12_theta.yaml, both bipeds summed, 1–8 s: speed 0.112, friction 0.087,
# torque 0.074). `spinet run … --set-file` this file applies it too.
mu_des: 0.5
w_mu: 40
tau_des: 120 N*m
w_tau: 3
