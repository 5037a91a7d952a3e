//! The URL state of the lesson: what `to_query` writes and `apply_query` reads, the points and axes
//! as three numbers each, and the parameters that belong to one mode only (reported, not dropped,
//! when another mode is shown).

use super::model::round3;
use super::{
    ANGLE_LIMIT_DEG, AXIS_LIMIT, DELTA_RANGE, Mode, POINT_LIMIT, PadenKahan, STEPS, TARGET_LIMIT,
};
use crate::Lesson;
use crate::space;
use crate::url_state::{
    ChangedParams, ParamIssue, Query, format_list, format_number, read_choice, read_param,
};

fn vec_param(v: &[f64; 3]) -> String {
    format_list(v.iter().copied(), 3)
}

fn parse_vec3(value: &str, limit: f64, what: &str) -> Result<[f64; 3], String> {
    let v = crate::url_state::parse_list(value, 3, -limit..=limit)
        .map_err(|e| format!("{what}: {e}"))?;
    Ok([v[0], v[1], v[2]])
}

/// Reads a key that belongs only to some modes: applied when `applies`, else reported.
fn read_for_mode<T>(
    query: &Query,
    key: &str,
    applies: bool,
    belongs: &str,
    issues: &mut Vec<ParamIssue>,
    parse: impl FnOnce(&str) -> Result<T, String>,
) -> Option<T> {
    if applies {
        read_param(query, key, issues, parse)
    } else {
        if let Some(v) = query.get(key) {
            issues.push(ParamIssue::new(
                key,
                v,
                format!("{key}= belongs to {belongs}; it is not used by the sub= shown"),
            ));
        }
        None
    }
}

impl PadenKahan {
    /// Reads `p`, `q`, `w`, `w1`, `w2` and `delta` for the subproblem shown (reported otherwise).
    fn read_subproblem_params(&mut self, query: &Query, issues: &mut Vec<ParamIssue>) {
        let index = self.mode.input_index();
        let sub = index.is_some();
        let subs = "the subproblems (sub=1, 2 or 3)";
        let point = |what: &'static str| move |v: &str| parse_vec3(v, POINT_LIMIT, what);
        let axis = |what: &'static str| move |v: &str| parse_vec3(v, AXIS_LIMIT, what);
        let k = index.unwrap_or(0);
        if let Some(p) = read_for_mode(query, "p", sub, subs, issues, point("point p (m)")) {
            self.inputs[k].p = p;
        }
        if let Some(q) = read_for_mode(query, "q", sub, subs, issues, point("point q (m)")) {
            self.inputs[k].q = q;
        }
        let one_axis = matches!(self.mode, Mode::One | Mode::Three);
        let two = self.mode == Mode::Two;
        if let Some(w) = read_for_mode(
            query,
            "w",
            one_axis,
            "subproblems 1 and 3 (subproblem 2 uses w1 and w2)",
            issues,
            axis("axis direction ω"),
        ) {
            self.inputs[k].axis1 = w;
        }
        if let Some(w) = read_for_mode(
            query,
            "w1",
            two,
            "subproblem 2 (sub=2)",
            issues,
            axis("first axis ω₁"),
        ) {
            self.inputs[1].axis1 = w;
        }
        if let Some(w) = read_for_mode(
            query,
            "w2",
            two,
            "subproblem 2 (sub=2)",
            issues,
            axis("second axis ω₂"),
        ) {
            self.inputs[1].axis2 = w;
        }
        if let Some(x) = read_for_mode(
            query,
            "delta",
            self.mode == Mode::Three,
            "subproblem 3 (sub=3)",
            issues,
            |v| {
                crate::url_state::parse_number(v, DELTA_RANGE)
                    .map_err(|e| format!("distance δ (m): {e}"))
            },
        ) {
            self.inputs[2].delta = x;
        }
    }

