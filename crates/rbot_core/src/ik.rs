//! Inverse kinematics: find joint values `θ` with `T(θ) = T_d` for a desired tool pose `T_d`.
//!
//! Three families of solvers, from the most special to the most general:
//!
//! - **The 2R planar arm in closed form** ([`planar_2r`]): the law of cosines gives the elbow,
//!   `θ₂ = ±acos((r² − l₁² − l₂²)/(2 l₁ l₂))`, then `θ₁ = atan2(y, x) − atan2(l₂ sin θ₂, l₁ + l₂ cos θ₂)`.
//!   The course notes' geometric form with the angles `α` and `β` of the triangle is
//!   [`planar_2r_beta`]; the notes print `β` with the wrong denominator, see erratum (4.7.4) in
//!   [`crate::errata`].
//! - **The Paden–Kahan subproblems** ([`subproblem1`], [`subproblem2`], [`subproblem3`]): rotations of a
//!   point about one or two axes, solved geometrically. Each returns its solutions together with the
//!   construction (projections, circles, intersection points) so that a lesson can draw it.
//!   [`elbow`] chains them into the closed-form solution of the elbow manipulator (up to eight
//!   solutions), recording which subproblem fixed which joints.
//! - **Numerical solvers** for any chain: Newton–Raphson in the form of Modern Robotics §6.2
//!   ([`newton_raphson`]: `θ ← θ + J⁺ V` with the error twist `V` in the body or the space frame) and
//!   damped least squares with joint limits ([`damped_least_squares`]:
//!   `Δθ = Jᵀ(J Jᵀ + λ² I)⁻¹ V`). Both return every iterate ([`IkIterate`]) so that a lesson can step
//!   through the iteration. [`solve_with_restarts`] retries from seeded random configurations.
//!   [`pseudo_inverse`] is the SVD pseudo-inverse they use; it never produces `NaN` on a
//!   rank-deficient matrix.
//!
//! Nothing here panics or loops without bound: bad input is an [`IkError`], a target with no
//! solution is an explicit value ([`Planar2rIk::Unreachable`], [`Solutions::NoSolution`], an
//! [`ElbowIk`] with no solutions and its [`ElbowFailure`]s, a run with `converged = false`), and every
//! iteration count is capped ([`MAX_IK_ITERATIONS`], [`MAX_RESTARTS`]).
//!
//! Angles are radians; closed-form solutions are wrapped to `(−π, π]`. Joint numbers in messages and
//! in [`ElbowStep::joints`] are 1-based, as in the notes.

use nalgebra::{DMatrix, DVector, Matrix4, Matrix6, Matrix6xX, SVD, Vector3, Vector6};

use crate::angles::wrap_to_pi;
use crate::kinematics::{ChainExps, Pose, poe_space};
use crate::manipulability::MAX_JACOBIAN_DIM;
use crate::planning::SplitMix64;
use crate::robot::{AXIS_TOL, JointKind, Robot, RobotError};
use crate::{NEAR_ZERO, se3};

/// Relative tolerance of the 2R workspace boundary: a target with `|r − (l₁ + l₂)|` or
/// `|r − |l₁ − l₂||` at most `REACH_TOL · (l₁ + l₂)` is on the boundary (one solution).
pub const REACH_TOL: f64 = 1e-9;

/// Tolerance of the subproblems on lengths, relative to the scale `s = max(1, ‖u‖, ‖v‖)` of the
/// input (`u = p − r`, `v = q − r`): heights along an axis or radii that differ by at most
/// `GEOMETRY_TOL · s` count as equal, and a point within `GEOMETRY_TOL · s` of an axis is on it.
pub const GEOMETRY_TOL: f64 = 1e-9;

/// Dimensionless tolerance for tangency: in subproblem 2, `γ² ‖ω₁ × ω₂‖²` within `TANGENT_TOL · s²`
/// of zero; in subproblem 3, `cos φ` within `TANGENT_TOL` of `±1`. Such cases have one solution
/// (the two coincide); slightly beyond, the value is clamped rather than reported unreachable.
pub const TANGENT_TOL: f64 = 1e-10;

/// How far a target may be from SE(3) ([`se3::distance`]) and still be accepted; it is then projected
/// onto SE(3) ([`se3::project`]) before solving, so that targets typed with rounded entries such as
/// `0.866` work.
pub const TARGET_TOL: f64 = 1e-3;

/// The most iterations a numerical solver may be asked for.
pub const MAX_IK_ITERATIONS: usize = 10_000;

/// The most random restarts [`solve_with_restarts`] may be asked for.
pub const MAX_RESTARTS: usize = 10_000;

/// Iteration cap of each SVD (so that no input can make it loop for ever).
const SVD_MAX_ITERATIONS: usize = 1000;

/// Why an inverse-kinematics problem could not be posed (as opposed to having no solution, which is
/// a value).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum IkError {
    /// An input contains `NaN` or an infinity.
    #[error("{what} contains a number that is not finite")]
    NonFinite {
        /// Which input, in words.
        what: &'static str,
    },
    /// An axis direction of (nearly) zero length.
    #[error("{what} has no direction: its length is {length}")]
    ZeroAxis {
        /// Which axis, in words.
        what: &'static str,
        /// Its length.
        length: f64,
    },
    /// Subproblem 2 was given parallel axes (they do not meet at a single point).
    #[error(
        "the two axes of subproblem 2 are parallel (‖ω₁ × ω₂‖ = {cross}); it needs axes that meet at one point"
    )]
    ParallelAxes {
        /// `‖ω₁ × ω₂‖` of the unit axes.
        cross: f64,
    },
    /// Subproblem 3 was given a distance that is negative or not finite.
    #[error("the distance δ = {0} must be a finite number ≥ 0")]
    BadDistance(f64),
    /// The target (or a home pose) is too far from SE(3).
    #[error("{what} is not a rigid transform: {why}")]
    NotTransform {
        /// "the target" or "the home pose M".
        what: &'static str,
        /// Why, in words.
        why: String,
    },
    /// The robot is not an elbow manipulator; says which property fails.
    #[error("not an elbow manipulator: {0}")]
    NotElbow(String),
    /// A bad configuration or robot (wrong length, non-finite joint value).
    #[error(transparent)]
    Robot(#[from] RobotError),
    /// Mismatched sizes (a screw list and a joint vector of different lengths, a matrix too large).
    #[error("{0}")]
    Dimension(String),
    /// A solver option outside its range.
    #[error("{0}")]
    BadOption(String),
    /// The SVD did not converge within its iteration cap.
    #[error("the singular value decomposition did not converge")]
    SvdFailed,
}

fn check_finite<'a>(
    what: &'static str,
    mut values: impl Iterator<Item = &'a f64>,
) -> Result<(), IkError> {
    if values.all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(IkError::NonFinite { what })
    }
}

fn unit_axis(omega: &Vector3<f64>, what: &'static str) -> Result<Vector3<f64>, IkError> {
    check_finite(what, omega.iter())?;
    let length = omega.norm();
    if length <= NEAR_ZERO {
        return Err(IkError::ZeroAxis { what, length });
    }
    // Divide by the largest component first, so that a huge axis vector does not overflow.
    let w = omega / omega.amax();
    Ok(w / w.norm())
}

/// A target accepted by the solvers: finite, within [`TARGET_TOL`] of SE(3), projected onto it.
fn checked_transform(t: &Matrix4<f64>, what: &'static str) -> Result<Matrix4<f64>, IkError> {
    check_finite(what, t.iter())?;
    // A transform that is already in SE(3) to rounding (the usual case: a pose computed by forward
    // kinematics) is used as it is; projecting it would move it by less than 1e-12 and costs two
    // 3 × 3 SVDs.
    let (r, _) = se3::parts(t);
    #[allow(
        clippy::float_cmp,
        reason = "an exact homogeneous bottom row, as forward kinematics writes it; anything else is projected"
    )]
    let exact_bottom = t[(3, 0)] == 0.0 && t[(3, 1)] == 0.0 && t[(3, 2)] == 0.0 && t[(3, 3)] == 1.0;
    if exact_bottom
        && (r.transpose() * r - nalgebra::Matrix3::identity()).norm() <= 1e-12
        && r.determinant() > 0.0
    {
        return Ok(*t);
    }
    let d = se3::distance(t);
    if d.is_nan() || d > TARGET_TOL {
        return Err(IkError::NotTransform {
            what,
            why: if d.is_infinite() {
                "its rotation block has a determinant ≤ 0".to_owned()
            } else {
                format!("it is {d:.3e} from SE(3) (at most {TARGET_TOL:e} is accepted)")
            },
        });
    }
    Ok(se3::project(t))
}

// ---------------------------------------------------------------------------------------------
// The 2R planar arm
// ---------------------------------------------------------------------------------------------

/// The solutions of the 2R arm's inverse kinematics ([`planar_2r`], [`planar_2r_beta`]).
#[derive(Clone, Debug, PartialEq)]
pub enum Planar2rIk {
    /// No configuration reaches the target: it lies outside the annulus `|l₁ − l₂| ≤ r ≤ l₁ + l₂`
    /// (beyond [`REACH_TOL`]). Bad input is reported here too: a link length that is not a positive
    /// finite number, or a coordinate that is not finite.
    Unreachable,
    /// `[θ₁, θ₂]` pairs (radians, in `(−π, π]`): one on the workspace boundary (`θ₂ = 0` at
    /// `r = l₁ + l₂`, `θ₂ = π` at `r = |l₁ − l₂| > 0`), two inside it. With two, the first has
    /// `θ₂ > 0` (the elbow bent counter-clockwise, the notes' `θ₂ = π − α`) and the second `θ₂ < 0`
    /// (bent clockwise, the notes' `π + α`, the "flipped" solution).
    Solutions(Vec<[f64; 2]>),
    /// The target is the base itself and `l₁ = l₂`: `θ₂ = π` folds the arm onto the base and every
    /// `θ₁` works.
    Infinite,
}

impl Planar2rIk {
    /// The finite solutions (none for [`Planar2rIk::Unreachable`] and [`Planar2rIk::Infinite`]).
    pub fn solutions(&self) -> &[[f64; 2]] {
        match self {
            Self::Solutions(s) => s,
            Self::Unreachable | Self::Infinite => &[],
        }
    }
}

fn planar_input_ok(l1: f64, l2: f64, x: f64, y: f64) -> bool {
    l1.is_finite() && l2.is_finite() && l1 > 0.0 && l2 > 0.0 && x.is_finite() && y.is_finite()
}

/// The 2R problem divided by a power of two near `max(l₁, l₂)` (exact, and the angles do not
/// change), so that squares neither overflow nor underflow; `None` for bad input.
fn planar_scaled(l1: f64, l2: f64, x: f64, y: f64) -> Option<(f64, [f64; 4])> {
    if !planar_input_ok(l1, l2, x, y) {
        return None;
    }
    let s = power_of_two_scale(l1.max(l2));
    Some((s, [l1 / s, l2 / s, x / s, y / s]))
}

/// Where a 2R target lies: `None` for bad input or outside the annulus, else whether it is the
/// folded base point, on the outer or inner boundary, or inside.
enum Annulus {
    Base,
    Outer,
    Inner,
    Inside,
}

fn annulus(l1: f64, l2: f64, r: f64) -> Option<Annulus> {
    let tol = REACH_TOL * (l1 + l2);
    let (outer, inner) = (l1 + l2, (l1 - l2).abs());
    if r <= tol && inner <= tol {
        Some(Annulus::Base)
    } else if r > outer + tol || r < inner - tol {
        None
    } else if (r - outer).abs() <= tol {
        Some(Annulus::Outer)
    } else if (r - inner).abs() <= tol {
        Some(Annulus::Inner)
    } else {
        Some(Annulus::Inside)
    }
}

/// The folded configuration on the inner boundary: `θ₂ = π`, and link 1 points at the target when
/// `l₁ > l₂`, away from it when `l₁ < l₂`.
fn folded(l1: f64, l2: f64, x: f64, y: f64) -> [f64; 2] {
    let toward = y.atan2(x);
    let theta1 = if l1 >= l2 {
        toward
    } else {
        toward + std::f64::consts::PI
    };
    [wrap_to_pi(theta1), std::f64::consts::PI]
}

