//! The URL state: the bodies of `to_query` / `apply_query` ([`GraphSearch::query_pairs`] and
//! [`GraphSearch::read_query`]), the grid's link form ([`encode_grid`] / [`decode_grid`]) and the
//! readers of cells and generators.

use rbot_core::planning::Heuristic;
use rbot_core::planning::grid::{Connectivity, Grid};
use rbot_scene::Camera2d;
use rbot_scene::glam::Vec2;

use crate::Lesson as _;
use crate::url_state::{MAX_VALUE_LEN, ParamIssue, Query, format_number, parse_list, read_param};

use super::model::{AlgKind, CONNECTIVITIES, GenSpec, HEURISTICS, default_markers};
use super::{
    DEFAULT_GEN, DEFAULT_SPEED, DEFAULT_STEP, GraphSearch, MAX_GEN_SIDE, MAX_URL_SIDE,
    MIN_GEN_SIDE, SPEED_RANGE,
};

impl GenSpec {
    /// The generator as its URL parameter: `maze=seed,rows,cols` or
    /// `random=seed,rows,cols,fraction`.
    fn param(self) -> (String, String) {
        match self {
            Self::Maze { seed, rows, cols } => ("maze".to_owned(), format!("{seed},{rows},{cols}")),
            Self::Random {
                seed,
                rows,
                cols,
                percent,
            } => (
                "random".to_owned(),
                format!(
                    "{seed},{rows},{cols},{}",
                    format_number(f64::from(percent) / 100.0, 2)
                ),
            ),
        }
    }
}

/// The grid in the URL's compact form: rows joined by `_`, each row as runs `<count><cell>` (count
/// omitted when 1) with `.` free, `x` wall, `b`–`i` weights 2–9.
pub fn encode_grid(grid: &Grid) -> String {
    let mut out = String::new();
    for r in 0..grid.rows() {
        if r > 0 {
            out.push('_');
        }
        let mut c = 0;
        while c < grid.cols() {
            let ch = cell_char(grid.weight((r, c)));
            let mut n = 1;
            while c + n < grid.cols() && cell_char(grid.weight((r, c + n))) == ch {
                n += 1;
            }
            if n > 1 {
                out.push_str(&n.to_string());
            }
            out.push(ch);
            c += n;
        }
    }
    out
}

fn cell_char(w: Option<u8>) -> char {
    match w {
        None => 'x',
        Some(1) => '.',
        Some(w) => char::from(b'a' + w.clamp(2, 9) - 1),
    }
}

/// Reads [`encode_grid`]'s form (at most [`MAX_URL_SIDE`] rows and columns).
///
/// # Errors
/// The reason, naming the row.
pub fn decode_grid(text: &str) -> Result<Grid, String> {
    let rows: Vec<&str> = text.split('_').collect();
    if rows.len() > MAX_URL_SIDE {
        return Err(format!(
            "{} rows: a grid in the link has at most {MAX_URL_SIDE} rows",
            rows.len()
        ));
    }
    let mut plain = String::new();
    for (r, row) in rows.iter().enumerate() {
        let mut count = String::new();
        let mut len = 0usize;
        for ch in row.chars() {
            if ch.is_ascii_digit() {
                if count.len() >= 2 {
                    return Err(format!("row {r}: a run longer than {MAX_URL_SIDE} cells"));
                }
                count.push(ch);
                continue;
            }
            let cell = match ch {
                '.' => '.',
                'x' => '#',
                'b'..='i' => char::from(b'2' + (ch as u8 - b'b')),
                _ => {
                    return Err(format!(
                        "row {r}: {ch:?} is not a cell (use . free, x wall, b–i weight 2–9, a number before a cell repeats it)"
                    ));
                }
            };
            let n = if count.is_empty() {
                1
            } else {
                count.parse::<usize>().unwrap_or(0)
            };
            count.clear();
            if n == 0 {
                return Err(format!("row {r}: a run of 0 cells"));
            }
            len += n;
            if len > MAX_URL_SIDE {
                return Err(format!(
                    "row {r} is longer than {MAX_URL_SIDE} cells (larger grids go in the link as maze= or random=)"
                ));
            }
            plain.extend(std::iter::repeat_n(cell, n));
        }
        if !count.is_empty() {
            return Err(format!("row {r} ends with a count and no cell"));
        }
        plain.push('\n');
    }
    Grid::parse(&plain).map_err(|e| e.to_string())
}

/// Reads a policy's URL key (`alg=`, `cmp=`; also `discrete_planning`'s `alg=`); `what` names the
/// parameter in the reason ("the algorithm must be one of bfs, …").
pub(crate) fn parse_alg(v: &str, what: &str) -> Result<AlgKind, String> {
    AlgKind::ALL
        .into_iter()
        .find(|k| k.key() == v)
        .ok_or_else(|| {
            format!("{what} must be one of bfs, dfs, dijkstra, astar, wastar, greedy, bibfs")
        })
}

