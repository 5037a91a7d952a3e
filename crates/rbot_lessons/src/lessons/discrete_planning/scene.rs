//! What the graph view draws: the nodes coloured by the search, the edges with their action labels,
//! the search tree and the plan, the `x_I` and `X_G` rings; picking a node by clicking it and moving
//! it by dragging.

use egui::{Color32, Stroke, Ui};
use rbot_core::planning::Status;
use rbot_scene::glam::Vec2;
use rbot_scene::{Camera2d, View2d};

use crate::lessons::graph_search::{ALIVE, CURRENT, DEAD, GOAL, PATH, START};
use crate::url_state::format_number;

use super::model::{Model, Replay, round1};
use super::{EDGE, MAX_COORD, NODE_PX, TREE, UNVISITED};

/// The camera that shows every node of `model`.
pub(super) fn home_of(model: &Model) -> Camera2d {
    let (mut lo, mut hi) = (Vec2::splat(f32::INFINITY), Vec2::splat(f32::NEG_INFINITY));
    for n in &model.nodes {
        #[expect(clippy::cast_possible_truncation, reason = "coordinates ≤ 20")]
        let p = Vec2::new(n.pos.0 as f32, n.pos.1 as f32);
        lo = lo.min(p);
        hi = hi.max(p);
    }
    if !lo.is_finite() {
        return Camera2d::new(Vec2::ZERO, 5.0);
    }
    let c = 0.5 * (lo + hi);
    Camera2d::new(c, (0.5 * (hi - lo).max_element()).max(1.0) * 0.62 + 1.0)
}

fn world(p: (f64, f64)) -> Vec2 {
    #[expect(clippy::cast_possible_truncation, reason = "coordinates ≤ 20")]
    Vec2::new(p.0 as f32, p.1 as f32)
}

fn node_color(r: Option<&Replay>, x: usize) -> Color32 {
    let Some(r) = r else { return UNVISITED };
    if r.current == Some(x) {
        return CURRENT;
    }
    match r.status.get(x) {
        Some(Status::Alive) => ALIVE,
        Some(Status::Dead) => DEAD,
        _ => UNVISITED,
    }
}

