//! Every registered lesson, rendered by wgpu on lavapipe, compared with its committed snapshot:
//! `tests/snapshots/lessons/<id>.png` (wide layout) and `<id>_narrow.png` (the embedded-widget layout).
//! A lesson added to the registry is covered here the moment it is registered (and fails until its
//! snapshot is reviewed and committed).

#![allow(
    clippy::float_cmp,
    reason = "the values shown are compared exactly on purpose"
)]

use egui_kittest::SnapshotResults;
use rbot_test_support::{NARROW, WIDE, harness_builder};

#[test]
fn every_lesson_matches_its_snapshots() {
    let lessons = rbot_lessons::all_lessons().len();
    assert!(lessons > 0, "the registry lists lessons");
    let mut results = SnapshotResults::new();
    let mut count = 0;
    for (size, suffix) in [(WIDE, ""), (NARROW, "_narrow")] {
        for mut lesson in rbot_lessons::all_lessons() {
            let id = lesson.id();
            let mut harness = harness_builder(size).build_ui(|ui| {
                egui::CentralPanel::default().show(ui, |ui| lesson.ui(ui));
            });
            harness.run();
            results.add(harness.try_snapshot(format!("lessons/{id}{suffix}")));
            count += 1;
        }
    }
    assert_eq!(
        count,
        2 * lessons,
        "two layouts of every lesson were compared"
    );
    results.unwrap();
}
