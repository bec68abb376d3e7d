//! The exported FMI 3.0 functions: every function of the FMI 3.0 standard (common,
//! co-simulation, model exchange, scheduled execution) and no other `fmi3`-prefixed symbol. The
//! names do not collide with the `fmi2*` ones, so the one library serves both FMUs.
//!
//! Co-simulation and model exchange run the same [`Instance`] as FMI 2.0, with this standard's
//! adapter ([`super::adapter`]: its messages name the FMI 3.0 functions; `nValues` on every get
//! and set is the instance's count, an array variable holding
//! [`WEAR_POINTS`](crate::boundary::variables::WEAR_POINTS) values). Checked here: the
//! instantiation token, a NULL `resourcePath` (no resource folder), a NULL
//! `instanceEnvironment` (handed back as it is) and a NULL `logMessage` (errors and warnings then
//! go to stderr, debug messages nowhere). Model exchange (`fmi3InstantiateModelExchange`) has no
//! continuous states and makes profile updates as events; the directional derivatives are the
//! instance's.
//! Scheduled execution, event mode in co-simulation, clocks, configuration mode, adjoint
//! derivatives and dependencies are not supported: those functions log and return fmi3Error (the
//! instantiation function returns NULL).
//!
//! Each function checks its pointers and runs inside `std::panic::catch_unwind`: no panic
//! crosses the C boundary (a caught panic is logged and puts the instance into the Error state).
#![allow(unsafe_code)]
#![allow(non_snake_case)]

use std::ffi::{CStr, CString, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;
use std::ptr;

use super::types::*;
use crate::fmu::adapter::Call;
use crate::fmu::fmu_state;
use crate::fmu::instance::{Instance, Interface, LogFn, Status, allowed};
use crate::handle;
use crate::handle::{panic_text, slice, slice_mut, text};

/// The registry tag of FMI 3.0 instances (crate::handle).
const TAG: u64 = 0x5752_5746_4d55_3330; // "WRWFMU30"
/// FMI states of this standard (`fmu_state`: one implementation for FMI 2.0 and 3.0).
const STATE_KIND: fmu_state::Kind = fmu_state::Kind {
    tag: 0x5752_5753_5441_5433, // "WRWSTAT3"
    label: "FMUState",
};

/// Run `f` on the instance behind `c` (looked up among the live instances, held by this call
/// alone), catching panics.
///
/// # Safety
/// None of its own (`c` may be any pointer); unsafe because the exports' closures read the raw
/// argument pointers their callers vouch for.
unsafe fn call(
    c: Instance3,
    func: &'static str,
    f: impl FnOnce(&mut Instance) -> Status,
) -> Status3 {
    handle::call(
        c,
        TAG,
        |why| {
            eprintln!(
                "WheelRailWear: {func} called with {} fmi3Instance: refused (fmi3Error)",
                why.words()
            );
            FMI3_ERROR
        },
        FMI3_ERROR,
        |inst: &mut Instance| {
            if inst.logs_calls() {
                inst.log_call(func);
            }
            f(inst) as Status3
        },
        |inst, what| inst.on_panic(func, what),
    )
}

fn null_arg(inst: &Instance, func: &'static str, what: &str) -> Status {
    inst.null_arg(func, what)
}

/// The logger of an instance: the importer's `logMessage`, or stderr for errors and warnings
/// when it is NULL.
fn logger(name: &str, env: InstanceEnvironment, log: LogMessageCallback) -> LogFn {
    match log {
        Some(f) => Box::new(move |status: Status, cat: &str, msg: &str| {
            let cat = CString::new(cat).unwrap_or_default();
            let msg = CString::new(msg.replace('\0', " ")).unwrap_or_default();
            // SAFETY: the callback and environment are the importer's, valid while the
            // instance lives (FMI 3.0: the environment may be NULL; it is only handed back).
            unsafe { f(env, status as Status3, cat.as_ptr(), msg.as_ptr()) }
        }),
        None => {
            let name = name.to_string();
            Box::new(move |status: Status, cat: &str, msg: &str| {
                if status >= Status::Warning {
                    eprintln!("WheelRailWear({name}) [{cat}]: {msg}");
                }
            })
        }
    }
}

/// Report a refused instantiation through the logger (or stderr) and return NULL.
fn refuse(log: &LogFn, msg: &str) -> Instance3 {
    log(Status::Error, "logStatusError", msg);
    ptr::null_mut()
}

/// Returns "3.0".
#[unsafe(no_mangle)]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

/// Turn debug logging on or off, for all categories or the ones named.
///
/// # Safety
/// `c` as in [`fmi3FreeInstance`]; `categories` is NULL or holds `n` NUL-terminated strings.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    c: Instance3,
    logging_on: Boolean3,
    n: usize,
    categories: *const String3,
) -> Status3 {
    const F: &str = "fmi3SetDebugLogging";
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
            inst.set_debug_logging(logging_on, &refs)
        })
    }
}

/// Create a model-exchange instance (the same instance and checks as
/// [`fmi3InstantiateCoSimulation`]).
///
/// # Safety
/// The strings are NULL or NUL-terminated; `log_message` is NULL or valid, and it and `env` stay
/// valid for the instance's life.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    instance_name: String3,
    token: String3,
    resource_path: String3,
    _visible: Boolean3,
    logging_on: Boolean3,
    env: InstanceEnvironment,
    log_message: LogMessageCallback,
) -> Instance3 {
    // SAFETY: the caller's contract.
    unsafe {
        instantiate(
            "fmi3InstantiateModelExchange",
            Interface::ModelExchange,
            instance_name,
            token,
            resource_path,
            logging_on,
            env,
            log_message,
        )
    }
}

