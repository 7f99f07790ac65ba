//! Dual numbers: arithmetic and math.h derivatives against central differences, C values,
//! sparsity, and the dual convolution against the generic one.

use ces_runtime::learn::{declare, Dual, FaId};
use ces_runtime::prob::{direct_convolve, Scalar};

fn var(fa: FaId, x: f64) -> Dual {
    Dual::with_gradient(x, fa, vec![1.0])
}

/// `f` on a dual seeded with dx = 1 against the central difference of its value.
fn check_unary(name: &str, f: impl Fn(Dual) -> Dual, x: f64) {
    let fa = declare("x");
    let y = f(var(fa, x));
    let h = 1e-6;
    let fd = (f(Dual::constant(x + h)).value() - f(Dual::constant(x - h)).value()) / (2.0 * h);
    let d = y.gradient(fa).map_or(0.0, |g| g[0]);
    assert!(
        (d - fd).abs() <= 1e-6 * (1.0 + fd.abs()),
        "{name}'({x}) = {d}, central difference {fd}"
    );
}

/// A math function's name, the function, and where its derivative is checked.
type MathCase = (&'static str, fn(Dual) -> Dual, f64);

#[test]
fn math_functions_match_central_differences() {
    let cases: [MathCase; 17] = [
        ("sin", Dual::sin, 0.7),
        ("cos", Dual::cos, 0.7),
        ("tan", Dual::tan, 0.4),
        ("asin", Dual::asin, 0.3),
        ("acos", Dual::acos, -0.3),
        ("atan", Dual::atan, 2.0),
        ("sinh", Dual::sinh, 0.5),
        ("cosh", Dual::cosh, 0.5),
        ("tanh", Dual::tanh, 0.5),
        ("exp", Dual::exp, 1.3),
        ("log", Dual::log, 2.5),
        ("log10", Dual::log10, 2.5),
        ("sqrt", Dual::sqrt, 3.0),
        ("fabs", Dual::fabs, -1.5),
        ("pow x^2.5", |x| x.pow(2.5), 1.7),
        ("pow 2^x", |x| Dual::constant(2.0).pow(x), 1.7),
        ("x^x", |x| x.clone().pow(x), 1.7),
    ];
    for (name, f, x) in cases {
        check_unary(name, f, x);
    }
    check_unary("atan2(x, 0.5)", |x| x.atan2(0.5), 0.8);
    check_unary("atan2(0.5, x)", |x| Dual::constant(0.5).atan2(x), -0.8);
    check_unary("fmod(x, 0.3)", |x| x.fmod(0.3), 1.0);
    check_unary("fmod(1, x)", |x| Dual::constant(1.0).fmod(x), 0.3);
    check_unary(
        "(x·x + 3)/(x - 1)",
        |x| (x.clone() * x.clone() + 3.0) / (x - 1.0),
        2.5,
    );
    check_unary("1/x - 2x", |x| 1.0 / x.clone() - 2.0 * x, 0.7);
    check_unary("2 - x/4 + -x", |x| 2.0 - x.clone() / 4.0 + -x, 0.7);
    check_unary(
        "compound assignment",
        |x| {
            let mut y = x.clone();
            y *= x.clone();
            y += 1.0;
            y /= &x;
            y -= x;
            y
        },
        1.9,
    );
}

#[test]
fn values_follow_c() {
    let c = |x: f64| Dual::constant(x);
    assert_eq!(c(-7.5).fmod(2.0).value(), -1.5);
    assert_eq!(c(-2.5).floor().value(), -3.0);
    assert_eq!(c(-2.5).ceil().value(), -2.0);
    assert!(c(-1.0).sqrt().value().is_nan());
    assert!(c(-1.0).log().value().is_nan());
    assert_eq!(
        c(-8.0).pow(1.0 / 3.0).value().is_nan(),
        (-8.0f64).powf(1.0 / 3.0).is_nan()
    );
    assert_eq!(c(-2.0).pow(3.0).value(), -8.0);
    assert_eq!(c(1.0).atan2(-1.0).value(), 1.0f64.atan2(-1.0));
}

#[test]
fn a_negative_base_with_a_constant_exponent_keeps_a_finite_gradient() {
    let fa = declare("x");
    let y = var(fa, -2.0).pow(3.0);
    assert_eq!(y.value(), -8.0);
    assert_eq!(y.gradient(fa), Some(&[12.0][..]));
}

#[test]
fn floor_and_ceil_drop_the_gradient() {
    let fa = declare("x");
    assert!(var(fa, 1.5).floor().is_constant());
    assert!(var(fa, 1.5).ceil().is_constant());
}

#[test]
fn gradients_of_distinct_approximators_stay_apart_and_paths_add_up() {
    let (a, b) = (declare("a"), declare("b"));
    assert_eq!(
        declare("a"),
        a,
        "declaring a name again returns the same approximator"
    );
    let x = Dual::with_gradient(2.0, a, vec![1.0, 0.0]);
    let y = Dual::with_gradient(3.0, b, vec![0.0, 0.0, 1.0]);
    // z = x·y + x: dz/da = (y + 1)·dx, dz/db = x·dy.
    let z = x.clone() * y.clone() + x;
    assert_eq!(z.value(), 8.0);
    assert_eq!(z.gradient(a), Some(&[4.0, 0.0][..]));
    assert_eq!(z.gradient(b), Some(&[0.0, 0.0, 2.0][..]));
    assert_eq!(z.depends_on().collect::<Vec<_>>(), vec![a, b]);
    let constant = Dual::constant(1.0) * Dual::from(2.0) + 3.0;
    assert!(constant.is_constant());
    assert_eq!(constant.depends_on().count(), 0);
    assert_eq!(constant, Dual::constant(5.0));
}

#[test]
fn scalar_impl_and_finiteness() {
    let fa = declare("x");
    assert_eq!(<Dual as Scalar>::one().value(), 1.0);
    assert!(<Dual as Scalar>::is_finite(&var(fa, 1.0)));
    let blown = Dual::with_gradient(1.0, fa, vec![f64::INFINITY]);
    assert!(!<Dual as Scalar>::is_finite(&blown));
}

#[test]
fn dual_convolution_matches_the_generic_one() {
    let (a, b) = (declare("a"), declare("b"));
    let xs: Vec<Dual> = (0..7)
        .map(|i| {
            let v = 0.1 + 0.05 * i as f64;
            if i % 3 == 0 {
                Dual::constant(v)
            } else {
                Dual::with_gradient(v, a, vec![i as f64, 1.0 - v])
            }
        })
        .collect();
    let ys: Vec<Dual> = (0..60)
        .map(|i| {
            let v = 0.3 + (i % 5) as f64 * 0.01;
            Dual::with_gradient(v, b, vec![v * v])
                + Dual::with_gradient(0.0, a, vec![0.5, -(i as f64)])
        })
        .collect();
    let fast = <Dual as Scalar>::convolve(&xs, &ys);
    let slow = direct_convolve(&xs, &ys);
    assert_eq!(fast.len(), slow.len());
    for (f, s) in fast.iter().zip(&slow) {
        assert!((f.value() - s.value()).abs() < 1e-12);
        for fa in [a, b] {
            let (g, h) = (f.gradient(fa).unwrap(), s.gradient(fa).unwrap());
            for (x, y) in g.iter().zip(h) {
                assert!((x - y).abs() < 1e-9 * (1.0 + y.abs()), "{x} vs {y}");
            }
        }
    }
}
