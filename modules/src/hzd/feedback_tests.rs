use super::*;
use crate::hzd::bezier::bernstein_sum;
use spinet_engine::harness::Harness;
use spinet_engine::kind::ParamValue::{Bool, Number};

/// The §4 gait of docs/rabbit.md (M = 6, convention S), rows q₁ … q₄.
pub const ALPHA: [[f64; 7]; 4] = [
    [
        3.5227153072,
        3.6522856573,
        3.4330753072,
        3.4899653072,
        2.9268053072,
        3.0316153072,
        3.1460353072,
    ],
    [
        3.1460353072,
        3.3144483359,
        3.1729253072,
        3.3547953072,
        3.0578753072,
        3.4979853072,
        3.5227153072,
    ],
    [
        0.32509,
        0.3375666865,
        0.46195,
        0.38594,
        0.30395,
        0.22659,
        0.30092,
    ],
    [
        0.30092,
        0.3815688603,
        0.54744,
        0.43242,
        1.00686,
        0.75419,
        0.32509,
    ],
];
const TH_P: f64 = 3.3187203071795857;
const TH_M: f64 = 2.954125307179586;
const C: [f64; 5] = [1.0, 0.0, -0.5, 0.0, 1.0];

/// Feed the harness the state and the gait's references at s(q), like the template does.
fn drive(h: &mut Harness, q: &[f64; 5], dq: &[f64; 5]) {
    let theta: f64 = (0..5).map(|i| C[i] * q[i]).sum();
    let s = (theta - TH_P) / (TH_M - TH_P);
    for i in 0..5 {
        h.set(&format!("q{}", i + 1), q[i]);
        h.set(&format!("dq{}", i + 1), dq[i]);
        h.set(&format!("ds_dq{}", i + 1), C[i] / (TH_M - TH_P));
    }
    for (r, a) in ALPHA.iter().enumerate() {
        let d1: Vec<f64> = a.windows(2).map(|w| 6.0 * (w[1] - w[0])).collect();
        let d2: Vec<f64> = a
            .windows(3)
            .map(|w| 30.0 * (w[2] - 2.0 * w[1] + w[0]))
            .collect();
        h.set(&format!("hd{}", r + 1), bernstein_sum(a, s));
        h.set(&format!("hd{}_s", r + 1), bernstein_sum(&d1, s));
        h.set(&format!("hd{}_ss", r + 1), bernstein_sum(&d2, s));
    }
    h.tick();
}

/// The fixed point x* of the gait, perturbed (q₁ + 0.02, q₄ − 0.03, q̇₁ + 0.3, q̇₄ − 0.5).
const Q: [f64; 5] = [3.5427153072, 3.1460353072, 0.32509, 0.27092, -0.04145];
const DQ: [f64; 5] = [1.64008, 1.74181, 0.12904, 0.33411, -1.90403];

#[test]
fn matches_the_python_controller() {
    // scripts/rabbit_reference/sim_gait.py `control(x, G, 500, 50, comp_fric=False)` at this
    // state: u = [−58.2971724961, 1.3699005161, 9.0155637267, 3.1444029968],
    // y = [0.0806693794, 0.0717159658, −0.0020465259, −0.0087043101].
    let mut h = Harness::new(
        &HzdFeedback::decl(),
        &[("compensate_friction", Bool(false))],
        0.001,
    )
    .unwrap();
    drive(&mut h, &Q, &DQ);
    let u = [-58.2971724961, 1.3699005161, 9.0155637267, 3.1444029968];
    let y = [0.0806693794, 0.0717159658, -0.0020465259, -0.0087043101];
    for r in 0..4 {
        let (gu, gy) = (h.get(&format!("u{}", r + 1)), h.get(&format!("y{}", r + 1)));
        assert!((gu - u[r]).abs() < 1e-6, "u{}: {gu} vs {}", r + 1, u[r]);
        assert!((gy - y[r]).abs() < 1e-9, "y{}: {gy} vs {}", r + 1, y[r]);
    }
}

