//! Lesson `euler_angles`: three angles in any of the twelve intrinsic Euler orders, the matrix they
//! give and its other readings (ZYZ, ZYX, YZX, axis–angle, quaternion ±q), a gimbal in 3D and the
//! distance to gimbal lock (chapter 3, homework 10 and 11; errata (3.5.3), (3.5.9a), (3.5.10b,c) and
//! "after HW 11").
//!
//! All decompositions come from [`rbot_core::rotation`] and [`rbot_core::so3`].
//!
//! URL parameters: `order=` one of the twelve orders (`zyz`, `zxz`, …, `zyx`, `yzx`, `xyz`, …;
//! default `zyz`); `angles=` the three angles in degrees, each in [−180, 180] (default `30,45,60`);
//! `cam=` the 3D camera (only when moved); `seed=` the exercise instance.

use std::f64::consts::PI;
use std::ops::RangeInclusive;

use egui::{Color32, RichText, Slider, Ui, Vec2 as EVec2};
use nalgebra::{Matrix3, Vector3};
use rbot_core::angles::wrap_to_pi;
use rbot_core::rotation::{
    Axis, EulerDecomposition, EulerOrder, LockedCombination, distance_to_singularity, elementary,
    euler_to_matrix, matrix_to_euler, quaternion_pair,
};
use rbot_core::{errata, so3};
use rbot_scene::glam;
use rbot_scene::palette::Palette;
use rbot_scene::view3d::{
    AXIS_COLORS, OrbitCamera, PickId, PickShape, Scene3d, TriadStyle, Viewport3d,
};

use crate::exercise::{ExerciseState, Feedback, MAX_ANSWER_CHARS, parse_answer};
use crate::format;
use crate::layout::{self, SidePanel};
use crate::lessons::rotation_composition::angle_between;
use crate::space::{self, SEED_KEY, SplitMix64};
use crate::url_state::{ParamIssue, Query, format_list, read_list};
use crate::widgets::blocks_in_rows;
use crate::widgets::{Notice, notice_ui, value_row};
use crate::{Chapter, Lesson};

/// The lesson id (URL slug, snapshot name).
pub const ID: &str = "euler_angles";
/// Allowed angles in degrees (sliders and URL).
pub const ANGLE_RANGE_DEG: RangeInclusive<f64> = -180.0..=180.0;
/// An exercise answer is right when its matrix is within this angle of the given one (rad, 0.5°:
/// the matrix is shown with 3 decimals).
pub const ANSWER_TOLERANCE: f64 = 0.5 * PI / 180.0;
/// Closer than this to gimbal lock (degrees) the lesson warns that the angles become ill-determined.
pub const NEAR_LOCK_DEG: f64 = 10.0;

const BODY: PickId = PickId(1);
const BODY_HALF: [f32; 3] = [0.45, 0.28, 0.08];
const READING_WIDTH: f32 = 318.0;

/// The lesson state; see the [module documentation](self) for its URL form.
#[derive(Clone, Debug)]
pub struct EulerAngles {
    order: EulerOrder,
    /// The three angles of `order`, radians.
    angles: [f64; 3],
    camera: Option<OrbitCamera>,
    seed: u64,
    answer: [String; 3],
    exercise: ExerciseState,
}

impl Default for EulerAngles {
    fn default() -> Self {
        Self {
            order: EulerOrder::Zyz,
            angles: [30f64.to_radians(), 45f64.to_radians(), 60f64.to_radians()],
            camera: None,
            seed: 1,
            answer: Default::default(),
            exercise: ExerciseState::default(),
        }
    }
}

/// The exercise instance of a seed: an order (ZYZ or ZYX) and a rotation from random whole-degree
/// angles, exactly singular about one time in four.
#[derive(Clone, Debug, PartialEq)]
pub struct EulerTask {
    /// The order the student answers in.
    pub order: EulerOrder,
    /// The angles the matrix was made from (degrees; one of many right answers).
    pub angles_deg: [f64; 3],
    /// The matrix shown.
    pub matrix: Matrix3<f64>,
}

/// The seeded exercise instance.
pub fn euler_task(seed: u64) -> EulerTask {
    let mut rng = SplitMix64::new(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ 0xE01E);
    let order = if rng.int(0, 1) == 0 {
        EulerOrder::Zyz
    } else {
        EulerOrder::Zyx
    };
    let whole = |rng: &mut SplitMix64, lo: i64, hi: i64| {
        // Multiples of 5° keep the numbers friendly.
        #[expect(clippy::cast_precision_loss, reason = "small whole numbers")]
        let v = (rng.int(lo / 5, hi / 5) * 5) as f64;
        v
    };
    let first = whole(&mut rng, -175, 175);
    let last = whole(&mut rng, -175, 175);
    let singular = rng.int(0, 3) == 0;
    let middle = if singular {
        let [a, b] = order.singular_middle_angles();
        if rng.int(0, 1) == 0 { a } else { b }.to_degrees()
    } else if order.is_proper() {
        whole(&mut rng, 10, 170)
    } else {
        whole(&mut rng, -80, 80)
    };
    let angles_deg = [first, middle, last];
    EulerTask {
        order,
        angles_deg,
        matrix: euler_to_matrix(order, angles_deg.map(f64::to_radians)),
    }
}

