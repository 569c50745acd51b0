//! The URDF importer: XML (roxmltree) → link tree → the chain from base to tip in Modern
//! Robotics form.
//!
//! The work is in three passes, and nothing is returned until all three succeed:
//! 1. read every `<link>` and `<joint>` child of `<robot>`, checking each attribute;
//! 2. build the tree (one parent per link, no cycle), pick base and tip, find the path;
//! 3. place every link below the base at the home configuration (chain joints at 0, side
//!    branches at their locked values), assign each link to the chain body it moves with,
//!    and sum the inertias of each body about its centre of mass.

use super::{JointType, Robot, URDF_GRAVITY};
use crate::error::{Error, Result};
use crate::rigid_body::{adjoint, rp_to_trans, trans_inv};
use crate::spatial::unit;
use nalgebra::{DMatrix, Matrix3, Matrix4, Matrix6, SymmetricEigen, Vector3, Vector6};

/// The function name carried by every import error.
pub(crate) const FUNCTION: &str = "RobotFromURDF";

/// The deepest element nesting a URDF document may have (`<robot>` is depth 1, a
/// `<link>` 2, its `<visual>` 3, …; real URDFs stay below 10). Deeper documents are
/// `invalid_argument` before any XML parser sees them (`docs/SPEC.md` §8 rule 8): roxmltree
/// (like tinyxml2) parses elements recursively, so an unbounded depth overflows the
/// stack. At 64 levels roxmltree needs about 45 KiB of stack in a release build and 380 KiB
/// in a debug build; the C++ importer checks the same limit (tinyxml2's own is 100).
pub const URDF_MAX_DEPTH: usize = 64;

/// How to cut a chain out of a URDF tree: base and tip links, and the values at which the
/// joints off the chain are held.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct UrdfOptions {
    base: Option<String>,
    tip: Option<String>,
    locked: Vec<(String, f64)>,
}

impl UrdfOptions {
    /// Defaults: the root link as base, the single leaf below it as tip, every side-branch
    /// joint held at 0.
    pub fn new() -> UrdfOptions {
        UrdfOptions::default()
    }

    /// The base link (the space frame {0}).
    pub fn base(mut self, link: impl Into<String>) -> UrdfOptions {
        self.base = Some(link.into());
        self
    }

    /// The tip link (the end-effector frame of `M`).
    pub fn tip(mut self, link: impl Into<String>) -> UrdfOptions {
        self.tip = Some(link.into());
        self
    }

    /// Holds the side-branch joint `joint` at `value` (rad or m) instead of 0 when the
    /// inertia of its subtree is lumped into the chain.
    pub fn lock(mut self, joint: impl Into<String>, value: f64) -> UrdfOptions {
        self.locked.push((joint.into(), value));
        self
    }
}

/// The URDF joint types.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    Revolute,
    Continuous,
    Prismatic,
    Fixed,
    Floating,
    Planar,
}

impl Kind {
    fn movable(self) -> Option<JointType> {
        match self {
            Kind::Revolute => Some(JointType::Revolute),
            Kind::Continuous => Some(JointType::Continuous),
            Kind::Prismatic => Some(JointType::Prismatic),
            _ => None,
        }
    }
}

/// `<inertial>` of a link: pose of the centre-of-mass frame in the link frame, mass, inertia
/// about the centre of mass in that frame.
#[derive(Debug, Clone, Copy)]
struct Inertial {
    origin: Matrix4<f64>,
    mass: f64,
    inertia: Matrix3<f64>,
}

#[derive(Debug)]
struct Link<'a> {
    name: &'a str,
    at: At<'a>,
    inertial: Option<Inertial>,
    /// The joint whose child this link is.
    parent: Option<usize>,
    children: Vec<usize>,
}

#[derive(Debug)]
struct Joint<'a> {
    name: &'a str,
    at: At<'a>,
    kind: Kind,
    parent: usize,
    child: usize,
    origin: Matrix4<f64>,
    /// Unit axis in the joint frame (only for revolute, continuous, prismatic).
    axis: Vector3<f64>,
    mimic: bool,
    limit: Option<Limit>,
}

