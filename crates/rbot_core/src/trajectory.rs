//! Time scalings and straight-line joint trajectories (chapter 5 of the course notes; *Modern
//! Robotics* §9.2): a path `θ(s) = θ_start + s (θ_end − θ_start)` timed by a scaling `s(t)` that
//! goes from 0 at `t = 0` to 1 at `t = T` with zero velocity at both ends (and, for the quintic,
//! zero acceleration too).
//!
//! Outside `[0, T]` every scaling holds its end value (the book's polynomials would keep going); a
//! duration `T` that is not a positive finite number is an instantaneous move (see
//! [`normalised_time`]).

use nalgebra::{DMatrix, DVector};

/// `τ = t / T` clamped to `[0, 1]`. A `T` that is not a positive finite number is an instantaneous
/// move: `τ = 0` for `t < 0` and `1` from `t = 0` on. A `NaN` time gives `τ = 0` (the start).
pub fn normalised_time(duration: f64, t: f64) -> f64 {
    if t.is_nan() {
        return 0.0;
    }
    if !(duration.is_finite() && duration > 0.0) {
        return if t < 0.0 { 0.0 } else { 1.0 };
    }
    (t / duration).clamp(0.0, 1.0)
}

/// The cubic time scaling `s(t) = 3 (t/T)² − 2 (t/T)³` (MR eq. 9.11 with zero end velocities),
/// with `t/T` from [`normalised_time`].
pub fn cubic(duration: f64, t: f64) -> f64 {
    let tau = normalised_time(duration, t);
    tau * tau * (3.0 - 2.0 * tau)
}

/// The quintic time scaling `s(t) = 10 (t/T)³ − 15 (t/T)⁴ + 6 (t/T)⁵` (zero end velocities and
/// accelerations), with `t/T` from [`normalised_time`].
pub fn quintic(duration: f64, t: f64) -> f64 {
    let tau = normalised_time(duration, t);
    tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau))
}

/// Which polynomial times a trajectory.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scaling {
    /// [`cubic`].
    Cubic,
    /// [`quintic`].
    Quintic,
}

impl Scaling {
    /// `s(t)` of this scaling.
    pub fn at(self, duration: f64, t: f64) -> f64 {
        match self {
            Self::Cubic => cubic(duration, t),
            Self::Quintic => quintic(duration, t),
        }
    }
}

/// The largest number of samples [`joint_trajectory`] produces (a bound on what a user can ask
/// for); larger requests are cut to it.
pub const MAX_SAMPLES: usize = 100_000;

/// A straight-line joint trajectory sampled at `n` evenly spaced times `tₖ = k T / (n − 1)`:
/// row `k` is `θ_start + s(tₖ) (θ_end − θ_start)` (MR's `JointTrajectory`).
///
/// The samples sit at the fractions `k / (n − 1)` of the duration, so they do not depend on `T`
/// (kept for the book's signature; any `T` gives the same rows). `n = 1` gives the start alone,
/// `n = 0` no rows; `n` is capped at [`MAX_SAMPLES`]. If the two vectors differ in length, only
/// their common leading joints are used.
pub fn joint_trajectory(
    start: &DVector<f64>,
    end: &DVector<f64>,
    _duration: f64,
    n: usize,
    scaling: Scaling,
) -> DMatrix<f64> {
    let n = n.min(MAX_SAMPLES);
    let joints = start.len().min(end.len());
    let mut out = DMatrix::zeros(n, joints);
    for k in 0..n {
        let s = if n == 1 {
            0.0
        } else {
            scaling.at(1.0, k as f64 / (n - 1) as f64)
        };
        for j in 0..joints {
            out[(k, j)] = start[j] + s * (end[j] - start[j]);
        }
    }
    out
}
