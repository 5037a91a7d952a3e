//! The side panel and the main pane: the introduction, the preset and motion-space pickers, the
//! mechanism's name and why the criterion fails if it does, every number the criterion uses, the
//! formulas filled in with the verdict, the caveats, the lower-pair table, and the main pane's
//! layout.

use egui::{RichText, Ui};
use rbot_core::mobility::{
    JointKind, Mechanism, MobilityError, MobilityReport, MotionSpace, analyze,
};

use crate::widgets::{Notice, notice_ui, value_row};

use super::model::signed;
use super::{
    Mobility, Preset, effective_formula, general_formula, loop_formula, loops_formula, sum_formula,
};

impl Mobility {
    pub(super) fn intro_ui(ui: &mut Ui) {
        ui.heading("Mobility of mechanisms");
        ui.label(
            "How many inputs does a mechanism need before every body's position is fixed? \
             Grübler and Kutzbach count it: give each moving body the d freedoms of a free body \
             (d = 6 in space, d = 3 when everything moves in parallel planes or about one point), \
             then let each joint take away the d − f freedoms it forbids. With N bodies (the \
             ground included) and J joints this gives M = d(N − 1 − J) + Σf.",
        );
        ui.label(
            "Seen as a graph, each of the c = J − N + 1 independent loops must close, which is d \
             equations per loop: the same count reads M = Σf − d·c.",
        );
    }

    pub(super) fn presets_ui(&mut self, ui: &mut Ui) {
        ui.label(RichText::new("Mechanism").strong());
        ui.horizontal_wrapped(|ui| {
            for p in Preset::ALL {
                if ui
                    .selectable_label(self.preset == Some(p), p.label())
                    .clicked()
                {
                    self.load_preset(p);
                }
            }
        });
        ui.horizontal_wrapped(|ui| {
            ui.label("Motion space:");
            for (space, label) in [
                (MotionSpace::Planar, "Planar (d = 3)"),
                (MotionSpace::Spherical, "Spherical (d = 3)"),
                (MotionSpace::Spatial, "Spatial (d = 6)"),
            ] {
                if ui
                    .selectable_label(self.base.space == space, label)
                    .clicked()
                {
                    self.set_space(space);
                }
            }
        });
    }

    pub(super) fn lower_pairs_ui(ui: &mut Ui) {
        ui.label(RichText::new("Lower pairs").strong());
        egui::Grid::new("mob_pairs")
            .num_columns(3)
            .striped(true)
            .show(ui, |ui| {
                for h in ["pair", "f", "relative motion"] {
                    ui.label(RichText::new(h).strong());
                }
                ui.end_row();
                for k in JointKind::ALL {
                    ui.label(RichText::new(format!("{} {}", k.letter(), k.name())).monospace());
                    ui.label(RichText::new(k.freedoms().to_string()).monospace());
                    ui.label(k.description());
                    ui.end_row();
                }
            });
    }

    /// The mechanism's name, and why the criterion cannot be applied if it cannot.
    pub(super) fn heading_ui(
        ui: &mut Ui,
        m: &Mechanism,
        report: &Result<MobilityReport, MobilityError>,
    ) {
        ui.label(RichText::new(m.name.clone()).strong());
        if let Err(e) = report {
            notice_ui(
                ui,
                Notice::Error,
                &format!("The criterion cannot be applied: {e}."),
            );
        }
    }

