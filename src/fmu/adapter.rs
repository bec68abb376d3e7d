//! What a standard's adapter gives the neutral instance: the instance's operations ([`Call`])
//! and, per standard ([`Adapter`]), the function name of each, the states each is allowed in
//! (sets of [`allowed`](super::instance::allowed) bits), the names of the states, what its
//! model description calls a variable ([`View`], the terms of the value API's lookup), and the
//! token its model description carries. The instance writes every message and checks every
//! state through these, so a message names the functions and states of the standard the
//! importer calls; no text is translated afterwards.
#![deny(unsafe_code)]

use super::instance::{Interface, State};

/// The instance's operations, as each standard's adapter names them (its [`Adapter::name`]).
/// The names are those of the standard's functions: `SetupExperiment` is `fmi2SetupExperiment`
/// in FMI 2.0 and part of `fmi3EnterInitializationMode` in FMI 3.0; `GetFloat64` is
/// `fmi2GetReal` and `fmi3GetFloat64`; `GetInt32` and `GetInt64` are both `fmi2GetInteger`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Call {
    /// Instantiation for an interface.
    Instantiate(Interface),
    /// Debug logging on or off.
    SetDebugLogging,
    /// The start and stop time.
    SetupExperiment,
    /// Into initialisation mode.
    EnterInitializationMode,
    /// Out of initialisation mode.
    ExitInitializationMode,
    /// The end of the run.
    Terminate,
    /// Back to the start values.
    Reset,
    /// Read Float64 (FMI 2.0: Real) values.
    GetFloat64,
    /// Write Float64 (FMI 2.0: Real) values.
    SetFloat64,
    /// Read Int32 (FMI 2.0: Integer) values.
    GetInt32,
    /// Write Int32 (FMI 2.0: Integer) values.
    SetInt32,
    /// Read Int64 values (FMI 3.0's Enumerations).
    GetInt64,
    /// Write Int64 values (FMI 3.0's Enumerations).
    SetInt64,
    /// Read String values.
    GetString,
    /// Write String values.
    SetString,
    /// Save the instance's state.
    GetFMUState,
    /// Restore a saved state.
    SetFMUState,
    /// Free a saved state.
    FreeFMUState,
    /// The size of a state's serialisation.
    SerializedFMUStateSize,
    /// Serialise a state.
    SerializeFMUState,
    /// A state from its serialisation.
    DeserializeFMUState,
    /// The directional derivatives.
    GetDirectionalDerivative,
    /// A co-simulation step.
    DoStep,
    /// Model exchange: the time.
    SetTime,
    /// Model exchange: into event mode.
    EnterEventMode,
    /// Model exchange: the event's update (FMI 2.0 `fmi2NewDiscreteStates`).
    UpdateDiscreteStates,
    /// Model exchange: into continuous-time mode.
    EnterContinuousTimeMode,
    /// Model exchange: an accepted integrator step.
    CompletedIntegratorStep,
}

/// What a standard's adapter gives its instances ([`crate::fmi2::adapter::ADAPTER`],
/// [`crate::fmi3::adapter::ADAPTER`]).
pub struct Adapter {
    /// The GUID (FMI 2.0) or instantiation token (FMI 3.0) of the adapter's model description.
    pub token: fn() -> String,
    /// What the token is called in messages ("GUID", "instantiation token").
    pub token_name: &'static str,
    /// The standard's function that makes a call.
    pub name: fn(Call) -> &'static str,
    /// The states a call is allowed in (a set of [`allowed`](super::instance::allowed) bits):
    /// any other refuses it, with a message that names the states.
    pub allowed: fn(Call) -> u8,
    /// The standard's name of a state.
    pub state_name: fn(State) -> &'static str,
    /// What the standard's model description calls a variable: the terms of the value API.
    pub view: View,
    /// What follows "value reference {vr}" in the message of a getter or setter of a type this
    /// FMU has no variable of.
    pub no_variable: &'static str,
}

/// The value types of the instance's value API.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ValueType {
    /// The Real variables of the table.
    Float64,
    /// The Integer variables, and the Enumerations in a view that reads them so.
    Int32,
    /// The Enumerations in a view that reads them as 64-bit.
    Int64,
    /// The String variables.
    String,
    /// A type this FMU has no variable of.
    None,
}

/// What a model description calls a variable, for the lookup of value references: the table's
/// rows as they are ([`View::TABLE`], FMI 2.0's description), or with each wear array one
/// variable (FMI 3.0's).
pub struct View {
    /// Each wear array is one variable of its
    /// [`WEAR_POINTS`](crate::boundary::variables::WEAR_POINTS) values, at the value reference of
    /// its (unused) element 0; its elements are none. Else the elements are scalar variables and
    /// the arrays none.
    pub arrays: bool,
    /// The type the Enumerations are read and written as: [`ValueType::Int32`] (with the
    /// Integers) or [`ValueType::Int64`].
    pub enumerations: ValueType,
    /// A type's name in messages.
    pub type_name: fn(ValueType) -> &'static str,
}

impl View {
    /// The variable table's own terms: its rows are the variables, the types are its types
    /// (Real, Integer with the Enumerations, String).
    pub const TABLE: View = View {
        arrays: false,
        enumerations: ValueType::Int32,
        type_name: |ty| match ty {
            ValueType::Float64 => "Real",
            ValueType::Int32 | ValueType::Int64 => "Integer",
            ValueType::String => "String",
            ValueType::None => "(none)",
        },
    };
}

/// The function a message names: one of the instance's operations (named by the adapter), or
/// a function of the adapter's own, by its name.
pub trait Func: Copy {
    /// The function's name under `adapter`.
    fn name(self, adapter: &Adapter) -> &'static str;
}

impl Func for Call {
    fn name(self, adapter: &Adapter) -> &'static str {
        (adapter.name)(self)
    }
}

impl Func for &'static str {
    fn name(self, _: &Adapter) -> &'static str {
        self
    }
}
