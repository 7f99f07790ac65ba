//! Learning: the training operator fits each kind of approximator, also through downstream
//! computations and probabilistic outputs.

use core::f64::consts::PI;

use ces_runtime::learn::*;
use ces_runtime::prob::*;

/// The k-th point of a low-discrepancy sequence on [0, 1): even coverage without a RNG.
fn point(k: usize) -> f64 {
    (k as f64 * 0.618_033_988_749_895).fract()
}

fn one(x: f64) -> Vec<Dual> {
    vec![Dual::constant(x)]
}

fn out(fa: FaId, x: f64) -> f64 {
    eval_floats(fa, &FaInput::Floats(&one(x))).unwrap()[0].value()
}

/// Root-mean-square deviation of `fa` from `target` on a grid over [0, 1].
fn rms(f: impl Fn(f64) -> f64, target: impl Fn(f64) -> f64) -> f64 {
    let n = 50;
    let sum: f64 = (0..n)
        .map(|i| {
            let x = (i as f64 + 0.5) / n as f64;
            (f(x) - target(x)).powi(2)
        })
        .sum();
    (sum / n as f64).sqrt()
}

/// Fits `fa` (one FLOAT input, one FLOAT output) to `target` by `steps` training examples.
fn fit(fa: FaId, steps: usize, target: impl Fn(f64) -> f64) {
    for k in 0..steps {
        let x = point(k);
        let y = eval_floats(fa, &FaInput::Floats(&one(x))).unwrap();
        train_to(&y[..], &[target(x)][..]).unwrap();
    }
}

fn wave(x: f64) -> f64 {
    0.5 + 0.4 * (2.0 * PI * x).sin()
}

#[test]
fn neuronet_learns_xor() {
    let net = declare("xor");
    configure(net, FaKind::NeuroNet, 2, Elem::Float, 1, Elem::Float, &[]).unwrap();
    set(net, Param::StepSize, 0.1).unwrap();
    let data = [
        ([0.0, 0.0], 0.0),
        ([0.0, 1.0], 1.0),
        ([1.0, 0.0], 1.0),
        ([1.0, 1.0], 0.0),
    ];
    let sse = || -> f64 {
        data.iter()
            .map(|(x, t)| {
                let x: Vec<Dual> = x.iter().copied().map(Dual::constant).collect();
                eval_floats(net, &FaInput::Floats(&x)).unwrap()[0]
                    .error(t)
                    .unwrap()
                    .value()
            })
            .sum()
    };
    for _ in 0..3000 {
        for (x, t) in &data {
            let x: Vec<Dual> = x.iter().copied().map(Dual::constant).collect();
            let y = eval_floats(net, &FaInput::Floats(&x)).unwrap();
            train_to(&y[0], t).unwrap();
        }
    }
    let e = sse();
    assert!(e < 0.1, "XOR squared error {e}");
}

#[test]
fn radial_basis_fits_a_wave() {
    let fa = declare("rbf");
    configure(
        fa,
        FaKind::RadialBasis,
        1,
        Elem::Float,
        1,
        Elem::Float,
        &[10.0],
    )
    .unwrap();
    set(fa, Param::StepSize, 0.1).unwrap();
    fit(fa, 20_000, wave);
    let e = rms(|x| out(fa, x), wave);
    assert!(e < 0.05, "RADIALBASIS rms error {e}");
}

#[test]
fn polynomial_fits_a_wave() {
    let fa = declare("poly");
    configure(
        fa,
        FaKind::Polynomial,
        1,
        Elem::Float,
        1,
        Elem::Float,
        &[5.0],
    )
    .unwrap();
    set(fa, Param::StepSize, 0.02).unwrap();
    set(fa, Param::MaxGradient, 1.0).unwrap();
    fit(fa, 20_000, wave);
    let e = rms(|x| out(fa, x), wave);
    assert!(e < 0.06, "POLYNOMIAL rms error {e}");
}

