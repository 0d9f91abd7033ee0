//! The baseline laws: each single step against a re-derivation from its source written in
//! angles (not the cross products of the implementation), the textbook behaviour of L1 and
//! NPFG, the `law` keys' validation, and the comparison sweeps' tables whatever the thread
//! count.

use std::f64::consts::{FRAC_PI_2, PI};

use gvf_core::Vec2;
use gvf_core::baseline::{Carrot, L1, Nelson, Npfg, Sensed, Track};
use gvf_sim::{Scenario, Sweep, run};
use proptest::prelude::*;

/// `a` wrapped into `(−π, π]`.
fn wrap(a: f64) -> f64 {
    let w = (a + PI).rem_euclid(2.0 * PI) - PI;
    if w <= -PI { w + 2.0 * PI } else { w }
}

fn angle(v: &Vec2<f64>) -> f64 {
    v.y.atan2(v.x)
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * (1.0 + a.abs().max(b.abs()))
}

/// A random vehicle and a random line or orbit about it.
#[derive(Clone, Debug)]
struct Case {
    s: Sensed<f64>,
    track: Track<f64>,
}

fn case() -> impl Strategy<Value = Case> {
    (
        (-500.0..500.0, -500.0..500.0, -PI..PI, 5.0..30.0),
        (-20.0..20.0, -20.0..20.0),
        (
            -PI..PI,
            -300.0..300.0,
            -300.0..300.0,
            20.0..300.0,
            any::<bool>(),
            any::<bool>(),
        ),
    )
        .prop_map(|((x, y, psi, u), (wx, wy), (chi, cx, cy, r, line, ccw))| {
            let wind = Vec2::new(wx, wy);
            let s = Sensed::new(Vec2::new(x, y), psi, u, wind, wind);
            let track = if line {
                Track::Line {
                    point: Vec2::new(cx, cy),
                    tangent: Vec2::new(chi.cos(), chi.sin()),
                }
            } else {
                Track::Orbit {
                    center: Vec2::new(cx, cy),
                    radius: r,
                    direction: if ccw { 1.0 } else { -1.0 },
                }
            };
            Case { s, track }
        })
}

/// The signed distance to a line, left positive, by angles.
fn line_error(p: &Vec2<f64>, point: &Vec2<f64>, tangent: &Vec2<f64>) -> f64 {
    let rel = p - point;
    rel.norm() * (angle(&rel) - angle(tangent)).sin()
}

/// L1 (Park, Deyst, How 2004, ArduPilot's form) in angles: on a line `r = 4πζ sin η / T`
/// (`V` cancels in `4ζ²V² sin η / L1 / V` with `L1 = ζTV/π`); the orbit's PD loiter from
/// the radial and tangential speeds `V cos(χ − γ)`, `λ V sin(χ − γ)`.
fn l1_rederived(l: &L1<f64>, c: &Case, integral: f64) -> f64 {
    let (zeta, period) = (l.damping, l.period);
    let vg = c.s.ground_velocity;
    let chi = angle(&vg);
    match c.track {
        Track::Line { point, tangent } => {
            let v = vg.norm();
            let e = line_error(&c.s.position, &point, &tangent);
            let l1 = zeta * period * v / PI;
            let limit = (PI / 4.0).sin();
            let nu1 = (e / l1).clamp(-limit, limit).asin();
            let eta = wrap(angle(&tangent) - chi) - nu1 - integral;
            4.0 * PI * zeta * eta.clamp(-FRAC_PI_2, FRAC_PI_2).sin() / period
        }
        Track::Orbit {
            center,
            radius,
            direction,
        } => {
            let v = vg.norm().max(1.0);
            let rel = c.s.position - center;
            let (d, gamma) = (rel.norm(), angle(&rel));
            let eta_cap = wrap(gamma + PI - chi).clamp(-FRAC_PI_2, FRAC_PI_2);
            let a_cap = 4.0 * zeta * zeta * v * v * eta_cap.sin() / (zeta * period * v / PI);
            let w = 2.0 * PI / period;
            let speed = vg.norm();
            let radial = speed * (chi - gamma).cos();
            let tangential = direction * speed * (chi - gamma).sin();
            let mut pd = w * w * (d - radius) + 2.0 * zeta * w * radial;
            if radial > 0.0 && tangential < 0.0 {
                pd = pd.max(0.0);
            }
            let a_loiter = direction * (pd + tangential.powi(2) / d.max(radius / 2.0));
            let capture = d > radius && direction * a_cap < direction * a_loiter;
            (if capture { a_cap } else { a_loiter }) / v
        }
    }
}

