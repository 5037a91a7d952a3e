//! Manipulability: how well a Jacobian `J` (`m × n`, task space × joint space) turns joint motion into
//! task-space motion.
//!
//! Everything here comes from the singular value decomposition `J = U Σ Vᵀ`, with
//! `σ₁ ≥ σ₂ ≥ … ≥ σ_m ≥ 0` and the columns `uᵢ` of `U` as principal directions in task space:
//!
//! - **Velocity ellipsoid**: the tip velocities `v = J θ̇` reachable with `‖θ̇‖ ≤ 1` fill
//!   `{v : vᵀ (J Jᵀ)⁻¹ v ≤ 1}`, with semi-axes `σᵢ` along `uᵢ`. This form holds for any `J` of full
//!   row rank, square or not (the notes' `J⁻ᵀ J⁻¹` only exists for square, invertible `J`; see
//!   [`crate::errata`]).
//! - **Force ellipsoid**: the tip forces `f` that need joint torques `‖τ‖ = ‖Jᵀ f‖ ≤ 1` fill
//!   `{f : fᵀ (J Jᵀ) f ≤ 1}`, with semi-axes `1/σᵢ` along the same `uᵢ` — long where the velocity
//!   ellipsoid is short, and infinite along a singular direction.
//! - **Yoshikawa's measure** `w = √det(J Jᵀ) = σ₁ σ₂ ⋯ σ_m`, proportional to the volume of the velocity
//!   ellipsoid; `0` exactly when `J` loses rank.
//! - **Condition number** `κ = σ₁ / σ_m ≥ 1` (Modern Robotics' μ₁) and **isotropy** `1/κ ∈ [0, 1]`:
//!   `1` for a round ellipsoid, `0` at a singularity.
//!
//! ## Singular configurations are results, not errors
//! A singular value is treated as exactly zero when `σᵢ ≤` [`RANK_RTOL`]` · σ₁`, which is far above
//! rounding noise (`≈ 1e-16 · σ₁`) and far below any manipulability a student could see. Then `rank < m`,
//! `w = 0` exactly, `κ = ∞` and the isotropy is `0` — never `NaN`. The raw singular values are kept so a
//! lesson can show how small they really were.
//!
//! ## Spatial chains
//! For a `6 × n` spatial Jacobian, [`spatial_report`] analyses the whole twist Jacobian and its
//! linear and angular `3 × n` blocks separately (velocity and force ellipsoids as [`Ellipsoid3`]),
//! [`ellipsoid_mesh`] turns an ellipsoid into triangles to draw, [`resolved_rate`] computes the joint
//! rates for a desired tool twist (damped least squares), and [`ur5_singularities`] names singular
//! configurations of the UR5 (all in [`spatial`], re-exported here). The formulas are in
//! [`spatial`]'s documentation and in those items'.

use nalgebra::{DMatrix, DVector, SVD, Vector2};

use crate::kinematics::{planar_fk, planar_jacobian, planar_joint_positions, workspace_radii};
use crate::robot::RobotError;

pub mod spatial;
pub use spatial::{
    BlockManipulability, Ellipsoid3, JacobianFrame, MAX_MESH_RINGS, MAX_MESH_SEGMENTS,
    MAX_MESH_SEMI_AXIS, ResolvedRate, SpatialManipulability, analyze_block, ellipsoid_mesh,
    resolved_rate, spatial_report, ur5_singularities,
};

/// Relative tolerance for the numerical rank: `σᵢ ≤ RANK_RTOL · σ₁` counts as zero.
pub const RANK_RTOL: f64 = 1e-12;

/// The largest Jacobian dimension (rows or columns) analysed; larger input is rejected, not computed.
pub const MAX_JACOBIAN_DIM: usize = 256;

/// Iteration cap of the SVD, so that no input can make it loop for ever.
const SVD_MAX_ITERATIONS: usize = 1000;

/// The absolute threshold below which singular values of a matrix with largest singular value
/// `sigma_max` count as zero: `RANK_RTOL · σ_max`.
///
/// ```
/// assert_eq!(rbot_core::manipulability::rank_tolerance(2.0), 2e-12);
/// ```
pub fn rank_tolerance(sigma_max: f64) -> f64 {
    RANK_RTOL * sigma_max
}

