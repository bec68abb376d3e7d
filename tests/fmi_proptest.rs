//! Hostile input (issue 6, item 7), property-based: random FMI 2.0 and FMI 3.0 call sequences
//! with random values — NaN, ±Inf, huge, negative, out-of-range enumerations, NULL pointers,
//! zero, negative and non-finite step sizes, a current time off by a little (accepted: the
//! documented relative tolerance 1e-9) or by more (refused), corrupted serialisations, wrong
//! nValues — and random bytes into every profile reader. The properties: only defined statuses
//! come back, no panic is caught at the boundary (none is logged), nothing crashes, and an
//! instance, whatever the sequence left it in, works again after fmi2Reset / fmi3Reset.
//!
//! Failing cases are kept in `proptest-regressions/fmi_proptest.txt` and replayed first.
use std::ffi::{CString, c_char};
use std::ptr;

use proptest::prelude::*;
use proptest::test_runner::{Config, FileFailurePersistence};

mod fmi_support;
use fmi_host::fmi3::Fmu3;
use fmi_support::*;
use wheel_rail_wear::boundary::variables::{WEAR_POINTS, WearArray, array_vr, variables};
use wheel_rail_wear::fmi3::export::*;
use wheel_rail_wear::profile::ProfileKind;
use wheel_rail_wear::profile::readers::{ProfileFormat, parse_profile};

/// The relative tolerance on `currentCommunicationPoint` (src/fmu/instance.rs, docs/fmu.md).
const TIME_TOLERANCE: f64 = 1e-9;

fn config(cases: u32) -> Config {
    Config {
        cases,
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct(
            "proptest-regressions/fmi_proptest.txt",
        ))),
        ..Config::default()
    }
}

/// Hostile and plausible Reals.
fn real() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(1e300),
        Just(-1e300),
        Just(0.0),
        Just(-0.0),
        Just(f64::MIN_POSITIVE),
        any::<f64>(),
        -1e-2..1e-2f64,
        -100.0..100.0f64,
        1e4..2e5f64,
    ]
}

/// Value references: the table's, FMI 3.0's arrays, and arbitrary numbers.
fn vr() -> impl Strategy<Value = u32> {
    let table: Vec<u32> = variables().iter().map(|v| v.vr).collect();
    prop_oneof![
        4 => proptest::sample::select(table),
        1 => proptest::sample::select(vec![
            array_vr(0, WearArray::Depth, 0),
            array_vr(1, WearArray::Grid, 0),
            0,
            u32::MAX
        ]),
        1 => any::<u32>(),
    ]
}

/// How far `currentCommunicationPoint` is from the FMU's time.
#[derive(Debug, Clone, Copy)]
enum Drift {
    /// Exactly the FMU's time.
    None,
    /// Off by a relative 1e-12: accepted.
    Tiny(bool),
    /// Off by a relative 1e-6 (and at least 1e-6 s): refused.
    Large(bool),
    /// Any number.
    Any(f64),
}

fn drift() -> impl Strategy<Value = Drift> {
    prop_oneof![
        3 => Just(Drift::None),
        1 => any::<bool>().prop_map(Drift::Tiny),
        1 => any::<bool>().prop_map(Drift::Large),
        1 => real().prop_map(Drift::Any),
    ]
}

impl Drift {
    fn apply(self, t: f64) -> f64 {
        let sign = |up: bool| if up { 1.0 } else { -1.0 };
        match self {
            Drift::None => t,
            Drift::Tiny(up) => t + sign(up) * 1e-3 * TIME_TOLERANCE * t.abs().max(1.0),
            Drift::Large(up) => t + sign(up) * 1e3 * TIME_TOLERANCE * t.abs().max(1.0),
            Drift::Any(x) => x,
        }
    }
}

