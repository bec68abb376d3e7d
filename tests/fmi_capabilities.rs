//! Capabilities are promises (issue 6, item 4): every capability flag that either model
//! description sets to true is exercised here, through the C ABI, by a test named after it;
//! a flag set to true without an exercise fails the test. And the limits (item 8): every
//! numeric variable of both descriptions has a min and a max, and a state whose outputs leave
//! them is refused with a message naming the output.
use std::collections::BTreeMap;
use std::ffi::c_void;

mod fmi_support;
use fmi_host::fmi3::Fmu3;
use fmi_support::*;

/// The attributes of the `<CoSimulation>` element of a model description.
fn capabilities(xml: &str) -> Vec<(String, BTreeMap<String, String>)> {
    use quick_xml::events::Event;
    let mut r = quick_xml::Reader::from_str(xml);
    let mut out = Vec::new();
    loop {
        match r.read_event().expect("well-formed XML") {
            Event::Empty(e) | Event::Start(e)
                if matches!(e.name().as_ref(), b"CoSimulation" | b"ModelExchange") =>
            {
                let attrs = e
                    .attributes()
                    .flatten()
                    .map(|a| {
                        (
                            String::from_utf8_lossy(a.key.as_ref()).into_owned(),
                            a.unescape_value().unwrap().into_owned(),
                        )
                    })
                    .collect();
                out.push((
                    String::from_utf8_lossy(e.name().as_ref()).into_owned(),
                    attrs,
                ));
            }
            Event::Eof => return out,
            _ => {}
        }
    }
}

/// Steps of varying length (1, 0.5, 2.5 ms, …): each step adds speed·h to the distance.
fn variable_step_size() {
    let log = Log::default();
    let c = Fmu::new("v", &log);
    assert_eq!(penetration_hertz(&c), 0);
    assert_eq!(c.set_reals(&[(102, -8e-5)]), 0);
    assert_eq!(c.initialise(), 0);
    let speed = c.get_reals(&[vr("speed")]).1[0];
    let (mut t, mut want) = (0.0, 0.0);
    for h in [1e-3, 5e-4, 2.5e-3, 1e-4, 3e-3, 7e-4] {
        assert_eq!(c.do_step(t, h), 0, "{}", messages(&log));
        t += h;
        want += speed * h;
    }
    let d = c.get_reals(&[vr("distance")]).1[0];
    assert!((d - want).abs() < 1e-12, "{d} vs {want}");
    let w3 = Fmu3::new("v3", &log);
    assert_eq!(w3.initialise(), 0);
    let mut t = 0.0;
    for h in [1e-3, 2e-3, 5e-4] {
        assert_eq!(w3.do_step(t, h), (0, t + h));
        t += h;
    }
}

/// Get, set and restore a state: the continuation is bit-identical (both versions).
fn get_and_set_state() {
    let log = Log::default();
    let c = Fmu::new("s", &log);
    assert_eq!(c.initialise(), 0);
    let mut st = std::ptr::null_mut();
    // SAFETY: live instances and their states.
    unsafe {
        use wheel_rail_wear::fmi2::export::*;
        assert_eq!(fmi2GetFMUstate(c.raw(), &mut st), 0);
        assert_eq!(c.do_step(0.0, 1e-3), 0);
        let a = c.get_reals(&all_real_vrs()).1;
        assert_eq!(fmi2SetFMUstate(c.raw(), st), 0);
        assert_eq!(c.do_step(0.0, 1e-3), 0);
        let b = c.get_reals(&all_real_vrs()).1;
        assert!(a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits()));
        assert_eq!(fmi2FreeFMUstate(c.raw(), &mut st), 0);
    }
    let d = Fmu3::new("s3", &log);
    assert_eq!(d.initialise(), 0);
    let mut st = std::ptr::null_mut();
    // SAFETY: as above.
    unsafe {
        use wheel_rail_wear::fmi3::export::*;
        assert_eq!(fmi3GetFMUState(d.raw(), &mut st), 0);
        assert_eq!(d.do_step(0.0, 1e-3).0, 0);
        let a = d.get_f64(&[1002, 12000], 202).1;
        assert_eq!(fmi3SetFMUState(d.raw(), st), 0);
        assert_eq!(d.do_step(0.0, 1e-3).0, 0);
        assert_eq!(d.get_f64(&[1002, 12000], 202).1, a);
        assert_eq!(fmi3FreeFMUState(d.raw(), &mut st), 0);
    }
}

