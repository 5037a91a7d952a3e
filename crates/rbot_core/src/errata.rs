//! Mistakes found in the course notes, each with the notes' form, the corrected form, and a numerical
//! check that tells them apart.
//!
//! The notes' formulas are reproduced here *as printed* (functions named `notes_*`) only so that a
//! lesson can show, live, how far they are from the truth. Nothing else in the crate uses them.
//! Equation numbers are the notes' own. The texts are shown in the UI, so they avoid combining
//! accents (egui does not place them): `dθ/dt` rather than θ with a dot.

use nalgebra::{DMatrix, DVector, Matrix2, Matrix3, Vector2};

use crate::kinematics::{planar_fk, planar_jacobian};
use crate::manipulability::analyze;

/// One erratum: where it is, what the notes say, and the correct form.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Erratum {
    /// Equation or section of the notes, e.g. `"(4.5.1a)"`.
    pub location: &'static str,
    /// The notes' form, as printed.
    pub notes_say: &'static str,
    /// The corrected form.
    pub correct: &'static str,
}

/// The result of checking one erratum numerically at one configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct ErratumCheck {
    /// The erratum checked.
    pub erratum: Erratum,
    /// What was compared, in one sentence.
    pub what: &'static str,
    /// Deviation of the notes' form from the reference (large when the erratum is real).
    pub notes_deviation: f64,
    /// Deviation of the corrected form from the reference (rounding-sized when the correction holds).
    pub corrected_deviation: f64,
}

impl ErratumCheck {
    /// `true` when the corrected form agrees with the reference within `tol` and the notes' form does
    /// not: the erratum is confirmed at this configuration.
    pub fn confirms(&self, tol: f64) -> bool {
        self.corrected_deviation <= tol
            && (self.notes_deviation > tol || self.notes_deviation.is_nan())
    }
}

/// (4.5.1a): the planar 2R tip `x` coordinate.
pub const FK_2R: Erratum = Erratum {
    location: "(4.5.1a)",
    notes_say: "g₁ = l₁ cos θ₁ + l₂",
    correct: "g₁ = l₁ cos θ₁ + l₂ cos(θ₁ + θ₂)",
};

/// (4.5.2a), (4.5.3): the planar 2R Jacobian.
pub const JACOBIAN_2R: Erratum = Erratum {
    location: "(4.5.2a), (4.5.3)",
    notes_say: "J = [[−l₁s₁, 0], [l₁c₁ + l₂c₁₂, l₂ (dθ₂/dt) c₁₂]]",
    correct: "J = [[−l₁s₁ − l₂s₁₂, −l₂s₁₂], [l₁c₁ + l₂c₁₂, l₂c₁₂]] (no joint velocity inside J)",
};

/// (4.5.5), (4.5.6): the manipulability measure and ellipsoid.
pub const ELLIPSOID: Erratum = Erratum {
    location: "(4.5.5), (4.5.6)",
    notes_say: "(4.5.5) ‖dθ/dt‖ ≤ 1 is called the measure; the ellipsoid uses J⁻ᵀJ⁻¹",
    correct: "‖dθ/dt‖ ≤ 1 is the joint-speed bound; the measure is w = √det(J Jᵀ); the ellipsoid is \
              vᵀ(J Jᵀ)⁻¹v ≤ 1, which holds for any J of full row rank, square or not",
};

/// The planar 2R forward kinematics as printed in (4.5.1a): `(l₁ cos θ₁ + l₂, l₁ sin θ₁ + l₂ sin(θ₁ + θ₂))`.
pub fn notes_fk_2r(l1: f64, l2: f64, theta1: f64, theta2: f64) -> (f64, f64) {
    (
        l1 * theta1.cos() + l2,
        l1 * theta1.sin() + l2 * (theta1 + theta2).sin(),
    )
}

/// The planar 2R Jacobian as printed in (4.5.3); it needs the joint velocity `θ̇₂`, a sign that it
/// is not a Jacobian.
pub fn notes_jacobian_2r(
    l1: f64,
    l2: f64,
    theta1: f64,
    theta2: f64,
    theta2_dot: f64,
) -> Matrix2<f64> {
    let c12 = (theta1 + theta2).cos();
    Matrix2::new(
        -l1 * theta1.sin(),
        0.0,
        l1 * theta1.cos() + l2 * c12,
        l2 * theta2_dot * c12,
    )
}

