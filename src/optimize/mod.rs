//! `spinet optimize`: tune a network's parameters offline by particle swarm optimisation or
//! EM-based reinforcement learning (seed 000's two optimisers), with rollouts in parallel. See
//! docs/optimize.md.
//!
//! Writes into `--out`: `rollouts.csv` (every rollout, in order, flushed after each
//! iteration), `best.yaml` (the best point, for `spinet run --set-file`) and `convergence.png`.
//! The log is the same whatever `--jobs` is: the optimiser draws its random numbers itself, in
//! rollout order, and a rollout is deterministic.

mod args;
mod em;
mod objective;
mod pi2;
mod pi2_setup;
mod pso;
mod record;
mod repeat;
mod rollout;

use crate::cli::{compile_or_report, fmt_num, INVALID, USAGE};
pub use args::OptimizeArgs;
use args::{check_em, check_pi2, Method_, Param, MAX_JOBS, MAX_PARTICLES};
use objective::Objective;
use rollout::{Job, Rolled, Rollouts, Sequential, Threaded, TraceSpec};
use spinet_engine::kind::Registry;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

/// An optimiser as the loop drives it: the points of the next iteration, then their values.
trait Method {
    fn ask(&mut self) -> Vec<Vec<f64>>;
    /// The objective of each point asked, in order (None: the rollout failed), and the
    /// rollouts themselves (PI² reads their traces).
    fn tell(&mut self, values: &[Option<f64>], rolled: &[Rolled]);
    fn converged(&self) -> bool {
        false
    }
    /// Its own curve for the convergence chart, a value per iteration.
    fn extra(&self) -> Option<(&'static str, f64)> {
        None
    }
    /// Where it ended, when that is not just the best rollout (EM's θ).
    fn last(&self) -> Option<&[f64]> {
        None
    }
}

