//! A grid of coloured cells (an occupancy grid, a discretised configuration space) drawn as one
//! texture inside a [`View2d`], with the cell under the pointer and the cells a drag paints over.
//!
//! Cell `(row, col)` covers the world square `x ∈ [col, col + 1]`, `y ∈ [−(row + 1), −row]`: row 0 is at
//! the top, as in the grid text a student types, and one cell is one world unit. The colours are
//! uploaded as a texture (nearest filtering, so cells stay sharp at any zoom) only when the caller's
//! `version` changes, so a 1000 × 1000 grid costs one quad per frame, not a million rectangles. When
//! the version moved on by one and the caller said which cells changed since the previous version
//! ([`CellColors::begin_changes`], then [`CellColors::set`]), only the band of rows they span is
//! uploaded (a search that touches a few hundred cells per frame on a 500 × 500 grid sends a few
//! rows, not the whole megabyte).
//!
//! The primary button (or one finger) paints: [`CellGridResponse::painted`] lists every cell the
//! pointer crossed this frame, in order and without gaps even for fast strokes. The middle and
//! secondary buttons pan; pinch or ctrl/⌘ + scroll zooms.

use egui::{Color32, ColorImage, Pos2, TextureHandle, TextureOptions, Ui};
use glam::Vec2;

use crate::view2d::{Camera2d, Painter2d, View2d};

/// The largest grid side [`CellGrid`] shows (egui textures are limited to a few thousand texels per
/// side on the web).
pub const MAX_SIDE: usize = 2048;

/// The colours of a `rows × cols` grid, row-major (row 0 first), and the rows changed since
/// [`Self::begin_changes`] (for partial texture uploads; not part of equality).
#[derive(Clone, Debug)]
pub struct CellColors {
    /// Number of rows.
    pub rows: usize,
    /// Number of columns.
    pub cols: usize,
    /// `rows × cols` colours, row-major. Writing here directly is not tracked: the next upload
    /// of a changed version is then a full one only if [`Self::begin_changes`] was not called.
    pub colors: Vec<Color32>,
    /// First and last row changed since [`Self::begin_changes`]; `None` when untracked (a full
    /// upload) or nothing changed.
    changed: Option<(usize, usize)>,
    /// Whether changes are tracked since [`Self::begin_changes`].
    tracking: bool,
}

impl PartialEq for CellColors {
    fn eq(&self, other: &Self) -> bool {
        (self.rows, self.cols) == (other.rows, other.cols) && self.colors == other.colors
    }
}

impl CellColors {
    /// A grid filled with one colour; sides are clamped to `1 ..= MAX_SIDE`.
    pub fn filled(rows: usize, cols: usize, color: Color32) -> Self {
        let (rows, cols) = (rows.clamp(1, MAX_SIDE), cols.clamp(1, MAX_SIDE));
        Self {
            rows,
            cols,
            colors: vec![color; rows * cols],
            changed: None,
            tracking: false,
        }
    }

    /// Starts a new version: from now on [`Self::set`] records which rows change, so that a
    /// [`CellGrid`] showing the previous version uploads only those rows. Call it once per version,
    /// before its changes.
    pub fn begin_changes(&mut self) {
        self.changed = None;
        self.tracking = true;
    }

    /// The rows changed since [`Self::begin_changes`] as `(first, last)`, or `None` if changes
    /// are not tracked or none was made.
    pub fn changed_rows(&self) -> Option<(usize, usize)> {
        if self.tracking { self.changed } else { None }
    }

    /// Sets the colour of one cell (ignored outside the grid).
    pub fn set(&mut self, row: usize, col: usize, color: Color32) {
        if row < self.rows && col < self.cols {
            self.colors[row * self.cols + col] = color;
            if self.tracking {
                self.changed = Some(match self.changed {
                    Some((lo, hi)) => (lo.min(row), hi.max(row)),
                    None => (row, row),
                });
            }
        }
    }

    /// The colour of one cell, if it is inside the grid.
    pub fn get(&self, row: usize, col: usize) -> Option<Color32> {
        (row < self.rows && col < self.cols).then(|| self.colors[row * self.cols + col])
    }
}

