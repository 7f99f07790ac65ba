//! Accuracy of the continuous `probfloat` representation against closed forms, at
//! `prob_dist_resolution` 10, 100 and 1000. The bar: moments within 1% at resolution
//! 100. Every case also checks that the error shrinks as the resolution grows, and bounds it at
//! each resolution a little above what was measured (the measured figures are in
//! `docs/distributions.md`; `cargo test -p ces-runtime --test prob_accuracy -- --nocapture`
//! prints them).

use core::f64::consts::{PI, SQRT_2};

use ces_runtime::prob::{self, set_resolution, Cmp, DEFAULT_RESOLUTION};

type ProbFloat = prob::ProbFloat<f64>;

const RESOLUTIONS: [i64; 3] = [10, 100, 1000];

/// Relative error, or absolute where the exact value is 0.
fn error(actual: f64, exact: f64) -> f64 {
    if exact == 0.0 {
        actual.abs()
    } else {
        ((actual - exact) / exact).abs()
    }
}

fn phi(z: f64) -> f64 {
    (-z * z / 2.0).exp() / (2.0 * PI).sqrt()
}

fn big_phi(z: f64) -> f64 {
    0.5 * libm::erfc(-z / SQRT_2)
}

/// Closed-form moments and the measured errors at each resolution.
struct Case {
    name: &'static str,
    mean: f64,
    variance: f64,
    build: fn() -> ProbFloat,
}

/// Errors of mean and variance at each resolution in `RESOLUTIONS`.
fn measure(case: &Case) -> Vec<(f64, f64)> {
    let errors: Vec<(f64, f64)> = RESOLUTIONS
        .iter()
        .map(|&n| {
            set_resolution(n).unwrap();
            let d = (case.build)();
            let total: f64 = d.support().iter().map(|(_, m)| m).sum();
            assert!((total - 1.0).abs() < 1e-9, "{}: total {total}", case.name);
            assert!(d.is_continuous(), "{}: not a density", case.name);
            let mean_error = if case.mean == 0.0 {
                (d.mean() / case.variance.sqrt()).abs()
            } else {
                error(d.mean(), case.mean)
            };
            (mean_error, error(d.variance(), case.variance))
        })
        .collect();
    set_resolution(DEFAULT_RESOLUTION as i64).unwrap();
    println!(
        "{:<28} mean error {:>9.2e} {:>9.2e} {:>9.2e}   variance error {:>9.2e} {:>9.2e} {:>9.2e}",
        case.name, errors[0].0, errors[1].0, errors[2].0, errors[0].1, errors[1].1, errors[2].1
    );
    errors
}

/// Errors bounded per resolution, within 1% at resolution 100, and not growing with the
/// resolution (a moment already exact to round-off may stay there).
fn check(case: &Case, mean_bounds: [f64; 3], variance_bounds: [f64; 3]) {
    let errors = measure(case);
    for (i, &(m, v)) in errors.iter().enumerate() {
        let n = RESOLUTIONS[i];
        assert!(
            m <= mean_bounds[i],
            "{}: mean error {m:e} at resolution {n}",
            case.name
        );
        assert!(
            v <= variance_bounds[i],
            "{}: variance error {v:e} at resolution {n}",
            case.name
        );
    }
    assert!(
        errors[1].0 <= 0.01 && errors[1].1 <= 0.01,
        "{}: above 1% at resolution 100",
        case.name
    );
    for pair in errors.windows(2) {
        let shrinks = |a: f64, b: f64| b < a || b <= 1e-12;
        assert!(
            shrinks(pair[0].0, pair[1].0),
            "{}: mean error grows: {errors:?}",
            case.name
        );
        assert!(
            shrinks(pair[0].1, pair[1].1),
            "{}: variance error grows: {errors:?}",
            case.name
        );
    }
}

fn normal(mean: f64, variance: f64) -> ProbFloat {
    ProbFloat::normal(mean, variance).unwrap()
}

fn uniform(lo: f64, hi: f64) -> ProbFloat {
    ProbFloat::uniform(lo, hi).unwrap()
}

#[test]
fn predefined_densities() {
    check(
        &Case {
            name: "NORMAL1D(1, 4)",
            mean: 1.0,
            variance: 4.0,
            build: || normal(1.0, 4.0),
        },
        [1e-12; 3],
        [0.25, 2.5e-3, 2.5e-5],
    );
    // A uniform density is represented exactly.
    let d = uniform(-1.0, 3.0);
    assert!((d.mean() - 1.0).abs() < 1e-12);
    assert!((d.variance() - 16.0 / 12.0).abs() < 1e-12);
}

