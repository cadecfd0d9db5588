//! The decomposed quadruped of seed 001 (Anjidani, §2): two RABBIT bipeds in one rapier2d
//! world, joined by an elastic waist rod between their hips, as a plant.
//!
//! The bipeds are [`Biped`]s of the `rabbit` plant (same bodies, joints, friction, feet);
//! they collide with the ground only, not with each other. Biped 1 walks in front, biped 2
//! `rod_length` behind it. The rod (the seed's eq. 1–3: Hooke's law F = k·u along the rod,
//! k = E·A/l; mass M) has the seed's kinetic energy
//! T = M/6·(ȧ₁² + ȧ₁ȧ₂ + ȧ₂² + ḃ₁² + ḃ₁ḃ₂ + ḃ₂²), i.e. the mass matrix [[M/3, M/6], [M/6, M/3]] per axis, realised as two bodies of
//! M/3, one pinned (a revolute impulse joint) to each torso at `rod_height` above the hip
//! (0: at the hip), and on each the cross term −M/6·(p̈_other − g⃗) with the other end's
//! acceleration of the previous physics substep (0.25 ms), plus the spring-damper
//! k·(len − l) + c·l̇en along the rod. So each end carries M/2 of weight, and the rod's
//! force on biped 1 is −(M/3·p̈₁ + M/6·p̈₂ + (0, M·g/2) − k·(len − l)·û) as in eq. 3. It is
//! measured from the simulation: the pin's force on the end body from the body's momentum
//! over each substep, F_pin = m·Δv/Δt − F_applied − m·g⃗ (rapier integrates
//! v += Δt·(F/m + g⃗) plus the constraint impulses); the force on the biped is its opposite.

use super::body::{new_world, Biped, Ground, Setup};
use super::gait::{Limits, Tracker};
use super::{five, four, torques, FIXED_POINT};
use crate::world::World2;
use rapier2d::prelude::{
    MassProperties, PhysicsWorld, Real, RevoluteJointBuilder, RigidBody, RigidBodyBuilder,
    RigidBodyHandle, Vector,
};
use spinet_engine::kind::{Build, BuildError};
use spinet_engine::prelude::*;
use spinet_engine::state::{StateField, StateReader, StateWriter};
use spinet_modules::hzd::model::RabbitParams;
use spinet_modules::hzd::seed_rotation;

const MODULUS: Dim = Dim([-1, 1, -2, 0, 0]);
const AREA: Dim = Dim([2, 0, 0, 0, 0]);
const DAMPING: Dim = Dim([0, 1, -1, 0, 0]);

