//! The URL state: the bodies of `to_query` / `apply_query` (`query_pairs` / `read_query`), the
//! graph's link form (`nodes=`, `edges=`: [`Model::encode_nodes`], [`decode_nodes`], …) and its
//! readers.

use crate::Lesson as _;
use crate::lessons::graph_search::parse_alg;
use crate::url_state::{ParamIssue, Query, format_number, read_param};

use super::model::{Edge, Model, Node, Preset, round1};
use super::scene::home_of;
use super::{
    DEFAULT_ALG, DEFAULT_STEP, DiscretePlanning, MAX_COORD, MAX_COST, MAX_EDGES, MAX_NODES,
    MAX_STEP,
};

impl Model {
    /// `"A:1,3;B:3,5"`.
    pub fn encode_nodes(&self) -> String {
        self.nodes
            .iter()
            .map(|n| {
                format!(
                    "{}:{},{}",
                    n.name,
                    format_number(n.pos.0, 1),
                    format_number(n.pos.1, 1)
                )
            })
            .collect::<Vec<_>>()
            .join(";")
    }

    /// `"0>1:3;0>2:2.5"` (node numbers).
    pub fn encode_edges(&self) -> String {
        self.edges
            .iter()
            .map(|e| format!("{}>{}:{}", e.from, e.to, format_number(e.cost, 1)))
            .collect::<Vec<_>>()
            .join(";")
    }
}

fn valid_name(name: &str) -> bool {
    (1..=3).contains(&name.len()) && name.chars().all(|c| c.is_ascii_alphanumeric())
}

/// Reads the `nodes=` value.
///
/// # Errors
/// A reason: a bad entry, a repeated name, too many nodes.
pub fn decode_nodes(text: &str) -> Result<Vec<Node>, String> {
    let parts: Vec<&str> = text.split(';').filter(|p| !p.trim().is_empty()).collect();
    if parts.is_empty() {
        return Err("the graph needs at least one node (name:x,y)".to_owned());
    }
    if parts.len() > MAX_NODES {
        return Err(format!("at most {MAX_NODES} nodes, got {}", parts.len()));
    }
    let mut nodes: Vec<Node> = Vec::new();
    for (i, p) in parts.iter().enumerate() {
        let (name, xy) = p
            .split_once(':')
            .ok_or_else(|| format!("node {}: write name:x,y", i + 1))?;
        let name = name.trim();
        if !valid_name(name) {
            return Err(format!(
                "node {}: a name is 1 to 3 letters or digits, got {name:?}",
                i + 1
            ));
        }
        if nodes.iter().any(|n| n.name == name) {
            return Err(format!("the node name {name} is used twice"));
        }
        let v = crate::url_state::parse_list(xy, 2, 0.0..=MAX_COORD)
            .map_err(|e| format!("node {name} position: {e}"))?;
        nodes.push(Node {
            name: name.to_owned(),
            pos: (round1(v[0]), round1(v[1])),
        });
    }
    Ok(nodes)
}

/// Reads the `edges=` value for a graph of `n` nodes.
///
/// # Errors
/// A reason: a bad entry, an unknown node number, a bad cost, too many edges.
pub fn decode_edges(text: &str, n: usize) -> Result<Vec<Edge>, String> {
    let parts: Vec<&str> = text.split(';').filter(|p| !p.trim().is_empty()).collect();
    if parts.len() > MAX_EDGES {
        return Err(format!("at most {MAX_EDGES} edges, got {}", parts.len()));
    }
    let mut edges = Vec::new();
    for (i, p) in parts.iter().enumerate() {
        let bad = || format!("edge {}: write from>to:cost with node numbers", i + 1);
        let (ends, cost) = p.split_once(':').ok_or_else(bad)?;
        let (a, b) = ends.split_once('>').ok_or_else(bad)?;
        let (Ok(from), Ok(to)) = (a.trim().parse::<usize>(), b.trim().parse::<usize>()) else {
            return Err(bad());
        };
        if from >= n || to >= n {
            return Err(format!(
                "edge {}: node numbers go from 0 to {}",
                i + 1,
                n.saturating_sub(1)
            ));
        }
        let cost = crate::url_state::parse_number(cost, 0.0..=MAX_COST)
            .map_err(|e| format!("edge {} cost: {e}", i + 1))?;
        edges.push(Edge {
            from,
            to,
            cost: round1(cost),
        });
    }
    Ok(edges)
}