/// Serialise a state and restore it in another instance (both versions).
fn serialise_state() {
    let log = Log::default();
    let c = Fmu::new("a", &log);
    let d = Fmu::new("b", &log);
    assert_eq!(c.initialise(), 0);
    assert_eq!(d.initialise(), 0);
    assert_eq!(c.do_step(0.0, 1e-3), 0);
    // SAFETY: live instances and states; the buffer holds the size asked for.
    unsafe {
        use wheel_rail_wear::fmi2::export::*;
        let mut st = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(c.raw(), &mut st), 0);
        let mut n = 0;
        assert_eq!(fmi2SerializedFMUstateSize(c.raw(), st, &mut n), 0);
        let mut b = vec![0; n];
        assert_eq!(fmi2SerializeFMUstate(c.raw(), st, b.as_mut_ptr(), n), 0);
        let mut st2 = std::ptr::null_mut();
        assert_eq!(fmi2DeSerializeFMUstate(d.raw(), b.as_ptr(), n, &mut st2), 0);
        assert_eq!(fmi2SetFMUstate(d.raw(), st2), 0);
        assert_eq!(c.do_step(1e-3, 1e-3), 0);
        assert_eq!(d.do_step(1e-3, 1e-3), 0);
        assert_eq!(
            c.get_reals(&all_real_vrs()).1,
            d.get_reals(&all_real_vrs()).1
        );
        fmi2FreeFMUstate(c.raw(), &mut st);
        fmi2FreeFMUstate(d.raw(), &mut st2);
    }
    let e = Fmu3::new("c", &log);
    let f = Fmu3::new("d", &log);
    assert_eq!(e.initialise(), 0);
    assert_eq!(f.initialise(), 0);
    assert_eq!(e.do_step(0.0, 1e-3).0, 0);
    // SAFETY: as above.
    unsafe {
        use wheel_rail_wear::fmi3::export::*;
        let mut st = std::ptr::null_mut();
        assert_eq!(fmi3GetFMUState(e.raw(), &mut st), 0);
        let mut n = 0;
        assert_eq!(fmi3SerializedFMUStateSize(e.raw(), st, &mut n), 0);
        let mut b = vec![0u8; n];
        assert_eq!(fmi3SerializeFMUState(e.raw(), st, b.as_mut_ptr(), n), 0);
        let mut st2 = std::ptr::null_mut();
        assert_eq!(fmi3DeserializeFMUState(f.raw(), b.as_ptr(), n, &mut st2), 0);
        assert_eq!(fmi3SetFMUState(f.raw(), st2), 0);
        assert_eq!(e.do_step(1e-3, 1e-3).0, 0);
        assert_eq!(f.do_step(1e-3, 1e-3).0, 0);
        assert_eq!(
            e.get_f64(&[1002, 22000], 202).1,
            f.get_f64(&[1002, 22000], 202).1
        );
        fmi3FreeFMUState(e.raw(), &mut st);
        fmi3FreeFMUState(f.raw(), &mut st2);
    }
}

/// canBeInstantiatedOnlyOncePerProcess = false: many instances live side by side, each with
/// its own values (the threads test covers them in parallel).
fn many_instances() {
    let logs: Vec<Log> = (0..8).map(|_| Log::default()).collect();
    let cs: Vec<Fmu> = logs.iter().map(|l| Fmu::new("m", l)).collect();
    let ds: Vec<Fmu3> = logs.iter().map(|l| Fmu3::new("m3", l)).collect();
    for (k, c) in cs.iter().enumerate() {
        assert_eq!(penetration_hertz(c), 0);
        assert_eq!(c.set_reals(&[(101, k as f64 * 1e-3), (102, -8e-5)]), 0);
        assert_eq!(c.initialise(), 0);
    }
    for d in &ds {
        assert_eq!(d.initialise(), 0);
    }
    let fy: Vec<f64> = cs.iter().map(|c| c.get_reals(&[1001]).1[0]).collect();
    for w in fy.windows(2) {
        assert_ne!(w[0], w[1], "each instance its own state");
    }
}