/// An instance for `interface` (the common part of the two instantiation functions).
///
/// # Safety
/// As [`fmi3InstantiateCoSimulation`].
#[allow(clippy::too_many_arguments)]
unsafe fn instantiate(
    func: &'static str,
    interface: Interface,
    instance_name: String3,
    token: String3,
    resource_path: String3,
    logging_on: Boolean3,
    env: InstanceEnvironment,
    log_message: LogMessageCallback,
) -> Instance3 {
    let r = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the caller's contract.
        let name = unsafe { text(instance_name) };
        let shown = name.clone().unwrap_or_else(|| "(NULL)".to_string());
        let log = logger(&shown, env, log_message);
        if name.is_none() {
            return refuse(&log, &format!("{func}: instanceName is NULL"));
        }
        // SAFETY: the caller's contract.
        let Some(token) = (unsafe { text(token) }) else {
            return refuse(&log, &format!("{func}: instantiationToken is NULL"));
        };
        // SAFETY: the caller's contract.
        let resources = unsafe { text(resource_path) }
            .filter(|p| !p.is_empty())
            .map(PathBuf::from);
        match Instance::new(
            &super::adapter::ADAPTER,
            interface,
            &shown,
            &token,
            resources,
            log,
            logging_on,
        ) {
            Ok(inst) => handle::new(TAG, inst) as Instance3,
            Err((log, msg)) => refuse(&log, &msg),
        }
    }));
    r.unwrap_or_else(|p| {
        eprintln!(
            "WheelRailWear: {func}: internal error (panic): {}",
            panic_text(p.as_ref())
        );
        ptr::null_mut()
    })
}

/// Not supported (the FMU is co-simulation only): logs and returns NULL.
///
/// # Safety
/// The strings are NULL or NUL-terminated; `log_message` NULL or valid.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    instance_name: String3,
    _token: String3,
    _resource_path: String3,
    _visible: Boolean3,
    _logging_on: Boolean3,
    env: InstanceEnvironment,
    log_message: LogMessageCallback,
    _clock_update: ClockUpdateCallback,
    _lock: LockPreemptionCallback,
    _unlock: UnlockPreemptionCallback,
) -> Instance3 {
    // SAFETY: the caller's contract.
    let name = unsafe { text(instance_name) }.unwrap_or_else(|| "(NULL)".into());
    let log = logger(&name, env, log_message);
    refuse(
        &log,
        "fmi3InstantiateScheduledExecution: this FMU supports co-simulation only (the model description has no <ScheduledExecution>)",
    )
}

/// Create a co-simulation instance. Returns NULL, with a message through `logMessage` (or on
/// stderr when it is NULL), if the instantiation token is not this FMU's, the instance name or
/// token is NULL, or event mode is asked for (hasEventMode = false). `resourcePath` is a native
/// path to the FMU's `resources/` folder, or NULL (profile files only by absolute path);
/// `instanceEnvironment` may be NULL; the intermediate-update callback and the required
/// intermediate variables are not used (providesIntermediateUpdate = false), and the FMU never
/// returns early.
///
/// # Safety
/// The strings are NULL or NUL-terminated; `required` is NULL or holds `n_required` values; the
/// callbacks are NULL or valid, and they and `env` stay valid for the instance's life.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instance_name: String3,
    token: String3,
    resource_path: String3,
    _visible: Boolean3,
    logging_on: Boolean3,
    event_mode_used: Boolean3,
    _early_return_allowed: Boolean3,
    _required: *const ValueReference3,
    _n_required: usize,
    env: InstanceEnvironment,
    log_message: LogMessageCallback,
    _intermediate_update: IntermediateUpdateCallback,
) -> Instance3 {
    const F: &str = "fmi3InstantiateCoSimulation";
    if event_mode_used {
        // SAFETY: the caller's contract.
        let name = unsafe { text(instance_name) }.unwrap_or_else(|| "(NULL)".into());
        return refuse(
            &logger(&name, env, log_message),
            &format!(
                "{F}: eventModeUsed = true, but this FMU has no event mode in co-simulation (hasEventMode = false)"
            ),
        );
    }
    // SAFETY: the caller's contract.
    unsafe {
        instantiate(
            F,
            Interface::CoSimulation,
            instance_name,
            token,
            resource_path,
            logging_on,
            env,
            log_message,
        )
    }
}

/// Free an instance (NULL is ignored).
///
/// # Safety
/// `c` is NULL or an instance from [`fmi3InstantiateCoSimulation`] not yet freed; it is invalid
/// afterwards.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeInstance(c: Instance3) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        if let Err(why) = handle::destroy::<Instance>(c, TAG) {
            eprintln!(
                "WheelRailWear: fmi3FreeInstance called with {} fmi3Instance: not freed",
                why.words()
            );
        }
    }));
}

