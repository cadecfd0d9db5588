//! `spinet run`: compile, tick for a duration, report, optionally write a trace and plots.
//!
//! With a plant in the network (a kind whose role is plant) the run writes, unless `--no-plot`,
//! a trace and the plant's figures into `--plot DIR` (default `out/<network>/`). The figures
//! the network file declares under `figures:` are drawn there too, also without a plant when
//! `--plot` is given. `--at` changes parameters at a simulated time while the network runs.

use crate::cli::{
    compile_or_report, fmt_num, parse_duration, parse_set, parse_set_file, plants, Compile,
    INVALID, USAGE,
};
use crate::figures;
use clap::{Args, ValueEnum};
use spinet_engine::compile::Origin;
use spinet_engine::diag::SourceFile;
use spinet_engine::kind::{Registry, Role, Slot};
use spinet_engine::record::CsvTrace;
use spinet_engine::run::{run as run_ticks, Clock};
use spinet_engine::{Executor, Program, Recorder};
use std::collections::HashMap;
use std::io::IsTerminal;
use std::path::PathBuf;
use std::sync::Arc;

#[derive(Args)]
pub struct RunArgs {
    file: PathBuf,
    /// Simulated time to run, with a unit [default: the network's `duration:`, else 10 s].
    #[arg(long, value_parser = parse_duration)]
    duration: Option<f64>,
    /// Write every signal (or those of --signals) to this CSV file.
    #[arg(long, value_name = "FILE.csv")]
    trace: Option<PathBuf>,
    /// Record every n-th tick in the trace [default: 1; 5 ms for the default plant trace].
    #[arg(long, value_parser = clap::value_parser!(u64).range(1..))]
    trace_every: Option<u64>,
    /// Signals to trace (dotted paths); default all.
    #[arg(long, value_delimiter = ',')]
    signals: Vec<String>,
    #[command(flatten)]
    compile: Compile,
    /// Change parameters while running, e.g. `--at '10 s:G_M_h=3.0,Theta_ES_h=110 deg'`
    /// (repeatable); `@FILE.yaml` is a set-file's lines (`--at '25 s:@out/x/best.yaml'`), and
    /// of a path given twice the later item wins.
    /// A network parameter can change when everything it sets is bindable.
    #[arg(long = "at", value_name = "TIME:PATH=VALUE[,...]", value_parser = parse_at)]
    at: Vec<AtChange>,
    /// Write the trace (trace.csv) and figures (PNG) into this folder [default with a plant:
    /// out/<network>].
    #[arg(long, value_name = "DIR")]
    plot: Option<PathBuf>,
    /// No default trace and figures.
    #[arg(long, conflicts_with = "plot")]
    no_plot: bool,
    /// Signals to draw in `signals.png`, one panel each (with --plot, or by default with a
    /// plant), e.g. `--plot-signals twist.amp_pos,leg1.burst.burst_length`.
    #[arg(long, value_delimiter = ',', value_name = "PATH,...")]
    plot_signals: Vec<String>,
    /// A stability map (sweep.csv of `spinet sweep`) to draw a learner's parameter path on.
    #[arg(long, value_name = "FILE.csv")]
    map: Option<PathBuf>,
    /// `sim`: as fast as possible; `wall`: one tick per period, deadline misses counted.
    #[arg(long, value_enum, default_value_t = ClockArg::Sim)]
    clock: ClockArg,
    /// Record every tick (inputs, outputs, parameters, plant outputs, behaviors) into this
    /// MCAP file; `spinet replay FILE.mcap NETWORK` re-runs it (docs/tools.md).
    #[arg(long, value_name = "FILE.mcap")]
    record: Option<PathBuf>,
    /// Run on the bus instead, in real time, for --duration: this process serves the control
    /// service with the network loaded and started, so `spinet top`, `status`, `set`,
    /// `record` and clients attach to it (no trace or figures then).
    #[arg(long, conflicts_with_all = ["record", "trace", "plot"])]
    serve: bool,
}

#[derive(Clone, Copy, ValueEnum)]
enum ClockArg {
    Sim,
    Wall,
}