#[test]
fn sum_of_two_normals() {
    check(
        &Case {
            name: "N(1,4) + N(-3,1)",
            mean: -2.0,
            variance: 5.0,
            build: || normal(1.0, 4.0).add(&normal(-3.0, 1.0)).unwrap(),
        },
        [1e-12; 3],
        [0.6, 6e-3, 6e-5],
    );
    check(
        &Case {
            name: "N(0,1) + N(0,1)",
            mean: 0.0,
            variance: 2.0,
            build: || normal(0.0, 1.0).add(&normal(0.0, 1.0)).unwrap(),
        },
        [1e-12; 3],
        [0.4, 4e-3, 4e-5],
    );
}

#[test]
fn difference_of_two_normals() {
    check(
        &Case {
            name: "N(1,4) - N(-3,1)",
            mean: 4.0,
            variance: 5.0,
            build: || normal(1.0, 4.0).sub(&normal(-3.0, 1.0)).unwrap(),
        },
        [1e-12; 3],
        [0.6, 6e-3, 6e-5],
    );
}

#[test]
fn scaling_by_a_constant() {
    check(
        &Case {
            name: "-2.5 * N(1,4)",
            mean: -2.5,
            variance: 25.0,
            build: || normal(1.0, 4.0).mul(&ProbFloat::dirac(-2.5)).unwrap(),
        },
        [1e-12; 3],
        [0.25, 2.5e-3, 2.5e-5],
    );
    check(
        &Case {
            name: "N(1,4) / 4 + 3",
            mean: 3.25,
            variance: 0.25,
            build: || {
                normal(1.0, 4.0)
                    .div(&ProbFloat::dirac(4.0))
                    .unwrap()
                    .add(&ProbFloat::dirac(3.0))
                    .unwrap()
            },
        },
        [1e-12; 3],
        [0.25, 2.5e-3, 2.5e-5],
    );
}

#[test]
fn sum_of_two_uniforms() {
    // U(0,1) + U(0,1): the triangular density on [0, 2].
    let case = Case {
        name: "U(0,1) + U(0,1)",
        mean: 1.0,
        variance: 1.0 / 6.0,
        build: || uniform(0.0, 1.0).add(&uniform(0.0, 1.0)).unwrap(),
    };
    check(&case, [1e-12; 3], [1.1e-3, 1.1e-6, 1.1e-9]);
    let cdf = |t: f64| {
        if t <= 1.0 {
            t * t / 2.0
        } else {
            1.0 - (2.0 - t) * (2.0 - t) / 2.0
        }
    };
    let mut worst = [0.0f64; 3];
    for (i, &n) in RESOLUTIONS.iter().enumerate() {
        set_resolution(n).unwrap();
        let d = (case.build)();
        // Points inside cells at every resolution (at cell edges the CDF is exact).
        for t in [0.12345, 0.7771, 1.01011, 1.41337, 1.90013] {
            let p = d.prob(Cmp::Lt, t).unwrap();
            worst[i] = worst[i].max((p - cdf(t)).abs());
        }
    }
    set_resolution(DEFAULT_RESOLUTION as i64).unwrap();
    println!(
        "U(0,1) + U(0,1) CDF         max abs error {:>9.2e} {:>9.2e} {:>9.2e}",
        worst[0], worst[1], worst[2]
    );
    assert!(
        worst[0] < 1e-3 && worst[1] < 1.5e-5 && worst[2] < 1.5e-7,
        "{worst:?}"
    );
    assert!(worst[1] < worst[0] && worst[2] < worst[1]);

    // Uniforms of different widths: U(0,1) + U(-1,2) has mean 1, variance 1/12 + 9/12. The
    // finer operand is rebinned onto the coarser cells (its mean kept).
    check(
        &Case {
            name: "U(0,1) + U(-1,2)",
            mean: 1.0,
            variance: 10.0 / 12.0,
            build: || uniform(0.0, 1.0).add(&uniform(-1.0, 2.0)).unwrap(),
        },
        [1e-12; 3],
        [3.5e-2, 3.5e-4, 3.5e-6],
    );
}

