//! Robots from URDF through the C ABI (docs/SPEC.md §8): `mr_robot_from_urdf` /
//! `mr_robot_from_urdf_file` import the chain from a base link to a tip link into an opaque
//! `mr_robot`; getters copy its parts (M, Slist, Blist, Mlist, Glist, g, limits, joint types,
//! names) into caller buffers; `mr_robot_model` prepares an `mr_model` for it;
//! `mr_robot_free` releases it.
//!
//! Strings are NUL-terminated UTF-8. A getter of a string takes `(buf, cap, len_out)`: with
//! `buf == NULL` and `cap == 0` it only stores the string's length (without the NUL) in
//! `len_out`; otherwise `cap` must be at least that length + 1
//! (`MR_STATUS_BUFFER_TOO_SMALL`, nothing written). An `mr_robot` is immutable: it may be
//! shared by threads.

use std::ffi::{c_char, c_int, CStr};
use std::sync::OnceLock;

use modern_robotics::{Error, InertiaCheck, JointType, Robot, UrdfOptions};

use crate::boundary::{call, mr_status, Fail};
use crate::buffers::{Out, Scalar};

/// An imported robot (see the module docs). Created by [`mr_robot_from_urdf`] or
/// [`mr_robot_from_urdf_file`], released by [`mr_robot_free`].
#[allow(non_camel_case_types)]
pub struct mr_robot {
    robot: Robot,
    /// Mlist and Glist, each matrix column-major, one after the other.
    mlist: Vec<f64>,
    glist: Vec<f64>,
    /// `Robot::to_json`, made on the first `mr_robot_to_json`.
    json: OnceLock<String>,
}

/// The type of a joint of an `mr_robot` (the numbers are stable).
#[allow(non_camel_case_types)]
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum mr_joint_type {
    /// A revolute joint with position limits (URDF `revolute`).
    MR_JOINT_REVOLUTE = 0,
    /// A revolute joint without position limits (URDF `continuous`).
    MR_JOINT_CONTINUOUS = 1,
    /// A prismatic joint (URDF `prismatic`).
    MR_JOINT_PRISMATIC = 2,
}

impl mr_robot {
    /// The crate's robot (for the other modules of the C ABI).
    pub(crate) fn robot(&self) -> &Robot {
        &self.robot
    }
}

const IMPORT: &str = "RobotFromURDF";

/// `inertia` of [`mr_urdf_options`]: a non-physical inertia (not positive semi-definite,
/// or breaking the triangle inequality) on a link that carries dynamics is
/// `MR_STATUS_INVALID_ARGUMENT` naming the link (the default; docs/SPEC.md §8 rule 5).
pub const MR_INERTIA_STRICT: c_int = 0;
/// `inertia` of [`mr_urdf_options`]: inertias are loaded as written, as Pinocchio does
/// (a negative mass is still an error; `mr_forward_dynamics` may then be singular).
pub const MR_INERTIA_AS_IS: c_int = 1;

/// The options of `mr_robot_from_urdf_opts` / `mr_robot_from_urdf_file_opts` besides the
/// document. Fill with [`mr_urdf_options_default`], then change fields; `struct_size` must
/// stay `sizeof(mr_urdf_options)` (it lets later versions add fields).
#[repr(C)]
#[derive(Debug, Clone, Copy)]
#[allow(non_camel_case_types)]
pub struct mr_urdf_options {
    /// `sizeof(mr_urdf_options)`, set by `mr_urdf_options_default`.
    pub struct_size: usize,
    /// The base link, NUL-terminated UTF-8; NULL (the default): the root link.
    pub base: *const c_char,
    /// The tip link, NUL-terminated UTF-8; NULL (the default): the single leaf below the base.
    pub tip: *const c_char,
    /// `MR_INERTIA_STRICT` (default) or `MR_INERTIA_AS_IS`; any other value is
    /// `MR_STATUS_INVALID_ARGUMENT`.
    pub inertia: c_int,
    /// The number of side-branch joints held at a value other than 0 (default 0): the
    /// entries of `lock_names` and `lock_values` (docs/SPEC.md §8 rule 4).
    pub lock_len: usize,
    /// `lock_len` joint names, NUL-terminated UTF-8 (NULL when `lock_len` is 0).
    pub lock_names: *const *const c_char,
    /// `lock_len` values (rad or m), `lock_values[k]` for joint `lock_names[k]` (NULL when
    /// `lock_len` is 0). A name that is no joint, a joint on the chain, a non-finite value,
    /// a value outside a revolute or prismatic joint's limits, or a value other than 0 for
    /// a fixed joint is `MR_STATUS_INVALID_ARGUMENT` from the import; a name given twice
    /// takes its last value.
    pub lock_values: *const f64,
}

