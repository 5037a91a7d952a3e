//! Rigid-body dynamics of open chains (chapter 5 of the course notes; Lynch & Park, *Modern
//! Robotics*, chapter 8), on the book's description of a chain:
//!
//! - `M_{i−1,i}` (`mlist`, n + 1 transforms): the pose of link frame `{i}` in `{i−1}` at the home
//!   configuration, with `{0}` the base and `{n+1}` the end-effector frame;
//! - `Gᵢ` (`glist`, n matrices): the 6 × 6 spatial inertia of link `i` in its own frame `{i}`, in
//!   `[ω; v]` order, so the kinetic energy of link `i` is `½ Vᵢᵀ Gᵢ Vᵢ` for its body twist `Vᵢ`; for
//!   a frame at the centre of mass, `Gᵢ = [[I_b, 0], [0, m 1]]`;
//! - `Sᵢ` (`slist`, 6 × n): the joints' screw axes in the base frame at home.
//!
//! Twists are `[ω; v]` and wrenches `[m; f]` throughout; a tip wrench `F_tip` is the wrench the
//! end effector applies to its surroundings, in `{n+1}`; gravity `g` is a vector in `{0}` (e.g.
//! `(0, 0, −9.81)`).
//!
//! One [`Chain`] holds a validated chain and computes, each by its own algorithm:
//! - inverse dynamics `τ = M(θ) θ̈ + c(θ, θ̇) + g(θ) + Jᵀ(θ) F_tip` by the recursive Newton–Euler
//!   algorithm ([`Chain::inverse_dynamics`]);
//! - the mass matrix `M(θ)` by the composite-rigid-body algorithm ([`Chain::mass_matrix`]) and,
//!   independently, as `Σᵢ Jᵢᵀ Gᵢ Jᵢ` over the links' body Jacobians
//!   ([`Chain::mass_matrix_from_jacobians`]);
//! - forward dynamics `θ̈ = M⁻¹(τ − c − g − Jᵀ F_tip)` by a Cholesky solve
//!   ([`Chain::forward_dynamics`]) and by the articulated-body algorithm in O(n)
//!   ([`Chain::forward_dynamics_aba`]);
//! - the kinetic energy `Σᵢ ½ Vᵢᵀ Gᵢ Vᵢ` from the links' twists ([`Chain::kinetic_energy`]), which
//!   equals `½ θ̇ᵀ M(θ) θ̇`, and the potential energy of gravity ([`Chain::potential_energy`]);
//! - `∂M/∂θ` analytically ([`Chain::mass_matrix_derivatives`]), the Christoffel symbols of the
//!   first kind ([`Chain::christoffel`], notes eq. 5.2.5) and the Coriolis matrix
//!   ([`Chain::coriolis_matrix`], eq. 5.2.9).
//!
//! Inverse dynamics, the mass matrix, forward dynamics by ABA and the kinetic energy run, inside,
//! in a frame per joint with z along its axis and the origin on it (as pinocchio does): there a
//! revolute joint's screw is `[e_z; 0]`, its exponential a turn about z, and a screw's dot product
//! one entry; transforms are kept as rotation and translation and applied to twists, wrenches and
//! inertias by their block formulas instead of 6 × 6 adjoints. Inverse dynamics works link by
//! link in those frames; the mass matrix and ABA put every link in one frame (that of the first
//! joint now, as pinocchio's `WORLD` convention does with the base), where twists add, composite
//! inertias sum without moves and nothing 6 × 6 is carried from link to link. The answers do not
//! depend on the frames (`τᵢ = Fᵢᵀ Aᵢ`, `M` and `θ̈` are invariants); `cargo xtask bench` times
//! them against pinocchio (BENCHMARKS.md). Scratch space for up to 8 joints is on the stack, so a
//! call allocates only its result.
//!
//! Nothing here panics or returns `NaN` for bad input: wrong sizes and non-finite numbers are a
//! [`DynamicsError`] that says which argument is wrong; a mass matrix that is not positive definite
//! (a link with no mass about its joint) is an error of forward dynamics, not a division by zero.
//! [`crate::mr`] has the book's functions (`InverseDynamics`, `MassMatrix`, …) on top of these.

use nalgebra::{DMatrix, DVector, Matrix4, Matrix6, Matrix6xX, Vector3, Vector6};

use crate::{se3, so3};

mod spatial;

use spatial::{FixedXform, JointExp, RigidInertia, Xform};

/// The chain as its fast algorithms see it: each link in its joint's frame `{jᵢ}` (z along the
/// joint axis, origin on it: [`spatial::joint_frame`]), where a revolute joint's screw is `[e_z; 0]`
/// and its exponential a turn about z, like pinocchio's joint frames.
#[derive(Clone, Debug, PartialEq)]
struct JointFrames {
    /// Each joint's exponential by its kind.
    exp: Vec<JointExp>,
    /// `Cᵢ = Kᵢ⁻¹ M_{i−1,i}⁻¹ K_{i−1}` for i = 1 … n + 1 (`K₀ = K_{n+1} = 1`), so that
    /// `T'_{i,i−1} = e^{−[A'ᵢ]θᵢ} Cᵢ` in the joint frames.
    consts: Vec<Xform>,
    /// `Cᵢ⁻¹`, so that the joint frame `{jᵢ}` sits at `T'_{i−1,i} = Cᵢ⁻¹ e^{[A'ᵢ]θᵢ}` in its parent's.
    consts_inv: Vec<FixedXform>,
    /// `A'ᵢ = Ad_{Kᵢ⁻¹} Aᵢ`.
    axes: Vec<Vector6<f64>>,
    /// `Some(k)` when `A'ᵢ` is the unit vector `e_k` (revolute: 2, prismatic: 5), so that
    /// `A'ᵢ · F = F_k`.
    unit_axes: Vec<Option<usize>>,
    /// `G'ᵢ = Ad_{Kᵢ}ᵀ Gᵢ Ad_{Kᵢ}`.
    inertias: Vec<Matrix6<f64>>,
    /// The `G'ᵢ` as rigid bodies' inertias (mass, first moment, rotational inertia), when every
    /// `Gᵢ` is one: the composite-rigid-body algorithm then sums bodies, not 6 × 6 matrices.
    rigid: Option<Vec<RigidInertia>>,
}

