//! The metrics of a recorded run, fed evaluations chosen by hand through the [`Recorder`].

use gvf_core::{Evaluation, Flags, ObstacleEval, Region, Vec2, VehicleState};
use gvf_sim::Scenario;
use gvf_sim::record::Recorder;
use gvf_sim::record::VehicleReport;

/// A scenario of `steps` steps of 1 s with the obstacles `obstacles` (TOML entries).
fn scenario(steps: u32, obstacles: &str) -> Scenario {
    Scenario::from_toml(&format!(
        "name = \"m\"\n[simulation]\nduration = {steps}.0\ndt = 1.0\nlog_rate = 1.0\n\
         [path]\nkind = \"circle\"\nradius = 5.0\n\
         [[vehicles]]\nname = \"v\"\nposition = [20.0, 0.0]\nheading = 0.0\nspeed = 1.0\n\
         {obstacles}"
    ))
    .unwrap()
}

fn ev(phi: f64) -> Evaluation<f64> {
    Evaluation {
        rate: 0.5,
        rate_unlimited: 0.5,
        r_pd: 0.5,
        r_od: 0.0,
        dominant: None,
        w_p: 1.0,
        phi,
        grad_norm: 1.0,
        m_pd: Vec2::new(1.0, 0.0),
        m_pr: Vec2::new(1.0, 0.0),
        flags: Flags::default(),
    }
}

/// The report of steps at `phis` (all but the last a step, the last the final state) with
/// the one obstacle of `s`, if any, in `regions`.
fn record(s: &Scenario, phis: &[f64], regions: &[Region]) -> VehicleReport {
    let state = VehicleState {
        position: Vec2::new(20.0, 0.0),
        heading: 0.0,
    };
    let out = |k: usize| -> Vec<ObstacleEval<f64>> {
        regions
            .get(k)
            .map(|&region| ObstacleEval {
                region,
                ..ObstacleEval::default()
            })
            .into_iter()
            .collect()
    };
    let mut rec = Recorder::new(s, 0, false);
    let (last, steps) = phis.split_last().unwrap();
    for (k, &phi) in steps.iter().enumerate() {
        assert!(rec.step(s, &state, &ev(phi), &out(k), &state));
    }
    rec.finish(s, &state, &ev(*last), &out(steps.len())).1
}

/// Convergence is the start of the last run within tolerance, and "after convergence"
/// covers that run only; regions count entries, exits and a deadlock at the end.
#[test]
fn convergence_time_is_start_of_final_run_within_tolerance() {
    let s = scenario(
        5,
        "[[obstacles]]\nname = \"A\"\ncenter = [0.0, 0.0]\nreactive_radius = 2.0\nrepulsive_radius = 1.0\n",
    );
    let regions = [
        Region::Safe,
        Region::Reactive,
        Region::Repulsive,
        Region::Reactive,
        Region::Safe,
        Region::Reactive,
    ];
    let r = record(&s, &[5.0, 0.05, 2.0, 0.08, 0.01, 0.0], &regions);
    let m = &r.metrics;
    assert_eq!(m.convergence_time_s, Some(3.0));
    assert_eq!(m.max_abs_phi_after_convergence, Some(0.08));
    assert_eq!(
        (m.reactive_entries, m.reactive_exits, m.repulsive_entries),
        (2, 1, 1)
    );
    assert_eq!(m.ended_in_reactive, vec!["A".to_string()]);
    assert!((m.control_effort - 5.0 * 0.25).abs() < 1e-12);
    assert!(!r.objectives.o1 && !r.objectives.o2);
}

#[test]
fn never_converged_is_null() {
    let r = record(&scenario(3, ""), &[1.0; 4], &[]);
    assert_eq!(r.metrics.convergence_time_s, None);
    assert_eq!(r.metrics.max_abs_phi_after_convergence, None);
    assert!(!r.objectives.o1 && r.objectives.o2);
}
