//! The FMU's one variable table: every variable's name, value reference, type, causality,
//! variability, unit, start value, range and description. `modelDescription/WheelRailWear_fmi2.xml`,
//! the FMU's `modelDescription.xml`, its `documentation/index.html` and `docs/fmu.md`'s variable
//! list are made from it; the instance reads and writes its values through it; the C API checks
//! its inputs against the same ranges.
//!
//! # Value references
//! Unique over all types, in blocks that leave room to grow without renumbering:
//!
//! | block | what |
//! |---|---|
//! | 1–39 | Real parameters |
//! | 40–59 | Real constants |
//! | 100–199 | Real inputs |
//! | 200–299 | Real outputs of the wheelset (`distance`, `solved.*`) |
//! | 1000 + 1000·s + q | Real outputs of wheel s (0 left, 1 right), q < 100 |
//! | 1000 + 1000·s + 100·k + q | Real outputs of patch k = 1, 2 of wheel s, q < 100 |
//! | 10000 + 10000·s + 1000·a + i | Real arrays of wheel s on its wear grid, element i = 1 … [`WEAR_POINTS`] (i < 1000); a = 0 the grid (`wearGrid[i]`, `wearGridRight[i]`), 1 `S.wearIncrement[i]`, 2 `S.wearDepth[i]`, 3 `S.wornProfileY[i]`, 4 `S.wornProfileZ[i]`, 5 `S.rigidSlipLong[i]` ([`WearArray`]) |
//! | 3001–3099, 3101–3199 | Integer parameters, Enumeration parameters |
//! | 3201–3299 | Integer outputs |
//! | 4001–4099 | String parameters |
//!
//! The wheel blocks 1000 + 1000·s + 300 … 999 are free; the arrays' a = 6 … 9 too.
//!
//! A new output quantity is one line in [`WHEEL_OUTPUTS`], [`WHEEL_WEAR_OUTPUTS`],
//! [`PATCH_OUTPUTS`] or [`WEAR_ARRAYS`] (with the next free `q` or `a`); a new parameter one line
//! in [`REAL_PARAMS`] and a field in [`Parameters`].
//!
//! # Arrays
//! FMI 2.0 has no arrays of variable size: the wear grid has the structural constant
//! [`WEAR_POINTS`] points, and an array is that many scalar variables named `S.wearDepth[1]` …
//! `S.wearDepth[201]` (1-based, the structured naming convention), consecutive in the table.
#![deny(unsafe_code)]

use super::config::{self, EnumKind, Parameters};
use super::si::{WrwPatch, WrwResult, WrwState, WrwWheel};
use crate::tangential::creepage::V_REG_MM_S;
use crate::wear::WearSummary;

/// FMI causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// A parameter the importer may set before initialisation.
    Parameter,
    /// An input, set before each step.
    Input,
    /// An output.
    Output,
    /// Computed from the parameters in initialisation, fixed afterwards (the wear grid).
    CalculatedParameter,
    /// A local variable (here: documented constants).
    Local,
}

impl Causality {
    /// The XML attribute value.
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Local => "local",
        }
    }
}

/// FMI variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// Never changes.
    Constant,
    /// Fixed after initialisation.
    Fixed,
    /// Changes only at communication points (Integer outputs).
    Discrete,
    /// Changes at every communication point (Real inputs and outputs).
    Continuous,
}

impl Variability {
    /// The XML attribute value.
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// The type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    /// fmi2Real.
    Real,
    /// fmi2Integer.
    Integer,
    /// An Enumeration (read and written as fmi2Integer).
    Enumeration(EnumKind),
    /// fmi2String.
    String,
}

/// A start value.
#[derive(Debug, Clone, PartialEq)]
pub enum Start {
    /// Real or its default.
    Real(f64),
    /// Integer or Enumeration.
    Integer(i32),
    /// String.
    String(String),
}

/// What an unknown (an output or a calculated parameter) depends on: the ModelStructure (see
/// [`crate::fmu::description`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dependence {
    /// Not an unknown: a parameter, an input, a constant.
    Known,
    /// Evaluated from the inputs at the communication point (direct feedthrough), like the
    /// forces; initially also on the contact's parameters.
    Inputs,
    /// As [`Dependence::Inputs`], and initially on the wear grid's placement too (the rigid slip
    /// on the contact trace, given on the grid).
    InputsAndGrid,
    /// Changes only in `fmi2DoStep`: the sum over the steps already taken (`distance`, the
    /// accumulated wear); no input at a communication point, and zero at the start.
    Steps,
    /// As [`Dependence::Steps`], but starting from the unworn grid points (the worn profile):
    /// initially on the wheel profiles and the grid's placement.
    StepsFromGrid,
    /// Fixed by the parameters (the wear grid): the wheel profiles and the grid's placement.
    Grid,
}

impl Dependence {
    /// Whether the value is evaluated from the inputs at the communication point.
    pub fn feedthrough(self) -> bool {
        matches!(self, Dependence::Inputs | Dependence::InputsAndGrid)
    }
}

/// One row of the table.
#[derive(Debug, Clone, PartialEq)]
pub struct Var {
    /// The FMI name.
    pub name: String,
    /// Value reference.
    pub vr: u32,
    /// Type.
    pub ty: VarType,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// Unit (a name of the UnitDefinitions), Real only.
    pub unit: Option<&'static str>,
    /// Start value (parameters, inputs, constants).
    pub start: Option<Start>,
    /// Smallest valid value.
    pub min: Option<f64>,
    /// Largest valid value.
    pub max: Option<f64>,
    /// What it is.
    pub description: String,
    /// What it depends on, if it is an unknown.
    pub dependence: Dependence,
    /// What it acts on, if it is a parameter.
    pub acts: Option<Acts>,
}

/// What a parameter acts on: which unknowns depend on it initially (the ModelStructure's
/// InitialUnknowns, `crate::fmu::description::Dependencies`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Acts {
    /// The contact: every evaluated output.
    Contact,
    /// The contact and the wear grid's placement on the wheel (the wheel profiles).
    ContactAndGrid,
    /// The wear grid's placement only (its ends on the profile).
    Grid,
    /// The wear model only: at the start the contact runs on the unworn wheels whatever it is;
    /// only a later profile update makes the contact depend on it.
    Wear,
    /// Nothing: it refuses states, but does not change an accepted one (`maxPenetration`).
    Nothing,
}

impl Acts {
    /// Whether the evaluated outputs depend on it initially.
    pub fn contact(self) -> bool {
        matches!(self, Acts::Contact | Acts::ContactAndGrid)
    }
    /// Whether the wear grid's placement depends on it.
    pub fn grid(self) -> bool {
        matches!(self, Acts::ContactAndGrid | Acts::Grid)
    }
}

/// A Real parameter: a field of [`Parameters`].
pub struct RealParam {
    /// Name.
    pub name: &'static str,
    /// Value reference.
    pub vr: u32,
    /// What it acts on (its outputs' initial dependencies follow from it).
    pub acts: Acts,
    /// Unit.
    pub unit: &'static str,
    /// Valid range (inclusive).
    pub range: (f64, f64),
    /// Description.
    pub description: &'static str,
    /// Read the field.
    pub get: fn(&Parameters) -> f64,
    /// Write the field.
    pub set: fn(&mut Parameters, f64),
}

/// An Integer or Enumeration parameter (Enumerations are 1-based item numbers).
pub struct IntParam {
    /// Name.
    pub name: &'static str,
    /// Value reference.
    pub vr: u32,
    /// What it acts on (its outputs' initial dependencies follow from it).
    pub acts: Acts,
    /// `Some` for an Enumeration.
    pub kind: Option<EnumKind>,
    /// Valid range of an Integer (Enumerations: 1…items).
    pub range: (i32, i32),
    /// Description.
    pub description: &'static str,
    /// Read the field.
    pub get: fn(&Parameters) -> i32,
    /// Write the field; `false` if the value is not valid.
    pub set: fn(&mut Parameters, i32) -> bool,
}

