//! The whole app (the `eframe::App`, as the web and native builds run it) driven through AccessKit:
//! the index, URL routing, reporting of bad parameters, embed mode, and snapshots of each.

#![allow(
    clippy::float_cmp,
    reason = "the values shown are compared exactly on purpose"
)]

use std::cell::RefCell;
use std::rc::Rc;

use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use rbot_app::{AppOptions, RbotApp};
use rbot_test_support::{NARROW, WIDE, harness_builder};

fn app(query: &str, size: egui::Vec2) -> (Harness<'static, RbotApp>, Rc<RefCell<Vec<String>>>) {
    let reported = Rc::new(RefCell::new(Vec::new()));
    let sink = Rc::clone(&reported);
    let query = query.to_owned();
    let harness = harness_builder(size).build_eframe(move |cc| {
        let sink = Rc::clone(&sink);
        RbotApp::new(
            &cc.egui_ctx,
            AppOptions {
                query,
                base_url: "http://127.0.0.1:8080/index.html".to_owned(),
                on_query_change: Some(Box::new(move |q| sink.borrow_mut().push(q.to_owned()))),
                ..AppOptions::default()
            },
        )
    });
    (harness, reported)
}

/// The value a slider shows (its AccessKit numeric value).
fn slider_value(h: &Harness<'_, RbotApp>, label: &str) -> f64 {
    h.get_by_role_and_label(Role::Slider, label)
        .accesskit_node()
        .numeric_value()
        .unwrap_or_else(|| panic!("slider {label} has a value"))
}

#[test]
fn the_index_lists_every_lesson_under_its_chapter() {
    let (mut h, _) = app("", WIDE);
    h.run();
    for lesson in rbot_lessons::all_lessons() {
        // In the index panel and on the home page: `get_all_by_label` fails if there is none.
        assert_eq!(h.get_all_by_label(&lesson.chapter().heading()).count(), 2);
        assert_eq!(
            h.get_all_by_label(lesson.title()).count(),
            2,
            "{} is listed",
            lesson.id()
        );
    }
    h.snapshot("app/home");
}

#[test]
fn clicking_a_lesson_opens_it_and_reports_its_url() {
    let (mut h, reported) = app("", WIDE);
    h.run();
    // The first entry with the lesson's title is the one in the index panel.
    h.get_all_by_label("Manipulability of planar arms")
        .next()
        .expect("listed")
        .click();
    h.run();
    assert_eq!(h.state().current_lesson_id(), Some("manipulability_planar"));
    h.get_by_role_and_label(Role::Slider, "θ1");
    let last = reported
        .borrow()
        .last()
        .cloned()
        .expect("the query was reported");
    assert!(
        last.starts_with("lesson=manipulability_planar&robot=3r&"),
        "{last}"
    );

    h.get_by_role_and_label(Role::Slider, "θ2")
        .set_value_accesskit(-30.0);
    h.run();
    let last = reported.borrow().last().cloned().expect("reported again");
    assert!(last.contains("q=20,-30,40"), "{last}");
}

#[test]
fn a_url_reproduces_the_view() {
    let (mut h, _) = app("?lesson=manipulability_planar&robot=3r&q=0,90,0", WIDE);
    h.run();
    assert!(h.state().issues().is_empty(), "{:?}", h.state().issues());
    assert_eq!(
        slider_value(&h, "θ2"),
        90.0,
        "the slider shows the URL's angle"
    );
    assert_eq!(
        h.state().query(),
        "lesson=manipulability_planar&robot=3r&l=1,1,1&q=0,90,0"
    );
    h.snapshot("app/lesson");
}

#[test]
fn bad_parameters_are_reported_and_the_lesson_opens_with_defaults() {
    let long = "9".repeat(600);
    let (mut h, _) = app(
        &format!("lesson=manipulability_planar&q=0,abc,0&l={long}&color=red&robot=7r"),
        WIDE,
    );
    h.run();
    let issues = h.state().issues();
    let names: Vec<&str> = issues.iter().map(|i| i.name.as_str()).collect();
    assert_eq!(names, ["l", "robot", "q", "color"], "{issues:?}");
    h.get_by_label_contains("Some URL parameters could not be used");
    h.get_by_label_contains("`q=0,abc,0` was ignored");
    h.get_by_label_contains("`color=red` was ignored: this lesson has no such parameter");
    // Defaults: the 3R arm at its starting pose.
    assert_eq!(slider_value(&h, "θ2"), 50.0);
    h.get_by_label("Dismiss").click();
    h.run();
    assert!(h.query_by_label_contains("Some URL parameters").is_none());
}

#[test]
fn an_unknown_lesson_is_named_and_the_index_shown() {
    let (mut h, _) = app("lesson=no_such_lesson", WIDE);
    h.run();
    assert_eq!(h.state().current_lesson_id(), None);
    h.get_by_label_contains("`lesson=no_such_lesson` was ignored: there is no lesson with this id");
    h.get_by_label("rbot — robot motion planning, manipulation and control");
}

