//! Property test of the `Lesson` URL contract for `screws_and_twists`: for any state a URL can
//! describe, the query the lesson writes reads back without issues and to the same query.

use crate::common;

use common::{camera_param, vec3_param};
use proptest::prelude::*;
use rbot_lessons::lessons::screws_and_twists::{
    DIRECTION_LIMIT, DISTANCE_RANGE, PITCH_RANGE, POINT_LIMIT, ScrewsAndTwists, THETA_RANGE_DEG,
    TIME_RANGE, WRENCH_LIMIT,
};

fn range(r: &std::ops::RangeInclusive<f64>) -> std::ops::RangeInclusive<f64> {
    *r.start()..=*r.end()
}

fn state_query() -> impl Strategy<Value = String> {
    (
        (
            vec3_param(POINT_LIMIT),
            vec3_param(DIRECTION_LIMIT),
            vec3_param(WRENCH_LIMIT),
            vec3_param(WRENCH_LIMIT),
        ),
        (
            range(&PITCH_RANGE),
            any::<bool>(),
            range(&THETA_RANGE_DEG),
            range(&DISTANCE_RANGE),
            range(&TIME_RANGE),
        ),
        0u64..=1_000_000_000,
        camera_param(),
    )
        .prop_map(|((q, s, m, f), (h, inf, theta, d, t), seed, cam)| {
            let out = format!(
                "q={q}&s={s}&h={h}&inf={}&theta={theta}&d={d}&t={t}&m={m}&f={f}&seed={seed}",
                u8::from(inf)
            );
            out + &cam
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 1000, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn written_queries_read_back_to_themselves(query in state_query()) {
        common::assert_round_trip::<ScrewsAndTwists>(&query)?;
    }
}