/// A String parameter.
pub struct StrParam {
    /// Name.
    pub name: &'static str,
    /// Value reference.
    pub vr: u32,
    /// What it acts on (its outputs' initial dependencies follow from it).
    pub acts: Acts,
    /// Description.
    pub description: &'static str,
    /// Read the field.
    pub get: fn(&Parameters) -> &str,
    /// Write the field.
    pub set: fn(&mut Parameters, String),
}

/// A Real input: a field of [`WrwState`].
pub struct InputDef {
    /// Name.
    pub name: &'static str,
    /// The field's name in the C API's `WrwState`.
    pub c_name: &'static str,
    /// Value reference.
    pub vr: u32,
    /// Unit.
    pub unit: &'static str,
    /// Valid range (inclusive): outside it an evaluation is refused.
    pub range: (f64, f64),
    /// Description.
    pub description: &'static str,
    /// Read the field.
    pub get: fn(&WrwState) -> f64,
    /// Write the field.
    pub set: fn(&mut WrwState, f64),
}

/// A Real output of the wheelset, read from the result.
pub struct WheelsetOutput {
    /// Name.
    pub name: &'static str,
    /// Value reference.
    pub vr: u32,
    /// Unit.
    pub unit: &'static str,
    /// Documented range (min, max): an evaluation or step that takes the output outside it is
    /// refused (the state lies beyond the model's validity).
    pub range: (f64, f64),
    /// Description.
    pub description: &'static str,
    /// Read it.
    pub get: fn(&WrwResult) -> f64,
}

/// A Real output row of each wheel or each of its patches, read from `T` (the wheel's result, a
/// patch's, or the wheel's wear summary).
pub struct SideOutput<T> {
    /// The name after `left.` / `right.` (a patch's: after `S.pk.`).
    pub suffix: &'static str,
    /// Offset q in the wheel's (the patch's) value-reference block.
    pub q: u32,
    /// Unit.
    pub unit: &'static str,
    /// Documented range (min, max): an evaluation or step that takes the output outside it is
    /// refused (the state lies beyond the model's validity).
    pub range: (f64, f64),
    /// Description.
    pub description: &'static str,
    /// Read it.
    pub get: fn(&T) -> f64,
}

/// A Real output of each wheel (`left.SUFFIX`, `right.SUFFIX`).
pub type WheelOutput = SideOutput<WrwWheel>;
/// A Real output of each tracked patch (`left.p1.SUFFIX` …).
pub type PatchOutput = SideOutput<WrwPatch>;
/// A Real output of each wheel derived from its accumulated wear (`left.SUFFIX`, `right.SUFFIX`).
pub type WheelWearOutput = SideOutput<WearSummary>;

/// The arrays of a wheel on its wear grid: the `a` of their value-reference block.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WearArray {
    /// The grid: lateral profile coordinate y_p of each point (`wearGrid`, `wearGridRight`).
    Grid = 0,
    /// The wear depth added by the last step.
    Increment = 1,
    /// The wear depth accumulated since the start.
    Depth = 2,
    /// The worn profile's points, lateral coordinate.
    ProfileY = 3,
    /// The worn profile's points, vertical coordinate.
    ProfileZ = 4,
    /// The longitudinal rigid slip on the contact trace.
    RigidSlip = 5,
}

impl WearArray {
    /// Every array, in block order.
    pub const ALL: [WearArray; 6] = [
        WearArray::Grid,
        WearArray::Increment,
        WearArray::Depth,
        WearArray::ProfileY,
        WearArray::ProfileZ,
        WearArray::RigidSlip,
    ];
}

/// An array output of each wheel on its wear grid (`left.SUFFIX[i]`, `right.SUFFIX[i]`).
pub struct ArrayOutput {
    /// Which array (its block).
    pub array: WearArray,
    /// The name after `left.` / `right.`, before `[i]`.
    pub suffix: &'static str,
    /// Unit.
    pub unit: &'static str,
    /// Documented range (min, max): an evaluation or step that takes the output outside it is
    /// refused (the state lies beyond the model's validity).
    pub range: (f64, f64),
    /// Description (of each element).
    pub description: &'static str,
    /// What it depends on.
    pub dependence: Dependence,
}

/// Points of the wear grid along each wheel profile, uniform in arc length: a structural constant
/// (FMI 2.0 has no variable array sizes), the core's default `WearGridSpec::default().n`.
pub const WEAR_POINTS: usize = 201;

/// Names of the grid arrays of the left and right wheel.
pub const GRID_NAMES: [&str; 2] = ["wearGrid", "wearGridRight"];

/// Patches per wheel that the FMU reports individually (the totals count every patch).
pub const FMU_PATCHES: usize = 2;
/// Wheel names, in value-reference order.
pub const SIDES: [&str; 2] = ["left", "right"];

/// Value reference of `distance`.
pub const VR_DISTANCE: u32 = 200;
/// Value reference of the input `speed` (the distance and the wear accumulate with it).
pub const VR_SPEED: u32 = 100;
/// Value reference of the constant `creepRegularisationSpeed`.
pub const VR_REG_SPEED: u32 = 40;
/// Value references of `left.patches`, `right.patches`.
pub const VR_PATCHES: [u32; 2] = [3201, 3202];
/// Value reference of `status`.
pub const VR_STATUS: u32 = 3203;
/// Value reference of `profileUpdates`.
pub const VR_PROFILE_UPDATES: u32 = 3204;
/// One past the largest Real value reference.
pub const REAL_VR_END: u32 = 30000;
/// First Integer/Enumeration value reference; one past the last.
pub const INT_VR: (u32, u32) = (3000, 3300);
/// First String value reference; one past the last.
pub const STR_VR: (u32, u32) = (4000, 4100);

/// Value reference of output q of wheel s.
pub const fn wheel_vr(s: usize, q: u32) -> u32 {
    1000 + 1000 * s as u32 + q
}

/// Value reference of output q of patch k (1-based) of wheel s.
pub const fn patch_vr(s: usize, k: usize, q: u32) -> u32 {
    1000 + 1000 * s as u32 + 100 * k as u32 + q
}

/// Value reference of element i (1-based) of array `a` of wheel s.
pub const fn array_vr(s: usize, a: WearArray, i: usize) -> u32 {
    10000 + 10000 * s as u32 + 1000 * a as u32 + i as u32
}

const _: () = assert!(
    WEAR_POINTS < 1000,
    "the array blocks hold at most 999 elements"
);

/// The String parameters.
pub const STR_PARAMS: &[StrParam] = &[
    StrParam {
        name: "wheelProfile",
        vr: 4001,
        acts: Acts::ContactAndGrid,
        description: "Wheel profile (left; the right too when wheelProfileRight is empty): a built-in name (LMA, S1002), a file in the FMU's resources/ folder, or an absolute path (text/CSV, Simpack .prw, MiniProf .whl/.ban)",
        get: |p| &p.wheel_profile,
        set: |p, v| p.wheel_profile = v,
    },
    StrParam {
        name: "railProfile",
        vr: 4002,
        acts: Acts::Contact,
        description: "Rail profile (left; the right too when railProfileRight is empty), uncanted: a built-in name (CHN60, 60E1), a file in resources/, or an absolute path (text/CSV, Simpack .prr, MiniProf .ban)",
        get: |p| &p.rail_profile,
        set: |p, v| p.rail_profile = v,
    },
    StrParam {
        name: "wheelProfileRight",
        vr: 4003,
        acts: Acts::ContactAndGrid,
        description: "Right wheel profile as wheelProfile; empty = the mirror image of the left one",
        get: |p| &p.wheel_profile_right,
        set: |p, v| p.wheel_profile_right = v,
    },
    StrParam {
        name: "railProfileRight",
        vr: 4004,
        acts: Acts::Contact,
        description: "Right rail profile as railProfile; empty = the mirror image of the left one",
        get: |p| &p.rail_profile_right,
        set: |p, v| p.rail_profile_right = v,
    },
];

