//! The FMI 2.0 adapter: the exported `fmi2*` functions (co-simulation and model exchange) over
//! the neutral instance ([`crate::fmu`]), the FMI 2.0 model description and the C types.
//!
//! | module | holds |
//! |---|---|
//! | [`description`] | `modelDescription.xml`, the GUID, the log categories, the HTML and Markdown variable lists |
//! | [`uri`] | the resource location (`file:` URIs in every spelling) |
//! | [`types`], [`export`] | the C types and the exported `fmi2*` functions (the only `unsafe` here) |
//!
//! User documentation: `docs/fmu.md`.
pub mod description;
pub mod export;
pub mod types;
pub mod uri;

use crate::fmu::instance::{Adapter, Api};

/// The FMI 2.0 adapter: the GUID of its description; its words are the instance's own.
pub static ADAPTER: Adapter = Adapter {
    api: Api::Fmi2,
    token: description::guid,
    token_name: "GUID",
    instantiate: ["fmi2Instantiate", "fmi2Instantiate"],
    words: str::to_string,
};