/// `sizeof(mr_urdf_options)` before the lock fields were added: a caller built against
/// that header (`struct_size` = this) is still accepted, with no locked joints.
const URDF_OPTIONS_V1_SIZE: usize = std::mem::offset_of!(mr_urdf_options, lock_len);

/// The crate's options from a caller's `mr_urdf_options` (NULL: the defaults).
///
/// # Safety
///
/// `options` must be NULL or point to a readable `mr_urdf_options` whose `base` and `tip`
/// are NULL or NUL-terminated strings.
unsafe fn urdf_options(options: *const mr_urdf_options) -> Result<UrdfOptions, Fail> {
    let mut opts = UrdfOptions::new();
    if options.is_null() {
        return Ok(opts);
    }
    let bad = |m: String| Fail::Core(Error::invalid(IMPORT, m));
    // The size first, alone: a caller's older, smaller struct is never read past its end.
    // SAFETY: non-null and readable for at least its first field (caller's contract).
    let size = unsafe { std::ptr::addr_of!((*options).struct_size).read_unaligned() };
    if size != std::mem::size_of::<mr_urdf_options>() && size != URDF_OPTIONS_V1_SIZE {
        return Err(bad(format!(
            "options.struct_size = {size} but sizeof(mr_urdf_options) = {} (fill it with mr_urdf_options_default)",
            std::mem::size_of::<mr_urdf_options>()
        )));
    }
    let o = if size == URDF_OPTIONS_V1_SIZE {
        // SAFETY: the caller's struct holds the fields before `lock_len` (its size says
        // so); the lock fields keep their defaults.
        unsafe {
            mr_urdf_options {
                struct_size: size,
                base: std::ptr::addr_of!((*options).base).read_unaligned(),
                tip: std::ptr::addr_of!((*options).tip).read_unaligned(),
                inertia: std::ptr::addr_of!((*options).inertia).read_unaligned(),
                lock_len: 0,
                lock_names: std::ptr::null(),
                lock_values: std::ptr::null(),
            }
        }
    } else {
        // SAFETY: a whole mr_urdf_options (its size checked above; caller's contract).
        unsafe { options.read_unaligned() }
    };
    opts = opts.inertia(match o.inertia {
        MR_INERTIA_STRICT => InertiaCheck::Strict,
        MR_INERTIA_AS_IS => InertiaCheck::AsIs,
        k => {
            return Err(bad(format!(
                "options.inertia = {k} is not MR_INERTIA_STRICT (0) or MR_INERTIA_AS_IS (1)"
            )))
        }
    });
    // SAFETY: NULL or NUL-terminated strings (caller's contract).
    let (base, tip) = unsafe { (string(o.base, "base", true)?, string(o.tip, "tip", true)?) };
    if let Some(b) = base {
        opts = opts.base(b);
    }
    if let Some(t) = tip {
        opts = opts.tip(t);
    }
    if o.lock_len > 0 {
        if o.lock_names.is_null() {
            return Err(Fail::Null {
                arg: "options.lock_names",
                len: o.lock_len,
            });
        }
        if o.lock_values.is_null() {
            return Err(Fail::Null {
                arg: "options.lock_values",
                len: o.lock_len,
            });
        }
        for k in 0..o.lock_len {
            // SAFETY: `lock_len` readable names and values (caller's contract).
            let (name, value) = unsafe { (*o.lock_names.add(k), *o.lock_values.add(k)) };
            // SAFETY: NULL or a NUL-terminated string (caller's contract).
            let name = unsafe { string(name, "options.lock_names[k]", false)? }.unwrap_or_default();
            opts = opts.lock(name, value);
        }
    }
    Ok(opts)
}

/// Fills `options_out` with the defaults: base and tip NULL (the root link, the single leaf
/// below it), `MR_INERTIA_STRICT`, no locked joints (`lock_len` 0, `lock_names` and
/// `lock_values` NULL: every side-branch joint held at 0).
///
/// Returns `MR_STATUS_OK` or `MR_STATUS_NULL_POINTER`.
///
/// # Safety
///
/// `options_out` must be NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn mr_urdf_options_default(options_out: *mut mr_urdf_options) -> mr_status {
    call(IMPORT, || {
        let out = Scalar::new(options_out, "options_out")?;
        // SAFETY: non-null and writable (caller's contract).
        unsafe {
            out.write(mr_urdf_options {
                struct_size: std::mem::size_of::<mr_urdf_options>(),
                base: std::ptr::null(),
                tip: std::ptr::null(),
                inertia: MR_INERTIA_STRICT,
                lock_len: 0,
                lock_names: std::ptr::null(),
                lock_values: std::ptr::null(),
            })
        };
        Ok(())
    })
}

