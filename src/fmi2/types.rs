//! The FMI 2.0 C types, declared from the standard's documented signatures (FMI 2.0.x
//! specification, section 2.1.2 "Platform Dependent Definitions" and 2.1.3–2.1.5): the
//! platform-type set "default" — `fmi2Real` = double, `fmi2Integer` = int, `fmi2Boolean` = int,
//! `fmi2Char` = char, `fmi2String` = const char*, `fmi2Byte` = char, `fmi2ValueReference` =
//! unsigned int, and opaque pointers for the component, its environment and FMU states.
#![allow(unsafe_code)]

use std::ffi::{c_char, c_int, c_uint, c_void};

/// `fmi2Component`: the instance, opaque to the importer.
pub type Component = *mut c_void;
/// `fmi2ComponentEnvironment`: the importer's pointer handed back to its logger.
pub type ComponentEnvironment = *mut c_void;
/// `fmi2FMUstate`: a saved state, opaque to the importer.
pub type FmuState = *mut c_void;
/// `fmi2ValueReference`.
pub type ValueReference = c_uint;
/// `fmi2Real`.
pub type Real = f64;
/// `fmi2Integer`.
pub type Integer = c_int;
/// `fmi2Boolean` (0 false, 1 true).
pub type Boolean = c_int;
/// `fmi2String`.
pub type FmiString = *const c_char;
/// `fmi2Byte`.
pub type Byte = c_char;
/// `fmi2Status` as returned across the C boundary.
pub type FmiStatus = c_int;
/// `fmi2Type`: 0 model exchange, 1 co-simulation.
pub type FmiType = c_int;
/// `fmi2StatusKind`: 0 DoStepStatus, 1 PendingStatus, 2 LastSuccessfulTime, 3 Terminated.
pub type StatusKind = c_int;

/// fmi2OK.
pub const FMI2_OK: FmiStatus = 0;
/// fmi2Warning.
pub const FMI2_WARNING: FmiStatus = 1;
/// fmi2Discard.
pub const FMI2_DISCARD: FmiStatus = 2;
/// fmi2Error.
pub const FMI2_ERROR: FmiStatus = 3;
/// fmi2ModelExchange.
pub const FMI2_MODEL_EXCHANGE: FmiType = 0;
/// fmi2CoSimulation.
pub const FMI2_CO_SIMULATION: FmiType = 1;
/// fmi2DoStepStatus.
pub const FMI2_DO_STEP_STATUS: StatusKind = 0;
/// fmi2PendingStatus.
pub const FMI2_PENDING_STATUS: StatusKind = 1;
/// fmi2LastSuccessfulTime.
pub const FMI2_LAST_SUCCESSFUL_TIME: StatusKind = 2;
/// fmi2Terminated.
pub const FMI2_TERMINATED: StatusKind = 3;

/// `fmi2CallbackLogger`: (environment, instance name, status, category, printf-style message, …).
pub type CallbackLogger = Option<
    unsafe extern "C" fn(ComponentEnvironment, FmiString, FmiStatus, FmiString, FmiString, ...),
>;
/// `fmi2CallbackAllocateMemory`.
pub type CallbackAllocateMemory = Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>;
/// `fmi2CallbackFreeMemory`.
pub type CallbackFreeMemory = Option<unsafe extern "C" fn(*mut c_void)>;
/// `fmi2StepFinished`.
pub type StepFinished = Option<unsafe extern "C" fn(ComponentEnvironment, FmiStatus)>;

/// `fmi2CallbackFunctions`.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct CallbackFunctions {
    /// Logger (required by this FMU).
    pub logger: CallbackLogger,
    /// Not used (canNotUseMemoryManagementFunctions = true).
    pub allocate_memory: CallbackAllocateMemory,
    /// Not used.
    pub free_memory: CallbackFreeMemory,
    /// Not used (no asynchronous steps).
    pub step_finished: StepFinished,
    /// Handed back to the logger.
    pub component_environment: ComponentEnvironment,
}

/// `fmi2EventInfo`.
#[repr(C)]
#[derive(Debug, Clone, Copy, Default)]
pub struct EventInfo2 {
    /// newDiscreteStatesNeeded.
    pub new_discrete_states_needed: Boolean,
    /// terminateSimulation.
    pub terminate_simulation: Boolean,
    /// nominalsOfContinuousStatesChanged.
    pub nominals_of_continuous_states_changed: Boolean,
    /// valuesOfContinuousStatesChanged.
    pub values_of_continuous_states_changed: Boolean,
    /// nextEventTimeDefined.
    pub next_event_time_defined: Boolean,
    /// nextEventTime.
    pub next_event_time: Real,
}
