//! What GEO-II senses after each tick (joint angles, foot forces, the gyroscope, the body's
//! position) and what it keeps track of over the run (speed, walking, the fall, sliding).

use super::{Geo2, DEG, LEGS};
use rapier3d::prelude::{Real, Rotation, Vector};
use spinet_engine::state::StateField;
use std::f64::consts::PI;

/// What `output()` writes: the world as sensed at the end of the previous `update()`.
#[derive(Clone, Copy, Default, StateField)]
pub(super) struct Sensed {
    #[state]
    pub(super) force: [f64; 4],
    #[state]
    pub(super) contact: [bool; 4],
    #[state]
    pub(super) hip: [f64; 4],
    #[state]
    pub(super) knee: [f64; 4],
    #[state]
    pub(super) roll: f64,
    #[state]
    pub(super) roll_rate: f64,
    #[state]
    pub(super) pitch: f64,
    #[state]
    pub(super) twist: f64,
    #[state]
    pub(super) pos: [f64; 3],
    #[state]
    pub(super) vx: f64,
    /// Direction the body faces in the ground plane, from rear to front half (rad, + = left).
    #[state]
    pub(super) heading: f64,
    #[state]
    pub(super) imbalance: f64,
    #[state]
    pub(super) front_share: f64,
    /// Horizontal speed of each foot's contact point while loaded (m/s), 0 when lifted.
    #[state]
    pub(super) foot_slide: [f64; 4],
    /// The part of `foot_slide` across the body's heading (m/s, unsigned).
    #[state]
    pub(super) foot_slide_lat: [f64; 4],
}

/// Mean imbalance and front share over one report window.
#[derive(Clone, Copy, Default, StateField)]
pub(super) struct Window {
    pub(super) end: f64,
    #[state]
    pub(super) imb: f64,
    #[state]
    pub(super) front: f64,
    #[state]
    pub(super) n: u64,
}

/// What the plant measures of the run: speed, walking, the fall, sliding, the path.
#[derive(Clone, Default, StateField)]
pub(super) struct Track {
    /// The payload now on the front half (kg).
    #[state]
    pub(super) payload: f64,
    // Speed over the walk window: x sampled every `sample_every` ticks into a ring.
    #[state]
    pub(super) ring: Vec<f64>,
    #[state]
    pub(super) ring_pos: usize,
    #[state]
    pub(super) ring_full: bool,
    #[state]
    pub(super) ticks: u64,
    #[state]
    pub(super) speed: f64,
    #[state]
    pub(super) walk_time: Option<f64>,
    #[state]
    pub(super) walk_x: f64,
    #[state]
    pub(super) windows: Vec<Window>,
    #[state]
    pub(super) fallen: bool,
    #[state]
    pub(super) fall_time: f64,
    #[state]
    pub(super) max_roll: f64,
    #[state]
    pub(super) max_twist: f64,
    /// Per foot: share of time off the ground, exponential average over `gait_window`.
    #[state]
    pub(super) unloaded: [f64; 4],
    /// Per foot: distance its contact point slid over the ground while loaded (m).
    #[state]
    pub(super) slid: [f64; 4],
    /// The part of `slid` across the heading (m).
    #[state]
    pub(super) slid_lat: [f64; 4],
    /// Mean sliding speed of the four feet, exponential average over `walk_window`.
    #[state]
    pub(super) slide_avg: f64,
    /// Length of the body centre's path over the ground, summed over 1 s segments so the
    /// body's vibration within a stride does not count (m), and where the last segment began.
    #[state]
    pub(super) path: f64,
    #[state]
    pub(super) path_from: [f64; 2],
    #[state]
    pub(super) steps: Steps,
}

/// A foot off the ground at least this long took a step; a shorter flight is a bounce.
pub(super) const MIN_SWING: f64 = 0.06;

/// The footfall pattern: each foot's steps and bounces, and when in foot 1's cycle each foot
/// lifts off (the gait's phase relations).
#[derive(Clone, Copy, Default, StateField)]
pub(super) struct Steps {
    /// When each foot last left the ground (s; NaN before its first lift-off).
    #[state]
    pub(super) lifted_at: [f64; 4],
    /// Steps and bounces per second, exponential averages over `gait_window`.
    #[state]
    pub(super) step_rate: [f64; 4],
    #[state]
    pub(super) bounce_rate: [f64; 4],
    /// Foot 1's last step's lift-off (s; NaN before the first) and the time since the one
    /// before (its cycle; 0 before the second).
    #[state]
    pub(super) ref_lift: f64,
    #[state]
    pub(super) cycle: f64,
    /// Per foot: mean unit vector of its lift-off phase in foot 1's cycle (cos, sin),
    /// exponential average over `gait_window`.
    #[state]
    pub(super) phase: [[f64; 2]; 4],
}

