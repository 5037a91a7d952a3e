//! Mistakes found in the course notes, each with the notes' form, the corrected form, and a numerical
//! check that tells them apart.
//!
//! The notes' formulas are reproduced here *as printed* (functions named `notes_*`) only so that a
//! lesson can show, live, how far they are from the truth. Nothing else in the crate uses them.
//! Equation numbers are the notes' own. The texts are shown in the UI, so they avoid combining
//! accents (egui does not place them): `dθ/dt` rather than θ with a dot.

mod chapter5;

pub use chapter5::*;

use std::f64::consts::PI;

use nalgebra::{DMatrix, DVector, Matrix2, Matrix3, Matrix4, Vector2, Vector3, Vector6};

use crate::NEAR_ZERO;
use crate::angles::wrap_to_pi;
use crate::kinematics::{planar_fk, planar_jacobian};
use crate::manipulability::analyze;
use crate::rotation::{self, EulerOrder, LockedCombination};
use crate::screw::{ScrewError, Twist};
use crate::se3;
use crate::so3::{self, AxisError};
use crate::velocity::{self, VelocityError};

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

// ───────────────────────────── Chapter 3: motion of rigid bodies ─────────────────────────────

/// (3.1.1b): the Plücker moment of a screw axis from the screw coordinates.
pub const PLUCKER_MOMENT: Erratum = Erratum {
    location: "(3.1.1b)",
    notes_say: "Q = S4 − pS2",
    correct: "Q = S5 − pS2 (so that (P, Q, R) = (S4, S5, S6) − p (S1, S2, S3) is the moment q × s)",
};

/// (3.3.12): the exponential of a twist.
pub const SE3_EXPONENTIAL: Erratum = Erratum {
    location: "(3.3.12)",
    notes_say: "bottom row [0, I]: a block I in the bottom-right corner",
    correct: "bottom row [0 0 0 1]: the entry 1 of a 4×4 homogeneous matrix",
};

/// (3.4.2): rotations preserve the inner product.
pub const INNER_PRODUCT: Erratum = Erratum {
    location: "(3.4.2)",
    notes_say: "pᵀq = g(p)ᵀ × g(q)",
    correct: "pᵀq = g(p)ᵀ g(q) (an inner product, no cross product)",
};

/// (3.4.29): the product `R_x,θ R_z,ψ`.
pub const RX_RZ_PRODUCT: Erratum = Erratum {
    location: "(3.4.29)",
    notes_say: "R_x,θ R_z,ψ has row 2 = [0, cθ cψ, −sθ]",
    correct: "row 2 = [cθ sψ, cθ cψ, −sθ]; row 3 = [sθ sψ, sθ cψ, cθ]",
};

/// (3.4.28), lab: a matrix offered as a rotation.
pub const LAB_MATRIX: Erratum = Erratum {
    location: "(3.4.28) lab",
    notes_say: "R = diag(1, −1, 0) is a rotation",
    correct: "det R = 0, so R is not in SO(3); diag(1, −1, −1) is a rotation (by π about x)",
};

/// (3.5.3): Rodrigues' formula written out entry by entry.
pub const RODRIGUES_ENTRY: Erratum = Erratum {
    location: "(3.5.3)",
    notes_say: "entry (1,1) = ω_y² v_θ + c_θ",
    correct: "entry (1,1) = ω_x² v_θ + c_θ (v_θ = 1 − cos θ)",
};

/// (3.5.9a): the middle ZYZ angle.
pub const ZYZ_BETA: Erratum = Erratum {
    location: "(3.5.9a)",
    notes_say: "β = atan2(r33, √(1 − r33²))",
    correct: "β = atan2(√(1 − r33²), r33) (atan2 takes the sine-like argument first)",
};

/// (3.5.10b,c): the second ZYZ solution.
pub const ZYZ_SECOND_SOLUTION: Erratum = Erratum {
    location: "(3.5.10b,c)",
    notes_say: "α = atan2(−r23/sβ, −r13/sβ), γ = atan2(−r32/sβ, r31/sβ) with sβ < 0",
    correct: "α = atan2(−r23, −r13), γ = atan2(−r32, r31); or keep the division by sβ < 0 and drop \
              the minus signs — not both",
};

/// After homework 11: what the ZYZ singularity leaves determined.
pub const ZYZ_SINGULARITY: Erratum = Erratum {
    location: "after HW 11",
    notes_say: "at the singularity only α + β can be determined",
    correct: "at β = 0 only α + γ is determined; at β = π only α − γ",
};

/// (3.6.8): the inverse of a rigid-body motion.
pub const TRANSFORM_INVERSE: Erratum = Erratum {
    location: "(3.6.8)",
    notes_say: "g⁻¹ = (Rᵀp, Rᵀ)",
    correct: "g⁻¹ = (−Rᵀp, Rᵀ)",
};

/// (3.7.11), (3.7.12): the body twist.
pub const BODY_TWIST: Erratum = Erratum {
    location: "(3.7.11), (3.7.12)",
    notes_say: "ω_b from ṘRᵀ; v_b = Rᵀ p ṗ in (3.7.11), −Ṙᵀṗ in (3.7.12); ω_b = (RᵀR)^∨",
    correct: "[ω_b] = RᵀṘ, v_b = Rᵀṗ",
};

/// (3.7.13): the adjoint that maps body to spatial twists.
pub const ADJOINT_BLOCKS: Erratum = Erratum {
    location: "(3.7.13)",
    notes_say: "[[−Ṙ, [p]R], [0, R]] in (v, ω) order",
    correct: "[[R, [p]R], [0, R]] in (v, ω) order; in the app's [ω; v] order Ad = [[R, 0], [[p]R, R]]",
};

/// The errata of chapter 3 (motion of rigid bodies), in the order of the notes.
pub const CHAPTER_3: [Erratum; 12] = [
    PLUCKER_MOMENT,
    SE3_EXPONENTIAL,
    INNER_PRODUCT,
    LAB_MATRIX,
    RX_RZ_PRODUCT,
    RODRIGUES_ENTRY,
    ZYZ_BETA,
    ZYZ_SECOND_SOLUTION,
    ZYZ_SINGULARITY,
    TRANSFORM_INVERSE,
    BODY_TWIST,
    ADJOINT_BLOCKS,
];

