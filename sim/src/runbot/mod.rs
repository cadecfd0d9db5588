//! RunBot, the planar biped of Geng, Porr and Wörgötter (seed 003 §2 and appendix B, seed 004
//! §2), as a rapier2d plant.
//!
//! Five rigid bodies: a trunk, two thighs, two shanks whose small curved feet are fixed to them
//! (unactuated ankles). The robot is planar because the real one runs on a boom; a 2D world is
//! exactly that constraint. Hips join trunk and thighs, knees join thighs and shanks; each knee
//! has a hard stop against hyperextension. Every joint is driven by a DC servo whose law
//! τ = k_b·V − k_a·ω (appendix B eq. 13, electrical time constant neglected) is solved *inside*
//! rapier's constraint solver as a force-based velocity motor: damping k_a, target velocity
//! k_b·V/k_a, so the solver applies k_a·(k_b·V/k_a − ω) = k_b·V − k_a·ω implicitly, limited to
//! the servo's stall torque. (An explicit back-EMF torque k_a·ω applied as an external force
//! is unstable at these inertias: k_a·dt/I ≫ 1.)
//!
//! Conventions (seed 003 figure 3, "in trunk coordinates"): the hip angle is 90° when the thigh
//! is perpendicular to the trunk's horizontal axis (hanging straight down the trunk), growing as
//! the thigh swings forward; the knee angle is 180° when the leg is straight and shrinks as the
//! knee flexes. "Extensor" moves a joint forward (angle up), "flexor" backward (angle down), for
//! hips and knees alike (seed 004 §3.2). A positive motor voltage drives the joint in the
//! extensor direction, so `motor_voltage` with s_EM = +1, s_FM = −1 fits.
//!
//! The world frame has x forward, y up, the ground at y = 0. Bodies are built in f32 (rapier2d);
//! signals are f64.

mod body;
mod figures;
mod mech;

pub use body::{Body, Geometry, Initial, Motor};
pub use mech::MechState;

use spinet_engine::kind::{Build, BuildError};
use spinet_engine::prelude::*;
use spinet_engine::state::StateField;
use std::f64::consts::PI;

const DEG: f64 = PI / 180.0;
const KGF_CM: f64 = 0.098_066_5; // 1 kgf·cm in N·m
const INERTIA: Dim = Dim([2, 1, 0, 0, 0]);
const GRAVITY: Dim = Dim([1, 0, -2, 0, 0]);

/// Servo constants derived from the published figures (see `docs/runbot.md`):
/// k_b = stall torque / rated voltage, k_a = stall torque / no-load speed.
pub mod servo {
    use super::KGF_CM;
    /// Hitec HS-475HB at 6.0 V: 5.5 kgf·cm stall, 0.18 s/60° no load (seed 003 §2 quotes the
    /// 5.5 kgf·cm; the speed is Hitec's published figure at the same voltage).
    pub const HIP_STALL: f64 = 5.5 * KGF_CM;
    pub const HIP_VOLTS: f64 = 6.0;
    pub const HIP_NO_LOAD: f64 = (60.0 * super::DEG) / 0.18;
    pub const HIP_KB: f64 = HIP_STALL / HIP_VOLTS;
    pub const HIP_KA: f64 = HIP_STALL / HIP_NO_LOAD;
    /// Supertec PARK HPXF at 4.8 V: 21 rad/s no load (seed 003 §2), i.e. 0.05 s/60°; stall torque
    /// 2.0 kgf·cm, a judgement call for a 19 g "park flyer" servo (the paper gives none).
    pub const KNEE_STALL: f64 = 2.0 * KGF_CM;
    pub const KNEE_VOLTS: f64 = 4.8;
    pub const KNEE_NO_LOAD: f64 = 21.0;
    pub const KNEE_KB: f64 = KNEE_STALL / KNEE_VOLTS;
    pub const KNEE_KA: f64 = KNEE_STALL / KNEE_NO_LOAD;
}

use servo::*;

