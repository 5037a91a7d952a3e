//! Forward kinematics and Jacobians: planar arms (below) and spatial serial chains by the product of
//! exponentials ([`serial`], re-exported here: [`fk_space`], [`jacobian_space`], [`chain_state`] …).
//!
//! ## Planar serial arms
//! A planar arm with revolute joints has link lengths `l₁ … lₙ` and joint angles `θ₁ … θₙ`; joint `i`
//! turns link `i` relative to link `i − 1` (link 0 is the base, whose `x` axis is the reference).
//! With the absolute link angles `φᵢ = θ₁ + … + θᵢ` the tip is
//!
//! ```text
//! x = Σᵢ lᵢ cos φᵢ,    y = Σᵢ lᵢ sin φᵢ,    φ = φₙ
//! ```
//!
//! and, because `θⱼ` moves every link from `j` outwards, column `j` of the `2 × n` Jacobian of `(x, y)` is
//!
//! ```text
//! ∂x/∂θⱼ = −Σ_{i ≥ j} lᵢ sin φᵢ,    ∂y/∂θⱼ = Σ_{i ≥ j} lᵢ cos φᵢ.
//! ```
//!
//! For two links that is `J = [[−l₁s₁ − l₂s₁₂, −l₂s₁₂], [l₁c₁ + l₂c₁₂, l₂c₁₂]]`. The course notes'
//! (4.5.1a) and (4.5.3) have mistakes here; [`crate::errata`] checks the corrected forms numerically.

use nalgebra::DMatrix;

pub mod serial;
pub use serial::*;
pub mod trig;

/// The largest number of links a [`PlanarArm`] accepts (a bound on what a user can ask for).
pub const MAX_PLANAR_LINKS: usize = 16;

/// Why a planar arm or a configuration of it was rejected.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum KinematicsError {
    /// The arm has no links.
    #[error("a planar arm needs at least one link")]
    NoLinks,
    /// More links than [`MAX_PLANAR_LINKS`].
    #[error("a planar arm may have at most {max} links, got {got}")]
    TooManyLinks {
        /// The number of links asked for.
        got: usize,
        /// The limit, [`MAX_PLANAR_LINKS`].
        max: usize,
    },
    /// A link length that is not a positive finite number.
    #[error("link {index} has length {value}, but lengths must be positive finite numbers")]
    BadLength {
        /// 1-based link number, as shown to students.
        index: usize,
        /// The rejected value.
        value: f64,
    },
    /// The number of joint angles differs from the number of links.
    #[error("the arm has {links} joints but {angles} joint angles were given")]
    WrongJointCount {
        /// Number of links (and joints) of the arm.
        links: usize,
        /// Number of angles given.
        angles: usize,
    },
    /// A joint angle that is `NaN` or infinite.
    #[error("joint {index} has angle {value}, which is not a finite number")]
    BadAngle {
        /// 1-based joint number.
        index: usize,
        /// The rejected value.
        value: f64,
    },
}

/// A planar serial arm of revolute joints: validated link lengths.
///
/// The free functions [`planar_fk`] and [`planar_jacobian`] take plain slices; this type is for input
/// that comes from a user (a URL, a text box), so that bad lengths become a [`KinematicsError`] with a
/// message instead of a wrong picture.
///
/// ```
/// use rbot_core::kinematics::PlanarArm;
/// let arm = PlanarArm::new(vec![1.0, 0.5]).unwrap();
/// assert_eq!(arm.reach(), 1.5);
/// assert_eq!(arm.inner_reach(), 0.5);
/// assert!(PlanarArm::new(vec![1.0, -2.0]).is_err());
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct PlanarArm {
    lengths: Vec<f64>,
}

