//! The values and notices of each subproblem: the numbers the solution is built from, the
//! solutions, and why there are none, one or infinitely many. The subproblem panel and the elbow
//! walk-through show the same rows.

use egui::Ui;
use rbot_core::ik::{Solutions, Subproblem1, Subproblem2, Subproblem3};

use super::model::reason_text;
use crate::format;
use crate::space::vector_text;
use crate::widgets::{Notice, notice_ui, value_row};

fn count_text(count: Option<usize>) -> String {
    match count {
        None => "infinitely many".to_owned(),
        Some(0) => "none".to_owned(),
        Some(n) => n.to_string(),
    }
}

fn scalar(x: f64) -> String {
    format::number(x, 4)
}

pub(super) fn sp1_values_ui(ui: &mut Ui, id: &str, sp: &Subproblem1, name: &str) {
    egui::Grid::new(id).num_columns(2).show(ui, |ui| {
        value_row(
            ui,
            "ω (unit)",
            &vector_text(sp.omega.as_slice()),
            "The axis direction, normalised.",
        );
        value_row(
            ui,
            "ωᵀu, ωᵀv",
            &format!(
                "{}, {}",
                scalar(sp.omega.dot(&sp.u)),
                scalar(sp.omega.dot(&sp.v))
            ),
            "The heights of p and q along the axis (u = p − r, v = q − r): they must be equal.",
        );
        value_row(
            ui,
            "‖u′‖, ‖v′‖",
            &format!("{}, {}", scalar(sp.u_proj.norm()), scalar(sp.v_proj.norm())),
            "The distances of p and q from the axis: they must be equal too.",
        );
        angle_solutions_rows(ui, &sp.solutions, name);
    });
}

/// The rows of a subproblem solved by angles θ (subproblems 1 and 3): how many, then each in degrees.
fn angle_solutions_rows(ui: &mut Ui, solutions: &Solutions<f64>, name: &str) {
    value_row(
        ui,
        "solutions",
        &count_text(solutions.count()),
        "How many angles θ in (−180°, 180°] solve the equation.",
    );
    match solutions {
        Solutions::Finite(ts) => {
            for (k, t) in ts.iter().enumerate() {
                value_row(
                    ui,
                    &format!("{name} (solution {})", k + 1),
                    &format::degrees(*t),
                    "In degrees, wrapped to (−180°, 180°].",
                );
            }
        }
        Solutions::Infinite(_) => {
            value_row(
                ui,
                name,
                "any angle (0° is used)",
                "Every angle solves the equation.",
            );
        }
        Solutions::NoSolution(_) => {}
    }
}

pub(super) fn sp2_values_ui(ui: &mut Ui, id: &str, sp: &Subproblem2, names: [&str; 2]) {
    egui::Grid::new(id).num_columns(2).show(ui, |ui| {
        value_row(
            ui,
            "ω₁ᵀω₂",
            &scalar(sp.omega1.dot(&sp.omega2)),
            "The cosine of the angle between the (normalised) axes.",
        );
        value_row(
            ui,
            "‖u‖, ‖v‖",
            &format!("{}, {}", scalar(sp.u.norm()), scalar(sp.v.norm())),
            "The distances of p and q from r, where the axes meet: they must be equal.",
        );
        value_row(
            ui,
            "α, β",
            &format!("{}, {}", scalar(sp.alpha), scalar(sp.beta)),
            "α = ((ω₁ᵀω₂) ω₂ᵀu − ω₁ᵀv)/((ω₁ᵀω₂)² − 1), β = ((ω₁ᵀω₂) ω₁ᵀv − ω₂ᵀu)/((ω₁ᵀω₂)² − 1).",
        );
        value_row(
            ui,
            "γ²",
            &scalar(sp.gamma_squared),
            "γ² = (‖u‖² − α² − β² − 2αβ ω₁ᵀω₂)/‖ω₁ × ω₂‖²: negative when the circles do not meet, zero when \
             they touch.",
        );
        value_row(
            ui,
            "solutions",
            &count_text(sp.solutions.count()),
            "How many pairs of angles solve the equation.",
        );
        let pair = |t: &[f64; 2]| {
            format!(
                "{} = {}, {} = {}",
                names[0],
                format::degrees(t[0]),
                names[1],
                format::degrees(t[1])
            )
        };
        match &sp.solutions {
            Solutions::Finite(ts) => {
                for (k, t) in ts.iter().enumerate() {
                    value_row(
                        ui,
                        &format!("solution {}", k + 1),
                        &pair(t),
                        "In degrees, wrapped to (−180°, 180°]; the intermediate point c of the same number.",
                    );
                }
            }
            Solutions::Infinite(t) => {
                value_row(
                    ui,
                    "one of them",
                    &pair(t),
                    "A continuum of solutions; the free angle is set to 0.",
                );
            }
            Solutions::NoSolution(_) => {}
        }
    });
}

