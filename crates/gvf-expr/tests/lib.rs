//! Integration tests of gvf-expr (one binary): formulas against the built-in paths, every error
//! class, and the exact derivatives against central finite differences.

use gvf_core::{LevelSet, LevelSetEval, Vec2};
use gvf_expr::{ExprError, ExprPath};

/// `|a − b| ≤ tol · max(1, |a|, |b|, scale)`: relative where the numbers are large, absolute
/// where they are small; `scale` is the size of the terms that cancel to give `a`.
fn close(a: f64, b: f64, tol: f64, scale: f64) -> bool {
    (a - b).abs() <= tol * 1f64.max(a.abs()).max(b.abs()).max(scale)
}

fn assert_same(f: &LevelSetEval<f64>, g: &LevelSetEval<f64>, tol: f64, scale: f64, what: &str) {
    let pairs = [
        ("value", f.value, g.value),
        ("dx", f.gradient.x, g.gradient.x),
        ("dy", f.gradient.y, g.gradient.y),
        ("xx", f.hessian.m11, g.hessian.m11),
        ("xy", f.hessian.m12, g.hessian.m12),
        ("yx", f.hessian.m21, g.hessian.m21),
        ("yy", f.hessian.m22, g.hessian.m22),
    ];
    for (name, a, b) in pairs {
        assert!(
            close(a, b, tol, scale),
            "{what}: {name}: formula {a} vs expected {b}"
        );
    }
}

mod builtins {
    use super::*;
    use gvf_core::{Circle, Ellipse, Line, Sinusoid};
    use proptest::prelude::*;

    const TOL: f64 = 1e-12;

    proptest! {
        #[test]
        fn circle(r in 0.1f64..50.0, x in -100f64..100.0, y in -100f64..100.0) {
            let f = ExprPath::new("x^2 + y^2 - r^2", &[("r", r)]).unwrap();
            let p = Vec2::new(x, y);
            let scale = x * x + y * y + r * r;
            assert_same(&f.eval(&p), &Circle::new(r).unwrap().eval(&p), TOL, scale, "circle");
        }

        #[test]
        fn ellipse(a in 0.1f64..50.0, b in 0.1f64..50.0, x in -100f64..100.0, y in -100f64..100.0) {
            let f = ExprPath::new("(b/a)*x^2 + (a/b)*y^2 - a*b", &[("a", a), ("b", b)]).unwrap();
            let p = Vec2::new(x, y);
            let scale = (b / a) * x * x + (a / b) * y * y + a * b + b / a + a / b;
            assert_same(&f.eval(&p), &Ellipse::new(a, b).unwrap().eval(&p), TOL, scale, "ellipse");
        }

        #[test]
        fn sinusoid(
            amp in 0.0f64..30.0, k in 0.0f64..2.0, phase in -3.0f64..3.0,
            x in -100f64..100.0, y in -100f64..100.0,
        ) {
            let f = ExprPath::new("y - A*sin(k*x + phase)", &[("A", amp), ("k", k), ("phase", phase)])
                .unwrap();
            let p = Vec2::new(x, y);
            let scale = y.abs() + amp * (1.0 + k + k * k);
            let g = Sinusoid::new(amp, k, phase).unwrap().eval(&p);
            // The argument k·x + ϕ is rounded the same way in both, so the only differences
            // are in the last multiplications.
            assert_same(&f.eval(&p), &g, TOL, scale, "sinusoid");
        }

        #[test]
        fn line(
            x0 in -50f64..50.0, y0 in -50f64..50.0, th in -7f64..7.0,
            x in -100f64..100.0, y in -100f64..100.0,
        ) {
            let f = ExprPath::new(
                "-sin(theta)*(x - x0) + cos(theta)*(y - y0)",
                &[("x0", x0), ("y0", y0), ("theta", th)],
            ).unwrap();
            let p = Vec2::new(x, y);
            let scale = (x - x0).abs() + (y - y0).abs();
            let g = Line::new(Vec2::new(x0, y0), th).unwrap().eval(&p);
            assert_same(&f.eval(&p), &g, TOL, scale, "line");
        }
    }

    #[test]
    fn paper_sinusoid_with_wavelength() {
        let f = ExprPath::new("y - A*sin(2*pi*x/L)", &[("A", 20.0), ("L", 25.0)]).unwrap();
        let g = Sinusoid::new(20.0, 2.0 * std::f64::consts::PI / 25.0, 0.0).unwrap();
        for (x, y) in [(0.0, 0.0), (3.0, -4.0), (-60.0, 17.0)] {
            let p = Vec2::new(x, y);
            assert_same(&f.eval(&p), &g.eval(&p), 1e-12, 100.0, "paper sinusoid");
        }
    }
}