/// Closed-form inverse kinematics of the 2R planar arm with link lengths `l₁, l₂` (tip
/// `x = l₁ cos θ₁ + l₂ cos(θ₁ + θ₂)`, `y = l₁ sin θ₁ + l₂ sin(θ₁ + θ₂)`):
///
/// ```text
/// θ₂ = ±acos((r² − l₁² − l₂²)/(2 l₁ l₂)),   r² = x² + y²,
/// θ₁ = atan2(y, x) − atan2(l₂ sin θ₂, l₁ + l₂ cos θ₂).
/// ```
///
/// The second `atan2` is the angle between link 1 and the line to the target, well defined for
/// every reachable target (no division by `r`). See [`Planar2rIk`] for the number and order of
/// solutions, the boundary tolerance and bad input.
///
/// ```
/// use rbot_core::ik::{planar_2r, Planar2rIk};
/// use std::f64::consts::FRAC_PI_2;
/// // l₁ = l₂ = 1 and the target (1, 1): elbow at (1, 0) with θ = (0, π/2), or at (0, 1) with (π/2, −π/2).
/// let Planar2rIk::Solutions(s) = planar_2r(1.0, 1.0, 1.0, 1.0) else { panic!() };
/// assert!((s[0][0]).abs() < 1e-12 && (s[0][1] - FRAC_PI_2).abs() < 1e-12);
/// assert!((s[1][0] - FRAC_PI_2).abs() < 1e-12 && (s[1][1] + FRAC_PI_2).abs() < 1e-12);
/// assert_eq!(planar_2r(1.0, 1.0, 3.0, 0.0), Planar2rIk::Unreachable);
/// assert_eq!(planar_2r(1.0, 1.0, 0.0, 0.0), Planar2rIk::Infinite);
/// ```
pub fn planar_2r(l1: f64, l2: f64, x: f64, y: f64) -> Planar2rIk {
    let Some((_, [l1, l2, x, y])) = planar_scaled(l1, l2, x, y) else {
        return Planar2rIk::Unreachable;
    };
    let r = x.hypot(y);
    let Some(place) = annulus(l1, l2, r) else {
        return Planar2rIk::Unreachable;
    };
    match place {
        Annulus::Base => Planar2rIk::Infinite,
        Annulus::Outer => Planar2rIk::Solutions(vec![[wrap_to_pi(y.atan2(x)), 0.0]]),
        Annulus::Inner => Planar2rIk::Solutions(vec![folded(l1, l2, x, y)]),
        Annulus::Inside => {
            let c2 = ((r * r - l1 * l1 - l2 * l2) / (2.0 * l1 * l2)).clamp(-1.0, 1.0);
            let t2 = c2.acos();
            let solve = |theta2: f64| {
                let theta1 = y.atan2(x) - (l2 * theta2.sin()).atan2(l1 + l2 * theta2.cos());
                [wrap_to_pi(theta1), theta2]
            };
            Planar2rIk::Solutions(vec![solve(t2), solve(-t2)])
        }
    }
}

/// The triangle base–elbow–tip of a reachable 2R target, in the course notes' notation
/// ((4.7.3)–(4.7.4), with (4.7.4) corrected).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Planar2rTriangle {
    /// `r = √(x² + y²)`, the distance from the base to the target (4.7.3a).
    pub r: f64,
    /// `atan2(y, x)`, the direction of the target.
    pub direction: f64,
    /// `α = acos((l₁² + l₂² − r²)/(2 l₁ l₂))`, the interior angle at the elbow (4.7.3c); `θ₂ = π ± α`.
    pub alpha: f64,
    /// `β = acos((r² + l₁² − l₂²)/(2 l₁ r))`, the interior angle at the base between link 1 and the
    /// line to the target (the law of cosines; the notes' (4.7.4) prints `2 l₁ l₂` in the denominator,
    /// which is right only when `r = l₂`); `θ₁ = atan2(y, x) ∓ β`.
    pub beta: f64,
}

/// The triangle of a 2R target ([`Planar2rTriangle`]), or `None` when the target is unreachable,
/// the input bad, or the target is the base (`r = 0`, where `β` is undefined). Cosines are clamped to
/// `[−1, 1]` within the boundary tolerance [`REACH_TOL`].
pub fn planar_2r_triangle(l1: f64, l2: f64, x: f64, y: f64) -> Option<Planar2rTriangle> {
    let (s, [l1, l2, x, y]) = planar_scaled(l1, l2, x, y)?;
    let r = x.hypot(y);
    if r == 0.0 || matches!(annulus(l1, l2, r)?, Annulus::Base) {
        return None;
    }
    let alpha = ((l1 * l1 + l2 * l2 - r * r) / (2.0 * l1 * l2))
        .clamp(-1.0, 1.0)
        .acos();
    let beta = ((r * r + l1 * l1 - l2 * l2) / (2.0 * l1 * r))
        .clamp(-1.0, 1.0)
        .acos();
    Some(Planar2rTriangle {
        r: r * s,
        direction: y.atan2(x),
        alpha,
        beta,
    })
}

/// The 2R inverse kinematics in the course notes' geometric form, with the corrected `β` (erratum
/// (4.7.4): the denominator is `2 l₁ r`, not `2 l₁ l₂`):
///
/// ```text
/// θ₂ = π − α,  θ₁ = atan2(y, x) − β        and        θ₂ = π + α,  θ₁ = atan2(y, x) + β,
/// α = acos((l₁² + l₂² − r²)/(2 l₁ l₂)),  β = acos((r² + l₁² − l₂²)/(2 l₁ r)),
/// ```
///
/// the signs of `α` and `β` going together. Returns the same solutions, in the same order and
/// wrapped the same way, as [`planar_2r`] (to rounding), so that a lesson can compare the two forms
/// and the notes' printed `β` against them.
///
/// ```
/// use rbot_core::ik::{planar_2r, planar_2r_beta};
/// let (a, b) = (planar_2r(0.7, 0.4, 0.5, 0.6), planar_2r_beta(0.7, 0.4, 0.5, 0.6));
/// for (s, t) in a.solutions().iter().zip(b.solutions()) {
///     assert!((s[0] - t[0]).abs() < 1e-12 && (s[1] - t[1]).abs() < 1e-12);
/// }
/// ```
pub fn planar_2r_beta(l1: f64, l2: f64, x: f64, y: f64) -> Planar2rIk {
    let Some((_, [l1, l2, x, y])) = planar_scaled(l1, l2, x, y) else {
        return Planar2rIk::Unreachable;
    };
    let r = x.hypot(y);
    match annulus(l1, l2, r) {
        None => Planar2rIk::Unreachable,
        Some(Annulus::Base) => Planar2rIk::Infinite,
        Some(Annulus::Inner) => Planar2rIk::Solutions(vec![folded(l1, l2, x, y)]),
        Some(Annulus::Outer) => Planar2rIk::Solutions(vec![[wrap_to_pi(y.atan2(x)), 0.0]]),
        Some(Annulus::Inside) => {
            let Some(tri) = planar_2r_triangle(l1, l2, x, y) else {
                return Planar2rIk::Unreachable;
            };
            let pi = std::f64::consts::PI;
            Planar2rIk::Solutions(vec![
                [wrap_to_pi(tri.direction - tri.beta), pi - tri.alpha],
                [
                    wrap_to_pi(tri.direction + tri.beta),
                    wrap_to_pi(pi + tri.alpha),
                ],
            ])
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Paden–Kahan subproblems
// ---------------------------------------------------------------------------------------------

/// The solutions of a subproblem: none (with the reason), finitely many, or a continuum.
#[derive(Clone, Debug, PartialEq)]
pub enum Solutions<T> {
    /// No rotation satisfies the equation, and why.
    NoSolution(Infeasible),
    /// One or two solutions.
    Finite(Vec<T>),
    /// Infinitely many; the value is one of them, with every free angle set to 0.
    Infinite(T),
}

impl<T: Clone> Solutions<T> {
    /// The solutions to use: the finite ones, the representative of a continuum, or none.
    pub fn values(&self) -> Vec<T> {
        match self {
            Self::NoSolution(_) => Vec::new(),
            Self::Finite(v) => v.clone(),
            Self::Infinite(t) => vec![t.clone()],
        }
    }

    /// The number of solutions, `None` for infinitely many.
    pub fn count(&self) -> Option<usize> {
        match self {
            Self::NoSolution(_) => Some(0),
            Self::Finite(v) => Some(v.len()),
            Self::Infinite(_) => None,
        }
    }

    /// The reason when there is no solution.
    pub fn infeasible(&self) -> Option<Infeasible> {
        match self {
            Self::NoSolution(why) => Some(*why),
            Self::Finite(_) | Self::Infinite(_) => None,
        }
    }
}

/// Why a subproblem has no solution (each follows from rotations preserving distances).
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum Infeasible {
    /// Subproblem 1: `ωᵀu ≠ ωᵀv` — a rotation about the axis keeps a point's height along it.
    #[error(
        "p and q are at different heights along the axis ({p} and {q}); a rotation about the axis keeps the height"
    )]
    HeightsDiffer {
        /// `ωᵀ(p − r)`.
        p: f64,
        /// `ωᵀ(q − r)`.
        q: f64,
    },
    /// Subproblem 1: `‖u′‖ ≠ ‖v′‖` — a rotation about the axis keeps a point's distance from it.
    #[error(
        "p and q are at different distances from the axis ({p} and {q}); a rotation about the axis keeps that distance"
    )]
    RadiiDiffer {
        /// `‖u′‖`, the distance of `p` from the axis.
        p: f64,
        /// `‖v′‖`, the distance of `q` from the axis.
        q: f64,
    },
    /// Subproblem 2: `‖u‖ ≠ ‖v‖` — rotations about axes through `r` keep the distance from `r`.
    #[error(
        "p and q are at different distances from the axes' common point ({p} and {q}); rotations about the axes keep that distance"
    )]
    DistancesDiffer {
        /// `‖p − r‖`.
        p: f64,
        /// `‖q − r‖`.
        q: f64,
    },
    /// Subproblem 2: the circle of `p` about axis 2 and the circle of `q` about axis 1 do not meet
    /// (`γ² < 0`).
    #[error(
        "the circle of p about the second axis and the circle of q about the first do not meet (γ² = {gamma_squared})"
    )]
    CirclesApart {
        /// `γ²`, negative.
        gamma_squared: f64,
    },
    /// Subproblem 3: no rotation brings `p` to distance `δ` from `q`.
    #[error(
        "no rotation puts p at distance δ = {delta} from q: the distances reachable are [{min}, {max}]"
    )]
    DistanceOutOfRange {
        /// The distance asked for.
        delta: f64,
        /// The smallest distance reachable, `√((‖u′‖ − ‖v′‖)² + (ωᵀ(p − q))²)`.
        min: f64,
        /// The largest, `√((‖u′‖ + ‖v′‖)² + (ωᵀ(p − q))²)`.
        max: f64,
    },
}

/// A circle in space: where a point travels when it turns about an axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Circle {
    /// Centre, on the axis: `r + (ωᵀ(x − r)) ω` for the point `x`.
    pub centre: Vector3<f64>,
    /// Unit normal of its plane: the axis direction `ω`.
    pub normal: Vector3<f64>,
    /// Radius: the distance `‖x′‖` of the point from the axis.
    pub radius: f64,
}

/// A power of two `s ≥ m` (for `m > 0`; 1 for `m = 0`), at most `2¹⁰²³`: dividing by it is exact, so
/// the subproblems can work on offsets scaled to magnitude about 1 (no overflow of squares for
/// coordinates near `10³⁰⁰`, no underflow for tiny ones) and scale back exactly.
fn power_of_two_scale(m: f64) -> f64 {
    if m.is_nan() || m <= 0.0 {
        return 1.0;
    }
    let biased = (m.to_bits() >> 52) & 0x7ff;
    f64::from_bits((biased + 1).min(2046) << 52)
}

/// The scale of a subproblem: a power of two at least the largest magnitude of its offsets and
/// distances.
fn scale_of(offsets: &[&Vector3<f64>], distances: &[f64]) -> Result<f64, IkError> {
    let m = offsets
        .iter()
        .map(|o| o.amax())
        .chain(distances.iter().copied())
        .fold(0.0, f64::max);
    if m.is_finite() {
        Ok(power_of_two_scale(m))
    } else {
        Err(IkError::NonFinite {
            what: "the offsets from the axis point (they overflow)",
        })
    }
}

/// A scaled offset `x̂ = (x − r)/s` seen from the axis `ω`: its height `ωᵀx̂` and its projection
/// `x̂′ = x̂ − ω ωᵀx̂` onto the plane normal to `ω`.
fn height_and_projection(omega: &Vector3<f64>, x: &Vector3<f64>) -> (f64, Vector3<f64>) {
    let height = omega.dot(x);
    (height, x - omega * height)
}