impl JointFrames {
    fn new(home_inv: &[Matrix4<f64>], inertias: &[Matrix6<f64>], axes: &[Vector6<f64>]) -> Self {
        let n = axes.len();
        let frames: Vec<(Xform, JointExp, Vector6<f64>)> =
            axes.iter().map(spatial::joint_frame).collect();
        let k = |i: usize| {
            if i == 0 || i > n {
                Xform::identity()
            } else {
                frames[i - 1].0
            }
        };
        let consts: Vec<Xform> = (1..=n + 1)
            .map(|i| {
                k(i).inverse()
                    .then(&Xform::from_matrix(&home_inv[i - 1]))
                    .then(&k(i - 1))
            })
            .collect();
        let rigid = inertias
            .iter()
            .zip(&frames)
            .map(|(g, (k, _, _))| RigidInertia::from_matrix(g).map(|b| b.seen_from(k)))
            .collect();
        Self {
            consts_inv: consts
                .iter()
                .map(|c| FixedXform::new(c.inverse()))
                .collect(),
            consts,
            inertias: inertias
                .iter()
                .zip(&frames)
                .map(|(g, (k, _, _))| k.congruence(g))
                .collect(),
            rigid,
            axes: frames.iter().map(|f| f.2).collect(),
            unit_axes: frames
                .iter()
                .map(|f| match f.1 {
                    JointExp::RevoluteZ => Some(2),
                    JointExp::PrismaticZ => Some(5),
                    JointExp::General(_) => None,
                })
                .collect(),
            exp: frames.into_iter().map(|f| f.1).collect(),
        }
    }

    /// The pose of joint `i`'s frame (0-based `i`) in the first joint's frame, from `previous`,
    /// that of joint `i − 1`: `previous · C⁻¹ · e^{[A']θ}` with this joint's constant `C` and
    /// screw `A'`. Joint 0's pose is the identity, so joint 1's needs no product. CRBA and ABA
    /// walk the chain with it.
    fn pose_in_first(&self, i: usize, previous: &Xform, theta: f64) -> Xform {
        match i {
            0 => Xform::identity(),
            1 => self.exp[1].after(&self.consts_inv[1].xform, theta),
            _ => self.exp[i].after(&self.consts_inv[i].after(previous), theta),
        }
    }

    /// `G'ᵢ V`, by the rigid body's form when every link has one.
    fn inertia_times(&self, i: usize, v: &Vector6<f64>) -> Vector6<f64> {
        match &self.rigid {
            Some(bodies) => bodies[i].apply(v),
            None => self.inertias[i] * v,
        }
    }

    /// `A'ᵢ · F`, one entry of `F` for a revolute or prismatic joint.
    fn axis_dot(&self, i: usize, f: &Vector6<f64>) -> f64 {
        match self.unit_axes[i] {
            Some(k) => f[k],
            None => self.axes[i].dot(f),
        }
    }
}

/// `work` on `n` copies of `fill`: in an array on the stack for up to 8 joints (every preset and
/// bundled robot; one of 3 for the planar arms, whose filling would otherwise cost more than their
/// dynamics), in a `Vec` beyond, so the algorithms allocate nothing per call but their result.
fn with_scratch<T: Copy, R>(n: usize, fill: T, work: impl FnOnce(&mut [T]) -> R) -> R {
    if n <= 3 {
        let mut on_stack = [fill; 3];
        work(&mut on_stack[..n])
    } else if n <= 8 {
        let mut on_stack = [fill; 8];
        work(&mut on_stack[..n])
    } else {
        work(&mut vec![fill; n])
    }
}

/// The largest number of joints a [`Chain`] accepts (a bound on what a user or a file can ask for).
pub const MAX_JOINTS: usize = 64;

/// Why a chain, or an argument of one of its functions, was rejected.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum DynamicsError {
    /// The screw list has no columns.
    #[error("a chain needs at least one joint")]
    NoJoints,
    /// More joints than [`MAX_JOINTS`].
    #[error("a chain may have at most {max} joints, got {got}")]
    TooManyJoints {
        /// The number of joints asked for.
        got: usize,
        /// The limit, [`MAX_JOINTS`].
        max: usize,
    },
    /// An argument of the wrong size.
    #[error("{what} has {got} entries, but this chain needs {expected}")]
    Dimension {
        /// Which argument (e.g. `"θ̇"`, `"glist"`).
        what: &'static str,
        /// Its size.
        got: usize,
        /// The size the chain needs.
        expected: usize,
    },
    /// An argument with a `NaN` or an infinity in it.
    #[error("{what} is not finite (entry {index} is NaN or infinite)")]
    NotFinite {
        /// Which argument.
        what: &'static str,
        /// The first non-finite entry (0-based; for lists of matrices, the matrix).
        index: usize,
    },
    /// A home frame `M_{i−1,i}` that is not a rigid transform.
    #[error("M_{{{index},{next}}} in mlist is not a rigid transform: {reason}", next = index + 1)]
    NotTransform {
        /// `i − 1` of `M_{i−1,i}`.
        index: usize,
        /// What is wrong with it.
        reason: String,
    },
    /// `M(θ)` is not positive definite, so `θ̈` is not determined by the torques.
    #[error(
        "the mass matrix is not positive definite here (a link with no mass or inertia about its \
         joint?), so the accelerations are not determined by the torques"
    )]
    SingularMassMatrix,
}

