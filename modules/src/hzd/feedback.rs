use super::model::{friction, solve, Point, PointKin, RabbitParams};
use spinet_engine::kind::{Build, BuildError};
use spinet_engine::prelude::*;

const INERTIA: Dim = Dim([2, 1, 0, 0, 0]);
const GRAVITY: Dim = Dim([1, 0, -2, 0, 0]);
const PER_S2: Dim = Dim([0, 0, -2, 0, 0]);
const PER_ANGLE: Dim = Dim([0, 0, 0, 0, -1]);

/// Computed-torque feedback on RABBIT's virtual constraints (the seed's control law
/// u = −(L_gL_f y)⁻¹(K_P·y + K_D·ẏ + L_f²y), Westervelt et al. eq. 6.22 without ε): outputs
/// y = q_b − q_des(s), q_b = (q₁ … q₄), so that ÿ = −K_P·y − K_D·ẏ on the pinned-foot model
/// D(q)q̈ + C(q,q̇)q̇ + G(q) = B·u − F_fr(q̇) + J_headᵀF_ext (crate::hzd::model). With
/// J_y = [I₄ 0] − q_des′(s)·∂s/∂q: L_gL_f y = J_y D⁻¹B and L_f²y = J_y D⁻¹(−Cq̇ − G − F_fr +
/// JᵀF_ext) − q_des″(s)·ṡ².
/// The joint friction F_fr = F_v·q̇ + F_s·sgn(q̇) (the seed's F_v, F_s) is compensated when
/// `compensate_friction` is set. The torques are clamped to ±`max_torque` (150 N·m, the seed's
/// limit). F_ext acts `force_height` h_F above the hip on the torso's axis (the head by
/// default, J = J_head; the hip for the decomposed quadruped's waist rod); a second, known force
/// F_push (the quadruped's push) acts `push_height` above the hip and enters the same way.
/// ṡ = ∂s/∂q·q̇ (the phase is linear in q). Stateless: a pure function of this tick's state and
/// references.
#[derive(Kind)]
#[kind(name = "hzd_feedback", family = "hzd")]
pub struct HzdFeedback {
    /// `{}` (S convention, stance leg = 1, 3)
    #[input(dim = Dim::ANGLE, names = ["q1", "q2", "q3", "q4", "q5"])]
    q: [Slot; 5],
    /// `{}`
    #[input(dim = Dim::ANGULAR_VELOCITY, names = ["dq1", "dq2", "dq3", "dq4", "dq5"])]
    dq: [Slot; 5],
    /// the phase's ∂s/∂q: `{}`
    #[input(dim = PER_ANGLE, names = ["ds_dq1", "ds_dq2", "ds_dq3", "ds_dq4", "ds_dq5"])]
    ds_dq: [Slot; 5],
    /// q_des of the actuated coordinate `{}` (a `bezier` output)
    #[input(dim = Dim::ANGLE, names = ["hd1", "hd2", "hd3", "hd4"])]
    hd: [Slot; 4],
    /// ∂q_des/∂s: `{}`
    #[input(dim = Dim::ANGLE, names = ["hd1_s", "hd2_s", "hd3_s", "hd4_s"])]
    hd_s: [Slot; 4],
    /// ∂²q_des/∂s²: `{}`
    #[input(dim = Dim::ANGLE, names = ["hd1_ss", "hd2_ss", "hd3_ss", "hd4_ss"])]
    hd_ss: [Slot; 4],
    /// external force on the head (the torso's top, l_T above the hip), `{}` component: enters
    /// as J_headᵀ·F_ext (the seed's eq. for a biped with F_ext "on the highest robot point")
    #[input(dim = Dim::FORCE, default = 0.0, names = ["f_ext_x", "f_ext_y"])]
    f_ext: [Slot; 2],
    /// a second, known external force, `{}` component, acting `push_height` above the hip
    /// (the scenarios' push on the quadruped; the seed's F_ext "includes the external force and
    /// torque applied on the highest robot point", l. 170, so its controller knows the push):
    /// enters as J_pᵀ·F_push beside J_Fᵀ·F_ext
    #[input(dim = Dim::FORCE, default = 0.0, names = ["f_push_x", "f_push_y"])]
    f_push: [Slot; 2],
    /// generalized force `{}` on q₁ … q₄ (stance hip, swing hip, stance knee, swing knee)
    #[output(dim = Dim::TORQUE, names = ["u1", "u2", "u3", "u4"])]
    u: [Slot; 4],
    /// constraint error `{}` = q_b − q_des
    #[output(dim = Dim::ANGLE, names = ["y1", "y2", "y3", "y4"])]
    y: [Slot; 4],
    /// K_P (seed: 500)
    #[param(dim = PER_S2, default = 500.0, ge = 0.0)]
    kp: f64,
    /// K_D (seed: 50)
    #[param(dim = Dim::FREQUENCY, default = 50.0, ge = 0.0)]
    kd: f64,
    /// torque limit (seed: 150 N·m)
    #[param(dim = Dim::TORQUE, default = 150.0, gt = 0.0)]
    max_torque: f64,
    /// add the model's joint friction to the torque
    #[param(default = true)]
    compensate_friction: bool,
    /// F_v of q₁ … q₅, or one value for q₁ … q₄ (seed: 16.5, 16.5, 5.48, 5.48, 0)
    #[param(dim = Dim::TORQUE_PER_ANGULAR_VELOCITY, default = vec![16.5, 16.5, 5.48, 5.48, 0.0])]
    friction_viscous: Vec<f64>,
    /// F_s of q₁ … q₅, or one value for q₁ … q₄ (seed: 15, 15, 8.84, 8.84, 0)
    #[param(dim = Dim::TORQUE, default = vec![15.0, 15.0, 8.84, 8.84, 0.0])]
    friction_static: Vec<f64>,
    /// the controller's model: torso mass
    #[param(dim = Dim::MASS, default = 12.0, gt = 0.0)]
    torso_mass: f64,
    /// femur mass
    #[param(dim = Dim::MASS, default = 6.8, gt = 0.0)]
    femur_mass: f64,
    /// tibia mass
    #[param(dim = Dim::MASS, default = 3.2, gt = 0.0)]
    tibia_mass: f64,
    /// hip to head
    #[param(dim = Dim::LENGTH, default = 0.63, gt = 0.0)]
    torso_length: f64,
    /// hip to knee
    #[param(dim = Dim::LENGTH, default = 0.4, gt = 0.0)]
    femur_length: f64,
    /// knee to foot
    #[param(dim = Dim::LENGTH, default = 0.4, gt = 0.0)]
    tibia_length: f64,
    /// torso inertia about its centre of mass
    #[param(dim = INERTIA, default = 1.33, gt = 0.0)]
    torso_inertia: f64,
    /// femur inertia
    #[param(dim = INERTIA, default = 0.47, gt = 0.0)]
    femur_inertia: f64,
    /// tibia inertia
    #[param(dim = INERTIA, default = 0.20, gt = 0.0)]
    tibia_inertia: f64,
    /// torso centre of mass above the hip
    #[param(dim = Dim::LENGTH, default = 0.24)]
    torso_com: f64,
    /// femur centre of mass below the hip
    #[param(dim = Dim::LENGTH, default = 0.11)]
    femur_com: f64,
    /// tibia centre of mass below the knee
    #[param(dim = Dim::LENGTH, default = 0.24)]
    tibia_com: f64,
    /// gravitational acceleration
    #[param(dim = GRAVITY, default = 9.81)]
    gravity: f64,
    /// where F_ext acts: h_F above the hip on the torso's axis (default l_T = 0.63 m, the head,
    /// the seed's "highest robot point"; 0: the hip)
    #[param(dim = Dim::LENGTH, default = 0.63, ge = 0.0)]
    force_height: f64,
    /// where F_push acts: h_P above the hip on the torso's axis (default l_T, the head)
    #[param(dim = Dim::LENGTH, default = 0.63, ge = 0.0)]
    push_height: f64,
    model: RabbitParams,
    fv: [f64; 5],
    fs: [f64; 5],
}

