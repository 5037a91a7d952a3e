//! Parametrisations of rotations: elementary rotations, axis–angle, Euler angles in all twelve
//! orders with their singularities (gimbal lock), unit quaternions, and composition of steps about
//! fixed or current axes.
//!
//! ## Conventions
//! - Angles in radians; decomposed angles are wrapped to (−π, π] with [`wrap_to_pi`].
//! - Euler angles are **intrinsic**: [`EulerOrder::Zyx`] means `R = Rz(a₀) · Ry(a₁) · Rx(a₂)` —
//!   turn about z, then about the *new* y, then about the newest x; `a₀` is the first angle. (Read
//!   right to left, the same product is the extrinsic x-then-y-then-z sequence about fixed axes.)
//! - Quaternions are `q = (w, x, y, z)`, scalar first, `q = (cos(θ/2), sin(θ/2) ω)`.
//!
//! ## Euler decomposition
//! With the order `(i, j, k)` (first, middle, last axis), the column `R e_k` has the component
//! `e_iᵀ R e_k` = `cos a₁` (proper orders, `k = i`) or `ε_{ijk} sin a₁` (Tait–Bryan), and the other two
//! components of that column have length `|sin a₁|` (proper) or `|cos a₁|` (Tait–Bryan). So `a₁` is
//! read with `atan2` from the column; `a₀` is the angle about `e_i` that takes `R_j(a₁) e_k` to `R e_k`;
//! and `a₂` is read from the remaining rotation `(R_i(a₀) R_j(a₁))ᵀ R` about `e_k`. This uses every
//! entry consistently, so each solution maps back to `R` to rounding even close to a singularity.
//! The second solution is `(a₀ + π, −a₁, a₂ + π)` (proper) or `(a₀ + π, π − a₁, a₂ + π)` (Tait–Bryan).
//!
//! **Singularities.** When `a₁` is within [`EULER_SINGULARITY_TOLERANCE`] of `0` or `π` (proper) or
//! `±π/2` (Tait–Bryan), the first and last axes line up, `R = R_i(a₀ ± a₂) R_j(a₁)`, and only the sum
//! or the difference of `a₀` and `a₂` is determined ([`GimbalLock`]). The decomposition then snaps `a₁`
//! to the singular value and returns one representative with `a₂ = 0`.

use std::f64::consts::{FRAC_PI_2, PI};

use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};

use crate::angles::wrap_to_pi;
use crate::so3::{self, AxisError, NotRotation};

/// A coordinate axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Axis {
    /// The x axis, `e₁`.
    X,
    /// The y axis, `e₂`.
    Y,
    /// The z axis, `e₃`.
    Z,
}

impl Axis {
    /// 0, 1, 2 for x, y, z.
    pub fn index(self) -> usize {
        match self {
            Self::X => 0,
            Self::Y => 1,
            Self::Z => 2,
        }
    }

    /// The unit vector `e_i`.
    pub fn unit(self) -> Vector3<f64> {
        let mut e = Vector3::zeros();
        e[self.index()] = 1.0;
        e
    }

    /// `"x"`, `"y"` or `"z"`.
    pub fn name(self) -> &'static str {
        match self {
            Self::X => "x",
            Self::Y => "y",
            Self::Z => "z",
        }
    }
}

/// The elementary rotation by `angle` about a coordinate axis:
/// `Rx(θ) = [[1, 0, 0], [0, c, −s], [0, s, c]]`, `Ry(θ) = [[c, 0, s], [0, 1, 0], [−s, 0, c]]`,
/// `Rz(θ) = [[c, −s, 0], [s, c, 0], [0, 0, 1]]` (`c = cos θ`, `s = sin θ`).
pub fn elementary(axis: Axis, angle: f64) -> Matrix3<f64> {
    let m = axis.index();
    let (p, q) = ((m + 1) % 3, (m + 2) % 3);
    let (s, c) = angle.sin_cos();
    let mut r = Matrix3::identity();
    r[(p, p)] = c;
    r[(q, q)] = c;
    r[(q, p)] = s;
    r[(p, q)] = -s;
    r
}

/// `Rx(θ)`; see [`elementary`].
pub fn rx(angle: f64) -> Matrix3<f64> {
    elementary(Axis::X, angle)
}

