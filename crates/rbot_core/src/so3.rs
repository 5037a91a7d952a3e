//! Rotations as the Lie group SO(3) and its algebra so(3): hat/vee, the exponential (Rodrigues'
//! formula), the logarithm, projection onto SO(3), distance to it, and a validator that says *why*
//! a matrix is not a rotation.
//!
//! ## Conventions
//! - An angular velocity or exponential coordinate is a column `ω ∈ ℝ³`; its skew-symmetric matrix is
//!   `[ω] = [[0, −ω₃, ω₂], [ω₃, 0, −ω₁], [−ω₂, ω₁, 0]]`, so that `[ω] p = ω × p`.
//! - Exponential coordinates are the product `ωθ` of a unit axis `ω` and an angle `θ` in radians;
//!   [`exp`] takes that product as one vector and [`log`] returns it, with `θ ∈ [0, π]`.
//!
//! ## Accuracy
//! Rodrigues' formula `e^{[ω]θ} = I + sin θ [ω] + (1 − cos θ) [ω]²` is evaluated as
//! `I + (sin θ/θ) [ωθ] + ((1 − cos θ)/θ²) [ωθ]²`, with both coefficients from their Taylor series
//! for tiny angles and `1 − cos θ = sin²θ/(1 + cos θ)` (no cancellation) otherwise. There is no cut-off below
//! which a rotation is dropped: a rotation by `1e-7` rad keeps its `1e-7`. The logarithm takes
//! `θ = atan2(‖ω sin θ‖, cos θ)` from the skew and trace parts (accurate at both ends, unlike
//! `acos`), uses a series below [`LOG_SERIES_THRESHOLD`], and near `π` (within
//! [`LOG_NEAR_PI_MARGIN`]) reads the axis from the symmetric part, which does not vanish there.

use std::f64::consts::PI;

use nalgebra::{Matrix3, Vector3};

use crate::NEAR_ZERO;

/// Below this angle (radians) `sin θ/θ` and `θ/sin θ` are evaluated by their Taylor series
/// (`1 − θ²/6 + θ⁴/120`, `1 + θ²/6 + 7θ⁴/360`); the first omitted term is below `1e-22`.
pub const SERIES_THRESHOLD: f64 = 1e-4;

/// Below this angle (radians) [`log`] uses the small-angle series branch ([`LogBranch::SmallAngle`]).
pub const LOG_SERIES_THRESHOLD: f64 = SERIES_THRESHOLD;

/// Within this distance of `π` (radians) [`log`] reads the axis from the symmetric part of `R`
/// ([`LogBranch::NearPi`]): there `sin θ`, and with it the skew part, goes to zero.
pub const LOG_NEAR_PI_MARGIN: f64 = 0.1;

/// Default tolerance of [`check_rotation`]: `‖RᵀR − I‖_F` and `|det R|` are compared against it.
pub const ROTATION_TOLERANCE: f64 = NEAR_ZERO;

/// Largest number of terms [`exp_series_partial_sums`] computes (a bound on what a user can ask for).
pub const MAX_SERIES_TERMS: usize = 64;

/// The coefficients of Rodrigues' formula and of `G(θ)` (see [`crate::se3::exp`]), from one
/// `sin_cos`: `a = sin θ/θ`, `b = (1 − cos θ)/θ²`, `c = (θ − sin θ)/θ³`.
///
/// Below [`SERIES_THRESHOLD`] `a` and `b` come from their Taylor series (`1 − θ²/6 + θ⁴/120`,
/// `1/2 − θ²/24 + θ⁴/720`); above it `1 − cos θ` is computed as `sin²θ/(1 + cos θ)` while
/// `cos θ > 0`, which does not cancel. `c` uses its series
/// `1/6 − θ²/120 + θ⁴/5040 − θ⁶/362880 + θ⁸/39916800` below `θ = 0.1`, where the direct form would
/// lose digits. At `θ = 0`: `(1, 1/2, 1/6)`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Coefficients {
    pub a: f64,
    pub b: f64,
    pub c: f64,
}

