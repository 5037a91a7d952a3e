//! The URL state: what `to_query` writes and `apply_query` reads (`query_pairs` / `read_query`),
//! part by part, and the pose parameter `x,y,z,roll,pitch,yaw` of `pose=` and `goal=`.

use std::ops::RangeInclusive;

use rbot_scene::{Camera2d, convert};

use super::{
    ANGLE_RANGE_DEG, ELBOW_POSITION_RANGE, GOAL_POSITION_RANGE, InverseKinematics, LAMBDA_RANGE,
    LENGTH_RANGE, MAX_ELBOW_SOLUTIONS, MAX_ITERATIONS, Method, Mode, TARGET_RANGE, default_goal,
    default_start,
};
use crate::robot_view;
use crate::space;
use crate::url_state::{
    ParamIssue, Query, format_list, format_number, parse_list, read_choice, read_list, read_number,
};

/// Reads a pose `x,y,z,roll,pitch,yaw`: the position within `position`, the angles within
/// [`ANGLE_RANGE_DEG`].
///
/// # Errors
/// The reason for a [`ParamIssue`].
pub fn parse_pose(value: &str, position: &RangeInclusive<f64>) -> Result<[f64; 6], String> {
    let v = parse_list(value, 6, -1e6..=1e6)
        .map_err(|e| format!("a pose x, y, z (m), roll, pitch, yaw (°): {e}"))?;
    for (i, name) in ["x", "y", "z"].iter().enumerate() {
        if !position.contains(&v[i]) {
            return Err(format!(
                "{name} = {} m is outside {} to {} m",
                format_number(v[i], 6),
                format_number(*position.start(), 3),
                format_number(*position.end(), 3)
            ));
        }
    }
    for (i, name) in ["roll", "pitch", "yaw"].iter().enumerate() {
        if !ANGLE_RANGE_DEG.contains(&v[i + 3]) {
            return Err(format!(
                "{name} = {}° is outside −180° to 180°",
                format_number(v[i + 3], 6)
            ));
        }
    }
    let mut out = [0.0; 6];
    out.copy_from_slice(&v);
    Ok(out)
}

fn pose_param(pose: &[f64; 6]) -> String {
    format_list(pose.iter().copied(), 3)
}

impl InverseKinematics {
    /// The body of `to_query`: the parameters that differ from a first visit, in a fixed order.
    pub(super) fn query_pairs(&self) -> Vec<(String, String)> {
        let d = Self::default();
        let mut out = Vec::new();
        let mut push = |k: &str, v: String| out.push((k.to_owned(), v));
        if self.mode != d.mode {
            push("mode", self.mode.param().to_owned());
        }
        let lengths = format_list(self.lengths, 3);
        if lengths != format_list(d.lengths, 3) {
            push("l", lengths);
        }
        let target = format_list(self.target, 3);
        if target != format_list(d.target, 3) {
            push("target", target);
        }
        if let Some(c) = self.view {
            // Six decimals write every f32 camera value so that it reads back unchanged.
            let values = [
                f64::from(c.center.x),
                f64::from(c.center.y),
                f64::from(c.half_extent),
            ];
            push("view", format_list(values, 6));
        }
        if pose_param(&self.pose) != pose_param(&d.pose) {
            push("pose", pose_param(&self.pose));
        }
        if self.selected != 0 {
            push("sol", (self.selected + 1).to_string());
        }
        if self.preset != d.preset {
            push(robot_view::ROBOT_KEY, self.preset.id().to_owned());
        }
        let q = robot_view::joints_to_param(&self.robot, &self.start);
        if q != robot_view::joints_to_param(&self.robot, &default_start(&self.robot)) {
            push(robot_view::JOINTS_KEY, q);
        }
        if pose_param(&self.goal) != pose_param(&default_goal(self.preset, &self.robot)) {
            push("goal", pose_param(&self.goal));
        }
        if self.method != d.method {
            push("method", self.method.param().to_owned());
        }
        if format_number(self.lambda, 6) != format_number(d.lambda, 6) {
            push("lambda", format_number(self.lambda, 6));
        }
        if self.playback.position != 0 {
            push("iter", self.playback.position.to_string());
        }
        self.seed.push_param(&mut out);
        match self.mode {
            Mode::Elbow => {
                if let Some(c) = &self.elbow_camera {
                    space::push_camera(&mut out, c, &self.elbow_home_camera());
                }
            }
            Mode::Numerical => {
                if let Some(c) = &self.numerical_camera {
                    space::push_camera(&mut out, c, &self.numerical_home_camera());
                }
            }
            Mode::Planar2r => {}
        }
        out
    }

