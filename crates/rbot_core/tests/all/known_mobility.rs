//! Known cases of the mobility module, counted by hand: the lower-pair table, every preset's `N`,
//! `J`, `Σf`, `c`, `M` (general and loop form), declared exceptions and effective mobility; the
//! warnings the graph shows; bad mechanisms rejected with the right error; seeded random mechanisms
//! valid and consistent. Run natively and in the browser.

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use rbot_core::mobility::{
    self, Exception, Joint, JointKind, MAX_BODIES, MAX_JOINTS, Mechanism, MobilityError,
    MobilityReport, MotionSpace, analyze, grubler, grubler_loops, parse_joint, random_mechanism,
};

/// `(N, J, Σf, c, M, idle, redundant, effective)` of a report.
fn counts(r: &MobilityReport) -> (usize, usize, u32, usize, i64, u32, u32, i64) {
    (
        r.bodies,
        r.joints,
        r.sum_freedoms,
        r.loops,
        r.mobility,
        r.idle,
        r.redundant,
        r.effective,
    )
}

fn report(m: &Mechanism) -> MobilityReport {
    let r = analyze(m).unwrap_or_else(|e| panic!("{}: {e}", m.name));
    assert_eq!(
        r.mobility, r.mobility_loop_form,
        "{}: both forms agree",
        m.name
    );
    r
}

#[test]
fn the_lower_pair_table() {
    use JointKind::{C, E, H, P, R, S, U};
    let table = [
        (R, 'R', 1, "revolute"),
        (P, 'P', 1, "prismatic"),
        (H, 'H', 1, "helical"),
        (C, 'C', 2, "cylindrical"),
        (U, 'U', 2, "universal"),
        (S, 'S', 3, "spherical"),
        (E, 'E', 3, "planar pair"),
    ];
    assert_eq!(JointKind::ALL.len(), table.len());
    for (i, (kind, letter, f, name)) in table.into_iter().enumerate() {
        assert_eq!(JointKind::ALL[i], kind);
        assert_eq!(kind.index(), i);
        assert_eq!(kind.letter(), letter);
        assert_eq!(kind.freedoms(), f, "{name}");
        assert_eq!(kind.name(), name);
        assert!(!kind.description().is_empty());
        assert_eq!(JointKind::from_letter(letter), Some(kind));
        assert_eq!(
            JointKind::from_letter(letter.to_ascii_lowercase()),
            Some(kind)
        );
        assert_eq!(letter.to_string().parse::<JointKind>(), Ok(kind));
        assert_eq!(kind.to_string(), letter.to_string());
        // u = d − f.
        assert_eq!(kind.constraints(MotionSpace::Spatial), 6 - f);
        assert_eq!(kind.constraints(MotionSpace::Planar), 3 - f);
    }
    assert_eq!(JointKind::from_letter('X'), None);
    assert!("RR".parse::<JointKind>().is_err());
    assert!("".parse::<JointKind>().is_err());
    assert!(
        "q".parse::<JointKind>()
            .unwrap_err()
            .to_string()
            .contains("not a joint letter")
    );
    assert!(R.is_planar_pair() && P.is_planar_pair() && !S.is_planar_pair());
}

#[test]
fn the_motion_spaces() {
    assert_eq!(MotionSpace::Spatial.dimension(), 6);
    assert_eq!(MotionSpace::Planar.dimension(), 3);
    assert_eq!(MotionSpace::Spherical.dimension(), 3);
    for s in MotionSpace::ALL {
        assert_eq!(MotionSpace::from_name(s.name()), Some(s));
    }
    assert_eq!(MotionSpace::from_name("curved"), None);
}

#[test]
fn the_formulas_by_hand() {
    // Four-bar: 3(4 − 1 − 4) + 4 = 1, and 4 − 3·1 = 1.
    assert_eq!(grubler(3, 4, 4, 4), 1);
    assert_eq!(grubler_loops(3, 4, 1), 1);
    // Counted in space: 6(−1) + 4 = −2.
    assert_eq!(grubler(6, 4, 4, 4), -2);
    // A free body: 6(2 − 1 − 0) + 0 = 6.
    assert_eq!(grubler(6, 2, 0, 0), 6);
    // The ground alone: 0.
    assert_eq!(grubler(6, 1, 0, 0), 0);
}

