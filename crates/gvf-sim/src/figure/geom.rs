//! Geometry for drawing: clipping and thinning polylines, circles, the box of a figure.

/// A point `(x, y)`: m in the world, or `(t, value)` for a time series.
pub type Point = (f64, f64);

/// Whether both coordinates are finite.
pub fn finite_pt(p: Point) -> bool {
    p.0.is_finite() && p.1.is_finite()
}

/// Points of a circle (closed).
pub fn circle_points(c: Point, r: f64) -> Vec<Point> {
    (0..=120)
        .map(|k| {
            let a = std::f64::consts::TAU * f64::from(k) / 120.0;
            (c.0 + r * a.cos(), c.1 + r * a.sin())
        })
        .collect()
}

/// The parts of the polyline `pts` inside the box `xr × yr` (Liang–Barsky on each segment).
pub fn clip(pts: &[Point], xr: Point, yr: Point) -> Vec<Vec<Point>> {
    let mut runs: Vec<Vec<Point>> = Vec::new();
    let mut current: Vec<Point> = Vec::new();
    // Ends the current run, kept when it is a line (two points or more).
    let mut end = |current: &mut Vec<Point>| {
        if current.len() > 1 {
            runs.push(std::mem::take(current));
        }
        current.clear();
    };
    for w in pts.windows(2) {
        let (p, q) = (w[0], w[1]);
        let (dx, dy) = (q.0 - p.0, q.1 - p.1);
        let (mut t0, mut t1) = (0.0_f64, 1.0_f64);
        let mut inside = true;
        for (den, num) in [
            (-dx, p.0 - xr.0),
            (dx, xr.1 - p.0),
            (-dy, p.1 - yr.0),
            (dy, yr.1 - p.1),
        ] {
            if den == 0.0 {
                if num < 0.0 {
                    inside = false;
                }
            } else {
                let r = num / den;
                if den < 0.0 {
                    t0 = t0.max(r);
                } else {
                    t1 = t1.min(r);
                }
            }
        }
        if !inside || t0 > t1 || !(t0.is_finite() && t1.is_finite()) {
            end(&mut current);
            continue;
        }
        // The ends themselves when not cut (exactly, without rounding).
        let at = |t: f64| (p.0 + t * dx, p.1 + t * dy);
        let a = if t0 > 0.0 { at(t0) } else { p };
        let b = if t1 < 1.0 { at(t1) } else { q };
        if t0 > 0.0 || current.is_empty() {
            end(&mut current);
            current.push(a);
        }
        current.push(b);
        if t1 < 1.0 {
            end(&mut current);
        }
    }
    end(&mut current);
    runs
}

/// Runs of consecutive finite points.
pub fn finite_runs(pts: &[Point]) -> impl Iterator<Item = &[Point]> {
    pts.split(|&p| !finite_pt(p)).filter(|s| s.len() > 1)
}

/// The first and the last point of `pts`, and each point that is `far` from the last one kept.
fn thin_by(pts: &[Point], far: impl Fn(Point, Point) -> bool) -> Vec<Point> {
    let mut out: Vec<Point> = Vec::with_capacity(pts.len());
    for (k, &p) in pts.iter().enumerate() {
        if out.last().is_none_or(|&q| k + 1 == pts.len() || far(q, p)) {
            out.push(p);
        }
    }
    out
}

/// Drops points closer than `step / 2` to the last kept one (keeps the last point).
pub fn thin(pts: &[Point], step: f64) -> Vec<Point> {
    let step2 = (step * 0.5).powi(2);
    thin_by(pts, |q, p| {
        (p.0 - q.0).powi(2) + (p.1 - q.1).powi(2) >= step2
    })
}

/// Thins a time series on a log axis: keeps one point per half pixel of time, and every point
/// whose value changes by more than 1 % in between.
pub fn thin_log(pts: &[Point], spp: f64) -> Vec<Point> {
    thin_by(pts, |q, p| {
        p.0 - q.0 >= spp * 0.5 || (p.1 / q.1).ln().abs() > 0.01
    })
}

