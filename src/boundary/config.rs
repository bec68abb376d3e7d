//! The model's parameters in SI units, the enumerations the FMU exposes, and the evaluator that
//! both front doors (FMU and C API) use: SI state in, checked, solved by the core, checked for
//! derailment, SI result out.
//!
//! # Enumerations
//! Each enumeration is a table of items (name, core value, description): the FMU's Enumeration
//! type, its documentation and the mapping to the core are made from it, so a new core variant
//! (say `ContactModel::Kp`) is one more line in its table.
#![deny(unsafe_code)]

use std::path::Path;
use std::sync::Arc;

use super::si::{WrwResult, WrwState};
use super::variables::{INPUTS, INT_PARAMS, REAL_PARAMS, WEAR_POINTS};
use crate::geometry::{Assembly, Pose, RailDisplacement, Track, Wheelset};
use crate::model::{
    ContactModel, Inputs, LoadMode, OmegaMode, RigidSlip, STATUS_CLAMPED, STATUS_NOT_CONVERGED,
    Settings, WearGridSpec, WheelsetModel, load_pose_shift, pose_step,
};
use crate::normal::Elastic;
use crate::profile::readers::resolve_profile;
use crate::profile::{Profile, ProfileKind};
use crate::tangential::TangentialModel;
use crate::tangential::creepage::{Kinematics, RailVelocity, V_REG_MM_S};
use crate::tangential::fastsim::TractionBound;
use crate::wear::{SlipSource, UsfdPolicy, WearDistance, WearLaw, WearSettings};

pub use super::status::{STATUS_LOW_SPEED, STATUS_MORE_PATCHES};

/// One item of an enumeration.
#[derive(Debug)]
pub struct EnumItem<T: 'static> {
    /// FMI item name.
    pub name: &'static str,
    /// Core value.
    pub value: T,
    /// Description.
    pub description: &'static str,
}

/// An enumeration: its FMI type name, description and items (numbered 1, 2, … in order).
#[derive(Debug)]
pub struct EnumTable<T: 'static> {
    /// FMI SimpleType name.
    pub type_name: &'static str,
    /// Description.
    pub description: &'static str,
    /// Items, numbered from 1.
    pub items: &'static [EnumItem<T>],
}

impl<T: Copy + PartialEq> EnumTable<T> {
    /// The 1-based number of `v` (0 if it has none: a core variant not exposed).
    pub fn number(&self, v: T) -> i32 {
        self.items
            .iter()
            .position(|i| i.value == v)
            .map_or(0, |k| k as i32 + 1)
    }
    /// Set `slot` to item number `n`; `false` if there is no such item.
    pub fn set(&self, slot: &mut T, n: i32) -> bool {
        match usize::try_from(n).ok().and_then(|n| n.checked_sub(1)) {
            Some(k) if k < self.items.len() => {
                *slot = self.items[k].value;
                true
            }
            _ => false,
        }
    }
    /// The item called `name` (case-insensitive).
    pub fn by_name(&self, name: &str) -> Option<T> {
        self.items
            .iter()
            .find(|i| i.name.eq_ignore_ascii_case(name))
            .map(|i| i.value)
    }
    /// "1 = a, 2 = b" for messages.
    pub fn list(&self) -> String {
        let v: Vec<String> = self
            .items
            .iter()
            .enumerate()
            .map(|(k, i)| format!("{} = {}", k + 1, i.name))
            .collect();
        v.join(", ")
    }
}

/// Normal contact models.
pub const CONTACT_MODELS: EnumTable<ContactModel> = EnumTable {
    type_name: "ContactModel",
    description: "Normal contact model",
    items: &[
        EnumItem {
            name: "Hertz",
            value: ContactModel::Hertz,
            description: "Hertz ellipse per contact point (exact elliptic integrals), FASTSIM on the ellipse",
        },
        EnumItem {
            name: "KP",
            value: ContactModel::KP,
            description: "Kik-Piotrowski: non-elliptic patch from the virtual penetration kpEpsilon of the undeformed gap, semi-elliptic pressure per strip, p0 from compatibility",
        },
        EnumItem {
            name: "RNHM",
            value: ContactModel::RNHM,
            description: "RNHM (Sun et al. 2023): KP with the patch-averaged contact angle, a geometry-dependent reduction factor and an equivalent ellipse for the creep coefficients",
        },
    ],
};

/// Rigid-slip models.
pub const RIGID_SLIPS: EnumTable<RigidSlip> = EnumTable {
    type_name: "RigidSlip",
    description: "Rigid slip in the contact patch",
    items: &[
        EnumItem {
            name: "plane",
            value: RigidSlip::Plane,
            description: "on the tangent plane at the initial contact point (seed Eq. 4)",
        },
        EnumItem {
            name: "curved",
            value: RigidSlip::Curved,
            description: "on the curved mean contact surface: the longitudinal rigid slip gains omega*cos(delta)*dz/V (seed Eqs. 5-6)",
        },
        EnumItem {
            name: "curvedWheel",
            value: RigidSlip::CurvedWheel,
            description: "on the curved undeformed wheel surface (Kalker's rigid slip of the undeformed particles, CONTACT's true surfaces): dz of the wheel instead of the mean surface",
        },
    ],
};

/// Tangential models.
pub const TANGENTIAL_MODELS: EnumTable<TangentialModel> = EnumTable {
    type_name: "TangentialModel",
    description: "Tangential contact model",
    items: &[
        EnumItem {
            name: "strip",
            value: TangentialModel::Strip,
            description: "strip theory in closed form on the patch's strips (adhesion and slip zones, tractions, slip and frictional work without discretisation along the rolling direction), calibrated to Kalker's C11, C22, C23, C33; FASTSIM blended in where spin-driven sliding leaves its domain",
        },
        EnumItem {
            name: "FASTSIM",
            value: TangentialModel::Fastsim,
            description: "Kalker's FASTSIM on the strips x elements grid",
        },
    ],
};

