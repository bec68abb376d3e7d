//! Hosts that break the rules (issue 15, items 4–6; docs/robustness.md): a corrupted serialised
//! state is refused with a message (its checksum, and the range of every value it holds); one
//! instance called from two threads at once refuses the call that finds it busy and completes
//! the other; never-allocated, freed and foreign pointers are refused without being read — run
//! in a child process, so that a crash fails this test instead of killing the test runner.
use std::ffi::{c_char, c_void};
use std::ptr;
use std::sync::Barrier;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

mod fmi_support;
use fmi_host::fmi3::Fmu3;
use fmi_support::*;
use wheel_rail_wear::capi::*;
use wheel_rail_wear::fmi2::export::*;
use wheel_rail_wear::fmi3::export::*;
use wheel_rail_wear::fmu::instance::checksum;

/// A stepped penetration-mode instance.
fn stepped(log: &Log) -> Fmu<'_> {
    let c = Fmu::new("robust", log);
    assert_eq!(penetration_hertz(&c), 0);
    assert_eq!(c.set_reals(&[(102, -8e-5), (101, 2e-3)]), 0);
    assert_eq!(c.initialise(), 0, "{}", messages(log));
    for k in 0..3 {
        assert_eq!(c.do_step(k as f64 * 1e-3, 1e-3), 0);
    }
    c
}

/// The serialisation of the instance's current state.
fn serialised(c: &Fmu) -> Vec<u8> {
    // SAFETY: a live instance; buffers of the sizes the FMU gave.
    unsafe {
        let mut s = ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(c.raw(), &mut s), 0);
        let mut n = 0;
        assert_eq!(fmi2SerializedFMUstateSize(c.raw(), s, &mut n), 0);
        let mut b = vec![0u8; n];
        assert_eq!(
            fmi2SerializeFMUstate(c.raw(), s, b.as_mut_ptr() as *mut c_char, n),
            0
        );
        assert_eq!(fmi2FreeFMUstate(c.raw(), &mut s), 0);
        b
    }
}

/// fmi2DeSerializeFMUstate of `b`: its status and the last message; a state made is freed.
fn deserialise(c: &Fmu, log: &Log, b: &[u8]) -> (i32, String) {
    // SAFETY: a live instance; `b` holds b.len() bytes.
    unsafe {
        let mut s = ptr::null_mut();
        let st = fmi2DeSerializeFMUstate(c.raw(), b.as_ptr() as *const c_char, b.len(), &mut s);
        if !s.is_null() {
            assert_eq!(fmi2FreeFMUstate(c.raw(), &mut s), 0);
        }
        let m = log
            .lock()
            .unwrap()
            .last()
            .map(|m| m.2.clone())
            .unwrap_or_default();
        (st, m)
    }
}

/// `b` with its checksum recomputed (a hand-made state that passes the checksum).
fn resealed(mut b: Vec<u8>) -> Vec<u8> {
    let n = b.len() - 8;
    let sum = checksum(&b[..n]);
    b[n..].copy_from_slice(&sum.to_le_bytes());
    b
}

