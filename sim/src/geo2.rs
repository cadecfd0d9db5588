//! GEO-II, Lewis's quadruped with a flexible spine (seed 002 §3.1, figures 4–5), as a rapier3d
//! plant.
//!
//! Ten rigid bodies: a front and a rear body half joined by a three-degree-of-freedom spine (a
//! spherical joint whose twist, pitch and yaw axes are servo-driven), and per leg a thigh and a
//! shank with a ball foot. Hips and knees are revolute joints in the sagittal plane. Every joint
//! is a model-aircraft position servo: a rapier joint motor in position mode, force-based, with a
//! stiffness (the servo's proportional band), a damping (its no-load speed) and a torque limit
//! (its stall torque), all solved inside the constraint solver. Each foot has a pressure sensor:
//! the normal contact force of the foot–ground pair, from the solver's impulses, averaged over the
//! tick (not rapier's "touching" flag); `contact<i>` thresholds it with hysteresis. A gyroscope on
//! the body gives roll (mean of the two halves) and roll rate.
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

use rapier3d::prelude::*;
use spinet_engine::kind::{Build, KindDecl, Module, ParamDecl, Signals, Slot};
use spinet_engine::units::Dim;
use std::f64::consts::PI;

const DEG: f64 = PI / 180.0;
const KGF_CM: f64 = 0.098_066_5;

const STIFFNESS: Dim = Dim([2, 1, -2, 0, 0]); // N·m/rad
const DAMPING: Dim = Dim([2, 1, -1, 0, 0]); // N·m·s/rad

fn num(name: &'static str, dim: Dim, v: f64, doc: &'static str) -> ParamDecl {
    ParamDecl::number(name, dim, v, doc)
}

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

