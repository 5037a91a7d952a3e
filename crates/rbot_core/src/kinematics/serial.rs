//! Forward kinematics and Jacobians of spatial serial chains by the product of exponentials.
//!
//! With space screw axes `Sᵢ`, body screw axes `Bᵢ = Ad_{M⁻¹} Sᵢ` and home pose `M`
//! (see [`crate::robot`]):
//!
//! ```text
//! space form:  T(θ) = e^{[S₁]θ₁} e^{[S₂]θ₂} ⋯ e^{[Sₙ]θₙ} M
//! body form:   T(θ) = M e^{[B₁]θ₁} e^{[B₂]θ₂} ⋯ e^{[Bₙ]θₙ}
//! space Jacobian column i:  Jˢᵢ = Ad_{e^{[S₁]θ₁}⋯e^{[Sᵢ₋₁]θᵢ₋₁}} Sᵢ      (Jˢ₁ = S₁)
//! body Jacobian column i:   Jᵇᵢ = Ad_{e^{−[Bₙ]θₙ}⋯e^{−[Bᵢ₊₁]θᵢ₊₁}} Bᵢ   (Jᵇₙ = Bₙ)
//! and Jˢ = Ad_{T(θ)} Jᵇ,  Vₛ = Jˢ θ̇,  V_b = Jᵇ θ̇.
//! ```
//!
//! (The notes' (4.6.4) and (4.6.6b) use the wrong partial products; see [`crate::errata`].)
//!
//! The kernels work on a rotation–translation pair instead of 4 × 4 matrices and evaluate each
//! exponential in closed form: for a screw `[ω; v]` with `ω ≠ 0`, with `k = ω/‖ω‖`, `u = v/‖ω‖` and
//! the angle `φ = ‖ω‖θ`,
//!
//! ```text
//! R = I + sin φ [k] + (1 − cos φ)[k]²,
//! p = φ u + (1 − cos φ) k × u + (φ − sin φ)(k (k · u) − u),
//! ```
//!
//! and for `ω = 0`, `R = I`, `p = vθ` — the same values as [`crate::se3::exp`], without forming
//! `[ω]` and `[ω]²`.

use nalgebra::{DVector, Matrix3, Matrix3xX, Matrix4, Matrix6xX, Vector3, Vector6};

use crate::robot::{Robot, RobotError};
use crate::se3;

/// A rigid transform as `(R, p)`: the kernels' working form of `[[R, p], [0, 1]]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// Rotation.
    pub r: Matrix3<f64>,
    /// Translation.
    pub p: Vector3<f64>,
}

impl Pose {
    /// The identity.
    pub fn identity() -> Self {
        Self {
            r: Matrix3::identity(),
            p: Vector3::zeros(),
        }
    }

    /// From a homogeneous matrix (the bottom row is not read).
    pub fn from_matrix(t: &Matrix4<f64>) -> Self {
        let (r, p) = se3::parts(t);
        Self { r, p }
    }

    /// `[[R, p], [0, 1]]`.
    pub fn to_matrix(&self) -> Matrix4<f64> {
        se3::from_parts(&self.r, &self.p)
    }

    /// The composition `self · other = (R₁R₂, R₁p₂ + p₁)`.
    #[inline]
    #[must_use]
    pub fn compose(&self, other: &Self) -> Self {
        Self {
            r: self.r * other.r,
            p: self.r * other.p + self.p,
        }
    }

    /// `Ad_T V = [Rω; Rv + p × Rω]` without forming the 6 × 6 adjoint.
    #[inline]
    pub fn adjoint_apply(&self, s: &Vector6<f64>) -> Vector6<f64> {
        let w = self.r * Vector3::new(s[0], s[1], s[2]);
        let v = self.r * Vector3::new(s[3], s[4], s[5]) + self.p.cross(&w);
        Vector6::new(w.x, w.y, w.z, v.x, v.y, v.z)
    }

