//! One `fmi2DoStep` of one instance through the C ABI (the exported functions, as an importer
//! calls them): the inputs change every step (lateral shift and velocity), so each step evaluates
//! both wheels, and accumulates their wear (the wear outputs included). `cargo bench --bench
//! fmi_step`; instruction counts: `examples/fmi_step_count.rs` under callgrind
//! (docs/performance.md). `evaluate` is the core's evaluation behind a step with the wear laws on
//! and off (`Evaluator::set_wear_enabled`): the contact step alone, and with the core's wear.

use fmi_host::{Log, bench_instance, bench_parameters, bench_state, bench_step};
use wheel_rail_wear::boundary::config::{Evaluator, Guess};

fn main() {
    divan::main();
}

#[divan::bench(
    args = [
        "penetration_hertz_plane",
        "penetration_hertz_curved",
        "penetration_rnhm_curved",
        "load_hertz_curved",
        "load_free_rolling_hertz_curved",
        "load_rnhm_curved",
    ],
    sample_count = 60
)]
fn do_step(bencher: divan::Bencher, name: &str) {
    let log = Log::default();
    let c = bench_instance(name, &log).expect("the benchmark instance");
    let mut k = 0u64;
    bencher.bench_local(|| {
        k += 1;
        let s = bench_step(&c, k, (k - 1) as f64 * 1e-3);
        assert!(s <= 1, "{:?}", log.lock().unwrap().last());
    });
    drop(c);
}

#[divan::bench(
    args = [
        ("penetration_hertz_plane", true),
        ("penetration_hertz_plane", false),
        ("penetration_rnhm_curved", true),
        ("penetration_rnhm_curved", false),
    ],
    sample_count = 60
)]
fn evaluate(bencher: divan::Bencher, (name, wear): (&str, bool)) {
    let p = bench_parameters(name).expect("a benchmark case");
    let mut ev = Evaluator::new(&p, None).expect("the benchmark case's model");
    ev.set_wear_enabled(wear);
    let mut guess: Option<Guess> = None;
    let mut k = 0u64;
    bencher.bench_local(|| {
        k += 1;
        let st = bench_state(k);
        let r = ev.evaluate(&st, guess).expect("an accepted state");
        guess = ev.guess_after(&st, &r, guess.as_ref());
        r.wheels[0].force[2]
    });
}
