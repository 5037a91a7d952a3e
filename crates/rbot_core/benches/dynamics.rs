//! Dynamics of the UR5 and the Panda: rbot_core's mass matrix (CRBA), inverse dynamics (RNEA) and
//! forward dynamics (ABA), on the chains read from `assets/robots/{ur5,panda}.urdf`. The workloads
//! live in `shared/dynamics_workloads.rs`, which `crates/rbot_bench_wasm` compiles to wasm for
//! node; the peer is pinocchio (`pinocchio/dynamics.cpp`, built and run by `cargo xtask bench`).
//!
//! Before timing, the bench writes its checksums (the sums of `M`, `τ` and `θ̈` over the inputs,
//! the numbers pinocchio's program prints for the same inputs) to
//! `target/criterion/dynamics/checksums.txt`, so that `cargo xtask bench` can refuse to compare
//! two programs that do not compute the same thing.
//!
//! Run: `cargo bench -p rbot_core --bench dynamics`, or `cargo xtask bench` for the table (results
//! in BENCHMARKS.md).

#![allow(
    missing_docs,
    reason = "criterion's macros generate undocumented items"
)]

#[cfg(not(target_arch = "wasm32"))]
#[path = "shared/dynamics_workloads.rs"]
mod workloads;

#[cfg(not(target_arch = "wasm32"))]
mod native {
    use std::fmt::Write as _;
    use std::path::PathBuf;
    use std::time::Duration;

    use criterion::{Criterion, criterion_group};

    use super::workloads::{DYNAMICS_WORKLOADS, DynamicsInputs, INPUTS};

    fn dynamics(c: &mut Criterion) {
        let inputs = DynamicsInputs::new();
        let mut text = String::new();
        for (name, robot) in [("ur5", &inputs.ur5), ("panda", &inputs.panda)] {
            let [m, tau, dd] = robot.checksums();
            let _ = writeln!(text, "check mass_matrix_{name} {m:.12e}");
            let _ = writeln!(text, "check rnea_{name} {tau:.12e}");
            let _ = writeln!(text, "check aba_{name} {dd:.12e}");
        }
        eprint!("{text}");
        let path = std::env::var_os("CARGO_TARGET_DIR")
            .map_or_else(
                || PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../target"),
                PathBuf::from,
            )
            .join("criterion/dynamics/checksums.txt");
        if let Err(e) = path
            .parent()
            .map_or(Ok(()), std::fs::create_dir_all)
            .and_then(|()| std::fs::write(&path, &text))
        {
            eprintln!("dynamics: cannot write {}: {e}", path.display());
        }

        let mut group = c.benchmark_group("dynamics");
        group
            .warm_up_time(Duration::from_millis(500))
            .measurement_time(Duration::from_secs(2))
            .sample_size(50);
        for w in DYNAMICS_WORKLOADS {
            group.bench_function(w.name, |b| {
                let mut i = 0;
                b.iter(|| {
                    i = (i + 1) % INPUTS;
                    (w.run)(&inputs, i)
                });
            });
        }
        group.finish();
    }

    criterion_group!(benches, dynamics);
}

#[cfg(not(target_arch = "wasm32"))]
criterion::criterion_main!(native::benches);

/// criterion is native-only; on wasm32 (clippy `--all-targets`) the bench is empty.
#[cfg(target_arch = "wasm32")]
fn main() {}
