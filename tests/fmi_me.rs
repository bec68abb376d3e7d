//! Model exchange and the directional derivatives through the C ABI (issue 14 items 2, 3, 5):
//! the model-exchange outputs equal the co-simulation ones bit for bit on the same inputs, the
//! wear and distance accumulate at completed integrator steps, a profile update is an event,
//! states restore into fresh instances, the derivatives agree with central differences taken
//! from outside, and the errors say what and where.
#![allow(unsafe_code)]

mod fmi_support;

use fmi_host::fmi3::Fmu3;
use fmi_support::*;
use wheel_rail_wear::fmi2::export::*;
use wheel_rail_wear::fmi2::types::EventInfo2;

/// Event mode → continuous-time mode (after initialisation or an event): the event's update,
/// then fmi2EnterContinuousTimeMode. The event info.
fn to_continuous(c: &Fmu) -> EventInfo2 {
    let mut info = EventInfo2::default();
    // SAFETY: a live instance; the info is writable.
    unsafe {
        assert_eq!(fmi2NewDiscreteStates(c.raw(), &mut info), 0);
        assert_eq!(fmi2EnterContinuousTimeMode(c.raw()), 0);
    }
    info
}

/// fmi2CompletedIntegratorStep: (status, enterEventMode).
fn completed(c: &Fmu) -> (i32, bool) {
    let (mut event, mut term) = (7, 7);
    // SAFETY: a live instance; the flags are writable.
    let s = unsafe { fmi2CompletedIntegratorStep(c.raw(), 1, &mut event, &mut term) };
    assert_eq!(term, if s <= 1 { 0 } else { 7 });
    (s, event != 0)
}

fn set_time(c: &Fmu, t: f64) -> i32 {
    // SAFETY: a live instance.
    unsafe { fmi2SetTime(c.raw(), t) }
}

fn bits(c: &Fmu) -> Vec<u64> {
    let (s, x) = c.get_reals(&all_real_vrs());
    assert!(s <= 1, "status {s}");
    x.iter().map(|v| v.to_bits()).collect()
}

/// The inputs of step k: a lateral oscillation with its velocity.
fn inputs(k: usize) -> [(u32, f64); 2] {
    let t = k as f64 * 1e-3;
    [
        (vr("ws.y"), 3e-3 * (t * 9.0).sin()),
        (vr("ws.vy"), 0.027 * (t * 9.0).cos()),
    ]
}

fn same(a: &[u64], b: &[u64], what: &str) {
    assert_eq!(a.len(), b.len(), "{what}: lengths");
    if let Some(i) = (0..a.len()).find(|&i| a[i] != b[i]) {
        let name = &wheel_rail_wear::boundary::variables::variables()
            .into_iter()
            .filter(|v| v.ty == wheel_rail_wear::boundary::variables::VarType::Real)
            .nth(i)
            .unwrap()
            .name;
        panic!(
            "{what}: first difference at {name}: {} vs {}",
            f64::from_bits(a[i]),
            f64::from_bits(b[i])
        );
    }
}

/// Parameter sets: the defaults (RNHM, prescribed load) and Hertz in penetration, both with
/// wear.
fn configure(c: &Fmu, case: usize) {
    if case == 1 {
        assert_eq!(penetration_hertz(c), 0);
        assert_eq!(c.set_reals(&[(vr("ws.z"), -8e-5)]), 0);
    }
    assert_eq!(c.set_reals(&[(vr("wearScale"), 1e4)]), 0);
}

