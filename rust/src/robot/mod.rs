//! Robots described by a URDF file, in the Modern Robotics form.
//!
//! A [`Robot`] is the open chain from a base link to a tip link of a URDF tree, converted to
//! the quantities the textbook's algorithms take: the home end-effector frame `M`, the
//! space-frame screw axes `Slist` (Eq. 4.14's `Sᵢ = [ωᵢ; −ωᵢ × qᵢ]` for a revolute joint,
//! `[0; vᵢ]` for a prismatic one), the body-frame screw axes `Blist = [Ad_{M⁻¹}] Slist`
//! (Eq. 4.16), the link frames `Mlist` at the centres of mass and the spatial inertias
//! `Glist` (Eq. 8.32), plus the joint names, types and limits. [`Robot::model`] turns it into
//! a [`Model`] for repeated kinematics and dynamics; the free functions take the matrices
//! directly.
//!
//! ```
//! use modern_robotics::{FKinSpace, Robot};
//! use nalgebra::DVector;
//!
//! let urdf = r#"<robot name="pendulum">
//!   <link name="base"/>
//!   <link name="arm">
//!     <inertial>
//!       <origin xyz="0 0 -0.5"/>
//!       <mass value="2"/>
//!       <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.01"/>
//!     </inertial>
//!   </link>
//!   <joint name="swing" type="revolute">
//!     <parent link="base"/> <child link="arm"/>
//!     <origin xyz="0 0 1"/> <axis xyz="0 1 0"/>
//!     <limit lower="-1.5" upper="1.5" effort="10" velocity="2"/>
//!   </joint>
//! </robot>"#;
//! let robot = Robot::from_urdf(urdf, None, None)?;
//! assert_eq!(robot.joints(), ["swing"]);
//! // The tip frame is the arm's link frame, 1 m above the base.
//! let t = FKinSpace(robot.m(), robot.slist(), &DVector::from_vec(vec![0.0]))?;
//! assert!((t[(2, 3)] - 1.0).abs() < 1e-15);
//! // The centre of mass is 0.5 m below the joint.
//! assert!((robot.mlist()[0][(2, 3)] - 0.5).abs() < 1e-15);
//! let mut model = robot.model()?;
//! assert_eq!(model.dof(), 1);
//! # Ok::<(), modern_robotics::Error>(())
//! ```
//!
//! The conventions (which joints are allowed, how fixed joints and side branches are folded,
//! which frames `Mlist` and `Glist` use, what is rejected) are written down in
//! `docs/SPEC.md`, section "Robots from URDF".

mod json;
mod urdf;

pub use urdf::{read_urdf_file, InertiaCheck, UrdfOptions, URDF_MAX_DEPTH, URDF_MAX_FILE_BYTES};

#[cfg(doc)]
use crate::error::Error;
use crate::error::Result;
use crate::model::Model;
use nalgebra::{DMatrix, Matrix4, Matrix6, Vector3};

/// The kind of a joint of the chain (fixed joints are folded away, so they never appear).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum JointType {
    /// A revolute joint with position limits (URDF `revolute`).
    Revolute,
    /// A revolute joint without position limits (URDF `continuous`).
    Continuous,
    /// A prismatic (sliding) joint with position limits (URDF `prismatic`).
    Prismatic,
}

impl JointType {
    /// The URDF spelling: `"revolute"`, `"continuous"` or `"prismatic"`.
    pub fn as_str(self) -> &'static str {
        match self {
            JointType::Revolute => "revolute",
            JointType::Continuous => "continuous",
            JointType::Prismatic => "prismatic",
        }
    }

    /// The type named by its URDF spelling, `None` for any other string.
    pub fn from_name(name: &str) -> Option<JointType> {
        match name {
            "revolute" => Some(JointType::Revolute),
            "continuous" => Some(JointType::Continuous),
            "prismatic" => Some(JointType::Prismatic),
            _ => None,
        }
    }
}