/// A validated open chain: its home frames, link inertias and joint screws, with the screw axes
/// `Aᵢ = Ad_{M_{0,i}⁻¹} Sᵢ` of the joints in their own link frames computed once.
#[derive(Clone, Debug, PartialEq)]
pub struct Chain {
    /// `M_{i−1,i}⁻¹` for i = 1 … n + 1.
    home_inv: Vec<Matrix4<f64>>,
    /// `Gᵢ` for i = 1 … n.
    inertias: Vec<Matrix6<f64>>,
    /// `Aᵢ`, joint `i`'s screw in `{i}`.
    axes: Vec<Vector6<f64>>,
    /// The same chain in the joints' frames, for RNEA, CRBA and ABA.
    fast: JointFrames,
}

impl Chain {
    /// A chain from the book's lists: `mlist` (`M_{0,1}, …, M_{n,n+1}`), `glist` (`G₁ … Gₙ`) and
    /// `slist` (`S₁ … Sₙ` as columns). Each `Aᵢ = Ad_{M_{0,i}⁻¹} Sᵢ` with
    /// `M_{0,i} = M_{0,1} ⋯ M_{i−1,i}`.
    ///
    /// # Errors
    /// No joints or more than [`MAX_JOINTS`], lists of the wrong length, non-finite entries, or a
    /// home frame that is not a rigid transform.
    pub fn new(
        mlist: &[Matrix4<f64>],
        glist: &[Matrix6<f64>],
        slist: &Matrix6xX<f64>,
    ) -> Result<Self, DynamicsError> {
        let n = slist.ncols();
        if n == 0 {
            return Err(DynamicsError::NoJoints);
        }
        if n > MAX_JOINTS {
            return Err(DynamicsError::TooManyJoints {
                got: n,
                max: MAX_JOINTS,
            });
        }
        size("mlist", mlist.len(), n + 1)?;
        size("glist", glist.len(), n)?;
        finite_list(
            "mlist",
            mlist.iter().map(|m| m.iter().all(|x| x.is_finite())),
        )?;
        finite_list(
            "glist",
            glist.iter().map(|g| g.iter().all(|x| x.is_finite())),
        )?;
        finite_list(
            "slist",
            slist.column_iter().map(|s| s.iter().all(|x| x.is_finite())),
        )?;
        for (index, m) in mlist.iter().enumerate() {
            se3::check_transform(m).map_err(|e| DynamicsError::NotTransform {
                index,
                reason: e.to_string(),
            })?;
        }
        let mut home = Matrix4::identity();
        let mut axes = Vec::with_capacity(n);
        for (i, s) in slist.column_iter().enumerate() {
            home *= mlist[i];
            axes.push(se3::adjoint(&se3::inverse(&home)) * s);
        }
        let home_inv: Vec<Matrix4<f64>> = mlist.iter().map(se3::inverse).collect();
        Ok(Self::from_parts(home_inv, glist.to_vec(), axes))
    }

    /// The chain with its derived fields (the transforms as rotation and translation, the joint
    /// exponentials, the inertias' structure) computed from the three lists.
    fn from_parts(
        home_inv: Vec<Matrix4<f64>>,
        inertias: Vec<Matrix6<f64>>,
        axes: Vec<Vector6<f64>>,
    ) -> Self {
        Self {
            fast: JointFrames::new(&home_inv, &inertias, &axes),
            home_inv,
            inertias,
            axes,
        }
    }

    /// The same chain with every link's spatial inertia multiplied by `factor` (the masses and
    /// rotational inertias alike; the centres of mass stay): a controller's model of an arm whose
    /// masses it gets wrong by that factor. A factor that is not a finite number ≥ 0 gives the chain
    /// unchanged.
    #[must_use]
    pub fn with_scaled_inertia(&self, factor: f64) -> Self {
        if !(factor.is_finite() && factor >= 0.0) {
            return self.clone();
        }
        Self::from_parts(
            self.home_inv.clone(),
            self.inertias.iter().map(|g| g * factor).collect(),
            self.axes.clone(),
        )
    }

    /// The number of joints `n`.
    pub fn dof(&self) -> usize {
        self.axes.len()
    }

    /// Joint `i`'s screw axis `Aᵢ` in its link frame `{i}` (0-based `i`).
    pub fn axis(&self, i: usize) -> Option<&Vector6<f64>> {
        self.axes.get(i)
    }

    /// `T_{i,i−1} = e^{−[Aᵢ]θᵢ} M_{i−1,i}⁻¹` for i = 1 … n, then `T_{n+1,n} = M_{n,n+1}⁻¹`: each link
    /// frame seen from the next one.
    fn link_transforms(&self, theta: &DVector<f64>) -> Vec<Matrix4<f64>> {
        let mut t: Vec<Matrix4<f64>> = self
            .axes
            .iter()
            .zip(theta.iter())
            .zip(&self.home_inv)
            .map(|((a, &q), m_inv)| se3::exp(&(-a * q)) * m_inv)
            .collect();
        t.push(self.home_inv[self.dof()]);
        t
    }

