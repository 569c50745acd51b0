//! The command line: JSON on stdout that loads back to the same robot, errors on stderr
//! with status 1, usage errors with status 2.

use modern_robotics::Robot;
use std::path::PathBuf;
use std::process::Command;

fn urdf(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures/robots/urdf")
        .join(name)
}

fn tool(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_mr-urdf"))
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn prints_the_robot_as_json() {
    let path = urdf("panda.urdf");
    let out = tool(&[path.to_str().unwrap(), "--tip", "panda_hand_tcp"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let printed = Robot::from_json(std::str::from_utf8(&out.stdout).unwrap()).unwrap();
    let direct = Robot::from_urdf_file(&path, None, Some("panda_hand_tcp")).unwrap();
    assert_eq!(printed, direct);
    assert_eq!(printed.dof(), 7);
    assert_eq!(printed.base(), "panda_link0");

    let out = tool(&[
        "--base",
        "base_link",
        urdf("ur5_robot.urdf").to_str().unwrap(),
        "--tip",
        "tool0",
    ]);
    assert!(out.status.success());
    let r = Robot::from_json(std::str::from_utf8(&out.stdout).unwrap()).unwrap();
    assert_eq!((r.base(), r.tip(), r.dof()), ("base_link", "tool0", 6));
}

#[test]
fn bad_input_exits_1_with_one_line() {
    let out = tool(&[urdf("malformed/zero_axis.urdf").to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    assert!(out.stdout.is_empty());
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.contains("<joint name=\"j\"> (line 5): the joint axis is zero"),
        "{err}"
    );

    let out = tool(&[urdf("branched.urdf").to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8(out.stderr)
        .unwrap()
        .contains("give the tip link"));
}

#[test]
fn usage_errors_exit_2() {
    for args in [
        &[][..],
        &["a.urdf", "--tip"],
        &["a.urdf", "b.urdf"],
        &["--frobnicate"],
    ] {
        let out = tool(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(String::from_utf8(out.stderr)
            .unwrap()
            .contains("usage: mr-urdf"));
    }
}