fn parse_cell(v: &str, grid: &Grid) -> Result<(usize, usize), String> {
    let x = parse_list(v, 2, 0.0..=4096.0)?;
    if x.iter().any(|v| v.fract() != 0.0) {
        return Err("a cell is two whole numbers row,col".to_owned());
    }
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "whole numbers in 0..=4096"
    )]
    let cell = (x[0] as usize, x[1] as usize);
    if !grid.contains(cell) {
        return Err(format!(
            "({}, {}) is outside the {} × {} grid",
            cell.0,
            cell.1,
            grid.rows(),
            grid.cols()
        ));
    }
    if !grid.is_free(cell) {
        return Err(format!(
            "({}, {}) is a wall; start and goal must be free cells",
            cell.0, cell.1
        ));
    }
    Ok(cell)
}

fn parse_gen(key: &str, v: &str) -> Result<GenSpec, String> {
    let random = key == "random";
    let n = if random { 4 } else { 3 };
    let x = parse_list(v, n, 0.0..=1e9)?;
    if x[..3].iter().any(|v| v.fract() != 0.0) {
        return Err("seed, rows and columns are whole numbers".to_owned());
    }
    #[expect(
        clippy::cast_possible_truncation,
        clippy::cast_sign_loss,
        reason = "whole numbers in 0..=1e9"
    )]
    let (seed, rows, cols) = (x[0] as u64, x[1] as usize, x[2] as usize);
    let side = MIN_GEN_SIDE..=MAX_GEN_SIDE;
    if !side.contains(&rows) || !side.contains(&cols) {
        return Err(format!(
            "rows and columns must be from {MIN_GEN_SIDE} to {MAX_GEN_SIDE}"
        ));
    }
    if random {
        if !(0.0..=0.9).contains(&x[3]) {
            return Err("the wall fraction must be from 0 to 0.9".to_owned());
        }
        #[expect(
            clippy::cast_possible_truncation,
            clippy::cast_sign_loss,
            reason = "in 0..=90"
        )]
        let percent = (x[3] * 100.0).round() as u8;
        Ok(GenSpec::Random {
            seed,
            rows,
            cols,
            percent,
        })
    } else {
        Ok(GenSpec::Maze { seed, rows, cols })
    }
}

impl GraphSearch {
    /// The body of `to_query`: the parameters that differ from a first visit, in [`KEYS`](super::KEYS) order.
    pub(super) fn query_pairs(&self) -> Vec<(String, String)> {
        let mut out = Vec::new();
        let text = self.edited.then(|| encode_grid(&self.grid));
        match text {
            Some(t)
                if t.len() <= MAX_VALUE_LEN
                    && self.grid.rows() <= MAX_URL_SIDE
                    && self.grid.cols() <= MAX_URL_SIDE =>
            {
                out.push(("grid".to_owned(), t));
            }
            _ => {
                if self.generator != DEFAULT_GEN {
                    out.push(self.generator.param());
                }
            }
        }
        let in_url = out.first().is_some_and(|(k, _)| k == "grid");
        // The grid the link reproduces: the current one, unless it was edited but is too large for
        // the link (then the generator's; generating is the expensive part, and this runs every
        // frame).
        let generated;
        let url_grid = if in_url || !self.edited {
            &self.grid
        } else {
            generated = self.generator.generate();
            &generated
        };
        let (default_start, default_goal) = default_markers(url_grid);
        for (key, cell, default) in [
            ("start", self.start, default_start),
            ("goal", self.goal, default_goal),
        ] {
            if cell != default && url_grid.is_free(cell) {
                out.push((key.to_owned(), format!("{},{}", cell.0, cell.1)));
            }
        }
        if self.kind != AlgKind::AStar {
            out.push(("alg".to_owned(), self.kind.key().to_owned()));
        }
        if self.heuristic != Heuristic::Manhattan {
            let key = HEURISTICS
                .iter()
                .find(|(h, _, _)| *h == self.heuristic)
                .map_or("manhattan", |(_, k, _)| k);
            out.push(("h".to_owned(), key.to_owned()));
        }
        if self.conn != Connectivity::Four {
            let key = CONNECTIVITIES
                .iter()
                .find(|(c, _, _)| *c == self.conn)
                .map_or("4", |(_, k, _)| k);
            out.push(("conn".to_owned(), key.to_owned()));
        }
        if self.compare {
            out.push(("cmp".to_owned(), self.kind2.key().to_owned()));
        }
        if self.playback.position != DEFAULT_STEP {
            out.push(("step".to_owned(), self.playback.position.to_string()));
        }
        if self.playback.speed.to_bits() != DEFAULT_SPEED.to_bits() {
            out.push(("speed".to_owned(), format_number(self.playback.speed, 0)));
        }
        if self.camera_moved {
            out.push((
                "view".to_owned(),
                format!(
                    "{},{},{}",
                    format_number(f64::from(self.camera.center.x), 3),
                    format_number(f64::from(self.camera.center.y), 3),
                    format_number(f64::from(self.camera.half_extent), 3)
                ),
            ));
        }
        self.seed.push_param(&mut out);
        out
    }