    /// The transforms `T'_{i,i−1} = e^{−[A'ᵢ]θᵢ} Cᵢ` between the joint frames ([`JointFrames`]),
    /// then `T'_{n+1,n} = C_{n+1}`, as rotations and translations.
    fn link_xforms(&self, theta: &DVector<f64>) -> Vec<Xform> {
        let f = &self.fast;
        let mut t = Vec::with_capacity(self.dof() + 1);
        t.extend(
            f.exp
                .iter()
                .zip(theta.iter())
                .zip(&f.consts)
                .map(|((e, &q), c)| e.then(q, c)),
        );
        t.push(f.consts[self.dof()]);
        t
    }

    fn check_state(
        &self,
        theta: &DVector<f64>,
        dtheta: &DVector<f64>,
        g: &Vector3<f64>,
        ftip: &Vector6<f64>,
    ) -> Result<(), DynamicsError> {
        self.joint_vector("θ", theta)?;
        self.joint_vector("θ̇", dtheta)?;
        finite("g", g.iter())?;
        finite("F_tip", ftip.iter())
    }

    /// `Ok` when `v` has one finite entry per joint; otherwise the error that names `what`.
    pub(crate) fn joint_vector(
        &self,
        what: &'static str,
        v: &DVector<f64>,
    ) -> Result<(), DynamicsError> {
        size(what, v.len(), self.dof())?;
        finite(what, v.iter())
    }

    /// Inverse dynamics by the recursive Newton–Euler algorithm (MR eq. 8.50–8.54): the joint
    /// forces and torques `τ` that produce `θ̈` at `(θ, θ̇)` under gravity `g` while the end effector
    /// applies `F_tip`.
    ///
    /// Outward, with `V₀ = 0`, `V̇₀ = [0; −g]`:
    /// `Vᵢ = Ad_{T_{i,i−1}} V_{i−1} + Aᵢ θ̇ᵢ`, `V̇ᵢ = Ad_{T_{i,i−1}} V̇_{i−1} + ad_{Vᵢ} Aᵢ θ̇ᵢ + Aᵢ θ̈ᵢ`;
    /// inward, with `F_{n+1} = F_tip`:
    /// `Fᵢ = Ad_{T_{i+1,i}}ᵀ F_{i+1} + Gᵢ V̇ᵢ − ad_{Vᵢ}ᵀ Gᵢ Vᵢ`, `τᵢ = Fᵢᵀ Aᵢ`.
    ///
    /// # Errors
    /// Vectors of the wrong length or with non-finite entries.
    pub fn inverse_dynamics(
        &self,
        theta: &DVector<f64>,
        dtheta: &DVector<f64>,
        ddtheta: &DVector<f64>,
        g: &Vector3<f64>,
        ftip: &Vector6<f64>,
    ) -> Result<DVector<f64>, DynamicsError> {
        self.check_state(theta, dtheta, g, ftip)?;
        self.joint_vector("θ̈", ddtheta)?;
        let n = self.dof();
        let f = &self.fast;
        let zero = Vector6::zeros();
        let mut tau = DVector::zeros(n);
        // Per link: T_{i,i−1}, Vᵢ, V̇ᵢ.
        with_scratch(n, (Xform::identity(), zero, zero), |links| {
            let mut v = Vector6::zeros();
            let mut vd = se3::stack(&Vector3::zeros(), &(-g));
            for (i, link) in links.iter_mut().enumerate() {
                let t = f.exp[i].then(theta[i], &f.consts[i]);
                let a = &f.axes[i];
                v = t.motion(&v) + a * dtheta[i];
                vd = t.motion(&vd) + spatial::ad(&v, a) * dtheta[i] + a * ddtheta[i];
                *link = (t, v, vd);
            }
            let mut wrench = *ftip;
            let mut outer = f.consts[n];
            for i in (0..n).rev() {
                let (t, v, vd) = &links[i];
                let momentum = f.inertia_times(i, v);
                wrench = outer.force_back(&wrench)
                    + f.inertia_times(i, vd)
                    + spatial::minus_ad_transpose(v, &momentum);
                tau[i] = f.axis_dot(i, &wrench);
                outer = *t;
            }
        });
        Ok(tau)
    }