/// The names of the three angles: `α β γ`.
const NAMES: [&str; 3] = ["α", "β", "γ"];

fn slider_label(order: EulerOrder, k: usize) -> String {
    format!("{} (about {})", NAMES[k], order.axes()[k].name())
}

/// An angle in radians as degrees with one decimal, `-0.0°` written `0.0°`.
pub fn deg_text(rad: f64) -> String {
    if rad.is_finite() {
        format!("{}°", format::fixed(rad.to_degrees(), 1).trim())
    } else {
        format::number(rad, 3)
    }
}

/// Degrees of an angle triple, e.g. `(30.0°, 45.0°, 60.0°)`.
pub fn triple_text(a: [f64; 3]) -> String {
    format!(
        "({}, {}, {})",
        deg_text(a[0]),
        deg_text(a[1]),
        deg_text(a[2])
    )
}

/// What is lost at a gimbal lock, in words, for the order and its locked combination.
pub fn lock_text(order: EulerOrder, d: &EulerDecomposition) -> Option<String> {
    let lock = d.gimbal_lock()?;
    let [i, j, k] = order.axes();
    let (sign, word) = match lock.combination {
        LockedCombination::Sum => ("+", "sum"),
        LockedCombination::Difference => ("−", "difference"),
    };
    Some(format!(
        "Gimbal lock: {} = {} puts the last axis ({}) onto the first ({}), so both outer turns are \
         about one line and only their {word} is determined: α {sign} γ = {}. Any α, γ with that \
         {word} gives the same R (one turn about {} is lost).",
        NAMES[1],
        deg_text(lock.middle),
        k.name(),
        i.name(),
        deg_text(lock.value),
        j.name()
    ))
}

impl EulerAngles {
    /// The order of the sliders.
    pub fn order(&self) -> EulerOrder {
        self.order
    }

    /// The slider angles, radians.
    pub fn angles(&self) -> [f64; 3] {
        self.angles
    }

    /// The rotation `R = R_i(α) R_j(β) R_k(γ)` ([`euler_to_matrix`]).
    pub fn matrix(&self) -> Matrix3<f64> {
        euler_to_matrix(self.order, self.angles)
    }

    /// The exercise seed.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// The current exercise.
    pub fn task(&self) -> EulerTask {
        euler_task(self.seed)
    }

    /// Sets the angles (radians); non-finite values are ignored, others wrapped to (−π, π].
    pub fn set_angles(&mut self, angles: [f64; 3]) {
        if angles.iter().all(|a| a.is_finite()) {
            self.angles = angles.map(wrap_to_pi);
        }
    }

    /// Switches the order, keeping the rotation: the angles are read back from the matrix.
    pub fn set_order(&mut self, order: EulerOrder) {
        let r = self.matrix();
        self.order = order;
        self.set_rotation(&r);
    }

    /// Sets the rotation: the angles are read from `r` in the current order, choosing the solution
    /// closest to the present angles (at a gimbal lock, the family member keeping the last angle).
    pub fn set_rotation(&mut self, r: &Matrix3<f64>) {
        let d = matrix_to_euler(self.order, r);
        let previous = self.angles;
        let next = if let Some(lock) = d.gimbal_lock() {
            Some(lock.solution_with_last(previous[2]))
        } else {
            d.solutions().into_iter().min_by(|a, b| {
                let dist = |s: &[f64; 3]| {
                    (0..3)
                        .map(|k| wrap_to_pi(s[k] - previous[k]).abs())
                        .sum::<f64>()
                };
                dist(a).total_cmp(&dist(b))
            })
        };
        if let Some(a) = next {
            self.set_angles(a);
        }
    }

    /// Moves the middle angle to the nearest singular value (keeping the outer two).
    pub fn go_to_gimbal_lock(&mut self) {
        let b = self.angles[1];
        let target = self
            .order
            .singular_middle_angles()
            .into_iter()
            .min_by(|x, y| wrap_to_pi(x - b).abs().total_cmp(&wrap_to_pi(y - b).abs()))
            .unwrap_or(0.0);
        self.angles[1] = wrap_to_pi(target);
    }

