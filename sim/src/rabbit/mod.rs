//! RABBIT, the 5-link planar point-footed biped of Chevallereau, Grizzle et al. (IEEE Control
//! Systems Magazine 2003; Westervelt et al., *Feedback Control of Dynamic Bipedal Robot
//! Locomotion*, 2007), as the seed 001 (Anjidani) uses it, as a rapier2d plant.
//!
//! Five rigid bodies (torso, two femurs, two tibias) joined by revolute impulse joints at the
//! hips and knees, and a small ball at each tibia's end as the point foot; only the feet
//! collide, with the ground. The four joints are torque driven (the generalized forces of
//! convention S, clamped to ±150 N·m, the seed's limit), with the seed's joint friction
//! F_fr = F_v·q̇ + F_s·sgn(q̇): the viscous part as a torque recomputed every physics substep,
//! the Coulomb part as a velocity-zero motor bounded by F_s inside rapier's solver (an explicit
//! sgn torque chatters). Contacts and impacts are rapier's; an impact is detected on the foot's
//! normal contact FORCE (rapier's "touching" fires early).
//!
//! Convention S (docs/rabbit.md): absolute link angles ψ from the upward vertical,
//! counter-clockwise positive; per leg the hip angle ψ_f − ψ_T (π = femur along the torso,
//! pointing down), the knee angle ψ_f − ψ_t (bent = positive), the torso ψ_T (positive =
//! leaning back). With the left leg in stance these are the seed's q₁ … q₅; the `stance_leg`
//! kind relabels them for the controller.

mod body;
mod figures;
mod gait;
mod quad;

pub use body::{new_world, wrap, Biped, Body, Ground, Joints, Setup};
pub use gait::{Limits, Tracker};
pub use quad::RabbitQuad;

use spinet_engine::kind::{Build, BuildError};
use spinet_engine::prelude::*;
use spinet_modules::hzd::model::RabbitParams;

const INERTIA: Dim = Dim([2, 1, 0, 0, 0]);
const GRAVITY: Dim = Dim([1, 0, -2, 0, 0]);

/// The gait's post-impact fixed point x* in S (docs/rabbit.md §4, converted from
/// `prem-chand/speed-switching` `fixed_point_F=0.mat`).
pub const FIXED_POINT: [f64; 10] = [
    3.5227153072,
    3.1460353072,
    0.32509,
    0.30092,
    -0.04145,
    1.34008,
    1.74181,
    0.12904,
    0.83411,
    -1.90403,
];

