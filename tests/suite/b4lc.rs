//! Seed 000's B4LC walking network (networks/b4lc.yaml): its structure is the seed's (groups,
//! behavior names and stimulation modes of the GUI tables), it walks in the physics world, it
//! is deterministic, and a broken copy of it gives located errors.

use super::{registry, root};
use spinet_engine::harness::first_divergence;
use spinet_engine::kind::{ParamValue, Slot};
use spinet_engine::{compile_file, compile_str, Executor, Options, Program};

fn network() -> Program {
    compiled(Vec::new())
}

/// networks/b4lc.yaml with `overrides` (`--set` pairs).
fn compiled(overrides: Vec<(String, String)>) -> Program {
    let path = root().join("networks/b4lc.yaml");
    let opts = Options {
        overrides,
        ..Options::default()
    };
    let c = compile_file(&path, &registry(), &opts);
    let text = c.render();
    c.result.unwrap_or_else(|_| panic!("{text}"))
}

/// The network without its learnt push-recovery reflexes (docs/b4lc/push_untrained.yaml: every
/// weight 0), as it was when the termination's takeover conditions were traced.
fn untrained() -> Program {
    let set = std::fs::read_to_string(root().join("docs/b4lc/push_untrained.yaml")).unwrap();
    let overrides = set
        .lines()
        .filter(|l| !l.starts_with('#'))
        .filter_map(|l| l.split_once(':'))
        .map(|(k, v)| (k.trim().to_string(), v.trim().to_string()))
        .collect::<Vec<_>>();
    assert_eq!(overrides.len(), 15, "{set}");
    compiled(overrides)
}

/// An executor of the network after `seconds` of it.
fn walked(p: &Program, seconds: f64) -> Executor {
    let mut e = Executor::new(p, &registry()).unwrap();
    for _ in 0..(seconds / p.dt).round() as u64 {
        e.tick();
    }
    e
}

/// The slot of the signal at `path`.
fn slot(p: &Program, path: &str) -> Slot {
    p.signal(path)
        .unwrap_or_else(|| panic!("no signal `{path}`"))
}

/// The plant's run report after `seconds` of the network.
fn walk(p: &Program, seconds: f64) -> Vec<(String, f64)> {
    walked(p, seconds)
        .reports()
        .into_iter()
        .filter(|(i, _, _)| p.modules[*i].path == "robot")
        .map(|(_, n, v)| (n, v))
        .collect()
}

fn figure(report: &[(String, f64)], name: &str) -> f64 {
    report
        .iter()
        .find(|(n, _)| n == name)
        .unwrap_or_else(|| panic!("no `{name}` in the report"))
        .1
}

#[test]
fn the_network_has_the_seeds_groups_behaviors_and_stimulation_modes() {
    let p = network();
    let stimulation = |path: &str| {
        let m = p
            .modules
            .iter()
            .find(|m| m.path == path)
            .unwrap_or_else(|| panic!("no `{path}` in the compiled network"));
        match m.params.iter().find(|(n, _)| n == "stimulation") {
            Some((_, ParamValue::Choice(c))) => c.clone(),
            _ => "auto".to_string(),
        }
    };
    // The GUI tables of seed 000 (L404–L515), as docs/b4lc.md maps them to paths.
    let mut want: Vec<(String, &str)> = [
        ("brain.stand", "enabled"),
        ("brain.walk", "enabled"),
        ("brain.walking_initiation", "auto"),
        ("brain.walking_cyclic", "auto"),
        ("walking_phase.stand", "auto"),
        ("walking_phase.walking_initiation_right", "auto"),
        ("walking_phase.spg_walking", "auto"),
        ("lower_trunk.balance_spine_x", "enabled"),
    ]
    .iter()
    .map(|(a, b)| (a.to_string(), *b))
    .collect();
    for side in ["left", "right"] {
        for k in 1..=5 {
            want.push((format!("walking_phase.walking_phase_{k}_{side}"), "auto"));
        }
        for unit in [
            "upright_trunk",
            "lat_foot_placem",
            "lock_hip",
            "control_pelvis_roll",
            "control_pelvis_yaw",
            "hold_joint_pos_hip_x",
        ] {
            want.push((format!("lower_trunk.{unit}_{side}"), "auto"));
        }
        for unit in ["balance_ankle_pitch", "forward_velocity"] {
            want.push((format!("spinal_cord.{unit}_{side}"), "auto"));
        }
        for unit in [
            "stand",
            "walking_init",
            "walking_phase_1",
            "walking_phase_5",
            "foot_contact",
            "heel_strike",
            "lock_knee",
            "ankle_brake",
            "cutaneous_reflex",
            "lat_balance_ankle",
            "balance_ankle_pitch",
            "control_ankle_roll",
            "weight_acceptance",
            "lift_leg",
            "leg_propel",
        ] {
            want.push((format!("{side}_leg.{unit}"), "auto"));
        }
    }
    for (path, mode) in &want {
        assert_eq!(stimulation(path), *mode, "{path}");
    }
    // The kinds the seed's unit types call for.
    let kind = |path: &str| &p.modules.iter().find(|m| m.path == path).unwrap().kind;
    assert_eq!(kind("walking_phase.left"), "phase_machine");
    assert_eq!(kind("lower_trunk.lock_hip_left"), "lock_hip");
    assert_eq!(kind("left_leg.lift_leg"), "motor_pattern");
    assert_eq!(kind("left_leg.heel_strike"), "event_reflex");
    assert_eq!(kind("lower_trunk.lat_foot_placem_right"), "xcom_reflex");
}

