//! The importer's rules for hostile and real-world input (docs/SPEC.md §8): physics checked
//! only where dynamics are carried, the inertia option, finite robots, locked values within
//! their limits, file limits, one XML grammar, long values in messages, linear load time and
//! the checks of `from_json`.

use modern_robotics::{InertiaCheck, Robot, UrdfOptions};
use std::path::PathBuf;
use std::sync::mpsc;
use std::time::Duration;

fn urdf_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../fixtures/robots/urdf")
}

/// The message of an import that must fail with `invalid_argument`.
fn rejected(text: &str) -> String {
    let e = Robot::from_urdf(text, None, None).expect_err(text.get(..200).unwrap_or(text));
    assert_eq!(e.category(), "invalid_argument", "{e}");
    e.to_string()
}

/// An `<inertial>` with unit mass and the given diagonal inertia.
fn inertial(mass: &str, ixx: &str, iyy: &str, izz: &str) -> String {
    format!(
        "<inertial><mass value=\"{mass}\"/><inertia ixx=\"{ixx}\" ixy=\"0\" ixz=\"0\" \
         iyy=\"{iyy}\" iyz=\"0\" izz=\"{izz}\"/></inertial>"
    )
}

const LIMIT: &str = "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>";

/// TIAGo's `base_antenna_left_link`: principal moments −3.53e-8, 3.50e-8, 9.09e-8.
fn antenna() -> String {
    inertial("0.001", "-3.53e-8", "3.50e-8", "9.09e-8")
}

/// base — (fixed) antenna; base — (revolute j) arm — (fixed) arm_antenna.
fn antenna_robot(on_base: &str, on_arm: &str) -> String {
    format!(
        r#"<robot name="r">
  <link name="base"/>
  <link name="antenna">{on_base}</link>
  <link name="arm">{good}</link>
  <link name="arm_antenna">{on_arm}</link>
  <joint name="fa" type="fixed"><parent link="base"/><child link="antenna"/></joint>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>{LIMIT}</joint>
  <joint name="fb" type="fixed"><parent link="arm"/><child link="arm_antenna"/><origin xyz="0 0 0.5"/></joint>
</robot>"#,
        good = inertial("1", "0.1", "0.1", "0.1")
    )
}

#[test]
fn a_non_physical_inertia_that_moves_with_the_base_is_never_weighed() {
    let r = Robot::from_urdf(&antenna_robot(&antenna(), ""), None, Some("arm")).unwrap();
    assert_eq!(r.dof(), 1);
    // A negative mass on a link that carries no dynamics loads too (only its syntax counts).
    let neg = antenna_robot(&inertial("-5", "1", "1", "1"), "");
    assert!(Robot::from_urdf(&neg, None, Some("arm")).is_ok());
    // ... but its syntax is still checked.
    let bad = antenna_robot(&inertial("heavy", "1", "1", "1"), "");
    let e = Robot::from_urdf(&bad, None, Some("arm")).unwrap_err();
    assert!(
        e.to_string()
            .contains("value=\"heavy\" is not a finite number"),
        "{e}"
    );
    // A link that is not below the base at all is not weighed either.
    let other_root = format!(
        r#"<robot name="r">
  <link name="base"/> <link name="arm">{good}</link> <link name="island">{ant}</link>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/>{LIMIT}</joint>
</robot>"#,
        good = inertial("1", "0.1", "0.1", "0.1"),
        ant = antenna()
    );
    assert!(Robot::from_urdf(&other_root, Some("base"), None).is_ok());
}