/// Why a Jacobian could not be analysed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ManipulabilityError {
    /// The Jacobian has no rows: there is no task space.
    #[error("the Jacobian has no rows, so there is no task space to measure")]
    NoTaskSpace,
    /// An entry is `NaN` or infinite.
    #[error("the Jacobian has a non-finite entry {value} at row {row}, column {col}")]
    NonFinite {
        /// 0-based row.
        row: usize,
        /// 0-based column.
        col: usize,
        /// The entry.
        value: f64,
    },
    /// More rows or columns than [`MAX_JACOBIAN_DIM`].
    #[error(
        "the Jacobian is {rows} × {cols}; at most {MAX_JACOBIAN_DIM} rows and columns are analysed"
    )]
    TooLarge {
        /// Rows of the input.
        rows: usize,
        /// Columns of the input.
        cols: usize,
    },
    /// The SVD did not converge within its iteration cap (not seen for finite input in practice).
    #[error("the singular value decomposition did not converge")]
    NoConvergence,
    /// The robot configuration was rejected (wrong length or a non-finite joint value), so there is no
    /// Jacobian to analyse.
    #[error(transparent)]
    Robot(#[from] RobotError),
}

/// An ellipsoid centred at the origin of task space: semi-axis `semi_axes[i]` along the unit column
/// `axes.column(i)`. A semi-axis may be `0` (flat) or `f64::INFINITY` (unbounded).
#[derive(Clone, Debug, PartialEq)]
pub struct Ellipsoid {
    /// Semi-axis lengths, one per task-space dimension.
    pub semi_axes: DVector<f64>,
    /// Unit principal directions as columns (`m × m`, orthonormal).
    pub axes: DMatrix<f64>,
}

impl Ellipsoid {
    /// The ellipse of a two-dimensional ellipsoid, with the larger semi-axis first; `None` unless the
    /// task space has exactly two dimensions.
    pub fn ellipse(&self) -> Option<Ellipse2> {
        if self.semi_axes.len() != 2 || self.axes.shape() != (2, 2) {
            return None;
        }
        let (i_major, i_minor) = if self.semi_axes[0] >= self.semi_axes[1] {
            (0, 1)
        } else {
            (1, 0)
        };
        let major = Vector2::new(self.axes[(0, i_major)], self.axes[(1, i_major)]);
        let minor = Vector2::new(self.axes[(0, i_minor)], self.axes[(1, i_minor)]);
        Some(Ellipse2 {
            semi_major: self.semi_axes[i_major],
            semi_minor: self.semi_axes[i_minor],
            major_axis: major,
            minor_axis: minor,
        })
    }
}

/// A planar ellipse centred at the origin: `p(t) = a cos t · ê₁ + b sin t · ê₂` with `a ≥ b`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ellipse2 {
    /// Semi-major axis length `a` (may be `f64::INFINITY`).
    pub semi_major: f64,
    /// Semi-minor axis length `b ≤ a` (may be `0`).
    pub semi_minor: f64,
    /// Unit direction `ê₁` of the major axis.
    pub major_axis: Vector2<f64>,
    /// Unit direction `ê₂` of the minor axis, orthogonal to `ê₁`.
    pub minor_axis: Vector2<f64>,
}

impl Ellipse2 {
    /// Angle of the major axis from the `x` axis, `atan2(ê₁y, ê₁x)`, in [−π, π] (the axis is a line,
    /// so `a` and `a ± π` describe the same ellipse).
    pub fn angle(&self) -> f64 {
        self.major_axis.y.atan2(self.major_axis.x)
    }

    /// Point of the boundary at parameter `t` (radians): `a cos t · ê₁ + b sin t · ê₂`.
    ///
    /// Only meaningful for finite semi-axes; an infinite axis gives infinite coordinates.
    pub fn boundary_point(&self, t: f64) -> Vector2<f64> {
        let (s, c) = t.sin_cos();
        self.major_axis * (self.semi_major * c) + self.minor_axis * (self.semi_minor * s)
    }

