//! Kik–Piotrowski normal contact: the non-elliptic patch from a virtual penetration of the
//! undeformed distance, a semi-elliptic pressure along x in each strip and the pressure level from
//! the half-space compatibility at the initial contact point.
//!
//! Reference: J. Piotrowski, W. Kik, "A simplified model of wheel/rail contact mechanics for
//! non-Hertzian problems and its application in rail vehicle dynamic simulations", Vehicle System
//! Dynamics 46 (2008) 27–48.
//!
//! # Model
//!
//! With the undeformed distance of the patch at approach δ (see [`super::scan`]),
//! `g(x, s) = h̃(s) + A(s) (x − x̃(s))²`, measured from the initial contact point O (g(0,0) = 0),
//! the contact area is taken as the region of **virtual** interpenetration `g(x, s) ≤ ε δ`, with a
//! reduction factor ε < 1 (KP: ε ≈ 0.55) that accounts for the material pushed down around a
//! real contact (the interpenetration region of the rigid bodies at the full δ is too large: for
//! a circular Hertz contact it has twice the Hertz area). On each lateral strip s this region is
//! the interval `|x − x̃(s)| ≤ a(s)`, `a(s)² = (ε δ − h̃(s)) / A(s)`; the patch is the run of
//! strips with a(s)² > 0 that contains O (one patch per run; a wheel's second run, around another
//! local minimum of the gap, is another patch). The pressure is semi-elliptic along x in each
//! strip,
//!
//! ```text
//!   p(x, s) = p₀ √(a(s)² − (x − x̃(s))²) / a(0),
//! ```
//!
//! which is exactly the Hertz distribution when the gap is elliptic (a(s) = a √(1 − s²/b²)), and
//! p₀ follows from the compatibility of the normal displacements at O, where the bodies approach
//! by exactly δ:
//!
//! ```text
//!   δ = 1/(π E*) ∫∫ p / r dA   ⇒   p₀ = π E* δ / ∫∫ (p/p₀) / r dA
//! ```
//!
//! (see [`super::influence`]). The normal force is `N = p₀ Σ_strips dy · π a(s)² / (2 a(0))`
//! (the x-integral of the semi-ellipse is exact; the element pressures of each strip are scaled to
//! it, so FASTSIM's traction bound μ p integrates to μ N exactly).
//!
//! # N(δ)
//!
//! For a quadratic gap N ∝ δ^{3/2}; in general N(δ) is continuous and increasing (the region
//! grows with δ and p₀ with it), so a prescribed load is a 1-D root on δ: [`monotone_root`] solves
//! N(δ)^{2/3} = N^{2/3}, nearly linear in δ, by bracketing and Illinois false position.
//!
//! # Discretisation
//!
//! The run's edges are roots of the interpolated h̃(s) = ε δ, so the patch's lateral extent moves
//! continuously with δ and with the pose; `ns` strips of equal width span it, each with `nx`
//! elements of equal length over its own [x̃ − a, x̃ + a]. Coordinates are those of the patch
//! frame with origin O: x along the rolling direction, s (the grid's y) lateral toward the field
//! side.

use super::influence::pressure_integral;
use crate::geometry::scan::LateralScan;
use crate::patch_grid::PatchGrid;
use crate::roots::{Illinois, illinois_increasing};
use std::f64::consts::PI;

/// Kik and Piotrowski's constant virtual-penetration reduction factor.
pub const EPS_KP: f64 = 0.55;

/// One non-elliptic patch (see the module docs). Lengths in mm, forces in N, pressures in MPa.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct KpPatch {
    /// Normal force N.
    pub n: f64,
    /// Approach δ of the patch at the initial contact point.
    pub approach: f64,
    /// The virtual-penetration reduction factor used.
    pub eps: f64,
    /// Pressure level p₀ (the pressure at the centre of the strip through O).
    pub p0: f64,
    /// Maximum pressure (over the strip centres).
    pub pmax: f64,
    /// Area Σ 2 a(s) dy.
    pub area: f64,
    /// Lateral edges of the patch (s, mm).
    pub s_lo: f64,
    /// Right edge.
    pub s_hi: f64,
    /// True when a side of the run reached the end of the scan (profile end or sample limit).
    pub open: bool,
    /// Half-length a(0) of the strip through the initial contact point.
    pub a_ref: f64,
    /// Wheel profile coordinates at the two lateral edges (mm).
    pub y_wheel: [f64; 2],
}

impl KpPatch {
    /// True when the patch carries load.
    pub fn is_contact(&self) -> bool {
        self.n > 0.0 && self.area > 0.0
    }

    /// Kik and Piotrowski's own ellipse for the creep coefficients: the half-length at the initial
    /// contact point and the half-width of the patch, (a, b).
    pub fn kp_ellipse(&self) -> (f64, f64) {
        (self.a_ref, 0.5 * (self.s_hi - self.s_lo))
    }
}

