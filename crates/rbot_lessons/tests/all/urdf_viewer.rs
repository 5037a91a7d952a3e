//! Behaviour of the `urdf_viewer` lesson, driven through AccessKit: picking a bundled example, files
//! arriving in the window's inbox (dropped, or picked in the browser's dialog), broken, huge and
//! binary files refused with the robot kept, joint sliders moving the tool, selecting a joint, the
//! file's source, the screw-axis exercise, and bad URLs.

use crate::common;

use common::{answer, click, from_url, harness, harness_with, scroll_to, shown};
use egui::accesskit::Role;
use egui_kittest::kittest::Queryable as _;
use rbot_core::robot::presets::Preset;
use rbot_core::{kinematics, se3, urdf};
use rbot_lessons::files::{self, FileInbox, MAX_FILE_BYTES};
use rbot_lessons::format::compact;
use rbot_lessons::lessons::urdf_viewer::{JointExercise, UrdfViewer, joint_rows};
use rbot_lessons::space::vector_text;
use rbot_lessons::widgets::Notice;
use rbot_lessons::{Lesson as _, Query};
use rbot_test_support::{NARROW, WIDE};

/// A two-joint leg: a revolute hip, a continuous knee whose frame is rolled a quarter turn (so its
/// `<axis>` z becomes −y in the base frame), a mesh, and a fixed tool link.
const LEG: &str = r#"<?xml version="1.0"?>
<robot name="leg">
  <link name="base"><visual><geometry><box size="0.2 0.2 0.1"/></geometry></visual></link>
  <joint name="hip" type="revolute">
    <parent link="base"/> <child link="thigh"/>
    <origin xyz="0 0 0.1"/> <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <link name="thigh">
    <visual><origin xyz="0.25 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.03" length="0.5"/></geometry></visual>
  </link>
  <joint name="knee" type="continuous">
    <parent link="thigh"/> <child link="shin"/>
    <origin xyz="0.5 0 0" rpy="1.5707963267948966 0 0"/> <axis xyz="0 0 1"/>
  </joint>
  <link name="shin"><visual><geometry><mesh filename="shin.stl"/></geometry></visual></link>
  <joint name="ankle" type="fixed">
    <parent link="shin"/> <child link="tool0"/> <origin xyz="0.4 0 0"/>
  </joint>
  <link name="tool0"/>
</robot>
"#;

fn tool_position(lesson: &UrdfViewer) -> String {
    let t = kinematics::fk_space(lesson.robot(), lesson.theta()).expect("valid configuration");
    vector_text(se3::parts(&t).1.as_slice())
}

fn notice(lesson: &UrdfViewer) -> (Notice, String) {
    lesson.status().cloned().expect("a status is shown")
}

#[test]
fn the_default_shows_the_ur5_file_joint_by_joint() {
    let mut h = harness::<UrdfViewer>();
    h.run();
    assert_eq!(h.state().preset(), Some(Preset::Ur5));
    assert_eq!(shown(&h, "movable joints"), "6 (RRRRRR)");
    assert_eq!(shown(&h, "file"), "assets/robots/ur5.urdf");
    for (i, name) in [
        "shoulder_pan",
        "shoulder_lift",
        "elbow",
        "wrist_1",
        "wrist_2",
        "wrist_3",
    ]
    .iter()
    .enumerate()
    {
        let label = format!("joint {}: {name}", i + 1);
        scroll_to(&mut h, &label);
        assert!(h.query_by_label(&label).is_some(), "{label}");
    }
    // The rows rebuild the book's screw axes (MR Example 4.5) from the file.
    let rows = joint_rows(h.state().robot());
    assert_eq!(rows[1].axis.as_slice(), &[0.0, 1.0, 0.0]);
    assert!((h.state().robot().space_screws() - Preset::Ur5.robot().space_screws()).amax() < 1e-12);
}

