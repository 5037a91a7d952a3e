//! The functions of the Modern Robotics library (Lynch & Park: rigid-body motion, chapter 3;
//! kinematics, chapters 4–6; dynamics, chapter 8; trajectories, chapter 9), with the
//! book's argument order and conventions (`[ω; v]` twists, exponential coordinates `Sθ`), in
//! snake_case (`MatrixExp6` is [`matrix_exp6`]; the book's name is a doc alias, so searching the
//! docs for it finds the function).
//!
//! Each is a thin wrapper over [`crate::so3`] or [`crate::se3`] — one implementation of each formula.
//! Where the book's code is fragile this library is not:
//! - the exponentials stay accurate for tiny non-zero angles (the book returns `I` below `NearZero`,
//!   dropping a `1e-7` rad rotation);
//! - the logarithms return a true logarithm at `θ = π` (axis from the symmetric part) and use series
//!   near `0`;
//! - [`axis_ang3`] and [`axis_ang6`] of a zero vector return `(0, 0)` instead of dividing by zero;
//! - [`distance_to_so3`] and [`distance_to_se3`] return `∞` where the book returns `1e9`;
//! - the dynamics functions check their arguments: lists or vectors of the wrong size, non-finite
//!   numbers, home frames that are not rigid transforms or (for [`forward_dynamics`]) a mass matrix
//!   that is not positive definite give an **empty** vector or matrix, never `NaN`s or a panic; the
//!   reason is the `Err` of the same computation in [`crate::dynamics::Chain`];
//! - the time scalings hold their end values outside `[0, T]`.

use nalgebra::{DMatrix, DVector, Matrix3, Matrix4, Matrix6, Matrix6xX, Vector3, Vector6};

use crate::dynamics::Chain;
use crate::{ik, kinematics, screw, se3, so3, trajectory};

/// `R⁻¹ = Rᵀ` for a rotation.
#[doc(alias = "RotInv")]
pub fn rot_inv(r: &Matrix3<f64>) -> Matrix3<f64> {
    r.transpose()
}

/// `[ω]`, the skew-symmetric matrix of `ω` ([`so3::hat`]).
#[doc(alias = "VecToso3")]
pub fn vec_to_so3(omega: &Vector3<f64>) -> Matrix3<f64> {
    so3::hat(omega)
}

/// `ω` from `[ω]` ([`so3::vee`]).
#[doc(alias = "so3ToVec")]
pub fn so3_to_vec(so3mat: &Matrix3<f64>) -> Vector3<f64> {
    so3::vee(so3mat)
}

/// Splits exponential coordinates `ωθ` into the unit axis `ω = ωθ/‖ωθ‖` and the angle `θ = ‖ωθ‖`.
///
/// A zero vector (the book divides by zero) gives `(0, 0)`: no axis, no angle. A non-finite input
/// gives `NaN`s.
#[doc(alias = "AxisAng3")]
pub fn axis_ang3(expc3: &Vector3<f64>) -> (Vector3<f64>, f64) {
    let theta = expc3.norm();
    if theta == 0.0 {
        (Vector3::zeros(), 0.0)
    } else {
        (expc3 / theta, theta)
    }
}

/// `e^{[ω]θ}` from the so(3) matrix `[ωθ]` ([`so3::exp`] of its vector; accurate for tiny angles).
#[doc(alias = "MatrixExp3")]
pub fn matrix_exp3(so3mat: &Matrix3<f64>) -> Matrix3<f64> {
    so3::exp(&so3::vee(so3mat))
}

/// `[ωθ]`, the so(3) matrix logarithm of a rotation ([`so3::log`]; `θ ∈ [0, π]`).
#[doc(alias = "MatrixLog3")]
pub fn matrix_log3(r: &Matrix3<f64>) -> Matrix3<f64> {
    so3::hat(&so3::log(r))
}

/// `T = [[R, p], [0, 1]]` ([`se3::from_parts`]).
#[doc(alias = "RpToTrans")]
pub fn rp_to_trans(r: &Matrix3<f64>, p: &Vector3<f64>) -> Matrix4<f64> {
    se3::from_parts(r, p)
}

/// `(R, p)` from `T` ([`se3::parts`]).
#[doc(alias = "TransToRp")]
pub fn trans_to_rp(t: &Matrix4<f64>) -> (Matrix3<f64>, Vector3<f64>) {
    se3::parts(t)
}

