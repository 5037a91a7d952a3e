//! Shared checks of the planning module, with reference implementations written independently of
//! it: the moves of a grid cell spelled out case by case, a flood fill, a breadth-first step count
//! and Bellman–Ford.

use std::collections::{HashSet, VecDeque};

use rbot_core::planning::grid::{self, Connectivity, Grid};
use rbot_core::planning::{Algorithm, Heuristic, Outcome, Problem, Search, SearchEvent, Status};

use super::SplitMix64;

/// Tolerance on path costs (sums of at most a few hundred terms of order 10).
pub const COST_TOL: f64 = 1e-9;

/// A random small grid: `rows × cols` in 1–`max_side`, walls with probability 0–0.45, and (if
/// `weighted`) random weights 1–9 on a third of the free cells; start and goal made free.
pub fn random_case(
    rng: &mut SplitMix64,
    max_side: usize,
    weighted: bool,
) -> (Grid, (usize, usize), (usize, usize)) {
    let rows = rng.int(1, max_side);
    let cols = rng.int(1, max_side);
    let mut g = Grid::random(rows, cols, rng.uniform(0.0, 0.45), rng.next_u64());
    if weighted {
        for r in 0..rows {
            for c in 0..cols {
                if g.is_free((r, c)) && rng.uniform(0.0, 1.0) < 0.33 {
                    let w = u8::try_from(rng.int(1, 9)).expect("a digit");
                    g.set((r, c), Some(w));
                }
            }
        }
    }
    let start = (rng.int(0, rows - 1), rng.int(0, cols - 1));
    let goal = (rng.int(0, rows - 1), rng.int(0, cols - 1));
    for cell in [start, goal] {
        if !g.is_free(cell) {
            g.set(cell, Some(1));
        }
    }
    (g, start, goal)
}

/// The moves from `cell`, written out from the definition (not from the module's code).
pub fn reference_moves(
    g: &Grid,
    (r, c): (usize, usize),
    conn: Connectivity,
) -> Vec<((usize, usize), f64)> {
    let mut out = Vec::new();
    let free = |r: isize, c: isize| {
        r >= 0
            && c >= 0
            && g.is_free((
                usize::try_from(r).unwrap_or(0),
                usize::try_from(c).unwrap_or(0),
            ))
    };
    let (ri, ci) = (
        isize::try_from(r).expect("small"),
        isize::try_from(c).expect("small"),
    );
    for dr in -1isize..=1 {
        for dc in -1isize..=1 {
            if (dr, dc) == (0, 0) || !free(ri + dr, ci + dc) {
                continue;
            }
            let diagonal = dr != 0 && dc != 0;
            if diagonal {
                let (a, b) = (free(ri + dr, ci), free(ri, ci + dc));
                let ok = match conn {
                    Connectivity::Four => false,
                    Connectivity::EightNoCornerCut => a && b,
                    Connectivity::EightAtMostOneObstacle => a || b,
                    Connectivity::EightAlways => true,
                };
                if !ok {
                    continue;
                }
            }
            let target = (
                usize::try_from(ri + dr).expect("inside"),
                usize::try_from(ci + dc).expect("inside"),
            );
            let step = if diagonal { 2f64.sqrt() } else { 1.0 };
            let w = f64::from(g.weight(target).expect("free"));
            out.push((target, step * w));
        }
    }
    out
}

/// Steps from `start` to every cell (`usize::MAX` if unreachable), by a plain BFS.
pub fn bfs_steps(g: &Grid, start: (usize, usize), conn: Connectivity) -> Vec<usize> {
    let mut steps = vec![usize::MAX; g.len()];
    steps[g.index(start)] = 0;
    let mut q = VecDeque::from([start]);
    while let Some(x) = q.pop_front() {
        let s = steps[g.index(x)];
        for (y, _) in reference_moves(g, x, conn) {
            if steps[g.index(y)] == usize::MAX {
                steps[g.index(y)] = s + 1;
                q.push_back(y);
            }
        }
    }
    steps
}

/// Minimum costs from `start` by Bellman–Ford (|V| − 1 rounds of relaxing every move).
pub fn bellman_ford(g: &Grid, start: (usize, usize), conn: Connectivity) -> Vec<f64> {
    let mut d = vec![f64::INFINITY; g.len()];
    d[g.index(start)] = 0.0;
    let edges: Vec<(usize, usize, f64)> = (0..g.len())
        .filter(|&i| g.is_free(g.cell(i)))
        .flat_map(|i| {
            reference_moves(g, g.cell(i), conn)
                .into_iter()
                .map(move |(y, w)| (i, g.index(y), w))
        })
        .collect();
    for _ in 1..g.len().max(2) {
        let mut changed = false;
        for &(a, b, w) in &edges {
            if d[a] + w < d[b] {
                d[b] = d[a] + w;
                changed = true;
            }
        }
        if !changed {
            break;
        }
    }
    d
}

