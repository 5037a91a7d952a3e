//! Property test of the URL contract for `homogeneous_transforms`: for any state a URL can describe
//! (1 to 6 frames, any selection, point and frame, flags, matrix text, seed, camera), the query the
//! lesson writes reads back without issues and to the same query.

use crate::common;

use std::fmt::Write as _;

use proptest::prelude::*;
use rbot_lessons::lessons::homogeneous_transforms::{
    ANGLE_RANGE_DEG, HomogeneousTransforms, MAX_FRAMES, OFFSET_LIMIT, POINT_LIMIT,
};

fn frame() -> impl Strategy<Value = String> {
    (
        prop::sample::select(vec!["x", "y", "z"]),
        *ANGLE_RANGE_DEG.start()..=*ANGLE_RANGE_DEG.end(),
        prop::collection::vec(-OFFSET_LIMIT..=OFFSET_LIMIT, 3),
    )
        .prop_map(|(a, t, p)| format!("{a},{t},{},{},{}", p[0], p[1], p[2]))
}

fn matrix_param() -> impl Strategy<Value = String> {
    prop_oneof![
        prop::collection::vec(prop::collection::vec(-9.0f64..9.0, 3), 3),
        prop::collection::vec(prop::collection::vec(-9.0f64..9.0, 4), 4),
        prop::collection::vec(prop::collection::vec(-9.0f64..9.0, 0..6), 0..6),
    ]
    .prop_map(|rows| {
        rows.iter()
            .map(|r| {
                r.iter()
                    .map(|x| format!("{x:.3}"))
                    .collect::<Vec<_>>()
                    .join(",")
            })
            .filter(|r| !r.is_empty())
            .collect::<Vec<_>>()
            .join(";")
    })
}

fn state_query() -> impl Strategy<Value = String> {
    (prop::collection::vec(frame(), 1..=MAX_FRAMES))
        .prop_flat_map(|frames| {
            let n = frames.len();
            (
                Just(frames),
                1..=n,
                prop::collection::vec(-POINT_LIMIT..=POINT_LIMIT, 3),
                0..=n,
                any::<(bool, bool)>(),
                proptest::option::of(matrix_param()),
                0u64..=1_000_000_000,
                proptest::option::of((-400.0f64..400.0, -100.0f64..100.0, 0.01f64..600.0)),
            )
        })
        .prop_map(|(frames, sel, pt, inf, (vec, rev), m, seed, cam)| {
            let mut s = format!(
                "f={}&sel={sel}&pt={},{},{}&in={}&vec={}&rev={}&seed={seed}",
                frames.join(";"),
                pt[0],
                pt[1],
                pt[2],
                if inf == 0 {
                    "s".to_owned()
                } else {
                    inf.to_string()
                },
                u8::from(vec),
                u8::from(rev)
            );
            if let Some(m) = m
                && !m.is_empty()
            {
                write!(s, "&m={m}").expect("writing to a String");
            }
            if let Some((yaw, pitch, d)) = cam {
                write!(s, "&cam={yaw},{pitch},{d},0.5,-0.25,1").expect("writing to a String");
            }
            s
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 1000, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn written_queries_read_back_to_themselves(query in state_query()) {
        common::assert_round_trip::<HomogeneousTransforms>(&query)?;
    }
}