    fn home_camera() -> OrbitCamera {
        OrbitCamera::new(
            glam::Vec3::new(0.0, 0.0, 0.2),
            4.0,
            35f32.to_radians(),
            24f32.to_radians(),
        )
    }

    fn new_exercise(&mut self) {
        self.seed = space::next_seed(self.seed);
        self.answer = Default::default();
        self.exercise = ExerciseState::default();
    }

    // ---- UI -------------------------------------------------------------------------------------

    fn intro_ui(ui: &mut Ui) {
        ui.label(
            "Three turns, each about an axis of the frame as it is after the turns before (intrinsic \
             angles): R = R_i(α) R_j(β) R_k(γ). Move the sliders or drag the body in the view; the \
             angles are read back from the matrix.",
        );
    }

    fn controls_ui(&mut self, ui: &mut Ui) {
        ui.spacing_mut().slider_width = (ui.available_width() - 130.0).clamp(100.0, 220.0);
        let mut order = self.order;
        egui::ComboBox::from_label("Euler order")
            .selected_text(order.name())
            .show_ui(ui, |ui| {
                for o in EulerOrder::ALL {
                    let hint = if o.is_proper() {
                        "proper Euler angles: first axis = last axis"
                    } else {
                        "Tait–Bryan angles: three different axes"
                    };
                    ui.selectable_value(&mut order, o, o.name())
                        .on_hover_text(hint);
                }
            });
        if order != self.order {
            self.set_order(order);
        }
        let [i, j, k] = self.order.axes();
        ui.label(
            RichText::new(format!(
                "R = R_{}(α) · R_{}(β) · R_{}(γ){}",
                i.name(),
                j.name(),
                k.name(),
                if self.order == EulerOrder::Zyx {
                    "  (yaw, pitch, roll)"
                } else {
                    ""
                }
            ))
            .strong(),
        );
        for n in 0..3 {
            let mut deg = self.angles[n].to_degrees();
            let r = ui.add(
                Slider::new(&mut deg, ANGLE_RANGE_DEG)
                    .text(slider_label(self.order, n))
                    .suffix("°")
                    .max_decimals(2),
            );
            // The slider's text field writes back its rounded display (2 decimals) when it loses
            // focus; a change below that precision is not an edit and would nudge R.
            let old = self.angles[n].to_degrees();
            if r.changed() && deg.is_finite() && (deg - old).abs() > 0.006 {
                self.angles[n] = deg.clamp(-180.0, 180.0).to_radians();
            }
        }
        ui.horizontal_wrapped(|ui| {
            if ui
                .button("Go to gimbal lock")
                .on_hover_text("Move β to the nearest value where the first and last axes line up")
                .clicked()
            {
                self.go_to_gimbal_lock();
            }
            if ui
                .button("Zero")
                .on_hover_text("α = β = γ = 0: R = I")
                .clicked()
            {
                self.angles = [0.0; 3];
            }
            if ui
                .button("Reset")
                .on_hover_text("Back to this lesson's starting state")
                .clicked()
            {
                let seed = self.seed;
                self.reset();
                self.seed = seed;
            }
        });
    }