#[test]
fn linear_fits_a_line() {
    let fa = declare("line");
    configure(fa, FaKind::Linear, 1, Elem::Float, 1, Elem::Float, &[]).unwrap();
    let line = |x: f64| 0.2 + 0.5 * x;
    fit(fa, 3000, line);
    let e = rms(|x| out(fa, x), line);
    assert!(e < 0.005, "LINEAR rms error {e}");
}

/// Only `z = 0.5·f(x) + 0.2` is trained; `f` learns what makes `z` right.
#[test]
fn a_net_learns_through_a_downstream_variable() {
    let f = declare("f");
    configure(f, FaKind::NeuroNet, 1, Elem::Float, 1, Elem::Float, &[]).unwrap();
    set(f, Param::StepSize, 0.2).unwrap();
    let g = |x: f64| 0.1 + 0.8 * x * x;
    for k in 0..15_000 {
        let x = point(k);
        let y = eval_floats(f, &FaInput::Floats(&one(x))).unwrap();
        let z = y[0].clone() * 0.5 + 0.2;
        train_to(&z, &(0.5 * g(x) + 0.2)).unwrap();
    }
    let e = rms(|x| out(f, x), g);
    assert!(e < 0.05, "rms error of f {e}");
}

/// `alpha_local = net(scan); alpha_local <- target` with a PROBFLOAT output: the density
/// concentrates around the target.
#[test]
fn probfloat_output_learns_a_location() {
    set_resolution(10).unwrap();
    let net = declare("loc");
    configure(
        net,
        FaKind::NeuroNet,
        1,
        Elem::Float,
        1,
        Elem::ProbFloat,
        &[],
    )
    .unwrap();
    set(net, Param::StepSize, 0.5).unwrap();
    let target = |x: f64| 0.1 + 0.8 * x;
    let mean = |x: f64| {
        eval_prob_float(net, &FaInput::Floats(&one(x)))
            .unwrap()
            .mean()
            .value()
    };
    let before = rms(mean, target);
    for k in 0..4000 {
        let x = point(k);
        let y = eval_prob_float(net, &FaInput::Floats(&one(x))).unwrap();
        train_to(&y, &target(x)).unwrap();
    }
    let after = rms(mean, target);
    assert!(
        after < 0.05 && after < before / 4.0,
        "rms of the mean {before} -> {after}"
    );
}

/// The gesture networks of paper 4.5: a PROBINT output trained on 0/1 labels.
#[test]
fn probint_output_learns_a_classifier() {
    let net = declare("gesture");
    configure(net, FaKind::NeuroNet, 1, Elem::Float, 1, Elem::ProbInt, &[]).unwrap();
    set(net, Param::StepSize, 0.1).unwrap();
    let label = |x: f64| i64::from(x > 0.5);
    for k in 0..4000 {
        let x = point(k);
        let y = eval_prob_int(net, &FaInput::Floats(&one(x))).unwrap();
        train_to(&y, &label(x)).unwrap();
    }
    let p1 = |x: f64| {
        eval_prob_int(net, &FaInput::Floats(&one(x)))
            .unwrap()
            .prob_true()
            .value()
    };
    assert!(
        p1(0.1) < 0.2 && p1(0.9) > 0.8,
        "P(1 | 0.1) = {}, P(1 | 0.9) = {}",
        p1(0.1),
        p1(0.9)
    );
}

