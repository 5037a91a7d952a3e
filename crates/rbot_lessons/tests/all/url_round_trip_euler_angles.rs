//! Property test of the URL contract for `euler_angles`: any state a URL can describe is written
//! back to a query that reads back to itself with no issues.

use crate::common;

use std::fmt::Write as _;

use proptest::prelude::*;
use rbot_core::rotation::EulerOrder;
use rbot_lessons::lessons::euler_angles::{ANGLE_RANGE_DEG, EulerAngles};

fn state_query() -> impl Strategy<Value = String> {
    let angle = *ANGLE_RANGE_DEG.start()..=*ANGLE_RANGE_DEG.end();
    (
        0usize..12,
        (angle.clone(), angle.clone(), angle),
        proptest::option::of((-180f64..180.0, -88f64..88.0, 0.1f64..400.0, -50f64..50.0)),
        0u64..=1_000_000_000,
    )
        .prop_map(|(order, (a, b, c), cam, seed)| {
            let mut s = format!(
                "order={}&angles={a},{b},{c}&seed={seed}",
                EulerOrder::ALL[order].name()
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
        common::assert_round_trip::<EulerAngles>(&query)?;
    }
}
