//! The FMU through its exported C functions: model description, state machine, errors, patch
//! tracking, FMU state, many instances and threads.
#![allow(unsafe_code)]

mod fmi_support;

use std::ffi::CString;
use std::path::Path;

use fmi_support::*;
use wheel_rail_wear::boundary::si::{WrwPatch, WrwWheel};
use wheel_rail_wear::boundary::variables::{Causality, VarType, WEAR_POINTS, variables};
use wheel_rail_wear::fmi2::description::{docs_with_variables, guid, model_description};
use wheel_rail_wear::fmi2::export::*;
use wheel_rail_wear::fmu::instance::Tracker;

#[test]
fn checked_in_model_description_and_docs_are_current() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let xml_path = root.join("modelDescription/WheelRailWear_fmi2.xml");
    let md_path = root.join("docs/fmu.md");
    let md = std::fs::read_to_string(&md_path).unwrap();
    let want_md = docs_with_variables(&md).unwrap();
    let want_xml = model_description();
    if std::env::var_os("WRW_BLESS").is_some() {
        std::fs::write(&xml_path, &want_xml).unwrap();
        std::fs::write(&md_path, &want_md).unwrap();
    }
    let have = std::fs::read_to_string(&xml_path).unwrap_or_default();
    assert!(
        have == want_xml,
        "modelDescription/WheelRailWear_fmi2.xml is stale: run `target/release/fmu_build --write-sources` (or WRW_BLESS=1 cargo test --release --test fmi)"
    );
    assert!(
        std::fs::read_to_string(&md_path).unwrap() == want_md,
        "the variable list in docs/fmu.md is stale: run `target/release/fmu_build --write-sources`"
    );
}

