//! The FMI 2.0 host: a logger that collects the messages, instantiation with this FMU's GUID,
//! and typed get/set by value reference through the exported `fmi2*` functions.

use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::sync::Mutex;

use wheel_rail_wear::boundary::config::{Parameters, default_state};
use wheel_rail_wear::boundary::si::WrwState;
use wheel_rail_wear::boundary::variables::INT_PARAMS;
use wheel_rail_wear::fmi2::description::guid;
use wheel_rail_wear::fmi2::export::*;
use wheel_rail_wear::fmi2::types::{CallbackFunctions, CallbackLogger, Component};

/// Messages a logger received: (status, category, message).
pub type Log = Mutex<Vec<(i32, String, String)>>;

/// The logger: the environment is a `*const Log`. It is declared without the `...` of
/// `fmi2CallbackLogger` (defining a C-variadic function is not stable Rust) and ignores the
/// variadic arguments, which this FMU never passes: calling it through the variadic pointer type
/// is what a C importer's logger sees on x86-64 and AArch64 Linux.
unsafe extern "C" fn logger(
    env: *mut c_void,
    _name: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: env is the Log of `callbacks`; the strings are the FMU's.
    let log = unsafe { &*(env as *const Log) };
    let cat = unsafe { CStr::from_ptr(category) }
        .to_string_lossy()
        .into_owned();
    let msg = unsafe { CStr::from_ptr(message) }
        .to_string_lossy()
        .replace("%%", "%");
    log.lock().unwrap().push((status, cat, msg));
}

/// Callback functions whose logger appends to `log`.
pub fn callbacks(log: &Log) -> CallbackFunctions {
    // SAFETY: see `logger`: same fixed arguments, variadic part unused.
    let l: CallbackLogger = Some(unsafe {
        std::mem::transmute::<
            unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char),
            unsafe extern "C" fn(
                *mut c_void,
                *const c_char,
                c_int,
                *const c_char,
                *const c_char,
                ...
            ),
        >(logger)
    });
    CallbackFunctions {
        logger: l,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: log as *const Log as *mut c_void,
    }
}

/// An instance (co-simulation, this FMU's GUID, no resources) whose messages go to a [`Log`];
/// freed when dropped. It may hold NULL if instantiation failed ([`Fmu::is_null`]).
pub struct Fmu<'a> {
    c: Component,
    _log: std::marker::PhantomData<&'a Log>,
}

impl<'a> Fmu<'a> {
    /// fmi2Instantiate with a logger that appends to `log`.
    pub fn new(name: &str, log: &'a Log) -> Fmu<'a> {
        let cb = callbacks(log);
        let n = CString::new(name).unwrap_or_default();
        let g = CString::new(guid()).unwrap_or_default();
        // SAFETY: valid strings and callbacks; the log outlives the instance (the lifetime).
        let c = unsafe { fmi2Instantiate(n.as_ptr(), 1, g.as_ptr(), std::ptr::null(), &cb, 0, 0) };
        Fmu {
            c,
            _log: std::marker::PhantomData,
        }
    }

    /// fmi2Instantiate for model exchange, with a logger that appends to `log`.
    pub fn new_me(name: &str, log: &'a Log) -> Fmu<'a> {
        let cb = callbacks(log);
        let n = CString::new(name).unwrap_or_default();
        let g = CString::new(guid()).unwrap_or_default();
        // SAFETY: as in `new`.
        let c = unsafe { fmi2Instantiate(n.as_ptr(), 0, g.as_ptr(), std::ptr::null(), &cb, 0, 0) };
        Fmu {
            c,
            _log: std::marker::PhantomData,
        }
    }

    /// fmi2GetDirectionalDerivative of `unknowns` with respect to `knowns` along `seed`.
    pub fn derivative(&self, unknowns: &[u32], knowns: &[u32], seed: &[f64]) -> (i32, Vec<f64>) {
        let mut out = vec![0.0; unknowns.len()];
        // SAFETY: as in set_reals; the arrays hold their lengths.
        let s = unsafe {
            fmi2GetDirectionalDerivative(
                self.c,
                unknowns.as_ptr(),
                unknowns.len(),
                knowns.as_ptr(),
                knowns.len(),
                seed.as_ptr(),
                out.as_mut_ptr(),
            )
        };
        (s, out)
    }

    /// Whether fmi2Instantiate returned NULL.
    pub fn is_null(&self) -> bool {
        self.c.is_null()
    }

    /// The `fmi2Component`, for calling the exported functions directly.
    pub fn raw(&self) -> Component {
        self.c
    }

    /// Set Reals by value reference.
    pub fn set_reals(&self, vals: &[(u32, f64)]) -> i32 {
        let vr: Vec<u32> = vals.iter().map(|v| v.0).collect();
        let x: Vec<f64> = vals.iter().map(|v| v.1).collect();
        // SAFETY: our instance (or NULL, which the function reports); arrays of nvr elements.
        unsafe { fmi2SetReal(self.c, vr.as_ptr(), vr.len(), x.as_ptr()) }
    }

    /// Set Integers by value reference.
    pub fn set_ints(&self, vals: &[(u32, i32)]) -> i32 {
        let vr: Vec<u32> = vals.iter().map(|v| v.0).collect();
        let x: Vec<i32> = vals.iter().map(|v| v.1).collect();
        // SAFETY: as in set_reals.
        unsafe { fmi2SetInteger(self.c, vr.as_ptr(), vr.len(), x.as_ptr()) }
    }

    /// Get Reals.
    pub fn get_reals(&self, vr: &[u32]) -> (i32, Vec<f64>) {
        let mut x = vec![0.0; vr.len()];
        // SAFETY: as in set_reals.
        let s = unsafe { fmi2GetReal(self.c, vr.as_ptr(), vr.len(), x.as_mut_ptr()) };
        (s, x)
    }

    /// Get Integers.
    pub fn get_ints(&self, vr: &[u32]) -> (i32, Vec<i32>) {
        let mut x = vec![0; vr.len()];
        // SAFETY: as in set_reals.
        let s = unsafe { fmi2GetInteger(self.c, vr.as_ptr(), vr.len(), x.as_mut_ptr()) };
        (s, x)
    }

    /// Setup, enter and exit initialisation; the status of the first failing call.
    pub fn initialise(&self) -> i32 {
        // SAFETY: our instance.
        unsafe {
            let s = fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0);
            if s != 0 {
                return s;
            }
            let s = fmi2EnterInitializationMode(self.c);
            if s != 0 {
                return s;
            }
            fmi2ExitInitializationMode(self.c)
        }
    }

    /// fmi2DoStep.
    pub fn do_step(&self, t: f64, h: f64) -> i32 {
        // SAFETY: our instance.
        unsafe { fmi2DoStep(self.c, t, h, 0) }
    }
}

impl Drop for Fmu<'_> {
    fn drop(&mut self) {
        // SAFETY: our instance (NULL is ignored), freed once.
        unsafe { fmi2FreeInstance(self.c) }
    }
}

