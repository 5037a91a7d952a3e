//! Shared checks of the inverse kinematics (`rbot_core::ik`), run by proptest natively
//! (`ik_properties.rs`) and by the seeded sampler natively and in the browser (`sampled_ik.rs`), and
//! used by the known values (`ik_known.rs`).
//!
//! Each check returns `Err(description)` on failure so that every driver can report the inputs.

use std::f64::consts::PI;

use nalgebra::{DMatrix, DVector, Matrix4, Vector3};
use rbot_core::angles::wrap_to_pi;
use rbot_core::ik::{self, IkMethod, IkOptions, Planar2rIk, RestartOptions, Solutions, StopReason};
use rbot_core::kinematics::{fk_space, jacobian_space};
use rbot_core::manipulability::analyze;
use rbot_core::robot::{JointKind, Robot};
use rbot_core::{se3, so3};

use super::SplitMix64;

pub fn ensure(ok: bool, what: impl FnOnce() -> String) -> Result<(), String> {
    if ok { Ok(()) } else { Err(what()) }
}

/// `x` turned about the axis through `r` with unit direction `omega` by `theta`.
pub fn rotate(
    omega: &Vector3<f64>,
    r: &Vector3<f64>,
    x: &Vector3<f64>,
    theta: f64,
) -> Vector3<f64> {
    r + so3::exp(&(omega * theta)) * (x - r)
}

/// `‖a − b‖` without overflow for coordinates near `10³⁰⁰`.
pub fn distance(a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    let d = a - b;
    let m = d.amax();
    if m > 0.0 && m.is_finite() {
        m * (d / m).norm()
    } else {
        m
    }
}

/// Whether two angles are equal modulo 2π within `tol`.
pub fn same_angle(a: f64, b: f64, tol: f64) -> bool {
    wrap_to_pi(a - b).abs() <= tol
}

/// Whether two configurations of a revolute chain are equal joint by joint modulo 2π within `tol`.
pub fn same_configuration(a: &[f64], b: &[f64], tol: f64) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| same_angle(*x, *y, tol))
}

/// The 2R tip `(x, y)` at `(θ₁, θ₂)`.
pub fn planar_tip(l1: f64, l2: f64, t1: f64, t2: f64) -> (f64, f64) {
    (
        l1 * t1.cos() + l2 * (t1 + t2).cos(),
        l1 * t1.sin() + l2 * (t1 + t2).sin(),
    )
}

/// For the target reached at `(θ₁, θ₂)`: every solution of `planar_2r` reaches it, there are two
/// unless the target is on the boundary, `(θ₁, θ₂)` is one of them (when the elbow is not nearly
/// straight or folded), and the notes' corrected geometric form gives the same solutions.
pub fn planar_2r_round_trip(l1: f64, l2: f64, t1: f64, t2: f64) -> Result<(), String> {
    let (x, y) = planar_tip(l1, l2, t1, t2);
    let scale = l1 + l2;
    let result = ik::planar_2r(l1, l2, x, y);
    let Planar2rIk::Solutions(sols) = &result else {
        // The base with l₁ = l₂ is the only other reachable case.
        return ensure(
            matches!(result, Planar2rIk::Infinite) && x.hypot(y) < 1e-8 * scale,
            || format!("({x}, {y}) from θ = ({t1}, {t2}) gave {result:?}"),
        );
    };
    for s in sols {
        let (sx, sy) = planar_tip(l1, l2, s[0], s[1]);
        let err = (sx - x).hypot(sy - y);
        ensure(err < 1e-9 * scale, || {
            format!("solution {s:?} reaches ({sx}, {sy}), not ({x}, {y}): error {err:e}")
        })?;
        ensure(
            s.iter().all(|a| *a > -PI - 1e-12 && *a <= PI + 1e-12),
            || format!("solution {s:?} is not wrapped to (−π, π]"),
        )?;
    }
    let bend = wrap_to_pi(t2).abs();
    if bend > 1e-3 && PI - bend > 1e-3 {
        ensure(sols.len() == 2, || {
            format!("{} solutions inside the workspace: {sols:?}", sols.len())
        })?;
        ensure(
            sols.iter().any(|s| same_configuration(s, &[t1, t2], 1e-6)),
            || format!("θ = ({t1}, {t2}) is not among {sols:?}"),
        )?;
        ensure(sols[0][1] > 0.0 && sols[1][1] < 0.0, || {
            format!("the first solution should have θ₂ > 0, the second θ₂ < 0: {sols:?}")
        })?;
    }
    let geometric = ik::planar_2r_beta(l1, l2, x, y);
    let g = geometric.solutions();
    ensure(g.len() == sols.len(), || {
        format!("geometric form: {geometric:?}, robust form: {sols:?}")
    })?;
    for (a, b) in sols.iter().zip(g) {
        // acos loses accuracy near ±1 (a nearly straight or folded elbow): compare loosely there.
        let tol = if bend > 1e-3 && PI - bend > 1e-3 {
            1e-7
        } else {
            1e-3
        };
        ensure(same_configuration(a, b, tol), || {
            format!("geometric form {b:?} differs from {a:?}")
        })?;
    }
    Ok(())
}

