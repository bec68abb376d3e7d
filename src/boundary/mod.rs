//! The boundary shared by the FMI 2.0 and FMI 3.0 adapters and the C API: SI in and out, the
//! parameters and their enumerations, the one variable table, the evaluator, the status bits.
//!
//! | module | holds |
//! |---|---|
//! | [`variables`] | the one variable table (names, value references, units, starts, ranges, what each parameter acts on) |
//! | [`config`] | SI parameters, the enumeration tables, the evaluator (SI state in, checked, solved by the core, SI result out) |
//! | [`si`] | the SI state and result structs (`#[repr(C)]`: also the C API's) |
//! | [`status`] | every status bit of an evaluation, in one table |
//!
//! Safe Rust (`#![deny(unsafe_code)]` in each module).
pub mod config;
pub mod si;
pub mod status;
pub mod variables;
