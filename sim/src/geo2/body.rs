//! GEO-II's bodies in a rapier world: built from the kind's parameters, driven by servo
//! commands, stepped, and saved as state.

use super::{DEG, LEGS};
use crate::world::World3;
use rapier3d::prelude::*;
use spinet_engine::state::{StateField, StateReader, StateWriter};

/// Body dimensions, masses and the starting pose, from the kind's parameters.
pub struct Geometry {
    /// Rear half, front half.
    pub half_mass: [f64; 2],
    pub thigh_mass: f64,
    pub shank_mass: f64,
    pub half_len: f64,
    pub width: f64,
    pub body_h: f64,
    pub hip_off: f64,
    pub thigh_len: f64,
    pub shank_len: f64,
    pub foot_r: f64,
    /// The paw pad: a foot body on a spring–damper along the shank (stiffness 0: the ball is
    /// part of the shank).
    pub paw: Paw,
    pub friction: f64,
    pub hip0: f64,
    pub knee0: f64,
}

/// The paw's pad between the shank and the ball foot (seed 002: a force sensor in each foot).
#[derive(Clone, Copy, Default)]
pub struct Paw {
    /// N/m; 0 = no pad, the ball is rigid on the shank.
    pub k: f64,
    /// N·s/m.
    pub c: f64,
    /// Mass of the ball foot below the pad (kg), part of the shank mass.
    pub mass: f64,
    /// How far the pad compresses before it bottoms out (m).
    pub travel: f64,
}

/// A position servo as a rapier motor: stiffness and damping.
#[derive(Clone, Copy, Default)]
pub struct Servo {
    pub k: f32,
    pub c: f32,
}

/// The rapier world with GEO-II's bodies (ten, or fourteen with padded paws). Only the world is state; the handles and
/// constants are fixed when it is built.
pub struct Body {
    pub world: PhysicsWorld,
    /// Rear half, front half.
    pub half: [RigidBodyHandle; 2],
    pub thigh: [RigidBodyHandle; 4],
    pub shank: [RigidBodyHandle; 4],
    /// The body that carries each foot collider: the paw below its pad, or the shank.
    pub foot_body: [RigidBodyHandle; 4],
    pub hip_j: [ImpulseJointHandle; 4],
    pub knee_j: [ImpulseJointHandle; 4],
    pub spine_j: ImpulseJointHandle,
    pub feet: [ColliderHandle; 4],
    pub ground: ColliderHandle,
    pub leg_servo: Servo,
    pub spine_servo: Servo,
    /// Where a payload sits on the front half.
    pub payload_at: Vector,
    pub substeps: usize,
    /// Total weight (N).
    pub weight: f64,
    pub start_height: f64,
    pub foot_r: f64,
}

impl Default for Body {
    fn default() -> Self {
        Body {
            world: PhysicsWorld::new(),
            half: Default::default(),
            thigh: Default::default(),
            shank: Default::default(),
            foot_body: Default::default(),
            hip_j: [ImpulseJointHandle::invalid(); 4],
            knee_j: [ImpulseJointHandle::invalid(); 4],
            spine_j: ImpulseJointHandle::invalid(),
            feet: Default::default(),
            ground: ColliderHandle::default(),
            leg_servo: Servo::default(),
            spine_servo: Servo::default(),
            payload_at: Vector::ZERO,
            substeps: 1,
            weight: 0.0,
            start_height: 0.0,
            foot_r: 0.0,
        }
    }
}

impl StateField for Body {
    fn save(&self, w: &mut StateWriter) {
        World3::save(&self.world, w)
    }
    fn restore(&mut self, r: &mut StateReader) -> Result<(), String> {
        World3::restore(&mut self.world, r)
    }
}

pub fn v3(x: f64, y: f64, z: f64) -> Vector {
    Vector::new(x as Real, y as Real, z as Real)
}