/// `T⁻¹ = [[Rᵀ, −Rᵀp], [0, 1]]` ([`se3::inverse`]).
#[doc(alias = "TransInv")]
pub fn trans_inv(t: &Matrix4<f64>) -> Matrix4<f64> {
    se3::inverse(t)
}

/// `[V]` for `V = [ω; v]` ([`se3::hat`]).
#[doc(alias = "VecTose3")]
pub fn vec_to_se3(v: &Vector6<f64>) -> Matrix4<f64> {
    se3::hat(v)
}

/// `V = [ω; v]` from `[V]` ([`se3::vee`]).
#[doc(alias = "se3ToVec")]
pub fn se3_to_vec(se3mat: &Matrix4<f64>) -> Vector6<f64> {
    se3::vee(se3mat)
}

/// `Ad_T = [[R, 0], [[p]R, R]]` ([`se3::adjoint`]).
#[doc(alias = "Adjoint")]
pub fn adjoint(t: &Matrix4<f64>) -> Matrix6<f64> {
    se3::adjoint(t)
}

/// The screw axis `S = [s; −s × q + h s]` through the point `q` with direction `s` and pitch `h`
/// (as the book: `s` is used as given and should be a unit vector; [`screw::Twist::from_axis`]
/// normalises and validates instead).
#[doc(alias = "ScrewToAxis")]
pub fn screw_to_axis(q: &Vector3<f64>, s: &Vector3<f64>, h: f64) -> Vector6<f64> {
    screw::screw_vector(q, s, h)
}

/// Splits exponential coordinates `Sθ` into the unit screw `S` and the distance `θ`: `θ = ‖ω‖`, or
/// `θ = ‖v‖` when `‖ω‖ ≤` [`crate::NEAR_ZERO`] (a pure translation), and `S = Sθ/θ`. A zero vector (the
/// book divides by zero) gives `(0, 0)`; a non-finite input gives `NaN`s.
#[doc(alias = "AxisAng6")]
pub fn axis_ang6(expc6: &Vector6<f64>) -> (Vector6<f64>, f64) {
    let theta = screw::twist_magnitude(expc6);
    if theta == 0.0 {
        (Vector6::zeros(), 0.0)
    } else {
        (expc6 / theta, theta)
    }
}

/// `e^{[S]θ}` from the se(3) matrix `[Sθ]` ([`se3::exp`] of its vector; accurate for tiny angles).
#[doc(alias = "MatrixExp6")]
pub fn matrix_exp6(se3mat: &Matrix4<f64>) -> Matrix4<f64> {
    se3::exp(&se3::vee(se3mat))
}

/// `[Sθ]`, the se(3) matrix logarithm of a transform ([`se3::log`]).
#[doc(alias = "MatrixLog6")]
pub fn matrix_log6(t: &Matrix4<f64>) -> Matrix4<f64> {
    se3::hat(&se3::log(t))
}

/// The nearest rotation in the Frobenius norm ([`so3::project`], SVD-based).
#[doc(alias = "ProjectToSO3")]
pub fn project_to_so3(mat: &Matrix3<f64>) -> Matrix3<f64> {
    so3::project(mat)
}

/// The nearest transform ([`se3::project`]).
#[doc(alias = "ProjectToSE3")]
pub fn project_to_se3(mat: &Matrix4<f64>) -> Matrix4<f64> {
    se3::project(mat)
}

/// `‖RᵀR − I‖_F` if `det R > 0`, else `∞` ([`so3::distance`]).
#[doc(alias = "DistanceToSO3")]
pub fn distance_to_so3(mat: &Matrix3<f64>) -> f64 {
    so3::distance(mat)
}

/// The book's distance to SE(3) ([`se3::distance`]).
#[doc(alias = "DistanceToSE3")]
pub fn distance_to_se3(mat: &Matrix4<f64>) -> f64 {
    se3::distance(mat)
}

/// The book's tolerance for [`test_if_so3`] and [`test_if_se3`].
pub const TEST_TOLERANCE: f64 = 1e-3;

/// `true` when [`distance_to_so3`] is below the book's `1e-3` (looser than [`so3::check_rotation`]).
#[doc(alias = "TestIfSO3")]
pub fn test_if_so3(mat: &Matrix3<f64>) -> bool {
    distance_to_so3(mat) < TEST_TOLERANCE
}

