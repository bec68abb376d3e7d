//! The FMU's wear outputs through the exported C functions: the increment and its accumulation,
//! the derived outputs (worn area, mass, profile), the grid, the rigid slip on the contact trace,
//! the profile update, the FMU state across it, and the errors.
#![allow(unsafe_code)]

mod fmi_support;

use fmi_support::*;
use wheel_rail_wear::boundary::config::{Evaluator, Parameters, ProfileUpdate, default_state};
use wheel_rail_wear::boundary::variables::WEAR_POINTS;
use wheel_rail_wear::fmi2::export::*;
use wheel_rail_wear::model::{ContactModel, LoadMode};

/// The value references of `prefix[1]` … `prefix[WEAR_POINTS]`.
fn array(prefix: &str) -> Vec<u32> {
    (1..=WEAR_POINTS)
        .map(|i| vr(&format!("{prefix}[{i}]")))
        .collect()
}

fn get(c: &Fmu, names: &[&str]) -> Vec<f64> {
    let v: Vec<u32> = names.iter().map(|n| vr(n)).collect();
    let (s, x) = c.get_reals(&v);
    assert_eq!(s, 0);
    x
}

fn get_array(c: &Fmu, prefix: &str) -> Vec<f64> {
    let (s, x) = c.get_reals(&array(prefix));
    assert_eq!(s, 0, "{prefix}");
    x
}

/// Penetration mode, Hertz, LMA on CHN60 at ws.y = 3 mm, ws.z = −0.08 mm: a wheelset with creep
/// (the rolling radii differ), so both wheels wear; `ints` and `reals` set before initialising.
fn wearing<'a>(log: &'a Log, ints: &[(&str, i32)], reals: &[(&str, f64)]) -> Fmu<'a> {
    let c = Fmu::new("wear", log);
    assert_eq!(penetration_hertz(&c), 0);
    assert_eq!(c.set_reals(&[(vr("ws.y"), 3e-3), (vr("ws.z"), -8e-5)]), 0);
    for (n, v) in ints {
        assert_eq!(c.set_ints(&[(vr(n), *v)]), 0, "{n}");
    }
    for (n, v) in reals {
        assert_eq!(c.set_reals(&[(vr(n), *v)]), 0, "{n}");
    }
    assert_eq!(c.initialise(), 0, "{}", messages(log));
    c
}

/// The parameters of [`wearing`] for the core.
fn wearing_params() -> Parameters {
    Parameters {
        normal_mode: LoadMode::Penetration,
        contact_model: ContactModel::Hertz,
        ..Parameters::default()
    }
}

fn wearing_state() -> wheel_rail_wear::boundary::si::WrwState {
    let mut st = default_state();
    st.y = 3e-3;
    st.z = -8e-5;
    st
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / a.abs().max(b.abs()).max(1e-300)
}

#[test]
fn the_increment_is_the_core_depth_per_revolution_times_the_revolutions() {
    let log = Log::default();
    let c = wearing(&log, &[], &[]);
    // before any step: no wear, the worn profile is the unworn grid
    for side in ["left", "right"] {
        assert!(
            get_array(&c, &format!("{side}.wearDepth"))
                .iter()
                .all(|&d| d == 0.0)
        );
        assert!(
            get_array(&c, &format!("{side}.wearIncrement"))
                .iter()
                .all(|&d| d == 0.0)
        );
        assert_eq!(
            get(
                &c,
                &[
                    &format!("{side}.wearDepthMax"),
                    &format!("{side}.wornArea"),
                    &format!("{side}.wornMass")
                ]
            ),
            vec![0.0; 3]
        );
    }
    let mut ev = Evaluator::new(&wearing_params(), None).unwrap();
    let r = ev.evaluate(&wearing_state(), None).unwrap();
    let h = 1e-3;
    let turns = r.solved_omega.abs() * h / std::f64::consts::TAU;
    assert_eq!(c.do_step(0.0, h), 0);
    let mut worn = 0;
    for (s, side) in ["left", "right"].iter().enumerate() {
        let rev = ev.model().wear_per_revolution(s);
        let inc = get_array(&c, &format!("{side}.wearIncrement"));
        for i in 0..WEAR_POINTS {
            let want = rev[i] * turns * 1e-3;
            assert!(inc[i].is_finite() && inc[i] >= 0.0);
            assert!(
                rel(inc[i], want) < 1e-13,
                "{side} {i}: {} vs {want}",
                inc[i]
            );
        }
        worn += inc.iter().filter(|&&d| d > 0.0).count();
    }
    assert!(worn > 10, "the case must wear: {worn} grid points do");
    // V h / (2π r) at pure rolling: ω = V / r0 here
    let v = default_state().speed;
    assert!(rel(turns, v * h / (std::f64::consts::TAU * 0.43)) < 1e-12);
}

