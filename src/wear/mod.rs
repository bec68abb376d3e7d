//! Wheel wear: local wear laws, wear depth in the patch and per wheel revolution, its mapping onto
//! a fixed grid along the wheel profile, accumulation, and the profile update.
//!
//! # Depth (seed Eq. 1 and 3)
//! Locally δ(x, y) = k(x, y) · s(x, y) / ρ (Eq. 1), with k the wear rate of the Tγ/A law
//! (µg/(m·mm²), [`laws`]), ρ the density (µg/mm³; 7800 kg/m³ = 7800 µg/mm³) and s a distance in m.
//! k is per metre **rolled**, so by default s is the distance rolled over the element, Δx
//! ([`WearDistance::Rolled`]); [`WearDistance::Slid`] reads s as the distance slid, |slip|·Δx,
//! which makes wear smaller by the slip (~1e-3): that reading is offered because the seed's wording
//! ("slip distance") suggests it, and `docs/wear.md` shows which agrees with measured wear.
//! Eq. 3 accumulates along x per strip; read as a sum, the depth per wheel revolution on strip y is
//!
//! ```text
//!   δ(y) = Σ_i k_i Δx_i / ρ          over the strip's slipping elements (no wear where it adheres)
//! ```
//!
//! Archard (KTH map) always uses the distance slid: δ(y) = Σ_i K_i p_i |s_i| Δx_i / H.
//!
//! The local slip s is FASTSIM's actual slip of the element by default ([`SlipSource::Actual`]:
//! zero in the adhesion zone, growing from the onset of slip), or the rigid slip w of the element
//! where it slides ([`SlipSource::Rigid`]); pγ = |τ|·|s| with τ the tangential traction (N/mm²).
//!
//! # Mapping onto the wheel profile
//! A patch strip at lateral position y (mm along the contact plane from the initial contact point,
//! toward the field side) lies on the wheel profile at arc length s_w = s_c + y from the contact
//! point's arc position s_c — the contact plane is tangent to the profile there, so this holds to
//! second order in y/R_profile, also for a tilted flange patch; the non-Hertzian strips carry their
//! own wheel coordinate instead. The depth is normal to the profile. Strips are deposited onto the
//! grid conservatively: each cell gets the strip depth times the overlap of the strip with the cell
//! over the cell width, so Σ depth·ds (the worn cross-section) is preserved.
//!
//! # Per step
//! In a step of length h the wheel turns |ω| h / 2π times (= V h / 2πr at pure rolling on radius r),
//! so the increment is δ(y) · |ω| h / 2π.

pub mod accumulate;
pub mod depth;
pub mod laws;
pub mod update;

pub use accumulate::{ProfileUpdate, WearGeometry, WearState, WearSummary};
pub use depth::{ProfileWearGrid, strip_depth_per_revolution};
pub use laws::{UsfdPolicy, WearLaw};

/// Which distance the Tγ/A laws' k multiplies (Archard always uses the distance slid).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum WearDistance {
    /// The distance rolled over the element (k is per metre rolled).
    #[default]
    Rolled,
    /// The distance slid, |slip| × the distance rolled.
    Slid,
}

/// Which slip enters the wear index.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SlipSource {
    /// FASTSIM's actual slip (zero where the element adheres).
    #[default]
    Actual,
    /// The rigid slip of the element, where it slides.
    Rigid,
}

/// Wear settings (density in kg/m³, hardness in MPa).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WearSettings {
    /// The local law.
    pub law: WearLaw,
    /// Distance reading of the Tγ/A laws.
    pub distance: WearDistance,
    /// Slip used in the wear index.
    pub slip: SlipSource,
    /// Wheel material density (kg/m³).
    pub density: f64,
    /// Hardness for Archard (MPa).
    pub hardness: f64,
    /// USFD boundary policy.
    pub usfd_policy: UsfdPolicy,
}

impl Default for WearSettings {
    fn default() -> Self {
        WearSettings {
            law: WearLaw::Yang,
            distance: WearDistance::Rolled,
            slip: SlipSource::Actual,
            density: 7800.0,
            hardness: 2800.0,
            usfd_policy: UsfdPolicy::Continuous,
        }
    }
}