/// `true` when [`distance_to_se3`] is below the book's `1e-3`.
#[doc(alias = "TestIfSE3")]
pub fn test_if_se3(mat: &Matrix4<f64>) -> bool {
    distance_to_se3(mat) < TEST_TOLERANCE
}

/// `T(θ) = M e^{[B₁]θ₁}⋯e^{[Bₙ]θₙ}`, forward kinematics in the body frame (MR's `FKinBody`;
/// [`crate::kinematics::poe_body`]).
///
/// # Panics
/// If `thetalist` has more entries than `blist` has columns.
#[doc(alias = "FKinBody")]
pub fn fkin_body(
    m: &Matrix4<f64>,
    blist: &Matrix6xX<f64>,
    thetalist: &DVector<f64>,
) -> Matrix4<f64> {
    kinematics::poe_body(m, blist, thetalist)
}

/// `T(θ) = e^{[S₁]θ₁}⋯e^{[Sₙ]θₙ} M`, forward kinematics in the space frame (MR's `FKinSpace`;
/// [`crate::kinematics::poe_space`]).
///
/// # Panics
/// If `thetalist` has more entries than `slist` has columns.
#[doc(alias = "FKinSpace")]
pub fn fkin_space(
    m: &Matrix4<f64>,
    slist: &Matrix6xX<f64>,
    thetalist: &DVector<f64>,
) -> Matrix4<f64> {
    kinematics::poe_space(m, slist, thetalist)
}

/// The body Jacobian `Jᵇ(θ)`, column `i` = `Ad_{e^{−[Bₙ]θₙ}⋯e^{−[Bᵢ₊₁]θᵢ₊₁}} Bᵢ` (MR's
/// `JacobianBody`; [`crate::kinematics::body_jacobian`]).
///
/// # Panics
/// If `thetalist.len()` differs from the number of columns of `blist`.
#[doc(alias = "JacobianBody")]
pub fn jacobian_body(blist: &Matrix6xX<f64>, thetalist: &DVector<f64>) -> Matrix6xX<f64> {
    kinematics::body_jacobian(blist, thetalist)
}

/// The space Jacobian `Jˢ(θ)`, column `i` = `Ad_{e^{[S₁]θ₁}⋯e^{[Sᵢ₋₁]θᵢ₋₁}} Sᵢ` (MR's
/// `JacobianSpace`; [`crate::kinematics::space_jacobian`]).
///
/// # Panics
/// If `thetalist.len()` differs from the number of columns of `slist`.
#[doc(alias = "JacobianSpace")]
pub fn jacobian_space(slist: &Matrix6xX<f64>, thetalist: &DVector<f64>) -> Matrix6xX<f64> {
    kinematics::space_jacobian(slist, thetalist)
}

/// Inverse kinematics in the body frame by Newton–Raphson (MR's `IKinBody`): from `θ₀`, repeat
/// `V_b = log(T_sb(θ)⁻¹ T)`, `θ ← θ + J_b(θ)⁺ V_b` (with `T_sb(θ) = M e^{[B₁]θ₁}⋯e^{[Bₙ]θₙ}`) until
/// `‖ω_b‖ ≤ eomg` and `‖v_b‖ ≤ ev`, at most 20 iterations as in the book. Returns the last `θ` and
/// whether the tolerances were met. ([`crate::ik::newton_raphson_screws`] with
/// [`crate::ik::ErrorFrame::Body`]; the pseudo-inverse drops singular values below `10⁻¹⁵ σ_max`, as
/// numpy's `pinv` does.)
///
/// Unlike the book's code this never panics: a `θ₀` of the wrong length, non-finite input or a `T`
/// or `M` far from SE(3) gives `(θ₀, false)`.
///
/// ```
/// use nalgebra::{DVector, Matrix4, Matrix6xX};
/// // The Modern Robotics library's IKinBody example.
/// let blist = Matrix6xX::from_column_slice(&[
///     0.0, 0.0, -1.0, 2.0, 0.0, 0.0, //
///     0.0, 0.0, 0.0, 0.0, 1.0, 0.0, //
///     0.0, 0.0, 1.0, 0.0, 0.0, 0.1,
/// ]);
/// let m = Matrix4::new(-1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 6.0, 0.0, 0.0, -1.0, 2.0, 0.0, 0.0, 0.0, 1.0);
/// let t = Matrix4::new(0.0, 1.0, 0.0, -5.0, 1.0, 0.0, 0.0, 4.0, 0.0, 0.0, -1.0, 1.6858, 0.0, 0.0, 0.0, 1.0);
/// let (theta, ok) = rbot_core::mr::ikin_body(&blist, &m, &t, &DVector::from_vec(vec![1.5, 2.5, 3.0]), 0.01, 0.001);
/// assert!(ok);
/// assert!((theta - DVector::from_vec(vec![1.57073819, 2.999667, 3.14153913])).norm() < 1e-6);
/// ```
#[doc(alias = "IKinBody")]
pub fn ikin_body(
    blist: &Matrix6xX<f64>,
    m: &Matrix4<f64>,
    t: &Matrix4<f64>,
    thetalist0: &DVector<f64>,
    eomg: f64,
    ev: f64,
) -> (DVector<f64>, bool) {
    ikin(ik::ErrorFrame::Body, blist, m, t, thetalist0, eomg, ev)
}

