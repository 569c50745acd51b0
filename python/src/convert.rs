//! Conversions between Python objects and the crate's nalgebra types.
//!
//! Every array argument goes through [`array`]: a float64 NumPy array is read in place
//! (any strides: C- or Fortran-ordered, sliced, negative steps); anything else (lists,
//! tuples, arrays of another numeric dtype) is first turned into an array by
//! `numpy.asarray` and then cast to float64. `None`, strings and objects that are not
//! numbers raise `TypeError`; ragged nested lists raise `DimensionMismatch`; a shape that
//! does not fit the argument raises `DimensionMismatch` naming the function, the argument
//! and both shapes. Outputs are new C-ordered float64 arrays.
//!
//! The common case takes a fast path that costs a few nanoseconds: a NumPy array whose
//! dtype is the native float64 descriptor and whose shape fits the argument is read
//! element by element through its data pointer and strides (so C order, Fortran order and
//! slices alike), straight into the fixed-size nalgebra value; a list or tuple of such
//! arrays (`Mlist`, `Glist` as the reference's users write them), a flat list of Python
//! floats and a nested list of rows of floats (a matrix) are read the same way. Everything else, and every input that is wrong, takes the
//! general path above, so the accepted inputs, the values and the error messages are the
//! same on both paths.
//!
//! Sizes before copies (docs/SPEC.md §6 rule 7, §9): the fast path takes arrays of at most
//! 65 536 elements; larger ones take the general path, where every copy is reserved
//! fallibly (`try_buffer`; an astype cast that NumPy cannot allocate likewise) and one that
//! cannot be is InvalidArgument "too large to allocate". [`check_chain`] runs the crate's
//! chain shape checks from the arrays' shapes before any of them is copied, and
//! [`new_array`] allocates outputs fallibly.

use nalgebra::{DMatrix, DVector, Matrix3, Matrix4, Matrix6, SMatrix, Vector3, Vector6};
use numpy::ndarray::{ArrayViewD, Ix2};
use numpy::npyffi::{self, PyArrayObject, PyArray_Descr};
use numpy::{PyArray1, PyArray2, PyArrayDescr, PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn};
use pyo3::exceptions::{PyMemoryError, PyOverflowError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::sync::GILOnceCell;
use pyo3::types::{PyBool, PyFloat, PyInt, PyList, PyString, PyTuple};
use std::marker::PhantomData;

use crate::errors::{dimension_mismatch, invalid_argument, to_py};

/// `numpy.asarray`, looked up once.
static ASARRAY: GILOnceCell<Py<PyAny>> = GILOnceCell::new();

fn asarray<'py>(py: Python<'py>) -> PyResult<&'py Bound<'py, PyAny>> {
    ASARRAY
        .get_or_try_init(py, || -> PyResult<Py<PyAny>> {
            Ok(py.import("numpy")?.getattr("asarray")?.unbind())
        })
        .map(|f| f.bind(py))
}

/// The argument as a read-only float64 array (see the module docs), with rust-numpy's
/// borrow tracking (used where the data is read without the GIL).
pub fn array<'py>(
    obj: &Bound<'py, PyAny>,
    function: &str,
    name: &str,
) -> PyResult<PyReadonlyArrayDyn<'py, f64>> {
    Ok(float_array(obj, function, name)?.readonly())
}

/// The argument as a float64 array object (see the module docs).
pub fn float_array<'py>(
    obj: &Bound<'py, PyAny>,
    function: &str,
    name: &str,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    if let Ok(a) = obj.downcast::<PyArrayDyn<f64>>() {
        return Ok(a.clone());
    }
    if obj.is_none() {
        return Err(PyTypeError::new_err(format!(
            "{function}: {name} must be an array of numbers, not None"
        )));
    }
    if obj.is_instance_of::<PyString>() {
        return Err(PyTypeError::new_err(format!(
            "{function}: {name} must be an array of numbers, not a string"
        )));
    }
    let py = obj.py();
    let a = match asarray(py)?.call1((obj,)) {
        Ok(a) => a,
        Err(e) if e.is_instance_of::<PyValueError>(py) => {
            return Err(dimension_mismatch(format!(
                "{function}: {name} is not a rectangular array of numbers ({})",
                e.value(py)
            )))
        }
        Err(e) => return Err(e),
    };
    let kind: char = a.getattr("dtype")?.getattr("kind")?.extract()?;
    if !matches!(kind, 'b' | 'i' | 'u' | 'f') {
        let dtype = a.getattr("dtype")?.str()?.to_string();
        return Err(PyTypeError::new_err(format!(
            "{function}: {name} must hold real numbers (got an array of dtype {dtype})"
        )));
    }
    let a = if kind == 'f' && a.downcast::<PyArrayDyn<f64>>().is_ok() {
        a
    } else {
        // The cast is a copy: one that cannot be allocated is InvalidArgument, not an
        // abort or a MemoryError.
        match a.call_method1("astype", ("float64",)) {
            Ok(c) => c,
            Err(e) if e.is_instance_of::<PyMemoryError>(py) => {
                let shape: Vec<usize> = a.getattr("shape")?.extract()?;
                return Err(too_large(function, name, &shape));
            }
            Err(e) => return Err(e),
        }
    };
    Ok(a.downcast_into::<PyArrayDyn<f64>>()?)
}