/// The heuristics admissible on `conn` (see the grid module's documentation).
pub fn admissible(conn: Connectivity) -> Vec<Heuristic> {
    let mut h = vec![
        Heuristic::Zero,
        Heuristic::Euclidean,
        Heuristic::Octile,
        Heuristic::Chebyshev,
    ];
    if conn == Connectivity::Four {
        h.push(Heuristic::Manhattan);
    }
    h
}

/// Every algorithm to test on `conn`, with each admissible heuristic and the inadmissible Manhattan.
pub fn algorithms(conn: Connectivity) -> Vec<Algorithm> {
    let mut all = vec![
        Algorithm::BreadthFirst,
        Algorithm::DepthFirst,
        Algorithm::Dijkstra,
        Algorithm::BidirectionalBreadthFirst,
    ];
    for h in admissible(conn) {
        all.push(Algorithm::AStar(h));
    }
    for h in [Heuristic::Octile, Heuristic::Manhattan] {
        all.push(Algorithm::WeightedAStar(h, 1.5));
        all.push(Algorithm::GreedyBestFirst(h));
    }
    all
}

/// A path is found exactly when the goal is reachable; a found path is valid (consecutive cells
/// are moves, its cost is their sum); the optimal policies return the Bellman–Ford cost and the
/// breadth-first ones the fewest steps.
pub fn check_path(
    g: &Grid,
    start: (usize, usize),
    goal: (usize, usize),
    conn: Connectivity,
    alg: Algorithm,
) -> Result<(), String> {
    let steps = bfs_steps(g, start, conn);
    let reachable = steps[g.index(goal)] != usize::MAX;
    let path = grid::shortest_path(g, start, goal, conn, alg);
    let Some(path) = path else {
        return if reachable {
            Err(format!(
                "{alg:?} {conn:?}: no path but the goal is reachable"
            ))
        } else {
            Ok(())
        };
    };
    if !reachable {
        return Err(format!("{alg:?}: a path to an unreachable goal"));
    }
    if path.cells.first() != Some(&start) || path.cells.last() != Some(&goal) {
        return Err(format!("{alg:?}: path does not join start and goal"));
    }
    let mut cost = 0.0;
    for w in path.cells.windows(2) {
        let Some((_, c)) = reference_moves(g, w[0], conn)
            .into_iter()
            .find(|(y, _)| *y == w[1])
        else {
            return Err(format!(
                "{alg:?} {conn:?}: {:?} → {:?} is not a move",
                w[0], w[1]
            ));
        };
        cost += c;
    }
    if (cost - path.cost).abs() > COST_TOL {
        return Err(format!(
            "{alg:?}: cost {} but moves sum to {cost}",
            path.cost
        ));
    }
    let optimal_cost = alg.is_cost_optimal()
        && alg
            .heuristic()
            .is_none_or(|h| admissible(conn).contains(&h));
    if optimal_cost {
        let best = bellman_ford(g, start, conn)[g.index(goal)];
        if (path.cost - best).abs() > COST_TOL {
            return Err(format!(
                "{alg:?} {conn:?}: cost {} but Bellman–Ford gives {best}\n{g}",
                path.cost
            ));
        }
    }
    if matches!(
        alg,
        Algorithm::BreadthFirst | Algorithm::BidirectionalBreadthFirst
    ) && path.cells.len() - 1 != steps[g.index(goal)]
    {
        return Err(format!(
            "{alg:?} {conn:?}: {} steps but the fewest is {}\n{g}",
            path.cells.len() - 1,
            steps[g.index(goal)]
        ));
    }
    Ok(())
}

