//! RNHM — the robust non-Hertzian model of Sun et al. (Multibody System Dynamics 59 (2023)
//! 193–237): the Kik–Piotrowski model ([`super::kp`]) with FASTSIM, improved in four ways. The
//! paper itself was not available; this is our reading of its abstract (see `docs/models.md`),
//! checked against the open KPEC method of CONTACT (Vollebregt, `src/m_snorm.f90`,
//! `snorm_kpec_method`, `kpec_equiv_ellipse`).
//!
//! 1. **Contact angle over the patch** ([`pressure_centre`]): the patch's normal force acts along
//!    the force-weighted mean of the local rail normals over the strips,
//!    `n̄ ∝ Σ_j N_j n(s_j)`, at the patch's pressure centre, instead of along the normal at the
//!    initial contact point. Where the initial contact point jumps (two minima of nearly equal
//!    depth) the patch — and with it n̄ — changes continuously, so the lateral force does not jump.
//! 2. **Curved rigid slip**: [`crate::tangential::rigid_slip`] (seed Eqs. 5–6).
//! 3. **Geometry-dependent virtual-penetration reduction factor** ([`reduction_factor`]): instead
//!    of the constant ε = 0.55, ε is chosen so that for an elliptic gap the virtual-penetration
//!    region has the Hertz area. For h = A x² + B y² the region g ≤ ε δ is an ellipse of
//!    semi-axes √(εδ/A), √(εδ/B); equal to the Hertz area π a_H b_H when
//!
//!    ```text
//!      ε_H(A, B) = a_H b_H √(A B) / δ_H = E(e) √(A B) / (K(e) (A + B) g),
//!    ```
//!
//!    g = b′/a′ and e the Hertz ellipse's axis ratio and eccentricity (a function of B/A only;
//!    ε_H = ½ for a circle). With the area matched, N(δ) matches Hertz too, to < 0.1 % for
//!    0.1 ≤ B/A ≤ 10, because N = (2/3) π E* δ a′/K(e) depends on the shape of an ellipse of
//!    given area only to second order. The shape (a/b) and pmax are not matched: a single factor
//!    cannot do that (KPEC uses a factor that varies across the patch, ε(y), so that both
//!    semi-axes equal Hertz's; its pressure is then exactly Hertzian for an elliptic gap).
//!    A, B of a non-elliptic gap are those of the **equivalent quadratic gap** of the patch: B from
//!    the width 2w of the preliminary region h̃ < ε₀ δ (ε₀ = [`EPS_PRELIM`], as KPEC does),
//!    B = ε₀ δ / w², and A at its middle. Measured over the patch instead of at the initial
//!    contact point, B does not jump when the initial point jumps and stays positive on
//!    conformal (locally concave) gaps, so ε and the lateral edges of the patch move smoothly.
//! 4. **Equivalent ellipse** ([`equivalent_ellipse`]): the Kalker coefficients and the FASTSIM
//!    flexibilities of the non-elliptic patch are those of the ellipse with the patch's area and
//!    the ratio of its second moments of area, a/b = √(I_xx / I_ss) (for an ellipse
//!    I_xx = A a²/4, I_ss = A b²/4). KP's own choice — the half-length at the initial contact point
//!    and the half-width — jumps with the patch's width and with the initial point.
//!
//! Each improvement is switchable ([`RnhmOptions`]) so that tests can show what each removes.

use super::hertz::HertzShape;
use super::kp::run_edges;
use crate::geometry::scan::LateralScan;
use crate::patch_grid::PatchGrid;
use std::f64::consts::PI;

/// Reduction factor of the preliminary region that measures the equivalent lateral curvature.
pub const EPS_PRELIM: f64 = 0.5;

/// The four improvements of RNHM (the curved rigid slip is
/// [`crate::model::Settings::rigid_slip`]); all on by default.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RnhmOptions {
    /// 1: contact angle and point of application over the patch (pressure-weighted).
    pub patch_angle: bool,
    /// 3: geometry-dependent reduction factor ε_H instead of the constant of KP.
    pub hertz_reduction: bool,
    /// 4: equivalent ellipse from the area and second moments for the creep coefficients.
    pub equivalent_ellipse: bool,
}

impl Default for RnhmOptions {
    fn default() -> Self {
        RnhmOptions {
            patch_angle: true,
            hertz_reduction: true,
            equivalent_ellipse: true,
        }
    }
}

