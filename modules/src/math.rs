//! Basic signal kinds: constants, arithmetic, integration, delays and test sources.

use spinet_engine::kind::{
    batch_of, Build, KindDecl, Module, ParamDecl, ParamType, Registry, Signals, Slot,
};
use spinet_engine::units::Dim;

pub fn register(r: &mut Registry) {
    for k in kinds() {
        r.add(k);
    }
}

pub fn kinds() -> Vec<KindDecl> {
    vec![
        constant(),
        gain(),
        sum(),
        product(),
        clamp(),
        sigmoid(),
        integrator(),
        unit_delay(),
        sine(),
        step(),
        pulse(),
        probe(),
    ]
}

/// y = c
pub fn constant() -> KindDecl {
    struct M {
        c: Slot,
        y: Slot,
    }
    impl Module for M {
        fn output(&mut self, s: &mut Signals) {
            s.set(self.y, s.get(self.c));
        }
    }
    fn new(b: &Build) -> Result<M, String> {
        Ok(M {
            c: b.param_slot("value")?,
            y: b.output("y")?,
        })
    }
    KindDecl::new("constant", "math", "A constant signal: y = value.", |b| {
        Ok(Box::new(new(b)?))
    })
    .batched(|bs| batch_of(bs, new))
    .output("y", None, "the value")
    .param(
        ParamDecl::required(
            "value",
            ParamType::Number(Dim::NONE),
            "the value (plain number)",
        )
        .bindable(),
    )
}

/// y = k·u
pub fn gain() -> KindDecl {
    struct M {
        u: Slot,
        k: Slot,
        y: Slot,
    }
    impl Module for M {
        fn output(&mut self, s: &mut Signals) {
            s.set(self.y, s.get(self.k) * s.get(self.u));
        }
    }
    fn new(b: &Build) -> Result<M, String> {
        Ok(M {
            u: b.input("u")?,
            k: b.param_slot("k")?,
            y: b.output("y")?,
        })
    }
    KindDecl::new(
        "gain",
        "math",
        "Multiplies its input by a gain: y = k·u.",
        |b| Ok(Box::new(new(b)?)),
    )
    .batched(|bs| batch_of(bs, new))
    .input("u", None, "input")
    .output("y", None, "k·u")
    .param(ParamDecl::number("k", Dim::NONE, 1.0, "gain").bindable())
}

/// y = Σ u_i + bias
pub fn sum() -> KindDecl {
    struct M {
        u: Vec<Slot>,
        bias: Slot,
        y: Slot,
    }
    impl Module for M {
        fn output(&mut self, s: &mut Signals) {
            s.set(self.y, s.sum(&self.u) + s.get(self.bias));
        }
    }
    fn new(b: &Build) -> Result<M, String> {
        Ok(M {
            u: b.inputs_of("u")?.to_vec(),
            bias: b.param_slot("bias")?,
            y: b.output("y")?,
        })
    }
    /// Many sums with their summand slots in one flat list (no pointer per instance).
    struct Batch {
        slots: Vec<Slot>,
        /// Per instance: end of its summands in `slots`, its bias slot, its output slot.
        ends: Vec<(usize, Slot, Slot)>,
    }
    impl Module for Batch {
        fn output(&mut self, s: &mut Signals) {
            let mut start = 0;
            for &(end, bias, y) in &self.ends {
                s.set(y, s.sum(&self.slots[start..end]) + s.get(bias));
                start = end;
            }
        }
    }
    fn batch(bs: &[Build]) -> Result<Box<dyn Module>, String> {
        let mut b = Batch {
            slots: Vec::new(),
            ends: Vec::with_capacity(bs.len()),
        };
        for m in bs.iter().map(new) {
            let m = m?;
            b.slots.extend(&m.u);
            b.ends.push((b.slots.len(), m.bias, m.y));
        }
        Ok(Box::new(b))
    }
    KindDecl::new(
        "sum",
        "math",
        "Adds every connected input and a bias: y = Σ u_i + bias.",
        |b| Ok(Box::new(new(b)?)),
    )
    .batched(batch)
    .inputs_many("u", None, "summands (any number of connections)")
    .output("y", None, "the sum")
    .param(ParamDecl::number("bias", Dim::NONE, 0.0, "added to the sum").bindable())
}

