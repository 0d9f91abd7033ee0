//! `gvf_f64_paparazzi` maps Paparazzi's parameters so that the law flies Paparazzi's own field:
//! the commanded rate equals `omega` of Paparazzi's 2-D law, written here from its definition
//! in Paparazzi's conventions (ENU, `tau = s (n_y, -n_x)`, `omega = d/dt angle(m_d) +
//! kn (m x m_d / |m_d|)`), for line, ellipse and sinusoid in both directions.

use core::ptr;

use gvf_ffi::{
    GvfConfig, GvfPathKind, GvfState, GvfStatus, gvf_f32_config_default, gvf_f32_paparazzi,
    gvf_f64_config_default, gvf_f64_paparazzi,
};

use crate::common::{Abi, Rng, no_error, parameter};

/// Paparazzi's `phi`, gradient and Hessian `[h11, h12, h22]` at `(x, y)` for trajectory `p`.
fn pprz_level_set(kind: GvfPathKind, p: &[f64], x: f64, y: f64) -> (f64, [f64; 2], [f64; 3]) {
    match kind {
        GvfPathKind::GvfPathLine => {
            let (a, b, alpha) = (p[0], p[1], p[2]);
            let n = [-alpha.cos(), alpha.sin()];
            (n[0] * (x - a) + n[1] * (y - b), n, [0.0; 3])
        }
        GvfPathKind::GvfPathEllipse => {
            let (x0, y0, a, b, alpha) = (p[0], p[1], p[2], p[3], p[4]);
            // (x_e, y_e) = R(alpha) (eta - eta0); their gradients are R(alpha)'s rows.
            let (c, s) = (alpha.cos(), alpha.sin());
            let gx = [c, -s];
            let gy = [s, c];
            let xe = gx[0] * (x - x0) + gx[1] * (y - y0);
            let ye = gy[0] * (x - x0) + gy[1] * (y - y0);
            let (ka, kb) = (2.0 / (a * a), 2.0 / (b * b));
            (
                xe * xe / (a * a) + ye * ye / (b * b) - 1.0,
                [
                    ka * xe * gx[0] + kb * ye * gy[0],
                    ka * xe * gx[1] + kb * ye * gy[1],
                ],
                [
                    ka * gx[0] * gx[0] + kb * gy[0] * gy[0],
                    ka * gx[0] * gx[1] + kb * gy[0] * gy[1],
                    ka * gx[1] * gx[1] + kb * gy[1] * gy[1],
                ],
            )
        }
        GvfPathKind::GvfPathSinusoid => {
            let (a, b, alpha, w, off, amp) = (p[0], p[1], p[2], p[3], p[4], p[5]);
            let gx = [alpha.sin(), -alpha.cos()];
            let gy = [-alpha.cos(), -alpha.sin()];
            let xs = gx[0] * (x - a) + gx[1] * (y - b);
            let ys = gy[0] * (x - a) + gy[1] * (y - b);
            let ang = w * xs + off;
            let k = -amp * w * ang.cos();
            let h = amp * w * w * ang.sin();
            (
                ys - amp * ang.sin(),
                [gy[0] + k * gx[0], gy[1] + k * gx[1]],
                [h * gx[0] * gx[0], h * gx[0] * gx[1], h * gx[1] * gx[1]],
            )
        }
        GvfPathKind::GvfPathCircle => unreachable!(),
    }
}

/// Paparazzi's `omega` (rad/s, counter-clockwise) at `(x, y)` with course `chi` and ground
/// speed `v`; `None` near a degenerate field.
fn pprz_omega(
    kind: GvfPathKind,
    p: &[f64],
    ke: f64,
    kn: f64,
    s: f64,
    x: f64,
    y: f64,
    chi: f64,
    v: f64,
) -> Option<f64> {
    let (e, n, h) = pprz_level_set(kind, p, x, y);
    let vel = [v * chi.sin(), v * chi.cos()];
    // The gain as Paparazzi passes it to its controller.
    let ke = if kind == GvfPathKind::GvfPathEllipse {
        ke
    } else {
        0.01 * ke
    };
    let md = [s * n[1] - ke * e * n[0], -s * n[0] - ke * e * n[1]];
    let hv = [h[0] * vel[0] + h[1] * vel[1], h[1] * vel[0] + h[2] * vel[1]];
    let nv = n[0] * vel[0] + n[1] * vel[1];
    let md_dot = [
        s * hv[1] - ke * (nv * n[0] + e * hv[0]),
        -s * hv[0] - ke * (nv * n[1] + e * hv[1]),
    ];
    let norm2 = md[0] * md[0] + md[1] * md[1];
    if norm2 < 1e-6 {
        return None;
    }
    let omega_d = (md[0] * md_dot[1] - md[1] * md_dot[0]) / norm2;
    let m = [chi.sin(), chi.cos()];
    Some(omega_d + kn * (m[0] * md[1] - m[1] * md[0]) / norm2.sqrt())
}

