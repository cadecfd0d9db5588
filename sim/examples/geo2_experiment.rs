//! Run a GEO-II experiment network and print its sensors and report every few seconds:
//! `cargo run -p spinet-sim --example geo2_experiment` with `GEO2=geo2_twist.yaml GEO2_T=240`
//! (`GEO2_STEP` seconds between lines, `GEO2_SIG=twist.amp_pos,...` for more signals).

use spinet_engine::harness::Run;
use spinet_engine::kind::Registry;
use std::path::PathBuf;

fn main() {
    let mut reg = Registry::new();
    spinet_modules::register(&mut reg);
    spinet_sim::register(&mut reg);
    let file = std::env::var("GEO2").unwrap_or_else(|_| "geo2.yaml".into());
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../networks")
        .join(&file);
    // GEO2_SET=a=1,b=2: `--set`-style overrides.
    let sets: Vec<(String, String)> = std::env::var("GEO2_SET")
        .map(|s| {
            s.split(',')
                .filter_map(|kv| kv.split_once('='))
                .map(|(k, v)| (k.trim().to_string(), v.trim().to_string()))
                .collect()
        })
        .unwrap_or_default();
    let sets: Vec<(&str, &str)> = sets.iter().map(|(k, v)| (k.as_str(), v.as_str())).collect();
    let mut r = match Run::new(&path, &reg, &sets) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("{file}: {e}");
            std::process::exit(1);
        }
    };

    let t: f64 = std::env::var("GEO2_T")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(60.0);
    let step: f64 = std::env::var("GEO2_STEP")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(10.0);
    let extra: Vec<String> = std::env::var("GEO2_SIG")
        .map(|s| s.split(',').map(|p| p.trim().to_string()).collect())
        .unwrap_or_default();
    let mut done = 0.0;
    while done < t {
        r.run(step);
        done += step;
        println!(
            "t={done:.1} x={:.3} f=[{:.2} {:.2} {:.2} {:.2}] roll={:.3} twist={:.3} imb={:.3} P=[{:.3} {:.3} {:.3}]",
            r.signal("robot.x"),
            r.signal("robot.f1"),
            r.signal("robot.f2"),
            r.signal("robot.f3"),
            r.signal("robot.f4"),
            r.signal("robot.roll"),
            r.signal("robot.twist"),
            r.signal("robot.imbalance"),
            r.signal("posture.lunge"),
            r.signal("posture.sway"),
            r.signal("posture.twist"),
        );
        for p in &extra {
            println!("  {p}={:.4}", r.signal(p));
        }
    }
    for (n, v) in r.reports() {
        println!("{n} = {v:.4}");
    }
}