/// Normal modes.
pub const NORMAL_MODES: EnumTable<LoadMode> = EnumTable {
    type_name: "NormalMode",
    description: "How the normal problem is posed",
    items: &[
        EnumItem {
            name: "penetration",
            value: LoadMode::Penetration,
            description: "forces from the pose: each patch carries the force of its interpenetration (the dynamics loop)",
        },
        EnumItem {
            name: "prescribedLoad",
            value: LoadMode::RigidWheelset,
            description: "quasi-static: the rigid wheelset's z and roll are solved so that each wheel's vertical force equals load.left / load.right (ws.z, ws.roll ignored; the last solution starts the next solve)",
        },
        EnumItem {
            name: "prescribedLoadPerWheel",
            value: LoadMode::PerWheel,
            description: "quasi-static, per wheel: ws.y, ws.roll and ws.yaw are given; each wheel is placed where it just touches its rail and pressed down vertically from there until it carries its load (the Manchester benchmark's set-up); ws.z does not enter, solved.z is the mean of the two wheels' heights",
        },
    ],
};

/// ω modes.
pub const OMEGA_MODES: EnumTable<OmegaMode> = EnumTable {
    type_name: "OmegaMode",
    description: "Where the wheelset's angular velocity comes from",
    items: &[
        EnumItem {
            name: "input",
            value: OmegaMode::Input,
            description: "ω from the input ws.omega",
        },
        EnumItem {
            name: "freeRolling",
            value: OmegaMode::FreeRolling,
            description: "ω solved so that the creep forces give no torque about the axle (no traction, no braking)",
        },
    ],
};

/// FASTSIM traction bounds.
pub const TRACTION_BOUNDS: EnumTable<TractionBound> = EnumTable {
    type_name: "TractionBound",
    description: "Traction bound of FASTSIM on a Hertz patch",
    items: &[
        EnumItem {
            name: "elliptic",
            value: TractionBound::Elliptic,
            description: "μ times the Hertz pressure 3N/(2πab)·√(1 − x²/a² − y²/b²)",
        },
        EnumItem {
            name: "parabolic",
            value: TractionBound::Parabolic,
            description: "μ times FASTSIM's classic parabolic pressure 2N/(πab)·(1 − x²/a² − y²/b²)",
        },
    ],
};

/// Local wear laws.
pub const WEAR_LAWS: EnumTable<WearLaw> = EnumTable {
    type_name: "WearLaw",
    description: "Local wear law: wear rate from the wear index pγ = |traction|·|slip| (Tγ/A laws) or from pressure and sliding (Archard)",
    items: &[
        EnumItem {
            name: "Yang",
            value: WearLaw::Yang,
            description: "Yang et al. 2017 (Chinese high-speed wheel steel): k = 3.57·pγ (pγ < 5), 17.9 (5 ≤ pγ ≤ 20), 12.3·pγ − 228 µg/(m·mm²) (pγ in N/mm²)",
        },
        EnumItem {
            name: "USFD",
            value: WearLaw::Usfd,
            description: "USFD Tγ/A law (Braghin et al. 2006): k = 5.3·x (x < 10.4), 55 (10.4 … 77.2), 61.9·x − 4778.7 µg/(m·mm²); the boundary at 77.2 per usfdPolicy",
        },
        EnumItem {
            name: "Archard",
            value: WearLaw::Archard,
            description: "Archard with the KTH wear map (Jendel 2002): depth K·p·s_slid/H, K from the sliding velocity and p/H; always the distance slid",
        },
    ],
};

/// Distance readings of the Tγ/A laws.
pub const WEAR_DISTANCES: EnumTable<WearDistance> = EnumTable {
    type_name: "WearDistance",
    description: "Which distance the Tγ/A laws' rate k (per metre) multiplies in the depth δ = k·s/ρ",
    items: &[
        EnumItem {
            name: "rolled",
            value: WearDistance::Rolled,
            description: "the distance rolled over the element (k is per metre rolled)",
        },
        EnumItem {
            name: "slid",
            value: WearDistance::Slid,
            description: "the distance slid, |slip| × the distance rolled (about 1000× less wear)",
        },
    ],
};

/// Slips of the wear index.
pub const WEAR_SLIPS: EnumTable<SlipSource> = EnumTable {
    type_name: "WearSlip",
    description: "Which slip enters the wear index pγ = |traction|·|slip|",
    items: &[
        EnumItem {
            name: "actual",
            value: SlipSource::Actual,
            description: "FASTSIM's actual slip of the element (zero where it adheres)",
        },
        EnumItem {
            name: "rigid",
            value: SlipSource::Rigid,
            description: "the rigid slip of the element, where it slides",
        },
    ],
};

/// USFD boundary policies.
pub const USFD_POLICIES: EnumTable<UsfdPolicy> = EnumTable {
    type_name: "UsfdPolicy",
    description: "The USFD law at its severe/catastrophic boundary Tγ/A = 77.2 N/mm², where the published catastrophic branch restarts near zero",
    items: &[
        EnumItem {
            name: "continuous",
            value: UsfdPolicy::Continuous,
            description: "k = max(55, 61.9·x − 4778.7) above 10.4: the severe plateau goes on until the catastrophic line overtakes it at x ≈ 78.09",
        },
        EnumItem {
            name: "asPublished",
            value: UsfdPolicy::AsPublished,
            description: "the published branches, with the drop from 55 to ≈ 0 at 77.2",
        },
    ],
};

pub use crate::wear::ProfileUpdate;

