//! Every inverse-kinematics solution of a 6R arm, analytically (docs/SPEC.md §11).
//!
//! The Paden–Kahan subproblems ([`subproblem1`] … [`subproblem4`], *Modern Robotics* §6.1)
//! and [`AnalyticIkSolver`], which detects the kinematic family of a chain once and then
//! returns every solution of `T(θ) = T_d` (at most 8) by chaining subproblems.

use crate::error::Result;
use crate::ik_robust::IkForm;
use nalgebra::{DMatrix, Matrix4, Vector3};

/// Solutions of a one-angle subproblem (at most 2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SubproblemSolutions {
    theta: [f64; 2],
    len: usize,
    exact: bool,
    continuum: bool,
}

impl SubproblemSolutions {
    /// The 0, 1 or 2 angles, each in `(−π, π]`.
    pub fn angles(&self) -> &[f64] {
        &self.theta[..self.len]
    }
    /// How many angles.
    pub fn len(&self) -> usize {
        self.len
    }
    /// No angle.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
    /// Every returned angle satisfies the equation within `1e-9·s`.
    pub fn is_exact(&self) -> bool {
        self.exact
    }
    /// Every θ solves the equation; [`angles`](Self::angles) holds the representative 0.
    pub fn is_continuum(&self) -> bool {
        self.continuum
    }
}

/// Solutions of subproblem 2 (at most 2 pairs `(θ₁, θ₂)`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Subproblem2Solutions {
    theta: [[f64; 2]; 2],
    len: usize,
    exact: bool,
    continuum: bool,
}

impl Subproblem2Solutions {
    /// The 0, 1 or 2 pairs `[θ₁, θ₂]`, each angle in `(−π, π]`.
    pub fn pairs(&self) -> &[[f64; 2]] {
        &self.theta[..self.len]
    }
    /// How many pairs.
    pub fn len(&self) -> usize {
        self.len
    }
    /// No pair.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
    /// Every returned pair satisfies the equation within `1e-9·s`.
    pub fn is_exact(&self) -> bool {
        self.exact
    }
    /// One of the two angles is free (a continuum of solutions); 0 stands for it.
    pub fn is_continuum(&self) -> bool {
        self.continuum
    }
}

/// Subproblem 1: θ with `Rot(ω,q,θ)p = target`.
pub fn subproblem1(
    omega: &Vector3<f64>,
    q: &Vector3<f64>,
    p: &Vector3<f64>,
    target: &Vector3<f64>,
) -> Result<SubproblemSolutions> {
    let _ = (omega, q, p, target);
    unimplemented!()
}

/// Subproblem 2: (θ₁, θ₂) with `Rot(ω₁,q,θ₁)Rot(ω₂,q,θ₂)p = target`.
pub fn subproblem2(
    omega1: &Vector3<f64>,
    omega2: &Vector3<f64>,
    q: &Vector3<f64>,
    p: &Vector3<f64>,
    target: &Vector3<f64>,
) -> Result<Subproblem2Solutions> {
    let _ = (omega1, omega2, q, p, target);
    unimplemented!()
}

/// Subproblem 3: θ with `‖Rot(ω,q,θ)p − target‖ = δ`.
pub fn subproblem3(
    omega: &Vector3<f64>,
    q: &Vector3<f64>,
    p: &Vector3<f64>,
    target: &Vector3<f64>,
    delta: f64,
) -> Result<SubproblemSolutions> {
    let _ = (omega, q, p, target, delta);
    unimplemented!()
}

/// Subproblem 4: θ with `hᵀ Rot(ω,q,θ)p = d`.
pub fn subproblem4(
    omega: &Vector3<f64>,
    q: &Vector3<f64>,
    h: &Vector3<f64>,
    p: &Vector3<f64>,
    d: f64,
) -> Result<SubproblemSolutions> {
    let _ = (omega, q, h, p, d);
    unimplemented!()
}

/// The kinematic family the solver detected.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum IkFamily {
    /// Spherical wrist, joints 2 and 3 parallel (KUKA, ABB, Fanuc).
    SphericalWristTwoParallel,
    /// Spherical wrist, joints 1 and 2 intersecting (PUMA type).
    SphericalWristTwoIntersecting,
    /// Joints 2, 3, 4 parallel, 5 and 6 intersecting (the UR family).
    ThreeParallelTwoIntersecting,
}