/// y = Π u_i
pub fn product() -> KindDecl {
    struct M {
        u: Vec<Slot>,
        y: Slot,
    }
    impl Module for M {
        fn output(&mut self, s: &mut Signals) {
            let p = self.u.iter().map(|&u| s.get(u)).product();
            s.set(self.y, p);
        }
    }
    fn new(b: &Build) -> Result<M, String> {
        Ok(M {
            u: b.inputs_of("u")?.to_vec(),
            y: b.output("y")?,
        })
    }
    KindDecl::new(
        "product",
        "math",
        "Multiplies every connected input: y = Π u_i (1 with none).",
        |b| Ok(Box::new(new(b)?)),
    )
    .batched(|bs| batch_of(bs, new))
    .inputs_many("u", None, "factors (any number of connections)")
    .output("y", None, "the product")
}

/// y = min(max(u, lo), hi)
pub fn clamp() -> KindDecl {
    struct M {
        u: Slot,
        lo: Slot,
        hi: Slot,
        y: Slot,
    }
    impl Module for M {
        fn output(&mut self, s: &mut Signals) {
            let (lo, hi) = (s.get(self.lo), s.get(self.hi));
            // max-then-min keeps a well-defined result even if lo > hi.
            s.set(self.y, s.get(self.u).max(lo).min(hi));
        }
    }
    fn new(b: &Build) -> Result<M, String> {
        Ok(M {
            u: b.input("u")?,
            lo: b.param_slot("min")?,
            hi: b.param_slot("max")?,
            y: b.output("y")?,
        })
    }
    KindDecl::new("clamp", "math", "Limits its input to [min, max].", |b| {
        Ok(Box::new(new(b)?))
    })
    .batched(|bs| batch_of(bs, new))
    .input("u", None, "input")
    .output("y", None, "min(max(u, min), max)")
    .param(ParamDecl::number("min", Dim::NONE, 0.0, "lower limit").bindable())
    .param(ParamDecl::number("max", Dim::NONE, 1.0, "upper limit").bindable())
}

/// y = 1 / (1 + e^{−slope·(u − threshold)})
pub fn sigmoid() -> KindDecl {
    struct M {
        u: Slot,
        th: Slot,
        slope: Slot,
        y: Slot,
    }
    impl Module for M {
        fn output(&mut self, s: &mut Signals) {
            let x = s.get(self.slope) * (s.get(self.u) - s.get(self.th));
            s.set(self.y, 1.0 / (1.0 + (-x).exp()));
        }
    }
    fn new(b: &Build) -> Result<M, String> {
        Ok(M {
            u: b.input("u")?,
            th: b.param_slot("threshold")?,
            slope: b.param_slot("slope")?,
            y: b.output("y")?,
        })
    }
    KindDecl::new(
        "sigmoid",
        "math",
        "Logistic function: y = 1 / (1 + exp(−slope·(u − threshold))).",
        |b| Ok(Box::new(new(b)?)),
    )
    .batched(|bs| batch_of(bs, new))
    .input("u", None, "input")
    .output("y", None, "in (0, 1)")
    .param(ParamDecl::number("threshold", Dim::NONE, 0.0, "input at which y = 0.5").bindable())
    .param(ParamDecl::number("slope", Dim::NONE, 1.0, "steepness").bindable())
}

/// y(t+dt) = y(t) + dt·(k·u(t)), y(0) = initial.
pub fn integrator() -> KindDecl {
    struct M {
        u: Slot,
        k: Slot,
        y: Slot,
        state: f64,
        dt: f64,
    }
    impl Module for M {
        fn output(&mut self, s: &mut Signals) {
            s.set(self.y, self.state);
        }
        fn update(&mut self, s: &mut Signals) {
            self.state += self.dt * s.get(self.k) * s.get(self.u);
        }
    }
    fn new(b: &Build) -> Result<M, String> {
        Ok(M {
            u: b.input("u")?,
            k: b.param_slot("k")?,
            y: b.output("y")?,
            state: b.number("initial")?,
            dt: b.dt,
        })
    }
    KindDecl::new(
        "integrator",
        "math",
        "Forward-Euler integrator: y is the state; each tick state += dt·k·u. Breaks cycles.",
        |b| Ok(Box::new(new(b)?)),
    )
    .batched(|bs| batch_of(bs, new))
    .input("u", None, "rate of change (per second, times k)")
    .output("y", None, "the integral")
    .param(ParamDecl::number("k", Dim::NONE, 1.0, "gain on the input").bindable())
    .param(ParamDecl::number("initial", Dim::NONE, 0.0, "y at t = 0"))
    .stateful()
}