/// A dead-reckoning filter adds a small motion to a wide belief every step (Table 3's
/// `y = y + prob_transl * sin(theta)`). Binning the small summand onto the belief's cells used
/// to move its mass to a cell centre (a summand within one cell became half a cell) and to
/// add a cell's spread per step, so that the belief ran ahead and blew up.
#[test]
fn small_steps_keep_the_mean_and_do_not_diffuse() {
    // A summand narrower than a cell: 0.935 on average, not the coarse cell's centre.
    let belief = uniform(1300.0, 1500.0);
    let step = normal(0.935, 1e-4);
    let sum = belief.add(&step).unwrap();
    assert!((sum.mean() - 1400.935).abs() < 1e-9, "{}", sum.mean());
    assert!((sum.variance() - belief.variance()).abs() < 1e-3);
    // A finer summand wider than a cell: its rebinned mean stays 7.75.
    let sum = uniform(0.0, 100.0).add(&uniform(0.5, 15.0)).unwrap();
    assert!((sum.mean() - 57.75).abs() < 1e-9, "{}", sum.mean());
    // 300 steps of 10 ± 0.3 on a belief of s.d. 10: the s.d. should reach √(100 + 300·0.09)
    // = 11.3 and the mean 3300.
    let mut y = normal(300.0, 100.0);
    let step = normal(10.0, 0.09);
    for _ in 0..300 {
        y = y.add(&step).unwrap().trunc(0.01).unwrap();
    }
    assert!((y.mean() - 3300.0).abs() < 0.5, "mean {}", y.mean());
    let sd = y.variance().sqrt();
    assert!((9.0..14.0).contains(&sd), "s.d. {sd}");
}

/// A filter's prediction step adds its noisy motion, a density wider than the belief's cells,
/// every step. Each sum must add the summand's variance and no more: a sum that binned each
/// pair of cells onto the two cells it straddles added a sixth of a cell width squared every
/// time, and at the default 10 cells the heading belief of the mail robot took more spread
/// from that than from its noise. The support grows with every step, so this also covers
/// the merging of cells beyond `cell_limit()`.
#[test]
fn iterated_sums_add_the_summands_variance() {
    let belief = normal(1.3, 0.0172).bayes(&uniform(0.0, PI)).unwrap();
    let step = normal(-0.0776, 0.00776);
    let mut x = belief.clone();
    for _ in 0..10 {
        x = x.add(&step).unwrap();
    }
    let mean = belief.mean() + 10.0 * step.mean();
    let variance = belief.variance() + 10.0 * step.variance();
    assert!(
        (x.mean() - mean).abs() < 1e-6,
        "mean {} for {mean}",
        x.mean()
    );
    // Before: 1.15 for 0.117.
    assert!(
        error(x.variance(), variance) < 0.3,
        "variance {} for {variance}",
        x.variance()
    );
    // One step with operands of one cell width adds exactly.
    let one = belief.add(&belief).unwrap();
    assert!(
        error(one.variance(), 2.0 * belief.variance()) < 1e-9,
        "{}",
        one.variance()
    );
}

#[test]
fn bayes_of_two_normals() {
    // N(m1, v1) # N(m2, v2) ∝ N((m1 v2 + m2 v1) / (v1 + v2), v1 v2 / (v1 + v2)).
    let posterior =
        |m1: f64, v1: f64, m2: f64, v2: f64| ((m1 * v2 + m2 * v1) / (v1 + v2), v1 * v2 / (v1 + v2));
    let (mean, variance) = posterior(1.0, 4.0, 2.0, 1.0);
    check(
        &Case {
            name: "N(1,4) # N(2,1)",
            mean,
            variance,
            build: || normal(1.0, 4.0).bayes(&normal(2.0, 1.0)).unwrap(),
        },
        [4e-2, 2e-4, 2e-6],
        [0.3, 3.5e-3, 3.5e-5],
    );
    let (mean, variance) = posterior(0.0, 1.0, 0.5, 1.0);
    check(
        &Case {
            name: "N(0,1) # N(0.5,1)",
            mean,
            variance,
            build: || normal(0.0, 1.0).bayes(&normal(0.5, 1.0)).unwrap(),
        },
        [0.2, 1.2e-3, 2e-5],
        [0.6, 5e-3, 6e-5],
    );
}

#[test]
fn bayes_of_a_normal_and_a_uniform() {
    // N(0,1) # U(-1, 2): the standard normal truncated to [-1, 2].
    let (a, b) = (-1.0, 2.0);
    let z = big_phi(b) - big_phi(a);
    let mean = (phi(a) - phi(b)) / z;
    let variance = 1.0 + (a * phi(a) - b * phi(b)) / z - mean * mean;
    check(
        &Case {
            name: "N(0,1) # U(-1,2)",
            mean,
            variance,
            build: || normal(0.0, 1.0).bayes(&uniform(-1.0, 2.0)).unwrap(),
        },
        [5e-2, 2.5e-3, 2.5e-5],
        [0.1, 7e-4, 7e-6],
    );
}
