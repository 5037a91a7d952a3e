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
//!
//! And the chapter-5 lessons' physics, each `physics_<lesson>` call simulating [`PHYSICS_SPAN`]
//! (0.1 s) at 1 kHz ([`PHYSICS_STEP`]) with RK4 through the same rbot_core calls as the lesson,
//! from its first-visit settings, so that a call's time divided by 100 is the cost of 1 ms of
//! physics, which at 1 kHz is also the share of a frame it takes (16.7 steps per 16.7 ms frame):
//!
//! - `physics_double_pendulum`: one pendulum (1 kg, 1 m, from 100°, 160°) by `simulate::simulate`
//!   on its closed form (the lesson runs a second, its twin, when the twin is on);
//! - `physics_joint_control_2r` / `_3r`: the three laws (PD, PD + gravity, computed torque; K_p
//!   100, K_d 20, 60 N m limits) tracking the quintic move of the planar arm by `control::track`;
//! - `physics_mecanum_base`: the homework-18 base's mission (`Mission::advance`, its wheel
//!   dynamics and path controller) and the youBot arm's computed-torque run (`control::track`);
//! - `physics_panda_aba`: the 7-joint Panda falling under gravity, ABA in RK4 (no lesson simulates
//!   it; the largest arm rbot has, for scale).

use std::hint::black_box;

use nalgebra::{DVector, Vector3, Vector6};
use rbot_core::control::{self, Controller, Law};
use rbot_core::double_pendulum::DoublePendulum;
use rbot_core::dynamics::Chain;
use rbot_core::mecanum::homework18::{Mission, MissionConfig};
use rbot_core::robot::presets;
use rbot_core::simulate::{self, Integrator, State};
use rbot_core::trajectory::Scaling;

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

/// Simulated time per `physics_*` call (s).
pub const PHYSICS_SPAN: f64 = 0.1;
/// The physics step (s): 1 kHz.
pub const PHYSICS_STEP: f64 = 1e-3;

/// One closed loop of `joint_control`: the arm and its three controllers.
pub struct ControlledArm {
    /// The plant (and each controller's exact model).
    pub chain: Chain,
    /// PD, PD + gravity and computed torque.
    pub controllers: Vec<Controller>,
    /// The lesson's first move for this arm.
    pub path: control::Path,
    /// From rest at the path's start.
    pub sim: control::Simulation,
}

impl ControlledArm {
    /// The lesson's loop for `robot` moving from `start` to `end` (degrees) in 2 s, quintic,
    /// under gravity `g`, with `law`s on it.
    ///
    /// # Panics
    /// If a preset has no inertia or a controller is refused (a broken preset, not a timing).
    fn new(
        robot: &rbot_core::robot::Robot,
        laws: &[Law],
        start: &[f64],
        end: &[f64],
        g: Vector3<f64>,
    ) -> Self {
        let chain = robot.dynamics().expect("the preset has inertia");
        let n = chain.dof();
        let rad = |a: &[f64]| DVector::from_iterator(a.len(), a.iter().map(|d| d.to_radians()));
        let controllers = laws
            .iter()
            .map(|&law| {
                Controller::new(
                    law,
                    DVector::from_element(n, 100.0),
                    DVector::from_element(n, 20.0),
                    DVector::from_element(n, 60.0),
                    chain.clone(),
                )
                .expect("the lesson's gains are valid")
            })
            .collect();
        let start = rad(start);
        Self {
            sim: control::Simulation {
                initial: State {
                    t: 0.0,
                    q: start.clone(),
                    v: DVector::zeros(n),
                },
                t_end: PHYSICS_SPAN,
                integrator: Integrator::Rk4,
                h: PHYSICS_STEP,
                g,
            },
            path: control::Path {
                start,
                end: rad(end),
                duration: 2.0,
                scaling: Scaling::Quintic,
            },
            controllers,
            chain,
        }
    }

    /// Every controller's run over [`PHYSICS_SPAN`]: the sum of the last joint angles (NaN on
    /// error).
    fn run(&self) -> f64 {
        self.controllers
            .iter()
            .map(|c| {
                control::track(&self.chain, c, &self.path, black_box(&self.sim))
                    .ok()
                    .and_then(|t| t.run.states.last().map(|s| s.q[0]))
                    .unwrap_or(f64::NAN)
            })
            .sum()
    }
}

/// [`PHYSICS_SPAN`] of RK4 at [`PHYSICS_STEP`] from `initial`: the last `q₁` (NaN if the run
/// stopped with no state).
fn rk4_span(model: &mut impl simulate::Model, initial: State) -> f64 {
    let run = simulate::simulate(
        Integrator::Rk4,
        model,
        None,
        black_box(initial),
        PHYSICS_SPAN,
        PHYSICS_STEP,
    );
    run.states.last().map_or(f64::NAN, |s| s.q[0])
}

