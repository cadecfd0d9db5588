//! Lewis's reflexes and adaptive modules (seed 002 sections 2.3–2.4): the paw-extension reflex,
//! postural control, and the adaptive modules (AMs) for twist amplitude, flexor burst length and
//! hip–knee phase. Each AM has an innate forward model fed by an efference copy, a comparison
//! with the sensed signal, and a rule that adapts one ARR parameter. Adapted parameters are
//! outputs, so they can drive the ARR's bindable parameter and be plotted.
//!
//! Step functions of seed 002: f_h(x) = 1 for x > 0, else 0; f_b(x) = 1 for x > 0, else −1;
//! the sigmoid f_s(x) = 1/(1 + e^{−b(x − a)}) (the extracted formula is garbled; read with a
//! threshold a and a slope b).

use spinet_engine::kind::{Build, KindDecl, Module, ParamDecl, Registry, Signals, Slot};
use spinet_engine::units::Dim;
use std::f64::consts::{PI, TAU};

pub fn register(r: &mut Registry) {
    for k in kinds() {
        r.add(k);
    }
}

pub fn kinds() -> Vec<KindDecl> {
    vec![
        paw_extension(),
        posture_control(),
        twist_am(),
        burst_length_am(),
        phase_am(),
    ]
}

#[inline]
fn f_h(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else {
        0.0
    }
}

#[inline]
fn f_b(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else {
        -1.0
    }
}

#[inline]
fn f_s(x: f64, a: f64, b: f64) -> f64 {
    1.0 / (1.0 + (-b * (x - a)).exp())
}

/// Paw-extension reflex.
pub fn paw_extension() -> KindDecl {
    struct M {
        sf: Slot,
        th: Slot,
        i: Slot,
    }
    impl Module for M {
        fn output(&mut self, s: &mut Signals) {
            s.set(self.i, f_h(s.get(self.sf) - s.get(self.th)));
        }
    }
    KindDecl::new(
        "paw_extension",
        "adapt",
        "Paw-extension reflex (seed 002 §2.3.1 eq 5): I = f_h(S_f − τ), 1 while the foot \
         pressure S_f exceeds τ (chosen above the sensor noise), else 0. Connect I to the \
         flexion ARR's `inhibit`: a weighted leg does not flex.",
        |b| {
            Ok(Box::new(M {
                sf: b.input("foot")?,
                th: b.param_slot("threshold")?,
                i: b.output("inhibit")?,
            }))
        },
    )
    .input("foot", None, "foot pressure S_f (uncalibrated units)")
    .output("inhibit", None, "I ∈ {0, 1}")
    .param(ParamDecl::number("threshold", Dim::NONE, 0.1, "τ, above the noise level").bindable())
}

/// Rows of the posture matrix for feet numbered 1 front-left, 2 front-right, 3 rear-right,
/// 4 rear-left (1 and 3 diagonal, seed 002 §2.4.1).
const ROW_A: [f64; 4] = [1.0, 1.0, -1.0, -1.0];
const ROW_B: [f64; 4] = [1.0, -1.0, -1.0, 1.0];
const ROW_C: [f64; 4] = [1.0, -1.0, 1.0, -1.0];

