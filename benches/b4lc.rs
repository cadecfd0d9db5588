//! B4LC: one simulated second of the shipped walking network (networks/b4lc.yaml) on its
//! rapier3d plant at 1 kHz, against the rapier world alone stepping the same 21-DOF body under
//! the same joint torques (support/walk_second.rs), both from a snapshot 10 s into the walk.
//! The ratio is what the controller and the plant's sensing cost on top of the physics; 1 s /
//! time is the speed over real time (issue 15: ≥ 10×).

#[path = "support/walk_second.rs"]
mod walk_second;

use criterion::{criterion_group, criterion_main, Criterion};
use spinet_engine::Executor;
use spinet_sim::b4lc::{B4lc, JOINTS, NJ};
use walk_second::{bench_pair, input, registry, shipped, walk_and_record};

fn plant(e: &mut Executor, i: usize) -> &mut B4lc {
    e.module_mut::<B4lc>(i).expect("the b4lc module")
}

fn bench(c: &mut Criterion) {
    let reg = registry();
    let (program, robot) = shipped("b4lc.yaml", "b4lc", &reg);
    let tau: [_; NJ] =
        std::array::from_fn(|i| input(&program, robot, &format!("tau_{}", JOINTS[i].name)));
    let (start, torques, mut end) =
        walk_and_record(&program, &reg, 10.0, |e| tau.map(|s| e.get(s)));
    assert!(
        !plant(&mut end, robot).has_fallen(),
        "the benchmark walk fell"
    );
    bench_pair(
        c,
        "b4lc_one_simulated_second",
        10,
        &program,
        &reg,
        &start,
        &torques,
        |e, torques| {
            let p = plant(e, robot);
            for t in torques {
                p.drive(t);
            }
        },
    );
}

criterion_group!(benches, bench);
criterion_main!(benches);
