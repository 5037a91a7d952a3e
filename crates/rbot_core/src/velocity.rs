//! Velocities of rigid bodies: angular velocities from `(R, Ṙ)`, spatial and body twists from
//! `(T, Ṫ)`, the change of frame `V_s = Ad_T V_b`, velocities of points, and the motion under a
//! constant twist.
//!
//! ## Conventions
//! Twists are `[ω; v]` (angular first). For `T(t) = [[R, p], [0, 1]]`:
//! - spatial: `[ω_s] = Ṙ Rᵀ`, `[V_s] = Ṫ T⁻¹ = [[Ṙ Rᵀ, ṗ − Ṙ Rᵀ p], [0, 0]]` — `ω_s` in space
//!   coordinates, `v_s` the velocity of the (imaginary) body point at the space origin;
//! - body: `[ω_b] = Rᵀ Ṙ`, `[V_b] = T⁻¹ Ṫ = [[Rᵀ Ṙ, Rᵀ ṗ], [0, 0]]` — both in body coordinates
//!   (the notes' (3.7.11)–(3.7.12) have `Ṙ Rᵀ` and `−Ṙᵀ ṗ` here; see [`crate::errata`]).
//!
//! `Ṙ Rᵀ` is skew-symmetric only if `Ṙ` is tangent to SO(3) at `R`. The functions check that within
//! [`SKEW_TOLERANCE`] (relative to `max(1, ‖Ṙ‖)`) and return [`VelocityError::NotTangent`]
//! otherwise; within the tolerance they return the vector of the skew part.

use nalgebra::{Matrix3, Matrix4, Vector3, Vector6};

use crate::se3::{self, NotTransform};
use crate::so3::{self, NotRotation};

/// Relative tolerance for "`Ṙ Rᵀ` is skew-symmetric": `‖sym(Ṙ Rᵀ)‖_F ≤ SKEW_TOLERANCE · max(1, ‖Ṙ‖_F)`.
pub const SKEW_TOLERANCE: f64 = 1e-6;

/// Why a velocity could not be computed.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum VelocityError {
    /// `R` is not a rotation.
    #[error("R is not a rotation: {0}")]
    NotRotation(#[from] NotRotation),
    /// `T` is not a rigid-body transform.
    #[error("T is not a rigid-body transform: {0}")]
    NotTransform(#[from] NotTransform),
    /// An entry of the derivative is `NaN` or infinite.
    #[error("the derivative has an entry that is not a finite number")]
    NonFinite,
    /// The derivative is not tangent to the group: `Ṙ Rᵀ` has a symmetric part (it would stretch
    /// the body), or the bottom row of `Ṫ` is not zero.
    #[error(
        "the derivative is not the velocity of a rigid motion: its symmetric (stretching) part or \
         its bottom row is {error:.3e}, not 0"
    )]
    NotTangent {
        /// Frobenius norm of the symmetric part of `Ṙ Rᵀ` (or of the bottom row of `Ṫ`).
        error: f64,
    },
}

fn check_derivative<const R: usize, const C: usize>(
    m: &nalgebra::SMatrix<f64, R, C>,
) -> Result<(), VelocityError> {
    if m.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(VelocityError::NonFinite)
    }
}

/// The vector of the skew-symmetric `w` after checking that its symmetric part is within
/// [`SKEW_TOLERANCE`] (scaled by `scale`).
fn skew_vector(w: &Matrix3<f64>, scale: f64) -> Result<Vector3<f64>, VelocityError> {
    let error = (0.5 * (w + w.transpose())).norm();
    if error > SKEW_TOLERANCE * scale.max(1.0) {
        return Err(VelocityError::NotTangent { error });
    }
    Ok(so3::vee_of_skew_part(w))
}

/// The spatial angular velocity `ω_s = (Ṙ Rᵀ)^∨` (space coordinates).
///
/// # Errors
/// [`VelocityError`] when `r` is not a rotation, `r_dot` is not finite or not tangent at `r`.
///
/// ```
/// use nalgebra::Vector3;
/// use rbot_core::{rotation::rz, so3, velocity::spatial_angular_velocity};
/// // R(t) = Rz(t): Ṙ = [ẑ] R, so ω_s = ẑ.
/// let r = rz(0.3);
/// let w = spatial_angular_velocity(&r, &(so3::hat(&Vector3::z()) * r)).unwrap();
/// assert!((w - Vector3::z()).norm() < 1e-15);
/// ```
pub fn spatial_angular_velocity(
    r: &Matrix3<f64>,
    r_dot: &Matrix3<f64>,
) -> Result<Vector3<f64>, VelocityError> {
    so3::check_rotation(r)?;
    check_derivative(r_dot)?;
    skew_vector(&(r_dot * r.transpose()), r_dot.norm())
}

/// The body angular velocity `ω_b = (Rᵀ Ṙ)^∨ = Rᵀ ω_s` (body coordinates).
///
/// # Errors
/// As [`spatial_angular_velocity`].
pub fn body_angular_velocity(
    r: &Matrix3<f64>,
    r_dot: &Matrix3<f64>,
) -> Result<Vector3<f64>, VelocityError> {
    so3::check_rotation(r)?;
    check_derivative(r_dot)?;
    skew_vector(&(r.transpose() * r_dot), r_dot.norm())
}