/// Subproblem 1 with `q = e^{[ξ]θ} p`: one solution equal to `θ` (mod 2π) that maps `p` to `q`, or a
/// continuum when `p` is on the axis; and a `q` lifted along the axis has no solution.
pub fn subproblem1_round_trip(
    omega: &Vector3<f64>,
    r: &Vector3<f64>,
    p: &Vector3<f64>,
    theta: f64,
) -> Result<(), String> {
    let w = omega.normalize();
    let q = rotate(&w, r, p, theta);
    let sp = ik::subproblem1(omega, r, p, &q).map_err(|e| e.to_string())?;
    let radius = sp.circle_p.radius;
    match &sp.solutions {
        Solutions::Finite(t) => {
            ensure(t.len() == 1, || format!("{} solutions", t.len()))?;
            let reached = rotate(&w, r, p, t[0]);
            ensure((reached - q).norm() < 1e-9 * (1.0 + radius), || {
                format!("θ = {} reaches {reached}, not {q}", t[0])
            })?;
            if radius > 1e-6 {
                ensure(same_angle(t[0], theta, 1e-8 / radius.min(1.0)), || {
                    format!("θ = {} but the rotation was {theta}", t[0])
                })?;
            }
        }
        Solutions::Infinite(_) => ensure(radius < 1e-8, || {
            format!("a continuum although p is {radius} from the axis")
        })?,
        Solutions::NoSolution(why) => return Err(format!("no solution: {why}")),
    }
    ensure(
        (sp.u_proj.norm() - sp.v_proj.norm()).abs() < 1e-9 * (1.0 + radius),
        || "the projections have different lengths".into(),
    )?;
    let lifted = q + w * 0.5;
    let sp = ik::subproblem1(omega, r, p, &lifted).map_err(|e| e.to_string())?;
    ensure(
        matches!(
            sp.solutions,
            Solutions::NoSolution(ik::Infeasible::HeightsDiffer { .. })
        ),
        || format!("a lifted q should have no solution, got {:?}", sp.solutions),
    )
}

/// Subproblem 2 with `q = e^{[ξ₁]θ₁} e^{[ξ₂]θ₂} p`: every solution satisfies the equation, the
/// intersection points lie on both circles, and `(θ₁, θ₂)` is among the solutions when it is well
/// conditioned (`p` away from axis 2 and the intermediate point away from axis 1).
pub fn subproblem2_round_trip(
    w1: &Vector3<f64>,
    w2: &Vector3<f64>,
    r: &Vector3<f64>,
    p: &Vector3<f64>,
    t1: f64,
    t2: f64,
) -> Result<(), String> {
    let (a1, a2) = (w1.normalize(), w2.normalize());
    if a1.cross(&a2).norm() < 1e-3 {
        return Ok(());
    }
    let q = rotate(&a1, r, &rotate(&a2, r, p, t2), t1);
    let sp = ik::subproblem2(w1, w2, r, p, &q).map_err(|e| e.to_string())?;
    let scale = 1.0 + (p - r).norm();
    let values = sp.solutions.values();
    ensure(!values.is_empty(), || {
        format!("no solution for a reachable q: {:?}", sp.solutions)
    })?;
    for [s1, s2] in &values {
        let reached = rotate(&a1, r, &rotate(&a2, r, p, *s2), *s1);
        ensure((reached - q).norm() < 1e-8 * scale, || {
            format!("(θ₁, θ₂) = ({s1}, {s2}) reaches {reached}, not {q}")
        })?;
    }
    for c in &sp.intersections {
        let on = |circle: &ik::Circle| {
            let d = c - circle.centre;
            (d.dot(&circle.normal)).abs() < 1e-8 * scale
                && ((d - circle.normal * d.dot(&circle.normal)).norm() - circle.radius).abs()
                    < 1e-7 * scale
        };
        ensure(on(&sp.circle_p) && on(&sp.circle_q), || {
            format!("intersection {c} is not on both circles")
        })?;
    }
    let mid = rotate(&a2, r, p, t2);
    let off2 = (p - r - a2 * a2.dot(&(p - r))).norm();
    let off1 = (mid - r - a1 * a1.dot(&(mid - r))).norm();
    if off2 > 1e-2 && off1 > 1e-2 && sp.gamma_squared.abs() > 1e-6 {
        ensure(
            values
                .iter()
                .any(|s| same_configuration(s, &[t1, t2], 1e-6)),
            || format!("({t1}, {t2}) is not among {values:?}"),
        )?;
    }
    Ok(())
}