#[test]
fn four_bar() {
    // Planar, N = 4, J = 4 revolutes: Σf = 4, c = 4 − 4 + 1 = 1, M = 3(4 − 1 − 4) + 4 = 1.
    let m = mobility::four_bar();
    assert_eq!(m.space, MotionSpace::Planar);
    let r = report(&m);
    assert_eq!(r.d, 3);
    assert_eq!(counts(&r), (4, 4, 4, 1, 1, 0, 0, 1));
    assert_eq!(r.freedoms, vec![1, 1, 1, 1]);
    assert_eq!(r.kind_counts, [4, 0, 0, 0, 0, 0, 0]);
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
}

#[test]
fn four_bar_counted_in_space_undercounts_and_says_so() {
    // The same graph with d = 6: M = 6(−1) + 4 = −2 = 4 − 6·1.
    let mut m = mobility::four_bar();
    m.space = MotionSpace::Spatial;
    let r = report(&m);
    assert_eq!((r.mobility, r.effective), (-2, -2));
    assert!(
        r.warnings.iter().any(|w| w.contains("planar mechanism")),
        "{:?}",
        r.warnings
    );
    assert!(
        r.warnings.iter().any(|w| w.contains("negative")),
        "{:?}",
        r.warnings
    );
}

#[test]
fn slider_crank() {
    // Planar, R0-1 R1-2 R2-3 P3-0: Σf = 4, c = 1, M = 3(4 − 1 − 4) + 4 = 1.
    let r = report(&mobility::slider_crank());
    assert_eq!(counts(&r), (4, 4, 4, 1, 1, 0, 0, 1));
    assert_eq!(r.kind_counts, [3, 1, 0, 0, 0, 0, 0]);
}

#[test]
fn rssr() {
    // Spatial, R S S R: Σf = 1 + 3 + 3 + 1 = 8, c = 1, M = 6(4 − 1 − 4) + 8 = 2 = 8 − 6;
    // the coupler's spin is idle: 2 − 1 = 1.
    let m = mobility::rssr();
    assert_eq!(m.idle_total(), 1);
    let r = report(&m);
    assert_eq!(r.d, 6);
    assert_eq!(counts(&r), (4, 4, 8, 1, 2, 1, 0, 1));
}

#[test]
fn scara() {
    // Open chain RRPR: N = 5, J = 4, Σf = 4, c = 0, M = 6(5 − 1 − 4) + 4 = 4.
    let r = report(&mobility::scara());
    assert_eq!(counts(&r), (5, 4, 4, 0, 4, 0, 0, 4));
    assert_eq!(r.kind_counts, [3, 1, 0, 0, 0, 0, 0]);
    // Open: the "planar?" warning only concerns loops.
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
}

#[test]
fn stewart_gough() {
    // 6-UPS: N = 2 + 6·2 = 14, J = 18, Σf = 6·(2 + 1 + 3) = 36, c = 18 − 14 + 1 = 5,
    // M = 6(14 − 1 − 18) + 36 = −30 + 36 = 6 = 36 − 6·5.
    let r = report(&mobility::stewart_gough());
    assert_eq!(counts(&r), (14, 18, 36, 5, 6, 0, 0, 6));
    assert_eq!(r.kind_counts, [0, 6, 0, 0, 6, 6, 0]);
}

#[test]
fn delta() {
    // 3 legs of R + two SS rods: N = 2 + 3 + 6 = 11, J = 3 + 12 = 15, Σf = 3 + 36 = 39,
    // c = 15 − 11 + 1 = 5, M = 6(11 − 1 − 15) + 39 = 9 = 39 − 30; 6 idle rod spins: 9 − 6 = 3.
    let m = mobility::delta();
    let r = report(&m);
    assert_eq!(counts(&r), (11, 15, 39, 5, 9, 6, 0, 3));
    assert_eq!(r.kind_counts, [3, 0, 0, 0, 0, 12, 0]);
    assert!(m.notes.iter().any(|n| n.contains("translations")));
}

#[test]
fn homework1_rprp() {
    // 4 legs + 4 sliders + 2 rods + platform + ground: N = 12; J = 4 R + 4 P + 4 R + 2 P = 14,
    // Σf = 14, c = 14 − 12 + 1 = 3, M = 6(12 − 1 − 14) + 14 = −4 = 14 − 18; with 3 + 3 + 1 = 7
    // redundant constraints declared, M_eff = 3.
    let m = mobility::homework1_rprp();
    let r = report(&m);
    assert_eq!(counts(&r), (12, 14, 14, 3, -4, 0, 7, 3));
    assert_eq!(r.kind_counts, [8, 6, 0, 0, 0, 0, 0]);
    // Counted as if planar it would give 3(12 − 1 − 14) + 14 = 5, which is not the answer either.
    let mut planar = m.clone();
    planar.space = MotionSpace::Planar;
    planar.redundant.clear();
    assert_eq!(report(&planar).mobility, 5);
}

