//! The cell grid view on lavapipe: a snapshot of a small occupancy grid with an overlay, hovering
//! reports the cell under the pointer, and a primary drag paints every cell it crosses (without
//! panning), while a secondary drag pans.

use egui::Color32;
use rbot_scene::Camera2d;
use rbot_scene::cell_grid::{CellColors, CellGrid, Upload, cell_center, fit_camera_in};
use rbot_test_support::{drag, harness_builder};

const ROWS: usize = 12;
const COLS: usize = 20;

const VIEW: egui::Vec2 = egui::vec2(500.0, 340.0);

fn home() -> Camera2d {
    fit_camera_in(ROWS, COLS, VIEW)
}

struct State {
    camera: Camera2d,
    cells: CellColors,
    version: u64,
    hovered: Option<(usize, usize)>,
    painted: Vec<(usize, usize)>,
    strokes: usize,
    screen_of: Vec<egui::Pos2>,
    upload: Option<Upload>,
}

fn initial() -> CellColors {
    let mut c = CellColors::filled(ROWS, COLS, Color32::from_rgb(30, 33, 38));
    for r in 2..10 {
        c.set(r, 7, Color32::from_rgb(150, 156, 170));
    }
    for col in 12..18 {
        c.set(5, col, Color32::from_rgb(150, 156, 170));
    }
    c.set(1, 1, Color32::from_rgb(80, 200, 110));
    c.set(10, 18, Color32::from_rgb(230, 80, 80));
    c
}

fn harness() -> egui_kittest::Harness<'static, State> {
    harness_builder(egui::vec2(520.0, 360.0)).build_ui_state(
        |ui, s: &mut State| {
            egui::CentralPanel::default().show(ui, |ui| {
                let (r, centres) = CellGrid::new("grid", &mut s.camera, home())
                    .size(VIEW)
                    .show(ui, &s.cells, s.version, |p| {
                        // An overlay: a path from the green to the red cell, in world coordinates.
                        let path = [cell_center(1, 1), cell_center(1, 10), cell_center(10, 18)];
                        p.polyline(
                            &path,
                            egui::Stroke::new(2.0, Color32::from_rgb(255, 210, 60)),
                        );
                        [cell_center(0, 0), cell_center(11, 19), cell_center(6, 3)]
                            .map(|c| p.to_screen(c))
                            .to_vec()
                    });
                s.hovered = r.hovered;
                s.upload = Some(r.upload);
                if r.stroke_started {
                    s.strokes += 1;
                }
                for &(row, col) in &r.painted {
                    s.cells.set(row, col, Color32::from_rgb(150, 156, 170));
                    s.painted.push((row, col));
                    s.version += 1;
                }
                s.screen_of = centres;
            });
        },
        State {
            camera: home(),
            cells: initial(),
            version: 0,
            hovered: None,
            painted: Vec::new(),
            strokes: 0,
            screen_of: Vec::new(),
            upload: None,
        },
    )
}

#[test]
fn a_grid_with_an_overlay_matches_its_snapshot() {
    let mut h = harness();
    h.run();
    h.snapshot("cell_grid/walls_and_path");
}

#[test]
fn hovering_names_the_cell_and_dragging_paints_a_gapless_stroke() {
    let mut h = harness();
    h.run();
    let [top_left, bottom_right, left] = [
        h.state().screen_of[0],
        h.state().screen_of[1],
        h.state().screen_of[2],
    ];
    h.hover_at(top_left);
    h.run();
    assert_eq!(h.state().hovered, Some((0, 0)));
    h.hover_at(bottom_right);
    h.run();
    assert_eq!(h.state().hovered, Some((11, 19)));

    let camera = h.state().camera;
    // A fast horizontal stroke along row 6 from column 3 to about column 16.
    let to = left + egui::vec2(13.0 * (bottom_right.x - top_left.x) / 19.0, 0.0);
    drag(&mut h, left, to);
    let s = h.state();
    assert_eq!(s.camera, camera, "painting does not pan");
    assert_eq!(s.strokes, 1);
    let row6: Vec<usize> = s.painted.iter().filter(|c| c.0 == 6).map(|c| c.1).collect();
    assert!(
        row6.first() == Some(&3),
        "the stroke starts where the button went down: {row6:?}"
    );
    for col in 3..=16 {
        assert!(row6.contains(&col), "column {col} painted: {row6:?}");
        assert_eq!(s.cells.get(6, col), Some(Color32::from_rgb(150, 156, 170)));
    }
}

#[test]
fn a_secondary_drag_pans_instead_of_painting() {
    let mut h = harness();
    h.run();
    let from = h.state().screen_of[2];
    h.hover_at(from);
    h.run();
    h.event(egui::Event::PointerButton {
        pos: from,
        button: egui::PointerButton::Secondary,
        pressed: true,
        modifiers: egui::Modifiers::NONE,
    });
    h.run();
    for k in 1..=5 {
        h.hover_at(from + egui::vec2(12.0 * k as f32, 0.0));
        h.run();
    }
    h.event(egui::Event::PointerButton {
        pos: from + egui::vec2(60.0, 0.0),
        button: egui::PointerButton::Secondary,
        pressed: false,
        modifiers: egui::Modifiers::NONE,
    });
    h.run();
    let s = h.state();
    assert!(s.painted.is_empty(), "nothing painted: {:?}", s.painted);
    assert!(
        s.camera.center.x < home().center.x - 0.5,
        "the view panned: {:?}",
        s.camera
    );
}

#[test]
fn a_tracked_change_uploads_only_its_rows_and_looks_like_a_full_upload() {
    let mut h = harness();
    h.run();
    h.run();
    let red = Color32::from_rgb(230, 60, 60);
    let blue = Color32::from_rgb(60, 90, 230);
    {
        let s = h.state_mut();
        s.cells.begin_changes();
        s.cells.set(3, 2, red);
        s.cells.set(8, 15, blue);
        assert_eq!(s.cells.changed_rows(), Some((3, 8)));
        s.version += 1;
    }
    // One frame (run() would go on until nothing changes, and report the last frame's output).
    h.step();
    assert_eq!(h.state().upload, Some(Upload::Rows(3, 8)));
    let incremental = h.render().expect("render");
    // The same colours uploaded whole by a fresh view give the same picture ...
    let mut fresh = harness();
    fresh.state_mut().cells = h.state().cells.clone();
    fresh.state_mut().version = 100;
    fresh.step();
    assert_eq!(fresh.state().upload, Some(Upload::Full));
    fresh.run();
    assert_eq!(
        fresh.state().upload,
        Some(Upload::Nothing),
        "later frames upload nothing"
    );
    let full = fresh.render().expect("render");
    assert!(
        incremental.as_raw() == full.as_raw(),
        "partial and full uploads differ"
    );
    // ... which is not the picture before the change.
    let mut before = harness();
    before.run();
    assert!(before.render().expect("render").as_raw() != incremental.as_raw());
    // A version that skips one (the view missed a version) uploads everything again.
    {
        let s = h.state_mut();
        s.cells.begin_changes();
        s.cells.set(0, 0, red);
        s.version += 2;
    }
    h.step();
    assert_eq!(h.state().upload, Some(Upload::Full));
}