#[inline]
pub(crate) fn coefficients(theta: f64) -> Coefficients {
    let t2 = theta * theta;
    let c_series = || {
        1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0 - t2 * t2 * t2 / 362_880.0
            + t2 * t2 * t2 * t2 / 39_916_800.0
    };
    if theta.abs() < SERIES_THRESHOLD {
        return Coefficients {
            a: 1.0 - t2 / 6.0 * (1.0 - t2 / 20.0),
            b: 0.5 - t2 / 24.0 * (1.0 - t2 / 30.0),
            c: c_series(),
        };
    }
    let (s, co) = theta.sin_cos();
    let one_minus_cos = if co > 0.0 {
        s * s / (1.0 + co)
    } else {
        1.0 - co
    };
    Coefficients {
        a: s / theta,
        b: one_minus_cos / t2,
        c: if theta.abs() < 0.1 {
            c_series()
        } else {
            (theta - s) / (theta * t2)
        },
    }
}

/// The skew-symmetric matrix of `ω` ("hat", MR's `VecToso3`):
/// `[ω] = [[0, −ω₃, ω₂], [ω₃, 0, −ω₁], [−ω₂, ω₁, 0]]`, so that `[ω] p = ω × p`.
///
/// ```
/// use nalgebra::Vector3;
/// let w = Vector3::new(1.0, 2.0, 3.0);
/// let p = Vector3::new(-1.0, 0.5, 4.0);
/// assert!((rbot_core::so3::hat(&w) * p - w.cross(&p)).norm() < 1e-15);
/// ```
#[inline]
pub fn hat(omega: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(
        0.0, -omega.z, omega.y, //
        omega.z, 0.0, -omega.x, //
        -omega.y, omega.x, 0.0,
    )
}

/// The vector of a skew-symmetric matrix ("vee", MR's `so3ToVec`): `(m₃₂, m₁₃, m₂₁)` (1-based
/// entries), the inverse of [`hat`]. The other three entries are not read, exactly as in the book;
/// use [`vee_of_skew_part`] for a matrix that is only approximately skew.
#[inline]
pub fn vee(m: &Matrix3<f64>) -> Vector3<f64> {
    Vector3::new(m[(2, 1)], m[(0, 2)], m[(1, 0)])
}

/// The vector of the skew-symmetric part `(M − Mᵀ)/2` of any matrix:
/// `½ (m₃₂ − m₂₃, m₁₃ − m₃₁, m₂₁ − m₁₂)`. For a rotation `R = e^{[ω]θ}` this is `ω sin θ`.
#[inline]
pub fn vee_of_skew_part(m: &Matrix3<f64>) -> Vector3<f64> {
    0.5 * Vector3::new(
        m[(2, 1)] - m[(1, 2)],
        m[(0, 2)] - m[(2, 0)],
        m[(1, 0)] - m[(0, 1)],
    )
}

/// The exponential of `[ωθ]` (Rodrigues' formula, eq. (3.5.3) of the notes in corrected form; MR's
/// `MatrixExp3` applied to `[ωθ]`): with `θ = ‖ωθ‖`,
/// `e^{[ω]θ} = I + (sin θ/θ) [ωθ] + ((1 − cos θ)/θ²) [ωθ]²`.
///
/// Takes the exponential coordinates `ωθ` as one vector (`ω` a unit axis, `θ` the angle in
/// radians). Accurate for tiny non-zero angles (see the module docs); `ωθ = 0` gives exactly `I`.
/// A non-finite input gives a non-finite matrix.
///
/// ```
/// use nalgebra::{Matrix3, Vector3};
/// // A quarter turn about z maps x to y.
/// let r = rbot_core::so3::exp(&(Vector3::z() * std::f64::consts::FRAC_PI_2));
/// let expected = Matrix3::new(0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0);
/// assert!((r - expected).norm() < 1e-15);
/// ```
#[inline]
pub fn exp(omega_theta: &Vector3<f64>) -> Matrix3<f64> {
    let theta = omega_theta.norm();
    let k = hat(omega_theta);
    let Coefficients { a, b, .. } = coefficients(theta);
    Matrix3::identity() + k * a + k * k * b
}

/// Which formula [`log`] used.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LogBranch {
    /// `θ <` [`LOG_SERIES_THRESHOLD`] (including the identity, `θ = 0`): `ωθ = (θ/sin θ) · ω sin θ`
    /// with `θ/sin θ = 1 + θ²/6 + 7θ⁴/360`.
    SmallAngle,
    /// The regular case: `ω = vee((R − Rᵀ)/2) / sin θ`.
    Regular,
    /// `π − θ <` [`LOG_NEAR_PI_MARGIN`]: `ωωᵀ = ((R + Rᵀ)/2 − cos θ I)/(1 − cos θ)` (which is
    /// `(R + I)/2` at `θ = π`); `ω` is its column with the largest diagonal entry, normalised, with
    /// the sign that agrees with the skew part `ω sin θ` (at `θ = π` exactly, where that part is zero,
    /// the sign that makes the chosen entry positive: both `±ωπ` are logarithms then).
    NearPi,
}

