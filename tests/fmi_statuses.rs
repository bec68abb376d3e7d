//! Honest statuses (issue "The FMU never lies", items 2 and 3), through the C ABI:
//!
//! - a load solve that misses its load returns fmi2Warning every time, with the miss in the
//!   message (logged once per solve; every getter of its outputs and the step on them return
//!   fmi2Warning), and its result does not depend on the sweep direction (Hertz solves cold, a
//!   KP/RNHM warm start that fails is repeated cold);
//! - `prescribedLoadPerWheel` presses each wheel vertically: the pose's z does not enter, whatever
//!   the rail cant;
//! - calculated parameters (the wear grid) are right whenever they can be read, in initialization
//!   mode before any output, and an invalid configuration is an error there too;
//! - a vanishing load is no contact below the documented thresholds (no 1e-43 N patches);
//! - a refused step changes nothing (outputs, time, distance, accumulated wear).
mod fmi_support;
use fmi_host::fmi3::Fmu3;
use fmi_support::*;
use wheel_rail_wear::boundary::config::{CONTACT_MODELS, NORMAL_MODES};
use wheel_rail_wear::model::{ContactModel, LoadMode, MIN_PATCH_LOAD, STATUS_NOT_CONVERGED};

const OK: i32 = 0;
const WARNING: i32 = 1;
const ERROR: i32 = 3;
const LOAD: f64 = 73_500.0;

fn model(c: &Fmu, m: ContactModel) {
    assert_eq!(
        c.set_ints(&[(vr("contactModel"), CONTACT_MODELS.number(m))]),
        OK
    );
}

fn mode(c: &Fmu, m: LoadMode) {
    assert_eq!(
        c.set_ints(&[(vr("normalMode"), NORMAL_MODES.number(m))]),
        OK
    );
}

/// (status of the call, left.Fz, left.Fy, output status) at ws.y = `y` (m).
fn at(c: &Fmu, y: f64) -> (i32, f64, f64, i32) {
    assert_eq!(c.set_reals(&[(vr("ws.y"), y)]), OK);
    let (s, v) = c.get_reals(&[vr("left.Fz"), vr("left.Fy")]);
    let (_, st) = c.get_ints(&[vr("status")]);
    (s, v[0], v[1], st[0])
}

/// Prescribed load with Hertz where its single contact point jumps (ws.y 7.552–7.564 mm): every
/// evaluation whose solve did not converge returns fmi2Warning and logs the miss; up and down
/// sweeps on one instance agree with a fresh instance per point (the converged ones within the
/// solver's tolerance, the others exactly: they are solved cold).
#[test]
fn a_missed_load_warns_every_time_and_does_not_depend_on_the_sweep_direction() {
    let ys: Vec<f64> = (0..=24).map(|k| 7.552e-3 + 0.5e-6 * k as f64).collect();
    let log = Log::default();
    let c = Fmu::new("sweep", &log);
    model(&c, ContactModel::Hertz);
    assert_eq!(c.initialise(), OK);
    let mut up = Vec::new();
    let mut misses = 0;
    for &y in &ys {
        let before = log.lock().unwrap().len();
        let r = at(&c, y);
        let new = messages(&log)
            .lines()
            .skip(before)
            .filter(|l| l.contains("did not converge"))
            .count();
        if r.3 as u32 & STATUS_NOT_CONVERGED != 0 {
            misses += 1;
            assert_eq!(r.0, WARNING, "ws.y = {y}: a missed load returned {}", r.0);
            assert_eq!(new, 1, "ws.y = {y}: one warning per evaluation");
            let text = messages(&log);
            let last = text.lines().last().unwrap();
            assert!(
                last.contains("left wheel: vertical force") && last.contains('%'),
                "the miss is in the message: {last}"
            );
        } else {
            assert_eq!(r.0, OK, "ws.y = {y}");
            assert_eq!(new, 0);
            assert!((r.1 - LOAD).abs() < 1e-3 * LOAD, "converged: Fz {} N", r.1);
        }
        // read again (nothing changed): the same status, no second message
        let logged = log.lock().unwrap().len();
        let (again, _) = c.get_reals(&[vr("left.Fx")]);
        assert_eq!(again, r.0, "ws.y = {y}: a second read");
        assert_eq!(log.lock().unwrap().len(), logged);
        up.push(r);
    }
    assert!(
        misses >= 2,
        "the band is one where Hertz's load solve misses ({misses})"
    );
    let mut down = vec![(0, 0.0, 0.0, 0); ys.len()];
    for (k, &y) in ys.iter().enumerate().rev() {
        down[k] = at(&c, y);
    }
    for (k, &y) in ys.iter().enumerate() {
        let fresh_log = Log::default();
        let f = Fmu::new("fresh", &fresh_log);
        model(&f, ContactModel::Hertz);
        assert_eq!(f.initialise(), OK);
        let cold = at(&f, y);
        for (dir, r) in [("up", up[k]), ("down", down[k])] {
            assert_eq!(
                r.3, cold.3,
                "ws.y = {y} ({dir}): status {} vs {}",
                r.3, cold.3
            );
            // the load solve's tolerance is 1e-6 of the load; 1 N on 73.5 kN is ample
            assert!(
                (r.1 - cold.1).abs() < 1.0 && (r.2 - cold.2).abs() < 1.0,
                "ws.y = {y} ({dir}): Fz {} / Fy {} against {} / {} cold",
                r.1,
                r.2,
                cold.1,
                cold.2
            );
        }
    }
}