/// NPFG (Stastny & Siegwart 2019) in angles: the bearing at `χ_t − sign(e)(π/2 − θ_l)`, the
/// air-velocity reference at `χ_b + asin((w × b)/u)` where feasible, the feedback
/// `(4πζ/T) V_a sin(θ_ref − θ_air)`, the curvature feed-forward ramped in by `sin² θ_l`.
fn npfg_rederived(n: &Npfg<f64>, c: &Case) -> f64 {
    let u = c.s.airspeed;
    let w = c.s.wind;
    let vg = c.s.ground_velocity;
    let (chi_t, e, kappa) = match c.track {
        Track::Line { point, tangent } => (
            angle(&tangent),
            line_error(&c.s.position, &point, &tangent),
            0.0,
        ),
        Track::Orbit {
            center,
            radius,
            direction,
        } => {
            let rel = c.s.position - center;
            (
                angle(&rel) + direction * FRAC_PI_2,
                -direction * (rel.norm() - radius),
                direction / radius,
            )
        }
    };
    let (gs, ws, va) = (vg.norm(), w.norm(), (vg - w).norm());
    // The wind across (w × b) and along a bearing at angle `chi`.
    let wind_on = |chi: f64| {
        let from_wind = chi - angle(&w);
        (ws * from_wind.sin(), ws * from_wind.cos())
    };
    let feas = |chi: f64| {
        let (cross, along) = wind_on(chi);
        let x = if along < 0.0 { ws } else { cross.abs() };
        (FRAC_PI_2 * ((va - x) / n.airspeed_buffer).clamp(0.0, 1.0))
            .sin()
            .powi(2)
    };
    let feas_track = feas(chi_t);
    let turn = (kappa * va).abs();
    let wf = if ws > va {
        2.0
    } else {
        2.0 * (1.0 - (1.0 - (ws / va).min(1.0)).sqrt())
    };
    let plain = PI * n.roll_time_constant / n.damping;
    let lower = if turn * wf < 1e-4 {
        plain
    } else {
        4.0 * PI * n.roll_time_constant * n.damping * feas_track + (1.0 - feas_track) * plain
    };
    let bound = |tau: f64| {
        if gs > 1.0 {
            gs * tau
        } else {
            0.5 * tau * (gs * gs + 1.0)
        }
    };
    let look = |tau: f64| FRAC_PI_2 * ((e.abs() / bound(tau)).clamp(0.0, 1.0) - 1.0).powi(2);
    let mut period = n.period.max(1.5 * lower);
    if turn * wf > 1e-4 {
        let upper = 4.0 * PI * n.damping / (turn * wf * feas_track);
        if upper.is_finite() && period > upper {
            let p = look(period * n.damping).sin().powi(2);
            period = (1.5 * lower).max(upper) * p + (1.0 - p) * period;
        }
    }
    let la = look(period * n.damping);
    let side = if e < 0.0 { -1.0 } else { 1.0 };
    let chi_b = chi_t - side * (FRAC_PI_2 - la);
    let (w_cross_b, w_along_b) = wind_on(chi_b);
    let theta_ref = if w_cross_b.abs() < u && (w_along_b > 0.0 || ws < u) {
        chi_b + (w_cross_b / u).asin()
    } else {
        let b = Vec2::new(chi_b.cos(), chi_b.sin());
        angle(&(b * (ws * ws - u * u).sqrt() - w))
    };
    let gain = 4.0 * PI * n.damping / period;
    let err = wrap(theta_ref - angle(&(vg - w)));
    let a_fb = if err.abs() > FRAC_PI_2 {
        gain * va * err.signum()
    } else {
        gain * va * err.sin()
    };
    let (w_cross_t, w_along_t) = wind_on(chi_t);
    let k_here = kappa / (1.0 - kappa * e).max(kappa * 0.5);
    let along_ground = (gs * (angle(&vg) - chi_t).cos()).max(0.0);
    let ratio = 1.0 + w_along_t / (va * va - w_cross_t * w_cross_t).max(0.0).sqrt().max(1e-4);
    let a_ff = va * ratio * k_here * along_ground;
    (a_fb + feas(chi_b) * feas_track * la.sin().powi(2) * a_ff) / u
}

