//! Kinematics of the UR5 and the Panda: rbot_core's FK, space Jacobian and Newton–Raphson IK
//! against the same kernels of the `k` crate, with `k`'s chains read from the same URDF files
//! (`assets/robots/{ur5,panda}.urdf`); and the IK success rate on 100 seeded random reachable
//! targets per robot, with restarts. The rbot_core workloads live in
//! `shared/kinematics_workloads.rs`, which `crates/rbot_bench_wasm` compiles to wasm for node.
//!
//! Before timing, the bench asserts that `k`'s FK equals rbot_core's at every workload
//! configuration (same joint order, zero pose and tool frame; otherwise the comparison would be
//! meaningless) and that `k`'s geometric Jacobian equals rbot_core's space Jacobian split at the
//! tool point, and that both solvers solve every timed IK problem.
//!
//! Both IK solvers take full Newton steps to the same tolerances ([`workloads::IK_TOL`] on the
//! rotation angle and the position error, at most [`workloads::IK_MAX_ITERATIONS`] steps):
//! rbot_core's [`rbot_core::ik::newton_raphson`] in the body frame, `k`'s `JacobianIkSolver` with
//! `jacobian_multiplier` 1 (its default 0.5 halves every step). The success-rate experiment
//! solves the FK poses of 100 configurations drawn uniformly in the joint limits (seed
//! [`native::TARGET_SEED`]) from a fixed ready pose, once without restarts and once with
//! [`native::SUCCESS_RESTARTS`] random restarts: rbot_core's [`rbot_core::ik::solve_with_restarts`];
//! `k` has no restarts, so the bench wraps its solver in the same loop (random starts in the
//! limits). A solve counts only if rbot_core's FK of the answer is within [`native::VERIFY_TOL`] of
//! the target and inside the limits.
//!
//! Run: `cargo bench -p rbot_core --bench kinematics`, or `cargo xtask bench` for the tables
//! (results in BENCHMARKS.md). The success rates are printed to stderr and written to
//! `target/criterion/kinematics/ik_success.txt` for `cargo xtask bench`.

#![allow(
    missing_docs,
    reason = "criterion's macros generate undocumented items"
)]

#[cfg(not(target_arch = "wasm32"))]
#[path = "shared/kinematics_workloads.rs"]
mod workloads;

#[cfg(not(target_arch = "wasm32"))]
mod native {
    use std::fmt::Write as _;
    use std::hint::black_box;
    use std::path::PathBuf;
    use std::time::{Duration, Instant};

    use criterion::{Criterion, criterion_group};
    use k::InverseKinematicsSolver as _;
    use nalgebra::{DVector, Matrix4};
    use rbot_core::ik::{IkMethod, RestartOptions, solve_with_restarts};
    use rbot_core::kinematics::{fk_space, geometric_split, jacobian_space};
    use rbot_core::robot::Robot;
    use rbot_core::{se3, so3};

    use super::workloads::{
        IK_MAX_ITERATIONS, IK_TOL, INPUTS, KINEMATICS_WORKLOADS, KinematicsInputs, RobotInputs,
        ik_options,
    };

    /// Random targets per robot in the success-rate experiment.
    pub const SUCCESS_TARGETS: usize = 100;
    /// Random restarts after the first attempt (ours, and `k` wrapped in the same loop).
    pub const SUCCESS_RESTARTS: usize = 20;
    /// Seed of the random targets.
    pub const TARGET_SEED: u64 = 4;
    /// A solution counts when its pose (by rbot_core's FK) is this close to the target (rad and m),
    /// ten times the solvers' tolerance to leave room for the difference between the two error
    /// measures, and within the joint limits.
    pub const VERIFY_TOL: f64 = 10.0 * IK_TOL;

    /// A `k` chain of one robot, read from its URDF file.
    pub struct KArm {
        pub arm: k::SerialChain<f64>,
    }

