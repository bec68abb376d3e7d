//! The saved FMU states behind the FMI 2.0 `fmi2FMUstate` and FMI 3.0 `fmi3FMUState` pointers:
//! one implementation of get, set, free, serialise and deserialise for both exports, which differ
//! only in their names and in the registry tag that tells their states apart ([`Kind`]). A state
//! pointer is a live handle (crate::handle): looked up before use, held by one call at a time.

use std::ffi::c_void;
use std::ptr;

use crate::fmu::adapter::Call;
use crate::fmu::instance::{Instance, Snapshot, Status};
use crate::handle::{self, Guard, Refused};
use crate::handle::{slice, slice_mut};

/// What distinguishes the two standards' states: the registry tag of their handles and the word
/// of the messages (the functions are named by the instance's adapter).
pub(crate) struct Kind {
    /// The registry tag of this kind's states (a state of the other standard is refused).
    pub tag: u64,
    /// The argument's name in messages (`FMUstate`, `FMUState`).
    pub label: &'static str,
}

/// The saved state behind `s`, held by this call.
fn state_box(k: &Kind, s: *mut c_void) -> Result<Guard<Snapshot>, Refused> {
    handle::acquire::<Snapshot>(s, k.tag)
}

fn new_box(k: &Kind, snap: Snapshot) -> *mut c_void {
    handle::new(k.tag, snap)
}

fn not_ours(k: &Kind, inst: &Instance, func: Call, why: Refused) -> Status {
    inst.error(
        func,
        &format!(
            "{} is {} state: not a live state of this FMU",
            k.label,
            why.words()
        ),
    )
}

/// Save the instance's state (a new one, or into `*state` if it already holds one of ours).
///
/// # Safety
/// `state` is NULL or points to NULL or to a state from this library.
pub(crate) unsafe fn get(
    k: &Kind,
    inst: &mut Instance,
    func: Call,
    state: *mut *mut c_void,
) -> Status {
    if state.is_null() {
        return inst.null_arg(func, k.label);
    }
    // SAFETY: the caller's contract.
    unsafe {
        match state_box(k, *state) {
            Ok(mut b) => return inst.get_state_into(&mut b),
            Err(Refused::Busy) => return not_ours(k, inst, func, Refused::Busy),
            Err(_) => {} // NULL (or not a state): a new one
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
pub(crate) unsafe fn set(k: &Kind, inst: &mut Instance, func: Call, state: *mut c_void) -> Status {
    match state_box(k, state) {
        Ok(b) => inst.set_state(&b),
        Err(why) => not_ours(k, inst, func, why),
    }
}

/// Free a saved state and set `*state` to NULL (a NULL `*state` is ignored).
///
/// # Safety
/// `state` is NULL or points to NULL or to a state from this library.
pub(crate) unsafe fn free(
    k: &Kind,
    inst: &mut Instance,
    func: Call,
    state: *mut *mut c_void,
) -> Status {
    if state.is_null() {
        return inst.null_arg(func, k.label);
    }
    // SAFETY: the caller's contract.
    unsafe {
        if (*state).is_null() {
            return Status::Ok;
        }
        if let Err(why) = handle::destroy::<Snapshot>(*state, k.tag) {
            return inst.error(
                func,
                &format!("*{} is {} state: not freed", k.label, why.words()),
            );
        }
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
    func: Call,
    state: *mut c_void,
    size: *mut usize,
) -> Status {
    if size.is_null() {
        return inst.null_arg(func, "size");
    }
    match state_box(k, state) {
        Ok(b) => {
            // SAFETY: `size` is not NULL and writable by the caller's contract.
            unsafe { *size = inst.serialize(&b).len() };
            Status::Ok
        }
        Err(why) => not_ours(k, inst, func, why),
    }
}

/// Serialise a state into `size` bytes (as the size function gave).
///
/// # Safety
/// `state` a state from this library; `bytes` NULL or holding `size` bytes.
pub(crate) unsafe fn serialize(
    k: &Kind,
    inst: &mut Instance,
    func: Call,
    state: *mut c_void,
    bytes: *mut u8,
    size: usize,
) -> Status {
    let b = match state_box(k, state) {
        Ok(b) => b,
        Err(why) => return not_ours(k, inst, func, why),
    };
    let data = inst.serialize(&b);
    if size < data.len() {
        return inst.error(
            func,
            &format!(
                "size = {size} bytes is too small: the state needs {} ({})",
                data.len(),
                inst.name(Call::SerializedFMUStateSize)
            ),
        );
    }
    // SAFETY: `bytes` holds at least `size` ≥ data.len() bytes by the caller's contract.
    let Some(out) = (unsafe { slice_mut(bytes, data.len()) }) else {
        return inst.null_arg(func, "serializedState");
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
    func: Call,
    bytes: *const u8,
    size: usize,
    state: *mut *mut c_void,
) -> Status {
    if state.is_null() {
        return inst.null_arg(func, k.label);
    }
    // SAFETY: the caller's contract.
    let Some(data) = (unsafe { slice(bytes, size) }) else {
        return inst.null_arg(func, "serializedState");
    };
    if !inst.allowed(func) {
        return Status::Error;
    }
    match inst.deserialize(data) {
        Ok(snap) => {
            // SAFETY: the caller's contract.
            unsafe {
                match state_box(k, *state) {
                    Ok(mut b) => *b = snap,
                    Err(Refused::Busy) => return not_ours(k, inst, func, Refused::Busy),
                    Err(_) => *state = new_box(k, snap),
                }
            }
            Status::Ok
        }
        Err(e) => inst.error(func, &e),
    }
}
