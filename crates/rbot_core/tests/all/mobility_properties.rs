//! Property tests (proptest, native only) of the mobility module on random mechanisms: the loop form
//! `Σf − d·c` equals the general form `d(N − 1 − J) + Σf`; growing an open branch (one new body on
//! one new joint of `f` freedoms) changes `M` by `f`, and closing a loop (one new joint of `f`
//! freedoms between existing bodies) changes it by `f − d` and `c` by one; `random_mechanism` is
//! deterministic per seed and always valid. Seeded versions of the first and last checks also run
//! in the browser (`known_mobility.rs`).

#![cfg(not(target_arch = "wasm32"))]

use proptest::prelude::*;
use rbot_core::mobility::{Joint, JointKind, Mechanism, MotionSpace, analyze, random_mechanism};

fn kind() -> impl Strategy<Value = JointKind> {
    prop::sample::select(JointKind::ALL.to_vec())
}

fn space() -> impl Strategy<Value = MotionSpace> {
    prop::sample::select(MotionSpace::ALL.to_vec())
}

/// A connected mechanism of 1–20 bodies: a random tree (body `b` hangs from one of `0..b`), then up
/// to 10 extra joints between any two different bodies, any kinds, any space.
fn mechanism() -> impl Strategy<Value = Mechanism> {
    (1usize..=20, space())
        .prop_flat_map(|(n, space)| {
            let tree = prop::collection::vec((kind(), any::<prop::sample::Index>()), n - 1);
            let extra = if n >= 2 {
                prop::collection::vec((kind(), 0..n, 1..n), 0..=10).boxed()
            } else {
                Just(Vec::new()).boxed()
            };
            (Just(n), Just(space), tree, extra)
        })
        .prop_map(|(n, space, tree, extra)| {
            let mut joints: Vec<Joint> = tree
                .into_iter()
                .enumerate()
                .map(|(i, (k, parent))| Joint::new(k, parent.index(i + 1), i + 1))
                .collect();
            for (k, a, step) in extra {
                joints.push(Joint::new(k, a, (a + step) % n));
            }
            Mechanism::new("random", space, n, joints)
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn the_loop_form_equals_the_general_form(m in mechanism()) {
        let r = analyze(&m).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(r.mobility, r.mobility_loop_form);
        prop_assert_eq!(r.loops + r.bodies, r.joints + 1, "c = J − N + 1");
        prop_assert_eq!(r.sum_freedoms, m.joints.iter().map(|j| j.kind.freedoms()).sum::<u32>());
        prop_assert_eq!(r.effective, r.mobility);
    }

    #[test]
    fn a_new_body_on_one_joint_adds_its_freedoms(
        m in mechanism(), k in kind(), parent in any::<prop::sample::Index>(),
    ) {
        let before = analyze(&m).map_err(|e| TestCaseError::fail(e.to_string()))?;
        let mut grown = m.clone();
        grown.joints.push(Joint::new(k, parent.index(m.bodies), m.bodies));
        grown.bodies += 1;
        let after = analyze(&grown).map_err(|e| TestCaseError::fail(e.to_string()))?;
        // +d for the body, −(d − f) for the joint.
        prop_assert_eq!(after.mobility - before.mobility, i64::from(k.freedoms()));
        prop_assert_eq!(after.loops, before.loops);
    }

    #[test]
    fn a_new_joint_between_existing_bodies_adds_f_minus_d(
        m in mechanism(), k in kind(), a in any::<prop::sample::Index>(), step in any::<prop::sample::Index>(),
    ) {
        prop_assume!(m.bodies >= 2);
        let before = analyze(&m).map_err(|e| TestCaseError::fail(e.to_string()))?;
        let a = a.index(m.bodies);
        let b = (a + 1 + step.index(m.bodies - 1)) % m.bodies;
        let mut closed = m.clone();
        closed.joints.push(Joint::new(k, a, b));
        let after = analyze(&closed).map_err(|e| TestCaseError::fail(e.to_string()))?;
        let d = i64::from(m.space.dimension());
        prop_assert_eq!(after.mobility - before.mobility, i64::from(k.freedoms()) - d);
        prop_assert_eq!(after.loops, before.loops + 1);
    }

    #[test]
    fn a_new_body_with_its_joint_then_a_second_joint_adds_f_minus_d_in_all(
        m in mechanism(), k1 in kind(), k2 in kind(),
        p1 in any::<prop::sample::Index>(), p2 in any::<prop::sample::Index>(),
    ) {
        // The new body closes a loop through two joints: +d − (d − f₁) − (d − f₂) = f₁ + f₂ − d.
        let before = analyze(&m).map_err(|e| TestCaseError::fail(e.to_string()))?;
        let mut grown = m.clone();
        grown.joints.push(Joint::new(k1, p1.index(m.bodies), m.bodies));
        grown.joints.push(Joint::new(k2, m.bodies, p2.index(m.bodies)));
        grown.bodies += 1;
        let after = analyze(&grown).map_err(|e| TestCaseError::fail(e.to_string()))?;
        let d = i64::from(m.space.dimension());
        prop_assert_eq!(
            after.mobility - before.mobility,
            i64::from(k1.freedoms() + k2.freedoms()) - d
        );
    }

    #[test]
    fn random_mechanisms_are_deterministic_and_valid(seed in any::<u64>()) {
        let m = random_mechanism(seed);
        prop_assert_eq!(&m, &random_mechanism(seed));
        prop_assert!((3..=8).contains(&m.bodies));
        prop_assert!(matches!(m.space, MotionSpace::Planar | MotionSpace::Spatial));
        let r = analyze(&m).map_err(|e| TestCaseError::fail(format!("seed {seed}: {e}")))?;
        prop_assert_eq!(r.mobility, r.mobility_loop_form);
        prop_assert!(r.loops <= 3);
        prop_assert!(m.idle.is_empty() && m.redundant.is_empty());
    }

    #[test]
    fn analysis_never_panics_on_arbitrary_graphs(
        n in 0usize..80,
        js in prop::collection::vec((kind(), 0usize..90, 0usize..90), 0..140),
        sp in space(),
        idle in 0u32..10,
    ) {
        let mut m = Mechanism::new(
            "any",
            sp,
            n,
            js.into_iter().map(|(k, a, b)| Joint::new(k, a, b)).collect(),
        );
        m.idle.push(rbot_core::mobility::Exception::new(idle, "declared"));
        if let Ok(r) = analyze(&m) {
            prop_assert_eq!(r.mobility, r.mobility_loop_form);
        }
    }
}
