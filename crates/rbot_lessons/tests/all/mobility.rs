//! Behaviour of the `mobility` lesson through AccessKit: every preset shows the mobility counted by
//! hand (in `rbot_core`'s known values), the criterion is filled in with its numbers, switching the
//! motion space and adding a joint change `M`, a loose body is reported, idle freedoms change the
//! effective mobility, the seeded exercise accepts the right `M` only, and bad links give reasons.

use crate::common;

use common::{answer, click, from_url, harness, harness_with, shown};
use egui_kittest::kittest::Queryable as _;
use rbot_core::mobility::{JointKind, MotionSpace, analyze, random_mechanism};
use rbot_lessons::lessons::mobility::{
    ExerciseInstance, MAX_BODIES, MAX_JOINTS, Mobility, Preset, decode_mechanism, encode_mechanism,
};
use rbot_lessons::{Lesson as _, Query};
use rbot_test_support::{NARROW, WIDE};

#[test]
fn the_default_is_the_four_bar_with_the_criterion_filled_in() {
    let mut h = harness::<Mobility>();
    h.run();
    assert_eq!(shown(&h, "d"), "3 (planar)");
    assert_eq!(shown(&h, "N"), "4");
    assert_eq!(shown(&h, "J"), "4");
    assert_eq!(shown(&h, "Σf"), "4");
    assert_eq!(shown(&h, "c"), "1");
    assert_eq!(shown(&h, "M"), "1");
    assert_eq!(shown(&h, "M (loop form)"), "1");
    assert_eq!(shown(&h, "M_eff"), "1");
    h.get_by_label("M = d(N − 1 − J) + Σf = 3(4 − 1 − 4) + 4 = 1");
    h.get_by_label("M = Σf − d·c = 4 − 3·1 = 1");
    h.get_by_label("c = J − N + 1 = 4 − 4 + 1 = 1");
    h.get_by_label("Σf = 4·1 = 4  (4 R)");
    h.get_by_label_contains("one input");
    assert!(
        h.state().to_query().is_empty(),
        "the default writes nothing"
    );
}

#[test]
fn every_preset_shows_its_known_mobility() {
    // (preset, M, idle, redundant, M_eff), counted by hand in rbot_core/tests/known_mobility.rs.
    let cases = [
        (Preset::FourBar, "1", "0", "0", "1"),
        (Preset::SliderCrank, "1", "0", "0", "1"),
        (Preset::Rssr, "2", "1", "0", "1"),
        (Preset::Scara, "4", "0", "0", "4"),
        (Preset::Stewart, "6", "0", "0", "6"),
        (Preset::Delta, "9", "6", "0", "3"),
        (Preset::Homework1, "−4", "0", "7", "3"),
        (Preset::Bennett, "−2", "0", "3", "1"),
    ];
    let mut h = harness::<Mobility>();
    h.run();
    for (preset, m, idle, red, eff) in cases {
        click(&mut h, preset.label());
        assert_eq!(h.state().preset(), Some(preset));
        let name = preset.label();
        assert_eq!(shown(&h, "M"), m, "{name}");
        assert_eq!(shown(&h, "M (loop form)"), m, "{name}");
        assert_eq!(shown(&h, "idle"), idle, "{name}");
        assert_eq!(shown(&h, "redundant"), red, "{name}");
        assert_eq!(shown(&h, "M_eff"), eff, "{name}");
    }
}

#[test]
fn the_presets_caveats_are_shown() {
    let mut h = harness_with(from_url::<Mobility>("preset=rssr"), WIDE);
    h.run();
    h.get_by_label_contains("Idle (1): The coupler");
    h.get_by_label("M_eff = M − idle + redundant = 2 − 1 + 0 = 1");
    let mut h = harness_with(from_url::<Mobility>("preset=hw1"), WIDE);
    h.run();
    h.get_by_label("M = d(N − 1 − J) + Σf = 6(12 − 1 − 14) + 14 = −4");
    h.get_by_label_contains("Over-constrained, 3 redundant: Chains 1 and 3");
    h.get_by_label_contains("the real mechanism translates its platform with 3 freedoms");
    let mut h = harness_with(from_url::<Mobility>("preset=stewart"), WIDE);
    h.run();
    h.get_by_label("Σf = 6·1 + 6·2 + 6·3 = 36  (6 P, 6 U, 6 S)");
}

#[test]
fn counting_the_four_bar_in_space_undercounts_and_warns() {
    let mut h = harness::<Mobility>();
    h.run();
    click(&mut h, "Spatial (d = 6)");
    assert_eq!(shown(&h, "d"), "6 (spatial)");
    assert_eq!(shown(&h, "M"), "−2");
    h.get_by_label_contains("this is a planar mechanism");
    assert_eq!(h.state().preset(), None);
    assert_eq!(
        h.state().to_query(),
        vec![(
            "mech".to_owned(),
            "spatial,4,R0-1,R1-2,R2-3,R3-0".to_owned()
        )]
    );
    click(&mut h, "Planar (d = 3)");
    assert_eq!(shown(&h, "M"), "1");
}