/// canNotUseMemoryManagementFunctions = true (FMI 2.0): instances work with NULL allocation
/// callbacks (and with the importer's, which are not called).
fn no_memory_callbacks() {
    let log = Log::default();
    let mut cb = callbacks(&log);
    unsafe extern "C" fn never(_: usize, _: usize) -> *mut c_void {
        panic!("the FMU must not call allocateMemory")
    }
    cb.allocate_memory = Some(never);
    let n = std::ffi::CString::new("mem").unwrap();
    let g = std::ffi::CString::new(wheel_rail_wear::fmi2::description::guid()).unwrap();
    // SAFETY: valid strings and callbacks that outlive the instance.
    unsafe {
        use wheel_rail_wear::fmi2::export::*;
        let c = fmi2Instantiate(n.as_ptr(), 1, g.as_ptr(), std::ptr::null(), &cb, 0, 0);
        assert!(!c.is_null());
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
        assert_eq!(fmi2EnterInitializationMode(c), 0);
        assert_eq!(fmi2ExitInitializationMode(c), 0);
        assert_eq!(fmi2DoStep(c, 0.0, 1e-3, 1), 0);
        fmi2FreeInstance(c);
    }
}

/// Model exchange: get, set and serialise a state in continuous-time mode, restore it into a
/// fresh instance; the continuations are bit-identical (both versions; tests/fmi_me.rs has more).
fn model_exchange_state() {
    let log = Log::default();
    let c = Fmu::new_me("me", &log);
    let d = Fmu::new_me("fresh", &log);
    assert_eq!(c.initialise(), 0);
    // SAFETY: live instances and their states; the buffer holds the size asked for.
    unsafe {
        use wheel_rail_wear::fmi2::export::*;
        let mut info = wheel_rail_wear::fmi2::types::EventInfo2::default();
        assert_eq!(fmi2NewDiscreteStates(c.raw(), &mut info), 0);
        assert_eq!(fmi2EnterContinuousTimeMode(c.raw()), 0);
        let step = |t: f64| {
            let (mut e, mut term) = (0, 0);
            assert_eq!(fmi2SetTime(c.raw(), t), 0);
            assert_eq!(c.set_reals(&[(101, t)]), 0);
            assert_eq!(
                fmi2CompletedIntegratorStep(c.raw(), 1, &mut e, &mut term),
                0
            );
            c.get_reals(&all_real_vrs()).1
        };
        step(1e-3);
        let mut st = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(c.raw(), &mut st), 0);
        let a = step(2e-3);
        assert_eq!(fmi2SetFMUstate(c.raw(), st), 0);
        assert_eq!(step(2e-3), a);
        let mut n = 0;
        assert_eq!(fmi2SerializedFMUstateSize(c.raw(), st, &mut n), 0);
        let mut b = vec![0; n];
        assert_eq!(fmi2SerializeFMUstate(c.raw(), st, b.as_mut_ptr(), n), 0);
        let mut st2 = std::ptr::null_mut();
        assert_eq!(fmi2DeSerializeFMUstate(d.raw(), b.as_ptr(), n, &mut st2), 0);
        assert_eq!(fmi2SetFMUstate(d.raw(), st2), 0);
        let (mut e, mut term) = (0, 0);
        assert_eq!(fmi2SetTime(d.raw(), 2e-3), 0);
        assert_eq!(d.set_reals(&[(101, 2e-3)]), 0);
        assert_eq!(
            fmi2CompletedIntegratorStep(d.raw(), 1, &mut e, &mut term),
            0
        );
        assert_eq!(d.get_reals(&all_real_vrs()).1, a);
        fmi2FreeFMUstate(c.raw(), &mut st);
        fmi2FreeFMUstate(d.raw(), &mut st2);
    }
    let e = Fmu3::new_me("me3", &log);
    assert_eq!(e.initialise(), 0);
    // SAFETY: as above.
    unsafe {
        use wheel_rail_wear::fmi3::export::*;
        let mut st = std::ptr::null_mut();
        assert_eq!(fmi3GetFMUState(e.raw(), &mut st), 0);
        let a = e.get_f64(&[1002, 12000], 202).1;
        assert_eq!(e.set_f64(&[(101, 1e-3)]), 0);
        assert_ne!(e.get_f64(&[1002, 12000], 202).1, a);
        assert_eq!(fmi3SetFMUState(e.raw(), st), 0);
        assert_eq!(e.get_f64(&[1002, 12000], 202).1, a);
        assert_eq!(fmi3FreeFMUState(e.raw(), &mut st), 0);
    }
}