/// Profile update policies.
pub const PROFILE_UPDATES: EnumTable<ProfileUpdate> = EnumTable {
    type_name: "ProfileUpdate",
    description: "When the accumulated wear, smoothed, is applied to the wheel profiles (the contact then runs on the worn wheels)",
    items: &[
        EnumItem {
            name: "none",
            value: ProfileUpdate::None,
            description: "never: the wear accumulates, the contact stays on the unworn profiles",
        },
        EnumItem {
            name: "distance",
            value: ProfileUpdate::Distance,
            description: "after a step in which the distance rolled since the last update reaches profileUpdateDistance",
        },
        EnumItem {
            name: "depth",
            value: ProfileUpdate::Depth,
            description: "after a step in which the depth added since the last update reaches profileUpdateDepth at some grid point",
        },
    ],
};

/// Which enumeration an FMU variable has.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EnumKind {
    /// [`CONTACT_MODELS`].
    ContactModel,
    /// [`RIGID_SLIPS`].
    RigidSlip,
    /// [`TANGENTIAL_MODELS`].
    TangentialModel,
    /// [`NORMAL_MODES`].
    NormalMode,
    /// [`OMEGA_MODES`].
    OmegaMode,
    /// [`TRACTION_BOUNDS`].
    TractionBound,
    /// [`WEAR_LAWS`].
    WearLaw,
    /// [`WEAR_DISTANCES`].
    WearDistance,
    /// [`WEAR_SLIPS`].
    WearSlip,
    /// [`USFD_POLICIES`].
    UsfdPolicy,
    /// [`PROFILE_UPDATES`].
    ProfileUpdate,
}

impl EnumKind {
    /// Every enumeration, in the order of the model description's TypeDefinitions.
    pub const ALL: [EnumKind; 11] = [
        EnumKind::ContactModel,
        EnumKind::RigidSlip,
        EnumKind::TangentialModel,
        EnumKind::NormalMode,
        EnumKind::OmegaMode,
        EnumKind::TractionBound,
        EnumKind::WearLaw,
        EnumKind::WearDistance,
        EnumKind::WearSlip,
        EnumKind::UsfdPolicy,
        EnumKind::ProfileUpdate,
    ];

    /// (type name, description, [(item name, item description)]).
    pub fn describe(
        self,
    ) -> (
        &'static str,
        &'static str,
        Vec<(&'static str, &'static str)>,
    ) {
        fn d<T>(
            t: &EnumTable<T>,
        ) -> (
            &'static str,
            &'static str,
            Vec<(&'static str, &'static str)>,
        ) {
            (
                t.type_name,
                t.description,
                t.items.iter().map(|i| (i.name, i.description)).collect(),
            )
        }
        match self {
            EnumKind::ContactModel => d(&CONTACT_MODELS),
            EnumKind::RigidSlip => d(&RIGID_SLIPS),
            EnumKind::TangentialModel => d(&TANGENTIAL_MODELS),
            EnumKind::NormalMode => d(&NORMAL_MODES),
            EnumKind::OmegaMode => d(&OMEGA_MODES),
            EnumKind::TractionBound => d(&TRACTION_BOUNDS),
            EnumKind::WearLaw => d(&WEAR_LAWS),
            EnumKind::WearDistance => d(&WEAR_DISTANCES),
            EnumKind::WearSlip => d(&WEAR_SLIPS),
            EnumKind::UsfdPolicy => d(&USFD_POLICIES),
            EnumKind::ProfileUpdate => d(&PROFILE_UPDATES),
        }
    }
}

/// The model's parameters (SI). The default is the paper's case: LMA wheels on CHN60 rails,
/// 1:40, CRH2 wheelset.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameters {
    /// Left wheel profile (built-in name, resource file name, or absolute path).
    pub wheel_profile: String,
    /// Left rail profile.
    pub rail_profile: String,
    /// Right wheel profile; empty = the left one mirrored.
    pub wheel_profile_right: String,
    /// Right rail profile; empty = the left one mirrored.
    pub rail_profile_right: String,
    /// Nominal rolling radius (m).
    pub nominal_radius: f64,
    /// Flange-back spacing (m).
    pub flange_back_spacing: f64,
    /// Track gauge (m).
    pub gauge: f64,
    /// Gauge measuring depth below the rail top (m).
    pub gauge_measuring_depth: f64,
    /// Rail inclination (tangent).
    pub rail_cant: f64,
    /// Wheel back face to profile origin (m).
    pub back_to_origin: f64,
    /// Young's modulus (Pa).
    pub youngs_modulus: f64,
    /// Poisson's ratio.
    pub poisson_ratio: f64,
    /// Density (kg/m³).
    pub density: f64,
    /// Factor on Kalker's coefficients.
    pub creep_reduction: f64,
    /// Largest accepted interpenetration (m).
    pub max_penetration: f64,
    /// KP's virtual-penetration reduction factor.
    pub kp_epsilon: f64,
    /// Normal contact model.
    pub contact_model: ContactModel,
    /// Rigid slip.
    pub rigid_slip: RigidSlip,
    /// Tangential model.
    pub tangential_model: TangentialModel,
    /// Normal mode.
    pub normal_mode: LoadMode,
    /// ω mode.
    pub omega_mode: OmegaMode,
    /// FASTSIM traction bound.
    pub traction_bound: TractionBound,
    /// FASTSIM strips per patch.
    pub strips: usize,
    /// FASTSIM elements per strip.
    pub elements: usize,
    /// Local wear law.
    pub wear_law: WearLaw,
    /// Distance reading of the Tγ/A laws.
    pub wear_distance: WearDistance,
    /// Slip of the wear index.
    pub wear_slip: SlipSource,
    /// USFD boundary policy.
    pub usfd_policy: UsfdPolicy,
    /// Hardness of the wheel material (Pa), for Archard.
    pub hardness: f64,
    /// Factor on the wear increments (accelerated wear simulation; 1 = none).
    pub wear_scale: f64,
    /// Lateral profile coordinate y_p (m) of the wear grid's flange-side end.
    pub wear_grid_from: f64,
    /// Lateral profile coordinate y_p (m) of the wear grid's field-side end.
    pub wear_grid_to: f64,
    /// When the wear is applied to the profiles.
    pub profile_update: ProfileUpdate,
    /// Distance rolled between profile updates (m).
    pub profile_update_distance: f64,
    /// Depth added since the last update that triggers one (m).
    pub profile_update_depth: f64,
    /// Standard deviation of the Gaussian smoothing along the profile at an update (m).
    pub wear_smoothing: f64,
    /// Relative tolerance of the load solves (`loadTolerance`; see [`crate::model::SolveTolerances`]).
    pub load_tolerance: f64,
}