/// Checks [`PLUCKER_MOMENT`] for the unit screw through `q` along `s` with pitch `h`
/// ([`Twist::from_axis`]): the moment `(P, Q, R)` read from the screw coordinates, as printed and as
/// corrected, against `q × ŝ`; deviations are Euclidean norms.
///
/// # Errors
/// [`ScrewError`] for a zero or non-finite `s`, or non-finite `q`, `h`.
pub fn check_plucker_moment(
    q: &Vector3<f64>,
    s: &Vector3<f64>,
    h: f64,
) -> Result<ErratumCheck, ScrewError> {
    let screw = Twist::from_axis(q, s, h)?;
    let c = screw.0;
    let reference = q.cross(&s.normalize());
    let notes = Vector3::new(c[3] - h * c[0], c[3] - h * c[1], c[5] - h * c[2]);
    let corrected = Vector3::new(c[3] - h * c[0], c[4] - h * c[1], c[5] - h * c[2]);
    Ok(ErratumCheck {
        erratum: PLUCKER_MOMENT,
        what: "moment of the axis from the screw coordinates against q × s",
        notes_deviation: (notes - reference).norm(),
        corrected_deviation: (corrected - reference).norm(),
    })
}

/// `e^A` by scaling and squaring a 24-term Taylor series — a reference independent of the closed
/// forms.
fn series_exp4(a: &Matrix4<f64>) -> Matrix4<f64> {
    let mut squarings = 0;
    let mut scaled = *a;
    while scaled.norm() > 0.5 && squarings < 64 {
        scaled /= 2.0;
        squarings += 1;
    }
    let mut term = Matrix4::identity();
    let mut sum = term;
    for k in 1..24 {
        term = term * scaled / f64::from(k);
        sum += term;
    }
    for _ in 0..squarings {
        sum = sum * sum;
    }
    sum
}

/// Checks [`SE3_EXPONENTIAL`] for the twist `(ω, v)` (unit `ω = omega/‖omega‖`) and angle `theta`.
///
/// The notes' matrix has a 3 × 3 block `I` under a 3 × 1 column: it is not a matrix at all, let alone
/// a 4 × 4 one that can multiply `(p, 1)`, so its deviation is `∞` (the erratum is structural). The
/// corrected form `[[e^{[ω]θ}, (I − e^{[ω]θ})(ω × v) + ωωᵀvθ], [0 0 0 1]]` (the notes' entries with a
/// single 1) and [`se3::exp`] are compared against the matrix exponential of `[ξ]θ` by scaling and
/// squaring its power series; the corrected deviation is the larger Frobenius norm.
///
/// # Errors
/// [`AxisError`] for a zero or non-finite `omega`.
pub fn check_se3_exponential(
    omega: &Vector3<f64>,
    v: &Vector3<f64>,
    theta: f64,
) -> Result<ErratumCheck, AxisError> {
    let w = so3::unit_axis(omega)?;
    let twist = se3::stack(&w, v);
    let reference = series_exp4(&(se3::hat(&twist) * theta));
    let r = so3::exp(&(w * theta));
    let p = (Matrix3::identity() - r) * w.cross(v) + w * w.dot(v) * theta;
    let closed = se3::from_parts(&r, &p);
    let ours = se3::exp(&(twist * theta));
    Ok(ErratumCheck {
        erratum: SE3_EXPONENTIAL,
        what: "closed-form exponential against the power series of [ξ]θ (a block I is not 4×4)",
        notes_deviation: f64::INFINITY,
        corrected_deviation: (closed - reference).norm().max((ours - reference).norm()),
    })
}

/// Checks [`INNER_PRODUCT`] for the rotation `e^{[ωθ]}` and vectors `p`, `q`: the reference is
/// `pᵀq`; the corrected form `(Rp)ᵀ(Rq)`. The notes' `(Rp) × (Rq)` is a vector, not a number; its
/// deviation is that of its length from `|pᵀq|` (they coincide only when `p` and `q` are at 45° or
/// 135°, or one is zero).
pub fn check_inner_product(
    omega_theta: &Vector3<f64>,
    p: &Vector3<f64>,
    q: &Vector3<f64>,
) -> ErratumCheck {
    let r = so3::exp(omega_theta);
    let reference = p.dot(q);
    let (gp, gq) = (r * p, r * q);
    ErratumCheck {
        erratum: INNER_PRODUCT,
        what: "inner product after a rotation against pᵀq",
        notes_deviation: (gp.cross(&gq).norm() - reference.abs()).abs(),
        corrected_deviation: (gp.dot(&gq) - reference).abs(),
    }
}

/// `R_x,θ R_z,ψ` as printed in (3.4.29).
pub fn notes_rx_rz(theta: f64, psi: f64) -> Matrix3<f64> {
    let (st, ct) = theta.sin_cos();
    let (sp, cp) = psi.sin_cos();
    Matrix3::new(cp, -sp, 0.0, 0.0, ct * cp, -st, st * sp, st * cp, ct)
}

/// Checks [`RX_RZ_PRODUCT`]: the printed and the corrected product against `Rx(θ)·Rz(ψ)` multiplied
/// out by [`rotation::rx`] and [`rotation::rz`]; Frobenius deviations.
pub fn check_rx_rz(theta: f64, psi: f64) -> ErratumCheck {
    let reference = rotation::rx(theta) * rotation::rz(psi);
    let (st, ct) = theta.sin_cos();
    let (sp, cp) = psi.sin_cos();
    let corrected = Matrix3::new(cp, -sp, 0.0, ct * sp, ct * cp, -st, st * sp, st * cp, ct);
    ErratumCheck {
        erratum: RX_RZ_PRODUCT,
        what: "printed product against Rx(θ)·Rz(ψ) multiplied out",
        notes_deviation: (notes_rx_rz(theta, psi) - reference).norm(),
        corrected_deviation: (corrected - reference).norm(),
    }
}