/// One call.
#[derive(Debug, Clone)]
enum Op {
    SetReal(Vec<(u32, f64)>),
    SetInt(Vec<(u32, i64)>),
    SetString(u32, Option<String>),
    Get(Vec<u32>, i64),
    GetNull,
    SetNull,
    Setup(f64, Option<f64>),
    EnterInit,
    ExitInit,
    Step(Drift, f64),
    Terminate,
    Reset,
    SaveState,
    RestoreState,
    Serialise(Option<usize>),
    Debug(bool, Option<String>),
    Unsupported,
}

fn op() -> impl Strategy<Value = Op> {
    let step = prop_oneof![
        4 => Just(1e-3),
        1 => Just(0.0),
        1 => Just(-1e-3),
        1 => real(),
    ];
    let enum_value = prop_oneof![
        0i64..6,
        Just(-1),
        Just(i64::MAX),
        Just(i32::MIN as i64),
        any::<i64>()
    ];
    let name = prop_oneof![
        Just("LMA".to_string()),
        Just("S1002".to_string()),
        Just("CHN60".to_string()),
        Just(String::new()),
        Just("/nonexistent/profile.txt".to_string()),
        "[ -~]{0,12}",
    ];
    prop_oneof![
        6 => proptest::collection::vec((vr(), real()), 1..4).prop_map(Op::SetReal),
        3 => proptest::collection::vec(
            (proptest::sample::select(vec![3101u32, 3102, 3103, 3104, 3105, 3106, 3107, 3108, 3109, 3110, 3001, 3002, 3201]), enum_value),
            1..3
        ).prop_map(Op::SetInt),
        1 => (proptest::sample::select(vec![4001u32, 4002, 4003, 4004, 7]), proptest::option::weighted(0.9, name))
            .prop_map(|(v, s)| Op::SetString(v, s)),
        3 => (proptest::collection::vec(vr(), 0..4), -2i64..3).prop_map(|(v, k)| Op::Get(v, k)),
        1 => Just(Op::GetNull),
        1 => Just(Op::SetNull),
        1 => (real(), proptest::option::of(real())).prop_map(|(a, b)| Op::Setup(a, b)),
        2 => Just(Op::EnterInit),
        2 => Just(Op::ExitInit),
        8 => (drift(), step).prop_map(|(d, h)| Op::Step(d, h)),
        1 => Just(Op::Terminate),
        1 => Just(Op::Reset),
        1 => Just(Op::SaveState),
        1 => Just(Op::RestoreState),
        1 => proptest::option::of(0usize..4000).prop_map(Op::Serialise),
        1 => (any::<bool>(), proptest::option::of(prop_oneof![
            Just("logAll".to_string()), Just("logEvents".to_string()), Just("nonsense".to_string())
        ])).prop_map(|(on, c)| Op::Debug(on, c)),
        1 => Just(Op::Unsupported),
    ]
}

/// A sequence that starts the way importers do (most of the time) and then goes anywhere.
fn sequence() -> impl Strategy<Value = Vec<Op>> {
    (any::<bool>(), proptest::collection::vec(op(), 1..28)).prop_map(|(init, mut ops)| {
        if init {
            // penetration + Hertz keeps the cases fast; later ops may change it
            ops.splice(
                0..0,
                [
                    Op::SetInt(vec![(3103, 1), (3101, 1)]),
                    Op::SetReal(vec![(102, -8e-5)]),
                    Op::Setup(0.0, None),
                    Op::EnterInit,
                    Op::ExitInit,
                ],
            );
        }
        ops
    })
}

/// What a run of a sequence found wrong, if anything.
fn check(statuses: &[(String, i32)], log: &Log) -> Result<(), TestCaseError> {
    for (what, s) in statuses {
        prop_assert!((0..=3).contains(s), "{what} returned status {s}");
    }
    let m = messages(log);
    prop_assert!(!m.contains("panic"), "a panic was caught: {m}");
    Ok(())
}