#[test]
fn a_corrupted_state_is_refused_with_a_message() {
    let log = Log::default();
    let c = stepped(&log);
    let good = serialised(&c);
    assert_eq!(
        deserialise(&c, &log, &good).0,
        0,
        "the state as saved is accepted"
    );
    // every byte changed, one at a time (the magic and version bytes give their own message)
    let mut refused = 0;
    for k in 0..good.len() {
        let mut b = good.clone();
        b[k] ^= 0x10;
        let (st, m) = deserialise(&c, &log, &b);
        assert_eq!(st, 3, "byte {k} of {} changed, accepted", good.len());
        assert!(
            m.contains("checksum") || m.contains("magic") || m.contains("version"),
            "byte {k}: {m}"
        );
        refused += 1;
    }
    assert_eq!(refused, good.len());
    // truncated
    let (st, m) = deserialise(&c, &log, &good[..good.len() - 3]);
    assert_eq!(st, 3, "{m}");
    // hand-made states that pass the checksum: values outside their ranges are refused too.
    // The layout's ends: magic (8), version (4), GUID length (4), GUID, state code (1), time (8);
    // … ω (8), distance rolled (8), distance at the last update (8), updates (4), checksum (8).
    let guid_len = u32::from_le_bytes(good[12..16].try_into().unwrap()) as usize;
    let time_at = 16 + guid_len + 1;
    let n = good.len();
    let rolled_at = n - 8 - 4 - 8 - 8;
    for (at, x, what) in [
        (time_at, f64::NAN, "time"),
        (time_at, f64::NEG_INFINITY, "time"),
        (rolled_at, -1.0, "the distance rolled"),
        (rolled_at, 1e300, "the distance rolled"),
    ] {
        let mut b = good.clone();
        b[at..at + 8].copy_from_slice(&x.to_le_bytes());
        let (st, m) = deserialise(&c, &log, &resealed(b));
        assert_eq!(st, 3, "{what} = {x} accepted");
        assert!(m.contains(what) && m.contains("outside its range"), "{m}");
    }
    // the instance is untouched by all of it
    assert_eq!(c.do_step(3e-3, 1e-3), 0, "{}", messages(&log));
}

/// A raw pointer shared between threads (the FMU is what is being tested for it).
#[derive(Clone, Copy)]
struct Shared(*mut c_void);
// SAFETY: the pointer is only handed to the FMU's exported functions, which look it up.
unsafe impl Send for Shared {}
// SAFETY: as above.
unsafe impl Sync for Shared {}

impl Shared {
    /// The pointer (a method, so that closures capture the wrapper, not its field).
    fn get(self) -> *mut c_void {
        self.0
    }
}

#[test]
fn two_threads_on_one_instance_one_call_is_refused_the_other_completes() {
    let log = Log::default();
    let c = stepped(&log);
    let raw = Shared(c.raw());
    let start = Barrier::new(2);
    let done = AtomicBool::new(false);
    let (steps_ok, steps_busy, reads_ok, reads_busy) = (
        AtomicUsize::new(0),
        AtomicUsize::new(0),
        AtomicUsize::new(0),
        AtomicUsize::new(0),
    );
    const STEPS: usize = 300;
    std::thread::scope(|s| {
        s.spawn(|| {
            start.wait();
            let mut k = 0;
            while k < STEPS {
                let mut t = 0.0;
                // SAFETY: exported functions on a pointer they look up; valid out-pointers.
                let (st_t, st) = unsafe {
                    let st_t = fmi2GetRealStatus(raw.get(), 2, &mut t);
                    if st_t != 0 {
                        (st_t, 3)
                    } else {
                        (0, fmi2DoStep(raw.get(), t, 1e-3, 0))
                    }
                };
                match (st_t, st) {
                    (0, 0) => {
                        steps_ok.fetch_add(1, Ordering::Relaxed);
                        k += 1;
                    }
                    (_, 3) => {
                        steps_busy.fetch_add(1, Ordering::Relaxed);
                    }
                    other => panic!("step: {other:?}"),
                }
            }
            done.store(true, Ordering::Release);
        });
        s.spawn(|| {
            start.wait();
            let vrs = [1001u32, 1002, 2002];
            let mut x = [0.0; 3];
            while !done.load(Ordering::Acquire) {
                // SAFETY: as above.
                let st = unsafe { fmi2GetReal(raw.get(), vrs.as_ptr(), 3, x.as_mut_ptr()) };
                match st {
                    0 => {
                        assert!(x[1] > 1e3, "left.Fz {x:?}");
                        reads_ok.fetch_add(1, Ordering::Relaxed);
                    }
                    3 => {
                        reads_busy.fetch_add(1, Ordering::Relaxed);
                    }
                    s => panic!("get: status {s}"),
                }
            }
        });
    });
    let (so, sb, ro, rb) = (
        steps_ok.into_inner(),
        steps_busy.into_inner(),
        reads_ok.into_inner(),
        reads_busy.into_inner(),
    );
    eprintln!(
        "two threads on one instance: {so} steps done, {sb} refused; {ro} reads done, {rb} refused (busy)"
    );
    assert_eq!(so, STEPS);
    // (whether the two overlapped depends on the scheduler; the rendezvous test below makes
    // them overlap for certain)
    // the refused calls changed nothing: the time is the successful steps' sum, and the
    // instance goes on
    let mut t = 0.0;
    // SAFETY: a live instance.
    assert_eq!(unsafe { fmi2GetRealStatus(c.raw(), 2, &mut t) }, 0);
    assert!((t - (3 + STEPS) as f64 * 1e-3).abs() < 1e-12, "time {t}");
    assert_eq!(c.do_step(t, 1e-3), 0, "{}", messages(&log));
    assert!(!messages(&log).contains("panic"));
}

