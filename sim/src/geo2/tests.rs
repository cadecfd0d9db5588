//! GEO-II in the physics world: servos, standing, sliding, the axes.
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
    let mut h = Harness::new(&Geo2::decl(), params, 0.004).unwrap();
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
    let d = |name: &str| match Geo2::decl().params.iter().find(|p| p.name == name) {
        Some(spinet_engine::kind::ParamDecl {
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
    let mut h = Harness::new(&Geo2::decl(), &[], 0.004).unwrap();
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
    let mut h = Harness::new(&Geo2::decl(), &[], 0.004).unwrap();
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
    let mut h = Harness::new(&Geo2::decl(), &[], 0.004).unwrap();
    stand(&mut h);
    h.set("spine_twist", 3.0 * DEG);
    h.ticks(250);
    let f = forces(&mut h, 1.0);
    eprintln!("twist {f:?}");
    assert!(f[0] + f[2] < f[1] + f[3] - 2.0, "{f:?}");
    // Hips forward (lunge +) move the weight to the rear feet.
    let mut h = Harness::new(&Geo2::decl(), &[], 0.004).unwrap();
    stand(&mut h);
    for i in 1..=4 {
        h.set(&format!("hip{i}"), 30.0 * DEG);
    }
    h.ticks(250);
    let f = forces(&mut h, 1.0);
    eprintln!("lunge {f:?}");
    assert!(f[0] + f[1] < f[2] + f[3] - 1.0, "{f:?}");
    // Longer left legs (less flexion, hip following by half) move the weight right.
    let mut h = Harness::new(&Geo2::decl(), &[], 0.004).unwrap();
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

#[test]
fn the_paw_pad_carries_the_weight_and_gives_under_it() {
    use ParamValue::Number;
    let settle = |k: f64| {
        let params = [
            ("paw_stiffness", Number(k)),
            ("paw_damping", Number(40.0)),
            ("paw_travel", Number(0.01)),
        ];
        let mut h = Harness::new(&Geo2::decl(), &params, 0.004).unwrap();
        stand(&mut h);
        h.ticks(250);
        let f = forces(&mut h, 1.0);
        (f.iter().sum::<f64>(), h.get("height"))
    };
    let (soft_f, soft_h) = settle(750.0);
    let (stiff_f, stiff_h) = settle(3000.0);
    eprintln!("750 N/m: {soft_f} N at {soft_h} m; 3000 N/m: {stiff_f} N at {stiff_h} m");
    // The foot sensor below the pad reads the whole weight (1.24 kg: 12.2 N).
    for f in [soft_f, stiff_f] {
        assert!((f - 12.16).abs() < 0.5, "{f} N");
    }
    // ~3 N per foot: 4 mm on 750 N/m, 1 mm on 3000 N/m; the body sits 3 mm lower.
    let sink = stiff_h - soft_h;
    assert!(sink > 0.0025 && sink < 0.0035, "sank {sink} m");
    // Too heavy a foot for its shank is refused.
    let heavy = [("paw_stiffness", Number(750.0)), ("paw_mass", Number(0.05))];
    assert!(Harness::new(&Geo2::decl(), &heavy, 0.004).is_err());
}

#[test]
fn lift_off_phases_are_measured_in_foot_1s_cycle() {
    use measure::{wrap_cycle, Steps};
    let mut s = Steps {
        lifted_at: [f64::NAN; 4],
        ref_lift: f64::NAN,
        ..Steps::default()
    };
    // A trot at 1 Hz: 1 and 3 lift together, 2 and 4 half a cycle later; 0.3 s swings;
    // foot 3 lifts 0.1 s after foot 1, and every foot bounces once after landing.
    let lift = [0.0, 0.5, 0.1, 0.5];
    for k in 0..100 {
        let t0 = k as f64;
        for (i, l) in lift.iter().enumerate() {
            s.lifted_at[i] = t0 + l;
            s.landed(i, t0 + l + 0.3, 10.0);
            s.lifted_at[i] = t0 + l + 0.35;
            s.landed(i, t0 + l + 0.37, 10.0);
        }
    }
    let p: Vec<f64> = (0..4).map(|i| s.lift_phase(i).0).collect();
    assert!((p[2] - 0.1).abs() < 1e-9, "{p:?}");
    assert!((wrap_cycle(p[3] - p[1])).abs() < 1e-9, "{p:?}");
    assert!((p[1].abs() - 0.5).abs() < 1e-9, "{p:?}");
    assert!((s.cycle - 1.0).abs() < 1e-9);
    assert!(s.lift_phase(2).1 > 0.999, "a regular gait is coherent");
    // As many steps as bounces of each foot entered the rates.
    assert!((s.step_rate[0] - s.bounce_rate[0]).abs() < 1e-12);
    assert_eq!(wrap_cycle(0.75), -0.25);
    assert_eq!(wrap_cycle(-0.5), 0.5);
}
