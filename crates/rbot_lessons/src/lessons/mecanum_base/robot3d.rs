//! The 3D view of `mecanum_base`: the youBot's platform, its four mecanum wheels with their rollers'
//! directions, and its arm at the time shown, among the maze's walls near the base. The camera
//! orbits the base and follows it: its target is kept relative to the base's position (and so is
//! the `cam=` parameter).

use egui::{Color32, Ui, Vec2 as EVec2};
use nalgebra::{Matrix4, Vector3};
use rbot_core::kinematics::{self, ChainState};
use rbot_core::mecanum::Mecanum;
use rbot_core::mecanum::homework18::{self, CELL, FOOTPRINT};
use rbot_core::robot::presets;
use rbot_scene::glam::{Affine3A, Vec3};
use rbot_scene::palette::Palette;
use rbot_scene::{OrbitCamera, Scene3d, Viewport3d, convert};

use super::scene::WHEELS;
use super::{MecanumBase, Mode};
use crate::robot_view::{self, RobotStyle};
use crate::space;

/// Height of the platform's underside above the floor (m); a drawing choice close to the youBot's.
pub const PLATFORM_BOTTOM: f64 = 0.05;
/// The platform's thickness (m).
pub const PLATFORM_HEIGHT: f64 = 0.08;
/// Where the arm's mounting plate sits in the base frame `{b}` (m): 0.143 m ahead of the platform's
/// centre, as on the youBot, on top of the platform.
pub const ARM_MOUNT: [f64; 3] = [0.143, 0.0, PLATFORM_BOTTOM + PLATFORM_HEIGHT];
/// Walls are drawn within this many cells of the base's cell (a 9 × 9 neighbourhood).
const NEAR_CELLS: usize = 4;
/// The walls' height (m).
const WALL_HEIGHT: f32 = 0.25;
/// Half the width of a wheel (m).
const WHEEL_HALF_WIDTH: f64 = 0.025;

/// The home view, relative to the base: 2.8 m from a point 0.2 m above the base's centre, from
/// behind and to the right, 35° above the floor.
pub fn home_camera() -> OrbitCamera {
    OrbitCamera::new(
        Vec3::new(0.0, 0.0, 0.2),
        2.8,
        (-130_f32).to_radians(),
        35_f32.to_radians(),
    )
}

/// `T_{sb}` of the planar pose `(x, y, φ)`.
fn world_from_base(pose: &Vector3<f64>) -> Matrix4<f64> {
    let r = rbot_core::robot::rotation_about(&Vector3::z(), pose.z);
    rbot_core::se3::from_parts(&r, &Vector3::new(pose.x, pose.y, 0.0))
}

/// Every frame of `state` moved by `world_from_arm` (the arm drawn where it is mounted).
fn moved(state: &ChainState, world_from_arm: &Matrix4<f64>) -> ChainState {
    let r = world_from_arm.fixed_view::<3, 3>(0, 0).into_owned();
    ChainState {
        links: state.links.iter().map(|t| world_from_arm * t).collect(),
        partials: state.partials.iter().map(|t| world_from_arm * t).collect(),
        joint_points: state
            .joint_points
            .iter()
            .map(|p| rbot_core::se3::transform_point(world_from_arm, p))
            .collect(),
        joint_axes: state.joint_axes.iter().map(|a| r * a).collect(),
        tool: world_from_arm * state.tool,
    }
}

impl MecanumBase {
    /// The 3D view of the base, its wheels and its arm at the time shown.
    pub(super) fn robot3d_ui(&mut self, ui: &mut Ui, size: EVec2) {
        let palette = Palette::for_ui(ui);
        let driving = self.mode == Mode::Drive;
        let shown = self.shown;
        let sample_pose = self.sample().map(|s| s.pose);
        let drive_pose = self
            .driving
            .drive
            .as_ref()
            .filter(|_| driving)
            .map(homework18::Drive::pose);
        let m = match self.mission() {
            Ok(m) => m,
            Err(e) => {
                crate::widgets::notice_ui(
                    ui,
                    crate::widgets::Notice::Error,
                    &format!("Nothing to show in 3D: {e}"),
                );
                return;
            }
        };
        let Some(pose) = drive_pose
            .or(sample_pose)
            .filter(|p| p.iter().all(|x| x.is_finite()))
        else {
            return;
        };
        let touched = if driving {
            self.driving
                .drive
                .as_ref()
                .and_then(homework18::Drive::contact)
                .is_some()
        } else {
            m.contact().is_some_and(|c| c.t <= shown + 1e-9)
        };
        // The arm: along its computed-torque run in the mission; in its carrying pose when driving.
        let arm_q = if driving {
            m.arm_goal().clone()
        } else {
            m.arm_at(shown)
        };
        let maze = m.maze();
        let (rows, cols) = (maze.rows(), maze.cols());
        let mut scene = Scene3d::new();
        let extent = convert::f(rows.max(cols) as f64 * CELL);
        scene.grid(extent, convert::f(CELL), palette.grid, palette.grid_axis);
        let wall = if ui.visuals().dark_mode {
            Color32::from_gray(110)
        } else {
            Color32::from_gray(150)
        };
        draw_walls(&mut scene, m, &pose, wall);
        let t_sb = world_from_base(&pose);
        draw_base(&mut scene, &t_sb, touched, palette.text);
        // The arm on its mounting plate.
        let arm = presets::youbot();
        if let Ok(state) = kinematics::chain_state(&arm, &arm_q) {
            let mount = Matrix4::new_translation(&Vector3::from(ARM_MOUNT));
            let style = RobotStyle {
                axes: false,
                tool_name: "e".to_owned(),
                ..RobotStyle::default()
            };
            robot_view::draw_robot(&mut scene, &arm, &moved(&state, &(t_sb * mount)), &style);
        }
        // The camera orbits the base: its stored target is relative to the base's position.
        let offset = Vec3::new(convert::f(pose.x), convert::f(pose.y), 0.0);
        let home = home_camera();
        let relative = self.camera3d.unwrap_or(home);
        let mut camera = relative;
        camera.target += offset;
        let world_home = OrbitCamera {
            target: home.target + offset,
            ..home
        };
        let view = Viewport3d::new("mb_3d", &mut camera, world_home)
            .size(size)
            .label("3D view of the youBot: drag to orbit, scroll to zoom")
            .show(ui, &scene);
        if view.camera_changed {
            camera.target -= offset;
            self.camera3d = (space::camera_to_param(&camera) != space::camera_to_param(&home))
                .then_some(camera);
        }
        ui.label(
            egui::RichText::new(
                "Orange: the platform, and on the floor its footprint that is checked against the \
                 walls (red while it touches one); the wheels in the plot's colours, each line \
                 along its rollers; the arm as computed torque moves it.",
            )
            .weak(),
        );
    }
}