mod errors {
    use super::*;

    fn syntax_column(src: &str) -> usize {
        match ExprPath::new::<&str>(src, &[]) {
            Err(ExprError::Syntax { column, .. }) => column,
            other => panic!("{src:?}: expected a syntax error, got {other:?}"),
        }
    }

    #[test]
    fn syntax_errors_carry_their_column() {
        assert_eq!(syntax_column("x + * y"), 5);
        assert_eq!(syntax_column("2x"), 2);
        assert_eq!(syntax_column("sin(x"), 6);
        assert_eq!(syntax_column("x $ y"), 3);
        assert_eq!(syntax_column("(x + y))"), 8);
        assert_eq!(syntax_column(""), 1);
        assert_eq!(syntax_column("x^"), 3);
        assert_eq!(syntax_column("sin + x"), 5);
        assert_eq!(syntax_column("1.2.3"), 4);
        // Columns count characters, not bytes.
        assert_eq!(syntax_column("(x - 1) · y"), 9);
    }

    #[test]
    fn syntax_error_message() {
        let e = ExprPath::new::<&str>("x + * y", &[]).unwrap_err();
        let s = e.to_string();
        assert!(s.contains("column 5"), "{s}");
    }

    /// A 40 MB formula aborted the process (the token limit was checked after tokenising all of
    /// it); a long text of few tokens was tokenised in full. Both are refused by length first.
    #[test]
    fn long_formula_refused_before_tokenising() {
        let few_tokens = format!("x + {}", "a".repeat(100_000));
        let e = ExprPath::new::<&str>(&few_tokens, &[]).unwrap_err();
        assert!(
            matches!(&e, ExprError::Syntax { message, .. } if message.contains("too long")),
            "{e}"
        );
        let huge = "x+".repeat(20_000_000);
        let e = ExprPath::new::<&str>(&huge, &[]).unwrap_err();
        assert!(e.to_string().contains("too long"), "{e}");
        // Whitespace is not a token, but it is text.
        let blank = format!("x{}", " ".repeat(70_000));
        assert!(ExprPath::new::<&str>(&blank, &[]).is_err());
        assert!(ExprPath::new::<&str>(&format!("x{}", " ".repeat(60_000)), &[]).is_ok());
    }

    /// Messages are one line and short: no 301-digit numbers, no 100 kB names, no newline from
    /// a parameter name.
    #[test]
    fn messages_are_one_short_line() {
        let cases = [
            ExprPath::new::<&str>("x 1e300", &[]).unwrap_err(),
            ExprPath::new::<&str>(&format!("x + {}", "q".repeat(30_000)), &[]).unwrap_err(),
            ExprPath::new::<&str>("x + \u{7}", &[]).unwrap_err(),
            ExprPath::new("x", &[("a\nfake", 1.0)]).unwrap_err(),
            ExprPath::new("x", &[("1b".repeat(500), 1.0)]).unwrap_err(),
        ];
        for e in cases {
            let s = e.to_string();
            assert!(!s.contains('\n') && !s.contains('\u{7}'), "{s:?}");
            assert!(s.chars().count() < 160, "{} chars: {s}", s.chars().count());
        }
        let e = ExprPath::new::<&str>("x 1e300", &[]).unwrap_err();
        assert!(e.to_string().contains("1e300"), "{e}");
    }

    #[test]
    fn unknown_names_are_named() {
        let e = ExprPath::new("y - B*x", &[("A", 1.0)]).unwrap_err();
        assert_eq!(
            e,
            ExprError::UnknownName {
                name: "B".into(),
                column: 5
            }
        );
        assert!(e.to_string().contains("`B`"));
        let e = ExprPath::new::<&str>("abs(x) - 1", &[]).unwrap_err();
        assert_eq!(
            e,
            ExprError::UnknownName {
                name: "abs".into(),
                column: 1
            }
        );
    }

    #[test]
    fn wrong_arity() {
        let e = ExprPath::new::<&str>("1 + atan2(x)", &[]).unwrap_err();
        assert_eq!(
            e,
            ExprError::Arity {
                function: "atan2".into(),
                expected: 2,
                found: 1,
                column: 5
            }
        );
        assert!(matches!(
            ExprPath::new::<&str>("sin(x, y)", &[]),
            Err(ExprError::Arity {
                expected: 1,
                found: 2,
                ..
            })
        ));
    }