#[test]
fn over_n_steps_at_a_constant_state_the_depth_is_n_increments() {
    let log = Log::default();
    let c = wearing(&log, &[], &[]);
    let n = 250;
    for k in 0..n {
        assert_eq!(c.do_step(k as f64 * 1e-3, 1e-3), 0);
    }
    for side in ["left", "right"] {
        let inc = get_array(&c, &format!("{side}.wearIncrement"));
        let depth = get_array(&c, &format!("{side}.wearDepth"));
        let mut any = false;
        for i in 0..WEAR_POINTS {
            if inc[i] > 0.0 {
                any = true;
                assert!(rel(depth[i], n as f64 * inc[i]) < 1e-12, "{side} {i}");
            } else {
                assert_eq!(depth[i], 0.0);
            }
        }
        assert!(any);
        let max = get(&c, &[&format!("{side}.wearDepthMax")])[0];
        assert_eq!(max, depth.iter().cloned().fold(0.0, f64::max));
    }
}

#[test]
fn the_increment_scales_with_the_step_and_with_wear_scale() {
    let log = Log::default();
    let base = wearing(&log, &[], &[]);
    let scaled = wearing(&log, &[], &[("wearScale", 1000.0)]);
    assert_eq!(base.do_step(0.0, 1e-3), 0);
    assert_eq!(scaled.do_step(0.0, 1e-3), 0);
    let a = get_array(&base, "left.wearIncrement");
    let b = get_array(&scaled, "left.wearIncrement");
    assert_eq!(base.do_step(1e-3, 4e-3), 0);
    let a4 = get_array(&base, "left.wearIncrement");
    for i in 0..WEAR_POINTS {
        assert!(rel(b[i], 1000.0 * a[i]) < 1e-12 || a[i] == b[i], "{i}");
        assert!(rel(a4[i], 4.0 * a[i]) < 1e-12 || a[i] == a4[i], "{i}");
    }
    assert!(a.iter().any(|&x| x > 0.0));
    // a step of zero length adds nothing
    let d = get_array(&base, "left.wearDepth");
    assert_eq!(base.do_step(5e-3, 0.0), 0);
    assert!(
        get_array(&base, "left.wearIncrement")
            .iter()
            .all(|&x| x == 0.0)
    );
    assert_eq!(get_array(&base, "left.wearDepth"), d);
    // wearScale = 0: no wear accumulates
    let none = wearing(&log, &[], &[("wearScale", 0.0)]);
    assert_eq!(none.do_step(0.0, 1e-3), 0);
    assert!(get_array(&none, "left.wearDepth").iter().all(|&x| x == 0.0));
}

/// Trapezoid of f(i) over the grid points at spacing ds.
fn trapezoid(f: impl Fn(usize) -> f64, n: usize, ds: f64) -> f64 {
    (0..n)
        .map(|i| if i == 0 || i + 1 == n { 0.5 } else { 1.0 } * f(i))
        .sum::<f64>()
        * ds
}

