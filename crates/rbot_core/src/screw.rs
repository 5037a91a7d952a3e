//! Screws: twists `V = [ω; v]` and wrenches `F = [m; f]` as types, their pitch, magnitude and axis
//! (a Plücker line), unit screws, screw motions `e^{[S]θ}`, and the reciprocal product (power).
//!
//! ## Conventions
//! - A [`Twist`] is `[ω; v]`: angular velocity first, then the velocity of the body point at the
//!   origin (Modern Robotics' order; the notes list `(T₁ … T₆)` with `ω = (T₁, T₂, T₃)` too).
//! - A [`Wrench`] is `[m; f]`: moment about the origin first, then force.
//! - The angular part counts as zero when `‖ω‖ ≤` [`NEAR_ZERO`] (MR's `NearZero`), for a twist's
//!   pitch, magnitude and normalisation alike; likewise the force of a wrench.
//!
//! ## Formulas
//! For `ω ≠ 0` a twist has pitch `h = ω·v/‖ω‖²` (3.1.6), magnitude `‖ω‖` (3.1.7) and an axis, the line
//! with direction `ω/‖ω‖` through the point `q = ω × v/‖ω‖²` (the point of the line closest to the
//! origin); then `v = −ω × q + hω`. For `ω = 0` the pitch is infinite, the magnitude `‖v‖`, and the
//! motion a translation along `v`. A line with unit direction `d` through `q` has Plücker coordinates
//! `(d, q × d)`: the direction and the moment of the line about the origin. A wrench has pitch
//! `m·f/‖f‖²` and its axis, the line of action, has direction `f/‖f‖` through `f × m/‖f‖²`.

use nalgebra::{Matrix4, Vector3, Vector6};

use crate::NEAR_ZERO;
use crate::se3;
use crate::so3::{self, AxisError};

/// Why a screw could not be built or normalised.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum ScrewError {
    /// The direction of the axis is the zero vector (shorter than [`NEAR_ZERO`]).
    #[error("the screw axis direction is the zero vector, which has no direction")]
    ZeroDirection,
    /// An input (a component, the pitch, the point) is `NaN` or infinite.
    #[error("a screw input is not a finite number")]
    NonFinite,
    /// The twist (or wrench) is zero, so it has no axis and no unit screw.
    #[error(
        "the screw is zero (no rotation above 1e-6 rad and no translation), so it has no axis to \
         normalise along"
    )]
    ZeroScrew,
}

impl From<AxisError> for ScrewError {
    fn from(e: AxisError) -> Self {
        match e {
            AxisError::Zero => Self::ZeroDirection,
            AxisError::NonFinite => Self::NonFinite,
        }
    }
}

/// The pitch of a screw: translation per radian of rotation along the axis, or infinite for a pure
/// translation (a twist) or a pure couple (a wrench).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Pitch {
    /// A finite pitch `h` (length per radian); `0` is a pure rotation.
    Finite(f64),
    /// Infinite pitch: no rotation (a twist) or no force (a wrench).
    Infinite,
}

impl Pitch {
    /// The pitch as a number, `f64::INFINITY` for [`Pitch::Infinite`].
    pub fn value(self) -> f64 {
        match self {
            Self::Finite(h) => h,
            Self::Infinite => f64::INFINITY,
        }
    }

    /// `true` for [`Pitch::Infinite`].
    pub fn is_infinite(self) -> bool {
        matches!(self, Self::Infinite)
    }
}

/// A screw axis as a Plücker line with a pitch.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScrewAxis {
    /// Unit direction `d` of the line.
    pub direction: Vector3<f64>,
    /// The point of the line closest to the origin (the origin itself for an infinite pitch, where
    /// only the direction is defined).
    pub point: Vector3<f64>,
    /// The moment of the line about the origin, `point × direction` (zero for an infinite pitch).
    pub moment: Vector3<f64>,
    /// The pitch.
    pub pitch: Pitch,
}

