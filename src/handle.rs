//! Live handles: every pointer this library hands a C host (FMI 2.0 and 3.0 instances, their FMU
//! states, the C API's models) is looked up in a registry before it is read, and is held by one
//! call at a time. One implementation for the three exports (docs/robustness.md).
//!
//! - [`new`] boxes a value in a slot and enters the slot's address in a process-wide registry with
//!   its kind: a tag (which standard's instance or state) and the value's Rust type.
//! - [`acquire`] looks the address up under the registry's lock: a NULL pointer, one this library
//!   never gave out, one already freed or one of another kind is refused *without being read*;
//!   otherwise it sets the slot's busy flag (still under the lock) and returns a [`Guard`], the
//!   only access to the value, which clears the flag when dropped. A call on a slot another call
//!   holds — a second thread on one instance, or a logger callback that calls back into the
//!   instance it logs for — is refused with [`Refused::Busy`], and the first call completes
//!   undisturbed.
//! - [`destroy`] removes a slot that no call holds from the registry and returns its value; a busy
//!   slot is not freed (the free is refused: the memory stays with the call that holds it).
//! - [`call`]: the export wrapper of every FMI function — acquire, run the safe function inside
//!   `catch_unwind`, report a caught panic to the value — so no panic crosses the C boundary.
//!
//! What it cannot tell: a freed pointer whose address the allocator has since reused for a new
//! handle of the same kind reaches that new handle (the registry knows addresses, not the host's
//! intent). Cost: one uncontended mutex lock and a B-tree look-up per call, about 100
//! instructions against the 0.2–1 M of a step.

use std::any::{Any, TypeId};
use std::collections::BTreeMap;
use std::ffi::{CStr, c_char, c_void};
use std::ops::{Deref, DerefMut};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::ptr::NonNull;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Mutex, MutexGuard};

/// What a handle points to: the busy flag and the value.
struct Slot<T> {
    busy: AtomicBool,
    value: T,
}

/// The live slots: address → (tag, type of the slot).
type Registry = BTreeMap<usize, (u64, TypeId)>;

static LIVE: Mutex<Registry> = Mutex::new(BTreeMap::new());

/// The registry (a panic while it was held leaves it consistent: every update is one call).
fn live() -> MutexGuard<'static, Registry> {
    LIVE.lock().unwrap_or_else(|e| e.into_inner())
}

/// Why a pointer was refused.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Refused {
    /// It is NULL.
    Null,
    /// It is not a live handle of the kind asked for: never given out, freed, or of another kind.
    NotLive,
    /// Another call holds it (another thread, or a callback re-entering the library).
    Busy,
}

impl Refused {
    /// The words for a message: "`func` called with {words} `what`".
    pub fn words(self) -> &'static str {
        match self {
            Refused::Null => "a NULL",
            Refused::NotLive => "an invalid, freed or foreign",
            Refused::Busy => "a busy (in use by another thread or by a callback in progress)",
        }
    }
}

/// Box `value` as a live handle of kind `tag`.
pub fn new<T: 'static>(tag: u64, value: T) -> *mut c_void {
    let slot = Box::into_raw(Box::new(Slot {
        busy: AtomicBool::new(false),
        value,
    }));
    live().insert(slot as usize, (tag, TypeId::of::<Slot<T>>()));
    slot as *mut c_void
}

/// Exclusive access to a live handle's value; releases the handle when dropped.
pub struct Guard<T> {
    slot: NonNull<Slot<T>>,
}

impl<T> Deref for Guard<T> {
    type Target = T;
    fn deref(&self) -> &T {
        // SAFETY: the slot is live while the guard exists (destroy refuses a busy slot) and the
        // busy flag makes this guard its only user.
        unsafe { &(*self.slot.as_ptr()).value }
    }
}

impl<T> DerefMut for Guard<T> {
    fn deref_mut(&mut self) -> &mut T {
        // SAFETY: as in deref; the guard is the value's only user.
        unsafe { &mut (*self.slot.as_ptr()).value }
    }
}

impl<T> Drop for Guard<T> {
    fn drop(&mut self) {
        // SAFETY: the slot is live while the guard exists; only its flag is touched.
        unsafe { (*self.slot.as_ptr()).busy.store(false, Ordering::Release) };
    }
}

/// The slot at `p` if it is a live handle of kind `tag` holding a `T`, with its busy flag set.
/// Must be called with the registry locked.
fn claim<T: 'static>(
    reg: &Registry,
    p: *mut c_void,
    tag: u64,
) -> Result<NonNull<Slot<T>>, Refused> {
    let slot = NonNull::new(p as *mut Slot<T>).ok_or(Refused::Null)?;
    if reg.get(&(p as usize)) != Some(&(tag, TypeId::of::<Slot<T>>())) {
        return Err(Refused::NotLive);
    }
    // SAFETY: registered ⇒ a live Slot<T> made by `new` (a slot leaves the registry, under its
    // lock, before it is freed); only the flag is read, through a reference to the field alone.
    let busy = unsafe { &(*slot.as_ptr()).busy };
    busy.compare_exchange(false, true, Ordering::Acquire, Ordering::Relaxed)
        .map_err(|_| Refused::Busy)?;
    Ok(slot)
}

