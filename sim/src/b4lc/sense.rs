//! What the B4LC plant senses after each tick (joints, feet, IMUs, the CoM) and what it keeps
//! track of over the run (the fall, energy, sway, peak torques).

use super::anthro;
use super::body::NJ;
use super::B4lc;
use rapier3d::prelude::{Rotation, Vector};
use spinet_engine::state::StateField;

/// What `output` writes: the world as sensed at the end of the previous `update`.
#[derive(Clone, Copy, Default, StateField)]
pub(super) struct Sensed {
    #[state]
    pub(super) q: [f64; NJ],
    #[state]
    pub(super) w: [f64; NJ],
    /// Per foot: heel, toe normal force (N).
    #[state]
    pub(super) foot: [[f64; 2]; 2],
    #[state]
    pub(super) load_frac: [f64; 2],
    #[state]
    pub(super) contact: [bool; 2],
    #[state]
    pub(super) pelvis: [f64; 3],
    #[state]
    pub(super) pelvis_rate: [f64; 3],
    #[state]
    pub(super) pelvis_acc: [f64; 3],
    /// Pelvis CoM velocity (world) at the last sensing, for the acceleration.
    #[state]
    pub(super) pelvis_v: [f64; 3],
    #[state]
    pub(super) trunk: [f64; 2],
    #[state]
    pub(super) trunk_rate: [f64; 2],
    /// Per side: CoM − ankle joint centre (forward, left), heading frame.
    #[state]
    pub(super) com_ankle: [[f64; 2]; 2],
    /// CoM velocity (forward, left), heading frame.
    #[state]
    pub(super) com_v: [f64; 2],
    /// CoM, world.
    #[state]
    pub(super) com: [f64; 3],
    /// CoM horizontal velocity, world.
    #[state]
    pub(super) com_vw: [f64; 2],
    /// Pelvis body origin (mid hip joint centres) height.
    #[state]
    pub(super) hip_z: f64,
}

/// Over the run.
#[derive(Clone, Copy, Default, StateField)]
pub(super) struct Track {
    #[state]
    pub(super) com0: [f64; 2],
    #[state]
    pub(super) fallen: bool,
    #[state]
    pub(super) fall_time: f64,
    /// ∫ Σ|τ·ω| dt (J).
    #[state]
    pub(super) energy: f64,
    #[state]
    pub(super) max_trunk_pitch: f64,
    #[state]
    pub(super) max_pelvis_roll: f64,
    /// Horizontal CoM distance from its start: max, sum of squares, samples.
    #[state]
    pub(super) sway_max: f64,
    #[state]
    pub(super) sway_sq: f64,
    #[state]
    pub(super) sway_n: u64,
    /// Largest |τ| applied per joint (after the clamp), and the largest |τ_cmd|/τ_max.
    #[state]
    pub(super) peak: [f64; NJ],
    #[state]
    pub(super) peak_ratio: f64,
    /// Foot strikes (contact rising on force) after at least `MIN_SWING` off the ground,
    /// alternating feet only: a foot that touches down again before the other one did, or
    /// after a brief loss of contact (chatter, the first settling ticks), is not a step.
    #[state]
    pub(super) steps: u64,
    #[state]
    pub(super) was_contact: [bool; 2],
    /// Per foot: when its contact last ended.
    #[state]
    pub(super) lift: [f64; 2],
    /// Side of the last counted strike (0 left, 1 right; 2 = none yet) and its time.
    #[state]
    pub(super) last_side: u32,
    #[state]
    pub(super) last_strike: f64,
    /// Step length (forward distance, heading frame, from the other ankle to the striking
    /// one at the strike) and step time (between consecutive strikes): n, Σ, Σ².
    #[state]
    pub(super) step_n: u64,
    #[state]
    pub(super) step_len: [f64; 2],
    #[state]
    pub(super) step_time: [f64; 2],
    /// The same steps by the foot that struck (0 left, 1 right): n and Σ length, so that a
    /// limp (one foot's steps shorter) shows where the mean over both hides it.
    #[state]
    pub(super) side_n: [u64; 2],
    #[state]
    pub(super) side_len: [f64; 2],
}

/// Shortest time off the ground before a touch-down counts as a step: a swing lasts
/// 0.2–0.4 s, contact chatter and the settling of the first ticks a few ms.
const MIN_SWING: f64 = 0.1;

/// Joint indices (`anthro::JOINTS`) of the ankles (Y, X of both legs) and the hips (Y, X, Z).
const ANKLES: [usize; 4] = [7, 8, 16, 17];
const HIPS: [usize; 6] = [3, 4, 5, 12, 13, 14];

/// Mean and standard deviation of n samples from their sum and sum of squares.
pub(super) fn mean_sd(n: u64, s: [f64; 2]) -> (f64, f64) {
    if n == 0 {
        return (f64::NAN, f64::NAN);
    }
    let m = s[0] / n as f64;
    (m, (s[1] / n as f64 - m * m).max(0.0).sqrt())
}

/// ZYX (yaw, pitch, roll) angles of `r`: roll + = left side up, pitch + = forward (nose
/// down), yaw + = turned left.
pub(crate) fn zyx(r: Rotation) -> [f64; 3] {
    let (fx, fy, fz) = {
        let f = r * Vector::X;
        (f.x as f64, f.y as f64, f.z as f64)
    };
    let yz = (r * Vector::Y).z as f64;
    let zz = (r * Vector::Z).z as f64;
    [yz.atan2(zz), (-fz).clamp(-1.0, 1.0).asin(), fy.atan2(fx)]
}

