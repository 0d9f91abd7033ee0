//! Outcome statistics over many starts, for the spec's "Known behaviour" claims:
//! `cargo run --release -p gvf-sim --example sweep -- SCENARIO.toml XMIN XMAX NX YMIN YMAX NY`.
//!
//! Runs the scenario's first vehicle from every point of an `NX × NY` grid with headings 0,
//! π/2, π, −π/2, once with every obstacle `ccw` and once `auto`, and counts the outcomes:
//! rejoined the path (O1), entered a repulsive circle, still inside a reactive area at the end.
use gvf_sim::scenario::{CirculationSpec, ScenarioFile};
use gvf_sim::{Scenario, run};

fn main() {
    let a: Vec<String> = std::env::args().skip(1).collect();
    assert!(
        a.len() == 7,
        "usage: sweep SCENARIO.toml XMIN XMAX NX YMIN YMAX NY"
    );
    let text = std::fs::read_to_string(&a[0]).expect("readable scenario");
    let base: ScenarioFile = toml::from_str(&text).expect("valid scenario");
    let f = |i: usize| a[i].parse::<f64>().expect("number");
    let (x0, x1, nx, y0, y1, ny) = (f(1), f(2), f(3) as usize, f(4), f(5), f(6) as usize);
    for circ in [CirculationSpec::Ccw, CirculationSpec::Auto] {
        let (mut n, mut started_in) = (0u32, 0u32);
        let (mut rejoin, mut entered, mut circling) = (0u32, 0u32, 0u32);
        let (mut outside, mut entered_outside) = (0u32, 0u32);
        let mut min_clear = f64::INFINITY;
        let mut min_clear_outside = f64::INFINITY;
        for i in 0..nx {
            for j in 0..ny {
                for h in [0.0, 0.5, 1.0, -0.5] {
                    let mut file = base.clone();
                    file.vehicles.truncate(1);
                    let v = &mut file.vehicles[0];
                    v.position = [
                        x0 + (x1 - x0) * (i as f64 + 0.5) / nx as f64,
                        y0 + (y1 - y0) * (j as f64 + 0.5) / ny as f64,
                    ];
                    v.heading = h * std::f64::consts::PI;
                    for o in &mut file.obstacles {
                        o.circulation = circ;
                    }
                    let p = gvf_core::Vec2::new(v.position[0], v.position[1]);
                    let s = Scenario::from_file_spec(file, String::new()).expect("valid start");
                    let starts_outside = s.obstacles().iter().all(|o| o.phi(0.0, &p) >= 0.0);
                    let r = run(&s);
                    let rep = &r.report.vehicles[0];
                    n += 1;
                    if rep.metrics.started_in_repulsive {
                        started_in += 1;
                        continue;
                    }
                    rejoin += u32::from(rep.objectives.o1);
                    entered += u32::from(rep.metrics.repulsive_entries > 0);
                    if starts_outside {
                        outside += 1;
                        entered_outside += u32::from(rep.metrics.repulsive_entries > 0);
                        min_clear_outside = rep
                            .metrics
                            .min_clearance_m
                            .iter()
                            .copied()
                            .fold(min_clear_outside, f64::min);
                    }
                    circling += u32::from(!rep.metrics.ended_in_reactive.is_empty());
                    min_clear = rep
                        .metrics
                        .min_clearance_m
                        .iter()
                        .copied()
                        .fold(min_clear, f64::min);
                }
            }
        }
        let m = f64::from(n - started_in) / 100.0;
        println!(
            "{circ:?}: {n} runs ({started_in} started inside a repulsive circle, left out): rejoined {:.1}%, entered a repulsive circle {:.1}%, circling inside a reactive band at the end {:.1}%, least clearance {min_clear:.2} m; of the {outside} starting outside every reactive area, {entered_outside} entered a repulsive circle (least clearance {min_clear_outside:.2} m)",
            f64::from(rejoin) / m,
            f64::from(entered) / m,
            f64::from(circling) / m
        );
    }
}