impl HzdFeedback {
    /// The kinematics of the point `height` above the hip on the torso's axis: the hip's and
    /// the head's interpolated (both are linear in the lever along e(ψ_T)).
    fn torso_point(&self, height: f64, q: &[f64; 5], dq: &[f64; 5]) -> PointKin {
        let head = self.model.point(Point::Head, q, dq);
        if height == self.model.l_torso {
            return head;
        }
        let hip = self.model.point(Point::Hip, q, dq);
        let r = height / self.model.l_torso;
        let mix = |a: f64, b: f64| a + r * (b - a);
        let mut k = head;
        for c in 0..2 {
            k.p[c] = mix(hip.p[c], head.p[c]);
            k.jdot_qdot[c] = mix(hip.jdot_qdot[c], head.jdot_qdot[c]);
            for i in 0..5 {
                k.j[c][i] = mix(hip.j[c][i], head.j[c][i]);
            }
        }
        k
    }

    /// The torques for the given state and references (before the clamp), and y.
    pub fn law(&self, x: &Inputs) -> ([f64; 4], [f64; 4]) {
        let (q, dq, g) = (&x.q, &x.dq, &x.ds_dq);
        let dynm = self.model.dynamics(q, dq);
        let (at_f, at_p) = (
            self.torso_point(self.force_height, q, dq),
            self.torso_point(self.push_height, q, dq),
        );
        let fr = if self.compensate_friction {
            friction(&self.fv, &self.fs, dq)
        } else {
            [0.0; 5]
        };
        let mut nl = [0.0; 5];
        for i in 0..5 {
            let ext = at_f.j[0][i] * x.f_ext[0]
                + at_f.j[1][i] * x.f_ext[1]
                + at_p.j[0][i] * x.f_push[0]
                + at_p.j[1][i] * x.f_push[1];
            nl[i] = -dynm.h[i] - dynm.g[i] - fr[i] + ext;
        }
        let w = solve(dynm.d, nl).unwrap_or([f64::NAN; 5]);
        // D⁻¹B: the first four columns of D⁻¹.
        let mut x_cols = [[0.0; 4]; 5];
        for k in 0..4 {
            let mut e = [0.0; 5];
            e[k] = 1.0;
            let col = solve(dynm.d, e).unwrap_or([f64::NAN; 5]);
            for i in 0..5 {
                x_cols[i][k] = col[i];
            }
        }
        let s_dot: f64 = (0..5).map(|i| g[i] * dq[i]).sum();
        let mut lglf = [[0.0; 4]; 4];
        let mut rhs = [0.0; 4];
        let mut y = [0.0; 4];
        for r in 0..4 {
            // Row r of J_y = e_r − hd_s[r]·∂s/∂q.
            let mut jy = [0.0; 5];
            for i in 0..5 {
                jy[i] = -x.hd_s[r] * g[i];
            }
            jy[r] += 1.0;
            let dy: f64 = (0..5).map(|i| jy[i] * dq[i]).sum();
            y[r] = q[r] - x.hd[r];
            for k in 0..4 {
                lglf[r][k] = (0..5).map(|i| jy[i] * x_cols[i][k]).sum();
            }
            let lf2 = (0..5).map(|i| jy[i] * w[i]).sum::<f64>() - x.hd_ss[r] * s_dot * s_dot;
            rhs[r] = -self.kp * y[r] - self.kd * dy - lf2;
        }
        (solve(lglf, rhs).unwrap_or([0.0; 4]), y)
    }
}

