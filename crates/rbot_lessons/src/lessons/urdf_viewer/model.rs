//! What the lesson reads from a URDF file through [`urdf::parse`]: the chain joint by joint as
//! the file places it ([`JointRow`]), the tool frame's offset, the shapes drawn per link, the robot
//! of a bundled example — and loading a file, pasted text or an example into the lesson (on error
//! the robot shown stays and the status says why).

use std::borrow::Cow;

use nalgebra::{Matrix3, Matrix4, Vector3};
use rbot_core::kinematics::{self, ChainState};
use rbot_core::robot::presets::Preset;
use rbot_core::robot::{JointKind, Robot, Shape};
use rbot_core::rotation::{EulerOrder, matrix_to_euler};
use rbot_core::se3;
use rbot_core::urdf::{self, UrdfError};

use super::UrdfViewer;
use crate::files::ReadFile;
use crate::robot_view::RobotSource;
use crate::widgets::Notice;

/// One movable joint as the file places it, recovered from the robot [`urdf::parse`] built: the
/// joint frame relative to the previous movable joint's frame (any fixed joints in between folded
/// in), the axis in the joint frame and in the space frame, and the limits.
#[derive(Clone, Debug, PartialEq)]
pub struct JointRow {
    /// The joint's name in the file.
    pub name: String,
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// Limits (radians or metres), `None` when unlimited.
    pub limits: Option<(f64, f64)>,
    /// Origin of the joint frame in the previous joint's frame (the base frame for joint 1), metres.
    pub xyz: Vector3<f64>,
    /// Roll, pitch, yaw (radians) of the joint frame in the previous one: `R = Rz(y) Ry(p) Rx(r)`.
    pub rpy: Vector3<f64>,
    /// The unit axis in the joint frame (what `<axis xyz>` says, normalised).
    pub axis: Vector3<f64>,
    /// The axis in the space frame at home: `ω` (revolute) or `v` (prismatic).
    pub axis_space: Vector3<f64>,
    /// The joint frame's origin at home in the space frame, `q`.
    pub point: Vector3<f64>,
}

impl JointRow {
    /// The joint type as URDF names it. An unlimited revolute joint is shown as `continuous` (the
    /// parser reads `continuous` joints, and revolute ones without `<limit>`, as unlimited).
    pub fn type_name(&self) -> &'static str {
        match (self.kind, self.limits) {
            (JointKind::Revolute, Some(_)) => "revolute",
            (JointKind::Revolute, None) => "continuous",
            (JointKind::Prismatic, _) => "prismatic",
        }
    }
}

/// Roll, pitch, yaw (radians) of a rotation, `R = Rz(yaw) Ry(pitch) Rx(roll)` as in URDF (the ZYX
/// Euler angles, reversed); at pitch ±90° one of the equivalent triples.
pub fn rpy_of(r: &Matrix3<f64>) -> Vector3<f64> {
    matrix_to_euler(EulerOrder::Zyx, r)
        .first()
        .map_or_else(Vector3::zeros, |[yaw, pitch, roll]| {
            Vector3::new(roll, pitch, yaw)
        })
}

/// The chain of `robot`, joint by joint, as the file places it (see [`JointRow`]).
pub fn joint_rows(robot: &Robot) -> Vec<JointRow> {
    let frames = robot.link_homes();
    robot
        .joints()
        .iter()
        .enumerate()
        .map(|(i, joint)| {
            let parent = frames.get(i).copied().unwrap_or_else(Matrix4::identity);
            let frame = frames.get(i + 1).copied().unwrap_or(parent);
            let (rel_r, rel_p) = se3::parts(&(se3::inverse(&parent) * frame));
            let (r, _) = se3::parts(&frame);
            let s = robot.space_screw(i);
            let axis_space = match joint.kind {
                JointKind::Revolute => se3::angular(&s),
                JointKind::Prismatic => se3::linear(&s),
            };
            JointRow {
                name: joint.name.clone(),
                kind: joint.kind,
                limits: joint.limits,
                xyz: rel_p,
                rpy: rpy_of(&rel_r),
                axis: r.transpose() * axis_space,
                axis_space,
                point: joint.point,
            }
        })
        .collect()
}

/// The tool frame `M` relative to the frame of the last movable joint's child link: the fixed
/// joints after the last movable one, folded (identity when the tool is that link).
pub fn tool_offset(robot: &Robot) -> Matrix4<f64> {
    let last = robot
        .link_homes()
        .last()
        .copied()
        .unwrap_or_else(Matrix4::identity);
    se3::inverse(&last) * robot.home()
}

