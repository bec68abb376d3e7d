//! The FMI 3.0 interface through its C ABI: the instantiation token, nValues on every get and
//! set, the arrays (equal, to the bit, to FMI 2.0's scalars of the same steps), NULL
//! resourcePath / instanceEnvironment / logMessage, the unsupported functions, and that every
//! FMI 3.0 function is exported by the built library.
use std::ffi::{CString, c_void};
use std::ptr;

mod fmi_support;
use fmi_host::fmi3::Fmu3;
use fmi_support::*;
use wheel_rail_wear::boundary::variables::{WEAR_POINTS, WearArray, array_vr, variables};
use wheel_rail_wear::fmi3::description::instantiation_token;
use wheel_rail_wear::fmi3::export::*;

/// The FMI 2.0 and FMI 3.0 value lists of one step: every Real scalar, then each array.
fn reals_fmi2(c: &Fmu) -> Vec<u64> {
    let (s, x) = c.get_reals(&all_real_vrs());
    assert_eq!(s, 0);
    x.iter().map(|v| v.to_bits()).collect()
}

fn reals_fmi3(c: &Fmu3) -> Vec<u64> {
    // the table's order: scalars as they are, an array's elements where its first one is
    let mut vrs = Vec::new();
    let mut n = 0;
    for v in variables() {
        if v.ty != wheel_rail_wear::boundary::variables::VarType::Real {
            continue;
        }
        if v.vr >= 10000 && v.vr % 1000 != 1 {
            continue;
        }
        if v.vr >= 10000 {
            vrs.push(v.vr - 1);
            n += WEAR_POINTS;
        } else {
            vrs.push(v.vr);
            n += 1;
        }
    }
    let (s, x) = c.get_f64(&vrs, n);
    assert_eq!(s, 0);
    x.iter().map(|v| v.to_bits()).collect()
}

#[test]
fn fmi3_steps_equal_fmi2_to_the_bit() {
    for (mode, model) in [(2, 3), (1, 1)] {
        let (l2, l3) = (Log::default(), Log::default());
        let a = Fmu::new("two", &l2);
        let b = Fmu3::new("three", &l3);
        assert!(!b.is_null(), "{}", messages(&l3));
        assert_eq!(a.set_ints(&[(3103, mode), (3101, model)]), 0);
        assert_eq!(b.set_enums(&[(3103, mode as i64), (3101, model as i64)]), 0);
        assert_eq!(a.set_reals(&[(102, -8e-5), (14, 1e4)]), 0);
        assert_eq!(b.set_f64(&[(102, -8e-5), (14, 1e4)]), 0);
        assert_eq!(a.initialise(), 0);
        assert_eq!(b.initialise(), 0);
        for k in 0..12 {
            let t = k as f64 * 2e-3;
            let y = 3e-3 * (t * 9.0).sin();
            assert_eq!(a.set_reals(&[(101, y)]), 0);
            assert_eq!(b.set_f64(&[(101, y)]), 0);
            assert_eq!(a.do_step(t, 2e-3), 0);
            let (s, last) = b.do_step(t, 2e-3);
            assert_eq!((s, last), (0, t + 2e-3));
            assert_eq!(reals_fmi2(&a), reals_fmi3(&b), "step {k}, mode {mode}");
            let (_, ia) = a.get_ints(&[3201, 3202, 3203, 3204]);
            let (_, ib) = b.get_i32(&[3201, 3202, 3203, 3204]);
            assert_eq!(ia, ib);
        }
        let (_, depth) = b.get_f64(&[array_vr(0, WearArray::Depth, 0)], WEAR_POINTS);
        assert!(depth.iter().any(|&d| d > 0.0), "wear accumulated");
    }
}

