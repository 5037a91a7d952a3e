//! The dynamics workloads timed natively (criterion, `benches/dynamics.rs`) and in wasm under node
//! (`crates/rbot_bench_wasm`): this one file is included by both with `#[path]`, so both measure
//! exactly the same code on the same inputs. The peer, pinocchio, runs the same workloads in
//! `benches/pinocchio/dynamics.cpp`, which repeats the input formulas below.
//!
//! For the UR5 and the Panda, each read by [`rbot_core::urdf::parse`] from the file pinocchio's
//! parser reads (`assets/robots/{ur5,panda}.urdf`, with their `<inertial>` bodies), made a
//! [`Chain`] once:
//!
//! - `mass_matrix_<robot>`: [`Chain::mass_matrix`] (the composite-rigid-body algorithm),
//! - `rnea_<robot>`: [`Chain::inverse_dynamics`] (recursive Newton–Euler) with gravity
//!   `(0, 0, −9.81)` and no tip wrench,
//! - `aba_<robot>`: [`Chain::forward_dynamics_aba`] (the articulated-body algorithm), the same
//!   gravity,
//!
//! each cycling through [`INPUTS`] states: joint `j` of state `k` at
//! `θ = 1.2 sin(1.3k + 0.9j + 0.4)`, `θ̇ = 0.8 sin(0.7k + 1.1j + 0.2)`,
//! `θ̈ = 1.5 cos(0.3k + 0.5j + 0.1)`, `τ = 2 cos(0.9k + 0.4j + 0.3)` (dynamics need no joint
//! limits, so the same formulas serve both arms).

use std::hint::black_box;

use nalgebra::{DVector, Vector3, Vector6};
use rbot_core::dynamics::Chain;

/// Number of distinct states cycled through per robot.
pub const INPUTS: usize = 16;

/// Gravity in the base frame (m/s²), pinocchio's default.
pub const GRAVITY: [f64; 3] = [0.0, 0.0, -9.81];

/// One robot's chain and states.
pub struct DynamicsRobot {
    /// The chain read from the robot's URDF file.
    pub chain: Chain,
    /// Joint positions, one vector per state.
    pub q: Vec<DVector<f64>>,
    /// Joint velocities.
    pub v: Vec<DVector<f64>>,
    /// Joint accelerations (the RNEA input).
    pub a: Vec<DVector<f64>>,
    /// Joint torques (the ABA input).
    pub tau: Vec<DVector<f64>>,
}

fn states(n: usize, f: impl Fn(f64, f64) -> f64) -> Vec<DVector<f64>> {
    (0..INPUTS)
        .map(|k| DVector::from_iterator(n, (0..n).map(|j| f(k as f64, j as f64))))
        .collect()
}

impl DynamicsRobot {
    /// The chain of the URDF text `urdf` and its [`INPUTS`] states.
    ///
    /// # Panics
    /// If the bundled file does not parse or has no bodies (a broken asset, not a timing).
    pub fn new(urdf: &str) -> Self {
        let robot = rbot_core::urdf::parse(urdf).expect("the bundled URDF parses");
        let chain = robot.dynamics().expect("the bundled URDF has every body");
        let n = chain.dof();
        Self {
            chain,
            q: states(n, |k, j| 1.2 * (1.3 * k + 0.9 * j + 0.4).sin()),
            v: states(n, |k, j| 0.8 * (0.7 * k + 1.1 * j + 0.2).sin()),
            a: states(n, |k, j| 1.5 * (0.3 * k + 0.5 * j + 0.1).cos()),
            tau: states(n, |k, j| 2.0 * (0.9 * k + 0.4 * j + 0.3).cos()),
        }
    }

    /// The mass matrix at state `i % INPUTS`: its `(0, n − 1)` entry (NaN on error).
    pub fn mass_matrix(&self, i: usize) -> f64 {
        let n = self.chain.dof();
        self.chain
            .mass_matrix(black_box(&self.q[i % INPUTS]))
            .map_or(f64::NAN, |m| m[(0, n - 1)])
    }

