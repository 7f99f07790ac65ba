//! The numbers of the paper's Section 2, reproduced through the runtime API the way generated
//! code calls it.

use ces_runtime::prob::*;

fn assert_dist(actual: &[(i64, f64)], expected: &[(i64, f64)]) {
    assert_eq!(actual.len(), expected.len(), "{actual:?} vs {expected:?}");
    for ((v, p), (ev, ep)) in actual.iter().zip(expected) {
        assert_eq!(v, ev);
        assert!((p - ep).abs() < 1e-15, "P({v}) = {p}, expected {ep}");
    }
}

fn assert_floats(actual: &[(f64, f64)], expected: &[(f64, f64)]) {
    assert_eq!(actual.len(), expected.len(), "{actual:?} vs {expected:?}");
    for ((v, p), (ev, ep)) in actual.iter().zip(expected) {
        assert_eq!(v, ev);
        assert!((p - ep).abs() < 1e-15, "P({v}) = {p}, expected {ep}");
    }
}

/// Same cells, masses equal up to rounding.
fn assert_compounds_close(actual: &Compound, expected: &Compound) {
    assert_eq!(actual.len(), expected.len());
    for ((p, m), (q, n)) in actual.iter().zip(expected.iter()) {
        assert!(
            p.iter().zip(q).all(|(a, b)| (a - b).abs() < 1e-12),
            "{p:?} vs {q:?}"
        );
        assert!((m - n).abs() < 1e-12, "{m} vs {n} at {p:?}");
    }
}

#[test]
fn eq2_list_constant() {
    let x = ProbInt::from_list(&[(1, 0.5), (2, 0.3), (10, 0.2)]).unwrap();
    assert_dist(x.support(), &[(1, 0.5), (2, 0.3), (10, 0.2)]);
    assert_eq!(x.to_string(), "{{1, 0.5}, {2, 0.3}, {10, 0.2}}");
    // Unnormalised lists are normalised; repeated values add up.
    let y = ProbInt::from_list(&[(2, 1.0), (1, 2.0), (2, 1.0)]).unwrap();
    assert_dist(y.support(), &[(1, 0.5), (2, 0.5)]);
}

#[test]
fn eq4_sum_of_independent_ints() {
    let x = ProbInt::from_list(&[(0, 0.5), (3, 0.5)]).unwrap();
    let y = ProbInt::uniform(0, 10).unwrap();
    let z = x.map2(&y, i64::checked_add).unwrap();
    let expected: Vec<(i64, f64)> = (0..13)
        .map(|v| (v, if (3..10).contains(&v) { 0.1 } else { 0.05 }))
        .collect();
    assert_dist(z.support(), &expected);
}

#[test]
fn eq7_truncation() {
    let y = ProbFloat::from_list(&[(1.0, 0.5), (2.0, 0.3), (3.0, 0.1), (4.0, 0.1)]).unwrap();
    let x = y.trunc(0.4).unwrap();
    assert_floats(x.support(), &[(1.0, 0.625), (2.0, 0.375)]);
    assert_eq!(y.trunc(1.5), Err(Fault::ProbabilityRange(1.5)));
}

#[test]
fn eq13_and_eq14_independence() {
    let x = ProbInt::from_list(&[(0, 0.5), (1, 0.5)]).unwrap();
    let y = x.clone();
    // z = x - y with x, y independent ...
    let z = x.map2(&y, i64::checked_sub).unwrap();
    assert_dist(z.support(), &[(-1, 0.25), (0, 0.5), (1, 0.25)]);
    // ... but z = x - x is a function of one variable.
    let z = x.map(|v| Some(v - v)).unwrap();
    assert_dist(z.support(), &[(0, 1.0)]);
}

#[test]
fn eq16_probloop_with_two_outputs() {
    let x = ProbInt::from_list(&[(1, 0.2), (2, 0.8)]).unwrap();
    let y = ProbInt::from_list(&[(10, 0.5), (20, 0.5)]).unwrap();
    let (mut x_out, mut z_out) = (IntAccum::new(), IntAccum::new());
    for &(xv, wx) in x.support() {
        for &(yv, wy) in y.support() {
            let w = wx * wy;
            if 10 * xv - 1 > yv {
                z_out.add(1, w);
            } else {
                z_out.add(0, w);
                x_out.add(5, w);
            }
        }
    }
    assert_dist(z_out.finish().unwrap().support(), &[(0, 0.6), (1, 0.4)]);
    assert_dist(x_out.finish().unwrap().support(), &[(5, 1.0)]);
    assert_eq!(IntAccum::<f64>::new().finish(), Err(Fault::EmptyResult));
}