/// Enter initialisation mode with the start (and stop) time; the tolerance is not used.
///
/// # Safety
/// `c` as in [`fmi3FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    c: Instance3,
    _tolerance_defined: Boolean3,
    _tolerance: Float64,
    start_time: Float64,
    stop_time_defined: Boolean3,
    stop_time: Float64,
) -> Status3 {
    // SAFETY: the caller's contract.
    unsafe {
        call(c, "fmi3EnterInitializationMode", |inst| {
            let s = inst.setup_experiment(start_time, stop_time_defined.then_some(stop_time));
            if s != Status::Ok {
                return s;
            }
            inst.enter_initialization_mode()
        })
    }
}

/// Leave initialisation mode: reads the profiles, places the wheelset, evaluates the start
/// state; the instance is then in Step Mode (co-simulation) or Event Mode (model exchange).
///
/// # Safety
/// `c` as in [`fmi3FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ExitInitializationMode(c: Instance3) -> Status3 {
    // SAFETY: the caller's contract.
    unsafe {
        call(c, "fmi3ExitInitializationMode", |i| {
            i.exit_initialization_mode()
        })
    }
}

/// End the simulation run.
///
/// # Safety
/// `c` as in [`fmi3FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Terminate(c: Instance3) -> Status3 {
    // SAFETY: the caller's contract.
    unsafe { call(c, "fmi3Terminate", |i| i.terminate()) }
}

/// Back to the state after instantiation, with the start values.
///
/// # Safety
/// `c` as in [`fmi3FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Reset(c: Instance3) -> Status3 {
    // SAFETY: the caller's contract.
    unsafe { call(c, "fmi3Reset", |i| i.reset()) }
}

/// An unsupported function of an instance: log why and return fmi3Error.
///
/// # Safety
/// `c` as in [`fmi3FreeInstance`].
unsafe fn unsupported(c: Instance3, func: &'static str, why: &str) -> Status3 {
    // SAFETY: the caller's contract.
    unsafe {
        call(c, func, |inst| {
            inst.error(func, &format!("not supported: {why}"))
        })
    }
}

/// Read Float64 variables (scalars, and arrays as all their elements); `nValues` must be the
/// number of values the value references hold.
///
/// # Safety
/// `c` as in [`fmi3FreeInstance`]; `vr` holds `nvr` and `value` `n_values` elements (or NULL
/// when the count is 0).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetFloat64(
    c: Instance3,
    vr: *const ValueReference3,
    nvr: usize,
    value: *mut Float64,
    n_values: usize,
) -> Status3 {
    const F: &str = "fmi3GetFloat64";
    // SAFETY: the caller's contract.
    unsafe {
        call(c, F, |inst| {
            let Some(vrs) = slice(vr, nvr) else {
                return null_arg(inst, F, "valueReferences");
            };
            let Some(vals) = slice_mut(value, n_values) else {
                return null_arg(inst, F, "values");
            };
            inst.get_float64(vrs, vals)
        })
    }
}

/// Write Float64 parameters and inputs (no array is settable).
///
/// # Safety
/// As [`fmi3GetFloat64`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetFloat64(
    c: Instance3,
    vr: *const ValueReference3,
    nvr: usize,
    value: *const Float64,
    n_values: usize,
) -> Status3 {
    const F: &str = "fmi3SetFloat64";
    // SAFETY: the caller's contract.
    unsafe {
        call(c, F, |inst| {
            let Some(vrs) = slice(vr, nvr) else {
                return null_arg(inst, F, "valueReferences");
            };
            let Some(vals) = slice(value, n_values) else {
                return null_arg(inst, F, "values");
            };
            inst.set_float64(vrs, vals)
        })
    }
}

