//! The URDF importer: error messages for every malformed file, the JSON round trip, the
//! defaults and options, values computed by hand, and the UR5 against the capstone's
//! parameters. (The Pinocchio comparisons live in the conformance fixtures, fixtures/urdf/.)

use modern_robotics::{FKinSpace, JointType, Robot, UrdfOptions, URDF_MAX_DEPTH};
use nalgebra::{DVector, Matrix3, Matrix4, Rotation3, Vector3};
use std::path::PathBuf;

fn urdf_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../fixtures/robots/urdf")
}

fn read(name: &str) -> String {
    std::fs::read_to_string(urdf_dir().join(name)).unwrap()
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// What each malformed file's message must say (besides naming the function).
const MALFORMED: &[(&str, Option<&str>, Option<&str>, &str)] = &[
    (
        "base_not_found",
        Some("pedestal"),
        None,
        "base link \"pedestal\" not found",
    ),
    (
        "cad_inertia_strict",
        None,
        None,
        "inertia breaks the triangle inequality",
    ),
    ("cycle", None, None, "cycle through link"),
    (
        "duplicate_joint",
        None,
        None,
        "<joint name=\"j\"> (line 7): a second joint named \"j\"",
    ),
    (
        "duplicate_link",
        None,
        None,
        "<link name=\"b\"> (line 5): a second link named \"b\"",
    ),
    ("empty", None, None, "not XML"),
    ("entity_expansion", None, None, "not XML"),
    (
        "floating_on_path",
        None,
        None,
        "<joint name=\"j\"> (line 5): a floating joint",
    ),
    (
        "inertia_indefinite_products",
        None,
        None,
        "<link name=\"b\"> (line 4): inertia is not positive semi-definite",
    ),
    (
        "inertia_missing_entry",
        None,
        None,
        "<inertia> (line 4): attribute izz missing",
    ),
    (
        "inertia_not_psd",
        None,
        None,
        "<link name=\"b\"> (line 4): inertia is not positive semi-definite",
    ),
    ("inertia_triangle", None, None, "triangle inequality"),
    (
        "inertial_without_mass",
        None,
        None,
        "<inertial> has no <mass>",
    ),
    (
        "infinite_inertia",
        None,
        None,
        "ixx=\"inf\" is not a finite number",
    ),
    (
        "infinite_upper",
        None,
        None,
        "upper=\"inf\" is not a finite number",
    ),
    (
        "joint_without_child",
        None,
        None,
        "<joint name=\"j\"> (line 5): no <child>",
    ),
    ("limit_without_effort", None, None, "<limit> has no effort"),
    (
        "limit_without_velocity",
        None,
        None,
        "<limit> has no velocity",
    ),
    (
        "link_without_name",
        None,
        None,
        "<link> (line 4): attribute name missing",
    ),
    (
        "lower_above_upper",
        None,
        None,
        "lower=1e+300 is above upper=-1e+300",
    ),
    ("masses_overflow", None, None, "the robot is not finite"),
    (
        "mimic_on_path",
        None,
        None,
        "<joint name=\"j2\"> (line 7): a mimic joint",
    ),
    (
        "nan_mass",
        None,
        None,
        "value=\"nan\" is not a finite number",
    ),
    (
        "nan_rpy",
        None,
        None,
        "rpy=\"0 NaN 0\": \"NaN\" is not a finite number",
    ),
    (
        "negative_mass",
        None,
        None,
        "<link name=\"b\"> (line 4): negative mass -1",
    ),
    ("negative_velocity", None, None, "velocity=-2 is negative"),
    (
        "nest_65_deep",
        None,
        None,
        "the elements nest 65 deep, more than the limit of 64",
    ),
    ("no_links", None, None, "no <link>"),
    (
        "no_robot_root",
        None,
        None,
        "<model name=\"bad\"> (line 2), not <robot>",
    ),
    (
        "non_number_xyz",
        None,
        None,
        "\"zero\" is not a finite number",
    ),
    ("not_xml", None, None, "not XML"),
    (
        "number_padded_figure_space",
        None,
        None,
        "attribute effort=\"1 \" is not a finite number",
    ),
    (
        "number_padded_nbsp",
        None,
        None,
        "attribute lower=\" -1\" is not a finite number",
    ),
    ("origins_overflow", None, None, "the robot is not finite"),
    ("planar_on_path", None, None, "a planar joint on the chain"),
    (
        "prismatic_without_limit",
        None,
        None,
        "a prismatic joint needs <limit>",
    ),
    (
        "revolute_without_limit",
        None,
        None,
        "a revolute joint needs <limit>",
    ),
    (
        "several_leaves",
        None,
        None,
        "2 leaves (\"b\", \"c\"): give the tip link",
    ),
    ("several_roots", None, None, "roots \"a\", \"c\""),
    ("tip_is_base", None, None, "is the base link"),
    (
        "tip_not_below_base",
        Some("b"),
        Some("c"),
        "tip link \"c\" is not below base link \"b\"",
    ),
    (
        "tip_not_found",
        None,
        Some("hand"),
        "tip link \"hand\" not found",
    ),
    ("truncated", None, None, "not XML"),
    (
        "two_parents",
        None,
        None,
        "link \"c\" has two parents: joints \"j2\" and \"j3\"",
    ),
    (
        "unknown_child",
        None,
        None,
        "unknown link \"nowhere\" in <child>",
    ),
    (
        "unknown_joint_type",
        None,
        None,
        "unknown joint type \"hinge\"",
    ),
    (
        "unknown_parent",
        None,
        None,
        "unknown link \"nowhere\" in <parent>",
    ),
    ("xml_char_ref_1", None, None, "not XML (line 4)"),
    (
        "xml_control_character",
        None,
        None,
        "not XML (line 3): the character U+0001 is not allowed",
    ),
    (
        "xml_doctype_inside_element",
        None,
        None,
        "not XML (line 3): a document type declaration",
    ),
    (
        "xml_doctype_lowercase",
        None,
        None,
        "not XML (line 2): a document type declaration",
    ),
    (
        "xml_nul_character",
        None,
        None,
        "not XML (line 3): the character U+0000 is not allowed",
    ),
    ("xml_raw_amp_in_attribute", None, None, "not XML (line 4)"),
    ("xml_raw_lt_in_attribute", None, None, "not XML (line 4)"),
    ("xml_two_roots", None, None, "not XML (line 12)"),
    ("xml_unclosed_comment", None, None, "not XML"),
    (
        "xml_undeclared_prefix",
        None,
        None,
        "not XML (line 3): an unknown namespace prefix 'x'",
    ),
    (
        "xml_unknown_entity",
        None,
        None,
        "not XML (line 3): unknown entity reference 'x'",
    ),
    ("xyz_two_numbers", None, None, "must hold 3 numbers (has 2)"),
    ("zero_axis", None, None, "the joint axis is zero"),
];

#[test]
fn every_malformed_file_is_rejected_naming_what_is_wrong() {
    let mut files: Vec<String> = std::fs::read_dir(urdf_dir().join("malformed"))
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .filter(|f| f.ends_with(".urdf"))
        .collect();
    files.sort();
    assert!(files.len() >= 30);
    let listed: Vec<String> = MALFORMED.iter().map(|m| format!("{}.urdf", m.0)).collect();
    assert_eq!(files, listed, "every malformed file has an entry here");
    for (stem, base, tip, want) in MALFORMED {
        let text = read(&format!("malformed/{stem}.urdf"));
        let e = Robot::from_urdf(&text, *base, *tip).expect_err(stem);
        assert_eq!(e.category(), "invalid_argument", "{stem}");
        let msg = e.to_string();
        assert!(msg.starts_with("RobotFromURDF: "), "{stem}: {msg}");
        assert!(msg.contains(want), "{stem}: {msg:?} lacks {want:?}");
        assert!(!msg.contains('\n'), "{stem}: one line: {msg:?}");
    }
}

#[test]
fn missing_file_is_an_error() {
    let e = Robot::from_urdf_file(urdf_dir().join("no_such.urdf"), None, None).unwrap_err();
    assert_eq!(e.category(), "invalid_argument");
    assert!(e.to_string().contains("no_such.urdf"));
}

#[test]
fn json_round_trip_is_exact_and_has_the_documented_keys() {
    for (file, tip) in [
        ("ur5_robot.urdf", Some("tool0")),
        ("panda.urdf", Some("panda_hand_tcp")),
        ("continuous.urdf", None),
        ("one_dof.urdf", None),
    ] {
        let robot = Robot::from_urdf(&read(file), None, tip).unwrap();
        let text = robot.to_json();
        let doc: serde_json::Value = serde_json::from_str(&text).unwrap();
        let mut keys: Vec<&str> = doc
            .as_object()
            .unwrap()
            .keys()
            .map(|k| k.as_str())
            .collect();
        keys.sort();
        assert_eq!(
            keys,
            [
                "Blist", "Glist", "M", "Mlist", "Slist", "base", "effort", "g", "joints", "lower",
                "n", "name", "tip", "types", "upper", "velocity"
            ]
        );
        assert_eq!(doc["g"], serde_json::json!([0.0, 0.0, -9.81]));
        let back = Robot::from_json(&text).unwrap();
        assert_eq!(back, robot, "{file}");
    }
}

#[test]
fn json_errors() {
    let robot = Robot::from_urdf(&read("one_dof.urdf"), None, None).unwrap();
    let good: serde_json::Value = serde_json::from_str(&robot.to_json()).unwrap();
    let bad = |edit: &dyn Fn(&mut serde_json::Value)| {
        let mut d = good.clone();
        edit(&mut d);
        Robot::from_json(&d.to_string()).unwrap_err()
    };
    assert_eq!(
        Robot::from_json("{").unwrap_err().category(),
        "invalid_argument"
    );
    let e = bad(&|d| {
        d.as_object_mut().unwrap().remove("Glist");
    });
    assert_eq!(e.to_string(), "RobotFromJSON: key \"Glist\" missing");
    let e = bad(&|d| d["n"] = serde_json::json!(2));
    assert_eq!(e.category(), "invalid_argument");
    let e = bad(&|d| d["types"] = serde_json::json!(["hinge"]));
    assert!(e.to_string().contains("types[0] = \"hinge\""));
    let e = bad(&|d| d["M"][0][0] = serde_json::json!("x"));
    assert!(e.to_string().contains("\"M\"[0][0] is not a finite number"));
    let e = bad(&|d| d["Mlist"] = serde_json::json!([]));
    assert_eq!(e.category(), "invalid_argument");
}

#[test]
fn one_dof_by_hand() {
    // pivot: origin (0, 0, 1) with yaw 0.3, axis x; rod's centre of mass at (0, 0, -0.4) in
    // the rod frame, its inertia diag(0.064, 0.064, 0.001) in a frame rolled by 0.1.
    let r = Robot::from_urdf(&read("one_dof.urdf"), None, None).unwrap();
    assert_eq!(r.name(), "one_dof");
    assert_eq!((r.base(), r.tip()), ("base", "bob"));
    assert_eq!(r.joints(), ["pivot"]);
    assert_eq!(r.types(), [JointType::Revolute]);
    assert_eq!(r.lower(), [Some(-2.5)]);
    assert_eq!(r.upper(), [Some(2.8)]);
    assert_eq!(r.velocity(), [Some(5.0)]);
    assert_eq!(r.effort(), [Some(20.0)]);
    let (s, c) = 0.3_f64.sin_cos();
    // S = [ω; q × ω] with ω = Rz(0.3) x̂ and q = (0, 0, 1).
    let want_s = [c, s, 0.0, -s, c, 0.0];
    assert!(max_diff(r.slist().as_slice(), &want_s) < 1e-15);
    let rz = Rotation3::from_axis_angle(&Vector3::z_axis(), 0.3).into_inner();
    let mut m = Matrix4::identity();
    m.fixed_view_mut::<3, 3>(0, 0).copy_from(&rz);
    m[(2, 3)] = 0.2;
    assert!(max_diff(r.m().as_slice(), m.as_slice()) < 1e-15);
    let mut m1 = m;
    m1[(2, 3)] = 0.6;
    assert!(max_diff(r.mlist()[0].as_slice(), m1.as_slice()) < 1e-15);
    // The tip (bob) is 0.4 below the centre of mass, axes unchanged.
    let mut m2 = Matrix4::identity();
    m2[(2, 3)] = -0.4;
    assert!(max_diff(r.mlist()[1].as_slice(), m2.as_slice()) < 1e-15);
    let rx = Rotation3::from_axis_angle(&Vector3::x_axis(), 0.1).into_inner();
    let i = rx * Matrix3::from_diagonal(&Vector3::new(0.064, 0.064, 0.001)) * rx.transpose();
    let g = &r.glist()[0];
    assert!(
        max_diff(
            g.fixed_view::<3, 3>(0, 0).clone_owned().as_slice(),
            i.as_slice()
        ) < 1e-15
    );
    assert!(
        max_diff(
            g.fixed_view::<3, 3>(3, 3).clone_owned().as_slice(),
            (Matrix3::identity() * 1.2).as_slice()
        ) < 1e-15
    );
    assert_eq!(
        g.fixed_view::<3, 3>(0, 3)
            .iter()
            .fold(0.0, |a: f64, x| a.max(x.abs())),
        0.0
    );
    // The Model and the free functions agree.
    let model = r.model().unwrap();
    let q = [0.7];
    let t1 = model.fkin_space(&q).unwrap();
    let t2 = FKinSpace(r.m(), r.slist(), &DVector::from_column_slice(&q)).unwrap();
    assert!(max_diff(t1.as_slice(), t2.as_slice()) < 1e-14);
}

#[test]
fn fixed_child_mass_is_lumped_with_the_parallel_axis_theorem() {
    // One joint; link "a" (2 kg at (0.1, 0, 0)) carries, through a fixed joint at
    // (0.3, 0, 0) rotated by 90° about z, link "b" (1 kg at (0, 0.1, 0) in b's frame,
    // inertia diag(1, 2, 3)·1e-3 in b's frame). In a's frame b's mass sits at (0.2, 0, 0)
    // and its inertia is diag(2, 1, 3)·1e-3; the centre of mass is at x = 0.4/3.
    let text = r#"<robot name="lump">
      <link name="base"/>
      <link name="a"><inertial><origin xyz="0.1 0 0"/><mass value="2"/>
        <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
      <link name="b"><inertial><origin xyz="0 0.1 0"/><mass value="1"/>
        <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.003"/></inertial></link>
      <joint name="j" type="continuous"><parent link="base"/><child link="a"/>
        <axis xyz="0 0 1"/></joint>
      <joint name="f" type="fixed"><parent link="a"/><child link="b"/>
        <origin xyz="0.3 0 0" rpy="0 0 1.5707963267948966"/></joint>
    </robot>"#;
    let r = Robot::from_urdf(text, None, None).unwrap();
    assert_eq!(r.types(), [JointType::Continuous]);
    assert_eq!(r.lower(), [None]);
    assert_eq!(r.effort(), [None]);
    let c = 0.4 / 3.0;
    assert!((r.mlist()[0][(0, 3)] - c).abs() < 1e-15);
    let (d1, d2) = (0.1 - c, 0.2 - c);
    let want = Matrix3::from_diagonal(&Vector3::new(
        0.001 + 0.002,
        0.001 + 0.001 + 2.0 * d1 * d1 + d2 * d2,
        0.001 + 0.003 + 2.0 * d1 * d1 + d2 * d2,
    ));
    let g = r.glist()[0];
    let got = g.fixed_view::<3, 3>(0, 0).clone_owned();
    assert!(max_diff(got.as_slice(), want.as_slice()) < 1e-15, "{got}");
    assert_eq!(g[(3, 3)], 3.0);
}

#[test]
fn locked_side_joint_equals_a_fixed_joint_at_that_angle() {
    // Holding branched.urdf's left_elbow (axis z) at 0.5 rad is the same robot as making it
    // a fixed joint whose origin is turned by 0.5 rad about z.
    let text = read("branched.urdf");
    let opts = UrdfOptions::new().tip("right_tcp").lock("left_elbow", 0.5);
    let locked = Robot::from_urdf_with(&text, &opts).unwrap();
    let fixed_text = text.replace(
        "<joint name=\"left_elbow\" type=\"revolute\">\n    <parent link=\"left_upper\"/>\n    <child link=\"left_lower\"/>\n    <origin xyz=\"0 0.3 0\"/>",
        "<joint name=\"left_elbow\" type=\"fixed\">\n    <parent link=\"left_upper\"/>\n    <child link=\"left_lower\"/>\n    <origin xyz=\"0 0.3 0\" rpy=\"0 0 0.5\"/>",
    );
    assert_ne!(fixed_text, text);
    let fixed = Robot::from_urdf(&fixed_text, None, Some("right_tcp")).unwrap();
    let at_zero = Robot::from_urdf(&text, None, Some("right_tcp")).unwrap();
    for k in 0..locked.dof() {
        let (a, b) = (locked.glist()[k].as_slice(), fixed.glist()[k].as_slice());
        assert!(max_diff(a, b) < 1e-15);
    }
    // The torso body carries the left arm, so locking it elsewhere changes that inertia.
    assert!(max_diff(locked.glist()[0].as_slice(), at_zero.glist()[0].as_slice()) > 1e-4);

    for (opts, want) in [
        (
            UrdfOptions::new().tip("right_tcp").lock("nope", 1.0),
            "locked joint \"nope\" not found",
        ),
        (
            UrdfOptions::new().tip("right_tcp").lock("waist", 1.0),
            "is on the chain",
        ),
        (
            UrdfOptions::new()
                .tip("right_tcp")
                .lock("camera_mount", 1.0),
            "other than 0",
        ),
        (
            UrdfOptions::new()
                .tip("right_tcp")
                .lock("left_elbow", f64::NAN),
            "not finite",
        ),
    ] {
        let e = Robot::from_urdf_with(&text, &opts).unwrap_err();
        assert!(e.to_string().contains(want), "{e}");
    }
}

#[test]
fn defaults_and_explicit_base() {
    let text = read("branched.urdf");
    let e = Robot::from_urdf(&text, None, None).unwrap_err();
    assert!(e.to_string().contains("leaves"), "{e}");
    // Base "torso": the waist is no longer part of the chain.
    let r = Robot::from_urdf(&text, Some("torso"), Some("right_tcp")).unwrap();
    assert_eq!(r.joints(), ["right_shoulder", "right_elbow", "right_wrist"]);
    assert_eq!(r.base(), "torso");
    let full = Robot::from_urdf(&text, None, Some("right_tcp")).unwrap();
    // The arm's last two inertias do not depend on where the chain starts.
    for k in 1..3 {
        assert!(max_diff(r.glist()[k].as_slice(), full.glist()[k + 1].as_slice()) < 1e-15);
    }
    // Not-XML errors carry the parser's position.
    let e = Robot::from_urdf("<robot>\n<link name='a'>\n</robot>", None, None).unwrap_err();
    assert!(e.to_string().contains("not XML"), "{e}");
}

#[test]
fn ur5_agrees_with_the_capstone_parameters() {
    // fixtures/robots/ur5.json holds the Modern Robotics capstone's UR5; the URDF's
    // base_link → tool0 chain is the same robot up to the URDF's rounded π/2 (1.57079632679).
    let r = Robot::from_urdf(&read("ur5_robot.urdf"), Some("base_link"), Some("tool0")).unwrap();
    let capstone: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(urdf_dir().join("../ur5.json")).unwrap())
            .unwrap();
    let flat = |v: &serde_json::Value| -> Vec<f64> {
        fn go(v: &serde_json::Value, out: &mut Vec<f64>) {
            match v {
                serde_json::Value::Array(a) => a.iter().for_each(|x| go(x, out)),
                x => out.push(x.as_f64().unwrap()),
            }
        }
        let mut out = Vec::new();
        go(v, &mut out);
        out
    };
    let row_major = |m: &nalgebra::DMatrix<f64>| m.transpose().as_slice().to_vec();
    let m4 = |m: &Matrix4<f64>| m.transpose().as_slice().to_vec();
    assert!(max_diff(&m4(r.m()), &flat(&capstone["M"])) < 1e-10);
    assert!(max_diff(&row_major(r.slist()), &flat(&capstone["Slist"])) < 1e-10);
    let ml: Vec<f64> = r.mlist().iter().flat_map(m4).collect();
    assert!(max_diff(&ml, &flat(&capstone["Mlist"])) < 1e-10);
    let gl: Vec<f64> = r
        .glist()
        .iter()
        .flat_map(|g| g.transpose().as_slice().to_vec())
        .collect();
    assert!(max_diff(&gl, &flat(&capstone["Glist"])) < 1e-12);
}