/// ε_H(A, B) of the module docs: the reduction factor that gives the virtual-penetration region
/// of the elliptic gap A x² + B y² the Hertz area. Non-positive or non-finite curvatures give 0.5.
pub fn hertz_reduction(a_curv: f64, b_curv: f64) -> f64 {
    if !(a_curv > 0.0 && b_curv > 0.0 && a_curv.is_finite() && b_curv.is_finite()) {
        return 0.5;
    }
    match HertzShape::from_curvatures(a_curv, b_curv) {
        Some(s) => s.e_int * (a_curv * b_curv).sqrt() / (s.k_int * (a_curv + b_curv) * s.g),
        None => 0.5,
    }
}

/// The equivalent quadratic gap of the patch at approach `delta`: (A, B) with B from the width of
/// the preliminary region h̃ < ε₀ δ and A at its middle. The scan must cover ε₀ δ; it is set to
/// the approach δ ([`LateralScan::set_approach`]).
pub fn equivalent_curvatures(scan: &mut LateralScan, delta: f64) -> (f64, f64) {
    scan.set_approach(delta);
    let scan = &*scan;
    let thr = EPS_PRELIM * delta;
    let (lo, hi, _) = run_edges(scan, thr);
    let w = 0.5 * (hi - lo);
    let a = scan.a_curv_at(0.5 * (lo + hi));
    let b = if w > 0.0 {
        thr / (w * w)
    } else {
        scan.a_curv_at(0.0)
    };
    (a, b)
}

/// RNHM's reduction factor at approach `delta` (improvement 3): ε_H of the equivalent quadratic
/// gap. The scan must cover ε₀ δ.
pub fn reduction_factor(scan: &mut LateralScan, delta: f64) -> f64 {
    reduction_and_force_factor(scan, delta).0
}

/// ε_H and the force factor c_H (see [`hertz_force_factor`]) of the equivalent quadratic gap at
/// approach `delta`. The scan must cover ε₀ δ.
pub fn reduction_and_force_factor(scan: &mut LateralScan, delta: f64) -> (f64, f64) {
    let (a, b) = equivalent_curvatures(scan, delta);
    let eps = hertz_reduction(a, b);
    (eps, hertz_force_factor(a, b, eps))
}

/// The factor on the KP pressure that makes the normal force of an elliptic gap Hertz's, with the
/// region already of the Hertz area (ε = ε_H). For h = A x² + B y² the KP region at ε is the
/// ellipse of semi-axes √(εδ/A), √(εδ/B) with the Hertz-shaped (semi-ellipsoidal) pressure, whose
/// compatibility at the centre gives p₀′ = E* δ / (b′ K(e′)) — b′ its minor semi-axis, e′ its
/// eccentricity — where Hertz has p₀ = E* δ / (b K(e)) on its own ellipse. At equal area the
/// forces are in the ratio of p₀, so c_H = b′ K(e′) / (b K(e)) gives N(δ) = N_Hertz(δ) and, the
/// area being Hertz's too, pmax = 3N/(2π·area) = Hertz's: only the axis ratio stays KP's. c_H
/// depends on B/A only (1 for a circle; 0.986 at B/A = 0.3 and 3). Non-positive or non-finite
/// curvatures give 1.
pub fn hertz_force_factor(a_curv: f64, b_curv: f64, eps: f64) -> f64 {
    if !(a_curv > 0.0 && b_curv > 0.0 && eps > 0.0 && a_curv.is_finite() && b_curv.is_finite()) {
        return 1.0;
    }
    let Some(sh) = HertzShape::from_curvatures(a_curv, b_curv) else {
        return 1.0;
    };
    // Hertz's minor semi-axis at unit approach (independent of E*) and K(e)
    let h = sh.with_approach(1.0, 1.0);
    let minor = h.a.min(h.b);
    // the KP region's minor semi-axis at unit approach, and its K(e′)
    let minor_kp = (eps / a_curv.max(b_curv)).sqrt();
    let g_kp = (a_curv.min(b_curv) / a_curv.max(b_curv)).sqrt();
    let (k_kp, _) = super::hertz::elliptic_ke((1.0 - g_kp * g_kp).max(0.0).sqrt());
    let c = minor_kp * k_kp / (minor * sh.k_int);
    if c.is_finite() && c > 0.0 { c } else { 1.0 }
}