/// Two RABBITs (the `rabbit` plant's bodies, published parameters) joined at the hips (or
/// `rod_height` above them on the torsos) by the seed's waist rod: Hooke's law with
/// k = E·A/l (seed Table 3: E = 1e5 N/m², A = 1e-3 m²), mass M (seed: 20 kg) with the
/// seed's kinetic energy, rest length l (not in the seed's text; 1 m, the bipeds' start spacing) and an optional
/// damping c. Inputs: each biped's four joint torques (clamped to ±`max_torque`) and an
/// external force on its head. Outputs per biped (`b1_…` in front, `b2_…` behind): the
/// joints in S, rates, foot forces and contacts, strikes, hip position and speed, the fall;
/// the rod ends' positions and velocities; the rod's force on each biped, measured from the
/// rapier world; the rod's length. Report: each biped's figures of the `rabbit` plant
/// (`b1_steps`, `b1_speed`, `b1_mu_required`, …), `steps` (the smaller), `falls`, the rod's
/// force range.
#[derive(Kind)]
#[kind(name = "rabbit_quad", family = "sim", role = plant, stateful)]
pub struct RabbitQuad {
    /// biped 1's torque `{}`
    #[input(dim = Dim::TORQUE, default = 0.0, names = ["b1_u_hip_l", "b1_u_hip_r", "b1_u_knee_l", "b1_u_knee_r"])]
    u1: [Slot; 4],
    /// biped 2's torque `{}`
    #[input(dim = Dim::TORQUE, default = 0.0, names = ["b2_u_hip_l", "b2_u_hip_r", "b2_u_knee_l", "b2_u_knee_r"])]
    u2: [Slot; 4],
    /// an external force on a head besides the rod's (world frame): `{}`
    #[input(dim = Dim::FORCE, default = 0.0, names = ["b1_f_ext_x", "b1_f_ext_y", "b2_f_ext_x", "b2_f_ext_y"])]
    f_ext: [Slot; 4],
    /// biped 1's joint angle `{}` in S
    #[output(dim = Dim::ANGLE, names = ["b1_hip_l", "b1_hip_r", "b1_knee_l", "b1_knee_r", "b1_torso"])]
    q1: [Slot; 5],
    /// biped 2's joint angle `{}` in S
    #[output(dim = Dim::ANGLE, names = ["b2_hip_l", "b2_hip_r", "b2_knee_l", "b2_knee_r", "b2_torso"])]
    q2: [Slot; 5],
    /// biped 1's rate `{}`
    #[output(dim = Dim::ANGULAR_VELOCITY, names = ["b1_dhip_l", "b1_dhip_r", "b1_dknee_l", "b1_dknee_r", "b1_dtorso"])]
    dq1: [Slot; 5],
    /// biped 2's rate `{}`
    #[output(dim = Dim::ANGULAR_VELOCITY, names = ["b2_dhip_l", "b2_dhip_r", "b2_dknee_l", "b2_dknee_r", "b2_dtorso"])]
    dq2: [Slot; 5],
    /// `{}`: a foot's normal contact force, mean over the tick
    #[output(dim = Dim::FORCE, names = ["b1_force_l", "b1_force_r", "b2_force_l", "b2_force_r"])]
    force: [Slot; 4],
    /// `{}`: the foot on the ground (1) or not (0)
    #[output(names = ["b1_contact_l", "b1_contact_r", "b2_contact_l", "b2_contact_r"])]
    contact: [Slot; 4],
    /// heel strikes of biped `{}`
    #[output(names = ["b1_steps", "b2_steps"])]
    steps: [Slot; 2],
    /// hip position along the ground from its start: `{}`
    #[output(dim = Dim::LENGTH, names = ["b1_x", "b2_x"])]
    x: [Slot; 2],
    /// hip velocity along the ground: `{}`
    #[output(dim = Dim::VELOCITY, names = ["b1_vx", "b2_vx"])]
    vx: [Slot; 2],
    /// hip height above the ground: `{}`
    #[output(dim = Dim::LENGTH, names = ["b1_height", "b2_height"])]
    height: [Slot; 2],
    /// 1 once biped `{}` fell (latched)
    #[output(names = ["b1_fallen", "b2_fallen"])]
    fallen: [Slot; 2],
    /// the rod's end on the biped (`rod_height` above its hip), world frame: `{}`
    #[output(dim = Dim::LENGTH, names = ["b1_end_x", "b1_end_y", "b2_end_x", "b2_end_y"])]
    end: [Slot; 4],
    /// the rod end's velocity: `{}`
    #[output(dim = Dim::VELOCITY, names = ["b1_end_vx", "b1_end_vy", "b2_end_vx", "b2_end_vy"])]
    end_v: [Slot; 4],
    /// the rod's force on a biped (at its rod end), measured, mean over the tick: `{}`
    #[output(dim = Dim::FORCE, names = ["b1_rod_fx", "b1_rod_fy", "b2_rod_fx", "b2_rod_fy"])]
    rod_force: [Slot; 4],
    /// the rod's length len (distance between its ends)
    #[output(dim = Dim::LENGTH)]
    rod_len: Slot,
    /// `{}`: the stance foot's friction ratio |F_t|/F_n over the tick while it carries more
    /// than 50 N, else 0 (the friction the gait needs now)
    #[output(names = ["b1_mu", "b2_mu"])]
    mu: [Slot; 2],
    /// `{}`: the largest |τ| the biped's controller asked for in the previous tick, before the
    /// clamp at `max_torque`
    #[output(dim = Dim::TORQUE, names = ["b1_torque", "b2_torque"])]
    torque: [Slot; 2],
    /// physics steps per tick
    #[param(default = 4, ge = 1.0, le = 1000.0)]
    substeps: usize,
    /// rapier solver iterations (TGS substeps) per physics step
    #[param(default = 1, ge = 1.0, le = 100.0)]
    solver_iterations: usize,
    /// rapier PGS sweeps per solver iteration
    #[param(default = 20, ge = 1.0, le = 200.0)]
    pgs_iterations: usize,
    /// torque limit |τ| (seed: 150 N·m)
    #[param(dim = Dim::TORQUE, default = 150.0, gt = 0.0)]
    max_torque: f64,
    /// the point foot's ball radius
    #[param(dim = Dim::LENGTH, default = 0.005, gt = 0.0)]
    foot_radius: f64,
    /// foot–ground friction μ (seed: 0.75 on flat ground)
    #[param(default = 0.75, ge = 0.0)]
    friction: f64,
    /// ground slope (+ = uphill)
    #[param(dim = Dim::ANGLE, default = 0.0, ge = -0.8, le = 0.8)]
    slope: f64,
    /// joint friction F_v per joint (hip_l, hip_r, knee_l, knee_r) or one for all (seed)
    #[param(dim = Dim::TORQUE_PER_ANGULAR_VELOCITY, default = vec![16.5, 16.5, 5.48, 5.48])]
    friction_viscous: Vec<f64>,
    /// joint friction F_s per joint or one for all (seed)
    #[param(dim = Dim::TORQUE, default = vec![15.0, 15.0, 8.84, 8.84])]
    friction_static: Vec<f64>,
    /// the rod's Young's modulus E (seed Table 3: 1e5 N/m²)
    #[param(dim = MODULUS, default = 1.0e5, ge = 0.0)]
    rod_modulus: f64,
    /// the rod's cross-section A (seed Table 3: 1e-3 m²)
    #[param(dim = AREA, default = 1.0e-3, ge = 0.0)]
    rod_area: f64,
    /// the rod's mass M (seed Table 3: 20 kg)
    #[param(dim = Dim::MASS, default = 20.0, gt = 0.0)]
    rod_mass: f64,
    /// the rod's rest length l, also the bipeds' spacing at t = 0 (not in the seed's text)
    #[param(dim = Dim::LENGTH, default = 1.0, gt = 0.0)]
    rod_length: f64,
    /// the bipeds' spacing at t = 0 minus l (a pre-stretch; 0: the rod starts unstretched)
    #[param(dim = Dim::LENGTH, default = 0.0)]
    rod_prestretch: f64,
    /// where the rod ends sit on each torso, above the hip along its axis (0: the hips, as
    /// issue 17 states; the seed's "torso end point" may mean the head, l_T = 0.63 m, with
    /// which the M = 6 gait falls, docs/rabbit.md)
    #[param(dim = Dim::LENGTH, default = 0.0, ge = 0.0)]
    rod_height: f64,
    /// where the external forces `b1_f_ext`, `b2_f_ext` act: above the hip along the torso's
    /// axis (default l_T = 0.63 m, the head, the seed's "highest robot point"; 0: the hip,
    /// where the waist rod joins)
    #[param(dim = Dim::LENGTH, default = 0.63, ge = 0.0)]
    f_ext_height: f64,
    /// damping c along the rod (not in the seed: 0)
    #[param(dim = DAMPING, default = 0.0, ge = 0.0)]
    rod_damping: f64,
    /// give the rod the seed's extra rotation term M/24·(Δb·Δȧ − Δa·Δḃ)²/len² of eq. 2 as
    /// printed (a second M·len²/12 about its centre; `rod_force`'s `seed_rotation`); false:
    /// the uniform rod, whose mass matrix already holds its rotation
    #[param(default = false)]
    rod_seed_rotation: bool,
    /// biped 1's q at t = 0 in S, left leg in stance (default: the gait's fixed point)
    #[param(dim = Dim::ANGLE, default = FIXED_POINT[..5].to_vec())]
    b1_initial_q: Vec<f64>,
    /// biped 1's q̇ at t = 0
    #[param(dim = Dim::ANGULAR_VELOCITY, default = FIXED_POINT[5..].to_vec())]
    b1_initial_dq: Vec<f64>,
    /// biped 2's q at t = 0 (the seed starts both bipeds at the same x₀)
    #[param(dim = Dim::ANGLE, default = FIXED_POINT[..5].to_vec())]
    b2_initial_q: Vec<f64>,
    /// biped 2's q̇ at t = 0
    #[param(dim = Dim::ANGULAR_VELOCITY, default = FIXED_POINT[5..].to_vec())]
    b2_initial_dq: Vec<f64>,
    /// a foot touches above this normal force (and lets go below half of it)
    #[param(dim = Dim::FORCE, default = 20.0, gt = 0.0)]
    contact_force: f64,
    /// fallen when a hip is lower than this
    #[param(dim = Dim::LENGTH, default = 0.5)]
    fall_height: f64,
    /// fallen when a |torso angle| exceeds this
    #[param(dim = Dim::ANGLE, default = 1.0)]
    fall_torso: f64,
    /// gravitational acceleration g
    #[param(dim = Dim([1, 0, -2, 0, 0]), default = 9.81)]
    gravity: f64,
    #[state]
    world: QuadWorld,
    #[state]
    track: [Tracker; 2],
    #[state]
    rod: Rod,
}