/// The circle of a point about the axis `(ω, r)` from its scaled height and projection.
fn circle_of(
    omega: &Vector3<f64>,
    r: &Vector3<f64>,
    height: f64,
    proj: &Vector3<f64>,
    s: f64,
) -> Circle {
    Circle {
        centre: r + omega * (height * s),
        normal: *omega,
        radius: proj.norm() * s,
    }
}

/// Paden–Kahan subproblem 1 and its construction (see [`subproblem1`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Subproblem1 {
    /// The unit axis direction `ω`.
    pub omega: Vector3<f64>,
    /// The point `r` on the axis.
    pub point: Vector3<f64>,
    /// The point `p` to rotate.
    pub p: Vector3<f64>,
    /// The point `q` to reach.
    pub q: Vector3<f64>,
    /// `u = p − r`.
    pub u: Vector3<f64>,
    /// `v = q − r`.
    pub v: Vector3<f64>,
    /// `u′ = u − ω ωᵀu`, the projection of `u` onto the plane through `r` normal to `ω` (draw it
    /// from `r`).
    pub u_proj: Vector3<f64>,
    /// `v′ = v − ω ωᵀv`.
    pub v_proj: Vector3<f64>,
    /// The circle `p` travels on.
    pub circle_p: Circle,
    /// The circle of `q` about the same axis: a solution exists when it is `circle_p`.
    pub circle_q: Circle,
    /// `θ = atan2(ωᵀ(u′ × v′), u′ᵀv′)` (one), any `θ` when `p` is on the axis and `q = p`, or none.
    pub solutions: Solutions<f64>,
}

/// Paden–Kahan subproblem 1: the angle `θ` with `e^{[ξ]θ} p = q` for the zero-pitch screw about the
/// axis through `r` with direction `ω` (normalised here), i.e. `r + e^{[ω]θ}(p − r) = q`.
///
/// With `u = p − r`, `v = q − r` and their projections `u′ = u − ω ωᵀu`, `v′ = v − ω ωᵀv` onto the
/// plane normal to the axis, a solution needs `ωᵀu = ωᵀv` (same height) and `‖u′‖ = ‖v′‖` (same
/// circle), each within [`GEOMETRY_TOL`]; then
///
/// ```text
/// θ = atan2(ωᵀ(u′ × v′), u′ᵀv′),
/// ```
///
/// unique in `(−π, π]`, unless `u′ = 0` (`p` on the axis, so `q = p`), where every `θ` works.
///
/// # Errors
/// [`IkError::NonFinite`] or [`IkError::ZeroAxis`] for bad input.
///
/// ```
/// use nalgebra::Vector3;
/// use rbot_core::ik::{subproblem1, Solutions};
/// // A quarter turn about z through (1, 0, 0) takes (2, 0, 5) to (1, 1, 5).
/// let s = subproblem1(&Vector3::z(), &Vector3::x(), &Vector3::new(2.0, 0.0, 5.0), &Vector3::new(1.0, 1.0, 5.0)).unwrap();
/// let Solutions::Finite(t) = s.solutions else { panic!() };
/// assert!((t[0] - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
/// ```
pub fn subproblem1(
    omega: &Vector3<f64>,
    r: &Vector3<f64>,
    p: &Vector3<f64>,
    q: &Vector3<f64>,
) -> Result<Subproblem1, IkError> {
    sp1(omega, r, p, q, true)
}

fn sp1(
    omega: &Vector3<f64>,
    r: &Vector3<f64>,
    p: &Vector3<f64>,
    q: &Vector3<f64>,
    check: bool,
) -> Result<Subproblem1, IkError> {
    let omega = unit_axis(omega, "the axis ω")?;
    check_finite("the axis point r", r.iter())?;
    check_finite("the point p", p.iter())?;
    check_finite("the point q", q.iter())?;
    let (u, v) = (p - r, q - r);
    let s = scale_of(&[&u, &v], &[])?;
    let (us, vs) = (u / s, v / s);
    let (hu, up) = height_and_projection(&omega, &us);
    let (hv, vp) = height_and_projection(&omega, &vs);
    let (a, b) = (up.norm(), vp.norm());
    let tol = GEOMETRY_TOL * (1.0 / s).max(us.norm()).max(vs.norm());
    let solutions = if check && (hu - hv).abs() > tol {
        Solutions::NoSolution(Infeasible::HeightsDiffer {
            p: hu * s,
            q: hv * s,
        })
    } else if check && (a - b).abs() > tol {
        Solutions::NoSolution(Infeasible::RadiiDiffer { p: a * s, q: b * s })
    } else if a <= tol || b <= tol {
        Solutions::Infinite(0.0)
    } else {
        let theta = omega.dot(&up.cross(&vp)).atan2(up.dot(&vp));
        Solutions::Finite(vec![wrap_to_pi(theta)])
    };
    Ok(Subproblem1 {
        omega,
        point: *r,
        p: *p,
        q: *q,
        u,
        v,
        u_proj: up * s,
        v_proj: vp * s,
        circle_p: circle_of(&omega, r, hu, &up, s),
        circle_q: circle_of(&omega, r, hv, &vp, s),
        solutions,
    })
}

/// Paden–Kahan subproblem 2 and its construction (see [`subproblem2`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Subproblem2 {
    /// The unit direction `ω₁` of the first (outer) axis.
    pub omega1: Vector3<f64>,
    /// The unit direction `ω₂` of the second (inner) axis.
    pub omega2: Vector3<f64>,
    /// The common point `r` of the two axes.
    pub point: Vector3<f64>,
    /// The point `p` to rotate.
    pub p: Vector3<f64>,
    /// The point `q` to reach.
    pub q: Vector3<f64>,
    /// `u = p − r`.
    pub u: Vector3<f64>,
    /// `v = q − r`.
    pub v: Vector3<f64>,
    /// `α = ((ω₁ᵀω₂) ω₂ᵀu − ω₁ᵀv)/((ω₁ᵀω₂)² − 1)`, the `ω₁` component of `z`.
    pub alpha: f64,
    /// `β = ((ω₁ᵀω₂) ω₁ᵀv − ω₂ᵀu)/((ω₁ᵀω₂)² − 1)`, the `ω₂` component of `z`.
    pub beta: f64,
    /// `γ² = (‖u‖² − α² − β² − 2αβ ω₁ᵀω₂)/‖ω₁ × ω₂‖²`; negative when the circles do not meet.
    pub gamma_squared: f64,
    /// The circle `p` travels on about axis 2.
    pub circle_p: Circle,
    /// The circle of `q` about axis 1: the intermediate point must lie on both circles.
    pub circle_q: Circle,
    /// The intermediate points `c = r + z`, `z = αω₁ + βω₂ ± γ(ω₁ × ω₂)` where the circles meet (one
    /// per solution, in the order of `solutions`; none when there is no solution).
    pub intersections: Vec<Vector3<f64>>,
    /// For each intersection `c`: subproblem 1 about axis 2 taking `p` to `c` (gives `θ₂`), then about
    /// axis 1 taking `c` to `q` (gives `θ₁`). Their own feasibility tests are skipped: `c` is on both
    /// circles by construction.
    pub steps: Vec<[Subproblem1; 2]>,
    /// `[θ₁, θ₂]` pairs: two when the circles cross, one when they touch, none when they are apart;
    /// infinitely many when `p` is on axis 2 (`θ₂` free) or `q` on axis 1 (`θ₁` free).
    pub solutions: Solutions<[f64; 2]>,
}

/// Paden–Kahan subproblem 2 (Murray, Li & Sastry §3.2): angles `θ₁, θ₂` with
/// `e^{[ξ₁]θ₁} e^{[ξ₂]θ₂} p = q` for two zero-pitch screws whose axes `ω₁, ω₂` (normalised here) meet
/// at `r`.
///
/// Rotations about axes through `r` keep `‖p − r‖`, so `‖u‖ = ‖v‖` is needed (`u = p − r`,
/// `v = q − r`). The intermediate point `c = r + z` with `z = e^{[ω₂]θ₂} u = e^{−[ω₁]θ₁} v` lies on the
/// circle of `p` about axis 2 and on the circle of `q` about axis 1:
///
/// ```text
/// z = α ω₁ + β ω₂ + γ (ω₁ × ω₂),
/// α = ((ω₁ᵀω₂) ω₂ᵀu − ω₁ᵀv) / ((ω₁ᵀω₂)² − 1),
/// β = ((ω₁ᵀω₂) ω₁ᵀv − ω₂ᵀu) / ((ω₁ᵀω₂)² − 1),
/// γ² = (‖u‖² − α² − β² − 2αβ ω₁ᵀω₂) / ‖ω₁ × ω₂‖²,
/// ```
///
/// then subproblem 1 gives `θ₂` (`u → z` about `ω₂`) and `θ₁` (`z → v` about `ω₁`). Two solutions
/// for `γ² > 0`, one for `γ² = 0` (within [`TANGENT_TOL`]), none for `γ² < 0`.
///
/// # Errors
/// [`IkError::ParallelAxes`] when `‖ω₁ × ω₂‖ ≤` [`NEAR_ZERO`], and [`IkError::NonFinite`] /
/// [`IkError::ZeroAxis`] for bad input.
///
/// ```
/// use nalgebra::Vector3;
/// use rbot_core::{ik::subproblem2, so3};
/// // Axes z and x through the origin; take ŷ to (x̂ + ẑ)/√2: γ² = 1/2, two solutions.
/// let q = Vector3::new(1.0, 0.0, 1.0) / 2f64.sqrt();
/// let s = subproblem2(&Vector3::z(), &Vector3::x(), &Vector3::zeros(), &Vector3::y(), &q).unwrap();
/// assert_eq!(s.solutions.count(), Some(2));
/// for [t1, t2] in s.solutions.values() {
///     let reached = so3::exp(&(Vector3::z() * t1)) * so3::exp(&(Vector3::x() * t2)) * Vector3::y();
///     assert!((reached - q).norm() < 1e-12);
/// }
/// ```
pub fn subproblem2(
    omega1: &Vector3<f64>,
    omega2: &Vector3<f64>,
    r: &Vector3<f64>,
    p: &Vector3<f64>,
    q: &Vector3<f64>,
) -> Result<Subproblem2, IkError> {
    let w1 = unit_axis(omega1, "the first axis ω₁")?;
    let w2 = unit_axis(omega2, "the second axis ω₂")?;
    check_finite("the common point r", r.iter())?;
    check_finite("the point p", p.iter())?;
    check_finite("the point q", q.iter())?;
    let cross = w1.cross(&w2);
    let cross_norm = cross.norm();
    if cross_norm <= NEAR_ZERO {
        return Err(IkError::ParallelAxes { cross: cross_norm });
    }
    let (u, v) = (p - r, q - r);
    let s = scale_of(&[&u, &v], &[])?;
    let (us, vs) = (u / s, v / s);
    let (h2u, p2) = height_and_projection(&w2, &us);
    let (h1v, q1) = height_and_projection(&w1, &vs);
    let c12 = w1.dot(&w2);
    let den = c12 * c12 - 1.0;
    let alpha = (c12 * h2u - h1v) / den;
    let beta = (c12 * h1v - h2u) / den;
    let h2 = us.norm_squared() - alpha * alpha - beta * beta - 2.0 * alpha * beta * c12;
    let gamma_squared = h2 / (cross_norm * cross_norm);
    let mut out = Subproblem2 {
        omega1: w1,
        omega2: w2,
        point: *r,
        p: *p,
        q: *q,
        u,
        v,
        alpha: alpha * s,
        beta: beta * s,
        gamma_squared: gamma_squared * s * s,
        circle_p: circle_of(&w2, r, h2u, &p2, s),
        circle_q: circle_of(&w1, r, h1v, &q1, s),
        intersections: Vec::new(),
        steps: Vec::new(),
        solutions: Solutions::Finite(Vec::new()),
    };
    let (nu, nv) = (us.norm(), vs.norm());
    if (nu - nv).abs() > GEOMETRY_TOL * (1.0 / s).max(nu).max(nv) {
        out.solutions = Solutions::NoSolution(Infeasible::DistancesDiffer {
            p: nu * s,
            q: nv * s,
        });
        return Ok(out);
    }
    let scale = (1.0 / s).max(nu).max(nv);
    let tangent = TANGENT_TOL * scale * scale;
    if h2 < -tangent {
        out.solutions = Solutions::NoSolution(Infeasible::CirclesApart {
            gamma_squared: out.gamma_squared,
        });
        return Ok(out);
    }
    let base = (w1 * alpha + w2 * beta) * s;
    let zs = if h2 <= tangent {
        vec![base]
    } else {
        let gamma = gamma_squared.sqrt() * s;
        vec![base + cross * gamma, base - cross * gamma]
    };
    let mut pairs = Vec::with_capacity(zs.len());
    for z in zs {
        let c = r + z;
        let step2 = sp1(&w2, r, p, &c, false)?;
        let step1 = sp1(&w1, r, &c, q, false)?;
        let (Some(&t2), Some(&t1)) = (
            step2.solutions.values().first(),
            step1.solutions.values().first(),
        ) else {
            continue;
        };
        let free = matches!(step2.solutions, Solutions::Infinite(_))
            || matches!(step1.solutions, Solutions::Infinite(_));
        if free {
            out.intersections = vec![c];
            out.steps = vec![[step2, step1]];
            out.solutions = Solutions::Infinite([t1, t2]);
            return Ok(out);
        }
        out.intersections.push(c);
        out.steps.push([step2, step1]);
        pairs.push([t1, t2]);
    }
    out.solutions = Solutions::Finite(pairs);
    Ok(out)
}

