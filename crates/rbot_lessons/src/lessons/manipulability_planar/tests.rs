//! Unit tests of `manipulability_planar`: the example URL of the issue, malformed parameters, a 2R
//! link round trip, the stretched singular pose.

use super::*;

fn apply(s: &str) -> (ManipulabilityPlanar, Vec<ParamIssue>) {
    let mut lesson = ManipulabilityPlanar::default();
    let (query, mut issues) = Query::parse(s);
    issues.extend(lesson.apply_query(&query));
    (lesson, issues)
}

#[test]
fn the_issue_example_url_applies() {
    let (lesson, issues) = apply("lesson=manipulability_planar&robot=3r&q=0,90,0");
    assert!(issues.is_empty(), "{issues:?}");
    assert_eq!(lesson.robot(), Robot::ThreeR);
    let q: Vec<f64> = lesson
        .joint_angles_rad()
        .iter()
        .map(|a| a.to_degrees())
        .collect();
    assert!(
        (q[1] - 90.0).abs() < 1e-12 && q[0] == 0.0 && q[2] == 0.0,
        "{q:?}"
    );
}

#[test]
fn malformed_parameters_are_reported_and_defaults_kept() {
    let defaults = ManipulabilityPlanar::default();
    for (url, name) in [
        ("robot=4r", "robot"),
        ("q=0,90", "q"),
        ("q=0,NaN,0", "q"),
        ("q=0,1e400,0", "q"),
        ("q=0,720,0", "q"),
        ("l=1,1,-1", "l"),
        ("l=1,1,1e9", "l"),
        ("ellipse=round", "ellipse"),
        ("fscale=0", "fscale"),
        ("sweep=9", "sweep"),
        ("workspace=maybe", "workspace"),
        ("view=0,0,0", "view"),
        ("view=a,b,c", "view"),
    ] {
        let (lesson, issues) = apply(url);
        assert_eq!(issues.len(), 1, "{url}: {issues:?}");
        assert_eq!(issues[0].name, name, "{url}");
        assert!(!issues[0].reason.is_empty(), "{url}: a reason is given");
        if name == "q" || name == "l" {
            assert_eq!(lesson.lengths(), defaults.lengths(), "{url}");
            assert_eq!(
                lesson.joint_angles_rad(),
                defaults.joint_angles_rad(),
                "{url}"
            );
        }
    }
}

#[test]
fn a_2r_url_uses_two_values() {
    let (lesson, issues) =
        apply("robot=2r&l=1.5,0.5&q=-45,135&ellipse=both&fscale=1.25&sweep=1&workspace=0");
    assert!(issues.is_empty(), "{issues:?}");
    assert_eq!(lesson.lengths(), &[1.5, 0.5]);
    let round = lesson.to_query();
    let (again, issues) = apply(&crate::url_state::encode(&round));
    assert!(issues.is_empty(), "{issues:?}");
    assert_eq!(again.to_query(), round);
}

#[test]
fn report_is_singular_when_stretched() {
    let (lesson, _) = apply("robot=3r&q=90,0,0");
    let report = lesson.report().unwrap();
    assert!(report.manipulability.is_singular());
    assert_eq!(report.manipulability.yoshikawa, 0.0);
}
