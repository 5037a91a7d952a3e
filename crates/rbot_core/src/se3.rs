//! Rigid-body motions as the Lie group SE(3) and its algebra se(3): homogeneous transforms, hat/vee,
//! the exponential and logarithm, the inverse, the adjoint maps, points versus vectors, projection
//! onto SE(3), distance to it, and a validator.
//!
//! ## Conventions
//! - A transform is `T = [[R, p], [0, 1]]` (4 × 4, bottom row `[0 0 0 1]`), `R ∈ SO(3)`, `p ∈ ℝ³`.
//! - A twist or screw is the 6-vector **`V = [ω; v]`, angular part first** (Modern Robotics' order;
//!   the notes write `(v, ω)` in chapter 3), with `[V] = [[ [ω], v ], [0, 0]]`.
//! - Exponential coordinates of a transform are `Sθ = [ωθ; vθ]` for a unit screw `S` and a
//!   distance `θ` (an angle in radians when `ω ≠ 0`).
//! - Homogeneous coordinates: a **point** `p` is `(p, 1)` and moves with the translation; a **vector**
//!   (a direction, a velocity, a difference of points) is `(v, 0)` and only turns.

use nalgebra::{Matrix3, Matrix4, Matrix6, Vector3, Vector4, Vector6};

use crate::NEAR_ZERO;
use crate::so3::{self, NotRotation};

/// The transform `[[R, p], [0, 1]]` (MR's `RpToTrans`).
#[inline]
pub fn from_parts(r: &Matrix3<f64>, p: &Vector3<f64>) -> Matrix4<f64> {
    let mut t = Matrix4::identity();
    t.fixed_view_mut::<3, 3>(0, 0).copy_from(r);
    t.fixed_view_mut::<3, 1>(0, 3).copy_from(p);
    t
}

/// The rotation block `R` (top-left 3 × 3) and translation `p` (top-right column) of `T` (MR's
/// `TransToRp`). The bottom row is not read.
#[inline]
pub fn parts(t: &Matrix4<f64>) -> (Matrix3<f64>, Vector3<f64>) {
    (
        t.fixed_view::<3, 3>(0, 0).into_owned(),
        t.fixed_view::<3, 1>(0, 3).into_owned(),
    )
}

/// The angular part `ω` (first three entries) of a 6-vector in `[ω; v]` order.
#[inline]
pub fn angular(v: &Vector6<f64>) -> Vector3<f64> {
    v.fixed_rows::<3>(0).into_owned()
}

/// The linear part `v` (last three entries) of a 6-vector in `[ω; v]` order.
#[inline]
pub fn linear(v: &Vector6<f64>) -> Vector3<f64> {
    v.fixed_rows::<3>(3).into_owned()
}

/// The 6-vector `[ω; v]` (angular part first).
#[inline]
pub fn stack(omega: &Vector3<f64>, v: &Vector3<f64>) -> Vector6<f64> {
    Vector6::new(omega.x, omega.y, omega.z, v.x, v.y, v.z)
}

/// `[V] = [[ [ω], v ], [0, 0]] ∈ se(3)` for `V = [ω; v]` (MR's `VecTose3`).
#[inline]
pub fn hat(twist: &Vector6<f64>) -> Matrix4<f64> {
    let mut m = Matrix4::zeros();
    m.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&so3::hat(&angular(twist)));
    m.fixed_view_mut::<3, 1>(0, 3).copy_from(&linear(twist));
    m
}

/// `V = [ω; v]` from `[V] = [[ [ω], v ], [0, 0]]` (MR's `se3ToVec`); `ω` is read with [`so3::vee`].
#[inline]
pub fn vee(m: &Matrix4<f64>) -> Vector6<f64> {
    let (w, v) = parts(m);
    stack(&so3::vee(&w), &v)
}