/// Paden–Kahan subproblem 3 and its construction (see [`subproblem3`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Subproblem3 {
    /// The unit axis direction `ω`.
    pub omega: Vector3<f64>,
    /// The point `r` on the axis.
    pub point: Vector3<f64>,
    /// The point `p` to rotate.
    pub p: Vector3<f64>,
    /// The point `q` to keep at distance `δ`.
    pub q: Vector3<f64>,
    /// The distance `δ` asked for.
    pub delta: f64,
    /// `u = p − r`.
    pub u: Vector3<f64>,
    /// `v = q − r`.
    pub v: Vector3<f64>,
    /// `u′ = u − ω ωᵀu` (projection onto the plane through `r` normal to `ω`).
    pub u_proj: Vector3<f64>,
    /// `v′ = v − ω ωᵀv`.
    pub v_proj: Vector3<f64>,
    /// The circle `p` travels on.
    pub circle_p: Circle,
    /// `q` projected onto the plane of `circle_p`: the centre of the circle where the sphere of
    /// radius `δ` about `q` cuts that plane.
    pub q_proj: Vector3<f64>,
    /// `δ′² = δ² − (ωᵀ(p − q))²`, the squared radius of that circle (negative when the sphere misses
    /// the plane).
    pub delta_proj_squared: f64,
    /// `θ₀ = atan2(ωᵀ(u′ × v′), u′ᵀv′)`, the angle that turns `u′` towards `v′`.
    pub theta0: f64,
    /// `cos φ = (‖u′‖² + ‖v′‖² − δ′²)/(2‖u′‖‖v′‖)` before clamping (`NaN` when `u′` or `v′` is 0).
    pub cos_phi: f64,
    /// `φ = acos(cos φ)` when there are finitely many solutions.
    pub phi: Option<f64>,
    /// The solution points `e^{[ξ]θ} p`, one per solution.
    pub points: Vec<Vector3<f64>>,
    /// `θ = θ₀ ± φ` (two), `θ₀` or `θ₀ + π` (one, tangent), any `θ` when `u′ = 0` or `v′ = 0` and
    /// the distance matches, or none.
    pub solutions: Solutions<f64>,
}

/// Paden–Kahan subproblem 3: the angles `θ` with `‖e^{[ξ]θ} p − q‖ = δ` for the zero-pitch screw
/// about the axis through `r` with direction `ω` (normalised here).
///
/// With `u = p − r`, `v = q − r`, the projections `u′, v′` onto the plane normal to the axis and
/// `δ′² = δ² − (ωᵀ(p − q))²` (the distance left once the height difference is taken out),
///
/// ```text
/// θ = θ₀ ± φ,   θ₀ = atan2(ωᵀ(u′ × v′), u′ᵀv′),   φ = acos((‖u′‖² + ‖v′‖² − δ′²)/(2‖u′‖‖v′‖)):
/// ```
///
/// two solutions when `|‖u′‖ − ‖v′‖| < δ′ < ‖u′‖ + ‖v′‖`, one at either end (within
/// [`TANGENT_TOL`] on `cos φ`), none outside. When `u′ = 0` or `v′ = 0` the distance does not depend
/// on `θ`: every `θ` works if it equals `δ`, none otherwise.
///
/// # Errors
/// [`IkError::BadDistance`] for a negative or non-finite `δ`, [`IkError::NonFinite`] /
/// [`IkError::ZeroAxis`] for bad input.
///
/// ```
/// use nalgebra::Vector3;
/// use rbot_core::ik::subproblem3;
/// // Turn x̂ about z until it is √2 from ŷ: the point (cos θ, sin θ, 0) is at distance
/// // √(2 − 2 sin θ) from ŷ, so θ = π or θ = 0 (θ₀ = π/2, φ = π/2).
/// let s = subproblem3(&Vector3::z(), &Vector3::zeros(), &Vector3::x(), &Vector3::y(), 2f64.sqrt()).unwrap();
/// let t = s.solutions.values();
/// assert_eq!(t.len(), 2);
/// assert!((t[0] - std::f64::consts::PI).abs() < 1e-12 && t[1].abs() < 1e-12);
/// ```
pub fn subproblem3(
    omega: &Vector3<f64>,
    r: &Vector3<f64>,
    p: &Vector3<f64>,
    q: &Vector3<f64>,
    delta: f64,
) -> Result<Subproblem3, IkError> {
    let omega = unit_axis(omega, "the axis ω")?;
    check_finite("the axis point r", r.iter())?;
    check_finite("the point p", p.iter())?;
    check_finite("the point q", q.iter())?;
    if !(delta.is_finite() && delta >= 0.0) {
        return Err(IkError::BadDistance(delta));
    }
    let (u, v) = (p - r, q - r);
    let s = scale_of(&[&u, &v], &[delta])?;
    let (us, vs, ds) = (u / s, v / s, delta / s);
    let (hu, up) = height_and_projection(&omega, &us);
    let (hv, vp) = height_and_projection(&omega, &vs);
    let tol = GEOMETRY_TOL * (1.0 / s).max(us.norm()).max(vs.norm()).max(ds);
    let height = hu - hv;
    let dps = ds * ds - height * height;
    let (a, b) = (up.norm(), vp.norm());
    let theta0 = omega.dot(&up.cross(&vp)).atan2(up.dot(&vp));
    let min = (a - b).hypot(height);
    let max = (a + b).hypot(height);
    let out_of_range = Solutions::NoSolution(Infeasible::DistanceOutOfRange {
        delta,
        min: min * s,
        max: max * s,
    });
    let (cos_phi, phi, solutions) = if a <= tol || b <= tol {
        // The distance is √((a − b)² + h²) whatever θ is (one of a, b is zero).
        let solutions = if (ds - min).abs() <= tol {
            Solutions::Infinite(0.0)
        } else {
            out_of_range
        };
        (f64::NAN, None, solutions)
    } else {
        let cos_phi = (a * a + b * b - dps) / (2.0 * a * b);
        if cos_phi.abs() > 1.0 + TANGENT_TOL {
            (cos_phi, None, out_of_range)
        } else if cos_phi >= 1.0 - TANGENT_TOL {
            (
                cos_phi,
                Some(0.0),
                Solutions::Finite(vec![wrap_to_pi(theta0)]),
            )
        } else if cos_phi <= -1.0 + TANGENT_TOL {
            let pi = std::f64::consts::PI;
            (
                cos_phi,
                Some(pi),
                Solutions::Finite(vec![wrap_to_pi(theta0 + pi)]),
            )
        } else {
            let phi = cos_phi.acos();
            (
                cos_phi,
                Some(phi),
                Solutions::Finite(vec![wrap_to_pi(theta0 + phi), wrap_to_pi(theta0 - phi)]),
            )
        }
    };
    let points = solutions
        .values()
        .iter()
        .map(|&t| r + crate::so3::exp(&(omega * t)) * us * s)
        .collect();
    let circle_p = circle_of(&omega, r, hu, &up, s);
    let q_proj = q + omega * (height * s);
    let (u_proj, v_proj) = (up * s, vp * s);
    let delta_proj_squared = dps * s * s;
    Ok(Subproblem3 {
        omega,
        point: *r,
        p: *p,
        q: *q,
        delta,
        u,
        v,
        u_proj,
        v_proj,
        circle_p,
        q_proj,
        delta_proj_squared,
        theta0,
        cos_phi,
        phi,
        points,
        solutions,
    })
}

// ---------------------------------------------------------------------------------------------
// The elbow manipulator
// ---------------------------------------------------------------------------------------------

/// The geometry of an elbow manipulator read from its space screw axes ([`elbow_structure`]).
#[derive(Clone, Debug, PartialEq)]
pub struct ElbowStructure {
    /// The unit directions `ω₁ … ω₆` of the joint axes at home.
    pub omegas: [Vector3<f64>; 6],
    /// A point on each axis: `ω × v`, the point of the axis closest to the origin.
    pub points: [Vector3<f64>; 6],
    /// `c₀ = S₁ ∩ S₂`, the shoulder point.
    pub c0: Vector3<f64>,
    /// `c₅ = S₄ ∩ S₅ ∩ S₆`, the wrist centre.
    pub c5: Vector3<f64>,
}

/// The closest points of the lines `q₁ + s ω₁` and `q₂ + t ω₂` (unit directions), `None` when they
/// are parallel: with `w₀ = q₁ − q₂`, `b = ω₁ᵀω₂`, `s = (b ω₂ᵀw₀ − ω₁ᵀw₀)/(1 − b²)`,
/// `t = (ω₂ᵀw₀ − b ω₁ᵀw₀)/(1 − b²)`.
fn closest_points(
    q1: &Vector3<f64>,
    w1: &Vector3<f64>,
    q2: &Vector3<f64>,
    w2: &Vector3<f64>,
) -> Option<(Vector3<f64>, Vector3<f64>)> {
    if w1.cross(w2).norm() <= AXIS_TOL {
        return None;
    }
    let w0 = q1 - q2;
    let b = w1.dot(w2);
    let (d, e) = (w1.dot(&w0), w2.dot(&w0));
    let den = 1.0 - b * b;
    let s = (b * e - d) / den;
    let t = (e - b * d) / den;
    Some((q1 + w1 * s, q2 + w2 * t))
}

fn distance_to_line(x: &Vector3<f64>, q: &Vector3<f64>, w: &Vector3<f64>) -> f64 {
    let d = x - q;
    (d - w * w.dot(&d)).norm()
}

/// Checks that `robot` is an elbow manipulator and finds its special points: six revolute joints,
/// axes 1 and 2 meeting at `c₀`, axis 3 parallel to axis 2, and axes 4, 5 and 6 meeting at the wrist
/// centre `c₅` (axes 4–5 and 5–6 not parallel). Lines count as meeting when they pass within
/// [`AXIS_TOL`]` · max(1, ‖qᵢ‖)` of each other, as parallel when `‖ωₐ × ω_b‖ ≤` [`AXIS_TOL`].
///
/// (The method of [`elbow`] itself needs only the intersections; "axis 3 parallel to axis 2" is part
/// of the elbow manipulator's definition and is checked too.)
///
/// # Errors
/// [`IkError::NotElbow`] naming the first property that fails.
pub fn elbow_structure(robot: &Robot) -> Result<ElbowStructure, IkError> {
    if robot.dof() != 6 {
        return Err(IkError::NotElbow(format!(
            "an elbow manipulator has 6 joints, but {} has {}",
            robot.name(),
            robot.dof()
        )));
    }
    if let Some((i, j)) = robot
        .joints()
        .iter()
        .enumerate()
        .find(|(_, j)| j.kind != JointKind::Revolute)
    {
        return Err(IkError::NotElbow(format!(
            "joint {} ({}) is prismatic, but every joint of an elbow manipulator is revolute",
            i + 1,
            j.name
        )));
    }
    let mut omegas = [Vector3::zeros(); 6];
    let mut points = [Vector3::zeros(); 6];
    for i in 0..6 {
        let s = robot.space_screw(i);
        omegas[i] = se3::angular(&s);
        points[i] = crate::robot::closest_axis_point(&s);
    }
    let tol = AXIS_TOL * points.iter().map(Vector3::norm).fold(1.0, f64::max);
    let meet = |a: usize, b: usize, what: &str| -> Result<Vector3<f64>, IkError> {
        let Some((pa, pb)) = closest_points(&points[a], &omegas[a], &points[b], &omegas[b]) else {
            return Err(IkError::NotElbow(format!(
                "axes {} and {} are parallel, so they do not meet at one point ({what})",
                a + 1,
                b + 1
            )));
        };
        let gap = (pa - pb).norm();
        if gap > tol {
            return Err(IkError::NotElbow(format!(
                "axes {} and {} do not meet: they pass {gap:.3e} m apart ({what})",
                a + 1,
                b + 1
            )));
        }
        Ok((pa + pb) / 2.0)
    };
    let c0 = meet(0, 1, "the shoulder point c₀ = S₁ ∩ S₂")?;
    let cross23 = omegas[1].cross(&omegas[2]).norm();
    if cross23 > AXIS_TOL {
        return Err(IkError::NotElbow(format!(
            "axis 3 is not parallel to axis 2 (‖ω₂ × ω₃‖ = {cross23:.3e})"
        )));
    }
    let c5 = meet(3, 4, "the wrist centre c₅ = S₄ ∩ S₅ ∩ S₆")?;
    if omegas[4].cross(&omegas[5]).norm() <= AXIS_TOL {
        return Err(IkError::NotElbow(
            "axes 5 and 6 are parallel, so the wrist axes do not meet at one point".to_owned(),
        ));
    }
    let miss = distance_to_line(&c5, &points[5], &omegas[5]);
    if miss > tol {
        return Err(IkError::NotElbow(format!(
            "axis 6 misses the point where axes 4 and 5 meet by {miss:.3e} m, so the wrist axes do not meet at one point c₅"
        )));
    }
    Ok(ElbowStructure {
        omegas,
        points,
        c0,
        c5,
    })
}