// ------------------------------------------------------------------ sizes and copies

/// `function: name (shape …) is too large to allocate` (InvalidArgument), for a copy or an
/// output that cannot be reserved.
pub fn too_large(function: &str, name: &str, shape: &[usize]) -> PyErr {
    invalid_argument(format!(
        "{function}: {name} ({}) is too large to allocate",
        shape_str(shape)
    ))
}

/// An empty vector with room for `len` elements, reserved fallibly (`too_large` when the
/// allocation fails or its size overflows).
pub fn try_buffer<T>(len: usize, function: &str, name: &str, shape: &[usize]) -> PyResult<Vec<T>> {
    let mut v = Vec::new();
    v.try_reserve_exact(len)
        .map_err(|_| too_large(function, name, shape))?;
    Ok(v)
}

/// The number of elements of `shape`, or `too_large` when it overflows.
pub fn elements(function: &str, name: &str, shape: &[usize]) -> PyResult<usize> {
    shape
        .iter()
        .try_fold(1usize, |a, &d| a.checked_mul(d))
        .ok_or_else(|| too_large(function, name, shape))
}

/// The shape of an argument that already is a NumPy array of at most three dimensions,
/// read from the array object (no copy, no conversion): `(ndim, shape)`; None for anything
/// else (a list is converted as it is: its size is bounded by the memory it occupies).
#[inline(always)]
pub fn peek(obj: &Bound<'_, PyAny>) -> Option<(usize, [usize; 3])> {
    let py = obj.py();
    // SAFETY: `obj` is checked to be an ndarray before its fields are read.
    unsafe {
        if npyffi::PyArray_Check(py, obj.as_ptr()) == 0 {
            return None;
        }
        let a = obj.as_ptr().cast::<PyArrayObject>();
        let ndim = usize::try_from((*a).nd).ok()?;
        if ndim > 3 {
            return None;
        }
        let mut shape = [0usize; 3];
        for (d, s) in shape.iter_mut().enumerate().take(ndim) {
            *s = *(*a).dimensions.add(d) as usize;
        }
        Some((ndim, shape))
    }
}

/// The length of a vector argument from its array shape (1-D, or a 2-D row or column);
/// None when it is not an array or not a vector (the conversion then reports it).
#[inline(always)]
pub fn peek_len(obj: &Bound<'_, PyAny>) -> Option<usize> {
    match peek(obj)? {
        (1, [n, ..]) => Some(n),
        (2, [1, n, _]) | (2, [n, 1, _]) => Some(n),
        _ => None,
    }
}