/// RunBot (seed 003 §2, appendix B): planar biped, 23 cm from foot to hip axis, trunk + two
/// thighs + two shanks with small curved feet (arc radius half the leg length, 4.5 cm
/// long) fixed to the shanks, knee stops against hyperextension, ~70 % of the mass in the
/// trunk with its centre of mass 3 cm before the hip axis. Each joint is a DC servo
/// τ = k_b·V − k_a·ω solved inside rapier (hips HS-475HB, knees PARK HPXF). Angles in the
/// paper's convention (figure 3): hip 90° = thigh along the trunk's vertical, larger =
/// forward; knee 180° = straight. Positive voltage drives a joint forward (extensor). Foot
/// sensors threshold the normal contact FORCE. Report: distance, steps, falls, speed.
#[derive(Kind)]
#[kind(name = "runbot", family = "sim", role = plant, stateful, figures = figures::draw)]
pub struct RunBot {
    /// motor voltage of `{}` (+ = forward/extensor: the hip swings forward, the knee extends)
    #[input(dim = Dim::VOLTAGE, names = ["v_hip_l", "v_hip_r", "v_knee_l", "v_knee_r"])]
    v: [Slot; 4],
    /// joint angle `{}` (hip 90° = thigh along the trunk's vertical, larger = forward; knee
    /// 180° = straight)
    #[output(dim = Dim::ANGLE, names = ["hip_l", "hip_r", "knee_l", "knee_r"])]
    angle: [Slot; 4],
    /// foot sensor voltage `{}`: `sensor_voltage` while the normal contact force is above
    /// `contact_force`, else 0
    #[output(dim = Dim::VOLTAGE, names = ["foot_l", "foot_r"])]
    foot: [Slot; 2],
    /// `{}`: the foot on the ground (1) or not (0), thresholded on force with hysteresis
    #[output(names = ["contact_l", "contact_r"])]
    contact: [Slot; 2],
    /// `{}`: the foot's normal contact force, mean over the tick
    #[output(dim = Dim::FORCE, names = ["force_l", "force_r"])]
    force: [Slot; 2],
    /// hip axis x, from its start position (forward +)
    #[output(dim = Dim::LENGTH)]
    x: Slot,
    /// hip axis forward velocity
    #[output(dim = Dim::VELOCITY)]
    vx: Slot,
    /// hip axis height above the ground
    #[output(dim = Dim::LENGTH)]
    height: Slot,
    /// trunk pitch, positive leaning forward
    #[output(dim = Dim::ANGLE)]
    pitch: Slot,
    /// heel strikes so far (alternating feet)
    #[output]
    steps: Slot,
    /// 1 once the trunk is too low or too pitched (latched)
    #[output]
    fallen: Slot,
    /// mean forward speed over the last whole gait cycle (two steps); 0 before the first
    #[output(dim = Dim::VELOCITY)]
    cycle_speed: Slot,
    /// physics steps per tick (0.25 ms each at 1 kHz: speed within 1 % of 16 substeps, the
    /// convergence table of docs/runbot.md)
    #[param(default = 4, ge = 1.0, le = 1000.0)]
    substeps: usize,
    /// rapier solver iterations (TGS small steps) per physics step
    #[param(default = 4, ge = 1.0, le = 100.0)]
    solver_iterations: usize,
    /// trunk mass incl. hip servos (70 % of the total)
    #[param(dim = Dim::MASS, default = 0.40, gt = 0.0)]
    trunk_mass: f64,
    /// trunk moment of inertia about its centre of mass (kg·m²)
    #[param(dim = INERTIA, default = 8.0e-4, gt = 0.0)]
    trunk_inertia: f64,
    /// trunk centre of mass before the hip axis (seed 003: about 3 cm)
    #[param(dim = Dim::LENGTH, default = 0.03)]
    trunk_com_x: f64,
    /// trunk centre of mass above the hip axis (negative: below; not given by the papers:
    /// calibrated on the paper's observables — a slow gait near 0.41 m/s exists, the widest
    /// Θ_ES,h range — not on speed; docs/runbot.md)
    #[param(dim = Dim::LENGTH, default = -0.01)]
    trunk_com_y: f64,
    /// thigh mass incl. the knee servo
    #[param(dim = Dim::MASS, default = 0.06, gt = 0.0)]
    thigh_mass: f64,
    /// shank mass incl. the foot
    #[param(dim = Dim::MASS, default = 0.025, gt = 0.0)]
    shank_mass: f64,
    /// hip axis to knee axis
    #[param(dim = Dim::LENGTH, default = 0.115, gt = 0.0)]
    thigh_length: f64,
    /// knee axis to the sole's lowest point (straight leg: 23 cm in all)
    #[param(dim = Dim::LENGTH, default = 0.115, gt = 0.0)]
    shank_length: f64,
    /// foot length (seed 003: 4.5 cm)
    #[param(dim = Dim::LENGTH, default = 0.045, gt = 0.0)]
    foot_length: f64,
    /// sole arc radius (seed 003: half the leg length)
    #[param(dim = Dim::LENGTH, default = 0.115, gt = 0.0)]
    foot_radius: f64,
    /// foot centre ahead of the shank axis (heel 1.5 cm behind, toe 3 cm ahead)
    #[param(dim = Dim::LENGTH, default = 0.0075)]
    foot_offset: f64,
    /// foot–ground friction coefficient
    #[param(default = 0.8, ge = 0.0)]
    friction: f64,
    /// foot–ground restitution (impacts inelastic, appendix B)
    #[param(default = 0.0, ge = 0.0, le = 1.0)]
    restitution: f64,
    /// natural frequency of the sole–floor contact's compliance (rapier soft contact)
    #[param(dim = Dim::FREQUENCY, default = 60.0, gt = 0.0)]
    contact_frequency: f64,
    /// damping ratio of the sole–floor contact's compliance
    #[param(default = 10.0, ge = 0.0)]
    contact_damping: f64,
    /// hip k_b = stall torque / rated voltage (HS-475HB)
    #[param(dim = Dim::TORQUE_PER_VOLT, default = HIP_KB)]
    hip_kb: f64,
    /// hip k_a = stall torque / no-load speed
    #[param(dim = Dim::TORQUE_PER_ANGULAR_VELOCITY, default = HIP_KA, gt = 0.0)]
    hip_ka: f64,
    /// hip torque limit (stall torque)
    #[param(dim = Dim::TORQUE, default = HIP_STALL, gt = 0.0)]
    hip_max_torque: f64,
    /// knee k_b (PARK HPXF)
    #[param(dim = Dim::TORQUE_PER_VOLT, default = KNEE_KB)]
    knee_kb: f64,
    /// knee k_a
    #[param(dim = Dim::TORQUE_PER_ANGULAR_VELOCITY, default = KNEE_KA, gt = 0.0)]
    knee_ka: f64,
    /// knee torque limit (stall torque)
    #[param(dim = Dim::TORQUE, default = KNEE_STALL, gt = 0.0)]
    knee_max_torque: f64,
    /// servo rotor inertia reflected through the gears (J_r·N²), added to the thigh about the
    /// hip: eq. 13's I1 = k_a·τ_m with τ_m = 5.4 ms
    #[param(dim = INERTIA, default = 5e-4, ge = 0.0)]
    hip_rotor_inertia: f64,
    /// knee servo reflected rotor inertia, added to the shank about the knee (the same τ_m,
    /// k_a = 0.0093)
    #[param(dim = INERTIA, default = 5e-5, ge = 0.0)]
    knee_rotor_inertia: f64,
    /// hip gear-train Coulomb friction (solved as a velocity-zero motor bounded by this torque)
    #[param(dim = Dim::TORQUE, default = 0.05, ge = 0.0)]
    hip_friction: f64,
    /// knee gear-train Coulomb friction
    #[param(dim = Dim::TORQUE, default = 0.02, ge = 0.0)]
    knee_friction: f64,
    /// mechanical stop against hyperextension
    #[param(dim = Dim::ANGLE, default = 180.0 * DEG)]
    knee_stop: f64,
    /// deepest knee flexion the mechanism allows
    #[param(dim = Dim::ANGLE, default = 30.0 * DEG)]
    knee_min: f64,
    /// foot contact threshold on the normal force (off below half of it)
    #[param(dim = Dim::FORCE, default = 0.5)]
    contact_force: f64,
    /// shortest time between two heel strikes (longer than a double support, seed 004: < 30 ms;
    /// shorter than any step)
    #[param(dim = Dim::TIME, default = 0.05, ge = 0.0)]
    strike_refractory: f64,
    /// foot sensor output while in contact (Θ_G = 2 V sits between 0 and this)
    #[param(dim = Dim::VOLTAGE, default = 5.0)]
    sensor_voltage: f64,
    /// forward speed at t = 0 (the hand that launches the robot)
    #[param(dim = Dim::VELOCITY, default = 0.3)]
    initial_speed: f64,
    /// left (stance) leg's forward tilt from vertical at t = 0
    #[param(dim = Dim::ANGLE, default = 5.0 * DEG)]
    initial_stance: f64,
    /// right (swing) hip angle at t = 0
    #[param(dim = Dim::ANGLE, default = 80.0 * DEG)]
    initial_swing_hip: f64,
    /// right (swing) knee angle at t = 0
    #[param(dim = Dim::ANGLE, default = 140.0 * DEG)]
    initial_swing_knee: f64,
    /// trunk pitch at t = 0 (+ = leaning forward)
    #[param(dim = Dim::ANGLE, default = 0.0)]
    initial_pitch: f64,
    /// fallen when the hip axis is lower than this
    #[param(dim = Dim::LENGTH, default = 0.12)]
    fall_height: f64,
    /// fallen when |pitch| exceeds this
    #[param(dim = Dim::ANGLE, default = 60.0 * DEG)]
    fall_pitch: f64,
    /// gravitational acceleration
    #[param(dim = GRAVITY, default = 9.81)]
    gravity: f64,
    #[state]
    body: Body,
    /// What `output` writes, sensed at the end of the previous `update`.
    #[state]
    s: Sensed,
    #[state]
    gait: Gait,
    #[state]
    time: f64,
}

