//! The URL state: the bodies of `to_query` / `apply_query` and the whole-number reader of `n=`,
//! `k=` and `it=`.

use std::ops::RangeInclusive;

use rbot_core::planning::sampling::Planner;

use super::{
    MAX_SHOWN, NEIGHBOURS_RANGE, PLANNERS, Preset, SAMPLES_RANGE, STEP_RANGE, SamplingPlanners,
    World,
};
use crate::space::parse_seed;
use crate::url_state::{
    ChangedParams, ParamIssue, Query, format_number, read_choice, read_number, read_param,
};

fn planner_index(p: Planner) -> usize {
    PLANNERS.iter().position(|e| e.0 == p).unwrap_or(0)
}

fn parse_count(v: &str, range: &RangeInclusive<usize>, what: &str) -> Result<usize, String> {
    v.trim()
        .parse::<usize>()
        .ok()
        .filter(|n| range.contains(n))
        .ok_or_else(|| {
            format!(
                "{what} must be a whole number from {} to {}",
                range.start(),
                range.end()
            )
        })
}

impl SamplingPlanners {
    /// The URL state, in `query_keys` order, leaving out what equals the default.
    pub(super) fn query_pairs(&self) -> Vec<(String, String)> {
        let d = Self::default();
        let mut out = ChangedParams::default();
        out.text(
            "planner",
            PLANNERS[planner_index(self.planner)].1.to_owned(),
            PLANNERS[planner_index(d.planner)].1,
        );
        out.text("world", self.world.slug().to_owned(), d.world.slug());
        out.text("obs", self.preset.slug().to_owned(), d.preset.slug());
        out.text("pseed", self.plan_seed.to_string(), d.plan_seed.to_string());
        out.text(
            "eps",
            format_number(self.step_size, 3),
            format_number(d.step_size, 3),
        );
        out.text("n", self.samples.to_string(), d.samples.to_string());
        out.text("k", self.neighbours.to_string(), d.neighbours.to_string());
        // Left out while the whole run is shown; before the run is recorded, any `it=` read is kept.
        let shown = self.playback.position;
        if shown < self.recorded_steps().unwrap_or(usize::MAX) {
            out.set("it", shown.to_string());
        }
        out.seed(self.seed);
        out.into_pairs()
    }

    /// Applies a URL state to a reset lesson; what cannot be read is reported and left at its
    /// default.
    pub(super) fn read_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        let mut issues = Vec::new();
        let planners = PLANNERS.map(|(planner, slug, _)| (slug, planner));
        if let Some(p) = read_choice(query, "planner", &planners, &mut issues) {
            self.planner = p;
        }
        let worlds = [World::Plane, World::Arm].map(|w| (w.slug(), w));
        if let Some(w) = read_choice(query, "world", &worlds, &mut issues) {
            self.world = w;
        }
        let presets = Preset::ALL.map(|p| (p.slug(), p));
        if let Some(p) = read_choice(query, "obs", &presets, &mut issues) {
            self.preset = p;
        }
        if let Some(s) = read_param(query, "pseed", &mut issues, |v| {
            parse_seed(v).map_err(|e| e.replace("exercise", "planner"))
        }) {
            self.plan_seed = s;
        }
        read_number(
            query,
            "eps",
            STEP_RANGE,
            "step size",
            &mut self.step_size,
            &mut issues,
        );
        if let Some(n) = read_param(query, "n", &mut issues, |v| {
            parse_count(v, &SAMPLES_RANGE, "the number of samples")
        }) {
            self.samples = n;
        }
        if let Some(k) = read_param(query, "k", &mut issues, |v| {
            parse_count(v, &NEIGHBOURS_RANGE, "the number of neighbours")
        }) {
            self.neighbours = k;
        }
        if let Some(k) = read_param(query, "it", &mut issues, |v| {
            parse_count(v, &(0..=MAX_SHOWN), "the step shown")
        }) {
            self.playback.seek(k, MAX_SHOWN);
        }
        self.seed.read_param(query, &mut issues);
        issues
    }
}