/// The exponential of `[Sθ]` for exponential coordinates `Sθ = [ωθ; vθ]` (MR's `MatrixExp6`; the
/// notes' (3.3.12) with bottom-right entry 1):
///
/// `e^{[S]θ} = [[e^{[ω]θ}, G(θ) v], [0, 1]]`, `G(θ) v = (Iθ + (1 − cos θ)[ω] + (θ − sin θ)[ω]²) v`,
///
/// evaluated without normalising as `p = (I + ((1 − cos θ)/θ²) [ωθ] + ((θ − sin θ)/θ³) [ωθ]²) vθ`,
/// with `θ = ‖ωθ‖` and cancellation-free coefficients (series for tiny angles; see [`crate::so3`]).
/// A pure translation (`ω = 0`) gives exactly `[[I, vθ], [0, 1]]`.
///
/// ```
/// use nalgebra::{Matrix4, Vector6};
/// use std::f64::consts::FRAC_PI_2;
/// // Modern Robotics' MatrixExp6 example: a quarter turn about x with v = (0, 1.5, 1.5)·(π/2).
/// let v = Vector6::new(FRAC_PI_2, 0.0, 0.0, 0.0, 1.5 * FRAC_PI_2, 1.5 * FRAC_PI_2);
/// let expected = Matrix4::new(1.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 1.0, 0.0, 3.0, 0.0, 0.0, 0.0, 1.0);
/// assert!((rbot_core::se3::exp(&v) - expected).norm() < 1e-14);
/// ```
#[inline]
pub fn exp(s_theta: &Vector6<f64>) -> Matrix4<f64> {
    let phi = angular(s_theta);
    let rho = linear(s_theta);
    let theta = phi.norm();
    let k = so3::hat(&phi);
    let k2 = k * k;
    // One evaluation of the coefficients, shared by R = I + a[φ] + b[φ]² (as in so3::exp) and
    // G = I + b[φ] + c[φ]².
    let so3::Coefficients { a, b, c } = so3::coefficients(theta);
    let r = Matrix3::identity() + k * a + k2 * b;
    let g = Matrix3::identity() + k * b + k2 * c;
    from_parts(&r, &(g * rho))
}

/// `(1 − (θ/2) cot(θ/2))/θ²`, the `[ω]²` coefficient of `G⁻¹`, with its series
/// `1/12 + θ²/720 + θ⁴/30240 + θ⁶/1209600` below `θ = 0.1`, and otherwise from the `sin θ`, `cos θ`
/// the logarithm already has (normalised), as `(1 − θ sin θ/(2(1 − cos θ)))/θ²` — finite up to and
/// including `θ = π`.
fn inverse_g_coefficient(theta: f64, sin_theta: f64, cos_theta: f64) -> f64 {
    if theta < 0.1 {
        let t2 = theta * theta;
        1.0 / 12.0 + t2 / 720.0 + t2 * t2 / 30_240.0 + t2 * t2 * t2 / 1_209_600.0
    } else {
        let h = sin_theta.hypot(cos_theta);
        (1.0 - theta * sin_theta / (2.0 * (h - cos_theta))) / (theta * theta)
    }
}

/// The logarithm of a transform as exponential coordinates `Sθ = [ωθ; vθ]` (MR's `MatrixLog6`,
/// returned as a vector): `ωθ = `[`so3::log`]`(R)` (with its care at `θ = 0` and `θ = π`) and
///
/// `vθ = G⁻¹ p = (I − ½ [ωθ] + ((1 − (θ/2) cot(θ/2))/θ²) [ωθ]²) p`,
///
/// which is finite on all of `θ ∈ [0, π]` (series near 0). A pure translation gives `[0; p]`.
/// The input is assumed to be in SE(3) ([`check_transform`]); the bottom row is not read.
///
/// ```
/// use nalgebra::Vector6;
/// use rbot_core::se3::{exp, log};
/// let v = Vector6::new(0.1, -0.2, 2.9, 1.0, 2.0, -0.5);
/// assert!((log(&exp(&v)) - v).norm() < 1e-12);
/// ```
#[inline]
pub fn log(t: &Matrix4<f64>) -> Vector6<f64> {
    let (r, p) = parts(t);
    let d = so3::log_details(&r);
    let phi = d.omega_theta;
    let k = so3::hat(&phi);
    let g_inv = Matrix3::identity() - 0.5 * k
        + k * k * inverse_g_coefficient(d.theta, d.sin_theta, d.cos_theta);
    stack(&phi, &(g_inv * p))
}

/// The inverse `T⁻¹ = [[Rᵀ, −Rᵀp], [0, 1]]` (MR's `TransInv`; the notes' (3.6.8) without the minus
/// sign is wrong, see [`crate::errata`]). Uses `R⁻¹ = Rᵀ`, so it is the inverse only for `R ∈ SO(3)`.
#[inline]
pub fn inverse(t: &Matrix4<f64>) -> Matrix4<f64> {
    let (r, p) = parts(t);
    let rt = r.transpose();
    from_parts(&rt, &(-(rt * p)))
}

