//! The constructions drawn in the 3D view: the axes, the projections onto the plane ⊥ ω, the
//! circles a point can move on, where they meet and the arcs turned through each angle — for the
//! subproblems as the student set them and for each step of the elbow manipulator, moved onto the
//! arm and named after it.

use std::f64::consts::TAU;

use egui::Color32;
use nalgebra::{Matrix4, Vector3};
use rbot_core::ik::{Circle, Solutions, Subproblem1, Subproblem2, Subproblem3};
use rbot_core::robot::rotation_about;
use rbot_core::se3;
use rbot_scene::glam::Vec3;
use rbot_scene::view3d::{PickId, Scene3d};

use super::SubproblemInput;
use crate::space::v3;

pub(super) const PICK_P: PickId = PickId(1);
pub(super) const PICK_Q: PickId = PickId(2);
const CIRCLE_SEGMENTS: u32 = 96;
const ARC_SEGMENTS: u32 = 48;

const COLOR_P: Color32 = Color32::from_rgb(255, 160, 60);
pub(super) const COLOR_Q: Color32 = Color32::from_rgb(90, 210, 120);
const COLOR_AXIS1: Color32 = Color32::from_rgb(90, 150, 255);
const COLOR_AXIS2: Color32 = Color32::from_rgb(200, 120, 255);
const COLOR_SOLUTION: Color32 = Color32::from_rgb(255, 90, 200);
const COLOR_OTHER: Color32 = Color32::from_rgb(150, 110, 140);
const COLOR_PROJECTION: Color32 = Color32::from_rgb(200, 200, 120);
pub(super) const COLOR_DELTA: Color32 = Color32::from_rgb(80, 210, 220);

/// Draws construction geometry moved by `place` (a rigid motion), with points of size `scale`.
pub(super) struct Draw<'a> {
    scene: &'a mut Scene3d,
    place: Matrix4<f64>,
    scale: f64,
}

impl<'a> Draw<'a> {
    pub(super) fn new(scene: &'a mut Scene3d, place: Matrix4<f64>, scale: f64) -> Self {
        Self {
            scene,
            place,
            scale,
        }
    }

    fn at(&self, x: &Vector3<f64>) -> Vec3 {
        v3(&se3::transform_point(&self.place, x))
    }

    fn radius(&self) -> f32 {
        rbot_scene::convert::f(0.05 * self.scale)
    }

    fn lift(&self) -> Vec3 {
        Vec3::Z * rbot_scene::convert::f(0.14 * self.scale)
    }

    pub(super) fn point(&mut self, x: &Vector3<f64>, color: Color32, label: &str) {
        let at = self.at(x);
        self.scene.sphere(at, self.radius(), color);
        if !label.is_empty() {
            self.scene.label(at + self.lift(), label, color);
        }
    }

    fn handle(&mut self, id: PickId, x: &Vector3<f64>, color: Color32, label: &str) {
        let at = self.at(x);
        self.scene.handle(id, at, self.radius() * 1.5, color);
        self.scene.label(at + self.lift() * 1.2, label, color);
    }

    fn axis(&mut self, point: &Vector3<f64>, dir: &Vector3<f64>, color: Color32, label: &str) {
        let half = 1.6 * self.scale;
        let (a, b) = (point - dir * half, point + dir * half);
        self.scene.line(self.at(&a), self.at(&b), color, 2.0);
        let tip = point + dir * (half * 0.92);
        self.scene.cone(
            self.at(&(tip - dir * (0.12 * self.scale))),
            self.at(&tip),
            self.radius() * 0.8,
            color,
        );
        self.scene
            .label(self.at(&(point + dir * (half * 1.05))), label, color);
    }

    fn line(&mut self, a: &Vector3<f64>, b: &Vector3<f64>, color: Color32, width: f32) {
        self.scene.line(self.at(a), self.at(b), color, width);
    }

    pub(super) fn dashed(&mut self, a: &Vector3<f64>, b: &Vector3<f64>, color: Color32) {
        let dash = rbot_scene::convert::f(0.05 * self.scale);
        self.scene
            .dashed_line(self.at(a), self.at(b), color, 1.5, dash);
    }