macro_rules! int_access {
    ($(#[$doc:meta])* $get:ident, $set:ident, $t:ty) => {
        $(#[$doc])*
        ///
        /// # Safety
        /// As [`fmi3GetFloat64`].
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $get(
            c: Instance3,
            vr: *const ValueReference3,
            nvr: usize,
            value: *mut $t,
            n_values: usize,
        ) -> Status3 {
            const F: &str = stringify!($get);
            // SAFETY: the caller's contract.
            unsafe {
                call(c, F, |inst| {
                    let Some(vrs) = slice(vr, nvr) else {
                        return null_arg(inst, F, "valueReferences");
                    };
                    let Some(vals) = slice_mut(value, n_values) else {
                        return null_arg(inst, F, "values");
                    };
                    inst.get_int::<$t>(vrs, vals)
                })
            }
        }

        $(#[$doc])*
        ///
        /// # Safety
        /// As [`fmi3GetFloat64`].
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $set(
            c: Instance3,
            vr: *const ValueReference3,
            nvr: usize,
            value: *const $t,
            n_values: usize,
        ) -> Status3 {
            const F: &str = stringify!($set);
            // SAFETY: the caller's contract.
            unsafe {
                call(c, F, |inst| {
                    let Some(vrs) = slice(vr, nvr) else {
                        return null_arg(inst, F, "valueReferences");
                    };
                    let Some(vals) = slice(value, n_values) else {
                        return null_arg(inst, F, "values");
                    };
                    inst.set_int::<$t>(vrs, vals)
                })
            }
        }
    };
}

int_access!(
    /// Read or write the Int32 variables (`strips`, `elements`, `S.patches`, `status`,
    /// `profileUpdates`).
    fmi3GetInt32, fmi3SetInt32, i32
);
int_access!(
    /// Read or write the Enumerations (FMI 3.0 accesses them as Int64; items are 1-based).
    fmi3GetInt64, fmi3SetInt64, i64
);

macro_rules! no_variables {
    ($(#[$doc:meta])* $get:ident, $set:ident, $t:ty) => {
        $(#[$doc])*
        ///
        /// # Safety
        /// As [`fmi3GetFloat64`].
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $get(
            c: Instance3,
            vr: *const ValueReference3,
            nvr: usize,
            _value: *mut $t,
            n_values: usize,
        ) -> Status3 {
            const F: &str = stringify!($get);
            // SAFETY: the caller's contract.
            unsafe { call(c, F, |inst| none_of_type(inst, F, vr, nvr, n_values, allowed::GET)) }
        }

        $(#[$doc])*
        ///
        /// # Safety
        /// As [`fmi3GetFloat64`].
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $set(
            c: Instance3,
            vr: *const ValueReference3,
            nvr: usize,
            _value: *const $t,
            n_values: usize,
        ) -> Status3 {
            const F: &str = stringify!($set);
            // SAFETY: the caller's contract.
            unsafe { call(c, F, |inst| none_of_type(inst, F, vr, nvr, n_values, allowed::SET)) }
        }
    };
}

/// A getter or setter of a type the FMU has no variable of: OK for no value references, else
/// fmi3Error naming the first.
///
/// # Safety
/// `vr` is NULL or holds `nvr` elements.
unsafe fn none_of_type(
    inst: &Instance,
    func: &'static str,
    vr: *const ValueReference3,
    nvr: usize,
    n_values: usize,
    states: u8,
) -> Status {
    if !inst.allowed_in(func, states) {
        return Status::Error;
    }
    // SAFETY: the caller's contract.
    let Some(vrs) = (unsafe { slice(vr, nvr) }) else {
        return null_arg(inst, func, "valueReferences");
    };
    inst.no_variables(func, vrs, n_values)
}

no_variables!(
    /// This FMU has no Float32 variable (nValueReferences = 0 succeeds).
    fmi3GetFloat32, fmi3SetFloat32, Float32
);
no_variables!(
    /// This FMU has no Int8 variable (nValueReferences = 0 succeeds).
    fmi3GetInt8, fmi3SetInt8, i8
);
no_variables!(
    /// This FMU has no UInt8 variable (nValueReferences = 0 succeeds).
    fmi3GetUInt8, fmi3SetUInt8, u8
);
no_variables!(
    /// This FMU has no Int16 variable (nValueReferences = 0 succeeds).
    fmi3GetInt16, fmi3SetInt16, i16
);
no_variables!(
    /// This FMU has no UInt16 variable (nValueReferences = 0 succeeds).
    fmi3GetUInt16, fmi3SetUInt16, u16
);
no_variables!(
    /// This FMU has no UInt32 variable (nValueReferences = 0 succeeds).
    fmi3GetUInt32, fmi3SetUInt32, u32
);
no_variables!(
    /// This FMU has no UInt64 variable (nValueReferences = 0 succeeds).
    fmi3GetUInt64, fmi3SetUInt64, u64
);
no_variables!(
    /// This FMU has no Boolean variable (nValueReferences = 0 succeeds).
    fmi3GetBoolean, fmi3SetBoolean, Boolean3
);

/// Read String variables; the pointers stay valid until the variable is set again or the
/// instance is freed.
///
/// # Safety
/// As [`fmi3GetFloat64`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetString(
    c: Instance3,
    vr: *const ValueReference3,
    nvr: usize,
    value: *mut String3,
    n_values: usize,
) -> Status3 {
    const F: &str = "fmi3GetString";
    // SAFETY: the caller's contract.
    unsafe {
        call(c, F, |inst| {
            let Some(vrs) = slice(vr, nvr) else {
                return null_arg(inst, F, "valueReferences");
            };
            let Some(vals) = slice_mut(value, n_values) else {
                return null_arg(inst, F, "values");
            };
            inst.get_string(vrs, vals)
        })
    }
}

/// Write String parameters (the profiles); the strings are copied.
///
/// # Safety
/// As [`fmi3GetFloat64`]; each string NULL or NUL-terminated.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetString(
    c: Instance3,
    vr: *const ValueReference3,
    nvr: usize,
    value: *const String3,
    n_values: usize,
) -> Status3 {
    const F: &str = "fmi3SetString";
    // SAFETY: the caller's contract.
    unsafe {
        call(c, F, |inst| {
            let Some(vrs) = slice(vr, nvr) else {
                return null_arg(inst, F, "valueReferences");
            };
            let Some(vals) = slice(value, n_values) else {
                return null_arg(inst, F, "values");
            };
            let strs: Vec<Option<&CStr>> = vals
                .iter()
                .map(|&p| (!p.is_null()).then(|| CStr::from_ptr(p)))
                .collect();
            inst.set_string(vrs, &strs)
        })
    }
}

/// This FMU has no Binary variable (nValueReferences = 0 succeeds).
///
/// # Safety
/// As [`fmi3GetFloat64`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetBinary(
    c: Instance3,
    vr: *const ValueReference3,
    nvr: usize,
    _sizes: *mut usize,
    _value: *mut Binary,
    n_values: usize,
) -> Status3 {
    const F: &str = "fmi3GetBinary";
    // SAFETY: the caller's contract.
    unsafe {
        call(c, F, |inst| {
            none_of_type(inst, F, vr, nvr, n_values, allowed::GET)
        })
    }
}

/// This FMU has no Binary variable (nValueReferences = 0 succeeds).
///
/// # Safety
/// As [`fmi3GetFloat64`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetBinary(
    c: Instance3,
    vr: *const ValueReference3,
    nvr: usize,
    _sizes: *const usize,
    _value: *const Binary,
    n_values: usize,
) -> Status3 {
    const F: &str = "fmi3SetBinary";
    // SAFETY: the caller's contract.
    unsafe {
        call(c, F, |inst| {
            none_of_type(inst, F, vr, nvr, n_values, allowed::SET)
        })
    }
}

/// This FMU has no clock (nValueReferences = 0 succeeds).
///
/// # Safety
/// As [`fmi3GetFloat64`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetClock(
    c: Instance3,
    vr: *const ValueReference3,
    nvr: usize,
    _value: *mut Clock,
) -> Status3 {
    const F: &str = "fmi3GetClock";
    // SAFETY: the caller's contract.
    unsafe { call(c, F, |inst| none_of_type(inst, F, vr, nvr, 0, allowed::GET)) }
}

/// This FMU has no clock (nValueReferences = 0 succeeds).
///
/// # Safety
/// As [`fmi3GetFloat64`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetClock(
    c: Instance3,
    vr: *const ValueReference3,
    nvr: usize,
    _value: *const Clock,
) -> Status3 {
    const F: &str = "fmi3SetClock";
    // SAFETY: the caller's contract.
    unsafe { call(c, F, |inst| none_of_type(inst, F, vr, nvr, 0, allowed::SET)) }
}

