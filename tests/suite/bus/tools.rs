//! Watching and steering from the bus: `spinet record` of a hosted network and its replay,
//! hot reload of a walking RunBot, `spinet run --serve`.

use super::*;
use std::io::{BufRead, BufReader};

/// Start `spinet record` and wait until it records.
fn recorder(bus: &Bus, args: &[&str]) -> Child {
    let mut c = bus
        .command(env!("CARGO_BIN_EXE_spinet"))
        .arg("record")
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut line = String::new();
    BufReader::new(c.stderr.as_mut().unwrap())
        .read_line(&mut line)
        .unwrap();
    assert!(line.starts_with("recording"), "{line}");
    c
}

#[test]
fn a_lockstep_run_recorded_from_the_bus_replays_bit_for_bit() {
    let bus = Bus::new("record");
    let ctl = bus.load_runbot_controller();
    let rec = bus.root.parent().unwrap().join("ctl.mcap");
    let r = rec.to_str().unwrap();
    // 200 ticks fit the recorder's queue (RECORD_QUEUE, 256 frames), so none can be lost however
    // late a loaded machine schedules it (with 1000, 48 were lost once, and the wait for the
    // 1000th hung); --duration bounds the wait anyway.
    let c = recorder(
        &bus,
        &[
            "runbot_controller",
            "-o",
            r,
            "--ticks",
            "200",
            "--duration",
            "120 s",
        ],
    );
    let o = bus.spinet(&["plant", "networks/runbot.yaml", "--duration", "0.2 s"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let out = c.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    assert!(
        err.contains("recorded 200 ticks, 200 output frames"),
        "{err}"
    );
    let info = bus.ok(&["mcap", "info", r]);
    assert!(info.contains("/spinet/inputs: 200 messages"), "{info}");
    let o = bus.spinet(&["replay", r, ctl.to_str().unwrap()]);
    let t = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success() && t.contains("replayed 200 ticks"),
        "{t}"
    );
}

#[test]
fn a_recording_started_with_reset_replays_from_the_start() {
    let bus = Bus::new("recreset");
    bus.ok(&["load", "networks/runbot.yaml", "--start"]);
    bus.wait_status("runbot", "walking", |s| {
        s["ticks"].as_u64().unwrap_or(0) > 300
    });
    let rec = bus.root.parent().unwrap().join("reset.mcap");
    let r = rec.to_str().unwrap();
    // The readers' queues hold frames from before the reset: the recording must not.
    let c = recorder(
        &bus,
        &[
            "runbot",
            "-o",
            r,
            "--ticks",
            "400",
            "--reset",
            "--duration",
            "120 s",
        ],
    );
    let out = c.wait_with_output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let o = bus.spinet(&["replay", r, "networks/runbot.yaml"]);
    let t = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success() && t.contains("replayed 400 ticks"),
        "{t}{}",
        String::from_utf8_lossy(&o.stderr)
    );
}

