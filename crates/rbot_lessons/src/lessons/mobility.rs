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

use egui::{Align2, Color32, FontId, Pos2, Rect, RichText, Sense, Stroke, StrokeKind, Ui, Vec2};
use rbot_core::mobility::{
    self, Exception, Joint, JointKind, Mechanism, MobilityError, MobilityReport, MotionSpace,
    analyze, grubler, parse_joint, random_mechanism,
};

use crate::exercise::{ExerciseState, Feedback, numeric_exercise_ui};
use crate::layout::{self, SidePanel};
use crate::space::{SEED_KEY, next_seed, read_seed};
use crate::url_state::{ParamIssue, Query, read_param};
use crate::widgets::{Notice, notice_ui, value_row};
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

const NODE_PX: f32 = 13.0;
const BACKGROUND: Color32 = Color32::from_rgb(250, 250, 252);
const BODY: Color32 = Color32::from_rgb(205, 222, 245);
const GROUND: Color32 = Color32::from_rgb(200, 200, 205);
const LOOSE: Color32 = Color32::from_rgb(250, 205, 205);
const INK: Color32 = Color32::from_rgb(40, 40, 50);
const PICK_FROM: Color32 = Color32::from_rgb(40, 170, 80);
const PICK_TO: Color32 = Color32::from_rgb(30, 110, 220);
const LOOSE_RING: Color32 = Color32::from_rgb(215, 50, 50);

/// The colour of a joint's edge by its freedoms (1, 2, 3).
fn freedom_color(f: u32) -> Color32 {
    match f {
        1 => Color32::from_rgb(70, 90, 140),
        2 => Color32::from_rgb(205, 120, 20),
        _ => Color32::from_rgb(150, 60, 170),
    }
}

/// The presets, each one of `rbot_core::mobility`'s.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Preset {
    /// Planar four-bar, `M = 1`.
    FourBar,
    /// Planar slider-crank, `M = 1`.
    SliderCrank,
    /// Spatial RSSR, `M = 2`, 1 idle, effective 1.
    Rssr,
    /// SCARA as an open RRPR chain, `M = 4`.
    Scara,
    /// Stewart–Gough 6-UPS, `M = 6`.
    Stewart,
    /// Delta robot, `M = 9`, 6 idle, effective 3.
    Delta,
    /// The four-chain RPRP mechanism of Homework 1, `M = −4`, 7 redundant, effective 3.
    Homework1,
    /// Bennett's over-constrained 4R loop, `M = −2`, 3 redundant, effective 1.
    Bennett,
}

impl Preset {
    /// Every preset, in the order of the buttons.
    pub const ALL: [Self; 8] = [
        Self::FourBar,
        Self::SliderCrank,
        Self::Rssr,
        Self::Scara,
        Self::Stewart,
        Self::Delta,
        Self::Homework1,
        Self::Bennett,
    ];

    /// The URL value.
    pub fn key(self) -> &'static str {
        match self {
            Self::FourBar => "fourbar",
            Self::SliderCrank => "slidercrank",
            Self::Rssr => "rssr",
            Self::Scara => "scara",
            Self::Stewart => "stewart",
            Self::Delta => "delta",
            Self::Homework1 => "hw1",
            Self::Bennett => "bennett",
        }
    }

    /// The button label.
    pub fn label(self) -> &'static str {
        match self {
            Self::FourBar => "Four-bar",
            Self::SliderCrank => "Slider-crank",
            Self::Rssr => "RSSR",
            Self::Scara => "SCARA (RRPR)",
            Self::Stewart => "Stewart–Gough 6-UPS",
            Self::Delta => "Delta",
            Self::Homework1 => "Homework 1 (RPRP)",
            Self::Bennett => "Bennett",
        }
    }

    /// The mechanism, with its declared exceptions and notes.
    pub fn mechanism(self) -> Mechanism {
        match self {
            Self::FourBar => mobility::four_bar(),
            Self::SliderCrank => mobility::slider_crank(),
            Self::Rssr => mobility::rssr(),
            Self::Scara => mobility::scara(),
            Self::Stewart => mobility::stewart_gough(),
            Self::Delta => mobility::delta(),
            Self::Homework1 => mobility::homework1_rprp(),
            Self::Bennett => mobility::bennett(),
        }
    }

    fn from_key(key: &str) -> Result<Self, String> {
        Self::ALL
            .into_iter()
            .find(|p| p.key() == key.trim())
            .ok_or_else(|| {
                let keys: Vec<&str> = Self::ALL.iter().map(|p| p.key()).collect();
                format!("the preset must be one of {}", keys.join(", "))
            })
    }
}

