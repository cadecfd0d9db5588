# yaml-language-server: $schema=../schemas/network.schema.json
spinet: 1
name: geo2
rate: 250 Hz
duration: 240 s
doc: >
  Lewis's GEO-II controller (seed 002 figure 1, §2–3.5) on the simulated GEO-II (`geo2`) with
  padded paws: per leg hip flexor/extensor and knee flexor/extensor uCPGs (ARRs) coupled to the
  Tw+/Tw− twist uCPGs, leg synergies, lunge/sway biases from postural control (row C = 0 in
  walking, §2.3.2), the paw-extension reflex on both flexors of a loaded leg, and every
  adaptive module on at once from the start: twist amplitude from 0, knee-flexor burst length
  from ε (no cap), hip–knee phase from 0.5 period. The hip swing is small and fixed (4°), the
  hip extensor's burst covers the stance (0.75 of the 1.2 Hz cycle), the paw reflex lets go
  of a leg below 1.6 N. The robot stands while the twist grows (~60 s), all four feet step
  every cycle from ~90 s, and from ~150 s it trots: every foot off the ground 26–28 % of the
  cycle, diagonals together, left and right alternating, the feet planted (docs/geo2.md). The
  control: `--set twist_rate=0 --set bl_step=0 --set ph_step=0` freezes every AM: no foot is
  ever unloaded and the robot stands (its hips rock it in place). Report: robot.walk_time (first time the forward speed
  over 10 s reached 2 cm/s), robot.distance, robot.path, robot.speed (last 10 s), the footfall
  (robot.step_rate<i>, robot.unloaded<i>, robot.diagonal_lag_13/_24, robot.lateral_lag_front/
  _rear), robot.slide_per_distance, robot.falls; the adapted parameters in the probes.
include: [lib/geo2_leg.yaml]
params:
  f: 1.2 Hz           # stepping frequency: not in the seed; a grid of 1.0–1.3 Hz (docs/geo2.md)
  he_bl: 0.75          # hip extensor burst: it ends after its leg's swing began, not under load
  hip_swing: 4 deg     # A_HF = A_HE: "small fixed values" (§3.5); docs/geo2.md
  bl_max: 1            # no cap: the burst-length AM settles the bursts (0.38–0.45)
  twist_rate: 0.15 deg/s  # k of the twist AM; 0 freezes A± at 0
  bl_step: 0.02        # β of the burst-length AM; 0 freezes BL at ε
  ph_step: 2 deg       # β of the hip–knee phase AM; 0 freezes Ph at 0.5 period
figures:
  walking:
    title: "Every adaptive module at once: the development of walking (seed 002 §3.5)"
    panels:
      - ylabel: forward position (m)
        signals: [robot.x]
      - ylabel: speed over 10 s, foot sliding (m/s)
        signals: [robot.speed, robot.slide]
      - ylabel: twist amplitude A± (rad)
        signals: [twist.amp_pos, twist.amp_neg]
      - ylabel: knee-flexor BL (period)
        signals: [leg1.burst.burst_length, leg2.burst.burst_length, leg3.burst.burst_length, leg4.burst.burst_length]
      - ylabel: hip–knee phase Ph (rad)
        signals: [leg1.phase.phase, leg2.phase.phase, leg3.phase.phase, leg4.phase.phase]
modules:
  robot: { kind: geo2, params: { walk_window: 10 s, walk_speed: 2 cm/s } }
  tw_pos: { kind: arr, params: { frequency: $f, alpha: [8 Hz], delta: [180 deg], burst_length: 0.5, softness: 0.15, amplitude: 0 deg } }
  tw_neg: { kind: arr, params: { frequency: $f, alpha: [8 Hz], delta: [180 deg], burst_length: 0.5, softness: 0.15, amplitude: 0 deg, initial_phase: 180 deg } }
  tw_neg_x: { kind: gain, params: { k: -1 } }
  spine: { kind: sum }
  twist: { kind: twist_am, params: { model_time: 100 ms, threshold: 0.5, foot_a: 2, foot_b: 3, vest_a: 0.015, vest_b: 250, gain: $twist_rate } }
  posture: { kind: posture_control, params: { rates: [1 deg/s, 1 deg/s, 0.2 deg/s], limit: 20 deg } }
  body: { kind: body_bias }
  twist_gate: { kind: constant, params: { value: 0 } }   # "During walking, C=0" (§2.3.2)
  leg1: { template: geo2_leg, params: { hip_amp: $hip_swing, hip_paw: 1, he_bl: $he_bl, bl_max: $bl_max, bl_step: $bl_step, ph_step: $ph_step } }
  leg2: { template: geo2_leg, params: { hip_amp: $hip_swing, hip_paw: 1, he_bl: $he_bl, bl_max: $bl_max, bl_step: $bl_step, ph_step: $ph_step } }
  leg3: { template: geo2_leg, params: { hip_amp: $hip_swing, hip_paw: 1, he_bl: $he_bl, bl_max: $bl_max, bl_step: $bl_step, ph_step: $ph_step } }
  leg4: { template: geo2_leg, params: { hip_amp: $hip_swing, hip_paw: 1, he_bl: $he_bl, bl_max: $bl_max, bl_step: $bl_step, ph_step: $ph_step } }
  burst_length: { kind: window_probe, params: { window: 10 s } }
  hip_knee_phase: { kind: window_probe, params: { window: 10 s } }
  twist_amplitude: { kind: window_probe, params: { window: 10 s } }
