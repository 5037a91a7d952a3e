//! The kinematics workloads timed natively (criterion, `benches/kinematics.rs`) and in wasm under
//! node (`crates/rbot_bench_wasm`): this one file is included by both with `#[path]`, so both
//! measure exactly the same code on the same inputs.
//!
//! For the UR5 and the Panda presets (`rbot_core::robot::presets`, the robots of
//! `assets/robots/{ur5,panda}.urdf`):
//!
//! - `fk_<robot>`: [`fk_space`] (checked configuration in, `4 × 4` pose out),
//! - `jacobian_<robot>`: [`jacobian_space`] (the `6 × n` space Jacobian),
//! - `ik_<robot>`: [`newton_raphson`] in the body frame from a start 0.1 rad away from a known
//!   solution in every joint, to `ε_ω = ε_v =` [`IK_TOL`],
//!
//! each cycling through [`INPUTS`] fixed configurations spread inside the joint limits; and
//! `lesson_update_panda`, what a 3D manipulability lesson computes per frame for the 7-DOF arm:
//! every link frame ([`chain_state`], to draw the arm), [`jacobian_space`], [`spatial_report`] (the
//! SVDs) and the meshes of the linear and angular velocity ellipsoids at [`MESH_RINGS`] ×
//! [`MESH_SEGMENTS`] (the 3D view's sphere tessellation, `rbot_scene::view3d::mesh::{RINGS,
//! SEGMENTS}`).

use std::hint::black_box;

use nalgebra::{DVector, Matrix4, Vector3};
use rbot_core::ik::{ErrorFrame, IkOptions, newton_raphson};
use rbot_core::kinematics::{chain_state, fk_space, jacobian_space};
use rbot_core::manipulability::{JacobianFrame, ellipsoid_mesh, spatial_report};
use rbot_core::robot::{Joint, Robot, presets};

/// Number of distinct configurations (and IK problems) cycled through per robot.
pub const INPUTS: usize = 16;

/// The IK tolerance on `‖ω‖` (rad) and `‖v‖` (m) of the error twist; the `k` baseline uses it for
/// its rotation angle and position distance.
pub const IK_TOL: f64 = 1e-6;

/// The most Newton steps per solve (ours and `k`'s).
pub const IK_MAX_ITERATIONS: usize = 100;

/// The offset of every joint of an IK start from the known solution (rad).
pub const IK_START_OFFSET: f64 = 0.1;

/// Latitude bands of the ellipsoid meshes of `lesson_update_panda`.
pub const MESH_RINGS: usize = 16;

/// Longitude slices of the ellipsoid meshes of `lesson_update_panda`.
pub const MESH_SEGMENTS: usize = 32;

/// The Newton–Raphson options of the `ik_*` workloads: body frame, [`IK_TOL`],
/// [`IK_MAX_ITERATIONS`].
pub fn ik_options() -> IkOptions {
    IkOptions {
        eomg: IK_TOL,
        ev: IK_TOL,
        max_iterations: IK_MAX_ITERATIONS,
        frame: ErrorFrame::Body,
        ..IkOptions::default()
    }
}

/// `INPUTS` configurations of `robot` inside its limits (within ±π for the UR5's ±2π joints):
/// joint `j` of input `k` at `c + 0.7 h sin(1.3 k + 0.9 j + 0.4)` for the range's centre `c` and
/// half-width `h`, so that every entry is at least `0.3 h` away from a limit.
pub fn configurations(robot: &Robot) -> Vec<DVector<f64>> {
    (0..INPUTS)
        .map(|k| {
            DVector::from_iterator(
                robot.dof(),
                (0..robot.dof()).map(|j| {
                    let (lo, hi) = robot.slider_range(j);
                    let (lo, hi) = (lo.max(-std::f64::consts::PI), hi.min(std::f64::consts::PI));
                    let (c, h) = (f64::midpoint(lo, hi), (hi - lo) / 2.0);
                    c + 0.7 * h * (1.3 * k as f64 + 0.9 * j as f64 + 0.4).sin()
                }),
            )
        })
        .collect()
}