/// `Ry(θ)`; see [`elementary`].
pub fn ry(angle: f64) -> Matrix3<f64> {
    elementary(Axis::Y, angle)
}

/// `Rz(θ)`; see [`elementary`].
pub fn rz(angle: f64) -> Matrix3<f64> {
    elementary(Axis::Z, angle)
}

/// The angle of a rotation about the coordinate axis `axis` (assumed to be one):
/// `atan2(r_qp − r_pq, r_pp + r_qq)` with `(axis, p, q)` cyclic.
fn angle_about(axis: Axis, r: &Matrix3<f64>) -> f64 {
    let m = axis.index();
    let (p, q) = ((m + 1) % 3, (m + 2) % 3);
    (r[(q, p)] - r[(p, q)]).atan2(r[(p, p)] + r[(q, q)])
}

/// Why a rotation parametrisation could not be computed.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum RotationError {
    /// The matrix is not a rotation.
    #[error("{0}")]
    NotRotation(#[from] NotRotation),
    /// The axis is zero or not finite.
    #[error("{0}")]
    Axis(#[from] AxisError),
    /// An angle is `NaN` or infinite.
    #[error("an angle is not a finite number")]
    NonFiniteAngle,
}

/// A rotation as a unit axis and an angle (radians): `R = e^{[ω]θ}`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisAngle {
    /// The unit axis `ω`.
    pub axis: Vector3<f64>,
    /// The angle `θ`.
    pub angle: f64,
}

impl AxisAngle {
    /// Normalises `axis`.
    ///
    /// # Errors
    /// [`RotationError::Axis`] for a zero or non-finite axis, [`RotationError::NonFiniteAngle`].
    pub fn new(axis: &Vector3<f64>, angle: f64) -> Result<Self, RotationError> {
        if !angle.is_finite() {
            return Err(RotationError::NonFiniteAngle);
        }
        Ok(Self {
            axis: so3::unit_axis(axis)?,
            angle,
        })
    }

    /// The axis and angle of a rotation matrix from [`so3::log`]: `θ ∈ [0, π]`. The identity has no
    /// axis; it is reported as `θ = 0` about `ẑ` by convention.
    ///
    /// # Errors
    /// [`RotationError::NotRotation`] when [`so3::check_rotation`] rejects `r`.
    pub fn from_matrix(r: &Matrix3<f64>) -> Result<Self, RotationError> {
        so3::check_rotation(r)?;
        let d = so3::log_details(r);
        Ok(Self {
            axis: d.axis.unwrap_or_else(Vector3::z),
            angle: d.theta,
        })
    }

    /// `e^{[ω]θ}` ([`so3::exp`]).
    pub fn to_matrix(&self) -> Matrix3<f64> {
        so3::exp(&(self.axis * self.angle))
    }

    /// The exponential coordinates `ωθ`.
    pub fn rotation_vector(&self) -> Vector3<f64> {
        self.axis * self.angle
    }
}

/// The twelve orders of intrinsic Euler angles: six proper (first axis = last axis) and six
/// Tait–Bryan (three different axes).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum EulerOrder {
    /// `Rz Ry Rz` (the notes' and MLS's ZYZ).
    Zyz,
    /// `Rz Rx Rz`.
    Zxz,
    /// `Ry Rx Ry`.
    Yxy,
    /// `Ry Rz Ry`.
    Yzy,
    /// `Rx Ry Rx`.
    Xyx,
    /// `Rx Rz Rx`.
    Xzx,
    /// `Rz Ry Rx`: yaw, pitch, roll (Fick angles).
    Zyx,
    /// `Rz Rx Ry`.
    Zxy,
    /// `Ry Rx Rz`.
    Yxz,
    /// `Ry Rz Rx` (Helmholtz angles).
    Yzx,
    /// `Rx Ry Rz`.
    Xyz,
    /// `Rx Rz Ry`.
    Xzy,
}

impl EulerOrder {
    /// All twelve orders, proper ones first.
    pub const ALL: [Self; 12] = [
        Self::Zyz,
        Self::Zxz,
        Self::Yxy,
        Self::Yzy,
        Self::Xyx,
        Self::Xzx,
        Self::Zyx,
        Self::Zxy,
        Self::Yxz,
        Self::Yzx,
        Self::Xyz,
        Self::Xzy,
    ];

