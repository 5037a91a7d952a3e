//! Property test of the URL contract for `urdf_viewer`: for any state a URL can describe (any bundled
//! example, joint values within its slider ranges, a selected joint or none, seed, camera), the query
//! the lesson writes reads back without issues and to the same query.

#![allow(
    clippy::cast_possible_truncation,
    reason = "slider ranges in thousandths are far inside i64"
)]

use crate::common;

use std::fmt::Write as _;

use proptest::prelude::*;
use rbot_core::robot::presets::Preset;
use rbot_lessons::lessons::urdf_viewer::UrdfViewer;
use rbot_lessons::robot_view;

fn state_query() -> impl Strategy<Value = String> {
    prop::sample::select(Preset::ALL.to_vec())
        .prop_flat_map(|preset| {
            let robot = rbot_core::urdf::parse(preset.urdf()).expect("bundled files read");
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
                proptest::option::of(1..=n),
                0u64..=1_000_000_000,
                proptest::option::of((-179.0f64..179.0, -80.0f64..80.0, 0.5f64..20.0)),
            )
        })
        .prop_map(|(preset, q, sel, seed, cam)| {
            let q: Vec<String> = q.iter().map(|x| format!("{x}")).collect();
            let mut s = format!("robot={}&q={}&seed={seed}", preset.id(), q.join(","));
            if let Some(k) = sel {
                write!(s, "&sel={k}").expect("writing to a String");
            }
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
        common::assert_round_trip::<UrdfViewer>(&query)?;
    }
}

#[test]
fn a_loaded_file_writes_only_its_marker_and_the_seed() {
    use rbot_lessons::{Lesson as _, Query};
    let mut lesson = UrdfViewer::default();
    let (q, _) = Query::parse("seed=7&sel=2");
    assert!(lesson.apply_query(&q).is_empty());
    lesson.load_urdf_text(Preset::Scara.urdf(), "scara.urdf");
    let written = rbot_lessons::url_state::encode(&lesson.to_query());
    assert_eq!(written, "robot=urdf&seed=7");
    let (q, _) = Query::parse(&written);
    let issues = UrdfViewer::default().apply_query(&q);
    assert_eq!(issues.len(), 1, "only the file is missing: {issues:?}");
    assert_eq!(issues[0].name, "robot");
}