/// Run `ops` on an FMI 2.0 instance; the statuses seen (by call).
fn run_fmi2(c: &Fmu, ops: &[Op]) -> Result<Vec<(String, i32)>, TestCaseError> {
    let mut out = Vec::new();
    let mut saved: ptr::NonNull<std::ffi::c_void> = ptr::NonNull::dangling();
    let mut have_state = false;
    let raw = c.raw();
    // SAFETY: a live instance; every pointer passed is valid or NULL with the count the
    // standard allows (NULL with a count > 0 is what is being tested, and the FMU checks it).
    unsafe {
        use wheel_rail_wear::fmi2::export::*;
        for op in ops {
            let (what, s) = match op {
                Op::SetReal(v) => ("SetReal", c.set_reals(v)),
                Op::SetInt(v) => (
                    "SetInteger",
                    c.set_ints(&v.iter().map(|&(r, x)| (r, x as i32)).collect::<Vec<_>>()),
                ),
                Op::SetString(v, s) => {
                    let cs = s
                        .as_ref()
                        .map(|s| CString::new(s.clone()).unwrap_or_default());
                    let p: *const c_char = cs.as_ref().map_or(ptr::null(), |c| c.as_ptr());
                    ("SetString", fmi2SetString(raw, v, 1, &p))
                }
                Op::Get(v, _) => ("GetReal", c.get_reals(v).0),
                Op::GetNull => ("GetReal NULL", fmi2GetReal(raw, &1002, 1, ptr::null_mut())),
                Op::SetNull => (
                    "SetReal NULL",
                    fmi2SetReal(raw, ptr::null(), 2, ptr::null()),
                ),
                Op::Setup(a, b) => (
                    "SetupExperiment",
                    fmi2SetupExperiment(raw, 0, 0.0, *a, b.is_some() as i32, b.unwrap_or(0.0)),
                ),
                Op::EnterInit => ("EnterInit", fmi2EnterInitializationMode(raw)),
                Op::ExitInit => ("ExitInit", fmi2ExitInitializationMode(raw)),
                Op::Step(d, h) => {
                    let mut t = 0.0;
                    let ts = fmi2GetRealStatus(raw, 2, &mut t);
                    let s = fmi2DoStep(raw, d.apply(t), *h, 0);
                    if ts == 0 && matches!(d, Drift::Large(_)) {
                        prop_assert_eq!(s, 3, "a time off by 1e-6 relative must be refused");
                    }
                    ("DoStep", s)
                }
                Op::Terminate => ("Terminate", fmi2Terminate(raw)),
                Op::Reset => ("Reset", fmi2Reset(raw)),
                Op::SaveState => {
                    let mut p = if have_state {
                        saved.as_ptr()
                    } else {
                        ptr::null_mut()
                    };
                    let s = fmi2GetFMUstate(raw, &mut p);
                    if let Some(n) = ptr::NonNull::new(p) {
                        saved = n;
                        have_state = true;
                    }
                    ("GetFMUstate", s)
                }
                Op::RestoreState => (
                    "SetFMUstate",
                    fmi2SetFMUstate(
                        raw,
                        if have_state {
                            saved.as_ptr()
                        } else {
                            ptr::null_mut()
                        },
                    ),
                ),
                Op::Serialise(corrupt) => {
                    if !have_state {
                        (
                            "SerializedFMUstateSize",
                            fmi2SerializedFMUstateSize(raw, ptr::null_mut(), ptr::null_mut()),
                        )
                    } else {
                        let mut n = 0;
                        let s1 = fmi2SerializedFMUstateSize(raw, saved.as_ptr(), &mut n);
                        let mut b = vec![0 as c_char; n];
                        let s2 = fmi2SerializeFMUstate(raw, saved.as_ptr(), b.as_mut_ptr(), n);
                        if let Some(k) = corrupt {
                            if n > 0 {
                                b[k % n] ^= 0x5a;
                                b.truncate(n - (k % 3));
                            }
                        }
                        let mut p = ptr::null_mut();
                        let s3 = fmi2DeSerializeFMUstate(raw, b.as_ptr(), b.len(), &mut p);
                        if !p.is_null() {
                            out.push(("SetFMUstate deserialised".into(), fmi2SetFMUstate(raw, p)));
                            out.push(("FreeFMUstate".into(), fmi2FreeFMUstate(raw, &mut p)));
                        }
                        ("Serialize", s1.max(s2).max(s3))
                    }
                }
                Op::Debug(on, cat) => {
                    let cs = cat.as_ref().map(|s| CString::new(s.clone()).unwrap());
                    let p: *const c_char = cs.as_ref().map_or(ptr::null(), |c| c.as_ptr());
                    let n = cat.is_some() as usize;
                    (
                        "SetDebugLogging",
                        fmi2SetDebugLogging(raw, *on as i32, n, &p),
                    )
                }
                Op::Unsupported => ("CancelStep", fmi2CancelStep(raw)),
            };
            out.push((what.to_string(), s));
        }
        if have_state {
            let mut p = saved.as_ptr();
            out.push(("FreeFMUstate".into(), fmi2FreeFMUstate(raw, &mut p)));
        }
    }
    Ok(out)
}

