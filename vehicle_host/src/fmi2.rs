//! A minimal FMI 2.0 co-simulation importer: the FMU's shared library opened with `dlopen`, its
//! functions looked up by name, one instance per [`Instance`] (freed when dropped). The logger
//! keeps the instance's messages; an error status is reported with them.
#![allow(unsafe_code)]

use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::sync::Mutex;

type Component = *mut c_void;
type State = *mut c_void;
type Status = c_int;
type Logger =
    unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, ...);

#[repr(C)]
struct Callbacks {
    logger: Option<Logger>,
    allocate: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    free: Option<unsafe extern "C" fn(*mut c_void)>,
    step_finished: Option<unsafe extern "C" fn(*mut c_void, Status)>,
    env: *mut c_void,
}

/// The functions this host calls.
#[allow(clippy::type_complexity)]
struct Api {
    instantiate: unsafe extern "C" fn(
        *const c_char,
        c_int,
        *const c_char,
        *const c_char,
        *const Callbacks,
        c_int,
        c_int,
    ) -> Component,
    free_instance: unsafe extern "C" fn(Component),
    setup: unsafe extern "C" fn(Component, c_int, f64, f64, c_int, f64) -> Status,
    enter_init: unsafe extern "C" fn(Component) -> Status,
    exit_init: unsafe extern "C" fn(Component) -> Status,
    terminate: unsafe extern "C" fn(Component) -> Status,
    set_real: unsafe extern "C" fn(Component, *const u32, usize, *const f64) -> Status,
    get_real: unsafe extern "C" fn(Component, *const u32, usize, *mut f64) -> Status,
    set_integer: unsafe extern "C" fn(Component, *const u32, usize, *const c_int) -> Status,
    get_integer: unsafe extern "C" fn(Component, *const u32, usize, *mut c_int) -> Status,
    set_string: unsafe extern "C" fn(Component, *const u32, usize, *const *const c_char) -> Status,
    do_step: unsafe extern "C" fn(Component, f64, f64, c_int) -> Status,
    get_state: unsafe extern "C" fn(Component, *mut State) -> Status,
    set_state: unsafe extern "C" fn(Component, State) -> Status,
    free_state: unsafe extern "C" fn(Component, *mut State) -> Status,
}

/// An opened FMU binary (kept open for the life of the process: the instances refer to it).
pub struct Library {
    api: Api,
    guid: CString,
    resources: CString,
}

// SAFETY: the function pointers of a loaded library are plain code addresses.
unsafe impl Send for Library {}
unsafe impl Sync for Library {}

fn lookup<T>(handle: *mut c_void, name: &str) -> Result<T, String> {
    let c = CString::new(name).map_err(|e| e.to_string())?;
    // SAFETY: a live handle and a NUL-terminated name.
    let p = unsafe { libc::dlsym(handle, c.as_ptr()) };
    if p.is_null() {
        return Err(format!("the FMU binary has no {name}"));
    }
    // SAFETY: T is the function-pointer type of `name` in the FMI 2.0 header.
    Ok(unsafe { std::mem::transmute_copy::<*mut c_void, T>(&p) })
}

