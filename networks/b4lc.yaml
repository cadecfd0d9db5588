# yaml-language-server: $schema=../schemas/network.schema.json
spinet: 1
name: b4lc
rate: 1 kHz
duration: 20 s
doc: >
  Seed 000's B4LC walking network (Berns & Liu) on the `b4lc` plant (21 DOF, 76 kg, 1.8 m,
  rapier3d): the iB2C groups of the seed's GUI tables (L397–L523) — brain network, walking
  phase, spinal cord, lower trunk, one leg template instantiated left and right — with the
  seed's behavior names. Two phase machines (five walking phases each, seed L147–L161) switch
  on sensor events with bilateral synchronisation; each reflex and motor pattern is stimulated
  in the phases of the seed's tables (L600–L625). The robot stands (the Stand skill) until
  `walk_at`, shifts its weight onto the right foot (Walking Initiation Right), then walks
  (Walking Cyclic). Numbers the seed does not give are parameters below, each explained in
  docs/b4lc.md.
include: [lib/b4lc_leg.yaml]
params:
  # brain: the GUI's sliders (L400–L403)
  v_cmd: 1.0                # Walking Speed (m/s, a plain number: it drives a `constant`)
  direction: 0 rad          # Walking Direction: the heading Control Pelvis Yaw holds
  walk_at: 1 s              # Walk is commanded from this time on
  walk: 1                   # Walking (the GUI's slider, L402): 1 walk, 0 stop (Walking Termination); `--at '20 s:walk=0'`
  # Walking Termination: slow down (speed command 0), a closing step beside the stance foot, Stand
  v_close: 0.3 m/s          # the closing step starts once the CoM is slower than this
  close_gap: 8 cm           # the feet count as side by side when the ankles are this close (sagittal)
  stand_load: 100 N         # and both feet carry at least this
  close_k: 1.09 rad/m       # closing step: the swing hip flexes this much further per m of XcoM ahead of close_xcom (1/leg length, 0.92 m)
  close_xcom: 5 cm          # the XcoM ahead of the stance ankle that a foot set beside it leaves to Stand
  stand_width_min: 12 cm    # and the feet at least this far apart sideways (narrower stances toppled sideways in Stand)
  stand_xcom_margin: 2 cm   # Stand takes over only with the frontal XcoM this far inside both ankles (else one more closing step)
  stand_vy_max: 0.2 m/s     # and the CoM's sideways speed below this (faster takeovers toppled over one foot: Lat. Balance Ankle's torque is too small to stop it)
  stand_xcom_ahead: 12 cm   # and the sagittal XcoM at most this far ahead of both ankles (the toes are 21 cm ahead)
  stand_width: 17 cm        # closing step: the feet side by side at hip width (the hip spacing, as standing)
  close_hip_x_k: 400 N·m/rad  # closing step: the swing hip X follows the stance hip's angle (feet at hip width)
  close_hip_x_d: 20 N·m·s/rad
  stand_floor: 0.6          # Stiffness Control: the Stand holders' share when Stand takes over from walking
  stand_rise: 0.3 s         # Stiffness Control: time constant of the rise to full stiffness
  init_load: 0.9          # (by hand, on the outcome) initiation: the right foot's load share that starts the first step
  init_load_again: 0.8    # the same when walking again after a termination (the stances it leaves reach ≈ 0.83)
  lat_shift: 8.5 cm         # initiation: lateral XcoM target shift onto the right foot
  # a push on the torso's CoM (the issue's skill 4: 300 N for 0.1 s while walking); 0 = none
  push_x: 0                 # N, forward + (pulse amplitudes are plain numbers)
  push_y: 0                 # N, left +
  push_at: 20 s
  push_width: 100 ms
  push_period: 100000 s     # a push every this long from push_at (the EM rollouts' series of pushes)
  # Push recovery (seed 000 L863–L876, issue 16 result 3): RBF policies a = θᵀΦ(s) of the
  # CoM's forward overspeed s = v − v_cmd, one per joint (stance hip Y, knee, ankle Y); their
  # weights θ (in group push_recovery) are what `spinet optimize --method em` learnt
  # (scripts/b4lc_push_em.sh, docs/b4lc/push_em_theta.yaml); --set-file docs/b4lc/push_untrained.yaml = off
  pr_centres: [0.3, 0.5, 0.7, 0.9, 1.1]   # m/s of overspeed (plain numbers: rbf_policy states are)
  pr_width: 0.12            # m/s, σ of each centre
  pr_v_max: 1 m/s           # the policies act up to this speed command (they were learnt at v_cmd 1 m/s; at 1.2 m/s the hand-tuned gait then fell in 4 of 4 60 s walks, without them in 0 of 4)
  pr_v_off: 2 mm/s          # a steep ramp: exactly 1 up to pr_v_max + pr_v_off, 0 from pr_v_max + 2·pr_v_off (the margin keeps it exactly 1 at pr_v_max whatever the rounding)
  pr_sigma_s: 0.3           # m/s: the reward's width along the sagittal speed error (σ_s)
  pr_sigma_l: 0.3           # m/s: and along the lateral CoM speed (σ_l)
  # XcoM (Hof): ω0 = √(g/l), l the CoM height above the ankle
  l_pend: 0.952 m
  inv_omega0: 0.3115 s      # 1/ω0 = √(l/g)
  # stand (as b4lc_stand.yaml)
  xcom_gain: -700 N
  xcom_gain_stand: -1400 N  # Balance Ankle Pitch in the Stand after a termination (twice the quiet stand's: it slid backwards over the heels)
  xcom_target: 1 cm
  lat_gain: 400 N
  lat_mid: 8.5 cm
  # phase events
  toe_off_load: 100 N       # phase 3 → 4: the trailing foot unloaded
  strike_load: 100 N        # phase 5 → 1: the swing foot loaded
  heel_on: 50 N             # Heel Strike's event
  # stance: Upright Trunk, Control Pelvis Roll/Yaw, Keep Knee Angle, Forward Velocity
  spine_k: 2000 N·m/rad   # (searched) spine Y holder: the torso on the pelvis
  spine_d: 15 N·m·s/rad
  trunk_lean: -0.027 rad  # (searched)
  trunk_k: 865 N·m/rad    # (searched)
  trunk_d: 40 N·m·s/rad
  roll_k: 600 N·m/rad
  roll_d: 30 N·m·s/rad
  yaw_k: 150 N·m/rad
  yaw_d: 10 N·m·s/rad
  knee_stance: 0.183 rad  # (searched)
  knee_k: 300 N·m/rad
  knee_d: 15 N·m·s/rad
  fv_gain: -140 N         # (searched)
  stance_ankle_target: 0 rad
  stance_ankle_k: 91 N·m/rad # (searched)
  stance_ankle_d: 5 N·m·s/rad
  ankle_brake_d: 5 N·m·s/rad
  heel_strike_torque: -20 N·m
  heel_strike_hold: 60 ms
  # swing: Lock Hip and the sagittal placement, Lat. Foot Placement, Lock Knee, feet
  psi0: 0.1 rad           # (searched) thigh forward angle at zero speed
  place_kv: 0.211 rad·s/m # (searched) thigh angle per CoM speed (Hof: the foot follows the XcoM; 1/(ω0·L) = 0.35)
  place_kc: 0 rad·s/m       # thigh angle per commanded speed
  place_kd: 0.377 rad/m   # (searched) thigh angle per m of CoM ahead of the stance ankle
  swing_comp: 0.22        # (searched) share of the swing hip's torque the stance hip takes off the pelvis
  place_min: -0.7 rad        # the hip Y target stays inside the joint's range with a margin
  place_max: 0.1 rad
  lock_zone: 0.254 rad    # (searched) Lock Hip's zone starts this far before its target
  lock_k: 31 N·m·s/rad    # (searched)
  lock_kp: 485 N·m/rad    # (searched)
  lock_kd: 20 N·m·s/rad
  swing_hip_x: 0 rad
  hipx_k: 100 N·m/rad
  hipx_d: 15 N·m·s/rad
  lfp_gain: -100 N        # (searched)
  lfp_margin: 8 cm        # (searched)
  swing_hip_z_k: 100 N·m/rad
  swing_hip_z_d: 5 N·m·s/rad
  lock_knee_zone: 0.4 rad
  lock_knee_target: 0.6 rad
  lock_knee_k: 5 N·m·s/rad
  lock_knee_kp: 60 N·m/rad
  lock_knee_kd: 3 N·m·s/rad
  cut_load: 10 N
  cut_knee: 30 N·m
  cut_ankle_ratio: -0.1   # (by hand, on the outcome)
  foot_pitch: -0.1 rad
  swing_ankle_k: 30 N·m/rad
  swing_ankle_d: 1 N·m·s/rad
  swing_roll_k: 20 N·m/rad
  swing_roll_d: 0.5 N·m·s/rad
  # motor patterns: amplitude A, T1 (maximum reached), T2 (maximum ends), T3 (end)
  propel_com: 4.5 cm      # (searched) Leg Propel waits until the CoM is this far ahead of the ankle
  propel_amp: 33 N·m      # (searched)
  propel_t1: 200 ms
  propel_t2: 350 ms
  propel_t3: 450 ms
  propel_knee_ratio: 0.15
  lift_amp: -90 N·m       # (searched)
  lift_t1: 50 ms
  lift_t2: 184 ms         # (searched)
  lift_t3: 325 ms         # (searched)
  lift_knee_ratio: -0.8   # (searched)
  wa_amp: -20 N·m
  wa_t1: 50 ms
  wa_t2: 100 ms
  wa_t3: 200 ms