    /// The mass matrix `M(θ)` by the composite-rigid-body algorithm: the composite inertia of links
    /// `i … n` in `{i}` is `Iᶜᵢ = Gᵢ + Ad_{T_{i+1,i}}ᵀ Iᶜ_{i+1} Ad_{T_{i+1,i}}`; then
    /// `M_{ii} = Aᵢᵀ Iᶜᵢ Aᵢ` and, carrying the wrench `Fᵢ = Iᶜᵢ Aᵢ` inward,
    /// `M_{ji} = M_{ij} = Aⱼᵀ Ad_{T_{i,j}}ᵀ Fᵢ` for `j < i`. Symmetric by construction. When every
    /// `Gᵢ` is a rigid body's (every preset and URDF robot), the same sums run in one frame for all
    /// links instead, where composite bodies add without moves and `M_{ji}` is a dot product
    /// (`mass_matrix_of_bodies`); the answer is the same to rounding.
    ///
    /// # Errors
    /// `θ` of the wrong length or non-finite.
    pub fn mass_matrix(&self, theta: &DVector<f64>) -> Result<DMatrix<f64>, DynamicsError> {
        self.joint_vector("θ", theta)?;
        let n = self.dof();
        if let Some(bodies) = &self.fast.rigid {
            return Ok(self.mass_matrix_of_bodies(theta, bodies));
        }
        let x = self.link_xforms(theta);
        // F_i = Iᶜᵢ Aᵢ from composite inertias carried inward link by link.
        let wrenches: Vec<Vector6<f64>> = {
            let mut composite = self.fast.inertias.clone();
            for i in (0..n - 1).rev() {
                let outer = x[i + 1].congruence(&composite[i + 1]);
                composite[i] += outer;
            }
            composite
                .iter()
                .zip(&self.fast.axes)
                .map(|(c, a)| c * a)
                .collect()
        };
        let mut m = DMatrix::zeros(n, n);
        for (i, f) in wrenches.iter().enumerate() {
            m[(i, i)] = self.fast.axis_dot(i, f);
        }
        // Column by column of the ancestors: at step j every wrench of a link i > j is in {j + 1}
        // and moves to {j}. The moves of one step are independent of each other, so they overlap
        // in the processor (carried link by link they would be one long chain of dependent work).
        let mut wrenches = wrenches;
        for j in (0..n - 1).rev() {
            let x_j = &x[j + 1];
            for (i, f) in wrenches.iter_mut().enumerate().skip(j + 1) {
                *f = x_j.force_back(f);
                let mij = self.fast.axis_dot(j, f);
                m[(i, j)] = mij;
                m[(j, i)] = mij;
            }
        }
        Ok(m)
    }

    /// The composite-rigid-body algorithm when every link is a rigid body, in one frame for all
    /// links (as pinocchio's `WORLD` convention), here the first joint's frame `{j₁}`, which moves
    /// with link 1: `M` does not depend on `θ₁` (its entries are invariants of the frame), so link
    /// 1 needs no move and `θ₁` no sine. With `Tᵢ` the pose of joint frame `{jᵢ}` in `{j₁}`, each
    /// link's body `Bᵢ` is moved there once, the composite bodies are plain sums
    /// `Bᶜᵢ = Bᵢ + Bᶜ_{i+1}`, and with the joint screws there, `Sᵢ = Ad_{Tᵢ} A'ᵢ` (the columns of a
    /// Jacobian), `M_{ji} = Sⱼᵀ Bᶜᵢ Sᵢ` for `j ≤ i`: dot products, where the link-frame recursion
    /// moves every wrench `Iᶜᵢ Aᵢ` through each ancestor.
    fn mass_matrix_of_bodies(&self, theta: &DVector<f64>, bodies: &[RigidInertia]) -> DMatrix<f64> {
        let n = self.dof();
        let f = &self.fast;
        let mut m = DMatrix::zeros(n, n);
        with_scratch(n, (Vector6::zeros(), RigidInertia::zero()), |links| {
            // (Sᵢ, Bᵢ) in {j₁}.
            links[0] = (f.axes[0], bodies[0]);
            let mut pose = Xform::identity();
            for (i, link) in links.iter_mut().enumerate().skip(1) {
                pose = f.pose_in_first(i, &pose, theta[i]);
                *link = (
                    f.exp[i].axis_seen_from(&pose, &f.axes[i]),
                    bodies[i].moved_to(&pose),
                );
            }
            // Column i above the diagonal, then the mirror below it.
            let mut composite = RigidInertia::zero();
            for (i, column) in m.as_mut_slice().chunks_exact_mut(n).enumerate().rev() {
                composite.add(&links[i].1);
                let f_i = composite.apply(&links[i].0);
                for (mji, (s_j, _)) in column.iter_mut().zip(&links[..=i]) {
                    *mji = s_j.dot(&f_i);
                }
            }
        });
        m.fill_lower_triangle_with_upper_triangle();
        m
    }

    /// The mass matrix as `M(θ) = Σᵢ Jᵢᵀ Gᵢ Jᵢ`, with `Jᵢ` the body Jacobian of link `i` in `{i}`
    /// (column `j ≤ i` is `Ad_{T_{i,j}} Aⱼ`, columns `j > i` are zero): the kinetic energy
    /// `Σ ½ Vᵢᵀ Gᵢ Vᵢ` written as `½ θ̇ᵀ M θ̇`. An independent check of [`Self::mass_matrix`].
    ///
    /// # Errors
    /// `θ` of the wrong length or non-finite.
    pub fn mass_matrix_from_jacobians(
        &self,
        theta: &DVector<f64>,
    ) -> Result<DMatrix<f64>, DynamicsError> {
        self.joint_vector("θ", theta)?;
        let n = self.dof();
        let t = self.link_transforms(theta);
        let mut m = DMatrix::zeros(n, n);
        for (jac, g) in self.link_jacobians(&t).iter().zip(&self.inertias) {
            m += jac.transpose() * g * jac;
        }
        Ok(m)
    }

    /// The Coriolis and centripetal torques `c(θ, θ̇)` (MR's `VelQuadraticForces`): inverse dynamics
    /// with `θ̈ = 0`, no gravity and no tip wrench.
    ///
    /// # Errors
    /// As [`Self::inverse_dynamics`].
    pub fn vel_quadratic_forces(
        &self,
        theta: &DVector<f64>,
        dtheta: &DVector<f64>,
    ) -> Result<DVector<f64>, DynamicsError> {
        let zero = DVector::zeros(dtheta.len());
        self.inverse_dynamics(theta, dtheta, &zero, &Vector3::zeros(), &Vector6::zeros())
    }

