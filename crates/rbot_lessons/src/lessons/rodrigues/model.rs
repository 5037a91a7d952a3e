//! What the lesson computes from its axis and angle, all by `rbot_core`: the unit axis and the
//! terms of Rodrigues' formula, `[ω]` and `[ω]²`, the partial sums of the exponential series, and
//! the logarithm of `R` back.

use nalgebra::{Matrix3, Vector3};
use rbot_core::so3::{self, AxisError, LogDetails, RodriguesTerms};

use super::MAX_TERMS;

/// Everything the lesson computes from its state (all by `rbot_core`).
pub(super) struct Computed {
    pub(super) terms: RodriguesTerms,
    pub(super) hat: Matrix3<f64>,
    pub(super) hat_sq: Matrix3<f64>,
    pub(super) partial_sums: Vec<Matrix3<f64>>,
    pub(super) log: LogDetails,
}

impl super::Rodrigues {
    /// The rotation `e^{[ω]θ}` of the current axis and angle.
    ///
    /// # Errors
    /// [`AxisError`] for a zero axis.
    pub fn rotation(&self) -> Result<Matrix3<f64>, AxisError> {
        so3::rodrigues_terms(&self.axis_vector(), self.theta_deg.to_radians()).map(|t| t.sum)
    }

    pub(super) fn axis_vector(&self) -> Vector3<f64> {
        Vector3::new(self.axis[0], self.axis[1], self.axis[2])
    }

    pub(super) fn compute(&self) -> Result<Computed, AxisError> {
        let theta = self.theta_deg.to_radians();
        let terms = so3::rodrigues_terms(&self.axis_vector(), theta)?;
        let hat = so3::hat(&terms.axis);
        let partial_sums = so3::exp_series_partial_sums(&terms.axis, theta, MAX_TERMS);
        let log = so3::log_details(&terms.sum);
        Ok(Computed {
            hat,
            hat_sq: hat * hat,
            partial_sums,
            log,
            terms,
        })
    }
}