    fn lock_ui(&mut self, ui: &mut Ui) {
        let r = self.matrix();
        let d = matrix_to_euler(self.order, &r);
        let dist = distance_to_singularity(self.order, &r).to_degrees();
        ui.label(RichText::new("Distance to gimbal lock").strong());
        #[expect(
            clippy::cast_possible_truncation,
            reason = "a progress fraction in [0, 1]"
        )]
        let fraction = (dist / 90.0).clamp(0.0, 1.0) as f32;
        let bar = ui
            .add(egui::ProgressBar::new(fraction).text(format!("{}° of 90°", format::fixed(dist, 1).trim())))
            .on_hover_text(
                "How far β is from the nearest singular value (0° or 180° for proper orders, ±90° for \
                 Tait–Bryan): rotation::distance_to_singularity",
            );
        egui::Grid::new("ea_distance")
            .num_columns(2)
            .show(ui, |ui| {
                value_row(
                    ui,
                    "distance to gimbal lock",
                    &format!("{}°", format::fixed(dist, 2).trim()),
                    "Angle from β to the nearest singular value",
                );
            });
        let _ = bar;
        if let Some(text) = lock_text(self.order, &d) {
            notice_ui(ui, Notice::Warning, &text);
            self.family_ui(ui, &d);
        } else if dist < NEAR_LOCK_DEG {
            notice_ui(
                ui,
                Notice::Warning,
                &format!(
                    "Close to gimbal lock: the first and last axes are only {}° apart, so small \
                     changes of R swing α and γ a lot.",
                    format::fixed(dist, 1).trim()
                ),
            );
        } else {
            notice_ui(
                ui,
                Notice::Info,
                "Regular: two angle triples give this R (see the readings), each determined.",
            );
        }
    }

    /// At a lock: the free parameter of the family, with proof that R does not change.
    fn family_ui(&mut self, ui: &mut Ui, d: &EulerDecomposition) {
        let Some(lock) = d.gimbal_lock().copied() else {
            return;
        };
        let r = self.matrix();
        let mut gamma = self.angles[2].to_degrees();
        let changed = ui
            .add(
                Slider::new(&mut gamma, ANGLE_RANGE_DEG)
                    .text("slide along the family")
                    .suffix("°"),
            )
            .on_hover_text("Sets γ and moves α with it so that the locked combination stays put")
            .changed();
        if changed && gamma.is_finite() {
            self.set_angles(lock.solution_with_last(gamma.to_radians()));
        }
        let now = self.matrix();
        let members: Vec<[f64; 3]> = [-60.0_f64, 0.0, 90.0]
            .iter()
            .map(|g| lock.solution_with_last(g.to_radians()))
            .collect();
        egui::Grid::new("ea_family").num_columns(2).show(ui, |ui| {
            for (n, m) in members.iter().enumerate() {
                let off = (euler_to_matrix(self.order, *m) - now).norm();
                value_row(
                    ui,
                    &format!("member {}", n + 1),
                    &format!("{}  ‖ΔR‖ = {}", triple_text(*m), format::number(off, 2)),
                    "Another angle triple of the family and how far its matrix is from R",
                );
            }
            value_row(
                ui,
                "R moved by",
                &format::number((now - r).norm(), 2),
                "‖R after the slide − R before‖: zero, the slide changes the angles only",
            );
        });
    }

    fn readings_ui(&self, ui: &mut Ui) {
        let r = self.matrix();
        ui.label(RichText::new("The same rotation, read in other ways").strong());
        let titles = [
            "Matrix R",
            "ZYZ (proper Euler)",
            "ZYX (yaw, pitch, roll)",
            "YZX (Helmholtz)",
            "Axis–angle (log R)",
            "Quaternion ±q",
        ];
        blocks_in_rows(ui, titles.len(), READING_WIDTH, |ui, n| {
            ui.label(RichText::new(titles[n]).strong());
            match n {
                0 => space::matrix_grid(ui, "ea_matrix", &r, 3),
                1 => euler_reading(ui, EulerOrder::Zyz, &r),
                2 => euler_reading(ui, EulerOrder::Zyx, &r),
                3 => euler_reading(ui, EulerOrder::Yzx, &r),
                4 => axis_angle_reading(ui, &r),
                _ => quaternion_reading(ui, &r),
            }
        });
        if self.order == EulerOrder::Zyx {
            ui.label(
                RichText::new(
                    "ZYX: yaw about z, then pitch about the new y, then roll about the newest x — \
                     equivalently roll, pitch, yaw about the fixed x, y, z.",
                )
                .weak(),
            );
        }
    }

    fn exercise_ui(&mut self, ui: &mut Ui) {
        let task = self.task();
        ui.horizontal(|ui| {
            ui.label(RichText::new("Exercise").strong());
            ui.label(RichText::new(format!("(instance {})", self.seed)).weak());
            if ui
                .button("New exercise")
                .on_hover_text("Draw another random rotation")
                .clicked()
            {
                self.new_exercise();
            }
        });
        ui.group(|ui| {
            ui.set_width(ui.available_width());
            let [i, j, k] = task.order.axes();
            ui.label(format!(
                "Find {} angles (degrees) of this rotation, R = R_{}(α) R_{}(β) R_{}(γ). Any right \
                 answer counts.",
                task.order.name(),
                i.name(),
                j.name(),
                k.name()
            ));
            space::matrix_grid(ui, "ea_task_matrix", &task.matrix, 3);
            let mut submitted = false;
            ui.horizontal(|ui| {
                for (label, text) in NAMES.iter().zip(self.answer.iter_mut()) {
                    let name = ui.label(*label);
                    let edit = ui
                        .add(
                            egui::TextEdit::singleline(text)
                                .char_limit(MAX_ANSWER_CHARS)
                                .desired_width(56.0)
                                .hint_text("°"),
                        )
                        .labelled_by(name.id);
                    if edit.changed() {
                        self.exercise.feedback = None;
                    }
                    if edit.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter)) {
                        submitted = true;
                    }
                }
            });
            if ui.button("Check angles").clicked() {
                submitted = true;
            }
            if submitted {
                let parsed: Vec<Option<f64>> =
                    self.answer.iter().map(|s| parse_answer(s)).collect();
                self.exercise.feedback = Some(match parsed.as_slice() {
                    [Some(a), Some(b), Some(c)] => check_euler_answer(&task, [*a, *b, *c]),
                    _ => {
                        Feedback::Invalid("Type three numbers in degrees (α, β and γ).".to_owned())
                    }
                });
            }
            feedback_label(ui, self.exercise.feedback.as_ref());
        });
    }

    fn errata_ui(&self, ui: &mut Ui) {
        egui::CollapsingHeader::new("Errata in the notes, §3.5 (checked live)")
            .id_salt("ea_errata")
            .show(ui, |ui| {
                let r = self.matrix();
                let zyz = matrix_to_euler(EulerOrder::Zyz, &r)
                    .first()
                    .unwrap_or([0.0; 3]);
                let log = so3::log_details(&r);
                let axis = log.axis.unwrap_or_else(Vector3::z);
                ui.label(
                    RichText::new(
                        "Checked at the current rotation (its ZYZ angles and axis–angle).",
                    )
                    .weak(),
                );
                let rows: [(errata::Erratum, Option<errata::ErratumCheck>); 4] = [
                    (
                        errata::RODRIGUES_ENTRY,
                        errata::check_rodrigues_entry(&axis, log.theta).ok(),
                    ),
                    (
                        errata::ZYZ_BETA,
                        errata::check_zyz_beta(zyz[0], zyz[1], zyz[2]),
                    ),
                    (
                        errata::ZYZ_SECOND_SOLUTION,
                        errata::check_zyz_second_solution(zyz[0], zyz[1], zyz[2]),
                    ),
                    (
                        errata::ZYZ_SINGULARITY,
                        Some(errata::check_zyz_singularity(zyz[0], zyz[2], 0.7)),
                    ),
                ];
                for (erratum, check) in rows {
                    ui.group(|ui| {
                        ui.set_width(ui.available_width());
                        ui.label(RichText::new(erratum.location).strong());
                        ui.label(format!("Notes: {}", erratum.notes_say));
                        ui.label(format!("Correct: {}", erratum.correct));
                        ui.label(RichText::new(verdict(check.as_ref())).weak());
                    });
                }
            });
    }

    fn scene_ui(&mut self, ui: &mut Ui, size: EVec2) {
        let palette = Palette::for_ui(ui);
        let home = Self::home_camera();
        let mut camera = self.camera.unwrap_or(home);
        let mut scene = Scene3d::new();
        space::ground_and_world_frame(&mut scene, &palette, 1.6);
        let r = self.matrix();
        let d = matrix_to_euler(self.order, &r);
        draw_gimbal(&mut scene, self.order, self.angles, d.is_singular());
        let place = space::placement(&r, &Vector3::zeros());
        let half = glam::Vec3::from(BODY_HALF);
        scene.with_pick(BODY, |s| {
            s.cuboid(place, half, Color32::from_rgb(205, 175, 120));
        });
        scene.pickable(
            BODY,
            PickShape::Box {
                world_from_box: place,
                half_extents: half,
            },
        );
        scene.triad(
            place,
            &TriadStyle {
                length: 0.75,
                name: "b".to_owned(),
                ..TriadStyle::default()
            },
        );
        let view = Viewport3d::new("ea_view", &mut camera, home)
            .size(size)
            .label("Body and gimbal (drag the body to turn it)")
            .show(ui, &scene);
        if let Some(drag) = view.drag.filter(|d| d.id == BODY) {
            let q = camera.drag_rotation(drag.pointer_delta);
            let (axis, angle) = q.to_axis_angle();
            let w = Vector3::new(f64::from(axis.x), f64::from(axis.y), f64::from(axis.z))
                * f64::from(angle);
            if w.iter().all(|x| x.is_finite()) {
                let turned = so3::exp(&w) * r;
                self.set_rotation(&turned);
            }
        }
        if view.camera_changed {
            self.camera = if camera == home { None } else { Some(camera) };
        }
    }

    fn side_ui(&mut self, ui: &mut Ui) {
        Self::intro_ui(ui);
        ui.separator();
        self.controls_ui(ui);
        ui.separator();
        self.lock_ui(ui);
        ui.separator();
        self.exercise_ui(ui);
        self.errata_ui(ui);
    }
}