    /// The gravity torques `g(θ)`, the gradient of the potential energy (MR's `GravityForces`):
    /// inverse dynamics at rest with no tip wrench.
    ///
    /// # Errors
    /// As [`Self::inverse_dynamics`].
    pub fn gravity_forces(
        &self,
        theta: &DVector<f64>,
        g: &Vector3<f64>,
    ) -> Result<DVector<f64>, DynamicsError> {
        let zero = DVector::zeros(theta.len());
        self.inverse_dynamics(theta, &zero, &zero, g, &Vector6::zeros())
    }

    /// The torques `Jᵀ(θ) F_tip` that hold the tip wrench at rest without gravity (MR's
    /// `EndEffectorForces`).
    ///
    /// # Errors
    /// As [`Self::inverse_dynamics`].
    pub fn end_effector_forces(
        &self,
        theta: &DVector<f64>,
        ftip: &Vector6<f64>,
    ) -> Result<DVector<f64>, DynamicsError> {
        let zero = DVector::zeros(theta.len());
        self.inverse_dynamics(theta, &zero, &zero, &Vector3::zeros(), ftip)
    }

    /// Forward dynamics `θ̈ = M(θ)⁻¹ (τ − h)`, with `h = c(θ, θ̇) + g(θ) + Jᵀ F_tip` from
    /// [`Self::inverse_dynamics`] at `θ̈ = 0`, `M` from [`Self::mass_matrix`] and a Cholesky solve.
    ///
    /// # Errors
    /// As [`Self::inverse_dynamics`], and [`DynamicsError::SingularMassMatrix`] where `M(θ)` is not
    /// positive definite.
    pub fn forward_dynamics(
        &self,
        theta: &DVector<f64>,
        dtheta: &DVector<f64>,
        tau: &DVector<f64>,
        g: &Vector3<f64>,
        ftip: &Vector6<f64>,
    ) -> Result<DVector<f64>, DynamicsError> {
        self.joint_vector("τ", tau)?;
        let zero = DVector::zeros(self.dof());
        let h = self.inverse_dynamics(theta, dtheta, &zero, g, ftip)?;
        let m = self.mass_matrix(theta)?;
        let cholesky = m.cholesky().ok_or(DynamicsError::SingularMassMatrix)?;
        let ddtheta = cholesky.solve(&(tau - h));
        finite_accelerations(ddtheta)
    }

    /// Forward dynamics by the articulated-body algorithm (Featherstone), O(n), run in one fixed
    /// frame for all links (as pinocchio's `WORLD` convention; Featherstone's "spatial" frame),
    /// where a link's twist is its parent's plus its joint's and nothing has to be moved from link
    /// to link. The frame is where the first joint's frame `{j₁}` is now, so link 1 needs no move
    /// and gravity is turned into it (`g' = R₀₁ᵀ g`). With `Tᵢ` the pose of joint frame `{jᵢ}`
    /// there, `Sᵢ = Ad_{Tᵢ} A'ᵢ` the joint's screw and `Yᵢ = Ad_{Tᵢ⁻¹}ᵀ G'ᵢ Ad_{Tᵢ⁻¹}` its link's
    /// spatial inertia:
    ///
    /// - outward: `Vᵢ = V_{i−1} + Sᵢ θ̇ᵢ` from `V₀ = 0`, and the velocity-product acceleration
    ///   `cᵢ = ad_{Vᵢ} Sᵢ θ̇ᵢ` (the rate of change of `Sᵢ` times `θ̇ᵢ`);
    /// - inward, from `Iᴬᵢ = Yᵢ`, `pᴬᵢ = −ad_{Vᵢ}ᵀ Yᵢ Vᵢ` (and the tip wrench moved into `{0}` on
    ///   the last link): `Uᵢ = Iᴬᵢ Sᵢ`, `Dᵢ = Sᵢᵀ Uᵢ`, `uᵢ = τᵢ − Sᵢᵀ pᴬᵢ`; the parent receives
    ///   `Iᵃᵢ = Iᴬᵢ − Uᵢ Uᵢᵀ / Dᵢ` and `pᴬᵢ + Iᵃᵢ cᵢ + Uᵢ uᵢ / Dᵢ`;
    /// - outward again from `V̇₀ = [0; −g']`: `a = V̇_{i−1} + cᵢ`, `θ̈ᵢ = (uᵢ − Uᵢᵀ a) / Dᵢ`,
    ///   `V̇ᵢ = a + Sᵢ θ̈ᵢ`.
    ///
    /// # Errors
    /// As [`Self::forward_dynamics`]; a joint whose articulated inertia `Dᵢ` is not positive is
    /// [`DynamicsError::SingularMassMatrix`].
    pub fn forward_dynamics_aba(
        &self,
        theta: &DVector<f64>,
        dtheta: &DVector<f64>,
        tau: &DVector<f64>,
        g: &Vector3<f64>,
        ftip: &Vector6<f64>,
    ) -> Result<DVector<f64>, DynamicsError> {
        self.check_state(theta, dtheta, g, ftip)?;
        self.joint_vector("τ", tau)?;
        let n = self.dof();
        let f = &self.fast;
        // The frozen frame is {j₁} (link 1's joint frame now): gravity turned into it, the rest
        // as in {0}.
        let base_from_first = f.exp[0].after(&f.consts_inv[0].xform, theta[0]);
        let gravity = base_from_first.r.tr_mul(g);
        let zero = Vector6::zeros();
        let mut ddtheta = DVector::zeros(n);
        // Per link: (Sᵢ, cᵢ, Iᴬᵢ, pᴬᵢ), then (Uᵢ, Dᵢ, uᵢ).
        with_scratch(
            n,
            ((zero, zero, Matrix6::zeros(), zero), (zero, 0.0, 0.0)),
            |links| {
                let mut pose = Xform::identity();
                let mut v = Vector6::zeros();
                for (i, (link, _)) in links.iter_mut().enumerate() {
                    pose = f.pose_in_first(i, &pose, theta[i]);
                    let s = f.exp[i].axis_seen_from(&pose, &f.axes[i]);
                    v += s * dtheta[i];
                    let c = spatial::ad(&v, &s) * dtheta[i];
                    let (y, momentum) = if let Some(bodies) = &f.rigid {
                        let body = bodies[i].moved_to(&pose);
                        (body.matrix(), body.apply(&v))
                    } else {
                        let y = pose.inverse().congruence(&f.inertias[i]);
                        (y, y * v)
                    };
                    *link = (s, c, y, spatial::minus_ad_transpose(&v, &momentum));
                }
                let tip = f.consts_inv[n].after(&pose).inverse();
                links[n - 1].0.3 += tip.force_back(ftip);
                for i in (0..n).rev() {
                    let (s, c, ia, pa) = links[i].0;
                    let u_vec = ia * s;
                    let d = s.dot(&u_vec);
                    let u = tau[i] - s.dot(&pa);
                    // Iᴬ is positive semi-definite, so its trace bounds its size (≥ its
                    // largest eigenvalue, ≤ √6 times its Frobenius norm) at a sixth of the work.
                    let scale = 1.0 + ia.trace().abs();
                    if d.is_nan() || d <= 1e-14 * scale {
                        return Err(DynamicsError::SingularMassMatrix);
                    }
                    if i > 0 {
                        let reduced = ia - u_vec * (u_vec.transpose() / d);
                        let bias = pa + reduced * c + u_vec * (u / d);
                        let parent = &mut links[i - 1].0;
                        parent.2 += reduced;
                        parent.3 += bias;
                    }
                    links[i].1 = (u_vec, d, u);
                }
                let mut vd = se3::stack(&Vector3::zeros(), &(-gravity));
                for (i, ((s, c, _, _), (u_vec, d, u))) in links.iter().enumerate() {
                    let a = vd + c;
                    ddtheta[i] = (u - u_vec.dot(&a)) / d;
                    vd = a + s * ddtheta[i];
                }
                Ok(())
            },
        )?;
        finite_accelerations(ddtheta)
    }

