//! `probchar`, `probint` and `probbool`: exact finite distributions over integers.

use super::atoms::{self, AtomBuffer};
use super::compare::{self, Cmp};
use super::continuous::ProbFloat;
use super::fault::{Fault, MAX_VALUES};
use super::scalar::{sum, Scalar};
use super::shapes::{normal_deviation, normal_mass, NORMAL_CUTOFF};

/// A distribution over `i64` values: sorted ascending, values unique, every mass > 0, masses
/// summing to 1. Never approximated. C's wrap-around is the caller's business (the compiler
/// applies it inside the closures it passes to [`ProbInt::map`] and [`ProbInt::map2`]).
#[derive(Clone, Debug, PartialEq)]
pub struct ProbInt<S = f64> {
    atoms: Vec<(i64, S)>,
}

impl ProbInt<f64> {
    /// The same distribution with masses of another scalar type, as constants.
    pub fn lifted<T: Scalar>(self) -> ProbInt<T> {
        ProbInt {
            atoms: self
                .atoms
                .into_iter()
                .map(|(v, m)| (v, T::from_f64(m)))
                .collect(),
        }
    }
}

impl<S: Scalar> ProbInt<S> {
    /// All mass on `v`: `x = 2;` and `(probint) i`.
    pub fn dirac(v: i64) -> Self {
        ProbInt {
            atoms: vec![(v, S::one())],
        }
    }

    /// A CES list `{{v, p}, …}`: repeated values add up, probabilities are normalised.
    pub fn from_list(list: &[(i64, S)]) -> Result<Self, Fault> {
        Ok(ProbInt {
            atoms: atoms::from_user(list)?,
        })
    }

    /// `UNIFORM1D(lo, hi)`: equal mass on the integers of `[lo, hi)`; `lo == hi` is a Dirac.
    pub fn uniform(lo: i64, hi: i64) -> Result<Self, Fault> {
        if lo > hi {
            return Err(Fault::EmptyInterval);
        }
        if lo == hi {
            return Ok(Self::dirac(lo));
        }
        let count = hi.abs_diff(lo);
        if count > MAX_VALUES as u64 {
            return Err(Fault::TooManyValues);
        }
        let p = S::one() / S::from_f64(count as f64);
        Ok(ProbInt {
            atoms: (lo..hi).map(|v| (v, p.clone())).collect(),
        })
    }

    /// `NORMAL1D(mean, variance)` on the integers: `k` gets the mass of `[k - 0.5, k + 0.5)`,
    /// within ±6 standard deviations, renormalised. Variance 0 is a Dirac.
    pub fn normal(mean: f64, variance: f64) -> Result<Self, Fault> {
        let Some(sigma) = normal_deviation(mean, variance)? else {
            return Ok(Self::dirac(to_int((mean + 0.5).floor())?));
        };
        let lo = to_int((mean - NORMAL_CUTOFF * sigma + 0.5).floor())?;
        let hi = to_int((mean + NORMAL_CUTOFF * sigma + 0.5).floor())?;
        if hi.abs_diff(lo) >= MAX_VALUES as u64 {
            return Err(Fault::TooManyValues);
        }
        let z = |x: f64| (x - mean) / sigma;
        Self::from_weights(
            (lo..=hi)
                .map(|k| {
                    let c = k as f64;
                    (k, S::from_f64(normal_mass(z(c - 0.5), z(c + 0.5))))
                })
                .collect(),
        )
    }

    /// Any list of non-negative weights, merged and normalised.
    pub(crate) fn from_weights(list: Vec<(i64, S)>) -> Result<Self, Fault> {
        let mut atoms = atoms::merge(list);
        atoms::normalise(&mut atoms)?;
        Ok(ProbInt { atoms })
    }

    /// The `(value, probability)` pairs, ascending: what a probloop enumerates.
    pub fn support(&self) -> &[(i64, S)] {
        &self.atoms
    }

    pub fn len(&self) -> usize {
        self.atoms.len()
    }

