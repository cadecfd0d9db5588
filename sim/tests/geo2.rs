//! GEO-II (seed 002) on the simulated quadruped, with the shipped networks
//! `networks/geo2*.yaml` compiled with the real kinds. Every physics figure asserted here is
//! measured in the simulated world (the plant's outputs and report), not from the controller.

use spinet_engine::harness::Run;
use spinet_engine::kind::Registry;
use std::path::PathBuf;

fn registry() -> Registry {
    let mut r = Registry::new();
    spinet_modules::register(&mut r);
    spinet_sim::register(&mut r);
    r
}

/// A shipped network (`networks/<file>`), compiled with `overrides`, ready to run.
fn net(file: &str, overrides: &[(&str, &str)]) -> Run {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../networks")
        .join(file);
    Run::new(&path, &registry(), overrides).unwrap_or_else(|e| panic!("{file}: {e}"))
}

#[test]
fn postural_reflex_equalises_the_foot_forces() {
    let mut r = net("geo2_posture.yaml", &[]);
    r.run(55.0);
    let before = r.report("robot.imbalance_10s");
    let after = r.report("robot.imbalance_25s");
    let loaded = r.report("robot.imbalance_27s");
    let compensated = r.report("robot.imbalance_40s");
    let unloaded = r.report("robot.imbalance_42s");
    let end = r.report("robot.imbalance_55s");
    println!(
        "imbalance {before} -> {after}; payload {loaded} -> {compensated}; off {unloaded} -> {end}"
    );
    assert!(before > 0.1, "the random start is uneven: {before}");
    assert!(after < 0.3 * before, "{before} -> {after}");
    // The payload over the front legs loads the front feet (measured), then posture compensates.
    assert!(r.report("robot.front_share_27s") > 0.55);
    assert!(compensated < 0.3 * loaded, "{loaded} -> {compensated}");
    assert!(end < 0.3 * unloaded, "{unloaded} -> {end}");
    assert_eq!(r.report("robot.falls"), 0.0);
}

#[test]
fn burst_length_converges_so_that_flexion_ends_just_after_touchdown() {
    // BL(0) = ε = 0.01 (networks/lib/geo2_leg.yaml). Figure 8: BL grows, then settles with
    // the burst ending just after the foot lands. Touchdown is the plant's contact output
    // (thresholded contact force), the burst end is the knee flexor's uCPG output falling to 0.
    let mut r = net("geo2_burst.yaml", &[]);
    let bl = |r: &Run, i: usize| r.signal(&format!("leg{}.burst.burst_length", i + 1));
    r.run(20.0);
    let early: Vec<f64> = (0..4).map(|i| bl(&r, i)).collect();
    r.run(25.0);
    // From 45 s to 120 s, once a second.
    let mut band = [(f64::INFINITY, f64::NEG_INFINITY); 4];
    for _ in 0..75 {
        r.run(1.0);
        for (i, b) in band.iter_mut().enumerate() {
            let v = bl(&r, i);
            *b = (b.0.min(v), b.1.max(v));
        }
    }
    for i in 0..4 {
        let (lo, hi) = band[i];
        let (lo10, hi10) = (
            r.report(&format!("burst_length.u{i}_min")),
            r.report(&format!("burst_length.u{i}_max")),
        );
        let lag = r.report(&format!("burst_end{}.mean", i + 1));
        println!(
            "leg {}: BL {:.3} at 20 s; in [{lo:.3}, {hi:.3}] from 45 to 120 s, [{lo10:.3}, \
             {hi10:.3}] in the last 10 s; burst end {:.0} ms after touchdown",
            i + 1,
            early[i],
            lag * 1e3
        );
        assert!(early[i] > 0.1, "leg {} did not grow from ε", i + 1);
        // On the padded paw the bursts settle at ~0.3 (the rigid ball: 0.45–0.59).
        assert!(lo > 0.2 && hi < 0.7, "leg {}: BL in [{lo}, {hi}]", i + 1);
        assert!(hi - lo < 0.15, "leg {} wanders: [{lo}, {hi}]", i + 1);
        assert!(
            hi10 - lo10 < 0.05,
            "leg {} still moves: [{lo10}, {hi10}]",
            i + 1
        );
        assert!(
            r.report(&format!("burst_end{}.count", i + 1)) > 50.0,
            "leg {}: too few bursts timed",
            i + 1
        );
        assert!(lag > 0.0 && lag < 0.06, "leg {}: lag {lag} s", i + 1);
    }
    assert_eq!(r.report("robot.falls"), 0.0);
}

#[test]
fn twist_amplitude_grows_until_the_feet_unload_then_settles() {
    // Figure 7: A_Tw± grow from 0 while the feet the twist should unload still carry weight;
    // the roll gyroscope stops the growth once they unload (measured foot contact).
    let mut r = net("geo2_twist.yaml", &[]);
    let amp = |r: &Run| {
        [
            r.report("twist_amplitude.u0_final"),
            r.report("twist_amplitude.u1_final"),
        ]
    };
    r.run(60.0);
    let first = amp(&r);
    r.run(360.0);
    let before = amp(&r);
    r.run(60.0);
    let last = amp(&r);
    for k in 0..2 {
        println!(
            "A{}: {:.4} rad after 60 s, {:.4} at 420 s, {:.4} at 480 s",
            ["+", "-"][k],
            first[k],
            before[k],
            last[k]
        );
        assert!(first[k] > 0.02, "no growth from 0: {first:?}");
        assert!(
            (last[k] - before[k]).abs() < 0.1 * first[k],
            "still growing in the 8th minute: {before:?} -> {last:?}, first minute {first:?}"
        );
    }
    for i in 1..=4 {
        let off = r.report(&format!("robot.unloaded{i}"));
        println!(
            "foot {i} off the ground {:.0} % of the last 10 s",
            off * 100.0
        );
        assert!(off > 0.2 && off < 0.6, "foot {i}: {off}");
    }
    let roll = r.report("robot.max_roll_deg");
    assert!(roll < 3.0, "rolls {roll}°");
}