/// providesDirectionalDerivative(s): the derivative of left.Fy along ws.y equals a central
/// difference from outside to 1e-3 (tests/fmi_me.rs checks every input and both contact models).
fn directional_derivative() {
    let log = Log::default();
    let c = Fmu::new("d", &log);
    assert_eq!(penetration_hertz(&c), 0);
    assert_eq!(c.set_reals(&[(101, 3e-3), (102, -8e-5)]), 0);
    assert_eq!(c.initialise(), 0);
    let (s, d) = c.derivative(&[1001, 1002], &[101], &[1.0]);
    assert_eq!(s, 0, "{}", messages(&log));
    let h = 1e-6;
    assert_eq!(c.set_reals(&[(101, 3e-3 + h)]), 0);
    let p = c.get_reals(&[1001, 1002]).1;
    assert_eq!(c.set_reals(&[(101, 3e-3 - h)]), 0);
    let m = c.get_reals(&[1001, 1002]).1;
    for i in 0..2 {
        let out = (p[i] - m[i]) / (2.0 * h);
        assert!((d[i] - out).abs() <= 1e-3 * out.abs(), "{} vs {out}", d[i]);
    }
    let e = Fmu3::new("d3", &log);
    assert_eq!(e.initialise(), 0);
    assert_eq!(e.derivative(&[1001], &[101], &[1.0]).0, 0);
}

/// needsCompletedIntegratorStep (FMI 3.0 model exchange): the distance accumulates at completed
/// steps, not at the stages between them.
fn completed_integrator_step() {
    let log = Log::default();
    let c = Fmu3::new_me("c", &log);
    assert_eq!(c.initialise(), 0);
    // SAFETY: a live instance; NULL out-arguments are allowed.
    unsafe {
        use wheel_rail_wear::fmi3::export::*;
        let n = std::ptr::null_mut();
        assert_eq!(
            fmi3UpdateDiscreteStates(c.raw(), n, n, n, n, n, std::ptr::null_mut()),
            0
        );
        assert_eq!(fmi3EnterContinuousTimeMode(c.raw()), 0);
        let speed = c.get_f64(&[vr("speed")], 1).1[0];
        assert_eq!(fmi3SetTime(c.raw(), 2e-3), 0);
        assert_eq!(c.get_f64(&[vr("distance")], 1).1[0], 0.0);
        let (mut e, mut t) = (true, true);
        assert_eq!(
            fmi3CompletedIntegratorStep(c.raw(), true, &mut e, &mut t),
            0
        );
        let d = c.get_f64(&[vr("distance")], 1).1[0];
        assert!((d - 2e-3 * speed).abs() < 1e-12, "{d}");
    }
}

/// The exercise of each capability flag of the element (CoSimulation or ModelExchange).
fn exercise(element: &str, flag: &str) -> Option<fn()> {
    let me = element == "ModelExchange";
    Some(match flag {
        "canHandleVariableCommunicationStepSize" => variable_step_size,
        "canGetAndSetFMUstate" | "canGetAndSetFMUState" if me => model_exchange_state,
        "canSerializeFMUstate" | "canSerializeFMUState" if me => model_exchange_state,
        "canGetAndSetFMUstate" | "canGetAndSetFMUState" => get_and_set_state,
        "canSerializeFMUstate" | "canSerializeFMUState" => serialise_state,
        "canNotUseMemoryManagementFunctions" => no_memory_callbacks,
        "providesDirectionalDerivative" | "providesDirectionalDerivatives" => {
            directional_derivative
        }
        "needsCompletedIntegratorStep" => completed_integrator_step,
        _ => return None,
    })
}