#[test]
fn the_law_flies_paparazzis_field() {
    let mut rng = Rng(0xdead_beef_cafe_f00d);
    let kinds = [
        GvfPathKind::GvfPathLine,
        GvfPathKind::GvfPathEllipse,
        GvfPathKind::GvfPathSinusoid,
    ];
    for kind in kinds {
        for s in [1, -1] {
            let p: Vec<f64> = match kind {
                GvfPathKind::GvfPathLine => vec![
                    rng.range(-50.0, 50.0),
                    rng.range(-50.0, 50.0),
                    rng.range(-3.0, 3.0),
                ],
                GvfPathKind::GvfPathEllipse => vec![
                    rng.range(-50.0, 50.0),
                    rng.range(-50.0, 50.0),
                    rng.range(30.0, 90.0),
                    rng.range(30.0, 90.0),
                    rng.range(-3.0, 3.0),
                ],
                // Negative amplitude and frequency too: Paparazzi allows both.
                _ => vec![
                    rng.range(-50.0, 50.0),
                    rng.range(-50.0, 50.0),
                    rng.range(-3.0, 3.0),
                    rng.range(-0.05, 0.05),
                    rng.range(-3.0, 3.0),
                    rng.range(-30.0, 30.0),
                ],
            };
            let (ke, kn) = (rng.range(0.5, 2.0), rng.range(0.5, 2.0));
            let v = 12.0;
            let mut c = gvf_ffi::gvf_f64_config_default();
            c.speed = v;
            let mut e = no_error();
            // SAFETY: pointers from live references; `p.len()` entries.
            let status = unsafe {
                gvf_f64_paparazzi(
                    &raw mut c,
                    kind as u32,
                    p.as_ptr(),
                    p.len(),
                    ke,
                    kn,
                    s,
                    &raw mut e,
                )
            };
            assert_eq!(status, GvfStatus::GvfStatusOk);
            let law = f64::init(&c, &[]).unwrap();
            let mut compared = 0;
            for _ in 0..3000 {
                let (x, y) = (rng.range(-150.0, 150.0), rng.range(-150.0, 150.0));
                let chi = rng.range(-3.2, 3.2);
                let Some(omega) = pprz_omega(kind, &p, ke, kn, f64::from(s), x, y, chi, v) else {
                    continue;
                };
                let state = GvfState {
                    position: [x, y],
                    heading: gvf_ffi::gvf_f64_heading_from_course(chi),
                };
                let ev = f64::evaluate(&law, 0.0, &state, &[], &mut []).unwrap();
                assert!(
                    (ev.rate - omega).abs() <= 1e-9 * (1.0 + omega.abs()),
                    "{kind:?} s = {s}: ours {} Paparazzi {omega} at ({x}, {y}), chi {chi}",
                    ev.rate
                );
                compared += 1;
            }
            assert!(compared > 2900, "{kind:?}: {compared}");
        }
    }
}

#[test]
fn paparazzi_parameters_are_checked() {
    let mut c = gvf_ffi::gvf_f64_config_default();
    let p = [0.0; 6];
    let (ellipse, circle, line) = (
        GvfPathKind::GvfPathEllipse,
        GvfPathKind::GvfPathCircle,
        GvfPathKind::GvfPathLine,
    );
    // (config, kind, p, n_p, s) and the refusal expected.
    let cases: [(*mut _, _, *const f64, usize, i32, _, &str); 5] = [
        (
            &raw mut c,
            ellipse,
            p.as_ptr(),
            4,
            1,
            GvfStatus::GvfStatusTooShort,
            "n_p",
        ),
        (
            &raw mut c,
            circle,
            p.as_ptr(),
            6,
            1,
            GvfStatus::GvfStatusUnknownValue,
            "kind",
        ),
        (
            &raw mut c,
            line,
            p.as_ptr(),
            3,
            0,
            GvfStatus::GvfStatusDirection,
            "s",
        ),
        (
            ptr::null_mut(),
            line,
            p.as_ptr(),
            3,
            1,
            GvfStatus::GvfStatusBadPointer,
            "config",
        ),
        (
            &raw mut c,
            line,
            ptr::null(),
            3,
            1,
            GvfStatus::GvfStatusBadPointer,
            "p",
        ),
    ];
    for (config, kind, p, n_p, s, status, name) in cases {
        let mut e = no_error();
        // SAFETY: non-null pointers come from live values, `n_p` is at most `p`'s length.
        let got =
            unsafe { gvf_f64_paparazzi(config, kind as u32, p, n_p, 1.0, 1.0, s, &raw mut e) };
        assert_eq!((got, parameter(&e).as_str()), (status, name));
    }
    // A degenerate Paparazzi ellipse is caught by init, named by our field.
    // SAFETY: pointers from live values, 5 of the 6 entries of `p`.
    let status = unsafe {
        gvf_f64_paparazzi(
            &raw mut c,
            ellipse as u32,
            p.as_ptr(),
            5,
            1.0,
            1.0,
            1,
            ptr::null_mut(),
        )
    };
    assert_eq!(status, GvfStatus::GvfStatusOk);
    c.speed = 10.0;
    let err = f64::init(&c, &[]).unwrap_err();
    assert_eq!(err.status, GvfStatus::GvfStatusNotPositive);
    assert_eq!(parameter(&err), "path.semi_axes");
}