    /// Every number the criterion uses, each labelled by its symbol.
    pub(super) fn numbers_ui(ui: &mut Ui, r: &MobilityReport) {
        egui::Grid::new("mob_numbers")
            .num_columns(2)
            .show(ui, |ui| {
                value_row(
                    ui,
                    "d",
                    &format!("{} ({})", r.d, r.space.name()),
                    "Freedoms of a free body: 6 in space, 3 in the plane or on the sphere",
                );
                value_row(
                    ui,
                    "N",
                    &r.bodies.to_string(),
                    "Bodies, the ground included",
                );
                value_row(ui, "J", &r.joints.to_string(), "Joints");
                value_row(
                    ui,
                    "Σf",
                    &r.sum_freedoms.to_string(),
                    "Freedoms of all joints together",
                );
                value_row(
                    ui,
                    "c",
                    &r.loops.to_string(),
                    "Independent loops of the graph, J − N + 1",
                );
                value_row(
                    ui,
                    "M",
                    &signed(r.mobility),
                    "Grübler–Kutzbach mobility, d(N − 1 − J) + Σf",
                );
                value_row(
                    ui,
                    "M (loop form)",
                    &signed(r.mobility_loop_form),
                    "The same count as Σf − d·c",
                );
                value_row(ui, "idle", &r.idle.to_string(), "Declared idle freedoms");
                value_row(
                    ui,
                    "redundant",
                    &r.redundant.to_string(),
                    "Declared redundant constraints",
                );
                value_row(ui, "M_eff", &signed(r.effective), "M − idle + redundant");
            });
    }

    /// The criterion filled in, both forms, the effective mobility and what it means.
    pub(super) fn formulas_ui(ui: &mut Ui, r: &MobilityReport) {
        for line in [
            sum_formula(r),
            loops_formula(r),
            general_formula(r),
            loop_formula(r),
            effective_formula(r),
        ] {
            ui.label(RichText::new(line).monospace());
        }
        ui.add_space(4.0);
        let verdict = match r.effective {
            0 => "M_eff = 0: a structure; nothing can move.".to_owned(),
            e if e < 0 => format!(
                "M_eff = {}: the count predicts a rigid structure with {} constraint{} to spare.",
                signed(e),
                e.unsigned_abs(),
                if e == -1 { "" } else { "s" }
            ),
            1 => {
                "M_eff = 1: one input (e.g. one joint angle) fixes where every body is.".to_owned()
            }
            e => format!(
                "M_eff = {e}: {e} independent inputs are needed to fix where every body is."
            ),
        };
        ui.label(RichText::new(verdict).strong());
    }

    pub(super) fn caveats_ui(
        ui: &mut Ui,
        m: &Mechanism,
        report: &Result<MobilityReport, MobilityError>,
    ) {
        let Ok(r) = report else { return };
        let has_any = !m.notes.is_empty()
            || !m.idle.is_empty()
            || !m.redundant.is_empty()
            || !r.warnings.is_empty();
        if !has_any {
            return;
        }
        ui.label(RichText::new("Caveats").strong());
        for n in &m.notes {
            notice_ui(ui, Notice::Info, n);
        }
        for e in &m.idle {
            notice_ui(
                ui,
                Notice::Info,
                &format!("Idle ({}): {}", e.count, e.reason),
            );
        }
        for e in &m.redundant {
            notice_ui(
                ui,
                Notice::Warning,
                &format!("Over-constrained, {} redundant: {}", e.count, e.reason),
            );
        }
        for w in &r.warnings {
            notice_ui(ui, Notice::Warning, w);
        }
    }

    pub(super) fn main_ui(&mut self, ui: &mut Ui) {
        let h = (ui.available_height() * 0.45).clamp(220.0, 380.0);
        self.graph_ui(ui, h);
        ui.separator();
        let m = self.mechanism();
        let report = analyze(&m);
        egui::ScrollArea::vertical()
            .id_salt("mob_main_scroll")
            .show(ui, |ui| {
                Self::heading_ui(ui, &m, &report);
                if let Ok(r) = &report {
                    Self::formulas_ui(ui, r);
                }
                ui.add_space(6.0);
                if let Ok(r) = &report {
                    ui.columns(2, |c| {
                        Self::numbers_ui(&mut c[0], r);
                        c[0].add_space(6.0);
                        Self::caveats_ui(&mut c[0], &m, &report);
                        self.joints_ui(&mut c[1]);
                    });
                } else {
                    self.joints_ui(ui);
                }
                ui.separator();
                Self::lower_pairs_ui(ui);
            });
    }
}