#[test]
fn eq17_probloop_with_a_loop_inside() {
    let x = ProbInt::from_list(&[(1, 0.7), (2, 0.3)]).unwrap();
    let mut y_out = IntAccum::new();
    for &(xv, w) in x.support() {
        let mut y = 0;
        for i in 0..xv {
            y = y + xv + i;
        }
        y_out.add(y, w);
    }
    assert_dist(y_out.finish().unwrap().support(), &[(1, 0.7), (5, 0.3)]);
}

#[test]
fn section_2_6_mixture_is_the_average() {
    let pri = [
        ProbFloat::uniform(0.0, 1.0).unwrap(),
        ProbFloat::uniform(0.5, 1.5).unwrap(),
        ProbFloat::normal(2.0, 1.0).unwrap(),
        ProbFloat::dirac(3.0),
    ];
    let index = ProbInt::from_list(&[(0, 0.25), (1, 0.25), (2, 0.25), (3, 0.25)]).unwrap();
    let pr = mixture(&index, &pri).unwrap();
    let average: f64 = pri.iter().map(ProbFloat::mean).sum::<f64>() / 4.0;
    assert!(pr.is_continuous());
    // Mixing regrids the components onto one grid: the mean moves by at most half a cell.
    let bound = pr.cell_width() / 2.0;
    assert!(
        (pr.mean() - average).abs() < bound,
        "{} vs {average}",
        pr.mean()
    );
    let total: f64 = pr.support().iter().map(|(_, p)| p).sum();
    assert!((total - 1.0).abs() < 1e-12);
    // Exact items average exactly.
    let ints = [ProbInt::dirac(0), ProbInt::dirac(4)];
    let half = ProbInt::from_list(&[(0, 0.5), (1, 0.5)]).unwrap();
    assert_dist(
        mixture(&half, &ints).unwrap().support(),
        &[(0, 0.5), (4, 0.5)],
    );
    let beyond = ProbInt::from_list(&[(0, 0.5), (2, 0.5)]).unwrap();
    assert_eq!(
        mixture(&beyond, &ints),
        Err(Fault::IndexOutOfRange { index: 2, len: 2 })
    );
}

#[test]
fn section_2_10_bayes_with_a_uniform_prior_is_plain_bayes() {
    let x: ProbFloat = ProbFloat::normal(0.0, 4.0).unwrap();
    let y = ProbFloat::normal(1.0, 1.0).unwrap();
    let prior = ProbInt::<f64>::uniform(-20, 20).unwrap().to_float();
    let z = ProbFloat::uniform(-20.0, 20.0).unwrap();
    let plain = x.bayes(&y).unwrap();
    let with_prior = x.bayes(&y).unwrap().bayes(&z.inverse().unwrap()).unwrap();
    assert!((plain.mean() - with_prior.mean()).abs() < 1e-9);
    assert!((plain.variance() - with_prior.variance()).abs() < 1e-9);
    // inverse of exact atoms is 1/p normalised.
    let skewed = ProbInt::from_list(&[(0, 0.25), (1, 0.75)]).unwrap();
    assert_dist(skewed.inverse().unwrap().support(), &[(0, 0.75), (1, 0.25)]);
    assert!(prior.len() > 1);
}