/// RABBIT (Chevallereau et al. 2003; seed 001 appendix): planar, 5 links, point feet, 32 kg.
/// Published parameters (M_T 12, M_f 6.8, M_t 3.2 kg; l_T 0.63, l_f = l_t 0.4 m; I_T 1.33,
/// I_f 0.47, I_t 0.20 kg·m²; CoMs 0.24 m above the hip, 0.11 m below the hip, 0.24 m below
/// the knee; sources in docs/rabbit.md). Torque inputs for the hips and knees (+ = the
/// generalized force on the hip/knee angle, applied +u on the femur, −u on the torso/tibia),
/// clamped to ±`max_torque`; the seed's joint friction; ground friction μ and slope. Outputs
/// the joint angles in convention S (left leg = the seed's stance leg at t = 0), their rates,
/// each foot's normal force and contact, heel strikes, hip position and speed, the fall.
/// Report: distance, steps, falls, speed, step length and time, peak torque, required friction.
#[derive(Kind)]
#[kind(name = "rabbit", family = "sim", role = plant, stateful, figures = figures::draw)]
pub struct Rabbit {
    /// torque on joint `{}` (generalized force of its S coordinate)
    #[input(dim = Dim::TORQUE, default = 0.0, names = ["u_hip_l", "u_hip_r", "u_knee_l", "u_knee_r"])]
    u: [Slot; 4],
    /// external force on the head (the torso's top, l_T above the hip; the seed's F_ext),
    /// world frame, `{}` component
    #[input(dim = Dim::FORCE, default = 0.0, names = ["f_ext_x", "f_ext_y"])]
    f_ext: [Slot; 2],
    /// joint angle `{}` in S (hips ≈ π hanging, knees bent +, torso leaning back +)
    #[output(dim = Dim::ANGLE, names = ["hip_l", "hip_r", "knee_l", "knee_r", "torso"])]
    q: [Slot; 5],
    /// rate `{}`
    #[output(dim = Dim::ANGULAR_VELOCITY, names = ["dhip_l", "dhip_r", "dknee_l", "dknee_r", "dtorso"])]
    dq: [Slot; 5],
    /// `{}`: the foot's normal contact force, mean over the tick
    #[output(dim = Dim::FORCE, names = ["force_l", "force_r"])]
    force: [Slot; 2],
    /// `{}`: the foot's friction force along the ground, mean over the tick
    #[output(dim = Dim::FORCE, names = ["friction_l", "friction_r"])]
    tangential: [Slot; 2],
    /// `{}`: the foot on the ground (1) or not (0), on force with hysteresis
    #[output(names = ["contact_l", "contact_r"])]
    contact: [Slot; 2],
    /// heel strikes so far (a touchdown of the other foot, ahead of the stance foot)
    #[output]
    steps: Slot,
    /// hip position along the ground from its start (forward +)
    #[output(dim = Dim::LENGTH)]
    x: Slot,
    /// hip velocity along the ground
    #[output(dim = Dim::VELOCITY)]
    vx: Slot,
    /// hip height above the ground
    #[output(dim = Dim::LENGTH)]
    height: Slot,
    /// mean hip speed over the last step (0 before the second strike)
    #[output(dim = Dim::VELOCITY)]
    step_speed: Slot,
    /// 1 once the hip is too low or the torso too tilted (latched)
    #[output]
    fallen: Slot,
    /// physics steps per tick
    #[param(default = 4, ge = 1.0, le = 1000.0)]
    substeps: usize,
    /// rapier solver iterations (TGS substeps) per physics step
    #[param(default = 1, ge = 1.0, le = 100.0)]
    solver_iterations: usize,
    /// rapier PGS sweeps per solver iteration (1 × 20 is the most accurate and the cheapest
    /// of the settings measured, see docs/rabbit.md)
    #[param(default = 20, ge = 1.0, le = 200.0)]
    pgs_iterations: usize,
    /// torque limit |τ| (seed: 150 N·m)
    #[param(dim = Dim::TORQUE, default = 150.0, gt = 0.0)]
    max_torque: f64,
    /// torso mass M_T
    #[param(dim = Dim::MASS, default = 12.0, gt = 0.0)]
    torso_mass: f64,
    /// femur mass M_f
    #[param(dim = Dim::MASS, default = 6.8, gt = 0.0)]
    femur_mass: f64,
    /// tibia mass M_t
    #[param(dim = Dim::MASS, default = 3.2, gt = 0.0)]
    tibia_mass: f64,
    /// hip to head l_T
    #[param(dim = Dim::LENGTH, default = 0.63, gt = 0.0)]
    torso_length: f64,
    /// hip to knee l_f
    #[param(dim = Dim::LENGTH, default = 0.4, gt = 0.0)]
    femur_length: f64,
    /// knee to foot l_t
    #[param(dim = Dim::LENGTH, default = 0.4, gt = 0.0)]
    tibia_length: f64,
    /// torso inertia about its centre of mass I_T
    #[param(dim = INERTIA, default = 1.33, gt = 0.0)]
    torso_inertia: f64,
    /// femur inertia I_f
    #[param(dim = INERTIA, default = 0.47, gt = 0.0)]
    femur_inertia: f64,
    /// tibia inertia I_t
    #[param(dim = INERTIA, default = 0.20, gt = 0.0)]
    tibia_inertia: f64,
    /// torso centre of mass above the hip p_T
    #[param(dim = Dim::LENGTH, default = 0.24)]
    torso_com: f64,
    /// femur centre of mass below the hip p_f (seed Table 6: 0.11 m)
    #[param(dim = Dim::LENGTH, default = 0.11)]
    femur_com: f64,
    /// tibia centre of mass below the knee p_t (seed Table 6: 0.24 m)
    #[param(dim = Dim::LENGTH, default = 0.24)]
    tibia_com: f64,
    /// radius of the ball that is the point foot (its lowest point is the foot point when the
    /// tibia is vertical; the ball rolls, so the gait's speed depends a little on it, see
    /// docs/rabbit.md)
    #[param(dim = Dim::LENGTH, default = 0.005, gt = 0.0)]
    foot_radius: f64,
    /// foot–ground friction coefficient μ (seed: 0.75 on flat ground)
    #[param(default = 0.75, ge = 0.0)]
    friction: f64,
    /// ground slope (+ = uphill in the walking direction)
    #[param(dim = Dim::ANGLE, default = 0.0, ge = -0.8, le = 0.8)]
    slope: f64,
    /// F_v of hip_l, hip_r, knee_l, knee_r, or one for all (seed: 16.5, 16.5, 5.48, 5.48)
    #[param(dim = Dim::TORQUE_PER_ANGULAR_VELOCITY, default = vec![16.5, 16.5, 5.48, 5.48])]
    friction_viscous: Vec<f64>,
    /// F_s of hip_l, hip_r, knee_l, knee_r, or one for all (seed: 15, 15, 8.84, 8.84)
    #[param(dim = Dim::TORQUE, default = vec![15.0, 15.0, 8.84, 8.84])]
    friction_static: Vec<f64>,
    /// q at t = 0 in S, left leg in stance, its foot on the ground at x = 0 (default: the §4
    /// gait's post-impact fixed point)
    #[param(dim = Dim::ANGLE, default = FIXED_POINT[..5].to_vec())]
    initial_q: Vec<f64>,
    /// q̇ at t = 0
    #[param(dim = Dim::ANGULAR_VELOCITY, default = FIXED_POINT[5..].to_vec())]
    initial_dq: Vec<f64>,
    /// a foot touches above this normal force (and lets go below half of it)
    #[param(dim = Dim::FORCE, default = 20.0, gt = 0.0)]
    contact_force: f64,
    /// fallen when the hip is lower than this
    #[param(dim = Dim::LENGTH, default = 0.5)]
    fall_height: f64,
    /// fallen when |torso angle| exceeds this
    #[param(dim = Dim::ANGLE, default = 1.0)]
    fall_torso: f64,
    /// gravitational acceleration
    #[param(dim = GRAVITY, default = 9.81)]
    gravity: f64,
    #[state]
    body: Body,
    #[state]
    track: Tracker,
}