/// Postural control.
pub fn posture_control() -> KindDecl {
    struct M {
        f: [Slot; 4],
        gate: Slot,
        out: [Slot; 3],
        rows: [[f64; 4]; 3],
        rates: [f64; 3],
        limit: f64,
        p: [f64; 3],
        dt: f64,
    }
    impl Module for M {
        fn output(&mut self, s: &mut Signals) {
            for k in 0..3 {
                s.set(self.out[k], self.p[k]);
            }
        }
        fn update(&mut self, s: &mut Signals) {
            let f = self.f.map(|x| s.get(x));
            let g = s.get(self.gate);
            for k in 0..3 {
                let mut d: f64 = (0..4).map(|j| self.rows[k][j] * f[j]).sum();
                if k == 2 {
                    d *= g;
                }
                let next = self.p[k] + self.dt * self.rates[k] * d;
                if next.is_finite() {
                    self.p[k] = next.clamp(-self.limit, self.limit);
                }
            }
        }
    }
    fn build(b: &Build) -> Result<Box<dyn Module>, String> {
        let row = |n: &str| -> Result<[f64; 4], String> {
            let v = b.list(n)?;
            <[f64; 4]>::try_from(v)
                .map_err(|_| format!("{}: `{n}` needs 4 entries (one per foot)", b.path))
        };
        let rates = b.list("rates")?;
        let rates = <[f64; 3]>::try_from(rates)
            .map_err(|_| format!("{}: `rates` needs 3 entries (λ1, λ2, λ3)", b.path))?;
        let limit = b.number("limit")?;
        if !(limit > 0.0) {
            return Err(format!("{}: `limit` must be positive", b.path));
        }
        Ok(Box::new(M {
            f: [
                b.input("f1")?,
                b.input("f2")?,
                b.input("f3")?,
                b.input("f4")?,
            ],
            gate: b.input("twist_gate")?,
            out: [b.output("lunge")?, b.output("sway")?, b.output("twist")?],
            rows: [row("a")?, row("b")?, row("c")?],
            rates,
            limit,
            p: [0.0; 3],
            dt: b.dt,
        }))
    }
    KindDecl::new(
        "posture_control",
        "adapt",
        "Postural control (seed 002 §2.3.2 eq 6): dP/dt = Λ·[A; B; C]·S_foot with \
         P = [L, Sw, Tw]ᵀ (lunge, sway, twist bias), Λ = diag(λ1, λ2, λ3) small rates, rows \
         A (front–back), B (side–side), C (diagonal) of ±1. The extracted eq 6 also shows a τ \
         and a −P; we follow the text ('low gain feedback', equalising the pressures) and read it \
         as a pure integrator, forward Euler, |P_k| ≤ `limit` against wind-up. 'During walking, \
         C = 0': `twist_gate` multiplies row C (connect 0 while walking). Row defaults assume \
         feet 1 front-left, 2 front-right, 3 rear-right, 4 rear-left; the sign of Λ sets the \
         direction of the correction for a given robot.",
        build,
    )
    .input("f1", None, "foot pressure S_foot1")
    .input("f2", None, "foot pressure S_foot2")
    .input("f3", None, "foot pressure S_foot3")
    .input("f4", None, "foot pressure S_foot4")
    .input_or("twist_gate", None, 1.0, "factor on row C (0 while walking)")
    .output("lunge", Some(Dim::ANGLE), "P1 = L")
    .output("sway", Some(Dim::ANGLE), "P2 = Sw")
    .output("twist", Some(Dim::ANGLE), "P3 = Tw")
    .param(ParamDecl::list(
        "a",
        Dim::NONE,
        Some(ROW_A.to_vec()),
        "row A (front–back)",
    ))
    .param(ParamDecl::list(
        "b",
        Dim::NONE,
        Some(ROW_B.to_vec()),
        "row B (side–side)",
    ))
    .param(ParamDecl::list(
        "c",
        Dim::NONE,
        Some(ROW_C.to_vec()),
        "row C (diagonal)",
    ))
    .param(ParamDecl::list(
        "rates",
        Dim::ANGULAR_VELOCITY,
        Some(vec![0.01, 0.01, 0.01]),
        "λ1, λ2, λ3: rad/s per unit of pressure difference",
    ))
    .param(ParamDecl::number(
        "limit",
        Dim::ANGLE,
        0.5,
        "bound on |P_k|",
    ))
    .stateful()
}

