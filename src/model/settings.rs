//! What a model is built from and what one step takes: the settings (normal model, load and ω
//! modes, tolerances, wear grid) and the inputs of one evaluation.

use super::normal::{ContactModel, NormalModel};
use crate::geometry::{Pose, RailDisplacement};
use crate::normal::Elastic;
use crate::normal::kp::EPS_KP;
use crate::normal::rnhm::RnhmOptions;
use crate::tangential::TangentialModel;
use crate::tangential::creepage::{Kinematics, RailVelocity};
use crate::tangential::fastsim::{DEFAULT_ELEMENTS, DEFAULT_STRIPS, TractionBound};
use crate::tangential::rigid_slip::RigidSlip;
use crate::wear::WearSettings;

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
    /// Keep the per-element tangential states of every patch ([`super::WheelsetModel::patch_distribution`]);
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
    /// their fixed-point iteration — pass the previous step's [`super::WheelResult::creep_vertical`] to
    /// warm-start a sequence of solves (0 = none).
    pub creep_vertical: [f64; 2],
    /// Load modes: the gain of each wheel's derivative estimate in its load root (KP/RNHM), the
    /// previous step's [`super::WheelResult::root_gain`] (1 = none): the warm root's first Newton step
    /// then lands within the tolerance where it would otherwise need a third evaluation.
    pub root_gain: [f64; 2],
    /// Load modes, a warm start from the previous step: its loads (N), each wheel's stiffness
    /// dF_z/dd at its solution (N/mm) and effective arm (mm) ([`super::WheelResult::stiffness`],
    /// [`super::WheelResult::arm`]). The rigid wheelset's start pose is moved by the approach the change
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

impl Settings {
    /// The properties of the normal model these settings select.
    #[inline]
    pub(crate) const fn normal_model(&self) -> NormalModel {
        self.model.normal_model(&self.rnhm)
    }
}
