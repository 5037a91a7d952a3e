//! Shared checks of the rigid-body identities (so3, se3, screws, rotations, velocities), run by
//! proptest natively (`rigid_properties.rs`) and by the seeded sampler natively and in the browser
//! (`sampled_rigid.rs`).

use std::f64::consts::PI;

use nalgebra::{Matrix3, Matrix4, Matrix6, Vector3, Vector6};
use rbot_core::rotation::{
    ElementaryRotation, EulerInput, EulerOrder, Frame, compose, compose_steps,
    distance_to_singularity, euler_to_matrix, matrix_to_euler, quaternion_from_axis_angle,
    quaternion_from_matrix, quaternion_pair, quaternion_to_matrix, quaternion_wxyz,
};
use rbot_core::screw::{Twist, Wrench, reciprocal_product};
use rbot_core::{se3, so3};

use super::SplitMix64;

pub fn ensure(ok: bool, what: impl FnOnce() -> String) -> Result<(), String> {
    if ok { Ok(()) } else { Err(what()) }
}

/// `RᵀR = I` and `det R = 1` to rounding.
pub fn is_rotation(r: &Matrix3<f64>, what: &str) -> Result<(), String> {
    let orth = (r.transpose() * r - Matrix3::identity()).norm();
    let det = r.determinant();
    ensure(orth < 1e-12 && (det - 1.0).abs() < 1e-12, || {
        format!("{what} is not a rotation: ‖RᵀR − I‖ = {orth:e}, det = {det}: {r}")
    })
}

/// A transform with a rotation block and bottom row `[0 0 0 1]` exactly.
pub fn is_transform(t: &Matrix4<f64>, what: &str) -> Result<(), String> {
    let bottom = [t[(3, 0)], t[(3, 1)], t[(3, 2)], t[(3, 3)]];
    ensure(bottom == [0.0, 0.0, 0.0, 1.0], || {
        format!("{what}: bottom row {bottom:?}")
    })?;
    is_rotation(&se3::parts(t).0, what)
}

/// The angle regimes of the property tests, by index: regular, within 1e-6 of 0, within 1e-6 of π,
/// exactly 0, exactly π, log-uniform tiny.
pub const ANGLE_REGIMES: usize = 6;

/// An angle in [0, π] of the given regime from a unit sample `u ∈ [0, 1)`.
pub fn angle_of_regime(regime: usize, u: f64) -> f64 {
    match regime % ANGLE_REGIMES {
        0 => u * PI,
        1 => u * 1e-6,
        2 => PI - u * 1e-6,
        3 => 0.0,
        4 => PI,
        _ => 10f64.powf(-15.0 + 9.0 * u),
    }
}

impl SplitMix64 {
    pub fn unit_vector(&mut self) -> Vector3<f64> {
        loop {
            let v = Vector3::new(
                self.uniform(-1.0, 1.0),
                self.uniform(-1.0, 1.0),
                self.uniform(-1.0, 1.0),
            );
            if v.norm() > 0.1 && v.norm() <= 1.0 {
                return v.normalize();
            }
        }
    }

    /// An angle in [0, π], every regime of [`angle_of_regime`] equally often.
    pub fn angle(&mut self) -> f64 {
        let regime = self.int(0, ANGLE_REGIMES - 1);
        let u = self.uniform(0.0, 1.0);
        angle_of_regime(regime, u)
    }

    pub fn vector(&mut self, scale: f64) -> Vector3<f64> {
        Vector3::new(
            self.uniform(-scale, scale),
            self.uniform(-scale, scale),
            self.uniform(-scale, scale),
        )
    }

    pub fn rotation(&mut self) -> Matrix3<f64> {
        let w = self.unit_vector() * self.uniform(0.0, PI);
        so3::exp(&w)
    }

    pub fn transform(&mut self) -> Matrix4<f64> {
        let r = self.rotation();
        let p = self.vector(3.0);
        se3::from_parts(&r, &p)
    }