impl DiscretePlanning {
    /// The body of `to_query`: the parameters that differ from a first visit, in [`KEYS`](super::KEYS) order.
    pub(super) fn query_pairs(&self) -> Vec<(String, String)> {
        let mut out = Vec::new();
        match self.preset {
            Some(Preset::Notes) => {}
            Some(p) => out.push(("preset".to_owned(), p.key().to_owned())),
            None => {
                out.push(("nodes".to_owned(), self.model.encode_nodes()));
                out.push(("edges".to_owned(), self.model.encode_edges()));
            }
        }
        if self.start != 0 {
            out.push((
                "start".to_owned(),
                self.model.nodes[self.start].name.clone(),
            ));
        }
        let n = self.model.nodes.len();
        let default_goals: Vec<bool> = (0..n).map(|i| i + 1 == n).collect();
        if self.goals != default_goals {
            let names: Vec<&str> = (0..n)
                .filter(|&i| self.goals[i])
                .map(|i| self.model.nodes[i].name.as_str())
                .collect();
            let v = if names.is_empty() {
                "none".to_owned()
            } else {
                names.join(",")
            };
            out.push(("goals".to_owned(), v));
        }
        if self.kind != DEFAULT_ALG {
            out.push(("alg".to_owned(), self.kind.key().to_owned()));
        }
        if self.playback.position != DEFAULT_STEP {
            out.push(("step".to_owned(), self.playback.position.to_string()));
        }
        self.seed.push_param(&mut out);
        out
    }

    /// The body of `apply_query`: a first visit with the parameters of `query` applied, and why
    /// any was ignored.
    pub(super) fn read_query(&mut self, query: &Query) -> Vec<ParamIssue> {
        self.reset();
        let mut issues = Vec::new();
        if let Some(p) = read_param(query, "preset", &mut issues, |v| {
            Preset::ALL
                .into_iter()
                .find(|p| p.key() == v)
                .ok_or_else(|| "the preset must be one of notes, trap, unreachable".to_owned())
        }) {
            self.load_preset(p);
            self.playback.position = DEFAULT_STEP;
        }
        if let Some(nodes) = read_param(query, "nodes", &mut issues, decode_nodes) {
            let n = nodes.len();
            let edges = read_param(query, "edges", &mut issues, |v| decode_edges(v, n));
            if query.get("preset").is_some() {
                issues.push(ParamIssue::new(
                    "nodes",
                    query.get("nodes").unwrap_or(""),
                    "ignored: the link already names a preset (give a preset or nodes and edges)",
                ));
            } else {
                self.model = Model {
                    nodes,
                    edges: edges.unwrap_or_default(),
                };
                self.preset = None;
                self.default_markers();
                self.camera = home_of(&self.model);
            }
        } else if let Some(v) = query.get("edges") {
            issues.push(ParamIssue::new(
                "edges",
                v,
                "ignored: edges need a nodes= list to refer to",
            ));
        }
        let names: Vec<String> = self.model.nodes.iter().map(|n| n.name.clone()).collect();
        let find = |v: &str| {
            names
                .iter()
                .position(|n| n == v.trim())
                .ok_or_else(|| format!("there is no node named {:?}", v.trim()))
        };
        if let Some(s) = read_param(query, "start", &mut issues, find) {
            self.start = s;
        }
        if let Some(g) = read_param(query, "goals", &mut issues, |v| {
            let mut goals = vec![false; names.len()];
            if v.trim() != "none" {
                for part in v.split(',') {
                    goals[find(part)?] = true;
                }
            }
            Ok(goals)
        }) {
            self.goals = g;
        }
        if let Some(k) = read_param(query, "alg", &mut issues, |v| parse_alg(v, "the algorithm")) {
            self.kind = k;
        }
        if let Some(s) = read_param(query, "step", &mut issues, |v| {
            v.trim()
                .parse::<usize>()
                .ok()
                .filter(|s| *s <= MAX_STEP)
                .ok_or_else(|| format!("the step must be a whole number from 0 to {MAX_STEP}"))
        }) {
            self.playback.position = s;
        }
        self.seed.read_param(query, &mut issues);
        // A step past the end shows the end.
        let total = self.replay().total;
        self.playback.clamp(total);
        issues
    }
}
