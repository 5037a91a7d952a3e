//! The integrators of `rbot_core::simulate` on problems solved by hand — the harmonic oscillator
//! `q̈ = −q` (solution `cos t`; explicit Euler multiplies its energy by exactly `1 + h²` a step) —
//! and on the Modern Robotics example arm falling freely under gravity (total energy conserved),
//! plus the runs that must stop with a reason: a finite-time blow-up, a failing model, bad
//! settings and too many steps. Runs natively and in the browser.

use crate::common;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use common::dynamics::mr_example;
use nalgebra::{DVector, Vector3, Vector6};
use rbot_core::dynamics::Chain;
use rbot_core::simulate::{Integrator, MAX_STEPS, Model, State, StopReason, simulate};

fn start(q: &[f64], v: &[f64]) -> State {
    State {
        t: 0.0,
        q: DVector::from_column_slice(q),
        v: DVector::from_column_slice(v),
    }
}

fn oscillator() -> impl Model {
    |_t: f64, q: &DVector<f64>, _v: &DVector<f64>| Ok(-q)
}

fn oscillator_energy(s: &State) -> f64 {
    0.5 * (s.q[0] * s.q[0] + s.v[0] * s.v[0])
}

const DP: Integrator = Integrator::DormandPrince {
    rtol: 1e-10,
    atol: 1e-12,
};

#[test]
fn explicit_euler_gains_exactly_one_plus_h_squared_per_step() {
    let h = 0.01;
    let run = simulate(
        Integrator::ExplicitEuler,
        &mut oscillator(),
        Some(&mut oscillator_energy),
        start(&[1.0], &[0.0]),
        10.0,
        h,
    );
    assert_eq!(run.stop, None);
    assert_eq!(run.states.len(), 1001);
    let expected = 0.5 * (1.0 + h * h).powi(1000);
    let last = *run.energy.last().expect("energies");
    assert!(
        (last - expected).abs() < 1e-12,
        "E(10) = {last}, (1 + h²)¹⁰⁰⁰ / 2 = {expected}"
    );
    assert!(last > 0.55, "a visible 10 % gain");
}

#[test]
fn semi_implicit_euler_keeps_the_energy_bounded() {
    let h = 0.01;
    let run = simulate(
        Integrator::SemiImplicitEuler,
        &mut oscillator(),
        Some(&mut oscillator_energy),
        start(&[1.0], &[0.0]),
        100.0,
        h,
    );
    assert_eq!(run.stop, None);
    let worst = run
        .energy
        .iter()
        .map(|e| (e - 0.5).abs() / 0.5)
        .fold(0.0, f64::max);
    assert!(
        worst < h,
        "over 10 000 steps the energy stays within {worst:e} (< h) of 1/2"
    );
}

#[test]
fn rk4_and_dormand_prince_follow_cos_t() {
    let run = simulate(
        Integrator::Rk4,
        &mut oscillator(),
        None,
        start(&[1.0], &[0.0]),
        10.0,
        0.01,
    );
    let last = run.states.last().expect("states");
    assert!(
        (last.t - 10.0).abs() < 1e-12 && (last.q[0] - 10f64.cos()).abs() < 1e-8,
        "RK4: q(10) = {}",
        last.q[0]
    );
    assert!(
        (last.v[0] + 10f64.sin()).abs() < 1e-8,
        "RK4: v(10) = {}",
        last.v[0]
    );
    let run = simulate(
        DP,
        &mut oscillator(),
        None,
        start(&[1.0], &[0.0]),
        10.0,
        0.1,
    );
    let last = run.states.last().expect("states");
    assert_eq!(run.stop, None);
    assert!(
        (last.t - 10.0).abs() < 1e-12 && (last.q[0] - 10f64.cos()).abs() < 1e-8,
        "DP: q(10) = {}",
        last.q[0]
    );
    assert!(
        run.states.len() < 1000,
        "the error control takes larger steps than RK4's 0.01: {} states",
        run.states.len()
    );
}

/// The example arm with no torques under gravity: `K + V` is constant along the true motion. RK4
/// (1 ms) and Dormand–Prince (rtol 1e-9) hold it over 1 s to 1e-8 and 1e-7; over 5 s at 1 ms,
/// semi-implicit Euler stays within 2.5 % (1.9 % measured) and explicit Euler drifts about five
/// times as far (9.4 %). In `(q, q̇)` with a mass matrix that changes with `q`, semi-implicit Euler
/// is not exactly symplectic, so its error grows too, only slower.
#[test]
fn a_falling_arm_conserves_energy_except_under_explicit_euler() {
    let (mlist, glist, slist) = mr_example();
    let chain = Chain::new(&mlist, &glist, &slist).expect("valid");
    let g = Vector3::new(0.0, 0.0, -9.8);
    let tau = DVector::zeros(3);
    let drift = |integrator: Integrator, h: f64, t_end: f64| {
        let mut model = |_t: f64, q: &DVector<f64>, v: &DVector<f64>| {
            chain
                .forward_dynamics_aba(q, v, &tau, &g, &Vector6::zeros())
                .map_err(|e| e.to_string())
        };
        let mut energy = |s: &State| {
            chain.kinetic_energy(&s.q, &s.v).unwrap_or(f64::NAN)
                + chain.potential_energy(&s.q, &g).unwrap_or(f64::NAN)
        };
        let run = simulate(
            integrator,
            &mut model,
            Some(&mut energy),
            start(&[0.3, -0.5, 1.0], &[0.5, 0.0, -0.5]),
            t_end,
            h,
        );
        assert_eq!(run.stop, None, "{integrator:?}");
        let e0 = run.energy[0];
        let scale = e0.abs().max(1.0);
        run.energy
            .iter()
            .map(|e| (e - e0).abs() / scale)
            .fold(0.0, f64::max)
    };
    let rk4 = drift(Integrator::Rk4, 1e-3, 1.0);
    let dp = drift(
        Integrator::DormandPrince {
            rtol: 1e-9,
            atol: 1e-12,
        },
        1e-2,
        1.0,
    );
    let symplectic = drift(Integrator::SemiImplicitEuler, 1e-3, 5.0);
    let euler = drift(Integrator::ExplicitEuler, 1e-3, 5.0);
    assert!(rk4 < 1e-8, "RK4 drift {rk4:e}");
    assert!(dp < 1e-7, "Dormand–Prince drift {dp:e}");
    assert!(
        symplectic < 2.5e-2,
        "semi-implicit Euler drift {symplectic:e}"
    );
    assert!(
        euler > 3.0 * symplectic,
        "explicit Euler drifts visibly more: {euler:e} vs {symplectic:e}"
    );
}