#[test]
fn picking_a_bundled_example_shows_its_joints() {
    let mut h = harness::<UrdfViewer>();
    h.run();
    h.get_by_role_and_label(Role::ComboBox, "robot").click();
    h.run();
    h.get_by_label("SCARA").click();
    h.run();
    assert_eq!(h.state().preset(), Some(Preset::Scara));
    assert_eq!(shown(&h, "robot name"), "SCARA");
    assert_eq!(shown(&h, "movable joints"), "4 (RRPR)");
    scroll_to(&mut h, "joint 3: quill");
    assert!(
        h.query_by_label_contains("prismatic, d3, 0 m to 0.2 m")
            .is_some(),
        "the quill's type and limits are listed"
    );
    assert_eq!(h.state().source_text(), Preset::Scara.urdf());
    assert_eq!(
        h.state().to_query(),
        [("robot".to_owned(), "scara".to_owned())]
    );
}

#[test]
fn a_dropped_file_is_loaded_and_listed_as_the_file_describes_it() {
    let mut h = harness::<UrdfViewer>();
    h.run();
    FileInbox::global(&h.ctx).push(("leg.urdf".to_owned(), Ok(LEG.as_bytes().to_vec())));
    h.run();
    assert_eq!(h.state().robot().name(), "leg");
    assert_eq!(h.state().preset(), None);
    let (kind, text) = notice(h.state());
    assert_eq!(kind, Notice::Info, "{text}");
    assert!(
        h.query_by_label_contains("Loaded leg from leg.urdf")
            .is_some()
    );
    assert_eq!(shown(&h, "movable joints"), "2 (RR)");
    assert_eq!(shown(&h, "file"), "leg.urdf");
    scroll_to(&mut h, "joint 2: knee");
    assert!(
        h.query_by_label_contains("continuous, θ2, no limits")
            .is_some()
    );
    assert!(
        h.query_by_label_contains("revolute, θ1, -57.3° to 57.3°")
            .is_some()
    );
    // The knee's axis: z in its frame, rolled a quarter turn: −y in {s}, through (0.5, 0, 0.1).
    let s = h.state().robot().space_screw(1);
    let want = [0.0, -1.0, 0.0, 0.1, 0.0, -0.5];
    assert!(
        s.iter().zip(want).all(|(a, b)| (a - b).abs() < 1e-12),
        "{s}"
    );
    // The fixed ankle is folded: M is 0.4 m beyond the knee.
    assert!((h.state().robot().home()[(0, 3)] - 0.9).abs() < 1e-12);
    assert_eq!(h.state().source_text(), LEG);
    assert_eq!(
        h.state().to_query(),
        [("robot".to_owned(), "urdf".to_owned())],
        "a loaded file is marked in the link, and nothing that depends on it"
    );
}

#[test]
fn a_broken_file_names_the_element_and_keeps_the_robot() {
    let mut h = harness_with(UrdfViewer::default(), NARROW);
    h.run();
    FileInbox::global(&h.ctx).push(("leg.urdf".to_owned(), Ok(LEG.as_bytes().to_vec())));
    h.run();
    let loaded = h.state().robot().clone();
    let broken = LEG.replace("type=\"continuous\"", "type=\"floating\"");
    FileInbox::global(&h.ctx).push(("broken.urdf".to_owned(), Ok(broken.into_bytes())));
    h.run();
    let (kind, text) = notice(h.state());
    assert_eq!(kind, Notice::Error);
    assert!(text.contains("joint \"knee\""), "{text}");
    assert!(text.contains("\"floating\""), "{text}");
    assert!(text.contains("is kept"), "{text}");
    assert_eq!(h.state().robot(), &loaded, "the previous robot stays");
    assert_eq!(h.state().source_text(), LEG, "and so does its source");
    assert!(
        h.query_by_label_contains("broken.urdf was not loaded")
            .is_some()
    );
    assert_eq!(shown(&h, "robot name"), "leg");
}

