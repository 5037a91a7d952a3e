//! Lesson `manipulability_planar`: joint sliders and the manipulability ellipse of planar 2R and 3R
//! arms (chapter 4, singularities and the manipulability ellipsoid; homework 16 of the notes).
//!
//! URL parameters: `robot=2r|3r`, `l=` link lengths, `q=` joint angles in degrees, `ellipse=velocity|
//! force|both|none`, `fscale=` force-ellipse drawing scale, `sweep=` the joint swept in the plot
//! (1-based), `workspace=0|1`, `view=cx,cy,half_extent` (the 2D camera, only when moved).
//!
//! The folder:
//! - `model.rs`: the arms (2R, 3R) with their link lengths and joint angles, and the report
//!   (forward kinematics, Jacobian, manipulability) of the current pose.
//! - `state.rs`: the URL state (`query_pairs` / `read_query`) and the `ellipse=` values.
//! - `panel.rs`: the side panel — introduction, robot, link and joint sliders, pose buttons, ellipse
//!   controls, the tip, the Jacobian and the measures, the errata of §4.5 checked live.
//! - `scene.rs`: the 2D view of the arm with its ellipses, and the plot of w swept over one joint.
//! - `exercise.rs`: the three exercises of homework 16.
//! - `tests.rs`: unit tests.

use std::ops::RangeInclusive;

use egui::{Ui, Vec2 as EVec2};
use rbot_scene::Camera2d;

use crate::exercise::ExerciseState;
use crate::layout::{self, SidePanel};
use crate::url_state::{ParamIssue, Query};
use crate::widgets::{Notice, notice_ui};
use crate::{Chapter, Lesson};

mod exercise;
mod model;
mod panel;
mod scene;
mod state;
#[cfg(test)]
#[allow(clippy::float_cmp, reason = "tests compare exact values on purpose")]
mod tests;

pub use model::Robot;
pub use state::EllipseMode;

use model::ArmState;

/// The lesson id (URL slug, snapshot name).
pub const ID: &str = "manipulability_planar";

/// Allowed link lengths (sliders and URL).
pub const LENGTH_RANGE: RangeInclusive<f64> = 0.1..=3.0;
/// Allowed joint angles in degrees (sliders and URL).
pub const ANGLE_RANGE_DEG: RangeInclusive<f64> = -180.0..=180.0;
/// Allowed force-ellipse drawing scale.
pub const FORCE_SCALE_RANGE: RangeInclusive<f64> = 0.05..=5.0;
/// Isotropy below which the lesson warns that the arm is close to a singularity (κ > 20).
pub const NEAR_SINGULAR_ISOTROPY: f64 = 0.05;

/// The lesson state; see the [module documentation](self) for its URL form.
#[derive(Clone, Debug)]
pub struct ManipulabilityPlanar {
    /// The arm shown.
    robot: Robot,
    /// State of the 2R and the 3R arm (switching keeps each arm's pose).
    arms: [ArmState; 2],
    /// Which ellipses are drawn.
    ellipse: EllipseMode,
    /// Drawing scale of the force ellipse (its semi-axes are 1/σ, in a different unit than lengths).
    force_scale: f64,
    /// Draw the workspace boundary circles.
    show_workspace: bool,
    /// Joint swept in the plot, 0-based.
    sweep_joint: usize,
    /// The 2D camera; `None` follows the home view (fitted to the arm's reach).
    camera: Option<Camera2d>,
    /// Exercise answers and verdicts.
    exercises: [ExerciseState; 3],
    /// Joint whose slider is hovered (highlighted in the scene and in J); not part of the state.
    hovered_joint: Option<usize>,
}

impl Default for ManipulabilityPlanar {
    fn default() -> Self {
        Self {
            robot: Robot::ThreeR,
            arms: [Robot::TwoR.default_arm(), Robot::ThreeR.default_arm()],
            ellipse: EllipseMode::Velocity,
            force_scale: 0.5,
            show_workspace: true,
            sweep_joint: 1,
            camera: None,
            exercises: Default::default(),
            hovered_joint: None,
        }
    }
}

impl Lesson for ManipulabilityPlanar {
    fn id(&self) -> &'static str {
        ID
    }

    fn title(&self) -> &'static str {
        "Manipulability of planar arms"
    }

    fn chapter(&self) -> Chapter {
        Chapter::ManipulatorKinematics
    }

    fn summary(&self) -> &'static str {
        "Move the joints of a 2R or 3R arm and watch the velocity and force ellipses, the Jacobian and the \
         manipulability measures — and what happens at a singularity."
    }

    fn ui(&mut self, ui: &mut Ui) {
        layout::two_pane(
            ui,
            self,
            "mp",
            &SidePanel::at_least(370.0, 300.0),
            |l, ui| {
                Self::intro_ui(ui);
                ui.separator();
                l.controls_ui(ui);
                ui.separator();
                let report = l.report();
                match &report {
                    Ok(r) => {
                        l.values_ui(ui, r);
                        ui.separator();
                        l.exercises_ui(ui, r);
                        l.errata_ui(ui);
                    }
                    Err(e) => {
                        notice_ui(ui, Notice::Error, e);
                    }
                }
                report
            },
            |l, ui, report| {
                let Ok(report) = report else { return };
                let plot_height = 170.0;
                let avail = ui.available_size();
                let scene = EVec2::new(avail.x, (avail.y - plot_height - 36.0).max(200.0));
                l.scene_ui(ui, &report, scene);
                l.plot_ui(ui, &report, plot_height);
            },
            |l, ui| {
                Self::intro_ui(ui);
                l.controls_ui(ui);
                let report = match l.report() {
                    Ok(r) => r,
                    Err(e) => {
                        notice_ui(ui, Notice::Error, &e);
                        return;
                    }
                };
                let width = ui.available_width();
                let scene = EVec2::new(width, (0.8 * width).clamp(220.0, 420.0));
                l.scene_ui(ui, &report, scene);
                l.plot_ui(ui, &report, 150.0);
                l.values_ui(ui, &report);
                l.exercises_ui(ui, &report);
                l.errata_ui(ui);
            },
        );
    }

    fn reset(&mut self) {
        *self = Self::default();
    }

    fn query_keys(&self) -> &'static [&'static str] {
        &[
            "robot",
            "l",
            "q",
            "ellipse",
            "fscale",
            "sweep",
            "workspace",
            "view",
        ]
    }

    fn to_query(&self) -> Vec<(String, String)> {
        self.query_pairs()
    }

    fn apply_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        self.read_query(query)
    }
}
