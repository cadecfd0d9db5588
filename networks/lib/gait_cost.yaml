# yaml-language-server: $schema=../../schemas/network.schema.json
spinet: 1
doc: PI²-WG's cost rate for one RABBIT biped (seed 001 §4, docs/rabbit.md "PI²-WG").
templates:
  gait_cost:
    doc: >
      The seed's three gait features as one cost rate (its PI²-WG learns Θ "for desired gait
      features": speed, required friction, peak torque):
      q = (v − v_des)² + w_mu·max(0, μ − mu_des)² + w_tau·max(0, (τ − tau_des)/tau_des)²,
      v the biped's hip speed (m/s), μ its stance foot's friction ratio, τ the largest torque
      its controller asks for (before the plant's clamp). With w_mu = w_tau = 0 it is the speed
      term alone, bit for bit. The enclosing network connects the speed to `speed.u`, the
      friction ratio to `friction.u`, the torque to `torque.u`; `q.y` is the rate.
    params:
      v_des:                    # the desired speed
      mu_des: 0.6               # μ_req above this costs
      w_mu: 0                   # its weight, per (unit ratio)²
      tau_des: 150 N*m          # a torque demand above this costs
      w_tau: 0                  # its weight, per (relative excess)²
    modules:
      speed: { kind: sum, params: { bias: -$v_des / 1 m/s } }
      speed_sq: { kind: product }
      friction: { kind: sum, params: { bias: -$mu_des } }
      friction_over: { kind: clamp, params: { min: 0, max: 1000 } }
      friction_sq: { kind: product }
      friction_w: { kind: gain, params: { k: $w_mu } }
      torque: { kind: sum, params: { bias: -$tau_des / 1 N*m } }
      torque_rel: { kind: gain, params: { k: 1 N*m / $tau_des } }
      torque_over: { kind: clamp, params: { min: 0, max: 1000 } }
      torque_sq: { kind: product }
      torque_w: { kind: gain, params: { k: $w_tau } }
      q: { kind: sum }
    connections:
      - speed.y -> speed_sq.u
      - speed.y -> speed_sq.u
      - friction.y -> friction_over.u
      - friction_over.y -> friction_sq.u
      - friction_over.y -> friction_sq.u
      - friction_sq.y -> friction_w.u
      - torque.y -> torque_rel.u
      - torque_rel.y -> torque_over.u
      - torque_over.y -> torque_sq.u
      - torque_over.y -> torque_sq.u
      - torque_sq.y -> torque_w.u
      - speed_sq.y -> q.u
      - friction_w.y -> q.u
      - torque_w.y -> q.u