#[test]
fn model_description_is_well_formed_and_consistent() {
    use quick_xml::events::Event;
    let xml = model_description();
    let mut r = quick_xml::Reader::from_str(&xml);
    let mut names = std::collections::HashSet::new();
    let mut vrs = std::collections::HashSet::new();
    let (mut in_outputs, mut in_initial) = (false, false);
    let (mut outputs, mut initial, mut n_vars, mut guid_attr) = (0, 0, 0, String::new());
    let mut units = std::collections::HashSet::new();
    let mut used_units = Vec::new();
    loop {
        match r.read_event().expect("well-formed XML") {
            Event::Eof => break,
            Event::Start(e) | Event::Empty(e) => {
                let attr = |k: &str| {
                    e.attributes()
                        .flatten()
                        .find(|a| a.key.as_ref() == k.as_bytes())
                        .map(|a| a.unescape_value().unwrap().into_owned())
                };
                match e.name().as_ref() {
                    b"fmiModelDescription" => guid_attr = attr("guid").unwrap(),
                    b"ScalarVariable" => {
                        n_vars += 1;
                        assert!(names.insert(attr("name").unwrap()), "duplicate name");
                        assert!(vrs.insert(attr("valueReference").unwrap()), "duplicate vr");
                    }
                    b"Unit" => {
                        units.insert(attr("name").unwrap());
                    }
                    b"Real" => used_units.extend(attr("unit")),
                    b"Outputs" => in_outputs = true,
                    b"InitialUnknowns" => in_initial = true,
                    b"Unknown" if in_outputs && !in_initial => outputs += 1,
                    b"Unknown" if in_initial => initial += 1,
                    _ => {}
                }
            }
            Event::End(e) if e.name().as_ref() == b"Outputs" => in_outputs = false,
            _ => {}
        }
    }
    let vars = variables();
    let n_out = vars
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .count();
    let n_calc = vars
        .iter()
        .filter(|v| v.causality == Causality::CalculatedParameter)
        .count();
    assert_eq!(n_vars, vars.len());
    assert_eq!(outputs, n_out);
    assert_eq!(initial, n_out + n_calc, "outputs and calculated parameters");
    assert_eq!(n_calc, 2 * WEAR_POINTS, "wearGrid[i], wearGridRight[i]");
    assert_eq!(guid_attr, guid());
    for u in used_units {
        assert!(units.contains(&u), "unit {u} not defined");
    }
    // the names are all there
    for side in ["left", "right"] {
        for q in [
            "Fx", "Fy", "Fz", "Mx", "My", "Mz", "N", "patches", "area", "pmax", "Tgamma",
        ] {
            assert!(names.contains(&format!("{side}.{q}")), "{side}.{q}");
        }
        for k in 1..=2 {
            for q in [
                "N",
                "Tlong",
                "Tlat",
                "Mspin",
                "creepLong",
                "creepLat",
                "creepSpin",
                "contactAngle",
                "rollingRadius",
                "yWheel",
                "yRail",
                "yTrack",
                "zTrack",
                "area",
                "pmax",
            ] {
                assert!(
                    names.contains(&format!("{side}.p{k}.{q}")),
                    "{side}.p{k}.{q}"
                );
            }
        }
        for q in ["y", "z", "roll", "vy", "vz", "rollRate"] {
            assert!(names.contains(&format!("rail.{side}.{q}")));
        }
        // the wear outputs of issue 5
        for q in ["wearDepthMax", "wornArea", "wornMass"] {
            assert!(names.contains(&format!("{side}.{q}")), "{side}.{q}");
        }
        for k in 1..=2 {
            for q in ["yWheelMin", "yWheelMax"] {
                assert!(names.contains(&format!("{side}.p{k}.{q}")));
            }
        }
        for a in [
            "wearIncrement",
            "wearDepth",
            "wornProfileY",
            "wornProfileZ",
            "rigidSlipLong",
        ] {
            for i in [1, 100, WEAR_POINTS] {
                assert!(
                    names.contains(&format!("{side}.{a}[{i}]")),
                    "{side}.{a}[{i}]"
                );
            }
            assert!(!names.contains(&format!("{side}.{a}[0]")));
            assert!(!names.contains(&format!("{side}.{a}[{}]", WEAR_POINTS + 1)));
        }
    }
    for g in ["wearGrid", "wearGridRight"] {
        assert!(names.contains(&format!("{g}[1]")) && names.contains(&format!("{g}[201]")));
    }
    for n in [
        "wheelProfile",
        "railProfile",
        "wheelProfileRight",
        "railProfileRight",
        "nominalRadius",
        "flangeBackSpacing",
        "gauge",
        "gaugeMeasuringDepth",
        "railCant",
        "youngsModulus",
        "poissonRatio",
        "density",
        "hardness",
        "wearScale",
        "wearGridFrom",
        "wearGridTo",
        "profileUpdateDistance",
        "profileUpdateDepth",
        "wearSmoothing",
        "wearLaw",
        "wearDistance",
        "wearSlip",
        "usfdPolicy",
        "profileUpdate",
        "profileUpdates",
        "creepReduction",
        "contactModel",
        "rigidSlip",
        "normalMode",
        "omegaMode",
        "speed",
        "ws.y",
        "ws.z",
        "ws.roll",
        "ws.yaw",
        "ws.vy",
        "ws.vz",
        "ws.rollRate",
        "ws.yawRate",
        "ws.omega",
        "track.curvature",
        "friction",
        "load.left",
        "load.right",
        "distance",
        "solved.z",
        "solved.roll",
        "solved.omega",
        "status",
    ] {
        assert!(names.contains(n), "{n}");
    }
}