/// One Euler reading: both solutions, or the family at a lock.
fn euler_reading(ui: &mut Ui, order: EulerOrder, r: &Matrix3<f64>) {
    let d = matrix_to_euler(order, r);
    let dist = d.distance_to_singularity().to_degrees();
    egui::Grid::new(("ea_reading", order.name()))
        .num_columns(2)
        .show(ui, |ui| {
            if let Some(lock) = d.gimbal_lock() {
                let combo = match lock.combination {
                    LockedCombination::Sum => "α + γ",
                    LockedCombination::Difference => "α − γ",
                };
                value_row(
                    ui,
                    &format!("{} β", order.name()),
                    &format!("{} (locked)", deg_text(lock.middle)),
                    "At gimbal lock the middle angle is exact",
                );
                value_row(
                    ui,
                    &format!("{} {combo}", order.name()),
                    &deg_text(lock.value),
                    "Only this combination of α and γ is determined",
                );
                value_row(
                    ui,
                    &format!("{} e.g.", order.name()),
                    &triple_text(lock.solution_with_last(0.0)),
                    "One member of the family (γ = 0)",
                );
            } else {
                for (n, s) in d.solutions().into_iter().enumerate() {
                    value_row(
                        ui,
                        &format!("{} solution {}", order.name(), n + 1),
                        &triple_text(s),
                        "(α, β, γ); both triples give the same matrix",
                    );
                }
            }
        });
    ui.label(
        RichText::new(format!(
            "{}° from its gimbal lock",
            format::fixed(dist, 1).trim()
        ))
        .weak(),
    );
}

