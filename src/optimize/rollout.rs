//! One rollout: the network compiled with a point's parameter values, run for the given time
//! from its start, scored by the objective. Rollouts go through [`Rollouts`], so that a backend
//! that runs them elsewhere (other machines) can replace the two here.
//!
//! Each rollout compiles the file with the point's values as `--set` overrides: any parameter
//! can be optimised, bindable or not (a body dimension, a template argument), and a value a
//! kind refuses fails that rollout with the compiler's message. Compiling is milliseconds
//! against seconds of simulation.

use super::objective::Objective;
use crate::cli::{fall_flags, Compile};
use crate::run::{apply_due, Change};
use spinet_engine::kind::Registry;
use spinet_engine::{compile_file, Executor, Program, Snapshot};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

/// What is optimised and how a rollout is scored.
pub struct Job {
    pub file: PathBuf,
    pub compile: Compile,
    /// Parameter names and the units their values are written in.
    pub params: Vec<(String, String)>,
    pub objective: Objective,
    /// Simulated time of a rollout.
    pub duration: f64,
    /// The state every rollout starts from (`--from`), else a fresh executor's.
    pub start: Option<Arc<Snapshot>>,
    /// Set by Ctrl-C: running rollouts end at their next look (every 100 ticks).
    pub stop: Arc<AtomicBool>,
    /// What PI² records per time step (None for PSO and EM).
    pub trace: Option<TraceSpec>,
    /// EM's `--score-falls`: a fall ends the rollout, scored by the objective at that tick.
    pub score_falls: bool,
}

/// Per-time-step records of a rollout for PI²: the integral of a cost-rate signal over each
/// time step, and the phase s (with ṡ) of each phase signal at the step's end.
#[derive(Clone, Debug)]
pub struct TraceSpec {
    pub cost_rate: Option<String>,
    pub phases: Vec<String>,
    /// Ticks per time step.
    pub step_ticks: u64,
    /// What a fall costs: spread over the rollout's time steps, the steps after the fall pay
    /// it (so a later fall is cheaper).
    pub fall_cost: f64,
}

/// What a rollout recorded for PI²: terminal cost φ, cost q_i of each time step, and each
/// phase signal's (s, ṡ) per time step.
#[derive(Clone, Debug, PartialEq)]
pub struct Trace {
    pub phi: f64,
    pub q: Vec<f64>,
    pub phases: Vec<Vec<(f64, f64)>>,
}

/// A rollout's outcome and, for PI², its trace (also of a rollout that fell).
#[derive(Clone, Debug)]
pub struct Rolled {
    pub outcome: Outcome,
    pub trace: Option<Trace>,
}

/// A rollout's result: the objective's value, or why the rollout failed.
#[derive(Clone, Debug, PartialEq)]
pub enum Outcome {
    Scored(f64),
    Failed(String),
}

impl Job {
    /// The `--set` overrides of a point.
    pub fn overrides(&self, x: &[f64]) -> Vec<(String, String)> {
        self.params
            .iter()
            .zip(x)
            .map(|((n, u), v)| (n.clone(), format!("{v:?} {u}").trim().to_string()))
            .collect()
    }

    /// Run one point. Falls, non-finite objectives, refused values and panics are failures.
    /// With a trace, the outcome's value is the rollout's whole cost φ + Σ q_i.
    pub fn rollout(&self, reg: &Registry, x: &[f64]) -> Rolled {
        let mut trace = None;
        let outcome =
            match catch_unwind(AssertUnwindSafe(|| self.rollout_inner(reg, x, &mut trace))) {
                Ok(Ok(v)) if v.is_finite() => Outcome::Scored(v),
                Ok(Ok(v)) => Outcome::Failed(format!("the objective is {v}")),
                Ok(Err(m)) => Outcome::Failed(m),
                Err(_) => Outcome::Failed("the rollout panicked".into()),
            };
        // Only a fall keeps its trace: anything else failed for reasons PI² cannot weigh.
        let keep = match &outcome {
            Outcome::Scored(_) => true,
            Outcome::Failed(m) => m.starts_with("fell"),
        };
        Rolled {
            outcome,
            trace: trace.filter(|t: &Trace| keep && t.phi.is_finite()),
        }
    }