    /// Always false (a distribution is never empty); here for API symmetry with collections.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// Always false: integer distributions are exact. Lets generated code treat every
    /// probabilistic input of a probloop alike.
    pub fn is_continuous(&self) -> bool {
        false
    }

    /// The distribution of `f(x)`; `None` from `f` is a division by zero.
    pub fn map(&self, f: impl Fn(i64) -> Option<i64>) -> Result<Self, Fault> {
        let mut out = AtomBuffer::new();
        for (v, m) in &self.atoms {
            out.push(f(*v).ok_or(Fault::DivisionByZero)?, m.clone());
        }
        Self::from_weights(out.into_merged())
    }

    /// The distribution of `f(x, y)` for independent `x` (self) and `y`.
    pub fn map2(&self, other: &Self, f: impl Fn(i64, i64) -> Option<i64>) -> Result<Self, Fault> {
        let mut out = AtomBuffer::new();
        for (a, ma) in &self.atoms {
            for (b, mb) in &other.atoms {
                out.push(
                    f(*a, *b).ok_or(Fault::DivisionByZero)?,
                    ma.clone() * mb.clone(),
                );
            }
        }
        Self::from_weights(out.into_merged())
    }

    /// The `probbool` of `self cmp other`.
    pub fn compare(&self, other: &Self, cmp: Cmp) -> ProbInt<S> {
        let (less, equal) = atoms::less_and_equal(&self.atoms, &other.atoms);
        let (greater, _) = atoms::less_and_equal(&other.atoms, &self.atoms);
        compare::outcome(cmp, less, greater, equal)
    }

    /// `prob(x cmp value)`.
    pub fn prob(&self, cmp: Cmp, value: i64) -> S {
        self.compare(&Self::dirac(value), cmp).prob_true()
    }

    /// `self # other`.
    pub fn bayes(&self, other: &Self) -> Result<Self, Fault> {
        Ok(ProbInt {
            atoms: atoms::bayes(&self.atoms, &other.atoms)?,
        })
    }

    /// `probtrunc(&x, bound)`.
    pub fn trunc(&self, bound: f64) -> Result<Self, Fault> {
        Ok(ProbInt {
            atoms: atoms::trunc(&self.atoms, bound)?,
        })
    }

    /// `inverse(x)`: normalised `1/p` over the values `x` holds.
    pub fn inverse(&self) -> Result<Self, Fault> {
        Ok(ProbInt {
            atoms: atoms::inverse(&self.atoms)?,
        })
    }

    pub fn mean(&self) -> S {
        atoms::moments(&self.atoms, 0.0).0
    }

    pub fn variance(&self) -> S {
        atoms::moments(&self.atoms, 0.0).1
    }

    /// The most likely value (the smallest on ties).
    pub fn ml(&self) -> f64 {
        atoms::most_likely(&self.atoms) as f64
    }

    /// The smallest value whose cumulative probability reaches 1/2.
    pub fn median(&self) -> f64 {
        atoms::median(&self.atoms) as f64
    }

    /// `P(x ≠ 0)`: what a `probbool` means when used as a condition.
    pub fn prob_true(&self) -> S {
        sum(self.atoms.iter().filter(|(v, _)| *v != 0).map(|(_, m)| m))
    }

    /// `(probfloat) x`: exact atoms while there are at most `atom_limit()` values.
    pub fn to_float(&self) -> ProbFloat<S> {
        ProbFloat::from_atoms(
            self.atoms
                .iter()
                .map(|(v, m)| (*v as f64, m.clone()))
                .collect(),
        )
        .expect("a normalised distribution stays normalised as floats")
    }
}

/// `f64` to `i64` by C truncation, faulting where C would be undefined.
pub(crate) fn to_int(x: f64) -> Result<i64, Fault> {
    // 2^63 is exactly representable; everything in (-2^63 - 1, 2^63) truncates into range,
    // and the doubles of that interval are those in [-2^63, 2^63).
    const LIMIT: f64 = 9_223_372_036_854_775_808.0;
    if (-LIMIT..LIMIT).contains(&x) {
        Ok(x as i64)
    } else {
        Err(Fault::Overflow)
    }
}
