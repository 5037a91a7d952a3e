//! Unit tests of `euler_angles`: every right answer is accepted, some tasks are singular, the
//! order switch keeps the rotation, bad URL parameters are reported.

#![allow(clippy::float_cmp, reason = "tests compare exact values on purpose")]

use rbot_core::rotation::matrix_to_euler;

use super::*;

#[test]
fn every_correct_answer_is_accepted() {
    for seed in 0..300 {
        let task = euler_task(seed);
        let d = matrix_to_euler(task.order, &task.matrix);
        let mut answers: Vec<[f64; 3]> = vec![task.angles_deg];
        for s in d.solutions() {
            let deg = s.map(f64::to_degrees);
            answers.push(deg);
            answers.push([deg[0] + 360.0, deg[1] - 360.0, deg[2] + 720.0]);
        }
        if let Some(lock) = d.gimbal_lock() {
            for last in [-100.0_f64, 17.0, 170.0] {
                answers.push(
                    lock.solution_with_last(last.to_radians())
                        .map(f64::to_degrees),
                );
            }
        }
        for a in answers {
            assert!(
                check_euler_answer(&task, a).is_correct(),
                "seed {seed}: {a:?}"
            );
        }
        let wrong = [
            task.angles_deg[0] + 20.0,
            task.angles_deg[1],
            task.angles_deg[2],
        ];
        let f = check_euler_answer(&task, wrong);
        assert!(!f.is_correct(), "seed {seed}");
    }
}

#[test]
fn some_tasks_are_exactly_singular() {
    let singular = (0..200)
        .filter(|s| matrix_to_euler(euler_task(*s).order, &euler_task(*s).matrix).is_singular())
        .count();
    assert!((20..120).contains(&singular), "{singular}");
}

#[test]
fn order_switch_keeps_the_rotation_and_lock_is_reached() {
    let mut l = EulerAngles::default();
    let r = l.matrix();
    for o in EulerOrder::ALL {
        l.set_order(o);
        assert!((l.matrix() - r).norm() < 1e-12, "{o:?}");
    }
    l.set_order(EulerOrder::Zyz);
    l.go_to_gimbal_lock();
    assert!(matrix_to_euler(EulerOrder::Zyz, &l.matrix()).is_singular());
    l.set_order(EulerOrder::Zyx);
    l.go_to_gimbal_lock();
    assert_eq!(l.angles()[1].abs(), PI / 2.0);
}

#[test]
fn bad_parameters_are_reported() {
    for (url, name) in [
        ("order=abc", "order"),
        ("order=zzz", "order"),
        ("angles=1,2", "angles"),
        ("angles=1,2,400", "angles"),
        ("angles=1,NaN,3", "angles"),
        ("seed=1.5", "seed"),
        ("cam=a,b,c,d,e,f", "cam"),
    ] {
        let mut l = EulerAngles::default();
        let (q, _) = Query::parse(url);
        let issues = l.apply_query(&q);
        assert_eq!(issues.len(), 1, "{url}: {issues:?}");
        assert_eq!(issues[0].name, name);
        assert_eq!(l.angles(), EulerAngles::default().angles());
    }
}