/// The chain's shape checks (those of the crate, with its messages and in its order) from
/// the arguments' array shapes, before anything is copied: the screw list has 6 rows, each
/// joint vector n entries, `Mlist` n+1 frames and `Glist` n inertias. Arguments that are
/// not arrays are left to the conversion and the crate (their size is already in memory).
/// So a broadcast view of billions of columns or frames is a `DimensionMismatch`, not a copy.
pub fn check_chain(
    function: &'static str,
    list: (&Bound<'_, PyAny>, &str),
    vectors: &[(&Bound<'_, PyAny>, &str)],
    lists: Option<(&Bound<'_, PyAny>, &Bound<'_, PyAny>)>,
) -> PyResult<()> {
    use modern_robotics::checks;
    let (obj, lname) = list;
    let n = match peek(obj) {
        Some((2, [r, c, _])) => checks::screw_list(function, lname, r, c).map_err(to_py)?,
        _ => return Ok(()),
    };
    for (v, name) in vectors {
        if let Some(len) = peek_len(v) {
            checks::entries(function, name, len, n, lname, "columns").map_err(to_py)?;
        }
    }
    if let Some((ml, gl)) = lists {
        // Only a list of the right element shape is counted here; any other is left to
        // the conversion, which names what is wrong with its elements.
        let mlen = match peek(ml) {
            Some((3, [k, 4, 4])) => Some(k),
            _ => None,
        };
        let glen = match peek(gl) {
            Some((3, [k, 6, 6])) => Some(k),
            _ => None,
        };
        if let Some(k) = mlen {
            checks::frame_lists(function, "Mlist", k, "Glist", n, n).map_err(to_py)?;
        }
        if let Some(k) = glen {
            checks::frame_lists(function, "Mlist", n + 1, "Glist", k, n).map_err(to_py)?;
        }
    }
    Ok(())
}

/// `numpy.empty`, looked up once.
static EMPTY: GILOnceCell<Py<PyAny>> = GILOnceCell::new();

/// A new C-ordered float64 array of `shape` (uninitialised), allocated fallibly: an output
/// too large to allocate is `too_large`, never an abort or a panic.
pub fn new_array<'py>(
    py: Python<'py>,
    shape: &[usize],
    function: &str,
    name: &str,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let count = elements(function, name, shape)?;
    if count.checked_mul(8).is_none_or(|b| b > isize::MAX as usize) {
        return Err(too_large(function, name, shape));
    }
    let empty = EMPTY
        .get_or_try_init(py, || -> PyResult<Py<PyAny>> {
            Ok(py.import("numpy")?.getattr("empty")?.unbind())
        })?
        .bind(py);
    match empty.call1((PyTuple::new(py, shape)?,)) {
        Ok(a) => Ok(a.downcast_into::<PyArrayDyn<f64>>()?),
        Err(e) if e.is_instance_of::<PyMemoryError>(py) || e.is_instance_of::<PyValueError>(py) => {
            Err(too_large(function, name, shape))
        }
        Err(e) => Err(e),
    }
}

// ------------------------------------------------------------------ the fast path

/// Up to this many elements an array argument takes the fast path (whose copies are not
/// reserved fallibly); larger ones take the general path, which reserves every copy.
const FAST_ELEMENTS: usize = 1 << 16;

/// NumPy's native float64 descriptor (`numpy.dtype(float)`), looked up once. The arrays a
/// user makes with `dtype=float` (or from Python floats) carry this very object.
static F64_DESCR: GILOnceCell<Py<PyArrayDescr>> = GILOnceCell::new();

fn f64_descr(py: Python<'_>) -> *mut PyArray_Descr {
    F64_DESCR
        .get_or_init(py, || numpy::dtype::<f64>(py).unbind())
        .as_ptr()
        .cast()
}

/// The elements of a float64 NumPy array argument of at most three dimensions, read through
/// its data pointer and byte strides (any order, any step, negative steps too).
#[derive(Clone, Copy)]
struct Strided<'a> {
    data: *const u8,
    ndim: usize,
    shape: [usize; 3],
    strides: [isize; 3],
    /// The array object the data belongs to, alive and unchanged while this is used.
    _array: PhantomData<&'a ()>,
}

impl Strided<'_> {
    /// Element (i, j) of a 2-D array.
    ///
    /// # Safety
    ///
    /// `ndim == 2`, `i < shape[0]`, `j < shape[1]`.
    #[inline(always)]
    unsafe fn at2(&self, i: usize, j: usize) -> f64 {
        let off = i as isize * self.strides[0] + j as isize * self.strides[1];
        std::ptr::read_unaligned(self.data.offset(off).cast::<f64>())
    }

    /// Element (k, i, j) of a 3-D array.
    ///
    /// # Safety
    ///
    /// `ndim == 3` and every index inside its dimension.
    #[inline(always)]
    unsafe fn at3(&self, k: usize, i: usize, j: usize) -> f64 {
        let off = k as isize * self.strides[0]
            + i as isize * self.strides[1]
            + j as isize * self.strides[2];
        std::ptr::read_unaligned(self.data.offset(off).cast::<f64>())
    }

    /// The length and the byte stride of a vector: a 1-D array, or a 2-D column or row;
    /// None for any other shape.
    #[inline(always)]
    fn as_vector(&self) -> Option<(usize, isize)> {
        match self.ndim {
            1 => Some((self.shape[0], self.strides[0])),
            2 if self.shape[0] == 1 => Some((self.shape[1], self.strides[1])),
            2 if self.shape[1] == 1 => Some((self.shape[0], self.strides[0])),
            _ => None,
        }
    }

    /// Element k of a vector of byte stride `stride` (from `as_vector`).
    ///
    /// # Safety
    ///
    /// `k` is below the length `as_vector` returned with `stride`.
    #[inline(always)]
    unsafe fn at_vec(&self, k: usize, stride: isize) -> f64 {
        std::ptr::read_unaligned(self.data.offset(k as isize * stride).cast::<f64>())
    }
}