/// Tip of a planar 2R arm by composing homogeneous transforms `Rot(θ₁) Trans(l₁, 0) Rot(θ₂) Trans(l₂, 0)`
/// — a reference independent of [`planar_fk`].
pub fn composed_fk_2r(l1: f64, l2: f64, theta1: f64, theta2: f64) -> (f64, f64) {
    let rot = |a: f64| {
        let (s, c) = a.sin_cos();
        Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
    };
    let trans = |x: f64| Matrix3::new(1.0, 0.0, x, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0);
    let t = rot(theta1) * trans(l1) * rot(theta2) * trans(l2);
    (t[(0, 2)], t[(1, 2)])
}

/// Checks [`FK_2R`]: the notes' and the corrected tip against [`composed_fk_2r`]; deviations are
/// Euclidean distances.
pub fn check_fk_2r(l1: f64, l2: f64, theta1: f64, theta2: f64) -> ErratumCheck {
    let v = |(x, y): (f64, f64)| Vector2::new(x, y);
    let reference = v(composed_fk_2r(l1, l2, theta1, theta2));
    let notes = v(notes_fk_2r(l1, l2, theta1, theta2));
    let (x, y, _) = planar_fk(&[l1, l2], &[theta1, theta2]);
    ErratumCheck {
        erratum: FK_2R,
        what: "tip position against a product of homogeneous transforms",
        notes_deviation: (notes - reference).norm(),
        corrected_deviation: (Vector2::new(x, y) - reference).norm(),
    }
}

/// Central finite-difference Jacobian of [`composed_fk_2r`], step `h` (radians).
fn finite_difference_jacobian_2r(
    l1: f64,
    l2: f64,
    theta1: f64,
    theta2: f64,
    h: f64,
) -> Matrix2<f64> {
    let diff = |dt1: f64, dt2: f64| {
        let (xp, yp) = composed_fk_2r(l1, l2, theta1 + dt1, theta2 + dt2);
        let (xm, ym) = composed_fk_2r(l1, l2, theta1 - dt1, theta2 - dt2);
        Vector2::new(xp - xm, yp - ym) / (2.0 * h)
    };
    Matrix2::from_columns(&[diff(h, 0.0), diff(0.0, h)])
}

/// Checks [`JACOBIAN_2R`]: both Jacobians against central finite differences of the independently
/// composed forward kinematics (step 1e-6 rad); deviations are Frobenius norms. The notes' form is
/// evaluated with `θ̇₂ = theta2_dot`.
pub fn check_jacobian_2r(
    l1: f64,
    l2: f64,
    theta1: f64,
    theta2: f64,
    theta2_dot: f64,
) -> ErratumCheck {
    let reference = finite_difference_jacobian_2r(l1, l2, theta1, theta2, 1e-6);
    let notes = notes_jacobian_2r(l1, l2, theta1, theta2, theta2_dot);
    let ours = planar_jacobian(&[l1, l2], &[theta1, theta2]);
    let ours = Matrix2::new(ours[(0, 0)], ours[(0, 1)], ours[(1, 0)], ours[(1, 1)]);
    ErratumCheck {
        erratum: JACOBIAN_2R,
        what: "Jacobian against finite differences of forward kinematics",
        notes_deviation: (notes - reference).norm(),
        corrected_deviation: (ours - reference).norm(),
    }
}

/// Condition number above which [`check_ellipsoid`] declines to check: `(J Jᵀ)⁻¹` is then dominated by
/// rounding and its comparison would measure the floating point, not the formula.
pub const ELLIPSOID_CHECK_MAX_CONDITION: f64 = 1e8;