#[test]
fn worn_area_mass_and_profile_agree_with_the_depth() {
    let log = Log::default();
    let c = wearing(&log, &[], &[("wearScale", 1e6)]);
    let unworn: Vec<[Vec<f64>; 2]> = ["left", "right"]
        .iter()
        .map(|side| {
            [
                get_array(&c, &format!("{side}.wornProfileY")),
                get_array(&c, &format!("{side}.wornProfileZ")),
            ]
        })
        .collect();
    assert_eq!(
        unworn[0][0],
        get_array(&c, "wearGrid"),
        "at zero depth the worn profile is the grid"
    );
    assert_eq!(unworn[1][0], get_array(&c, "wearGridRight"));
    for k in 0..20 {
        assert_eq!(c.do_step(k as f64 * 1e-3, 1e-3), 0);
    }
    let ev = Evaluator::new(&wearing_params(), None).unwrap();
    let density = Parameters::default().density;
    for (s, side) in ["left", "right"].iter().enumerate() {
        let g = ev.model().wear_grid(s);
        let ds = g.spacing() * 1e-3;
        let depth = get_array(&c, &format!("{side}.wearDepth"));
        let [max, area, mass] = get(
            &c,
            &[
                &format!("{side}.wearDepthMax"),
                &format!("{side}.wornArea"),
                &format!("{side}.wornMass"),
            ],
        )[..] else {
            panic!()
        };
        assert!(max > 1e-7, "{side}: {max}");
        let want_area = trapezoid(|i| depth[i], WEAR_POINTS, ds);
        let r: Vec<f64> = g.radius().iter().map(|r| r * 1e-3).collect();
        let want_mass =
            density * trapezoid(|i| depth[i] * std::f64::consts::TAU * r[i], WEAR_POINTS, ds);
        assert!(rel(area, want_area) < 1e-12, "{area} vs {want_area}");
        assert!(rel(mass, want_mass) < 1e-12, "{mass} vs {want_mass}");
        // ≈ ρ · area · 2π r0 on the tread
        assert!(rel(mass, density * area * std::f64::consts::TAU * 0.43) < 0.05);
        // the worn point lies `depth` from the unworn one, inward: along the normal, which on
        // the tread points up (z toward the axle is down)
        let y = get_array(&c, &format!("{side}.wornProfileY"));
        let z = get_array(&c, &format!("{side}.wornProfileZ"));
        let [yu, zu] = &unworn[s];
        let ev_grid = g.reference();
        for i in 0..WEAR_POINTS {
            let moved = (y[i] - yu[i]).hypot(z[i] - zu[i]);
            assert!(
                (moved - depth[i]).abs() < 1e-12,
                "{side} {i}: {moved} vs {}",
                depth[i]
            );
            let slope = ev_grid.eval(yu[i] * 1e3).dz;
            let tangential = (y[i] - yu[i]) + slope * (z[i] - zu[i]);
            assert!(
                tangential.abs() < 1e-12 * (1.0 + slope.abs()),
                "{side} {i}: not along the normal"
            );
            assert!(z[i] <= zu[i]);
        }
    }
}

