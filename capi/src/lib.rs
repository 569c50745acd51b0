//! C ABI over the [`modern_robotics`] crate (Lynch & Park, *Modern Robotics*, 2017).
//!
//! Every function of the reference library `modern_robotics` 1.1.1 is exported as an
//! `extern "C"` function named `mr_<snake_case_name>` (`FKinSpace` → [`mr_fkin_space`]).
//! The C header `capi/include/modern_robotics.h` is generated from this crate by cbindgen;
//! `capi/README.md` documents the calling convention in full. In short:
//!
//! * Every function returns an [`mr_status`]; [`MR_STATUS_OK`](mr_status::MR_STATUS_OK) is 0.
//!   After a failure, [`mr_last_error`] / [`mr_last_error_message`] give a per-thread message
//!   naming the function and the argument (`"FKinSpace: thetalist has 2 entries but Slist
//!   has 3 columns"`).
//! * Matrices are column-major `const double *` buffers. Fixed-size objects are pointers to
//!   3, 6, 9 (3×3), 16 (4×4) or 36 (6×6) doubles. Objects sized at run time come with their
//!   sizes (`rows`, `cols`, `len`; `Mlist` as `mlist_len` 4×4 frames, `Glist` as
//!   `glist_len` 6×6 matrices, contiguous).
//! * Inputs come before outputs; outputs sized at run time come with their capacity in
//!   doubles ([`MR_STATUS_BUFFER_TOO_SMALL`](mr_status::MR_STATUS_BUFFER_TOO_SMALL) if it is
//!   too small). Outputs are written only when the call succeeds. Outputs may alias inputs
//!   (every input is read before any output is written); two outputs of one call must not
//!   overlap ([`MR_STATUS_INVALID_ARGUMENT`](mr_status::MR_STATUS_INVALID_ARGUMENT)).
//! * Sizes before work: every stated length, shape and capacity is compared before any
//!   input is read, any memory allocated or anything computed; a size too large to
//!   allocate is [`MR_STATUS_INVALID_ARGUMENT`](mr_status::MR_STATUS_INVALID_ARGUMENT).
//! * A pointer may be `NULL` only if the number of doubles it refers to is 0.
//! * Every body runs inside a panic boundary: a panic becomes
//!   [`MR_STATUS_PANIC`](mr_status::MR_STATUS_PANIC), never an unwind into C.
#![deny(missing_docs)]
#![deny(unsafe_op_in_unsafe_fn)]
#![warn(clippy::undocumented_unsafe_blocks)]

#[cfg(panic = "abort")]
compile_error!(
    "modern_robotics_capi must be built with panic = \"unwind\": its panic boundary \
     (std::panic::catch_unwind) turns panics into MR_STATUS_PANIC"
);

mod boundary;
mod buffers;
mod checks;
mod handles;

pub mod analytic_ik;
pub mod control;
pub mod dynamics;
pub mod forward_kinematics;
pub mod ik;
pub mod inverse_kinematics;
pub mod model;
pub mod rigid_body;
pub mod robot;
pub mod trajectory;
pub mod velocity_kinematics;

pub use analytic_ik::*;
pub use boundary::{mr_last_error, mr_last_error_message, mr_status, mr_status_str};
pub use control::*;
pub use dynamics::*;
pub use forward_kinematics::*;
pub use ik::*;
pub use inverse_kinematics::*;
pub use model::*;
pub use rigid_body::*;
pub use robot::*;
pub use trajectory::*;
pub use velocity_kinematics::*;