/// The value behind `p`, held until the guard is dropped.
pub fn acquire<T: 'static>(p: *mut c_void, tag: u64) -> Result<Guard<T>, Refused> {
    let reg = live();
    claim::<T>(&reg, p, tag).map(|slot| Guard { slot })
}

/// Free the handle `p` and return its value (refused if it is not live, or busy).
pub fn destroy<T: 'static>(p: *mut c_void, tag: u64) -> Result<T, Refused> {
    let slot = {
        let mut reg = live();
        let slot = claim::<T>(&reg, p, tag)?;
        reg.remove(&(p as usize));
        slot
    };
    // SAFETY: made by Box::into_raw in `new`, out of the registry now, and claimed by this call:
    // no other call can reach it.
    Ok(unsafe { Box::from_raw(slot.as_ptr()) }.value)
}

/// The text of a panic payload.
pub fn panic_text(p: &(dyn Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "a panic without a message".to_string()
    }
}

/// The export wrapper: run `f` on the value behind `p` inside `catch_unwind`. A refused pointer
/// gives `refused(why)`; a panic is handed to `on_panic` (itself guarded) and gives `failed`.
pub fn call<T: 'static, R>(
    p: *mut c_void,
    tag: u64,
    refused: impl FnOnce(Refused) -> R,
    failed: R,
    f: impl FnOnce(&mut T) -> R,
    on_panic: impl FnOnce(&mut T, &str),
) -> R {
    let mut g = match acquire::<T>(p, tag) {
        Ok(g) => g,
        Err(why) => return refused(why),
    };
    match catch_unwind(AssertUnwindSafe(|| f(&mut g))) {
        Ok(r) => r,
        Err(e) => {
            let what = panic_text(e.as_ref());
            let _ = catch_unwind(AssertUnwindSafe(|| on_panic(&mut g, &what)));
            failed
        }
    }
}

// ------------------------------------------------------------------ pointer helpers of the exports

/// A slice from a C array; `None` when the pointer is NULL but `n` > 0.
///
/// # Safety
/// `p` is NULL or points to `n` valid values.
pub unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: by the caller's contract.
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

/// A mutable slice from a C array; `None` when the pointer is NULL but `n` > 0.
///
/// # Safety
/// `p` is NULL or points to `n` writable values.
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: by the caller's contract.
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

/// A C string as text (lossy UTF-8); `None` for NULL.
///
/// # Safety
/// `p` is NULL or a NUL-terminated string.
pub unsafe fn text(p: *const c_char) -> Option<String> {
    if p.is_null() {
        None
    } else {
        // SAFETY: by the caller's contract.
        Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refuses_what_is_not_live_and_what_is_busy() {
        let p = new(7, 41_u32);
        assert_eq!(acquire::<u32>(ptr(0), 7).err(), Some(Refused::Null));
        assert_eq!(acquire::<u32>(ptr(0x3039), 7).err(), Some(Refused::NotLive));
        assert_eq!(acquire::<u32>(p, 8).err(), Some(Refused::NotLive)); // another tag
        assert_eq!(acquire::<u64>(p, 7).err(), Some(Refused::NotLive)); // another type
        {
            let mut g = acquire::<u32>(p, 7).unwrap();
            *g += 1;
            assert_eq!(acquire::<u32>(p, 7).err(), Some(Refused::Busy));
            assert_eq!(destroy::<u32>(p, 7).err(), Some(Refused::Busy));
        }
        assert_eq!(*acquire::<u32>(p, 7).unwrap(), 42);
        assert_eq!(destroy::<u32>(p, 7), Ok(42));
        assert_eq!(acquire::<u32>(p, 7).err(), Some(Refused::NotLive));
        assert_eq!(destroy::<u32>(p, 7).err(), Some(Refused::NotLive));
    }

    #[test]
    fn a_panic_is_caught_and_reported_to_the_value() {
        let p = new(9, String::new());
        let r = call::<String, i32>(
            p,
            9,
            |_| -1,
            -2,
            |_| panic!("boom"),
            |s, what| s.push_str(what),
        );
        assert_eq!(r, -2);
        assert_eq!(destroy::<String>(p, 9).unwrap(), "boom");
    }

    fn ptr(a: usize) -> *mut c_void {
        a as *mut c_void
    }
}
