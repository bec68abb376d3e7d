//! The SI boundary types shared by the FMU and the native C API (m, N, Pa, rad, s), and their
//! conversion from the core's results (mm, N, MPa, rad, s).
//!
//! These `#[repr(C)]` structs are the C API's state and result structs (`include/wheel_rail_wear.h`);
//! the FMU fills its output variables from the same [`WrwResult`], so both front doors convert
//! the core's numbers in exactly one place.
//!
//! Frames and signs (DESIGN §2): track frame x along the track in the direction of travel, y to
//! the left, z up. Index 0 of every two-element array is the left wheel or rail, 1 the right.
#![deny(unsafe_code)]

use crate::geometry::MAX_PATCHES;
use crate::model::{PatchResult, WheelResult, WheelsetResult};

/// Most contact patches reported per wheel by the C API (the core keeps as many).
pub const WRW_MAX_PATCHES: usize = 4;
const _: () = assert!(WRW_MAX_PATCHES == MAX_PATCHES);

/// Displacement and velocity of one rail from its nominal place, track frame (zero for a rigid
/// track).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WrwRail {
    /// Lateral displacement (m), positive to the left.
    pub y: f64,
    /// Vertical displacement (m), positive up.
    pub z: f64,
    /// Roll about +x through the rail profile's origin (rad).
    pub roll: f64,
    /// Lateral velocity (m/s).
    pub vy: f64,
    /// Vertical velocity (m/s).
    pub vz: f64,
    /// Roll rate (rad/s).
    pub roll_rate: f64,
}

/// The state of a wheelset on the track: everything one evaluation needs (SI units, track frame).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WrwState {
    /// Forward speed V (m/s); negative for reverse running.
    pub speed: f64,
    /// Lateral shift of the wheelset centre (m), positive toward the left rail.
    pub y: f64,
    /// Vertical position (m), positive up; 0 = both wheels just touch at y = 0, roll = 0.
    pub z: f64,
    /// Roll about x (rad), positive lifts the left wheel.
    pub roll: f64,
    /// Yaw about z (rad).
    pub yaw: f64,
    /// Lateral velocity (m/s).
    pub vy: f64,
    /// Vertical velocity (m/s).
    pub vz: f64,
    /// Roll rate (rad/s).
    pub roll_rate: f64,
    /// Yaw rate relative to the track (rad/s).
    pub yaw_rate: f64,
    /// Angular velocity about the axle (rad/s), positive for forward rolling (V/r0 = pure rolling).
    pub omega: f64,
    /// Track curvature (1/m), positive for a curve to the left.
    pub curvature: f64,
    /// Coefficient of friction.
    pub friction: f64,
    /// Vertical wheel loads (N), left and right, for the prescribed-load modes.
    pub load: [f64; 2],
    /// Rail displacements and velocities, left and right.
    pub rail: [WrwRail; 2],
}

/// One contact patch (SI). Forces are those of the rail on the wheel.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WrwPatch {
    /// Normal force (N).
    pub normal: f64,
    /// Longitudinal creep force (N), contact frame (along the track).
    pub t_long: f64,
    /// Lateral creep force (N), contact frame (in the contact plane, toward the wheel's field side).
    pub t_lat: f64,
    /// Spin moment about the contact normal (N·m).
    pub m_spin: f64,
    /// Longitudinal creepage ξ (—).
    pub creep_long: f64,
    /// Lateral creepage η (—).
    pub creep_lat: f64,
    /// Spin creepage φ (1/m).
    pub creep_spin: f64,
    /// Contact angle δ (rad), positive when the normal force on the wheel points toward the track
    /// centre.
    pub contact_angle: f64,
    /// Rolling radius (m).
    pub rolling_radius: f64,
    /// Contact point on the wheel profile, lateral profile coordinate y_p (m, toward the field side).
    pub y_wheel: f64,
    /// Contact point on the rail profile, lateral profile coordinate (m, uncanted rail frame).
    pub y_rail: f64,
    /// Contact point on the rail in the track frame (m): longitudinal lead, lateral, vertical.
    pub pos_track: [f64; 3],
    /// Force of the rail on the wheelset at this patch, track frame (N).
    pub force: [f64; 3],
    /// Contact area (m²).
    pub area: f64,
    /// Maximum contact pressure (Pa).
    pub pmax: f64,
    /// Semi-axis along the rolling direction (m), of the (equivalent) ellipse.
    pub semi_axis_a: f64,
    /// Semi-axis across (m).
    pub semi_axis_b: f64,
    /// Normal approach (interpenetration) of the bodies at the patch (m).
    pub penetration: f64,
    /// Tγ (N): the integral of |traction| · |slip| over the patch.
    pub t_gamma: f64,
    /// Fraction of the patch area in adhesion (—).
    pub adhesion: f64,
    /// Lateral extent of the patch on the wheel profile: the smallest and largest lateral profile
    /// coordinate y_p (m) its strips cover (on the unworn wheel profile, where the wear grid lies).
    pub y_wheel_range: [f64; 2],
}