/// The rod's measured force on each biped (b1 x, y, b2 x, y), its length, and the range of
/// the force over the run.
#[derive(Clone, Copy, Default, StateField)]
struct Rod {
    #[state]
    force: [f64; 4],
    #[state]
    len: f64,
    /// The ends' accelerations over the last physics substep (ä₁, b̈₁, ä₂, b̈₂).
    #[state]
    acc: [f64; 4],
    #[state]
    min: [f64; 4],
    #[state]
    max: [f64; 4],
}

/// The rapier world with both bipeds and the rod's end masses; the handles and constants are
/// fixed when it is built, the world is the state.
#[derive(Default)]
struct QuadWorld {
    world: PhysicsWorld,
    ground: Ground,
    biped: [Biped; 2],
    /// The rod's end bodies (M/3 each), pinned to the torsos.
    ends: [RigidBodyHandle; 2],
    x0: [f64; 2],
    substeps: usize,
    sub_dt: f64,
    /// k = E·A/l, l, c, M/3.
    k: f64,
    l: f64,
    c: f64,
    m_end: f64,
    /// Whether the seed's M/24 rotation term acts (`rod_seed_rotation`).
    seed_rotation: bool,
    g: f64,
    /// Where the external forces b*_f_ext act, above each hip.
    f_ext_height: f64,
}

