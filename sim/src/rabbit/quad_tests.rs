use super::*;
use spinet_engine::harness::{Harness, Run};
use spinet_engine::kind::ParamValue::Number;
use spinet_engine::kind::Registry;
use std::path::PathBuf;

#[test]
fn the_rod_hangs_its_weight_and_its_spring_pulls_the_bipeds_together() {
    // Before the first step (nothing measured yet) the plant outputs the rod's weight, −M g/2 on
    // each biped, the seed's starting value.
    let mut h = Harness::new(&RabbitQuad::decl(), &[], 0.001).unwrap();
    h.output_only();
    assert!((h.get("b1_rod_fy") + 98.1).abs() < 1e-9);
    assert!((h.get("b2_rod_fy") + 98.1).abs() < 1e-9);
    assert!(
        (h.get("rod_len") - 1.0).abs() < 1e-6,
        "{}",
        h.get("rod_len")
    );
    // A nearly massless rod stretched by 0.1 m: k = E·A/l = 1e5 · 1e-3 / 1 = 100 N/m, so 10 N
    // pull biped 1 (in front) back and biped 2 forward, measured from the end masses.
    let params = [("rod_mass", Number(1e-3)), ("rod_prestretch", Number(0.1))];
    let mut h = Harness::new(&RabbitQuad::decl(), &params, 0.001).unwrap();
    h.output_only();
    assert!(
        (h.get("rod_len") - 1.1).abs() < 1e-6,
        "{}",
        h.get("rod_len")
    );
    // The two bipeds are the same robot at the same state, one rod length apart.
    assert_eq!(h.get("b1_hip_l"), h.get("b2_hip_l"));
    assert!((h.get("b1_end_x") - h.get("b2_end_x") - 1.1).abs() < 1e-6);
    h.tick();
    h.output_only();
    let f = ["b1_rod_fx", "b1_rod_fy", "b2_rod_fx", "b2_rod_fy"].map(|n| h.get(n));
    let want = [-10.0, 0.0, 10.0, 0.0];
    for k in 0..4 {
        assert!((f[k] - want[k]).abs() < 0.05, "{f:?}");
    }
}

fn quadruped(overrides: &[(&str, &str)]) -> Run {
    let mut r = Registry::new();
    spinet_modules::register(&mut r);
    crate::register(&mut r);
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../networks/quadruped.yaml");
    Run::new(&path, &r, overrides).unwrap_or_else(|e| panic!("quadruped.yaml: {e}"))
}

/// The estimate `waist.f…` against the plant's measured rod force, per tick after `skip`
/// seconds, over `seconds`: (median, 90th percentile, largest) absolute error and the mean
/// measured and estimated force, per component (b1 x, b1 y, b2 x, b2 y).
fn estimate_errors(w: &mut Run, skip: f64, seconds: f64) -> [([f64; 3], f64, f64); 4] {
    let names = [
        ("robot.b1_rod_fx", "waist.f1_x"),
        ("robot.b1_rod_fy", "waist.f1_y"),
        ("robot.b2_rod_fx", "waist.f2_x"),
        ("robot.b2_rod_fy", "waist.f2_y"),
    ];
    w.run(skip);
    let n = (seconds / 0.001).round() as usize;
    let mut err: [Vec<f64>; 4] = std::array::from_fn(|_| Vec::with_capacity(n));
    let mut mean = [(0.0, 0.0); 4];
    for _ in 0..n {
        w.exec.tick();
        // Both describe the last tick: the plant's force is the mean over the physics step
        // that ended at this tick, the estimate uses the velocities' change over it.
        for (k, (m, e)) in names.iter().enumerate() {
            let (m, e) = (w.signal(m), w.signal(e));
            err[k].push((m - e).abs());
            mean[k].0 += m / n as f64;
            mean[k].1 += e / n as f64;
        }
    }
    std::array::from_fn(|k| {
        let e = &mut err[k];
        e.sort_by(f64::total_cmp);
        let q = |p: f64| e[((e.len() - 1) as f64 * p) as usize];
        ([q(0.5), q(0.9), q(1.0)], mean[k].0, mean[k].1)
    })
}

