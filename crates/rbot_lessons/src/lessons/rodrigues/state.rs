//! The URL state: `to_query` / `apply_query` of the lesson as `query_pairs` / `read_query`.

use super::{
    ANGLE_RANGE_DEG, AXIS_LIMIT, DEFAULT_AXIS, DEFAULT_TERMS, DEFAULT_THETA_DEG, MAX_TERMS,
    home_camera,
};
use crate::Lesson;
use crate::space;
use crate::url_state::{ParamIssue, Query, format_list, format_number, read_number, read_vec3};

impl super::Rodrigues {
    pub(super) fn query_pairs(&self) -> Vec<(String, String)> {
        let mut out = Vec::new();
        let axis = format_list(self.axis, 4);
        if axis != format_list(DEFAULT_AXIS, 4) {
            out.push(("axis".to_owned(), axis));
        }
        let theta = format_number(self.theta_deg, 4);
        if theta != format_number(DEFAULT_THETA_DEG, 4) {
            out.push(("theta".to_owned(), theta));
        }
        if self.terms != DEFAULT_TERMS {
            out.push(("n".to_owned(), self.terms.to_string()));
        }
        self.seed.push_param(&mut out);
        space::push_camera(&mut out, &self.camera, &home_camera());
        out
    }

    pub(super) fn read_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        self.reset();
        let mut issues = Vec::new();
        read_vec3(
            query,
            "axis",
            -AXIS_LIMIT..=AXIS_LIMIT,
            "axis x, y, z",
            &mut self.axis,
            &mut issues,
        );
        read_number(
            query,
            "theta",
            ANGLE_RANGE_DEG,
            "angle (degrees)",
            &mut self.theta_deg,
            &mut issues,
        );
        if let Some(v) = query.get("n") {
            match v.trim().parse::<usize>() {
                Ok(n) if n <= MAX_TERMS => self.terms = n,
                _ => issues.push(ParamIssue::new(
                    "n",
                    v,
                    format!(
                        "the number of series terms must be a whole number from 0 to {MAX_TERMS}"
                    ),
                )),
            }
        }
        self.seed.read_param(query, &mut issues);
        if let Some(c) = space::read_camera(query, &mut issues) {
            self.camera = c;
        }
        issues
    }
}
