//! The opaque handles (`mr_ik_solver`, `mr_analytic_ik_solver`): a Rust value boxed behind
//! a pointer the caller owns. Every handle type is read, created, copied and released the
//! same way, so those steps are written once here: a NULL handle is
//! `MR_STATUS_NULL_POINTER` naming the argument, a new handle is stored in the caller's
//! `*_out` only once the call has succeeded, and a copy is made inside the panic boundary.

use crate::boundary::{call, mr_status, Fail};
use crate::buffers::Scalar;

/// The handle behind `p`; NULL is `MR_STATUS_NULL_POINTER` naming `arg`.
///
/// # Safety
///
/// `p` must be NULL or a live handle that outlives the returned reference.
pub(crate) unsafe fn get<'a, T>(p: *const T, arg: &'static str) -> Result<&'a T, Fail> {
    // SAFETY: null or a live handle (the caller's contract, forwarded).
    unsafe { p.as_ref() }.ok_or(Fail::Null { arg, len: 1 })
}

/// The handle behind `p`, mutable; NULL is `MR_STATUS_NULL_POINTER` naming `arg`.
///
/// # Safety
///
/// `p` must be NULL or a live handle, not used elsewhere while the reference lives.
pub(crate) unsafe fn get_mut<'a, T>(p: *mut T, arg: &'static str) -> Result<&'a mut T, Fail> {
    // SAFETY: null or a live handle used by no one else (the caller's contract, forwarded).
    unsafe { p.as_mut() }.ok_or(Fail::Null { arg, len: 1 })
}

/// Boxes `value` as a new handle and stores it in `out` (the last step of a successful call).
///
/// # Safety
///
/// `out`'s pointer must be writable.
pub(crate) unsafe fn put<T>(out: &Scalar<*mut T>, value: T) {
    // SAFETY: non-null (checked by `Scalar::new`) and writable (the caller's contract).
    unsafe { out.write(Box::into_raw(Box::new(value))) };
}

/// The body of an `mr_*_clone`: a new handle holding a copy of `src` (argument `arg`), into
/// `*clone_out`; `clone_out` is checked first, and written only on success.
///
/// # Safety
///
/// `src` must be NULL or a live handle; `clone_out` NULL or writable.
pub(crate) unsafe fn clone_into<T: Clone>(
    function: &'static str,
    src: *const T,
    arg: &'static str,
    clone_out: *mut *mut T,
) -> mr_status {
    call(function, || {
        let out = Scalar::new(clone_out, "clone_out")?;
        // SAFETY: null or a live handle (the caller's contract, forwarded).
        let h = unsafe { get(src, arg) }?;
        let copy = h.clone();
        // SAFETY: non-null and writable (the caller's contract, forwarded).
        unsafe { put(&out, copy) };
        Ok(())
    })
}

/// The body of a getter (`mr_ik_solver_dof`, …): `what` of the handle `src` (argument
/// `arg`) into `*out` (argument `out_arg`); `out` is checked first, and written only on
/// success.
///
/// # Safety
///
/// `src` must be NULL or a live handle; `out` NULL or writable.
pub(crate) unsafe fn query<T, V: Copy>(
    function: &'static str,
    src: *const T,
    arg: &'static str,
    out: *mut V,
    out_arg: &'static str,
    what: impl FnOnce(&T) -> V,
) -> mr_status {
    call(function, || {
        let out = Scalar::new(out, out_arg)?;
        // SAFETY: null or a live handle (the caller's contract, forwarded).
        let h = unsafe { get(src, arg) }?;
        // SAFETY: non-null and writable (the caller's contract, forwarded).
        unsafe { out.write(what(h)) };
        Ok(())
    })
}

/// The body of an `mr_*_free`: releases the handle `p` (NULL is accepted and ignored).
///
/// # Safety
///
/// `p` must be NULL or a live handle from [`put`], not used afterwards (nor concurrently).
pub(crate) unsafe fn free<T>(p: *mut T) {
    if !p.is_null() {
        // SAFETY: a live handle from `Box::into_raw` in `put` (the caller's contract).
        drop(unsafe { Box::from_raw(p) });
    }
}
