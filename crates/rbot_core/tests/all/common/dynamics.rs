//! Shared checks of the dynamics identities (`rbot_core::dynamics`), run by proptest natively
//! (`dynamics_properties.rs`) and by the seeded sampler natively and in the browser
//! (`sampled_dynamics.rs`), on random chains: random home frames, link inertias with their centre
//! of mass off the link frame, and revolute or prismatic joints.

#![allow(
    clippy::unreadable_literal,
    reason = "digits as printed by the Modern Robotics library"
)]

use nalgebra::{DMatrix, DVector, Matrix3, Matrix4, Matrix6, Matrix6xX, Vector3, Vector6};
use rbot_core::dynamics::Chain;
use rbot_core::se3;

use super::SplitMix64;
use super::rigid::ensure;

/// The Modern Robotics library's dynamics example (a UR5-like 3-joint arm): `mlist`, `glist`,
/// `slist` as printed in the library's documentation.
pub fn mr_example() -> (Vec<Matrix4<f64>>, Vec<Matrix6<f64>>, Matrix6xX<f64>) {
    let translation =
        |x: f64, y: f64, z: f64| se3::from_parts(&Matrix3::identity(), &Vector3::new(x, y, z));
    let m12 = Matrix4::new(
        0.0, 0.0, 1.0, 0.28, //
        0.0, 1.0, 0.0, 0.13585, //
        -1.0, 0.0, 0.0, 0.0, //
        0.0, 0.0, 0.0, 1.0,
    );
    let mlist = vec![
        translation(0.0, 0.0, 0.089159),
        m12,
        translation(0.0, -0.1197, 0.395),
        translation(0.0, 0.0, 0.14225),
    ];
    let diag =
        |a: f64, b: f64, c: f64, m: f64| Matrix6::from_diagonal(&Vector6::new(a, b, c, m, m, m));
    let glist = vec![
        diag(0.010267, 0.010267, 0.00666, 3.7),
        diag(0.22689, 0.22689, 0.0151074, 8.393),
        diag(0.0494433, 0.0494433, 0.004095, 2.275),
    ];
    let slist = Matrix6xX::from_column_slice(&[
        1.0, 0.0, 1.0, 0.0, 1.0, 0.0, //
        0.0, 1.0, 0.0, -0.089, 0.0, 0.0, //
        0.0, 1.0, 0.0, -0.089, 0.0, 0.425,
    ]);
    (mlist, glist, slist)
}

impl SplitMix64 {
    /// A random rigid transform: any rotation, a translation within ±`reach` per axis.
    pub fn transform_within(&mut self, reach: f64) -> Matrix4<f64> {
        se3::from_parts(&self.rotation(), &self.vector(reach))
    }