/// The notes' lab matrix (3.4.28), `diag(1, −1, 0)`.
pub fn notes_lab_matrix() -> Matrix3<f64> {
    Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, 0.0))
}

/// Checks [`LAB_MATRIX`]: the deviation of a matrix from the rotation conditions is
/// `‖RᵀR − I‖_F + |det R − 1|`; it is 2 for the notes' `diag(1, −1, 0)` (which
/// [`so3::check_rotation`] rejects as [`so3::NotRotation::Singular`]) and 0 for `diag(1, −1, −1)`.
pub fn check_lab_matrix() -> ErratumCheck {
    let conditions = |m: &Matrix3<f64>| {
        (m.transpose() * m - Matrix3::identity()).norm() + (m.determinant() - 1.0).abs()
    };
    ErratumCheck {
        erratum: LAB_MATRIX,
        what: "RᵀR = I and det R = 1",
        notes_deviation: conditions(&notes_lab_matrix()),
        corrected_deviation: conditions(&Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, -1.0))),
    }
}

/// Rodrigues' matrix as printed in (3.5.3) for a unit axis `w` (entry (1,1) uses `ω_y²`).
pub fn notes_rodrigues(w: &Vector3<f64>, theta: f64) -> Matrix3<f64> {
    let mut m = rodrigues_entries(w, theta);
    let v = 1.0 - theta.cos();
    m[(0, 0)] = w.y * w.y * v + theta.cos();
    m
}

/// Rodrigues' matrix written entry by entry, corrected.
fn rodrigues_entries(w: &Vector3<f64>, theta: f64) -> Matrix3<f64> {
    let (s, c) = theta.sin_cos();
    let v = 1.0 - c;
    let (x, y, z) = (w.x, w.y, w.z);
    Matrix3::new(
        x * x * v + c,
        x * y * v - z * s,
        x * z * v + y * s,
        x * y * v + z * s,
        y * y * v + c,
        y * z * v - x * s,
        x * z * v - y * s,
        y * z * v + x * s,
        z * z * v + c,
    )
}

/// Checks [`RODRIGUES_ENTRY`]: the printed and the corrected entry-by-entry matrices (unit
/// `ω = axis/‖axis‖`) against the partial sum of 64 terms of the exponential series
/// ([`so3::exp_series_partial_sums`]); Frobenius deviations. The two agree when `ω_x² = ω_y²`.
///
/// # Errors
/// [`AxisError`] for a zero or non-finite axis.
pub fn check_rodrigues_entry(axis: &Vector3<f64>, theta: f64) -> Result<ErratumCheck, AxisError> {
    let w = so3::unit_axis(axis)?;
    let series = so3::exp_series_partial_sums(&w, theta, so3::MAX_SERIES_TERMS);
    let reference = series[series.len() - 1];
    Ok(ErratumCheck {
        erratum: RODRIGUES_ENTRY,
        what: "entry-by-entry Rodrigues matrix against the exponential series",
        notes_deviation: (notes_rodrigues(&w, theta) - reference).norm(),
        corrected_deviation: (rodrigues_entries(&w, theta) - reference).norm(),
    })
}

/// ZYZ angles `(α, γ)` from `R` by (3.5.9b,c) for a given `β` (dividing by `sin β`).
fn zyz_outer_angles(r: &Matrix3<f64>, beta: f64) -> (f64, f64) {
    let sb = beta.sin();
    let alpha = (r[(1, 2)] / sb).atan2(r[(0, 2)] / sb);
    let gamma = (r[(2, 1)] / sb).atan2(-r[(2, 0)] / sb);
    (alpha, gamma)
}

/// Checks [`ZYZ_BETA`] at `R = Rz(α) Ry(β) Rz(γ)`: `β` from the printed and the corrected (3.5.9a),
/// then `α`, `γ` from (3.5.9b,c); the deviation is the Frobenius distance of the rebuilt matrix from
/// `R`. `None` within `1e-6` of the singularity (`sin β ≈ 0`, where (3.5.9b,c) divide by zero). The
/// two forms coincide at `β = π/4`, where `atan2(c, s) = atan2(s, c)`.
pub fn check_zyz_beta(alpha: f64, beta: f64, gamma: f64) -> Option<ErratumCheck> {
    let r = rotation::euler_to_matrix(EulerOrder::Zyz, [alpha, beta, gamma]);
    let r33 = r[(2, 2)];
    let root = (1.0 - r33 * r33).max(0.0).sqrt();
    if root < NEAR_ZERO {
        return None;
    }
    let rebuild = |b: f64| {
        let (a, g) = zyz_outer_angles(&r, b);
        (rotation::euler_to_matrix(EulerOrder::Zyz, [a, b, g]) - r).norm()
    };
    Some(ErratumCheck {
        erratum: ZYZ_BETA,
        what: "ZYZ angles from (3.5.9) rebuilt into a matrix, against R",
        notes_deviation: rebuild(r33.atan2(root)),
        corrected_deviation: rebuild(root.atan2(r33)),
    })
}

/// Checks [`ZYZ_SECOND_SOLUTION`] at `R = Rz(α) Ry(β) Rz(γ)`: with `β' = atan2(−√(1 − r33²), r33)`
/// (`sin β' < 0`), `α`, `γ` as printed in (3.5.10b,c) and as corrected; deviations as in
/// [`check_zyz_beta`]. `None` near the singularity.
pub fn check_zyz_second_solution(alpha: f64, beta: f64, gamma: f64) -> Option<ErratumCheck> {
    let r = rotation::euler_to_matrix(EulerOrder::Zyz, [alpha, beta, gamma]);
    let r33 = r[(2, 2)];
    let root = (1.0 - r33 * r33).max(0.0).sqrt();
    if root < NEAR_ZERO {
        return None;
    }
    let b = (-root).atan2(r33);
    let sb = b.sin();
    let notes = [
        (-r[(1, 2)] / sb).atan2(-r[(0, 2)] / sb),
        b,
        (-r[(2, 1)] / sb).atan2(r[(2, 0)] / sb),
    ];
    let corrected = [
        (-r[(1, 2)]).atan2(-r[(0, 2)]),
        b,
        (-r[(2, 1)]).atan2(r[(2, 0)]),
    ];
    let off = |a: [f64; 3]| (rotation::euler_to_matrix(EulerOrder::Zyz, a) - r).norm();
    Some(ErratumCheck {
        erratum: ZYZ_SECOND_SOLUTION,
        what: "second ZYZ solution (sin β < 0) rebuilt into a matrix, against R",
        notes_deviation: off(notes),
        corrected_deviation: off(corrected),
    })
}

