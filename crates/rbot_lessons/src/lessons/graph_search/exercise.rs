//! The seeded exercise: predict the next cell the search expands on a small weighted grid (the
//! instance drawn from the seed, the check of a typed or clicked cell, and its UI).

use egui::{RichText, Ui};
use rbot_core::planning::grid::{Connectivity, Grid};
use rbot_core::planning::{Heuristic, Search, SearchEvent, Status};
use rbot_scene::cell_grid::{CellColors, CellGrid, cell_center, fit_camera, fit_camera_in};
use rbot_scene::glam::Vec2;

use crate::exercise::{ExerciseState, Feedback, list_exercise_ui, parse_numbers};
use crate::space::{SplitMix64, next_seed};
use crate::url_state::format_number;

use super::model::{AlgKind, replay};
use super::{GOAL, START};

/// The seeded "predict the next expanded cell" instance.
#[derive(Clone, Debug)]
pub struct ExerciseInstance {
    /// The small grid.
    pub grid: Grid,
    /// Start cell.
    pub start: (usize, usize),
    /// Goal cell.
    pub goal: (usize, usize),
    /// The policy (Dijkstra, A* or greedy, Manhattan, 4-connected).
    pub kind: AlgKind,
    /// Events replayed before the question.
    pub step: usize,
    /// The state the search expands next.
    pub answer: usize,
    /// Every alive state tied in priority with the answer (accepted).
    pub accepted: Vec<usize>,
    /// Alive states in row-major order with g and h.
    pub alive: Vec<(usize, f64, f64)>,
    /// The colours at that step.
    pub colors: CellColors,
}

impl ExerciseInstance {
    pub(super) const ROWS: usize = 7;
    pub(super) const COLS: usize = 10;

    /// The instance of `seed` (the same seed, the same instance).
    pub fn from_seed(seed: u64) -> Self {
        let mut s = seed;
        for _ in 0..32 {
            if let Some(e) = Self::try_seed(s) {
                return e;
            }
            s = next_seed(s);
        }
        // An open grid always works.
        Self::build(
            Grid::random(Self::ROWS, Self::COLS, 0.0, 0),
            AlgKind::AStar,
            3,
        )
        .unwrap_or_else(|| unreachable!("an open grid has a next expansion"))
    }

    fn try_seed(seed: u64) -> Option<Self> {
        let mut rng = SplitMix64::new(seed);
        let mut grid = Grid::random(Self::ROWS, Self::COLS, 0.2, rng.next_u64());
        for i in 0..grid.len() {
            let cell = grid.cell(i);
            if grid.is_free(cell) && rng.unit() < 0.15 {
                #[expect(
                    clippy::cast_possible_truncation,
                    clippy::cast_sign_loss,
                    reason = "2..=4"
                )]
                grid.set(cell, Some(rng.int(2, 4) as u8));
            }
        }
        let kind = [AlgKind::Dijkstra, AlgKind::AStar, AlgKind::Greedy]
            [usize::try_from(rng.int(0, 2)).unwrap_or(0)];
        let expansions = usize::try_from(rng.int(3, 9)).unwrap_or(3);
        Self::build(grid, kind, expansions)
    }

    fn build(mut grid: Grid, kind: AlgKind, expansions: usize) -> Option<Self> {
        let start = (0, 0);
        let goal = (Self::ROWS - 1, Self::COLS - 1);
        grid.set(start, Some(1));
        grid.set(goal, Some(1));
        let algorithm = kind.algorithm(Heuristic::Manhattan);
        let problem = grid.problem(start, goal, Connectivity::Four).ok()?;
        let mut search = Search::new(&problem, algorithm);
        let mut seen = 0;
        let mut step = 0;
        // Events up to (not including) expansion number `expansions + 1`.
        let answer = loop {
            let e = search.next()?;
            if let SearchEvent::Expanded { state } = e {
                if seen == expansions {
                    break state;
                }
                seen += 1;
            }
            if matches!(e, SearchEvent::Done(_)) {
                return None;
            }
            step += 1;
        };
        let frame = replay(&grid, start, goal, Connectivity::Four, algorithm, step).ok()?;
        let problem = grid.problem(start, goal, Connectivity::Four).ok()?;
        let mut before = Search::new(&problem, algorithm);
        for _ in 0..step {
            before.next();
        }
        let f = before.f(answer);
        let alive: Vec<(usize, f64, f64)> = (0..grid.len())
            .filter(|&x| before.status(x) == Status::Alive)
            .map(|x| (x, before.g(x), before.h(x)))
            .collect();
        #[expect(clippy::float_cmp, reason = "ties are exact: sums of small integers")]
        let accepted = alive
            .iter()
            .map(|a| a.0)
            .filter(|&x| before.f(x) == f)
            .collect();
        Some(Self {
            grid,
            start,
            goal,
            kind,
            step,
            answer,
            accepted,
            alive,
            colors: frame.colors,
        })
    }

    /// Checks the typed answer `row, col`.
    pub fn check(&self, input: &str) -> Feedback {
        let Some(v) = parse_numbers(input).filter(|v| v.len() == 2) else {
            return Feedback::Invalid("Type the cell as row, col (for example 2, 3).".to_owned());
        };
        if v.iter().any(|x| x.fract() != 0.0 || *x < 0.0) {
            return Feedback::Invalid("Rows and columns are whole numbers from 0.".to_owned());
        }
        #[expect(
            clippy::cast_possible_truncation,
            clippy::cast_sign_loss,
            reason = "non-negative whole numbers"
        )]
        let cell = (v[0] as usize, v[1] as usize);
        if !self.grid.contains(cell) {
            return Feedback::Invalid(format!(
                "({}, {}) is outside the {} × {} grid.",
                cell.0,
                cell.1,
                Self::ROWS,
                Self::COLS
            ));
        }
        let x = self.grid.index(cell);
        if self.accepted.contains(&x) {
            let tie = if self.accepted.len() > 1 {
                " (it is tied with other alive cells; any of them counts here)"
            } else {
                ""
            };
            return Feedback::Correct(format!(
                "({}, {}) has the smallest priority among the alive cells{tie}.",
                cell.0, cell.1
            ));
        }
        match self.alive.iter().find(|a| a.0 == x) {
            None => Feedback::Incorrect(
                "Only an alive cell (yellow, in the queue) can be taken next.".to_owned(),
            ),
            Some(_) => Feedback::Incorrect(format!(
                "That cell is in the queue, but another alive cell has a smaller {}.",
                self.kind.order().trim_start_matches("smallest ")
            )),
        }
    }
}