/// Subproblem 3 with `δ = ‖e^{[ξ]θ} p − q‖`: every solution gives distance `δ`, and `θ` is among the
/// solutions when the configuration is not tangent; a `δ` beyond the largest distance has none.
pub fn subproblem3_round_trip(
    omega: &Vector3<f64>,
    r: &Vector3<f64>,
    p: &Vector3<f64>,
    q: &Vector3<f64>,
    theta: f64,
) -> Result<(), String> {
    let w = omega.normalize();
    let delta = (rotate(&w, r, p, theta) - q).norm();
    let sp = ik::subproblem3(omega, r, p, q, delta).map_err(|e| e.to_string())?;
    let scale = 1.0 + (p - r).norm() + (q - r).norm();
    let values = sp.solutions.values();
    ensure(!values.is_empty(), || {
        format!(
            "no solution for a reachable δ = {delta}: {:?}",
            sp.solutions
        )
    })?;
    for t in &values {
        let d = (rotate(&w, r, p, *t) - q).norm();
        ensure((d - delta).abs() < 1e-7 * scale, || {
            format!("θ = {t} gives distance {d}, not δ = {delta}")
        })?;
    }
    ensure(sp.points.len() == values.len(), || {
        "one point per solution".into()
    })?;
    if let Some(phi) = sp.phi
        && phi > 1e-3
        && PI - phi > 1e-3
        && sp.circle_p.radius > 1e-2
        && sp.v_proj.norm() > 1e-2
    {
        ensure(values.len() == 2, || format!("{} solutions", values.len()))?;
        ensure(values.iter().any(|t| same_angle(*t, theta, 1e-6)), || {
            format!("θ = {theta} is not among {values:?}")
        })?;
    }
    let far = ik::subproblem3(omega, r, p, q, delta + scale * 4.0).map_err(|e| e.to_string())?;
    ensure(
        matches!(
            far.solutions,
            Solutions::NoSolution(ik::Infeasible::DistanceOutOfRange { .. })
        ),
        || {
            format!(
                "δ far beyond reach should have no solution, got {:?}",
                far.solutions
            )
        },
    )
}

/// The elbow manipulator of the tests built by hand (the preset's geometry, to compare with
/// `presets::elbow()`): `l₀ = 0.4`, `l₁ = 0.5`, `l₂ = 0.4`, tool `0.1`.
pub fn elbow_by_hand() -> Robot {
    let (l0, l1, l2, l3) = (0.4, 0.5, 0.4, 0.1);
    let minus_x = Vector3::new(-1.0, 0.0, 0.0);
    let wrist = Vector3::new(0.0, l1 + l2, l0);
    let mut m = Matrix4::identity();
    m.fixed_view_mut::<3, 1>(0, 3)
        .copy_from(&Vector3::new(0.0, l1 + l2 + l3, l0));
    Robot::from_axes(
        "elbow (by hand)",
        &[
            (JointKind::Revolute, Vector3::z(), Vector3::zeros()),
            (JointKind::Revolute, minus_x, Vector3::new(0.0, 0.0, l0)),
            (JointKind::Revolute, minus_x, Vector3::new(0.0, l1, l0)),
            (JointKind::Revolute, Vector3::z(), wrist),
            (JointKind::Revolute, minus_x, wrist),
            (JointKind::Revolute, Vector3::y(), wrist),
        ],
        m,
    )
    .expect("a valid robot")
}