/// Checks [`ZYZ_SINGULARITY`] at `β = 0` and `β = π` for `R = Rz(α) Ry(β) Rz(γ)`.
///
/// The notes' claim (only `α + β` determined; with `β` fixed, `α` is then fixed and `γ` free) is
/// tested by moving `γ` by `shift`; the correction by moving `α` and `γ` by `±shift` so that
/// `α + γ` (at `β = 0`) or `α − γ` (at `β = π`) stays fixed. Deviations are the larger Frobenius
/// distance from `R` over both singular `β`. The corrected deviation also includes how far
/// [`rotation::matrix_to_euler`]'s reported combination is from `α + γ` or `α − γ` (wrapped), so a
/// lesson shows the implementation agrees. A `shift` that is a multiple of 2π leaves every matrix
/// unchanged and confirms nothing.
pub fn check_zyz_singularity(alpha: f64, gamma: f64, shift: f64) -> ErratumCheck {
    let zyz = |a: f64, b: f64, g: f64| rotation::euler_to_matrix(EulerOrder::Zyz, [a, b, g]);
    let mut notes: f64 = 0.0;
    let mut corrected: f64 = 0.0;
    for (beta, sign, combination) in [
        (0.0, -1.0, LockedCombination::Sum),
        (PI, 1.0, LockedCombination::Difference),
    ] {
        let r = zyz(alpha, beta, gamma);
        notes = notes.max((zyz(alpha, beta, gamma + shift) - r).norm());
        corrected = corrected.max((zyz(alpha + shift, beta, gamma + sign * shift) - r).norm());
        let expected = if beta == 0.0 {
            alpha + gamma
        } else {
            alpha - gamma
        };
        let reported = rotation::matrix_to_euler(EulerOrder::Zyz, &r)
            .gimbal_lock()
            .filter(|l| l.combination == combination)
            .map_or(f64::INFINITY, |l| wrap_to_pi(l.value - expected).abs());
        corrected = corrected.max(reported);
    }
    ErratumCheck {
        erratum: ZYZ_SINGULARITY,
        what: "members of the one-parameter family of ZYZ angles at β = 0 and β = π, against R",
        notes_deviation: notes,
        corrected_deviation: corrected,
    }
}

/// Checks [`TRANSFORM_INVERSE`] for `T = [[e^{[ωθ]}, p], [0, 1]]`: `‖T g⁻¹ − I‖_F` for the printed
/// and the corrected inverse ([`se3::inverse`]). The notes' form is right only for `p = 0`.
pub fn check_transform_inverse(omega_theta: &Vector3<f64>, p: &Vector3<f64>) -> ErratumCheck {
    let r = so3::exp(omega_theta);
    let t = se3::from_parts(&r, p);
    let notes = se3::from_parts(&r.transpose(), &(r.transpose() * p));
    ErratumCheck {
        erratum: TRANSFORM_INVERSE,
        what: "T times the inverse against I",
        notes_deviation: (t * notes - Matrix4::identity()).norm(),
        corrected_deviation: (t * se3::inverse(&t) - Matrix4::identity()).norm(),
    }
}

/// The pose `T = T₀ e^{[V_b] t}` and its derivative `Ṫ = T [V_b]` under a constant body twist.
fn moving_pose(t0: &Matrix4<f64>, vb: &Vector6<f64>, time: f64) -> (Matrix4<f64>, Matrix4<f64>) {
    let t = velocity::motion_with_body_twist(t0, vb, time);
    (t, velocity::transform_derivative(&t, vb))
}

/// Checks [`BODY_TWIST`] on the motion `T(t) = T₀ e^{[V_b] t}`, whose body twist is `V_b` by
/// construction (the reference). The notes' twist is `ω = (Ṙ Rᵀ)^∨` (3.7.11) with `v = −Ṙᵀ ṗ`
/// (3.7.12) — the printed "Rᵀ p ṗ" multiplies two columns and has no value; the corrected one is
/// [`velocity::body_twist`] (`[ω_b] = RᵀṘ`, `v_b = Rᵀṗ`). Euclidean deviations of the 6-vectors.
///
/// # Errors
/// [`VelocityError`] when `t0` is not a rigid-body transform.
pub fn check_body_twist(
    t0: &Matrix4<f64>,
    vb: &Vector6<f64>,
    time: f64,
) -> Result<ErratumCheck, VelocityError> {
    let (t, t_dot) = moving_pose(t0, vb, time);
    let (r, _) = se3::parts(&t);
    let (r_dot, p_dot) = se3::parts(&t_dot);
    let notes = se3::stack(
        &so3::vee_of_skew_part(&(r_dot * r.transpose())),
        &(-(r_dot.transpose() * p_dot)),
    );
    let corrected = velocity::body_twist(&t, &t_dot)?;
    Ok(ErratumCheck {
        erratum: BODY_TWIST,
        what: "body twist from (R, p) and their derivatives, against the twist of the motion",
        notes_deviation: (notes - vb).norm(),
        corrected_deviation: (corrected - vb).norm(),
    })
}

