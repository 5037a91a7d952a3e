//! What `euler_angles` computes with [`rbot_core::rotation`]: the rotation of the three angles,
//! the angles read back from a rotation (nearest solution, or the family member at a gimbal lock),
//! the order switch keeping the rotation, and the angles and the lock written out.

use nalgebra::Matrix3;
use rbot_core::angles::wrap_to_pi;
use rbot_core::rotation::{
    EulerDecomposition, EulerOrder, LockedCombination, euler_to_matrix, matrix_to_euler,
};

use super::EulerAngles;
use crate::format;

/// The names of the three angles: `α β γ`.
pub(super) const NAMES: [&str; 3] = ["α", "β", "γ"];

/// An angle in radians as degrees with one decimal, `-0.0°` written `0.0°`.
pub fn deg_text(rad: f64) -> String {
    if rad.is_finite() {
        format!("{}°", format::fixed(rad.to_degrees(), 1).trim())
    } else {
        format::number(rad, 3)
    }
}

/// Degrees of an angle triple, e.g. `(30.0°, 45.0°, 60.0°)`.
pub fn triple_text(a: [f64; 3]) -> String {
    format!(
        "({}, {}, {})",
        deg_text(a[0]),
        deg_text(a[1]),
        deg_text(a[2])
    )
}

/// What is lost at a gimbal lock, in words, for the order and its locked combination.
pub fn lock_text(order: EulerOrder, d: &EulerDecomposition) -> Option<String> {
    let lock = d.gimbal_lock()?;
    let [i, j, k] = order.axes();
    let (sign, word) = match lock.combination {
        LockedCombination::Sum => ("+", "sum"),
        LockedCombination::Difference => ("−", "difference"),
    };
    Some(format!(
        "Gimbal lock: {} = {} puts the last axis ({}) onto the first ({}), so both outer turns are \
         about one line and only their {word} is determined: α {sign} γ = {}. Any α, γ with that \
         {word} gives the same R (one turn about {} is lost).",
        NAMES[1],
        deg_text(lock.middle),
        k.name(),
        i.name(),
        deg_text(lock.value),
        j.name()
    ))
}

impl EulerAngles {
    /// The order of the sliders.
    pub fn order(&self) -> EulerOrder {
        self.order
    }

    /// The slider angles, radians.
    pub fn angles(&self) -> [f64; 3] {
        self.angles
    }

    /// The rotation `R = R_i(α) R_j(β) R_k(γ)` ([`euler_to_matrix`]).
    pub fn matrix(&self) -> Matrix3<f64> {
        euler_to_matrix(self.order, self.angles)
    }

    /// Sets the angles (radians); non-finite values are ignored, others wrapped to (−π, π].
    pub fn set_angles(&mut self, angles: [f64; 3]) {
        if angles.iter().all(|a| a.is_finite()) {
            self.angles = angles.map(wrap_to_pi);
        }
    }

    /// Switches the order, keeping the rotation: the angles are read back from the matrix.
    pub fn set_order(&mut self, order: EulerOrder) {
        let r = self.matrix();
        self.order = order;
        self.set_rotation(&r);
    }

    /// Sets the rotation: the angles are read from `r` in the current order, choosing the solution
    /// closest to the present angles (at a gimbal lock, the family member keeping the last angle).
    pub fn set_rotation(&mut self, r: &Matrix3<f64>) {
        let d = matrix_to_euler(self.order, r);
        let previous = self.angles;
        let next = if let Some(lock) = d.gimbal_lock() {
            Some(lock.solution_with_last(previous[2]))
        } else {
            d.solutions().into_iter().min_by(|a, b| {
                let dist = |s: &[f64; 3]| {
                    (0..3)
                        .map(|k| wrap_to_pi(s[k] - previous[k]).abs())
                        .sum::<f64>()
                };
                dist(a).total_cmp(&dist(b))
            })
        };
        if let Some(a) = next {
            self.set_angles(a);
        }
    }

    /// Moves the middle angle to the nearest singular value (keeping the outer two).
    pub fn go_to_gimbal_lock(&mut self) {
        let b = self.angles[1];
        let target = self
            .order
            .singular_middle_angles()
            .into_iter()
            .min_by(|x, y| wrap_to_pi(x - b).abs().total_cmp(&wrap_to_pi(y - b).abs()))
            .unwrap_or(0.0);
        self.angles[1] = wrap_to_pi(target);
    }
}