    /// The body of `apply_query` (after the reset): applies every usable parameter of `query`.
    pub(super) fn read_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        let mut issues = Vec::new();
        if let Some(m) = read_choice(
            query,
            "mode",
            &Mode::ALL.map(|m| (m.param(), m)),
            &mut issues,
        ) {
            self.mode = m;
        }
        self.apply_planar_query(query, &mut issues);
        self.apply_elbow_query(query, &mut issues);
        self.apply_numerical_query(query, &mut issues);
        self.seed.read_param(query, &mut issues);
        match self.mode {
            Mode::Elbow => {
                let home = self.elbow_home_camera();
                self.elbow_camera = space::read_moved_camera(query, &home, &mut issues);
            }
            Mode::Numerical => {
                let home = self.numerical_home_camera();
                self.numerical_camera = space::read_moved_camera(query, &home, &mut issues);
            }
            Mode::Planar2r => {
                if let Some(v) = query.get(space::CAMERA_KEY) {
                    issues.push(ParamIssue::new(
                        space::CAMERA_KEY,
                        v,
                        "the 3D camera belongs to mode=elbow or mode=numerical; the 2R view's camera is view=",
                    ));
                }
            }
        }
        issues
    }

    fn apply_planar_query(&mut self, query: &Query, issues: &mut Vec<ParamIssue>) {
        if let Some(l) = read_list(
            query,
            "l",
            2,
            LENGTH_RANGE,
            "link lengths l1, l2 (m)",
            issues,
        ) {
            self.lengths = [l[0], l[1]];
        }
        if let Some(t) = read_list(
            query,
            "target",
            2,
            TARGET_RANGE,
            "the 2R target x, y (m)",
            issues,
        ) {
            self.target = [t[0], t[1]];
        }
        if let Some(v) = query.get("view") {
            // Centre and zoom are clamped to what the camera allows (never rejected for being big),
            // so that every link the app writes is read back.
            match parse_list(v, 3, -1e9..=1e9) {
                Ok(c) if c[2] > 0.0 => {
                    self.view = Some(Camera2d::new(convert::vec2(c[0], c[1]), convert::f(c[2])));
                }
                Ok(_) => issues.push(ParamIssue::new(
                    "view",
                    v,
                    "the half extent (third number) must be positive",
                )),
                Err(e) => issues.push(ParamIssue::new(
                    "view",
                    v,
                    format!("the 2D view's centre x, y and half extent: {e}"),
                )),
            }
        }
    }

    fn apply_elbow_query(&mut self, query: &Query, issues: &mut Vec<ParamIssue>) {
        if let Some(v) = query.get("pose") {
            match parse_pose(v, &ELBOW_POSITION_RANGE) {
                Ok(p) => self.pose = p,
                Err(e) => issues.push(ParamIssue::new("pose", v, e)),
            }
        }
        if let Some(v) = query.get("sol") {
            match v.trim().parse::<usize>() {
                Ok(k) if (1..=MAX_ELBOW_SOLUTIONS).contains(&k) => self.selected = k - 1,
                _ => issues.push(ParamIssue::new(
                    "sol",
                    v,
                    format!(
                        "the solution shown must be a whole number from 1 to {MAX_ELBOW_SOLUTIONS}"
                    ),
                )),
            }
        }
    }

    fn apply_numerical_query(&mut self, query: &Query, issues: &mut Vec<ParamIssue>) {
        if let Some(p) = robot_view::read_robot(query, issues) {
            self.set_preset(p);
        }
        robot_view::read_joints(query, &self.robot, &mut self.start, issues);
        if let Some(v) = query.get("goal") {
            match parse_pose(v, &GOAL_POSITION_RANGE) {
                Ok(p) => self.goal = p,
                Err(e) => issues.push(ParamIssue::new("goal", v, e)),
            }
        }
        let methods = [Method::NewtonRaphson, Method::DampedLeastSquares].map(|m| (m.param(), m));
        if let Some(m) = read_choice(query, "method", &methods, issues) {
            self.method = m;
        }
        read_number(
            query,
            "lambda",
            LAMBDA_RANGE,
            "the damping λ",
            &mut self.lambda,
            issues,
        );
        let last = self.last_iterate();
        if let Some(v) = query.get("iter") {
            match v.trim().parse::<usize>() {
                Ok(k) if k <= MAX_ITERATIONS => self.playback.seek(k, last),
                _ => issues.push(ParamIssue::new(
                    "iter",
                    v,
                    format!("the iterate shown must be a whole number from 0 to {MAX_ITERATIONS}"),
                )),
            }
        }
    }
}
