//! Unit tests of the lesson: the steps match the solver, the advertised solution counts, every
//! seeded exercise accepts its own answer, the modes read their names.

use rbot_core::ik;

use super::*;

#[test]
fn step_equations_are_the_solvers() {
    let lesson = PadenKahan::default();
    let ik = lesson
        .elbow_ik()
        .expect("the elbow preset is an elbow manipulator");
    assert_eq!(ik.solutions.len(), 8, "the default target has 8 solutions");
    for sol in &ik.solutions {
        for (k, step) in sol.steps.iter().enumerate() {
            assert_eq!(step.equation, STEP_EQUATIONS[k]);
            assert_eq!(step.joints, STEP_JOINTS[k]);
        }
        assert!(sol.residual < 1e-9, "{}", sol.residual);
    }
}

#[test]
fn the_unreachable_example_fails_at_step_1() {
    let t = target_pose(&UNREACHABLE_TARGET, &[0.0; 3]);
    let ik = ik::elbow(&presets::elbow(), &t).expect("posed");
    assert!(ik.solutions.is_empty());
    let f = ik.failures.first().expect("a failure");
    assert_eq!(f.subproblem, 3);
    assert_eq!(step_of_joint(f.joints[0]), 1);
}

#[test]
fn default_subproblems_have_the_advertised_solutions() {
    let l = PadenKahan::default();
    assert_eq!(l.subproblem1().unwrap().solutions.count(), Some(1));
    assert_eq!(l.subproblem2().unwrap().solutions.count(), Some(2));
    assert_eq!(l.subproblem3().unwrap().solutions.count(), Some(2));
}

#[test]
fn every_seeded_exercise_accepts_its_answer() {
    let mut counts = [0_usize; 3];
    let mut angles = 0;
    for seed in 0..300 {
        let inst = PkExercise::new(seed);
        let want = inst
            .answer()
            .unwrap_or_else(|| panic!("seed {seed}: {inst:?}"));
        assert!(inst.check(&format!("{want}")).is_correct(), "seed {seed}");
        match inst {
            PkExercise::Angle { .. } => {
                angles += 1;
                assert!(inst.check(&format!("{}", want + 360.0)).is_correct());
                assert!(!inst.check(&format!("{}", want + 30.0)).is_correct());
            }
            PkExercise::Count { .. } => {
                #[expect(
                    clippy::cast_possible_truncation,
                    clippy::cast_sign_loss,
                    reason = "a count of 0, 1 or 2"
                )]
                let n = want as usize;
                counts[n] += 1;
                assert!(!inst.check(&format!("{}", want + 1.0)).is_correct());
            }
        }
    }
    assert!(
        angles > 0 && counts.iter().all(|&c| c > 0),
        "{angles} {counts:?}"
    );
}

#[test]
fn modes_read_their_own_names() {
    for m in Mode::ALL {
        assert_eq!(Mode::from_param(m.param()), Some(m));
    }
    assert_eq!(Mode::from_param("4"), None);
}