impl StateField for QuadWorld {
    fn save(&self, w: &mut StateWriter) {
        World2::save(&self.world, w)
    }
    fn restore(&mut self, r: &mut StateReader) -> Result<(), String> {
        World2::restore(&mut self.world, r)
    }
}

fn pv(b: &RigidBody) -> ((f64, f64), (f64, f64)) {
    let (p, v) = (b.translation(), b.linvel());
    ((p.x as f64, p.y as f64), (v.x as f64, v.y as f64))
}

impl QuadWorld {
    /// The spring-damper force on end 1 (end 2 gets its opposite) and the rod's length.
    fn spring(&self) -> ((f64, f64), f64) {
        let (p1, v1) = pv(&self.world.bodies[self.ends[0]]);
        let (p2, v2) = pv(&self.world.bodies[self.ends[1]]);
        let d = (p2.0 - p1.0, p2.1 - p1.1);
        let len = d.0.hypot(d.1);
        let e = (d.0 / len, d.1 / len);
        let rate = (v2.0 - v1.0) * e.0 + (v2.1 - v1.1) * e.1;
        let f = self.k * (len - self.l) + self.c * rate;
        ((f * e.0, f * e.1), len)
    }

    /// Step one tick with each biped's torques and extra head force; returns each biped's
    /// foot contact impulses, and the rod's mean force on each biped (b1 x, y, b2 x, y).
    /// `acc` holds each end's acceleration over the last substep (ä₁, b̈₁, ä₂, b̈₂).
    fn step(
        &mut self,
        u: &[[f64; 4]; 2],
        f_ext: &[(f64, f64); 2],
        acc: &mut [f64; 4],
    ) -> ([[(f64, f64); 2]; 2], [f64; 4]) {
        let mut impulse = [[(0.0f64, 0.0f64); 2]; 2];
        let mut rod = [0.0f64; 4];
        let (m, g) = (self.m_end, self.g);
        for _ in 0..self.substeps {
            for b in 0..2 {
                self.biped[b].drive(&mut self.world, &u[b], f_ext[b], self.f_ext_height);
            }
            let (f, _) = self.spring();
            // On each end body (M/3): the spring, and the rod's cross coupling
            // −M/6·(p̈_other − g⃗) with the other end's acceleration of the last substep.
            let cross = |j: usize| (-0.5 * m * acc[2 * j], -0.5 * m * (acc[2 * j + 1] + g));
            let (c1, c2) = (cross(1), cross(0));
            let mut on_end = [(f.0 + c1.0, f.1 + c1.1), (c2.0 - f.0, c2.1 - f.1)];
            if self.seed_rotation {
                // What the ends must be pushed with beyond the mass matrix, with the last
                // substep's accelerations: the rod pulls each end with its opposite.
                let (p1, v1) = pv(&self.world.bodies[self.ends[0]]);
                let (p2, v2) = pv(&self.world.bodies[self.ends[1]]);
                let r = seed_rotation(
                    3.0 * m, // the rod's M: each end body is M/3
                    &[p1.0, p1.1, p2.0, p2.1],
                    &[v1.0, v1.1, v2.0, v2.1],
                    acc,
                );
                for (i, end) in on_end.iter_mut().enumerate() {
                    end.0 -= r[2 * i];
                    end.1 -= r[2 * i + 1];
                }
            }
            let mut v0 = [(0.0, 0.0); 2];
            for (i, &h) in self.ends.iter().enumerate() {
                let b = &mut self.world.bodies[h];
                v0[i] = pv(b).1;
                b.reset_forces(false);
                b.add_force(Vector::new(on_end[i].0 as Real, on_end[i].1 as Real), true);
            }
            self.world.step();
            for (i, &h) in self.ends.iter().enumerate() {
                let v1 = pv(&self.world.bodies[h]).1;
                let a = (
                    (v1.0 - v0[i].0) / self.sub_dt,
                    (v1.1 - v0[i].1) / self.sub_dt,
                );
                acc[2 * i] = a.0;
                acc[2 * i + 1] = a.1;
                // The force the torso's pin exerts on the end: m·a = pin + applied + m·g⃗;
                // the rod pushes the torso with its opposite.
                let pin = (m * a.0 - on_end[i].0, m * (a.1 + g) - on_end[i].1);
                rod[2 * i] -= pin.0;
                rod[2 * i + 1] -= pin.1;
            }
            for (b, imp) in self.biped.iter().zip(impulse.iter_mut()) {
                b.add_contact_impulses(&self.world, &self.ground, imp);
            }
        }
        let n = self.substeps as f64;
        (impulse, rod.map(|f| f / n))
    }
}