/// Inverse kinematics in the space frame by Newton–Raphson (MR's `IKinSpace`): from `θ₀`, repeat
/// `V_s = Ad_{T_sb(θ)} log(T_sb(θ)⁻¹ T)`, `θ ← θ + J_s(θ)⁺ V_s` (with
/// `T_sb(θ) = e^{[S₁]θ₁}⋯e^{[Sₙ]θₙ} M`) until `‖ω_s‖ ≤ eomg` and `‖v_s‖ ≤ ev`, at most 20
/// iterations. Returns the last `θ` and whether the tolerances were met; never panics (see
/// [`ikin_body`]).
///
/// ```
/// use nalgebra::{DVector, Matrix4, Matrix6xX};
/// // The Modern Robotics library's IKinSpace example.
/// let slist = Matrix6xX::from_column_slice(&[
///     0.0, 0.0, 1.0, 4.0, 0.0, 0.0, //
///     0.0, 0.0, 0.0, 0.0, 1.0, 0.0, //
///     0.0, 0.0, -1.0, -6.0, 0.0, -0.1,
/// ]);
/// let m = Matrix4::new(-1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 6.0, 0.0, 0.0, -1.0, 2.0, 0.0, 0.0, 0.0, 1.0);
/// let t = Matrix4::new(0.0, 1.0, 0.0, -5.0, 1.0, 0.0, 0.0, 4.0, 0.0, 0.0, -1.0, 1.6858, 0.0, 0.0, 0.0, 1.0);
/// let (theta, ok) = rbot_core::mr::ikin_space(&slist, &m, &t, &DVector::from_vec(vec![1.5, 2.5, 3.0]), 0.01, 0.001);
/// assert!(ok);
/// assert!((theta - DVector::from_vec(vec![1.57073783, 2.99966384, 3.1415342])).norm() < 1e-6);
/// ```
#[doc(alias = "IKinSpace")]
pub fn ikin_space(
    slist: &Matrix6xX<f64>,
    m: &Matrix4<f64>,
    t: &Matrix4<f64>,
    thetalist0: &DVector<f64>,
    eomg: f64,
    ev: f64,
) -> (DVector<f64>, bool) {
    ikin(ik::ErrorFrame::Space, slist, m, t, thetalist0, eomg, ev)
}

/// `[ad_V]`, the 6 × 6 matrix of the Lie bracket with `V = [ω; v]`: `[[ [ω], 0 ], [ [v], [ω] ]]`
/// ([`se3::small_adjoint`]).
pub fn ad(v: &Vector6<f64>) -> Matrix6<f64> {
    se3::small_adjoint(v)
}