#[test]
fn adding_a_joint_changes_m_by_f_minus_d() {
    let mut h = harness::<Mobility>();
    h.run();
    // A diagonal revolute between ground and the coupler: 1 + (1 − 3) = −1, and a second loop.
    h.state_mut().choose_joint(JointKind::R, 0, 2);
    h.run();
    click(&mut h, "Add joint");
    assert_eq!(shown(&h, "J"), "5");
    assert_eq!(shown(&h, "c"), "2");
    assert_eq!(shown(&h, "M"), "−1");
    h.get_by_label_contains("rigid structure with 1 constraint to spare");
    click(&mut h, "Remove j5");
    assert_eq!(shown(&h, "M"), "1");
    // A spherical pair instead, counted in space: −2 + (3 − 6) = −5.
    click(&mut h, "Spatial (d = 6)");
    h.state_mut().choose_joint(JointKind::S, 1, 3);
    h.run();
    click(&mut h, "Add joint");
    assert_eq!(shown(&h, "M"), "−5");
}

#[test]
fn a_new_body_is_reported_until_it_is_joined() {
    let mut h = harness::<Mobility>();
    h.run();
    click(&mut h, "Add body");
    h.get_by_label_contains("body 4 is not connected to the ground");
    // The new body is already picked as the joint's second end; the first is body 0.
    assert_eq!((h.state().new_a, h.state().new_b), (0, 4));
    click(&mut h, "Add joint");
    assert_eq!(shown(&h, "N"), "5");
    // A dangling link on a revolute adds its f = 1: M = 2.
    assert_eq!(shown(&h, "M"), "2");
    click(&mut h, "Remove last body");
    assert_eq!(shown(&h, "M"), "1");
    for _ in 0..3 {
        click(&mut h, "Remove last body");
    }
    assert_eq!(shown(&h, "N"), "1");
    click(&mut h, "Remove last body");
    h.get_by_label_contains("cannot be removed");
}

#[test]
fn a_joint_needs_two_different_bodies_and_sizes_are_bounded() {
    let mut l = Mobility::default();
    l.choose_joint(JointKind::R, 2, 2);
    l.add_joint();
    assert_eq!(l.mechanism().joints.len(), 4, "not added");
    for _ in 0..MAX_BODIES + 3 {
        l.add_body();
    }
    assert_eq!(l.mechanism().bodies, MAX_BODIES);
    for _ in 0..MAX_JOINTS + 3 {
        l.choose_joint(JointKind::R, 0, 1);
        l.add_joint();
    }
    assert_eq!(l.mechanism().joints.len(), MAX_JOINTS);
    let mut h = harness_with(l, WIDE);
    h.run();
    h.get_by_label_contains(&format!("at most {MAX_JOINTS} joints"));
}

#[test]
fn clicking_two_bodies_picks_the_joint_ends() {
    let mut h = harness::<Mobility>();
    h.run();
    let b3 = h.state().screen_of(3).expect("body 3 is drawn");
    let b1 = h.state().screen_of(1).expect("body 1 is drawn");
    for at in [b3, b1] {
        h.hover_at(at);
        h.run();
        h.drag_at(at);
        h.run();
        h.drop_at(at);
        h.run();
    }
    assert_eq!((h.state().new_a, h.state().new_b), (3, 1));
}

#[test]
fn declared_idle_freedoms_change_the_effective_mobility() {
    let mut l = from_url::<Mobility>("preset=delta");
    l.declare(0, 0);
    let mut h = harness_with(l, WIDE);
    h.run();
    assert_eq!(shown(&h, "M_eff"), "9");
    h.state_mut().declare(3, 0);
    h.run();
    assert_eq!(shown(&h, "M_eff"), "6");
    h.get_by_label("Idle (3): Declared in this lesson.");
    h.state_mut().declare(999, 999);
    h.run();
    // Clamped to Σf = 39 and d·c = 30.
    assert_eq!(shown(&h, "idle"), "39");
    assert_eq!(shown(&h, "redundant"), "30");
    let q = h.state().to_query();
    assert!(q.contains(&("idle".to_owned(), "39".to_owned())), "{q:?}");
}

#[test]
fn the_exercise_accepts_the_right_m_only() {
    let inst = ExerciseInstance::from_seed(1);
    let m = inst.report.as_ref().expect("valid").mobility;
    let mut h = harness::<Mobility>();
    h.run();
    answer(
        &mut h,
        "M",
        &(m + 1).to_string(),
        "Check Exercise: mobility",
    );
    h.get_by_label_contains("Not yet");
    let mut h = harness::<Mobility>();
    h.run();
    answer(&mut h, "M", &m.to_string(), "Check Exercise: mobility");
    h.get_by_label_contains("Correct");
    for seed in 0..200 {
        let inst = ExerciseInstance::from_seed(seed);
        let r = analyze(&random_mechanism(seed)).expect("valid");
        #[expect(clippy::cast_precision_loss, reason = "small whole numbers")]
        let right = r.mobility as f64;
        assert!(inst.check(right).is_correct(), "seed {seed}");
        assert!(!inst.check(right + 1.0).is_correct(), "seed {seed}");
        assert!(!inst.check(right + 0.5).is_correct(), "seed {seed}");
        // The classic slips get a hint that names them.
        let other_d = if r.d == 3 { 6 } else { 3 };
        let with_other_d =
            rbot_core::mobility::grubler(other_d, r.bodies, r.joints, r.sum_freedoms);
        #[expect(clippy::cast_precision_loss, reason = "small whole numbers")]
        let slip = with_other_d as f64;
        if with_other_d == r.mobility {
            // An open chain: d drops out of the count.
            assert_eq!(r.loops, 0, "seed {seed}");
            continue;
        }
        match inst.check(slip) {
            rbot_lessons::exercise::Feedback::Incorrect(t) => {
                assert!(t.contains(&format!("d = {other_d}")), "seed {seed}: {t}");
            }
            other => panic!("seed {seed}: {other:?}"),
        }
    }
}