#[test]
fn guid_and_type_are_checked_at_instantiation() {
    let log = Log::default();
    let cb = callbacks(&log);
    let n = CString::new("x").unwrap();
    let bad = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
    let good = CString::new(guid()).unwrap();
    // SAFETY: valid arguments.
    unsafe {
        let c = fmi2Instantiate(n.as_ptr(), 1, bad.as_ptr(), std::ptr::null(), &cb, 0, 0);
        assert!(c.is_null());
        assert!(messages(&log).contains("GUID"), "{}", messages(&log));
        let c = fmi2Instantiate(n.as_ptr(), 2, good.as_ptr(), std::ptr::null(), &cb, 0, 0);
        assert!(c.is_null());
        assert!(
            messages(&log).contains("neither fmi2ModelExchange (0) nor fmi2CoSimulation (1)"),
            "{}",
            messages(&log)
        );
        // NULL logger and NULL callbacks: no instance, no crash
        let mut nolog = cb;
        nolog.logger = None;
        assert!(
            fmi2Instantiate(n.as_ptr(), 1, good.as_ptr(), std::ptr::null(), &nolog, 0, 0).is_null()
        );
        assert!(
            fmi2Instantiate(
                n.as_ptr(),
                1,
                good.as_ptr(),
                std::ptr::null(),
                std::ptr::null(),
                0,
                0
            )
            .is_null()
        );
        let loc = CString::new("http://example.org/x").unwrap();
        assert!(fmi2Instantiate(n.as_ptr(), 1, good.as_ptr(), loc.as_ptr(), &cb, 0, 0).is_null());
        assert!(messages(&log).contains("fmuResourceLocation"));
        // NULL component
        assert_eq!(fmi2DoStep(std::ptr::null_mut(), 0.0, 1e-3, 0), 3);
        fmi2FreeInstance(std::ptr::null_mut());
    }
}

/// Each function in each state: allowed ones succeed, the others give fmi2Error and a log line
/// naming the function and the state.
#[test]
fn state_machine_refuses_illegal_calls_with_a_message() {
    let log = Log::default();
    let c = Fmu::new("sm", &log);
    assert!(!c.is_null());
    let expect_error = |s: i32, func: &str, state: &str| {
        assert_eq!(s, 3, "{func} in {state} should fail");
        let m = messages(&log);
        let last = m.lines().last().unwrap_or("");
        assert!(
            last.contains(func) && last.contains(state),
            "log line should name {func} and {state}: {last}"
        );
    };
    // SAFETY: a live instance.
    unsafe {
        expect_error(
            fmi2DoStep(c.raw(), 0.0, 1e-3, 0),
            "fmi2DoStep",
            "Instantiated",
        );
        expect_error(
            fmi2ExitInitializationMode(c.raw()),
            "fmi2ExitInitializationMode",
            "Instantiated",
        );
        expect_error(fmi2Terminate(c.raw()), "fmi2Terminate", "Instantiated");
        expect_error(
            c.get_reals(&[vr("left.Fz")]).0,
            "fmi2GetReal",
            "Instantiated",
        );
        assert_eq!(fmi2SetupExperiment(c.raw(), 0, 0.0, 0.0, 1, 2.0), 0);
        assert_eq!(fmi2EnterInitializationMode(c.raw()), 0);
        expect_error(
            fmi2SetupExperiment(c.raw(), 0, 0.0, 0.0, 0, 0.0),
            "fmi2SetupExperiment",
            "InitializationMode",
        );
        expect_error(
            fmi2DoStep(c.raw(), 0.0, 1e-3, 0),
            "fmi2DoStep",
            "InitializationMode",
        );
        assert_eq!(penetration_hertz(&c), 0);
        assert_eq!(c.set_reals(&[(vr("ws.z"), -8e-5)]), 0);
        // outputs can be read in initialisation mode (evaluated on demand)
        let (s, f) = c.get_reals(&[vr("left.Fz")]);
        assert_eq!(s, 0);
        assert!(f[0] > 1e4, "{f:?}");
        assert_eq!(fmi2ExitInitializationMode(c.raw()), 0);
        expect_error(
            fmi2EnterInitializationMode(c.raw()),
            "fmi2EnterInitializationMode",
            "StepComplete",
        );
        // a fixed parameter after initialisation, an output, an unknown vr
        assert_eq!(c.set_reals(&[(vr("gauge"), 1.4)]), 3);
        assert!(messages(&log).lines().last().unwrap().contains("gauge"));
        assert_eq!(c.set_reals(&[(vr("left.Fz"), 1.0)]), 3);
        assert!(messages(&log).lines().last().unwrap().contains("output"));
        assert_eq!(c.set_reals(&[(77, 1.0)]), 3);
        assert!(messages(&log).lines().last().unwrap().contains("77"));
        // wrong communication point
        assert_eq!(fmi2DoStep(c.raw(), 0.5, 1e-3, 0), 3);
        assert!(
            messages(&log)
                .lines()
                .last()
                .unwrap()
                .contains("currentCommunicationPoint")
        );
        assert_eq!(fmi2DoStep(c.raw(), 0.0, 1e-3, 0), 0);
        // beyond stopTime
        assert_eq!(fmi2DoStep(c.raw(), 1e-3, 5.0, 0), 3);
        let mut t = 0.0;
        assert_eq!(fmi2GetRealStatus(c.raw(), 2, &mut t), 0);
        assert_eq!(t, 1e-3);
        assert_eq!(fmi2Terminate(c.raw()), 0);
        expect_error(
            fmi2DoStep(c.raw(), 1e-3, 1e-3, 0),
            "fmi2DoStep",
            "Terminated",
        );
        // not-supported functions report so
        assert_eq!(fmi2CancelStep(c.raw()), 3);
        // a derivative with respect to something that is not an input is refused
        let (unknown, known, seed, mut out) = ([vr("left.Fy")], [vr("distance")], [1.0], [0.0]);
        assert_eq!(
            fmi2GetDirectionalDerivative(
                c.raw(),
                unknown.as_ptr(),
                1,
                known.as_ptr(),
                1,
                seed.as_ptr(),
                out.as_mut_ptr()
            ),
            3
        );
        assert!(
            messages(&log).contains("is not an input"),
            "{}",
            messages(&log)
        );
        assert_eq!(fmi2Reset(c.raw()), 0);
        assert_eq!(c.initialise(), 0);
    }
    drop(c);
}