pub fn geo2() -> KindDecl {
    let mut k = KindDecl::new(
        "geo2",
        "sim",
        "GEO-II quadruped (seed 002 §3.1): 1.25 kg, front and rear body halves joined by a \
         servo-driven 3-DOF spine (twist, pitch, yaw), four legs with hip and knee position \
         servos (rapier motors: stiffness, damping, stall torque), ball feet with force-measured \
         pressure sensors, a roll gyroscope. Legs 1 front-left, 2 front-right, 3 rear-right, \
         4 rear-left. Hip + = foot forward, knee + = flexed, twist + = front half left side up \
         (unloads feet 1 and 3). Inputs are servo position commands; `payload` (kg) loads the \
         front half. Report: distance, path length, heading and speed from the body's \
         displacement, time until walking, falls, how far the loaded feet slid, foot-force \
         imbalance in the `windows`.",
        build,
    );
    for i in 1..=4 {
        k = k
            .input(
                HIP_IN[i - 1],
                Some(Dim::ANGLE),
                "hip servo command (+ = foot forward)",
            )
            .input(
                KNEE_IN[i - 1],
                Some(Dim::ANGLE),
                "knee servo command (+ = flexed)",
            );
    }
    k = k
        .input_or(
            "spine_twist",
            Some(Dim::ANGLE),
            0.0,
            "spine twist command (+ lifts feet 1 and 3)",
        )
        .input_or(
            "spine_pitch",
            Some(Dim::ANGLE),
            0.0,
            "spine pitch command (+ = front half nose up)",
        )
        .input_or(
            "spine_yaw",
            Some(Dim::ANGLE),
            0.0,
            "spine yaw command (+ = front half turned left)",
        )
        .input_or(
            "payload",
            Some(Dim::MASS),
            0.0,
            "payload on the front half over the front legs (kg)",
        );
    for i in 1..=4 {
        k = k
            .output(
                F_OUT[i - 1],
                Some(Dim::FORCE),
                "foot pressure: normal contact force, mean over the tick",
            )
            .output(
                C_OUT[i - 1],
                None,
                "foot contact (1/0), force above `contact_force` (off below half of it)",
            )
            .output(HA_OUT[i - 1], Some(Dim::ANGLE), "measured hip angle")
            .output(KA_OUT[i - 1], Some(Dim::ANGLE), "measured knee angle");
    }
    k.output(
        "roll",
        Some(Dim::ANGLE),
        "body roll (gyroscope; mean of the halves, + = left side up)",
    )
    .output("roll_rate", Some(Dim::ANGULAR_VELOCITY), "body roll rate")
    .output(
        "roll_pos",
        Some(Dim::ANGLE),
        "max(roll, 0): vestibular signal S_v1",
    )
    .output(
        "roll_neg",
        Some(Dim::ANGLE),
        "max(−roll, 0): vestibular signal S_v2",
    )
    .output("pitch", Some(Dim::ANGLE), "body pitch (+ = nose up)")
    .output("twist", Some(Dim::ANGLE), "measured spine twist")
    .output(
        "x",
        Some(Dim::LENGTH),
        "body centre forward displacement from the start",
    )
    .output(
        "y",
        Some(Dim::LENGTH),
        "body centre lateral displacement (+ = left)",
    )
    .output("height", Some(Dim::LENGTH), "body centre height")
    .output("vx", Some(Dim::VELOCITY), "body centre forward velocity")
    .output(
        "heading",
        Some(Dim::ANGLE),
        "direction the body faces in the ground plane (+ = turned left)",
    )
    .output(
        "speed",
        Some(Dim::VELOCITY),
        "forward speed over the last `walk_window`",
    )
    .output(
        "walking",
        None,
        "1 once the speed over `walk_window` reached `walk_speed` (latched)",
    )
    .output(
        "imbalance",
        None,
        "foot-force imbalance: RMS deviation of the four forces from their mean, over the mean",
    )
    .output("front_share", None, "share of the weight on the front feet")
    .output(
        "slide",
        Some(Dim::VELOCITY),
        "foot sliding: mean over the feet of the ground speed of a loaded foot's contact point, averaged over `walk_window` (a planted foot: 0)",
    )
    .output(
        "fallen",
        None,
        "1 once the body is too low or rolled/pitched too far (latched)",
    )
    .stateful()
    .param(ParamDecl::integer("substeps", 4, "physics steps per tick"))
    .param(ParamDecl::integer(
        "solver_iterations",
        4,
        "rapier solver iterations per physics step",
    ))
    .param(num(
        "half_mass",
        Dim::MASS,
        0.40,
        "mass of each body half with its two hip servos and electronics",
    ))
    .param(num(
        "thigh_mass",
        Dim::MASS,
        0.08,
        "thigh mass with the knee servo",
    ))
    .param(num(
        "shank_mass",
        Dim::MASS,
        0.03,
        "shank mass with foot and pressure sensor",
    ))
    .param(num(
        "half_length",
        Dim::LENGTH,
        0.13,
        "length of each body half (spine joint to end)",
    ))
    .param(num(
        "width",
        Dim::LENGTH,
        0.14,
        "lateral distance between left and right hips",
    ))
    .param(num("body_height", Dim::LENGTH, 0.04, "body thickness"))
    .param(num(
        "hip_offset",
        Dim::LENGTH,
        0.10,
        "hip axis distance from the spine joint along the body",
    ))
    .param(num(
        "thigh_length",
        Dim::LENGTH,
        0.07,
        "hip to knee (seed 002 eq 4 assumes equal limb lengths)",
    ))
    .param(num(
        "shank_length",
        Dim::LENGTH,
        0.07,
        "knee to foot centre",
    ))
    .param(num("foot_radius", Dim::LENGTH, 0.008, "ball foot radius"))
    .param(num(
        "friction",
        Dim::NONE,
        0.8,
        "foot–ground friction coefficient",
    ))
    .param(num(
        "servo_stiffness",
        STIFFNESS,
        servo::STIFFNESS,
        "leg servo stiffness (stall torque over its proportional band)",
    ))
    .param(num(
        "servo_damping",
        DAMPING,
        servo::DAMPING,
        "leg servo damping (stall torque over no-load speed)",
    ))
    .param(num(
        "servo_torque",
        Dim::TORQUE,
        servo::STALL,
        "leg servo torque limit (stall torque)",
    ))
    .param(num(
        "spine_stiffness",
        STIFFNESS,
        servo::SPINE_STIFFNESS,
        "spine servo stiffness, each axis",
    ))
    .param(num(
        "spine_damping",
        DAMPING,
        servo::SPINE_DAMPING,
        "spine servo damping",
    ))
    .param(num(
        "spine_torque",
        Dim::TORQUE,
        servo::SPINE_STALL,
        "spine servo torque limit",
    ))
    .param(num(
        "initial_hip",
        Dim::ANGLE,
        20.0 * DEG,
        "hip angle of the starting pose",
    ))
    .param(num(
        "initial_knee",
        Dim::ANGLE,
        40.0 * DEG,
        "knee angle of the starting pose",
    ))
    .param(num(
        "trim",
        Dim::ANGLE,
        0.0,
        "servo trim error: each servo's zero is off by a uniform random angle in ±trim",
    ))
    .param(ParamDecl::integer(
        "trim_seed",
        1,
        "seed of the trim errors",
    ))
    .param(num(
        "contact_force",
        Dim::FORCE,
        0.3,
        "foot contact threshold on the normal force",
    ))
    .param(num(
        "walk_speed",
        Dim::VELOCITY,
        0.01,
        "walking: forward speed over `walk_window` at least this",
    ))
    .param(num(
        "walk_window",
        Dim::TIME,
        10.0,
        "window of the speed and walking measure",
    ))
    .param(ParamDecl::list(
        "windows",
        Dim::TIME,
        Some(vec![]),
        "report the mean imbalance and front share over `window_length` before each of these times",
    ))
    .param(num(
        "window_length",
        Dim::TIME,
        2.0,
        "length of each imbalance window",
    ))
    .param(num(
        "gravity",
        Dim([1, 0, -2, 0, 0]),
        9.81,
        "gravitational acceleration",
    ))
}

