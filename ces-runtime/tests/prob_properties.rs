//! Property tests of the distribution runtime against a brute-force oracle: every operation on
//! exact distributions (`probint`, `probfloat` atoms, exact compounds) is recomputed here by
//! enumerating value combinations into plain vectors, and the runtime's result must match it
//! within 1e-12. After every operation the invariants of a distribution are checked: masses in
//! (0, 1], finite, summing to 1; values finite, sorted and unique. A last property feeds
//! extreme inputs (huge, tiny, infinite, NaN) to every operation, densities included: each
//! must return a valid distribution or a `Fault`, never a NaN and never a panic.

use core::cmp::Ordering;

use ces_runtime::prob::{
    self, mixture, set_resolution, Cmp, DimKind, Fault, Marginal, DEFAULT_RESOLUTION,
};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};

// Masses are `f64` here; the aliases fix the `Scalar` parameter for type inference.
type ProbInt = prob::ProbInt<f64>;
type ProbFloat = prob::ProbFloat<f64>;
type Compound = prob::Compound<f64>;
type IntAccum = prob::IntAccum<f64>;
type FloatAccum = prob::FloatAccum<f64>;
type CompoundAccum = prob::CompoundAccum<f64>;

/// Tolerance of a mass against the oracle's.
const EXACT: f64 = 1e-12;
/// Tolerance of the total mass of a distribution.
const NORMALISED: f64 = 1e-9;

/// `cases` cases from a fixed seed, so that a CI run repeats the last; `PROPTEST_CASES` and
/// `PROPTEST_RNG_SEED` in the environment explore further.
fn config(cases: u32) -> Config {
    let env = Config::default();
    let set = |var: &str| std::env::var_os(var).is_some();
    Config {
        cases: if set("PROPTEST_CASES") {
            env.cases
        } else {
            cases
        },
        rng_seed: if set("PROPTEST_RNG_SEED") {
            env.rng_seed
        } else {
            RngSeed::Fixed(1998)
        },
        // Shrunk failures are printed; no regression files are written into the source tree.
        failure_persistence: None,
        ..env
    }
}

// ---------------------------------------------------------------------------------------------
// The oracle: distributions as plain sorted vectors.
// ---------------------------------------------------------------------------------------------

type Ints = Vec<(i64, f64)>;
type Floats = Vec<(f64, f64)>;
type Points = Vec<(Vec<f64>, f64)>;

fn lexicographic(a: &[f64], b: &[f64]) -> Ordering {
    a.iter()
        .zip(b)
        .map(|(x, y)| x.total_cmp(y))
        .find(|o| o.is_ne())
        .unwrap_or(Ordering::Equal)
}

/// Weights added per value (sorted by `order`), zero totals dropped, normalised; a total that
/// is zero or not finite is the fault the runtime must report.
fn oracle_normalise<V: Clone + PartialEq>(
    weights: impl IntoIterator<Item = (V, f64)>,
    order: impl Fn(&V, &V) -> Ordering,
) -> Result<Vec<(V, f64)>, Fault> {
    let mut list: Vec<(V, f64)> = weights.into_iter().collect();
    list.sort_by(|a, b| order(&a.0, &b.0));
    let mut merged: Vec<(V, f64)> = Vec::new();
    for (v, w) in list {
        match merged.last_mut() {
            Some(last) if last.0 == v => last.1 += w,
            _ => merged.push((v, w)),
        }
    }
    merged.retain(|(_, w)| *w > 0.0);
    let total: f64 = merged.iter().map(|(_, w)| w).sum();
    if !total.is_finite() {
        return Err(Fault::NotFinite);
    }
    if total <= 0.0 {
        return Err(Fault::ZeroTotal);
    }
    Ok(merged.into_iter().map(|(v, w)| (v, w / total)).collect())
}

fn oracle_ints(weights: impl IntoIterator<Item = (i64, f64)>) -> Result<Ints, Fault> {
    oracle_normalise(weights, |a, b| a.cmp(b))
}

fn oracle_floats(weights: impl IntoIterator<Item = (f64, f64)>) -> Result<Floats, Fault> {
    oracle_normalise(weights.into_iter().map(|(v, w)| (v + 0.0, w)), |a, b| {
        a.total_cmp(b)
    })
}

fn oracle_points(weights: impl IntoIterator<Item = (Vec<f64>, f64)>) -> Result<Points, Fault> {
    oracle_normalise(
        weights
            .into_iter()
            .map(|(p, w)| (p.into_iter().map(|x| x + 0.0).collect(), w)),
        |a: &Vec<f64>, b: &Vec<f64>| lexicographic(a, b),
    )
}

/// A list as the programmer writes it: negative or non-finite probabilities are faults.
fn oracle_list<V: Clone + PartialEq>(
    list: &[(V, f64)],
    normalise: impl Fn(Vec<(V, f64)>) -> Result<Vec<(V, f64)>, Fault>,
) -> Result<Vec<(V, f64)>, Fault> {
    // The first offending entry decides the fault.
    for (_, p) in list {
        if !p.is_finite() {
            return Err(Fault::NotFinite);
        }
        if *p < 0.0 {
            return Err(Fault::NegativeProbability);
        }
    }
    normalise(list.to_vec())
}

/// The normalised product of two distributions at the values both hold.
fn oracle_bayes<V: Clone + PartialEq>(
    a: &[(V, f64)],
    b: &[(V, f64)],
    normalise: impl Fn(Vec<(V, f64)>) -> Result<Vec<(V, f64)>, Fault>,
) -> Result<Vec<(V, f64)>, Fault> {
    let product: Vec<(V, f64)> = a
        .iter()
        .flat_map(|(v, p)| {
            b.iter()
                .filter(move |(u, _)| u == v)
                .map(move |(_, q)| (v.clone(), p * q))
        })
        .collect();
    if product.is_empty() {
        return Err(Fault::NoCommonSupport);
    }
    normalise(product).map_err(|_| Fault::NoCommonSupport)
}

