# yaml-language-server: $schema=../../schemas/network.schema.json
spinet: 1
doc: One GEO-II leg of Lewis's uCPG network (seed 002 figure 1, §2.1–2.4).
templates:
  geo2_leg:
    doc: >
      The four uCPGs of one leg as Adaptive Ring Rules — hip flexor `hf`, hip extensor `he`,
      knee flexor `kf`, knee extensor `ke` — chained as in figure 1: the enclosing file couples
      `hf.peer` to the leg's twist unit (Tw+ for legs 1 and 3, Tw− for 2 and 4, Δ = 0: the hip
      swings forward while the twist unloads the foot); `he` runs half a period behind `hf`;
      `kf` follows `hf` at the adapted hip–knee phase (the `phase` AM drives `kf.phase_shift`);
      `ke` runs half a period behind `kf`. Ψ outputs become motor commands x = A·y·(1 − I);
      rotate = x_HF − x_HE, flex = x_KF − x_KE + stance − sway, and the leg synergy (eq 4)
      makes hip = ½·flex + rotate + lunge, knee = flex. The paw-extension reflex inhibits the
      knee flexor while the foot is loaded (with `hip_paw: 1` the hip flexor too: "if the leg is
      bearing weight, flexion in that leg is inhibited", §2.3.1); the burst-length AM adapts `kf.burst_length`.
      Inputs from the enclosing file: `paw.foot`, `burst.foot`, `phase.foot` (the foot
      pressure), `syn.hip_bias` (lunge b_i), `sway.u` (the body-bias sway of this leg).
      Outputs: `syn.hip`, `syn.knee` to the plant. A rate of 0 freezes an AM at its initial
      value; a paw threshold above the body weight switches the reflex off.
    params:
      f: 1 Hz                   # stepping frequency (a judgement call, docs/geo2.md)
      alpha: 8 Hz               # ARR coupling strength
      hip_amp: 8 deg            # hip swing amplitude A_HF = A_HE ("small fixed values", §3.5)
      he_bl: 0.5                # hip extensor burst length (the stance part of the hip cycle)
      knee_amp: 30 deg          # knee flexion amplitude A_KF
      ke_amp: 0 deg             # knee extensor amplitude A_KE
      stance: 40 deg            # standing knee flexion (the hip gets half of it)
      softness: 0.15            # trapezoid ramps, fraction of the period
      paw_th: 1.6               # paw-extension threshold τ_i (N): a leg bears weight above about half its 3 N share (docs/geo2.md)
      hip_paw: 0                # 1: the paw reflex inhibits the hip flexor too (docs/geo2.md)
      bl0: 0.01                 # BL(0) = ε
      bl_step: 0.02             # β of the burst-length AM: ΔBL per burst
      bl_max: 0.6               # longest flexion burst: it leaves ≥ ~40 % of the cycle for stance (docs/geo2.md)
      bl_th: 1.5                # τ_bl (N)
      bl_td: 0.02 s             # weight of Ṡ_f
      ph0: 180 deg              # Ph(0) = 0.5 of a period
      ph_step: 0 deg            # β of the hip–knee phase AM: ΔPh per burst (0 = off)
      ph_th: 1.5                # τ_ph (N)
      fm_delay: 60 ms           # forward-model delay of the burst and phase AMs (docs/geo2.md)
    modules:
      hf: { kind: arr, params: { frequency: $f, alpha: [$alpha], amplitude: $hip_amp, burst_length: 0.5, softness: $softness } }
      he: { kind: arr, params: { frequency: $f, alpha: [$alpha], delta: [180 deg], amplitude: $hip_amp, burst_length: $he_bl, softness: $softness, initial_phase: 180 deg } }
      kf: { kind: arr, params: { frequency: $f, alpha: [$alpha], amplitude: $knee_amp, softness: $softness, initial_phase: $ph0 } }
      ke: { kind: arr, params: { frequency: $f, alpha: [$alpha], delta: [180 deg], amplitude: $ke_amp, burst_length: 0.5, softness: $softness } }
      he_neg: { kind: gain, params: { k: -1 } }
      ke_neg: { kind: gain, params: { k: -1 } }
      rotate: { kind: sum }
      flex: { kind: sum, params: { bias: $stance / 1 rad } }
      sway: { kind: gain, params: { k: -1 } }
      syn: { kind: leg_synergy, params: { hip_per_flex: 0.5, hip_per_rotate: 1 } }
      hip_inhibit: { kind: gain, params: { k: $hip_paw } }
      paw: { kind: paw_extension, params: { threshold: $paw_th } }
      burst: { kind: burst_length_am, params: { threshold: $bl_th, rate_weight: $bl_td, step: $bl_step, initial: $bl0, maximum: $bl_max, model_delay: $fm_delay } }
      phase: { kind: phase_am, params: { threshold: $ph_th, step: $ph_step, initial: $ph0, model_delay: $fm_delay } }
    connections:
      - hf.theta -> he.peer
      - hf.theta -> kf.peer
      - kf.theta -> ke.peer
      - he.x -> he_neg.u
      - hf.x -> rotate.u
      - he_neg.y -> rotate.u
      - ke.x -> ke_neg.u
      - kf.x -> flex.u
      - ke_neg.y -> flex.u
      - sway.y -> flex.u
      - flex.y -> syn.flex
      - rotate.y -> syn.rotate
      - paw.inhibit -> kf.inhibit
      - paw.inhibit -> hip_inhibit.u
      - hip_inhibit.y -> hf.inhibit
      - kf.y -> burst.x
      - burst.burst_length -> kf.burst_length
      - kf.y -> phase.x
      - phase.phase -> kf.phase_shift