/// The sample of `xy` at the time nearest `t`.
pub fn sample_at(times: &[f64], xy: &[Point], t: f64) -> Option<Point> {
    if times.is_empty() || xy.is_empty() {
        return None;
    }
    let k = times.partition_point(|&s| s < t).min(times.len() - 1);
    let k = if k > 0 && (times[k - 1] - t).abs() < (times[k] - t).abs() {
        k - 1
    } else {
        k
    };
    xy.get(k).copied()
}

/// A growing box (non-finite points are skipped).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Bounds {
    b: Option<[f64; 4]>,
}

impl Bounds {
    /// Grows the box to hold the finite points of `pts`.
    pub fn extend(&mut self, pts: impl IntoIterator<Item = Point>) {
        for (x, y) in pts.into_iter().filter(|&p| finite_pt(p)) {
            let b = self.b.get_or_insert([x, x, y, y]);
            b[0] = b[0].min(x);
            b[1] = b[1].max(x);
            b[2] = b[2].min(y);
            b[3] = b[3].max(y);
        }
    }
    /// `[x_min, x_max, y_min, y_max]`, m (`None` when empty).
    pub fn get(&self) -> Option<[f64; 4]> {
        self.b
    }
    /// Ranges `(x, y)` with a margin and the same scale on both axes for a plot `plot_w`
    /// pixels wide, and that plot's height in pixels, within `heights` (pixels).
    pub fn equal_aspect(&self, plot_w: f64, heights: Point) -> (Point, Point, u32) {
        let [x0, x1, y0, y1] = self.b.unwrap_or([-10.0, 10.0, -10.0, 10.0]);
        let (cx, cy) = (f64::midpoint(x0, x1), f64::midpoint(y0, y1));
        let span = (x1 - x0).max(y1 - y0).max(1.0);
        let dx = (x1 - x0).max(span * 0.05) * 1.08;
        let dy = (y1 - y0).max(span * 0.05) * 1.08;
        let plot_h = (plot_w * dy / dx).clamp(heights.0, heights.1).round();
        // Metres per pixel: enough for both spans.
        let s = (dx / plot_w).max(dy / plot_h);
        let (hx, hy) = (s * plot_w / 2.0, s * plot_h / 2.0);
        ((cx - hx, cx + hx), (cy - hy, cy + hy), plot_h as u32)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equal_aspect_ranges() {
        let mut b = Bounds::default();
        b.extend([(0.0, 0.0), (200.0, 50.0)]);
        let (xr, yr, h) = b.equal_aspect(1000.0, (420.0, 1000.0));
        let sx = (xr.1 - xr.0) / 1000.0;
        let sy = (yr.1 - yr.0) / f64::from(h);
        assert!((sx - sy).abs() < 1e-9 * sx);
        assert!(xr.0 < 0.0 && xr.1 > 200.0 && yr.0 < 0.0 && yr.1 > 50.0);
        assert!(f64::from(h) >= 420.0);
    }

    #[test]
    fn clipping() {
        let runs = clip(
            &[(-2.0, 0.0), (0.0, 0.0), (2.0, 0.0), (2.0, 5.0), (0.5, 0.5)],
            (-1.0, 1.0),
            (-1.0, 1.0),
        );
        // The last segment, (2, 5) → (0.5, 0.5), enters through y = 1 at x = 2 − 1.5 · 8/9.
        assert_eq!(runs.len(), 2);
        assert_eq!(runs[0], vec![(-1.0, 0.0), (0.0, 0.0), (1.0, 0.0)]);
        assert_eq!(runs[1].len(), 2);
        assert!((runs[1][0].0 - 2.0 / 3.0).abs() < 1e-12 && (runs[1][0].1 - 1.0).abs() < 1e-12);
        assert_eq!(runs[1][1], (0.5, 0.5));
        assert!(clip(&[(5.0, 5.0), (6.0, 6.0)], (-1.0, 1.0), (-1.0, 1.0)).is_empty());
        let inside = [(0.0, 0.0), (0.1, 0.2), (0.3, -0.4)];
        assert_eq!(
            clip(&inside, (-1.0, 1.0), (-1.0, 1.0)),
            vec![inside.to_vec()]
        );
    }
}