#[test]
fn bad_inputs_give_an_error_and_reset_recovers() {
    let log = Log::default();
    let c = Fmu::new("bad", &log);
    assert_eq!(penetration_hertz(&c), 0);
    assert_eq!(c.set_reals(&[(vr("ws.z"), -8e-5)]), 0);
    assert_eq!(c.initialise(), 0);
    // SAFETY: a live instance.
    unsafe {
        for (name, v, what) in [
            ("speed", f64::NAN, "not a finite number"),
            ("ws.y", f64::INFINITY, "not a finite number"),
            ("ws.roll", 0.5, "outside its valid range"),
            ("friction", -0.1, "outside its valid range"),
        ] {
            assert_eq!(c.set_reals(&[(vr(name), v)]), 0);
            assert_eq!(fmi2DoStep(c.raw(), 0.0, 1e-3, 0), 3, "{name}");
            let m = messages(&log);
            let last = m.lines().last().unwrap();
            assert!(last.contains(name) && last.contains(what), "{last}");
            // the instance is in Error: a step is refused until a reset
            assert_eq!(fmi2DoStep(c.raw(), 0.0, 1e-3, 0), 3);
            assert!(
                messages(&log)
                    .lines()
                    .last()
                    .unwrap()
                    .contains("state Error")
            );
            assert_eq!(fmi2Reset(c.raw()), 0);
            assert_eq!(penetration_hertz(&c), 0);
            assert_eq!(c.set_reals(&[(vr("ws.z"), -8e-5)]), 0);
            assert_eq!(c.initialise(), 0);
            assert_eq!(fmi2DoStep(c.raw(), 0.0, 1e-3, 0), 0);
            assert_eq!(fmi2Reset(c.raw()), 0);
            assert_eq!(penetration_hertz(&c), 0);
            assert_eq!(c.set_reals(&[(vr("ws.z"), -8e-5)]), 0);
            assert_eq!(c.initialise(), 0);
        }
        // derailed: the wheelset shifted far over the left rail
        assert_eq!(c.set_ints(&[(vr("normalMode"), 2)]), 3); // fixed after init
        assert_eq!(fmi2Reset(c.raw()), 0);
        assert_eq!(c.set_reals(&[(vr("ws.y"), 0.07)]), 0);
        assert_eq!(c.initialise(), 3);
        let m = messages(&log);
        assert!(m.lines().last().unwrap().contains("derailed"), "{m}");
        // a lifted wheelset is not an error
        assert_eq!(fmi2Reset(c.raw()), 0);
        assert_eq!(penetration_hertz(&c), 0);
        assert_eq!(c.set_reals(&[(vr("ws.z"), 1e-3)]), 0);
        assert_eq!(c.initialise(), 0);
        assert_eq!(fmi2DoStep(c.raw(), 0.0, 1e-3, 0), 0);
        let (_, f) = c.get_reals(&[vr("left.Fz"), vr("right.Fz"), vr("left.p1.N")]);
        assert_eq!(f, vec![0.0; 3]);
        let (_, n) = c.get_ints(&[vr("left.patches"), vr("right.patches")]);
        assert_eq!(n, vec![0, 0]);
        // an invalid enumeration value is refused when set
        assert_eq!(fmi2Reset(c.raw()), 0);
        assert_eq!(c.set_ints(&[(vr("contactModel"), 9)]), 3);
        assert!(
            messages(&log)
                .lines()
                .last()
                .unwrap()
                .contains("contactModel")
        );
    }
    drop(c);
}

