//! The native C API through its exported functions.
#![allow(unsafe_code)]

use std::ffi::{CStr, CString};

use wheel_rail_wear::boundary::config::{Evaluator, Parameters, default_state};
use wheel_rail_wear::capi::*;

fn last_error() -> String {
    // SAFETY: the API's own NUL-terminated string.
    unsafe { CStr::from_ptr(wrw_last_error()) }
        .to_string_lossy()
        .into_owned()
}

fn config() -> WrwConfig {
    let mut c = std::mem::MaybeUninit::<WrwConfig>::uninit();
    // SAFETY: a writable WrwConfig.
    assert_eq!(unsafe { wrw_config_default(c.as_mut_ptr()) }, 0);
    // SAFETY: initialised by wrw_config_default.
    unsafe { c.assume_init() }
}

fn state() -> WrwState {
    let mut s = WrwState::default();
    // SAFETY: a writable WrwState.
    assert_eq!(unsafe { wrw_state_default(&mut s) }, 0);
    s
}

#[test]
fn the_paper_case_equals_the_evaluator_and_carries_the_loads() {
    let cfg = config();
    // SAFETY: a valid config.
    let m = unsafe { wrw_model_new(&cfg) };
    assert!(!m.is_null(), "{}", last_error());
    let mut ev = Evaluator::new(&Parameters::default(), None).unwrap();
    for y in [-6e-3, 0.0, 3e-3] {
        let mut st = state();
        st.y = y;
        let mut r = WrwResult::default();
        // SAFETY: live model, valid pointers.
        assert_eq!(
            unsafe { wrw_model_evaluate(m, &st, &mut r) },
            0,
            "{}",
            last_error()
        );
        let want = ev.evaluate(&st, None).unwrap();
        assert_eq!(r, want);
        for w in &r.wheels {
            // the load solve's tolerance (1e-6 on the load and on the creep forces' vertical parts)
            assert!(
                (w.force[2] - 73_500.0).abs() < 2e-6 * 73_500.0,
                "{:?}",
                w.force
            );
            assert!(w.n_patches >= 1);
        }
        assert_eq!(r.status & WRW_STATUS_NOT_CONVERGED, 0);
    }
    assert_eq!(default_state().speed, 300.0 / 3.6);
    // SAFETY: live model.
    unsafe { wrw_model_free(m) };
}

#[test]
fn failures_return_null_or_minus_one_with_a_message() {
    // SAFETY: NULL pointers are part of the contract.
    unsafe {
        assert!(wrw_model_new(std::ptr::null()).is_null());
        assert!(last_error().contains("cfg is NULL"));
        let mut cfg = config();
        cfg.contact_model = 7;
        assert!(wrw_model_new(&cfg).is_null());
        assert!(
            last_error().contains("contact_model = 7"),
            "{}",
            last_error()
        );
        let mut cfg = config();
        let missing = CString::new("/no/such/wheel.prw").unwrap();
        cfg.wheel_profile = missing.as_ptr();
        assert!(wrw_model_new(&cfg).is_null());
        assert!(
            last_error().contains("/no/such/wheel.prw"),
            "{}",
            last_error()
        );
        let mut cfg = config();
        cfg.gauge = 0.3;
        assert!(wrw_model_new(&cfg).is_null());
        assert!(last_error().contains("gauge"), "{}", last_error());

        let cfg = config();
        let m = wrw_model_new(&cfg);
        let mut r = WrwResult::default();
        let mut st = state();
        st.speed = f64::NAN;
        assert_eq!(wrw_model_evaluate(m, &st, &mut r), -1);
        assert!(last_error().contains("input speed"), "{}", last_error());
        let mut st = state();
        st.rail[1].z = 1.0;
        assert_eq!(wrw_model_evaluate(m, &st, &mut r), -1);
        assert!(last_error().contains("rail[1].z"), "{}", last_error());
        assert_eq!(wrw_model_evaluate(m, std::ptr::null(), &mut r), -1);
        assert_eq!(wrw_model_evaluate(std::ptr::null_mut(), &st, &mut r), -1);
        assert_eq!(wrw_model_evaluate(m, &st, std::ptr::null_mut()), -1);
        // still works after the failures
        assert_eq!(wrw_model_evaluate(m, &state(), &mut r), 0);
        wrw_model_free(m);
        wrw_model_free(std::ptr::null_mut());
        assert!(wrw_config_default(std::ptr::null_mut()) < 0);
    }
}

