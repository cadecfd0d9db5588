//! Frames: what the network does with its inputs — the tick sequence, bursts, limits, stale inputs.

use super::*;
use std::cell::Cell;

#[test]
fn rust_client_drives_a_network_and_stale_inputs_go_safe_then_recover() {
    let bus = Bus::new("stale");
    let a = bus.network("s", &gain_net("net_s"));
    bus.ok(&[
        "load",
        &a,
        "--mode",
        "external",
        "--stale",
        "30 ms",
        "--start",
        "--telemetry",
        "g.y",
    ]);
    let c = NetworkClient::connect("net_s", Duration::from_secs(5)).unwrap();
    let x = c.layout().input("x").unwrap();
    let y = c.layout().output("y").unwrap();
    // Before any frame: safe, and the status says why.
    let s = bus.status("net_s");
    assert_eq!(s["safe_mode"], true);
    assert_eq!(s["reason"], "no input frame yet");
    let tel = TelemetryClient::connect("net_s", Duration::from_secs(5)).unwrap();
    // The inputs as applied, the outputs as sent, safe mode, the bindable parameters, then
    // the asked-for signals and every behavior's meta signals.
    assert_eq!(
        tel.layout().telemetry,
        [
            "interface.x",
            "interface.y",
            "safe_mode",
            "reloads",
            "g.k",
            "b.stimulation",
            "g.y",
            "b.s",
            "b.iota",
            "b.a",
            "b.r"
        ]
    );
    // Frames flowing: y = 2x. A writer counts its ticks on (a frame 0 would start a new
    // session).
    let k = Cell::new(0u64);
    let last_sent = Cell::new(Instant::now());
    let feed = |v: f64, d: Duration| {
        let end = Instant::now() + d;
        feed_until(&c, x, &k, &last_sent, v, || {
            (Instant::now() >= end).then_some(())
        });
    };
    // Reads are made while frames keep flowing: a machine so loaded that this thread stalls
    // past the 30 ms timeout between its last frame and a read would (rightly) read -7.
    let output = |v: f64| {
        let mut last = None;
        feed_until(&c, x, &k, &last_sent, v, || {
            let o = c.try_outputs(|h, o| (h.tick, o[y]))?;
            last = Some(o);
            (o.1 != -7.0).then_some(o)
        })
        .or(last)
    };
    feed(1.5, Duration::from_millis(200));
    // (Not safe: the output is 2x, not the safe -7. The status is checked where its
    // answer cannot come after the 30 ms timeout: see the lockstep and clamp tests.)
    let (mut last_good, got) = output(1.5).expect("output frames");
    assert_eq!(got, 3.0);
    // The first telemetry frame of a live tick shows the input, the output and the gain.
    let t = feed_until(&c, x, &k, &last_sent, 1.5, || {
        tel.next(|_, v| v.to_vec()).filter(|t| t[2] == 0.0)
    })
    .expect("telemetry frames of live ticks");
    // (Dropping what a stall of this thread may have queued while it was still writing.)
    c.drain_outputs();
    assert_eq!(t.len(), 11);
    assert_eq!(
        (t[0], t[1], t[2], t[3], t[4], t[6]),
        (1.5, 3.0, 0.0, 0.0, 2.0, 3.0)
    );
    // Inputs stop: outputs go to -7 once 30 ms have passed, cleanly from one tick to the next.
    let first_safe = loop {
        let (tick, v) = c
            .wait_outputs(Duration::from_secs(1), |h, o| (h.tick, o[y]))
            .expect("output frames keep coming");
        if v == 3.0 {
            last_good = tick;
        } else {
            assert_eq!(
                v, -7.0,
                "an output between the last good and the safe value"
            );
            break tick;
        }
    };
    // From the last input frame sent: the daemon cannot go safe before its 30 ms.
    let waited = last_sent.get().elapsed();
    // (A reader on a loaded machine may lose an output frame or two: the ticks need not be
    // consecutive; what matters is that no other value came between.)
    assert!(first_safe > last_good);
    assert!(
        waited >= Duration::from_millis(29),
        "safe after {waited:?}, before the timeout"
    );
    let s = bus.status("net_s");
    assert_eq!(s["safe_mode"], true);
    assert!(
        s["reason"].as_str().unwrap().starts_with("inputs stale"),
        "{s}"
    );
    // Frames resume: recovered.
    assert_eq!(output(1.5).map(|o| o.1), Some(3.0));
    let s = bus.status("net_s");
    assert_eq!(s["sequence"]["resets"], 0, "{s}");
    assert_eq!(s["rejected"]["duplicate"], 0, "{s}");
    // A parameter change while running: the first live output after it is 4x.
    bus.ok(&["set", "g.k=4"]);
    std::thread::sleep(Duration::from_millis(50));
    feed(1.5, Duration::from_millis(50));
    c.drain_outputs();
    assert_eq!(output(1.5).map(|o| o.1), Some(6.0));
}

