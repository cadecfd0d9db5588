//! A biped's sensed signals and gait bookkeeping (strikes, step timing, the fall, the peak
//! torque, the required friction), measured from its bodies in a rapier world: shared by the
//! `rabbit` and `rabbit_quad` plants.

use super::body::{Biped, Ground};
use rapier2d::prelude::PhysicsWorld;
use spinet_engine::prelude::*;

/// A foot counts for the friction ratio above this normal force.
const MU_LOAD: f64 = 50.0;

/// The time after a strike that `peak_torque_between_impacts` leaves out.
const IMPACT_WINDOW: f64 = 0.005;

/// What a plant outputs of one biped, sensed at the end of the previous `update`.
#[derive(Clone, Copy, Default, StateField)]
pub struct Sensed {
    #[state]
    pub q: [f64; 5],
    #[state]
    pub dq: [f64; 5],
    #[state]
    pub force: [f64; 2],
    #[state]
    pub tangential: [f64; 2],
    #[state]
    pub contact: [bool; 2],
    #[state]
    pub x: f64,
    #[state]
    pub vx: f64,
    #[state]
    pub height: f64,
    /// The stance foot's (the one that struck last) friction ratio |F_t|/F_n over the tick
    /// while loaded above 50 N, else 0: the friction the gait needs now (PI²'s μ_req feature).
    #[state]
    pub mu: f64,
    /// The largest |τ| the controller asked of the four joints in the tick, before the plant's
    /// clamp (PI²'s peak-torque feature: it still grows past the limit).
    #[state]
    pub torque: f64,
}

/// Strikes, step timing, the fall, the peak torque.
#[derive(Clone, Copy, Default, StateField)]
pub struct Gait {
    #[state]
    pub steps: u64,
    #[state]
    last_foot: usize,
    /// (time, hip x, foot x) at the first and the latest strike.
    #[state]
    first: (f64, f64, f64),
    #[state]
    last: (f64, f64, f64),
    #[state]
    pub step_speed: f64,
    #[state]
    pub fallen: bool,
    #[state]
    fall_time: f64,
    /// max |τ| applied: over the run; from the second strike on; and from the second strike
    /// on outside the `IMPACT_WINDOW` after each strike (rapier spreads an impact over a
    /// few substeps, and the controller sees the mid-impact states of that tick).
    #[state]
    peak: f64,
    #[state]
    peak_walking: f64,
    #[state]
    peak_between_impacts: f64,
    /// max |F_t|/F_n of the stance foot (the one that struck last) while loaded above 50 N,
    /// from the second strike on: in stance, and within `IMPACT_WINDOW` of the foot's
    /// touchdown (the strike or a re-contact after a bounce).
    #[state]
    mu_stance: f64,
    #[state]
    mu_impact: f64,
    /// When each foot's contact last began.
    #[state]
    touch: [f64; 2],
}

/// The thresholds of the bookkeeping.
#[derive(Clone, Copy)]
pub struct Limits {
    /// a foot touches above this normal force (and lets go below half of it)
    pub contact_force: f64,
    /// fallen when the hip is lower than this
    pub fall_height: f64,
    /// fallen when |torso angle| exceeds this
    pub fall_torso: f64,
}

/// One biped's sensed state and gait bookkeeping.
#[derive(Clone, Copy, Default, StateField)]
pub struct Tracker {
    #[state]
    pub s: Sensed,
    #[state]
    pub gait: Gait,
}

impl Tracker {
    pub fn new() -> Self {
        Tracker {
            s: Sensed::default(),
            gait: Gait {
                fall_time: f64::NAN,
                ..Default::default()
            },
        }
    }

    /// Read joints, hip and foot forces (`force`, mean normal forces of the tick) from the
    /// world; `x0` is the hip's start along the ground.
    pub fn sense(
        &mut self,
        b: &Biped,
        w: &PhysicsWorld,
        ground: &Ground,
        x0: f64,
        force: &[f64; 2],
        lim: &Limits,
    ) {
        let j = b.joints(w);
        self.s.q = j.q;
        self.s.dq = j.dq;
        let (p, v) = b.hip(w);
        let (x, h) = ground.frame(p);
        self.s.x = x - x0;
        self.s.height = h;
        self.s.vx = ground.frame(v).0;
        for (side, &f) in force.iter().enumerate() {
            self.s.force[side] = f;
            let on = self.s.contact[side];
            self.s.contact[side] = f > if on { 0.5 } else { 1.0 } * lim.contact_force;
        }
    }

