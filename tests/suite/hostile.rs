//! Hostile input: never a panic (exit 101), never a hang, always a located message.

use super::{registry, root, scratch};
use spinet_engine::{compile_file, Options};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Run `spinet check FILE` with a time limit; returns (exit code, stderr).
fn check(file: &std::path::Path) -> (i32, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_spinet"))
        .arg("check")
        .arg(file)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let start = Instant::now();
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            let mut err = String::new();
            std::io::Read::read_to_string(child.stderr.as_mut().unwrap(), &mut err).unwrap();
            return (status.code().unwrap_or(-1), err);
        }
        if start.elapsed() > Duration::from_secs(60) {
            let _ = child.kill();
            panic!("spinet check {} hung", file.display());
        }
        std::thread::sleep(Duration::from_millis(10));
    }
}

fn write(name: &str, bytes: &[u8]) -> std::path::PathBuf {
    let p = scratch("hostile").join(name);
    std::fs::write(&p, bytes).unwrap();
    p
}

#[test]
fn binary_garbage_is_rejected() {
    // A fixed linear congruential sequence: the same garbage on every run.
    let mut x: u32 = 12345;
    let bytes: Vec<u8> = (0..4096)
        .map(|_| {
            x = x.wrapping_mul(1_103_515_245).wrapping_add(12345);
            (x >> 16) as u8
        })
        .collect();
    let (code, err) = check(&write("garbage.yaml", &bytes));
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("not UTF-8") || err.contains("binary"), "{err}");
    assert!(err.contains("garbage.yaml:"), "{err}");
}

#[test]
fn non_utf8_is_located() {
    let (code, err) = check(&write(
        "latin1.yaml",
        b"spinet: 1\nname: caf\xe9\nrate: 1 kHz\n",
    ));
    assert_eq!(code, 1);
    assert!(err.contains("not UTF-8 text (invalid byte 0xe9)"), "{err}");
    assert!(err.contains("latin1.yaml:2:10"), "{err}");
}

#[test]
fn nul_bytes_are_rejected() {
    let (code, err) = check(&write("nul.yaml", b"spinet: 1\nname: a\0b\n"));
    assert_eq!(code, 1);
    assert!(
        err.contains("NUL byte") && err.contains("nul.yaml:2:8"),
        "{err}"
    );
}

#[test]
fn deep_nesting_is_rejected_without_overflow() {
    // Nested groups: the depth limit. Nested lists: a type error on the way down.
    for (name, open, close) in [
        ("deep_flow.yaml", "{modules: ", "}"),
        ("deep_seq.yaml", "[", "]"),
    ] {
        let mut text = String::from("spinet: 1\nname: deep\nrate: 1 kHz\nmodules:\n  a: ");
        text.push_str(&open.repeat(20_000));
        text.push_str(&close.repeat(20_000));
        text.push('\n');
        let (code, err) = check(&write(name, text.as_bytes()));
        assert_eq!(code, 1, "{name}: {err}");
        assert!(
            err.contains(&format!("{name}:5:")),
            "{name}: located: {err}"
        );
    }
}

#[test]
fn deep_block_nesting_of_groups_is_rejected() {
    let mut text = String::from("spinet: 1\nname: deep\nrate: 1 kHz\n");
    for d in 0..20_000 {
        text.push_str(&" ".repeat(d % 200));
        text.push_str("modules:\n");
    }
    let (code, _) = check(&write("deep_block.yaml", text.as_bytes()));
    assert_eq!(code, 1);
}

#[test]
fn two_hundred_thousand_modules_compile() {
    let mut text = String::from("spinet: 1\nname: big\nrate: 1 kHz\nmodules:\n");
    for i in 0..200_000 {
        text.push_str(&format!(
            "  m{i}: {{ kind: constant, params: {{ value: {i} }} }}\n"
        ));
    }
    let file = write("big.yaml", text.as_bytes());
    let start = Instant::now();
    let c = compile_file(&file, &registry(), &Options::default());
    let p = c.result.unwrap_or_else(|_| panic!("big network failed"));
    assert_eq!(p.modules.len(), 200_000);
    // Far from any hang; the compile benchmark measures the real speed.
    assert!(start.elapsed() < Duration::from_secs(120));
}

#[test]
fn two_hundred_thousand_modules_with_errors_report_them_all() {
    let mut text = String::from("spinet: 1\nname: big\nrate: 1 kHz\nmodules:\n");
    for i in 0..200_000 {
        text.push_str(&format!("  m{i}: {{ kind: gian }}\n"));
    }
    let file = write("big_bad.yaml", text.as_bytes());
    let c = compile_file(&file, &registry(), &Options::default());
    let r = c.render();
    assert!(
        r.ends_with("200000 errors\n"),
        "{}",
        &r[r.len().saturating_sub(200)..]
    );
    assert!(
        r.contains("big_bad.yaml:200004:"),
        "the last one is located"
    );
}