/// Run `ops` on an FMI 3.0 instance.
fn run_fmi3(c: &Fmu3, ops: &[Op]) -> Result<Vec<(String, i32)>, TestCaseError> {
    let mut out = Vec::new();
    let raw = c.raw();
    let mut saved = ptr::null_mut();
    let (mut e, mut term, mut early, mut last) = (false, false, false, 0.0);
    // SAFETY: as in run_fmi2.
    unsafe {
        for op in ops {
            let (what, s) = match op {
                Op::SetReal(v) => ("SetFloat64", c.set_f64(v)),
                Op::SetInt(v) => {
                    let (vrs, xs): (Vec<u32>, Vec<i64>) = v.iter().cloned().unzip();
                    let narrow: Vec<i32> = xs.iter().map(|&x| x as i32).collect();
                    let a = fmi3SetInt64(raw, vrs.as_ptr(), vrs.len(), xs.as_ptr(), xs.len());
                    let b =
                        fmi3SetInt32(raw, vrs.as_ptr(), vrs.len(), narrow.as_ptr(), narrow.len());
                    ("SetInt64/32", a.max(b))
                }
                Op::SetString(v, s) => {
                    let cs = s
                        .as_ref()
                        .map(|s| CString::new(s.clone()).unwrap_or_default());
                    let p: *const c_char = cs.as_ref().map_or(ptr::null(), |c| c.as_ptr());
                    ("SetString", fmi3SetString(raw, v, 1, &p, 1))
                }
                Op::Get(v, k) => {
                    // nValues: right, or off by k
                    let arrays = v
                        .iter()
                        .filter(|&&r| wheel_rail_wear::fmu::instance::fmi3_array(r).is_some())
                        .count();
                    let n = (v.len() + arrays * (WEAR_POINTS - 1)) as i64 + k;
                    let n = n.max(0) as usize;
                    ("GetFloat64", c.get_f64(v, n).0)
                }
                Op::GetNull => (
                    "GetFloat64 NULL",
                    fmi3GetFloat64(raw, &1002, 1, ptr::null_mut(), 1),
                ),
                Op::SetNull => (
                    "SetFloat64 NULL",
                    fmi3SetFloat64(raw, ptr::null(), 2, ptr::null(), 2),
                ),
                Op::Setup(a, b) => (
                    "EnterInitializationMode",
                    fmi3EnterInitializationMode(raw, false, 0.0, *a, b.is_some(), b.unwrap_or(0.0)),
                ),
                Op::EnterInit => (
                    "EnterInitializationMode",
                    fmi3EnterInitializationMode(raw, false, 0.0, 0.0, false, 0.0),
                ),
                Op::ExitInit => ("ExitInitializationMode", fmi3ExitInitializationMode(raw)),
                Op::Step(d, h) => {
                    let s = fmi3DoStep(
                        raw,
                        d.apply(last),
                        *h,
                        false,
                        &mut e,
                        &mut term,
                        &mut early,
                        &mut last,
                    );
                    prop_assert!(!(e || term || early));
                    ("DoStep", s)
                }
                Op::Terminate => ("Terminate", fmi3Terminate(raw)),
                Op::Reset => {
                    last = 0.0;
                    ("Reset", fmi3Reset(raw))
                }
                Op::SaveState => ("GetFMUState", fmi3GetFMUState(raw, &mut saved)),
                Op::RestoreState => ("SetFMUState", fmi3SetFMUState(raw, saved)),
                Op::Serialise(corrupt) => {
                    let mut n = 0;
                    let s1 = fmi3SerializedFMUStateSize(raw, saved, &mut n);
                    let mut b = vec![0u8; n];
                    let s2 = fmi3SerializeFMUState(raw, saved, b.as_mut_ptr(), n);
                    if let (Some(k), true) = (corrupt, n > 0) {
                        b[k % n] ^= 0xa5;
                    }
                    let mut p = ptr::null_mut();
                    let s3 = fmi3DeserializeFMUState(raw, b.as_ptr(), b.len(), &mut p);
                    if !p.is_null() {
                        out.push(("FreeFMUState".into(), fmi3FreeFMUState(raw, &mut p)));
                    }
                    ("Serialize", s1.max(s2).max(s3))
                }
                Op::Debug(on, cat) => {
                    let cs = cat.as_ref().map(|s| CString::new(s.clone()).unwrap());
                    let p: *const c_char = cs.as_ref().map_or(ptr::null(), |c| c.as_ptr());
                    (
                        "SetDebugLogging",
                        fmi3SetDebugLogging(raw, *on, cat.is_some() as usize, &p),
                    )
                }
                Op::Unsupported => ("EnterEventMode", fmi3EnterEventMode(raw)),
            };
            out.push((what.to_string(), s));
        }
        out.push(("FreeFMUState".into(), fmi3FreeFMUState(raw, &mut saved)));
    }
    Ok(out)
}

