//! Rigid-body kernels of rbot_core (exp3, log3, exp6, log6, adjoint), each against the textbook
//! formula written inline with nalgebra (the `_inline` baselines). The workloads live in
//! `shared/rigid_workloads.rs`, which `crates/rbot_bench_wasm` compiles to wasm for node.
//! Run: `cargo bench -p rbot_core --bench rigid`, or `cargo xtask bench` for the native/wasm table
//! (results in BENCHMARKS.md).

#![allow(
    missing_docs,
    reason = "criterion's macros generate undocumented items"
)]

#[cfg(not(target_arch = "wasm32"))]
#[path = "shared/rigid_workloads.rs"]
mod workloads;

#[cfg(not(target_arch = "wasm32"))]
mod native {
    use std::time::Duration;

    use criterion::{Criterion, criterion_group};

    use super::workloads::{INPUTS, Inputs, WORKLOADS};

    fn rigid(c: &mut Criterion) {
        let inputs = Inputs::new();
        let mut group = c.benchmark_group("rigid");
        group
            .warm_up_time(Duration::from_millis(500))
            .measurement_time(Duration::from_secs(2))
            .sample_size(50);
        for w in &WORKLOADS {
            group.bench_function(w.name, |b| {
                let mut i = 0;
                b.iter(|| {
                    i = (i + 1) % INPUTS;
                    (w.run)(&inputs, i);
                });
            });
        }
        group.finish();
    }

    criterion_group!(benches, rigid);
}

#[cfg(not(target_arch = "wasm32"))]
criterion::criterion_main!(native::benches);

/// criterion is native-only; on wasm32 (clippy `--all-targets`) the bench is empty.
#[cfg(target_arch = "wasm32")]
fn main() {}