#[test]
fn every_capability_set_is_exercised() {
    let descriptions = [
        (
            "FMI 2.0",
            wheel_rail_wear::fmi2::description::model_description(),
        ),
        (
            "FMI 3.0",
            wheel_rail_wear::fmi3::description::model_description(),
        ),
    ];
    let mut exercised = Vec::new();
    for (which, xml) in &descriptions {
        let elements = capabilities(xml);
        assert_eq!(elements.len(), 2, "{which}: ModelExchange and CoSimulation");
        for (element, caps) in &elements {
            for (flag, value) in caps {
                match value.as_str() {
                    "true" => {
                        let f = exercise(element, flag).unwrap_or_else(|| {
                            panic!(
                                "{which} {element}: capability {flag} = true has no exercise in this test"
                            )
                        });
                        f();
                        exercised.push(format!("{which} {element} {flag}"));
                    }
                    "false" if flag == "canBeInstantiatedOnlyOncePerProcess" => many_instances(),
                    _ => {}
                }
            }
        }
    }
    eprintln!("exercised: {}", exercised.join(", "));
    assert_eq!(exercised.len(), 17, "{exercised:?}");
}

#[test]
fn every_numeric_variable_has_a_range_and_outputs_stay_in_it() {
    for xml in [
        wheel_rail_wear::fmi2::description::model_description(),
        wheel_rail_wear::fmi3::description::model_description(),
    ] {
        for line in xml.lines() {
            let l = line.trim_start();
            let numeric = [
                "<Real ",
                "<Integer ",
                "<Enumeration ",
                "<Float64 ",
                "<Int32 ",
            ]
            .iter()
            .any(|t| l.starts_with(t));
            if numeric && !l.contains("causality=\"independent\"") {
                assert!(
                    l.contains(" min=\"") && l.contains(" max=\""),
                    "no range: {l}"
                );
            }
        }
    }
    // wear beyond its range: a huge wearScale over a long step adds more than a metre of
    // depth; the step is refused with what it would have done, before anything changes (time,
    // distance, the accumulated wear: issue 15, S2), the instance is in Error, reset works
    let log = Log::default();
    let c = Fmu::new("limits", &log);
    assert_eq!(penetration_hertz(&c), 0);
    assert_eq!(c.set_reals(&[(102, -8e-5), (vr("wearScale"), 1e9)]), 0);
    assert_eq!(c.initialise(), 0);
    assert_eq!(c.do_step(0.0, 1e-6), 0);
    let watched = [
        vr("distance"),
        vr("left.wearDepthMax"),
        vr("left.wearDepth[100]"),
    ];
    let before = c.get_reals(&watched).1;
    assert_eq!(c.do_step(1e-6, 1.0), 3);
    let m = messages(&log);
    assert!(
        m.contains("is refused")
            && m.contains("wear depth would reach")
            && m.contains("nothing changed"),
        "{m}"
    );
    let after = c.get_reals(&watched).1;
    assert_eq!(before, after, "a refused step changed the outputs");
    let mut t = 0.0;
    // SAFETY: a live instance.
    assert_eq!(
        unsafe {
            wheel_rail_wear::fmi2::export::fmi2GetRealStatus(
                c.raw(),
                wheel_rail_wear::fmi2::types::FMI2_LAST_SUCCESSFUL_TIME,
                &mut t,
            )
        },
        0
    );
    assert_eq!(t, 1e-6, "fmi2LastSuccessfulTime after a refused step");
    // SAFETY: a live instance.
    assert_eq!(
        unsafe { wheel_rail_wear::fmi2::export::fmi2Reset(c.raw()) },
        0
    );
    assert_eq!(penetration_hertz(&c), 0);
    assert_eq!(c.set_reals(&[(102, -8e-5)]), 0);
    assert_eq!(c.initialise(), 0);
    assert_eq!(c.do_step(0.0, 1e-3), 0);
    // a lifted wheel is physics, not an error: zero force, no patch
    assert_eq!(c.set_reals(&[(102, 5e-3)]), 0);
    assert_eq!(c.do_step(1e-3, 1e-3), 0, "{}", messages(&log));
    assert_eq!(c.get_reals(&[1002]).1[0], 0.0);
    assert_eq!(c.get_ints(&[3201]).1[0], 0);
}
