//! Property test of the URL contract for `sampling_planners`: any planner, world, preset, seeds,
//! step size, sample count, neighbours and shown step read back to the same query.

use crate::common;

use proptest::prelude::*;

fn state_query() -> impl Strategy<Value = String> {
    (
        prop::sample::select(vec!["rrt", "connect", "prm"]),
        prop::sample::select(vec!["plane", "arm"]),
        prop::sample::select(vec!["circles", "narrow", "wall"]),
        0u64..=1_000_000_000,
        100u32..=2000,
        10usize..=1000,
        1usize..=30,
        proptest::option::of(0usize..=3000),
        0u64..=1_000_000_000,
    )
        .prop_map(|(p, w, o, ps, eps, n, k, it, seed)| {
            let it = it.map_or(String::new(), |i| format!("&it={i}"));
            format!(
                "planner={p}&world={w}&obs={o}&pseed={ps}&eps={}&n={n}&k={k}{it}&seed={seed}",
                f64::from(eps) / 1000.0
            )
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn written_queries_read_back_to_themselves(query in state_query()) {
        common::assert_round_trip::<rbot_lessons::lessons::sampling_planners::SamplingPlanners>(&query)?;
    }
}