fn axis_angle_reading(ui: &mut Ui, r: &Matrix3<f64>) {
    let log = so3::log_details(r);
    egui::Grid::new("ea_axis_angle")
        .num_columns(2)
        .show(ui, |ui| {
            value_row(
                ui,
                "θ",
                &deg_text(log.theta),
                "θ = atan2(sin θ, cos θ) with cos θ = (tr R − 1)/2, in [0°, 180°]",
            );
            value_row(
                ui,
                "ω",
                &log.axis
                    .map_or_else(|| "none (R = I)".to_owned(), |a| vector_text(a.as_slice())),
                "The unit axis; (θ, ω) and (−θ, −ω) are the same rotation",
            );
        });
    ui.label(RichText::new(log.branch.describe()).weak());
}

/// `(0.924, 0.000, -0.383)`: 3 decimals, no padding.
fn vector_text(v: &[f64]) -> String {
    let parts: Vec<String> = v
        .iter()
        .map(|x| format::fixed(*x, 3).trim().to_owned())
        .collect();
    format!("({})", parts.join(", "))
}

fn quaternion_reading(ui: &mut Ui, r: &Matrix3<f64>) {
    let [q, neg] = quaternion_pair(r);
    egui::Grid::new("ea_quaternion")
        .num_columns(2)
        .show(ui, |ui| {
            value_row(
                ui,
                "q",
                &vector_text(&q),
                "q = (w, x, y, z) = (cos(θ/2), sin(θ/2) ω), scalar first",
            );
            value_row(
                ui,
                "−q",
                &vector_text(&neg),
                "−q gives the same matrix: quaternions cover rotations twice",
            );
        });
    ui.label(RichText::new("order (w, x, y, z), scalar first").weak());
}

/// The three rings of a gimbal for `order`: the outer ring turns about the first axis (of {s}), the
/// middle one about the second axis of the outer ring, the inner one about the third axis of the
/// middle ring. Each ring holds its own pivot axis and the next ring's pivot as diameters, so at
/// gimbal lock two rings lie in one plane.
fn draw_gimbal(scene: &mut Scene3d, order: EulerOrder, angles: [f64; 3], locked: bool) {
    let axes = order.axes();
    let f1 = elementary(axes[0], angles[0]);
    let f2 = f1 * elementary(axes[1], angles[1]);
    let f3 = f2 * elementary(axes[2], angles[2]);
    let frames = [f1, f2, f3];
    let radii = [1.35, 1.18, 1.01];
    let other = |a: Axis, b: Axis| {
        [Axis::X, Axis::Y, Axis::Z]
            .into_iter()
            .find(|c| *c != a && *c != b)
            .unwrap_or(Axis::X)
    };
    for n in 0..3 {
        let own = axes[n];
        let next = if n < 2 {
            axes[n + 1]
        } else {
            other(axes[2], axes[1])
        };
        let next = if next == own {
            other(own, axes[1])
        } else {
            next
        };
        let u = frames[n] * own.unit();
        let v = frames[n] * next.unit();
        let color = AXIS_COLORS[own.index()];
        let points: Vec<glam::Vec3> = (0..=72)
            .map(|s| {
                let t = f64::from(s) / 72.0 * std::f64::consts::TAU;
                space::v3(&((u * t.cos() + v * t.sin()) * radii[n]))
            })
            .collect();
        scene.polyline(&points, color, if locked { 4.0 } else { 3.0 });
        // Pivots on the ring's own axis.
        for sign in [-1.0, 1.0] {
            scene.sphere(space::v3(&(u * (sign * radii[n]))), 0.035, color);
        }
        let at = [1.9_f64, 1.2, 0.45][n];
        scene.label(
            space::v3(&((u * at.cos() + v * at.sin()) * (radii[n] + 0.1))),
            &format!("{} ring ({})", ["outer", "middle", "inner"][n], own.name()),
            color,
        );
    }
}

