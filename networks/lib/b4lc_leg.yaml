# yaml-language-server: $schema=../../schemas/network.schema.json
spinet: 1
doc: One leg of seed 000's B4LC walking network ("Network Left Leg" / "Network Right Leg", L465–L515).
templates:
  b4lc_leg:
    doc: >
      The leg network of seed 000 (GUI table L465–L491), instantiated left (side 1) and right
      (side −1). Phase wrappers (Ph) Stand, Walking Phase 1–5, Walking All Phases and Walking
      Init are stimulated by the walking-phase group; the phase combinations `ph12`, `ph23`, …
      (fusion_max of the wrappers' activities) stimulate each unit in the phases of the seed's
      reflex and motor-pattern tables (L600–L625). Sensor inputs arrive on the `sum` adapters
      (`q_hip_y.u`, `load.u`, …) from the enclosing file; every unit's torque goes into its
      joint's `sum` (`tau_hip_y.y`, …), which the enclosing file sends to the plant (it clamps
      to the seed's maxima). The lower-trunk units of this side (Upright Trunk, Lock Hip, Lat.
      Foot Placement, Control Pelvis Roll/Yaw, Hold Joint Pos Hip X) live in the lower-trunk
      group of the enclosing file, as in the seed, and add to the same sums. Every number is a
      network parameter of b4lc.yaml (docs/b4lc.md lists them and why).
    params:
      side: null                # +1 left, −1 right: mirrors lateral targets
      # every number below is required: b4lc.yaml gives them (docs/b4lc.md explains each)
      l_pend: null
      lat_gain: null
      lat_mid: null
      heel_on: null
      heel_strike_hold: null
      heel_strike_torque: null
      ankle_brake_d: null
      stance_ankle_target: null
      stance_ankle_k: null
      stance_ankle_d: null
      knee_stance: null
      knee_k: null
      knee_d: null
      lock_knee_zone: null
      lock_knee_target: null
      lock_knee_k: null
      lock_knee_kp: null
      lock_knee_kd: null
      cut_load: null
      cut_knee: null
      cut_ankle_ratio: null
      swing_ankle_k: null
      swing_ankle_d: null
      foot_pitch: null
      swing_roll_k: null
      swing_roll_d: null
      swing_hip_z_k: null
      swing_hip_z_d: null
      propel_com: null
      propel_amp: null
      propel_t1: null
      propel_t2: null
      propel_t3: null
      propel_knee_ratio: null
      lift_amp: null
      lift_t1: null
      lift_t2: null
      lift_t3: null
      lift_knee_ratio: null
      wa_amp: null
      wa_t1: null
      wa_t2: null
      wa_t3: null
    modules:
      # --- sensor adapters (one connection each from the enclosing file) ---
      q_hip_y: { kind: sum }
      w_hip_y: { kind: sum }
      q_hip_x: { kind: sum }
      w_hip_x: { kind: sum }
      q_hip_z: { kind: sum }
      w_hip_z: { kind: sum }
      q_knee: { kind: sum }
      w_knee: { kind: sum }
      q_ankle_y: { kind: sum }
      w_ankle_y: { kind: sum }
      q_ankle_x: { kind: sum }
      w_ankle_x: { kind: sum }
      heel: { kind: sum }
      load: { kind: sum }
      contact: { kind: sum }
      com_x: { kind: sum }      # CoM ahead of this ankle (m)
      com_y: { kind: sum }      # CoM left of this ankle (m)
      com_vx: { kind: sum }
      com_vy: { kind: sum }
      pelvis_pitch: { kind: sum }
      pelvis_roll: { kind: sum }
      v_cmd: { kind: sum }      # commanded walking speed (m/s)
      stand_mid: { kind: sum }  # the feet's midpoint, left of this ankle (m)
      # --- joint torque sums (to the plant) ---
      tau_hip_y: { kind: sum }
      tau_hip_x: { kind: sum }
      tau_hip_z: { kind: sum }
      tau_knee: { kind: sum }
      tau_ankle_y: { kind: sum }
      tau_ankle_x: { kind: sum }

      # --- (Ph) phase wrappers, stimulated by the walking-phase group ---
      stand: { kind: behavior }
      walking_init: { kind: behavior }          # y = ι·u: the initiation's lateral shift
      walking_phase_1: { kind: behavior }       # weight acceptance (leading leg)
      walking_phase_2: { kind: behavior }       # loading / propulsion (single support)
      walking_phase_3: { kind: behavior }       # trunk stabilisation, double support (trailing leg)
      walking_phase_4: { kind: behavior }       # toe lift-off / swing
      walking_phase_5: { kind: behavior }       # heel strike (terminal swing)
      walking_all_phases: { kind: fusion_max, params: { inputs: 5, stimulation: enabled } }
      # Phase combinations: a unit "active in phases a & b" is stimulated by their maximum.
      ph12: { kind: fusion_max, params: { inputs: 2, stimulation: enabled } }
      ph123: { kind: fusion_max, params: { inputs: 3, stimulation: enabled } }
      ph23: { kind: fusion_max, params: { inputs: 2, stimulation: enabled } }
      ph34: { kind: fusion_max, params: { inputs: 2, stimulation: enabled } }
      ph45: { kind: fusion_max, params: { inputs: 2, stimulation: enabled } }
      ph51: { kind: fusion_max, params: { inputs: 2, stimulation: enabled } }
      ph512: { kind: fusion_max, params: { inputs: 3, stimulation: enabled } }
      stand_or_ph12: { kind: fusion_max, params: { inputs: 2, stimulation: enabled } }

      # --- Stand: joint holders (the PD posture of b4lc_stand.yaml) ---
      hold_hip_y: { kind: feedback_reflex, params: { target: 0 rad, stiffness: 600 N·m/rad, damping: 20 N·m·s/rad } }
      hold_hip_x: { kind: feedback_reflex, params: { target: 0 rad, stiffness: 800 N·m/rad, damping: 15 N·m·s/rad } }
      hold_hip_z: { kind: feedback_reflex, params: { target: 0 rad, stiffness: 150 N·m/rad, damping: 10 N·m·s/rad } }
      hold_knee: { kind: feedback_reflex, params: { target: -0.05 rad, stiffness: 400 N·m/rad, damping: 20 N·m·s/rad } }
      hold_ankle_y: { kind: feedback_reflex, params: { target: 0 rad, stiffness: 800 N·m/rad, damping: 5 N·m·s/rad } }
      hold_ankle_x: { kind: feedback_reflex, params: { target: 0 rad, stiffness: 300 N·m/rad, damping: 2 N·m·s/rad } }

      # --- (PR) Lat. Balance Ankle: frontal XcoM over this ankle → ankle X (stand, phases 1 & 2) ---
      lat_balance_ankle: { kind: xcom_reflex, params: { length: $l_pend, gain: $lat_gain } }
      lat_target: { kind: sum }
      # the target: the midpoint between the feet, ∓lat_mid (the stance the robot starts in); after a
      # Walking Termination the measured one (stand_mid), so that a stance of any width is centred.
      # The enclosing file stimulates lat_mid_stand and inhibits lat_mid_walk once it has terminated.
      lat_mid_fixed: { kind: sum, params: { bias: -$side * $lat_mid / 1 m } }
      lat_mid_walk: { kind: behavior, params: { stimulation: enabled } }
      lat_mid_stand: { kind: behavior }

      # --- (R) Foot Contact: a percept, a = ι·contact, in phases 5 & 1 ---
      foot_contact: { kind: behavior }
      # --- (R) Heel Strike: on the heel-force edge, a dorsiflexing ankle torque (phases 5 & 1) ---
      heel_strike: { kind: event_reflex, params: { threshold: $heel_on / 1 N, hold: $heel_strike_hold, torque: $heel_strike_torque } }
      # --- (R) Ankle Brake: ankle-Y damping while the foot touches down (phases 5 & 1) ---
      ankle_brake: { kind: feedback_reflex, params: { stiffness: 0, damping: $ankle_brake_d } }
      # --- Stance ankle Y spring (not a seed unit): the foot stays flat while the shank rolls over it ---
      stance_ankle: { kind: feedback_reflex, params: { target: $stance_ankle_target, stiffness: $stance_ankle_k, damping: $stance_ankle_d } }
      # --- Keep Knee Angle (table L604: phase 2), here also 5 and 1: the knee extends for the
      # touch-down and stays near extension under the load; free in phase 3, so it can flex ---
      keep_knee_angle: { kind: feedback_reflex, params: { target: $knee_stance, stiffness: $knee_k, damping: $knee_d } }
      # --- (R) Lock Knee: brake the swing knee's flexion, hold it for clearance (phase 4) ---
      lock_knee: { kind: lock_hip, params: { direction: 1, zone_start: $lock_knee_zone, target: $lock_knee_target, k_torque: $lock_knee_k, kp: $lock_knee_kp, kd: $lock_knee_kd } }
      # --- (R) Cutaneous Reflex: beginning of swing while a small ground contact exists (phase 4) ---
      cutaneous_reflex: { kind: event_reflex, params: { threshold: $cut_load / 1 N, hold: 0 s, torque: $cut_knee } }
      cutaneous_ankle: { kind: gain, params: { k: $cut_ankle_ratio } }
      # --- (R) Balance Ankle Pitch = Keep Ankle Y Angle (L613): swing foot pitch in the world (phases 4 & 5) ---
      balance_ankle_pitch: { kind: feedback_reflex, params: { stiffness: $swing_ankle_k, damping: $swing_ankle_d } }
      foot_pitch_target: { kind: sum, params: { bias: $foot_pitch / 1 rad } }
      neg_pelvis_pitch: { kind: gain, params: { k: -1 } }
      neg_hip_y: { kind: gain, params: { k: -1 } }
      neg_knee: { kind: gain, params: { k: -1 } }
      # --- (R) Control Ankle Roll: swing foot level in the frontal plane (phases 4 & 5) ---
      control_ankle_roll: { kind: feedback_reflex, params: { stiffness: $swing_roll_k, damping: $swing_roll_d } }
      foot_roll_target: { kind: sum }
      neg_pelvis_roll: { kind: gain, params: { k: -1 } }
      neg_hip_x: { kind: gain, params: { k: -1 } }
      # --- Hold the swing hip's rotation (not a seed unit; hip Z is free otherwise) ---
      hold_joint_pos_hip_z: { kind: feedback_reflex, params: { target: 0 rad, stiffness: $swing_hip_z_k, damping: $swing_hip_z_d } }

      # --- (MP) motor patterns, the seed's T1/T2/T3 profile ---
      # Leg Propel: phases 2 & 3, push-off torque on ankle Y, a share on the knee.
      # It is triggered when the CoM has passed `propel_com` ahead of this ankle: pushing the toe
      # down earlier drives the body backwards (measured, docs/b4lc.md).
      propel_ready: { kind: behavior }
      com_ahead: { kind: sigmoid, params: { threshold: $propel_com / 1 m, slope: 2000 } }
      leg_propel: { kind: motor_pattern, params: { amplitude: $propel_amp, t1: $propel_t1, t2: $propel_t2, t3: $propel_t3 } }
      leg_propel_knee: { kind: gain, params: { k: $propel_knee_ratio } }
      # Lift Leg (the tables' Hip Swing): from phase 3 on, hip flexion and knee flexion.
      lift_leg: { kind: motor_pattern, params: { amplitude: $lift_amp, t1: $lift_t1, t2: $lift_t2, t3: $lift_t3 } }
      lift_leg_knee: { kind: gain, params: { k: $lift_knee_ratio } }
      # Weight Acceptance: phases 5 & 1, knee extension for touch-down and the loading response.
      weight_acceptance: { kind: motor_pattern, params: { amplitude: $wa_amp, t1: $wa_t1, t2: $wa_t2, t3: $wa_t3 } }
    connections:
      # phase combinations
      - walking_phase_1.a -> walking_all_phases.a0
      - walking_phase_2.a -> walking_all_phases.a1
      - walking_phase_3.a -> walking_all_phases.a2
      - walking_phase_4.a -> walking_all_phases.a3
      - walking_phase_5.a -> walking_all_phases.a4
      - walking_phase_1.a -> ph12.a0
      - walking_phase_2.a -> ph12.a1
      - walking_phase_1.a -> ph123.a0
      - walking_phase_2.a -> ph123.a1
      - walking_phase_3.a -> ph123.a2
      - walking_phase_2.a -> ph23.a0
      - walking_phase_3.a -> ph23.a1
      - walking_phase_3.a -> ph34.a0
      - walking_phase_4.a -> ph34.a1
      - walking_phase_4.a -> ph45.a0
      - walking_phase_5.a -> ph45.a1
      - walking_phase_5.a -> ph51.a0
      - walking_phase_1.a -> ph51.a1
      - walking_phase_5.a -> ph512.a0
      - walking_phase_1.a -> ph512.a1
      - walking_phase_2.a -> ph512.a2
      - stand.a -> stand_or_ph12.a0
      - ph12.a -> stand_or_ph12.a1
      # stand holders
      - stand.a -> hold_hip_y.s
      - q_hip_y.y -> hold_hip_y.angle
      - w_hip_y.y -> hold_hip_y.omega
      - hold_hip_y.tau -> tau_hip_y.u
      - stand.a -> hold_hip_x.s
      - q_hip_x.y -> hold_hip_x.angle
      - w_hip_x.y -> hold_hip_x.omega
      - hold_hip_x.tau -> tau_hip_x.u
      - stand.a -> hold_hip_z.s
      - q_hip_z.y -> hold_hip_z.angle
      - w_hip_z.y -> hold_hip_z.omega
      - hold_hip_z.tau -> tau_hip_z.u
      - stand.a -> hold_knee.s
      - q_knee.y -> hold_knee.angle
      - w_knee.y -> hold_knee.omega
      - hold_knee.tau -> tau_knee.u
      - stand.a -> hold_ankle_y.s
      - q_ankle_y.y -> hold_ankle_y.angle
      - w_ankle_y.y -> hold_ankle_y.omega
      - hold_ankle_y.tau -> tau_ankle_y.u
      - stand.a -> hold_ankle_x.s
      - q_ankle_x.y -> hold_ankle_x.angle
      - w_ankle_x.y -> hold_ankle_x.omega
      - hold_ankle_x.tau -> tau_ankle_x.u
      # Lat. Balance Ankle, target = the midpoint between the feet, shifted during initiation
      - stand_or_ph12.a -> lat_balance_ankle.s
      - com_y.y -> lat_balance_ankle.d
      - com_vy.y -> lat_balance_ankle.d_dot
      - walking_init.y -> lat_target.u
      - lat_mid_fixed.y -> lat_mid_walk.u
      - lat_mid_walk.y -> lat_target.u
      - stand_mid.y -> lat_mid_stand.u
      - lat_mid_stand.y -> lat_target.u
      - lat_target.y -> lat_balance_ankle.target
      - lat_balance_ankle.tau -> tau_ankle_x.u
      # Foot Contact, Heel Strike, Ankle Brake
      - ph51.a -> foot_contact.s
      - contact.y -> foot_contact.desire
      - ph51.a -> heel_strike.s
      - heel.y -> heel_strike.x
      - heel_strike.tau -> tau_ankle_y.u
      - foot_contact.a -> ankle_brake.s
      - q_ankle_y.y -> ankle_brake.angle
      - w_ankle_y.y -> ankle_brake.omega
      - ankle_brake.tau -> tau_ankle_y.u
      - ph12.a -> stance_ankle.s
      - q_ankle_y.y -> stance_ankle.angle
      - w_ankle_y.y -> stance_ankle.omega
      - stance_ankle.tau -> tau_ankle_y.u
      # knee
      - ph512.a -> keep_knee_angle.s
      - q_knee.y -> keep_knee_angle.angle
      - w_knee.y -> keep_knee_angle.omega
      - keep_knee_angle.tau -> tau_knee.u
      - walking_phase_4.a -> lock_knee.s
      - q_knee.y -> lock_knee.angle
      - w_knee.y -> lock_knee.omega
      - lock_knee.tau -> tau_knee.u
      - walking_phase_4.a -> cutaneous_reflex.s
      - load.y -> cutaneous_reflex.x
      - cutaneous_reflex.tau -> tau_knee.u
      - cutaneous_reflex.tau -> cutaneous_ankle.u
      - cutaneous_ankle.y -> tau_ankle_y.u
      # swing foot pitch: ankle target = foot pitch − (pelvis pitch + hip Y + knee)
      - pelvis_pitch.y -> neg_pelvis_pitch.u
      - q_hip_y.y -> neg_hip_y.u
      - q_knee.y -> neg_knee.u
      - neg_pelvis_pitch.y -> foot_pitch_target.u
      - neg_hip_y.y -> foot_pitch_target.u
      - neg_knee.y -> foot_pitch_target.u
      - foot_pitch_target.y -> balance_ankle_pitch.target
      - ph45.a -> balance_ankle_pitch.s
      - q_ankle_y.y -> balance_ankle_pitch.angle
      - w_ankle_y.y -> balance_ankle_pitch.omega
      - balance_ankle_pitch.tau -> tau_ankle_y.u
      # swing foot roll: ankle X target = −(pelvis roll + hip X)
      - pelvis_roll.y -> neg_pelvis_roll.u
      - q_hip_x.y -> neg_hip_x.u
      - neg_pelvis_roll.y -> foot_roll_target.u
      - neg_hip_x.y -> foot_roll_target.u
      - foot_roll_target.y -> control_ankle_roll.target
      - ph45.a -> control_ankle_roll.s
      - q_ankle_x.y -> control_ankle_roll.angle
      - w_ankle_x.y -> control_ankle_roll.omega
      - control_ankle_roll.tau -> tau_ankle_x.u
      - ph45.a -> hold_joint_pos_hip_z.s
      - q_hip_z.y -> hold_joint_pos_hip_z.angle
      - w_hip_z.y -> hold_joint_pos_hip_z.omega
      - hold_joint_pos_hip_z.tau -> tau_hip_z.u
      # motor patterns
      - ph23.a -> propel_ready.s
      - com_x.y -> com_ahead.u
      - com_ahead.y -> propel_ready.desire
      - propel_ready.a -> leg_propel.s
      - leg_propel.tau -> tau_ankle_y.u
      - leg_propel.tau -> leg_propel_knee.u
      - leg_propel_knee.y -> tau_knee.u
      - ph34.a -> lift_leg.s
      - lift_leg.tau -> tau_hip_y.u
      - lift_leg.tau -> lift_leg_knee.u
      - lift_leg_knee.y -> tau_knee.u
      - ph51.a -> weight_acceptance.s
      - weight_acceptance.tau -> tau_knee.u