/// The adjoint `Ad_T = [[R, 0], [[p]R, R]]` (6 × 6, for twists in `[ω; v]` order; MR's `Adjoint`):
/// a twist `V_b` in frame `b` is `V_a = Ad_{T_ab} V_b` in frame `a`.
#[inline]
pub fn adjoint(t: &Matrix4<f64>) -> Matrix6<f64> {
    let (r, p) = parts(t);
    let mut ad = Matrix6::zeros();
    ad.fixed_view_mut::<3, 3>(0, 0).copy_from(&r);
    ad.fixed_view_mut::<3, 3>(3, 3).copy_from(&r);
    ad.fixed_view_mut::<3, 3>(3, 0)
        .copy_from(&(so3::hat(&p) * r));
    ad
}

/// The small adjoint (Lie bracket) `ad_V = [[ [ω], 0 ], [ [v], [ω] ]]` for `V = [ω; v]` (MR's
/// `ad`): `ad_{V₁} V₂ = [V₁, V₂]`, the derivative of `Ad`.
#[inline]
pub fn small_adjoint(twist: &Vector6<f64>) -> Matrix6<f64> {
    let w = so3::hat(&angular(twist));
    let v = so3::hat(&linear(twist));
    let mut ad = Matrix6::zeros();
    ad.fixed_view_mut::<3, 3>(0, 0).copy_from(&w);
    ad.fixed_view_mut::<3, 3>(3, 3).copy_from(&w);
    ad.fixed_view_mut::<3, 3>(3, 0).copy_from(&v);
    ad
}

/// The homogeneous coordinates `(p, 1)` of a point.
pub fn to_homogeneous_point(p: &Vector3<f64>) -> Vector4<f64> {
    Vector4::new(p.x, p.y, p.z, 1.0)
}

/// The homogeneous coordinates `(v, 0)` of a free vector (direction, velocity, difference of points).
pub fn to_homogeneous_vector(v: &Vector3<f64>) -> Vector4<f64> {
    Vector4::new(v.x, v.y, v.z, 0.0)
}

/// The point `T (p, 1) = R p + t`: a point is turned *and* moved.
#[inline]
pub fn transform_point(t: &Matrix4<f64>, p: &Vector3<f64>) -> Vector3<f64> {
    (t * to_homogeneous_point(p)).xyz()
}

/// The vector `T (v, 0) = R v`: a free vector is only turned, the translation does not apply.
#[inline]
pub fn transform_vector(t: &Matrix4<f64>, v: &Vector3<f64>) -> Vector3<f64> {
    (t * to_homogeneous_vector(v)).xyz()
}

/// The nearest transform (MR's `ProjectToSE3`): `[[`[`so3::project`]`(R), p], [0, 1]]` — the rotation
/// block projected, the translation kept, the bottom row set to `[0 0 0 1]`.
pub fn project(m: &Matrix4<f64>) -> Matrix4<f64> {
    let (r, p) = parts(m);
    from_parts(&so3::project(&r), &p)
}

/// How far `m` is from SE(3) (MR's `DistanceToSE3`): with `R` the top-left block, the Frobenius norm
/// of `[[RᵀR, 0], [bottom row of m]] − I` when `det R > 0`, and `∞` when `det R ≤ 0` (the book returns
/// `1e9`). `NaN` for a non-finite entry.
pub fn distance(m: &Matrix4<f64>) -> f64 {
    if !m.iter().all(|x| x.is_finite()) {
        return f64::NAN;
    }
    let (r, _) = parts(m);
    if r.determinant() <= 0.0 {
        return f64::INFINITY;
    }
    let mut d = Matrix4::zeros();
    d.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&(r.transpose() * r));
    d.fixed_view_mut::<1, 4>(3, 0)
        .copy_from(&m.fixed_view::<1, 4>(3, 0));
    (d - Matrix4::identity()).norm()
}

/// Why a 4 × 4 matrix is not a rigid-body transform (see [`check_transform`]).
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum NotTransform {
    /// An entry is `NaN` or infinite.
    #[error("entry ({row}, {col}) is {value}, which is not a finite number")]
    NonFinite {
        /// 1-based row.
        row: usize,
        /// 1-based column.
        col: usize,
        /// The offending value.
        value: f64,
    },
    /// The bottom row is not `[0 0 0 1]`.
    #[error(
        "the bottom row is [{} {} {} {}], but a homogeneous transform has [0 0 0 1] (one entry 1, \
         not a block I)", row[0], row[1], row[2], row[3]
    )]
    BottomRow {
        /// The bottom row found.
        row: [f64; 4],
    },
    /// The top-left block is not a rotation.
    #[error("the rotation block is not a rotation: {0}")]
    Rotation(#[from] NotRotation),
}

