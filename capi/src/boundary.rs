//! The status codes, the per-thread last-error message and the panic boundary that every
//! exported function runs in.

use std::cell::RefCell;
use std::ffi::{c_char, c_int};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// The result of every `mr_*` function. The numbers are stable (part of the ABI).
///
/// The first three failures are the error categories shared by every surface of the project
/// (Rust `Error`, C++ exceptions, fixtures); the last three exist only at the C boundary.
#[allow(non_camel_case_types)]
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum mr_status {
    /// Success: every output has been written.
    MR_STATUS_OK = 0,
    /// Shapes disagree (an `Slist` without 6 rows, a `thetalist` whose length is not the
    /// number of joints, an `Mlist` without n+1 frames, …). Category `dimension_mismatch`.
    MR_STATUS_DIMENSION_MISMATCH = 1,
    /// A value outside its domain (`Tf <= 0`, `N < 2`, `method` not 3 or 5, `dt <= 0`,
    /// `intRes` not in `1..=1000000`, `eomg < 0`, a NaN in a domain argument, a size whose
    /// byte count overflows, an input too large to allocate, two outputs that overlap).
    /// Category `invalid_argument`.
    MR_STATUS_INVALID_ARGUMENT = 2,
    /// A matrix that must be inverted is singular (the mass matrix in `mr_forward_dynamics`
    /// and the functions that call it). Category `singular`.
    MR_STATUS_SINGULAR = 3,
    /// A pointer that refers to at least one double (or to a `bool`/`double` result) is
    /// `NULL`.
    MR_STATUS_NULL_POINTER = 4,
    /// An output buffer's capacity (in doubles) is smaller than the result.
    MR_STATUS_BUFFER_TOO_SMALL = 5,
    /// A Rust panic was caught at the boundary (a bug); nothing was written.
    MR_STATUS_PANIC = 6,
}

/// Why a call failed, before it becomes an [`mr_status`] and a message.
#[derive(Debug)]
pub(crate) enum Fail {
    /// A pointer that must not be null is null.
    Null {
        /// Argument name (the reference's parameter name).
        arg: &'static str,
        /// Number of doubles (or 1 for a scalar result) the pointer refers to.
        len: usize,
    },
    /// An output buffer is too small.
    TooSmall {
        /// Argument name.
        arg: &'static str,
        /// Doubles the result needs.
        needed: usize,
        /// Doubles the caller provided.
        cap: usize,
    },
    /// A size whose element or byte count overflows.
    Overflow {
        /// Argument name.
        arg: &'static str,
    },
    /// A copy of an input (or a result) of `len` doubles could not be allocated.
    TooLarge {
        /// Argument name.
        arg: &'static str,
        /// Doubles requested.
        len: usize,
    },
    /// Two outputs of one call overlap.
    Overlap {
        /// The first output's argument name.
        first: &'static str,
        /// The second output's argument name.
        second: &'static str,
    },
    /// An error reported by the Rust crate.
    Core(modern_robotics::Error),
}

impl From<modern_robotics::Error> for Fail {
    fn from(e: modern_robotics::Error) -> Self {
        Fail::Core(e)
    }
}

impl Fail {
    /// The status code and the full message (`"<Function>: <what is wrong>"`).
    fn describe(&self, function: &'static str) -> (mr_status, String) {
        match self {
            Fail::Null { arg, len } => (
                mr_status::MR_STATUS_NULL_POINTER,
                format!(
                    "{function}: {arg} is NULL but refers to {len} {}",
                    if *len == 1 { "value" } else { "values" }
                ),
            ),
            Fail::TooSmall { arg, needed, cap } => (
                mr_status::MR_STATUS_BUFFER_TOO_SMALL,
                format!(
                    "{function}: {arg} needs room for {needed} doubles but its capacity is {cap}"
                ),
            ),
            Fail::Overflow { arg } => (
                mr_status::MR_STATUS_INVALID_ARGUMENT,
                format!("{function}: the size of {arg} overflows"),
            ),
            Fail::TooLarge { arg, len } => (
                mr_status::MR_STATUS_INVALID_ARGUMENT,
                format!("{function}: {arg} ({len} doubles) is too large to allocate"),
            ),
            Fail::Overlap { first, second } => (
                mr_status::MR_STATUS_INVALID_ARGUMENT,
                format!(
                    "{function}: the outputs {first} and {second} overlap (each output needs a \
                     buffer of its own)"
                ),
            ),
            Fail::Core(e) => {
                let status = match e {
                    modern_robotics::Error::DimensionMismatch { .. } => {
                        mr_status::MR_STATUS_DIMENSION_MISMATCH
                    }
                    modern_robotics::Error::InvalidArgument { .. } => {
                        mr_status::MR_STATUS_INVALID_ARGUMENT
                    }
                    modern_robotics::Error::Singular { .. } => mr_status::MR_STATUS_SINGULAR,
                    // `Error` is non-exhaustive: a category added later is still an error
                    // of the caller's input, never success.
                    _ => mr_status::MR_STATUS_INVALID_ARGUMENT,
                };
                (status, e.to_string())
            }
        }
    }
}