/// `S = [s; −s × q + h s]` for the axis through `q` with direction `s` and pitch `h` (MR's
/// `ScrewToAxis`; `s` is used as given).
pub fn screw_vector(q: &Vector3<f64>, s: &Vector3<f64>, h: f64) -> Vector6<f64> {
    se3::stack(s, &(q.cross(s) + s * h))
}

/// The magnitude of a twist (3.1.7): `‖ω‖`, or `‖v‖` when `‖ω‖ ≤` [`NEAR_ZERO`].
pub fn twist_magnitude(v: &Vector6<f64>) -> f64 {
    if se3::is_pure_translation(v) {
        se3::linear(v).norm()
    } else {
        se3::angular(v).norm()
    }
}

/// A twist (or screw) `V = [ω; v]`, angular part first.
#[derive(Clone, Copy, Debug, PartialEq)]
#[must_use]
pub struct Twist(pub Vector6<f64>);

impl Twist {
    /// `[ω; v]`.
    pub fn new(angular: Vector3<f64>, linear: Vector3<f64>) -> Self {
        Self(se3::stack(&angular, &linear))
    }

    /// The 6-vector `[ω; v]`.
    pub fn as_vector(&self) -> &Vector6<f64> {
        &self.0
    }

    /// The angular part `ω`.
    pub fn angular(&self) -> Vector3<f64> {
        se3::angular(&self.0)
    }

    /// The linear part `v` (velocity of the body point at the origin).
    pub fn linear(&self) -> Vector3<f64> {
        se3::linear(&self.0)
    }

    /// `true` when `‖ω‖ ≤` [`NEAR_ZERO`].
    pub fn is_pure_translation(&self) -> bool {
        se3::is_pure_translation(&self.0)
    }

    /// The pitch `h = ω·v/‖ω‖²` (3.1.6), [`Pitch::Infinite`] for a pure translation (and the zero
    /// twist).
    pub fn pitch(&self) -> Pitch {
        if self.is_pure_translation() {
            Pitch::Infinite
        } else {
            let w = self.angular();
            Pitch::Finite(w.dot(&self.linear()) / w.norm_squared())
        }
    }

    /// The magnitude (3.1.7): `‖ω‖`, or `‖v‖` for a pure translation.
    pub fn magnitude(&self) -> f64 {
        twist_magnitude(&self.0)
    }

    /// The screw axis: direction `ω/‖ω‖` through `q = ω × v/‖ω‖²`, moment `q × ω/‖ω‖`, and the pitch;
    /// for a pure translation the direction `v/‖v‖` (point and moment zero, pitch infinite).
    ///
    /// # Errors
    /// [`ScrewError::NonFinite`] or [`ScrewError::ZeroScrew`].
    pub fn axis(&self) -> Result<ScrewAxis, ScrewError> {
        let (unit, _) = self.normalize()?;
        let w = unit.angular();
        if self.is_pure_translation() {
            return Ok(ScrewAxis {
                direction: unit.linear(),
                point: Vector3::zeros(),
                moment: Vector3::zeros(),
                pitch: Pitch::Infinite,
            });
        }
        let point = w.cross(&unit.linear());
        Ok(ScrewAxis {
            direction: w,
            point,
            moment: point.cross(&w),
            pitch: self.pitch(),
        })
    }

    /// The unit screw `S` and distance `θ` with `V = Sθ`: `θ =` [`Twist::magnitude`], `S = V/θ` (MR's
    /// `AxisAng6`). `‖ω_S‖ = 1`, or `‖v_S‖ = 1` for a pure translation.
    ///
    /// # Errors
    /// [`ScrewError::NonFinite`] for a non-finite component, [`ScrewError::ZeroScrew`] when the
    /// magnitude is zero.
    pub fn normalize(&self) -> Result<(Self, f64), ScrewError> {
        if !self.0.iter().all(|x| x.is_finite()) {
            return Err(ScrewError::NonFinite);
        }
        let theta = self.magnitude();
        if theta == 0.0 {
            return Err(ScrewError::ZeroScrew);
        }
        Ok((Self(self.0 / theta), theta))
    }