#[test]
fn it_walks_10_steps_without_a_fall_and_twice_the_same() {
    let p = network();
    let r = walk(&p, 8.0);
    let (falls, steps, distance) = (
        figure(&r, "falls"),
        figure(&r, "steps"),
        figure(&r, "distance"),
    );
    eprintln!("8 s: falls {falls}, steps {steps}, distance {distance:.2} m");
    // Measured by the plant: foot strikes on force, CoM travel. It stands until 1 s, then
    // walks 7 s (measured: 22 steps, 6.1 m); the issue asks for ≥ 10 steps.
    assert_eq!(falls, 0.0, "{r:?}");
    assert!(steps >= 15.0, "{r:?}");
    assert!(distance > 5.0, "{r:?}");
    // The seed's optimisation measures (issue 16) come from the same walk: whole strides from
    // the first strike, and the XcoM's path per stride at least the CoM's travel per stride
    // (measured over 60 s: 0.74 m against 0.60 m).
    let cycles = figure(&r, "cycles");
    assert_eq!(cycles, (steps - 1.0) / 2.0, "{r:?}");
    let per_stride = 2.0 * distance / steps;
    let path = figure(&r, "xcom_path_cycle");
    assert!(path > per_stride && path < 3.0 * per_stride, "{r:?}");
    for k in ["ankle_torque_cycle", "hip_torque_cycle", "speed_sq_error"] {
        assert!(figure(&r, k) > 0.0, "{k}: {r:?}");
    }
    // Two executors of the program, tick by tick, every slot bit-identical.
    let reg = registry();
    let (mut a, mut b) = (
        Executor::new(&p, &reg).unwrap(),
        Executor::new(&p, &reg).unwrap(),
    );
    assert_eq!(first_divergence(&mut a, &mut b, 3000), None);
}

#[test]
fn a_broken_copy_of_the_network_gives_located_errors() {
    let path = root().join("networks/b4lc.yaml");
    let text = std::fs::read_to_string(&path).unwrap();
    let broken = [
        // a phase machine with four thresholds for five phases
        (
            "[1e9, 1e9, $toe_off_load / 1 N, 1.5, $strike_load / 1 N]",
            "[1e9, 1e9, 0.5, 1]",
        ),
        // a gain without its unit
        ("roll_k: 600 N·m/rad", "roll_k: 600"),
        // a misspelt port
        (
            "lower_trunk.lock_hip_left.mode ->",
            "lower_trunk.lock_hip_left.mod ->",
        ),
        // a force fed to an angle
        (
            "- left_leg.q_hip_y.y -> lower_trunk.lock_hip_left.angle",
            "- robot.heel_l -> lower_trunk.lock_hip_left.angle",
        ),
    ];
    for (from, to) in broken {
        assert!(text.contains(from), "{from}");
        let bad = text.replacen(from, to, 1);
        let c = compile_str(
            path.to_str().unwrap(),
            &bad,
            &registry(),
            &Options::default(),
        );
        let shown = c.render();
        assert!(c.result.is_err(), "{to}: compiled");
        assert!(shown.contains("b4lc.yaml:"), "{to}: not located\n{shown}");
    }
}

