//! Geometry for drawing a scenario (shared by the MCAP scene and the plots).

use crate::contour::{Polyline, zero_level_set};

use crate::scenario::Scenario;

/// Grid cells along the longer side of the drawing box.
const CELLS: usize = 400;

/// Points of a parametric curve drawn over its `w_range`.
const CURVE_POINTS: u32 = 2048;

/// The path in target-frame coordinates (m): the zero level set over
/// [`Scenario::view_bounds`], or a parametric curve `f(w)` over its `w_range`.
pub fn path_polylines(scenario: &Scenario) -> Vec<Polyline> {
    let Some(path) = scenario.path() else {
        return (scenario.parametric())
            .map(|p| crate::parametric::curve_polyline(p, CURVE_POINTS))
            .into_iter()
            .collect();
    };
    let [x0, x1, y0, y1] = scenario.view_bounds();
    // The bounds are validated (finite, ordered) and CELLS is within the limit, so this only
    // fails on a degenerate box, which then draws nothing.
    zero_level_set(path, [x0, x1], [y0, y1], CELLS, true).unwrap_or_default()
}

/// The path's polylines moved into the world frame at time `t` (s).
pub fn path_polylines_at(scenario: &Scenario, lines: &[Polyline], t: f64) -> Vec<Polyline> {
    let f = scenario.target().state_at(t);
    lines
        .iter()
        .map(|l| Polyline {
            points: l
                .points
                .iter()
                .map(|&[x, y]| {
                    let w = f.to_world(&gvf_core::Vec2::new(x, y));
                    [w.x, w.y]
                })
                .collect(),
            closed: l.closed,
        })
        .collect()
}