/// Steps a search event by event and checks after every event that the statuses agree with the
/// queue and the expansions; then that stepping gave the same outcome and plan as running, and
/// that an unreachable goal ends with every reachable state dead.
#[allow(
    clippy::too_many_lines,
    reason = "one walk through the events with every invariant checked in place"
)]
pub fn check_stepping<P: Problem>(problem: &P, alg: Algorithm) -> Result<(), String> {
    let n = problem.state_count();
    let bidirectional = matches!(alg, Algorithm::BidirectionalBreadthFirst);
    let mut search = Search::new(problem, alg);
    let mut expanded = HashSet::new();
    let mut last_expanded = None;
    let mut done = None;
    let mut events = 0usize;
    while let Some(e) = search.next() {
        events += 1;
        if events > 50 * n + 100 {
            return Err(format!("{alg:?}: more than {events} events"));
        }
        match e {
            SearchEvent::Expanded { state } => {
                expanded.insert(state);
                last_expanded = Some(state);
            }
            SearchEvent::Discovered { parent, .. } => {
                if Some(parent) != last_expanded {
                    return Err(format!(
                        "{alg:?}: discovered from {parent}, not the expanded state"
                    ));
                }
            }
            SearchEvent::Relaxed {
                state,
                old_g,
                new_g,
            } => {
                if new_g >= old_g {
                    return Err(format!("{alg:?}: relaxed from {old_g} to {new_g}"));
                }
                // A dead state reached more cheaply is reopened (weighted A*).
                expanded.remove(&state);
            }
            SearchEvent::AlreadyVisited { .. } => {}
            SearchEvent::Done(outcome) => done = Some(outcome),
        }
        if done.is_some() {
            if search.next().is_some() {
                return Err(format!("{alg:?}: an event after Done"));
            }
            break;
        }
        let queue = search.queue();
        let in_queue: HashSet<usize> = queue.iter().copied().collect();
        if !bidirectional && in_queue.len() != queue.len() {
            return Err(format!("{alg:?}: a state twice in the queue {queue:?}"));
        }
        for x in 0..n {
            let s = search.status(x);
            if (s == Status::Dead) != expanded.contains(&x) {
                return Err(format!(
                    "{alg:?}: state {x} is {s:?}, expanded: {}",
                    expanded.contains(&x)
                ));
            }
            if bidirectional {
                if in_queue.contains(&x) && s == Status::Unvisited {
                    return Err(format!("{alg:?}: unvisited state {x} in the queue"));
                }
                continue;
            }
            if (s == Status::Alive) != in_queue.contains(&x) {
                return Err(format!(
                    "{alg:?}: state {x} is {s:?}, in queue: {}",
                    in_queue.contains(&x)
                ));
            }
            if s != Status::Unvisited {
                match search.parent(x) {
                    None if x != problem.initial() => {
                        return Err(format!("{alg:?}: visited state {x} has no parent"));
                    }
                    // Under weighted A* a parent may have been reopened since.
                    Some(p)
                        if search.status(p) != Status::Dead
                            && !(matches!(alg, Algorithm::WeightedAStar(..))
                                && search.status(p) == Status::Alive) =>
                    {
                        return Err(format!("{alg:?}: parent {p} of {x} is not dead"));
                    }
                    _ => {}
                }
            }
        }
        let ordered = !matches!(
            alg,
            Algorithm::BreadthFirst | Algorithm::DepthFirst | Algorithm::BidirectionalBreadthFirst
        );
        if ordered {
            let f: Vec<f64> = queue.iter().map(|&x| search.f(x)).collect();
            if f.windows(2).any(|w| w[0] > w[1]) {
                return Err(format!("{alg:?}: queue not ordered by f: {f:?}"));
            }
        }
    }
    let Some(stepped) = done else {
        return Err(format!("{alg:?}: no Done event"));
    };
    let stepped_plan = search.plan();
    let stepped_expansions = search.expansions();
    let mut run = Search::new(problem, alg);
    let ran = run.run();
    if ran != stepped || run.plan() != stepped_plan || run.expansions() != stepped_expansions {
        return Err(format!(
            "{alg:?}: stepping gave {stepped:?} after {stepped_expansions} expansions, running {ran:?} after {}",
            run.expansions()
        ));
    }
    if ran == Outcome::NotFound && !bidirectional {
        for x in 0..n {
            if search.status(x) == Status::Alive {
                return Err(format!("{alg:?}: state {x} still alive after failing"));
            }
        }
    }
    Ok(())
}

/// [`check_stepping`] on a grid case, plus: after failure every state reachable from the start is dead.
pub fn check_grid_stepping(
    g: &Grid,
    start: (usize, usize),
    goal: (usize, usize),
    conn: Connectivity,
    alg: Algorithm,
) -> Result<(), String> {
    let problem = g
        .problem(start, goal, conn)
        .map_err(|e| format!("bad case: {e}"))?;
    check_stepping(&problem, alg)?;
    let mut search = Search::new(&problem, alg);
    if search.run() == Outcome::NotFound && !matches!(alg, Algorithm::BidirectionalBreadthFirst) {
        let steps = bfs_steps(g, start, conn);
        for (i, s) in steps.iter().enumerate() {
            if *s != usize::MAX && search.status(i) != Status::Dead {
                return Err(format!(
                    "{alg:?}: reachable cell {:?} not dead after failing",
                    g.cell(i)
                ));
            }
        }
    }
    Ok(())
}