/// Checks [`ADJOINT_BLOCKS`] on the motion `T(t) = T₀ e^{[V_b] t}`: the reference spatial twist is
/// `(Ṫ T⁻¹)^∨`; the notes' map `(v_s, ω_s) = [[−Ṙ, [p]R], [0, R]] (v_b, ω_b)` and the corrected
/// `Ad_T V_b` ([`se3::adjoint`]) are compared with it in `[ω; v]` order (Euclidean deviations).
pub fn check_adjoint_blocks(t0: &Matrix4<f64>, vb: &Vector6<f64>, time: f64) -> ErratumCheck {
    let (t, t_dot) = moving_pose(t0, vb, time);
    let reference = se3::vee(&(t_dot * se3::inverse(&t)));
    let (r, p) = se3::parts(&t);
    let r_dot = se3::parts(&t_dot).0;
    let (wb, vb_lin) = (se3::angular(vb), se3::linear(vb));
    let notes_v = -(r_dot * vb_lin) + so3::hat(&p) * r * wb;
    let notes = se3::stack(&(r * wb), &notes_v);
    ErratumCheck {
        erratum: ADJOINT_BLOCKS,
        what: "body twist mapped to the spatial frame, against (dT/dt T⁻¹)^∨",
        notes_deviation: (notes - reference).norm(),
        corrected_deviation: (se3::adjoint(&t) * vb - reference).norm(),
    }
}

// ─────────────────────────── Chapter 4: manipulator kinematics (4.1–4.7) ───────────────────────────

/// (4.1.3): the twist of a revolute joint.
pub const REVOLUTE_TWIST: Erratum = Erratum {
    location: "(4.1.3)",
    notes_say: "ξ = (−ω × q, q): the point q in place of the axis ω",
    correct: "ξ = (−ω × q, ω) in (v, ω) order, i.e. S = [ω; −ω × q] in the app's [ω; v] order",
};

/// (4.1.7): the body screw axes.
pub const BODY_SCREWS: Erratum = Erratum {
    location: "(4.1.7)",
    notes_say: "[Bᵢ] = g⁻¹ [ξᵢ] g^i (an undefined right factor; read as M⁻¹[Sᵢ])",
    correct: "[Bᵢ] = M⁻¹ [Sᵢ] M, i.e. Bᵢ = Ad_(M⁻¹) Sᵢ with M = g_st(0)",
};

/// Table 4.1, (4.2.1)–(4.2.5): the Torobo arm's screw table.
pub const TOROBO_TABLE: Erratum = Erratum {
    location: "Table 4.1, (4.2.1)–(4.2.5)",
    notes_say: "ω = (0, 0, l₁ + … + lᵢ) and v = 0 for every joint (columns swapped; all axes along z through the base)",
    correct: "unit ω with v = −ω × q, and axes that alternate as in a real 7-DOF arm (the app's Torobo-like preset)",
};

/// (4.2.6): the rotation of a chain of z rotations.
pub const Z_ROTATION_SIGN: Erratum = Erratum {
    location: "(4.2.6)",
    notes_say: "R(θ) = [[c, s, 0], [s, c, 0], [0, 0, 1]] (+sin in entry (1,2))",
    correct: "R(θ) = [[c, −s, 0], [s, c, 0], [0, 0, 1]] with c, s of θ₁ + … + θ₇",
};

/// (4.6.4): the columns of the space Jacobian.
pub const SPACE_JACOBIAN_COLUMNS: Erratum = Erratum {
    location: "(4.6.4)",
    notes_say: "ξ′ᵢ = Ad of e^[ξ₁]θ₁ ⋯ e^[ξ(l−1)]θ(l−1) for every column",
    correct: "column i uses Ad of e^[S₁]θ₁ ⋯ e^[S(i−1)]θ(i−1) (only the joints before it)",
};

/// (4.6.6b): the columns of the body Jacobian.
pub const BODY_JACOBIAN_COLUMNS: Erratum = Erratum {
    location: "(4.6.6b)",
    notes_say: "ξ*ᵢ = Ad of e^[ξ₁]θ₁ ⋯ e^[ξ(l−1)]θ(l−1) ξᵢ (the spatial product)",
    correct: "column i of J_b = Ad_(e^−[Bₙ]θₙ ⋯ e^−[B(i+1)]θ(i+1)) Bᵢ = Ad⁻¹ of (e^[Sᵢ]θᵢ ⋯ e^[Sₙ]θₙ M) applied to Sᵢ",
};

/// (4.6.10): joint rates from a desired twist.
pub const JACOBIAN_INVERSE: Erratum = Erratum {
    location: "(4.6.10)",
    notes_say: "dθ/dt = (J_s)⁻¹ η_s",
    correct: "only for a square, non-singular J; otherwise the pseudo-inverse J⁺ (least squares) or damped least squares",
};

/// (4.7.4): the shoulder angle of the 2R inverse kinematics.
pub const IK_2R_BETA: Erratum = Erratum {
    location: "(4.7.4)",
    notes_say: "β = acos((r² + l₁² − l₂²)/(2 l₁ l₂))",
    correct: "β = acos((r² + l₁² − l₂²)/(2 l₁ r)) (the law of cosines in the triangle with sides l₁, l₂, r)",
};

/// The chapter-4 kinematics errata, in the notes' order.
pub const CHAPTER_4: [Erratum; 8] = [
    REVOLUTE_TWIST,
    BODY_SCREWS,
    TOROBO_TABLE,
    Z_ROTATION_SIGN,
    SPACE_JACOBIAN_COLUMNS,
    BODY_JACOBIAN_COLUMNS,
    JACOBIAN_INVERSE,
    IK_2R_BETA,
];

/// Checks [`REVOLUTE_TWIST`] for a revolute joint about the unit axis `ω = omega/‖omega‖` through `q`:
/// the reference is the velocity field of the rotation, `ẋ = ω × (x − q)`, at the point `x`; each
/// candidate twist `[ω′; v′]` moves `x` with `v′ + ω′ × x`. The notes' twist puts `q` where `ω` goes.
/// Euclidean deviations of the velocity at `x`.
///
/// # Errors
/// [`AxisError`] for a zero or non-finite axis.
pub fn check_revolute_twist(
    omega: &Vector3<f64>,
    q: &Vector3<f64>,
    x: &Vector3<f64>,
) -> Result<ErratumCheck, AxisError> {
    let w = so3::unit_axis(omega)?;
    let reference = w.cross(&(x - q));
    let v = -w.cross(q);
    let notes = v + q.cross(x);
    let corrected = v + w.cross(x);
    Ok(ErratumCheck {
        erratum: REVOLUTE_TWIST,
        what: "velocity of a point under the joint's twist, against ω × (x − q)",
        notes_deviation: (notes - reference).norm(),
        corrected_deviation: (corrected - reference).norm(),
    })
}

