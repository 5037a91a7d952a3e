//! The resolved-rate drive of `manipulability_3d` ("Drive the tool", homework 17): the commanded
//! tool motion ([`DriveDirection`]), its integration `θ ← θ + h J⁺V` in steps of
//! [`DRIVE_SUBSTEP`](super::DRIVE_SUBSTEP) with the automatic stops (a joint too fast, the twist
//! no longer produced, a joint at the end of its range, the time limit), and the joint speeds it
//! records ([`DriveSample`]). It is an open-ended simulation, not the replay of a finished run: its
//! end is not known until it stops.

use nalgebra::{DVector, Matrix4, Matrix6xX, Vector3, Vector6};
use rbot_core::kinematics;
use rbot_core::manipulability::{JacobianFrame, ResolvedRate, resolved_rate};
use rbot_core::robot::{JointKind, Robot, prismatic_screw, revolute_screw};
use rbot_core::se3;

use super::{
    ANGULAR_SPEED, LINEAR_SPEED, MAX_DRIVE_TIME, MAX_JOINT_SPEED, Manipulability3d, STALL_FRACTION,
};
use crate::format;
use crate::widgets::Notice;

/// A commanded tool motion: a linear velocity ([`LINEAR_SPEED`]) along, or an angular velocity
/// ([`ANGULAR_SPEED`]) about, one coordinate axis through the tool point. The axes are those of the
/// space frame `{s}` when the space Jacobian is used and of the tool frame `{b}` with the body one.
/// The default is `+vx`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct DriveDirection {
    /// `true` for a rotation, `false` for a translation.
    pub angular: bool,
    /// The axis: 0, 1, 2 for x, y, z.
    pub axis: usize,
    /// Along the negative axis.
    pub negative: bool,
}

impl DriveDirection {
    /// All twelve directions: `+vx, −vx, +vy, …, −ωz`.
    pub fn all() -> Vec<Self> {
        let mut out = Vec::with_capacity(12);
        for angular in [false, true] {
            for axis in 0..3 {
                for negative in [false, true] {
                    out.push(Self {
                        angular,
                        axis,
                        negative,
                    });
                }
            }
        }
        out
    }

    /// The `drive=` value: `vx`, `-vx`, …, `wz`, `-wz`.
    pub fn param(self) -> String {
        format!(
            "{}{}{}",
            if self.negative { "-" } else { "" },
            if self.angular { "w" } else { "v" },
            ["x", "y", "z"][self.axis.min(2)]
        )
    }

    /// Reads a `drive=` value (see [`Self::param`]); a leading `+` is accepted.
    pub fn from_param(s: &str) -> Option<Self> {
        let s = s.trim();
        let (negative, rest) = match s.strip_prefix('-') {
            Some(r) => (true, r),
            None => (false, s.strip_prefix('+').unwrap_or(s)),
        };
        let mut chars = rest.chars();
        let angular = match chars.next()? {
            'v' => false,
            'w' => true,
            _ => return None,
        };
        let axis = match chars.next()? {
            'x' => 0,
            'y' => 1,
            'z' => 2,
            _ => return None,
        };
        if chars.next().is_some() {
            return None;
        }
        Some(Self {
            angular,
            axis,
            negative,
        })
    }

    /// The button text: `+vx`, `−ωz`.
    pub fn label(self) -> String {
        format!(
            "{}{}{}",
            if self.negative { "−" } else { "+" },
            if self.angular { "ω" } else { "v" },
            ["x", "y", "z"][self.axis.min(2)]
        )
    }

    /// The commanded twist `V = [ω; v]` in the coordinates of `frame`, for the tool pose `tool`: a
    /// translation `[0; e]` times [`LINEAR_SPEED`], or a rotation about the axis `e` through the tool
    /// point times [`ANGULAR_SPEED`] — in the space frame that is the screw `[e; −e × p]` through the
    /// tool position `p`, in the body frame `[e; 0]` (the tool frame's origin is the tool point).
    pub fn twist(self, frame: JacobianFrame, tool: &Matrix4<f64>) -> Vector6<f64> {
        let mut e = Vector3::zeros();
        e[self.axis.min(2)] = if self.negative { -1.0 } else { 1.0 };
        if !self.angular {
            return prismatic_screw(&e) * LINEAR_SPEED;
        }
        let centre = match frame {
            JacobianFrame::Space => se3::parts(tool).1,
            JacobianFrame::Body => Vector3::zeros(),
        };
        revolute_screw(&e, &centre) * ANGULAR_SPEED
    }
}

/// One recorded step of the drive.
#[derive(Clone, Debug, PartialEq)]
pub struct DriveSample {
    /// Drive time, s.
    pub time: f64,
    /// `|dθᵢ/dt|` of each joint (rad/s; m/s for a prismatic joint).
    pub speeds: Vec<f64>,
    /// `max |dθᵢ/dt|`.
    pub max: f64,
}

impl Manipulability3d {
    /// `true` while the drive is playing.
    pub fn is_playing(&self) -> bool {
        self.playing
    }

    /// Starts (or continues) the drive; after an automatic stop a new run starts with a fresh plot.
    pub fn play(&mut self) {
        if self.drive_notice.take().is_some() {
            self.clear_drive();
        }
        self.playing = true;
    }