#[derive(Debug, Clone, Copy, Default)]
struct Limit {
    lower: f64,
    upper: f64,
    effort: Option<f64>,
    velocity: Option<f64>,
}

fn err(message: String) -> Error {
    Error::invalid(FUNCTION, message)
}

/// `<tag name="…"> (line L)`, the way every message names an element.
fn describe(doc: &roxmltree::Document<'_>, node: roxmltree::Node<'_, '_>) -> String {
    let line = doc.text_pos_at(node.range().start).row;
    match node.attribute("name") {
        Some(n) => format!("<{} name=\"{}\"> (line {line})", node.tag_name().name(), n),
        None => format!("<{}> (line {line})", node.tag_name().name()),
    }
}

/// An element, described (as [`describe`] does) only when a message needs it: describing
/// every element up front would cost a scan of the text per element.
#[derive(Clone, Copy)]
struct At<'a> {
    doc: &'a roxmltree::Document<'a>,
    node: roxmltree::Node<'a, 'a>,
}

impl core::fmt::Display for At<'_> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(&describe(self.doc, self.node))
    }
}

impl core::fmt::Debug for At<'_> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        core::fmt::Display::fmt(self, f)
    }
}

/// Element children of `node` called `tag`.
fn children<'a, 'i>(
    node: roxmltree::Node<'a, 'i>,
    tag: &'static str,
) -> impl Iterator<Item = roxmltree::Node<'a, 'i>> {
    node.children()
        .filter(move |c| c.is_element() && c.tag_name().name() == tag)
}

/// The one child `tag` of `node` (an error if there are several).
fn child<'a, 'i>(
    doc: &roxmltree::Document<'_>,
    node: roxmltree::Node<'a, 'i>,
    tag: &'static str,
) -> Result<Option<roxmltree::Node<'a, 'i>>> {
    let mut it = children(node, tag);
    let first = it.next();
    if let Some(second) = it.next() {
        return Err(err(format!(
            "{}: more than one <{tag}> ({})",
            describe(doc, node),
            describe(doc, second)
        )));
    }
    Ok(first)
}

/// A finite number.
fn number(
    doc: &roxmltree::Document<'_>,
    node: roxmltree::Node<'_, '_>,
    attr: &str,
    text: &str,
) -> Result<f64> {
    match text.trim().parse::<f64>() {
        Ok(x) if x.is_finite() => Ok(x),
        _ => Err(err(format!(
            "{}: attribute {attr}=\"{text}\" is not a finite number",
            describe(doc, node)
        ))),
    }
}

/// A required numeric attribute.
fn req_number(
    doc: &roxmltree::Document<'_>,
    node: roxmltree::Node<'_, '_>,
    attr: &str,
) -> Result<f64> {
    match node.attribute(attr) {
        Some(t) => number(doc, node, attr, t),
        None => Err(err(format!(
            "{}: attribute {attr} missing",
            describe(doc, node)
        ))),
    }
}

/// An optional numeric attribute.
fn opt_number(
    doc: &roxmltree::Document<'_>,
    node: roxmltree::Node<'_, '_>,
    attr: &str,
) -> Result<Option<f64>> {
    node.attribute(attr)
        .map(|t| number(doc, node, attr, t))
        .transpose()
}

/// Three numbers separated by white space (`xyz`, `rpy`); `default` when absent.
fn triple(
    doc: &roxmltree::Document<'_>,
    node: roxmltree::Node<'_, '_>,
    attr: &str,
    default: Vector3<f64>,
) -> Result<Vector3<f64>> {
    let Some(text) = node.attribute(attr) else {
        return Ok(default);
    };
    let mut v = Vector3::zeros();
    let mut count = 0;
    for (k, word) in text.split_ascii_whitespace().enumerate() {
        if k < 3 {
            v[k] = match word.parse::<f64>() {
                Ok(x) if x.is_finite() => x,
                _ => {
                    return Err(err(format!(
                        "{}: attribute {attr}=\"{text}\": \"{word}\" is not a finite number",
                        describe(doc, node)
                    )))
                }
            };
        }
        count += 1;
    }
    if count != 3 {
        return Err(err(format!(
            "{}: attribute {attr}=\"{text}\" must hold 3 numbers (has {count})",
            describe(doc, node)
        )));
    }
    Ok(v)
}