/// A `config` pointer at every misaligned offset into a buffer (1 to 7 bytes for `double`, 1 to
/// 3 for `float`) is `BAD_POINTER` naming `config`, and nothing is written through it.
#[test]
// Misaligned on purpose: what the entry point must refuse.
#[allow(clippy::cast_ptr_alignment)]
fn a_misaligned_config_is_a_bad_pointer_and_is_not_written() {
    let line = GvfPathKind::GvfPathLine as u32;
    let size = size_of::<GvfConfig<f64>>();
    // u64 words: the buffer itself is aligned for either config.
    let mut words = vec![0_u64; size / 8 + 2];
    let p64 = [1.0_f64, 2.0, 0.3];
    let p32 = [1.0_f32, 2.0, 0.3];
    for offset in 1..align_of::<GvfConfig<f64>>() {
        words.fill(0x5a5a_5a5a_5a5a_5a5a);
        let before = words.clone();
        let mut e = no_error();
        // SAFETY: `config` points into `words`, with room for a config after `offset` bytes;
        // `p64` has 3 entries.
        let status = unsafe {
            let config = words
                .as_mut_ptr()
                .cast::<u8>()
                .add(offset)
                .cast::<GvfConfig<f64>>();
            gvf_f64_paparazzi(config, line, p64.as_ptr(), 3, 1.0, 1.0, 1, &raw mut e)
        };
        assert_eq!(
            (status, parameter(&e).as_str()),
            (GvfStatus::GvfStatusBadPointer, "config"),
            "+{offset}"
        );
        assert_eq!(
            words, before,
            "+{offset}: written through a misaligned pointer"
        );
        if offset % align_of::<GvfConfig<f32>>() != 0 {
            // SAFETY: as above, for the smaller `float` config.
            let status = unsafe {
                let config = words
                    .as_mut_ptr()
                    .cast::<u8>()
                    .add(offset)
                    .cast::<GvfConfig<f32>>();
                gvf_f32_paparazzi(config, line, p32.as_ptr(), 3, 1.0, 1.0, 1, &raw mut e)
            };
            assert_eq!(
                (status, parameter(&e).as_str()),
                (GvfStatus::GvfStatusBadPointer, "config"),
                "f32 +{offset}"
            );
            assert_eq!(words, before, "f32 +{offset}");
        }
    }
}

/// `ke < 0` and `kn <= 0`, which Paparazzi takes, are refused in Paparazzi's names, with the
/// config left as it was; `ke = 0` is Paparazzi's own no-convergence gain, taken.
#[test]
fn negative_ke_and_non_positive_kn_are_refused_by_name() {
    let ellipse = GvfPathKind::GvfPathEllipse as u32;
    let p = [0.0_f64, 0.0, 60.0, 60.0, 0.0];
    for (ke, kn, status, name) in [
        (-1.0, 1.0, GvfStatus::GvfStatusNegative, "ke"),
        (-1e-300, 1.0, GvfStatus::GvfStatusNegative, "ke"),
        (1.0, 0.0, GvfStatus::GvfStatusNotPositive, "kn"),
        (1.0, -0.0, GvfStatus::GvfStatusNotPositive, "kn"),
        (1.0, -2.0, GvfStatus::GvfStatusNotPositive, "kn"),
        (0.0, 1.0, GvfStatus::GvfStatusOk, ""),
    ] {
        let mut c = gvf_f64_config_default();
        let before = c;
        let mut e = no_error();
        // SAFETY: pointers from live values; `p` has 5 entries.
        let got =
            unsafe { gvf_f64_paparazzi(&raw mut c, ellipse, p.as_ptr(), 5, ke, kn, 1, &raw mut e) };
        assert_eq!(
            (got, parameter(&e).as_str()),
            (status, name),
            "ke {ke}, kn {kn}"
        );
        if status != GvfStatus::GvfStatusOk {
            assert_eq!(c, before);
        }
        let mut c32 = gvf_f32_config_default();
        let p32 = p.map(|x| x as f32);
        // SAFETY: as above.
        let got = unsafe {
            gvf_f32_paparazzi(
                &raw mut c32,
                ellipse,
                p32.as_ptr(),
                5,
                ke as f32,
                kn as f32,
                1,
                &raw mut e,
            )
        };
        assert_eq!(
            got,
            if ke < 0.0 && ke as f32 == 0.0 {
                GvfStatus::GvfStatusOk
            } else {
                status
            }
        );
    }
}
