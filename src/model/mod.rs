//! The pipeline: one call from wheelset kinematics to the contact forces of both wheels.
//!
//! ```text
//!   pose, rails ──► geometry (contact points, gaps, curvatures)        crate::geometry
//!                └► normal contact per patch (Hertz, KP or RNHM)        crate::normal
//!                └► creepages from the kinematics                       crate::tangential::creepage
//!                └► rigid slip (plane or curved) per strip              crate::tangential::rigid_slip
//!                └► FASTSIM on the patch grid                           crate::tangential::fastsim
//!                └► forces and moments on the wheelset (track frame)
//! ```
//!
//! # Contact models ([`ContactModel`])
//! * `Hertz` — one ellipse per contact point (local minimum of the gap) from its curvatures.
//! * `KP` — Kik–Piotrowski ([`crate::normal::kp`]): each contact point's lateral scan of the
//!   undeformed distance ([`crate::geometry::scan`]), the virtual-penetration run around it as a
//!   non-elliptic patch (ε = [`Settings::kp_epsilon`]), p₀ from compatibility. Contact points whose
//!   runs overlap (in wheel profile coordinate) form one patch, that of the deepest: one patch per
//!   run. The creep coefficients come from KP's own ellipse (half-length at the initial contact
//!   point × half-width), the force acts along the normal at the initial contact point.
//! * `RNHM` (default) — KP with the improvements of [`crate::normal::rnhm`], each switchable in
//!   [`Settings::rnhm`]: the force along the pressure-weighted normal at the pressure centre, the
//!   geometry-dependent reduction factor, the equivalent ellipse; and the curved rigid slip
//!   ([`RigidSlip::Curved`], which is the default for every model).
//!
//! Each patch's grid (pressure) and FASTSIM solution (traction, slip, rigid slip, adhesion) stay in
//! the model after a solve: [`WheelsetModel::patch_distribution`]. The creepages and the plane of
//! the rigid slip are those of the initial contact point in every model.
//!
//! # Normal modes ([`LoadMode`])
//! * `Penetration` — the pose fixes everything: each contact point whose undeformed normal gap g is
//!   negative carries the force of the approach −g (Hertz's, or the KP/RNHM patch's).
//! * `PerWheel` — the pose's y, roll and yaw are given; each wheel is placed (vertically) where it
//!   just touches its rail and pressed down from there by the approach d that makes its vertical
//!   force equal its load (the Manchester benchmark's set-up); the pose's z does not enter (the
//!   result's z is the mean of the wheels' heights); a patch has the approach d·cos δ − g.
//! * `RigidWheelset` — the rigid wheelset's z and roll are solved so that each wheel carries its
//!   load (quasi-static; the pose's z and roll are the starting guess).
//!
//! A patch's approach δ is the candidate's normal approach d·cos δ₀ − g (rigid translation along
//! the fixed normal of its initial contact point).
//!
//! The vertical force of a wheel counts the vertical parts of the creep forces too (DESIGN §8):
//! F_z = Σ (N cos δ + T_lat sin δ); the load solve iterates on them (they follow from the normal
//! solution through FASTSIM).
//!
//! # ω ([`OmegaMode`])
//! `Input` takes ω from the kinematics. `FreeRolling` solves ω so that the creep forces of both
//! wheels give no torque about the axle (a bracket grown from the start value, closed by Illinois
//! false position): that removes the creepage common to both wheels and leaves their difference
//! ±Δr/(2r̄). With ω = V/r₀ as input both wheels carry the common creepage (r̄ − r₀)/r₀ — for a
//! centred LMA on CHN60, r = 429.80 mm and 4.6e-4 — which can dominate straight-track tread wear:
//! give the dynamics tool's own ω, or use free rolling.
//!
//! # Output frames
//! Per patch, forces are in its contact frame (x along the track, y in the contact plane toward
//! that wheel's field side, n from the rail into the wheel), those **of the rail on the wheel**.
//! For RNHM that frame is the patch-averaged one (`normal_dir`, the angle `angle`): FASTSIM
//! solves in the tangent plane at the initial contact point O and its T_lat is resolved along the
//! patch frame's lateral axis, a rotation about x by `angle − geo.angle` (≤ 0.03 rad on LMA/CHN60);
//! the normal force acts at the pressure centre (`centre`), the creep forces and the spin moment
//! at O. `pos_track` is O.
//! Per wheel, the total force and the moment about the wheelset centre are in the track frame.
//! Left and right are exact mirror images (see [`crate::geometry`]).
//!
//! Units: mm, N, MPa, rad, s inside; the FMU and the C API convert at their boundary.

mod forces;
mod load;
mod normal;
mod pose;
mod result;
mod settings;
mod solve;
mod tangential;
mod wear;