fn shape_name(shape: &Shape) -> &'static str {
    match shape {
        Shape::Box { .. } => "box",
        Shape::Cylinder { .. } => "cylinder",
        Shape::Sphere { .. } => "sphere",
        Shape::Capsule { .. } => "capsule",
    }
}

/// The shapes drawn with link `link`, e.g. `"2 cylinders, 1 box"` (or `"no shapes"`).
pub(super) fn link_shapes(robot: &Robot, link: usize) -> String {
    let mut counts: Vec<(&str, usize)> = Vec::new();
    for v in robot.visuals().iter().filter(|v| v.link == link) {
        let name = shape_name(&v.shape);
        match counts.iter_mut().find(|(n, _)| *n == name) {
            Some((_, c)) => *c += 1,
            None => counts.push((name, 1)),
        }
    }
    if counts.is_empty() {
        return "no shapes".to_owned();
    }
    counts
        .iter()
        .map(|(n, c)| format!("{c} {n}{}", if *c == 1 { "" } else { "s" }))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The robot of a bundled example, read from its URDF file (the preset itself if the file could
/// not be read, which the core's tests rule out).
pub(super) fn preset_robot(preset: Preset) -> Robot {
    urdf::parse(preset.urdf()).unwrap_or_else(|_| preset.robot())
}

pub(super) fn bundled_path(preset: Preset) -> String {
    format!("assets/robots/{}.urdf", preset.id())
}

impl UrdfViewer {
    /// Loads URDF text coming from `origin` ("the pasted text", a file name); on error the robot
    /// shown stays and the status says why.
    pub fn load_urdf_text(&mut self, text: &str, origin: &str) {
        match urdf::parse(text) {
            Ok(robot) => {
                self.status = Some((
                    Notice::Info,
                    format!(
                        "Loaded {} from {origin}: {} movable joints ({}).",
                        robot.name(),
                        robot.dof(),
                        robot.kinds()
                    ),
                ));
                self.theta = robot.zero();
                self.source = RobotSource::Loaded(Box::new(robot.clone()));
                self.robot = robot;
                self.text = Cow::Owned(text.to_owned());
                origin.clone_into(&mut self.origin);
                self.selected = None;
                self.hovered = None;
                self.camera = None;
            }
            Err(e) => self.reject(origin, &e.to_string()),
        }
    }

    /// Loads a file read from disk or the browser (`files::ReadFile`): its bytes must be at most
    /// [`urdf::MAX_URDF_BYTES`] and UTF-8 text.
    pub fn load_file(&mut self, (name, bytes): ReadFile) {
        match bytes {
            Err(e) => self.reject(&name, &format!("it could not be read: {e}")),
            Ok(bytes) if bytes.len() > urdf::MAX_URDF_BYTES => {
                let e = UrdfError::TooLarge {
                    bytes: bytes.len(),
                    max: urdf::MAX_URDF_BYTES,
                };
                self.reject(&name, &e.to_string());
            }
            Ok(bytes) => match String::from_utf8(bytes) {
                Ok(text) => self.load_urdf_text(&text, &name),
                Err(e) => self.reject(
                    &name,
                    &format!(
                        "it is not UTF-8 text (byte {} is not), and a URDF file is XML text",
                        e.utf8_error().valid_up_to()
                    ),
                ),
            },
        }
    }

    fn reject(&mut self, origin: &str, why: &str) {
        self.status = Some((
            Notice::Error,
            format!(
                "{origin} was not loaded: {why}. The robot shown before ({}) is kept.",
                self.robot.name()
            ),
        ));
    }

    pub(super) fn set_preset(&mut self, preset: Preset) {
        *self = Self {
            source: RobotSource::Preset(preset),
            robot: preset_robot(preset),
            text: Cow::Borrowed(preset.urdf()),
            origin: bundled_path(preset),
            paste: std::mem::take(&mut self.paste),
            seed: self.seed,
            exercise: std::mem::take(&mut self.exercise),
            ..Self::default()
        };
        self.theta = self.robot.zero();
    }

    pub(super) fn state(&self) -> Option<ChainState> {
        kinematics::chain_state(&self.robot, &self.theta).ok()
    }

    pub(super) fn highlight(&self) -> Option<usize> {
        self.hovered.or(self.selected)
    }
}
