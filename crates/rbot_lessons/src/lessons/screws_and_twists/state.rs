//! The URL state (see the module documentation for the parameters): what the lesson writes, leaving
//! defaults out, and how a link is read back, each bad value reported and ignored.

use crate::url_state::{
    ChangedParams, ParamIssue, Query, read_flag, read_number, read_seed_and_camera, read_vec3,
};

use super::{
    DIRECTION_LIMIT, DISTANCE_RANGE, PITCH_RANGE, POINT_LIMIT, ScrewsAndTwists, THETA_RANGE_DEG,
    TIME_RANGE, WRENCH_LIMIT, home_camera,
};

impl ScrewsAndTwists {
    /// The body of `Lesson::to_query`: the axis, pitch, magnitude, time,
    /// wrench, seed and camera, each only when it differs from the default.
    pub(super) fn query_pairs(&self) -> Vec<(String, String)> {
        let d = Self::default();
        let mut out = ChangedParams::default();
        out.vec3("q", &self.q, &d.q);
        out.vec3("s", &self.s, &d.s);
        out.number("h", self.h, d.h);
        out.text(
            "inf",
            u8::from(self.infinite).to_string(),
            u8::from(d.infinite).to_string(),
        );
        out.number("theta", self.theta_deg, d.theta_deg);
        out.number("d", self.distance, d.distance);
        out.number("t", self.clock.t, d.clock.t);
        out.vec3("m", &self.moment, &d.moment);
        out.vec3("f", &self.force, &d.force);
        out.finish(self.seed, &self.camera, &home_camera())
    }

    /// The body of `Lesson::apply_query` after the reset: reads the axis, the wrench, the pitch,
    /// the magnitudes and the time, then the flag, seed and camera; a bad value is an issue and
    /// ignored.
    pub(super) fn read_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        let mut issues = Vec::new();
        read_vec3(
            query,
            "q",
            -POINT_LIMIT..=POINT_LIMIT,
            "point on the axis (m)",
            &mut self.q,
            &mut issues,
        );
        read_vec3(
            query,
            "s",
            -DIRECTION_LIMIT..=DIRECTION_LIMIT,
            "axis direction",
            &mut self.s,
            &mut issues,
        );
        read_vec3(
            query,
            "m",
            -WRENCH_LIMIT..=WRENCH_LIMIT,
            "moment of the wrench (N·m)",
            &mut self.moment,
            &mut issues,
        );
        read_vec3(
            query,
            "f",
            -WRENCH_LIMIT..=WRENCH_LIMIT,
            "force of the wrench (N)",
            &mut self.force,
            &mut issues,
        );
        read_number(
            query,
            "h",
            PITCH_RANGE,
            "pitch (m/rad)",
            &mut self.h,
            &mut issues,
        );
        read_number(
            query,
            "theta",
            THETA_RANGE_DEG,
            "angle (degrees)",
            &mut self.theta_deg,
            &mut issues,
        );
        read_number(
            query,
            "d",
            DISTANCE_RANGE,
            "distance (m)",
            &mut self.distance,
            &mut issues,
        );
        read_number(
            query,
            "t",
            TIME_RANGE,
            "animation time",
            &mut self.clock.t,
            &mut issues,
        );
        read_flag(query, "inf", &mut self.infinite, &mut issues);
        read_seed_and_camera(query, &mut self.seed, &mut self.camera, &mut issues);
        issues
    }
}
