//! What the lesson computes with `rbot_core::mobility`: the presets, the mechanism analysed with
//! the declared idle freedoms and redundant constraints (kept within their bounds `Σf` and `d·c`),
//! and the Grübler–Kutzbach criterion filled in with its numbers in both forms.

use rbot_core::mobility::{
    self, Exception, JointKind, Mechanism, MobilityError, MobilityReport, analyze,
};

use super::{MAX_DECLARED, Mobility};

/// The presets, each one of `rbot_core::mobility`'s.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Preset {
    /// Planar four-bar, `M = 1`.
    FourBar,
    /// Planar slider-crank, `M = 1`.
    SliderCrank,
    /// Spatial RSSR, `M = 2`, 1 idle, effective 1.
    Rssr,
    /// SCARA as an open RRPR chain, `M = 4`.
    Scara,
    /// Stewart–Gough 6-UPS, `M = 6`.
    Stewart,
    /// Delta robot, `M = 9`, 6 idle, effective 3.
    Delta,
    /// The four-chain RPRP mechanism of Homework 1, `M = −4`, 7 redundant, effective 3.
    Homework1,
    /// Bennett's over-constrained 4R loop, `M = −2`, 3 redundant, effective 1.
    Bennett,
}

impl Preset {
    /// Every preset, in the order of the buttons.
    pub const ALL: [Self; 8] = [
        Self::FourBar,
        Self::SliderCrank,
        Self::Rssr,
        Self::Scara,
        Self::Stewart,
        Self::Delta,
        Self::Homework1,
        Self::Bennett,
    ];

    /// The URL value.
    pub fn key(self) -> &'static str {
        match self {
            Self::FourBar => "fourbar",
            Self::SliderCrank => "slidercrank",
            Self::Rssr => "rssr",
            Self::Scara => "scara",
            Self::Stewart => "stewart",
            Self::Delta => "delta",
            Self::Homework1 => "hw1",
            Self::Bennett => "bennett",
        }
    }

    /// The button label.
    pub fn label(self) -> &'static str {
        match self {
            Self::FourBar => "Four-bar",
            Self::SliderCrank => "Slider-crank",
            Self::Rssr => "RSSR",
            Self::Scara => "SCARA (RRPR)",
            Self::Stewart => "Stewart–Gough 6-UPS",
            Self::Delta => "Delta",
            Self::Homework1 => "Homework 1 (RPRP)",
            Self::Bennett => "Bennett",
        }
    }

    /// The mechanism, with its declared exceptions and notes.
    pub fn mechanism(self) -> Mechanism {
        match self {
            Self::FourBar => mobility::four_bar(),
            Self::SliderCrank => mobility::slider_crank(),
            Self::Rssr => mobility::rssr(),
            Self::Scara => mobility::scara(),
            Self::Stewart => mobility::stewart_gough(),
            Self::Delta => mobility::delta(),
            Self::Homework1 => mobility::homework1_rprp(),
            Self::Bennett => mobility::bennett(),
        }
    }
}

/// `−4` with a true minus sign.
pub(super) fn signed(x: i64) -> String {
    if x < 0 {
        format!("−{}", x.unsigned_abs())
    } else {
        x.to_string()
    }
}

/// `M = d(N − 1 − J) + Σf = 3(4 − 1 − 4) + 4 = 1`.
pub fn general_formula(r: &MobilityReport) -> String {
    format!(
        "M = d(N − 1 − J) + Σf = {}({} − 1 − {}) + {} = {}",
        r.d,
        r.bodies,
        r.joints,
        r.sum_freedoms,
        signed(r.mobility)
    )
}

/// `M = Σf − d·c = 4 − 3·1 = 1`.
pub fn loop_formula(r: &MobilityReport) -> String {
    format!(
        "M = Σf − d·c = {} − {}·{} = {}",
        r.sum_freedoms,
        r.d,
        r.loops,
        signed(r.mobility_loop_form)
    )
}

/// `c = J − N + 1 = 4 − 4 + 1 = 1`.
pub fn loops_formula(r: &MobilityReport) -> String {
    format!(
        "c = J − N + 1 = {} − {} + 1 = {}",
        r.joints, r.bodies, r.loops
    )
}

