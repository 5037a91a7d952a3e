//! The rigid-body workloads timed natively (criterion, `benches/rigid.rs`) and in wasm under node
//! (`crates/rbot_bench_wasm`): this one file is included by both with `#[path]`, so both measure
//! exactly the same code on the same inputs.
//!
//! Each workload evaluates one call on input `i % INPUTS` and passes the whole result through
//! `black_box`. Every rbot_core call has a baseline: the textbook formula written inline with plain
//! nalgebra operations (no series, no branches beyond the book's), so the cost of the accuracy work
//! in rbot_core can be read off as a ratio.

use std::hint::black_box;

use nalgebra::{Matrix3, Matrix4, Matrix6, Vector3, Vector6};
use rbot_core::{se3, so3};

/// Number of distinct inputs cycled through.
pub const INPUTS: usize = 16;

/// Deterministic inputs: angles spread over (0, π), axes and translations from smooth formulas.
pub struct Inputs {
    omegas: [Vector3<f64>; INPUTS],
    rotations: [Matrix3<f64>; INPUTS],
    twists: [Vector6<f64>; INPUTS],
    transforms: [Matrix4<f64>; INPUTS],
}

impl Inputs {
    /// The fixed inputs.
    pub fn new() -> Self {
        let omegas: [Vector3<f64>; INPUTS] = std::array::from_fn(|k| {
            let k = k as f64;
            let axis = Vector3::new(
                (1.3 * k).sin(),
                (0.7 * k + 1.0).cos(),
                (2.1 * k + 0.5).sin() + 0.1,
            );
            axis.normalize() * (0.1 + 2.9 * k / INPUTS as f64)
        });
        let twists = std::array::from_fn(|k| {
            let v = Vector3::new(0.5 * k as f64 - 2.0, 1.0, (k as f64).cos());
            se3::stack(&omegas[k], &v)
        });
        Self {
            omegas,
            rotations: std::array::from_fn(|k| so3::exp(&omegas[k])),
            transforms: std::array::from_fn(|k| se3::exp(&twists[k])),
            twists,
        }
    }
}

impl Default for Inputs {
    fn default() -> Self {
        Self::new()
    }
}

/// One timed function: a name (also criterion's benchmark id) and one call on input `i % INPUTS`.
pub struct Workload {
    /// `exp3`, `exp3_inline`, …
    pub name: &'static str,
    /// One call.
    pub run: fn(&Inputs, usize),
}

fn hat(w: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -w.z, w.y, w.z, 0.0, -w.x, -w.y, w.x, 0.0)
}

/// Rodrigues inline: `I + sin θ [ω̂] + (1 − cos θ)[ω̂]²` with `ω̂ = ωθ/θ`, identity below 1e-12.
fn exp3_inline(w: &Vector3<f64>) -> Matrix3<f64> {
    let theta = w.norm();
    if theta < 1e-12 {
        return Matrix3::identity();
    }
    let k = hat(&(w / theta));
    Matrix3::identity() + k * theta.sin() + k * k * (1.0 - theta.cos())
}

/// The textbook log inline: `θ = acos((tr R − 1)/2)`, `ωθ = θ/(2 sin θ) (R − Rᵀ)^∨`.
fn log3_inline(r: &Matrix3<f64>) -> Vector3<f64> {
    let theta = ((r.trace() - 1.0) / 2.0).clamp(-1.0, 1.0).acos();
    if theta < 1e-12 {
        return Vector3::zeros();
    }
    let f = theta / (2.0 * theta.sin());
    Vector3::new(
        r[(2, 1)] - r[(1, 2)],
        r[(0, 2)] - r[(2, 0)],
        r[(1, 0)] - r[(0, 1)],
    ) * f
}

/// The book's MatrixExp6 inline: `p = (Iθ + (1 − cos θ)[ω̂] + (θ − sin θ)[ω̂]²) v/θ`.
fn exp6_inline(s: &Vector6<f64>) -> Matrix4<f64> {
    let w = Vector3::new(s[0], s[1], s[2]);
    let v = Vector3::new(s[3], s[4], s[5]);
    let theta = w.norm();
    let mut t = Matrix4::identity();
    if theta < 1e-12 {
        t.fixed_view_mut::<3, 1>(0, 3).copy_from(&v);
        return t;
    }
    let k = hat(&(w / theta));
    let k2 = k * k;
    let (st, ct) = theta.sin_cos();
    let r = Matrix3::identity() + k * st + k2 * (1.0 - ct);
    let g = Matrix3::identity() * theta + k * (1.0 - ct) + k2 * (theta - st);
    t.fixed_view_mut::<3, 3>(0, 0).copy_from(&r);
    t.fixed_view_mut::<3, 1>(0, 3).copy_from(&(g * v / theta));
    t
}

