//! `fmi2SetReal` + `fmi2DoStep` + `fmi2GetReal` allocate nothing once an instance is running,
//! the wear outputs included, for every contact model and normal mode; a profile update does
//! allocate (it builds the worn profiles and a new model), which shows that the counter counts.
//! A global allocator counts the allocations of the calling thread.
#![allow(unsafe_code)]

mod fmi_support;

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use fmi_support::{Fmu, Log, all_real_vrs, vr};
use wheel_rail_wear::fmi2::export::{fmi2DoStep, fmi2GetReal, fmi2SetReal};

struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

// SAFETY: forwards to the system allocator; counting touches only a const-initialised
// thread-local Cell, which allocates nothing.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.with(|c| c.set(c.get() + 1));
        // SAFETY: the caller's contract.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: the caller's contract.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.with(|c| c.set(c.get() + 1));
        // SAFETY: the caller's contract.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}

/// `n` steps from step `k0` (ws.y and ws.vy change each step, so each evaluates both wheels),
/// reading every output after each; the allocations they made.
fn steps(c: &Fmu, k0: usize, n: usize, outs: &[u32], buf: &mut [f64]) -> usize {
    let set = [vr("ws.y"), vr("ws.vy")];
    let before = allocations();
    for k in k0..k0 + n {
        let t = k as f64 * 1e-3;
        let x = [2e-3 + 1e-3 * (t * 40.0).sin(), 0.04 * (t * 40.0).cos()];
        // SAFETY: a live instance; arrays of the lengths passed.
        unsafe {
            assert_eq!(fmi2SetReal(c.raw(), set.as_ptr(), 2, x.as_ptr()), 0);
            assert_eq!(fmi2DoStep(c.raw(), t, 1e-3, 0), 0);
            assert_eq!(
                fmi2GetReal(c.raw(), outs.as_ptr(), outs.len(), buf.as_mut_ptr()),
                0
            );
        }
    }
    allocations() - before
}

#[test]
fn steps_with_the_wear_outputs_allocate_nothing_and_a_profile_update_does() {
    let outs = all_real_vrs();
    let mut buf = vec![0.0; outs.len()];
    // (normalMode, contactModel, omegaMode)
    for (normal, model, omega) in [(1, 1, 1), (1, 3, 1), (2, 1, 1), (2, 1, 2), (1, 2, 1)] {
        let log = Log::default();
        let c = Fmu::new("alloc", &log);
        assert_eq!(
            c.set_ints(&[
                (vr("normalMode"), normal),
                (vr("contactModel"), model),
                (vr("omegaMode"), omega),
                (vr("profileUpdate"), 2),
            ]),
            0
        );
        assert_eq!(
            c.set_reals(&[
                (vr("ws.y"), 2e-3),
                (vr("ws.z"), -8e-5),
                (vr("wearScale"), 1e6),
                (vr("profileUpdateDistance"), 2.0),
            ]),
            0
        );
        assert_eq!(c.initialise(), 0, "{:?}", log.lock().unwrap());
        // warm up: the first steps size the buffers the model keeps
        steps(&c, 0, 5, &outs, &mut buf);
        let case = format!("normalMode {normal}, contactModel {model}, omegaMode {omega}");
        // 2 m between updates at 83.3 m/s: 24 steps; the warm-up rolled 0.42 m
        assert_eq!(steps(&c, 5, 15, &outs, &mut buf), 0, "{case}");
        assert!(
            steps(&c, 20, 10, &outs, &mut buf) > 0,
            "{case}: the profile update allocates (the counter counts)"
        );
        assert_eq!(c.get_ints(&[vr("profileUpdates")]).1, vec![1], "{case}");
        steps(&c, 30, 2, &outs, &mut buf);
        assert_eq!(steps(&c, 32, 10, &outs, &mut buf), 0, "{case}, worn wheels");
        drop(c);
    }
}