    pub fn twist(&mut self) -> Vector6<f64> {
        se3::stack(&self.vector(2.0), &self.vector(2.0))
    }
}

/// `exp` gives a rotation, `exp(log(R)) = R`, and `log(exp(ωθ)) = ωθ` for `θ ∈ [0, π]` (either sign of
/// the axis at `θ = π`, where both are logarithms).
pub fn so3_exp_log_round_trip(axis: &Vector3<f64>, theta: f64) -> Result<(), String> {
    let w = axis * theta;
    let r = so3::exp(&w);
    is_rotation(&r, "exp(ωθ)")?;
    let l = so3::log(&r);
    let err = (l - w).norm();
    let flipped = (l + w).norm();
    let ok = err < 1e-9 || (PI - theta < 1e-9 && flipped < 1e-8);
    ensure(ok, || {
        format!("log(exp(ωθ)) = {l} but ωθ = {w} (θ = {theta:e}, error {err:e})")
    })?;
    let back = so3::exp(&l);
    ensure((back - r).norm() < 1e-12, || {
        format!("exp(log(R)) ≠ R by {:e}", (back - r).norm())
    })?;
    // A true logarithm: ‖log R‖ = θ even at π, never the zero vector for a non-identity.
    ensure((l.norm() - theta).abs() < 1e-9, || {
        format!("‖log R‖ = {} but θ = {theta}", l.norm())
    })?;
    // Relative accuracy for tiny angles: the rotation is not dropped.
    if theta > 0.0 && theta < 1e-6 {
        ensure(((l.norm() - theta) / theta).abs() < 1e-9, || {
            format!("tiny angle {theta:e} came back as {:e}", l.norm())
        })?;
    }
    Ok(())
}

/// `exp(log(T)) = T` and `log(exp(V)) = V` (away from θ = π, where the sign of ω may flip).
pub fn se3_exp_log_round_trip(
    axis: &Vector3<f64>,
    theta: f64,
    v: &Vector3<f64>,
) -> Result<(), String> {
    let s = se3::stack(&(axis * theta), v);
    let t = se3::exp(&s);
    is_transform(&t, "exp(Sθ)")?;
    let l = se3::log(&t);
    let back = se3::exp(&l);
    let scale = 1.0 + v.norm();
    ensure((back - t).norm() < 1e-11 * scale, || {
        format!("exp(log(T)) ≠ T by {:e} (θ = {theta:e})", (back - t).norm())
    })?;
    if PI - theta > 1e-9 {
        ensure((l - s).norm() < 1e-9 * scale, || {
            format!("log(exp(S)) = {l} but S = {s} (θ = {theta:e})")
        })?;
    }
    Ok(())
}

/// `Ad(T₁T₂) = Ad(T₁) Ad(T₂)`, `Ad(T⁻¹) = Ad(T)⁻¹`, `T T⁻¹ = I`, and `e^{[Ad_T V]} = T e^{[V]} T⁻¹`.
pub fn adjoint_identities(
    t1: &Matrix4<f64>,
    t2: &Matrix4<f64>,
    v: &Vector6<f64>,
) -> Result<(), String> {
    let lhs = se3::adjoint(&(t1 * t2));
    let rhs = se3::adjoint(t1) * se3::adjoint(t2);
    ensure((lhs - rhs).norm() < 1e-11, || {
        format!("Ad(T₁T₂) ≠ Ad(T₁)Ad(T₂) by {:e}", (lhs - rhs).norm())
    })?;
    let inv = se3::adjoint(&se3::inverse(t1)) * se3::adjoint(t1);
    ensure((inv - Matrix6::identity()).norm() < 1e-11, || {
        "Ad(T⁻¹) Ad(T) ≠ I".to_owned()
    })?;
    let ti = t1 * se3::inverse(t1);
    ensure((ti - Matrix4::identity()).norm() < 1e-13, || {
        "T T⁻¹ ≠ I".to_owned()
    })?;
    let conj = t1 * se3::exp(v) * se3::inverse(t1);
    let direct = se3::exp(&(se3::adjoint(t1) * v));
    ensure((conj - direct).norm() < 1e-10, || {
        format!("T e^[V] T⁻¹ ≠ e^[Ad V] by {:e}", (conj - direct).norm())
    })?;
    // The small adjoint is the bracket: [ad_V1 V2] = [V1][V2] − [V2][V1].
    let w = se3::log(t2);
    let bracket = se3::hat(v) * se3::hat(&w) - se3::hat(&w) * se3::hat(v);
    let ad = se3::hat(&(se3::small_adjoint(v) * w));
    ensure((bracket - ad).norm() < 1e-11, || {
        "ad_V is not the Lie bracket".to_owned()
    })
}