#[test]
fn every_kind_of_bad_file_is_refused_with_the_element_named() {
    let cases = [
        (
            "<robot name=\"x\"><link name=\"a\">".to_owned(),
            "not a valid XML document",
        ),
        (
            LEG.replace("<axis xyz=\"0 0 1\"/>\n    <limit", "<axis xyz=\"0 0 0\"/>\n    <limit"),
            "joint \"hip\": axis (0 0 0) has no direction",
        ),
        (
            LEG.replace("<child link=\"thigh\"/>", "<child link=\"femur\"/>"),
            "joint \"hip\": its child link \"femur\"",
        ),
        (
            r#"<robot name="loop"><link name="a"/><link name="b"/>
               <joint name="j1" type="revolute"><parent link="a"/><child link="b"/></joint>
               <joint name="j2" type="revolute"><parent link="b"/><child link="a"/></joint></robot>"#
                .to_owned(),
            "cycle",
        ),
        (
            r#"<robot name="tree"><link name="a"/><link name="b"/><link name="c"/>
               <joint name="left" type="revolute"><parent link="a"/><child link="b"/></joint>
               <joint name="right" type="revolute"><parent link="a"/><child link="c"/></joint></robot>"#
                .to_owned(),
            "link \"a\" branches",
        ),
        (
            LEG.replace("lower=\"-1\" upper=\"1\"", "lower=\"1\" upper=\"-1\""),
            "joint \"hip\": lower limit 1 is above upper limit -1",
        ),
        ("<model name=\"x\"/>".to_owned(), "the top element is <model>"),
    ];
    for (text, expected) in cases {
        let mut lesson = UrdfViewer::default();
        let before = lesson.robot().clone();
        lesson.load_urdf_text(&text, "the pasted text");
        let (kind, message) = notice(&lesson);
        assert_eq!(kind, Notice::Error, "{message}");
        assert!(message.contains(expected), "{expected}: {message}");
        assert_eq!(lesson.robot(), &before, "{expected}");
        assert_eq!(lesson.preset(), Some(Preset::Ur5));
    }
}

#[test]
fn huge_and_binary_files_are_refused() {
    let mut h = harness::<UrdfViewer>();
    h.run();
    // Over the parser's 5 MB (5 000 000 bytes), though under the inbox's 5 MiB.
    let huge = vec![b' '; urdf::MAX_URDF_BYTES + 1];
    FileInbox::global(&h.ctx).push(("huge.urdf".to_owned(), Ok(huge)));
    h.run();
    let (kind, text) = notice(h.state());
    assert_eq!(kind, Notice::Error);
    assert!(text.contains("5000001 bytes"), "{text}");
    assert_eq!(h.state().preset(), Some(Preset::Ur5), "{text}");
    // Over the inbox's bound: the host's read reports it.
    let read = files::bounded(Ok(vec![b' '; MAX_FILE_BYTES + 1]));
    FileInbox::global(&h.ctx).push(("bigger.urdf".to_owned(), read));
    h.run();
    let (_, text) = notice(h.state());
    assert!(
        text.contains("bigger.urdf was not loaded: it could not be read"),
        "{text}"
    );
    // Not UTF-8.
    let binary = vec![b'<', 0xff, 0xfe, 0x00, b'>'];
    FileInbox::global(&h.ctx).push(("robot.stl".to_owned(), Ok(binary)));
    h.run();
    let (_, text) = notice(h.state());
    assert!(text.contains("robot.stl was not loaded"), "{text}");
    assert!(text.contains("not UTF-8"), "{text}");
    assert!(h.query_by_label_contains("not UTF-8").is_some());
    assert_eq!(h.state().preset(), Some(Preset::Ur5));
}

