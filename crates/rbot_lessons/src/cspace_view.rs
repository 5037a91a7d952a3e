//! Drawing the planar 2R arm's configuration space, shared by the `configuration_space` and
//! `sampling_planners` lessons: where a configuration sits in the C-space picture, motions that
//! wrap around at ±180°, the picture's axes and home camera, and workspace obstacles.
//!
//! The picture is an `n × n` [`rbot_scene::cell_grid::CellGrid`] over `(θ1, θ2) ∈ (−π, π]²`:
//! θ1 across (column 0 at −180°), θ2 up (row `n − 1` at the bottom, −180°). One cell spans
//! `2π / n` rad, and one cell is one world unit of the grid view.

use std::f64::consts::{PI, TAU};

use egui::{Color32, Shape, Stroke};
use rbot_core::angles::wrap_to_pi;
use rbot_core::planning::cspace::Obstacle;
use rbot_scene::glam::Vec2;
use rbot_scene::{Painter2d, convert};

/// The camera that frames the picture of `n × n` cells with room for the axis labels.
pub fn home_camera(n: usize) -> rbot_scene::Camera2d {
    #[expect(clippy::cast_precision_loss, reason = "n ≤ 256")]
    let nf = n as f32;
    rbot_scene::Camera2d::new(Vec2::new(0.45 * nf, -0.55 * nf), 0.6 * nf)
}

/// The picture's axes: a tick and its label every 90° along θ1 (bottom edge) and θ2 (left edge),
/// −180° and 180° being the two edges, and the names "θ1 →" and "θ2 ↑".
pub fn draw_axes(p: &Painter2d, n: usize, color: Color32) {
    #[expect(clippy::cast_precision_loss, reason = "n ≤ 256")]
    let nf = n as f32;
    let bottom = -nf;
    for (k, deg) in [-180, -90, 0, 90, 180].into_iter().enumerate() {
        #[expect(clippy::cast_precision_loss, reason = "k ≤ 4")]
        let frac = k as f32 / 4.0;
        let (x, y) = (frac * nf, bottom + frac * nf);
        p.segment(
            Vec2::new(x, bottom),
            Vec2::new(x, bottom - 0.02 * nf),
            Stroke::new(1.0, color),
        );
        p.label(
            Vec2::new(x, bottom),
            egui::Vec2::new(0.0, 14.0),
            &format!("{deg}°"),
            color,
        );
        p.segment(
            Vec2::new(0.0, y),
            Vec2::new(-0.02 * nf, y),
            Stroke::new(1.0, color),
        );
        p.label(
            Vec2::new(0.0, y),
            egui::Vec2::new(-24.0, 0.0),
            &format!("{deg}°"),
            color,
        );
    }
    p.label(
        Vec2::new(nf / 2.0, -nf),
        egui::Vec2::new(0.0, 30.0),
        "θ1 →",
        color,
    );
    p.label(
        Vec2::new(0.0, -0.375 * nf),
        egui::Vec2::new(-26.0, 0.0),
        "θ2 ↑",
        color,
    );
}

/// The world point of configuration `(θ1, θ2)` (radians, any branch) in the picture of `n × n`
/// cells: `x = (θ1 + π) / (2π/n)`, `y = (θ2 + π) / (2π/n) − n` with both angles wrapped to
/// `(−π, π]`.
pub fn c_world(n: usize, theta1: f64, theta2: f64) -> Vec2 {
    #[expect(clippy::cast_precision_loss, reason = "n ≤ 256")]
    let nf = n as f64;
    let cell = TAU / nf;
    convert::vec2(
        (wrap_to_pi(theta1) + PI) / cell,
        (wrap_to_pi(theta2) + PI) / cell - nf,
    )
}

/// The part of the segment `a → b` (world points) inside the picture `[0, n] × [−n, 0]`, if any
/// (Liang–Barsky: the parameter interval where all four half-planes hold).
pub fn clip_to_picture(n: usize, a: Vec2, b: Vec2) -> Option<(Vec2, Vec2)> {
    #[expect(clippy::cast_precision_loss, reason = "n ≤ 256")]
    let nf = n as f32;
    let d = b - a;
    let (mut t0, mut t1) = (0.0_f32, 1.0_f32);
    // Each side as p · t ≤ q: x ≥ 0, x ≤ n, y ≥ −n, y ≤ 0.
    for (p, q) in [(-d.x, a.x), (d.x, nf - a.x), (-d.y, a.y + nf), (d.y, -a.y)] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    (t0 <= t1).then(|| (a + d * t0, a + d * t1))
}