/// The Real parameters.
pub const REAL_PARAMS: &[RealParam] = &[
    RealParam {
        name: "nominalRadius",
        vr: 1,
        acts: Acts::Contact,
        unit: "m",
        range: (0.1, 1.0),
        description: "Nominal rolling radius r0 at the wheel profile's origin (CRH2: 0.43 m, 860 mm new wheels)",
        get: |p| p.nominal_radius,
        set: |p, v| p.nominal_radius = v,
    },
    RealParam {
        name: "flangeBackSpacing",
        vr: 2,
        acts: Acts::Contact,
        unit: "m",
        range: (0.4, 2.4),
        description: "Distance between the back faces of the two wheels (LMA/CRH: 1.353 m, S1002 benchmark: 1.360 m)",
        get: |p| p.flange_back_spacing,
        set: |p, v| p.flange_back_spacing = v,
    },
    RealParam {
        name: "gauge",
        vr: 3,
        acts: Acts::Contact,
        unit: "m",
        range: (0.5, 2.5),
        description: "Track gauge between the rails' gauge points",
        get: |p| p.gauge,
        set: |p, v| p.gauge = v,
    },
    RealParam {
        name: "gaugeMeasuringDepth",
        vr: 4,
        acts: Acts::Contact,
        unit: "m",
        range: (0.0, 0.04),
        description: "Depth below the top of the rail at which the gauge is measured (China 0.016 m, Europe 0.014 m)",
        get: |p| p.gauge_measuring_depth,
        set: |p, v| p.gauge_measuring_depth = v,
    },
    RealParam {
        name: "railCant",
        vr: 5,
        acts: Acts::Contact,
        unit: "1",
        range: (-0.2, 0.2),
        description: "Rail inclination as a tangent (1:40 = 0.025), the top tilting toward the track centre; 0 for an already canted rail file",
        get: |p| p.rail_cant,
        set: |p, v| p.rail_cant = v,
    },
    RealParam {
        name: "profileOriginOffset",
        vr: 6,
        acts: Acts::Contact,
        unit: "m",
        range: (0.0, 0.2),
        description: "Lateral distance from a wheel's back face to its profile origin, the nominal rolling circle (LMA, S1002: 0.07 m)",
        get: |p| p.back_to_origin,
        set: |p, v| p.back_to_origin = v,
    },
    RealParam {
        name: "youngsModulus",
        vr: 7,
        acts: Acts::Contact,
        unit: "Pa",
        range: (1e9, 1e12),
        description: "Young's modulus E of wheel and rail",
        get: |p| p.youngs_modulus,
        set: |p, v| p.youngs_modulus = v,
    },
    RealParam {
        name: "poissonRatio",
        vr: 8,
        acts: Acts::Contact,
        unit: "1",
        range: (0.0, 0.49),
        description: "Poisson's ratio of wheel and rail",
        get: |p| p.poisson_ratio,
        set: |p, v| p.poisson_ratio = v,
    },
    RealParam {
        name: "density",
        vr: 9,
        acts: Acts::Wear,
        unit: "kg/m3",
        range: (1000.0, 20000.0),
        description: "Density of the wheel material: converts the Tγ/A wear laws' mass loss into depth, and the worn depth into the worn mass S.wornMass",
        get: |p| p.density,
        set: |p, v| p.density = v,
    },
    RealParam {
        name: "creepReduction",
        vr: 10,
        acts: Acts::Contact,
        unit: "1",
        range: (0.01, 1.0),
        description: "Factor on Kalker's creep coefficients (1 = none; 0.3–0.7 for real, contaminated surfaces)",
        get: |p| p.creep_reduction,
        set: |p, v| p.creep_reduction = v,
    },
    RealParam {
        name: "maxPenetration",
        vr: 11,
        acts: Acts::Nothing,
        unit: "m",
        range: (1e-5, 0.05),
        description: "Largest normal interpenetration of wheel and rail accepted at a patch; beyond it the pose is refused as not a contact state (derailed, or a wrong ws.z)",
        get: |p| p.max_penetration,
        set: |p, v| p.max_penetration = v,
    },
    RealParam {
        name: "kpEpsilon",
        vr: 12,
        acts: Acts::Contact,
        unit: "1",
        range: (0.1, 1.0),
        description: "Kik-Piotrowski's constant virtual-penetration reduction factor (contactModel = KP; RNHM replaces it by its geometry-dependent factor)",
        get: |p| p.kp_epsilon,
        set: |p, v| p.kp_epsilon = v,
    },
    RealParam {
        name: "hardness",
        vr: 13,
        acts: Acts::Wear,
        unit: "Pa",
        range: (1e8, 1e10),
        description: "Hardness H of the wheel material for the Archard wear law: depth K·p·s_slid/H (wheel steel ≈ 290 HB ≈ 2.8 GPa; an assumption)",
        get: |p| p.hardness,
        set: |p, v| p.hardness = v,
    },
    RealParam {
        name: "wearScale",
        vr: 14,
        acts: Acts::Wear,
        unit: "1",
        range: (0.0, 1e9),
        description: "Factor on the wear increments, for accelerated wear simulation: a step of length h adds the wear of wearScale × the revolutions turned in h (1 = physical; 0 = no wear accumulates)",
        get: |p| p.wear_scale,
        set: |p, v| p.wear_scale = v,
    },
    RealParam {
        name: "wearGridFrom",
        vr: 15,
        acts: Acts::Grid,
        unit: "m",
        range: (-0.1, 0.1),
        description: "Flange-side end of the wear grid: the lateral profile coordinate y_p of its first point on each (unworn) wheel profile, clamped to the profile (the default −0.06 m lies past the flange top of LMA and S1002)",
        get: |p| p.wear_grid_from,
        set: |p, v| p.wear_grid_from = v,
    },
    RealParam {
        name: "wearGridTo",
        vr: 16,
        acts: Acts::Grid,
        unit: "m",
        range: (-0.1, 0.1),
        description: "Field-side end of the wear grid: the lateral profile coordinate y_p of its last point, clamped to the profile; the points lie uniform in arc length between the two ends",
        get: |p| p.wear_grid_to,
        set: |p, v| p.wear_grid_to = v,
    },
    RealParam {
        name: "profileUpdateDistance",
        vr: 17,
        acts: Acts::Wear,
        unit: "m",
        range: (1.0, 1e12),
        description: "profileUpdate = distance: the distance rolled (the sum of |speed|·h) between two profile updates",
        get: |p| p.profile_update_distance,
        set: |p, v| p.profile_update_distance = v,
    },
    RealParam {
        name: "profileUpdateDepth",
        vr: 18,
        acts: Acts::Wear,
        unit: "m",
        range: (1e-7, 0.01),
        description: "profileUpdate = depth: the wear depth added since the last update at any grid point of either wheel that triggers an update",
        get: |p| p.profile_update_depth,
        set: |p, v| p.profile_update_depth = v,
    },
    RealParam {
        name: "wearSmoothing",
        vr: 19,
        acts: Acts::Wear,
        unit: "m",
        range: (0.0, 0.05),
        description: "Standard deviation σ of the Gaussian with which the accumulated depth is smoothed along the profile (arc length) when a profile update applies it (0 = none)",
        get: |p| p.wear_smoothing,
        set: |p, v| p.wear_smoothing = v,
    },
    RealParam {
        name: "loadTolerance",
        vr: 20,
        acts: Acts::Contact,
        unit: "1",
        range: (1e-12, 1e-3),
        description: "Relative tolerance of the prescribed-load solves: on each wheel's vertical force against its load and on the creep forces' vertical parts; the pose is solved to 10 mm × this (1e-5 mm at the default 1e-6: the forces then lie within 0.03 N of Fx, Fy and 2e-6 of the load in Fz of the tight solution)",
        get: |p| p.load_tolerance,
        set: |p, v| p.load_tolerance = v,
    },
];