/// Publish `x = v` every millisecond, counting the ticks on in `k`, until `look` finds what it
/// looks for (`None` after 5 s).
fn feed_until<R>(
    c: &NetworkClient,
    x: usize,
    k: &Cell<u64>,
    last_sent: &Cell<Instant>,
    v: f64,
    mut look: impl FnMut() -> Option<R>,
) -> Option<R> {
    let end = Instant::now() + Duration::from_secs(5);
    while Instant::now() < end {
        c.publish(k.get(), 0.0, |f| f[x] = v).unwrap();
        last_sent.set(Instant::now());
        k.set(k.get() + 1);
        std::thread::sleep(Duration::from_millis(1));
        if let Some(r) = look() {
            return Some(r);
        }
    }
    None
}

#[test]
fn answers_name_their_input_frame_and_the_tick_sequence_is_checked() {
    let bus = Bus::new("seq");
    let a = bus.network("q", &int_net("net_q"));
    bus.ok(&["load", &a, "--mode", "lockstep", "--start"]);
    let c = NetworkClient::connect("net_q", Duration::from_secs(5)).unwrap();
    let send = |k: u64, x: f64| c.publish(k, 0.0, |f| f[0] = x).unwrap();
    let answer = || c.wait_outputs(Duration::from_secs(2), |h, o| (h.tick, h.input_tick, o[0]));
    // (network tick, input tick it answers, y = the sum of x before it)
    send(0, 1.0);
    assert_eq!(answer(), Some((0, 0, 0.0)));
    send(1, 2.0);
    assert_eq!(answer(), Some((1, 1, 1.0)));
    send(1, 50.0); // a duplicate: dropped, no tick
    send(5, 4.0); // frames 2, 3, 4 never came: applied, the gap counted
    assert_eq!(answer(), Some((2, 5, 3.0)));
    send(3, 50.0); // backwards: dropped
    send(6, 1.0);
    assert_eq!(answer(), Some((3, 6, 7.0)));
    let s = bus.status("net_q");
    assert_eq!(s["ticks"], 4, "{s}");
    assert_eq!(s["frames"], 4, "{s}");
    assert_eq!(s["rejected"]["duplicate"], 1, "{s}");
    assert_eq!(s["rejected"]["backwards"], 1, "{s}");
    assert_eq!(s["sequence"]["gaps"], 1, "{s}");
    assert_eq!(s["sequence"]["missed"], 3, "{s}");
    assert_eq!(s["sequence"]["last_input_tick"], 6, "{s}");
    // Frame 0 again: a new session — the integral starts from 0, the ticks too.
    send(0, 1.0);
    assert_eq!(answer(), Some((0, 0, 0.0)));
    send(1, 1.0);
    assert_eq!(answer(), Some((1, 1, 1.0)));
    // The reset command does the same, for a writer that cannot send frame 0.
    bus.ok(&["reset", "net_q"]);
    let s = bus.wait_status("net_q", "the reset", |s| s["sequence"]["resets"] == 2);
    assert_eq!(s["ticks"], 0, "{s}");
    assert!(s["sequence"]["last_input_tick"].is_null(), "{s}");
    send(40, 1.0);
    assert_eq!(answer(), Some((0, 40, 0.0)));
}