/// Checks [`BODY_SCREWS`] for one joint with screw `s` and home pose `m`, at `theta`: the reference is
/// the space form `e^{[S]θ} M`; the body form `M e^{[B]θ}` is evaluated with `[B] = M⁻¹[S]M`
/// ([`se3::adjoint`]) and with the notes' `M⁻¹[S]` (its exponential by the power series, since it is
/// not in se(3)). Frobenius deviations.
pub fn check_body_screws(s: &Vector6<f64>, m: &Matrix4<f64>, theta: f64) -> ErratumCheck {
    let reference = se3::exp(&(s * theta)) * m;
    let m_inv = se3::inverse(m);
    let b = se3::adjoint(&m_inv) * s;
    let corrected = m * se3::exp(&(b * theta));
    let notes = m * series_exp4(&(m_inv * se3::hat(s) * theta));
    ErratumCheck {
        erratum: BODY_SCREWS,
        what: "body form M e^[B]θ against the space form e^[S]θ M",
        notes_deviation: (notes - reference).norm(),
        corrected_deviation: (corrected - reference).norm(),
    }
}

/// The notes' Table 4.1 for link lengths `l₁ … l₆` (`l₀` unused): joint `i` has `ω = (0, 0, Lᵢ)`
/// with `L₁ = 0`, `Lᵢ = l₁ + … + l_(i−1)`, and `v = 0`, as printed.
pub fn notes_torobo_screws(lengths: &[f64; 6]) -> nalgebra::Matrix6xX<f64> {
    let mut s = nalgebra::Matrix6xX::zeros(7);
    let mut sum = 0.0;
    for i in 0..7 {
        s[(2, i)] = sum;
        if i < 6 {
            sum += lengths[i];
        }
    }
    s
}

/// Checks [`TOROBO_TABLE`]: the rank of the space Jacobian (6 for an arm that can move its tool in
/// every direction) at `theta`, for the notes' table ([`notes_torobo_screws`]) and for `corrected`
/// (the app's Torobo-like preset's screws). Deviations are `6 − rank`: the notes' axes are all
/// parallel to z and through the base axis, so `rank ≤ 1`.
///
/// # Panics
/// If `theta` does not have 7 entries or `corrected` does not have 7 columns.
pub fn check_torobo_table(
    lengths: &[f64; 6],
    corrected: &nalgebra::Matrix6xX<f64>,
    theta: &DVector<f64>,
) -> ErratumCheck {
    let rank = |j: nalgebra::Matrix6xX<f64>| {
        let d = DMatrix::from_column_slice(6, j.ncols(), j.as_slice());
        analyze(&d).map_or(0, |m| m.rank)
    };
    let notes = crate::kinematics::space_jacobian(&notes_torobo_screws(lengths), theta);
    let ours = crate::kinematics::space_jacobian(corrected, theta);
    ErratumCheck {
        erratum: TOROBO_TABLE,
        what: "6 − rank of the space Jacobian (0 when the tool can move in every direction)",
        notes_deviation: 6.0 - rank(notes) as f64,
        corrected_deviation: 6.0 - rank(ours) as f64,
    }
}

/// Checks [`Z_ROTATION_SIGN`] for angles `θ₁ … θ₇`: the reference is the product of the seven
/// rotations about z ([`so3::exp`] of each); Frobenius deviations of the printed and the corrected
/// matrix of the summed angle.
pub fn check_z_rotation_sign(angles: &[f64]) -> ErratumCheck {
    let reference = angles.iter().fold(Matrix3::identity(), |r, &a| {
        r * so3::exp(&(Vector3::z() * a))
    });
    let (s, c) = angles.iter().sum::<f64>().sin_cos();
    let notes = Matrix3::new(c, s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0);
    let corrected = Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0);
    ErratumCheck {
        erratum: Z_ROTATION_SIGN,
        what: "R of the summed angle against the product of the z rotations",
        notes_deviation: (notes - reference).norm(),
        corrected_deviation: (corrected - reference).norm(),
    }
}

/// The space (or, with `body`, the body) Jacobian by central finite differences of the space form:
/// column `i` is `log(T(θ + h eᵢ) T(θ − h eᵢ)⁻¹)^∨ / 2h` (space) or `log(T(θ − h eᵢ)⁻¹ T(θ + h eᵢ))^∨ / 2h`
/// (body) — a reference independent of the closed forms.
pub fn finite_difference_jacobian(
    m: &Matrix4<f64>,
    slist: &nalgebra::Matrix6xX<f64>,
    theta: &DVector<f64>,
    body: bool,
) -> nalgebra::Matrix6xX<f64> {
    let h = 1e-6;
    let n = theta.len();
    let mut j = nalgebra::Matrix6xX::zeros(n);
    for i in 0..n {
        let mut plus = theta.clone();
        let mut minus = theta.clone();
        plus[i] += h;
        minus[i] -= h;
        let tp = crate::kinematics::poe_space(m, slist, &plus);
        let tm = crate::kinematics::poe_space(m, slist, &minus);
        let rel = if body {
            se3::inverse(&tm) * tp
        } else {
            tp * se3::inverse(&tm)
        };
        j.set_column(i, &(se3::log(&rel) / (2.0 * h)));
    }
    j
}

