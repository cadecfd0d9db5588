//! RunBot: one simulated second of the shipped network walking the rapier plant, against the
//! rapier world alone stepping the same bodies, joints and contacts under the same motor
//! commands (support/walk_second.rs), both from a snapshot 2 s into the walk. The ratio is
//! what the controller and the plant's sensing cost on top of the physics; 1 s / time is the
//! speed over real time (target: ≥ 100×).

#[path = "support/walk_second.rs"]
mod walk_second;

use criterion::{criterion_group, criterion_main, Criterion};
use spinet_engine::Executor;
use spinet_sim::runbot::RunBot;
use walk_second::{bench_pair, input, registry, shipped, walk_and_record};

fn bot(e: &mut Executor, i: usize) -> &mut RunBot {
    e.module_mut::<RunBot>(i).expect("the runbot module")
}

fn bench(c: &mut Criterion) {
    let reg = registry();
    let (program, robot) = shipped("runbot.yaml", "runbot", &reg);
    let volts = ["v_hip_l", "v_hip_r", "v_knee_l", "v_knee_r"].map(|p| input(&program, robot, p));
    let (start, commands, mut end) =
        walk_and_record(&program, &reg, 2.0, |e| volts.map(|s| e.get(s)));
    assert!(
        !bot(&mut end, robot).has_fallen(),
        "the benchmark walk fell"
    );
    bench_pair(
        c,
        "runbot_one_simulated_second",
        20,
        &program,
        &reg,
        &start,
        &commands,
        |e, commands| {
            let p = bot(e, robot);
            for v in commands {
                p.drive(*v);
            }
        },
    );
}

criterion_group!(benches, bench);
criterion_main!(benches);
