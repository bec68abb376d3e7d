//! The exported FMI 2.0 functions: every common, model-exchange and co-simulation function of
//! the standard and no other `fmi2`-prefixed symbol. The interface (fmi2ModelExchange or
//! fmi2CoSimulation) is chosen at fmi2Instantiate; both run on the one [`Instance`].
//!
//! Each function checks its pointers, turns them into slices, and calls the safe
//! [`Instance`] inside `std::panic::catch_unwind`: no panic crosses the
//! C boundary (a caught panic is logged and puts the instance into the Error state). A NULL
//! instance is reported on stderr (there is no logger to report it through). No function touches
//! any global mutable state: everything lives in the instance the importer passes.
#![allow(unsafe_code)]
#![allow(non_snake_case)]

use std::ffi::{CStr, CString, c_char, c_int};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::ptr;

use super::types::*;
use crate::fmu::adapter::Call;
use crate::fmu::fmu_state;
use crate::fmu::instance::{Instance, Interface, LogFn, State, Status, allowed};
use crate::fmu::log::LOG_ERROR;
use crate::handle;

/// The registry tag of FMI 2.0 instances (crate::handle).
const TAG: u64 = 0x5752_5746_4d55_3230; // "WRWFMU20"
/// FMI states of this standard (`fmu_state`: one implementation for FMI 2.0 and 3.0).
const STATE_KIND: fmu_state::Kind = fmu_state::Kind {
    tag: 0x5752_5753_5441_5445, // "WRWSTATE"
    label: "FMUstate",
};

pub use crate::handle::panic_text;

/// Run `f` on the instance behind `c` (looked up among the live instances, held by this call
/// alone), catching panics.
///
/// # Safety
/// None of its own (`c` may be any pointer); unsafe because the exports' closures read the raw
/// argument pointers their callers vouch for.
unsafe fn call(
    c: Component,
    func: &'static str,
    f: impl FnOnce(&mut Instance) -> Status,
) -> FmiStatus {
    handle::call(
        c,
        TAG,
        |why| {
            eprintln!(
                "WheelRailWear: {func} called with {} fmi2Component: refused (fmi2Error)",
                why.words()
            );
            FMI2_ERROR
        },
        FMI2_ERROR,
        |inst: &mut Instance| {
            if inst.logs_calls() {
                inst.log_call(func);
            }
            f(inst) as FmiStatus
        },
        |inst, what| inst.on_panic(func, what),
    )
}

pub(crate) use crate::handle::{slice, slice_mut, text};

pub(crate) fn null_arg(inst: &Instance, func: &'static str, what: &str) -> Status {
    inst.null_arg(func, what)
}