    /// Area `π a b` (`0` for a degenerate ellipse, `∞` if an axis is infinite and the other is not 0).
    pub fn area(&self) -> f64 {
        if self.semi_minor == 0.0 {
            return 0.0;
        }
        std::f64::consts::PI * self.semi_major * self.semi_minor
    }
}

/// The SVD-based analysis of a Jacobian; see the [module documentation](self) for the formulas.
#[derive(Clone, Debug, PartialEq)]
pub struct Manipulability {
    /// `σ₁ ≥ … ≥ σ_m ≥ 0` as computed (not rounded to zero), one per task-space dimension `m`
    /// (rows of `J`); padded with exact zeros when `J` has fewer columns than rows.
    pub singular_values: DVector<f64>,
    /// Left singular vectors `uᵢ` as columns (`m × m`): the principal task-space directions.
    pub axes: DMatrix<f64>,
    /// Numerical rank: the number of `σᵢ > RANK_RTOL · σ₁`.
    pub rank: usize,
    /// Yoshikawa's measure `w = √det(J Jᵀ) = Π σᵢ`; exactly `0` when `rank < m`.
    pub yoshikawa: f64,
    /// `κ = σ₁ / σ_m`; `f64::INFINITY` when `rank < m`.
    pub condition_number: f64,
    /// `σ_m / σ₁ = 1/κ ∈ [0, 1]`; exactly `0` when `rank < m`.
    pub isotropy: f64,
}

impl Manipulability {
    /// Task-space dimension `m`.
    pub fn task_dim(&self) -> usize {
        self.singular_values.len()
    }

    /// `true` when the Jacobian has lost rank (`rank < m`): the tip cannot move in some direction.
    pub fn is_singular(&self) -> bool {
        self.rank < self.task_dim()
    }

    /// The singular values with those at or below the rank tolerance set to exactly `0`.
    pub fn effective_singular_values(&self) -> DVector<f64> {
        let rank = self.rank;
        DVector::from_iterator(
            self.task_dim(),
            self.singular_values
                .iter()
                .enumerate()
                .map(|(i, &s)| if i < rank { s } else { 0.0 }),
        )
    }

    /// The velocity ellipsoid: semi-axes `σᵢ` (zeros beyond the rank) along `uᵢ`.
    pub fn velocity_ellipsoid(&self) -> Ellipsoid {
        Ellipsoid {
            semi_axes: self.effective_singular_values(),
            axes: self.axes.clone(),
        }
    }

    /// The force ellipsoid: semi-axes `1/σᵢ` along `uᵢ`, `f64::INFINITY` beyond the rank.
    pub fn force_ellipsoid(&self) -> Ellipsoid {
        Ellipsoid {
            semi_axes: self
                .effective_singular_values()
                .map(|s| if s > 0.0 { 1.0 / s } else { f64::INFINITY }),
            axes: self.axes.clone(),
        }
    }

    /// Unit task-space directions in which the tip cannot move (the `uᵢ` with `σᵢ` counted as zero).
    /// Empty unless [`Self::is_singular`].
    pub fn singular_directions(&self) -> Vec<DVector<f64>> {
        (self.rank..self.task_dim())
            .map(|i| self.axes.column(i).into_owned())
            .collect()
    }
}