/// Values written by `output()`, computed at the end of the previous `update()`.
#[derive(Clone, Copy, Default, StateField)]
struct Sensed {
    #[state]
    angle: [f64; 4],
    #[state]
    force: [f64; 2],
    #[state]
    contact: [bool; 2],
    #[state]
    x: f64,
    #[state]
    vx: f64,
    #[state]
    height: f64,
    #[state]
    pitch: f64,
}

/// Gait bookkeeping: strikes, cycles, the fall.
#[derive(Clone, Copy, Default, StateField)]
struct Gait {
    #[state]
    steps: u64,
    #[state]
    last_foot: Option<usize>,
    /// (time, x) of the first heel strike.
    #[state]
    first_strike: Option<(f64, f64)>,
    /// (time, x) of the latest strike that closes a whole number of gait cycles since the first.
    #[state]
    last_cycle_end: Option<(f64, f64)>,
    /// (time, x) of the last three strikes, newest last.
    #[state]
    recent: [(f64, f64); 3],
    #[state]
    cycle_speed: f64,
    #[state]
    fallen: bool,
    #[state]
    fall_time: f64,
    #[state]
    max_pitch: f64,
}

impl Gait {
    fn new() -> Self {
        Gait {
            fall_time: f64::NAN,
            ..Default::default()
        }
    }
}