figures:
  walk:
    title: "B4LC walking (seed 000): two strides — phases, joint angles and torques of the left leg, unit activities"
    window: [20 s, 21.2 s]
    panels:
      - ylabel: phase index (0 = Walking Phase 1 … 4 = Walking Phase 5)
        signals: [walking_phase.left.phase, walking_phase.right.phase]
      - ylabel: foot load (N)
        signals: [robot.heel_l, robot.toe_l, robot.heel_r, robot.toe_r]
      - ylabel: left joint angle (rad)
        signals: [robot.q_l_hip_y, robot.q_l_knee, robot.q_l_ankle_y, robot.q_l_hip_x]
      - ylabel: left joint torque (N·m)
        signals: [left_leg.tau_hip_y.y, left_leg.tau_knee.y, left_leg.tau_ankle_y.y, left_leg.tau_hip_x.y]
      - ylabel: activity, left leg units
        signals: [left_leg.lift_leg.a, left_leg.leg_propel.a, left_leg.weight_acceptance.a, lower_trunk.lock_hip_left.a, left_leg.heel_strike.a, left_leg.cutaneous_reflex.a, lower_trunk.upright_trunk_left.a]
  xcom:
    title: "B4LC walking: the XcoM against the support (left ankle), lateral XcoM and foot placement"
    window: [20 s, 22 s]
    panels:
      - ylabel: sagittal, ahead of the left ankle (m)
        signals: [robot.com_x_l, spinal_cord.forward_velocity_left.xcom]
      - ylabel: frontal, left of the left ankle (m)
        signals: [robot.com_y_l, lower_trunk.lat_foot_placem_left.xcom]
      - ylabel: hip X (rad)
        signals: [robot.q_l_hip_x, robot.q_r_hip_x]
  speed:
    title: "B4LC: stand, walking initiation, cyclic walking, termination — CoM speed (walking_speed: the command the walking units see) and distance"
    panels:
      - ylabel: CoM speed (m/s)
        signals: [robot.com_vx, robot.com_vy, brain.v_cmd.y, brain.walking_speed.y]
      - ylabel: distance (m)
        signals: [robot.distance]
      - ylabel: trunk and pelvis pitch (rad)
        signals: [robot.trunk_pitch, robot.pelvis_pitch, robot.pelvis_roll]