#[test]
fn walks_twenty_steps_per_biped_and_the_estimate_matches_the_rod() {
    let mut w = quadruped(&[]);
    let errors = estimate_errors(&mut w, 0.5, 9.5);
    for b in ["b1", "b2"] {
        let steps = w.report(&format!("robot.{b}_steps"));
        let speed = w.report(&format!("robot.{b}_speed"));
        let peak = w.report(&format!("robot.{b}_peak_torque_between_impacts"));
        let mu = w.report(&format!("robot.{b}_mu_required"));
        eprintln!("{b}: {steps} steps, {speed:.3} m/s, peak {peak:.1} N·m, μ_req {mu:.3}");
        assert_eq!(w.report(&format!("robot.{b}_falls")), 0.0, "{b} fell");
        assert!(steps >= 20.0, "{b}: only {steps} steps");
        // Measured: 22 steps, 0.641 m/s (slower than the lone RABBIT's 0.757 m/s under the
        // rod's 98 N), 134–144 N·m, μ_req 0.10–0.12.
        assert!(speed > 0.5 && speed < 0.76, "{b}: {speed} m/s");
        assert!(peak <= 150.0, "{b}: {peak} N·m");
        assert!(mu > 0.05 && mu < 0.4, "{b}: μ_req {mu}");
        // Each biped's controller swapped legs once per strike its plant counted.
        let vc = if b == "b1" { "vc1" } else { "vc2" };
        assert_eq!(w.signal(&format!("{vc}.legs.swaps")), steps);
    }
    for (k, ([median, p90, max], measured, estimated)) in errors.iter().enumerate() {
        eprintln!(
            "component {k}: |error| median {median:.2} N, 90 % {p90:.2} N, max {max:.0} N; \
             mean measured {measured:.2} N, estimated {estimated:.2} N"
        );
        // Measured: median 0.14–0.41 N, 90 % 0.37–1.62 N; the largest errors (up to 550 N)
        // are in the impact ticks, where the rod's ends are jolted with the hips.
        assert!(*median < 1.0 && *p90 < 3.0, "component {k}");
        assert!((measured - estimated).abs() < 0.5, "component {k}");
    }
    // The rod carries its weight on the bipeds: −M g/2 each, on average.
    assert!((errors[1].1 + 98.1).abs() < 1.0 && (errors[3].1 + 98.1).abs() < 1.0);
}

#[test]
fn a_stretched_rod_couples_the_bipeds_and_is_estimated_as_well() {
    // Started 0.2 m further apart than the rod's rest length (20 N of pull), the bipeds no
    // longer move alike: the rod swings between 0.84 and 1.2 m (k = 100 N/m against two
    // 42 kg bipeds, a period of about 3 s). The estimate must follow the spring too.
    let mut w = quadruped(&[("robot.rod_prestretch", "0.2 m")]);
    let errors = estimate_errors(&mut w, 0.5, 1.0);
    let len = w.signal("robot.rod_len");
    assert!(len < 1.05, "the rear biped caught up: {len} m");
    let rest = estimate_errors(&mut w, 0.0, 3.5);
    let len = w.signal("robot.rod_len");
    assert_eq!(w.report("robot.falls"), 0.0);
    assert!(
        w.report("robot.steps") >= 9.0,
        "{}",
        w.report("robot.steps")
    );
    assert!((0.8..1.15).contains(&len), "{len} m at 5 s");
    for (k, ([median, p90, max], measured, estimated)) in errors.iter().chain(&rest).enumerate() {
        eprintln!(
            "component {k}: |error| median {median:.2} N, 90 % {p90:.2} N, max {max:.0} N; \
             mean measured {measured:.2} N, estimated {estimated:.2} N"
        );
        assert!(
            *median < 1.0 && *p90 < 3.0,
            "component {k}: {median}, {p90}"
        );
        assert!((measured - estimated).abs() < 0.5, "component {k}");
    }
}

#[test]
fn the_bipeds_pass_through_each_other() {
    // 2 cm apart the two robots overlap; they collide with the ground only, so both walk.
    let mut w = quadruped(&[("robot.rod_length", "0.02 m"), ("waist.length", "0.02 m")]);
    w.run(3.0);
    assert_eq!(w.report("robot.falls"), 0.0);
    assert!(
        w.report("robot.steps") >= 6.0,
        "{}",
        w.report("robot.steps")
    );
}