#[test]
fn missing_file_and_directory_are_io_errors() {
    let (code, err) = check(&root().join("tests/fixtures/no_such_file.yaml"));
    assert_eq!(code, 2);
    assert!(err.contains("no such file"), "{err}");
    let (code, err) = check(&root().join("tests/fixtures"));
    assert_eq!(code, 2);
    assert!(err.contains("is a directory"), "{err}");
}

#[test]
fn truncated_files_never_panic() {
    // A valid file cut at every 7th byte: each cut compiles or fails with diagnostics.
    let valid = std::fs::read(root().join("networks/examples/engine.yaml")).unwrap();
    let dir = scratch("mutations");
    std::fs::create_dir_all(dir.join("../lib")).ok();
    for cut in (0..valid.len()).step_by(7) {
        let p = dir.join("cut.yaml");
        std::fs::write(&p, &valid[..cut]).unwrap();
        let c = compile_file(&p, &registry(), &Options::default());
        let _ = c.render();
    }
}

/// Run spinet with arguments, killed after `limit`; (exit code, stderr, peak RSS in kB).
fn spinet_limited(args: &[&str], limit: Duration) -> (Option<i32>, String, u64) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_spinet"))
        .args(args)
        .current_dir(root())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // Read stderr as it comes: a child blocked on a full pipe would look like a hang.
    let mut stderr = child.stderr.take().unwrap();
    let reader = std::thread::spawn(move || {
        let mut err = String::new();
        let _ = std::io::Read::read_to_string(&mut stderr, &mut err);
        err
    });
    let start = Instant::now();
    let mut peak = 0;
    let code = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s.code();
        }
        let status =
            std::fs::read_to_string(format!("/proc/{}/status", child.id())).unwrap_or_default();
        if let Some(kb) = status
            .lines()
            .find(|l| l.starts_with("VmHWM:"))
            .and_then(|l| l.split_whitespace().nth(1))
            .and_then(|v| v.parse::<u64>().ok())
        {
            peak = peak.max(kb);
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            break None;
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    (code, reader.join().unwrap(), peak)
}

#[test]
fn devices_and_fifos_are_refused_without_reading_them() {
    let dir = scratch("devices");
    let fifo = dir.join("fifo.yaml");
    let _ = std::fs::remove_file(&fifo);
    assert!(Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .unwrap()
        .success());
    let zero = dir.join("zero.yaml");
    let _ = std::fs::remove_file(&zero);
    std::os::unix::fs::symlink("/dev/zero", &zero).unwrap();
    for f in [&fifo, &zero] {
        let (code, err, _) =
            spinet_limited(&["check", f.to_str().unwrap()], Duration::from_secs(10));
        assert_eq!(code, Some(2), "{}: {err}", f.display());
        assert!(err.contains("not a regular file"), "{err}");
    }
    // Included, they are located errors of the including file.
    let net = dir.join("net.yaml");
    std::fs::write(
        &net,
        "spinet: 1\nname: t\nrate: 1 kHz\ninclude: [fifo.yaml, zero.yaml]\n",
    )
    .unwrap();
    let (code, err, _) = spinet_limited(&["check", net.to_str().unwrap()], Duration::from_secs(10));
    assert_eq!(code, Some(1), "{err}");
    assert_eq!(err.matches("is not a regular file").count(), 2, "{err}");
    assert!(err.contains("net.yaml:4:"), "{err}");
}

#[test]
fn a_million_character_name_is_reported_at_once() {
    let name = "k".repeat(1_000_000);
    let text = format!("spinet: 1\nname: t\nrate: 1 kHz\nmodules:\n  a: {{ kind: {name} }}\n");
    let p = write("long_name.yaml", text.as_bytes());
    let start = Instant::now();
    let (code, err, _) = spinet_limited(&["check", p.to_str().unwrap()], Duration::from_secs(20));
    assert_eq!(code, Some(1), "{}", &err[..err.len().min(300)]);
    assert!(
        err.contains("unknown kind"),
        "{}",
        &err[..err.len().min(300)]
    );
    assert!(
        err.len() < 4000,
        "the message quotes the whole name: {} bytes",
        err.len()
    );
    assert!(
        start.elapsed() < Duration::from_secs(10),
        "{:?}",
        start.elapsed()
    );
}

#[test]
fn deep_flow_nesting_is_refused_before_parsing() {
    let mut text = String::from("spinet: 1\nname: deep\nrate: 1 kHz\nparams:\n  a: ");
    text.push_str(&"{a: ".repeat(100_000));
    text.push_str(&"}".repeat(100_000));
    let p = write("flow_200k.yaml", text.as_bytes());
    let start = Instant::now();
    let (code, err, _) = spinet_limited(&["check", p.to_str().unwrap()], Duration::from_secs(20));
    assert_eq!(code, Some(1), "{err}");
    assert!(err.contains("more than 64 levels deep"), "{err}");
    assert!(
        start.elapsed() < Duration::from_secs(10),
        "{:?}",
        start.elapsed()
    );
}