/// On the same inputs, a model-exchange instance (inputs of step k set at the step's end
/// point, t_k + h) and a co-simulation one (inputs of step k held over [t_k, t_k + h]) give the
/// same forces, distance and wear, bit for bit: the completed step accumulates at the end point
/// what the co-simulation step accumulates at its start.
#[test]
fn model_exchange_outputs_and_wear_equal_co_simulation_bit_for_bit() {
    for case in [0, 1] {
        let log = Log::default();
        let cs = Fmu::new("cs", &log);
        let me = Fmu::new_me("me", &log);
        assert!(!me.is_null(), "{}", messages(&log));
        configure(&cs, case);
        configure(&me, case);
        assert_eq!(cs.initialise(), 0, "{}", messages(&log));
        assert_eq!(me.initialise(), 0, "{}", messages(&log));
        same(&bits(&me), &bits(&cs), "after initialisation");
        let info = to_continuous(&me);
        assert_eq!(info.new_discrete_states_needed, 0);
        assert_eq!(info.next_event_time_defined, 0);
        // a step of 2⁻¹⁰ s: t_k + h − t_k is h exactly, as in the co-simulation step
        let h = 1.0 / 1024.0;
        for k in 0..40 {
            let t = k as f64 * h;
            assert_eq!(cs.set_reals(&inputs(k)), 0);
            assert!(cs.do_step(t, h) <= 1);
            // an integrator's stages: a trial evaluation elsewhere, then the accepted point
            assert_eq!(set_time(&me, t + 0.5 * h), 0);
            assert_eq!(me.set_reals(&inputs(k + 7)), 0);
            let _ = bits(&me);
            assert_eq!(set_time(&me, t + h), 0);
            assert_eq!(me.set_reals(&inputs(k)), 0);
            let (s, event) = completed(&me);
            assert!(s <= 1 && !event);
            same(&bits(&me), &bits(&cs), &format!("case {case}, step {k}"));
        }
        let d = me.get_reals(&[vr("distance")]).1[0];
        let v = me.get_reals(&[vr("speed")]).1[0];
        assert!((d - 40.0 * h * v).abs() < 1e-9 * d, "{d}");
    }
}

/// A profile update due after a completed step asks for event mode; it is made in
/// fmi2NewDiscreteStates, and the outputs then equal those of a co-simulation instance that
/// made the same update inside its step.
#[test]
fn a_profile_update_is_an_event() {
    let log = Log::default();
    let cs = Fmu::new("cs", &log);
    let me = Fmu::new_me("me", &log);
    for c in [&cs, &me] {
        configure(c, 1);
        assert_eq!(c.set_ints(&[(vr("profileUpdate"), 2)]), 0);
        assert_eq!(
            c.set_reals(&[(vr("wearScale"), 1e6), (vr("profileUpdateDistance"), 1.0)]),
            0
        );
        assert_eq!(c.initialise(), 0, "{}", messages(&log));
    }
    to_continuous(&me);
    let updates = |c: &Fmu| c.get_ints(&[vr("profileUpdates")]).1[0];
    let mut events = 0;
    let h = 1.0 / 1024.0;
    for k in 0..45 {
        let t = k as f64 * h;
        assert_eq!(cs.set_reals(&inputs(k)), 0);
        assert_eq!(cs.do_step(t, h), 0, "{}", messages(&log));
        assert_eq!(set_time(&me, t + h), 0);
        assert_eq!(me.set_reals(&inputs(k)), 0);
        let (s, event) = completed(&me);
        assert_eq!(s, 0, "{}", messages(&log));
        if event {
            // due, not made: the outputs are still those of the unworn step
            assert_eq!(updates(&me), events);
            // SAFETY: a live instance.
            assert_eq!(unsafe { fmi2EnterEventMode(me.raw()) }, 0);
            to_continuous(&me);
            events += 1;
        }
        assert_eq!(updates(&me), updates(&cs), "step {k}");
        same(&bits(&me), &bits(&cs), &format!("step {k}"));
    }
    assert!(events >= 3, "{events} events");
}

/// A model-exchange state serialised in continuous-time mode restores into a model-exchange
/// instance fresh from fmi2Instantiate (no initialization mode) and continues bit for bit; a
/// co-simulation instance refuses it.
#[test]
fn a_model_exchange_state_restores_into_a_fresh_instance() {
    let log = Log::default();
    let me = Fmu::new_me("me", &log);
    assert_eq!(me.initialise(), 0);
    to_continuous(&me);
    let go = |c: &Fmu, from: usize| -> Vec<u64> {
        let mut out = bits(c);
        for k in from..from + 10 {
            assert_eq!(set_time(c, (k + 1) as f64 * 1e-3), 0);
            assert_eq!(c.set_reals(&inputs(k)), 0);
            assert!(completed(c).0 <= 1);
            out.extend(bits(c));
        }
        out
    };
    go(&me, 0);
    // mid-step: the time set ahead of the last completed step
    assert_eq!(set_time(&me, 10.5e-3), 0);
    let bytes = unsafe {
        // SAFETY: a live instance and its state.
        let mut st = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(me.raw(), &mut st), 0);
        let mut n = 0;
        assert_eq!(fmi2SerializedFMUstateSize(me.raw(), st, &mut n), 0);
        let mut b = vec![0 as std::ffi::c_char; n];
        assert_eq!(fmi2SerializeFMUstate(me.raw(), st, b.as_mut_ptr(), n), 0);
        assert_eq!(fmi2FreeFMUstate(me.raw(), &mut st), 0);
        b
    };
    let want = go(&me, 10);
    let fresh = Fmu::new_me("fresh", &log);
    let cs = Fmu::new("cs", &log);
    // SAFETY: live instances; the bytes of a serialised state.
    unsafe {
        let mut st = std::ptr::null_mut();
        assert_eq!(
            fmi2DeSerializeFMUstate(fresh.raw(), bytes.as_ptr(), bytes.len(), &mut st),
            0
        );
        assert_eq!(fmi2SetFMUstate(fresh.raw(), st), 0);
        assert_eq!(fmi2FreeFMUstate(fresh.raw(), &mut st), 0);
        assert_eq!(
            fmi2DeSerializeFMUstate(cs.raw(), bytes.as_ptr(), bytes.len(), &mut st),
            3
        );
    }
    assert!(
        messages(&log).contains("saved by a model-exchange instance"),
        "{}",
        messages(&log)
    );
    same(&go(&fresh, 10), &want, "restored");
}