/// `probtrunc` as the paper defines it: values whose probability is below `bound` times the
/// largest probability are dropped, the rest renormalised.
fn oracle_trunc<V: Clone + PartialEq>(
    a: &[(V, f64)],
    bound: f64,
    normalise: impl Fn(Vec<(V, f64)>) -> Result<Vec<(V, f64)>, Fault>,
) -> Result<Vec<(V, f64)>, Fault> {
    if !(0.0..=1.0).contains(&bound) {
        return Err(Fault::ProbabilityRange(bound));
    }
    let largest = a.iter().map(|(_, p)| *p).fold(0.0, f64::max);
    normalise(
        a.iter()
            .filter(|(_, p)| *p >= bound * largest)
            .cloned()
            .collect(),
    )
}

/// Normalised `1/p`.
fn oracle_inverse<V: Clone + PartialEq>(
    a: &[(V, f64)],
    normalise: impl Fn(Vec<(V, f64)>) -> Result<Vec<(V, f64)>, Fault>,
) -> Result<Vec<(V, f64)>, Fault> {
    normalise(a.iter().map(|(v, p)| (v.clone(), 1.0 / p)).collect())
}

/// The probbool of `x cmp y` for independent exact `x` and `y`.
fn oracle_compare<V: PartialOrd>(x: &[(V, f64)], y: &[(V, f64)], cmp: Cmp) -> Ints {
    let (mut yes, mut no) = (0.0, 0.0);
    for (a, p) in x {
        for (b, q) in y {
            let holds = match cmp {
                Cmp::Lt => a < b,
                Cmp::Le => a <= b,
                Cmp::Gt => a > b,
                Cmp::Ge => a >= b,
                Cmp::Eq => a == b,
                Cmp::Ne => a != b,
            };
            if holds {
                yes += p * q;
            } else {
                no += p * q;
            }
        }
    }
    oracle_ints([(0, no), (1, yes)]).expect("a comparison keeps all the mass")
}

const CMPS: [Cmp; 6] = [Cmp::Lt, Cmp::Le, Cmp::Gt, Cmp::Ge, Cmp::Eq, Cmp::Ne];

// ---------------------------------------------------------------------------------------------
// Invariants and comparisons with the oracle.
// ---------------------------------------------------------------------------------------------

fn check_masses<'a>(masses: impl Iterator<Item = &'a f64>) {
    let mut total = 0.0;
    for &m in masses {
        assert!(
            m.is_finite() && m > 0.0 && m <= 1.0,
            "mass {m} outside (0, 1]"
        );
        total += m;
    }
    assert!((total - 1.0).abs() <= NORMALISED, "masses sum to {total}");
}

fn check_int(d: &ProbInt) {
    assert!(!d.is_empty() && !d.support().is_empty() && d.len() == d.support().len());
    check_masses(d.support().iter().map(|(_, m)| m));
    assert!(
        d.support().windows(2).all(|w| w[0].0 < w[1].0),
        "support not sorted and unique: {:?}",
        d.support()
    );
    assert!(!d.mean().is_nan() && !d.variance().is_nan());
}

fn check_float(d: &ProbFloat) {
    assert!(!d.is_empty() && !d.support().is_empty() && d.len() == d.support().len());
    check_masses(d.support().iter().map(|(_, m)| m));
    let w = d.cell_width();
    assert!(w.is_finite() && w >= 0.0, "cell width {w}");
    assert_eq!(d.is_continuous(), w > 0.0);
    assert!(
        d.support().iter().all(|(v, _)| v.is_finite()),
        "non-finite value in {:?}",
        d.support()
    );
    assert!(
        d.support().windows(2).all(|p| p[0].0 < p[1].0),
        "support not sorted and unique: {:?}",
        d.support()
    );
    if d.is_continuous() {
        // Cell centres lie on one regular grid, up to the round-off of computing them.
        let c0 = d.support()[0].0;
        let magnitude = d.support().iter().map(|(c, _)| c.abs()).fold(0.0, f64::max);
        let slack = 1e-6 + 4.0 * f64::EPSILON * magnitude / w;
        for (c, _) in d.support() {
            let t = (c - c0) / w;
            assert!(
                (t - t.round()).abs() < slack,
                "centre {c} off the grid of {c0} + k·{w}"
            );
        }
    }
    assert!(!d.mean().is_nan() && !d.variance().is_nan());
    assert!(!d.median().is_nan() && !d.ml().is_nan());
}

fn check_compound(c: &Compound) {
    assert!(!c.is_empty() && c.iter().next().is_some() && c.len() == c.iter().count());
    check_masses(c.iter().map(|(_, m)| m));
    let points: Vec<&[f64]> = c.iter().map(|(p, _)| p).collect();
    for p in &points {
        assert_eq!(p.len(), c.dims());
        for (x, kind) in p.iter().zip(c.kinds()) {
            assert!(x.is_finite(), "non-finite coordinate {x}");
            if *kind == DimKind::Int {
                assert_eq!(x.fract(), 0.0, "integer dimension holds {x}");
            }
        }
    }
    assert!(
        points
            .windows(2)
            .all(|w| lexicographic(w[0], w[1]) == Ordering::Less),
        "cells not sorted and unique"
    );
}

fn assert_ints(actual: &ProbInt, expected: &[(i64, f64)]) {
    check_int(actual);
    let got = actual.support();
    assert_eq!(
        got.iter().map(|(v, _)| *v).collect::<Vec<_>>(),
        expected.iter().map(|(v, _)| *v).collect::<Vec<_>>(),
        "support {got:?}, expected {expected:?}"
    );
    for ((v, p), (_, e)) in got.iter().zip(expected) {
        assert!((p - e).abs() <= EXACT, "P({v}) = {p}, expected {e}");
    }
}

fn assert_floats(actual: &ProbFloat, expected: &[(f64, f64)]) {
    check_float(actual);
    assert!(!actual.is_continuous(), "expected exact atoms: {actual:?}");
    let got = actual.support();
    assert_eq!(
        got.iter().map(|(v, _)| *v).collect::<Vec<_>>(),
        expected.iter().map(|(v, _)| *v).collect::<Vec<_>>(),
        "support {got:?}, expected {expected:?}"
    );
    for ((v, p), (_, e)) in got.iter().zip(expected) {
        assert!((p - e).abs() <= EXACT, "P({v}) = {p}, expected {e}");
    }
}