/// Returns "default": the platform types of this FMU are the standard's default ones.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// Returns "2.0".
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// Create an instance for model exchange or co-simulation. Returns NULL, with a message through
/// the logger (or on stderr when there is no logger), if the GUID is not this FMU's, the type is
/// neither, the resource location cannot be read, or a required pointer is NULL.
///
/// # Safety
/// The strings are NULL or NUL-terminated; `functions` is NULL or points to an
/// `fmi2CallbackFunctions` whose logger and environment stay valid for the instance's life.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: FmiString,
    fmu_type: FmiType,
    fmu_guid: FmiString,
    fmu_resource_location: FmiString,
    functions: *const CallbackFunctions,
    _visible: Boolean,
    logging_on: Boolean,
) -> Component {
    let r = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the caller's contract.
        let name = unsafe { text(instance_name) };
        let shown = name.clone().unwrap_or_else(|| "(NULL)".to_string());
        if functions.is_null() {
            eprintln!(
                "WheelRailWear: fmi2Instantiate({shown}): functions (fmi2CallbackFunctions*) is NULL: no instance"
            );
            return ptr::null_mut();
        }
        // SAFETY: non-NULL, the caller's contract.
        let cb = unsafe { *functions };
        let Some(logger) = cb.logger else {
            eprintln!(
                "WheelRailWear: fmi2Instantiate({shown}): the logger callback is NULL: no instance (every error is reported through the logger)"
            );
            return ptr::null_mut();
        };
        let env = cb.component_environment;
        let cname = CString::new(shown.clone()).unwrap_or_default();
        let log: LogFn = Box::new(move |status: Status, cat: &str, msg: &str| {
            let cat = CString::new(cat).unwrap_or_default();
            let msg = CString::new(msg.replace('%', "%%").replace('\0', " ")).unwrap_or_default();
            // SAFETY: the logger and environment are the importer's, valid while the instance
            // lives; the message is a format string without conversions.
            unsafe {
                logger(
                    env,
                    cname.as_ptr(),
                    status as c_int,
                    cat.as_ptr(),
                    msg.as_ptr(),
                )
            }
        });
        let fail = |log: LogFn, msg: &str| {
            log(Status::Error, "logStatusError", msg);
            ptr::null_mut()
        };
        if name.is_none() {
            return fail(log, "fmi2Instantiate: instanceName is NULL");
        }
        let interface = match fmu_type {
            FMI2_MODEL_EXCHANGE => Interface::ModelExchange,
            FMI2_CO_SIMULATION => Interface::CoSimulation,
            _ => {
                return fail(
                    log,
                    &format!(
                        "fmi2Instantiate: fmuType = {fmu_type} is neither fmi2ModelExchange (0) nor fmi2CoSimulation (1)"
                    ),
                );
            }
        };
        // SAFETY: the caller's contract.
        let Some(guid) = (unsafe { text(fmu_guid) }) else {
            return fail(log, "fmi2Instantiate: fmuGUID is NULL");
        };
        // SAFETY: the caller's contract.
        let loc = unsafe { text(fmu_resource_location) };
        let resources = match loc.as_deref() {
            None | Some("") => None,
            Some(loc) => match super::uri::resource_dir(loc) {
                Ok(p) => Some(p),
                Err(e) => {
                    return fail(
                        log,
                        &format!("fmi2Instantiate: fmuResourceLocation {loc:?}: {e}"),
                    );
                }
            },
        };
        match Instance::new(
            &super::adapter::ADAPTER,
            interface,
            &shown,
            &guid,
            resources,
            log,
            logging_on != 0,
        ) {
            Ok(inst) => handle::new(TAG, inst) as Component,
            Err((log, msg)) => fail(log, &msg),
        }
    }));
    r.unwrap_or_else(|p| {
        eprintln!(
            "WheelRailWear: fmi2Instantiate: internal error (panic): {}",
            panic_text(p.as_ref())
        );
        ptr::null_mut()
    })
}

/// Free an instance (NULL is ignored).
///
/// # Safety
/// `c` is NULL or an instance from [`fmi2Instantiate`] not yet freed; it is invalid afterwards.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: Component) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        if let Err(why) = handle::destroy::<Instance>(c, TAG) {
            eprintln!(
                "WheelRailWear: fmi2FreeInstance called with {} fmi2Component: not freed",
                why.words()
            );
        }
    }));
}

/// Turn debug logging on or off, for all categories or the ones named.
///
/// # Safety
/// `c` as in [`fmi2FreeInstance`]; `categories` is NULL or holds `n` NUL-terminated strings.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: Component,
    logging_on: Boolean,
    n: usize,
    categories: *const FmiString,
) -> FmiStatus {
    const F: &str = "fmi2SetDebugLogging";
    // SAFETY: the caller's contract.
    unsafe {
        call(c, F, |inst| {
            let Some(cats) = slice(categories, n) else {
                return null_arg(inst, F, "categories");
            };
            let mut names = Vec::with_capacity(n);
            for &p in cats {
                match text(p) {
                    Some(s) => names.push(s),
                    None => return null_arg(inst, F, "categories[i]"),
                }
            }
            let refs: Vec<&str> = names.iter().map(String::as_str).collect();
            inst.set_debug_logging(logging_on != 0, &refs)
        })
    }
}

/// Set the start (and stop) time; the tolerance is not used (no inner solver with a tolerance).
///
/// # Safety
/// `c` as in [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: Component,
    _tolerance_defined: Boolean,
    _tolerance: Real,
    start_time: Real,
    stop_time_defined: Boolean,
    stop_time: Real,
) -> FmiStatus {
    // SAFETY: the caller's contract.
    unsafe {
        call(c, "fmi2SetupExperiment", |inst| {
            inst.setup_experiment(start_time, (stop_time_defined != 0).then_some(stop_time))
        })
    }
}