impl RunBot {
    /// Read the world into `self.s`; `force` is the mean normal force of each foot.
    fn sense(&mut self, force: &[f64; 2]) {
        let b = &self.body;
        let trunk_a = b.angle_of(b.trunk);
        let wrap = |a: f64| {
            let mut a = a % (2.0 * PI);
            if a > PI {
                a -= 2.0 * PI;
            } else if a < -PI {
                a += 2.0 * PI;
            }
            a
        };
        for (side, &f) in force.iter().enumerate() {
            let th = b.angle_of(b.thigh[side]);
            let sh = b.angle_of(b.shank[side]);
            self.s.angle[side] = PI / 2.0 + wrap(th - trunk_a);
            self.s.angle[2 + side] = PI + wrap(sh - th);
            self.s.force[side] = f;
            // Hysteresis: on above the threshold, off below half of it.
            let on = self.s.contact[side];
            self.s.contact[side] = f > if on { 0.5 } else { 1.0 } * self.contact_force;
        }
        let trunk = &b.world.bodies[b.trunk];
        let hip = trunk.translation();
        self.s.x = hip.x as f64 - b.x0;
        self.s.height = hip.y as f64;
        self.s.vx = trunk.velocity_at_point(hip).x as f64;
        self.s.pitch = -wrap(trunk_a);
    }

