use spinet_engine::kind::{Build, BuildError};
use spinet_engine::prelude::*;

const MODULUS: Dim = Dim([-1, 1, -2, 0, 0]);
const AREA: Dim = Dim([2, 0, 0, 0, 0]);
const DAMPING: Dim = Dim([0, 1, -1, 0, 0]);
const GRAVITY: Dim = Dim([1, 0, -2, 0, 0]);

/// The waist rod's forces on the two bipeds of the decomposed quadruped, estimated from the
/// rod's state as seed 001 (Anjidani, §2, eq. 3, Table 2) does: F_x1 = d/dt ∂L/∂ȧ₁ − ∂L/∂a₁
/// (and likewise for b₁, a₂, b₂) with the rod's Lagrangian L = T − U,
/// T = M/6·(ȧ₁² + ȧ₁ȧ₂ + ȧ₂² + ḃ₁² + ḃ₁ḃ₂ + ḃ₂²) (the kinetic energy of a uniform rod whose
/// points interpolate its ends, eq. 1; the seed's extra M/24 rotation term counts the
/// rotation twice and is left out by default, docs/rabbit-research.md §1.4) and
/// U = E·A/(2l)·(len − l)² + M·g/2·(b₁ + b₂); `seed_rotation` adds the seed's term as printed
/// (see [`seed_rotation`]). That gives the force each biped exerts on its
/// end, F₁ = M/3·p̈₁ + M/6·p̈₂ + (0, M·g/2) − k·(len − l)·û (û from end 1 to end 2,
/// k = E·A/l) and F₂ likewise with +k·(len − l)·û, and the rod's force on the bipeds
/// F_ext,i = −F_i, the external force of each biped's `hzd_feedback`. A damping c·l̇en along
/// the rod may be added (0: the seed's elastic rod). The ends' accelerations p̈ᵢ are not
/// measured: they are the finite difference of the ends' velocities between the previous tick
/// and this one (the seed's one-step lag), optionally low-passed with time constant
/// `accel_filter`. In the first tick (no previous velocity) the output is the seed's starting
/// value F_ext = (0, −M·g/2) on each biped plus the spring.
#[derive(Kind)]
#[kind(name = "rod_force", family = "hzd", stateful)]
pub struct RodForce {
    /// rod end position (a₁, b₁, a₂, b₂): `{}`
    #[input(dim = Dim::LENGTH, feedthrough, names = ["a1", "b1", "a2", "b2"])]
    p: [Slot; 4],
    /// rod end velocity: `{}`
    #[input(dim = Dim::VELOCITY, feedthrough, names = ["da1", "db1", "da2", "db2"])]
    v: [Slot; 4],
    /// the rod's force on biped 1 (F_ext1) and biped 2 (F_ext2), eq. 3: `{}`
    #[output(dim = Dim::FORCE, names = ["f1_x", "f1_y", "f2_x", "f2_y"])]
    f: [Slot; 4],
    /// Young's modulus E (seed Table 3: 1e5 N/m²)
    #[param(dim = MODULUS, default = 1.0e5, ge = 0.0)]
    modulus: f64,
    /// cross-section A (seed Table 3: 1e-3 m²)
    #[param(dim = AREA, default = 1.0e-3, ge = 0.0)]
    area: f64,
    /// rod mass M (seed Table 3: 20 kg)
    #[param(dim = Dim::MASS, default = 20.0, ge = 0.0)]
    mass: f64,
    /// rest length l
    #[param(dim = Dim::LENGTH, default = 1.0, gt = 0.0)]
    length: f64,
    /// damping c along the rod (seed: none)
    #[param(dim = DAMPING, default = 0.0, ge = 0.0)]
    damping: f64,
    /// time constant of a first-order low-pass on the finite-difference accelerations (0: none)
    #[param(dim = Dim::TIME, default = 0.0, ge = 0.0)]
    accel_filter: f64,
    /// add the seed's extra rotation term M/24·(Δb·Δȧ − Δa·Δḃ)²/len² to T, as eq. 2 prints
    /// it (false: the uniform rod's T alone, which already holds its rotation)
    #[param(default = false)]
    seed_rotation: bool,
    /// gravitational acceleration g
    #[param(dim = GRAVITY, default = 9.81)]
    gravity: f64,
    #[dt]
    dt: f64,
    /// The previous tick's end velocities, and whether there is one.
    #[state]
    v_prev: [f64; 4],
    #[state]
    started: bool,
    /// The (filtered) accelerations (ä₁, b̈₁, ä₂, b̈₂).
    #[state]
    acc: [f64; 4],
}