fn verdict(check: Option<&errata::ErratumCheck>) -> String {
    let Some(c) = check else {
        return "Not checked here: the rotation is (nearly) at the ZYZ singularity, where the printed \
                formulas divide by sin β = 0."
            .to_owned();
    };
    let numbers = format!(
        "notes' form off by {}, corrected form off by {}",
        format::number(c.notes_deviation, 3),
        format::number(c.corrected_deviation, 3)
    );
    if c.confirms(1e-6) {
        format!("Confirmed here: {numbers} ({}).", c.what)
    } else {
        format!("Here both forms agree ({numbers}); move the sliders to see them differ.")
    }
}

fn feedback_label(ui: &mut Ui, feedback: Option<&Feedback>) {
    let Some(feedback) = feedback else { return };
    let (text, color) = match feedback {
        Feedback::Correct(t) => (format!("✔ Correct. {t}"), Color32::from_rgb(60, 170, 90)),
        Feedback::Incorrect(t) => (format!("✘ Not yet. {t}"), ui.visuals().warn_fg_color),
        Feedback::Invalid(t) => (format!("? {t}"), ui.visuals().error_fg_color),
    };
    ui.label(RichText::new(text).color(color));
}

/// Checks typed angles (degrees) by rebuilding the matrix: any triple whose matrix is within
/// [`ANSWER_TOLERANCE`] of the task's is right (either solution, angles modulo 360°, any member of
/// the family at a gimbal lock).
pub fn check_euler_answer(task: &EulerTask, answer_deg: [f64; 3]) -> Feedback {
    let mine = euler_to_matrix(task.order, answer_deg.map(f64::to_radians));
    let off = angle_between(&mine, &task.matrix);
    let d = matrix_to_euler(task.order, &task.matrix);
    if off < ANSWER_TOLERANCE {
        let note = if d.is_singular() {
            "This R is at gimbal lock, so a whole family of angles is right; yours is one of them."
        } else {
            "The other solution would have been right too."
        };
        return Feedback::Correct(format!(
            "Your angles rebuild R to within {}. {note}",
            format::degrees(off)
        ));
    }
    for other in EulerOrder::ALL {
        if other != task.order
            && angle_between(
                &euler_to_matrix(other, answer_deg.map(f64::to_radians)),
                &task.matrix,
            ) < ANSWER_TOLERANCE
        {
            return Feedback::Incorrect(format!(
                "These are right in the order {}, but the task asks for {}.",
                other.name(),
                task.order.name()
            ));
        }
    }
    let [_, _, k] = task.order.axes();
    let col_mine = mine.column(k.index()).into_owned();
    let col_task = task.matrix.column(k.index()).into_owned();
    if (col_mine - col_task).norm() < 0.02 {
        return Feedback::Incorrect(format!(
            "α and β already put the {} axis where R puts it (column {} matches); γ is off.",
            k.name(),
            k.index() + 1
        ));
    }
    let hint = if d.is_singular() {
        "Look at column k of R (k the last axis): here it lies along the first axis, which tells you β; \
         then only one combination of α and γ matters."
    } else {
        "Start from the column of R that belongs to the last axis: it does not depend on γ and gives \
         β (and then α). γ comes last."
    };
    Feedback::Incorrect(format!(
        "Your angles give a matrix {} away from R. {hint}",
        format::degrees(off)
    ))
}