/// Not provided (providesPerElementDependencies = false): fmi3Error.
///
/// # Safety
/// `c` as in [`fmi3FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
    c: Instance3,
    _vr: ValueReference3,
    _n: *mut usize,
) -> Status3 {
    // SAFETY: the caller's contract.
    unsafe {
        unsupported(
            c,
            "fmi3GetNumberOfVariableDependencies",
            "providesPerElementDependencies = false (the model description's ModelStructure lists the dependencies)",
        )
    }
}

/// Not provided (providesPerElementDependencies = false): fmi3Error.
///
/// # Safety
/// `c` as in [`fmi3FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetVariableDependencies(
    c: Instance3,
    _dependent: ValueReference3,
    _element_indices_of_dependent: *mut usize,
    _independents: *mut ValueReference3,
    _element_indices_of_independents: *mut usize,
    _kinds: *mut DependencyKind,
    _n: usize,
) -> Status3 {
    // SAFETY: the caller's contract.
    unsafe {
        unsupported(
            c,
            "fmi3GetVariableDependencies",
            "providesPerElementDependencies = false (the model description's ModelStructure lists the dependencies)",
        )
    }
}

/// Save the instance's state (a new one, or into `*state` if it already holds one of ours).
///
/// # Safety
/// `c` as in [`fmi3FreeInstance`]; `state` is NULL or points to NULL or to a state from this FMU.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetFMUState(c: Instance3, state: *mut FmuState3) -> Status3 {
    const F: &str = "fmi3GetFMUState";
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
/// `c` as in [`fmi3FreeInstance`]; `state` is NULL or a state from this FMU.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetFMUState(c: Instance3, state: FmuState3) -> Status3 {
    const F: &str = "fmi3SetFMUState";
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
/// `c` as in [`fmi3FreeInstance`]; `state` is NULL or points to NULL or to a state from this FMU.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeFMUState(c: Instance3, state: *mut FmuState3) -> Status3 {
    const F: &str = "fmi3FreeFMUState";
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
/// `c` as in [`fmi3FreeInstance`]; `state` a state from this FMU; `size` writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    c: Instance3,
    state: FmuState3,
    size: *mut usize,
) -> Status3 {
    const F: &str = "fmi3SerializedFMUStateSize";
    // SAFETY: the caller's contract.
    unsafe {
        call(c, F, |inst| {
            fmu_state::serialized_size(&STATE_KIND, inst, Call::SerializedFMUStateSize, state, size)
        })
    }
}

/// Serialise a state into `size` bytes (as [`fmi3SerializedFMUStateSize`] gave).
///
/// # Safety
/// `c` as in [`fmi3FreeInstance`]; `state` a state from this FMU; `bytes` holds `size` bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    c: Instance3,
    state: FmuState3,
    bytes: *mut Byte3,
    size: usize,
) -> Status3 {
    const F: &str = "fmi3SerializeFMUState";
    // SAFETY: the caller's contract.
    unsafe {
        call(c, F, |inst| {
            fmu_state::serialize(
                &STATE_KIND,
                inst,
                Call::SerializeFMUState,
                state,
                bytes,
                size,
            )
        })
    }
}

/// Make a state from its serialisation (into `*state` if it already holds one of ours).
///
/// # Safety
/// `c` as in [`fmi3FreeInstance`]; `bytes` holds `size` bytes; `state` points to NULL or to a
/// state from this FMU.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    c: Instance3,
    bytes: *const Byte3,
    size: usize,
    state: *mut FmuState3,
) -> Status3 {
    const F: &str = "fmi3DeserializeFMUState";
    // SAFETY: the caller's contract.
    unsafe {
        call(c, F, |inst| {
            fmu_state::deserialize(
                &STATE_KIND,
                inst,
                Call::DeserializeFMUState,
                bytes,
                size,
                state,
            )
        })
    }
}