/// Checks that `m ∈ SE(3)` with [`so3::ROTATION_TOLERANCE`]; see [`check_transform_with`].
///
/// # Errors
/// The first reason that applies, as [`NotTransform`].
pub fn check_transform(m: &Matrix4<f64>) -> Result<(), NotTransform> {
    check_transform_with(m, so3::ROTATION_TOLERANCE)
}

/// Checks that `m ∈ SE(3)`: all entries finite, bottom row within `tol` of `[0 0 0 1]`
/// (largest absolute deviation), and a rotation block accepted by [`so3::check_rotation_with`].
///
/// # Errors
/// The first reason that applies, as [`NotTransform`].
pub fn check_transform_with(m: &Matrix4<f64>, tol: f64) -> Result<(), NotTransform> {
    for col in 0..4 {
        for row in 0..4 {
            let value = m[(row, col)];
            if !value.is_finite() {
                return Err(NotTransform::NonFinite {
                    row: row + 1,
                    col: col + 1,
                    value,
                });
            }
        }
    }
    let bottom = [m[(3, 0)], m[(3, 1)], m[(3, 2)], m[(3, 3)]];
    let expected = [0.0, 0.0, 0.0, 1.0];
    if bottom
        .iter()
        .zip(expected)
        .any(|(a, b)| (a - b).abs() > tol)
    {
        return Err(NotTransform::BottomRow { row: bottom });
    }
    so3::check_rotation_with(&parts(m).0, tol)?;
    Ok(())
}

/// `true` when [`check_transform`] accepts `m`.
pub fn is_transform(m: &Matrix4<f64>) -> bool {
    check_transform(m).is_ok()
}

/// `true` when `‖ω‖ ≤` [`NEAR_ZERO`]: the twist is treated as a pure translation (MR's
/// `NearZero(‖ω‖)` in `AxisAng6`).
pub fn is_pure_translation(twist: &Vector6<f64>) -> bool {
    angular(twist).norm() <= NEAR_ZERO
}

#[cfg(test)]
#[allow(clippy::float_cmp, reason = "tests compare exact values on purpose")]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn pure_translation_is_exact() {
        let v = Vector6::new(0.0, 0.0, 0.0, 1.0, -2.0, 3.5);
        let t = exp(&v);
        assert_eq!(
            t,
            from_parts(&Matrix3::identity(), &Vector3::new(1.0, -2.0, 3.5))
        );
        assert_eq!(log(&t), v);
    }

    #[test]
    fn tiny_rotation_keeps_its_translation_coupling() {
        let v = Vector6::new(0.0, 0.0, 1e-8, 1.0, 0.0, 0.0);
        let t = exp(&v);
        // p = G v ≈ (1, θ/2, 0) for θ = 1e-8 about z.
        assert!((t[(1, 3)] - 0.5e-8).abs() < 1e-20, "{t}");
        assert!((log(&t) - v).norm() < 1e-20);
    }

    #[test]
    fn log_at_a_half_turn_is_finite() {
        let v = Vector6::new(std::f64::consts::PI, 0.0, 0.0, 0.3, 1.0, -2.0);
        let l = log(&exp(&v));
        assert!((l - v).norm() < 1e-12, "{l}");
    }

    #[test]
    fn points_move_and_vectors_only_turn() {
        let t = from_parts(
            &so3::exp(&(Vector3::z() * std::f64::consts::FRAC_PI_2)),
            &Vector3::new(1.0, 2.0, 3.0),
        );
        let x = Vector3::x();
        assert!((transform_point(&t, &x) - Vector3::new(1.0, 3.0, 3.0)).norm() < 1e-15);
        assert!((transform_vector(&t, &x) - Vector3::y()).norm() < 1e-15);
    }

    #[test]
    fn bad_bottom_rows_and_blocks_are_named() {
        let mut m = Matrix4::identity();
        m[(3, 0)] = 0.5;
        assert!(matches!(
            check_transform(&m),
            Err(NotTransform::BottomRow { .. })
        ));
        let mut m = Matrix4::identity();
        m[(1, 1)] = -1.0;
        assert!(matches!(
            check_transform(&m),
            Err(NotTransform::Rotation(NotRotation::Reflection { .. }))
        ));
        assert!(is_transform(&Matrix4::identity()));
        assert_eq!(distance(&Matrix4::identity()), 0.0);
    }
}