/// A logger that, once armed, tells the other thread it is inside a call and waits for it.
struct Rendezvous {
    armed: AtomicBool,
    inside: std::sync::Mutex<std::sync::mpsc::Sender<()>>,
    resume: std::sync::Mutex<std::sync::mpsc::Receiver<()>>,
}

unsafe extern "C" fn rendezvous_logger(
    env: *mut c_void,
    _name: *const c_char,
    _status: i32,
    _category: *const c_char,
    _message: *const c_char,
) {
    // SAFETY: env is the test's Rendezvous, alive for the instance's life.
    let r = unsafe { &*(env as *const Rendezvous) };
    if r.armed.swap(false, Ordering::SeqCst) {
        r.inside.lock().unwrap().send(()).unwrap();
        r.resume.lock().unwrap().recv().unwrap();
    }
}

#[test]
fn a_call_on_an_instance_held_by_another_thread_is_refused_for_certain() {
    let (inside_tx, inside_rx) = std::sync::mpsc::channel();
    let (resume_tx, resume_rx) = std::sync::mpsc::channel();
    let r = Rendezvous {
        armed: AtomicBool::new(false),
        inside: std::sync::Mutex::new(inside_tx),
        resume: std::sync::Mutex::new(resume_rx),
    };
    let log = Log::default();
    let mut cb = callbacks(&log);
    // SAFETY: the logger's fixed arguments as in fmi_support's; the variadic part is unused.
    cb.logger = Some(unsafe {
        std::mem::transmute::<
            unsafe extern "C" fn(*mut c_void, *const c_char, i32, *const c_char, *const c_char),
            unsafe extern "C" fn(
                *mut c_void,
                *const c_char,
                i32,
                *const c_char,
                *const c_char,
                ...
            ),
        >(rendezvous_logger)
    });
    cb.component_environment = &r as *const Rendezvous as *mut c_void;
    let name = std::ffi::CString::new("held").unwrap();
    let guid = std::ffi::CString::new(wheel_rail_wear::fmi2::description::guid()).unwrap();
    // SAFETY: valid strings and callbacks; `r` outlives the instance.
    let c = unsafe { fmi2Instantiate(name.as_ptr(), 1, guid.as_ptr(), ptr::null(), &cb, 0, 0) };
    assert!(!c.is_null());
    let raw = Shared(c);
    std::thread::scope(|s| {
        s.spawn(|| {
            r.armed.store(true, Ordering::SeqCst);
            let mut x = 0.0;
            // a status query before initialisation: refused and logged while the call holds
            // the instance, and the logger waits there
            // SAFETY: a live instance, a valid out-pointer.
            let st = unsafe { fmi2GetRealStatus(raw.get(), 0, &mut x) };
            assert_eq!(st, 3, "fmi2GetRealStatus in state Instantiated");
        });
        s.spawn(move || {
            inside_rx.recv().unwrap();
            let vr = 1002u32;
            let mut x = 0.0;
            // SAFETY: the exported functions look the pointer up.
            unsafe {
                assert_eq!(
                    fmi2GetReal(raw.get(), &vr, 1, &mut x),
                    3,
                    "a call on a held instance"
                );
                assert_eq!(fmi2SetReal(raw.get(), &vr, 1, &x), 3);
                fmi2FreeInstance(raw.get()); // refused: held
            }
            resume_tx.send(()).unwrap();
        });
    });
    // the instance is alive and works
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
        assert_eq!(fmi2EnterInitializationMode(c), 0);
        assert_eq!(fmi2ExitInitializationMode(c), 0);
        assert_eq!(fmi2DoStep(c, 0.0, 1e-3, 0), 0);
        fmi2FreeInstance(c);
    }
}