/// Enter initialisation mode.
///
/// # Safety
/// `c` as in [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Component) -> FmiStatus {
    // SAFETY: the caller's contract.
    unsafe {
        call(c, "fmi2EnterInitializationMode", |i| {
            i.enter_initialization_mode()
        })
    }
}

/// Leave initialisation mode: reads the profiles, places the wheelset, evaluates the start state.
///
/// # Safety
/// `c` as in [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Component) -> FmiStatus {
    // SAFETY: the caller's contract.
    unsafe {
        call(c, "fmi2ExitInitializationMode", |i| {
            i.exit_initialization_mode()
        })
    }
}

/// End the simulation run.
///
/// # Safety
/// `c` as in [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: Component) -> FmiStatus {
    // SAFETY: the caller's contract.
    unsafe { call(c, "fmi2Terminate", |i| i.terminate()) }
}

/// Back to the state after instantiation, with the start values.
///
/// # Safety
/// `c` as in [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: Component) -> FmiStatus {
    // SAFETY: the caller's contract.
    unsafe { call(c, "fmi2Reset", |i| i.reset()) }
}

macro_rules! accessor {
    ($(#[$doc:meta])* $name:ident, $ptr:ty, $slice:ident, $method:ident) => {
        $(#[$doc])*
        ///
        /// # Safety
        /// `c` as in [`fmi2FreeInstance`]; `vr` and `value` are NULL or hold `nvr` elements.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(
            c: Component,
            vr: *const ValueReference,
            nvr: usize,
            value: $ptr,
        ) -> FmiStatus {
            const F: &str = stringify!($name);
            // SAFETY: the caller's contract.
            unsafe {
                call(c, F, |inst| {
                    let Some(vrs) = slice(vr, nvr) else {
                        return null_arg(inst, F, "vr");
                    };
                    let Some(vals) = $slice(value, nvr) else {
                        return null_arg(inst, F, "value");
                    };
                    inst.$method(vrs, vals)
                })
            }
        }
    };
}

accessor!(
    /// Read Real variables (outputs are brought up to date with the inputs first).
    fmi2GetReal, *mut Real, slice_mut, get_float64
);
accessor!(
    /// Read Integer and Enumeration variables.
    fmi2GetInteger, *mut Integer, slice_mut, get_int
);
accessor!(
    /// Read String variables; the pointers stay valid until the variable is set again or the
    /// instance is freed.
    fmi2GetString, *mut FmiString, slice_mut, get_string
);
accessor!(
    /// Write Real parameters and inputs.
    fmi2SetReal, *const Real, slice, set_float64
);
accessor!(
    /// Write Integer and Enumeration parameters.
    fmi2SetInteger, *const Integer, slice, set_int
);

/// A Boolean getter or setter: this FMU has no Boolean variable (nvr = 0 succeeds).
fn no_booleans(inst: &Instance, func: &'static str, states: u8, vrs: &[u32]) -> Status {
    if !inst.allowed_in(func, states) {
        return Status::Error;
    }
    inst.no_variables(func, vrs, vrs.len())
}

/// Read Boolean variables: this FMU has none (nvr = 0 succeeds).
///
/// # Safety
/// `c` as in [`fmi2FreeInstance`]; `vr` is NULL or holds `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: Component,
    vr: *const ValueReference,
    nvr: usize,
    _value: *mut Boolean,
) -> FmiStatus {
    const F: &str = "fmi2GetBoolean";
    // SAFETY: the caller's contract.
    unsafe {
        call(c, F, |inst| match slice(vr, nvr) {
            Some(vrs) => no_booleans(inst, F, allowed::GET, vrs),
            None => null_arg(inst, F, "vr"),
        })
    }
}

/// Write Boolean variables: this FMU has none (nvr = 0 succeeds).
///
/// # Safety
/// `c` as in [`fmi2FreeInstance`]; `vr` is NULL or holds `nvr` elements.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: Component,
    vr: *const ValueReference,
    nvr: usize,
    _value: *const Boolean,
) -> FmiStatus {
    const F: &str = "fmi2SetBoolean";
    // SAFETY: the caller's contract.
    unsafe {
        call(c, F, |inst| match slice(vr, nvr) {
            Some(vrs) => no_booleans(inst, F, allowed::SET, vrs),
            None => null_arg(inst, F, "vr"),
        })
    }
}

