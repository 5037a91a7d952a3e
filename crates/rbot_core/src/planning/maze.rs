//! Seeded mazes: a recursive backtracker (randomised depth-first search) on a grid of rooms.
//!
//! The rooms are the cells with both coordinates odd, `(2i + 1, 2j + 1)`; every other cell starts
//! as a wall. From room `(1, 1)` the generator walks to a random unvisited neighbouring room two
//! cells away, knocking down the wall cell between them, and backs up when a room has no unvisited
//! neighbour (an explicit stack, no recursion). The result is a *perfect* maze: exactly one path
//! between any two rooms, so every room is reachable from every other.

use super::SplitMix64;
use super::grid::{Grid, MAX_CELLS, MAX_SIDE};

/// A `rows × cols` maze from `seed` (the same maze on every platform).
///
/// The size is clamped to `1 … MAX_SIDE` per side and the rows reduced to keep at most
/// [`MAX_CELLS`] cells. With an even side the last row or column stays wall; a side below 3 leaves
/// no room for walls, and the grid is all free.
///
/// ```
/// use rbot_core::planning::maze;
/// let m = maze::generate(11, 21, 3);
/// assert_eq!(m, maze::generate(11, 21, 3));
/// assert!(m.is_free((1, 1)) && m.is_free((9, 19)));
/// assert!(!m.is_free((0, 0)));
/// ```
pub fn generate(rows: usize, cols: usize, seed: u64) -> Grid {
    let cols = cols.clamp(1, MAX_SIDE);
    let rows = rows.clamp(1, MAX_SIDE).min(MAX_CELLS / cols);
    let Ok(mut grid) = Grid::new(rows, cols) else {
        unreachable!("the size is clamped to the bounds");
    };
    if rows < 3 || cols < 3 {
        return grid;
    }
    for r in 0..rows {
        for c in 0..cols {
            grid.set((r, c), None);
        }
    }
    let (room_rows, room_cols) = ((rows - 1) / 2, (cols - 1) / 2);
    let mut visited = vec![false; room_rows * room_cols];
    let mut rng = SplitMix64::new(seed);
    let mut stack = vec![(0usize, 0usize)];
    visited[0] = true;
    grid.set((1, 1), Some(1));
    while let Some(&(i, j)) = stack.last() {
        let mut options = [(0usize, 0usize); 4];
        let mut n = 0;
        let mut consider = |ok: bool, ni: usize, nj: usize| {
            if ok && !visited[ni * room_cols + nj] {
                options[n] = (ni, nj);
                n += 1;
            }
        };
        consider(i > 0, i.wrapping_sub(1), j);
        consider(i + 1 < room_rows, i + 1, j);
        consider(j > 0, i, j.wrapping_sub(1));
        consider(j + 1 < room_cols, i, j + 1);
        if n == 0 {
            stack.pop();
            continue;
        }
        let (ni, nj) = options[rng.below(n)];
        visited[ni * room_cols + nj] = true;
        // The wall between rooms (2i+1, 2j+1) and (2ni+1, 2nj+1) is at their midpoint.
        grid.set((i + ni + 1, j + nj + 1), Some(1));
        grid.set((2 * ni + 1, 2 * nj + 1), Some(1));
        stack.push((ni, nj));
    }
    grid
}
