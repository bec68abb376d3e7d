//! The FMI 2.0 co-simulation unit: one instance is one wheelset (two wheels) on the track.
//!
//! | module | holds |
//! |---|---|
//! | [`variables`] | the one variable table (names, value references, units, starts, ranges) |
//! | [`config`] | SI parameters, the enumerations, the evaluator shared with the C API |
//! | [`si`] | the SI state and result structs (also the C API's) |
//! | [`description`] | `modelDescription.xml`, the GUID, the HTML and Markdown variable lists |
//! | [`uri`] | the resource location (`file:` URIs in every spelling) |
//! | [`instance`] | the instance: state machine, values, patch tracking, FMU state |
//! | [`wear`] | the accumulated wear (FMU state), its derived outputs, the profile update |
//! | [`types`], [`export`] | the C types and the exported `fmi2*` functions (the only `unsafe` here) |
//! | [`host`] | a minimal Rust-side host of those functions (tests, benches, examples) |
//!
//! The safe modules deny `unsafe` themselves; only `types`, `export` and `host` allow it. User
//! documentation: `docs/fmu.md`.
pub mod config;
pub mod description;
pub mod export;
pub(crate) mod fmu_state;
pub mod instance;
pub mod si;
pub mod types;
pub mod uri;
pub mod variables;
