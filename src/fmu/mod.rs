//! The neutral FMU layer under both standards' adapters ([`crate::fmi2`], [`crate::fmi3`]): one
//! instance with one value API (FMI 3.0's superset: get and set by value reference with a count
//! of values), the interface (co-simulation or model exchange) a runtime property, the FMU
//! state's implementation, and what the two model descriptions share. It imports neither
//! adapter: each adapter gives its instances an [`adapter::Adapter`] — its function names, its
//! state masks and state names, what its model description calls a variable — and exports the
//! C functions over the instance.
//!
//! | module | holds |
//! |---|---|
//! | [`adapter`] | what each standard's adapter gives the instance: the operations ([`adapter::Call`]), their names and allowed states, the names of the states, the view of the variables ([`adapter::View`]), the token |
//! | [`description`] | what both model descriptions share: the model identifier, units, XML pieces, dependency lists, the token hash |
//! | [`instance`] | the instance: state machine, values, patch tracking, wear accumulation, FMU state, model exchange, directional derivatives |
//! | `fmu_state` | FMU states of both standards: get, set, free, serialise (checksummed), deserialise |
//! | [`log`] | the log categories |
pub mod adapter;
pub mod description;
pub(crate) mod fmu_state;
pub mod instance;
pub mod log;
