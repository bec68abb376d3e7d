//! The saved FMU states behind the FMI 2.0 `fmi2FMUstate` and FMI 3.0 `fmi3FMUState` pointers:
//! one implementation of get, set, free, serialise and deserialise for both exports, which differ
//! only in their names and in the magic that tells their states apart ([`Kind`]).

use std::ffi::c_void;
use std::ptr;

use super::export::{null_arg, slice, slice_mut};
use super::instance::{Instance, Snapshot, Status, allowed};

/// What distinguishes the two standards' states: the magic of their boxes and the words of the
/// messages.
pub(crate) struct Kind {
    /// First word of every box of this kind (a state of the other standard is refused).
    pub magic: u64,
    /// The argument's name in messages (`FMUstate`, `FMUState`).
    pub label: &'static str,
    /// The size function named when a buffer is too small.
    pub size_fn: &'static str,
}

/// What a state pointer points to.
struct StateBox {
    magic: u64,
    snap: Snapshot,
}

/// The box behind `s`, if it is one of this kind.
///
/// # Safety
/// `s` is NULL or a state from this library not yet freed.
unsafe fn state_box<'a>(k: &Kind, s: *mut c_void) -> Option<&'a mut StateBox> {
    let b = s as *mut StateBox;
    if b.is_null() {
        return None;
    }
    // SAFETY: the caller's contract.
    let b = unsafe { &mut *b };
    (b.magic == k.magic).then_some(b)
}

fn new_box(k: &Kind, snap: Snapshot) -> *mut c_void {
    Box::into_raw(Box::new(StateBox {
        magic: k.magic,
        snap,
    })) as *mut c_void
}

fn not_ours(k: &Kind, inst: &Instance, func: &str) -> Status {
    inst.error(
        func,
        &format!("{} is NULL or not a state of this FMU", k.label),
    )
}

/// Save the instance's state (a new one, or into `*state` if it already holds one of ours).
///
/// # Safety
/// `state` is NULL or points to NULL or to a state from this library.
pub(crate) unsafe fn get(
    k: &Kind,
    inst: &mut Instance,
    func: &str,
    state: *mut *mut c_void,
) -> Status {
    if state.is_null() {
        return null_arg(inst, func, k.label);
    }
    // SAFETY: the caller's contract.
    unsafe {
        if let Some(b) = state_box(k, *state) {
            return inst.get_state_into(&mut b.snap);
        }
        match inst.get_state() {
            Ok(snap) => {
                *state = new_box(k, snap);
                Status::Ok
            }
            Err(s) => s,
        }
    }
}

/// Restore a saved state.
///
/// # Safety
/// `state` is NULL or a state from this library.
pub(crate) unsafe fn set(k: &Kind, inst: &mut Instance, func: &str, state: *mut c_void) -> Status {
    // SAFETY: the caller's contract.
    match unsafe { state_box(k, state) } {
        Some(b) => inst.set_state(&b.snap),
        None => not_ours(k, inst, func),
    }
}

/// Free a saved state and set `*state` to NULL (a NULL `*state` is ignored).
///
/// # Safety
/// `state` is NULL or points to NULL or to a state from this library.
pub(crate) unsafe fn free(
    k: &Kind,
    inst: &mut Instance,
    func: &str,
    state: *mut *mut c_void,
) -> Status {
    if state.is_null() {
        return null_arg(inst, func, k.label);
    }
    // SAFETY: the caller's contract.
    unsafe {
        if (*state).is_null() {
            return Status::Ok;
        }
        if state_box(k, *state).is_none() {
            return inst.error(
                func,
                &format!("*{} is not a state of this FMU (or freed twice)", k.label),
            );
        }
        let mut b = Box::from_raw(*state as *mut StateBox);
        b.magic = 0;
        drop(b);
        *state = ptr::null_mut();
    }
    Status::Ok
}

/// The size in bytes of a state's serialisation.
///
/// # Safety
/// `state` a state from this library; `size` NULL or writable.
pub(crate) unsafe fn serialized_size(
    k: &Kind,
    inst: &mut Instance,
    func: &str,
    state: *mut c_void,
    size: *mut usize,
) -> Status {
    if size.is_null() {
        return null_arg(inst, func, "size");
    }
    // SAFETY: the caller's contract.
    match unsafe { state_box(k, state) } {
        Some(b) => {
            // SAFETY: `size` is not NULL and writable by the caller's contract.
            unsafe { *size = inst.serialize(&b.snap).len() };
            Status::Ok
        }
        None => not_ours(k, inst, func),
    }
}

/// Serialise a state into `size` bytes (as the size function gave).
///
/// # Safety
/// `state` a state from this library; `bytes` NULL or holding `size` bytes.
pub(crate) unsafe fn serialize(
    k: &Kind,
    inst: &mut Instance,
    func: &str,
    state: *mut c_void,
    bytes: *mut u8,
    size: usize,
) -> Status {
    // SAFETY: the caller's contract.
    let Some(b) = (unsafe { state_box(k, state) }) else {
        return not_ours(k, inst, func);
    };
    let data = inst.serialize(&b.snap);
    if size < data.len() {
        return inst.error(
            func,
            &format!(
                "size = {size} bytes is too small: the state needs {} ({})",
                data.len(),
                k.size_fn
            ),
        );
    }
    // SAFETY: `bytes` holds at least `size` ≥ data.len() bytes by the caller's contract.
    let Some(out) = (unsafe { slice_mut(bytes, data.len()) }) else {
        return null_arg(inst, func, "serializedState");
    };
    out.copy_from_slice(&data);
    Status::Ok
}

/// Make a state from its serialisation (into `*state` if it already holds one of ours).
///
/// # Safety
/// `bytes` NULL or holding `size` bytes; `state` NULL or pointing to NULL or to a state from this
/// library.
pub(crate) unsafe fn deserialize(
    k: &Kind,
    inst: &mut Instance,
    func: &str,
    bytes: *const u8,
    size: usize,
    state: *mut *mut c_void,
) -> Status {
    if state.is_null() {
        return null_arg(inst, func, k.label);
    }
    // SAFETY: the caller's contract.
    let Some(data) = (unsafe { slice(bytes, size) }) else {
        return null_arg(inst, func, "serializedState");
    };
    if !inst.allowed(func, allowed::ANY) {
        return Status::Error;
    }
    match inst.deserialize(data) {
        Ok(snap) => {
            // SAFETY: the caller's contract.
            unsafe {
                if let Some(b) = state_box(k, *state) {
                    b.snap = snap;
                } else {
                    *state = new_box(k, snap);
                }
            }
            Status::Ok
        }
        Err(e) => inst.error(func, &e),
    }
}
