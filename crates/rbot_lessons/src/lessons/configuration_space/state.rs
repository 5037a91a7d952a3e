//! The URL state: the obstacle list as a parameter (`c:x,y,r` circles and `p:x1,y1,…` polygons,
//! `;`-separated, or `none`) and the bodies of `to_query` / `apply_query`.

use rbot_core::planning::cspace::{CSpace, CSpaceError, Obstacle};

use super::model::deg_wrapped;
use super::{
    ALGORITHMS, ANGLE_RANGE_DEG, COORD_LIMIT, ConfigurationSpace, LENGTH_RANGE, MAX_OBSTACLES,
    MAX_VERTICES, RADIUS_RANGE, RESOLUTIONS,
};
use crate::url_state::{
    ParamIssue, Query, format_list, format_number, parse_number, read_angles_deg, read_choice,
    read_list, read_number, read_param,
};

/// One obstacle as a URL item: `c:x,y,r` or `p:x1,y1,…`.
fn obstacle_to_param(o: &Obstacle) -> String {
    match o {
        Obstacle::Circle { center, radius } => {
            format!("c:{}", format_list([center.0, center.1, *radius], 3))
        }
        Obstacle::Polygon(v) => {
            format!("p:{}", format_list(v.iter().flat_map(|&(x, y)| [x, y]), 3))
        }
    }
}

/// Writes the obstacle list for the URL (`none` when empty).
pub fn obstacles_to_param(obstacles: &[Obstacle]) -> String {
    if obstacles.is_empty() {
        return "none".to_owned();
    }
    obstacles
        .iter()
        .map(obstacle_to_param)
        .collect::<Vec<_>>()
        .join(";")
}

/// Reads an obstacle list written by [`obstacles_to_param`].
///
/// # Errors
/// Which item is wrong and why (unknown kind, bad numbers, too many, not convex).
pub fn obstacles_from_param(value: &str) -> Result<Vec<Obstacle>, String> {
    let value = value.trim();
    if value == "none" {
        return Ok(Vec::new());
    }
    let items: Vec<&str> = value.split(';').collect();
    if items.len() > MAX_OBSTACLES {
        return Err(format!("at most {MAX_OBSTACLES} obstacles"));
    }
    let coord = -COORD_LIMIT..=COORD_LIMIT;
    let mut out = Vec::with_capacity(items.len());
    for (k, item) in items.iter().enumerate() {
        let n = k + 1;
        let (kind, numbers) = item
            .split_once(':')
            .ok_or_else(|| format!("obstacle {n}: write c:x,y,r or p:x1,y1,x2,y2,…"))?;
        let parts: Vec<&str> = numbers.split(',').collect();
        match kind.trim() {
            "c" => {
                if parts.len() != 3 {
                    return Err(format!("obstacle {n}: a circle is c:x,y,r"));
                }
                let x = parse_number(parts[0], coord.clone())
                    .map_err(|e| format!("obstacle {n}: {e}"))?;
                let y = parse_number(parts[1], coord.clone())
                    .map_err(|e| format!("obstacle {n}: {e}"))?;
                let r = parse_number(parts[2], RADIUS_RANGE)
                    .map_err(|e| format!("obstacle {n}, radius: {e}"))?;
                out.push(Obstacle::Circle {
                    center: (x, y),
                    radius: r,
                });
            }
            "p" => {
                if !parts.len().is_multiple_of(2)
                    || parts.len() < 6
                    || parts.len() > 2 * MAX_VERTICES
                {
                    return Err(format!(
                        "obstacle {n}: a polygon has 3 to {MAX_VERTICES} vertices x,y"
                    ));
                }
                let mut v = Vec::with_capacity(parts.len() / 2);
                for pair in parts.chunks(2) {
                    let x = parse_number(pair[0], coord.clone())
                        .map_err(|e| format!("obstacle {n}: {e}"))?;
                    let y = parse_number(pair[1], coord.clone())
                        .map_err(|e| format!("obstacle {n}: {e}"))?;
                    v.push((x, y));
                }
                out.push(Obstacle::Polygon(v));
            }
            _ => {
                return Err(format!(
                    "obstacle {n}: the kind must be c (circle) or p (polygon)"
                ));
            }
        }
    }
    // The core validates the shapes (convexity, winding).
    CSpace::new([1.0, 1.0], 2, out.clone()).map_err(|e| match e {
        CSpaceError::BadObstacle { index, reason } => format!("obstacle {}: {reason}", index + 1),
        other => other.to_string(),
    })?;
    Ok(out)
}

