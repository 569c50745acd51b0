//! Reading the caller's column-major input buffers into nalgebra types, and writing results
//! into the caller's output buffers.
//!
//! Every reader checks its pointer before reading and copies the data into memory owned by
//! Rust (or, for `Mlist`/`Glist`, borrows it only until the result has been computed), so
//! inputs may alias outputs: every input is read before the first output is written.
//! A copy is allocated fallibly: a size too large to allocate is
//! `MR_STATUS_INVALID_ARGUMENT`, never an abort. Every output is checked (null pointer,
//! capacity) before the first one is written.

use nalgebra::{DMatrix, DVector, Matrix3, Matrix4, Matrix6, Vector3, Vector6};

use crate::boundary::Fail;
use crate::checks::Region;

/// Number of doubles in `rows × cols`, or [`Fail::Overflow`] if that count (or its size in
/// bytes) does not fit in `isize` — the limit of any Rust slice.
pub(crate) fn count(rows: usize, cols: usize, arg: &'static str) -> Result<usize, Fail> {
    rows.checked_mul(cols)
        .filter(|n| {
            n.checked_mul(std::mem::size_of::<f64>())
                .is_some_and(|b| b <= isize::MAX as usize)
        })
        .ok_or(Fail::Overflow { arg })
}

/// Borrows `len` doubles at `p`.
///
/// # Safety
///
/// If `len > 0` and `p` is not null, `p` must point to `len` readable, initialised doubles
/// that are not written during the returned borrow.
unsafe fn slice<'a>(p: *const f64, len: usize, arg: &'static str) -> Result<&'a [f64], Fail> {
    if len == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(Fail::Null { arg, len });
    }
    count(len, 1, arg)?;
    // SAFETY: `p` is non-null and, by the caller's contract, points to `len` readable
    // doubles; `len * 8 <= isize::MAX` was checked just above.
    Ok(unsafe { std::slice::from_raw_parts(p, len) })
}

/// Copies `len` doubles at `p` into a vector allocated fallibly: the memory is reserved
/// before the caller's buffer is touched, so a length too large to allocate is an error
/// ([`Fail::TooLarge`]) and nothing is read.
///
/// # Safety
///
/// As for [`slice`].
unsafe fn copy(p: *const f64, len: usize, arg: &'static str) -> Result<Vec<f64>, Fail> {
    if len == 0 {
        return Ok(Vec::new());
    }
    if p.is_null() {
        return Err(Fail::Null { arg, len });
    }
    count(len, 1, arg)?;
    let mut v = Vec::new();
    v.try_reserve_exact(len)
        .map_err(|_| Fail::TooLarge { arg, len })?;
    // SAFETY: forwarded contract (`p` non-null, `len` readable doubles, byte size checked).
    v.extend_from_slice(unsafe { slice(p, len, arg) }?);
    Ok(v)
}

/// Reads a 3-vector.
///
/// # Safety
///
/// `p` must be null or point to 3 readable doubles.
pub(crate) unsafe fn vec3(p: *const f64, arg: &'static str) -> Result<Vector3<f64>, Fail> {
    // SAFETY: forwarded contract.
    Ok(Vector3::from_column_slice(unsafe { slice(p, 3, arg) }?))
}

/// Reads a 6-vector.
///
/// # Safety
///
/// `p` must be null or point to 6 readable doubles.
pub(crate) unsafe fn vec6(p: *const f64, arg: &'static str) -> Result<Vector6<f64>, Fail> {
    // SAFETY: forwarded contract.
    Ok(Vector6::from_column_slice(unsafe { slice(p, 6, arg) }?))
}

/// Reads a column-major 3×3 matrix.
///
/// # Safety
///
/// `p` must be null or point to 9 readable doubles.
pub(crate) unsafe fn mat3(p: *const f64, arg: &'static str) -> Result<Matrix3<f64>, Fail> {
    // SAFETY: forwarded contract.
    Ok(Matrix3::from_column_slice(unsafe { slice(p, 9, arg) }?))
}