/// The `mech=` value of a mechanism: `planar,4,R0-1,R1-2,R2-3,R3-0` (see the module docs).
pub fn encode_mechanism(m: &Mechanism) -> String {
    let head = format!("{},{}", m.space.name(), m.bodies);
    if m.joints.is_empty() {
        head
    } else {
        format!("{head},{}", m.joint_list(","))
    }
}

/// Reads a `mech=` value (see the module docs) into a mechanism named "Custom mechanism".
///
/// # Errors
/// A reason: an unknown space, a bad body count, too many joints, or which joint is bad and why.
pub fn decode_mechanism(value: &str) -> Result<Mechanism, String> {
    let parts: Vec<&str> = value.split([',', ';']).map(str::trim).collect();
    let space = MotionSpace::from_name(parts[0]).ok_or_else(|| {
        "write the motion space first: planar, spherical or spatial (e.g. planar,4,R0-1,…)"
            .to_owned()
    })?;
    let bodies = parts
        .get(1)
        .and_then(|t| t.parse::<usize>().ok())
        .filter(|n| (1..=MAX_BODIES).contains(n))
        .ok_or_else(|| {
            format!(
                "the second entry is the number of bodies N with the ground, a whole number from 1 to {MAX_BODIES}"
            )
        })?;
    let entries: Vec<&str> = parts
        .get(2..)
        .unwrap_or(&[])
        .iter()
        .copied()
        .filter(|e| !e.is_empty())
        .collect();
    if entries.len() > MAX_JOINTS {
        return Err(format!(
            "at most {MAX_JOINTS} joints, got {}",
            entries.len()
        ));
    }
    let mut joints = Vec::new();
    for (i, e) in entries.iter().enumerate() {
        let j = parse_joint(e).map_err(|err| format!("joint {}: {err}", i + 1))?;
        if let Some(body) = [j.a, j.b].into_iter().find(|&b| b >= bodies) {
            return Err(format!(
                "joint {} ({e}) names body {body}, but the bodies are 0 to {}",
                i + 1,
                bodies - 1
            ));
        }
        if j.a == j.b {
            return Err(format!(
                "joint {} ({e}) joins body {} to itself",
                i + 1,
                j.a
            ));
        }
        joints.push(j);
    }
    Ok(Mechanism::new("Custom mechanism", space, bodies, joints))
}

/// A seeded exercise: a random mechanism and its analysis.
#[derive(Clone, Debug)]
pub struct ExerciseInstance {
    /// The mechanism asked about.
    pub mechanism: Mechanism,
    /// Its analysis (`None` only if the generator ever produced an invalid mechanism).
    pub report: Option<MobilityReport>,
}

impl ExerciseInstance {
    /// The exercise of `seed`: `rbot_core::mobility::random_mechanism(seed)`.
    pub fn from_seed(seed: u64) -> Self {
        let mechanism = random_mechanism(seed);
        let report = analyze(&mechanism).ok();
        Self { mechanism, report }
    }

    /// Checks a typed `M`.
    pub fn check(&self, answer: f64) -> Feedback {
        let Some(r) = &self.report else {
            return Feedback::Invalid(
                "This exercise could not be generated; press New exercise.".to_owned(),
            );
        };
        if answer.fract() != 0.0 || answer.abs() > 1e6 {
            return Feedback::Incorrect(
                "M counts freedoms, so it is a whole number (it may be zero or negative)."
                    .to_owned(),
            );
        }
        #[expect(
            clippy::cast_possible_truncation,
            reason = "a whole number within ±10⁶"
        )]
        let a = answer as i64;
        let (d, n, j, sum) = (r.d, r.bodies, r.joints, r.sum_freedoms);
        if a == r.mobility {
            return Feedback::Correct(format!(
                "{} ({} loop{}: {}).",
                general_formula(r),
                r.loops,
                if r.loops == 1 { "" } else { "s" },
                loop_formula(r)
            ));
        }
        let other_d = if d == 3 { 6 } else { 3 };
        let hint = if a == grubler(other_d, n, j, sum) {
            format!(
                "That is the count with d = {other_d}; this mechanism is {}, so d = {d}.",
                r.space.name()
            )
        } else if a == r.mobility - i64::from(d) {
            "Did you leave out the ground? N counts every body, the ground (body 0) included."
                .to_owned()
        } else if u32::try_from(j).is_ok_and(|j| j != sum)
            && a == grubler(d, n, j, u32::try_from(j).unwrap_or(0))
        {
            "Each joint adds its own f, not 1: look up f of every letter in the table.".to_owned()
        } else {
            format!(
                "Count N (ground included) and J, add up f of every joint, and use d = {d} for a {} mechanism in M = d(N − 1 − J) + Σf.",
                r.space.name()
            )
        };
        Feedback::Incorrect(hint)
    }
}