#[test]
fn compensates_a_known_external_force_like_the_python_controller() {
    // sim_gait.control(x, G, 500, 50, Fext = [−30, 10] N, comp_fric=False) at the same state:
    // u = [−52.2602539703, 1.3674861363, 6.8216644352, 2.8584075854].
    let mut h = Harness::new(
        &HzdFeedback::decl(),
        &[("compensate_friction", Bool(false))],
        0.001,
    )
    .unwrap();
    h.set("f_ext_x", -30.0);
    h.set("f_ext_y", 10.0);
    drive(&mut h, &Q, &DQ);
    let u = [-52.2602539703, 1.3674861363, 6.8216644352, 2.8584075854];
    for (r, want) in u.iter().enumerate() {
        let got = h.get(&format!("u{}", r + 1));
        assert!((got - want).abs() < 1e-6, "u{}: {got} vs {want}", r + 1);
    }
}

/// With the accelerations `ddq` the plant would have under the controller's torques, every
/// output y = q_b − h_d(s) obeys ÿ = −K_P·y − K_D·ẏ (K_P = 500, K_D = 50): the computed
/// torque did its job.
fn assert_outputs_converge(ddq: &[f64; 5]) {
    let delta = TH_M - TH_P;
    let g: [f64; 5] = C.map(|c| c / delta);
    let s_dot: f64 = (0..5).map(|i| g[i] * DQ[i]).sum();
    let s_ddot: f64 = (0..5).map(|i| g[i] * ddq[i]).sum();
    let theta: f64 = (0..5).map(|i| C[i] * Q[i]).sum();
    let s = (theta - TH_P) / delta;
    for (r, a) in ALPHA.iter().enumerate() {
        let d1: Vec<f64> = a.windows(2).map(|w| 6.0 * (w[1] - w[0])).collect();
        let d2: Vec<f64> = a
            .windows(3)
            .map(|w| 30.0 * (w[2] - 2.0 * w[1] + w[0]))
            .collect();
        let (hd, hs, hss) = (
            bernstein_sum(a, s),
            bernstein_sum(&d1, s),
            bernstein_sum(&d2, s),
        );
        let ddy = ddq[r] - hs * s_ddot - hss * s_dot * s_dot;
        let want = -500.0 * (Q[r] - hd) - 50.0 * (DQ[r] - hs * s_dot);
        assert!((ddy - want).abs() < 1e-8, "ÿ{} = {ddy}, want {want}", r + 1);
    }
}

#[test]
fn the_closed_loop_tracks_with_friction_compensated() {
    // Apply u to the model with the seed's friction: ÿ must be −K_P·y − K_D·ẏ.
    let mut h = Harness::new(&HzdFeedback::decl(), &[], 0.001).unwrap();
    drive(&mut h, &Q, &DQ);
    let u: [f64; 4] = std::array::from_fn(|r| h.get(&format!("u{}", r + 1)));
    let p = RabbitParams::default();
    let fv = [16.5, 16.5, 5.48, 5.48, 0.0];
    let fs = [15.0, 15.0, 8.84, 8.84, 0.0];
    let ddq = p.acceleration(&Q, &DQ, &u, &friction(&fv, &fs, &DQ));
    assert_outputs_converge(&ddq);
    // Compensation changes the torque by about the friction itself (q̇₁ = 1.64 rad/s: ≈ 42 N·m).
    let mut plain = Harness::new(
        &HzdFeedback::decl(),
        &[("compensate_friction", Bool(false))],
        0.001,
    )
    .unwrap();
    drive(&mut plain, &Q, &DQ);
    assert!((h.get("u1") - plain.get("u1")).abs() > 20.0);
}

#[test]
fn torques_are_clamped() {
    let mut h = Harness::new(&HzdFeedback::decl(), &[("max_torque", Number(5.0))], 0.001).unwrap();
    drive(&mut h, &Q, &DQ);
    assert_eq!(h.get("u1"), -5.0);
    for r in 1..=4 {
        assert!(h.get(&format!("u{r}")).abs() <= 5.0);
    }
}

