//! Gradients of approximator outputs, through the probabilistic operations and across
//! approximators, against central differences of the parameters.

use ces_runtime::learn::*;
use ces_runtime::prob::*;

/// Checks `f`'s gradient with respect to every parameter of every approximator in `fas`
/// against central differences. Standardisers must be frozen (see [`frozen`]) so that the
/// repeated calls compute the same function.
#[track_caller]
fn check(fas: &[FaId], f: impl Fn() -> Dual) {
    let base = f();
    assert!(
        fas.iter().any(|fa| base.gradient(*fa).is_some()),
        "the value depends on none of the approximators"
    );
    for &fa in fas {
        let p0 = params(fa).unwrap();
        let analytic = base
            .gradient(fa)
            .map_or(vec![0.0; p0.len()], <[f64]>::to_vec);
        assert_eq!(analytic.len(), p0.len());
        let h = 1e-6;
        for i in 0..p0.len() {
            let mut p = p0.clone();
            p[i] = p0[i] + h;
            set_params(fa, &p).unwrap();
            let plus = f().value();
            p[i] = p0[i] - h;
            set_params(fa, &p).unwrap();
            let minus = f().value();
            let fd = (plus - minus) / (2.0 * h);
            assert!(
                (fd - analytic[i]).abs() <= 1e-5 * (1.0 + fd.abs()),
                "{} parameter {i}: gradient {}, central difference {fd}",
                name(fa),
                analytic[i]
            );
        }
        set_params(fa, &p0).unwrap();
    }
}

/// Declares and configures an approximator with its standardiser fixed at mean 0.2, sd 0.5.
fn frozen(
    name: &str,
    kind: FaKind,
    in_dim: usize,
    in_elem: Elem,
    out_dim: usize,
    out_elem: Elem,
    extra: &[f64],
) -> FaId {
    let fa = declare(name);
    configure(fa, kind, in_dim, in_elem, out_dim, out_elem, extra).unwrap();
    set_standardiser(fa, &vec![0.2; in_dim], &vec![0.5; in_dim]).unwrap();
    fa
}

fn consts(xs: &[f64]) -> Vec<Dual> {
    xs.iter().copied().map(Dual::constant).collect()
}

/// A scalar mixing every output non-linearly, so no output's gradient can hide.
fn combine(ys: &[Dual]) -> Dual {
    ys.iter()
        .enumerate()
        .fold(Dual::constant(0.0), |acc, (k, y)| {
            acc + y.clone() * y.clone() * (k as f64 + 1.0) - y.clone() * 0.3
        })
}

#[test]
fn every_kind_with_float_inputs_and_outputs() {
    let x = consts(&[0.3, -0.4, 1.1]);
    for (kind, extra) in [
        (FaKind::NeuroNet, vec![4.0]),
        (FaKind::RadialBasis, vec![5.0]),
        (FaKind::Polynomial, vec![3.0]),
        (FaKind::Linear, vec![]),
    ] {
        let fa = frozen(kind.name(), kind, 3, Elem::Float, 2, Elem::Float, &extra);
        if kind == FaKind::Linear {
            // Keep the clipped outputs inside (0, 1), where they are differentiable.
            let mut p = params(fa).unwrap();
            p.iter_mut().for_each(|w| *w *= 0.1);
            p[3] = 0.5;
            p[7] = 0.4;
            set_params(fa, &p).unwrap();
        }
        let f = || combine(&eval_floats(fa, &FaInput::Floats(&x)).unwrap());
        check(&[fa], f);
        let out = eval_floats(fa, &FaInput::Floats(&x)).unwrap();
        assert!(out.iter().all(|y| (0.0..=1.0).contains(&y.value())));
    }
}

