//! A reusable robot model: everything that depends only on the robot, computed once, so
//! that repeated kinematics and dynamics on one robot allocate nothing.
//!
//! The 47 reference-shaped functions take the robot's description (`M`, `Slist`, `Mlist`,
//! `Glist`) on every call and build the crate's chain description from it. A caller that
//! evaluates the same robot many times (a controller, a simulator, a planner) builds the
//! description once and calls the same chain kernel through it:
//!
//! * [`SharedModel`] is the prepared robot alone, immutable and shareable between threads
//!   (`Send + Sync`); its dynamics take an explicit [`Workspace`] (the model/data split of
//!   Pinocchio), so any number of threads may use one `SharedModel`, each with its own
//!   workspace.
//! * [`Model`] is a `SharedModel` together with one `Workspace`: the convenient form for one
//!   thread (its dynamics methods take `&mut self`).
//!
//! Both compute the same quantities with the same formulas (to rounding) as
//! [`fkin_space`](crate::fkin_space), [`jacobian_space`](crate::jacobian_space),
//! [`inverse_dynamics`](crate::inverse_dynamics), [`mass_matrix`](crate::mass_matrix) and
//! [`forward_dynamics`](crate::forward_dynamics), write into caller-owned outputs, and never
//! touch the heap once the workspace is sized.
//!
//! Precomputed: the space-frame screw axes in local-axis form (a frame `Xᵢ` per joint whose
//! z axis is the joint's axis, so `e^{[Sᵢ]θ} = Xᵢ Z(θ) Xᵢ⁻¹` costs one `sin_cos` and a
//! rotation of two columns, and the constants `Xᵢ⁻¹Xᵢ₊₁` and `Xₙ⁻¹M` multiplied once), and
//! for the dynamics (§8.3) the same per-joint description the free functions
//! build on each call: `Aᵢ = [Ad_{M_{0,i}⁻¹}]Sᵢ` prepared alike, `M_{i−1,i}`, the symmetric part
//! of `𝒢ᵢ` (as the ten numbers of a rigid body when it has that form) and `M_{n,n+1}`.
//!
//! The algorithms: the product of exponentials (Eq. 4.14) for [`Model::fkin_space`], Eq. 5.11
//! for [`Model::jacobian_space_into`], the RNEA (Eqs. 8.50–8.56) for
//! [`Model::inverse_dynamics_into`], the composite-rigid-body algorithm for
//! [`Model::mass_matrix_into`] and the articulated-body algorithm for
//! [`Model::forward_dynamics_into`].

use nalgebra::{DMatrix, Matrix4, Matrix6, Vector3, Vector6};

use crate::chain::{self, rp_mul_matrix, Chain, Joint, LocalAxes, Work};
use crate::checks::{check_lists, check_out_shape, check_screw_list, entries};
use crate::spatial::Rp;
use crate::Result;

/// An open chain prepared once for many kinematics and dynamics calls, immutable and
/// shareable between threads (see the module docs). Its dynamics take a [`Workspace`].
///
/// Built from the reference's description of the robot: the home end-effector frame `M`,
/// the space-frame screw axes `Slist` (6×n), the n+1 link frames `Mlist` (`M_{i−1,i}`, at
/// the centres of mass, the last one the end-effector) and the n spatial inertias `Glist`.
/// The methods take joint vectors as slices (`DVector::as_slice()` works), write into the
/// caller's output and check every length first.
#[derive(Clone, Debug)]
pub struct SharedModel {
    /// `M` (its bottom row kept for the product `T·M`).
    home: Matrix4<f64>,
    /// Whether `M` is a rigid transform (bottom row `[0 0 0 1]`), then multiplied into `s`.
    home_in_s: bool,
    /// The space-frame axes `Sᵢ` in local-axis form.
    s: LocalAxes,
    /// The chain of the dynamics.
    chain: Chain<Vec<Joint>>,
}

/// The scratch memory of the dynamics of a [`SharedModel`] (Pinocchio's `Data`): one entry
/// per joint, grown on first use to the model's size (the only allocation), reusable across
/// models and calls. A workspace is used by one call at a time; give each thread its own.
#[derive(Clone, Debug, Default)]
pub struct Workspace {
    work: Vec<Work>,
    /// The derivatives' O(n²) scratch (grown on their first call).
    deriv: Vec<Vector6<f64>>,
    /// The derivatives' mass matrix / Cholesky factor (n²) and θ̈ (n).
    mm: Vec<f64>,
    qdd: Vec<f64>,
    /// `∂θ̈/∂θ`, `∂θ̈/∂θ̇` and `M⁻¹` (3n²) for the Euler-step derivatives.
    fd: Vec<f64>,
}

impl Workspace {
    /// An empty workspace (it grows on first use).
    pub fn new() -> Workspace {
        Workspace::default()
    }

    /// A workspace already sized for chains of `n` joints (the derivatives' scratch grows
    /// on their first call).
    pub fn with_dof(n: usize) -> Workspace {
        Workspace {
            work: vec![Work::ZERO; n],
            ..Workspace::default()
        }
    }

    /// The first n entries, growing the workspace if it is shorter.
    #[inline]
    fn entries(&mut self, n: usize) -> &mut [Work] {
        if self.work.len() < n {
            self.work.resize(n, Work::ZERO);
        }
        &mut self.work[..n]
    }

    /// The workspace of the derivatives for n joints, growing it on first use.
    fn derivatives(&mut self, function: &'static str, n: usize) -> Result<DerivParts<'_>> {
        let len = chain::derivative_scratch_len(n).unwrap_or(usize::MAX);
        if self.deriv.len() < len {
            self.deriv = chain::alloc_vectors(function, n)?;
        }
        if self.work.len() < n {
            self.work.resize(n, Work::ZERO);
        }
        if self.qdd.len() < n {
            self.qdd.resize(n, 0.0);
        }
        Ok(DerivParts {
            work: &mut self.work[..n],
            deriv: &mut self.deriv[..len],
            mm: &mut self.mm,
            qdd: &mut self.qdd[..n],
            fd: &mut self.fd,
        })
    }
}

/// The parts of a [`Workspace`] one derivative call uses.
struct DerivParts<'a> {
    work: &'a mut [Work],
    deriv: &'a mut [Vector6<f64>],
    mm: &'a mut Vec<f64>,
    qdd: &'a mut [f64],
    fd: &'a mut Vec<f64>,
}