impl LogBranch {
    /// A short description for the user interface.
    pub fn describe(self) -> &'static str {
        match self {
            Self::SmallAngle => "small angle: series for θ/sin θ",
            Self::Regular => "regular: axis from the skew part (R − Rᵀ)/2",
            Self::NearPi => "near π: axis from the symmetric part (R + Rᵀ)/2",
        }
    }
}

/// Every intermediate quantity of the logarithm of a rotation, for a lesson to show.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LogDetails {
    /// `tr R`.
    pub trace: f64,
    /// `cos θ = (tr R − 1)/2`, clamped to `[−1, 1]`.
    pub cos_theta: f64,
    /// `sin θ = ‖vee((R − Rᵀ)/2)‖ ≥ 0`.
    pub sin_theta: f64,
    /// The angle `θ = atan2(sin θ, cos θ) ∈ [0, π]`, radians.
    pub theta: f64,
    /// The unit axis `ω`; `None` when `θ = 0` (the identity has no axis).
    pub axis: Option<Vector3<f64>>,
    /// The exponential coordinates `ωθ` (zero for the identity).
    pub omega_theta: Vector3<f64>,
    /// Which formula produced `ω`.
    pub branch: LogBranch,
}

/// The logarithm of a rotation with all its intermediate quantities (see [`LogDetails`] and
/// [`LogBranch`] for the formulas).
///
/// The input is assumed to be a rotation ([`check_rotation`] tells whether it is); for other finite
/// matrices the formulas still run and return *some* vector. A non-finite entry gives `NaN`s.
///
/// ```
/// use nalgebra::Matrix3;
/// use rbot_core::so3::{log_details, LogBranch};
/// // diag(1, −1, −1) is a half turn about x: θ = π, axis ±x, never a zero log.
/// let d = log_details(&Matrix3::from_diagonal(&nalgebra::Vector3::new(1.0, -1.0, -1.0)));
/// assert_eq!(d.branch, LogBranch::NearPi);
/// assert!((d.theta - std::f64::consts::PI).abs() < 1e-15);
/// assert!((d.axis.unwrap().x.abs() - 1.0).abs() < 1e-15);
/// ```
pub fn log_details(r: &Matrix3<f64>) -> LogDetails {
    let trace = r.trace();
    let cos_theta = ((trace - 1.0) / 2.0).clamp(-1.0, 1.0);
    let skew = vee_of_skew_part(r);
    let sin_theta = skew.norm();
    let theta = sin_theta.atan2(cos_theta);
    if !(theta.is_finite() && r.iter().all(|x| x.is_finite())) {
        return LogDetails {
            trace,
            cos_theta: f64::NAN,
            sin_theta: f64::NAN,
            theta: f64::NAN,
            axis: None,
            omega_theta: Vector3::repeat(f64::NAN),
            branch: LogBranch::Regular,
        };
    }
    let (axis, omega_theta, branch) = if theta < LOG_SERIES_THRESHOLD {
        let t2 = theta * theta;
        let theta_over_sin = 1.0 + t2 / 6.0 + 7.0 * t2 * t2 / 360.0;
        let axis = (sin_theta > 0.0).then(|| skew / sin_theta);
        (axis, skew * theta_over_sin, LogBranch::SmallAngle)
    } else if PI - theta < LOG_NEAR_PI_MARGIN {
        let sym = 0.5 * (r + r.transpose());
        let outer = (sym - Matrix3::identity() * cos_theta) / (1.0 - cos_theta);
        let i = (0..3)
            .max_by(|&a, &b| outer[(a, a)].total_cmp(&outer[(b, b)]))
            .unwrap_or(0);
        let mut axis: Vector3<f64> = outer.column(i).into_owned();
        axis /= axis.norm();
        if axis.dot(&skew) < 0.0 {
            axis = -axis;
        }
        (Some(axis), axis * theta, LogBranch::NearPi)
    } else {
        let axis = skew / sin_theta;
        (Some(axis), axis * theta, LogBranch::Regular)
    };
    LogDetails {
        trace,
        cos_theta,
        sin_theta,
        theta,
        axis,
        omega_theta,
        branch,
    }
}