    fn rollout_inner(
        &self,
        reg: &Registry,
        x: &[f64],
        trace: &mut Option<Trace>,
    ) -> Result<f64, String> {
        let opts = self.compile.options_with(&self.overrides(x));
        let c = compile_file(&self.file, reg, &opts);
        let program = match c.result {
            Ok(p) => p,
            Err(_) => return Err(first_line(&c.render())),
        };
        let mut exec = Executor::new(&program, reg)?;
        if let Some(snap) = &self.start {
            exec.restore(snap).map_err(|e| format!("--from: {e}"))?;
            // The snapshot's slots hold the warm-up's parameters: this rollout's own values
            // (its compiled program's) go back into every bindable parameter's slot.
            for p in &program.params {
                exec.set(p.slot, program.arena[p.slot as usize]);
            }
        }
        let fallen = fall_flags(&program, reg);
        let ticks = (self.duration / program.dt).round() as u64;
        let mut rec = match &self.trace {
            Some(spec) => Some(Recorder::new(spec, &program, ticks)?),
            None => None,
        };
        for k in 0..ticks {
            exec.tick();
            if let Some(r) = rec.as_mut() {
                r.tick(&exec, program.dt);
            }
            if k % 100 == 99 {
                let fell = fallen.iter().any(|&s| exec.get(s) > 0.5);
                if fell && self.score_falls {
                    return self.objective.value(&program, &exec);
                }
                if fell {
                    *trace = rec.map(|r| r.fell(ticks, self.trace.as_ref().unwrap().fall_cost));
                    return Err(format!("fell at {:.2} s", (k + 1) as f64 * program.dt));
                }
                if self.stop.load(Ordering::Relaxed) {
                    return Err("stopped".into());
                }
            }
        }
        if !self.score_falls && fallen.iter().any(|&s| exec.get(s) > 0.5) {
            *trace = rec.map(|r| r.fell(ticks, self.trace.as_ref().unwrap().fall_cost));
            return Err("fell".into());
        }
        let phi = self.objective.value(&program, &exec)?;
        Ok(match rec {
            Some(r) => {
                let t = r.finish(phi);
                let total = t.phi + t.q.iter().sum::<f64>();
                *trace = Some(t);
                total
            }
            None => phi,
        })
    }
}

/// The state at `time` of `program` run from its start, with the `--at` changes made at
/// their ticks: where `--from` rollouts begin.
pub fn warm_up(
    program: &Program,
    reg: &Registry,
    time: f64,
    changes: &[Change],
) -> Result<Snapshot, String> {
    let mut exec = Executor::new(program, reg)?;
    let fallen = fall_flags(program, reg);
    let mut next = 0;
    for k in 0..(time / program.dt).round() as u64 {
        apply_due(changes, &mut next, k, &mut exec);
        exec.tick();
        if k % 100 == 99 && fallen.iter().any(|&s| exec.get(s) > 0.5) {
            return Err(format!(
                "--from: the network fell at {:.2} s, before the rollouts' start",
                (k + 1) as f64 * program.dt
            ));
        }
    }
    if fallen.iter().any(|&s| exec.get(s) > 0.5) {
        return Err("--from: the network has fallen at the rollouts' start".into());
    }
    Ok(exec.snapshot())
}

/// Records a PI² trace while a rollout runs: nothing allocated per tick (the vectors are
/// reserved for the whole rollout).
struct Recorder {
    cost: Option<spinet_engine::kind::Slot>,
    phases: Vec<spinet_engine::kind::Slot>,
    step_ticks: u64,
    tick: u64,
    acc: f64,
    /// Each phase signal's value at the previous tick and its last good rate.
    prev: Vec<(f64, f64)>,
    q: Vec<f64>,
    out: Vec<Vec<(f64, f64)>>,
}

