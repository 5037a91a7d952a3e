//! The side panel: the introduction, loading (the robot picker, the file dialog, dropped files and
//! pasted text, the load message), the summary of the file, the chain joint by joint (click to
//! select, hover to highlight), the selected joint's axis and screws, the screw tables `S`, `B` and
//! `M`, the tool pose `T(θ)`, and the file's source.

use egui::{RichText, Ui};
use nalgebra::{DMatrix, Vector3};
use rbot_core::kinematics;
use rbot_core::robot::JointKind;
use rbot_core::se3;

use super::model::{joint_rows, link_shapes, rpy_of, tool_offset};
use super::{ACCEPTED_FILES, MAX_SOURCE_SHOWN, UrdfViewer};
use crate::files::{self, FileInbox};
use crate::format::compact;
use crate::robot_view::{self, RobotSource};
use crate::space::{matrix_grid, vector_text};
use crate::widgets::{Notice, matrix_ui, notice_ui, value_row};

fn degrees_vector(v: &Vector3<f64>) -> String {
    format!(
        "({}°, {}°, {}°)",
        crate::url_state::format_number(v.x.to_degrees(), 1),
        crate::url_state::format_number(v.y.to_degrees(), 1),
        crate::url_state::format_number(v.z.to_degrees(), 1)
    )
}

fn limits_text(kind: JointKind, limits: Option<(f64, f64)>) -> String {
    match (kind, limits) {
        (_, None) => "no limits".to_owned(),
        (JointKind::Revolute, Some((lo, hi))) => format!(
            "{}° to {}°",
            crate::url_state::format_number(lo.to_degrees(), 1),
            crate::url_state::format_number(hi.to_degrees(), 1)
        ),
        (JointKind::Prismatic, Some((lo, hi))) => format!(
            "{} m to {} m",
            crate::url_state::format_number(lo, 3),
            crate::url_state::format_number(hi, 3)
        ),
    }
}

impl UrdfViewer {
    pub(super) fn handle_files(&mut self, ui: &Ui) {
        let inbox = FileInbox::global(ui.ctx());
        inbox.collect_dropped(ui.ctx());
        while let Some(file) = inbox.take() {
            self.load_file(file);
        }
    }

    pub(super) fn intro_ui(ui: &mut Ui) {
        ui.heading("URDF: a robot described in a file");
        ui.label(
            "A URDF file (the Unified Robot Description Format of ROS) lists links and the joints \
             between them. Each <joint> names a parent and a child link, places the joint frame in the \
             parent's frame with <origin xyz rpy> (rpy: roll, pitch, yaw about the fixed x, y, z axes, \
             so R = Rz(yaw)·Ry(pitch)·Rx(roll)), and gives the <axis> in that joint frame. Multiplying \
             the origins from the base outwards gives every joint frame at home, and from it the \
             screw axes of the product of exponentials.",
        );
    }

    pub(super) fn load_ui(&mut self, ui: &mut Ui) {
        ui.horizontal_wrapped(|ui| {
            let mut current = self.preset();
            let loaded = match &self.source {
                RobotSource::Loaded(r) => Some(r.name().to_owned()),
                RobotSource::Preset(_) => None,
            };
            if robot_view::preset_picker(ui, "urdf_robot", &mut current, loaded.as_deref())
                && let Some(p) = current
            {
                self.set_preset(p);
            }
            if files::picker_available(ui.ctx())
                && ui
                    .button("Open a URDF file…")
                    .on_hover_text("Choose a .urdf file on this computer")
                    .clicked()
            {
                files::request_pick(ui.ctx(), ACCEPTED_FILES);
            }
        });
        ui.collapsing("Paste or drop a URDF file", |ui| {
            ui.label(
                "Drop a .urdf file anywhere on the window, or paste its text here. Revolute, continuous, \
                 prismatic and fixed joints of one serial chain are read; meshes are drawn as capsules.",
            );
            ui.add(
                egui::TextEdit::multiline(&mut self.paste)
                    .desired_rows(3)
                    .desired_width(f32::INFINITY)
                    .hint_text("<robot name=\"…\"> … </robot>"),
            );
            if ui.button("Load the pasted URDF").clicked() {
                let text = std::mem::take(&mut self.paste);
                self.load_urdf_text(&text, "the pasted text");
                if matches!(self.status, Some((Notice::Error, _))) {
                    self.paste = text;
                }
            }
        });
        if let Some((kind, text)) = &self.status {
            notice_ui(ui, *kind, text);
        }
    }