#[test]
fn with_the_rod_at_the_heads_the_gait_falls() {
    // The seed's "torso end point" read as the head (l_T above the hip): the rod's 10 kg at
    // each head defeats the M = 6 gait, with or without the estimate (measured: falls at
    // 0.45–0.56 s). The hips carry it (the test above).
    let mut w = quadruped(&[
        ("robot.rod_height", "0.63 m"),
        ("vc1.force_height", "0.63 m"),
        ("vc2.force_height", "0.63 m"),
    ]);
    w.run(2.0);
    assert_eq!(w.report("robot.falls"), 1.0);
    assert!(w.report("robot.steps") < 4.0);
}

#[test]
fn two_runs_are_bit_identical() {
    let mut a = quadruped(&[("robot.rod_prestretch", "0.1 m")]);
    let mut b = quadruped(&[("robot.rod_prestretch", "0.1 m")]);
    let d = spinet_engine::harness::first_divergence(&mut a.exec, &mut b.exec, 2000);
    assert_eq!(d, None, "runs differ at that tick");
    assert!(a.signal("robot.b2_steps") >= 4.0, "the compared runs walk");
}

/// The quadruped with biped 2 half a step behind: it starts at the state the lone RABBIT
/// (rabbit.yaml) reaches 0.19 s after the fixed point (s ≈ 0.53), and `extra` overrides.
fn half_a_step_apart(extra: &[(&str, &str)]) -> Run {
    let mut r = Registry::new();
    spinet_modules::register(&mut r);
    crate::register(&mut r);
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../networks");
    let mut lone = Run::new(&dir.join("rabbit.yaml"), &r, &[]).unwrap();
    lone.run(0.19);
    let joints = ["hip_l", "hip_r", "knee_l", "knee_r", "torso"];
    let s0 = lone.signal("vc.phase.s");
    assert!((0.4..0.6).contains(&s0), "mid-step: s = {s0}");
    // Biped 2's start state, element by element (`--set robot.b2_initial_q[i]=…`).
    let mut set: Vec<(String, String)> = Vec::new();
    for (i, j) in joints.iter().enumerate() {
        let q = lone.signal(&format!("robot.{j}"));
        let dq = lone.signal(&format!("robot.d{j}"));
        set.push((format!("robot.b2_initial_q[{i}]"), format!("{q:?} rad")));
        set.push((format!("robot.b2_initial_dq[{i}]"), format!("{dq:?} rad/s")));
    }
    let mut set: Vec<(&str, &str)> = set.iter().map(|(a, b)| (a.as_str(), b.as_str())).collect();
    set.extend_from_slice(extra);
    Run::new(&dir.join("quadruped.yaml"), &r, &set).unwrap()
}

#[test]
fn the_seeds_rotation_term_acts_in_the_rod_and_is_estimated() {
    // Out of step, the hips rise and fall at different times and the rod tilts to and fro:
    // there the seed's extra M/24 term (a second M·len²/12 about the rod's centre) matters.
    let on = [
        ("robot.rod_seed_rotation", "true"),
        ("waist.seed_rotation", "true"),
    ];
    let mut both = half_a_step_apart(&on);
    let matched = estimate_errors(&mut both, 1.0, 4.0);
    assert_eq!(both.report("robot.falls"), 0.0);
    let mut rod_only = half_a_step_apart(&on[..1]);
    let unmatched = estimate_errors(&mut rod_only, 1.0, 4.0);
    assert_eq!(rod_only.report("robot.falls"), 0.0);
    for k in 0..4 {
        let ([m, p, x], mm, me) = matched[k];
        let ([um, up, ux], _, _) = unmatched[k];
        eprintln!(
            "component {k}: with the term in both: median {m:.2} N, 90 % {p:.2} N, max {x:.0} N \
             (means {mm:.2} / {me:.2}); in the rod only: {um:.2}, {up:.2}, {ux:.0} N"
        );
        // Measured: with the term in both, median 0.10–0.30 N, 90 % 0.27–0.94 N.
        assert!(m < 0.6 && p < 2.0, "component {k}");
        assert!((mm - me).abs() < 0.5, "component {k}");
    }
    // The rod lies nearly level, so the term acts across it, vertically: an estimate without
    // it misses there (measured: median 0.99 N against 0.10 N, 90 % 2.9 N against 0.27 N).
    for k in [1, 3] {
        let (m, um) = (matched[k].0[0], unmatched[k].0[0]);
        assert!(um > 3.0 * m && um > 0.5, "component {k}: {um} vs {m} N");
    }
}