#[test]
fn models_in_threads_are_independent() {
    let run = |y: f64, model: i32| {
        let mut cfg = config();
        cfg.contact_model = model;
        cfg.normal_mode = WRW_NORMAL_PENETRATION;
        // SAFETY: valid config and pointers.
        unsafe {
            let m = wrw_model_new(&cfg);
            assert!(!m.is_null());
            let mut st = state();
            st.y = y;
            st.z = -8e-5;
            let mut r = WrwResult::default();
            assert_eq!(wrw_model_evaluate(m, &st, &mut r), 0);
            wrw_model_free(m);
            r
        }
    };
    let cases = [
        (0.0, WRW_CONTACT_HERTZ),
        (2e-3, WRW_CONTACT_KP),
        (-4e-3, WRW_CONTACT_RNHM),
    ];
    let solo: Vec<WrwResult> = cases.iter().map(|&(y, m)| run(y, m)).collect();
    let par: Vec<WrwResult> = std::thread::scope(|s| {
        let h: Vec<_> = cases
            .iter()
            .map(|&(y, m)| s.spawn(move || run(y, m)))
            .collect();
        h.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(par, solo);
    // the lifted wheelset: no force, no patch
    let mut cfg = config();
    cfg.normal_mode = WRW_NORMAL_PENETRATION;
    // SAFETY: valid config and pointers.
    unsafe {
        let m = wrw_model_new(&cfg);
        let mut st = state();
        st.z = 1e-3;
        let mut r = WrwResult::default();
        assert_eq!(wrw_model_evaluate(m, &st, &mut r), 0);
        assert_eq!(r.wheels[0].n_patches + r.wheels[1].n_patches, 0);
        assert_eq!(r.wheels[0].force, [0.0; 3]);
        wrw_model_free(m);
    }
}

/// The wear grid, the depth per revolution and the rigid slip on the contact trace through the
/// C API: the core's, in SI units; refused before a successful evaluation, for a bad side and a
/// NULL array; the wear settings of the config reach the model.
#[test]
fn wear_arrays_equal_the_core_s() {
    let cfg = config();
    // SAFETY: valid config, live model, arrays of the lengths passed (or NULL with 0).
    unsafe {
        let m = wrw_model_new(&cfg);
        assert!(!m.is_null(), "{}", last_error());
        let n = wrw_model_wear_grid(m, 0, std::ptr::null_mut(), 0);
        assert_eq!(n, 201);
        let mut grid = vec![0.0; n as usize];
        assert_eq!(wrw_model_wear_grid(m, 0, grid.as_mut_ptr(), grid.len()), n);
        let mut ev = Evaluator::new(&Parameters::default(), None).unwrap();
        let want: Vec<f64> = ev
            .model()
            .wear_grid(0)
            .lateral()
            .iter()
            .map(|y| y * 1e-3)
            .collect();
        assert_eq!(grid, want);
        let mut rev = vec![0.0; n as usize];
        assert_eq!(
            wrw_model_wear_per_revolution(m, 0, rev.as_mut_ptr(), rev.len()),
            -1
        );
        assert!(
            last_error().contains("no successful wrw_model_evaluate"),
            "{}",
            last_error()
        );
        let mut st = state();
        st.y = 3e-3;
        let mut r = WrwResult::default();
        assert_eq!(wrw_model_evaluate(m, &st, &mut r), 0);
        ev.evaluate(&st, None).unwrap();
        for s in 0..2 {
            assert_eq!(
                wrw_model_wear_per_revolution(m, s, rev.as_mut_ptr(), rev.len()),
                n
            );
            let want: Vec<f64> = ev
                .model()
                .wear_per_revolution(s as usize)
                .iter()
                .map(|d| d * 1e-3)
                .collect();
            assert_eq!(rev, want);
            assert!(rev.iter().any(|&d| d > 0.0));
            let mut slip = vec![0.0; n as usize];
            assert_eq!(
                wrw_model_rigid_slip_trace(m, s, slip.as_mut_ptr(), slip.len()),
                n
            );
            assert_eq!(slip, ev.model().rigid_slip_trace(s as usize));
            // the patch extent on the wheel, in m
            let p = &r.wheels[s as usize].patches[0];
            assert!(p.y_wheel_range[0] < p.y_wheel && p.y_wheel < p.y_wheel_range[1]);
        }
        // fewer values than points: n written, the count returned
        let mut few = [0.0; 3];
        assert_eq!(wrw_model_wear_grid(m, 1, few.as_mut_ptr(), 3), n);
        assert_eq!(few[..], grid[..3]);
        assert_eq!(wrw_model_wear_grid(m, 2, few.as_mut_ptr(), 3), -1);
        assert!(last_error().contains("side = 2"), "{}", last_error());
        assert_eq!(wrw_model_wear_grid(m, 0, std::ptr::null_mut(), 3), -1);
        assert!(last_error().contains("out is NULL"), "{}", last_error());
        assert_eq!(
            wrw_model_wear_grid(std::ptr::null(), 0, few.as_mut_ptr(), 3),
            -1
        );
        // after a failed evaluation the arrays are refused
        let mut bad = state();
        bad.speed = f64::NAN;
        assert_eq!(wrw_model_evaluate(m, &bad, &mut r), -1);
        assert_eq!(wrw_model_rigid_slip_trace(m, 0, few.as_mut_ptr(), 3), -1);
        wrw_model_free(m);

        // the config's wear settings: the distance slid wears far less than the distance rolled
        let mut total = |cfg: &WrwConfig| {
            let m = wrw_model_new(cfg);
            assert!(!m.is_null(), "{}", last_error());
            assert_eq!(wrw_model_evaluate(m, &st, &mut r), 0);
            let mut v = vec![0.0; 201];
            wrw_model_wear_per_revolution(m, 0, v.as_mut_ptr(), v.len());
            wrw_model_free(m);
            v.iter().sum::<f64>()
        };
        let mut slid = config();
        slid.wear_distance = WRW_WEAR_DISTANCE_SLID;
        let (a, b) = (total(&config()), total(&slid));
        assert!(a > 0.0 && b > 0.0 && b < 0.05 * a, "{a} {b}");
        let mut other = config();
        other.wear_law = WRW_WEAR_ARCHARD;
        other.hardness = 3.0e9;
        assert!(total(&other) != a);
        other.wear_law = 9;
        assert!(wrw_model_new(&other).is_null());
        assert!(last_error().contains("wear_law = 9"), "{}", last_error());
        let mut other = config();
        other.wear_grid_to = other.wear_grid_from;
        assert!(wrw_model_new(&other).is_null());
        assert!(last_error().contains("wearGridFrom"), "{}", last_error());
    }
}

#[test]
fn the_loaded_library_reports_the_abi_version_of_its_header() {
    assert_eq!(wrw_abi_version(), WRW_ABI_VERSION);
    let header = std::fs::read_to_string("include/wheel_rail_wear.h").unwrap();
    assert!(header.contains(&format!("#define WRW_ABI_VERSION {WRW_ABI_VERSION}")));
}

/// The C API's wear accumulation and profile update are the FMU's (one implementation,
/// `wear::accumulate`): over 40 steps with profile updates every metre, the accumulated depth,
/// the totals, the update count and the forces on the worn wheels equal the FMU's bit for bit.
#[test]
fn wear_accumulation_and_profile_updates_equal_the_fmu_s() {
    use fmi_host::{Fmu, Log};
    let vr = |n: &str| {
        wheel_rail_wear::boundary::variables::variables()
            .into_iter()
            .find(|v| v.name == n)
            .unwrap_or_else(|| panic!("{n}"))
            .vr
    };
    let log = Log::default();
    let fmu = Fmu::new("fmu", &log);
    assert_eq!(
        fmu.set_ints(&[
            (vr("normalMode"), 1),
            (vr("contactModel"), 1),
            (vr("profileUpdate"), 2)
        ]),
        0
    );
    assert_eq!(
        fmu.set_reals(&[
            (vr("ws.z"), -8e-5),
            (vr("wearScale"), 1e6),
            (vr("profileUpdateDistance"), 1.0)
        ]),
        0
    );
    assert_eq!(fmu.initialise(), 0);
    let mut cfg = config();
    cfg.normal_mode = WRW_NORMAL_PENETRATION;
    cfg.contact_model = WRW_CONTACT_HERTZ;
    cfg.wear_scale = 1e6;
    cfg.profile_update = WRW_PROFILE_UPDATE_DISTANCE;
    cfg.profile_update_distance = 1.0;
    let depth_vrs: Vec<u32> = (1..=201)
        .map(|i| vr(&format!("left.wearDepth[{i}]")))
        .collect();
    let h = 1e-3;
    // SAFETY: valid config, live model, arrays of the lengths passed.
    unsafe {
        let m = wrw_model_new(&cfg);
        assert!(!m.is_null(), "{}", last_error());
        let mut updates = 0;
        for k in 0..40 {
            let t = k as f64 * h;
            let (y, vy) = (3e-3 * (t * 9.0).sin(), 0.027 * (t * 9.0).cos());
            assert_eq!(fmu.set_reals(&[(vr("ws.y"), y), (vr("ws.vy"), vy)]), 0);
            // the forces the step's wear comes from (after a profile update inside the step the
            // FMU's outputs are those of the worn wheels)
            let fy = fmu.get_reals(&[vr("left.Fy")]).1[0];
            assert_eq!(fmu.do_step(t, h), 0);
            let mut st = state();
            (st.y, st.z, st.vy) = (y, -8e-5, vy);
            let mut r = WrwResult::default();
            assert_eq!(wrw_model_evaluate(m, &st, &mut r), 0, "{}", last_error());
            assert_eq!(r.wheels[0].force[1].to_bits(), fy.to_bits(), "step {k}");
            match wrw_model_wear_step(m, h, st.speed) {
                1 => {
                    assert_eq!(wrw_model_profile_update(m), 0, "{}", last_error());
                    updates += 1;
                }
                0 => {}
                _ => panic!("{}", last_error()),
            }
            let mut depth = vec![0.0; 201];
            assert_eq!(wrw_model_wear_depth(m, 0, depth.as_mut_ptr(), 201), 201);
            let want = fmu.get_reals(&depth_vrs).1;
            assert!(
                depth
                    .iter()
                    .zip(&want)
                    .all(|(a, b)| a.to_bits() == b.to_bits()),
                "step {k}"
            );
            let mut tot = WrwWearTotals::default();
            assert_eq!(wrw_model_wear_totals(m, &mut tot), 0);
            assert_eq!(
                tot.updates as i32,
                fmu.get_ints(&[vr("profileUpdates")]).1[0]
            );
            assert_eq!(
                tot.max_depth[0].to_bits(),
                fmu.get_reals(&[vr("left.wearDepthMax")]).1[0].to_bits()
            );
            assert_eq!(
                tot.worn_mass[1].to_bits(),
                fmu.get_reals(&[vr("right.wornMass")]).1[0].to_bits()
            );
            let rolled = fmu.get_reals(&[vr("distance")]).1[0];
            assert!(
                (tot.rolled - rolled).abs() <= 1e-12 * rolled,
                "{} vs {rolled}",
                tot.rolled
            );
        }
        assert!(updates >= 3, "{updates}");
        // errors: a negative step; reset goes back to no wear and the unworn wheels
        assert_eq!(wrw_model_wear_step(m, -1.0, 80.0), -1);
        assert!(last_error().contains("h = -1 s"), "{}", last_error());
        assert_eq!(wrw_model_wear_reset(m), 0);
        assert_eq!(wrw_model_wear_step(m, h, 80.0), -1);
        let mut tot = WrwWearTotals::default();
        assert_eq!(wrw_model_wear_totals(m, &mut tot), 0);
        assert_eq!((tot.updates, tot.rolled, tot.max_depth[0]), (0, 0.0, 0.0));
        wrw_model_free(m);
    }
}