impl core::fmt::Display for JointType {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// An open chain in Modern Robotics form, with the names, types and limits of its joints.
///
/// Built from URDF ([`Robot::from_urdf`], [`Robot::from_urdf_file`],
/// [`Robot::from_urdf_with`]) or from the JSON that [`Robot::to_json`] and the `mr-urdf`
/// tool print ([`Robot::from_json`]). Every matrix is in the base link's frame {0}, the
/// space frame; gravity is `g = [0, 0, −9.81]` in that frame.
#[derive(Debug, Clone, PartialEq)]
pub struct Robot {
    pub(crate) name: String,
    pub(crate) base: String,
    pub(crate) tip: String,
    pub(crate) joints: Vec<String>,
    pub(crate) types: Vec<JointType>,
    pub(crate) m: Matrix4<f64>,
    pub(crate) slist: DMatrix<f64>,
    pub(crate) blist: DMatrix<f64>,
    pub(crate) mlist: Vec<Matrix4<f64>>,
    pub(crate) glist: Vec<Matrix6<f64>>,
    pub(crate) g: Vector3<f64>,
    pub(crate) lower: Vec<Option<f64>>,
    pub(crate) upper: Vec<Option<f64>>,
    pub(crate) velocity: Vec<Option<f64>>,
    pub(crate) effort: Vec<Option<f64>>,
}

/// The gravity vector every imported robot carries, in the base frame (URDF's z is up).
pub const URDF_GRAVITY: [f64; 3] = [0.0, 0.0, -9.81];

impl Robot {
    /// Imports the chain from `base` to `tip` of the URDF document `text`.
    ///
    /// `base` defaults to the tree's root link, `tip` to the single leaf below the base.
    /// Side branches are locked at joint value 0; [`Robot::from_urdf_with`] takes other
    /// values.
    ///
    /// # Errors
    ///
    /// [`Error::InvalidArgument`] naming the element (and its line) for every malformed
    /// input listed in `docs/SPEC.md` ("Robots from URDF"): not XML, elements nested deeper
    /// than [`URDF_MAX_DEPTH`] (checked without recursion), no `<robot>`, an unknown
    /// link, a link with two parents, a cycle, a base or tip that is not found, a tip not
    /// below the base, several leaves when no tip is given, a floating, planar or mimic
    /// joint on the chain, a revolute or prismatic joint without `<limit>`, `lower > upper`,
    /// an axis whose components are all exactly 0 (any other finite axis is normalised
    /// scale-safely), a negative mass or an inertia that is not positive semi-definite or
    /// breaks the triangle inequality on a link that carries dynamics (a chain body or a
    /// link locked to one; see [`InertiaCheck`]), an attribute that is not a finite number
    /// (only XML white space may pad it), and a robot with an entry too large to represent
    /// (`the robot is not finite …`). A value of the document quoted in a message is cut
    /// to its first 64 characters followed by `...`.
    pub fn from_urdf(text: &str, base: Option<&str>, tip: Option<&str>) -> Result<Robot> {
        let mut opts = UrdfOptions::new();
        if let Some(b) = base {
            opts = opts.base(b);
        }
        if let Some(t) = tip {
            opts = opts.tip(t);
        }
        urdf::import(text, &opts)
    }

    /// Imports a chain of the URDF document `text` with the given [`UrdfOptions`] (base,
    /// tip, values of the locked side-branch joints).
    ///
    /// # Errors
    ///
    /// As [`Robot::from_urdf`] (with the inertia check of [`UrdfOptions::inertia`]), and
    /// [`Error::InvalidArgument`] if a locked joint is unknown, lies on the chain, is given
    /// a value that is not finite, or outside its `[lower, upper]` (revolute, prismatic), or
    /// is not revolute, continuous or prismatic while its value is not 0.
    pub fn from_urdf_with(text: &str, options: &UrdfOptions) -> Result<Robot> {
        urdf::import(text, options)
    }

    /// Reads the URDF file at `path` (as [`read_urdf_file`] does) and imports it as
    /// [`Robot::from_urdf`] does.
    ///
    /// # Errors
    ///
    /// As [`Robot::from_urdf_file_with`].
    pub fn from_urdf_file(
        path: impl AsRef<std::path::Path>,
        base: Option<&str>,
        tip: Option<&str>,
    ) -> Result<Robot> {
        let mut opts = UrdfOptions::new();
        if let Some(b) = base {
            opts = opts.base(b);
        }
        if let Some(t) = tip {
            opts = opts.tip(t);
        }
        Robot::from_urdf_file_with(path, &opts)
    }

    /// Reads the URDF file at `path` and imports it as [`Robot::from_urdf_with`] does.
    ///
    /// # Errors
    ///
    /// [`Error::InvalidArgument`] if the path is not a regular file (a directory, a FIFO, a
    /// device: looked at before opening, so it never blocks), is larger than
    /// [`URDF_MAX_FILE_BYTES`], cannot be read or is not UTF-8, and every error of
    /// [`Robot::from_urdf_with`].
    pub fn from_urdf_file_with(
        path: impl AsRef<std::path::Path>,
        options: &UrdfOptions,
    ) -> Result<Robot> {
        let text = urdf::read_file(path.as_ref())?;
        urdf::import(&text, options)
    }

