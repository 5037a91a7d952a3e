//! Property test of the URL contract for `configuration_space`: for any state a URL can describe
//! (circles and the presets' polygons anywhere in bounds, any lengths, N, start, goal, algorithm,
//! configuration, t and seed), the query the lesson writes reads back without issues and to the
//! same query.

use crate::common;

use proptest::prelude::*;
use rbot_lessons::lessons::configuration_space::{ALGORITHMS, MAX_OBSTACLES, RESOLUTIONS};

/// A number with at most three decimals (as the lesson writes them; a value must fit in a URL).
fn milli(lo: i32, hi: i32) -> impl Strategy<Value = f64> {
    (lo..=hi).prop_map(|k| f64::from(k) / 1000.0)
}

fn obstacle() -> impl Strategy<Value = String> {
    prop_oneof![
        (milli(-4900, 4900), milli(-4900, 4900), milli(50, 3000))
            .prop_map(|(x, y, r)| format!("c:{x},{y},{r}")),
        (
            milli(-3000, 3000),
            milli(-3000, 3000),
            milli(100, 1500),
            milli(100, 1500)
        )
            .prop_map(|(x, y, w, h)| {
                let (x1, y1) = (
                    ((x + w) * 1000.0).round() / 1000.0,
                    ((y + h) * 1000.0).round() / 1000.0,
                );
                format!("p:{x},{y},{x1},{y},{x1},{y1},{x},{y1}")
            }),
    ]
}

fn state_query() -> impl Strategy<Value = String> {
    (
        proptest::option::of(prop::collection::vec(obstacle(), 0..=MAX_OBSTACLES - 2)),
        (0.2f64..=2.0, 0.2f64..=2.0),
        prop::sample::select(RESOLUTIONS.to_vec()),
        prop::array::uniform2(-180.0f64..=180.0),
        prop::array::uniform2(-180.0f64..=180.0),
        0..ALGORITHMS.len(),
        prop::array::uniform2(-180.0f64..=180.0),
        0.0f64..=1.0,
        0u64..=1_000_000_000,
    )
        .prop_map(|(obs, l, n, s, g, alg, q, t, seed)| {
            let obs = match obs {
                None => String::new(),
                Some(v) if v.is_empty() => "obs=none&".to_owned(),
                Some(v) => format!("obs={}&", v.join(";")),
            };
            format!(
                "{obs}l={},{}&n={n}&start={},{}&goal={},{}&alg={}&q={},{}&t={t}&seed={seed}",
                l.0, l.1, s[0], s[1], g[0], g[1], ALGORITHMS[alg].0, q[0], q[1]
            )
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn written_queries_read_back_to_themselves(query in state_query()) {
        common::assert_round_trip::<rbot_lessons::lessons::configuration_space::ConfigurationSpace>(&query)?;
    }
}
