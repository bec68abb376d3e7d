//! A fixed FMU workload for instruction counting through the C ABI:
//! `valgrind --tool=callgrind --callgrind-out-file=/dev/null target/release/examples/fmi_step_count CASE N`
//! runs N steps (set ws.y and ws.vy, `fmi2DoStep`) of one instance; (I(2N) − I(N))/N is the
//! cost of one step without the set-up. CASE as in `benches/fmi_step.rs`
//! (`fmi_host::bench_case`).

use fmi_host::{Log, bench_instance, bench_step};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let name = args
        .get(1)
        .map(String::as_str)
        .unwrap_or("penetration_hertz_plane");
    let n: u64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(1000);
    let log = Log::default();
    let Some(c) = bench_instance(name, &log) else {
        eprintln!(
            "unknown case {name}, or it does not initialise: {:?}",
            log.lock().unwrap()
        );
        std::process::exit(2);
    };
    for k in 0..n {
        let s = bench_step(&c, k, k as f64 * 1e-3);
        assert!(s <= 1, "{:?}", log.lock().unwrap().last());
    }
    drop(c);
    println!("{name} {n} steps");
}