/// A joint vector `arg` of length `len` must have one entry per joint.
fn check(function: &'static str, arg: &str, len: usize, n: usize) -> Result<()> {
    entries(function, arg, len, n, "the model", "joints")
}

impl SharedModel {
    /// Prepares the chain `(M, Slist, Mlist, Glist)`.
    ///
    /// # Errors
    ///
    /// [`crate::Error::DimensionMismatch`] if `slist` does not have 6 rows, `mlist` does not
    /// hold n+1 frames or `glist` n inertias (n = columns of `slist`), with the wording of
    /// the reference-shaped functions.
    pub fn new(
        m: &Matrix4<f64>,
        slist: &DMatrix<f64>,
        mlist: &[Matrix4<f64>],
        glist: &[Matrix6<f64>],
    ) -> Result<SharedModel> {
        const F: &str = "Model::new";
        let n = check_screw_list(F, "Slist", slist)?;
        check_lists(F, "Mlist", mlist, "Glist", glist, n)?;
        let home_in_s = m.fixed_view::<1, 4>(3, 0) == nalgebra::RowVector4::new(0.0, 0.0, 0.0, 1.0);
        let tail = if home_in_s { Rp::of(m) } else { Rp::IDENTITY };
        Ok(SharedModel {
            home: *m,
            home_in_s,
            s: LocalAxes::build(slist.as_slice(), &tail),
            chain: Chain::build(mlist, glist, slist.as_slice()),
        })
    }

    /// Number of joints n.
    pub fn dof(&self) -> usize {
        self.chain.joints.len()
    }

    /// A workspace sized for this model.
    pub fn workspace(&self) -> Workspace {
        Workspace::with_dof(self.dof())
    }

    /// Forward kinematics in the space frame (`FKinSpace`, Eq. 4.14):
    /// `T(θ) = e^{[S₁]θ₁} ⋯ e^{[Sₙ]θₙ} M`.
    ///
    /// # Errors
    ///
    /// [`crate::Error::DimensionMismatch`] if `thetalist` does not have n entries.
    pub fn fkin_space(&self, thetalist: &[f64]) -> Result<Matrix4<f64>> {
        check(
            "Model::fkin_space",
            "thetalist",
            thetalist.len(),
            self.dof(),
        )?;
        if self.dof() == 0 {
            return Ok(self.home);
        }
        let t = chain::product(&self.s, thetalist);
        Ok(if self.home_in_s {
            t.matrix()
        } else {
            rp_mul_matrix(&t, &self.home)
        })
    }

    /// The space Jacobian (`JacobianSpace`, Eq. 5.11) into `js` (6×n): column i is
    /// `[Ad_{e^{[S₁]θ₁} ⋯ e^{[S_{i−1}]θ_{i−1}}}] Sᵢ`.
    ///
    /// # Errors
    ///
    /// [`crate::Error::DimensionMismatch`] if `thetalist` does not have n entries or `js`
    /// is not 6×n.
    pub fn jacobian_space_into(&self, thetalist: &[f64], js: &mut DMatrix<f64>) -> Result<()> {
        check_out_shape("Model::jacobian_space_into", "js", js, 6, self.dof())?;
        self.jacobian_space_into_slice(thetalist, js.as_mut_slice())
    }

    /// [`SharedModel::jacobian_space_into`] into a column-major slice of 6n numbers.
    ///
    /// # Errors
    ///
    /// [`crate::Error::DimensionMismatch`] if `thetalist` does not have n entries or `js`
    /// does not have 6n.
    pub fn jacobian_space_into_slice(&self, thetalist: &[f64], js: &mut [f64]) -> Result<()> {
        const F: &str = "Model::jacobian_space_into";
        let n = self.dof();
        check(F, "thetalist", thetalist.len(), n)?;
        entries(F, "js", js.len(), 6 * n, "a 6×n Jacobian", "numbers")?;
        chain::jacobian_space(&self.s, thetalist, js, false);
        Ok(())
    }

    /// Inverse dynamics (`InverseDynamics`, the RNEA of Eqs. 8.50–8.56) into `taulist`:
    /// `τ = M(θ)θ̈ + c(θ, θ̇) + g(θ) + Jᵀ(θ)F_tip`.
    ///
    /// # Errors
    ///
    /// [`crate::Error::DimensionMismatch`] if a joint vector or `taulist` does not have n
    /// entries.
    #[allow(clippy::too_many_arguments)]
    pub fn inverse_dynamics_into(
        &self,
        ws: &mut Workspace,
        thetalist: &[f64],
        dthetalist: &[f64],
        ddthetalist: &[f64],
        g: &Vector3<f64>,
        ftip: &Vector6<f64>,
        taulist: &mut [f64],
    ) -> Result<()> {
        const F: &str = "Model::inverse_dynamics_into";
        let n = self.dof();
        check(F, "thetalist", thetalist.len(), n)?;
        check(F, "dthetalist", dthetalist.len(), n)?;
        check(F, "ddthetalist", ddthetalist.len(), n)?;
        check(F, "taulist", taulist.len(), n)?;
        self.chain.rnea(
            ws.entries(n),
            thetalist,
            Some(dthetalist),
            Some(ddthetalist),
            g,
            Some(ftip),
            taulist,
        );
        Ok(())
    }