/// A camera that shows a whole `rows × cols` grid with a small margin in a view of any shape (for a
/// known view size, [`fit_camera_in`] is tighter).
#[expect(
    clippy::cast_precision_loss,
    reason = "grid sides are at most MAX_SIDE, exact in f32"
)]
pub fn fit_camera(rows: usize, cols: usize) -> Camera2d {
    let (w, h) = (cols.max(1) as f32, rows.max(1) as f32);
    Camera2d::new(Vec2::new(w / 2.0, -h / 2.0), 0.52 * w.max(h))
}

/// The camera that fits a `rows × cols` grid snugly (4 % margin) into a view of `view` points.
#[expect(
    clippy::cast_precision_loss,
    reason = "grid sides are at most MAX_SIDE, exact in f32"
)]
pub fn fit_camera_in(rows: usize, cols: usize, view: egui::Vec2) -> Camera2d {
    let (w, h) = (cols.max(1) as f32, rows.max(1) as f32);
    let (vw, vh) = (view.x.max(1.0), view.y.max(1.0));
    let shorter = vw.min(vh);
    // pixels per unit = shorter / (2 half_extent); the grid must fit both ways.
    let half_extent = 0.52 * (shorter * w / vw).max(shorter * h / vh);
    Camera2d::new(Vec2::new(w / 2.0, -h / 2.0), half_extent)
}

/// The cell containing world point `p`, if it is inside a `rows × cols` grid.
#[expect(
    clippy::cast_possible_truncation,
    clippy::cast_sign_loss,
    clippy::cast_precision_loss,
    reason = "floor of a non-negative coordinate within MAX_SIDE"
)]
pub fn cell_at(p: Vec2, rows: usize, cols: usize) -> Option<(usize, usize)> {
    let (x, y) = (p.x, -p.y);
    if !(x.is_finite() && y.is_finite()) || x < 0.0 || y < 0.0 {
        return None;
    }
    let (c, r) = (x.floor() as usize, y.floor() as usize);
    (r < rows && c < cols && x < cols as f32 && y < rows as f32).then_some((r, c))
}

/// The centre of cell `(row, col)` in world coordinates.
#[expect(
    clippy::cast_precision_loss,
    reason = "grid indices are at most MAX_SIDE, exact in f32"
)]
pub fn cell_center(row: usize, col: usize) -> Vec2 {
    Vec2::new(col as f32 + 0.5, -(row as f32) - 0.5)
}

/// Every cell the straight segment from `a` to `b` (world points) passes through, in order, without
/// gaps (a supercover walk: a stroke across a diagonal visits one of the two side cells too).
pub fn cells_on_segment(a: Vec2, b: Vec2, rows: usize, cols: usize) -> Vec<(usize, usize)> {
    let len = (b - a).length();
    if !len.is_finite() {
        return Vec::new();
    }
    // Steps of a quarter cell never skip a cell.
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "a bounded, non-negative step count"
    )]
    let steps = ((len * 4.0).ceil() as usize).clamp(1, 4 * 4 * MAX_SIDE);
    let mut out: Vec<(usize, usize)> = Vec::new();
    for k in 0..=steps {
        #[expect(clippy::cast_precision_loss, reason = "bounded step count")]
        let t = k as f32 / steps as f32;
        if let Some(cell) = cell_at(a.lerp(b, t), rows, cols)
            && out.last() != Some(&cell)
        {
            out.push(cell);
        }
    }
    out
}

/// What a [`CellGrid`] sent to the GPU this frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Upload {
    /// Nothing: the texture already showed this version (or the tracked change was empty).
    Nothing,
    /// Rows `first ..= last` only (a tracked change since the previous version).
    Rows(usize, usize),
    /// The whole grid.
    Full,
}

/// What happened in a [`CellGrid`] this frame.
pub struct CellGridResponse {
    /// What was uploaded to show this version.
    pub upload: Upload,
    /// The egui response of the view.
    pub response: egui::Response,
    /// The cell under the pointer.
    pub hovered: Option<(usize, usize)>,
    /// The cells a primary drag crossed this frame, in order (the first frame of a drag includes the
    /// cell where the button went down).
    pub painted: Vec<(usize, usize)>,
    /// `true` on the frame a primary drag (or a click) starts.
    pub stroke_started: bool,
    /// `true` when the camera moved.
    pub camera_changed: bool,
}

/// A view of a [`CellColors`] grid with pan, zoom and painting.
pub struct CellGrid<'a> {
    id_salt: egui::IdSalt,
    camera: &'a mut Camera2d,
    home: Camera2d,
    size: egui::Vec2,
}

#[derive(Clone)]
struct CachedTexture {
    version: u64,
    handle: TextureHandle,
}