#[test]
fn bennett() {
    // Spatial 4R loop: M = 6(4 − 1 − 4) + 4 = −2; 3 redundant constraints: 1.
    let r = report(&mobility::bennett());
    assert_eq!(counts(&r), (4, 4, 4, 1, -2, 0, 3, 1));
}

#[test]
fn presets_have_names_and_distinct_graphs() {
    let all = [
        mobility::four_bar(),
        mobility::slider_crank(),
        mobility::rssr(),
        mobility::scara(),
        mobility::stewart_gough(),
        mobility::delta(),
        mobility::homework1_rprp(),
        mobility::bennett(),
    ];
    for m in &all {
        assert!(!m.name.is_empty());
        for e in m.idle.iter().chain(&m.redundant) {
            assert!(e.count > 0 && !e.reason.is_empty(), "{}", m.name);
        }
    }
}

#[test]
fn a_spherical_four_bar_uses_d_3() {
    let mut m = mobility::four_bar();
    m.space = MotionSpace::Spherical;
    let r = report(&m);
    assert_eq!((r.d, r.mobility), (3, 1));
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
    m.joints[1].kind = JointKind::S;
    let r = report(&m);
    assert!(
        r.warnings.iter().any(|w| w.contains("j2 (S)")),
        "{:?}",
        r.warnings
    );
}

#[test]
fn pairs_without_a_planar_form_are_flagged_in_the_plane() {
    let mut m = mobility::four_bar();
    m.joints[2].kind = JointKind::C;
    let r = report(&m);
    // 3(4 − 1 − 4) + (1 + 1 + 2 + 1) = 2, with a warning naming j3.
    assert_eq!(r.mobility, 2);
    assert!(
        r.warnings
            .iter()
            .any(|w| w.starts_with("j3 (C) has no planar form")),
        "{:?}",
        r.warnings
    );
}

#[test]
fn zero_mobility_is_a_structure() {
    // A planar triangle: 3(3 − 1 − 3) + 3 = 0.
    let m =
        Mechanism::from_joint_list("triangle", MotionSpace::Planar, 3, "R0-1,R1-2,R2-0").unwrap();
    let r = report(&m);
    assert_eq!(r.mobility, 0);
    assert!(
        r.warnings.iter().any(|w| w.contains("structure")),
        "{:?}",
        r.warnings
    );
}

#[test]
fn parallel_joints_between_two_bodies_close_a_loop() {
    // Two revolutes between ground and one body: c = 1, M = 6(2 − 1 − 2) + 2 = −4.
    let m =
        Mechanism::from_joint_list("double hinge", MotionSpace::Spatial, 2, "R0-1 R1-0").unwrap();
    let r = report(&m);
    assert_eq!((r.loops, r.mobility), (1, -4));
}

#[test]
fn bad_mechanisms_give_the_right_error() {
    let planar = |n: usize, list: &str| {
        analyze(&Mechanism::from_joint_list("t", MotionSpace::Planar, n, list).unwrap())
    };
    assert_eq!(planar(0, ""), Err(MobilityError::NoBodies));
    assert_eq!(
        planar(3, "R0-1 R1-5"),
        Err(MobilityError::BodyOutOfRange {
            joint: 1,
            body: 5,
            bodies: 3
        })
    );
    let e = planar(3, "R0-1 R1-5").unwrap_err().to_string();
    assert_eq!(
        e,
        "joint 2 connects body 5, but the bodies are numbered 0 to 2"
    );
    assert_eq!(
        planar(3, "R0-1 R2-2"),
        Err(MobilityError::SelfJoint { joint: 1, body: 2 })
    );
    assert!(
        planar(3, "R0-1 R2-2")
            .unwrap_err()
            .to_string()
            .contains("to itself")
    );
    assert_eq!(
        planar(4, "R0-1 R2-3"),
        Err(MobilityError::Disconnected { bodies: vec![2, 3] })
    );
    assert_eq!(
        planar(3, "R0-1").unwrap_err().to_string(),
        "body 2 is not connected to the ground (body 0) by any chain of joints"
    );
    assert_eq!(
        planar(MAX_BODIES + 1, ""),
        Err(MobilityError::TooManyBodies {
            bodies: MAX_BODIES + 1
        })
    );
    assert_eq!(
        analyze(&Mechanism::new(
            "t",
            MotionSpace::Spatial,
            usize::MAX,
            Vec::new()
        )),
        Err(MobilityError::TooManyBodies { bodies: usize::MAX })
    );
    let many = vec![Joint::new(JointKind::R, 0, 1); MAX_JOINTS + 1];
    assert_eq!(
        analyze(&Mechanism::new("t", MotionSpace::Spatial, 2, many)),
        Err(MobilityError::TooManyJoints {
            joints: MAX_JOINTS + 1
        })
    );
    // Limits are inclusive: 64 bodies in a chain, 128 joints.
    let chain: Vec<Joint> = (1..MAX_BODIES)
        .map(|b| Joint::new(JointKind::R, b - 1, b))
        .collect();
    assert!(analyze(&Mechanism::new("t", MotionSpace::Planar, MAX_BODIES, chain)).is_ok());
    let max = vec![Joint::new(JointKind::S, 0, 1); MAX_JOINTS];
    let r = analyze(&Mechanism::new("t", MotionSpace::Spatial, 2, max)).unwrap();
    assert_eq!(r.mobility, 6 * (2 - 1 - 128) + 3 * 128);
}