/// A PROBINT output over three binary inputs learns `a && !c`. With the generic small initial
/// weights the score hardly depended on `y`, the log-odds' dependence on the input entered
/// the gradient only at third order, and the positives stayed at P = 0.5 (a saturated
/// plateau); the eq. 30 scorer's initialisation (steps in `y`) removes it.
#[test]
fn probint_output_learns_a_conjunction_with_a_negation() {
    let bits = |k: usize| [k & 1, (k >> 1) & 1, (k >> 2) & 1];
    let input = |k: usize| bits(k).map(|b| Dual::constant(b as f64));
    let label = |k: usize| i64::from(bits(k)[0] == 1 && bits(k)[2] == 0);
    // Several starts (each name draws its own), so that no lucky one passes by chance.
    for start in 0..4 {
        let net = declare(&format!("a_and_not_c_{start}"));
        configure(net, FaKind::NeuroNet, 3, Elem::Float, 1, Elem::ProbInt, &[]).unwrap();
        set(net, Param::StepSize, 0.1).unwrap();
        for _ in 0..1500 {
            for k in 0..8 {
                let y = eval_prob_int(net, &FaInput::Floats(&input(k))).unwrap();
                train_to(&y, &label(k)).unwrap();
            }
        }
        for k in 0..8 {
            let p1 = eval_prob_int(net, &FaInput::Floats(&input(k)))
                .unwrap()
                .prob_true()
                .value();
            assert!(
                (p1 - label(k) as f64).abs() < 0.1,
                "start {start}: P(1 | {:?}) = {p1}, label {}",
                bits(k),
                label(k)
            );
        }
    }
}

/// A 24-beam range scan of a corridor (walls 100 and 150 away) seen at angle `a·π`: the
/// sonar input of the corridor-angle program (paper 4.1), without noise.
fn corridor_scan(a: f64) -> Vec<Dual> {
    (0..24)
        .map(|i| {
            let s = (i as f64 * PI / 12.0 - a * PI).sin();
            let d = if s > 0.0 { 100.0 / s } else { -150.0 / s };
            Dual::constant(if s.abs() < 0.05 || d > 300.0 {
                300.0
            } else {
                d
            })
        })
        .collect()
}

/// A PROBFLOAT output of a 24-input net learns an input-dependent, peaked density: the
/// corridor angle from a scan (`alpha_local <- target`). Before the eq. 30 scorer's
/// initialisation the output learned only the marginal of the angle (the same, almost
/// uniform density for every scan; P ≈ 0.1 per cell, the ML value always the same).
#[test]
fn probfloat_output_learns_an_input_dependent_peak() {
    set_resolution(10).unwrap();
    let net = declare("corridor");
    configure(
        net,
        FaKind::NeuroNet,
        24,
        Elem::Float,
        1,
        Elem::ProbFloat,
        &[],
    )
    .unwrap();
    set(net, Param::StepSize, 0.05).unwrap();
    for k in 0..2000 {
        let a = point(k);
        let y = eval_prob_float(net, &FaInput::Floats(&corridor_scan(a))).unwrap();
        train_to(&y, &a).unwrap();
    }
    let n = 50;
    let (mut error, mut peak) = (0.0, 0.0);
    for i in 0..n {
        let a = (i as f64 + 0.5) / n as f64;
        let y = eval_prob_float(net, &FaInput::Floats(&corridor_scan(a))).unwrap();
        error += (y.ml() - a).abs() / n as f64;
        peak += y
            .support()
            .iter()
            .map(|(_, m)| m.value())
            .fold(0.0, f64::max)
            / n as f64;
    }
    // A cell is 0.1 wide: the ML cell is mostly the right one, and the density is peaked (on
    // the plateau: |ml - a| ≈ 0.32, peak mass ≈ 0.11, i.e. uniform).
    assert!(
        error < 0.06 && peak > 0.3,
        "mean |ml - a| {error}, mean peak mass {peak}"
    );
}

#[test]
fn training_leaves_approximators_without_learning_flag_alone() {
    let fa = declare("fixed");
    configure(fa, FaKind::NeuroNet, 1, Elem::Float, 1, Elem::Float, &[]).unwrap();
    let y = eval_floats(fa, &FaInput::Floats(&one(0.3))).unwrap();
    set(fa, Param::LearningFlag, 0.0).unwrap();
    let before = params(fa).unwrap();
    train_to(&y[0], &1.0).unwrap();
    assert_eq!(params(fa).unwrap(), before);
    // Without the flag, calls carry no gradient of their own.
    let y = eval_floats(fa, &FaInput::Floats(&one(0.3))).unwrap();
    assert!(y[0].is_constant());
}