    #[test]
    fn bad_parameters() {
        for (name, v) in [
            ("x", 1.0),
            ("pi", 1.0),
            ("sin", 1.0),
            ("2a", 1.0),
            ("a", f64::NAN),
        ] {
            assert!(
                matches!(
                    ExprPath::new("x", &[(name, v)]),
                    Err(ExprError::InvalidParameter { .. })
                ),
                "{name}"
            );
        }
        assert!(matches!(
            ExprPath::new("a*x", &[("a", 1.0), ("a", 2.0)]),
            Err(ExprError::InvalidParameter { .. })
        ));
    }

    #[test]
    fn non_finite_at_a_point() {
        let ln = ExprPath::new::<&str>("ln(x) - y", &[]).unwrap();
        assert!(ln.check_finite_at(&Vec2::new(1.0, 0.0)).is_ok());
        let e = ln.check_finite_at(&Vec2::new(-1.0, 2.0)).unwrap_err();
        assert_eq!(
            e,
            ExprError::NonFinite {
                x: -1.0,
                y: 2.0,
                quantity: "value"
            }
        );
        let s = e.to_string();
        assert!(s.contains("(-1, 2)"), "{s}");

        let inv = ExprPath::new::<&str>("1/x + y", &[]).unwrap();
        assert!(matches!(
            inv.check_finite_at(&Vec2::new(0.0, 0.0)),
            Err(ExprError::NonFinite {
                quantity: "value",
                ..
            })
        ));
        // Finite value, infinite slope.
        let sq = ExprPath::new::<&str>("sqrt(x) - y", &[]).unwrap();
        assert!(matches!(
            sq.check_finite_at(&Vec2::new(0.0, 1.0)),
            Err(ExprError::NonFinite {
                quantity: "gradient",
                ..
            })
        ));
        // Finite value and slope, infinite curvature.
        let p = ExprPath::new::<&str>("x^1.5 - y", &[]).unwrap();
        assert!(matches!(
            p.check_finite_at(&Vec2::new(0.0, 1.0)),
            Err(ExprError::NonFinite {
                quantity: "Hessian",
                ..
            })
        ));
    }

    #[test]
    fn error_is_std_error() {
        fn takes(_: &dyn std::error::Error) {}
        takes(&ExprPath::new::<&str>(")", &[]).unwrap_err());
    }
}

mod derivatives {
    use super::*;
    use proptest::prelude::*;

    /// Gradient against central differences of the value, Hessian against central
    /// differences of the (exact) gradient.
    fn check_fd(f: &ExprPath, p: Vec2<f64>) {
        let h = 1e-5;
        let e = f.eval(&p);
        let (dx, dy) = (Vec2::new(h, 0.0), Vec2::new(0.0, h));
        let gx = (f.value(&(p + dx)) - f.value(&(p - dx))) / (2.0 * h);
        let gy = (f.value(&(p + dy)) - f.value(&(p - dy))) / (2.0 * h);
        let hx = (f.gradient(&(p + dx)) - f.gradient(&(p - dx))) / (2.0 * h);
        let hy = (f.gradient(&(p + dy)) - f.gradient(&(p - dy))) / (2.0 * h);
        let tol = 1e-6;
        let what = format!("{} at {p:?}", f.source());
        assert!(
            close(e.gradient.x, gx, tol, 1.0),
            "{what}: dx {} vs {gx}",
            e.gradient.x
        );
        assert!(
            close(e.gradient.y, gy, tol, 1.0),
            "{what}: dy {} vs {gy}",
            e.gradient.y
        );
        assert!(
            close(e.hessian.m11, hx.x, tol, 1.0),
            "{what}: xx {} vs {}",
            e.hessian.m11,
            hx.x
        );
        assert!(
            close(e.hessian.m21, hx.y, tol, 1.0),
            "{what}: yx {} vs {}",
            e.hessian.m21,
            hx.y
        );
        assert!(
            close(e.hessian.m12, hy.x, tol, 1.0),
            "{what}: xy {} vs {}",
            e.hessian.m12,
            hy.x
        );
        assert!(
            close(e.hessian.m22, hy.y, tol, 1.0),
            "{what}: yy {} vs {}",
            e.hessian.m22,
            hy.y
        );
        assert_eq!(e.hessian.m12, e.hessian.m21);
    }