    /// The body of `apply_query`: a first visit with the parameters of `query` applied, and why
    /// any was ignored.
    #[expect(clippy::too_many_lines, reason = "one reader per URL key, in order")]
    pub(super) fn read_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        self.reset();
        let mut issues = Vec::new();
        let mut have_grid = false;
        if let Some(g) = read_param(query, "grid", &mut issues, decode_grid) {
            self.grid = g;
            self.edited = true;
            have_grid = true;
            self.generator = DEFAULT_GEN.with_size((
                self.grid.rows().max(MIN_GEN_SIDE),
                self.grid.cols().max(MIN_GEN_SIDE),
            ));
        }
        for key in ["maze", "random"] {
            let Some(v) = query.get(key) else { continue };
            if have_grid {
                issues.push(ParamIssue::new(
                    key,
                    v,
                    "ignored: the link already has a grid (give only one of grid, maze, random)",
                ));
                continue;
            }
            match parse_gen(key, v) {
                Ok(spec) => {
                    self.generator = spec;
                    self.grid = spec.generate();
                    have_grid = true;
                }
                Err(e) => issues.push(ParamIssue::new(key, v, e)),
            }
        }
        (self.start, self.goal) = default_markers(&self.grid);
        self.camera = self.home();
        let grid = &self.grid;
        if let Some(c) = read_param(query, "start", &mut issues, |v| parse_cell(v, grid)) {
            self.start = c;
        }
        if let Some(c) = read_param(query, "goal", &mut issues, |v| parse_cell(v, grid)) {
            self.goal = c;
        }
        if let Some(k) = read_param(query, "alg", &mut issues, |v| parse_alg(v, "the algorithm")) {
            self.kind = k;
        }
        if let Some(h) = read_param(query, "h", &mut issues, |v| {
            HEURISTICS
                .iter()
                .find(|(_, k, _)| *k == v)
                .map(|(h, _, _)| *h)
                .ok_or_else(|| {
                    "the heuristic must be one of manhattan, euclidean, octile, chebyshev, zero"
                        .to_owned()
                })
        }) {
            self.heuristic = h;
        }
        if let Some(c) = read_param(query, "conn", &mut issues, |v| {
            CONNECTIVITIES
                .iter()
                .find(|(_, k, _)| *k == v)
                .map(|(c, _, _)| *c)
                .ok_or_else(|| "the connectivity must be one of 4, 8nc, 8one, 8all".to_owned())
        }) {
            self.conn = c;
        }
        if let Some(k) = read_param(query, "cmp", &mut issues, |v| {
            parse_alg(v, "the second algorithm")
        }) {
            self.compare = true;
            self.kind2 = k;
        }
        if let Some(s) = read_param(query, "step", &mut issues, |v| {
            v.trim()
                .parse::<usize>()
                .ok()
                .filter(|s| *s <= 100_000_000)
                .ok_or_else(|| {
                    "the step must be a whole number from 0 (a step past the end shows the end)"
                        .to_owned()
                })
        }) {
            self.playback.position = s;
        }
        if let Some(s) = read_param(query, "speed", &mut issues, |v| {
            crate::url_state::parse_number(v, SPEED_RANGE)
                .map(f64::round)
                .map_err(|e| format!("events per second: {e}"))
        }) {
            self.playback.speed = s;
        }
        if let Some(v) = read_param(query, "view", &mut issues, |v| {
            parse_list(v, 3, -1e5..=1e5)
                .and_then(|x| {
                    if (0.01..=1e4).contains(&x[2]) {
                        Ok(x)
                    } else {
                        Err("the half extent (third number) must be from 0.01 to 10000".to_owned())
                    }
                })
                .map_err(|e| format!("view centre x, y and half extent: {e}"))
        }) {
            #[expect(clippy::cast_possible_truncation, reason = "view coordinates")]
            let cam = Camera2d::new(Vec2::new(v[0] as f32, v[1] as f32), v[2] as f32);
            self.camera = cam;
            self.camera_moved = true;
        }
        self.seed.read_param(query, &mut issues);
        self.changed();
        // A step past the end shows the end.
        self.total();
        issues
    }
}
