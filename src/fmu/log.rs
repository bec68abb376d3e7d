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