const HIP_IN: [&str; 4] = ["hip1", "hip2", "hip3", "hip4"];
const KNEE_IN: [&str; 4] = ["knee1", "knee2", "knee3", "knee4"];
const F_OUT: [&str; 4] = ["f1", "f2", "f3", "f4"];
const C_OUT: [&str; 4] = ["contact1", "contact2", "contact3", "contact4"];
const HA_OUT: [&str; 4] = ["hip_angle1", "hip_angle2", "hip_angle3", "hip_angle4"];
const KA_OUT: [&str; 4] = ["knee_angle1", "knee_angle2", "knee_angle3", "knee_angle4"];
/// Per leg: front (true) or rear half, and the side (+1 left, −1 right).
const LEGS: [(bool, f64); 4] = [(true, 1.0), (true, -1.0), (false, -1.0), (false, 1.0)];

struct Slots {
    hip: [Slot; 4],
    knee: [Slot; 4],
    spine: [Slot; 3],
    payload: Slot,
    f: [Slot; 4],
    contact: [Slot; 4],
    hip_angle: [Slot; 4],
    knee_angle: [Slot; 4],
    roll: Slot,
    roll_rate: Slot,
    roll_pos: Slot,
    roll_neg: Slot,
    pitch: Slot,
    twist: Slot,
    x: Slot,
    y: Slot,
    height: Slot,
    vx: Slot,
    heading: Slot,
    speed: Slot,
    walking: Slot,
    imbalance: Slot,
    front_share: Slot,
    slide: Slot,
    fallen: Slot,
}

/// What `output()` writes: the world as sensed at the end of the previous `update()`.
#[derive(Clone, Copy, Default)]
struct Sensed {
    force: [f64; 4],
    contact: [bool; 4],
    hip: [f64; 4],
    knee: [f64; 4],
    roll: f64,
    roll_rate: f64,
    pitch: f64,
    twist: f64,
    pos: [f64; 3],
    vx: f64,
    /// Direction the body faces in the ground plane, from rear to front half (rad, + = left).
    heading: f64,
    imbalance: f64,
    front_share: f64,
    /// Horizontal speed of each foot's contact point while loaded (m/s), 0 when lifted.
    foot_slide: [f64; 4],
}

#[derive(Clone, Copy)]
struct Servo {
    k: f32,
    c: f32,
}

/// Mean imbalance and front share over one report window.
#[derive(Clone, Copy, Default)]
struct Window {
    end: f64,
    imb: f64,
    front: f64,
    n: u64,
}

pub struct Geo2 {
    world: PhysicsWorld,
    /// Rear half, front half.
    half: [RigidBodyHandle; 2],
    thigh: [RigidBodyHandle; 4],
    shank: [RigidBodyHandle; 4],
    hip_j: [ImpulseJointHandle; 4],
    knee_j: [ImpulseJointHandle; 4],
    spine_j: ImpulseJointHandle,
    feet: [ColliderHandle; 4],
    ground: ColliderHandle,
    leg_servo: Servo,
    spine_servo: Servo,
    /// Trim errors: hips, knees, spine twist.
    trim: [f64; 9],
    payload: f64,
    payload_at: Vector,
    substeps: usize,
    tick_dt: f64,
    contact_on: f64,
    weight: f64,
    start: [f64; 3],
    start_height: f64,
    slots: Slots,
    s: Sensed,
    time: f64,
    // Speed over the walk window: x sampled every `sample_every` ticks into a ring.
    ring: Vec<f64>,
    ring_pos: usize,
    ring_full: bool,
    sample_every: u64,
    ticks: u64,
    speed: f64,
    walk_speed: f64,
    walk_time: Option<f64>,
    walk_x: f64,
    windows: Vec<Window>,
    window_len: f64,
    fallen: bool,
    fall_time: f64,
    max_roll: f64,
    max_twist: f64,
    /// Per foot: share of time off the ground, exponential average over `walk_window`.
    unloaded: [f64; 4],
    unloaded_decay: f64,
    foot_r: f64,
    /// Per foot: distance its contact point slid over the ground while loaded (m).
    slid: [f64; 4],
    /// Mean sliding speed of the four feet, exponential average over `walk_window`.
    slide_avg: f64,
    /// Length of the body centre's path over the ground, summed over 1 s segments so the
    /// body's vibration within a stride does not count (m), and where the last segment began.
    path: f64,
    path_from: [f64; 2],
}