#[test]
fn the_grid_the_rigid_slip_trace_and_the_patch_extent_are_the_core_s() {
    let log = Log::default();
    let c = wearing(&log, &[], &[]);
    let mut ev = Evaluator::new(&wearing_params(), None).unwrap();
    ev.evaluate(&wearing_state(), None).unwrap();
    let grid = get_array(&c, "wearGrid");
    let want: Vec<f64> = ev
        .model()
        .wear_grid(0)
        .lateral()
        .iter()
        .map(|y| y * 1e-3)
        .collect();
    assert_eq!(grid, want);
    assert_eq!(
        get_array(&c, "wearGridRight"),
        grid,
        "the right wheel mirrors the left"
    );
    // the ends, to the arc-length inversion of the profile (≈ 0.01 µm)
    assert!((grid[0] + 0.06).abs() < 1e-7 && (grid[WEAR_POINTS - 1] - 0.05).abs() < 1e-7);
    assert!(grid.windows(2).all(|w| w[1] > w[0]));
    for (s, side) in ["left", "right"].iter().enumerate() {
        let trace = get_array(&c, &format!("{side}.rigidSlipLong"));
        assert_eq!(trace, ev.model().rigid_slip_trace(s));
        let p = get(
            &c,
            &[
                &format!("{side}.p1.yWheel"),
                &format!("{side}.p1.yWheelMin"),
                &format!("{side}.p1.yWheelMax"),
            ],
        );
        assert!(p[1] < p[0] && p[0] < p[2], "{side}: {p:?}");
        assert_eq!(
            get(
                &c,
                &[
                    &format!("{side}.p2.yWheelMin"),
                    &format!("{side}.p2.yWheelMax")
                ]
            ),
            [0.0, 0.0]
        );
        let mut inside = 0;
        for i in 0..WEAR_POINTS {
            if grid[i] < p[1] - 1e-9 || grid[i] > p[2] + 1e-9 {
                assert_eq!(
                    trace[i], 0.0,
                    "{side}: slip outside the patch at {}",
                    grid[i]
                );
            } else if trace[i] != 0.0 {
                inside += 1;
            }
        }
        assert!(inside >= 3, "{side}: {inside}");
    }
    // another grid placement; a right wheel of its own
    let other = wearing(&log, &[], &[("wearGridFrom", -0.02), ("wearGridTo", 0.03)]);
    let g = get_array(&other, "wearGrid");
    assert!((g[0] + 0.02).abs() < 1e-7 && (g[WEAR_POINTS - 1] - 0.03).abs() < 1e-7);
    let c = Fmu::new("s1002", &log);
    assert_eq!(penetration_hertz(&c), 0);
    let name = std::ffi::CString::new("S1002").unwrap();
    let vrs = [vr("wheelProfileRight")];
    // SAFETY: a live instance, one string.
    assert_eq!(
        unsafe { fmi2SetString(c.raw(), vrs.as_ptr(), 1, &name.as_ptr()) },
        0
    );
    assert_eq!(c.set_reals(&[(vr("ws.z"), -8e-5)]), 0);
    assert_eq!(c.initialise(), 0, "{}", messages(&log));
    let (l, r) = (get_array(&c, "wearGrid"), get_array(&c, "wearGridRight"));
    assert_eq!(l, grid);
    assert_ne!(r, l, "S1002's grid differs from LMA's");
    assert!((r[0] + 0.06).abs() < 1e-7 && (r[WEAR_POINTS - 1] - 0.05).abs() < 1e-7);
}

#[test]
fn the_wear_parameters_reach_the_wear_model() {
    let log = Log::default();
    let run = |ints: &[(&str, i32)]| {
        let c = wearing(&log, ints, &[]);
        assert_eq!(c.do_step(0.0, 1e-3), 0);
        let v: f64 = get_array(&c, "left.wearIncrement").iter().sum();
        assert!(v.is_finite());
        v
    };
    let rolled = run(&[]);
    let slid = run(&[("wearDistance", 2)]);
    let rigid = run(&[("wearSlip", 2)]);
    let usfd = run(&[("wearLaw", 2)]);
    let archard = run(&[("wearLaw", 3)]);
    assert!(rolled > 0.0 && slid > 0.0);
    // the distance slid is the slip (≈ 1e-3 here) times the distance rolled
    assert!(slid < 0.05 * rolled, "{slid} vs {rolled}");
    for (what, v) in [("rigid slip", rigid), ("USFD", usfd), ("Archard", archard)] {
        assert!(v > 0.0 && v != rolled, "{what}: {v} vs {rolled}");
    }
    // density: the Tγ/A laws' depth is the mass over ρ
    let c = wearing(&log, &[], &[("density", 3900.0)]);
    assert_eq!(c.do_step(0.0, 1e-3), 0);
    let half: f64 = get_array(&c, "left.wearIncrement").iter().sum();
    assert!(rel(half, 2.0 * rolled) < 1e-12, "{half} vs 2 × {rolled}");
}

