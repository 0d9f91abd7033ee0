//! The law on many states at once, without the GIL, split over threads for large batches.

use gvf_core::{Evaluation, Guidance, LevelSet, Obstacle, ObstacleEval, Vec2, VehicleState};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::arrays::{at, filled, to_array};

/// Below this many states a batch runs on the calling thread.
const PARALLEL_MIN: usize = 20_000;

/// Broadcast inputs: each slice has the batch length or one element.
pub(crate) struct Inputs<'a> {
    pub(crate) t: &'a [f64],
    pub(crate) x: &'a [f64],
    pub(crate) y: &'a [f64],
    pub(crate) psi: &'a [f64],
}

macro_rules! columns {
    ($($name:ident: $ty:ty, $per_obstacle:literal;)*) => {
        /// The output columns, one entry per state (per state and obstacle for the
        /// per-obstacle ones); unwanted columns stay empty.
        pub(crate) struct Columns {
            wanted: Vec<&'static str>,
            obstacles: usize,
            $($name: Vec<$ty>,)*
        }
        /// Mutable views of a range of `len` states of the columns (unwanted ones empty).
        struct ColumnsMut<'a> {
            len: usize,
            obstacles: usize,
            $($name: &'a mut [$ty],)*
        }
        impl Columns {
            /// The names of every column, in order.
            pub(crate) const NAMES: &'static [&'static str] = &[$(stringify!($name),)*];
            /// Whether any column in `wanted` is per obstacle.
            fn any_per_obstacle(&self) -> bool {
                false $(|| ($per_obstacle && self.wanted.contains(&stringify!($name))))*
            }
            /// Zeros for each column in `wanted`, empty columns for the others;
            /// `MemoryError` when they cannot be allocated.
            fn zeroed(n: usize, obstacles: usize, wanted: Vec<&'static str>) -> PyResult<Self> {
                Ok(Self {
                    $($name: if wanted.contains(&stringify!($name)) {
                        filled(if $per_obstacle { n * obstacles } else { n }, <$ty>::default())?
                    } else {
                        Vec::new()
                    },)*
                    wanted,
                    obstacles,
                })
            }
            /// The bytes per state of the columns in `wanted` with `obstacles` obstacles.
            pub(crate) fn bytes_per_state(wanted: &[&'static str], obstacles: usize) -> usize {
                let mut b = 0;
                $(if wanted.contains(&stringify!($name)) {
                    b += size_of::<$ty>() * if $per_obstacle { obstacles } else { 1 };
                })*
                b
            }
            fn view(&mut self, len: usize) -> ColumnsMut<'_> {
                ColumnsMut { len, obstacles: self.obstacles, $($name: &mut self.$name,)* }
            }
            /// The wanted columns as a dict of arrays of `shape` (`shape + (obstacles,)` for
            /// the per-obstacle ones).
            pub(crate) fn into_dict<'py>(self, py: Python<'py>, shape: &[usize]) -> PyResult<Bound<'py, PyDict>> {
                let d = PyDict::new(py);
                let mut wide = shape.to_vec();
                wide.push(self.obstacles);
                $(if self.wanted.contains(&stringify!($name)) {
                    let s = if $per_obstacle { &wide } else { shape };
                    d.set_item(stringify!($name), to_array(py, self.$name, s)?)?;
                })*
                Ok(d)
            }
        }
        impl ColumnsMut<'_> {
            fn split_at(self, mid: usize) -> (Self, Self) {
                let m = self.obstacles;
                // An unwanted (empty) column splits into two empty ones.
                $(let at = if $per_obstacle { mid * m } else { mid };
                let $name = self.$name.split_at_mut(at.min(self.$name.len()));)*
                (
                    ColumnsMut { len: mid, obstacles: m, $($name: $name.0,)* },
                    ColumnsMut { len: self.len - mid, obstacles: m, $($name: $name.1,)* },
                )
            }
        }
    };
}