/// Imports a chain of the URDF document `urdf` with the given options (docs/SPEC.md §8).
///
/// - `urdf`: the document, NUL-terminated UTF-8 text.
/// - `options`: from `mr_urdf_options_default`, then changed (NULL: the defaults).
/// - `robot_out`: receives the new robot (release it with `mr_robot_free`).
///
/// Returns what `mr_robot_from_urdf` returns; `MR_STATUS_INVALID_ARGUMENT` also for a
/// `struct_size` that is not `sizeof(mr_urdf_options)` or an `inertia` that is neither
/// `MR_INERTIA_STRICT` nor `MR_INERTIA_AS_IS`. Nothing is written on failure.
///
/// # Safety
///
/// `urdf` must be a NUL-terminated string; `options` NULL or a readable `mr_urdf_options`
/// (its `base`, `tip` NULL or NUL-terminated strings); `robot_out` writable.
#[no_mangle]
pub unsafe extern "C" fn mr_robot_from_urdf_opts(
    urdf: *const c_char,
    options: *const mr_urdf_options,
    robot_out: *mut *mut mr_robot,
) -> mr_status {
    call(IMPORT, || {
        let out = Scalar::new(robot_out, "robot_out")?;
        // SAFETY: NUL-terminated strings, a readable options struct or NULL (caller's contract).
        let (text, opts) = unsafe {
            (
                string(urdf, "urdf", false)?.unwrap_or_default(),
                urdf_options(options)?,
            )
        };
        let robot = Robot::from_urdf_with(text, &opts)?;
        // SAFETY: `robot_out` is non-null and writable (caller's contract).
        unsafe { out.write(Box::into_raw(boxed(robot))) };
        Ok(())
    })
}

/// As `mr_robot_from_urdf_opts`, reading the document from the file at `path` (a regular
/// file of at most 64 MiB: a directory, a FIFO or a device is refused without blocking).
///
/// Returns what `mr_robot_from_urdf_opts` returns; `MR_STATUS_INVALID_ARGUMENT` also if the
/// path is not a regular file, is larger than 64 MiB, or cannot be read.
///
/// # Safety
///
/// As `mr_robot_from_urdf_opts`, with `path` a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn mr_robot_from_urdf_file_opts(
    path: *const c_char,
    options: *const mr_urdf_options,
    robot_out: *mut *mut mr_robot,
) -> mr_status {
    call(IMPORT, || {
        let out = Scalar::new(robot_out, "robot_out")?;
        // SAFETY: NUL-terminated strings, a readable options struct or NULL (caller's contract).
        let (path, opts) = unsafe {
            (
                string(path, "path", false)?.unwrap_or_default(),
                urdf_options(options)?,
            )
        };
        let robot = Robot::from_urdf_file_with(path, &opts)?;
        // SAFETY: `robot_out` is non-null and writable (caller's contract).
        unsafe { out.write(Box::into_raw(boxed(robot))) };
        Ok(())
    })
}

/// A NUL-terminated UTF-8 string argument; `None` for NULL when `optional`.
///
/// # Safety
///
/// `p` must be NULL or point to a NUL-terminated string.
unsafe fn string<'a>(
    p: *const c_char,
    arg: &'static str,
    optional: bool,
) -> Result<Option<&'a str>, Fail> {
    if p.is_null() {
        return if optional {
            Ok(None)
        } else {
            Err(Fail::Null { arg, len: 1 })
        };
    }
    // SAFETY: non-null and NUL-terminated (caller's contract).
    let s = unsafe { CStr::from_ptr(p) };
    s.to_str()
        .map(Some)
        .map_err(|_| Fail::Core(Error::invalid(IMPORT, format!("{arg} is not valid UTF-8"))))
}

fn boxed(robot: Robot) -> Box<mr_robot> {
    let mlist = robot
        .mlist()
        .iter()
        .flat_map(|m| m.as_slice().iter().copied())
        .collect();
    let glist = robot
        .glist()
        .iter()
        .flat_map(|g| g.as_slice().iter().copied())
        .collect();
    Box::new(mr_robot {
        robot,
        mlist,
        glist,
        json: OnceLock::new(),
    })
}