#[test]
fn a_blow_up_stops_with_a_reason_and_keeps_finite_states() {
    // q̈ = 10 q³ from q = 1 escapes to infinity in finite time (about t = 0.42).
    let mut model = |_t: f64, q: &DVector<f64>, _v: &DVector<f64>| Ok(q.map(|x| 10.0 * x * x * x));
    for integrator in [
        Integrator::ExplicitEuler,
        Integrator::SemiImplicitEuler,
        Integrator::Rk4,
        DP,
    ] {
        let run = simulate(
            integrator,
            &mut model,
            None,
            start(&[1.0], &[0.0]),
            10.0,
            0.01,
        );
        assert!(
            matches!(
                run.stop,
                Some(StopReason::NotFinite { .. } | StopReason::StepTooSmall { .. })
            ),
            "{integrator:?}: {:?}",
            run.stop
        );
        assert!(
            run.states
                .iter()
                .all(|s| s.q[0].is_finite() && s.v[0].is_finite()),
            "{integrator:?} kept only finite states"
        );
        let t = run.states.last().map_or(0.0, |s| s.t);
        assert!(
            t < 1.0,
            "{integrator:?} stopped near the blow-up, at t = {t}"
        );
        let message = run.stop.expect("a reason").to_string();
        assert!(message.contains("t = "), "{message}");
    }
}

#[test]
fn a_failing_model_and_bad_settings_stop_the_run() {
    let mut model = |t: f64, q: &DVector<f64>, _v: &DVector<f64>| {
        if t > 0.5 {
            Err("the mass matrix is singular".to_owned())
        } else {
            Ok(-q)
        }
    };
    let run = simulate(
        Integrator::Rk4,
        &mut model,
        None,
        start(&[1.0], &[0.0]),
        1.0,
        0.1,
    );
    match &run.stop {
        Some(StopReason::Model { t, message }) => {
            assert!(
                *t <= 0.5 + 1e-9 && message.contains("singular"),
                "{t} {message}"
            );
        }
        other => panic!("expected a model failure, got {other:?}"),
    }
    assert!(
        run.states.len() >= 5,
        "the states before the failure are kept"
    );
    for h in [0.0, -1.0, f64::NAN] {
        let run = simulate(
            Integrator::Rk4,
            &mut oscillator(),
            None,
            start(&[1.0], &[0.0]),
            1.0,
            h,
        );
        assert!(
            matches!(run.stop, Some(StopReason::BadSettings(_))),
            "h = {h}"
        );
        assert_eq!(run.states.len(), 1, "only the initial state");
    }
    let bad_tolerance = Integrator::DormandPrince {
        rtol: 0.0,
        atol: 0.0,
    };
    let run = simulate(
        bad_tolerance,
        &mut oscillator(),
        None,
        start(&[1.0], &[0.0]),
        1.0,
        0.1,
    );
    assert!(
        matches!(run.stop, Some(StopReason::BadSettings(_))),
        "{:?}",
        run.stop
    );
    let mut wrong_size = |_t: f64, _q: &DVector<f64>, _v: &DVector<f64>| Ok(DVector::zeros(2));
    let run = simulate(
        Integrator::Rk4,
        &mut wrong_size,
        None,
        start(&[1.0], &[0.0]),
        1.0,
        0.1,
    );
    assert!(
        matches!(run.stop, Some(StopReason::Model { .. })),
        "{:?}",
        run.stop
    );
    // A state with more coordinates than velocities is refused by every integrator (it used to
    // reach nalgebra's size assertion in `q + v h`).
    for integrator in [
        Integrator::ExplicitEuler,
        Integrator::SemiImplicitEuler,
        Integrator::Rk4,
        Integrator::DormandPrince {
            rtol: 1e-9,
            atol: 1e-12,
        },
    ] {
        let run = simulate(
            integrator,
            &mut oscillator(),
            None,
            start(&[1.0, 2.0], &[0.0]),
            1.0,
            0.1,
        );
        assert!(
            matches!(run.stop, Some(StopReason::BadSettings(m)) if m.contains("velocities")),
            "{integrator:?}: {:?}",
            run.stop
        );
        assert_eq!(run.states.len(), 1, "only the initial state");
    }
}

#[test]
fn a_run_is_bounded_in_steps() {
    let run = simulate(
        Integrator::ExplicitEuler,
        &mut oscillator(),
        None,
        start(&[1.0], &[0.0]),
        1.0,
        1e-7,
    );
    assert!(
        matches!(run.stop, Some(StopReason::TooManySteps { steps, .. }) if steps == MAX_STEPS),
        "{:?}",
        run.stop
    );
    assert_eq!(run.states.len(), MAX_STEPS + 1);
}