    /// The torques `u` applied in the tick that starts at `time` (`demanded`: the largest |τ|
    /// asked for, before the clamp): the peaks.
    pub fn torques(&mut self, u: &[f64; 4], demanded: f64, time: f64) {
        self.s.torque = demanded;
        let peak = u.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        let g = &mut self.gait;
        g.peak = g.peak.max(peak);
        if g.steps >= 2 && !g.fallen {
            g.peak_walking = g.peak_walking.max(peak);
            if time - g.last.0 > IMPACT_WINDOW {
                g.peak_between_impacts = g.peak_between_impacts.max(peak);
            }
        }
    }

    /// After the world stepped over the tick [`start`, `end`]: sense (with each foot's summed
    /// normal and tangential contact `impulse` of the tick, `dt` long), then the touchdowns,
    /// the friction ratio, the strikes and the fall.
    #[allow(clippy::too_many_arguments)]
    pub fn stepped(
        &mut self,
        b: &Biped,
        w: &PhysicsWorld,
        ground: &Ground,
        x0: f64,
        impulse: &[(f64, f64); 2],
        (start, end, dt): (f64, f64, f64),
        lim: &Limits,
    ) {
        let before = self.s.contact;
        self.sense(
            b,
            w,
            ground,
            x0,
            &[impulse[0].0 / dt, impulse[1].0 / dt],
            lim,
        );
        self.s.tangential = impulse.map(|(_, t)| t / dt);
        let g = &mut self.gait;
        let (n, t) = impulse[g.last_foot];
        self.s.mu = if n / dt > MU_LOAD { (t / n).abs() } else { 0.0 };
        for ((touch, &now), &was) in g.touch.iter_mut().zip(&self.s.contact).zip(&before) {
            if now && !was {
                *touch = start;
            }
        }
        if g.steps >= 2 && !g.fallen {
            for (side, &(n, t)) in impulse.iter().enumerate() {
                // The stance foot only (the one that struck last): the old stance foot's
                // lift-off, a few light ticks, is no friction the gait needs.
                if side == g.last_foot && n / dt > MU_LOAD {
                    let mu = (t / n).abs();
                    if end - g.touch[side] > IMPACT_WINDOW {
                        g.mu_stance = g.mu_stance.max(mu);
                    } else {
                        g.mu_impact = g.mu_impact.max(mu);
                    }
                }
            }
        }
        let rising = [
            self.s.contact[0] && !before[0],
            self.s.contact[1] && !before[1],
        ];
        self.strikes(b, w, ground, rising, end, lim);
    }

    fn strikes(
        &mut self,
        b: &Biped,
        w: &PhysicsWorld,
        ground: &Ground,
        rising: [bool; 2],
        time: f64,
        lim: &Limits,
    ) {
        let g = &mut self.gait;
        if !g.fallen && (self.s.height < lim.fall_height || self.s.q[4].abs() > lim.fall_torso) {
            g.fallen = true;
            g.fall_time = time;
        }
        if g.fallen {
            return;
        }
        for (side, &r) in rising.iter().enumerate() {
            if !r || side == g.last_foot {
                continue;
            }
            let foot = ground.frame(b.foot(w, side)).0;
            let other = ground.frame(b.foot(w, 1 - side)).0;
            if foot <= other {
                continue; // the old stance foot scuffing, not a heel strike
            }
            g.last_foot = side;
            g.steps += 1;
            let now = (time, self.s.x, foot);
            if g.steps == 1 {
                g.first = now;
            } else if now.0 > g.last.0 {
                g.step_speed = (now.1 - g.last.1) / (now.0 - g.last.0);
            }
            g.last = now;
        }
    }

    /// The report's figures, each name prefixed by `prefix`.
    pub fn report(&self, prefix: &str, out: &mut dyn FnMut(&str, f64)) {
        let g = &self.gait;
        let mut put = |name: &str, v: f64| out(&format!("{prefix}{name}"), v);
        put("distance", self.s.x);
        put("steps", g.steps as f64);
        put("falls", f64::from(u8::from(g.fallen)));
        if g.fallen {
            put("fall_time", g.fall_time);
        }
        let n = g.steps.saturating_sub(1) as f64;
        let (dt, dx, df) = (
            g.last.0 - g.first.0,
            g.last.1 - g.first.1,
            g.last.2 - g.first.2,
        );
        let ok = n > 0.0 && dt > 0.0;
        put("speed", if ok { dx / dt } else { 0.0 });
        put("step_length", if ok { df / n } else { 0.0 });
        put("step_time", if ok { dt / n } else { 0.0 });
        put("peak_torque", g.peak);
        put("peak_torque_walking", g.peak_walking);
        put("peak_torque_between_impacts", g.peak_between_impacts);
        put("mu_required", g.mu_stance);
        put("mu_required_impact", g.mu_impact);
    }
}