/// Twist adaptive module.
pub fn twist_am() -> KindDecl {
    struct M {
        y: [Slot; 2],
        f: [Slot; 4],
        v: [Slot; 2],
        amp_out: [Slot; 2],
        m_out: [Slot; 2],
        e_out: [Slot; 2],
        decay: f64,
        th: f64,
        fa: f64,
        fb: f64,
        va: f64,
        vb: f64,
        gain: f64,
        dt: f64,
        m: [f64; 2],
        big_m: [f64; 2],
        e: [f64; 2],
        amp: [f64; 2],
    }
    impl Module for M {
        fn output(&mut self, s: &mut Signals) {
            for k in 0..2 {
                s.set(self.amp_out[k], self.amp[k]);
                s.set(self.m_out[k], self.big_m[k]);
                s.set(self.e_out[k], self.e[k]);
            }
        }
        fn update(&mut self, s: &mut Signals) {
            let f = self.f.map(|x| s.get(x));
            // Feet 1+3 are unloaded by Tw+, feet 2+4 by Tw−.
            let pressure = [f[0] + f[2], f[1] + f[3]];
            let vest = f_s(s.get(self.v[0]) + s.get(self.v[1]), self.va, self.vb);
            for (k, &p) in pressure.iter().enumerate() {
                // Expectation from this tick's forward-model state, then the model steps on.
                self.big_m[k] = f_h(self.m[k] - self.th);
                self.e[k] = f_s(p, self.fa, self.fb) * self.big_m[k];
                let a = self.amp[k] + self.dt * self.gain * (self.e[k] - vest);
                if a.is_finite() {
                    self.amp[k] = a.max(0.0);
                }
                let y = s.get(self.y[k]);
                let m = y + (self.m[k] - y) * self.decay;
                if m.is_finite() {
                    self.m[k] = m;
                }
            }
        }
    }
    fn build(b: &Build) -> Result<Box<dyn Module>, String> {
        let tau = b.number("model_time")?;
        if !(tau > 0.0) {
            return Err(format!("{}: `model_time` must be a positive time", b.path));
        }
        Ok(Box::new(M {
            y: [b.input("y_pos")?, b.input("y_neg")?],
            f: [
                b.input("f1")?,
                b.input("f2")?,
                b.input("f3")?,
                b.input("f4")?,
            ],
            v: [b.input("v1")?, b.input("v2")?],
            amp_out: [b.output("amp_pos")?, b.output("amp_neg")?],
            m_out: [b.output("expect_pos")?, b.output("expect_neg")?],
            e_out: [b.output("error_pos")?, b.output("error_neg")?],
            decay: (-b.dt / tau).exp(),
            th: b.number("threshold")?,
            fa: b.number("foot_a")?,
            fb: b.number("foot_b")?,
            va: b.number("vest_a")?,
            vb: b.number("vest_b")?,
            gain: b.number("gain")?,
            dt: b.dt,
            m: [0.0; 2],
            big_m: [0.0; 2],
            e: [0.0; 2],
            amp: [0.0; 2],
        }))
    }
    KindDecl::new(
        "twist_am",
        "adapt",
        "Twist adaptive module (seed 002 §2.4.1 eqs 7–12), both signs at once. Forward model: \
         τ_m·dm±/dt = −m± + y_Tw± (low pass, exact exponential step; the extracted eq 7 has no \
         τ, so τ_m = `model_time`), M± = f_h(m± − τ_tw). Comparison: e+ = f_s(S_f1 + S_f3)·M+, \
         e− = f_s(S_f2 + S_f4)·M− (pressure sensed where the twist should have unloaded the \
         feet). Correction: dA±/dt = k·(e± − f_s(S_v1 + S_v2)), A±(0) = 0, A ≥ 0: the error \
         grows the twist amplitude, the vestibular roll signal suppresses it (read from the \
         garbled eq 11; k = `gain` converts to rad/s). Outputs A± (bind to the twist ARRs' \
         `amplitude`), M± and e± for plotting; all from state, so they lag one step.",
        build,
    )
    .input("y_pos", None, "efference copy y_Tw+ (the Tw+ ARR's y)")
    .input("y_neg", None, "efference copy y_Tw−")
    .input("f1", None, "foot pressure S_f1")
    .input("f2", None, "foot pressure S_f2")
    .input("f3", None, "foot pressure S_f3")
    .input("f4", None, "foot pressure S_f4")
    .input_or("v1", None, 0.0, "vestibular signal S_v1 (positive roll)")
    .input_or("v2", None, 0.0, "vestibular signal S_v2 (negative roll)")
    .output("amp_pos", Some(Dim::ANGLE), "A_Tw+")
    .output("amp_neg", Some(Dim::ANGLE), "A_Tw−")
    .output("expect_pos", None, "M_Tw+ ∈ {0,1}")
    .output("expect_neg", None, "M_Tw− ∈ {0,1}")
    .output("error_pos", None, "e_Tw+")
    .output("error_neg", None, "e_Tw−")
    .param(ParamDecl::number(
        "model_time",
        Dim::TIME,
        0.1,
        "τ_m of the low-pass forward model",
    ))
    .param(ParamDecl::number(
        "threshold",
        Dim::NONE,
        0.5,
        "τ_tw, expectation threshold",
    ))
    .param(ParamDecl::number(
        "foot_a",
        Dim::NONE,
        1.0,
        "a of f_s for foot pressure",
    ))
    .param(ParamDecl::number(
        "foot_b",
        Dim::NONE,
        4.0,
        "b of f_s for foot pressure",
    ))
    .param(ParamDecl::number(
        "vest_a",
        Dim::NONE,
        1.0,
        "a of f_s for the vestibular signal",
    ))
    .param(ParamDecl::number(
        "vest_b",
        Dim::NONE,
        10.0,
        "b of f_s for the vestibular signal",
    ))
    .param(ParamDecl::number(
        "gain",
        Dim::ANGULAR_VELOCITY,
        0.05,
        "k: amplitude rate per unit of (e − f_s(S_v))",
    ))
    .stateful()
}

