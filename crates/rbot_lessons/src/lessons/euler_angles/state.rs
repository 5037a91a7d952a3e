//! The URL state of `euler_angles`: `order=` (one of the twelve orders), `angles=` (degrees in the
//! URL, radians inside), the camera and the seed, written by [`Lesson::to_query`] and read back by
//! [`Lesson::apply_query`].

use rbot_core::rotation::EulerOrder;

use super::{ANGLE_RANGE_DEG, EulerAngles};
use crate::Lesson;
use crate::space;
use crate::url_state::{ParamIssue, Query, angles_to_param, read_angles_deg};

impl EulerAngles {
    /// The body of [`Lesson::to_query`]: the state that differs from the default, in the order of
    /// [`Lesson::query_keys`].
    pub(super) fn query_pairs(&self) -> Vec<(String, String)> {
        let defaults = Self::default();
        let mut out = Vec::new();
        if self.order != defaults.order {
            out.push(("order".to_owned(), self.order.name().to_ascii_lowercase()));
        }
        let angles = angles_to_param(&self.angles, 4);
        if angles != angles_to_param(&defaults.angles, 4) {
            out.push(("angles".to_owned(), angles));
        }
        if let Some(c) = &self.camera {
            space::push_camera(&mut out, c, &Self::home_camera());
        }
        self.seed.push_param(&mut out);
        out
    }

    /// The body of [`Lesson::apply_query`]: back to the default, then every parameter of `query`
    /// applied or reported.
    pub(super) fn read_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        self.reset();
        let mut issues = Vec::new();
        if let Some(v) = query.get("order") {
            match EulerOrder::from_name(v.trim()) {
                Some(o) => self.order = o,
                None => issues.push(ParamIssue::new(
                    "order",
                    v,
                    "must be one of the twelve orders: zyz, zxz, yxy, yzy, xyx, xzx, zyx, zxy, yxz, \
                     yzx, xyz, xzy",
                )),
            }
        }
        if let Some(a) = read_angles_deg(
            query,
            "angles",
            3,
            ANGLE_RANGE_DEG,
            "the three angles α, β, γ in degrees",
            &mut issues,
        ) {
            self.angles = [a[0], a[1], a[2]];
        }
        if let Some(c) = space::read_moved_camera(query, &Self::home_camera(), &mut issues) {
            self.camera = Some(c);
        }
        self.seed.read_param(query, &mut issues);
        issues
    }
}