/// The shortest motion from `a` to `b` on the torus, as picture segments: one segment, or two when
/// it crosses ±180° (out through one edge, back in through the opposite one), each clipped to the
/// picture.
pub fn torus_pieces(n: usize, a: (f64, f64), b: (f64, f64)) -> Vec<(Vec2, Vec2)> {
    #[expect(clippy::cast_precision_loss, reason = "n ≤ 256")]
    let cell = TAU / n as f64;
    let d = (wrap_to_pi(b.0 - a.0), wrap_to_pi(b.1 - a.1));
    let end = (wrap_to_pi(a.0) + d.0, wrap_to_pi(a.1) + d.1);
    let step = convert::vec2(d.0 / cell, d.1 / cell);
    let (wa, wb) = (c_world(n, a.0, a.1), c_world(n, b.0, b.1));
    let inside = |x: f64| x > -PI && x <= PI;
    let pieces = if inside(end.0) && inside(end.1) {
        vec![(wa, wa + step)]
    } else {
        vec![(wa, wa + step), (wb - step, wb)]
    };
    pieces
        .into_iter()
        .filter_map(|(p, q)| clip_to_picture(n, p, q))
        .collect()
}

/// A workspace obstacle (circle or convex polygon, world coordinates) filled and outlined.
pub fn draw_obstacle(p: &Painter2d, o: &Obstacle, fill: Color32, stroke: Stroke) {
    match o {
        Obstacle::Circle { center, radius } => {
            p.egui_painter().circle(
                p.to_screen(convert::vec2(center.0, center.1)),
                convert::f(*radius) * p.pixels_per_unit(),
                fill,
                stroke,
            );
        }
        Obstacle::Polygon(v) => {
            let points = v
                .iter()
                .map(|&(x, y)| p.to_screen(convert::vec2(x, y)))
                .collect();
            p.egui_painter()
                .add(Shape::convex_polygon(points, fill, stroke));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn configurations_map_to_their_cells_and_wrap() {
        // (−π, −π) is the bottom-left corner, (0, 0) the centre, 4 cells of 2π/8 per half.
        assert_eq!(
            c_world(8, -PI + 1e-12, -PI + 1e-12).round(),
            Vec2::new(0.0, -8.0)
        );
        assert_eq!(c_world(8, 0.0, 0.0), Vec2::new(4.0, -4.0));
        assert_eq!(c_world(8, TAU, 0.0), c_world(8, 0.0, 0.0));
    }

    #[test]
    fn a_motion_across_the_seam_is_drawn_as_two_pieces() {
        let near = torus_pieces(8, (0.1, 0.0), (0.2, 0.0));
        assert_eq!(near.len(), 1);
        let across = torus_pieces(8, (PI - 0.1, 0.0), (-PI + 0.1, 0.0));
        assert_eq!(across.len(), 2);
        // Out through the right edge, in through the left one, each clipped at the edge.
        assert!((across[0].1.x - 8.0).abs() < 1e-4, "{across:?}");
        assert!(across[1].0.x.abs() < 1e-4, "{across:?}");
        assert!(
            (across[0].0.y - across[0].1.y).abs() < 1e-4,
            "θ2 does not change"
        );
    }

    #[test]
    fn clipping_keeps_what_is_inside_the_picture() {
        let inside = (Vec2::new(1.0, -1.0), Vec2::new(3.0, -2.0));
        assert_eq!(clip_to_picture(4, inside.0, inside.1), Some(inside));
        let (a, b) =
            clip_to_picture(4, Vec2::new(-2.0, -1.0), Vec2::new(2.0, -1.0)).expect("crosses");
        assert_eq!((a, b), (Vec2::new(0.0, -1.0), Vec2::new(2.0, -1.0)));
        assert_eq!(
            clip_to_picture(4, Vec2::new(5.0, -1.0), Vec2::new(6.0, -2.0)),
            None
        );
        assert_eq!(
            clip_to_picture(4, Vec2::new(1.0, 1.0), Vec2::new(2.0, 0.5)),
            None
        );
    }
}