/// The logarithm of a rotation as exponential coordinates `ωθ` with `θ ∈ [0, π]` (MR's
/// `MatrixLog3`, returned as a vector rather than `[ωθ]`): the inverse of [`exp`], so that
/// `exp(log(R)) = R`. The identity gives `0`; a half turn gives `ωπ` with a true unit `ω`. See
/// [`log_details`] for the branches and the intermediate quantities.
///
/// ```
/// use nalgebra::Vector3;
/// use rbot_core::so3::{exp, log};
/// let w = Vector3::new(0.3, -1.2, 0.4);
/// assert!((log(&exp(&w)) - w).norm() < 1e-14);
/// ```
#[inline]
pub fn log(r: &Matrix3<f64>) -> Vector3<f64> {
    log_details(r).omega_theta
}

/// The nearest rotation to `m` in the Frobenius norm (MR's `ProjectToSO3`): with the SVD
/// `m = U Σ Vᵀ`, `R = U Vᵀ`; if `det(U Vᵀ) = −1`, the column of `U` belonging to the smallest
/// singular value is negated first, giving `R = U diag(…, −1, …) Vᵀ` (the book's code negates the
/// third column of `R` instead, which is only right when the singular values are sorted).
///
/// Every finite matrix has a projection (for a singular one it is not unique, and one is returned).
/// A non-finite entry gives a matrix of `NaN`s.
pub fn project(m: &Matrix3<f64>) -> Matrix3<f64> {
    if !m.iter().all(|x| x.is_finite()) {
        return Matrix3::repeat(f64::NAN);
    }
    let Some(svd) = m.try_svd_unordered(true, true, f64::EPSILON, 1000) else {
        return Matrix3::repeat(f64::NAN);
    };
    let (Some(mut u), Some(v_t)) = (svd.u, svd.v_t) else {
        return Matrix3::repeat(f64::NAN);
    };
    if (u * v_t).determinant() < 0.0 {
        let smallest = (0..3)
            .min_by(|&a, &b| svd.singular_values[a].total_cmp(&svd.singular_values[b]))
            .unwrap_or(2);
        u.column_mut(smallest).neg_mut();
    }
    u * v_t
}

/// How far `m` is from SO(3) (MR's `DistanceToSO3`): `‖mᵀm − I‖_F` when `det m > 0`, and `∞` when
/// `det m ≤ 0` (no continuous path of rotations reaches it; the book returns `1e9` there). `0` exactly
/// for a rotation up to rounding; `NaN` for a non-finite entry.
pub fn distance(m: &Matrix3<f64>) -> f64 {
    if !m.iter().all(|x| x.is_finite()) {
        return f64::NAN;
    }
    if m.determinant() > 0.0 {
        (m.transpose() * m - Matrix3::identity()).norm()
    } else {
        f64::INFINITY
    }
}

/// Why a matrix is not a rotation (see [`check_rotation`]).
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum NotRotation {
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
    /// `det R ≈ 0`: the matrix flattens space onto a plane, a line or a point.
    #[error(
        "det R = {det:.3e} ≈ 0: the matrix is singular (it squashes space flat), so it is not a \
         rotation, whose determinant is 1"
    )]
    Singular {
        /// The determinant.
        det: f64,
    },
    /// The columns are not orthonormal: `‖RᵀR − I‖_F` exceeds the tolerance.
    #[error(
        "the columns are not orthonormal: ‖RᵀR − I‖ = {error:.3e} (a rotation keeps lengths and \
         angles, so RᵀR = I)"
    )]
    NotOrthogonal {
        /// `‖RᵀR − I‖_F`.
        error: f64,
        /// The determinant.
        det: f64,
    },
    /// Orthogonal with `det R ≈ −1`: a reflection (a mirror image), not a rotation.
    #[error(
        "det R = {det:.3}: the matrix is orthogonal but a reflection (it turns a right-handed frame \
         into a left-handed one); a rotation has det R = +1"
    )]
    Reflection {
        /// The determinant.
        det: f64,
    },
}

