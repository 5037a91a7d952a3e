//! The seeded exercise: a generated `<joint>` hanging from the base link, whose space screw axis
//! `S = [ω; v]` the student types (checked against what [`urdf::parse`] reads, with hints for the
//! usual slips), and its UI with "See this joint in the viewer".

use egui::{RichText, Ui};
use nalgebra::{Matrix3, Vector3, Vector6};
use rbot_core::rotation::{rx, ry, rz};
use rbot_core::se3;
use rbot_core::urdf::{self, UrdfError};

use super::{ANSWER_TOLERANCE, UrdfViewer};
use crate::exercise::{ExerciseState, Feedback, list_exercise_ui, parse_numbers};
use crate::space::{SplitMix64, vector_text};

/// An exercise: a generated `<joint>` hanging from the base link (whose frame is the space frame),
/// with an origin `xyz`/`rpy` and an axis; the answer is its space screw axis `S = [ω; v]`.
#[derive(Clone, Debug, PartialEq)]
pub struct JointExercise {
    /// `"revolute"`, `"continuous"` or `"prismatic"`.
    pub joint_type: &'static str,
    /// The origin's `xyz` (m).
    pub xyz: Vector3<f64>,
    /// The origin's `rpy` as written (radians, multiples of 1.5708).
    pub rpy: Vector3<f64>,
    /// The `<axis xyz>` (a unit coordinate axis, possibly negative).
    pub axis: Vector3<f64>,
}

/// A quarter turn as written in the exercise's files: π/2 rounded to 4 decimals, as people type it.
#[expect(
    clippy::approx_constant,
    reason = "the rounded value is what the file shows and what is parsed"
)]
const QUARTER: f64 = 1.5708;

fn urdf_number(x: f64) -> String {
    crate::url_state::format_number(x, 4)
}

fn urdf_vector(v: &Vector3<f64>) -> String {
    format!(
        "{} {} {}",
        urdf_number(v.x),
        urdf_number(v.y),
        urdf_number(v.z)
    )
}

impl JointExercise {
    /// The instance of `seed`: one or two quarter turns in `rpy`, an axis that they turn, and (for a
    /// revolute joint) an origin off the axis, so that every usual slip gives a different answer.
    pub fn new(seed: u64) -> Self {
        let mut rng = SplitMix64::new(seed);
        let u = rng.unit();
        let joint_type = if u < 0.55 {
            "revolute"
        } else if u < 0.8 {
            "continuous"
        } else {
            "prismatic"
        };
        let mut rpy = Vector3::zeros();
        let first = usize::try_from(rng.int(0, 2)).unwrap_or(0);
        rpy[first] = if rng.unit() < 0.5 { QUARTER } else { -QUARTER };
        if rng.unit() < 0.4 {
            let second = (first + usize::try_from(rng.int(1, 2)).unwrap_or(1)) % 3;
            rpy[second] = if rng.unit() < 0.5 { QUARTER } else { -QUARTER };
        }
        let sign = if rng.unit() < 0.7 { 1.0 } else { -1.0 };
        let start = usize::try_from(rng.int(0, 2)).unwrap_or(0);
        let r = Self::rotation_of(&rpy);
        // An axis the rotation moves (one always exists: R is not the identity).
        let axis = (0..3)
            .map(|k| {
                let mut a = Vector3::zeros();
                a[(start + k) % 3] = sign;
                a
            })
            .find(|a| (r * a - a).amax() > 0.5)
            .unwrap_or_else(Vector3::x);
        let w = r * axis;
        let mut half = || f64::from(u8::try_from(rng.int(0, 4)).unwrap_or(2)) * 0.5 - 1.0;
        let mut xyz = Vector3::new(half(), half(), half());
        for _ in 0..16 {
            if w.cross(&xyz).amax() > 0.4 {
                break;
            }
            xyz = Vector3::new(half(), half(), half());
        }
        if w.cross(&xyz).amax() <= 0.4 {
            // Off the axis for certain: one unit along a direction perpendicular to it.
            xyz = w.cross(&Vector3::new(w.z, w.x, w.y)).map(f64::round);
        }
        Self {
            joint_type,
            xyz,
            rpy,
            axis,
        }
    }

    /// `Rz(yaw) Ry(pitch) Rx(roll)` of `rpy`.
    pub(super) fn rotation_of(rpy: &Vector3<f64>) -> Matrix3<f64> {
        rz(rpy.z) * ry(rpy.y) * rx(rpy.x)
    }

    /// `true` for a prismatic joint.
    pub fn is_prismatic(&self) -> bool {
        self.joint_type == "prismatic"
    }

    /// The `<joint>` element shown to the student.
    pub fn snippet(&self) -> String {
        let limit = match self.joint_type {
            "revolute" => {
                "\n  <limit lower=\"-3.1416\" upper=\"3.1416\" effort=\"10\" velocity=\"1\"/>"
            }
            "prismatic" => "\n  <limit lower=\"0\" upper=\"0.5\" effort=\"10\" velocity=\"1\"/>",
            _ => "",
        };
        format!(
            "<joint name=\"j1\" type=\"{}\">\n  <parent link=\"base\"/>\n  <child link=\"link1\"/>\n  \
             <origin xyz=\"{}\" rpy=\"{}\"/>\n  <axis xyz=\"{}\"/>{limit}\n</joint>",
            self.joint_type,
            urdf_vector(&self.xyz),
            urdf_vector(&self.rpy),
            urdf_vector(&self.axis),
        )
    }

    /// A whole file around [`JointExercise::snippet`] (what "See this joint in the viewer" loads).
    pub fn urdf(&self) -> String {
        format!(
            "<robot name=\"exercise\">\n<link name=\"base\"/>\n{}\n<link name=\"link1\"/>\n</robot>\n",
            self.snippet()
        )
    }