/// URDF's fixed-axis roll–pitch–yaw: `R = Rz(yaw) · Ry(pitch) · Rx(roll)`.
pub(crate) fn rpy_matrix(rpy: &Vector3<f64>) -> Matrix3<f64> {
    let (sr, cr) = rpy[0].sin_cos();
    let (sp, cp) = rpy[1].sin_cos();
    let (sy, cy) = rpy[2].sin_cos();
    Matrix3::new(
        cy * cp,
        cy * sp * sr - sy * cr,
        cy * sp * cr + sy * sr,
        sy * cp,
        sy * sp * sr + cy * cr,
        sy * sp * cr - cy * sr,
        -sp,
        cp * sr,
        cp * cr,
    )
}

/// `<origin xyz rpy>` as a transform (identity when the element is absent).
fn origin(doc: &roxmltree::Document<'_>, parent: roxmltree::Node<'_, '_>) -> Result<Matrix4<f64>> {
    match child(doc, parent, "origin")? {
        None => Ok(Matrix4::identity()),
        Some(o) => {
            let xyz = triple(doc, o, "xyz", Vector3::zeros())?;
            let rpy = triple(doc, o, "rpy", Vector3::zeros())?;
            Ok(rp_to_trans(&rpy_matrix(&rpy), &xyz))
        }
    }
}

/// Checks that an inertia about the centre of mass is symmetric positive semi-definite and
/// that its principal moments satisfy the triangle inequality (`λ₁ + λ₂ ≥ λ₃`), up to a
/// rounding allowance relative to its size.
fn check_inertia(what: impl Fn() -> String, i: &Matrix3<f64>) -> Result<()> {
    let scale = i.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
    let tol = 1e-9 * scale;
    let mut ev = SymmetricEigen::new(*i).eigenvalues;
    ev.as_mut_slice().sort_by(|a, b| a.total_cmp(b));
    if ev[0] < -tol {
        return Err(err(format!(
            "{}: inertia is not positive semi-definite (principal moments {:e}, {:e}, {:e})",
            what(),
            ev[0],
            ev[1],
            ev[2]
        )));
    }
    if ev[0] + ev[1] < ev[2] - tol {
        return Err(err(format!(
            "{}: inertia breaks the triangle inequality (principal moments {:e} + {:e} < {:e})",
            what(),
            ev[0],
            ev[1],
            ev[2]
        )));
    }
    Ok(())
}

fn read_inertial(
    doc: &roxmltree::Document<'_>,
    link: roxmltree::Node<'_, '_>,
) -> Result<Option<Inertial>> {
    let Some(node) = child(doc, link, "inertial")? else {
        return Ok(None);
    };
    let origin = origin(doc, node)?;
    let mass_node = child(doc, node, "mass")?
        .ok_or_else(|| err(format!("{}: <inertial> has no <mass>", describe(doc, link))))?;
    let mass = req_number(doc, mass_node, "value")?;
    if mass < 0.0 {
        return Err(err(format!(
            "{}: negative mass {mass}",
            describe(doc, link)
        )));
    }
    let inode = child(doc, node, "inertia")?.ok_or_else(|| {
        err(format!(
            "{}: <inertial> has no <inertia>",
            describe(doc, link)
        ))
    })?;
    let mut v = [0.0; 6];
    for (k, a) in ["ixx", "ixy", "ixz", "iyy", "iyz", "izz"]
        .iter()
        .enumerate()
    {
        v[k] = req_number(doc, inode, a)?;
    }
    let inertia = Matrix3::new(v[0], v[1], v[2], v[1], v[3], v[4], v[2], v[4], v[5]);
    check_inertia(|| describe(doc, link), &inertia)?;
    Ok(Some(Inertial {
        origin,
        mass,
        inertia,
    }))
}