impl Default for Parameters {
    fn default() -> Self {
        let core = Settings::default();
        let track = Track::default();
        let ws = Wheelset::default();
        Parameters {
            wheel_profile: "LMA".to_string(),
            rail_profile: "CHN60".to_string(),
            wheel_profile_right: String::new(),
            rail_profile_right: String::new(),
            nominal_radius: ws.r0 * 1e-3,
            flange_back_spacing: ws.flange_back * 1e-3,
            gauge: track.gauge * 1e-3,
            gauge_measuring_depth: track.gauge_depth * 1e-3,
            rail_cant: track.cant,
            back_to_origin: ws.back_to_origin * 1e-3,
            youngs_modulus: core.elastic.e_mod * 1e6,
            poisson_ratio: core.elastic.nu,
            density: 7800.0,
            creep_reduction: core.creep_reduction,
            max_penetration: 0.002,
            kp_epsilon: core.kp_epsilon,
            contact_model: core.model,
            rigid_slip: core.rigid_slip,
            tangential_model: core.tangential,
            normal_mode: LoadMode::RigidWheelset,
            omega_mode: OmegaMode::Input,
            traction_bound: core.bound,
            strips: core.strips,
            elements: core.elements,
            wear_law: core.wear.law,
            wear_distance: core.wear.distance,
            wear_slip: core.wear.slip,
            usfd_policy: core.wear.usfd_policy,
            hardness: core.wear.hardness * 1e6,
            wear_scale: 1.0,
            wear_grid_from: core.wear_grid.y_from * 1e-3,
            wear_grid_to: core.wear_grid.y_to * 1e-3,
            profile_update: ProfileUpdate::None,
            profile_update_distance: 1e6,
            profile_update_depth: 1e-4,
            wear_smoothing: 0.002,
            load_tolerance: crate::model::SolveTolerances::DEFAULT.load,
        }
    }
}

/// The default state: the paper's case, 300 km/h, centred, pure rolling at r0, μ = 0.3,
/// 73.5 kN per wheel.
pub fn default_state() -> WrwState {
    let speed = 300.0 / 3.6;
    WrwState {
        speed,
        // the default nominalRadius (Parameters::default() would allocate its strings)
        omega: speed / (Wheelset::default().r0 * 1e-3),
        friction: 0.3,
        load: [73_500.0; 2],
        ..WrwState::default()
    }
}

/// Why an evaluation was refused.
#[derive(Debug, Clone, PartialEq)]
pub enum EvalError {
    /// An input is NaN or infinite.
    NotFinite {
        /// FMU variable name.
        name: &'static str,
        /// C API field name.
        c_name: &'static str,
        /// Its value.
        value: f64,
    },
    /// An input is outside its valid range.
    OutOfRange {
        /// FMU variable name.
        name: &'static str,
        /// C API field name.
        c_name: &'static str,
        /// Its value.
        value: f64,
        /// Range.
        range: (f64, f64),
    },
    /// A wheel is off its rail.
    Derailed {
        /// 0 left, 1 right.
        side: usize,
        /// What was found.
        why: String,
    },
}

impl EvalError {
    /// The message, naming inputs by their FMU names (`c` = false) or C API fields (`c` = true).
    pub fn message(&self, c: bool) -> String {
        match self {
            EvalError::NotFinite {
                name,
                c_name,
                value,
            } => format!(
                "input {} = {value} is not a finite number",
                if c { c_name } else { name }
            ),
            EvalError::OutOfRange {
                name,
                c_name,
                value,
                range,
            } => format!(
                "input {} = {value} lies outside its valid range [{}, {}]",
                if c { c_name } else { name },
                range.0,
                range.1
            ),
            EvalError::Derailed { side, why } => format!(
                "the {} wheel is derailed (not a wheel-on-rail contact state): {why}",
                ["left", "right"][*side]
            ),
        }
    }
}

/// Where the quasi-static solves start: the last solution (z in m, roll, ω, and the vertical
/// parts of the creep forces per wheel that the load solve converged to).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Guess {
    /// Wheelset z (m).
    pub z: f64,
    /// Roll (rad).
    pub roll: f64,
    /// ω (rad/s).
    pub omega: f64,
    /// The vertical parts of the creep forces of the left and right wheel (N): the start of the
    /// load solve's fixed-point iteration (the core's `Inputs::creep_vertical`).
    pub creep_vertical: [f64; 2],
    /// The rails' vertical displacements (m, left and right) of that solve: the next solve starts
    /// from the solution moved as the rails moved since ([`rail_pose_shift`]). The wheelset's z
    /// and roll inputs do not enter: in the load modes they are the cold start only, and a host
    /// may move them with its last solution (the vehicle run's hosts do), which a start that
    /// followed them would extrapolate.
    pub rail_z: [f64; 2],
    /// The load roots' derivative gains (the core's `Inputs::root_gain`).
    pub root_gain: [f64; 2],
    /// The loads (N), each wheel's stiffness (N/mm) and effective arm (mm) of that solve (the
    /// core's `Inputs::prev_loads`, `stiffness`, `arms`).
    pub loads: [f64; 2],
    /// See `loads`.
    pub stiffness: [f64; 2],
    /// See `loads`.
    pub arms: [f64; 2],
    /// The lateral input of that solve, [`lateral_input`] (m): the next solve's start moves by
    /// `slope` times its change.
    pub lateral: f64,
    /// The solution's z (m/m) and roll (rad/m) against the lateral input, a secant through the
    /// last two solves less what their loads' change moved (0 after a cold solve).
    pub slope: [f64; 2],
}