/// One IK problem: the target `T(θ*)` of a workload configuration `θ*` and a start near `θ*`.
pub struct IkCase {
    /// The target pose (space frame).
    pub target: Matrix4<f64>,
    /// The start: `θ*` with every joint moved by ±[`IK_START_OFFSET`] (alternating signs).
    pub start: DVector<f64>,
}

/// One robot's inputs.
pub struct RobotInputs {
    /// The preset.
    pub robot: Robot,
    /// The configurations of the FK and Jacobian workloads.
    pub configurations: Vec<DVector<f64>>,
    /// The IK problems (one per configuration).
    pub ik: Vec<IkCase>,
}

impl RobotInputs {
    /// The inputs of `robot`.
    pub fn new(robot: Robot) -> Self {
        let configurations = configurations(&robot);
        let ik = configurations
            .iter()
            .map(|q| IkCase {
                target: fk_space(&robot, q).unwrap_or_else(|_| Matrix4::identity()),
                start: DVector::from_iterator(
                    q.len(),
                    q.iter().enumerate().map(|(j, x)| {
                        x + if j % 2 == 0 {
                            IK_START_OFFSET
                        } else {
                            -IK_START_OFFSET
                        }
                    }),
                ),
            })
            .collect();
        Self {
            robot,
            configurations,
            ik,
        }
    }
}

/// The inputs of every workload.
pub struct KinematicsInputs {
    /// The UR5 preset and its inputs.
    pub ur5: RobotInputs,
    /// The Panda preset and its inputs.
    pub panda: RobotInputs,
    /// The UR5 with its base tilted by [`tilted`] (no joint axis along a coordinate axis, so the
    /// kernels take their general path) and its inputs.
    pub ur5_tilted: RobotInputs,
}

impl KinematicsInputs {
    /// Builds the robots, configurations and IK targets.
    pub fn new() -> Self {
        Self {
            ur5: RobotInputs::new(presets::ur5()),
            panda: RobotInputs::new(presets::panda()),
            ur5_tilted: RobotInputs::new(tilted(&presets::ur5())),
        }
    }
}

impl Default for KinematicsInputs {
    fn default() -> Self {
        Self::new()
    }
}

/// `robot` mounted on a base turned by 0.7 rad about `(1, 2, 3)/√14`: screws `[Rω; Rv]`, home
/// `[R 0; 0 1] M`, joint points `R q` (the same limits). The same arm, so the same amount of work
/// for `k`, whose joints are general axis–angle rotations whatever their direction; for rbot_core
/// every joint exponential becomes a general one (no axis along x, y or z).
pub fn tilted(robot: &Robot) -> Robot {
    let r = rbot_core::robot::rotation_about(&Vector3::new(1.0, 2.0, 3.0).normalize(), 0.7);
    let base = rbot_core::se3::from_parts(&r, &Vector3::zeros());
    let mut screws = robot.space_screws().clone();
    for mut c in screws.column_iter_mut() {
        let (w, v) = (r * c.fixed_rows::<3>(0), r * c.fixed_rows::<3>(3));
        c.fixed_rows_mut::<3>(0).copy_from(&w);
        c.fixed_rows_mut::<3>(3).copy_from(&v);
    }
    let joints = robot
        .joints()
        .iter()
        .map(|j| Joint {
            point: r * j.point,
            ..j.clone()
        })
        .collect();
    Robot::new(
        format!("{} (tilted base)", robot.name()),
        joints,
        screws,
        base * robot.home(),
    )
    .expect("a rigidly moved valid robot is valid")
}

/// One FK call: the tool's x coordinate (NaN on error).
pub fn fk(r: &RobotInputs, i: usize) -> f64 {
    fk_space(&r.robot, black_box(&r.configurations[i % INPUTS])).map_or(f64::NAN, |t| t[(0, 3)])
}