/// The errors of the model-exchange functions name the function and why.
#[test]
fn model_exchange_calls_are_checked() {
    let log = Log::default();
    let cs = Fmu::new("cs", &log);
    let me = Fmu::new_me("me", &log);
    assert_eq!(cs.initialise(), 0);
    assert_eq!(me.initialise(), 0);
    let last = || {
        messages(&log)
            .lines()
            .last()
            .unwrap_or_default()
            .to_string()
    };
    // SAFETY: live instances; NULL arrays with a count of 0, or a count the FMU refuses first.
    unsafe {
        assert_eq!(fmi2SetTime(cs.raw(), 0.0), 3);
        assert!(
            last().contains("fmi2SetTime: this is a co-simulation instance"),
            "{}",
            last()
        );
        assert_eq!(fmi2DoStep(me.raw(), 0.0, 1e-3, 0), 3);
        assert!(
            last().contains("fmi2DoStep: this is a model-exchange instance"),
            "{}",
            last()
        );
        // in event mode: no completed steps
        let (mut e, mut t) = (0, 0);
        assert_eq!(fmi2CompletedIntegratorStep(me.raw(), 1, &mut e, &mut t), 3);
        assert!(
            last().contains("not allowed in state EventMode"),
            "{}",
            last()
        );
        assert_eq!(fmi2GetDerivatives(me.raw(), std::ptr::null_mut(), 0), 0);
        assert_eq!(fmi2GetEventIndicators(me.raw(), std::ptr::null_mut(), 0), 0);
        let mut x = [0.0];
        assert_eq!(fmi2GetContinuousStates(me.raw(), x.as_mut_ptr(), 1), 3);
        assert!(
            last().contains("nx = 1: this FMU has no continuous states"),
            "{}",
            last()
        );
        to_continuous(&me);
        assert_eq!(fmi2SetTime(me.raw(), 2e-3), 0);
        assert_eq!(completed(&me).0, 0);
        assert_eq!(fmi2SetTime(me.raw(), -1e-3), 3);
        assert!(
            last().contains("before the completed integrator step before the last one"),
            "{}",
            last()
        );
        assert_eq!(fmi2NewDiscreteStates(me.raw(), std::ptr::null_mut()), 3);
        assert!(last().contains("NULL"), "{}", last());
        assert_eq!(fmi2Terminate(me.raw()), 0);
    }
}

/// The outputs whose derivatives are checked: forces and moments of both wheels, the first
/// patch's normal force and creep forces.
const UNKNOWNS: &[&str] = &[
    "left.Fx",
    "left.Fy",
    "left.Fz",
    "left.Mx",
    "left.Mz",
    "right.Fx",
    "right.Fy",
    "right.Fz",
    "right.Mx",
    "right.Mz",
    "left.p1.N",
    "left.p1.Tlong",
    "left.p1.Tlat",
];

