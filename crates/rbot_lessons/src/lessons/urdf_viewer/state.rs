//! The URL state: what `to_query` writes and `apply_query` reads (`query_pairs` / `read_query`):
//! `robot=`, `q=`, `sel=`, `seed=` and `cam=`; a state with a loaded file writes only `robot=urdf`
//! and `seed=`.

use super::{DEFAULT_PRESET, SELECTED_KEY, UrdfViewer};
use crate::robot_view::{self, RobotSource};
use crate::space;
use crate::url_state::{ParamIssue, Query};

impl UrdfViewer {
    /// The body of `to_query`: the parameters that differ from a first visit, in a fixed order.
    pub(super) fn query_pairs(&self) -> Vec<(String, String)> {
        let mut out = Vec::new();
        let loaded = matches!(self.source, RobotSource::Loaded(_));
        if self.source != RobotSource::Preset(DEFAULT_PRESET) {
            out.push((
                robot_view::ROBOT_KEY.to_owned(),
                self.source.param().to_owned(),
            ));
        }
        if !loaded {
            let q = robot_view::joints_to_param(&self.robot, &self.theta);
            if q != robot_view::joints_to_param(&self.robot, &self.robot.zero()) {
                out.push((robot_view::JOINTS_KEY.to_owned(), q));
            }
            if let Some(i) = self.selected {
                out.push((SELECTED_KEY.to_owned(), (i + 1).to_string()));
            }
        }
        self.seed.push_param(&mut out);
        if !loaded && let Some(c) = &self.camera {
            space::push_camera(&mut out, c, &self.home_camera());
        }
        out
    }

    /// The body of `apply_query` (after the reset): applies every usable parameter of `query`.
    pub(super) fn read_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        let mut issues = Vec::new();
        if let Some(p) = robot_view::read_robot(query, &mut issues) {
            self.set_preset(p);
        }
        robot_view::read_joints(query, &self.robot, &mut self.theta, &mut issues);
        if let Some(v) = query.get(SELECTED_KEY) {
            let n = self.robot.dof();
            match v.trim().parse::<usize>() {
                Ok(k) if (1..=n).contains(&k) => self.selected = Some(k - 1),
                _ => issues.push(ParamIssue::new(
                    SELECTED_KEY,
                    v,
                    format!(
                        "the selected joint must be a whole number from 1 to {n} ({} has {n} movable joints)",
                        self.robot.name()
                    ),
                )),
            }
        }
        self.seed.read_param(query, &mut issues);
        let home = self.home_camera();
        self.camera = space::read_moved_camera(query, &home, &mut issues);
        issues
    }
}