/// The parsed document: links and joints with their tree links filled in.
struct Tree<'a> {
    name: String,
    links: Vec<Link<'a>>,
    joints: Vec<Joint<'a>>,
}

fn parse<'a>(doc: &'a roxmltree::Document<'a>) -> Result<Tree<'a>> {
    let root = doc.root_element();
    if root.tag_name().name() != "robot" {
        return Err(err(format!(
            "the document's root element is {}, not <robot>",
            describe(doc, root)
        )));
    }
    let name = root.attribute("name").unwrap_or("").to_owned();

    let mut links: Vec<Link<'a>> = Vec::new();
    let mut index = std::collections::HashMap::new();
    for node in children(root, "link") {
        let at = At { doc, node };
        let lname = node
            .attribute("name")
            .ok_or_else(|| err(format!("{at}: attribute name missing")))?;
        if index.insert(lname, links.len()).is_some() {
            return Err(err(format!("{at}: a second link named \"{lname}\"")));
        }
        links.push(Link {
            name: lname,
            inertial: read_inertial(doc, node)?,
            at,
            parent: None,
            children: Vec::new(),
        });
    }
    if links.is_empty() {
        return Err(err(format!("{}: no <link>", describe(doc, root))));
    }

    let mut joints: Vec<Joint<'a>> = Vec::new();
    let mut joint_names = std::collections::HashSet::new();
    for node in children(root, "joint") {
        let at = At { doc, node };
        let jname = node
            .attribute("name")
            .ok_or_else(|| err(format!("{at}: attribute name missing")))?;
        if !joint_names.insert(jname) {
            return Err(err(format!("{at}: a second joint named \"{jname}\"")));
        }
        let kind = match node.attribute("type") {
            Some("revolute") => Kind::Revolute,
            Some("continuous") => Kind::Continuous,
            Some("prismatic") => Kind::Prismatic,
            Some("fixed") => Kind::Fixed,
            Some("floating") => Kind::Floating,
            Some("planar") => Kind::Planar,
            Some(t) => return Err(err(format!("{at}: unknown joint type \"{t}\""))),
            None => return Err(err(format!("{at}: attribute type missing"))),
        };
        let end = |tag: &'static str| -> Result<usize> {
            let n = child(doc, node, tag)?.ok_or_else(|| err(format!("{at}: no <{tag}>")))?;
            let l = n
                .attribute("link")
                .ok_or_else(|| err(format!("{}: attribute link missing", describe(doc, n))))?;
            index.get(l).copied().ok_or_else(|| {
                err(format!(
                    "{}: unknown link \"{l}\" in <{tag}> of {at}",
                    describe(doc, n)
                ))
            })
        };
        let parent = end("parent")?;
        let child_link = end("child")?;
        let origin = origin(doc, node)?;
        let mut axis = Vector3::new(1.0, 0.0, 0.0);
        let mut limit = None;
        if kind.movable().is_some() || kind == Kind::Planar {
            if let Some(a) = child(doc, node, "axis")? {
                axis = triple(doc, a, "xyz", axis)?;
            }
            // Scale-safe (docs/SPEC.md §6 rule 3): `1e200 0 0` and `5e-324 0 0` are `1 0 0`;
            // only an axis whose every component is exactly 0 has no direction (each number
            // is checked finite, so no NaN reaches here).
            let raw = axis;
            if !unit(raw.as_slice(), axis.as_mut_slice()) {
                return Err(err(format!("{at}: the joint axis is zero")));
            }
        }
        if let Some(l) = child(doc, node, "limit")? {
            let lower = opt_number(doc, l, "lower")?.unwrap_or(0.0);
            let upper = opt_number(doc, l, "upper")?.unwrap_or(0.0);
            let effort = opt_number(doc, l, "effort")?;
            let velocity = opt_number(doc, l, "velocity")?;
            for (what, v) in [("effort", effort), ("velocity", velocity)] {
                if let Some(v) = v.filter(|v| *v < 0.0) {
                    return Err(err(format!("{at}: <limit> {what}={v} is negative")));
                }
            }
            if matches!(kind, Kind::Revolute | Kind::Prismatic) {
                if effort.is_none() || velocity.is_none() {
                    let what = if effort.is_none() {
                        "effort"
                    } else {
                        "velocity"
                    };
                    return Err(err(format!("{at}: <limit> has no {what}")));
                }
                if lower > upper {
                    return Err(err(format!(
                        "{at}: <limit> lower={lower} is above upper={upper}"
                    )));
                }
            }
            limit = Some(Limit {
                lower,
                upper,
                effort,
                velocity,
            });
        } else if matches!(kind, Kind::Revolute | Kind::Prismatic) {
            return Err(err(format!(
                "{at}: a {} joint needs <limit>",
                if kind == Kind::Revolute {
                    "revolute"
                } else {
                    "prismatic"
                }
            )));
        }
        let mimic = child(doc, node, "mimic")?.is_some();
        joints.push(Joint {
            name: jname,
            at,
            kind,
            parent,
            child: child_link,
            origin,
            axis,
            mimic,
            limit,
        });
    }

    for (j, joint) in joints.iter().enumerate() {
        let c = &mut links[joint.child];
        if let Some(p) = c.parent {
            return Err(err(format!(
                "link \"{}\" has two parents: joints \"{}\" and \"{}\" ({})",
                c.name, joints[p].name, joint.name, joint.at
            )));
        }
        c.parent = Some(j);
        links[joint.parent].children.push(j);
    }
    // Every link has at most one parent: a walk up from any link ends at a root within
    // `links.len()` steps unless the link sits on (or below) a cycle.
    for start in 0..links.len() {
        let mut l = start;
        let mut steps = 0;
        while let Some(j) = links[l].parent {
            l = joints[j].parent;
            steps += 1;
            if steps > links.len() {
                return Err(err(format!(
                    "the joints form a cycle through link \"{}\" ({})",
                    links[l].name, links[l].at
                )));
            }
        }
    }
    Ok(Tree {
        name,
        links,
        joints,
    })
}