/// one_dof.urdf with `<x>` nested inside `<robot>` so that the deepest element is at
/// `depth` (`<robot>` is depth 1).
fn nested(depth: usize) -> String {
    let open = "<x>".repeat(depth - 1);
    let close = "</x>".repeat(depth - 1);
    read("one_dof.urdf").replace("</robot>", &format!("{open}{close}</robot>"))
}

/// Runs `f` on a thread with a 256 KiB stack (roxmltree needs ~6 KiB per level in a debug
/// build, so a recursive parse of 30000 levels would overflow it many times over).
fn on_small_stack<T: Send + 'static>(f: impl FnOnce() -> T + Send + 'static) -> T {
    std::thread::Builder::new()
        .stack_size(256 * 1024)
        .spawn(f)
        .unwrap()
        .join()
        .unwrap()
}

#[test]
fn nesting_up_to_the_depth_limit_is_accepted() {
    assert_eq!(URDF_MAX_DEPTH, 64);
    let r = Robot::from_urdf(&nested(URDF_MAX_DEPTH), None, None).unwrap();
    let want = Robot::from_urdf(&read("one_dof.urdf"), None, None).unwrap();
    assert_eq!(r, want);
    // Only nesting counts: many siblings, empty elements, and markup inside comments, CDATA,
    // processing instructions and quoted attribute values are not levels.
    let noise = format!(
        "{}<!-- {} --><y a=\"x>\" b='/>'><![CDATA[{}]]></y>",
        "<e/><e></e>".repeat(1000),
        "<x>".repeat(1000),
        "<x>".repeat(1000)
    );
    // (The processing instruction among the leading declarations: tinyxml2 takes it only
    // there.)
    let text = nested(URDF_MAX_DEPTH - 1)
        .replace("</robot>", &format!("{noise}</robot>"))
        .replacen("?>", "?><?pi <x> ?>", 1);
    assert_eq!(Robot::from_urdf(&text, None, None).unwrap(), want);
}