impl RabbitQuad {
    fn limits(&self) -> Limits {
        Limits {
            contact_force: self.contact_force,
            fall_height: self.fall_height,
            fall_torso: self.fall_torso,
        }
    }

    fn sense_rod(&mut self) {
        self.rod.len = self.world.spring().1;
    }
}

impl Module for RabbitQuad {
    fn init(&mut self, b: &Build) -> Result<(), BuildError> {
        let model = RabbitParams {
            gravity: self.gravity,
            ..RabbitParams::default()
        };
        let setup = Setup {
            model,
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
        let q = [
            five(b, "b1_initial_q", &self.b1_initial_q)?,
            five(b, "b2_initial_q", &self.b2_initial_q)?,
        ];
        let dq = [
            five(b, "b1_initial_dq", &self.b1_initial_dq)?,
            five(b, "b2_initial_dq", &self.b2_initial_dq)?,
        ];
        let (mut world, ground) = new_world(&setup);
        let spacing = self.rod_length + self.rod_prestretch;
        let biped = [
            Biped::insert(&mut world, &ground, &setup, &q[0], &dq[0], 0.0),
            Biped::insert(&mut world, &ground, &setup, &q[1], &dq[1], -spacing),
        ];
        let m_end = self.rod_mass / 3.0;
        let mut ends = [RigidBodyHandle::invalid(); 2];
        for (end, bp) in ends.iter_mut().zip(&biped) {
            let (p, v) = bp.torso_point(&world, self.rod_height);
            *end = world.insert_body(
                RigidBodyBuilder::dynamic()
                    .translation(Vector::new(p.0 as Real, p.1 as Real))
                    .linvel(Vector::new(v.0 as Real, v.1 as Real))
                    .lock_rotations()
                    .can_sleep(false)
                    .additional_mass_properties(MassProperties::new(
                        Vector::ZERO,
                        m_end as Real,
                        1.0e-3,
                    )),
            );
            let pin = RevoluteJointBuilder::new()
                .local_anchor1(Vector::new(0.0, self.rod_height as Real))
                .local_anchor2(Vector::ZERO);
            world.insert_impulse_joint(bp.torso, *end, pin);
        }
        let x0 = biped.map(|bp| ground.frame(bp.hip0).0);
        self.world = QuadWorld {
            world,
            ground,
            biped,
            ends,
            x0,
            substeps: self.substeps,
            sub_dt: b.dt / self.substeps as f64,
            k: self.rod_modulus * self.rod_area / self.rod_length,
            l: self.rod_length,
            c: self.rod_damping,
            m_end,
            seed_rotation: self.rod_seed_rotation,
            g: self.gravity,
            f_ext_height: self.f_ext_height,
        };
        let lim = self.limits();
        for (t, i) in self.track.iter_mut().zip(0..2) {
            *t = Tracker::new();
            let w = &self.world;
            t.sense(&w.biped[i], &w.world, &w.ground, w.x0[i], &[0.0; 2], &lim);
        }
        // Before the first step the rod hangs its weight on the bipeds: −M g/2 on each.
        let w = 0.5 * self.rod_mass * self.gravity;
        self.rod.force = [0.0, -w, 0.0, -w];
        self.rod.acc = [0.0; 4];
        self.rod.min = [f64::INFINITY; 4];
        self.rod.max = [f64::NEG_INFINITY; 4];
        self.sense_rod();
        Ok(())
    }

    fn output(&mut self, s: &mut Signals) {
        let slots = [(&self.q1, &self.dq1), (&self.q2, &self.dq2)];
        for (i, (q, dq)) in slots.into_iter().enumerate() {
            let (v, g) = (&self.track[i].s, &self.track[i].gait);
            for k in 0..5 {
                s.set(q[k], v.q[k]);
                s.set(dq[k], v.dq[k]);
            }
            for side in 0..2 {
                s.set(self.force[2 * i + side], v.force[side]);
                s.set(
                    self.contact[2 * i + side],
                    f64::from(u8::from(v.contact[side])),
                );
            }
            s.set(self.steps[i], g.steps as f64);
            s.set(self.x[i], v.x);
            s.set(self.vx[i], v.vx);
            s.set(self.height[i], v.height);
            s.set(self.fallen[i], f64::from(u8::from(g.fallen)));
            s.set(self.mu[i], v.mu);
            s.set(self.torque[i], v.torque);
            let (p, vel) = self.world.biped[i].torso_point(&self.world.world, self.rod_height);
            s.set(self.end[2 * i], p.0);
            s.set(self.end[2 * i + 1], p.1);
            s.set(self.end_v[2 * i], vel.0);
            s.set(self.end_v[2 * i + 1], vel.1);
        }
        for k in 0..4 {
            s.set(self.rod_force[k], self.rod.force[k]);
        }
        s.set(self.rod_len, self.rod.len);
    }

    fn update(&mut self, s: &mut Signals) {
        let (u1, d1) = torques(s, &self.u1, self.max_torque);
        let (u2, d2) = torques(s, &self.u2, self.max_torque);
        let u = [u1, u2];
        let f = self.f_ext.map(|k| {
            let v = s.get(k);
            if v.is_finite() {
                v
            } else {
                0.0
            }
        });
        for ((t, u), d) in self.track.iter_mut().zip(&u).zip([d1, d2]) {
            t.torques(u, d, s.time);
        }
        let (impulse, rod) = self
            .world
            .step(&u, &[(f[0], f[1]), (f[2], f[3])], &mut self.rod.acc);
        let dt = self.world.sub_dt * self.world.substeps as f64;
        let lim = self.limits();
        for (i, t) in self.track.iter_mut().enumerate() {
            let w = &self.world;
            t.stepped(
                &w.biped[i],
                &w.world,
                &w.ground,
                w.x0[i],
                &impulse[i],
                (s.time, s.time + dt, dt),
                &lim,
            );
        }
        self.rod.force = rod;
        for (k, &f) in rod.iter().enumerate() {
            self.rod.min[k] = self.rod.min[k].min(f);
            self.rod.max[k] = self.rod.max[k].max(f);
        }
        self.sense_rod();
    }

    fn report(&self, out: &mut dyn FnMut(&str, f64)) {
        self.track[0].report("b1_", out);
        self.track[1].report("b2_", out);
        let g = [&self.track[0].gait, &self.track[1].gait];
        out("steps", g[0].steps.min(g[1].steps) as f64);
        out("falls", f64::from(u8::from(g[0].fallen || g[1].fallen)));
        let names = ["b1_rod_fx", "b1_rod_fy", "b2_rod_fx", "b2_rod_fy"];
        for (k, n) in names.iter().enumerate() {
            if self.rod.min[k] <= self.rod.max[k] {
                out(&format!("{n}_min"), self.rod.min[k]);
                out(&format!("{n}_max"), self.rod.max[k]);
            }
        }
    }
}

#[cfg(test)]
#[path = "quad_tests.rs"]
mod tests;
