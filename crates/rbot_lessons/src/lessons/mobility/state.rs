//! The URL state (see the module documentation for the parameters): a preset by its key, or an
//! edited mechanism as `mech=` (`encode_mechanism` / `decode_mechanism`), the declared counts when
//! they differ from the source's, and the seed; each bad value reported and ignored.

use rbot_core::mobility::{Mechanism, MotionSpace, parse_joint};

use crate::url_state::{ParamIssue, Query, read_choice, read_param};

use super::{MAX_BODIES, MAX_DECLARED, MAX_JOINTS, Mobility, Preset};

/// The `mech=` value of a mechanism: `planar,4,R0-1,R1-2,R2-3,R3-0` (see the module docs).
pub fn encode_mechanism(m: &Mechanism) -> String {
    let head = format!("{},{}", m.space.name(), m.bodies);
    if m.joints.is_empty() {
        head
    } else {
        format!("{head},{}", m.joint_list(","))
    }
}

/// Reads a `mech=` value (see the module docs) into a mechanism named "Custom mechanism".
///
/// # Errors
/// A reason: an unknown space, a bad body count, too many joints, or which joint is bad and why.
pub fn decode_mechanism(value: &str) -> Result<Mechanism, String> {
    let parts: Vec<&str> = value.split([',', ';']).map(str::trim).collect();
    let space = MotionSpace::from_name(parts[0]).ok_or_else(|| {
        "write the motion space first: planar, spherical or spatial (e.g. planar,4,R0-1,…)"
            .to_owned()
    })?;
    let bodies = parts
        .get(1)
        .and_then(|t| t.parse::<usize>().ok())
        .filter(|n| (1..=MAX_BODIES).contains(n))
        .ok_or_else(|| {
            format!(
                "the second entry is the number of bodies N with the ground, a whole number from 1 to {MAX_BODIES}"
            )
        })?;
    let entries: Vec<&str> = parts
        .get(2..)
        .unwrap_or(&[])
        .iter()
        .copied()
        .filter(|e| !e.is_empty())
        .collect();
    if entries.len() > MAX_JOINTS {
        return Err(format!(
            "at most {MAX_JOINTS} joints, got {}",
            entries.len()
        ));
    }
    let mut joints = Vec::new();
    for (i, e) in entries.iter().enumerate() {
        let j = parse_joint(e).map_err(|err| format!("joint {}: {err}", i + 1))?;
        if let Some(body) = [j.a, j.b].into_iter().find(|&b| b >= bodies) {
            return Err(format!(
                "joint {} ({e}) names body {body}, but the bodies are 0 to {}",
                i + 1,
                bodies - 1
            ));
        }
        if j.a == j.b {
            return Err(format!(
                "joint {} ({e}) joins body {} to itself",
                i + 1,
                j.a
            ));
        }
        joints.push(j);
    }
    Ok(Mechanism::new("Custom mechanism", space, bodies, joints))
}

impl Mobility {
    fn defaults_of_source(&self) -> (u32, u32) {
        self.preset.map_or((0, 0), |p| {
            let m = p.mechanism();
            (m.idle_total(), m.redundant_total())
        })
    }

    /// The body of `Lesson::to_query`: the preset (unless the four-bar) or the edited mechanism,
    /// the declared counts where they differ from the source's, and the seed.
    pub(super) fn query_pairs(&self) -> Vec<(String, String)> {
        let mut out = Vec::new();
        match self.preset {
            Some(Preset::FourBar) => {}
            Some(p) => out.push(("preset".to_owned(), p.key().to_owned())),
            None => out.push(("mech".to_owned(), encode_mechanism(&self.base))),
        }
        let (idle, red) = self.defaults_of_source();
        if self.idle != idle {
            out.push(("idle".to_owned(), self.idle.to_string()));
        }
        if self.redundant != red {
            out.push(("red".to_owned(), self.redundant.to_string()));
        }
        self.seed.push_param(&mut out);
        out
    }

    /// The body of `Lesson::apply_query` after the reset: the preset or the mechanism, then the
    /// declared counts within the bounds of what was read, then the seed.
    pub(super) fn read_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        let mut issues = Vec::new();
        let presets = Preset::ALL.map(|p| (p.key(), p));
        if let Some(p) = read_choice(query, "preset", &presets, &mut issues) {
            self.load_preset(p);
        }
        if let Some(v) = query.get("mech") {
            if query.get("preset").is_some() {
                issues.push(ParamIssue::new(
                    "mech",
                    v,
                    "ignored: the link already names a preset (give a preset or a mechanism)",
                ));
            } else if let Some(m) = read_param(query, "mech", &mut issues, decode_mechanism) {
                self.base = m;
                self.preset = None;
                self.idle = 0;
                self.redundant = 0;
            }
        }
        let bounds = self.bounds();
        let count = |what: &'static str, bound: Option<(u32, &'static str)>| {
            move |v: &str| -> Result<u32, String> {
                let n = v
                    .trim()
                    .parse::<u32>()
                    .ok()
                    .filter(|n| *n <= MAX_DECLARED)
                    .ok_or_else(|| {
                        format!("the {what} must be a whole number from 0 to {MAX_DECLARED}")
                    })?;
                match bound {
                    Some((b, name)) if n > b => Err(format!(
                        "this mechanism has {name} = {b}, so at most {b} {what}"
                    )),
                    _ => Ok(n),
                }
            }
        };
        if let Some(n) = read_param(
            query,
            "idle",
            &mut issues,
            count("idle freedoms", bounds.map(|b| (b.0, "Σf"))),
        ) {
            self.idle = n;
        }
        if let Some(n) = read_param(
            query,
            "red",
            &mut issues,
            count("redundant constraints", bounds.map(|b| (b.1, "d·c"))),
        ) {
            self.redundant = n;
        }
        self.seed.read_param(query, &mut issues);
        self.normalize();
        issues
    }
}
