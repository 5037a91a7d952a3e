//! The body–joint graph: where each body is drawn (the ground at the bottom, one row per graph
//! distance from it), the joints as edges labelled letter(f) coloured by their freedoms, the bodies
//! (the ground hatched, loose bodies red), and picking the new joint's bodies by clicking them.

use egui::{Align2, Color32, FontId, Pos2, Rect, Sense, Stroke, StrokeKind, Ui, Vec2};
use rbot_core::mobility::{self, Joint, Mechanism};

use super::Mobility;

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
pub(super) fn draw_graph(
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

impl Mobility {
    fn pick(&mut self, b: usize) {
        if self.pick_b_next {
            self.new_b = b;
        } else {
            self.new_a = b;
        }
        self.pick_b_next = !self.pick_b_next;
        self.message = None;
    }

    pub(super) fn graph_ui(&mut self, ui: &mut Ui, height: f32) {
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
}
