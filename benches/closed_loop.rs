//! Closed-loop cost: one control step of the paper's case B (measurement noise, navigator,
//! the fuzzy controller, then 10 plant steps with motor lag and wheel noise), and a whole
//! 1000-seed-style run measured as simulated seconds per wall-clock second.
//! Run: `cargo bench --bench closed_loop`.
#![allow(
    missing_docs,
    reason = "criterion's macros generate undocumented items"
)]

use std::hint::black_box;
use std::time::Instant;

use criterion::{Criterion, criterion_group, criterion_main};
use fuzzydrive::controllers::{Fuzzy, PAPER};
use fuzzydrive::navigator::NavigatorConfig;
use fuzzydrive::scenario::{ROBOT, Scenario};
use fuzzydrive::sim::Simulation;

fn step(c: &mut Criterion) {
    let mut g = c.benchmark_group("closed_loop");
    let fresh = || {
        Simulation::try_new(
            ROBOT,
            Scenario::paper_case_b(1),
            NavigatorConfig::default(),
            Fuzzy::new(PAPER),
        )
        .expect("valid")
    };
    let mut sim = fresh();
    g.bench_function("step_f64", |b| {
        b.iter(|| {
            if sim.is_done() {
                sim = fresh();
            }
            black_box(sim.step())
        })
    });
    g.finish();

    // Simulated seconds per wall second over a whole run (printed; criterion measures time per
    // run, this turns it into the speed-up over real time).
    let t0 = Instant::now();
    let mut simulated = 0.0;
    for seed in 0..20 {
        let s = Simulation::try_new(
            ROBOT,
            Scenario::paper_case_b(seed),
            NavigatorConfig::default(),
            Fuzzy::new(PAPER),
        )
        .expect("valid")
        .run(|_| {});
        simulated += s.duration_s;
    }
    let wall = t0.elapsed().as_secs_f64();
    println!(
        "closed_loop/realtime_factor: {:.0} simulated seconds per wall second ({simulated:.0} s simulated in {wall:.3} s, one core)",
        simulated / wall
    );
}

criterion_group!(benches, step);
criterion_main!(benches);
