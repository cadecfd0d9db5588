//! GEO-II, Lewis's quadruped with a flexible spine (seed 002 §3.1, figures 4–5), as a rapier3d
//! plant.
//!
//! Fourteen rigid bodies: a front and a rear body half joined by a three-degree-of-freedom spine
//! (a spherical joint whose twist, pitch and yaw axes are servo-driven), and per leg a thigh, a
//! shank and a ball foot on a sprung, damped pad along the shank (`paw_stiffness` 0: the ball
//! is rigid on the shank and there are ten). Hips and knees are revolute joints in the sagittal
//! plane. Every joint is a model-aircraft position servo: a rapier joint motor in position mode,
//! force-based, with a stiffness (the servo's proportional band), a damping (its no-load speed)
//! and a torque limit (its stall torque), all solved inside the constraint solver. Each foot has a
//! pressure sensor: the normal contact force of the foot–ground pair, from the solver's impulses,
//! averaged over the tick (not rapier's "touching" flag); `contact<i>` thresholds it with
//! hysteresis. A gyroscope on the body gives roll (mean of the two halves) and roll rate.
//!
//! Legs are numbered as in seed 002 (§2.4.1, figure 4): 1 front-left, 2 front-right, 3 rear-right,
//! 4 rear-left, so 1–3 and 2–4 are the diagonals. World frame: x forward, y left, z up, ground at
//! z = 0. Angles: hip positive swings the foot forward (protraction), 0 = thigh perpendicular to
//! the body; knee positive flexes (the foot moves backward and up, as a human knee), 0 = straight.
//! A positive spine twist rolls the front half left-side-up relative to the rear half, which lifts
//! feet 1 and 3: the Tw+ direction of the twist adaptive module.
//!
//! Servo trims (`trim`, `trim_seed`) offset every servo's zero by a seeded uniform random angle:
//! the "random starting condition" of seed 002 §3.2.1, reproducible. A payload (`payload` input,
//! kg) is added to the front half's mass over the front legs while the input is non-zero.
//! Bodies are f32 (rapier3d); signals are f64. Deterministic: single-threaded rapier, fixed order.

mod body;
mod figures;
mod measure;

pub use body::{Body, Geometry, Paw, Servo};
use measure::{Sensed, Track, Window};

use rapier3d::prelude::{JointAxis, Real};
use spinet_engine::kind::{Build, BuildError};
use spinet_engine::prelude::*;
use std::f64::consts::PI;

const DEG: f64 = PI / 180.0;
const KGF_CM: f64 = 0.098_066_5;

const STIFFNESS: Dim = Dim::TORQUE_PER_ANGLE; // N·m/rad
const DAMPING: Dim = Dim::TORQUE_PER_ANGULAR_VELOCITY; // N·m·s/rad
const PAD_STIFFNESS: Dim = Dim([0, 1, -2, 0, 0]); // N/m
const PAD_DAMPING: Dim = Dim([0, 1, -1, 0, 0]); // N·s/m
const GRAVITY: Dim = Dim([1, 0, -2, 0, 0]);

/// Per leg: front (true) or rear half, and the side (+1 left, −1 right).
const LEGS: [(bool, f64); 4] = [(true, 1.0), (true, -1.0), (false, -1.0), (false, 1.0)];

/// Model-aircraft servo figures used as defaults (see `docs/geo2.md`): a standard-size servo of
/// 3.2 kgf·cm stall torque at 4.8 V and 0.19 s/60° no-load speed.
pub mod servo {
    use super::{DEG, KGF_CM};
    pub const STALL: f64 = 6.0 * KGF_CM;
    pub const NO_LOAD: f64 = 60.0 * DEG / 0.19;
    /// Full torque at 6° of position error (the servo's proportional band).
    pub const STIFFNESS: f64 = STALL / (6.0 * DEG);
    /// Damping so that the speed under the motor alone saturates near the no-load speed.
    pub const DAMPING: f64 = STALL / NO_LOAD;
    /// The spine carries the diagonal load transfer of the whole body: a geared high-torque
    /// servo of 15 kgf·cm at the same speed, full torque at 2°.
    pub const SPINE_STALL: f64 = 15.0 * KGF_CM;
    pub const SPINE_STIFFNESS: f64 = SPINE_STALL / (2.0 * DEG);
    pub const SPINE_DAMPING: f64 = SPINE_STALL / NO_LOAD;
}