/// Analyses a Jacobian by its SVD: singular values, principal directions, rank, Yoshikawa's measure,
/// condition number and isotropy.
///
/// # Errors
/// [`ManipulabilityError`] for an empty task space, a non-finite entry, a matrix larger than
/// [`MAX_JACOBIAN_DIM`], or (never seen for finite input) an SVD that does not converge.
///
/// # Example
/// The 2R arm with `l₁ = l₂ = 1` at `θ₂ = 90°` has `w = l₁ l₂ |sin θ₂| = 1`; stretched out it is singular.
/// ```
/// use rbot_core::{kinematics::planar_jacobian, manipulability::analyze};
/// use std::f64::consts::FRAC_PI_2;
/// let m = analyze(&planar_jacobian(&[1.0, 1.0], &[0.3, FRAC_PI_2])).unwrap();
/// assert!((m.yoshikawa - 1.0).abs() < 1e-12);
/// let stretched = analyze(&planar_jacobian(&[1.0, 1.0], &[0.3, 0.0])).unwrap();
/// assert!(stretched.is_singular());
/// assert_eq!(stretched.yoshikawa, 0.0);
/// assert_eq!(stretched.condition_number, f64::INFINITY);
/// ```
pub fn analyze(j: &DMatrix<f64>) -> Result<Manipulability, ManipulabilityError> {
    let (m, n) = j.shape();
    if m == 0 {
        return Err(ManipulabilityError::NoTaskSpace);
    }
    if m > MAX_JACOBIAN_DIM || n > MAX_JACOBIAN_DIM {
        return Err(ManipulabilityError::TooLarge { rows: m, cols: n });
    }
    if let Some((index, &value)) = j.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        // nalgebra is column-major.
        return Err(ManipulabilityError::NonFinite {
            row: index % m,
            col: index / m,
            value,
        });
    }
    // Pad with zero columns so that U is a full m × m basis even when n < m; zero columns leave J Jᵀ
    // (and hence every quantity here) unchanged.
    let padded = if n < m {
        let mut p = DMatrix::zeros(m, m);
        p.view_mut((0, 0), (m, n)).copy_from(j);
        p
    } else {
        j.clone()
    };
    let svd = SVD::try_new(padded, true, false, f64::EPSILON, SVD_MAX_ITERATIONS)
        .ok_or(ManipulabilityError::NoConvergence)?;
    let u = svd.u.ok_or(ManipulabilityError::NoConvergence)?;
    // min(m, max(m, n)) = m singular values, sorted descending by nalgebra.
    let singular_values = svd.singular_values.map(|s| s.max(0.0));
    let axes = u.columns(0, m).into_owned();

    let sigma_max = singular_values[0];
    let tol = rank_tolerance(sigma_max);
    let rank = singular_values.iter().filter(|&&s| s > tol).count();
    let (yoshikawa, condition_number, isotropy) = if rank < m {
        (0.0, f64::INFINITY, 0.0)
    } else {
        let sigma_min = singular_values[m - 1];
        (
            singular_values.iter().product(),
            sigma_max / sigma_min,
            sigma_min / sigma_max,
        )
    };
    Ok(Manipulability {
        singular_values,
        axes,
        rank,
        yoshikawa,
        condition_number,
        isotropy,
    })
}

/// Yoshikawa's manipulability measure `w = √det(J Jᵀ)`, computed as the product of the singular values
/// of `J` (accurate where forming `J Jᵀ` would square away small values).
///
/// It is exactly `0` at a singular configuration (see [`RANK_RTOL`]) and also whenever `J` has fewer
/// columns than rows (then `J Jᵀ` cannot have full rank). A `J` that [`analyze`] rejects — empty,
/// non-finite or oversized — gives `NaN`: there is no honest number to report.
///
/// # Example
/// ```
/// use rbot_core::{kinematics::planar_jacobian, manipulability::yoshikawa};
/// // 2R arm, l₁ = l₂ = 1, θ₂ = 90°: w = l₁ l₂ |sin θ₂| = 1.
/// let w = yoshikawa(&planar_jacobian(&[1.0, 1.0], &[0.0, std::f64::consts::FRAC_PI_2]));
/// assert!((w - 1.0).abs() < 1e-12);
/// ```
pub fn yoshikawa(j: &DMatrix<f64>) -> f64 {
    analyze(j).map_or(f64::NAN, |m| m.yoshikawa)
}

/// Condition number `κ = σ_max / σ_min` of `J` (`∞` at a singularity, `NaN` for input [`analyze`]
/// rejects).
pub fn condition_number(j: &DMatrix<f64>) -> f64 {
    analyze(j).map_or(f64::NAN, |m| m.condition_number)
}

/// Isotropy index `σ_min / σ_max ∈ [0, 1]` of `J` (`0` at a singularity, `NaN` for input [`analyze`]
/// rejects).
pub fn isotropy(j: &DMatrix<f64>) -> f64 {
    analyze(j).map_or(f64::NAN, |m| m.isotropy)
}