/// `−4` with a true minus sign.
fn signed(x: i64) -> String {
    if x < 0 {
        format!("−{}", x.unsigned_abs())
    } else {
        x.to_string()
    }
}

/// `M = d(N − 1 − J) + Σf = 3(4 − 1 − 4) + 4 = 1`.
pub fn general_formula(r: &MobilityReport) -> String {
    format!(
        "M = d(N − 1 − J) + Σf = {}({} − 1 − {}) + {} = {}",
        r.d,
        r.bodies,
        r.joints,
        r.sum_freedoms,
        signed(r.mobility)
    )
}

/// `M = Σf − d·c = 4 − 3·1 = 1`.
pub fn loop_formula(r: &MobilityReport) -> String {
    format!(
        "M = Σf − d·c = {} − {}·{} = {}",
        r.sum_freedoms,
        r.d,
        r.loops,
        signed(r.mobility_loop_form)
    )
}

/// `c = J − N + 1 = 4 − 4 + 1 = 1`.
pub fn loops_formula(r: &MobilityReport) -> String {
    format!(
        "c = J − N + 1 = {} − {} + 1 = {}",
        r.joints, r.bodies, r.loops
    )
}

/// `Σf = 2·1 + 2·3 = 8  (2 R, 2 S)`: the joints grouped by kind.
pub fn sum_formula(r: &MobilityReport) -> String {
    let groups: Vec<(usize, JointKind)> = JointKind::ALL
        .into_iter()
        .map(|k| (r.kind_counts[k.index()], k))
        .filter(|(n, _)| *n > 0)
        .collect();
    if groups.is_empty() {
        return "Σf = 0 (no joints)".to_owned();
    }
    let terms: Vec<String> = groups
        .iter()
        .map(|(n, k)| format!("{n}·{}", k.freedoms()))
        .collect();
    let kinds: Vec<String> = groups.iter().map(|(n, k)| format!("{n} {k}")).collect();
    format!(
        "Σf = {} = {}  ({})",
        terms.join(" + "),
        r.sum_freedoms,
        kinds.join(", ")
    )
}

/// `M_eff = M − idle + redundant = 2 − 1 + 0 = 1`.
pub fn effective_formula(r: &MobilityReport) -> String {
    format!(
        "M_eff = M − idle + redundant = {} − {} + {} = {}",
        signed(r.mobility),
        r.idle,
        r.redundant,
        signed(r.effective)
    )
}