modules:
  robot: { kind: b4lc }
  push_x: { kind: pulse, params: { delay: $push_at, width: $push_width, period: $push_period, amplitude: $push_x } }
  push_y: { kind: pulse, params: { delay: $push_at, width: $push_width, period: $push_period, amplitude: $push_y } }
  brain:                    # "Brain Network" (L404–L412)
    modules:
      v_cmd: { kind: constant, params: { value: $v_cmd } }
      walk_command: { kind: step, params: { at: $walk_at } }
      walking: { kind: constant, params: { value: $walk } }   # the GUI's Walking slider
      walk_desire: { kind: product }
      stand: { kind: behavior, params: { stimulation: enabled } }
      walk: { kind: behavior, params: { stimulation: enabled } }
      walking_initiation: { kind: sequence_stimulator }
      walking_cyclic: { kind: sequence_stimulator }   # its threshold is start_load's
      # the load share that starts Walking Cyclic: init_load, init_load_again after a termination
      start_load: { kind: sum, params: { bias: $init_load } }
      start_load_again: { kind: gain, params: { k: $init_load_again - $init_load } }
      # Walking Termination: active while cyclic walking goes on without Walk (a = ι = cyclic·(1 − walk));
      # it keeps Walking Cyclic stimulated until the closing step has ended on both feet
      walking_termination: { kind: behavior }
      cyclic_stimulation: { kind: fusion_max, params: { inputs: 2, stimulation: enabled } }
      # the speed command the walking units see: v_cmd while Walk is active, 0 while terminating
      walking_speed: { kind: behavior, params: { stimulation: enabled } }
      # once a termination has ended in Stand (latched): Stand then centres on the measured feet
      terminated: { kind: sequence_stimulator, params: { stimulation: enabled } }
      # Stiffness Control: the Stand holders' stiffness follows Stand with a first-order lag from a
      # floor, so that Stand takes the walking posture over without a jump (1 while standing)
      stiffness_control: { kind: behavior }
      stiffness_lag: { kind: integrator, params: { k: 1 s / $stand_rise, initial: 1 } }
      stiffness_error: { kind: sum }
      neg_stiffness_lag: { kind: gain, params: { k: -1 } }
      stiffness_share: { kind: gain, params: { k: 1 - $stand_floor } }
      stiffness_level: { kind: sum, params: { bias: $stand_floor } }
    connections:
      - walk_command.y -> walk_desire.u
      - walking.y -> walk_desire.u
      - walk_desire.y -> walk.desire
      - walk.a -> cyclic_stimulation.a0
      - walking_termination.a -> cyclic_stimulation.a1
      - { from: walking_cyclic.a, to: walking_termination.s, delay: 1 }
      - walk.a -> walking_termination.i
      - v_cmd.y -> walking_speed.u
      - walking_termination.a -> walking_speed.i
      - stand.a -> stiffness_error.u
      - stiffness_lag.y -> neg_stiffness_lag.u
      - neg_stiffness_lag.y -> stiffness_error.u
      - stiffness_error.y -> stiffness_lag.u
      - stiffness_lag.y -> stiffness_share.u
      - stiffness_share.y -> stiffness_level.u
      - stiffness_level.y -> stiffness_control.desire
      - stand.a -> stiffness_control.s
      - { from: walking_cyclic.a, to: stand.i, delay: 1 }   # Walking Cyclic ends Stand
      - walk.a -> walking_initiation.s
      - stand.a -> walking_initiation.prev
      - { from: walking_cyclic.a, to: walking_initiation.i, delay: 1 }
      - cyclic_stimulation.a -> walking_cyclic.s
      - walking_initiation.a -> walking_cyclic.prev
  walking_phase:            # "Walking Phase" (L413–L429)
    modules:
      stand: { kind: behavior }
      walking_initiation_right: { kind: behavior }   # right foot stance, the left steps first
      init_shift: { kind: constant, params: { value: -$lat_shift / 1 m } }
      spg_walking: { kind: behavior }
      left:
        kind: phase_machine
        params: { initial: 2, thresholds: [1e9, 1e9, $toe_off_load / 1 N, 1.5, $strike_load / 1 N], directions: [1, 1, -1, 1, 1], force: [3, 0, -1, -1, -1], min_time: 50 ms }
      right:
        kind: phase_machine
        params: { initial: 0, thresholds: [1e9, 1e9, $toe_off_load / 1 N, 1.5, $strike_load / 1 N], directions: [1, 1, -1, 1, 1], force: [3, 0, -1, -1, -1], min_time: 50 ms }
      walking_phase_1_left: { kind: behavior }   # weight acceptance
      walking_phase_2_left: { kind: behavior }   # loading / propulsion
      walking_phase_3_left: { kind: behavior }   # trunk stabilisation, double support
      walking_phase_4_left: { kind: behavior }   # toe lift-off / swing
      walking_phase_5_left: { kind: behavior }   # heel strike
      walking_phase_1_right: { kind: behavior }   # weight acceptance
      walking_phase_2_right: { kind: behavior }   # loading / propulsion
      walking_phase_3_right: { kind: behavior }   # trunk stabilisation, double support
      walking_phase_4_right: { kind: behavior }   # toe lift-off / swing
      walking_phase_5_right: { kind: behavior }   # heel strike
      # Walking Termination (not units of the seed's tables, which name only the brain's behavior):
      # the closing step, once the CoM is slower than v_close; then Stand, once both feet are
      # loaded side by side
      closing_step: { kind: sequence_stimulator }
      trailing: { kind: fusion_max, params: { inputs: 2, stimulation: enabled } }   # a leg in Walking Phase 3 (double support, before its swing)
      slow: { kind: sigmoid, params: { threshold: $v_close * 1 s / 1 m, slope: -100 } }
      swinging: { kind: fusion_max, params: { inputs: 2, stimulation: enabled } }   # a leg in Walking Phase 4 (toe lift-off, swing)
      closing_swing: { kind: sequence_stimulator }   # the closing step's leg has left the ground
      feet_together: { kind: sequence_stimulator }
      loaded_left: { kind: sigmoid, params: { threshold: $stand_load / 1 N, slope: 0.2 } }
      loaded_right: { kind: sigmoid, params: { threshold: $stand_load / 1 N, slope: 0.2 } }
      neg_com_x_left: { kind: gain, params: { k: -1 } }
      foot_gap: { kind: sum }             # left ankle ahead of the right ankle (m)
      neg_com_y_left: { kind: gain, params: { k: -1 } }
      foot_width: { kind: sum }           # left ankle left of the right ankle (m)
      half_width_left: { kind: gain, params: { k: -0.5 } }    # the feet's midpoint, left of the left ankle
      half_width_right: { kind: gain, params: { k: 0.5 } }    # and left of the right ankle
      gap_above: { kind: sigmoid, params: { threshold: -$close_gap / 1 m, slope: 200 } }
      gap_below: { kind: sigmoid, params: { threshold: $close_gap / 1 m, slope: -200 } }
      xcom_inside_left: { kind: sigmoid, params: { threshold: -$stand_xcom_margin / 1 m, slope: -200 } }   # frontal XcoM right of the left ankle
      xcom_inside_right: { kind: sigmoid, params: { threshold: $stand_xcom_margin / 1 m, slope: 200 } }   # and left of the right ankle
      wide_enough: { kind: sigmoid, params: { threshold: $stand_width_min / 1 m, slope: 200 } }
      not_sliding_left: { kind: sigmoid, params: { threshold: -$stand_vy_max * 1 s / 1 m, slope: 100 } }   # the CoM not moving sideways to the right faster than stand_vy_max
      not_sliding_right: { kind: sigmoid, params: { threshold: $stand_vy_max * 1 s / 1 m, slope: -100 } }  # nor to the left
      xcom_behind_toes_left: { kind: sigmoid, params: { threshold: $stand_xcom_ahead / 1 m, slope: -200 } }    # sagittal XcoM over the left foot, not beyond its toes
      xcom_behind_toes_right: { kind: sigmoid, params: { threshold: $stand_xcom_ahead / 1 m, slope: -200 } }
      together: { kind: product }
    connections:
      - left.phase -> right.other
      - right.phase -> left.other
      - slow.y -> closing_step.cond
      - walking_phase_3_left.a -> trailing.a0
      - walking_phase_3_right.a -> trailing.a1
      - trailing.a -> closing_step.prev
      - walking_phase_4_left.a -> swinging.a0
      - walking_phase_4_right.a -> swinging.a1
      - closing_step.a -> closing_swing.prev
      - swinging.a -> closing_swing.cond
      - closing_swing.a -> feet_together.prev
      - loaded_left.y -> together.u
      - loaded_right.y -> together.u
      - neg_com_x_left.y -> foot_gap.u
      - foot_gap.y -> gap_above.u
      - foot_gap.y -> gap_below.u
      - gap_above.y -> together.u
      - gap_below.y -> together.u
      - xcom_inside_left.y -> together.u
      - foot_width.y -> wide_enough.u
      - wide_enough.y -> together.u
      - xcom_inside_right.y -> together.u
      - xcom_behind_toes_left.y -> together.u
      - not_sliding_left.y -> together.u
      - not_sliding_right.y -> together.u
      - xcom_behind_toes_right.y -> together.u
      - together.y -> feet_together.cond
  spinal_cord:              # "Reflexes Spinal Cord" (L430–L443)
    modules:
      # Balance Ankle Pitch's gain: xcom_gain, xcom_gain_stand once a Walking Termination has stood
      balance_ankle_pitch_gain: { kind: sum, params: { bias: $xcom_gain / 1 N } }
      balance_ankle_pitch_gain_after: { kind: gain, params: { k: ($xcom_gain_stand - $xcom_gain) / 1 N } }
      balance_ankle_pitch_left: { kind: xcom_reflex, params: { length: $l_pend, target: $xcom_target } }
      forward_velocity_left: { kind: xcom_reflex, params: { length: $l_pend, gain: $fv_gain } }
      forward_velocity_target_left: { kind: sum }
      velocity_xcom_left: { kind: gain, params: { k: $inv_omega0 / 1 s } }
      balance_ankle_pitch_right: { kind: xcom_reflex, params: { length: $l_pend, target: $xcom_target } }
      forward_velocity_right: { kind: xcom_reflex, params: { length: $l_pend, gain: $fv_gain } }
      forward_velocity_target_right: { kind: sum }
      velocity_xcom_right: { kind: gain, params: { k: $inv_omega0 / 1 s } }
  lower_trunk:              # "Reflex Network Lower Trunk" (L444–L464)
    modules:
      balance_spine_x: { kind: feedback_reflex, params: { stimulation: enabled, target: 0 rad, stiffness: 400 N·m/rad, damping: 10 N·m·s/rad } }
      hold_spine_y: { kind: feedback_reflex, params: { stimulation: enabled, target: 0 rad, stiffness: $spine_k, damping: $spine_d } }
      hold_spine_z: { kind: feedback_reflex, params: { stimulation: enabled, target: 0 rad, stiffness: 200 N·m/rad, damping: 10 N·m·s/rad } }
      upright_trunk_left: { kind: feedback_reflex, params: { target: $trunk_lean, stiffness: $trunk_k, damping: $trunk_d } }
      upright_trunk_left_hip: { kind: gain, params: { k: -1 } }
      control_pelvis_roll_left: { kind: feedback_reflex, params: { target: 0 rad, stiffness: $roll_k, damping: $roll_d } }
      control_pelvis_roll_left_hip: { kind: gain, params: { k: -1 } }
      control_pelvis_yaw_left: { kind: feedback_reflex, params: { target: $direction, stiffness: $yaw_k, damping: $yaw_d } }
      control_pelvis_yaw_left_hip: { kind: gain, params: { k: -1 } }
      hold_joint_pos_hip_x_left: { kind: feedback_reflex, params: { target: 1 * $swing_hip_x, stiffness: $hipx_k, damping: $hipx_d } }
      lat_foot_placem_left: { kind: xcom_reflex, params: { length: $l_pend, gain: $lfp_gain, target: -1 * $lfp_margin } }
      lock_hip_left: { kind: lock_hip, params: { direction: -1, k_torque: $lock_k, kp: $lock_kp, kd: $lock_kd } }
      foot_placement_left: { kind: sum, params: { bias: -$psi0 / 1 rad } }
      placement_speed_left: { kind: gain, params: { k: -$place_kv * 1 m / 1 s / 1 rad } }
      placement_cmd_left: { kind: gain, params: { k: $place_kc * 1 m / 1 s / 1 rad } }
      placement_limit_left: { kind: clamp, params: { min: $place_min / 1 rad, max: $place_max / 1 rad } }
      placement_d_left: { kind: gain, params: { k: -$place_kd * 1 m / 1 rad } }
      swing_compensation_left: { kind: behavior }
      swing_compensation_left_hip: { kind: gain, params: { k: -$swing_comp } }
      lock_zone_left: { kind: sum, params: { bias: $lock_zone / 1 rad } }
      placement_walk_left: { kind: behavior, params: { stimulation: enabled } }   # the walking placement, inhibited by the closing step
      placement_close_left: { kind: behavior }    # the closing step's placement: the other (stance) hip's angle
      placement_target_left: { kind: sum }
      close_target_left: { kind: sum, params: { bias: $close_k * $close_xcom / 1 rad } }   # α̂ = stance hip angle − close_k·(XcoM − close_xcom)
      close_width_left: { kind: sum, params: { bias: $close_k * $stand_width / 1 rad } }   # hip X target = q ± close_k·(stand_width − foot width)
      close_width_gain_left: { kind: gain, params: { k: -$close_k * 1 m / 1 rad } }
      close_capture_left: { kind: gain, params: { k: -$close_k * 1 m / 1 rad } }
      close_hip_x_left: { kind: feedback_reflex, params: { stiffness: $close_hip_x_k, damping: $close_hip_x_d } }   # closing step: the swing foot to hip width beside the stance foot
      upright_trunk_right: { kind: feedback_reflex, params: { target: $trunk_lean, stiffness: $trunk_k, damping: $trunk_d } }
      upright_trunk_right_hip: { kind: gain, params: { k: -1 } }
      control_pelvis_roll_right: { kind: feedback_reflex, params: { target: 0 rad, stiffness: $roll_k, damping: $roll_d } }
      control_pelvis_roll_right_hip: { kind: gain, params: { k: -1 } }
      control_pelvis_yaw_right: { kind: feedback_reflex, params: { target: $direction, stiffness: $yaw_k, damping: $yaw_d } }
      control_pelvis_yaw_right_hip: { kind: gain, params: { k: -1 } }
      hold_joint_pos_hip_x_right: { kind: feedback_reflex, params: { target: -1 * $swing_hip_x, stiffness: $hipx_k, damping: $hipx_d } }
      lat_foot_placem_right: { kind: xcom_reflex, params: { length: $l_pend, gain: $lfp_gain, target: --1 * $lfp_margin } }
      lock_hip_right: { kind: lock_hip, params: { direction: -1, k_torque: $lock_k, kp: $lock_kp, kd: $lock_kd } }
      foot_placement_right: { kind: sum, params: { bias: -$psi0 / 1 rad } }
      placement_speed_right: { kind: gain, params: { k: -$place_kv * 1 m / 1 s / 1 rad } }
      placement_cmd_right: { kind: gain, params: { k: $place_kc * 1 m / 1 s / 1 rad } }
      placement_limit_right: { kind: clamp, params: { min: $place_min / 1 rad, max: $place_max / 1 rad } }
      placement_d_right: { kind: gain, params: { k: -$place_kd * 1 m / 1 rad } }
      swing_compensation_right: { kind: behavior }
      swing_compensation_right_hip: { kind: gain, params: { k: -$swing_comp } }
      lock_zone_right: { kind: sum, params: { bias: $lock_zone / 1 rad } }
      placement_walk_right: { kind: behavior, params: { stimulation: enabled } }   # the walking placement, inhibited by the closing step
      placement_close_right: { kind: behavior }    # the closing step's placement: the other (stance) hip's angle
      placement_target_right: { kind: sum }
      close_target_right: { kind: sum, params: { bias: $close_k * $close_xcom / 1 rad } }   # α̂ = stance hip angle − close_k·(XcoM − close_xcom)
      close_width_right: { kind: sum, params: { bias: -$close_k * $stand_width / 1 rad } }   # hip X target = q ± close_k·(stand_width − foot width)
      close_width_gain_right: { kind: gain, params: { k: $close_k * 1 m / 1 rad } }
      close_capture_right: { kind: gain, params: { k: -$close_k * 1 m / 1 rad } }
      close_hip_x_right: { kind: feedback_reflex, params: { stiffness: $close_hip_x_k, damping: $close_hip_x_d } }   # closing step: the swing foot to hip width beside the stance foot
  left_leg: { template: b4lc_leg, params: {
      side: 1, l_pend: $l_pend, lat_gain: $lat_gain, lat_mid: $lat_mid,
      heel_on: $heel_on, heel_strike_hold: $heel_strike_hold,
      heel_strike_torque: $heel_strike_torque, ankle_brake_d: $ankle_brake_d,
      stance_ankle_target: $stance_ankle_target, stance_ankle_k: $stance_ankle_k,
      stance_ankle_d: $stance_ankle_d, knee_stance: $knee_stance, knee_k: $knee_k, knee_d: $knee_d,
      lock_knee_zone: $lock_knee_zone, lock_knee_target: $lock_knee_target,
      lock_knee_k: $lock_knee_k, lock_knee_kp: $lock_knee_kp, lock_knee_kd: $lock_knee_kd,
      cut_load: $cut_load, cut_knee: $cut_knee, cut_ankle_ratio: $cut_ankle_ratio,
      swing_ankle_k: $swing_ankle_k, swing_ankle_d: $swing_ankle_d, foot_pitch: $foot_pitch,
      swing_roll_k: $swing_roll_k, swing_roll_d: $swing_roll_d, swing_hip_z_k: $swing_hip_z_k,
      swing_hip_z_d: $swing_hip_z_d, propel_com: $propel_com, propel_amp: $propel_amp,
      propel_t1: $propel_t1, propel_t2: $propel_t2, propel_t3: $propel_t3,
      propel_knee_ratio: $propel_knee_ratio, lift_amp: $lift_amp, lift_t1: $lift_t1,
      lift_t2: $lift_t2, lift_t3: $lift_t3, lift_knee_ratio: $lift_knee_ratio, wa_amp: $wa_amp,
      wa_t1: $wa_t1, wa_t2: $wa_t2, wa_t3: $wa_t3 } }
  right_leg: { template: b4lc_leg, params: {
      side: -1, l_pend: $l_pend, lat_gain: $lat_gain, lat_mid: $lat_mid,
      heel_on: $heel_on, heel_strike_hold: $heel_strike_hold,
      heel_strike_torque: $heel_strike_torque, ankle_brake_d: $ankle_brake_d,
      stance_ankle_target: $stance_ankle_target, stance_ankle_k: $stance_ankle_k,
      stance_ankle_d: $stance_ankle_d, knee_stance: $knee_stance, knee_k: $knee_k, knee_d: $knee_d,
      lock_knee_zone: $lock_knee_zone, lock_knee_target: $lock_knee_target,
      lock_knee_k: $lock_knee_k, lock_knee_kp: $lock_knee_kp, lock_knee_kd: $lock_knee_kd,
      cut_load: $cut_load, cut_knee: $cut_knee, cut_ankle_ratio: $cut_ankle_ratio,
      swing_ankle_k: $swing_ankle_k, swing_ankle_d: $swing_ankle_d, foot_pitch: $foot_pitch,
      swing_roll_k: $swing_roll_k, swing_roll_d: $swing_roll_d, swing_hip_z_k: $swing_hip_z_k,
      swing_hip_z_d: $swing_hip_z_d, propel_com: $propel_com, propel_amp: $propel_amp,
      propel_t1: $propel_t1, propel_t2: $propel_t2, propel_t3: $propel_t3,
      propel_knee_ratio: $propel_knee_ratio, lift_amp: $lift_amp, lift_t1: $lift_t1,
      lift_t2: $lift_t2, lift_t3: $lift_t3, lift_knee_ratio: $lift_knee_ratio, wa_amp: $wa_amp,
      wa_t1: $wa_t1, wa_t2: $wa_t2, wa_t3: $wa_t3 } }
  push_recovery:            # seed 000's learnt push-recovery reflexes: "RL learns hip and ankle joints", "RL learns knee joints" (L863–L876)
    modules:
      neg_v_cmd: { kind: gain, params: { k: -1 } }
      overspeed: { kind: sum }            # s = v − v_cmd (m/s): the CoM's forward speed over the walking units' command
      # the policies, between the phases and the reflexes: torque (N·m) = θᵀΦ(s), on the stance leg
      # only, only while Walk is active (a termination brakes the command to 0, and the overspeed
      # s = v would then drive them at their largest centres) and only up to the speed command
      # they were learnt at (pr_v_max); θ as EM learnt it (seed 1)
      hip: { kind: rbf_policy, params: { centres: $pr_centres, widths: [$pr_width],
        w0: -1.4386652459679095, w1: -5.441697555760796, w2: -0.7755902455413856, w3: -10.763154429515145, w4: 6.463111095458656 } }
      knee: { kind: rbf_policy, params: { centres: $pr_centres, widths: [$pr_width],
        w0: 3.7983735469223032, w1: 1.0347072061743743, w2: 9.833742960230003, w3: -0.4339799511058315, w4: 26.216806611845875 } }
      ankle: { kind: rbf_policy, params: { centres: $pr_centres, widths: [$pr_width],
        w0: 14.8399230395227, w1: -1.0662877559289057, w2: 7.8737907632543545, w3: -1.2769631420604566, w4: 2.500955129485733 } }
      neg_v_over: { kind: gain, params: { k: -1 m/s / $pr_v_off } }   # −v_cmd / pr_v_off (v_cmd in m/s)
      v_over: { kind: sum, params: { bias: 2 + $pr_v_max / $pr_v_off } }   # 2 − (v_cmd − pr_v_max)/pr_v_off
      learnt_speed: { kind: clamp }       # into [0, 1]: 1 up to pr_v_max + pr_v_off, 0 from pr_v_max + 2·pr_v_off
      on: { kind: product }               # and Walk active
      hip_left: { kind: product }
      hip_right: { kind: product }
      knee_left: { kind: product }
      knee_right: { kind: product }
      ankle_left: { kind: product }
      ankle_right: { kind: product }
      # the seed's reward r(t) = exp(−k_s|ΔXcoM_s| − k_l|ΔXcoM_l|), read as a Gaussian of the
      # CoM's speed errors (docs/b4lc.md), counted from the first push on: R = ∫ r dt
      reward: { kind: rbf_policy, params: { states: 2, centres: [0, 0], widths: [$pr_sigma_s, $pr_sigma_l], w0: 1 } }
      pushed: { kind: step, params: { at: $push_at } }
      reward_after_push: { kind: product }
      return: { kind: integrator }
  arms:                     # arm holders (not a GUI group; the seed's Arm Swing is not built)
    modules:
      hold_l_shoulder_x: { kind: feedback_reflex, params: { stimulation: enabled, target: 0.1 rad, stiffness: 40 N·m/rad, damping: 3 N·m·s/rad } }
      hold_l_shoulder_y: { kind: feedback_reflex, params: { stimulation: enabled, target: 0 rad, stiffness: 40 N·m/rad, damping: 3 N·m·s/rad } }
      hold_l_elbow: { kind: feedback_reflex, params: { stimulation: enabled, target: -0.3 rad, stiffness: 15 N·m/rad, damping: 1 N·m·s/rad } }
      hold_r_shoulder_x: { kind: feedback_reflex, params: { stimulation: enabled, target: -0.1 rad, stiffness: 40 N·m/rad, damping: 3 N·m·s/rad } }
      hold_r_shoulder_y: { kind: feedback_reflex, params: { stimulation: enabled, target: 0 rad, stiffness: 40 N·m/rad, damping: 3 N·m·s/rad } }
      hold_r_elbow: { kind: feedback_reflex, params: { stimulation: enabled, target: -0.3 rad, stiffness: 15 N·m/rad, damping: 1 N·m·s/rad } }
