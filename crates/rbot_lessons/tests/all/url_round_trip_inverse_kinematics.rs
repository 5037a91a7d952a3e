//! Property test of the URL contract for `inverse_kinematics`: for any state a URL can describe (any
//! part shown; 2R lengths, target and 2D view; the elbow manipulator's target pose and chosen
//! solution; any bundled robot with start joints within its slider ranges, a target frame, method,
//! damping and shown iterate; seed; the 3D camera of the part shown), the query the lesson writes
//! reads back without issues and to the same query.

#![allow(
    clippy::cast_possible_truncation,
    reason = "slider ranges in thousandths are far inside i64"
)]

use crate::common;

use std::fmt::Write as _;

use proptest::prelude::*;
use rbot_core::robot::presets::Preset;
use rbot_lessons::lessons::inverse_kinematics::{
    ANGLE_RANGE_DEG, ELBOW_POSITION_RANGE, GOAL_POSITION_RANGE, InverseKinematics, LENGTH_RANGE,
    MAX_ITERATIONS, TARGET_RANGE,
};
use rbot_lessons::robot_view;

/// A number in `range` with three decimals, as the lesson writes it.
fn thousandths(range: &std::ops::RangeInclusive<f64>) -> impl Strategy<Value = f64> + use<> {
    ((range.start() * 1000.0).ceil() as i64..=(range.end() * 1000.0).floor() as i64)
        .prop_map(|k| k as f64 / 1000.0)
}

fn list(values: &[f64]) -> String {
    values
        .iter()
        .map(|x| format!("{x}"))
        .collect::<Vec<_>>()
        .join(",")
}

fn pose(position: &std::ops::RangeInclusive<f64>) -> impl Strategy<Value = String> + use<> {
    (
        prop::array::uniform3(thousandths(position)),
        prop::array::uniform3(thousandths(&ANGLE_RANGE_DEG)),
    )
        .prop_map(|(p, a)| list(&[p[0], p[1], p[2], a[0], a[1], a[2]]))
}

fn planar_and_elbow() -> impl Strategy<Value = String> {
    (
        prop::sample::select(vec!["2r", "elbow", "numerical"]),
        prop::array::uniform2(thousandths(&LENGTH_RANGE)),
        prop::array::uniform2(thousandths(&TARGET_RANGE)),
        proptest::option::of((-500i32..=500, -500i32..=500, 50i32..=1000)),
        pose(&ELBOW_POSITION_RANGE),
        1usize..=8,
    )
        .prop_map(|(mode, l, t, view, pose, sol)| {
            let mut s = format!(
                "mode={mode}&l={}&target={}&pose={pose}&sol={sol}",
                list(&l),
                list(&t)
            );
            if let Some((cx, cy, h)) = view {
                let (cx, cy, h) = (f64::from(cx), f64::from(cy), f64::from(h));
                write!(s, "&view={},{},{}", cx / 100.0, cy / 100.0, h / 100.0)
                    .expect("writing to a String");
            }
            s
        })
}

fn numerical() -> impl Strategy<Value = String> {
    prop::sample::select(Preset::ALL.to_vec()).prop_flat_map(|preset| {
        let robot = preset.robot();
        let joints: Vec<_> = (0..robot.dof())
            .map(|i| {
                let (lo, hi) = robot.slider_range(i);
                let (lo, hi) = (
                    robot_view::display_value(&robot, i, lo),
                    robot_view::display_value(&robot, i, hi),
                );
                // Strictly inside the range.
                thousandths(&(lo + 0.001..=hi - 0.001))
            })
            .collect();
        (
            Just(preset),
            joints,
            pose(&GOAL_POSITION_RANGE),
            prop::sample::select(vec!["nr", "dls"]),
            1000u32..=1_000_000,
            0..=MAX_ITERATIONS,
        )
            .prop_map(|(preset, q, goal, method, lambda, iter)| {
                format!(
                    "robot={}&q={}&goal={goal}&method={method}&lambda={}&iter={iter}",
                    preset.id(),
                    list(&q),
                    f64::from(lambda) / 1e6
                )
            })
    })
}

fn state_query() -> impl Strategy<Value = String> {
    (
        planar_and_elbow(),
        numerical(),
        0u64..=1_000_000_000,
        proptest::option::of((-179.0f64..179.0, -80.0f64..80.0, 0.5f64..20.0)),
    )
        .prop_map(|(a, b, seed, cam)| {
            let mut s = format!("{a}&{b}&seed={seed}");
            if let Some((yaw, pitch, d)) = cam
                && !a.starts_with("mode=2r")
            {
                write!(s, "&cam={yaw},{pitch},{d},0.1,-0.2,0.3").expect("writing to a String");
            }
            s
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn written_queries_read_back_to_themselves(query in state_query()) {
        common::assert_round_trip::<InverseKinematics>(&query)?;
    }
}