/// The Integer and Enumeration parameters.
pub const INT_PARAMS: &[IntParam] = &[
    IntParam {
        name: "contactModel",
        vr: 3101,
        acts: Acts::Contact,
        kind: Some(EnumKind::ContactModel),
        range: (1, 1),
        description: "Normal contact model",
        get: |p| config::CONTACT_MODELS.number(p.contact_model),
        set: |p, v| config::CONTACT_MODELS.set(&mut p.contact_model, v),
    },
    IntParam {
        name: "rigidSlip",
        vr: 3102,
        acts: Acts::Contact,
        kind: Some(EnumKind::RigidSlip),
        range: (1, 1),
        description: "Rigid slip in the patch: on the tangent plane, or on the curved contact surface",
        get: |p| config::RIGID_SLIPS.number(p.rigid_slip),
        set: |p, v| config::RIGID_SLIPS.set(&mut p.rigid_slip, v),
    },
    IntParam {
        name: "normalMode",
        vr: 3103,
        acts: Acts::Contact,
        kind: Some(EnumKind::NormalMode),
        range: (1, 1),
        description: "Normal problem: forces from the pose, or quasi-static with prescribed wheel loads",
        get: |p| config::NORMAL_MODES.number(p.normal_mode),
        set: |p, v| config::NORMAL_MODES.set(&mut p.normal_mode, v),
    },
    IntParam {
        name: "omegaMode",
        vr: 3104,
        acts: Acts::Contact,
        kind: Some(EnumKind::OmegaMode),
        range: (1, 1),
        description: "Angular velocity of the wheelset: the input ws.omega, or solved for free rolling",
        get: |p| config::OMEGA_MODES.number(p.omega_mode),
        set: |p, v| config::OMEGA_MODES.set(&mut p.omega_mode, v),
    },
    IntParam {
        name: "tractionBound",
        vr: 3105,
        acts: Acts::Contact,
        kind: Some(EnumKind::TractionBound),
        range: (1, 1),
        description: "Traction bound μ·p(x, y) of FASTSIM on a Hertz patch: the Hertz (elliptic) pressure or FASTSIM's classic parabolic one",
        get: |p| config::TRACTION_BOUNDS.number(p.traction_bound),
        set: |p, v| config::TRACTION_BOUNDS.set(&mut p.traction_bound, v),
    },
    IntParam {
        name: "wearLaw",
        vr: 3106,
        acts: Acts::Wear,
        kind: Some(EnumKind::WearLaw),
        range: (1, 1),
        description: "Local wear law",
        get: |p| config::WEAR_LAWS.number(p.wear_law),
        set: |p, v| config::WEAR_LAWS.set(&mut p.wear_law, v),
    },
    IntParam {
        name: "wearDistance",
        vr: 3107,
        acts: Acts::Wear,
        kind: Some(EnumKind::WearDistance),
        range: (1, 1),
        description: "Distance reading of the Tγ/A wear laws (Yang, USFD): k multiplies the distance rolled or the distance slid (Archard always uses the distance slid)",
        get: |p| config::WEAR_DISTANCES.number(p.wear_distance),
        set: |p, v| config::WEAR_DISTANCES.set(&mut p.wear_distance, v),
    },
    IntParam {
        name: "wearSlip",
        vr: 3108,
        acts: Acts::Wear,
        kind: Some(EnumKind::WearSlip),
        range: (1, 1),
        description: "Slip in the wear index pγ = |traction|·|slip|: the tangential model's actual slip (strip theory or FASTSIM) or the rigid slip",
        get: |p| config::WEAR_SLIPS.number(p.wear_slip),
        set: |p, v| config::WEAR_SLIPS.set(&mut p.wear_slip, v),
    },
    IntParam {
        name: "usfdPolicy",
        vr: 3109,
        acts: Acts::Wear,
        kind: Some(EnumKind::UsfdPolicy),
        range: (1, 1),
        description: "The USFD law at Tγ/A = 77.2 N/mm² (wearLaw = USFD)",
        get: |p| config::USFD_POLICIES.number(p.usfd_policy),
        set: |p, v| config::USFD_POLICIES.set(&mut p.usfd_policy, v),
    },
    IntParam {
        name: "profileUpdate",
        vr: 3110,
        acts: Acts::Wear,
        kind: Some(EnumKind::ProfileUpdate),
        range: (1, 1),
        description: "Profile update: when the accumulated wear, smoothed by wearSmoothing, is applied to the wheel profiles (always from the unworn profiles and the total depth)",
        get: |p| config::PROFILE_UPDATES.number(p.profile_update),
        set: |p, v| config::PROFILE_UPDATES.set(&mut p.profile_update, v),
    },
    IntParam {
        name: "tangentialModel",
        vr: 3111,
        acts: Acts::Contact,
        kind: Some(EnumKind::TangentialModel),
        range: (1, 1),
        description: "Tangential contact model: strip theory in closed form (frictional work and wear independent of the element grid), or FASTSIM on the grid",
        get: |p| config::TANGENTIAL_MODELS.number(p.tangential_model),
        set: |p, v| config::TANGENTIAL_MODELS.set(&mut p.tangential_model, v),
    },
    IntParam {
        name: "strips",
        vr: 3001,
        acts: Acts::Contact,
        kind: None,
        range: (2, 400),
        description: "Patch grid: lateral strips per patch (the strip theory solves each in closed form; the normal patch, FASTSIM and the wear mapping use them)",
        get: |p| p.strips as i32,
        set: |p, v| {
            p.strips = v as usize;
            true
        },
    },
    IntParam {
        name: "elements",
        vr: 3002,
        acts: Acts::Contact,
        kind: None,
        range: (2, 400),
        description: "Patch grid: elements per strip along the rolling direction (the normal pressure and FASTSIM; the strip theory needs none)",
        get: |p| p.elements as i32,
        set: |p, v| {
            p.elements = v as usize;
            true
        },
    },
];

