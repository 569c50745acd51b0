//! `mr-urdf`: reads a URDF file and prints the chain from a base link to a tip link in
//! Modern Robotics form as JSON on stdout (the keys of `docs/SPEC.md`, "Robots from URDF").
//!
//! ```text
//! mr-urdf [--base LINK] [--tip LINK] [--inertia strict|as_is] [--] ROBOT.urdf
//! ```
//!
//! The base defaults to the root link, the tip to the single leaf below the base;
//! `--inertia as_is` loads non-physical inertias as written (default `strict`: an error
//! naming the link). Arguments are taken as the operating system gives them: a path that is
//! not UTF-8 still opens; a link name that is not UTF-8 is a usage error. `--` ends the
//! options (what follows is the file, even if it starts with `-`). On bad input it prints
//! the error on stderr and exits with status 1 (2 for a usage error); a failed write of
//! the robot (a closed pipe, a full disk) is `mr-urdf: cannot write the robot: …` and
//! status 1.

use modern_robotics::{InertiaCheck, Robot, UrdfOptions};
use std::ffi::OsString;
use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

const USAGE: &str =
    "usage: mr-urdf [--base LINK] [--tip LINK] [--inertia strict|as_is] [--] ROBOT.urdf";

/// A usage error: the message and the usage line on stderr, status 2.
fn usage(message: &str) -> ExitCode {
    eprintln!("mr-urdf: {message}\n{USAGE}");
    ExitCode::from(2)
}

/// What the command line asks for.
struct Args {
    file: PathBuf,
    options: UrdfOptions,
}

/// Parses the arguments (without the program name); `Err` is the exit code to return.
fn parse(args: impl Iterator<Item = OsString>) -> Result<Args, ExitCode> {
    let mut file: Option<OsString> = None;
    let (mut base, mut tip, mut inertia): (Option<String>, Option<String>, Option<String>) =
        (None, None, None);
    let mut args = args.peekable();
    let mut options_ended = false;
    while let Some(a) = args.next() {
        let flag = if options_ended { None } else { a.to_str() };
        let slot = match flag {
            Some("-h" | "--help") => {
                println!("{USAGE}");
                return Err(ExitCode::SUCCESS);
            }
            Some("--") => {
                options_ended = true;
                continue;
            }
            Some("--base") => &mut base,
            Some("--tip") => &mut tip,
            Some("--inertia") => &mut inertia,
            _ => {
                let dash = a.as_encoded_bytes().first() == Some(&b'-');
                if dash && !options_ended {
                    return Err(usage(&format!("unknown option {}", a.to_string_lossy())));
                }
                if file.is_some() {
                    return Err(usage("more than one ROBOT.urdf given"));
                }
                file = Some(a);
                continue;
            }
        };
        let name = flag.unwrap_or_default();
        let value = match args.next() {
            Some(v) if slot.is_none() => v,
            _ => return Err(usage(&format!("{name} given twice or without a value"))),
        };
        match value.into_string() {
            Ok(v) => *slot = Some(v),
            Err(v) => {
                return Err(usage(&format!(
                    "the value of {name} ({}) is not UTF-8",
                    v.to_string_lossy()
                )))
            }
        }
    }
    let Some(file) = file else {
        return Err(usage("no ROBOT.urdf given"));
    };
    let mut options = UrdfOptions::new();
    if let Some(b) = base {
        options = options.base(b);
    }
    if let Some(t) = tip {
        options = options.tip(t);
    }
    options = options.inertia(match inertia.as_deref() {
        None | Some("strict") => InertiaCheck::Strict,
        Some("as_is") => InertiaCheck::AsIs,
        Some(other) => {
            return Err(usage(&format!(
                "--inertia {other:?} is not strict or as_is"
            )))
        }
    });
    Ok(Args {
        file: PathBuf::from(file),
        options,
    })
}

fn main() -> ExitCode {
    let args = match parse(std::env::args_os().skip(1)) {
        Ok(a) => a,
        Err(code) => return code,
    };
    let robot = match Robot::from_urdf_file_with(&args.file, &args.options) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("mr-urdf: {}: {e}", args.file.display());
            return ExitCode::FAILURE;
        }
    };
    // Written whole and flushed here, so that a closed pipe (EPIPE: Rust ignores SIGPIPE)
    // or a full disk is an error message and status 1, never a panic of `print!`.
    let mut out = std::io::stdout().lock();
    match out
        .write_all(robot.to_json().as_bytes())
        .and_then(|()| out.flush())
    {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("mr-urdf: cannot write the robot: {e}");
            ExitCode::FAILURE
        }
    }
}