use servo::{SPINE_DAMPING, SPINE_STALL, SPINE_STIFFNESS, STALL};

/// GEO-II quadruped (seed 002 §3.1): 1.25 kg, front and rear body halves joined by a
/// servo-driven 3-DOF spine (twist, pitch, yaw), four legs with hip and knee position
/// servos (rapier motors: stiffness, damping, stall torque), ball feet on compliant pads with
/// force-measured pressure sensors, a roll gyroscope. Legs 1 front-left, 2 front-right,
/// 3 rear-right, 4 rear-left. Hip + = foot forward, knee + = flexed, twist + = front half left
/// side up (unloads feet 1 and 3). Inputs are servo position commands; `payload` (kg) loads the
/// front half. Report: distance, path length, heading and speed from the body's
/// displacement, time until walking, falls, how far the loaded feet slid, foot-force
/// imbalance in the `windows`.
#[derive(Kind)]
#[kind(name = "geo2", family = "sim", role = plant, stateful, figures = figures::draw)]
pub struct Geo2 {
    /// hip servo command `{}` (+ = foot forward)
    #[input(dim = Dim::ANGLE, names = ["hip1", "hip2", "hip3", "hip4"])]
    hip: [Slot; 4],
    /// knee servo command `{}` (+ = flexed)
    #[input(dim = Dim::ANGLE, names = ["knee1", "knee2", "knee3", "knee4"])]
    knee: [Slot; 4],
    /// spine command `{}` (twist + lifts feet 1 and 3; pitch + = front half nose up; yaw + =
    /// front half turned left)
    #[input(dim = Dim::ANGLE, default = 0.0, names = ["spine_twist", "spine_pitch", "spine_yaw"])]
    spine: [Slot; 3],
    /// payload on the front half over the front legs (kg)
    #[input(dim = Dim::MASS, default = 0.0)]
    payload: Slot,
    /// foot pressure `{}`: normal contact force, mean over the tick
    #[output(dim = Dim::FORCE, names = ["f1", "f2", "f3", "f4"])]
    f: [Slot; 4],
    /// foot contact `{}` (1/0), force above `contact_force` (off below half of it)
    #[output(names = ["contact1", "contact2", "contact3", "contact4"])]
    contact: [Slot; 4],
    /// measured hip angle `{}`
    #[output(dim = Dim::ANGLE, names = ["hip_angle1", "hip_angle2", "hip_angle3", "hip_angle4"])]
    hip_angle: [Slot; 4],
    /// measured knee angle `{}`
    #[output(dim = Dim::ANGLE, names = ["knee_angle1", "knee_angle2", "knee_angle3", "knee_angle4"])]
    knee_angle: [Slot; 4],
    /// body roll (gyroscope; mean of the halves, + = left side up)
    #[output(dim = Dim::ANGLE)]
    roll: Slot,
    /// body roll rate
    #[output(dim = Dim::ANGULAR_VELOCITY)]
    roll_rate: Slot,
    /// max(roll, 0): vestibular signal S_v1
    #[output(dim = Dim::ANGLE)]
    roll_pos: Slot,
    /// max(−roll, 0): vestibular signal S_v2
    #[output(dim = Dim::ANGLE)]
    roll_neg: Slot,
    /// body pitch (+ = nose up)
    #[output(dim = Dim::ANGLE)]
    pitch: Slot,
    /// measured spine twist
    #[output(dim = Dim::ANGLE)]
    twist: Slot,
    /// body centre forward displacement from the start
    #[output(dim = Dim::LENGTH)]
    x: Slot,
    /// body centre lateral displacement (+ = left)
    #[output(dim = Dim::LENGTH)]
    y: Slot,
    /// body centre height
    #[output(dim = Dim::LENGTH)]
    height: Slot,
    /// body centre forward velocity
    #[output(dim = Dim::VELOCITY)]
    vx: Slot,
    /// direction the body faces in the ground plane (+ = turned left)
    #[output(dim = Dim::ANGLE)]
    heading: Slot,
    /// forward speed over the last `walk_window`
    #[output(dim = Dim::VELOCITY)]
    speed: Slot,
    /// 1 once the speed over `walk_window` reached `walk_speed` (latched)
    #[output]
    walking: Slot,
    /// foot-force imbalance: RMS deviation of the four forces from their mean, over the mean
    #[output]
    imbalance: Slot,
    /// share of the weight on the front feet
    #[output]
    front_share: Slot,
    /// foot sliding: mean over the feet of the ground speed of a loaded foot's contact point,
    /// averaged over `walk_window` (a planted foot: 0)
    #[output(dim = Dim::VELOCITY)]
    slide: Slot,
    /// 1 once the body is too low or rolled/pitched too far (latched)
    #[output]
    fallen: Slot,
    /// physics steps per tick
    #[param(default = 4, ge = 1.0, le = 1000.0)]
    substeps: usize,
    /// rapier solver iterations per physics step
    #[param(default = 4, ge = 1.0, le = 100.0)]
    solver_iterations: usize,
    /// mass of the front body half with its two hip servos and what it carries
    #[param(dim = Dim::MASS, default = 0.40, gt = 0.0)]
    front_mass: f64,
    /// mass of the rear body half with its two hip servos and what it carries
    #[param(dim = Dim::MASS, default = 0.40, gt = 0.0)]
    rear_mass: f64,
    /// thigh mass with the knee servo
    #[param(dim = Dim::MASS, default = 0.08, gt = 0.0)]
    thigh_mass: f64,
    /// shank mass with foot and pressure sensor
    #[param(dim = Dim::MASS, default = 0.03, gt = 0.0)]
    shank_mass: f64,
    /// length of each body half (spine joint to end)
    #[param(dim = Dim::LENGTH, default = 0.13, gt = 0.0)]
    half_length: f64,
    /// lateral distance between left and right hips
    #[param(dim = Dim::LENGTH, default = 0.14, gt = 0.0)]
    width: f64,
    /// body thickness
    #[param(dim = Dim::LENGTH, default = 0.04, gt = 0.0)]
    body_height: f64,
    /// hip axis distance from the spine joint along the body
    #[param(dim = Dim::LENGTH, default = 0.10, gt = 0.0)]
    hip_offset: f64,
    /// hip to knee (seed 002 eq 4 assumes equal limb lengths)
    #[param(dim = Dim::LENGTH, default = 0.07, gt = 0.0)]
    thigh_length: f64,
    /// knee to foot centre
    #[param(dim = Dim::LENGTH, default = 0.07, gt = 0.0)]
    shank_length: f64,
    /// ball foot radius
    #[param(dim = Dim::LENGTH, default = 0.008, gt = 0.0)]
    foot_radius: f64,
    /// stiffness of the paw's pad between shank and ball foot (a soft foam foot: 4 mm under
    /// the standing 3 N; docs/geo2.md); 0 = no pad, the ball is rigid on the shank
    #[param(dim = PAD_STIFFNESS, default = 750.0, ge = 0.0)]
    paw_stiffness: f64,
    /// damping of the paw's pad
    #[param(dim = PAD_DAMPING, default = 40.0, ge = 0.0)]
    paw_damping: f64,
    /// mass of the ball foot below the pad (part of `shank_mass`)
    #[param(dim = Dim::MASS, default = 0.005, gt = 0.0)]
    paw_mass: f64,
    /// how far the pad compresses before it bottoms out
    #[param(dim = Dim::LENGTH, default = 0.01, gt = 0.0)]
    paw_travel: f64,
    /// foot–ground friction coefficient
    #[param(default = 0.8, ge = 0.0)]
    friction: f64,
    /// leg servo stiffness (stall torque over its proportional band)
    #[param(dim = STIFFNESS, default = servo::STIFFNESS, gt = 0.0)]
    servo_stiffness: f64,
    /// leg servo damping (stall torque over no-load speed)
    #[param(dim = DAMPING, default = servo::DAMPING, ge = 0.0)]
    servo_damping: f64,
    /// leg servo torque limit (stall torque)
    #[param(dim = Dim::TORQUE, default = STALL, gt = 0.0)]
    servo_torque: f64,
    /// spine servo stiffness, each axis
    #[param(dim = STIFFNESS, default = SPINE_STIFFNESS, gt = 0.0)]
    spine_stiffness: f64,
    /// spine servo damping
    #[param(dim = DAMPING, default = SPINE_DAMPING, ge = 0.0)]
    spine_damping: f64,
    /// spine servo torque limit
    #[param(dim = Dim::TORQUE, default = SPINE_STALL, gt = 0.0)]
    spine_torque: f64,
    /// hip angle of the starting pose
    #[param(dim = Dim::ANGLE, default = 20.0 * DEG)]
    initial_hip: f64,
    /// knee angle of the starting pose
    #[param(dim = Dim::ANGLE, default = 40.0 * DEG)]
    initial_knee: f64,
    /// servo trim error: each servo's zero is off by a uniform random angle in ±trim
    #[param(dim = Dim::ANGLE, default = 0.0)]
    trim: f64,
    /// seed of the trim errors
    #[param(default = 1)]
    trim_seed: i64,
    /// foot contact threshold on the normal force
    #[param(dim = Dim::FORCE, default = 0.3)]
    contact_force: f64,
    /// walking: forward speed over `walk_window` at least this
    #[param(dim = Dim::VELOCITY, default = 0.01)]
    walk_speed: f64,
    /// window of the speed and walking measure
    #[param(dim = Dim::TIME, default = 10.0, gt = 0.0, le = 3600.0)]
    walk_window: f64,
    /// window of the footfall measures (unloaded shares, step and bounce rates, lift-off
    /// phases): exponential averages; the gait drifts over minutes, so longer than the speed's
    #[param(dim = Dim::TIME, default = 60.0, gt = 0.0, le = 3600.0)]
    gait_window: f64,
    /// report the mean imbalance and front share over `window_length` before each of these
    /// times
    #[param(dim = Dim::TIME, default = vec![])]
    windows: Vec<f64>,
    /// length of each imbalance window
    #[param(dim = Dim::TIME, default = 2.0, gt = 0.0)]
    window_length: f64,
    /// gravitational acceleration
    #[param(dim = GRAVITY, default = 9.81)]
    gravity: f64,
    /// Trim errors: hips, knees, spine twist.
    trims: [f64; 9],
    /// The body centre at t = 0.
    start: [f64; 3],
    /// Ticks between the walk window's samples of x.
    sample_every: u64,
    tick_dt: f64,
    /// Per-tick decays of the averages over `walk_window` and `gait_window`.
    walk_decay: f64,
    gait_decay: f64,
    #[state]
    body: Body,
    /// What `output` writes, sensed at the end of the previous `update`.
    #[state]
    s: Sensed,
    #[state]
    track: Track,
    #[state]
    time: f64,
    /// Each foot's contact at the previous tick (lift-offs and touchdowns).
    #[state]
    was_contact: [bool; 4],
}