/// Finite-difference derivative helper for the burst and phase AMs.
struct Deriv {
    prev: f64,
    started: bool,
}

impl Deriv {
    fn new() -> Self {
        Deriv {
            prev: 0.0,
            started: false,
        }
    }
    /// (x − x_prev)/dt, 0 on the first sample.
    fn step(&mut self, x: f64, dt: f64) -> f64 {
        let d = if self.started {
            (x - self.prev) / dt
        } else {
            0.0
        };
        self.prev = x;
        self.started = true;
        if d.is_finite() {
            d
        } else {
            0.0
        }
    }
}

/// The forward model's delay: the efference copy as it was `model_delay` ago, standing for the
/// time a motor command takes to become a movement (seed 002 §2.4.1 gives the twist forward
/// model "a slight time delay" for the same reason). The ring is allocated when the module is
/// built; a tick only reads and writes it.
struct DelayLine {
    ring: Vec<f64>,
    at: usize,
}

impl DelayLine {
    fn new(b: &Build) -> Result<Self, String> {
        let d = b.number("model_delay")?;
        if !(0.0..=10.0).contains(&d) {
            return Err(format!(
                "{}: `model_delay` must be between 0 and 10 s, not {d} s",
                b.path
            ));
        }
        let n = (d / b.dt).round() as usize;
        Ok(DelayLine {
            ring: vec![f64::NAN; n],
            at: 0,
        })
    }
    /// Push `x`, return the value of `model_delay` ago (NaN until the line has filled).
    fn step(&mut self, x: f64) -> f64 {
        if self.ring.is_empty() {
            return x;
        }
        let old = std::mem::replace(&mut self.ring[self.at], x);
        self.at = (self.at + 1) % self.ring.len();
        old
    }
}

fn model_delay_param() -> ParamDecl {
    ParamDecl::number(
        "model_delay",
        Dim::TIME,
        0.0,
        "forward-model delay: the burst edge predicts a foot event this much later",
    )
}