#[test]
fn walking_termination_ends_standing_with_both_feet_loaded() {
    // Walk from 1 s, set the Walking slider to 0 at 3 s (Walking Termination: slow down, a
    // closing step beside the stance foot, then Stand), run to 8 s. Everything judged is
    // measured by the plant in the physics world (scripts/b4lc_terminate.sh surveys stop times
    // across the gait cycle). Measured from 3 s: Stand takes over at 6.18 s; the CoM then sways
    // between the feet, at most 0.29 m/s in 6–7 s and 0.05 m/s in 7–8 s.
    let p = network();
    let slot = |path: &str| slot(&p, path);
    let walking = p
        .param("brain.walking.value")
        .expect("the Walking slider is a bindable parameter");
    let ticks = |s: f64| (s / p.dt).round() as u64;
    let mut e = walked(&p, 3.0);
    // It walks at the stop: Walking Cyclic active, Stand inhibited, and the CoM moving.
    assert_eq!(e.get(slot("brain.walking_cyclic.a")), 1.0);
    assert_eq!(e.get(slot("brain.stand.a")), 0.0);
    assert!(e.get(slot("robot.com_vx")) > 0.5);
    e.set(walking, 0.0);
    let speed = |e: &Executor| {
        e.get(slot("robot.com_vx"))
            .hypot(e.get(slot("robot.com_vy")))
    };
    let (mut stand_at, mut early, mut late) = (None, 0.0f64, 0.0f64);
    for k in 1..=ticks(5.0) {
        e.tick();
        let t = 3.0 + k as f64 * p.dt;
        if stand_at.is_none() && e.get(slot("brain.stand.a")) > 0.5 {
            stand_at = Some(t);
        }
        if (6.0..7.0).contains(&t) {
            early = early.max(speed(&e));
        }
        if t >= 7.0 {
            late = late.max(speed(&e));
        }
    }
    let get = |path: &str| e.get(slot(path));
    let (load_l, load_r) = (get("robot.load_l"), get("robot.load_r"));
    let gap = get("robot.com_x_r") - get("robot.com_x_l"); // left ankle ahead of the right
    let width = get("robot.com_y_r") - get("robot.com_y_l");
    eprintln!(
        "Stand from {stand_at:?} s; at 8 s: loads {load_l:.0}/{load_r:.0} N, feet {:.1} cm \
         ahead / {:.1} cm apart; CoM speed max {:.0} mm/s in 6–7 s, {:.0} mm/s in 7–8 s",
        gap * 100.0,
        width * 100.0,
        early * 1000.0,
        late * 1000.0
    );
    let stand_at = stand_at.expect("Stand never took over");
    assert!(stand_at < 6.5, "Stand only at {stand_at} s");
    assert_eq!(get("robot.fallen"), 0.0);
    assert_eq!(get("brain.walking_cyclic.a"), 0.0);
    assert_eq!(get("brain.walking_termination.a"), 0.0);
    // Both feet carry the body (m·g = 745.6 N), side by side, at about hip width.
    assert!(load_l > 100.0 && load_r > 100.0, "loads {load_l}/{load_r}");
    assert!(
        (load_l + load_r - 745.6).abs() < 60.0,
        "loads {load_l}/{load_r}"
    );
    assert!(gap.abs() < 0.08, "feet {gap} m apart sagittally");
    assert!(
        width > 0.08 && width < 0.3,
        "feet {width} m apart laterally"
    );
    // At rest but for the sideways sway, which decays.
    assert!(
        early < 0.3 && late < 0.6 * early,
        "CoM speed {early} then {late} m/s"
    );
}

