//! Zero-level-set extraction (marching squares): the path `φ = 0` of any
//! [`LevelSet<f64>`] as polylines, for plots and logs.
//!
//! The box is sampled on a regular grid; on every grid edge whose end values have opposite
//! signs the crossing is placed by linear interpolation and, optionally, refined by one Newton
//! step (see [`zero_level_set`]). The crossings of a cell are joined pairwise (saddle cells,
//! where the signs alternate around the cell, are decided by the sign of `φ` at the cell
//! centre), and the segments are chained into polylines through the grid edges they share.
//!
//! Conventions of the result:
//! - A closed curve comes out with `closed == true` **and** its first point repeated as its
//!   last, so it can be drawn as is.
//! - An open curve is clipped to the box: its two ends lie on the box boundary.
//! - Every polyline is oriented with `φ < 0` on its left, i.e. along `E ∇φ`, the direction the
//!   path field (14) travels with `s = +1` (counter-clockwise around a circle).

use gvf_core::{LevelSet, Vec2};
use std::collections::HashMap;

/// The most cells accepted along the longer side of the box.
pub const MAX_CELLS: usize = 20_000;

/// A piece of the zero level set, in target-frame coordinates (m).
#[derive(Clone, Debug, PartialEq)]
pub struct Polyline {
    /// The vertices `[x, y]`, m. For a closed curve the first point is repeated at the end.
    pub points: Vec<[f64; 2]>,
    /// Whether the curve closes on itself inside the box.
    pub closed: bool,
}

impl Polyline {
    /// The length of the polyline, m (for a closed one, the whole loop).
    pub fn length(&self) -> f64 {
        self.points
            .windows(2)
            .map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]))
            .sum()
    }
}

/// What was wrong with the arguments of [`zero_level_set`].
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ContourError {
    /// A bound is not finite, or `min ≥ max` on an axis.
    #[error("contour box: bounds must be finite with min < max")]
    Bounds,
    /// `cells` is zero or above [`MAX_CELLS`].
    #[error("contour cells: {0} (must be between 1 and {MAX_CELLS})")]
    Cells(usize),
}

/// A grid edge: horizontal from node `(i, j)` to `(i + 1, j)`, or vertical from `(i, j)` to
/// `(i, j + 1)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Edge {
    H(usize, usize),
    V(usize, usize),
}

/// The zero level set of `phi` inside the box `[x_min, x_max] × [y_min, y_max]` (m), on a grid
/// of `cells` cells along the longer side (square-ish cells, at least one along the shorter).
///
/// With `refine`, each crossing is moved by one Newton step toward `φ = 0`:
/// `p ← p − φ ∇φ / ‖∇φ‖²` inside the box, and along the box edge for the ends of open curves
/// (so they stay on the boundary); a step longer than a cell, or not finite, is not taken.
/// Marching squares misses features smaller than a cell (a circle that fits between grid
/// nodes) and merges curves closer than a cell.
///
/// Cells with a non-finite corner value are skipped.
pub fn zero_level_set<L: LevelSet<f64> + ?Sized>(
    phi: &L,
    x: [f64; 2],
    y: [f64; 2],
    cells: usize,
    refine: bool,
) -> Result<Vec<Polyline>, ContourError> {
    let grid = Grid::sample(phi, x, y, cells)?;
    let cuts = Cuts::of(phi, &grid);
    let points = crossings(phi, &grid, &cuts, refine);
    Ok(cuts
        .chains()
        .into_iter()
        .map(|(edges, closed)| {
            let mut pts: Vec<[f64; 2]> = edges.iter().map(|e| points[e]).collect();
            pts.dedup();
            if closed && pts.first() != pts.last() {
                pts.push(pts[0]);
            }
            orient(phi, &mut pts);
            Polyline {
                points: pts,
                closed,
            }
        })
        .filter(|p| p.points.len() >= 2)
        .collect())
}

/// The values of `φ` at the nodes of a regular grid over the box.
struct Grid {
    x: [f64; 2],
    y: [f64; 2],
    /// Cells along x and y.
    nx: usize,
    ny: usize,
    /// Cell width and height, m.
    hx: f64,
    hy: f64,
    /// `φ` at node `(i, j)`, at `j (nx + 1) + i`.
    values: Vec<f64>,
}

