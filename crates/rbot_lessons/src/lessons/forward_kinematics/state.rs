//! The URL state of the lesson: the robot and its joint values, the product form, how many factors
//! are applied, the ghost arm and the homework-8 point, the seed and the camera.

use super::ForwardKinematics;
use super::model::Form;
use crate::Lesson;
use crate::robot_view;
use crate::space;
use crate::url_state::{ParamIssue, Query, read_choice, read_flag};

impl ForwardKinematics {
    /// The URL state: what differs from a first visit, in the order of [`Lesson::query_keys`] (the
    /// body of [`Lesson::to_query`]).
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
        if q != robot_view::joints_to_param(&self.robot, &robot_view::bent_pose(&self.robot)) {
            out.push((robot_view::JOINTS_KEY.to_owned(), q));
        }
        if self.form != d.form {
            out.push(("form".to_owned(), self.form.param().to_owned()));
        }
        if let Some(k) = self.step.filter(|&k| k < self.robot.dof()) {
            out.push(("step".to_owned(), k.to_string()));
        }
        if self.show_home {
            out.push(("home".to_owned(), "1".to_owned()));
        }
        if self.show_hw8 {
            out.push(("hw8".to_owned(), "1".to_owned()));
        }
        self.seed.push_param(&mut out);
        if let Some(c) = &self.camera {
            space::push_camera(&mut out, c, &self.home_camera());
        }
        out
    }

    /// Resets the lesson, then applies `query` (the body of [`Lesson::apply_query`]).
    pub(super) fn read_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        self.reset();
        let mut issues = Vec::new();
        if let Some(p) = robot_view::read_robot(query, &mut issues) {
            self.set_preset(p);
        }
        robot_view::read_joints(query, &self.robot, &mut self.theta, &mut issues);
        let forms = [Form::Space, Form::Body].map(|f| (f.param(), f));
        if let Some(f) = read_choice(query, "form", &forms, &mut issues) {
            self.form = f;
        }
        if let Some(v) = query.get("step") {
            let n = self.robot.dof();
            match v.trim().parse::<usize>() {
                Ok(k) if k <= n => self.step = if k == n { None } else { Some(k) },
                _ => issues.push(ParamIssue::new(
                    "step",
                    v,
                    format!("the number of factors must be 0 to {n}"),
                )),
            }
        }
        read_flag(query, "home", &mut self.show_home, &mut issues);
        read_flag(query, "hw8", &mut self.show_hw8, &mut issues);
        self.seed.read_param(query, &mut issues);
        let home = self.home_camera();
        self.camera = space::read_moved_camera(query, &home, &mut issues);
        issues
    }
}