/// The directional derivative of the scalar outputs `unknowns` with respect to the inputs
/// `knowns` along `seed` (the instance's central difference: docs/fmu.md, "Directional
/// derivatives"). Every known and unknown is a scalar, so `nSeed` = `nKnowns` and
/// `nSensitivity` = `nUnknowns`.
///
/// # Safety
/// `c` as in [`fmi3FreeInstance`]; the arrays hold their counts of values (or are NULL when the
/// count is 0).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
    c: Instance3,
    unknowns: *const ValueReference3,
    n_unknowns: usize,
    knowns: *const ValueReference3,
    n_knowns: usize,
    seed: *const Float64,
    n_seed: usize,
    sensitivity: *mut Float64,
    n_sensitivity: usize,
) -> Status3 {
    const F: &str = "fmi3GetDirectionalDerivative";
    // SAFETY: the caller's contract.
    unsafe {
        call(c, F, |inst| {
            if n_seed != n_knowns || n_sensitivity != n_unknowns {
                return inst.error(
                    F,
                    &format!(
                        "nSeed = {n_seed} for nKnowns = {n_knowns}, nSensitivity = {n_sensitivity} for nUnknowns = {n_unknowns}: the knowns (inputs) and unknowns (outputs) are scalars"
                    ),
                );
            }
            let Some(u) = slice(unknowns, n_unknowns) else {
                return null_arg(inst, F, "unknowns");
            };
            let Some(k) = slice(knowns, n_knowns) else {
                return null_arg(inst, F, "knowns");
            };
            let Some(sd) = slice(seed, n_seed) else {
                return null_arg(inst, F, "seed");
            };
            let Some(out) = slice_mut(sensitivity, n_sensitivity) else {
                return null_arg(inst, F, "sensitivity");
            };
            inst.directional_derivative(u, k, sd, out)
        })
    }
}

/// Not provided (providesAdjointDerivatives = false): fmi3Error.
///
/// # Safety
/// `c` as in [`fmi3FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetAdjointDerivative(
    c: Instance3,
    _unknowns: *const ValueReference3,
    _n_unknowns: usize,
    _knowns: *const ValueReference3,
    _n_knowns: usize,
    _seed: *const Float64,
    _n_seed: usize,
    _sensitivity: *mut Float64,
    _n_sensitivity: usize,
) -> Status3 {
    // SAFETY: the caller's contract.
    unsafe {
        unsupported(
            c,
            "fmi3GetAdjointDerivative",
            "providesAdjointDerivatives = false",
        )
    }
}

/// Declares unsupported functions of an instance that take only the instance.
macro_rules! unsupported_fns {
    ($($(#[$doc:meta])* $name:ident => $why:literal;)*) => {
        $(
            $(#[$doc])*
            ///
            /// # Safety
            /// `c` as in [`fmi3FreeInstance`].
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn $name(c: Instance3) -> Status3 {
                // SAFETY: the caller's contract.
                unsafe { unsupported(c, stringify!($name), $why) }
            }
        )*
    };
}

unsupported_fns! {
    /// No event mode, so no step mode to return to from it: fmi3Error (after
    /// fmi3ExitInitializationMode the instance is in Step Mode already).
    fmi3EnterStepMode => "this FMU has no event mode (hasEventMode = false): after fmi3ExitInitializationMode it is in Step Mode";
    /// No structural parameters: fmi3Error.
    fmi3EnterConfigurationMode => "this FMU has no structural parameters (no Configuration Mode)";
    /// No structural parameters: fmi3Error.
    fmi3ExitConfigurationMode => "this FMU has no structural parameters (no Configuration Mode)";
    /// No discrete states to evaluate (providesEvaluateDiscreteStates = false): fmi3Error.
    fmi3EvaluateDiscreteStates => "providesEvaluateDiscreteStates = false";
}

/// Model exchange: enter event mode (the wear accumulated up to the event). A co-simulation
/// instance has no event mode (hasEventMode = false): fmi3Error.
///
/// # Safety
/// `c` as in [`fmi3FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterEventMode(c: Instance3) -> Status3 {
    // SAFETY: the caller's contract.
    unsafe { call(c, "fmi3EnterEventMode", |i| i.enter_event_mode()) }
}

/// Model exchange: leave event mode for the integration.
///
/// # Safety
/// `c` as in [`fmi3FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(c: Instance3) -> Status3 {
    // SAFETY: the caller's contract.
    unsafe {
        call(c, "fmi3EnterContinuousTimeMode", |i| {
            i.enter_continuous_time_mode()
        })
    }
}

/// Model exchange: the event's update (a due profile update is made here). Every out-argument
/// may be NULL (then it is not written).
///
/// # Safety
/// `c` as in [`fmi3FreeInstance`]; each pointer NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
    c: Instance3,
    discrete_states_need_update: *mut Boolean3,
    terminate_simulation: *mut Boolean3,
    nominals_changed: *mut Boolean3,
    values_changed: *mut Boolean3,
    next_event_time_defined: *mut Boolean3,
    next_event_time: *mut Float64,
) -> Status3 {
    // SAFETY: the caller's contract.
    unsafe {
        call(c, "fmi3UpdateDiscreteStates", |inst| {
            match inst.new_discrete_states() {
                Ok(e) => {
                    let put = |p: *mut Boolean3, v: bool| {
                        if !p.is_null() {
                            *p = v;
                        }
                    };
                    put(discrete_states_need_update, e.new_discrete_states_needed);
                    put(terminate_simulation, e.terminate_simulation);
                    put(nominals_changed, e.nominals_changed);
                    put(values_changed, e.values_changed);
                    put(next_event_time_defined, e.next_event_time.is_some());
                    if !next_event_time.is_null() {
                        *next_event_time = e.next_event_time.unwrap_or(0.0);
                    }
                    Status::Ok
                }
                Err(s) => s,
            }
        })
    }
}