/// The lateral input the rigid wheelset's pose depends on beyond its loads: the wheelset's
/// lateral position relative to the mean of its rails' (m). Where the wheel and rail profiles
/// meet, and so how high the wheelset rides at its loads, follows it.
pub fn lateral_input(st: &WrwState) -> f64 {
    st.y - 0.5 * (st.rail[0].y + st.rail[1].y)
}

/// The rails' vertical displacements (m, left and right).
fn rail_heights(st: &WrwState) -> [f64; 2] {
    [st.rail[0].z, st.rail[1].z]
}

/// The move (dz in mm, droll in rad) of the rigid wheelset's pose that carries its wheels along
/// with their rails from the vertical displacements `then` to `now` (m, left and right): each
/// wheel moves by its rail's change, through [`pose_step`] with the effective arms `arms` (mm) of
/// the last solution, or as their mean without a roll where those arms do not separate the
/// wheels.
pub fn rail_pose_shift(now: [f64; 2], then: [f64; 2], arms: &[f64; 2]) -> (f64, f64) {
    // a rail that rises by Δ moves its wheel up by Δ: an approach of −Δ
    let d = [-1e3 * (now[0] - then[0]), -1e3 * (now[1] - then[1])];
    pose_step(&d, arms).unwrap_or((-0.5 * (d[0] + d[1]), 0.0))
}

/// The largest change of the lateral input over which the secant of [`Guess::slope`] is taken
/// and applied (m).
const SLOPE_REACH: f64 = 1e-3;

/// Shortest wear grid (m of lateral profile coordinate).
pub const MIN_WEAR_GRID_M: f64 = 0.001;

/// Check parameters against their ranges; the message names the parameter.
pub fn check_parameters(p: &Parameters) -> Result<(), String> {
    for d in REAL_PARAMS {
        let v = (d.get)(p);
        if !(v.is_finite() && v >= d.range.0 && v <= d.range.1) {
            return Err(format!(
                "parameter {} = {v} {} lies outside its valid range [{}, {}]",
                d.name, d.unit, d.range.0, d.range.1
            ));
        }
    }
    for d in INT_PARAMS {
        let v = (d.get)(p);
        if d.kind.is_some() {
            if v < 1 {
                return Err(format!("parameter {} has no valid value", d.name));
            }
        } else if v < d.range.0 || v > d.range.1 {
            return Err(format!(
                "parameter {} = {v} lies outside its valid range [{}, {}]",
                d.name, d.range.0, d.range.1
            ));
        }
    }
    if p.wheel_profile.trim().is_empty() || p.rail_profile.trim().is_empty() {
        return Err("parameters wheelProfile and railProfile must not be empty".to_string());
    }
    if p.wear_grid_to - p.wear_grid_from < MIN_WEAR_GRID_M {
        return Err(format!(
            "parameters wearGridFrom = {} m and wearGridTo = {} m: the wear grid needs wearGridFrom < wearGridTo by at least {MIN_WEAR_GRID_M} m",
            p.wear_grid_from, p.wear_grid_to
        ));
    }
    Ok(())
}

/// The model built from a parameter set, ready to evaluate states.
#[derive(Debug, Clone)]
pub struct Evaluator {
    params: Parameters,
    model: WheelsetModel,
    /// Wheel profile coordinate (mm) and angle (rad) of the steepest point of each wheel's flange.
    climb: [(f64, f64); 2],
    max_pen_mm: f64,
    /// The wheel profiles the parameters name (left, right in its own side frame): the wear grid
    /// stays on them when the model runs on other (worn) wheels.
    unworn: [Arc<Profile>; 2],
    /// Whether the model runs on other wheels than `unworn` ([`Evaluator::set_wheels`]).
    worn: bool,
}

fn load_profile(
    what: &str,
    spec: &str,
    kind: ProfileKind,
    dirs: &[&Path],
) -> Result<Arc<Profile>, String> {
    resolve_profile(spec.trim(), kind, dirs)
        .map(Arc::new)
        .map_err(|e| format!("parameter {what} = \"{spec}\": {e}"))
}

/// The wheel profile coordinate (mm) of the steepest point of the flange face: between it and the
/// flange tip (the highest point) the flange has climbed over the rail; and its angle (rad).
fn flange_climb_limit(p: &Profile) -> (f64, f64) {
    let tip = p
        .points()
        .iter()
        .fold((f64::NAN, f64::NEG_INFINITY), |best, q| {
            if q[1] > best.1 { (q[0], q[1]) } else { best }
        })
        .0;
    let (lo, hi) = p.y_range();
    let (a, b) = (tip.max(lo), 0.0f64.min(hi));
    let n = ((b - a) / 0.05).ceil().max(1.0) as usize;
    let mut best = (tip, 0.0f64);
    for k in 0..=n {
        let y = a + (b - a) * k as f64 / n as f64;
        let slope = -p.eval(y).dz; // the flange face rises toward negative y
        if slope.is_finite() && slope > best.1 {
            best = (y, slope);
        }
    }
    (best.0, best.1.atan())
}