/// The Real inputs.
pub const INPUTS: &[InputDef] = &[
    InputDef {
        name: "speed",
        c_name: "speed",
        vr: 100,
        unit: "m/s",
        range: (-250.0, 250.0),
        description: "Forward speed V of the wheelset along the track; negative for reverse running. Below creepRegularisationSpeed the creepages are regularised",
        get: |s| s.speed,
        set: |s, v| s.speed = v,
    },
    InputDef {
        name: "ws.y",
        c_name: "y",
        vr: 101,
        unit: "m",
        range: (-0.1, 0.1),
        description: "Lateral shift of the wheelset centre relative to the track centre line, positive toward the left rail",
        get: |s| s.y,
        set: |s, v| s.y = v,
    },
    InputDef {
        name: "ws.z",
        c_name: "z",
        vr: 102,
        unit: "m",
        range: (-0.1, 0.1),
        description: "Vertical position of the wheelset, positive up; 0 = both wheels just touch at ws.y = 0, ws.roll = 0 (penetration mode; the prescribed-load modes solve it)",
        get: |s| s.z,
        set: |s, v| s.z = v,
    },
    InputDef {
        name: "ws.roll",
        c_name: "roll",
        vr: 103,
        unit: "rad",
        range: (-0.1, 0.1),
        description: "Roll of the wheelset about x, positive lifts the left wheel (penetration mode; prescribedLoad solves it)",
        get: |s| s.roll,
        set: |s, v| s.roll = v,
    },
    InputDef {
        name: "ws.yaw",
        c_name: "yaw",
        vr: 104,
        unit: "rad",
        range: (-0.1, 0.1),
        description: "Yaw of the wheelset about z relative to the track",
        get: |s| s.yaw,
        set: |s, v| s.yaw = v,
    },
    InputDef {
        name: "ws.vy",
        c_name: "vy",
        vr: 105,
        unit: "m/s",
        range: (-50.0, 50.0),
        description: "Lateral velocity of the wheelset centre relative to the track",
        get: |s| s.vy,
        set: |s, v| s.vy = v,
    },
    InputDef {
        name: "ws.vz",
        c_name: "vz",
        vr: 106,
        unit: "m/s",
        range: (-50.0, 50.0),
        description: "Vertical velocity of the wheelset centre",
        get: |s| s.vz,
        set: |s, v| s.vz = v,
    },
    InputDef {
        name: "ws.rollRate",
        c_name: "roll_rate",
        vr: 107,
        unit: "rad/s",
        range: (-100.0, 100.0),
        description: "Roll rate of the wheelset",
        get: |s| s.roll_rate,
        set: |s, v| s.roll_rate = v,
    },
    InputDef {
        name: "ws.yawRate",
        c_name: "yaw_rate",
        vr: 108,
        unit: "rad/s",
        range: (-100.0, 100.0),
        description: "Yaw rate of the wheelset relative to the track",
        get: |s| s.yaw_rate,
        set: |s, v| s.yaw_rate = v,
    },
    InputDef {
        name: "ws.omega",
        c_name: "omega",
        vr: 109,
        unit: "rad/s",
        range: (-2000.0, 2000.0),
        description: "Angular velocity of the wheelset about its axle, positive for forward rolling (pure rolling at r0: speed/nominalRadius); with omegaMode = freeRolling the starting guess",
        get: |s| s.omega,
        set: |s, v| s.omega = v,
    },
    InputDef {
        name: "track.curvature",
        c_name: "curvature",
        vr: 110,
        unit: "1/m",
        range: (-0.1, 0.1),
        description: "Curvature of the track centre line, positive for a curve to the left (1/radius)",
        get: |s| s.curvature,
        set: |s, v| s.curvature = v,
    },
    InputDef {
        name: "friction",
        c_name: "friction",
        vr: 111,
        unit: "1",
        range: (0.0, 2.0),
        description: "Coefficient of friction μ between wheel and rail (dry ≈ 0.3–0.4, wet ≈ 0.2, lubricated ≈ 0.1)",
        get: |s| s.friction,
        set: |s, v| s.friction = v,
    },
    InputDef {
        name: "load.left",
        c_name: "load[0]",
        vr: 112,
        unit: "N",
        range: (-1e7, 1e7),
        description: "Vertical load of the left wheel on its rail (track frame) for the prescribed-load modes; a negative load is clamped to 0 (status bit 1)",
        get: |s| s.load[0],
        set: |s, v| s.load[0] = v,
    },
    InputDef {
        name: "load.right",
        c_name: "load[1]",
        vr: 113,
        unit: "N",
        range: (-1e7, 1e7),
        description: "Vertical load of the right wheel, as load.left",
        get: |s| s.load[1],
        set: |s, v| s.load[1] = v,
    },
    InputDef {
        name: "rail.left.y",
        c_name: "rail[0].y",
        vr: 120,
        unit: "m",
        range: (-0.05, 0.05),
        description: "Lateral displacement of the left rail from its nominal place (track frame, positive to the left)",
        get: |s| s.rail[0].y,
        set: |s, v| s.rail[0].y = v,
    },
    InputDef {
        name: "rail.left.z",
        c_name: "rail[0].z",
        vr: 121,
        unit: "m",
        range: (-0.05, 0.05),
        description: "Vertical displacement of the left rail (positive up)",
        get: |s| s.rail[0].z,
        set: |s, v| s.rail[0].z = v,
    },
    InputDef {
        name: "rail.left.roll",
        c_name: "rail[0].roll",
        vr: 122,
        unit: "rad",
        range: (-0.1, 0.1),
        description: "Roll of the left rail about +x through its profile origin, on top of the cant",
        get: |s| s.rail[0].roll,
        set: |s, v| s.rail[0].roll = v,
    },
    InputDef {
        name: "rail.left.vy",
        c_name: "rail[0].vy",
        vr: 123,
        unit: "m/s",
        range: (-50.0, 50.0),
        description: "Lateral velocity of the left rail",
        get: |s| s.rail[0].vy,
        set: |s, v| s.rail[0].vy = v,
    },
    InputDef {
        name: "rail.left.vz",
        c_name: "rail[0].vz",
        vr: 124,
        unit: "m/s",
        range: (-50.0, 50.0),
        description: "Vertical velocity of the left rail",
        get: |s| s.rail[0].vz,
        set: |s, v| s.rail[0].vz = v,
    },
    InputDef {
        name: "rail.left.rollRate",
        c_name: "rail[0].roll_rate",
        vr: 125,
        unit: "rad/s",
        range: (-100.0, 100.0),
        description: "Roll rate of the left rail",
        get: |s| s.rail[0].roll_rate,
        set: |s, v| s.rail[0].roll_rate = v,
    },
    InputDef {
        name: "rail.right.y",
        c_name: "rail[1].y",
        vr: 130,
        unit: "m",
        range: (-0.05, 0.05),
        description: "Lateral displacement of the right rail from its nominal place (track frame, positive to the left)",
        get: |s| s.rail[1].y,
        set: |s, v| s.rail[1].y = v,
    },
    InputDef {
        name: "rail.right.z",
        c_name: "rail[1].z",
        vr: 131,
        unit: "m",
        range: (-0.05, 0.05),
        description: "Vertical displacement of the right rail (positive up)",
        get: |s| s.rail[1].z,
        set: |s, v| s.rail[1].z = v,
    },
    InputDef {
        name: "rail.right.roll",
        c_name: "rail[1].roll",
        vr: 132,
        unit: "rad",
        range: (-0.1, 0.1),
        description: "Roll of the right rail about +x through its profile origin, on top of the cant",
        get: |s| s.rail[1].roll,
        set: |s, v| s.rail[1].roll = v,
    },
    InputDef {
        name: "rail.right.vy",
        c_name: "rail[1].vy",
        vr: 133,
        unit: "m/s",
        range: (-50.0, 50.0),
        description: "Lateral velocity of the right rail",
        get: |s| s.rail[1].vy,
        set: |s, v| s.rail[1].vy = v,
    },
    InputDef {
        name: "rail.right.vz",
        c_name: "rail[1].vz",
        vr: 134,
        unit: "m/s",
        range: (-50.0, 50.0),
        description: "Vertical velocity of the right rail",
        get: |s| s.rail[1].vz,
        set: |s, v| s.rail[1].vz = v,
    },
    InputDef {
        name: "rail.right.rollRate",
        c_name: "rail[1].roll_rate",
        vr: 135,
        unit: "rad/s",
        range: (-100.0, 100.0),
        description: "Roll rate of the right rail",
        get: |s| s.rail[1].roll_rate,
        set: |s, v| s.rail[1].roll_rate = v,
    },
];

/// The Real outputs of the wheelset read from the result (`distance` is the instance's own).
pub const WHEELSET_OUTPUTS: &[WheelsetOutput] = &[
    WheelsetOutput {
        name: "solved.z",
        vr: 201,
        unit: "m",
        range: POSE_RANGE,
        description: "The wheelset's z used: ws.z in penetration mode, solved in prescribedLoad",
        get: |r| r.solved_z,
    },
    WheelsetOutput {
        name: "solved.roll",
        vr: 202,
        unit: "rad",
        range: POSE_RANGE,
        description: "The wheelset's roll used: ws.roll in penetration mode, solved in prescribedLoad",
        get: |r| r.solved_roll,
    },
    WheelsetOutput {
        name: "solved.omega",
        vr: 203,
        unit: "rad/s",
        range: OMEGA_RANGE,
        description: "The angular velocity used: ws.omega, or solved for free rolling",
        get: |r| r.solved_omega,
    },
];