/// Nelson's desired course (Beard & McLain ch. 10) at `p`.
fn nelson_desired(n: &Nelson<f64>, track: &Track<f64>, p: &Vec2<f64>) -> f64 {
    match *track {
        Track::Line { point, tangent } => {
            let e = line_error(p, &point, &tangent);
            angle(&tangent) - n.chi_inf * 2.0 / PI * (n.k_line * e).atan()
        }
        Track::Orbit {
            center,
            radius,
            direction,
        } => {
            let rel = p - center;
            angle(&rel)
                + direction * (FRAC_PI_2 + (n.k_orbit * (rel.norm() - radius) / radius).atan())
        }
    }
}

/// The desired course's rate along the ground velocity (a central difference) and the sliding
/// term `−κ sat((χ − χ_d)/ε)`.
fn nelson_rederived(n: &Nelson<f64>, c: &Case) -> (f64, f64) {
    let vg = c.s.ground_velocity;
    let h = 1e-4;
    let ahead = nelson_desired(n, &c.track, &(c.s.position + vg * h));
    let behind = nelson_desired(n, &c.track, &(c.s.position - vg * h));
    let chi_d_dot = wrap(ahead - behind) / (2.0 * h);
    let chi_d = nelson_desired(n, &c.track, &c.s.position);
    let err = wrap(angle(&vg) - chi_d);
    (chi_d_dot, -n.kappa * (err / n.epsilon).clamp(-1.0, 1.0))
}

/// Carrot chasing (Sujit et al. 2014) with the carrot placed by angles.
fn carrot_rederived(k: &Carrot<f64>, c: &Case) -> f64 {
    let p = c.s.position;
    let q = match c.track {
        Track::Line { point, tangent } => {
            let rel = p - point;
            let along = rel.norm() * (angle(&rel) - angle(&tangent)).cos();
            point + tangent * (along + k.lookahead)
        }
        Track::Orbit {
            center,
            radius,
            direction,
        } => {
            let g = angle(&(p - center)) + direction * k.lookahead / radius;
            center + Vec2::new(g.cos(), g.sin()) * radius
        }
    };
    k.gain * wrap(angle(&(q - p)) - c.s.heading)
}

/// Away from the laws' switching surfaces (the sign of `e`, a vanishing speed, the centre of
/// an orbit), where the two forms may fall on different sides by rounding.
fn generic(c: &Case) -> bool {
    let far_from_centre = match c.track {
        Track::Orbit { center, .. } => (c.s.position - center).norm() > 1.0,
        Track::Line { .. } => true,
    };
    c.track.cross_track(&c.s.position).abs() > 1e-3
        && c.s.ground_velocity.norm() > 1.0
        && far_from_centre
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn l1_step_is_its_rederivation(c in case(), i in -0.1..0.1f64) {
        prop_assume!(generic(&c));
        let l = L1 { damping: 0.707, ..L1::default() };
        let got = l.command(&c.track, &c.s, i).command.rate;
        let want = l1_rederived(&l, &c, i);
        prop_assert!(close(got, want), "{got} vs {want}");
    }

    #[test]
    fn npfg_step_is_its_rederivation(c in case()) {
        prop_assume!(generic(&c));
        let n = Npfg::default();
        let got = n.command(&c.track, &c.s).rate;
        let want = npfg_rederived(&n, &c);
        prop_assert!(close(got, want), "{got} vs {want}");
    }

    #[test]
    fn nelson_step_is_its_rederivation(c in case()) {
        prop_assume!(generic(&c));
        let n = Nelson::default();
        let got = n.command(&c.track, &c.s).rate;
        let (ff, fb) = nelson_rederived(&n, &c);
        // The sliding term to 1e-12 (doubling κ doubles it alone); the feed-forward against
        // the central difference, whose error is O(h²).
        let doubled = Nelson { kappa: 2.0 * n.kappa, ..n }.command(&c.track, &c.s).rate;
        prop_assert!(close(doubled - got, fb), "{} vs {fb}", doubled - got);
        prop_assert!((got - fb - ff).abs() <= 1e-6 * (1.0 + ff.abs()), "{} vs {ff}", got - fb);
    }

    #[test]
    fn carrot_step_is_its_rederivation(c in case()) {
        prop_assume!(generic(&c));
        let k = Carrot::default();
        let got = k.command(&c.track, &c.s).rate;
        let want = carrot_rederived(&k, &c);
        prop_assert!(close(got, want), "{got} vs {want}");
    }
}

