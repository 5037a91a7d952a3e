//! The URL state of `manipulability_3d`: the bodies of `to_query` / `apply_query`, and the values
//! of `show=` (which velocity ellipsoids are drawn) and `frame=` (the Jacobian shown).

use rbot_core::manipulability::JacobianFrame;

use super::{DriveDirection, LAMBDA_RANGE, Manipulability3d, SCALE_RANGE, default_pose};
use crate::Lesson;
use crate::robot_view;
use crate::space;
use crate::url_state::{
    ParamIssue, Query, format_number, read_choice, read_flag, read_number, read_param,
};

/// Which velocity ellipsoids are drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ellipsoids {
    /// The linear and the angular one.
    Both,
    /// The tool point's linear velocity ellipsoid only.
    Linear,
    /// The angular velocity ellipsoid only.
    Angular,
    /// Neither.
    None,
}

impl Ellipsoids {
    pub(super) const ALL: [Self; 4] = [Self::Both, Self::Linear, Self::Angular, Self::None];

    /// The `show=` value.
    pub fn param(self) -> &'static str {
        match self {
            Self::Both => "both",
            Self::Linear => "linear",
            Self::Angular => "angular",
            Self::None => "none",
        }
    }

    pub(super) fn label(self) -> &'static str {
        match self {
            Self::Both => "both",
            Self::Linear => "linear",
            Self::Angular => "angular",
            Self::None => "none",
        }
    }

    pub(super) fn linear(self) -> bool {
        matches!(self, Self::Both | Self::Linear)
    }

    pub(super) fn angular(self) -> bool {
        matches!(self, Self::Both | Self::Angular)
    }
}

fn frame_param(frame: JacobianFrame) -> &'static str {
    match frame {
        JacobianFrame::Space => "space",
        JacobianFrame::Body => "body",
    }
}

impl Manipulability3d {
    /// The body of [`Lesson::to_query`]: what differs from a first visit, in the order of
    /// [`Lesson::query_keys`].
    pub(super) fn query_pairs(&self) -> Vec<(String, String)> {
        let d = Self::default();
        let mut out = Vec::new();
        if self.source != d.source {
            out.push((
                robot_view::ROBOT_KEY.to_owned(),
                self.source.param().to_owned(),
            ));
        }
        let q = robot_view::joints_to_param(&self.robot, &self.theta);
        let default_q = self
            .preset()
            .map(|p| robot_view::joints_to_param(&self.robot, &default_pose(p, &self.robot)));
        if default_q.as_ref() != Some(&q) {
            out.push((robot_view::JOINTS_KEY.to_owned(), q));
        }
        if self.frame != d.frame {
            out.push(("frame".to_owned(), frame_param(self.frame).to_owned()));
        }
        let scale = format_number(self.scale, 3);
        if scale != format_number(d.scale, 3) {
            out.push(("scale".to_owned(), scale));
        }
        if self.show != d.show {
            out.push(("show".to_owned(), self.show.param().to_owned()));
        }
        if self.force {
            out.push(("force".to_owned(), "1".to_owned()));
        }
        if self.drive != d.drive {
            out.push(("drive".to_owned(), self.drive.param()));
        }
        let lambda = format_number(self.lambda, 3);
        if lambda != format_number(d.lambda, 3) {
            out.push(("lambda".to_owned(), lambda));
        }
        self.seed.push_param(&mut out);
        if let Some(c) = &self.camera {
            space::push_camera(&mut out, c, &self.home_camera());
        }
        out
    }

    /// The body of [`Lesson::apply_query`]: a first visit's state with what `query` says applied,
    /// and the parameters that were ignored, with why.
    pub(super) fn read_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        self.reset();
        let mut issues = Vec::new();
        if let Some(p) = robot_view::read_robot(query, &mut issues) {
            self.set_preset(p);
        }
        robot_view::read_joints(query, &self.robot, &mut self.theta, &mut issues);
        let frames = [JacobianFrame::Space, JacobianFrame::Body].map(|f| (frame_param(f), f));
        if let Some(f) = read_choice(query, "frame", &frames, &mut issues) {
            self.frame = f;
        }
        read_number(
            query,
            "scale",
            SCALE_RANGE,
            "ellipsoid drawing scale",
            &mut self.scale,
            &mut issues,
        );
        let shows = Ellipsoids::ALL.map(|e| (e.param(), e));
        if let Some(e) = read_choice(query, "show", &shows, &mut issues) {
            self.show = e;
        }
        read_flag(query, "force", &mut self.force, &mut issues);
        if let Some(d) = read_param(query, "drive", &mut issues, |v| {
            DriveDirection::from_param(v).ok_or_else(|| {
                "must be vx, vy, vz (move along an axis) or wx, wy, wz (turn about one), \
                 optionally with a leading -"
                    .to_owned()
            })
        }) {
            self.drive = d;
        }
        read_number(
            query,
            "lambda",
            LAMBDA_RANGE,
            "damping λ",
            &mut self.lambda,
            &mut issues,
        );
        self.seed.read_param(query, &mut issues);
        let home = self.home_camera();
        self.camera = space::read_moved_camera(query, &home, &mut issues);
        issues
    }
}