#[test]
fn embed_mode_shows_one_widget_without_the_index() {
    let (mut h, _) = app(
        "lesson=manipulability_planar&embed=1&robot=2r&q=45,90",
        NARROW,
    );
    h.run();
    assert!(h.state().is_embed());
    assert!(
        h.query_by_label("Chapter 4 · Manipulator kinematics")
            .is_none(),
        "no index"
    );
    assert_eq!(slider_value(&h, "θ1"), 45.0);
    assert!(
        h.state().query().contains("embed=1"),
        "links keep the embed mode"
    );
    h.snapshot("app/embed");

    let (mut h, _) = app("lesson=nope&embed=1", NARROW);
    h.run();
    let ids: Vec<&str> = rbot_lessons::all_lessons().iter().map(|l| l.id()).collect();
    h.get_by_label_contains(&format!(
        "There is no widget “nope”. Available widgets: {}.",
        ids.join(", ")
    ));
    assert!(ids.contains(&"euler_angles") && ids.contains(&"manipulability_planar"));
}

#[test]
fn the_backend_choice_is_kept_in_links_and_checked() {
    let (mut h, _) = app("lesson=manipulability_planar&backend=webgpu", WIDE);
    h.run();
    assert!(h.state().issues().is_empty(), "{:?}", h.state().issues());
    assert!(
        h.state().query().contains("backend=webgpu"),
        "a reload keeps WebGPU"
    );

    let (mut h, _) = app("lesson=manipulability_planar&backend=metal", WIDE);
    h.run();
    let names: Vec<&str> = h.state().issues().iter().map(|i| i.name.as_str()).collect();
    assert_eq!(names, ["backend"]);
    h.get_by_label_contains("`backend=metal` was ignored: must be webgl or webgpu");
    assert!(!h.state().query().contains("backend"));
}

#[test]
fn on_a_narrow_screen_the_index_opens_on_demand() {
    let (mut h, _) = app("lesson=manipulability_planar", NARROW);
    h.run();
    // Only the header names the lesson: the index is closed so the lesson gets the width.
    assert_eq!(
        h.get_all_by_label("Manipulability of planar arms").count(),
        1
    );
    h.get_by_label("☰").click();
    h.run();
    assert_eq!(
        h.get_all_by_label("Manipulability of planar arms").count(),
        2,
        "the index is open"
    );
    h.get_by_label("☰").click();
    h.run();
    assert_eq!(
        h.get_all_by_label("Manipulability of planar arms").count(),
        1
    );
}

/// The rectangles of the text labels the app shows now (AccessKit `Label` nodes with a value), with
/// their text.
fn label_rects(h: &Harness<'_, RbotApp>) -> Vec<(String, egui::Rect)> {
    use egui_kittest::kittest::By;
    h.query_all(
        By::new().predicate(|n| {
            n.role() == Role::Label && n.value().is_some_and(|v| !v.trim().is_empty())
        }),
    )
    .map(|n| (n.accesskit_node().value().unwrap_or_default(), n.rect()))
    .collect()
}

/// In the full app at a common laptop size (1200 × 800, the lesson index open) and as a narrow
/// embedded widget, no two pieces of text of any lesson overlap: side-by-side columns must fall back
/// to one column when they do not fit, rather than write over each other or run off the window.
#[test]
fn no_lesson_writes_text_over_text_at_laptop_width() {
    for (size, extra) in [(egui::vec2(1200.0, 800.0), ""), (NARROW, "&embed=1")] {
        for lesson in rbot_lessons::all_lessons() {
            check_no_overlap(&format!("lesson={}{extra}", lesson.id()), size);
        }
    }
}

fn check_no_overlap(query: &str, size: egui::Vec2) {
    {
        let lesson = query;
        let (mut h, _) = app(query, size);
        h.run();
        let labels = label_rects(&h);
        assert!(labels.len() > 10, "{lesson}: the lesson shows text");
        let window = egui::Rect::from_min_size(egui::Pos2::ZERO, size);
        for (i, (a_text, a)) in labels.iter().enumerate() {
            // Visible text stays inside the window horizontally (vertical overflow scrolls).
            if a.min.y < window.max.y && a.max.y > 0.0 {
                assert!(
                    a.max.x <= window.max.x + 1.0,
                    "{lesson}: “{a_text}” runs off the right edge ({a:?})"
                );
            }
            for (b_text, b) in &labels[i + 1..] {
                let overlap = a.intersect(*b);
                assert!(
                    !(overlap.width() > 2.0 && overlap.height() > 2.0),
                    "{lesson}: “{a_text}” {a:?} overlaps “{b_text}” {b:?}"
                );
            }
        }
    }
}
