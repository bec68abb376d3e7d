//! Creepages of a contact patch from the full wheelset kinematics.
//!
//! The relative velocity of the wheel's material point at the contact point P with respect to the
//! rail's material point there, divided by the rolling speed, in the patch frame (x̂ along the
//! track, n̂ the contact normal from the rail into the wheel, ŷ = n̂ × x̂ in the contact plane toward
//! the field side of that wheel — the side frames of [`crate::geometry`]):
//!
//! ```text
//!   v_wheel(P) = v_C + Ω × (P − C)
//!   v_C        = V (1 − κ y_C) x̂ + v_y ŷ + v_z ẑ          (track frame point dragged along the curve)
//!   Ω          = ω â + φ̇ R_z(ψ) x̂ + (ψ̇ + V κ) ẑ           (spin about the axle â, roll rate, yaw rate
//!                                                          and the rotation of the track frame)
//!   v_rail(P)  = v_r,y ŷ + v_r,z ẑ + φ̇_r x̂ × (P − O_r)    (rail vibration; zero for a rigid track)
//!   ξ = (v_wheel − v_rail)·x̂ / V̄,   η = (v_wheel − v_rail)·ŷ_c / V̄,   φ = (Ω − φ̇_r x̂)·n̂ / V̄
//! ```
//!
//! with κ the track curvature (1/mm, positive for a curve to the left), and V̄ the regularised
//! speed: V̄ = |V| for |V| ≥ [`V_REG_MM_S`] and V̄ = V_reg (1 + (V/V_reg)²)/2 below (C¹ continuous,
//! never below V_reg/2), so creepages stay finite at standstill. Dividing by |V| (not V) keeps
//! creepage × V̄ equal to the slip velocity in both running directions; for V < 0 the contact
//! rolls toward −x, which the tangential solver takes from [`PatchKinematics::direction`].
//!
//! For a straight track, no yaw and pure rolling at radius r these give the familiar
//! ξ = (V − ω r)/V, η = v_y/V − ψ (to first order) and φ = −ω sin δ / V (side frame).

use super::Creepages;
use crate::geometry::{PatchGeometry, Pose, RailDisplacement, Side};
use crate::vec3::{cross, dot};

/// Below this speed (mm/s) the creepages are regularised (0.1 m/s).
pub const V_REG_MM_S: f64 = 100.0;

/// Wheelset kinematics (track frame, internal units: mm, mm/s, rad, rad/s, 1/mm).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Kinematics {
    /// Forward speed V along the track (mm/s); negative for reverse running.
    pub speed: f64,
    /// Lateral velocity of the wheelset centre relative to the track (mm/s).
    pub vy: f64,
    /// Vertical velocity (mm/s).
    pub vz: f64,
    /// Roll rate (rad/s).
    pub roll_rate: f64,
    /// Yaw rate relative to the track (rad/s).
    pub yaw_rate: f64,
    /// Angular velocity of the wheelset about its axle (rad/s), positive for forward rolling.
    pub omega: f64,
    /// Track curvature (1/mm), positive for a curve to the left.
    pub curvature: f64,
}

/// Velocity of one rail's cross-section (track frame): lateral, vertical (mm/s), roll rate (rad/s).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RailVelocity {
    /// Lateral (mm/s).
    pub vy: f64,
    /// Vertical (mm/s).
    pub vz: f64,
    /// Roll rate about +x (rad/s).
    pub roll_rate: f64,
}

/// What the tangential solver needs of the kinematics of one patch.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PatchKinematics {
    /// Creepages ξ, η (—), φ (1/mm) in the patch frame.
    pub creep: Creepages,
    /// Rolling direction: +1 for V ≥ 0, −1 for reverse running.
    pub direction: f64,
    /// The regularised speed V̄ (mm/s) the creepages were divided by.
    pub speed: f64,
    /// Approach velocity of the wheel toward the rail along the normal (mm/s, positive closing).
    pub normal_velocity: f64,
    /// Component of the wheel's angular velocity along the patch's lateral axis ŷ_c (rad/s): the
    /// ω·cos δ of the curved rigid slip.
    pub omega_lateral: f64,
}

/// The regularised speed V̄ of the module docs.
#[inline]
pub fn regularised_speed(v: f64) -> f64 {
    let a = v.abs();
    if a >= V_REG_MM_S {
        a
    } else {
        0.5 * V_REG_MM_S * (1.0 + (a / V_REG_MM_S).powi(2))
    }
}

/// Creepages of one patch of the wheel on `side`, from the track-frame kinematics, the pose (for
/// the wheelset centre and axle), the rail's displacement and velocity, and the patch's geometry
/// (in the side frame, as [`crate::geometry::WheelGeometry`] gives it). `h` is the height of the
/// wheelset centre in the side frame (the assembly's H₀ + z).
#[allow(clippy::too_many_arguments)]
pub fn patch_kinematics(
    kin: &Kinematics,
    side: Side,
    pose: &Pose,
    h: f64,
    rail_d: &RailDisplacement,
    rail_origin: [f64; 2],
    rail_v: &RailVelocity,
    patch: &PatchGeometry,
) -> PatchKinematics {
    let s = side.sign();
    // mirrored kinematics (side frame): lateral, roll, yaw and curvature change sign
    let (vy, roll, yaw) = (s * kin.vy, s * pose.roll, s * pose.yaw);
    let (roll_rate, yaw_rate, curv) = (s * kin.roll_rate, s * kin.yaw_rate, s * kin.curvature);
    let v = kin.speed;
    let c = [0.0, s * pose.y, h];
    let (sf, cf) = roll.sin_cos();
    let (sp, cp) = yaw.sin_cos();
    let axle = [-sp * cf, cp * cf, sf];
    let roll_axis = [cp, sp, 0.0];
    let omega = [
        kin.omega * axle[0] + roll_rate * roll_axis[0],
        kin.omega * axle[1] + roll_rate * roll_axis[1],
        kin.omega * axle[2] + yaw_rate + v * curv,
    ];
    // the wheel's material point of the contact pair (on the wheel circle of radius r)
    let p = patch.wheel_pos;
    let rp = [p[0] - c[0], p[1] - c[1], p[2] - c[2]];
    let w = cross(omega, rp);
    let vc = [v * (1.0 - curv * c[1]), vy, kin.vz];
    let vw = [vc[0] + w[0], vc[1] + w[1], vc[2] + w[2]];
    // rail material velocity at P
    let rr = s * rail_v.roll_rate;
    let o = [
        0.0,
        rail_origin[0] + s * rail_d.y,
        rail_origin[1] + rail_d.z,
    ];
    let wr = cross([rr, 0.0, 0.0], [p[0] - o[0], p[1] - o[1], p[2] - o[2]]);
    let vr = [wr[0], s * rail_v.vy + wr[1], rail_v.vz + wr[2]];
    let vrel = [vw[0] - vr[0], vw[1] - vr[1], vw[2] - vr[2]];
    let n = patch.normal;
    let ex = [1.0, 0.0, 0.0];
    let ey = cross(n, ex);
    let vbar = regularised_speed(v);
    let orel = [omega[0] - rr, omega[1], omega[2]];
    PatchKinematics {
        creep: Creepages {
            xi: dot(vrel, ex) / vbar,
            eta: dot(vrel, ey) / vbar,
            phi: dot(orel, n) / vbar,
        },
        direction: if v >= 0.0 { 1.0 } else { -1.0 },
        speed: vbar,
        normal_velocity: -dot(vrel, n),
        omega_lateral: kin.omega * dot(axle, ey),
    }
}
