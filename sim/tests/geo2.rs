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
    let bl = |r: &Run, i: usize, what: &str| r.report(&format!("burst_length.u{i}_{what}"));
    r.run(20.0);
    let early: Vec<f64> = (0..4).map(|i| bl(&r, i, "mean")).collect();
    r.run(70.0);
    let settled: Vec<f64> = (0..4).map(|i| bl(&r, i, "mean")).collect();
    r.run(30.0);
    for i in 0..4 {
        let (lo, hi, late) = (bl(&r, i, "min"), bl(&r, i, "max"), bl(&r, i, "mean"));
        let lag = r.report(&format!("burst_end{}.mean", i + 1));
        println!(
            "leg {}: BL {:.3} at 10-20 s, {:.3} at 80-90 s, {late:.3} in [{lo:.3}, {hi:.3}] at \
             110-120 s; burst end {:.0} ms after touchdown",
            i + 1,
            early[i],
            settled[i],
            lag * 1e3
        );
        assert!(early[i] > 0.1, "leg {} did not grow from ε", i + 1);
        assert!(late > 0.2 && late < 0.8, "leg {}: BL {late}", i + 1);
        assert!(hi - lo < 0.1, "leg {} still moves: [{lo}, {hi}]", i + 1);
        assert!(
            (late - settled[i]).abs() < 0.05,
            "leg {} drifts: {} -> {late}",
            i + 1,
            settled[i]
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
fn the_full_network_moves_forward_and_is_deterministic() {
    let mut a = net("geo2.yaml", &[]);
    a.run(60.0);
    let d = a.report("robot.distance");
    println!("distance after 60 s: {d} m");
    assert!(d > 0.5, "moved {d} m");
    assert_eq!(a.report("robot.falls"), 0.0);
    let mut b = net("geo2.yaml", &[]);
    b.run(60.0);
    assert_eq!(d.to_bits(), b.report("robot.distance").to_bits());
}
