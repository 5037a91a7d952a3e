//! Property test of the URL contract for `graph_search`: for any state a link can describe (a grid
//! given cell by cell or by its generator, start and goal, policy, heuristic, connectivity, step,
//! speed, view, seed), the query the lesson writes reads back without issues and to the same query.

use crate::common;

use std::fmt::Write as _;

use proptest::prelude::*;
use rbot_core::planning::grid::Grid;
use rbot_lessons::lessons::graph_search::{GraphSearch, encode_grid};

fn grid_param() -> impl Strategy<Value = String> {
    prop_oneof![
        (0u64..1000, 3usize..=24, 3usize..=24).prop_map(|(s, r, c)| format!("maze={s},{r},{c}")),
        (0u64..1000, 3usize..=24, 3usize..=24, 0u32..=40)
            .prop_map(|(s, r, c, p)| format!("random={s},{r},{c},{}", f64::from(p) / 100.0)),
        (0u64..1000, 1usize..=16, 1usize..=16, 0u32..=40).prop_map(|(s, r, c, p)| {
            let mut g = Grid::random(r, c, f64::from(p) / 100.0, s);
            g.set((0, 0), Some(3));
            format!("grid={}", encode_grid(&g))
        }),
    ]
}

fn state_query() -> impl Strategy<Value = String> {
    (
        grid_param(),
        prop::sample::select(vec![
            "bfs", "dfs", "dijkstra", "astar", "wastar", "greedy", "bibfs",
        ]),
        prop::sample::select(vec![
            "manhattan",
            "euclidean",
            "octile",
            "chebyshev",
            "zero",
        ]),
        prop::sample::select(vec!["4", "8nc", "8one", "8all"]),
        proptest::option::of(prop::sample::select(vec![
            "bfs", "dijkstra", "astar", "bibfs",
        ])),
        0usize..400,
        1u32..=20_000,
        proptest::option::of((-50.0f64..50.0, -50.0f64..50.0, 0.5f64..100.0)),
        0u64..=1_000_000_000,
    )
        .prop_map(|(grid, alg, h, conn, cmp, step, speed, view, seed)| {
            let mut s =
                format!("{grid}&alg={alg}&h={h}&conn={conn}&step={step}&speed={speed}&seed={seed}");
            if let Some(c) = cmp {
                write!(s, "&cmp={c}").expect("writing to a String");
            }
            if let Some((x, y, e)) = view {
                write!(s, "&view={x},{y},{e}").expect("writing to a String");
            }
            s
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn written_queries_read_back_to_themselves(query in state_query()) {
        common::assert_round_trip::<GraphSearch>(&query)?;
    }
}
