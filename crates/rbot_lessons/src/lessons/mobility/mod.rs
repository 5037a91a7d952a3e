//! Lesson `mobility` (chapter 2, §2.4 of the notes): the Grübler–Kutzbach mobility criterion on a
//! mechanism the student picks or builds. The mechanism is drawn as its body–joint graph (bodies as
//! nodes, the ground as a hatched block at the bottom, joints as edges labelled with their letter and
//! freedoms), and the criterion is filled in with its numbers in both forms,
//! `M = d(N − 1 − J) + Σf` and `M = Σf − d·c`, with the declared idle freedoms and redundant
//! constraints and the caveats. All counting is `rbot_core::mobility`'s.
//!
//! URL parameters:
//! - `preset=fourbar|slidercrank|rssr|scara|stewart|delta|hw1|bennett` — a preset, unedited
//!   (the four-bar is the default and is not written);
//! - `mech=<space>,<N>,<joint>,<joint>,…` — an edited mechanism instead: the motion space
//!   (`planar`, `spherical` or `spatial`), the number of bodies `N` with the ground (1 to
//!   [`MAX_BODIES`]), then up to [`MAX_JOINTS`] joints written `<letter><body>-<body>` with the
//!   letters of the lower-pair table, e.g. `mech=planar,4,R0-1,R1-2,R2-3,R3-0`. Semicolons are
//!   read as commas too (`planar;4;R0-1,…`). Bodies not connected to the ground are allowed (the
//!   lesson reports them), a joint naming a missing body or the same body twice is not;
//! - `idle=<n>` and `red=<n>` — the declared idle freedoms and redundant constraints when they
//!   differ from the preset's (0 for an edited mechanism); at most `Σf` and `d·c`;
//! - `seed=<n>` — the exercise.
//!
//! The folder:
//! - `model.rs` — the presets, the mechanism analysed with the declared idle and redundant counts
//!   and their bounds (`rbot_core::mobility`), and the criterion's formulas filled in;
//! - `state.rs` — the URL state: `preset=`, `mech=` (`encode_mechanism` / `decode_mechanism`),
//!   `idle=`, `red=`, `seed=`;
//! - `panel.rs` — the side panel and the main pane: the introduction, the preset and space pickers,
//!   the criterion with its numbers, the caveats, the lower-pair table;
//! - `editor.rs` — the body–joint graph editor: adding and removing bodies and joints, the joint
//!   list, the declared exceptions;
//! - `scene.rs` — the body–joint graph: its layout, its drawing, and picking bodies by a click;
//! - `exercise.rs` — the seeded exercise: the mobility of a random mechanism.

mod editor;
mod exercise;
mod model;
mod panel;
mod scene;
mod state;

pub use exercise::ExerciseInstance;
pub use model::{
    Preset, effective_formula, general_formula, loop_formula, loops_formula, sum_formula,
};
pub use state::{decode_mechanism, encode_mechanism};

use egui::{Pos2, Ui};
use rbot_core::mobility::{JointKind, Mechanism, MotionSpace, analyze};

use crate::exercise::{ExerciseSeed, ExerciseState};
use crate::layout::{self, SidePanel};
use crate::space::SEED_KEY;
use crate::url_state::{ParamIssue, Query};
use crate::{Chapter, Lesson};

/// The lesson id (URL slug, snapshot name).
pub const ID: &str = "mobility";
/// The most bodies (ground included) the editor and links accept.
pub const MAX_BODIES: usize = 20;
/// The most joints the editor and links accept.
pub const MAX_JOINTS: usize = 40;
/// The largest idle or redundant count a link may declare when the mechanism cannot be analysed
/// (otherwise the bounds are `Σf` and `d·c`, which never exceed it: `Σf ≤ 3·40`, `d·c ≤ 6·39`).
pub const MAX_DECLARED: u32 = 240;

const DEFAULT_SEED: u64 = 1;
const KEYS: &[&str] = &["preset", "mech", "idle", "red", SEED_KEY];
const EXERCISE_TITLE: &str = "Exercise: mobility";