/// Checks that `m` is a rotation with [`ROTATION_TOLERANCE`]; see [`check_rotation_with`].
///
/// # Errors
/// The first reason that applies, as [`NotRotation`].
///
/// ```
/// use nalgebra::{Matrix3, Vector3};
/// use rbot_core::so3::{check_rotation, NotRotation};
/// let flat = Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, 0.0));
/// assert!(matches!(check_rotation(&flat), Err(NotRotation::Singular { .. })));
/// let half_turn = Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, -1.0));
/// assert!(check_rotation(&half_turn).is_ok());
/// let mirror = Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, -1.0));
/// assert!(matches!(check_rotation(&mirror), Err(NotRotation::Reflection { .. })));
/// ```
pub fn check_rotation(m: &Matrix3<f64>) -> Result<(), NotRotation> {
    check_rotation_with(m, ROTATION_TOLERANCE)
}

/// Checks that `m ∈ SO(3)`: all entries finite, `|det m| > tol` (else [`NotRotation::Singular`]),
/// `‖mᵀm − I‖_F ≤ tol` (else [`NotRotation::NotOrthogonal`]) and `det m > 0` (else
/// [`NotRotation::Reflection`]), in that order. Matrices typed with four decimals need `tol ≈ 1e-3`
/// (the book's `TestIfSO3` uses `1e-3`).
///
/// # Errors
/// The first reason that applies, as [`NotRotation`].
pub fn check_rotation_with(m: &Matrix3<f64>, tol: f64) -> Result<(), NotRotation> {
    for col in 0..3 {
        for row in 0..3 {
            let value = m[(row, col)];
            if !value.is_finite() {
                return Err(NotRotation::NonFinite {
                    row: row + 1,
                    col: col + 1,
                    value,
                });
            }
        }
    }
    let det = m.determinant();
    if det.abs() <= tol {
        return Err(NotRotation::Singular { det });
    }
    let error = (m.transpose() * m - Matrix3::identity()).norm();
    if error > tol {
        return Err(NotRotation::NotOrthogonal { error, det });
    }
    if det < 0.0 {
        return Err(NotRotation::Reflection { det });
    }
    Ok(())
}

/// `true` when [`check_rotation`] accepts `m`.
pub fn is_rotation(m: &Matrix3<f64>) -> bool {
    check_rotation(m).is_ok()
}

/// Why a vector cannot serve as a rotation or screw axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum AxisError {
    /// The vector is zero (or shorter than [`NEAR_ZERO`]): it has no direction.
    #[error("the axis is the zero vector, which has no direction")]
    Zero,
    /// A component is `NaN` or infinite.
    #[error("the axis has a component that is not a finite number")]
    NonFinite,
}

/// The unit vector `a/‖a‖`.
///
/// # Errors
/// [`AxisError::NonFinite`] for a non-finite component, [`AxisError::Zero`] when `‖a‖ ≤`
/// [`NEAR_ZERO`].
pub fn unit_axis(a: &Vector3<f64>) -> Result<Vector3<f64>, AxisError> {
    if !a.iter().all(|x| x.is_finite()) {
        return Err(AxisError::NonFinite);
    }
    let n = a.norm();
    if n <= NEAR_ZERO {
        return Err(AxisError::Zero);
    }
    Ok(a / n)
}

/// The partial sums `S_n = Σ_{k=0}^{n} ([ω]θ)^k / k!` of the exponential series, for `n = 0 …
/// terms` (so `terms + 1` matrices, `S₀ = I`; `terms` is capped at [`MAX_SERIES_TERMS`]). For a unit
/// `ω` they converge to Rodrigues' closed form [`exp`]`(ωθ)` — the lesson shows how fast. Any `ω`
/// is accepted (the series is that of `e^{[ω]θ}` whatever the length of `ω`).
///
/// ```
/// use nalgebra::Vector3;
/// use rbot_core::so3::{exp, exp_series_partial_sums};
/// let sums = exp_series_partial_sums(&Vector3::z(), 1.0, 20);
/// assert_eq!(sums.len(), 21);
/// assert!((sums[20] - exp(&Vector3::z())).norm() < 1e-15);
/// ```
pub fn exp_series_partial_sums(
    omega: &Vector3<f64>,
    theta: f64,
    terms: usize,
) -> Vec<Matrix3<f64>> {
    let terms = terms.min(MAX_SERIES_TERMS);
    let a = hat(omega) * theta;
    let mut term = Matrix3::identity();
    let mut sum = term;
    let mut out = Vec::with_capacity(terms + 1);
    out.push(sum);
    for k in 1..=terms {
        term = term * a / (k as f64);
        sum += term;
        out.push(sum);
    }
    out
}