impl Rabbit {
    fn model(&self) -> RabbitParams {
        RabbitParams {
            m_torso: self.torso_mass,
            m_femur: self.femur_mass,
            m_tibia: self.tibia_mass,
            l_torso: self.torso_length,
            l_femur: self.femur_length,
            l_tibia: self.tibia_length,
            i_torso: self.torso_inertia,
            i_femur: self.femur_inertia,
            i_tibia: self.tibia_inertia,
            p_torso: self.torso_com,
            p_femur: self.femur_com,
            p_tibia: self.tibia_com,
            gravity: self.gravity,
        }
    }

    fn limits(&self) -> Limits {
        Limits {
            contact_force: self.contact_force,
            fall_height: self.fall_height,
            fall_torso: self.fall_torso,
        }
    }
}

/// A per-joint parameter: four entries, or one for all four joints (so `--set
/// robot.friction_static=0` works).
pub(crate) fn four(b: &Build, name: &str, v: &[f64]) -> Result<[f64; 4], BuildError> {
    match v {
        [x] => Ok([*x; 4]),
        _ => v.try_into().map_err(|_| {
            b.param_error(
                name,
                format!("`{name}` needs four entries (or one for all)"),
            )
        }),
    }
}

/// A state parameter of five entries.
pub(crate) fn five(b: &Build, name: &str, v: &[f64]) -> Result<[f64; 5], BuildError> {
    v.try_into()
        .map_err(|_| b.param_error(name, format!("`{name}` needs five entries")))
}

/// The torques of the four inputs, clamped to ±`max` (0 if not finite), and the largest |τ|
/// asked for before the clamp.
pub(crate) fn torques(s: &Signals, u: &[Slot; 4], max: f64) -> ([f64; 4], f64) {
    let asked = u.map(|k| {
        let v = s.get(k);
        if v.is_finite() {
            v
        } else {
            0.0
        }
    });
    let demanded = asked.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    (asked.map(|v| v.clamp(-max, max)), demanded)
}

impl Module for Rabbit {
    fn init(&mut self, b: &Build) -> Result<(), BuildError> {
        let setup = Setup {
            model: self.model(),
            foot_radius: self.foot_radius,
            friction: self.friction,
            slope: self.slope,
            viscous: four(b, "friction_viscous", &self.friction_viscous)?,
            coulomb: four(b, "friction_static", &self.friction_static)?,
            dt: b.dt,
            substeps: self.substeps,
            iterations: self.solver_iterations,
            pgs_iterations: self.pgs_iterations,
        };
        let q = five(b, "initial_q", &self.initial_q)?;
        let dq = five(b, "initial_dq", &self.initial_dq)?;
        self.body = Body::new(&setup, &q, &dq);
        self.track = Tracker::new();
        let lim = self.limits();
        let body = &self.body;
        let ground = body.ground;
        self.track
            .sense(&body.biped, &body.world, &ground, body.x0, &[0.0; 2], &lim);
        Ok(())
    }

    fn output(&mut self, s: &mut Signals) {
        let (v, g) = (&self.track.s, &self.track.gait);
        for i in 0..5 {
            s.set(self.q[i], v.q[i]);
            s.set(self.dq[i], v.dq[i]);
        }
        for side in 0..2 {
            s.set(self.force[side], v.force[side]);
            s.set(self.tangential[side], v.tangential[side]);
            s.set(self.contact[side], f64::from(u8::from(v.contact[side])));
        }
        s.set(self.steps, g.steps as f64);
        s.set(self.x, v.x);
        s.set(self.vx, v.vx);
        s.set(self.height, v.height);
        s.set(self.step_speed, g.step_speed);
        s.set(self.fallen, f64::from(u8::from(g.fallen)));
    }

    fn update(&mut self, s: &mut Signals) {
        let (u, demanded) = torques(s, &self.u, self.max_torque);
        self.track.torques(&u, demanded, s.time);
        let f = self.f_ext.map(|k| {
            let v = s.get(k);
            if v.is_finite() {
                v
            } else {
                0.0
            }
        });
        let impulse = self.body.step(&u, (f[0], f[1]));
        let dt = self.body.dt();
        let lim = self.limits();
        let body = &self.body;
        let ground = body.ground;
        self.track.stepped(
            &body.biped,
            &body.world,
            &ground,
            body.x0,
            &impulse,
            (s.time, s.time + dt, dt),
            &lim,
        );
    }

    fn report(&self, out: &mut dyn FnMut(&str, f64)) {
        self.track.report("", out);
    }
}

#[cfg(test)]
#[path = "tests.rs"]
mod tests;
