//! 3-vectors as `[f64; 3]`: the two products the kinematics need (one implementation).
//!
//! The physics works in fixed small dimensions (3-vectors of the creepage kinematics, the 2 × 2 and
//! 3 × 3 Newton steps of the pose solves, written out where they are solved); a linear-algebra
//! crate would add compile time and a dependency for these two functions, so there is none.

/// a × b.
#[inline]
pub fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// a · b.
#[inline]
pub fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
