//! What benches/runbot.rs and benches/b4lc.rs share: one simulated second of a shipped walking
//! network on its plant, against a baseline measured in the same run — the plant's physics
//! alone under the same commands (recorded from the walk and replayed), with no network and no
//! sensing. Both start from one executor snapshot taken `warm_up` seconds into the walk.

use criterion::{BatchSize, Criterion};
use spinet_engine::kind::{Registry, Slot};
use spinet_engine::{compile_file, Executor, Options, Program, Snapshot};
use std::time::Duration;

pub fn registry() -> Registry {
    let mut r = Registry::new();
    spinet_modules::register(&mut r);
    spinet_sim::register(&mut r);
    r
}

/// `networks/<file>` compiled, and the index of its module of `kind` (the plant).
pub fn shipped(file: &str, kind: &str, reg: &Registry) -> (Program, usize) {
    let path = format!("{}/networks/{file}", env!("CARGO_MANIFEST_DIR"));
    let compiled = compile_file(path.as_ref(), reg, &Options::default());
    let diag = compiled.render();
    let program = compiled
        .result
        .unwrap_or_else(|_| panic!("{file} does not compile:\n{diag}"));
    let plant = program
        .modules
        .iter()
        .position(|m| m.kind == kind)
        .unwrap_or_else(|| panic!("no {kind} plant in {file}"));
    (program, plant)
}

/// The slot of the plant's input port `name`.
pub fn input(program: &Program, plant: usize, name: &str) -> Slot {
    let m = &program.modules[plant];
    m.inputs.iter().find(|(n, _)| n == name).unwrap().1[0]
}

/// The walk's state after `warm_up` s, the commands `record` reads in each tick of the second
/// after it, and the executor at the end of that second.
pub fn walk_and_record<T>(
    program: &Program,
    reg: &Registry,
    warm_up: f64,
    record: impl Fn(&Executor) -> T,
) -> (Snapshot, Vec<T>, Executor) {
    let ticks = (1.0 / program.dt).round() as usize;
    let mut exec = Executor::new(program, reg).unwrap();
    for _ in 0..(warm_up / program.dt).round() as usize {
        exec.tick();
    }
    let start = exec.snapshot();
    let mut commands = Vec::with_capacity(ticks);
    for _ in 0..ticks {
        exec.tick();
        commands.push(record(&exec));
    }
    (start, commands, exec)
}

/// The group's two benchmarks from `start`: `network_and_plant` ticks the executor for one
/// second; `rapier_world_only` hands the recorded commands to `replay` (the plant's physics).
#[allow(clippy::too_many_arguments)]
pub fn bench_pair<T>(
    c: &mut Criterion,
    group: &str,
    samples: usize,
    program: &Program,
    reg: &Registry,
    start: &Snapshot,
    commands: &[T],
    replay: impl Fn(&mut Executor, &[T]),
) {
    let ticks = commands.len();
    let at_start = || {
        let mut e = Executor::new(program, reg).unwrap();
        e.restore(start).unwrap();
        e
    };
    let mut g = c.benchmark_group(group);
    g.sample_size(samples)
        .measurement_time(Duration::from_secs(if samples < 20 { 30 } else { 20 }));
    g.bench_function("network_and_plant", |b| {
        b.iter_batched(
            at_start,
            |mut e| {
                for _ in 0..ticks {
                    e.tick();
                }
                e
            },
            BatchSize::PerIteration,
        )
    });
    g.bench_function("rapier_world_only", |b| {
        b.iter_batched(
            at_start,
            |mut e| {
                replay(&mut e, commands);
                e
            },
            BatchSize::PerIteration,
        )
    });
    g.finish();
}