/// The Real outputs of each wheel.
pub const WHEEL_OUTPUTS: &[WheelOutput] = &[
    WheelOutput {
        suffix: "Fx",
        q: 0,
        unit: "N",
        range: FORCE_RANGE,
        description: "total force of the rail on the wheelset, x (track frame)",
        get: |w| w.force[0],
    },
    WheelOutput {
        suffix: "Fy",
        q: 1,
        unit: "N",
        range: FORCE_RANGE,
        description: "total force of the rail on the wheelset, y (track frame, to the left)",
        get: |w| w.force[1],
    },
    WheelOutput {
        suffix: "Fz",
        q: 2,
        unit: "N",
        range: FORCE_RANGE,
        description: "total force of the rail on the wheelset, z (track frame, up): the wheel's vertical load",
        get: |w| w.force[2],
    },
    WheelOutput {
        suffix: "Mx",
        q: 3,
        unit: "N.m",
        range: MOMENT_RANGE,
        description: "moment of the rail's forces about the wheelset centre, x (track frame)",
        get: |w| w.moment[0],
    },
    WheelOutput {
        suffix: "My",
        q: 4,
        unit: "N.m",
        range: MOMENT_RANGE,
        description: "moment of the rail's forces about the wheelset centre, y (track frame)",
        get: |w| w.moment[1],
    },
    WheelOutput {
        suffix: "Mz",
        q: 5,
        unit: "N.m",
        range: MOMENT_RANGE,
        description: "moment of the rail's forces about the wheelset centre, z (track frame)",
        get: |w| w.moment[2],
    },
    WheelOutput {
        suffix: "N",
        q: 6,
        unit: "N",
        range: LOAD_RANGE,
        description: "sum of the patches' normal forces",
        get: |w| w.normal,
    },
    WheelOutput {
        suffix: "area",
        q: 7,
        unit: "m2",
        range: AREA_RANGE,
        description: "sum of the patches' contact areas",
        get: |w| w.area,
    },
    WheelOutput {
        suffix: "pmax",
        q: 8,
        unit: "Pa",
        range: PRESSURE_RANGE,
        description: "largest maximum contact pressure of the patches",
        get: |w| w.pmax,
    },
    WheelOutput {
        suffix: "Tgamma",
        q: 9,
        unit: "N",
        range: LOAD_RANGE,
        description: "sum of the patches' Tγ (the integral of |traction|·|slip|, the wear number)",
        get: |w| w.t_gamma,
    },
];

/// The Real outputs of each tracked patch.
pub const PATCH_OUTPUTS: &[PatchOutput] = &[
    PatchOutput {
        suffix: "N",
        q: 0,
        unit: "N",
        range: LOAD_RANGE,
        description: "normal force",
        get: |p| p.normal,
    },
    PatchOutput {
        suffix: "Tlong",
        q: 1,
        unit: "N",
        range: FORCE_RANGE,
        description: "longitudinal creep force of the rail on the wheel (contact frame, along the track)",
        get: |p| p.t_long,
    },
    PatchOutput {
        suffix: "Tlat",
        q: 2,
        unit: "N",
        range: FORCE_RANGE,
        description: "lateral creep force of the rail on the wheel (contact frame, in the contact plane toward the wheel's field side)",
        get: |p| p.t_lat,
    },
    PatchOutput {
        suffix: "Mspin",
        q: 3,
        unit: "N.m",
        range: MOMENT_RANGE,
        description: "spin moment about the contact normal",
        get: |p| p.m_spin,
    },
    PatchOutput {
        suffix: "creepLong",
        q: 4,
        unit: "1",
        range: CREEP_RANGE,
        description: "longitudinal creepage ξ = (V − ω·r)/V for pure rolling kinematics",
        get: |p| p.creep_long,
    },
    PatchOutput {
        suffix: "creepLat",
        q: 5,
        unit: "1",
        range: CREEP_RANGE,
        description: "lateral creepage η (contact frame; KP and RNHM: along the pressure-weighted normal)",
        get: |p| p.creep_lat,
    },
    PatchOutput {
        suffix: "creepSpin",
        q: 6,
        unit: "1/m",
        range: CREEP_RANGE,
        description: "spin creepage φ (KP and RNHM: about the pressure-weighted normal, continuous where the initial contact point jumps)",
        get: |p| p.creep_spin,
    },
    PatchOutput {
        suffix: "contactAngle",
        q: 7,
        unit: "rad",
        range: ANGLE_RANGE,
        description: "contact angle δ, positive when the normal force on the wheel points toward the track centre",
        get: |p| p.contact_angle,
    },
    PatchOutput {
        suffix: "rollingRadius",
        q: 8,
        unit: "m",
        range: RADIUS_RANGE,
        description: "rolling radius (axle to the wheel's contact point)",
        get: |p| p.rolling_radius,
    },
    PatchOutput {
        suffix: "yWheel",
        q: 9,
        unit: "m",
        range: PROFILE_Y_RANGE,
        description: "contact point on the wheel profile, lateral profile coordinate (0 at the nominal rolling circle, positive toward the field side)",
        get: |p| p.y_wheel,
    },
    PatchOutput {
        suffix: "yRail",
        q: 10,
        unit: "m",
        range: PROFILE_Y_RANGE,
        description: "contact point on the rail profile, lateral profile coordinate (0 at the crown centre, positive toward the field side, uncanted)",
        get: |p| p.y_rail,
    },
    PatchOutput {
        suffix: "yTrack",
        q: 11,
        unit: "m",
        range: TRACK_Y_RANGE,
        description: "contact point on the rail, track frame y (to the left)",
        get: |p| p.pos_track[1],
    },
    PatchOutput {
        suffix: "zTrack",
        q: 12,
        unit: "m",
        range: TRACK_XZ_RANGE,
        description: "contact point on the rail, track frame z (up; 0 at the top of the nominal rail)",
        get: |p| p.pos_track[2],
    },
    PatchOutput {
        suffix: "area",
        q: 13,
        unit: "m2",
        range: AREA_RANGE,
        description: "contact area",
        get: |p| p.area,
    },
    PatchOutput {
        suffix: "pmax",
        q: 14,
        unit: "Pa",
        range: PRESSURE_RANGE,
        description: "maximum contact pressure",
        get: |p| p.pmax,
    },
    PatchOutput {
        suffix: "xTrack",
        q: 15,
        unit: "m",
        range: TRACK_XZ_RANGE,
        description: "contact point on the rail, track frame x: the longitudinal lead of the contact point (nonzero with yaw)",
        get: |p| p.pos_track[0],
    },
    PatchOutput {
        suffix: "Fx",
        q: 16,
        unit: "N",
        range: FORCE_RANGE,
        description: "force of the rail on the wheelset at this patch, track frame x (the rail carries its opposite at the patch's rail point)",
        get: |p| p.force[0],
    },
    PatchOutput {
        suffix: "Fy",
        q: 17,
        unit: "N",
        range: FORCE_RANGE,
        description: "force of the rail on the wheelset at this patch, track frame y",
        get: |p| p.force[1],
    },
    PatchOutput {
        suffix: "Fz",
        q: 18,
        unit: "N",
        range: FORCE_RANGE,
        description: "force of the rail on the wheelset at this patch, track frame z",
        get: |p| p.force[2],
    },
    PatchOutput {
        suffix: "Tgamma",
        q: 19,
        unit: "N",
        range: LOAD_RANGE,
        description: "Tγ of the patch: the integral of |traction|·|slip|",
        get: |p| p.t_gamma,
    },
    PatchOutput {
        suffix: "adhesion",
        q: 20,
        unit: "1",
        range: ADHESION_RANGE,
        description: "fraction of the patch area in adhesion",
        get: |p| p.adhesion,
    },
    PatchOutput {
        suffix: "semiAxisA",
        q: 21,
        unit: "m",
        range: SEMI_AXIS_RANGE,
        description: "semi-axis of the (equivalent) contact ellipse along the rolling direction",
        get: |p| p.semi_axis_a,
    },
    PatchOutput {
        suffix: "semiAxisB",
        q: 22,
        unit: "m",
        range: SEMI_AXIS_RANGE,
        description: "semi-axis of the (equivalent) contact ellipse across",
        get: |p| p.semi_axis_b,
    },
    PatchOutput {
        suffix: "penetration",
        q: 23,
        unit: "m",
        range: PENETRATION_RANGE,
        description: "normal approach (interpenetration of the undeformed bodies) at the patch",
        get: |p| p.penetration,
    },
    PatchOutput {
        suffix: "yWheelMin",
        q: 24,
        unit: "m",
        range: PROFILE_Y_RANGE,
        description: "lateral extent of the patch on the wheel profile: the smallest lateral profile coordinate y_p its strips cover (on the unworn profile, where the wear grid lies)",
        get: |p| p.y_wheel_range[0],
    },
    PatchOutput {
        suffix: "yWheelMax",
        q: 25,
        unit: "m",
        range: PROFILE_Y_RANGE,
        description: "lateral extent of the patch on the wheel profile: the largest lateral profile coordinate y_p its strips cover",
        get: |p| p.y_wheel_range[1],
    },
];