/// The equivalent ellipse (a along x, b lateral; mm) of the patch on `grid`: the patch's area and
/// the ratio of its second moments of area (improvement 4). Each strip counts with its own length
/// (its offset along x, from yaw, does not lengthen the ellipse). The empty grid gives (0, 0).
pub fn equivalent_ellipse(grid: &PatchGrid) -> (f64, f64) {
    let mut area = 0.0;
    let mut sy = 0.0;
    for st in grid.strips() {
        let da = (st.x_lead - st.x_trail).max(0.0) * st.dy;
        area += da;
        sy += da * st.y;
    }
    if area.is_nan() || area <= 0.0 {
        return (0.0, 0.0);
    }
    let ybar = sy / area;
    let (mut ixx, mut iyy) = (0.0, 0.0);
    for st in grid.strips() {
        let len = (st.x_lead - st.x_trail).max(0.0);
        let da = len * st.dy;
        let half = 0.5 * len;
        ixx += da * half * half / 3.0;
        let d = st.y - ybar;
        iyy += da * (d * d + st.dy * st.dy / 12.0);
    }
    let ratio = (ixx / iyy).sqrt();
    ((area * ratio / PI).sqrt(), (area / (PI * ratio)).sqrt())
}

/// The force-weighted contact angle and pressure centre of a patch (improvement 1).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PatchCentre {
    /// Angle of the resultant of the local normal forces (rad, convention of the contact angle).
    pub angle: f64,
    /// Lateral position of the pressure centre (mm, s of the patch frame).
    pub s: f64,
    /// Longitudinal position of the pressure centre (mm, x of the patch frame).
    pub x: f64,
}

/// The pressure centre of the patch on `grid` and the angle of Σ_j N_j n(s_j), n(s_j) the local
/// rail normal at strip j from `scan`. An empty grid gives the initial contact point.
pub fn pressure_centre(grid: &PatchGrid, scan: &LateralScan) -> PatchCentre {
    let (mut f, mut fs, mut fx, mut sn, mut cn) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for (j, st) in grid.strips().iter().enumerate() {
        if st.n == 0 {
            continue;
        }
        // the strip's force: its semi-ellipse integrated, (π/2) p_peak × length/2 × width (the
        // element pressures are scaled to it), or their sum where the filler gave no peak
        let fj: f64 = if st.p_peak > 0.0 {
            0.25 * PI * st.p_peak * (st.x_lead - st.x_trail) * st.dy
        } else {
            grid.strip_pressure(j).iter().sum::<f64>() * st.element_area()
        };
        let ang = scan.angle_at(st.y);
        f += fj;
        fs += fj * st.y;
        fx += fj * 0.5 * (st.x_lead + st.x_trail);
        sn += fj * ang.sin();
        cn += fj * ang.cos();
    }
    if f.is_nan() || f <= 0.0 {
        return PatchCentre {
            angle: scan.origin().angle,
            s: 0.0,
            x: 0.0,
        };
    }
    PatchCentre {
        angle: sn.atan2(cn),
        s: fs / f,
        x: fx / f,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reduction_factor_of_a_circle_is_one_half() {
        assert!((hertz_reduction(1e-3, 1e-3) - 0.5).abs() < 1e-12);
        // symmetric in A and B, and within (0.3, 0.7) over four decades of B/A
        for r in [1e-2, 0.1, 0.3, 3.0, 10.0, 100.0] {
            let e1 = hertz_reduction(1e-3, r * 1e-3);
            let e2 = hertz_reduction(r * 1e-3, 1e-3);
            assert!(
                (e1 - e2).abs() < 1e-12 && e1 > 0.3 && e1 < 0.7,
                "B/A {r}: {e1} {e2}"
            );
        }
    }

    #[test]
    fn equivalent_ellipse_of_an_ellipse() {
        let mut g = PatchGrid::new();
        g.fill_ellipse(
            6.0,
            3.0,
            1e4,
            80,
            4,
            crate::patch_grid::TractionBound::Elliptic,
        );
        let (a, b) = equivalent_ellipse(&g);
        assert!(
            (a / 6.0 - 1.0).abs() < 2e-3 && (b / 3.0 - 1.0).abs() < 2e-3,
            "{a} {b}"
        );
    }
}