    fn gait(&mut self, rising: [bool; 2]) {
        let g = &mut self.gait;
        let pitch = self.s.pitch.abs();
        if !g.fallen {
            g.max_pitch = g.max_pitch.max(pitch);
        }
        if !g.fallen && (self.s.height < self.fall_height || pitch > self.fall_pitch) {
            g.fallen = true;
            g.fall_time = self.time;
        }
        if g.fallen {
            return;
        }
        for (side, &r) in rising.iter().enumerate() {
            // A strike alternates feet and comes at least `strike_refractory` after the last
            // one: a bouncing foot, or the old stance foot touching again within the double
            // support, is not a step.
            let too_soon = g.steps > 0 && self.time - g.recent[2].0 < self.strike_refractory;
            if !r || g.last_foot == Some(side) || too_soon {
                continue;
            }
            g.last_foot = Some(side);
            g.steps += 1;
            let now = (self.time, self.s.x);
            g.recent = [g.recent[1], g.recent[2], now];
            match g.first_strike {
                None => g.first_strike = Some(now),
                Some(_) if (g.steps - 1) % 2 == 0 => g.last_cycle_end = Some(now),
                Some(_) => {}
            }
            if g.steps >= 3 {
                let (t0, x0) = g.recent[0];
                if now.0 > t0 {
                    g.cycle_speed = (now.1 - x0) / (now.0 - t0);
                }
            }
        }
    }
}

impl Module for RunBot {
    fn init(&mut self, b: &Build) -> Result<(), BuildError> {
        let geo = Geometry {
            trunk_mass: self.trunk_mass,
            trunk_inertia: self.trunk_inertia,
            trunk_com: (self.trunk_com_x, self.trunk_com_y),
            thigh_mass: self.thigh_mass,
            shank_mass: self.shank_mass,
            thigh_len: self.thigh_length,
            shank_len: self.shank_length,
            foot_len: self.foot_length,
            foot_radius: self.foot_radius,
            foot_offset: self.foot_offset,
            friction: self.friction,
            restitution: self.restitution,
            knee_stop: self.knee_stop,
            knee_min: self.knee_min,
            hip_rotor: self.hip_rotor_inertia,
            knee_rotor: self.knee_rotor_inertia,
            contact_hz: self.contact_frequency,
            contact_zeta: self.contact_damping,
        };
        if geo.foot_len >= 2.0 * geo.foot_radius {
            return Err(b.param_error(
                "foot_length",
                "`foot_length` must be shorter than the sole arc's diameter",
            ));
        }
        let hip = Motor {
            kb: self.hip_kb,
            ka: self.hip_ka,
            max: self.hip_max_torque,
            friction: self.hip_friction,
        };
        let knee = Motor {
            kb: self.knee_kb,
            ka: self.knee_ka,
            max: self.knee_max_torque,
            friction: self.knee_friction,
        };
        let init = Initial {
            speed: self.initial_speed,
            stance: self.initial_stance,
            swing_hip: self.initial_swing_hip,
            swing_knee: self.initial_swing_knee,
            pitch: self.initial_pitch,
        };
        self.body = Body::new(
            &geo,
            &init,
            [hip, hip, knee, knee],
            self.gravity,
            b.dt,
            self.substeps,
            self.solver_iterations,
        );
        self.gait = Gait::new();
        // (No `detect_collisions` here: called before the first step it leaves rapier's island
        // manager with no active body, freezing the world.)
        self.sense(&[0.0; 2]);
        // A foot already loaded at t = 0 is not a heel strike.
        self.gait.last_foot = None;
        Ok(())
    }

    fn output(&mut self, s: &mut Signals) {
        for i in 0..4 {
            s.set(self.angle[i], self.s.angle[i]);
        }
        for side in 0..2 {
            let c = self.s.contact[side];
            s.set(self.contact[side], if c { 1.0 } else { 0.0 });
            s.set(self.foot[side], if c { self.sensor_voltage } else { 0.0 });
            s.set(self.force[side], self.s.force[side]);
        }
        s.set(self.x, self.s.x);
        s.set(self.vx, self.s.vx);
        s.set(self.height, self.s.height);
        s.set(self.pitch, self.s.pitch);
        s.set(self.steps, self.gait.steps as f64);
        s.set(self.fallen, if self.gait.fallen { 1.0 } else { 0.0 });
        s.set(self.cycle_speed, self.gait.cycle_speed);
    }