/// Checks [`ELLIPSOID`] for a planar arm of any number of links (a `2 × n` Jacobian, not invertible
/// for `n ≠ 2`).
///
/// The reference is the image of the unit joint-speed sphere: its boundary is reached by unit `θ̇`
/// in the row space of `J`, and every `v = J θ̇` there must satisfy `vᵀ (J Jᵀ)⁻¹ v = 1`. The quadratic
/// form is evaluated from the SVD as `Σᵢ (uᵢᵀ v)² / σᵢ²` (no explicit inverse), so the corrected
/// deviation — the largest `|vᵀ (J Jᵀ)⁻¹ v − 1|` over `samples` boundary points — is rounding-sized
/// whenever the correction holds. The notes' form needs `J⁻¹`: for a non-square `J` it does not exist
/// and its deviation is `∞`; for a square, regular `J` it coincides with the corrected form
/// (`J⁻ᵀ J⁻¹ = (J Jᵀ)⁻¹`), which is why the erratum is about generality. (The notes' (4.5.5) quantity
/// `‖θ̇‖` is 1 for every sample, whatever the pose — a bound, not a measure; compare
/// [`crate::manipulability::yoshikawa`].)
///
/// Returns `None` at or near a singular pose (condition number above
/// [`ELLIPSOID_CHECK_MAX_CONDITION`]), where `J Jᵀ` has no (trustworthy) inverse.
pub fn check_ellipsoid(lengths: &[f64], q: &[f64], samples: usize) -> Option<ErratumCheck> {
    let j = planar_jacobian(lengths, q);
    let m = analyze(&j).ok()?;
    if m.is_singular() || m.condition_number > ELLIPSOID_CHECK_MAX_CONDITION {
        return None;
    }
    let v_t = j.clone().svd(false, true).v_t?;
    // The first two rows of Vᵀ span the row space of J.
    let (r1, r2) = (v_t.row(0).transpose(), v_t.row(1).transpose());
    let quadratic_form = |v: &DVector<f64>| {
        (0..m.task_dim())
            .map(|i| {
                let along = m.axes.column(i).dot(v);
                along * along / (m.singular_values[i] * m.singular_values[i])
            })
            .sum::<f64>()
    };
    let notes_form: Option<DMatrix<f64>> = if j.is_square() {
        j.clone().try_inverse().map(|ji| ji.transpose() * ji)
    } else {
        None
    };
    let samples = samples.max(4);
    let mut corrected: f64 = 0.0;
    let mut notes: f64 = if notes_form.is_some() {
        0.0
    } else {
        f64::INFINITY
    };
    for k in 0..samples {
        let t = std::f64::consts::TAU * (k as f64) / (samples as f64);
        let v = &j * (&r1 * t.cos() + &r2 * t.sin());
        corrected = corrected.max((quadratic_form(&v) - 1.0).abs());
        if let Some(a) = &notes_form {
            notes = notes.max(((v.transpose() * a * &v)[(0, 0)] - 1.0).abs());
        }
    }
    Some(ErratumCheck {
        erratum: ELLIPSOID,
        what: "boundary of the image of ‖dθ/dt‖ = 1 against the ellipsoid's quadratic form",
        notes_deviation: notes,
        corrected_deviation: corrected,
    })
}

/// The errata of the section on planar singularities and the manipulability ellipsoid (§4.5).
pub const SECTION_4_5: [Erratum; 3] = [FK_2R, JACOBIAN_2R, ELLIPSOID];

#[cfg(test)]
#[allow(clippy::float_cmp, reason = "tests compare exact values on purpose")]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn the_notes_fk_is_wrong_and_ours_is_right() {
        let c = check_fk_2r(1.0, 0.8, 0.4, 1.1);
        assert!(c.confirms(1e-12), "{c:?}");
    }

    #[test]
    fn the_notes_jacobian_is_wrong_for_any_joint_speed() {
        for theta2_dot in [0.0, 1.0, -2.5] {
            let c = check_jacobian_2r(1.0, 0.8, 0.4, 1.1, theta2_dot);
            assert!(c.confirms(1e-8), "{c:?}");
        }
    }

    #[test]
    fn the_ellipsoid_form_holds_for_a_non_square_jacobian() {
        let c = check_ellipsoid(&[1.0, 1.0, 0.5], &[0.2, 0.9, -0.4], 64).unwrap();
        assert!(c.corrected_deviation < 1e-10, "{c:?}");
        assert!(
            c.notes_deviation.is_infinite(),
            "no inverse of a 2×3 J: {c:?}"
        );
        // For a square, regular J both forms coincide (the erratum is about generality).
        let c = check_ellipsoid(&[1.0, 1.0], &[0.2, 0.9], 64).unwrap();
        assert!(
            c.corrected_deviation < 1e-10 && c.notes_deviation < 1e-10,
            "{c:?}"
        );
        // Singular, and so close to singular that the inverse is rounding noise: no check.
        assert!(check_ellipsoid(&[1.0, 1.0], &[0.2, 0.0], 8).is_none());
        assert!(check_ellipsoid(&[1.0, 1.0, 1.0], &[0.0, 1e-9, 0.0], 8).is_none());
        // Near, but checkable: still exact.
        let c = check_ellipsoid(&[1.0, 1.0, 1.0], &[0.0, 1e-3, 0.0], 64).unwrap();
        assert!(c.corrected_deviation < 1e-6, "{c:?}");
    }
}