#[test]
fn prob_of_a_comparison_is_exact_for_uniform_densities() {
    for n in [1, 3, 7, 10, 100] {
        set_resolution(n).unwrap();
        let x: ProbFloat = ProbFloat::uniform(0.0, 1.0).unwrap();
        assert!(
            (x.prob(Cmp::Lt, 0.3).unwrap() - 0.3).abs() < 1e-12,
            "resolution {n}"
        );
        assert!((x.prob(Cmp::Ge, 0.3).unwrap() - 0.7).abs() < 1e-12);
        assert_eq!(x.prob(Cmp::Eq, 0.3).unwrap(), 0.0);
        let y = ProbFloat::uniform(0.0, 1.0).unwrap();
        let less = x.compare(&y, Cmp::Lt);
        assert!((less.prob_true() - 0.5).abs() < 1e-12);
    }
    set_resolution(10).unwrap();
    let a = ProbInt::from_list(&[(1, 0.5), (2, 0.5)]).unwrap();
    let b = ProbInt::dirac(2);
    assert_dist(a.compare(&b, Cmp::Le).support(), &[(1, 1.0)]);
    assert_dist(a.compare(&b, Cmp::Lt).support(), &[(0, 0.5), (1, 0.5)]);
    assert_dist(a.compare(&b, Cmp::Ne).support(), &[(0, 0.5), (1, 0.5)]);
}

#[test]
fn constants_and_conversions() {
    set_resolution(10).unwrap();
    assert_eq!(
        ProbFloat::<f64>::uniform(2.0, 2.0).unwrap().support(),
        &[(2.0, 1.0)]
    );
    assert_eq!(
        ProbFloat::<f64>::normal(2.0, 0.0).unwrap().support(),
        &[(2.0, 1.0)]
    );
    assert_eq!(
        ProbFloat::<f64>::uniform(1.0, 0.0),
        Err(Fault::EmptyInterval)
    );
    assert_eq!(
        ProbFloat::<f64>::normal(0.0, -1.0),
        Err(Fault::NegativeVariance)
    );
    assert_eq!(ProbFloat::<f64>::try_dirac(f64::NAN), Err(Fault::NotFinite));
    let u = ProbFloat::<f64>::uniform(0.0, 10.0).unwrap();
    assert_eq!(u.len(), 10);
    assert!((u.mean() - 5.0).abs() < 1e-12);
    assert!((u.variance() - 100.0 / 12.0).abs() < 1e-9);
    assert!((u.median() - 5.0).abs() < 1e-12);
    assert_dist(
        ProbFloat::<f64>::uniform(0.0, 2.0)
            .unwrap()
            .to_int()
            .unwrap()
            .support(),
        &[(0, 0.5), (1, 0.5)],
    );
    set_resolution(3).unwrap();
    let around_zero = ProbFloat::<f64>::uniform(-1.5, 1.5)
        .unwrap()
        .to_int()
        .unwrap();
    let third = 1.0 / 3.0;
    let sixth = third / 2.0;
    let s = around_zero.support();
    assert_eq!(s.iter().map(|(v, _)| *v).collect::<Vec<_>>(), [-1, 0, 1]);
    for ((_, p), e) in s.iter().zip([sixth, 2.0 * third, sixth]) {
        assert!((p - e).abs() < 1e-12);
    }
    set_resolution(10).unwrap();
    let n: ProbInt = ProbInt::normal(0.0, 1.0).unwrap();
    assert!((n.mean()).abs() < 1e-12);
    assert_eq!(n.ml(), 0.0);
    assert!((n.support()[6].1 - 0.382_924_922_548_026).abs() < 1e-9);
    assert_eq!(
        ProbInt::from_list(&[(0, 0.5), (1, 0.5)]).unwrap().median(),
        0.0
    );
    assert_eq!(ProbInt::from_list(&[(0, 0.5), (1, 0.5)]).unwrap().ml(), 0.0);
    assert_eq!(
        ProbInt::from_list(&[(0, 0.25), (7, 0.75)])
            .unwrap()
            .prob_true(),
        0.75
    );
}