#[test]
fn nesting_deeper_than_the_limit_is_rejected_without_recursing() {
    for depth in [URDF_MAX_DEPTH + 1, 5_000, 30_000] {
        let text = nested(depth);
        let e = on_small_stack(move || Robot::from_urdf(&text, None, None).unwrap_err());
        assert_eq!(e.category(), "invalid_argument", "{depth}");
        let msg = e.to_string();
        assert_eq!(
            msg,
            "RobotFromURDF: <x> (line 25): the elements nest 65 deep, more than the limit of 64",
            "{depth}"
        );
    }
    // The brief's document: nothing but a link and 30000 levels.
    let text = format!(
        "<robot name=\"r\"><link name=\"a\"/>{}{}</robot>",
        "<x>".repeat(30_000),
        "</x>".repeat(30_000)
    );
    let e = on_small_stack(move || Robot::from_urdf(&text, None, None).unwrap_err());
    assert!(e.to_string().contains("(line 1)"), "{e}");
    assert!(e.to_string().contains("limit of 64"), "{e}");
    // A "/>" inside a quoted attribute value does not make the element empty.
    let text = nested(URDF_MAX_DEPTH).replace("<x></x>", "<x><x a=\"/>\" b='/>'></x></x>");
    let e = Robot::from_urdf(&text, None, None).unwrap_err();
    assert!(
        e.to_string()
            .contains("<x> (line 25): the elements nest 65 deep"),
        "{e}"
    );
    // The line is that of the first element too deep, its name as written.
    let text = format!(
        "<robot name=\"r\">\n{}\n<deep attr=\"v\">\n",
        "<x>".repeat(URDF_MAX_DEPTH - 1)
    );
    let e = Robot::from_urdf(&text, None, None).unwrap_err();
    assert!(
        e.to_string()
            .contains("<deep> (line 3): the elements nest 65 deep"),
        "{e}"
    );
}