/// A subproblem as one step of a closed-form solution.
#[derive(Clone, Debug, PartialEq)]
pub enum SubproblemStep {
    /// Subproblem 1 (one joint).
    One(Subproblem1),
    /// Subproblem 2 (two joints).
    Two(Subproblem2),
    /// Subproblem 3 (one joint).
    Three(Subproblem3),
}

impl SubproblemStep {
    /// The subproblem's number, 1, 2 or 3.
    pub fn number(&self) -> u8 {
        match self {
            Self::One(_) => 1,
            Self::Two(_) => 2,
            Self::Three(_) => 3,
        }
    }
}

/// One step of the elbow manipulator's solution: which subproblem fixed which joints.
#[derive(Clone, Debug, PartialEq)]
pub struct ElbowStep {
    /// The joints this step solved (1-based).
    pub joints: Vec<usize>,
    /// The equation solved, for display.
    pub equation: &'static str,
    /// The subproblem with its construction.
    pub subproblem: SubproblemStep,
    /// Which of the subproblem's solutions ([`Solutions::values`]) this solution took.
    pub branch: usize,
}

/// One closed-form solution of the elbow manipulator, with the steps that produced it.
#[derive(Clone, Debug, PartialEq)]
pub struct ElbowSolution {
    /// `θ₁ … θ₆`, radians in `(−π, π]`.
    pub theta: DVector<f64>,
    /// The four steps in the notes' order: subproblem 3 for joint 3, subproblem 2 for joints 1–2,
    /// subproblem 2 for joints 4–5, subproblem 1 for joint 6.
    pub steps: Vec<ElbowStep>,
    /// Joints left free by a singular target (a continuum of solutions), set to 0 here.
    pub free_joints: Vec<usize>,
    /// `‖T(θ) − T_d‖_F`, the forward kinematics' distance from the (projected) target.
    pub residual: f64,
    /// Whether `θ` is within the robot's joint limits.
    pub within_limits: bool,
}

/// A branch of the elbow solution that ended: a subproblem had no solution.
#[derive(Clone, Debug, PartialEq)]
pub struct ElbowFailure {
    /// The subproblem that failed, 1, 2 or 3.
    pub subproblem: u8,
    /// The joints it was to solve (1-based).
    pub joints: Vec<usize>,
    /// Why it has no solution.
    pub reason: Infeasible,
    /// The joint values fixed before it, `(joint, θ)`.
    pub known: Vec<(usize, f64)>,
}

impl ElbowFailure {
    /// The failure in words, e.g. "subproblem 3 for joint 3: …".
    pub fn describe(&self) -> String {
        let joints: Vec<String> = self.joints.iter().map(ToString::to_string).collect();
        let noun = if self.joints.len() == 1 {
            "joint"
        } else {
            "joints"
        };
        format!(
            "subproblem {} for {noun} {}: {}",
            self.subproblem,
            joints.join(" and "),
            self.reason
        )
    }
}

/// Every closed-form solution of the elbow manipulator for one target ([`elbow`]).
#[derive(Clone, Debug, PartialEq)]
pub struct ElbowIk {
    /// The robot's axes and special points.
    pub structure: ElbowStructure,
    /// The target `T_d`, projected onto SE(3).
    pub target: Matrix4<f64>,
    /// `g = T_d M⁻¹`, so that `e^{[S₁]θ₁}⋯e^{[S₆]θ₆} = g`.
    pub g: Matrix4<f64>,
    /// `g c₅`, where the wrist centre must go.
    pub wrist_target: Vector3<f64>,
    /// `δ = ‖g c₅ − c₀‖`, the distance subproblem 3 must produce.
    pub delta: f64,
    /// `p₆ = c₅ + ω₆`, the point on axis 6 used by subproblem 2 for joints 4–5.
    pub axis6_point: Vector3<f64>,
    /// `c₅ + n` with `n ⟂ ω₆` a unit vector, the point off axis 6 used by subproblem 1 for joint 6.
    pub off_axis6_point: Vector3<f64>,
    /// The solutions (up to 8; none when the target is unreachable).
    pub solutions: Vec<ElbowSolution>,
    /// The branches that ended without a solution, with the reason.
    pub failures: Vec<ElbowFailure>,
}

impl ElbowIk {
    /// Why there is no solution (the first failure), or `None` when there is one.
    pub fn unreachable_reason(&self) -> Option<String> {
        if self.solutions.is_empty() {
            Some(self.failures.first().map_or_else(
                || "no branch produced a solution".to_owned(),
                ElbowFailure::describe,
            ))
        } else {
            None
        }
    }
}

fn apply(pose: &Pose, x: &Vector3<f64>) -> Vector3<f64> {
    pose.r * x + pose.p
}

fn pose_inverse(pose: &Pose) -> Pose {
    let rt = pose.r.transpose();
    Pose {
        r: rt,
        p: -(rt * pose.p),
    }
}

/// The free joints of a subproblem-2 step (`outer`, `inner`) when its solution is a continuum.
fn free_of_sp2(sp: &Subproblem2, outer: usize, inner: usize, free: &mut Vec<usize>) {
    if let Some([inner_step, outer_step]) = sp.steps.first()
        && matches!(sp.solutions, Solutions::Infinite(_))
    {
        if matches!(outer_step.solutions, Solutions::Infinite(_)) {
            free.push(outer);
        }
        if matches!(inner_step.solutions, Solutions::Infinite(_)) {
            free.push(inner);
        }
    }
}

const EQ_ELBOW: &str = "‖e^[ξ₃]θ₃ c₅ − c₀‖ = ‖g c₅ − c₀‖";
const EQ_SHOULDER: &str = "e^[ξ₁]θ₁ e^[ξ₂]θ₂ (e^[ξ₃]θ₃ c₅) = g c₅";
const EQ_WRIST: &str = "e^[ξ₄]θ₄ e^[ξ₅]θ₅ p₆ = (e^[ξ₁]θ₁ e^[ξ₂]θ₂ e^[ξ₃]θ₃)⁻¹ g p₆";
const EQ_ROLL: &str = "e^[ξ₆]θ₆ p = (e^[ξ₁]θ₁ ⋯ e^[ξ₅]θ₅)⁻¹ g p";

/// The closed-form inverse kinematics of an elbow manipulator (Paden's method, course notes
/// (4.7.5)–(4.7.11)), with `g = T_d M⁻¹` so that `e^{[ξ₁]θ₁}⋯e^{[ξ₆]θ₆} = g`:
///
/// 1. **Joint 3, subproblem 3.** The wrist axes meet at `c₅`, so `e^{[ξ₁]θ₁}e^{[ξ₂]θ₂}e^{[ξ₃]θ₃} c₅ = g c₅`;
///    joints 1 and 2 do not move `c₀`, so `‖e^{[ξ₃]θ₃} c₅ − c₀‖ = ‖g c₅ − c₀‖ = δ`.
/// 2. **Joints 1–2, subproblem 2** about the axes meeting at `c₀`:
///    `e^{[ξ₁]θ₁}e^{[ξ₂]θ₂} (e^{[ξ₃]θ₃} c₅) = g c₅`.
/// 3. **Joints 4–5, subproblem 2** about the axes meeting at `c₅`, applied to `p₆` on axis 6 (which
///    joint 6 does not move): `e^{[ξ₄]θ₄}e^{[ξ₅]θ₅} p₆ = (e^{[ξ₁]θ₁}e^{[ξ₂]θ₂}e^{[ξ₃]θ₃})⁻¹ g p₆`.
/// 4. **Joint 6, subproblem 1** on a point `p` off axis 6:
///    `e^{[ξ₆]θ₆} p = (e^{[ξ₁]θ₁}⋯e^{[ξ₅]θ₅})⁻¹ g p`.
///
/// Every branch is followed, giving up to 2 × 2 × 2 = 8 solutions, each with its steps
/// ([`ElbowSolution::steps`]). At a singular target a subproblem has a continuum of solutions: one
/// member is used (free joints at 0, listed in [`ElbowSolution::free_joints`]). An **unreachable
/// target is not an error**: the result has no solutions and [`ElbowIk::failures`] says which
/// subproblem failed and why ([`ElbowIk::unreachable_reason`]). Joint limits are not imposed; each
/// solution says whether it is within them.
///
/// # Errors
/// [`IkError::NotElbow`] from [`elbow_structure`]; [`IkError::NonFinite`] or
/// [`IkError::NotTransform`] for a target that is not (within [`TARGET_TOL`]) in SE(3).
pub fn elbow(robot: &Robot, target: &Matrix4<f64>) -> Result<ElbowIk, IkError> {
    let structure = elbow_structure(robot)?;
    let target = checked_transform(target, "the target")?;
    let g = target * se3::inverse(robot.home());
    let gp = Pose::from_matrix(&g);
    let (w, q, c0, c5) = (
        structure.omegas,
        structure.points,
        structure.c0,
        structure.c5,
    );
    let normal = (w[4] - w[5] * w[4].dot(&w[5])).normalize();
    let wrist_target = apply(&gp, &c5);
    let delta = (wrist_target - c0).norm();
    let mut solver = ElbowSolver {
        robot,
        w,
        c5,
        gp,
        target,
        axis6_point: c5 + w[5],
        off_axis6_point: c5 + normal,
        solutions: Vec::new(),
        failures: Vec::new(),
    };
    let elbow_sp = subproblem3(&w[2], &q[2], &c5, &c0, delta)?;
    if let Some(reason) = elbow_sp.solutions.infeasible() {
        solver.fail(3, vec![3], reason, Vec::new());
    }
    for (b3, &t3) in elbow_sp.solutions.values().iter().enumerate() {
        let e3 = Pose::exp(&robot.space_screw(2), t3);
        let shoulder = subproblem2(&w[0], &w[1], &c0, &apply(&e3, &c5), &wrist_target)?;
        if let Some(reason) = shoulder.solutions.infeasible() {
            solver.fail(2, vec![1, 2], reason, vec![(3, t3)]);
        }
        let mut free = Vec::new();
        if matches!(elbow_sp.solutions, Solutions::Infinite(_)) {
            free.push(3);
        }
        free_of_sp2(&shoulder, 1, 2, &mut free);
        for (b12, &[t1, t2]) in shoulder.solutions.values().iter().enumerate() {
            let e123 = Pose::exp(&robot.space_screw(0), t1)
                .compose(&Pose::exp(&robot.space_screw(1), t2))
                .compose(&e3);
            let steps = vec![
                ElbowStep {
                    joints: vec![3],
                    equation: EQ_ELBOW,
                    subproblem: SubproblemStep::Three(elbow_sp.clone()),
                    branch: b3,
                },
                ElbowStep {
                    joints: vec![1, 2],
                    equation: EQ_SHOULDER,
                    subproblem: SubproblemStep::Two(shoulder.clone()),
                    branch: b12,
                },
            ];
            solver.wrist_and_roll([t1, t2, t3], &e123, &steps, &free)?;
        }
    }
    let ElbowSolver {
        axis6_point,
        off_axis6_point,
        solutions,
        failures,
        ..
    } = solver;
    Ok(ElbowIk {
        structure,
        target,
        g,
        wrist_target,
        delta,
        axis6_point,
        off_axis6_point,
        solutions,
        failures,
    })
}