    /// The unit screw through the point `q` with direction `s` and pitch `h` (length per radian):
    /// `S = [ŝ; −ŝ × q + h ŝ]` with `ŝ = s/‖s‖` — a non-unit `s` is **normalised** (unlike MR's
    /// `ScrewToAxis`, see [`screw_vector`]).
    ///
    /// # Errors
    /// [`ScrewError::ZeroDirection`] for `‖s‖ ≤` [`NEAR_ZERO`], [`ScrewError::NonFinite`] for a
    /// non-finite `q`, `s` or `h`.
    ///
    /// ```
    /// use nalgebra::{Vector3, Vector6};
    /// use rbot_core::screw::Twist;
    /// let s = Twist::from_axis(&Vector3::new(3.0, 0.0, 0.0), &Vector3::z(), 2.0).unwrap();
    /// assert_eq!(s.0, Vector6::new(0.0, 0.0, 1.0, 0.0, -3.0, 2.0));
    /// ```
    pub fn from_axis(q: &Vector3<f64>, s: &Vector3<f64>, h: f64) -> Result<Self, ScrewError> {
        if !(h.is_finite() && q.iter().all(|x| x.is_finite())) {
            return Err(ScrewError::NonFinite);
        }
        let s = so3::unit_axis(s)?;
        Ok(Self(screw_vector(q, &s, h)))
    }

    /// The unit pure-translation screw `[0; d/‖d‖]` (infinite pitch) along `direction`.
    ///
    /// # Errors
    /// [`ScrewError::ZeroDirection`] or [`ScrewError::NonFinite`].
    pub fn pure_translation(direction: &Vector3<f64>) -> Result<Self, ScrewError> {
        let d = so3::unit_axis(direction)?;
        Ok(Self::new(Vector3::zeros(), d))
    }

    /// The screw motion `e^{[S]θ}` ([`se3::exp`] of `Sθ`); see [`screw_motion`].
    pub fn exp(&self, theta: f64) -> Matrix4<f64> {
        se3::exp(&(self.0 * theta))
    }

    /// The same twist in another frame: `V_a = Ad_{T_ab} V_b` for `self = V_b`, `t_ab = T_ab`.
    pub fn transformed(&self, t_ab: &Matrix4<f64>) -> Self {
        Self(se3::adjoint(t_ab) * self.0)
    }
}

/// The screw motion `e^{[S]θ} ∈ SE(3)`: rotation by `θ` about the axis of `S` together with
/// translation `hθ` along it (or translation by `θ` for an infinite pitch).
pub fn screw_motion(s: &Twist, theta: f64) -> Matrix4<f64> {
    s.exp(theta)
}

/// A wrench `F = [m; f]`, moment first.
#[derive(Clone, Copy, Debug, PartialEq)]
#[must_use]
pub struct Wrench(pub Vector6<f64>);

impl Wrench {
    /// `[m; f]`.
    pub fn new(moment: Vector3<f64>, force: Vector3<f64>) -> Self {
        Self(se3::stack(&moment, &force))
    }

    /// The 6-vector `[m; f]`.
    pub fn as_vector(&self) -> &Vector6<f64> {
        &self.0
    }

    /// The moment `m` about the origin.
    pub fn moment(&self) -> Vector3<f64> {
        se3::angular(&self.0)
    }

    /// The force `f`.
    pub fn force(&self) -> Vector3<f64> {
        se3::linear(&self.0)
    }

    /// The pitch `m·f/‖f‖²`, [`Pitch::Infinite`] for a pure couple (`‖f‖ ≤` [`NEAR_ZERO`]).
    pub fn pitch(&self) -> Pitch {
        let f = self.force();
        if f.norm() <= NEAR_ZERO {
            Pitch::Infinite
        } else {
            Pitch::Finite(self.moment().dot(&f) / f.norm_squared())
        }
    }