    impl KArm {
        /// `assets/robots/<file>` from the end of its only branch (the tool link) to the root.
        pub fn load(file: &str) -> Self {
            let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
                .join("../../assets/robots")
                .join(file);
            let chain = k::Chain::<f64>::from_urdf_file(&path)
                .unwrap_or_else(|e| panic!("k cannot read {}: {e}", path.display()));
            let end = chain
                .iter()
                .find(|n| n.is_end())
                .unwrap_or_else(|| panic!("{file} has no end link"))
                .clone();
            Self {
                arm: k::SerialChain::from_end(&end),
            }
        }

        /// FK at `q` (checked against the limits, as `k` does).
        pub fn fk(&self, q: &[f64]) -> Option<k::Isometry3<f64>> {
            self.arm.set_joint_positions(q).ok()?;
            Some(self.arm.end_transform())
        }

        /// `k::jacobian` at `q`: rows `[ṗ; ω]` of the tool point, space frame.
        pub fn jacobian(&self, q: &[f64]) -> Option<k::nalgebra::DMatrix<f64>> {
            self.arm.set_joint_positions(q).ok()?;
            Some(k::jacobian(&self.arm))
        }
    }

    /// `k`'s Newton solver at rbot_core's tolerances: full steps (`jacobian_multiplier` 1), at
    /// most [`IK_MAX_ITERATIONS`] of them, position distance and rotation angle ≤ [`IK_TOL`].
    pub fn k_solver() -> k::JacobianIkSolver<f64> {
        k::JacobianIkSolver::new(IK_TOL, IK_TOL, 1.0, IK_MAX_ITERATIONS)
    }

    pub fn to_k(t: &Matrix4<f64>) -> k::Isometry3<f64> {
        let r = k::nalgebra::Matrix3::from_fn(|i, j| t[(i, j)]);
        let q = k::UnitQuaternion::from_rotation_matrix(
            &k::nalgebra::Rotation3::from_matrix_unchecked(r),
        );
        k::Isometry3::from_parts(k::Translation3::new(t[(0, 3)], t[(1, 3)], t[(2, 3)]), q)
    }

    pub fn from_k(t: &k::Isometry3<f64>) -> Matrix4<f64> {
        let h = t.to_homogeneous();
        Matrix4::from_fn(|i, j| h[(i, j)])
    }

    /// `(rotation angle, position distance)` between two poses.
    pub fn pose_error(a: &Matrix4<f64>, b: &Matrix4<f64>) -> (f64, f64) {
        let (ra, pa) = se3::parts(a);
        let (rb, pb) = se3::parts(b);
        (so3::log(&(ra.transpose() * rb)).norm(), (pa - pb).norm())
    }

    /// Checks that `k` and rbot_core agree on FK and the Jacobian at every configuration.
    fn check_agreement(name: &str, ours: &RobotInputs, theirs: &KArm) {
        let mut worst_fk = 0.0_f64;
        let mut worst_j = 0.0_f64;
        for q in &ours.configurations {
            let t = fk_space(&ours.robot, q).expect("a valid configuration");
            let tk = from_k(&theirs.fk(q.as_slice()).expect("within k's limits"));
            worst_fk = worst_fk.max((t - tk).abs().max());
            let split = geometric_split(
                &jacobian_space(&ours.robot, q).expect("a valid configuration"),
                &se3::parts(&t).1,
            );
            let jk = theirs.jacobian(q.as_slice()).expect("within k's limits");
            for c in 0..q.len() {
                for r in 0..3 {
                    worst_j = worst_j
                        .max((split.linear[(r, c)] - jk[(r, c)]).abs())
                        .max((split.angular[(r, c)] - jk[(r + 3, c)]).abs());
                }
            }
        }
        eprintln!(
            "kinematics: {name}: k vs rbot_core at {INPUTS} configurations: FK max |ΔT| = {worst_fk:.1e}, Jacobian max |ΔJ| = {worst_j:.1e}"
        );
        assert!(
            worst_fk < 1e-9,
            "{name}: k's FK differs from rbot_core's by {worst_fk:e} (joint order, zero pose or tool frame)"
        );
        assert!(
            worst_j < 1e-9,
            "{name}: k's Jacobian differs from rbot_core's geometric split by {worst_j:e}"
        );
    }

