//! The matrix checker: a typed 3 × 3 or 4 × 4 matrix read from text (and its URL form), the preset
//! matrices, and the verdict shown — a rotation or a rigid transform, or why not and the nearest one.

use egui::{RichText, Ui};
use nalgebra::{Matrix3, Matrix4, SMatrix};
use rbot_core::errata;
use rbot_core::se3;
use rbot_core::so3;

use super::{CHECK_TOLERANCE, MAX_MATRIX_TEXT, truncate_bytes};
use crate::format;
use crate::space::{matrix_grid, vector_text};
use crate::url_state::{MAX_VALUE_LEN, format_number};
use crate::widgets::{Notice, notice_ui, value_row};

/// A matrix typed into the checker.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TypedMatrix {
    /// A 3 × 3 matrix (checked as a rotation).
    M3(Matrix3<f64>),
    /// A 4 × 4 matrix (checked as a rigid transform).
    M4(Matrix4<f64>),
}

/// Reads a 3 × 3 or 4 × 4 matrix: one row per line (or rows separated by `;`), entries separated by
/// spaces or commas; `−` is read as a minus sign. `inf` and `NaN` are read (the checks say why they
/// are not allowed).
///
/// # Errors
/// A sentence for the student: too long, empty, a row of the wrong length, an entry that is not a
/// number, or a shape other than 3 × 3 and 4 × 4.
pub fn parse_matrix(text: &str) -> Result<TypedMatrix, String> {
    if text.len() > MAX_MATRIX_TEXT {
        return Err(format!(
            "The text is {} bytes long; the checker reads at most {MAX_MATRIX_TEXT}.",
            text.len()
        ));
    }
    let mut rows: Vec<Vec<f64>> = Vec::new();
    for (i, line) in text
        .split(['\n', ';'])
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .enumerate()
    {
        if i >= 4 {
            return Err(
                "There are more than 4 rows: type a 3 × 3 or a 4 × 4 matrix, one row per line."
                    .to_owned(),
            );
        }
        let mut row = Vec::new();
        for (j, entry) in line
            .split(|c: char| c == ',' || c.is_whitespace())
            .filter(|e| !e.is_empty())
            .enumerate()
        {
            if j >= 4 {
                return Err(format!(
                    "Row {} has more than 4 entries: a 3 × 3 or 4 × 4 matrix has 3 or 4 per row.",
                    i + 1
                ));
            }
            let cleaned = entry.replace('−', "-");
            let value: f64 = cleaned.parse().map_err(|_| {
                let shown: String = entry.chars().take(16).collect();
                format!("Row {}, entry {}: “{shown}” is not a number.", i + 1, j + 1)
            })?;
            row.push(value);
        }
        rows.push(row);
    }
    let n = rows.len();
    if n == 0 {
        return Err("Type a matrix: one row per line, entries separated by spaces.".to_owned());
    }
    if n < 3 {
        return Err(format!(
            "Only {n} row{} found: a 3 × 3 or a 4 × 4 matrix is needed.",
            if n == 1 { "" } else { "s" }
        ));
    }
    if let Some((i, r)) = rows.iter().enumerate().find(|(_, r)| r.len() != n) {
        return Err(format!(
            "Row {} has {} entries but there are {n} rows: the matrix must be square ({n} × {n}).",
            i + 1,
            r.len()
        ));
    }
    Ok(if n == 3 {
        TypedMatrix::M3(Matrix3::from_fn(|r, c| rows[r][c]))
    } else {
        TypedMatrix::M4(Matrix4::from_fn(|r, c| rows[r][c]))
    })
}

/// The checker's text in URL form: rows joined by `;`, entries by `,`.
pub fn matrix_text_to_param(text: &str) -> String {
    text.split(['\n', ';'])
        .map(|line| {
            line.split(|c: char| c == ',' || c.is_whitespace())
                .filter(|e| !e.is_empty())
                .collect::<Vec<_>>()
                .join(",")
        })
        .filter(|l| !l.is_empty())
        .collect::<Vec<_>>()
        .join(";")
}