#[test]
fn two_threads_on_one_c_api_model() {
    // Each thread wants 200 evaluations and retries a refused call: a call on a model that the
    // other thread's call holds is refused (busy), never blocked, raced or crashed. How many are
    // refused depends on the scheduler (under load most can be: 283 of 400 calls once), so the
    // test asserts what does not: every call either completes or is refused, both threads get
    // their 200 evaluations, and each gives the single-thread result bit for bit.
    // SAFETY: the C API with valid out-pointers; the model pointer is shared on purpose.
    unsafe {
        let mut cfg = std::mem::zeroed();
        assert_eq!(wrw_config_default(&mut cfg), 0);
        let m = wrw_model_new(&cfg);
        assert!(!m.is_null());
        let mut st = std::mem::zeroed();
        assert_eq!(wrw_state_default(&mut st), 0);
        let mut alone: WrwResult = std::mem::zeroed();
        assert_eq!(wrw_model_evaluate(m, &st, &mut alone), 0);
        let shared = Shared(m as *mut c_void);
        let busy = AtomicUsize::new(0);
        let ok = AtomicUsize::new(0);
        let start = Barrier::new(2);
        let alone = &alone;
        std::thread::scope(|s| {
            for _ in 0..2 {
                s.spawn(|| {
                    let m = shared.get() as *mut WrwModel;
                    let mut st = std::mem::zeroed();
                    assert_eq!(wrw_state_default(&mut st), 0);
                    let mut out: WrwResult = std::mem::zeroed();
                    start.wait();
                    let mut done = 0;
                    let mut tries = 0usize;
                    while done < 200 {
                        tries += 1;
                        assert!(tries < 10_000_000, "a thread was refused 10 million times");
                        match wrw_model_evaluate(m, &st, &mut out) {
                            0 => {
                                done += 1;
                                ok.fetch_add(1, Ordering::Relaxed);
                                assert!(
                                    same_result(&out, alone),
                                    "an evaluation beside another thread differs"
                                );
                            }
                            _ => {
                                busy.fetch_add(1, Ordering::Relaxed);
                                std::thread::yield_now();
                            }
                        };
                    }
                });
            }
        });
        let (ok, busy) = (ok.into_inner(), busy.into_inner());
        eprintln!("two threads on one C API model: {ok} evaluations done, {busy} refused (busy)");
        assert_eq!(ok, 400);
        wrw_model_free(m);
    }
}

/// Whether two C API results agree bit for bit in the wheels' forces, moments, normal loads,
/// Tγ and patch counts, the solved pose and ω, and the status.
fn same_result(a: &WrwResult, b: &WrwResult) -> bool {
    let bits = |r: &WrwResult| {
        let mut v: Vec<u64> = vec![
            r.solved_z.to_bits(),
            r.solved_roll.to_bits(),
            r.solved_omega.to_bits(),
            u64::from(r.status),
        ];
        for w in &r.wheels {
            v.extend(w.force.iter().chain(&w.moment).map(|x| x.to_bits()));
            v.extend([
                w.normal.to_bits(),
                w.t_gamma.to_bits(),
                u64::from(w.n_patches),
            ]);
        }
        v
    };
    bits(a) == bits(b)
}

const CHILD: &str = "WRW_WILD_POINTERS_CHILD";

