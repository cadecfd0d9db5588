# yaml-language-server: $schema=../../schemas/network.schema.json
spinet: 1
name: adapt_example
rate: 1 kHz
doc: >
  Lewis's reflexes and adaptive modules (seed 002) closed around ARRs, with synthetic foot
  pressures: the twist AM grows the amplitudes of the antiphase Tw+/Tw− ARRs while the
  expected unloading is contradicted by foot pressure; the burst-length AM and the hip–knee
  phase AM adapt the knee-flexor ARR's burst length and phase shift; the paw-extension reflex
  inhibits knee flexion while the foot is loaded; postural control integrates the pressure
  asymmetries into lunge, sway and twist biases (twist switched off, as while walking).
modules:
  hip:    { kind: arr, params: { frequency: 1 Hz, amplitude: 15 deg } }
  tw_pos: { kind: arr, params: { frequency: 1 Hz, alpha: [4 Hz], delta: [180 deg], burst_length: 0.5 } }
  tw_neg: { kind: arr, params: { frequency: 1 Hz, alpha: [4 Hz], delta: [180 deg], burst_length: 0.5 } }
  kf:     { kind: arr, params: { frequency: 1 Hz, alpha: [4 Hz], delta: [0 deg], amplitude: 30 deg, softness: 0.05 } }
  f1:     { kind: sine, params: { frequency: 1 Hz, amplitude: 0.8, offset: 1 } }
  f2:     { kind: sine, params: { frequency: 1 Hz, amplitude: 0.8, offset: 1, phase: 180 deg } }
  f3:     { kind: sine, params: { frequency: 1 Hz, amplitude: 0.7, offset: 1.1 } }
  f4:     { kind: sine, params: { frequency: 1 Hz, amplitude: 0.7, offset: 0.9, phase: 180 deg } }
  walking: { kind: constant, params: { value: 0 } }
  twist:   { kind: twist_am, params: { model_time: 100 ms, threshold: 0.5, gain: 2 deg/s } }
  burst:   { kind: burst_length_am, params: { threshold: 1.2, step: 0.02, initial: 0.01 } }
  phase:   { kind: phase_am, params: { threshold: 1.0, step: 2 deg, initial: 180 deg } }
  paw:     { kind: paw_extension, params: { threshold: 1.6 } }
  posture: { kind: posture_control, params: { rates: [0.5 deg/s, 0.5 deg/s, 0.5 deg/s] } }
connections:
  - tw_neg.theta -> tw_pos.peer
  - tw_pos.theta -> tw_neg.peer
  - hip.theta -> kf.peer
  - tw_pos.y -> twist.y_pos
  - tw_neg.y -> twist.y_neg
  - f1.y -> twist.f1
  - f2.y -> twist.f2
  - f3.y -> twist.f3
  - f4.y -> twist.f4
  - twist.amp_pos -> tw_pos.amplitude
  - twist.amp_neg -> tw_neg.amplitude
  - kf.y -> burst.x
  - f1.y -> burst.foot
  - burst.burst_length -> kf.burst_length
  - kf.y -> phase.x
  - f1.y -> phase.foot
  - phase.phase -> kf.phase_shift
  - f1.y -> paw.foot
  - paw.inhibit -> kf.inhibit
  - f1.y -> posture.f1
  - f2.y -> posture.f2
  - f3.y -> posture.f3
  - f4.y -> posture.f4
  - walking.y -> posture.twist_gate