/// `Σf = 2·1 + 2·3 = 8  (2 R, 2 S)`: the joints grouped by kind.
pub fn sum_formula(r: &MobilityReport) -> String {
    let groups: Vec<(usize, JointKind)> = JointKind::ALL
        .into_iter()
        .map(|k| (r.kind_counts[k.index()], k))
        .filter(|(n, _)| *n > 0)
        .collect();
    if groups.is_empty() {
        return "Σf = 0 (no joints)".to_owned();
    }
    let terms: Vec<String> = groups
        .iter()
        .map(|(n, k)| format!("{n}·{}", k.freedoms()))
        .collect();
    let kinds: Vec<String> = groups.iter().map(|(n, k)| format!("{n} {k}")).collect();
    format!(
        "Σf = {} = {}  ({})",
        terms.join(" + "),
        r.sum_freedoms,
        kinds.join(", ")
    )
}

/// `M_eff = M − idle + redundant = 2 − 1 + 0 = 1`.
pub fn effective_formula(r: &MobilityReport) -> String {
    format!(
        "M_eff = M − idle + redundant = {} − {} + {} = {}",
        signed(r.mobility),
        r.idle,
        r.redundant,
        signed(r.effective)
    )
}

impl Mobility {
    /// Shows a preset, unedited, with its declared exceptions.
    pub fn load_preset(&mut self, preset: Preset) {
        self.base = preset.mechanism();
        self.preset = Some(preset);
        self.idle = self.base.idle_total();
        self.redundant = self.base.redundant_total();
        self.new_a = 0;
        self.new_b = 1;
        self.pick_b_next = false;
        self.message = None;
        self.normalize();
    }

    /// The mechanism analysed: the picked or edited one with the declared counts.
    pub fn mechanism(&self) -> Mechanism {
        let mut m = self.base.clone();
        if m.idle_total() != self.idle {
            m.idle = if self.idle > 0 {
                vec![Exception::new(self.idle, "Declared in this lesson.")]
            } else {
                Vec::new()
            };
        }
        if m.redundant_total() != self.redundant {
            m.redundant = if self.redundant > 0 {
                vec![Exception::new(self.redundant, "Declared in this lesson.")]
            } else {
                Vec::new()
            };
        }
        m
    }

    /// The analysis of [`Mobility::mechanism`].
    ///
    /// # Errors
    /// Why the mechanism cannot be analysed (e.g. a body not connected to the ground).
    pub fn report(&self) -> Result<MobilityReport, MobilityError> {
        analyze(&self.mechanism())
    }

    /// `(Σf, d·c)` of the mechanism without exceptions, if it can be analysed: the bounds of the
    /// declared counts.
    pub(super) fn bounds(&self) -> Option<(u32, u32)> {
        let mut bare = self.base.clone();
        bare.idle.clear();
        bare.redundant.clear();
        let r = analyze(&bare).ok()?;
        let dc = u32::try_from(r.loops)
            .unwrap_or(u32::MAX)
            .saturating_mul(r.d);
        Some((r.sum_freedoms, dc))
    }

    /// Keeps the declared counts within their bounds and the joint choice within the bodies.
    pub(super) fn normalize(&mut self) {
        if let Some((sum, dc)) = self.bounds() {
            self.idle = self.idle.min(sum);
            self.redundant = self.redundant.min(dc);
        } else {
            self.idle = self.idle.min(MAX_DECLARED);
            self.redundant = self.redundant.min(MAX_DECLARED);
        }
        let last = self.base.bodies.saturating_sub(1);
        self.new_a = self.new_a.min(last);
        self.new_b = self.new_b.min(last);
    }

    /// After an edit of bodies, joints or space: no longer a preset; the preset's reasons and notes
    /// go (they were about its model), the declared counts stay.
    pub(super) fn edited(&mut self) {
        if let Some(p) = self.preset.take() {
            self.base.name = format!("{} (edited)", p.label());
        }
        self.base.idle.clear();
        self.base.redundant.clear();
        self.base.notes.clear();
        self.normalize();
    }
}