/// `Fᵀ V` is invariant when `V → Ad_T V` and `F → Ad_{T⁻¹}ᵀ F`.
pub fn reciprocal_product_is_invariant(
    t: &Matrix4<f64>,
    v: &Vector6<f64>,
    f: &Vector6<f64>,
) -> Result<(), String> {
    let (tw, wr) = (Twist(*v), Wrench(*f));
    let before = reciprocal_product(&tw, &wr);
    let after = reciprocal_product(&tw.transformed(t), &wr.transformed(t));
    ensure(
        (before - after).abs() < 1e-10 * (1.0 + before.abs()),
        || format!("power changed under a change of frame: {before} → {after}"),
    )?;
    ensure((wr.power(&tw) - before).abs() < 1e-15, || {
        "power ≠ reciprocal product".to_owned()
    })
}

/// The screw through `q` along `s` with pitch `h`: its axis gives back the line, pitch and direction;
/// a point on the axis advances by `hθ` along it under `e^{[S]θ}`.
pub fn screw_axis_round_trip(
    q: &Vector3<f64>,
    s: &Vector3<f64>,
    h: f64,
    theta: f64,
) -> Result<(), String> {
    let screw = Twist::from_axis(q, s, h).map_err(|e| e.to_string())?;
    let axis = screw.axis().map_err(|e| e.to_string())?;
    let d = s.normalize();
    ensure((axis.direction - d).norm() < 1e-12, || {
        "direction".to_owned()
    })?;
    ensure(
        (axis.pitch.value() - h).abs() < 1e-10 * (1.0 + h.abs()),
        || format!("pitch {:?} ≠ {h}", axis.pitch),
    )?;
    // The closest point of the line through q along d to the origin.
    let closest = q - d * d.dot(q);
    ensure(
        (axis.point - closest).norm() < 1e-10 * (1.0 + q.norm()),
        || format!("axis point {} ≠ {closest}", axis.point),
    )?;
    ensure(
        (axis.moment - closest.cross(&d)).norm() < 1e-10 * (1.0 + q.norm()),
        || "moment".to_owned(),
    )?;
    let t = screw.exp(theta);
    let moved = se3::transform_point(&t, q);
    ensure(
        (moved - (q + d * h * theta)).norm() < 1e-9 * (1.0 + q.norm() + h.abs()),
        || format!("point on the axis moved to {moved}"),
    )?;
    let (unit, mag) = Twist(screw.0 * 2.5)
        .normalize()
        .map_err(|e| e.to_string())?;
    ensure(
        (mag - 2.5).abs() < 1e-12 && (unit.0 - screw.0).norm() < 1e-12,
        || "normalize".to_owned(),
    )
}

