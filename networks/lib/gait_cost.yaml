# yaml-language-server: $schema=../../schemas/network.schema.json
spinet: 1
doc: PI²-WG's cost rate for one RABBIT biped (seed 001 §4, docs/rabbit.md "PI²-WG").
templates:
  squared_excess:
    doc: >
      The cost of a signal over a limit: w·max(0, (x − limit)/scale)². The enclosing network
      connects x to `x.u`; `cost.y` is the cost.
    params:
      limit:                    # x above this costs
      scale: 1                  # the excess is measured in units of this
      w:                        # the weight, per (excess/scale)²
    modules:
      x: { kind: sum, params: { bias: -$limit } }
      rel: { kind: gain, params: { k: 1 / $scale } }
      over: { kind: clamp, params: { min: 0, max: 1000 } }
      sq: { kind: product }
      cost: { kind: gain, params: { k: $w } }
    connections:
      - x.y -> rel.u
      - rel.y -> over.u
      - over.y -> sq.u
      - over.y -> sq.u
      - sq.y -> cost.u
  gait_cost:
    doc: >
      The seed's three gait features as one cost rate (its PI²-WG learns Θ "for desired gait
      features": speed, required friction, peak torque):
      q = (v − v_des)² + w_mu·max(0, μ − mu_des)² + w_tau·max(0, (τ − tau_des)/tau_des)²,
      v the biped's hip speed (m/s), μ its stance foot's friction ratio, τ the largest torque
      its controller asks for (before the plant's clamp). With w_mu = w_tau = 0 it is the speed
      term alone, bit for bit. The enclosing network connects the speed to `speed.u`, the
      friction ratio to `friction.x.u`, the torque to `torque.x.u`; `q.y` is the rate.
    params:
      v_des:                    # the desired speed
      mu_des: 0.6               # μ_req above this costs
      w_mu: 0                   # its weight, per (unit ratio)²
      tau_des: 150 N*m          # a torque demand above this costs
      w_tau: 0                  # its weight, per (relative excess)²
    modules:
      speed: { kind: sum, params: { bias: -$v_des / 1 m/s } }
      speed_sq: { kind: product }
      friction: { template: squared_excess, params: { limit: $mu_des, w: $w_mu } }
      torque: { template: squared_excess, params: { limit: $tau_des / 1 N*m, scale: $tau_des / 1 N*m, w: $w_tau } }
      q: { kind: sum }
    connections:
      - speed.y -> speed_sq.u
      - speed.y -> speed_sq.u
      - speed_sq.y -> q.u
      - friction.cost.y -> q.u
      - torque.cost.y -> q.u
