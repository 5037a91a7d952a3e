//! # rbot_bench_wasm — rbot_core's benchmarks in wasm
//!
//! The workloads of `crates/rbot_core/benches/shared/rigid_workloads.rs` and
//! `planning_workloads.rs` (the same files the criterion benches `rigid` and `planning` include),
//! exported to JavaScript so that `bench.cjs` can time them under node: the rigid-body workloads
//! first, then the planning ones. Built and run by `cargo xtask bench`; see BENCHMARKS.md.

#[path = "../../rbot_core/benches/shared/rigid_workloads.rs"]
mod workloads;

#[path = "../../rbot_core/benches/shared/planning_workloads.rs"]
mod planning_workloads;

use std::sync::OnceLock;

use wasm_bindgen::prelude::wasm_bindgen;

/// The planning grid, built on first use so that building it is not timed.
fn planning_inputs() -> &'static planning_workloads::PlanningInputs {
    static INPUTS: OnceLock<planning_workloads::PlanningInputs> = OnceLock::new();
    INPUTS.get_or_init(planning_workloads::PlanningInputs::new)
}

/// Number of workloads.
#[wasm_bindgen]
pub fn workload_count() -> usize {
    workloads::WORKLOADS.len() + planning_workloads::PLANNING_WORKLOADS.len()
}

/// Name of workload `index` (the criterion benchmark id); empty when out of range.
#[wasm_bindgen]
pub fn workload_name(index: usize) -> String {
    let rigid = workloads::WORKLOADS.len();
    if index < rigid {
        workloads::WORKLOADS[index].name.to_owned()
    } else {
        planning_workloads::PLANNING_WORKLOADS
            .get(index - rigid)
            .map_or_else(String::new, |w| w.name.to_owned())
    }
}

/// Builds the inputs of workload `index` ahead of timing (the planning grid); cheap otherwise.
#[wasm_bindgen]
pub fn prepare_workload(index: usize) {
    if index >= workloads::WORKLOADS.len() {
        planning_inputs();
    }
}

/// Runs workload `index` for `iterations` calls; does nothing for an out-of-range index.
#[wasm_bindgen]
pub fn run_workload(index: usize, iterations: usize) {
    let rigid = workloads::WORKLOADS.len();
    if index < rigid {
        let inputs = workloads::Inputs::new();
        workloads::run_many(&inputs, index, iterations);
    } else if let Some(w) = planning_workloads::PLANNING_WORKLOADS.get(index - rigid) {
        let inputs = planning_inputs();
        for _ in 0..iterations {
            (w.run)(inputs);
        }
    }
}
