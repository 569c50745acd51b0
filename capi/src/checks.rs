//! Size-only checks made before any input is read, any memory is allocated or anything is
//! computed (docs/SPEC.md §6, rules 7 and 9).
//!
//! A C caller states the size of every buffer it passes. The Rust crate checks the shapes
//! too, but only after the inputs have been copied into nalgebra types — too late for a C
//! caller whose stated lengths disagree (copying `thetalist_len` doubles from a 3-double
//! array reads past its end) or are absurd (a copy of 2⁴⁰ doubles). So every exported
//! function first compares the stated sizes with each other, in the crate's order and with
//! the crate's messages, then checks the output capacities against the result's size, then
//! bounds the work (`intRes`), then checks that no two outputs overlap; only then does it
//! read its inputs. The size checks are the crate's own (`modern_robotics::checks`, which
//! takes sizes for this purpose), so every message is written once; this module only
//! carries them into the boundary's [`Fail`] and adds the overlap check of the outputs.

use modern_robotics::checks;

use crate::boundary::Fail;

/// A screw list (`Slist`, `Blist`) of `rows × cols` must have 6 rows; returns n = `cols`.
pub(crate) fn screw_list(
    function: &'static str,
    name: &str,
    rows: usize,
    cols: usize,
) -> Result<usize, Fail> {
    checks::screw_list(function, name, rows, cols).map_err(Fail::Core)
}

/// A vector `name` of `len` entries must have `n`, the number of `unit` of `other`.
pub(crate) fn len(
    function: &'static str,
    name: &str,
    len: usize,
    n: usize,
    other: &str,
    unit: &str,
) -> Result<(), Fail> {
    checks::entries(function, name, len, n, other, unit).map_err(Fail::Core)
}

/// A joint vector must have one entry per column of Slist.
pub(crate) fn joints(function: &'static str, name: &str, got: usize, n: usize) -> Result<(), Fail> {
    len(function, name, got, n, "Slist", "columns")
}

/// A frame list (`Mlist`) must hold n+1 frames and an inertia list (`Glist`) n matrices.
pub(crate) fn lists(
    function: &'static str,
    mname: &str,
    mlen: usize,
    gname: &str,
    glen: usize,
    n: usize,
) -> Result<(), Fail> {
    checks::frame_lists(function, mname, mlen, gname, glen, n).map_err(Fail::Core)
}

/// A trajectory matrix `name` of `r × c` must be `rows × cols`; `why` says where the
/// expected shape comes from.
pub(crate) fn mat(
    function: &'static str,
    name: &str,
    shape: (usize, usize),
    rows: usize,
    cols: usize,
    why: &str,
) -> Result<(), Fail> {
    checks::matrix(function, name, shape, rows, cols, why).map_err(Fail::Core)
}

/// An N×n trajectory matrix whose column count must be n (the first one of a trajectory
/// function, which fixes N).
pub(crate) fn first_mat(
    function: &'static str,
    name: &str,
    shape: (usize, usize),
    n: usize,
) -> Result<usize, Fail> {
    checks::trajectory_columns(function, name, shape, n).map_err(Fail::Core)
}

/// `1 ≤ intRes ≤ MAX_INT_RES`.
pub(crate) fn int_res(function: &'static str, int_res: usize) -> Result<(), Fail> {
    checks::int_res(function, int_res).map_err(Fail::Core)
}

/// The bytes an output will be written to: its address and its length in bytes (only
/// the result's part of a larger buffer).
#[derive(Clone, Copy)]
pub(crate) struct Region {
    /// Argument name.
    pub(crate) arg: &'static str,
    /// First byte.
    pub(crate) start: usize,
    /// Number of bytes (0: the output is not written, it overlaps nothing).
    pub(crate) bytes: usize,
}

/// Two outputs of one call must not overlap: the result of one would be overwritten by the
/// other (SPEC §6 rule 9). Overlap is `MR_STATUS_INVALID_ARGUMENT`, checked before any work.
pub(crate) fn disjoint(a: Region, b: Region) -> Result<(), Fail> {
    if a.bytes == 0 || b.bytes == 0 {
        return Ok(());
    }
    // Half-open byte ranges [start, start + bytes); the ends saturate (a range that would
    // pass the end of the address space is not a real buffer, and saturating keeps the
    // comparison meaningful).
    let (a_end, b_end) = (
        a.start.saturating_add(a.bytes),
        b.start.saturating_add(b.bytes),
    );
    if a.start < b_end && b.start < a_end {
        return Err(Fail::Overlap {
            first: a.arg,
            second: b.arg,
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use modern_robotics::checks::MAX_INT_RES;

    fn region(arg: &'static str, start: usize, bytes: usize) -> Region {
        Region { arg, start, bytes }
    }

    #[test]
    fn overlap_is_detected_on_byte_ranges() {
        assert!(disjoint(region("a", 0, 8), region("b", 8, 8)).is_ok());
        assert!(disjoint(region("a", 8, 8), region("b", 0, 8)).is_ok());
        assert!(disjoint(region("a", 0, 9), region("b", 8, 8)).is_err());
        assert!(disjoint(region("a", 8, 8), region("b", 15, 1)).is_err());
        assert!(disjoint(region("a", 0, 0), region("b", 0, 8)).is_ok());
        assert!(disjoint(
            region("a", usize::MAX - 4, 100),
            region("b", usize::MAX - 1, 1)
        )
        .is_err());
    }

    #[test]
    fn lists_compare_without_overflow() {
        assert!(lists("F", "Mlist", 0, "Glist", 0, usize::MAX).is_err());
        assert!(lists(
            "F",
            "Mlist",
            usize::MAX,
            "Glist",
            usize::MAX - 1,
            usize::MAX - 1
        )
        .is_ok());
        assert!(lists("F", "Mlist", 3, "Glist", 2, 2).is_ok());
        assert!(lists("F", "Mlist", 2, "Glist", 2, 2).is_err());
        assert!(lists("F", "Mlist", 3, "Glist", 1, 2).is_err());
    }

    #[test]
    fn int_res_is_bounded() {
        assert!(int_res("F", 0).is_err());
        assert!(int_res("F", 1).is_ok());
        assert!(int_res("F", MAX_INT_RES).is_ok());
        assert!(int_res("F", MAX_INT_RES + 1).is_err());
        assert!(int_res("F", usize::MAX).is_err());
    }
}