/// Where each body is drawn, in `[0, 1]²` (y up), and whether it reaches the ground: the ground at
/// the bottom, then one row per graph distance from it, unreached bodies in a row of their own on
/// top; each row ordered by where its neighbours in the row below sit.
fn graph_layout(m: &Mechanism) -> (Vec<Vec2>, Vec<bool>) {
    let n = m.bodies.min(mobility::MAX_BODIES);
    let edges: Vec<(usize, usize)> = m
        .joints
        .iter()
        .filter(|j| j.a < n && j.b < n && j.a != j.b)
        .map(|j| (j.a, j.b))
        .collect();
    let mut depth: Vec<Option<usize>> = vec![None; n];
    if n == 0 {
        return (Vec::new(), Vec::new());
    }
    depth[0] = Some(0);
    let mut frontier = vec![0];
    let mut level = 0;
    while !frontier.is_empty() {
        level += 1;
        let mut next = Vec::new();
        for &(a, b) in &edges {
            for (from, to) in [(a, b), (b, a)] {
                if frontier.contains(&from) && depth[to].is_none() {
                    depth[to] = Some(level);
                    next.push(to);
                }
            }
        }
        frontier = next;
    }
    let reached: Vec<bool> = depth.iter().map(Option::is_some).collect();
    let deepest = depth.iter().flatten().copied().max().unwrap_or(0);
    let row_of = |b: usize| depth[b].unwrap_or(deepest + 1);
    let rows = deepest + 1 + usize::from(reached.iter().any(|r| !r));
    let mut members: Vec<Vec<usize>> = (0..rows)
        .map(|row| (0..n).filter(|&b| row_of(b) == row).collect())
        .collect();
    let mut x = vec![0.5_f32; n];
    let place = |members: &[usize], x: &mut [f32]| {
        #[expect(clippy::cast_precision_loss, reason = "at most 64 bodies")]
        let count = members.len() as f32;
        for (i, &b) in members.iter().enumerate() {
            #[expect(clippy::cast_precision_loss, reason = "at most 64 bodies")]
            let i = i as f32;
            x[b] = (i + 0.5) / count;
        }
    };
    for row in &members {
        place(row, &mut x);
    }
    // Sweeps down then up: order each row by the mean position of its neighbours in the row
    // before it in the sweep (a body without such neighbours keeps its place; ties keep the order).
    for _ in 0..3 {
        let order: Vec<(usize, usize)> = (1..rows)
            .map(|r| (r, r - 1))
            .chain((0..rows.saturating_sub(1)).rev().map(|r| (r, r + 1)))
            .collect();
        for (row, toward) in order {
            let key = |b: usize| {
                let near: Vec<f32> = edges
                    .iter()
                    .filter_map(|&(a, c)| match (a == b, c == b) {
                        (true, false) => Some(c),
                        (false, true) => Some(a),
                        _ => None,
                    })
                    .filter(|&o| row_of(o) == toward)
                    .map(|o| x[o])
                    .collect();
                if near.is_empty() {
                    x[b]
                } else {
                    #[expect(clippy::cast_precision_loss, reason = "a few neighbours")]
                    let k = near.len() as f32;
                    near.iter().sum::<f32>() / k
                }
            };
            let mut keyed: Vec<(f32, usize)> = members[row].iter().map(|&b| (key(b), b)).collect();
            keyed.sort_by(|p, q| p.0.total_cmp(&q.0));
            members[row] = keyed.into_iter().map(|(_, b)| b).collect();
            place(&members[row], &mut x);
        }
    }
    let y: Vec<f32> = (0..n)
        .map(|b| {
            #[expect(clippy::cast_precision_loss, reason = "at most 65 rows")]
            let fy = if rows > 1 {
                row_of(b) as f32 / (rows - 1) as f32
            } else {
                0.5
            };
            fy
        })
        .collect();
    (
        x.into_iter().zip(y).map(|(x, y)| Vec2::new(x, y)).collect(),
        reached,
    )
}

/// Draws `m`'s body–joint graph into `rect`; returns the bodies' screen positions. `picked` are the
/// bodies of the joint being added (from, to).
fn draw_graph(
    painter: &egui::Painter,
    rect: Rect,
    m: &Mechanism,
    picked: Option<(usize, usize)>,
) -> Vec<Pos2> {
    painter.rect_filled(rect, 6.0, BACKGROUND);
    let (unit, reached) = graph_layout(m);
    let inner = rect.shrink2(Vec2::new(40.0, 34.0));
    let screen: Vec<Pos2> = unit
        .iter()
        .map(|u| {
            Pos2::new(
                inner.left() + u.x * inner.width(),
                inner.bottom() - u.y * inner.height(),
            )
        })
        .collect();
    draw_joints(painter, m, &screen);
    draw_bodies(painter, &screen, &reached, picked);
    screen
}

