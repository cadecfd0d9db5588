//! B4LC's simulated biped (seed 000, Berns & Liu: L104–L130) as a rapier3d plant: an
//! anthropomorphic humanoid of 76 kg and 1.8 m with 21 torque-driven DOF (per leg hip X/Y/Z,
//! knee Y, ankle Y/X; spine Y/X/Z; per arm shoulder X/Y, elbow Y).
//!
//! Twelve rigid segments with de Leva's (1996) masses, CoMs and inertias scaled to the seed's
//! mass and stature ([`anthro`]); multi-axis joints are chains of revolute joints through
//! light gimbal links, so each measured angle is exactly one row of the seed's joint table,
//! with its limits (rapier joint limits) and its maximum torque (the input is clamped). The
//! feet are boxes of two colliders, heel pad and forefoot, each sensed by its normal contact
//! FORCE from the solver's impulses averaged over the tick (rapier's "touching" fires early);
//! contact thresholds the foot's load with hysteresis. IMUs on the pelvis and the torso, the
//! whole-body CoM relative to each ankle, and a horizontal push on the torso's CoM. Bodies are
//! f32 (rapier3d); signals f64. Deterministic: single-threaded rapier, fixed order.
//!
//! World frame x forward, y left, z up, ground z = 0. Joint angles are right-handed about the
//! global axes of the zero posture (upright, arms hanging), the seed's table's convention
//! (docs/b4lc-research.md §1.1): knee + = flexion, hip Y − = flexion, ankle Y + = toe down,
//! elbow − = flexion, shoulder X + = left arm outward. IMU pitch + = leaning forward, roll + =
//! left side up, yaw + = turned left.

pub mod anthro;
mod body;
mod gait;
mod sense;

pub use anthro::{Model, JOINTS};
pub use body::{Body, Setup, NB, NJ};
use sense::{Sensed, Track};

use spinet_engine::kind::{Build, BuildError};
use spinet_engine::prelude::*;

const GRAVITY: Dim = Dim([1, 0, -2, 0, 0]);