thread_local! {
    /// The message of the last call on this thread, NUL-terminated (just `"\0"` after a
    /// success).
    static LAST_ERROR: RefCell<Vec<u8>> = RefCell::new(vec![0]);
}

/// Stores `msg` (without interior NULs) as this thread's last message.
fn set_last_error(msg: &str) {
    // `try_with` fails only while the thread is being torn down; the message is then lost,
    // which is harmless (there is no later call on this thread to read it).
    let _ = LAST_ERROR.try_with(|cell| {
        if let Ok(mut buf) = cell.try_borrow_mut() {
            buf.clear();
            buf.extend(msg.bytes().map(|b| if b == 0 { b'?' } else { b }));
            buf.push(0);
        }
    });
}

/// Runs `body`, the body of the exported function `function` (textbook name), inside the
/// panic boundary, records the message and returns the status.
pub(crate) fn call<F: FnOnce() -> Result<(), Fail>>(function: &'static str, body: F) -> mr_status {
    // AssertUnwindSafe: after a panic nothing the body touched is observed again (outputs
    // are written only at the very end of a successful body, inputs are read-only).
    match catch_unwind(AssertUnwindSafe(body)) {
        Ok(Ok(())) => {
            set_last_error("");
            mr_status::MR_STATUS_OK
        }
        Ok(Err(fail)) => {
            let (status, msg) = fail.describe(function);
            set_last_error(&msg);
            status
        }
        Err(payload) => {
            let what = payload
                .downcast_ref::<&str>()
                .map(|s| (*s).to_owned())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown payload".to_owned());
            set_last_error(&format!(
                "{function}: panic caught at the C boundary: {what}"
            ));
            mr_status::MR_STATUS_PANIC
        }
    }
}

/// A static, NUL-terminated description of a status (`"MR_STATUS_OK: success"`, …). Total:
/// never fails and never touches the last-error message.
///
/// `status` is taken as an `int` so that any value is safe to pass: a value that is not one
/// of the `mr_status` enumerators (7, -1, `INT_MAX`, …) gives the fixed string
/// `"unknown status"`. A C or C++ caller passes its `mr_status` as it is (an enum converts
/// to `int`). The returned pointer is valid for the lifetime of the program; do not free it.
#[no_mangle]
pub extern "C" fn mr_status_str(status: c_int) -> *const c_char {
    const OK: c_int = mr_status::MR_STATUS_OK as c_int;
    const DIMENSION_MISMATCH: c_int = mr_status::MR_STATUS_DIMENSION_MISMATCH as c_int;
    const INVALID_ARGUMENT: c_int = mr_status::MR_STATUS_INVALID_ARGUMENT as c_int;
    const SINGULAR: c_int = mr_status::MR_STATUS_SINGULAR as c_int;
    const NULL_POINTER: c_int = mr_status::MR_STATUS_NULL_POINTER as c_int;
    const BUFFER_TOO_SMALL: c_int = mr_status::MR_STATUS_BUFFER_TOO_SMALL as c_int;
    const PANIC: c_int = mr_status::MR_STATUS_PANIC as c_int;
    let s: &'static [u8] = match status {
        OK => b"MR_STATUS_OK: success\0",
        DIMENSION_MISMATCH => {
            b"MR_STATUS_DIMENSION_MISMATCH: the shapes of the arguments disagree\0"
        }
        INVALID_ARGUMENT => b"MR_STATUS_INVALID_ARGUMENT: an argument is outside its domain\0",
        SINGULAR => b"MR_STATUS_SINGULAR: a matrix that must be inverted is singular\0",
        NULL_POINTER => b"MR_STATUS_NULL_POINTER: a required pointer is NULL\0",
        BUFFER_TOO_SMALL => b"MR_STATUS_BUFFER_TOO_SMALL: an output buffer is too small\0",
        PANIC => b"MR_STATUS_PANIC: an internal error (Rust panic) was caught at the C boundary\0",
        _ => b"unknown status\0",
    };
    s.as_ptr().cast()
}

