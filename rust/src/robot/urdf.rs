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
use crate::checks::fmt_g;
use crate::error::{Error, Result};
use crate::rigid_body::{adjoint, rp_to_trans, trans_inv};
use crate::spatial::{unit, Screw};
use nalgebra::{DMatrix, Matrix3, Matrix4, Matrix6, SymmetricEigen, Vector3, Vector6};
use std::collections::HashMap;

/// The function name carried by every import error.
pub(crate) const FUNCTION: &str = "RobotFromURDF";

/// The deepest element nesting a URDF document may have (`<robot>` is depth 1, a
/// `<link>` 2, its `<visual>` 3, …; real URDFs stay below 10). Deeper documents are
/// `invalid_argument` before any XML parser sees them (`docs/SPEC.md` §8 rule 8): roxmltree
/// (like tinyxml2) parses elements recursively, so an unbounded depth overflows the
/// stack. At 64 levels roxmltree needs about 45 KiB of stack in a release build and 380 KiB
/// in a debug build; the C++ importer checks the same limit (tinyxml2's own is 100).
pub const URDF_MAX_DEPTH: usize = 64;

/// The largest URDF file `Robot::from_urdf_file` reads: 64 MiB (`docs/SPEC.md` §8 rule 11).
pub const URDF_MAX_FILE_BYTES: u64 = 64 << 20;

/// Reads the text of the URDF file at `path` within the limits of `docs/SPEC.md` §8 rule 11,
/// as `Robot::from_urdf_file` does.
///
/// The path's metadata (symbolic links followed) is looked at before the file is opened, so
/// a directory, a FIFO, a socket or a device is refused without blocking; a file larger
/// than [`URDF_MAX_FILE_BYTES`] is refused before it is read, and the read stops at the
/// limit if the file grows meanwhile.
///
/// # Errors
///
/// The operating system's error (`raw_os_error()` set) when the path does not exist or the
/// file cannot be opened or read; an error of kind [`std::io::ErrorKind::InvalidInput`]
/// whose message is the importer's (`"<path> is not a regular file"`, `"<path> is N bytes,
/// more than the limit of 67108864 (64 MiB)"`) for a path that is not a regular file or a
/// file that is too large, and of kind [`std::io::ErrorKind::InvalidData`] for a file that
/// is not UTF-8 text.
pub fn read_urdf_file(path: &std::path::Path) -> std::io::Result<String> {
    use std::io::{Error as IoError, ErrorKind, Read};
    let refuse = |kind: ErrorKind, m: String| IoError::new(kind, m);
    let meta = std::fs::metadata(path)?;
    if !meta.is_file() {
        return Err(refuse(
            ErrorKind::InvalidInput,
            format!("{} is not a regular file", path.display()),
        ));
    }
    let too_large = |size: String| {
        refuse(
            ErrorKind::InvalidInput,
            format!(
                "{} is {size} bytes, more than the limit of {URDF_MAX_FILE_BYTES} (64 MiB)",
                path.display()
            ),
        )
    };
    if meta.len() > URDF_MAX_FILE_BYTES {
        return Err(too_large(meta.len().to_string()));
    }
    let file = std::fs::File::open(path)?;
    // The size only bounds the reservation: the file may have changed since.
    let mut bytes = Vec::with_capacity(usize::try_from(meta.len()).unwrap_or(0));
    file.take(URDF_MAX_FILE_BYTES + 1).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > URDF_MAX_FILE_BYTES {
        return Err(too_large(format!("at least {}", bytes.len())));
    }
    String::from_utf8(bytes).map_err(|e| {
        refuse(
            ErrorKind::InvalidData,
            format!("{} is not UTF-8 text ({e})", path.display()),
        )
    })
}

/// [`read_urdf_file`] with its errors as the importer's `invalid_argument`.
pub(crate) fn read_file(path: &std::path::Path) -> Result<String> {
    read_urdf_file(path).map_err(|e| {
        if e.raw_os_error().is_some() {
            err(format!("cannot read {}: {e}", path.display()))
        } else {
            err(e.to_string())
        }
    })
}

