//! The prescribed-load RNHM step on a moving wheelset, warm-started from step to step as the FMU
//! does (`Evaluator::guess_after`; a failed warm start repeated cold), against the tight solution
//! (`loadTolerance` 1e-9) of every step:
//!
//! ```sh
//! cargo run --release --example load_accuracy -- SCENARIO N both      # the largest differences
//! valgrind --tool=callgrind --callgrind-out-file=/dev/null \
//!     target/release/examples/load_accuracy SCENARIO N default         # instructions (no tight)
//! ```
//!
//! Scenarios (1 ms steps at 300 km/h, LMA on CHN60, RNHM, curved rigid slip):
//! * `bench` — the FMU benchmark's states (ws.y = 2 mm + 1 µm·(k mod 7), 73.5 kN per wheel);
//! * `hunting` — ws.y = 3 mm sin(2π 1.3 Hz t) with its velocity, yaw 1.5 mrad cos(…), the loads
//!   73.5 kN × (1 ± 3 % sin(2π 5 Hz t) ± 1 % sin(2π 17 Hz t)), the rails moving by 0.1–0.5 mm
//!   (ws.z and ws.roll following their vertical motion);
//! * `host` — `hunting` with ws.z and ws.roll as the vehicle run's hosts set them: the rails'
//!   vertical motion plus the last step's solution relative to them (`offset_z`, `offset_roll` of
//!   vehicle_host/src/cosim.rs), so that the inputs move with the solution a step late;
//! * `curve` — R 7000 m, ws.y from 4 to 7 mm and back over the run (tread to flange root), the
//!   loads 80 / 67 kN ± 2 %.
//!
//! `CASE` in the environment takes another of the FMU benchmark's load cases (default
//! `load_rnhm_curved`); `WHEEL_PROFILE` and `WHEEL_PROFILE_RIGHT` other wheel profiles. `both` prints the largest |difference| of each wheel's Fx, Fy, Fz (track frame, N) and of the
//! miss of each wheel's vertical force against its load; `dump FILE` writes every step's forces.

use fmi_host::bench_parameters;
use std::io::Write;
use wheel_rail_wear::boundary::config::{Evaluator, Guess, default_state};
use wheel_rail_wear::boundary::si::{WrwResult, WrwState};
use wheel_rail_wear::model::STATUS_NOT_CONVERGED;

fn state(scenario: &str, k: u64) -> WrwState {
    let mut st = default_state();
    let t = k as f64 * 1e-3;
    let tau = std::f64::consts::TAU;
    match scenario {
        "bench" => {
            st.y = 2e-3 + 1e-6 * (k % 7) as f64;
            st.z = -8e-5;
            st.vy = 0.01;
        }
        "hunting" => {
            let w = tau * 1.3;
            st.y = 3e-3 * (w * t).sin();
            st.vy = 3e-3 * w * (w * t).cos();
            st.yaw = 1.5e-3 * (w * t).cos();
            st.yaw_rate = -1.5e-3 * w * (w * t).sin();
            let a = 0.03 * (tau * 5.0 * t).sin();
            let b = 0.01 * (tau * 17.0 * t).sin();
            st.load = [73_500.0 * (1.0 + a + b), 73_500.0 * (1.0 - a + b)];
            st.rail[0].y = 1e-4 * (tau * 7.0 * t).sin();
            st.rail[1].y = -2e-4 * (tau * 3.0 * t).sin();
            st.rail[0].z = -1e-4 * (tau * 11.0 * t).sin().abs();
            st.rail[1].z = 5e-4 * (tau * 2.0 * t).sin();
            // the wheelset's z and roll follow the rails (as the vehicle host sets them)
            st.z = 0.5 * (st.rail[0].z + st.rail[1].z);
            st.roll = (st.rail[0].z - st.rail[1].z) / 1.5;
        }
        "curve" => {
            st.curvature = 1.0 / 7000.0;
            let s = (tau * 0.25 * t).sin();
            st.y = 4e-3 + 3e-3 * s * s;
            st.vy = 3e-3 * 2.0 * s * (tau * 0.25 * t).cos() * tau * 0.25;
            st.yaw = -1e-3;
            let a = 0.02 * (tau * 4.0 * t).sin();
            st.load = [80_000.0 * (1.0 + a), 67_000.0 * (1.0 - a)];
        }
        _ => panic!("unknown scenario {scenario}"),
    }
    st
}