/// The mean of the comparison e over one window in which the forward model M is active (one
/// burst edge). Seed 002 writes the rules as increments, ΔBL = −β·e (eq 14), ΔPh = −β·e
/// (eq 19): one correction per burst, not a rate. Averaging e over the edge makes a burst
/// whose edge is half before, half after touchdown the fixed point, and keeps the step per
/// burst independent of how many ticks the edge lasts (a short burst has a short edge).
struct EdgeMean {
    sum: f64,
    n: u32,
}

impl EdgeMean {
    fn new() -> Self {
        EdgeMean { sum: 0.0, n: 0 }
    }
    /// Feed one tick; returns the edge's mean e on the first tick after the edge closed.
    fn step(&mut self, m: f64, e: f64) -> Option<f64> {
        if m > 0.0 {
            self.sum += e;
            self.n += 1;
            None
        } else if self.n > 0 {
            let mean = self.sum / f64::from(self.n);
            *self = EdgeMean::new();
            Some(mean)
        } else {
            None
        }
    }
}

/// Burst-length adaptive module.
pub fn burst_length_am() -> KindDecl {
    struct M {
        x: Slot,
        sf: Slot,
        bl_out: Slot,
        m_out: Slot,
        e_out: Slot,
        th: f64,
        td: f64,
        beta: f64,
        floor: f64,
        ceiling: f64,
        dt: f64,
        delay: DelayLine,
        dx: Deriv,
        ds: Deriv,
        edge: EdgeMean,
        bl: f64,
        m: f64,
        e: f64,
    }
    impl Module for M {
        fn output(&mut self, s: &mut Signals) {
            s.set(self.bl_out, self.bl);
            s.set(self.m_out, self.m);
            s.set(self.e_out, self.e);
        }
        fn update(&mut self, s: &mut Signals) {
            let sf = s.get(self.sf);
            let x = self.delay.step(s.get(self.x));
            let xdot = self.dx.step(x, self.dt);
            let sdot = self.ds.step(sf, self.dt);
            self.m = f_h(-xdot);
            self.e = f_b(sf + self.td * sdot - self.th) * self.m;
            if let Some(e) = self.edge.step(self.m, self.e) {
                let bl = self.bl - self.beta * e;
                if bl.is_finite() {
                    self.bl = bl.clamp(self.floor, self.ceiling);
                }
            }
        }
    }
    fn build(b: &Build) -> Result<Box<dyn Module>, String> {
        let bl = b.number("initial")?;
        let (floor, ceiling) = (b.number("minimum")?, b.number("maximum")?);
        if !(0.0 <= floor && floor <= ceiling && ceiling <= 1.0) {
            return Err(format!(
                "{}: need 0 ≤ `minimum` ≤ `maximum` ≤ 1, found {floor} and {ceiling}",
                b.path
            ));
        }
        if !(floor..=ceiling).contains(&bl) {
            return Err(format!(
                "{}: `initial` (ε) must be in [minimum, maximum] = [{floor}, {ceiling}]",
                b.path
            ));
        }
        Ok(Box::new(M {
            x: b.input("x")?,
            sf: b.input("foot")?,
            bl_out: b.output("burst_length")?,
            m_out: b.output("expect")?,
            e_out: b.output("error")?,
            th: b.number("threshold")?,
            td: b.number("rate_weight")?,
            beta: b.number("step")?,
            floor,
            ceiling,
            dt: b.dt,
            delay: DelayLine::new(b)?,
            dx: Deriv::new(),
            ds: Deriv::new(),
            edge: EdgeMean::new(),
            bl,
            m: 0.0,
            e: 0.0,
        }))
    }
    KindDecl::new(
        "burst_length_am",
        "adapt",
        "Burst-length adaptive module (seed 002 §2.4.2 eqs 12–15). Forward model: M = f_h(−ẋ_KF), \
         active while the knee-flexor burst is terminating (as it was `model_delay` ago). \
         Comparison: e = f_b(S_f + T_d·Ṡ_f − τ_bl)·M: no foot contact at burst end (e = −1) \
         lengthens the burst, contact or rising force (e = +1) shortens it. Rule ΔBL = −β·ē once \
         per burst, ē the mean of e over the burst's falling edge (so the edge straddling \
         touchdown is the fixed point), BL(0) = ε, BL ∈ [minimum, maximum]: at BL = 0 the burst \
         and with it the forward model would fall silent for good, so the AM could never lengthen \
         it again. Derivatives are backward differences (0 on the first step). Seed 002 adds S_f \
         and Ṡ_f directly; T_d = `rate_weight` gives the sum consistent units. Output BL binds to \
         the flexor ARR's `burst_length`.",
        build,
    )
    .input(
        "x",
        None,
        "efference copy of the knee-flexor burst (its ARR's y or x)",
    )
    .input("foot", None, "foot pressure S_f")
    .output("burst_length", None, "BL, fraction of the period")
    .output("expect", None, "M_KF ∈ {0,1}")
    .output("error", None, "e_KF ∈ {−1, 0, 1}")
    .param(ParamDecl::number("threshold", Dim::NONE, 0.5, "τ_bl"))
    .param(ParamDecl::number(
        "rate_weight",
        Dim::TIME,
        0.01,
        "T_d, weight of Ṡ_f",
    ))
    .param(ParamDecl::number(
        "step",
        Dim::NONE,
        0.02,
        "β, change of BL per burst (fraction of the period)",
    ))
    .param(ParamDecl::number("initial", Dim::NONE, 0.01, "ε = BL(0)"))
    .param(ParamDecl::number(
        "minimum",
        Dim::NONE,
        0.01,
        "shortest burst the AM may set",
    ))
    .param(ParamDecl::number(
        "maximum",
        Dim::NONE,
        1.0,
        "longest burst the AM may set",
    ))
    .param(model_delay_param())
    .stateful()
}

