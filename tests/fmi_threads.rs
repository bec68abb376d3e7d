//! Concurrency (issue 6, item 5): N instances stepped concurrently on N threads give the same
//! results, to the bit, as the same instances stepped serially (round-robin on one thread), with
//! FMI 2.0 and FMI 3.0 instances of the one library side by side; one instance's error (a NaN
//! input in the middle of the run) leaves the others untouched.
use std::sync::Barrier;

mod fmi_support;
use fmi_host::fmi3::Fmu3;
use fmi_support::*;

/// One instance of either version.
enum Any<'a> {
    Two(Fmu<'a>),
    Three(Fmu3<'a>),
}

/// (FMI 3.0?, normalMode, contactModel, ws.y amplitude)
const CASES: &[(bool, i32, i32, f64)] = &[
    (false, 1, 1, 3e-3),
    (true, 1, 1, 3e-3),
    (false, 2, 3, 2e-3),
    (true, 2, 3, 2e-3),
    (false, 1, 2, -4e-3),
    (true, 2, 1, 5e-3),
];
const STEPS: usize = 24;
/// The instance that fails, and at which step.
const FAILING: usize = 2;
const FAIL_AT: usize = 9;

impl<'a> Any<'a> {
    fn new(case: usize, log: &'a Log) -> Any<'a> {
        let (three, mode, model, _) = CASES[case];
        if three {
            let c = Fmu3::new("t", log);
            assert_eq!(c.set_enums(&[(3103, mode as i64), (3101, model as i64)]), 0);
            assert_eq!(c.set_f64(&[(102, -8e-5), (14, 1e5)]), 0);
            assert_eq!(c.initialise(), 0, "{}", messages(log));
            Any::Three(c)
        } else {
            let c = Fmu::new("t", log);
            assert_eq!(c.set_ints(&[(3103, mode), (3101, model)]), 0);
            assert_eq!(c.set_reals(&[(102, -8e-5), (14, 1e5)]), 0);
            assert_eq!(c.initialise(), 0, "{}", messages(log));
            Any::Two(c)
        }
    }

    /// Step k: set ws.y (NaN at the failing step), step, read the outputs; the statuses and
    /// the values' bits appended to `out`.
    fn step(&self, case: usize, k: usize, fail: bool, out: &mut Vec<u64>) {
        let t = k as f64 * 1e-3;
        let y = if fail && k == FAIL_AT {
            f64::NAN
        } else {
            CASES[case].3 * (t * 11.0).sin()
        };
        let vrs = [1001u32, 1002, 1101, 2002, 200, 12100, 22150];
        match self {
            Any::Two(c) => {
                out.push(c.set_reals(&[(101, y)]) as u64);
                out.push(c.do_step(t, 1e-3) as u64);
                let (s, x) = c.get_reals(&vrs);
                out.push(s as u64);
                out.extend(x.iter().map(|v| v.to_bits()));
            }
            Any::Three(c) => {
                out.push(c.set_f64(&[(101, y)]) as u64);
                out.push(c.do_step(t, 1e-3).0 as u64);
                // the same values: 12100 and 22150 are elements of the depth arrays in FMI 2.0
                let (s, x) = c.get_f64(&[1001, 1002, 1101, 2002, 200, 12000, 22000], 5 + 2 * 201);
                out.push(s as u64);
                out.extend(x[..5].iter().map(|v| v.to_bits()));
                out.push(x[5 + 99].to_bits());
                out.push(x[5 + 201 + 149].to_bits());
            }
        }
    }
}

fn logs() -> Vec<Log> {
    (0..CASES.len()).map(|_| Log::default()).collect()
}

/// Every instance stepped round-robin on this thread.
fn serial(fail: bool) -> Vec<Vec<u64>> {
    let logs = logs();
    let inst: Vec<Any> = (0..CASES.len()).map(|i| Any::new(i, &logs[i])).collect();
    let mut out = vec![Vec::new(); CASES.len()];
    for k in 0..STEPS {
        for (i, c) in inst.iter().enumerate() {
            c.step(i, k, fail && i == FAILING, &mut out[i]);
        }
    }
    out
}

/// Each instance on its own thread, the threads released together at every step.
fn concurrent(fail: bool) -> Vec<Vec<u64>> {
    let barrier = Barrier::new(CASES.len());
    std::thread::scope(|s| {
        let hs: Vec<_> = (0..CASES.len())
            .map(|i| {
                let barrier = &barrier;
                s.spawn(move || {
                    let log = Log::default();
                    let c = Any::new(i, &log);
                    let mut out = Vec::new();
                    for k in 0..STEPS {
                        barrier.wait();
                        c.step(i, k, fail && i == FAILING, &mut out);
                    }
                    out
                })
            })
            .collect();
        hs.into_iter().map(|h| h.join().unwrap()).collect()
    })
}

#[test]
fn concurrent_instances_equal_serial_ones_and_an_error_stays_local() {
    let clean = serial(false);
    assert_eq!(concurrent(false), clean, "threads vs serial, no error");
    let failing = serial(true);
    assert_eq!(
        concurrent(true),
        failing,
        "threads vs serial, one instance fails"
    );
    for i in 0..CASES.len() {
        if i == FAILING {
            // the failing instance: its set of NaN is accepted, the step refused, and every
            // step after it refused too (Error state)
            assert_ne!(failing[i], clean[i]);
            let per_step = failing[i].len() / STEPS;
            let step = |k: usize| &failing[i][k * per_step..(k + 1) * per_step];
            assert_eq!(step(FAIL_AT)[1], 3, "the NaN step is an error");
            assert!((FAIL_AT + 1..STEPS).all(|k| step(k)[1] == 3));
        } else {
            assert_eq!(failing[i], clean[i], "instance {i} untouched by the error");
        }
    }
    // the cases differ: the comparison is not between equal runs
    assert_ne!(clean[0], clean[2]);
    assert_eq!(
        clean[0][3..8],
        clean[1][3..8],
        "FMI 2.0 and 3.0 of one case agree"
    );
}