    fn arrow(&mut self, a: &Vector3<f64>, b: &Vector3<f64>, color: Color32, label: &str) {
        let r = self.radius() * 0.3;
        self.scene.arrow(self.at(a), self.at(b), r, color);
        if !label.is_empty() {
            self.scene
                .label(self.at(&((a + b) * 0.5)) + self.lift() * 0.6, label, color);
        }
    }

    fn circle(&mut self, c: &Circle, color: Color32, width: f32) {
        if !(c.radius.is_finite() && c.radius > 0.0) {
            return;
        }
        let (a, b) = plane_basis(&c.normal);
        let points: Vec<Vec3> = (0..=CIRCLE_SEGMENTS)
            .map(|k| {
                let t = TAU * f64::from(k) / f64::from(CIRCLE_SEGMENTS);
                self.at(&(c.centre + (a * t.cos() + b * t.sin()) * c.radius))
            })
            .collect();
        self.scene.polyline(&points, color, width);
    }

    /// The arc that `x` sweeps turning by `theta` about the axis through `r` along `omega`, labelled
    /// at its middle.
    fn arc(
        &mut self,
        omega: &Vector3<f64>,
        r: &Vector3<f64>,
        x: &Vector3<f64>,
        theta: f64,
        label: &str,
    ) {
        let along = |t: f64| r + rotation_about(omega, t) * (x - r);
        let points: Vec<Vec3> = (0..=ARC_SEGMENTS)
            .map(|k| self.at(&along(theta * f64::from(k) / f64::from(ARC_SEGMENTS))))
            .collect();
        self.scene.polyline(&points, COLOR_SOLUTION, 3.0);
        if !label.is_empty() {
            let mid = self.at(&along(theta / 2.0));
            self.scene
                .label(mid + self.lift() * 0.7, label, COLOR_SOLUTION);
        }
    }

    /// A faint square in the plane through `r` normal to `normal`.
    fn plane(&mut self, r: &Vector3<f64>, normal: &Vector3<f64>) {
        let (a, b) = plane_basis(normal);
        let h = 1.5 * self.scale;
        let corners = [
            (1.0, 1.0),
            (-1.0, 1.0),
            (-1.0, -1.0),
            (1.0, -1.0),
            (1.0, 1.0),
        ];
        let points: Vec<Vec3> = corners
            .iter()
            .map(|(s, t)| self.at(&(r + (a * *s + b * *t) * h)))
            .collect();
        self.scene
            .polyline(&points, Color32::from_rgb(110, 110, 80), 1.0);
    }
}

/// Two unit vectors spanning the plane normal to the unit vector `n`.
fn plane_basis(n: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let e = if n.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    let a = (e - n * n.dot(&e)).normalize();
    (a, n.cross(&a))
}

/// The plane through `r` normal to `omega`, the projections `u′`, `v′` drawn from `r`, and dashed
/// lines from `p` and `q` down to them (along `omega`).
fn draw_projections(
    d: &mut Draw<'_>,
    r: &Vector3<f64>,
    omega: &Vector3<f64>,
    [p, q]: [&Vector3<f64>; 2],
    [u_proj, v_proj]: [&Vector3<f64>; 2],
) {
    d.plane(r, omega);
    d.arrow(r, &(r + u_proj), COLOR_PROJECTION, "u′");
    d.arrow(r, &(r + v_proj), COLOR_PROJECTION, "v′");
    d.dashed(p, &(r + u_proj), COLOR_PROJECTION);
    d.dashed(q, &(r + v_proj), COLOR_PROJECTION);
}

/// The points `p` and `q` of a construction: handles that can be dragged, or plain points.
fn draw_ends(d: &mut Draw<'_>, p: &Vector3<f64>, q: &Vector3<f64>, labels: &Labels, handles: bool) {
    if handles {
        d.handle(PICK_P, p, COLOR_P, labels.p);
        d.handle(PICK_Q, q, COLOR_Q, labels.q);
    } else {
        d.point(p, COLOR_P, labels.p);
        d.point(q, COLOR_Q, labels.q);
    }
}

/// The handles `p` and `q` of a subproblem whose axes are not valid (nothing else can be drawn).
pub(super) fn draw_handles(d: &mut Draw<'_>, input: &SubproblemInput) {
    draw_ends(d, &input.p_v(), &input.q_v(), &Labels::SUBPROBLEM1, true);
}