    /// The screw exponential `e^{[S]θ}` in closed form (see the module docs), for any screw `S`.
    #[inline]
    pub fn exp(s: &Vector6<f64>, theta: f64) -> Self {
        let w = Vector3::new(s[0], s[1], s[2]);
        let v = Vector3::new(s[3], s[4], s[5]);
        let wn = w.norm();
        if wn < 1e-9 {
            if wn == 0.0 {
                return Self {
                    r: Matrix3::identity(),
                    p: v * theta,
                };
            }
            // A tiny but non-zero rotation: the general formula with its small-angle series.
            return Self::from_matrix(&se3::exp(&(s * theta)));
        }
        let k = w / wn;
        let u = v / wn;
        let phi = wn * theta;
        let (sn, cs) = phi.sin_cos();
        let one_c = 1.0 - cs;
        let (x, y, z) = (k.x, k.y, k.z);
        let r = Matrix3::new(
            cs + one_c * x * x,
            one_c * x * y - sn * z,
            one_c * x * z + sn * y,
            one_c * x * y + sn * z,
            cs + one_c * y * y,
            one_c * y * z - sn * x,
            one_c * x * z - sn * y,
            one_c * y * z + sn * x,
            cs + one_c * z * z,
        );
        let p = u * phi + k.cross(&u) * one_c + (k * k.dot(&u) - u) * (phi - sn);
        Self { r, p }
    }
}

fn column(screws: &Matrix6xX<f64>, i: usize) -> Vector6<f64> {
    screws.fixed_view::<6, 1>(0, i).into_owned()
}

/// `e^{[S₁]θ₁}⋯e^{[Sₙ]θₙ} M` for any screw list (MR's `FKinSpace`); `θ` may be shorter than the
/// list (the remaining joints stay at zero) but not longer.
///
/// # Panics
/// If `theta` has more entries than `slist` has columns (a programming error; [`fk_space`] checks
/// user input first).
pub fn poe_space(m: &Matrix4<f64>, slist: &Matrix6xX<f64>, theta: &DVector<f64>) -> Matrix4<f64> {
    let mut t = Pose::identity();
    for (i, &q) in theta.iter().enumerate() {
        t = t.compose(&Pose::exp(&column(slist, i), q));
    }
    t.compose(&Pose::from_matrix(m)).to_matrix()
}

/// `M e^{[B₁]θ₁}⋯e^{[Bₙ]θₙ}` for any screw list (MR's `FKinBody`).
///
/// # Panics
/// If `theta` has more entries than `blist` has columns.
pub fn poe_body(m: &Matrix4<f64>, blist: &Matrix6xX<f64>, theta: &DVector<f64>) -> Matrix4<f64> {
    let mut t = Pose::from_matrix(m);
    for (i, &q) in theta.iter().enumerate() {
        t = t.compose(&Pose::exp(&column(blist, i), q));
    }
    t.to_matrix()
}

/// The space Jacobian `[Jˢ₁ … Jˢₙ]`, `Jˢᵢ = Ad_{e^{[S₁]θ₁}⋯e^{[Sᵢ₋₁]θᵢ₋₁}} Sᵢ` (MR's
/// `JacobianSpace`), for any screw list with one `θ` per column.
///
/// # Panics
/// If `theta.len()` differs from the number of columns.
pub fn space_jacobian(slist: &Matrix6xX<f64>, theta: &DVector<f64>) -> Matrix6xX<f64> {
    let n = slist.ncols();
    assert_eq!(theta.len(), n, "one joint value per screw axis");
    let mut j = Matrix6xX::zeros(n);
    let mut t = Pose::identity();
    for i in 0..n {
        let s = column(slist, i);
        j.set_column(i, &t.adjoint_apply(&s));
        if i + 1 < n {
            t = t.compose(&Pose::exp(&s, theta[i]));
        }
    }
    j
}