impl Grid {
    /// Samples `phi` on `cells` cells along the longer side of the box `x × y` (m), after
    /// checking the arguments.
    fn sample<L: LevelSet<f64> + ?Sized>(
        phi: &L,
        x: [f64; 2],
        y: [f64; 2],
        cells: usize,
    ) -> Result<Self, ContourError> {
        let ([x0, x1], [y0, y1]) = (x, y);
        if !(x0.is_finite() && x1.is_finite() && y0.is_finite() && y1.is_finite())
            || x0 >= x1
            || y0 >= y1
        {
            return Err(ContourError::Bounds);
        }
        if cells == 0 || cells > MAX_CELLS {
            return Err(ContourError::Cells(cells));
        }
        let (w, h) = (x1 - x0, y1 - y0);
        let (nx, ny) = if w >= h {
            (cells, ((cells as f64 * h / w).round() as usize).max(1))
        } else {
            (((cells as f64 * w / h).round() as usize).max(1), cells)
        };
        let mut grid = Self {
            x,
            y,
            nx,
            ny,
            hx: w / nx as f64,
            hy: h / ny as f64,
            values: vec![0.0; (nx + 1) * (ny + 1)],
        };
        for j in 0..=ny {
            for i in 0..=nx {
                grid.values[j * (nx + 1) + i] = phi.value(&grid.node(i, j));
            }
        }
        Ok(grid)
    }

    /// Node `(i, j)`: the last row and column are placed exactly on the bounds.
    fn node(&self, i: usize, j: usize) -> Vec2<f64> {
        let px = if i == self.nx {
            self.x[1]
        } else {
            self.x[0] + i as f64 * self.hx
        };
        let py = if j == self.ny {
            self.y[1]
        } else {
            self.y[0] + j as f64 * self.hy
        };
        Vec2::new(px, py)
    }

    /// `φ` at node `(i, j)`.
    fn value(&self, i: usize, j: usize) -> f64 {
        self.values[j * (self.nx + 1) + i]
    }
}

/// Which side of the curve a value of `φ` is on.
fn inside(f: f64) -> bool {
    f < 0.0
}

/// The segments of the curve between edge crossings, and for each crossed edge the segments
/// touching it.
struct Cuts {
    segments: Vec<[Edge; 2]>,
    touching: HashMap<Edge, Vec<usize>>,
}

impl Cuts {
    /// Marching squares over every cell of `grid` whose corners are finite.
    fn of<L: LevelSet<f64> + ?Sized>(phi: &L, grid: &Grid) -> Self {
        let mut cuts = Self {
            segments: Vec::new(),
            touching: HashMap::new(),
        };
        for j in 0..grid.ny {
            for i in 0..grid.nx {
                let v = |i, j| grid.value(i, j);
                let c = [v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1)];
                if c.iter().any(|f| !f.is_finite()) {
                    continue;
                }
                let s = c.map(inside);
                // Edges in order: bottom (c0–c1), right (c1–c2), top (c3–c2), left (c0–c3).
                let e = [
                    Edge::H(i, j),
                    Edge::V(i + 1, j),
                    Edge::H(i, j + 1),
                    Edge::V(i, j),
                ];
                let crossed = [s[0] != s[1], s[1] != s[2], s[2] != s[3], s[3] != s[0]];
                let k: Vec<usize> = (0..4).filter(|&k| crossed[k]).collect();
                let pairs: Vec<[usize; 2]> = match k.len() {
                    2 => vec![[k[0], k[1]]],
                    4 => {
                        // Saddle: c0, c2 on one side, c1, c3 on the other. If the centre is on
                        // c0's side, c0 and c2 are connected through it and the crossings cut
                        // off c1 (edges 0, 1) and c3 (edges 2, 3); otherwise c0 (3, 0) and c2
                        // (1, 2).
                        let centre = phi.value(&Vec2::new(
                            grid.x[0] + (i as f64 + 0.5) * grid.hx,
                            grid.y[0] + (j as f64 + 0.5) * grid.hy,
                        ));
                        if inside(centre) == s[0] {
                            vec![[0, 1], [2, 3]]
                        } else {
                            vec![[3, 0], [1, 2]]
                        }
                    }
                    _ => vec![],
                };
                for [a, b] in pairs {
                    let id = cuts.segments.len();
                    cuts.segments.push([e[a], e[b]]);
                    cuts.touching.entry(e[a]).or_default().push(id);
                    cuts.touching.entry(e[b]).or_default().push(id);
                }
            }
        }
        cuts
    }

    /// The segments chained into curves, each as the edges it crosses and whether it closes:
    /// first from the open ends (edges touched once), then the loops.
    fn chains(&self) -> Vec<(Vec<Edge>, bool)> {
        let mut used = vec![false; self.segments.len()];
        let mut out = Vec::new();
        let mut ends: Vec<Edge> = (self.touching.iter())
            .filter(|(_, s)| s.len() == 1)
            .map(|(e, _)| *e)
            .collect();
        ends.sort_by_key(|e| match *e {
            Edge::H(i, j) => (0, j, i),
            Edge::V(i, j) => (1, j, i),
        });
        // A chain from an open end ends at another, so only a loop comes back to its start.
        let loops = (0..self.segments.len()).map(|s| (s, self.segments[s][0]));
        for (s, start) in (ends.into_iter().map(|e| (self.touching[&e][0], e))).chain(loops) {
            if !used[s] {
                let edges = self.trace(s, start, &mut used);
                let closed = edges.last() == Some(&start);
                out.push((edges, closed));
            }
        }
        out
    }

    /// The edges of the chain from segment `seg` leaving edge `at`, through the segments not
    /// yet `used` (which it marks).
    fn trace(&self, mut seg: usize, mut at: Edge, used: &mut [bool]) -> Vec<Edge> {
        let mut edges = vec![at];
        loop {
            used[seg] = true;
            let [a, b] = self.segments[seg];
            at = if a == at { b } else { a };
            edges.push(at);
            match self.touching[&at].iter().find(|&&s| !used[s]) {
                Some(&s) => seg = s,
                None => break,
            }
        }
        edges
    }
}

