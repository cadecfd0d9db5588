//! Walking phases (seed 000, slides "Phases of Walking" and "Human-like Walking Phases"): a fixed
//! sequence of phases whose transitions are triggered by sensor events, with bilateral
//! synchronisation between the machines of the two legs.

use spinet_engine::kind::{Build, BuildError};
use spinet_engine::prelude::*;

pub fn register(r: &mut Registry) {
    r.add(PhaseMachine::decl());
}

/// Walking-phase machine (seed 000 'Phases of Walking', 'Human-like Walking Phases': a
/// fixed sequence of phases, transitions triggered by sensor events, bilateral
/// synchronisation). Phase k is left for k+1 (cyclically) when its event input e_k is
/// beyond thresholds[k] (≥ for directions[k] = +1, ≤ for −1: heel contact, load, hip
/// angle) and, if permit[k] ≥ 0, the other leg's machine is in phase permit[k]; if
/// force[k] ≥ 0 the transition happens whenever the other machine is in phase force[k],
/// event or not. A phase lasts at least `min_time`; at most one transition per tick;
/// none while ι = 0. Outputs p_k = ι in the current phase, else 0 (activities for the
/// phase's behaviors), `phase` = current index. Transitions are decided in update from
/// this tick's inputs, so two machines can be wired to each other's `phase`. A rise of
/// `reset` above 0.5 puts the machine into its `initial` phase (the entry phase, e.g. for
/// walking again after a termination), where it then goes on as from t = 0.
#[derive(Kind)]
#[kind(name = "phase_machine", family = "phase", behavior, stateful)]
pub struct PhaseMachine {
    /// event signal that ends phase k (any unit, compared with thresholds[k])
    #[input(indexed = "phases", default = 0.0)]
    e: Vec<Slot>,
    /// phase index of the other leg's machine (its `phase` output); −1 = none
    #[input(default = -1.0)]
    other: Slot,
    /// rising above 0.5: enter the `initial` phase
    #[input(default = 0.0)]
    reset: Slot,
    /// activity of phase k: ι while in it, else 0
    #[output(indexed = "phases", activity)]
    p: Vec<Slot>,
    /// index of the current phase
    #[output]
    phase: Slot,
    /// number of phases (seed 000: five)
    #[param(default = 5, ge = 1.0)]
    phases: usize,
    /// phase at t = 0
    #[param(default = 0, ge = 0.0)]
    initial: usize,
    /// per phase: the level its event signal must reach (plain numbers, in the signal's SI unit)
    #[param]
    thresholds: Vec<f64>,
    /// per phase: +1 (rise to the threshold) or −1 (fall to it); empty = all +1
    #[param(default = vec![], sign)]
    directions: Vec<f64>,
    /// per phase: the other machine's phase required to leave it, −1 = none; empty = none
    #[param(default = vec![])]
    permit: Vec<f64>,
    /// per phase: the other machine's phase that forces leaving it, −1 = none; empty = none
    #[param(default = vec![])]
    force: Vec<f64>,
    /// shortest time spent in a phase
    #[param(dim = Dim::TIME, default = 0.0, ge = 0.0)]
    min_time: f64,
    #[dt]
    dt: f64,
    permit_idx: Vec<i64>,
    force_idx: Vec<i64>,
    /// The current phase.
    #[state]
    k: usize,
    #[state]
    time_in: f64,
    #[state]
    transitions: u64,
    /// `reset` was > 0.5 in the last update (a rise is an edge).
    #[state]
    held: bool,
}

/// A per-phase list: empty means `fill` for every phase, else one entry per phase.
fn per_phase(
    b: &Build,
    v: &[f64],
    name: &str,
    n: usize,
    fill: f64,
) -> Result<Vec<f64>, BuildError> {
    match v.len() {
        0 => Ok(vec![fill; n]),
        l if l == n => Ok(v.to_vec()),
        l => Err(b.param_error(
            name,
            format!("`{name}` has {l} entries, but there are {n} phases"),
        )),
    }
}