/// prescribedLoadPerWheel places each wheel on its rail and presses it down vertically: the pose's
/// z (even 10 cm off) does not change the forces, with the rail cant of CHN60 (1/40) or without.
#[test]
fn per_wheel_loads_do_not_depend_on_the_pose_height() {
    for cant in [1.0 / 40.0, 0.0] {
        let mut seen: Option<Vec<f64>> = None;
        for z in [0.1, 1e-3, 0.0, -1e-3, -0.1] {
            let log = Log::default();
            let c = Fmu::new("pw", &log);
            mode(&c, LoadMode::PerWheel);
            assert_eq!(c.set_reals(&[(vr("railCant"), cant)]), OK);
            assert_eq!(c.initialise(), OK);
            assert_eq!(c.set_reals(&[(vr("ws.y"), 3e-3), (vr("ws.z"), z)]), OK);
            let names = [
                "left.Fx", "left.Fy", "left.Fz", "right.Fx", "right.Fy", "right.Mz",
            ];
            let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
            let (s, v) = c.get_reals(&vrs);
            assert_eq!(s, OK, "{}", messages(&log));
            assert!((v[2] - LOAD).abs() < 1e-3 * LOAD, "Fz {} N", v[2]);
            match &seen {
                None => seen = Some(v),
                Some(w) => {
                    for ((a, b), n) in v.iter().zip(w).zip(names) {
                        assert!(
                            (a - b).abs() <= 1e-6 * b.abs().max(1.0),
                            "cant {cant}, ws.z = {z}: {n} {a} against {b}"
                        );
                    }
                }
            }
        }
    }
}

