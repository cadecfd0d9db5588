use spinet_engine::kind::{Build, BuildError};
use spinet_engine::prelude::*;

/// The control law of a feedback reflex.
#[derive(Clone, Copy, PartialEq, Debug, Choice)]
pub enum Law {
    /// τ = a·e
    Linear,
    /// τ = a·L·tanh(e/L)
    Saturating,
}

/// Feedback local reflex (seed 000 'Feedback Local Reflexes': 'linear/nonlinear relation
/// between sensor data and control output'). With e = K·(target − φ) − D·ω: τ = a·e
/// (law `linear`) or τ = a·L·tanh(e/L) (law `saturating`, limit L). Activity a = ι while
/// the joint angle φ is inside [zone_min, zone_max] (the activation zone), else 0; r = 1
/// inside the zone, else 0.
#[derive(Kind)]
#[kind(name = "feedback_reflex", family = "reflex", behavior)]
pub struct FeedbackReflex {
    /// joint angle φ
    #[input(dim = Dim::ANGLE)]
    angle: Slot,
    /// joint angular velocity ω (for damping); 0 when unconnected
    #[input(dim = Dim::ANGULAR_VELOCITY, default = 0.0)]
    omega: Slot,
    /// the reflex torque
    #[output(dim = Dim::TORQUE)]
    tau: Slot,
    /// target angle
    #[param(dim = Dim::ANGLE, default = 0.0, bindable)]
    target: Slot,
    /// K, torque per rad of error
    #[param(dim = Dim::TORQUE_PER_ANGLE, default = 1.0, bindable)]
    stiffness: Slot,
    /// D, torque per rad/s
    #[param(dim = Dim::TORQUE_PER_ANGULAR_VELOCITY, default = 0.0, bindable)]
    damping: Slot,
    /// linear: τ = a·e; saturating: τ = a·L·tanh(e/L)
    #[param(default = Law::Linear)]
    law: Law,
    /// L for the saturating law
    #[param(dim = Dim::TORQUE, default = 1.0)]
    limit: f64,
    /// lower end of the activation zone (default: no limit)
    #[param(dim = Dim::ANGLE, default = -1e9)]
    zone_min: f64,
    /// upper end of the activation zone (default: no limit)
    #[param(dim = Dim::ANGLE, default = 1e9)]
    zone_max: f64,
    /// The saturation limit, if the law saturates.
    saturation: Option<f64>,
    inside: bool,
}

impl Behavior for FeedbackReflex {
    fn init(&mut self, b: &Build) -> Result<(), BuildError> {
        if !(self.zone_min <= self.zone_max) {
            return Err(b.param_error("zone_max", "need zone_min ≤ zone_max"));
        }
        if self.law == Law::Saturating {
            let l = self.limit;
            if !(l > 0.0) {
                return Err(b.param_error(
                    "limit",
                    "`limit` must be a positive torque for law `saturating`",
                ));
            }
            self.saturation = Some(l);
        }
        Ok(())
    }
    fn activity(&mut self, s: &Signals, iota: f64) -> f64 {
        let x = s.get(self.angle);
        self.inside = x >= self.zone_min && x <= self.zone_max;
        if self.inside {
            iota
        } else {
            0.0
        }
    }
    fn target_rating(&mut self, _s: &Signals, _iota: f64) -> f64 {
        f64::from(self.inside)
    }
    fn transfer(&mut self, s: &mut Signals, _iota: f64, a: f64) {
        let x = s.get(self.angle);
        let lin = s.get(self.stiffness) * (s.get(self.target) - x)
            - s.get(self.damping) * s.get(self.omega);
        let f = match self.saturation {
            None => lin,
            Some(l) => l * (lin / l).tanh(),
        };
        s.set(self.tau, if a > 0.0 { a * f } else { 0.0 });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use spinet_engine::harness::Harness;
    use spinet_engine::kind::ParamValue::{Choice, Number};

    fn close(a: f64, b: f64) {
        assert!((a - b).abs() < 1e-9, "{a} != {b}");
    }

    #[test]
    fn linear_saturating_zone() {
        let mut h = Harness::new(
            &FeedbackReflex::decl(),
            &[
                ("target", Number(0.5)),
                ("stiffness", Number(4.0)),
                ("damping", Number(1.0)),
                ("zone_min", Number(0.0)),
                ("zone_max", Number(1.0)),
                ("stimulation", Choice("enabled".into())),
            ],
            0.001,
        )
        .unwrap();
        h.set("angle", 0.25);
        h.set("omega", 0.5);
        h.tick();
        // e = 4·(0.5 − 0.25) − 1·0.5 = 0.5; a = 1.
        close(h.get("tau"), 0.5);
        close(h.get("a"), 1.0);
        h.set("angle", 1.5); // outside the zone
        h.tick();
        close(h.get("tau"), 0.0);
        close(h.get("a"), 0.0);

        let mut h = Harness::new(
            &FeedbackReflex::decl(),
            &[
                ("stiffness", Number(2.0)),
                ("law", Choice("saturating".into())),
                ("limit", Number(3.0)),
            ],
            0.001,
        )
        .unwrap();
        h.set("s", 0.5);
        h.set("angle", -1.5);
        h.tick();
        // e = 2·(0 + 1.5) = 3; τ = a·3·tanh(3/3) = 0.5·3·tanh 1 = 1.142411…
        close(h.get("tau"), 0.5 * 3.0 * 1f64.tanh());
    }
}