impl Library {
    /// Opens the binary `path` of an FMU with this GUID and resources location (a file:// URI).
    pub fn open(path: &str, guid: &str, resources_uri: &str) -> Result<Library, String> {
        let c = CString::new(path).map_err(|e| e.to_string())?;
        // SAFETY: a NUL-terminated path; the library stays loaded.
        let h = unsafe { libc::dlopen(c.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
        if h.is_null() {
            // SAFETY: dlerror returns a message after a failed dlopen.
            let e = unsafe { CStr::from_ptr(libc::dlerror()) };
            return Err(format!("dlopen {path}: {}", e.to_string_lossy()));
        }
        let api = Api {
            instantiate: lookup(h, "fmi2Instantiate")?,
            free_instance: lookup(h, "fmi2FreeInstance")?,
            setup: lookup(h, "fmi2SetupExperiment")?,
            enter_init: lookup(h, "fmi2EnterInitializationMode")?,
            exit_init: lookup(h, "fmi2ExitInitializationMode")?,
            terminate: lookup(h, "fmi2Terminate")?,
            set_real: lookup(h, "fmi2SetReal")?,
            get_real: lookup(h, "fmi2GetReal")?,
            set_integer: lookup(h, "fmi2SetInteger")?,
            get_integer: lookup(h, "fmi2GetInteger")?,
            set_string: lookup(h, "fmi2SetString")?,
            do_step: lookup(h, "fmi2DoStep")?,
            get_state: lookup(h, "fmi2GetFMUstate")?,
            set_state: lookup(h, "fmi2SetFMUstate")?,
            free_state: lookup(h, "fmi2FreeFMUstate")?,
        };
        Ok(Library {
            api,
            guid: CString::new(guid).map_err(|e| e.to_string())?,
            resources: CString::new(resources_uri).map_err(|e| e.to_string())?,
        })
    }
}

/// The messages of one instance (the logger's environment).
type Log = Mutex<Vec<String>>;

/// The logger: declared without the `...` (defining a C-variadic function is not stable Rust);
/// the FMU passes no variadic arguments (its messages have `%` doubled).
unsafe extern "C" fn log_message(
    env: *mut c_void,
    _name: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    if env.is_null() || message.is_null() {
        return;
    }
    // SAFETY: env is the instance's boxed Log; the strings are the FMU's.
    let log = unsafe { &*(env as *const Log) };
    let cat = if category.is_null() {
        String::new()
    } else {
        unsafe { CStr::from_ptr(category) }
            .to_string_lossy()
            .into_owned()
    };
    let msg = unsafe { CStr::from_ptr(message) }
        .to_string_lossy()
        .replace("%%", "%");
    if let Ok(mut l) = log.lock() {
        l.push(format!("[{status} {cat}] {msg}"));
        let n = l.len();
        if n > 64 {
            l.drain(..n - 64);
        }
    }
}

/// One FMU instance.
pub struct Instance<'a> {
    lib: &'a Library,
    c: Component,
    log: Box<Log>,
    _callbacks: Box<Callbacks>,
    name: String,
}

/// An FMU state (freed by [`Instance::free_state`]).
pub struct FmuState(State);

impl<'a> Instance<'a> {
    /// fmi2Instantiate (co-simulation, no visible UI, logging off).
    pub fn new(lib: &'a Library, name: &str) -> Result<Instance<'a>, String> {
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        // SAFETY: see `log_message`: the same fixed arguments, no variadic part used.
        let logger: Logger = unsafe {
            std::mem::transmute::<
                unsafe extern "C" fn(
                    *mut c_void,
                    *const c_char,
                    c_int,
                    *const c_char,
                    *const c_char,
                ),
                Logger,
            >(log_message)
        };
        let cb = Box::new(Callbacks {
            logger: Some(logger),
            allocate: Some(libc::calloc),
            free: Some(libc::free),
            step_finished: None,
            env: &*log as *const Log as *mut c_void,
        });
        let n = CString::new(name).map_err(|e| e.to_string())?;
        // SAFETY: valid strings and callbacks, which outlive the instance (boxed in it).
        let c = unsafe {
            (lib.api.instantiate)(
                n.as_ptr(),
                1,
                lib.guid.as_ptr(),
                lib.resources.as_ptr(),
                &*cb,
                0,
                0,
            )
        };
        let inst = Instance {
            lib,
            c,
            log,
            _callbacks: cb,
            name: name.to_string(),
        };
        if c.is_null() {
            return Err(format!(
                "{name}: fmi2Instantiate failed: {}",
                inst.messages()
            ));
        }
        Ok(inst)
    }

    /// The last messages of the instance.
    pub fn messages(&self) -> String {
        self.log.lock().map(|l| l.join("\n")).unwrap_or_default()
    }

    fn check(&self, what: &str, s: Status) -> Result<(), String> {
        if s <= 1 {
            Ok(())
        } else {
            Err(format!(
                "{}: {what} returned status {s}: {}",
                self.name,
                self.messages()
            ))
        }
    }

    /// fmi2SetupExperiment at 0, enter and exit initialisation.
    pub fn initialise(&self) -> Result<(), String> {
        // SAFETY: our live instance.
        unsafe {
            self.check(
                "fmi2SetupExperiment",
                (self.lib.api.setup)(self.c, 0, 0.0, 0.0, 0, 0.0),
            )?;
            self.check(
                "fmi2EnterInitializationMode",
                (self.lib.api.enter_init)(self.c),
            )?;
            self.check(
                "fmi2ExitInitializationMode",
                (self.lib.api.exit_init)(self.c),
            )
        }
    }

    /// fmi2SetReal.
    pub fn set_real(&self, vr: &[u32], x: &[f64]) -> Result<(), String> {
        debug_assert_eq!(vr.len(), x.len());
        // SAFETY: arrays of vr.len() elements.
        let s = unsafe { (self.lib.api.set_real)(self.c, vr.as_ptr(), vr.len(), x.as_ptr()) };
        self.check("fmi2SetReal", s)
    }

    /// fmi2GetReal.
    pub fn get_real(&self, vr: &[u32], x: &mut [f64]) -> Result<(), String> {
        debug_assert_eq!(vr.len(), x.len());
        // SAFETY: arrays of vr.len() elements.
        let s = unsafe { (self.lib.api.get_real)(self.c, vr.as_ptr(), vr.len(), x.as_mut_ptr()) };
        self.check("fmi2GetReal", s)
    }

    /// fmi2SetInteger.
    pub fn set_integer(&self, vr: &[u32], x: &[i32]) -> Result<(), String> {
        // SAFETY: arrays of vr.len() elements.
        let s = unsafe { (self.lib.api.set_integer)(self.c, vr.as_ptr(), vr.len(), x.as_ptr()) };
        self.check("fmi2SetInteger", s)
    }

    /// fmi2GetInteger.
    pub fn get_integer(&self, vr: &[u32], x: &mut [i32]) -> Result<(), String> {
        // SAFETY: arrays of vr.len() elements.
        let s =
            unsafe { (self.lib.api.get_integer)(self.c, vr.as_ptr(), vr.len(), x.as_mut_ptr()) };
        self.check("fmi2GetInteger", s)
    }

    /// fmi2SetString of one value.
    pub fn set_string(&self, vr: u32, x: &str) -> Result<(), String> {
        let c = CString::new(x).map_err(|e| e.to_string())?;
        let p = [c.as_ptr()];
        // SAFETY: one value reference, one string.
        let s = unsafe { (self.lib.api.set_string)(self.c, &vr, 1, p.as_ptr()) };
        self.check("fmi2SetString", s)
    }

    /// fmi2DoStep (no-set-prior-state false).
    pub fn do_step(&self, t: f64, h: f64) -> Result<(), String> {
        // SAFETY: our live instance.
        let s = unsafe { (self.lib.api.do_step)(self.c, t, h, 0) };
        self.check("fmi2DoStep", s)
    }

    /// fmi2GetFMUstate.
    pub fn get_state(&self) -> Result<FmuState, String> {
        let mut st = FmuState(std::ptr::null_mut());
        self.get_state_into(&mut st)?;
        Ok(st)
    }

    /// fmi2GetFMUstate into a state of this instance that the host already holds: the FMU
    /// overwrites it in place (FMI 2.0 §2.1.8), without allocating.
    pub fn get_state_into(&self, st: &mut FmuState) -> Result<(), String> {
        // SAFETY: a valid out-pointer to NULL or to a state of this instance.
        let s = unsafe { (self.lib.api.get_state)(self.c, &mut st.0) };
        self.check("fmi2GetFMUstate", s)
    }

    /// fmi2SetFMUstate.
    pub fn set_state(&self, st: &FmuState) -> Result<(), String> {
        // SAFETY: a state of this instance.
        let s = unsafe { (self.lib.api.set_state)(self.c, st.0) };
        self.check("fmi2SetFMUstate", s)
    }

    /// fmi2FreeFMUstate.
    pub fn free_state(&self, mut st: FmuState) {
        // SAFETY: a state of this instance, freed once.
        unsafe { (self.lib.api.free_state)(self.c, &mut st.0) };
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        // SAFETY: our instance, freed once (an instance in the Error state refuses terminate).
        unsafe {
            (self.lib.api.terminate)(self.c);
            (self.lib.api.free_instance)(self.c);
        }
    }
}
