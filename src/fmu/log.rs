//! The log categories of both standards (the same names in FMI 2.0 and 3.0).
#![deny(unsafe_code)]

/// The log categories: (name, description). Errors and warnings are always reported; the others
/// only with debug logging on.
/// Index of `logStatusError` in [`LOG_CATEGORIES`].
pub const LOG_ERROR: usize = 0;
/// Index of `logStatusWarning`.
pub const LOG_WARNING: usize = 1;
/// Index of `logEvents`.
pub const LOG_EVENTS: usize = 2;
/// Index of `logCalls`.
pub const LOG_CALLS: usize = 3;

pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    (
        "logStatusError",
        "Errors: an illegal call, a bad argument, a refused parameter or input (always reported)",
    ),
    (
        "logStatusWarning",
        "Warnings: an input clamped, a solve that did not converge (always reported)",
    ),
    (
        "logEvents",
        "Contact events: a patch appearing or disappearing",
    ),
    (
        "logCalls",
        "Every FMI function call, by name, with the state it finds (debugging an importer)",
    ),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_named_indices_name_their_categories() {
        assert_eq!(LOG_CATEGORIES[LOG_ERROR].0, "logStatusError");
        assert_eq!(LOG_CATEGORIES[LOG_WARNING].0, "logStatusWarning");
        assert_eq!(LOG_CATEGORIES[LOG_EVENTS].0, "logEvents");
        assert_eq!(LOG_CATEGORIES[LOG_CALLS].0, "logCalls");
        assert_eq!(LOG_CATEGORIES.len(), 4);
    }
}
