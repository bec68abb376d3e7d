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

use crate::geometry::scan::LateralScan;
use crate::geometry::{
    Assembly, MAX_PATCHES, PatchGeometry, Pose, RailDisplacement, Side, WheelGeometry,
};
use crate::normal::kp::{self, EPS_KP, KpPatch};
pub use crate::normal::rnhm::RnhmOptions;
use crate::normal::rnhm::{self, EPS_PRELIM};
use crate::normal::{Elastic, HertzShape};
use crate::profile::Profile;
use crate::tangential::creepage::{
    Kinematics, PatchKinematics, RailVelocity, patch_kinematics, regularised_speed,
};
use crate::tangential::fastsim::{
    DEFAULT_ELEMENTS, DEFAULT_STRIPS, PatchGrid, RollingDirection, TractionBound,
};
use crate::tangential::rigid_slip;
pub use crate::tangential::rigid_slip::RigidSlip;
use crate::tangential::{Creepages, PatchElastic, TangentialModel, TangentialResult};
use crate::vec3::{cross, dot};
use crate::wear::{ProfileWearGrid, WearSettings, strip_depth_per_revolution};

/// Status bit: an input was clamped to its valid range (set by the FMU layer).
pub const STATUS_CLAMPED: u32 = 1;
/// Status bit: a wheel has two (or more) patches in contact.
pub const STATUS_TWO_POINT: u32 = 2;
/// Status bit: an iterative solve (load, roll, ω) did not converge; the last iterate is returned.
pub const STATUS_NOT_CONVERGED: u32 = 4;
/// Status bit: a Hertz patch had a non-positive lateral curvature (conformal contact) and was
/// computed with the floored curvature B = A/50.
pub const STATUS_CONFORMAL: u32 = 8;
/// Status bit: a wheel's closest point lies at the end of a profile (beyond the flange tip or the
/// rail's edge): the contact there is not resolved.
pub const STATUS_PROFILE_END: u32 = 16;

/// Status bit: a non-Hertzian patch reached the sample limit of its lateral scan
/// ([`crate::geometry::scan::SCAN_SIDE`]): it is cut there.
pub const STATUS_PATCH_TRUNCATED: u32 = 32;
/// Status bit: wear fell outside the wear grid (contact beyond it, e.g. on the flange back or a
/// narrowed grid) and was not accumulated.
pub const STATUS_WEAR_OFF_GRID: u32 = 64;
/// The smallest normal force (N) a patch carries: below it the patch is no contact (a patch of
/// 1 mN on a wheel is a few µm across; the vanishing patches of a load of 1e-40 N or of a contact
/// being born had nanometre semi-axes and pressures of 1e11 Pa).
pub const MIN_PATCH_LOAD: f64 = 1e-3;

/// The smallest prescribed wheel load (N) the load modes press a wheel down for: below it the wheel
/// is lifted (no contact, not an error). Ten times [`MIN_PATCH_LOAD`], so that a wheel pressed down
/// for it always keeps its patch.
pub const MIN_WHEEL_LOAD: f64 = 1e-2;

/// Status bit (Hertz): a contact point lies in a flat stretch of the gap — 0.5 or 1 mm beside it
/// the gap rises by less than a quarter of what its curvature predicts, or falls again (a second
/// well: [`flat_gap`]) — where the single point of the Hertz
/// model, and with it its forces, can jump between two nearly equal minima with a change of the
/// pose too small to see (at the LMA's flange root on CHN60: 0.57 mm and 6 % of the lateral force
/// within 1 nm). KP and RNHM, whose patch covers the whole stretch, stay continuous there.
pub const STATUS_FLAT_GAP: u32 = 128;

/// The normal contact model (see the module docs).
#[allow(clippy::upper_case_acronyms)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ContactModel {
    /// Hertz ellipse per contact point (exact elliptic integrals).
    Hertz,
    /// Kik–Piotrowski virtual penetration (non-elliptic patches).
    KP,
    /// RNHM: KP with the four improvements of Sun et al. (2023).
    #[default]
    RNHM,
}

/// What a normal contact model does at each step of the pipeline: the one place that says it per
/// model ([`ContactModel::normal_model`]). A new model is one more arm there; the struct literal
/// makes it name every property.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct NormalModel {
    /// The patches come from each contact point's lateral scan of the undeformed distance and
    /// KP's virtual penetration (non-elliptic, on the patch grid), not from Hertz's ellipse at the
    /// point: the load roots on N(d) by the scan, the pose Newton's arm correction, the
    /// truncated-patch status, the strips' wheel points for wear and the curved rigid slip from
    /// the scan follow from it.
    pub lateral_scan: bool,
    /// RNHM's geometry-dependent reduction factor ε and force factor
    /// ([`rnhm::reduction_and_force_factor`]) instead of the fixed [`Settings::kp_epsilon`].
    pub reduction_factor: bool,
    /// The creep coefficients from RNHM's equivalent ellipse ([`rnhm::equivalent_ellipse`])
    /// instead of KP's own ellipse.
    pub equivalent_ellipse: bool,
    /// The patch has its own frame: the force along the pressure-weighted normal at the pressure
    /// centre, the lateral creepage and spin along that normal. Without it a flat gap's initial
    /// contact point, jumping between two nearly equal minima, makes the lateral force jump
    /// (docs/models.md).
    pub patch_frame: bool,
}

impl ContactModel {
    /// The normal model's properties under RNHM's switches `rnhm` (which only RNHM reads).
    pub(crate) const fn normal_model(self, rnhm: &RnhmOptions) -> NormalModel {
        match self {
            ContactModel::Hertz => NormalModel {
                lateral_scan: false,
                reduction_factor: false,
                equivalent_ellipse: false,
                patch_frame: false,
            },
            ContactModel::KP => NormalModel {
                lateral_scan: true,
                reduction_factor: false,
                equivalent_ellipse: false,
                patch_frame: true,
            },
            ContactModel::RNHM => NormalModel {
                lateral_scan: true,
                reduction_factor: rnhm.hertz_reduction,
                equivalent_ellipse: rnhm.equivalent_ellipse,
                patch_frame: rnhm.patch_angle,
            },
        }
    }
}

/// Normal-contact mode: see the module docs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LoadMode {
    /// Forces from the pose.
    #[default]
    Penetration,
    /// Pose and roll given; each wheel's approach solved for its load.
    PerWheel,
    /// The rigid wheelset's z and roll solved for both loads.
    RigidWheelset,
}

/// Where ω comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum OmegaMode {
    /// From the kinematics input.
    #[default]
    Input,
    /// Solved for zero creep torque about the axle.
    FreeRolling,
}

/// Model settings (internal units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// Normal contact model.
    pub model: ContactModel,
    /// Rigid slip.
    pub rigid_slip: RigidSlip,
    /// Elastic constants of wheel and rail (E in MPa).
    pub elastic: Elastic,
    /// Factor on Kalker's creep coefficients (1 = none).
    pub creep_reduction: f64,
    /// The tangential model (strip theory by default, or FASTSIM).
    pub tangential: TangentialModel,
    /// FASTSIM strips per patch.
    pub strips: usize,
    /// FASTSIM elements per strip.
    pub elements: usize,
    /// Traction bound of the Hertz patch in FASTSIM.
    pub bound: TractionBound,
    /// KP's constant virtual-penetration reduction factor (also RNHM's when its
    /// `hertz_reduction` is off).
    pub kp_epsilon: f64,
    /// Which RNHM improvements are on (model `RNHM` only).
    pub rnhm: RnhmOptions,
    /// The wear model (law, distance reading, slip, density, hardness).
    pub wear: WearSettings,
    /// The fixed wear grid along each wheel profile.
    pub wear_grid: WearGridSpec,
    /// Compute the wear (depth per revolution) in every solve; off saves ≈ 10 % of a dynamics
    /// step when nothing reads it (the rigid-slip trace is kept either way).
    pub wear_enabled: bool,
    /// Keep the per-element tangential states of every patch ([`WheelsetModel::patch_distribution`]);
    /// the strip model's forces, frictional work and wear do not need them (off saves ≈ 9 % of an
    /// RNHM step; the FMU and the C API, which do not expose them, turn it off).
    pub element_states: bool,
    /// The tolerances of the quasi-static load solves.
    pub solve: SolveTolerances,
}

/// The tolerances of the quasi-static solves of the load modes.
///
/// * `load` — relative, on each wheel's vertical force against its load and on the change of the
///   creep forces' vertical parts between the fixed-point passes (default 1e-6: 0.07 N of
///   73.5 kN).
/// * `pose_mm` — the rigid wheelset's pose is accepted when neither wheel needs to move by more
///   than this (mm) to carry its load; the remaining approach is applied to the normal solve, so
///   the loads are met to `load` whatever `pose_mm`, and the contact geometry is that of a pose
///   within `pose_mm` of the equilibrium (default 1e-5 mm: over 6000 steps of the vehicle run the
///   forces then differ from those of the tight solution, [`SolveTolerances::TIGHT`], by at most
///   0.03 N in Fx and Fy and 0.15 N in Fz; with 1e-3 mm Fx would differ by 0.9 N — the rolling
///   radius follows the contact point, which follows the roll).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolveTolerances {
    /// Relative tolerance on the loads.
    pub load: f64,
    /// Tolerance on the pose (mm of each wheel's vertical displacement).
    pub pose_mm: f64,
}

impl SolveTolerances {
    /// The defaults (see the type's docs): [`Self::from_load`]`(1e-6)`.
    pub const DEFAULT: SolveTolerances = SolveTolerances::from_load(1e-6);
    /// The tight tolerances of the reference solutions: [`Self::from_load`]`(1e-9)`.
    pub const TIGHT: SolveTolerances = SolveTolerances::from_load(1e-9);

    /// The load tolerance `load` and the pose tolerance that goes with it, 10 mm × `load` (the
    /// FMU's `loadTolerance`).
    pub const fn from_load(load: f64) -> SolveTolerances {
        SolveTolerances {
            load,
            pose_mm: 10.0 * load,
        }
    }
}