/// Projection onto SO(3)/SE(3) gives a rotation/transform, fixes rotations, and the distance is 0 on
/// the group.
pub fn projection_properties(r: &Matrix3<f64>, noise: &Matrix3<f64>) -> Result<(), String> {
    let p = so3::project(&(r + noise));
    is_rotation(&p, "project(R + E)")?;
    ensure((so3::project(r) - r).norm() < 1e-12, || {
        "project(R) ≠ R".to_owned()
    })?;
    ensure(so3::distance(r) < 1e-12, || "distance(R) ≠ 0".to_owned())?;
    ensure(so3::check_rotation(r).is_ok(), || "R rejected".to_owned())?;
    let reflected = -r;
    ensure(
        matches!(
            so3::check_rotation(&reflected),
            Err(so3::NotRotation::Reflection { .. })
        ),
        || "−R is not reported as a reflection".to_owned(),
    )?;
    is_rotation(&so3::project(&reflected), "project(−R)")?;
    let mut m = se3::from_parts(&(r + noise), &Vector3::new(1.0, 2.0, 3.0));
    m[(3, 1)] = 0.2;
    is_transform(&se3::project(&m), "project_to_se3")
}

/// The middle-angle regimes of the Euler tests: uniform, exactly singular, within a hair of a
/// singularity (log-uniform distance 1e-13…1e-5, either side).
pub const MIDDLE_REGIMES: usize = 3;

/// The middle angle for `order` in a regime from unit samples `u`, `v`.
pub fn middle_of_regime(order: EulerOrder, regime: usize, u: f64, v: f64) -> f64 {
    let singular = order.singular_middle_angles()[usize::from(v < 0.5)];
    match regime % MIDDLE_REGIMES {
        0 => {
            if order.is_proper() {
                u * PI
            } else {
                (u - 0.5) * PI
            }
        }
        1 => singular,
        _ => {
            let d = 10f64.powf(-13.0 + 8.0 * u);
            if (v * 4.0).fract() < 0.5 {
                singular + d
            } else {
                singular - d
            }
        }
    }
}

/// Every Euler solution maps back to `R` (also exactly at and next to a singularity), angles lie in
/// (−π, π], the count is 2 (regular) or 1 (singular), the gimbal-lock family maps back too, and the
/// reported distance to the singularity matches the middle angle.
pub fn euler_round_trip(order: EulerOrder, angles: [f64; 3]) -> Result<(), String> {
    let r = euler_to_matrix(order, angles);
    is_rotation(&r, "euler_to_matrix")?;
    let d = matrix_to_euler(order, &r);
    ensure(matches!(d.input(), EulerInput::Rotation), || {
        format!("{:?}", d.input())
    })?;
    let sols = d.solutions();
    ensure(sols.len() == if d.is_singular() { 1 } else { 2 }, || {
        format!("{} solutions, singular = {}", sols.len(), d.is_singular())
    })?;
    for s in &sols {
        ensure(s.iter().all(|a| *a > -PI && *a <= PI), || {
            format!("{s:?} not wrapped")
        })?;
        let back = euler_to_matrix(order, *s);
        let err = (back - r).norm();
        let tol = if d.is_singular() { 5e-9 } else { 1e-12 };
        ensure(err < tol, || {
            format!("{order:?} {angles:?}: solution {s:?} maps back with error {err:e}")
        })?;
    }
    let dist = distance_to_singularity(order, &r);
    if let Some(lock) = d.gimbal_lock() {
        ensure(
            dist < rbot_core::rotation::EULER_SINGULARITY_TOLERANCE,
            || format!("distance {dist}"),
        )?;
        for last in [-2.5, 0.7] {
            let s = lock.solution_with_last(last);
            let err = (euler_to_matrix(order, s) - r).norm();
            ensure(err < 5e-9, || format!("family member {s:?} off by {err:e}"))?;
        }
    } else {
        // The distance is that of the first solution's middle angle.
        let m = sols[0][1];
        let direct = order
            .singular_middle_angles()
            .iter()
            .map(|s| (m - s).abs())
            .fold(f64::INFINITY, f64::min);
        ensure((direct - dist).abs() < 1e-9, || {
            format!("distance {dist} but middle angle {m}")
        })?;
    }
    Ok(())
}