/// The joints as edges labelled letter(f); parallel ones between the same two bodies bow apart.
fn draw_joints(painter: &egui::Painter, m: &Mechanism, screen: &[Pos2]) {
    let font = FontId::proportional(12.0);
    for (i, j) in m.joints.iter().enumerate() {
        let (Some(&pa), Some(&pb)) = (screen.get(j.a), screen.get(j.b)) else {
            continue;
        };
        if j.a == j.b {
            continue;
        }
        let same = |k: &Joint| (k.a.min(k.b), k.a.max(k.b)) == (j.a.min(j.b), j.a.max(j.b));
        let count = m.joints.iter().filter(|k| same(k)).count();
        let rank = m.joints[..i].iter().filter(|k| same(k)).count();
        // Orient the normal by the lower-numbered body so both directions bow the same way.
        let (p, q) = if j.a < j.b { (pa, pb) } else { (pb, pa) };
        let dir = (q - p).normalized();
        let normal = Vec2::new(-dir.y, dir.x);
        #[expect(clippy::cast_precision_loss, reason = "a few parallel joints")]
        let offset = (rank as f32 - (count as f32 - 1.0) / 2.0) * 26.0;
        let mid = p + 0.5 * (q - p) + normal * offset;
        let f = j.kind.freedoms();
        let stroke = Stroke::new(2.0 + 0.5 * f_as_f32(f), freedom_color(f));
        if offset == 0.0 {
            painter.line_segment([p, q], stroke);
        } else {
            let control = p + 0.5 * (q - p) + normal * (2.0 * offset);
            painter.add(egui::epaint::QuadraticBezierShape::from_points_stroke(
                [p, control, q],
                false,
                Color32::TRANSPARENT,
                stroke,
            ));
        }
        let text = format!("{}({f})", j.kind.letter());
        let galley = painter.layout_no_wrap(text, font.clone(), freedom_color(f));
        let at = Align2::CENTER_CENTER.anchor_size(mid, galley.size());
        painter.rect_filled(at.expand(2.0), 3.0, Color32::from_white_alpha(235));
        painter.galley(at.min, galley, INK);
    }
}

/// The bodies: the ground as a hatched block, the others as numbered discs (red if loose), with
/// the rings of the joint being added.
fn draw_bodies(
    painter: &egui::Painter,
    screen: &[Pos2],
    reached: &[bool],
    picked: Option<(usize, usize)>,
) {
    let font = FontId::proportional(12.0);
    for (b, &c) in screen.iter().enumerate() {
        if b == 0 {
            let block = Rect::from_center_size(c, Vec2::new(44.0, 22.0));
            painter.rect_filled(block, 2.0, GROUND);
            painter.rect_stroke(block, 2.0, Stroke::new(1.5, INK), StrokeKind::Inside);
            // The ground symbol: hatching under the block.
            for k in 0..6 {
                #[expect(clippy::cast_precision_loss, reason = "six strokes")]
                let x = block.left() + 4.0 + 7.0 * k as f32;
                painter.line_segment(
                    [
                        Pos2::new(x, block.bottom() + 7.0),
                        Pos2::new(x + 6.0, block.bottom()),
                    ],
                    Stroke::new(1.0, INK),
                );
            }
            painter.text(
                c,
                Align2::CENTER_CENTER,
                "0",
                FontId::proportional(13.0),
                INK,
            );
            painter.text(
                Pos2::new(block.right() + 12.0, c.y),
                Align2::LEFT_CENTER,
                "ground",
                font.clone(),
                INK,
            );
        } else {
            let loose = !reached.get(b).copied().unwrap_or(true);
            let (fill, ring) = if loose {
                (LOOSE, Stroke::new(2.0, LOOSE_RING))
            } else {
                (BODY, Stroke::new(1.2, INK))
            };
            painter.circle(c, NODE_PX, fill, ring);
            painter.text(
                c,
                Align2::CENTER_CENTER,
                b.to_string(),
                FontId::proportional(13.0),
                INK,
            );
        }
        if let Some((from, to)) = picked {
            for (body, grow, color) in [(from, 4.0, PICK_FROM), (to, 7.0, PICK_TO)] {
                if b != body {
                    continue;
                }
                let stroke = Stroke::new(2.5, color);
                if b == 0 {
                    let ring = Rect::from_center_size(c, Vec2::new(44.0, 22.0)).expand(grow);
                    painter.rect_stroke(ring, 4.0, stroke, StrokeKind::Outside);
                } else {
                    painter.circle_stroke(c, NODE_PX + grow, stroke);
                }
            }
        }
    }
}

fn f_as_f32(f: u32) -> f32 {
    #[expect(clippy::cast_precision_loss, reason = "f ≤ 3")]
    let x = f as f32;
    x
}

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
    seed: u64,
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
            seed: DEFAULT_SEED,
            exercise: ExerciseState::default(),
            message: None,
            drawn: Vec::new(),
        };
        l.load_preset(Preset::FourBar);
        l
    }
}

impl Mobility {
    /// Shows a preset, unedited, with its declared exceptions.
    pub fn load_preset(&mut self, preset: Preset) {
        self.base = preset.mechanism();
        self.preset = Some(preset);
        self.idle = self.base.idle_total();
        self.redundant = self.base.redundant_total();
        self.new_a = 0;
        self.new_b = 1;
        self.pick_b_next = false;
        self.message = None;
        self.normalize();
    }