    /// `"ZYZ"`, `"ZYX"`, …
    pub fn name(self) -> &'static str {
        match self {
            Self::Zyz => "ZYZ",
            Self::Zxz => "ZXZ",
            Self::Yxy => "YXY",
            Self::Yzy => "YZY",
            Self::Xyx => "XYX",
            Self::Xzx => "XZX",
            Self::Zyx => "ZYX",
            Self::Zxy => "ZXY",
            Self::Yxz => "YXZ",
            Self::Yzx => "YZX",
            Self::Xyz => "XYZ",
            Self::Xzy => "XZY",
        }
    }

    /// The three axes `(i, j, k)`: `R = R_i(a₀) R_j(a₁) R_k(a₂)`.
    pub fn axes(self) -> [Axis; 3] {
        use Axis::{X, Y, Z};
        match self {
            Self::Zyz => [Z, Y, Z],
            Self::Zxz => [Z, X, Z],
            Self::Yxy => [Y, X, Y],
            Self::Yzy => [Y, Z, Y],
            Self::Xyx => [X, Y, X],
            Self::Xzx => [X, Z, X],
            Self::Zyx => [Z, Y, X],
            Self::Zxy => [Z, X, Y],
            Self::Yxz => [Y, X, Z],
            Self::Yzx => [Y, Z, X],
            Self::Xyz => [X, Y, Z],
            Self::Xzy => [X, Z, Y],
        }
    }

    /// `true` for the proper Euler orders (first axis = last axis).
    pub fn is_proper(self) -> bool {
        let [i, _, k] = self.axes();
        i == k
    }

    /// The values of the middle angle at which the order is singular: `{0, π}` (proper) or
    /// `{π/2, −π/2}` (Tait–Bryan).
    pub fn singular_middle_angles(self) -> [f64; 2] {
        if self.is_proper() {
            [0.0, PI]
        } else {
            [FRAC_PI_2, -FRAC_PI_2]
        }
    }

    /// Looks an order up by its [`name`](Self::name), ignoring case.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL
            .into_iter()
            .find(|o| o.name().eq_ignore_ascii_case(name))
    }
}

/// `R = R_i(a₀) · R_j(a₁) · R_k(a₂)` for the order's axes `(i, j, k)` (intrinsic angles).
///
/// ```
/// use rbot_core::rotation::{euler_to_matrix, rx, ry, rz, EulerOrder};
/// let r = euler_to_matrix(EulerOrder::Zyx, [0.1, 0.2, 0.3]);
/// assert!((r - rz(0.1) * ry(0.2) * rx(0.3)).norm() < 1e-15);
/// ```
pub fn euler_to_matrix(order: EulerOrder, angles: [f64; 3]) -> Matrix3<f64> {
    let [i, j, k] = order.axes();
    elementary(i, angles[0]) * elementary(j, angles[1]) * elementary(k, angles[2])
}

/// Half-width (radians) of the band around a singular middle angle inside which
/// [`matrix_to_euler`] reports a [`GimbalLock`]: `1e-9`. A middle angle this close to singular
/// determines the first and last angles only to about `1e-7` rad individually anyway.
pub const EULER_SINGULARITY_TOLERANCE: f64 = 1e-9;

/// Which combination of the first and last angles is determined at a gimbal lock.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LockedCombination {
    /// `a₀ + a₂` (e.g. ZYZ at `β = 0`).
    Sum,
    /// `a₀ − a₂` (e.g. ZYZ at `β = π`).
    Difference,
}

/// A singular Euler decomposition: the one-parameter family of solutions.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GimbalLock {
    /// The middle angle, snapped exactly to its singular value (`0`, `π`, `π/2` or `−π/2`).
    pub middle: f64,
    /// Which combination of `a₀` and `a₂` is determined.
    pub combination: LockedCombination,
    /// Its value, wrapped to (−π, π]: every `(a₀, middle, a₂)` with `a₀ ± a₂ = value` gives the matrix.
    pub value: f64,
}

impl GimbalLock {
    /// The member of the family with the given last angle `a₂`: `a₀ = value ∓ a₂`.
    pub fn solution_with_last(&self, last: f64) -> [f64; 3] {
        let first = match self.combination {
            LockedCombination::Sum => self.value - last,
            LockedCombination::Difference => self.value + last,
        };
        [wrap_to_pi(first), self.middle, wrap_to_pi(last)]
    }
}