    /// Pauses the drive.
    pub fn pause(&mut self) {
        self.playing = false;
    }

    /// The joint speeds recorded by the drive, oldest first.
    pub fn drive_history(&self) -> &[DriveSample] {
        &self.history
    }

    /// Why the drive stopped by itself, if it did.
    pub fn drive_message(&self) -> Option<&str> {
        self.drive_notice.as_ref().map(|(_, m)| m.as_str())
    }

    /// The joint rates `dθ/dt = J⁺V` (damped by λ) that the drive would use at the current pose.
    ///
    /// # Errors
    /// As [`Self::report`].
    pub fn drive_rates(&self) -> Result<ResolvedRate, String> {
        let (j, twist) = self.drive_problem()?;
        Ok(resolved_rate(&j, &twist, self.lambda))
    }

    fn drive_problem(&self) -> Result<(Matrix6xX<f64>, Vector6<f64>), String> {
        let j = match self.frame {
            JacobianFrame::Space => kinematics::jacobian_space(&self.robot, &self.theta),
            JacobianFrame::Body => kinematics::jacobian_body(&self.robot, &self.theta),
        }
        .map_err(|e| e.to_string())?;
        let tool = kinematics::fk_space(&self.robot, &self.theta).map_err(|e| e.to_string())?;
        Ok((j, self.drive.twist(self.frame, &tool)))
    }

    pub(super) fn clear_drive(&mut self) {
        self.history.clear();
        self.drive_time = 0.0;
        self.drive_notice = None;
    }

    fn stop(&mut self, kind: Notice, message: String) {
        self.playing = false;
        self.drive_notice = Some((kind, message));
    }

    /// One integration step of `h` seconds: `θ ← θ + h J⁺V`, clamped to the slider ranges.
    pub(super) fn drive_substep(&mut self, h: f64) {
        let (j, twist) = match self.drive_problem() {
            Ok(problem) => problem,
            Err(e) => {
                self.stop(Notice::Error, format!("Stopped: {e}."));
                return;
            }
        };
        let rates = resolved_rate(&j, &twist, self.lambda);
        if !rates.max_joint_speed.is_finite() {
            self.stop(
                Notice::Error,
                "Stopped: the joint rates are not finite numbers.".to_owned(),
            );
            return;
        }
        self.history.push(DriveSample {
            time: self.drive_time,
            speeds: rates.theta_dot.iter().map(|x| x.abs()).collect(),
            max: rates.max_joint_speed,
        });
        if rates.max_joint_speed > MAX_JOINT_SPEED {
            let joint = rates.theta_dot.iamax();
            self.stop(
                Notice::Warning,
                format!(
                    "Stopped at t = {} s: joint {} would have to turn at {} (the bound is {}). The arm \
                     is at or near a singularity, where J⁺ divides by a vanishing singular value. \
                     Raise λ to trade accuracy for bounded speeds.",
                    format::fixed(self.drive_time, 2).trim(),
                    joint + 1,
                    speed_text(&self.robot, joint, rates.max_joint_speed),
                    speed_text(&self.robot, joint, MAX_JOINT_SPEED)
                ),
            );
            return;
        }
        let asked = twist.norm();
        if rates.residual.norm() >= STALL_FRACTION * asked {
            self.stop(
                Notice::Warning,
                format!(
                    "Stopped at t = {} s: {}% of the commanded twist is not produced — the tool no \
                     longer moves as asked ({}).",
                    format::fixed(self.drive_time, 2).trim(),
                    format::fixed(100.0 * rates.residual.norm() / asked, 0).trim(),
                    if self.robot.dof() < 6 {
                        "an arm with fewer than six joints cannot move its tool in every direction"
                    } else {
                        "the arm has reached a singularity"
                    }
                ),
            );
            return;
        }
        let next = &self.theta + &rates.theta_dot * h;
        for i in 0..next.len() {
            let (lo, hi) = self.robot.slider_range(i);
            if !(lo..=hi).contains(&next[i]) {
                self.theta = DVector::from_iterator(
                    next.len(),
                    next.iter().enumerate().map(|(k, &x)| {
                        let (lo, hi) = self.robot.slider_range(k);
                        x.clamp(lo, hi)
                    }),
                );
                self.stop(
                    Notice::Warning,
                    format!(
                        "Stopped at t = {} s: joint {} ({}) reached the end of its range.",
                        format::fixed(self.drive_time, 2).trim(),
                        i + 1,
                        self.robot.joints()[i].name
                    ),
                );
                return;
            }
        }
        self.theta = next;
        self.drive_time += h;
        if self.drive_time >= MAX_DRIVE_TIME - 1e-9 {
            self.stop(
                Notice::Info,
                format!("Stopped after {MAX_DRIVE_TIME} s of driving."),
            );
        }
    }
}

/// A speed with its unit for joint `i`.
fn speed_text(robot: &Robot, i: usize, speed: f64) -> String {
    let unit = match robot.joints().get(i).map(|j| j.kind) {
        Some(JointKind::Prismatic) => "m/s",
        _ => "rad/s",
    };
    format!("{} {unit}", format::number(speed, 3))
}