impl Steps {
    /// Foot `i` landed at `now` after lifting at `lifted_at[i]`: a step or a bounce; `window`
    /// is the averages' time constant (the rates decay per tick in `bookkeeping`).
    pub(super) fn landed(&mut self, i: usize, now: f64, window: f64) {
        let lift = self.lifted_at[i];
        if lift.is_nan() {
            return; // the first touchdown of the run
        }
        if now - lift < MIN_SWING {
            self.bounce_rate[i] += 1.0 / window;
            return;
        }
        self.step_rate[i] += 1.0 / window;
        if i == 0 {
            if !self.ref_lift.is_nan() {
                self.cycle = lift - self.ref_lift;
            }
            self.ref_lift = lift;
        }
        if self.cycle > 0.0 {
            let phi = 2.0 * PI * (lift - self.ref_lift) / self.cycle;
            let a = 1.0 - (-self.cycle / window).exp();
            let p = &mut self.phase[i];
            p[0] += a * (phi.cos() - p[0]);
            p[1] += a * (phi.sin() - p[1]);
        }
    }

    /// Foot `i`'s mean lift-off phase in foot 1's cycle, in (−½, ½] of a cycle, and how
    /// regular it is (1 = always the same phase, 0 = none).
    pub(super) fn lift_phase(&self, i: usize) -> (f64, f64) {
        let [c, s] = self.phase[i];
        (s.atan2(c) / (2.0 * PI), c.hypot(s))
    }
}

/// A phase difference in cycles, wrapped to (−½, ½].
pub(super) fn wrap_cycle(d: f64) -> f64 {
    let w = d - d.round();
    if w <= -0.5 {
        w + 1.0
    } else {
        w
    }
}

/// Angle of the rotation `q` about the unit axis `a` (twist part), in (−π, π].
fn angle_about(q: Rotation, a: Vector) -> f64 {
    let im = Vector::new(q.x, q.y, q.z);
    let mut ang = 2.0 * (im.dot(a) as f64).atan2(q.w as f64);
    if ang > PI {
        ang -= 2.0 * PI;
    } else if ang <= -PI {
        ang += 2.0 * PI;
    }
    ang
}

impl Geo2 {
    /// Read the world into `self.s`; `force` is the mean normal force of each foot.
    pub(super) fn sense(&mut self, force: &[f64; 4]) {
        let (rear, front) = (
            self.body.rot(self.body.half[0]),
            self.body.rot(self.body.half[1]),
        );
        for i in 0..4 {
            let parent = if LEGS[i].0 { front } else { rear };
            let (t, s) = (
                self.body.rot(self.body.thigh[i]),
                self.body.rot(self.body.shank[i]),
            );
            self.s.hip[i] = angle_about(parent.inverse() * t, -Vector::Y);
            self.s.knee[i] = angle_about(t.inverse() * s, Vector::Y);
            let f = force[i];
            self.s.force[i] = f;
            let on = self.s.contact[i];
            self.s.contact[i] = f > if on { 0.5 } else { 1.0 } * self.contact_force;
        }
        self.s.twist = angle_about(rear.inverse() * front, Vector::X);
        let roll_of = |q: Rotation| (q * Vector::Y).z.clamp(-1.0, 1.0).asin() as f64;
        let pitch_of = |q: Rotation| (q * Vector::X).z.clamp(-1.0, 1.0).asin() as f64;
        self.s.roll = 0.5 * (roll_of(rear) + roll_of(front));
        self.s.pitch = 0.5 * (pitch_of(rear) + pitch_of(front));
        let (br, bf) = (
            &self.body.world.bodies[self.body.half[0]],
            &self.body.world.bodies[self.body.half[1]],
        );
        self.s.roll_rate = 0.5 * (br.angvel().x + bf.angvel().x) as f64;
        let c = (br.translation() + bf.translation()) * 0.5;
        self.s.pos = [
            c.x as f64 - self.start[0],
            c.y as f64 - self.start[1],
            c.z as f64,
        ];
        self.s.vx = 0.5 * (br.linvel().x + bf.linvel().x) as f64;
        let axis = bf.translation() - br.translation();
        self.s.heading = (axis.y as f64).atan2(axis.x as f64);
        // Foot sliding: a walking foot stands still while it carries weight, a dragged foot
        // slides. The contact point is the bottom of the ball; its velocity includes the foot
        // body's rotation, so a foot rolling over the ground does not count as sliding.
        for i in 0..4 {
            self.s.foot_slide[i] = 0.0;
            self.s.foot_slide_lat[i] = 0.0;
            if self.s.contact[i] {
                let p = self.body.world.colliders[self.body.feet[i]].translation()
                    - Vector::Z * self.body.foot_r as Real;
                let v = self.body.world.bodies[self.body.foot_body[i]].velocity_at_point(p);
                self.s.foot_slide[i] = (v.x as f64).hypot(v.y as f64);
                let h = self.s.heading;
                self.s.foot_slide_lat[i] = (v.y as f64 * h.cos() - v.x as f64 * h.sin()).abs();
            }
        }
        let total: f64 = force.iter().sum();
        if total > 0.25 * self.body.weight {
            let mean = total / 4.0;
            let var: f64 = force.iter().map(|f| (f - mean) * (f - mean)).sum::<f64>() / 4.0;
            self.s.imbalance = var.sqrt() / mean;
            self.s.front_share = (force[0] + force[1]) / total;
        } else {
            self.s.imbalance = f64::NAN;
            self.s.front_share = f64::NAN;
        }
    }