    /// The preset shown, if the mechanism is an unedited preset.
    pub fn preset(&self) -> Option<Preset> {
        self.preset
    }

    /// The mechanism analysed: the picked or edited one with the declared counts.
    pub fn mechanism(&self) -> Mechanism {
        let mut m = self.base.clone();
        if m.idle_total() != self.idle {
            m.idle = if self.idle > 0 {
                vec![Exception::new(self.idle, "Declared in this lesson.")]
            } else {
                Vec::new()
            };
        }
        if m.redundant_total() != self.redundant {
            m.redundant = if self.redundant > 0 {
                vec![Exception::new(self.redundant, "Declared in this lesson.")]
            } else {
                Vec::new()
            };
        }
        m
    }

    /// The analysis of [`Mobility::mechanism`].
    ///
    /// # Errors
    /// Why the mechanism cannot be analysed (e.g. a body not connected to the ground).
    pub fn report(&self) -> Result<MobilityReport, MobilityError> {
        analyze(&self.mechanism())
    }

    /// `(Σf, d·c)` of the mechanism without exceptions, if it can be analysed: the bounds of the
    /// declared counts.
    fn bounds(&self) -> Option<(u32, u32)> {
        let mut bare = self.base.clone();
        bare.idle.clear();
        bare.redundant.clear();
        let r = analyze(&bare).ok()?;
        let dc = u32::try_from(r.loops)
            .unwrap_or(u32::MAX)
            .saturating_mul(r.d);
        Some((r.sum_freedoms, dc))
    }

    /// Keeps the declared counts within their bounds and the joint choice within the bodies.
    fn normalize(&mut self) {
        if let Some((sum, dc)) = self.bounds() {
            self.idle = self.idle.min(sum);
            self.redundant = self.redundant.min(dc);
        } else {
            self.idle = self.idle.min(MAX_DECLARED);
            self.redundant = self.redundant.min(MAX_DECLARED);
        }
        let last = self.base.bodies.saturating_sub(1);
        self.new_a = self.new_a.min(last);
        self.new_b = self.new_b.min(last);
    }

    /// After an edit of bodies, joints or space: no longer a preset; the preset's reasons and notes
    /// go (they were about its model), the declared counts stay.
    fn edited(&mut self) {
        if let Some(p) = self.preset.take() {
            self.base.name = format!("{} (edited)", p.label());
        }
        self.base.idle.clear();
        self.base.redundant.clear();
        self.base.notes.clear();
        self.normalize();
    }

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

    /// The exercise seed.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// Where body `b` was last drawn in the main graph.
    pub fn screen_of(&self, b: usize) -> Option<Pos2> {
        self.drawn.get(b).copied()
    }

    fn pick(&mut self, b: usize) {
        if self.pick_b_next {
            self.new_b = b;
        } else {
            self.new_a = b;
        }
        self.pick_b_next = !self.pick_b_next;
        self.message = None;
    }

    fn defaults_of_source(&self) -> (u32, u32) {
        self.preset.map_or((0, 0), |p| {
            let m = p.mechanism();
            (m.idle_total(), m.redundant_total())
        })
    }

    // ---- UI -------------------------------------------------------------------------------------