/// The fast path's view of `obj`: Some when it is a NumPy array (or a subclass) with the
/// native float64 descriptor and at most three dimensions; None sends the argument down the
/// general path.
#[inline(always)]
fn strided<'a>(obj: &'a Bound<'_, PyAny>) -> Option<Strided<'a>> {
    let py = obj.py();
    // SAFETY: `obj` is checked to be an ndarray before its object is read as one; the
    // fields read are those of every NumPy version's PyArrayObject. The data stays valid
    // while `obj` (borrowed for 'a) is alive, and nothing writes to it while the GIL is held
    // and no Python code runs, which is how the view is used.
    unsafe {
        if npyffi::PyArray_Check(py, obj.as_ptr()) == 0 {
            return None;
        }
        let a = obj.as_ptr().cast::<PyArrayObject>();
        if (*a).descr != f64_descr(py) {
            return None;
        }
        let ndim = usize::try_from((*a).nd).ok()?;
        if ndim > 3 {
            return None;
        }
        let mut shape = [0usize; 3];
        let mut strides = [0isize; 3];
        let mut count = 1usize;
        for d in 0..ndim {
            shape[d] = *(*a).dimensions.add(d) as usize;
            strides[d] = *(*a).strides.add(d);
            count = count.saturating_mul(shape[d]);
        }
        if count > FAST_ELEMENTS {
            return None;
        }
        Some(Strided {
            data: (*a).data.cast_const().cast(),
            ndim,
            shape,
            strides,
            _array: PhantomData,
        })
    }
}

/// A fixed-size matrix from the fast path, if `obj` takes it and has exactly R×C entries.
#[inline(always)]
fn fast_mat<const R: usize, const C: usize>(obj: &Bound<'_, PyAny>) -> Option<SMatrix<f64, R, C>> {
    let Some(v) = strided(obj) else {
        let (r, c, data) = float_rows(obj)?;
        return (r == R && c == C).then(|| SMatrix::<f64, R, C>::from_row_slice(&data));
    };
    if v.ndim != 2 || v.shape[0] != R || v.shape[1] != C {
        return None;
    }
    // SAFETY: 2-D, indices inside the checked shape.
    Some(SMatrix::<f64, R, C>::from_fn(|i, j| unsafe { v.at2(i, j) }))
}

/// Reads the items of a list or tuple into `buf` if each is a Python float (or a float
/// subclass such as `numpy.float64`) and they fit; their number, or None.
fn fill_floats<'py>(
    items: impl ExactSizeIterator<Item = Bound<'py, PyAny>>,
    buf: &mut [f64],
) -> Option<usize> {
    let len = items.len();
    if len > buf.len() {
        return None;
    }
    for (k, x) in items.enumerate() {
        buf[k] = x.downcast::<PyFloat>().ok()?.value();
    }
    Some(len)
}

/// The values of a flat list or tuple of Python floats, if `obj` is one with at most CAP
/// items: None for anything else, so that other items (ints, nested lists, ...) take the
/// general path.
#[inline]
fn float_items<const CAP: usize>(obj: &Bound<'_, PyAny>) -> Option<(usize, [f64; CAP])> {
    let mut buf = [0.0; CAP];
    let len = if let Ok(l) = obj.downcast::<PyList>() {
        fill_floats(l.iter(), &mut buf)?
    } else if let Ok(t) = obj.downcast::<PyTuple>() {
        fill_floats(t.iter(), &mut buf)?
    } else {
        return None;
    };
    Some((len, buf))
}

/// Up to this many entries, a list of floats is read on the fast path (every joint vector
/// of a real arm; longer lists take the general path).
const LIST_CAP: usize = 64;