/// B4LC biped (seed 000 L104–L130): 76 kg, 1.8 m, 21 DOF, de Leva (1996) segments. Torque
/// input per joint (clamped to the seed's max torque; + about the joint's global axis on the
/// child), a horizontal push on the torso. Outputs joint angles and rates, heel and toe
/// forces and the foot load and contact, pelvis and trunk IMUs, the CoM relative to each
/// ankle and its velocity, the fall. Report: distance, mean speed, falls, fall time, energy,
/// max trunk pitch, CoM sway, peak torque of each joint, steps (alternating foot strikes on force),
/// step length and time (mean, sd), lateral drift; and seed 000's optimisation measures from
/// the first counted strike on (L323–L344): `cycles` (strides, two steps), `ankle_torque_cycle`
/// and `hip_torque_cycle` (Σ|τ| of ankle Y+X, hip Y+X+Z of both legs per stride, summed over
/// 10 ms ticks: 100 Hz·∫|τ|dt, N·m), `xcom_path_cycle` and `xcom_path_step` (accumulated ΔXcoM:
/// the XcoM's horizontal path per stride and per step, 10 ms samples, m), `speed_sq_error`
/// (∫(V_ref − V)²dt/T, m²/s², V_ref the `v_ref` input), `speed_dev_pct` (|mean speed − V_ref|/
/// V_ref over complete 10 s windows, %).
#[derive(Kind)]
#[kind(name = "b4lc", family = "sim", role = plant, stateful)]
pub struct B4lc {
    /// `{}`: torque on that joint (+ about its axis on the child segment, − on the parent),
    /// clamped to the seed's max
    #[input(dim = Dim::TORQUE, default = 0.0, names = [
        "tau_spine_y", "tau_spine_x", "tau_spine_z",
        "tau_l_hip_y", "tau_l_hip_x", "tau_l_hip_z", "tau_l_knee", "tau_l_ankle_y", "tau_l_ankle_x",
        "tau_l_shoulder_x", "tau_l_shoulder_y", "tau_l_elbow",
        "tau_r_hip_y", "tau_r_hip_x", "tau_r_hip_z", "tau_r_knee", "tau_r_ankle_y", "tau_r_ankle_x",
        "tau_r_shoulder_x", "tau_r_shoulder_y", "tau_r_elbow"])]
    tau: [Slot; NJ],
    /// horizontal push on the torso's CoM, world `{}` component
    #[input(dim = Dim::FORCE, default = 0.0, names = ["push_fx", "push_fy"])]
    push: [Slot; 2],
    /// the commanded walking speed V_ref, for the seed's speed measures (`speed_sq_error`,
    /// `speed_dev_pct`)
    #[input(dim = Dim::VELOCITY, default = 0.0)]
    v_ref: Slot,
    /// `{}`: joint angle (child relative to parent about the joint's axis)
    #[output(dim = Dim::ANGLE, names = [
        "q_spine_y", "q_spine_x", "q_spine_z",
        "q_l_hip_y", "q_l_hip_x", "q_l_hip_z", "q_l_knee", "q_l_ankle_y", "q_l_ankle_x",
        "q_l_shoulder_x", "q_l_shoulder_y", "q_l_elbow",
        "q_r_hip_y", "q_r_hip_x", "q_r_hip_z", "q_r_knee", "q_r_ankle_y", "q_r_ankle_x",
        "q_r_shoulder_x", "q_r_shoulder_y", "q_r_elbow"])]
    q: [Slot; NJ],
    /// `{}`: joint angular rate
    #[output(dim = Dim::ANGULAR_VELOCITY, names = [
        "w_spine_y", "w_spine_x", "w_spine_z",
        "w_l_hip_y", "w_l_hip_x", "w_l_hip_z", "w_l_knee", "w_l_ankle_y", "w_l_ankle_x",
        "w_l_shoulder_x", "w_l_shoulder_y", "w_l_elbow",
        "w_r_hip_y", "w_r_hip_x", "w_r_hip_z", "w_r_knee", "w_r_ankle_y", "w_r_ankle_x",
        "w_r_shoulder_x", "w_r_shoulder_y", "w_r_elbow"])]
    w: [Slot; NJ],
    /// `{}`: the heel pad's normal contact force, mean over the tick
    #[output(dim = Dim::FORCE, names = ["heel_l", "heel_r"])]
    heel: [Slot; 2],
    /// `{}`: the forefoot's normal contact force, mean over the tick
    #[output(dim = Dim::FORCE, names = ["toe_l", "toe_r"])]
    toe: [Slot; 2],
    /// `{}`: heel + toe
    #[output(dim = Dim::FORCE, names = ["load_l", "load_r"])]
    load: [Slot; 2],
    /// `{}`: the foot's share of both feet's load (0.5 each when neither is loaded)
    #[output(names = ["load_frac_l", "load_frac_r"])]
    load_frac: [Slot; 2],
    /// `{}`: 1 once the load exceeds `contact_on`, 0 once it drops below `contact_off`
    #[output(names = ["contact_l", "contact_r"])]
    contact: [Slot; 2],
    /// pelvis IMU `{}` (ZYX angles; yaw from the start heading)
    #[output(dim = Dim::ANGLE, names = ["pelvis_roll", "pelvis_pitch", "pelvis_yaw"])]
    pelvis: [Slot; 3],
    /// pelvis `{}`: angular velocity in the heading frame
    #[output(dim = Dim::ANGULAR_VELOCITY, names = ["pelvis_roll_rate", "pelvis_pitch_rate", "pelvis_yaw_rate"])]
    pelvis_rate: [Slot; 3],
    /// pelvis `{}`: linear acceleration in the heading frame (gravity not included)
    #[output(dim = GRAVITY, names = ["pelvis_ax", "pelvis_ay", "pelvis_az"])]
    pelvis_acc: [Slot; 3],
    /// torso IMU `{}` (ZYX angles)
    #[output(dim = Dim::ANGLE, names = ["trunk_roll", "trunk_pitch"])]
    trunk: [Slot; 2],
    /// torso `{}`: angular velocity in the pelvis heading frame
    #[output(dim = Dim::ANGULAR_VELOCITY, names = ["trunk_roll_rate", "trunk_pitch_rate"])]
    trunk_rate: [Slot; 2],
    /// `{}`: the CoM ahead of the ankle joint centre, heading frame
    #[output(dim = Dim::LENGTH, names = ["com_x_l", "com_x_r"])]
    com_x: [Slot; 2],
    /// `{}`: the CoM left of the ankle joint centre, heading frame
    #[output(dim = Dim::LENGTH, names = ["com_y_l", "com_y_r"])]
    com_y: [Slot; 2],
    /// `{}`: CoM velocity, heading frame (forward, left)
    #[output(dim = Dim::VELOCITY, names = ["com_vx", "com_vy"])]
    com_v: [Slot; 2],
    /// CoM height above the ground
    #[output(dim = Dim::LENGTH)]
    com_z: Slot,
    /// CoM forward distance from its start (world x)
    #[output(dim = Dim::LENGTH)]
    distance: Slot,
    /// 1 once the pelvis is lower than `fall_height` (latched)
    #[output]
    fallen: Slot,
    /// body height, vertex above the soles (seed: 1.8 m)
    #[param(dim = Dim::LENGTH, default = 1.8, gt = 0.5, le = 2.5)]
    stature: f64,
    /// body mass (seed: 76 kg)
    #[param(dim = Dim::MASS, default = 76.0, gt = 10.0, le = 200.0)]
    mass: f64,
    /// physics steps per tick (1 ms steps standing agree with 0.25 ms steps within 0.5 % in
    /// CoM sway and trunk pitch, docs/b4lc.md)
    #[param(default = 1, ge = 1.0, le = 1000.0)]
    substeps: usize,
    /// rapier solver iterations (TGS substeps) per physics step
    #[param(default = 4, ge = 1.0, le = 100.0)]
    solver_iterations: usize,
    /// rapier PGS sweeps per solver iteration
    #[param(default = 1, ge = 1.0, le = 200.0)]
    pgs_iterations: usize,
    /// reduced-coordinate (multibody) joints instead of impulse joints
    #[param(default = false)]
    multibody: bool,
    /// passive viscosity of every joint, solved implicitly (numerical, not from the seed)
    #[param(dim = Dim::TORQUE_PER_ANGULAR_VELOCITY, default = 0.5, ge = 0.0)]
    joint_damping: f64,
    /// foot–ground contact stiffness: natural frequency of rapier's soft contact with the
    /// ground (rapier's default 60 Hz at ζ = 10 lets a standing foot sink and roll)
    #[param(dim = Dim::FREQUENCY, default = 200.0, gt = 0.0)]
    contact_frequency: f64,
    /// foot–ground contact damping ratio
    #[param(default = 1.0, gt = 0.0)]
    contact_damping_ratio: f64,
    /// stiffness of the joint stops past each limit, per N·m of the joint's max torque (at
    /// 50/rad a joint held at its max torque rests 0.02 rad past its limit)
    #[param(default = 50.0, ge = 0.0)]
    stop_stiffness: f64,
    /// foot–ground friction coefficient μ (not in the seed; rubber sole on a floor)
    #[param(default = 0.8, ge = 0.0)]
    friction: f64,
    /// a foot is in contact above this load (≈ 7 % of body weight)
    #[param(dim = Dim::FORCE, default = 50.0, gt = 0.0)]
    contact_on: f64,
    /// and leaves contact below this load
    #[param(dim = Dim::FORCE, default = 25.0, ge = 0.0)]
    contact_off: f64,
    /// fallen when the pelvis (hip joint centres) is lower than this
    #[param(dim = Dim::LENGTH, default = 0.6)]
    fall_height: f64,
    /// gravitational acceleration
    #[param(dim = GRAVITY, default = 9.81)]
    gravity: f64,
    #[state]
    body: Body,
    #[state]
    s: Sensed,
    #[state]
    track: Track,
    #[state]
    gait: gait::Gait,
    #[state]
    time: f64,
    model: Model,
    tick_dt: f64,
    /// √(g/l), l the standing CoM height above the ankle joint centre (the XcoM's ω0)
    omega0: f64,
}

