# yaml-language-server: $schema=../schemas/network.schema.json
spinet: 1
name: quadruped
rate: 1 kHz
duration: 10 s
doc: >
  Seed 001's decomposed quadruped (Anjidani §2): two RABBITs in one rapier2d world
  (`rabbit_quad`), biped 1 in front, biped 2 one rod length behind, joined at the hips by the
  elastic waist rod (Hooke's law, k = E·A/l with the seed's E = 1e5 N/m², A = 1e-3 m²; mass
  M = 20 kg; rest length l = 1 m, our choice). Each biped runs its own virtual-constraint
  controller `rabbit_vc` (networks/lib/rabbit_vc.yaml) with the M = 6 Bezier gait of
  rabbit.yaml; the rod's force on each biped enters its `hzd_feedback` as the external force
  F_ext at the hip (force_height 0), estimated from the rod ends' positions and velocities by
  `waist` (rod_force, the seed's eq. 3, starting from F_ext = (0, −M·g/2)). Both bipeds start at the gait's fixed point
  (in phase, as the seed starts both at x₀). docs/rabbit.md, "The decomposed quadruped".
include: [lib/rabbit_vc.yaml, lib/gait_cost.yaml]
params:
  # The seed's scenarios (Table 4, docs/rabbit.md "PI²-WG"): a horizontal force on the
  # quadruped (−60 N or 80 N), half of it on each biped at `push_height` above its hip (the
  # head, where the seed applies a biped's F_ext, "the highest robot point", l. 170; 0 m: at
  # the hips, where the waist rod joins them), the ground's slope and μ.
  push: 0 N
  push_height: 0.63 m
  # 1: both controllers' model includes the push (J_pᵀ·F_push in hzd_feedback), as the seed's
  # F_ext "includes the external force and torque applied on the highest robot point" (l. 170);
  # 0: they are told nothing of it (how docs/rabbit.md's PI² table up to Dec 2026 was measured).
  push_known: 1
  # The torso's forward lean (rabbit_vc's `lean`, both bipeds; the plant starts on the leaned
  # gait: q₁, q₂ + lean, q₅ − lean at t = 0): a backward push needs the CoM ahead of the feet.
  lean: 0 rad
  slope: 0 deg
  friction: 0.75
  # true: the rod (plant and estimate) gets the seed's extra M/24 rotation term of eq. 2 as
  # printed, a second M·len²/12 about its centre (docs/rabbit.md "The decomposed quadruped").
  seed_rotation: false
  # PI²'s cost `cost.y` (docs/rabbit.md "PI²-WG"): the speed it tracks, and the seed's two
  # other gait features, a stance foot's friction ratio above mu_des and a torque demand above
  # tau_des, each with its weight (0: the speed alone, as every gait before Dec 17 2026 was learned).
  v_des: 0.6 m/s
  mu_des: 0.5
  w_mu: 0
  tau_des: 150 N*m
  w_tau: 0
modules:
  robot: { kind: rabbit_quad, params: { friction: $friction, slope: $slope, rod_mass: 20 kg, rod_length: 1 m, rod_height: 0 m, rod_seed_rotation: $seed_rotation, f_ext_height: $push_height, b1_initial_q: [3.5227153072 rad + $lean, 3.1460353072 rad + $lean, 0.32509 rad, 0.30092 rad, -0.04145 rad - $lean], b2_initial_q: [3.5227153072 rad + $lean, 3.1460353072 rad + $lean, 0.32509 rad, 0.30092 rad, -0.04145 rad - $lean] } }
  push: { kind: constant, params: { value: $push / 2 N } }
  told: { kind: constant, params: { value: $push * $push_known / 2 N } }
  # PI²'s cost rate q = q₁ + q₂, each biped's gait features (lib/gait_cost.yaml) summed as
  # the seed sums the bipeds' costs.
  c1: { template: gait_cost, params: { v_des: $v_des, mu_des: $mu_des, w_mu: $w_mu, tau_des: $tau_des, w_tau: $w_tau } }
  c2: { template: gait_cost, params: { v_des: $v_des, mu_des: $mu_des, w_mu: $w_mu, tau_des: $tau_des, w_tau: $w_tau } }
  cost: { kind: sum }
  waist: { kind: rod_force, params: { mass: 20 kg, length: 1 m, seed_rotation: $seed_rotation } }
  vc1:
    template: rabbit_vc
    params:
      alpha1: [3.5227153072 rad, 3.6522856573 rad, 3.4330753072 rad, 3.4899653072 rad, 2.9268053072 rad, 3.0316153072 rad, 3.1460353072 rad]
      alpha2: [3.1460353072 rad, 3.3144483359 rad, 3.1729253072 rad, 3.3547953072 rad, 3.0578753072 rad, 3.4979853072 rad, 3.5227153072 rad]
      alpha3: [0.32509 rad, 0.3375666865 rad, 0.46195 rad, 0.38594 rad, 0.30395 rad, 0.22659 rad, 0.30092 rad]
      alpha4: [0.30092 rad, 0.3815688603 rad, 0.54744 rad, 0.43242 rad, 1.00686 rad, 0.75419 rad, 0.32509 rad]
      theta_plus: 3.3187203072 rad
      theta_minus: 2.9541253072 rad
      force_height: 0 m
      push_height: $push_height
      lean: $lean
  vc2:
    template: rabbit_vc
    params:
      alpha1: [3.5227153072 rad, 3.6522856573 rad, 3.4330753072 rad, 3.4899653072 rad, 2.9268053072 rad, 3.0316153072 rad, 3.1460353072 rad]
      alpha2: [3.1460353072 rad, 3.3144483359 rad, 3.1729253072 rad, 3.3547953072 rad, 3.0578753072 rad, 3.4979853072 rad, 3.5227153072 rad]
      alpha3: [0.32509 rad, 0.3375666865 rad, 0.46195 rad, 0.38594 rad, 0.30395 rad, 0.22659 rad, 0.30092 rad]
      alpha4: [0.30092 rad, 0.3815688603 rad, 0.54744 rad, 0.43242 rad, 1.00686 rad, 0.75419 rad, 0.32509 rad]
      theta_plus: 3.3187203072 rad
      theta_minus: 2.9541253072 rad
      force_height: 0 m
      push_height: $push_height
      lean: $lean
connections:
  - robot.b1_hip_l -> vc1.legs.hip_l
  - robot.b1_hip_r -> vc1.legs.hip_r
  - robot.b1_knee_l -> vc1.legs.knee_l
  - robot.b1_knee_r -> vc1.legs.knee_r
  - robot.b1_torso -> vc1.legs.torso
  - robot.b1_dhip_l -> vc1.legs.dhip_l
  - robot.b1_dhip_r -> vc1.legs.dhip_r
  - robot.b1_dknee_l -> vc1.legs.dknee_l
  - robot.b1_dknee_r -> vc1.legs.dknee_r
  - robot.b1_dtorso -> vc1.legs.dtorso
  - robot.b1_force_l -> vc1.legs.force_l
  - robot.b1_force_r -> vc1.legs.force_r
  - vc1.route.hip_l -> robot.b1_u_hip_l
  - vc1.route.hip_r -> robot.b1_u_hip_r
  - vc1.route.knee_l -> robot.b1_u_knee_l
  - vc1.route.knee_r -> robot.b1_u_knee_r
  - robot.b1_end_x -> waist.a1
  - robot.b1_end_y -> waist.b1
  - robot.b1_end_vx -> waist.da1
  - robot.b1_end_vy -> waist.db1
  - waist.f1_x -> vc1.fb.f_ext_x
  - waist.f1_y -> vc1.fb.f_ext_y
  - robot.b2_hip_l -> vc2.legs.hip_l
  - robot.b2_hip_r -> vc2.legs.hip_r
  - robot.b2_knee_l -> vc2.legs.knee_l
  - robot.b2_knee_r -> vc2.legs.knee_r
  - robot.b2_torso -> vc2.legs.torso
  - robot.b2_dhip_l -> vc2.legs.dhip_l
  - robot.b2_dhip_r -> vc2.legs.dhip_r
  - robot.b2_dknee_l -> vc2.legs.dknee_l
  - robot.b2_dknee_r -> vc2.legs.dknee_r
  - robot.b2_dtorso -> vc2.legs.dtorso
  - robot.b2_force_l -> vc2.legs.force_l
  - robot.b2_force_r -> vc2.legs.force_r
  - vc2.route.hip_l -> robot.b2_u_hip_l
  - vc2.route.hip_r -> robot.b2_u_hip_r
  - vc2.route.knee_l -> robot.b2_u_knee_l
  - vc2.route.knee_r -> robot.b2_u_knee_r
  - robot.b2_end_x -> waist.a2
  - robot.b2_end_y -> waist.b2
  - robot.b2_end_vx -> waist.da2
  - robot.b2_end_vy -> waist.db2
  - waist.f2_x -> vc2.fb.f_ext_x
  - waist.f2_y -> vc2.fb.f_ext_y
  - push.y -> robot.b1_f_ext_x
  - push.y -> robot.b2_f_ext_x
  - told.y -> vc1.fb.f_push_x
  - told.y -> vc2.fb.f_push_x
  - robot.b1_vx -> c1.speed.u
  - robot.b1_mu -> c1.friction.x.u
  - robot.b1_torque -> c1.torque.x.u
  - robot.b2_vx -> c2.speed.u
  - robot.b2_mu -> c2.friction.x.u
  - robot.b2_torque -> c2.torque.x.u
  - c1.q.y -> cost.u
  - c2.q.y -> cost.u