#[test]
fn pasted_text_loads_and_a_bad_paste_stays_in_the_box() {
    let mut h = harness_with(UrdfViewer::default(), WIDE);
    h.run();
    click(&mut h, "Paste or drop a URDF file");
    let field = h.get_by_role(Role::MultilineTextInput);
    field.focus();
    field.type_text("<robot name=\"half\">");
    h.run();
    click(&mut h, "Load the pasted URDF");
    let (kind, text) = notice(h.state());
    assert_eq!(kind, Notice::Error);
    assert!(text.starts_with("the pasted text was not loaded"), "{text}");
    assert_eq!(
        h.get_by_role(Role::MultilineTextInput).value().as_deref(),
        Some("<robot name=\"half\">"),
        "the text stays to be fixed"
    );
}

#[test]
fn a_joint_slider_moves_the_tool() {
    let mut h = harness::<UrdfViewer>();
    h.run();
    let before = shown(&h, "tool position p");
    assert_eq!(before, tool_position(h.state()));
    h.get_by_role_and_label(Role::Slider, "θ2 (shoulder_lift)")
        .set_value_accesskit(-45.0);
    h.run();
    assert!((h.state().theta()[1] + std::f64::consts::FRAC_PI_4).abs() < 1e-12);
    let after = shown(&h, "tool position p");
    assert_ne!(before, after, "lifting the shoulder moves the tool");
    assert_eq!(after, tool_position(h.state()));
    assert!(
        h.state()
            .to_query()
            .contains(&("q".to_owned(), "0,-45,0,0,0,0".to_owned()))
    );
}

#[test]
fn clicking_a_joint_selects_it_and_shows_its_screw() {
    let mut h = harness::<UrdfViewer>();
    h.run();
    click(&mut h, "joint 4: wrist_1");
    assert_eq!(h.state().selected(), Some(3));
    let s = h.state().robot().space_screw(3);
    scroll_to(&mut h, "selected S");
    assert_eq!(shown(&h, "selected S"), compact(s.as_slice()));
    assert_eq!(h.state().to_query(), [("sel".to_owned(), "4".to_owned())]);
    click(&mut h, "joint 4: wrist_1");
    assert_eq!(h.state().selected(), None, "a second click deselects");
}

#[test]
fn hovering_a_joint_in_the_chain_or_the_view_highlights_it() {
    let mut h = harness::<UrdfViewer>();
    h.run();
    scroll_to(&mut h, "joint 3: elbow");
    h.get_by_label("joint 3: elbow").hover();
    h.run();
    assert_eq!(h.state().highlighted(), Some(2));
    h.get_by_role_and_label(Role::Slider, "θ5 (wrist_2)")
        .hover();
    h.run();
    assert_eq!(h.state().highlighted(), Some(4));
    // In the view: the pointer over the elbow joint, then a click selects it.
    let rect = h.get_by_role(Role::Canvas).rect();
    let camera = h.state().camera();
    let state = kinematics::chain_state(h.state().robot(), h.state().theta()).expect("valid");
    let p = rbot_lessons::space::v3(&state.joint_points[2]);
    let clip = camera.view_projection(rect.width() / rect.height()) * p.extend(1.0);
    let (x, y) = (clip.x / clip.w, clip.y / clip.w);
    let at = egui::pos2(
        rect.min.x + (x + 1.0) * 0.5 * rect.width(),
        rect.min.y + (1.0 - y) * 0.5 * rect.height(),
    );
    h.hover_at(at);
    h.run();
    assert_eq!(
        h.state().highlighted(),
        Some(2),
        "hovered in the view at {at:?}"
    );
    h.event(egui::Event::PointerButton {
        pos: at,
        button: egui::PointerButton::Primary,
        pressed: true,
        modifiers: egui::Modifiers::NONE,
    });
    h.event(egui::Event::PointerButton {
        pos: at,
        button: egui::PointerButton::Primary,
        pressed: false,
        modifiers: egui::Modifiers::NONE,
    });
    h.run();
    assert_eq!(h.state().selected(), Some(2));
}

