//! What the lesson computes with `rbot_core` for its state: the obstacle presets, the C-space built
//! for the obstacles, the link lengths and `N` (rebuilt only when they change), the plan between the
//! start and the goal (recomputed only when the C-space, the start, the goal or the algorithm
//! change), the motion along the path, and editing the obstacles.

use rbot_core::angles::wrap_to_pi;
use rbot_core::planning::cspace::{CSpace, CSpaceError, CSpacePath, Obstacle};
use rbot_core::planning::grid::Connectivity;
use rbot_core::planning::{Algorithm, Heuristic};
use rbot_scene::cell_grid::CellColors;

use super::scene::c_obstacle_colors;
use super::{ALGORITHMS, COORD_LIMIT, ConfigurationSpace, MAX_OBSTACLES, MIN_PLAY_SECS};

pub(super) fn algorithm(index: usize) -> Algorithm {
    Algorithm::all(Heuristic::Octile)[index.min(ALGORITHMS.len() - 1)]
}

/// A named obstacle layout.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Preset {
    /// Two discs on either side of the base.
    TwoCircles,
    /// Two blocks leaving a narrow gap.
    NarrowPassage,
    /// A wall above the base that the upper arm cannot pass.
    Wall,
}

impl Preset {
    /// All presets, in button order.
    pub const ALL: [Self; 3] = [Self::TwoCircles, Self::NarrowPassage, Self::Wall];

    /// Button text.
    pub fn name(self) -> &'static str {
        match self {
            Self::TwoCircles => "Two circles",
            Self::NarrowPassage => "Narrow passage",
            Self::Wall => "Wall",
        }
    }

    /// The obstacles.
    pub fn obstacles(self) -> Vec<Obstacle> {
        let rect = |x0: f64, y0: f64, x1: f64, y1: f64| {
            Obstacle::Polygon(vec![(x0, y0), (x1, y0), (x1, y1), (x0, y1)])
        };
        match self {
            Self::TwoCircles => vec![
                Obstacle::Circle {
                    center: (1.2, 0.9),
                    radius: 0.3,
                },
                Obstacle::Circle {
                    center: (-0.7, -1.2),
                    radius: 0.35,
                },
            ],
            Self::NarrowPassage => vec![
                rect(0.6, 0.55, 1.9, 1.7),
                rect(0.6, -1.7, 1.9, 0.25),
                Obstacle::Circle {
                    center: (-1.3, 0.2),
                    radius: 0.25,
                },
            ],
            Self::Wall => vec![rect(-0.15, 0.7, 0.15, 2.1)],
        }
    }
}

/// The built C-space and its cell colours, for one set of obstacles, lengths and `N`.
pub(super) struct Built {
    key: (Vec<Obstacle>, [f64; 2], usize),
    pub(super) space: CSpace,
    pub(super) colors: CellColors,
    pub(super) version: u64,
}

/// The last plan, for one C-space version, start, goal and algorithm.
pub(super) struct Planned {
    key: (u64, (f64, f64), (f64, f64), usize),
    pub(super) result: Result<Option<CSpacePath>, CSpaceError>,
}

pub(super) fn rad(q: (f64, f64)) -> (f64, f64) {
    (q.0.to_radians(), q.1.to_radians())
}

pub(super) fn deg_wrapped(q: (f64, f64)) -> (f64, f64) {
    (wrap_to_pi(q.0).to_degrees(), wrap_to_pi(q.1).to_degrees())
}

impl ConfigurationSpace {
    /// The obstacles.
    pub fn obstacles(&self) -> &[Obstacle] {
        &self.obstacles
    }

    /// The current configuration in degrees.
    pub fn configuration_deg(&self) -> (f64, f64) {
        self.q_deg
    }

    /// The start configuration in degrees.
    pub fn start_deg(&self) -> (f64, f64) {
        self.start_deg
    }

    /// The goal configuration in degrees.
    pub fn goal_deg(&self) -> (f64, f64) {
        self.goal_deg
    }