/// The recovery check after any sequence: reset, then a plain run works.
fn recovers_fmi2(c: &Fmu) -> Result<(), TestCaseError> {
    // SAFETY: a live instance.
    let s = unsafe { wheel_rail_wear::fmi2::export::fmi2Reset(c.raw()) };
    prop_assert_eq!(s, 0, "fmi2Reset");
    prop_assert_eq!(penetration_hertz(c), 0);
    prop_assert_eq!(c.set_reals(&[(102, -8e-5)]), 0);
    prop_assert_eq!(c.initialise(), 0);
    for k in 0..3 {
        prop_assert_eq!(c.do_step(k as f64 * 1e-3, 1e-3), 0);
    }
    let (s, f) = c.get_reals(&[1002]);
    prop_assert!(s == 0 && f[0] > 1e4, "left.Fz after recovery: {:?}", f);
    Ok(())
}

fn recovers_fmi3(c: &Fmu3) -> Result<(), TestCaseError> {
    // SAFETY: a live instance.
    let s = unsafe { fmi3Reset(c.raw()) };
    prop_assert_eq!(s, 0, "fmi3Reset");
    prop_assert_eq!(c.set_enums(&[(3103, 1), (3101, 1)]), 0);
    prop_assert_eq!(c.set_f64(&[(102, -8e-5)]), 0);
    prop_assert_eq!(c.initialise(), 0);
    for k in 0..3 {
        prop_assert_eq!(c.do_step(k as f64 * 1e-3, 1e-3).0, 0);
    }
    let (s, f) = c.get_f64(&[1002], 1);
    prop_assert!(s == 0 && f[0] > 1e4, "left.Fz after recovery: {:?}", f);
    Ok(())
}

/// Sequences per FMI version (each up to 33 calls, then the recovery check).
const SEQUENCES: u32 = 1500;