/// The kinematic inputs, with the step of the central difference taken from outside (10 × the
/// FMU's own: a different step, so that the comparison tests the scheme, not the same numbers).
const KNOWNS: &[(&str, f64)] = &[
    ("ws.y", 1e-6),
    ("ws.z", 1e-6),
    ("ws.roll", 1e-6),
    ("ws.yaw", 1e-6),
    ("ws.vy", 1e-4),
    ("ws.vz", 1e-4),
    ("ws.rollRate", 1e-3),
    ("ws.yawRate", 1e-3),
    ("ws.omega", 1e-3),
    ("rail.left.y", 1e-6),
    ("rail.left.z", 1e-6),
    ("rail.right.vy", 1e-4),
];

/// The Jacobian column of `known` from outside: set the input ± h, read the outputs.
fn outside_column(c: &Fmu, known: u32, x0: f64, h: f64, unknowns: &[u32]) -> Vec<f64> {
    assert_eq!(c.set_reals(&[(known, x0 + h)]), 0);
    let (s, p) = c.get_reals(unknowns);
    assert!(s <= 1);
    assert_eq!(c.set_reals(&[(known, x0 - h)]), 0);
    let (s, m) = c.get_reals(unknowns);
    assert!(s <= 1);
    assert_eq!(c.set_reals(&[(known, x0)]), 0);
    p.iter().zip(&m).map(|(a, b)| (a - b) / (2.0 * h)).collect()
}

/// Decided before measuring: per column (one input), the largest difference between the FMU's
/// derivative and the outside central difference, relative to the column's largest entry, is
/// at most 1e-3 in penetration mode (the force element's mode: no iterative solve of the pose,
/// so both are limited by their O(h²) truncation only), for Hertz and for the RNHM default.
/// The measured values are printed (docs/fmu.md, "Directional derivatives").
#[test]
fn directional_derivatives_agree_with_central_differences_from_outside() {
    let unknowns: Vec<u32> = UNKNOWNS.iter().map(|n| vr(n)).collect();
    for (model, cm) in [("Hertz", 1), ("RNHM", 3)] {
        let log = Log::default();
        let c = Fmu::new_me("jac", &log);
        assert_eq!(
            c.set_ints(&[(vr("normalMode"), 1), (vr("contactModel"), cm)]),
            0
        );
        assert_eq!(
            c.set_reals(&[
                (vr("ws.y"), 3e-3),
                (vr("ws.z"), -8e-5),
                (vr("ws.yaw"), 1e-3),
                (vr("ws.vy"), 0.02),
            ]),
            0
        );
        assert_eq!(c.initialise(), 0, "{}", messages(&log));
        to_continuous(&c);
        let before = bits(&c);
        let mut worst = 0.0f64;
        for &(name, h) in KNOWNS {
            let k = vr(name);
            let (s, inside) = c.derivative(&unknowns, &[k], &[1.0]);
            assert_eq!(s, 0, "{}", messages(&log));
            // the call changed nothing
            same(&bits(&c), &before, &format!("after d/d{name}"));
            let x0 = c.get_reals(&[k]).1[0];
            let outside = outside_column(&c, k, x0, h, &unknowns);
            let scale = outside.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            let err = inside
                .iter()
                .zip(&outside)
                .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
            let rel = if scale > 0.0 { err / scale } else { err };
            eprintln!("{model}: d/d{name}: column scale {scale:.4e}, relative error {rel:.2e}");
            worst = worst.max(rel);
            assert!(
                rel <= 1e-3,
                "{model} d/d{name}: {inside:?}\nvs outside {outside:?}"
            );
        }
        eprintln!("{model}: worst relative column error {worst:.2e}");
        // a combined seed is the sum of the columns (linearity of the scheme at small steps)
        let ks: Vec<u32> = ["ws.y", "ws.yaw"].iter().map(|n| vr(n)).collect();
        let both = c.derivative(&unknowns, &ks, &[1.0, 2.0]).1;
        let y = c.derivative(&unknowns, &ks[..1], &[1.0]).1;
        let yaw = c.derivative(&unknowns, &ks[1..], &[1.0]).1;
        for i in 0..unknowns.len() {
            let sum = y[i] + 2.0 * yaw[i];
            assert!(
                (both[i] - sum).abs() <= 1e-3 * sum.abs().max(1.0),
                "{}: {} vs {sum}",
                UNKNOWNS[i],
                both[i]
            );
        }
        // the wear and distance do not depend on the inputs at an instant
        let acc = [vr("distance"), vr("left.wearDepthMax")];
        assert_eq!(c.derivative(&acc, &ks[..1], &[1.0]).1, vec![0.0, 0.0]);
    }
}

