//! The adapter FMI 2.0 instances get ([`crate::fmu::adapter::Adapter`]): the GUID of the FMI 2.0
//! model description, the `fmi2*` name of each of the instance's operations, the states each is
//! allowed in and FMI 2.0's names of the states.
#![deny(unsafe_code)]

use crate::fmu::adapter::{Adapter, Call, View};
use crate::fmu::instance::State;
use crate::fmu::instance::allowed::*;

/// The FMI 2.0 adapter.
pub static ADAPTER: Adapter = Adapter {
    token: super::description::guid,
    token_name: "GUID",
    name,
    allowed,
    state_name,
    view: View::TABLE,
    no_variable: " is not a Boolean variable: this FMU has none",
};

/// The FMI 2.0 function of a call.
fn name(call: Call) -> &'static str {
    match call {
        Call::Instantiate(_) => "fmi2Instantiate",
        Call::SetDebugLogging => "fmi2SetDebugLogging",
        Call::SetupExperiment => "fmi2SetupExperiment",
        Call::EnterInitializationMode => "fmi2EnterInitializationMode",
        Call::ExitInitializationMode => "fmi2ExitInitializationMode",
        Call::Terminate => "fmi2Terminate",
        Call::Reset => "fmi2Reset",
        Call::GetFloat64 => "fmi2GetReal",
        Call::SetFloat64 => "fmi2SetReal",
        // Integers and Enumerations are both fmi2Integer
        Call::GetInt32 | Call::GetInt64 => "fmi2GetInteger",
        Call::SetInt32 | Call::SetInt64 => "fmi2SetInteger",
        Call::GetString => "fmi2GetString",
        Call::SetString => "fmi2SetString",
        Call::GetFMUState => "fmi2GetFMUstate",
        Call::SetFMUState => "fmi2SetFMUstate",
        Call::FreeFMUState => "fmi2FreeFMUstate",
        Call::SerializedFMUStateSize => "fmi2SerializedFMUstateSize",
        Call::SerializeFMUState => "fmi2SerializeFMUstate",
        Call::DeserializeFMUState => "fmi2DeSerializeFMUstate",
        Call::GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
        Call::DoStep => "fmi2DoStep",
        Call::SetTime => "fmi2SetTime",
        Call::EnterEventMode => "fmi2EnterEventMode",
        Call::UpdateDiscreteStates => "fmi2NewDiscreteStates",
        Call::EnterContinuousTimeMode => "fmi2EnterContinuousTimeMode",
        Call::CompletedIntegratorStep => "fmi2CompletedIntegratorStep",
    }
}

/// The states a call is allowed in.
fn allowed(call: Call) -> u8 {
    match call {
        Call::Instantiate(_)
        | Call::SetDebugLogging
        | Call::Reset
        | Call::GetFMUState
        | Call::SetFMUState
        | Call::FreeFMUState
        | Call::SerializedFMUStateSize
        | Call::SerializeFMUState
        | Call::DeserializeFMUState => ANY,
        Call::SetupExperiment | Call::EnterInitializationMode => INSTANTIATED,
        Call::ExitInitializationMode => INIT,
        Call::Terminate => RUNNING,
        Call::GetFloat64 | Call::GetInt32 | Call::GetInt64 | Call::GetString => GET,
        Call::SetFloat64 | Call::SetInt32 | Call::SetInt64 | Call::SetString => SET,
        Call::GetDirectionalDerivative => INIT | RUNNING | TERMINATED,
        Call::DoStep => STEP,
        Call::SetTime | Call::EnterEventMode => EVENT | CONT,
        Call::UpdateDiscreteStates | Call::EnterContinuousTimeMode => EVENT,
        Call::CompletedIntegratorStep => CONT,
    }
}

/// The FMI 2.0 name of a state.
fn state_name(s: State) -> &'static str {
    match s {
        State::Instantiated => "Instantiated",
        State::InitializationMode => "InitializationMode",
        State::StepComplete => "StepComplete",
        State::Terminated => "Terminated",
        State::Error => "Error",
        State::EventMode => "EventMode",
        State::ContinuousTimeMode => "ContinuousTimeMode",
    }
}
