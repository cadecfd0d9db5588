# yaml-language-server: $schema=../schemas/network.schema.json
spinet: 1
name: geo2_posture
rate: 250 Hz
duration: 55 s
doc: >
  Seed 002 §3.2.1, figure 6: the static postural reflex. GEO-II stands still (no CPG
  output) after a random start (every servo's zero off by up to ±4°, seeded), so the foot
  forces are uneven. At t = 10 s the postural reflex is switched on (foot pressures reach
  posture_control through a step gate) and equalises them; a 360 g payload is put over the
  front legs at 25 s and taken off at 40 s. Report: robot.imbalance_<t>s (RMS spread of the
  foot forces over their mean, 2 s windows before each time) and robot.front_share_<t>s.
include: [lib/geo2_leg.yaml]
params:
  f: 1 Hz
figures:
  fig6_posture:
    title: "Postural reflex: weight distribution among the legs (seed 002 figure 6; reflex on at 10 s, 360 g on at 25 s, off at 40 s)"
    panels:
      - ylabel: foot pressure (N)
        signals: [robot.f1, robot.f2, robot.f3, robot.f4]
      - ylabel: imbalance (RMS/mean)
        signals: [robot.imbalance]
      - ylabel: postural bias (rad)
        signals: [posture.lunge, posture.sway]
modules:
  robot: { kind: geo2, params: { trim: 4 deg, trim_seed: 7, windows: [10 s, 25 s, 27 s, 40 s, 42 s, 55 s] } }
  tw_pos: { kind: arr, params: { frequency: $f, alpha: [8 Hz], delta: [180 deg], burst_length: 0.5, softness: 0.15, amplitude: 0 deg } }
  tw_neg: { kind: arr, params: { frequency: $f, alpha: [8 Hz], delta: [180 deg], burst_length: 0.5, softness: 0.15, amplitude: 0 deg, initial_phase: 180 deg } }
  tw_neg_x: { kind: gain, params: { k: -1 } }
  spine: { kind: sum }
  tw_amp: { kind: constant, params: { value: 0 } }
  posture: { kind: posture_control, params: { rates: [1 deg/s, 1 deg/s, 0.2 deg/s], limit: 20 deg } }
  body: { kind: body_bias }
  gate: { kind: step, params: { at: 10 s, before: 0, after: 1 } }
  gated1: { kind: product }
  gated2: { kind: product }
  gated3: { kind: product }
  gated4: { kind: product }
  twist_gate: { kind: constant, params: { value: 1 } }
  payload: { kind: step, params: { at: 25 s, before: 0, after: 0.36 } }
  payload_off: { kind: step, params: { at: 40 s, before: 0, after: -0.36 } }
  payload_sum: { kind: sum }
  leg1: { template: geo2_leg, params: { hip_amp: 0 deg, knee_amp: 0 deg, bl_step: 0, paw_th: 1000 } }
  leg2: { template: geo2_leg, params: { hip_amp: 0 deg, knee_amp: 0 deg, bl_step: 0, paw_th: 1000 } }
  leg3: { template: geo2_leg, params: { hip_amp: 0 deg, knee_amp: 0 deg, bl_step: 0, paw_th: 1000 } }
  leg4: { template: geo2_leg, params: { hip_amp: 0 deg, knee_amp: 0 deg, bl_step: 0, paw_th: 1000 } }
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
  - robot.f1 -> gated1.u
  - gate.y -> gated1.u
  - gated1.y -> posture.f1
  - robot.f2 -> gated2.u
  - gate.y -> gated2.u
  - gated2.y -> posture.f2
  - robot.f3 -> gated3.u
  - gate.y -> gated3.u
  - gated3.y -> posture.f3
  - robot.f4 -> gated4.u
  - gate.y -> gated4.u
  - gated4.y -> posture.f4
  - twist_gate.y -> posture.twist_gate
  - posture.lunge -> body.lunge
  - posture.sway -> body.sway
  - posture.twist -> body.twist
  - payload.y -> payload_sum.u
  - payload_off.y -> payload_sum.u
  - payload_sum.y -> robot.payload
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