    pub(super) fn bookkeeping(&mut self) {
        let start_height = self.body.start_height;
        let t = &mut self.track;
        t.ticks += 1;
        let roll = self.s.roll.abs();
        if !t.fallen {
            t.max_roll = t.max_roll.max(roll);
            t.max_twist = t.max_twist.max(self.s.twist.abs());
        }
        if !t.fallen
            && (self.s.pos[2] < 0.5 * start_height
                || roll > 45.0 * DEG
                || self.s.pitch.abs() > 45.0 * DEG)
        {
            t.fallen = true;
            t.fall_time = self.time;
        }
        if t.ticks % (10 * self.sample_every) == 0 {
            let [x, y, _] = self.s.pos;
            t.path += (x - t.path_from[0]).hypot(y - t.path_from[1]);
            t.path_from = [x, y];
        }
        if t.ticks % self.sample_every == 0 {
            let n = t.ring.len();
            t.ring[t.ring_pos] = self.s.pos[0];
            let oldest = (t.ring_pos + 1) % n;
            if t.ring_pos + 1 == n {
                t.ring_full = true;
            }
            if t.ring_full {
                let span = (n - 1) as f64 * self.sample_every as f64 * self.tick_dt;
                t.speed = (self.s.pos[0] - t.ring[oldest]) / span;
                if t.walk_time.is_none() && !t.fallen && t.speed >= self.walk_speed {
                    t.walk_time = Some(self.time);
                    t.walk_x = self.s.pos[0];
                }
            }
            t.ring_pos = oldest;
        }
        let window = self.gait_window;
        for i in 0..4 {
            let st = &mut t.steps;
            st.step_rate[i] *= self.gait_decay;
            st.bounce_rate[i] *= self.gait_decay;
            match (self.was_contact[i], self.s.contact[i]) {
                (true, false) => st.lifted_at[i] = self.time,
                (false, true) => st.landed(i, self.time, window),
                _ => {}
            }
            self.was_contact[i] = self.s.contact[i];
            let off = if self.s.contact[i] { 0.0 } else { 1.0 };
            t.unloaded[i] = off + (t.unloaded[i] - off) * self.gait_decay;
            t.slid[i] += self.s.foot_slide[i] * self.tick_dt;
            t.slid_lat[i] += self.s.foot_slide_lat[i] * self.tick_dt;
        }
        let slide = self.s.foot_slide.iter().sum::<f64>() / 4.0;
        t.slide_avg = slide + (t.slide_avg - slide) * self.walk_decay;
        let (imb, front) = (self.s.imbalance, self.s.front_share);
        if imb.is_finite() {
            for w in &mut t.windows {
                if self.time <= w.end + 1e-9 && self.time > w.end - self.window_length {
                    w.imb += imb;
                    w.front += front;
                    w.n += 1;
                }
            }
        }
    }
}