#[test]
fn probabilistic_inputs_average_over_their_values() {
    set_resolution(6).unwrap();
    let net = frozen(
        "pf",
        FaKind::NeuroNet,
        1,
        Elem::ProbFloat,
        2,
        Elem::Float,
        &[],
    );
    let x: ProbFloat<Dual> = ProbFloat::normal(0.3, 0.2).unwrap();
    check(&[net], || {
        combine(&eval_floats(net, &FaInput::ProbFloat(&x)).unwrap())
    });

    let ints = frozen(
        "pi",
        FaKind::RadialBasis,
        1,
        Elem::ProbInt,
        1,
        Elem::Float,
        &[3.0],
    );
    let k: ProbInt<Dual> =
        ProbInt::from_list(&[(0, Dual::from(0.2)), (2, Dual::from(0.8))]).unwrap();
    check(&[ints], || {
        combine(&eval_floats(ints, &FaInput::ProbInt(&k)).unwrap())
    });

    let pair = frozen(
        "pair",
        FaKind::Polynomial,
        2,
        Elem::ProbFloat,
        1,
        Elem::Float,
        &[2.0],
    );
    let xs: Vec<ProbFloat<Dual>> = vec![
        ProbFloat::uniform(0.0, 1.0).unwrap(),
        ProbFloat::from_list(&[(1.0, Dual::from(0.5)), (2.0, Dual::from(0.5))]).unwrap(),
    ];
    check(&[pair], || {
        combine(&eval_floats(pair, &FaInput::ProbFloats(&xs)).unwrap())
    });
    let c: Compound<Dual> =
        Compound::uniform(&[DimKind::Float, DimKind::Int], &[(0.0, 1.0), (0.0, 3.0)]).unwrap();
    check(&[pair], || {
        combine(&eval_floats(pair, &FaInput::Compound(&c)).unwrap())
    });

    // The average by hand for a two-atom input.
    let atoms: ProbFloat<Dual> =
        ProbFloat::from_list(&[(0.0, Dual::from(0.25)), (1.0, Dual::from(0.75))]).unwrap();
    let y = eval_floats(net, &FaInput::ProbFloat(&atoms)).unwrap();
    let at = |v: f64| eval_floats(net, &FaInput::ProbFloat(&ProbFloat::dirac(v))).unwrap();
    let expected = 0.25 * at(0.0)[1].value() + 0.75 * at(1.0)[1].value();
    assert!((y[1].value() - expected).abs() < 1e-12);
}

#[test]
fn probabilistic_outputs_follow_eq_30() {
    set_resolution(5).unwrap();
    let pf = frozen(
        "pf",
        FaKind::NeuroNet,
        2,
        Elem::Float,
        1,
        Elem::ProbFloat,
        &[3.0],
    );
    let x = consts(&[0.5, -0.2]);
    let y = eval_prob_float(pf, &FaInput::Floats(&x)).unwrap();
    assert_eq!(y.len(), 5);
    assert!((y.cell_width() - 0.2).abs() < 1e-12);
    assert!((y.support()[0].0 - 0.1).abs() < 1e-12);
    let total: f64 = y.support().iter().map(|(_, m)| m.value()).sum();
    assert!((total - 1.0).abs() < 1e-12);
    check(&[pf], || {
        eval_prob_float(pf, &FaInput::Floats(&x))
            .unwrap()
            .error(&0.7)
            .unwrap()
    });
    // The same scores by hand: a FLOAT-output twin would need the same parameters; instead
    // check normalisation against eq. 30's ratio of two cells.
    check(&[pf], || {
        let y = eval_prob_float(pf, &FaInput::Floats(&x)).unwrap();
        y.support()[1].1.clone() / y.support()[3].1.clone()
    });

    let pi = frozen(
        "pi",
        FaKind::NeuroNet,
        2,
        Elem::Float,
        1,
        Elem::ProbInt,
        &[],
    );
    check(&[pi], || {
        eval_prob_int(pi, &FaInput::Floats(&x))
            .unwrap()
            .error(&1.0)
            .unwrap()
    });
    let b = eval_prob_int(pi, &FaInput::Floats(&x)).unwrap();
    assert_eq!(
        b.support().iter().map(|(v, _)| *v).collect::<Vec<_>>(),
        vec![0, 1]
    );

    set_resolution(3).unwrap();
    let joint = frozen(
        "joint",
        FaKind::RadialBasis,
        1,
        Elem::ProbFloat,
        2,
        Elem::ProbFloat,
        &[4.0],
    );
    let input: ProbFloat<Dual> = ProbFloat::uniform(0.0, 1.0).unwrap();
    let c = eval_compound(joint, &FaInput::ProbFloat(&input)).unwrap();
    assert_eq!(c.len(), 9);
    assert!(c
        .cell_widths()
        .iter()
        .all(|w| (w - 1.0 / 3.0).abs() < 1e-12));
    check(&[joint], || {
        eval_compound(joint, &FaInput::ProbFloat(&input))
            .unwrap()
            .error(&[0.2, 0.8][..])
            .unwrap()
    });
    let bits = frozen(
        "bits",
        FaKind::NeuroNet,
        1,
        Elem::Float,
        2,
        Elem::ProbBool,
        &[],
    );
    let c = eval_compound(bits, &FaInput::Floats(&consts(&[0.1]))).unwrap();
    assert_eq!(c.len(), 4);
    assert_eq!(c.kinds(), &[DimKind::Int, DimKind::Int]);
}