    /// The joint-space mass matrix (`MassMatrix`, Eq. 8.1) into `m` (n×n, symmetric), by the
    /// composite-rigid-body algorithm.
    ///
    /// # Errors
    ///
    /// [`crate::Error::DimensionMismatch`] if `thetalist` does not have n entries or `m` is
    /// not n×n.
    pub fn mass_matrix_into(
        &self,
        ws: &mut Workspace,
        thetalist: &[f64],
        m: &mut DMatrix<f64>,
    ) -> Result<()> {
        let n = self.dof();
        check_out_shape("Model::mass_matrix_into", "m", m, n, n)?;
        self.mass_matrix_into_slice(ws, thetalist, m.as_mut_slice())
    }

    /// [`SharedModel::mass_matrix_into`] into a column-major slice of n² numbers.
    ///
    /// # Errors
    ///
    /// [`crate::Error::DimensionMismatch`] if `thetalist` does not have n entries or `m`
    /// does not have n².
    pub fn mass_matrix_into_slice(
        &self,
        ws: &mut Workspace,
        thetalist: &[f64],
        m: &mut [f64],
    ) -> Result<()> {
        const F: &str = "Model::mass_matrix_into";
        let n = self.dof();
        check(F, "thetalist", thetalist.len(), n)?;
        entries(F, "m", m.len(), n * n, "an n×n mass matrix", "numbers")?;
        self.chain.crba(ws.entries(n), thetalist, m);
        Ok(())
    }

    /// Forward dynamics (`ForwardDynamics`, Eq. 8.1 solved for θ̈) into `ddthetalist`, by the
    /// articulated-body algorithm in O(n).
    ///
    /// # Errors
    ///
    /// [`crate::Error::DimensionMismatch`] if a joint vector or `ddthetalist` does not have n
    /// entries; [`crate::Error::Singular`] if the mass matrix is not positive definite (an
    /// articulated inertia `Dᵢ ≤ 64ε·max|Iᴬᵢ|·‖Aᵢ‖₁²`, the test of every ForwardDynamics
    /// path). Non-finite inputs propagate instead.
    #[allow(clippy::too_many_arguments)]
    pub fn forward_dynamics_into(
        &self,
        ws: &mut Workspace,
        thetalist: &[f64],
        dthetalist: &[f64],
        taulist: &[f64],
        g: &Vector3<f64>,
        ftip: &Vector6<f64>,
        ddthetalist: &mut [f64],
    ) -> Result<()> {
        const F: &str = "Model::forward_dynamics_into";
        let n = self.dof();
        check(F, "thetalist", thetalist.len(), n)?;
        check(F, "dthetalist", dthetalist.len(), n)?;
        check(F, "taulist", taulist.len(), n)?;
        check(F, "ddthetalist", ddthetalist.len(), n)?;
        self.chain.aba(
            F,
            ws.entries(n),
            thetalist,
            dthetalist,
            taulist,
            g,
            ftip,
            ddthetalist,
        )
    }

    /// The partial derivatives of the inverse dynamics (`InverseDynamicsDerivatives`,
    /// `docs/SPEC.md` §10) into `dtau_dtheta` and `dtau_ddtheta` (n×n each, entry (i, k) =
    /// `∂τᵢ/∂θₖ`, `∂τᵢ/∂θ̇ₖ`). O(n²); allocation-free once `ws` has grown to the model.
    ///
    /// # Errors
    ///
    /// [`crate::Error::DimensionMismatch`] if a joint vector does not have n entries or an
    /// output is not n×n; [`crate::Error::InvalidArgument`] if the workspace cannot grow.
    #[allow(clippy::too_many_arguments)]
    pub fn inverse_dynamics_derivatives_into(
        &self,
        ws: &mut Workspace,
        thetalist: &[f64],
        dthetalist: &[f64],
        ddthetalist: &[f64],
        g: &Vector3<f64>,
        ftip: &Vector6<f64>,
        dtau_dtheta: &mut DMatrix<f64>,
        dtau_ddtheta: &mut DMatrix<f64>,
    ) -> Result<()> {
        const F: &str = "Model::inverse_dynamics_derivatives_into";
        let n = self.dof();
        check_out_shape(F, "dtau_dtheta", dtau_dtheta, n, n)?;
        check_out_shape(F, "dtau_ddtheta", dtau_ddtheta, n, n)?;
        self.inverse_dynamics_derivatives_into_slice(
            ws,
            thetalist,
            dthetalist,
            ddthetalist,
            g,
            ftip,
            dtau_dtheta.as_mut_slice(),
            dtau_ddtheta.as_mut_slice(),
        )
    }

    /// [`SharedModel::inverse_dynamics_derivatives_into`] into column-major slices of n²
    /// numbers each.
    ///
    /// # Errors
    ///
    /// [`crate::Error::DimensionMismatch`] if a joint vector does not have n entries or an
    /// output does not have n²; [`crate::Error::InvalidArgument`] if the workspace cannot
    /// grow.
    #[allow(clippy::too_many_arguments)]
    pub fn inverse_dynamics_derivatives_into_slice(
        &self,
        ws: &mut Workspace,
        thetalist: &[f64],
        dthetalist: &[f64],
        ddthetalist: &[f64],
        g: &Vector3<f64>,
        ftip: &Vector6<f64>,
        dtau_dtheta: &mut [f64],
        dtau_ddtheta: &mut [f64],
    ) -> Result<()> {
        const F: &str = "Model::inverse_dynamics_derivatives_into";
        let n = self.dof();
        check(F, "thetalist", thetalist.len(), n)?;
        check(F, "dthetalist", dthetalist.len(), n)?;
        check(F, "ddthetalist", ddthetalist.len(), n)?;
        let nn = n * n;
        entries(
            F,
            "dtau_dtheta",
            dtau_dtheta.len(),
            nn,
            "an n×n matrix",
            "numbers",
        )?;
        entries(
            F,
            "dtau_ddtheta",
            dtau_ddtheta.len(),
            nn,
            "an n×n matrix",
            "numbers",
        )?;
        let p = ws.derivatives(F, n)?;
        self.chain.rnea_derivatives(
            p.work,
            p.deriv,
            false,
            thetalist,
            dthetalist,
            ddthetalist,
            g,
            ftip,
            dtau_dtheta,
            dtau_ddtheta,
        );
        Ok(())
    }