/// Model exchange: an integrator's stages (fmi2SetTime, fmi2SetReal, fmi2GetReal),
/// fmi2CompletedIntegratorStep and fmi2GetDirectionalDerivative allocate nothing once running.
#[test]
fn model_exchange_steps_and_derivatives_allocate_nothing() {
    use wheel_rail_wear::fmi2::export::{
        fmi2CompletedIntegratorStep, fmi2EnterContinuousTimeMode, fmi2GetDirectionalDerivative,
        fmi2NewDiscreteStates, fmi2SetTime,
    };
    let outs = [vr("left.Fy"), vr("left.Fz"), vr("right.Fy"), vr("right.Mz")];
    let knowns = [vr("ws.y"), vr("ws.z"), vr("ws.yaw")];
    let set = [vr("ws.y"), vr("ws.vy")];
    for (normal, model) in [(1, 1), (1, 3), (2, 3)] {
        let log = Log::default();
        let c = Fmu::new_me("alloc-me", &log);
        assert_eq!(
            c.set_ints(&[(vr("normalMode"), normal), (vr("contactModel"), model)]),
            0
        );
        assert_eq!(c.set_reals(&[(vr("ws.y"), 2e-3), (vr("ws.z"), -8e-5)]), 0);
        assert_eq!(c.initialise(), 0);
        let mut info = wheel_rail_wear::fmi2::types::EventInfo2::default();
        let (mut buf, mut dv) = ([0.0; 4], [0.0; 4]);
        let run = |k0: usize, n: usize, buf: &mut [f64; 4], dv: &mut [f64; 4]| {
            let before = allocations();
            for k in k0..k0 + n {
                let t = (k + 1) as f64 * 1e-3;
                let x = [2e-3 + 1e-3 * (t * 40.0).sin(), 0.04 * (t * 40.0).cos()];
                let (mut e, mut term) = (0, 0);
                // SAFETY: a live instance; arrays of the lengths passed.
                unsafe {
                    assert_eq!(fmi2SetTime(c.raw(), t - 5e-4), 0);
                    assert_eq!(fmi2SetReal(c.raw(), set.as_ptr(), 2, x.as_ptr()), 0);
                    assert!(fmi2GetReal(c.raw(), outs.as_ptr(), 4, buf.as_mut_ptr()) <= 1);
                    assert!(
                        fmi2GetDirectionalDerivative(
                            c.raw(),
                            outs.as_ptr(),
                            4,
                            knowns.as_ptr(),
                            3,
                            [1.0, 0.5, 0.1].as_ptr(),
                            dv.as_mut_ptr()
                        ) <= 1
                    );
                    assert_eq!(fmi2SetTime(c.raw(), t), 0);
                    assert!(fmi2CompletedIntegratorStep(c.raw(), 1, &mut e, &mut term) <= 1);
                }
            }
            allocations() - before
        };
        // SAFETY: a live instance; the info is writable.
        unsafe {
            assert_eq!(fmi2NewDiscreteStates(c.raw(), &mut info), 0);
            assert_eq!(fmi2EnterContinuousTimeMode(c.raw()), 0);
        }
        run(0, 5, &mut buf, &mut dv);
        assert_eq!(
            run(5, 20, &mut buf, &mut dv),
            0,
            "normalMode {normal}, contactModel {model}"
        );
    }
}

/// A host's rollback ring (the vehicle run keeps one): fmi2GetFMUstate into a state it already
/// holds, and fmi2SetFMUstate from it, allocate nothing once running; a new state (into NULL)
/// does allocate, which shows that the counter counts. The restored instance steps on as it did.
#[test]
fn get_fmu_state_into_a_held_state_and_set_fmu_state_allocate_nothing() {
    use wheel_rail_wear::fmi2::export::{fmi2FreeFMUstate, fmi2GetFMUstate, fmi2SetFMUstate};
    let outs = all_real_vrs();
    let mut buf = vec![0.0; outs.len()];
    let log = Log::default();
    let c = Fmu::new("alloc-state", &log);
    assert_eq!(c.set_reals(&[(vr("ws.y"), 2e-3), (vr("ws.z"), -8e-5)]), 0);
    assert_eq!(c.initialise(), 0, "{:?}", log.lock().unwrap());
    steps(&c, 0, 5, &outs, &mut buf);
    let mut ring = [std::ptr::null_mut(); 3];
    let before = allocations();
    for st in ring.iter_mut() {
        // SAFETY: a live instance; a writable pointer to NULL.
        assert_eq!(unsafe { fmi2GetFMUstate(c.raw(), st) }, 0);
    }
    assert!(
        allocations() > before,
        "a new state allocates (the counter counts)"
    );
    let mut reference = vec![0.0; outs.len()];
    let before = allocations();
    for k in 5..35 {
        let slot = &mut ring[k % 3];
        // SAFETY: a live instance; a state of it.
        unsafe {
            assert_eq!(fmi2GetFMUstate(c.raw(), slot), 0);
        }
        steps(&c, k, 1, &outs, &mut reference);
        // back to the state just saved, and the same step again
        // SAFETY: as above.
        unsafe {
            assert_eq!(fmi2SetFMUstate(c.raw(), *slot), 0);
        }
        steps(&c, k, 1, &outs, &mut buf);
        assert!(
            buf.iter()
                .zip(&reference)
                .all(|(a, b)| a.to_bits() == b.to_bits()),
            "step {k}: the step after a restore differs"
        );
    }
    assert_eq!(
        allocations() - before,
        0,
        "30 steps with a ring of 3 states"
    );
    for st in ring.iter_mut() {
        // SAFETY: a live instance; its state, freed once.
        assert_eq!(unsafe { fmi2FreeFMUstate(c.raw(), st) }, 0);
    }
}
