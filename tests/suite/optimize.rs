//! `spinet optimize`: PSO finds a known minimum and EM fits an RBF policy to a known function,
//! their logs do not depend on `--jobs`, a failed rollout is scored and not fatal, bad names and
//! options are refused before any rollout, and the points written are what `--set-file` applies.

use super::{scratch, spinet};

fn text(o: &std::process::Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

/// The command was refused as a usage error (exit 2) with a message containing `says`.
fn refused(o: &std::process::Output, says: &str) {
    assert_eq!(o.status.code(), Some(2), "{says}: {}", text(o));
    assert!(text(o).contains(says), "{says}: {}", text(o));
}

fn bowl(file: &str, out: &std::path::Path, jobs: &str) -> std::process::Output {
    spinet(&[
        "optimize",
        file,
        "--param",
        "x=-5:6",
        "--param",
        "y=-5:5",
        "--minimize",
        "f.y",
        "--particles",
        "10",
        "--iterations",
        "40",
        "--seed",
        "3",
        "--jobs",
        jobs,
        "--out",
        out.to_str().unwrap(),
    ])
}

#[test]
fn pso_finds_the_bottom_of_a_bowl_the_same_on_any_number_of_threads() {
    let dir = scratch("opt-bowl");
    let (one, two) = (dir.join("one"), dir.join("two"));
    let o = bowl("tests/fixtures/optimize/bowl.yaml", &one, "1");
    assert!(o.status.success(), "{}", text(&o));
    let o = bowl("tests/fixtures/optimize/bowl.yaml", &two, "2");
    assert!(o.status.success(), "{}", text(&o));
    let log = std::fs::read_to_string(one.join("rollouts.csv")).unwrap();
    assert_eq!(log.lines().count(), 1 + 10 * 40);
    assert_eq!(
        log,
        std::fs::read_to_string(two.join("rollouts.csv")).unwrap()
    );
    // (x − 1)² + (y + 2)² has its minimum 0 at (1, −2).
    let best = std::fs::read_to_string(one.join("best.yaml")).unwrap();
    let value = |k: &str| -> f64 {
        let l = best
            .lines()
            .find(|l| l.starts_with(&format!("{k}: ")))
            .unwrap();
        l[k.len() + 2..].trim().parse().unwrap()
    };
    assert!((value("x") - 1.0).abs() < 0.01, "{best}");
    assert!((value("y") + 2.0).abs() < 0.01, "{best}");
    assert!(one.join("convergence.png").is_file());
    // The best point, applied by --set-file, is where the network's f is that small.
    let o = spinet(&[
        "run",
        "tests/fixtures/optimize/bowl.yaml",
        "--set-file",
        one.join("best.yaml").to_str().unwrap(),
        "--no-plot",
        "--trace",
        dir.join("t.csv").to_str().unwrap(),
        "--signals",
        "f.y",
    ]);
    assert!(o.status.success(), "{}", text(&o));
    let t = std::fs::read_to_string(dir.join("t.csv")).unwrap();
    let f: f64 = t
        .lines()
        .last()
        .unwrap()
        .split(',')
        .nth(1)
        .unwrap()
        .parse()
        .unwrap();
    assert!(f < 1e-3, "{t}");
}

/// In a run on bowl_with_a_wall.yaml: some rollouts failed, exactly those with x ≤ 0 (a
/// period the compiler refuses), and the summary counts them.
fn failed_only_behind_the_wall(dir: &std::path::Path, o: &std::process::Output) {
    let log = std::fs::read_to_string(dir.join("rollouts.csv")).unwrap();
    let failed: Vec<&str> = log.lines().filter(|l| l.contains(",failed: ")).collect();
    assert!(!failed.is_empty(), "no rollout hit x ≤ 0");
    for l in &failed {
        let x: f64 = l.split(',').nth(2).unwrap().parse().unwrap();
        assert!(x <= 0.0 && l.contains("must be > 0 s"), "{l}");
    }
    assert!(
        text(o).contains(&format!("({} failed)", failed.len())),
        "{}",
        text(o)
    );
}

#[test]
fn a_refused_value_fails_its_rollout_not_the_optimisation() {
    let dir = scratch("opt-wall");
    let o = bowl("tests/fixtures/optimize/bowl_with_a_wall.yaml", &dir, "2");
    assert!(o.status.success(), "{}", text(&o));
    failed_only_behind_the_wall(&dir, &o);
}

#[test]
fn bad_names_are_refused_before_any_rollout() {
    let dir = scratch("opt-bad");
    let out = dir.to_str().unwrap();
    let o = spinet(&[
        "optimize",
        "tests/fixtures/optimize/bowl.yaml",
        "--param",
        "z=0:1",
        "--minimize",
        "f.y",
        "--out",
        out,
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    assert!(text(&o).contains("did you mean `x`?"), "{}", text(&o));
    let o = spinet(&[
        "optimize",
        "tests/fixtures/optimize/bowl.yaml",
        "--param",
        "x=0:1",
        "--maximize",
        "f.z",
        "--out",
        out,
    ]);
    refused(&o, "did you mean `f.y`?");
    let o = spinet(&[
        "optimize",
        "tests/fixtures/optimize/bowl.yaml",
        "--param",
        "x=0:1",
        "--param",
        "x=2:3",
        "--minimize",
        "f.y",
        "--out",
        out,
    ]);
    refused(&o, "`x` is given twice");
    assert!(!dir.join("rollouts.csv").exists());
}

#[test]
fn ctrl_c_ends_it_and_keeps_the_finished_iterations() {
    let dir = scratch("opt-int");
    let c = std::process::Command::new(env!("CARGO_BIN_EXE_spinet"))
        .args([
            "optimize",
            "tests/fixtures/optimize/bowl.yaml",
            "--param",
            "x=-5:6",
            "--minimize",
            "f.y",
            "--iterations",
            "100000000",
            "--out",
            dir.to_str().unwrap(),
        ])
        .current_dir(super::root())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // Until it has logged some rollouts.
    let log = dir.join("rollouts.csv");
    let end = std::time::Instant::now() + std::time::Duration::from_secs(60);
    while std::fs::read_to_string(&log).map_or(0, |t| t.lines().count()) < 100 {
        assert!(std::time::Instant::now() < end, "it never logged");
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    std::process::Command::new("kill")
        .args(["-INT", &c.id().to_string()])
        .status()
        .unwrap();
    let o = c.wait_with_output().unwrap();
    assert_eq!(o.status.code(), Some(130), "{}", text(&o));
    assert!(text(&o).contains("stopped by Ctrl-C"), "{}", text(&o));
    assert!(dir.join("best.yaml").is_file());
    let rows = std::fs::read_to_string(&log).unwrap().lines().count() - 1;
    assert_eq!(rows % 20, 0, "whole iterations of 20 particles: {rows}");
}

#[test]
fn ctrl_c_stops_a_long_rollout_at_once() {
    let dir = scratch("opt-int-long");
    let c = std::process::Command::new(env!("CARGO_BIN_EXE_spinet"))
        .args([
            "optimize",
            "networks/runbot.yaml",
            "--param",
            "G_M_h=2.4:2.6",
            "--maximize",
            "robot.distance",
            "--duration",
            "100000 s",
            "--particles",
            "2",
            "--jobs",
            "2",
            "--out",
            dir.to_str().unwrap(),
        ])
        .current_dir(super::root())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let end = std::time::Instant::now() + std::time::Duration::from_secs(60);
    while !dir.join("rollouts.csv").exists() {
        assert!(std::time::Instant::now() < end, "it never started");
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    std::thread::sleep(std::time::Duration::from_millis(300));
    let sent = std::time::Instant::now();
    std::process::Command::new("kill")
        .args(["-INT", &c.id().to_string()])
        .status()
        .unwrap();
    let o = c.wait_with_output().unwrap();
    // A day of simulated walking takes hours; stopping takes one look every 100 ticks.
    assert!(sent.elapsed() < std::time::Duration::from_secs(20));
    assert_eq!(o.status.code(), Some(130), "{}", text(&o));
    assert!(
        text(&o).contains("before an iteration finished"),
        "{}",
        text(&o)
    );
}

fn em(file: &str, out: &std::path::Path, jobs: &str, extra: &[&str]) -> std::process::Output {
    let mut args = vec!["optimize", file, "--method", "em"];
    args.extend_from_slice(extra);
    args.extend(["--jobs", jobs, "--out", out.to_str().unwrap()]);
    spinet(&args)
}

/// The last value of `reward.a` in a run of rbf_fit.yaml with a point applied.
fn fit_return(point: &std::path::Path, dir: &std::path::Path) -> f64 {
    let t = dir.join("fit.csv");
    let o = spinet(&[
        "run",
        "tests/fixtures/optimize/rbf_fit.yaml",
        "--set-file",
        point.to_str().unwrap(),
        "--no-plot",
        "--trace",
        t.to_str().unwrap(),
        "--signals",
        "reward.a",
    ]);
    assert!(o.status.success(), "{}", text(&o));
    let t = std::fs::read_to_string(t).unwrap();
    t.lines()
        .last()
        .unwrap()
        .split(',')
        .nth(1)
        .unwrap()
        .parse()
        .unwrap()
}

#[test]
fn em_fits_an_rbf_policy_the_same_on_any_number_of_threads() {
    let dir = scratch("opt-em");
    let (one, two) = (dir.join("one"), dir.join("two"));
    let w: Vec<String> = (0..5).map(|j| format!("policy.w{j}=-2:2")).collect();
    let mut extra: Vec<&str> = w.iter().flat_map(|w| ["--param", w.as_str()]).collect();
    extra.extend([
        "--maximize",
        "reward.a",
        "--iterations",
        "80",
        "--rollouts-per-iteration",
        "10",
        "--best",
        "5",
    ]);
    let file = "tests/fixtures/optimize/rbf_fit.yaml";
    let o = em(file, &one, "1", &extra);
    assert!(o.status.success(), "{}", text(&o));
    assert!(text(&o).contains("(converged)"), "{}", text(&o));
    let o = em(file, &two, "2", &extra);
    assert!(o.status.success(), "{}", text(&o));
    let log = std::fs::read_to_string(one.join("rollouts.csv")).unwrap();
    assert_eq!(
        log,
        std::fs::read_to_string(two.join("rollouts.csv")).unwrap()
    );
    let rows: Vec<Vec<&str>> = log
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(rows.len() % 11, 0, "θ and 10 perturbations per iteration");
    assert!(rows.len() < 80 * 11, "it stopped when θ stood still");
    // Rollout 0 of each iteration is θ itself: with every weight 0 (the middle of the ranges)
    // the return is exp(−½·(7/30/0.1)²) ≈ 0.066 (0.069 on the 100 Hz grid).
    let theta: Vec<f64> = rows
        .iter()
        .filter(|r| r[1] == "0")
        .map(|r| r[7].parse().unwrap())
        .collect();
    assert!(rows[0][2..7].iter().all(|w| *w == "0.0"), "{:?}", rows[0]);
    assert!((theta[0] - 0.069).abs() < 0.005, "{}", theta[0]);
    assert!(*theta.last().unwrap() > 0.99, "{theta:?}");
    // What it writes: the best rollout and the final θ, each a --set-file.
    assert!(fit_return(&one.join("best.yaml"), &dir) > 0.99);
    let last = fit_return(&one.join("theta.yaml"), &dir);
    assert!(last > 0.99, "{last}");
    assert!(one.join("convergence.png").is_file());
}

#[test]
fn em_scores_a_refused_value_and_learns_around_it() {
    // Maximise the bowl, (x − 1)² + (y + 2)², with x in [−0.5, 1.5]: x ≤ 0 is refused (a pulse
    // period), so exploring below 0 fails rollouts.
    let dir = scratch("opt-em-wall");
    let extra = [
        "--param",
        "x=-0.5:1.5",
        "--param",
        "y=-1:1",
        "--maximize",
        "f.y",
        "--iterations",
        "30",
        "--sigma",
        "0.2",
    ];
    let o = em(
        "tests/fixtures/optimize/bowl_with_a_wall.yaml",
        &dir,
        "2",
        &extra,
    );
    assert!(o.status.success(), "{}", text(&o));
    failed_only_behind_the_wall(&dir, &o);
    let theta = std::fs::read_to_string(dir.join("theta.yaml")).unwrap();
    let get = |k: &str| -> f64 {
        theta
            .lines()
            .find_map(|l| l.strip_prefix(&format!("{k}: ")))
            .unwrap()
            .parse()
            .unwrap()
    };
    // θ is a return-weighted mean of scored points only, so it never crosses the wall; y (the
    // larger term) goes to the top of its range.
    assert!(get("x") > 0.0, "{theta}");
    assert!(get("y") > 0.8, "{theta}");
}

#[test]
fn bad_em_options_are_refused_before_any_rollout() {
    let dir = scratch("opt-em-bad");
    let base = ["--param", "x=0.1:1"];
    for (extra, says) in [
        (vec!["--minimize", "f.y"], "use --maximize"),
        (
            vec!["--maximize", "f.y", "--sigma", "0"],
            "--sigma must be in (0, 1]",
        ),
        (
            vec!["--maximize", "f.y", "--sigma", "2"],
            "--sigma must be in (0, 1]",
        ),
        (vec!["--maximize", "f.y", "--best", "0"], "--best must be"),
        (
            vec!["--maximize", "f.y", "--rollouts-per-iteration", "0"],
            "--rollouts-per-iteration must be",
        ),
        (
            vec!["--maximize", "f.y", "--sigma-decay", "1.5"],
            "--sigma-decay must be",
        ),
        (vec!["--maximize", "f.y", "--tol=-1"], "--tol must be"),
    ] {
        let mut a: Vec<&str> = base.to_vec();
        a.extend(extra);
        let o = em("tests/fixtures/optimize/bowl.yaml", &dir, "1", &a);
        refused(&o, says);
    }
    // An option of the other method is refused, not ignored.
    let o = em(
        "tests/fixtures/optimize/bowl.yaml",
        &dir,
        "1",
        &[
            "--param",
            "x=0.1:1",
            "--maximize",
            "f.y",
            "--particles",
            "5",
        ],
    );
    refused(
        &o,
        "--particles is an option of --method pso, not of --method em",
    );
    let o = spinet(&[
        "optimize",
        "tests/fixtures/optimize/bowl.yaml",
        "--param",
        "x=0:1",
        "--minimize",
        "f.y",
        "--best",
        "3",
        "--out",
        dir.to_str().unwrap(),
    ]);
    refused(
        &o,
        "--best is an option of --method em, not of --method pso",
    );
    assert!(!dir.join("rollouts.csv").exists());
}

/// The seed's PI²-WG set-up on the quadruped: the Bezier coefficients of both bipeds'
/// controllers, Σ_d = (2, 3, 1, 5)·ρ per joint, each biped's noise projected on its own phase.
fn pi2_quadruped(out: &std::path::Path, jobs: &str, extra: &[&str]) -> std::process::Output {
    let mut a: Vec<String> = ["optimize", "networks/quadruped.yaml", "--method", "pi2"]
        .map(String::from)
        .to_vec();
    for v in ["vc1", "vc2"] {
        for (b, f) in [(1, 2), (2, 3), (3, 1), (4, 5)] {
            a.push("--param".into());
            a.push(format!("{v}.b{b}.coefficients[*]"));
            a.push("--noise".into());
            a.push(format!("{v}.b{b}={f}"));
        }
        a.push("--phase".into());
        a.push(format!("{v}.={v}.phase.s"));
    }
    for x in [
        "--minimize",
        "robot.falls",
        "--cost-rate",
        "cost.y",
        "--rho",
        "1e-3",
        "--jobs",
        jobs,
        "--out",
        out.to_str().unwrap(),
    ] {
        a.push(x.into());
    }
    a.extend(extra.iter().map(|s| s.to_string()));
    spinet(&a.iter().map(String::as_str).collect::<Vec<_>>())
}

#[test]
fn pi2_improves_the_quadrupeds_gait_the_same_on_any_number_of_threads() {
    // Pushed back by 10 N the seed's flat-ground gait falls within 10 s and tracks 0.6 m/s
    // badly; a few PI² updates lower the cost of θ itself (the noise-free rollout 0).
    let dir = scratch("opt-pi2");
    let run = [
        "--set",
        "push=-10 N",
        "--duration",
        "3s",
        "--iterations",
        "4",
    ];
    let run = [&run[..], &["--rollouts-per-iteration", "6"]].concat();
    let (one, two) = (dir.join("one"), dir.join("two"));
    let o = pi2_quadruped(&two, "2", &run);
    assert!(o.status.success(), "{}", text(&o));
    let o = pi2_quadruped(&one, "1", &run);
    assert!(o.status.success(), "{}", text(&o));
    let log = std::fs::read_to_string(one.join("rollouts.csv")).unwrap();
    assert_eq!(
        log,
        std::fs::read_to_string(two.join("rollouts.csv")).unwrap()
    );
    assert_eq!(log.lines().count(), 1 + 4 * 7);
    // The header names every coefficient: 2 bipeds × 4 joints × 7.
    assert_eq!(
        log.lines().next().unwrap().matches("coefficients[").count(),
        56
    );
    let theta_cost: Vec<f64> = log
        .lines()
        .skip(1)
        .filter(|l| l.split(',').nth(1) == Some("0"))
        .map(|l| l.rsplit(',').nth(1).unwrap().parse().unwrap())
        .collect();
    assert_eq!(theta_cost.len(), 4);
    assert!(
        theta_cost[3] < 0.5 * theta_cost[0],
        "cost of θ by update: {theta_cost:?}"
    );
    let theta = std::fs::read_to_string(one.join("theta.yaml")).unwrap();
    assert!(theta.contains("vc2.b4.coefficients[6]: "), "{theta}");
    assert!(one.join("convergence.png").is_file());
}

#[test]
fn bad_pi2_options_are_refused_before_any_rollout() {
    let dir = scratch("opt-pi2-bad");
    let out = dir.to_str().unwrap();
    let quad = |extra: &[&str]| {
        let mut a = vec![
            "optimize",
            "networks/quadruped.yaml",
            "--method",
            "pi2",
            "--out",
            out,
        ];
        a.extend(extra);
        spinet(&a)
    };
    for (extra, says) in [
        (
            vec![
                "--param",
                "vc1.b1.coefficients[*]",
                "--maximize",
                "robot.speed",
            ],
            "--method pi2 minimises a cost",
        ),
        (
            vec!["--param", "push=-1 N:1 N", "--minimize", "robot.falls"],
            "--method pi2 starts from the network's value and has no range",
        ),
        (
            vec!["--param", "push", "--minimize", "robot.falls"],
            "NAME must be a module's parameter",
        ),
        (
            vec![
                "--param",
                "vc1.b9.coefficients[*]",
                "--minimize",
                "robot.falls",
            ],
            "no module `vc1.b9`; did you mean `vc1.b1`",
        ),
        (
            vec![
                "--param",
                "vc1.b1.coefficients",
                "--minimize",
                "robot.falls",
            ],
            "is a list of 7 values",
        ),
        (
            vec![
                "--param",
                "vc1.b1.coefficients[7]",
                "--minimize",
                "robot.falls",
            ],
            "is a list of 7 values",
        ),
        (
            vec!["--param", "vc1.fb.kp[*]", "--minimize", "robot.falls"],
            "is a single value, not a list",
        ),
        (
            vec![
                "--param",
                "vc1.fb.compensate_friction",
                "--minimize",
                "robot.falls",
            ],
            "not a number PI² can vary",
        ),
        (
            vec![
                "--param",
                "vc1.b1.coefficients[0]",
                "--phase",
                "vc1.=vc1.phase.s",
                "--minimize",
                "robot.falls",
            ],
            "must be a --param, in order",
        ),
        (
            vec![
                "--param",
                "vc1.fb.kp",
                "--cost-rate",
                "cost.z",
                "--minimize",
                "robot.falls",
            ],
            "`cost.z` is not a signal of `quadruped`; did you mean `cost.y`",
        ),
        (
            vec![
                "--param",
                "vc1.fb.kp",
                "--minimize",
                "robot.falls",
                "--noise",
                "vc1=0",
            ],
            "the factor must be a positive number",
        ),
        (
            vec![
                "--param",
                "vc1.fb.kp",
                "--minimize",
                "robot.falls",
                "--rho",
                "0",
            ],
            "--rho must be a positive number",
        ),
        (
            vec![
                "--param",
                "vc1.fb.kp",
                "--minimize",
                "robot.falls",
                "--noise",
                "vc9.b1=2",
            ],
            "--noise vc9.b1=…: no --param starts with `vc9.b1`",
        ),
        (
            vec![
                "--param",
                "vc1.fb.kp",
                "--minimize",
                "robot.falls",
                "--sigma",
                "0.1",
            ],
            "--sigma is an option of --method em, not of --method pi2",
        ),
    ] {
        let o = quad(&extra);
        refused(&o, says);
    }
    // PSO and EM still need their ranges.
    let o = spinet(&[
        "optimize",
        "tests/fixtures/optimize/bowl.yaml",
        "--param",
        "x",
        "--minimize",
        "f.y",
        "--out",
        out,
    ]);
    refused(&o, "write NAME=LO:HI");
    assert!(!dir.join("rollouts.csv").exists());
}

#[test]
fn resume_continues_a_log_to_what_one_run_writes() {
    let dir = scratch("opt-resume");
    let file = "tests/fixtures/optimize/bowl.yaml";
    let pso =
        |out: &std::path::Path, iterations: &str, seed: &str, particles: &str, extra: &[&str]| {
            let mut a = vec![
                "optimize",
                file,
                "--param",
                "x=-5:6",
                "--param",
                "y=-5:5",
                "--minimize",
                "f.y",
                "--particles",
                particles,
                "--seed",
                seed,
                "--jobs",
                "2",
                "--iterations",
                iterations,
                "--out",
                out.to_str().unwrap(),
            ];
            a.extend(extra);
            spinet(&a)
        };
    let (whole, parts) = (dir.join("whole"), dir.join("parts"));
    assert!(pso(&whole, "8", "3", "6", &[]).status.success());
    assert!(pso(&parts, "3", "3", "6", &[]).status.success());
    let o = pso(&parts, "8", "3", "6", &["--resume"]);
    assert!(o.status.success(), "{}", text(&o));
    assert!(
        text(&o).contains("resumed after 3 iterations (18 rollouts)"),
        "{}",
        text(&o)
    );
    let read = |d: &std::path::Path, f: &str| std::fs::read_to_string(d.join(f)).unwrap();
    assert_eq!(read(&whole, "rollouts.csv"), read(&parts, "rollouts.csv"));
    assert_eq!(read(&whole, "best.yaml"), read(&parts, "best.yaml"));
    // Other options or another seed do not continue this log.
    let o = pso(&parts, "9", "4", "6", &["--resume"]);
    refused(&o, "does not follow from these options");
    let o = pso(&parts, "9", "3", "5", &["--resume"]);
    assert!(text(&o).contains("has 6 rollouts, not 5"), "{}", text(&o));
    // Nor does another objective or constraint: the log's values would mean two things.
    let o = pso(
        &parts,
        "9",
        "3",
        "6",
        &["--resume", "--constraint", "f.y<=3"],
    );
    refused(
        &o,
        "was scored by `--minimize f.y`, not by `--minimize f.y --constraint f.y<=3`",
    );
    assert_eq!(read(&whole, "rollouts.csv"), read(&parts, "rollouts.csv"));
    // EM's state (θ, σ, the pool of the K best) is rebuilt from the log the same way.
    let (whole, parts) = (dir.join("em-whole"), dir.join("em-parts"));
    let e = |out: &std::path::Path, iterations: &str, resume: bool| {
        let mut a = vec![
            "--param",
            "policy.w0=-2:2",
            "--param",
            "policy.w1=-2:2",
            "--maximize",
            "reward.a",
            "--iterations",
            iterations,
        ];
        if resume {
            a.push("--resume");
        }
        em("tests/fixtures/optimize/rbf_fit.yaml", out, "2", &a)
    };
    assert!(e(&whole, "6", false).status.success());
    assert!(e(&parts, "2", false).status.success());
    let o = e(&parts, "6", true);
    assert!(o.status.success(), "{}", text(&o));
    assert_eq!(read(&whole, "rollouts.csv"), read(&parts, "rollouts.csv"));
    assert_eq!(read(&whole, "theta.yaml"), read(&parts, "theta.yaml"));
}

#[test]
fn a_fall_of_either_quadruped_body_fails_the_rollout() {
    // rabbit_quad has no `fallen`, but one flag per biped (`b1_fallen`, `b2_fallen`).
    let dir = scratch("opt-quad-fall");
    let o = spinet(&[
        "optimize",
        "networks/quadruped.yaml",
        "--param",
        "push=-61 N:-60 N",
        "--minimize",
        "robot.falls",
        "--particles",
        "1",
        "--iterations",
        "1",
        "--duration",
        "3s",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    let log = std::fs::read_to_string(dir.join("rollouts.csv")).unwrap();
    assert!(log.contains(",failed: fell at "), "{log}");
}

/// `spinet run networks/quadruped.yaml ARGS --duration 12s`: (falls, b1_steps, printout).
fn quadruped_run(args: &[&str]) -> (f64, f64, String) {
    let mut a = vec![
        "run",
        "networks/quadruped.yaml",
        "--duration",
        "12s",
        "--no-plot",
    ];
    a.extend_from_slice(args);
    let o = spinet(&a);
    let out = text(&o);
    assert!(o.status.success(), "{out}");
    let report = super::plant_report(&out);
    let figure = |name: &str| -> f64 {
        let found = report.iter().find(|(n, _)| n == name);
        found.unwrap_or_else(|| panic!("no {name} in {out}")).1
    };
    (figure("falls"), figure("b1_steps"), out.clone())
}

#[test]
fn the_gaits_learned_for_the_seeds_scenarios_walk_where_the_flat_gait_falls() {
    // docs/rabbit/*_theta.yaml: PI²-WG's θ for the seed's −60 N (E1) and +80 N (E2) scenarios
    // on flat ground, μ 0.75, with a torso lean (docs/rabbit.md "A lean and a told push"), and
    // for −15°, μ 0.6, E3 (learned with the seed's three gait features, "The seed's gait
    // features") and +15°, μ 0.75, E3 (scripts/quadruped_pi2.sh). Measured over 80 s: −60 N
    // 177 steps, 0.503 m/s; +80 N 185 steps, 0.857 m/s; −15° 122 steps, 0.848 m/s; +15° 158
    // steps, 0.421 m/s; no fall. The flat gait with the same settings falls within 2 s.
    for (sets, error, theta, least) in [
        (
            &["push=-60 N", "lean=0.8 rad"][..],
            "E1",
            "docs/rabbit/push-60_theta.yaml",
            20.0, // measured: 24 in 12 s
        ),
        (
            &["push=80 N", "lean=-0.8 rad"][..],
            "E2",
            "docs/rabbit/push+80_theta.yaml",
            20.0, // measured: 27
        ),
        (
            &["slope=-15 deg", "friction=0.6", "lean=-0.2 rad"][..],
            "E3",
            "docs/rabbit/slope-15_theta.yaml",
            15.0, // measured: 18 (the front biped's long, rocking steps; the rear's 31)
        ),
        (
            &["slope=15 deg"][..],
            "E3",
            "docs/rabbit/slope+15_theta.yaml",
            20.0, // measured: 25
        ),
    ] {
        let error = format!("scripts/quadruped_pi2/{error}.yaml");
        let mut flat: Vec<&str> = sets.iter().flat_map(|s| ["--set", s]).collect();
        flat.extend(["--set-file", &error]);
        let (falls, steps, out) = quadruped_run(&[&flat[..], &["--set-file", theta]].concat());
        assert_eq!(falls, 0.0, "{theta}: {out}");
        assert!(steps >= least, "{theta}: {out}");
        let (falls, _, out) = quadruped_run(&flat);
        assert_eq!(falls, 1.0, "{theta}, the flat gait: {out}");
    }
}

#[test]
fn a_weighted_objective_and_a_constraint_move_the_optimum() {
    let dir = scratch("opt-terms");
    let run = |out: &str, extra: &[&str]| {
        let out = dir.join(out);
        let mut a = vec![
            "optimize",
            "tests/fixtures/optimize/bowl.yaml",
            "--param",
            "x=-5:6",
            "--param",
            "y=-5:5",
            "--particles",
            "10",
            "--iterations",
            "40",
            "--seed",
            "3",
            "--out",
            out.to_str().unwrap(),
        ];
        a.extend(extra);
        let o = spinet(&a);
        let best = std::fs::read_to_string(out.join("best.yaml")).unwrap_or_default();
        let x = best
            .lines()
            .find_map(|l| l.strip_prefix("x: "))
            .map_or(f64::NAN, |v| v.trim().parse().unwrap());
        (o, x)
    };
    // f − 2(x − 1) = (x − 1)² − 2(x − 1) + (y + 2)² is lowest at x = 2.
    let (o, x) = run("sum", &["--minimize", "f.y - 2*dx.y"]);
    assert!(o.status.success(), "{}", text(&o));
    assert!((x - 2.0).abs() < 0.02, "x = {x}");
    // f with x − 1 ≥ 0.5: the bowl's lowest point on the boundary, x = 1.5.
    let (o, x) = run("cons", &["--minimize", "f.y", "--constraint", "dx.y>=0.5"]);
    assert!(o.status.success(), "{}", text(&o));
    assert!((x - 1.5).abs() < 0.02, "x = {x}");
    let log = std::fs::read_to_string(dir.join("cons/rollouts.csv")).unwrap();
    assert!(
        log.contains("failed: constraint dx.y>=0.5 broken: "),
        "{log}"
    );
    for (extra, says) in [
        (vec!["--minimize", "f.y + 2*"], "has `2*` as a term"),
        (vec!["--minimize", "f.y + q*dx.y"], "has `q` as a weight"),
        (
            vec!["--minimize", "f.y + 2*dz.y"],
            "the objective `dz.y` is neither a report figure nor a signal",
        ),
        (
            vec!["--minimize", "f.y", "--constraint", "dx.y<0.5"],
            "is not NAME<=VALUE or NAME>=VALUE",
        ),
        (
            vec!["--minimize", "f.y", "--constraint", "dx.y<=1 m"],
            "`1 m` is not a number (SI)",
        ),
        (
            vec!["--minimize", "f.y", "--constraint", "fz.y<=1"],
            "the constraint's `fz.y` is neither",
        ),
    ] {
        let (o, _) = run("bad", &extra);
        refused(&o, says);
    }
}

/// The best objective a clock_bowl run printed (`min f.y = …`), NaN if none.
fn best_f(o: &std::process::Output) -> f64 {
    text(o)
        .split("min f.y = ")
        .nth(1)
        .and_then(|s| s.split_whitespace().next())
        .and_then(|v| v.parse().ok())
        .unwrap_or(f64::NAN)
}

/// PSO on clock_bowl.yaml (f = (x − 1)² + simulated time) into `dir`, with `extra` options.
fn clock_bowl(dir: &std::path::Path, extra: &[&str]) -> std::process::Output {
    let mut a = vec![
        "optimize",
        "tests/fixtures/optimize/clock_bowl.yaml",
        "--param",
        "x=-5:6",
        "--minimize",
        "f.y",
        "--particles",
        "10",
        "--seed",
        "3",
        "--jobs",
        "2",
        "--out",
        dir.to_str().unwrap(),
    ];
    a.extend_from_slice(extra);
    spinet(&a)
}

#[test]
fn from_starts_every_rollout_in_the_warm_ups_state_with_its_own_parameters() {
    let run = |dir: &std::path::Path, from: &[&str]| {
        let mut a = vec!["--iterations", "30"];
        a.extend_from_slice(from);
        let o = clock_bowl(dir, &a);
        assert!(o.status.success(), "{}", text(&o));
        let best = best_f(&o);
        let best_yaml = std::fs::read_to_string(dir.join("best.yaml")).unwrap();
        let x: f64 = best_yaml
            .lines()
            .find_map(|l| l.strip_prefix("x:"))
            .and_then(|v| v.trim().parse().ok())
            .unwrap_or(f64::NAN);
        (best, x)
    };
    let (fresh, x0) = run(&scratch("opt-from-0"), &[]);
    let dir = scratch("opt-from");
    let (from, x1) = run(&dir, &["--from", "0.5 s"]);
    // The clock τ goes on from 0.5 s: 0.1 → 0.6; the optimum x = 1 is found from the snapshot
    // too, so each rollout's own x (a bindable parameter) replaced the warm-up's x = 0.
    assert!((fresh - 0.1).abs() < 0.01, "{fresh}");
    assert!((from - 0.6).abs() < 0.01, "{from}");
    assert!(
        (x0 - 1.0).abs() < 0.05 && (x1 - 1.0).abs() < 0.05,
        "{x0} {x1}"
    );
    // --resume must continue with the same start.
    refused(
        &clock_bowl(&dir, &["--iterations", "31", "--resume"]),
        "--from 0.5 s",
    );
}

#[test]
fn at_changes_the_warm_up_and_the_rollouts_run_with_the_change_in_force() {
    // The clock integrates `one`: 1 until 0.25 s, then 3. The warm-up ends at 0.25 + 0.75 =
    // 1.0, and each 100 ms rollout adds 0.3 (the change stays in force), so the best f is
    // 1.3 at x = 1.
    let dir = scratch("opt-at");
    let o = clock_bowl(
        &dir,
        &[
            "--iterations",
            "30",
            "--from",
            "0.5 s",
            "--at",
            "0.25 s:one.value=3",
        ],
    );
    assert!(o.status.success(), "{}", text(&o));
    let best = best_f(&o);
    assert!((best - 1.3).abs() < 0.01, "{best}");
    // --resume must continue with the same changes.
    refused(
        &clock_bowl(&dir, &["--iterations", "31", "--resume", "--from", "0.5 s"]),
        "--at '0.25 s:one.value=3'",
    );
    // The changes belong to the warm-up: at or after --from, or without it, they are refused.
    refused(
        &clock_bowl(
            &scratch("opt-at-late"),
            &["--from", "0.5 s", "--at", "0.5 s:one.value=3"],
        ),
        "--at 0.5 s is not before --from 0.5 s",
    );
    refused(
        &clock_bowl(&scratch("opt-at-alone"), &["--at", "0.25 s:one.value=3"]),
        "--at changes parameters during the --from warm-up: give --from TIME too",
    );
}

#[test]
fn em_with_score_falls_scores_a_fall_by_what_it_earned() {
    // Pushed back by 60 N the quadruped's flat gait falls at 1 s. Without --score-falls every
    // rollout fails ("fell at"); with it each ends at the fall and is scored by the objective
    // there: biped 1's fall count, which the plant has just raised to 1.
    let run = |dir: &std::path::Path, extra: &[&str]| {
        let mut args = vec![
            "--param",
            "push=-61 N:-60 N",
            "--maximize",
            "robot.b1_falls",
            "--iterations",
            "1",
            "--rollouts-per-iteration",
            "1",
            "--duration",
            "3s",
        ];
        args.extend_from_slice(extra);
        let o = em("networks/quadruped.yaml", dir, "1", &args);
        let log = std::fs::read_to_string(dir.join("rollouts.csv")).unwrap_or_default();
        (o, log)
    };
    let (o, log) = run(&scratch("opt-em-falls-fail"), &[]);
    assert!(log.contains(",failed: fell at "), "{log}{}", text(&o));
    let (o, log) = run(&scratch("opt-em-falls-scored"), &["--score-falls"]);
    assert!(o.status.success(), "{}", text(&o));
    assert_eq!(log.lines().count(), 3, "{log}");
    for line in log.lines().skip(1) {
        assert!(line.ends_with(",1.0,ok"), "{log}");
    }
}
