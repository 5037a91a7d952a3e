//! What the lesson computes from its state with `rbot_core::screw`: the unit screw of the axis, its
//! Plücker line, the motion's magnitude and the transform at the current time, and the presets.

use nalgebra::{Matrix4, Vector3};
use rbot_core::screw::{Pitch, ScrewAxis, ScrewError, Twist};

use super::ScrewsAndTwists;

/// Everything the lesson shows, computed from the state by `rbot_core`.
pub(super) struct Report {
    pub(super) screw: Twist,
    pub(super) axis: ScrewAxis,
    /// θ in radians (finite pitch) or the distance in metres (infinite pitch) at the current time.
    pub(super) now: f64,
    /// The whole motion's θ or distance.
    pub(super) total: f64,
    pub(super) transform: Matrix4<f64>,
}

impl ScrewsAndTwists {
    /// The pitch of the screw as set: `Pitch::Infinite` when the toggle is on.
    pub fn pitch(&self) -> Pitch {
        if self.infinite {
            Pitch::Infinite
        } else {
            Pitch::Finite(self.h)
        }
    }

    /// The unit screw `S = [ω; v]` from `(q, s, h)` via `rbot_core::screw`.
    ///
    /// # Errors
    /// A zero or non-finite direction.
    pub fn screw(&self) -> Result<Twist, ScrewError> {
        match self.pitch() {
            Pitch::Finite(h) => Twist::from_axis(&self.q(), &self.s(), h),
            Pitch::Infinite => Twist::pure_translation(&self.s()),
        }
    }

    /// The motion's total magnitude: θ in radians, or the distance in metres for `h = ∞`.
    pub fn total_magnitude(&self) -> f64 {
        if self.infinite {
            self.distance
        } else {
            self.theta_deg.to_radians()
        }
    }

    pub(super) fn report(&self) -> Result<Report, ScrewError> {
        let screw = self.screw()?;
        let axis = screw.axis()?;
        let total = self.total_magnitude();
        let now = total * self.clock.t;
        Ok(Report {
            screw,
            axis,
            now,
            total,
            transform: screw.exp(now),
        })
    }

    pub(super) fn set_preset_rotation(&mut self) {
        self.infinite = false;
        self.h = 0.0;
        self.clock.t = 1.0;
    }

    pub(super) fn set_preset_translation(&mut self) {
        self.infinite = true;
        self.clock.t = 1.0;
    }
}

/// The unit direction of a unit screw's motion: `ω`, or `v` for a pure translation.
pub(super) fn screw_direction(screw: &Twist) -> Vector3<f64> {
    if screw.is_pure_translation() {
        screw.linear()
    } else {
        screw.angular()
    }
}

/// A unit vector perpendicular to the unit vector `d`.
pub(super) fn perpendicular(d: &Vector3<f64>) -> Vector3<f64> {
    let other = if d.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    d.cross(&other).normalize()
}