/// The state shared by the branches of [`elbow`].
struct ElbowSolver<'a> {
    robot: &'a Robot,
    w: [Vector3<f64>; 6],
    c5: Vector3<f64>,
    gp: Pose,
    target: Matrix4<f64>,
    axis6_point: Vector3<f64>,
    off_axis6_point: Vector3<f64>,
    solutions: Vec<ElbowSolution>,
    failures: Vec<ElbowFailure>,
}

impl ElbowSolver<'_> {
    fn fail(
        &mut self,
        subproblem: u8,
        joints: Vec<usize>,
        reason: Infeasible,
        known: Vec<(usize, f64)>,
    ) {
        self.failures.push(ElbowFailure {
            subproblem,
            joints,
            reason,
            known,
        });
    }

    /// Steps 3 and 4 of [`elbow`] once `θ₁, θ₂, θ₃` are fixed (`e123 = e^{[S₁]θ₁}e^{[S₂]θ₂}e^{[S₃]θ₃}`).
    fn wrist_and_roll(
        &mut self,
        [t1, t2, t3]: [f64; 3],
        e123: &Pose,
        steps: &[ElbowStep],
        free: &[usize],
    ) -> Result<(), IkError> {
        let (w, c5, p6, off) = (self.w, self.c5, self.axis6_point, self.off_axis6_point);
        let screw = |i: usize| self.robot.space_screw(i);
        let rest = pose_inverse(e123).compose(&self.gp);
        let wrist = subproblem2(&w[3], &w[4], &c5, &p6, &apply(&rest, &p6))?;
        if let Some(reason) = wrist.solutions.infeasible() {
            self.fail(2, vec![4, 5], reason, vec![(1, t1), (2, t2), (3, t3)]);
        }
        for (b45, &[t4, t5]) in wrist.solutions.values().iter().enumerate() {
            let e5 = e123
                .compose(&Pose::exp(&screw(3), t4))
                .compose(&Pose::exp(&screw(4), t5));
            let rest = pose_inverse(&e5).compose(&self.gp);
            let roll = subproblem1(&w[5], &c5, &off, &apply(&rest, &off))?;
            if let Some(reason) = roll.solutions.infeasible() {
                let known = vec![(1, t1), (2, t2), (3, t3), (4, t4), (5, t5)];
                self.fail(1, vec![6], reason, known);
            }
            for &t6 in &roll.solutions.values() {
                let theta = DVector::from_iterator(
                    6,
                    [t1, t2, t3, t4, t5, t6].iter().map(|&t| wrap_to_pi(t)),
                );
                let mut free_joints = free.to_vec();
                free_of_sp2(&wrist, 4, 5, &mut free_joints);
                if matches!(roll.solutions, Solutions::Infinite(_)) {
                    free_joints.push(6);
                }
                free_joints.sort_unstable();
                let reached = poe_space(self.robot.home(), self.robot.space_screws(), &theta);
                let mut all_steps = steps.to_vec();
                all_steps.push(ElbowStep {
                    joints: vec![4, 5],
                    equation: EQ_WRIST,
                    subproblem: SubproblemStep::Two(wrist.clone()),
                    branch: b45,
                });
                all_steps.push(ElbowStep {
                    joints: vec![6],
                    equation: EQ_ROLL,
                    subproblem: SubproblemStep::One(roll.clone()),
                    branch: 0,
                });
                self.solutions.push(ElbowSolution {
                    within_limits: self.robot.within_limits(&theta),
                    theta,
                    steps: all_steps,
                    free_joints,
                    residual: (reached - self.target).norm(),
                });
            }
        }
        Ok(())
    }
}

// ---------------------------------------------------------------------------------------------
// Numerical inverse kinematics
// ---------------------------------------------------------------------------------------------

/// The pseudo-inverse `J⁺ = V Σ⁺ Uᵀ` from the SVD `J = U Σ Vᵀ`, where `Σ⁺` inverts the singular
/// values `σᵢ > rcond · σ_max` and sets the others to zero. A rank-deficient (even zero) matrix gives
/// a finite `J⁺`, never `NaN`; `J⁺J` is then the projection onto the row space that is kept.
///
/// # Errors
/// [`IkError::NonFinite`] for a non-finite entry, [`IkError::BadOption`] for a negative or
/// non-finite `rcond`, [`IkError::Dimension`] for more than [`MAX_JACOBIAN_DIM`] rows or columns,
/// [`IkError::SvdFailed`] if the SVD does not converge.
///
/// ```
/// use nalgebra::DMatrix;
/// use rbot_core::ik::pseudo_inverse;
/// // A rank-1 matrix: [[1, 2], [2, 4]]⁺ = [[1, 2], [2, 4]] / 25.
/// let j = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 2.0, 4.0]);
/// let p = pseudo_inverse(&j, 1e-12).unwrap();
/// assert!((p - &j / 25.0).norm() < 1e-14);
/// assert_eq!(pseudo_inverse(&DMatrix::zeros(6, 3), 1e-12).unwrap(), DMatrix::zeros(3, 6));
/// ```
pub fn pseudo_inverse(j: &DMatrix<f64>, rcond: f64) -> Result<DMatrix<f64>, IkError> {
    if !(rcond.is_finite() && rcond >= 0.0) {
        return Err(IkError::BadOption(format!(
            "the pseudo-inverse tolerance must be a finite number ≥ 0, got {rcond}"
        )));
    }
    check_finite("the matrix", j.iter())?;
    let (m, n) = j.shape();
    if m > MAX_JACOBIAN_DIM || n > MAX_JACOBIAN_DIM {
        return Err(IkError::Dimension(format!(
            "a {m} × {n} matrix is larger than the {MAX_JACOBIAN_DIM} × {MAX_JACOBIAN_DIM} accepted"
        )));
    }
    if m == 0 || n == 0 {
        return Ok(DMatrix::zeros(n, m));
    }
    let svd = SVD::try_new(j.clone(), true, true, f64::EPSILON, SVD_MAX_ITERATIONS)
        .ok_or(IkError::SvdFailed)?;
    let (Some(u), Some(v_t)) = (svd.u, svd.v_t) else {
        return Err(IkError::SvdFailed);
    };
    let sigma_max = svd.singular_values.iter().copied().fold(0.0, f64::max);
    let cutoff = rcond * sigma_max;
    let mut out = DMatrix::zeros(n, m);
    for (i, &sigma) in svd.singular_values.iter().enumerate() {
        if sigma > cutoff && sigma > 0.0 {
            out += v_t.row(i).transpose() * u.column(i).transpose() / sigma;
        }
    }
    Ok(out)
}

/// The damped least-squares step `Δθ = Jᵀ(J Jᵀ + λ² I)⁻¹ V`, evaluated through the SVD of `J` as
/// `Σᵢ σᵢ/(σᵢ² + λ²) vᵢ uᵢᵀ V` (the same value, finite for every `J` when `λ > 0`).
fn dls_step(j: &DMatrix<f64>, twist: &DVector<f64>, damping: f64) -> Result<DVector<f64>, IkError> {
    let n = j.ncols();
    if n == 0 {
        return Ok(DVector::zeros(0));
    }
    let svd = SVD::try_new(j.clone(), true, true, f64::EPSILON, SVD_MAX_ITERATIONS)
        .ok_or(IkError::SvdFailed)?;
    let (Some(u), Some(v_t)) = (svd.u, svd.v_t) else {
        return Err(IkError::SvdFailed);
    };
    let mut step = DVector::zeros(n);
    let l2 = damping * damping;
    for (i, &sigma) in svd.singular_values.iter().enumerate() {
        let weight = sigma / (sigma * sigma + l2);
        if weight > 0.0 {
            step += v_t.row(i).transpose() * (u.column(i).dot(twist) * weight);
        }
    }
    Ok(step)
}

/// The frame of the error twist and Jacobian of the numerical solvers.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum ErrorFrame {
    /// `V_b = log(T_sb⁻¹ T_sd)` with the body Jacobian `J_b` (MR's `IKinBody`).
    #[default]
    Body,
    /// `V_s = Ad_{T_sb} V_b` with the space Jacobian `J_s` (MR's `IKinSpace`).
    Space,
}

/// The body error twist `V_b = log(T_sb⁻¹ T_sd)` (as a vector `[ω_b; v_b]`): the twist that, followed
/// for unit time in the current tool frame, takes `T_sb` to `T_sd`.
pub fn body_error_twist(t_sb: &Matrix4<f64>, t_sd: &Matrix4<f64>) -> Vector6<f64> {
    se3::log(&(se3::inverse(t_sb) * t_sd))
}

/// The space error twist `V_s = Ad_{T_sb} V_b = Ad_{T_sb} log(T_sb⁻¹ T_sd)`, the same motion seen in
/// the space frame.
pub fn space_error_twist(t_sb: &Matrix4<f64>, t_sd: &Matrix4<f64>) -> Vector6<f64> {
    Pose::from_matrix(t_sb).adjoint_apply(&body_error_twist(t_sb, t_sd))
}

/// Options shared by the numerical solvers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkOptions {
    /// `ε_ω`: converged when `‖ω‖ ≤ eomg` (radians) …
    pub eomg: f64,
    /// `ε_v`: … and `‖v‖ ≤ ev` (metres), for the error twist `[ω; v]`.
    pub ev: f64,
    /// The most steps taken (at most [`MAX_IK_ITERATIONS`]).
    pub max_iterations: usize,
    /// The frame of the error twist and Jacobian.
    pub frame: ErrorFrame,
    /// Relative tolerance of the pseudo-inverse (Newton–Raphson): singular values
    /// `≤ rcond · σ_max` are treated as zero.
    pub rcond: f64,
    /// Stop as [`StopReason::Stalled`] when a step changes `θ` by less than this (`‖Δθ‖`).
    pub stall_step: f64,
}

impl Default for IkOptions {
    /// `ε_ω = ε_v = 10⁻⁶`, 100 iterations, body frame, `rcond = 10⁻¹⁰`, stall below `10⁻¹²`.
    fn default() -> Self {
        Self {
            eomg: 1e-6,
            ev: 1e-6,
            max_iterations: 100,
            frame: ErrorFrame::Body,
            rcond: 1e-10,
            stall_step: 1e-12,
        }
    }
}

impl IkOptions {
    fn check(&self) -> Result<(), IkError> {
        let nonneg = |x: f64| x.is_finite() && x >= 0.0;
        if !(nonneg(self.eomg) && nonneg(self.ev)) {
            return Err(IkError::BadOption(format!(
                "the tolerances must be finite numbers ≥ 0, got eomg = {} and ev = {}",
                self.eomg, self.ev
            )));
        }
        if self.max_iterations > MAX_IK_ITERATIONS {
            return Err(IkError::BadOption(format!(
                "at most {MAX_IK_ITERATIONS} iterations, got {}",
                self.max_iterations
            )));
        }
        if !(nonneg(self.rcond) && nonneg(self.stall_step)) {
            return Err(IkError::BadOption(format!(
                "rcond and stall_step must be finite numbers ≥ 0, got {} and {}",
                self.rcond, self.stall_step
            )));
        }
        Ok(())
    }
}

/// Options of damped least squares ([`damped_least_squares`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DlsOptions {
    /// The damping `λ > 0` in `Δθ = Jᵀ(J Jᵀ + λ² I)⁻¹ V`.
    pub damping: f64,
    /// If set, a step longer than this (`‖Δθ‖`) is scaled down to this length.
    pub max_step: Option<f64>,
    /// Clamp `θ` into the joint limits after every step.
    pub clamp_to_limits: bool,
}

impl Default for DlsOptions {
    /// `λ = 0.01`, steps of at most 0.5, clamped to the limits.
    fn default() -> Self {
        Self {
            damping: 0.01,
            max_step: Some(0.5),
            clamp_to_limits: true,
        }
    }
}