    /// Checks that the tilted UR5 is the UR5 moved rigidly: `T' = B T` and `J' = Ad_B J` for its
    /// base rotation `B`, so that its workloads do the same work by the general path.
    fn check_tilted(ur5: &RobotInputs, tilted: &RobotInputs) {
        let base = tilted.robot.home() * se3::inverse(ur5.robot.home());
        for q in &ur5.configurations {
            let t = fk_space(&ur5.robot, q).expect("a valid configuration");
            let tt = fk_space(&tilted.robot, q).expect("a valid configuration");
            assert!((tt - base * t).abs().max() < 1e-12, "tilted FK at {q}");
            let j = jacobian_space(&ur5.robot, q).expect("a valid configuration");
            let jt = jacobian_space(&tilted.robot, q).expect("a valid configuration");
            assert!(
                (jt - se3::adjoint(&base) * j).abs().max() < 1e-12,
                "tilted Jacobian at {q}"
            );
        }
        let general = (0..tilted.robot.dof()).all(|i| {
            tilted
                .robot
                .space_screw(i)
                .fixed_rows::<3>(0)
                .iter()
                .all(|x| *x != 0.0)
        });
        assert!(general, "no tilted axis may lie in a coordinate plane");
    }

    /// Checks that both solvers solve every nearby IK problem of the timed workloads.
    fn check_ik(name: &str, ours: &RobotInputs, theirs: &KArm) {
        let solver = k_solver();
        let mut iterations = 0;
        for (i, case) in ours.ik.iter().enumerate() {
            let (converged, its, theta) = super::workloads::ik(ours, i).expect("valid input");
            assert!(
                converged,
                "{name}: rbot_core's IK problem {i} does not converge"
            );
            iterations += its;
            let (ew, ev) = pose_error(
                &fk_space(&ours.robot, &theta).expect("finite"),
                &case.target,
            );
            assert!(
                ew <= VERIFY_TOL && ev <= VERIFY_TOL,
                "{name}: problem {i}: {ew:e}, {ev:e}"
            );
            theirs
                .arm
                .set_joint_positions(case.start.as_slice())
                .expect("start within limits");
            solver
                .solve(&theirs.arm, &to_k(&case.target))
                .unwrap_or_else(|e| panic!("{name}: k's IK problem {i} fails: {e}"));
            let q = DVector::from_vec(theirs.arm.joint_positions());
            let (ew, ev) = pose_error(&fk_space(&ours.robot, &q).expect("finite"), &case.target);
            assert!(
                ew <= VERIFY_TOL && ev <= VERIFY_TOL,
                "{name}: k problem {i}: {ew:e}, {ev:e}"
            );
        }
        eprintln!(
            "kinematics: {name}: both solvers solve the {INPUTS} nearby IK problems; rbot_core takes {:.2} Newton steps on average",
            iterations as f64 / INPUTS as f64
        );
    }

    /// SplitMix64, for the random targets and `k`'s random restarts.
    struct SplitMix64(u64);

    impl SplitMix64 {
        fn unit(&mut self) -> f64 {
            self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^= z >> 31;
            (z >> 11) as f64 / (1u64 << 53) as f64
        }

        fn configuration(&mut self, robot: &Robot) -> DVector<f64> {
            DVector::from_iterator(
                robot.dof(),
                (0..robot.dof()).map(|i| {
                    let (lo, hi) = robot.slider_range(i);
                    lo + (hi - lo) * self.unit()
                }),
            )
        }
    }