/// Imports the chain from `base` to `tip` of the URDF document `urdf` (docs/SPEC.md §8).
///
/// - `urdf`: the document, NUL-terminated UTF-8 text.
/// - `base`, `tip`: link names, or NULL for the defaults (the root link; the single leaf
///   below the base).
/// - `robot_out`: receives the new robot (release it with `mr_robot_free`).
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER` if `urdf` or `robot_out` is NULL;
/// `MR_STATUS_INVALID_ARGUMENT` for every malformed input of SPEC §8 (the message, from
/// `mr_last_error`, names the element and its line), among them a document whose elements
/// nest more than 64 deep (checked without recursion). Nothing is written on failure.
///
/// # Safety
///
/// `urdf` (and `base`, `tip` unless NULL) must be NUL-terminated strings; `robot_out` must
/// be writable.
#[no_mangle]
pub unsafe extern "C" fn mr_robot_from_urdf(
    urdf: *const c_char,
    base: *const c_char,
    tip: *const c_char,
    robot_out: *mut *mut mr_robot,
) -> mr_status {
    call(IMPORT, || {
        let out = Scalar::new(robot_out, "robot_out")?;
        // SAFETY: NUL-terminated strings or NULL (caller's contract).
        let (text, base, tip) = unsafe {
            (
                string(urdf, "urdf", false)?.unwrap_or_default(),
                string(base, "base", true)?,
                string(tip, "tip", true)?,
            )
        };
        let robot = Robot::from_urdf(text, base, tip)?;
        // SAFETY: `robot_out` is non-null and writable (caller's contract).
        unsafe { out.write(Box::into_raw(boxed(robot))) };
        Ok(())
    })
}

/// As `mr_robot_from_urdf`, reading the document from the file at `path`.
///
/// Returns what `mr_robot_from_urdf` returns; `MR_STATUS_INVALID_ARGUMENT` also if the path
/// is not a regular file (a directory, a FIFO or a device is refused without blocking), is
/// larger than 64 MiB, or cannot be read.
///
/// # Safety
///
/// `path` (and `base`, `tip` unless NULL) must be NUL-terminated strings; `robot_out` must
/// be writable.
#[no_mangle]
pub unsafe extern "C" fn mr_robot_from_urdf_file(
    path: *const c_char,
    base: *const c_char,
    tip: *const c_char,
    robot_out: *mut *mut mr_robot,
) -> mr_status {
    call(IMPORT, || {
        let out = Scalar::new(robot_out, "robot_out")?;
        // SAFETY: NUL-terminated strings or NULL (caller's contract).
        let (path, base, tip) = unsafe {
            (
                string(path, "path", false)?.unwrap_or_default(),
                string(base, "base", true)?,
                string(tip, "tip", true)?,
            )
        };
        let robot = Robot::from_urdf_file(path, base, tip)?;
        // SAFETY: `robot_out` is non-null and writable (caller's contract).
        unsafe { out.write(Box::into_raw(boxed(robot))) };
        Ok(())
    })
}

/// Reads the robot JSON that `mr_robot_to_json` (and the `mr-urdf` tool) writes, checking
/// what the importer guarantees (docs/SPEC.md §8 rule 9), into a new robot.
///
/// - `json`: the document, NUL-terminated UTF-8 text.
/// - `robot_out`: receives the new robot (release it with `mr_robot_free`).
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER` if `json` or `robot_out` is NULL;
/// `MR_STATUS_INVALID_ARGUMENT` (function `RobotFromJSON`) for a text that is not JSON, a
/// missing or unknown key, a value of the wrong kind or shape, a non-finite number other
/// than a limit (`null`), an unknown joint type, `lower > upper`, a negative velocity or
/// effort limit, a frame that is not rigid, an `Slist` column that is not a unit screw of
/// its joint's type, a `Blist` other than `[Ad_{M^-1}] Slist`, or a `Glist` matrix that is
/// not symmetric or has a negative or unequal mass. Nothing is written on failure.
///
/// # Safety
///
/// `json` must be NULL or a NUL-terminated string; `robot_out` NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn mr_robot_from_json(
    json: *const c_char,
    robot_out: *mut *mut mr_robot,
) -> mr_status {
    const F: &str = "RobotFromJSON";
    call(F, || {
        let out = Scalar::new(robot_out, "robot_out")?;
        if json.is_null() {
            return Err(Fail::Null {
                arg: "json",
                len: 1,
            });
        }
        // SAFETY: non-null and NUL-terminated (caller's contract).
        let text = unsafe { CStr::from_ptr(json) }
            .to_str()
            .map_err(|_| Fail::Core(Error::invalid(F, "json is not valid UTF-8")))?;
        let robot = Robot::from_json(text)?;
        // SAFETY: `robot_out` is non-null and writable (caller's contract).
        unsafe { out.write(Box::into_raw(boxed(robot))) };
        Ok(())
    })
}