/// One space Jacobian: its (5, n − 1) entry (NaN on error).
pub fn jacobian(r: &RobotInputs, i: usize) -> f64 {
    jacobian_space(&r.robot, black_box(&r.configurations[i % INPUTS]))
        .map_or(f64::NAN, |j| j[(5, j.ncols() - 1)])
}

/// One Newton–Raphson solve of IK problem `i % INPUTS`: `(converged, iterations, θ)`.
pub fn ik(r: &RobotInputs, i: usize) -> Option<(bool, usize, DVector<f64>)> {
    let case = &r.ik[i % INPUTS];
    newton_raphson(
        &r.robot,
        black_box(&case.target),
        black_box(&case.start),
        &ik_options(),
    )
    .ok()
    .map(|run| (run.converged, run.iterations(), run.theta))
}

/// One lesson update of the Panda at configuration `i % INPUTS`: link frames, `Jˢ`, the spatial
/// report and the two velocity-ellipsoid meshes; the number of mesh vertices (0 on error).
pub fn lesson_update(r: &RobotInputs, i: usize) -> usize {
    let q = black_box(&r.configurations[i % INPUTS]);
    let Ok(state) = chain_state(&r.robot, q) else {
        return 0;
    };
    let Ok(j) = jacobian_space(&r.robot, q) else {
        return 0;
    };
    let Ok(report) = spatial_report(&r.robot, q, JacobianFrame::Space) else {
        return 0;
    };
    let centre = state.tool.fixed_view::<3, 1>(0, 3).into_owned();
    let linear = ellipsoid_mesh(&report.linear.velocity, &centre, MESH_RINGS, MESH_SEGMENTS);
    let angular = ellipsoid_mesh(&report.angular.velocity, &centre, MESH_RINGS, MESH_SEGMENTS);
    black_box((&state, &j, &report));
    black_box(linear.0.len() + angular.0.len())
}

/// One timed kinematics workload.
pub struct KinematicsWorkload {
    /// Criterion's benchmark id.
    pub name: &'static str,
    /// One call on input `i % INPUTS`.
    pub run: fn(&KinematicsInputs, usize),
}

/// The kinematics workloads (the `k` baselines are native-only, in `benches/kinematics.rs`).
pub const KINEMATICS_WORKLOADS: [KinematicsWorkload; 9] = [
    KinematicsWorkload {
        name: "fk_ur5",
        run: |x, i| {
            black_box(fk(&x.ur5, i));
        },
    },
    KinematicsWorkload {
        name: "fk_panda",
        run: |x, i| {
            black_box(fk(&x.panda, i));
        },
    },
    KinematicsWorkload {
        name: "jacobian_ur5",
        run: |x, i| {
            black_box(jacobian(&x.ur5, i));
        },
    },
    KinematicsWorkload {
        name: "jacobian_panda",
        run: |x, i| {
            black_box(jacobian(&x.panda, i));
        },
    },
    KinematicsWorkload {
        name: "ik_ur5",
        run: |x, i| {
            black_box(ik(&x.ur5, i));
        },
    },
    KinematicsWorkload {
        name: "ik_panda",
        run: |x, i| {
            black_box(ik(&x.panda, i));
        },
    },
    KinematicsWorkload {
        name: "fk_ur5_tilted",
        run: |x, i| {
            black_box(fk(&x.ur5_tilted, i));
        },
    },
    KinematicsWorkload {
        name: "jacobian_ur5_tilted",
        run: |x, i| {
            black_box(jacobian(&x.ur5_tilted, i));
        },
    },
    KinematicsWorkload {
        name: "lesson_update_panda",
        run: |x, i| {
            black_box(lesson_update(&x.panda, i));
        },
    },
];

/// Runs kinematics workload `index` for `iterations` calls (cycling through the inputs).
#[allow(
    dead_code,
    reason = "criterion iterates by itself; only rbot_bench_wasm calls this"
)]
pub fn run_many(inputs: &KinematicsInputs, index: usize, iterations: usize) {
    let run = KINEMATICS_WORKLOADS[index].run;
    for i in 0..iterations {
        run(inputs, black_box(i));
    }
}
