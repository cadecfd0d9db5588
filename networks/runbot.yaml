# yaml-language-server: $schema=../schemas/network.schema.json
spinet: 1
name: runbot
rate: 1 kHz
duration: 20 s
doc: >
  RunBot's sensor-driven reflex controller (Geng, Porr, Wörgötter; seed 003 §3, figures 2–4,
  seed 004 tables 1–3) walking the simulated RunBot (`runbot` plant). The controller is the
  template `runbot_reflexes` (networks/lib/runbot_reflexes.yaml): stretch receptors, ground
  contact neurons, and per joint an extensor and a flexor angle-sensor neuron and their motor
  neurons. Only G_M,h and Θ_ES,h are free (seed 003 §4); both are single signals
  (`params.G_M_h.y`, `params.Theta_ES_h.y`) bound to every parameter they set, so `set` on
  `params.G_M_h.value` / `params.Theta_ES_h.value` (or `spinet run --at`) changes the gait on
  the fly (figure 7).
include: [lib/runbot_reflexes.yaml]
params:
  G_M_h: 2.5                  # hip motor-neuron gain (seed 003 appendix B: 2.5, mid stable area)
  Theta_ES_h: 120 deg         # hip extensor threshold = AEA (centre of the simulated stable region)
modules:
  # The kind's own body: its choices where the papers are silent are listed in docs/runbot.md
  # ("deviations"); a test keeps this file's robot equal to the other RunBot networks'.
  robot: { kind: runbot }
  params:
    doc: The two free parameters as signals, so one `set` (or a learner) changes every use.
    modules:
      G_M_h: { kind: constant, params: { value: $G_M_h } }
      Theta_ES_h: { kind: constant, params: { value: $Theta_ES_h / 1 rad } }
  reflex: { template: runbot_reflexes }
connections:
  - params.G_M_h.y -> reflex.G_M_h.u
  - params.Theta_ES_h.y -> reflex.Theta_ES_h.u
  # Sensors.
  - robot.hip_l -> reflex.left.hip.es.phi
  - robot.hip_l -> reflex.left.hip.fs.phi
  - robot.knee_l -> reflex.left.knee.es.phi
  - robot.knee_l -> reflex.left.knee.fs.phi
  - robot.hip_r -> reflex.right.hip.es.phi
  - robot.hip_r -> reflex.right.hip.fs.phi
  - robot.knee_r -> reflex.right.knee.es.phi
  - robot.knee_r -> reflex.right.knee.fs.phi
  - robot.hip_l -> reflex.top.AL.phi
  - robot.hip_r -> reflex.top.AR.phi
  - robot.foot_l -> reflex.top.GL.v_own
  - robot.foot_r -> reflex.top.GL.v_other
  - robot.foot_r -> reflex.top.GR.v_own
  - robot.foot_l -> reflex.top.GR.v_other
  # Motors.
  - reflex.left.hip.motor.v -> robot.v_hip_l
  - reflex.right.hip.motor.v -> robot.v_hip_r
  - reflex.left.knee.motor.v -> robot.v_knee_l
  - reflex.right.knee.motor.v -> robot.v_knee_r