/// Quaternion ↔ matrix round trips (up to sign), the ± pair, and the quaternion of an axis–angle.
pub fn quaternion_round_trip(axis: &Vector3<f64>, theta: f64) -> Result<(), String> {
    let r = so3::exp(&(axis * theta));
    let q = quaternion_from_matrix(&r);
    let back = quaternion_to_matrix(&q);
    is_rotation(&back, "quaternion_to_matrix")?;
    ensure((back - r).norm() < 1e-12, || {
        format!("R → q → R off by {:e}", (back - r).norm())
    })?;
    let qa = quaternion_from_axis_angle(axis, theta).map_err(|e| e.to_string())?;
    let (a, b) = (quaternion_wxyz(&q), quaternion_wxyz(&qa));
    let same = (0..4).map(|i| (a[i] - b[i]).abs()).fold(0.0, f64::max);
    let opposite = (0..4).map(|i| (a[i] + b[i]).abs()).fold(0.0, f64::max);
    ensure(same.min(opposite) < 1e-12, || {
        format!("q(R) = {a:?}, q(axis, angle) = {b:?}")
    })?;
    let [p, n] = quaternion_pair(&r);
    ensure(p[0] >= 0.0 && (0..4).all(|i| p[i] == -n[i]), || {
        format!("pair {p:?} {n:?}")
    })?;
    // Both signs give the same matrix.
    let qn =
        nalgebra::UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(n[0], n[1], n[2], n[3]));
    ensure((quaternion_to_matrix(&qn) - r).norm() < 1e-12, || {
        "−q gives another matrix".to_owned()
    })
}

/// Intrinsic (current-axes) steps i, j, k compose to `euler_to_matrix`, the same rotations about
/// fixed axes in reverse order give the same matrix, and every intermediate product is a rotation.
pub fn composition_matches_euler(order: EulerOrder, angles: [f64; 3]) -> Result<(), String> {
    let axes = order.axes();
    let current: Vec<ElementaryRotation> = (0..3)
        .map(|n| ElementaryRotation {
            axis: axes[n],
            angle: angles[n],
            frame: Frame::Current,
        })
        .collect();
    let fixed: Vec<ElementaryRotation> = (0..3)
        .rev()
        .map(|n| ElementaryRotation {
            axis: axes[n],
            angle: angles[n],
            frame: Frame::Fixed,
        })
        .collect();
    let r = euler_to_matrix(order, angles);
    let steps = compose_steps(&current);
    ensure(steps.len() == 4, || "compose_steps length".to_owned())?;
    for (n, s) in steps.iter().enumerate() {
        is_rotation(s, &format!("step {n}"))?;
    }
    ensure((compose(&current) - r).norm() < 1e-14, || {
        "current-axes composition ≠ Euler".to_owned()
    })?;
    ensure((steps[3] - r).norm() < 1e-14, || {
        "last step ≠ composition".to_owned()
    })?;
    ensure((compose(&fixed) - r).norm() < 1e-14, || {
        "fixed-axes reversed ≠ Euler".to_owned()
    })
}

/// Euler angles for `order`: first and last uniform in (−π, π], the middle from a regime of
/// [`middle_of_regime`].
pub fn euler_angles(
    order: EulerOrder,
    regime: usize,
    a0: f64,
    a2: f64,
    u: f64,
    v: f64,
) -> [f64; 3] {
    [a0, middle_of_regime(order, regime, u, v), a2]
}

impl SplitMix64 {
    pub fn euler_case(&mut self) -> (EulerOrder, [f64; 3]) {
        let order = EulerOrder::ALL[self.int(0, 11)];
        let regime = self.int(0, MIDDLE_REGIMES - 1);
        let (a0, a2) = (self.uniform(-PI, PI), self.uniform(-PI, PI));
        let (u, v) = (self.uniform(0.0, 1.0), self.uniform(0.0, 1.0));
        (order, euler_angles(order, regime, a0, a2, u, v))
    }
}