impl Module for B4lc {
    fn init(&mut self, b: &Build) -> Result<(), BuildError> {
        if self.contact_off > self.contact_on {
            return Err(b.param_error("contact_off", "need contact_off ≤ contact_on"));
        }
        self.model = Model::new(self.stature, self.mass);
        let setup = Setup {
            dt: b.dt,
            substeps: self.substeps,
            iterations: self.solver_iterations,
            pgs_iterations: self.pgs_iterations,
            friction: self.friction,
            gravity: self.gravity,
            joint_damping: self.joint_damping,
            multibody: self.multibody,
            contact_hz: self.contact_frequency,
            contact_zeta: self.contact_damping_ratio,
            stop: self.stop_stiffness,
        };
        self.body = Body::new(&self.model, &setup);
        self.tick_dt = b.dt;
        self.track = Track::default();
        self.track.fall_time = f64::NAN;
        self.sense(&[[0.0; 2]; 2]);
        // Both feet stand at the start: neither touch-down is a step.
        self.track.was_contact = [true; 2];
        self.track.last_side = 2;
        let (c, _) = self.body.com();
        self.track.com0 = [c[0], c[1]];
        self.gait = gait::Gait::default();
        let l = c[2] - f64::from(self.body.ankle(0).z);
        self.omega0 = (self.gravity.abs().max(1e-9) / l.max(1e-3)).sqrt();
        Ok(())
    }