/// The Real outputs of each wheel derived from its accumulated wear.
pub const WHEEL_WEAR_OUTPUTS: &[WheelWearOutput] = &[
    WheelWearOutput {
        suffix: "wearDepthMax",
        q: 10,
        unit: "m",
        range: WEAR_DEPTH_RANGE,
        description: "largest accumulated wear depth on the wear grid (the largest S.wearDepth[i])",
        get: |w| w.max_depth,
    },
    WheelWearOutput {
        suffix: "wornArea",
        q: 11,
        unit: "m2",
        range: AREA_RANGE,
        description: "worn cross-section of the wheel profile: the integral of the accumulated depth along the profile, ∫ δ ds (trapezoid over the grid spacing)",
        get: |w| w.worn_area,
    },
    WheelWearOutput {
        suffix: "wornMass",
        q: 12,
        unit: "kg",
        range: MASS_RANGE,
        description: "worn mass of the whole wheel (the ring of the worn section): density × ∫ δ · 2π r ds, r the wheel radius at each grid point",
        get: |w| w.worn_mass,
    },
];

/// The array outputs of each wheel on its wear grid (the grid itself is [`GRID_NAMES`]).
pub const WEAR_ARRAYS: &[ArrayOutput] = &[
    ArrayOutput {
        array: WearArray::Increment,
        suffix: "wearIncrement",
        unit: "m",
        range: WEAR_DEPTH_RANGE,
        description: "wear depth added by the last fmi2DoStep, normal to the profile: the depth per wheel revolution × |solved.omega|·h/2π × wearScale (= V·h/(2πr) revolutions at pure rolling)",
        dependence: Dependence::Steps,
    },
    ArrayOutput {
        array: WearArray::Depth,
        suffix: "wearDepth",
        unit: "m",
        range: WEAR_DEPTH_RANGE,
        description: "wear depth accumulated since the start, normal to the unworn profile; part of the FMU state",
        dependence: Dependence::Steps,
    },
    ArrayOutput {
        array: WearArray::ProfileY,
        suffix: "wornProfileY",
        unit: "m",
        range: PROFILE_Y_RANGE,
        description: "worn profile, lateral coordinate y_p: the unworn profile's grid point moved inward along its normal by the accumulated depth (unsmoothed)",
        dependence: Dependence::StepsFromGrid,
    },
    ArrayOutput {
        array: WearArray::ProfileZ,
        suffix: "wornProfileZ",
        unit: "m",
        range: PROFILE_Z_RANGE,
        description: "worn profile, coordinate z_p (radially outward, 0 at the nominal rolling circle): the unworn grid point moved inward along its normal by the accumulated depth",
        dependence: Dependence::StepsFromGrid,
    },
    ArrayOutput {
        array: WearArray::RigidSlip,
        suffix: "rigidSlipLong",
        unit: "1",
        range: CREEP_RANGE,
        description: "longitudinal rigid slip on the contact trace at the grid point (rigidSlip = plane: ξ − (y − y_c)·φ at the point's lateral position y in the patch; curved: plus ω·cos δ·Δz/V, interpolated between the patch strips); 0 outside the patches",
        dependence: Dependence::InputsAndGrid,
    },
];

fn real_param_var(p: &RealParam, defaults: &Parameters) -> Var {
    Var {
        name: p.name.to_string(),
        vr: p.vr,
        ty: VarType::Real,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        unit: Some(p.unit),
        start: Some(Start::Real((p.get)(defaults))),
        min: Some(p.range.0),
        max: Some(p.range.1),
        description: p.description.to_string(),
        dependence: Dependence::Known,
        acts: Some(p.acts),
    }
}

/// The range of `distance` (m).
pub const DISTANCE_RANGE: (f64, f64) = (-1e12, 1e12);
/// The range of the wear depths and increments (m).
pub const WEAR_DEPTH_RANGE: (f64, f64) = (0.0, 1.0);

// The documented ranges of the outputs: generous bounds of a physical wheel-rail contact state.
// An evaluation or step whose output leaves its range is refused (the state is beyond the model's
// validity: see `docs/fmu.md`, Limits), so the model description's min/max hold for every
// accepted state. Each output row names its range.
/// Forces (N): 10 000 × a wheel load.
pub const FORCE_RANGE: (f64, f64) = (-1e9, 1e9);
/// Moments (N·m).
pub const MOMENT_RANGE: (f64, f64) = (-1e9, 1e9);
/// Normal forces and Tγ (N).
pub const LOAD_RANGE: (f64, f64) = (0.0, 1e9);
/// Creepages and rigid slip (—): at the regularised speed they stay far below.
pub const CREEP_RANGE: (f64, f64) = (-1e6, 1e6);
/// Contact angles (rad).
pub const ANGLE_RANGE: (f64, f64) = (-std::f64::consts::FRAC_PI_2, std::f64::consts::FRAC_PI_2);
/// Rolling radii (m).
pub const RADIUS_RANGE: (f64, f64) = (0.0, 2.0);
/// Lateral profile coordinates (m), the wear grid's included.
pub const PROFILE_Y_RANGE: (f64, f64) = (-0.5, 0.5);
/// Vertical profile coordinates (m).
pub const PROFILE_Z_RANGE: (f64, f64) = (-1.0, 1.0);
/// Lateral positions in the track frame (m).
pub const TRACK_Y_RANGE: (f64, f64) = (-5.0, 5.0);
/// Longitudinal and vertical positions in the track frame (m).
pub const TRACK_XZ_RANGE: (f64, f64) = (-1.0, 1.0);
/// Areas (m²).
pub const AREA_RANGE: (f64, f64) = (0.0, 1.0);
/// Patch semi-axes (m).
pub const SEMI_AXIS_RANGE: (f64, f64) = (0.0, 1.0);
/// Pressures (Pa).
pub const PRESSURE_RANGE: (f64, f64) = (0.0, 1e12);
/// The adhesion share of a patch (—).
pub const ADHESION_RANGE: (f64, f64) = (0.0, 1.0);
/// Interpenetrations (m).
pub const PENETRATION_RANGE: (f64, f64) = (0.0, 0.05);
/// Worn masses (kg).
pub const MASS_RANGE: (f64, f64) = (0.0, 1e5);
/// The solved z and roll (m, rad).
pub const POSE_RANGE: (f64, f64) = (-0.1, 0.1);
/// The solved ω (rad/s).
pub const OMEGA_RANGE: (f64, f64) = (-2000.0, 2000.0);
/// The number of patches of a wheel.
pub const PATCHES_RANGE: (f64, f64) = (0.0, 64.0);
/// The status bitmask.
pub const STATUS_RANGE: (f64, f64) = (0.0, 65535.0);
/// The number of profile updates.
pub const UPDATES_RANGE: (f64, f64) = (0.0, i32::MAX as f64);