/// An elbow manipulator with skewed geometry: the shoulder axis not perpendicular to the waist, the
/// elbow offset sideways, a non-orthogonal wrist and a rotated tool. Its axes 1–2 and 4–6 still
/// meet, so the closed form applies, but some branches have no wrist solution.
pub fn skewed_elbow() -> Robot {
    let c0 = Vector3::new(0.05, -0.02, 0.3);
    let shoulder = Vector3::new(1.0, 0.2, 0.3).normalize();
    let c5 = Vector3::new(0.15, 0.7, 0.45);
    let tool = se3::from_parts(
        &so3::exp(&Vector3::new(0.3, -0.5, 0.8)),
        &(c5 + Vector3::new(0.02, 0.08, -0.03)),
    );
    Robot::from_axes(
        "skewed elbow",
        &[
            (JointKind::Revolute, Vector3::new(0.1, 0.0, 1.0), c0),
            (JointKind::Revolute, shoulder, c0),
            (JointKind::Revolute, shoulder, Vector3::new(0.1, 0.35, 0.5)),
            (JointKind::Revolute, Vector3::new(0.1, 1.0, 0.2), c5),
            (JointKind::Revolute, Vector3::new(1.0, -0.1, 0.4), c5),
            (JointKind::Revolute, Vector3::new(0.2, 0.5, 1.0), c5),
        ],
        tool,
    )
    .expect("a valid robot")
}

/// The smallest singular value of the space Jacobian (how far `θ` is from a singularity).
pub fn sigma_min(robot: &Robot, theta: &DVector<f64>) -> Result<f64, String> {
    let j = jacobian_space(robot, theta).map_err(|e| e.to_string())?;
    let j = DMatrix::from_column_slice(6, j.ncols(), j.as_slice());
    let m = analyze(&j).map_err(|e| e.to_string())?;
    Ok(m.singular_values
        .iter()
        .copied()
        .fold(f64::INFINITY, f64::min))
}

/// The closed-form elbow solution of the pose reached at `θ`: every solution's forward kinematics is
/// within `tol` of it (also recomputed here), there are at most 8, and `θ` itself is among them when
/// it is away from singularities.
pub fn elbow_round_trip(robot: &Robot, theta: &DVector<f64>, tol: f64) -> Result<usize, String> {
    let target = fk_space(robot, theta).map_err(|e| e.to_string())?;
    let result = ik::elbow(robot, &target).map_err(|e| e.to_string())?;
    ensure(!result.solutions.is_empty(), || {
        format!(
            "no solution for a reachable target (θ = {theta}): {:?}",
            result.unreachable_reason()
        )
    })?;
    ensure(result.solutions.len() <= 8, || {
        format!("{} solutions", result.solutions.len())
    })?;
    for s in &result.solutions {
        let reached = fk_space(robot, &s.theta).map_err(|e| e.to_string())?;
        let err = (reached - target).norm();
        ensure(err < tol && s.residual < tol, || {
            format!(
                "solution {} reaches the target only to {err:e} (residual {:e}); θ = {theta}",
                s.theta, s.residual
            )
        })?;
        ensure(s.steps.len() == 4, || format!("{} steps", s.steps.len()))?;
        let numbers: Vec<u8> = s.steps.iter().map(|st| st.subproblem.number()).collect();
        ensure(numbers == [3, 2, 2, 1], || {
            format!("steps in the order {numbers:?}, not the notes' 3, 2, 2, 1")
        })?;
    }
    if sigma_min(robot, theta)? > 1e-2 {
        ensure(
            result
                .solutions
                .iter()
                .any(|s| same_configuration(s.theta.as_slice(), theta.as_slice(), 1e-6)),
            || format!("θ = {theta} is not among the solutions"),
        )?;
    }
    Ok(distinct_solutions(&result.solutions, 1e-6))
}

/// The number of solutions that differ (modulo 2π) by more than `tol` in some joint.
pub fn distinct_solutions(solutions: &[ik::ElbowSolution], tol: f64) -> usize {
    let mut kept: Vec<&[f64]> = Vec::new();
    for s in solutions {
        let t = s.theta.as_slice();
        if !kept.iter().any(|k| same_configuration(k, t, tol)) {
            kept.push(t);
        }
    }
    kept.len()
}