/// y(t) = u(t − dt), y(0) = initial.
pub fn unit_delay() -> KindDecl {
    struct M {
        u: Slot,
        y: Slot,
        state: f64,
    }
    impl Module for M {
        fn output(&mut self, s: &mut Signals) {
            s.set(self.y, self.state);
        }
        fn update(&mut self, s: &mut Signals) {
            self.state = s.get(self.u);
        }
    }
    fn new(b: &Build) -> Result<M, String> {
        Ok(M {
            u: b.input("u")?,
            y: b.output("y")?,
            state: b.number("initial")?,
        })
    }
    KindDecl::new(
        "unit_delay",
        "math",
        "Delays its input by one step: y(t) = u(t − dt). Breaks cycles.",
        |b| Ok(Box::new(new(b)?)),
    )
    .batched(|bs| batch_of(bs, new))
    .input("u", None, "input")
    .output("y", None, "the input of the previous step")
    .param(ParamDecl::number("initial", Dim::NONE, 0.0, "y at t = 0"))
    .stateful()
}

/// y = offset + A·sin(2π f t + φ)
pub fn sine() -> KindDecl {
    struct M {
        a: Slot,
        f: Slot,
        phase: f64,
        offset: f64,
        y: Slot,
    }
    impl Module for M {
        fn output(&mut self, s: &mut Signals) {
            let w = std::f64::consts::TAU * s.get(self.f);
            s.set(
                self.y,
                self.offset + s.get(self.a) * (w * s.time + self.phase).sin(),
            );
        }
    }
    KindDecl::new(
        "sine",
        "math",
        "Sine source: y = offset + amplitude·sin(2π·frequency·t + phase).",
        |b| {
            Ok(Box::new(M {
                a: b.param_slot("amplitude")?,
                f: b.param_slot("frequency")?,
                phase: b.number("phase")?,
                offset: b.number("offset")?,
                y: b.output("y")?,
            }))
        },
    )
    .output("y", None, "the sine")
    .param(ParamDecl::number("amplitude", Dim::NONE, 1.0, "peak value").bindable())
    .param(ParamDecl::number("frequency", Dim::FREQUENCY, 1.0, "frequency (Hz)").bindable())
    .param(ParamDecl::number(
        "phase",
        Dim::ANGLE,
        0.0,
        "phase at t = 0",
    ))
    .param(ParamDecl::number(
        "offset",
        Dim::NONE,
        0.0,
        "added to the sine",
    ))
}

/// y = before for t < at, after from then on.
pub fn step() -> KindDecl {
    struct M {
        at: f64,
        before: f64,
        after: f64,
        y: Slot,
    }
    impl Module for M {
        fn output(&mut self, s: &mut Signals) {
            s.set(
                self.y,
                if s.time < self.at {
                    self.before
                } else {
                    self.after
                },
            );
        }
    }
    KindDecl::new(
        "step",
        "math",
        "Step source: `before` until time `at`, `after` from then on.",
        |b| {
            Ok(Box::new(M {
                at: b.number("at")?,
                before: b.number("before")?,
                after: b.number("after")?,
                y: b.output("y")?,
            }))
        },
    )
    .output("y", None, "the step")
    .param(ParamDecl::number("at", Dim::TIME, 0.0, "time of the step"))
    .param(ParamDecl::number("before", Dim::NONE, 0.0, "value before"))
    .param(ParamDecl::number("after", Dim::NONE, 1.0, "value after"))
}