/// What the input of [`matrix_to_euler`] was.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum EulerInput {
    /// A rotation ([`so3::check_rotation`] accepted it).
    Rotation,
    /// Not a rotation: the decomposition is that of its projection [`so3::project`]; `reason` says
    /// why the input was rejected.
    Projected {
        /// Why the input is not a rotation.
        reason: NotRotation,
    },
    /// A non-finite entry: there is no decomposition (no solutions).
    Invalid,
}

/// The Euler angles of a rotation in one order: two solutions in the regular case, one
/// representative and the family at a gimbal lock, none for invalid input.
#[derive(Clone, Debug, PartialEq)]
pub struct EulerDecomposition {
    order: EulerOrder,
    solutions: Vec<[f64; 3]>,
    lock: Option<GimbalLock>,
    input: EulerInput,
    distance_to_singularity: f64,
}

impl EulerDecomposition {
    /// The order decomposed into.
    pub fn order(&self) -> EulerOrder {
        self.order
    }

    /// The solutions `[a₀, a₁, a₂]` (radians, in (−π, π]): two in the regular case (the one with
    /// `sin a₁ > 0` — proper — or `cos a₁ > 0` — Tait–Bryan — first), one representative with `a₂ = 0`
    /// at a singularity, none for non-finite input.
    pub fn solutions(&self) -> Vec<[f64; 3]> {
        self.solutions.clone()
    }

    /// The first solution, if any.
    pub fn first(&self) -> Option<[f64; 3]> {
        self.solutions.first().copied()
    }

    /// `true` at a gimbal lock.
    pub fn is_singular(&self) -> bool {
        self.lock.is_some()
    }

    /// The family of solutions at a gimbal lock.
    pub fn gimbal_lock(&self) -> Option<&GimbalLock> {
        self.lock.as_ref()
    }

    /// Whether the input was a rotation, was projected, or was invalid.
    pub fn input(&self) -> EulerInput {
        self.input
    }

    /// `true` unless the input had a non-finite entry.
    pub fn is_valid(&self) -> bool {
        !matches!(self.input, EulerInput::Invalid)
    }

    /// The angle (radians) between the middle angle and the nearest singular value
    /// ([`distance_to_singularity`]); `NaN` for invalid input.
    pub fn distance_to_singularity(&self) -> f64 {
        self.distance_to_singularity
    }
}

/// The data of the middle angle: `(c_i, perp)` where `c_i = e_iᵀ R e_k`
/// and `perp` is the length of the other two components of `R e_k`.
fn middle_parts(order: EulerOrder, r: &Matrix3<f64>) -> (f64, f64) {
    let [i, _, k] = order.axes();
    let col = r.column(k.index());
    let (a, b) = ((i.index() + 1) % 3, (i.index() + 2) % 3);
    (col[i.index()], col[a].hypot(col[b]))
}

/// The angle (radians) from the middle angle of `r`'s decomposition in `order` to the nearest
/// gimbal lock: `min(|a₁|, |π − a₁|)` for proper orders, `|π/2 − |a₁||` for Tait–Bryan, computed as
/// `atan2(perp, |c|)` from the column `R e_k` (see the module docs). `NaN` for a non-finite entry.
pub fn distance_to_singularity(order: EulerOrder, r: &Matrix3<f64>) -> f64 {
    if !r.iter().all(|x| x.is_finite()) {
        return f64::NAN;
    }
    let (c_i, perp) = middle_parts(order, r);
    perp.atan2(c_i.abs())
}

/// `ε_{ijk}` for three different axes: `+1` for a cyclic order (xyz, yzx, zxy), `−1` otherwise.
fn parity(order: EulerOrder) -> f64 {
    let [i, j, _] = order.axes();
    if (i.index() + 1) % 3 == j.index() {
        1.0
    } else {
        -1.0
    }
}