pub use normal::ContactModel;
pub use result::{
    MIN_PATCH_LOAD, MIN_WHEEL_LOAD, PatchResult, STATUS_CLAMPED, STATUS_CONFORMAL, STATUS_FLAT_GAP,
    STATUS_NOT_CONVERGED, STATUS_PATCH_TRUNCATED, STATUS_PROFILE_END, STATUS_TWO_POINT,
    STATUS_WEAR_OFF_GRID, WheelResult, WheelsetResult,
};
pub use settings::{Inputs, LoadMode, OmegaMode, Settings, SolveTolerances, WearGridSpec};
pub(crate) use solve::{load_pose_shift, pose_step};

use crate::geometry::scan::LateralScan;
use crate::geometry::{Assembly, MAX_PATCHES, Pose, RailDisplacement, WheelGeometry};
use crate::normal::HertzShape;
use crate::normal::kp::KpPatch;
pub use crate::normal::rnhm::RnhmOptions;
use crate::tangential::TangentialResult;
use crate::tangential::fastsim::PatchGrid;
pub use crate::tangential::rigid_slip::RigidSlip;
use crate::wear::ProfileWearGrid;

/// The non-Hertzian solution of one candidate (slot) of a wheel.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct NhPatch {
    kp: KpPatch,
    angle: f64,
    centre_s: f64,
    centre_x: f64,
    ok: bool,
}

/// A wheelset model: the assembly, the settings and every buffer a step needs.
#[derive(Debug, Clone)]
pub struct WheelsetModel {
    asm: Assembly,
    settings: Settings,
    geo: [WheelGeometry; 2],
    /// Per wheel and candidate slot: the patch grid (normal pressure) and FASTSIM's solution.
    grids: [[PatchGrid; MAX_PATCHES]; 2],
    fs: [[TangentialResult; MAX_PATCHES]; 2],
    /// Per wheel and slot: FASTSIM's solution where the strip model blends it in.
    fs_blend: [[TangentialResult; MAX_PATCHES]; 2],
    /// Per wheel and candidate slot: the lateral scan of the undeformed distance (KP/RNHM).
    scans: [[LateralScan; MAX_PATCHES]; 2],
    scan_ready: [[bool; MAX_PATCHES]; 2],
    /// Per wheel and slot: the scan holds the samples of the previous geometry of this solve,
    /// barely moved from the current one ([`LateralScan::reset_near`]).
    scan_near: [[bool; MAX_PATCHES]; 2],
    nh: [[NhPatch; MAX_PATCHES]; 2],
    /// The last non-Hertzian evaluation of each wheel on the current geometry: (d, force,
    /// derivative). A load solve's last evaluation is at the approach the normal solve then needs.
    nh_last: [Option<(f64, f64, f64)>; 2],
    /// The load roots' derivative gains within the current solve ([`Inputs::root_gain`]).
    root_gain: [f64; 2],
    /// The rigid wheelset's pose Newton (KP/RNHM) within the current solve: each wheel's
    /// correction (mm) of its geometric effective arm, measured from the approach a roll step
    /// left ([`Self::rigid_newton_step`]), whether it was initialised from [`Inputs::arms`], and
    /// the roll of the last pose step taken without a change of the loads (its measurement).
    arm_corr: [f64; 2],
    arm_corr_init: bool,
    last_roll_step: Option<f64>,
    /// The pose and rails of the current geometry when [`Self::geometry_at`] made it (a call with
    /// the same ones keeps it, its scans and `nh_last`).
    geo_key: (Pose, [RailDisplacement; 2]),
    /// Whether `geo_key` describes the current geometry.
    geo_valid: bool,
    /// Slot (candidate index) of each result patch.
    slots: [[usize; MAX_PATCHES]; 2],
    /// The wheel loads of the current solve (0 in penetration mode), for the scans' sample step.
    est_load: [f64; 2],
    /// Per wheel, the height (mm) of its geometry above the pose's: in the per-wheel load mode
    /// each wheel is placed where it just touches its rail, whatever the pose's z (0 otherwise).
    wheel_z: [f64; 2],
    result: WheelsetResult,
    shapes: [[Option<HertzShape>; MAX_PATCHES]; 2],
    /// Per wheel: the wear grid along its profile, the depth per revolution of the last solve on
    /// it, and a per-strip scratch buffer.
    wear_grid: [ProfileWearGrid; 2],
    wear_rev: [Vec<f64>; 2],
    wear_strip: Vec<f64>,
    trace_slip: [Vec<f64>; 2],
    /// Per strip of the patch being mapped: (arc position on the wheel, lateral y, wx_extra,
    /// width on the wheel, depth per revolution).
    trace_pts: Vec<[f64; 5]>,
}