/// `TIME:PATH=VALUE[,PATH=VALUE...]`, where an item `@FILE.yaml` stands for the `PATH: VALUE`
/// lines of a set-file (what `--set-file` reads: a best.yaml of `spinet optimize`, a fit), so a
/// saved point goes in force mid-run without being spelled out.
pub fn parse_at(s: &str) -> Result<AtChange, String> {
    let (t, rest) = s.split_once(':').ok_or_else(|| {
        format!("`{s}` is not TIME:PATH=VALUE (e.g. `10 s:G_M_h=3.0` or `10 s:@best.yaml`)")
    })?;
    let mut change = AtChange {
        time: parse_duration(t)?,
        sets: Vec::new(),
        files: HashMap::new(),
    };
    for item in rest.split(',') {
        if item.trim().is_empty() {
            return Err(format!("`{s}` has an empty item: a comma too many?"));
        }
        let set = match item.trim().strip_prefix('@') {
            Some(file) => {
                let f = parse_set_file(file.trim())?;
                for (k, _) in &f.sets {
                    change.files.insert(k.clone(), f.source.clone());
                }
                f.sets
            }
            None => {
                let set = parse_set(item)?;
                change.files.remove(&set.0);
                vec![set]
            }
        };
        change.sets.extend(set);
    }
    Ok(change)
}

/// One `--at` item: its time and its overrides in order, `PATH=VALUE`s and set-files' lines.
#[derive(Clone, Debug)]
pub struct AtChange {
    pub time: f64,
    pub sets: Vec<(String, String)>,
    /// The set-file an override of `sets` was read from, by path (where its errors point).
    pub files: HashMap<String, Arc<SourceFile>>,
}

/// A parameter change at a tick: the bindable slots it writes.
pub struct Change {
    pub tick: u64,
    pub time: f64,
    pub what: String,
    pub writes: Vec<(Slot, f64)>,
}

/// Make every change of `changes` from `*next` on that is due by `tick` (ticks run so far),
/// in order; `*next` moves past them.
pub fn apply_due(changes: &[Change], next: &mut usize, tick: u64, exec: &mut Executor) {
    while *next < changes.len() && changes[*next].tick <= tick {
        for &(s, v) in &changes[*next].writes {
            exec.set(s, v);
        }
        *next += 1;
    }
}

/// Resolve `--at` changes: compile the network with the overrides in force after each change
/// and set, at its tick, every bindable parameter slot whose value differs. A change that also
/// alters a non-bindable parameter cannot happen while running and is refused.
pub fn resolve_changes(
    a_file: &std::path::Path,
    reg: &Registry,
    base: &Program,
    compile: &Compile,
    at: &[AtChange],
) -> Result<Vec<Change>, u8> {
    let mut at: Vec<_> = at.to_vec();
    at.sort_by(|x, y| x.time.total_cmp(&y.time));
    let mut overrides = Vec::new();
    let mut out = Vec::new();
    let mut prev = base.clone();
    for AtChange {
        time: t,
        sets,
        files,
    } in at
    {
        overrides.extend(sets.iter().cloned());
        let mut opts = compile.options_with(&overrides);
        for (k, _) in &sets {
            let origin = Origin {
                arg: format!("--at {} s", fmt_num(t)),
                file: files.get(k).cloned(),
            };
            opts.origins.insert(k.clone(), origin);
        }
        let p = compile_or_report(a_file, reg, &opts)?;
        if p.arena.len() != prev.arena.len() || p.modules.len() != prev.modules.len() {
            eprintln!(
                "error: --at {}: the change alters the network's structure",
                fmt_num(t)
            );
            return Err(USAGE);
        }
        for (m, q) in prev.modules.iter().zip(&p.modules) {
            for ((name, v), (_, w)) in m.params.iter().zip(&q.params) {
                let bindable = m.param_slots.iter().any(|(n, _)| n == name);
                if v != w && !bindable {
                    eprintln!(
                        "error: --at {} s: `{}.{name}` is not bindable, so it cannot change \
                         while running",
                        fmt_num(t),
                        m.path
                    );
                    return Err(USAGE);
                }
            }
        }
        let params: std::collections::HashSet<Slot> = p.params.iter().map(|x| x.slot).collect();
        let mut writes = Vec::new();
        for (i, (x, y)) in prev.arena.iter().zip(&p.arena).enumerate() {
            if x.to_bits() != y.to_bits() {
                if !params.contains(&(i as Slot)) {
                    eprintln!(
                        "error: --at {} s: the change alters signal slot {i}, which is not a \
                         bindable parameter",
                        fmt_num(t)
                    );
                    return Err(USAGE);
                }
                writes.push((i as Slot, *y));
            }
        }
        let what = sets
            .iter()
            .map(|(k, v)| format!("{k}={v}"))
            .collect::<Vec<_>>()
            .join(", ");
        if writes.is_empty() {
            eprintln!("warning: --at {} s: `{what}` changes nothing", fmt_num(t));
        }
        out.push(Change {
            tick: (t / base.dt).round() as u64,
            time: t,
            what,
            writes,
        });
        prev = p;
    }
    Ok(out)
}