/// The calls with wild pointers; each must return its error status.
fn wild_pointer_calls() {
    let log = Log::default();
    let live = stepped(&log);
    let log3 = Log::default();
    let live3 = Fmu3::new("robust3", &log3);
    let freed = {
        let f = Fmu::new("freed", &log);
        f.raw()
    }; // dropped: fmi2FreeInstance
    let on_stack = 0u64;
    let mut state = ptr::null_mut();
    // SAFETY: the exported functions on pointers they look up before reading.
    unsafe {
        assert_eq!(fmi2GetFMUstate(live.raw(), &mut state), 0);
        let wild: [(&str, *mut c_void); 6] = [
            ("0x3039", 0x3039 as *mut c_void),
            ("0xdeadbeef00", 0x00de_adbe_ef00_usize as *mut c_void),
            ("a freed instance", freed),
            ("an FMI 3.0 instance", live3.raw()),
            ("a state", state),
            ("a stack address", &on_stack as *const u64 as *mut c_void),
        ];
        let vr = 1002u32;
        let mut x = 0.0;
        for (what, p) in wild {
            assert_eq!(fmi2DoStep(p, 0.0, 1e-3, 0), 3, "fmi2DoStep({what})");
            assert_eq!(fmi2GetReal(p, &vr, 1, &mut x), 3, "fmi2GetReal({what})");
            assert_eq!(fmi2SetReal(p, &vr, 1, &x), 3, "fmi2SetReal({what})");
            assert_eq!(fmi2Reset(p), 3, "fmi2Reset({what})");
            fmi2FreeInstance(p);
            assert_eq!(
                fmi3DoStep(
                    p, 0.0, 1e-3, true, &mut false, &mut false, &mut false, &mut 0.0
                ),
                3,
                "fmi3DoStep({what})"
            );
            assert_eq!(
                fmi3GetFloat64(p, &vr, 1, &mut x, 1),
                3,
                "fmi3GetFloat64({what})"
            );
            if what != "an FMI 3.0 instance" {
                fmi3FreeInstance(p);
            }
            let m = p as *mut WrwModel;
            let st = std::mem::zeroed();
            let mut out = std::mem::zeroed();
            assert_eq!(
                wrw_model_evaluate(m, &st, &mut out),
                -1,
                "wrw_model_evaluate({what})"
            );
            assert_eq!(wrw_model_wear_grid(m, 0, ptr::null_mut(), 0), -1);
            wrw_model_free(m);
            // as a state of a live instance
            if what != "a state" {
                assert_eq!(fmi2SetFMUstate(live.raw(), p), 3, "fmi2SetFMUstate({what})");
                let mut n = 0;
                assert_eq!(fmi2SerializedFMUstateSize(live.raw(), p, &mut n), 3);
                let mut q = p;
                assert_eq!(
                    fmi2FreeFMUstate(live.raw(), &mut q),
                    3,
                    "fmi2FreeFMUstate({what})"
                );
            }
        }
        // a state freed twice
        let mut s2 = state;
        assert_eq!(fmi2FreeFMUstate(live.raw(), &mut state), 0);
        assert_eq!(
            fmi2FreeFMUstate(live.raw(), &mut s2),
            3,
            "a state freed twice"
        );
        assert_eq!(fmi2SetFMUstate(live.raw(), s2), 3, "a freed state");
    }
    // the live instances are untouched
    assert_eq!(live.do_step(3e-3, 1e-3), 0, "{}", messages(&log));
    eprintln!("wild pointers: every call refused");
}

#[test]
fn wild_pointers_are_refused_in_a_subprocess() {
    if std::env::var_os(CHILD).is_some() {
        wild_pointer_calls();
        return;
    }
    let exe = std::env::current_exe().unwrap();
    let out = std::process::Command::new(exe)
        .args([
            "--exact",
            "wild_pointers_are_refused_in_a_subprocess",
            "--nocapture",
            "--test-threads=1",
        ])
        .env(CHILD, "1")
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success(),
        "the child process failed ({:?}): {err}",
        out.status
    );
    assert!(err.contains("wild pointers: every call refused"), "{err}");
    assert!(
        err.contains("refused (fmi2Error)") && err.contains("not freed"),
        "{err}"
    );
}