impl Default for SolveTolerances {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// Where the fixed wear grid lies on the wheel profile: `n` points uniform in arc length between
/// the profile points at lateral coordinates `y_from` and `y_to` (mm, profile frame).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WearGridSpec {
    /// Flange-side end (mm).
    pub y_from: f64,
    /// Field-side end (mm).
    pub y_to: f64,
    /// Number of points.
    pub n: usize,
}

impl Default for WearGridSpec {
    /// From the flange back (−60 mm, past the flange top of LMA and S1002) to 50 mm on the field
    /// side of the tread, 201 points (≈ 0.7 mm apart along an LMA profile).
    fn default() -> Self {
        WearGridSpec {
            y_from: -60.0,
            y_to: 50.0,
            n: 201,
        }
    }
}

impl Settings {
    /// The properties of the normal model these settings select.
    #[inline]
    pub(crate) const fn normal_model(&self) -> NormalModel {
        self.model.normal_model(&self.rnhm)
    }
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            model: ContactModel::RNHM,
            rigid_slip: RigidSlip::Curved,
            elastic: Elastic::STEEL,
            creep_reduction: 1.0,
            tangential: TangentialModel::Strip,
            strips: DEFAULT_STRIPS,
            elements: DEFAULT_ELEMENTS,
            bound: TractionBound::Elliptic,
            kp_epsilon: EPS_KP,
            rnhm: RnhmOptions::default(),
            wear: WearSettings::default(),
            wear_grid: WearGridSpec::default(),
            wear_enabled: true,
            element_states: true,
            solve: SolveTolerances::DEFAULT,
        }
    }
}

/// The inputs of one evaluation (track frame, internal units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inputs {
    /// Wheelset pose (in `RigidWheelset` mode, z and roll are the starting guess).
    pub pose: Pose,
    /// Velocities, ω and track curvature.
    pub kin: Kinematics,
    /// Coefficient of friction μ.
    pub friction: f64,
    /// Vertical wheel loads (N), left and right, for the load modes.
    pub loads: [f64; 2],
    /// Rail displacements, left and right.
    pub rails: [RailDisplacement; 2],
    /// Rail velocities, left and right.
    pub rail_velocities: [RailVelocity; 2],
    /// Load modes: the expected vertical parts of the creep forces per wheel (N), the start of
    /// their fixed-point iteration — pass the previous step's [`WheelResult::creep_vertical`] to
    /// warm-start a sequence of solves (0 = none).
    pub creep_vertical: [f64; 2],
    /// Load modes: the gain of each wheel's derivative estimate in its load root (KP/RNHM), the
    /// previous step's [`WheelResult::root_gain`] (1 = none): the warm root's first Newton step
    /// then lands within the tolerance where it would otherwise need a third evaluation.
    pub root_gain: [f64; 2],
    /// Load modes, a warm start from the previous step: its loads (N), each wheel's stiffness
    /// dF_z/dd at its solution (N/mm) and effective arm (mm) ([`WheelResult::stiffness`],
    /// [`WheelResult::arm`]). The rigid wheelset's start pose is moved by the approach the change
    /// of the loads needs, so that the first geometry is the solution's (0 stiffness = none).
    pub prev_loads: [f64; 2],
    /// See `prev_loads`.
    pub stiffness: [f64; 2],
    /// See `prev_loads`.
    pub arms: [f64; 2],
}

impl Default for Inputs {
    fn default() -> Self {
        Inputs {
            pose: Pose::default(),
            kin: Kinematics::default(),
            friction: 0.3,
            loads: [0.0; 2],
            rails: [RailDisplacement::default(); 2],
            rail_velocities: [RailVelocity::default(); 2],
            creep_vertical: [0.0; 2],
            root_gain: [1.0; 2],
            prev_loads: [0.0; 2],
            stiffness: [0.0; 2],
            arms: [0.0; 2],
        }
    }
}

/// The solution at one patch.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PatchResult {
    /// The rigid geometry of the contact point (side frame).
    pub geo: PatchGeometry,
    /// Normal approach of the patch (mm).
    pub approach: f64,
    /// Normal force N (N).
    pub normal: f64,
    /// Longitudinal creep force (N), rail on wheel, contact frame.
    pub t_long: f64,
    /// Lateral creep force (N), contact frame (toward the field side).
    pub t_lat: f64,
    /// Spin moment about the normal (N·mm).
    pub m_spin: f64,
    /// Creepages (ξ, η, φ in 1/mm) the tangential solution used: ξ at the initial contact point O;
    /// for KP and RNHM η and φ along the patch's pressure-weighted normal (continuous where O jumps
    /// in a flat gap), for Hertz at O.
    pub creep: Creepages,
    /// The creepages at the initial contact point O in its own frame (equal to `creep` for Hertz);
    /// the plane part of the longitudinal rigid slip is ξ − (y − y_c) φ of these.
    pub creep_point: Creepages,
    /// Semi-axis along x (mm): the Hertz ellipse, or for KP/RNHM the ellipse the creep
    /// coefficients were taken from.
    pub a: f64,
    /// Semi-axis across (mm).
    pub b: f64,
    /// Contact area (mm²).
    pub area: f64,
    /// Maximum pressure (MPa).
    pub pmax: f64,
    /// Tγ (N): the frictional work per metre rolled (the strip model: the work of the patch's
    /// forces on the rigid slip; FASTSIM: Σ |traction|·|slip|·dA).
    pub t_gamma: f64,
    /// The tangential model's own Σ |traction|·|slip|·dA (N), before any scaling.
    pub t_gamma_local: f64,
    /// The work of the tractions on the true rigid slip, −Σ q·w dA (N).
    pub energy_balance: f64,
    /// FASTSIM's weight in the tangential solution (0: strip theory alone).
    pub fastsim_weight: f64,
    /// Fraction of the area in adhesion.
    pub adhesion: f64,
    /// Force of the rail on the wheelset at this patch, track frame (N).
    pub force: [f64; 3],
    /// Contact point in the track frame (mm): x lead, y, z.
    pub pos_track: [f64; 3],
    /// Contact angle the forces are resolved with (rad): RNHM with its patch angle on, the angle of
    /// the pressure-weighted normal over the patch; otherwise `geo.angle`.
    pub angle: f64,
    /// Unit normal the normal force acts along (side frame): (0, −sin angle, cos angle).
    pub normal_dir: [f64; 3],
    /// Point of application of the patch's force (side frame, mm): RNHM with its patch angle on,
    /// the pressure centre in the tangent plane; otherwise `geo.pos`.
    pub centre: [f64; 3],
    /// The virtual-penetration reduction factor of a KP/RNHM patch (0 for Hertz).
    pub eps: f64,
    /// Lateral extent of the patch on the wheel profile: smallest and largest y_p (mm) of its
    /// strips (filled by the wear mapping).
    pub y_wheel_range: [f64; 2],
}

/// The solution of one wheel.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelResult {
    /// Patches in contact, field side first.
    pub patches: [PatchResult; MAX_PATCHES],
    /// Number of patches in contact.
    pub n: usize,
    /// Total force of the rail on the wheelset (track frame, N).
    pub force: [f64; 3],
    /// Its moment about the wheelset centre (track frame, N·mm).
    pub moment: [f64; 3],
    /// Vertical approach the load modes applied to this wheel (mm).
    pub approach: f64,
    /// Vertical part of the patches' creep forces, Σ T_lat sin δ (N): what the load modes
    /// subtracted from the load for the normal solve.
    pub creep_vertical: f64,
    /// The gain of the load root's derivative estimate measured in this solve ([`Inputs::root_gain`]).
    pub root_gain: f64,
    /// Load modes: dF_z/dd at the solution (N/mm of vertical approach; 0 when not known).
    pub stiffness: f64,
    /// Load modes: the wheel's effective arm (mm) at the solution.
    pub arm: f64,
}

impl WheelResult {
    /// The patches in contact.
    pub fn patches(&self) -> &[PatchResult] {
        &self.patches[..self.n]
    }
    /// Sum of the patches' normal forces (N).
    pub fn normal_sum(&self) -> f64 {
        self.patches().iter().map(|p| p.normal).sum()
    }
}

/// The solution for the wheelset.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelsetResult {
    /// Left and right wheel.
    pub wheels: [WheelResult; 2],
    /// The pose used (solved z and roll in `RigidWheelset` mode; in `PerWheel` mode z is the mean
    /// of the two wheels' heights at their loads, each wheel placed where it touches its rail and
    /// pressed down from there, whatever the input z).
    pub pose: Pose,
    /// The ω used (rad/s).
    pub omega: f64,
    /// Status bits (`STATUS_*`).
    pub status: u32,
}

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

/// The lateral scans sample at once the region h̃ < SCAN_AHEAD × the expected approach.
const SCAN_AHEAD: f64 = 0.7;