fn output(
    name: String,
    vr: u32,
    unit: &'static str,
    (min, max): (f64, f64),
    description: String,
    dependence: Dependence,
) -> Var {
    Var {
        name,
        vr,
        ty: VarType::Real,
        causality: Causality::Output,
        variability: Variability::Continuous,
        unit: Some(unit),
        start: None,
        min: Some(min),
        max: Some(max),
        description,
        dependence,
        acts: None,
    }
}

fn int_output(
    name: String,
    vr: u32,
    (min, max): (f64, f64),
    description: String,
    dependence: Dependence,
) -> Var {
    Var {
        name,
        vr,
        ty: VarType::Integer,
        causality: Causality::Output,
        variability: Variability::Discrete,
        unit: None,
        start: None,
        min: Some(min),
        max: Some(max),
        description,
        dependence,
        acts: None,
    }
}

/// The element text of an array's description: "(wear grid point i of n)".
pub fn grid_point_text(i: impl std::fmt::Display) -> String {
    format!("(wear grid point {i} of {WEAR_POINTS})")
}

/// Every variable, in the order of the model description (parameters, constants, inputs,
/// outputs). Start values come from [`Parameters::default`] and [`config::default_state`]. The
/// elements of each array are consecutive, in index order.
pub fn variables() -> Vec<Var> {
    let defaults = Parameters::default();
    let state = config::default_state();
    let mut v = Vec::with_capacity(320 + 12 * WEAR_POINTS);
    for p in STR_PARAMS {
        v.push(Var {
            name: p.name.to_string(),
            vr: p.vr,
            ty: VarType::String,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            unit: None,
            start: Some(Start::String((p.get)(&defaults).to_string())),
            min: None,
            max: None,
            description: p.description.to_string(),
            dependence: Dependence::Known,
            acts: Some(p.acts),
        });
    }
    v.extend(REAL_PARAMS.iter().map(|p| real_param_var(p, &defaults)));
    for p in INT_PARAMS {
        let (ty, min, max) = match p.kind {
            Some(k) => (
                VarType::Enumeration(k),
                Some(1.0),
                Some(k.describe().2.len() as f64),
            ),
            None => (
                VarType::Integer,
                Some(p.range.0 as f64),
                Some(p.range.1 as f64),
            ),
        };
        v.push(Var {
            name: p.name.to_string(),
            vr: p.vr,
            ty,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            unit: None,
            start: Some(Start::Integer((p.get)(&defaults))),
            min,
            max,
            description: p.description.to_string(),
            dependence: Dependence::Known,
            acts: Some(p.acts),
        });
    }
    v.push(Var {
        name: "creepRegularisationSpeed".to_string(),
        vr: VR_REG_SPEED,
        ty: VarType::Real,
        causality: Causality::Local,
        variability: Variability::Constant,
        unit: Some("m/s"),
        start: Some(Start::Real(V_REG_MM_S * 1e-3)),
        min: Some(V_REG_MM_S * 1e-3),
        max: Some(V_REG_MM_S * 1e-3),
        description: "Below this |speed| the creepages are divided by a regularised speed V_reg·(1 + (V/V_reg)²)/2 instead of |V| (C1-continuous, never below V_reg/2), so they stay finite at standstill".to_string(),
        dependence: Dependence::Known,
        acts: None,
    });
    for (s, name) in GRID_NAMES.iter().enumerate() {
        let side = SIDES[s];
        for i in 1..=WEAR_POINTS {
            v.push(Var {
                name: format!("{name}[{i}]"),
                vr: array_vr(s, WearArray::Grid, i),
                ty: VarType::Real,
                causality: Causality::CalculatedParameter,
                variability: Variability::Fixed,
                unit: Some("m"),
                start: None,
                min: Some(PROFILE_Y_RANGE.0),
                max: Some(PROFILE_Y_RANGE.1),
                description: format!(
                    "The {side} wheel's wear grid: the lateral profile coordinate y_p of a point on the unworn {side} wheel profile, the points uniform in arc length from wearGridFrom to wearGridTo {}",
                    grid_point_text(i)
                ),
                dependence: Dependence::Grid,
                acts: None,
            });
        }
    }
    for i in INPUTS {
        v.push(Var {
            name: i.name.to_string(),
            vr: i.vr,
            ty: VarType::Real,
            causality: Causality::Input,
            variability: Variability::Continuous,
            unit: Some(i.unit),
            start: Some(Start::Real((i.get)(&state))),
            min: Some(i.range.0),
            max: Some(i.range.1),
            description: i.description.to_string(),
            dependence: Dependence::Known,
            acts: None,
        });
    }
    v.push(output(
        "distance".to_string(),
        VR_DISTANCE,
        "m",
        DISTANCE_RANGE,
        "Distance run since the start: the integral of speed over the communication steps (part of the FMU state)".to_string(),
        Dependence::Steps,
    ));
    for o in WHEELSET_OUTPUTS {
        v.push(output(
            o.name.to_string(),
            o.vr,
            o.unit,
            o.range,
            o.description.to_string(),
            Dependence::Inputs,
        ));
    }
    for (s, side) in SIDES.iter().enumerate() {
        for o in WHEEL_OUTPUTS {
            v.push(output(
                format!("{side}.{}", o.suffix),
                wheel_vr(s, o.q),
                o.unit,
                o.range,
                format!("{side} wheel: {}", o.description),
                Dependence::Inputs,
            ));
        }
        v.push(int_output(
            format!("{side}.patches"),
            VR_PATCHES[s],
            PATCHES_RANGE,
            format!("{side} wheel: number of contact patches (0 = lifted)"),
            Dependence::Inputs,
        ));
        for k in 1..=FMU_PATCHES {
            for o in PATCH_OUTPUTS {
                v.push(output(
                    format!("{side}.p{k}.{}", o.suffix),
                    patch_vr(s, k, o.q),
                    o.unit,
                    o.range,
                    format!(
                        "{side} wheel, patch {k} (numbered from the field side, keeps its number while it exists, zero when absent): {}",
                        o.description
                    ),
                    Dependence::Inputs,
                ));
            }
        }
        for o in WHEEL_WEAR_OUTPUTS {
            v.push(output(
                format!("{side}.{}", o.suffix),
                wheel_vr(s, o.q),
                o.unit,
                o.range,
                format!("{side} wheel: {}", o.description),
                Dependence::Steps,
            ));
        }
        for a in WEAR_ARRAYS {
            for i in 1..=WEAR_POINTS {
                v.push(output(
                    format!("{side}.{}[{i}]", a.suffix),
                    array_vr(s, a.array, i),
                    a.unit,
                    a.range,
                    format!("{side} wheel: {} {}", a.description, grid_point_text(i)),
                    a.dependence,
                ));
            }
        }
    }
    v.push(int_output(
        "status".to_string(),
        VR_STATUS,
        STATUS_RANGE,
        super::status::description(),
        Dependence::Inputs,
    ));
    v.push(int_output(
        "profileUpdates".to_string(),
        VR_PROFILE_UPDATES,
        UPDATES_RANGE,
        "Number of profile updates since the start: the contact runs on the wheels worn by the wear accumulated up to the last one (part of the FMU state)".to_string(),
        Dependence::Steps,
    ));
    v
}