impl Behavior for PhaseMachine {
    fn init(&mut self, b: &Build) -> Result<(), BuildError> {
        let n = self.phases;
        if self.initial >= n {
            return Err(b.param_error(
                "initial",
                format!("`initial` must be a phase index 0..{}", n - 1),
            ));
        }
        if self.thresholds.len() != n {
            return Err(b.param_error(
                "thresholds",
                format!(
                    "`thresholds` needs one value per phase ({n}), got {}",
                    self.thresholds.len()
                ),
            ));
        }
        self.directions = per_phase(b, &self.directions, "directions", n, 1.0)?;
        let idx = |v: Vec<f64>| v.into_iter().map(|x| x.round() as i64).collect();
        self.permit_idx = idx(per_phase(b, &self.permit, "permit", n, -1.0)?);
        self.force_idx = idx(per_phase(b, &self.force, "force", n, -1.0)?);
        self.k = self.initial;
        Ok(())
    }

    fn activity(&mut self, _s: &Signals, iota: f64) -> f64 {
        iota
    }

    fn transfer(&mut self, s: &mut Signals, iota: f64, _a: f64) {
        for (j, &p) in self.p.iter().enumerate() {
            s.set(p, if j == self.k { iota } else { 0.0 });
        }
        s.set(self.phase, self.k as f64);
    }

    fn update(&mut self, s: &mut Signals, iota: f64) {
        let reset = s.get(self.reset) > 0.5;
        let rose = reset && !self.held;
        self.held = reset;
        if rose {
            self.k = self.initial;
            self.time_in = 0.0;
            return;
        }
        let k = self.k;
        // The other machine's phase, rounded; NaN or negative means "none".
        let o = s.get(self.other);
        let other = if o.is_finite() && o >= -0.5 {
            o.round() as i64
        } else {
            -1
        };
        let x = s.get(self.e[k]);
        // Level semantics: the event holds while the signal is beyond the threshold in
        // the declared direction (NaN never fires).
        let event = if self.directions[k] >= 0.0 {
            x >= self.thresholds[k]
        } else {
            x <= self.thresholds[k]
        };
        let permitted = self.permit_idx[k] < 0 || self.permit_idx[k] == other;
        let forced = self.force_idx[k] >= 0 && self.force_idx[k] == other;
        if iota > 0.0 && self.time_in + 1e-12 >= self.min_time && ((event && permitted) || forced) {
            self.k = (k + 1) % self.p.len();
            self.time_in = 0.0;
            self.transitions += 1;
        } else {
            self.time_in += self.dt;
        }
    }