/// A line scenario (travelled toward `+x`) in a crosswind `wind_y` with `vehicles` and the
/// `[guidance]` table's `extra` lines.
fn line_scenario(wind_y: f64, duration: f64, vehicles: &str, extra: &str) -> Scenario {
    Scenario::from_toml(&format!(
        r#"
name = "t"
[simulation]
duration = {duration}
dt = 0.02
[path]
kind = "line"
angle = 0.0
direction = -1
[wind]
velocity = [0.0, {wind_y}]
[guidance]
{extra}
{vehicles}
"#
    ))
    .unwrap()
}

fn vehicle(name: &str, law: &str, y: f64, heading: f64) -> String {
    format!(
        "[[vehicles]]\nname = \"{name}\"\nlaw = \"{law}\"\nposition = [0.0, {y}]\nheading = {heading}\nspeed = 15.0\n"
    )
}

/// Park, Deyst and How's claim: at `ζ = 0.707` L1 captures a line from far off with a small
/// overshoot (here 200 m off, parallel, no wind: the overshoot past the line under 5 % of the
/// initial offset), and it converges.
#[test]
fn l1_converges_to_a_line_with_small_overshoot() {
    let s = line_scenario(
        0.0,
        200.0,
        &vehicle("l1", "l1", 200.0, 0.0),
        "[guidance.l1]\ndamping = 0.707",
    );
    let r = run(&s);
    let y: Vec<f64> = r.vehicles[0].samples.iter().map(|s| s.y).collect();
    let overshoot = -y.iter().copied().fold(f64::INFINITY, f64::min);
    println!("L1 overshoot {overshoot:.3} m of 200 m");
    assert!(overshoot < 0.05 * 200.0, "overshoot {overshoot} m");
    assert!(
        y.last().unwrap().abs() < 0.1,
        "ends {} m off",
        y.last().unwrap()
    );
    assert!(r.report.vehicles[0].metrics.convergence_time_s.is_some());
}

/// In a crosswind of 1.2 × airspeed no law at constant airspeed stays on a line; NPFG
/// (heading into the wind) drifts off it at no more than `w⊥ − u` + 5 %, L1 faster.
#[test]
fn npfg_drifts_least_in_excess_wind_and_l1_faster() {
    let (u, w) = (15.0, 18.0);
    let vehicles = vehicle("npfg", "npfg", 0.0, -FRAC_PI_2) + &vehicle("l1", "l1", 0.0, -FRAC_PI_2);
    let r = run(&line_scenario(w, 200.0, &vehicles, ""));
    let drift = |i: usize| {
        let s = &r.vehicles[i].samples;
        let (a, b) = (&s[s.len() / 2], s.last().unwrap());
        (b.y - a.y) / (b.t - a.t)
    };
    let (npfg, l1) = (drift(0), drift(1));
    println!(
        "drift: NPFG {npfg:.3} m/s, L1 {l1:.3} m/s, least possible {} m/s",
        w - u
    );
    assert!(npfg <= (w - u) * 1.05, "NPFG drifts at {npfg} m/s");
    assert!(npfg > 0.0);
    assert!(l1 > npfg * 1.05, "L1 {l1} m/s, NPFG {npfg} m/s");
}

fn error_of(text: &str) -> String {
    Scenario::from_toml(text).unwrap_err().to_string()
}