/// The body Jacobian `[Jᵇ₁ … Jᵇₙ]`, `Jᵇᵢ = Ad_{e^{−[Bₙ]θₙ}⋯e^{−[Bᵢ₊₁]θᵢ₊₁}} Bᵢ` (MR's
/// `JacobianBody`), for any screw list with one `θ` per column.
///
/// # Panics
/// If `theta.len()` differs from the number of columns.
pub fn body_jacobian(blist: &Matrix6xX<f64>, theta: &DVector<f64>) -> Matrix6xX<f64> {
    let n = blist.ncols();
    assert_eq!(theta.len(), n, "one joint value per screw axis");
    let mut j = Matrix6xX::zeros(n);
    let mut t = Pose::identity();
    for i in (0..n).rev() {
        let b = column(blist, i);
        j.set_column(i, &t.adjoint_apply(&b));
        if i > 0 {
            t = t.compose(&Pose::exp(&b, -theta[i]));
        }
    }
    j
}

/// The tool pose `T(θ)` by the space form of the product of exponentials.
///
/// # Errors
/// [`RobotError::Configuration`] for a wrong length or a non-finite joint value.
pub fn fk_space(robot: &Robot, theta: &DVector<f64>) -> Result<Matrix4<f64>, RobotError> {
    robot.check_configuration(theta)?;
    Ok(poe_space(robot.home(), robot.space_screws(), theta))
}

/// The tool pose `T(θ)` by the body form `M e^{[B₁]θ₁}⋯e^{[Bₙ]θₙ}` (equal to [`fk_space`]).
///
/// # Errors
/// As [`fk_space`].
pub fn fk_body(robot: &Robot, theta: &DVector<f64>) -> Result<Matrix4<f64>, RobotError> {
    robot.check_configuration(theta)?;
    Ok(poe_body(robot.home(), robot.body_screws(), theta))
}

/// The space Jacobian `Jˢ(θ)` of a robot.
///
/// # Errors
/// As [`fk_space`].
pub fn jacobian_space(robot: &Robot, theta: &DVector<f64>) -> Result<Matrix6xX<f64>, RobotError> {
    robot.check_configuration(theta)?;
    Ok(space_jacobian(robot.space_screws(), theta))
}

/// The body Jacobian `Jᵇ(θ)` of a robot.
///
/// # Errors
/// As [`fk_space`].
pub fn jacobian_body(robot: &Robot, theta: &DVector<f64>) -> Result<Matrix6xX<f64>, RobotError> {
    robot.check_configuration(theta)?;
    Ok(body_jacobian(robot.body_screws(), theta))
}

/// Every frame of a robot at `θ`: the links (`Tᵢ = e^{[S₁]θ₁}⋯e^{[Sᵢ]θᵢ} Lᵢ`, base first), the
/// partial products `e^{[S₁]θ₁}⋯e^{[Sᵢ]θᵢ}`, the joints' current axes and the tool.
#[derive(Clone, Debug, PartialEq)]
pub struct ChainState {
    /// `n + 1` link frames, base first.
    pub links: Vec<Matrix4<f64>>,
    /// `n + 1` partial products `P₀ = I, Pᵢ = Pᵢ₋₁ e^{[Sᵢ]θᵢ}`; the tool is `Pₙ M`.
    pub partials: Vec<Matrix4<f64>>,
    /// The current position of each joint (`Pᵢ₋₁` applied to its home point).
    pub joint_points: Vec<Vector3<f64>>,
    /// The current direction of each joint's axis (`ω` of `Jˢᵢ`, or `v` for a prismatic joint).
    pub joint_axes: Vec<Vector3<f64>>,
    /// The tool pose `T(θ) = Pₙ M`.
    pub tool: Matrix4<f64>,
}

/// All frames of a robot at `θ` (see [`ChainState`]).
///
/// # Errors
/// As [`fk_space`].
pub fn chain_state(robot: &Robot, theta: &DVector<f64>) -> Result<ChainState, RobotError> {
    robot.check_configuration(theta)?;
    let n = robot.dof();
    let mut partials = Vec::with_capacity(n + 1);
    let mut links = Vec::with_capacity(n + 1);
    let mut joint_points = Vec::with_capacity(n);
    let mut joint_axes = Vec::with_capacity(n);
    let mut t = Pose::identity();
    partials.push(t.to_matrix());
    links.push(robot.link_homes()[0]);
    for i in 0..n {
        let s = robot.space_screw(i);
        let joint = &robot.joints()[i];
        joint_points.push(t.r * joint.point + t.p);
        let axis = match joint.kind {
            crate::robot::JointKind::Revolute => Vector3::new(s[0], s[1], s[2]),
            crate::robot::JointKind::Prismatic => Vector3::new(s[3], s[4], s[5]),
        };
        joint_axes.push(t.r * axis);
        t = t.compose(&Pose::exp(&s, theta[i]));
        partials.push(t.to_matrix());
        links.push(
            t.compose(&Pose::from_matrix(&robot.link_homes()[i + 1]))
                .to_matrix(),
        );
    }
    let tool = t.compose(&Pose::from_matrix(robot.home())).to_matrix();
    Ok(ChainState {
        links,
        partials,
        joint_points,
        joint_axes,
        tool,
    })
}