#[test]
fn a_long_run_does_not_reserve_its_trace_up_front() {
    // 10^7 s would be 80 GB of trace reserved at once; streamed, it stays small. The run is
    // cut after a few seconds: its memory by then is what matters.
    let out = scratch("long_trace").join("x.csv");
    let (code, err, peak) = spinet_limited(
        &[
            "run",
            "networks/examples/engine.yaml",
            "--duration",
            "1e7 s",
            "--trace",
            out.to_str().unwrap(),
        ],
        Duration::from_secs(4),
    );
    assert_eq!(code, None, "it ran on until killed: {err}");
    assert!(peak > 0 && peak < 200_000, "peak RSS {peak} kB");
    assert!(
        std::fs::metadata(&out).unwrap().len() > 1000,
        "the trace streams"
    );
}

#[test]
fn a_closed_pipe_ends_a_command_quietly() {
    let mut child = Command::new(env!("CARGO_BIN_EXE_spinet"))
        .args([
            "run",
            "networks/examples/engine.yaml",
            "--duration",
            "5 s",
            "--trace",
            "/dev/stdout",
        ])
        .current_dir(root())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = [0u8; 16];
    std::io::Read::read_exact(child.stdout.as_mut().unwrap(), &mut first).unwrap();
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains("panicked"), "{err}");
    assert_ne!(out.status.code(), Some(101), "{err}");
}

#[test]
fn command_line_values_are_checked() {
    let run = |args: &[&str]| spinet_limited(args, Duration::from_secs(20));
    let (code, err, _) = run(&["run", "networks/examples/engine.yaml", "--duration", "5"]);
    assert_eq!(code, Some(2));
    assert!(err.contains("needs a unit"), "{err}");
    let (code, err, _) = run(&[
        "run",
        "networks/examples/engine.yaml",
        "--duration",
        "1 s",
        "--at",
        "3 s:source.amplitude=2",
        "--no-plot",
    ]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("would never happen"), "{err}");
    // Set-files, by --set-file or as `--at T:@FILE`: each mistake its own message.
    for (arg, want) in [
        ("1 s:@", "needs its name"),
        (
            "1 s:@tests/fixtures/set_files/none.yaml",
            "none.yaml: No such file",
        ),
        (
            "1 s:@tests/fixtures/set_files/a_list.yaml",
            "is a YAML map of `PATH: VALUE` lines",
        ),
        (
            "1 s:@tests/fixtures/set_files/nested.yaml",
            "the value of `G_M_h` is a list or a map",
        ),
        (
            "1 s:@tests/fixtures/set_files/empty.yaml",
            "empty.yaml is empty",
        ),
        (
            "1 s: @ tests/fixtures/set_files/empty.yaml",
            "empty.yaml is empty",
        ),
        (
            "1 s:@tests/fixtures/set_files/misspelt.yaml,",
            "an empty item: a comma too many?",
        ),
    ] {
        let (code, err, _) = run(&["run", "networks/examples/engine.yaml", "--at", arg]);
        assert_eq!(code, Some(2), "--at {arg}: {err}");
        assert!(err.contains(want), "--at {arg}: {err}");
    }
    // A change's mistakes, in a run of the network set_file_unknown.yaml.
    let change = |at: &str| {
        run(&[
            "run",
            "tests/fixtures/errors/set_file_unknown.yaml",
            "--no-plot",
            "--duration",
            "0.1 s",
            "--at",
            at,
        ])
    };
    // A misspelt name in a change's set-file: the message says which change set it.
    let (code, err, _) = change("0.05 s:@tests/fixtures/set_files/misspelt.yaml");
    assert_eq!(code, Some(1), "{err}");
    assert!(
        err.contains("--at 0.05 s `gian`: no such parameter"),
        "{err}"
    );
    // …and points at its line in that set-file; an item of the change itself is named.
    assert!(
        err.contains("  --> tests/fixtures/set_files/misspelt.yaml:2:1"),
        "{err}"
    );
    let (code, err, _) = change("0.05 s:c.value=3 kg");
    assert_eq!(code, Some(1), "{err}");
    assert!(
        err.contains("  --> command line (--at 0.05 s c.value)"),
        "{err}"
    );
    let list = "tests/fixtures/set_files/a_list.yaml";
    let (code, err, _) = run(&["check", "networks/examples/engine.yaml", "--set-file", list]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("a_list.yaml: a set-file is a YAML map"),
        "{err}"
    );
    for rate in ["1e-300", "NaN", "inf", "2 s"] {
        let (code, err, _) = run(&["load", "networks/examples/engine.yaml", "--rate", rate]);
        assert_eq!(code, Some(2), "--rate {rate}: {err}");
        assert!(err.contains("--rate"), "{err}");
    }
    for set in [
        "source.amplitude=NaN",
        "source.amplitude=inf",
        "source.amplitude=1e309",
    ] {
        let (code, err, _) = run(&["check", "networks/examples/engine.yaml", "--set", set]);
        assert_eq!(code, Some(1), "--set {set}: {err}");
    }
}