/// With `T(t) = T₀ e^{[V_b] t}` and `Ṫ` from central finite differences: `T⁻¹Ṫ` gives `V_b`,
/// `Ṫ T⁻¹` gives `V_s = Ad_T V_b`, angular velocities match, and a body point moves with
/// `ṗ = ω_s × p + v_s` (space) `= R (ω_b × p_b + v_b)`.
pub fn velocity_identities(
    t0: &Matrix4<f64>,
    vb: &Vector6<f64>,
    time: f64,
    p_body: &Vector3<f64>,
) -> Result<(), String> {
    use rbot_core::velocity as vel;
    let t = vel::motion_with_body_twist(t0, vb, time);
    let h = 1e-5;
    let t_dot = (vel::motion_with_body_twist(t0, vb, time + h)
        - vel::motion_with_body_twist(t0, vb, time - h))
        / (2.0 * h);
    let scale = 1.0 + vb.norm() * (1.0 + se3::parts(&t).1.norm());
    let tol = 1e-7 * scale * scale;
    let body = vel::body_twist(&t, &t_dot).map_err(|e| e.to_string())?;
    ensure((body - vb).norm() < tol, || {
        format!("T⁻¹Ṫ = {body} but V_b = {vb}")
    })?;
    let spatial = vel::spatial_twist(&t, &t_dot).map_err(|e| e.to_string())?;
    let via_ad = vel::spatial_from_body(&t, vb);
    ensure((spatial - via_ad).norm() < tol, || {
        format!("ṪT⁻¹ = {spatial} but Ad_T V_b = {via_ad}")
    })?;
    ensure(
        (vel::body_from_spatial(&t, &via_ad) - vb).norm() < 1e-10 * scale,
        || "Ad⁻¹ Ad ≠ I".to_owned(),
    )?;
    let (r, _) = se3::parts(&t);
    let r_dot = se3::parts(&t_dot).0;
    let ws = vel::spatial_angular_velocity(&r, &r_dot).map_err(|e| e.to_string())?;
    let wb = vel::body_angular_velocity(&r, &r_dot).map_err(|e| e.to_string())?;
    ensure((ws - r * wb).norm() < tol, || "ω_s ≠ R ω_b".to_owned())?;
    ensure((wb - se3::angular(vb)).norm() < tol, || {
        "ω_b ≠ angular part of V_b".to_owned()
    })?;
    // The exact Ṫ = T[V_b] gives the same twists to rounding.
    let exact =
        vel::body_twist(&t, &vel::transform_derivative(&t, vb)).map_err(|e| e.to_string())?;
    ensure((exact - vb).norm() < 1e-10 * scale, || {
        "T⁻¹(T[V]) ≠ V".to_owned()
    })?;
    let p = |tt: f64| se3::transform_point(&vel::motion_with_body_twist(t0, vb, tt), p_body);
    let p_dot = (p(time + h) - p(time - h)) / (2.0 * h);
    let p_s = se3::transform_point(&t, p_body);
    let from_spatial = vel::point_velocity(&spatial, &p_s);
    let from_body = vel::point_velocity_from_body(&t, vb, p_body);
    ensure(
        (from_spatial - p_dot).norm() < tol * (1.0 + p_body.norm()),
        || format!("ω_s × p + v_s = {from_spatial} but ṗ = {p_dot}"),
    )?;
    ensure(
        (from_body - p_dot).norm() < tol * (1.0 + p_body.norm()),
        || format!("R(ω_b × p_b + v_b) = {from_body} but ṗ = {p_dot}"),
    )?;
    // The same motion as a constant spatial twist: T₀ e^{[V_b]t} = e^{[Ad_{T₀} V_b] t} T₀.
    let vs0 = se3::adjoint(t0) * vb;
    let other = vel::motion_with_spatial_twist(t0, &vs0, time);
    ensure((other - t).norm() < 1e-9 * scale, || {
        "T₀e^{[V_b]t} ≠ e^{[Ad V_b]t}T₀".to_owned()
    })
}