/// Yoshikawa's measure of a planar arm along a sweep of one joint: `samples` evenly spaced values of
/// `θ_joint` from `−π` to `π` (both included), the other joints held at `q`. Returns `[θ, w(θ)]` pairs.
///
/// # Panics
/// If `lengths` and `q` differ in length or `joint >= q.len()` (programming errors). Fewer than two
/// samples are raised to two.
///
/// ```
/// use rbot_core::manipulability::planar_sweep;
/// // 2R arm: w(θ₂) = l₁ l₂ |sin θ₂|, largest at ±90°.
/// let sweep = planar_sweep(&[1.0, 1.0], &[0.0, 0.0], 1, 5);
/// let w: Vec<f64> = sweep.iter().map(|p| p[1]).collect();
/// assert!(w[0] == 0.0 && w[2] == 0.0 && (w[1] - 1.0).abs() < 1e-12);
/// ```
pub fn planar_sweep(lengths: &[f64], q: &[f64], joint: usize, samples: usize) -> Vec<[f64; 2]> {
    assert_eq!(lengths.len(), q.len(), "one joint angle per link");
    assert!(joint < q.len(), "joint {joint} out of range");
    let samples = samples.max(2);
    let mut q = q.to_vec();
    (0..samples)
        .map(|k| {
            let theta =
                -std::f64::consts::PI + std::f64::consts::TAU * (k as f64) / ((samples - 1) as f64);
            q[joint] = theta;
            [theta, yoshikawa(&planar_jacobian(lengths, &q))]
        })
        .collect()
}

/// Where along a sweep of one joint Yoshikawa's measure is largest: the angle `θ*` (radians) within
/// `range` (radians) and `w(θ*)`, the other joints held at `q`.
///
/// A grid of 1801 samples locates the best bracket; golden-section search then refines it. At a smooth
/// maximum `w` is flat to second order, so the angle is only determined to about `√ε ≈ 1e-8` rad
/// (the value `w(θ*)` to full precision). If several angles reach the same maximum, the first on the
/// grid is returned.
///
/// # Panics
/// If `lengths` and `q` differ in length, `joint >= q.len()`, or `range` is empty or not finite.
///
/// ```
/// use rbot_core::manipulability::planar_best_angle;
/// // 2R: w = l₁ l₂ |sin θ₂| is largest at θ₂ = 90°.
/// let (theta, w) = planar_best_angle(&[1.0, 0.5], &[0.0, 0.0], 1, 0.0..=std::f64::consts::PI);
/// assert!((theta.to_degrees() - 90.0).abs() < 1e-4 && (w - 0.5).abs() < 1e-12);
/// ```
pub fn planar_best_angle(
    lengths: &[f64],
    q: &[f64],
    joint: usize,
    range: std::ops::RangeInclusive<f64>,
) -> (f64, f64) {
    const SAMPLES: usize = 1801;
    assert_eq!(lengths.len(), q.len(), "one joint angle per link");
    assert!(joint < q.len(), "joint {joint} out of range");
    let (lo, hi) = (*range.start(), *range.end());
    assert!(
        lo.is_finite() && hi.is_finite() && lo <= hi,
        "a finite, non-empty range"
    );
    let mut q = q.to_vec();
    let mut w = |theta: f64| {
        q[joint] = theta;
        yoshikawa(&planar_jacobian(lengths, &q))
    };
    let step = (hi - lo) / ((SAMPLES - 1) as f64);
    let (mut best_k, mut best_w) = (0, f64::NEG_INFINITY);
    for k in 0..SAMPLES {
        let value = w(lo + step * (k as f64));
        if value > best_w {
            (best_k, best_w) = (k, value);
        }
    }
    // Golden-section search on the bracket around the best sample.
    let (mut a, mut b) = (
        (lo + step * (best_k as f64 - 1.0)).max(lo),
        (lo + step * (best_k as f64 + 1.0)).min(hi),
    );
    let ratio = 0.5 * (5f64.sqrt() - 1.0);
    for _ in 0..60 {
        let c = b - ratio * (b - a);
        let d = a + ratio * (b - a);
        if w(c) >= w(d) {
            b = d;
        } else {
            a = c;
        }
    }
    let theta = 0.5 * (a + b);
    let refined = w(theta);
    if refined >= best_w {
        (theta, refined)
    } else {
        (lo + step * (best_k as f64), best_w)
    }
}