/// A configuration drawn uniformly in each joint's slider range.
pub fn random_configuration(rng: &mut SplitMix64, robot: &Robot) -> DVector<f64> {
    DVector::from_iterator(
        robot.dof(),
        (0..robot.dof()).map(|i| {
            let (lo, hi) = robot.slider_range(i);
            rng.uniform(lo, hi)
        }),
    )
}

/// Numerical IK of the pose reached at `θ*`: from a start near `θ*` Newton–Raphson (body and space)
/// and damped least squares converge, every iterate's error is finite, the final pose is within the
/// tolerances (checked on the body error twist of the final pose), and iterates are consistent
/// (`θᵏ⁺¹ = θᵏ + Δθᵏ`).
pub fn numerical_round_trip(
    robot: &Robot,
    theta_star: &DVector<f64>,
    offset: &DVector<f64>,
) -> Result<(), String> {
    let target = fk_space(robot, theta_star).map_err(|e| e.to_string())?;
    let start = theta_star + offset;
    for frame in [ik::ErrorFrame::Body, ik::ErrorFrame::Space] {
        let options = IkOptions {
            frame,
            ..IkOptions::default()
        };
        let nr = ik::newton_raphson(robot, &target, &start, &options).map_err(|e| e.to_string())?;
        check_run(
            robot,
            &target,
            &nr,
            &options,
            &format!("Newton–Raphson ({frame:?})"),
        )?;
        let dls = ik::damped_least_squares(
            robot,
            &target,
            &start,
            &IkOptions {
                max_iterations: 500,
                ..options
            },
            &ik::DlsOptions {
                clamp_to_limits: false,
                ..ik::DlsOptions::default()
            },
        )
        .map_err(|e| e.to_string())?;
        check_run(robot, &target, &dls, &options, &format!("DLS ({frame:?})"))?;
    }
    Ok(())
}

fn check_run(
    robot: &Robot,
    target: &Matrix4<f64>,
    run: &ik::IkRun,
    options: &IkOptions,
    what: &str,
) -> Result<(), String> {
    ensure(run.converged && run.stop == StopReason::Converged, || {
        format!(
            "{what} did not converge: {:?} after {} steps, last error {:?}",
            run.stop,
            run.iterations(),
            run.last().map(|i| (i.error_angular, i.error_linear))
        )
    })?;
    for w in run.iterates.windows(2) {
        let jump = (&w[0].theta + &w[0].step - &w[1].theta).norm();
        ensure(jump < 1e-12, || {
            format!("{what}: θᵏ⁺¹ ≠ θᵏ + Δθᵏ by {jump:e}")
        })?;
    }
    ensure(
        run.iterates
            .iter()
            .all(|i| i.error_angular.is_finite() && i.error_linear.is_finite()),
        || format!("{what}: a non-finite error"),
    )?;
    let reached = fk_space(robot, &run.theta).map_err(|e| e.to_string())?;
    let vb = ik::body_error_twist(&reached, target);
    let (ew, ev) = (se3::angular(&vb).norm(), se3::linear(&vb).norm());
    // The space-frame linear error differs from the body one by p × ω: allow for it.
    let slack = 1.0 + se3::parts(target).1.norm();
    ensure(
        ew <= options.eomg && ev <= options.ev * slack + options.eomg * slack,
        || format!("{what}: final pose off by ‖ω_b‖ = {ew:e}, ‖v_b‖ = {ev:e}"),
    )
}

/// The restarts solver on the pose reached at a random configuration: converges, and its solution
/// reaches the target (and respects the limits).
pub fn restarts_reach(robot: &Robot, theta_star: &DVector<f64>, seed: u64) -> Result<bool, String> {
    let target = fk_space(robot, theta_star).map_err(|e| e.to_string())?;
    let options = IkOptions::default();
    let result = ik::solve_with_restarts(
        robot,
        &target,
        &robot.zero(),
        &options,
        &IkMethod::NewtonRaphson,
        &RestartOptions {
            restarts: 30,
            seed,
            within_limits: true,
        },
    )
    .map_err(|e| e.to_string())?;
    let Some(theta) = result.solution else {
        return Ok(false);
    };
    ensure(robot.within_limits(&theta), || {
        format!("{theta} outside the limits")
    })?;
    let reached = fk_space(robot, &theta).map_err(|e| e.to_string())?;
    let err = (reached - target).norm();
    ensure(err < 1e-5, || {
        format!("the accepted solution is off by {err:e}")
    })?;
    Ok(true)
}