#[test]
fn n_values_and_types_are_checked_on_every_get_and_set() {
    let log = Log::default();
    let c = Fmu3::new("n", &log);
    assert_eq!(c.initialise(), 0);
    let depth = array_vr(1, WearArray::Depth, 0);
    // an array holds 201 values; a scalar one
    assert_eq!(c.get_f64(&[depth, 1002], WEAR_POINTS + 1).0, 0);
    for n in [0, 1, WEAR_POINTS, WEAR_POINTS + 2] {
        assert_eq!(c.get_f64(&[depth, 1002], n).0, 3, "nValues {n}");
    }
    assert!(messages(&log).contains("nValues = 0, but the 2 value references hold 202"));
    // an element of an FMI 2.0 array is not an FMI 3.0 variable
    assert_eq!(c.get_f64(&[array_vr(0, WearArray::Depth, 3)], 1).0, 3);
    // setting: counts, arrays (outputs), wrong types
    let vr = [101u32, 105];
    let x = [1e-3, 0.0, 0.0];
    // SAFETY: a live instance; the arrays hold the counts passed.
    unsafe {
        assert_eq!(fmi3SetFloat64(c.raw(), vr.as_ptr(), 2, x.as_ptr(), 3), 3);
        assert_eq!(fmi3SetFloat64(c.raw(), vr.as_ptr(), 2, x.as_ptr(), 1), 3);
        assert_eq!(fmi3SetFloat64(c.raw(), vr.as_ptr(), 2, x.as_ptr(), 2), 0);
        assert_eq!(fmi3SetFloat64(c.raw(), &depth, 1, x.as_ptr(), 1), 3);
        let all = [0.0; WEAR_POINTS];
        assert_eq!(
            fmi3SetFloat64(c.raw(), &depth, 1, all.as_ptr(), WEAR_POINTS),
            3
        );
        // Int32 is not an Enumeration's type, nor Int64 an Integer's
        let mut i = [0i32; 1];
        assert_eq!(fmi3GetInt32(c.raw(), &3103, 1, i.as_mut_ptr(), 1), 3);
        let mut j = [0i64; 1];
        assert_eq!(fmi3GetInt64(c.raw(), &3103, 1, j.as_mut_ptr(), 1), 0);
        assert_eq!(j[0], 2, "normalMode default prescribedLoad");
        assert_eq!(fmi3GetInt64(c.raw(), &3203, 1, j.as_mut_ptr(), 1), 3);
        assert_eq!(fmi3GetInt32(c.raw(), &3203, 1, i.as_mut_ptr(), 2), 3);
        // types without variables: 0 value references succeed, any other fails
        let mut f = [0f32; 1];
        assert_eq!(
            fmi3GetFloat32(c.raw(), ptr::null(), 0, f.as_mut_ptr(), 0),
            0
        );
        assert_eq!(fmi3GetFloat32(c.raw(), &101, 1, f.as_mut_ptr(), 1), 3);
        let mut b = [false; 1];
        assert_eq!(fmi3GetBoolean(c.raw(), &1, 1, b.as_mut_ptr(), 1), 3);
        // NULL arrays with counts
        assert_eq!(
            fmi3GetFloat64(c.raw(), ptr::null(), 1, ptr::null_mut(), 1),
            3
        );
        let mut s = [ptr::null(); 1];
        assert_eq!(fmi3GetString(c.raw(), &4001, 1, s.as_mut_ptr(), 1), 0);
        assert_eq!(std::ffi::CStr::from_ptr(s[0]).to_str().unwrap(), "LMA");
        assert_eq!(fmi3GetString(c.raw(), &4001, 1, s.as_mut_ptr(), 2), 3);
        // a value beyond Int32 for an Enumeration
        let big = [i64::MAX];
        assert_eq!(fmi3SetInt64(c.raw(), &3103, 1, big.as_ptr(), 1), 3);
    }
    let m = messages(&log);
    assert!(
        m.contains("fmi3SetFloat64") && m.contains("cannot be set"),
        "{m}"
    );
    assert!(
        !m.contains("fmi2"),
        "FMI 3.0 messages name FMI 3.0 functions: {m}"
    );
}