    /// Cells per joint.
    pub fn resolution(&self) -> usize {
        self.resolution
    }

    /// The playback position along the path (0 to 1).
    pub fn time(&self) -> f64 {
        self.clock.t
    }

    /// Whether the motion is playing.
    pub fn is_playing(&self) -> bool {
        self.clock.is_playing()
    }

    /// The exercise seed.
    pub fn seed(&self) -> u64 {
        self.seed.get()
    }

    /// Replaces the obstacles (at most [`MAX_OBSTACLES`]).
    pub fn set_obstacles(&mut self, obstacles: Vec<Obstacle>) {
        self.obstacles = obstacles;
        self.obstacles.truncate(MAX_OBSTACLES);
        self.selected = None;
    }

    /// The C-space of the current scene (built on first use and when the obstacles, the lengths or
    /// `N` change).
    ///
    /// # Errors
    /// The core's reason when the scene is invalid.
    pub fn space(&mut self) -> Result<&CSpace, String> {
        self.ensure_built();
        match &self.built {
            Some(b) => Ok(&b.space),
            None => Err(self
                .build_error
                .clone()
                .unwrap_or_else(|| "no C-space".to_owned())),
        }
    }

    /// The plan between start and goal: `Ok(None)` when no path exists.
    ///
    /// # Errors
    /// Why planning was impossible (start or goal in collision, invalid scene).
    pub fn plan(&mut self) -> Result<Option<CSpacePath>, String> {
        self.ensure_planned();
        match &self.planned {
            Some(p) => p.result.clone().map_err(|e| e.to_string()),
            None => Err(self
                .build_error
                .clone()
                .unwrap_or_else(|| "no C-space".to_owned())),
        }
    }

    pub(super) fn ensure_built(&mut self) {
        let key = (self.obstacles.clone(), self.lengths, self.resolution);
        if self.built.as_ref().is_some_and(|b| b.key == key) {
            return;
        }
        self.built = None;
        self.planned = None;
        match CSpace::new(self.lengths, self.resolution, self.obstacles.clone()) {
            Ok(space) => {
                let colors = c_obstacle_colors(&space);
                let version = self.next_version;
                self.next_version += 1;
                self.build_error = None;
                self.built = Some(Built {
                    key,
                    space,
                    colors,
                    version,
                });
            }
            Err(e) => self.build_error = Some(e.to_string()),
        }
    }

    pub(super) fn ensure_planned(&mut self) {
        self.ensure_built();
        let Some(built) = &self.built else {
            self.planned = None;
            return;
        };
        let key = (built.version, self.start_deg, self.goal_deg, self.algorithm);
        if self.planned.as_ref().is_some_and(|p| p.key == key) {
            return;
        }
        let result = built.space.plan(
            rad(self.start_deg),
            rad(self.goal_deg),
            Connectivity::EightNoCornerCut,
            algorithm(self.algorithm),
        );
        self.planned = Some(Planned { key, result });
    }

    pub(super) fn current_path(&self) -> Option<&CSpacePath> {
        match &self.planned {
            Some(Planned {
                result: Ok(Some(p)),
                ..
            }) => Some(p),
            _ => None,
        }
    }