/// Inverse dynamics `τ = M(θ) θ̈ + c(θ, θ̇) + g(θ) + Jᵀ(θ) F_tip` by recursive Newton–Euler
/// ([`Chain::inverse_dynamics`], which states the recursion). `mlist` holds the n + 1 home frames
/// `M_{i−1,i}`, `glist` the n spatial inertias `Gᵢ`, `slist` the space screws. An empty vector if
/// any argument is rejected.
///
/// ```
/// use nalgebra::{DVector, Matrix4, Matrix6, Matrix6xX, Vector3, Vector6};
/// // A point mass m = 2 at the end of a massless rod of length 0.5 about the base z axis, gravity
/// // along −y: τ = m L² θ̈ + m g L cos θ.
/// let mlist = [
///     Matrix4::new(1.0, 0.0, 0.0, 0.5, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0),
///     Matrix4::identity(),
/// ];
/// let glist = [Matrix6::from_diagonal(&Vector6::new(0.0, 0.0, 0.0, 2.0, 2.0, 2.0))];
/// let slist = Matrix6xX::from_column_slice(&[0.0, 0.0, 1.0, 0.0, 0.0, 0.0]);
/// let (theta, ddtheta) = (0.3_f64, 1.5);
/// let tau = rbot_core::mr::inverse_dynamics(
///     &DVector::from_element(1, theta), &DVector::zeros(1), &DVector::from_element(1, ddtheta),
///     &Vector3::new(0.0, -9.81, 0.0), &Vector6::zeros(), &mlist, &glist, &slist,
/// );
/// let expected = 2.0 * 0.25 * ddtheta + 2.0 * 9.81 * 0.5 * theta.cos();
/// assert!((tau[0] - expected).abs() < 1e-12);
/// ```
#[doc(alias = "InverseDynamics")]
#[expect(
    clippy::too_many_arguments,
    reason = "the book's signature, argument for argument"
)]
pub fn inverse_dynamics(
    thetalist: &DVector<f64>,
    dthetalist: &DVector<f64>,
    ddthetalist: &DVector<f64>,
    g: &Vector3<f64>,
    ftip: &Vector6<f64>,
    mlist: &[Matrix4<f64>],
    glist: &[Matrix6<f64>],
    slist: &Matrix6xX<f64>,
) -> DVector<f64> {
    Chain::new(mlist, glist, slist)
        .and_then(|c| c.inverse_dynamics(thetalist, dthetalist, ddthetalist, g, ftip))
        .unwrap_or_else(|_| DVector::zeros(0))
}

/// The mass matrix `M(θ)` (by the composite-rigid-body algorithm, [`Chain::mass_matrix`]; the book
/// calls inverse dynamics n times). An empty matrix if any argument is rejected.
#[doc(alias = "MassMatrix")]
pub fn mass_matrix(
    thetalist: &DVector<f64>,
    mlist: &[Matrix4<f64>],
    glist: &[Matrix6<f64>],
    slist: &Matrix6xX<f64>,
) -> DMatrix<f64> {
    Chain::new(mlist, glist, slist)
        .and_then(|c| c.mass_matrix(thetalist))
        .unwrap_or_else(|_| DMatrix::zeros(0, 0))
}

/// The Coriolis and centripetal torques `c(θ, θ̇)`: inverse dynamics with `θ̈ = 0`, `g = 0`,
/// `F_tip = 0`. An empty vector if any argument is rejected.
#[doc(alias = "VelQuadraticForces")]
pub fn vel_quadratic_forces(
    thetalist: &DVector<f64>,
    dthetalist: &DVector<f64>,
    mlist: &[Matrix4<f64>],
    glist: &[Matrix6<f64>],
    slist: &Matrix6xX<f64>,
) -> DVector<f64> {
    Chain::new(mlist, glist, slist)
        .and_then(|c| c.vel_quadratic_forces(thetalist, dthetalist))
        .unwrap_or_else(|_| DVector::zeros(0))
}

/// The gravity torques `g(θ)`: inverse dynamics at rest with no tip wrench. An empty vector if any
/// argument is rejected.
#[doc(alias = "GravityForces")]
pub fn gravity_forces(
    thetalist: &DVector<f64>,
    g: &Vector3<f64>,
    mlist: &[Matrix4<f64>],
    glist: &[Matrix6<f64>],
    slist: &Matrix6xX<f64>,
) -> DVector<f64> {
    Chain::new(mlist, glist, slist)
        .and_then(|c| c.gravity_forces(thetalist, g))
        .unwrap_or_else(|_| DVector::zeros(0))
}

/// The joint torques `Jᵀ(θ) F_tip` that balance the tip wrench, at rest and without gravity. An
/// empty vector if any argument is rejected.
#[doc(alias = "EndEffectorForces")]
pub fn end_effector_forces(
    thetalist: &DVector<f64>,
    ftip: &Vector6<f64>,
    mlist: &[Matrix4<f64>],
    glist: &[Matrix6<f64>],
    slist: &Matrix6xX<f64>,
) -> DVector<f64> {
    Chain::new(mlist, glist, slist)
        .and_then(|c| c.end_effector_forces(thetalist, ftip))
        .unwrap_or_else(|_| DVector::zeros(0))
}

