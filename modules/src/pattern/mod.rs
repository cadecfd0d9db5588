//! Motor patterns (seed 000, slides "Design of Motor Patterns" and "Optimization of Motor
//! Patterns"): one parametrised feed-forward torque profile, triggered by stimulation.

use spinet_engine::kind::{Build, BuildError};
use spinet_engine::prelude::*;
use std::f64::consts::PI;

pub fn register(r: &mut Registry) {
    r.add(MotorPattern::decl());
}

/// The normalised profile τ̂/A of seed 000 at time `t` after the trigger, with T1, T2, T3 the
/// absolute times (from the trigger) at which the maximum starts, the maximum ends and the
/// pattern ends.
///
/// Seed 000 writes the profile twice. The first slide ("Design of Motor Patterns") has the rise
/// ½ + ½·sin(π(t/T1 − ½)), which goes 0 → 1 over [0, T1]; the second ("Optimization") writes
/// t/T1 + ½, which would jump from 1 down to 0 and contradict "T1 the starting time of maximum
/// torque". We use the first. The fall is ½ − ½·sin(π((t − T2)/(T3 − T2) − ½)): 1 → 0 on
/// [T2, T3]. Zero outside [0, T3].
pub fn profile(t: f64, t1: f64, t2: f64, t3: f64) -> f64 {
    if !(t >= 0.0) || t > t3 {
        0.0
    } else if t < t1 {
        0.5 + 0.5 * (PI * (t / t1 - 0.5)).sin()
    } else if t < t2 {
        1.0
    } else if t3 > t2 {
        0.5 - 0.5 * (PI * ((t - t2) / (t3 - t2) - 0.5)).sin()
    } else {
        // T3 = T2: the pattern ends at its maximum.
        1.0
    }
}

/// Motor pattern (seed 000 'Design of Motor Patterns'): when the activation ι rises above
/// `trigger`, plays τ = a·A·τ̂(t) for t = 0 … T3 after the trigger, with τ̂ =
/// ½ + ½·sin(π(t/T1 − ½)) on [0, T1), 1 on [T1, T2), ½ − ½·sin(π((t − T2)/(T3 − T2) − ½))
/// on [T2, T3]. T1, T2, T3 are times from the trigger (T1 start of the maximum, T2 its end,
/// T3 the end). Activity a = ι while playing, else 0 (so the torque follows ι); r = 1
/// while playing. It re-triggers only after ι has fallen to `trigger` or below.
///
/// T1–T3 are bindable, so a signal (a speed command through a fit) can retime the pattern
/// while running; each run plays the times read at its trigger, so a change mid-run never
/// cuts or stretches the profile that is playing. Driven times are put in order there
/// (T1 ≥ 0, T2 ≥ T1, T3 ≥ T2); the network's values must be ordered already (checked when it
/// is built, a driven time by its default).
#[derive(Kind)]
#[kind(name = "motor_pattern", family = "pattern", behavior, stateful)]
pub struct MotorPattern {
    /// the torque command
    #[output(dim = Dim::TORQUE)]
    tau: Slot,
    /// A (τ_max): peak torque
    #[param(dim = Dim::TORQUE, default = 1.0, bindable)]
    amplitude: Slot,
    /// T1: time of reaching the maximum
    #[param(dim = Dim::TIME, default = 0.1, ge = 0.0, bindable)]
    t1: Slot,
    /// T2: end of the maximum
    #[param(dim = Dim::TIME, default = 0.2, bindable)]
    t2: Slot,
    /// T3: end of the pattern
    #[param(dim = Dim::TIME, default = 0.3, bindable)]
    t3: Slot,
    /// ι level whose upward crossing starts the pattern
    #[param(default = 0.0, ge = 0.0, lt = 1.0)]
    trigger: f64,
    #[dt]
    dt: f64,
    #[state]
    running: bool,
    /// Ticks since the trigger.
    #[state]
    n: u64,
    #[state]
    was_above: bool,
    #[state]
    runs: u64,
    /// T1, T2, T3 of the run playing, read at its trigger.
    #[state]
    times: [f64; 3],
    /// Playing in this tick's output.
    run: bool,
    /// Ticks since the trigger, in this tick's output.
    n_now: u64,
}