impl Lesson for EulerAngles {
    fn id(&self) -> &'static str {
        ID
    }

    fn title(&self) -> &'static str {
        "Euler angles and gimbal lock"
    }

    fn chapter(&self) -> Chapter {
        Chapter::RigidBodyMotion
    }

    fn summary(&self) -> &'static str {
        "Turn a body with three Euler angles in any of the twelve orders, read the same rotation as \
         ZYZ, ZYX, YZX, axis–angle and ±q, and see what is lost at gimbal lock."
    }

    fn ui(&mut self, ui: &mut Ui) {
        layout::two_pane(
            ui,
            self,
            "ea",
            &SidePanel::at_least(350.0, 300.0),
            Self::side_ui,
            |l, ui, ()| {
                let avail = ui.available_size();
                let h = (avail.y * 0.56).max(260.0);
                l.scene_ui(ui, EVec2::new(avail.x, h));
                egui::ScrollArea::vertical()
                    .id_salt("ea_central_scroll")
                    .show(ui, |ui| l.readings_ui(ui));
            },
            |l, ui| {
                Self::intro_ui(ui);
                let width = ui.available_width();
                l.scene_ui(ui, EVec2::new(width, (0.8 * width).clamp(240.0, 420.0)));
                l.controls_ui(ui);
                ui.separator();
                l.lock_ui(ui);
                ui.separator();
                l.readings_ui(ui);
                ui.separator();
                l.exercise_ui(ui);
                l.errata_ui(ui);
            },
        );
    }

    fn reset(&mut self) {
        *self = Self::default();
    }

    fn query_keys(&self) -> &'static [&'static str] {
        &["order", "angles", space::CAMERA_KEY, SEED_KEY]
    }

    fn to_query(&self) -> Vec<(String, String)> {
        let defaults = Self::default();
        let mut out = Vec::new();
        if self.order != defaults.order {
            out.push(("order".to_owned(), self.order.name().to_ascii_lowercase()));
        }
        let angles = format_list(self.angles.iter().map(|a| a.to_degrees()), 4);
        if angles != format_list(defaults.angles.iter().map(|a| a.to_degrees()), 4) {
            out.push(("angles".to_owned(), angles));
        }
        if let Some(c) = &self.camera {
            space::push_camera(&mut out, c, &Self::home_camera());
        }
        if self.seed != defaults.seed {
            out.push((SEED_KEY.to_owned(), self.seed.to_string()));
        }
        out
    }

    fn apply_query(&mut self, query: &Query) -> Vec<ParamIssue> {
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
        if let Some(a) = read_list(
            query,
            "angles",
            3,
            ANGLE_RANGE_DEG,
            "the three angles α, β, γ in degrees",
            &mut issues,
        ) {
            self.angles = [a[0], a[1], a[2]].map(f64::to_radians);
        }
        if let Some(c) = space::read_moved_camera(query, &Self::home_camera(), &mut issues) {
            self.camera = Some(c);
        }
        space::read_seed(query, &mut self.seed, &mut issues);
        issues
    }
}

#[cfg(test)]
#[allow(clippy::float_cmp, reason = "tests compare exact values on purpose")]
mod tests {
    use super::*;

    #[test]
    fn every_correct_answer_is_accepted() {
        for seed in 0..300 {
            let task = euler_task(seed);
            let d = matrix_to_euler(task.order, &task.matrix);
            let mut answers: Vec<[f64; 3]> = vec![task.angles_deg];
            for s in d.solutions() {
                let deg = s.map(f64::to_degrees);
                answers.push(deg);
                answers.push([deg[0] + 360.0, deg[1] - 360.0, deg[2] + 720.0]);
            }
            if let Some(lock) = d.gimbal_lock() {
                for last in [-100.0_f64, 17.0, 170.0] {
                    answers.push(
                        lock.solution_with_last(last.to_radians())
                            .map(f64::to_degrees),
                    );
                }
            }
            for a in answers {
                assert!(
                    check_euler_answer(&task, a).is_correct(),
                    "seed {seed}: {a:?}"
                );
            }
            let wrong = [
                task.angles_deg[0] + 20.0,
                task.angles_deg[1],
                task.angles_deg[2],
            ];
            let f = check_euler_answer(&task, wrong);
            assert!(!f.is_correct(), "seed {seed}");
        }
    }

    #[test]
    fn some_tasks_are_exactly_singular() {
        let singular = (0..200)
            .filter(|s| matrix_to_euler(euler_task(*s).order, &euler_task(*s).matrix).is_singular())
            .count();
        assert!((20..120).contains(&singular), "{singular}");
    }

    #[test]
    fn order_switch_keeps_the_rotation_and_lock_is_reached() {
        let mut l = EulerAngles::default();
        let r = l.matrix();
        for o in EulerOrder::ALL {
            l.set_order(o);
            assert!((l.matrix() - r).norm() < 1e-12, "{o:?}");
        }
        l.set_order(EulerOrder::Zyz);
        l.go_to_gimbal_lock();
        assert!(matrix_to_euler(EulerOrder::Zyz, &l.matrix()).is_singular());
        l.set_order(EulerOrder::Zyx);
        l.go_to_gimbal_lock();
        assert_eq!(l.angles()[1].abs(), PI / 2.0);
    }

    #[test]
    fn bad_parameters_are_reported() {
        for (url, name) in [
            ("order=abc", "order"),
            ("order=zzz", "order"),
            ("angles=1,2", "angles"),
            ("angles=1,2,400", "angles"),
            ("angles=1,NaN,3", "angles"),
            ("seed=1.5", "seed"),
            ("cam=a,b,c,d,e,f", "cam"),
        ] {
            let mut l = EulerAngles::default();
            let (q, _) = Query::parse(url);
            let issues = l.apply_query(&q);
            assert_eq!(issues.len(), 1, "{url}: {issues:?}");
            assert_eq!(issues[0].name, name);
            assert_eq!(l.angles(), EulerAngles::default().angles());
        }
    }
}