/// Hip–knee phase adaptive module.
pub fn phase_am() -> KindDecl {
    struct M {
        x: Slot,
        sf: Slot,
        ph_out: Slot,
        m_out: Slot,
        e_out: Slot,
        th: f64,
        beta: f64,
        dt: f64,
        delay: DelayLine,
        dx: Deriv,
        edge: EdgeMean,
        ph: f64,
        m: f64,
        e: f64,
    }
    impl Module for M {
        fn output(&mut self, s: &mut Signals) {
            s.set(self.ph_out, self.ph);
            s.set(self.m_out, self.m);
            s.set(self.e_out, self.e);
        }
        fn update(&mut self, s: &mut Signals) {
            let x = self.delay.step(s.get(self.x));
            let xdot = self.dx.step(x, self.dt);
            self.m = f_h(xdot);
            self.e = f_b(s.get(self.sf) - self.th) * self.m;
            if let Some(e) = self.edge.step(self.m, self.e) {
                let ph = self.ph - self.beta * e;
                if ph.is_finite() {
                    self.ph = ph.rem_euclid(TAU);
                }
            }
        }
    }
    fn build(b: &Build) -> Result<Box<dyn Module>, String> {
        let ph = b.number("initial")?;
        if !ph.is_finite() {
            return Err(format!("{}: `initial` must be finite", b.path));
        }
        Ok(Box::new(M {
            x: b.input("x")?,
            sf: b.input("foot")?,
            ph_out: b.output("phase")?,
            m_out: b.output("expect")?,
            e_out: b.output("error")?,
            th: b.number("threshold")?,
            beta: b.number("step")?,
            dt: b.dt,
            delay: DelayLine::new(b)?,
            dx: Deriv::new(),
            edge: EdgeMean::new(),
            ph: ph.rem_euclid(TAU),
            m: 0.0,
            e: 0.0,
        }))
    }
    KindDecl::new(
        "phase_am",
        "adapt",
        "Hip–knee phase adaptive module (seed 002 §2.4.3 eqs 16–19). Forward model: M = \
         f_h(ẋ_KF), active while the knee-flexor burst rises (as it did `model_delay` ago); \
         comparison e = f_b(S_f − τ_ph)·M; rule ΔPh = −β·ē once per burst, ē the mean of e over \
         the rising edge. Ph(0) = Ph0 = 0.5 of a period in the paper, i.e. π here (phases are \
         angles), kept in [0, 2π). Output Ph binds to the knee ARR's `phase_shift` (with its \
         `delta` 0).",
        build,
    )
    .input("x", None, "efference copy of the knee-flexor burst")
    .input("foot", None, "foot pressure S_f")
    .output(
        "phase",
        Some(Dim::ANGLE),
        "Ph, the hip–knee phase difference",
    )
    .output("expect", None, "M_KF ∈ {0,1}")
    .output("error", None, "e_kf ∈ {−1, 0, 1}")
    .param(ParamDecl::number("threshold", Dim::NONE, 0.5, "τ_ph"))
    .param(ParamDecl::number(
        "step",
        Dim::ANGLE,
        0.02,
        "β, change of Ph per burst",
    ))
    .param(ParamDecl::number("initial", Dim::ANGLE, PI, "Ph0"))
    .param(model_delay_param())
    .stateful()
}