/// Checks [`SPACE_JACOBIAN_COLUMNS`] for the chain `(m, slist)` at `theta`: the reference is
/// [`finite_difference_jacobian`]; the notes' form maps every column `i ≥ 2` with the product of the
/// first `n − 1` exponentials; the corrected one is [`crate::kinematics::space_jacobian`]. Frobenius
/// deviations (the finite differences are good to about `1e-8`).
///
/// # Panics
/// If `theta.len()` differs from the number of columns of `slist`.
pub fn check_space_jacobian_columns(
    m: &Matrix4<f64>,
    slist: &nalgebra::Matrix6xX<f64>,
    theta: &DVector<f64>,
) -> ErratumCheck {
    let reference = finite_difference_jacobian(m, slist, theta, false);
    let n = theta.len();
    let mut head = theta.clone();
    if n > 0 {
        head[n - 1] = 0.0;
    }
    let all_but_last = crate::kinematics::poe_space(&Matrix4::identity(), slist, &head);
    let ad = se3::adjoint(&all_but_last);
    let mut notes = nalgebra::Matrix6xX::zeros(n);
    for i in 0..n {
        let s: Vector6<f64> = slist.fixed_view::<6, 1>(0, i).into_owned();
        notes.set_column(i, &if i == 0 { s } else { ad * s });
    }
    ErratumCheck {
        erratum: SPACE_JACOBIAN_COLUMNS,
        what: "space Jacobian against finite differences of the forward kinematics",
        notes_deviation: (notes - &reference).norm(),
        corrected_deviation: (crate::kinematics::space_jacobian(slist, theta) - reference).norm(),
    }
}

/// Checks [`BODY_JACOBIAN_COLUMNS`] for the chain `(m, slist)` at `theta`: the reference is the body
/// [`finite_difference_jacobian`]; the notes' columns are `Ad_(e^[S₁]θ₁⋯e^[S(n−1)]θ(n−1)) Sᵢ` (the
/// spatial product, as printed); the corrected ones [`crate::kinematics::body_jacobian`] of
/// `Bᵢ = Ad_(M⁻¹) Sᵢ`. Frobenius deviations.
///
/// # Panics
/// If `theta.len()` differs from the number of columns of `slist`.
pub fn check_body_jacobian_columns(
    m: &Matrix4<f64>,
    slist: &nalgebra::Matrix6xX<f64>,
    theta: &DVector<f64>,
) -> ErratumCheck {
    let reference = finite_difference_jacobian(m, slist, theta, true);
    let n = theta.len();
    let mut head = theta.clone();
    if n > 0 {
        head[n - 1] = 0.0;
    }
    let ad = se3::adjoint(&crate::kinematics::poe_space(
        &Matrix4::identity(),
        slist,
        &head,
    ));
    let notes = ad * slist;
    let blist = se3::adjoint(&se3::inverse(m)) * slist;
    ErratumCheck {
        erratum: BODY_JACOBIAN_COLUMNS,
        what: "body Jacobian against finite differences of the forward kinematics",
        notes_deviation: (notes - &reference).norm(),
        corrected_deviation: (crate::kinematics::body_jacobian(&blist, theta) - reference).norm(),
    }
}

/// Checks [`JACOBIAN_INVERSE`] for a Jacobian `j` (`6 × n`) and a desired twist: the reference is the
/// twist itself; the corrected rates `θ̇ = J⁺ η` (SVD pseudo-inverse) reproduce it when it is reachable
/// (`‖J θ̇ − η‖`, the least-squares residual otherwise); the notes' `J⁻¹ η` exists only for a square,
/// invertible `J` — its deviation is `∞` otherwise (a 6 × 7 arm, or a singular configuration).
pub fn check_jacobian_inverse(j: &nalgebra::Matrix6xX<f64>, twist: &Vector6<f64>) -> ErratumCheck {
    let d = DMatrix::from_column_slice(6, j.ncols(), j.as_slice());
    let eta = DVector::from_column_slice(twist.as_slice());
    let notes = if d.is_square() {
        d.clone()
            .try_inverse()
            .filter(|inv| inv.iter().all(|x| x.is_finite()))
            .map_or(f64::INFINITY, |inv| (&d * (inv * &eta) - &eta).norm())
    } else {
        f64::INFINITY
    };
    let svd = d.clone().svd(true, true);
    let tol = crate::manipulability::rank_tolerance(svd.singular_values.max());
    let corrected = svd
        .pseudo_inverse(tol)
        .map_or(f64::INFINITY, |pinv| (&d * (pinv * &eta) - &eta).norm());
    ErratumCheck {
        erratum: JACOBIAN_INVERSE,
        what: "J times the joint rates against the desired twist (∞ where the inverse does not exist)",
        notes_deviation: notes,
        corrected_deviation: corrected,
    }
}

/// The notes' 2R inverse kinematics (4.7.3)–(4.7.4) with `β` as printed (`printed = true`) or
/// corrected: `θ₂ = π ∓ α`, `α = acos((l₁² + l₂² − r²)/(2 l₁ l₂))`, `θ₁ = atan2(y, x) ± β` with
/// matching signs. Returns both branches (`NaN` where an `acos` argument leaves `[−1, 1]`).
pub fn notes_ik_2r(l1: f64, l2: f64, x: f64, y: f64, printed: bool) -> [[f64; 2]; 2] {
    let r = x.hypot(y);
    let alpha = ((l1 * l1 + l2 * l2 - r * r) / (2.0 * l1 * l2)).acos();
    let denominator = if printed { 2.0 * l1 * l2 } else { 2.0 * l1 * r };
    let beta = ((r * r + l1 * l1 - l2 * l2) / denominator).acos();
    let phi = y.atan2(x);
    [[phi - beta, PI - alpha], [phi + beta, PI + alpha]]
}

/// Checks [`IK_2R_BETA`] for the target `(x, y)` of a 2R arm: the reference is the target; each form's
/// two branches are put through the forward kinematics and the larger tip error is the deviation
/// (`NaN` — no angle at all — when the printed `acos` argument leaves `[−1, 1]`).
pub fn check_ik_2r_beta(l1: f64, l2: f64, x: f64, y: f64) -> ErratumCheck {
    let error = |sols: [[f64; 2]; 2]| {
        sols.iter()
            .map(|s| {
                let (px, py, _) = planar_fk(&[l1, l2], s);
                (px - x).hypot(py - y)
            })
            .fold(
                0.0,
                |a: f64, e| if e.is_nan() { f64::NAN } else { a.max(e) },
            )
    };
    ErratumCheck {
        erratum: IK_2R_BETA,
        what: "tip of both IK branches against the target",
        notes_deviation: error(notes_ik_2r(l1, l2, x, y, true)),
        corrected_deviation: error(notes_ik_2r(l1, l2, x, y, false)),
    }
}