/// SplitMix64, for the seeded trims.
fn splitmix(state: &mut u64) -> f64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    (z >> 11) as f64 / (1u64 << 53) as f64
}

impl Module for Geo2 {
    fn init(&mut self, b: &Build) -> Result<(), BuildError> {
        let g = Geometry {
            half_mass: [self.rear_mass, self.front_mass],
            thigh_mass: self.thigh_mass,
            shank_mass: self.shank_mass,
            half_len: self.half_length,
            width: self.width,
            body_h: self.body_height,
            hip_off: self.hip_offset,
            thigh_len: self.thigh_length,
            shank_len: self.shank_length,
            foot_r: self.foot_radius,
            paw: Paw {
                k: self.paw_stiffness,
                c: self.paw_damping,
                mass: self.paw_mass,
                travel: self.paw_travel,
            },
            friction: self.friction,
            hip0: self.initial_hip,
            knee0: self.initial_knee,
        };
        if g.paw.k > 0.0 && g.paw.mass >= g.shank_mass {
            return Err(b.param_error("paw_mass", "`paw_mass` must be less than `shank_mass`"));
        }
        if g.hip_off > g.half_len {
            return Err(b.param_error("hip_offset", "`hip_offset` must not exceed `half_length`"));
        }
        let leg_servo = Servo {
            k: self.servo_stiffness as Real,
            c: self.servo_damping as Real,
        };
        let spine_servo = Servo {
            k: self.spine_stiffness as Real,
            c: self.spine_damping as Real,
        };
        let trim_amp = self.trim.abs();
        let mut seed = self.trim_seed as u64;
        for t in &mut self.trims {
            *t = trim_amp * (2.0 * splitmix(&mut seed) - 1.0);
        }
        let sample_every = ((0.1 / b.dt).round() as u64).max(1);
        let samples = (self.walk_window / (sample_every as f64 * b.dt))
            .round()
            .max(1.0) as usize;
        let mut windows: Vec<Window> = self
            .windows
            .iter()
            .map(|&end| Window {
                end,
                ..Window::default()
            })
            .collect();
        windows.sort_by(|a, b| a.end.total_cmp(&b.end));
        self.body = Body::new(
            &g,
            self.gravity,
            b.dt,
            self.substeps,
            self.solver_iterations,
            leg_servo,
            spine_servo,
            self.servo_torque,
            self.spine_torque,
        );
        self.tick_dt = b.dt;
        self.sample_every = sample_every;
        self.walk_decay = (-b.dt / self.walk_window).exp();
        self.gait_decay = (-b.dt / self.gait_window).exp();
        self.track = Track {
            ring: vec![0.0; samples + 1],
            windows,
            fall_time: f64::NAN,
            steps: measure::Steps {
                lifted_at: [f64::NAN; 4],
                ref_lift: f64::NAN,
                ..Default::default()
            },
            ..Track::default()
        };
        self.sense(&[0.0; 4]);
        self.start = self.s.pos;
        self.s.pos = [0.0; 3];
        self.sense(&[0.0; 4]);
        Ok(())
    }

