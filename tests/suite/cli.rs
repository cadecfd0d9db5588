//! The `spinet` command: its subcommands, exit codes and the shipped files.

use super::{root, scratch, shipped_networks, spinet};
use std::path::Path;

fn stdout(o: &std::process::Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &std::process::Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Exit code 2 and a did-you-mean naming `want`.
fn assert_usage_error_suggests(out: &std::process::Output, want: &str) {
    assert_eq!(out.status.code(), Some(2));
    let err = stderr(out);
    assert!(err.contains(&format!("did you mean `{want}`?")), "{err}");
}

#[test]
fn every_shipped_network_checks_and_names_its_schema() {
    let files = shipped_networks();
    assert!(files.len() >= 2);
    let args: Vec<String> = std::iter::once("check".to_string())
        .chain(files.iter().map(|f| f.to_string_lossy().into_owned()))
        .collect();
    let argv: Vec<&str> = args.iter().map(String::as_str).collect();
    let out = spinet(&argv);
    assert!(out.status.success(), "{}", stderr(&out));
    for f in &files {
        let text = std::fs::read_to_string(f).unwrap();
        let first = text.lines().next().unwrap_or("");
        assert!(
            first.starts_with("# yaml-language-server: $schema=")
                && first.ends_with("schemas/network.schema.json"),
            "{}: first line must be the $schema comment",
            f.display()
        );
        let schema = first.split("$schema=").nth(1).unwrap();
        assert!(
            f.parent().unwrap().join(schema).exists(),
            "{}: schema path {schema} is wrong",
            f.display()
        );
    }
}

#[test]
fn control_schema_file_is_fresh() {
    let out = spinet(&["schema", "control"]);
    assert!(out.status.success());
    let committed =
        std::fs::read_to_string(root().join("schemas/control.schema.json")).unwrap_or_default();
    assert!(
        committed == stdout(&out),
        "schemas/control.schema.json is stale: run `cargo run -q -- schema control > schemas/control.schema.json`"
    );
    let v: serde_json::Value = serde_json::from_str(&committed).unwrap();
    // Every command, and the status fields a client reads, are in it.
    let text = v["$defs"]["Request"].to_string();
    for cmd in [
        "load", "unload", "start", "stop", "reset", "set", "status", "ls", "layout", "shutdown",
    ] {
        assert!(
            text.contains(&format!("\"{cmd}\"")),
            "no `{cmd}` command in the schema"
        );
    }
    let status = &v["$defs"]["NetworkStatus"]["properties"];
    for field in [
        "deadline_misses",
        "send_failures",
        "last_input_age",
        "sequence",
        "clamped",
    ] {
        assert!(status[field].is_object(), "no status field `{field}`");
    }
    assert!(v["$defs"]["Layout"]["properties"]["version_str"].is_object());
}

#[test]
fn schema_file_is_fresh() {
    let out = spinet(&["schema"]);
    assert!(out.status.success());
    let committed =
        std::fs::read_to_string(root().join("schemas/network.schema.json")).unwrap_or_default();
    assert!(
        committed == stdout(&out),
        "schemas/network.schema.json is stale: run `cargo run -q -- schema > schemas/network.schema.json`"
    );
    let v: serde_json::Value = serde_json::from_str(&committed).unwrap();
    assert!(v["properties"]["modules"].is_object());
}

/// `spinet run` of the engine example for 1.5 s with `extra` options, its trace written to
/// `file`: the trace's text (the run must succeed).
fn engine_trace(file: &Path, extra: &[&str]) -> String {
    let mut args = vec![
        "run",
        "networks/examples/engine.yaml",
        "--duration",
        "1.5 s",
        "--trace",
        file.to_str().unwrap(),
    ];
    args.extend(extra);
    let out = spinet(&args);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = stdout(&out);
    assert!(text.contains("ran 1500 ticks = 1.5 s simulated"), "{text}");
    std::fs::read_to_string(file).unwrap()
}

#[test]
fn run_writes_a_deterministic_trace() {
    let dir = scratch("run");
    let ta = engine_trace(&dir.join("a.csv"), &["--set", "omega=20"]);
    assert_eq!(ta, engine_trace(&dir.join("b.csv"), &["--set", "omega=20"]));
    assert_eq!(ta.lines().count(), 1501);
    assert!(ta.starts_with("time,source.y,"));
}

#[test]
fn at_takes_a_set_file_as_its_changes() {
    // `--at 'T:@FILE'` makes the set-file's lines the change: the same trace as spelling
    // them out, and different from no change at all.
    let dir = scratch("at_file");
    let set = dir.join("point.yaml");
    std::fs::write(&set, "legs.mirror.k: -2\nlegs.left.drive.k: 2\n").unwrap();
    let at_file = format!("0.5 s:@{}", set.display());
    let trace = |name: &str, at: &[&str]| engine_trace(&dir.join(name), at);
    let by_file = trace("file.csv", &["--at", &at_file]);
    let spelled = trace(
        "spelled.csv",
        &["--at", "0.5 s:legs.mirror.k=-2,legs.left.drive.k=2"],
    );
    assert_eq!(by_file, spelled);
    assert_ne!(by_file, trace("none.csv", &[]));
    // A missing file is a usage error that names it.
    let out = spinet(&[
        "run",
        "networks/examples/engine.yaml",
        "--no-plot",
        "--at",
        "0.5 s:@no/such/point.yaml",
    ]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("no/such/point.yaml"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn run_selects_signals_and_rejects_unknown_ones() {
    let f = scratch("sel").join("s.csv");
    let out = spinet(&[
        "run",
        "networks/examples/engine.yaml",
        "--duration",
        "10 ms",
        "--trace",
        f.to_str().unwrap(),
        "--signals",
        "command.y,source.y",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(std::fs::read_to_string(&f)
        .unwrap()
        .starts_with("time,command.y,source.y\n"));
    let out = spinet(&[
        "run",
        "networks/examples/engine.yaml",
        "--duration",
        "10 ms",
        "--signals",
        "comand.y",
    ]);
    assert_usage_error_suggests(&out, "command.y");
}

#[test]
fn usage_errors_exit_2() {
    assert_eq!(spinet(&[]).status.code(), Some(2));
    assert_eq!(spinet(&["check"]).status.code(), Some(2));
    assert_eq!(spinet(&["frobnicate"]).status.code(), Some(2));
    let out = spinet(&[
        "run",
        "networks/examples/engine.yaml",
        "--duration",
        "3 deg",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("not a duration"), "{}", stderr(&out));
    let out = spinet(&["run", "networks/examples/engine.yaml", "--set", "omega"]);
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn check_with_unknown_set_is_invalid() {
    let out = spinet(&["check", "networks/examples/engine.yaml", "--set", "omgea=3"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        stderr(&out).contains("did you mean `omega`?"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn kinds_lists_and_describes() {
    let out = spinet(&["kinds"]);
    assert!(out.status.success());
    let text = stdout(&out);
    for k in [
        "constant",
        "gain",
        "sum",
        "product",
        "clamp",
        "sigmoid",
        "integrator",
        "unit_delay",
        "sine",
        "step",
        "pulse",
    ] {
        assert!(
            text.lines()
                .any(|l| l.trim_start().starts_with(&format!("{k} "))),
            "{k} missing:\n{text}"
        );
    }
    let out = spinet(&["kinds", "integrator"]);
    let text = stdout(&out);
    assert!(
        text.contains("integrator (math, controller, stateful)"),
        "{text}"
    );
    assert!(text.contains("read in update (no feedthrough)"), "{text}");
    assert!(text.contains("k (number; default 1, bindable)"), "{text}");
    let out = spinet(&["kinds", "integrater"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(stderr(&out).contains("did you mean `integrator`?"));
}

#[test]
fn graph_draws_groups_as_clusters() {
    let out = spinet(&["graph", "networks/examples/engine.yaml"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let dot = stdout(&out);
    assert!(dot.starts_with("digraph \"engine_example\""));
    assert!(dot.contains("subgraph cluster_legs {"));
    assert!(dot.contains("subgraph cluster_legs__left {"));
    assert!(dot.contains("legs__left__position -> legs__left__spring"));
    assert!(
        dot.contains("style=dashed"),
        "the delayed connection is dashed"
    );
    let out = spinet(&[
        "graph",
        "networks/examples/engine.yaml",
        "--format",
        "mermaid",
    ]);
    let m = stdout(&out);
    assert!(m.starts_with("flowchart LR\n"));
    assert!(m.contains("subgraph legs__left[\"left\"]"));
    assert!(m.contains("-.->"), "the delayed connection is dotted");
}

#[test]
fn plot_signals_draws_any_signal_and_rejects_unknown_ones() {
    let dir = scratch("plotsig");
    let d = dir.to_str().unwrap();
    let out = spinet(&[
        "run",
        "networks/examples/engine.yaml",
        "--duration",
        "200 ms",
        "--plot",
        d,
        "--plot-signals",
        "command.y,source.y",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let png = std::fs::read(dir.join("signals.png")).unwrap();
    assert!(
        png.starts_with(b"\x89PNG\r\n\x1a\n") && png.len() > 10_000,
        "a real picture"
    );
    let trace = std::fs::read_to_string(dir.join("trace.csv")).unwrap();
    assert!(trace.lines().next().unwrap().contains("command.y"));
    let out = spinet(&[
        "run",
        "networks/examples/engine.yaml",
        "--duration",
        "10 ms",
        "--plot",
        d,
        "--plot-signals",
        "comand.y",
    ]);
    assert_usage_error_suggests(&out, "command.y");
}

#[test]
fn run_draws_the_figures_a_network_declares_without_a_plant() {
    let dir = scratch("figures");
    let d = dir.to_str().unwrap();
    // `--signals` names one signal; the figure's others must be recorded all the same.
    let out = spinet(&[
        "run",
        "tests/fixtures/figures.yaml",
        "--plot",
        d,
        "--signals",
        "half.y",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let png_path = dir.join("response.png");
    let text = stdout(&out);
    assert!(
        text.contains(&format!("plot: {}\n", png_path.display())),
        "{text}"
    );
    let png = std::fs::read(&png_path).unwrap();
    assert!(
        png.starts_with(b"\x89PNG\r\n\x1a\n") && png.len() > 10_000,
        "a real picture"
    );
    let trace = std::fs::read_to_string(dir.join("trace.csv")).unwrap();
    let header: Vec<&str> = trace.lines().next().unwrap().split(',').collect();
    for s in ["half.y", "source.y", "osc.position.y"] {
        assert!(header.contains(&s), "{s} not traced: {header:?}");
    }
    assert!(trace.lines().count() > 100, "the run was recorded");
}