fn assert_points(actual: &Compound, expected: &[(Vec<f64>, f64)]) {
    check_compound(actual);
    assert!(actual.cell_widths().iter().all(|w| *w == 0.0));
    let got: Points = actual.iter().map(|(p, m)| (p.to_vec(), *m)).collect();
    assert_eq!(
        got.iter().map(|(p, _)| p.clone()).collect::<Vec<_>>(),
        expected.iter().map(|(p, _)| p.clone()).collect::<Vec<_>>(),
        "cells {got:?}, expected {expected:?}"
    );
    for ((p, m), (_, e)) in got.iter().zip(expected) {
        assert!((m - e).abs() <= EXACT, "P({p:?}) = {m}, expected {e}");
    }
}

fn same_fault(actual: Fault, expected: Fault) {
    match (actual, expected) {
        // A NaN bound is carried in the fault, and NaN != NaN.
        (Fault::ProbabilityRange(a), Fault::ProbabilityRange(e)) => {
            assert!(a == e || (a.is_nan() && e.is_nan()), "{a} vs {e}")
        }
        _ => assert_eq!(actual, expected),
    }
}

fn expect_ints(actual: Result<ProbInt, Fault>, expected: Result<Ints, Fault>) {
    match (actual, expected) {
        (Ok(a), Ok(e)) => assert_ints(&a, &e),
        (Err(a), Err(e)) => same_fault(a, e),
        (a, e) => panic!("got {a:?}, expected {e:?}"),
    }
}

fn expect_floats(actual: Result<ProbFloat, Fault>, expected: Result<Floats, Fault>) {
    match (actual, expected) {
        (Ok(a), Ok(e)) => assert_floats(&a, &e),
        (Err(a), Err(e)) => same_fault(a, e),
        (a, e) => panic!("got {a:?}, expected {e:?}"),
    }
}

fn expect_points(actual: Result<Compound, Fault>, expected: Result<Points, Fault>) {
    match (actual, expected) {
        (Ok(a), Ok(e)) => assert_points(&a, &e),
        (Err(a), Err(e)) => same_fault(a, e),
        (a, e) => panic!("got {a:?}, expected {e:?}"),
    }
}

// ---------------------------------------------------------------------------------------------
// Strategies.
// ---------------------------------------------------------------------------------------------

/// Unnormalised list weights: mostly positive, sometimes zero.
fn weight() -> impl Strategy<Value = f64> {
    prop_oneof![1 => Just(0.0), 8 => 0.001f64..10.0]
}

/// Weights as a programmer might write them, including invalid ones.
fn user_weight() -> impl Strategy<Value = f64> {
    prop_oneof![
        2 => Just(0.0),
        12 => 0.001f64..10.0,
        1 => -10.0f64..-0.001,
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
    ]
}

fn has_mass<V>(list: &[(V, f64)]) -> bool {
    list.iter().any(|(_, w)| *w > 0.0)
}

fn int_list(lo: i64, hi: i64, max_len: usize) -> impl Strategy<Value = Vec<(i64, f64)>> {
    prop::collection::vec((lo..=hi, weight()), 1..=max_len)
        .prop_filter("some mass", |l| has_mass(l))
}

fn prob_int(lo: i64, hi: i64, max_len: usize) -> impl Strategy<Value = ProbInt> {
    int_list(lo, hi, max_len).prop_map(|l| ProbInt::from_list(&l).expect("a valid list"))
}

/// Values that collide often and combine exactly (quarters), and arbitrary ones.
fn float_value() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => (-12i32..=12).prop_map(|k| f64::from(k) * 0.25),
        1 => -100.0f64..100.0,
    ]
}

fn float_list(max_len: usize) -> impl Strategy<Value = Vec<(f64, f64)>> {
    prop::collection::vec((float_value(), weight()), 1..=max_len)
        .prop_filter("some mass", |l| has_mass(l))
}

/// `probfloat` atoms, at most `max_len` of them (so products of two stay under `atom_limit()`).
fn prob_float(max_len: usize) -> impl Strategy<Value = ProbFloat> {
    float_list(max_len).prop_map(|l| ProbFloat::from_list(&l).expect("a valid list"))
}

const KINDS: [DimKind; 3] = [DimKind::Int, DimKind::Float, DimKind::Int];

/// Joint points of an `{int, float, int}` compound with few distinct coordinates.
fn point_list(max_len: usize) -> impl Strategy<Value = Vec<(Vec<f64>, f64)>> {
    let point = (-2i32..=2, -2i32..=2, -1i32..=1)
        .prop_map(|(a, b, c)| vec![f64::from(a), f64::from(b) * 0.5, f64::from(c)]);
    prop::collection::vec((point, weight()), 1..=max_len).prop_filter("some mass", |l| has_mass(l))
}

/// An exact compound built by a probloop accumulator, as generated code builds one.
fn accumulate(points: &[(Vec<f64>, f64)]) -> Result<Compound, Fault> {
    let mut acc = CompoundAccum::new(&KINDS);
    for (p, w) in points {
        acc.add(p, *w);
    }
    acc.finish(false)
}

fn compound(max_len: usize) -> impl Strategy<Value = Compound> {
    point_list(max_len).prop_map(|l| accumulate(&l).expect("points with mass"))
}

fn bound() -> impl Strategy<Value = f64> {
    prop_oneof![
        6 => 0.0f64..=1.0,
        1 => Just(0.0),
        1 => Just(1.0),
        1 => -2.0f64..-1e-9,
        1 => 1.0f64 + 1e-9..2.0,
        1 => Just(f64::NAN),
    ]
}

fn support(d: &ProbInt) -> Ints {
    d.support().to_vec()
}

fn atoms(d: &ProbFloat) -> Floats {
    d.support().to_vec()
}

/// A `probint` as `probfloat` atoms.
fn int_atoms(d: &ProbInt) -> Floats {
    d.support().iter().map(|(v, p)| (*v as f64, *p)).collect()
}

/// What an accumulator given `adds` must finish with.
fn oracle_accumulated(adds: Ints) -> Result<Ints, Fault> {
    if adds.is_empty() {
        Err(Fault::EmptyResult)
    } else {
        oracle_ints(adds)
    }
}

fn cells(c: &Compound) -> Points {
    c.iter().map(|(p, m)| (p.to_vec(), *m)).collect()
}