#[test]
fn the_inertia_option_decides_for_a_link_that_carries_dynamics() {
    let doc = antenna_robot("", &antenna());
    let e = Robot::from_urdf(&doc, None, Some("arm_antenna")).unwrap_err();
    assert_eq!(e.category(), "invalid_argument");
    assert!(
        e.to_string().contains(
            "<link name=\"arm_antenna\"> (line 5): inertia is not positive semi-definite"
        ),
        "{e}"
    );
    let strict = UrdfOptions::new()
        .tip("arm_antenna")
        .inertia(InertiaCheck::Strict);
    assert_eq!(
        Robot::from_urdf_with(&doc, &strict)
            .unwrap_err()
            .to_string(),
        e.to_string()
    );
    assert_eq!(InertiaCheck::default(), InertiaCheck::Strict);

    let as_is = UrdfOptions::new()
        .tip("arm_antenna")
        .inertia(InertiaCheck::AsIs);
    let r = Robot::from_urdf_with(&doc, &as_is).unwrap();
    // The body is arm + arm_antenna; the same document without the antenna's inertia and
    // the antenna's inertia as written add up to it (the antenna's centre sits at 0.5 m
    // with mass 0.001: its parallel-axis share is the one of a physical inertia).
    let without = Robot::from_urdf(
        &antenna_robot("", &inertial("0.001", "0", "0", "0")),
        None,
        Some("arm_antenna"),
    )
    .unwrap();
    let d = r.glist()[0] - without.glist()[0];
    let want = [-3.53e-8, 3.50e-8, 9.09e-8];
    for k in 0..3 {
        assert!((d[(k, k)] - want[k]).abs() < 1e-15, "{d}");
    }
    // A negative mass on a chain body is an error under both settings.
    let neg = antenna_robot("", &inertial("-1", "1", "1", "1"));
    for check in [InertiaCheck::Strict, InertiaCheck::AsIs] {
        let o = UrdfOptions::new().tip("arm_antenna").inertia(check);
        let e = Robot::from_urdf_with(&neg, &o).unwrap_err();
        assert!(
            e.to_string()
                .contains("<link name=\"arm_antenna\"> (line 5): negative mass -1"),
            "{e}"
        );
    }
    // The file form takes the options too.
    let dir = tempdir("inertia");
    let path = dir.join("antenna.urdf");
    std::fs::write(&path, &doc).unwrap();
    assert!(Robot::from_urdf_file_with(&path, &as_is).is_ok());
    assert!(Robot::from_urdf_file_with(&path, &strict).is_err());
}

const NOT_FINITE: &str = "RobotFromURDF: the robot is not finite (an origin, a mass or an inertia too large to represent)";

#[test]
fn a_robot_that_overflows_is_an_error() {
    let far = format!(
        r#"<robot name="r">
  <link name="a"/> <link name="b"/> <link name="c"/>
  <joint name="f" type="fixed"><parent link="a"/><child link="b"/><origin xyz="0 0 1.7e308"/></joint>
  <joint name="j" type="revolute"><parent link="b"/><child link="c"/><origin xyz="0 0 1.7e308"/>{LIMIT}</joint>
</robot>"#
    );
    assert_eq!(rejected(&far), NOT_FINITE);
    let heavy = format!(
        r#"<robot name="r">
  <link name="a"/> <link name="b">{m}</link> <link name="c">{m}</link>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/>{LIMIT}</joint>
  <joint name="f" type="fixed"><parent link="b"/><child link="c"/></joint>
</robot>"#,
        m = inertial("1.7e308", "1", "1", "1")
    );
    assert_eq!(rejected(&heavy), NOT_FINITE);
    // One of each is representable.
    let one = heavy.replace(
        "<joint name=\"f\" type=\"fixed\"><parent link=\"b\"/><child link=\"c\"/></joint>",
        "",
    );
    assert!(Robot::from_urdf(&one, Some("a"), Some("b")).is_ok());
}

/// A chain a — j — b with a side branch a — js — s; `js` is on line 9.
fn locked_robot(js_type: &str) -> String {
    format!(
        r#"<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <link name="s"/>
  <joint name="j" type="revolute">
    <parent link="a"/> <child link="b"/>
    {LIMIT}
  </joint>
  <joint name="js" type="{js_type}">
    <parent link="a"/> <child link="s"/>
    {LIMIT}
  </joint>
</robot>"#
    )
}