/// Run the sequences of one FMI version through `run` (which also checks the recovery),
/// counting the calls and their statuses; the figures go to stderr (docs/robustness.md).
fn sequences(name: &str, run: impl Fn(&[Op], &Log) -> Result<Vec<(String, i32)>, TestCaseError>) {
    use std::cell::RefCell;
    let stats = RefCell::new((0usize, [0usize; 4], 0usize, 0usize));
    let mut runner = proptest::test_runner::TestRunner::new(config(SEQUENCES));
    let result = runner.run(&sequence(), |ops| {
        let log = Log::default();
        let statuses = run(&ops, &log)?;
        check(&statuses, &log)?;
        let mut st = stats.borrow_mut();
        st.0 += 1;
        for (what, s) in &statuses {
            st.1[*s as usize] += 1;
            if what == "DoStep" {
                st.2 += 1;
                st.3 += (*s == 0) as usize;
            }
        }
        Ok(())
    });
    if let Err(e) = result {
        panic!("{name}: {e}");
    }
    let (n, by_status, steps, ok_steps) = *stats.borrow();
    eprintln!(
        "{name}: {n} sequences (shrinking runs included), {} calls: {} OK, {} Warning, {} Discard, {} Error; {steps} doStep calls, {ok_steps} of them OK; every sequence recovered after reset",
        by_status.iter().sum::<usize>(),
        by_status[0],
        by_status[1],
        by_status[2],
        by_status[3]
    );
    // the sequences exercise both sides: steps that succeed and calls that are refused
    assert!(ok_steps > 0 && by_status[3] > 0 && steps > ok_steps);
}

#[test]
fn fmi2_random_call_sequences() {
    sequences("FMI 2.0", |ops, log| {
        let c = Fmu::new("hostile", log);
        prop_assert!(!c.is_null());
        let statuses = run_fmi2(&c, ops)?;
        check(&statuses, log)?;
        recovers_fmi2(&c)?;
        Ok(statuses)
    });
}

#[test]
fn fmi3_random_call_sequences() {
    sequences("FMI 3.0", |ops, log| {
        let c = Fmu3::new("hostile", log);
        prop_assert!(!c.is_null());
        let statuses = run_fmi3(&c, ops)?;
        check(&statuses, log)?;
        recovers_fmi3(&c)?;
        Ok(statuses)
    });
}

/// Bytes that look like profile files more often than random ones do.
fn profile_bytes() -> impl Strategy<Value = Vec<u8>> {
    let line = prop_oneof![
        (real(), real()).prop_map(|(a, b)| format!("{a} {b}")),
        (real(), real()).prop_map(|(a, b)| format!("{a},{b}")),
        (-80.0..80.0f64, -40.0..40.0f64).prop_map(|(a, b)| format!("{a:.3}\t{b:.3}")),
        Just("# comment".to_string()),
        Just("header.begin".to_string()),
        Just("header.end".to_string()),
        Just("spline.begin".to_string()),
        Just("spline.end".to_string()),
        Just("type = 1".to_string()),
        Just("point.begin".to_string()),
        "[ -~]{0,30}",
    ];
    prop_oneof![
        1 => proptest::collection::vec(any::<u8>(), 0..600),
        3 => proptest::collection::vec(line, 0..60).prop_map(|l| l.join("\n").into_bytes()),
    ]
}

proptest! {
    #![proptest_config(config(5000))]

    #[test]
    fn profile_readers_never_panic(
        bytes in profile_bytes(),
        format in proptest::sample::select(vec![ProfileFormat::Text, ProfileFormat::Simpack, ProfileFormat::MiniProf]),
        wheel in any::<bool>(),
        smoothing in proptest::option::of(real()),
    ) {
        let kind = if wheel { ProfileKind::Wheel } else { ProfileKind::Rail };
        // Ok or a ProfileError; a panic fails the case
        if let Ok(p) = parse_profile("random", &bytes, format, kind, smoothing) {
            let (lo, hi) = p.y_range();
            prop_assert!(lo.is_finite() && hi.is_finite() && lo <= hi);
        }
    }
}