    /// The kinetic energy `Σᵢ ½ Vᵢᵀ Gᵢ Vᵢ` from the links' body twists (computed outward as in
    /// [`Self::inverse_dynamics`]); equal to `½ θ̇ᵀ M(θ) θ̇`.
    ///
    /// # Errors
    /// `θ` or `θ̇` of the wrong length or non-finite.
    pub fn kinetic_energy(
        &self,
        theta: &DVector<f64>,
        dtheta: &DVector<f64>,
    ) -> Result<f64, DynamicsError> {
        self.joint_vector("θ", theta)?;
        self.joint_vector("θ̇", dtheta)?;
        let x = self.link_xforms(theta);
        Ok(self
            .link_twists(&x, dtheta)
            .iter()
            .zip(&self.fast.inertias)
            .map(|(v, g)| 0.5 * v.dot(&(g * v)))
            .sum())
    }

    /// The links' body twists `Vᵢ = Ad_{T_{i,i−1}} V_{i−1} + Aᵢ θ̇ᵢ` from `V₀ = 0`, given the
    /// transforms `T_{i,i−1}` of [`Self::link_xforms`].
    fn link_twists(&self, x: &[Xform], dtheta: &DVector<f64>) -> Vec<Vector6<f64>> {
        let mut v = Vector6::zeros();
        self.fast
            .axes
            .iter()
            .zip(x)
            .zip(dtheta.iter())
            .map(|((a, x_i), &w)| {
                v = x_i.motion(&v) + a * w;
                v
            })
            .collect()
    }

    /// The links' body Jacobians `Jᵢ` (6 × n, in `{i}`): column `j ≤ i` is `Ad_{T_{i,j}} Aⱼ`,
    /// columns `j > i` are zero.
    fn link_jacobians(&self, t: &[Matrix4<f64>]) -> Vec<Matrix6xX<f64>> {
        let n = self.dof();
        let mut jac = Matrix6xX::zeros(n);
        let mut out = Vec::with_capacity(n);
        for (i, (t_i, a)) in t.iter().zip(&self.axes).enumerate() {
            jac = se3::adjoint(t_i) * jac;
            jac.set_column(i, a);
            out.push(jac.clone());
        }
        out
    }

    /// The partial derivatives `∂M/∂θₖ` (k = 1 … n), analytically: with `M = Σᵢ Jᵢᵀ Gᵢ Jᵢ`,
    /// `∂M/∂θₖ = Σᵢ (Pᵢₖ + Pᵢₖᵀ)`, `Pᵢₖ = Jᵢᵀ Gᵢ ∂Jᵢ/∂θₖ`, and the derivative of a link Jacobian's
    /// column is `∂Jᵢⱼ/∂θₖ = ad_{Jᵢⱼ} Jᵢₖ` for `j < k ≤ i` (zero otherwise), because
    /// `∂T_{i,j}/∂θₖ = −[Jᵢₖ] T_{i,j}` there.
    ///
    /// # Errors
    /// `θ` of the wrong length or non-finite.
    pub fn mass_matrix_derivatives(
        &self,
        theta: &DVector<f64>,
    ) -> Result<Vec<DMatrix<f64>>, DynamicsError> {
        self.joint_vector("θ", theta)?;
        let n = self.dof();
        let t = self.link_transforms(theta);
        let jacobians = self.link_jacobians(&t);
        let mut out = vec![DMatrix::zeros(n, n); n];
        for (i, (jac, g)) in jacobians.iter().zip(&self.inertias).enumerate() {
            let jt_g = jac.transpose() * g;
            for (k, dm) in out.iter_mut().enumerate().take(i + 1) {
                let mut d_jac = Matrix6xX::zeros(n);
                for j in 0..k {
                    let col = se3::small_adjoint(&jac.column(j).into_owned()) * jac.column(k);
                    d_jac.set_column(j, &col);
                }
                let p = &jt_g * d_jac;
                *dm += &p + p.transpose();
            }
        }
        Ok(out)
    }