pub fn optimize(a: OptimizeArgs, reg: &Registry) -> u8 {
    if let Some((o, other)) = a.foreign_option() {
        eprintln!(
            "error: {o} is an option of --method {other}, not of --method {}",
            a.method.name()
        );
        return USAGE;
    }
    let ranged = a.method != Method_::Pi2;
    if let Some(p) = a.params.iter().find(|p| p.range.is_some() != ranged) {
        eprintln!(
            "error: --param `{}`: {}",
            p.name,
            if ranged {
                "--method pso and em search within a range, write NAME=LO:HI"
            } else {
                "--method pi2 starts from the network's value and has no range, write NAME alone"
            }
        );
        return USAGE;
    }
    if !(1..=MAX_PARTICLES).contains(&a.particles()) || a.iterations == 0 {
        eprintln!("error: --particles must be 1..{MAX_PARTICLES} and --iterations at least 1");
        return USAGE;
    }
    if let Some((i, p)) = a
        .params
        .iter()
        .enumerate()
        .find(|(i, p)| a.params[..*i].iter().any(|q| q.name == p.name))
    {
        eprintln!(
            "error: --param `{}` is given twice (again as --param number {})",
            p.name,
            i + 1
        );
        return USAGE;
    }
    let checked = match a.method {
        Method_::Pso => Ok(()),
        Method_::Em => check_em(&a),
        Method_::Pi2 => check_pi2(&a),
    };
    if let Err(m) = checked {
        eprintln!("error: {m}");
        return USAGE;
    }
    if a.jobs.is_some_and(|j| j > MAX_JOBS) {
        eprintln!("error: --jobs must be at most {MAX_JOBS}");
        return USAGE;
    }
    let program = match compile_or_report(&a.file, reg, &a.compile.options()) {
        Ok(p) => p,
        Err(c) => return c,
    };
    let (name, sign) = match (&a.maximize, &a.minimize) {
        (Some(n), _) => (n.clone(), -1.0),
        (None, Some(n)) => (n.clone(), 1.0),
        (None, None) => unreachable!("clap requires one"),
    };
    let objective = match Objective::resolve(&name, &a.constraint, &program, reg) {
        Ok(o) => o,
        Err(m) => {
            eprintln!("error: {m}");
            return USAGE;
        }
    };
    // PI²: `[*]` expanded, each parameter's start and SI unit read from the network.
    let params = if ranged {
        a.params.clone()
    } else {
        match pi2_setup::expand(&a.params, &program, reg) {
            Ok(p) => p,
            Err(m) => {
                eprintln!("error: {m}");
                return USAGE;
            }
        }
    };
    let duration = a.duration.or(program.duration).unwrap_or(10.0);
    let trace = (!ranged).then(|| TraceSpec {
        cost_rate: a.cost_rate.clone(),
        phases: a.phase.iter().map(|p| p.1.clone()).collect(),
        step_ticks: ((a.time_step.unwrap_or(0.01) / program.dt).round() as u64).max(1),
        fall_cost: a.fall_cost.unwrap_or(1000.0),
    });
    if let Some(t) = &trace {
        if let Some(n) = t
            .cost_rate
            .iter()
            .chain(&t.phases)
            .find(|n| program.signal(n).is_none())
        {
            let hint = spinet_engine::diag::did_you_mean(
                n,
                program.signals.iter().map(|(n, _)| n.as_str()),
            )
            .map_or(String::new(), |h| format!("; {h}"));
            eprintln!(
                "error: `{n}` is not a signal of `{}`{hint} (`spinet graph` lists them)",
                program.name
            );
            return USAGE;
        }
    }
    if !a.at.is_empty() && a.from.is_none() {
        eprintln!(
            "error: --at changes parameters during the --from warm-up: give --from TIME too \
             (the rollouts start at TIME)"
        );
        return USAGE;
    }
    let from = a.from.unwrap_or(0.0);
    if let Some(c) = a.at.iter().find(|c| c.time >= from) {
        eprintln!(
            "error: --at {} s is not before --from {} s: --at changes the warm-up, which ends there",
            fmt_num(c.time),
            fmt_num(from)
        );
        return USAGE;
    }
    let changes = match crate::run::resolve_changes(&a.file, reg, &program, &a.compile, &a.at) {
        Ok(c) => c,
        Err(code) => return code,
    };
    let start = match a.from {
        Some(t) => match rollout::warm_up(&program, reg, t, &changes) {
            Ok(s) => Some(Arc::new(s)),
            Err(m) => {
                eprintln!("error: {m}");
                return USAGE;
            }
        },
        None => None,
    };
    // The rollouts compile with the warm-up's changes in force (in time order, as `--at`
    // applied them), then their own point's values.
    let mut compile = a.compile.clone();
    let mut at = a.at.clone();
    at.sort_by(|x, y| x.time.total_cmp(&y.time));
    compile.set.extend(at.into_iter().flat_map(|c| c.sets));
    let job = Job {
        start,
        file: a.file.clone(),
        compile,
        params: params
            .iter()
            .map(|p| (p.name.clone(), p.unit.clone()))
            .collect(),
        objective,
        duration,
        stop: Arc::new(AtomicBool::new(false)),
        trace,
        score_falls: a.score_falls,
    };
    // Every name must be one the compiler knows, before any rollout: the network must compile
    // with each parameter at the middle of its range, or (PI²) at its start (a value a kind
    // refuses elsewhere only fails those rollouts).
    let start: Vec<f64> = params.iter().map(Param::start).collect();
    if let Err(c) = compile_or_report(
        &a.file,
        reg,
        &a.compile.options_with(&job.overrides(&start)),
    ) {
        return c;
    }
    let dir = a
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join(&program.name).join("optimize"));
    let runs = a.repeat.max(1);
    let mut curves = Vec::new();
    for k in 0..runs {
        let (d, seed) = match runs {
            1 => (dir.clone(), a.seed),
            _ => (dir.join(format!("run{k}")), a.seed + k as u64),
        };
        match run(&a, &params, &job, reg, sign, &d, seed) {
            Ok((0, curve)) => curves.push(curve),
            Ok((code, _)) => return code,
            Err(e) => {
                eprintln!("error: {e}");
                return USAGE;
            }
        }
    }
    if runs > 1 {
        if let Err(e) = repeat::write(&dir, &a.file, &curves, curve_name(a.method)) {
            eprintln!("error: {e}");
            return USAGE;
        }
        println!(
            "{runs} runs (seeds {} to {}); learning curves: {}",
            a.seed,
            a.seed + runs as u64 - 1,
            dir.join("learning.png").display()
        );
    }
    0
}

/// What a run's learning curve shows, per iteration.
fn curve_name(m: Method_) -> &'static str {
    match m {
        Method_::Pso => "best so far",
        Method_::Em => "return of θ",
        Method_::Pi2 => "cost of θ",
    }
}

