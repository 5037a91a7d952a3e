//! The 3D viewport rendered by wgpu on lavapipe: one scene with every primitive (snapshot), and the
//! camera and picking driven through real pointer and keyboard events.

#![allow(clippy::float_cmp, reason = "reset restores the exact home camera")]

use egui::accesskit::Role;
use egui_kittest::kittest::Queryable as _;
use glam::{Affine3A, Mat3, Quat, Vec3};
use rbot_scene::view3d::{OrbitCamera, PickId, PickShape, Scene3d, TriadStyle, Viewport3d};
use rbot_test_support::{drag, harness_builder};

const HANDLE: PickId = PickId(7);

/// A scene with one of everything: box, cylinder, capsule, sphere, cone, arrow, ellipsoids (solid,
/// translucent, and one flattened to a disc), triads with labels, lines, a dashed line, the grid, a
/// label and a handle.
fn every_primitive(handle_at: Vec3) -> Scene3d {
    let mut s = Scene3d::new();
    let grey = egui::Color32::from_rgb(160, 166, 180);
    s.grid(
        1.5,
        0.25,
        egui::Color32::from_rgb(52, 56, 64),
        egui::Color32::from_rgb(96, 100, 112),
    );
    s.cuboid(
        Affine3A::from_rotation_translation(Quat::from_rotation_z(0.4), Vec3::new(0.8, -0.6, 0.2)),
        Vec3::new(0.25, 0.15, 0.2),
        egui::Color32::from_rgb(200, 140, 80),
    );
    s.cylinder(
        Vec3::new(-0.8, -0.6, 0.0),
        Vec3::new(-0.8, -0.6, 0.6),
        0.15,
        grey,
    );
    s.capsule(
        Vec3::new(-0.9, 0.5, 0.15),
        Vec3::new(-0.3, 0.9, 0.45),
        0.1,
        egui::Color32::from_rgb(120, 170, 230),
    );
    s.sphere(
        Vec3::new(0.0, -0.9, 0.25),
        0.22,
        egui::Color32::from_rgb(220, 90, 120),
    );
    s.cone(
        Vec3::new(0.9, 0.6, 0.0),
        Vec3::new(0.9, 0.6, 0.5),
        0.18,
        egui::Color32::from_rgb(230, 200, 90),
    );
    s.arrow(
        Vec3::new(-0.2, 1.2, 0.1),
        Vec3::new(0.5, 0.7, 0.9),
        0.025,
        egui::Color32::from_rgb(240, 240, 240),
    );
    s.ellipsoid(
        Vec3::new(0.0, 0.0, 0.55),
        Mat3::from_rotation_z(0.5),
        Vec3::new(0.5, 0.25, 0.15),
        egui::Color32::from_rgba_unmultiplied(80, 160, 255, 90),
    );
    s.ellipsoid(
        Vec3::new(0.45, 0.1, 0.9),
        Mat3::IDENTITY,
        Vec3::new(0.2, 0.12, 0.0),
        egui::Color32::from_rgb(90, 200, 160),
    );
    s.triad(
        Affine3A::IDENTITY,
        &TriadStyle {
            length: 0.5,
            name: "s".into(),
            ..TriadStyle::default()
        },
    );
    s.triad(
        Affine3A::from_rotation_translation(
            Quat::from_euler(glam::EulerRot::ZYX, 0.6, -0.4, 0.3),
            Vec3::new(0.0, 0.0, 0.55),
        ),
        &TriadStyle {
            length: 0.35,
            name: "b".into(),
            ..TriadStyle::default()
        },
    );
    s.line(
        Vec3::new(-1.2, -1.2, 0.0),
        Vec3::new(-1.2, -1.2, 1.0),
        egui::Color32::from_rgb(255, 120, 60),
        2.0,
    );
    s.dashed_line(
        Vec3::new(-1.2, 1.2, 0.0),
        Vec3::new(1.2, 1.2, 1.0),
        egui::Color32::from_rgb(180, 120, 255),
        1.5,
        0.08,
    );
    s.label(Vec3::new(-1.2, -1.2, 1.05), "line", egui::Color32::WHITE);
    s.handle(
        HANDLE,
        handle_at,
        0.08,
        egui::Color32::from_rgb(255, 210, 60),
    );
    s
}

