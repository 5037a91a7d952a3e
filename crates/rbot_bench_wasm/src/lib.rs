//! # rbot_bench_wasm — rbot_core's benchmarks in wasm
//!
//! The workloads of `crates/rbot_core/benches/shared/rigid_workloads.rs`,
//! `planning_workloads.rs`, `kinematics_workloads.rs` and `dynamics_workloads.rs` (the same files
//! the criterion benches `rigid`, `planning`, `kinematics` and `dynamics` include), exported to
//! JavaScript so that `bench.cjs` can time them under node, in that order. Built and run by `cargo xtask bench`; see BENCHMARKS.md.

#[path = "../../rbot_core/benches/shared/rigid_workloads.rs"]
mod workloads;

#[path = "../../rbot_core/benches/shared/planning_workloads.rs"]
mod planning_workloads;

#[path = "../../rbot_core/benches/shared/kinematics_workloads.rs"]
mod kinematics_workloads;

#[path = "../../rbot_core/benches/shared/dynamics_workloads.rs"]
mod dynamics_workloads;

use std::sync::OnceLock;

use wasm_bindgen::prelude::wasm_bindgen;

/// The planning grid, built on first use so that building it is not timed.
fn planning_inputs() -> &'static planning_workloads::PlanningInputs {
    static INPUTS: OnceLock<planning_workloads::PlanningInputs> = OnceLock::new();
    INPUTS.get_or_init(planning_workloads::PlanningInputs::new)
}

/// The kinematics robots, configurations and IK targets, built on first use.
fn kinematics_inputs() -> &'static kinematics_workloads::KinematicsInputs {
    static INPUTS: OnceLock<kinematics_workloads::KinematicsInputs> = OnceLock::new();
    INPUTS.get_or_init(kinematics_workloads::KinematicsInputs::new)
}

/// The dynamics chains (read from the bundled URDF files), states and lesson physics, built on
/// first use. Thread-local, not a `static`: the homework-18 mission keeps its arm's run in a
/// `OnceCell`, so it is not `Sync` (and wasm here has one thread).
fn dynamics_inputs() -> &'static dynamics_workloads::DynamicsInputs {
    thread_local! {
        static INPUTS: &'static dynamics_workloads::DynamicsInputs =
            Box::leak(Box::new(dynamics_workloads::DynamicsInputs::new()));
    }
    INPUTS.with(|inputs| *inputs)
}

/// Which list workload `index` is in, and its index there.
enum Workload {
    Rigid(usize),
    Planning(usize),
    Kinematics(usize),
    Dynamics(usize),
    None,
}

fn workload(index: usize) -> Workload {
    let rigid = workloads::WORKLOADS.len();
    let planning = rigid + planning_workloads::PLANNING_WORKLOADS.len();
    let kinematics = planning + kinematics_workloads::KINEMATICS_WORKLOADS.len();
    let dynamics = kinematics + dynamics_workloads::DYNAMICS_WORKLOADS.len();
    if index < rigid {
        Workload::Rigid(index)
    } else if index < planning {
        Workload::Planning(index - rigid)
    } else if index < kinematics {
        Workload::Kinematics(index - planning)
    } else if index < dynamics {
        Workload::Dynamics(index - kinematics)
    } else {
        Workload::None
    }
}

/// Number of workloads.
#[wasm_bindgen]
pub fn workload_count() -> usize {
    workloads::WORKLOADS.len()
        + planning_workloads::PLANNING_WORKLOADS.len()
        + kinematics_workloads::KINEMATICS_WORKLOADS.len()
        + dynamics_workloads::DYNAMICS_WORKLOADS.len()
}

/// Name of workload `index` (the criterion benchmark id); empty when out of range.
#[wasm_bindgen]
pub fn workload_name(index: usize) -> String {
    match workload(index) {
        Workload::Rigid(i) => workloads::WORKLOADS[i].name.to_owned(),
        Workload::Planning(i) => planning_workloads::PLANNING_WORKLOADS[i].name.to_owned(),
        Workload::Kinematics(i) => kinematics_workloads::KINEMATICS_WORKLOADS[i]
            .name
            .to_owned(),
        Workload::Dynamics(i) => dynamics_workloads::DYNAMICS_WORKLOADS[i].name.to_owned(),
        Workload::None => String::new(),
    }
}

/// Builds the inputs of workload `index` ahead of timing (the planning grid, the kinematics
/// robots); cheap otherwise.
#[wasm_bindgen]
pub fn prepare_workload(index: usize) {
    match workload(index) {
        Workload::Planning(_) => {
            planning_inputs();
        }
        Workload::Kinematics(_) => {
            kinematics_inputs();
        }
        Workload::Dynamics(_) => {
            dynamics_inputs();
        }
        Workload::Rigid(_) | Workload::None => {}
    }
}

/// Runs workload `index` for `iterations` calls; does nothing for an out-of-range index.
#[wasm_bindgen]
pub fn run_workload(index: usize, iterations: usize) {
    match workload(index) {
        Workload::Rigid(i) => {
            let inputs = workloads::Inputs::new();
            workloads::run_many(&inputs, i, iterations);
        }
        Workload::Planning(i) => {
            let run = planning_workloads::PLANNING_WORKLOADS[i].run;
            let inputs = planning_inputs();
            for _ in 0..iterations {
                run(inputs);
            }
        }
        Workload::Kinematics(i) => {
            kinematics_workloads::run_many(kinematics_inputs(), i, iterations);
        }
        Workload::Dynamics(i) => {
            dynamics_workloads::run_many(dynamics_inputs(), i, iterations);
        }
        Workload::None => {}
    }
}