    /// The start of every solve of the success-rate experiment: a usual "ready" pose, away from
    /// singularities and inside the limits.
    pub fn ready_pose(name: &str) -> DVector<f64> {
        use std::f64::consts::{FRAC_PI_2, FRAC_PI_4};
        match name {
            "ur5" => {
                DVector::from_vec(vec![0.0, -FRAC_PI_4, FRAC_PI_2, -FRAC_PI_4, FRAC_PI_2, 0.0])
            }
            _ => DVector::from_vec(vec![
                0.0,
                -FRAC_PI_4,
                0.0,
                -3.0 * FRAC_PI_4,
                0.0,
                FRAC_PI_2,
                FRAC_PI_4,
            ]),
        }
    }

    /// One row of the success table.
    pub struct SuccessRow {
        pub robot: &'static str,
        pub solver: &'static str,
        pub restarts: usize,
        pub successes: usize,
        pub mean_ns: f64,
    }

    fn verified(robot: &Robot, q: &DVector<f64>, target: &Matrix4<f64>) -> bool {
        let Ok(t) = fk_space(robot, q) else {
            return false;
        };
        let (ew, ev) = pose_error(&t, target);
        ew <= VERIFY_TOL && ev <= VERIFY_TOL && robot.within_limits(q)
    }

    /// `k`'s solver from `start`, then from up to `restarts` random starts in the limits; the
    /// verified solution, if any.
    fn k_with_restarts(
        theirs: &KArm,
        robot: &Robot,
        target: &Matrix4<f64>,
        start: &DVector<f64>,
        restarts: usize,
        rng: &mut SplitMix64,
    ) -> bool {
        let solver = k_solver();
        let target_k = to_k(target);
        for attempt in 0..=restarts {
            let s = if attempt == 0 {
                start.clone()
            } else {
                rng.configuration(robot)
            };
            if theirs.arm.set_joint_positions(s.as_slice()).is_err() {
                continue;
            }
            if solver.solve(&theirs.arm, &target_k).is_ok() {
                let q = DVector::from_vec(theirs.arm.joint_positions());
                if verified(robot, &q, target) {
                    return true;
                }
            }
        }
        false
    }

    /// The success rate of both solvers on [`SUCCESS_TARGETS`] random reachable targets.
    fn success_rates(name: &'static str, ours: &RobotInputs, theirs: &KArm) -> Vec<SuccessRow> {
        let robot = &ours.robot;
        let mut rng = SplitMix64(TARGET_SEED);
        let targets: Vec<Matrix4<f64>> = (0..SUCCESS_TARGETS)
            .map(|_| fk_space(robot, &rng.configuration(robot)).expect("finite"))
            .collect();
        let start = ready_pose(name);
        let mut rows = Vec::new();
        for restarts in [0, SUCCESS_RESTARTS] {
            let options = RestartOptions {
                restarts,
                seed: 1,
                within_limits: true,
            };
            // Newton–Raphson (limits ignored, answers outside them rejected), and damped least
            // squares with every step clamped into the limits (λ = 0.01, steps ≤ 0.5 rad).
            for (solver, method) in [
                ("rbot_core", IkMethod::NewtonRaphson),
                (
                    "rbot_core_dls",
                    IkMethod::DampedLeastSquares(rbot_core::ik::DlsOptions::default()),
                ),
            ] {
                let begin = Instant::now();
                let mut successes = 0;
                for target in &targets {
                    let result = solve_with_restarts(
                        robot,
                        target,
                        &start,
                        &ik_options(),
                        &method,
                        &options,
                    );
                    if let Ok(r) = result
                        && let Some(q) = r.solution
                        && verified(robot, &q, target)
                    {
                        successes += 1;
                    }
                }
                rows.push(SuccessRow {
                    robot: name,
                    solver,
                    restarts,
                    successes,
                    mean_ns: begin.elapsed().as_nanos() as f64 / SUCCESS_TARGETS as f64,
                });
            }
            let mut rng = SplitMix64(1);
            let begin = Instant::now();
            let successes = targets
                .iter()
                .filter(|t| k_with_restarts(theirs, robot, t, &start, restarts, &mut rng))
                .count();
            rows.push(SuccessRow {
                robot: name,
                solver: "k",
                restarts,
                successes,
                mean_ns: begin.elapsed().as_nanos() as f64 / SUCCESS_TARGETS as f64,
            });
        }
        rows
    }