    fn output(&mut self, s: &mut Signals) {
        for i in 0..4 {
            s.set(self.f[i], self.s.force[i]);
            s.set(self.contact[i], if self.s.contact[i] { 1.0 } else { 0.0 });
            s.set(self.hip_angle[i], self.s.hip[i]);
            s.set(self.knee_angle[i], self.s.knee[i]);
        }
        s.set(self.roll, self.s.roll);
        s.set(self.roll_rate, self.s.roll_rate);
        s.set(self.roll_pos, self.s.roll.max(0.0));
        s.set(self.roll_neg, (-self.s.roll).max(0.0));
        s.set(self.pitch, self.s.pitch);
        s.set(self.twist, self.s.twist);
        s.set(self.x, self.s.pos[0]);
        s.set(self.y, self.s.pos[1]);
        s.set(self.height, self.s.pos[2]);
        s.set(self.vx, self.s.vx);
        s.set(self.heading, self.s.heading);
        s.set(self.speed, self.track.speed);
        s.set(
            self.walking,
            if self.track.walk_time.is_some() {
                1.0
            } else {
                0.0
            },
        );
        s.set(self.imbalance, self.s.imbalance);
        s.set(self.front_share, self.s.front_share);
        s.set(self.slide, self.track.slide_avg);
        s.set(self.fallen, if self.track.fallen { 1.0 } else { 0.0 });
    }