/// The benchmark cases of `benches/fmi_step.rs` and `examples/fmi_step_count.rs`:
/// (normalMode, omegaMode, contactModel, rigidSlip) by name.
pub fn bench_case(name: &str) -> Option<(i32, i32, i32, i32)> {
    Some(match name {
        "penetration_hertz_plane" => (1, 1, 1, 1),
        "penetration_hertz_curved" => (1, 1, 1, 2),
        "penetration_rnhm_curved" => (1, 1, 3, 2),
        "load_hertz_curved" => (2, 1, 1, 2),
        "load_free_rolling_hertz_curved" => (2, 2, 1, 2),
        "load_rnhm_curved" => (2, 1, 3, 2),
        _ => return None,
    })
}

/// An initialised instance for a benchmark case: LMA on CHN60, ws.y = 2 mm, ws.z = −0.08 mm.
pub fn bench_instance<'a>(name: &str, log: &'a Log) -> Option<Fmu<'a>> {
    let (normal, omega, model, slip) = bench_case(name)?;
    let c = Fmu::new("bench", log);
    let ok = c.set_ints(&[(3103, normal), (3104, omega), (3101, model), (3102, slip)]) == 0
        && c.set_reals(&[(101, 2e-3), (102, -8e-5)]) == 0
        && c.initialise() == 0;
    ok.then_some(c)
}

/// The parameters of a benchmark case, for the core's evaluator.
pub fn bench_parameters(name: &str) -> Option<Parameters> {
    let (normal, omega, model, slip) = bench_case(name)?;
    let mut p = Parameters::default();
    for (param, v) in [
        ("normalMode", normal),
        ("omegaMode", omega),
        ("contactModel", model),
        ("rigidSlip", slip),
    ] {
        let d = INT_PARAMS.iter().find(|d| d.name == param)?;
        if !(d.set)(&mut p, v) {
            return None;
        }
    }
    Some(p)
}

/// The state of benchmark step k: the default state at ws.z = −0.08 mm, ws.vy = 0.01 m/s and
/// ws.y = 2 mm + 1 µm · (k mod 7) (varied, so that every step evaluates).
pub fn bench_state(k: u64) -> WrwState {
    let mut st = default_state();
    st.y = 2e-3 + 1e-6 * (k % 7) as f64;
    st.z = -8e-5;
    st.vy = 0.01;
    st
}

/// One benchmark step k at time t: set ws.y and ws.vy of [`bench_state`], then `fmi2DoStep`;
/// the worst status.
pub fn bench_step(c: &Fmu, k: u64, t: f64) -> i32 {
    let st = bench_state(k);
    let s = c.set_reals(&[(101, st.y), (105, st.vy)]);
    s.max(c.do_step(t, 1e-3))
}