#[test]
fn a_termination_hands_over_to_stand_only_with_the_xcom_over_the_feet_and_a_slow_sway() {
    // Stop at 3.413 s, on the network without its push reflexes, where this was traced: the
    // first closing steps land with the CoM moving sideways at 0.4 m/s or the XcoM beyond the
    // toes; Stand taking over there (before these two conditions) toppled the robot at 7.96 s.
    // Now the phase machines step in place until both hold. Measured: Stand from 7.16 s,
    // standing at 10 s (scripts/b4lc_terminate.sh surveys 50 stop times).
    let p = untrained();
    let slot = |path: &str| slot(&p, path);
    let ticks = |s: f64| (s / p.dt).round() as u64;
    let mut e = walked(&p, 3.413);
    e.set(p.param("brain.walking.value").unwrap(), 0.0);
    let mut at_takeover = None;
    for _ in ticks(3.413)..ticks(10.0) {
        // (Stand follows the check one tick later: the values it was taken on.)
        let seen = (
            e.get(slot("robot.com_vy")),
            e.get(slot("spinal_cord.forward_velocity_left.xcom")),
            e.get(slot("spinal_cord.forward_velocity_right.xcom")),
        );
        e.tick();
        if at_takeover.is_none() && e.get(slot("brain.stand.a")) > 0.5 {
            at_takeover = Some(seen);
        }
        assert_eq!(e.get(slot("robot.fallen")), 0.0, "fell");
    }
    let (vy, xl, xr) = at_takeover.expect("Stand never took over");
    eprintln!(
        "at the takeover: vy {vy:.3} m/s, sagittal XcoM {xl:.3} / {xr:.3} m ahead of the ankles"
    );
    assert!(vy.abs() < 0.2, "the CoM went sideways at {vy} m/s");
    assert!(
        xl < 0.12 && xr < 0.12,
        "the XcoM {xl} / {xr} m ahead of the ankles"
    );
    assert_eq!(e.get(slot("brain.stand.a")), 1.0);
    assert_eq!(e.get(slot("brain.walking_cyclic.a")), 0.0);
}

#[test]
fn it_walks_again_after_a_termination() {
    // Stop at 3 s (Stand from 6.18 s, as the termination test), Walk again at 8 s: the
    // initiation puts both phase machines back into their entry phases and cyclic walking
    // clears the terminated Stand's settings, so it starts as at t = 0. Measured by the plant
    // from 8 s to 14 s: 18 steps, 5.16 m, no fall (docs/b4lc.md, "Walking again").
    let p = network();
    let slot = |path: &str| slot(&p, path);
    let walking = p.param("brain.walking.value").unwrap();
    let ticks = |s: f64| (s / p.dt).round() as u64;
    let report = |e: &Executor, name: &str| {
        let r: Vec<_> = e
            .reports()
            .into_iter()
            .filter(|(i, _, _)| p.modules[*i].path == "robot")
            .map(|(_, n, v)| (n, v))
            .collect();
        figure(&r, name)
    };
    let mut e = walked(&p, 3.0);
    e.set(walking, 0.0);
    for _ in ticks(3.0)..ticks(8.0) {
        e.tick();
    }
    assert_eq!(e.get(slot("brain.stand.a")), 1.0, "not standing at 8 s");
    assert_eq!(e.get(slot("brain.terminated.a")), 1.0);
    let (steps, distance) = (report(&e, "steps"), report(&e, "distance"));
    e.set(walking, 1.0);
    for _ in ticks(8.0)..ticks(14.0) {
        e.tick();
        assert_eq!(e.get(slot("robot.fallen")), 0.0, "fell");
    }
    let (steps, distance) = (
        report(&e, "steps") - steps,
        report(&e, "distance") - distance,
    );
    eprintln!("walking again, 8–14 s: {steps} steps, {distance:.2} m");
    assert_eq!(e.get(slot("brain.walking_cyclic.a")), 1.0);
    assert_eq!(e.get(slot("brain.terminated.a")), 0.0);
    assert!(
        steps >= 12.0 && distance > 3.0,
        "{steps} steps, {distance} m"
    );
}

/// `spinet run` with `args` (after `run networks/b4lc.yaml`), which must succeed: its whole
/// printout (stdout and stderr) and the plant's report (the `robot: NAME = VALUE` lines).
fn run_cli(args: &[&str]) -> (String, Vec<(String, f64)>) {
    let mut all = vec!["run", "networks/b4lc.yaml"];
    all.extend_from_slice(args);
    let o = super::spinet(&all);
    let out = format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(o.status.success(), "{out}");
    let report = super::plant_report(&out);
    (out, report)
}

