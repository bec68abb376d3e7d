//! The FMI 2.0 adapter: the exported `fmi2*` functions (co-simulation and model exchange) over
//! the neutral instance ([`crate::fmu`]), the FMI 2.0 model description and the C types.
//!
//! | module | holds |
//! |---|---|
//! | [`adapter`] | what its instances get: the GUID, the `fmi2*` names of the instance's operations and the states each is allowed in, the names of the states, the variables as the table has them |
//! | [`description`] | `modelDescription.xml`, the GUID, the HTML and Markdown variable lists |
//! | [`uri`] | the resource location (`file:` URIs in every spelling) |
//! | [`types`], [`export`] | the C types and the exported `fmi2*` functions (the only `unsafe` here) |
//!
//! User documentation: `docs/fmu.md`.
pub mod adapter;
pub mod description;
pub mod export;
pub mod types;
pub mod uri;