/// The names written in a construction (empty: none): the points `p` and `q`, the point `r` where
/// the axes meet, the axes (the second one for subproblem 2 only), the solution points (`c₁`, `c₂`
/// of subproblem 2, the turned points of subproblem 3) and the angles.
pub(super) struct Labels {
    p: &'static str,
    q: &'static str,
    r: &'static str,
    axes: [&'static str; 2],
    points: [&'static str; 2],
    angles: [&'static str; 2],
}

impl Labels {
    /// Subproblem 1 as the student set it.
    pub(super) const SUBPROBLEM1: Self = Self::new(["p", "q", ""], ["ω", ""], ["", ""], ["θ", ""]);
    /// Step 4 of the elbow manipulator: subproblem 1 about axis 6.
    pub(super) const ROLL: Self = Self::new(["p", "g p", ""], ["ξ₆", ""], ["", ""], ["θ₆", ""]);
    /// Subproblem 2 as the student set it.
    pub(super) const SUBPROBLEM2: Self =
        Self::new(["p", "q", "r"], ["ω₁", "ω₂"], ["c₁", "c₂"], ["θ₁", "θ₂"]);
    /// Step 2 of the elbow manipulator: subproblem 2 about axes 1 and 2, meeting at the shoulder.
    pub(super) const SHOULDER: Self = Self::new(
        ["e^[ξ₃]θ₃ c₅", "g c₅", "c₀"],
        ["ξ₁", "ξ₂"],
        ["c₁", "c₂"],
        ["θ₁", "θ₂"],
    );
    /// Step 3 of the elbow manipulator: subproblem 2 about axes 4 and 5, meeting at the wrist centre.
    pub(super) const WRIST: Self = Self::new(
        ["p₆", "g p₆", "c₅"],
        ["ξ₄", "ξ₅"],
        ["c₁", "c₂"],
        ["θ₄", "θ₅"],
    );
    /// Subproblem 3 as the student set it.
    pub(super) const SUBPROBLEM3: Self = Self::new(
        ["p", "q", ""],
        ["ω", ""],
        ["e^[ξ]θ₁ p", "e^[ξ]θ₂ p"],
        ["θ₁", "θ₂"],
    );
    /// Step 1 of the elbow manipulator: subproblem 3 about axis 3.
    pub(super) const ELBOW: Self = Self::new(["c₅", "c₀", ""], ["ξ₃", ""], ["", ""], ["θ₃", "θ₃"]);

    const fn new(
        [p, q, r]: [&'static str; 3],
        axes: [&'static str; 2],
        points: [&'static str; 2],
        angles: [&'static str; 2],
    ) -> Self {
        Self {
            p,
            q,
            r,
            axes,
            points,
            angles,
        }
    }
}

/// The solution points of subproblems 2 and 3, each with a dashed line from `from` (in `dash`, or
/// in the point's own colour) and its name: pink when it is the branch `chosen` (every one when
/// `None`), faded otherwise; `arcs(d, k, point)` then draws the turns that reach a pink one.
fn draw_solution_points(
    d: &mut Draw<'_>,
    points: &[Vector3<f64>],
    from: &Vector3<f64>,
    dash: Option<Color32>,
    names: [&str; 2],
    chosen: Option<usize>,
    mut arcs: impl FnMut(&mut Draw<'_>, usize, &Vector3<f64>),
) {
    for (k, x) in points.iter().enumerate() {
        let picked = chosen.is_none_or(|b| b == k);
        let color = if picked { COLOR_SOLUTION } else { COLOR_OTHER };
        d.dashed(from, x, dash.unwrap_or(color));
        d.point(x, color, names.get(k).copied().unwrap_or(""));
        if picked {
            arcs(d, k, x);
        }
    }
}

pub(super) fn draw_sp1(
    d: &mut Draw<'_>,
    sp: &Subproblem1,
    labels: &Labels,
    handles: bool,
    plane: bool,
) {
    let r = sp.point;
    d.axis(&r, &sp.omega, COLOR_AXIS1, labels.axes[0]);
    if plane {
        draw_projections(d, &r, &sp.omega, [&sp.p, &sp.q], [&sp.u_proj, &sp.v_proj]);
    }
    d.circle(&sp.circle_p, COLOR_P, 2.0);
    let same = (sp.circle_p.centre - sp.circle_q.centre).norm()
        + (sp.circle_p.radius - sp.circle_q.radius).abs()
        <= 1e-9 * sp.u.norm().max(1.0);
    if !same {
        // q's own circle about the axis; the two coincide exactly when there is a solution.
        d.circle(&sp.circle_q, COLOR_Q, 1.5);
    }
    d.dashed(&sp.circle_p.centre, &sp.p, COLOR_P);
    d.dashed(&sp.circle_q.centre, &sp.q, COLOR_Q);
    if let Solutions::Finite(ts) = &sp.solutions
        && let Some(&t) = ts.first()
    {
        // The arc ends at e^[ξ]θ p, which is q.
        d.arc(&sp.omega, &r, &sp.p, t, labels.angles[0]);
    }
    draw_ends(d, &sp.p, &sp.q, labels, handles);
}

pub(super) fn draw_sp2(
    d: &mut Draw<'_>,
    sp: &Subproblem2,
    labels: &Labels,
    chosen: Option<usize>,
    handles: bool,
) {
    let r = sp.point;
    d.axis(&r, &sp.omega1, COLOR_AXIS1, labels.axes[0]);
    d.axis(&r, &sp.omega2, COLOR_AXIS2, labels.axes[1]);
    d.point(&r, Color32::from_gray(220), labels.r);
    d.circle(&sp.circle_p, COLOR_AXIS2, 2.0);
    d.circle(&sp.circle_q, COLOR_AXIS1, 2.0);
    d.dashed(&sp.circle_p.centre, &sp.p, COLOR_AXIS2);
    d.dashed(&sp.circle_q.centre, &sp.q, COLOR_AXIS1);
    let pairs = sp.solutions.values();
    draw_solution_points(
        d,
        &sp.intersections,
        &r,
        None,
        labels.points,
        chosen,
        |d, k, c| {
            if let Some([t1, t2]) = pairs.get(k) {
                let named = chosen.unwrap_or(0) == k;
                let name = |i: usize| if named { labels.angles[i] } else { "" };
                d.arc(&sp.omega2, &r, &sp.p, *t2, name(1));
                d.arc(&sp.omega1, &r, c, *t1, name(0));
            }
        },
    );
    draw_ends(d, &sp.p, &sp.q, labels, handles);
}

pub(super) fn draw_sp3(
    d: &mut Draw<'_>,
    sp: &Subproblem3,
    labels: &Labels,
    chosen: Option<usize>,
    handles: bool,
) {
    let r = sp.point;
    d.axis(&r, &sp.omega, COLOR_AXIS1, labels.axes[0]);
    if handles {
        draw_projections(d, &r, &sp.omega, [&sp.p, &sp.q], [&sp.u_proj, &sp.v_proj]);
    }
    d.circle(&sp.circle_p, COLOR_P, 2.0);
    d.dashed(&sp.circle_p.centre, &sp.p, COLOR_P);
    if sp.delta_proj_squared >= 0.0 {
        d.circle(
            &Circle {
                centre: sp.q_proj,
                normal: sp.omega,
                radius: sp.delta_proj_squared.sqrt(),
            },
            COLOR_DELTA,
            1.5,
        );
    }
    d.line(&sp.q, &sp.q_proj, COLOR_DELTA, 1.0);
    if handles && sp.delta <= 1.6 {
        // The sphere of points at distance δ from q (left out when it would fill the view).
        let fill = Color32::from_rgba_unmultiplied(80, 210, 220, 28);
        let at = d.at(&sp.q);
        d.scene
            .sphere(at, rbot_scene::convert::f(sp.delta * d.scale), fill);
    }
    let values = sp.solutions.values();
    let dash = Some(COLOR_DELTA);
    draw_solution_points(
        d,
        &sp.points,
        &sp.q,
        dash,
        labels.points,
        chosen,
        |d, k, _| {
            if let Some(t) = values.get(k) {
                let name = labels.angles.get(k).copied().unwrap_or("");
                d.arc(&sp.omega, &r, &sp.p, *t, name);
            }
        },
    );
    draw_ends(d, &sp.p, &sp.q, labels, handles);
}