impl WheelsetModel {
    /// A model over an assembly, with buffers sized for the settings' grid.
    pub fn new(asm: Assembly, settings: Settings) -> Self {
        let cap = settings.strips * settings.elements;
        let spec = settings.wear_grid;
        let wear_grid = std::array::from_fn(|i| {
            let wheel = asm.sides[i].wheel.clone();
            ProfileWearGrid::new(wheel, spec.y_from, spec.y_to, spec.n, asm.wheelset.r0)
        });
        let wn = spec.n.max(2);
        let grid = || PatchGrid::with_capacity(settings.strips, cap);
        let res = || TangentialResult::with_capacity(settings.strips, cap);
        WheelsetModel {
            asm,
            settings,
            geo: [WheelGeometry::new(), WheelGeometry::new()],
            grids: std::array::from_fn(|_| std::array::from_fn(|_| grid())),
            fs: std::array::from_fn(|_| std::array::from_fn(|_| res())),
            fs_blend: std::array::from_fn(|_| std::array::from_fn(|_| res())),
            scans: std::array::from_fn(|_| std::array::from_fn(|_| LateralScan::new())),
            scan_ready: [[false; MAX_PATCHES]; 2],
            scan_near: [[false; MAX_PATCHES]; 2],
            nh: [[NhPatch::default(); MAX_PATCHES]; 2],
            nh_last: [None; 2],
            root_gain: [1.0; 2],
            arm_corr: [0.0; 2],
            arm_corr_init: false,
            last_roll_step: None,
            geo_key: (Pose::default(), [RailDisplacement::default(); 2]),
            geo_valid: false,
            slots: [[0; MAX_PATCHES]; 2],
            est_load: [0.0; 2],
            wheel_z: [0.0; 2],
            result: WheelsetResult::default(),
            shapes: [[None; MAX_PATCHES]; 2],
            wear_grid,
            wear_rev: [vec![0.0; wn], vec![0.0; wn]],
            trace_slip: [vec![0.0; wn], vec![0.0; wn]],
            trace_pts: Vec::with_capacity(settings.strips),
            wear_strip: vec![0.0; settings.strips],
        }
    }

    /// The assembly.
    pub fn assembly(&self) -> &Assembly {
        &self.asm
    }

    /// Change the load solves' tolerances (the reference solutions of the tests use
    /// [`SolveTolerances::TIGHT`]).
    pub fn set_solve_tolerances(&mut self, t: SolveTolerances) {
        self.settings.solve = t;
    }

    /// The settings.
    pub fn settings(&self) -> &Settings {
        &self.settings
    }

    /// The last result.
    pub fn result(&self) -> &WheelsetResult {
        &self.result
    }

    /// The last geometry of both wheels.
    pub fn geometry(&self) -> &[WheelGeometry; 2] {
        &self.geo
    }

    /// The distributions of patch `n` (index into `result().wheels[side].patches()`) of wheel
    /// `side` (0 left, 1 right) after the last solve: its grid (strips, normal pressure in MPa, the
    /// curved rigid slip's per-strip `wx_extra`) and FASTSIM's solution on it (per element
    /// traction, slip, rigid slip, adhesion). Coordinates are those of the patch frame with origin
    /// at the initial contact point (x along the track, y lateral toward the field side).
    pub fn patch_distribution(
        &self,
        side: usize,
        n: usize,
    ) -> Option<(&PatchGrid, &TangentialResult)> {
        let w = self.result.wheels.get(side)?;
        if n >= w.n {
            return None;
        }
        let k = self.slots[side][n];
        Some((&self.grids[side][k], &self.fs[side][k]))
    }

    /// FASTSIM's own solution of patch `n` of wheel `side` where the strip model blended it in
    /// (its `blend` > 0), else `None`: what [`crate::wear::strip_depth_per_revolution`] needs
    /// beside [`Self::patch_distribution`].
    pub fn patch_blend(&self, side: usize, n: usize) -> Option<&TangentialResult> {
        let w = self.result.wheels.get(side)?;
        if n >= w.n {
            return None;
        }
        let k = self.slots[side][n];
        (self.fs[side][k].blend > 0.0 && !self.fs[side][k].strips.is_empty())
            .then_some(&self.fs_blend[side][k])
    }

    /// The lateral scan (undeformed distance, contact trace, mean surface) of patch `n` of wheel
    /// `side` after the last solve (KP/RNHM only).
    pub fn patch_scan(&self, side: usize, n: usize) -> Option<&LateralScan> {
        let w = self.result.wheels.get(side)?;
        if n >= w.n || !self.settings.normal_model().lateral_scan {
            return None;
        }
        Some(&self.scans[side][self.slots[side][n]])
    }

    /// Capacities and buffer addresses of every per-step buffer (for allocation checks).
    pub fn buffer_fingerprint(&self) -> Vec<usize> {
        let mut v = Vec::new();
        for i in 0..2 {
            for k in 0..MAX_PATCHES {
                let (a, b) = self.grids[i][k].capacities();
                let (e, st) = self.fs[i][k].capacities();
                v.extend([a, b, e, st]);
                v.push(self.grids[i][k].pressure().as_ptr() as usize);
                v.push(self.fs[i][k].elements.as_ptr() as usize);
                let (c, a) = self.scans[i][k].buffer_id();
                v.extend([c, a]);
            }
        }
        v
    }
}
