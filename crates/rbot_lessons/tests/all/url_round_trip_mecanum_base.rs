//! Property test of the `Lesson` URL contract for `mecanum_base` (each case simulates the mission
//! to its time `t`, so fewer cases than elsewhere).

use crate::common;

use proptest::prelude::*;
use rbot_lessons::lessons::mecanum_base::{
    ACCEL_RANGE, KD_RANGE, KP_RANGE, MecanumBase, SIDE_RANGE, SPEED_RANGE, TORQUE_RANGE,
};

fn r(range: &std::ops::RangeInclusive<f64>) -> std::ops::RangeInclusive<f64> {
    *range.start()..=*range.end()
}

fn state_query() -> impl Strategy<Value = String> {
    (
        (SIDE_RANGE, SIDE_RANGE, 0u64..=1_000_000_000),
        (
            r(&SPEED_RANGE),
            r(&ACCEL_RANGE),
            r(&KP_RANGE),
            r(&KD_RANGE),
            r(&TORQUE_RANGE),
        ),
        (0.0..=5.0f64, 0u64..=1_000_000_000, any::<bool>()),
        (any::<bool>(), common::camera_param()),
    )
        .prop_map(
            |((rows, cols, maze), (v, a, kp, kd, tmax), (t, seed, drive), (three_d, cam))| {
                format!(
                    "rows={rows}&cols={cols}&maze={maze}&v={v}&a={a}&kp={kp}&kd={kd}&tmax={tmax}\
                     &t={t}&mode={}&view={}&seed={seed}{cam}",
                    if drive { "drive" } else { "goal" },
                    if three_d { "3d" } else { "top" },
                )
            },
        )
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 40, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn written_queries_read_back_to_themselves(query in state_query()) {
        common::assert_round_trip::<MecanumBase>(&query)?;
    }
}
