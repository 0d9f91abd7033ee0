//! Geometry for drawing a scenario (shared by the MCAP scene and the plots).

use crate::contour::{Polyline, zero_level_set};

use crate::scenario::Scenario;

/// Grid cells along the longer side of the drawing box.
const CELLS: usize = 400;

/// The path's zero level set over [`Scenario::view_bounds`], in target-frame coordinates (m).
pub fn path_polylines(scenario: &Scenario) -> Vec<Polyline> {
    let [x0, x1, y0, y1] = scenario.view_bounds();
    // The bounds are validated (finite, ordered) and CELLS is within the limit, so this only
    // fails on a degenerate box, which then draws nothing.
    zero_level_set(scenario.path(), [x0, x1], [y0, y1], CELLS, true).unwrap_or_default()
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