fn find_link(tree: &Tree<'_>, name: &str, role: &str) -> Result<usize> {
    tree.links
        .iter()
        .position(|l| l.name == name)
        .ok_or_else(|| err(format!("{role} link \"{name}\" not found")))
}

fn names(tree: &Tree<'_>, list: &[usize]) -> String {
    list.iter()
        .map(|&l| format!("\"{}\"", tree.links[l].name))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The motion of a joint at value `q`, in its joint frame.
fn motion(kind: Kind, axis: &Vector3<f64>, q: f64) -> Matrix4<f64> {
    match kind {
        Kind::Revolute | Kind::Continuous => {
            let r = nalgebra::Rotation3::from_axis_angle(&nalgebra::Unit::new_unchecked(*axis), q);
            rp_to_trans(r.matrix(), &Vector3::zeros())
        }
        Kind::Prismatic => rp_to_trans(&Matrix3::identity(), &(axis * q)),
        _ => Matrix4::identity(),
    }
}

/// Rejects a document nested deeper than [`URDF_MAX_DEPTH`], in one pass over the bytes
/// without recursion, before roxmltree (which recurses once per level) parses it.
///
/// It tracks only what can change the depth: start tags (`<a …>` +1, `<a …/>` 0, quoted
/// attribute values skipped), end tags (−1), and comments, CDATA sections, processing
/// instructions and declarations (`<!…>`), which hold no elements. It never rejects a
/// document for anything else: whatever it misreads in a malformed document is then
/// roxmltree's error, and it never counts fewer levels than an XML parser nests.
fn check_depth(text: &str) -> Result<()> {
    let b = text.as_bytes();
    let find = |from: usize, pat: &[u8]| -> Option<usize> {
        b.get(from..)?
            .windows(pat.len())
            .position(|w| w == pat)
            .map(|k| from + k)
    };
    let (mut i, mut depth) = (0usize, 0usize);
    while let Some(k) = b[i..].iter().position(|&c| c == b'<') {
        let start = i + k;
        let rest = &b[start..];
        // The end of this markup: the index just past it, or the end of the text.
        let end = if rest.starts_with(b"<!--") {
            find(start + 4, b"-->").map(|e| e + 3)
        } else if rest.starts_with(b"<![CDATA[") {
            find(start + 9, b"]]>").map(|e| e + 3)
        } else if rest.starts_with(b"<?") {
            find(start + 2, b"?>").map(|e| e + 2)
        } else if rest.starts_with(b"<!") || rest.starts_with(b"</") {
            if rest[1] == b'/' {
                depth = depth.saturating_sub(1);
            }
            find(start + 2, b">").map(|e| e + 1)
        } else {
            // A start tag: up to the first '>' outside a quoted attribute value.
            let mut quote = None;
            let mut e = None;
            for (j, &c) in rest.iter().enumerate().skip(1) {
                match (quote, c) {
                    (Some(q), _) if c == q => quote = None,
                    (Some(_), _) => {}
                    (None, b'"' | b'\'') => quote = Some(c),
                    (None, b'>') => {
                        e = Some(start + j + 1);
                        break;
                    }
                    _ => {}
                }
            }
            let empty = e.is_some_and(|e| e >= 2 && b[e - 2] == b'/');
            if !empty {
                depth += 1;
                if depth > URDF_MAX_DEPTH {
                    let line = 1 + b[..start].iter().filter(|&&c| c == b'\n').count();
                    let name: String = text[start + 1..]
                        .chars()
                        .take_while(|c| !c.is_whitespace() && *c != '/' && *c != '>')
                        .take(64)
                        .collect();
                    return Err(err(format!(
                        "<{name}> (line {line}): the elements nest {depth} deep, more than \
                         the limit of {URDF_MAX_DEPTH}"
                    )));
                }
            }
            e
        };
        match end {
            Some(e) => i = e,
            None => break,
        }
    }
    Ok(())
}

pub(crate) fn import(text: &str, opts: &UrdfOptions) -> Result<Robot> {
    check_depth(text)?;
    let doc = roxmltree::Document::parse(text).map_err(|e| err(format!("not XML: {e}")))?;
    let tree = parse(&doc)?;
    let nl = tree.links.len();

    let base = match &opts.base {
        Some(b) => find_link(&tree, b, "base")?,
        None => {
            let roots: Vec<usize> = (0..nl)
                .filter(|&l| tree.links[l].parent.is_none())
                .collect();
            match roots.len() {
                1 => roots[0],
                _ => {
                    return Err(err(format!(
                        "the links form {} trees (roots {}): give the base link",
                        roots.len(),
                        names(&tree, &roots)
                    )))
                }
            }
        }
    };

    // Links below the base, in depth-first order (parents before children).
    let mut order = Vec::with_capacity(nl);
    let mut stack = vec![base];
    while let Some(l) = stack.pop() {
        order.push(l);
        for &j in tree.links[l].children.iter().rev() {
            stack.push(tree.joints[j].child);
        }
    }

    let tip = match &opts.tip {
        Some(t) => find_link(&tree, t, "tip")?,
        None => {
            let leaves: Vec<usize> = order
                .iter()
                .copied()
                .filter(|&l| tree.links[l].children.is_empty())
                .collect();
            if leaves.len() != 1 {
                return Err(err(format!(
                    "the tree below base \"{}\" has {} leaves ({}): give the tip link",
                    tree.links[base].name,
                    leaves.len(),
                    names(&tree, &leaves)
                )));
            }
            leaves[0]
        }
    };
    if tip == base {
        return Err(err(format!(
            "tip link \"{}\" is the base link: the chain needs a tip below the base",
            tree.links[tip].name
        )));
    }

    // The path, as the joints from the base to the tip.
    let mut on_path = vec![false; tree.joints.len()];
    let mut path = Vec::new();
    let mut l = tip;
    while l != base {
        match tree.links[l].parent {
            Some(j) => {
                on_path[j] = true;
                path.push(j);
                l = tree.joints[j].parent;
            }
            None => {
                return Err(err(format!(
                    "tip link \"{}\" is not below base link \"{}\"",
                    tree.links[tip].name, tree.links[base].name
                )))
            }
        }
    }
    path.reverse();
    for &j in &path {
        let joint = &tree.joints[j];
        match joint.kind {
            Kind::Floating | Kind::Planar => {
                return Err(err(format!(
                    "{}: a {} joint on the chain from \"{}\" to \"{}\" is not supported",
                    joint.at,
                    if joint.kind == Kind::Floating {
                        "floating"
                    } else {
                        "planar"
                    },
                    tree.links[base].name,
                    tree.links[tip].name
                )))
            }
            k if k.movable().is_some() && joint.mimic => {
                return Err(err(format!(
                    "{}: a mimic joint on the chain is not supported",
                    joint.at
                )))
            }
            _ => {}
        }
    }

    // Values of the locked side-branch joints.
    let mut q_locked = vec![0.0; tree.joints.len()];
    for (name, value) in &opts.locked {
        let j = tree
            .joints
            .iter()
            .position(|j| j.name == name)
            .ok_or_else(|| err(format!("locked joint \"{name}\" not found")))?;
        let joint = &tree.joints[j];
        if on_path[j] {
            return Err(err(format!(
                "{}: joint \"{name}\" is on the chain and cannot be locked",
                joint.at
            )));
        }
        if !value.is_finite() {
            return Err(err(format!(
                "locked joint \"{name}\": value {value} is not finite"
            )));
        }
        if joint.kind.movable().is_none() && *value != 0.0 {
            return Err(err(format!(
                "{}: only revolute, continuous and prismatic joints can be locked at a value other than 0",
                joint.at
            )));
        }
        q_locked[j] = *value;
    }

    // Home poses of every link below the base, and the chain body each link moves with
    // (0 = the base body, i = the body after the i-th movable chain joint).
    let mut pose = vec![Matrix4::identity(); nl];
    let mut body = vec![0usize; nl];
    let mut chain = Vec::new(); // movable chain joints, base to tip
    let mut joint_frame = Vec::new(); // their joint frames at home, in {0}
    for &l in &order {
        for &j in &tree.links[l].children {
            let joint = &tree.joints[j];
            let frame = pose[l] * joint.origin;
            let movable_on_path = on_path[j] && joint.kind.movable().is_some();
            let q = if on_path[j] { 0.0 } else { q_locked[j] };
            pose[joint.child] = frame * motion(joint.kind, &joint.axis, q);
            body[joint.child] = body[l];
            if movable_on_path {
                chain.push(j);
                joint_frame.push(frame);
            }
        }
    }
    // `order` visits parents before children, so the chain joints are already in path
    // order; rank[j] is joint j's index in the chain (usize::MAX off the chain).
    let mut rank = vec![usize::MAX; tree.joints.len()];
    for (k, &j) in chain.iter().enumerate() {
        rank[j] = k;
    }
    let pairs: Vec<(usize, Matrix4<f64>)> = chain.into_iter().zip(joint_frame).collect();
    let n = pairs.len();
    for &l in &order {
        for &j in &tree.links[l].children {
            let c = tree.joints[j].child;
            body[c] = body[l] + usize::from(rank[j] != usize::MAX);
        }
    }

    // Screw axes (Eq. 4.14) and M.
    let m = pose[tip];
    let mut slist = DMatrix::zeros(6, n);
    let mut joints = Vec::with_capacity(n);
    let mut types = Vec::with_capacity(n);
    let (mut lower, mut upper, mut velocity, mut effort) = (
        Vec::with_capacity(n),
        Vec::with_capacity(n),
        Vec::with_capacity(n),
        Vec::with_capacity(n),
    );
    for (i, (j, frame)) in pairs.iter().enumerate() {
        let joint = &tree.joints[*j];
        let r = frame.fixed_view::<3, 3>(0, 0);
        let p = frame.fixed_view::<3, 1>(0, 3).into_owned();
        let a = r * joint.axis;
        let s = match joint.kind {
            Kind::Prismatic => Vector6::new(0.0, 0.0, 0.0, a[0], a[1], a[2]),
            _ => {
                let v = p.cross(&a);
                Vector6::new(a[0], a[1], a[2], v[0], v[1], v[2])
            }
        };
        slist.set_column(i, &s);
        let ty = joint
            .kind
            .movable()
            .expect("only movable joints are in the chain");
        joints.push(joint.name.to_owned());
        types.push(ty);
        let lim = joint.limit.unwrap_or_default();
        if ty == JointType::Continuous {
            lower.push(None);
            upper.push(None);
        } else {
            lower.push(Some(lim.lower));
            upper.push(Some(lim.upper));
        }
        velocity.push(lim.velocity);
        effort.push(lim.effort);
    }
    // Eq. 4.16: Bᵢ = [Ad_{M⁻¹}] Sᵢ.
    let blist = DMatrix::from_column_slice(6, n, (adjoint(&trans_inv(&m)) * &slist).as_slice());

    // Each body's frame: the URDF frame of the child link of its joint.
    let body_frame: Vec<Matrix4<f64>> = pairs
        .iter()
        .map(|(j, _)| pose[tree.joints[*j].child])
        .collect();
    let mut mass = vec![0.0; n];
    let mut first = vec![Vector3::zeros(); n]; // Σ mₗ·cₗ in the body frame
    for &l in &order {
        let b = body[l];
        if b == 0 {
            continue;
        }
        if let Some(inr) = &tree.links[l].inertial {
            let t = trans_inv(&body_frame[b - 1]) * pose[l] * inr.origin;
            mass[b - 1] += inr.mass;
            first[b - 1] += inr.mass * t.fixed_view::<3, 1>(0, 3);
        }
    }
    let com: Vec<Vector3<f64>> = (0..n)
        .map(|i| {
            if mass[i] > 0.0 {
                first[i] / mass[i]
            } else {
                Vector3::zeros()
            }
        })
        .collect();
    let mut icom = vec![Matrix3::zeros(); n];
    for &l in &order {
        let b = body[l];
        if b == 0 {
            continue;
        }
        if let Some(inr) = &tree.links[l].inertial {
            let t = trans_inv(&body_frame[b - 1]) * pose[l] * inr.origin;
            let r = t.fixed_view::<3, 3>(0, 0).into_owned();
            let d = t.fixed_view::<3, 1>(0, 3) - com[b - 1];
            // Rotated inertia plus the parallel-axis term mₗ(‖d‖²I₃ − d dᵀ).
            icom[b - 1] += r * inr.inertia * r.transpose()
                + inr.mass * (Matrix3::identity() * d.norm_squared() - d * d.transpose());
        }
    }

    // Link frames at the centres of mass (axes of the link's URDF frame), and Mlist.
    let home: Vec<Matrix4<f64>> = (0..n)
        .map(|i| {
            let mut h = body_frame[i];
            let c = body_frame[i] * com[i].push(1.0);
            h.fixed_view_mut::<3, 1>(0, 3).copy_from(&c.xyz());
            h
        })
        .collect();
    let mut mlist = Vec::with_capacity(n + 1);
    let mut prev = Matrix4::identity();
    for h in &home {
        mlist.push(trans_inv(&prev) * h);
        prev = *h;
    }
    mlist.push(trans_inv(&prev) * m);
    let glist = (0..n)
        .map(|i| {
            let mut g = Matrix6::zeros();
            let sym = 0.5 * (icom[i] + icom[i].transpose());
            g.fixed_view_mut::<3, 3>(0, 0).copy_from(&sym);
            g.fixed_view_mut::<3, 3>(3, 3)
                .copy_from(&(Matrix3::identity() * mass[i]));
            g
        })
        .collect();

    Ok(Robot {
        name: tree.name,
        base: tree.links[base].name.to_owned(),
        tip: tree.links[tip].name.to_owned(),
        joints,
        types,
        m,
        slist,
        blist,
        mlist,
        glist,
        g: Vector3::from(URDF_GRAVITY),
        lower,
        upper,
        velocity,
        effort,
    })
}