    /// One formula per function, each with arguments kept inside its domain for |x|, |y| ≤ 1.
    const FORMULAS: &[&str] = &[
        "sin(0.7*x + 0.3*y^2)",
        "cos(x*y - 0.5*x)",
        "tan(0.4*x + 0.3*y)",
        "exp(-x^2 - 0.5*y)",
        "ln(1 + x^2 + y*y)",
        "sqrt(2 + x - y^3)",
        "asin(0.4*sin(x + y))",
        "acos(0.3*x - 0.2*x*y)",
        "atan(x*y + x)",
        "sinh(x - y/2)",
        "cosh(x*y)",
        "tanh(x + 2*y)",
        "atan2(y + 2, x + 3)",
        "atan2(y*x, 2)",
        "hypot(x + 2, y - 1)",
        "hypot(3, x*y)",
        "pow(x + 2, y)",
        "(x + 2)^(y*x)",
        "2^(x*y)",
        "e^x*pi",
        "(x + 2)^1.5 - (y + 3)^-3",
        "x^3*y^4 - x^-2 - 1/(y + 3)",
        "(x - y)/(x*y + 4)",
        "-x^2 + x*x*x - y^5/3",
        "sin(x)^2 + cos(x)^2 + sin(x)*y",
        "y - 20*sin(2*pi*x/25)",
    ];

    proptest! {
        #[test]
        fn against_central_differences(x in -1f64..1.0, y in -1f64..1.0) {
            // Keep off x = 0 for the x^-2 formula.
            let p = Vec2::new(if x.abs() < 0.05 { 0.5 } else { x }, y);
            for src in FORMULAS {
                let f = ExprPath::new::<&str>(src, &[]).unwrap();
                f.check_finite_at(&p).unwrap();
                check_fd(&f, p);
            }
        }
    }

    #[test]
    fn closed_forms() {
        // φ = x³y²: ∇φ = (3x²y², 2x³y), ∇²φ = [[6xy², 6x²y], [6x²y, 2x³]].
        let f = ExprPath::new::<&str>("x^3*y^2", &[]).unwrap();
        let (x, y) = (1.5, -2.0);
        let e = f.eval(&Vec2::new(x, y));
        let expected = LevelSetEval {
            value: x * x * x * y * y,
            gradient: Vec2::new(3.0 * x * x * y * y, 2.0 * x * x * x * y),
            hessian: gvf_core::Mat2::new(
                6.0 * x * y * y,
                6.0 * x * x * y,
                6.0 * x * x * y,
                2.0 * x * x * x,
            ),
        };
        assert_same(&e, &expected, 1e-14, 1.0, "x^3 y^2");
    }
}

mod api {
    use super::*;

    #[test]
    fn traits_and_source() {
        fn bounds<T: Clone + std::fmt::Debug + Send + Sync + LevelSet<f64>>() {}
        bounds::<ExprPath>();
        let params = vec![("r".to_owned(), 2.0)];
        let f = ExprPath::new("x^2 + y^2 - r^2", &params).unwrap();
        assert_eq!(f.source(), "x^2 + y^2 - r^2");
        assert_eq!(f.parameters()["r"], 2.0);
        let g = f.clone();
        assert_eq!(g.value(&Vec2::new(2.0, 0.0)), 0.0);
        assert!(!format!("{g:?}").is_empty());
        let _boxed: Box<dyn LevelSet<f64> + Send + Sync> = Box::new(g);
    }

    #[test]
    fn map_parameters() {
        let mut m = std::collections::BTreeMap::new();
        m.insert("A".to_owned(), 3.0);
        let f = ExprPath::with_parameters("y - A", m).unwrap();
        assert_eq!(f.value(&Vec2::new(0.0, 3.0)), 0.0);
    }

    #[test]
    fn compiles_small() {
        // x², y², then x² + y² − r² fused: three instructions, constants folded.
        let f = ExprPath::new("x^2 + y^2 - r^2", &[("r", 6.0)]).unwrap();
        assert_eq!(f.instructions(), 3);
        assert!(f.registers() <= 3, "{}", f.registers());
        // sin(x) computed once.
        let g = ExprPath::new::<&str>("sin(x)^2 + sin(x) + sin(x)*y", &[]).unwrap();
        assert_eq!(g.instructions(), 5);
    }