/// The run of virtual interpenetration h̃(s) < `threshold` containing the initial contact point:
/// its edges (s) and whether a side is open. The scan must cover the threshold
/// ([`LateralScan::ensure`]).
pub fn run_edges(scan: &LateralScan, threshold: f64) -> (f64, f64, bool) {
    let l = scan.edge(threshold, -1);
    let r = scan.edge(threshold, 1);
    (l.s, r.s, l.open || r.open)
}

/// Builds the Kik–Piotrowski patch at approach `delta` (mm) with reduction factor `eps` on `ns`
/// strips × `nx` elements into `grid` (pressures in MPa), with E* = `e_star` (MPa). The scan must
/// cover the threshold ε δ; it is set to the approach δ ([`LateralScan::set_approach`]), where it
/// stays for the later users of the patch (pressure centre, rigid slip, wear). No contact (δ ≤ 0,
/// an invalid scan) gives an empty grid and the zero patch.
pub fn fill_patch(
    scan: &mut LateralScan,
    delta: f64,
    eps: f64,
    ns: usize,
    nx: usize,
    e_star: f64,
    grid: &mut PatchGrid,
) -> KpPatch {
    grid.clear();
    let thr = eps * delta;
    if !(delta > 0.0 && thr > 0.0 && thr.is_finite() && scan.is_valid() && ns > 0 && nx > 0) {
        return KpPatch::default();
    }
    // the strips at this approach (the wheel's section slid along the contact plane)
    scan.set_approach(delta);
    let (s_lo, s_hi, open) = run_edges(scan, thr);
    scan.note_run_open(open);
    let scan = &*scan;
    let width = s_hi - s_lo;
    let a0 = scan.a_curv_at(0.0);
    if !(width > 0.0 && a0 > 0.0) {
        return KpPatch::default();
    }
    let a_ref = (thr / a0).sqrt();
    let inv_aref = 1.0 / a_ref;
    let dy = width / ns as f64;
    let nxf = nx as f64;
    let mut force_unit = 0.0; // Σ dy π a²/(2 a_ref) for p0 = 1
    let mut area = 0.0;
    let mut a_max = 0.0f64;
    for j in 0..ns {
        let s = s_lo + (j as f64 + 0.5) * dy;
        let (qh, qx, qa) = scan.strip_at(s);
        let a2 = ((thr - qh) / qa.max(1e-12)).max(0.0);
        let a = a2.sqrt();
        let ps = grid.push_strip(s, dy, qx + a, qx - a, nx);
        if ps.is_empty() {
            continue;
        }
        let dx = 2.0 * a / nxf;
        let mut sum = 0.0;
        for (k, p) in ps.iter_mut().enumerate() {
            let xi = a - (k as f64 + 0.5) * dx;
            let v = (a2 - xi * xi).max(0.0).sqrt();
            *p = v;
            sum += v;
        }
        let target = 0.5 * PI * a2 * inv_aref; // ∫ √(a² − x²) dx / a_ref
        let scale = target / (sum * dx);
        ps.iter_mut().for_each(|p| *p *= scale);
        grid.set_strip_peak(j, a * inv_aref);
        force_unit += target * dy;
        area += 2.0 * a * dy;
        a_max = a_max.max(a);
    }
    let integral = pressure_integral(grid, 0.0, 0.0);
    if integral.is_nan() || integral <= 0.0 {
        grid.clear();
        return KpPatch::default();
    }
    let p0 = PI * e_star * delta / integral;
    grid.scale_pressure(p0);
    let y_wheel = [scan.y_wheel_at(s_lo), scan.y_wheel_at(s_hi)];
    KpPatch {
        n: p0 * force_unit,
        approach: delta,
        eps,
        p0,
        pmax: p0 * a_max * inv_aref,
        area,
        s_lo,
        s_hi,
        open,
        a_ref,
        y_wheel,
    }
}