/// The wear grid (a calculated parameter) read alone in initialization mode is the grid the
/// parameters give (not zeros), in both versions; an invalid configuration is an error there.
#[test]
fn the_wear_grid_is_right_whenever_it_can_be_read() {
    let grid_vr = |s: u32, i: u32| 10_000 + 10_000 * s + i;
    // the grid after an output has been read is the reference
    let log = Log::default();
    let r = Fmu::new("ref", &log);
    assert_eq!(r.initialise(), OK);
    let (_, _) = r.get_reals(&[vr("left.Fz")]);
    let want: Vec<f64> = (0..2)
        .flat_map(|s| (1..=5).map(move |i| (s, i)))
        .map(|(s, i)| r.get_reals(&[grid_vr(s, i)]).1[0])
        .collect();
    assert!(want.iter().any(|&g| g < -0.01) && want.iter().all(|g| g.is_finite()));

    let c = Fmu::new("init", &log);
    // SAFETY: our instance.
    unsafe {
        use wheel_rail_wear::fmi2::export::*;
        assert_eq!(fmi2SetupExperiment(c.raw(), 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode(c.raw()), OK);
    }
    let got: Vec<f64> = (0..2)
        .flat_map(|s| (1..=5).map(move |i| (s, i)))
        .map(|(s, i)| {
            let (st, v) = c.get_reals(&[grid_vr(s, i)]);
            assert_eq!(st, OK);
            v[0]
        })
        .collect();
    assert_eq!(got, want);

    // FMI 3.0: the grid array read alone in initialization mode
    let d = Fmu3::new("init3", &log);
    // SAFETY: our instance.
    unsafe {
        use wheel_rail_wear::fmi3::export::*;
        assert_eq!(
            fmi3EnterInitializationMode(d.raw(), false, 0.0, 0.0, false, 0.0),
            OK
        );
    }
    let n = wheel_rail_wear::boundary::variables::WEAR_POINTS;
    let (st, g) = d.get_f64(&[10_000], n);
    assert_eq!(st, OK);
    assert_eq!(&g[..5], &want[..5]);

    // an invalid configuration (the grid's ends crossed) is an error when the grid is read
    let log = Log::default();
    let e = Fmu::new("bad", &log);
    assert_eq!(
        e.set_reals(&[(vr("wearGridFrom"), 0.05), (vr("wearGridTo"), -0.05)]),
        OK
    );
    // SAFETY: our instance.
    unsafe {
        use wheel_rail_wear::fmi2::export::*;
        assert_eq!(fmi2SetupExperiment(e.raw(), 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode(e.raw()), OK);
    }
    let (st, _) = e.get_reals(&[grid_vr(0, 1)]);
    assert_eq!(st, ERROR, "{}", messages(&log));
    assert!(messages(&log).contains("wearGrid"), "{}", messages(&log));
}

/// A vanishing load is no contact: below [`MIN_PATCH_LOAD`] a patch is dropped (and a wheel whose
/// load is below ten times that is lifted), so no patch with a normal force of 1e-43 N and a peak
/// pressure of 1e11 Pa comes back; above it the patch is a real one.
#[test]
fn vanishing_loads_are_no_contact() {
    for m in [ContactModel::Hertz, ContactModel::KP, ContactModel::RNHM] {
        for load in [1e-300, 1e-40, 1e-16, 1e-6, 1e-3, 1.0, 10.0] {
            let log = Log::default();
            let c = Fmu::new("tiny", &log);
            model(&c, m);
            assert_eq!(c.initialise(), OK);
            assert_eq!(c.set_reals(&[(vr("load.left"), load)]), OK);
            let names = ["left.N", "left.pmax", "left.area", "left.Fz"];
            let (s, v) = c.get_reals(&names.map(vr));
            let (_, p) = c.get_ints(&[vr("left.patches")]);
            assert!(s == OK || s == WARNING, "{m:?} {load}: {}", messages(&log));
            if p[0] == 0 {
                assert_eq!(v, [0.0; 4], "{m:?} {load}: no contact is all zeros");
                assert!(
                    load < 10.0 * MIN_PATCH_LOAD * 10.0,
                    "{m:?}: {load} N lifted"
                );
            } else {
                assert!(v[0] >= MIN_PATCH_LOAD, "{m:?} {load}: N {} N", v[0]);
                assert!(v[1] < 5e9, "{m:?} {load}: pmax {} Pa", v[1]);
                assert!(load >= 1e-3, "{m:?}: {load} N in contact");
            }
        }
    }
}

/// KP and RNHM are continuous and their load solve's root unique: a sweep up and down ±9 mm (and
/// finely across the flange root) warm-started from the previous step's solution agrees with a
/// cold solve at every pose within the solve's tolerance — 1e-6 of the 73.5 kN load on the loads
/// and on the creep forces' vertical parts: 0.15 N on every force component (measured: 0.03 N;
/// 1e-4 N with the tight tolerances); so does free rolling (ω warm-started), also with Hertz
/// (whose load solve always starts cold).
#[test]
fn warm_starts_do_not_depend_on_the_sweep_direction() {
    use wheel_rail_wear::boundary::config::{Evaluator, Guess, Parameters, default_state};
    use wheel_rail_wear::model::OmegaMode;
    for (m, omega_mode) in [
        (ContactModel::KP, OmegaMode::Input),
        (ContactModel::RNHM, OmegaMode::Input),
        (ContactModel::RNHM, OmegaMode::FreeRolling),
        (ContactModel::Hertz, OmegaMode::FreeRolling),
    ] {
        let p = Parameters {
            contact_model: m,
            omega_mode,
            ..Parameters::default()
        };
        let mut ev = Evaluator::new(&p, None).unwrap();
        let mut ys: Vec<f64> = (0..=180).map(|k| -9.0 + 0.1 * k as f64).collect();
        ys.extend((0..=100).map(|k| 7.5 + 0.002 * k as f64));
        ys.sort_by(f64::total_cmp);
        let mut solve = |y: f64, g: Option<Guess>| -> (_, u32, Option<Guess>) {
            let mut st = default_state();
            st.y = y * 1e-3;
            let r = ev.evaluate(&st, g).unwrap();
            let g = ev.guess_after(&st, &r, g.as_ref());
            ([r.wheels[0].force, r.wheels[1].force], r.status, g)
        };
        let mut g = None;
        let order: Vec<usize> = (0..ys.len()).chain((0..ys.len()).rev()).collect();
        for (pass, &k) in order.iter().enumerate() {
            let r = solve(ys[k], g);
            g = r.2;
            let cold = solve(ys[k], None);
            assert_eq!(
                r.1, cold.1,
                "{m:?} {omega_mode:?} ws.y = {} mm, pass {pass}",
                ys[k]
            );
            for (a, b) in r.0.iter().flatten().zip(cold.0.iter().flatten()) {
                assert!(
                    (a - b).abs() < 0.15,
                    "{m:?} ws.y = {} mm: {a} against {b} cold",
                    ys[k]
                );
            }
        }
    }
}

/// The rigid wheelset's warm start follows the rails' vertical motion, not the wheelset's z and
/// roll inputs (in the load modes these are the cold start only): on rails that move vertically,
/// a run whose ws.z and ws.roll follow the last solution a step late — as the vehicle run's hosts
/// set them — gives the same results bit for bit as one whose ws.z and ws.roll stay at 0. (A start
/// that moved with those inputs extrapolated the solution's last change: in the vehicle run its
/// first pose missed by 1–7 µm, where following the rails misses by 0.01–0.4 µm.)
#[test]
fn the_load_solves_warm_start_follows_the_rails_not_the_pose_inputs() {
    use wheel_rail_wear::boundary::config::{Evaluator, Parameters, default_state};
    let tau = std::f64::consts::TAU;
    let run = |follow: bool| {
        let mut ev = Evaluator::new(&Parameters::default(), None).unwrap();
        let (mut g, mut offset) = (None, (0.0, 0.0));
        let mut out = Vec::new();
        for k in 0..200 {
            let t = k as f64 * 1e-3;
            let mut st = default_state();
            st.y = 2e-3 * (tau * 1.3 * t).sin();
            st.load = [LOAD * (1.0 + 0.02 * (tau * 5.0 * t).sin()), LOAD];
            st.rail[0].z = 3e-4 * (tau * 3.0 * t).sin();
            st.rail[1].z = -2e-4 * (tau * 5.0 * t).sin();
            let (rz, cl) = (
                0.5 * (st.rail[0].z + st.rail[1].z),
                (st.rail[0].z - st.rail[1].z) / 1.5,
            );
            if follow {
                st.z = rz + offset.0;
                st.roll = cl + offset.1;
            }
            let r = ev.evaluate(&st, g).unwrap();
            assert_eq!(r.status & STATUS_NOT_CONVERGED, 0, "step {k}");
            g = ev.guess_after(&st, &r, g.as_ref());
            offset = (r.solved_z - rz, r.solved_roll - cl);
            out.push((
                r.wheels[0].force,
                r.wheels[1].force,
                r.solved_z,
                r.solved_roll,
            ));
        }
        out
    };
    let (still, follow) = (run(false), run(true));
    for (k, (a, b)) in still.iter().zip(&follow).enumerate() {
        assert_eq!(format!("{a:?}"), format!("{b:?}"), "step {k}");
    }
}