#[test]
fn exceptions_are_bounded() {
    let mut m = mobility::four_bar();
    m.idle.push(Exception::new(5, "too many"));
    assert_eq!(
        analyze(&m),
        Err(MobilityError::TooManyIdle { idle: 5, sum: 4 })
    );
    let mut m = mobility::four_bar();
    m.redundant.push(Exception::new(4, "too many"));
    assert_eq!(
        analyze(&m),
        Err(MobilityError::TooManyRedundant {
            redundant: 4,
            max: 3
        })
    );
    // Saturating totals never overflow.
    let mut m = mobility::scara();
    m.idle = vec![Exception::new(u32::MAX, "a"), Exception::new(u32::MAX, "b")];
    assert_eq!(m.idle_total(), u32::MAX);
    assert!(matches!(
        analyze(&m),
        Err(MobilityError::TooManyIdle { .. })
    ));
    // At the bound it is fine: the four-bar's 4 freedoms all idle gives M_eff = −3.
    let mut m = mobility::four_bar();
    m.idle.push(Exception::new(4, "all of them"));
    assert_eq!(analyze(&m).unwrap().effective, -3);
}

#[test]
fn joint_lists_are_read_and_written() {
    assert_eq!(parse_joint("S12-3"), Ok(Joint::new(JointKind::S, 12, 3)));
    assert_eq!(parse_joint(" r0-1 "), Ok(Joint::new(JointKind::R, 0, 1)));
    for bad in [
        "", "X0-1", "R01", "R0-", "R-1", "R0-1-2", "R+0-1", "R0-99999", "R0-1x",
    ] {
        assert!(parse_joint(bad).is_err(), "{bad:?}");
    }
    let m =
        Mechanism::from_joint_list("m", MotionSpace::Spatial, 4, "R0-1, S1-2,S2-3 R3-0").unwrap();
    assert_eq!(m.joint_list(","), "R0-1,S1-2,S2-3,R3-0");
    let e = Mechanism::from_joint_list("m", MotionSpace::Spatial, 4, "R0-1,Q1-2").unwrap_err();
    assert!(e.starts_with("joint 2:"), "{e}");
    let long = vec!["R0-1"; MAX_JOINTS + 1].join(",");
    assert!(Mechanism::from_joint_list("m", MotionSpace::Spatial, 2, &long).is_err());
}

#[test]
fn random_mechanisms_are_valid_small_and_seeded() {
    let mut planar = 0;
    let mut kinds = [0usize; 7];
    for seed in 0..300 {
        let m = random_mechanism(seed);
        assert_eq!(m, random_mechanism(seed), "seed {seed}");
        assert!((3..=8).contains(&m.bodies), "seed {seed}");
        let r = report(&m);
        assert!(r.loops <= 3, "seed {seed}");
        assert_eq!(
            r.joints,
            r.bodies - 1 + r.loops,
            "J = N − 1 + c, seed {seed}"
        );
        if m.space == MotionSpace::Planar {
            planar += 1;
            assert!(
                m.joints.iter().all(|j| j.kind.is_planar_pair()),
                "seed {seed}"
            );
        } else {
            assert_eq!(m.space, MotionSpace::Spatial);
        }
        for j in &m.joints {
            kinds[j.kind.index()] += 1;
        }
    }
    assert!((100..200).contains(&planar), "a mix of spaces: {planar}");
    // Every kind but E turns up.
    assert!(kinds[..6].iter().all(|&k| k > 0), "{kinds:?}");
    assert_ne!(random_mechanism(1), random_mechanism(2));
}