    pub(super) fn summary_ui(&self, ui: &mut Ui) {
        egui::Grid::new("urdf_summary")
            .num_columns(2)
            .spacing([12.0, 2.0])
            .show(ui, |ui| {
                value_row(
                    ui,
                    "robot name",
                    self.robot.name(),
                    "The file's <robot name>.",
                );
                value_row(
                    ui,
                    "file",
                    &self.origin,
                    "Where the text under View source came from.",
                );
                value_row(
                    ui,
                    "movable joints",
                    &format!("{} ({})", self.robot.dof(), self.robot.kinds()),
                    "Revolute (R) and prismatic (P) joints of the chain, base first; continuous joints are \
                     revolute without limits. Fixed joints are folded into the frames after them.",
                );
                value_row(
                    ui,
                    "shapes drawn",
                    &self.robot.visuals().len().to_string(),
                    "Boxes, cylinders and spheres from the <visual> elements; a mesh becomes a capsule.",
                );
            });
    }

    pub(super) fn tree_ui(&mut self, ui: &mut Ui) {
        ui.label(RichText::new("The chain in the file").strong());
        ui.label(
            "Links and movable joints from the base outwards. Fixed joints are not listed: the parser \
             folds each into the frames after it (so an origin below can be several origins of the \
             file multiplied), and link names are not kept — link i is what joint i moves, with \
             everything fixed to it. Click a joint to select it; hover to find its axis in the view.",
        );
        let rows = joint_rows(&self.robot);
        let highlight = self.highlight();
        let mut hovered = None;
        egui::Frame::group(ui.style()).show(ui, |ui| {
            ui.set_width(ui.available_width());
            ui.label(
                RichText::new(format!(
                    "link 0 (the base, frame {{s}}): {}",
                    link_shapes(&self.robot, 0)
                ))
                .weak(),
            );
            for (i, row) in rows.iter().enumerate() {
                let symbol = match row.kind {
                    JointKind::Revolute => "θ",
                    JointKind::Prismatic => "d",
                };
                let title = format!("joint {}: {}", i + 1, row.name);
                let mut text = RichText::new(&title).strong();
                if highlight == Some(i) {
                    text = text.color(robot_view::HIGHLIGHT);
                }
                let response = ui.horizontal_wrapped(|ui| {
                    let r = ui.selectable_label(self.selected == Some(i), text);
                    ui.label(format!(
                        "{}, {symbol}{}, {}",
                        row.type_name(),
                        i + 1,
                        limits_text(row.kind, row.limits)
                    ));
                    r
                });
                let r = response.inner;
                if r.clicked() {
                    self.selected = if self.selected == Some(i) {
                        None
                    } else {
                        Some(i)
                    };
                }
                let details = ui
                    .indent(("urdf_joint_details", i), |ui| {
                        ui.label(format!(
                            "origin xyz {} m, rpy {} in {}; axis {} in the joint frame",
                            compact(row.xyz.as_slice()),
                            degrees_vector(&row.rpy),
                            if i == 0 {
                                "the base frame".to_owned()
                            } else {
                                format!("joint {i}'s frame")
                            },
                            compact(row.axis.as_slice()),
                        ))
                    })
                    .inner;
                if r.hovered() || details.hovered() || response.response.hovered() {
                    hovered = Some(i);
                }
                ui.label(
                    RichText::new(format!(
                        "link {}: {}",
                        i + 1,
                        link_shapes(&self.robot, i + 1)
                    ))
                    .weak(),
                );
            }
            let tool = tool_offset(&self.robot);
            let (r, p) = se3::parts(&tool);
            ui.label(
                RichText::new(format!(
                    "tool frame {{b}} (M): xyz {} m, rpy {} in joint {}'s frame",
                    compact(p.as_slice()),
                    degrees_vector(&rpy_of(&r)),
                    self.robot.dof()
                ))
                .weak(),
            );
        });
        if hovered.is_some() {
            self.hover_seen = hovered;
        }
    }