impl super::GraphSearch {
    fn instance(&mut self) -> &ExerciseInstance {
        let seed = self.seed.get();
        if self.instance.as_ref().is_none_or(|(s, _)| *s != seed) {
            self.instance = Some((seed, ExerciseInstance::from_seed(seed)));
        }
        &self.instance.as_ref().unwrap_or_else(|| unreachable!()).1
    }

    pub(super) fn exercise_ui(&mut self, ui: &mut Ui) {
        let inst = self.instance().clone();
        let cols = inst.grid.cols();
        ui.label(RichText::new("Exercise: the next expansion").strong());
        ui.label(format!(
            "{} (Manhattan heuristic, 4 neighbours) from the green cell (0, 0) to the red cell ({}, {}) has run {} events. Which cell does it take from Q next? Click it or type row, col. Any cell tied in priority counts.",
            inst.kind.name(),
            inst.goal.0,
            inst.goal.1,
            inst.step
        ));
        let w = ui.available_width().min(360.0);
        let size = egui::vec2(w, w * 0.72);
        let home = fit_camera_in(ExerciseInstance::ROWS, ExerciseInstance::COLS, size);
        let (start, goal) = (inst.start, inst.goal);
        if self.ex_camera == fit_camera(ExerciseInstance::ROWS, ExerciseInstance::COLS) {
            self.ex_camera = home;
        }
        let (r, drawn) = CellGrid::new("gs_ex_grid", &mut self.ex_camera, home)
            .size(size)
            .show(ui, &inst.colors, self.seed.get(), |p| {
                let drawn = (p.to_screen(Vec2::ZERO), p.pixels_per_unit());
                let radius = (p.pixels_per_unit() * 0.3).clamp(2.5, 10.0);
                p.disc(
                    cell_center(start.0, start.1),
                    radius,
                    START,
                    egui::Stroke::NONE,
                );
                p.disc(
                    cell_center(goal.0, goal.1),
                    radius,
                    GOAL,
                    egui::Stroke::NONE,
                );
                drawn
            });
        self.drawn[1] = Some(drawn);
        if r.stroke_started
            && let Some(&(row, col)) = r.painted.first()
        {
            self.exercise.input = format!("{row}, {col}");
            self.exercise.feedback = None;
        }
        ui.label("Alive cells (row-major), with g and h:");
        let text: Vec<String> = inst
            .alive
            .iter()
            .map(|&(x, g, h)| {
                format!(
                    "({}, {}) g={} h={}",
                    x / cols,
                    x % cols,
                    format_number(g, 2),
                    format_number(h, 2)
                )
            })
            .collect();
        ui.label(RichText::new(text.join("; ")).monospace());
        list_exercise_ui(
            ui,
            "next cell",
            "Tie-break of the search (not asked here): the larger g first, then the earlier insertion.",
            "next cell",
            &mut self.exercise,
            |input| inst.check(input),
        );
        if self.seed.new_exercise_button(ui, "New exercise", "") {
            self.exercise = ExerciseState::default();
        }
    }
}