/// Derivative calls leave the run as it would be without them, bit for bit (co-simulation).
#[test]
fn derivative_calls_do_not_change_the_run() {
    let run = |with: bool| {
        let log = Log::default();
        let c = Fmu::new("cs", &log);
        assert_eq!(c.initialise(), 0);
        let mut out = Vec::new();
        for k in 0..20 {
            assert_eq!(c.set_reals(&inputs(k)), 0);
            if with {
                let u = [vr("left.Fy"), vr("right.Fz")];
                assert!(c.derivative(&u, &[vr("ws.y"), vr("ws.z")], &[1.0, 0.5]).0 <= 1);
            }
            assert!(c.do_step(k as f64 * 1e-3, 1e-3) <= 1);
            out.extend(bits(&c));
        }
        out
    };
    same(&run(true), &run(false), "with derivative calls");
}

/// FMI 3.0: model exchange and the derivatives on the same instance (the same numbers as FMI
/// 2.0's).
#[test]
fn fmi3_model_exchange_and_derivatives() {
    use wheel_rail_wear::fmi3::export::*;
    let log = Log::default();
    let me3 = Fmu3::new_me("me3", &log);
    let me2 = Fmu::new_me("me2", &log);
    assert!(!me3.is_null(), "{}", messages(&log));
    assert_eq!(me3.initialise(), 0, "{}", messages(&log));
    assert_eq!(me2.initialise(), 0);
    to_continuous(&me2);
    // SAFETY: a live instance; NULL out-arguments are allowed by fmi3UpdateDiscreteStates.
    unsafe {
        let mut n = 9;
        assert_eq!(fmi3GetNumberOfContinuousStates(me3.raw(), &mut n), 0);
        assert_eq!(n, 0);
        assert_eq!(fmi3GetNumberOfEventIndicators(me3.raw(), &mut n), 0);
        assert_eq!(n, 0);
        let mut need = true;
        assert_eq!(
            fmi3UpdateDiscreteStates(
                me3.raw(),
                &mut need,
                std::ptr::null_mut(),
                std::ptr::null_mut(),
                std::ptr::null_mut(),
                std::ptr::null_mut(),
                std::ptr::null_mut()
            ),
            0
        );
        assert!(!need);
        assert_eq!(fmi3EnterContinuousTimeMode(me3.raw()), 0);
        for k in 0..10 {
            let t = (k + 1) as f64 * 1e-3;
            assert_eq!(fmi3SetTime(me3.raw(), t), 0);
            assert_eq!(me3.set_f64(&inputs(k)), 0);
            let (mut e, mut term) = (true, true);
            assert_eq!(
                fmi3CompletedIntegratorStep(me3.raw(), true, &mut e, &mut term),
                0
            );
            assert!(!e && !term);
            assert_eq!(set_time(&me2, t), 0);
            assert_eq!(me2.set_reals(&inputs(k)), 0);
            assert_eq!(completed(&me2).0, 0);
        }
        let u = [vr("left.Fy"), vr("left.Fz"), vr("distance")];
        let k = [vr("ws.y"), vr("ws.omega")];
        let d3 = me3.derivative(&u, &k, &[1.0, 3.0]);
        let d2 = me2.derivative(&u, &k, &[1.0, 3.0]);
        assert_eq!(d3.0, 0, "{}", messages(&log));
        assert_eq!(d3, d2);
        assert_eq!(me3.get_f64(&u, 3).1, me2.get_reals(&u).1);
        // nSeed must match nKnowns for scalar knowns
        let mut out = [0.0; 3];
        assert_eq!(
            fmi3GetDirectionalDerivative(
                me3.raw(),
                u.as_ptr(),
                3,
                k.as_ptr(),
                2,
                [1.0].as_ptr(),
                1,
                out.as_mut_ptr(),
                3
            ),
            3
        );
        assert!(messages(&log).contains("nSeed = 1 for nKnowns = 2"));
    }
}

