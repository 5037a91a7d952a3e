//! Property test of the URL contract for `paden_kahan`: for any state a URL can describe (each
//! subproblem with its points, axes and distance, or the elbow manipulator with a target, a step the
//! walk-through can reach and one of its solutions; the exercise seed; the camera), the query the
//! lesson writes reads back without issues and to the same query.

use crate::common;

use std::fmt::Write as _;

use proptest::prelude::*;
use rbot_core::ik;
use rbot_core::robot::presets;
use rbot_lessons::lessons::paden_kahan::{
    ANGLE_LIMIT_DEG, AXIS_LIMIT, DELTA_RANGE, POINT_LIMIT, PadenKahan, STEPS, TARGET_LIMIT,
    step_of_joint, target_pose,
};

/// A number within `±limit` with at most three decimals, as the lesson writes them.
fn thousandths(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    #[expect(
        clippy::cast_possible_truncation,
        reason = "the limits in thousandths are far inside i64"
    )]
    let range = (lo * 1000.0).round() as i64..=(hi * 1000.0).round() as i64;
    range.prop_map(|k| k as f64 / 1000.0)
}

fn vec3(limit: f64) -> impl Strategy<Value = [f64; 3]> {
    prop::array::uniform3(thousandths(-limit, limit))
}

fn list(v: &[f64; 3]) -> String {
    format!("{},{},{}", v[0], v[1], v[2])
}

fn subproblem_query() -> impl Strategy<Value = String> {
    (
        1u8..=3,
        vec3(POINT_LIMIT),
        vec3(POINT_LIMIT),
        vec3(AXIS_LIMIT),
        vec3(AXIS_LIMIT),
        thousandths(*DELTA_RANGE.start(), *DELTA_RANGE.end()),
    )
        .prop_map(|(sub, p, q, w1, w2, delta)| {
            let mut s = format!("sub={sub}&p={}&q={}", list(&p), list(&q));
            match sub {
                2 => write!(s, "&w1={}&w2={}", list(&w1), list(&w2)),
                3 => write!(s, "&w={}&delta={delta}", list(&w1)),
                _ => write!(s, "&w={}", list(&w1)),
            }
            .expect("writing to a String");
            s
        })
}

fn elbow_query() -> impl Strategy<Value = String> {
    (
        vec3(TARGET_LIMIT),
        vec3(ANGLE_LIMIT_DEG),
        0..STEPS,
        0usize..8,
    )
        .prop_map(|(target, rpy, step, branch)| {
            // Pick a step and a solution that this target has, as the lesson's controls would.
            let ik = ik::elbow(&presets::elbow(), &target_pose(&target, &rpy))
                .expect("the elbow preset and a rigid target");
            let last = if ik.solutions.is_empty() {
                ik.failures
                    .first()
                    .and_then(|f| f.joints.first())
                    .map_or(1, |&j| step_of_joint(j))
            } else {
                STEPS
            };
            let n = ik.solutions.len().max(1);
            format!(
                "sub=elbow&target={}&rpy={}&step={}&branch={}",
                list(&target),
                list(&rpy),
                1 + step % last,
                1 + branch % n
            )
        })
}

fn state_query() -> impl Strategy<Value = String> {
    (
        prop_oneof![subproblem_query(), elbow_query()],
        proptest::option::of(0u64..=1_000_000_000),
        proptest::option::of((-179.0f64..179.0, -80.0f64..80.0, 0.5f64..20.0)),
    )
        .prop_map(|(mut s, seed, cam)| {
            if let Some(seed) = seed {
                write!(s, "&seed={seed}").expect("writing to a String");
            }
            if let Some((yaw, pitch, d)) = cam {
                write!(s, "&cam={yaw},{pitch},{d},0.1,-0.2,0.3").expect("writing to a String");
            }
            s
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn written_queries_read_back_to_themselves(query in state_query()) {
        common::assert_round_trip::<PadenKahan>(&query)?;
    }
}