/// The documented time tolerance: a drift of 1e-3 of it is accepted, 1e3 of it refused.
#[test]
fn a_tiny_time_drift_is_accepted_and_a_large_one_refused() {
    let log = Log::default();
    let c = Fmu::new("drift", &log);
    assert_eq!(penetration_hertz(&c), 0);
    assert_eq!(c.set_reals(&[(102, -8e-5)]), 0);
    assert_eq!(c.initialise(), 0);
    // accumulate 0.1 in floating point: 1000 steps of 1e-4 drift from k * 1e-4
    let mut t = 0.0;
    for _ in 0..1000 {
        assert_eq!(c.do_step(t, 1e-4), 0, "{}", messages(&log));
        t += 1e-4;
    }
    assert_ne!(t, 0.1, "the sum drifted (the case tests something)");
    assert_eq!(c.do_step(t * (1.0 + 1e-3 * TIME_TOLERANCE), 1e-4), 0);
    t += 1e-4;
    assert_eq!(c.do_step(t * (1.0 + 1e3 * TIME_TOLERANCE), 1e-4), 3);
    assert!(messages(&log).contains("is not the FMU's time"));
}

/// Two instances shared by two threads (the FMU is what is being tested for it: every call looks
/// the instance up and holds it alone, so concurrent calls on one are refused, not raced).
struct SharedFmu<'a>(Fmu<'a>);
// SAFETY: only the FMU's exported functions touch the instance behind the pointer.
unsafe impl Sync for SharedFmu<'_> {}

impl<'a> SharedFmu<'a> {
    /// The instance (a method, so that closures capture the Sync wrapper, not its field).
    fn get(&self) -> &Fmu<'a> {
        &self.0
    }
}

/// Cases of four sequences each for the two-thread property.
const TWO_THREAD_CASES: u32 = 150;

#[test]
fn fmi2_random_call_sequences_from_two_threads_on_shared_instances() {
    let mut runner = proptest::test_runner::TestRunner::new(config(TWO_THREAD_CASES));
    let (calls, refused) = (std::cell::Cell::new(0usize), std::cell::Cell::new(0usize));
    let result = runner.run(
        &(sequence(), sequence(), sequence(), sequence()),
        |(a, b, c, d)| {
            let log = Log::default();
            let x = SharedFmu(Fmu::new("x", &log));
            let y = SharedFmu(Fmu::new("y", &log));
            prop_assert!(!x.0.is_null() && !y.0.is_null());
            let (r1, r2) = std::thread::scope(|s| {
                let one = s.spawn(|| -> Result<Vec<(String, i32)>, TestCaseError> {
                    let mut v = run_fmi2(x.get(), &a)?;
                    v.extend(run_fmi2(y.get(), &b)?);
                    Ok(v)
                });
                let two = s.spawn(|| -> Result<Vec<(String, i32)>, TestCaseError> {
                    let mut v = run_fmi2(y.get(), &c)?;
                    v.extend(run_fmi2(x.get(), &d)?);
                    Ok(v)
                });
                (one.join(), two.join())
            });
            for r in [r1, r2] {
                let statuses = r.map_err(|_| TestCaseError::fail("a thread panicked"))??;
                check(&statuses, &log)?;
                calls.set(calls.get() + statuses.len());
                refused.set(refused.get() + statuses.iter().filter(|s| s.1 == 3).count());
            }
            recovers_fmi2(&x.0)?;
            recovers_fmi2(&y.0)?;
            Ok(())
        },
    );
    if let Err(e) = result {
        panic!("two threads: {e}");
    }
    eprintln!(
        "FMI 2.0, two threads on two shared instances: {} calls, {} of them fmi2Error (busy or refused); nothing crashed, every instance recovered",
        calls.get(),
        refused.get()
    );
}
