//! Property test of the URL contract for `forward_kinematics`: for any state a URL can describe (any
//! bundled robot, joint values within its slider ranges, form, step, flags, seed, camera), the query
//! the lesson writes reads back without issues and to the same query.

#![allow(
    clippy::cast_possible_truncation,
    reason = "slider ranges in thousandths are far inside i64"
)]

use crate::common;

use std::fmt::Write as _;

use proptest::prelude::*;
use rbot_core::robot::presets::Preset;
use rbot_lessons::lessons::forward_kinematics::ForwardKinematics;
use rbot_lessons::robot_view;

fn state_query() -> impl Strategy<Value = String> {
    prop::sample::select(Preset::ALL.to_vec())
        .prop_flat_map(|preset| {
            let robot = preset.robot();
            let n = robot.dof();
            let joints: Vec<_> = (0..n)
                .map(|i| {
                    let (lo, hi) = robot.slider_range(i);
                    let (lo, hi) = (
                        robot_view::display_value(&robot, i, lo),
                        robot_view::display_value(&robot, i, hi),
                    );
                    // Three decimals, as the lesson writes them, strictly inside the range.
                    ((lo * 1000.0).ceil() as i64..=(hi * 1000.0).floor() as i64)
                        .prop_map(|k| k as f64 / 1000.0)
                })
                .collect();
            (
                Just(preset),
                joints,
                prop::sample::select(vec!["space", "body"]),
                0..=n,
                any::<(bool, bool)>(),
                0u64..=1_000_000_000,
                proptest::option::of((-179.0f64..179.0, -80.0f64..80.0, 0.5f64..20.0)),
            )
        })
        .prop_map(|(preset, q, form, step, (home, hw8), seed, cam)| {
            let q: Vec<String> = q.iter().map(|x| format!("{x}")).collect();
            let mut s = format!(
                "robot={}&q={}&form={form}&step={step}&home={}&hw8={}&seed={seed}",
                preset.id(),
                q.join(","),
                u8::from(home),
                u8::from(hw8)
            );
            if let Some((yaw, pitch, d)) = cam {
                write!(s, "&cam={yaw},{pitch},{d},0.1,-0.2,0.3").expect("writing to a String");
            }
            s
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn written_queries_read_back_to_themselves(query in state_query()) {
        common::assert_round_trip::<ForwardKinematics>(&query)?;
    }
}
