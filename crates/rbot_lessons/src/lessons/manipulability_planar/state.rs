//! The URL state of `manipulability_planar`: the bodies of `to_query` / `apply_query`, and the
//! values of `ellipse=` (which ellipses are drawn at the tip).

use rbot_scene::{Camera2d, convert};

use super::{ANGLE_RANGE_DEG, FORCE_SCALE_RANGE, LENGTH_RANGE, ManipulabilityPlanar, Robot};
use crate::Lesson;
use crate::url_state::{
    ParamIssue, Query, angles_to_param, format_list, format_number, parse_list, parse_number,
    read_angles_deg, read_choice, read_flag, read_list, read_param,
};

/// Which ellipse(s) to draw at the tip.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EllipseMode {
    /// The velocity ellipse only.
    Velocity,
    /// The force ellipse only.
    Force,
    /// Both.
    Both,
    /// Neither.
    None,
}

impl EllipseMode {
    pub(super) const ALL: [Self; 4] = [Self::Velocity, Self::Force, Self::Both, Self::None];

    fn slug(self) -> &'static str {
        match self {
            Self::Velocity => "velocity",
            Self::Force => "force",
            Self::Both => "both",
            Self::None => "none",
        }
    }

    pub(super) fn label(self) -> &'static str {
        match self {
            Self::Velocity => "Velocity",
            Self::Force => "Force",
            Self::Both => "Both",
            Self::None => "None",
        }
    }

    pub(super) fn velocity(self) -> bool {
        matches!(self, Self::Velocity | Self::Both)
    }

    pub(super) fn force(self) -> bool {
        matches!(self, Self::Force | Self::Both)
    }
}

impl ManipulabilityPlanar {
    /// The body of [`Lesson::to_query`]: the robot, its link lengths and joint angles always,
    /// the rest when it differs from a first visit, in the order of [`Lesson::query_keys`].
    pub(super) fn query_pairs(&self) -> Vec<(String, String)> {
        let defaults = Self::default();
        let mut out = vec![
            ("robot".to_owned(), self.robot.slug().to_owned()),
            (
                "l".to_owned(),
                format_list(self.lengths().iter().copied(), 4),
            ),
            ("q".to_owned(), angles_to_param(self.joint_angles_rad(), 4)),
        ];
        if self.ellipse != defaults.ellipse {
            out.push(("ellipse".to_owned(), self.ellipse.slug().to_owned()));
        }
        let force_scale = format_number(self.force_scale, 4);
        if force_scale != format_number(defaults.force_scale, 4) {
            out.push(("fscale".to_owned(), force_scale));
        }
        if self.sweep_joint != defaults.sweep_joint {
            out.push(("sweep".to_owned(), (self.sweep_joint + 1).to_string()));
        }
        if self.show_workspace != defaults.show_workspace {
            out.push((
                "workspace".to_owned(),
                u8::from(self.show_workspace).to_string(),
            ));
        }
        if let Some(c) = self.camera {
            out.push((
                "view".to_owned(),
                format_list(
                    [
                        f64::from(c.center.x),
                        f64::from(c.center.y),
                        f64::from(c.half_extent),
                    ],
                    // Six decimals write every f32 camera value so that it reads back unchanged.
                    6,
                ),
            ));
        }
        out
    }

    /// The body of [`Lesson::apply_query`]: a first visit's state with what `query` says applied,
    /// and the parameters that were ignored, with why.
    pub(super) fn read_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        self.reset();
        let mut issues = Vec::new();
        if let Some(v) = query.get("robot") {
            match Robot::from_slug(v) {
                Some(r) => self.robot = r,
                None => issues.push(ParamIssue::new("robot", v, "the robot must be 2r or 3r")),
            }
        }
        let dof = self.robot.dof();
        if let Some(l) = read_list(
            query,
            "l",
            dof,
            LENGTH_RANGE,
            "link lengths (m)",
            &mut issues,
        ) {
            self.arm_mut().lengths = l;
        }
        if let Some(q) = read_angles_deg(
            query,
            "q",
            dof,
            ANGLE_RANGE_DEG,
            "joint angles (degrees)",
            &mut issues,
        ) {
            self.set_joint_angles_rad(&q);
        }
        let modes = EllipseMode::ALL.map(|m| (m.slug(), m));
        if let Some(m) = read_choice(query, "ellipse", &modes, &mut issues) {
            self.ellipse = m;
        }
        if let Some(s) = read_param(query, "fscale", &mut issues, |v| {
            parse_number(v, FORCE_SCALE_RANGE)
        }) {
            self.force_scale = s;
        }
        if let Some(v) = query.get("sweep") {
            match v.parse::<usize>() {
                Ok(j) if (1..=dof).contains(&j) => self.sweep_joint = j - 1,
                _ => issues.push(ParamIssue::new(
                    "sweep",
                    v,
                    format!("must be a joint number from 1 to {dof}"),
                )),
            }
        }
        read_flag(query, "workspace", &mut self.show_workspace, &mut issues);
        if let Some(v) = query.get("view") {
            // Centre and zoom are clamped to what the camera allows (never rejected for being big),
            // so that every link the app writes is read back.
            match parse_list(v, 3, f64::MIN..=f64::MAX) {
                Ok(c) if c[2] > 0.0 => {
                    self.camera = Some(Camera2d::new(convert::vec2(c[0], c[1]), convert::f(c[2])));
                }
                Ok(_) => issues.push(ParamIssue::new(
                    "view",
                    v,
                    "the half extent (third number) must be positive",
                )),
                Err(e) => issues.push(ParamIssue::new(
                    "view",
                    v,
                    format!("view centre x, y and half extent: {e}"),
                )),
            }
        }
        issues
    }
}
