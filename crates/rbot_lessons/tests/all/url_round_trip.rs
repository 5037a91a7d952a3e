//! Property test of the `Lesson` contract for `manipulability_planar`: for any state a URL can
//! describe, the query the lesson writes reads back without issues and to the same query — so a
//! link always reproduces the view it was copied from (including zoomed-in and far-panned cameras
//! and angles written at full precision).

use crate::common;

use std::fmt::Write as _;

use proptest::prelude::*;
use rbot_lessons::lessons::manipulability_planar::{
    ANGLE_RANGE_DEG, FORCE_SCALE_RANGE, LENGTH_RANGE, ManipulabilityPlanar,
};

fn state_query() -> impl Strategy<Value = String> {
    (
        any::<bool>(),
        0usize..4,
        any::<bool>(),
        proptest::option::of((-2e6f64..2e6, -2e6f64..2e6, 1e-5f64..1e5)),
    )
        .prop_flat_map(|(three, ellipse, workspace, view)| {
            let dof = if three { 3 } else { 2 };
            (
                prop::collection::vec(*LENGTH_RANGE.start()..=*LENGTH_RANGE.end(), dof),
                prop::collection::vec(*ANGLE_RANGE_DEG.start()..=*ANGLE_RANGE_DEG.end(), dof),
                *FORCE_SCALE_RANGE.start()..=*FORCE_SCALE_RANGE.end(),
                1..=dof,
                Just((three, ellipse, workspace, view)),
            )
        })
        .prop_map(|(l, q, fscale, sweep, (three, ellipse, workspace, view))| {
            let list = |v: &[f64]| v.iter().map(f64::to_string).collect::<Vec<_>>().join(",");
            let mut s = format!(
                "robot={}&l={}&q={}&ellipse={}&fscale={fscale}&sweep={sweep}&workspace={}",
                if three { "3r" } else { "2r" },
                list(&l),
                list(&q),
                ["velocity", "force", "both", "none"][ellipse],
                u8::from(workspace)
            );
            if let Some((x, y, h)) = view {
                write!(s, "&view={x},{y},{h}").expect("writing to a String");
            }
            s
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn written_queries_read_back_to_themselves(query in state_query()) {
        common::assert_round_trip::<ManipulabilityPlanar>(&query)?;
    }
}