/// Iteration limits and tolerances of the solves.
const RIGID_NEWTON_ITERATIONS: usize = 25; // before the bracketed roll search takes over
const MAX_OUTER: usize = 30;
/// Passes of the load solve that take one Newton step of the rigid wheelset's pose each; past them
/// (a pose Newton does not settle, e.g. where a contact point jumps) each pass solves the pose
/// fully, with the bracketed fallback.
const INTERLEAVED_PASSES: usize = 12;
/// A pose whose wheels moved by less than this (mm: |Δz| + [`NEAR_ARM`]·|Δroll|) from the last
/// geometry's, at the same lateral position, yaw and rails, where a contact point lies within
/// [`NEAR_POINT_MM`] of where it was, samples the scan of that point from the last one's samples
/// ([`LateralScan::reset_near`]: the same roots from closer starts).
const NEAR_POSE_MM: f64 = 1e-3;
/// See [`NEAR_POSE_MM`] (mm of wheel profile coordinate).
const NEAR_POINT_MM: f64 = 0.1;
/// A lever (mm) longer than a wheel's lateral distance from the wheelset centre.
const NEAR_ARM: f64 = 1000.0;
/// The largest correction of a wheel's effective arm the pose Newton measures or carries over,
/// relative to the arm ([`WheelsetModel::rigid_newton_step`]).
const ARM_CORRECTION: f64 = 0.02;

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

    /// Solve one state.
    pub fn solve(
        &mut self,
        inp: &Inputs,
        mode: LoadMode,
        omega_mode: OmegaMode,
    ) -> &WheelsetResult {
        // a load below what a patch can carry is no load: the wheel is lifted
        let inp = &Inputs {
            loads: inp
                .loads
                .map(|l| if l >= MIN_WHEEL_LOAD { l } else { l.min(0.0) }),
            ..*inp
        };
        // the caches of the geometry and of the normal evaluations live within one solve (a solve
        // is a function of its inputs alone: a restored FMU state continues bit for bit)
        self.geo_valid = false;
        self.root_gain = inp
            .root_gain
            .map(|g| if g.is_finite() && g > 0.0 { g } else { 1.0 });
        self.arm_corr = [0.0; 2];
        self.arm_corr_init = false;
        self.last_roll_step = None;
        let mut status = 0u32;
        let mut pose = inp.pose;
        if mode == LoadMode::RigidWheelset {
            // warm: move the start pose by the approaches the change of the loads needs
            let k = inp.stiffness;
            let (al, ar) = (inp.arms[0], inp.arms[1]);
            if k.iter().all(|&k| k.is_finite() && k > 0.0)
                && (al + ar).is_finite()
                && (al + ar).abs() >= 100.0
            {
                let d = [
                    (inp.loads[0] - inp.prev_loads[0]) / k[0],
                    (inp.loads[1] - inp.prev_loads[1]) / k[1],
                ];
                if d.iter().all(|v| v.is_finite() && v.abs() < 0.1) {
                    let dphi = (d[1] - d[0]) / (al + ar);
                    pose.z += -d[0] - dphi * al;
                    pose.roll += dphi;
                }
            }
        }
        let mut omega = inp.kin.omega;
        if omega_mode == OmegaMode::FreeRolling
            && !(omega.is_finite() && omega * inp.kin.speed > 0.0)
        {
            omega = inp.kin.speed / self.asm.wheelset.r0;
        }
        // creep-force vertical parts, per wheel, fed back into the load solve
        let mut creep_vertical = if inp.creep_vertical.iter().all(|v| v.is_finite()) {
            inp.creep_vertical
        } else {
            [0.0; 2]
        };
        let mut approach = [0.0f64; 2];
        let mut prev_fixed: [Option<(f64, f64)>; 2] = [None; 2];
        // whether this pass's pose was accepted, and the arms of its Newton step
        let mut pose_accepted = true;
        let mut newton_arms: Option<[f64; 2]> = None;
        // whether the pass's approaches are roots (the normal solution there is the last
        // evaluation); a KP/RNHM pose step is taken from estimates
        let mut solved = true;
        self.est_load = match mode {
            LoadMode::Penetration => [0.0; 2],
            _ => [inp.loads[0].max(0.0), inp.loads[1].max(0.0)],
        };
        for outer in 0..MAX_OUTER {
            match mode {
                LoadMode::Penetration => {
                    self.geometry_at(&pose, inp);
                }
                LoadMode::PerWheel => {
                    self.geometry_touching(&pose, inp);
                    for side in Side::BOTH {
                        let i = side.index();
                        match self.wheel_approach(i, inp.loads[i] - creep_vertical[i]) {
                            Some(d) => approach[i] = d,
                            None => status |= STATUS_NOT_CONVERGED,
                        }
                    }
                }
                LoadMode::RigidWheelset => {
                    let loads = [
                        inp.loads[0] - creep_vertical[0],
                        inp.loads[1] - creep_vertical[1],
                    ];
                    // one Newton step of the pose per pass (KP/RNHM: one evaluation per wheel
                    // while the pose moves), the creep forces' vertical parts updated at each
                    // accepted pose (a warm solve needs two passes); where Newton does not settle,
                    // the full solve with its bracketed fallback
                    let step = if outer < INTERLEAVED_PASSES {
                        self.rigid_newton_step(pose, inp, &loads)
                    } else {
                        None
                    };
                    match step {
                        Some((d, accepted, arms, roots)) => {
                            approach = d;
                            pose_accepted = accepted;
                            newton_arms = Some(arms);
                            solved = roots;
                        }
                        None => {
                            let (p, ok, d) = self.rigid_pose(pose, inp, &creep_vertical);
                            pose = p;
                            newton_arms = None;
                            pose_accepted = true;
                            solved = true;
                            if !ok {
                                status |= STATUS_NOT_CONVERGED;
                            }
                            approach = d;
                        }
                    }
                }
            }
            if let (false, Some([al, ar])) = (pose_accepted, newton_arms)
                && outer + 1 < MAX_OUTER
                && mode == LoadMode::RigidWheelset
            {
                // the pose moves on: its normal solution and creep forces are not needed (the
                // creep forces' vertical parts stay; they are updated at an accepted pose)
                let dphi = (approach[1] - approach[0]) / (al + ar);
                pose.z += -approach[0] - dphi * al;
                pose.roll += dphi;
                self.last_roll_step = Some(dphi);
                continue;
            }
            // (the last pass of a solve that does not settle: the normal solution where each wheel
            // was last evaluated)
            let evaluated = if solved {
                approach
            } else {
                [0, 1].map(|i| self.nh_last[i].map_or(approach[i], |(d, _, _)| d))
            };
            self.normal_all(&evaluated);
            if omega_mode == OmegaMode::FreeRolling {
                // on success the patches already hold the solution at the returned ω
                match self.free_rolling_omega(&pose, inp, omega) {
                    Some(w) => omega = w,
                    None => {
                        status |= STATUS_NOT_CONVERGED;
                        self.tangential_all(&pose, inp, omega);
                    }
                }
            } else {
                self.tangential_all(&pose, inp, omega);
            }
            // penetration mode needs no iteration; after a failed load solve, iterating on the
            // creep forces' vertical parts would start from a pose that is not an equilibrium
            if mode == LoadMode::Penetration || status & STATUS_NOT_CONVERGED != 0 {
                break;
            }
            // Vertical parts of the creep forces: a fixed point x = G(x) (the creep forces depend on
            // the loads the normal solve carries). At a flange G' ≈ −0.4, so plain iteration
            // converges slowly: secant steps on r(x) = G(x) − x per wheel after the first one.
            // (While the pose is still moving, G comes from a pose that is not the equilibrium:
            // plain iteration then, and secant steps only between accepted poses.)
            let mut change = 0.0f64;
            let old_creep = creep_vertical;
            for i in 0..2 {
                let g: f64 = self.result.wheels[i]
                    .patches()
                    .iter()
                    .map(|p| p.t_lat * p.angle.sin())
                    .sum();
                let x = creep_vertical[i];
                let r = g - x;
                change = change.max(r.abs() / inp.loads[i].abs().max(1.0));
                let next = match prev_fixed[i] {
                    Some((xp, rp))
                        if pose_accepted && (r - rp).abs() > 1e-300 && (x - xp).abs() > 0.0 =>
                    {
                        x - r * (x - xp) / (r - rp)
                    }
                    _ => g,
                };
                prev_fixed[i] = pose_accepted.then_some((x, r));
                creep_vertical[i] = next;
            }
            if pose_accepted && change < self.settings.solve.load {
                break;
            }
            if let Some([al, ar]) = newton_arms {
                // the next pass's pose: the Newton step to this pass's approaches, corrected for the
                // change of the creep forces' vertical parts (by each wheel's stiffness), so that
                // the next pass's geometry carries the next loads
                let mut d = approach;
                for (i, di) in d.iter_mut().enumerate() {
                    let k = self.nh_last[i].map_or(0.0, |(_, _, df)| df * self.root_gain[i]);
                    if k > 0.0 {
                        *di += (old_creep[i] - creep_vertical[i]) / k;
                    }
                }
                let tol = self.pose_tolerance();
                if d[0].abs() >= tol || d[1].abs() >= tol {
                    let dphi = (d[1] - d[0]) / (al + ar);
                    pose.z += -d[0] - dphi * al;
                    pose.roll += dphi;
                    self.last_roll_step = Some(dphi);
                }
            }
            if outer + 1 == MAX_OUTER {
                status |= STATUS_NOT_CONVERGED;
            }
        }
        for i in 0..2 {
            self.result.wheels[i].approach = approach[i];
            self.result.wheels[i].creep_vertical = creep_vertical[i];
            self.result.wheels[i].root_gain = self.root_gain[i];
            self.result.wheels[i].stiffness =
                self.nh_last[i].map_or(0.0, |(_, _, df)| df * self.root_gain[i]);
            self.result.wheels[i].arm = self.effective_arm(i, &pose, approach[i])
                + if self.settings.normal_model().lateral_scan && mode == LoadMode::RigidWheelset {
                    self.arm_corr[i]
                } else {
                    0.0
                };
            if self.result.wheels[i].n >= 2 {
                status |= STATUS_TWO_POINT;
            }
            if self.geo[i].at_profile_end {
                status |= STATUS_PROFILE_END;
            }
        }
        for i in 0..2 {
            for n in 0..self.result.wheels[i].n {
                let k = self.slots[i][n];
                if self.settings.normal_model().lateral_scan && self.scans[i][k].truncated() {
                    status |= STATUS_PATCH_TRUNCATED;
                }
            }
        }
        self.result.pose = pose;
        self.result.omega = omega;
        self.finish_wheels();
        if mode == LoadMode::PerWheel {
            // each wheel stood at its own height: report their mean at the loads
            self.result.pose.z =
                pose.z + 0.5 * (self.wheel_z[0] - approach[0] + self.wheel_z[1] - approach[1]);
        }
        status |= self.result.status & (STATUS_CONFORMAL | STATUS_FLAT_GAP);
        self.result.status = status;
        self.wear_all(inp);
        if mode == LoadMode::RigidWheelset && status & STATUS_NOT_CONVERGED == 0 {
            // the pose at the loads: the geometry's pose moved by the remaining approaches (each
            // below the pose tolerance), so that a warm start from it does not carry them along
            let (al, ar) = (
                self.effective_arm(0, &pose, approach[0]),
                self.effective_arm(1, &pose, approach[1]),
            );
            if (al + ar).abs() >= 100.0 && (al + ar).is_finite() {
                let dphi = (approach[1] - approach[0]) / (al + ar);
                self.result.pose.z += -approach[0] - dphi * al;
                self.result.pose.roll += dphi;
            }
        }
        &self.result
    }

    /// Put the wear grids on reference profiles (left, right) instead of the assembly's wheels:
    /// after a profile update the model is rebuilt on the worn profiles while the grid stays on the
    /// unworn ones (a strip deposits at the reference's arc position of its wheel point's lateral
    /// coordinate).
    pub fn set_wear_reference(&mut self, reference: [std::sync::Arc<Profile>; 2]) {
        let spec = self.settings.wear_grid;
        let r0 = self.asm.wheelset.r0;
        for (i, w) in reference.into_iter().enumerate() {
            self.wear_grid[i] = ProfileWearGrid::new(w, spec.y_from, spec.y_to, spec.n, r0);
        }
    }

    /// The fixed wear grid along wheel `side`'s profile (0 left, 1 right).
    pub fn wear_grid(&self, side: usize) -> &ProfileWearGrid {
        &self.wear_grid[side]
    }

    /// Wear depth per wheel revolution (mm, normal to the profile) on wheel `side`'s wear grid,
    /// from the last solve (see [`crate::wear`]).
    pub fn wear_per_revolution(&self, side: usize) -> &[f64] {
        &self.wear_rev[side]
    }

    /// Depth per revolution of every patch's strips, mapped onto the wear grids. A strip lies on
    /// the wheel profile where its lateral position in the contact plane says: for a Hertz patch at
    /// arc position s_c + y from the initial contact point (the plane is tangent there), for a
    /// KP/RNHM patch at the wheel point the lateral scan found on that strip.
    fn wear_all(&mut self, inp: &Inputs) {
        let speed = regularised_speed(inp.kin.speed);
        let hertz = !self.settings.normal_model().lateral_scan;
        for i in 0..2 {
            let grid_ref = self.wear_grid[i].reference().clone();
            let rev = &mut self.wear_rev[i];
            let trace = &mut self.trace_slip[i];
            rev.iter_mut().for_each(|d| *d = 0.0);
            trace.iter_mut().for_each(|d| *d = 0.0);
            for n in 0..self.result.wheels[i].n {
                let k = self.slots[i][n];
                let p = &mut self.result.wheels[i].patches[n];
                let (grid, fs) = (&self.grids[i][k], &self.fs[i][k]);
                let ns = grid.n_strips().min(self.wear_strip.len());
                let strips = &mut self.wear_strip[..ns];
                if self.settings.wear_enabled {
                    let blend = (fs.blend > 0.0).then_some(&self.fs_blend[i][k]);
                    strip_depth_per_revolution(grid, fs, blend, speed, &self.settings.wear, strips);
                } else {
                    strips.iter_mut().for_each(|d| *d = 0.0);
                }
                let s_c = grid_ref.s_at(p.geo.y_wheel);
                let scan = &self.scans[i][k];
                let (mut s_lo, mut s_hi) = (f64::INFINITY, f64::NEG_INFINITY);
                let pts = &mut self.trace_pts;
                pts.clear();
                let mut last_edge: Option<(f64, f64)> = None;
                for (st, &d) in grid.strips()[..ns].iter().zip(strips.iter()) {
                    if st.n == 0 {
                        continue;
                    }
                    let (sw, w) = if hertz || !scan.is_valid() {
                        (s_c + st.y, st.dy)
                    } else {
                        // a strip's lower edge is usually its neighbour's upper one
                        let (lo, hi) = (st.y - 0.5 * st.dy, st.y + 0.5 * st.dy);
                        let a = match last_edge {
                            Some((y, s)) if y.to_bits() == lo.to_bits() => s,
                            _ => grid_ref.s_at(scan.y_wheel_at(lo)),
                        };
                        let b = grid_ref.s_at(scan.y_wheel_at(hi));
                        last_edge = Some((hi, b));
                        (0.5 * (a + b), (b - a).abs())
                    };
                    s_lo = s_lo.min(sw - 0.5 * w);
                    s_hi = s_hi.max(sw + 0.5 * w);
                    if pts.len() < pts.capacity() {
                        pts.push([sw, st.y, st.wx_extra, w, d]);
                    }
                }
                // Deposit each strip's depth with a linear variation across it (slopes from its
                // neighbours, minmod-limited and kept ≥ 0 at its edges; its mean stays its depth):
                // the worn profile is then second-order in the strip width, not a staircase.
                for j in 0..pts.len() {
                    let [sw, _, _, w, d] = pts[j];
                    if d.is_nan() || d <= 0.0 {
                        continue;
                    }
                    let diff = |a: usize, b: usize| {
                        let ds = pts[b][0] - pts[a][0];
                        if ds.abs() > 1e-12 {
                            (pts[b][4] - pts[a][4]) / ds
                        } else {
                            0.0
                        }
                    };
                    let left = if j > 0 { Some(diff(j - 1, j)) } else { None };
                    let right = if j + 1 < pts.len() {
                        Some(diff(j, j + 1))
                    } else {
                        None
                    };
                    let slope = match (left, right) {
                        (Some(l), Some(r)) if l * r > 0.0 => {
                            if l.abs() < r.abs() {
                                l
                            } else {
                                r
                            }
                        }
                        (Some(_), Some(_)) => 0.0,
                        (Some(o), None) | (None, Some(o)) => o,
                        (None, None) => 0.0,
                    };
                    let slope = if w > 0.0 {
                        slope.clamp(-2.0 * d / w, 2.0 * d / w)
                    } else {
                        0.0
                    };
                    let lost = self.wear_grid[i].deposit_linear(sw, w, d, slope, rev);
                    if lost > 1e-6 * d * w {
                        self.result.status |= STATUS_WEAR_OFF_GRID;
                    }
                }
                // The longitudinal rigid slip on the contact trace at each grid point inside the
                // patch: the plane part ξ − (y − y_c)φ at the point's own lateral position y, plus
                // the curved surface's ω cos δ Δz / V interpolated between the strip centres.
                let g = &self.wear_grid[i];
                if pts.len() >= 2 && s_lo <= s_hi {
                    let i_lo = (((s_lo - g.arc(0)) / g.spacing()).ceil().max(0.0)) as usize;
                    let i_hi = ((s_hi - g.arc(0)) / g.spacing()).floor();
                    let mut j = 0;
                    if i_hi >= 0.0 {
                        for gi in i_lo..=(i_hi as usize).min(g.len() - 1) {
                            let a = g.arc(gi);
                            while j + 2 < pts.len() && pts[j + 1][0] < a {
                                j += 1;
                            }
                            let (p0, p1) = (pts[j], pts[j + 1]);
                            let da = p1[0] - p0[0];
                            let t = if da.abs() > 1e-12 {
                                (a - p0[0]) / da
                            } else {
                                0.0
                            };
                            let y = p0[1] + t * (p1[1] - p0[1]);
                            let extra = p0[2] + t.clamp(0.0, 1.0) * (p1[2] - p0[2]);
                            trace[gi] = p.creep.xi + extra - (y - grid.y_c) * p.creep.phi;
                        }
                    }
                }
                p.y_wheel_range = if s_lo <= s_hi {
                    [grid_ref.point_at(s_lo)[0], grid_ref.point_at(s_hi)[0]]
                } else {
                    [p.geo.y_wheel; 2]
                };
            }
        }
    }

    /// Longitudinal rigid slip (—) on the contact trace of the last solve, on wheel `side`'s wear
    /// grid: at each grid point inside a patch, the plane part ξ − (y − y_c) φ at the point's own
    /// lateral position in the contact plane, plus (curved rigid slip) the strips' ω cos δ Δz / V
    /// interpolated between the strip centres (seed Eq. 4–5); 0 outside the patches.
    pub fn rigid_slip_trace(&self, side: usize) -> &[f64] {
        &self.trace_slip[side]
    }

    fn geometry_at(&mut self, pose: &Pose, inp: &Inputs) {
        let key = (*pose, inp.rails);
        if self.geo_valid && self.geo_key == key {
            return;
        }
        self.wheel_z = [0.0; 2];
        // a load solve's next pose, barely moved from the last one (z and roll by less than
        // NEAR_POSE_MM at the wheels): a contact point found where it was keeps its scan's
        // samples as the warm starts of the new one's
        let (p0, rails0) = self.geo_key;
        let near = self.geo_valid
            && rails0 == inp.rails
            && p0.y == pose.y
            && p0.yaw == pose.yaw
            && (pose.z - p0.z).abs() + NEAR_ARM * (pose.roll - p0.roll).abs() < NEAR_POSE_MM;
        for side in Side::BOTH {
            let i = side.index();
            let before: [Option<f64>; MAX_PATCHES] =
                std::array::from_fn(|k| self.geo[i].candidates().get(k).map(|c| c.y_wheel));
            if near {
                self.asm
                    .wheel_geometry_near(side, pose, &inp.rails[i], &mut self.geo[i]);
            } else if self.est_load[i] > 0.0 {
                // a load solve: its next pose may be near
                self.asm
                    .wheel_geometry_traced(side, pose, &inp.rails[i], &mut self.geo[i]);
            } else {
                self.asm
                    .wheel_geometry(side, pose, &inp.rails[i], &mut self.geo[i]);
            }
            // a candidate where it was: its scan (if started) is the last pose's
            let cands = self.geo[i].candidates();
            self.scan_near[i] = std::array::from_fn(|k| {
                near && self.scan_ready[i][k]
                    && matches!((before[k], cands.get(k)), (Some(y), Some(c)) if (c.y_wheel - y).abs() < NEAR_POINT_MM)
            });
            for (k, c) in self.geo[i].candidates().iter().enumerate() {
                self.shapes[i][k] = HertzShape::from_curvatures(c.a_curv, floored_b(c));
            }
            self.scan_ready[i] = [false; MAX_PATCHES];
            self.nh_last[i] = None;
        }
        self.geo_key = key;
        self.geo_valid = true;
    }

    /// The per-wheel load mode's geometry: each wheel moved vertically (from the pose, its y, roll
    /// and yaw kept) to where it just touches its rail, so that pressing it down by its approach
    /// does not depend on the pose's z (a pose inside the rail would otherwise put the contact point
    /// where the rail's cant makes the deepest interpenetration: 5 mm aside at 0.1 m deep).
    fn geometry_touching(&mut self, pose: &Pose, inp: &Inputs) {
        self.geometry_at(pose, inp);
        // the wheels are moved below: the geometry is not the pose's
        self.geo_valid = false;
        for side in Side::BOTH {
            let i = side.index();
            let mut z = 0.0;
            for _ in 0..4 {
                let d0 = self.geo[i]
                    .candidates()
                    .iter()
                    .filter(|c| c.normal[2] > 1e-6)
                    .map(|c| c.gap / c.normal[2])
                    .fold(f64::INFINITY, f64::min);
                if !d0.is_finite() || d0.abs() < 1e-9 {
                    break;
                }
                z -= d0;
                let p = Pose {
                    z: pose.z + z,
                    ..*pose
                };
                self.asm
                    .wheel_geometry(side, &p, &inp.rails[i], &mut self.geo[i]);
            }
            self.wheel_z[i] = z;
            for (k, c) in self.geo[i].candidates().iter().enumerate() {
                self.shapes[i][k] = HertzShape::from_curvatures(c.a_curv, floored_b(c));
            }
            self.scan_near[i] = [false; MAX_PATCHES];
            self.scan_ready[i] = [false; MAX_PATCHES];
            self.nh_last[i] = None;
        }
    }

    /// Starts (once per geometry) the lateral scan of candidate k of wheel i. Its sample step is
    /// a twelfth of the half-width √(δ_e/B) of the full interpenetration region of the quadratic
    /// gap, δ_e the Hertz approach under the wheel's load (load modes) or the candidate's
    /// penetration (penetration mode): a function of the geometry and the load only.
    fn scan_start(&mut self, i: usize, k: usize) {
        if self.scan_ready[i][k] {
            return;
        }
        let c = &self.geo[i].candidates()[k];
        let e_star = self.settings.elastic.e_star();
        let load = self.est_load[i];
        let d_est = match (&self.shapes[i][k], load > 0.0) {
            (Some(sh), true) => sh.with_force(load, e_star).approach,
            _ => -c.gap,
        };
        let d_est = if d_est > 1e-6 { d_est } else { 1e-3 };
        let b = floored_b(c).max(1e-9);
        let ds = ((d_est / b).sqrt() / 12.0).clamp(0.01, 2.0);
        let started = if self.scan_near[i][k] {
            self.scans[i][k].reset_near(&self.geo[i], &self.asm, k, ds, d_est)
        } else {
            self.scans[i][k].reset_at(&self.geo[i], &self.asm, k, ds, d_est)
        };
        if started {
            // sample the expected region at once, so that the scan's step (which doubles when a
            // wide, conformal patch needs more room) follows from the geometry, not from the
            // order of the load iteration
            self.scans[i][k].ensure(&self.geo[i], &self.asm, SCAN_AHEAD * d_est);
        }
        self.scan_ready[i][k] = true;
    }

    /// The non-Hertzian patches of wheel i at the extra vertical approach d (KP/RNHM): fills the
    /// slots' grids and `nh`, returns the vertical normal force and an estimate of its derivative.
    fn nonhertz_wheel(&mut self, i: usize, d: f64) -> (f64, f64) {
        if let Some((dl, f, df)) = self.nh_last[i]
            && dl.to_bits() == d.to_bits()
        {
            return (f, df);
        }
        let r = self.nonhertz_wheel_eval(i, d);
        self.nh_last[i] = Some((d, r.0, r.1));
        r
    }

    /// [`Self::nonhertz_wheel`] without its cache.
    fn nonhertz_wheel_eval(&mut self, i: usize, d: f64) -> (f64, f64) {
        let n_c = self.geo[i].candidates().len();
        let mut order = [0usize; MAX_PATCHES];
        let mut deltas = [0.0f64; MAX_PATCHES];
        for k in 0..n_c {
            let c = &self.geo[i].candidates()[k];
            deltas[k] = d * c.normal[2] - c.gap;
            order[k] = k;
            self.nh[i][k].ok = false;
        }
        // deepest first (stable for equal depths: the field side first)
        for a in 1..n_c {
            let mut b = a;
            while b > 0 && deltas[order[b]] > deltas[order[b - 1]] {
                order.swap(b, b - 1);
                b -= 1;
            }
        }
        let st = self.settings;
        let nm = st.normal_model();
        let e_star = st.elastic.e_star();
        let mut taken = [(0.0f64, 0.0f64); MAX_PATCHES];
        let mut n_taken = 0;
        let (mut f, mut df) = (0.0, 0.0);
        for &k in &order[..n_c] {
            let delta = deltas[k];
            if delta.is_nan() || delta <= 0.0 {
                break;
            }
            self.scan_start(i, k);
            let geo = &self.geo[i];
            let scan = &mut self.scans[i][k];
            if !scan.is_valid() {
                continue;
            }
            let (eps, force_factor) = if nm.reduction_factor {
                scan.ensure(geo, &self.asm, EPS_PRELIM * delta);
                rnhm::reduction_and_force_factor(scan, delta)
            } else {
                (st.kp_epsilon, 1.0)
            };
            scan.ensure(geo, &self.asm, eps * delta);
            // one patch per run: a contact point inside (or a run overlapping) the run of a deeper
            // one belongs to that patch
            let (lo, hi, _) = kp::run_edges(scan, eps * delta);
            let (ya, yb) = (scan.y_wheel_at(lo), scan.y_wheel_at(hi));
            let iv = (ya.min(yb), ya.max(yb));
            let yk = geo.candidates()[k].y_wheel;
            if taken[..n_taken]
                .iter()
                .any(|t| (yk >= t.0 && yk <= t.1) || (iv.0 <= t.1 && iv.1 >= t.0))
            {
                continue;
            }
            let mut patch = kp::fill_patch(
                scan,
                delta,
                eps,
                st.strips,
                st.elements,
                e_star,
                &mut self.grids[i][k],
            );
            if force_factor != 1.0 {
                // RNHM: N(δ) of an elliptic gap equal to Hertz's (rnhm::hertz_force_factor)
                patch.n *= force_factor;
                patch.p0 *= force_factor;
                patch.pmax *= force_factor;
                self.grids[i][k].scale_pressure(force_factor);
            }
            if !patch.is_contact() || patch.n < MIN_PATCH_LOAD {
                continue;
            }
            taken[n_taken] = iv;
            n_taken += 1;
            let c = &geo.candidates()[k];
            let (angle, cs, cx) = if nm.patch_frame {
                let pc = rnhm::pressure_centre(&self.grids[i][k], scan);
                (pc.angle, pc.s, pc.x)
            } else {
                (c.angle, 0.0, 0.0)
            };
            let nz = angle.cos();
            f += patch.n * nz;
            df += 1.5 * patch.n / delta * c.normal[2] * nz;
            self.nh[i][k] = NhPatch {
                kp: patch,
                angle,
                centre_s: cs,
                centre_x: cx,
                ok: true,
            };
        }
        (f, df)
    }

    /// Normal force of patch candidate k of wheel i at patch approach δ (mm).
    #[inline]
    fn patch_force(&self, i: usize, k: usize, delta: f64) -> f64 {
        match &self.shapes[i][k] {
            Some(s) if delta > 0.0 => s.with_approach(delta, self.settings.elastic.e_star()).n,
            _ => 0.0,
        }
    }

    /// Vertical normal force of wheel i at extra vertical approach d, and its derivative.
    fn wheel_vertical(&mut self, i: usize, d: f64) -> (f64, f64) {
        if self.settings.normal_model().lateral_scan {
            return self.nonhertz_wheel(i, d);
        }
        let mut f = 0.0;
        let mut df = 0.0;
        for (k, c) in self.geo[i].candidates().iter().enumerate() {
            let cz = c.normal[2];
            let delta = d * cz - c.gap;
            if delta > 0.0 {
                let n = self.patch_force(i, k, delta);
                f += n * cz;
                df += 1.5 * n / delta * cz * cz;
            }
        }
        (f, df)
    }

    /// Extra vertical approach (mm) that gives wheel i the vertical normal force `load`.
    fn wheel_approach(&mut self, i: usize, load: f64) -> Option<f64> {
        let cands = self.geo[i].candidates();
        if cands.is_empty() {
            return if load <= 0.0 { Some(0.0) } else { None };
        }
        // first contact at d0 = min g/cos δ
        // (a vertical flank, n_z → 0, cannot be approached vertically)
        let d0 = cands
            .iter()
            .filter(|c| c.normal[2] > 1e-6)
            .map(|c| c.gap / c.normal[2])
            .fold(f64::INFINITY, f64::min);
        if !d0.is_finite() {
            return if load <= 0.0 { Some(0.0) } else { None };
        }
        self.approach_from(i, load, d0)
    }

    /// The root of wheel i's vertical force = `load` above its first contact at d0.
    fn approach_from(&mut self, i: usize, load: f64, d0: f64) -> Option<f64> {
        let tol = self.settings.solve.load;
        if self.settings.normal_model().lateral_scan {
            // KP/RNHM: N(d) is continuous and increasing but not ∝ δ^{3/2} on conformal gaps
            // Start at d = 0 when the wheel already interpenetrates (d0 < 0): in the rigid-wheelset
            // iteration (and in a warm-started solve) the pose carries the load up to a small
            // correction, so the root lies near 0; else 0.05 mm past first contact.
            let guess = if d0 < -1e-6 {
                (d0 + 0.2).min(0.0)
            } else {
                d0 + 0.05
            };
            // warm: from the last evaluation on this geometry (free), else from d = 0 (the pose)
            let x0 = self.nh_last[i].map_or(0.0, |(d, _, _)| d);
            let gain = self.root_gain[i];
            if d0 < -1e-6
                && let Some(r) =
                    kp::warm_root(|d| self.wheel_vertical(i, d), load, d0, x0, gain, tol)
            {
                // (bounded: a step across a patch's birth measures a slope that is no gain)
                if let Some(g) = r.gain {
                    self.root_gain[i] = g.clamp(0.5, 2.0);
                }
                return Some(r.x);
            }
            return kp::monotone_root(|d| self.wheel_vertical(i, d).0, load, d0, guess, tol);
        }
        if load <= 0.0 {
            return Some(d0);
        }
        // bracket [lo, hi]
        let mut lo = d0;
        let mut hi = d0 + 0.05;
        let mut guard = 0;
        while self.wheel_vertical(i, hi).0 < load {
            lo = hi;
            hi = d0 + 2.0 * (hi - d0);
            guard += 1;
            if guard > 40 {
                return None;
            }
        }
        // safeguarded Newton
        let mut d = hi;
        for _ in 0..100 {
            let (f, df) = self.wheel_vertical(i, d);
            let r = f - load;
            if r.abs() <= tol * load {
                return Some(d);
            }
            if r > 0.0 {
                hi = d;
            } else {
                lo = d;
            }
            let mut dn = if df > 0.0 { d - r / df } else { f64::NAN };
            if !(dn > lo && dn < hi) {
                dn = 0.5 * (lo + hi);
            }
            if (hi - lo) < 1e-14 {
                return Some(dn);
            }
            d = dn;
        }
        None
    }

    /// Rigid wheelset: solve z and roll so that each wheel's vertical force (normal parts) equals
    /// its load minus `creep_vertical`.
    ///
    /// Newton on (z, roll), the Jacobian from each wheel's effective arm ([`Self::effective_arm`]);
    /// it converges quadratically while the contact points move smoothly. Where a contact point
    /// jumps (gauge corner, flange) Newton can cycle between the two sides of the jump; then a
    /// bracketed search on the roll takes over: at each roll the left wheel's needed approach d_L
    /// and the right's d_R follow from one geometry, a vertical translation by −d_L loads the left
    /// wheel, and the residual d_R − d_L falls monotonically with the roll (lifting the left side
    /// while keeping its load presses the right wheel down). Its root is the equilibrium — at a
    /// jump, the two-point contact where both contact points share the load.
    ///
    /// Returns the pose, whether it converged, and each wheel's remaining vertical approach at it
    /// (below the solve's tolerance when converged): the normal solve applies it, so the loads are
    /// met to the load tolerance rather than to the pose tolerance.
    fn rigid_pose(
        &mut self,
        start: Pose,
        inp: &Inputs,
        creep_vertical: &[f64; 2],
    ) -> (Pose, bool, [f64; 2]) {
        let loads = [
            inp.loads[0] - creep_vertical[0],
            inp.loads[1] - creep_vertical[1],
        ];
        if let Some((p, d)) = self.rigid_pose_newton(start, inp, &loads, RIGID_NEWTON_ITERATIONS) {
            return (p, true, d);
        }
        let (p, ok) = self.rigid_pose_bracketed(start, inp, &loads);
        let d = [
            self.wheel_approach(0, loads[0]).unwrap_or(0.0),
            self.wheel_approach(1, loads[1]).unwrap_or(0.0),
        ];
        // not ok: the residual jumps across zero; the bracket's best pose is kept (flagged)
        (p, ok, if ok { d } else { [0.0; 2] })
    }

    /// One Newton step of [`Self::rigid_pose`] from `pose`: the geometry there and each wheel's
    /// approach d to its load; returns d, whether `pose` is accepted (both |d| within the pose
    /// tolerance), the wheels' effective arms (mm) for the step to the next pose and whether d are
    /// the roots (the normal solution at d is then each wheel's last evaluation). `None` where a
    /// wheel's approach is not found or the arms do not separate the wheels.
    ///
    /// KP/RNHM: each wheel is evaluated once, at the last evaluated approach on this geometry (0 on
    /// a new one), and its approach estimated from there by the root's first Newton step
    /// ([`Self::approach_estimate`]); only an accepted pose completes the roots. A pose that moves
    /// on costs one evaluation per wheel, not a root. The effective arms carry a correction
    /// measured from the approaches a roll step leaves (a secant update of the pose Newton's
    /// Jacobian: a roll also slides the wheel's section across its rail, which a vertical
    /// approach does not), started from the previous step's ([`Inputs::arms`]), so that the next
    /// pose carries the loads to the load tolerance at its first evaluation.
    fn rigid_newton_step(
        &mut self,
        pose: Pose,
        inp: &Inputs,
        loads: &[f64; 2],
    ) -> Option<([f64; 2], bool, [f64; 2], bool)> {
        self.geometry_at(&pose, inp);
        let tol = self.pose_tolerance();
        let roll_step = self.last_roll_step.take();
        if !self.settings.normal_model().lateral_scan {
            let dl = self.wheel_approach(0, loads[0])?;
            let dr = self.wheel_approach(1, loads[1])?;
            let (al, ar) = (
                self.effective_arm(0, &pose, dl),
                self.effective_arm(1, &pose, dr),
            );
            if (al + ar).abs() < 100.0 || !(al + ar).is_finite() {
                return None;
            }
            return Some(([dl, dr], dl.abs() < tol && dr.abs() < tol, [al, ar], true));
        }
        let (mut d, roots) = match (
            self.approach_estimate(0, loads[0]),
            self.approach_estimate(1, loads[1]),
        ) {
            (Some((dl, cl)), Some((dr, cr))) => ([dl, dr], [cl, cr]),
            _ => (
                [
                    self.wheel_approach(0, loads[0])?,
                    self.wheel_approach(1, loads[1])?,
                ],
                [true; 2],
            ),
        };
        let geo_arms = [
            self.effective_arm(0, &pose, d[0]),
            self.effective_arm(1, &pose, d[1]),
        ];
        let bounded = |c: f64, a: f64| c.is_finite() && c.abs() <= ARM_CORRECTION * a.abs();
        if !self.arm_corr_init {
            self.arm_corr_init = true;
            for i in 0..2 {
                let c = inp.arms[i] - geo_arms[i];
                self.arm_corr[i] = if bounded(c, geo_arms[i]) { c } else { 0.0 };
            }
        } else if let Some(dphi) = roll_step
            && dphi.abs() > 1e-12
        {
            // the approaches left after the roll step dφ: d_L = dφ (a_L − a_L,used),
            // d_R = −dφ (a_R − a_R,used)
            let sign = [1.0, -1.0];
            for i in 0..2 {
                let c = self.arm_corr[i] + sign[i] * d[i] / dphi;
                if bounded(c, geo_arms[i]) {
                    self.arm_corr[i] = c;
                }
            }
        }
        let arms = [
            geo_arms[0] + self.arm_corr[0],
            geo_arms[1] + self.arm_corr[1],
        ];
        if (arms[0] + arms[1]).abs() < 100.0 || !(arms[0] + arms[1]).is_finite() {
            return None;
        }
        let accepted = d[0].abs() < tol && d[1].abs() < tol;
        if !accepted {
            return Some((d, false, arms, roots[0] && roots[1]));
        }
        for i in 0..2 {
            if !roots[i] {
                d[i] = self.wheel_approach(i, loads[i])?;
            }
        }
        Some((d, d[0].abs() < tol && d[1].abs() < tol, arms, true))
    }

    /// KP/RNHM: wheel i's vertical approach to `load` from one evaluation at the last evaluated
    /// approach on this geometry (0 on a new one): (d, true) when that evaluation meets the load
    /// (d is its approach), else (the first Newton step of [`kp::warm_root`] from it, false) — not
    /// evaluated. `None` where the wheel does not carry load there (the full root is needed).
    fn approach_estimate(&mut self, i: usize, load: f64) -> Option<(f64, bool)> {
        let d0 = self.geo[i]
            .candidates()
            .iter()
            .filter(|c| c.normal[2] > 1e-6)
            .map(|c| c.gap / c.normal[2])
            .fold(f64::INFINITY, f64::min);
        if !(d0 < -1e-6 && load > 0.0) {
            return None;
        }
        let tol = self.settings.solve.load;
        let x0 = self.nh_last[i].map_or(0.0, |(d, _, _)| d);
        let (v0, dv0) = self.wheel_vertical(i, x0);
        if !(v0 > 0.0 && dv0 > 0.0 && v0.is_finite() && dv0.is_finite()) {
            return None;
        }
        if (v0 - load).abs() <= tol * load {
            return Some((x0, true));
        }
        let x = kp::warm_step(v0, dv0, load, x0, self.root_gain[i]);
        (x.is_finite() && x > d0).then_some((x, false))
    }

    /// Newton iterations of [`Self::rigid_pose`]; `None` if not converged in `iterations`.
    fn rigid_pose_newton(
        &mut self,
        start: Pose,
        inp: &Inputs,
        loads: &[f64; 2],
        iterations: usize,
    ) -> Option<(Pose, [f64; 2])> {
        let mut pose = start;
        let tol = self.pose_tolerance();
        for _ in 0..iterations {
            self.geometry_at(&pose, inp);
            let dl = self.wheel_approach(0, loads[0])?;
            let dr = self.wheel_approach(1, loads[1])?;
            // converged when neither wheel needs to move: the geometry in place is the solution's
            if dl.abs() < tol && dr.abs() < tol {
                return Some((pose, [dl, dr]));
            }
            let (al, ar) = (
                self.effective_arm(0, &pose, dl),
                self.effective_arm(1, &pose, dr),
            );
            // move the wheels down by d: left by dz + dφ·a_L = −d_L, right by dz − dφ·a_R = −d_R
            // (a steep flange's negative arm can cancel the other wheel's: then the roll does not
            // separate the wheels and the bracketed search takes over)
            if (al + ar).abs() < 100.0 || !(al + ar).is_finite() {
                return None;
            }
            let dphi = (dr - dl) / (al + ar);
            let dz = -dl - dphi * al;
            pose.z += dz;
            pose.roll += dphi;
        }
        None
    }

    /// Tolerance (mm) on the wheels' vertical displacement in the rigid-wheelset solve
    /// ([`SolveTolerances::pose_mm`]).
    fn pose_tolerance(&self) -> f64 {
        self.settings.solve.pose_mm
    }

    /// The bracketed roll search of [`Self::rigid_pose`]: for each roll, z is iterated
    /// (z ← z − d_L, a vertical translation) until the left wheel carries its load; the residual
    /// is then the right wheel's needed approach d_R, which falls monotonically with the roll.
    fn rigid_pose_bracketed(
        &mut self,
        start: Pose,
        inp: &Inputs,
        loads: &[f64; 2],
    ) -> (Pose, bool) {
        let tol = self.pose_tolerance();
        let residual = |m: &mut Self, roll: f64, z: &mut f64| -> Option<f64> {
            for _ in 0..8 {
                let p = Pose {
                    roll,
                    z: *z,
                    ..start
                };
                m.geometry_at(&p, inp);
                let dl = m.wheel_approach(0, loads[0])?;
                *z -= dl;
                if dl.abs() < tol {
                    break;
                }
            }
            m.geometry_at(
                &Pose {
                    roll,
                    z: *z,
                    ..start
                },
                inp,
            );
            m.wheel_approach(1, loads[1])
        };
        let mut z = start.z;
        let mut a = start.roll;
        // the best pose seen (smallest |d_R| with the left wheel loaded), kept in case the residual
        // jumps across zero (a contact point that appears inside the interpenetration region: with
        // Hertz patches the load then cannot be matched exactly)
        let mut best = (f64::INFINITY, start);
        let track = |f: f64, roll: f64, z: f64, best: &mut (f64, Pose)| {
            if f.abs() < best.0 {
                *best = (f.abs(), Pose { roll, z, ..start });
            }
        };
        let Some(mut fa) = residual(self, a, &mut z) else {
            return (start, false);
        };
        track(fa, a, z, &mut best);
        // d_R > 0: the right wheel must come down, i.e. more roll: step toward the root, doubling
        let dir = fa.signum();
        let mut step = 2e-5;
        let mut b = a + dir * step;
        let Some(mut fb) = residual(self, b, &mut z) else {
            return (start, false);
        };
        let mut guard = 0;
        while fa * fb > 0.0 {
            guard += 1;
            if guard > 40 {
                return (start, false);
            }
            a = b;
            fa = fb;
            step *= 2.0;
            b = a + dir * step;
            match residual(self, b, &mut z) {
                Some(f) => fb = f,
                None => return (start, false),
            }
            track(fb, b, z, &mut best);
        }
        let mut last = 0i8;
        let mut m = 0.5 * (a + b);
        let mut fm = f64::INFINITY;
        for _ in 0..200 {
            m = if fb != fa {
                (a * fb - b * fa) / (fb - fa)
            } else {
                0.5 * (a + b)
            };
            if !(m > a.min(b) && m < a.max(b)) {
                m = 0.5 * (a + b);
            }
            fm = match residual(self, m, &mut z) {
                Some(f) => f,
                None => return (start, false),
            };
            track(fm, m, z, &mut best);
            if fm.abs() < tol || (b - a).abs() < 1e-14 {
                break;
            }
            if fm * fa > 0.0 {
                a = m;
                fa = fm;
                if last == -1 {
                    fb *= 0.5;
                }
                last = -1;
            } else {
                b = m;
                fb = fm;
                if last == 1 {
                    fa *= 0.5;
                }
                last = 1;
            }
        }
        if fm.abs() < 10.0 * tol {
            // the geometry of the last residual evaluation is that of (m, z)
            return (
                Pose {
                    roll: m,
                    z,
                    ..start
                },
                true,
            );
        }
        self.geometry_at(&best.1, inp);
        (best.1, false)
    }

    /// The lever with which a roll of the rigid wheelset moves wheel i onto its rail, in units of
    /// its vertical approach: a roll dφ (side frame) moves the wheel's contact point P by
    /// dφ x̂ × (P − C), which closes the normal gap of a patch by dφ (n_z (P−C)_y − n_y (P−C)_z), while
    /// a vertical approach dz closes it by n_z dz. Their ratio is the patch's effective arm
    /// (P−C)_y − (P−C)_z tan δ: the lateral arm on the tread, but of the opposite sign on a steep
    /// flange, where rolling mostly slides the wheel sideways into its rail. Patches in contact at
    /// the approach `d` are weighted with their contact stiffness.
    fn effective_arm(&self, i: usize, pose: &Pose, d: f64) -> f64 {
        let s = Side::BOTH[i].sign();
        let c = [s * pose.y, self.asm.h0 + pose.z + self.wheel_z[i]];
        let (mut sw, mut swa) = (0.0, 0.0);
        let mut lowest: Option<(f64, f64)> = None;
        for c_k in self.geo[i].candidates() {
            let n = c_k.normal;
            if n[2] <= 1e-6 {
                continue;
            }
            let r = [c_k.wheel_pos[1] - c[0], c_k.wheel_pos[2] - c[1]];
            let arm = r[0] - r[1] * (n[1] / n[2]);
            let delta = d * n[2] - c_k.gap;
            if lowest.is_none_or(|(g, _)| c_k.gap_vertical < g) {
                lowest = Some((c_k.gap_vertical, arm));
            }
            if delta > 0.0 {
                // Hertz stiffness dN/dδ ∝ δ^{1/2} (also a fair weight for the other models)
                let w = delta.sqrt() * n[2] * n[2];
                sw += w;
                swa += w * arm;
            }
        }
        if sw > 0.0 {
            swa / sw
        } else {
            lowest.map(|(_, a)| a).unwrap_or(750.0)
        }
    }

    /// Normal solution of every candidate: approach, Hertz ellipse. Fills `result.wheels[i].patches`.
    fn normal_all(&mut self, approach: &[f64; 2]) {
        if self.settings.normal_model().lateral_scan {
            self.normal_all_nonhertz(approach);
            return;
        }
        let e_star = self.settings.elastic.e_star();
        self.result.status &= !(STATUS_CONFORMAL | STATUS_FLAT_GAP);
        for i in 0..2 {
            let mut n = 0;
            let cands = self.geo[i].candidates();
            for (k, c) in cands.iter().enumerate() {
                let delta = approach[i] * c.normal[2] - c.gap;
                if delta <= 0.0 {
                    continue;
                }
                let Some(shape) = &self.shapes[i][k] else {
                    continue;
                };
                let h = shape.with_approach(delta, e_star);
                if !h.is_contact() || h.n < MIN_PATCH_LOAD {
                    continue;
                }
                if c.b_curv < c.a_curv / 50.0 {
                    self.result.status |= STATUS_CONFORMAL;
                }
                if flat_gap(&self.geo[i], &self.asm, k) {
                    self.result.status |= STATUS_FLAT_GAP;
                }
                self.result.wheels[i].patches[n] = PatchResult {
                    geo: *c,
                    approach: delta,
                    normal: h.n,
                    a: h.a,
                    b: h.b,
                    area: h.area(),
                    pmax: h.pmax,
                    angle: c.angle,
                    normal_dir: c.normal,
                    centre: c.pos,
                    ..PatchResult::default()
                };
                self.slots[i][n] = k;
                n += 1;
            }
            self.result.wheels[i].n = n;
        }
    }

    /// KP/RNHM: the patches of both wheels at the wheels' vertical approaches, in candidate order
    /// (field side first).
    fn normal_all_nonhertz(&mut self, approach: &[f64; 2]) {
        self.result.status &= !(STATUS_CONFORMAL | STATUS_FLAT_GAP);
        let st = self.settings;
        for i in 0..2 {
            self.nonhertz_wheel(i, approach[i]);
            let mut n = 0;
            for (k, c) in self.geo[i].candidates().iter().enumerate() {
                let nh = self.nh[i][k];
                if !nh.ok {
                    continue;
                }
                let kp = nh.kp;
                let (a, b) = if st.normal_model().equivalent_ellipse {
                    rnhm::equivalent_ellipse(&self.grids[i][k])
                } else {
                    kp.kp_ellipse()
                };
                let (sa, ca) = nh.angle.sin_cos();
                // the pressure centre in the tangent plane of the initial contact point
                let t = [c.normal[2], -c.normal[1]];
                let centre = [
                    c.pos[0] + nh.centre_x,
                    c.pos[1] + nh.centre_s * t[0],
                    c.pos[2] + nh.centre_s * t[1],
                ];
                self.result.wheels[i].patches[n] = PatchResult {
                    geo: *c,
                    approach: kp.approach,
                    normal: kp.n,
                    a,
                    b,
                    area: kp.area,
                    pmax: kp.pmax,
                    angle: nh.angle,
                    normal_dir: [0.0, -sa, ca],
                    centre,
                    eps: kp.eps,
                    ..PatchResult::default()
                };
                self.slots[i][n] = k;
                n += 1;
            }
            self.result.wheels[i].n = n;
        }
    }

    fn kinematics(
        &self,
        i: usize,
        pose: &Pose,
        inp: &Inputs,
        omega: f64,
        p: &PatchGeometry,
    ) -> PatchKinematics {
        let side = Side::BOTH[i];
        let mut kin = inp.kin;
        kin.omega = omega;
        let h = self.asm.h0 + pose.z + self.wheel_z[i];
        patch_kinematics(
            &kin,
            side,
            pose,
            h,
            &inp.rails[i],
            self.asm.side(side).rail_origin,
            &inp.rail_velocities[i],
            p,
        )
    }

    /// FASTSIM on patch (i, k) with ω: fills its creep forces.
    fn tangential_patch(&mut self, i: usize, n: usize, pose: &Pose, inp: &Inputs, omega: f64) {
        let pr = self.result.wheels[i].patches[n];
        let k = self.slots[i][n];
        let pk = self.kinematics(i, pose, inp, omega, &pr.geo);
        let s = self.settings;
        let nm = s.normal_model();
        let grid = &mut self.grids[i][k];
        if !nm.lateral_scan {
            grid.fill_ellipse(pr.a, pr.b, pr.normal, s.strips, s.elements, s.bound);
        }
        match (s.rigid_slip.surface(), nm.lateral_scan) {
            (None, _) => rigid_slip::set_plane(grid),
            (Some(surface), false) => rigid_slip::set_curved_quadratic(
                grid,
                surface,
                pr.geo.kappa_wheel,
                pr.geo.kappa_rail,
                pk.omega_lateral,
                pk.speed,
            ),
            (Some(surface), true) => rigid_slip::set_curved_from_scan(
                grid,
                &self.scans[i][k],
                surface,
                pk.omega_lateral,
                pk.speed,
            ),
        }
        // The patch frame (KP, RNHM with its patch angle): the lateral creepage and the spin along
        // the pressure-weighted normal n̄, continuous where the initial contact point O jumps
        // between two nearly equal minima of a flat gap; ξ stays O's, and the spin's share of the
        // longitudinal rigid slip stays O's too (folded into the strips' extra term), so that
        // w_x(y) keeps its exact form: w_x = ξ_O − (y − y_c) φ̄ + [w_x,extra + (φ̄ − φ_O)(y − y_c)].
        let mut creep = pk.creep;
        if nm.patch_frame {
            let mut g = pr.geo;
            g.normal = pr.normal_dir;
            g.angle = pr.angle;
            let pb = self.kinematics(i, pose, inp, omega, &g);
            creep.eta = pb.creep.eta;
            creep.phi = pb.creep.phi;
            let dphi = creep.phi - pk.creep.phi;
            let grid = &mut self.grids[i][k];
            if dphi != 0.0 {
                for j in 0..grid.n_strips() {
                    let st = grid.strip(j);
                    grid.set_wx_extra(j, st.wx_extra + dphi * (st.y - grid.y_c));
                }
            }
        }
        let grid = &mut self.grids[i][k];
        let elastic = PatchElastic {
            a: pr.a,
            b: pr.b,
            g_mod: s.elastic.shear_modulus(),
            nu: s.elastic.nu,
            creep_reduction: s.creep_reduction,
            elements: s.element_states,
        };
        let fs = &mut self.fs[i][k];
        crate::tangential::solve(
            s.tangential,
            grid,
            &creep,
            &elastic,
            inp.friction,
            RollingDirection::from_sign(pk.direction),
            fs,
            &mut self.fs_blend[i][k],
        );
        let p = &mut self.result.wheels[i].patches[n];
        p.creep = creep;
        p.creep_point = pk.creep;
        p.t_long = fs.fx;
        p.t_lat = fs.fy;
        p.m_spin = fs.mz;
        p.t_gamma = fs.t_gamma;
        p.t_gamma_local = fs.t_gamma_local;
        p.energy_balance = fs.energy_balance;
        p.fastsim_weight = fs.blend;
        p.adhesion = fs.adhesion_fraction;
    }

    fn tangential_all(&mut self, pose: &Pose, inp: &Inputs, omega: f64) {
        for i in 0..2 {
            for k in 0..self.result.wheels[i].n {
                self.tangential_patch(i, k, pose, inp, omega);
            }
        }
    }

    /// Torque of the creep forces about the axle (N·mm, about +ŷ of the wheelset).
    fn axle_torque(&self, pose: &Pose) -> f64 {
        let mut t = 0.0;
        for i in 0..2 {
            for p in self.result.wheels[i].patches() {
                // in the side frame the axle is ≈ +y_s for both wheels: the patch's moment about
                // the wheelset centre C, projected on the axle â
                let s = Side::BOTH[i].sign();
                let (sf, cf) = (s * pose.roll).sin_cos();
                let (sp, cp) = (s * pose.yaw).sin_cos();
                let axle = [-sp * cf, cp * cf, sf];
                let c = [0.0, s * pose.y, self.asm.h0 + pose.z + self.wheel_z[i]];
                t += dot(patch_moment(p, c), axle);
            }
        }
        t
    }

    /// ω for zero creep torque about the axle, from the starting value ω₀. The torque falls
    /// monotonically as ω rises (more ω, more backward slip at the contacts, more forward traction
    /// on the wheels), so a bracket is grown from ω₀ in steps that double, then closed by Illinois
    /// false position.
    fn free_rolling_omega(&mut self, pose: &Pose, inp: &Inputs, w0: f64) -> Option<f64> {
        if self.result.wheels.iter().all(|w| w.n == 0) {
            return Some(w0);
        }
        let f = |m: &mut Self, w: f64| {
            m.tangential_all(pose, inp, w);
            m.axle_torque(pose)
        };
        let scale = w0.abs().max(1e-3);
        // torque tolerance: 1e-9 of μ N r over the wheels (≈ 0.01 N·mm at 73.5 kN)
        let n_sum: f64 = self.result.wheels.iter().map(|w| w.normal_sum()).sum();
        let t_tol = 1e-9 * inp.friction.abs().max(0.1) * n_sum * self.asm.wheelset.r0;
        let mut a = w0;
        let mut fa = f(self, a);
        if !fa.is_finite() {
            return None;
        }
        if fa.abs() <= t_tol {
            return Some(a);
        }
        // torque > 0 → ω too small: search upward (for V < 0 the same holds with ω < 0)
        let dir = fa.signum();
        let mut step = 1e-4 * scale;
        let mut b = a + dir * step;
        let mut fb = f(self, b);
        let mut guard = 0;
        while fa * fb > 0.0 {
            guard += 1;
            if guard > 40 {
                return None;
            }
            a = b;
            fa = fb;
            step *= 2.0;
            b = a + dir * step;
            fb = f(self, b);
            if !fb.is_finite() {
                return None;
            }
        }
        let mut last = 0i8;
        for _ in 0..100 {
            let m = if fb != fa {
                (a * fb - b * fa) / (fb - fa)
            } else {
                0.5 * (a + b)
            };
            let m = if m > a.min(b) && m < a.max(b) {
                m
            } else {
                0.5 * (a + b)
            };
            let fm = f(self, m);
            if !fm.is_finite() {
                return None;
            }
            // the last evaluation is at the returned ω: the patches hold its solution
            if fm.abs() <= t_tol || (b - a).abs() < 1e-12 * scale {
                return Some(m);
            }
            if fm * fa > 0.0 {
                a = m;
                fa = fm;
                if last == -1 {
                    fb *= 0.5;
                }
                last = -1;
            } else {
                b = m;
                fb = fm;
                if last == 1 {
                    fa *= 0.5;
                }
                last = 1;
            }
        }
        let m = 0.5 * (a + b);
        f(self, m);
        Some(m)
    }

    /// Track-frame forces and moments of every patch and wheel.
    fn finish_wheels(&mut self) {
        let pose = self.result.pose;
        for i in 0..2 {
            let s = Side::BOTH[i].sign();
            let c = [0.0, s * pose.y, self.asm.h0 + pose.z + self.wheel_z[i]];
            let w = &mut self.result.wheels[i];
            let mut force = [0.0; 3];
            let mut moment = [0.0; 3];
            for p in w.patches[..w.n].iter_mut() {
                let f = side_force(p);
                let m = patch_moment(p, c);
                // side frame → track frame: vectors (x, s·y, z), pseudo-vectors (s·x, y, s·z)
                p.force = [f[0], s * f[1], f[2]];
                p.pos_track = [p.geo.pos[0], s * p.geo.pos[1], p.geo.pos[2]];
                for k in 0..3 {
                    force[k] += p.force[k];
                }
                moment[0] += s * m[0];
                moment[1] += m[1];
                moment[2] += s * m[2];
            }
            w.force = force;
            w.moment = moment;
        }
    }
}

