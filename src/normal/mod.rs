//! Normal contact: the pressure distribution and the normal force–approach relation of a patch.
//!
//! - [`hertz`]: the exact elliptic-integral Hertz solution for an elliptic gap
//!   h(x, y) = A x² + B y² (semi-axes, approach ↔ force, maximum pressure).
//! - [`scan`]: the undeformed distance on lateral strips of a contact point, sampled and
//!   interpolated (the input of the non-Hertzian models).
//! - [`influence`]: the half-space compatibility (Boussinesq) integral on the strip grid.
//! - [`kp`]: Kik–Piotrowski virtual penetration: non-elliptic patch, semi-elliptic pressure per
//!   strip, p₀ from compatibility, N(δ) and its robust inversion.
//! - [`rnhm`]: the RNHM improvements (patch contact angle, geometry-dependent reduction factor,
//!   equivalent ellipse); the curved rigid slip is in [`crate::tangential::rigid_slip`].
//!
//! The non-Hertzian models fill the strip grid of [`crate::patch_grid::PatchGrid`]
//! directly (pressure per element), which FASTSIM then uses as its traction bound.
//!
//! Units (internal): mm, N, MPa (N/mm²), rad.

pub mod hertz;
pub mod influence;
pub mod kp;
pub mod rnhm;

pub use hertz::{Elastic, HertzEllipse, HertzShape, hertz_from_approach, hertz_from_force};