impl Evaluator {
    /// Check the parameters, read the profiles (file names are looked up in `resources`) and
    /// place the wheelset on the track. The error names the parameter or file at fault.
    pub fn new(p: &Parameters, resources: Option<&Path>) -> Result<Self, String> {
        check_parameters(p)?;
        let dirs: Vec<&Path> = resources.into_iter().collect();
        let wheel = load_profile("wheelProfile", &p.wheel_profile, ProfileKind::Wheel, &dirs)?;
        let rail = load_profile("railProfile", &p.rail_profile, ProfileKind::Rail, &dirs)?;
        let right = |what: &str, spec: &str, kind| {
            if spec.trim().is_empty() {
                Ok(None)
            } else {
                load_profile(what, spec, kind, &dirs).map(Some)
            }
        };
        let wheel_r = right(
            "wheelProfileRight",
            &p.wheel_profile_right,
            ProfileKind::Wheel,
        )?;
        let rail_r = right("railProfileRight", &p.rail_profile_right, ProfileKind::Rail)?;
        let track = Track {
            gauge: p.gauge * 1e3,
            gauge_depth: p.gauge_measuring_depth * 1e3,
            cant: p.rail_cant,
        };
        let ws = Wheelset {
            flange_back: p.flange_back_spacing * 1e3,
            r0: p.nominal_radius * 1e3,
            back_to_origin: p.back_to_origin * 1e3,
        };
        let asm = Assembly::new(track, ws, wheel, rail, wheel_r, rail_r)
            .map_err(|e| format!("placing the wheelset on the track: {e}"))?;
        let settings = Settings {
            model: p.contact_model,
            rigid_slip: p.rigid_slip,
            tangential: p.tangential_model,
            elastic: Elastic::new(p.youngs_modulus * 1e-6, p.poisson_ratio),
            creep_reduction: p.creep_reduction,
            strips: p.strips,
            elements: p.elements,
            bound: p.traction_bound,
            kp_epsilon: p.kp_epsilon,
            wear: WearSettings {
                law: p.wear_law,
                distance: p.wear_distance,
                slip: p.wear_slip,
                density: p.density,
                hardness: p.hardness * 1e-6,
                usfd_policy: p.usfd_policy,
            },
            wear_grid: WearGridSpec {
                y_from: p.wear_grid_from * 1e3,
                y_to: p.wear_grid_to * 1e3,
                n: WEAR_POINTS,
            },
            wear_enabled: true,
            // the FMU and the C API expose no per-element distributions
            element_states: false,
            solve: crate::model::SolveTolerances::from_load(p.load_tolerance),
            ..Settings::default()
        };
        let unworn = [asm.sides[0].wheel.clone(), asm.sides[1].wheel.clone()];
        Ok(Evaluator {
            params: p.clone(),
            climb: [
                flange_climb_limit(&unworn[0]),
                flange_climb_limit(&unworn[1]),
            ],
            model: WheelsetModel::new(asm, settings),
            max_pen_mm: p.max_penetration * 1e3,
            unworn,
            worn: false,
        })
    }

    /// The wheel profiles the parameters name (left, right), on which the wear grid lies.
    pub fn unworn_wheels(&self) -> &[Arc<Profile>; 2] {
        &self.unworn
    }

    /// Whether the model runs on other wheels than the unworn ones.
    pub fn is_worn(&self) -> bool {
        self.worn
    }

    /// Rebuild the model on other wheel profiles (left, right; a profile update puts the worn
    /// wheels here) on the same rails, track, wheelset and settings; the wear grid stays on the
    /// unworn profiles, and the flange-climb check follows the new flanges. Passing the unworn
    /// wheels returns to the unworn model. On failure (the new wheels do not fit the track) the
    /// model is unchanged and the message says why. Allocates.
    pub fn set_wheels(&mut self, wheels: [Arc<Profile>; 2]) -> Result<(), String> {
        let worn =
            !(Arc::ptr_eq(&wheels[0], &self.unworn[0]) && Arc::ptr_eq(&wheels[1], &self.unworn[1]));
        let old = self.model.assembly();
        let rails = [old.sides[0].rail.clone(), old.sides[1].rail.clone()];
        let [left, right] = wheels;
        let climb = [flange_climb_limit(&left), flange_climb_limit(&right)];
        let asm = Assembly::new(
            old.track,
            old.wheelset,
            left,
            rails[0].clone(),
            Some(right),
            Some(rails[1].clone()),
        )
        .map_err(|e| {
            format!("placing the wheelset with the new wheel profiles on the track: {e}")
        })?;
        let mut model = WheelsetModel::new(asm, *self.model.settings());
        model.set_wear_reference(self.unworn.clone());
        self.model = model;
        self.climb = climb;
        self.worn = worn;
        Ok(())
    }

    /// Whether each evaluation computes the wear depth per revolution (on by default; the FMU
    /// always needs it). Off, the core skips the wear laws (the rigid slip on the contact trace
    /// is still mapped onto the grid): for callers that do not read the wear, and to measure its
    /// cost. Rebuilds the model (allocates).
    pub fn set_wear_enabled(&mut self, on: bool) {
        if self.model.settings().wear_enabled != on {
            let settings = Settings {
                wear_enabled: on,
                ..*self.model.settings()
            };
            let mut model = WheelsetModel::new(self.model.assembly().clone(), settings);
            model.set_wear_reference(self.unworn.clone());
            self.model = model;
        }
    }

    /// The parameters it was built from.
    pub fn params(&self) -> &Parameters {
        &self.params
    }

    /// The core model.
    pub fn model(&self) -> &WheelsetModel {
        &self.model
    }