/// The crossing point of each crossed edge of `cuts`, by linear interpolation and, with
/// `refine`, one Newton step (see [`zero_level_set`]).
fn crossings<L: LevelSet<f64> + ?Sized>(
    phi: &L,
    grid: &Grid,
    cuts: &Cuts,
    refine: bool,
) -> HashMap<Edge, [f64; 2]> {
    let ([x0, x1], [y0, y1]) = (grid.x, grid.y);
    let mut points = HashMap::with_capacity(cuts.touching.len());
    let max_step = grid.hx.hypot(grid.hy);
    for &edge in cuts.touching.keys() {
        let ((i, j), (k, l), on_boundary) = match edge {
            Edge::H(i, j) => ((i, j), (i + 1, j), j == 0 || j == grid.ny),
            Edge::V(i, j) => ((i, j), (i, j + 1), i == 0 || i == grid.nx),
        };
        let (a, b) = (grid.node(i, j), grid.node(k, l));
        let t = grid.value(i, j) / (grid.value(i, j) - grid.value(k, l));
        let mut p = a + (b - a) * t;
        if refine {
            let e = phi.eval(&p);
            let step = if on_boundary {
                // Newton along the edge: keeps the end of an open curve on the boundary.
                let d = (b - a).normalize();
                let slope = e.gradient.dot(&d);
                d * (-e.value / slope)
            } else {
                e.gradient * (-e.value / e.gradient.norm_squared())
            };
            let q = p + step;
            let in_box = q.x >= x0 && q.x <= x1 && q.y >= y0 && q.y <= y1;
            if step.iter().all(|s| s.is_finite()) && step.norm() <= max_step && in_box {
                p = q;
            }
        }
        points.insert(edge, [p.x, p.y]);
    }
    points
}

/// Reverses `pts` unless it runs along `E ∇φ` (with `φ < 0` on its left), by the sum over
/// its segments of `t · E∇φ` at their midpoints.
fn orient<L: LevelSet<f64> + ?Sized>(phi: &L, pts: &mut [[f64; 2]]) {
    let along: f64 = pts
        .windows(2)
        .map(|w| {
            let m = Vec2::new(0.5 * (w[0][0] + w[1][0]), 0.5 * (w[0][1] + w[1][1]));
            let n = phi.gradient(&m);
            let t = Vec2::new(w[1][0] - w[0][0], w[1][1] - w[0][1]);
            let r = t.x * -n.y + t.y * n.x;
            if r.is_finite() { r } else { 0.0 }
        })
        .sum();
    if along < 0.0 {
        pts.reverse();
    }
}