impl PlanarArm {
    /// Validates the link lengths: between 1 and [`MAX_PLANAR_LINKS`] links, each `0 < lᵢ < ∞`.
    ///
    /// # Errors
    /// [`KinematicsError::NoLinks`], [`KinematicsError::TooManyLinks`] or
    /// [`KinematicsError::BadLength`] (with the first offending link).
    pub fn new(lengths: Vec<f64>) -> Result<Self, KinematicsError> {
        if lengths.is_empty() {
            return Err(KinematicsError::NoLinks);
        }
        if lengths.len() > MAX_PLANAR_LINKS {
            return Err(KinematicsError::TooManyLinks {
                got: lengths.len(),
                max: MAX_PLANAR_LINKS,
            });
        }
        if let Some((i, &value)) = lengths
            .iter()
            .enumerate()
            .find(|(_, l)| !(l.is_finite() && **l > 0.0))
        {
            return Err(KinematicsError::BadLength {
                index: i + 1,
                value,
            });
        }
        Ok(Self { lengths })
    }

    /// The link lengths `l₁ … lₙ`.
    pub fn lengths(&self) -> &[f64] {
        &self.lengths
    }

    /// Number of joints `n` (one per link).
    pub fn dof(&self) -> usize {
        self.lengths.len()
    }

    /// Outer radius of the workspace, `Σ lᵢ` (the arm fully stretched); see [`workspace_radii`].
    pub fn reach(&self) -> f64 {
        workspace_radii(&self.lengths).1
    }

    /// Inner radius of the workspace, `max(0, 2·max lᵢ − Σ lᵢ)`; see [`workspace_radii`].
    pub fn inner_reach(&self) -> f64 {
        workspace_radii(&self.lengths).0
    }

    /// Checks that `q` has one finite angle per joint.
    ///
    /// # Errors
    /// [`KinematicsError::WrongJointCount`] or [`KinematicsError::BadAngle`].
    pub fn check_configuration(&self, q: &[f64]) -> Result<(), KinematicsError> {
        if q.len() != self.dof() {
            return Err(KinematicsError::WrongJointCount {
                links: self.dof(),
                angles: q.len(),
            });
        }
        if let Some((i, &value)) = q.iter().enumerate().find(|(_, a)| !a.is_finite()) {
            return Err(KinematicsError::BadAngle {
                index: i + 1,
                value,
            });
        }
        Ok(())
    }

    /// [`planar_fk`] after [`Self::check_configuration`].
    ///
    /// # Errors
    /// As [`Self::check_configuration`].
    pub fn fk(&self, q: &[f64]) -> Result<(f64, f64, f64), KinematicsError> {
        self.check_configuration(q)?;
        Ok(planar_fk(&self.lengths, q))
    }

    /// [`planar_jacobian`] after [`Self::check_configuration`].
    ///
    /// # Errors
    /// As [`Self::check_configuration`].
    pub fn jacobian(&self, q: &[f64]) -> Result<DMatrix<f64>, KinematicsError> {
        self.check_configuration(q)?;
        Ok(planar_jacobian(&self.lengths, q))
    }

    /// [`planar_joint_positions`] after [`Self::check_configuration`].
    ///
    /// # Errors
    /// As [`Self::check_configuration`].
    pub fn joint_positions(&self, q: &[f64]) -> Result<Vec<(f64, f64)>, KinematicsError> {
        self.check_configuration(q)?;
        Ok(planar_joint_positions(&self.lengths, q))
    }
}

/// The workspace of a planar arm is an annulus: returns `(inner, outer)` radii with
/// `outer = Σ lᵢ` (fully stretched) and `inner = max(0, 2·max lᵢ − Σ lᵢ)` (the longest link folded back
/// by all the others; 0 when the others are long enough to bring the tip onto the base).
///
/// ```
/// use rbot_core::kinematics::workspace_radii;
/// assert_eq!(workspace_radii(&[3.0, 1.0, 0.5]), (1.5, 4.5));
/// assert_eq!(workspace_radii(&[1.0, 1.0]), (0.0, 2.0));
/// ```
pub fn workspace_radii(lengths: &[f64]) -> (f64, f64) {
    let outer: f64 = lengths.iter().sum();
    let longest = lengths.iter().copied().fold(0.0, f64::max);
    ((2.0 * longest - outer).max(0.0), outer)
}