/// The robot as JSON (docs/SPEC.md §8 rule 9: what `mr-urdf` prints and
/// `mr_robot_from_json` reads; numbers in shortest round-trip form), NUL-terminated, into
/// `buf`.
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_BUFFER_TOO_SMALL` (nothing
/// written). With `buf == NULL` and `cap == 0`, only the length (without the NUL) is stored
/// in `len_out`: call once for the size, then with a buffer of that size + 1.
///
/// # Safety
///
/// `robot` NULL or a live robot; `buf` NULL with `cap == 0`, or writable for `cap` bytes;
/// `len_out` writable.
#[no_mangle]
pub unsafe extern "C" fn mr_robot_to_json(
    robot: *const mr_robot,
    buf: *mut c_char,
    cap: usize,
    len_out: *mut usize,
) -> mr_status {
    call("RobotToJSON", || {
        // SAFETY: caller's contract.
        let r = unsafe { get(robot) }?;
        let json = r.json.get_or_init(|| r.robot.to_json());
        // SAFETY: caller's contract.
        unsafe { put_str(json, buf, cap, len_out) }
    })
}

/// Releases a robot (NULL is accepted and ignored).
///
/// # Safety
///
/// `robot` must be NULL or a live robot from `mr_robot_from_urdf*` or `mr_robot_from_json`,
/// not used afterwards.
#[no_mangle]
pub unsafe extern "C" fn mr_robot_free(robot: *mut mr_robot) {
    if !robot.is_null() {
        // SAFETY: a live robot from `Box::into_raw` (caller's contract).
        drop(unsafe { Box::from_raw(robot) });
    }
}

/// The robot behind `robot`, or `Fail::Null`.
///
/// # Safety
///
/// `robot` must be NULL or a live robot.
unsafe fn get<'a>(robot: *const mr_robot) -> Result<&'a mr_robot, Fail> {
    // SAFETY: forwarded contract.
    unsafe { robot.as_ref() }.ok_or(Fail::Null {
        arg: "robot",
        len: 1,
    })
}

/// Copies `data` into a caller buffer of capacity `cap` doubles (checked first).
///
/// # Safety
///
/// `p` must be NULL with `cap == 0` or writable for `cap` doubles.
unsafe fn put(p: *mut f64, cap: usize, arg: &'static str, data: &[f64]) -> Result<(), Fail> {
    let out = Out::sized(p, cap, arg)?;
    out.fits(data.len())?;
    // SAFETY: fits, writable (caller's contract).
    unsafe { out.write(data) };
    Ok(())
}

/// The number of joints n, into `n_out`.
///
/// Returns `MR_STATUS_OK` or `MR_STATUS_NULL_POINTER`.
///
/// # Safety
///
/// `robot` NULL or a live robot; `n_out` writable.
#[no_mangle]
pub unsafe extern "C" fn mr_robot_dof(robot: *const mr_robot, n_out: *mut usize) -> mr_status {
    call("Robot::dof", || {
        let out = Scalar::new(n_out, "n_out")?;
        // SAFETY: caller's contract.
        let r = unsafe { get(robot) }?;
        // SAFETY: non-null, writable.
        unsafe { out.write(r.robot.dof()) };
        Ok(())
    })
}

/// Which matrix `mr_robot_matrix` copies.
fn matrix_of(r: &mr_robot, which: u32) -> Option<&[f64]> {
    Some(match which {
        0 => r.robot.m().as_slice(),
        1 => r.robot.slist().as_slice(),
        2 => r.robot.blist().as_slice(),
        3 => &r.mlist[..],
        4 => &r.glist[..],
        5 => r.robot.g().as_slice(),
        _ => return None,
    })
}

/// The body of the matrix getters: copies matrix `which` of `robot` into `out`.
///
/// # Safety
///
/// `robot` NULL or a live robot; `out` writable for `cap` doubles (NULL if `cap` is 0).
unsafe fn matrix_getter(
    function: &'static str,
    arg: &'static str,
    which: u32,
    robot: *const mr_robot,
    out: *mut f64,
    cap: usize,
) -> mr_status {
    call(function, || {
        // SAFETY: caller's contract.
        let r = unsafe { get(robot) }?;
        let data = matrix_of(r, which).expect("a valid selector");
        // SAFETY: caller's contract.
        unsafe { put(out, cap, arg, data) }
    })
}

/// The home configuration M of the tip in the base frame: 16 doubles.
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_BUFFER_TOO_SMALL` if `cap` is
/// below that size (nothing is written then).
///
/// # Safety
///
/// `robot` NULL or a live robot; `out` writable for `cap` doubles (NULL if `cap` is 0).
#[no_mangle]
pub unsafe extern "C" fn mr_robot_m(
    robot: *const mr_robot,
    out: *mut f64,
    cap: usize,
) -> mr_status {
    // SAFETY: caller's contract.
    unsafe { matrix_getter("Robot::M", "M_out", 0, robot, out, cap) }
}