impl DlsOptions {
    fn check(&self) -> Result<(), IkError> {
        if !(self.damping.is_finite() && self.damping > 0.0) {
            return Err(IkError::BadOption(format!(
                "the damping λ must be a finite number > 0, got {}",
                self.damping
            )));
        }
        if let Some(s) = self.max_step
            && !(s.is_finite() && s > 0.0)
        {
            return Err(IkError::BadOption(format!(
                "the step limit must be a finite number > 0, got {s}"
            )));
        }
        Ok(())
    }
}

/// One iterate of a numerical solver, for stepping through the iteration.
#[derive(Clone, Debug, PartialEq)]
pub struct IkIterate {
    /// The joint values `θᵏ`.
    pub theta: DVector<f64>,
    /// The error twist `[ω; v]` at `θᵏ` (`V_b` or `V_s`, see [`ErrorFrame`]).
    pub error_twist: Vector6<f64>,
    /// `‖ω‖`, radians.
    pub error_angular: f64,
    /// `‖v‖`, metres.
    pub error_linear: f64,
    /// The step `Δθ = θᵏ⁺¹ − θᵏ` taken from here (after clamping and step limiting). The last
    /// iterate's step is zero, except when the run [`StopReason::Stalled`], where it is the
    /// negligible step that was not taken.
    pub step: DVector<f64>,
}

/// Why a numerical solver stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum StopReason {
    /// `‖ω‖ ≤ ε_ω` and `‖v‖ ≤ ε_v`.
    Converged,
    /// The iteration cap was reached.
    MaxIterations,
    /// A step changed `θ` by less than [`IkOptions::stall_step`] without converging: the error lies
    /// (almost) outside the range of `J` — a singular configuration, a target out of reach, or joints
    /// held at their limits.
    Stalled,
    /// A value became non-finite (or an SVD failed); the last finite iterate is kept.
    NonFinite,
}

/// The record of one numerical run.
#[derive(Clone, Debug, PartialEq)]
pub struct IkRun {
    /// Every iterate, the start first, the final one last.
    pub iterates: Vec<IkIterate>,
    /// Whether the tolerances were met.
    pub converged: bool,
    /// Why it stopped.
    pub stop: StopReason,
    /// The final joint values (the last iterate's).
    pub theta: DVector<f64>,
    /// The frame of the error twists.
    pub frame: ErrorFrame,
}

impl IkRun {
    /// The number of steps taken (iterates after the start).
    pub fn iterations(&self) -> usize {
        self.iterates.len().saturating_sub(1)
    }

    /// The final iterate.
    pub fn last(&self) -> Option<&IkIterate> {
        self.iterates.last()
    }
}

/// The forward kinematics, error twist and Jacobian of a chain in one frame.
struct Chain<'a> {
    frame: ErrorFrame,
    screws: &'a Matrix6xX<f64>,
    home: &'a Matrix4<f64>,
}

impl Chain<'_> {
    /// The error twist at `θ`, leaving the joints' exponentials in `exps` for [`Self::jacobian`].
    fn error(
        &self,
        theta: &DVector<f64>,
        target: &Matrix4<f64>,
        exps: &mut ChainExps,
    ) -> Vector6<f64> {
        exps.evaluate(self.screws, theta);
        match self.frame {
            ErrorFrame::Body => body_error_twist(&exps.fk_body(self.home), target),
            ErrorFrame::Space => space_error_twist(&exps.fk_space(self.home), target),
        }
    }

    /// The Jacobian at the `θ` of the last [`Self::error`], into `j`.
    fn jacobian(&self, exps: &ChainExps, j: &mut Matrix6xX<f64>) {
        match self.frame {
            ErrorFrame::Body => exps.body_jacobian_into(self.screws, j),
            ErrorFrame::Space => exps.space_jacobian_into(self.screws, j),
        }
    }
}

/// The Newton step `Δθ = J⁺ V` for a `6 × n` Jacobian, with the value of [`pseudo_inverse`] at
/// tolerance `rcond` but without an SVD where none is needed:
///
/// - `n = 6`: `Δθ = J⁻¹ V` by LU when `|det J| / ‖J‖_F⁶ > rcond`. That bound implies
///   `σ_min/σ_max > rcond` (since `σ_max ≤ ‖J‖_F` and `σ_min ≥ |det J| / σ_max⁵`), so no singular value
///   would be cut and `J⁺ = J⁻¹`.
/// - `n > 6`: `Δθ = Jᵀ (J Jᵀ)⁻¹ V` by Cholesky when `det(J Jᵀ) / ‖J Jᵀ‖_F⁶ > max(rcond², 10⁻¹²)`
///   (the singular values of `J Jᵀ` are `σᵢ²`): `J` has full row rank with no cut, and this is
///   `J⁺ V`. The floor matters: forming `J Jᵀ` squares the condition number, and its rounding
///   (≈ ε‖J Jᵀ‖) could otherwise make a numerically singular `J` look invertible.
/// - otherwise (fewer joints, or close to a singularity) the SVD of [`pseudo_inverse`].
fn newton_step(j: &Matrix6xX<f64>, v: &Vector6<f64>, rcond: f64) -> Result<DVector<f64>, IkError> {
    let n = j.ncols();
    let finite = |x: &[f64]| x.iter().all(|e| e.is_finite());
    if n == 6 {
        let a = Matrix6::from_column_slice(j.as_slice());
        let fro = a.norm();
        let lu = a.lu();
        if fro > 0.0
            && lu.determinant().abs() / fro.powi(6) > rcond
            && let Some(x) = lu.solve(v).filter(|x| finite(x.as_slice()))
        {
            return Ok(DVector::from_column_slice(x.as_slice()));
        }
    } else if n > 6 {
        let jjt: Matrix6<f64> = j * j.transpose();
        let fro = jjt.norm();
        if fro > 0.0
            && let Some(ch) = jjt.cholesky()
            && ch.determinant() / fro.powi(6) > (rcond * rcond).max(1e-12)
        {
            let x = j.transpose() * ch.solve(v);
            if finite(x.as_slice()) {
                return Ok(x);
            }
        }
    }
    let jd = DMatrix::from_column_slice(6, n, j.as_slice());
    pseudo_inverse(&jd, rcond).map(|p| p * DVector::from_column_slice(v.as_slice()))
}

/// How a step is computed.
enum Update<'a> {
    Newton,
    Dls(DlsOptions, &'a Robot),
}

fn run(
    chain: &Chain<'_>,
    target: &Matrix4<f64>,
    theta0: &DVector<f64>,
    options: &IkOptions,
    update: &Update<'_>,
) -> IkRun {
    let n = theta0.len();
    let mut theta = theta0.clone();
    let mut iterates = Vec::with_capacity(options.max_iterations.min(256) + 1);
    let finish = |iterates: Vec<IkIterate>, theta: DVector<f64>, stop: StopReason| IkRun {
        iterates,
        converged: stop == StopReason::Converged,
        stop,
        theta,
        frame: chain.frame,
    };
    let mut k = 0;
    let mut exps = ChainExps::default();
    let mut j = Matrix6xX::zeros(n);
    loop {
        let twist = chain.error(&theta, target, &mut exps);
        let error_angular = se3::angular(&twist).norm();
        let error_linear = se3::linear(&twist).norm();
        let mut iterate = IkIterate {
            theta: theta.clone(),
            error_twist: twist,
            error_angular,
            error_linear,
            step: DVector::zeros(n),
        };
        let stop = if !(error_angular.is_finite() && error_linear.is_finite()) {
            Some(StopReason::NonFinite)
        } else if error_angular <= options.eomg && error_linear <= options.ev {
            Some(StopReason::Converged)
        } else if k >= options.max_iterations {
            Some(StopReason::MaxIterations)
        } else {
            None
        };
        if let Some(stop) = stop {
            iterates.push(iterate);
            return finish(iterates, theta, stop);
        }
        chain.jacobian(&exps, &mut j);
        let raw = match update {
            Update::Newton => newton_step(&j, &twist, options.rcond),
            Update::Dls(dls, _) => dls_step(
                &DMatrix::from_column_slice(6, j.ncols(), j.as_slice()),
                &DVector::from_column_slice(twist.as_slice()),
                dls.damping,
            ),
        };
        let Ok(mut raw) = raw else {
            iterates.push(iterate);
            return finish(iterates, theta, StopReason::NonFinite);
        };
        let mut next = match update {
            Update::Newton => &theta + &raw,
            Update::Dls(dls, robot) => {
                if let Some(limit) = dls.max_step {
                    let len = raw.norm();
                    if len > limit {
                        raw *= limit / len;
                    }
                }
                let next = &theta + &raw;
                if dls.clamp_to_limits {
                    robot.clamp_to_limits(&next)
                } else {
                    next
                }
            }
        };
        if !next.iter().all(|x| x.is_finite()) {
            iterates.push(iterate);
            return finish(iterates, theta, StopReason::NonFinite);
        }
        let applied = &next - &theta;
        let stalled = applied.norm() < options.stall_step;
        iterate.step = applied;
        iterates.push(iterate);
        if stalled {
            return finish(iterates, theta, StopReason::Stalled);
        }
        std::mem::swap(&mut theta, &mut next);
        k += 1;
    }
}

/// Newton–Raphson on a screw list (MR's `IKinBody` / `IKinSpace` with options): `screws` are the
/// body screw axes `Bᵢ` for [`ErrorFrame::Body`] (`T(θ) = M e^{[B₁]θ₁}⋯`) and the space screw axes
/// `Sᵢ` for [`ErrorFrame::Space`] (`T(θ) = e^{[S₁]θ₁}⋯ M`). Each step is
///
/// ```text
/// body:   V_b = log(T_sb(θ)⁻¹ T_sd),        θ ← θ + J_b(θ)⁺ V_b,
/// space:  V_s = Ad_{T_sb(θ)} V_b,           θ ← θ + J_s(θ)⁺ V_s,
/// ```
///
/// until `‖ω‖ ≤ ε_ω` and `‖v‖ ≤ ε_v` for the error twist `[ω; v]`, at most
/// [`IkOptions::max_iterations`] steps. The target is projected onto SE(3) first.
///
/// # Errors
/// [`IkError::Dimension`] when `θ₀` does not have one entry per screw, [`IkError::NonFinite`],
/// [`IkError::NotTransform`] (`M` or `T_sd` more than [`TARGET_TOL`] from SE(3)),
/// [`IkError::BadOption`].
pub fn newton_raphson_screws(
    screws: &Matrix6xX<f64>,
    home: &Matrix4<f64>,
    target: &Matrix4<f64>,
    theta0: &DVector<f64>,
    options: &IkOptions,
) -> Result<IkRun, IkError> {
    options.check()?;
    check_finite("the screw axes", screws.iter())?;
    check_finite("the initial guess θ₀", theta0.iter())?;
    if theta0.len() != screws.ncols() {
        return Err(IkError::Dimension(format!(
            "{} screw axes but {} joint values in θ₀",
            screws.ncols(),
            theta0.len()
        )));
    }
    if screws.ncols() > MAX_JACOBIAN_DIM {
        return Err(IkError::Dimension(format!(
            "at most {MAX_JACOBIAN_DIM} joints, got {}",
            screws.ncols()
        )));
    }
    let home = checked_transform(home, "the home pose M")?;
    let target = checked_transform(target, "the target")?;
    let chain = Chain {
        frame: options.frame,
        screws,
        home: &home,
    };
    Ok(run(&chain, &target, theta0, options, &Update::Newton))
}

fn robot_chain(robot: &Robot, frame: ErrorFrame) -> Chain<'_> {
    Chain {
        frame,
        screws: match frame {
            ErrorFrame::Body => robot.body_screws(),
            ErrorFrame::Space => robot.space_screws(),
        },
        home: robot.home(),
    }
}