/// World vector → heading frame of yaw `psi` (forward, left, up).
fn heading(v: [f64; 3], psi: f64) -> [f64; 3] {
    let (s, c) = psi.sin_cos();
    [c * v[0] + s * v[1], -s * v[0] + c * v[1], v[2]]
}

fn arr(v: Vector) -> [f64; 3] {
    [v.x as f64, v.y as f64, v.z as f64]
}

impl B4lc {
    /// Read the world into `self.s`; `force` is each foot's mean heel and toe normal force.
    pub(super) fn sense(&mut self, force: &[[f64; 2]; 2]) {
        let b = &self.body;
        for i in 0..NJ {
            (self.s.q[i], self.s.w[i]) = b.joint(i);
        }
        let loads = force.map(|f| f[0] + f[1]);
        let total = loads[0] + loads[1];
        for side in 0..2 {
            self.s.foot[side] = force[side];
            self.s.load_frac[side] = if total > 1e-9 {
                loads[side] / total
            } else {
                0.5
            };
            let on = self.s.contact[side];
            self.s.contact[side] = loads[side]
                > if on {
                    self.contact_off
                } else {
                    self.contact_on
                };
        }
        let pel = b.rb(anthro::PELVIS);
        let p = zyx(*pel.rotation());
        let psi = p[2];
        self.s.pelvis = p;
        let pw = heading(arr(pel.angvel()), psi);
        self.s.pelvis_rate = pw;
        let pv = arr(pel.linvel());
        if self.tick_dt > 0.0 && self.time > 0.0 {
            let a = [0, 1, 2].map(|k| (pv[k] - self.s.pelvis_v[k]) / self.tick_dt);
            self.s.pelvis_acc = heading(a, psi);
        }
        self.s.pelvis_v = pv;
        self.s.hip_z = pel.translation().z as f64;
        let tor = b.rb(anthro::TORSO);
        let t = zyx(*tor.rotation());
        self.s.trunk = [t[0], t[1]];
        let tw = heading(arr(tor.angvel()), psi);
        self.s.trunk_rate = [tw[0], tw[1]];
        let (c, v) = b.com();
        self.s.com = c;
        self.s.com_vw = [v[0], v[1]];
        let vh = heading(v, psi);
        self.s.com_v = [vh[0], vh[1]];
        for side in 0..2 {
            let a = arr(b.ankle(side));
            let d = heading([c[0] - a[0], c[1] - a[1], 0.0], psi);
            self.s.com_ankle[side] = [d[0], d[1]];
        }
    }

    /// The XcoM (CoM + v/ω0), world, horizontal.
    fn xcom(&self) -> [f64; 2] {
        let (c, v) = (self.s.com, self.s.com_vw);
        [c[0] + v[0] / self.omega0, c[1] + v[1] / self.omega0]
    }

    /// The fall, energy, sway and extremes, after each tick with the applied torques `tau`
    /// and the commanded speed `v_ref`.
    pub(super) fn bookkeeping(&mut self, tau: &[f64; NJ], v_ref: f64, dt: f64) {
        let xcom = self.xcom();
        let t = &mut self.track;
        if !t.fallen && self.s.hip_z < self.fall_height {
            t.fallen = true;
            t.fall_time = self.time;
        }
        let p: f64 = tau.iter().zip(&self.s.w).map(|(a, b)| (a * b).abs()).sum();
        t.energy += p * dt;
        if t.fallen {
            return;
        }
        // This tick belongs to the cycle a strike found at its end closes.
        let ankle = ANKLES.iter().map(|&i| tau[i].abs()).sum();
        let hip = HIPS.iter().map(|&i| tau[i].abs()).sum();
        let (x, v) = (self.s.com[0], self.s.com_v[0]);
        self.gait.tick(self.time, dt, ankle, hip, xcom, x, v, v_ref);
        for side in 0..2 {
            let on = self.s.contact[side];
            if !on && t.was_contact[side] {
                t.lift[side] = self.time;
            }
            let swung = self.time - t.lift[side] >= MIN_SWING;
            if on && !t.was_contact[side] && swung && t.last_side != side as u32 {
                if t.last_side < 2 {
                    let (a, b) = (self.body.ankle(side), self.body.ankle(1 - side));
                    let d = heading(
                        [(a.x - b.x) as f64, (a.y - b.y) as f64, 0.0],
                        self.s.pelvis[2],
                    );
                    let dt_step = self.time - t.last_strike;
                    t.step_n += 1;
                    t.step_len[0] += d[0];
                    t.step_len[1] += d[0] * d[0];
                    t.step_time[0] += dt_step;
                    t.step_time[1] += dt_step * dt_step;
                    t.side_n[side] += 1;
                    t.side_len[side] += d[0];
                }
                t.steps += 1;
                self.gait.strike(self.time, self.s.com[0], xcom);
                t.last_side = side as u32;
                t.last_strike = self.time;
            }
            t.was_contact[side] = on;
        }
        t.max_trunk_pitch = t.max_trunk_pitch.max(self.s.trunk[1].abs());
        t.max_pelvis_roll = t.max_pelvis_roll.max(self.s.pelvis[0].abs());
        let d = (self.s.com[0] - t.com0[0]).hypot(self.s.com[1] - t.com0[1]);
        t.sway_max = t.sway_max.max(d);
        t.sway_sq += d * d;
        t.sway_n += 1;
    }
}
