//! The rigid slip in the patch: on the tangent plane at the initial contact point (seed Eq. 4) or
//! on the curved contact surface (seed Eqs. 5–6).
//!
//! # Plane (seed Eq. 4)
//!
//! ```text
//!   w_x(x, y) = ξ − (y − y_c) φ,      w_y(x, y) = η + (x − x_c) φ
//! ```
//!
//! the linearisation of the relative velocity about the initial contact point (x_c, y_c): the
//! contact surface is taken as the tangent plane there.
//!
//! # Curved (seed Eqs. 5–6)
//!
//! The real contact surface is the mean of the wheel and rail surfaces (the two coincide after
//! deformation). Its normal distance from the tangent plane at the initial contact point O, on
//! the contact trace x_d(y),
//!
//! ```text
//!   Δz(y) = (z_w(x_d(y), y) + z_r(x_d(y), y))/2 − (z_w(x_c, y_c) + z_r(x_c, y_c))/2   (Eq. 6)
//! ```
//!
//! (along the patch normal n, from the rail into the wheel: [`crate::geometry::scan`]) moves the
//! material point toward the axle by Δz cos δ, so its circumferential speed changes by ω Δz cos δ
//! and the longitudinal rigid slip gains
//!
//! ```text
//!   w_x(x, y) = ξ − (y − y_c) φ + ω_y Δz(y) / V,     ω_y = ω cos δ                    (Eq. 5)
//! ```
//!
//! with ω_y the component of the wheel's angular velocity along the patch's lateral axis
//! ([`super::creepage::PatchKinematics::omega_lateral`]; its ω sin δ part is already in φ) and V
//! the (regularised) speed the creepages were divided by. Equivalently, for a wheelset without
//! roll and yaw, w_x(y) = (V − ω r(y))/V with r(y) the distance of the mean surface from the axle
//! on strip y: the exact form `tests/nonhertz.rs` checks. Both coincide at the initial contact
//! point; w_y is unchanged. The plane of the rigid slip (and of the creepages) stays the tangent
//! plane at the initial contact point.
//!
//! For the wheel hollow (κ_w > 0) on a convex rail (κ_r < 0) the mean surface lies below the plane
//! (Δz ≈ (κ_r − κ_w) y²/4 < 0), so the curved w_x is algebraically lower than the plane one
//! everywhere but at O; where the mean surface crosses the plane (flange root, gauge corner, worn
//! profiles) the sign of the difference changes.
//!
//! # Which surface: the mean (Eq. 6) or the wheel's
//!
//! The rigid slip is the velocity of the wheel's material point relative to the rail's at the same
//! place in the patch. The rail's points all move at −V (a prismatic rail); only the wheel's
//! point depends on where it is, through its distance from the axle. Eq. 6 puts that point on the
//! **mean** surface, (z_w + z_r)/2: the wheel surface displaced by half the local interpenetration
//! (the quasi-identical bodies share the compression). In Kalker's theory the rigid slip is that of
//! the **undeformed** particles — the elastic displacements enter through ∂u/∂x — so the wheel's
//! point sits on the undeformed wheel surface z_w: CONTACT's "true surfaces" variant
//! (`reference/contact/*_exact_d3.csv`). The two differ by half the undeformed gap,
//! Δz_wheel − Δz_mean = h̃(y)/2. On the LMA tread (R450 hollow, almost flat laterally) on the CHN60
//! crown (R300) the wheel surface hardly leaves the tangent plane, the mean surface does by half the
//! rail's drop: the mean reading adds 0.004–0.005 μN to F_x over the plane one, the wheel reading
//! (like CONTACT's) ≈ 0.0001. [`RigidSlip::Curved`] is the paper's (Eq. 6) and stays the default
//! for the paper's study; [`RigidSlip::CurvedWheel`] is the wheel-surface reading, which we judge
//! the consistent physics (docs/models.md).
//!
//! The per-strip term ω_y Δz / V is FASTSIM's `wx_extra` ([`super::fastsim::Strip::wx_extra`]).