/// Rectangular pulse train.
pub fn pulse() -> KindDecl {
    struct M {
        period: f64,
        width: f64,
        delay: f64,
        amplitude: f64,
        y: Slot,
    }
    impl Module for M {
        fn output(&mut self, s: &mut Signals) {
            let t = s.time - self.delay;
            // Times are tick·dt, so edges land a few ulps either side: round them to the edge.
            let eps = 1e-9 * self.period;
            let mut r = t.rem_euclid(self.period);
            if self.period - r < eps {
                r = 0.0;
            }
            let on = t > -eps && r < self.width - eps;
            s.set(self.y, if on { self.amplitude } else { 0.0 });
        }
    }
    fn build(b: &Build) -> Result<Box<dyn Module>, String> {
        let period = b.number("period")?;
        if period <= 0.0 {
            return Err("`period` must be positive".into());
        }
        Ok(Box::new(M {
            period,
            width: b.number("width")?,
            delay: b.number("delay")?,
            amplitude: b.number("amplitude")?,
            y: b.output("y")?,
        }))
    }
    KindDecl::new(
        "pulse",
        "math",
        "Pulse train: `amplitude` for `width` at the start of every `period`, after `delay`; else 0.",
        build,
    )
    .output("y", None, "the pulses")
    .param(ParamDecl::number("period", Dim::TIME, 1.0, "time between pulse starts"))
    .param(ParamDecl::number("width", Dim::TIME, 0.5, "pulse length"))
    .param(ParamDecl::number("delay", Dim::TIME, 0.0, "time of the first pulse"))
    .param(ParamDecl::number("amplitude", Dim::NONE, 1.0, "value during a pulse"))
}

/// Watches a signal and reports its final value, mean, minimum and maximum at the end of a run
/// (in `spinet run`'s report), from time `from` on.
/// Running statistics of a measured value: what `probe` and `event_lag` report.
pub struct Stats {
    n: u64,
    sum: f64,
    min: f64,
    max: f64,
    last: f64,
}

impl Stats {
    pub fn new() -> Self {
        Stats {
            n: 0,
            sum: 0.0,
            min: f64::INFINITY,
            max: f64::NEG_INFINITY,
            last: f64::NAN,
        }
    }
    pub fn add(&mut self, v: f64) {
        self.last = v;
        self.n += 1;
        self.sum += v;
        self.min = self.min.min(v);
        self.max = self.max.max(v);
    }
    pub fn count(&self) -> u64 {
        self.n
    }
    /// (mean, min, max), or None before the first value.
    pub fn mean_min_max(&self) -> Option<(f64, f64, f64)> {
        (self.n > 0).then(|| (self.sum / self.n as f64, self.min, self.max))
    }
    /// `final`, `mean`, `min`, `max`; nothing before the first value.
    pub fn report(&self, out: &mut dyn FnMut(&str, f64)) {
        if let Some((mean, min, max)) = self.mean_min_max() {
            out("final", self.last);
            out("mean", mean);
            out("min", min);
            out("max", max);
        }
    }
}

impl Default for Stats {
    fn default() -> Self {
        Stats::new()
    }
}

pub fn probe() -> KindDecl {
    struct M {
        u: Slot,
        from: f64,
        stats: Stats,
    }
    impl Module for M {
        fn output(&mut self, _s: &mut Signals) {}
        fn update(&mut self, s: &mut Signals) {
            if s.time + 1e-12 >= self.from {
                self.stats.add(s.get(self.u));
            }
        }
        fn report(&self, out: &mut dyn FnMut(&str, f64)) {
            self.stats.report(out);
        }
    }
    KindDecl::new(
        "probe",
        "math",
        "Reports a signal's final value, mean, minimum and maximum at the end of a run.",
        |b| {
            Ok(Box::new(M {
                u: b.input("u")?,
                from: b.number("from")?,
                stats: Stats::new(),
            }))
        },
    )
    .input("u", None, "the signal to watch")
    .param(ParamDecl::number(
        "from",
        Dim::TIME,
        0.0,
        "ignore the signal before this time",
    ))
    .stateful()
}

#[cfg(test)]
mod tests {
    use super::*;
    use spinet_engine::harness::Harness;
    use spinet_engine::kind::ParamValue::Number as N;

