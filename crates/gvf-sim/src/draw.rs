//! Geometry for drawing a scenario (shared by the MCAP scene and the plots).

use crate::scenario::Scenario;

/// Grid cells along the longer side of the drawing box.
const CELLS: usize = 400;

/// The path's zero level set over [`Scenario::view_bounds`], in target-frame coordinates (m).
pub fn path_polylines(scenario: &Scenario) -> Vec<Polyline> {
    // TEMP until contour lands.
    let _ = (scenario.path(), scenario.view_bounds(), CELLS);
    Vec::new()
}

/// TEMP until contour lands.
#[derive(Clone, Debug, PartialEq)]
pub struct Polyline {
    /// Points.
    pub points: Vec<[f64; 2]>,
    /// Closed.
    pub closed: bool,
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
