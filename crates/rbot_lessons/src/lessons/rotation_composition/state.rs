//! The URL state of `rotation_composition`: the `steps=` tokens (`zc30`: axis, fixed or current,
//! degrees), `at=`, the `reverse=` and `goal=` flags, the camera and the seed, written by
//! [`Lesson::to_query`] and read back by [`Lesson::apply_query`].

use rbot_core::rotation::{Axis, ElementaryRotation, Frame};

use super::{MAX_STEPS, RotationComposition, STEP_ANGLE_RANGE_DEG};
use crate::Lesson;
use crate::space;
use crate::url_state::{ParamIssue, Query, format_number, parse_number, read_flag};

/// The URL token of a step: `zc30` (axis, `f`/`c`, degrees with up to 4 decimals).
pub fn step_token(step: &ElementaryRotation) -> String {
    format!(
        "{}{}{}",
        step.axis.name(),
        frame_letter(step.frame),
        format_number(step.angle.to_degrees(), 4)
    )
}

fn frame_letter(frame: Frame) -> &'static str {
    match frame {
        Frame::Fixed => "f",
        Frame::Current => "c",
    }
}

/// Reads a step token (see [`step_token`]).
///
/// # Errors
/// Why the token is not a step, as a sentence fragment.
pub fn parse_step_token(token: &str) -> Result<ElementaryRotation, String> {
    let t = token.trim();
    let mut chars = t.chars();
    let axis = match chars.next().map(|c| c.to_ascii_lowercase()) {
        Some('x') => Axis::X,
        Some('y') => Axis::Y,
        Some('z') => Axis::Z,
        _ => {
            return Err(format!(
                "“{t}” must start with the axis x, y or z (e.g. zc30)"
            ));
        }
    };
    let frame = match chars.next().map(|c| c.to_ascii_lowercase()) {
        Some('f') => Frame::Fixed,
        Some('c') => Frame::Current,
        _ => {
            return Err(format!(
                "“{t}”: the axis must be followed by f (fixed) or c (current), e.g. zc30"
            ));
        }
    };
    let angle = parse_number(chars.as_str(), STEP_ANGLE_RANGE_DEG)
        .map_err(|e| format!("“{t}”: angle in degrees: {e}"))?;
    Ok(ElementaryRotation {
        axis,
        angle: angle.to_radians(),
        frame,
    })
}

/// Reads a `steps=` value: empty for no step, else up to [`MAX_STEPS`] comma-separated tokens.
///
/// # Errors
/// Why the list was rejected (too long, or which token is bad and why).
pub fn parse_steps(value: &str) -> Result<Vec<ElementaryRotation>, String> {
    if value.trim().is_empty() {
        return Ok(Vec::new());
    }
    let tokens: Vec<&str> = value.split(',').collect();
    if tokens.len() > MAX_STEPS {
        return Err(format!(
            "{} steps given; at most {MAX_STEPS} are allowed",
            tokens.len()
        ));
    }
    tokens
        .iter()
        .enumerate()
        .map(|(i, t)| parse_step_token(t).map_err(|e| format!("step {}: {e}", i + 1)))
        .collect()
}

impl RotationComposition {
    /// The body of [`Lesson::to_query`]: the state that differs from the default, in the order of
    /// [`Lesson::query_keys`].
    pub(super) fn query_pairs(&self) -> Vec<(String, String)> {
        let defaults = Self::default();
        let mut out = Vec::new();
        let tokens: Vec<String> = self.steps.iter().map(step_token).collect();
        let default_tokens: Vec<String> = defaults.steps.iter().map(step_token).collect();
        if tokens != default_tokens {
            out.push(("steps".to_owned(), tokens.join(",")));
        }
        if self.playback.position != self.steps.len() {
            out.push(("at".to_owned(), self.playback.position.to_string()));
        }
        if self.show_reverse {
            out.push(("reverse".to_owned(), "1".to_owned()));
        }
        if self.show_goal {
            out.push(("goal".to_owned(), "1".to_owned()));
        }
        if let Some(c) = &self.camera {
            space::push_camera(&mut out, c, &self.home_camera());
        }
        self.seed.push_param(&mut out);
        out
    }

    /// The body of [`Lesson::apply_query`]: back to the default, then every parameter of `query`
    /// applied or reported.
    pub(super) fn read_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        self.reset();
        let mut issues = Vec::new();
        if let Some(v) = query.get("steps") {
            match parse_steps(v) {
                Ok(steps) => {
                    self.set_steps(&steps);
                }
                Err(e) => issues.push(ParamIssue::new("steps", v, e)),
            }
        }
        if let Some(v) = query.get("at") {
            let n = self.steps.len();
            match v.trim().parse::<usize>() {
                Ok(k) if k <= n => self.playback.position = k,
                _ => issues.push(ParamIssue::new(
                    "at",
                    v,
                    format!("the number of steps applied must be a whole number from 0 to {n}"),
                )),
            }
        }
        for (key, flag) in [
            ("reverse", &mut self.show_reverse),
            ("goal", &mut self.show_goal),
        ] {
            read_flag(query, key, flag, &mut issues);
        }
        if let Some(c) = space::read_moved_camera(query, &self.home_camera(), &mut issues) {
            self.camera = Some(c);
        }
        self.seed.read_param(query, &mut issues);
        issues
    }
}
