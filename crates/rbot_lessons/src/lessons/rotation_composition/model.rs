//! What `rotation_composition` computes from its step list with [`rbot_core::rotation`]: the order
//! of the factors in the product, the product written out, the same rotation as fixed-axis or
//! current-axis turns, the reversed order, and the frame shown while a step is played.

use nalgebra::Matrix3;
use rbot_core::rotation::{Axis, ElementaryRotation, Frame, compose};
use rbot_core::so3;

use super::{MAX_STEPS, RotationComposition};
use crate::url_state::format_number;

/// The step a new "Add step" button press appends: 30° about the current z axis.
pub(super) fn new_step() -> ElementaryRotation {
    ElementaryRotation {
        axis: Axis::Z,
        angle: 30f64.to_radians(),
        frame: Frame::Current,
    }
}

/// The default sequence: the notes' example (3.4.29), `R = R_x(45°) · R_z(30°)` about current axes.
pub(super) fn default_steps() -> Vec<ElementaryRotation> {
    vec![
        ElementaryRotation {
            axis: Axis::X,
            angle: 45f64.to_radians(),
            frame: Frame::Current,
        },
        ElementaryRotation {
            axis: Axis::Z,
            angle: 30f64.to_radians(),
            frame: Frame::Current,
        },
    ]
}

/// The three axes, in the order of the axis buttons.
pub(super) const AXES: [Axis; 3] = [Axis::X, Axis::Y, Axis::Z];

/// `fixed` or `current`: a frame in words.
pub(super) fn frame_word(frame: Frame) -> &'static str {
    match frame {
        Frame::Fixed => "fixed",
        Frame::Current => "current",
    }
}

/// `R_z(30°)`: the symbol of a step's matrix.
pub fn step_symbol(step: &ElementaryRotation) -> String {
    format!(
        "R_{}({}°)",
        step.axis.name(),
        format_number(step.angle.to_degrees(), 2)
    )
}

/// The order in which the steps' matrices appear in the product, left to right: a fixed-axis step
/// goes in front of everything so far, a current-axis step behind (the rule behind
/// [`ElementaryRotation::apply`]).
pub fn factor_order(steps: &[ElementaryRotation]) -> Vec<usize> {
    let mut order = std::collections::VecDeque::with_capacity(steps.len());
    for (k, s) in steps.iter().enumerate() {
        match s.frame {
            Frame::Fixed => order.push_front(k),
            Frame::Current => order.push_back(k),
        }
    }
    order.into()
}

/// `R = R_x(45°) · R_z(30°)` for the steps (or `R = I` without steps).
pub fn product_expression(name: &str, steps: &[ElementaryRotation]) -> String {
    if steps.is_empty() {
        return format!("{name} = I");
    }
    let factors: Vec<String> = factor_order(steps)
        .into_iter()
        .map(|k| step_symbol(&steps[k]))
        .collect();
    format!("{name} = {}", factors.join(" · "))
}

/// The steps in reverse order, each keeping its frame (homework 9).
pub fn reversed(steps: &[ElementaryRotation]) -> Vec<ElementaryRotation> {
    steps.iter().rev().copied().collect()
}

/// The steps with every frame swapped (fixed ↔ current), in the same order (a common mistake).
pub fn frames_swapped(steps: &[ElementaryRotation]) -> Vec<ElementaryRotation> {
    steps
        .iter()
        .map(|s| ElementaryRotation {
            frame: match s.frame {
                Frame::Fixed => Frame::Current,
                Frame::Current => Frame::Fixed,
            },
            ..*s
        })
        .collect()
}

/// The same rotation as turns about current axes only: the factors of the product, left to right.
/// (For a list of fixed-axis turns this is the list reversed.)
pub fn as_current_axes(steps: &[ElementaryRotation]) -> Vec<ElementaryRotation> {
    factor_order(steps)
        .into_iter()
        .map(|k| ElementaryRotation {
            frame: Frame::Current,
            ..steps[k]
        })
        .collect()
}

/// The same rotation as turns about fixed axes only: the factors of the product, right to left.
/// (For a list of current-axis turns this is the list reversed.)
pub fn as_fixed_axes(steps: &[ElementaryRotation]) -> Vec<ElementaryRotation> {
    factor_order(steps)
        .into_iter()
        .rev()
        .map(|k| ElementaryRotation {
            frame: Frame::Fixed,
            ..steps[k]
        })
        .collect()
}

/// The angle (radians) of the rotation taking `a` to `b`: `‖log(aᵀb)‖` ([`so3::log`]).
pub fn angle_between(a: &Matrix3<f64>, b: &Matrix3<f64>) -> f64 {
    so3::log(&(a.transpose() * b)).norm()
}

impl RotationComposition {
    /// The step list.
    pub fn steps(&self) -> &[ElementaryRotation] {
        &self.steps
    }

    /// Replaces the step list (at most [`MAX_STEPS`]; angles must be finite and are clamped to
    /// ±180°) and shows all steps applied. Returns `false` (changing nothing) for a bad list.
    pub fn set_steps(&mut self, steps: &[ElementaryRotation]) -> bool {
        if steps.len() > MAX_STEPS || steps.iter().any(|s| !s.angle.is_finite()) {
            return false;
        }
        self.steps = steps
            .iter()
            .map(|s| ElementaryRotation {
                angle: s.angle.clamp(-std::f64::consts::PI, std::f64::consts::PI),
                ..*s
            })
            .collect();
        self.playback.to_end(self.steps.len());
        true
    }

    /// How many steps are applied in the view.
    pub fn shown(&self) -> usize {
        self.playback.position
    }

    /// `true` while Play animates.
    pub fn is_playing(&self) -> bool {
        self.playback.is_playing()
    }

    /// The composition of all steps, [`compose`].
    pub fn result(&self) -> Matrix3<f64> {
        compose(&self.steps)
    }

    /// The frame shown in the view: `R` after `shown` steps, plus the part of the next step played
    /// so far, and the index of the step being applied (if any).
    pub(super) fn shown_rotation(&self, frames: &[Matrix3<f64>]) -> Matrix3<f64> {
        let shown = self.playback.position;
        let base = frames[shown.min(frames.len() - 1)];
        let playing = self.playback.is_playing().then(|| self.playback.phase());
        match (playing, self.steps.get(shown)) {
            (Some(t), Some(step)) => ElementaryRotation {
                angle: step.angle * t,
                ..*step
            }
            .apply(&base),
            _ => base,
        }
    }

    /// The step whose axis is drawn: the one playing, else the last one applied.
    pub(super) fn highlighted_step(&self) -> Option<usize> {
        let shown = self.playback.position;
        if self.playback.is_playing() && shown < self.steps.len() {
            Some(shown)
        } else {
            shown.checked_sub(1)
        }
    }
}