    /// The Christoffel symbols of the first kind, `Γᵢⱼₖ = ½ (∂mᵢⱼ/∂θₖ + ∂mᵢₖ/∂θⱼ − ∂mⱼₖ/∂θᵢ)`
    /// (notes eq. 5.2.5, MR eq. 8.8), from [`Self::mass_matrix_derivatives`]: entry `i` is the
    /// n × n matrix `Γᵢ` with `(Γᵢ)ⱼₖ = Γᵢⱼₖ`, so `cᵢ = θ̇ᵀ Γᵢ θ̇`.
    ///
    /// # Errors
    /// `θ` of the wrong length or non-finite.
    pub fn christoffel(&self, theta: &DVector<f64>) -> Result<Vec<DMatrix<f64>>, DynamicsError> {
        let dm = self.mass_matrix_derivatives(theta)?;
        let n = self.dof();
        Ok((0..n)
            .map(|i| {
                DMatrix::from_fn(n, n, |j, k| {
                    0.5 * (dm[k][(i, j)] + dm[j][(i, k)] - dm[i][(j, k)])
                })
            })
            .collect())
    }

    /// The Coriolis matrix `Cᵢⱼ(θ, θ̇) = Σₖ Γᵢⱼₖ(θ) θ̇ₖ` (notes eq. 5.2.9): `C θ̇` is the vector
    /// `c(θ, θ̇)` of [`Self::vel_quadratic_forces`], and `Ṁ − 2C` is skew-symmetric.
    ///
    /// # Errors
    /// `θ` or `θ̇` of the wrong length or non-finite.
    pub fn coriolis_matrix(
        &self,
        theta: &DVector<f64>,
        dtheta: &DVector<f64>,
    ) -> Result<DMatrix<f64>, DynamicsError> {
        self.joint_vector("θ̇", dtheta)?;
        let gamma = self.christoffel(theta)?;
        let n = self.dof();
        Ok(DMatrix::from_fn(n, n, |i, j| {
            (0..n).map(|k| gamma[i][(j, k)] * dtheta[k]).sum()
        }))
    }

    /// The potential energy of gravity `V(θ) = −Σᵢ mᵢ gᵀ p_cᵢ(θ)`, with `p_cᵢ` link `i`'s centre of
    /// mass in `{0}`. Each link's mass `mᵢ` and centre of mass `rᵢ` (in `{i}`) are read from `Gᵢ`:
    /// `Gᵢ = [[I_b, m[r]], [−m[r], m 1]]`, so `mᵢ` is the mean of the lower-right diagonal and
    /// `rᵢ = vee(upper-right block) / mᵢ`. Its gradient is [`Self::gravity_forces`].
    ///
    /// # Errors
    /// `θ` or `g` of the wrong length or non-finite.
    pub fn potential_energy(
        &self,
        theta: &DVector<f64>,
        g: &Vector3<f64>,
    ) -> Result<f64, DynamicsError> {
        self.joint_vector("θ", theta)?;
        finite("g", g.iter())?;
        let t = self.link_transforms(theta);
        let mut base_from_link = Matrix4::identity();
        let mut energy = 0.0;
        for (t_i, gi) in t.iter().zip(&self.inertias) {
            base_from_link *= se3::inverse(t_i);
            let m = (gi[(3, 3)] + gi[(4, 4)] + gi[(5, 5)]) / 3.0;
            if m <= 0.0 {
                continue;
            }
            let r = so3::vee(&gi.fixed_view::<3, 3>(0, 3).into_owned()) / m;
            energy -= m * g.dot(&se3::transform_point(&base_from_link, &r));
        }
        Ok(energy)
    }
}

/// Accelerations that came out non-finite can only mean a (numerically) singular mass matrix.
fn finite_accelerations(ddtheta: DVector<f64>) -> Result<DVector<f64>, DynamicsError> {
    if ddtheta.iter().all(|x| x.is_finite()) {
        Ok(ddtheta)
    } else {
        Err(DynamicsError::SingularMassMatrix)
    }
}

fn size(what: &'static str, got: usize, expected: usize) -> Result<(), DynamicsError> {
    if got == expected {
        Ok(())
    } else {
        Err(DynamicsError::Dimension {
            what,
            got,
            expected,
        })
    }
}

fn finite<'a>(
    what: &'static str,
    mut values: impl Iterator<Item = &'a f64>,
) -> Result<(), DynamicsError> {
    match values.position(|x| !x.is_finite()) {
        None => Ok(()),
        Some(index) => Err(DynamicsError::NotFinite { what, index }),
    }
}

fn finite_list(
    what: &'static str,
    mut all_finite: impl Iterator<Item = bool>,
) -> Result<(), DynamicsError> {
    match all_finite.position(|ok| !ok) {
        None => Ok(()),
        Some(index) => Err(DynamicsError::NotFinite { what, index }),
    }
}