#[test]
fn faults() {
    assert_eq!(
        ProbInt::from_list(&[(0, -0.1), (1, 1.0)]),
        Err(Fault::NegativeProbability)
    );
    assert_eq!(ProbInt::from_list(&[(0, 0.0)]), Err(Fault::ZeroTotal));
    assert_eq!(set_resolution(0), Err(Fault::Resolution(0)));
    let a: ProbInt = ProbInt::dirac(1);
    assert_eq!(a.bayes(&ProbInt::dirac(2)), Err(Fault::NoCommonSupport));
    assert_eq!(
        a.map2(&ProbInt::dirac(0), i64::checked_div),
        Err(Fault::DivisionByZero)
    );
    let x = ProbFloat::uniform(0.0, 1.0).unwrap();
    assert_eq!(x.div(&ProbFloat::dirac(0.0)), Err(Fault::DivisionByZero));
    let far = ProbFloat::uniform(5.0, 6.0).unwrap();
    assert_eq!(x.bayes(&far), Err(Fault::NoCommonSupport));
    let gap = ProbFloat::from_list(&[(0.0, 0.5), (3.0, 0.5)])
        .unwrap()
        .add(&x)
        .unwrap();
    assert_eq!(gap.inverse(), Err(Fault::InverseOfZero));
    let huge: ProbFloat = ProbFloat::dirac(1e308);
    assert_eq!(huge.add(&huge), Err(Fault::NotFinite));
    assert_eq!(x.map(|v| 1.0 / (v - v)), Err(Fault::NotFinite));
    assert_eq!(
        Fault::IndexOutOfRange { index: 4, len: 4 }.to_string(),
        "probabilistic array index takes the value 4, outside [0, 4)"
    );
}

/// In a generated program, `or_fault` ends the process with status 70 and a C-style
/// diagnostic.
#[test]
fn or_fault_exits_with_status_70() {
    if std::env::var_os("CES_PROB_FAULT_CHILD").is_some() {
        ces_runtime::prob::set_exit_on_fault(true);
        ProbInt::<f64>::from_list(&[(0, -1.0)]).or_fault("robot.ces", 12);
        unreachable!("or_fault returned on a fault");
    }
    let out = std::process::Command::new(std::env::current_exe().unwrap())
        .args(["--exact", "or_fault_exits_with_status_70", "--nocapture"])
        .env("CES_PROB_FAULT_CHILD", "1")
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(FAULT_STATUS));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("robot.ces:12: runtime error: negative probability in a distribution"),
        "{stderr}"
    );
}

/// Called from a Rust application, `or_fault` panics with the same diagnostic.
#[test]
fn or_fault_panics_in_an_embedding() {
    let payload = std::panic::catch_unwind(|| {
        ProbInt::<f64>::from_list(&[(0, -1.0)]).or_fault("robot.ces", 12)
    })
    .expect_err("a fault does not return");
    let message = payload
        .downcast_ref::<String>()
        .expect("a formatted message");
    assert_eq!(
        message,
        "robot.ces:12: runtime error: negative probability in a distribution"
    );
}

#[test]
fn display_uses_list_syntax() {
    set_resolution(10).unwrap();
    let f = ProbFloat::from_list(&[(0.1, 1.0), (2.5, 3.0)]).unwrap();
    assert_eq!(f.to_string(), "{{0.1, 0.25}, {2.5, 0.75}}");
    let third = ProbFloat::from_list(&[(1.0, 1.0), (2.0, 1.0), (3.0, 1.0)]).unwrap();
    assert_eq!(
        third.to_string(),
        "{{1, 0.333333}, {2, 0.333333}, {3, 0.333333}}"
    );
    let c = Compound::independent(vec![
        Marginal::Int(ProbInt::from_list(&[(0, 0.5), (1, 0.5)]).unwrap()),
        Marginal::Float(ProbFloat::dirac(2.5)),
    ])
    .unwrap();
    assert_eq!(c.to_string(), "{{{0, 2.5}, 0.5}, {{1, 2.5}, 0.5}}");
}