/// Outputs of every Real and Integer variable, as bits, after each of `steps` steps from step
/// `k0` (ws.y and ws.vy vary).
fn run(c: &Fmu, k0: usize, steps: usize) -> Vec<u64> {
    let reals = all_real_vrs();
    let ints = [
        vr("left.patches"),
        vr("right.patches"),
        vr("status"),
        vr("profileUpdates"),
    ];
    let mut out = Vec::new();
    for k in k0..k0 + steps {
        let t = k as f64 * 1e-3;
        let y = 3e-3 + 1e-3 * (t * 40.0).sin();
        assert_eq!(
            c.set_reals(&[(vr("ws.y"), y), (vr("ws.vy"), 0.04 * (t * 40.0).cos())]),
            0
        );
        assert_eq!(c.do_step(t, 1e-3), 0);
        let (s, x) = c.get_reals(&reals);
        assert_eq!(s, 0);
        out.extend(x.iter().map(|v| v.to_bits()));
        let (_, i) = c.get_ints(&ints);
        out.extend(i.iter().map(|&v| v as u64));
    }
    out
}

fn updates(c: &Fmu) -> i32 {
    c.get_ints(&[vr("profileUpdates")]).1[0]
}

/// The FMU's outputs after a profile update equal the core's on the worn wheels made from the
/// unworn ones and the total depth (not from the previous worn wheels: no compounded smoothing).
#[test]
fn a_profile_update_puts_the_contact_on_the_worn_wheels_at_the_set_distance() {
    let log = Log::default();
    let d_update = 1.0;
    let c = wearing(
        &log,
        &[("profileUpdate", 2)],
        &[("wearScale", 1e6), ("profileUpdateDistance", d_update)],
    );
    let events = [std::ffi::CString::new("logEvents").unwrap()];
    let events = [events[0].as_ptr()];
    // SAFETY: a live instance, one category.
    assert_eq!(
        unsafe { fmi2SetDebugLogging(c.raw(), 1, 1, events.as_ptr()) },
        0
    );
    let v = default_state().speed;
    let (mut rolled, mut since, mut expected) = (0.0f64, 0.0f64, 0);
    let mut fz_before = get(&c, &["left.Fz"])[0];
    let mut seen = 0;
    for k in 0..40 {
        assert_eq!(c.do_step(k as f64 * 1e-3, 1e-3), 0, "{}", messages(&log));
        rolled += v * 1e-3;
        if rolled - since >= d_update {
            since = rolled;
            expected += 1;
        }
        assert_eq!(updates(&c), expected, "step {k}");
        let out = get(
            &c,
            &["left.Fz", "right.Fz", "left.p1.N", "left.p1.rollingRadius"],
        );
        assert!(out.iter().all(|x| x.is_finite()), "{out:?}");
        // the next evaluation runs on the worn wheels; the wear of a metre or two at wearScale
        // 1e6 (≈ 0.05 mm) changes the load by a part, not by all of it
        assert!(
            (out[0] - fz_before).abs() < 0.5 * fz_before,
            "step {k}: {} vs {fz_before}",
            out[0]
        );
        fz_before = out[0];
        if expected > seen {
            seen = expected;
            // the core on the wheels worn by the total depth, built from the unworn ones
            let mut ev = Evaluator::new(
                &Parameters {
                    wear_scale: 1e6,
                    profile_update: ProfileUpdate::Distance,
                    profile_update_distance: d_update,
                    ..wearing_params()
                },
                None,
            )
            .unwrap();
            let worn: Vec<_> = (0..2)
                .map(|s| {
                    let mut g = ev.model().wear_grid(s).clone();
                    let d = get_array(&c, &format!("{}.wearDepth", ["left", "right"][s]));
                    g.depth_mut()
                        .iter_mut()
                        .zip(&d)
                        .for_each(|(a, b)| *a = b * 1e3);
                    let w = wheel_rail_wear::wear::update::worn_profile(
                        &ev.unworn_wheels()[s],
                        &g,
                        2.0,
                        "worn",
                    )
                    .unwrap();
                    std::sync::Arc::new(w)
                })
                .collect();
            ev.set_wheels([worn[0].clone(), worn[1].clone()]).unwrap();
            assert!(ev.is_worn());
            let r = ev.evaluate(&wearing_state(), None).unwrap();
            for (got, want) in out.iter().zip([
                r.wheels[0].force[2],
                r.wheels[1].force[2],
                r.wheels[0].patches[0].normal,
                r.wheels[0].patches[0].rolling_radius,
            ]) {
                assert!(
                    rel(*got, want) < 1e-9,
                    "after update {expected}: {got} vs {want}"
                );
            }
        }
    }
    assert_eq!(expected, 3, "updates at 1, 2, 3 m");
    // the wear accumulates on over the updates: the depth grows, on the unworn grid
    assert!(get(&c, &["left.wearDepthMax"])[0] > 5e-5);
    assert!(
        messages(&log).contains("profile update 3"),
        "{}",
        messages(&log)
    );
}