/// Absolute link angles `φᵢ = θ₁ + … + θᵢ`.
fn absolute_angles(q: &[f64]) -> impl Iterator<Item = f64> + '_ {
    q.iter().scan(0.0, |phi, &theta| {
        *phi += theta;
        Some(*phi)
    })
}

fn assert_same_len(lengths: &[f64], q: &[f64]) {
    assert_eq!(
        lengths.len(),
        q.len(),
        "a planar arm needs one joint angle per link (use PlanarArm to validate user input)"
    );
}

/// Forward kinematics of a planar serial arm: the tip position and the orientation of the last link.
///
/// Returns `(x, y, φ)` with `x = Σᵢ lᵢ cos φᵢ`, `y = Σᵢ lᵢ sin φᵢ`, `φ = θ₁ + … + θₙ` (not wrapped,
/// so that it is continuous along a motion). Angles in radians.
///
/// # Panics
/// If `lengths` and `q` differ in length (a programming error; validate user input with
/// [`PlanarArm`]).
///
/// # Example
/// The 2R arm with `l₁ = l₂ = 1` at `θ = (0, 90°)` reaches `(1, 1)` pointing straight up:
/// ```
/// use rbot_core::kinematics::planar_fk;
/// use std::f64::consts::FRAC_PI_2;
/// let (x, y, phi) = planar_fk(&[1.0, 1.0], &[0.0, FRAC_PI_2]);
/// assert!((x - 1.0).abs() < 1e-12 && (y - 1.0).abs() < 1e-12);
/// assert_eq!(phi, FRAC_PI_2);
/// ```
pub fn planar_fk(lengths: &[f64], q: &[f64]) -> (f64, f64, f64) {
    assert_same_len(lengths, q);
    let mut x = 0.0;
    let mut y = 0.0;
    let mut phi = 0.0;
    for (l, a) in lengths.iter().zip(absolute_angles(q)) {
        let (s, c) = a.sin_cos();
        x += l * c;
        y += l * s;
        phi = a;
    }
    (x, y, phi)
}

/// Positions of the base, every joint and the tip of a planar arm: `n + 1` points, starting at the
/// base `(0, 0)`; point `k` is `Σ_{i ≤ k} lᵢ (cos φᵢ, sin φᵢ)`.
///
/// # Panics
/// If `lengths` and `q` differ in length.
///
/// ```
/// use rbot_core::kinematics::planar_joint_positions;
/// let points = planar_joint_positions(&[1.0, 2.0], &[0.0, 0.0]);
/// assert_eq!(points, vec![(0.0, 0.0), (1.0, 0.0), (3.0, 0.0)]);
/// ```
pub fn planar_joint_positions(lengths: &[f64], q: &[f64]) -> Vec<(f64, f64)> {
    assert_same_len(lengths, q);
    let mut points = Vec::with_capacity(lengths.len() + 1);
    let (mut x, mut y) = (0.0, 0.0);
    points.push((x, y));
    for (l, a) in lengths.iter().zip(absolute_angles(q)) {
        let (s, c) = a.sin_cos();
        x += l * c;
        y += l * s;
        points.push((x, y));
    }
    points
}