/// The default trace with a plant: every output of the plants and of the learners, and every
/// signal that drives a plant input.
fn plant_signals(program: &Program, reg: &Registry) -> Vec<(String, Slot)> {
    let mut slots = Vec::new();
    for m in &program.modules {
        let role = reg.get(&m.kind).map(|k| k.role).unwrap_or_default();
        if role == Role::Plant || role == Role::Learner {
            slots.extend(m.outputs.iter().map(|o| o.1));
        }
        if role == Role::Plant {
            slots.extend(m.inputs.iter().flat_map(|i| i.1.iter().copied()));
        }
    }
    let mut out = Vec::new();
    for s in slots {
        if out.iter().any(|(_, x)| *x == s) {
            continue;
        }
        if let Some((n, _)) = program.signals.iter().find(|x| x.1 == s) {
            out.push((n.clone(), s));
        }
    }
    out
}

/// Add every signal a declared figure draws to the traced set (the compiler checked they
/// exist), so a narrower `--signals` or the default plant trace still records them.
fn add_figure_signals(program: &Program, traced: &mut Vec<(String, Slot)>) {
    let names = program
        .figures
        .iter()
        .flat_map(|f| &f.panels)
        .flat_map(|p| &p.signals);
    for name in names {
        if traced.iter().any(|(n, _)| n == name) {
            continue;
        }
        if let Some(slot) = program.signal(name) {
            traced.push((name.clone(), slot));
        }
    }
}

type Trace = CsvTrace<std::io::BufWriter<std::fs::File>>;

/// Open the CSV trace, its folder made if need be; it is written as the run goes.
fn open_trace(path: &std::path::Path, traced: &[(String, Slot)]) -> Result<Trace, u8> {
    if let Some(d) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        let _ = std::fs::create_dir_all(d);
    }
    let names: Vec<String> = traced.iter().map(|t| t.0.clone()).collect();
    std::fs::File::create(path)
        .and_then(|f| CsvTrace::new(std::io::BufWriter::new(f), &names))
        .map_err(|e| {
            eprintln!("error: cannot write {}: {e}", path.display());
            USAGE
        })
}