/// The chapter-5 lessons' physics (see the module documentation).
pub struct PhysicsInputs {
    /// `double_pendulum`'s first pendulum.
    pub pendulum: DoublePendulum,
    /// `joint_control` with the planar 2R.
    pub planar_2r: ControlledArm,
    /// `joint_control` with the planar 3R.
    pub planar_3r: ControlledArm,
    /// `mecanum_base`'s first mission, not yet started.
    pub mission: Mission,
    /// The youBot arm under computed torque to the mission's arm goal.
    pub youbot: ControlledArm,
}

impl PhysicsInputs {
    /// The lessons' first-visit settings.
    ///
    /// # Panics
    /// If a preset or the default mission is refused (a broken preset, not a timing).
    pub fn new() -> Self {
        let planar_g = Vector3::new(0.0, -9.81, 0.0);
        let laws = [Law::Pd, Law::PdGravity, Law::ComputedTorque];
        let config = MissionConfig::default();
        let arm_goal: Vec<f64> = config.arm_goal.iter().map(|a| a.to_degrees()).collect();
        Self {
            pendulum: DoublePendulum::new(1.0, 1.0, 1.0, 1.0, 9.81).expect("valid pendulum"),
            planar_2r: ControlledArm::new(
                &presets::planar_2r(),
                &laws,
                &[-90.0, 0.0],
                &[30.0, 60.0],
                planar_g,
            ),
            planar_3r: ControlledArm::new(
                &presets::planar_3r(),
                &laws,
                &[-90.0, 0.0, 0.0],
                &[20.0, 50.0, 40.0],
                planar_g,
            ),
            mission: Mission::new(&config).expect("the default mission is valid"),
            youbot: ControlledArm::new(
                &presets::youbot(),
                &[Law::ComputedTorque],
                &[0.0; 5],
                &arm_goal,
                Vector3::new(0.0, 0.0, -9.81),
            ),
        }
    }

    /// `double_pendulum`: [`PHYSICS_SPAN`] of RK4 on the closed form; the last `θ₁`.
    pub fn double_pendulum(&self) -> f64 {
        let p = &self.pendulum;
        let mut model = |_t: f64, q: &DVector<f64>, v: &DVector<f64>| {
            let th = nalgebra::Vector2::new(q[0], q[1]);
            let w = nalgebra::Vector2::new(v[0], v[1]);
            p.acceleration(&th, &w, &nalgebra::Vector2::zeros())
                .map(|a| DVector::from_column_slice(a.as_slice()))
                .map_err(|e| e.to_string())
        };
        let initial = State {
            t: 0.0,
            q: DVector::from_column_slice(&[100f64.to_radians(), 160f64.to_radians()]),
            v: DVector::zeros(2),
        };
        rk4_span(&mut model, initial)
    }

    /// `mecanum_base`: the base's mission and the arm's run, [`PHYSICS_SPAN`] each.
    pub fn mecanum_base(&self) -> f64 {
        let mut mission = black_box(&self.mission).clone();
        mission.advance(PHYSICS_SPAN);
        mission.pose().x + self.youbot.run()
    }
}

impl Default for PhysicsInputs {
    fn default() -> Self {
        Self::new()
    }
}

/// The inputs of every workload.
pub struct DynamicsInputs {
    /// The UR5 (`assets/robots/ur5.urdf`).
    pub ur5: DynamicsRobot,
    /// The Panda (`assets/robots/panda.urdf`).
    pub panda: DynamicsRobot,
    /// The lessons' physics.
    pub physics: PhysicsInputs,
}

impl DynamicsInputs {
    /// Reads both URDF files (compiled in, so that wasm needs no file system).
    pub fn new() -> Self {
        Self {
            ur5: DynamicsRobot::new(include_str!("../../../../assets/robots/ur5.urdf")),
            panda: DynamicsRobot::new(include_str!("../../../../assets/robots/panda.urdf")),
            physics: PhysicsInputs::new(),
        }
    }

    /// The Panda falling from rest at its first state under gravity, [`PHYSICS_SPAN`] of RK4
    /// with ABA; the last `θ₁`.
    pub fn panda_falling(&self) -> f64 {
        let chain = &self.panda.chain;
        let g = Vector3::from(GRAVITY);
        let zero_tau = DVector::zeros(chain.dof());
        let mut model = |_t: f64, q: &DVector<f64>, v: &DVector<f64>| {
            chain
                .forward_dynamics_aba(q, v, &zero_tau, &g, &Vector6::zeros())
                .map_err(|e| e.to_string())
        };
        let initial = State {
            t: 0.0,
            q: self.panda.q[0].clone(),
            v: DVector::zeros(chain.dof()),
        };
        rk4_span(&mut model, initial)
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
    DynamicsWorkload {
        name: "physics_double_pendulum",
        run: |d, _| d.physics.double_pendulum(),
    },
    DynamicsWorkload {
        name: "physics_joint_control_2r",
        run: |d, _| d.physics.planar_2r.run(),
    },
    DynamicsWorkload {
        name: "physics_joint_control_3r",
        run: |d, _| d.physics.planar_3r.run(),
    },
    DynamicsWorkload {
        name: "physics_mecanum_base",
        run: |d, _| d.physics.mecanum_base(),
    },
    DynamicsWorkload {
        name: "physics_panda_aba",
        run: |d, _| d.panda_falling(),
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