columns! {
    rate: f64, false;
    rate_unlimited: f64, false;
    r_pd: f64, false;
    r_od: f64, false;
    dominant: i64, false;
    w_p: f64, false;
    phi: f64, false;
    distance: f64, false;
    heading_error: f64, false;
    m_pd_x: f64, false;
    m_pd_y: f64, false;
    m_pr_x: f64, false;
    m_pr_y: f64, false;
    singular: bool, false;
    infeasible: bool, false;
    saturated: bool, false;
    filtered: bool, false;
    switched: bool, false;
    psi_d: f64, false;
    course_x: f64, false;
    course_y: f64, false;
    phi_o: f64, true;
    region: u8, true;
    obstacle_s_p: f64, true;
    m_od_x: f64, true;
    m_od_y: f64, true;
}

/// Writes `value` into slot `k` of a wanted column (an unwanted column is empty).
#[inline]
fn put<T>(col: &mut [T], k: usize, value: T) {
    if let Some(slot) = col.get_mut(k) {
        *slot = value;
    }
}

/// The unit heading `m` for which the velocity relative to the frame, `u m + b`, points along
/// `desired` (what zeroes that law's heading error), or `None` where `desired` vanishes.
/// `u > ‖b‖` (checked when the law is built) makes the root real and positive.
fn zero_error_heading(desired: &Vec2<f64>, b: &Vec2<f64>, u: f64) -> Option<Vec2<f64>> {
    let d = desired.try_normalize(f64::EPSILON)?;
    let db = d.dot(b);
    let lambda = db + (db * db - b.norm_squared() + u * u).max(0.0).sqrt();
    Some((d * lambda - b) / u)
}

/// The heading the composite field points to at one state, and the ground course it gives:
/// each law's zero-error heading blended with the law's own weights (`W_p` for the path,
/// `(1 − W_p) S_o,i / Σ S_o,j` for the active obstacles), normalised. The law blends rates,
/// not headings: this is the field to draw, equal to a single law's where only it acts.
fn desired_course<L: LevelSet<f64>, O: AsRef<[Obstacle<f64>]>>(
    g: &Guidance<f64, L, O>,
    s: &VehicleState<f64>,
    ev: &Evaluation<f64>,
    out: &[ObstacleEval<f64>],
) -> (f64, Vec2<f64>) {
    let u = g.speed();
    let m = gvf_core::math::heading_vector(s.heading);
    let mut sum = Vec2::zeros();
    if ev.w_p > 0.0 {
        // `m_pr − u m` is what the frame and the wind add to the vehicle's own velocity.
        if let Some(h) = zero_error_heading(&ev.m_pd, &(ev.m_pr - m * u), u) {
            sum += h * ev.w_p;
        }
    }
    let active: f64 = out
        .iter()
        .filter(|o| o.phi_o < 0.0)
        .map(|o| 1.0 - o.s_p)
        .sum();
    if active > 0.0 {
        for (o, ob) in out.iter().zip(g.obstacles()) {
            if o.phi_o < 0.0 {
                let b = g.wind() - ob.velocity();
                if let Some(h) = zero_error_heading(&o.m_od, &b, u) {
                    sum += h * ((1.0 - ev.w_p) * (1.0 - o.s_p) / active);
                }
            }
        }
    }
    match sum.try_normalize(f64::EPSILON) {
        Some(h) => {
            let ground = (h * u + g.wind()).normalize();
            (h.y.atan2(h.x), ground)
        }
        None => (f64::NAN, Vec2::new(f64::NAN, f64::NAN)),
    }
}