#[test]
fn a_reload_swaps_a_walking_runbot_at_a_tick_boundary() {
    let bus = Bus::new("reload");
    bus.ok(&["load", "networks/runbot.yaml", "--start"]);
    bus.wait_status("runbot", "walking", |s| {
        s["ticks"].as_u64().unwrap_or(0) > 500
    });
    let rec = bus.root.parent().unwrap().join("reload.mcap");
    let r = rec.to_str().unwrap();
    let c = recorder(&bus, &["runbot", "-o", r]);
    std::thread::sleep(Duration::from_millis(700));
    // The hip gain: its module starts fresh, the robot and every other module carry over.
    let out = bus.ok(&[
        "reload",
        "runbot",
        "networks/runbot.yaml",
        "--set",
        "G_M_h=3.0",
    ]);
    assert!(
        out.contains("29 modules carried over, 1 started fresh (params.G_M_h)"),
        "{out}"
    );
    // A file that does not compile leaves it running as it was.
    let o = bus.spinet(&[
        "reload",
        "runbot",
        "networks/runbot.yaml",
        "--set",
        "G_M_h=3 deg",
    ]);
    assert_eq!(o.status.code(), Some(1), "{o:?}");
    // A second more of walking, then Ctrl-C ends the recording.
    std::thread::sleep(Duration::from_millis(1000));
    Command::new("kill")
        .args(["-INT", &c.id().to_string()])
        .status()
        .unwrap();
    let o = c.wait_with_output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s = bus.status("runbot");
    assert_eq!(s["reloads"], 1, "{s}");
    assert_eq!(s["state"], "running");
    // In the recording: the gain changes at one tick, the robot's position is continuous
    // across it, and it walks on.
    let csv = bus.root.parent().unwrap().join("reload.csv");
    bus.ok(&["mcap", "export", r, "--csv", csv.to_str().unwrap()]);
    let info = bus.ok(&["mcap", "info", r]);
    assert!(info.contains(r#""kind":"reload""#), "{info}");
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |n: &str| head.iter().position(|h| *h == n).unwrap();
    let (tick, g, x, falls, steps) = (
        col("tick"),
        col("params.G_M_h.value"),
        col("robot.x"),
        col("robot.fallen"),
        col("robot.steps"),
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    let swap = rows.iter().position(|r| r[g] == 3.0).expect("the new gain");
    assert!(swap > 0, "the recording starts before the reload");
    assert_eq!(rows[swap - 1][g], 2.5);
    assert!(rows[swap..].iter().all(|r| r[g] == 3.0));
    // A recorder that falls behind on a loaded machine loses frames (docs/tools.md, `gap`), so
    // the bound grows with the ticks between two rows: 5 mm, and 2 mm (2 m/s) per tick lost.
    for w in rows.windows(2) {
        let lost = w[1][tick] - w[0][tick] - 1.0;
        assert!(
            (w[1][x] - w[0][x]).abs() < 0.005 + 0.002 * lost,
            "the robot jumped: {:?} over {lost} lost ticks",
            (w[0][x], w[1][x])
        );
    }
    let last = rows.last().unwrap();
    assert_eq!(last[falls], 0.0);
    assert!(
        last[steps] > rows[swap][steps] + 1.0,
        "it stopped stepping after the reload"
    );
}

#[test]
fn run_serve_puts_an_embedded_run_on_the_bus() {
    let mut bus = Bus::new("serve");
    // This test's bus gets `run --serve` instead of a daemon.
    bus.terminate();
    let mut serve = bus
        .command(env!("CARGO_BIN_EXE_spinet"))
        .args([
            "run",
            "networks/examples/ib2c.yaml",
            "--serve",
            "--duration",
            "3 s",
        ])
        .stdout(Stdio::null())
        .stderr(bus.log_file())
        .spawn()
        .unwrap();
    let end = Instant::now() + Duration::from_secs(20);
    while !bus.spinet(&["ls"]).status.success() {
        assert!(
            Instant::now() < end,
            "run --serve did not come up:\n{}",
            bus.log()
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    let s = bus.wait_status("ib2c_example", "ticking", |s| {
        s["ticks"].as_u64().unwrap_or(0) > 100
    });
    assert_eq!(s["mode"], "embedded");
    // Steered like a daemon's network: a behavior switched off by its word.
    bus.ok(&["set", "walk.stimulation=disabled"]);
    let tel = TelemetryClient::connect("ib2c_example", Duration::from_secs(5)).unwrap();
    let i = tel.layout().telemetry_index("walk.iota").unwrap();
    let end = Instant::now() + Duration::from_secs(2);
    loop {
        std::thread::sleep(Duration::from_millis(20));
        if tel.latest(|_, v| v[i]) == Some(0.0) {
            break;
        }
        assert!(Instant::now() < end, "walk's activation did not go to 0");
    }
    assert!(serve.wait().unwrap().success());
}