/// The `2 × n` Jacobian of the tip position `(x, y)` of a planar arm with respect to the joint angles.
///
/// Column `j` is `(−Σ_{i ≥ j} lᵢ sin φᵢ, Σ_{i ≥ j} lᵢ cos φᵢ)`: the velocity of the tip when joint `j`
/// turns at 1 rad/s, i.e. `ẑ × (p_tip − p_j)`. Rows are `x` then `y`. The orientation rate `φ̇ = Σ θ̇ᵢ`
/// is not included.
///
/// # Panics
/// If `lengths` and `q` differ in length.
///
/// # Example
/// 2R arm, `l₁ = l₂ = 1`, `θ = (0, 90°)`: `J = [[−1, −1], [1, 0]]`.
/// ```
/// use rbot_core::kinematics::planar_jacobian;
/// use std::f64::consts::FRAC_PI_2;
/// let j = planar_jacobian(&[1.0, 1.0], &[0.0, FRAC_PI_2]);
/// let expected = nalgebra::DMatrix::from_row_slice(2, 2, &[-1.0, -1.0, 1.0, 0.0]);
/// assert!((j - expected).norm() < 1e-12);
/// ```
pub fn planar_jacobian(lengths: &[f64], q: &[f64]) -> DMatrix<f64> {
    assert_same_len(lengths, q);
    let n = q.len();
    let mut j = DMatrix::zeros(2, n);
    // Per-link contributions (lᵢ cos φᵢ, lᵢ sin φᵢ), then suffix sums from the tip inwards.
    let links: Vec<(f64, f64)> = lengths
        .iter()
        .zip(absolute_angles(q))
        .map(|(l, a)| {
            let (s, c) = a.sin_cos();
            (l * c, l * s)
        })
        .collect();
    let (mut sum_c, mut sum_s) = (0.0, 0.0);
    for col in (0..n).rev() {
        sum_c += links[col].0;
        sum_s += links[col].1;
        j[(0, col)] = -sum_s;
        j[(1, col)] = sum_c;
    }
    j
}

#[cfg(test)]
#[allow(clippy::float_cmp, reason = "tests compare exact values on purpose")]
mod tests {
    use super::*;
    use std::f64::consts::{FRAC_PI_2, PI};
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn two_link_jacobian_matches_the_closed_form() {
        let (l1, l2) = (0.7, 1.3);
        for &(t1, t2) in &[(0.1, 0.2), (-1.0, 2.5), (PI, -FRAC_PI_2)] {
            let j = planar_jacobian(&[l1, l2], &[t1, t2]);
            let (s1, c1) = f64::sin_cos(t1);
            let (s12, c12) = f64::sin_cos(t1 + t2);
            let expected = DMatrix::from_row_slice(
                2,
                2,
                &[-l1 * s1 - l2 * s12, -l2 * s12, l1 * c1 + l2 * c12, l2 * c12],
            );
            assert!((j - expected).norm() < 1e-12, "θ = ({t1}, {t2})");
        }
    }

    #[test]
    fn arm_validation_names_the_offending_input() {
        assert_eq!(PlanarArm::new(vec![]), Err(KinematicsError::NoLinks));
        assert_eq!(
            PlanarArm::new(vec![1.0; MAX_PLANAR_LINKS + 1]),
            Err(KinematicsError::TooManyLinks {
                got: MAX_PLANAR_LINKS + 1,
                max: MAX_PLANAR_LINKS
            })
        );
        let err = PlanarArm::new(vec![1.0, 0.0, 2.0]).unwrap_err();
        assert_eq!(
            err,
            KinematicsError::BadLength {
                index: 2,
                value: 0.0
            }
        );
        assert!(err.to_string().contains("link 2"), "{err}");
        assert!(
            PlanarArm::new(vec![f64::NAN]).is_err(),
            "NaN length rejected"
        );
        assert!(
            PlanarArm::new(vec![f64::INFINITY]).is_err(),
            "∞ length rejected"
        );

        let arm = PlanarArm::new(vec![1.0, 1.0]).unwrap();
        assert_eq!(
            arm.fk(&[0.0]),
            Err(KinematicsError::WrongJointCount {
                links: 2,
                angles: 1
            })
        );
        assert!(matches!(
            arm.jacobian(&[0.0, f64::NAN]),
            Err(KinematicsError::BadAngle { index: 2, .. })
        ));
    }

    #[test]
    fn workspace_radii() {
        let arm = PlanarArm::new(vec![1.0, 1.0, 1.0]).unwrap();
        assert_eq!(arm.reach(), 3.0);
        assert_eq!(arm.inner_reach(), 0.0);
        let arm = PlanarArm::new(vec![3.0, 1.0, 0.5]).unwrap();
        assert_eq!(arm.inner_reach(), 1.5);
    }
}