#[test]
fn token_null_pointers_and_unsupported_functions() {
    let log = Log::default();
    let name = CString::new("x").unwrap();
    let bad = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
    let token = CString::new(instantiation_token()).unwrap();
    let fmi2_guid = CString::new(wheel_rail_wear::fmi2::description::guid()).unwrap();
    assert_ne!(token, fmi2_guid, "the token is not the FMI 2.0 GUID");
    // SAFETY: valid strings; NULL where the standard allows it.
    unsafe {
        for t in [&bad, &fmi2_guid] {
            let c = fmi3InstantiateCoSimulation(
                name.as_ptr(),
                t.as_ptr(),
                ptr::null(),
                false,
                false,
                false,
                false,
                ptr::null(),
                0,
                ptr::null_mut(),
                None,
                None,
            );
            assert!(c.is_null(), "a foreign token is refused");
        }
        // NULL resourcePath, NULL instanceEnvironment, NULL logMessage: a working instance
        let c = fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            ptr::null(),
            false,
            true,
            false,
            true,
            ptr::null(),
            0,
            ptr::null_mut(),
            None,
            None,
        );
        assert!(!c.is_null());
        assert_eq!(
            fmi3EnterInitializationMode(c, false, 0.0, 0.0, true, 1.0),
            0
        );
        assert_eq!(fmi3ExitInitializationMode(c), 0);
        let (mut e, mut t, mut r, mut last) = (true, true, true, 0.0);
        assert_eq!(
            fmi3DoStep(c, 0.0, 1e-3, false, &mut e, &mut t, &mut r, &mut last),
            0
        );
        assert_eq!((e, t, r, last), (false, false, false, 1e-3));
        // errors without a logger go to stderr, the instance is unchanged
        assert_eq!(
            fmi3DoStep(c, 0.5, 1e-3, false, &mut e, &mut t, &mut r, &mut last),
            3
        );
        assert_eq!(
            fmi3DoStep(
                c,
                1e-3,
                1e-3,
                false,
                ptr::null_mut(),
                &mut t,
                &mut r,
                &mut last
            ),
            3
        );
        assert_eq!(
            fmi3DoStep(c, 1e-3, 1e-3, false, &mut e, &mut t, &mut r, &mut last),
            0
        );
        for s in [
            fmi3EnterEventMode(c),
            fmi3EnterStepMode(c),
            fmi3EnterConfigurationMode(c),
            fmi3ExitConfigurationMode(c),
            fmi3EvaluateDiscreteStates(c),
            fmi3EnterContinuousTimeMode(c),
            fmi3SetTime(c, 0.0),
            fmi3GetNumberOfContinuousStates(c, ptr::null_mut()),
            // a scalar count that does not match
            fmi3GetDirectionalDerivative(
                c,
                ptr::null(),
                0,
                ptr::null(),
                0,
                ptr::null(),
                1,
                ptr::null_mut(),
                0,
            ),
            fmi3GetIntervalDecimal(c, ptr::null(), 0, ptr::null_mut(), ptr::null_mut()),
            fmi3ActivateModelPartition(c, 0, 0.0),
            fmi3GetOutputDerivatives(c, ptr::null(), 0, ptr::null(), ptr::null_mut(), 0),
        ] {
            assert_eq!(s, 3);
        }
        assert_eq!(fmi3Terminate(c), 0);
        assert_eq!(fmi3Reset(c), 0);
        fmi3FreeInstance(c);
        // model exchange is the same instance (tests/fmi_me.rs); scheduled execution is refused
        // through the logger
        let env = &log as *const Log as *mut c_void;
        let me = fmi3InstantiateModelExchange(
            name.as_ptr(),
            token.as_ptr(),
            ptr::null(),
            false,
            false,
            env,
            None,
        );
        assert!(!me.is_null());
        fmi3FreeInstance(me);
        // a NULL instance is refused, not dereferenced
        assert_eq!(fmi3Terminate(ptr::null_mut()), 3);
        fmi3FreeInstance(ptr::null_mut());
        assert_eq!(
            std::ffi::CStr::from_ptr(fmi3GetVersion()).to_str().unwrap(),
            "3.0"
        );
    }
}