    fn intro_ui(ui: &mut Ui) {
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

    fn presets_ui(&mut self, ui: &mut Ui) {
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

    fn editor_ui(&mut self, ui: &mut Ui) {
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

    fn joints_ui(&mut self, ui: &mut Ui) {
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

    fn exceptions_ui(&mut self, ui: &mut Ui) {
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

    fn lower_pairs_ui(ui: &mut Ui) {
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

    fn graph_ui(&mut self, ui: &mut Ui, height: f32) {
        let w = ui.available_width().max(200.0);
        let (resp, painter) = ui.allocate_painter(egui::vec2(w, height), Sense::click());
        let m = self.base.clone();
        self.drawn = draw_graph(&painter, resp.rect, &m, Some((self.new_a, self.new_b)));
        if resp.clicked()
            && let Some(pos) = resp.interact_pointer_pos()
            && let Some(b) = self
                .drawn
                .iter()
                .position(|p| p.distance(pos) <= NODE_PX + 6.0)
        {
            self.pick(b);
        }
        ui.horizontal_wrapped(|ui| {
            for (f, text) in [(1, "f = 1"), (2, "f = 2"), (3, "f = 3")] {
                let (rect, _) = ui.allocate_exact_size(egui::vec2(18.0, 10.0), Sense::hover());
                ui.painter().line_segment(
                    [rect.left_center(), rect.right_center()],
                    Stroke::new(3.0, freedom_color(f)),
                );
                ui.label(text);
            }
        });
        // On its own line: a sentence wrapped inside the row would be laid out over the legend.
        ui.label("Edge labels: letter(f). Red bodies do not reach the ground.");
    }

    /// The mechanism's name, and why the criterion cannot be applied if it cannot.
    fn heading_ui(ui: &mut Ui, m: &Mechanism, report: &Result<MobilityReport, MobilityError>) {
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
    fn numbers_ui(ui: &mut Ui, r: &MobilityReport) {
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
    fn formulas_ui(ui: &mut Ui, r: &MobilityReport) {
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

    fn caveats_ui(ui: &mut Ui, m: &Mechanism, report: &Result<MobilityReport, MobilityError>) {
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

    fn exercise_ui(&mut self, ui: &mut Ui) {
        let inst = ExerciseInstance::from_seed(self.seed);
        let m = &inst.mechanism;
        let w = ui.available_width().min(420.0);
        let (resp, painter) = ui.allocate_painter(egui::vec2(w, 190.0), Sense::hover());
        draw_graph(&painter, resp.rect, m, None);
        let prompt = format!(
            "A {} mechanism of bodies 0 (the ground) to {} with the joints {}. What is its mobility M by the Grübler–Kutzbach criterion?",
            m.space.name(),
            m.bodies.saturating_sub(1),
            m.joint_list(", ")
        );
        numeric_exercise_ui(
            ui,
            EXERCISE_TITLE,
            &prompt,
            "M =",
            &mut self.exercise,
            |v| inst.check(v),
        );
        if ui.button("New exercise").clicked() {
            self.seed = next_seed(self.seed);
            self.exercise = ExerciseState::default();
        }
    }

    fn main_ui(&mut self, ui: &mut Ui) {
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
        let mut out = Vec::new();
        match self.preset {
            Some(Preset::FourBar) => {}
            Some(p) => out.push(("preset".to_owned(), p.key().to_owned())),
            None => out.push(("mech".to_owned(), encode_mechanism(&self.base))),
        }
        let (idle, red) = self.defaults_of_source();
        if self.idle != idle {
            out.push(("idle".to_owned(), self.idle.to_string()));
        }
        if self.redundant != red {
            out.push(("red".to_owned(), self.redundant.to_string()));
        }
        if self.seed != DEFAULT_SEED {
            out.push((SEED_KEY.to_owned(), self.seed.to_string()));
        }
        out
    }

    fn apply_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        self.reset();
        let mut issues = Vec::new();
        if let Some(p) = read_param(query, "preset", &mut issues, Preset::from_key) {
            self.load_preset(p);
        }
        if let Some(v) = query.get("mech") {
            if query.get("preset").is_some() {
                issues.push(ParamIssue::new(
                    "mech",
                    v,
                    "ignored: the link already names a preset (give a preset or a mechanism)",
                ));
            } else if let Some(m) = read_param(query, "mech", &mut issues, decode_mechanism) {
                self.base = m;
                self.preset = None;
                self.idle = 0;
                self.redundant = 0;
            }
        }
        let bounds = self.bounds();
        let count = |what: &'static str, bound: Option<(u32, &'static str)>| {
            move |v: &str| -> Result<u32, String> {
                let n = v
                    .trim()
                    .parse::<u32>()
                    .ok()
                    .filter(|n| *n <= MAX_DECLARED)
                    .ok_or_else(|| {
                        format!("the {what} must be a whole number from 0 to {MAX_DECLARED}")
                    })?;
                match bound {
                    Some((b, name)) if n > b => Err(format!(
                        "this mechanism has {name} = {b}, so at most {b} {what}"
                    )),
                    _ => Ok(n),
                }
            }
        };
        if let Some(n) = read_param(
            query,
            "idle",
            &mut issues,
            count("idle freedoms", bounds.map(|b| (b.0, "Σf"))),
        ) {
            self.idle = n;
        }
        if let Some(n) = read_param(
            query,
            "red",
            &mut issues,
            count("redundant constraints", bounds.map(|b| (b.1, "d·c"))),
        ) {
            self.redundant = n;
        }
        read_seed(query, &mut self.seed, &mut issues);
        self.normalize();
        issues
    }
}
