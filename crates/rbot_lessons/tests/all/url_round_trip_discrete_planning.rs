//! Property test of the URL contract for `discrete_planning`: for any state a link can describe (a
//! preset or a graph given node by node and edge by edge, x_I, X_G, policy, step, seed), the query
//! the lesson writes reads back without issues and to the same query.

use crate::common;

use proptest::prelude::*;

fn graph_param() -> impl Strategy<Value = String> {
    prop_oneof![
        prop::sample::select(vec!["preset=notes", "preset=trap", "preset=unreachable"])
            .prop_map(str::to_owned),
        (1usize..=12)
            .prop_flat_map(|n| {
                (
                    prop::collection::vec((0u32..=200, 0u32..=200), n),
                    prop::collection::vec((0..n, 0..n, 0u32..=999), 0..=40),
                )
            })
            .prop_map(|(pos, edges)| {
                let nodes: Vec<String> = pos
                    .iter()
                    .enumerate()
                    .map(|(i, (x, y))| {
                        format!("N{i}:{},{}", f64::from(*x) / 10.0, f64::from(*y) / 10.0)
                    })
                    .collect();
                let edges: Vec<String> = edges
                    .iter()
                    .map(|(a, b, c)| format!("{a}>{b}:{}", f64::from(*c) / 10.0))
                    .collect();
                format!("nodes={}&edges={}", nodes.join(";"), edges.join(";"))
            }),
    ]
}

fn state_query() -> impl Strategy<Value = String> {
    (
        graph_param(),
        prop::sample::select(vec![
            "bfs", "dfs", "dijkstra", "astar", "wastar", "greedy", "bibfs",
        ]),
        0usize..40,
        0u64..=1_000_000_000,
    )
        .prop_map(|(graph, alg, step, seed)| format!("{graph}&alg={alg}&step={step}&seed={seed}"))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn written_queries_read_back_to_themselves(query in state_query()) {
        common::assert_round_trip::<rbot_lessons::lessons::discrete_planning::DiscretePlanning>(&query)?;
    }
}