    /// The partial derivatives of the forward dynamics (`ForwardDynamicsDerivatives`,
    /// `docs/SPEC.md` §10) into `dddtheta_dtheta`, `dddtheta_ddtheta` and `dddtheta_dtau`
    /// (`= M(θ)⁻¹`), n×n each. Allocation-free once `ws` has grown to the model.
    ///
    /// # Errors
    ///
    /// [`crate::Error::DimensionMismatch`] if a joint vector does not have n entries or an
    /// output is not n×n; [`crate::Error::Singular`] if the mass matrix is not positive
    /// definite (the test of [`SharedModel::forward_dynamics_into`]);
    /// [`crate::Error::InvalidArgument`] if the workspace cannot grow.
    #[allow(clippy::too_many_arguments)]
    pub fn forward_dynamics_derivatives_into(
        &self,
        ws: &mut Workspace,
        thetalist: &[f64],
        dthetalist: &[f64],
        taulist: &[f64],
        g: &Vector3<f64>,
        ftip: &Vector6<f64>,
        dddtheta_dtheta: &mut DMatrix<f64>,
        dddtheta_ddtheta: &mut DMatrix<f64>,
        dddtheta_dtau: &mut DMatrix<f64>,
    ) -> Result<()> {
        const F: &str = "Model::forward_dynamics_derivatives_into";
        let n = self.dof();
        check_out_shape(F, "dddtheta_dtheta", dddtheta_dtheta, n, n)?;
        check_out_shape(F, "dddtheta_ddtheta", dddtheta_ddtheta, n, n)?;
        check_out_shape(F, "dddtheta_dtau", dddtheta_dtau, n, n)?;
        self.forward_dynamics_derivatives_into_slice(
            ws,
            thetalist,
            dthetalist,
            taulist,
            g,
            ftip,
            dddtheta_dtheta.as_mut_slice(),
            dddtheta_ddtheta.as_mut_slice(),
            dddtheta_dtau.as_mut_slice(),
        )
    }

    /// [`SharedModel::forward_dynamics_derivatives_into`] into column-major slices of n²
    /// numbers each.
    ///
    /// # Errors
    ///
    /// As [`SharedModel::forward_dynamics_derivatives_into`], an output of the wrong length
    /// being [`crate::Error::DimensionMismatch`].
    #[allow(clippy::too_many_arguments)]
    pub fn forward_dynamics_derivatives_into_slice(
        &self,
        ws: &mut Workspace,
        thetalist: &[f64],
        dthetalist: &[f64],
        taulist: &[f64],
        g: &Vector3<f64>,
        ftip: &Vector6<f64>,
        dddtheta_dtheta: &mut [f64],
        dddtheta_ddtheta: &mut [f64],
        dddtheta_dtau: &mut [f64],
    ) -> Result<()> {
        const F: &str = "Model::forward_dynamics_derivatives_into";
        let n = self.dof();
        check(F, "thetalist", thetalist.len(), n)?;
        check(F, "dthetalist", dthetalist.len(), n)?;
        check(F, "taulist", taulist.len(), n)?;
        let nn = n * n;
        for (name, len) in [
            ("dddtheta_dtheta", dddtheta_dtheta.len()),
            ("dddtheta_ddtheta", dddtheta_ddtheta.len()),
            ("dddtheta_dtau", dddtheta_dtau.len()),
        ] {
            entries(F, name, len, nn, "an n×n matrix", "numbers")?;
        }
        let p = ws.derivatives(F, n)?;
        self.chain.aba_derivatives(
            F,
            p.work,
            p.deriv,
            p.mm,
            p.qdd,
            thetalist,
            dthetalist,
            taulist,
            g,
            ftip,
            dddtheta_dtheta,
            dddtheta_ddtheta,
            dddtheta_dtau,
        )
    }

    /// The linearisation of one Euler step of the forward dynamics (`EulerStepDerivatives`,
    /// [`crate::euler_step_derivatives`]) into `a` (2n×2n) and `b` (2n×n).
    /// Allocation-free once `ws` has grown to the model.
    ///
    /// # Errors
    ///
    /// As [`SharedModel::forward_dynamics_derivatives_into`] (outputs of the wrong shape
    /// included), then [`crate::Error::InvalidArgument`] if `dt` is not > 0.
    #[allow(clippy::too_many_arguments)]
    pub fn euler_step_derivatives_into(
        &self,
        ws: &mut Workspace,
        thetalist: &[f64],
        dthetalist: &[f64],
        taulist: &[f64],
        g: &Vector3<f64>,
        ftip: &Vector6<f64>,
        dt: f64,
        a: &mut DMatrix<f64>,
        b: &mut DMatrix<f64>,
    ) -> Result<()> {
        const F: &str = "Model::euler_step_derivatives_into";
        let n = self.dof();
        check_out_shape(F, "A", a, 2 * n, 2 * n)?;
        check_out_shape(F, "B", b, 2 * n, n)?;
        self.euler_step_derivatives_into_slice(
            ws,
            thetalist,
            dthetalist,
            taulist,
            g,
            ftip,
            dt,
            a.as_mut_slice(),
            b.as_mut_slice(),
        )
    }