/// Write String parameters (the profiles); the strings are copied.
///
/// # Safety
/// `c` as in [`fmi2FreeInstance`]; `vr` and `value` are NULL or hold `nvr` elements, each string
/// NULL or NUL-terminated.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: Component,
    vr: *const ValueReference,
    nvr: usize,
    value: *const FmiString,
) -> FmiStatus {
    const F: &str = "fmi2SetString";
    // SAFETY: the caller's contract.
    unsafe {
        call(c, F, |inst| {
            let Some(vrs) = slice(vr, nvr) else {
                return null_arg(inst, F, "vr");
            };
            let Some(vals) = slice(value, nvr) else {
                return null_arg(inst, F, "value");
            };
            let strs: Vec<Option<&CStr>> = vals
                .iter()
                .map(|&p| (!p.is_null()).then(|| CStr::from_ptr(p)))
                .collect();
            inst.set_string(vrs, &strs)
        })
    }
}

/// Save the instance's state (a new one, or into `*state` if it already holds one of ours).
///
/// # Safety
/// `c` as in [`fmi2FreeInstance`]; `state` is NULL or points to NULL or to a state from this FMU.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: Component, state: *mut FmuState) -> FmiStatus {
    const F: &str = "fmi2GetFMUstate";
    // SAFETY: the caller's contract.
    unsafe {
        call(c, F, |inst| {
            fmu_state::get(&STATE_KIND, inst, Call::GetFMUState, state)
        })
    }
}

/// Restore a saved state.
///
/// # Safety
/// `c` as in [`fmi2FreeInstance`]; `state` is NULL or a state from this FMU.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: Component, state: FmuState) -> FmiStatus {
    const F: &str = "fmi2SetFMUstate";
    // SAFETY: the caller's contract.
    unsafe {
        call(c, F, |inst| {
            fmu_state::set(&STATE_KIND, inst, Call::SetFMUState, state)
        })
    }
}

/// Free a saved state and set `*state` to NULL (a NULL `*state` is ignored).
///
/// # Safety
/// `c` as in [`fmi2FreeInstance`]; `state` is NULL or points to NULL or to a state from this FMU.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: Component, state: *mut FmuState) -> FmiStatus {
    const F: &str = "fmi2FreeFMUstate";
    // SAFETY: the caller's contract.
    unsafe {
        call(c, F, |inst| {
            fmu_state::free(&STATE_KIND, inst, Call::FreeFMUState, state)
        })
    }
}

/// The size in bytes of a state's serialisation.
///
/// # Safety
/// `c` as in [`fmi2FreeInstance`]; `state` a state from this FMU; `size` writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: Component,
    state: FmuState,
    size: *mut usize,
) -> FmiStatus {
    const F: &str = "fmi2SerializedFMUstateSize";
    // SAFETY: the caller's contract.
    unsafe {
        call(c, F, |inst| {
            fmu_state::serialized_size(&STATE_KIND, inst, Call::SerializedFMUStateSize, state, size)
        })
    }
}

/// Serialise a state into `size` bytes (as [`fmi2SerializedFMUstateSize`] gave).
///
/// # Safety
/// `c` as in [`fmi2FreeInstance`]; `state` a state from this FMU; `bytes` holds `size` bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: Component,
    state: FmuState,
    bytes: *mut Byte,
    size: usize,
) -> FmiStatus {
    const F: &str = "fmi2SerializeFMUstate";
    // SAFETY: the caller's contract.
    unsafe {
        call(c, F, |inst| {
            fmu_state::serialize(
                &STATE_KIND,
                inst,
                Call::SerializeFMUState,
                state,
                bytes as *mut u8,
                size,
            )
        })
    }
}