#[test]
fn momentum_step_and_gradient_bounds() {
    let fa = declare("step");
    configure(fa, FaKind::Linear, 1, Elem::Float, 1, Elem::Float, &[]).unwrap();
    set(fa, Param::StepSize, 0.5).unwrap();
    set(fa, Param::Momentum, 0.5).unwrap();
    let p0 = params(fa).unwrap();
    let g = vec![3.0, 4.0];
    let error = Dual::with_gradient(1.0, fa, g.clone());
    train(&error).unwrap();
    let p1 = params(fa).unwrap();
    // v = -0.5·g.
    assert_eq!(p1, vec![p0[0] - 1.5, p0[1] - 2.0]);
    train(&error).unwrap();
    // v = 0.5·v - 0.5·g = -2.25, -3.0.
    let p2 = params(fa).unwrap();
    assert!((p2[0] - (p1[0] - 2.25)).abs() < 1e-12 && (p2[1] - (p1[1] - 3.0)).abs() < 1e-12);

    // |g| = 5 is scaled down to max_gradient 1 and up to min_gradient 10.
    set(fa, Param::Momentum, 0.0).unwrap();
    set(fa, Param::MaxGradient, 1.0).unwrap();
    train(&error).unwrap();
    let p3 = params(fa).unwrap();
    assert!((p3[0] - (p2[0] - 0.3)).abs() < 1e-12 && (p3[1] - (p2[1] - 0.4)).abs() < 1e-12);
    let small = Dual::with_gradient(1.0, fa, vec![0.03, 0.04]);
    set(fa, Param::MinGradient, 0.5).unwrap();
    train(&small).unwrap();
    let p4 = params(fa).unwrap();
    assert!((p4[0] - (p3[0] - 0.15)).abs() < 1e-12 && (p4[1] - (p3[1] - 0.2)).abs() < 1e-12);

    let blown = Dual::with_gradient(1.0, fa, vec![f64::NAN, 0.0]);
    assert_eq!(train(&blown), Err(LearnError::NotFinite));
    assert_eq!(params(fa).unwrap(), p4);
}

/// Under `Credit::FirstTeacher` an approximator learns only from the first trained variable
/// whose error depended on it: `u` depends on `a`, `v` on `a` and `b`; `v`'s steps move `b`
/// and leave `a` to `u`. Under `Credit::All` (the language's `<-`) they move both.
#[test]
fn first_teacher_credit_leaves_an_approximator_to_its_first_teacher() {
    let run = |credit: Credit| {
        std::thread::spawn(move || {
            let (a, b) = (declare("a"), declare("b"));
            for fa in [a, b] {
                configure(fa, FaKind::Linear, 1, Elem::Float, 1, Elem::Float, &[]).unwrap();
            }
            set_credit(credit);
            let before = params(a).unwrap();
            let ya = eval_floats(a, &FaInput::Floats(&one(0.5))).unwrap();
            train_named("u", &ya[..], &[ya[0].value() + 0.1][..]).unwrap();
            let after_u = params(a).unwrap();
            let yb = eval_floats(b, &FaInput::Floats(&one(0.5))).unwrap();
            let v = ya[0].clone() + yb[0].clone();
            train_named("v", &v, &0.0).unwrap();
            let moved_a = params(a).unwrap() != after_u;
            (before != after_u, moved_a, teachers())
        })
        .join()
        .unwrap()
    };
    let (u_moved_a, v_moved_a, teachers) = run(Credit::FirstTeacher);
    assert!(u_moved_a, "u teaches a");
    assert!(!v_moved_a, "v must not move u's approximator");
    assert_eq!(teachers.get("a").map(String::as_str), Some("u"));
    assert_eq!(teachers.get("b").map(String::as_str), Some("v"));
    let (_, v_moved_a, teachers) = run(Credit::All);
    assert!(
        v_moved_a,
        "under All every contributing approximator learns"
    );
    assert!(teachers.is_empty());
}
