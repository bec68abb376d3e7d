//! The FMI 3.0 adapter (co-simulation and model exchange): the same instances
//! ([`crate::fmu::instance::Instance`]), the same variable table ([`crate::boundary::variables`])
//! and the same library as the FMI 2.0 one; only the C functions (`fmi3*`, whose names do not
//! collide with the `fmi2*` ones), the words of the messages, two state masks and the model
//! description differ. The wear grids are Float64 arrays of a fixed size there (one variable
//! `left.wearDepth` with `<Dimension start="201"/>` instead of 201 scalars).
//!
//! | module | holds |
//! |---|---|
//! | [`adapter`] | what its instances get: the token, the `fmi3*` names of the instance's operations and the states each is allowed in, the names of the states, the variables with arrays as variables |
//! | [`description`] | the FMI 3.0 `modelDescription.xml` and its instantiation token |
//! | [`types`] | the FMI 3.0 C types, declared from the standard's signatures |
//! | [`export`] | every FMI 3.0 function (`fmi3*`); the unsupported ones log and return fmi3Error |
//!
//! A minimal Rust host of those functions, for the tests, is the `fmi_host` crate.
//!
//! User documentation: `docs/fmu.md` (section FMI 3.0).
pub mod adapter;
pub mod description;
pub mod export;
pub mod types;