/// Newton–Raphson inverse kinematics of a robot from `θ₀` (Modern Robotics §6.2): in the body
/// frame `V_b = log(T_sb⁻¹ T_sd)`, `θ ← θ + J_b⁺ V_b`; in the space frame `V_s = Ad_{T_sb} V_b`,
/// `θ ← θ + J_s⁺ V_s` ([`IkOptions::frame`]); `J⁺` is [`pseudo_inverse`] with
/// [`IkOptions::rcond`]. Stops when `‖ω‖ ≤ ε_ω` and `‖v‖ ≤ ε_v`, after
/// [`IkOptions::max_iterations`] steps, when a step is negligible ([`StopReason::Stalled`]) or a
/// value is not finite. Joint limits are ignored (see [`damped_least_squares`]). Every iterate is
/// returned.
///
/// # Errors
/// [`IkError::Robot`] for a bad `θ₀`, [`IkError::NotTransform`] / [`IkError::NonFinite`] for a bad
/// target, [`IkError::BadOption`].
///
/// ```
/// use nalgebra::{DVector, Matrix4, Vector3};
/// use rbot_core::ik::{newton_raphson, IkOptions};
/// use rbot_core::kinematics::fk_space;
/// use rbot_core::robot::{JointKind, Robot};
/// // Modern Robotics Example 6.1: a 2R arm with unit links, the tool at (2, 0, 0) at home.
/// let mut m = Matrix4::identity();
/// m[(0, 3)] = 2.0;
/// let arm = Robot::from_axes("2R", &[
///     (JointKind::Revolute, Vector3::z(), Vector3::zeros()),
///     (JointKind::Revolute, Vector3::z(), Vector3::x()),
/// ], m).unwrap();
/// let target = fk_space(&arm, &DVector::from_vec(vec![0.5, 1.5])).unwrap();
/// let run = newton_raphson(&arm, &target, &DVector::from_vec(vec![0.0, 0.6]), &IkOptions::default()).unwrap();
/// assert!(run.converged);
/// assert!((&run.theta - DVector::from_vec(vec![0.5, 1.5])).norm() < 1e-6);
/// ```
pub fn newton_raphson(
    robot: &Robot,
    target: &Matrix4<f64>,
    theta0: &DVector<f64>,
    options: &IkOptions,
) -> Result<IkRun, IkError> {
    options.check()?;
    robot.check_configuration(theta0)?;
    let target = checked_transform(target, "the target")?;
    Ok(run(
        &robot_chain(robot, options.frame),
        &target,
        theta0,
        options,
        &Update::Newton,
    ))
}

/// Damped least squares with joint limits: from `θ₀`, repeatedly
///
/// ```text
/// Δθ = Jᵀ (J Jᵀ + λ² I)⁻¹ V,    Δθ ← Δθ · min(1, s_max/‖Δθ‖),    θ ← clamp(θ + Δθ, limits),
/// ```
///
/// with the error twist `V` and Jacobian `J` in [`IkOptions::frame`] (as in [`newton_raphson`]).
/// The damping keeps steps bounded near singularities (where Newton–Raphson's `J⁺` explodes) at the
/// cost of slower, linear convergence; the step limit `s_max` and the clamping are optional
/// ([`DlsOptions`]). The stopping rules are those of [`newton_raphson`]; a run pressed against a
/// limit stops as [`StopReason::Stalled`].
///
/// # Errors
/// As [`newton_raphson`], and [`IkError::BadOption`] for `λ ≤ 0` or a bad step limit.
pub fn damped_least_squares(
    robot: &Robot,
    target: &Matrix4<f64>,
    theta0: &DVector<f64>,
    options: &IkOptions,
    dls: &DlsOptions,
) -> Result<IkRun, IkError> {
    options.check()?;
    dls.check()?;
    robot.check_configuration(theta0)?;
    let target = checked_transform(target, "the target")?;
    Ok(run(
        &robot_chain(robot, options.frame),
        &target,
        theta0,
        options,
        &Update::Dls(*dls, robot),
    ))
}

/// The numerical method used by [`solve_with_restarts`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum IkMethod {
    /// [`newton_raphson`].
    NewtonRaphson,
    /// [`damped_least_squares`] with these options.
    DampedLeastSquares(DlsOptions),
}

/// How [`solve_with_restarts`] restarts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RestartOptions {
    /// Random starts tried after `θ₀` (at most [`MAX_RESTARTS`]).
    pub restarts: usize,
    /// Seed of the deterministic generator of the starts (SplitMix64).
    pub seed: u64,
    /// Accept only solutions within the joint limits (after revolute joints are shifted by whole
    /// turns into their limits where possible).
    pub within_limits: bool,
}

impl Default for RestartOptions {
    /// 20 restarts, seed 1, limits respected.
    fn default() -> Self {
        Self {
            restarts: 20,
            seed: 1,
            within_limits: true,
        }
    }
}

/// A summary of one attempt of [`solve_with_restarts`].
#[derive(Clone, Debug, PartialEq)]
pub struct Attempt {
    /// Where it started.
    pub start: DVector<f64>,
    /// Why it stopped.
    pub stop: StopReason,
    /// Steps taken.
    pub iterations: usize,
    /// Final `‖ω‖`.
    pub error_angular: f64,
    /// Final `‖v‖`.
    pub error_linear: f64,
    /// Whether its result was accepted (converged, and within limits if asked).
    pub accepted: bool,
}

/// The result of [`solve_with_restarts`].
#[derive(Clone, Debug, PartialEq)]
pub struct RestartResult {
    /// The accepted joint values (revolute joints wrapped, see [`normalize_angles`]), or `None` when
    /// no attempt succeeded.
    pub solution: Option<DVector<f64>>,
    /// The accepted run, or else the run that ended closest to the target (smallest `‖ω‖ + ‖v‖`).
    pub best: IkRun,
    /// Every attempt in order: `θ₀` first, then the random starts.
    pub attempts: Vec<Attempt>,
}

/// `θ` with every revolute joint shifted by a whole number of turns: into its limits `[lo, hi]` when
/// some shift lands there (the smallest such value, `lo + (θ − lo) mod 2π`), else to `(−π, π]`.
/// Prismatic joints are unchanged. The tool pose is the same.
pub fn normalize_angles(robot: &Robot, theta: &DVector<f64>) -> DVector<f64> {
    let tau = std::f64::consts::TAU;
    DVector::from_iterator(
        theta.len(),
        theta.iter().enumerate().map(|(i, &x)| {
            let Some(joint) = robot.joints().get(i) else {
                return x;
            };
            if joint.kind != JointKind::Revolute {
                return x;
            }
            match joint.limits {
                Some((lo, hi)) => {
                    let shifted = lo + (x - lo).rem_euclid(tau);
                    if shifted <= hi {
                        shifted
                    } else if (lo..=hi).contains(&x) {
                        x
                    } else {
                        wrap_to_pi(x)
                    }
                }
                None => wrap_to_pi(x),
            }
        }),
    )
}

/// Numerical inverse kinematics with restarts: runs `method` from `θ₀`, then from up to
/// `restarts.restarts` random configurations drawn uniformly in each joint's
/// [`Robot::slider_range`] by a SplitMix64 generator seeded with `restarts.seed` (so the same call
/// always gives the same result), and stops at the first run that converges (within the limits when
/// [`RestartOptions::within_limits`]). Total work is bounded by
/// `(restarts + 1) · max_iterations` steps.
///
/// # Errors
/// As [`newton_raphson`] / [`damped_least_squares`], and [`IkError::BadOption`] for more than
/// [`MAX_RESTARTS`] restarts.
pub fn solve_with_restarts(
    robot: &Robot,
    target: &Matrix4<f64>,
    theta0: &DVector<f64>,
    options: &IkOptions,
    method: &IkMethod,
    restarts: &RestartOptions,
) -> Result<RestartResult, IkError> {
    if restarts.restarts > MAX_RESTARTS {
        return Err(IkError::BadOption(format!(
            "at most {MAX_RESTARTS} restarts, got {}",
            restarts.restarts
        )));
    }
    let solve = |start: &DVector<f64>| match method {
        IkMethod::NewtonRaphson => newton_raphson(robot, target, start, options),
        IkMethod::DampedLeastSquares(dls) => {
            damped_least_squares(robot, target, start, options, dls)
        }
    };
    let mut rng = SplitMix64::new(restarts.seed);
    let mut attempts = Vec::new();
    let mut best: Option<(f64, IkRun)> = None;
    let mut start = theta0.clone();
    for attempt in 0..=restarts.restarts {
        if attempt > 0 {
            start = DVector::from_iterator(
                robot.dof(),
                (0..robot.dof()).map(|i| {
                    let (lo, hi) = robot.slider_range(i);
                    lo + (hi - lo) * rng.unit()
                }),
            );
        }
        let run = solve(&start)?;
        let solution = normalize_angles(robot, &run.theta);
        let accepted = run.converged && (!restarts.within_limits || robot.within_limits(&solution));
        let (ew, ev) = run.last().map_or((f64::INFINITY, f64::INFINITY), |it| {
            (it.error_angular, it.error_linear)
        });
        attempts.push(Attempt {
            start: start.clone(),
            stop: run.stop,
            iterations: run.iterations(),
            error_angular: ew,
            error_linear: ev,
            accepted,
        });
        if accepted {
            return Ok(RestartResult {
                solution: Some(solution),
                best: run,
                attempts,
            });
        }
        let score = ew + ev;
        if best.as_ref().is_none_or(|(s, _)| score < *s) {
            best = Some((score, run));
        }
    }
    let Some((_, best)) = best else {
        return Err(IkError::BadOption("no attempt was made".to_owned()));
    };
    Ok(RestartResult {
        solution: None,
        best,
        attempts,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    fn matrix(n: usize, seed: u64) -> Matrix6xX<f64> {
        let mut rng = SplitMix64::new(seed);
        Matrix6xX::from_fn(n, |_, _| 2.0 * rng.unit() - 1.0)
    }

    fn reference(j: &Matrix6xX<f64>, v: &Vector6<f64>, rcond: f64) -> DVector<f64> {
        let jd = DMatrix::from_column_slice(6, j.ncols(), j.as_slice());
        pseudo_inverse(&jd, rcond).expect("finite input") * DVector::from_column_slice(v.as_slice())
    }

    #[test]
    fn the_fast_newton_step_is_the_pseudo_inverse_step() {
        let v = Vector6::new(0.3, -0.2, 0.5, 0.1, 0.7, -0.4);
        for seed in 0..50 {
            for n in [3, 6, 7, 9] {
                let j = matrix(n, seed);
                let fast = newton_step(&j, &v, 1e-10).expect("finite input");
                let slow = reference(&j, &v, 1e-10);
                assert!(
                    (&fast - &slow).norm() <= 1e-8 * (1.0 + slow.norm()),
                    "n = {n}, seed {seed}: {fast} vs {slow}"
                );
            }
        }
    }

    #[test]
    fn near_a_singularity_the_step_is_the_truncated_pseudo_inverse() {
        let v = Vector6::new(0.3, -0.2, 0.5, 0.1, 0.7, -0.4);
        for n in [6, 7] {
            let mut j = matrix(n, 7);
            // Make the last row a combination of the others (rank 5) plus a 1e-13 perturbation,
            // below rcond = 1e-10: the pseudo-inverse cuts that direction and the step stays bounded.
            for c in 0..n {
                j[(5, c)] = j[(0, c)] - 2.0 * j[(3, c)] + 1e-13 * (c as f64);
            }
            let fast = newton_step(&j, &v, 1e-10).expect("finite input");
            let slow = reference(&j, &v, 1e-10);
            assert!(
                (&fast - &slow).norm() <= 1e-8 * (1.0 + slow.norm()),
                "n = {n}: {fast} vs {slow}"
            );
            assert!(
                fast.norm() < 1e3,
                "the cut direction does not blow up the step: {fast}"
            );
        }
    }
}

#[cfg(test)]
mod chain_exps_tests {
    use crate::kinematics::{ChainExps, body_jacobian, poe_body, poe_space, space_jacobian};
    use crate::robot::presets::Preset;
    use nalgebra::{DVector, Matrix6xX};
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn shared_exponentials_give_the_same_pose_and_jacobians() {
        let mut exps = ChainExps::default();
        let mut j = Matrix6xX::zeros(0);
        for preset in Preset::ALL {
            let robot = preset.robot();
            let n = robot.dof();
            let theta = DVector::from_fn(n, |i, _| 0.3 + 0.4 * (i as f64).sin());
            exps.evaluate(robot.space_screws(), &theta);
            let t = poe_space(robot.home(), robot.space_screws(), &theta);
            assert!(
                (exps.fk_space(robot.home()) - t).norm() < 1e-12,
                "{}",
                preset.id()
            );
            exps.space_jacobian_into(robot.space_screws(), &mut j);
            assert!((&j - space_jacobian(robot.space_screws(), &theta)).norm() < 1e-12);
            exps.evaluate(robot.body_screws(), &theta);
            let tb = poe_body(robot.home(), robot.body_screws(), &theta);
            assert!(
                (exps.fk_body(robot.home()) - tb).norm() < 1e-12,
                "{}",
                preset.id()
            );
            exps.body_jacobian_into(robot.body_screws(), &mut j);
            assert!((&j - body_jacobian(robot.body_screws(), &theta)).norm() < 1e-12);
        }
    }
}