    /// Reads `target`, `rpy`, `step` and `branch` for the elbow section (reported otherwise).
    fn read_elbow_params(&mut self, query: &Query, issues: &mut Vec<ParamIssue>) {
        let elbow = self.mode == Mode::Elbow;
        let elbow_only = "the elbow manipulator (sub=elbow)";
        if let Some(t) = read_for_mode(query, "target", elbow, elbow_only, issues, |v| {
            parse_vec3(v, TARGET_LIMIT, "target position (m)")
        }) {
            self.target = t;
        }
        if let Some(t) = read_for_mode(query, "rpy", elbow, elbow_only, issues, |v| {
            parse_vec3(v, ANGLE_LIMIT_DEG, "roll, pitch, yaw (degrees)")
        }) {
            self.rpy_deg = t;
        }
        let walk = self.walk();
        if let Some(s) = read_for_mode(query, "step", elbow, elbow_only, issues, |v| {
            let last = walk.last_step;
            match v.trim().parse::<usize>() {
                Ok(s) if (1..=last).contains(&s) => Ok(s),
                _ if last < STEPS => Err(format!(
                    "the step must be 1 to {last}: this target is unreachable and the walk-through stops \
                     at step {last}"
                )),
                _ => Err(format!("the step must be 1 to {STEPS}")),
            }
        }) {
            self.step = s;
        }
        if let Some(b) = read_for_mode(query, "branch", elbow, elbow_only, issues, |v| {
            let n = walk.solutions();
            match v.trim().parse::<usize>() {
                Ok(b) if (1..=n.max(1)).contains(&b) => Ok(b - 1),
                _ if n == 0 => {
                    Err("this target has no solution; only branch=1 is possible".to_owned())
                }
                _ => Err(format!(
                    "the solution must be 1 to {n} (this target has {n} solutions)"
                )),
            }
        }) {
            self.branch = b;
        }
    }

    /// The URL state: `sub=` and the parameters of the mode shown that differ from their defaults, the
    /// seed and the camera (the body of [`Lesson::to_query`]).
    pub(super) fn query_pairs(&self) -> Vec<(String, String)> {
        let d = Self::default();
        let mut out = ChangedParams::default();
        out.text("sub", self.mode.param().to_owned(), d.mode.param());
        if let Some(k) = self.mode.input_index() {
            let (now, def) = (&self.inputs[k], &d.inputs[k]);
            out.text("p", vec_param(&now.p), vec_param(&def.p));
            out.text("q", vec_param(&now.q), vec_param(&def.q));
            if self.mode == Mode::Two {
                out.text("w1", vec_param(&now.axis1), vec_param(&def.axis1));
                out.text("w2", vec_param(&now.axis2), vec_param(&def.axis2));
            } else {
                out.text("w", vec_param(&now.axis1), vec_param(&def.axis1));
            }
            if self.mode == Mode::Three {
                out.text(
                    "delta",
                    format_number(now.delta, 3),
                    format_number(def.delta, 3),
                );
            }
        } else {
            out.text("target", vec_param(&self.target), vec_param(&d.target));
            out.text("rpy", vec_param(&self.rpy_deg), vec_param(&d.rpy_deg));
            // The walk is computed for the target as written (rounded), which is what a link reads.
            let mut written = self.clone();
            written.target = self.target.map(round3);
            written.rpy_deg = self.rpy_deg.map(round3);
            let walk = written.walk();
            out.text("step", written.step_within(&walk).to_string(), "1");
            out.text(
                "branch",
                (written.branch_within(&walk) + 1).to_string(),
                "1",
            );
        }
        out.seed(self.seed);
        if let Some(c) = &self.camera {
            out.camera(c, &self.home_camera());
        }
        out.into_pairs()
    }

    /// Resets the lesson, then applies `query` (the body of [`Lesson::apply_query`]).
    pub(super) fn read_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        self.reset();
        let mut issues = Vec::new();
        if let Some(m) = read_choice(
            query,
            "sub",
            &Mode::ALL.map(|m| (m.param(), m)),
            &mut issues,
        ) {
            self.mode = m;
        }
        self.read_subproblem_params(query, &mut issues);
        self.read_elbow_params(query, &mut issues);
        self.seed.read_param(query, &mut issues);
        let home = self.home_camera();
        self.camera = space::read_moved_camera(query, &home, &mut issues);
        issues
    }
}