    /// The answer, `S` of the file's one joint as [`urdf::parse`] reads it.
    ///
    /// # Errors
    /// The parser's error (the generated files are always read; a test checks it).
    pub fn try_answer(&self) -> Result<Vector6<f64>, UrdfError> {
        urdf::parse(&self.urdf()).map(|r| r.space_screw(0))
    }

    /// The answer `S = [ω; v]`: `ω = R(rpy)·axis`, `v = −ω × xyz` (revolute, continuous), or
    /// `S = [0; R(rpy)·axis]` (prismatic), as [`urdf::parse`] reads the file.
    pub fn answer(&self) -> Vector6<f64> {
        self.try_answer().unwrap_or_else(|_| {
            let w = Self::rotation_of(&self.rpy) * self.axis;
            self.screw_for(&w)
        })
    }

    pub(super) fn screw_for(&self, w: &Vector3<f64>) -> Vector6<f64> {
        if self.is_prismatic() {
            rbot_core::robot::prismatic_screw(w)
        } else {
            rbot_core::robot::revolute_screw(w, &self.xyz)
        }
    }

    /// The question, in words.
    pub fn prompt(&self) -> String {
        format!(
            "This {} joint hangs from the base link, whose frame is the space frame {{s}}. \
             1.5708 stands for π/2 (a quarter turn). Type its space screw axis S = [ω; v]: six \
             numbers, angular part first.",
            self.joint_type
        )
    }

    /// Checks six typed numbers, with a hint for the usual slips.
    pub fn check(&self, input: &str) -> Feedback {
        let Some(v) = parse_numbers(input) else {
            return Feedback::Invalid("Type six numbers separated by commas, ω first.".to_owned());
        };
        if v.len() != 6 {
            return Feedback::Invalid(format!(
                "A screw axis has six entries; you typed {}.",
                v.len()
            ));
        }
        let typed = Vector6::from_column_slice(&v);
        let want = self.answer();
        let near = |x: &Vector6<f64>| (typed - x).amax() <= ANSWER_TOLERANCE;
        if near(&want) {
            return Feedback::Correct(format!("S = {}.", vector_text(want.as_slice())));
        }
        let w = se3::angular(&want);
        let lin = se3::linear(&want);
        let swapped = se3::stack(&lin, &w);
        let unrotated = self.screw_for(&self.axis);
        let wrong_order =
            self.screw_for(&(rx(self.rpy.x) * ry(self.rpy.y) * rz(self.rpy.z) * self.axis));
        let hint = if near(&swapped) {
            "The halves are swapped: a screw axis here is [ω; v], the angular part first."
        } else if near(&unrotated) {
            "The <axis> is written in the joint frame, which the origin's rpy turns: ω = R(rpy)·axis \
             with R = Rz(yaw)·Ry(pitch)·Rx(roll)."
        } else if near(&wrong_order) {
            "URDF's rpy are turns about the fixed x, y, z axes: roll first, so R = Rz(yaw)·Ry(pitch)·Rx(roll), \
             not Rx·Ry·Rz."
        } else if near(&-want) {
            "Every sign is flipped: ω points along R(rpy)·axis, the positive sense the file gives."
        } else if !self.is_prismatic() && near(&se3::stack(&w, &-lin)) {
            "ω is right, but v has the wrong sign: v = −ω × q (= q × ω), not ω × q."
        } else if !self.is_prismatic()
            && (Vector3::new(typed[3], typed[4], typed[5]) - self.xyz).amax() <= ANSWER_TOLERANCE
        {
            "The bottom half is not the point q itself: it is v = −ω × q, with q the origin's xyz."
        } else if self.is_prismatic()
            && (Vector3::new(typed[0], typed[1], typed[2])).amax() > ANSWER_TOLERANCE
        {
            "A prismatic joint does not rotate: ω = 0, and v is the slide direction R(rpy)·axis."
        } else if (Vector3::new(typed[0], typed[1], typed[2]) - w).amax() <= ANSWER_TOLERANCE {
            if self.is_prismatic() {
                "ω = 0 is right; v is the slide direction R(rpy)·axis (the origin's xyz does not matter)."
            } else {
                "ω is right; check v = −ω × q with q the origin's xyz."
            }
        } else {
            "Start with ω: turn the <axis> by the origin's rpy (zero for a prismatic joint)."
        };
        Feedback::Incorrect(hint.to_owned())
    }
}

impl UrdfViewer {
    pub(super) fn exercise_ui(&mut self, ui: &mut Ui) {
        if self.seed.heading_ui(
            ui,
            "Exercise",
            "New exercise",
            "Generate another joint (the seed is in the link)",
        ) {
            self.exercise = ExerciseState::default();
        }
        let inst = JointExercise::new(self.seed.get());
        egui::Frame::group(ui.style()).show(ui, |ui| {
            ui.set_width(ui.available_width());
            egui::ScrollArea::horizontal()
                .id_salt("urdf_exercise_snippet")
                .show(ui, |ui| {
                    ui.add(egui::Label::new(RichText::new(inst.snippet()).monospace()).extend());
                });
        });
        list_exercise_ui(ui, "1", &inst.prompt(), "S", &mut self.exercise, |input| {
            inst.check(input)
        });
        if self
            .exercise
            .feedback
            .as_ref()
            .is_some_and(Feedback::is_correct)
            && ui
                .button("See this joint in the viewer")
                .on_hover_text("Read the exercise's file as a robot (it replaces the robot shown)")
                .clicked()
        {
            self.load_urdf_text(&inst.urdf(), "the exercise");
        }
    }
}
