//! Shared checks of the core's identities, run by proptest natively (`properties.rs`) and by a
//! seeded sampler both natively and in the browser (`sampled_properties.rs`).
//!
//! Each check returns `Err(description)` on failure so that both drivers can report the inputs.

#![allow(
    dead_code,
    reason = "each test binary uses a subset of the shared checks"
)]
#![allow(
    clippy::needless_range_loop,
    reason = "indices mirror σᵢ in the formulas"
)]
#![allow(
    clippy::float_cmp,
    reason = "exact zeros at singularities are the contract under test"
)]

pub mod arms;
pub mod dynamics;
pub mod ik;
pub mod planning;
pub mod rigid;
pub mod robots;

use nalgebra::{DMatrix, DVector, SymmetricEigen};
use rbot_core::kinematics::{planar_fk, planar_jacobian, planar_joint_positions};
use rbot_core::manipulability::{analyze, yoshikawa};

/// Runs `check` on `n` samples drawn from one generator seeded with `seed`; the first failure panics
/// with the sample's number and the seed, so that it can be replayed.
pub fn for_samples(
    seed: u64,
    n: usize,
    mut check: impl FnMut(&mut SplitMix64) -> Result<(), String>,
) {
    let mut rng = SplitMix64::new(seed);
    for k in 0..n {
        if let Err(e) = check(&mut rng) {
            panic!("sample {k} (seed {seed}): {e}");
        }
    }
}

/// A small deterministic generator (SplitMix64), so the browser run needs no entropy source.
pub struct SplitMix64(u64);

impl SplitMix64 {
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        let unit = (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        lo + (hi - lo) * unit
    }

    /// Uniform integer in [lo, hi].
    pub fn int(&mut self, lo: usize, hi: usize) -> usize {
        let span = u64::try_from(hi - lo + 1).expect("a small range");
        lo + usize::try_from(self.next_u64() % span).expect("below the span")
    }

    /// A random planar arm: 1–6 links of length 0.1–3, angles in (−2π, 2π).
    pub fn arm(&mut self) -> (Vec<f64>, Vec<f64>) {
        let n = self.int(1, 6);
        let lengths = (0..n).map(|_| self.uniform(0.1, 3.0)).collect();
        let q = (0..n)
            .map(|_| self.uniform(-std::f64::consts::TAU, std::f64::consts::TAU))
            .collect();
        (lengths, q)
    }
}

fn ensure(ok: bool, what: impl FnOnce() -> String) -> Result<(), String> {
    if ok { Ok(()) } else { Err(what()) }
}

/// The analytic Jacobian equals central finite differences of `planar_fk`.
pub fn jacobian_matches_finite_differences(lengths: &[f64], q: &[f64]) -> Result<(), String> {
    let j = planar_jacobian(lengths, q);
    let h = 1e-6;
    for col in 0..q.len() {
        let mut qp = q.to_vec();
        let mut qm = q.to_vec();
        qp[col] += h;
        qm[col] -= h;
        let (xp, yp, _) = planar_fk(lengths, &qp);
        let (xm, ym, _) = planar_fk(lengths, &qm);
        let fd = [(xp - xm) / (2.0 * h), (yp - ym) / (2.0 * h)];
        for (row, fd_value) in fd.iter().enumerate() {
            let err = (j[(row, col)] - fd_value).abs();
            ensure(err < 1e-6, || {
                format!(
                    "J[{row},{col}] = {} but finite difference {fd_value} (l = {lengths:?}, q = {q:?})",
                    j[(row, col)]
                )
            })?;
        }
    }
    Ok(())
}

/// Column j of the Jacobian is ẑ × (p_tip − p_j), and the tip of `planar_fk` is the last joint position.
pub fn jacobian_columns_are_perpendicular_lever_arms(
    lengths: &[f64],
    q: &[f64],
) -> Result<(), String> {
    let points = planar_joint_positions(lengths, q);
    let (x, y, phi) = planar_fk(lengths, q);
    let tip = points[points.len() - 1];
    ensure(
        (tip.0 - x).abs() < 1e-12 && (tip.1 - y).abs() < 1e-12,
        || format!("tip {tip:?} ≠ fk ({x}, {y})"),
    )?;
    ensure((phi - q.iter().sum::<f64>()).abs() < 1e-12, || {
        format!("φ = {phi} ≠ Σθ")
    })?;
    let j = planar_jacobian(lengths, q);
    for (col, p) in points.iter().take(q.len()).enumerate() {
        let (rx, ry) = (tip.0 - p.0, tip.1 - p.1);
        let err = (j[(0, col)] + ry).abs() + (j[(1, col)] - rx).abs();
        ensure(err < 1e-9, || {
            format!("column {col} is not ẑ × r: error {err}")
        })?;
    }
    Ok(())
}