#[cfg(test)]
mod tests {
    use super::*;
    use spinet_engine::harness::Harness;
    use spinet_engine::kind::ParamValue::{List, Number};

    fn close(a: f64, b: f64) {
        assert!((a - b).abs() < 1e-9, "{a} != {b}");
    }

    fn step(h: &mut Harness, x: f64, f: f64) {
        h.set("x", x);
        h.set("foot", f);
        h.tick();
    }

    #[test]
    fn paw_extension_steps() {
        let mut h = Harness::new(&paw_extension(), &[("threshold", Number(0.5))], 0.01).unwrap();
        h.set("foot", 0.6);
        h.tick();
        close(h.get("inhibit"), 1.0); // f_h(0.1) = 1
        h.set("foot", 0.5);
        h.tick();
        close(h.get("inhibit"), 0.0); // f_h(0) = 0
    }

    #[test]
    fn posture_integrates_symmetries() {
        let mut h = Harness::new(
            &posture_control(),
            &[("rates", List(vec![0.1, 0.2, 0.3]))],
            0.1,
        )
        .unwrap();
        for (k, v) in [4.0, 1.0, 2.0, 0.0].iter().enumerate() {
            h.set(&format!("f{}", k + 1), *v);
        }
        h.ticks(2);
        // A·S = 4 + 1 − 2 − 0 = 3 → L = 0.1·0.1·3 = 0.03;
        // B·S = 4 − 1 − 2 + 0 = 1 → Sw = 0.1·0.2·1 = 0.02;
        // C·S = 4 − 1 + 2 − 0 = 5 → Tw = 0.1·0.3·5 = 0.15.
        close(h.get("lunge"), 0.03);
        close(h.get("sway"), 0.02);
        close(h.get("twist"), 0.15);
        // The second update (gate still 1) already ran: L = 0.06, Tw = 0.30 now.
        h.set("twist_gate", 0.0);
        h.tick();
        close(h.get("lunge"), 0.06);
        close(h.get("twist"), 0.30);
        // Third update with C switched off: L = 0.09, Tw stays 0.30.
        h.tick();
        close(h.get("lunge"), 0.09);
        close(h.get("twist"), 0.30);
    }