fn run(
    a: &OptimizeArgs,
    params: &[Param],
    job: &Job,
    reg: &Registry,
    sign: f64,
    dir: &std::path::Path,
    seed: u64,
) -> Result<(u8, Vec<f64>), String> {
    // Before the log exists: whoever sees the log may already press Ctrl-C.
    let stop = &job.stop;
    let _ = signal_hook::flag::register(signal_hook::consts::SIGINT, Arc::clone(stop));
    let heads: Vec<String> = params
        .iter()
        .map(|p| {
            if p.unit.is_empty() {
                p.name.clone()
            } else {
                format!("{} [{}]", p.name, p.unit)
            }
        })
        .collect();
    let bounds: Vec<(f64, f64)> = params.iter().filter_map(|p| p.range).collect();
    let (mut method, batch, second, what): (Box<dyn Method>, usize, &str, String) = match a.method {
        Method_::Pso => (
            Box::new(pso::Pso {
                swarm: pso::Swarm::new(
                    pso::Settings {
                        inertia: a.inertia.unwrap_or(0.7298),
                        c1: a.c1.unwrap_or(1.49618),
                        c2: a.c2.unwrap_or(1.49618),
                        particles: a.particles(),
                        seed,
                    },
                    bounds,
                ),
                sign,
                started: false,
            }),
            a.particles(),
            "particle",
            format!("{} particles (PSO)", a.particles()),
        ),
        Method_::Em => (
            Box::new(em::Em::new(
                em::Settings {
                    rollouts: a.rollouts_per_iteration(),
                    best: a.best(),
                    sigma: a.sigma(),
                    decay: a.sigma_decay(),
                    tol: a.tol(),
                    seed,
                },
                bounds,
            )),
            a.rollouts_per_iteration() + 1,
            "rollout",
            format!(
                "θ + {} perturbations (EM, K = {})",
                a.rollouts_per_iteration(),
                a.best()
            ),
        ),
        Method_::Pi2 => {
            let k = a.rollouts_per_iteration();
            let blocks = pi2_setup::blocks(params, &a.noise, &a.phase)?;
            (
                Box::new(pi2::Pi2::new(
                    pi2::Settings {
                        rollouts: k,
                        rho: a.rho.unwrap_or(0.01),
                        rho_end: a.rho_end.unwrap_or(1e-4),
                        rho_updates: a.rho_updates.unwrap_or(a.iterations * 2 / 3),
                        control_cost: a.control_cost.unwrap_or(0.0),
                        kp: a.kp.unwrap_or(500.0),
                        kd: a.kd.unwrap_or(50.0),
                        seed,
                    },
                    blocks,
                    params.iter().map(Param::start).collect(),
                )),
                k + 1,
                "rollout",
                format!("θ + {k} noisy rollouts (PI²-WG)"),
            )
        }
    };
    // What the log's objective values mean; `--resume` must continue the same objective.
    let scored = format!(
        "{} {}{}\n",
        if sign < 0.0 {
            "--maximize"
        } else {
            "--minimize"
        },
        a.maximize.as_ref().or(a.minimize.as_ref()).unwrap(),
        a.constraint
            .iter()
            .map(|c| format!(" --constraint {c}"))
            .collect::<String>()
            + &a.from.map_or(String::new(), |t| format!(" --from {t} s"))
            + &a.at
                .iter()
                .map(|c| {
                    let sets: Vec<_> = c.sets.iter().map(|(k, v)| format!("{k}={v}")).collect();
                    format!(" --at '{} s:{}'", c.time, sets.join(","))
                })
                .collect::<String>()
            + if a.score_falls { " --score-falls" } else { "" }
    );
    let scored_file = dir.join("objective.txt");
    let mut rec = if a.resume {
        let was = std::fs::read_to_string(&scored_file).unwrap_or_default();
        if was != scored {
            return Err(format!(
                "--resume: {} was scored by `{}`, not by `{}`",
                dir.join("rollouts.csv").display(),
                was.trim(),
                scored.trim()
            ));
        }
        let (mut rec, logged) = record::Record::resume(dir, &heads, second, sign, batch)?;
        // The method sees the logged iterations again: it must ask for the same points.
        for (k, it) in logged.iter().enumerate() {
            let (points, rolled) = (method.ask(), &it.rolled);
            if points != it.points {
                return Err(format!(
                    "--resume: iteration {k} of {} does not follow from these options and \
                     --seed: resume with the options it was started with",
                    dir.join("rollouts.csv").display()
                ));
            }
            let values = rec.iteration(&points, rolled)?;
            method.tell(&values, rolled);
            if let Some((n, v)) = method.extra() {
                rec.extra(n, v);
            }
        }
        rec.resumed();
        eprintln!(
            "resumed after {} iterations ({} rollouts) of {}",
            rec.iterations,
            rec.rollouts,
            dir.join("rollouts.csv").display()
        );
        rec
    } else {
        let rec = record::Record::create(dir, &heads, second, sign)?;
        std::fs::write(&scored_file, &scored)
            .map_err(|e| format!("{}: {e}", scored_file.display()))?;
        rec
    };
    let jobs = a
        .jobs
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
        .max(1);
    let backend: Box<dyn Rollouts + '_> = if jobs == 1 {
        Box::new(Sequential { job, reg })
    } else {
        Box::new(Threaded { job, reg, jobs })
    };
    let bar = if std::io::IsTerminal::is_terminal(&std::io::stderr()) {
        indicatif::ProgressBar::new((batch * a.iterations) as u64)
    } else {
        indicatif::ProgressBar::hidden()
    };
    let started = std::time::Instant::now();
    let mut converged = method.converged();
    for _ in rec.iterations..a.iterations {
        if stop.load(Ordering::Relaxed) || converged {
            break;
        }
        let points = method.ask();
        let rolled = backend.run(&points, &|| bar.inc(1));
        if stop.load(Ordering::Relaxed) {
            break; // an iteration cut short by Ctrl-C is not logged
        }
        let values = rec.iteration(&points, &rolled)?;
        method.tell(&values, &rolled);
        if let Some((n, v)) = method.extra() {
            rec.extra(n, v);
        }
        bar.set_message(format!(
            "best {}",
            fmt_num(rec.best.as_ref().map_or(f64::NAN, |b| b.1))
        ));
        if method.converged() {
            converged = true;
            break;
        }
    }
    bar.finish_and_clear();
    let curve = rec.curve();
    let (rollouts, failed, done_iterations) = (rec.rollouts, rec.failed, rec.iterations);
    let wall = started.elapsed().as_secs_f64();
    let Some((x, value)) = rec.best.clone() else {
        if stop.load(Ordering::Relaxed) {
            eprintln!("stopped by Ctrl-C before an iteration finished: no result");
            return Ok((130, curve));
        }
        eprintln!(
            "error: every one of {rollouts} rollouts failed (see {})",
            dir.join("rollouts.csv").display()
        );
        return Ok((INVALID, curve));
    };
    let objective = a.maximize.as_ref().or(a.minimize.as_ref()).unwrap();
    let best = rec.point(
        "best.yaml",
        &format!(
            "spinet optimize {}: {} {} = {} after {done_iterations} iterations of {what}",
            a.file.display(),
            if sign < 0.0 { "max" } else { "min" },
            match a.method {
                Method_::Pi2 => format!("cost {objective} + Σ q"),
                _ => objective.clone(),
            },
            fmt_num(value),
        ),
        &job.params,
        &x,
    )?;
    let method_name = match a.method {
        Method_::Pso => "PSO",
        Method_::Em => "EM",
        Method_::Pi2 => "PI²-WG",
    };
    let ylabel = match a.method {
        Method_::Pi2 => format!("cost: {objective} + Σ q"),
        _ => objective.clone(),
    };
    rec.chart(
        &format!("spinet optimize: {} ({method_name})", a.file.display()),
        &ylabel,
    )?;
    print!("{best}");
    if let Some(theta) = method.last() {
        let t = rec.point(
            "theta.yaml",
            &format!(
                "spinet optimize {} --method {}: θ after {done_iterations} updates{}",
                a.file.display(),
                a.method.name(),
                match (a.method, converged) {
                    (Method_::Pi2, _) => "",
                    (_, true) => " (converged)",
                    (_, false) => " (not converged)",
                }
            ),
            &job.params,
            theta,
        )?;
        print!("{t}");
    }
    println!(
        "{rollouts} rollouts ({failed} failed) in {wall:.1} s on {jobs} thread(s); written: {}",
        dir.display()
    );
    if stop.load(Ordering::Relaxed) {
        println!(
            "stopped by Ctrl-C after {done_iterations} iterations; the log keeps every rollout \
             of them"
        );
        return Ok((130, curve));
    }
    Ok((0, curve))
}