/// The velocity-ellipse semi-axes are the singular values: each axis uᵢ is an eigenvector of J Jᵀ with
/// eigenvalue σᵢ², compared with an independent symmetric eigen-decomposition.
pub fn ellipse_axes_are_singular_values(lengths: &[f64], q: &[f64]) -> Result<(), String> {
    let j = planar_jacobian(lengths, q);
    let m = analyze(&j).map_err(|e| e.to_string())?;
    let jjt = &j * j.transpose();
    let scale = jjt.norm().max(1.0);
    let ellipse = m.velocity_ellipsoid();
    for i in 0..2 {
        let u: DVector<f64> = ellipse.axes.column(i).into_owned();
        let sigma = m.singular_values[i];
        let residual = (&jjt * &u - &u * (sigma * sigma)).norm();
        ensure(residual < 1e-9 * scale, || {
            format!("axis {i}: ‖JJᵀu − σ²u‖ = {residual}")
        })?;
        ensure((u.norm() - 1.0).abs() < 1e-12, || {
            format!("axis {i} not unit")
        })?;
    }
    let mut eigen: Vec<f64> = SymmetricEigen::new(jjt.clone())
        .eigenvalues
        .iter()
        .map(|l| l.max(0.0).sqrt())
        .collect();
    eigen.sort_by(|a, b| b.total_cmp(a));
    for i in 0..2 {
        // Square roots of eigenvalues lose accuracy near zero: compare on the scale of σ₁.
        let err = (eigen[i] - m.singular_values[i]).abs();
        ensure(err < 1e-7 * m.singular_values[0].max(1.0), || {
            format!(
                "σ{} = {} but √λ = {}",
                i + 1,
                m.singular_values[i],
                eigen[i]
            )
        })?;
        let semi = ellipse.semi_axes[i];
        let expected = if i < m.rank {
            m.singular_values[i]
        } else {
            0.0
        };
        ensure(semi == expected, || {
            format!("semi-axis {i} = {semi}, σ = {expected}")
        })?;
    }
    let orthogonality = (ellipse.axes.transpose() * &ellipse.axes - DMatrix::identity(2, 2)).norm();
    ensure(orthogonality < 1e-12, || {
        format!("axes not orthonormal: {orthogonality}")
    })
}

/// Yoshikawa's measure equals √det(J Jᵀ) and the Cauchy–Binet sum Σ_{i<j} (rᵢ × rⱼ)² with rᵢ the lever
/// arm of joint i — a formula independent of the SVD.
pub fn yoshikawa_matches_determinant_and_cauchy_binet(
    lengths: &[f64],
    q: &[f64],
) -> Result<(), String> {
    let j = planar_jacobian(lengths, q);
    let w = yoshikawa(&j);
    let det = (&j * j.transpose()).determinant().max(0.0).sqrt();
    let points = planar_joint_positions(lengths, q);
    let tip = points[points.len() - 1];
    let arms: Vec<(f64, f64)> = points[..q.len()]
        .iter()
        .map(|p| (tip.0 - p.0, tip.1 - p.1))
        .collect();
    let mut sum = 0.0;
    for a in 0..arms.len() {
        for b in a + 1..arms.len() {
            let cross = arms[a].0 * arms[b].1 - arms[a].1 * arms[b].0;
            sum += cross * cross;
        }
    }
    let cauchy_binet = sum.sqrt();
    let scale: f64 = lengths.iter().sum::<f64>().powi(2);
    ensure(w.is_finite() && w >= 0.0, || format!("w = {w}"))?;
    ensure((w - det).abs() < 1e-6 * scale, || {
        format!("w = {w}, √det(JJᵀ) = {det}")
    })?;
    ensure((w - cauchy_binet).abs() < 1e-9 * scale, || {
        format!("w = {w}, Cauchy–Binet = {cauchy_binet}")
    })
}

/// κ ≥ 1, isotropy ∈ [0, 1], κ · isotropy = 1 when regular; w, κ and isotropy do not depend on θ₁
/// (turning the whole arm about its base does not change its shape).
pub fn measures_are_consistent_and_base_invariant(
    lengths: &[f64],
    q: &[f64],
) -> Result<(), String> {
    let m = analyze(&planar_jacobian(lengths, q)).map_err(|e| e.to_string())?;
    ensure((0.0..=1.0).contains(&m.isotropy), || {
        format!("isotropy {}", m.isotropy)
    })?;
    ensure(m.condition_number >= 1.0, || {
        format!("κ = {}", m.condition_number)
    })?;
    if !m.is_singular() {
        ensure((m.condition_number * m.isotropy - 1.0).abs() < 1e-9, || {
            "κ·isotropy ≠ 1".into()
        })?;
    }
    let mut turned = q.to_vec();
    turned[0] += 1.234;
    let t = analyze(&planar_jacobian(lengths, &turned)).map_err(|e| e.to_string())?;
    let scale: f64 = lengths.iter().sum::<f64>().powi(2);
    ensure((t.yoshikawa - m.yoshikawa).abs() < 1e-9 * scale, || {
        format!(
            "w changed under a base rotation: {} → {}",
            m.yoshikawa, t.yoshikawa
        )
    })?;
    ensure(
        (t.singular_values.clone() - m.singular_values.clone()).norm() < 1e-9 * scale,
        || "σ changed under a base rotation".into(),
    )
}

/// With every joint after the first at 0 or π all links are collinear: rank 1, w exactly 0, κ = ∞.
pub fn collinear_poses_are_exactly_singular(
    lengths: &[f64],
    theta1: f64,
    folds: &[bool],
) -> Result<(), String> {
    let mut q = vec![theta1];
    q.extend(
        folds
            .iter()
            .map(|&f| if f { std::f64::consts::PI } else { 0.0 }),
    );
    let q = &q[..lengths.len()];
    let m = analyze(&planar_jacobian(lengths, q)).map_err(|e| e.to_string())?;
    ensure(m.yoshikawa == 0.0, || {
        format!("w = {} at collinear pose {q:?}", m.yoshikawa)
    })?;
    ensure(m.is_singular(), || {
        format!("rank {} at collinear pose", m.rank)
    })?;
    ensure(m.condition_number == f64::INFINITY, || {
        "κ finite at a singularity".into()
    })?;
    ensure(m.isotropy == 0.0, || "isotropy ≠ 0 at a singularity".into())?;
    ensure(!m.yoshikawa.is_nan() && !m.isotropy.is_nan(), || {
        "NaN at a singularity".into()
    })
}