/// C `int`-style arithmetic of generated code: wrapping, `None` for a division by zero.
fn int_op(op: usize) -> fn(i64, i64) -> Option<i64> {
    [
        |a: i64, b: i64| Some(a.wrapping_add(b)),
        |a: i64, b: i64| Some(a.wrapping_sub(b)),
        |a: i64, b: i64| Some(a.wrapping_mul(b)),
        |a: i64, b: i64| (b != 0).then(|| a.wrapping_div(b)),
    ][op]
}

fn oracle_map2<V: Copy, R>(
    x: &[(V, f64)],
    y: &[(V, f64)],
    f: impl Fn(V, V) -> Option<R>,
) -> Result<Vec<(R, f64)>, Fault> {
    let mut out = Vec::new();
    for &(a, p) in x {
        for &(b, q) in y {
            out.push((f(a, b).ok_or(Fault::DivisionByZero)?, p * q));
        }
    }
    Ok(out)
}

// ---------------------------------------------------------------------------------------------
// probint
// ---------------------------------------------------------------------------------------------

proptest! {
    #![proptest_config(config(256))]

    #[test]
    fn int_list_constants_merge_and_normalise(
        list in prop::collection::vec((-5i64..=5, user_weight()), 0..=8)
    ) {
        expect_ints(ProbInt::from_list(&list), oracle_list(&list, oracle_ints));
    }

    #[test]
    fn int_arithmetic_matches_enumeration(
        x in prob_int(-6, 6, 7),
        y in prob_int(-6, 6, 7),
        op in 0usize..4,
    ) {
        let f = int_op(op);
        let expected = oracle_map2(x.support(), y.support(), f).and_then(oracle_ints);
        expect_ints(x.map2(&y, f), expected);
        // One operand: a function of a single variable.
        let g = |v: i64| f(v, 3 - v);
        let expected = oracle_map2(x.support(), &[(0, 1.0)], |a, _| g(a)).and_then(oracle_ints);
        expect_ints(x.map(g), expected);
    }

    #[test]
    fn int_division_by_a_possible_zero_faults(x in prob_int(-6, 6, 5), y in prob_int(-3, 3, 5)) {
        let zero = y.support().iter().any(|(v, _)| *v == 0);
        let result = x.map2(&y, int_op(3));
        prop_assert_eq!(result.is_err(), zero);
        if zero {
            prop_assert_eq!(result, Err(Fault::DivisionByZero));
        }
    }

    #[test]
    fn int_comparisons_match_enumeration(
        x in prob_int(-4, 4, 6),
        y in prob_int(-4, 4, 6),
        v in -5i64..=5,
    ) {
        for cmp in CMPS {
            let outcome = x.compare(&y, cmp);
            assert_ints(&outcome, &oracle_compare(x.support(), y.support(), cmp));
            let p = x.prob(cmp, v);
            let expected = oracle_compare(x.support(), &[(v, 1.0)], cmp)
                .iter()
                .filter(|(b, _)| *b == 1)
                .map(|(_, m)| *m)
                .sum::<f64>();
            prop_assert!((p - expected).abs() <= EXACT, "{:?} {}: {} vs {}", cmp, v, p, expected);
        }
    }

    #[test]
    fn int_accumulator_normalises_weighted_values(
        adds in prop::collection::vec((-8i64..=8, weight()), 0..=40)
    ) {
        let mut acc = IntAccum::new();
        prop_assert!(acc.is_empty());
        for (v, w) in &adds {
            acc.add(*v, *w);
        }
        prop_assert_eq!(acc.is_empty(), adds.is_empty());
        expect_ints(acc.finish(), oracle_accumulated(adds.clone()));
    }

    #[test]
    fn int_probloop_weights_are_products_of_masses(
        x in prob_int(-4, 4, 5),
        y in prob_int(-4, 4, 5),
        z in prob_int(-4, 4, 5),
        threshold in -6i64..=6,
    ) {
        // probloop (x, y, z; out, cond) { cond = x + y > z; if (x > threshold) out = x * y - z; }
        let (mut out, mut cond) = (IntAccum::new(), IntAccum::new());
        let (mut expected_out, mut expected_cond) = (Vec::new(), Vec::new());
        for &(xv, wx) in x.support().to_vec().iter() {
            for &(yv, wy) in y.support().to_vec().iter() {
                for &(zv, wz) in z.support().to_vec().iter() {
                    let w = wx * wy * wz;
                    cond.add(i64::from(xv + yv > zv), w);
                    expected_cond.push((i64::from(xv + yv > zv), w));
                    if xv > threshold {
                        out.add(xv * yv - zv, w);
                        expected_out.push((xv * yv - zv, w));
                    }
                }
            }
        }
        expect_ints(cond.finish(), oracle_ints(expected_cond));
        expect_ints(out.finish(), oracle_accumulated(expected_out));
    }

    #[test]
    fn int_bayes_is_the_normalised_pointwise_product(
        x in prob_int(-5, 5, 6),
        y in prob_int(-5, 5, 6),
    ) {
        expect_ints(x.bayes(&y), oracle_bayes(x.support(), y.support(), oracle_ints));
        // # is commutative, and x # x squares the masses.
        expect_ints(y.bayes(&x), oracle_bayes(y.support(), x.support(), oracle_ints));
        expect_ints(x.bayes(&x), oracle_ints(x.support().iter().map(|(v, p)| (*v, p * p))));
    }

    #[test]
    fn int_trunc_drops_values_below_bound_times_largest(x in prob_int(-5, 5, 8), b in bound()) {
        expect_ints(x.trunc(b), oracle_trunc(x.support(), b, oracle_ints));
    }

    #[test]
    fn int_inverse_is_normalised_reciprocal(x in prob_int(-5, 5, 8)) {
        let inv = x.inverse();
        expect_ints(inv.clone(), oracle_inverse(x.support(), oracle_ints));
        // The inverse of the inverse is the original distribution.
        expect_ints(inv.unwrap().inverse(), Ok(support(&x)));
    }

    #[test]
    fn int_mixture_averages_items(
        items in prop::collection::vec(prob_int(-4, 4, 5), 1..=4),
        index in int_list(-1, 4, 4),
    ) {
        let index = ProbInt::from_list(&index).unwrap();
        let outside = |i: i64| i < 0 || i as usize >= items.len();
        let expected = match index.support().iter().find(|(i, _)| outside(*i)) {
            Some(&(i, _)) => Err(Fault::IndexOutOfRange { index: i, len: items.len() }),
            None => oracle_ints(index.support().iter().flat_map(|&(i, p)| {
                items[i as usize].support().iter().map(move |&(v, m)| (v, p * m))
            })),
        };
        expect_ints(mixture(&index, &items), expected);
    }

    #[test]
    fn int_to_float_is_exact(x in prob_int(-50, 50, 10)) {
        let f = x.to_float();
        assert_floats(&f, &x.support().iter().map(|(v, p)| (*v as f64, *p)).collect::<Vec<_>>());
        expect_ints(f.to_int(), Ok(support(&x)));
    }
}