#[test]
fn fmu_state_round_trips_through_serialisation() {
    let log = Log::default();
    let c = Fmu3::new("s", &log);
    assert_eq!(c.initialise(), 0);
    let step = |c: &Fmu3, k: usize| {
        let t = k as f64 * 1e-3;
        assert_eq!(c.set_f64(&[(101, 2e-3 * (t * 5.0).sin())]), 0);
        assert_eq!(c.do_step(t, 1e-3).0, 0);
        reals_fmi3(c)
    };
    for k in 0..5 {
        step(&c, k);
    }
    let mut st = ptr::null_mut();
    // SAFETY: a live instance and its states.
    unsafe {
        assert_eq!(fmi3GetFMUState(c.raw(), &mut st), 0);
        let mut size = 0;
        assert_eq!(fmi3SerializedFMUStateSize(c.raw(), st, &mut size), 0);
        let mut bytes = vec![0u8; size];
        assert_eq!(
            fmi3SerializeFMUState(c.raw(), st, bytes.as_mut_ptr(), size),
            0
        );
        let first: Vec<Vec<u64>> = (5..10).map(|k| step(&c, k)).collect();
        let d = Fmu3::new("d", &log);
        let mut st2 = ptr::null_mut();
        assert_eq!(
            fmi3DeserializeFMUState(d.raw(), bytes.as_ptr(), size, &mut st2),
            0
        );
        assert_eq!(fmi3SetFMUState(d.raw(), st2), 0);
        let again: Vec<Vec<u64>> = (5..10).map(|k| step(&d, k)).collect();
        assert_eq!(first, again);
        // issue 14 item 5: into an instance fresh from fmi3InstantiateCoSimulation (no
        // initialization mode, as fmusim's restart): the saved outputs read back at once, and
        // steps on held inputs continue bit for bit
        let held = |c: &Fmu3| {
            let mut out = vec![reals_fmi3(c)];
            for k in 10..13 {
                assert_eq!(c.do_step(k as f64 * 1e-3, 1e-3).0, 0);
                out.push(reals_fmi3(c));
            }
            out
        };
        let mut st4 = ptr::null_mut();
        assert_eq!(fmi3GetFMUState(c.raw(), &mut st4), 0);
        let mut b4 = vec![0u8; size];
        assert_eq!(
            fmi3SerializeFMUState(c.raw(), st4, b4.as_mut_ptr(), size),
            0
        );
        let want = held(&c);
        let e = Fmu3::new("fresh", &log);
        let mut st5 = ptr::null_mut();
        assert_eq!(
            fmi3DeserializeFMUState(e.raw(), b4.as_ptr(), size, &mut st5),
            0
        );
        assert_eq!(fmi3SetFMUState(e.raw(), st5), 0);
        assert_eq!(held(&e), want, "fresh instance, held inputs");
        assert_eq!(fmi3FreeFMUState(c.raw(), &mut st4), 0);
        assert_eq!(fmi3FreeFMUState(e.raw(), &mut st5), 0);
        // an FMI 2.0 instance refuses the FMI 3.0 serialisation (another token)
        let two = Fmu::new("two", &log);
        let mut st3 = ptr::null_mut();
        assert_eq!(
            wheel_rail_wear::fmi2::export::fmi2DeSerializeFMUstate(
                two.raw(),
                bytes.as_ptr() as *const std::ffi::c_char,
                size,
                &mut st3
            ),
            3
        );
        assert_eq!(fmi3FreeFMUState(c.raw(), &mut st), 0);
        assert_eq!(fmi3FreeFMUState(d.raw(), &mut st2), 0);
        assert!(st.is_null() && st2.is_null());
    }
}

/// Every FMI 3.0 function is exported by the cdylib, and no other fmi3 symbol.
#[test]
fn every_fmi3_function_is_exported() {
    let lib = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("target/release/libwheel_rail_wear.so");
    let Ok(out) = std::process::Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(&lib)
        .output()
    else {
        panic!("nm not found");
    };
    assert!(
        out.status.success(),
        "nm {}: build the release library first",
        lib.display()
    );
    let text = String::from_utf8_lossy(&out.stdout);
    let mut have: Vec<&str> = text
        .lines()
        .filter_map(|l| l.split_whitespace().last())
        .filter(|s| s.starts_with("fmi3"))
        .collect();
    have.sort_unstable();
    let mut want = FMI3_FUNCTIONS.to_vec();
    want.sort_unstable();
    assert_eq!(have, want);
    assert_eq!(want.len(), 75, "FMI 3.0 has 75 functions");
}

/// A message is written in FMI 3.0's words, not translated from FMI 2.0's: a value that contains
/// "fmi2" (a profile path, a bare file name) stays as it is.
#[test]
fn a_profile_path_with_fmi2_in_it_is_kept() {
    for profile in ["/data/fmi2Wheels/fmi2Worn.txt", "fmi2Worn"] {
        let log = Log::default();
        let c = Fmu3::new("path", &log);
        let p = CString::new(profile).unwrap();
        // SAFETY: a live instance; arrays of one value.
        unsafe {
            assert_eq!(fmi3SetString(c.raw(), &4001, 1, &p.as_ptr(), 1), 0);
        }
        assert_eq!(c.initialise(), 3, "no such profile");
        let m = messages(&log);
        let last = m.lines().last().unwrap();
        assert!(
            last.contains("fmi3ExitInitializationMode: ")
                && last.contains(&format!("\"{profile}\": {profile}: no such profile"))
                && !last.contains("fmi3Worn")
                && !last.contains("fmi3Wheels"),
            "{last}"
        );
    }
}
