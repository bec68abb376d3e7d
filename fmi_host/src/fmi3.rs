//! The FMI 3.0 host: a logger that collects the messages, instantiation (co-simulation or model
//! exchange) with this FMU's instantiation token, and typed get/set by value reference through
//! the exported `fmi3*` functions.

use std::ffi::{CStr, CString, c_char, c_void};
use std::ptr;

use crate::fmi2::Log;
use wheel_rail_wear::fmi3::description::instantiation_token;
use wheel_rail_wear::fmi3::export::*;
use wheel_rail_wear::fmi3::types::{Instance3, Status3};

/// The `fmi3LogMessageCallback`: the environment is a `*const Log`.
unsafe extern "C" fn log_message(
    env: *mut c_void,
    status: Status3,
    category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: env is the Log of `Fmu3::new`; the strings are the FMU's.
    let log = unsafe { &*(env as *const Log) };
    let cat = unsafe { CStr::from_ptr(category) }
        .to_string_lossy()
        .into_owned();
    let msg = unsafe { CStr::from_ptr(message) }
        .to_string_lossy()
        .into_owned();
    log.lock().unwrap().push((status, cat, msg));
}

/// A co-simulation instance (this FMU's token, no resources) whose messages go to a [`Log`];
/// freed when dropped. It may hold NULL if instantiation failed ([`Fmu3::is_null`]).
pub struct Fmu3<'a> {
    c: Instance3,
    _log: std::marker::PhantomData<&'a Log>,
}

impl<'a> Fmu3<'a> {
    /// fmi3InstantiateCoSimulation with a logger that appends to `log`.
    pub fn new(name: &str, log: &'a Log) -> Fmu3<'a> {
        let n = CString::new(name).unwrap_or_default();
        let t = CString::new(instantiation_token()).unwrap_or_default();
        // SAFETY: valid strings and callback; the log outlives the instance (the lifetime).
        let c = unsafe {
            fmi3InstantiateCoSimulation(
                n.as_ptr(),
                t.as_ptr(),
                ptr::null(),
                false,
                false,
                false,
                false,
                ptr::null(),
                0,
                log as *const Log as *mut c_void,
                Some(log_message),
                None,
            )
        };
        Fmu3 {
            c,
            _log: std::marker::PhantomData,
        }
    }

    /// fmi3InstantiateModelExchange with a logger that appends to `log`.
    pub fn new_me(name: &str, log: &'a Log) -> Fmu3<'a> {
        let n = CString::new(name).unwrap_or_default();
        let t = CString::new(instantiation_token()).unwrap_or_default();
        // SAFETY: as in `new`.
        let c = unsafe {
            fmi3InstantiateModelExchange(
                n.as_ptr(),
                t.as_ptr(),
                ptr::null(),
                false,
                false,
                log as *const Log as *mut c_void,
                Some(log_message),
            )
        };
        Fmu3 {
            c,
            _log: std::marker::PhantomData,
        }
    }

    /// fmi3GetDirectionalDerivative of the scalar `unknowns` with respect to `knowns` along
    /// `seed`.
    pub fn derivative(&self, unknowns: &[u32], knowns: &[u32], seed: &[f64]) -> (i32, Vec<f64>) {
        let mut out = vec![0.0; unknowns.len()];
        // SAFETY: as in set_f64; the arrays hold their lengths.
        let s = unsafe {
            fmi3GetDirectionalDerivative(
                self.c,
                unknowns.as_ptr(),
                unknowns.len(),
                knowns.as_ptr(),
                knowns.len(),
                seed.as_ptr(),
                seed.len(),
                out.as_mut_ptr(),
                out.len(),
            )
        };
        (s, out)
    }

    /// Whether instantiation returned NULL.
    pub fn is_null(&self) -> bool {
        self.c.is_null()
    }

    /// The `fmi3Instance`, for calling the exported functions directly.
    pub fn raw(&self) -> Instance3 {
        self.c
    }

    /// Set Float64 scalars by value reference.
    pub fn set_f64(&self, vals: &[(u32, f64)]) -> i32 {
        let vr: Vec<u32> = vals.iter().map(|v| v.0).collect();
        let x: Vec<f64> = vals.iter().map(|v| v.1).collect();
        // SAFETY: our instance (or NULL, which the function reports); arrays of their lengths.
        unsafe { fmi3SetFloat64(self.c, vr.as_ptr(), vr.len(), x.as_ptr(), x.len()) }
    }

    /// Set Enumerations (Int64) by value reference.
    pub fn set_enums(&self, vals: &[(u32, i64)]) -> i32 {
        let vr: Vec<u32> = vals.iter().map(|v| v.0).collect();
        let x: Vec<i64> = vals.iter().map(|v| v.1).collect();
        // SAFETY: as in set_f64.
        unsafe { fmi3SetInt64(self.c, vr.as_ptr(), vr.len(), x.as_ptr(), x.len()) }
    }

    /// Get `n_values` Float64 values of the value references (arrays hold 201).
    pub fn get_f64(&self, vr: &[u32], n_values: usize) -> (i32, Vec<f64>) {
        let mut x = vec![0.0; n_values];
        // SAFETY: as in set_f64.
        let s = unsafe { fmi3GetFloat64(self.c, vr.as_ptr(), vr.len(), x.as_mut_ptr(), n_values) };
        (s, x)
    }

    /// Get Int32 values.
    pub fn get_i32(&self, vr: &[u32]) -> (i32, Vec<i32>) {
        let mut x = vec![0; vr.len()];
        // SAFETY: as in set_f64.
        let s = unsafe { fmi3GetInt32(self.c, vr.as_ptr(), vr.len(), x.as_mut_ptr(), x.len()) };
        (s, x)
    }

    /// Enter and exit initialisation at t = 0; the status of the first failing call.
    pub fn initialise(&self) -> i32 {
        // SAFETY: our instance.
        unsafe {
            let s = fmi3EnterInitializationMode(self.c, false, 0.0, 0.0, false, 0.0);
            if s != 0 {
                return s;
            }
            fmi3ExitInitializationMode(self.c)
        }
    }

    /// fmi3DoStep; the status and the last successful time.
    pub fn do_step(&self, t: f64, h: f64) -> (i32, f64) {
        let (mut event, mut term, mut early, mut last) = (true, true, true, f64::NAN);
        // SAFETY: our instance; the out-pointers are valid.
        let s = unsafe {
            fmi3DoStep(
                self.c, t, h, false, &mut event, &mut term, &mut early, &mut last,
            )
        };
        assert!(s != 0 || !(event || term || early), "fmi3DoStep flags");
        (s, last)
    }
}

impl Drop for Fmu3<'_> {
    fn drop(&mut self) {
        // SAFETY: our instance (NULL is ignored), freed once.
        unsafe { fmi3FreeInstance(self.c) }
    }
}
