//! Every status bit of an evaluation, in one table: the core's ([`crate::model`]) and the
//! boundary's own. The FMU's `status` output describes itself from it, the C API's
//! `WRW_STATUS_*` constants are checked against it (`capi.rs`), and docs/fmu.md lists it.
#![deny(unsafe_code)]

pub use crate::model::{
    STATUS_CLAMPED, STATUS_CONFORMAL, STATUS_FLAT_GAP, STATUS_NOT_CONVERGED,
    STATUS_PATCH_TRUNCATED, STATUS_PROFILE_END, STATUS_TWO_POINT, STATUS_WEAR_OFF_GRID,
};

/// Status bit (FMU): a wheel had more than two patches; the FMU reports two, its totals count all.
pub const STATUS_MORE_PATCHES: u32 = 256;
/// Status bit: |speed| is below the creepage regularisation speed.
pub const STATUS_LOW_SPEED: u32 = 512;

/// (bit, what it says), in ascending order.
pub const STATUS_BITS: &[(u32, &str)] = &[
    (STATUS_CLAMPED, "clamped input"),
    (STATUS_TWO_POINT, "two-point contact"),
    (STATUS_NOT_CONVERGED, "a solve did not converge"),
    (STATUS_CONFORMAL, "conformal patch (floored curvature)"),
    (STATUS_PROFILE_END, "contact at a profile end"),
    (
        STATUS_PATCH_TRUNCATED,
        "a non-Hertzian patch cut at its lateral scan limit",
    ),
    (
        STATUS_WEAR_OFF_GRID,
        "wear outside the wear grid not accumulated",
    ),
    (
        STATUS_FLAT_GAP,
        "a Hertz contact point in a flat gap (its single point, and its forces, can jump)",
    ),
    (
        STATUS_MORE_PATCHES,
        "more than two patches on a wheel (the totals count them all)",
    ),
    (STATUS_LOW_SPEED, "speed below creepRegularisationSpeed"),
];

/// The `status` output's description: every bit with what it says.
pub fn description() -> String {
    let bits: Vec<String> = STATUS_BITS
        .iter()
        .map(|(b, t)| format!("{b} {t}"))
        .collect();
    format!("Status bitmask of the last evaluation: {}", bits.join(", "))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_bits_are_distinct_single_bits_in_order() {
        for w in STATUS_BITS.windows(2) {
            assert!(w[0].0 < w[1].0);
        }
        assert!(STATUS_BITS.iter().all(|(b, _)| b.count_ones() == 1));
    }
}