fn v3(x: f64, y: f64, z: f64) -> Vector {
    Vector::new(x as Real, y as Real, z as Real)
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

struct Geometry {
    half_mass: f64,
    thigh_mass: f64,
    shank_mass: f64,
    half_len: f64,
    width: f64,
    body_h: f64,
    hip_off: f64,
    thigh_len: f64,
    shank_len: f64,
    foot_r: f64,
    friction: f64,
    hip0: f64,
    knee0: f64,
}

fn build(b: &Build) -> Result<Box<dyn Module>, String> {
    let pos = |name: &str| -> Result<f64, String> {
        let v = b.number(name)?;
        if v > 0.0 && v.is_finite() {
            Ok(v)
        } else {
            Err(format!("{}: `{name}` must be positive (got {v})", b.path))
        }
    };
    let n = |name: &str| b.number(name);
    let substeps = b.integer("substeps")?;
    if !(1..=1000).contains(&substeps) {
        return Err(format!("{}: `substeps` must be 1..1000", b.path));
    }
    let iters = b.integer("solver_iterations")?;
    if !(1..=100).contains(&iters) {
        return Err(format!("{}: `solver_iterations` must be 1..100", b.path));
    }
    let g = Geometry {
        half_mass: pos("half_mass")?,
        thigh_mass: pos("thigh_mass")?,
        shank_mass: pos("shank_mass")?,
        half_len: pos("half_length")?,
        width: pos("width")?,
        body_h: pos("body_height")?,
        hip_off: pos("hip_offset")?,
        thigh_len: pos("thigh_length")?,
        shank_len: pos("shank_length")?,
        foot_r: pos("foot_radius")?,
        friction: n("friction")?,
        hip0: n("initial_hip")?,
        knee0: n("initial_knee")?,
    };
    if g.hip_off > g.half_len {
        return Err(format!(
            "{}: `hip_offset` must not exceed `half_length`",
            b.path
        ));
    }
    let leg_servo = Servo {
        k: pos("servo_stiffness")? as Real,
        c: n("servo_damping")?.max(0.0) as Real,
    };
    let spine_servo = Servo {
        k: pos("spine_stiffness")? as Real,
        c: n("spine_damping")?.max(0.0) as Real,
    };
    let trim_amp = n("trim")?.abs();
    let mut seed = b.integer("trim_seed")? as u64;
    let mut trim = [0.0; 9];
    for t in &mut trim {
        *t = trim_amp * (2.0 * splitmix(&mut seed) - 1.0);
    }
    let idx = |names: &[&str; 4]| -> Result<[Slot; 4], String> {
        Ok([
            b.input(names[0])?,
            b.input(names[1])?,
            b.input(names[2])?,
            b.input(names[3])?,
        ])
    };
    let out4 = |names: &[&str; 4]| -> Result<[Slot; 4], String> {
        Ok([
            b.output(names[0])?,
            b.output(names[1])?,
            b.output(names[2])?,
            b.output(names[3])?,
        ])
    };
    let slots = Slots {
        hip: idx(&HIP_IN)?,
        knee: idx(&KNEE_IN)?,
        spine: [
            b.input("spine_twist")?,
            b.input("spine_pitch")?,
            b.input("spine_yaw")?,
        ],
        payload: b.input("payload")?,
        f: out4(&F_OUT)?,
        contact: out4(&C_OUT)?,
        hip_angle: out4(&HA_OUT)?,
        knee_angle: out4(&KA_OUT)?,
        roll: b.output("roll")?,
        roll_rate: b.output("roll_rate")?,
        roll_pos: b.output("roll_pos")?,
        roll_neg: b.output("roll_neg")?,
        pitch: b.output("pitch")?,
        twist: b.output("twist")?,
        x: b.output("x")?,
        y: b.output("y")?,
        height: b.output("height")?,
        vx: b.output("vx")?,
        heading: b.output("heading")?,
        speed: b.output("speed")?,
        walking: b.output("walking")?,
        imbalance: b.output("imbalance")?,
        front_share: b.output("front_share")?,
        slide: b.output("slide")?,
        fallen: b.output("fallen")?,
    };
    let walk_window = pos("walk_window")?;
    let sample_every = ((0.1 / b.dt).round() as u64).max(1);
    let samples = (walk_window / (sample_every as f64 * b.dt))
        .round()
        .max(1.0) as usize;
    let mut windows: Vec<Window> = b
        .list("windows")?
        .iter()
        .map(|&end| Window {
            end,
            ..Window::default()
        })
        .collect();
    windows.sort_by(|a, b| a.end.total_cmp(&b.end));
    let mut bot = Geo2::new(
        &g,
        n("gravity")?,
        b.dt,
        substeps as usize,
        iters as usize,
        leg_servo,
        spine_servo,
        pos("servo_torque")?,
        pos("spine_torque")?,
        slots,
    );
    bot.trim = trim;
    bot.contact_on = n("contact_force")?;
    bot.walk_speed = n("walk_speed")?;
    bot.ring = vec![0.0; samples + 1];
    bot.sample_every = sample_every;
    bot.windows = windows;
    bot.window_len = pos("window_length")?;
    bot.unloaded_decay = (-b.dt / walk_window).exp();
    Ok(Box::new(bot))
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
    #[allow(clippy::too_many_arguments)]
    fn new(
        g: &Geometry,
        gravity: f64,
        dt: f64,
        substeps: usize,
        iters: usize,
        leg_servo: Servo,
        spine_servo: Servo,
        leg_torque: f64,
        spine_torque: f64,
        slots: Slots,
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
                .mass(g.half_mass as Real)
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
            world.insert_collider(
                ColliderBuilder::capsule_z(((l2 - g.foot_r) / 2.0) as Real, 0.005)
                    .translation(v3(0.0, 0.0, -(l2 - g.foot_r) / 2.0))
                    .mass(g.shank_mass as Real)
                    .collision_groups(robot),
                Some(s),
            );
            feet[i] = world.insert_collider(
                ColliderBuilder::ball(g.foot_r as Real)
                    .translation(v3(0.0, 0.0, -l2))
                    .density(0.0)
                    .friction(g.friction as Real)
                    .restitution(0.0)
                    .collision_groups(robot),
                Some(s),
            );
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
        let total = 2.0 * g.half_mass + 4.0 * (g.thigh_mass + g.shank_mass);
        let mut bot = Geo2 {
            world,
            half,
            thigh,
            shank,
            hip_j,
            knee_j,
            spine_j,
            feet,
            ground,
            leg_servo,
            spine_servo,
            trim: [0.0; 9],
            payload: 0.0,
            payload_at: v3(g.hip_off - g.half_len / 2.0, 0.0, g.body_h / 2.0),
            substeps,
            tick_dt: dt,
            contact_on: 0.3,
            weight: total * gravity,
            start: [0.0; 3],
            start_height: z_hip,
            slots,
            s: Sensed::default(),
            time: 0.0,
            ring: Vec::new(),
            ring_pos: 0,
            ring_full: false,
            sample_every: 1,
            ticks: 0,
            speed: 0.0,
            walk_speed: 0.01,
            walk_time: None,
            walk_x: 0.0,
            windows: Vec::new(),
            window_len: 2.0,
            fallen: false,
            fall_time: f64::NAN,
            max_roll: 0.0,
            max_twist: 0.0,
            unloaded: [0.0; 4],
            unloaded_decay: 0.0,
            foot_r: g.foot_r,
            slid: [0.0; 4],
            slide_avg: 0.0,
            path: 0.0,
            path_from: [0.0; 2],
        };
        bot.sense(&[0.0; 4]);
        bot.start = bot.s.pos;
        bot.s.pos = [0.0; 3];
        bot.sense(&[0.0; 4]);
        bot
    }

    fn rot(&self, h: RigidBodyHandle) -> Rotation {
        *self.world.bodies[h].rotation()
    }

    /// Read the world into `self.s`; `force` is the mean normal force of each foot.
    fn sense(&mut self, force: &[f64; 4]) {
        let (rear, front) = (self.rot(self.half[0]), self.rot(self.half[1]));
        for i in 0..4 {
            let parent = if LEGS[i].0 { front } else { rear };
            let (t, s) = (self.rot(self.thigh[i]), self.rot(self.shank[i]));
            self.s.hip[i] = angle_about(parent.inverse() * t, -Vector::Y);
            self.s.knee[i] = angle_about(t.inverse() * s, Vector::Y);
            let f = force[i];
            self.s.force[i] = f;
            let on = self.s.contact[i];
            self.s.contact[i] = f > if on { 0.5 } else { 1.0 } * self.contact_on;
        }
        // Foot sliding: a walking foot stands still while it carries weight, a dragged foot
        // slides. The contact point is the bottom of the ball; its velocity includes the
        // shank's rotation, so a foot rolling over the ground does not count as sliding.
        for i in 0..4 {
            self.s.foot_slide[i] = 0.0;
            if self.s.contact[i] {
                let p = self.world.colliders[self.feet[i]].translation()
                    - Vector::Z * self.foot_r as Real;
                let v = self.world.bodies[self.shank[i]].velocity_at_point(p);
                self.s.foot_slide[i] = (v.x as f64).hypot(v.y as f64);
            }
        }
        self.s.twist = angle_about(rear.inverse() * front, Vector::X);
        let roll_of = |q: Rotation| (q * Vector::Y).z.clamp(-1.0, 1.0).asin() as f64;
        let pitch_of = |q: Rotation| (q * Vector::X).z.clamp(-1.0, 1.0).asin() as f64;
        self.s.roll = 0.5 * (roll_of(rear) + roll_of(front));
        self.s.pitch = 0.5 * (pitch_of(rear) + pitch_of(front));
        let (br, bf) = (
            &self.world.bodies[self.half[0]],
            &self.world.bodies[self.half[1]],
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
        let total: f64 = force.iter().sum();
        if total > 0.25 * self.weight {
            let mean = total / 4.0;
            let var: f64 = force.iter().map(|f| (f - mean) * (f - mean)).sum::<f64>() / 4.0;
            self.s.imbalance = var.sqrt() / mean;
            self.s.front_share = (force[0] + force[1]) / total;
        } else {
            self.s.imbalance = f64::NAN;
            self.s.front_share = f64::NAN;
        }
    }

    fn set_payload(&mut self, m: f64) {
        let m = if m.is_finite() { m.max(0.0) } else { 0.0 };
        if (m - self.payload).abs() < 1e-9 {
            return;
        }
        self.payload = m;
        // A compact 360 g weight: a 4 cm cube's inertia, scaled with the mass.
        let i = (m * 0.04 * 0.04 / 6.0) as Real;
        let props = MassProperties::new(self.payload_at, m as Real, Vector::splat(i));
        if let Some(b) = self.world.bodies.get_mut(self.half[1]) {
            b.set_additional_mass_properties(props, true);
        }
    }

    fn bookkeeping(&mut self) {
        self.ticks += 1;
        let roll = self.s.roll.abs();
        if !self.fallen {
            self.max_roll = self.max_roll.max(roll);
            self.max_twist = self.max_twist.max(self.s.twist.abs());
        }
        if !self.fallen
            && (self.s.pos[2] < 0.5 * self.start_height
                || roll > 45.0 * DEG
                || self.s.pitch.abs() > 45.0 * DEG)
        {
            self.fallen = true;
            self.fall_time = self.time;
        }
        if self.ticks % (10 * self.sample_every) == 0 {
            let [x, y, _] = self.s.pos;
            self.path += (x - self.path_from[0]).hypot(y - self.path_from[1]);
            self.path_from = [x, y];
        }
        if self.ticks % self.sample_every == 0 {
            let n = self.ring.len();
            self.ring[self.ring_pos] = self.s.pos[0];
            let oldest = (self.ring_pos + 1) % n;
            if self.ring_pos + 1 == n {
                self.ring_full = true;
            }
            if self.ring_full {
                let span = (n - 1) as f64 * self.sample_every as f64 * self.tick_dt;
                self.speed = (self.s.pos[0] - self.ring[oldest]) / span;
                if self.walk_time.is_none() && !self.fallen && self.speed >= self.walk_speed {
                    self.walk_time = Some(self.time);
                    self.walk_x = self.s.pos[0];
                }
            }
            self.ring_pos = oldest;
        }
        for i in 0..4 {
            let off = if self.s.contact[i] { 0.0 } else { 1.0 };
            self.unloaded[i] = off + (self.unloaded[i] - off) * self.unloaded_decay;
            self.slid[i] += self.s.foot_slide[i] * self.tick_dt;
        }
        let slide = self.s.foot_slide.iter().sum::<f64>() / 4.0;
        self.slide_avg = slide + (self.slide_avg - slide) * self.unloaded_decay;
        let (imb, front) = (self.s.imbalance, self.s.front_share);
        if imb.is_finite() {
            for w in &mut self.windows {
                if self.time <= w.end + 1e-9 && self.time > w.end - self.window_len {
                    w.imb += imb;
                    w.front += front;
                    w.n += 1;
                }
            }
        }
    }
}

impl Module for Geo2 {
    fn output(&mut self, s: &mut Signals) {
        let z = &self.slots;
        for i in 0..4 {
            s.set(z.f[i], self.s.force[i]);
            s.set(z.contact[i], if self.s.contact[i] { 1.0 } else { 0.0 });
            s.set(z.hip_angle[i], self.s.hip[i]);
            s.set(z.knee_angle[i], self.s.knee[i]);
        }
        s.set(z.roll, self.s.roll);
        s.set(z.roll_rate, self.s.roll_rate);
        s.set(z.roll_pos, self.s.roll.max(0.0));
        s.set(z.roll_neg, (-self.s.roll).max(0.0));
        s.set(z.pitch, self.s.pitch);
        s.set(z.twist, self.s.twist);
        s.set(z.x, self.s.pos[0]);
        s.set(z.y, self.s.pos[1]);
        s.set(z.height, self.s.pos[2]);
        s.set(z.vx, self.s.vx);
        s.set(z.heading, self.s.heading);
        s.set(z.speed, self.speed);
        s.set(z.walking, if self.walk_time.is_some() { 1.0 } else { 0.0 });
        s.set(z.imbalance, self.s.imbalance);
        s.set(z.front_share, self.s.front_share);
        s.set(z.slide, self.slide_avg);
        s.set(z.fallen, if self.fallen { 1.0 } else { 0.0 });
    }

    fn update(&mut self, s: &mut Signals) {
        let cmd = |v: f64| if v.is_finite() { v } else { 0.0 };
        let (lk, lc) = (self.leg_servo.k, self.leg_servo.c);
        for i in 0..4 {
            // A trim is a leg-length error: the knee's zero is off, the hip's by half of it,
            // so the foot stays under the hip (no internal shear between the feet).
            let hip = (cmd(s.get(self.slots.hip[i])) + 0.5 * self.trim[4 + i]) as Real;
            let knee = (cmd(s.get(self.slots.knee[i])) + self.trim[4 + i]) as Real;
            if let Some(j) = self.world.impulse_joints.get_mut(self.hip_j[i], false) {
                j.data.set_motor_position(JointAxis::AngX, hip, lk, lc);
            }
            if let Some(j) = self.world.impulse_joints.get_mut(self.knee_j[i], false) {
                j.data.set_motor_position(JointAxis::AngX, knee, lk, lc);
            }
        }
        let (sk, sc) = (self.spine_servo.k, self.spine_servo.c);
        let spine = [
            cmd(s.get(self.slots.spine[0])) + self.trim[8],
            cmd(s.get(self.slots.spine[1])),
            cmd(s.get(self.slots.spine[2])),
        ];
        if let Some(j) = self.world.impulse_joints.get_mut(self.spine_j, false) {
            for (axis, &a) in [JointAxis::AngX, JointAxis::AngY, JointAxis::AngZ]
                .iter()
                .zip(spine.iter())
            {
                j.data.set_motor_position(*axis, a as Real, sk, sc);
            }
        }
        self.set_payload(s.get(self.slots.payload));
        let mut impulse = [0.0f64; 4];
        for _ in 0..self.substeps {
            self.world.step();
            for (i, imp) in impulse.iter_mut().enumerate() {
                if let Some(p) = self.world.contact_pair(self.feet[i], self.ground) {
                    *imp += p.total_impulse_magnitude() as f64;
                }
            }
        }
        self.time = s.time + self.tick_dt;
        let force = impulse.map(|i| i / self.tick_dt);
        self.sense(&force);
        self.bookkeeping();
    }

    fn report(&self, out: &mut dyn FnMut(&str, f64)) {
        out("distance", self.s.pos[0]);
        out("lateral", self.s.pos[1]);
        out("path", self.path);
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
            out("path_speed", self.path / self.time);
        }
        out("speed", self.speed);
        if let Some(t) = self.walk_time {
            out("walk_time", t);
            if self.time > t {
                out(
                    "speed_since_walking",
                    (self.s.pos[0] - self.walk_x) / (self.time - t),
                );
            }
        }
        out("falls", if self.fallen { 1.0 } else { 0.0 });
        if self.fallen {
            out("fall_time", self.fall_time);
        }
        for (i, u) in self.unloaded.iter().enumerate() {
            out(&format!("unloaded{}", i + 1), *u);
        }
        // How much of the walking is stepping: the distance a loaded foot slid, per foot,
        // against the length of the body's path. A shuffle slides its feet about as far as
        // it goes; a stepping gait plants them.
        let slid = self.slid.iter().sum::<f64>() / 4.0;
        out("foot_slide", slid);
        if self.path > 0.05 {
            out("slide_per_distance", slid / self.path);
        }
        out("max_roll_deg", self.max_roll / DEG);
        out("max_twist_deg", self.max_twist / DEG);
        for w in &self.windows {
            let t = if w.end.fract() == 0.0 {
                format!("{}", w.end as i64)
            } else {
                format!("{:.1}", w.end)
            };
            let (imb, front) = if w.n > 0 {
                (w.imb / w.n as f64, w.front / w.n as f64)
            } else {
                (f64::NAN, f64::NAN)
            };
            out(&format!("imbalance_{t}s"), imb);
            out(&format!("front_share_{t}s"), front);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use spinet_engine::harness::Harness;
    use spinet_engine::kind::ParamValue;

    fn stand(h: &mut Harness) {
        for i in 1..=4 {
            h.set(&format!("hip{i}"), 20.0 * DEG);
            h.set(&format!("knee{i}"), 40.0 * DEG);
        }
    }

    fn forces(h: &mut Harness, seconds: f64) -> [f64; 4] {
        let n = (seconds / 0.004) as usize;
        let mut f = [0.0; 4];
        for _ in 0..n {
            h.tick();
            for (i, fi) in f.iter_mut().enumerate() {
                *fi += h.get(&format!("f{}", i + 1)) / n as f64;
            }
        }
        f
    }

    /// Mean measured twist (rad) over `seconds` after commanding `cmd` from a stand.
    fn twist_response(params: &[(&str, ParamValue)], cmd: f64) -> (f64, f64) {
        let mut h = Harness::new(&geo2(), params, 0.004).unwrap();
        stand(&mut h);
        h.ticks(250);
        let rest = h.get("twist");
        h.set("spine_twist", cmd);
        // Rise: twist 50 ms after the step (the servo's speed), then the settled mean.
        h.ticks(12);
        let early = h.get("twist") - rest;
        h.ticks(238);
        let mut settled = 0.0;
        for _ in 0..250 {
            h.tick();
            settled += (h.get("twist") - rest) / 250.0;
        }
        (early, settled)
    }

    #[test]
    fn the_spine_servo_follows_the_twist_command_with_its_own_settings() {
        use ParamValue::Number;
        // The defaults are the spine's own high-torque servo, not the leg servo.
        let d = |name: &str| match geo2().params.iter().find(|p| p.name == name) {
            Some(ParamDecl {
                default: Some(Number(v)),
                ..
            }) => *v,
            _ => f64::NAN,
        };
        assert_eq!(d("spine_torque"), servo::SPINE_STALL);
        assert_eq!(d("spine_stiffness"), servo::SPINE_STIFFNESS);
        assert_eq!(d("spine_damping"), servo::SPINE_DAMPING);
        let cmd = 4.0 * DEG;
        let (early, strong) = twist_response(&[], cmd);
        eprintln!("spine default: twist {early:.4} after 50 ms, {strong:.4} settled");
        // Commanded twist moves the measured twist, in the commanded sense, most of the way.
        assert!(
            strong > 0.7 * cmd && strong < 1.2 * cmd,
            "{strong} for {cmd}"
        );
        let (_, neg) = twist_response(&[], -cmd);
        assert!(neg < -0.7 * cmd, "{neg} for {}", -cmd);
        // A weak spine servo (the leg servo's figures) sags under the diagonal load transfer:
        // the settings reach the rapier motors.
        let weak = [
            ("spine_stiffness", Number(servo::STIFFNESS)),
            ("spine_damping", Number(servo::DAMPING)),
            ("spine_torque", Number(servo::STALL)),
        ];
        let (early_w, weak_t) = twist_response(&weak, cmd);
        eprintln!("spine weak: twist {early_w:.4} after 50 ms, {weak_t:.4} settled");
        assert!(
            (strong - weak_t).abs() > 0.1 * cmd,
            "stiffness changes nothing: {strong} vs {weak_t}"
        );
        assert!(weak_t < strong, "{weak_t} vs {strong}");
    }

    #[test]
    fn standing_carries_the_weight_evenly() {
        let mut h = Harness::new(&geo2(), &[], 0.004).unwrap();
        stand(&mut h);
        h.ticks(250);
        let f = forces(&mut h, 1.0);
        let total: f64 = f.iter().sum();
        eprintln!("stand {f:?}");
        // 1.24 kg: 12.2 N in all.
        assert!((total - 12.16).abs() < 0.5, "total {total}");
        for fi in f {
            assert!((fi - total / 4.0).abs() < 0.5, "{f:?}");
        }
    }

    #[test]
    fn planted_feet_do_not_slide_and_gathered_feet_do() {
        let mut h = Harness::new(&geo2(), &[], 0.004).unwrap();
        stand(&mut h);
        h.ticks(500);
        let (still, path) = (h.report_figure("foot_slide"), h.report_figure("path"));
        // Front feet back and rear feet forward: the span between them shrinks by ~4 cm while
        // all four carry weight, so they must slide over the ground.
        for (i, hip) in [(1, 10.0), (2, 10.0), (3, 30.0), (4, 30.0)] {
            h.set(&format!("hip{i}"), hip * DEG);
        }
        h.ticks(500);
        let gathered = h.report_figure("foot_slide");
        eprintln!("standing: slid {still} m, path {path} m; gathered: slid {gathered} m");
        assert!(still < 0.002, "a standing robot's feet slid {still} m");
        assert!(path < 0.01, "a standing robot went {path} m");
        assert!(
            gathered - still > 0.005,
            "gathering slid the feet {gathered} m"
        );
    }

    #[test]
    fn the_axes_move_weight_the_documented_way() {
        // Positive twist unloads feet 1 and 3.
        let mut h = Harness::new(&geo2(), &[], 0.004).unwrap();
        stand(&mut h);
        h.set("spine_twist", 3.0 * DEG);
        h.ticks(250);
        let f = forces(&mut h, 1.0);
        eprintln!("twist {f:?}");
        assert!(f[0] + f[2] < f[1] + f[3] - 2.0, "{f:?}");
        // Hips forward (lunge +) move the weight to the rear feet.
        let mut h = Harness::new(&geo2(), &[], 0.004).unwrap();
        stand(&mut h);
        for i in 1..=4 {
            h.set(&format!("hip{i}"), 30.0 * DEG);
        }
        h.ticks(250);
        let f = forces(&mut h, 1.0);
        eprintln!("lunge {f:?}");
        assert!(f[0] + f[1] < f[2] + f[3] - 1.0, "{f:?}");
        // Longer left legs (less flexion, hip following by half) move the weight right.
        let mut h = Harness::new(&geo2(), &[], 0.004).unwrap();
        stand(&mut h);
        for i in [1, 4] {
            h.set(&format!("hip{i}"), 17.0 * DEG);
            h.set(&format!("knee{i}"), 34.0 * DEG);
        }
        h.ticks(250);
        let f = forces(&mut h, 1.0);
        eprintln!("sway {f:?}");
        assert!(f[0] + f[3] < f[1] + f[2] - 0.2, "{f:?}");
    }
}