/// A `PROBFLOAT` output on [0, 1] from two float inputs, and a second one on {0, 1}.
fn two_nets() -> (FaId, FaId, Vec<Dual>) {
    set_resolution(6).unwrap();
    let a = frozen(
        "a",
        FaKind::NeuroNet,
        2,
        Elem::Float,
        1,
        Elem::ProbFloat,
        &[3.0],
    );
    let b = frozen(
        "b",
        FaKind::NeuroNet,
        2,
        Elem::Float,
        1,
        Elem::ProbInt,
        &[2.0],
    );
    (a, b, consts(&[0.4, 0.9]))
}

#[test]
fn chains_through_distribution_operations() {
    let (a, b, x) = two_nets();
    let p = || eval_prob_float(a, &FaInput::Floats(&x)).unwrap();
    let noise: ProbFloat<Dual> = ProbFloat::uniform(0.0, 0.5).unwrap();
    let prior: ProbFloat<Dual> = ProbFloat::normal(0.5, 0.05).unwrap();
    check(&[a], || p().add(&noise).unwrap().error(&0.9).unwrap());
    check(&[a], || p().sub(&p()).unwrap().error(&0.0).unwrap());
    check(&[a], || p().bayes(&prior).unwrap().error(&0.3).unwrap());
    check(&[a], || p().bayes(&p()).unwrap().error(&0.3).unwrap());
    check(&[a], || p().inverse().unwrap().error(&0.2).unwrap());
    check(&[a], || p().trunc(0.05).unwrap().error(&0.2).unwrap());
    check(&[a], || p().mean() * p().variance());
    check(&[a], || p().compare(&noise, Cmp::Lt).prob_true());
    let three = ProbFloat::dirac(3.0);
    check(&[a], || {
        p().mul(&three)
            .unwrap()
            .to_int()
            .unwrap()
            .error(&0.0)
            .unwrap()
    });
    check(&[a], || p().mul(&p()).unwrap().error(&0.1).unwrap());
    // An atom-valued distribution against the density: `#` weights the atoms.
    let atoms: ProbFloat<Dual> =
        ProbFloat::from_list(&[(0.25, Dual::from(0.5)), (0.6, Dual::from(0.5))]).unwrap();
    check(&[a], || atoms.bayes(&p()).unwrap().error(&0.5).unwrap());
    // A mixture whose weights come from another approximator.
    let q: ProbFloat<Dual> = ProbFloat::uniform(0.2, 0.9).unwrap();
    check(&[a, b], || {
        let index = eval_prob_int(b, &FaInput::Floats(&x)).unwrap();
        mixture(&index, &[p(), q.clone()])
            .unwrap()
            .error(&0.4)
            .unwrap()
    });
}

/// Paper eqs. 28-29: `if (x > 0.5) y = 1; else y = 2;` over a probabilistic `x` has non-zero
/// gradients, through the probloop's accumulation.
#[test]
fn probloop_branches_are_differentiable() {
    let (a, _, x) = two_nets();
    let y = || {
        let p = eval_prob_float(a, &FaInput::Floats(&x)).unwrap();
        let mut acc = IntAccum::new();
        for (v, m) in p.support() {
            acc.add(if *v > 0.5 { 1 } else { 2 }, m.clone());
        }
        acc.finish().unwrap()
    };
    let e = y().error(&1.0).unwrap();
    assert!(e.gradient(a).unwrap().iter().any(|g| g.abs() > 1e-6));
    check(&[a], || y().error(&1.0).unwrap());
    // A float-valued loop body with the value depending on the input value.
    check(&[a], || {
        let p = eval_prob_float(a, &FaInput::Floats(&x)).unwrap();
        let mut acc = FloatAccum::new();
        for (v, m) in p.support() {
            acc.add(if *v > 0.5 { v * v } else { 1.0 - v }, m.clone());
        }
        acc.finish(true).unwrap().error(&0.3).unwrap()
    });
}