/// One tick's inputs of [`HzdFeedback`].
#[derive(Clone, Copy, Debug, Default)]
pub struct Inputs {
    pub q: [f64; 5],
    pub dq: [f64; 5],
    pub ds_dq: [f64; 5],
    pub hd: [f64; 4],
    pub hd_s: [f64; 4],
    pub hd_ss: [f64; 4],
    pub f_ext: [f64; 2],
    pub f_push: [f64; 2],
}

impl Module for HzdFeedback {
    fn init(&mut self, b: &Build) -> Result<(), BuildError> {
        // Five entries, or one for the four joints (the torso q₅ has no joint: 0).
        let five = |name: &str, v: &[f64]| -> Result<[f64; 5], BuildError> {
            match v {
                [x] => Ok([*x, *x, *x, *x, 0.0]),
                _ => v.try_into().map_err(|_| {
                    b.param_error(name, format!("`{name}` needs five entries (or one)"))
                }),
            }
        };
        self.fv = five("friction_viscous", &self.friction_viscous)?;
        self.fs = five("friction_static", &self.friction_static)?;
        self.model = RabbitParams {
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
        };
        Ok(())
    }
    fn output(&mut self, s: &mut Signals) {
        let x = Inputs {
            q: self.q.map(|k| s.get(k)),
            dq: self.dq.map(|k| s.get(k)),
            ds_dq: self.ds_dq.map(|k| s.get(k)),
            hd: self.hd.map(|k| s.get(k)),
            hd_s: self.hd_s.map(|k| s.get(k)),
            hd_ss: self.hd_ss.map(|k| s.get(k)),
            f_ext: self.f_ext.map(|k| s.get(k)),
            f_push: self.f_push.map(|k| s.get(k)),
        };
        let (u, y) = self.law(&x);
        for r in 0..4 {
            let v = if u[r].is_finite() { u[r] } else { 0.0 };
            s.set(self.u[r], v.clamp(-self.max_torque, self.max_torque));
            s.set(self.y[r], y[r]);
        }
    }
}

#[cfg(test)]
#[path = "feedback_tests.rs"]
mod tests;