/// The space-frame screw axes Slist (Eq. 4.14): 6×n, 6n doubles.
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_BUFFER_TOO_SMALL` if `cap` is
/// below that size (nothing is written then).
///
/// # Safety
///
/// `robot` NULL or a live robot; `out` writable for `cap` doubles (NULL if `cap` is 0).
#[no_mangle]
pub unsafe extern "C" fn mr_robot_slist(
    robot: *const mr_robot,
    out: *mut f64,
    cap: usize,
) -> mr_status {
    // SAFETY: caller's contract.
    unsafe { matrix_getter("Robot::Slist", "slist_out", 1, robot, out, cap) }
}

/// The body-frame screw axes Blist (Eq. 4.16): 6×n, 6n doubles.
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_BUFFER_TOO_SMALL` if `cap` is
/// below that size (nothing is written then).
///
/// # Safety
///
/// `robot` NULL or a live robot; `out` writable for `cap` doubles (NULL if `cap` is 0).
#[no_mangle]
pub unsafe extern "C" fn mr_robot_blist(
    robot: *const mr_robot,
    out: *mut f64,
    cap: usize,
) -> mr_status {
    // SAFETY: caller's contract.
    unsafe { matrix_getter("Robot::Blist", "blist_out", 2, robot, out, cap) }
}

/// The n+1 link frames Mlist (at the centres of mass; the last the tip relative to
/// link n): 16(n+1) doubles, the layout `mr_inverse_dynamics` takes.
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_BUFFER_TOO_SMALL` if `cap` is
/// below that size (nothing is written then).
///
/// # Safety
///
/// `robot` NULL or a live robot; `out` writable for `cap` doubles (NULL if `cap` is 0).
#[no_mangle]
pub unsafe extern "C" fn mr_robot_mlist(
    robot: *const mr_robot,
    out: *mut f64,
    cap: usize,
) -> mr_status {
    // SAFETY: caller's contract.
    unsafe { matrix_getter("Robot::Mlist", "mlist_out", 3, robot, out, cap) }
}

/// The n spatial inertias Glist = diag(I_com, m·I₃) (Eq. 8.32): 36n doubles.
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_BUFFER_TOO_SMALL` if `cap` is
/// below that size (nothing is written then).
///
/// # Safety
///
/// `robot` NULL or a live robot; `out` writable for `cap` doubles (NULL if `cap` is 0).
#[no_mangle]
pub unsafe extern "C" fn mr_robot_glist(
    robot: *const mr_robot,
    out: *mut f64,
    cap: usize,
) -> mr_status {
    // SAFETY: caller's contract.
    unsafe { matrix_getter("Robot::Glist", "glist_out", 4, robot, out, cap) }
}