/// The link frames `Tᵢ(θ)` of a robot, base first (`n + 1` of them).
///
/// # Errors
/// As [`fk_space`].
pub fn link_frames(robot: &Robot, theta: &DVector<f64>) -> Result<Vec<Matrix4<f64>>, RobotError> {
    Ok(chain_state(robot, theta)?.links)
}

/// The space Jacobian split at the tool point into the parts that map `θ̇` to the tool point's
/// linear velocity and the angular velocity, both in the space frame:
/// `ṗ = J_v θ̇` with `J_v = J_lin − [p] J_ω` (from `ṗ = v + ω × p` for a twist `[ω; v]`), and
/// `ω = J_ω θ̇`.
#[derive(Clone, Debug, PartialEq)]
pub struct GeometricJacobian {
    /// `3 × n`: the tool point's linear velocity per unit joint rate.
    pub linear: Matrix3xX<f64>,
    /// `3 × n`: the angular velocity per unit joint rate.
    pub angular: Matrix3xX<f64>,
}

/// Splits a space Jacobian at the point `p` (the tool origin for the usual "geometric Jacobian").
pub fn geometric_split(j_space: &Matrix6xX<f64>, p: &Vector3<f64>) -> GeometricJacobian {
    let n = j_space.ncols();
    let mut linear = Matrix3xX::zeros(n);
    let mut angular = Matrix3xX::zeros(n);
    for i in 0..n {
        let w = Vector3::new(j_space[(0, i)], j_space[(1, i)], j_space[(2, i)]);
        let v = Vector3::new(j_space[(3, i)], j_space[(4, i)], j_space[(5, i)]);
        angular.set_column(i, &w);
        linear.set_column(i, &(v + w.cross(p)));
    }
    GeometricJacobian { linear, angular }
}

/// The geometric Jacobian of a robot at `θ`: [`geometric_split`] of `Jˢ(θ)` at the tool origin.
///
/// # Errors
/// As [`fk_space`].
pub fn geometric_jacobian(
    robot: &Robot,
    theta: &DVector<f64>,
) -> Result<GeometricJacobian, RobotError> {
    let t = fk_space(robot, theta)?;
    let j = space_jacobian(robot.space_screws(), theta);
    Ok(geometric_split(&j, &se3::parts(&t).1))
}

/// The factors `e^{[S₁]θ₁}, …, e^{[Sₙ]θₙ}` of the space form (for showing the product factor by
/// factor; multiply them in order and then by `M`).
///
/// # Errors
/// As [`fk_space`].
pub fn space_factors(robot: &Robot, theta: &DVector<f64>) -> Result<Vec<Matrix4<f64>>, RobotError> {
    robot.check_configuration(theta)?;
    Ok((0..robot.dof())
        .map(|i| Pose::exp(&robot.space_screw(i), theta[i]).to_matrix())
        .collect())
}

/// The factors `e^{[B₁]θ₁}, …, e^{[Bₙ]θₙ}` of the body form (`M` first, then these in order).
///
/// # Errors
/// As [`fk_space`].
pub fn body_factors(robot: &Robot, theta: &DVector<f64>) -> Result<Vec<Matrix4<f64>>, RobotError> {
    robot.check_configuration(theta)?;
    Ok((0..robot.dof())
        .map(|i| Pose::exp(&column(robot.body_screws(), i), theta[i]).to_matrix())
        .collect())
}
