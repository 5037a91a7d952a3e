//! The chapter-5 errata (§5.3, the double pendulum), each checked against a reference computed
//! from the notes' own, correct, energies (5.3.4)–(5.3.5) by central differences — independent of
//! both the printed and the corrected closed forms ([`crate::double_pendulum`]).

use nalgebra::{Matrix2, Vector2};

use super::{Erratum, ErratumCheck};
use crate::double_pendulum::DoublePendulum;

/// (5.3.10): the derivative of the Lagrangian with respect to `θ₁`.
pub const PENDULUM_LAGRANGIAN_DERIVATIVE: Erratum = Erratum {
    location: "(5.3.10)",
    notes_say: "∂L/∂θ₁ = −m₂l₁l₂ θ₁' θ₂' sin(θ₁ − θ₂) − (m₁ + m₂) g l₁ sin θ₁ + m₂l₁l₂ θ₁' θ₂' sin(θ₁ − θ₂) − m₂ g l₂ sin θ₂ (the velocity terms cancel, and θ₂'s gravity appears)",
    correct: "∂L/∂θ₁ = −m₂l₁l₂ θ₁' θ₂' sin(θ₁ − θ₂) − (m₁ + m₂) g l₁ sin θ₁ (θ' = dθ/dt)",
};

/// (5.3.12), (5.3.13): the mass matrix.
pub const PENDULUM_MASS_MATRIX: Erratum = Erratum {
    location: "(5.3.12), (5.3.13)",
    notes_say: "M = diag((m₁ + m₂)l₁² + m₂l₁l₂ cos(θ₁ − θ₂), m₂l₂ + m₂l₁l₂ cos(θ₁ − θ₂))",
    correct: "M = [[(m₁ + m₂)l₁², m₂l₁l₂ cos(θ₁ − θ₂)], [m₂l₁l₂ cos(θ₁ − θ₂), m₂l₂²]]: the coupling off the diagonal, l₂ squared",
};

/// (5.3.14): the gravity terms, printed as "potential energies".
pub const PENDULUM_GRAVITY: Erratum = Erratum {
    location: "(5.3.14)",
    notes_say: "V = (−(m₁ + m₂) g l₁ sin θ₁, m₂ g l₂ sin θ₂), called the potential energies",
    correct: "the gravity torques ∂V/∂θ = ((m₁ + m₂) g l₁ sin θ₁, m₂ g l₂ sin θ₂): the first sign flipped; the potential energy itself is (5.3.5)",
};

/// The chapter-5 errata, in the notes' order.
pub const CHAPTER_5: [Erratum; 3] = [
    PENDULUM_LAGRANGIAN_DERIVATIVE,
    PENDULUM_MASS_MATRIX,
    PENDULUM_GRAVITY,
];

const STEP: f64 = 1e-5;

/// `T` of (5.3.4), as printed (correct).
fn kinetic(p: &DoublePendulum, theta: &Vector2<f64>, dtheta: &Vector2<f64>) -> f64 {
    let (m1, m2, l1, l2, _) = p.parameters();
    0.5 * m1 * l1 * l1 * dtheta[0] * dtheta[0]
        + 0.5
            * m2
            * (l1 * l1 * dtheta[0] * dtheta[0]
                + l2 * l2 * dtheta[1] * dtheta[1]
                + 2.0 * l1 * l2 * dtheta[0] * dtheta[1] * (theta[0] - theta[1]).cos())
}

/// `V` of (5.3.5), as printed (correct).
fn potential(p: &DoublePendulum, theta: &Vector2<f64>) -> f64 {
    let (m1, m2, l1, l2, g) = p.parameters();
    -m1 * g * l1 * theta[0].cos() - m2 * g * (l1 * theta[0].cos() + l2 * theta[1].cos())
}

fn nudge(v: &Vector2<f64>, i: usize, h: f64) -> Vector2<f64> {
    let mut out = *v;
    out[i] += h;
    out
}

/// Checks [`PENDULUM_LAGRANGIAN_DERIVATIVE`] at a state: the reference is a central difference of
/// `L = T − V` in `θ₁`. Absolute deviations.
pub fn check_pendulum_lagrangian_derivative(
    p: &DoublePendulum,
    theta: &Vector2<f64>,
    dtheta: &Vector2<f64>,
) -> ErratumCheck {
    let (m1, m2, l1, l2, g) = p.parameters();
    let lagrangian = |th: &Vector2<f64>| kinetic(p, th, dtheta) - potential(p, th);
    let reference =
        (lagrangian(&nudge(theta, 0, STEP)) - lagrangian(&nudge(theta, 0, -STEP))) / (2.0 * STEP);
    let velocity = m2 * l1 * l2 * dtheta[0] * dtheta[1] * (theta[0] - theta[1]).sin();
    let corrected = -velocity - (m1 + m2) * g * l1 * theta[0].sin();
    let notes =
        -velocity - (m1 + m2) * g * l1 * theta[0].sin() + velocity - m2 * g * l2 * theta[1].sin();
    ErratumCheck {
        erratum: PENDULUM_LAGRANGIAN_DERIVATIVE,
        what: "∂L/∂θ₁ against a central difference of L = T − V",
        notes_deviation: (notes - reference).abs(),
        corrected_deviation: (corrected - reference).abs(),
    }
}

/// Checks [`PENDULUM_MASS_MATRIX`] at `θ`: the reference is the Hessian of `T` in the velocities
/// (`T` is quadratic in them, so central differences of step 1 are exact up to rounding).
/// Frobenius deviations.
pub fn check_pendulum_mass_matrix(p: &DoublePendulum, theta: &Vector2<f64>) -> ErratumCheck {
    let t = |w: &Vector2<f64>| kinetic(p, theta, w);
    let zero = Vector2::zeros();
    let reference = Matrix2::from_fn(|i, j| {
        let e = |k: usize| nudge(&zero, k, 1.0);
        if i == j {
            t(&e(i)) * 2.0
        } else {
            t(&(e(i) + e(j))) - t(&e(i)) - t(&e(j))
        }
    });
    ErratumCheck {
        erratum: PENDULUM_MASS_MATRIX,
        what: "M against the Hessian of the kinetic energy (5.3.4) in the velocities",
        notes_deviation: (p.notes_mass_matrix(theta) - reference).norm(),
        corrected_deviation: (p.mass_matrix(theta) - reference).norm(),
    }
}

/// Checks [`PENDULUM_GRAVITY`] at `θ`: the reference is a central difference of the potential
/// energy (5.3.5). Euclidean deviations.
pub fn check_pendulum_gravity(p: &DoublePendulum, theta: &Vector2<f64>) -> ErratumCheck {
    let reference = Vector2::from_fn(|i, _| {
        (potential(p, &nudge(theta, i, STEP)) - potential(p, &nudge(theta, i, -STEP)))
            / (2.0 * STEP)
    });
    ErratumCheck {
        erratum: PENDULUM_GRAVITY,
        what: "the gravity torques against a central difference of V (5.3.5)",
        notes_deviation: (p.notes_gravity_terms(theta) - reference).norm(),
        corrected_deviation: (p.gravity_terms(theta) - reference).norm(),
    }
}