impl Recorder {
    fn new(spec: &TraceSpec, program: &Program, ticks: u64) -> Result<Recorder, String> {
        let steps = (ticks / spec.step_ticks.max(1)) as usize + 1;
        let find = |n: &str| {
            program
                .signal(n)
                .ok_or_else(|| format!("no signal `{n}` in the compiled network"))
        };
        Ok(Recorder {
            cost: spec.cost_rate.as_deref().map(find).transpose()?,
            phases: spec
                .phases
                .iter()
                .map(|n| find(n))
                .collect::<Result<_, _>>()?,
            step_ticks: spec.step_ticks.max(1),
            tick: 0,
            acc: 0.0,
            prev: vec![(f64::NAN, 0.0); spec.phases.len()],
            q: Vec::with_capacity(steps),
            out: vec![Vec::with_capacity(steps); spec.phases.len()],
        })
    }

    fn tick(&mut self, exec: &Executor, dt: f64) {
        if let Some(c) = self.cost {
            self.acc += exec.get(c) * dt;
        }
        self.tick += 1;
        let end = self.tick % self.step_ticks == 0;
        for (k, &p) in self.phases.iter().enumerate() {
            let s = exec.get(p);
            let (last, rate) = self.prev[k];
            // A leg swap resets s: keep the rate of the tick before.
            let ds = (s - last) / dt;
            let rate = if (s - last).abs() < 0.5 { ds } else { rate };
            self.prev[k] = (s, rate);
            if end {
                self.out[k].push((s, rate));
            }
        }
        if end {
            self.q.push(self.acc);
            self.acc = 0.0;
        }
    }

    /// The trace of a rollout that fell: the time steps it did not walk cost `fall_cost`
    /// spread evenly over the whole rollout's steps (so a later fall costs less), with no
    /// phase (M = 0 there).
    fn fell(mut self, ticks: u64, fall_cost: f64) -> Trace {
        let steps = (ticks / self.step_ticks) as usize;
        let each = fall_cost / steps.max(1) as f64;
        if self.acc != 0.0 {
            self.q.push(self.acc);
        }
        while self.q.len() < steps {
            self.q.push(each);
        }
        self.finish(0.0)
    }

    fn finish(self, phi: f64) -> Trace {
        Trace {
            phi,
            q: self.q,
            phases: self.out,
        }
    }
}

fn first_line(s: &str) -> String {
    let l = s.lines().next().unwrap_or("did not compile");
    l.strip_prefix("error: ").unwrap_or(l).to_string()
}

/// Runs a batch of points and returns their outcomes in the points' order.
pub trait Rollouts {
    fn run(&self, points: &[Vec<f64>], done: &(dyn Fn() + Sync)) -> Vec<Rolled>;
}

/// One after the other, on this thread.
pub struct Sequential<'a> {
    pub job: &'a Job,
    pub reg: &'a Registry,
}

impl Rollouts for Sequential<'_> {
    fn run(&self, points: &[Vec<f64>], done: &(dyn Fn() + Sync)) -> Vec<Rolled> {
        points
            .iter()
            .map(|x| {
                let o = self.job.rollout(self.reg, x);
                done();
                o
            })
            .collect()
    }
}

/// On `jobs` threads, each taking the next point; the order of the results is the points'.
pub struct Threaded<'a> {
    pub job: &'a Job,
    pub reg: &'a Registry,
    pub jobs: usize,
}

impl Rollouts for Threaded<'_> {
    fn run(&self, points: &[Vec<f64>], done: &(dyn Fn() + Sync)) -> Vec<Rolled> {
        let next = AtomicUsize::new(0);
        let out: Mutex<Vec<Option<Rolled>>> = Mutex::new(vec![None; points.len()]);
        std::thread::scope(|s| {
            for _ in 0..self.jobs.min(points.len()) {
                s.spawn(|| loop {
                    let k = next.fetch_add(1, Ordering::Relaxed);
                    let Some(x) = points.get(k) else { break };
                    let o = self.job.rollout(self.reg, x);
                    out.lock().unwrap()[k] = Some(o);
                    done();
                });
            }
        });
        out.into_inner()
            .unwrap()
            .into_iter()
            .map(|o| {
                o.unwrap_or_else(|| Rolled {
                    outcome: Outcome::Failed("not run".into()),
                    trace: None,
                })
            })
            .collect()
    }
}