impl ConfigurationSpace {
    /// The URL state, in `query_keys` order, leaving out what equals the default.
    pub(super) fn query_pairs(&self) -> Vec<(String, String)> {
        let d = Self::default();
        let mut out = Vec::new();
        let obs = obstacles_to_param(&self.obstacles);
        if obs != obstacles_to_param(&d.obstacles) {
            out.push(("obs".to_owned(), obs));
        }
        let push_list =
            |out: &mut Vec<(String, String)>, key: &str, v: &[f64], dv: &[f64], dec: usize| {
                // −180° and 180° are one angle, read back as 180°.
                let text = |v: &[f64]| {
                    v.iter()
                        .map(|&x| match format_number(x, dec).as_str() {
                            "-180" => "180".to_owned(),
                            s => s.to_owned(),
                        })
                        .collect::<Vec<_>>()
                        .join(",")
                };
                let s = text(v);
                if s != text(dv) {
                    out.push((key.to_owned(), s));
                }
            };
        push_list(&mut out, "l", &self.lengths, &d.lengths, 3);
        push_list(
            &mut out,
            "n",
            &[f64::from(u32::try_from(self.resolution).unwrap_or(128))],
            &[128.0],
            0,
        );
        push_list(
            &mut out,
            "start",
            &[self.start_deg.0, self.start_deg.1],
            &[d.start_deg.0, d.start_deg.1],
            3,
        );
        push_list(
            &mut out,
            "goal",
            &[self.goal_deg.0, self.goal_deg.1],
            &[d.goal_deg.0, d.goal_deg.1],
            3,
        );
        if self.algorithm != d.algorithm {
            out.push(("alg".to_owned(), ALGORITHMS[self.algorithm].0.to_owned()));
        }
        push_list(
            &mut out,
            "q",
            &[self.q_deg.0, self.q_deg.1],
            &[d.q_deg.0, d.q_deg.1],
            3,
        );
        let t = format_number(self.clock.t, 4);
        if t != "0" {
            out.push(("t".to_owned(), t));
        }
        self.seed.push_param(&mut out);
        out
    }

    /// Applies a URL state to a reset lesson; what cannot be read is reported and left at its
    /// default.
    pub(super) fn read_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        let mut issues = Vec::new();
        if let Some(o) = read_param(query, "obs", &mut issues, obstacles_from_param) {
            self.obstacles = o;
        }
        if let Some(l) = read_list(query, "l", 2, LENGTH_RANGE, "link lengths (m)", &mut issues) {
            self.lengths = [l[0], l[1]];
        }
        if let Some(v) = query.get("n") {
            match v.trim().parse::<usize>() {
                Ok(n) if RESOLUTIONS.contains(&n) => self.resolution = n,
                _ => issues.push(ParamIssue::new("n", v, "N must be 64, 128 or 256")),
            }
        }
        let read_q = |key: &str, what: &str, issues: &mut Vec<ParamIssue>| {
            read_angles_deg(query, key, 2, ANGLE_RANGE_DEG, what, issues)
                .map(|v| deg_wrapped((v[0], v[1])))
        };
        if let Some(q) = read_q("start", "start θ1, θ2 (degrees)", &mut issues) {
            self.start_deg = q;
        }
        if let Some(q) = read_q("goal", "goal θ1, θ2 (degrees)", &mut issues) {
            self.goal_deg = q;
        }
        let algorithms: Vec<(&str, usize)> = ALGORITHMS
            .iter()
            .enumerate()
            .map(|(k, &(slug, _))| (slug, k))
            .collect();
        if let Some(k) = read_choice(query, "alg", &algorithms, &mut issues) {
            self.algorithm = k;
        }
        if let Some(q) = read_q("q", "θ1, θ2 (degrees)", &mut issues) {
            self.q_deg = q;
        }
        read_number(
            query,
            "t",
            0.0..=1.0,
            "t along the path",
            &mut self.clock.t,
            &mut issues,
        );
        self.seed.read_param(query, &mut issues);
        issues
    }
}