#[test]
fn a_phase_offset_between_the_bipeds_dies_out_through_the_rod() {
    // Biped 2 starts half a step later; both walk, and the rod pulls them into step.
    let mut w = half_a_step_apart(&[]);
    // The phase difference s₁ − s₂ (mod 1, folded into [0, ½]), mean over half a second.
    let lag = |w: &mut Run| {
        let mut sum = 0.0;
        for _ in 0..500 {
            w.exec.tick();
            let d = (w.signal("vc1.phase.s") - w.signal("vc2.phase.s")).rem_euclid(1.0);
            sum += d.min(1.0 - d) / 500.0;
        }
        sum
    };
    w.run(1.0);
    let early = lag(&mut w);
    let errors = estimate_errors(&mut w, 0.0, 10.0);
    let late = lag(&mut w);
    eprintln!("phase lag {early:.3} at 1 s, {late:.3} at 11.5 s");
    assert_eq!(w.report("robot.falls"), 0.0);
    assert!(
        w.report("robot.steps") >= 20.0,
        "{}",
        w.report("robot.steps")
    );
    // Measured: 0.34 of a step at 1 s, 0.014 at 11.5 s.
    assert!(early > 0.1 && late < 0.5 * early, "{early} → {late}");
    for (k, ([median, p90, max], measured, estimated)) in errors.iter().enumerate() {
        eprintln!("component {k}: |error| median {median:.2} N, 90 % {p90:.2} N, max {max:.0} N");
        // Out of step the hips' accelerations differ; measured: median ≤ 0.6 N, 90 % ≤ 1.9 N.
        assert!(*median < 2.0 && *p90 < 6.0, "component {k}");
        assert!((measured - estimated).abs() < 0.5, "component {k}");
    }
}

#[test]
fn the_cost_rate_holds_the_seeds_three_gait_features() {
    // quadruped.yaml's `cost.y` (lib/gait_cost.yaml per biped): with the weights at 0 it is
    // the speed term alone, bit for bit; with weights, each feature is added as documented.
    let rate = |w: &Run, weights: (f64, f64), mu_des: f64, tau_des: f64| {
        let mut q = 0.0;
        for b in ["b1", "b2"] {
            let e = w.signal(&format!("robot.{b}_vx")) + -0.6;
            let mu = (w.signal(&format!("robot.{b}_mu")) + -mu_des).clamp(0.0, 1000.0);
            let tau = (1.0 / tau_des * (w.signal(&format!("robot.{b}_torque")) + -tau_des))
                .clamp(0.0, 1000.0);
            q += e * e + weights.0 * (mu * mu) + weights.1 * (tau * tau);
        }
        q
    };
    let mut plain = quadruped(&[]);
    let weighted = [
        ("w_mu", "40"),
        ("mu_des", "0.05"),
        ("w_tau", "3"),
        ("tau_des", "60 N*m"),
    ];
    let mut w = quadruped(&weighted);
    let (mut slipping, mut straining, mut extra) = (0, 0, 0.0);
    for _ in 0..3000 {
        plain.exec.tick();
        w.exec.tick();
        assert_eq!(plain.signal("cost.y"), rate(&plain, (0.0, 0.0), 0.5, 150.0));
        let want = rate(&w, (40.0, 3.0), 0.05, 60.0);
        let got = w.signal("cost.y");
        assert!(
            (got - want).abs() < 1e-12 * want.max(1.0),
            "{got} vs {want}"
        );
        extra += got - rate(&w, (0.0, 0.0), 0.05, 60.0);
        for b in ["b1", "b2"] {
            let mu = w.signal(&format!("robot.{b}_mu"));
            let tau = w.signal(&format!("robot.{b}_torque"));
            assert!((0.0..=0.75 + 1e-6).contains(&mu), "{b}: μ {mu}");
            assert!((0.0..=150.0).contains(&tau), "{b}: τ {tau}");
            slipping += usize::from(mu > 0.05);
            straining += usize::from(tau > 60.0);
        }
    }
    // The features do fire on this gait (μ above 0.05 and τ above 60 N·m in some ticks).
    eprintln!("μ > 0.05 in {slipping}, τ > 60 N·m in {straining} of 6000 biped ticks; +{extra:.1}");
    assert!(slipping > 100 && straining > 100 && extra > 0.0);
}