    /// Where the next evaluation's quasi-static solves start after `r`, the result of evaluating
    /// `st` (or `None` if `r` did not converge: a start from the inputs is better).
    ///
    /// `prev` is the warm start the evaluation started from: with it the pose's slope against
    /// the lateral input is taken ([`Guess::slope`]), so that a wheelset that moves sideways starts
    /// its next solve where the pose will be, and its first evaluation meets the loads.
    pub fn guess_after(&self, st: &WrwState, r: &WrwResult, prev: Option<&Guess>) -> Option<Guess> {
        let lateral = lateral_input(st);
        let w = &self.model.result().wheels;
        let slope = match prev {
            Some(p) if self.model.settings().normal_model().warm_load_start => {
                let dq = lateral - p.lateral;
                if dq.abs() > 1e-10 && dq.abs() <= SLOPE_REACH {
                    // what the loads' change moved (the core's warm start), mm and rad
                    let (lz, lr) = load_pose_shift(&st.load, &p.loads, &p.stiffness, &p.arms)
                        .unwrap_or((0.0, 0.0));
                    // and what the rails' motion moved
                    let (rz, rr) = rail_pose_shift(rail_heights(st), p.rail_z, &p.arms);
                    let sz = ((r.solved_z - p.z) - 1e-3 * (rz + lz)) / dq;
                    let sr = ((r.solved_roll - p.roll) - (rr + lr)) / dq;
                    if sz.is_finite() && sr.is_finite() && sz.abs() <= 1.0 && sr.abs() <= 10.0 {
                        [sz, sr]
                    } else {
                        [0.0; 2]
                    }
                } else {
                    p.slope
                }
            }
            _ => [0.0; 2],
        };
        (r.status & STATUS_NOT_CONVERGED == 0).then_some(Guess {
            z: r.solved_z,
            roll: r.solved_roll,
            omega: r.solved_omega,
            creep_vertical: self.creep_vertical(),
            rail_z: rail_heights(st),
            root_gain: {
                let w = &self.model.result().wheels;
                [w[0].root_gain, w[1].root_gain]
            },
            loads: st.load,
            stiffness: {
                let w = &self.model.result().wheels;
                [w[0].stiffness, w[1].stiffness]
            },
            arms: [w[0].arm, w[1].arm],
            lateral,
            slope,
        })
    }

    /// Change the load solves' tolerances (see [`crate::model::SolveTolerances`]).
    pub fn set_solve_tolerances(&mut self, t: crate::model::SolveTolerances) {
        self.model.set_solve_tolerances(t);
    }

    /// The vertical parts of the creep forces (N, left and right) that the last evaluation's
    /// load solve converged to: with its z, roll and ω, the [`Guess`] of the next evaluation.
    pub fn creep_vertical(&self) -> [f64; 2] {
        let w = &self.model.result().wheels;
        [w[0].creep_vertical, w[1].creep_vertical]
    }