/// One wheel (SI): the totals in the track frame and the patches, field side first.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WrwWheel {
    /// Total force of the rail on the wheelset (track frame, N).
    pub force: [f64; 3],
    /// Its moment about the wheelset centre (track frame, N·m).
    pub moment: [f64; 3],
    /// Sum of the patches' normal forces (N).
    pub normal: f64,
    /// Sum of the patch areas (m²).
    pub area: f64,
    /// Largest maximum pressure of the patches (Pa).
    pub pmax: f64,
    /// Sum of the patches' Tγ (N).
    pub t_gamma: f64,
    /// Number of patches in contact (0 = the wheel is lifted).
    pub n_patches: u32,
    /// The patches, field side first; entries from `n_patches` on are zero.
    pub patches: [WrwPatch; WRW_MAX_PATCHES],
}

/// The result of one evaluation (SI).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WrwResult {
    /// Left and right wheel.
    pub wheels: [WrwWheel; 2],
    /// The wheelset's z used (m): the input in penetration mode, solved in the prescribed-load mode.
    pub solved_z: f64,
    /// The roll used (rad).
    pub solved_roll: f64,
    /// The ω used (rad/s): the input, or solved in free rolling.
    pub solved_omega: f64,
    /// Status bits (`WRW_STATUS_*`).
    pub status: u32,
}

/// mm → m.
const M: f64 = 1e-3;

impl WrwPatch {
    /// From the core's patch (internal units).
    pub fn from_core(p: &PatchResult) -> Self {
        WrwPatch {
            normal: p.normal,
            t_long: p.t_long,
            t_lat: p.t_lat,
            m_spin: p.m_spin * M,
            creep_long: p.creep.xi,
            creep_lat: p.creep.eta,
            creep_spin: p.creep.phi / M,
            contact_angle: p.geo.angle,
            rolling_radius: p.geo.rolling_radius * M,
            y_wheel: p.geo.y_wheel * M,
            y_rail: p.geo.y_rail * M,
            pos_track: p.pos_track.map(|v| v * M),
            force: p.force,
            area: p.area * M * M,
            pmax: p.pmax * 1e6,
            semi_axis_a: p.a * M,
            semi_axis_b: p.b * M,
            penetration: p.approach * M,
            t_gamma: p.t_gamma,
            adhesion: p.adhesion,
            y_wheel_range: p.y_wheel_range.map(|v| v * M),
        }
    }
}

impl WrwWheel {
    /// From the core's wheel (internal units).
    pub fn from_core(w: &WheelResult) -> Self {
        let mut out = WrwWheel {
            force: w.force,
            moment: w.moment.map(|v| v * M),
            n_patches: w.n as u32,
            ..WrwWheel::default()
        };
        for (k, p) in w.patches().iter().enumerate() {
            let q = WrwPatch::from_core(p);
            out.normal += q.normal;
            out.area += q.area;
            out.pmax = out.pmax.max(q.pmax);
            out.t_gamma += q.t_gamma;
            out.patches[k] = q;
        }
        out
    }
}

impl WrwResult {
    /// From the core's result; `extra_status` are the boundary's own status bits.
    pub fn from_core(r: &WheelsetResult, extra_status: u32) -> Self {
        WrwResult {
            wheels: [
                WrwWheel::from_core(&r.wheels[0]),
                WrwWheel::from_core(&r.wheels[1]),
            ],
            solved_z: r.pose.z * M,
            solved_roll: r.pose.roll,
            solved_omega: r.omega,
            status: r.status | extra_status,
        }
    }
}