/// The wall cells within [`NEAR_CELLS`] cells of the base (in both directions), as blocks, and the
/// goal as a ball.
fn draw_walls(scene: &mut Scene3d, m: &homework18::Mission, pose: &Vector3<f64>, colour: Color32) {
    let maze = m.maze();
    let rows = maze.rows();
    let near = (NEAR_CELLS as f64 + 0.5) * CELL;
    let half = convert::f(CELL / 2.0);
    for r in 0..rows {
        for c in 0..maze.cols() {
            let centre = homework18::cell_centre(rows, (r, c));
            if maze.is_free((r, c))
                || (centre.x - pose.x).abs() > near
                || (centre.y - pose.y).abs() > near
            {
                continue;
            }
            scene.cuboid(
                Affine3A::from_translation(Vec3::new(
                    convert::f(centre.x),
                    convert::f(centre.y),
                    WALL_HEIGHT / 2.0,
                )),
                Vec3::new(half, half, WALL_HEIGHT / 2.0),
                colour,
            );
        }
    }
    let goal = homework18::cell_centre(rows, m.goal());
    scene.sphere(
        Vec3::new(convert::f(goal.x), convert::f(goal.y), 0.05),
        0.08,
        Color32::from_rgb(240, 200, 60),
    );
}

/// The platform at `t_sb` (red while it touches a wall) and the four wheels, each with a line
/// across its top along its rollers' direction.
fn draw_base(scene: &mut Scene3d, t_sb: &Matrix4<f64>, touched: bool, line: Color32) {
    let platform = if touched {
        Color32::from_rgb(230, 60, 60)
    } else {
        Color32::from_rgb(235, 150, 50)
    };
    let base = Mecanum::youbot_default();
    let radius = base.radius();
    // The body between the wheels (so they show at its sides); the footprint that is checked
    // against the walls is outlined on the floor.
    let track = base
        .positions()
        .iter()
        .map(|p| p.1.abs())
        .fold(f64::INFINITY, f64::min);
    let centre = Matrix4::new_translation(&Vector3::new(
        0.0,
        0.0,
        PLATFORM_BOTTOM + PLATFORM_HEIGHT / 2.0,
    ));
    scene.cuboid(
        space::pose(&(t_sb * centre)),
        space::v3(&Vector3::new(
            FOOTPRINT.0 / 2.0,
            track - WHEEL_HALF_WIDTH - 0.01,
            PLATFORM_HEIGHT / 2.0,
        )),
        platform,
    );
    let (hx, hy) = (FOOTPRINT.0 / 2.0, FOOTPRINT.1 / 2.0);
    let outline: Vec<Vec3> = [(hx, hy), (-hx, hy), (-hx, -hy), (hx, -hy), (hx, hy)]
        .iter()
        .map(|&(x, y)| {
            space::v3(&rbot_core::se3::transform_point(
                t_sb,
                &Vector3::new(x, y, 0.003),
            ))
        })
        .collect();
    scene.polyline(&outline, platform, 2.0);
    for (k, (&(x, y), &gamma)) in base.positions().iter().zip(base.rollers()).enumerate() {
        let point = |dx: f64, dy: f64, z: f64| {
            space::v3(&rbot_core::se3::transform_point(
                t_sb,
                &Vector3::new(x + dx, y + dy, z),
            ))
        };
        scene.cylinder(
            point(0.0, -WHEEL_HALF_WIDTH, radius),
            point(0.0, WHEEL_HALF_WIDTH, radius),
            convert::f(radius),
            WHEELS[k],
        );
        let (s, c) = (0.8 * radius * gamma.sin(), 0.8 * radius * gamma.cos());
        scene.line(
            point(-c, -s, 2.0 * radius + 0.002),
            point(c, s, 2.0 * radius + 0.002),
            line,
            2.0,
        );
    }
}