    fn success_file() -> PathBuf {
        std::env::var_os("CARGO_TARGET_DIR")
            .map_or_else(
                || PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../target"),
                PathBuf::from,
            )
            .join("criterion/kinematics/ik_success.txt")
    }

    fn kinematics(c: &mut Criterion) {
        let inputs = KinematicsInputs::new();
        let ur5 = KArm::load("ur5.urdf");
        let panda = KArm::load("panda.urdf");
        check_agreement("ur5", &inputs.ur5, &ur5);
        check_agreement("panda", &inputs.panda, &panda);
        check_tilted(&inputs.ur5, &inputs.ur5_tilted);
        check_ik("ur5", &inputs.ur5, &ur5);
        check_ik("panda", &inputs.panda, &panda);

        let mut rows = success_rates("ur5", &inputs.ur5, &ur5);
        rows.extend(success_rates("panda", &inputs.panda, &panda));
        let mut text = String::new();
        for r in &rows {
            let _ = writeln!(
                text,
                "ik_success {} {} {} {} {} {:.0}",
                r.robot, r.solver, r.restarts, r.successes, SUCCESS_TARGETS, r.mean_ns
            );
        }
        eprint!("{text}");
        let path = success_file();
        if let Err(e) = path
            .parent()
            .map_or(Ok(()), std::fs::create_dir_all)
            .and_then(|()| std::fs::write(&path, &text))
        {
            eprintln!("kinematics: cannot write {}: {e}", path.display());
        }

        let mut group = c.benchmark_group("kinematics");
        group
            .warm_up_time(Duration::from_millis(500))
            .measurement_time(Duration::from_secs(2))
            .sample_size(50);
        for w in &KINEMATICS_WORKLOADS {
            group.bench_function(w.name, |b| {
                let mut i = 0;
                b.iter(|| {
                    i = (i + 1) % INPUTS;
                    (w.run)(&inputs, i);
                });
            });
        }
        let solver = k_solver();
        for (name, ours, theirs) in [("ur5", &inputs.ur5, &ur5), ("panda", &inputs.panda, &panda)] {
            let qs: Vec<Vec<f64>> = ours
                .configurations
                .iter()
                .map(|q| q.as_slice().to_vec())
                .collect();
            group.bench_function(format!("k_fk_{name}"), |b| {
                let mut i = 0;
                b.iter(|| {
                    i = (i + 1) % INPUTS;
                    black_box(theirs.fk(black_box(&qs[i])).map(|t| t.translation.x));
                });
            });
            group.bench_function(format!("k_jacobian_{name}"), |b| {
                let mut i = 0;
                b.iter(|| {
                    i = (i + 1) % INPUTS;
                    black_box(
                        theirs
                            .jacobian(black_box(&qs[i]))
                            .map(|j| j[(5, j.ncols() - 1)]),
                    );
                });
            });
            let cases: Vec<(Vec<f64>, k::Isometry3<f64>)> = ours
                .ik
                .iter()
                .map(|c| (c.start.as_slice().to_vec(), to_k(&c.target)))
                .collect();
            group.bench_function(format!("k_ik_{name}"), |b| {
                let mut i = 0;
                b.iter(|| {
                    i = (i + 1) % INPUTS;
                    let (start, target) = &cases[i];
                    let ok = theirs.arm.set_joint_positions(black_box(start)).is_ok()
                        && solver.solve(&theirs.arm, black_box(target)).is_ok();
                    black_box(ok);
                });
            });
        }
        group.finish();
    }

    criterion_group!(benches, kinematics);
}

#[cfg(not(target_arch = "wasm32"))]
criterion::criterion_main!(native::benches);

/// criterion is native-only; on wasm32 (clippy `--all-targets`) the bench is empty.
#[cfg(target_arch = "wasm32")]
fn main() {}