    fn update(&mut self, s: &mut Signals) {
        let cmd = |v: f64| if v.is_finite() { v } else { 0.0 };
        let (lk, lc) = (self.body.leg_servo.k, self.body.leg_servo.c);
        for i in 0..4 {
            // A trim is a leg-length error: the knee's zero is off, the hip's by half of it,
            // so the foot stays under the hip (no internal shear between the feet).
            let hip = (cmd(s.get(self.hip[i])) + 0.5 * self.trims[4 + i]) as Real;
            let knee = (cmd(s.get(self.knee[i])) + self.trims[4 + i]) as Real;
            if let Some(j) = self
                .body
                .world
                .impulse_joints
                .get_mut(self.body.hip_j[i], false)
            {
                j.data.set_motor_position(JointAxis::AngX, hip, lk, lc);
            }
            if let Some(j) = self
                .body
                .world
                .impulse_joints
                .get_mut(self.body.knee_j[i], false)
            {
                j.data.set_motor_position(JointAxis::AngX, knee, lk, lc);
            }
        }
        let (sk, sc) = (self.body.spine_servo.k, self.body.spine_servo.c);
        let spine = [
            cmd(s.get(self.spine[0])) + self.trims[8],
            cmd(s.get(self.spine[1])),
            cmd(s.get(self.spine[2])),
        ];
        if let Some(j) = self
            .body
            .world
            .impulse_joints
            .get_mut(self.body.spine_j, false)
        {
            for (axis, &a) in [JointAxis::AngX, JointAxis::AngY, JointAxis::AngZ]
                .iter()
                .zip(spine.iter())
            {
                j.data.set_motor_position(*axis, a as Real, sk, sc);
            }
        }
        let mut current = self.track.payload;
        self.body.set_payload(s.get(self.payload), &mut current);
        self.track.payload = current;
        let impulse = self.body.step();
        self.time = s.time + self.tick_dt;
        let force = impulse.map(|i| i / self.tick_dt);
        self.sense(&force);
        self.bookkeeping();
    }