    #[test]
    fn twist_am_by_hand() {
        let mut h = Harness::new(
            &twist_am(),
            &[("model_time", Number(0.1)), ("gain", Number(1.0))],
            0.1,
        )
        .unwrap();
        h.set("y_pos", 1.0);
        h.set("y_neg", 0.0);
        h.set("f1", 1.0);
        h.set("f3", 1.0);
        h.ticks(3);
        // Update 1: M+ = f_h(0 − 0.5) = 0, e+ = 0, A+ = max(0, 0 − 0.1·f_v(0)) = 0;
        //           m+ = 1 + (0 − 1)·e^{−0.1/0.1} = 1 − e^{−1} = 0.632.
        // Update 2: M+ = f_h(0.632 − 0.5) = 1; e+ = f_s(1 + 1) = 1/(1 + e^{−4·(2 − 1)})
        //           = 0.982013790037908; f_v(0) = 1/(1 + e^{−10·(0 − 1)}) = 4.5397868702e−5;
        //           A+ = 0.1·1·(0.982013790037908 − 0.000045397868702) = 0.0981968392169.
        // Output 3 shows them.
        close(h.get("expect_pos"), 1.0);
        close(h.get("error_pos"), 0.982_013_790_037_908);
        close(h.get("amp_pos"), 0.098_196_839_216_920_6);
        close(h.get("amp_neg"), 0.0); // no Tw− efference copy: M− = 0, A− clamped at 0
    }

    #[test]
    fn burst_length_am_by_hand() {
        let mut h = Harness::new(
            &burst_length_am(),
            &[
                ("threshold", Number(1.0)),
                ("rate_weight", Number(0.1)),
                ("step", Number(0.5)),
                ("initial", Number(0.01)),
            ],
            0.1,
        )
        .unwrap();
        step(&mut h, 1.0, 0.0); // first sample: ẋ = 0 → M = 0
        step(&mut h, 0.8, 0.0); // falling edge, foot off: e = f_b(0 − 1) = −1
        step(&mut h, 0.5, 0.0); // e = −1
        step(&mut h, 0.2, 2.0); // touchdown, Ṡ = 20: e = f_b(2 + 0.1·20 − 1) = +1
        close(h.get("burst_length"), 0.01); // no change inside the edge
        close(h.get("expect"), 1.0);
        step(&mut h, 0.2, 2.0); // ẋ = 0: the edge closed, ē = −1/3 → BL = 0.01 + 0.5/3
        close(h.get("error"), 1.0); // e of the last edge tick
        step(&mut h, 0.2, 2.0);
        close(h.get("burst_length"), 0.01 + 0.5 / 3.0);
        close(h.get("expect"), 0.0);
        close(h.get("error"), 0.0);
        step(&mut h, 0.2, 2.0); // one correction per edge
        close(h.get("burst_length"), 0.01 + 0.5 / 3.0);
    }

    #[test]
    fn burst_length_stays_within_its_bounds() {
        let mut h = Harness::new(
            &burst_length_am(),
            &[
                ("step", Number(0.3)),
                ("initial", Number(0.05)),
                ("maximum", Number(0.4)),
            ],
            0.1,
        )
        .unwrap();
        // Falling edges with the foot off the ground: each lengthens BL by β until the cap.
        for _ in 0..5 {
            step(&mut h, 1.0, 0.0);
            step(&mut h, 0.5, 0.0);
            step(&mut h, 0.5, 0.0);
        }
        close(h.get("burst_length"), 0.4);
        let bad = Harness::new(
            &burst_length_am(),
            &[("minimum", Number(0.5)), ("maximum", Number(0.2))],
            0.1,
        );
        assert!(bad.is_err());
    }

    #[test]
    fn phase_am_by_hand() {
        let mut h = Harness::new(
            &phase_am(),
            &[("threshold", Number(1.0)), ("step", Number(0.3))],
            0.1,
        )
        .unwrap();
        step(&mut h, 0.0, 0.0); // first sample
        step(&mut h, 0.5, 2.0); // rising, loaded: e = f_b(1) = 1
        step(&mut h, 0.8, 2.0); // rising, loaded: e = 1
        step(&mut h, 0.9, 0.0); // rising, unloaded: e = −1
        close(h.get("phase"), PI); // no change inside the edge
        step(&mut h, 0.3, 2.0); // falling: the edge closed, ē = 1/3 → Ph = π − 0.1
        step(&mut h, 0.3, 2.0);
        close(h.get("phase"), PI - 0.1);
        step(&mut h, 0.3, 2.0);
        close(h.get("phase"), PI - 0.1);
    }
}