/// Everything a planar-arm lesson shows at one configuration, computed in one place.
#[derive(Clone, Debug, PartialEq)]
pub struct PlanarReport {
    /// Base, joints and tip: `n + 1` points.
    pub joint_positions: Vec<(f64, f64)>,
    /// The tip `(x, y, φ)` of [`planar_fk`] (`φ = Σ θᵢ`, not wrapped).
    pub tip: (f64, f64, f64),
    /// Distance of the tip from the base, `√(x² + y²)`.
    pub tip_distance: f64,
    /// Inner and outer workspace radii, from [`workspace_radii`].
    pub workspace: (f64, f64),
    /// The `2 × n` tip Jacobian.
    pub jacobian: DMatrix<f64>,
    /// Its analysis.
    pub manipulability: Manipulability,
}

impl PlanarReport {
    /// `true` when the tip is on the outer workspace boundary (the arm fully stretched), within
    /// [`crate::NEAR_ZERO`] relative to the reach.
    pub fn at_full_reach(&self) -> bool {
        let outer = self.workspace.1;
        outer - self.tip_distance <= crate::NEAR_ZERO * outer
    }
}

/// Forward kinematics, Jacobian, workspace and manipulability of a planar arm at `q`.
///
/// # Panics
/// If `lengths` and `q` differ in length.
///
/// # Errors
/// As [`analyze`]: a non-finite length or angle ([`ManipulabilityError::NonFinite`]) or more than
/// [`MAX_JACOBIAN_DIM`] links ([`ManipulabilityError::TooLarge`]).
pub fn planar_report(lengths: &[f64], q: &[f64]) -> Result<PlanarReport, ManipulabilityError> {
    let jacobian = planar_jacobian(lengths, q);
    let manipulability = analyze(&jacobian)?;
    let tip = planar_fk(lengths, q);
    Ok(PlanarReport {
        joint_positions: planar_joint_positions(lengths, q),
        tip,
        tip_distance: tip.0.hypot(tip.1),
        workspace: workspace_radii(lengths),
        jacobian,
        manipulability,
    })
}

#[cfg(test)]
#[allow(clippy::float_cmp, reason = "tests compare exact values on purpose")]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn empty_and_bad_input_are_errors_not_nan_in_disguise() {
        assert_eq!(
            analyze(&DMatrix::zeros(0, 3)),
            Err(ManipulabilityError::NoTaskSpace)
        );
        let mut j = DMatrix::from_element(2, 2, 1.0);
        j[(1, 0)] = f64::NAN;
        assert!(matches!(
            analyze(&j),
            Err(ManipulabilityError::NonFinite { row: 1, col: 0, .. })
        ));
        assert!(yoshikawa(&j).is_nan(), "bad input gives NaN, visibly");
        assert!(matches!(
            analyze(&DMatrix::zeros(2, MAX_JACOBIAN_DIM + 1)),
            Err(ManipulabilityError::TooLarge { .. })
        ));
    }

    #[test]
    fn fewer_joints_than_task_dimensions_is_always_singular() {
        // One link: the tip moves only tangentially.
        let j = planar_jacobian(&[2.0], &[0.4]);
        let m = analyze(&j).unwrap();
        assert_eq!(m.rank, 1);
        assert_eq!(m.yoshikawa, 0.0);
        assert!((m.singular_values[0] - 2.0).abs() < 1e-12);
        assert_eq!(m.singular_values[1], 0.0);
        // The singular direction is radial.
        let d = &m.singular_directions()[0];
        assert!((d[0].abs() - 0.4f64.cos()).abs() < 1e-12, "{d}");
    }

    #[test]
    fn zero_jacobian_has_rank_zero() {
        let m = analyze(&DMatrix::zeros(2, 3)).unwrap();
        assert_eq!(m.rank, 0);
        assert_eq!(m.yoshikawa, 0.0);
        assert_eq!(m.isotropy, 0.0);
        assert_eq!(m.force_ellipsoid().semi_axes[0], f64::INFINITY);
    }
}
