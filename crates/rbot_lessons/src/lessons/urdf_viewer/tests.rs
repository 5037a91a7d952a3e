//! Unit tests: the rows rebuild every bundled example's screws, the exercise's files read and their
//! answer is the formula, and the source shown is cut at a character boundary.

use nalgebra::Matrix4;
use rbot_core::robot::JointKind;
use rbot_core::se3;
use rbot_core::urdf;

use super::panel::shown_prefix;
use super::*;

#[test]
fn every_bundled_example_reads_and_its_rows_rebuild_the_screws() {
    for p in Preset::ALL {
        let robot = urdf::parse(p.urdf()).expect("bundled files read");
        let rows = joint_rows(&robot);
        assert_eq!(rows.len(), robot.dof());
        // Rebuild the home frames from the rows: the product of the relative origins.
        let mut frame = Matrix4::identity();
        for (i, row) in rows.iter().enumerate() {
            frame *= urdf::rpy_transform(&row.xyz, &row.rpy);
            let (r, q) = se3::parts(&frame);
            let w = r * row.axis;
            let s = match row.kind {
                JointKind::Revolute => rbot_core::robot::revolute_screw(&w, &q),
                JointKind::Prismatic => rbot_core::robot::prismatic_screw(&w),
            };
            assert!(
                (s - robot.space_screw(i)).amax() < 1e-9,
                "{} joint {i}",
                p.id()
            );
            assert!((q - row.point).amax() < 1e-9);
        }
        let m = frame * tool_offset(&robot);
        assert!((m - robot.home()).amax() < 1e-9, "{}", p.id());
    }
}

#[test]
fn exercise_files_read_and_the_answer_is_the_formula() {
    for seed in 0..300 {
        let inst = JointExercise::new(seed);
        let s = inst.try_answer().expect("the generated file reads");
        let w = JointExercise::rotation_of(&inst.rpy) * inst.axis;
        assert!((s - inst.screw_for(&w)).amax() < 1e-9, "seed {seed}");
        // The rpy turn the axis, and a revolute joint's origin is off its axis.
        assert!((w - inst.axis).amax() > 0.5, "seed {seed}");
        if !inst.is_prismatic() {
            assert!(w.cross(&inst.xyz).amax() > 0.3, "seed {seed}: {inst:?}");
        }
    }
}

#[test]
fn the_source_shown_is_cut_at_a_character_boundary() {
    let text = "αβγ".repeat(10);
    let shown = shown_prefix(&text, 5);
    assert_eq!(shown, "αβ");
    assert_eq!(shown_prefix("abc", 10), "abc");
}