    #[test]
    fn arithmetic() {
        let mut h = Harness::with_many(&sum(), &[("bias", N(0.5))], &[("u", 3)], 0.01).unwrap();
        h.set("u.0", 1.0);
        h.set("u.1", 2.0);
        h.set("u.2", -4.0);
        h.tick();
        assert_eq!(h.get("y"), -0.5);

        let mut h = Harness::with_many(&product(), &[], &[("u", 2)], 0.01).unwrap();
        h.set("u.0", 3.0);
        h.set("u.1", -2.0);
        h.tick();
        assert_eq!(h.get("y"), -6.0);

        let mut h = Harness::new(&clamp(), &[("min", N(-1.0)), ("max", N(2.0))], 0.01).unwrap();
        h.set("u", 5.0);
        h.tick();
        assert_eq!(h.get("y"), 2.0);
        h.set("u", -5.0);
        h.tick();
        assert_eq!(h.get("y"), -1.0);
    }

    #[test]
    fn sigmoid_is_half_at_threshold() {
        let mut h = Harness::new(
            &sigmoid(),
            &[("threshold", N(2.0)), ("slope", N(3.0))],
            0.01,
        )
        .unwrap();
        h.set("u", 2.0);
        h.tick();
        assert_eq!(h.get("y"), 0.5);
        h.set("u", 3.0);
        h.tick();
        // 1 / (1 + e^-3) = 0.952574...
        assert!((h.get("y") - 0.952_574_126_822_433_4).abs() < 1e-12);
    }

    #[test]
    fn integrator_and_delay_lag_one_step() {
        let mut h = Harness::new(&integrator(), &[("k", N(2.0))], 0.1).unwrap();
        h.set("u", 1.0);
        h.ticks(3);
        // Outputs y(2) = 2 steps of 0.1·2·1 taken before the third output.
        assert!((h.get("y") - 0.4).abs() < 1e-12);

        let mut h = Harness::new(&unit_delay(), &[("initial", N(7.0))], 0.1).unwrap();
        h.set("u", 1.0);
        h.tick();
        assert_eq!(h.get("y"), 7.0);
        h.set("u", 2.0);
        h.tick();
        assert_eq!(h.get("y"), 1.0);
    }

    #[test]
    fn probe_reports_final_mean_min_max_from_its_start_time() {
        let mut h = Harness::new(&probe(), &[("from", N(0.2))], 0.1).unwrap();
        // t = 0, 0.1 are ignored; 0.2, 0.3, 0.4 see 3, -1, 4.
        for v in [100.0, 100.0, 3.0, -1.0, 4.0] {
            h.set("u", v);
            h.tick();
        }
        let r = h.report();
        let get = |n: &str| r.iter().find(|(k, _)| k == n).unwrap().1;
        assert_eq!(get("final"), 4.0);
        assert_eq!(get("mean"), 2.0);
        assert_eq!(get("min"), -1.0);
        assert_eq!(get("max"), 4.0);
        assert!(Harness::new(&probe(), &[], 0.1)
            .unwrap()
            .report()
            .is_empty());
    }

    #[test]
    fn sources() {
        let mut h = Harness::new(
            &sine(),
            &[("frequency", N(1.0)), ("amplitude", N(2.0))],
            0.25,
        )
        .unwrap();
        h.tick(); // t = 0
        assert_eq!(h.get("y"), 0.0);
        h.tick(); // t = 0.25: a quarter period
        assert!((h.get("y") - 2.0).abs() < 1e-12);

        let mut h = Harness::new(&step(), &[("at", N(0.2))], 0.1).unwrap();
        h.tick();
        h.tick();
        assert_eq!(h.get("y"), 0.0);
        h.tick();
        assert_eq!(h.get("y"), 1.0);

        let mut h = Harness::new(&pulse(), &[("period", N(0.4)), ("width", N(0.1))], 0.1).unwrap();
        let mut ys = Vec::new();
        for _ in 0..6 {
            h.tick();
            ys.push(h.get("y"));
        }
        assert_eq!(ys, [1.0, 0.0, 0.0, 0.0, 1.0, 0.0]);
        assert!(Harness::new(&pulse(), &[("period", N(0.0))], 0.1).is_err());
    }
}