#[test]
fn compounds() {
    set_resolution(10).unwrap();
    use DimKind::{Float, Int};
    let c = Compound::<f64>::uniform(&[Float, Int], &[(0.0, 1.0), (0.0, 4.0)]).unwrap();
    assert_eq!(c.len(), 40);
    assert_eq!(c.cell_widths(), &[0.1, 0.0]);
    assert!(c.is_continuous());
    assert!((c.mean(0) - 0.5).abs() < 1e-12);
    assert!((c.mean(1) - 1.5).abs() < 1e-12);
    let Marginal::Int(b) = c.marginal(1) else {
        panic!("int marginal")
    };
    assert_dist(b.support(), &[(0, 0.25), (1, 0.25), (2, 0.25), (3, 0.25)]);
    // x.b = 7: the other dimension keeps its distribution.
    let d = c.set_marginal(1, Marginal::Int(ProbInt::dirac(7))).unwrap();
    assert_eq!(d.len(), 10);
    assert!((d.mean(1) - 7.0).abs() < 1e-12);
    let Marginal::Float(a) = d.marginal(0) else {
        panic!("float marginal")
    };
    assert_eq!(a.len(), 10);
    // Evidence at exact points weights them by the density there.
    let evidence = Compound::dirac(&[Float, Int], &[0.25, 2.0]);
    let post = c.bayes(&evidence).unwrap();
    assert_eq!(post.len(), 1);
    assert_eq!(post.cell(0).0, &[0.25, 2.0]);
    let outside = Compound::dirac(&[Float, Int], &[0.25, 9.0]);
    assert_eq!(c.bayes(&outside), Err(Fault::NoCommonSupport));
    // A probloop over a compound, accumulated back, reproduces it.
    let mut acc = CompoundAccum::new(&[Float, Int]);
    for (p, m) in c.iter() {
        acc.add(p, *m);
    }
    assert_compounds_close(&acc.finish(true).unwrap(), &c);
    let joint = c.bayes(&c).unwrap();
    assert!((joint.mean(0) - 0.5).abs() < 1e-12);
    let sharp = c.trunc(1.0).unwrap();
    assert_eq!(sharp.len(), 40);
    assert_compounds_close(&c.inverse().unwrap(), &c);
    let mixed = mixture(
        &ProbInt::from_list(&[(0, 0.5), (1, 0.5)]).unwrap(),
        &[c.clone(), d],
    )
    .unwrap();
    assert!((mixed.mean(1) - (1.5 + 7.0) / 2.0).abs() < 1e-12);
}

/// A compound made from the same points is the same to the bit, whatever order the hash maps
/// inside the accumulator visit their cells in (they are seeded afresh for each map): masses
/// summed in another order differ in the last bits, and a seeded run must repeat exactly.
#[test]
fn compounds_do_not_depend_on_hash_order() {
    use ces_runtime::prob::DimKind::{Float, Int};
    let build = || {
        let mut acc = CompoundAccum::new(&[Float, Int]);
        for i in 0..2000 {
            let x = (i as f64 * 0.618_033_988_7).fract();
            acc.add(&[x, (i % 7) as f64], 0.1 + (i % 13) as f64 * 0.37);
        }
        let c = acc.finish(true).unwrap();
        let shifted = c.bayes(&c).unwrap();
        (c, shifted)
    };
    let first = build();
    for _ in 0..20 {
        assert_eq!(build(), first);
    }
}

/// `#` of a narrow fine belief and a wide coarse estimate (BaLL's line 44 with its floor): the
/// estimate is spread only where the belief is, and each of the belief's cells is weighted by
/// the estimate's density there.
#[test]
fn compound_bayes_of_a_narrow_belief_and_a_wide_estimate() {
    use ces_runtime::prob::DimKind::Float;
    let weight = |x: f64, y: f64| 1.0 + x / 10.0 + y / 5.0;
    // Cells centred on 0, 10, ..., 90 in both dimensions, 10 wide.
    let mut acc = CompoundAccum::new(&[Float, Float]);
    for i in 0..10 {
        for j in 0..10 {
            let (x, y) = (10.0 * i as f64, 10.0 * j as f64);
            acc.add(&[x, y], weight(x, y));
        }
    }
    let estimate = acc.finish(true).unwrap();
    assert_eq!(estimate.cell_widths(), &[10.0, 10.0]);
    // 0.2 by 0.1 cells across the estimate's cell edge at x = 15.
    let belief = Compound::uniform(&[Float, Float], &[(14.0, 16.0), (20.0, 21.0)]).unwrap();
    let post = belief.bayes(&estimate).unwrap();
    assert_eq!(post.len(), belief.len());
    let expected: Vec<f64> = belief
        .iter()
        .map(|(p, _)| weight(10.0 * (p[0] / 10.0).round(), 20.0))
        .collect();
    let total: f64 = expected.iter().sum();
    for ((p, m), e) in post.iter().zip(&expected) {
        assert!(
            (m - e / total).abs() < 1e-9,
            "{m} vs {} at {p:?}",
            e / total
        );
    }
}