/// Whether the gap beside contact point `k` of `geo` (0.5 and 1 mm to either side in its tangent
/// plane) is flat where a quadratic valley would not be: it rises by less than a quarter of what
/// the point's own curvature B predicts (B s²), or falls again from 0.5 to 1 mm (a second well).
/// Such a point is ill-defined: it can jump between two nearly equal minima.
fn flat_gap(geo: &WheelGeometry, asm: &Assembly, k: usize) -> bool {
    let Some(c) = geo.candidates().get(k) else {
        return false;
    };
    let b = c.b_curv.max(1e-9);
    let mut warm = crate::geometry::StripWarm::at(c);
    let Some(h0) = geo.strip_gap_one(asm, k, 0.0, &mut warm).map(|g| g.h) else {
        return false;
    };
    for side in [1.0, -1.0] {
        let mut warm = crate::geometry::StripWarm::at(c);
        let mut prev = 0.0;
        for s in [0.5, 1.0] {
            let Some(g) = geo.strip_gap_one(asm, k, side * s, &mut warm) else {
                break;
            };
            if !g.h.is_finite() {
                break;
            }
            let rise = g.h - h0;
            if rise < 0.25 * b * s * s || rise < prev {
                return true;
            }
            prev = rise;
        }
    }
    false
}

fn floored_b(c: &PatchGeometry) -> f64 {
    c.b_curv.max(c.a_curv / 50.0)
}