/// Gravity in the base frame, [0, 0, −9.81]: 3 doubles.
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_BUFFER_TOO_SMALL` if `cap` is
/// below that size (nothing is written then).
///
/// # Safety
///
/// `robot` NULL or a live robot; `out` writable for `cap` doubles (NULL if `cap` is 0).
#[no_mangle]
pub unsafe extern "C" fn mr_robot_g(
    robot: *const mr_robot,
    out: *mut f64,
    cap: usize,
) -> mr_status {
    // SAFETY: caller's contract.
    unsafe { matrix_getter("Robot::g", "g_out", 5, robot, out, cap) }
}

/// The joint limits, n doubles each: `lower`, `upper` (−∞/+∞ for continuous joints),
/// `velocity`, `effort` (+∞ where the URDF gives none). Any of the four may be NULL to skip
/// it.
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER` if `robot` is NULL;
/// `MR_STATUS_BUFFER_TOO_SMALL` if `cap < n` while an output is not NULL (nothing written).
///
/// # Safety
///
/// `robot` NULL or a live robot; each non-NULL output writable for `cap` doubles.
#[no_mangle]
pub unsafe extern "C" fn mr_robot_limits(
    robot: *const mr_robot,
    lower_out: *mut f64,
    upper_out: *mut f64,
    velocity_out: *mut f64,
    effort_out: *mut f64,
    cap: usize,
) -> mr_status {
    call("Robot::limits", || {
        // SAFETY: caller's contract.
        let r = unsafe { get(robot) }?;
        let n = r.robot.dof();
        let outs = [
            (lower_out, "lower_out", r.robot.lower(), f64::NEG_INFINITY),
            (upper_out, "upper_out", r.robot.upper(), f64::INFINITY),
            (
                velocity_out,
                "velocity_out",
                r.robot.velocity(),
                f64::INFINITY,
            ),
            (effort_out, "effort_out", r.robot.effort(), f64::INFINITY),
        ];
        for (p, arg, _, _) in &outs {
            if !p.is_null() && cap < n {
                return Err(Fail::TooSmall {
                    arg,
                    needed: n,
                    cap,
                });
            }
        }
        let ptrs: Vec<*mut f64> = outs.iter().map(|o| o.0).filter(|p| !p.is_null()).collect();
        for (i, a) in ptrs.iter().enumerate() {
            for b in &ptrs[i + 1..] {
                // SAFETY: pointer arithmetic within the caller's buffers of `cap >= n`
                // doubles (only compared, never dereferenced).
                let (a_end, b_end) = unsafe { (a.add(n), b.add(n)) };
                if n > 0 && *a < b_end && *b < a_end {
                    return Err(Fail::Core(Error::invalid(
                        "Robot::limits",
                        "two limit outputs overlap",
                    )));
                }
            }
        }
        for (p, _, list, bound) in outs {
            if p.is_null() {
                continue;
            }
            for (k, x) in list.iter().enumerate() {
                // SAFETY: writable for `cap >= n > k` doubles (checked above).
                unsafe { p.add(k).write(x.unwrap_or(bound)) };
            }
        }
        Ok(())
    })
}