#[test]
fn a_profile_update_at_a_depth() {
    let log = Log::default();
    let threshold = 2e-5;
    let c = wearing(
        &log,
        &[("profileUpdate", 3)],
        &[("wearScale", 1e6), ("profileUpdateDepth", threshold)],
    );
    let depth = |c: &Fmu| {
        [
            get_array(c, "left.wearDepth"),
            get_array(c, "right.wearDepth"),
        ]
    };
    let mut at_update = depth(&c);
    let mut steps = Vec::new();
    for k in 0..30 {
        assert_eq!(c.do_step(k as f64 * 1e-3, 1e-3), 0);
        let d = depth(&c);
        let added = (0..2)
            .flat_map(|s| (0..WEAR_POINTS).map(move |i| (s, i)))
            .map(|(s, i)| d[s][i] - at_update[s][i])
            .fold(0.0, f64::max);
        let due = added >= threshold * (1.0 + 1e-9);
        let not_due = added < threshold * (1.0 - 1e-9);
        if updates(&c) > steps.len() as i32 {
            assert!(!not_due, "step {k}: updated after {added} m");
            steps.push(k);
            at_update = d;
        } else {
            assert!(!due, "step {k}: not updated after {added} m");
        }
    }
    assert!(steps.len() >= 2, "{steps:?}");
}

#[test]
fn the_fmu_state_continues_bit_identically_across_profile_updates() {
    let log = Log::default();
    let make = || {
        wearing(
            &log,
            &[("profileUpdate", 2)],
            &[("wearScale", 1e6), ("profileUpdateDistance", 1.0)],
        )
    };
    let c = make();
    run(&c, 0, 8);
    assert_eq!(updates(&c), 0);
    // SAFETY: live instances and states throughout.
    unsafe {
        let (mut s1, mut s2) = (std::ptr::null_mut(), std::ptr::null_mut());
        assert_eq!(fmi2GetFMUstate(c.raw(), &mut s1), 0);
        let b1 = serialise(&c, s1);
        let through = run(&c, 8, 22);
        assert!(updates(&c) >= 2);
        assert_eq!(fmi2GetFMUstate(c.raw(), &mut s2), 0);
        let b2 = serialise(&c, s2);
        let after = run(&c, 30, 10);
        // back before the updates in the same instance: the same updates again
        assert_eq!(fmi2SetFMUstate(c.raw(), s1), 0);
        assert_eq!(updates(&c), 0);
        assert!(run(&c, 8, 22) == through, "restored before the updates");
        assert!(run(&c, 30, 10) == after);
        // back after them: the worn wheels of that state
        assert_eq!(fmi2SetFMUstate(c.raw(), s1), 0);
        run(&c, 8, 3);
        assert_eq!(fmi2SetFMUstate(c.raw(), s2), 0);
        assert!(run(&c, 30, 10) == after, "restored after the updates");
        // deserialised into fresh instances, before and after the updates
        for (bytes, k0, steps, want) in [(&b1, 8, 22, &through), (&b2, 30, 10, &after)] {
            let d = make();
            let mut st = std::ptr::null_mut();
            assert_eq!(
                fmi2DeSerializeFMUstate(d.raw(), bytes.as_ptr(), bytes.len(), &mut st),
                0
            );
            assert_eq!(fmi2SetFMUstate(d.raw(), st), 0);
            assert!(run(&d, k0, steps) == *want, "deserialised, from step {k0}");
            assert_eq!(fmi2FreeFMUstate(d.raw(), &mut st), 0);
        }
        // a reset goes back to the unworn wheels
        assert_eq!(fmi2Reset(c.raw()), 0);
        assert_eq!(penetration_hertz(&c), 0);
        assert_eq!(c.set_ints(&[(vr("profileUpdate"), 2)]), 0);
        assert_eq!(
            c.set_reals(&[
                (vr("wearScale"), 1e6),
                (vr("profileUpdateDistance"), 1.0),
                (vr("ws.y"), 3e-3),
                (vr("ws.z"), -8e-5)
            ]),
            0
        );
        assert_eq!(c.initialise(), 0);
        let fresh = make();
        assert!(run(&c, 0, 15) == run(&fresh, 0, 15), "after a reset");
        assert_eq!(fmi2FreeFMUstate(c.raw(), &mut s1), 0);
        assert_eq!(fmi2FreeFMUstate(c.raw(), &mut s2), 0);
    }
}