#[test]
fn joint_axis_is_normalised_scale_safely() {
    let base = read("one_dof.urdf");
    let want = Robot::from_urdf(&base, None, None).unwrap();
    for xyz in [
        "1e200 0 0",
        "1e-200 0 0",
        "5e-324 0 0",
        "1.7976931348623157e308 0 0",
    ] {
        let text = base.replace("<axis xyz=\"1 0 0\"/>", &format!("<axis xyz=\"{xyz}\"/>"));
        let r = Robot::from_urdf(&text, None, None).unwrap_or_else(|e| panic!("{xyz}: {e}"));
        assert_eq!(r.slist(), want.slist(), "{xyz}");
        assert_eq!(r, want, "{xyz}");
    }
    // Large and tiny axes off a coordinate direction normalise like (3, 4, 0).
    let unit = |xyz: &str| {
        let text = base.replace("<axis xyz=\"1 0 0\"/>", &format!("<axis xyz=\"{xyz}\"/>"));
        Robot::from_urdf(&text, None, None).unwrap().slist().clone()
    };
    let ref34 = unit("3 4 0");
    for xyz in ["3e300 4e300 0", "3e-320 4e-320 0"] {
        assert!(
            max_diff(unit(xyz).as_slice(), ref34.as_slice()) < 1e-15,
            "{xyz}"
        );
    }
    // Only an axis whose every component is exactly 0 is zero.
    for xyz in ["0 0 0", "-0 0 -0"] {
        let text = base.replace("<axis xyz=\"1 0 0\"/>", &format!("<axis xyz=\"{xyz}\"/>"));
        let e = Robot::from_urdf(&text, None, None).unwrap_err();
        assert_eq!(e.category(), "invalid_argument");
        assert!(e.to_string().contains("the joint axis is zero"), "{e}");
    }
}
