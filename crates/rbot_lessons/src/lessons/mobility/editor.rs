//! The body–joint graph editor: adding and removing bodies and joints (an edited preset becomes a
//! custom mechanism), declaring idle freedoms and redundant constraints, and their controls — the
//! new joint's kind and bodies, the joint list with its Remove buttons, the exceptions.

use egui::{RichText, Ui};
use rbot_core::mobility::{Joint, JointKind, MotionSpace};

use crate::widgets::{Notice, notice_ui};

use super::{MAX_BODIES, MAX_DECLARED, MAX_JOINTS, Mobility};

impl Mobility {
    /// Sets the motion space.
    pub fn set_space(&mut self, space: MotionSpace) {
        if self.base.space != space {
            self.base.space = space;
            self.message = None;
            self.edited();
        }
    }

    /// Adds a body (not yet joined to anything) and picks it as the second body of the next joint.
    pub fn add_body(&mut self) {
        if self.base.bodies >= MAX_BODIES {
            self.message = Some(format!(
                "The editor holds at most {MAX_BODIES} bodies (ground included)."
            ));
            return;
        }
        self.base.bodies += 1;
        self.message = None;
        self.edited();
        self.new_b = self.base.bodies - 1;
        self.new_a = self.new_a.min(self.new_b.saturating_sub(1));
    }

    /// Removes the highest-numbered body and every joint on it (the ground stays).
    pub fn remove_last_body(&mut self) {
        if self.base.bodies <= 1 {
            self.message = Some("The ground (body 0) cannot be removed.".to_owned());
            return;
        }
        let last = self.base.bodies - 1;
        self.base.joints.retain(|j| j.a != last && j.b != last);
        self.base.bodies -= 1;
        self.message = None;
        self.edited();
    }

    /// Sets the joint to add next.
    pub fn choose_joint(&mut self, kind: JointKind, a: usize, b: usize) {
        self.new_kind = kind;
        self.new_a = a;
        self.new_b = b;
        self.normalize();
    }

    /// Adds the chosen joint (`new_kind` between `new_a` and `new_b`).
    pub fn add_joint(&mut self) {
        let (a, b) = (self.new_a, self.new_b);
        if a == b {
            self.message = Some(format!(
                "A joint connects two different bodies; both ends are body {a}."
            ));
            return;
        }
        if a >= self.base.bodies || b >= self.base.bodies {
            self.message = Some("Pick two existing bodies.".to_owned());
            return;
        }
        if self.base.joints.len() >= MAX_JOINTS {
            self.message = Some(format!("The editor holds at most {MAX_JOINTS} joints."));
            return;
        }
        self.base.joints.push(Joint::new(self.new_kind, a, b));
        self.message = None;
        self.edited();
    }

    /// Removes joint `i` (0-based; shown as `j{i + 1}`).
    pub fn remove_joint(&mut self, i: usize) {
        if i < self.base.joints.len() {
            self.base.joints.remove(i);
            self.message = None;
            self.edited();
        }
    }

    /// Declares idle freedoms and redundant constraints (kept within `Σf` and `d·c`).
    pub fn declare(&mut self, idle: u32, redundant: u32) {
        self.idle = idle;
        self.redundant = redundant;
        self.normalize();
    }

    pub(super) fn editor_ui(&mut self, ui: &mut Ui) {
        ui.label(RichText::new("Edit").strong());
        ui.horizontal_wrapped(|ui| {
            ui.label(format!("{} bodies (0 is the ground)", self.base.bodies));
            if ui.button("Add body").clicked() {
                self.add_body();
            }
            if ui.button("Remove last body").clicked() {
                self.remove_last_body();
            }
        });
        ui.horizontal_wrapped(|ui| {
            ui.label("New joint:");
            for k in JointKind::ALL {
                if ui
                    .selectable_label(self.new_kind == k, k.letter().to_string())
                    .on_hover_text(format!(
                        "{}, f = {}: {}",
                        k.name(),
                        k.freedoms(),
                        k.description()
                    ))
                    .clicked()
                {
                    self.new_kind = k;
                }
            }
        });
        let k = self.new_kind;
        ui.label(
            RichText::new(format!(
                "{} {}, f = {}: {}",
                k.letter(),
                k.name(),
                k.freedoms(),
                k.description()
            ))
            .weak(),
        );
        let last = self.base.bodies.saturating_sub(1);
        ui.horizontal_wrapped(|ui| {
            let l = ui.label("from body");
            ui.add(egui::DragValue::new(&mut self.new_a).range(0..=last))
                .labelled_by(l.id);
            let l = ui.label("to body");
            ui.add(egui::DragValue::new(&mut self.new_b).range(0..=last))
                .labelled_by(l.id);
            if ui.button("Add joint").clicked() {
                self.add_joint();
            }
        });
        ui.label(
            RichText::new("Or click two bodies in the graph (green ring: from, blue ring: to).")
                .weak(),
        );
        if let Some(m) = &self.message {
            notice_ui(ui, Notice::Info, m);
        }
    }

    pub(super) fn joints_ui(&mut self, ui: &mut Ui) {
        ui.label(RichText::new(format!("Joints (J = {})", self.base.joints.len())).strong());
        if self.base.joints.is_empty() {
            ui.label("No joints yet.");
            return;
        }
        let mut remove = None;
        egui::Grid::new("mob_joints")
            .num_columns(2)
            .striped(true)
            .show(ui, |ui| {
                for (i, j) in self.base.joints.iter().enumerate() {
                    ui.label(
                        RichText::new(format!(
                            "j{}  {}  {} – {}  f = {}",
                            i + 1,
                            j.kind.letter(),
                            j.a,
                            j.b,
                            j.kind.freedoms()
                        ))
                        .monospace(),
                    );
                    if ui.small_button(format!("Remove j{}", i + 1)).clicked() {
                        remove = Some(i);
                    }
                    ui.end_row();
                }
            });
        if let Some(i) = remove {
            self.remove_joint(i);
        }
    }

    pub(super) fn exceptions_ui(&mut self, ui: &mut Ui) {
        ui.label(RichText::new("Known exceptions").strong());
        let (max_idle, max_red) = self.bounds().unwrap_or((MAX_DECLARED, MAX_DECLARED));
        let (mut idle, mut red) = (self.idle, self.redundant);
        ui.horizontal_wrapped(|ui| {
            let l = ui
                .label("idle freedoms")
                .on_hover_text("Freedoms that move nothing of interest, e.g. a rod spinning between two ball joints");
            ui.add(egui::DragValue::new(&mut idle).range(0..=max_idle))
                .labelled_by(l.id);
            let l = ui.label("redundant constraints").on_hover_text(
                "Closure equations that the geometry satisfies by itself (parallel axes, Bennett's proportions)",
            );
            ui.add(egui::DragValue::new(&mut red).range(0..=max_red))
                .labelled_by(l.id);
        });
        if (idle, red) != (self.idle, self.redundant) {
            self.declare(idle, red);
        }
    }
}