#[test]
fn the_speed_fit_follows_a_speed_change_while_walking() {
    // docs/b4lc/speeds_fit.yaml makes the motor patterns' T1–T3 (and 12 more parameters)
    // functions of v_cmd, so a speed change while running moves them: every one must be
    // bindable, or `--at` refuses the change. Walking on across the change is measured by the
    // plant (scripts/b4lc_ramp.sh runs the whole ramp: 0.625 → 1.25 → 0.625 m/s, 150 s).
    let (out, report) = run_cli(&[
        "--set-file",
        "docs/b4lc/speeds_fit.yaml",
        "--set",
        "v_cmd=0.625",
        "--at",
        "2 s:v_cmd=1.25",
        "--duration",
        "4 s",
        "--no-plot",
    ]);
    assert!(out.contains("at 2 s: v_cmd=1.25"), "{out}");
    assert_eq!(figure(&report, "falls"), 0.0, "{out}");
    assert!(figure(&report, "steps") >= 6.0, "{out}"); // measured: 9
                                                       // Each foot's steps: the mean over both lies between them.
    let (l, r) = (
        figure(&report, "step_length_left"),
        figure(&report, "step_length_right"),
    );
    let m = figure(&report, "step_length_mean");
    assert!(
        l > 0.05 && r > 0.05 && l.min(r) <= m && m <= l.max(r),
        "{out}"
    );
}

/// The walk a chain of stage points starts from, the one its rollouts were searched from
/// (scripts/b4lc_speed_steps.sh; the points hold only on it, docs/b4lc.md).
#[derive(Clone, Copy)]
enum Warm {
    /// The fit at 1.25 m/s from standing for 25 s; the points of docs/b4lc/steps.
    Standing,
    /// The fit's ramp 0.625 → 1.25 m/s over 10–70 s, then 10 s at 1.25 m/s (the script's
    /// RAMP=1); the points of docs/b4lc/ramp_steps.
    Ramp,
    /// The fits ramped as by scripts/b4lc_ramp.sh 0.625 1.575 10 105, its changes before
    /// 105 s (the last 1.57 m/s at 104.5 s), docs/b4lc/ramp_steps/fit.yaml from the first
    /// step above 1.25 m/s; a point of docs/b4lc/ramp_top at 105 s.
    RampTop,
}

impl Warm {
    /// The options of the warm-up, the first stage's start (s) and the stage points' folder.
    fn setup(self) -> (Vec<String>, usize, &'static str) {
        let mut args = ["--set-file", "docs/b4lc/speeds_fit.yaml"]
            .map(String::from)
            .to_vec();
        // scripts/b4lc_ramp.sh's changes: v_cmd from v0 at t0 to v1 at t1 every 0.5 s, those
        // before `end`, and `above` in force from the first step above 1.25 m/s.
        let mut ramp = |v1: f64, t1: f64, end: f64, above: Option<&str>| {
            let (v0, t0) = (0.625, 10.0);
            args.push(format!("--set=v_cmd={v0}"));
            let n = ((t1 - t0) / 0.5_f64).round() as usize;
            let step = |i: usize| (t0 + i as f64 * 0.5, v0 + (v1 - v0) * i as f64 / n as f64);
            for (t, v) in (1..=n).map(step).take_while(|&(t, _)| t < end) {
                args.extend(["--at".into(), format!("{t:.4} s:v_cmd={v:.5}")]);
            }
            if let Some(file) = above {
                let (t, _) = (1..=n).map(step).find(|&(_, v)| v > 1.25).unwrap();
                let file = root().join(file);
                args.extend(["--at".into(), format!("{t:.4} s:@{}", file.display())]);
            }
        };
        match self {
            Warm::Standing => {
                args.push("--set=v_cmd=1.25".into());
                (args, 25, "docs/b4lc/steps")
            }
            Warm::Ramp => {
                ramp(1.25, 70.0, 80.0, None);
                (args, 80, "docs/b4lc/ramp_steps")
            }
            Warm::RampTop => {
                ramp(1.575, 105.0, 105.0, Some("docs/b4lc/ramp_steps/fit.yaml"));
                (args, 105, "docs/b4lc/ramp_top")
            }
        }
    }
}

/// The CoM's mean forward speed (`robot.com_vx`) over `from..to` s of a plant trace.
fn mean_speed(trace: &str, from: usize, to: usize) -> f64 {
    let head: Vec<&str> = trace.lines().next().unwrap().split(',').collect();
    let vx = head.iter().position(|c| *c == "robot.com_vx").unwrap();
    let v: Vec<f64> = trace
        .lines()
        .skip(1)
        .filter_map(|l| {
            let row: Vec<&str> = l.split(',').collect();
            let t: f64 = row[0].parse().ok()?;
            (t >= from as f64 && t < to as f64).then(|| row[vx].parse().ok())?
        })
        .collect();
    v.iter().sum::<f64>() / v.len() as f64
}