/// A maze is perfect: its free cells are connected (4-connected) and form a tree (free cells =
/// 4-connected adjacencies + 1), rooms `(odd, odd)` are all free.
pub fn check_maze(m: &Grid) -> Result<(), String> {
    let free: Vec<usize> = (0..m.len()).filter(|&i| m.is_free(m.cell(i))).collect();
    let Some(&first) = free.first() else {
        return Err("no free cell".to_owned());
    };
    let steps = bfs_steps(m, m.cell(first), Connectivity::Four);
    if free.iter().any(|&i| steps[i] == usize::MAX) {
        return Err(format!("a free cell is not reachable\n{m}"));
    }
    let edges: usize = free
        .iter()
        .map(|&i| reference_moves(m, m.cell(i), Connectivity::Four).len())
        .sum::<usize>()
        / 2;
    if m.rows() >= 3 && m.cols() >= 3 && edges + 1 != free.len() {
        return Err(format!(
            "{} free cells but {edges} adjacencies: not a tree\n{m}",
            free.len()
        ));
    }
    for r in (1..m.rows().saturating_sub(1)).step_by(2) {
        for c in (1..m.cols().saturating_sub(1)).step_by(2) {
            if !m.is_free((r, c)) {
                return Err(format!("room ({r}, {c}) is a wall"));
            }
        }
    }
    Ok(())
}

/// A random workspace scene for a 2R arm: 1–4 obstacles (discs and convex polygons made as
/// regular k-gons) around the arm's reach.
pub fn random_scene(
    rng: &mut SplitMix64,
) -> ([f64; 2], Vec<rbot_core::planning::cspace::Obstacle>) {
    use rbot_core::planning::cspace::Obstacle;
    let lengths = [rng.uniform(0.5, 1.5), rng.uniform(0.3, 1.2)];
    let reach = lengths[0] + lengths[1];
    let count = rng.int(1, 4);
    let obstacles = (0..count)
        .map(|_| {
            let angle = rng.uniform(-std::f64::consts::PI, std::f64::consts::PI);
            let dist = rng.uniform(0.3, 1.2) * reach;
            let center = (dist * angle.cos(), dist * angle.sin());
            let size = rng.uniform(0.05, 0.4);
            if rng.int(0, 1) == 0 {
                Obstacle::Circle {
                    center,
                    radius: size,
                }
            } else {
                let k = rng.int(3, 7);
                let phase = rng.uniform(0.0, 1.0);
                Obstacle::Polygon(
                    (0..k)
                        .map(|m| {
                            let a = std::f64::consts::TAU * (m as f64 + phase) / k as f64;
                            (center.0 + size * a.cos(), center.1 + size * a.sin())
                        })
                        .collect(),
                )
            }
        })
        .collect();
    (lengths, obstacles)
}

fn orient(a: (f64, f64), b: (f64, f64), c: (f64, f64)) -> f64 {
    (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0)
}

/// An independent segment test: discs by sampling 2001 points of the segment and also the exact
/// distance at the ends; polygons by "an end inside, or two edges cross" (orientation signs).
pub fn reference_hits(
    p: (f64, f64),
    q: (f64, f64),
    o: &rbot_core::planning::cspace::Obstacle,
) -> bool {
    use rbot_core::planning::cspace::Obstacle;
    match o {
        Obstacle::Circle { center, radius } => {
            // Distance from the centre to the line through p, q, when the foot is inside.
            let (dx, dy) = (q.0 - p.0, q.1 - p.1);
            let len = dx.hypot(dy);
            let along = ((center.0 - p.0) * dx + (center.1 - p.1) * dy) / len;
            let d_end = (center.0 - p.0)
                .hypot(center.1 - p.1)
                .min((center.0 - q.0).hypot(center.1 - q.1));
            let d = if (0.0..=len).contains(&along) {
                orient(p, q, *center).abs() / len
            } else {
                d_end
            };
            d <= *radius
        }
        Obstacle::Polygon(v) => {
            let n = v.len();
            let inside = |x: (f64, f64)| {
                let s: Vec<f64> = (0..n).map(|k| orient(v[k], v[(k + 1) % n], x)).collect();
                s.iter().all(|&t| t >= 0.0) || s.iter().all(|&t| t <= 0.0)
            };
            if inside(p) || inside(q) {
                return true;
            }
            (0..n).any(|k| {
                let (a, b) = (v[k], v[(k + 1) % n]);
                let (d1, d2) = (orient(a, b, p), orient(a, b, q));
                let (d3, d4) = (orient(p, q, a), orient(p, q, b));
                d1 * d2 <= 0.0 && d3 * d4 <= 0.0
            })
        }
    }
}

