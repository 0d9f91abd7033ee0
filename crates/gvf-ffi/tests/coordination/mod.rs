//! The coordination term through the C ABI: the correction equals the Rust law's
//! (`gvf_core::coordination`) bit for bit in both precisions, replays the simulator's
//! coordinated run (`scenarios/team-case2-spaced.toml`) from its logged phases, and refuses bad
//! parameters with the documented status and name.

use core::ptr;

use gvf_core::Vec2;
use gvf_core::coordination::{Coordination, phase};
use gvf_ffi::{
    GvfStatus, gvf_f32_coordination_correction, gvf_f32_coordination_phase,
    gvf_f64_coordination_correction, gvf_f64_coordination_phase,
};
use gvf_testkit::Rng;

use crate::common::{no_error, parameter};

/// The C call's status, correction and report.
fn call_f64(k: f64, max: f64, own: f64, phases: &[f64], leads: &[f64]) -> (GvfStatus, f64, String) {
    let (mut u, mut e) = (f64::NAN, no_error());
    // SAFETY: the slices hold `phases.len()` scalars each; `u` and `e` are writable.
    let status = unsafe {
        gvf_f64_coordination_correction(
            k,
            max,
            own,
            phases.as_ptr(),
            leads.as_ptr(),
            phases.len(),
            &raw mut u,
            &raw mut e,
        )
    };
    assert_eq!(e.status, status);
    (status, u, parameter(&e))
}

#[test]
fn the_correction_is_the_rust_law_s_in_both_precisions() {
    let mut rng = Rng(11);
    for _ in 0..1000 {
        let (k, max) = (rng.range(0.1, 10.0), rng.range(0.1, 3.0));
        let n = (rng.next() * 6.0) as usize;
        let phases: Vec<f64> = (0..n).map(|_| rng.range(-3.2, 3.2)).collect();
        let leads: Vec<f64> = (0..n).map(|_| rng.range(-6.0, 6.0)).collect();
        let (x, y) = (rng.range(-20.0, 20.0), rng.range(-20.0, 20.0));
        let s = if rng.next() < 0.5 { 1 } else { -1 };
        let own = gvf_f64_coordination_phase(x, y, s);
        assert_eq!(own, phase(&Vec2::new(x, y), f64::from(s)));
        let law = Coordination::new(k, max).unwrap();
        let want = law.correction(own, phases.iter().copied().zip(leads.iter().copied()));
        let (status, u, name) = call_f64(k, max, own, &phases, &leads);
        assert_eq!((status, name.as_str()), (GvfStatus::GvfStatusOk, ""));
        assert_eq!(u.to_bits(), want.to_bits());

        let p32: Vec<f32> = phases.iter().map(|&p| p as f32).collect();
        let l32: Vec<f32> = leads.iter().map(|&l| l as f32).collect();
        let own32 = gvf_f32_coordination_phase(x as f32, y as f32, s);
        let law32 = Coordination::new(k as f32, max as f32).unwrap();
        let want32 = law32.correction(own32, p32.iter().copied().zip(l32.iter().copied()));
        let mut u32 = f32::NAN;
        // SAFETY: as above, in f32.
        let status = unsafe {
            gvf_f32_coordination_correction(
                k as f32,
                max as f32,
                own32,
                p32.as_ptr(),
                l32.as_ptr(),
                n,
                &raw mut u32,
                ptr::null_mut(),
            )
        };
        assert_eq!(status, GvfStatus::GvfStatusOk);
        assert_eq!(u32.to_bits(), want32.to_bits());
    }
}

#[test]
fn firmware_phases_replay_the_simulator_s_corrections() {
    let text = include_str!("../../../../scenarios/team-case2-spaced.toml")
        .replace("dt = 0.02\n", "dt = 0.02\nlog_rate = 50.0\n");
    let s = gvf_sim::Scenario::from_toml(&text).unwrap();
    // Logged at every step, so sample k + 1 carries the correction each vehicle computed at
    // step k from the phases of sample k.
    assert_eq!(s.log_every(), 1);
    let c = s.coordination().unwrap();
    let r = gvf_sim::run(&s);
    let mut checked = 0;
    for pair in r.team.windows(2).take(3000) {
        let (now, next) = (&pair[0], &pair[1]);
        let phases: Vec<f64> = now.members.iter().map(|m| m.phase).collect();
        for (i, m) in next.members.iter().enumerate() {
            let heard: Vec<usize> = c.neighbours[i].clone();
            let p: Vec<f64> = heard.iter().map(|&j| phases[j]).collect();
            let l: Vec<f64> = heard.iter().map(|&j| c.lead(i, j)).collect();
            let (k, max) = (c.law.gain(), c.law.max_correction());
            let (status, u, _) = call_f64(k, max, phases[i], &p, &l);
            assert_eq!(status, GvfStatus::GvfStatusOk);
            assert_eq!(
                u.to_bits(),
                m.correction.to_bits(),
                "at {} s, {}",
                next.t,
                m.name
            );
            checked += 1;
        }
    }
    assert_eq!(checked, 12_000);
}

#[test]
fn bad_parameters_are_named() {
    let (p, l) = ([0.1, 0.2], [1.0, -1.0]);
    let (status, _, name) = call_f64(0.0, 1.0, 0.0, &p, &l);
    assert_eq!(
        (status, name.as_str()),
        (GvfStatus::GvfStatusNotPositive, "gain")
    );
    let (status, _, name) = call_f64(1.0, f64::INFINITY, 0.0, &p, &l);
    assert_eq!(
        (status, name.as_str()),
        (GvfStatus::GvfStatusNonFinite, "max_correction")
    );
    let (mut u, mut e) = (0.0, no_error());
    // SAFETY: null arrays with n > 0 are refused before any read; `u`, `e` writable.
    let status = unsafe {
        gvf_f64_coordination_correction(
            1.0,
            1.0,
            0.0,
            ptr::null(),
            l.as_ptr(),
            2,
            &raw mut u,
            &raw mut e,
        )
    };
    assert_eq!(
        (status, parameter(&e).as_str()),
        (GvfStatus::GvfStatusBadPointer, "phases")
    );
    // SAFETY: as above, the output null.
    let status = unsafe {
        gvf_f64_coordination_correction(
            1.0,
            1.0,
            0.0,
            p.as_ptr(),
            l.as_ptr(),
            2,
            ptr::null_mut(),
            &raw mut e,
        )
    };
    assert_eq!(
        (status, parameter(&e).as_str()),
        (GvfStatus::GvfStatusBadPointer, "correction")
    );
    // No neighbours: null arrays are fine and the correction is 0.
    // SAFETY: n = 0 reads nothing.
    let status = unsafe {
        gvf_f64_coordination_correction(
            1.0,
            1.0,
            0.0,
            ptr::null(),
            ptr::null(),
            0,
            &raw mut u,
            &raw mut e,
        )
    };
    assert_eq!((status, u), (GvfStatus::GvfStatusOk, 0.0));
}