/// Make a state from its serialisation (into `*state` if it already holds one of ours).
///
/// # Safety
/// `c` as in [`fmi2FreeInstance`]; `bytes` holds `size` bytes; `state` points to NULL or to a
/// state from this FMU.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: Component,
    bytes: *const Byte,
    size: usize,
    state: *mut FmuState,
) -> FmiStatus {
    const F: &str = "fmi2DeSerializeFMUstate";
    // SAFETY: the caller's contract.
    unsafe {
        call(c, F, |inst| {
            fmu_state::deserialize(
                &STATE_KIND,
                inst,
                Call::DeserializeFMUState,
                bytes as *const u8,
                size,
                state,
            )
        })
    }
}

/// The directional derivative of the outputs `unknown` with respect to the inputs `known` along
/// `dv_known` (a central difference inside the FMU: docs/fmu.md, "Directional derivatives").
///
/// # Safety
/// `c` as in [`fmi2FreeInstance`]; `unknown`/`dv_unknown` hold `n_unknown` values, `known`/
/// `dv_known` `n_known` (or are NULL when the count is 0).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: Component,
    unknown: *const ValueReference,
    n_unknown: usize,
    known: *const ValueReference,
    n_known: usize,
    dv_known: *const Real,
    dv_unknown: *mut Real,
) -> FmiStatus {
    const F: &str = "fmi2GetDirectionalDerivative";
    // SAFETY: the caller's contract.
    unsafe {
        call(c, F, |inst| {
            let Some(u) = slice(unknown, n_unknown) else {
                return null_arg(inst, F, "vUnknown_ref");
            };
            let Some(k) = slice(known, n_known) else {
                return null_arg(inst, F, "vKnown_ref");
            };
            let Some(dk) = slice(dv_known, n_known) else {
                return null_arg(inst, F, "dvKnown");
            };
            let Some(du) = slice_mut(dv_unknown, n_unknown) else {
                return null_arg(inst, F, "dvUnknown");
            };
            inst.directional_derivative(u, k, dk, du)
        })
    }
}

/// Model exchange: the time of the next evaluations.
///
/// # Safety
/// `c` as in [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetTime(c: Component, time: Real) -> FmiStatus {
    // SAFETY: the caller's contract.
    unsafe { call(c, "fmi2SetTime", |i| i.set_time(time)) }
}

/// Model exchange: enter event mode (the wear accumulated up to the event).
///
/// # Safety
/// `c` as in [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterEventMode(c: Component) -> FmiStatus {
    // SAFETY: the caller's contract.
    unsafe { call(c, "fmi2EnterEventMode", |i| i.enter_event_mode()) }
}

/// Model exchange: the event's update (a due profile update is made here).
///
/// # Safety
/// `c` as in [`fmi2FreeInstance`]; `info` points to a writable `fmi2EventInfo`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2NewDiscreteStates(c: Component, info: *mut EventInfo2) -> FmiStatus {
    const F: &str = "fmi2NewDiscreteStates";
    // SAFETY: the caller's contract.
    unsafe {
        call(c, F, |inst| {
            if info.is_null() {
                return null_arg(inst, F, "fmi2EventInfo*");
            }
            match inst.new_discrete_states() {
                Ok(e) => {
                    *info = EventInfo2 {
                        new_discrete_states_needed: e.new_discrete_states_needed as Boolean,
                        terminate_simulation: e.terminate_simulation as Boolean,
                        nominals_of_continuous_states_changed: e.nominals_changed as Boolean,
                        values_of_continuous_states_changed: e.values_changed as Boolean,
                        next_event_time_defined: e.next_event_time.is_some() as Boolean,
                        next_event_time: e.next_event_time.unwrap_or(0.0),
                    };
                    Status::Ok
                }
                Err(s) => s,
            }
        })
    }
}

/// Model exchange: leave event mode for the integration.
///
/// # Safety
/// `c` as in [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: Component) -> FmiStatus {
    // SAFETY: the caller's contract.
    unsafe {
        call(c, "fmi2EnterContinuousTimeMode", |i| {
            i.enter_continuous_time_mode()
        })
    }
}