    /// The configuration (radians, unwrapped between cells) a fraction `t` along the path.
    fn path_at(path: &CSpacePath, t: f64) -> (f64, f64) {
        let n = path.angles.len();
        if n == 0 {
            return (0.0, 0.0);
        }
        #[expect(clippy::cast_precision_loss, reason = "path lengths are small")]
        let s = t.clamp(0.0, 1.0) * (n - 1) as f64;
        #[expect(
            clippy::cast_possible_truncation,
            clippy::cast_sign_loss,
            reason = "s is within 0..n-1"
        )]
        let k = (s.floor() as usize).min(n - 1);
        #[expect(clippy::cast_precision_loss, reason = "path lengths are small")]
        let f = s - k as f64;
        let a = path.angles[k];
        let b = path.angles[(k + 1).min(n - 1)];
        (
            wrap_to_pi(a.0 + f * wrap_to_pi(b.0 - a.0)),
            wrap_to_pi(a.1 + f * wrap_to_pi(b.1 - a.1)),
        )
    }

    /// Sets `t` (clamped to 0 to 1; playing or not) and poses the arm there on the path.
    pub(super) fn set_t(&mut self, t: f64) {
        self.clock.t = t.clamp(0.0, 1.0);
        if let Some(path) = self.current_path() {
            let q = Self::path_at(path, self.clock.t);
            self.q_deg = deg_wrapped(q);
        }
    }

    /// Moves the playback to `t` (0 to 1) along the path, posing the arm there.
    pub fn set_time(&mut self, t: f64) {
        self.ensure_planned();
        if t.is_finite() {
            self.set_t(t);
        }
    }

    /// Presses Play (from the start if the motion had ended) or Pause.
    pub fn toggle_play(&mut self) {
        if self.clock.is_playing() {
            self.clock.pause();
        } else if self.current_path().is_some() {
            if self.clock.t >= 1.0 {
                self.set_t(0.0);
            }
            self.clock.play();
        }
    }

    /// How long the whole motion takes: 0.02 s a path cell, at least [`MIN_PLAY_SECS`].
    pub(super) fn play_secs(&self) -> f64 {
        #[expect(clippy::cast_precision_loss, reason = "path lengths are small")]
        self.current_path().map_or(MIN_PLAY_SECS, |p| {
            (0.02 * p.angles.len() as f64).max(MIN_PLAY_SECS)
        })
    }

    pub(super) fn add_circle(&mut self) {
        if self.obstacles.len() >= MAX_OBSTACLES {
            return;
        }
        let spots = [
            (1.3, -0.6),
            (-1.2, 0.8),
            (0.2, 1.6),
            (0.0, -1.6),
            (1.6, 1.2),
            (-1.6, -0.4),
            (-0.8, 1.6),
            (1.0, -1.5),
        ];
        let center = spots[self.obstacles.len() % spots.len()];
        self.obstacles.push(Obstacle::Circle {
            center,
            radius: 0.25,
        });
        self.selected = Some(self.obstacles.len() - 1);
    }

    pub(super) fn remove_obstacle(&mut self) {
        let k = self
            .selected
            .filter(|&k| k < self.obstacles.len())
            .or(self.obstacles.len().checked_sub(1));
        if let Some(k) = k {
            self.obstacles.remove(k);
        }
        self.selected = None;
    }

    /// Moves obstacle `k` by `(dx, dy)`, keeping it within `±COORD_LIMIT`.
    pub fn move_obstacle(&mut self, k: usize, dx: f64, dy: f64) {
        let Some(o) = self.obstacles.get_mut(k) else {
            return;
        };
        let (dx, dy) = (
            if dx.is_finite() { dx } else { 0.0 },
            if dy.is_finite() { dy } else { 0.0 },
        );
        let points: Vec<(f64, f64)> = match o {
            Obstacle::Circle { center, .. } => vec![*center],
            Obstacle::Polygon(v) => v.clone(),
        };
        let clamp_d = |d: f64, values: &mut dyn Iterator<Item = f64>| {
            let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(v), b.max(v))
            });
            d.clamp(-COORD_LIMIT - lo, COORD_LIMIT - hi)
        };
        let dx = clamp_d(dx, &mut points.iter().map(|p| p.0));
        let dy = clamp_d(dy, &mut points.iter().map(|p| p.1));
        match o {
            Obstacle::Circle { center, .. } => {
                center.0 += dx;
                center.1 += dy;
            }
            Obstacle::Polygon(v) => {
                for p in v.iter_mut() {
                    p.0 += dx;
                    p.1 += dy;
                }
            }
        }
    }

    pub(super) fn reach(&self) -> f64 {
        self.lengths[0] + self.lengths[1]
    }
}
