//! The cost of the wear in an FMU step, for instruction counting under callgrind:
//! `valgrind --tool=callgrind --callgrind-out-file=/dev/null target/release/examples/fmi_wear_cost WHAT CASE N`
//! runs N evaluations of the benchmark case CASE (`fmi_host::bench_case`, the
//! states of `bench_state`, as the FMU benchmark steps) with WHAT =
//! `evaluate` (the core's evaluation behind a step, wear on) or `evaluate-nowear` (the wear laws
//! off: the contact step alone). (I(2N) − I(N))/N is the cost of one. The FMU step itself:
//! `examples/fmi_step_count.rs`; its wear functions with `--toggle-collect` (docs/performance.md).

use fmi_host::{bench_parameters, bench_state};
use wheel_rail_wear::boundary::config::{Evaluator, Guess};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let what = args.get(1).map(String::as_str).unwrap_or("evaluate");
    let name = args
        .get(2)
        .map(String::as_str)
        .unwrap_or("penetration_hertz_plane");
    let n: u64 = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(1000);
    let Some(p) = bench_parameters(name) else {
        eprintln!("unknown case {name}");
        std::process::exit(2);
    };
    let mut ev = match Evaluator::new(&p, None) {
        Ok(e) => e,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    };
    match what {
        "evaluate" => {}
        "evaluate-nowear" => ev.set_wear_enabled(false),
        _ => {
            eprintln!("WHAT is evaluate or evaluate-nowear, not {what}");
            std::process::exit(2);
        }
    }
    let mut guess: Option<Guess> = None;
    let mut acc = 0.0;
    for k in 0..n {
        let st = bench_state(k);
        match ev.evaluate(&st, guess) {
            Ok(r) => {
                acc += r.wheels[0].force[2];
                guess = ev.guess_after(&st, &r, guess.as_ref());
            }
            Err(e) => {
                eprintln!("{}", e.message(false));
                std::process::exit(1);
            }
        }
    }
    println!("{what} {name} {n} evaluations ({acc:.3})");
}