/// The review's cases: fmi2SetTime may go back to the completed step before the last one (not
/// before it); fmi2Terminate from continuous-time mode accumulates the way since the last
/// completed step; a derivative right after a state is restored into a fresh instance works, and
/// a known listed twice adds its seeds; FMI 3.0 allows fmi3SetTime and fmi3EnterEventMode in
/// continuous-time mode only.
#[test]
fn set_time_terminate_and_derivatives_after_a_restore() {
    let log = Log::default();
    let me = Fmu::new_me("me", &log);
    assert_eq!(penetration_hertz(&me), 0);
    assert_eq!(me.set_reals(&[(vr("ws.z"), -8e-5), (vr("ws.y"), 3e-3)]), 0);
    assert_eq!(me.initialise(), 0);
    to_continuous(&me);
    let speed = me.get_reals(&[vr("speed")]).1[0];
    for t in [1e-3, 2e-3] {
        assert_eq!(set_time(&me, t), 0);
        assert_eq!(completed(&me).0, 0);
    }
    // back within the last step: allowed; before the step before it: refused
    assert_eq!(set_time(&me, 1.5e-3), 0, "{}", messages(&log));
    assert_eq!(completed(&me).0, 0);
    let d = me.get_reals(&[vr("distance")]).1[0];
    assert!(
        (d - 2e-3 * speed).abs() < 1e-12,
        "{d}: nothing counted twice"
    );
    assert_eq!(set_time(&me, 0.9e-3), 3);
    assert_eq!(set_time(&me, 3e-3), 0);
    // SAFETY: a live instance.
    assert_eq!(unsafe { fmi2Terminate(me.raw()) }, 0);
    let d = me.get_reals(&[vr("distance")]).1[0];
    assert!(
        (d - 3e-3 * speed).abs() < 1e-12,
        "{d}: the way to the end counted"
    );

    // a derivative on a state restored into a fresh instance
    let c = Fmu::new("cs", &log);
    assert_eq!(penetration_hertz(&c), 0);
    assert_eq!(c.set_reals(&[(vr("ws.z"), -8e-5), (vr("ws.y"), 3e-3)]), 0);
    assert_eq!(c.initialise(), 0);
    let (u, k) = ([vr("left.Fy"), vr("left.Fz")], [vr("ws.y")]);
    let want = c.derivative(&u, &k, &[2.0]);
    assert_eq!(want.0, 0);
    let fresh = Fmu::new("fresh", &log);
    // SAFETY: live instances and their states.
    unsafe {
        let mut st = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(c.raw(), &mut st), 0);
        let mut n = 0;
        assert_eq!(fmi2SerializedFMUstateSize(c.raw(), st, &mut n), 0);
        let mut b = vec![0 as std::ffi::c_char; n];
        assert_eq!(fmi2SerializeFMUstate(c.raw(), st, b.as_mut_ptr(), n), 0);
        let mut st2 = std::ptr::null_mut();
        assert_eq!(
            fmi2DeSerializeFMUstate(fresh.raw(), b.as_ptr(), n, &mut st2),
            0
        );
        assert_eq!(fmi2SetFMUstate(fresh.raw(), st2), 0);
        fmi2FreeFMUstate(c.raw(), &mut st);
        fmi2FreeFMUstate(fresh.raw(), &mut st2);
    }
    assert_eq!(fresh.derivative(&u, &k, &[2.0]), want, "{}", messages(&log));
    // the same known twice: the seeds add
    let twice = c.derivative(&u, &[k[0], k[0]], &[1.0, 1.0]);
    for (a, b) in twice.1.iter().zip(&want.1) {
        assert!((a - b).abs() <= 1e-6 * b.abs(), "{a} vs {b}");
    }

    // FMI 3.0: fmi3SetTime and fmi3EnterEventMode in continuous-time mode only
    use wheel_rail_wear::fmi3::export::*;
    let m3 = Fmu3::new_me("me3", &log);
    assert_eq!(m3.initialise(), 0);
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(fmi3SetTime(m3.raw(), 0.0), 3);
        assert_eq!(fmi3EnterEventMode(m3.raw()), 3);
        let n = std::ptr::null_mut();
        assert_eq!(
            fmi3UpdateDiscreteStates(m3.raw(), n, n, n, n, n, std::ptr::null_mut()),
            0
        );
        assert_eq!(fmi3EnterContinuousTimeMode(m3.raw()), 0);
        assert_eq!(fmi3SetTime(m3.raw(), 1e-3), 0);
        assert_eq!(fmi3EnterEventMode(m3.raw()), 0);
    }
    let cs3 = Fmu3::new("cs3", &log);
    let mut count = 7usize;
    // SAFETY: a live instance; a writable count.
    assert_eq!(
        unsafe { fmi3GetNumberOfContinuousStates(cs3.raw(), &mut count) },
        3
    );
}