connections:
  - tw_neg.theta -> tw_pos.peer
  - tw_pos.theta -> tw_neg.peer
  - tw_pos.x -> spine.u
  - tw_neg.x -> tw_neg_x.u
  - tw_neg_x.y -> spine.u
  - body.spine_twist -> spine.u
  - spine.y -> robot.spine_twist
  - tw_pos.y -> twist.y_pos
  - tw_neg.y -> twist.y_neg
  - robot.f1 -> twist.f1
  - robot.f2 -> twist.f2
  - robot.f3 -> twist.f3
  - robot.f4 -> twist.f4
  - robot.roll_pos -> twist.v1
  - robot.roll_neg -> twist.v2
  - twist.amp_pos -> tw_pos.amplitude
  - twist.amp_neg -> tw_neg.amplitude
  - robot.f1 -> posture.f1
  - robot.f2 -> posture.f2
  - robot.f3 -> posture.f3
  - robot.f4 -> posture.f4
  - twist_gate.y -> posture.twist_gate
  - posture.lunge -> body.lunge
  - posture.sway -> body.sway
  - posture.twist -> body.twist
  - tw_pos.theta -> leg1.hf.peer
  - robot.f1 -> leg1.paw.foot
  - robot.f1 -> leg1.burst.foot
  - robot.f1 -> leg1.phase.foot
  - body.hip0 -> leg1.syn.hip_bias
  - body.abd0 -> leg1.sway.u
  - leg1.syn.hip -> robot.hip1
  - leg1.syn.knee -> robot.knee1
  - tw_neg.theta -> leg2.hf.peer
  - robot.f2 -> leg2.paw.foot
  - robot.f2 -> leg2.burst.foot
  - robot.f2 -> leg2.phase.foot
  - body.hip1 -> leg2.syn.hip_bias
  - body.abd1 -> leg2.sway.u
  - leg2.syn.hip -> robot.hip2
  - leg2.syn.knee -> robot.knee2
  - tw_pos.theta -> leg3.hf.peer
  - robot.f3 -> leg3.paw.foot
  - robot.f3 -> leg3.burst.foot
  - robot.f3 -> leg3.phase.foot
  - body.hip2 -> leg3.syn.hip_bias
  - body.abd2 -> leg3.sway.u
  - leg3.syn.hip -> robot.hip3
  - leg3.syn.knee -> robot.knee3
  - tw_neg.theta -> leg4.hf.peer
  - robot.f4 -> leg4.paw.foot
  - robot.f4 -> leg4.burst.foot
  - robot.f4 -> leg4.phase.foot
  - body.hip3 -> leg4.syn.hip_bias
  - body.abd3 -> leg4.sway.u
  - leg4.syn.hip -> robot.hip4
  - leg4.syn.knee -> robot.knee4
  - leg1.burst.burst_length -> burst_length.u
  - leg2.burst.burst_length -> burst_length.u
  - leg3.burst.burst_length -> burst_length.u
  - leg4.burst.burst_length -> burst_length.u
  - leg1.phase.phase -> hip_knee_phase.u
  - leg2.phase.phase -> hip_knee_phase.u
  - leg3.phase.phase -> hip_knee_phase.u
  - leg4.phase.phase -> hip_knee_phase.u
  - twist.amp_pos -> twist_amplitude.u
  - twist.amp_neg -> twist_amplitude.u