    /// A physical spatial inertia in a link frame: mass in [0.2, 5], the rotational inertia of a
    /// solid ellipsoid with semi-axes in [0.02, 0.4] (so the triangle inequalities hold), turned by
    /// a random rotation, about a centre of mass up to 0.2 from the frame's origin:
    /// `G_b = Ad_{T_cb}ᵀ G_c Ad_{T_cb}` (MR eq. 8.42).
    pub fn spatial_inertia(&mut self) -> Matrix6<f64> {
        let m = self.uniform(0.2, 5.0);
        let (a, b, c) = (
            self.uniform(0.02, 0.4),
            self.uniform(0.02, 0.4),
            self.uniform(0.02, 0.4),
        );
        let principal =
            Matrix3::from_diagonal(&Vector3::new(b * b + c * c, a * a + c * c, a * a + b * b))
                * (m / 5.0);
        let r = self.rotation();
        let mut g_c = Matrix6::zeros();
        g_c.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(r * principal * r.transpose()));
        g_c.fixed_view_mut::<3, 3>(3, 3)
            .copy_from(&(Matrix3::identity() * m));
        let b_from_c = se3::from_parts(&Matrix3::identity(), &self.vector(0.2));
        let x = se3::adjoint(&se3::inverse(&b_from_c));
        x.transpose() * g_c * x
    }

    /// A random chain of 1–7 joints (a quarter of them prismatic), with [`Self::spatial_inertia`]
    /// links.
    pub fn chain(&mut self) -> (Chain, String) {
        self.chain_of(false)
    }

    /// A random chain that takes the algorithms' general paths: helical joints (pitch up to ±0.3
    /// m/rad) among the revolute and prismatic ones, and link inertias that are symmetric positive
    /// definite but no rigid body's (a physical inertia plus `0.05 BᵀB` for a random 6 × 6 `B`),
    /// which the book's formulas take as well.
    pub fn general_chain(&mut self) -> (Chain, String) {
        self.chain_of(true)
    }

    fn chain_of(&mut self, general: bool) -> (Chain, String) {
        let n = self.int(1, 7);
        let mlist: Vec<Matrix4<f64>> = (0..=n).map(|_| self.transform_within(0.5)).collect();
        let glist: Vec<Matrix6<f64>> = (0..n)
            .map(|_| {
                let g = self.spatial_inertia();
                if general {
                    let b = Matrix6::from_fn(|_, _| self.uniform(-1.0, 1.0));
                    g + b.transpose() * b * 0.05
                } else {
                    g
                }
            })
            .collect();
        let mut slist = Matrix6xX::zeros(n);
        let mut kinds = String::new();
        for i in 0..n {
            let w = self.unit_vector();
            let kind = self.int(0, 3);
            let s = if kind == 0 {
                kinds.push('P');
                se3::stack(&Vector3::zeros(), &w)
            } else if general && kind == 1 {
                kinds.push('H');
                let pitch = self.uniform(-0.3, 0.3);
                se3::stack(&w, &(-w.cross(&self.vector(0.8)) + w * pitch))
            } else {
                kinds.push('R');
                se3::stack(&w, &(-w.cross(&self.vector(0.8))))
            };
            slist.set_column(i, &s);
        }
        let chain = Chain::new(&mlist, &glist, &slist)
            .unwrap_or_else(|e| panic!("a random chain is valid: {e}"));
        (chain, kinds)
    }

    /// A joint vector of `n` entries in ±`scale`.
    pub fn joints(&mut self, n: usize, scale: f64) -> DVector<f64> {
        DVector::from_fn(n, |_, _| self.uniform(-scale, scale))
    }
}

/// One random state of a chain: `(θ, θ̇, τ, g, F_tip)`.
pub type State = (
    DVector<f64>,
    DVector<f64>,
    DVector<f64>,
    Vector3<f64>,
    Vector6<f64>,
);

/// A random state for `chain`.
pub fn state(rng: &mut SplitMix64, chain: &Chain) -> State {
    let n = chain.dof();
    let g = rng.vector(10.0);
    let ftip = Vector6::from_fn(|_, _| rng.uniform(-2.0, 2.0));
    (
        rng.joints(n, 3.0),
        rng.joints(n, 2.0),
        rng.joints(n, 5.0),
        g,
        ftip,
    )
}

fn relative(a: &DMatrix<f64>, b: &DMatrix<f64>) -> f64 {
    (a - b).norm() / (1.0 + a.norm().max(b.norm()))
}

/// `M(θ)` is symmetric and positive definite.
pub fn mass_matrix_is_symmetric_positive_definite(
    chain: &Chain,
    theta: &DVector<f64>,
) -> Result<(), String> {
    let m = chain.mass_matrix(theta).map_err(|e| e.to_string())?;
    let asym = relative(&m, &m.transpose());
    ensure(asym < 1e-14, || {
        format!("M is not symmetric (relative {asym:e}): {m}")
    })?;
    let smallest = m.clone().symmetric_eigen().eigenvalues.min();
    let cholesky = m.clone().cholesky().is_some();
    ensure(smallest > 0.0 && cholesky, || {
        format!("M is not positive definite (λ_min = {smallest:e}): {m}")
    })
}

/// The composite-rigid-body mass matrix equals `Σ Jᵢᵀ Gᵢ Jᵢ`, and each of its columns equals inverse
/// dynamics with `θ̈ = e_j` at rest without gravity (the book's way).
pub fn mass_matrix_three_ways(chain: &Chain, theta: &DVector<f64>) -> Result<(), String> {
    let crba = chain.mass_matrix(theta).map_err(|e| e.to_string())?;
    let jac = chain
        .mass_matrix_from_jacobians(theta)
        .map_err(|e| e.to_string())?;
    let n = chain.dof();
    let zero = DVector::zeros(n);
    let columns: Vec<DVector<f64>> = (0..n)
        .map(|j| {
            let mut e = DVector::zeros(n);
            e[j] = 1.0;
            chain.inverse_dynamics(theta, &zero, &e, &Vector3::zeros(), &Vector6::zeros())
        })
        .collect::<Result<_, _>>()
        .map_err(|e| e.to_string())?;
    let rnea = DMatrix::from_columns(&columns);
    let (d1, d2) = (relative(&crba, &jac), relative(&crba, &rnea));
    ensure(d1 < 1e-12 && d2 < 1e-12, || {
        format!("CRBA {crba} vs Σ JᵀGJ {jac} ({d1:e}) vs RNEA columns {rnea} ({d2:e})")
    })
}