/// The three terms of Rodrigues' formula for a unit axis (see [`rodrigues_terms`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RodriguesTerms {
    /// The unit axis `ω` used.
    pub axis: Vector3<f64>,
    /// `I`.
    pub identity: Matrix3<f64>,
    /// `sin θ [ω]`.
    pub sin_term: Matrix3<f64>,
    /// `(1 − cos θ) [ω]²`.
    pub cos_term: Matrix3<f64>,
    /// Their sum `e^{[ω]θ}`.
    pub sum: Matrix3<f64>,
}

/// The closed form `e^{[ω]θ} = I + sin θ [ω] + (1 − cos θ) [ω]²` term by term, after normalising
/// `axis` to the unit `ω`.
///
/// # Errors
/// [`AxisError`] for a zero or non-finite axis.
pub fn rodrigues_terms(axis: &Vector3<f64>, theta: f64) -> Result<RodriguesTerms, AxisError> {
    let w = unit_axis(axis)?;
    let k = hat(&w);
    let identity = Matrix3::identity();
    let sin_term = k * theta.sin();
    let cos_term = k * k * (1.0 - theta.cos());
    Ok(RodriguesTerms {
        axis: w,
        identity,
        sin_term,
        cos_term,
        sum: identity + sin_term + cos_term,
    })
}

#[cfg(test)]
#[allow(clippy::float_cmp, reason = "tests compare exact values on purpose")]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn tiny_rotations_are_kept() {
        let w = Vector3::new(1e-7, 0.0, 0.0);
        let r = exp(&w);
        assert!((r[(2, 1)] - 1e-7f64.sin()).abs() < 1e-22, "{r}");
        assert!((log(&r) - w).norm() < 1e-22);
        assert_eq!(log_details(&r).branch, LogBranch::SmallAngle);
        assert_eq!(exp(&Vector3::zeros()), Matrix3::identity());
        assert_eq!(log(&Matrix3::identity()), Vector3::zeros());
        assert_eq!(log_details(&Matrix3::identity()).axis, None);
    }

    #[test]
    fn series_coefficients_are_continuous_at_their_thresholds() {
        for t in [SERIES_THRESHOLD, 0.1] {
            let below = coefficients(t * (1.0 - 1e-12));
            let above = coefficients(t * (1.0 + 1e-12));
            for (x, y) in [(below.a, above.a), (below.b, above.b), (below.c, above.c)] {
                assert!((x - y).abs() < 1e-12, "jump at {t}: {x} vs {y}");
            }
        }
        let zero = coefficients(0.0);
        assert_eq!((zero.a, zero.b, zero.c), (1.0, 0.5, 1.0 / 6.0));
        for t in [1e-3, 0.5, 1.5, 3.0] {
            let k = coefficients(t);
            let half = (0.5 * t).sin();
            assert!(
                (k.b - 2.0 * half * half / (t * t)).abs() < 1e-15,
                "b at {t}"
            );
        }
    }

    #[test]
    fn near_pi_gets_the_sign_from_the_skew_part() {
        let w = Vector3::new(0.2, -0.5, 0.7).normalize() * (PI - 1e-7);
        let d = log_details(&exp(&w));
        assert_eq!(d.branch, LogBranch::NearPi);
        assert!((d.omega_theta - w).norm() < 1e-9, "{:?}", d.omega_theta);
    }

    #[test]
    fn non_finite_input_is_reported() {
        let mut m = Matrix3::identity();
        m[(1, 2)] = f64::NAN;
        assert!(matches!(
            check_rotation(&m),
            Err(NotRotation::NonFinite { row: 2, col: 3, .. })
        ));
        assert!(log(&m).iter().all(|x| x.is_nan()));
        assert!(project(&m).iter().all(|x| x.is_nan()));
        assert!(distance(&m).is_nan());
        assert_eq!(unit_axis(&Vector3::zeros()), Err(AxisError::Zero));
    }

    #[test]
    fn projection_fixes_a_reflection_and_keeps_rotations() {
        let mirror = Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, -1.0));
        let r = project(&mirror);
        assert!(check_rotation(&r).is_ok(), "{r}");
        let noisy = exp(&Vector3::new(0.3, 0.2, -1.0)) + Matrix3::repeat(1e-3);
        let r = project(&noisy);
        assert!(check_rotation(&r).is_ok());
        assert!((r - noisy).norm() < 5e-3);
        assert_eq!(distance(&mirror), f64::INFINITY);
    }
}