#[test]
fn locked_values_are_finite_and_within_the_limits() {
    let doc = locked_robot("revolute");
    let load = |v: f64| Robot::from_urdf_with(&doc, &UrdfOptions::new().tip("b").lock("js", v));
    assert!(load(1.0).is_ok());
    assert!(load(-1.0).is_ok());
    assert_eq!(
        load(1e160).unwrap_err().to_string(),
        "RobotFromURDF: <joint name=\"js\"> (line 9): the locked value 1e+160 is outside its limits [-1, 1]"
    );
    assert_eq!(
        load(-1.5).unwrap_err().to_string(),
        "RobotFromURDF: <joint name=\"js\"> (line 9): the locked value -1.5 is outside its limits [-1, 1]"
    );
    let e = load(f64::NAN).unwrap_err();
    assert_eq!(e.category(), "invalid_argument");
    assert!(
        e.to_string()
            .contains("<joint name=\"js\"> (line 9): the locked value nan is not finite"),
        "{e}"
    );
    // A continuous joint takes any finite value.
    let doc = locked_robot("continuous");
    let cont = |v: f64| Robot::from_urdf_with(&doc, &UrdfOptions::new().tip("b").lock("js", v));
    assert!(cont(1e160).is_ok());
    assert!(cont(f64::INFINITY).is_err());
    // A prismatic one is bounded like a revolute one.
    let doc = locked_robot("prismatic");
    let pri = |v: f64| Robot::from_urdf_with(&doc, &UrdfOptions::new().tip("b").lock("js", v));
    assert!(pri(0.5).is_ok());
    assert!(pri(2.0).is_err());
}

/// A fresh directory under the system's temporary directory.
fn tempdir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("mr-urdf-rules-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Runs `f` on another thread and fails the test if it does not return within 20 s (a
/// blocked open would otherwise hang the test forever).
fn promptly<T: Send + 'static>(f: impl FnOnce() -> T + Send + 'static) -> T {
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(f());
    });
    rx.recv_timeout(Duration::from_secs(20))
        .expect("the call blocked")
}

fn file_error(path: PathBuf) -> String {
    promptly(move || {
        let e = Robot::from_urdf_file(&path, None, None).unwrap_err();
        assert_eq!(e.category(), "invalid_argument");
        e.to_string()
    })
}