impl MotorPattern {
    /// (running this tick, elapsed ticks) given this tick's activation.
    fn now(&self, iota: f64) -> (bool, u64) {
        if self.running {
            (true, self.n)
        } else if iota > self.trigger && !self.was_above {
            (true, 0)
        } else {
            (false, 0)
        }
    }
}

impl Behavior for MotorPattern {
    fn init(&mut self, b: &Build) -> Result<(), BuildError> {
        let [t1, t2, t3] = ["t1", "t2", "t3"].map(|n| b.number(n).unwrap_or(f64::NAN));
        if !(t1 <= t2 && t2 <= t3) {
            let param = if t1 > t2 { "t2" } else { "t3" };
            return Err(b.param_error(
                param,
                format!("need 0 ≤ t1 ≤ t2 ≤ t3 (got t1 = {t1} s, t2 = {t2} s, t3 = {t3} s)"),
            ));
        }
        Ok(())
    }
    fn activity(&mut self, s: &Signals, iota: f64) -> f64 {
        (self.run, self.n_now) = self.now(iota);
        if self.run && !self.running {
            // A new run: its times, in order.
            let t1 = s.get(self.t1).max(0.0);
            let t2 = s.get(self.t2).max(t1);
            self.times = [t1, t2, s.get(self.t3).max(t2)];
        }
        if self.run {
            iota
        } else {
            0.0
        }
    }
    fn target_rating(&mut self, _s: &Signals, _iota: f64) -> f64 {
        if self.run {
            1.0
        } else {
            0.0
        }
    }
    fn transfer(&mut self, s: &mut Signals, _iota: f64, a: f64) {
        let t = self.n_now as f64 * self.dt;
        let [t1, t2, t3] = self.times;
        let tau = a * s.get(self.amplitude) * profile(t, t1, t2, t3);
        s.set(self.tau, tau);
    }
    fn update(&mut self, _s: &mut Signals, iota: f64) {
        let (run, n) = self.now(iota);
        if run && !self.running {
            self.runs += 1;
        }
        self.was_above = iota > self.trigger;
        // Ticks land a few ulps either side of T3: allow a millionth of a tick.
        let next = n + 1;
        self.running = run && (next as f64 * self.dt) <= self.times[2] + 1e-6 * self.dt;
        self.n = if self.running { next } else { 0 };
    }
    fn report(&self, out: &mut dyn FnMut(&str, f64)) {
        out("runs", self.runs as f64);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use spinet_engine::harness::Harness;
    use spinet_engine::kind::ParamValue::Number;

    fn close(a: f64, b: f64) {
        assert!((a - b).abs() < 1e-9, "{a} != {b}");
    }

    #[test]
    fn profile_by_hand() {
        // T1 = 0.1, T2 = 0.3, T3 = 0.5.
        // t = 0: ½ + ½ sin(−π/2) = 0; t = 0.05: ½ + ½ sin(0) = ½; t = 0.1: 1 (hold);
        // t = 0.4: ½ − ½ sin(π(0.5 − ½)) = ½; t = 0.5: ½ − ½ sin(π/2) = 0;
        // t = 0.025: ½ + ½ sin(−π/4) = ½ − √2/4.
        close(profile(0.0, 0.1, 0.3, 0.5), 0.0);
        close(profile(0.05, 0.1, 0.3, 0.5), 0.5);
        close(profile(0.1, 0.1, 0.3, 0.5), 1.0);
        close(profile(0.4, 0.1, 0.3, 0.5), 0.5);
        close(profile(0.5, 0.1, 0.3, 0.5), 0.0);
        close(profile(0.025, 0.1, 0.3, 0.5), 0.5 - 2f64.sqrt() / 4.0);
        close(profile(0.6, 0.1, 0.3, 0.5), 0.0);
    }

    #[test]
    fn triggered_and_scaled_by_activity() {
        let mut h = Harness::new(
            &MotorPattern::decl(),
            &[
                ("amplitude", Number(2.0)),
                ("t1", Number(0.1)),
                ("t2", Number(0.3)),
                ("t3", Number(0.5)),
            ],
            0.05,
        )
        .unwrap();
        h.tick();
        close(h.get("tau"), 0.0); // s = 0: nothing
        h.set("s", 0.5);
        let mut taus = Vec::new();
        for _ in 0..13 {
            h.tick();
            taus.push(h.get("tau"));
        }
        // ι = 0.5 so τ = 0.5·2·τ̂(t) = τ̂(t), t = 0, 0.05, …: 0, ½, 1, 1, 1, 1, 1 (t = 0.3),
        // ½ + ½·… at 0.35: ½ − ½ sin(π(0.25 − ½)) = ½ + √2/4, ½ (0.4), ½ − √2/4 (0.45), 0 (0.5),
        // then stopped: 0, 0 (ι stays high, no re-trigger).
        let r = 2f64.sqrt() / 4.0;
        let want = [
            0.0,
            0.5,
            1.0,
            1.0,
            1.0,
            1.0,
            1.0,
            0.5 + r,
            0.5,
            0.5 - r,
            0.0,
            0.0,
            0.0,
        ];
        for (g, w) in taus.iter().zip(want) {
            close(*g, w);
        }
        close(h.get("a"), 0.0);
        // Drop and raise ι again: a second run starts.
        h.set("s", 0.0);
        h.tick();
        h.set("s", 1.0);
        h.ticks(2);
        close(h.get("tau"), 2.0 * 0.5); // t = 0.05: ι·A·½
        assert!(h.report().contains(&("runs".to_string(), 2.0)));
    }

    #[test]
    fn driven_times_retime_the_next_run_not_the_playing_one() {
        let p = [
            ("t1", Number(0.1)),
            ("t2", Number(0.2)),
            ("t3", Number(0.3)),
        ];
        let mut h = Harness::new(&MotorPattern::decl(), &p, 0.05).unwrap();
        h.set("s", 1.0);
        h.ticks(2); // t = 0.05: rising, ½
        close(h.get("tau"), 0.5);
        // Stretch the times while the run plays: it still ends at T3 = 0.3 s.
        h.set("t1", 0.2);
        h.set("t2", 0.4);
        h.set("t3", 0.6);
        h.ticks(5); // t = 0.1 … 0.3
        close(h.get("tau"), 0.0);
        h.tick(); // ended, ι still high: no re-trigger
        close(h.get("a"), 0.0);
        // The next run plays the new times: at t = 0.1 it is half-way up (T1 = 0.2 s).
        h.set("s", 0.0);
        h.tick();
        h.set("s", 1.0);
        h.ticks(3);
        close(h.get("tau"), 0.5);
        // Unordered driven times are put in order (T2, T3 ← T1): the run holds its maximum
        // until T1 and ends there. (A run plays to its T3 whatever ι does, so first let this
        // one end: t = 0.6 s, ten ticks on.)
        h.set("s", 0.0);
        h.ticks(11);
        close(h.get("r"), 0.0);
        h.set("t2", 0.0);
        h.set("t3", 0.0);
        h.set("s", 1.0);
        h.ticks(5); // t = 0.2 = T1 = T2 = T3: at the maximum, the last tick of the run
        close(h.get("tau"), 1.0);
        h.tick();
        close(h.get("tau"), 0.0);
    }

    #[test]
    fn rejects_unordered_times() {
        let p = [("t1", Number(0.3)), ("t2", Number(0.2))];
        assert!(Harness::new(&MotorPattern::decl(), &p, 0.01).is_err());
    }
}