    /// RNEA at state `i % INPUTS`: `τ₀` (NaN on error).
    pub fn rnea(&self, i: usize) -> f64 {
        let k = i % INPUTS;
        self.chain
            .inverse_dynamics(
                black_box(&self.q[k]),
                black_box(&self.v[k]),
                black_box(&self.a[k]),
                &Vector3::from(GRAVITY),
                &Vector6::zeros(),
            )
            .map_or(f64::NAN, |t| t[0])
    }

    /// ABA at state `i % INPUTS`: `θ̈₀` (NaN on error).
    pub fn aba(&self, i: usize) -> f64 {
        let k = i % INPUTS;
        self.chain
            .forward_dynamics_aba(
                black_box(&self.q[k]),
                black_box(&self.v[k]),
                black_box(&self.tau[k]),
                &Vector3::from(GRAVITY),
                &Vector6::zeros(),
            )
            .map_or(f64::NAN, |d| d[0])
    }

    /// The checksums pinocchio's program prints for the same robot: the sums, over the states, of
    /// every entry of `M`, of `τ` from RNEA and of `θ̈` from ABA.
    #[allow(
        dead_code,
        reason = "only the native bench writes the checksums; rbot_bench_wasm includes this file too"
    )]
    pub fn checksums(&self) -> [f64; 3] {
        let g = Vector3::from(GRAVITY);
        let f = Vector6::zeros();
        let mut sums = [0.0; 3];
        for k in 0..INPUTS {
            sums[0] += self
                .chain
                .mass_matrix(&self.q[k])
                .map_or(f64::NAN, |m| m.sum());
            sums[1] += self
                .chain
                .inverse_dynamics(&self.q[k], &self.v[k], &self.a[k], &g, &f)
                .map_or(f64::NAN, |t| t.sum());
            sums[2] += self
                .chain
                .forward_dynamics_aba(&self.q[k], &self.v[k], &self.tau[k], &g, &f)
                .map_or(f64::NAN, |d| d.sum());
        }
        sums
    }
}

/// The inputs of every workload.
pub struct DynamicsInputs {
    /// The UR5 (`assets/robots/ur5.urdf`).
    pub ur5: DynamicsRobot,
    /// The Panda (`assets/robots/panda.urdf`).
    pub panda: DynamicsRobot,
}

impl DynamicsInputs {
    /// Reads both URDF files (compiled in, so that wasm needs no file system).
    pub fn new() -> Self {
        Self {
            ur5: DynamicsRobot::new(include_str!("../../../../assets/robots/ur5.urdf")),
            panda: DynamicsRobot::new(include_str!("../../../../assets/robots/panda.urdf")),
        }
    }
}

impl Default for DynamicsInputs {
    fn default() -> Self {
        Self::new()
    }
}

/// One named workload: `run(inputs, i)` is one call on state `i % INPUTS`.
pub struct DynamicsWorkload {
    /// The criterion id (group `dynamics`), also the wasm workload's and pinocchio's name.
    pub name: &'static str,
    /// One call.
    pub run: fn(&DynamicsInputs, usize) -> f64,
}

/// Every dynamics workload, in table order.
pub const DYNAMICS_WORKLOADS: &[DynamicsWorkload] = &[
    DynamicsWorkload {
        name: "mass_matrix_ur5",
        run: |d, i| d.ur5.mass_matrix(i),
    },
    DynamicsWorkload {
        name: "rnea_ur5",
        run: |d, i| d.ur5.rnea(i),
    },
    DynamicsWorkload {
        name: "aba_ur5",
        run: |d, i| d.ur5.aba(i),
    },
    DynamicsWorkload {
        name: "mass_matrix_panda",
        run: |d, i| d.panda.mass_matrix(i),
    },
    DynamicsWorkload {
        name: "rnea_panda",
        run: |d, i| d.panda.rnea(i),
    },
    DynamicsWorkload {
        name: "aba_panda",
        run: |d, i| d.panda.aba(i),
    },
];

/// Runs workload `index` for `iterations` calls (the wasm side's loop).
#[allow(
    dead_code,
    reason = "criterion iterates by itself; only rbot_bench_wasm calls this"
)]
pub fn run_many(inputs: &DynamicsInputs, index: usize, iterations: usize) {
    let run = DYNAMICS_WORKLOADS[index].run;
    let mut acc = 0.0;
    for i in 0..iterations {
        acc += run(inputs, i);
    }
    black_box(acc);
}