/// Model exchange: an accepted integrator step (the wear and distance accumulate);
/// `*enter_event_mode` asks for an event when a profile update is due.
///
/// # Safety
/// `c` as in [`fmi2FreeInstance`]; the two flags point to writable fmi2Booleans.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: Component,
    _no_set_fmu_state_prior_to_current_point: Boolean,
    enter_event_mode: *mut Boolean,
    terminate_simulation: *mut Boolean,
) -> FmiStatus {
    const F: &str = "fmi2CompletedIntegratorStep";
    // SAFETY: the caller's contract.
    unsafe {
        call(c, F, |inst| {
            if enter_event_mode.is_null() {
                return null_arg(inst, F, "enterEventMode");
            }
            if terminate_simulation.is_null() {
                return null_arg(inst, F, "terminateSimulation");
            }
            match inst.completed_integrator_step() {
                Ok((s, event)) => {
                    *enter_event_mode = event as Boolean;
                    *terminate_simulation = 0;
                    s
                }
                Err(s) => s,
            }
        })
    }
}

macro_rules! no_states {
    ($($(#[$doc:meta])* $name:ident($ptr:ty), $mask:expr, $what:literal;)*) => {
        $(
            $(#[$doc])*
            ///
            /// # Safety
            /// `c` as in [`fmi2FreeInstance`]; the array is never read (its length must be 0).
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn $name(c: Component, _values: $ptr, n: usize) -> FmiStatus {
                const F: &str = stringify!($name);
                // SAFETY: the caller's contract.
                unsafe { call(c, F, |inst| inst.no_continuous_states(F, $mask, n, $what)) }
            }
        )*
    };
}

const ME_GET: u8 =
    allowed::INIT | allowed::EVENT | allowed::CONT | allowed::TERMINATED | allowed::ERROR;

no_states! {
    /// Model exchange: no continuous states (nx = 0).
    fmi2SetContinuousStates(*const Real), allowed::CONT, "nx";
    /// Model exchange: no continuous states (nx = 0).
    fmi2GetContinuousStates(*mut Real), ME_GET, "nx";
    /// Model exchange: no continuous states (nx = 0), so no derivatives.
    fmi2GetDerivatives(*mut Real), ME_GET, "nx";
    /// Model exchange: no event indicators (nz = 0).
    fmi2GetEventIndicators(*mut Real), ME_GET, "ni";
    /// Model exchange: no continuous states (nx = 0).
    fmi2GetNominalsOfContinuousStates(*mut Real), ME_GET | allowed::INSTANTIATED, "nx";
}

/// Not supported (canInterpolateInputs = false: inputs are held over a step): fmi2Error.
///
/// # Safety
/// `c` as in [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: Component,
    _vr: *const ValueReference,
    _nvr: usize,
    _order: *const Integer,
    _value: *const Real,
) -> FmiStatus {
    const F: &str = "fmi2SetRealInputDerivatives";
    // SAFETY: the caller's contract.
    unsafe {
        call(c, F, |inst| {
            if !inst.allowed_in(F, allowed::SET) {
                return Status::Error;
            }
            inst.error(
                F,
                "not supported (canInterpolateInputs = false): inputs are held constant over a step",
            )
        })
    }
}

/// Not supported (maxOutputDerivativeOrder = 0): fmi2Error.
///
/// # Safety
/// `c` as in [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: Component,
    _vr: *const ValueReference,
    _nvr: usize,
    _order: *const Integer,
    _value: *mut Real,
) -> FmiStatus {
    const F: &str = "fmi2GetRealOutputDerivatives";
    // SAFETY: the caller's contract.
    unsafe {
        call(c, F, |inst| {
            if !inst.allowed_in(F, allowed::GET) {
                return Status::Error;
            }
            inst.error(F, "not supported (maxOutputDerivativeOrder = 0)")
        })
    }
}

/// Advance from `t` to `t + h` (synchronously): outputs at the end of the step for the inputs
/// held over it.
///
/// # Safety
/// `c` as in [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: Component,
    current_communication_point: Real,
    communication_step_size: Real,
    _no_set_fmu_state_prior_to_current_point: Boolean,
) -> FmiStatus {
    // SAFETY: the caller's contract.
    unsafe {
        call(c, "fmi2DoStep", |i| {
            i.do_step(current_communication_point, communication_step_size)
        })
    }
}

