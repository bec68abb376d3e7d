//! What a step returns: the per-patch, per-wheel and wheelset results and their status bits.

use crate::geometry::{MAX_PATCHES, PatchGeometry, Pose};
use crate::tangential::Creepages;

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
/// well: [`super::normal::flat_gap`]) — where the single point of the Hertz
/// model, and with it its forces, can jump between two nearly equal minima with a change of the
/// pose too small to see (at the LMA's flange root on CHN60: 0.57 mm and 6 % of the lateral force
/// within 1 nm). KP and RNHM, whose patch covers the whole stretch, stay continuous there.
pub const STATUS_FLAT_GAP: u32 = 128;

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
    /// The gain of the load root's derivative estimate measured in this solve ([`super::Inputs::root_gain`]).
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