/// scripts/b4lc_speed_steps.sh's chain: the warm-up, then each stage's point (searched from
/// the walk that ran the stages before it) takes over in turn, every stage for 15 s and the
/// last for `last` s. The speed of each stage, the CoM's mean forward speed over its last
/// 10 s, the last stage's over all of its time, and the trace. From standing the fit falls
/// within 9 s at 1.375 m/s and above (docs/b4lc.md, "Upward by continuation").
fn walk_stages(warm: Warm, stages: &[&str], last: usize, scratch: &str) -> (Vec<f64>, f64, String) {
    let (mut args, first, folder) = warm.setup();
    let start = |k: usize| first + 15 * k;
    for (k, name) in stages.iter().enumerate() {
        let file = root().join(format!("{folder}/{name}.yaml"));
        args.push("--at".into());
        args.push(format!("{} s:@{}", start(k), file.display()));
    }
    let end = start(stages.len() - 1) + last;
    let dir = super::scratch(scratch);
    let plot = dir.to_str().unwrap();
    args.extend(["--duration", &format!("{end} s"), "--plot", plot].map(String::from));
    let (out, report) = run_cli(&args.iter().map(String::as_str).collect::<Vec<_>>());
    assert_eq!(figure(&report, "falls"), 0.0, "{out}");
    let trace = std::fs::read_to_string(dir.join("trace.csv")).unwrap();
    let ends = (1..stages.len()).map(start).chain([end]);
    let speeds = ends.map(|t| mean_speed(&trace, t - 10, t)).collect();
    let v = mean_speed(&trace, start(stages.len() - 1), end);
    (speeds, v, trace)
}

/// The four stages of both chains (docs/b4lc/steps, docs/b4lc/ramp_steps) and their commands.
const STAGES: [(&str, f64); 4] = [
    ("v1.3", 1.3),
    ("v1.375", 1.375),
    ("v1.5", 1.5),
    ("v1.625", 1.625),
];

#[test]
fn the_continuations_stage_points_walk_above_the_fits_range() {
    let (speeds, ..) = walk_stages(Warm::Standing, &STAGES.map(|s| s.0), 15, "b4lc-steps");
    eprintln!("stage speeds {speeds:?}");
    // Measured: 1.272, 1.319, 1.352, 1.342 m/s. Every stage after the first walks faster than
    // 1.3 m/s, beyond the fit's best (1.20 m/s over 60 s at 1.25 m/s) and the first stage's;
    // 1.375 m/s is within the 10 %, 1.5 and 1.625 m/s are not (−9.9 %, −17.4 %).
    assert!(
        speeds[1..].iter().all(|&v| v > 1.3 && v > speeds[0]),
        "{speeds:?}"
    );
    assert!((speeds[1] / STAGES[1].1 - 1.0).abs() <= 0.1, "{speeds:?}");
}

#[test]
fn a_second_stage_at_one_point_five_walks_it_within_ten_percent_for_a_minute() {
    // The second 1.5 m/s stage (v1.5_2: searched from the walk that ran v1.5, within v1.5's
    // values ± 7.5 % of each parameter's range) held for its 60 s check. Measured: 1.354 m/s
    // (−9.7 %), no fall; v1.5 alone walked 1.345 m/s (−10.3 %). The margin is 0.3 %: the runs
    // are deterministic, and a change to the network or plant that moves it means searching
    // the stage again.
    let (_, v, _) = walk_stages(
        Warm::Standing,
        &["v1.3", "v1.375", "v1.5", "v1.5_2"],
        60,
        "b4lc-v1.5_2",
    );
    eprintln!("v1.5_2 over 60 s: {v} m/s");
    assert!((v / 1.5 - 1.0).abs() <= 0.1, "{v} m/s");
}

#[test]
fn from_the_fits_ramp_the_stage_points_walk_up_to_one_point_six_two_five_within_ten_percent() {
    // The chain from the fit's ramp (RAMP=1 scripts/b4lc_speed_steps.sh): 0.625 → 1.25 m/s
    // over 10–70 s, then docs/b4lc/ramp_steps' points at 1.3, 1.375 and 1.5 m/s for 15 s each
    // and 1.625 m/s for 60 s, a staircase across the seed's range. Measured: 1.291, 1.354,
    // 1.495 and 1.548 m/s over each stage's last 10 s; 1.559 m/s (−4.1 %) over the 60 s at
    // 1.625 m/s, where the chain from standing walks 1.331 m/s (−18.1 %).
    let (speeds, v, _) = walk_stages(Warm::Ramp, &STAGES.map(|s| s.0), 60, "b4lc-ramp-steps");
    eprintln!("stage speeds {speeds:?}, 1.625 m/s over 60 s: {v} m/s");
    for (speed, (name, command)) in speeds.iter().zip(STAGES) {
        assert!((speed / command - 1.0).abs() <= 0.1, "{name}: {speeds:?}");
    }
    assert!((v / 1.625 - 1.0).abs() <= 0.1, "{v} m/s");
}

