//! The daemon's life: signals, shutdown, unload and reload with clients attached, many clients, its log, its root.

use super::*;

#[test]
fn daemon_ends_cleanly_on_sigterm_and_a_new_one_starts_on_its_stale_resources() {
    let mut bus = Bus::new("term");
    let a = bus.network("t", &gain_net("net_t"));
    bus.ok(&["load", &a, "--mode", "external", "--start"]);
    let st = bus.terminate();
    assert!(st.success(), "daemon exit {st:?}");
    assert!(NetworkClient::connect("net_t", Duration::from_millis(100)).is_err());
    // A daemon killed outright leaves its services behind; the next one cleans them up.
    bus.start_daemon();
    bus.ok(&["load", &a, "--mode", "external", "--start"]);
    let pid = bus.daemon.as_ref().unwrap().id();
    Command::new("kill")
        .args(["-KILL", &pid.to_string()])
        .status()
        .unwrap();
    bus.daemon.take().unwrap().wait().unwrap();
    // (The dead daemon's node is cleaned by the new daemon or by the first CLI call's node.)
    bus.start_daemon();
    bus.ok(&["load", &a, "--mode", "external", "--start"]);
    bus.wait_status("net_t", "ticking", |s| s["ticks"].as_u64().unwrap() > 10);
}