    /// Check the inputs, solve, check for derailment. `guess` starts the quasi-static solves
    /// (z, roll in the prescribed-load mode, ω in free rolling); `None` starts from the state.
    /// Allocates nothing unless it fails.
    ///
    /// With Hertz the load solve does not use the guess (z, roll and the creep forces' vertical
    /// parts start from the state; ω, whose root is unique, still starts from the guess): its single contact
    /// point jumps where the gap is flat or a second point appears, and there the load equations
    /// have two roots (one contact point or the other) or none (the iteration on the creep forces'
    /// vertical parts cycles); a warm start would pick the root the previous step was near, so
    /// that the result would depend on the path (the sweep direction). Started from the inputs, the
    /// result is a function of the inputs (at 1.9 × the instructions of a warm Hertz load step). KP and RNHM
    /// are continuous, their root unique: their warm start only saves iterations (up and down
    /// sweeps agree with cold solves to 1e-4 N, `tests/fmi_statuses.rs`).
    pub fn evaluate(
        &mut self,
        st: &WrwState,
        guess: Option<Guess>,
    ) -> Result<WrwResult, EvalError> {
        for d in INPUTS {
            let v = (d.get)(st);
            if !v.is_finite() {
                return Err(EvalError::NotFinite {
                    name: d.name,
                    c_name: d.c_name,
                    value: v,
                });
            }
            if v < d.range.0 || v > d.range.1 {
                return Err(EvalError::OutOfRange {
                    name: d.name,
                    c_name: d.c_name,
                    value: v,
                    range: d.range,
                });
            }
        }
        let mut extra = 0;
        let mut loads = st.load;
        for l in loads.iter_mut() {
            if *l < 0.0 {
                *l = 0.0;
                extra |= STATUS_CLAMPED;
            }
        }
        let mode = self.params.normal_mode;
        let omega_mode = self.params.omega_mode;
        let mut pose = Pose {
            y: st.y * 1e3,
            z: st.z * 1e3,
            roll: st.roll,
            yaw: st.yaw,
        };
        let mut omega = st.omega;
        // Hertz: the load solve starts from the inputs (see above); ω's root is unique
        let warm_load = self.model.settings().normal_model().warm_load_start;
        if let Some(g) = guess {
            if warm_load && mode == LoadMode::RigidWheelset && g.z.is_finite() && g.roll.is_finite()
            {
                // the last solution, moved with the rails since and by the pose's slope against
                // the lateral input (the loads' change moves it in the core)
                let dq = lateral_input(st) - g.lateral;
                let dq = if dq.abs() <= SLOPE_REACH { dq } else { 0.0 };
                let (rz, rr) = rail_pose_shift(rail_heights(st), g.rail_z, &g.arms);
                let (dz, droll) = (1e-3 * rz + g.slope[0] * dq, rr + g.slope[1] * dq);
                let (dz, droll) = if dz.is_finite() && droll.is_finite() {
                    (dz, droll)
                } else {
                    (0.0, 0.0)
                };
                pose.z = (g.z + dz) * 1e3;
                pose.roll = g.roll + droll;
            }
            if omega_mode == OmegaMode::FreeRolling && g.omega.is_finite() {
                omega = g.omega;
            }
        }
        let rail = |r: &super::si::WrwRail| RailDisplacement {
            y: r.y * 1e3,
            z: r.z * 1e3,
            roll: r.roll,
        };
        let rail_v = |r: &super::si::WrwRail| RailVelocity {
            vy: r.vy * 1e3,
            vz: r.vz * 1e3,
            roll_rate: r.roll_rate,
        };
        let inp = Inputs {
            pose,
            kin: Kinematics {
                speed: st.speed * 1e3,
                vy: st.vy * 1e3,
                vz: st.vz * 1e3,
                roll_rate: st.roll_rate,
                yaw_rate: st.yaw_rate,
                omega,
                curvature: st.curvature * 1e-3,
            },
            friction: st.friction,
            loads,
            rails: [rail(&st.rail[0]), rail(&st.rail[1])],
            rail_velocities: [rail_v(&st.rail[0]), rail_v(&st.rail[1])],
            // the warm start of the load solves: the previous solution's creep-force parts
            creep_vertical: guess
                .filter(|_| warm_load)
                .map_or([0.0; 2], |g| g.creep_vertical),
            root_gain: guess
                .filter(|_| warm_load)
                .map_or([1.0; 2], |g| g.root_gain),
            prev_loads: guess.map_or([0.0; 2], |g| g.loads),
            stiffness: guess
                .filter(|_| warm_load && mode == LoadMode::RigidWheelset)
                .map_or([0.0; 2], |g| g.stiffness),
            arms: guess.map_or([0.0; 2], |g| g.arms),
        };
        if inp.kin.speed.abs() < V_REG_MM_S {
            extra |= STATUS_LOW_SPEED;
        }
        self.model.solve(&inp, mode, omega_mode);
        let r = self.model.result();
        for (i, w) in r.wheels.iter().enumerate() {
            if self.model.geometry()[i].at_profile_end {
                return Err(EvalError::Derailed {
                    side: i,
                    why: "its closest point to the rail lies at the end of a profile: the wheel is beyond its rail".to_string(),
                });
            }
            if mode != LoadMode::Penetration && loads[i] >= crate::model::MIN_WHEEL_LOAD && w.n == 0
            {
                return Err(EvalError::Derailed {
                    side: i,
                    why: format!(
                        "it has no contact with its rail to carry its load of {} N",
                        loads[i]
                    ),
                });
            }
            for p in w.patches() {
                let (y_steep, angle) = self.climb[i];
                if p.geo.y_wheel < y_steep {
                    return Err(EvalError::Derailed {
                        side: i,
                        why: format!(
                            "its contact point on the wheel (yWheel = {:.4} m) lies beyond the steepest point of the flange (yWheel = {:.4} m, {:.1}°): the flange has climbed onto the rail",
                            p.geo.y_wheel * 1e-3,
                            y_steep * 1e-3,
                            angle.to_degrees()
                        ),
                    });
                }
                if p.approach > self.max_pen_mm {
                    return Err(EvalError::Derailed {
                        side: i,
                        why: format!(
                            "wheel and rail interpenetrate by {:.4} m at yWheel = {:.4} m, more than maxPenetration = {} m",
                            p.approach * 1e-3,
                            p.geo.y_wheel * 1e-3,
                            self.max_pen_mm * 1e-3
                        ),
                    });
                }
            }
        }
        Ok(WrwResult::from_core(r, extra))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every field of `WrwState` is an input (an evaluation starts from `WrwState::default()`).
    #[test]
    fn every_state_field_is_an_input() {
        assert_eq!(INPUTS.len() * 8, std::mem::size_of::<WrwState>());
        let mut st = WrwState::default();
        for (k, d) in INPUTS.iter().enumerate() {
            (d.set)(&mut st, k as f64 + 1.0);
        }
        for (k, d) in INPUTS.iter().enumerate() {
            assert_eq!((d.get)(&st), k as f64 + 1.0, "{} shares a field", d.name);
        }
        assert_eq!(default_state().omega, default_state().speed / 0.43);
    }

    /// The wear parameters reach the core's settings, and the grid has the FMU's size.
    #[test]
    fn the_wear_parameters_reach_the_core() {
        let core = Settings::default();
        assert_eq!(
            core.wear_grid.n, WEAR_POINTS,
            "the FMU's grid is the core's default"
        );
        let p = Parameters {
            wear_law: WearLaw::Archard,
            wear_distance: WearDistance::Slid,
            wear_slip: SlipSource::Rigid,
            usfd_policy: UsfdPolicy::AsPublished,
            hardness: 3.1e9,
            density: 7000.0,
            wear_grid_from: -0.03,
            wear_grid_to: 0.04,
            ..Parameters::default()
        };
        let ev = Evaluator::new(&p, None).unwrap();
        let s = ev.model().settings();
        assert_eq!(
            s.wear,
            WearSettings {
                law: WearLaw::Archard,
                distance: WearDistance::Slid,
                slip: SlipSource::Rigid,
                density: 7000.0,
                hardness: 3100.0,
                usfd_policy: UsfdPolicy::AsPublished,
            }
        );
        assert_eq!((s.wear_grid.y_from, s.wear_grid.y_to), (-30.0, 40.0));
        assert!(s.wear_enabled);
        // the defaults are the core's
        let d = Evaluator::new(&Parameters::default(), None).unwrap();
        assert_eq!(d.model().settings().wear, core.wear);
        assert_eq!(d.model().settings().wear_grid, core.wear_grid);
        // a grid with its ends swapped is refused, naming both
        let bad = Parameters {
            wear_grid_from: 0.02,
            wear_grid_to: -0.02,
            ..Parameters::default()
        };
        let e = check_parameters(&bad).unwrap_err();
        assert!(
            e.contains("wearGridFrom") && e.contains("wearGridTo"),
            "{e}"
        );
    }

    /// Rebuilt on other wheels the grid stays on the unworn ones; back on them, the model equals
    /// the unworn one.
    #[test]
    fn set_wheels_keeps_the_grid_on_the_unworn_wheels() {
        let mut ev = Evaluator::new(&Parameters::default(), None).unwrap();
        let grid0 = ev.model().wear_grid(0).clone();
        let st = default_state();
        let r0 = ev.evaluate(&st, None).unwrap();
        let s1002 = Arc::new(crate::profile::builtin::s1002());
        ev.set_wheels([s1002.clone(), s1002]).unwrap();
        assert!(ev.is_worn());
        assert_eq!(*ev.model().wear_grid(0), grid0);
        let r1 = ev.evaluate(&st, None).unwrap();
        assert_ne!(r1, r0);
        let unworn = ev.unworn_wheels().clone();
        ev.set_wheels(unworn).unwrap();
        assert!(!ev.is_worn());
        assert_eq!(ev.evaluate(&st, None).unwrap(), r0);
    }
}
