# yaml-language-server: $schema=../schemas/network.schema.json
spinet: 1
name: runbot_learning
rate: 1 kHz
duration: 245 s
doc: >
  RunBot learning to walk faster online (seed 003 §5, figures 11–12): the reflex controller of
  networks/runbot.yaml, with G_M,h and Θ_ES,h driven by the policy-gradient learner instead of
  constants. The learner's speed is the hip axis's forward velocity measured in the simulated
  world, averaged by the learner over each gait cycle; a cycle is two heel strikes of the
  plant's strike counter (seed 003: "one gait cycle includes two steps"). It starts at the
  slowest gait whose five policies fit in the measured stable area, and stays in that area:
  the map of `spinet sweep` below (scripts/runbot.sh map), as the paper projects onto its
  figure 5.
include: [lib/runbot_reflexes.yaml]
params:
  seed: 1                     # seed of the learner's random escape direction
modules:
  # The kind's own body: its choices where the papers are silent are listed in docs/runbot.md
  # ("deviations"); a test keeps this file's robot equal to the other RunBot networks'.
  robot: { kind: runbot }
  learner:
    kind: policy_gradient
    params:
      init1: 1.7                # π0: the slowest mapped gait whose five policies are all in
      init2: 135 deg            # the stable area (0.44 m/s = 1.9 L/s in the map's sweep)
      eps1: 0.1                 # ε1, ε2: fixed and small relative to θ (seed 003 §5)
      eps2: 1.5 deg
      eta_min: 1.5              # η bounds in units of ε (unstated in the papers). While the
      eta_max: 3                # speed keeps improving s_max = v_max, so eq. 10 gives η_min:
                                # it sets the pace (0.5 crawls: 2.4 L/s after 240 s)
      min1: 0                   # the box only caps G_M,h at 3.45 (seed 003: higher values
      max1: 3.45                # destroy the hip motor); the stable area is the map
      min2: 0 deg
      max2: 180 deg
      cycle_signal: count       # `cycle` is the strike counter; two strikes per cycle
      steps_per_cycle: 2
      seed: $seed
      launch_time: 5 s          # started walking by hand: 5 s at the default gait of
      launch1: 2.5              # runbot.yaml (the map's sweep starts there too), then S
      launch2: 120 deg
      # BEGIN stable map (scripts/runbot_map.py from a `spinet sweep` map; do not edit)
      # 66 of 135 points stable; rows G_M_h, columns Θ_ES,h
      map_theta1: [1.45, 1.7, 1.95, 2.2, 2.45, 2.7, 2.95, 3.2, 3.45]
      map_theta2: [105 deg, 107.5 deg, 110 deg, 112.5 deg, 115 deg, 117.5 deg, 120 deg, 122.5 deg, 125 deg, 127.5 deg, 130 deg, 132.5 deg, 135 deg, 137.5 deg, 140 deg]
      map_stable: [
        0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 0, 0,  # G_M_h = 1.45
        0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 0,  # G_M_h = 1.7
        0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 0,  # G_M_h = 1.95
        0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0,  # G_M_h = 2.2
        0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0,  # G_M_h = 2.45
        0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0, 0,  # G_M_h = 2.7
        0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0, 0,  # G_M_h = 2.95
        0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0, 0, 0, 0,  # G_M_h = 3.2
        0, 0, 1, 1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0,  # G_M_h = 3.45
      ]
      # END stable map
  reflex: { template: runbot_reflexes }
connections:
  - learner.p1 -> reflex.G_M_h.u
  - learner.p2 -> reflex.Theta_ES_h.u
  - robot.vx -> learner.speed
  - robot.steps -> learner.cycle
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
