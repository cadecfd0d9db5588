use spinet_engine::behavior::unit;
use spinet_engine::prelude::*;

/// Conditional stimulator for activity sequences (Finroc's conditional behavior
/// stimulator): its activity a = ι while the condition holds — `cond` > `threshold` and
/// the predecessor's activity `prev` ≥ `prev_min` — and 0 otherwise. Connect a to the
/// next behavior's s. With `latch`, once it fired it stays on until `reset` > 0.5 or
/// ι = 0 (decided in update, so the latch shows from the next tick). r = 0 when on, 1
/// while waiting.
#[derive(Kind)]
#[kind(name = "sequence_stimulator", family = "ib2c", behavior, stateful)]
pub struct SequenceStimulator {
    /// activity of the predecessor in the sequence; 1 when unconnected
    #[input(default = 1.0, activity, feedthrough)]
    prev: Slot,
    /// condition signal; 1 when unconnected
    #[input(default = 1.0, feedthrough)]
    cond: Slot,
    /// > 0.5 clears the latch
    #[input(default = 0.0)]
    reset: Slot,
    /// cond must exceed this (bindable: a network can move it, e.g. after a termination)
    #[param(default = 0.5, bindable)]
    threshold: Slot,
    /// minimal predecessor activity
    #[param(default = 0.5)]
    prev_min: f64,
    /// stay on after firing until reset
    #[param(default = true)]
    latch: bool,
    #[state]
    latched: bool,
    /// On in this tick's output (latched or firing).
    on: bool,
}

impl SequenceStimulator {
    fn fires(&self, s: &Signals) -> bool {
        s.get(self.cond) > s.get(self.threshold) && unit(s.get(self.prev)) >= self.prev_min
    }
}

impl Behavior for SequenceStimulator {
    fn activity(&mut self, s: &Signals, iota: f64) -> f64 {
        self.on = self.latched || self.fires(s);
        if self.on {
            iota
        } else {
            0.0
        }
    }
    fn target_rating(&mut self, _s: &Signals, _iota: f64) -> f64 {
        if self.on {
            0.0
        } else {
            1.0
        }
    }
    fn update(&mut self, s: &mut Signals, iota: f64) {
        if iota <= 0.0 || s.get(self.reset) > 0.5 {
            self.latched = false;
        } else if self.latch && self.fires(s) {
            self.latched = true;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use spinet_engine::harness::Harness;

    fn close(a: f64, b: f64) {
        assert!((a - b).abs() < 1e-12, "{a} != {b}");
    }

    #[test]
    fn latches_and_resets() {
        let mut h = Harness::new(&SequenceStimulator::decl(), &[], 0.001).unwrap();
        h.set("s", 0.5);
        h.set("prev", 1.0);
        h.set("cond", 0.0);
        h.tick();
        close(h.get("a"), 0.0); // condition false
        close(h.get("r"), 1.0);
        h.set("cond", 1.0);
        h.tick();
        close(h.get("a"), 0.5); // fires: a = ι = 0.5
        h.set("cond", 0.0);
        h.tick();
        close(h.get("a"), 0.5); // latched
        h.set("reset", 1.0);
        h.tick(); // still latched in this output, cleared in update
        h.set("reset", 0.0);
        h.tick();
        close(h.get("a"), 0.0);
    }

    #[test]
    fn a_driven_threshold_moves_the_condition() {
        let mut h = Harness::new(&SequenceStimulator::decl(), &[], 0.001).unwrap();
        h.set("s", 1.0);
        h.set("cond", 0.7);
        h.tick();
        close(h.get("a"), 1.0); // 0.7 > the default 0.5
        h.set("reset", 1.0);
        h.set("threshold", 0.8);
        h.tick(); // cleared in this update; 0.7 no longer exceeds 0.8
        h.set("reset", 0.0);
        h.tick();
        close(h.get("a"), 0.0);
        h.set("threshold", 0.6);
        h.tick();
        close(h.get("a"), 1.0);
    }
}