proptest! {
    // Each case runs thousands of iterations through the accumulator's merging buffer.
    #![proptest_config(config(12))]

    #[test]
    fn int_probloop_with_many_iterations(
        a in 10i64..30, b in 10i64..30, c in 10i64..30, offset in -100i64..100
    ) {
        let x = ProbInt::uniform(0, a).unwrap();
        let y = ProbInt::normal(offset as f64, 16.0).unwrap();
        let squares: Vec<(i64, f64)> = (0..c).map(|v| (v * v, (v + 1) as f64)).collect();
        let z = ProbInt::from_list(&squares).unwrap();
        check_int(&y);
        let mut acc = IntAccum::new();
        let mut expected = Vec::new();
        for &(xv, wx) in x.support() {
            for &(yv, wy) in y.support() {
                for &(zv, wz) in z.support() {
                    let v = (xv * 7 + yv) % 50 - zv % b;
                    acc.add(v, wx * wy * wz);
                    expected.push((v, wx * wy * wz));
                }
            }
        }
        prop_assert!(expected.len() > 4096);
        expect_ints(acc.finish(), oracle_ints(expected));
    }
}

// ---------------------------------------------------------------------------------------------
// probfloat atoms
// ---------------------------------------------------------------------------------------------

proptest! {
    #![proptest_config(config(256))]

    #[test]
    fn float_list_constants_merge_and_normalise(
        list in prop::collection::vec((float_value(), user_weight()), 0..=8)
    ) {
        expect_floats(ProbFloat::from_list(&list), oracle_list(&list, oracle_floats));
    }

    #[test]
    fn float_arithmetic_of_atoms_matches_enumeration(
        x in prob_float(8),
        y in prop_oneof![prob_float(8), float_value().prop_map(ProbFloat::dirac)],
        swap in any::<bool>(),
        op in 0usize..4,
    ) {
        let (x, y) = if swap { (y, x) } else { (x, y) };
        let f = |a: f64, b: f64| match op {
            0 => Some(a + b),
            1 => Some(a - b),
            2 => Some(a * b),
            _ => (b != 0.0).then(|| a / b),
        };
        let expected = oracle_map2(x.support(), y.support(), f).and_then(oracle_floats);
        let actual = match op {
            0 => x.add(&y),
            1 => x.sub(&y),
            2 => x.mul(&y),
            _ => x.div(&y),
        };
        expect_floats(actual, expected);
        // The generic rules of the probloop give the same results.
        let expected = oracle_map2(x.support(), y.support(), |a, b| Some(a * b - a))
            .and_then(oracle_floats);
        expect_floats(x.map2(&y, |a, b| a * b - a), expected);
        expect_floats(Ok(x.neg()), oracle_floats(x.support().iter().map(|(v, p)| (-v, *p))));
        let squares = x.support().iter().map(|(v, p)| (v * v, *p));
        expect_floats(x.map(|v| v * v), oracle_floats(squares));
    }

    #[test]
    fn float_comparisons_match_enumeration(
        x in prob_float(6),
        y in prob_float(6),
        v in float_value(),
    ) {
        for cmp in CMPS {
            assert_ints(&x.compare(&y, cmp), &oracle_compare(x.support(), y.support(), cmp));
            let p = x.prob(cmp, v).unwrap();
            let expected: f64 = oracle_compare(x.support(), &[(v, 1.0)], cmp)
                .iter()
                .filter(|(b, _)| *b == 1)
                .map(|(_, m)| *m)
                .sum();
            prop_assert!((p - expected).abs() <= EXACT);
        }
    }

    #[test]
    fn float_atoms_bayes_trunc_inverse(x in prob_float(8), y in prob_float(8), b in bound()) {
        expect_floats(x.bayes(&y), oracle_bayes(x.support(), y.support(), oracle_floats));
        expect_floats(x.trunc(b), oracle_trunc(x.support(), b, oracle_floats));
        let inv = x.inverse();
        expect_floats(inv.clone(), oracle_inverse(x.support(), oracle_floats));
        expect_floats(inv.unwrap().inverse(), Ok(atoms(&x)));
    }

    #[test]
    fn float_mixture_of_atoms_averages_items(
        items in prop::collection::vec(prob_float(6), 1..=4),
        index in int_list(0, 3, 4),
    ) {
        let index = ProbInt::from_list(&index).unwrap();
        let expected = match index.support().iter().find(|(i, _)| *i as usize >= items.len()) {
            Some(&(i, _)) => Err(Fault::IndexOutOfRange { index: i, len: items.len() }),
            None => oracle_floats(index.support().iter().flat_map(|&(i, p)| {
                items[i as usize].support().iter().map(move |&(v, m)| (v, p * m))
            })),
        };
        expect_floats(mixture(&index, &items), expected);
    }

    #[test]
    fn float_accumulator_of_atoms(
        x in prob_float(6),
        y in prob_float(6),
        extra in prop::collection::vec((float_value(), weight()), 0..=4),
    ) {
        // probloop (x, y; out) { out = x * y + 1; } plus a few values of weight 1 each.
        let mut acc = FloatAccum::new();
        let mut expected = Vec::new();
        for &(a, p) in x.support().to_vec().iter() {
            for &(b, q) in y.support().to_vec().iter() {
                acc.add(a * b + 1.0, p * q);
                expected.push((a * b + 1.0, p * q));
            }
        }
        for &(v, w) in &extra {
            acc.add(v, w);
            expected.push((v, w));
        }
        expect_floats(acc.finish(false), oracle_floats(expected));
    }

    #[test]
    fn float_to_int_truncates_like_c(x in prob_float(8)) {
        let expected = oracle_ints(x.support().iter().map(|(v, p)| (v.trunc() as i64, *p)));
        expect_ints(x.to_int(), expected);
    }
}

