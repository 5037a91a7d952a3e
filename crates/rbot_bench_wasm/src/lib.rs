//! # rbot_bench_wasm — rbot_core's rigid-body benchmarks in wasm
//!
//! The workloads of `crates/rbot_core/benches/shared/rigid_workloads.rs` (the same file the criterion
//! bench `rigid` includes), exported to JavaScript so that `bench.cjs` can time them under node.
//! Built and run by `cargo xtask bench`; see BENCHMARKS.md.

#[path = "../../rbot_core/benches/shared/rigid_workloads.rs"]
mod workloads;

use wasm_bindgen::prelude::wasm_bindgen;

/// Number of workloads.
#[wasm_bindgen]
pub fn workload_count() -> usize {
    workloads::WORKLOADS.len()
}

/// Name of workload `index` (the criterion benchmark id); empty when out of range.
#[wasm_bindgen]
pub fn workload_name(index: usize) -> String {
    workloads::WORKLOADS
        .get(index)
        .map_or_else(String::new, |w| w.name.to_owned())
}

/// Runs workload `index` for `iterations` calls; does nothing for an out-of-range index.
#[wasm_bindgen]
pub fn run_workload(index: usize, iterations: usize) {
    if index < workloads::WORKLOADS.len() {
        let inputs = workloads::Inputs::new();
        workloads::run_many(&inputs, index, iterations);
    }
}