use super::fastsim::PatchGrid;
use crate::geometry::scan::LateralScan;

/// How the rigid slip in the patch is computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum RigidSlip {
    /// On the tangent plane at the initial contact point (seed Eq. 4).
    Plane,
    /// On the curved mean contact surface (seed Eqs. 5–6).
    #[default]
    Curved,
    /// On the undeformed wheel surface (Kalker's rigid slip of the undeformed particles; CONTACT's
    /// "true surfaces"): Δz of the wheel instead of the mean surface.
    CurvedWheel,
}

impl RigidSlip {
    /// The surface the curved readings take Δz on; `None` for the plane.
    pub fn surface(self) -> Option<Surface> {
        match self {
            RigidSlip::Plane => None,
            RigidSlip::Curved => Some(Surface::Mean),
            RigidSlip::CurvedWheel => Some(Surface::Wheel),
        }
    }
}

/// The surface whose offset Δz from the tangent plane enters the curved rigid slip.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Surface {
    /// The mean of the wheel and rail surfaces (seed Eq. 6).
    Mean,
    /// The undeformed wheel surface.
    Wheel,
}

/// The extra longitudinal rigid slip ω_y Δz / V of the curved surface (—).
#[inline]
pub fn curved_extra(omega_lateral: f64, dz: f64, speed: f64) -> f64 {
    if speed > 0.0 && speed.is_finite() {
        omega_lateral * dz / speed
    } else {
        0.0
    }
}

/// Plane rigid slip: clears the extra longitudinal rigid slip of every strip.
pub fn set_plane(grid: &mut PatchGrid) {
    for j in 0..grid.n_strips() {
        grid.set_wx_extra(j, 0.0);
    }
}

/// Curved rigid slip on a non-elliptic patch: Δz of each strip from the lateral `scan` of its
/// contact point (strip y = the scan's s); the wheel surface lies h̃/2 above the mean one.
pub fn set_curved_from_scan(
    grid: &mut PatchGrid,
    scan: &LateralScan,
    surface: Surface,
    omega_lateral: f64,
    speed: f64,
) {
    for j in 0..grid.n_strips() {
        let (dz, h) = scan.dz_h_at(grid.strip(j).y);
        let dz = match surface {
            Surface::Mean => dz,
            Surface::Wheel => dz + 0.5 * h,
        };
        grid.set_wx_extra(j, curved_extra(omega_lateral, dz, speed));
    }
}

/// Curved rigid slip on a Hertzian patch: the mean surface of the quadratic approximation of the
/// two profiles, Δz(y) = (κ_r − κ_w) y² / 4 with the signed profile curvatures of
/// [`crate::geometry::PatchGeometry`] (κ_w > 0 hollow wheel, κ_r < 0 convex rail), or the wheel
/// surface, Δz(y) = −κ_w y²/2.
pub fn set_curved_quadratic(
    grid: &mut PatchGrid,
    surface: Surface,
    kappa_wheel: f64,
    kappa_rail: f64,
    omega_lateral: f64,
    speed: f64,
) {
    let c = match surface {
        Surface::Mean => 0.25 * (kappa_rail - kappa_wheel),
        Surface::Wheel => -0.5 * kappa_wheel,
    };
    for j in 0..grid.n_strips() {
        let y = grid.strip(j).y;
        grid.set_wx_extra(j, curved_extra(omega_lateral, c * y * y, speed));
    }
}

/// The longitudinal rigid slip on strip y (relative to the initial contact point) for the
/// creepages ξ, φ and the surface offset Δz(y) of the reading: plane (`dz` ignored) or curved.
#[inline]
pub fn longitudinal(
    kind: RigidSlip,
    xi: f64,
    phi: f64,
    y: f64,
    dz: f64,
    omega_lateral: f64,
    speed: f64,
) -> f64 {
    let plane = xi - y * phi;
    match kind {
        RigidSlip::Plane => plane,
        RigidSlip::Curved | RigidSlip::CurvedWheel => {
            plane + curved_extra(omega_lateral, dz, speed)
        }
    }
}