#[test]
fn one_writer_per_network() {
    let bus = Bus::new("writer");
    let a = bus.network("w", &gain_net("net_w"));
    bus.ok(&["load", &a, "--mode", "lockstep", "--start"]);
    let first = NetworkClient::connect("net_w", Duration::from_secs(5)).unwrap();
    let second = NetworkClient::connect("net_w", Duration::from_millis(300));
    let e = second.err().expect("a second writer is refused");
    assert!(e.contains("already has its input writer"), "{e}");
    // The first one still drives it alone.
    first.publish(0, 0.0, |f| f[0] = 1.0).unwrap();
    let y = first.wait_outputs(Duration::from_secs(2), |h, o| (h.input_tick, o[0]));
    assert_eq!(y, Some((0, 2.0)));
    // Once it is gone, another may take its place.
    drop(first);
    let third = NetworkClient::connect("net_w", Duration::from_secs(5)).unwrap();
    third.publish(1, 0.0, |f| f[0] = 2.0).unwrap();
    assert_eq!(
        third.wait_outputs(Duration::from_secs(2), |h, o| (h.input_tick, o[0])),
        Some((1, 4.0))
    );
}

#[test]
fn a_burst_is_lossless_in_lockstep_and_latest_wins_when_free_running() {
    let bus = Bus::new("burst");
    let a = bus.network("l", &gain_net("net_l"));
    let b = bus.network("e", &gain_net("net_e"));
    bus.ok(&["load", &a, "--mode", "lockstep", "--start"]);
    bus.ok(&["load", &b, "--mode", "external", "--rate", "100", "--start"]);
    // Lockstep: 500 frames as fast as they go, no answer read; the writer waits when 16 are
    // queued, and the network ticks once for every one.
    let c = NetworkClient::connect("net_l", Duration::from_secs(5)).unwrap();
    for k in 0..500 {
        c.publish(k, 0.0, |f| f[0] = 1.0).unwrap();
    }
    let s = bus.wait_status("net_l", "500 ticks", |s| s["ticks"] == 500);
    assert_eq!(s["frames"], 500, "{s}");
    assert_eq!(s["sequence"]["missed"], 0, "{s}");
    // Free-running at 100 Hz: a burst overwrites what no tick took yet. Nothing is lost
    // silently: every frame either reached the network or shows as a missed tick.
    let e = NetworkClient::connect("net_e", Duration::from_secs(5)).unwrap();
    e.publish(0, 0.0, |f| f[0] = 1.0).unwrap();
    bus.wait_status("net_e", "frame 0", |s| s["frames"] == 1);
    for k in 1..500 {
        e.publish(k, 0.0, |f| f[0] = 1.0).unwrap();
    }
    let s = bus.wait_status("net_e", "the last frame", |s| {
        s["sequence"]["last_input_tick"] == 499
    });
    let frames = s["frames"].as_u64().unwrap();
    let missed = s["sequence"]["missed"].as_u64().unwrap();
    assert_eq!(frames + missed, 500, "{s}");
    assert!(missed > 0, "a 500-frame burst at 100 Hz lost nothing? {s}");
    let plain = bus.ok(&["status", "net_e"]);
    assert!(plain.contains("ticks missed"), "{plain}");
}

#[test]
fn inputs_are_clamped_and_stale_inputs_go_to_their_safe_values() {
    let bus = Bus::new("clamp");
    let a = bus.network("c", &gain_net("net_c"));
    bus.ok(&["load", &a, "--mode", "lockstep", "--start"]);
    let c = NetworkClient::connect("net_c", Duration::from_secs(5)).unwrap();
    // x is declared in [-10, 10]: 1e6 is applied as 10.
    c.publish(0, 0.0, |f| f[0] = 1e6).unwrap();
    assert_eq!(
        c.wait_outputs(Duration::from_secs(2), |_, o| o[0]),
        Some(20.0)
    );
    c.publish(1, 0.0, |f| f[0] = -3.0).unwrap();
    assert_eq!(
        c.wait_outputs(Duration::from_secs(2), |_, o| o[0]),
        Some(-6.0)
    );
    assert_eq!(bus.status("net_c")["clamped"], 1);
    // Free-running, stale inputs go to their safe value (0): the integral stops, where it
    // would otherwise go on integrating the last frame's x = 1 at 1000 per second.
    let b = bus.network("i", &int_net("net_i"));
    bus.ok(&[
        "load",
        &b,
        "--mode",
        "external",
        "--stale",
        "50 ms",
        "--start",
        "--telemetry",
        "i.y",
    ]);
    let w = NetworkClient::connect("net_i", Duration::from_secs(5)).unwrap();
    let tel = TelemetryClient::connect("net_i", Duration::from_secs(5)).unwrap();
    for k in 0..100 {
        w.publish(k, 0.0, |f| f[0] = 1.0).unwrap();
        std::thread::sleep(Duration::from_millis(1));
    }
    bus.wait_status("net_i", "stale", |s| {
        s["safe_mode"] == true
            && s["reason"]
                .as_str()
                .unwrap_or("")
                .starts_with("inputs stale")
    });
    let iy = tel.layout().telemetry_index("i.y").unwrap();
    let ix = tel.layout().telemetry_index("interface.x").unwrap();
    let integral = || {
        std::thread::sleep(Duration::from_millis(50));
        tel.latest(|_, v| (v[iy], v[ix])).expect("telemetry")
    };
    let (i0, x0) = integral();
    std::thread::sleep(Duration::from_millis(200));
    let (i1, _) = integral();
    assert!(i0 > 10.0, "it integrated while frames came: {i0}");
    assert_eq!(i0, i1, "the integral went on with stale inputs");
    assert_eq!(x0, 0.0, "the stale input is not at its safe value");
}

