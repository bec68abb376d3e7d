//! The adapter FMI 3.0 instances get ([`crate::fmu::adapter::Adapter`]): the instantiation token
//! of the FMI 3.0 model description, the `fmi3*` name of each of the instance's operations, the
//! states each is allowed in and FMI 3.0's names of the states.
#![deny(unsafe_code)]

use crate::fmu::adapter::{Adapter, Call, ValueType, View};
use crate::fmu::instance::allowed::*;
use crate::fmu::instance::{Interface, State};

/// The FMI 3.0 adapter.
pub static ADAPTER: Adapter = Adapter {
    token: super::description::instantiation_token,
    token_name: "instantiation token",
    name,
    allowed,
    state_name,
    view: VIEW,
    no_variable: ": this FMU has no variable of this type",
};

/// FMI 3.0's variables: each wear array is one Float64 variable; the Enumerations are read and
/// written as Int64.
const VIEW: View = View {
    arrays: true,
    enumerations: ValueType::Int64,
    type_name: |ty| match ty {
        ValueType::Float64 => "Float64",
        ValueType::Int32 => "Int32",
        ValueType::Int64 => "Int64 (an Enumeration)",
        ValueType::String => "String",
        ValueType::None => "(none)",
    },
};

/// The FMI 3.0 function of a call.
fn name(call: Call) -> &'static str {
    match call {
        Call::Instantiate(Interface::CoSimulation) => "fmi3InstantiateCoSimulation",
        Call::Instantiate(Interface::ModelExchange) => "fmi3InstantiateModelExchange",
        Call::SetDebugLogging => "fmi3SetDebugLogging",
        // the start and stop time are arguments of fmi3EnterInitializationMode
        Call::SetupExperiment | Call::EnterInitializationMode => "fmi3EnterInitializationMode",
        Call::ExitInitializationMode => "fmi3ExitInitializationMode",
        Call::Terminate => "fmi3Terminate",
        Call::Reset => "fmi3Reset",
        Call::GetFloat64 => "fmi3GetFloat64",
        Call::SetFloat64 => "fmi3SetFloat64",
        Call::GetInt32 => "fmi3GetInt32",
        Call::SetInt32 => "fmi3SetInt32",
        Call::GetInt64 => "fmi3GetInt64",
        Call::SetInt64 => "fmi3SetInt64",
        Call::GetString => "fmi3GetString",
        Call::SetString => "fmi3SetString",
        Call::GetFMUState => "fmi3GetFMUState",
        Call::SetFMUState => "fmi3SetFMUState",
        Call::FreeFMUState => "fmi3FreeFMUState",
        Call::SerializedFMUStateSize => "fmi3SerializedFMUStateSize",
        Call::SerializeFMUState => "fmi3SerializeFMUState",
        Call::DeserializeFMUState => "fmi3DeserializeFMUState",
        Call::GetDirectionalDerivative => "fmi3GetDirectionalDerivative",
        Call::DoStep => "fmi3DoStep",
        Call::SetTime => "fmi3SetTime",
        Call::EnterEventMode => "fmi3EnterEventMode",
        Call::UpdateDiscreteStates => "fmi3UpdateDiscreteStates",
        Call::EnterContinuousTimeMode => "fmi3EnterContinuousTimeMode",
        Call::CompletedIntegratorStep => "fmi3CompletedIntegratorStep",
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
        // from continuous-time mode only (FMI 2.0 also allows both in event mode)
        Call::SetTime | Call::EnterEventMode => CONT,
        Call::UpdateDiscreteStates | Call::EnterContinuousTimeMode => EVENT,
        Call::CompletedIntegratorStep => CONT,
    }
}

/// The FMI 3.0 name of a state (co-simulation's initialised state is Step Mode).
fn state_name(s: State) -> &'static str {
    match s {
        State::Instantiated => "Instantiated",
        State::InitializationMode => "InitializationMode",
        State::StepComplete => "StepMode",
        State::Terminated => "Terminated",
        State::Error => "Error",
        State::EventMode => "EventMode",
        State::ContinuousTimeMode => "ContinuousTimeMode",
    }
}