/// Model exchange: an accepted integrator step (the wear and distance accumulate);
/// `*enter_event_mode` asks for an event when a profile update is due.
///
/// # Safety
/// `c` as in [`fmi3FreeInstance`]; the two flags point to writable fmi3Booleans.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
    c: Instance3,
    _no_set_fmu_state_prior: Boolean3,
    enter_event_mode: *mut Boolean3,
    terminate: *mut Boolean3,
) -> Status3 {
    const F: &str = "fmi3CompletedIntegratorStep";
    // SAFETY: the caller's contract.
    unsafe {
        call(c, F, |inst| {
            if enter_event_mode.is_null() {
                return null_arg(inst, F, "enterEventMode");
            }
            if terminate.is_null() {
                return null_arg(inst, F, "terminateSimulation");
            }
            match inst.completed_integrator_step() {
                Ok((s, event)) => {
                    *enter_event_mode = event;
                    *terminate = false;
                    s
                }
                Err(s) => s,
            }
        })
    }
}

/// Model exchange: the time of the next evaluations.
///
/// # Safety
/// `c` as in [`fmi3FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetTime(c: Instance3, time: Float64) -> Status3 {
    // SAFETY: the caller's contract.
    unsafe { call(c, "fmi3SetTime", |i| i.set_time(time)) }
}