/// The message of the most recent `mr_*` call on the calling thread, NUL-terminated:
/// `"<Function>: <what is wrong>"` naming the function (textbook spelling) and the argument,
/// or `""` if that call succeeded (or no call was made yet).
///
/// The pointer is owned by the library and stays valid until the next `mr_*` call on the
/// same thread other than `mr_last_error`, `mr_last_error_message` and `mr_status_str`
/// (those three never change the message). Copy it if you need it longer; never free it.
/// Each thread has its own message.
#[no_mangle]
pub extern "C" fn mr_last_error() -> *const c_char {
    static EMPTY: [u8; 1] = [0];
    LAST_ERROR
        .try_with(|cell| match cell.try_borrow() {
            Ok(buf) => buf.as_ptr().cast(),
            Err(_) => EMPTY.as_ptr().cast(),
        })
        .unwrap_or(EMPTY.as_ptr().cast())
}

/// Copies the calling thread's last message (see `mr_last_error`) into `buf`, truncated to
/// `cap - 1` bytes and always NUL-terminated when `cap > 0`, and returns the message's full
/// length in bytes (without the NUL), like `snprintf`. `buf` may be `NULL` when `cap` is 0:
/// `mr_last_error_message(NULL, 0) + 1` is the buffer size needed.
///
/// # Safety
///
/// `buf` must be `NULL` with `cap == 0`, or point to at least `cap` writable bytes.
#[no_mangle]
pub unsafe extern "C" fn mr_last_error_message(buf: *mut c_char, cap: usize) -> usize {
    LAST_ERROR
        .try_with(|cell| {
            let Ok(msg) = cell.try_borrow() else {
                return 0;
            };
            let len = msg.len() - 1; // without the NUL
            if cap > 0 && !buf.is_null() {
                let n = len.min(cap - 1);
                // SAFETY: the caller guarantees `buf` has `cap` writable bytes and
                // `n + 1 <= cap`; `msg` has `len + 1 >= n` readable bytes; the library's
                // buffer and the caller's cannot overlap (the caller does not own ours).
                unsafe {
                    std::ptr::copy_nonoverlapping(msg.as_ptr().cast::<c_char>(), buf, n);
                    *buf.add(n) = 0;
                }
            }
            len
        })
        .unwrap_or(0)
}

#[cfg(test)]
mod tests {
    //! The boundary itself: no input of the 47 functions is known to make the Rust crate
    //! panic, so the panic path is exercised here directly.
    use super::*;
    use std::ffi::CStr;

    fn last() -> String {
        // SAFETY: `mr_last_error` returns a NUL-terminated string valid until the next call.
        unsafe { CStr::from_ptr(mr_last_error()) }
            .to_str()
            .unwrap()
            .to_owned()
    }

    #[test]
    fn a_panic_becomes_mr_status_panic_with_its_message() {
        let s = call("TestFn", || -> Result<(), Fail> { panic!("boom") });
        assert_eq!(s, mr_status::MR_STATUS_PANIC);
        assert_eq!(last(), "TestFn: panic caught at the C boundary: boom");
        let s = call("TestFn", || -> Result<(), Fail> {
            panic!("{} {}", "formatted", 42)
        });
        assert_eq!(s, mr_status::MR_STATUS_PANIC);
        assert_eq!(
            last(),
            "TestFn: panic caught at the C boundary: formatted 42"
        );
        // The thread keeps working; a success clears the message.
        assert_eq!(call("TestFn", || Ok(())), mr_status::MR_STATUS_OK);
        assert_eq!(last(), "");
    }