    /// [`SharedModel::euler_step_derivatives_into`] into column-major slices of 4n² and 2n²
    /// numbers.
    ///
    /// # Errors
    ///
    /// As [`SharedModel::euler_step_derivatives_into`].
    #[allow(clippy::too_many_arguments)]
    pub fn euler_step_derivatives_into_slice(
        &self,
        ws: &mut Workspace,
        thetalist: &[f64],
        dthetalist: &[f64],
        taulist: &[f64],
        g: &Vector3<f64>,
        ftip: &Vector6<f64>,
        dt: f64,
        a: &mut [f64],
        b: &mut [f64],
    ) -> Result<()> {
        const F: &str = "Model::euler_step_derivatives_into";
        let n = self.dof();
        check(F, "thetalist", thetalist.len(), n)?;
        check(F, "dthetalist", dthetalist.len(), n)?;
        check(F, "taulist", taulist.len(), n)?;
        entries(F, "A", a.len(), 4 * n * n, "a 2n×2n matrix", "numbers")?;
        entries(F, "B", b.len(), 2 * n * n, "a 2n×n matrix", "numbers")?;
        crate::checks::check_dt(F, dt)?;
        let p = ws.derivatives(F, n)?;
        let nn = n * n;
        p.fd.resize(3 * nn, 0.0);
        let (dq, rest) = p.fd.split_at_mut(nn);
        let (dqd, minv) = rest.split_at_mut(nn);
        self.chain.aba_derivatives(
            F, p.work, p.deriv, p.mm, p.qdd, thetalist, dthetalist, taulist, g, ftip, dq, dqd, minv,
        )?;
        crate::dynamics::step_blocks(n, dt, dq, dqd, minv, a, b);
        Ok(())
    }
}

/// A [`SharedModel`] with its own [`Workspace`]: the single-thread form, whose dynamics
/// methods take `&mut self` (see the module docs).
#[derive(Clone, Debug)]
pub struct Model {
    shared: SharedModel,
    ws: Workspace,
}

impl From<SharedModel> for Model {
    fn from(shared: SharedModel) -> Model {
        let ws = shared.workspace();
        Model { shared, ws }
    }
}

impl Model {
    /// Prepares the chain `(M, Slist, Mlist, Glist)` ([`SharedModel::new`]).
    ///
    /// # Errors
    ///
    /// [`crate::Error::DimensionMismatch`] if `slist` does not have 6 rows, `mlist` does not
    /// hold n+1 frames or `glist` n inertias (n = columns of `slist`).
    pub fn new(
        m: &Matrix4<f64>,
        slist: &DMatrix<f64>,
        mlist: &[Matrix4<f64>],
        glist: &[Matrix6<f64>],
    ) -> Result<Model> {
        SharedModel::new(m, slist, mlist, glist).map(Model::from)
    }

    /// The immutable, shareable model.
    pub fn shared(&self) -> &SharedModel {
        &self.shared
    }

    /// The shareable model, without the workspace.
    pub fn into_shared(self) -> SharedModel {
        self.shared
    }

    /// Number of joints n.
    pub fn dof(&self) -> usize {
        self.shared.dof()
    }

    /// [`SharedModel::fkin_space`].
    ///
    /// # Errors
    ///
    /// [`crate::Error::DimensionMismatch`] if `thetalist` does not have n entries.
    pub fn fkin_space(&self, thetalist: &[f64]) -> Result<Matrix4<f64>> {
        self.shared.fkin_space(thetalist)
    }

    /// [`SharedModel::jacobian_space_into`].
    ///
    /// # Errors
    ///
    /// [`crate::Error::DimensionMismatch`] if `thetalist` does not have n entries or `js` is not 6×n.
    pub fn jacobian_space_into(&self, thetalist: &[f64], js: &mut DMatrix<f64>) -> Result<()> {
        self.shared.jacobian_space_into(thetalist, js)
    }

    /// [`SharedModel::inverse_dynamics_into`] with the model's workspace.
    ///
    /// # Errors
    ///
    /// [`crate::Error::DimensionMismatch`] if a joint vector or `taulist` does not have n
    /// entries.
    #[allow(clippy::too_many_arguments)]
    pub fn inverse_dynamics_into(
        &mut self,
        thetalist: &[f64],
        dthetalist: &[f64],
        ddthetalist: &[f64],
        g: &Vector3<f64>,
        ftip: &Vector6<f64>,
        taulist: &mut [f64],
    ) -> Result<()> {
        self.shared.inverse_dynamics_into(
            &mut self.ws,
            thetalist,
            dthetalist,
            ddthetalist,
            g,
            ftip,
            taulist,
        )
    }

    /// [`SharedModel::mass_matrix_into`] with the model's workspace.
    ///
    /// # Errors
    ///
    /// [`crate::Error::DimensionMismatch`] if `thetalist` does not have n entries or `m` is
    /// not n×n.
    pub fn mass_matrix_into(&mut self, thetalist: &[f64], m: &mut DMatrix<f64>) -> Result<()> {
        self.shared.mass_matrix_into(&mut self.ws, thetalist, m)
    }

    /// [`SharedModel::forward_dynamics_into`] with the model's workspace.
    ///
    /// # Errors
    ///
    /// [`crate::Error::DimensionMismatch`] if a joint vector or `ddthetalist` does not have n
    /// entries; [`crate::Error::Singular`] if the mass matrix is not positive definite.
    #[allow(clippy::too_many_arguments)]
    pub fn forward_dynamics_into(
        &mut self,
        thetalist: &[f64],
        dthetalist: &[f64],
        taulist: &[f64],
        g: &Vector3<f64>,
        ftip: &Vector6<f64>,
        ddthetalist: &mut [f64],
    ) -> Result<()> {
        self.shared.forward_dynamics_into(
            &mut self.ws,
            thetalist,
            dthetalist,
            taulist,
            g,
            ftip,
            ddthetalist,
        )
    }

    /// [`SharedModel::inverse_dynamics_derivatives_into`] with the model's workspace.
    ///
    /// # Errors
    ///
    /// As [`SharedModel::inverse_dynamics_derivatives_into`].
    #[allow(clippy::too_many_arguments)]
    pub fn inverse_dynamics_derivatives_into(
        &mut self,
        thetalist: &[f64],
        dthetalist: &[f64],
        ddthetalist: &[f64],
        g: &Vector3<f64>,
        ftip: &Vector6<f64>,
        dtau_dtheta: &mut DMatrix<f64>,
        dtau_ddtheta: &mut DMatrix<f64>,
    ) -> Result<()> {
        self.shared.inverse_dynamics_derivatives_into(
            &mut self.ws,
            thetalist,
            dthetalist,
            ddthetalist,
            g,
            ftip,
            dtau_dtheta,
            dtau_ddtheta,
        )
    }