#[cfg(test)]
#[allow(clippy::float_cmp, reason = "tests compare exact values on purpose")]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn every_chapter_3_erratum_is_confirmed_at_a_generic_configuration() {
        let (q, s) = (Vector3::new(1.0, -2.0, 0.5), Vector3::new(0.3, 0.4, 1.0));
        let w = Vector3::new(0.4, -0.9, 0.2);
        let t0 = se3::from_parts(
            &so3::exp(&Vector3::new(0.3, 1.1, -0.4)),
            &Vector3::new(1.0, 2.0, -1.5),
        );
        let vb = Vector6::new(0.2, -0.7, 0.5, 1.0, 0.3, -0.8);
        let checks = [
            check_plucker_moment(&q, &s, 0.7).unwrap(),
            check_se3_exponential(&w, &Vector3::new(1.0, 0.5, -2.0), 2.3).unwrap(),
            check_inner_product(&w, &q, &s),
            check_lab_matrix(),
            check_rx_rz(0.7, -1.2),
            check_rodrigues_entry(&w, 1.9).unwrap(),
            check_zyz_beta(0.4, 1.2, -0.8).unwrap(),
            check_zyz_second_solution(0.4, 1.2, -0.8).unwrap(),
            check_zyz_singularity(0.4, -0.8, 0.6),
            check_transform_inverse(&w, &q),
            check_body_twist(&t0, &vb, 0.7).unwrap(),
            check_adjoint_blocks(&t0, &vb, 0.7),
        ];
        for (check, erratum) in checks.iter().zip(CHAPTER_3) {
            assert_eq!(check.erratum, erratum);
            assert!(check.confirms(1e-9), "{check:?}");
        }
        // Where the forms coincide, the check says so instead of confirming.
        assert!(!check_zyz_beta(0.4, PI / 4.0, -0.8).unwrap().confirms(1e-9));
        assert!(check_zyz_beta(0.4, 0.0, 0.1).is_none());
        assert!(check_plucker_moment(&q, &Vector3::zeros(), 0.0).is_err());
    }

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

    #[test]
    fn every_chapter_4_erratum_is_confirmed_at_a_generic_configuration() {
        use crate::robot::{JointKind, Robot};
        // A 6R arm with offsets (shoulder, elbow and wrist axes in several directions).
        let axes = [
            (
                JointKind::Revolute,
                Vector3::z(),
                Vector3::new(0.0, 0.0, 0.3),
            ),
            (
                JointKind::Revolute,
                Vector3::y(),
                Vector3::new(0.0, 0.1, 0.3),
            ),
            (
                JointKind::Revolute,
                Vector3::y(),
                Vector3::new(0.4, 0.1, 0.3),
            ),
            (
                JointKind::Revolute,
                Vector3::x(),
                Vector3::new(0.7, 0.0, 0.35),
            ),
            (
                JointKind::Revolute,
                Vector3::y(),
                Vector3::new(0.7, 0.0, 0.35),
            ),
            (
                JointKind::Prismatic,
                Vector3::x(),
                Vector3::new(0.8, 0.0, 0.35),
            ),
        ];
        let mut m = Matrix4::identity();
        m[(0, 3)] = 0.9;
        m[(2, 3)] = 0.35;
        let arm = Robot::from_axes("test", &axes, m).unwrap();
        let theta = DVector::from_vec(vec![0.3, -0.7, 1.1, 0.4, -0.9, 0.2]);
        let j = crate::kinematics::space_jacobian(arm.space_screws(), &theta);
        // The corrected Torobo-like table: alternating z / y axes up a column.
        let mut alt = nalgebra::Matrix6xX::zeros(7);
        for i in 0..7 {
            let w = if i % 2 == 0 {
                Vector3::z()
            } else {
                Vector3::y()
            };
            let q = Vector3::new(0.0, 0.0, 0.3 * i as f64);
            alt.set_column(i, &crate::robot::revolute_screw(&w, &q));
        }
        let theta7 = DVector::from_vec(vec![0.2, 0.5, -0.3, 0.9, 0.4, -0.6, 0.1]);
        let checks = [
            check_revolute_twist(
                &Vector3::new(0.2, 1.0, -0.3),
                &Vector3::new(1.0, -0.5, 2.0),
                &Vector3::new(0.3, 0.3, -1.0),
            )
            .unwrap(),
            check_body_screws(&arm.space_screw(1), &m, 0.8),
            check_torobo_table(&[0.3, 0.3, 0.3, 0.3, 0.3, 0.3], &alt, &theta7),
            check_z_rotation_sign(&[0.2, 0.3, -0.1, 0.4, 0.1, 0.2, 0.3]),
            check_space_jacobian_columns(&m, arm.space_screws(), &theta),
            check_body_jacobian_columns(&m, arm.space_screws(), &theta),
            check_jacobian_inverse(
                &crate::kinematics::space_jacobian(&alt, &theta7),
                &Vector6::new(0.1, -0.2, 0.3, 0.5, 0.1, -0.4),
            ),
            check_ik_2r_beta(1.0, 0.8, 1.2, 0.7),
        ];
        for (check, erratum) in checks.iter().zip(CHAPTER_4) {
            assert_eq!(check.erratum, erratum);
            assert!(check.confirms(1e-6), "{check:?}");
        }
        // A square, regular Jacobian: both forms of (4.6.10) agree.
        let c = check_jacobian_inverse(&j, &Vector6::new(0.1, -0.2, 0.3, 0.5, 0.1, -0.4));
        assert!(
            c.notes_deviation < 1e-9 && c.corrected_deviation < 1e-9,
            "{c:?}"
        );
    }
}