impl<'a> CellGrid<'a> {
    /// A grid view identified by `id_salt`, looking through `camera`; `home` is where reset returns
    /// (see [`fit_camera`]).
    pub fn new(id_salt: impl egui::AsIdSalt, camera: &'a mut Camera2d, home: Camera2d) -> Self {
        Self {
            id_salt: egui::IdSalt::new(id_salt),
            camera,
            home,
            size: egui::vec2(400.0, 400.0),
        }
    }

    /// Size in points (default 400 × 400).
    #[must_use]
    pub fn size(mut self, size: egui::Vec2) -> Self {
        self.size = size;
        self
    }

    /// Shows `cells` (re-uploaded only when `version` differs from the last call with this id), then
    /// calls `overlay` to draw on top in world coordinates (paths, markers, labels).
    pub fn show<R>(
        self,
        ui: &mut Ui,
        cells: &CellColors,
        version: u64,
        overlay: impl FnOnce(&Painter2d) -> R,
    ) -> (CellGridResponse, R) {
        let Self {
            id_salt,
            camera,
            home,
            size,
        } = self;
        let id = ui.make_persistent_id(id_salt);
        let (handle, upload) = texture(ui, id, cells, version);
        let (rows, cols) = (cells.rows, cells.cols);
        let last_key = id.with("last_pointer");
        let (view, (hovered, painted, stroke_started, result)) = View2d::new(camera, home)
            .size(size)
            .primary_drag_pans(false)
            .show(ui, |p| {
                let top_left = p.to_screen(Vec2::ZERO);
                #[expect(
                    clippy::cast_precision_loss,
                    reason = "grid sides are at most MAX_SIDE, exact in f32"
                )]
                let bottom_right = p.to_screen(Vec2::new(cols as f32, -(rows as f32)));
                p.egui_painter().image(
                    handle.id(),
                    egui::Rect::from_two_pos(top_left, bottom_right),
                    egui::Rect::from_min_max(Pos2::ZERO, Pos2::new(1.0, 1.0)),
                    Color32::WHITE,
                );
                let ctx = p.egui_painter().ctx().clone();
                let pointer = ctx.input(|i| i.pointer.latest_pos());
                let primary_down = ctx.input(|i| i.pointer.primary_down());
                let hovered = pointer
                    .filter(|pos| p.rect().contains(*pos))
                    .and_then(|pos| cell_at(p.to_world(pos), rows, cols));
                let last: Option<Vec2> = ctx.data(|d| d.get_temp(last_key));
                let mut painted = Vec::new();
                let mut started = false;
                match (pointer, primary_down) {
                    (Some(pos), true) => {
                        let now = p.to_world(pos);
                        let pressed_inside = ctx
                            .input(|i| i.pointer.press_origin())
                            .is_some_and(|o| p.rect().contains(o));
                        if pressed_inside {
                            let from = last.unwrap_or_else(|| {
                                started = true;
                                now
                            });
                            painted = cells_on_segment(from, now, rows, cols);
                            ctx.data_mut(|d| d.insert_temp(last_key, now));
                        }
                    }
                    _ => ctx.data_mut(|d| d.remove::<Vec2>(last_key)),
                }
                (hovered, painted, started, overlay(p))
            });
        (
            CellGridResponse {
                upload,
                response: view.response,
                hovered,
                painted,
                stroke_started,
                camera_changed: view.camera_changed,
            },
            result,
        )
    }
}