/// The values of a nested list (or tuple) of rows of Python floats, row-major, with the
/// number of rows and columns: None unless every row is a list or tuple of floats of the
/// same length.
fn float_rows(obj: &Bound<'_, PyAny>) -> Option<(usize, usize, Vec<f64>)> {
    fn row<'py>(
        items: impl ExactSizeIterator<Item = Bound<'py, PyAny>>,
        data: &mut Vec<f64>,
    ) -> Option<usize> {
        let len = items.len();
        for x in items {
            data.push(x.downcast::<PyFloat>().ok()?.value());
        }
        Some(len)
    }
    fn rows<'py>(
        items: impl ExactSizeIterator<Item = Bound<'py, PyAny>>,
    ) -> Option<(usize, usize, Vec<f64>)> {
        let r = items.len();
        let mut cols = None;
        let mut data = Vec::new();
        for x in items {
            let c = if let Ok(l) = x.downcast::<PyList>() {
                row(l.iter(), &mut data)?
            } else if let Ok(t) = x.downcast::<PyTuple>() {
                row(t.iter(), &mut data)?
            } else {
                return None;
            };
            if *cols.get_or_insert(c) != c {
                return None;
            }
        }
        Some((r, cols?, data))
    }
    if let Ok(l) = obj.downcast::<PyList>() {
        rows(l.iter())
    } else if let Ok(t) = obj.downcast::<PyTuple>() {
        rows(t.iter())
    } else {
        None
    }
}

/// A vector of length R from the fast path: an array (1-D, or a 2-D row or column) or a
/// flat list or tuple of R floats.
#[inline(always)]
fn fast_fixed_vec<const R: usize>(obj: &Bound<'_, PyAny>) -> Option<SMatrix<f64, R, 1>> {
    if let Some(v) = strided(obj) {
        let (len, stride) = v.as_vector()?;
        if len != R {
            return None;
        }
        // SAFETY: k < len for this stride.
        return Some(SMatrix::<f64, R, 1>::from_fn(|k, _| unsafe {
            v.at_vec(k, stride)
        }));
    }
    let (len, buf) = float_items::<LIST_CAP>(obj)?;
    (len == R).then(|| SMatrix::<f64, R, 1>::from_fn(|k, _| buf[k]))
}

/// A vector of any length from the fast path (as `fast_fixed_vec`).
#[inline(always)]
fn fast_dvec(obj: &Bound<'_, PyAny>) -> Option<DVector<f64>> {
    if let Some(v) = strided(obj) {
        let (len, stride) = v.as_vector()?;
        // SAFETY: k < len for this stride.
        return Some(DVector::from_fn(len, |k, _| unsafe { v.at_vec(k, stride) }));
    }
    let (len, buf) = float_items::<LIST_CAP>(obj)?;
    Some(DVector::from_column_slice(&buf[..len]))
}

/// A matrix of any size from the fast path: a 2-D array.
#[inline(always)]
fn fast_dmat(obj: &Bound<'_, PyAny>) -> Option<DMatrix<f64>> {
    let Some(v) = strided(obj) else {
        let (r, c, data) = float_rows(obj)?;
        return Some(DMatrix::from_row_slice(r, c, &data));
    };
    if v.ndim != 2 {
        return None;
    }
    // SAFETY: 2-D, indices inside its shape.
    Some(DMatrix::from_fn(v.shape[0], v.shape[1], |i, j| unsafe {
        v.at2(i, j)
    }))
}

/// A list of D×D matrices from the fast path: a k×D×D array, or a non-empty list or tuple
/// of D×D arrays.
fn fast_mat_list<const D: usize>(obj: &Bound<'_, PyAny>) -> Option<Vec<SMatrix<f64, D, D>>> {
    if let Some(v) = strided(obj) {
        if v.ndim != 3 || v.shape[1] != D || v.shape[2] != D {
            return None;
        }
        return Some(
            (0..v.shape[0])
                // SAFETY: 3-D, indices inside its shape.
                .map(|k| SMatrix::<f64, D, D>::from_fn(|i, j| unsafe { v.at3(k, i, j) }))
                .collect(),
        );
    }
    if let Ok(l) = obj.downcast::<PyList>() {
        frames(l.iter())
    } else if let Ok(t) = obj.downcast::<PyTuple>() {
        frames(t.iter())
    } else {
        None
    }
}