/// The joint types, n values, into `types_out` (capacity `cap`).
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_BUFFER_TOO_SMALL` if
/// `cap < n` (nothing written).
///
/// # Safety
///
/// `robot` NULL or a live robot; `types_out` writable for `cap` values (NULL if `cap` is 0).
#[no_mangle]
pub unsafe extern "C" fn mr_robot_types(
    robot: *const mr_robot,
    types_out: *mut mr_joint_type,
    cap: usize,
) -> mr_status {
    call("Robot::types", || {
        // SAFETY: caller's contract.
        let r = unsafe { get(robot) }?;
        let n = r.robot.dof();
        if types_out.is_null() && cap > 0 {
            return Err(Fail::Null {
                arg: "types_out",
                len: cap,
            });
        }
        if cap < n {
            return Err(Fail::TooSmall {
                arg: "types_out",
                needed: n,
                cap,
            });
        }
        for (k, t) in r.robot.types().iter().enumerate() {
            let v = match t {
                JointType::Revolute => mr_joint_type::MR_JOINT_REVOLUTE,
                JointType::Continuous => mr_joint_type::MR_JOINT_CONTINUOUS,
                JointType::Prismatic => mr_joint_type::MR_JOINT_PRISMATIC,
            };
            // SAFETY: writable for `cap >= n > k` values.
            unsafe { types_out.add(k).write(v) };
        }
        Ok(())
    })
}

/// Copies `s` NUL-terminated into `buf` (see the module docs for the size query).
///
/// # Safety
///
/// `buf` NULL with `cap == 0`, or writable for `cap` bytes; `len_out` writable.
unsafe fn put_str(s: &str, buf: *mut c_char, cap: usize, len_out: *mut usize) -> Result<(), Fail> {
    let len = Scalar::new(len_out, "len_out")?;
    if buf.is_null() && cap > 0 {
        return Err(Fail::Null {
            arg: "buf",
            len: cap,
        });
    }
    if !buf.is_null() || cap > 0 {
        if cap < s.len() + 1 {
            return Err(Fail::TooSmall {
                arg: "buf",
                needed: s.len() + 1,
                cap,
            });
        }
        // SAFETY: `buf` writable for `cap >= len + 1` bytes; `s` is Rust-owned.
        unsafe {
            std::ptr::copy_nonoverlapping(s.as_ptr().cast::<c_char>(), buf, s.len());
            buf.add(s.len()).write(0);
        }
    }
    // SAFETY: non-null, writable.
    unsafe { len.write(s.len()) };
    Ok(())
}

/// The robot's name (`<robot name>`).
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_BUFFER_TOO_SMALL` (nothing
/// written). With `buf == NULL` and `cap == 0`, only the length is stored in `len_out`.
///
/// # Safety
///
/// `robot` NULL or a live robot; `buf` NULL with `cap == 0`, or writable for `cap` bytes;
/// `len_out` writable.
#[no_mangle]
pub unsafe extern "C" fn mr_robot_name(
    robot: *const mr_robot,
    buf: *mut c_char,
    cap: usize,
    len_out: *mut usize,
) -> mr_status {
    call("Robot::name", || {
        // SAFETY: caller's contract.
        let r = unsafe { get(robot) }?;
        // SAFETY: caller's contract.
        unsafe { put_str(r.robot.name(), buf, cap, len_out) }
    })
}

/// The base link's name (the space frame).
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_BUFFER_TOO_SMALL` (nothing
/// written). With `buf == NULL` and `cap == 0`, only the length is stored in `len_out`.
///
/// # Safety
///
/// `robot` NULL or a live robot; `buf` NULL with `cap == 0`, or writable for `cap` bytes;
/// `len_out` writable.
#[no_mangle]
pub unsafe extern "C" fn mr_robot_base(
    robot: *const mr_robot,
    buf: *mut c_char,
    cap: usize,
    len_out: *mut usize,
) -> mr_status {
    call("Robot::base", || {
        // SAFETY: caller's contract.
        let r = unsafe { get(robot) }?;
        // SAFETY: caller's contract.
        unsafe { put_str(r.robot.base(), buf, cap, len_out) }
    })
}

/// The tip link's name (the end-effector frame of M).
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_BUFFER_TOO_SMALL` (nothing
/// written). With `buf == NULL` and `cap == 0`, only the length is stored in `len_out`.
///
/// # Safety
///
/// `robot` NULL or a live robot; `buf` NULL with `cap == 0`, or writable for `cap` bytes;
/// `len_out` writable.
#[no_mangle]
pub unsafe extern "C" fn mr_robot_tip(
    robot: *const mr_robot,
    buf: *mut c_char,
    cap: usize,
    len_out: *mut usize,
) -> mr_status {
    call("Robot::tip", || {
        // SAFETY: caller's contract.
        let r = unsafe { get(robot) }?;
        // SAFETY: caller's contract.
        unsafe { put_str(r.robot.tip(), buf, cap, len_out) }
    })
}

/// The name of joint `joint` (0-based, base to tip).
///
/// Returns `MR_STATUS_OK`; `MR_STATUS_NULL_POINTER`; `MR_STATUS_INVALID_ARGUMENT` if
/// `joint >= n`; `MR_STATUS_BUFFER_TOO_SMALL` (nothing written). With `buf == NULL` and
/// `cap == 0`, only the length is stored.
///
/// # Safety
///
/// As for `mr_robot_name`.
#[no_mangle]
pub unsafe extern "C" fn mr_robot_joint_name(
    robot: *const mr_robot,
    joint: usize,
    buf: *mut c_char,
    cap: usize,
    len_out: *mut usize,
) -> mr_status {
    const F: &str = "Robot::joint_name";
    call(F, || {
        // SAFETY: caller's contract.
        let r = unsafe { get(robot) }?;
        let n = r.robot.dof();
        let name = r.robot.joints().get(joint).ok_or_else(|| {
            Fail::Core(Error::invalid(
                F,
                format!("joint = {joint} but the robot has {n} joints"),
            ))
        })?;
        // SAFETY: caller's contract.
        unsafe { put_str(name, buf, cap, len_out) }
    })
}

/// Prepares an `mr_model` for the robot (`mr_model_new(M, Slist, Mlist, Glist)`); release it
/// with `mr_model_free`.
///
/// Returns `MR_STATUS_OK` or `MR_STATUS_NULL_POINTER`.
///
/// # Safety
///
/// `robot` NULL or a live robot; `model_out` writable.
#[no_mangle]
pub unsafe extern "C" fn mr_robot_model(
    robot: *const mr_robot,
    model_out: *mut *mut crate::model::mr_model,
) -> mr_status {
    // SAFETY: caller's contract.
    let r = match unsafe { robot.as_ref() } {
        Some(r) => r,
        None => {
            return call("Robot::model", || {
                Err(Fail::Null {
                    arg: "robot",
                    len: 1,
                })
            })
        }
    };
    let n = r.robot.dof();
    // SAFETY: every buffer is owned by the robot and holds the sizes passed; `model_out` is
    // checked for NULL by `mr_model_new`.
    unsafe {
        crate::model::mr_model_new(
            r.robot.m().as_ptr(),
            r.robot.slist().as_ptr(),
            6,
            n,
            r.mlist.as_ptr(),
            n + 1,
            r.glist.as_ptr(),
            n,
            model_out,
        )
    }
}