connections:
  - brain.v_cmd.y -> robot.v_ref          # V_ref of the seed's speed measures (report)
  - push_x.y -> robot.push_fx
  - push_y.y -> robot.push_fy
  # push recovery: state, the stance leg's gates, the compensation torques, the reward
  - robot.com_vx -> push_recovery.overspeed.u
  - brain.walking_speed.y -> push_recovery.neg_v_cmd.u
  - push_recovery.neg_v_cmd.y -> push_recovery.overspeed.u
  - push_recovery.overspeed.y -> push_recovery.hip.s0
  - push_recovery.overspeed.y -> push_recovery.knee.s0
  - push_recovery.overspeed.y -> push_recovery.ankle.s0
  - brain.v_cmd.y -> push_recovery.neg_v_over.u
  - push_recovery.neg_v_over.y -> push_recovery.v_over.u
  - push_recovery.v_over.y -> push_recovery.learnt_speed.u
  - push_recovery.learnt_speed.y -> push_recovery.on.u
  - brain.walk.a -> push_recovery.on.u
  - push_recovery.on.y -> push_recovery.hip_left.u
  - push_recovery.on.y -> push_recovery.hip_right.u
  - push_recovery.on.y -> push_recovery.knee_left.u
  - push_recovery.on.y -> push_recovery.knee_right.u
  - push_recovery.on.y -> push_recovery.ankle_left.u
  - push_recovery.on.y -> push_recovery.ankle_right.u
  - push_recovery.hip.a -> push_recovery.hip_left.u
  - robot.contact_l -> push_recovery.hip_left.u
  - push_recovery.hip.a -> push_recovery.hip_right.u
  - robot.contact_r -> push_recovery.hip_right.u
  - push_recovery.knee.a -> push_recovery.knee_left.u
  - robot.contact_l -> push_recovery.knee_left.u
  - push_recovery.knee.a -> push_recovery.knee_right.u
  - robot.contact_r -> push_recovery.knee_right.u
  - push_recovery.ankle.a -> push_recovery.ankle_left.u
  - robot.contact_l -> push_recovery.ankle_left.u
  - push_recovery.ankle.a -> push_recovery.ankle_right.u
  - robot.contact_r -> push_recovery.ankle_right.u
  - push_recovery.hip_left.y -> left_leg.tau_hip_y.u
  - push_recovery.hip_right.y -> right_leg.tau_hip_y.u
  - push_recovery.knee_left.y -> left_leg.tau_knee.u
  - push_recovery.knee_right.y -> right_leg.tau_knee.u
  - push_recovery.ankle_left.y -> left_leg.tau_ankle_y.u
  - push_recovery.ankle_right.y -> right_leg.tau_ankle_y.u
  - push_recovery.overspeed.y -> push_recovery.reward.s0
  - robot.com_vy -> push_recovery.reward.s1
  - push_recovery.reward.a -> push_recovery.reward_after_push.u
  - push_recovery.pushed.y -> push_recovery.reward_after_push.u
  - push_recovery.reward_after_push.y -> push_recovery.return.u
  # brain → walking phase
  - brain.walking_termination.a -> walking_phase.closing_step.s
  - brain.walking_termination.a -> walking_phase.closing_swing.s
  - brain.walking_termination.a -> walking_phase.feet_together.s
  - { from: walking_phase.feet_together.a, to: brain.walking_cyclic.i, delay: 1 }
  - robot.com_vx -> walking_phase.slow.u
  - robot.load_l -> walking_phase.loaded_left.u
  - robot.load_r -> walking_phase.loaded_right.u
  - robot.com_x_l -> walking_phase.neg_com_x_left.u
  - robot.com_x_r -> walking_phase.foot_gap.u
  - left_leg.lat_balance_ankle.xcom -> walking_phase.xcom_inside_left.u
  - right_leg.lat_balance_ankle.xcom -> walking_phase.xcom_inside_right.u
  - spinal_cord.forward_velocity_left.xcom -> walking_phase.xcom_behind_toes_left.u
  - robot.com_vy -> walking_phase.not_sliding_left.u
  - robot.com_vy -> walking_phase.not_sliding_right.u
  - spinal_cord.forward_velocity_right.xcom -> walking_phase.xcom_behind_toes_right.u
  - robot.com_y_l -> walking_phase.neg_com_y_left.u
  - walking_phase.neg_com_y_left.y -> walking_phase.foot_width.u
  - robot.com_y_r -> walking_phase.foot_width.u
  - walking_phase.foot_width.y -> walking_phase.half_width_left.u
  - walking_phase.half_width_left.y -> left_leg.stand_mid.u
  - { from: walking_phase.feet_together.a, to: brain.terminated.cond, delay: 1 }
  # walking again after a termination: the initiation puts both phase machines back into their
  # entry phases, and cyclic walking ends the terminated Stand's settings (as at the first start)
  - brain.walking_initiation.a -> walking_phase.left.reset
  - brain.walking_initiation.a -> walking_phase.right.reset
  - brain.walking_cyclic.a -> brain.terminated.reset
  - brain.terminated.a -> left_leg.lat_mid_walk.i
  - brain.terminated.a -> left_leg.lat_mid_stand.s
  - brain.terminated.a -> right_leg.lat_mid_walk.i
  - brain.terminated.a -> right_leg.lat_mid_stand.s
  - walking_phase.foot_width.y -> walking_phase.half_width_right.u
  - walking_phase.half_width_right.y -> right_leg.stand_mid.u
  - brain.stand.a -> walking_phase.stand.s
  - brain.stiffness_control.a -> walking_phase.stand.desire
  - brain.walking_initiation.a -> walking_phase.walking_initiation_right.s
  - walking_phase.init_shift.y -> walking_phase.walking_initiation_right.u
  - brain.walking_cyclic.a -> walking_phase.spg_walking.s
  - robot.load_frac_r -> brain.walking_cyclic.cond
  - brain.terminated.a -> brain.start_load_again.u
  - brain.start_load_again.y -> brain.start_load.u
  - brain.start_load.y -> brain.walking_cyclic.threshold
  # spine and arms
  - robot.trunk_roll -> lower_trunk.balance_spine_x.angle
  - robot.trunk_roll_rate -> lower_trunk.balance_spine_x.omega
  - lower_trunk.balance_spine_x.tau -> robot.tau_spine_x
  - robot.q_spine_y -> lower_trunk.hold_spine_y.angle
  - robot.w_spine_y -> lower_trunk.hold_spine_y.omega
  - lower_trunk.hold_spine_y.tau -> robot.tau_spine_y
  - robot.q_spine_z -> lower_trunk.hold_spine_z.angle
  - robot.w_spine_z -> lower_trunk.hold_spine_z.omega
  - lower_trunk.hold_spine_z.tau -> robot.tau_spine_z
  - robot.q_l_shoulder_x -> arms.hold_l_shoulder_x.angle
  - robot.w_l_shoulder_x -> arms.hold_l_shoulder_x.omega
  - arms.hold_l_shoulder_x.tau -> robot.tau_l_shoulder_x
  - robot.q_l_shoulder_y -> arms.hold_l_shoulder_y.angle
  - robot.w_l_shoulder_y -> arms.hold_l_shoulder_y.omega
  - arms.hold_l_shoulder_y.tau -> robot.tau_l_shoulder_y
  - robot.q_l_elbow -> arms.hold_l_elbow.angle
  - robot.w_l_elbow -> arms.hold_l_elbow.omega
  - arms.hold_l_elbow.tau -> robot.tau_l_elbow
  - robot.q_r_shoulder_x -> arms.hold_r_shoulder_x.angle
  - robot.w_r_shoulder_x -> arms.hold_r_shoulder_x.omega
  - arms.hold_r_shoulder_x.tau -> robot.tau_r_shoulder_x
  - robot.q_r_shoulder_y -> arms.hold_r_shoulder_y.angle
  - robot.w_r_shoulder_y -> arms.hold_r_shoulder_y.omega
  - arms.hold_r_shoulder_y.tau -> robot.tau_r_shoulder_y
  - robot.q_r_elbow -> arms.hold_r_elbow.angle
  - robot.w_r_elbow -> arms.hold_r_elbow.omega
  - arms.hold_r_elbow.tau -> robot.tau_r_elbow
  # plant ↔ legs
  - robot.q_l_hip_y -> left_leg.q_hip_y.u
  - robot.w_l_hip_y -> left_leg.w_hip_y.u
  - robot.q_l_hip_x -> left_leg.q_hip_x.u
  - robot.w_l_hip_x -> left_leg.w_hip_x.u
  - robot.q_l_hip_z -> left_leg.q_hip_z.u
  - robot.w_l_hip_z -> left_leg.w_hip_z.u
  - robot.q_l_knee -> left_leg.q_knee.u
  - robot.w_l_knee -> left_leg.w_knee.u
  - robot.q_l_ankle_y -> left_leg.q_ankle_y.u
  - robot.w_l_ankle_y -> left_leg.w_ankle_y.u
  - robot.q_l_ankle_x -> left_leg.q_ankle_x.u
  - robot.w_l_ankle_x -> left_leg.w_ankle_x.u
  - robot.heel_l -> left_leg.heel.u
  - robot.load_l -> left_leg.load.u
  - robot.contact_l -> left_leg.contact.u
  - robot.com_x_l -> left_leg.com_x.u
  - robot.com_y_l -> left_leg.com_y.u
  - robot.com_vx -> left_leg.com_vx.u
  - robot.com_vy -> left_leg.com_vy.u
  - robot.pelvis_pitch -> left_leg.pelvis_pitch.u
  - robot.pelvis_roll -> left_leg.pelvis_roll.u
  - brain.walking_speed.y -> left_leg.v_cmd.u
  - left_leg.tau_hip_y.y -> robot.tau_l_hip_y
  - left_leg.tau_hip_x.y -> robot.tau_l_hip_x
  - left_leg.tau_hip_z.y -> robot.tau_l_hip_z
  - left_leg.tau_knee.y -> robot.tau_l_knee
  - left_leg.tau_ankle_y.y -> robot.tau_l_ankle_y
  - left_leg.tau_ankle_x.y -> robot.tau_l_ankle_x
  - robot.q_r_hip_y -> right_leg.q_hip_y.u
  - robot.w_r_hip_y -> right_leg.w_hip_y.u
  - robot.q_r_hip_x -> right_leg.q_hip_x.u
  - robot.w_r_hip_x -> right_leg.w_hip_x.u
  - robot.q_r_hip_z -> right_leg.q_hip_z.u
  - robot.w_r_hip_z -> right_leg.w_hip_z.u
  - robot.q_r_knee -> right_leg.q_knee.u
  - robot.w_r_knee -> right_leg.w_knee.u
  - robot.q_r_ankle_y -> right_leg.q_ankle_y.u
  - robot.w_r_ankle_y -> right_leg.w_ankle_y.u
  - robot.q_r_ankle_x -> right_leg.q_ankle_x.u
  - robot.w_r_ankle_x -> right_leg.w_ankle_x.u
  - robot.heel_r -> right_leg.heel.u
  - robot.load_r -> right_leg.load.u
  - robot.contact_r -> right_leg.contact.u
  - robot.com_x_r -> right_leg.com_x.u
  - robot.com_y_r -> right_leg.com_y.u
  - robot.com_vx -> right_leg.com_vx.u
  - robot.com_vy -> right_leg.com_vy.u
  - robot.pelvis_pitch -> right_leg.pelvis_pitch.u
  - robot.pelvis_roll -> right_leg.pelvis_roll.u
  - brain.walking_speed.y -> right_leg.v_cmd.u
  - right_leg.tau_hip_y.y -> robot.tau_r_hip_y
  - right_leg.tau_hip_x.y -> robot.tau_r_hip_x
  - right_leg.tau_hip_z.y -> robot.tau_r_hip_z
  - right_leg.tau_knee.y -> robot.tau_r_knee
  - right_leg.tau_ankle_y.y -> robot.tau_r_ankle_y
  - right_leg.tau_ankle_x.y -> robot.tau_r_ankle_x
  # lower trunk, left: Upright Trunk and Control Pelvis Roll/Yaw on the stance hip
  - left_leg.ph12.a -> lower_trunk.upright_trunk_left.s
  - robot.pelvis_pitch -> lower_trunk.upright_trunk_left.angle
  - robot.pelvis_pitch_rate -> lower_trunk.upright_trunk_left.omega
  - lower_trunk.upright_trunk_left.tau -> lower_trunk.upright_trunk_left_hip.u
  - lower_trunk.upright_trunk_left_hip.y -> left_leg.tau_hip_y.u
  - left_leg.ph123.a -> lower_trunk.control_pelvis_roll_left.s
  - robot.pelvis_roll -> lower_trunk.control_pelvis_roll_left.angle
  - robot.pelvis_roll_rate -> lower_trunk.control_pelvis_roll_left.omega
  - lower_trunk.control_pelvis_roll_left.tau -> lower_trunk.control_pelvis_roll_left_hip.u
  - lower_trunk.control_pelvis_roll_left_hip.y -> left_leg.tau_hip_x.u
  - left_leg.ph123.a -> lower_trunk.control_pelvis_yaw_left.s
  - robot.pelvis_yaw -> lower_trunk.control_pelvis_yaw_left.angle
  - robot.pelvis_yaw_rate -> lower_trunk.control_pelvis_yaw_left.omega
  - lower_trunk.control_pelvis_yaw_left.tau -> lower_trunk.control_pelvis_yaw_left_hip.u
  - lower_trunk.control_pelvis_yaw_left_hip.y -> left_leg.tau_hip_z.u
  # swing hip X: Hold Joint Pos Hip X damps, Lat. Foot Placement puts the foot outward of the XcoM
  - left_leg.ph45.a -> lower_trunk.hold_joint_pos_hip_x_left.s
  - left_leg.q_hip_x.y -> lower_trunk.hold_joint_pos_hip_x_left.angle
  - left_leg.w_hip_x.y -> lower_trunk.hold_joint_pos_hip_x_left.omega
  - lower_trunk.hold_joint_pos_hip_x_left.tau -> left_leg.tau_hip_x.u
  - left_leg.ph45.a -> lower_trunk.lat_foot_placem_left.s
  - left_leg.com_y.y -> lower_trunk.lat_foot_placem_left.d
  - robot.com_vy -> lower_trunk.lat_foot_placem_left.d_dot
  - lower_trunk.lat_foot_placem_left.tau -> left_leg.tau_hip_x.u
  # swing hip Y: Lock Hip brakes, then holds the sagittal placement α̂ = −ψ0 − kv·vx + kc·v_cmd − pelvis pitch
  - robot.com_vx -> lower_trunk.placement_speed_left.u
  - brain.walking_speed.y -> lower_trunk.placement_cmd_left.u
  - lower_trunk.placement_speed_left.y -> lower_trunk.foot_placement_left.u
  - lower_trunk.placement_cmd_left.y -> lower_trunk.foot_placement_left.u
  - left_leg.neg_pelvis_pitch.y -> lower_trunk.foot_placement_left.u
  - robot.com_x_r -> lower_trunk.placement_d_left.u
  - lower_trunk.placement_d_left.y -> lower_trunk.foot_placement_left.u
  # the stance hip takes the reaction of the other hip's torque off the pelvis (anticipatory, L829)
  - left_leg.ph12.a -> lower_trunk.swing_compensation_left.s
  - { from: right_leg.tau_hip_y.y, to: lower_trunk.swing_compensation_left_hip.u, delay: 1 }
  - lower_trunk.swing_compensation_left_hip.y -> lower_trunk.swing_compensation_left.u
  - lower_trunk.swing_compensation_left.y -> left_leg.tau_hip_y.u
  - lower_trunk.foot_placement_left.y -> lower_trunk.placement_limit_left.u
  # Walking Termination's closing step: the swing hip's target becomes the stance hip's angle
  # (the foot lands beside the stance foot), at hip width (Lat. Foot Placement is inhibited)
  - lower_trunk.placement_limit_left.y -> lower_trunk.placement_walk_left.u
  - walking_phase.closing_step.a -> lower_trunk.placement_walk_left.i
  - walking_phase.closing_step.a -> lower_trunk.placement_close_left.s
  - robot.q_r_hip_y -> lower_trunk.close_target_left.u
  - spinal_cord.forward_velocity_right.xcom -> lower_trunk.close_capture_left.u
  - lower_trunk.close_capture_left.y -> lower_trunk.close_target_left.u
  - lower_trunk.close_target_left.y -> lower_trunk.placement_close_left.u
  - lower_trunk.placement_walk_left.y -> lower_trunk.placement_target_left.u
  - lower_trunk.placement_close_left.y -> lower_trunk.placement_target_left.u
  - lower_trunk.placement_target_left.y -> lower_trunk.lock_hip_left.target
  - lower_trunk.placement_target_left.y -> lower_trunk.lock_zone_left.u
  - left_leg.ph45.a -> lower_trunk.close_hip_x_left.s
  - lower_trunk.placement_walk_left.a -> lower_trunk.close_hip_x_left.i
  - left_leg.q_hip_x.y -> lower_trunk.close_width_left.u
  - walking_phase.foot_width.y -> lower_trunk.close_width_gain_left.u
  - lower_trunk.close_width_gain_left.y -> lower_trunk.close_width_left.u
  - lower_trunk.close_width_left.y -> lower_trunk.close_hip_x_left.target
  - left_leg.q_hip_x.y -> lower_trunk.close_hip_x_left.angle
  - left_leg.w_hip_x.y -> lower_trunk.close_hip_x_left.omega
  - lower_trunk.close_hip_x_left.tau -> left_leg.tau_hip_x.u
  - lower_trunk.lock_zone_left.y -> lower_trunk.lock_hip_left.zone_start
  - left_leg.ph45.a -> lower_trunk.lock_hip_left.s
  - left_leg.q_hip_y.y -> lower_trunk.lock_hip_left.angle
  - left_leg.w_hip_y.y -> lower_trunk.lock_hip_left.omega
  - lower_trunk.lock_hip_left.tau -> left_leg.tau_hip_y.u
  # spinal cord, left: Balance Ankle Pitch (stand), Forward Velocity (phases 1 & 2)
  - walking_phase.stand.a -> spinal_cord.balance_ankle_pitch_left.s
  - brain.terminated.a -> spinal_cord.balance_ankle_pitch_gain_after.u
  - spinal_cord.balance_ankle_pitch_gain_after.y -> spinal_cord.balance_ankle_pitch_gain.u
  - spinal_cord.balance_ankle_pitch_gain.y -> spinal_cord.balance_ankle_pitch_left.gain
  - spinal_cord.balance_ankle_pitch_gain.y -> spinal_cord.balance_ankle_pitch_right.gain
  - robot.com_x_l -> spinal_cord.balance_ankle_pitch_left.d
  - robot.com_vx -> spinal_cord.balance_ankle_pitch_left.d_dot
  - spinal_cord.balance_ankle_pitch_left.tau -> left_leg.tau_ankle_y.u
  - left_leg.ph12.a -> spinal_cord.forward_velocity_left.s
  - robot.com_x_l -> spinal_cord.forward_velocity_left.d
  - robot.com_vx -> spinal_cord.forward_velocity_left.d_dot
  - robot.com_x_l -> spinal_cord.forward_velocity_target_left.u
  - brain.walking_speed.y -> spinal_cord.velocity_xcom_left.u
  - spinal_cord.velocity_xcom_left.y -> spinal_cord.forward_velocity_target_left.u
  - spinal_cord.forward_velocity_target_left.y -> spinal_cord.forward_velocity_left.target
  - spinal_cord.forward_velocity_left.tau -> left_leg.tau_ankle_y.u
  # walking phases, left
  - walking_phase.spg_walking.a -> walking_phase.left.s
  - left_leg.load.y -> walking_phase.left.e2
  - lower_trunk.lock_hip_left.mode -> walking_phase.left.e3
  - left_leg.load.y -> walking_phase.left.e4
  - walking_phase.stand.a -> left_leg.stand.s
  - walking_phase.walking_initiation_right.a -> left_leg.walking_init.s
  - walking_phase.init_shift.y -> left_leg.walking_init.u
  - walking_phase.left.p0 -> walking_phase.walking_phase_1_left.s
  - walking_phase.walking_phase_1_left.a -> left_leg.walking_phase_1.s
  - walking_phase.left.p1 -> walking_phase.walking_phase_2_left.s
  - walking_phase.walking_phase_2_left.a -> left_leg.walking_phase_2.s
  - walking_phase.left.p2 -> walking_phase.walking_phase_3_left.s
  - walking_phase.walking_phase_3_left.a -> left_leg.walking_phase_3.s
  - walking_phase.left.p3 -> walking_phase.walking_phase_4_left.s
  - walking_phase.walking_phase_4_left.a -> left_leg.walking_phase_4.s
  - walking_phase.left.p4 -> walking_phase.walking_phase_5_left.s
  - walking_phase.walking_phase_5_left.a -> left_leg.walking_phase_5.s
  # lower trunk, right: Upright Trunk and Control Pelvis Roll/Yaw on the stance hip
  - right_leg.ph12.a -> lower_trunk.upright_trunk_right.s
  - robot.pelvis_pitch -> lower_trunk.upright_trunk_right.angle
  - robot.pelvis_pitch_rate -> lower_trunk.upright_trunk_right.omega
  - lower_trunk.upright_trunk_right.tau -> lower_trunk.upright_trunk_right_hip.u
  - lower_trunk.upright_trunk_right_hip.y -> right_leg.tau_hip_y.u
  - right_leg.ph123.a -> lower_trunk.control_pelvis_roll_right.s
  - robot.pelvis_roll -> lower_trunk.control_pelvis_roll_right.angle
  - robot.pelvis_roll_rate -> lower_trunk.control_pelvis_roll_right.omega
  - lower_trunk.control_pelvis_roll_right.tau -> lower_trunk.control_pelvis_roll_right_hip.u
  - lower_trunk.control_pelvis_roll_right_hip.y -> right_leg.tau_hip_x.u
  - right_leg.ph123.a -> lower_trunk.control_pelvis_yaw_right.s
  - robot.pelvis_yaw -> lower_trunk.control_pelvis_yaw_right.angle
  - robot.pelvis_yaw_rate -> lower_trunk.control_pelvis_yaw_right.omega
  - lower_trunk.control_pelvis_yaw_right.tau -> lower_trunk.control_pelvis_yaw_right_hip.u
  - lower_trunk.control_pelvis_yaw_right_hip.y -> right_leg.tau_hip_z.u
  # swing hip X: Hold Joint Pos Hip X damps, Lat. Foot Placement puts the foot outward of the XcoM
  - right_leg.ph45.a -> lower_trunk.hold_joint_pos_hip_x_right.s
  - right_leg.q_hip_x.y -> lower_trunk.hold_joint_pos_hip_x_right.angle
  - right_leg.w_hip_x.y -> lower_trunk.hold_joint_pos_hip_x_right.omega
  - lower_trunk.hold_joint_pos_hip_x_right.tau -> right_leg.tau_hip_x.u
  - right_leg.ph45.a -> lower_trunk.lat_foot_placem_right.s
  - right_leg.com_y.y -> lower_trunk.lat_foot_placem_right.d
  - robot.com_vy -> lower_trunk.lat_foot_placem_right.d_dot
  - lower_trunk.lat_foot_placem_right.tau -> right_leg.tau_hip_x.u
  # swing hip Y: Lock Hip brakes, then holds the sagittal placement α̂ = −ψ0 − kv·vx + kc·v_cmd − pelvis pitch
  - robot.com_vx -> lower_trunk.placement_speed_right.u
  - brain.walking_speed.y -> lower_trunk.placement_cmd_right.u
  - lower_trunk.placement_speed_right.y -> lower_trunk.foot_placement_right.u
  - lower_trunk.placement_cmd_right.y -> lower_trunk.foot_placement_right.u
  - right_leg.neg_pelvis_pitch.y -> lower_trunk.foot_placement_right.u
  - robot.com_x_l -> lower_trunk.placement_d_right.u
  - lower_trunk.placement_d_right.y -> lower_trunk.foot_placement_right.u
  # the stance hip takes the reaction of the other hip's torque off the pelvis (anticipatory, L829)
  - right_leg.ph12.a -> lower_trunk.swing_compensation_right.s
  - { from: left_leg.tau_hip_y.y, to: lower_trunk.swing_compensation_right_hip.u, delay: 1 }
  - lower_trunk.swing_compensation_right_hip.y -> lower_trunk.swing_compensation_right.u
  - lower_trunk.swing_compensation_right.y -> right_leg.tau_hip_y.u
  - lower_trunk.foot_placement_right.y -> lower_trunk.placement_limit_right.u
  # Walking Termination's closing step: the swing hip's target becomes the stance hip's angle
  # (the foot lands beside the stance foot), at hip width (Lat. Foot Placement is inhibited)
  - lower_trunk.placement_limit_right.y -> lower_trunk.placement_walk_right.u
  - walking_phase.closing_step.a -> lower_trunk.placement_walk_right.i
  - walking_phase.closing_step.a -> lower_trunk.placement_close_right.s
  - robot.q_l_hip_y -> lower_trunk.close_target_right.u
  - spinal_cord.forward_velocity_left.xcom -> lower_trunk.close_capture_right.u
  - lower_trunk.close_capture_right.y -> lower_trunk.close_target_right.u
  - lower_trunk.close_target_right.y -> lower_trunk.placement_close_right.u
  - lower_trunk.placement_walk_right.y -> lower_trunk.placement_target_right.u
  - lower_trunk.placement_close_right.y -> lower_trunk.placement_target_right.u
  - lower_trunk.placement_target_right.y -> lower_trunk.lock_hip_right.target
  - lower_trunk.placement_target_right.y -> lower_trunk.lock_zone_right.u
  - right_leg.ph45.a -> lower_trunk.close_hip_x_right.s
  - lower_trunk.placement_walk_right.a -> lower_trunk.close_hip_x_right.i
  - right_leg.q_hip_x.y -> lower_trunk.close_width_right.u
  - walking_phase.foot_width.y -> lower_trunk.close_width_gain_right.u
  - lower_trunk.close_width_gain_right.y -> lower_trunk.close_width_right.u
  - lower_trunk.close_width_right.y -> lower_trunk.close_hip_x_right.target
  - right_leg.q_hip_x.y -> lower_trunk.close_hip_x_right.angle
  - right_leg.w_hip_x.y -> lower_trunk.close_hip_x_right.omega
  - lower_trunk.close_hip_x_right.tau -> right_leg.tau_hip_x.u
  - lower_trunk.lock_zone_right.y -> lower_trunk.lock_hip_right.zone_start
  - right_leg.ph45.a -> lower_trunk.lock_hip_right.s
  - right_leg.q_hip_y.y -> lower_trunk.lock_hip_right.angle
  - right_leg.w_hip_y.y -> lower_trunk.lock_hip_right.omega
  - lower_trunk.lock_hip_right.tau -> right_leg.tau_hip_y.u
  # spinal cord, right: Balance Ankle Pitch (stand), Forward Velocity (phases 1 & 2)
  - walking_phase.stand.a -> spinal_cord.balance_ankle_pitch_right.s
  - robot.com_x_r -> spinal_cord.balance_ankle_pitch_right.d
  - robot.com_vx -> spinal_cord.balance_ankle_pitch_right.d_dot
  - spinal_cord.balance_ankle_pitch_right.tau -> right_leg.tau_ankle_y.u
  - right_leg.ph12.a -> spinal_cord.forward_velocity_right.s
  - robot.com_x_r -> spinal_cord.forward_velocity_right.d
  - robot.com_vx -> spinal_cord.forward_velocity_right.d_dot
  - robot.com_x_r -> spinal_cord.forward_velocity_target_right.u
  - brain.walking_speed.y -> spinal_cord.velocity_xcom_right.u
  - spinal_cord.velocity_xcom_right.y -> spinal_cord.forward_velocity_target_right.u
  - spinal_cord.forward_velocity_target_right.y -> spinal_cord.forward_velocity_right.target
  - spinal_cord.forward_velocity_right.tau -> right_leg.tau_ankle_y.u
  # walking phases, right
  - walking_phase.spg_walking.a -> walking_phase.right.s
  - right_leg.load.y -> walking_phase.right.e2
  - lower_trunk.lock_hip_right.mode -> walking_phase.right.e3
  - right_leg.load.y -> walking_phase.right.e4
  - walking_phase.stand.a -> right_leg.stand.s
  - walking_phase.walking_initiation_right.a -> right_leg.walking_init.s
  - walking_phase.init_shift.y -> right_leg.walking_init.u
  - walking_phase.right.p0 -> walking_phase.walking_phase_1_right.s
  - walking_phase.walking_phase_1_right.a -> right_leg.walking_phase_1.s
  - walking_phase.right.p1 -> walking_phase.walking_phase_2_right.s
  - walking_phase.walking_phase_2_right.a -> right_leg.walking_phase_2.s
  - walking_phase.right.p2 -> walking_phase.walking_phase_3_right.s
  - walking_phase.walking_phase_3_right.a -> right_leg.walking_phase_3.s
  - walking_phase.right.p3 -> walking_phase.walking_phase_4_right.s
  - walking_phase.walking_phase_4_right.a -> right_leg.walking_phase_4.s
  - walking_phase.right.p4 -> walking_phase.walking_phase_5_right.s
  - walking_phase.walking_phase_5_right.a -> right_leg.walking_phase_5.s