/// The longest value of the document a message quotes whole (`docs/SPEC.md` §8 rule 8).
const QUOTE_MAX_CHARS: usize = 64;

/// A value of the document as a message quotes it: whole up to [`QUOTE_MAX_CHARS`]
/// characters, else its first 64 characters followed by `...`, so that a 50 MB attribute
/// still gives a one-line message. Every message that quotes a name, an attribute value or
/// an element name goes through here.
pub(crate) fn quote(value: &str) -> std::borrow::Cow<'_, str> {
    match value.char_indices().nth(QUOTE_MAX_CHARS) {
        None => std::borrow::Cow::Borrowed(value),
        Some((cut, _)) => std::borrow::Cow::Owned(format!("{}...", &value[..cut])),
    }
}

/// How the importer treats a non-physical inertia (not positive semi-definite, or breaking
/// the triangle inequality of its principal moments) on a link that carries dynamics (a
/// chain body or a link locked to one; `docs/SPEC.md` §8 rule 5). A negative mass is an
/// error under both settings; links that move with the base or are not below it are never
/// weighed.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash)]
pub enum InertiaCheck {
    /// A non-physical inertia is an error naming the link (the default).
    #[default]
    Strict,
    /// Inertias are loaded as written, as Pinocchio does (CAD exports often carry
    /// non-physical ones; `ForwardDynamics` may then report `singular`).
    AsIs,
}