pub(super) fn sp3_values_ui(ui: &mut Ui, id: &str, sp: &Subproblem3, name: &str) {
    egui::Grid::new(id).num_columns(2).show(ui, |ui| {
        value_row(
            ui,
            "‖u′‖, ‖v′‖",
            &format!("{}, {}", scalar(sp.u_proj.norm()), scalar(sp.v_proj.norm())),
            "The distances of p and q from the axis.",
        );
        value_row(
            ui,
            "ωᵀ(p − q)",
            &scalar(sp.omega.dot(&(sp.p - sp.q))),
            "The height difference along the axis, which no turn changes.",
        );
        value_row(
            ui,
            "δ, δ′²",
            &format!("{}, {}", scalar(sp.delta), scalar(sp.delta_proj_squared)),
            "δ′² = δ² − (ωᵀ(p − q))²: the squared distance left in the plane of p's circle.",
        );
        value_row(
            ui,
            "θ₀",
            &format::degrees(sp.theta0),
            "θ₀ = atan2(ωᵀ(u′ × v′), u′ᵀv′): the turn that points u′ at v′.",
        );
        value_row(
            ui,
            "φ",
            &sp.phi.map_or_else(|| "—".to_owned(), format::degrees),
            "φ = acos((‖u′‖² + ‖v′‖² − δ′²)/(2‖u′‖‖v′‖)) (law of cosines), when it exists.",
        );
        angle_solutions_rows(ui, &sp.solutions, name);
    });
}

/// The notice under a subproblem's values: why there is no solution (a warning), why there are
/// infinitely many (`infinite`), and why there is only one (`touching`, for the subproblems whose
/// circles can touch); nothing otherwise.
fn solutions_notice_ui<T>(
    ui: &mut Ui,
    solutions: &Solutions<T>,
    infinite: &str,
    touching: Option<&str>,
) {
    match solutions {
        Solutions::NoSolution(why) => {
            notice_ui(
                ui,
                Notice::Warning,
                &format!("No solution: {}", reason_text(why)),
            );
        }
        Solutions::Infinite(_) => {
            notice_ui(ui, Notice::Info, infinite);
        }
        Solutions::Finite(ts) => {
            if let (1, Some(text)) = (ts.len(), touching) {
                notice_ui(ui, Notice::Info, text);
            }
        }
    }
}

pub(super) fn sp1_notice_ui(ui: &mut Ui, sp: &Subproblem1) {
    solutions_notice_ui(
        ui,
        &sp.solutions,
        "Infinitely many: p is on the axis (u′ = 0) and so is q, at the same point; every θ leaves p \
         where it is.",
        None,
    );
}

pub(super) fn sp2_notice_ui(ui: &mut Ui, sp: &Subproblem2) {
    solutions_notice_ui(
        ui,
        &sp.solutions,
        "Infinitely many: p is on ω₂ (so θ₂ does nothing) or q is on ω₁ (so θ₁ does nothing); the \
         free angle is shown at 0.",
        Some("One solution: the two circles touch (γ² = 0), so both intermediate points coincide."),
    );
}

pub(super) fn sp3_notice_ui(ui: &mut Ui, sp: &Subproblem3) {
    solutions_notice_ui(
        ui,
        &sp.solutions,
        "Infinitely many: p or q is on the axis, so the distance does not depend on θ — and it \
         equals δ.",
        Some("One solution: the circles touch (φ = 0° or 180°)."),
    );
}