    pub(super) fn selected_ui(&self, ui: &mut Ui) {
        let Some(i) = self.selected.filter(|&i| i < self.robot.dof()) else {
            return;
        };
        let rows = joint_rows(&self.robot);
        let row = &rows[i];
        let s = self.robot.space_screw(i);
        let b = self.robot.body_screws().column(i).into_owned();
        ui.label(RichText::new(format!("Selected: joint {} ({})", i + 1, row.name)).strong());
        egui::Grid::new("urdf_selected")
            .num_columns(2)
            .spacing([12.0, 2.0])
            .show(ui, |ui| {
                let (name, explanation) = match row.kind {
                    JointKind::Revolute => (
                        "ω (axis in {s})",
                        "The joint frame's rotation at home applied to the file's <axis>.",
                    ),
                    JointKind::Prismatic => (
                        "v (slide direction in {s})",
                        "The joint frame's rotation at home applied to the file's <axis>.",
                    ),
                };
                value_row(ui, name, &compact(row.axis_space.as_slice()), explanation);
                value_row(
                    ui,
                    "q (joint origin in {s})",
                    &compact(row.point.as_slice()),
                    "The product of the origins from the base down to this joint, at home.",
                );
                value_row(
                    ui,
                    "selected S",
                    &compact(s.as_slice()),
                    "[ω; v] with v = −ω × q (revolute), or [0; v] (prismatic).",
                );
                value_row(
                    ui,
                    "selected B",
                    &compact(b.as_slice()),
                    "The same axis seen from the tool at home: B = Ad_(M⁻¹) S.",
                );
            });
    }

    pub(super) fn screws_ui(&self, ui: &mut Ui) {
        let n = self.robot.dof();
        let highlight = self.highlight();
        ui.label(RichText::new("Screw axes extracted from the file").strong());
        ui.label(
            "One column per movable joint, angular part first: rows ωx, ωy, ωz, then vx, vy, vz. A \
             revolute joint about ω through q has S = [ω; −ω × q]; a prismatic joint along v has \
             S = [0; v]. All at home (θ = 0), in the base frame {s}.",
        );
        let last = robot_view::subscript_digits(n);
        let table = |ui: &mut Ui, id: &str, name: &str, m: &nalgebra::Matrix6xX<f64>| {
            let dm = DMatrix::from_column_slice(6, m.ncols(), m.as_slice());
            egui::ScrollArea::horizontal()
                .id_salt(format!("{id}_scroll"))
                .show(ui, |ui| {
                    ui.horizontal(|ui| {
                        ui.label(RichText::new(format!("[{name}₁ … {name}{last}] =")).monospace());
                        matrix_ui(ui, id, &dm, highlight);
                    });
                });
        };
        table(ui, "urdf_space", "S", self.robot.space_screws());
        ui.label("The tool frame at home, M (the tool-named link, or the last link):");
        matrix_grid(ui, "urdf_home", self.robot.home(), 3);
        ui.label(
            "The body screw axes, Bᵢ = Ad_(M⁻¹) Sᵢ (the same axes seen from the tool at home):",
        );
        table(ui, "urdf_body", "B", self.robot.body_screws());
    }

    pub(super) fn pose_ui(&self, ui: &mut Ui) {
        match kinematics::fk_space(&self.robot, &self.theta) {
            Ok(t) => {
                ui.label(RichText::new("Tool pose T(θ) = e^[S₁]θ₁ ⋯ e^[Sₙ]θₙ M").strong());
                matrix_grid(ui, "urdf_t", &t, 3);
                egui::Grid::new("urdf_pose")
                    .num_columns(2)
                    .spacing([12.0, 2.0])
                    .show(ui, |ui| {
                        value_row(
                            ui,
                            "tool position p",
                            &vector_text(se3::parts(&t).1.as_slice()),
                            "Where the tool frame's origin is, in {s}, metres.",
                        );
                    });
            }
            Err(e) => {
                notice_ui(ui, Notice::Error, &e.to_string());
            }
        }
    }

    pub(super) fn source_ui(&self, ui: &mut Ui) {
        let lines = self.text.lines().count();
        egui::CollapsingHeader::new(format!(
            "View source ({lines} lines, {} bytes)",
            self.text.len()
        ))
        .id_salt("urdf_source")
        .show(ui, |ui| {
            let shown = shown_prefix(&self.text, MAX_SOURCE_SHOWN);
            egui::ScrollArea::both()
                .id_salt("urdf_source_scroll")
                .max_height(320.0)
                .show(ui, |ui| {
                    let mut view: &str = shown;
                    ui.add(
                        egui::TextEdit::multiline(&mut view)
                            .code_editor()
                            .desired_width(f32::INFINITY),
                    );
                });
            if shown.len() < self.text.len() {
                ui.label(format!(
                    "Only the first {} of {} bytes are shown.",
                    shown.len(),
                    self.text.len()
                ));
            }
        });
    }
}

/// The longest prefix of `text` of at most `max` bytes that ends at a character boundary.
pub(super) fn shown_prefix(text: &str, max: usize) -> &str {
    if text.len() <= max {
        return text;
    }
    let mut end = max;
    while !text.is_char_boundary(end) {
        end -= 1;
    }
    &text[..end]
}