/// Reads a column-major 4×4 matrix.
///
/// # Safety
///
/// `p` must be null or point to 16 readable doubles.
pub(crate) unsafe fn mat4(p: *const f64, arg: &'static str) -> Result<Matrix4<f64>, Fail> {
    // SAFETY: forwarded contract.
    Ok(Matrix4::from_column_slice(unsafe { slice(p, 16, arg) }?))
}

/// Reads a column-major `rows × cols` matrix.
///
/// # Safety
///
/// `p` must be null or point to `rows * cols` readable doubles.
pub(crate) unsafe fn dmat(
    p: *const f64,
    rows: usize,
    cols: usize,
    arg: &'static str,
) -> Result<DMatrix<f64>, Fail> {
    let len = count(rows, cols, arg)?;
    // SAFETY: forwarded contract.
    Ok(DMatrix::from_vec(rows, cols, unsafe { copy(p, len, arg) }?))
}

/// Reads a vector of `len` doubles.
///
/// # Safety
///
/// `p` must be null or point to `len` readable doubles.
pub(crate) unsafe fn dvec(
    p: *const f64,
    len: usize,
    arg: &'static str,
) -> Result<DVector<f64>, Fail> {
    // SAFETY: forwarded contract.
    Ok(DVector::from_vec(unsafe { copy(p, len, arg) }?))
}

// `Matrix4<f64>` / `Matrix6<f64>` are `#[repr(C)]` over `ArrayStorage`, a
// `#[repr(transparent)]` `[[f64; R]; C]`: exactly 16 / 36 column-major doubles with the
// alignment of `f64`. `frames4`/`frames6` rely on this to borrow the caller's buffer.
const _: () = {
    assert!(std::mem::size_of::<Matrix4<f64>>() == 16 * std::mem::size_of::<f64>());
    assert!(std::mem::align_of::<Matrix4<f64>>() == std::mem::align_of::<f64>());
    assert!(std::mem::size_of::<Matrix6<f64>>() == 36 * std::mem::size_of::<f64>());
    assert!(std::mem::align_of::<Matrix6<f64>>() == std::mem::align_of::<f64>());
};

/// Borrows `n` contiguous column-major 4×4 matrices (an `Mlist`) in place, without a copy.
///
/// # Safety
///
/// `p` must be null or point to `16 * n` readable doubles, not written during the borrow.
pub(crate) unsafe fn frames4<'a>(
    p: *const f64,
    n: usize,
    arg: &'static str,
) -> Result<&'a [Matrix4<f64>], Fail> {
    let len = count(n, 16, arg)?;
    // SAFETY: forwarded contract.
    let data: &'a [f64] = unsafe { slice(p, len, arg) }?;
    // SAFETY: `data` holds exactly `16 * n` doubles, and a `Matrix4<f64>` is 16 doubles with
    // the alignment of `f64` (checked at compile time above), so the cast slice covers the
    // same initialised memory with the same lifetime.
    Ok(unsafe { std::slice::from_raw_parts(data.as_ptr().cast::<Matrix4<f64>>(), n) })
}

/// Borrows `n` contiguous column-major 6×6 matrices (a `Glist`) in place, without a copy.
///
/// # Safety
///
/// `p` must be null or point to `36 * n` readable doubles, not written during the borrow.
pub(crate) unsafe fn frames6<'a>(
    p: *const f64,
    n: usize,
    arg: &'static str,
) -> Result<&'a [Matrix6<f64>], Fail> {
    let len = count(n, 36, arg)?;
    // SAFETY: forwarded contract.
    let data: &'a [f64] = unsafe { slice(p, len, arg) }?;
    // SAFETY: as in `frames4`, with 36 doubles per `Matrix6<f64>`.
    Ok(unsafe { std::slice::from_raw_parts(data.as_ptr().cast::<Matrix6<f64>>(), n) })
}

/// A caller-provided output buffer of doubles, checked for null on construction.
pub(crate) struct Out {
    p: *mut f64,
    cap: usize,
    arg: &'static str,
}