#[test]
fn missing_and_malformed_profiles_are_refused_with_their_name() {
    let dir = std::env::temp_dir().join(format!("wrw fmi res {}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("bad.txt"), "0 0\n1 nan\n2 0\n").unwrap();
    let log = Log::default();
    let cb = callbacks(&log);
    let n = CString::new("p").unwrap();
    let g = CString::new(guid()).unwrap();
    let uri = format!("file://{}/", dir.display()).replace(' ', "%20");
    let loc = CString::new(uri).unwrap();
    for (spec, want) in [("nosuch.prw", "nosuch.prw"), ("bad.txt", "bad.txt:")] {
        // SAFETY: valid arguments.
        let c = unsafe { fmi2Instantiate(n.as_ptr(), 1, g.as_ptr(), loc.as_ptr(), &cb, 0, 0) };
        assert!(!c.is_null(), "{}", messages(&log));
        let s = CString::new(spec).unwrap();
        let vr = [vr("wheelProfile")];
        // SAFETY: live instance, one string.
        unsafe {
            assert_eq!(fmi2SetString(c, vr.as_ptr(), 1, &s.as_ptr()), 0);
        }
        // SAFETY: a live instance.
        unsafe {
            assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
            assert_eq!(fmi2EnterInitializationMode(c), 0);
            assert_eq!(fmi2ExitInitializationMode(c), 3);
        }
        let m = messages(&log);
        let last = m.lines().last().unwrap();
        assert!(
            last.contains("wheelProfile") && last.contains(want),
            "{last}"
        );
        // SAFETY: a live instance, freed once.
        unsafe { fmi2FreeInstance(c) };
    }
    std::fs::remove_dir_all(&dir).ok();
}

fn same(a: &[u64], b: &[u64], what: &str) {
    assert_eq!(a.len(), b.len(), "{what}: lengths");
    if let Some(i) = (0..a.len()).find(|&i| a[i] != b[i]) {
        panic!(
            "{what}: first difference at {i}: {} vs {}",
            f64::from_bits(a[i]),
            f64::from_bits(b[i])
        );
    }
}

fn run_steps(c: &Fmu, steps: usize, t0: f64, y0: f64) -> Vec<u64> {
    let vrs = all_real_vrs();
    let mut out = Vec::new();
    for k in 0..steps {
        let t = t0 + k as f64 * 1e-3;
        let y = y0 + 4e-3 * (t * 7.0).sin();
        assert_eq!(c.set_reals(&[(101, y), (105, 0.028 * (t * 7.0).cos())]), 0);
        // SAFETY: a live instance.
        assert!(c.do_step(t, 1e-3) <= 1);
        let (s, x) = c.get_reals(&vrs);
        assert_eq!(s, 0);
        out.extend(x.iter().map(|v| v.to_bits()));
        let (_, i) = c.get_ints(&[3201, 3202, 3203]);
        out.extend(i.iter().map(|&v| v as u64));
    }
    out
}

#[test]
fn fmu_state_get_set_and_serialisation_continue_bit_identically() {
    for mode in [1, 2] {
        let log = Log::default();
        let c = Fmu::new("a", &log);
        assert_eq!(
            c.set_ints(&[(vr("normalMode"), mode), (vr("contactModel"), 1)]),
            0
        );
        assert_eq!(c.set_reals(&[(vr("ws.z"), -8e-5)]), 0);
        assert_eq!(c.initialise(), 0);
        run_steps(&c, 15, 0.0, 0.0);
        let mut st = std::ptr::null_mut();
        // SAFETY: live instance and states.
        unsafe {
            assert_eq!(fmi2GetFMUstate(c.raw(), &mut st), 0);
            let mut size = 0usize;
            assert_eq!(fmi2SerializedFMUstateSize(c.raw(), st, &mut size), 0);
            let mut bytes = vec![0 as std::ffi::c_char; size];
            assert_eq!(
                fmi2SerializeFMUstate(c.raw(), st, bytes.as_mut_ptr(), size),
                0
            );
            let first = run_steps(&c, 15, 0.015, 0.0);
            // restore the saved state into the same instance
            assert_eq!(fmi2SetFMUstate(c.raw(), st), 0);
            assert_eq!(
                run_steps(&c, 15, 0.015, 0.0),
                first,
                "set state, mode {mode}"
            );
            // deserialise into a fresh instance
            let d = Fmu::new("b", &log);
            let mut st2 = std::ptr::null_mut();
            assert_eq!(
                fmi2DeSerializeFMUstate(d.raw(), bytes.as_ptr(), size, &mut st2),
                0
            );
            assert_eq!(fmi2SetFMUstate(d.raw(), st2), 0);
            assert_eq!(
                run_steps(&d, 15, 0.015, 0.0),
                first,
                "deserialised, mode {mode}"
            );
            // a damaged serialisation is refused
            bytes[0] = 0;
            let mut st3 = std::ptr::null_mut();
            assert_eq!(
                fmi2DeSerializeFMUstate(d.raw(), bytes.as_ptr(), size, &mut st3),
                3
            );
            assert!(st3.is_null());
            assert_eq!(fmi2FreeFMUstate(c.raw(), &mut st), 0);
            assert!(st.is_null());
            assert_eq!(fmi2FreeFMUstate(d.raw(), &mut st2), 0);
        }
        drop(c);
    }
}

#[test]
fn instances_in_threads_equal_their_solo_runs() {
    let solo = |y0: f64, cm: i32| {
        let log = Log::default();
        let c = Fmu::new("solo", &log);
        assert_eq!(c.set_ints(&[(3103, 1), (3101, cm)]), 0);
        assert_eq!(c.set_reals(&[(102, -8e-5)]), 0);
        assert_eq!(c.initialise(), 0);
        let r = run_steps(&c, 20, 0.0, y0);
        drop(c);
        r
    };
    let cases = [(0.0, 1), (1e-3, 1), (-2e-3, 3), (3e-3, 2)];
    let want: Vec<Vec<u64>> = cases.iter().map(|&(y, m)| solo(y, m)).collect();
    let got: Vec<Vec<u64>> = std::thread::scope(|s| {
        let h: Vec<_> = cases
            .iter()
            .map(|&(y, m)| s.spawn(move || solo(y, m)))
            .collect();
        h.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for (k, (g, w)) in got.iter().zip(&want).enumerate() {
        same(g, w, &format!("thread {k}"));
    }
    assert_ne!(want[0], want[1]);
}

fn wheel(ys: &[(f64, f64)]) -> WrwWheel {
    let mut w = WrwWheel {
        n_patches: ys.len() as u32,
        ..WrwWheel::default()
    };
    for (k, &(y, n)) in ys.iter().enumerate() {
        w.patches[k] = WrwPatch {
            y_wheel: y,
            normal: n,
            ..WrwPatch::default()
        };
    }
    w
}

#[test]
fn a_patch_keeps_its_number_while_it_exists() {
    let mut t = Tracker::default();
    // one tread patch: number 1
    assert_eq!(t.assign(0, &wheel(&[(0.005, 1.0)])).0, [Some(0), None]);
    // a flange patch appears (field side first in the core's order): tread keeps 1
    assert_eq!(
        t.assign(0, &wheel(&[(0.0051, 1.0), (-0.03, 1.0)])).0,
        [Some(0), Some(1)]
    );
    // the tread patch goes: the flange patch keeps 2
    assert_eq!(t.assign(0, &wheel(&[(-0.0301, 1.0)])).0, [None, Some(0)]);
    // a new tread patch appears on the field side: it takes the free number 1
    assert_eq!(
        t.assign(0, &wheel(&[(0.004, 1.0), (-0.0302, 1.0)])).0,
        [Some(0), Some(1)]
    );
    // all gone, then a new one: number 1 again
    assert_eq!(t.assign(0, &wheel(&[])).0, [None, None]);
    assert_eq!(t.assign(0, &wheel(&[(-0.03, 1.0)])).0, [Some(0), None]);
    // three patches: the two largest normal forces are reported, field side order kept
    let mut t = Tracker::default();
    let (s, more) = t.assign(1, &wheel(&[(0.01, 5.0), (-0.01, 1.0), (-0.03, 9.0)]));
    assert_eq!(s, [Some(0), Some(2)]);
    assert!(more);
    // the other wheel's tracking is independent
    assert_eq!(t.assign(0, &wheel(&[(0.0, 1.0)])).0, [Some(0), None]);
}

#[test]
fn enumerations_and_strings_read_back() {
    let log = Log::default();
    let c = Fmu::new("e", &log);
    let (s, v) = c.get_ints(&[3101]);
    assert_eq!(s, 3); // not in Instantiated
    assert_eq!(v, vec![0]);
    assert_eq!(c.initialise(), 0);
    let (_, v) = c.get_ints(&[
        vr("contactModel"),
        vr("rigidSlip"),
        vr("normalMode"),
        vr("omegaMode"),
    ]);
    let vars = variables();
    let starts: Vec<i32> = ["contactModel", "rigidSlip", "normalMode", "omegaMode"]
        .iter()
        .map(
            |n| match &vars.iter().find(|v| v.name == *n).unwrap().start {
                Some(wheel_rail_wear::boundary::variables::Start::Integer(i)) => *i,
                _ => panic!(),
            },
        )
        .collect();
    assert_eq!(v, starts);
    let mut p = [std::ptr::null(); 2];
    let vrs = [vr("wheelProfile"), vr("railProfile")];
    // SAFETY: live instance, arrays of 2.
    unsafe {
        assert_eq!(fmi2GetString(c.raw(), vrs.as_ptr(), 2, p.as_mut_ptr()), 0);
        assert_eq!(std::ffi::CStr::from_ptr(p[0]).to_str().unwrap(), "LMA");
        assert_eq!(std::ffi::CStr::from_ptr(p[1]).to_str().unwrap(), "CHN60");
    }
    assert!(variables().iter().any(|v| v.ty == VarType::String));
    drop(c);
}

#[test]
fn debug_logging_categories() {
    let log = Log::default();
    let c = Fmu::new("dbg", &log);
    let cats = [CString::new("logCalls").unwrap()];
    let ptrs: Vec<*const std::ffi::c_char> = cats.iter().map(|s| s.as_ptr()).collect();
    let bad = [CString::new("logNoSuchThing").unwrap()];
    let bad_ptrs: Vec<*const std::ffi::c_char> = bad.iter().map(|s| s.as_ptr()).collect();
    // SAFETY: live instance, arrays of one string.
    unsafe {
        assert_eq!(fmi2SetDebugLogging(c.raw(), 1, 1, bad_ptrs.as_ptr()), 3);
        assert!(messages(&log).contains("logNoSuchThing"));
        assert_eq!(fmi2SetDebugLogging(c.raw(), 1, 1, ptrs.as_ptr()), 0);
        assert_eq!(fmi2SetupExperiment(c.raw(), 0, 0.0, 0.0, 0, 0.0), 0);
        assert!(
            messages(&log)
                .lines()
                .last()
                .unwrap()
                .contains("[0 logCalls] fmi2SetupExperiment (state Instantiated)")
        );
        assert_eq!(fmi2SetDebugLogging(c.raw(), 0, 1, ptrs.as_ptr()), 0);
        let n = log.lock().unwrap().len();
        assert_eq!(fmi2EnterInitializationMode(c.raw()), 0);
        assert_eq!(log.lock().unwrap().len(), n, "logCalls is off again");
    }
    drop(c);
}

/// Issue 14 item 5 (fmusim's restart): a state deserialised into an instance fresh from
/// fmi2Instantiate, with no initialization mode, reads back the saved outputs bit for bit at once
/// (no evaluation: the state's outputs belong to its inputs) and continues bit for bit, with and
/// without new inputs.
#[test]
fn a_state_restored_into_an_uninitialised_instance_reproduces_the_run_bit_for_bit() {
    let vrs = all_real_vrs();
    let bits = |c: &Fmu| -> Vec<u64> {
        let (s, x) = c.get_reals(&vrs);
        assert!(s <= 1);
        x.iter().map(|v| v.to_bits()).collect()
    };
    // held inputs: steps with no fmi2SetReal in between, then steps with new inputs
    let go = |c: &Fmu| -> Vec<u64> {
        let mut out = bits(c);
        for k in 0..5 {
            assert!(c.do_step(0.015 + k as f64 * 1e-3, 1e-3) <= 1);
            out.extend(bits(c));
        }
        out.extend(run_steps(c, 10, 0.020, 0.0));
        out
    };
    // the defaults (RNHM, prescribed load), and Hertz in both normal modes
    for mode in [0, 1, 2] {
        let log = Log::default();
        let c = Fmu::new("a", &log);
        if mode > 0 {
            assert_eq!(
                c.set_ints(&[(vr("normalMode"), mode), (vr("contactModel"), 1)]),
                0
            );
            assert_eq!(c.set_reals(&[(vr("ws.z"), -8e-5)]), 0);
        }
        assert_eq!(c.initialise(), 0);
        run_steps(&c, 15, 0.0, 0.0);
        let mut st = std::ptr::null_mut();
        // SAFETY: live instance and states.
        let bytes = unsafe {
            assert_eq!(fmi2GetFMUstate(c.raw(), &mut st), 0);
            let mut size = 0usize;
            assert_eq!(fmi2SerializedFMUstateSize(c.raw(), st, &mut size), 0);
            let mut bytes = vec![0 as std::ffi::c_char; size];
            assert_eq!(
                fmi2SerializeFMUstate(c.raw(), st, bytes.as_mut_ptr(), size),
                0
            );
            assert_eq!(fmi2FreeFMUstate(c.raw(), &mut st), 0);
            bytes
        };
        let first = go(&c);
        let d = Fmu::new("fresh", &log);
        let mut st2 = std::ptr::null_mut();
        // SAFETY: live instance, the bytes of a serialised state.
        unsafe {
            assert_eq!(
                fmi2DeSerializeFMUstate(d.raw(), bytes.as_ptr(), bytes.len(), &mut st2),
                0
            );
            assert_eq!(fmi2SetFMUstate(d.raw(), st2), 0);
            assert_eq!(fmi2FreeFMUstate(d.raw(), &mut st2), 0);
        }
        same(&go(&d), &first, &format!("fresh instance, mode {mode}"));
    }
}
