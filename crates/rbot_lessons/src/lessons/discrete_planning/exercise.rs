//! The seeded exercise: the cost of a cheapest plan from `A` to `F` in a random graph (the instance
//! drawn from the seed, the check of the typed cost, and its UI).

use egui::{Color32, Ui};
use rbot_scene::View2d;

use crate::exercise::{ExerciseState, Feedback, numeric_exercise_ui};
use crate::space::SplitMix64;
use crate::url_state::format_number;

use super::model::{Edge, Model, Node, round1};
use super::scene::{draw_graph, home_of};

/// The seeded exercise: a random graph and the cost of its optimal plan from `A` to `F`.
#[derive(Clone, Debug)]
pub struct ExerciseInstance {
    /// The graph.
    pub model: Model,
    /// The optimal cost (Dijkstra, from `rbot_core`).
    pub cost: f64,
}

impl ExerciseInstance {
    /// The number of nodes.
    pub const NODES: usize = 6;

    /// The instance drawn from `seed` (always solvable).
    pub fn from_seed(seed: u64) -> Self {
        let mut rng = SplitMix64::new(seed);
        let mut model = Model::default();
        for _ in 0..1000 {
            model = Model::default();
            for (i, name) in ["A", "B", "C", "D", "E", "F"].iter().enumerate() {
                // A on the left, F on the right, the others around them.
                let a = std::f64::consts::PI
                    * [1.0, 2.0 / 3.0, 1.0 / 3.0, -1.0 / 3.0, -2.0 / 3.0, 0.0][i];
                model.nodes.push(Node {
                    name: (*name).to_owned(),
                    pos: (round1(5.0 + 4.0 * a.cos()), round1(4.0 + 3.0 * a.sin())),
                });
            }
            for a in 0..Self::NODES {
                for b in 0..Self::NODES {
                    if a != b && (a, b) != (0, Self::NODES - 1) && rng.unit() < 0.3 {
                        #[expect(clippy::cast_precision_loss, reason = "small whole numbers")]
                        let cost = rng.int(1, 9) as f64;
                        model.edges.push(Edge {
                            from: a,
                            to: b,
                            cost,
                        });
                    }
                }
            }
            let graph = model.graph();
            if let Ok(Some((names, cost))) =
                graph.shortest_path("A", "F", rbot_core::planning::Algorithm::Dijkstra)
                && names.len() >= 3
            {
                return Self { model, cost };
            }
        }
        // Practically never reached: a chain A → B → … → F of unit cost (a valid instance).
        model.edges = (1..Self::NODES)
            .map(|b| Edge {
                from: b - 1,
                to: b,
                cost: 1.0,
            })
            .collect();
        #[expect(clippy::cast_precision_loss, reason = "6 nodes")]
        let cost = (Self::NODES - 1) as f64;
        Self { model, cost }
    }

    /// Checks a typed cost.
    pub fn check(&self, answer: f64) -> Feedback {
        if (answer - self.cost).abs() < 1e-6 {
            Feedback::Correct(format!(
                "No plan from A to F costs less than {}.",
                format_number(self.cost, 1)
            ))
        } else if answer < self.cost {
            Feedback::Incorrect(
                "No plan is that cheap: check that each action you used exists, in its direction."
                    .to_owned(),
            )
        } else {
            Feedback::Incorrect(
                "There is a cheaper plan: a route with more actions can cost less.".to_owned(),
            )
        }
    }
}

impl super::DiscretePlanning {
    fn instance(&mut self) -> ExerciseInstance {
        let seed = self.seed.get();
        if self.instance.as_ref().is_none_or(|(s, _)| *s != seed) {
            self.instance = Some((seed, ExerciseInstance::from_seed(seed)));
            if let Some((_, inst)) = &self.instance {
                self.ex_camera = home_of(&inst.model);
            }
        }
        self.instance
            .as_ref()
            .map_or_else(|| ExerciseInstance::from_seed(seed), |(_, i)| i.clone())
    }

    pub(super) fn exercise_ui(&mut self, ui: &mut Ui) {
        let inst = self.instance();
        let w = ui.available_width().min(340.0);
        let home = home_of(&inst.model);
        let goals: Vec<bool> = (0..ExerciseInstance::NODES)
            .map(|i| i == ExerciseInstance::NODES - 1)
            .collect();
        View2d::new(&mut self.ex_camera, home)
            .size(egui::vec2(w, w * 0.7))
            .background(Color32::WHITE)
            .show(ui, |p| draw_graph(p, &inst.model, 0, &goals, None, &[]));
        numeric_exercise_ui(
            ui,
            "Exercise: optimal plan cost",
            "What is the cost of a cheapest plan from x_I = A to X_G = {F} in this graph? Each arrow is labelled action:cost.",
            "cost =",
            &mut self.exercise,
            |v| inst.check(v),
        );
        if self.seed.new_exercise_button(ui, "New exercise", "") {
            self.exercise = ExerciseState::default();
        }
    }
}