    #[test]
    fn failures_map_to_their_status_and_message() {
        use modern_robotics::Error;
        let cases: [(Fail, mr_status, &str); 6] = [
            (
                Fail::Core(Error::dimension("F", "x has 2 entries")),
                mr_status::MR_STATUS_DIMENSION_MISMATCH,
                "F: x has 2 entries",
            ),
            (
                Fail::Core(Error::invalid("F", "dt must be > 0")),
                mr_status::MR_STATUS_INVALID_ARGUMENT,
                "F: dt must be > 0",
            ),
            (
                Fail::Core(Error::singular("F", "mass matrix")),
                mr_status::MR_STATUS_SINGULAR,
                "F: mass matrix",
            ),
            (
                Fail::Null {
                    arg: "Slist",
                    len: 18,
                },
                mr_status::MR_STATUS_NULL_POINTER,
                "F: Slist is NULL but refers to 18 values",
            ),
            (
                Fail::TooSmall {
                    arg: "out",
                    needed: 9,
                    cap: 3,
                },
                mr_status::MR_STATUS_BUFFER_TOO_SMALL,
                "F: out needs room for 9 doubles but its capacity is 3",
            ),
            (
                Fail::Overflow { arg: "Slist" },
                mr_status::MR_STATUS_INVALID_ARGUMENT,
                "F: the size of Slist overflows",
            ),
        ];
        for (fail, status, msg) in cases {
            assert_eq!(call("F", move || Err(fail)), status);
            assert_eq!(last(), msg);
        }
    }

    #[test]
    fn interior_nul_bytes_are_replaced() {
        let s = call("F", || {
            Err(Fail::Core(modern_robotics::Error::invalid("F", "a\0b")))
        });
        assert_eq!(s, mr_status::MR_STATUS_INVALID_ARGUMENT);
        assert_eq!(last(), "F: a?b");
    }

    #[test]
    fn message_copy_is_truncated_and_terminated() {
        call("F", || Err(Fail::Overflow { arg: "x" }));
        let full = "F: the size of x overflows";
        // SAFETY: NULL with capacity 0 is allowed.
        let needed = unsafe { mr_last_error_message(std::ptr::null_mut(), 0) };
        assert_eq!(needed, full.len());
        let mut buf = [0x7f as c_char; 8];
        // SAFETY: `buf` has 8 writable bytes.
        let n = unsafe { mr_last_error_message(buf.as_mut_ptr(), buf.len()) };
        assert_eq!(n, full.len());
        // SAFETY: the function NUL-terminated `buf`.
        let copied = unsafe { CStr::from_ptr(buf.as_ptr()) }.to_str().unwrap();
        assert_eq!(copied, &full[..7]);
    }

    #[test]
    fn every_status_has_a_description_starting_with_its_name() {
        use mr_status::*;
        for (s, name) in [
            (MR_STATUS_OK, "MR_STATUS_OK:"),
            (
                MR_STATUS_DIMENSION_MISMATCH,
                "MR_STATUS_DIMENSION_MISMATCH:",
            ),
            (MR_STATUS_INVALID_ARGUMENT, "MR_STATUS_INVALID_ARGUMENT:"),
            (MR_STATUS_SINGULAR, "MR_STATUS_SINGULAR:"),
            (MR_STATUS_NULL_POINTER, "MR_STATUS_NULL_POINTER:"),
            (MR_STATUS_BUFFER_TOO_SMALL, "MR_STATUS_BUFFER_TOO_SMALL:"),
            (MR_STATUS_PANIC, "MR_STATUS_PANIC:"),
        ] {
            // SAFETY: static NUL-terminated strings.
            let text = unsafe { CStr::from_ptr(mr_status_str(s as c_int)) }
                .to_str()
                .unwrap();
            assert!(text.starts_with(name), "{text}");
            assert_eq!(s as i32, name_to_number(name));
        }
    }

    #[test]
    fn an_out_of_range_status_is_unknown() {
        for s in [7, 8, 9, 100, -1, c_int::MIN, c_int::MAX] {
            // SAFETY: static NUL-terminated string.
            let text = unsafe { CStr::from_ptr(mr_status_str(s)) }
                .to_str()
                .unwrap();
            assert_eq!(text, "unknown status");
        }
    }

    fn name_to_number(name: &str) -> i32 {
        [
            "MR_STATUS_OK:",
            "MR_STATUS_DIMENSION_MISMATCH:",
            "MR_STATUS_INVALID_ARGUMENT:",
            "MR_STATUS_SINGULAR:",
            "MR_STATUS_NULL_POINTER:",
            "MR_STATUS_BUFFER_TOO_SMALL:",
            "MR_STATUS_PANIC:",
        ]
        .iter()
        .position(|n| *n == name)
        .unwrap() as i32
    }
}
