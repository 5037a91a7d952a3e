//! Property test of the URL contract for `mobility`: for any state a link can describe (a preset, or
//! a mechanism given by its space, body count and joint list — loose bodies included — with
//! declared idle freedoms and redundant constraints within their bounds, and a seed), the query the
//! lesson writes reads back without issues and to the same query.

use crate::common;

use proptest::prelude::*;
use rbot_core::mobility::{JointKind, Mechanism, MotionSpace, analyze};
use rbot_lessons::lessons::mobility::{
    MAX_BODIES, MAX_DECLARED, MAX_JOINTS, Preset, encode_mechanism,
};

/// `(Σf, d·c)` if the mechanism can be analysed, else the link's cap for both.
fn bounds(m: &Mechanism) -> (u32, u32) {
    let max = MAX_DECLARED;
    analyze(m).map_or((max, max), |r| {
        (r.sum_freedoms, u32::try_from(r.loops).unwrap_or(0) * r.d)
    })
}

fn mechanism_param() -> impl Strategy<Value = (String, (u32, u32))> {
    prop_oneof![
        prop::sample::select(Preset::ALL.to_vec()).prop_map(|p| {
            let mut m = p.mechanism();
            m.idle.clear();
            m.redundant.clear();
            (format!("preset={}", p.key()), bounds(&m))
        }),
        (
            1usize..=MAX_BODIES,
            prop::sample::select(MotionSpace::ALL.to_vec())
        )
            .prop_flat_map(|(n, space)| {
                let joints = if n >= 2 {
                    prop::collection::vec(
                        (prop::sample::select(JointKind::ALL.to_vec()), 0..n, 1..n),
                        0..=MAX_JOINTS,
                    )
                    .boxed()
                } else {
                    Just(Vec::new()).boxed()
                };
                (Just(n), Just(space), joints)
            })
            .prop_map(|(n, space, joints)| {
                let list = joints
                    .into_iter()
                    .map(|(k, a, step)| rbot_core::mobility::Joint::new(k, a, (a + step) % n))
                    .collect();
                let m = Mechanism::new("m", space, n, list);
                (format!("mech={}", encode_mechanism(&m)), bounds(&m))
            }),
    ]
}

fn state_query() -> impl Strategy<Value = String> {
    (
        mechanism_param(),
        0.0f64..=1.0,
        0.0f64..=1.0,
        0u64..=1_000_000_000,
    )
        .prop_map(|((mech, (max_idle, max_red)), fi, fr, seed)| {
            #[expect(
                clippy::cast_possible_truncation,
                clippy::cast_sign_loss,
                reason = "a fraction of a small bound"
            )]
            let (idle, red) = (
                (fi * f64::from(max_idle)).floor() as u32,
                (fr * f64::from(max_red)).floor() as u32,
            );
            format!("{mech}&idle={idle}&red={red}&seed={seed}")
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn written_queries_read_back_to_themselves(query in state_query()) {
        common::assert_round_trip::<rbot_lessons::lessons::mobility::Mobility>(&query)?;
    }
}