impl IkFamily {
    /// The family's name.
    pub fn name(&self) -> &'static str {
        match self {
            IkFamily::SphericalWristTwoParallel => "spherical_wrist_two_parallel",
            IkFamily::SphericalWristTwoIntersecting => "spherical_wrist_two_intersecting",
            IkFamily::ThreeParallelTwoIntersecting => "three_parallel_two_intersecting",
        }
    }
}

/// Options of [`AnalyticIkSolver`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AnalyticIkOptions {
    /// τ of the family detection (default `1e-6`, in `(0, 1e-2]`).
    pub detection_tolerance: f64,
}

impl Default for AnalyticIkOptions {
    fn default() -> Self {
        AnalyticIkOptions {
            detection_tolerance: 1e-6,
        }
    }
}

/// One solution of [`AnalyticIkSolver::solve`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AnalyticIkSolution {
    /// The joint values.
    pub theta: [f64; 6],
    /// FK(θ) meets the target within `1e-9·s`.
    pub exact: bool,
    /// A free angle: a continuum of solutions, this one a representative.
    pub continuum: bool,
    /// Every joint lies within its limits.
    pub within_limits: bool,
}

/// What a solve returns and in which order.
#[derive(Debug, Clone, Copy, Default)]
pub struct AnalyticIkQuery<'a> {
    /// Sort by distance to this joint vector (and use it for free angles).
    pub reference: Option<&'a [f64]>,
    /// Keep only the solutions within the limits.
    pub within_limits_only: bool,
}

/// An analytic IK solver for one 6R chain.
#[derive(Debug, Clone)]
pub struct AnalyticIkSolver {
    family: IkFamily,
    lower: [f64; 6],
    upper: [f64; 6],
    options: AnalyticIkOptions,
}

impl AnalyticIkSolver {
    /// A solver for the chain `(M, screws)`.
    pub fn new(
        form: IkForm,
        m: &Matrix4<f64>,
        screws: &DMatrix<f64>,
        lower: &[f64],
        upper: &[f64],
        options: AnalyticIkOptions,
    ) -> Result<AnalyticIkSolver> {
        let _ = (form, m, screws, lower, upper, options);
        unimplemented!()
    }
    /// A solver for a robot's chain.
    pub fn from_robot(
        robot: &crate::Robot,
        options: AnalyticIkOptions,
    ) -> Result<AnalyticIkSolver> {
        let _ = (robot, options);
        unimplemented!()
    }
    /// The detected family.
    pub fn family(&self) -> IkFamily {
        self.family
    }
    /// The number of joints, 6.
    pub fn dof(&self) -> usize {
        6
    }
    /// The lower joint limits.
    pub fn lower(&self) -> &[f64] {
        &self.lower
    }
    /// The upper joint limits.
    pub fn upper(&self) -> &[f64] {
        &self.upper
    }
    /// The options in force.
    pub fn options(&self) -> &AnalyticIkOptions {
        &self.options
    }
    /// Clears `out` and writes every solution (≤ 8).
    pub fn solve_into(
        &self,
        t: &Matrix4<f64>,
        query: &AnalyticIkQuery<'_>,
        out: &mut Vec<AnalyticIkSolution>,
    ) -> Result<()> {
        let _ = (t, query, out);
        unimplemented!()
    }
    /// Every solution, as a new vector.
    pub fn solve(
        &self,
        t: &Matrix4<f64>,
        query: &AnalyticIkQuery<'_>,
    ) -> Result<Vec<AnalyticIkSolution>> {
        let mut out = Vec::with_capacity(8);
        self.solve_into(t, query, &mut out)?;
        Ok(out)
    }
}

/// One-shot, space form, no limits.
#[doc(alias = "IKinAnalytic")]
pub fn ikin_analytic(
    slist: &DMatrix<f64>,
    m: &Matrix4<f64>,
    t: &Matrix4<f64>,
) -> Result<Vec<AnalyticIkSolution>> {
    let n = slist.ncols();
    let lo = vec![f64::NEG_INFINITY; n];
    let hi = vec![f64::INFINITY; n];
    AnalyticIkSolver::new(
        IkForm::Space,
        m,
        slist,
        &lo,
        &hi,
        AnalyticIkOptions::default(),
    )?
    .solve(t, &AnalyticIkQuery::default())
}

/// Textbook-style name of the analytic solver.
pub mod textbook {
    pub use super::ikin_analytic as IKinAnalytic;
}
