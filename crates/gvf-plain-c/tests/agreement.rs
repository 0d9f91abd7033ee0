//! The plain C reference and gvf's C ABI command the same rate on the comparison's states, so
//! that the bench times two implementations of one law.

use gvf_plain_c::{gvf_law, gvf_rate, plain_rate, states};

/// The bench's states and seed.
const SEED: u64 = 0x2545_f491_4f6c_dd1d;

#[test]
fn plain_c_and_the_abi_command_the_same_rate() {
    let law = gvf_law();
    let mut worst = (0.0f64, [0.0; 4]);
    for s in states(1_000_000, SEED) {
        let c = plain_rate(s[0], s[1], s[2], s[3]);
        let g = gvf_rate(gvf_ffi::gvf_f64_evaluate, &law, &s);
        assert!(c.is_finite() && g.is_finite(), "{s:?}: C {c}, gvf {g}");
        // Relative to the larger magnitude, and to 1e-3 rad/s where both are smaller (a
        // relative difference of two near-zero rates measures their rounding, not the law).
        let rel = (c - g).abs() / c.abs().max(g.abs()).max(1e-3);
        if rel > worst.0 {
            worst = (rel, s);
        }
    }
    assert!(
        worst.0 <= 1e-12,
        "largest relative difference {:e} at {:?}",
        worst.0,
        worst.1
    );
}

#[test]
fn the_states_cover_the_blend_the_repulsive_disc_and_the_path() {
    // Every third state is in a reactive annulus, where the blend acts: the C law's rate then
    // differs from its path law alone, which a C law that skipped the obstacles would not.
    let s = states(300, SEED);
    let in_annulus = s
        .iter()
        .filter(|s| {
            gvf_plain_c::OBSTACLES
                .iter()
                .any(|&(cx, cy, r1, _)| (s[1] - cx).powi(2) + (s[2] - cy).powi(2) < r1 * r1)
        })
        .count();
    assert!(in_annulus >= 100, "{in_annulus} of 300 in a reactive area");
}