/// Draws `model` with the search state `r`; returns the nodes' screen positions.
pub(super) fn draw_graph(
    p: &rbot_scene::Painter2d,
    model: &Model,
    start: usize,
    goals: &[bool],
    r: Option<&Replay>,
    picked: &[usize],
) -> Vec<egui::Pos2> {
    let ppu = p.pixels_per_unit().max(1e-3);
    let rad = NODE_PX / ppu;
    let plan_edges: Vec<(usize, usize)> = r
        .and_then(|r| r.plan.as_ref())
        .map(|pl| pl.states.windows(2).map(|w| (w[0], w[1])).collect())
        .unwrap_or_default();
    // Screen rectangles already taken by nodes and edge labels: each label goes to the first free
    // spot along its edge (midpoint first), so labels of crossing edges do not cover each other.
    let node_box = egui::Vec2::splat(2.0 * (NODE_PX + 5.0));
    let mut taken: Vec<egui::Rect> = model
        .nodes
        .iter()
        .map(|n| egui::Rect::from_center_size(p.to_screen(world(n.pos)), node_box))
        .collect();
    for (k, e) in model.edges.iter().enumerate() {
        let (a, b) = (world(model.nodes[e.from].pos), world(model.nodes[e.to].pos));
        let d = b - a;
        if e.from == e.to || d.length() < 1e-4 {
            p.circle(
                a + Vec2::new(0.0, rad * 1.6),
                rad * 0.7,
                Stroke::new(1.5, EDGE),
            );
            continue;
        }
        let dir = d.normalize();
        let normal = Vec2::new(-dir.y, dir.x);
        let both = model.edges.iter().any(|f| f.from == e.to && f.to == e.from);
        let off = if both {
            normal * (5.0 / ppu)
        } else {
            Vec2::ZERO
        };
        let from = a + dir * rad + off;
        let to = b - dir * (rad + 1.0 / ppu) + off;
        let on_plan = plan_edges.contains(&(e.from, e.to));
        let in_tree = r.is_some_and(|r| r.parent.get(e.to).copied().flatten() == Some(e.from));
        let stroke = if on_plan {
            Stroke::new(4.0, PATH)
        } else if in_tree {
            Stroke::new(3.0, TREE)
        } else {
            Stroke::new(1.5, EDGE)
        };
        p.arrow(from, to - from, stroke);
        let label = format!("u{}:{}", model.action_of(k) + 1, format_number(e.cost, 1));
        let color = Color32::from_rgb(70, 70, 80);
        let size = p
            .egui_painter()
            .layout_no_wrap(label.clone(), egui::FontId::proportional(13.0), color)
            .size()
            + egui::Vec2::splat(2.0);
        let spot = |t: f32| {
            let at = from + (to - from) * t + normal * (11.0 / ppu);
            (at, egui::Rect::from_center_size(p.to_screen(at), size))
        };
        let (at, rect) = [0.5, 0.38, 0.62, 0.28, 0.72]
            .into_iter()
            .map(spot)
            .find(|(_, r)| !taken.iter().any(|q| q.intersects(*r)))
            .unwrap_or_else(|| spot(0.5));
        taken.push(rect);
        p.label(at, egui::Vec2::ZERO, &label, color);
    }
    let mut out = Vec::new();
    for (i, n) in model.nodes.iter().enumerate() {
        let c = world(n.pos);
        let stroke = if picked.contains(&i) {
            Stroke::new(3.0, Color32::from_rgb(20, 120, 220))
        } else {
            Stroke::new(1.0, Color32::from_rgb(60, 60, 70))
        };
        if goals.get(i).copied().unwrap_or(false) {
            p.disc(c, NODE_PX + 5.0, GOAL, Stroke::NONE);
        }
        if i == start {
            p.disc(c, NODE_PX + 3.0, START, Stroke::NONE);
        }
        p.disc(c, NODE_PX, node_color(r, i), stroke);
        p.label(c, egui::Vec2::ZERO, &n.name, Color32::BLACK);
        out.push(p.to_screen(c));
    }
    out
}

impl super::DiscretePlanning {
    /// Where node `i` was last drawn on screen.
    pub fn screen_of(&self, i: usize) -> Option<egui::Pos2> {
        self.drawn.get(i).copied()
    }

    pub(super) fn view_ui(&mut self, ui: &mut Ui, size: egui::Vec2, r: &Replay) {
        let home = home_of(&self.model);
        let (vr, drawn) = View2d::new(&mut self.camera, home)
            .size(size)
            .primary_drag_pans(false)
            .background(Color32::WHITE)
            .show(ui, |p| {
                let drawn = draw_graph(
                    p,
                    &self.model,
                    self.start,
                    &self.goals,
                    Some(r),
                    &self.picked,
                );
                (drawn, p.to_world(egui::Pos2::ZERO), p.pixels_per_unit())
            });
        let (screens, _, _) = &drawn;
        self.drawn.clone_from(screens);
        let hit = |pos: egui::Pos2| {
            screens
                .iter()
                .position(|s| s.distance(pos) <= NODE_PX + 3.0)
        };
        let resp = &vr.response;
        if resp.drag_started_by(egui::PointerButton::Primary) {
            let origin = ui.input(|i| i.pointer.press_origin());
            self.dragging = origin.or_else(|| resp.interact_pointer_pos()).and_then(hit);
        }
        if let (Some(i), Some(w)) = (self.dragging, vr.hover_world)
            && resp.dragged_by(egui::PointerButton::Primary)
        {
            let x = round1(f64::from(w.x).clamp(0.0, MAX_COORD));
            let y = round1(f64::from(w.y).clamp(0.0, MAX_COORD));
            if self.model.nodes[i].pos != (x, y) {
                self.model.nodes[i].pos = (x, y);
                self.edited();
            }
        }
        if resp.drag_stopped() {
            self.dragging = None;
        }
        if resp.clicked()
            && let Some(i) = resp.interact_pointer_pos().and_then(hit)
        {
            self.pick(i);
        }
    }
}