#[test]
fn new_exercise_changes_the_seed() {
    let mut h = harness::<Mobility>();
    h.run();
    let before = h.state().seed();
    click(&mut h, "New exercise");
    assert_ne!(h.state().seed(), before);
    assert!(h.state().to_query().iter().any(|(k, _)| k == "seed"));
}

#[test]
fn links_describe_edited_mechanisms() {
    // The example of the notes' four-bar, with the brief's semicolons or with commas.
    for url in [
        "mech=planar%3B4%3BR0-1,R1-2,R2-3,R3-0",
        "mech=planar,4,R0-1,R1-2,R2-3,R3-0",
    ] {
        let l = from_url::<Mobility>(url);
        let r = l.report().expect("valid");
        assert_eq!((r.bodies, r.joints, r.mobility), (4, 4, 1), "{url}");
        assert_eq!(l.preset(), None);
    }
    // A loose body is a state the editor can reach, so a link may hold it.
    let l = from_url::<Mobility>("mech=spatial,3,S0-1&idle=2");
    assert!(l.report().is_err());
    assert_eq!(encode_mechanism(&l.mechanism()), "spatial,3,S0-1");
    let m = decode_mechanism("spherical,1").expect("the ground alone");
    assert_eq!(
        (m.space, m.bodies, m.joints.len()),
        (MotionSpace::Spherical, 1, 0)
    );
    assert_eq!(encode_mechanism(&m), "spherical,1");
}

#[test]
fn bad_links_give_reasons() {
    for (url, key, reason) in [
        ("preset=crane", "preset", "one of fourbar"),
        ("mech=curved,4,R0-1", "mech", "planar, spherical or spatial"),
        ("mech=planar", "mech", "number of bodies"),
        ("mech=planar,0", "mech", "number of bodies"),
        ("mech=planar,21", "mech", "number of bodies"),
        ("mech=planar,4,R0-9", "mech", "names body 9"),
        ("mech=planar,4,R1-1", "mech", "to itself"),
        ("mech=planar,4,Q0-1", "mech", "joint letter"),
        ("mech=planar,4,R0_1", "mech", "joint 1"),
        (
            "preset=rssr&mech=planar,2,R0-1",
            "mech",
            "already names a preset",
        ),
        ("idle=x", "idle", "whole number"),
        ("idle=5", "idle", "Σf = 4"),
        ("red=4", "red", "d·c = 3"),
        ("preset=scara&red=1", "red", "d·c = 0"),
        ("idle=1000", "idle", "whole number"),
        ("seed=x", "seed", "seed"),
    ] {
        let (q, _) = Query::parse(url);
        let mut l = Mobility::default();
        let issues = l.apply_query(&q);
        assert!(
            issues
                .iter()
                .any(|i| i.name == key && i.reason.contains(reason)),
            "{url}: {issues:?}"
        );
    }
    let many = vec!["R0-1"; MAX_JOINTS + 1];
    let e = decode_mechanism(&format!("planar,2,{}", many.join(","))).unwrap_err();
    assert!(e.contains(&format!("at most {MAX_JOINTS} joints")), "{e}");
    // A bad mechanism keeps the default and says so on screen nowhere else: the banner is the app's.
    let (q, _) = Query::parse("mech=planar,4,R0-9");
    let mut l = Mobility::default();
    l.apply_query(&q);
    assert_eq!(l.preset(), Some(Preset::FourBar));
}

#[test]
fn narrow_layout_shows_the_criterion() {
    let mut h = harness_with(Mobility::default(), NARROW);
    h.run();
    assert_eq!(shown(&h, "M"), "1");
}

#[test]
fn delta_snapshot() {
    let mut h = harness_with(from_url::<Mobility>("preset=delta"), WIDE);
    h.run();
    h.snapshot("lessons/mobility_delta");
}

#[test]
fn homework_narrow_snapshot() {
    let mut h = harness_with(from_url::<Mobility>("preset=hw1"), NARROW);
    h.run();
    h.snapshot("lessons/mobility_hw1_narrow");
}

#[test]
fn loose_body_snapshot() {
    let mut h = harness_with(
        from_url::<Mobility>("mech=planar,5,R0-1,R1-2,P2-0,R2-1&idle=0"),
        WIDE,
    );
    h.run();
    h.snapshot("lessons/mobility_loose_body");
}