/// Root of an increasing force law: the x ≥ `x_lo` at which `f(x)` (N, f(x_lo) ≤ target, f
/// continuous and increasing) equals `target` > 0, to the relative force tolerance `rel_tol`.
/// Solves f^{2/3} = target^{2/3} (linear in x for a Hertzian law N ∝ δ^{3/2}) by growing a
/// bracket from `x_guess` and closing it by Illinois false position, with bisection where a step
/// leaves the bracket. Returns `None` when no bracket is found (f stays below the target).
pub fn monotone_root(
    mut f: impl FnMut(f64) -> f64,
    target: f64,
    x_lo: f64,
    x_guess: f64,
    rel_tol: f64,
) -> Option<f64> {
    if target.is_nan() || target <= 0.0 {
        return Some(x_lo);
    }
    let t = target.powf(2.0 / 3.0);
    let phi = |v: f64| v.max(0.0).powf(2.0 / 3.0) - t;
    let mut a = x_lo;
    let mut fa = -t;
    let mut b = if x_guess > x_lo { x_guess } else { x_lo + 1e-3 };
    let mut vb = f(b);
    let mut fb = phi(vb);
    let mut grow = 0;
    while fb < 0.0 {
        // secant extrapolation from (a, fa), at least doubling the step
        let w = b - x_lo;
        let sec = if fb > fa {
            b + (b - a) * (-fb) / (fb - fa)
        } else {
            b + w
        };
        a = b;
        fa = fb;
        b = sec.max(x_lo + 2.0 * w).min(x_lo + 64.0 * w);
        vb = f(b);
        fb = phi(vb);
        grow += 1;
        if grow > 60 {
            return None;
        }
    }
    if (vb - target).abs() <= rel_tol * target {
        return Some(b);
    }
    // the force at the last point, for the tolerance test on it
    let v = std::cell::Cell::new(vb);
    let closed = illinois_increasing(
        (a, fa),
        (b, fb),
        200,
        |m| {
            v.set(f(m));
            Some(phi(v.get()))
        },
        |_, _, a, b| {
            (v.get() - target).abs() <= rel_tol * target
                || (b - a).abs() <= 1e-15 * b.abs().max(1e-12)
        },
    )?;
    match closed {
        Illinois::Converged { x, .. } => Some(x),
        Illinois::Exhausted { a, b, .. } => Some(0.5 * (a + b)),
    }
}

/// What [`warm_root`] found: the root, the evaluations it took, and the measured gain of the
/// derivative estimate (the secant slope of φ over the first step divided by the raw estimate at
/// the start, when there was a step): the `gain` for the next root of the same law.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WarmRoot {
    /// The root.
    pub x: f64,
    /// Evaluations of f.
    pub evaluations: usize,
    /// Measured gain of the derivative estimate (see the type's docs).
    pub gain: Option<f64>,
}

/// The root of the increasing `f`(x) = `target` (> 0) from a warm start `x0` where `f` is positive
/// (a contact that carries load), `x_lo` < x0 where f = 0 (first contact: the bracket's lower end
/// from the start): `f` returns the value and an estimate of its derivative, which
/// `gain` multiplies (1 for none; [`WarmRoot::gain`] of the last root of the same law). One Newton
/// step on φ = f^{2/3} (linear in the approach for a Hertzian law, nearly so for KP/RNHM) from x0,
/// then secant steps on φ, kept inside the bracket as soon as one is known (bisection when a
/// secant leaves it). `None` when f(x0) is not positive or 12 evaluations do not reach `rel_tol`:
/// the caller falls back to [`monotone_root`]. A load solve started from the last solution needs
/// one to three evaluations where the cold [`monotone_root`] needs six.
pub fn warm_root(
    mut f: impl FnMut(f64) -> (f64, f64),
    target: f64,
    x_lo: f64,
    x0: f64,
    gain: f64,
    rel_tol: f64,
) -> Option<WarmRoot> {
    if target.is_nan() || target <= 0.0 {
        return None;
    }
    let t23 = target.powf(2.0 / 3.0);
    let phi = |v: f64| v.max(0.0).powf(2.0 / 3.0) - t23;
    let (v0, dv0) = f(x0);
    if v0.is_nan() || v0 <= 0.0 || dv0.is_nan() || dv0 <= 0.0 {
        return None;
    }
    if (v0 - target).abs() <= rel_tol * target {
        return Some(WarmRoot {
            x: x0,
            evaluations: 1,
            gain: None,
        });
    }
    let f0 = phi(v0);
    let slope0 = 2.0 / 3.0 * v0.powf(-1.0 / 3.0) * dv0;
    let gain = if gain.is_finite() && gain > 0.0 {
        gain
    } else {
        1.0
    };
    debug_assert_eq!(
        (x0 - f0 / (slope0 * gain)).to_bits(),
        warm_step(v0, dv0, target, x0, gain).to_bits()
    );
    // bracket ends: (x, φ) with φ < 0 (lo) and φ > 0 (hi)
    let first_contact = (x_lo < x0).then_some((x_lo, -t23));
    let (mut lo, mut hi) = if f0 < 0.0 {
        (Some((x0, f0)), None)
    } else {
        (first_contact, Some((x0, f0)))
    };
    let mut prev = (x0, f0);
    let mut measured = None;
    let mut x = x0 - f0 / (slope0 * gain);
    for n in 2..=12 {
        if let (Some(l), Some(h)) = (lo, hi)
            && !(x > l.0.min(h.0) && x < l.0.max(h.0))
        {
            x = 0.5 * (l.0 + h.0);
        }
        let (v, _) = f(x);
        let fx = phi(v);
        if n == 2 && x != x0 {
            let g = (fx - f0) / (x - x0) / slope0;
            measured = (g.is_finite() && g > 0.0).then_some(g);
        }
        if (v - target).abs() <= rel_tol * target {
            return Some(WarmRoot {
                x,
                evaluations: n,
                gain: measured,
            });
        }
        if fx < 0.0 {
            lo = Some((x, fx));
        } else {
            hi = Some((x, fx));
        }
        let next = if fx != prev.1 {
            x - fx * (x - prev.0) / (fx - prev.1)
        } else {
            f64::NAN
        };
        prev = (x, fx);
        x = match (lo, hi) {
            (Some(l), Some(h)) => {
                // secant between the bracket's ends (false position) when the last secant is off
                if next.is_finite() && next > l.0.min(h.0) && next < l.0.max(h.0) {
                    next
                } else {
                    l.0 - l.1 * (h.0 - l.0) / (h.1 - l.1)
                }
            }
            _ if next.is_finite() => next,
            _ => return None,
        };
    }
    None
}

