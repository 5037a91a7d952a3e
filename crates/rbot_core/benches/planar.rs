//! Planar forward kinematics + Jacobian + SVD-based manipulability per evaluation, and the
//! 361-sample sweep the `manipulability_planar` lesson computes every frame.
//! Run: `cargo bench -p rbot_core --bench planar` (results in BENCHMARKS.md).

#![allow(
    missing_docs,
    reason = "criterion's macros generate undocumented items"
)]

#[cfg(not(target_arch = "wasm32"))]
mod native {
    use std::hint::black_box;

    use criterion::{Criterion, criterion_group};
    use rbot_core::kinematics::{planar_fk, planar_jacobian};
    use rbot_core::manipulability::{analyze, planar_sweep};

    fn evaluation(lengths: &[f64], q: &[f64]) -> f64 {
        let (x, y, phi) = planar_fk(lengths, q);
        let j = planar_jacobian(lengths, q);
        let m = analyze(&j).map_or(f64::NAN, |m| m.yoshikawa);
        x + y + phi + m
    }

    fn planar(c: &mut Criterion) {
        let (l2, q2) = ([1.0, 0.8], [0.3, 1.1]);
        let (l3, q3) = ([1.0, 0.8, 0.5], [0.3, 1.1, -0.7]);
        c.bench_function("planar 2R: FK + Jacobian + SVD", |b| {
            b.iter(|| evaluation(black_box(&l2), black_box(&q2)));
        });
        c.bench_function("planar 3R: FK + Jacobian + SVD", |b| {
            b.iter(|| evaluation(black_box(&l3), black_box(&q3)));
        });
        c.bench_function("planar 3R: 361-sample sweep of w(θ2)", |b| {
            b.iter(|| planar_sweep(black_box(&l3), black_box(&q3), 1, 361));
        });
    }

    criterion_group!(benches, planar);
}

#[cfg(not(target_arch = "wasm32"))]
criterion::criterion_main!(native::benches);

/// criterion is native-only; on wasm32 (clippy `--all-targets`) the bench is empty.
#[cfg(target_arch = "wasm32")]
fn main() {}
