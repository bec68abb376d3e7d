//! The neutral FMU instance under both standards' adapters ([`crate::fmi2`], [`crate::fmi3`]):
//! one instance with a value API by value reference, the interface (co-simulation or model
//! exchange) a runtime property, and the FMU state's implementation.
//!
//! | module | holds |
//! |---|---|
//! | [`adapter`] | what each standard's adapter gives the instance: the operations ([`adapter::Call`]) and their names, the names of the states, the token |
//! | [`description`] | what both model descriptions share: units, XML pieces, dependency lists, the token hash |
//! | [`instance`] | the instance: state machine, values, patch tracking, wear accumulation, FMU state, model exchange, directional derivatives |
//! | [`fmu_state`] | FMU states of both standards: get, set, free, serialise (checksummed), deserialise |
//! | [`log`] | the log categories |
pub mod adapter;
pub mod description;
pub(crate) mod fmu_state;
pub mod instance;
pub mod log;