fn fill<L: LevelSet<f64>, O: AsRef<[Obstacle<f64>]>>(
    g: &Guidance<f64, L, O>,
    inp: &Inputs<'_>,
    start: usize,
    out: ColumnsMut<'_>,
    per_obstacle: bool,
) {
    let heading_error = !out.heading_error.is_empty();
    let course = !(out.psi_d.is_empty() && out.course_x.is_empty() && out.course_y.is_empty());
    let m = out.obstacles;
    // The obstacles' parts only when a column needs them.
    let mut parts = vec![ObstacleEval::default(); if course || per_obstacle { m } else { 0 }];
    for k in 0..out.len {
        let i = start + k;
        let s = VehicleState {
            position: Vec2::new(at(inp.x, i), at(inp.y, i)),
            heading: at(inp.psi, i),
        };
        let ev = g.evaluate(at(inp.t, i), &s, &[], &mut parts);
        put(out.rate, k, ev.rate);
        put(out.rate_unlimited, k, ev.rate_unlimited);
        put(out.r_pd, k, ev.r_pd);
        put(out.r_od, k, ev.r_od);
        put(out.dominant, k, ev.dominant.map_or(-1, |d| d as i64));
        put(out.w_p, k, ev.w_p);
        put(out.phi, k, ev.phi);
        put(out.distance, k, ev.distance());
        if heading_error {
            // atan2 is a third of the cost of an evaluation: only when asked for.
            out.heading_error[k] = ev.heading_error();
        }
        put(out.m_pd_x, k, ev.m_pd.x);
        put(out.m_pd_y, k, ev.m_pd.y);
        put(out.m_pr_x, k, ev.m_pr.x);
        put(out.m_pr_y, k, ev.m_pr.y);
        put(out.singular, k, ev.flags.singular);
        put(out.infeasible, k, ev.flags.infeasible);
        put(out.saturated, k, ev.flags.saturated);
        put(out.filtered, k, ev.flags.filtered);
        put(out.switched, k, ev.flags.switched);
        if course {
            let (psi_d, ground) = desired_course(g, &s, &ev, &parts);
            put(out.psi_d, k, psi_d);
            put(out.course_x, k, ground.x);
            put(out.course_y, k, ground.y);
        }
        for (j, o) in parts.iter().enumerate() {
            let slot = k * m + j;
            put(out.phi_o, slot, o.phi_o);
            // 0 safe, 1 reactive, 2 repulsive: the order of `Region`, inward.
            put(out.region, slot, o.region as u8);
            put(out.obstacle_s_p, slot, o.s_p);
            put(out.m_od_x, slot, o.m_od.x);
            put(out.m_od_y, slot, o.m_od.y);
        }
    }
}

/// Evaluates `n` states into the `wanted` columns, on up to `threads` threads when `n` is
/// large. Every state is independent (latches free), so the result does not depend on the
/// split.
pub(crate) fn evaluate<L, O>(
    g: &Guidance<f64, L, O>,
    inp: &Inputs<'_>,
    n: usize,
    threads: usize,
    wanted: Vec<&'static str>,
) -> PyResult<Columns>
where
    L: LevelSet<f64> + Sync,
    O: AsRef<[Obstacle<f64>]> + Sync,
{
    let mut cols = Columns::zeroed(n, g.obstacles().len(), wanted)?;
    let threads = if n < PARALLEL_MIN {
        1
    } else {
        threads.clamp(1, n.div_ceil(PARALLEL_MIN / 2))
    };
    let per_obstacle = cols.any_per_obstacle();
    if threads == 1 {
        fill(g, inp, 0, cols.view(n), per_obstacle);
        return Ok(cols);
    }
    let chunk = n.div_ceil(threads);
    std::thread::scope(|scope| {
        let mut rest = cols.view(n);
        let mut start = 0;
        while start < n {
            let len = chunk.min(n - start);
            let (head, tail) = rest.split_at(len);
            rest = tail;
            let s = start;
            scope.spawn(move || fill(g, inp, s, head, per_obstacle));
            start += len;
        }
    });
    Ok(cols)
}

#[cfg(test)]
mod tests {
    use super::Columns;
    use gvf_sim::sample::EVALUATION_FIELDS;

    /// The columns open with the evaluation's fields, in their order (a vector as its `_x`
    /// and `_y` columns).
    #[test]
    fn columns_open_with_the_evaluation_fields() {
        let fields: Vec<String> = EVALUATION_FIELDS
            .iter()
            .flat_map(|f| {
                if f.kind == "vector" {
                    vec![format!("{}_x", f.name), format!("{}_y", f.name)]
                } else {
                    vec![f.name.to_string()]
                }
            })
            .collect();
        assert_eq!(Columns::NAMES[..fields.len()], fields);
    }
}