    /// The robot's name (the `name` attribute of `<robot>`).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The base link: the space frame {0} of every matrix.
    pub fn base(&self) -> &str {
        &self.base
    }

    /// The tip link: the end-effector frame of `M`.
    pub fn tip(&self) -> &str {
        &self.tip
    }

    /// Number of joints n of the chain.
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    /// Names of the chain's joints, from the base to the tip.
    pub fn joints(&self) -> &[String] {
        &self.joints
    }

    /// Types of the chain's joints, in the order of [`Robot::joints`].
    pub fn types(&self) -> &[JointType] {
        &self.types
    }

    /// Home configuration `M` of the tip frame in the base frame (Eq. 4.13's `M`).
    pub fn m(&self) -> &Matrix4<f64> {
        &self.m
    }

    /// Space-frame screw axes `Slist` (6×n, one axis `[ω; v]` per column, Eq. 4.14).
    pub fn slist(&self) -> &DMatrix<f64> {
        &self.slist
    }

    /// Body-frame screw axes `Blist = [Ad_{M⁻¹}] Slist` (6×n, Eq. 4.16).
    pub fn blist(&self) -> &DMatrix<f64> {
        &self.blist
    }

    /// The n+1 frames `Mlist`: `M_{i−1,i}` between consecutive link frames {i}, each at
    /// link i's centre of mass with axes parallel to link i's URDF frame ({0} is the base),
    /// the last one the tip frame relative to {n} (as `ForwardDynamics` etc. take it).
    pub fn mlist(&self) -> &[Matrix4<f64>] {
        &self.mlist
    }

    /// The n spatial inertias `Glist[i] = diag(I_com, m·I₃)` in frame {i+1} (Eq. 8.32).
    pub fn glist(&self) -> &[Matrix6<f64>] {
        &self.glist
    }

    /// Gravity in the base frame: `[0, 0, −9.81]` for an imported robot.
    pub fn g(&self) -> &Vector3<f64> {
        &self.g
    }

    /// Lower position limits (`None` where unbounded: continuous joints).
    pub fn lower(&self) -> &[Option<f64>] {
        &self.lower
    }

    /// Upper position limits (`None` where unbounded: continuous joints).
    pub fn upper(&self) -> &[Option<f64>] {
        &self.upper
    }

    /// Velocity limits (`None` where the URDF gives none).
    pub fn velocity(&self) -> &[Option<f64>] {
        &self.velocity
    }

    /// Effort limits (`None` where the URDF gives none).
    pub fn effort(&self) -> &[Option<f64>] {
        &self.effort
    }

    /// The chain as a [`Model`] (`Model::new(M, Slist, Mlist, Glist)`), ready for repeated
    /// kinematics and dynamics calls.
    ///
    /// # Errors
    ///
    /// None for a robot built by this module (the shapes agree by construction); the
    /// [`Model::new`] errors otherwise.
    pub fn model(&self) -> Result<Model> {
        Model::new(&self.m, &self.slist, &self.mlist, &self.glist)
    }

    /// The robot as JSON, with exactly the keys `name`, `base`, `tip`, `n`, `joints`,
    /// `types`, `M`, `Slist`, `Blist`, `Mlist`, `Glist`, `lower`, `upper`, `velocity`,
    /// `effort` (`null` where unbounded) and `g`; matrices as row-major nested lists. This is
    /// what the `mr-urdf` tool prints, and what [`Robot::from_json`] reads.
    pub fn to_json(&self) -> String {
        json::write(self)
    }

    /// Reads the JSON that [`Robot::to_json`] writes, and checks what
    /// [`Robot::from_urdf`] guarantees, so that the robot it returns is one the importer
    /// could have built (`docs/SPEC.md` §8 rule 9).
    ///
    /// # Errors
    ///
    /// [`Error::InvalidArgument`] (function `RobotFromJSON`) if the text is not JSON, a key
    /// is missing or is not one of the documented ones, a value has the wrong kind or shape
    /// (`n` disagreeing with the lists and column counts), a number other than a limit is
    /// not finite, a joint type is unknown, `lower > upper`, a velocity or effort limit is
    /// negative, `M` or an `Mlist` frame is not rigid, an `Slist` column is not a unit
    /// screw of its joint's type, `Blist` differs from `[Ad_{M⁻¹}] Slist`, or a `Glist`
    /// matrix is not symmetric or has a negative or unequal mass on its lower diagonal.
    pub fn from_json(text: &str) -> Result<Robot> {
        json::read(text)
    }
}