    fn report(&self, out: &mut dyn FnMut(&str, f64)) {
        out("transitions", self.transitions as f64);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use spinet_engine::harness::Harness;
    use spinet_engine::kind::ParamValue::{Choice, Integer, List, Number};

    fn machine(extra: &[(&str, spinet_engine::kind::ParamValue)]) -> Harness {
        // Extras first: the harness takes the first value given for a name.
        let mut p: Vec<_> = extra.to_vec();
        p.extend([
            ("phases", Integer(3)),
            ("thresholds", List(vec![1.0, 0.5, 2.0])),
            ("directions", List(vec![1.0, -1.0, 1.0])),
            ("stimulation", Choice("enabled".into())),
        ]);
        Harness::new(&PhaseMachine::decl(), &p, 0.01).unwrap()
    }

    #[test]
    fn transitions_on_sensor_events() {
        let mut h = machine(&[]);
        h.set("e1", 1.0); // phase 1 waits for e1 ≤ 0.5: not yet
        h.tick();
        assert_eq!(h.get("phase"), 0.0);
        assert_eq!((h.get("p0"), h.get("p1")), (1.0, 0.0));
        h.set("e0", 1.0); // reaches threshold 1.0 (≥): leave phase 0 in this update
        h.tick();
        assert_eq!(h.get("phase"), 0.0); // output was written before the update
        h.tick();
        assert_eq!(h.get("phase"), 1.0);
        assert_eq!((h.get("p0"), h.get("p1")), (0.0, 1.0));
        h.set("e0", 0.0);
        h.set("e1", 0.4); // falls below 0.5: phase 1 → 2
        h.ticks(2);
        assert_eq!(h.get("phase"), 2.0);
        h.set("e2", 2.5); // phase 2 → 0 (cyclic)
        h.ticks(2);
        assert_eq!(h.get("phase"), 0.0);
        assert_eq!(h.report()[1], ("transitions".to_string(), 3.0));
    }

    #[test]
    fn bilateral_permit_and_force() {
        // Leaving phase 0 needs the other leg in phase 2; phase 1 is left when the other
        // leg is in phase 0, sensor or not.
        let mut h = machine(&[
            ("permit", List(vec![2.0, -1.0, -1.0])),
            ("force", List(vec![-1.0, 0.0, -1.0])),
        ]);
        h.set("e0", 5.0);
        h.set("e1", 5.0); // never a sensor event for phase 1
        h.set("other", 1.0);
        h.ticks(3);
        assert_eq!(h.get("phase"), 0.0); // not permitted
        h.set("other", 2.0);
        h.ticks(2);
        assert_eq!(h.get("phase"), 1.0);
        h.ticks(2);
        assert_eq!(h.get("phase"), 1.0); // other still in 2, e1 = 5 > 0.5
        h.set("other", 0.0);
        h.ticks(2);
        assert_eq!(h.get("phase"), 2.0); // forced
    }

    #[test]
    fn min_time_and_activation() {
        let mut h = machine(&[("min_time", Number(0.03))]);
        h.set("e0", 1.0);
        // dt = 0.01: updates at time-in-phase 0, 0.01, 0.02 hold; the 4th (0.03) transitions.
        h.ticks(4);
        assert_eq!(h.get("phase"), 0.0);
        h.tick();
        assert_eq!(h.get("phase"), 1.0);

        let mut h = machine(&[("stimulation", Choice("auto".into()))]);
        h.set("s", 0.0);
        h.set("e0", 1.0);
        h.ticks(3);
        assert_eq!(h.get("phase"), 0.0); // ι = 0: frozen
        assert_eq!(h.get("p0"), 0.0);
    }

    #[test]
    fn a_rising_reset_enters_the_initial_phase() {
        let mut h = machine(&[("initial", Integer(1)), ("min_time", Number(0.05))]);
        h.set("e1", 0.4); // phase 1 → 2 once min_time has passed (the 6th update)
        h.ticks(7);
        assert_eq!(h.get("phase"), 2.0);
        h.set("reset", 1.0);
        h.tick(); // the rise: back to phase 1, shown from the next tick
        h.tick();
        assert_eq!(h.get("phase"), 1.0);
        assert_eq!((h.get("p1"), h.get("p2")), (1.0, 0.0));
        // Held high it is no longer a reset: phase 1's event leaves it after min_time again.
        h.ticks(5);
        assert_eq!(h.get("phase"), 1.0);
        h.tick();
        assert_eq!(h.get("phase"), 2.0);
        assert_eq!(h.report()[1], ("transitions".to_string(), 2.0));
    }

    #[test]
    fn rejects_bad_params() {
        let bad = [
            vec![("phases", Integer(3)), ("thresholds", List(vec![1.0]))],
            vec![
                ("phases", Integer(2)),
                ("thresholds", List(vec![1.0, 1.0])),
                ("initial", Integer(2)),
            ],
            vec![
                ("phases", Integer(2)),
                ("thresholds", List(vec![1.0, 1.0])),
                ("permit", List(vec![1.0])),
            ],
        ];
        for p in bad {
            assert!(Harness::new(&PhaseMachine::decl(), &p, 0.01).is_err());
        }
    }
}