    fn output(&mut self, s: &mut Signals) {
        let x = &self.s;
        for i in 0..NJ {
            s.set(self.q[i], x.q[i]);
            s.set(self.w[i], x.w[i]);
        }
        for side in 0..2 {
            s.set(self.heel[side], x.foot[side][0]);
            s.set(self.toe[side], x.foot[side][1]);
            s.set(self.load[side], x.foot[side][0] + x.foot[side][1]);
            s.set(self.load_frac[side], x.load_frac[side]);
            s.set(self.contact[side], f64::from(u8::from(x.contact[side])));
            s.set(self.com_x[side], x.com_ankle[side][0]);
            s.set(self.com_y[side], x.com_ankle[side][1]);
            s.set(self.com_v[side], x.com_v[side]);
        }
        for k in 0..3 {
            s.set(self.pelvis[k], x.pelvis[k]);
            s.set(self.pelvis_rate[k], x.pelvis_rate[k]);
            s.set(self.pelvis_acc[k], x.pelvis_acc[k]);
        }
        for k in 0..2 {
            s.set(self.trunk[k], x.trunk[k]);
            s.set(self.trunk_rate[k], x.trunk_rate[k]);
        }
        s.set(self.com_z, x.com[2]);
        s.set(self.distance, x.com[0] - self.track.com0[0]);
        s.set(self.fallen, f64::from(u8::from(self.track.fallen)));
    }

    fn update(&mut self, s: &mut Signals) {
        let mut tau = [0.0; NJ];
        for (i, t) in tau.iter_mut().enumerate() {
            let v = s.get(self.tau[i]);
            let max = JOINTS[i].max;
            if v.is_finite() {
                *t = v.clamp(-max, max);
                let r = v.abs() / max;
                let tr = &mut self.track;
                tr.peak[i] = tr.peak[i].max(t.abs());
                tr.peak_ratio = tr.peak_ratio.max(r);
            }
        }
        let f = self.push.map(|k| {
            let v = s.get(k);
            if v.is_finite() {
                v
            } else {
                0.0
            }
        });
        let imp = self.body.step(&tau, (f[0], f[1]));
        let dt = self.body.dt();
        self.time = s.time + dt;
        let force = imp.map(|foot| foot.map(|i| i / dt));
        self.sense(&force);
        let v_ref = s.get(self.v_ref);
        self.bookkeeping(&tau, if v_ref.is_finite() { v_ref } else { 0.0 }, dt);
    }

    fn report(&self, out: &mut dyn FnMut(&str, f64)) {
        let t = &self.track;
        let d = self.s.com[0] - t.com0[0];
        out("distance", d);
        out(
            "mean_speed",
            if self.time > 0.0 { d / self.time } else { 0.0 },
        );
        out("falls", f64::from(u8::from(t.fallen)));
        if t.fallen {
            out("fall_time", t.fall_time);
        }
        out("energy", t.energy);
        out("max_trunk_pitch_deg", t.max_trunk_pitch.to_degrees());
        out("max_pelvis_roll_deg", t.max_pelvis_roll.to_degrees());
        out("com_sway_max", t.sway_max);
        let n = t.sway_n.max(1) as f64;
        out("com_sway_rms", (t.sway_sq / n).sqrt());
        out("peak_torque_ratio", t.peak_ratio);
        out("steps", t.steps as f64);
        let (m, sd) = sense::mean_sd(t.step_n, t.step_len);
        out("step_length_mean", m);
        out("step_length_sd", sd);
        for (side, name) in ["step_length_left", "step_length_right"].iter().enumerate() {
            let n = t.side_n[side];
            out(
                name,
                if n == 0 {
                    f64::NAN
                } else {
                    t.side_len[side] / n as f64
                },
            );
        }
        let (m, sd) = sense::mean_sd(t.step_n, t.step_time);
        out("step_time_mean", m);
        out("step_time_sd", sd);
        out("lateral_drift", self.s.com[1] - t.com0[1]);
        for (i, j) in JOINTS.iter().enumerate() {
            out(&format!("peak_tau_{}", j.name), t.peak[i]);
        }
        self.gait.report(out);
    }
}

impl B4lc {
    /// One tick of physics only: the joint torques `tau` clamped at the table's maxima, no push,
    /// no sensing or gait bookkeeping (the baseline of benches/b4lc.rs).
    pub fn drive(&mut self, tau: &[f64; NJ]) {
        let tau = std::array::from_fn(|i| tau[i].clamp(-JOINTS[i].max, JOINTS[i].max));
        self.body.step(&tau, (0.0, 0.0));
    }

    /// Whether the robot has fallen (the `fallen` output).
    pub fn has_fallen(&self) -> bool {
        self.track.fallen
    }
}

#[cfg(test)]
#[path = "tests.rs"]
mod tests;