/// The checker's text from its URL form: one row per line, entries separated by spaces.
pub fn matrix_text_from_param(param: &str) -> String {
    param
        .split(';')
        .map(|row| {
            row.split(',')
                .map(str::trim)
                .filter(|e| !e.is_empty())
                .collect::<Vec<_>>()
                .join(" ")
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// Preset matrices of the checker: button label, hover text, matrix text.
pub(super) const MATRIX_PRESETS: [(&str, &str, &str); 7] = [
    (
        "Lab (3.4.28)",
        "The notes' lab matrix diag(1, −1, 0): det 0, not a rotation",
        "1 0 0\n0 -1 0\n0 0 0",
    ),
    (
        "diag(1, −1, −1)",
        "A half turn about x: a rotation",
        "1 0 0\n0 -1 0\n0 0 -1",
    ),
    (
        "Mirror",
        "diag(1, 1, −1): orthogonal but a reflection",
        "1 0 0\n0 1 0\n0 0 -1",
    ),
    (
        "Rounded",
        "Rz(45°) typed with one decimal: not quite orthogonal",
        "0.7 -0.7 0\n0.7 0.7 0\n0 0 1",
    ),
    (
        "Scaled",
        "2 I: orthogonal directions but lengths doubled",
        "2 0 0\n0 2 0\n0 0 2",
    ),
    (
        "4×4 rigid",
        "Rz(90°) with the translation (1, 2, 3)",
        "0 -1 0 1\n1 0 0 2\n0 0 1 3\n0 0 0 1",
    ),
    (
        "4×4 bad row",
        "A transform whose bottom row is not [0 0 0 1]",
        "1 0 0 1\n0 1 0 2\n0 0 1 3\n0 0 1 1",
    ),
];

impl super::HomogeneousTransforms {
    pub(super) fn checker_ui(&mut self, ui: &mut Ui) {
        ui.label(RichText::new("Matrix checker").strong());
        ui.label(
            "Type or paste a 3 × 3 or 4 × 4 matrix, one row per line, entries separated by spaces or \
             commas. The checker says whether it is a rotation (3 × 3) or a rigid transform (4 × 4), \
             and if not, why — and shows the nearest one.",
        );
        ui.horizontal_wrapped(|ui| {
            for (label, hint, text) in MATRIX_PRESETS {
                if ui.button(label).on_hover_text(hint).clicked() {
                    text.clone_into(&mut self.matrix_text);
                }
            }
        });
        let name = ui.label("matrix");
        ui.add(
            egui::TextEdit::multiline(&mut self.matrix_text)
                .code_editor()
                .desired_rows(4)
                .desired_width(ui.available_width())
                .char_limit(MAX_MATRIX_TEXT),
        )
        .labelled_by(name.id);
        if self.matrix_text.len() > MAX_MATRIX_TEXT {
            let cut = truncate_bytes(&self.matrix_text, MAX_MATRIX_TEXT).to_owned();
            self.matrix_text = cut;
        }
        if matrix_text_to_param(&self.matrix_text).len() > MAX_VALUE_LEN {
            notice_ui(
                ui,
                Notice::Info,
                &format!(
                    "This text is too long for a link (more than {MAX_VALUE_LEN} bytes), so “Copy \
                     link” will leave it out."
                ),
            );
        }
        match parse_matrix(&self.matrix_text) {
            Err(e) => {
                notice_ui(ui, Notice::Error, &e);
            }
            Ok(TypedMatrix::M3(m)) => rotation_verdict_ui(ui, &m),
            Ok(TypedMatrix::M4(m)) => transform_verdict_ui(ui, &m),
        }
    }
}

fn rotation_verdict_ui(ui: &mut Ui, m: &Matrix3<f64>) {
    match so3::check_rotation_with(m, CHECK_TOLERANCE) {
        Ok(()) => {
            let d = so3::log_details(m);
            let axis = d
                .axis
                .map_or_else(|| "none (R = I)".to_owned(), |a| vector_text(a.as_slice()));
            notice_ui(
                ui,
                Notice::Info,
                &format!(
                    "A rotation (to within {}): RᵀR = I and det R = {}. It turns by {} about {axis}.",
                    format_number(CHECK_TOLERANCE, 6),
                    format::number(m.determinant(), 4),
                    format::degrees(d.theta)
                ),
            );
        }
        Err(e) => {
            notice_ui(ui, Notice::Warning, &format!("Not a rotation: {e}."));
            if *m == errata::notes_lab_matrix() {
                ui.label(
                    RichText::new(format!(
                        "Erratum {}: the notes say “{}”. {}.",
                        errata::LAB_MATRIX.location,
                        errata::LAB_MATRIX.notes_say,
                        errata::LAB_MATRIX.correct
                    ))
                    .weak(),
                );
            }
            nearest_ui(ui, m, &so3::project(m), so3::distance(m), "rotation");
        }
    }
}

fn transform_verdict_ui(ui: &mut Ui, m: &Matrix4<f64>) {
    match se3::check_transform_with(m, CHECK_TOLERANCE) {
        Ok(()) => {
            let (r, p) = se3::parts(m);
            let d = so3::log_details(&r);
            notice_ui(
                ui,
                Notice::Info,
                &format!(
                    "A rigid transform (to within {}): it turns by {} and moves the origin to {}.",
                    format_number(CHECK_TOLERANCE, 6),
                    format::degrees(d.theta),
                    vector_text(p.as_slice())
                ),
            );
        }
        Err(e) => {
            notice_ui(ui, Notice::Warning, &format!("Not a rigid transform: {e}."));
            nearest_ui(ui, m, &se3::project(m), se3::distance(m), "rigid transform");
        }
    }
}

fn nearest_ui<const N: usize>(
    ui: &mut Ui,
    m: &SMatrix<f64, N, N>,
    nearest: &SMatrix<f64, N, N>,
    distance: f64,
    what: &str,
) {
    if !m.iter().all(|x| x.is_finite()) {
        ui.label("With a non-finite entry there is no nearest one to show.");
        return;
    }
    ui.label(format!(
        "The nearest {what} (rotation block projected by the SVD):"
    ));
    matrix_grid(ui, &format!("ht_nearest_{N}"), nearest, 3);
    egui::Grid::new(format!("ht_nearest_values_{N}"))
        .num_columns(2)
        .show(ui, |ui| {
            value_row(
                ui,
                "‖M − nearest‖",
                &format::number((m - nearest).norm(), 3),
                "Frobenius distance to the nearest one",
            );
            value_row(
                ui,
                "distance (MR)",
                &format::number(distance, 3),
                "Modern Robotics' DistanceToSO3/SE3: ‖RᵀR − I‖ (and bottom row), ∞ when det R ≤ 0 — \
                 no path of rotations reaches a matrix whose determinant is not positive",
            );
        });
}
