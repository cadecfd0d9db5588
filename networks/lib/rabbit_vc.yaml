# yaml-language-server: $schema=../../schemas/network.schema.json
spinet: 1
doc: RABBIT's virtual-constraint controller (seed 001 §3; Westervelt et al. ch. 6), without the plant.
templates:
  rabbit_vc:
    doc: >
      A time-invariant virtual-constraint controller for one RABBIT (docs/rabbit.md):
      `legs` (stance_leg) relabels the plant's per-leg joint angles into convention S
      (q1 stance hip, q2 swing hip, q3 stance knee, q4 swing knee, q5 torso) and swaps the
      legs when the swing foot's normal force rises late in the step; `phase` (hzd_phase)
      turns the virtual stance-leg angle θ = q1 + q5 − q3/2 into s ∈ [0, 1] between θ⁺ and
      θ⁻; `b1` … `b4` (bezier) give q_b,des(s) and its s-derivatives from the gait's Bezier
      coefficients Θ = (alpha1 … alpha4); `fb` (hzd_feedback) is the seed's computed torque
      with K_P, K_D and friction compensation; `route` (leg_route) sends u1 … u4 back to the
      physical joints. The enclosing network connects the plant's hip_l, hip_r, knee_l,
      knee_r, torso and their rates d… to `legs.<same name>`, force_l/force_r to
      `legs.force_l`/`legs.force_r`, and `route.hip_l` … `route.knee_r` to the torques.
    params:
      alpha1:                   # Bezier coefficients of q1 (stance hip), M + 1 angles
      alpha2:                   # … of q2 (swing hip)
      alpha3:                   # … of q3 (stance knee)
      alpha4:                   # … of q4 (swing knee)
      theta_plus:               # θ at s = 0 (just after an impact)
      theta_minus:              # θ at s = 1 (just before the next)
      kp: 500 / 1 s^2           # K_P (seed: 500·I)
      kd: 50 Hz                 # K_D (seed: 50·I)
      compensate_friction: true # add the seed's joint friction F_v q̇ + F_s sgn(q̇)
      max_torque: 150 N*m       # the seed's torque limit
      impact_force: 30 N        # a swing-foot normal force above this is a touchdown
      force_height: 0.63 m      # where f_ext acts: height above the hip on the torso (0.63 m: the head)
      push_height: 0.63 m       # where a known push `fb.f_push_x/y` acts (0.63 m: the head)
      lean: 0 rad               # added to both hips' constraints q1, q2: the torso leans forward by it (θ held)
    modules:
      legs: { kind: stance_leg, params: { force_threshold: $impact_force, s_min: 0.5 } }
      phase: { kind: hzd_phase, params: { theta_plus: $theta_plus, theta_minus: $theta_minus } }
      b1: { kind: bezier, params: { coefficients: $alpha1, offset: $lean } }
      b2: { kind: bezier, params: { coefficients: $alpha2, offset: $lean } }
      b3: { kind: bezier, params: { coefficients: $alpha3 } }
      b4: { kind: bezier, params: { coefficients: $alpha4 } }
      fb: { kind: hzd_feedback, params: { kp: $kp, kd: $kd, max_torque: $max_torque, compensate_friction: $compensate_friction, force_height: $force_height, push_height: $push_height } }
      route: { kind: leg_route }
    connections:
      - legs.q1 -> phase.q1
      - legs.q2 -> phase.q2
      - legs.q3 -> phase.q3
      - legs.q4 -> phase.q4
      - legs.q5 -> phase.q5
      - legs.dq1 -> phase.dq1
      - legs.dq2 -> phase.dq2
      - legs.dq3 -> phase.dq3
      - legs.dq4 -> phase.dq4
      - legs.dq5 -> phase.dq5
      - phase.s -> legs.s
      - phase.s -> b1.s
      - phase.s -> b2.s
      - phase.s -> b3.s
      - phase.s -> b4.s
      - legs.q1 -> fb.q1
      - legs.q2 -> fb.q2
      - legs.q3 -> fb.q3
      - legs.q4 -> fb.q4
      - legs.q5 -> fb.q5
      - legs.dq1 -> fb.dq1
      - legs.dq2 -> fb.dq2
      - legs.dq3 -> fb.dq3
      - legs.dq4 -> fb.dq4
      - legs.dq5 -> fb.dq5
      - phase.ds_dq1 -> fb.ds_dq1
      - phase.ds_dq2 -> fb.ds_dq2
      - phase.ds_dq3 -> fb.ds_dq3
      - phase.ds_dq4 -> fb.ds_dq4
      - phase.ds_dq5 -> fb.ds_dq5
      - b1.y -> fb.hd1
      - b2.y -> fb.hd2
      - b3.y -> fb.hd3
      - b4.y -> fb.hd4
      - b1.dy_ds -> fb.hd1_s
      - b2.dy_ds -> fb.hd2_s
      - b3.dy_ds -> fb.hd3_s
      - b4.dy_ds -> fb.hd4_s
      - b1.d2y_ds2 -> fb.hd1_ss
      - b2.d2y_ds2 -> fb.hd2_ss
      - b3.d2y_ds2 -> fb.hd3_ss
      - b4.d2y_ds2 -> fb.hd4_ss
      - legs.stance -> route.stance
      - fb.u1 -> route.u1
      - fb.u2 -> route.u2
      - fb.u3 -> route.u3
      - fb.u4 -> route.u4
