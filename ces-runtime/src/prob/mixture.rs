//! Mixtures: `pri[index]` with a `probint` index (paper 2.6) is Σ P(index = i)·pri[i].

use super::compound::Compound;
use super::continuous::{Dense, ProbFloat, MAX_SPAN};
use super::discrete::ProbInt;
use super::fault::Fault;
use super::grid::Grid;
use super::scalar::Scalar;

/// Distributions that can be averaged with weights.
pub trait Mixable<S: Scalar>: Sized {
    /// Σ weight·item, normalised; the weights are non-negative and not all zero.
    fn mix(weighted: &[(S, &Self)]) -> Result<Self, Fault>;
}

/// `items[index]` for a probabilistic `index`: the mixture Σ P(index = i)·items[i].
pub fn mixture<S: Scalar, D: Mixable<S>>(index: &ProbInt<S>, items: &[D]) -> Result<D, Fault> {
    let weighted = index
        .support()
        .iter()
        .map(|(i, p)| {
            usize::try_from(*i)
                .ok()
                .and_then(|i| items.get(i))
                .map(|item| (p.clone(), item))
                .ok_or(Fault::IndexOutOfRange {
                    index: *i,
                    len: items.len(),
                })
        })
        .collect::<Result<Vec<_>, Fault>>()?;
    D::mix(&weighted)
}

impl<S: Scalar> Mixable<S> for ProbInt<S> {
    fn mix(weighted: &[(S, &Self)]) -> Result<Self, Fault> {
        ProbInt::from_weights(
            weighted
                .iter()
                .flat_map(|(w, d)| d.support().iter().map(|(v, m)| (*v, w.clone() * m.clone())))
                .collect(),
        )
    }
}

impl<S: Scalar> Mixable<S> for ProbFloat<S> {
    fn mix(weighted: &[(S, &Self)]) -> Result<Self, Fault> {
        mix_floats(weighted)
    }
}

impl<S: Scalar> Mixable<S> for Compound<S> {
    fn mix(weighted: &[(S, &Self)]) -> Result<Self, Fault> {
        Compound::mix(weighted)
    }
}

/// A mixture of `probfloat`s. Atoms alone stay atoms (up to `atom_limit()`); with any density
/// the result is a density on the grid of the finest one, every component spread onto it
/// exactly (atoms into the cell containing them).
pub(crate) fn mix_floats<S: Scalar>(
    weighted: &[(S, &ProbFloat<S>)],
) -> Result<ProbFloat<S>, Fault> {
    let finest = weighted
        .iter()
        .map(|(_, d)| *d)
        .filter(|d| d.is_continuous())
        .min_by(|a, b| a.cell_width().total_cmp(&b.cell_width()));
    let Some(finest) = finest else {
        return ProbFloat::from_atoms(
            weighted
                .iter()
                .flat_map(|(w, d)| d.support().iter().map(|(v, m)| (*v, w.clone() * m.clone())))
                .collect(),
        );
    };
    let (lo, hi) = weighted
        .iter()
        .map(|(_, d)| d.range())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), (a, b)| {
            (lo.min(a), hi.max(b))
        });
    let mut grid = finest.grid();
    let span = ((hi - lo) / grid.width).ceil();
    if !span.is_finite() {
        return Err(Fault::NotFinite);
    }
    let fresh = || {
        let width = (hi - lo) / MAX_SPAN as f64;
        Grid {
            origin: lo + width / 2.0,
            width,
        }
    };
    if span > MAX_SPAN as f64 {
        let factor = (span / MAX_SPAN as f64).ceil();
        // Beyond 2⁵² (the factor would saturate as an integer) alignment with the finest grid
        // means nothing: a fresh grid over the whole range.
        grid = if factor < (1u64 << 52) as f64 {
            grid.coarsen(factor as i64)
        } else {
            fresh()
        };
    }
    // Near the largest doubles a coarsened grid's origin can lie so far from the range that
    // the distance overflows (an index of ±∞); a grid starting at the range cannot.
    if !(lo - grid.origin).is_finite() || !(hi - grid.origin).is_finite() {
        grid = fresh();
    }
    let mut dense = Dense::zeros(grid, grid.index(lo) - 1, grid.index(hi) + 1);
    for (w, d) in weighted {
        d.spread_onto(w, &mut dense);
    }
    ProbFloat::from_dense(dense)
}
