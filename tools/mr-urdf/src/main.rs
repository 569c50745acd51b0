//! `mr-urdf`: reads a URDF file and prints the chain from a base link to a tip link in
//! Modern Robotics form as JSON on stdout (the keys of `docs/SPEC.md`, "Robots from URDF").
//!
//! ```text
//! mr-urdf ROBOT.urdf [--base LINK] [--tip LINK]
//! ```
//!
//! The base defaults to the root link, the tip to the single leaf below the base. On bad
//! input it prints the error on stderr and exits with status 1 (2 for a usage error).

use modern_robotics::Robot;
use std::process::ExitCode;

const USAGE: &str = "usage: mr-urdf ROBOT.urdf [--base LINK] [--tip LINK]";

fn main() -> ExitCode {
    let mut file: Option<String> = None;
    let mut base: Option<String> = None;
    let mut tip: Option<String> = None;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let (slot, value) = match a.as_str() {
            "-h" | "--help" => {
                println!("{USAGE}");
                return ExitCode::SUCCESS;
            }
            "--base" => (&mut base, args.next()),
            "--tip" => (&mut tip, args.next()),
            s if s.starts_with('-') => {
                eprintln!("mr-urdf: unknown option {s}\n{USAGE}");
                return ExitCode::from(2);
            }
            _ => (&mut file, Some(a.clone())),
        };
        match value {
            Some(v) if slot.is_none() => *slot = Some(v),
            _ => {
                eprintln!("mr-urdf: {a} given twice or without a value\n{USAGE}");
                return ExitCode::from(2);
            }
        }
    }
    let Some(file) = file else {
        eprintln!("{USAGE}");
        return ExitCode::from(2);
    };
    match Robot::from_urdf_file(&file, base.as_deref(), tip.as_deref()) {
        Ok(robot) => {
            print!("{}", robot.to_json());
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("mr-urdf: {file}: {e}");
            ExitCode::FAILURE
        }
    }
}