#[test]
fn the_source_is_shown_read_only() {
    let mut h = harness::<UrdfViewer>();
    h.run();
    let header = format!(
        "View source ({} lines, {} bytes)",
        Preset::Ur5.urdf().lines().count(),
        Preset::Ur5.urdf().len()
    );
    click(&mut h, &header);
    let source = h
        .get_all_by_role(Role::MultilineTextInput)
        .find_map(|n| n.value().filter(|v| v.contains("<robot name=\"UR5\">")))
        .expect("the file's text is shown");
    assert_eq!(source, Preset::Ur5.urdf());
}

#[test]
fn a_long_source_is_shown_in_part() {
    use rbot_lessons::lessons::urdf_viewer::MAX_SOURCE_SHOWN;
    let comment = format!("<!-- {} -->\n", "ω".repeat(MAX_SOURCE_SHOWN));
    let long = LEG.replace(
        "<robot name=\"leg\">",
        &format!("<robot name=\"leg\">\n{comment}"),
    );
    let mut lesson = UrdfViewer::default();
    lesson.load_urdf_text(&long, "long.urdf");
    assert_eq!(lesson.robot().name(), "leg");
    let mut h = harness_with(lesson, WIDE);
    h.run();
    let header = format!(
        "View source ({} lines, {} bytes)",
        long.lines().count(),
        long.len()
    );
    click(&mut h, &header);
    let note = format!(
        "Only the first {MAX_SOURCE_SHOWN} of {} bytes are shown.",
        long.len()
    );
    scroll_to(&mut h, &note);
    let shown_text = h
        .get_all_by_role(Role::MultilineTextInput)
        .find_map(|n| n.value().filter(|v| v.starts_with("<?xml")))
        .expect("the start of the file is shown");
    assert!(shown_text.len() <= MAX_SOURCE_SHOWN && shown_text.len() > MAX_SOURCE_SHOWN - 4);
    assert!(long.starts_with(&shown_text));
}

#[test]
fn the_exercise_accepts_the_screw_axis_and_explains_a_wrong_one() {
    let seed = 3;
    let inst = JointExercise::new(seed);
    let url = format!("seed={seed}");
    let right: Vec<String> = inst.answer().iter().map(|x| format!("{x:.4}")).collect();
    // The answer without the rpy rotation: the axis as written.
    let w = inst.axis;
    let unturned = if inst.is_prismatic() {
        [0.0, 0.0, 0.0, w.x, w.y, w.z]
    } else {
        let v = -w.cross(&inst.xyz);
        [w.x, w.y, w.z, v.x, v.y, v.z]
    };
    let wrong: Vec<String> = unturned.iter().map(|x| format!("{x}")).collect();
    let mut h = harness_with(from_url::<UrdfViewer>(&url), WIDE);
    h.run();
    answer(&mut h, "S", &wrong.join(", "), "Check 1");
    assert!(h.query_by_label_contains("Not yet").is_some());
    assert!(
        h.query_by_label_contains("which the origin's rpy turns")
            .is_some(),
        "the hint names the forgotten rotation"
    );
    let mut fresh = harness_with(from_url::<UrdfViewer>(&url), WIDE);
    fresh.run();
    answer(&mut fresh, "S", &right.join(", "), "Check 1");
    assert!(fresh.query_by_label_contains("Correct").is_some());
    click(&mut fresh, "See this joint in the viewer");
    assert_eq!(fresh.state().robot().name(), "exercise");
    assert!((fresh.state().robot().space_screw(0) - inst.answer()).amax() < 1e-12);
}