#[test]
fn a_force_at_the_hip_enters_through_the_hips_jacobian() {
    // force_height = 0: F_ext acts at the hip (the waist rod of the quadruped). The model
    // driven by the torques and J_hipᵀF_ext must track: ÿ = −K_P·y − K_D·ẏ.
    let f = (25.0, -98.1);
    let params = [
        ("compensate_friction", Bool(false)),
        ("force_height", Number(0.0)),
    ];
    let mut h = Harness::new(&HzdFeedback::decl(), &params, 0.001).unwrap();
    h.set("f_ext_x", f.0);
    h.set("f_ext_y", f.1);
    drive(&mut h, &Q, &DQ);
    let u: [f64; 4] = std::array::from_fn(|r| h.get(&format!("u{}", r + 1)));
    let p = RabbitParams::default();
    let j = p.point(Point::Hip, &Q, &DQ).j;
    let ext: [f64; 5] = std::array::from_fn(|i| -(j[0][i] * f.0 + j[1][i] * f.1));
    let ddq = p.acceleration(&Q, &DQ, &u, &ext);
    assert_outputs_converge(&ddq);
    // The same force at the head asks for other torques; halfway up, for torques in between.
    let at = |height: f64| {
        let params = [
            ("compensate_friction", Bool(false)),
            ("force_height", Number(height)),
        ];
        let mut h = Harness::new(&HzdFeedback::decl(), &params, 0.001).unwrap();
        h.set("f_ext_x", f.0);
        h.set("f_ext_y", f.1);
        drive(&mut h, &Q, &DQ);
        h.get("u1")
    };
    let (hip, mid, head) = (at(0.0), at(0.315), at(0.63));
    assert!((hip - u[0]).abs() < 1e-12);
    assert!((hip - head).abs() > 1.0, "hip {hip}, head {head}");
    assert!(
        (mid - 0.5 * (hip + head)).abs() < 1e-6,
        "u₁ is affine in h_F: {mid}"
    );
}

#[test]
fn a_known_push_enters_like_f_ext_at_its_own_height() {
    // The quadruped: the rod's estimate at the hip (f_ext, force_height 0) and the scenario's
    // push at the head (f_push, push_height l_T). Each alone acts like f_ext at its height,
    // and together they superpose (u is affine in the generalized external force).
    let (rod, push) = ((12.0, -98.1), (-30.0, 0.0));
    let u = |f_ext: (f64, f64), f_push: (f64, f64), force_height: f64| -> [f64; 4] {
        let params = [
            ("compensate_friction", Bool(false)),
            ("force_height", Number(force_height)),
            ("push_height", Number(0.63)),
        ];
        let mut h = Harness::new(&HzdFeedback::decl(), &params, 0.001).unwrap();
        h.set("f_ext_x", f_ext.0);
        h.set("f_ext_y", f_ext.1);
        h.set("f_push_x", f_push.0);
        h.set("f_push_y", f_push.1);
        drive(&mut h, &Q, &DQ);
        std::array::from_fn(|r| h.get(&format!("u{}", r + 1)))
    };
    let none = u((0.0, 0.0), (0.0, 0.0), 0.0);
    let push_alone = u((0.0, 0.0), push, 0.0);
    assert_eq!(push_alone, u(push, (0.0, 0.0), 0.63));
    let rod_alone = u(rod, (0.0, 0.0), 0.0);
    let both = u(rod, push, 0.0);
    for r in 0..4 {
        let sum = rod_alone[r] + push_alone[r] - none[r];
        assert!(
            (both[r] - sum).abs() < 1e-9,
            "u{}: {} vs {sum}",
            r + 1,
            both[r]
        );
    }
    // 15 N on the head is felt most at the stance hip, which holds the torso.
    assert!(
        (push_alone[0] - none[0]).abs() > 1.0,
        "{push_alone:?} vs {none:?}"
    );
}