/// The full solution with a given middle angle: `a₀` turns `R_j(a₁) e_k` onto `R e_k` about `e_i`,
/// `a₂` is the remaining rotation about `e_k`.
fn solve_with_middle(order: EulerOrder, r: &Matrix3<f64>, middle: f64) -> [f64; 3] {
    let [i, j, k] = order.axes();
    let u = elementary(j, middle) * k.unit();
    let w = r.column(k.index()).into_owned();
    // The components perpendicular to e_i, directly (u·w − uᵢwᵢ would cancel catastrophically near
    // a singularity, where both perpendicular parts are tiny).
    let (a, b) = ((i.index() + 1) % 3, (i.index() + 2) % 3);
    let first = (u[a] * w[b] - u[b] * w[a]).atan2(u[a] * w[a] + u[b] * w[b]);
    let rest = (elementary(i, first) * elementary(j, middle)).transpose() * r;
    let last = angle_about(k, &rest);
    [wrap_to_pi(first), wrap_to_pi(middle), wrap_to_pi(last)]
}

fn decompose_rotation(
    order: EulerOrder,
    r: &Matrix3<f64>,
    input: EulerInput,
) -> EulerDecomposition {
    let (c_i, perp) = middle_parts(order, r);
    let distance = perp.atan2(c_i.abs());
    let [i, j, k] = order.axes();
    let proper = order.is_proper();
    if distance < EULER_SINGULARITY_TOLERANCE {
        let middle = if proper {
            if c_i >= 0.0 { 0.0 } else { PI }
        } else {
            FRAC_PI_2.copysign(parity(order) * c_i)
        };
        // R = R_i(a₀) R_j(a₁) R_k(a₂) = R_i(a₀ ± a₂) R_j(a₁) with ± = e_i · R_j(a₁) e_k.
        let sign = i.unit().dot(&(elementary(j, middle) * k.unit()));
        let value = wrap_to_pi(angle_about(i, &(r * elementary(j, middle).transpose())));
        let lock = GimbalLock {
            middle,
            combination: if sign > 0.0 {
                LockedCombination::Sum
            } else {
                LockedCombination::Difference
            },
            value,
        };
        return EulerDecomposition {
            order,
            solutions: vec![[value, middle, 0.0]],
            lock: Some(lock),
            input,
            distance_to_singularity: distance,
        };
    }
    let middle = if proper {
        perp.atan2(c_i)
    } else {
        (parity(order) * c_i).atan2(perp)
    };
    let other = if proper { -middle } else { PI - middle };
    EulerDecomposition {
        order,
        solutions: vec![
            solve_with_middle(order, r, middle),
            solve_with_middle(order, r, other),
        ],
        lock: None,
        input,
        distance_to_singularity: distance,
    }
}

/// The Euler angles of `r` in `order` (see the module docs for the method and [`GimbalLock`] for
/// singularities).
///
/// Never fails: a matrix that is not a rotation ([`so3::check_rotation`]) is first projected onto
/// SO(3) with [`so3::project`] and the result records why ([`EulerInput::Projected`]); a non-finite
/// entry gives no solutions ([`EulerInput::Invalid`]). Use [`try_matrix_to_euler`] to reject
/// non-rotations instead.
///
/// ```
/// use rbot_core::rotation::{euler_to_matrix, matrix_to_euler, EulerOrder, LockedCombination};
/// let r = euler_to_matrix(EulerOrder::Zyz, [0.3, 0.0, 0.5]);
/// let d = matrix_to_euler(EulerOrder::Zyz, &r);
/// let lock = d.gimbal_lock().unwrap();
/// assert_eq!(lock.combination, LockedCombination::Sum);
/// assert!((lock.value - 0.8).abs() < 1e-15);
/// assert_eq!(d.solutions().len(), 1);
/// ```
pub fn matrix_to_euler(order: EulerOrder, r: &Matrix3<f64>) -> EulerDecomposition {
    match so3::check_rotation(r) {
        Ok(()) => decompose_rotation(order, r, EulerInput::Rotation),
        Err(NotRotation::NonFinite { .. }) => EulerDecomposition {
            order,
            solutions: Vec::new(),
            lock: None,
            input: EulerInput::Invalid,
            distance_to_singularity: f64::NAN,
        },
        Err(reason) => {
            decompose_rotation(order, &so3::project(r), EulerInput::Projected { reason })
        }
    }
}

/// [`matrix_to_euler`] for a rotation only.
///
/// # Errors
/// [`RotationError::NotRotation`] when [`so3::check_rotation`] rejects `r`.
pub fn try_matrix_to_euler(
    order: EulerOrder,
    r: &Matrix3<f64>,
) -> Result<EulerDecomposition, RotationError> {
    so3::check_rotation(r)?;
    Ok(decompose_rotation(order, r, EulerInput::Rotation))
}