#[test]
fn a_slow_load_compiles_beside_the_control_loop() {
    let bus = Bus::new("slowload");
    // 200,000 modules: seconds to compile, during which the daemon answers.
    let mut text = String::from("spinet: 1\nname: big\nrate: 1 kHz\nmodules:\n");
    for i in 0..200_000 {
        text.push_str(&format!(
            "  m{i}: {{ kind: constant, params: {{ value: 2 }} }}\n"
        ));
    }
    let big = bus.network("big", &text);
    let loader = bus
        .command(env!("CARGO_BIN_EXE_spinet"))
        .args(["load", &big])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut seen_loading = false;
    let end = Instant::now() + Duration::from_secs(60);
    while Instant::now() < end {
        // What shows the control loop is not blocked is `seen_loading` below: a status
        // answered while the compile is in progress. The time bound only catches a hang; it
        // is wide because a loaded 2-core machine delayed one answer by 6 s.
        let t = Instant::now();
        let d = bus.daemon_status();
        assert!(
            t.elapsed() < Duration::from_secs(20),
            "status took {:?}",
            t.elapsed()
        );
        if d["loading"].as_array().is_some_and(|l| !l.is_empty()) {
            seen_loading = true;
        }
        if d["networks"].as_array().is_some_and(|n| !n.is_empty()) {
            break;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let out = loader.wait_with_output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(seen_loading, "status never saw the load in progress");
    assert!(bus.ok(&["ls"]).contains("big"));
}

#[test]
fn shutdown_answers_then_tears_down_and_attached_clients_are_told() {
    let mut bus = Bus::new("shutdown");
    let a = bus.network("s", &gain_net("net_sd"));
    for round in 0..4 {
        if round > 0 {
            bus.start_daemon();
        }
        bus.ok(&["load", &a, "--mode", "lockstep", "--start"]);
        let c = NetworkClient::connect("net_sd", Duration::from_secs(5)).unwrap();
        c.publish(0, 0.0, |f| f[0] = 1.0).unwrap();
        assert!(c.wait_outputs(Duration::from_secs(2), |_, _| ()).is_some());
        assert!(!c.closed());
        let t = Instant::now();
        let o = bus.spinet(&["shutdown"]);
        assert!(o.status.success(), "round {round}: {o:?}");
        assert!(
            t.elapsed() < Duration::from_secs(5),
            "round {round}: {:?}",
            t.elapsed()
        );
        let st = bus.daemon.as_mut().unwrap().wait().unwrap();
        bus.daemon = None;
        assert!(st.success(), "round {round}: daemon exit {st:?}");
        // The client saw the network go.
        assert_eq!(c.wait_outputs(Duration::from_millis(200), |_, _| ()), None);
        assert!(c.closed(), "round {round}: the client was not told");
    }
    let log = bus.log();
    assert!(!log.contains("Lost chunk"), "{log}");
    assert!(log.contains("shutdown requested"), "{log}");
}

#[test]
fn unload_tells_the_client_and_a_reload_works_while_it_is_still_attached() {
    let bus = Bus::new("reload");
    let a = bus.network("r", &gain_net("net_r"));
    bus.ok(&["load", &a, "--mode", "lockstep", "--start"]);
    let c = NetworkClient::connect("net_r", Duration::from_secs(5)).unwrap();
    c.publish(0, 0.0, |f| f[0] = 1.0).unwrap();
    assert_eq!(
        c.wait_outputs(Duration::from_secs(2), |_, o| o[0]),
        Some(2.0)
    );
    bus.ok(&["unload", "net_r"]);
    assert_eq!(c.wait_outputs(Duration::from_secs(1), |_, _| ()), None);
    assert!(c.closed(), "the client was not told of the unload");
    // The old client still holds the services; the same network loads again onto them and
    // the old client's frames (same layout) drive it.
    bus.ok(&["load", &a, "--mode", "lockstep", "--start"]);
    let s = bus.wait_status("net_r", "the old writer", |s| s["input_publishers"] == 1);
    assert_eq!(s["state"], "running");
    c.publish(0, 0.0, |f| f[0] = 3.0).unwrap();
    assert_eq!(
        c.wait_outputs(Duration::from_secs(2), |_, o| o[0]),
        Some(6.0)
    );
    // Another mode needs other service settings: refused with the reason, while the old
    // client holds them.
    bus.ok(&["unload", "net_r"]);
    let o = bus.spinet(&["load", &a, "--mode", "external"]);
    assert!(!o.status.success());
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(e.contains("still holds it"), "{e}");
    drop(c);
    // Once it is gone (its node cleaned up), any mode loads.
    let end = Instant::now() + Duration::from_secs(10);
    while !bus
        .spinet(&["load", &a, "--mode", "external"])
        .status
        .success()
    {
        assert!(Instant::now() < end, "the services were not freed");
        std::thread::sleep(Duration::from_millis(50));
    }
}

#[test]
fn many_cli_calls_at_once_all_reach_the_daemon() {
    let bus = Bus::new("many");
    let a = bus.network("m", &gain_net("net_m"));
    bus.ok(&["load", &a, "--mode", "external", "--start"]);
    let children: Vec<Child> = (0..40)
        .map(|_| {
            bus.command(env!("CARGO_BIN_EXE_spinet"))
                .args(["status", "--json"])
                .stdout(Stdio::null())
                .stderr(Stdio::piped())
                .spawn()
                .unwrap()
        })
        .collect();
    for c in children {
        let o = c.wait_with_output().unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
}

#[test]
fn the_daemon_logs_what_happens() {
    let bus = Bus::new("log");
    let a = bus.network("l", &gain_net("net_log"));
    bus.ok(&[
        "load", &a, "--mode", "external", "--stale", "50 ms", "--start",
    ]);
    let c = NetworkClient::connect("net_log", Duration::from_secs(5)).unwrap();
    // The daemon looks at its networks every 250 ms, later on a loaded machine: the writer
    // stays until the log says it was seen, and each later line is waited for.
    let wait_log = |want: &str| {
        let end = Instant::now() + Duration::from_secs(20);
        loop {
            let log = bus.log();
            if log.contains(want) {
                return;
            }
            assert!(Instant::now() < end, "no `{want}` in the log:\n{log}");
            std::thread::sleep(Duration::from_millis(20));
        }
    };
    let end = Instant::now() + Duration::from_secs(20);
    for k in 0.. {
        c.publish(k, 0.0, |f| f[0] = 1.0).unwrap();
        std::thread::sleep(Duration::from_millis(2));
        let log = bus.log();
        if k >= 300 && log.contains("net_log: an input writer attached") {
            break;
        }
        assert!(Instant::now() < end, "the writer was never seen:\n{log}");
    }
    c.publish_raw(
        FrameHeader {
            tick: 1_000_000,
            time: 0.0,
            layout: 1,
            input_tick: 0,
        },
        1,
        |f| f[0] = 1.0,
    )
    .unwrap();
    wait_log("input frames rejected");
    drop(c);
    bus.wait_status("net_log", "stale", |s| {
        s["input_publishers"] == 0 && s["safe_mode"] == true
    });
    wait_log("net_log: its input writer left");
    wait_log("net_log: safe mode: inputs stale");
    bus.ok(&["unload", "net_log"]);
    wait_log("net_log: unloading");
    let log = bus.log();
    for want in [
        "loading ",
        "net_log: loaded (external",
        "net_log: an input writer attached",
        "net_log: safe mode off",
        "input frames rejected",
        "net_log: its input writer left",
        "net_log: safe mode: inputs stale",
        "net_log: unloading",
    ] {
        assert!(log.contains(want), "no `{want}` in the log:\n{log}");
    }
    // Every line of the daemon's has a timestamp and a level (iceoryx2's own warnings, e.g.
    // "No config file was loaded", share the file and have neither).
    let line = log.lines().find(|l| l.contains("net_log: loaded")).unwrap();
    assert!(line.starts_with("[20") && line.contains("Z INFO"), "{line}");
}

#[test]
fn a_root_that_others_could_control_is_refused() {
    let bus = Bus::new("rootcheck");
    let open = bus.root.parent().unwrap().join("open_root");
    std::fs::create_dir_all(&open).unwrap();
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(&open, std::fs::Permissions::from_mode(0o777)).unwrap();
    let o = bus
        .command(env!("CARGO_BIN_EXE_spinet"))
        .env(ENV_ROOT, &open)
        .arg("ls")
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(e.contains("writable by every user"), "{e}");
    // A folder of another user (only root can make one here).
    // SAFETY: getuid has no preconditions.
    if unsafe { libc::getuid() } == 0 {
        let theirs = bus.root.parent().unwrap().join("their_root");
        std::fs::create_dir_all(&theirs).unwrap();
        assert!(Command::new("chown")
            .args(["65534", theirs.to_str().unwrap()])
            .status()
            .unwrap()
            .success());
        let o = bus
            .command(env!("CARGO_BIN_EXE_spinet"))
            .env(ENV_ROOT, &theirs)
            .arg("daemon")
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(2));
        let e = String::from_utf8_lossy(&o.stderr);
        assert!(e.contains("belongs to user 65534"), "{e}");
    }
}

#[test]
fn only_sigint_and_sigterm_end_the_daemon() {
    let bus = Bus::new("signals");
    let pid = bus.daemon.as_ref().unwrap().id().to_string();
    for sig in ["-USR1", "-CONT"] {
        assert!(Command::new("kill")
            .args([sig, &pid])
            .status()
            .unwrap()
            .success());
        std::thread::sleep(Duration::from_millis(100));
        assert!(
            bus.spinet(&["ls"]).status.success(),
            "the daemon ended on {sig}"
        );
    }
}