/// The lesson state; see the [module documentation](self) for its URL form.
pub struct Mobility {
    /// The mechanism as picked or edited (with the preset's exceptions and notes while unedited).
    base: Mechanism,
    /// The preset shown, while it is not edited.
    preset: Option<Preset>,
    /// Declared idle freedoms.
    idle: u32,
    /// Declared redundant constraints.
    redundant: u32,
    /// The kind of the joint to add.
    pub new_kind: JointKind,
    /// One body of the joint to add.
    pub new_a: usize,
    /// The other body of the joint to add.
    pub new_b: usize,
    /// A click on the graph sets `new_b` next (else `new_a`).
    pick_b_next: bool,
    /// The exercise seed.
    seed: ExerciseSeed,
    exercise: ExerciseState,
    message: Option<String>,
    drawn: Vec<Pos2>,
}

impl Default for Mobility {
    fn default() -> Self {
        let mut l = Self {
            base: Mechanism::new("", MotionSpace::Planar, 1, Vec::new()),
            preset: None,
            idle: 0,
            redundant: 0,
            new_kind: JointKind::R,
            new_a: 0,
            new_b: 1,
            pick_b_next: false,
            seed: ExerciseSeed::new(DEFAULT_SEED),
            exercise: ExerciseState::default(),
            message: None,
            drawn: Vec::new(),
        };
        l.load_preset(Preset::FourBar);
        l
    }
}

impl Mobility {
    /// The preset shown, if the mechanism is an unedited preset.
    pub fn preset(&self) -> Option<Preset> {
        self.preset
    }

    /// The exercise seed.
    pub fn seed(&self) -> u64 {
        self.seed.get()
    }

    /// Where body `b` was last drawn in the main graph.
    pub fn screen_of(&self, b: usize) -> Option<Pos2> {
        self.drawn.get(b).copied()
    }
}

impl Lesson for Mobility {
    fn id(&self) -> &'static str {
        ID
    }

    fn title(&self) -> &'static str {
        "Mobility (Grübler–Kutzbach)"
    }

    fn chapter(&self) -> Chapter {
        Chapter::Mechanisms
    }

    fn summary(&self) -> &'static str {
        "Count a mechanism's freedoms from its bodies and joints, and see where the count fails."
    }

    fn ui(&mut self, ui: &mut Ui) {
        self.normalize();
        layout::two_pane(
            ui,
            self,
            "mob",
            &SidePanel::within(380.0, 320.0..=540.0),
            |l, ui| {
                Self::intro_ui(ui);
                ui.separator();
                l.presets_ui(ui);
                ui.separator();
                l.editor_ui(ui);
                ui.separator();
                l.exceptions_ui(ui);
                ui.separator();
                l.exercise_ui(ui);
            },
            |l, ui, ()| l.main_ui(ui),
            |l, ui| {
                Self::intro_ui(ui);
                ui.separator();
                l.presets_ui(ui);
                l.graph_ui(ui, 300.0);
                let m = l.mechanism();
                let report = analyze(&m);
                Self::heading_ui(ui, &m, &report);
                if let Ok(r) = &report {
                    Self::formulas_ui(ui, r);
                    ui.add_space(4.0);
                    Self::numbers_ui(ui, r);
                }
                Self::caveats_ui(ui, &m, &report);
                ui.separator();
                l.editor_ui(ui);
                l.joints_ui(ui);
                ui.separator();
                l.exceptions_ui(ui);
                ui.separator();
                l.exercise_ui(ui);
                ui.separator();
                Self::lower_pairs_ui(ui);
            },
        );
    }

    fn reset(&mut self) {
        *self = Self::default();
    }

    fn query_keys(&self) -> &'static [&'static str] {
        KEYS
    }

    fn to_query(&self) -> Vec<(String, String)> {
        self.query_pairs()
    }

    fn apply_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        self.reset();
        self.read_query(query)
    }
}