/// Inverse dynamics undoes forward dynamics: `RNEA(θ, θ̇, FD(θ, θ̇, τ)) = τ`.
pub fn inverse_dynamics_inverts_forward_dynamics(chain: &Chain, s: &State) -> Result<(), String> {
    let (theta, dtheta, tau, g, ftip) = s;
    let dd = chain
        .forward_dynamics(theta, dtheta, tau, g, ftip)
        .map_err(|e| e.to_string())?;
    let back = chain
        .inverse_dynamics(theta, dtheta, &dd, g, ftip)
        .map_err(|e| e.to_string())?;
    let scale =
        1.0 + tau.norm() + chain.mass_matrix(theta).map_err(|e| e.to_string())?.norm() * dd.norm();
    let err = (&back - tau).norm() / scale;
    ensure(err < 1e-10, || {
        format!("τ = {tau} but RNEA(FD(τ)) = {back} (relative {err:e})")
    })
}

/// The articulated-body algorithm agrees with the Cholesky solve.
pub fn aba_matches_cholesky(chain: &Chain, s: &State) -> Result<(), String> {
    let (theta, dtheta, tau, g, ftip) = s;
    let a = chain
        .forward_dynamics(theta, dtheta, tau, g, ftip)
        .map_err(|e| e.to_string())?;
    let b = chain
        .forward_dynamics_aba(theta, dtheta, tau, g, ftip)
        .map_err(|e| e.to_string())?;
    let err = (&a - &b).norm() / (1.0 + a.norm());
    ensure(err < 1e-9, || {
        format!("Cholesky θ̈ = {a}, ABA θ̈ = {b} (relative {err:e})")
    })
}

/// `Σ ½ Vᵢᵀ Gᵢ Vᵢ = ½ θ̇ᵀ M(θ) θ̇`.
pub fn kinetic_energy_is_the_mass_matrix_form(chain: &Chain, s: &State) -> Result<(), String> {
    let (theta, dtheta, ..) = s;
    let k = chain
        .kinetic_energy(theta, dtheta)
        .map_err(|e| e.to_string())?;
    let m = chain.mass_matrix(theta).map_err(|e| e.to_string())?;
    let quadratic = 0.5 * dtheta.dot(&(&m * dtheta));
    ensure(
        (k - quadratic).abs() <= 1e-12 * (1.0 + quadratic.abs()),
        || format!("Σ ½VᵀGV = {k}, ½θ̇ᵀMθ̇ = {quadratic}"),
    )?;
    ensure(k >= 0.0, || format!("negative kinetic energy {k}"))
}

/// The power balance: the rate of change of kinetic energy along a motion equals the power of the
/// joint torques minus that of gravity and the tip wrench, `dK/dt = θ̇ᵀ(τ − g(θ) − Jᵀ F_tip)`,
/// checked with a central difference of `K` along `θ(t)` with `θ̈` from forward dynamics.
pub fn power_balance_holds(chain: &Chain, s: &State) -> Result<(), String> {
    let (theta, dtheta, tau, g, ftip) = s;
    let err = |e: rbot_core::dynamics::DynamicsError| e.to_string();
    let dd = chain
        .forward_dynamics(theta, dtheta, tau, g, ftip)
        .map_err(err)?;
    let h = 1e-6;
    let k_at = |sign: f64| {
        let th = theta + dtheta * (sign * h) + &dd * (0.5 * h * h);
        let dth = dtheta + &dd * (sign * h);
        chain.kinetic_energy(&th, &dth)
    };
    let dk = (k_at(1.0).map_err(err)? - k_at(-1.0).map_err(err)?) / (2.0 * h);
    let gravity = chain.gravity_forces(theta, g).map_err(err)?;
    let tip = chain.end_effector_forces(theta, ftip).map_err(err)?;
    let power = dtheta.dot(&(tau - gravity - tip));
    let scale = 1.0 + power.abs() + dtheta.norm() * tau.norm();
    ensure((dk - power).abs() < 1e-5 * scale, || {
        format!("dK/dt = {dk} but θ̇ᵀ(τ − g − JᵀF) = {power}")
    })
}