    #[test]
    fn trivial_formulas() {
        let c = ExprPath::new::<&str>("2*pi", &[]).unwrap();
        let e = c.eval(&Vec2::new(1.0, 1.0));
        assert_eq!(e.value, 2.0 * std::f64::consts::PI);
        assert_eq!(e.gradient, Vec2::zeros());
        let x = ExprPath::new::<&str>("x", &[]).unwrap();
        let e = x.eval(&Vec2::new(4.0, 1.0));
        assert_eq!((e.value, e.gradient), (4.0, Vec2::new(1.0, 0.0)));
        let n = ExprPath::new::<&str>("-y + -(-x)", &[]).unwrap();
        assert_eq!(n.gradient(&Vec2::new(4.0, 1.0)), Vec2::new(1.0, -1.0));
        // -x^2 is -(x^2); 2^-1 is allowed.
        let p = ExprPath::new::<&str>("-x^2 + 2^-1 + 2^3^2", &[]).unwrap();
        assert_eq!(p.value(&Vec2::new(3.0, 0.0)), -9.0 + 0.5 + 512.0);
        let sci = ExprPath::new::<&str>("1e-3*x + 2.5E2 + .5", &[]).unwrap();
        assert_eq!(sci.value(&Vec2::new(1000.0, 0.0)), 1.0 + 250.0 + 0.5);
    }

    #[test]
    fn long_chains_do_not_overflow() {
        let v = |f: &ExprPath| f.value(&Vec2::new(2.0, 0.0));
        let src = vec!["x"; 2000].join(" + ");
        assert_eq!(v(&ExprPath::new::<&str>(&src, &[]).unwrap()), 4000.0);
        let too_long = vec!["x"; 3000].join(" + ");
        assert!(matches!(
            ExprPath::new::<&str>(&too_long, &[]),
            Err(ExprError::Syntax { .. })
        ));
        // Nesting is limited, not recursed into until the stack overflows.
        let deep = format!("{}x{}", "(".repeat(2000), ")".repeat(2000));
        let negs = format!("{}x", "-".repeat(4000));
        let pows = vec!["x"; 2000].join("^");
        for src in [deep, negs, pows] {
            assert!(matches!(
                ExprPath::new::<&str>(&src, &[]),
                Err(ExprError::Syntax { .. })
            ));
        }
        let ok = format!("{}x{}", "(".repeat(100), ")".repeat(100));
        assert_eq!(v(&ExprPath::new::<&str>(&ok, &[]).unwrap()), 2.0);
    }
}

/// Fuzzing by proptest: arbitrary text (and text built from the formula alphabet, which reaches
/// deeper into the parser) never panics, and whatever parses evaluates without panicking.
/// `PROPTEST_CASES` sets the number of inputs per test (a long campaign: `PROPTEST_CASES=1000000`).
mod fuzz {
    use super::*;
    use proptest::prelude::*;

    fn config() -> ProptestConfig {
        gvf_testkit::proptest_config(20_000)
    }

    fn exercise(src: &str) {
        let params = [("A", 2.0), ("k", 0.5)];
        if let Ok(f) = ExprPath::new(src, &params) {
            for p in [
                Vec2::new(0.0, 0.0),
                Vec2::new(1.5, -2.0),
                Vec2::new(1e6, -1e-6),
            ] {
                let _ = f.eval(&p);
                let _ = f.check_finite_at(&p);
            }
        }
    }

    proptest! {
        #![proptest_config(config())]

        #[test]
        fn any_text(src in any::<String>()) {
            exercise(&src);
        }

        #[test]
        fn formula_alphabet(src in "([-+*/^(),. 0-9eExyAk]|sin|cos|tan|asin|acos|atan|atan2|sinh|cosh|tanh|exp|ln|sqrt|hypot|pow|pi|1e308|0\\.0){0,60}") {
            exercise(&src);
        }
    }
}

/// Formula curves `[x(w), y(w)]`: exact against the built-in curves, their names checked.
mod curves {
    use gvf_core::Vec2;
    use gvf_core::parametric::{Curve, Lissajous, Trefoil};
    use gvf_expr::{ExprCurve, ExprError};