/// No step runs asynchronously (canRunAsynchronuously = false): fmi2Error.
///
/// # Safety
/// `c` as in [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: Component) -> FmiStatus {
    const F: &str = "fmi2CancelStep";
    // SAFETY: the caller's contract.
    unsafe {
        call(c, F, |inst| {
            inst.error(
                F,
                &format!(
                    "no step is in progress (steps are synchronous); state {}",
                    inst.state_name()
                ),
            )
        })
    }
}

const STATUS_STATES: u8 = allowed::STEP | allowed::TERMINATED | allowed::ERROR;

/// The status kind a status query answers, and how.
type Answer<T> = Option<(StatusKind, fn(&Instance) -> T)>;

/// A status query: `answer` is the one kind the function answers, with its value; every other
/// kind gives fmi2Discard with a log line (steps are synchronous: nothing is pending).
///
/// # Safety
/// `c` as in [`fmi2FreeInstance`]; `value` writable when `kind` is the answered one.
unsafe fn status_query<T>(
    c: Component,
    func: &'static str,
    kind: StatusKind,
    value: *mut T,
    answer: Answer<T>,
) -> FmiStatus {
    // SAFETY: the caller's contract.
    unsafe {
        call(c, func, |inst| {
            if !inst.allowed_in(func, STATUS_STATES) {
                return Status::Error;
            }
            match answer {
                Some((k, get)) if k == kind => {
                    if value.is_null() {
                        return null_arg(inst, func, "value");
                    }
                    *value = get(inst);
                    Status::Ok
                }
                _ => {
                    inst.log(
                        Status::Discard,
                        LOG_ERROR,
                        &format!(
                            "{func}: status kind {kind} is not available from this FMU (steps are synchronous)"
                        ),
                    );
                    Status::Discard
                }
            }
        })
    }
}

/// fmi2DoStepStatus and fmi2PendingStatus are not available (steps are synchronous): fmi2Discard.
///
/// # Safety
/// `c` as in [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(
    c: Component,
    kind: StatusKind,
    value: *mut FmiStatus,
) -> FmiStatus {
    // SAFETY: the caller's contract.
    unsafe { status_query(c, "fmi2GetStatus", kind, value, None) }
}

/// fmi2LastSuccessfulTime: the FMU's time; other kinds: fmi2Discard.
///
/// # Safety
/// `c` as in [`fmi2FreeInstance`]; `value` writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: Component,
    kind: StatusKind,
    value: *mut Real,
) -> FmiStatus {
    let answer: fn(&Instance) -> Real = |i| i.last_successful_time();
    // SAFETY: the caller's contract.
    unsafe {
        status_query(
            c,
            "fmi2GetRealStatus",
            kind,
            value,
            Some((FMI2_LAST_SUCCESSFUL_TIME, answer)),
        )
    }
}

/// No Integer status kind exists: fmi2Discard.
///
/// # Safety
/// `c` as in [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: Component,
    kind: StatusKind,
    value: *mut Integer,
) -> FmiStatus {
    // SAFETY: the caller's contract.
    unsafe { status_query(c, "fmi2GetIntegerStatus", kind, value, None) }
}

/// fmi2Terminated: fmi2False (the FMU never asks to end the run); other kinds: fmi2Discard.
///
/// # Safety
/// `c` as in [`fmi2FreeInstance`]; `value` writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: Component,
    kind: StatusKind,
    value: *mut Boolean,
) -> FmiStatus {
    let answer: fn(&Instance) -> Boolean = |_| 0;
    // SAFETY: the caller's contract.
    unsafe {
        status_query(
            c,
            "fmi2GetBooleanStatus",
            kind,
            value,
            Some((FMI2_TERMINATED, answer)),
        )
    }
}

/// fmi2PendingStatus is not available (no asynchronous step): fmi2Discard.
///
/// # Safety
/// `c` as in [`fmi2FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: Component,
    kind: StatusKind,
    value: *mut FmiString,
) -> FmiStatus {
    // SAFETY: the caller's contract.
    unsafe { status_query(c, "fmi2GetStringStatus", kind, value, None) }
}

/// Whether `c` is in state `s` (for tests).
///
/// # Safety
/// `c` as in [`fmi2FreeInstance`].
pub unsafe fn instance_state(c: Component) -> Option<State> {
    handle::acquire::<Instance>(c, TAG)
        .ok()
        .map(|inst| inst.state())
}