/// How to cut a chain out of a URDF tree: base and tip links, the values at which the
/// joints off the chain are held, and how inertias are checked.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct UrdfOptions {
    base: Option<String>,
    tip: Option<String>,
    locked: Vec<(String, f64)>,
    inertia: InertiaCheck,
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

    /// How a non-physical inertia on a link that carries dynamics is treated (default
    /// [`InertiaCheck::Strict`]).
    pub fn inertia(mut self, check: InertiaCheck) -> UrdfOptions {
        self.inertia = check;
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
    // An element in a namespace is named with its prefix (`<g:link>`), or for a default
    // namespace with the URI (`<{urn:x}robot>`): it is not the URDF element of that name.
    let name = node.tag_name().name();
    let full = match node.tag_name().namespace() {
        None => std::borrow::Cow::Borrowed(name),
        Some(ns) => match node.lookup_prefix(ns) {
            Some(p) => format!("{p}:{name}").into(),
            None => format!("{{{ns}}}{name}").into(),
        },
    };
    let tag = quote(&full);
    match node.attribute("name") {
        Some(n) => format!("<{tag} name=\"{}\"> (line {line})", quote(n)),
        None => format!("<{tag}> (line {line})"),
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

/// Whether `node` is the URDF element `tag`: an element of that name in no namespace (a
/// `<g:link>` with `xmlns:g` declared is an unknown element, ignored like `<gazebo>`).
fn is_urdf(node: roxmltree::Node<'_, '_>, tag: &str) -> bool {
    node.is_element() && node.tag_name().namespace().is_none() && node.tag_name().name() == tag
}

/// Element children of `node` that are the URDF element `tag`.
fn children<'a, 'i>(
    node: roxmltree::Node<'a, 'i>,
    tag: &'static str,
) -> impl Iterator<Item = roxmltree::Node<'a, 'i>> {
    node.children().filter(move |c| is_urdf(*c, tag))
}

/// XML's white space (space, tab, CR, LF): the only padding a number may have.
fn is_xml_space(c: char) -> bool {
    matches!(c, ' ' | '\t' | '\r' | '\n')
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
    match text.trim_matches(is_xml_space).parse::<f64>() {
        Ok(x) if x.is_finite() => Ok(x),
        _ => Err(err(format!(
            "{}: attribute {attr}=\"{}\" is not a finite number",
            describe(doc, node),
            quote(text)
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
    for (k, word) in text
        .split(is_xml_space)
        .filter(|w| !w.is_empty())
        .enumerate()
    {
        if k < 3 {
            v[k] = match word.parse::<f64>() {
                Ok(x) if x.is_finite() => x,
                _ => {
                    return Err(err(format!(
                        "{}: attribute {attr}=\"{}\": \"{}\" is not a finite number",
                        describe(doc, node),
                        quote(text),
                        quote(word)
                    )))
                }
            };
        }
        count += 1;
    }
    if count != 3 {
        return Err(err(format!(
            "{}: attribute {attr}=\"{}\" must hold 3 numbers (has {count})",
            describe(doc, node),
            quote(text)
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
    if scale == 0.0 {
        return Ok(());
    }
    // The test runs on the inertia divided by its largest entry (scale-safe, docs/SPEC.md
    // §6 rule 3: entries near the largest double neither overflow nor give NaN); the
    // moments are reported at their own scale.
    let mut unit = SymmetricEigen::new(i / scale).eigenvalues;
    unit.as_mut_slice().sort_by(|a, b| a.total_cmp(b));
    let tol = 1e-9;
    let ev = unit * scale;
    if unit[0] < -tol {
        return Err(err(format!(
            "{}: inertia is not positive semi-definite (principal moments {:e}, {:e}, {:e})",
            what(),
            ev[0],
            ev[1],
            ev[2]
        )));
    }
    if unit[0] + unit[1] < unit[2] - tol {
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
    // The physics (mass >= 0, a physical inertia) is checked later, only on the links that
    // carry dynamics (`check_physics`); here only the syntax.
    let mass = req_number(doc, mass_node, "value")?;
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
    /// Link and joint indices by name (every by-name lookup is a hash lookup).
    link_index: HashMap<&'a str, usize>,
    joint_index: HashMap<&'a str, usize>,
}

fn parse<'a>(doc: &'a roxmltree::Document<'a>) -> Result<Tree<'a>> {
    let root = doc.root_element();
    if !is_urdf(root, "robot") {
        return Err(err(format!(
            "the document's root element is {}, not <robot>",
            describe(doc, root)
        )));
    }
    let name = root.attribute("name").unwrap_or("").to_owned();

    // The tables are sized once (no regrowth and rehashing of a table of 40 000 names as it
    // fills): the load stays linear in the document, cache effects included.
    let nl = children(root, "link").count();
    let nj = children(root, "joint").count();
    let mut links: Vec<Link<'a>> = Vec::with_capacity(nl);
    let mut index = HashMap::with_capacity(nl);
    for node in children(root, "link") {
        let at = At { doc, node };
        let lname = node
            .attribute("name")
            .ok_or_else(|| err(format!("{at}: attribute name missing")))?;
        if index.insert(lname, links.len()).is_some() {
            return Err(err(format!(
                "{at}: a second link named \"{}\"",
                quote(lname)
            )));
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

    let mut joints: Vec<Joint<'a>> = Vec::with_capacity(nj);
    let mut joint_index = HashMap::with_capacity(nj);
    for node in children(root, "joint") {
        let at = At { doc, node };
        let jname = node
            .attribute("name")
            .ok_or_else(|| err(format!("{at}: attribute name missing")))?;
        if joint_index.insert(jname, joints.len()).is_some() {
            return Err(err(format!(
                "{at}: a second joint named \"{}\"",
                quote(jname)
            )));
        }
        let kind = match node.attribute("type") {
            Some("revolute") => Kind::Revolute,
            Some("continuous") => Kind::Continuous,
            Some("prismatic") => Kind::Prismatic,
            Some("fixed") => Kind::Fixed,
            Some("floating") => Kind::Floating,
            Some("planar") => Kind::Planar,
            Some(t) => return Err(err(format!("{at}: unknown joint type \"{}\"", quote(t)))),
            None => return Err(err(format!("{at}: attribute type missing"))),
        };
        let end = |tag: &'static str| -> Result<usize> {
            let n = child(doc, node, tag)?.ok_or_else(|| err(format!("{at}: no <{tag}>")))?;
            let l = n
                .attribute("link")
                .ok_or_else(|| err(format!("{}: attribute link missing", describe(doc, n))))?;
            index.get(l).copied().ok_or_else(|| {
                err(format!(
                    "{}: unknown link \"{}\" in <{tag}> of {at}",
                    describe(doc, n),
                    quote(l)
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
                    return Err(err(format!(
                        "{at}: <limit> {what}={} is negative",
                        fmt_g(v)
                    )));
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
                        "{at}: <limit> lower={} is above upper={}",
                        fmt_g(lower),
                        fmt_g(upper)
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
                quote(c.name),
                quote(joints[p].name),
                quote(joint.name),
                joint.at
            )));
        }
        c.parent = Some(j);
        links[joint.parent].children.push(j);
    }
    // Every link has at most one parent, so the walk up from a link either ends at a root or
    // runs into a cycle. Each walk stops at the first link already settled, marking the
    // links it passes with its own number: meeting that number again is a cycle. Every link
    // is passed once over all walks (linear in the document).
    const UNSEEN: usize = usize::MAX;
    let mut walk_of = vec![UNSEEN; links.len()];
    for start in 0..links.len() {
        let mut l = start;
        while walk_of[l] == UNSEEN {
            walk_of[l] = start;
            match links[l].parent {
                Some(j) => l = joints[j].parent,
                None => break,
            }
        }
        if walk_of[l] == start && links[l].parent.is_some() {
            return Err(err(format!(
                "the joints form a cycle through link \"{}\" ({})",
                quote(links[l].name),
                links[l].at
            )));
        }
    }
    Ok(Tree {
        name,
        links,
        joints,
        link_index: index,
        joint_index,
    })
}

fn find_link(tree: &Tree<'_>, name: &str, role: &str) -> Result<usize> {
    tree.link_index
        .get(name)
        .copied()
        .ok_or_else(|| err(format!("{role} link \"{}\" not found", quote(name))))
}

/// How many link names a message lists (a document of 10 000 roots is named by its first
/// few, and counted).
const LISTED_NAMES: usize = 8;

/// `"a", "b", "c"`: the first [`LISTED_NAMES`] names of `list`, then `and k more`.
fn names(tree: &Tree<'_>, list: &[usize]) -> String {
    let mut s = list
        .iter()
        .take(LISTED_NAMES)
        .map(|&l| format!("\"{}\"", quote(tree.links[l].name)))
        .collect::<Vec<_>>()
        .join(", ");
    if list.len() > LISTED_NAMES {
        s += &format!(" and {} more", list.len() - LISTED_NAMES);
    }
    s
}

/// The motion of a joint at value `q`, in its joint frame: `e^{[S]q}` of the joint's screw
/// (`S = (a, 0)` for a revolute joint about the unit axis `a`, `(0, a)` for a prismatic one),
/// by the crate's one exponential (Eq. 3.88).
fn motion(kind: Kind, axis: &Vector3<f64>, q: f64) -> Matrix4<f64> {
    let (a, z) = ([axis[0], axis[1], axis[2]], [0.0; 3]);
    let s = match kind {
        Kind::Revolute | Kind::Continuous => [a, z],
        Kind::Prismatic => [z, a],
        _ => return Matrix4::identity(),
    };
    Screw::of(s.as_flattened()).exp(q).matrix()
}

/// Whether `d` (what follows `<?xml` up to `?>`) is an XML declaration as expat reads one
/// (the C++ importer's checker, so both importers accept the same documents):
/// `S version Eq Value`, then optionally `S encoding Eq EncName` and
/// `S standalone Eq ('yes' | 'no')`, in that order, each value in matching quotes, then
/// optional white space (`Eq ::= S? '=' S?`, `EncName ::= [A-Za-z] ([A-Za-z0-9._] | '-')*`);
/// expat takes any version made of `[A-Za-z0-9._-]` (XML 1.0 wants `1.` and digits).
fn is_xml_declaration(d: &[u8]) -> bool {
    let ws = |c: u8| matches!(c, b' ' | b'\t' | b'\r' | b'\n');
    let skip_ws = |i: &mut usize| {
        while *i < d.len() && ws(d[*i]) {
            *i += 1;
        }
    };
    // ` name = "value"` at `i`: the value, and `i` past it; None (and `i` unchanged) if the
    // text there is not that pseudo-attribute.
    let attr = |i: &mut usize, name: &[u8]| -> Option<&[u8]> {
        let mut k = *i;
        let s0 = k;
        skip_ws(&mut k);
        if k == s0 || !d[k..].starts_with(name) {
            return None;
        }
        k += name.len();
        skip_ws(&mut k);
        if d.get(k) != Some(&b'=') {
            return None;
        }
        k += 1;
        skip_ws(&mut k);
        let q = *d.get(k).filter(|&&c| c == b'"' || c == b'\'')?;
        let v0 = k + 1;
        let len = d[v0..].iter().position(|&c| c == q)?;
        *i = v0 + len + 1;
        Some(&d[v0..v0 + len])
    };
    let mut i = 0;
    let version_ok = |v: &[u8]| {
        v.iter()
            .all(|&c| c.is_ascii_alphanumeric() || matches!(c, b'.' | b'_' | b'-'))
    };
    match attr(&mut i, b"version") {
        Some(v) if version_ok(v) => {}
        _ => return false,
    }
    if let Some(e) = attr(&mut i, b"encoding") {
        let ok = e.first().is_some_and(u8::is_ascii_alphabetic)
            && e.iter()
                .all(|&c| c.is_ascii_alphanumeric() || matches!(c, b'.' | b'_' | b'-'));
        if !ok {
            return false;
        }
    }
    if let Some(sd) = attr(&mut i, b"standalone") {
        if sd != b"yes" && sd != b"no" {
            return false;
        }
    }
    skip_ws(&mut i);
    i == d.len()
}

/// Whether `name` (UTF-8 bytes) is an XML name: a letter, `_` or `:` first, then letters,
/// digits, `.`, `-`, `_`, `:`; every non-ASCII character is taken as a letter (XML 1.0's
/// name ranges cover nearly all of them).
fn is_xml_name(name: &[u8]) -> bool {
    let start = |c: u8| c.is_ascii_alphabetic() || c == b'_' || c == b':' || c >= 0x80;
    match name.split_first() {
        Some((&first, rest)) => {
            start(first)
                && rest
                    .iter()
                    .all(|&c| start(c) || c.is_ascii_digit() || c == b'.' || c == b'-')
        }
        None => false,
    }
}

/// Whether `name` is a qualified name of Namespaces in XML 1.0: an XML name with at most one
/// colon, neither first nor last.
fn is_qname(name: &[u8]) -> bool {
    let mut parts = name.split(|&c| c == b':');
    let ok = |p: &[u8]| is_xml_name(p) && !p.contains(&b':');
    match (parts.next(), parts.next(), parts.next()) {
        (Some(a), None, _) => ok(a),
        (Some(a), Some(b), None) => ok(a) && ok(b),
        _ => false,
    }
}

/// Rejects a document nested deeper than [`URDF_MAX_DEPTH`], in one pass over the bytes
/// without recursion, before roxmltree (which recurses once per level) parses it.
///
/// It tracks only what can change the depth: start tags (`<a …>` +1, `<a …/>` 0, quoted
/// attribute values skipped), end tags (−1), and comments, CDATA sections and processing
/// instructions, which hold no elements. It also refuses a document type declaration
/// (`<!DOCTYPE`, in any spelling), which no URDF document may have, and the names roxmltree
/// lets through but Namespaces in XML 1.0 does not (a processing instruction's target that
/// is not a name, an element or attribute name with a colon first, last or twice). It never
/// rejects a document for anything else: whatever it misreads in a malformed document is then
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
            // roxmltree takes any target up to white space (`<?xml<j …?>`, `<?xml: …?>`);
            // Namespaces in XML 1.0 wants a name without a colon there, as expat (the C++
            // importer's checker) does.
            let target = rest[2..]
                .iter()
                .position(|&c| matches!(c, b' ' | b'\t' | b'\r' | b'\n') || c == b'?')
                .map_or(&rest[2..], |t| &rest[2..2 + t]);
            if !is_xml_name(target) || target.contains(&b':') {
                let line = 1 + b[..start].iter().filter(|&&c| c == b'\n').count();
                return Err(err(format!(
                    "not XML (line {line}): a processing instruction's target must be a name without a colon"
                )));
            }
            let close = find(start + 2, b"?>");
            if start == 0 && target == b"xml" {
                // The XML declaration: roxmltree reads any, expat (the C++ importer's
                // checker) only its grammar.
                let body = &b[5..close.unwrap_or(b.len())];
                if !is_xml_declaration(body) {
                    return Err(err(
                        "not XML (line 1): XML declaration not well-formed".to_string()
                    ));
                }
            }
            close.map(|e| e + 2)
        } else if rest.starts_with(b"<!") {
            // Outside comments, CDATA, processing instructions and attribute values (all
            // skipped whole), `<!` opens a document type declaration (or a declaration that
            // only a DTD may hold): refused, never expanded. roxmltree itself lets an empty
            // `<!DOCTYPE robot>` through.
            let line = 1 + b[..start].iter().filter(|&&c| c == b'\n').count();
            return Err(err(format!(
                "not XML (line {line}): a document type declaration (DTD) is not allowed"
            )));
        } else if rest.starts_with(b"</") {
            depth = depth.saturating_sub(1);
            find(start + 2, b">").map(|e| e + 1)
        } else {
            // A start tag: up to the first '>' outside a quoted attribute value. Every word
            // outside the quotes (the element's name, each attribute's) must be a qualified
            // name of Namespaces in XML 1.0 (`prefix:local` or `local`, neither empty nor
            // holding another colon): roxmltree reads `:rpy="…"`, expat refuses it.
            let mut quote = None;
            let mut e = None;
            let mut word: Option<usize> = Some(1);
            let mut bad_name = false;
            for (j, &c) in rest.iter().enumerate().skip(1) {
                let ends_word = quote.is_none()
                    && matches!(
                        c,
                        b' ' | b'\t' | b'\r' | b'\n' | b'=' | b'/' | b'>' | b'"' | b'\''
                    );
                if ends_word {
                    if let Some(w) = word.take() {
                        bad_name |= j > w && !is_qname(&rest[w..j]);
                    }
                }
                match (quote, c) {
                    (Some(q), _) if c == q => quote = None,
                    (Some(_), _) => {}
                    (None, b'"' | b'\'') => quote = Some(c),
                    (None, b'>') => {
                        e = Some(start + j + 1);
                        break;
                    }
                    (None, b' ' | b'\t' | b'\r' | b'\n') => word = Some(j + 1),
                    (None, _) if word.is_none() && !matches!(c, b'=' | b'/') => word = Some(j),
                    _ => {}
                }
            }
            if bad_name {
                let line = 1 + b[..start].iter().filter(|&&c| c == b'\n').count();
                return Err(err(format!(
                    "not XML (line {line}): a name that is not a qualified name (a colon first, \
                     last or twice)"
                )));
            }
            let empty = e.is_some_and(|e| e >= 2 && b[e - 2] == b'/');
            if !empty {
                depth += 1;
                if depth > URDF_MAX_DEPTH {
                    let line = 1 + b[..start].iter().filter(|&&c| c == b'\n').count();
                    let rest = &text[start + 1..];
                    let name_end = rest
                        .find(|c: char| is_xml_space(c) || c == '/' || c == '>')
                        .unwrap_or(rest.len());
                    return Err(err(format!(
                        "<{}> (line {line}): the elements nest {depth} deep, more than \
                         the limit of {URDF_MAX_DEPTH}",
                        self::quote(&rest[..name_end])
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

/// Whether `c` is a character XML 1.0 allows in a document (its production `Char`: tab,
/// LF, CR, U+0020–U+D7FF, U+E000–U+FFFD, U+10000–U+10FFFF; a `&str` holds no surrogates).
fn is_xml_char(c: char) -> bool {
    matches!(c, '\t' | '\n' | '\r' | '\u{20}'..='\u{fffd}' | '\u{10000}'..)
}

/// Refuses a character that XML 1.0 does not allow (a NUL, a control character, U+FFFE),
/// wherever it is: roxmltree does not check every part of the text.
fn check_chars(text: &str) -> Result<()> {
    match text.char_indices().find(|&(_, c)| !is_xml_char(c)) {
        None => Ok(()),
        Some((at, c)) => {
            let line = 1 + text.as_bytes()[..at]
                .iter()
                .filter(|&&b| b == b'\n')
                .count();
            Err(err(format!(
                "not XML (line {line}): the character U+{:04X} is not allowed in XML",
                c as u32
            )))
        }
    }
}

/// roxmltree's error as the importer reports it: `not XML (line N): <its description>`,
/// with the document's names in it shortened as [`quote`] does.
fn xml_error(e: &roxmltree::Error) -> Error {
    use roxmltree::Error as X;
    let line = e.pos().row;
    let description = match e {
        X::DuplicatedNamespace(name, pos) => {
            format!("namespace '{}' at {pos} is already defined", quote(name))
        }
        X::UnknownNamespace(name, pos) => {
            format!("an unknown namespace prefix '{}' at {pos}", quote(name))
        }
        X::UnexpectedCloseTag(expected, actual, pos) => format!(
            "expected '{}' tag, not '{}' at {pos}",
            quote(expected),
            quote(actual)
        ),
        X::UnknownEntityReference(name, pos) => {
            format!("unknown entity reference '{}' at {pos}", quote(name))
        }
        X::DuplicatedAttribute(name, pos) => {
            format!("attribute '{}' at {pos} is already defined", quote(name))
        }
        other => other.to_string(),
    };
    err(format!("not XML (line {line}): {description}"))
}

pub(crate) fn import(text: &str, opts: &UrdfOptions) -> Result<Robot> {
    check_depth(text)?;
    check_chars(text)?;
    let doc = roxmltree::Document::parse(text).map_err(|e| xml_error(&e))?;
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
            .joint_index
            .get(name.as_str())
            .copied()
            .ok_or_else(|| err(format!("locked joint \"{}\" not found", quote(name))))?;
        let joint = &tree.joints[j];
        let at = joint.at;
        if on_path[j] {
            return Err(err(format!(
                "{at}: joint \"{}\" is on the chain and cannot be locked",
                quote(name)
            )));
        }
        if !value.is_finite() {
            return Err(err(format!(
                "{at}: the locked value {} is not finite",
                fmt_g(*value)
            )));
        }
        if joint.kind.movable().is_none() && *value != 0.0 {
            return Err(err(format!(
                "{at}: only revolute, continuous and prismatic joints can be locked at a value other than 0"
            )));
        }
        if matches!(joint.kind, Kind::Revolute | Kind::Prismatic) {
            let lim = joint.limit.unwrap_or_default();
            if !(lim.lower..=lim.upper).contains(value) {
                return Err(err(format!(
                    "{at}: the locked value {} is outside its limits [{}, {}]",
                    fmt_g(*value),
                    fmt_g(lim.lower),
                    fmt_g(lim.upper)
                )));
            }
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

    // The physics of every link that carries dynamics (a chain body or a link locked to
    // one), in document order; links that move with the base or are not below it are never
    // weighed (docs/SPEC.md §8 rule 5).
    for (l, link) in tree.links.iter().enumerate() {
        if body[l] == 0 {
            continue;
        }
        if let Some(inr) = &link.inertial {
            if inr.mass < 0.0 {
                return Err(err(format!(
                    "{}: negative mass {}",
                    link.at,
                    fmt_g(inr.mass)
                )));
            }
            if opts.inertia == InertiaCheck::Strict {
                check_inertia(|| link.at.to_string(), &inr.inertia)?;
            }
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
    let glist: Vec<Matrix6<f64>> = (0..n)
        .map(|i| {
            let mut g = Matrix6::zeros();
            // Halved before the sum, so that entries near the largest double do not overflow.
            let sym = 0.5 * icom[i] + 0.5 * icom[i].transpose();
            g.fixed_view_mut::<3, 3>(0, 0).copy_from(&sym);
            g.fixed_view_mut::<3, 3>(3, 3)
                .copy_from(&(Matrix3::identity() * mass[i]));
            g
        })
        .collect();

    let finite = |x: &f64| x.is_finite();
    if !(m.iter().all(finite)
        && slist.iter().all(finite)
        && blist.iter().all(finite)
        && mlist.iter().all(|f| f.iter().all(finite))
        && glist.iter().all(|g: &Matrix6<f64>| g.iter().all(finite)))
    {
        return Err(err(
            "the robot is not finite (an origin, a mass or an inertia too large to represent)"
                .into(),
        ));
    }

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