/// The book's MatrixLog6 inline: `vθ = (I − [ωθ]/2 + (1/θ − cot(θ/2)/2)[ω̂]² θ) p`.
fn log6_inline(t: &Matrix4<f64>) -> Vector6<f64> {
    let r: Matrix3<f64> = t.fixed_view::<3, 3>(0, 0).into_owned();
    let p: Vector3<f64> = t.fixed_view::<3, 1>(0, 3).into_owned();
    let w = log3_inline(&r);
    let theta = w.norm();
    if theta < 1e-12 {
        return Vector6::new(0.0, 0.0, 0.0, p.x, p.y, p.z);
    }
    let k = hat(&(w / theta));
    let g_inv =
        Matrix3::identity() - k * (theta / 2.0) + k * k * (1.0 - theta / 2.0 / (theta / 2.0).tan());
    let v = g_inv * p;
    Vector6::new(w.x, w.y, w.z, v.x, v.y, v.z)
}

/// `[[R, 0], [[p]R, R]]` inline.
fn adjoint_inline(t: &Matrix4<f64>) -> Matrix6<f64> {
    let r: Matrix3<f64> = t.fixed_view::<3, 3>(0, 0).into_owned();
    let p = Vector3::new(t[(0, 3)], t[(1, 3)], t[(2, 3)]);
    let mut ad = Matrix6::zeros();
    ad.fixed_view_mut::<3, 3>(0, 0).copy_from(&r);
    ad.fixed_view_mut::<3, 3>(3, 3).copy_from(&r);
    ad.fixed_view_mut::<3, 3>(3, 0).copy_from(&(hat(&p) * r));
    ad
}

/// Every workload, each rbot_core call followed by its inline baseline.
pub const WORKLOADS: [Workload; 10] = [
    Workload {
        name: "exp3",
        run: |x, i| {
            black_box(so3::exp(black_box(&x.omegas[i % INPUTS])));
        },
    },
    Workload {
        name: "exp3_inline",
        run: |x, i| {
            black_box(exp3_inline(black_box(&x.omegas[i % INPUTS])));
        },
    },
    Workload {
        name: "log3",
        run: |x, i| {
            black_box(so3::log(black_box(&x.rotations[i % INPUTS])));
        },
    },
    Workload {
        name: "log3_inline",
        run: |x, i| {
            black_box(log3_inline(black_box(&x.rotations[i % INPUTS])));
        },
    },
    Workload {
        name: "exp6",
        run: |x, i| {
            black_box(se3::exp(black_box(&x.twists[i % INPUTS])));
        },
    },
    Workload {
        name: "exp6_inline",
        run: |x, i| {
            black_box(exp6_inline(black_box(&x.twists[i % INPUTS])));
        },
    },
    Workload {
        name: "log6",
        run: |x, i| {
            black_box(se3::log(black_box(&x.transforms[i % INPUTS])));
        },
    },
    Workload {
        name: "log6_inline",
        run: |x, i| {
            black_box(log6_inline(black_box(&x.transforms[i % INPUTS])));
        },
    },
    Workload {
        name: "adjoint",
        run: |x, i| {
            black_box(se3::adjoint(black_box(&x.transforms[i % INPUTS])));
        },
    },
    Workload {
        name: "adjoint_inline",
        run: |x, i| {
            black_box(adjoint_inline(black_box(&x.transforms[i % INPUTS])));
        },
    },
];

/// Runs workload `index` for `iterations` calls (cycling through the inputs).
#[allow(
    dead_code,
    reason = "criterion iterates by itself; only rbot_bench_wasm calls this"
)]
pub fn run_many(inputs: &Inputs, index: usize, iterations: usize) {
    let run = WORKLOADS[index].run;
    for i in 0..iterations {
        run(inputs, black_box(i));
    }
}