/// The unit quaternion of a rotation matrix (nalgebra's robust conversion, Shepperd's method).
/// `r` is assumed to be a rotation (project it first otherwise).
pub fn quaternion_from_matrix(r: &Matrix3<f64>) -> UnitQuaternion<f64> {
    UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(*r))
}

/// The rotation matrix of a unit quaternion:
/// `R = I + 2w [u] + 2 [u]²` for `q = (w, u)`.
pub fn quaternion_to_matrix(q: &UnitQuaternion<f64>) -> Matrix3<f64> {
    q.to_rotation_matrix().into_inner()
}

/// `(w, x, y, z)`, scalar first.
pub fn quaternion_wxyz(q: &UnitQuaternion<f64>) -> [f64; 4] {
    [q.w, q.i, q.j, q.k]
}

/// Both unit quaternions of a rotation, `q` and `−q` (they give the same matrix: the double cover),
/// each as `(w, x, y, z)`, scalar first; the one with `w ≥ 0` first (at `w = 0`, the one whose first
/// non-zero vector component is positive).
pub fn quaternion_pair(r: &Matrix3<f64>) -> [[f64; 4]; 2] {
    let q = quaternion_wxyz(&quaternion_from_matrix(r));
    let neg = q.map(|x| -x);
    let positive_first = q.iter().find(|x| **x != 0.0).is_none_or(|x| *x > 0.0);
    if positive_first { [q, neg] } else { [neg, q] }
}

/// `q = (cos(θ/2), sin(θ/2) ω)` for the unit `ω = axis/‖axis‖`.
///
/// # Errors
/// [`RotationError::Axis`] or [`RotationError::NonFiniteAngle`].
pub fn quaternion_from_axis_angle(
    axis: &Vector3<f64>,
    angle: f64,
) -> Result<UnitQuaternion<f64>, RotationError> {
    let aa = AxisAngle::new(axis, angle)?;
    let (s, c) = (0.5 * aa.angle).sin_cos();
    Ok(UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(
        c,
        s * aa.axis.x,
        s * aa.axis.y,
        s * aa.axis.z,
    )))
}

/// About which axes a step of a composition turns.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Frame {
    /// About the fixed (space) axes: the step **pre**-multiplies, `R_new = R_step · R`.
    Fixed,
    /// About the current (body) axes: the step **post**-multiplies, `R_new = R · R_step`.
    Current,
}

/// One step of a composition: turn by `angle` about `axis` of the fixed or the current frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ElementaryRotation {
    /// The coordinate axis.
    pub axis: Axis,
    /// The angle, radians.
    pub angle: f64,
    /// Fixed or current axes.
    pub frame: Frame,
}

impl ElementaryRotation {
    /// The step's matrix `R_axis(angle)` ([`elementary`]).
    pub fn matrix(&self) -> Matrix3<f64> {
        elementary(self.axis, self.angle)
    }

    /// Applies the step to `r` ([`Frame`] says from which side).
    pub fn apply(&self, r: &Matrix3<f64>) -> Matrix3<f64> {
        match self.frame {
            Frame::Fixed => self.matrix() * r,
            Frame::Current => r * self.matrix(),
        }
    }
}

/// Every intermediate product of a sequence of steps starting from `I`: `steps.len() + 1` matrices,
/// the first `I`, the last the composition ([`compose`]).
pub fn compose_steps(steps: &[ElementaryRotation]) -> Vec<Matrix3<f64>> {
    let mut out = Vec::with_capacity(steps.len() + 1);
    let mut r = Matrix3::identity();
    out.push(r);
    for s in steps {
        r = s.apply(&r);
        out.push(r);
    }
    out
}