/// Force of the rail on the wheel at a patch, side frame: T_long x̂ + T_lat ŷ_c + N n̂, with n̂
/// the patch's force-resolution normal (`normal_dir`) and ŷ_c = n̂ × x̂.
#[inline]
fn side_force(p: &PatchResult) -> [f64; 3] {
    let n = p.normal_dir;
    let ey = [0.0, n[2], -n[1]];
    [
        p.t_long,
        p.t_lat * ey[1] + p.normal * n[1],
        p.t_lat * ey[2] + p.normal * n[2],
    ]
}

/// Moment (side frame, N·mm) about the point `c` of the rail's forces on the wheel at a patch:
/// the normal force N n̂ acts at the patch's point of application (`centre`: the pressure centre
/// for RNHM, the contact point otherwise), the creep forces T_long x̂ + T_lat ŷ_c and the spin
/// moment M_spin n̂ at the contact point O (`geo.pos`), about which FASTSIM solved them.
#[inline]
fn patch_moment(p: &PatchResult, c: [f64; 3]) -> [f64; 3] {
    let n = p.normal_dir;
    let ey = [0.0, n[2], -n[1]];
    let fn_ = [p.normal * n[0], p.normal * n[1], p.normal * n[2]];
    let ft = [p.t_long, p.t_lat * ey[1], p.t_lat * ey[2]];
    let rc = [p.centre[0] - c[0], p.centre[1] - c[1], p.centre[2] - c[2]];
    let o = p.geo.pos;
    let ro = [o[0] - c[0], o[1] - c[1], o[2] - c[2]];
    let (mn, mt) = (cross(rc, fn_), cross(ro, ft));
    [
        mn[0] + mt[0] + p.m_spin * n[0],
        mn[1] + mt[1] + p.m_spin * n[1],
        mn[2] + mt[2] + p.m_spin * n[2],
    ]
}