#[test]
fn compounds_and_marginals() {
    let (a, b, x) = two_nets();
    let joint = || {
        let p = eval_prob_float(a, &FaInput::Floats(&x)).unwrap();
        let k = eval_prob_int(b, &FaInput::Floats(&x)).unwrap();
        Compound::independent(vec![Marginal::Float(p), Marginal::Int(k)]).unwrap()
    };
    check(&[a, b], || joint().error(&[0.3, 1.0][..]).unwrap());
    check(&[a, b], || {
        joint().marginal(0).into_float().error(&0.6).unwrap()
    });
    let other: Compound<Dual> =
        Compound::uniform(&[DimKind::Float, DimKind::Int], &[(0.0, 1.0), (0.0, 2.0)]).unwrap();
    check(&[a, b], || joint().bayes(&other).unwrap().mean(0));
    check(&[a, b], || joint().inverse().unwrap().mean(0));
}

#[test]
fn a_net_feeding_another_net() {
    let first = frozen(
        "first",
        FaKind::NeuroNet,
        2,
        Elem::Float,
        3,
        Elem::Float,
        &[3.0],
    );
    let second = frozen(
        "second",
        FaKind::NeuroNet,
        3,
        Elem::Float,
        1,
        Elem::Float,
        &[2.0],
    );
    let x = consts(&[0.1, 0.7]);
    let f = || {
        let hidden = eval_floats(first, &FaInput::Floats(&x)).unwrap();
        let y = eval_floats(second, &FaInput::Floats(&hidden)).unwrap();
        y[0].error(&0.9).unwrap()
    };
    check(&[first, second], f);
    // With the second one's learning flag off, gradients still pass through it to the first.
    set(second, Param::LearningFlag, 0.0).unwrap();
    let e = f();
    assert!(e.gradient(second).is_none());
    check(&[first], f);
    // A probabilistic output feeding a probabilistic input.
    set_resolution(4).unwrap();
    let density = frozen(
        "density",
        FaKind::NeuroNet,
        2,
        Elem::Float,
        1,
        Elem::ProbFloat,
        &[2.0],
    );
    let reader = frozen(
        "reader",
        FaKind::RadialBasis,
        1,
        Elem::ProbFloat,
        1,
        Elem::Float,
        &[3.0],
    );
    check(&[density, reader], || {
        let p = eval_prob_float(density, &FaInput::Floats(&x)).unwrap();
        eval_floats(reader, &FaInput::ProbFloat(&p)).unwrap()[0]
            .error(&0.2)
            .unwrap()
    });
}

/// The corridor-angle loop of paper 4.1: `alpha = alpha # local; alpha += rotation` over
/// several time steps, trained at the end.
#[test]
fn recurrent_bayes_updates_over_time() {
    set_resolution(8).unwrap();
    let net = frozen(
        "sonar",
        FaKind::NeuroNet,
        3,
        Elem::Float,
        1,
        Elem::ProbFloat,
        &[3.0],
    );
    let scans = [
        [0.1, 0.5, 0.9],
        [0.2, 0.4, 0.8],
        [0.3, 0.3, 0.7],
        [0.4, 0.2, 0.6],
    ];
    let run = || {
        let mut alpha: ProbFloat<Dual> = ProbFloat::uniform(0.0, 1.0).unwrap();
        let step: ProbFloat<Dual> = ProbFloat::normal(0.02, 0.0004).unwrap();
        for scan in &scans {
            let local = eval_prob_float(net, &FaInput::Floats(&consts(scan))).unwrap();
            alpha = alpha.bayes(&local).unwrap();
            alpha = alpha.add(&step).unwrap();
        }
        alpha.error(&0.35).unwrap()
    };
    check(&[net], run);
}