#[test]
fn float_division_by_a_possible_zero_faults() {
    let x = ProbFloat::from_list(&[(1.0, 0.5), (2.0, 0.5)]).unwrap();
    let y = ProbFloat::from_list(&[(0.0, 0.1), (2.0, 0.9)]).unwrap();
    assert_eq!(x.div(&y), Err(Fault::DivisionByZero));
    assert_eq!(x.div(&ProbFloat::dirac(0.0)), Err(Fault::DivisionByZero));
    assert_eq!(x.div(&ProbFloat::dirac(-0.0)), Err(Fault::DivisionByZero));
    expect_floats(y.div(&x), Ok(vec![(0.0, 0.1), (1.0, 0.45), (2.0, 0.45)]));
}

#[test]
fn float_atoms_scaled_by_a_tiny_divisor_stay_exact() {
    // 1/c overflows for a subnormal c, but every quotient is finite.
    let x = ProbFloat::from_list(&[(1e-310, 0.5), (2e-310, 0.5)]).unwrap();
    let c = 5e-324;
    expect_floats(
        x.div(&ProbFloat::dirac(c)),
        Ok(vec![(1e-310 / c, 0.5), (2e-310 / c, 0.5)]),
    );
}

#[test]
fn trunc_reproduces_the_paper_example() {
    // Paper eq. 7: the largest probability is 0.5, so values below 0.2 go.
    let y = ProbFloat::from_list(&[(1.0, 0.5), (2.0, 0.3), (3.0, 0.1), (4.0, 0.1)]).unwrap();
    expect_floats(y.trunc(0.4), Ok(vec![(1.0, 0.625), (2.0, 0.375)]));
    // A value exactly at the threshold is kept; bound 1 keeps the most likely values only.
    let x = ProbInt::from_list(&[(1, 2.0), (2, 1.0), (3, 2.0), (4, 0.5)]).unwrap();
    expect_ints(x.trunc(0.5), Ok(vec![(1, 0.4), (2, 0.2), (3, 0.4)]));
    expect_ints(x.trunc(1.0), Ok(vec![(1, 0.5), (3, 0.5)]));
    expect_ints(x.trunc(0.0), Ok(support(&x)));
}

// ---------------------------------------------------------------------------------------------
// Compounds (exact)
// ---------------------------------------------------------------------------------------------

/// The marginal of dimension `d` of oracle cells.
fn oracle_marginal(points: &[(Vec<f64>, f64)], d: usize) -> Floats {
    oracle_floats(points.iter().map(|(p, m)| (p[d], *m))).expect("a marginal keeps all the mass")
}

fn marginal_atoms(m: Marginal) -> Floats {
    match m {
        Marginal::Int(d) => {
            check_int(&d);
            d.support().iter().map(|(v, p)| (*v as f64, *p)).collect()
        }
        Marginal::Float(d) => {
            check_float(&d);
            assert!(!d.is_continuous());
            atoms(&d)
        }
    }
}

fn assert_atoms_close(actual: &[(f64, f64)], expected: &[(f64, f64)]) {
    assert_eq!(actual.len(), expected.len(), "{actual:?} vs {expected:?}");
    for ((v, p), (ev, ep)) in actual.iter().zip(expected) {
        assert_eq!(v, ev, "{actual:?} vs {expected:?}");
        assert!((p - ep).abs() <= EXACT, "P({v}) = {p}, expected {ep}");
    }
}

proptest! {
    #![proptest_config(config(192))]

    #[test]
    fn compound_accumulation_merges_points(points in point_list(16)) {
        expect_points(accumulate(&points), oracle_points(points.clone()));
    }

    #[test]
    fn compound_of_independent_marginals_is_their_product(
        a in prob_int(-3, 3, 4),
        b in prob_float(4),
        c in prob_int(-3, 3, 4),
    ) {
        let joint = Compound::independent(vec![
            Marginal::Int(a.clone()),
            Marginal::Float(b.clone()),
            Marginal::Int(c.clone()),
        ]);
        let mut expected = Vec::new();
        for (x, p) in a.support() {
            for (y, q) in b.support() {
                for (z, r) in c.support() {
                    expected.push((vec![*x as f64, *y, *z as f64], p * q * r));
                }
            }
        }
        let joint = joint.unwrap();
        expect_points(Ok(joint.clone()), oracle_points(expected));
        prop_assert_eq!(joint.kinds(), &KINDS[..]);
        assert_atoms_close(&marginal_atoms(joint.marginal(0)), a.to_float().support());
        assert_atoms_close(&marginal_atoms(joint.marginal(1)), &atoms(&b));
        assert_atoms_close(&marginal_atoms(joint.marginal(2)), c.to_float().support());
    }

    #[test]
    fn compound_marginals_and_set_marginal(
        joint in compound(16),
        d in 0usize..3,
        ints in prob_int(-3, 3, 4),
        floats in prob_float(4),
        as_int in any::<bool>(),
    ) {
        check_compound(&joint);
        let cells = cells(&joint);
        for dim in 0..3 {
            assert_atoms_close(&marginal_atoms(joint.marginal(dim)), &oracle_marginal(&cells, dim));
        }
        // x.field = value: the other dimensions keep their joint distribution, the new value is
        // independent of them and converted to the dimension's type as C converts.
        let value = if as_int {
            Marginal::Int(ints.clone())
        } else {
            Marginal::Float(floats.clone())
        };
        let value_atoms: Floats = match (KINDS[d], as_int) {
            (DimKind::Int, false) => int_atoms(&floats.to_int().unwrap()),
            (_, true) => int_atoms(&ints),
            (DimKind::Float, false) => atoms(&floats),
        };
        let rest = oracle_points(cells.iter().map(|(p, m)| {
            let mut p = p.clone();
            p.remove(d);
            (p, *m)
        })).unwrap();
        let mut expected = Vec::new();
        for (p, m) in &rest {
            for (v, q) in &value_atoms {
                let mut p = p.clone();
                p.insert(d, *v);
                expected.push((p, m * q));
            }
        }
        let updated = joint.set_marginal(d, value);
        expect_points(updated.clone(), oracle_points(expected));
        let updated = updated.unwrap();
        let expected = oracle_floats(value_atoms).unwrap();
        assert_atoms_close(&marginal_atoms(updated.marginal(d)), &expected);
    }

    #[test]
    fn compound_bayes_trunc_inverse(x in compound(12), y in compound(12), b in bound()) {
        let (cx, cy) = (cells(&x), cells(&y));
        expect_points(x.bayes(&y), oracle_bayes(&cx, &cy, oracle_points));
        expect_points(y.bayes(&x), oracle_bayes(&cy, &cx, oracle_points));
        expect_points(x.trunc(b), oracle_trunc(&cx, b, oracle_points));
        expect_points(x.inverse(), oracle_inverse(&cx, oracle_points));
    }

    #[test]
    fn compound_mixture_averages_items(
        items in prop::collection::vec(compound(6), 1..=3),
        index in int_list(0, 2, 3),
    ) {
        let index = ProbInt::from_list(&index).unwrap();
        let expected = match index.support().iter().find(|(i, _)| *i as usize >= items.len()) {
            Some(&(i, _)) => Err(Fault::IndexOutOfRange { index: i, len: items.len() }),
            None => oracle_points(index.support().iter().flat_map(|&(i, p)| {
                cells(&items[i as usize]).into_iter().map(move |(v, m)| (v, p * m))
            })),
        };
        expect_points(mixture(&index, &items), expected);
    }
}

