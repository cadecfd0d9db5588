use spinet_engine::prelude::*;

/// What Lock Hip is doing.
#[derive(Clone, Copy, PartialEq, Debug, Default, Choice)]
pub enum Lock {
    #[default]
    Idle,
    Brake,
    Hold,
}

/// Lock Hip reflex (seed 000 'Feedback Local Reflexes'): active when the hip angle φ
/// approaches its target, i.e. is in the zone direction·φ ≥ direction·zone_start. While
/// the leg still rotates towards the target (direction·ω > 0) it brakes with
/// τ̂_lp = −ω·K_torque; once the rotation velocity reaches 0 it holds the leg at the
/// target α̂_lp with τ = kp·(α̂_lp − φ) − kd·ω, until φ leaves the zone or ι = 0.
/// Output τ is scaled by a = ι (in the zone); `mode` = 0 idle, 1 brake, 2 hold.
#[derive(Kind)]
#[kind(name = "lock_hip", family = "reflex", behavior, stateful)]
pub struct LockHip {
    /// hip angle φ
    #[input(dim = Dim::ANGLE, feedthrough)]
    angle: Slot,
    /// hip angular velocity ω_leg
    #[input(dim = Dim::ANGULAR_VELOCITY, feedthrough)]
    omega: Slot,
    /// the hip torque
    #[output(dim = Dim::TORQUE)]
    tau: Slot,
    /// 0 idle, 1 brake, 2 hold
    #[output]
    mode: Slot,
    /// K_torque of τ̂_lp = −ω·K_torque
    #[param(dim = Dim::TORQUE_PER_ANGULAR_VELOCITY, default = 10.0, bindable)]
    k_torque: Slot,
    /// α̂_lp, the held angle
    #[param(dim = Dim::ANGLE, default = 0.0, bindable)]
    target: Slot,
    /// start of the activation zone (bindable: a walking network moves it with the target
    /// α̂_lp, so the brake acts only while the leg approaches the placement it is held at)
    #[param(dim = Dim::ANGLE, default = 0.0, bindable)]
    zone_start: Slot,
    /// +1: the zone is above zone_start (swing towards larger angles), −1: below
    #[param(default = 1.0, sign)]
    direction: f64,
    /// holding stiffness
    #[param(dim = Dim::TORQUE_PER_ANGLE, default = 100.0)]
    kp: f64,
    /// holding damping
    #[param(dim = Dim::TORQUE_PER_ANGULAR_VELOCITY, default = 10.0)]
    kd: f64,
    #[state]
    lock: Lock,
    /// This tick's mode, from `activity` to `transfer`.
    now: Lock,
}

impl LockHip {
    fn next(&self, iota: f64, zone_start: f64, phi: f64, w: f64) -> Lock {
        let dir = self.direction;
        let in_zone = dir * phi >= dir * zone_start;
        if iota <= 0.0 || !in_zone {
            return Lock::Idle;
        }
        // Still rotating towards the target (dir·ω > 0): brake; stopped or reversed: hold.
        let moving = dir * w > 0.0;
        match self.lock {
            Lock::Hold => Lock::Hold,
            _ if moving => Lock::Brake,
            _ => Lock::Hold,
        }
    }
}

impl Behavior for LockHip {
    fn activity(&mut self, s: &Signals, iota: f64) -> f64 {
        self.now = self.next(
            iota,
            s.get(self.zone_start),
            s.get(self.angle),
            s.get(self.omega),
        );
        if self.now != Lock::Idle {
            iota
        } else {
            0.0
        }
    }
    fn target_rating(&mut self, _s: &Signals, _iota: f64) -> f64 {
        f64::from(self.now != Lock::Idle)
    }
    fn transfer(&mut self, s: &mut Signals, _iota: f64, a: f64) {
        let (phi, w) = (s.get(self.angle), s.get(self.omega));
        let tau = match self.now {
            Lock::Idle => 0.0,
            Lock::Brake => -w * s.get(self.k_torque),
            Lock::Hold => self.kp * (s.get(self.target) - phi) - self.kd * w,
        };
        s.set(self.tau, a * tau);
        s.set(self.mode, self.now.index() as f64);
    }
    fn update(&mut self, s: &mut Signals, iota: f64) {
        self.lock = self.next(
            iota,
            s.get(self.zone_start),
            s.get(self.angle),
            s.get(self.omega),
        );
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
    fn brakes_then_holds() {
        let mut h = Harness::new(
            &LockHip::decl(),
            &[
                ("k_torque", Number(2.0)),
                ("zone_start", Number(0.5)),
                ("target", Number(0.6)),
                ("kp", Number(10.0)),
                ("kd", Number(1.0)),
                ("stimulation", Choice("enabled".into())),
            ],
            0.001,
        )
        .unwrap();
        let mut step = |phi: f64, w: f64| {
            h.set("angle", phi);
            h.set("omega", w);
            h.tick();
            (h.get("tau"), h.get("mode"))
        };
        // Outside the zone: nothing.
        assert_eq!(step(0.4, 1.0), (0.0, 0.0));
        // In the zone, still swinging: τ = −ω·K = −1.5·2 = −3.
        let (t, m) = step(0.55, 1.5);
        close(t, -3.0);
        assert_eq!(m, 1.0);
        // Stopped: hold, τ = 10·(0.6 − 0.58) − 1·0 = 0.2.
        let (t, m) = step(0.58, 0.0);
        close(t, 0.2);
        assert_eq!(m, 2.0);
        // Still holding although ω > 0 again: τ = 10·(0.6 − 0.59) − 1·0.1 = 0.0.
        let (t, m) = step(0.59, 0.1);
        close(t, 0.0);
        assert_eq!(m, 2.0);
        // Overshoot backwards: τ = 10·(−0.02) − 1·(−0.1) = −0.1.
        close(step(0.62, -0.1).0, -0.1);
        // Leaving the zone resets.
        assert_eq!(step(0.3, -1.0), (0.0, 0.0));
        assert_eq!(step(0.55, 1.0).1, 1.0);
    }
}
