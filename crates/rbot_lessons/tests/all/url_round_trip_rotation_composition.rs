//! Property test of the URL contract for `rotation_composition`: any state a URL can describe is
//! written back to a query that reads back to itself with no issues.

use crate::common;

use std::fmt::Write as _;

use proptest::prelude::*;
use rbot_lessons::lessons::rotation_composition::{
    MAX_STEPS, RotationComposition, STEP_ANGLE_RANGE_DEG,
};

fn state_query() -> impl Strategy<Value = String> {
    prop::collection::vec(
        (
            0usize..3,
            any::<bool>(),
            *STEP_ANGLE_RANGE_DEG.start()..=*STEP_ANGLE_RANGE_DEG.end(),
        ),
        0..=MAX_STEPS,
    )
    .prop_flat_map(|steps| {
        let n = steps.len();
        (
            Just(steps),
            0..=n,
            any::<bool>(),
            any::<bool>(),
            proptest::option::of((-180f64..180.0, -88f64..88.0, 0.1f64..400.0, -50f64..50.0)),
            0u64..=1_000_000_000,
        )
    })
    .prop_map(|(steps, at, reverse, goal, cam, seed)| {
        let tokens: Vec<String> = steps
            .iter()
            .map(|(axis, fixed, deg)| {
                format!(
                    "{}{}{deg}",
                    ["x", "y", "z"][*axis],
                    if *fixed { "f" } else { "c" }
                )
            })
            .collect();
        let mut s = format!(
            "steps={}&at={at}&reverse={}&goal={}&seed={seed}",
            tokens.join(","),
            u8::from(reverse),
            u8::from(goal)
        );
        if let Some((yaw, pitch, d, t)) = cam {
            write!(s, "&cam={yaw},{pitch},{d},{t},{},0.5", -t).expect("writing to a String");
        }
        s
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 1000, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn written_queries_read_back_to_themselves(query in state_query()) {
        common::assert_round_trip::<RotationComposition>(&query)?;
    }
}