impl RodForce {
    /// F_ext1, F_ext2 = −(F₁, F₂) of eq. 3 for end positions `p`, velocities `v` and
    /// accelerations `acc` (each a₁, b₁, a₂, b₂).
    pub fn forces(&self, p: &[f64; 4], v: &[f64; 4], acc: &[f64; 4]) -> [f64; 4] {
        let m = self.mass;
        let d = (p[2] - p[0], p[3] - p[1]);
        let len = d.0.hypot(d.1);
        let e = if len > 0.0 {
            (d.0 / len, d.1 / len)
        } else {
            (0.0, 0.0)
        };
        let rate = (v[2] - v[0]) * e.0 + (v[3] - v[1]) * e.1;
        let k = self.modulus * self.area / self.length;
        let tension = k * (len - self.length) + self.damping * rate;
        let w = 0.5 * m * self.gravity;
        let f1 = (
            m / 3.0 * acc[0] + m / 6.0 * acc[2] - tension * e.0,
            m / 3.0 * acc[1] + m / 6.0 * acc[3] + w - tension * e.1,
        );
        let f2 = (
            m / 6.0 * acc[0] + m / 3.0 * acc[2] + tension * e.0,
            m / 6.0 * acc[1] + m / 3.0 * acc[3] + w + tension * e.1,
        );
        let r = if self.seed_rotation {
            seed_rotation(m, p, v, acc)
        } else {
            [0.0; 4]
        };
        [-f1.0 - r[0], -f1.1 - r[1], -f2.0 - r[2], -f2.1 - r[3]]
    }

    /// This tick's accelerations: the filter state moved towards the finite difference.
    fn acceleration(&self, v: &[f64; 4]) -> [f64; 4] {
        if !self.started {
            return [0.0; 4];
        }
        let a = if self.accel_filter > 0.0 {
            self.dt / (self.dt + self.accel_filter)
        } else {
            1.0
        };
        std::array::from_fn(|i| {
            let raw = (v[i] - self.v_prev[i]) / self.dt;
            self.acc[i] + a * (raw - self.acc[i])
        })
    }
}

/// What the seed's extra kinetic-energy term T_r = M/24·(Δb·Δȧ − Δa·Δḃ)²/len² (eq. 2 as
/// printed: ½·(M·len²/12)·α̇², the rod's rotation a second time, docs/rabbit-research.md §1.4)
/// adds to the force each biped exerts on its end, by d/dt ∂T_r/∂ṗᵢ − ∂T_r/∂pᵢ:
/// F₂ʳ = M/12·(P⊥·Δp̈ − û·w²/len) and F₁ʳ = −F₂ʳ, with Δ = end 2 − end 1, û = Δp/len,
/// P⊥ = I − û·ûᵀ and w = n̂·Δṗ the ends' relative velocity across the rod (w = len·α̇): the
/// inertia of a second M·len²/12 about the rod's centre and its centripetal pull. For end
/// positions `p`, velocities `v` and accelerations `acc` (each a₁, b₁, a₂, b₂); returns
/// (F₁ʳ, F₂ʳ).
pub fn seed_rotation(m: f64, p: &[f64; 4], v: &[f64; 4], acc: &[f64; 4]) -> [f64; 4] {
    let d = (p[2] - p[0], p[3] - p[1]);
    let len = d.0.hypot(d.1);
    if len <= 0.0 {
        return [0.0; 4];
    }
    let e = (d.0 / len, d.1 / len);
    let n = (e.1, -e.0);
    let w = n.0 * (v[2] - v[0]) + n.1 * (v[3] - v[1]);
    let across = n.0 * (acc[2] - acc[0]) + n.1 * (acc[3] - acc[1]);
    let f2 = (
        m / 12.0 * (across * n.0 - e.0 * w * w / len),
        m / 12.0 * (across * n.1 - e.1 * w * w / len),
    );
    [-f2.0, -f2.1, f2.0, f2.1]
}