/// The composition of the steps in the order given, each pre- or post-multiplied according to its
/// [`Frame`]. Three `Current` steps z, y, x give `Rz Ry Rx` (intrinsic ZYX); three `Fixed` steps
/// x, y, z give the same matrix.
///
/// ```
/// use rbot_core::rotation::{compose, euler_to_matrix, Axis, ElementaryRotation, EulerOrder, Frame};
/// let step = |axis, angle, frame| ElementaryRotation { axis, angle, frame };
/// let current = compose(&[step(Axis::Z, 0.1, Frame::Current), step(Axis::Y, 0.2, Frame::Current), step(Axis::X, 0.3, Frame::Current)]);
/// let fixed = compose(&[step(Axis::X, 0.3, Frame::Fixed), step(Axis::Y, 0.2, Frame::Fixed), step(Axis::Z, 0.1, Frame::Fixed)]);
/// let zyx = euler_to_matrix(EulerOrder::Zyx, [0.1, 0.2, 0.3]);
/// assert!((current - zyx).norm() < 1e-15 && (fixed - zyx).norm() < 1e-15);
/// ```
pub fn compose(steps: &[ElementaryRotation]) -> Matrix3<f64> {
    steps.iter().fold(Matrix3::identity(), |r, s| s.apply(&r))
}

#[cfg(test)]
#[allow(clippy::float_cmp, reason = "tests compare exact values on purpose")]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn every_order_round_trips_a_generic_rotation() {
        for order in EulerOrder::ALL {
            let r = euler_to_matrix(order, [0.4, 0.7, -1.1]);
            let d = matrix_to_euler(order, &r);
            assert!(!d.is_singular(), "{order:?}");
            assert_eq!(d.solutions().len(), 2);
            for s in d.solutions() {
                let back = euler_to_matrix(order, s);
                assert!((back - r).norm() < 1e-14, "{order:?} {s:?}");
            }
            let first = d.first().unwrap();
            assert!(
                (first[0] - 0.4).abs() < 1e-14 && (first[2] + 1.1).abs() < 1e-14,
                "{order:?} {first:?}"
            );
            assert_eq!(
                EulerOrder::from_name(&order.name().to_lowercase()),
                Some(order)
            );
        }
    }

    #[test]
    fn every_order_reports_its_gimbal_lock() {
        for order in EulerOrder::ALL {
            for middle in order.singular_middle_angles() {
                let r = euler_to_matrix(order, [0.4, middle, -1.1]);
                let d = matrix_to_euler(order, &r);
                let lock = *d
                    .gimbal_lock()
                    .unwrap_or_else(|| panic!("{order:?} at {middle}"));
                assert_eq!(lock.middle, wrap_to_pi(middle), "{order:?}");
                let expected = match lock.combination {
                    LockedCombination::Sum => 0.4 - 1.1,
                    LockedCombination::Difference => 0.4 + 1.1,
                };
                assert!((lock.value - expected).abs() < 1e-14, "{order:?} {lock:?}");
                for last in [0.0, 0.9, -2.0] {
                    let s = lock.solution_with_last(last);
                    assert!(
                        (euler_to_matrix(order, s) - r).norm() < 1e-14,
                        "{order:?} {s:?}"
                    );
                }
                assert!(d.distance_to_singularity() < 1e-15);
            }
        }
    }

    #[test]
    fn zyz_combinations_are_sum_at_zero_and_difference_at_pi() {
        let at = |beta| {
            matrix_to_euler(
                EulerOrder::Zyz,
                &euler_to_matrix(EulerOrder::Zyz, [0.2, beta, 0.3]),
            )
            .gimbal_lock()
            .map(|l| l.combination)
        };
        assert_eq!(at(0.0), Some(LockedCombination::Sum));
        assert_eq!(at(PI), Some(LockedCombination::Difference));
    }

    #[test]
    fn non_rotations_are_projected_or_invalid() {
        let flat = Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, 0.0));
        let d = matrix_to_euler(EulerOrder::Zyx, &flat);
        assert!(matches!(
            d.input(),
            EulerInput::Projected {
                reason: NotRotation::Singular { .. }
            }
        ));
        assert!(!d.solutions().is_empty());
        assert!(try_matrix_to_euler(EulerOrder::Zyx, &flat).is_err());
        let d = matrix_to_euler(EulerOrder::Zyx, &Matrix3::repeat(f64::NAN));
        assert!(!d.is_valid() && d.solutions().is_empty());
    }

    #[test]
    fn quaternion_pair_is_plus_minus() {
        let r = rz(PI);
        let [q, neg] = quaternion_pair(&r);
        assert!((q[3] - 1.0).abs() < 1e-15 && q[0].abs() < 1e-15, "{q:?}");
        assert_eq!(neg, q.map(|x| -x));
        assert!(quaternion_from_axis_angle(&Vector3::zeros(), 1.0).is_err());
    }
}