/// Forward dynamics `θ̈ = M(θ)⁻¹ (τ − c(θ, θ̇) − g(θ) − Jᵀ(θ) F_tip)` by a Cholesky solve
/// ([`Chain::forward_dynamics`]). An empty vector if any argument is rejected or `M(θ)` is not
/// positive definite.
#[doc(alias = "ForwardDynamics")]
#[expect(
    clippy::too_many_arguments,
    reason = "the book's signature, argument for argument"
)]
pub fn forward_dynamics(
    thetalist: &DVector<f64>,
    dthetalist: &DVector<f64>,
    taulist: &DVector<f64>,
    g: &Vector3<f64>,
    ftip: &Vector6<f64>,
    mlist: &[Matrix4<f64>],
    glist: &[Matrix6<f64>],
    slist: &Matrix6xX<f64>,
) -> DVector<f64> {
    Chain::new(mlist, glist, slist)
        .and_then(|c| c.forward_dynamics(thetalist, dthetalist, taulist, g, ftip))
        .unwrap_or_else(|_| DVector::zeros(0))
}

/// The cubic time scaling `s = 3 (t/T)² − 2 (t/T)³` ([`trajectory::cubic`]; held at 0 and 1
/// outside `[0, T]`).
///
/// ```
/// assert!((rbot_core::mr::cubic_time_scaling(2.0, 0.6) - 0.216).abs() < 1e-15);
/// ```
#[doc(alias = "CubicTimeScaling")]
pub fn cubic_time_scaling(tf: f64, t: f64) -> f64 {
    trajectory::cubic(tf, t)
}

/// The quintic time scaling `s = 10 (t/T)³ − 15 (t/T)⁴ + 6 (t/T)⁵` ([`trajectory::quintic`]).
///
/// ```
/// assert!((rbot_core::mr::quintic_time_scaling(2.0, 0.6) - 0.16308).abs() < 1e-15);
/// ```
#[doc(alias = "QuinticTimeScaling")]
pub fn quintic_time_scaling(tf: f64, t: f64) -> f64 {
    trajectory::quintic(tf, t)
}

/// A straight-line joint trajectory of `n` rows from `start` to `end` over `tf`, timed by the cubic
/// (`method = 3`) or, for any other value as in the book's code, the quintic scaling
/// ([`trajectory::joint_trajectory`]).
#[doc(alias = "JointTrajectory")]
pub fn joint_trajectory(
    start: &DVector<f64>,
    end: &DVector<f64>,
    tf: f64,
    n: usize,
    method: u8,
) -> DMatrix<f64> {
    let scaling = if method == 3 {
        trajectory::Scaling::Cubic
    } else {
        trajectory::Scaling::Quintic
    };
    trajectory::joint_trajectory(start, end, tf, n, scaling)
}

/// The book's iteration limit of `IKinBody` and `IKinSpace`.
const IKIN_MAX_ITERATIONS: usize = 20;

fn ikin(
    frame: ik::ErrorFrame,
    screws: &Matrix6xX<f64>,
    m: &Matrix4<f64>,
    t: &Matrix4<f64>,
    thetalist0: &DVector<f64>,
    eomg: f64,
    ev: f64,
) -> (DVector<f64>, bool) {
    let options = ik::IkOptions {
        eomg,
        ev,
        max_iterations: IKIN_MAX_ITERATIONS,
        frame,
        rcond: 1e-15,
        stall_step: 0.0,
    };
    match ik::newton_raphson_screws(screws, m, t, thetalist0, &options) {
        Ok(run) => (run.theta, run.converged),
        Err(_) => (thetalist0.clone(), false),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn zero_vectors_have_no_axis() {
        assert_eq!(axis_ang3(&Vector3::zeros()), (Vector3::zeros(), 0.0));
        assert_eq!(axis_ang6(&Vector6::zeros()), (Vector6::zeros(), 0.0));
        let (s, t) = axis_ang6(&Vector6::new(0.0, 0.0, 0.0, 0.0, 3.0, 4.0));
        assert!((t - 5.0).abs() < 1e-15 && (s[5] - 0.8).abs() < 1e-15);
        assert!(axis_ang3(&Vector3::new(f64::NAN, 0.0, 0.0)).1.is_nan());
    }
}