#[test]
fn compound_faults() {
    let x = accumulate(&[(vec![0.0, 0.5, 1.0], 1.0)]).unwrap();
    let y = accumulate(&[(vec![1.0, 0.5, 1.0], 1.0)]).unwrap();
    assert_eq!(x.bayes(&y), Err(Fault::NoCommonSupport));
    let other = Compound::dirac(&[DimKind::Int, DimKind::Float], &[0.0, 0.5]);
    assert_eq!(x.bayes(&other), Err(Fault::DimensionMismatch));
    assert_eq!(
        Compound::try_dirac(&KINDS, &[0.0, f64::NAN, 1.0]),
        Err(Fault::NotFinite)
    );
    assert_eq!(
        CompoundAccum::new(&KINDS).finish(false),
        Err(Fault::EmptyResult)
    );
}

// ---------------------------------------------------------------------------------------------
// Extreme inputs: a valid distribution or a fault, never a NaN, never a panic.
// ---------------------------------------------------------------------------------------------

fn extreme_value() -> impl Strategy<Value = f64> {
    prop_oneof![
        1 => Just(0.0),
        1 => Just(-0.0),
        1 => Just(1.0),
        1 => Just(f64::MAX),
        1 => Just(f64::MIN),
        1 => Just(f64::MIN_POSITIVE),
        1 => Just(5e-324),
        1 => Just(-5e-324),
        1 => Just(1e300),
        1 => Just(-1e300),
        1 => Just(1e-300),
        1 => Just(1e17),
        1 => Just(-1e154),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(f64::NAN),
        4 => -10.0f64..10.0,
        2 => any::<f64>(),
    ]
}

fn extreme_mass() -> impl Strategy<Value = f64> {
    prop_oneof![
        1 => Just(0.0),
        1 => Just(5e-324),
        1 => Just(1e-300),
        1 => Just(1.0),
        1 => Just(1e300),
        1 => Just(f64::MAX),
        1 => Just(-1.0),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        4 => 0.0f64..10.0,
    ]
}

fn extreme_int() -> impl Strategy<Value = i64> {
    prop_oneof![
        1 => Just(i64::MIN),
        1 => Just(i64::MAX),
        1 => Just(0),
        1 => Just(1 << 53),
        4 => -10i64..10,
        1 => any::<i64>(),
    ]
}

#[derive(Clone, Debug)]
enum FloatSpec {
    Uniform(f64, f64),
    Normal(f64, f64),
    List(Vec<(f64, f64)>),
    Dirac(f64),
    Ints(Vec<(i64, f64)>),
}

impl FloatSpec {
    fn build(&self) -> Result<ProbFloat, Fault> {
        match self {
            FloatSpec::Uniform(lo, hi) => ProbFloat::uniform(*lo, *hi),
            FloatSpec::Normal(mean, variance) => ProbFloat::normal(*mean, *variance),
            FloatSpec::List(list) => ProbFloat::from_list(list),
            FloatSpec::Dirac(v) => ProbFloat::try_dirac(*v),
            FloatSpec::Ints(list) => ProbInt::from_list(list).map(|d| d.to_float()),
        }
    }
}

fn float_spec() -> impl Strategy<Value = FloatSpec> {
    prop_oneof![
        (extreme_value(), extreme_value())
            .prop_map(|(a, b)| FloatSpec::Uniform(a.min(b), a.max(b))),
        (extreme_value(), extreme_value()).prop_map(|(a, b)| FloatSpec::Uniform(a, b)),
        (extreme_value(), extreme_value()).prop_map(|(m, v)| FloatSpec::Normal(m, v)),
        (extreme_value(), 0.0f64..10.0).prop_map(|(m, v)| FloatSpec::Normal(m, v)),
        prop::collection::vec((extreme_value(), extreme_mass()), 0..6).prop_map(FloatSpec::List),
        extreme_value().prop_map(FloatSpec::Dirac),
        prop::collection::vec((extreme_int(), extreme_mass()), 1..5).prop_map(FloatSpec::Ints),
    ]
}

/// Sets `prob_dist_resolution` for one case and restores the default however the case ends.
struct ResolutionGuard;

impl ResolutionGuard {
    fn set(n: i64) -> Self {
        set_resolution(n).expect("a valid resolution");
        ResolutionGuard
    }
}

impl Drop for ResolutionGuard {
    fn drop(&mut self) {
        set_resolution(DEFAULT_RESOLUTION as i64).expect("the default resolution");
    }
}

/// A result must be a fault or a distribution satisfying every invariant.
fn valid_float(r: &Result<ProbFloat, Fault>) {
    if let Ok(d) = r {
        check_float(d);
    }
}

fn valid_int(r: &Result<ProbInt, Fault>) {
    if let Ok(d) = r {
        check_int(d);
    }
}