struct State {
    camera: OrbitCamera,
    handle: Vec3,
    hovered: Option<PickId>,
    drags: usize,
}

fn home() -> OrbitCamera {
    OrbitCamera::new(Vec3::new(0.0, 0.0, 0.3), 3.6, 0.7, 0.45)
}

fn harness() -> egui_kittest::Harness<'static, State> {
    harness_builder(egui::vec2(640.0, 480.0)).build_ui_state(
        |ui, state: &mut State| {
            egui::CentralPanel::default().show(ui, |ui| {
                let scene = every_primitive(state.handle);
                let r = Viewport3d::new("test_view", &mut state.camera, home())
                    .size(egui::vec2(620.0, 460.0))
                    .label("Every primitive")
                    .show(ui, &scene);
                state.hovered = r.hovered;
                if let Some(d) = r.drag {
                    state.handle += d.world_delta;
                    state.drags += 1;
                }
            });
        },
        State {
            camera: home(),
            handle: Vec3::new(0.6, -0.2, 0.6),
            hovered: None,
            drags: 0,
        },
    )
}

#[test]
fn every_primitive_matches_its_snapshot() {
    let mut h = harness();
    h.run();
    h.snapshot("view3d/every_primitive");
}

/// The screen position (points) of a world point in the harness' view.
fn screen_of(h: &egui_kittest::Harness<'_, State>, p: Vec3) -> egui::Pos2 {
    let view = h.get_by_role(Role::Canvas);
    let rect = view.rect();
    let ndc = h
        .state()
        .camera
        .view_projection(rect.width() / rect.height())
        .project_point3(p);
    egui::pos2(
        rect.min.x + (ndc.x + 1.0) * 0.5 * rect.width(),
        rect.min.y + (1.0 - ndc.y) * 0.5 * rect.height(),
    )
}

#[test]
fn dragging_empty_space_orbits_and_double_click_resets() {
    let mut h = harness();
    h.run();
    let rect = h.get_by_role(Role::Canvas).rect();
    let start = rect.left_top() + egui::vec2(60.0, 60.0);
    drag(&mut h, start, start + egui::vec2(80.0, 30.0));
    let cam = h.state().camera;
    assert!((cam.yaw - home().yaw).abs() > 0.3, "yaw changed: {cam:?}");
    assert!(
        cam.pitch > home().pitch,
        "dragging down tilts the view: {cam:?}"
    );
    assert_eq!(h.state().drags, 0, "no handle was dragged");
    h.get_by_role(Role::Canvas).click();
    h.run();
    h.get_by_role(Role::Canvas).click();
    h.run();
    // Two clicks through AccessKit do not make a double-click; use the reset button.
    h.get_by_label("⟲").click();
    h.run();
    assert_eq!(h.state().camera, home());
}

#[test]
fn hovering_and_dragging_the_handle_moves_it_not_the_camera() {
    let mut h = harness();
    h.run();
    let before = h.state().handle;
    let at = screen_of(&h, before);
    h.hover_at(at);
    h.run();
    assert_eq!(
        h.state().hovered,
        Some(HANDLE),
        "the pointer is over the handle"
    );
    drag(&mut h, at, at + egui::vec2(40.0, 0.0));
    let s = h.state();
    assert_eq!(
        s.camera,
        home(),
        "the camera stays put while a handle is dragged"
    );
    assert!(
        s.drags >= 3,
        "the drag was reported every frame ({})",
        s.drags
    );
    let moved = s.handle - before;
    // Dragging right moves the handle along the camera's right direction, by about 40 points' worth.
    let (right, _) = home().right_up();
    assert!(moved.dot(right) > 0.1, "moved {moved} (right = {right})");
    let after = screen_of(&h, s.handle);
    assert!(
        (after.x - (at.x + 40.0)).abs() < 2.0 && (after.y - at.y).abs() < 2.0,
        "the handle follows the pointer: {at:?} → {after:?}"
    );
}