#[test]
fn a_stopped_plant_shows_as_stale_in_lockstep_and_writers_are_counted_while_idle() {
    let bus = Bus::new("idle");
    let a = bus.network("i", &gain_net("net_i"));
    bus.ok(&[
        "load", &a, "--mode", "lockstep", "--stale", "1 s", "--start",
    ]);
    let c = NetworkClient::connect("net_i", Duration::from_secs(5)).unwrap();
    for k in 0..3 {
        c.publish(k, 0.0, |f| f[0] = 1.0).unwrap();
        c.wait_outputs(Duration::from_secs(2), |_, _| ()).unwrap();
    }
    let s = bus.status("net_i");
    assert_eq!(s["safe_mode"], false, "{s}");
    assert_eq!(s["input_publishers"], 1, "{s}");
    // The plant stops sending: after the timeout the network says it is stale, consistently.
    let s = bus.wait_status("net_i", "stale", |s| s["safe_mode"] == true);
    assert!(
        s["reason"].as_str().unwrap().starts_with("inputs stale"),
        "{s}"
    );
    let plain = bus.ok(&["status"]);
    assert!(plain.contains("safe mode: inputs stale"), "{plain}");
    // A frame: it ticks and leaves safe mode.
    c.publish(3, 0.0, |f| f[0] = 1.0).unwrap();
    assert_eq!(
        c.wait_outputs(Duration::from_secs(2), |h, o| (h.input_tick, o[0])),
        Some((3, 2.0))
    );
    assert_eq!(bus.status("net_i")["safe_mode"], false);
    // The writer leaves while the network waits: the count follows.
    drop(c);
    bus.wait_status("net_i", "no writer", |s| s["input_publishers"] == 0);
}

#[test]
fn a_new_reader_gets_the_layout_at_once() {
    let bus = Bus::new("layout");
    let a = bus.network("s", &gain_net("net_slow"));
    bus.ok(&["load", &a, "--mode", "external", "--rate", "100", "--start"]);
    std::thread::sleep(Duration::from_millis(200));
    for _ in 0..3 {
        let t = Instant::now();
        let tel = TelemetryClient::connect("net_slow", Duration::from_secs(10)).unwrap();
        assert_eq!(tel.layout().network, "net_slow");
        // The network publishes it to new readers every 10 ms, whatever its rate.
        assert!(t.elapsed() < Duration::from_secs(2), "{:?}", t.elapsed());
    }
    // `spinet layout` shows the same.
    let out = bus.ok(&["layout", "net_slow"]);
    assert!(
        out.contains("inputs (spinet/net_slow/inputs, 1 values):"),
        "{out}"
    );
    assert!(out.contains("[0] x  -  [-10, 10]  safe 0"), "{out}");
    let j: serde_json::Value =
        serde_json::from_str(&bus.ok(&["layout", "net_slow", "--json"])).unwrap();
    assert_eq!(j["version_str"], j["version"].as_u64().unwrap().to_string());
    assert_eq!(j["protocol"], spinet_engine::bus::PROTOCOL);
}