/// Unknown law, a law's table under another law, a path kind a baseline cannot fly: one
/// error naming the key.
#[test]
fn law_keys_are_validated_with_the_key_named() {
    let base = |path: &str, guidance: &str, law: &str| {
        format!(
            "name = \"t\"\n[simulation]\nduration = 1.0\ndt = 0.1\n[path]\n{path}\n{guidance}\n[[vehicles]]\nname = \"v\"\nposition = [0.0, 5.0]\nheading = 0.0\nspeed = 1.0\n{law}\n"
        )
    };
    let line = "kind = \"line\"";
    let ellipse = "kind = \"ellipse\"\nsemi_axes = [3.0, 2.0]";
    let cases = [
        (base(line, "[guidance]\nlaw = \"pid\"", ""), "guidance.law"),
        (base(line, "", "law = \"pure_pursuit\""), "vehicles[0].law"),
        (
            base(
                line,
                "[guidance]\nlaw = \"npfg\"\n[guidance.l1]\nperiod = 15.0",
                "",
            ),
            "guidance.l1",
        ),
        (
            base(
                line,
                "[guidance]\nlaw = \"l1\"\n[guidance.l1]\nroll_time_constant = 0.5",
                "",
            ),
            "guidance.l1.roll_time_constant",
        ),
        (
            base(
                line,
                "[guidance]\nlaw = \"l1\"\n[guidance.l1]\nperiod = -1.0",
                "",
            ),
            "guidance.l1.period",
        ),
        (
            base(ellipse, "[guidance]\nlaw = \"carrot\"", ""),
            "guidance.law",
        ),
        (
            base(
                "kind = \"sinusoid\"\namplitude = 1.0\nwavelength = 10.0",
                "",
                "law = \"nelson\"",
            ),
            "vehicles[0].law",
        ),
    ];
    for (text, key) in cases {
        let e = error_of(&text);
        assert!(e.starts_with(&format!("{key}:")), "{key}: {e}");
        assert!(!e.contains('\n'), "{e}");
    }
    // gvf flies every kind; a law's table is accepted where a vehicle flies the law.
    Scenario::from_toml(&base(ellipse, "[guidance]\nlaw = \"gvf\"", "")).unwrap();
    let s =
        Scenario::from_toml(&base(line, "[guidance.l1]\nperiod = 15.0", "law = \"l1\"")).unwrap();
    // A vehicle alone keeps its own law's table only.
    let two = s.spec().vehicles[0].clone();
    let mut file = s.spec().clone();
    file.vehicles.push(gvf_sim::scenario::VehicleSpec {
        name: "w".into(),
        law: Some(gvf_sim::law::LawName::Npfg),
        ..two
    });
    let s = Scenario::from_spec(file).unwrap();
    assert!(
        s.single_vehicle(1)
            .spec()
            .guidance
            .as_ref()
            .unwrap()
            .l1
            .is_none()
    );
    assert!(
        s.single_vehicle(0)
            .spec()
            .guidance
            .as_ref()
            .unwrap()
            .l1
            .is_some()
    );
}

/// The comparison sweep's table is the same on 1 and 2 threads, and every law is in it.
#[test]
fn comparison_sweep_tables_do_not_depend_on_threads() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenarios/sweeps/baselines-case2.toml");
    let text = std::fs::read_to_string(path).unwrap();
    // The same file, shorter.
    let s = Sweep::from_toml(&text.replace("duration = 450.0", "duration = 60.0")).unwrap();
    let one = super::sweep_rows(&s, 1);
    let two = super::sweep_rows(&s, 2);
    assert_eq!(one.len() as u64, s.len());
    let laws: std::collections::BTreeSet<&str> = one
        .iter()
        .map(|r| r.report.comparison.law.as_str())
        .collect();
    assert_eq!(laws.len(), 5);
    let csv = |rows: &[gvf_sim::sweep::Row]| -> Vec<String> {
        rows.iter()
            .map(|r| {
                let cells: Vec<String> =
                    r.cells().iter().map(gvf_sim::sweep::Cell::to_csv).collect();
                cells.join(",")
            })
            .collect()
    };
    assert_eq!(csv(&one), csv(&two));
}

/// Every law flies a fixed-wing model behind a 20 Hz loop as it flies the unicycle: the
/// vehicle model and the loop rate apply to any law (here each converges to the line).
#[test]
fn every_law_flies_the_fixed_wing_behind_a_digital_loop() {
    let model = "model = \"fixed-wing\"\nguidance_rate = 20.0\n";
    let vehicles: String = ["gvf", "l1", "npfg", "nelson"]
        .iter()
        .map(|law| vehicle(law, law, 150.0, 0.0) + model)
        .collect();
    let s = Scenario::from_toml(&format!(
        "name = \"t\"\n[simulation]\nduration = 150.0\ndt = 0.01\n[path]\nkind = \"line\"\nangle = 0.0\ndirection = -1\n[gains]\nk_p1 = 0.02\n[metrics]\nconvergence_tolerance = 1.0\n[guidance]\n{vehicles}"
    ))
    .unwrap();
    let r = run(&s);
    for v in &r.report.vehicles {
        assert!(
            v.objectives.o1,
            "{}: {:?}",
            v.name, v.metrics.final_distance_m
        );
        assert_eq!(
            v.plant.as_ref().map(|p| p.model.as_str()),
            Some("fixed-wing")
        );
    }
}
