//! The URL state (see the module documentation for the parameters): what the lesson writes, leaving
//! defaults out, and how a link is read back, each bad value reported and ignored — with the
//! writers and readers `rigid_body_velocity` shares.

use rbot_scene::view3d::OrbitCamera;

use crate::exercise::ExerciseSeed;
use crate::space;
use crate::url_state::{
    ParamIssue, Query, format_list, format_number, read_flag, read_number, read_vec3,
};

use super::{
    DIRECTION_LIMIT, DISTANCE_RANGE, PITCH_RANGE, POINT_LIMIT, ScrewsAndTwists, THETA_RANGE_DEG,
    TIME_RANGE, WRENCH_LIMIT, home_camera,
};

/// A state's URL parameters, each written only when it differs from what the default state
/// writes (links leave defaults out), ending with `seed=` and `cam=`.
#[derive(Default)]
pub(crate) struct ChangedParams(Vec<(String, String)>);

impl ChangedParams {
    /// Appends `key=now` unless `now` is `default`.
    pub(crate) fn text(&mut self, key: &str, now: String, default: &str) {
        if now != default {
            self.0.push((key.to_owned(), now));
        }
    }

    /// A number, with at most four decimals.
    pub(crate) fn number(&mut self, key: &str, now: f64, default: f64) {
        self.text(key, format_number(now, 4), &format_number(default, 4));
    }

    /// Three coordinates, `x,y,z` with at most four decimals.
    pub(crate) fn vec3(&mut self, key: &str, now: &[f64; 3], default: &[f64; 3]) {
        let list = |v: &[f64; 3]| format_list(v.iter().copied(), 4);
        self.text(key, list(now), &list(default));
    }

    /// The pairs, after `seed=` unless it is the default and `cam=` only when the camera has moved
    /// from `home`.
    pub(crate) fn finish(
        mut self,
        seed: ExerciseSeed,
        camera: &OrbitCamera,
        home: &OrbitCamera,
    ) -> Vec<(String, String)> {
        seed.push_param(&mut self.0);
        space::push_camera(&mut self.0, camera, home);
        self.0
    }
}

/// Reads `seed=` and `cam=` into `seed` and `camera`; a bad value is an issue and ignored.
pub(crate) fn read_seed_and_camera(
    query: &Query,
    seed: &mut ExerciseSeed,
    camera: &mut OrbitCamera,
    issues: &mut Vec<ParamIssue>,
) {
    seed.read_param(query, issues);
    if let Some(c) = space::read_camera(query, issues) {
        *camera = c;
    }
}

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
            &u8::from(d.infinite).to_string(),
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
