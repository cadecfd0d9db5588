# yaml-language-server: $schema=../schemas/network.schema.json
spinet: 1
name: geo2_burst
rate: 250 Hz
duration: 120 s
doc: >
  Seed 002 §3.3.2, figure 8: flexor burst-length adaptation. A fixed trunk twist (6°)
  rocks the robot so that each diagonal pair of feet unloads once a period (the paper hangs
  the robot in a test rig for the same effect). The knee flexors start with BL = ε = 0.01 and
  the burst-length AM lengthens them while the foot is still off the ground at burst end and
  shortens them when it has landed, until flexion ends just after touchdown. Hip swing off,
  hip–knee phase fixed (0: the knee flexes with the twist that unloads it). Report:
  burst_length.u<i>_final / _mean / _min / _max (legs 1–4, fraction of a period).
include: [lib/geo2_leg.yaml]
params:
  f: 1 Hz
figures:
  fig8_burst:
    title: "Flexion burst length, left rear leg (seed 002 figure 8): burst y_KF and foot contact"
    panels:
      - ylabel: (A) start
        signals: [leg4.kf.y, robot.contact4]
        window: [0 s, 4 s]
      - ylabel: (B) settled
        signals: [leg4.kf.y, robot.contact4]
        window: [116 s, 120 s]
      - ylabel: (B) foot force (N)
        signals: [robot.f4]
        window: [116 s, 120 s]
      - ylabel: BL (period)
        signals: [leg1.burst.burst_length, leg2.burst.burst_length, leg3.burst.burst_length, leg4.burst.burst_length]
modules:
  robot: { kind: geo2, params: { walk_window: 10 s } }
  tw_pos: { kind: arr, params: { frequency: $f, alpha: [8 Hz], delta: [180 deg], burst_length: 0.5, softness: 0.15, amplitude: 0 deg } }
  tw_neg: { kind: arr, params: { frequency: $f, alpha: [8 Hz], delta: [180 deg], burst_length: 0.5, softness: 0.15, amplitude: 0 deg, initial_phase: 180 deg } }
  tw_neg_x: { kind: gain, params: { k: -1 } }
  spine: { kind: sum }
  tw_amp: { kind: constant, params: { value: 6 deg / 1 rad } }
  posture: { kind: posture_control, params: { rates: [1 deg/s, 1 deg/s, 0.2 deg/s], limit: 20 deg } }
  body: { kind: body_bias }
  twist_gate: { kind: constant, params: { value: 0 } }
  leg1: { template: geo2_leg, params: { hip_amp: 0 deg, ph0: -36 deg, bl_step: 0.02 } }
  leg2: { template: geo2_leg, params: { hip_amp: 0 deg, ph0: -36 deg, bl_step: 0.02 } }
  leg3: { template: geo2_leg, params: { hip_amp: 0 deg, ph0: -36 deg, bl_step: 0.02 } }
  leg4: { template: geo2_leg, params: { hip_amp: 0 deg, ph0: -36 deg, bl_step: 0.02 } }
  burst_length: { kind: window_probe, params: { window: 10 s } }
  hip_knee_phase: { kind: window_probe, params: { window: 10 s } }
  twist_amplitude: { kind: window_probe, params: { window: 10 s } }
  # Flexion burst end relative to touchdown, per leg (s; > 0: the burst ends after it).
  burst_end1: { kind: event_lag, params: { threshold: 0.01, from: 60 s } }
  burst_end2: { kind: event_lag, params: { threshold: 0.01, from: 60 s } }
  burst_end3: { kind: event_lag, params: { threshold: 0.01, from: 60 s } }
  burst_end4: { kind: event_lag, params: { threshold: 0.01, from: 60 s } }
connections:
  - tw_neg.theta -> tw_pos.peer
  - tw_pos.theta -> tw_neg.peer
  - tw_pos.x -> spine.u
  - tw_neg.x -> tw_neg_x.u
  - tw_neg_x.y -> spine.u
  - body.spine_twist -> spine.u
  - spine.y -> robot.spine_twist
  - tw_amp.y -> tw_pos.amplitude
  - tw_amp.y -> tw_neg.amplitude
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
  - tw_amp.y -> twist_amplitude.u
  - tw_amp.y -> twist_amplitude.u
  - robot.contact1 -> burst_end1.reference
  - leg1.kf.y -> burst_end1.event
  - robot.contact2 -> burst_end2.reference
  - leg2.kf.y -> burst_end2.event
  - robot.contact3 -> burst_end3.reference
  - leg3.kf.y -> burst_end3.event
  - robot.contact4 -> burst_end4.reference
  - leg4.kf.y -> burst_end4.event