/// The serialised bytes of a state.
///
/// # Safety
/// `st` is a live state of `c`.
unsafe fn serialise(c: &Fmu, st: *mut std::ffi::c_void) -> Vec<std::ffi::c_char> {
    let mut size = 0usize;
    // SAFETY: by the contract.
    unsafe {
        assert_eq!(fmi2SerializedFMUstateSize(c.raw(), st, &mut size), 0);
        let mut b = vec![0 as std::ffi::c_char; size];
        assert_eq!(fmi2SerializeFMUstate(c.raw(), st, b.as_mut_ptr(), size), 0);
        b
    }
}

#[test]
fn a_failing_profile_update_is_an_error_with_a_message() {
    let log = Log::default();
    // 0.95 m of wear in one step (within the depth's documented range of 1 m): the worn
    // profile turns back on itself
    let c = wearing(
        &log,
        &[("profileUpdate", 3)],
        &[("wearScale", 1.7e8), ("profileUpdateDepth", 1e-6)],
    );
    assert_eq!(c.do_step(0.0, 1.0), 3);
    let m = messages(&log);
    let last = m.lines().last().unwrap();
    assert!(
        last.contains("fmi2DoStep") && last.contains("profile update 1"),
        "{last}"
    );
    assert_eq!(
        c.do_step(1.0, 1e-3),
        3,
        "the instance is in the Error state"
    );
    // SAFETY: a live instance.
    assert_eq!(unsafe { fmi2Reset(c.raw()) }, 0);
    assert_eq!(c.initialise(), 0);
    assert_eq!(c.do_step(0.0, 1e-3), 0);
}

#[test]
fn a_grid_of_no_length_is_refused() {
    let log = Log::default();
    let c = Fmu::new("grid", &log);
    assert_eq!(
        c.set_reals(&[(vr("wearGridFrom"), 0.01), (vr("wearGridTo"), 0.01)]),
        0
    );
    assert_eq!(c.initialise(), 3);
    let m = messages(&log);
    let last = m.lines().last().unwrap();
    assert!(
        last.contains("wearGridFrom") && last.contains("wearGridTo"),
        "{last}"
    );
    // the wear grid is a calculated parameter: not settable
    let c = Fmu::new("grid2", &log);
    assert_eq!(c.set_reals(&[(vr("wearGrid[3]"), 0.0)]), 3);
    assert!(
        messages(&log)
            .lines()
            .last()
            .unwrap()
            .contains("calculated parameter")
    );
    assert_eq!(c.set_reals(&[(vr("left.wearDepth[3]"), 0.0)]), 3);
}
