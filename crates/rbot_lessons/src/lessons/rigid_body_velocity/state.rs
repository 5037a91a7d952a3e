//! The URL state (see the module documentation for the parameters): what the lesson writes, leaving
//! defaults out, and how a link is read back, each bad value reported and ignored.

use crate::url_state::{
    ChangedParams, ParamIssue, Query, read_choice, read_number, read_seed_and_camera, read_vec3,
};

use super::{
    ANGLE_RANGE_DEG, AXIS_LIMIT, POSITION_LIMIT, RigidBodyVelocity, TIME_RANGE, TWIST_LIMIT,
    TwistFrame, home_camera,
};

impl TwistFrame {
    /// The `frame=` value.
    fn slug(self) -> &'static str {
        match self {
            Self::Body => "body",
            Self::Space => "space",
        }
    }
}

impl RigidBodyVelocity {
    /// The body of `Lesson::to_query`: the frame, twist, start pose, time,
    /// picked point, seed and camera, each only when it differs from the default.
    pub(super) fn query_pairs(&self) -> Vec<(String, String)> {
        let d = Self::default();
        let mut out = ChangedParams::default();
        out.text("frame", self.frame.slug().to_owned(), d.frame.slug());
        out.vec3("w", &self.omega, &d.omega);
        out.vec3("v", &self.vel, &d.vel);
        out.vec3("axis", &self.axis, &d.axis);
        out.number("angle", self.angle_deg, d.angle_deg);
        out.vec3("p0", &self.p0, &d.p0);
        out.number("t", self.clock.t, d.clock.t);
        out.vec3("pt", &self.point, &d.point);
        out.finish(self.seed, &self.camera, &home_camera())
    }

    /// The body of `Lesson::apply_query` after the reset: reads the frame, the vectors, the angle
    /// and the time, then the seed and camera; a bad value is an issue and ignored.
    pub(super) fn read_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        let mut issues = Vec::new();
        let frames = [TwistFrame::Body, TwistFrame::Space].map(|f| (f.slug(), f));
        if let Some(f) = read_choice(query, "frame", &frames, &mut issues) {
            self.frame = f;
        }
        read_vec3(
            query,
            "w",
            -TWIST_LIMIT..=TWIST_LIMIT,
            "angular velocity (rad/s)",
            &mut self.omega,
            &mut issues,
        );
        read_vec3(
            query,
            "v",
            -TWIST_LIMIT..=TWIST_LIMIT,
            "linear velocity (m/s)",
            &mut self.vel,
            &mut issues,
        );
        read_vec3(
            query,
            "axis",
            -AXIS_LIMIT..=AXIS_LIMIT,
            "rotation axis of T0",
            &mut self.axis,
            &mut issues,
        );
        read_vec3(
            query,
            "p0",
            -POSITION_LIMIT..=POSITION_LIMIT,
            "position of T0 (m)",
            &mut self.p0,
            &mut issues,
        );
        read_vec3(
            query,
            "pt",
            -POSITION_LIMIT..=POSITION_LIMIT,
            "picked point (m)",
            &mut self.point,
            &mut issues,
        );
        read_number(
            query,
            "angle",
            ANGLE_RANGE_DEG,
            "angle of T0 (degrees)",
            &mut self.angle_deg,
            &mut issues,
        );
        read_number(
            query,
            "t",
            TIME_RANGE,
            "time (s)",
            &mut self.clock.t,
            &mut issues,
        );
        read_seed_and_camera(query, &mut self.seed, &mut self.camera, &mut issues);
        issues
    }
}