#[test]
fn only_regular_files_are_read() {
    let dir = tempdir("files");
    assert_eq!(
        file_error(dir.clone()),
        format!("RobotFromURDF: {} is not a regular file", dir.display())
    );
    assert_eq!(
        file_error("/dev/zero".into()),
        "RobotFromURDF: /dev/zero is not a regular file"
    );
    let fifo = dir.join("pipe.urdf");
    let ok = std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .unwrap();
    assert!(ok.success());
    assert_eq!(
        file_error(fifo.clone()),
        format!("RobotFromURDF: {} is not a regular file", fifo.display())
    );
    // A symbolic link is followed.
    let good = dir.join("good.urdf");
    std::fs::copy(urdf_dir().join("one_dof.urdf"), &good).unwrap();
    let link = dir.join("link.urdf");
    std::os::unix::fs::symlink(&good, &link).unwrap();
    assert!(Robot::from_urdf_file(&link, None, None).is_ok());
    let dangling = dir.join("dangling.urdf");
    std::os::unix::fs::symlink(dir.join("nowhere"), &dangling).unwrap();
    assert!(file_error(dangling).contains("cannot read"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_file_larger_than_64_mib_is_refused_before_reading() {
    let dir = tempdir("big");
    let big = dir.join("big.urdf");
    std::fs::File::create(&big)
        .unwrap()
        .set_len(8 << 30)
        .unwrap();
    assert_eq!(
        file_error(big.clone()),
        format!(
            "RobotFromURDF: {} is 8589934592 bytes, more than the limit of 67108864 (64 MiB)",
            big.display()
        )
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A small valid document with `extra` inside `<robot>` (after the links and joint).
fn with(extra: &str) -> String {
    format!(
        r#"<robot name="r">
  <link name="a"/> <link name="b"/>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/>{LIMIT}</joint>
  {extra}
</robot>"#
    )
}

#[test]
fn one_xml_grammar() {
    let bad: &[(&str, String)] = &[
        ("unknown entity", with("<gazebo>&x;</gazebo>")),
        ("raw < in an attribute", with("<gazebo a=\"1<2\"/>")),
        ("raw & in an attribute", with("<gazebo a=\"1&2\"/>")),
        ("two roots", format!("{}<robot/>", with(""))),
        ("a NUL", with("<gazebo>\u{0}</gazebo>")),
        ("text after a NUL", format!("{}\u{0}trailing", with(""))),
        ("&#1;", with("<gazebo>&#1;</gazebo>")),
        ("U+0001 in text", with("<gazebo>\u{1}</gazebo>")),
        ("U+FFFE in text", with("<gazebo>\u{fffe}</gazebo>")),
        (
            "lower-case doctype",
            format!("<!doctype robot>{}", with("")),
        ),
        ("empty DOCTYPE", format!("<!DOCTYPE robot>{}", with(""))),
        (
            "DOCTYPE with a subset",
            format!("<!DOCTYPE robot [<!ENTITY e \"x\">]>{}", with("")),
        ),
        ("DOCTYPE inside an element", with("<!DOCTYPE robot>")),
        ("undeclared prefix", with("<x:link name=\"c\"/>")),
        ("undeclared attribute prefix", with("<gazebo x:a=\"1\"/>")),
        // Found by fuzz_robot_diff: roxmltree takes `xml<j` as a target.
        (
            "a processing instruction's target that is not a name",
            format!("<?xml<j version=\"1.0\"?>{}", with("")),
        ),
        ("a processing instruction without a target", with("<?   ?>")),
        // Found by make fuzz (fuzz_robot_diff): Namespaces in XML 1.0 wants a target with no
        // colon (roxmltree took `xml:` as one).
        (
            "a processing instruction's target with a colon",
            format!("<?xml: version=\"1.0\"?>{}", with("")),
        ),
        (
            "a processing instruction's target with a colon, inside",
            with("<?a:b x?>"),
        ),
        // Found by fuzz_robot_diff: roxmltree reads names that are not qualified names.
        (
            "an attribute name with a colon first",
            with("<gazebo :rpy=\"0 0 0\"/>"),
        ),
        ("an element name with a colon last", with("<gazebo:/>")),
        ("a name with two colons", with("<a:b:c xmlns:a=\"urn:a\"/>")),
    ];
    for (what, doc) in bad {
        let msg = rejected(doc);
        assert!(
            msg.starts_with("RobotFromURDF: not XML (line "),
            "{what}: {msg}"
        );
        assert!(!msg.contains('\n'), "{what}: {msg}");
    }
    let msg = rejected(&with("<gazebo>&x;</gazebo>"));
    assert!(
        msg.starts_with("RobotFromURDF: not XML (line 4): "),
        "{msg}"
    );

    let good: &[(&str, String)] = &[
        ("a processing instruction", with("<?pi x?>")),
        ("a comment", with("<!-- a comment -->")),
        (
            "CDATA",
            with("<gazebo><![CDATA[ <not> & markup ]]></gazebo>"),
        ),
        (
            "a declared-namespace link",
            with("<g:link xmlns:g=\"urn:x\" name=\"zzz\"/><g:joint xmlns:g=\"urn:x\" name=\"j\"/>"),
        ),
        (
            "a character reference",
            with("<gazebo>&#x41;&amp;&lt;</gazebo>"),
        ),
    ];
    for (what, doc) in good {
        let r = Robot::from_urdf(doc, None, None).unwrap_or_else(|e| panic!("{what}: {e}"));
        assert_eq!(r.dof(), 1, "{what}");
    }
    // A default namespace puts every element in it: there is then no URDF <robot>.
    let msg = rejected(&with("").replacen("<robot ", "<robot xmlns=\"urn:x\" ", 1));
    assert!(
        msg.contains("root element is <{urn:x}robot name=\"r\"> (line 1), not <robot>"),
        "{msg}"
    );
    let msg = rejected("<g:robot xmlns:g=\"urn:x\"><link name=\"a\"/></g:robot>");
    assert!(
        msg.contains("root element is <g:robot> (line 1), not <robot>"),
        "{msg}"
    );
    // A namespaced element inside a joint is not its <limit>, <origin>, <parent>, ...
    let doc = format!(
        r#"<robot name="r" xmlns:g="urn:x">
  <link name="a"/> <link name="b"/>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/><g:origin xyz="0 0 1"/>{LIMIT}<g:limit lower="5" upper="1"/></joint>
</robot>"#
    );
    let r = Robot::from_urdf(&doc, None, None).unwrap();
    assert_eq!(r.m()[(2, 3)], 0.0);
    let doc = r#"<robot name="r" xmlns:g="urn:x">
  <link name="a"/> <link name="b"/>
  <joint name="j" type="revolute"><g:parent link="a"/><parent link="a"/><child link="b"/><g:limit/></joint>
</robot>"#;
    assert!(rejected(doc).contains("a revolute joint needs <limit>"));
    let doc = r#"<robot name="r" xmlns:g="urn:x"><g:link name="a"/></robot>"#;
    assert!(rejected(doc).contains("no <link>"));
}

#[test]
fn numbers_are_padded_with_xml_whitespace_only() {
    let doc = |xyz: &str| {
        format!(
            r#"<robot name="r">
  <link name="a"/> <link name="b"/>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/><origin xyz="{xyz}"/>
    <limit lower=" -1&#9;" upper="&#10;1&#13;" effort="1" velocity="1"/></joint>
</robot>"#
        )
    };
    assert!(Robot::from_urdf(&doc(" 0\t0\n1 "), None, None).is_ok());
    for pad in ['\u{a0}', '\u{2007}', '\u{3000}', '\u{85}'] {
        let msg = rejected(&doc(&format!("0 0 1{pad}")));
        assert!(msg.contains("is not a finite number"), "{pad:?}: {msg}");
        let lim = doc("0 0 1").replace("upper=\"&#10;1&#13;\"", &format!("upper=\"1{pad}\""));
        let msg = rejected(&lim);
        assert!(msg.contains("is not a finite number"), "{pad:?}: {msg}");
    }
}

#[test]
fn long_values_are_shortened_in_messages() {
    // A 50 MB attribute name given twice (roxmltree's own description quotes it) ...
    let huge = "n".repeat(50 << 20);
    let msg = rejected(&with(&format!("<gazebo {huge}=\"1\" {huge}=\"2\"/>")));
    assert!(msg.len() < 400, "{}", &msg[..400.min(msg.len())]);
    assert!(msg.contains(&format!("'{}...'", &huge[..64])), "{msg}");
    drop(huge);
    // ... and 1 MB values in every other kind of message that quotes the document.
    let long = "n".repeat(1 << 20);
    let short = format!("{}...", &long[..64]);
    let cases = [
        // An unknown link named in <child>.
        with("").replace("<child link=\"b\"/>", &format!("<child link=\"{long}\"/>")),
        // A number that is not one.
        with("").replace(
            LIMIT,
            &LIMIT.replace("upper=\"1\"", &format!("upper=\"{long}\"")),
        ),
        // An unknown joint type.
        with("").replace("type=\"revolute\"", &format!("type=\"{long}\"")),
        // The root element's name.
        format!("<{long}/>"),
        // A duplicated link name.
        with(&format!("<link name=\"{long}\"/><link name=\"{long}\"/>")),
        // The parser's own description of an unknown entity.
        with(&format!("<gazebo>&{long};</gazebo>")),
        // A very long attribute name, given twice.
        with(&format!("<gazebo {long}=\"1\" {long}=\"2\"/>")),
    ];
    for doc in &cases {
        let msg = rejected(doc);
        assert!(msg.len() < 400, "{}", &msg[..400.min(msg.len())]);
        assert!(msg.contains(&short), "{msg}");
    }
    // A value of exactly 64 characters is quoted whole.
    let n64 = "m".repeat(64);
    let msg =
        rejected(&with("").replace("<child link=\"b\"/>", &format!("<child link=\"{n64}\"/>")));
    assert!(msg.contains(&format!("\"{n64}\"")), "{msg}");
}

/// A serial chain of `n` revolute joints, link l0 to l{n}.
fn serial_chain(n: usize) -> String {
    let mut s = String::with_capacity(300 * n + 100);
    s.push_str("<robot name=\"long\">\n");
    for i in 0..=n {
        s.push_str(&format!(
            "<link name=\"l{i}\"><inertial><origin xyz=\"0 0 0.05\"/><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial></link>\n"
        ));
    }
    // Joints in reverse order, so that no by-position search is helped by the order.
    for i in (0..n).rev() {
        s.push_str(&format!(
            "<joint name=\"j{i}\" type=\"revolute\"><parent link=\"l{i}\"/><child link=\"l{}\"/><origin xyz=\"0 0 0.1\"/><axis xyz=\"0 1 0\"/>{LIMIT}</joint>\n",
            i + 1
        ));
    }
    s.push_str("</robot>\n");
    s
}

#[test]
fn a_chain_of_40000_joints_loads() {
    let n = 40_000;
    let doc = serial_chain(n);
    let r = Robot::from_urdf_with(
        &doc,
        &UrdfOptions::new()
            .base("l0")
            .tip(format!("l{n}"))
            .lock("j5", 0.0)
            .lock("j7", 0.0)
            .base("l10"),
    );
    // j5 and j7 lie above the base l10: not on the chain, not below the base.
    let r = r.unwrap();
    assert_eq!(r.dof(), n - 10);
    assert_eq!(r.joints()[0], "j10");
    assert_eq!(r.joints()[n - 11], format!("j{}", n - 1));
    let r = Robot::from_urdf(&doc, None, None).unwrap();
    assert_eq!(r.dof(), n);
    assert!((r.m()[(2, 3)] - 0.1 * n as f64).abs() < 1e-6);
}

#[test]
fn a_long_cycle_is_found() {
    let n = 40_000;
    let mut s = String::from("<robot name=\"ring\">\n<link name=\"root\"/><link name=\"x\"/>\n<joint name=\"r\" type=\"fixed\"><parent link=\"root\"/><child link=\"x\"/></joint>\n");
    for i in 0..n {
        s.push_str(&format!("<link name=\"c{i}\"/>\n"));
    }
    for i in 0..n {
        s.push_str(&format!(
            "<joint name=\"k{i}\" type=\"fixed\"><parent link=\"c{i}\"/><child link=\"c{}\"/></joint>\n",
            (i + 1) % n
        ));
    }
    s.push_str("</robot>\n");
    assert!(rejected(&s).contains("cycle through link"));
}

// ---- from_json -----------------------------------------------------------------------

fn fixture_robots() -> Vec<Robot> {
    let mut out = Vec::new();
    for e in std::fs::read_dir(urdf_dir()).unwrap() {
        let path = e.unwrap().path();
        if path.extension().and_then(|x| x.to_str()) != Some("urdf") {
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap();
        // As is: the fixtures hold a robot whose CAD inertias only that option loads.
        let as_is = UrdfOptions::new().inertia(InertiaCheck::AsIs);
        match Robot::from_urdf_with(&text, &as_is) {
            Ok(r) => out.push(r),
            Err(e) => {
                // Several leaves: one robot per leaf named in the message.
                let msg = e.to_string();
                assert!(
                    msg.contains("give the tip link"),
                    "{}: {msg}",
                    path.display()
                );
                let list = msg.split_once('(').unwrap().1.split_once(')').unwrap().0;
                // (A leaf behind a mimic joint is not a chain the importer cuts.)
                let before = out.len();
                for leaf in list.split(", ") {
                    let leaf = leaf.trim_matches('"');
                    if let Ok(r) = Robot::from_urdf(&text, None, Some(leaf)) {
                        out.push(r);
                    }
                }
                assert!(out.len() > before, "{}", path.display());
            }
        }
    }
    assert!(out.len() >= 10);
    out
}

#[test]
fn every_fixture_robot_round_trips_through_json() {
    for r in fixture_robots() {
        let back = Robot::from_json(&r.to_json()).unwrap_or_else(|e| panic!("{}: {e}", r.name()));
        assert_eq!(back, r);
    }
}

fn json_error(edit: &dyn Fn(&mut serde_json::Value)) -> String {
    let robot = Robot::from_urdf(
        &std::fs::read_to_string(urdf_dir().join("ur5_robot.urdf")).unwrap(),
        None,
        Some("tool0"),
    )
    .unwrap();
    let mut d: serde_json::Value = serde_json::from_str(&robot.to_json()).unwrap();
    edit(&mut d);
    let e = Robot::from_json(&d.to_string()).unwrap_err();
    assert_eq!(e.category(), "invalid_argument", "{e}");
    let msg = e.to_string();
    assert!(msg.starts_with("RobotFromJSON: "), "{msg}");
    msg
}

#[test]
fn from_json_checks_what_the_importer_guarantees() {
    let msg = json_error(&|d| {
        d["extra"] = serde_json::json!(1);
    });
    assert!(msg.contains("\"extra\""), "{msg}");
    let msg = json_error(&|d| {
        d.as_object_mut().unwrap().remove("g");
    });
    assert!(msg.contains("\"g\""), "{msg}");
    let msg = json_error(&|d| {
        d["lower"][1] = serde_json::json!(2.0);
        d["upper"][1] = serde_json::json!(1.0);
    });
    assert!(msg.contains("lower[1]"), "{msg}");
    let msg = json_error(&|d| d["velocity"][0] = serde_json::json!(-1.0));
    assert!(msg.contains("velocity[0]"), "{msg}");
    let msg = json_error(&|d| d["Glist"][2][3][3] = serde_json::json!(-5.0));
    assert!(msg.contains("Glist[2]"), "{msg}");
    let msg = json_error(&|d| {
        for k in 3..6 {
            d["Glist"][2][k][k] = serde_json::json!(-5.0);
        }
    });
    assert!(msg.contains("Glist[2]"), "{msg}");
    let msg = json_error(&|d| d["Glist"][0][0][1] = serde_json::json!(0.5));
    assert!(
        msg.contains("Glist[0]") && msg.contains("symmetric"),
        "{msg}"
    );
    let msg = json_error(&|d| d["M"] = serde_json::json!(vec![vec![0.0; 4]; 4]));
    assert!(msg.contains("\"M\"") && msg.contains("rigid"), "{msg}");
    let msg = json_error(&|d| d["Mlist"][3][0][0] = serde_json::json!(2.0));
    assert!(msg.contains("Mlist[3]"), "{msg}");
    let msg = json_error(&|d| d["Mlist"][3][3][0] = serde_json::json!(1.0));
    assert!(msg.contains("Mlist[3]"), "{msg}");
    // Huge entries whose products overflow (∞ − ∞ is NaN) are not rigid either.
    let msg = json_error(&|d| {
        for (i, j, x) in [(0, 0, 1e200), (0, 1, 1e200), (1, 0, 1e200), (1, 1, -1e200)] {
            d["Mlist"][2][i][j] = serde_json::json!(x);
        }
    });
    assert!(msg.contains("Mlist[2]"), "{msg}");
    let msg = json_error(&|d| {
        for (i, j, x) in [(0, 0, 1e200), (0, 1, 1e200), (1, 0, 1e200), (1, 1, -1e200)] {
            d["M"][i][j] = serde_json::json!(x);
        }
    });
    assert!(msg.contains("\"M\""), "{msg}");
    let msg = json_error(&|d| d["Blist"][3][2] = serde_json::json!(7.0));
    assert!(msg.contains("Blist"), "{msg}");
    let msg = json_error(&|d| d["Slist"][2][0] = serde_json::json!(2.0));
    assert!(msg.contains("Slist"), "{msg}");
    let msg = json_error(&|d| d["types"][0] = serde_json::json!("prismatic"));
    assert!(msg.contains("Slist"), "{msg}");
    // NaN is not JSON; a number too large for a double reads as infinity.
    let robot = Robot::from_urdf(
        &std::fs::read_to_string(urdf_dir().join("one_dof.urdf")).unwrap(),
        None,
        None,
    )
    .unwrap();
    let text = robot.to_json();
    let nan = text.replacen("-9.81", "NaN", 1);
    assert_eq!(
        Robot::from_json(&nan).unwrap_err().category(),
        "invalid_argument"
    );
    let inf = text.replacen("-9.81", "-1e999", 1);
    let e = Robot::from_json(&inf).unwrap_err();
    assert_eq!(e.category(), "invalid_argument");
    let msg = json_error(&|d| d["n"] = serde_json::json!(7));
    assert!(msg.contains("7"), "{msg}");
    let msg = json_error(&|d| d["joints"] = serde_json::json!(["a"]));
    assert!(msg.contains("joints"), "{msg}");
}

#[test]
fn the_inertia_check_is_scale_safe() {
    // Principal moments 0, 2e308 (not representable) and 1: the triangle inequality fails.
    let doc = |ixy: &str| {
        format!(
            r#"<robot name="r">
  <link name="a"/>
  <link name="b"><inertial><mass value="1"/><inertia ixx="1e308" ixy="{ixy}" ixz="0" iyy="1e308" iyz="0" izz="1"/></inertial></link>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/>{LIMIT}</joint>
</robot>"#
        )
    };
    let msg = rejected(&doc("1e308"));
    assert!(
        msg.contains("<link name=\"b\"> (line 3): inertia breaks the triangle inequality"),
        "{msg}"
    );
    let msg = rejected(&doc("-1.5e308"));
    assert!(
        msg.contains("<link name=\"b\"> (line 3): inertia is not positive semi-definite"),
        "{msg}"
    );
    // As written, it loads.
    let opts = UrdfOptions::new().inertia(InertiaCheck::AsIs);
    assert!(Robot::from_urdf_with(&doc("1e308"), &opts).is_ok());
}

/// A message about many roots or leaves names the first eight and counts the rest, in
/// both importers (the C++ test has the same document and message).
#[test]
fn many_leaves_are_named_by_the_first_eight() {
    let mut doc = String::from("<robot name=\"r\"><link name=\"base\"/>");
    for i in 0..20 {
        doc += &format!(
            "<link name=\"l{i}\"/><joint name=\"j{i}\" type=\"fixed\">\
             <parent link=\"base\"/><child link=\"l{i}\"/></joint>"
        );
    }
    doc += "</robot>";
    let e = rejected(&doc);
    assert!(
        e.ends_with(
            "has 20 leaves (\"l0\", \"l1\", \"l2\", \"l3\", \"l4\", \"l5\", \"l6\", \"l7\" and 12 more): \
             give the tip link"
        ),
        "{e}"
    );
}

/// The XML declaration is read as expat reads it (the C++ importer's checker; the C++ test
/// has the same lists): version, then optionally encoding and standalone, in that order.
#[test]
fn the_xml_declaration_is_read_as_expat_reads_it() {
    let body = "\n<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/>\
                <joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/>\
                </joint></robot>";
    for ok in [
        "<?xml version=\"1.0\"?>",
        "<?xml version='1.0' encoding='UTF-8'?>",
        "<?xml version=\"1.0\" encoding=\"utf-8\" standalone=\"yes\" ?>",
        "<?xml version = \"1.0\" standalone='no'?>",
        "<?xml version=\"2.0\"?>",
    ] {
        let doc = format!("{ok}{body}");
        assert!(Robot::from_urdf(&doc, None, None).is_ok(), "{ok}");
    }
    for bad in [
        "<?xml version=\",.0\"?>",
        "<?xml version=\"1:0\"?>",
        "<?xml?>",
        "<?xml encoding=\"UTF-8\"?>",
        "<?xml version=\"1.0\" standalone=\"maybe\"?>",
        "<?xml version=\"1.0\" standalone=\"yes\" encoding=\"UTF-8\"?>",
        "<?xml version=\"1.0\" encoding=\"-x\"?>",
        "<?xml version=\"1.0\"encoding=\"UTF-8\"?>",
        "<?xml version=\"1.0\" foo=\"x\"?>",
        "<?xml version=\"1.0'?>",
    ] {
        let doc = format!("{bad}{body}");
        assert_eq!(
            rejected(&doc),
            "RobotFromURDF: not XML (line 1): XML declaration not well-formed",
            "{bad}"
        );
    }
}
