# yaml-language-server: $schema=../schemas/network.schema.json
spinet: 1
name: geo2_walk_adapt
rate: 250 Hz
duration: 150 s
doc: >
  Seed 002 §3.4, figure 9: hip–knee phase and burst length adapt during walking. Fixed twist
  (6°) and hip swing (8°); the knee flexors start at Ph = 0.5 period and BL = 0.1, the phase AM
  moves the flexion onset to where the foot unloads, the burst-length AM ends it at touchdown.
  Report: hip_knee_phase.u<i>_* (rad), burst_length.u<i>_*, robot distance/speed.
include: [lib/geo2_leg.yaml]
params:
  f: 1 Hz
figures:
  fig9_walk_adapt:
    title: "Phase and burst length adjustment in the walking robot, left fore (leg1) and hind (leg4) legs (seed 002 figure 9)"
    panels:
      - ylabel: (A) phase Ph (rad)
        signals: [leg1.phase.phase, leg4.phase.phase]
      - ylabel: (B) BL (period)
        signals: [leg1.burst.burst_length, leg4.burst.burst_length]
      - ylabel: forward position (m)
        signals: [robot.x]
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
  leg1: { template: geo2_leg, params: { bl0: 0.1, ph_step: 2 deg } }
  leg2: { template: geo2_leg, params: { bl0: 0.1, ph_step: 2 deg } }
  leg3: { template: geo2_leg, params: { bl0: 0.1, ph_step: 2 deg } }
  leg4: { template: geo2_leg, params: { bl0: 0.1, ph_step: 2 deg } }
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