macro_rules! no_states {
    ($($(#[$doc:meta])* $name:ident($ptr:ty), $mask:expr, $what:literal;)*) => {
        $(
            $(#[$doc])*
            ///
            /// # Safety
            /// `c` as in [`fmi3FreeInstance`]; the array is never read (its length must be 0).
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn $name(c: Instance3, _values: $ptr, n: usize) -> Status3 {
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
    fmi3SetContinuousStates(*const Float64), allowed::CONT, "nContinuousStates";
    /// Model exchange: no continuous states (nx = 0).
    fmi3GetContinuousStates(*mut Float64), ME_GET, "nContinuousStates";
    /// Model exchange: no continuous states (nx = 0), so no derivatives.
    fmi3GetContinuousStateDerivatives(*mut Float64), ME_GET, "nContinuousStates";
    /// Model exchange: no event indicators (nz = 0).
    fmi3GetEventIndicators(*mut Float64), ME_GET, "nEventIndicators";
    /// Model exchange: no continuous states (nx = 0).
    fmi3GetNominalsOfContinuousStates(*mut Float64), ME_GET | allowed::INSTANTIATED, "nContinuousStates";
}

macro_rules! counts {
    ($($(#[$doc:meta])* $name:ident;)*) => {
        $(
            $(#[$doc])*
            ///
            /// # Safety
            /// `c` as in [`fmi3FreeInstance`]; `n` NULL or writable.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn $name(c: Instance3, n: *mut usize) -> Status3 {
                const F: &str = stringify!($name);
                // SAFETY: the caller's contract.
                unsafe {
                    call(c, F, |inst| {
                        if !inst.model_exchange_in(F, allowed::ANY) {
                            return Status::Error;
                        }
                        if n.is_null() {
                            return null_arg(inst, F, "n");
                        }
                        *n = 0;
                        Status::Ok
                    })
                }
            }
        )*
    };
}

counts! {
    /// 0: the contact forces are algebraic in the inputs (no continuous states).
    fmi3GetNumberOfContinuousStates;
    /// 0: no event indicators (profile updates are step events).
    fmi3GetNumberOfEventIndicators;
}

macro_rules! no_clocks {
    ($($(#[$doc:meta])* $name:ident($($arg:ident: $t:ty),*);)*) => {
        $(
            $(#[$doc])*
            ///
            /// # Safety
            /// `c` as in [`fmi3FreeInstance`].
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn $name(c: Instance3, $($arg: $t),*) -> Status3 {
                $(let _ = $arg;)*
                // SAFETY: the caller's contract.
                unsafe { unsupported(c, stringify!($name), "this FMU has no clocks") }
            }
        )*
    };
}

no_clocks! {
    /// No clocks: fmi3Error.
    fmi3GetIntervalDecimal(_vr: *const ValueReference3, _n: usize, _intervals: *mut Float64, _qualifiers: *mut IntervalQualifier);
    /// No clocks: fmi3Error.
    fmi3GetIntervalFraction(_vr: *const ValueReference3, _n: usize, _counters: *mut u64, _resolutions: *mut u64, _qualifiers: *mut IntervalQualifier);
    /// No clocks: fmi3Error.
    fmi3GetShiftDecimal(_vr: *const ValueReference3, _n: usize, _shifts: *mut Float64);
    /// No clocks: fmi3Error.
    fmi3GetShiftFraction(_vr: *const ValueReference3, _n: usize, _counters: *mut u64, _resolutions: *mut u64);
    /// No clocks: fmi3Error.
    fmi3SetIntervalDecimal(_vr: *const ValueReference3, _n: usize, _intervals: *const Float64);
    /// No clocks: fmi3Error.
    fmi3SetIntervalFraction(_vr: *const ValueReference3, _n: usize, _counters: *const u64, _resolutions: *const u64);
    /// No clocks: fmi3Error.
    fmi3SetShiftDecimal(_vr: *const ValueReference3, _n: usize, _shifts: *const Float64);
    /// No clocks: fmi3Error.
    fmi3SetShiftFraction(_vr: *const ValueReference3, _n: usize, _counters: *const u64, _resolutions: *const u64);
    /// Scheduled execution is not supported: fmi3Error.
    fmi3ActivateModelPartition(_clock: ValueReference3, _activation_time: Float64);
}

/// Not supported (maxOutputDerivativeOrder = 0): fmi3Error.
///
/// # Safety
/// `c` as in [`fmi3FreeInstance`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetOutputDerivatives(
    c: Instance3,
    _vr: *const ValueReference3,
    _nvr: usize,
    _orders: *const i32,
    _values: *mut Float64,
    _n_values: usize,
) -> Status3 {
    // SAFETY: the caller's contract.
    unsafe {
        unsupported(
            c,
            "fmi3GetOutputDerivatives",
            "maxOutputDerivativeOrder = 0",
        )
    }
}

/// Advance from `t` to `t + h` (synchronously): outputs at the end of the step for the inputs
/// held over it. Never asks for event handling or termination, never returns early; writes the
/// FMU's time to `*lastSuccessfulTime`. The four output pointers must not be NULL.
///
/// # Safety
/// `c` as in [`fmi3FreeInstance`]; the pointers NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3DoStep(
    c: Instance3,
    current_communication_point: Float64,
    communication_step_size: Float64,
    _no_set_fmu_state_prior_to_current_point: Boolean3,
    event_handling_needed: *mut Boolean3,
    terminate_simulation: *mut Boolean3,
    early_return: *mut Boolean3,
    last_successful_time: *mut Float64,
) -> Status3 {
    const F: &str = "fmi3DoStep";
    // SAFETY: the caller's contract.
    unsafe {
        call(c, F, |inst| {
            for (p, what) in [
                (event_handling_needed, "eventHandlingNeeded"),
                (terminate_simulation, "terminateSimulation"),
                (early_return, "earlyReturn"),
            ] {
                if p.is_null() {
                    return null_arg(inst, F, what);
                }
            }
            if last_successful_time.is_null() {
                return null_arg(inst, F, "lastSuccessfulTime");
            }
            let s = inst.do_step(current_communication_point, communication_step_size);
            *event_handling_needed = false;
            *terminate_simulation = false;
            *early_return = false;
            *last_successful_time = inst.last_successful_time();
            s
        })
    }
}

/// Every function of the FMI 3.0 standard, by name: what the library exports (checked by the
/// tests against the binary's dynamic symbols).
pub const FMI3_FUNCTIONS: &[&str] = &[
    "fmi3GetVersion",
    "fmi3SetDebugLogging",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateScheduledExecution",
    "fmi3FreeInstance",
    "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode",
    "fmi3EnterEventMode",
    "fmi3Terminate",
    "fmi3Reset",
    "fmi3GetFloat32",
    "fmi3GetFloat64",
    "fmi3GetInt8",
    "fmi3GetUInt8",
    "fmi3GetInt16",
    "fmi3GetUInt16",
    "fmi3GetInt32",
    "fmi3GetUInt32",
    "fmi3GetInt64",
    "fmi3GetUInt64",
    "fmi3GetBoolean",
    "fmi3GetString",
    "fmi3GetBinary",
    "fmi3GetClock",
    "fmi3SetFloat32",
    "fmi3SetFloat64",
    "fmi3SetInt8",
    "fmi3SetUInt8",
    "fmi3SetInt16",
    "fmi3SetUInt16",
    "fmi3SetInt32",
    "fmi3SetUInt32",
    "fmi3SetInt64",
    "fmi3SetUInt64",
    "fmi3SetBoolean",
    "fmi3SetString",
    "fmi3SetBinary",
    "fmi3SetClock",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetVariableDependencies",
    "fmi3GetFMUState",
    "fmi3SetFMUState",
    "fmi3FreeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState",
    "fmi3DeserializeFMUState",
    "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative",
    "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
    "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates",
    "fmi3EnterContinuousTimeMode",
    "fmi3CompletedIntegratorStep",
    "fmi3SetTime",
    "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators",
    "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfContinuousStates",
    "fmi3EnterStepMode",
    "fmi3GetOutputDerivatives",
    "fmi3DoStep",
    "fmi3ActivateModelPartition",
];

/// The state of `c` (for tests).
///
/// # Safety
/// `c` as in [`fmi3FreeInstance`].
pub unsafe fn instance_state(c: Instance3) -> Option<crate::fmu::instance::State> {
    handle::acquire::<Instance>(c, TAG)
        .ok()
        .map(|inst| inst.state())
}
