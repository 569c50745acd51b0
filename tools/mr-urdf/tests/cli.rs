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

fn tool_os(args: &[&std::ffi::OsStr]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_mr-urdf"))
        .args(args)
        .output()
        .unwrap()
}

/// A fresh directory under the system's temporary directory.
fn tempdir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("mr-urdf-cli-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// TIAGo's `base_antenna_left_link` inertia on a link fixed to the chain body.
const ANTENNA: &str = r#"<robot name="r">
  <link name="base"/>
  <link name="arm"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="antenna"><inertial><mass value="0.001"/><inertia ixx="-3.53e-8" ixy="0" ixz="0" iyy="3.50e-8" iyz="0" izz="9.09e-8"/></inertial></link>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="f" type="fixed"><parent link="arm"/><child link="antenna"/></joint>
</robot>"#;

#[test]
fn the_inertia_option() {
    let dir = tempdir("inertia");
    let path = dir.join("antenna.urdf");
    std::fs::write(&path, ANTENNA).unwrap();
    let p = path.to_str().unwrap();
    for args in [&[p][..], &[p, "--inertia", "strict"]] {
        let out = tool(args);
        assert_eq!(out.status.code(), Some(1), "{args:?}");
        let err = String::from_utf8(out.stderr).unwrap();
        assert!(
            err.contains("<link name=\"antenna\"> (line 4): inertia is not positive semi-definite"),
            "{err}"
        );
    }
    let out = tool(&["--inertia", "as_is", p]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let r = Robot::from_json(std::str::from_utf8(&out.stdout).unwrap()).unwrap();
    assert!((r.glist()[0][(0, 0)] - (0.1 - 3.53e-8)).abs() < 1e-15);
    for bad in ["AS_IS", "asis", ""] {
        let out = tool(&[p, "--inertia", bad]);
        assert_eq!(out.status.code(), Some(2), "{bad:?}");
        assert!(String::from_utf8(out.stderr)
            .unwrap()
            .contains("usage: mr-urdf"));
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn arguments_as_the_os_gives_them() {
    use std::ffi::OsStr;
    use std::os::unix::ffi::OsStrExt;
    let dir = tempdir("os");
    // A path that is not UTF-8 opens.
    let odd = dir.join(OsStr::from_bytes(b"robot-\xff.urdf"));
    std::fs::copy(urdf("one_dof.urdf"), &odd).unwrap();
    let out = tool_os(&[odd.as_os_str()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(
        Robot::from_json(std::str::from_utf8(&out.stdout).unwrap())
            .unwrap()
            .dof(),
        1
    );
    // A link name that is not UTF-8 is a usage error.
    for opt in ["--tip", "--base", "--inertia"] {
        let out = tool_os(&[
            odd.as_os_str(),
            OsStr::new(opt),
            OsStr::from_bytes(b"b\xffb"),
        ]);
        assert_eq!(out.status.code(), Some(2), "{opt}");
        let err = String::from_utf8(out.stderr).unwrap();
        assert!(
            err.contains("not UTF-8") && err.contains("usage: mr-urdf"),
            "{err}"
        );
    }
    // `--` ends the options: a file named `--tip`.
    std::fs::copy(urdf("one_dof.urdf"), dir.join("--tip")).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_mr-urdf"))
        .args(["--base", "base", "--", "--tip"])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let r = Robot::from_json(std::str::from_utf8(&out.stdout).unwrap()).unwrap();
    assert_eq!(r.base(), "base");
    // Without `--` it is the option.
    let out = Command::new(env!("CARGO_BIN_EXE_mr-urdf"))
        .args(["--tip"])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    // A file that is not a regular one never blocks.
    let out = tool(&["/dev/zero"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8(out.stderr)
        .unwrap()
        .contains("RobotFromURDF: /dev/zero is not a regular file"));
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A serial chain long enough that its JSON (megabytes) overflows any pipe buffer.
fn long_chain(dir: &std::path::Path) -> PathBuf {
    let mut s = String::from("<robot name=\"long\">\n");
    let n = 2000;
    for i in 0..=n {
        s.push_str(&format!("<link name=\"l{i}\"/>\n"));
    }
    for i in 0..n {
        s.push_str(&format!(
            "<joint name=\"j{i}\" type=\"continuous\"><parent link=\"l{i}\"/><child link=\"l{}\"/><origin xyz=\"0 0 0.1\"/></joint>\n",
            i + 1
        ));
    }
    s.push_str("</robot>\n");
    let path = dir.join("long.urdf");
    std::fs::write(&path, s).unwrap();
    path
}

#[test]
fn a_failed_write_is_an_error_not_a_panic() {
    let dir = tempdir("write");
    let path = long_chain(&dir);
    // A closed pipe: the reader is gone before the robot is written.
    let mut child = Command::new(env!("CARGO_BIN_EXE_mr-urdf"))
        .arg(&path)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(
        err.starts_with("mr-urdf: cannot write the robot: "),
        "{err}"
    );
    assert!(!err.contains("panicked"), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    // A full disk.
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_mr-urdf"))
        .arg(urdf("one_dof.urdf"))
        .stdout(full)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(
        err.starts_with("mr-urdf: cannot write the robot: "),
        "{err}"
    );
    assert!(!err.contains("panicked"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}