    /// The wrench axis (line of action): direction `f/‖f‖` through `f × m/‖f‖²`; for a pure couple
    /// the direction `m/‖m‖` (point and moment zero, pitch infinite).
    ///
    /// # Errors
    /// [`ScrewError::NonFinite`], or [`ScrewError::ZeroScrew`] for a zero wrench.
    pub fn axis(&self) -> Result<ScrewAxis, ScrewError> {
        if !self.0.iter().all(|x| x.is_finite()) {
            return Err(ScrewError::NonFinite);
        }
        let (m, f) = (self.moment(), self.force());
        match self.pitch() {
            Pitch::Infinite => {
                let direction = so3::unit_axis(&m).map_err(|_| ScrewError::ZeroScrew)?;
                Ok(ScrewAxis {
                    direction,
                    point: Vector3::zeros(),
                    moment: Vector3::zeros(),
                    pitch: Pitch::Infinite,
                })
            }
            pitch @ Pitch::Finite(_) => {
                let direction = f / f.norm();
                let point = f.cross(&m) / f.norm_squared();
                Ok(ScrewAxis {
                    direction,
                    point,
                    moment: point.cross(&direction),
                    pitch,
                })
            }
        }
    }

    /// The same wrench in another frame: `F_a = Ad_{T_ab⁻¹}ᵀ F_b` for `self = F_b`, `t_ab = T_ab`
    /// (so that the power `Fᵀ V` does not depend on the frame).
    pub fn transformed(&self, t_ab: &Matrix4<f64>) -> Self {
        Self(se3::adjoint(&se3::inverse(t_ab)).transpose() * self.0)
    }

    /// The power `Fᵀ V = m·ω + f·v` delivered to a body moving with twist `v` ([`reciprocal_product`]).
    pub fn power(&self, twist: &Twist) -> f64 {
        reciprocal_product(twist, self)
    }
}

/// The reciprocal product (power) of a twist and a wrench, `Fᵀ V = m·ω + f·v`. Zero means the two
/// screws are reciprocal: the wrench does no work on that motion.
pub fn reciprocal_product(twist: &Twist, wrench: &Wrench) -> f64 {
    wrench.0.dot(&twist.0)
}

#[cfg(test)]
#[allow(clippy::float_cmp, reason = "tests compare exact values on purpose")]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn axis_of_a_screw_built_from_its_axis() {
        let q = Vector3::new(1.0, 2.0, 0.0);
        let s = Twist::from_axis(&q, &Vector3::new(0.0, 0.0, 2.0), 0.5).unwrap();
        let a = s.axis().unwrap();
        assert_eq!(a.pitch, Pitch::Finite(0.5));
        assert!(
            (a.point - q).norm() < 1e-15,
            "closest point to the origin: {}",
            a.point
        );
        assert!((a.direction - Vector3::z()).norm() < 1e-15);
    }

    #[test]
    fn pure_translation_has_infinite_pitch() {
        let s = Twist::pure_translation(&Vector3::new(0.0, 3.0, 4.0)).unwrap();
        assert_eq!(s.pitch(), Pitch::Infinite);
        assert_eq!(s.magnitude(), 1.0);
        assert!((s.exp(2.0)[(2, 3)] - 1.6).abs() < 1e-15);
        assert!(s.pitch().value().is_infinite());
    }

    #[test]
    fn bad_inputs_are_errors() {
        assert_eq!(
            Twist::from_axis(&Vector3::zeros(), &Vector3::zeros(), 0.0),
            Err(ScrewError::ZeroDirection)
        );
        assert_eq!(
            Twist::from_axis(&Vector3::zeros(), &Vector3::z(), f64::NAN),
            Err(ScrewError::NonFinite)
        );
        assert_eq!(
            Twist(Vector6::zeros()).normalize(),
            Err(ScrewError::ZeroScrew)
        );
        assert_eq!(Wrench(Vector6::zeros()).axis(), Err(ScrewError::ZeroScrew));
    }

    #[test]
    fn wrench_pitch_and_line_of_action() {
        // A force (0, 0, 1) along the line x = 1, y = 0 has moment q × f = (0, −1, 0); add a couple
        // of 0.3 along the force.
        let w = Wrench::new(Vector3::new(0.0, -1.0, 0.3), Vector3::z());
        assert_eq!(w.pitch(), Pitch::Finite(0.3));
        let a = w.axis().unwrap();
        assert!((a.point - Vector3::x()).norm() < 1e-15, "{}", a.point);
    }
}