pub fn run(a: RunArgs, reg: &Registry) -> u8 {
    let program = match compile_or_report(&a.file, reg, &a.compile.options()) {
        Ok(p) => p,
        Err(code) => return code,
    };
    let duration = a.duration.or(program.duration).unwrap_or(10.0);
    let ticks = |t: f64| (t / program.dt).round();
    if let Some(c) = a.at.iter().find(|c| ticks(c.time) >= ticks(duration)) {
        eprintln!(
            "error: --at {} s: the run ends at {} s, so the change would never happen",
            fmt_num(c.time),
            fmt_num(duration)
        );
        return USAGE;
    }
    if a.serve {
        return crate::serve::serve(&a.file, &a.compile, !a.at.is_empty(), &program, duration);
    }
    let changes = match resolve_changes(&a.file, reg, &program, &a.compile, &a.at) {
        Ok(c) => c,
        Err(code) => return code,
    };
    let mut exec = match Executor::new(&program, reg) {
        Ok(e) => e,
        Err(m) => {
            eprintln!("error: {m}");
            return INVALID;
        }
    };
    let ticks = (duration / program.dt).round() as u64;

    let has_plant = !plants(&program, reg).is_empty();
    let plot_dir = match (&a.plot, has_plant && !a.no_plot) {
        (Some(d), _) => Some(d.clone()),
        (None, true) => Some(PathBuf::from("out").join(&program.name)),
        (None, false) => None,
    };
    let trace_path = a
        .trace
        .clone()
        .or_else(|| plot_dir.as_ref().map(|d| d.join("trace.csv")));
    let mut traced = Vec::new();
    if a.signals.is_empty() {
        traced = if a.trace.is_none() && plot_dir.is_some() {
            plant_signals(&program, reg)
        } else {
            program.signals.clone()
        };
    } else {
        for s in &a.signals {
            match program.signal(s) {
                Some(slot) => traced.push((s.clone(), slot)),
                None => {
                    let help = spinet_engine::diag::did_you_mean(
                        s,
                        program.signals.iter().map(|x| x.0.as_str()),
                    );
                    eprintln!(
                        "error: --signals: no signal `{s}`{}",
                        help.map(|h| format!("; {h}")).unwrap_or_default()
                    );
                    return USAGE;
                }
            }
        }
    }
    if plot_dir.is_some() {
        add_figure_signals(&program, &mut traced);
    }
    for s in &a.plot_signals {
        match program.signal(s) {
            Some(slot) if !traced.iter().any(|(n, _)| n == s) => traced.push((s.clone(), slot)),
            Some(_) => {}
            None => {
                let help = spinet_engine::diag::did_you_mean(
                    s,
                    program.signals.iter().map(|x| x.0.as_str()),
                );
                eprintln!(
                    "error: --plot-signals: no signal `{s}`{}",
                    help.map(|h| format!("; {h}")).unwrap_or_default()
                );
                return USAGE;
            }
        }
    }
    let every = a
        .trace_every
        .unwrap_or(if a.trace.is_none() && plot_dir.is_some() {
            ((0.005 / program.dt).round() as u64).max(1)
        } else {
            1
        });
    // The trace streams to its file at full resolution; figures draw from a copy in memory
    // that stays bounded however long the run.
    let mut csv = match &trace_path {
        Some(p) => match open_trace(p, &traced) {
            Ok(t) => Some(t),
            Err(code) => return code,
        },
        None => None,
    };
    let mut csv_error = None;
    let trace_slots: Vec<Slot> = traced.iter().map(|t| t.1).collect();
    let mut rec = plot_dir
        .as_ref()
        .map(|_| Recorder::new(&traced, every, ticks));
    let clock = match a.clock {
        ClockArg::Sim => Clock::Simulated,
        ClockArg::Wall => Clock::Wall,
    };
    let bar = if std::io::stderr().is_terminal() {
        indicatif::ProgressBar::new(ticks)
    } else {
        indicatif::ProgressBar::hidden()
    };
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{bar:40} {percent:>3}% {msg} simulated, eta {eta}",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let bar_every = (ticks / 200).max(1);
    let mut next = 0;
    let dt = program.dt;
    let mut recording = match &a.record {
        Some(path) => match open_recording(path, &a, &program, reg) {
            Ok(r) => Some(r),
            Err(e) => {
                eprintln!("error: {e}");
                return USAGE;
            }
        },
        None => None,
    };
    let mut rec_error = None;
    let stats = run_ticks(&mut exec, clock, ticks, |e| {
        if let (Some(r), None) = (recording.as_mut(), &rec_error) {
            if let Err(err) = r.tick(e) {
                rec_error = Some(err);
            }
        }
        if let Some(r) = rec.as_mut() {
            r.sample(e);
        }
        let tick = e.ticks() - 1;
        if let (Some(c), None) = (csv.as_mut(), &csv_error) {
            if tick % every == 0 {
                let arena = e.arena();
                let row = trace_slots.iter().map(|&s| arena[s as usize]);
                if let Err(err) = c.row_from(tick as f64 * dt, row) {
                    csv_error = Some(err);
                }
            }
        }
        let t = e.ticks();
        apply_due(&changes, &mut next, t, e);
        if t % bar_every == 0 {
            bar.set_position(t);
            bar.set_message(format!("{:.0} s", t as f64 * dt));
        }
    });
    bar.finish_and_clear();
    let sim = ticks as f64 * program.dt;
    let wall = stats.wall.as_secs_f64();
    println!(
        "network `{}`: {} modules at {} Hz",
        program.name,
        program.modules.len(),
        fmt_num(1.0 / program.dt)
    );
    println!(
        "ran {ticks} ticks = {} s simulated in {:.3} s wall ({:.0}x real time)",
        fmt_num(sim),
        wall,
        if wall > 0.0 {
            sim / wall
        } else {
            f64::INFINITY
        }
    );
    if clock == Clock::Wall {
        println!(
            "deadline misses: {} (worst {:.3} ms late)",
            stats.deadline_misses,
            stats.max_lateness.as_secs_f64() * 1e3
        );
    }
    for c in &changes {
        println!("at {} s: {}", fmt_num(c.time), c.what);
    }
    for (i, name, v) in exec.reports() {
        println!("{}: {name} = {}", program.modules[i].path, fmt_num(v));
    }
    for (o, v) in program.outputs.iter().zip(exec.outputs()) {
        println!("output {} = {} {}", o.name, fmt_num(*v), o.unit);
    }
    if let (Some(path), Some(r)) = (&a.record, recording) {
        match rec_error.map_or_else(|| r.finish(), Err) {
            Ok(c) => println!(
                "recording: {} ({} ticks, {} events)",
                path.display(),
                c.telemetry,
                c.events
            ),
            Err(e) => {
                eprintln!("error: cannot write {}: {e}", path.display());
                return USAGE;
            }
        }
    }
    if let (Some(path), Some(c)) = (&trace_path, csv) {
        let rows = c.rows;
        if let Some(e) = csv_error.or_else(|| c.finish().err()) {
            eprintln!("error: cannot write {}: {e}", path.display());
            return USAGE;
        }
        println!(
            "trace: {} ({rows} rows x {} signals)",
            path.display(),
            traced.len()
        );
    }
    if let (Some(dir), Some(r)) = (&plot_dir, &rec) {
        let times: Vec<f64> = changes.iter().map(|c| c.time).collect();
        let map = match &a.map {
            Some(path) => match crate::sweep::read_map(path) {
                Ok(cells) => cells,
                Err(m) => {
                    eprintln!("error: --map: {m}");
                    return USAGE;
                }
            },
            None => Vec::new(),
        };
        let ctx = figures::Context {
            program: &program,
            reg,
            rec: r,
            changes: &times,
            map: &map,
            extra: &a.plot_signals,
        };
        match figures::draw(&ctx, dir) {
            Ok(lines) => {
                for l in lines {
                    println!("{l}");
                }
            }
            Err(m) => {
                eprintln!("error: plotting: {m}");
                return USAGE;
            }
        }
    }
    0
}