#[test]
fn every_exercise_accepts_its_answer_and_hints_at_the_usual_slips() {
    for seed in 0..300 {
        let inst = JointExercise::new(seed);
        let s = inst.answer();
        let text = |v: &[f64]| {
            v.iter()
                .map(|x| format!("{x}"))
                .collect::<Vec<_>>()
                .join(",")
        };
        assert!(inst.check(&text(s.as_slice())).is_correct(), "seed {seed}");
        let swapped = [s[3], s[4], s[5], s[0], s[1], s[2]];
        assert!(!inst.check(&text(&swapped)).is_correct(), "seed {seed}");
        if !inst.is_prismatic() {
            // v = ω × q: the sign slip.
            let slip = [s[0], s[1], s[2], -s[3], -s[4], -s[5]];
            let feedback = inst.check(&text(&slip));
            assert!(
                matches!(&feedback, rbot_lessons::exercise::Feedback::Incorrect(h) if h.contains("wrong sign")),
                "seed {seed}: {feedback:?}"
            );
        }
        assert!(matches!(
            inst.check("1, 2, 3"),
            rbot_lessons::exercise::Feedback::Invalid(_)
        ));
    }
}

#[test]
fn bad_urls_are_reported_and_ignored() {
    let mut lesson = UrdfViewer::default();
    let (q, _) = Query::parse("robot=r2d2&q=1,2&sel=9&seed=-1&cam=x");
    let issues = lesson.apply_query(&q);
    let keys: Vec<&str> = issues.iter().map(|i| i.name.as_str()).collect();
    assert_eq!(keys, ["robot", "q", "sel", "seed", "cam"], "{issues:?}");
    assert_eq!(
        lesson.preset(),
        Some(Preset::Ur5),
        "the default robot stays"
    );
    assert_eq!(lesson.selected(), None);

    let (q, _) = Query::parse("robot=scara&sel=5&q=0,0,0.5,0");
    let issues = lesson.apply_query(&q);
    let keys: Vec<&str> = issues.iter().map(|i| i.name.as_str()).collect();
    assert_eq!(keys, ["q", "sel"], "{issues:?}");
    assert!(issues[0].reason.contains("outside its range"), "{issues:?}");
    assert!(issues[1].reason.contains("1 to 4"), "{issues:?}");
    assert_eq!(lesson.preset(), Some(Preset::Scara));

    for bad in ["0", "-1", "1.5", "two", ""] {
        let (q, _) = Query::parse(&format!("sel={bad}"));
        let issues = lesson.apply_query(&q);
        assert_eq!(issues.len(), 1, "sel={bad}: {issues:?}");
    }

    let (q, _) = Query::parse("robot=urdf&sel=2");
    let issues = lesson.apply_query(&q);
    assert_eq!(issues.len(), 1, "{issues:?}");
    assert!(
        issues[0].reason.contains("load the file again"),
        "{issues:?}"
    );
    assert_eq!(
        lesson.selected(),
        Some(1),
        "the rest applies to the default robot"
    );
}

/// A file loaded, a joint selected (its axis highlighted) and then a broken file refused: the chain,
/// the notice and the view, reviewed as `lessons/urdf_viewer_loaded.png`.
#[test]
fn loaded_file_snapshot() {
    let mut lesson = UrdfViewer::default();
    lesson.load_urdf_text(LEG, "leg.urdf");
    let mut h = harness_with(lesson, WIDE);
    h.run();
    click(&mut h, "joint 2: knee");
    let twisted = LEG.replace("<parent link=\"thigh\"/>", "<parent link=\"shin\"/>");
    FileInbox::global(&h.ctx).push(("leg_v2.urdf".to_owned(), Ok(twisted.into_bytes())));
    h.run();
    h.get_by_label_contains("leg_v2.urdf was not loaded")
        .scroll_to_me();
    h.hover_at(egui::pos2(1098.0, 758.0));
    h.run();
    h.snapshot("lessons/urdf_viewer_loaded");
}

/// The lower part of the narrow layout: the screw tables, the source and the exercise.
#[test]
fn tables_and_exercise_narrow_snapshot() {
    let mut h = harness_with(from_url::<UrdfViewer>("robot=panda&sel=4&seed=5"), NARROW);
    h.run();
    scroll_to(&mut h, "Check 1");
    h.snapshot("lessons/urdf_viewer_exercise_narrow");
}