/// The C-space agrees with direct collision checks: at `q`, `collides` equals the reference test
/// of both links, and the cell of `q` is blocked exactly when its centre collides.
pub fn check_cspace_cell(
    c: &rbot_core::planning::cspace::CSpace,
    q: (f64, f64),
) -> Result<(), String> {
    let [base, elbow, tip] = c.arm_points(q.0, q.1);
    let reference = c
        .obstacles()
        .iter()
        .any(|o| reference_hits(base, elbow, o) || reference_hits(elbow, tip, o));
    if c.collides(q.0, q.1) != reference {
        return Err(format!(
            "collides{q:?} = {} but the reference says {reference}",
            c.collides(q.0, q.1)
        ));
    }
    let cell = c.cell_of(q.0, q.1).ok_or("no cell")?;
    let (a, b) = c.centre(cell);
    let w = c.cell_size() / 2.0 + 1e-12;
    let da = rbot_core::angles::wrap_to_pi(q.0 - a).abs();
    let db = rbot_core::angles::wrap_to_pi(q.1 - b).abs();
    if da > w || db > w {
        return Err(format!(
            "{q:?} is not in cell {cell:?} centred at ({a}, {b})"
        ));
    }
    if c.is_blocked(cell) != c.collides(a, b) {
        return Err(format!(
            "cell {cell:?}: blocked {} but its centre collides: {}",
            c.is_blocked(cell),
            c.collides(a, b)
        ));
    }
    Ok(())
}

/// A C-space plan is a chain of free cells, each a (wrapped) neighbour of the previous one, whose
/// cost is the sum of the steps; optimal policies match Dijkstra.
pub fn check_cspace_plan(
    c: &rbot_core::planning::cspace::CSpace,
    start: (f64, f64),
    goal: (f64, f64),
    conn: Connectivity,
    alg: Algorithm,
) -> Result<(), String> {
    let Ok(problem) = c.problem(start, goal, conn) else {
        return Ok(());
    };
    check_stepping(&problem, alg)?;
    let plan = c.plan(start, goal, conn, alg).map_err(|e| e.to_string())?;
    let reference = c
        .plan(start, goal, conn, Algorithm::Dijkstra)
        .map_err(|e| e.to_string())?;
    let (Some(plan), Some(best)) = (plan.as_ref(), reference.as_ref()) else {
        return if plan.is_some() == reference.is_some() {
            Ok(())
        } else {
            Err(format!(
                "{alg:?}: found {} but Dijkstra {}",
                plan.is_some(),
                reference.is_some()
            ))
        };
    };
    let n = c.resolution();
    let mut cost = 0.0;
    for w in plan.cells.windows(2) {
        let di = (w[1].0 + n - w[0].0) % n;
        let dj = (w[1].1 + n - w[0].1) % n;
        let step = |d: usize| usize::from(d == 1 || d == n - 1);
        let (si, sj) = (step(di), step(dj));
        if (di != 0 && si == 0) || (dj != 0 && sj == 0) || si + sj == 0 {
            return Err(format!("{alg:?}: {:?} → {:?} is not a move", w[0], w[1]));
        }
        if si + sj == 2 && conn == Connectivity::Four {
            return Err(format!("{alg:?}: diagonal move on Four"));
        }
        cost += c.cell_size() * if si + sj == 2 { 2f64.sqrt() } else { 1.0 };
    }
    if plan.cells.iter().any(|&cell| c.is_blocked(cell)) {
        return Err(format!("{alg:?}: the path enters a C-obstacle"));
    }
    if (cost - plan.cost).abs() > COST_TOL {
        return Err(format!(
            "{alg:?}: cost {} but steps sum to {cost}",
            plan.cost
        ));
    }
    let optimal = alg.is_cost_optimal()
        && alg
            .heuristic()
            .is_none_or(|h| admissible(conn).contains(&h));
    if optimal && (plan.cost - best.cost).abs() > COST_TOL {
        return Err(format!(
            "{alg:?}: cost {} but Dijkstra {}",
            plan.cost, best.cost
        ));
    }
    Ok(())
}