impl Module for RodForce {
    fn init(&mut self, _b: &Build) -> Result<(), BuildError> {
        self.started = false;
        self.acc = [0.0; 4];
        Ok(())
    }
    fn output(&mut self, s: &mut Signals) {
        let p = self.p.map(|k| s.get(k));
        let v = self.v.map(|k| s.get(k));
        let f = self.forces(&p, &v, &self.acceleration(&v));
        for (&slot, &v) in self.f.iter().zip(&f) {
            s.set(slot, v);
        }
    }
    fn update(&mut self, s: &mut Signals) {
        let v = self.v.map(|k| s.get(k));
        self.acc = self.acceleration(&v);
        self.v_prev = v;
        self.started = true;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use spinet_engine::harness::Harness;
    use spinet_engine::kind::ParamValue::{Bool, Number};

    fn set(h: &mut Harness, p: [f64; 4], v: [f64; 4]) {
        for (k, n) in ["a1", "b1", "a2", "b2"].iter().enumerate() {
            h.set(n, p[k]);
            h.set(&format!("d{n}"), v[k]);
        }
    }
    fn get(h: &Harness) -> [f64; 4] {
        ["f1_x", "f1_y", "f2_x", "f2_y"].map(|n| h.get(n))
    }

    #[test]
    fn starts_with_the_rods_weight_and_adds_hookes_law() {
        // At rest and unstretched: F_ext = (0, −M g/2) on each biped (the seed's start).
        let mut h = Harness::new(&RodForce::decl(), &[], 0.001).unwrap();
        set(&mut h, [0.0, 1.0, -1.0, 1.0], [0.7, 0.0, 0.7, 0.0]);
        h.tick();
        let w = 20.0 * 9.81 / 2.0;
        assert_eq!(get(&h), [0.0, -w, 0.0, -w]);
        // Stretched by 0.2 m along a rod at 30°: k = E·A/l = 100 N/m pulls each end towards
        // the other with 20 N; constant velocities, so no inertial force.
        let (c, s) = (30f64.to_radians().cos(), 30f64.to_radians().sin());
        let p = [0.0, 1.0, 1.2 * c, 1.0 + 1.2 * s];
        for _ in 0..3 {
            set(&mut h, p, [0.5, 0.1, 0.5, 0.1]);
            h.tick();
        }
        let f = get(&h);
        let want = [20.0 * c, 20.0 * s - w, -20.0 * c, -20.0 * s - w];
        for k in 0..4 {
            assert!(
                (f[k] - want[k]).abs() < 1e-9,
                "{k}: {} vs {}",
                f[k],
                want[k]
            );
        }
    }

    #[test]
    fn accelerations_enter_with_the_rods_mass_matrix() {
        // End 1 accelerates at (2, −1) m/s², end 2 at (0, 3): F₁ = M/3·p̈₁ + M/6·p̈₂ + weight,
        // F₂ = M/6·p̈₁ + M/3·p̈₂ + weight, estimated from the velocities' differences.
        let dt = 0.001;
        let params = [("mass", Number(12.0)), ("modulus", Number(0.0))];
        let mut h = Harness::new(&RodForce::decl(), &params, dt).unwrap();
        let acc = [2.0, -1.0, 0.0, 3.0];
        for i in 0..5 {
            let t = i as f64 * dt;
            set(&mut h, [0.0, 1.0, -1.0, 1.0], acc.map(|a| a * t));
            h.tick();
        }
        let f = get(&h);
        let w = 6.0 * 9.81;
        let want = [
            -(4.0 * 2.0 + 2.0 * 0.0),
            -(-4.0 + 2.0 * 3.0 + w),
            -(2.0 * 2.0 + 4.0 * 0.0),
            -(-2.0 + 4.0 * 3.0 + w),
        ];
        for k in 0..4 {
            assert!(
                (f[k] - want[k]).abs() < 1e-6,
                "{k}: {} vs {}",
                f[k],
                want[k]
            );
        }
        // A low-pass on the accelerations lags behind a step in them.
        let params = [
            ("mass", Number(12.0)),
            ("modulus", Number(0.0)),
            ("accel_filter", Number(0.01)),
        ];
        let mut h = Harness::new(&RodForce::decl(), &params, dt).unwrap();
        for i in 0..5 {
            set(
                &mut h,
                [0.0, 1.0, -1.0, 1.0],
                acc.map(|a| a * i as f64 * dt),
            );
            h.tick();
        }
        let lagged = get(&h)[0];
        assert!(lagged < 0.0 && lagged > 0.5 * want[0], "{lagged}");
    }

    #[test]
    fn the_seeds_rotation_term_adds_a_rod_inertia_and_its_centripetal_pull() {
        // A massless-spring rod of 1.2 m at 30°, spinning about its centre at ω = 2 rad/s and
        // speeding up at 3 rad/s²; its ends move as the rod's points do. The uniform rod's T
        // (the mass matrix) already gives each end M/3·p̈ᵢ + M/6·p̈ⱼ; the seed's extra term adds
        // the force of a second M·len²/12 about the centre: across the rod M/12·len·α̈ at
        // each end (opposite), along it M/12·len·ω² inwards.
        let (m, len, om, al) = (12.0, 1.2, 2.0, 3.0);
        let th = 30f64.to_radians();
        let (e, n) = ((th.cos(), th.sin()), (th.sin(), -th.cos()));
        // An end at p = c + r·(cos θ, sin θ), r = ±len/2, the centre c = (0, 1) at rest.
        let half = |sg: f64| {
            let r = sg * len / 2.0;
            let p = (r * e.0, 1.0 + r * e.1);
            let v = (-r * om * e.1, r * om * e.0);
            let a = (
                -r * al * e.1 - r * om * om * e.0,
                r * al * e.0 - r * om * om * e.1,
            );
            (p, v, a)
        };
        let (p1, v1, a1) = half(-1.0);
        let (p2, v2, a2) = half(1.0);
        let (p, v, a) = (
            [p1.0, p1.1, p2.0, p2.1],
            [v1.0, v1.1, v2.0, v2.1],
            [a1.0, a1.1, a2.0, a2.1],
        );
        let r = seed_rotation(m, &p, &v, &a);
        // End 2 is pushed forward along the rotation (−n̂ here) by M/12·len·α̈, the torque
        // (M·len²/12)·α̈ from two end forces on len/2 levers, and pulled inwards by M/12·len·ω².
        let want2 = (
            -m / 12.0 * len * al * n.0 - m / 12.0 * len * om * om * e.0,
            -m / 12.0 * len * al * n.1 - m / 12.0 * len * om * om * e.1,
        );
        let got = [r[2], r[3]];
        assert!(
            (got[0] - want2.0).abs() < 1e-9 && (got[1] - want2.1).abs() < 1e-9,
            "{r:?}"
        );
        assert!((r[0] + r[2]).abs() < 1e-12 && (r[1] + r[3]).abs() < 1e-12);
        // In the kind: off by default; on, the output (F_ext = −F) loses it. Constant
        // velocities (no acceleration), the ends parting across the rod: only the pull.
        let out = |on: bool| {
            let params = [
                ("mass", Number(m)),
                ("modulus", Number(0.0)),
                ("seed_rotation", Bool(on)),
            ];
            let mut h = Harness::new(&RodForce::decl(), &params, 0.001).unwrap();
            for _ in 0..3 {
                set(&mut h, p, v);
                h.tick();
            }
            get(&h)
        };
        let (off, on) = (out(false), out(true));
        let r = seed_rotation(m, &p, &v, &[0.0; 4]);
        assert!(r[2] * e.0 + r[3] * e.1 < -1.0, "pulls end 2 inwards: {r:?}");
        for k in 0..4 {
            assert!(
                (on[k] - (off[k] - r[k])).abs() < 1e-9,
                "{k}: {on:?} {off:?} {r:?}"
            );
        }
    }

    #[test]
    fn damping_acts_on_the_stretch_rate() {
        let params = [("damping", Number(40.0)), ("modulus", Number(0.0))];
        let mut h = Harness::new(&RodForce::decl(), &params, 0.001).unwrap();
        // The ends part at 0.5 m/s along a horizontal rod: 20 N pulls them together.
        set(&mut h, [0.0, 1.0, 1.0, 1.0], [-0.25, 0.0, 0.25, 0.0]);
        h.tick();
        let f = get(&h);
        assert!(
            (f[0] - 20.0).abs() < 1e-9 && (f[2] + 20.0).abs() < 1e-9,
            "{f:?}"
        );
    }
}
