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

/// The trapezoidal velocity profile (MR §9.2.2.3): constant acceleration for the first fraction
/// `ρ` of the move, constant speed, constant deceleration for the last `ρ`; with `T_a = ρ T`,
/// `v = 1 / (T − T_a)` and `a = v / T_a`: `s = ½ a t²` up to `T_a`, `s = v t − ½ a T_a²` while
/// cruising, `s = 1 − ½ a (T − t)²` at the end. `ρ` is clamped to `[0.01, 0.5]` (½ is the
/// triangular "bang-bang" profile); `t/T` comes from [`normalised_time`].
pub fn trapezoidal(duration: f64, accel_fraction: f64, t: f64) -> f64 {
    trapezoidal_rates(duration, accel_fraction, t).0
}

fn clamp_fraction(rho: f64) -> f64 {
    if rho.is_nan() {
        0.5
    } else {
        rho.clamp(0.01, 0.5)
    }
}

/// `(s, ṡ, s̈)` of [`trapezoidal`]; the rates are zero outside `[0, T]` and for a duration that is
/// not a positive finite number.
fn trapezoidal_rates(duration: f64, accel_fraction: f64, t: f64) -> (f64, f64, f64) {
    let tau = normalised_time(duration, t);
    let rho = clamp_fraction(accel_fraction);
    // In normalised time: v = 1/(1 − ρ), a = v/ρ.
    let v = 1.0 / (1.0 - rho);
    let a = v / rho;
    let valid = duration.is_finite() && duration > 0.0 && t > 0.0 && t < duration;
    let (s, ds, dds) = if tau <= rho {
        (0.5 * a * tau * tau, a * tau, a)
    } else if tau <= 1.0 - rho {
        (v * tau - 0.5 * a * rho * rho, v, 0.0)
    } else {
        let rest = 1.0 - tau;
        (1.0 - 0.5 * a * rest * rest, a * rest, -a)
    };
    if valid {
        (s, ds / duration, dds / (duration * duration))
    } else {
        (s, 0.0, 0.0)
    }
}

/// Which time scaling times a trajectory.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Scaling {
    /// [`cubic`].
    Cubic,
    /// [`quintic`].
    Quintic,
    /// [`trapezoidal`] with the given acceleration fraction `ρ`.
    Trapezoidal {
        /// The fraction of the duration spent accelerating (and, again, decelerating).
        accel_fraction: f64,
    },
}

impl Scaling {
    /// `s(t)` of this scaling.
    pub fn at(self, duration: f64, t: f64) -> f64 {
        self.rates(duration, t).0
    }

    /// `(s, ṡ, s̈)` at `t`: for the cubic `ṡ = 6τ(1 − τ)/T`, `s̈ = 6(1 − 2τ)/T²`; for the quintic
    /// `ṡ = 30τ²(1 − τ)²/T`, `s̈ = 60τ(1 − τ)(1 − 2τ)/T²`, with `τ = t/T`. The rates are zero
    /// outside `[0, T]` and for a duration that is not a positive finite number.
    pub fn rates(self, duration: f64, t: f64) -> (f64, f64, f64) {
        let tau = normalised_time(duration, t);
        let inside = duration.is_finite() && duration > 0.0 && t > 0.0 && t < duration;
        let per = |x: f64, k: i32| if inside { x / duration.powi(k) } else { 0.0 };
        match self {
            Self::Cubic => (
                cubic(duration, t),
                per(6.0 * tau * (1.0 - tau), 1),
                per(6.0 * (1.0 - 2.0 * tau), 2),
            ),
            Self::Quintic => {
                let u = tau * (1.0 - tau);
                (
                    quintic(duration, t),
                    per(30.0 * u * u, 1),
                    per(60.0 * u * (1.0 - 2.0 * tau), 2),
                )
            }
            Self::Trapezoidal { accel_fraction } => trapezoidal_rates(duration, accel_fraction, t),
        }
    }
}

/// The point of a straight-line joint path at time `t`: `θ = θ_s + s Δ`, `θ̇ = ṡ Δ`, `θ̈ = s̈ Δ`
/// with `Δ = θ_end − θ_start` (the common leading joints if the lengths differ).
pub fn joint_reference(
    start: &DVector<f64>,
    end: &DVector<f64>,
    duration: f64,
    scaling: Scaling,
    t: f64,
) -> (DVector<f64>, DVector<f64>, DVector<f64>) {
    let n = start.len().min(end.len());
    let (s, ds, dds) = scaling.rates(duration, t);
    let delta = |i: usize| end[i] - start[i];
    (
        DVector::from_fn(n, |i, _| start[i] + delta(i) * s),
        DVector::from_fn(n, |i, _| delta(i) * ds),
        DVector::from_fn(n, |i, _| delta(i) * dds),
    )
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