/// One evaluation as the FMU makes it: warm, repeated cold if the warm one did not converge.
fn step(ev: &mut Evaluator, st: &WrwState, guess: &mut Option<Guess>) -> WrwResult {
    let mut used = *guess;
    let mut r = ev.evaluate(st, used).expect("evaluation");
    if used.is_some() && r.status & STATUS_NOT_CONVERGED != 0 {
        used = None;
        r = ev.evaluate(st, None).expect("evaluation");
    }
    *guess = ev.guess_after(st, &r, used.as_ref());
    r
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let scenario = args.get(1).map(String::as_str).unwrap_or("hunting");
    let n: u64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(1000);
    let what = args.get(3).map(String::as_str).unwrap_or("both");
    let case = std::env::var("CASE").unwrap_or_else(|_| "load_rnhm_curved".to_string());
    let mut p = bench_parameters(&case).expect("case");
    // WHEEL_PROFILE / WHEEL_PROFILE_RIGHT in the environment: other wheel profiles (a campaign's
    // worn wheels, by absolute path)
    if let Ok(w) = std::env::var("WHEEL_PROFILE") {
        p.wheel_profile = w;
    }
    if let Ok(w) = std::env::var("WHEEL_PROFILE_RIGHT") {
        p.wheel_profile_right = w;
    }
    let mut ev = Evaluator::new(&p, None).expect("model");
    let mut tight = {
        let mut q = p.clone();
        q.load_tolerance = 1e-9;
        Evaluator::new(&q, None).expect("model")
    };
    let mut dump = (what == "dump")
        .then(|| std::io::BufWriter::new(std::fs::File::create(&args[4]).expect("dump file")));
    let (mut g, mut gt) = (None, None);
    let mut worst = [[0.0f64; 4]; 2];
    let mut not_converged = 0;
    // `host`: the last solution relative to the rails (m, rad)
    let mut offset = (0.0f64, 0.0f64);
    for k in 0..n {
        let mut st = state(
            if scenario == "host" {
                "hunting"
            } else {
                scenario
            },
            k,
        );
        let (rail_z, cross_level) = (
            0.5 * (st.rail[0].z + st.rail[1].z),
            (st.rail[0].z - st.rail[1].z) / 1.5,
        );
        if scenario == "host" {
            st.z = rail_z + offset.0;
            st.roll = cross_level + offset.1;
        }
        let r = step(&mut ev, &st, &mut g);
        offset = (r.solved_z - rail_z, r.solved_roll - cross_level);
        if r.status & STATUS_NOT_CONVERGED != 0 {
            not_converged += 1;
        }
        if let Some(f) = dump.as_mut() {
            let w = &r.wheels;
            writeln!(
                f,
                "{k} {:.9} {:.9} {:.9} {:.9} {:.9} {:.9} {}",
                w[0].force[0],
                w[0].force[1],
                w[0].force[2],
                w[1].force[0],
                w[1].force[1],
                w[1].force[2],
                r.status
            )
            .unwrap();
        }
        if what != "both" {
            continue;
        }
        let rt = step(&mut tight, &st, &mut gt);
        for (i, w) in worst.iter_mut().enumerate() {
            for (c, wc) in w.iter_mut().take(3).enumerate() {
                let d = (r.wheels[i].force[c] - rt.wheels[i].force[c]).abs();
                *wc = wc.max(d);
            }
            let miss = (r.wheels[i].force[2] - st.load[i]).abs() / st.load[i];
            w[3] = w[3].max(miss);
        }
    }
    if what == "both" {
        for (i, w) in worst.iter().enumerate() {
            println!(
                "{scenario} wheel {i}: |dFx| {:.4} N, |dFy| {:.4} N, |dFz| {:.4} N against the tight solution; |Fz - load|/load {:.2e}",
                w[0], w[1], w[2], w[3]
            );
        }
    }
    println!("{scenario} {n} steps, {not_converged} not converged");
}