    #[test]
    fn formula_curves_match_the_builtins() {
        let formula = ExprCurve::new(
            "(R + r*cos(b*w))*cos(a*w)",
            "(R + r*cos(b*w))*sin(a*w)",
            &[("R", 160.0), ("r", 80.0), ("a", 0.005), ("b", 0.0075)],
        )
        .unwrap();
        let trefoil = Trefoil::new(160.0, 80.0, 0.005, 0.0075).unwrap();
        let eight = ExprCurve::new("150*cos(w)", "80*sin(2*w)", &[] as &[(&str, f64)]).unwrap();
        let lissajous = Lissajous::new(
            Vec2::new(150.0, 80.0),
            Vec2::new(1.0, 2.0),
            Vec2::new(0.0, -std::f64::consts::FRAC_PI_2),
        )
        .unwrap();
        for i in 0..500 {
            let w = -900.0 + 3.7 * f64::from(i);
            for (f, g) in [
                (formula.eval(w), trefoil.eval(w)),
                (eight.eval(w), lissajous.eval(w)),
            ] {
                assert!((f.point - g.point).norm() < 1e-9 * (1.0 + g.point.norm()));
                assert!((f.tangent - g.tangent).norm() < 1e-9 * (1.0 + g.tangent.norm()));
                assert!((f.second - g.second).norm() < 1e-9 * (1.0 + g.second.norm()));
            }
        }
    }

    #[test]
    fn curve_names_are_checked() {
        let none: &[(&str, f64)] = &[];
        assert!(matches!(
            ExprCurve::new("x", "w", none),
            Err(ExprError::UnknownName { ref name, .. }) if name == "x"
        ));
        assert!(matches!(
            ExprCurve::new("w", "w", &[("w", 1.0)]),
            Err(ExprError::InvalidParameter { ref name, .. }) if name == "w"
        ));
        let log = ExprCurve::new("ln(w)", "w", none).unwrap();
        assert!(log.check_finite_at(1.0).is_ok());
        assert!(matches!(
            log.check_finite_at(-1.0),
            Err(ExprError::NonFinite { .. })
        ));
    }

    /// Formula curves in space `[x(w), y(w), z(w)]`: exact against the 3-D built-ins; a
    /// formula that is not finite is reported with the quantity.
    #[test]
    fn formula_curves_in_space_match_the_builtins() {
        use gvf_core::Vec3;
        use gvf_core::parametric::{Curve3, Helix, Lissajous3, TiltedEllipse};
        use gvf_expr::ExprCurve3;
        let helix = ExprCurve3::new(
            "r*cos(w)",
            "r*sin(w)",
            "z0 + c*w",
            &[("r", 150.0), ("z0", 100.0), ("c", 5.0)],
        )
        .unwrap();
        let tilted = ExprCurve3::new(
            "80*cos(w)",
            "80*sin(w)",
            "0.5*(zh + zl + (zl - zh)*sin(a - w))",
            &[("zl", 40.0), ("zh", 80.0), ("a", 0.7)],
        )
        .unwrap();
        let eight = ExprCurve3::new(
            "200*cos(w)",
            "100*cos(2*w - pi/2)",
            "120 + 20*cos(w + 0.3)",
            &[] as &[(&str, f64)],
        )
        .unwrap();
        let builtins: [Box<dyn Curve3<f64>>; 3] = [
            Box::new(Helix::new(150.0, 100.0, 5.0).unwrap()),
            Box::new(TiltedEllipse::new(80.0, 40.0, 80.0, 0.7).unwrap()),
            Box::new(
                Lissajous3::new(
                    Vec3::new(200.0, 100.0, 20.0),
                    Vec3::new(1.0, 2.0, 1.0),
                    Vec3::new(0.0, -std::f64::consts::FRAC_PI_2, 0.3),
                    120.0,
                )
                .unwrap(),
            ),
        ];
        assert_eq!(helix.sources(), ["r*cos(w)", "r*sin(w)", "z0 + c*w"]);
        for i in 0..500 {
            let w = -90.0 + 0.37 * f64::from(i);
            for (f, g) in [&helix, &tilted, &eight].into_iter().zip(&builtins) {
                let (f, g) = (f.eval(w), g.eval(w));
                assert!((f.point - g.point).norm() < 1e-9 * (1.0 + g.point.norm()));
                assert!((f.tangent - g.tangent).norm() < 1e-9 * (1.0 + g.tangent.norm()));
                assert!((f.second - g.second).norm() < 1e-9 * (1.0 + g.second.norm()));
            }
        }
        let root = ExprCurve3::new("w", "1", "sqrt(w)", &[] as &[(&str, f64)]).unwrap();
        assert!(root.check_finite_at(1.0).is_ok());
        assert!(matches!(
            root.check_finite_at(0.0),
            Err(ExprError::NonFinite {
                quantity: "first derivative",
                ..
            })
        ));
        assert!(matches!(
            ExprCurve3::new("w", "w", "z", &[] as &[(&str, f64)]),
            Err(ExprError::UnknownName { ref name, .. }) if name == "z"
        ));
    }
}