/// A `--record` of a run: the telemetry frame (as the bus has it) of every tick.
struct RunRecording {
    w: crate::recording::Writer,
    tel: spinet_engine::bus::telemetry::Telemetry,
    /// The versions telemetry and output frames carry.
    versions: (u64, u64),
    buf: Vec<f64>,
}

fn open_recording(
    path: &std::path::Path,
    a: &RunArgs,
    program: &Program,
    reg: &Registry,
) -> Result<RunRecording, String> {
    use spinet_engine::bus::{control::Mode, telemetry::Telemetry, Layout};
    let tel = Telemetry::of(program, reg, &[])?;
    let layout = Layout::new(program, Mode::Embedded, tel.names.clone());
    let mut meta = std::collections::BTreeMap::new();
    meta.insert("network".into(), program.name.clone());
    let file = std::fs::canonicalize(&a.file).unwrap_or_else(|_| a.file.clone());
    meta.insert("file".into(), file.display().to_string());
    meta.insert("recorded_by".into(), "spinet run --record".into());
    let sets: Vec<String> = a
        .compile
        .set
        .iter()
        .map(|(p, v)| format!("{p}={v}"))
        .collect();
    if !sets.is_empty() {
        meta.insert("set".into(), sets.join(","));
    }
    Ok(RunRecording {
        w: crate::recording::Writer::create(path, &layout, meta)?,
        buf: vec![0.0; tel.names.len()],
        versions: (layout.telemetry_version, layout.version),
        tel,
    })
}

impl RunRecording {
    fn tick(&mut self, e: &Executor) -> Result<(), String> {
        let tick = e.ticks() - 1;
        let mut h = spinet_engine::bus::FrameHeader {
            tick,
            time: tick as f64 * e.dt(),
            layout: self.versions.0,
            input_tick: spinet_engine::bus::NO_INPUT,
        };
        for (i, b) in self.buf.iter_mut().enumerate() {
            *b = self.tel.value(e, i);
        }
        self.w.telemetry(&h, &self.buf)?;
        h.layout = self.versions.1;
        self.w.outputs(&h, e.outputs())
    }

    fn finish(self) -> Result<crate::recording::Counts, String> {
        self.w.finish()
    }
}