    fn update(&mut self, s: &mut Signals) {
        let v = self.v.map(|slot| s.get(slot));
        self.body.set_motors(v);
        let impulse = self.body.step();
        let dt = self.body.dt();
        self.time = s.time + dt;
        let force = [impulse[0] / dt, impulse[1] / dt];
        let before = self.s.contact;
        self.sense(&force);
        let rising = [
            self.s.contact[0] && !before[0],
            self.s.contact[1] && !before[1],
        ];
        self.gait(rising);
    }

    fn report(&self, out: &mut dyn FnMut(&str, f64)) {
        let g = &self.gait;
        out("distance", self.s.x);
        out("steps", g.steps as f64);
        out("falls", if g.fallen { 1.0 } else { 0.0 });
        if g.fallen {
            out("fall_time", g.fall_time);
        }
        let speed = match (g.first_strike, g.last_cycle_end) {
            (Some((t0, x0)), Some((t1, x1))) if t1 > t0 => (x1 - x0) / (t1 - t0),
            _ => 0.0,
        };
        out("speed", speed);
        out("speed_leg_lengths", speed / self.body.leg);
        out("max_pitch", g.max_pitch);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use spinet_engine::harness::Harness;

    #[test]
    fn servo_constants_follow_the_datasheets() {
        // HS-475HB: 5.5 kgf·cm = 0.539 N·m at 6 V; 60° in 0.18 s = 5.82 rad/s.
        assert!((servo::HIP_STALL - 0.539).abs() < 1e-3);
        assert!((servo::HIP_KB - 0.0899).abs() < 1e-4);
        assert!((servo::HIP_KA - 0.0927).abs() < 1e-4);
        // No-load speed = k_b·V/k_a at the rated voltage.
        assert!(
            (servo::HIP_KB * servo::HIP_VOLTS / servo::HIP_KA - servo::HIP_NO_LOAD).abs() < 1e-9
        );
        assert!((servo::KNEE_KB * servo::KNEE_VOLTS / servo::KNEE_KA - 21.0).abs() < 1e-9);
    }

    #[test]
    fn positive_voltage_moves_a_joint_forward() {
        // The right leg starts in the air: drive its hip and knee forward (extensor) and the
        // angles must grow, in the paper's convention.
        let mut h = Harness::new(&RunBot::decl(), &[], 0.001).unwrap();
        h.tick();
        let (hip0, knee0) = (h.get("hip_r"), h.get("knee_r"));
        assert!((hip0 - 80.0 * DEG).abs() < 1e-3, "hip_r starts at {hip0}");
        assert!(
            (knee0 - 140.0 * DEG).abs() < 1e-3,
            "knee_r starts at {knee0}"
        );
        assert!((h.get("knee_l") - PI).abs() < 1e-3, "stance knee straight");
        h.set("v_hip_r", 6.0);
        h.set("v_knee_r", 4.8);
        h.ticks(30);
        assert!(
            h.get("hip_r") > hip0 + 5.0 * DEG,
            "hip_r {}",
            h.get("hip_r")
        );
        assert!(
            h.get("knee_r") > knee0 + 10.0 * DEG,
            "knee_r {}",
            h.get("knee_r")
        );
        // The knee stop holds at 180°.
        h.ticks(200);
        assert!(h.get("knee_r") <= PI + 1.0 * DEG);
    }

    #[test]
    fn the_stance_foot_carries_the_weight() {
        let mut h = Harness::new(&RunBot::decl(), &[], 0.001).unwrap();
        h.ticks(30);
        assert_eq!(h.get("contact_l"), 1.0);
        assert_eq!(h.get("contact_r"), 0.0);
        assert_eq!(h.get("foot_l"), 5.0);
        assert_eq!(h.get("foot_r"), 0.0);
        // 0.57 kg in all: about 5.6 N, give or take the dynamics of a leg rolling over.
        let mut sum = 0.0;
        for _ in 0..20 {
            h.tick();
            sum += h.get("force_l");
        }
        let f = sum / 20.0;
        assert!(f > 2.0 && f < 12.0, "stance force {f} N");
    }
}
