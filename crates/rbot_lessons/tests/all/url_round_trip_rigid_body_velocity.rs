//! Property test of the `Lesson` URL contract for `rigid_body_velocity`: for any state a URL can
//! describe, the query the lesson writes reads back without issues and to the same query.

use crate::common;

use common::{camera_param, vec3_param};
use proptest::prelude::*;
use rbot_lessons::lessons::rigid_body_velocity::{
    ANGLE_RANGE_DEG, AXIS_LIMIT, POSITION_LIMIT, RigidBodyVelocity, TIME_RANGE, TWIST_LIMIT,
};

fn state_query() -> impl Strategy<Value = String> {
    (
        (
            vec3_param(TWIST_LIMIT),
            vec3_param(TWIST_LIMIT),
            vec3_param(AXIS_LIMIT),
            vec3_param(POSITION_LIMIT),
            vec3_param(POSITION_LIMIT),
        ),
        (
            any::<bool>(),
            *ANGLE_RANGE_DEG.start()..=*ANGLE_RANGE_DEG.end(),
            *TIME_RANGE.start()..=*TIME_RANGE.end(),
            0u64..=1_000_000_000,
        ),
        camera_param(),
    )
        .prop_map(|((w, v, axis, p0, pt), (space, angle, t, seed), cam)| {
            let out = format!(
                "frame={}&w={w}&v={v}&axis={axis}&angle={angle}&p0={p0}&t={t}&pt={pt}&seed={seed}",
                if space { "space" } else { "body" }
            );
            out + &cam
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 1000, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn written_queries_read_back_to_themselves(query in state_query()) {
        common::assert_round_trip::<RigidBodyVelocity>(&query)?;
    }
}