    /// [`SharedModel::forward_dynamics_derivatives_into`] with the model's workspace.
    ///
    /// # Errors
    ///
    /// As [`SharedModel::forward_dynamics_derivatives_into`].
    #[allow(clippy::too_many_arguments)]
    pub fn forward_dynamics_derivatives_into(
        &mut self,
        thetalist: &[f64],
        dthetalist: &[f64],
        taulist: &[f64],
        g: &Vector3<f64>,
        ftip: &Vector6<f64>,
        dddtheta_dtheta: &mut DMatrix<f64>,
        dddtheta_ddtheta: &mut DMatrix<f64>,
        dddtheta_dtau: &mut DMatrix<f64>,
    ) -> Result<()> {
        self.shared.forward_dynamics_derivatives_into(
            &mut self.ws,
            thetalist,
            dthetalist,
            taulist,
            g,
            ftip,
            dddtheta_dtheta,
            dddtheta_ddtheta,
            dddtheta_dtau,
        )
    }

    /// [`SharedModel::euler_step_derivatives_into`] with the model's workspace.
    ///
    /// # Errors
    ///
    /// As [`SharedModel::euler_step_derivatives_into`].
    #[allow(clippy::too_many_arguments)]
    pub fn euler_step_derivatives_into(
        &mut self,
        thetalist: &[f64],
        dthetalist: &[f64],
        taulist: &[f64],
        g: &Vector3<f64>,
        ftip: &Vector6<f64>,
        dt: f64,
        a: &mut DMatrix<f64>,
        b: &mut DMatrix<f64>,
    ) -> Result<()> {
        self.shared.euler_step_derivatives_into(
            &mut self.ws,
            thetalist,
            dthetalist,
            taulist,
            g,
            ftip,
            dt,
            a,
            b,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DVector;

    /// A 3-joint chain with a revolute axis off the origin, a prismatic axis and an axis
    /// of non-unit ω, off-diagonal inertias: the model must agree with the reference-shaped
    /// functions on all of it.
    type Robot = (
        Matrix4<f64>,
        DMatrix<f64>,
        Vec<Matrix4<f64>>,
        Vec<Matrix6<f64>>,
    );

    fn robot() -> Robot {
        let slist = DMatrix::from_column_slice(
            6,
            3,
            &[
                0.0, 0.0, 1.0, 0.0, -0.3, 0.0, 0.0, 0.0, 0.0, 0.6, 0.0, 0.8, 0.0, 2.0, 0.0, -0.5,
                0.0, 0.4,
            ],
        );
        let frame = |x: f64, y: f64, z: f64, a: f64| {
            let (s, c) = a.sin_cos();
            Matrix4::new(
                c, -s, 0.0, x, s, c, 0.0, y, 0.0, 0.0, 1.0, z, 0.0, 0.0, 0.0, 1.0,
            )
        };
        let mlist = vec![
            frame(0.1, 0.2, 0.3, 0.4),
            frame(0.0, 0.5, 0.1, -0.7),
            frame(0.3, 0.0, 0.2, 1.1),
            frame(0.0, 0.0, 0.15, 0.0),
        ];
        let m = mlist.iter().fold(Matrix4::identity(), |acc, x| acc * x);
        let inertia = |d: [f64; 3], off: f64, mass: f64| {
            let mut g = Matrix6::zeros();
            g[(0, 0)] = d[0];
            g[(1, 1)] = d[1];
            g[(2, 2)] = d[2];
            g[(0, 1)] = off;
            g[(1, 0)] = off;
            for k in 3..6 {
                g[(k, k)] = mass;
            }
            g
        };
        let glist = vec![
            inertia([0.02, 0.03, 0.04], 0.001, 2.0),
            inertia([0.05, 0.02, 0.03], -0.002, 1.5),
            inertia([0.01, 0.01, 0.02], 0.0005, 0.8),
        ];
        (m, slist, mlist, glist)
    }

    fn close(a: &[f64], b: &[f64]) {
        assert_eq!(a.len(), b.len());
        for (x, y) in a.iter().zip(b) {
            assert!((x - y).abs() <= 1e-12 * y.abs().max(1.0), "{x} vs {y}");
        }
    }

    #[test]
    fn agrees_with_the_reference_shaped_functions() {
        let (m, slist, mlist, glist) = robot();
        let mut model = Model::new(&m, &slist, &mlist, &glist).unwrap();
        assert_eq!(model.dof(), 3);
        let g = Vector3::new(0.0, -1.0, -9.81);
        let ftip = Vector6::new(0.1, -0.2, 0.3, 1.0, 2.0, -3.0);
        for k in 0..5 {
            let x = k as f64;
            let th = DVector::from_vec(vec![0.3 + x, -1.2 + 0.5 * x, 0.7 - 0.3 * x]);
            let dth = DVector::from_vec(vec![0.5, -0.4 * x, 1.1]);
            let ddth = DVector::from_vec(vec![-1.0, 2.0, 0.5 * x]);
            let tau = DVector::from_vec(vec![1.0, -2.0, 0.3 * x]);

            close(
                model.fkin_space(th.as_slice()).unwrap().as_slice(),
                crate::fkin_space(&m, &slist, &th).unwrap().as_slice(),
            );

            let mut js = DMatrix::zeros(6, 3);
            model.jacobian_space_into(th.as_slice(), &mut js).unwrap();
            close(
                js.as_slice(),
                crate::jacobian_space(&slist, &th).unwrap().as_slice(),
            );

            let mut out = [0.0; 3];
            model
                .inverse_dynamics_into(
                    th.as_slice(),
                    dth.as_slice(),
                    ddth.as_slice(),
                    &g,
                    &ftip,
                    &mut out,
                )
                .unwrap();
            let want = crate::inverse_dynamics(&th, &dth, &ddth, &g, &ftip, &mlist, &glist, &slist)
                .unwrap();
            close(&out, want.as_slice());

            let mut mm = DMatrix::zeros(3, 3);
            model.mass_matrix_into(th.as_slice(), &mut mm).unwrap();
            close(
                mm.as_slice(),
                crate::mass_matrix(&th, &mlist, &glist, &slist)
                    .unwrap()
                    .as_slice(),
            );

            model
                .forward_dynamics_into(
                    th.as_slice(),
                    dth.as_slice(),
                    tau.as_slice(),
                    &g,
                    &ftip,
                    &mut out,
                )
                .unwrap();
            let want = crate::forward_dynamics(&th, &dth, &tau, &g, &ftip, &mlist, &glist, &slist)
                .unwrap();
            close(&out, want.as_slice());
        }
    }

    /// Expected values from the Python reference (modern_robotics 1.1.1) on `robot()` at
    /// θ = (0.3, −1.2, 0.7), θ̇ = (0.5, 0, 1.1), θ̈ = (−1, 2, 0), τ = (1, −2, 0), with the
    /// g and F_tip below (numpy 2.4.6).
    #[test]
    fn matches_the_python_reference_on_a_mixed_chain() {
        let (m, slist, mlist, glist) = robot();
        let mut model = Model::new(&m, &slist, &mlist, &glist).unwrap();
        let g = Vector3::new(0.0, -1.0, -9.81);
        let ftip = Vector6::new(0.1, -0.2, 0.3, 1.0, 2.0, -3.0);
        let th = [0.3, -1.2, 0.7];
        let (dth, ddth, tau) = ([0.5, 0.0, 1.1], [-1.0, 2.0, 0.0], [1.0, -2.0, 0.0]);
        let near = |a: &[f64], b: &[f64]| {
            for (x, y) in a.iter().zip(b) {
                assert!((x - y).abs() <= 1e-9, "{x} vs {y}");
            }
        };
        let mut out = [0.0; 3];
        model
            .inverse_dynamics_into(&th, &dth, &ddth, &g, &ftip, &mut out)
            .unwrap();
        near(
            &out,
            &[-6.2193389186517924, 21.55289290361285, -6.956417173843173],
        );
        let mut mm = DMatrix::zeros(3, 3);
        model.mass_matrix_into(&th, &mut mm).unwrap();
        near(
            mm.as_slice(),
            &[
                3.2013709282383167,
                -0.868977176102758,
                -0.06171421837126652,
                -0.868977176102758,
                2.3000000000000007,
                -0.37493787273600865,
                -0.061714218371266574,
                -0.37493787273600876,
                0.43420952577629335,
            ],
        );
        model
            .forward_dynamics_into(&th, &dth, &tau, &g, &ftip, &mut out)
            .unwrap();
        near(
            &out,
            &[-0.9928635131683302, -6.875162886844976, 8.358229583015802],
        );
        let t = model.fkin_space(&th).unwrap();
        near(
            t.as_slice(),
            &[
                -0.09886490148593927,
                0.7203111391784908,
                -0.6865694386073127,
                0.0,
                -0.3223721896042533,
                0.6295574597008528,
                0.7069183660825122,
                0.0,
                0.9414360852569519,
                0.291220307860551,
                0.16996714290024106,
                0.0,
                -0.18297490920717652,
                0.4492088336484244,
                -0.6170261809878124,
                1.0,
            ],
        );
    }

    #[test]
    fn general_inertias_match_the_reference_shaped_functions() {
        // A 𝒢 that is not of rigid-body form (unequal translational masses): the CRBA and
        // ABA take the general 6×6 path and must still match the free functions.
        let (m, slist, mlist, mut glist) = robot();
        glist[1][(4, 4)] += 0.25;
        let mut model = Model::new(&m, &slist, &mlist, &glist).unwrap();
        let th = DVector::from_vec(vec![0.4, -0.9, 1.3]);
        let mut mm = DMatrix::zeros(3, 3);
        model.mass_matrix_into(th.as_slice(), &mut mm).unwrap();
        close(
            mm.as_slice(),
            crate::mass_matrix(&th, &mlist, &glist, &slist)
                .unwrap()
                .as_slice(),
        );
    }

    /// The reference's MassMatrix is not symmetric for a non-symmetric `Glist` and its
    /// ForwardDynamics does not invert its InverseDynamics; here every algorithm uses the
    /// symmetric part `½(𝒢 + 𝒢ᵀ)`: the answers are those of the symmetrised `Glist`, the
    /// mass matrix is symmetric and FD∘ID is the identity, in the free functions and the
    /// model alike.
    #[test]
    fn non_symmetric_inertias_use_the_symmetric_part() {
        let (m, slist, mlist, glist) = robot();
        let mut skewed = glist.clone();
        skewed[0][(0, 4)] += 0.3;
        skewed[0][(4, 0)] -= 0.3;
        skewed[2][(1, 2)] += 0.01;
        skewed[2][(2, 1)] -= 0.01;
        skewed[1][(3, 5)] += 0.2;
        let sym: Vec<Matrix6<f64>> = skewed.iter().map(|g| (g + g.transpose()) * 0.5).collect();
        let th = DVector::from_vec(vec![0.4, -0.9, 1.3]);
        let dth = DVector::from_vec(vec![0.2, 0.5, -0.7]);
        let ddth = DVector::from_vec(vec![1.0, -0.5, 2.0]);
        let g = Vector3::new(0.0, 0.0, -9.81);
        let ftip = Vector6::new(0.1, 0.2, -0.3, 1.0, 0.5, 2.0);
        let mm = crate::mass_matrix(&th, &mlist, &skewed, &slist).unwrap();
        assert_eq!(mm, mm.transpose());
        let want = crate::mass_matrix(&th, &mlist, &sym, &slist).unwrap();
        close(mm.as_slice(), want.as_slice());
        let tau =
            crate::inverse_dynamics(&th, &dth, &ddth, &g, &ftip, &mlist, &skewed, &slist).unwrap();
        let back =
            crate::forward_dynamics(&th, &dth, &tau, &g, &ftip, &mlist, &skewed, &slist).unwrap();
        close(back.as_slice(), ddth.as_slice());
        let mut model = Model::new(&m, &slist, &mlist, &skewed).unwrap();
        let mut mm2 = DMatrix::zeros(3, 3);
        model.mass_matrix_into(th.as_slice(), &mut mm2).unwrap();
        close(mm2.as_slice(), want.as_slice());
        let mut out = [0.0; 3];
        model
            .forward_dynamics_into(
                th.as_slice(),
                dth.as_slice(),
                tau.as_slice(),
                &g,
                &ftip,
                &mut out,
            )
            .unwrap();
        close(&out, ddth.as_slice());
    }

    /// A shared model is `Send + Sync`, and two threads using one shared model (each with its
    /// own workspace) get the single-thread answers.
    #[test]
    fn shared_model_is_shareable_between_threads() {
        fn assert_sync<T: Send + Sync>(_: &T) {}
        let (m, slist, mlist, glist) = robot();
        let shared = SharedModel::new(&m, &slist, &mlist, &glist).unwrap();
        assert_sync(&shared);
        let g = Vector3::new(0.0, -1.0, -9.81);
        let ftip = Vector6::new(0.1, -0.2, 0.3, 1.0, 2.0, -3.0);
        let state = |k: usize| {
            let x = k as f64 * 0.01;
            ([0.3 + x, -1.2 + x, 0.7 - x], [0.5, -x, 1.1], [1.0, -2.0, x])
        };
        let answer = |ws: &mut Workspace, k: usize| {
            let (th, dth, tau) = state(k);
            let mut out = [0.0; 6];
            shared
                .forward_dynamics_into(ws, &th, &dth, &tau, &g, &ftip, &mut out[..3])
                .unwrap();
            shared
                .inverse_dynamics_into(ws, &th, &dth, &tau, &g, &ftip, &mut out[3..])
                .unwrap();
            (out, shared.fkin_space(&th).unwrap())
        };
        let mut ws = Workspace::new();
        let want: Vec<_> = (0..200).map(|k| answer(&mut ws, k)).collect();
        std::thread::scope(|sc| {
            for _ in 0..2 {
                sc.spawn(|| {
                    let mut ws = shared.workspace();
                    for _ in 0..20 {
                        for (k, w) in want.iter().enumerate() {
                            assert_eq!(&answer(&mut ws, k), w);
                        }
                    }
                });
            }
        });
    }

    /// `Model::new` words a shape error as the reference-shaped functions do.
    #[test]
    fn errors_are_worded_as_in_the_free_functions() {
        let (m, _, mlist, glist) = robot();
        let bad = DMatrix::zeros(5, 3);
        let e = Model::new(&m, &bad, &mlist, &glist).unwrap_err();
        let f = crate::mass_matrix(&DVector::zeros(3), &mlist, &glist, &bad).unwrap_err();
        assert_eq!(e.message(), f.message());
        let (_, slist, _, _) = robot();
        let e = Model::new(&m, &slist, &mlist[..3], &glist).unwrap_err();
        let f = crate::mass_matrix(&DVector::zeros(3), &mlist[..3], &glist, &slist).unwrap_err();
        assert_eq!(e.message(), f.message());
    }

    #[test]
    fn rejects_wrong_shapes() {
        let (m, slist, mlist, glist) = robot();
        let short = &mlist[..3];
        assert_eq!(
            Model::new(&m, &slist, short, &glist)
                .unwrap_err()
                .category(),
            "dimension_mismatch"
        );
        assert_eq!(
            Model::new(&m, &slist, &mlist, &glist[..2])
                .unwrap_err()
                .category(),
            "dimension_mismatch"
        );
        let bad = DMatrix::zeros(5, 3);
        assert_eq!(
            Model::new(&m, &bad, &mlist, &glist).unwrap_err().category(),
            "dimension_mismatch"
        );
        let mut model = Model::new(&m, &slist, &mlist, &glist).unwrap();
        assert!(model.fkin_space(&[0.0; 2]).is_err());
        let mut js = DMatrix::zeros(6, 2);
        assert!(model.jacobian_space_into(&[0.0; 3], &mut js).is_err());
        let mut mm = DMatrix::zeros(3, 2);
        assert!(model.mass_matrix_into(&[0.0; 3], &mut mm).is_err());
        let mut out = [0.0; 2];
        let z = Vector3::zeros();
        let f = Vector6::zeros();
        assert!(model
            .inverse_dynamics_into(&[0.0; 3], &[0.0; 3], &[0.0; 3], &z, &f, &mut out)
            .is_err());
        assert!(model
            .forward_dynamics_into(&[0.0; 3], &[0.0; 3], &[0.0; 3], &z, &f, &mut out)
            .is_err());
    }

    #[test]
    fn singular_mass_matrix_is_an_error() {
        let (m, slist, mlist, mut glist) = robot();
        for gi in glist.iter_mut() {
            *gi = Matrix6::zeros();
        }
        let mut model = Model::new(&m, &slist, &mlist, &glist).unwrap();
        let mut out = [0.0; 3];
        let err = model
            .forward_dynamics_into(
                &[0.1; 3],
                &[0.0; 3],
                &[1.0; 3],
                &Vector3::zeros(),
                &Vector6::zeros(),
                &mut out,
            )
            .unwrap_err();
        assert_eq!(err.category(), "singular");
    }

    #[test]
    fn empty_chain() {
        let m = Matrix4::identity();
        let mut model = Model::new(&m, &DMatrix::zeros(6, 0), &[m], &[]).unwrap();
        assert_eq!(model.fkin_space(&[]).unwrap(), m);
        let mut out: [f64; 0] = [];
        model
            .forward_dynamics_into(
                &[],
                &[],
                &[],
                &Vector3::zeros(),
                &Vector6::zeros(),
                &mut out,
            )
            .unwrap();
        model
            .inverse_dynamics_into(
                &[],
                &[],
                &[],
                &Vector3::zeros(),
                &Vector6::zeros(),
                &mut out,
            )
            .unwrap();
    }
}