/// The analytic `∂M/∂θₖ` equals a central difference of `M`.
pub fn mass_matrix_derivatives_match_finite_differences(
    chain: &Chain,
    theta: &DVector<f64>,
) -> Result<(), String> {
    let err = |e: rbot_core::dynamics::DynamicsError| e.to_string();
    let dm = chain.mass_matrix_derivatives(theta).map_err(err)?;
    // A step that keeps both the O(h²) truncation and the rounding ε‖M‖/h under 10⁻⁸: `M` is
    // computed in the base frame, where a link's inertia about the base origin is large next to
    // its own, so its rounding is larger than the difference of a 10⁻⁶ step can take (the worst
    // seed gave 2·10⁻⁸ at h = 10⁻⁵ and under 10⁻⁸ at 3·10⁻⁵).
    let h = 3e-5;
    for (k, analytic) in dm.iter().enumerate() {
        let mut plus = theta.clone();
        let mut minus = theta.clone();
        plus[k] += h;
        minus[k] -= h;
        let numeric = (chain.mass_matrix(&plus).map_err(err)?
            - chain.mass_matrix(&minus).map_err(err)?)
            / (2.0 * h);
        let d = (analytic - &numeric).norm() / (1.0 + numeric.norm());
        ensure(d < 1e-7, || {
            format!(
                "∂M/∂θ{} = {analytic} but the central difference is {numeric} ({d:e})",
                k + 1
            )
        })?;
    }
    Ok(())
}

/// `C(θ, θ̇) θ̇ = c(θ, θ̇)` (the Christoffel form against Newton–Euler), and `Ṁ − 2C` is
/// skew-symmetric with `Ṁ = Σₖ ∂M/∂θₖ θ̇ₖ`.
pub fn coriolis_matrix_is_consistent(chain: &Chain, s: &State) -> Result<(), String> {
    let (theta, dtheta, ..) = s;
    let err = |e: rbot_core::dynamics::DynamicsError| e.to_string();
    let c_mat = chain.coriolis_matrix(theta, dtheta).map_err(err)?;
    let c = chain.vel_quadratic_forces(theta, dtheta).map_err(err)?;
    let d = (&c_mat * dtheta - &c).norm() / (1.0 + c.norm());
    ensure(d < 1e-10, || {
        format!("C θ̇ = {} but c = {c} ({d:e})", &c_mat * dtheta)
    })?;
    let dm = chain.mass_matrix_derivatives(theta).map_err(err)?;
    let n = chain.dof();
    let m_dot = dm
        .iter()
        .enumerate()
        .fold(DMatrix::zeros(n, n), |acc, (k, d)| acc + d * dtheta[k]);
    let n_mat = &m_dot - &c_mat * 2.0;
    let sym = (&n_mat + n_mat.transpose()).norm() / (1.0 + n_mat.norm());
    ensure(sym < 1e-10, || {
        format!("Ṁ − 2C = {n_mat} is not skew-symmetric ({sym:e})")
    })
}

/// The gravity torques are the gradient of the potential energy: `g(θ) = ∂V/∂θ`.
pub fn gravity_is_the_gradient_of_the_potential(chain: &Chain, s: &State) -> Result<(), String> {
    let (theta, _, _, g, _) = s;
    let err = |e: rbot_core::dynamics::DynamicsError| e.to_string();
    let grav = chain.gravity_forces(theta, g).map_err(err)?;
    let h = 1e-6;
    let numeric = DVector::from_fn(chain.dof(), |k, _| {
        let mut plus = theta.clone();
        let mut minus = theta.clone();
        plus[k] += h;
        minus[k] -= h;
        match (
            chain.potential_energy(&plus, g),
            chain.potential_energy(&minus, g),
        ) {
            (Ok(a), Ok(b)) => (a - b) / (2.0 * h),
            _ => f64::NAN,
        }
    });
    let d = (&grav - &numeric).norm() / (1.0 + grav.norm());
    ensure(d < 1e-7, || {
        format!("g(θ) = {grav} but ∂V/∂θ = {numeric} ({d:e})")
    })
}
