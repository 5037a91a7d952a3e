//! Property test of the URL contract for `rodrigues`: for any state a URL can describe (any axis,
//! including zero, any angle in range, any N, any seed, any camera), the query the lesson writes
//! reads back without issues and to the same query.

use crate::common;

use std::fmt::Write as _;

use proptest::prelude::*;
use rbot_lessons::lessons::rodrigues::{ANGLE_RANGE_DEG, AXIS_LIMIT, MAX_TERMS, Rodrigues};

fn state_query() -> impl Strategy<Value = String> {
    (
        prop::collection::vec(-AXIS_LIMIT..=AXIS_LIMIT, 3),
        any::<bool>(),
        *ANGLE_RANGE_DEG.start()..=*ANGLE_RANGE_DEG.end(),
        0..=MAX_TERMS,
        0u64..=1_000_000_000,
        proptest::option::of((
            -400.0f64..400.0,
            -100.0f64..100.0,
            0.01f64..600.0,
            prop::collection::vec(-2e3f64..2e3, 3),
        )),
    )
        .prop_map(|(axis, zero, theta, n, seed, cam)| {
            let axis = if zero { vec![0.0; 3] } else { axis };
            let list = |v: &[f64]| v.iter().map(f64::to_string).collect::<Vec<_>>().join(",");
            let mut s = format!("axis={}&theta={theta}&n={n}&seed={seed}", list(&axis));
            if let Some((yaw, pitch, d, t)) = cam {
                write!(s, "&cam={yaw},{pitch},{d},{}", list(&t)).expect("writing to a String");
            }
            s
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 1000, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn written_queries_read_back_to_themselves(query in state_query()) {
        common::assert_round_trip::<Rodrigues>(&query)?;
    }
}
