//! Continuity of the forces in the kinematics (issue "The FMU never lies", item 1): a fresh
//! evaluator per point (the FMU's cold start from the default state: a fresh instance per pose),
//! LMA on CHN60, the default parameters, the lateral force of both wheels (track frame).
//!
//! A jump is looked for, not sampled for: a sweep at a coarse step, every step much larger than
//! its neighbours' (3× and above 20 N) bisected down to 0.2 µm; what is still above 20 N across
//! 0.2 µm is a jump. (A continuous force with a slope of even 10⁴ N/mm moves 2 N in 0.2 µm.)
//!
//! - KP and RNHM: no jump above 20 N across ±10 mm, prescribed load and penetration along the same
//!   poses, without and with 2 mrad of yaw; at the flange root (7.50…7.70 mm, where the initial
//!   contact point jumps 0.54 mm between two minima of a flat gap) the issue's own check.
//! - Hertz: its single contact point jumps there (and a second patch is born at the flange): every
//!   jump above 20 N carries a status bit at one end (flat gap 128, two patches 2, or a load solve
//!   that did not converge 4).

use wheel_rail_wear::boundary::config::{Evaluator, Parameters, default_state};
use wheel_rail_wear::model::{
    ContactModel, LoadMode, STATUS_FLAT_GAP, STATUS_NOT_CONVERGED, STATUS_TWO_POINT,
};

/// One pose's lateral forces (left, right; N) and status, or `None` where it is refused.
type Sample = Option<([f64; 2], u32)>;

struct Sweep {
    ev: Evaluator,
    pen: Option<Evaluator>,
    yaw: f64,
}

impl Sweep {
    fn new(model: ContactModel, yaw: f64, penetration: bool) -> Self {
        let p = Parameters {
            contact_model: model,
            ..Parameters::default()
        };
        let pen = penetration.then(|| {
            Evaluator::new(
                &Parameters {
                    normal_mode: LoadMode::Penetration,
                    ..p.clone()
                },
                None,
            )
            .unwrap()
        });
        Sweep {
            ev: Evaluator::new(&p, None).unwrap(),
            pen,
            yaw,
        }
    }

    /// The prescribed-load solution at ws.y = `y` mm, or (with `penetration`) the penetration-mode
    /// solution at the pose the load solve found.
    fn at(&mut self, y: f64) -> Sample {
        let mut st = default_state();
        st.y = y * 1e-3;
        st.yaw = self.yaw;
        let r = self.ev.evaluate(&st, None).ok()?;
        let r = match &mut self.pen {
            None => r,
            Some(pen) => {
                st.z = r.solved_z;
                st.roll = r.solved_roll;
                pen.evaluate(&st, None).ok()?
            }
        };
        Some(([r.wheels[0].force[1], r.wheels[1].force[1]], r.status))
    }
}

/// The jumps above 20 N in [y0, y1] mm: (wheel, step N, where, statuses at both ends).
fn jumps(s: &mut Sweep, y0: f64, y1: f64, n: usize) -> Vec<(usize, f64, f64, u32, u32)> {
    let ys: Vec<f64> = (0..=n)
        .map(|k| y0 + (y1 - y0) * k as f64 / n as f64)
        .collect();
    let v: Vec<Sample> = ys.iter().map(|&y| s.at(y)).collect();
    let mut out = vec![];
    for side in 0..2 {
        let d: Vec<f64> = (1..v.len())
            .map(|k| match (v[k - 1], v[k]) {
                (Some(a), Some(b)) => (b.0[side] - a.0[side]).abs(),
                _ => 0.0,
            })
            .collect();
        for k in 0..d.len() {
            let before = if k > 0 { d[k - 1] } else { 0.0 };
            let after = d.get(k + 1).copied().unwrap_or(0.0);
            if !(d[k] > 20.0 && d[k] > 3.0 * before.max(after)) {
                continue;
            }
            let (mut lo, mut hi) = (ys[k], ys[k + 1]);
            let (mut a, mut b) = (v[k].unwrap(), v[k + 1].unwrap());
            while hi - lo > 2e-4 {
                let m = 0.5 * (lo + hi);
                let Some(c) = s.at(m) else { break };
                if (c.0[side] - a.0[side]).abs() > (b.0[side] - c.0[side]).abs() {
                    hi = m;
                    b = c;
                } else {
                    lo = m;
                    a = c;
                }
            }
            let step = (b.0[side] - a.0[side]).abs();
            if step > 20.0 {
                out.push((side, step, 0.5 * (lo + hi), a.1, b.1));
            }
        }
    }
    out
}

#[test]
fn kp_and_rnhm_at_the_flange_root() {
    // The check: ws.y 7.50…7.70 mm, poses 0.2 µm apart, no jump above 20 N in left.Fy
    // (and right.Fy at −7.70…−7.50). Before: 262 N (RNHM) and 65 N (KP) at 7.583 mm.
    for model in [ContactModel::RNHM, ContactModel::KP] {
        let mut s = Sweep::new(model, 0.0, false);
        let mut found = jumps(&mut s, 7.50, 7.70, 200);
        found.extend(jumps(&mut s, -7.70, -7.50, 200));
        println!("{model:?} at the flange root: {found:?}");
        assert!(found.is_empty(), "{model:?}: {found:?}");
    }
}

#[test]
fn kp_and_rnhm_are_continuous_across_the_shifts() {
    // ±10 mm in 10 µm steps, both wheels, prescribed load and penetration along its poses,
    // yaw 0 and 2 mrad.
    for model in [ContactModel::RNHM, ContactModel::KP] {
        for yaw in [0.0, 0.002] {
            for penetration in [false, true] {
                let mut s = Sweep::new(model, yaw, penetration);
                let found = jumps(&mut s, -10.0, 10.0, 2000);
                println!(
                    "{model:?}, yaw {yaw}, {}: {} jumps {found:?}",
                    if penetration {
                        "penetration along the load poses"
                    } else {
                        "prescribed load"
                    },
                    found.len()
                );
                assert!(found.is_empty(), "{model:?} yaw {yaw}: {found:?}");
            }
        }
    }
}

#[test]
fn hertz_jumps_carry_a_status_bit() {
    let flagged = STATUS_FLAT_GAP | STATUS_TWO_POINT | STATUS_NOT_CONVERGED;
    for yaw in [0.0, 0.002] {
        let mut s = Sweep::new(ContactModel::Hertz, yaw, false);
        let found = jumps(&mut s, -10.0, 10.0, 2000);
        println!("Hertz, yaw {yaw}: {} jumps", found.len());
        for (side, step, y, a, b) in &found {
            println!(
                "  {} wheel: {step:.1} N at {y:.7} mm, status {a} / {b}",
                ["left", "right"][*side]
            );
            assert!((a | b) & flagged != 0, "an unflagged Hertz jump at {y} mm");
        }
        assert!(
            !found.is_empty(),
            "the flat gap at the flange root makes Hertz jump"
        );
    }
}
