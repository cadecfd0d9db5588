//! B4LC: one simulated second of the shipped walking network (networks/b4lc.yaml) on its
//! rapier3d plant at 1 kHz, against a baseline measured in the same run: the rapier world alone
//! stepping the same 21-DOF body under the same joint torques (recorded from the walk and
//! replayed), with no network, no sensing and no gait bookkeeping. Both start from one executor
//! snapshot 10 s into the walk. The ratio is what the controller and the plant's sensing cost
//! on top of the physics; 1 s / time is the speed over real time (issue 15: ≥ 10×).

use criterion::{criterion_group, criterion_main, BatchSize, Criterion};
use spinet_engine::kind::Registry;
use spinet_engine::{compile_file, Executor, Options};
use spinet_sim::b4lc::{B4lc, JOINTS, NJ};
use std::time::Duration;

fn registry() -> Registry {
    let mut r = Registry::new();
    spinet_modules::register(&mut r);
    spinet_sim::register(&mut r);
    r
}

fn bench(c: &mut Criterion) {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/networks/b4lc.yaml");
    let reg = registry();
    let compiled = compile_file(path.as_ref(), &reg, &Options::default());
    let diag = compiled.render();
    let program = compiled
        .result
        .unwrap_or_else(|_| panic!("b4lc.yaml does not compile:\n{diag}"));
    let ticks = (1.0 / program.dt).round() as usize;
    let robot = program
        .modules
        .iter()
        .position(|m| m.kind == "b4lc")
        .expect("a b4lc plant");
    let m = &program.modules[robot];
    let tau: [_; NJ] = std::array::from_fn(|i| {
        let name = format!("tau_{}", JOINTS[i].name);
        m.inputs.iter().find(|(n, _)| *n == name).unwrap().1[0]
    });

    // Walk 10 s, snapshot, then record one second of joint torques.
    let mut exec = Executor::new(&program, &reg).unwrap();
    for _ in 0..10 * ticks {
        exec.tick();
    }
    let start = exec.snapshot();
    let mut torques = Vec::with_capacity(ticks);
    for _ in 0..ticks {
        exec.tick();
        torques.push(tau.map(|s| exec.get(s)));
    }
    fn plant(e: &mut Executor, i: usize) -> &mut B4lc {
        e.module_mut::<B4lc>(i).expect("the b4lc module")
    }
    assert!(
        !plant(&mut exec, robot).has_fallen(),
        "the benchmark walk fell"
    );
    let at_start = || {
        let mut e = Executor::new(&program, &reg).unwrap();
        e.restore(&start).unwrap();
        e
    };

    let mut g = c.benchmark_group("b4lc_one_simulated_second");
    g.sample_size(10).measurement_time(Duration::from_secs(30));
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
                let p = plant(&mut e, robot);
                for t in &torques {
                    p.drive(t);
                }
                e
            },
            BatchSize::PerIteration,
        )
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