#[test]
fn the_fits_follow_a_ramp_across_the_range_and_the_top_points_hold_one_point_six_and_six_two_five()
{
    // scripts/b4lc_ramp.sh 0.625 1.575 10 105 with docs/b4lc/ramp_steps/fit.yaml above
    // 1.25 m/s, then one of docs/b4lc/ramp_top's points for 60 s (each searched from that
    // walk). Measured (5 s windows): 0.65 → 1.53 m/s while the command rises 0.65 → 1.55,
    // speed per command 0.94, correlation 0.99 over the whole run with the 1.625 m/s point;
    // 1.531 m/s (−4.3 %) at 1.6 m/s, 1.524 m/s (−6.2 %) at 1.625 m/s.
    for (name, command) in [("v1.6", 1.6), ("v1.625", 1.625)] {
        let scratch = format!("b4lc-ramp-top-{name}");
        let (_, v, trace) = walk_stages(Warm::RampTop, &[name], 60, &scratch);
        // The ramp: its command averages 0.72 m/s over 15–25 s and 1.52 m/s over 95–105 s;
        // walked (measured) 0.732 and 1.501 m/s.
        let (low, high) = (mean_speed(&trace, 15, 25), mean_speed(&trace, 95, 105));
        eprintln!("ramp {low} m/s (15–25 s), {high} m/s (95–105 s); {name} over 60 s: {v} m/s");
        assert!((low / 0.72 - 1.0).abs() <= 0.1, "{low} m/s");
        assert!((high / 1.52 - 1.0).abs() <= 0.1, "{high} m/s");
        assert!((v / command - 1.0).abs() <= 0.1, "{name}: {v} m/s");
    }
}

#[test]
fn the_walking_direction_turns_the_path_while_walking() {
    // Walking Direction (the GUI's slider) is Control Pelvis Yaw's target: changed at 2 s to
    // ±0.3 rad, the path turns with it. Measured by the plant (lateral drift of the CoM from
    // its start, 10 s): +0.3 rad −0.35 m, −0.3 rad −2.64 m (straight on −1.57 m: the
    // initiation's sideways drift), i.e. 2.29 m apart after ~6.7 m of walking, the turn itself
    // taking 2–5 s (2·sin 0.3 · 6.7 m ≈ 4 m once turned).
    let drift = |direction: &str| {
        let turn = format!("2 s:direction={direction} rad");
        let (out, report) = run_cli(&["--at", &turn, "--duration", "10 s", "--no-plot"]);
        assert_eq!(figure(&report, "falls"), 0.0, "{out}");
        figure(&report, "lateral_drift")
    };
    let (left, right) = (drift("0.3"), drift("-0.3"));
    assert!(left - right > 1.5, "left {left} m, right {right} m");
}

#[test]
fn the_em_learnt_push_recovery_survives_pushes_from_behind_the_untrained_network_does_not() {
    // The network's push-recovery weights are the θ that scripts/b4lc_push_em.sh learnt (seed 1,
    // docs/b4lc/push_em_theta.yaml); docs/b4lc/push_untrained.yaml sets them all to 0. A 300 N,
    // 0.1 s push from behind in late single support, at two times of the stride where the
    // untrained network falls (measured: at 21.79 s and 21.84 s); the network walks on to 24 s
    // (measured: to 30 s).
    let falls = |at: &str, trained: bool| {
        let push_at = format!("push_at={at} s");
        let mut args = vec![
            "--set",
            "push_x=300",
            "--set",
            &push_at,
            "--duration",
            "24 s",
            "--no-plot",
        ];
        if !trained {
            args.extend(["--set-file", "docs/b4lc/push_untrained.yaml"]);
        }
        figure(&run_cli(&args).1, "falls")
    };
    for at in ["20.232", "20.29"] {
        assert_eq!(falls(at, false), 1.0, "untrained, push at {at} s");
        assert_eq!(falls(at, true), 0.0, "learnt, push at {at} s");
    }
}