/// The texture of the grid view `id` showing `cells` at `version`: unchanged, updated in the band
/// of rows changed since the previous version, or uploaded whole (see the module docs).
fn texture(ui: &Ui, id: egui::Id, cells: &CellColors, version: u64) -> (TextureHandle, Upload) {
    let key = id.with("texture");
    let cached: Option<CachedTexture> = ui.data(|d| d.get_temp(key));
    let same_size = |c: &CachedTexture| c.handle.size() == [cells.cols, cells.rows];
    let mut upload = Upload::Full;
    let handle = match cached {
        Some(c) if c.version == version => {
            upload = Upload::Nothing;
            c.handle
        }
        // The previous version is on the GPU and the caller knows which rows changed since:
        // upload that band only (nothing at all if no cell changed).
        Some(mut c) if c.version.wrapping_add(1) == version && same_size(&c) && cells.tracking => {
            upload = Upload::Nothing;
            if let Some((lo, hi)) = cells.changed {
                let band = cells.colors[lo * cells.cols..(hi + 1) * cells.cols].to_vec();
                let image = ColorImage::new([cells.cols, hi + 1 - lo], band);
                c.handle
                    .set_partial([0, lo], image, TextureOptions::NEAREST);
                upload = Upload::Rows(lo, hi);
            }
            c.version = version;
            let handle = c.handle.clone();
            ui.data_mut(|d| d.insert_temp(key, c));
            handle
        }
        other => {
            let image = ColorImage::new([cells.cols, cells.rows], cells.colors.clone());
            let handle = match other {
                Some(mut c) => {
                    c.handle.set(image, TextureOptions::NEAREST);
                    c.handle
                }
                None => ui.ctx().load_texture(
                    format!("rbot_cell_grid_{id:?}"),
                    image,
                    TextureOptions::NEAREST,
                ),
            };
            ui.data_mut(|d| {
                d.insert_temp(
                    key,
                    CachedTexture {
                        version,
                        handle: handle.clone(),
                    },
                );
            });
            handle
        }
    };
    (handle, upload)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_and_world_points_agree() {
        assert_eq!(cell_at(cell_center(3, 7), 10, 10), Some((3, 7)));
        assert_eq!(cell_at(Vec2::new(0.0, 0.0), 10, 10), Some((0, 0)));
        assert_eq!(
            cell_at(Vec2::new(10.0, -1.0), 10, 10),
            None,
            "right edge is outside"
        );
        assert_eq!(cell_at(Vec2::new(-0.1, -1.0), 10, 10), None);
        assert_eq!(cell_at(Vec2::new(1.0, 0.5), 10, 10), None, "above row 0");
        assert_eq!(cell_at(Vec2::new(f32::NAN, -1.0), 10, 10), None);
    }

    #[test]
    fn a_stroke_visits_every_cell_it_crosses_without_gaps() {
        let cells = cells_on_segment(cell_center(0, 0), cell_center(0, 9), 10, 10);
        assert_eq!(cells, (0..10).map(|c| (0, c)).collect::<Vec<_>>());
        // A diagonal stroke: consecutive cells are always neighbours (4- or 8-adjacent).
        let diag = cells_on_segment(cell_center(0, 0), cell_center(9, 9), 10, 10);
        assert_eq!(diag.first(), Some(&(0, 0)));
        assert_eq!(diag.last(), Some(&(9, 9)));
        for w in diag.windows(2) {
            let dr = w[0].0.abs_diff(w[1].0);
            let dc = w[0].1.abs_diff(w[1].1);
            assert!(dr <= 1 && dc <= 1, "{w:?}");
        }
        assert!(cells_on_segment(Vec2::ZERO, Vec2::splat(f32::INFINITY), 5, 5).is_empty());
    }

    #[test]
    fn a_snug_camera_shows_the_whole_grid() {
        let view = egui::vec2(500.0, 300.0);
        for (rows, cols) in [(12, 20), (100, 10), (1, 1), (2048, 2048)] {
            let cam = fit_camera_in(rows, cols, view);
            let rect = egui::Rect::from_min_size(Pos2::ZERO, view);
            let t = cam.screen_from_world(rect);
            #[expect(clippy::cast_precision_loss, reason = "small test sizes")]
            let corner = t.transform_point2(Vec2::new(cols as f32, -(rows as f32)));
            let origin = t.transform_point2(Vec2::ZERO);
            assert!(
                origin.x >= 0.0 && origin.y >= 0.0,
                "{rows}×{cols}: {origin}"
            );
            assert!(
                corner.x <= view.x && corner.y <= view.y,
                "{rows}×{cols}: {corner}"
            );
            let used = ((corner.x - origin.x) / view.x).max((corner.y - origin.y) / view.y);
            assert!(used > 0.9, "{rows}×{cols}: snug ({used})");
        }
    }

    #[test]
    fn filled_grids_are_bounded() {
        let g = CellColors::filled(0, usize::MAX, Color32::RED);
        assert_eq!((g.rows, g.cols), (1, MAX_SIDE));
        let mut g = CellColors::filled(2, 3, Color32::BLACK);
        g.set(1, 2, Color32::WHITE);
        g.set(5, 5, Color32::WHITE);
        assert_eq!(g.get(1, 2), Some(Color32::WHITE));
        assert_eq!(g.get(2, 0), None);
    }
}