impl Body {
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        g: &Geometry,
        gravity: f64,
        dt: f64,
        substeps: usize,
        iters: usize,
        leg_servo: Servo,
        spine_servo: Servo,
        leg_torque: f64,
        spine_torque: f64,
    ) -> Self {
        let mut world = PhysicsWorld::new();
        world.gravity = v3(0.0, 0.0, -gravity);
        {
            let p = &mut world.integration_parameters;
            p.dt = (dt / substeps as f64) as Real;
            p.num_solver_iterations = iters;
            // A 30 cm robot: rapier's metre-sized tolerances scaled down tenfold.
            p.length_unit = 0.1;
            p.contact_recycling = false;
            p.warmstart_joints = true;
            // Feet are single ball contacts: exact Coulomb friction, also in the bias pass, so
            // a standing robot does not creep on its feet under the servos' internal stresses.
            p.friction_model = FrictionModel::Coulomb;
            p.friction_in_bias_pass = true;
            // A padded ball is a 5 g body of its own, and rapier's contact softness acts like
            // a spring scaled by the body's mass: at the default 60 Hz it would add ~700 N/m in
            // series with the pad (3 mm of extra sinking under 3 N). At 300 Hz the contact
            // gives ~0.1 mm and the pad is the foot's compliance (unit test
            // `the_paw_pad_carries_the_weight_and_gives_under_it`).
            if g.paw.k > 0.0 {
                p.static_contact_softness.natural_frequency = 300.0;
            }
        }
        let robot =
            InteractionGroups::new(Group::GROUP_1, Group::GROUP_2, InteractionTestMode::And);
        let floor =
            InteractionGroups::new(Group::GROUP_2, Group::GROUP_1, InteractionTestMode::And);
        let ground_body = world.insert_body(RigidBodyBuilder::fixed());
        let ground = world.insert_collider(
            ColliderBuilder::cuboid(1000.0, 1000.0, 0.5)
                .translation(v3(0.0, 0.0, -0.5))
                .friction(g.friction as Real)
                .restitution(0.0)
                .collision_groups(floor),
            Some(ground_body),
        );

        // Starting pose: legs in the plane of the body, hip at `hip0`, knee at `knee0`.
        let (l1, l2) = (g.thigh_len, g.shank_len);
        let ch = g.hip0.cos();
        let cs = (g.hip0 - g.knee0).cos();
        // Foot centre height relative to the hip.
        let foot_dz = -(l1 * ch + l2 * cs);
        let z_hip = -foot_dz + g.foot_r;
        let hip_axis = -Vector::Y; // + = foot forward
        let knee_axis = Vector::Y; // + = flexed
        let mut half = [RigidBodyHandle::invalid(); 2];
        for (k, h) in half.iter_mut().enumerate() {
            let sign = if k == 0 { -1.0 } else { 1.0 };
            let body = world.insert_body(
                RigidBodyBuilder::dynamic()
                    .translation(v3(sign * g.half_len / 2.0, 0.0, z_hip))
                    .can_sleep(false),
            );
            world.insert_collider(
                ColliderBuilder::cuboid(
                    (g.half_len / 2.0) as Real,
                    (g.width / 2.0) as Real,
                    (g.body_h / 2.0) as Real,
                )
                .mass(g.half_mass[k] as Real)
                .friction(g.friction as Real)
                .collision_groups(robot),
                Some(body),
            );
            *h = body;
        }
        let spine = SphericalJointBuilder::new()
            .local_anchor1(v3(g.half_len / 2.0, 0.0, 0.0))
            .local_anchor2(v3(-g.half_len / 2.0, 0.0, 0.0))
            .motor_model(JointAxis::AngX, MotorModel::ForceBased)
            .motor_model(JointAxis::AngY, MotorModel::ForceBased)
            .motor_model(JointAxis::AngZ, MotorModel::ForceBased)
            .motor_position(JointAxis::AngX, 0.0, spine_servo.k, spine_servo.c)
            .motor_position(JointAxis::AngY, 0.0, spine_servo.k, spine_servo.c)
            .motor_position(JointAxis::AngZ, 0.0, spine_servo.k, spine_servo.c)
            .motor_max_force(JointAxis::AngX, spine_torque as Real)
            .motor_max_force(JointAxis::AngY, spine_torque as Real)
            .motor_max_force(JointAxis::AngZ, spine_torque as Real)
            .build();
        let spine_j = world.insert_impulse_joint(half[0], half[1], spine);

        let thigh_rot = Rotation::from_axis_angle(hip_axis, g.hip0 as Real);
        let shank_rot = Rotation::from_axis_angle(hip_axis, (g.hip0 - g.knee0) as Real);
        let mut thigh = [RigidBodyHandle::invalid(); 4];
        let mut shank = [RigidBodyHandle::invalid(); 4];
        let mut feet = [ground; 4];
        let mut foot_body = [RigidBodyHandle::invalid(); 4];
        let mut hip_j = [ImpulseJointHandle::invalid(); 4];
        let mut knee_j = [ImpulseJointHandle::invalid(); 4];
        for (i, &(front, side)) in LEGS.iter().enumerate() {
            let h = if front { half[1] } else { half[0] };
            let hx_local = if front {
                g.hip_off - g.half_len / 2.0
            } else {
                g.half_len / 2.0 - g.hip_off
            };
            let hx = hx_local
                + if front {
                    g.half_len / 2.0
                } else {
                    -g.half_len / 2.0
                };
            let hy = side * g.width / 2.0;
            let t = world.insert_body(
                RigidBodyBuilder::dynamic()
                    .translation(v3(hx, hy, z_hip))
                    .rotation(thigh_rot.to_scaled_axis())
                    .can_sleep(false),
            );
            world.insert_collider(
                ColliderBuilder::capsule_z((l1 / 2.0) as Real, 0.006)
                    .translation(v3(0.0, 0.0, -l1 / 2.0))
                    .mass(g.thigh_mass as Real)
                    .collision_groups(robot),
                Some(t),
            );
            let knee = v3(hx, hy, z_hip) + thigh_rot * v3(0.0, 0.0, -l1);
            let s = world.insert_body(
                RigidBodyBuilder::dynamic()
                    .translation(knee)
                    .rotation(shank_rot.to_scaled_axis())
                    .can_sleep(false),
            );
            let pad = g.paw.k > 0.0;
            let shank_mass = if pad {
                g.shank_mass - g.paw.mass
            } else {
                g.shank_mass
            };
            world.insert_collider(
                ColliderBuilder::capsule_z(((l2 - g.foot_r) / 2.0) as Real, 0.005)
                    .translation(v3(0.0, 0.0, -(l2 - g.foot_r) / 2.0))
                    .mass(shank_mass as Real)
                    .collision_groups(robot),
                Some(s),
            );
            let ball = ColliderBuilder::ball(g.foot_r as Real)
                .friction(g.friction as Real)
                .restitution(0.0)
                .collision_groups(robot);
            foot_body[i] = s;
            feet[i] = if pad {
                // The ball on a pad: a prismatic joint along the shank whose motor is the
                // pad's spring and damper; it can only compress (towards the knee).
                let p = world.insert_body(
                    RigidBodyBuilder::dynamic()
                        .translation(knee + shank_rot * v3(0.0, 0.0, -l2))
                        .rotation(shank_rot.to_scaled_axis())
                        .can_sleep(false),
                );
                let pad_j = PrismaticJointBuilder::new(Vector::Z)
                    .local_anchor1(v3(0.0, 0.0, -l2))
                    .local_anchor2(v3(0.0, 0.0, 0.0))
                    .motor_model(MotorModel::ForceBased)
                    .motor_position(0.0, g.paw.k as Real, g.paw.c as Real)
                    .limits([0.0, g.paw.travel as Real])
                    .build();
                world.insert_impulse_joint(s, p, pad_j);
                foot_body[i] = p;
                world.insert_collider(ball.mass(g.paw.mass as Real), Some(p))
            } else {
                world.insert_collider(ball.translation(v3(0.0, 0.0, -l2)).density(0.0), Some(s))
            };
            let hip = RevoluteJointBuilder::new(hip_axis)
                .local_anchor1(v3(hx_local, hy, 0.0))
                .local_anchor2(v3(0.0, 0.0, 0.0))
                .motor_model(MotorModel::ForceBased)
                .motor_position(g.hip0 as Real, leg_servo.k, leg_servo.c)
                .motor_max_force(leg_torque as Real)
                .build();
            hip_j[i] = world.insert_impulse_joint(h, t, hip);
            let kj = RevoluteJointBuilder::new(knee_axis)
                .local_anchor1(v3(0.0, 0.0, -l1))
                .local_anchor2(v3(0.0, 0.0, 0.0))
                .motor_model(MotorModel::ForceBased)
                .motor_position(g.knee0 as Real, leg_servo.k, leg_servo.c)
                .motor_max_force(leg_torque as Real)
                .limits([(-10.0 * DEG) as Real, (150.0 * DEG) as Real])
                .build();
            knee_j[i] = world.insert_impulse_joint(t, s, kj);
            thigh[i] = t;
            shank[i] = s;
        }
        let total = g.half_mass[0] + g.half_mass[1] + 4.0 * (g.thigh_mass + g.shank_mass);
        Body {
            world,
            half,
            thigh,
            shank,
            foot_body,
            hip_j,
            knee_j,
            spine_j,
            feet,
            ground,
            leg_servo,
            spine_servo,
            payload_at: v3(g.hip_off - g.half_len / 2.0, 0.0, g.body_h / 2.0),
            substeps,
            weight: total * gravity,
            start_height: z_hip,
            foot_r: g.foot_r,
        }
    }

    pub fn rot(&self, h: RigidBodyHandle) -> Rotation {
        *self.world.bodies[h].rotation()
    }

    /// Load the front half with `m` kg (changes the body only when `m` changes).
    pub fn set_payload(&mut self, m: f64, current: &mut f64) {
        let m = if m.is_finite() { m.max(0.0) } else { 0.0 };
        if (m - *current).abs() < 1e-9 {
            return;
        }
        *current = m;
        // A compact 360 g weight: a 4 cm cube's inertia, scaled with the mass.
        let i = (m * 0.04 * 0.04 / 6.0) as Real;
        let props = MassProperties::new(self.payload_at, m as Real, Vector::splat(i));
        if let Some(b) = self.world.bodies.get_mut(self.half[1]) {
            b.set_additional_mass_properties(props, true);
        }
    }

    /// Step the world `substeps` times; the summed normal impulse of each foot on the ground.
    pub fn step(&mut self) -> [f64; 4] {
        let mut impulse = [0.0f64; 4];
        for _ in 0..self.substeps {
            self.world.step();
            for (i, imp) in impulse.iter_mut().enumerate() {
                if let Some(p) = self.world.contact_pair(self.feet[i], self.ground) {
                    *imp += p.total_impulse_magnitude() as f64;
                }
            }
        }
        impulse
    }
}