/// Every float operation on `a` and `b` gives a fault or a valid distribution.
fn float_operations_are_valid(a: &FloatSpec, b: &FloatSpec, resolution: i64, t: f64, bnd: f64) {
    let _reset = ResolutionGuard::set(resolution);
    let (x, y) = (a.build(), b.build());
    valid_float(&x);
    valid_float(&y);
    let (Ok(x), Ok(y)) = (x, y) else { return };
    for r in [
        x.add(&y),
        x.sub(&y),
        x.mul(&y),
        x.div(&y),
        x.bayes(&y),
        y.bayes(&x),
    ] {
        valid_float(&r);
    }
    valid_float(&x.map2(&y, |u, v| u * v + t));
    valid_float(&Ok(x.neg()));
    valid_float(&x.map(|v| v * t));
    valid_float(&x.trunc(bnd));
    valid_float(&x.inverse());
    valid_int(&x.to_int());
    for cmp in CMPS {
        check_int(&x.compare(&y, cmp));
        if let Ok(p) = x.prob(cmp, t) {
            assert!((0.0..=1.0 + NORMALISED).contains(&p), "prob {}", p);
        }
    }
    let index = ProbInt::from_list(&[(0, 0.5), (1, 0.5)]).unwrap();
    valid_float(&mixture(&index, &[x.clone(), y.clone()]));
    let mut acc = FloatAccum::new();
    for &(u, p) in x.support().to_vec().iter() {
        for &(v, q) in y.support().to_vec().iter() {
            acc.add(u + v * t, p * q);
        }
    }
    valid_float(&acc.finish(x.is_continuous() || y.is_continuous()));
    let joint = Compound::independent(vec![Marginal::Float(x.clone()), Marginal::Float(y.clone())]);
    if let Ok(joint) = &joint {
        check_compound(joint);
        let results = [joint.bayes(joint), joint.trunc(bnd), joint.inverse()];
        for c in results.iter().flatten() {
            check_compound(c);
        }
        for d in 0..2 {
            valid_float(&Ok(joint.marginal(d).into_float()));
        }
    }
}

/// Cases `no_operation_yields_nan` found. A mixture of two ranges near the largest double: a
/// coarsened grid's origin was so far from the range that its index overflowed.
#[test]
fn operations_near_the_largest_double() {
    let a = FloatSpec::Uniform(-f64::MAX, 0.0);
    let b = FloatSpec::Uniform(-1e300, 0.0);
    float_operations_are_valid(&a, &b, 1, 0.0, 0.0);
    // The comparison of two cells of widths near the largest double squared one of them: its
    // probabilities came out infinite or NaN and the outcome had no mass.
    let a = FloatSpec::Normal(1e-300, f64::MAX);
    let b = FloatSpec::Uniform(f64::MIN_POSITIVE, f64::MAX);
    float_operations_are_valid(&a, &b, 1, 0.0, 0.0);
}

proptest! {
    // Operands of wildly different scales make mixtures build `MAX_SPAN`-cell intermediates
    // (about a second each in a debug build), hence the modest count.
    #![proptest_config(config(150))]

    #[test]
    fn no_operation_yields_nan(
        a in float_spec(),
        b in float_spec(),
        resolution in prop::sample::select(vec![1i64, 2, 10, 33]),
        t in extreme_value(),
        bnd in prop_oneof![bound(), extreme_value()],
    ) {
        float_operations_are_valid(&a, &b, resolution, t, bnd);
    }

    #[test]
    fn no_integer_operation_yields_nan(
        a in prop::collection::vec((extreme_int(), extreme_mass()), 0..6),
        b in prop::collection::vec((extreme_int(), extreme_mass()), 0..6),
        bnd in prop_oneof![bound(), extreme_value()],
        v in extreme_int(),
    ) {
        let (x, y) = (ProbInt::from_list(&a), ProbInt::from_list(&b));
        valid_int(&x);
        valid_int(&y);
        let (Ok(x), Ok(y)) = (x, y) else { return Ok(()) };
        for op in 0..4 {
            valid_int(&x.map2(&y, int_op(op)));
        }
        for r in [x.bayes(&y), x.trunc(bnd), x.inverse()] {
            valid_int(&r);
        }
        for cmp in CMPS {
            check_int(&x.compare(&y, cmp));
            prop_assert!((0.0..=1.0 + NORMALISED).contains(&x.prob(cmp, v)));
        }
        check_float(&x.to_float());
        let mut acc = IntAccum::new();
        for &(u, p) in x.support() {
            for &(w, q) in y.support() {
                acc.add(u.wrapping_mul(w), p * q);
            }
        }
        valid_int(&acc.finish());
    }
}

proptest! {
    #![proptest_config(config(256))]

    /// A probloop output only ever assigned constants is collected per constant; it must come
    /// out as the general accumulators make it, to the bit while there are at most four
    /// constants (as many as those compare a value with before searching further).
    #[test]
    fn constant_accumulator_matches_the_general_ones(
        constants in prop::collection::vec(-1000i64..1000, 1..5),
        adds in prop::collection::vec((0usize..4, 0.0f64..1.0), 0..40),
        continuous in any::<bool>(),
        not_finite in any::<bool>(),
    ) {
        // Distinct, in the order written (not sorted).
        let mut values: Vec<i64> = Vec::new();
        for v in constants {
            if !values.contains(&v) {
                values.push(v);
            }
        }
        let floats: Vec<f64> = values.iter().map(|&v| v as f64 / 8.0).collect();
        let (mut int, mut int_const) = (IntAccum::new(), prob::ConstAccum::new(&values));
        let (mut float, mut float_const) = (FloatAccum::new(), prob::ConstAccum::new(&floats));
        for (i, &(slot, w)) in adds.iter().enumerate() {
            let slot = slot % values.len();
            let w = if not_finite && i == adds.len() / 2 { f64::INFINITY } else { w };
            int.add(values[slot], w);
            int_const.add(slot as u8 + 1, w);
            float.add(floats[slot], w);
            float_const.add(slot as u8 + 1, w);
        }
        prop_assert_eq!(int_const.finish(), int.finish());
        prop_assert_eq!(float_const.finish(continuous), float.finish(continuous));
    }
}