fn twist_from_se3(m: &Matrix4<f64>, t_dot: &Matrix4<f64>) -> Result<Vector6<f64>, VelocityError> {
    let bottom = t_dot.fixed_view::<1, 4>(3, 0).norm();
    if bottom > SKEW_TOLERANCE * t_dot.norm().max(1.0) {
        return Err(VelocityError::NotTangent { error: bottom });
    }
    let (w, v) = se3::parts(m);
    let omega = skew_vector(&w, t_dot.norm())?;
    Ok(se3::stack(&omega, &v))
}

/// The spatial twist `V_s` with `[V_s] = Ṫ T⁻¹`: `ω_s = (Ṙ Rᵀ)^∨`, `v_s = ṗ − ω_s × p`.
///
/// # Errors
/// [`VelocityError`] when `t` is not in SE(3), `t_dot` is not finite or not tangent at `t`.
pub fn spatial_twist(
    t: &Matrix4<f64>,
    t_dot: &Matrix4<f64>,
) -> Result<Vector6<f64>, VelocityError> {
    se3::check_transform(t)?;
    check_derivative(t_dot)?;
    twist_from_se3(&(t_dot * se3::inverse(t)), t_dot)
}

/// The body twist `V_b` with `[V_b] = T⁻¹ Ṫ`: `ω_b = (Rᵀ Ṙ)^∨`, `v_b = Rᵀ ṗ`.
///
/// # Errors
/// As [`spatial_twist`].
pub fn body_twist(t: &Matrix4<f64>, t_dot: &Matrix4<f64>) -> Result<Vector6<f64>, VelocityError> {
    se3::check_transform(t)?;
    check_derivative(t_dot)?;
    twist_from_se3(&(se3::inverse(t) * t_dot), t_dot)
}

/// `V_s = Ad_T V_b`.
pub fn spatial_from_body(t: &Matrix4<f64>, body: &Vector6<f64>) -> Vector6<f64> {
    se3::adjoint(t) * body
}

/// `V_b = Ad_{T⁻¹} V_s`.
pub fn body_from_spatial(t: &Matrix4<f64>, spatial: &Vector6<f64>) -> Vector6<f64> {
    se3::adjoint(&se3::inverse(t)) * spatial
}

/// The velocity `ṗ = ω × p + v` of the body point at `p`, with the twist `[ω; v]` and `p` in the
/// same frame (the spatial twist with space coordinates of the point, or the body twist with body
/// coordinates — then `ṗ` is in body coordinates too).
pub fn point_velocity(twist: &Vector6<f64>, p: &Vector3<f64>) -> Vector3<f64> {
    se3::angular(twist).cross(p) + se3::linear(twist)
}

/// The velocity in **space** coordinates of the body point with body coordinates `p_b`, from the
/// body twist: `ṗ_s = R (ω_b × p_b + v_b)`.
pub fn point_velocity_from_body(
    t: &Matrix4<f64>,
    body: &Vector6<f64>,
    p_body: &Vector3<f64>,
) -> Vector3<f64> {
    se3::parts(t).0 * point_velocity(body, p_body)
}

/// `Ṫ = T [V_b]`, the derivative of a motion with body twist `V_b` at `T`.
pub fn transform_derivative(t: &Matrix4<f64>, body: &Vector6<f64>) -> Matrix4<f64> {
    t * se3::hat(body)
}

/// The motion under a constant body twist: `T(t) = T₀ e^{[V_b] t}` (the twist is fixed in the
/// moving frame).
pub fn motion_with_body_twist(t0: &Matrix4<f64>, body: &Vector6<f64>, time: f64) -> Matrix4<f64> {
    t0 * se3::exp(&(body * time))
}

/// The motion under a constant spatial twist: `T(t) = e^{[V_s] t} T₀` (the twist is fixed in space).
pub fn motion_with_spatial_twist(
    t0: &Matrix4<f64>,
    spatial: &Vector6<f64>,
    time: f64,
) -> Matrix4<f64> {
    se3::exp(&(spatial * time)) * t0
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn a_stretching_derivative_is_rejected() {
        let r = Matrix3::identity();
        assert!(matches!(
            spatial_angular_velocity(&r, &Matrix3::identity()),
            Err(VelocityError::NotTangent { .. })
        ));
        assert!(matches!(
            body_angular_velocity(&(r * 2.0), &Matrix3::zeros()),
            Err(VelocityError::NotRotation(_))
        ));
        let mut t_dot = Matrix4::zeros();
        t_dot[(3, 3)] = 1.0;
        assert!(matches!(
            body_twist(&Matrix4::identity(), &t_dot),
            Err(VelocityError::NotTangent { .. })
        ));
        t_dot[(3, 3)] = f64::NAN;
        assert_eq!(
            spatial_twist(&Matrix4::identity(), &t_dot),
            Err(VelocityError::NonFinite)
        );
    }

    #[test]
    fn a_spinning_offset_body() {
        // Body at p = (1, 0, 0) spinning about its own z: V_b = (0,0,1, 0,0,0).
        let t = se3::from_parts(&Matrix3::identity(), &Vector3::x());
        let vb = Vector6::new(0.0, 0.0, 1.0, 0.0, 0.0, 0.0);
        let vs = spatial_twist(&t, &transform_derivative(&t, &vb)).unwrap();
        // Seen from space: ω = ẑ through (1,0,0), so the point at the space origin moves with
        // v = −ω × q = (0, −1, 0).
        assert!(
            (vs - Vector6::new(0.0, 0.0, 1.0, 0.0, -1.0, 0.0)).norm() < 1e-15,
            "{vs}"
        );
        assert!((spatial_from_body(&t, &vb) - vs).norm() < 1e-15);
        assert!((body_from_spatial(&t, &vs) - vb).norm() < 1e-15);
    }
}