impl Out {
    /// An output of exactly `len` doubles (a fixed-size result): `p` must not be null.
    pub(crate) fn fixed(p: *mut f64, len: usize, arg: &'static str) -> Result<Out, Fail> {
        if p.is_null() {
            return Err(Fail::Null { arg, len });
        }
        Ok(Out { p, cap: len, arg })
    }

    /// An output of capacity `cap` doubles: `p` may be null only if `cap` is 0.
    pub(crate) fn sized(p: *mut f64, cap: usize, arg: &'static str) -> Result<Out, Fail> {
        if p.is_null() && cap > 0 {
            return Err(Fail::Null { arg, len: cap });
        }
        Ok(Out { p, cap, arg })
    }

    /// The bytes a result of `needed` doubles will occupy (for the overlap check of two
    /// outputs); `needed` must fit (see [`Out::fits`]).
    pub(crate) fn region(&self, needed: usize) -> Region {
        Region {
            arg: self.arg,
            start: self.p as usize,
            bytes: needed.saturating_mul(std::mem::size_of::<f64>()),
        }
    }

    /// Checks that `needed` doubles fit.
    pub(crate) fn fits(&self, needed: usize) -> Result<(), Fail> {
        if needed > self.cap {
            return Err(Fail::TooSmall {
                arg: self.arg,
                needed,
                cap: self.cap,
            });
        }
        Ok(())
    }

    /// Copies `data` into the buffer.
    ///
    /// # Safety
    ///
    /// `fits(data.len())` must have succeeded, and the buffer must be writable for its
    /// capacity (the caller's contract for every output).
    pub(crate) unsafe fn write(&self, data: &[f64]) {
        debug_assert!(data.len() <= self.cap);
        if data.is_empty() {
            return;
        }
        // SAFETY: `p` is non-null (cap >= data.len() > 0 and `sized`/`fixed` rejected a null
        // pointer with a positive capacity), writable for `cap >= data.len()` doubles by the
        // caller's contract; `data` is Rust-owned, so the two do not overlap.
        unsafe { std::ptr::copy_nonoverlapping(data.as_ptr(), self.p, data.len()) };
    }

    /// Copies `data` into the buffer starting at element `offset`.
    ///
    /// # Safety
    ///
    /// `fits(offset + data.len())` must have succeeded, and the buffer must be writable for
    /// its capacity (the caller's contract for every output).
    pub(crate) unsafe fn write_at(&self, offset: usize, data: &[f64]) {
        debug_assert!(offset + data.len() <= self.cap);
        if data.is_empty() {
            return;
        }
        // SAFETY: as in `write`: `p` is non-null, `offset + data.len() <= cap` (checked by
        // the caller through `fits`), so the whole range lies inside the caller's buffer.
        unsafe { std::ptr::copy_nonoverlapping(data.as_ptr(), self.p.add(offset), data.len()) };
    }
}

/// A caller-provided pointer to one scalar result (`double *` or `bool *`), checked for
/// null on construction.
pub(crate) struct Scalar<T> {
    p: *mut T,
}

impl<T: Copy> Scalar<T> {
    /// Checks `p` for null.
    pub(crate) fn new(p: *mut T, arg: &'static str) -> Result<Scalar<T>, Fail> {
        if p.is_null() {
            return Err(Fail::Null { arg, len: 1 });
        }
        Ok(Scalar { p })
    }

    /// The bytes the result occupies (for the overlap check of two outputs).
    pub(crate) fn region(&self, arg: &'static str) -> Region {
        Region {
            arg,
            start: self.p as usize,
            bytes: std::mem::size_of::<T>(),
        }
    }

    /// Stores `v`.
    ///
    /// # Safety
    ///
    /// The pointer must be writable and aligned for `T` (the caller's contract).
    pub(crate) unsafe fn write(&self, v: T) {
        // SAFETY: non-null (checked in `new`), writable by the caller's contract.
        unsafe { self.p.write(v) };
    }
}
