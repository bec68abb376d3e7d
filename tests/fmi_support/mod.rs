//! Helpers for the tests that call the exported FMI functions through the C ABI.
#![allow(dead_code)]

pub use fmi_host::*;

/// Every Real value reference of the model description.
pub fn all_real_vrs() -> Vec<u32> {
    use wheel_rail_wear::boundary::variables::{VarType, variables};
    variables()
        .iter()
        .filter(|v| v.ty == VarType::Real)
        .map(|v| v.vr)
        .collect()
}

/// Penetration mode, Hertz, ω input.
pub fn penetration_hertz(c: &Fmu) -> i32 {
    c.set_ints(&[(3103, 1), (3101, 1)])
}

/// The value reference of a variable by name (the table is read once).
pub fn vr(name: &str) -> u32 {
    static VRS: std::sync::OnceLock<std::collections::HashMap<String, u32>> =
        std::sync::OnceLock::new();
    *VRS.get_or_init(|| {
        wheel_rail_wear::boundary::variables::variables()
            .into_iter()
            .map(|v| (v.name, v.vr))
            .collect()
    })
    .get(name)
    .unwrap_or_else(|| panic!("no variable {name}"))
}

/// The logged messages, one a line: "[status category] message".
pub fn messages(log: &Log) -> String {
    let l = log.lock().unwrap();
    l.iter()
        .map(|(s, c, m)| format!("[{s} {c}] {m}"))
        .collect::<Vec<_>>()
        .join("\n")
}