    fn report(&self, out: &mut dyn FnMut(&str, f64)) {
        let t = &self.track;
        out("distance", self.s.pos[0]);
        out("lateral", self.s.pos[1]);
        out("path", t.path);
        out("heading_deg", self.s.heading / DEG);
        out(
            "mean_speed",
            if self.time > 0.0 {
                self.s.pos[0] / self.time
            } else {
                0.0
            },
        );
        if self.time > 0.0 {
            out("path_speed", t.path / self.time);
        }
        out("speed", t.speed);
        if let Some(tw) = t.walk_time {
            out("walk_time", tw);
            if self.time > tw {
                out(
                    "speed_since_walking",
                    (self.s.pos[0] - t.walk_x) / (self.time - tw),
                );
            }
        }
        out("falls", if t.fallen { 1.0 } else { 0.0 });
        if t.fallen {
            out("fall_time", t.fall_time);
        }
        for (i, u) in t.unloaded.iter().enumerate() {
            out(&format!("unloaded{}", i + 1), *u);
        }
        // How much of the walking is stepping: the distance a loaded foot slid, per foot,
        // against the length of the body's path. A shuffle slides its feet about as far as
        // it goes; a stepping gait plants them.
        let slid = t.slid.iter().sum::<f64>() / 4.0;
        let slid_lat = t.slid_lat.iter().sum::<f64>() / 4.0;
        out("foot_slide", slid);
        out("foot_slide_lateral", slid_lat);
        if t.path > 0.05 {
            out("slide_per_distance", slid / t.path);
            out("lateral_slide_per_distance", slid_lat / t.path);
        }
        // The footfall pattern over the last `gait_window`: when each foot lifts off in foot
        // 1's cycle. A trot: 1–3 and 2–4 together (lag 0), left and right half a cycle apart.
        let st = &t.steps;
        for i in 0..4 {
            out(&format!("step_rate{}", i + 1), st.step_rate[i]);
            out(&format!("bounce_rate{}", i + 1), st.bounce_rate[i]);
        }
        if st.cycle > 0.0 {
            out("cycle_time", st.cycle);
            let p: Vec<(f64, f64)> = (0..4).map(|i| st.lift_phase(i)).collect();
            for (i, (phase, sync)) in p.iter().enumerate().skip(1) {
                out(&format!("lift_phase{}", i + 1), *phase);
                out(&format!("lift_sync{}", i + 1), *sync);
            }
            out("diagonal_lag_13", p[2].0);
            out("diagonal_lag_24", measure::wrap_cycle(p[3].0 - p[1].0));
            out("lateral_lag_front", p[1].0);
            out("lateral_lag_rear", measure::wrap_cycle(p[2].0 - p[3].0));
        }
        out("max_roll_deg", t.max_roll / DEG);
        out("max_twist_deg", t.max_twist / DEG);
        for w in &t.windows {
            let at = if w.end.fract() == 0.0 {
                format!("{}", w.end as i64)
            } else {
                format!("{:.1}", w.end)
            };
            let (imb, front) = if w.n > 0 {
                (w.imb / w.n as f64, w.front / w.n as f64)
            } else {
                (f64::NAN, f64::NAN)
            };
            out(&format!("imbalance_{at}s"), imb);
            out(&format!("front_share_{at}s"), front);
        }
    }
}

#[cfg(test)]
mod tests;