#[test]
fn the_full_network_moves_forward_and_is_deterministic() {
    // The robot stands for the first minute while the twist grows, then the legs step.
    let mut a = net("geo2.yaml", &[]);
    a.run(120.0);
    let d = a.report("robot.distance");
    println!("distance after 120 s: {d} m");
    assert!(d > 0.8, "moved {d} m");
    assert_eq!(a.report("robot.falls"), 0.0);
    let mut b = net("geo2.yaml", &[]);
    b.run(120.0);
    assert_eq!(d.to_bits(), b.report("robot.distance").to_bits());
}

/// The control of the walking experiment: every adaptive module frozen at its initial value
/// (A± = 0, BL = ε, Ph = 0.5 period). No foot is ever unloaded, so the paw reflex holds every
/// leg's flexion and the robot stands.
const FROZEN: [(&str, &str); 3] = [("twist_rate", "0"), ("bl_step", "0"), ("ph_step", "0")];

/// The footfall of a diagonal trot at `f` steps per second, measured by the plant over its
/// last `gait_window`: every foot steps once a cycle without bouncing and is off the ground
/// `unloaded` of the time, the diagonals (1–3, 2–4) lift off within `diagonal` of a cycle, left
/// and right alternate.
fn assert_trot(r: &Run, f: f64, unloaded: f64, diagonal: f64) {
    for i in 1..=4 {
        let off = r.report(&format!("robot.unloaded{i}"));
        let steps = r.report(&format!("robot.step_rate{i}"));
        let bounces = r.report(&format!("robot.bounce_rate{i}"));
        assert!(off >= unloaded, "foot {i} off the ground {off}");
        assert!((steps / f - 1.0).abs() < 0.1, "foot {i}: {steps} steps/s");
        assert!(bounces < 0.05, "foot {i}: {bounces} bounces/s");
    }
    for lag in ["diagonal_lag_13", "diagonal_lag_24"] {
        let v = r.report(&format!("robot.{lag}"));
        assert!(v.abs() < diagonal, "{lag} {v}");
    }
    for lag in ["lateral_lag_front", "lateral_lag_rear"] {
        let v = r.report(&format!("robot.{lag}"));
        assert!(v.abs() > 0.45, "{lag} {v}: left and right do not alternate");
    }
}

/// Every leg's knee-flexor burst length, from the probes.
fn burst_lengths(r: &Run) -> Vec<f64> {
    (1..=4)
        .map(|i| r.signal(&format!("leg{i}.burst.burst_length")))
        .collect()
}

/// The walking networks' stepping frequency (`f`).
const F: f64 = 1.2;

#[test]
fn a_diagonal_trot_emerges_from_the_adaptive_modules_and_lasts_ten_minutes() {
    // Frozen, no foot is ever unloaded: the hips rock the body in place.
    let mut frozen = net("geo2.yaml", &FROZEN);
    frozen.run(120.0);
    let stand = frozen.report("robot.distance");
    assert!(stand.abs() < 0.1, "the frozen network moved {stand} m");

    // The footfall over the last half minute: at 300 s the plant's default 60 s average still
    // carries the first steps (foot 2: 0.248 with it, 0.259 with 30 s).
    let mut r = net("geo2.yaml", &[("robot.gait_window", "30 s")]);
    r.run(300.0);
    let half = r.report("robot.path");
    // Within five minutes the trot has its final shape: every foot off the ground a quarter
    // of the cycle, the diagonals lift together.
    assert_trot(&r, F, 0.25, 0.1);
    r.run(300.0);
    let end = r.report("robot.path");
    let bl = burst_lengths(&r);
    let slide = r.report("robot.slide_per_distance");
    println!("frozen {stand:.3} m; adaptive {half:.1} m at 300 s, {end:.1} m at 600 s, BL {bl:?}, slide {slide:.3} m/m");
    assert_trot(&r, F, 0.25, 0.1);
    assert_eq!(r.report("robot.falls"), 0.0);
    assert!(end - half > 12.0, "stalled: {half} -> {end}");
    // A stepping gait plants its feet: they slide less than 0.1 m per metre walked.
    assert!(slide < 0.1, "slide {slide} m/m");
    // No cap on the bursts (`bl_max` 1): the burst-length AM settles them.
    assert!(bl.iter().all(|&b| (0.3..0.7).contains(&b)), "BL {bl:?}");
}

#[test]
fn with_the_payload_the_adaptive_network_trots_where_the_frozen_one_stands() {
    let mut frozen = net("geo2_payload.yaml", &FROZEN);
    frozen.run(120.0);
    let stand = frozen.report("robot.distance");
    let mut r = net("geo2_payload.yaml", &[]);
    r.run(600.0);
    let path = r.report("robot.path");
    let bl = burst_lengths(&r);
    println!(
        "payload: frozen {stand:.3} m in 120 s; adaptive {path:.2} m of path in 600 s, BL {bl:?}"
    );
    assert!(stand.abs() < 0.1, "the frozen network moved {stand} m");
    assert_eq!(r.report("robot.falls"), 0.0);
    assert!(path > 15.0, "{path} m");
    assert!(bl.iter().all(|&b| (0.3..0.7).contains(&b)), "BL {bl:?}");
    assert!(r.report("robot.slide_per_distance") < 0.2);
    assert_trot(&r, F, 0.2, 0.15);
}