/// The first Newton step of [`warm_root`] from x0, where f = `v0` > 0 with the derivative
/// estimate `dv0` (times `gain`), toward `target`: the same arithmetic, so the same value bit for
/// bit (a caller that estimates the root from one evaluation and later completes it with
/// [`warm_root`] evaluates there).
pub fn warm_step(v0: f64, dv0: f64, target: f64, x0: f64, gain: f64) -> f64 {
    let t23 = target.powf(2.0 / 3.0);
    let f0 = v0.max(0.0).powf(2.0 / 3.0) - t23;
    let slope0 = 2.0 / 3.0 * v0.powf(-1.0 / 3.0) * dv0;
    let gain = if gain.is_finite() && gain > 0.0 {
        gain
    } else {
        1.0
    };
    x0 - f0 / (slope0 * gain)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn warm_root_of_a_hertzian_law_in_two_evaluations() {
        let f = |x: f64| (5e4 * x.max(0.0).powf(1.5), 7.5e4 * x.max(0.0).sqrt());
        // exact φ-linearity: the Newton step lands on the root
        let r = warm_root(f, 1e4, 0.0, 0.3, 1.0, 1e-12).unwrap();
        assert!((5e4 * r.x.powf(1.5) / 1e4 - 1.0).abs() < 1e-12, "{r:?}");
        assert!(
            r.evaluations == 2 && (r.gain.unwrap() - 1.0).abs() < 1e-9,
            "{r:?}"
        );
        // a law that is not Hertzian (δ²) and a poor derivative: secant steps converge
        let g = |x: f64| (3e4 * x * x, 1e3);
        let r = warm_root(g, 1e4, 0.0, 0.5, 1.0, 1e-10).unwrap();
        assert!(
            (3e4 * r.x * r.x / 1e4 - 1.0).abs() < 1e-10 && r.evaluations <= 9,
            "{r:?}"
        );
        // a derivative estimate off by 20 %, corrected by the gain measured on the first root
        let h = |x: f64| (5e4 * x.max(0.0).powf(1.5), 0.8 * 7.5e4 * x.max(0.0).sqrt());
        let first = warm_root(h, 1e4, 0.0, 0.3, 1.0, 1e-10).unwrap();
        let second = warm_root(h, 1.01e4, 0.0, first.x, first.gain.unwrap(), 1e-10).unwrap();
        assert!((first.gain.unwrap() - 1.25).abs() < 0.05, "{first:?}");
        assert!(
            first.evaluations >= 3 && second.evaluations <= 2,
            "{first:?} {second:?}"
        );
        // no contact at the start: not the warm root's case
        assert!(warm_root(f, 1e4, -0.2, -0.1, 1.0, 1e-9).is_none());
    }

    #[test]
    fn root_of_hertzian_law_in_one_step() {
        let mut calls = 0;
        let r = monotone_root(
            |x| {
                calls += 1;
                5e4 * x.max(0.0).powf(1.5)
            },
            1e4,
            0.0,
            0.01,
            1e-12,
        )
        .unwrap();
        assert!((5e4 * r.powf(1.5) / 1e4 - 1.0).abs() < 1e-11);
        assert!(calls <= 4, "{calls} calls");
    }

    #[test]
    fn root_of_a_law_with_a_kink() {
        let f = |x: f64| {
            if x < 0.3 {
                1e3 * x
            } else {
                300.0 + 1e5 * (x - 0.3)
            }
        };
        let r = monotone_root(f, 5e3, 0.0, 0.01, 1e-12).unwrap();
        assert!((f(r) / 5e3 - 1.0).abs() < 1e-11, "{r}");
    }
}