/// The frames of a non-empty sequence if each item takes `fast_mat`.
fn frames<'py, const D: usize>(
    items: impl ExactSizeIterator<Item = Bound<'py, PyAny>>,
) -> Option<Vec<SMatrix<f64, D, D>>> {
    if items.len() == 0 {
        return None;
    }
    items.map(|x| fast_mat::<D, D>(&x)).collect()
}

/// The elements of a converted argument, read while the GIL is held and no Rust code
/// writes to any array (rust-numpy's borrow tracking, a measurable part of a small call's
/// cost, is not needed for that).
///
/// # Safety
///
/// The caller keeps `a` alive while the view is used and does not release the GIL.
unsafe fn view<'a>(a: &'a Bound<'_, PyArrayDyn<f64>>) -> ArrayViewD<'a, f64> {
    a.as_array()
}

fn shape_str(shape: &[usize]) -> String {
    match shape {
        [] => "a scalar".to_owned(),
        [n] => format!("shape ({n},)"),
        s => format!(
            "shape ({})",
            s.iter()
                .map(|d| d.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

/// A fixed-size matrix argument (`R` 3×3, `T` 4×4, …).
pub fn fixed_mat<const R: usize, const C: usize>(
    obj: &Bound<'_, PyAny>,
    function: &str,
    name: &str,
) -> PyResult<SMatrix<f64, R, C>> {
    if let Some(m) = fast_mat::<R, C>(obj) {
        return Ok(m);
    }
    let a = float_array(obj, function, name)?;
    // SAFETY: see `view`.
    let v = unsafe { view(&a) };
    if v.shape() != [R, C] {
        return Err(dimension_mismatch(format!(
            "{function}: {name} must be {R}x{C} (got {})",
            shape_str(v.shape())
        )));
    }
    let v = v.into_dimensionality::<Ix2>().expect("checked 2-D");
    Ok(SMatrix::<f64, R, C>::from_fn(|i, j| v[[i, j]]))
}

/// A 3×3 matrix argument.
pub fn mat3(obj: &Bound<'_, PyAny>, function: &str, name: &str) -> PyResult<Matrix3<f64>> {
    fixed_mat::<3, 3>(obj, function, name)
}

/// A 4×4 matrix argument.
pub fn mat4(obj: &Bound<'_, PyAny>, function: &str, name: &str) -> PyResult<Matrix4<f64>> {
    fixed_mat::<4, 4>(obj, function, name)
}

/// A vector argument of any length: a 1-D array (or a 2-D column or row).
pub fn dvec(obj: &Bound<'_, PyAny>, function: &str, name: &str) -> PyResult<DVector<f64>> {
    if let Some(v) = fast_dvec(obj) {
        return Ok(v);
    }
    let a = float_array(obj, function, name)?;
    // SAFETY: see `view`.
    let v = unsafe { view(&a) };
    if v.ndim() == 1 || (v.ndim() == 2 && (v.shape()[0] == 1 || v.shape()[1] == 1)) {
        let mut data = try_buffer(v.len(), function, name, v.shape())?;
        data.extend(v.iter().copied());
        return Ok(DVector::from_vec(data));
    }
    Err(dimension_mismatch(format!(
        "{function}: {name} must be a vector (got {})",
        shape_str(v.shape())
    )))
}

/// A vector argument of fixed length `R` (`omg` 3, `V` 6, `g` 3, `Ftip` 6, …).
pub fn fixed_vec<const R: usize>(
    obj: &Bound<'_, PyAny>,
    function: &str,
    name: &str,
) -> PyResult<SMatrix<f64, R, 1>> {
    if let Some(v) = fast_fixed_vec::<R>(obj) {
        return Ok(v);
    }
    let a = float_array(obj, function, name)?;
    // SAFETY: see `view`.
    let v = unsafe { view(&a) };
    let is_vec = v.ndim() == 1 || (v.ndim() == 2 && (v.shape()[0] == 1 || v.shape()[1] == 1));
    if !is_vec || v.len() != R {
        return Err(dimension_mismatch(format!(
            "{function}: {name} must be a {R}-vector (got {})",
            shape_str(v.shape())
        )));
    }
    Ok(SMatrix::<f64, R, 1>::from_iterator(v.iter().copied()))
}

/// A 3-vector argument.
pub fn vec3(obj: &Bound<'_, PyAny>, function: &str, name: &str) -> PyResult<Vector3<f64>> {
    fixed_vec::<3>(obj, function, name)
}

/// A 6-vector argument.
pub fn vec6(obj: &Bound<'_, PyAny>, function: &str, name: &str) -> PyResult<Vector6<f64>> {
    fixed_vec::<6>(obj, function, name)
}

/// A matrix argument of any size (`Slist`, `Blist`, …): 2-D.
pub fn dmat(obj: &Bound<'_, PyAny>, function: &str, name: &str) -> PyResult<DMatrix<f64>> {
    if let Some(m) = fast_dmat(obj) {
        return Ok(m);
    }
    let a = float_array(obj, function, name)?;
    // SAFETY: see `view`.
    let v = unsafe { view(&a) };
    if v.ndim() != 2 {
        return Err(dimension_mismatch(format!(
            "{function}: {name} must be a matrix (got {})",
            shape_str(v.shape())
        )));
    }
    let v = v.into_dimensionality::<Ix2>().expect("checked 2-D");
    copy_dmat(v, function, name)
}

/// A 2-D view as a new matrix, its storage reserved fallibly.
fn copy_dmat(
    v: numpy::ndarray::ArrayView2<'_, f64>,
    function: &str,
    name: &str,
) -> PyResult<DMatrix<f64>> {
    let (r, c) = v.dim();
    let count = elements(function, name, &[r, c])?;
    let mut data = try_buffer(count, function, name, &[r, c])?;
    // Column-major, as nalgebra stores it.
    data.extend(v.t().iter().copied());
    Ok(DMatrix::from_vec(r, c, data))
}

/// An N×`cols` matrix argument (`thetamat`, `Ftipmat`, …): 2-D, or an empty sequence for
/// N = 0 rows.
pub fn rows_mat(
    obj: &Bound<'_, PyAny>,
    function: &str,
    name: &str,
    cols: usize,
) -> PyResult<DMatrix<f64>> {
    if let Some(m) = fast_dmat(obj) {
        return Ok(m);
    }
    let a = float_array(obj, function, name)?;
    // SAFETY: see `view`.
    let v = unsafe { view(&a) };
    if v.ndim() == 1 && v.is_empty() {
        return Ok(DMatrix::zeros(0, cols));
    }
    if v.ndim() != 2 {
        return Err(dimension_mismatch(format!(
            "{function}: {name} must be an N x {cols} matrix (got {})",
            shape_str(v.shape())
        )));
    }
    let v = v.into_dimensionality::<Ix2>().expect("checked 2-D");
    copy_dmat(v, function, name)
}

/// A list of D×D matrices (`Mlist` 4×4, `Glist` 6×6): a k×D×D array, a sequence of D×D
/// arrays, or an empty sequence.
pub fn mat_list<const D: usize>(
    obj: &Bound<'_, PyAny>,
    function: &str,
    name: &str,
) -> PyResult<Vec<SMatrix<f64, D, D>>> {
    if let Some(l) = fast_mat_list::<D>(obj) {
        return Ok(l);
    }
    let a = float_array(obj, function, name)?;
    // SAFETY: see `view`.
    let v = unsafe { view(&a) };
    if v.is_empty() && v.ndim() == 1 {
        return Ok(Vec::new());
    }
    if v.ndim() != 3 || v.shape()[1] != D || v.shape()[2] != D {
        return Err(dimension_mismatch(format!(
            "{function}: {name} must be a list of {D}x{D} matrices (got {})",
            shape_str(v.shape())
        )));
    }
    let mut frames = try_buffer(v.shape()[0], function, name, v.shape())?;
    frames.extend((0..v.shape()[0]).map(|k| SMatrix::<f64, D, D>::from_fn(|i, j| v[[k, i, j]])));
    Ok(frames)
}

/// `Mlist`: a list of 4×4 frames.
pub fn mlist(obj: &Bound<'_, PyAny>, function: &str, name: &str) -> PyResult<Vec<Matrix4<f64>>> {
    mat_list::<4>(obj, function, name)
}

/// `Glist`: a list of 6×6 spatial inertias.
pub fn glist(obj: &Bound<'_, PyAny>, function: &str, name: &str) -> PyResult<Vec<Matrix6<f64>>> {
    mat_list::<6>(obj, function, name)
}

/// A real scalar argument (`eomg`, `Tf`, `dt`, `Kp`, …): a Python or NumPy number, or a
/// one-element array. `None`, strings and other objects raise `TypeError`.
pub fn scalar(obj: &Bound<'_, PyAny>, function: &str, name: &str) -> PyResult<f64> {
    if let Ok(f) = obj.downcast::<PyFloat>() {
        return Ok(f.value());
    }
    if obj.is_none() || obj.is_instance_of::<PyString>() {
        return Err(PyTypeError::new_err(format!(
            "{function}: {name} must be a real number (got {})",
            obj.get_type().name()?
        )));
    }
    if obj.is_instance_of::<PyInt>() {
        // Exact for every integer a double can hold; larger ones round, as float() does.
        return match obj.extract::<f64>() {
            Ok(x) => Ok(x),
            Err(_) => Err(invalid_argument(format!(
                "{function}: {name} = {obj} does not fit a double"
            ))),
        };
    }
    let a = float_array(obj, function, name)?;
    // SAFETY: see `view`.
    let v = unsafe { view(&a) };
    if v.len() != 1 {
        return Err(dimension_mismatch(format!(
            "{function}: {name} must be a number (got {})",
            shape_str(v.shape())
        )));
    }
    Ok(*v.iter().next().expect("one element"))
}

/// A non-negative integer argument (`N`, `method`, `intRes`). A Python or NumPy integer, or
/// a float with an integral value (the reference applies `int()` to `N`). A negative,
/// fractional or huge value is outside every function's domain: `InvalidArgument`, with
/// the value the caller passed.
pub fn count(obj: &Bound<'_, PyAny>, function: &str, name: &str) -> PyResult<u64> {
    if obj.is_instance_of::<PyBool>() || obj.is_none() || obj.is_instance_of::<PyString>() {
        return Err(PyTypeError::new_err(format!(
            "{function}: {name} must be an integer (got {})",
            obj.get_type().name()?
        )));
    }
    let outside = |shown: String| {
        invalid_argument(format!(
            "{function}: {name} = {shown} is not a non-negative integer"
        ))
    };
    match obj.extract::<i128>() {
        Ok(i) if (0..=u64::MAX as i128).contains(&i) => return Ok(i as u64),
        Ok(i) => return Err(outside(i.to_string())),
        Err(e) if e.is_instance_of::<PyOverflowError>(obj.py()) => {
            return Err(outside(obj.str()?.to_string()))
        }
        Err(_) => {}
    }
    let x = scalar(obj, function, name)?;
    if x.is_finite() && x >= 0.0 && x.fract() == 0.0 && x < u64::MAX as f64 {
        Ok(x as u64)
    } else {
        Err(outside(crate::errors::fmt_g(x)))
    }
}

/// A matrix as a new C-ordered 2-D array (one allocation, every entry written).
pub fn out_mat<'py, R, C, S>(
    py: Python<'py>,
    m: &nalgebra::Matrix<f64, R, C, S>,
) -> Bound<'py, PyArray2<f64>>
where
    R: nalgebra::Dim,
    C: nalgebra::Dim,
    S: nalgebra::RawStorage<f64, R, C>,
{
    let (r, c) = m.shape();
    // SAFETY: the new array is C-contiguous and owned here; every entry is written below
    // before it is returned.
    let a = unsafe { PyArray2::<f64>::new(py, [r, c], false) };
    let d = a.data();
    for i in 0..r {
        for j in 0..c {
            // SAFETY: a new C-ordered r×c array: entry (i, j) at i·c + j, inside it.
            unsafe { d.add(i * c + j).write(m[(i, j)]) };
        }
    }
    a
}

/// A vector as a new 1-D array (one allocation, every entry written).
pub fn out_vec<'py, R, S>(
    py: Python<'py>,
    v: &nalgebra::Matrix<f64, R, nalgebra::U1, S>,
) -> Bound<'py, PyArray1<f64>>
where
    R: nalgebra::Dim,
    S: nalgebra::RawStorage<f64, R, nalgebra::U1>,
{
    let n = v.nrows();
    // SAFETY: as in out_mat.
    let a = unsafe { PyArray1::<f64>::new(py, [n], false) };
    let d = a.data();
    for (k, x) in v.iter().enumerate() {
        // SAFETY: a new contiguous array of n entries; k < n.
        unsafe { d.add(k).write(*x) };
    }
    a
}