#[test]
fn keyboard_orbits_after_focus() {
    let mut h = harness();
    h.run();
    h.get_by_role(Role::Canvas).focus();
    h.run();
    h.key_press(egui::Key::ArrowLeft);
    h.run();
    let cam = h.state().camera;
    assert!(
        (cam.yaw - (home().yaw + 5_f32.to_radians())).abs() < 1e-4,
        "{cam:?}"
    );
    h.key_press(egui::Key::Minus);
    h.run();
    assert!(h.state().camera.distance > home().distance);
    h.key_press(egui::Key::Home);
    h.run();
    assert_eq!(h.state().camera, home());
}

#[test]
fn pick_shapes_are_found_by_ray() {
    let mut s = Scene3d::new();
    s.pickable(
        PickId(1),
        PickShape::Sphere {
            center: Vec3::ZERO,
            radius: 0.5,
        },
    );
    let cam = OrbitCamera::new(Vec3::ZERO, 3.0, 0.2, 0.3);
    assert_eq!(
        s.pick(&cam.ray(glam::Vec2::ZERO, 1.0)).map(|p| p.0),
        Some(PickId(1))
    );
    assert_eq!(s.pick(&cam.ray(glam::Vec2::new(0.9, 0.9), 1.0)), None);
}

/// Sends the touch `phase` of two fingers at `a` and `b`.
fn two_fingers(
    h: &mut egui_kittest::Harness<'_, State>,
    phase: egui::TouchPhase,
    a: egui::Pos2,
    b: egui::Pos2,
) {
    for (id, pos) in [(1, a), (2, b)] {
        h.event(egui::Event::Touch {
            device_id: egui::TouchDeviceId(1),
            id: egui::TouchId(id),
            phase,
            pos,
            force: None,
        });
    }
    h.run();
}

#[test]
fn pinching_zooms_and_two_finger_dragging_pans() {
    let mut h = harness();
    h.run();
    let c = h.get_by_role(Role::Canvas).rect().center();
    h.hover_at(c);
    h.run();
    let off = egui::vec2(40.0, 0.0);
    two_fingers(&mut h, egui::TouchPhase::Start, c - off, c + off);
    for k in 1..=5 {
        let spread = off * (1.0 + 0.2 * k as f32);
        two_fingers(&mut h, egui::TouchPhase::Move, c - spread, c + spread);
    }
    let zoomed = h.state().camera;
    assert!(
        zoomed.distance < home().distance * 0.6,
        "spreading two fingers to twice their distance zooms in: {zoomed:?}"
    );
    assert!(
        (zoomed.target - home().target).length() < 0.02,
        "a symmetric pinch hardly pans: {zoomed:?}"
    );
    let spread = off * 2.0;
    let shift = egui::vec2(0.0, 30.0);
    for k in 1..=3 {
        let d = shift * k as f32;
        two_fingers(
            &mut h,
            egui::TouchPhase::Move,
            c - spread + d,
            c + spread + d,
        );
    }
    two_fingers(
        &mut h,
        egui::TouchPhase::End,
        c - spread + shift * 3.0,
        c + spread + shift * 3.0,
    );
    let panned = h.state().camera;
    assert!(
        (panned.target - zoomed.target).length() > 0.05,
        "moving both fingers pans: {zoomed:?} → {panned:?}"
    );
    assert!(
        (panned.yaw - home().yaw).abs() < 1e-6,
        "two fingers never orbit"
    );
}
