//! `probfloat`: exact atoms, or a piecewise-constant density on a regular grid of cells.

use super::accum::density_from_points;
use super::atoms::{self, CDF_SLACK};
use super::compare::{self, less_of_cells, Cmp};
use super::discrete::{to_int, ProbInt};
use super::fault::{Fault, MAX_VALUES};
use super::grid::{round, Grid, SNAP};
use super::resolution::{atom_limit, cell_limit, resolution};
use super::scalar::{clamp_nonneg, sum, Scalar};
use super::shapes::{normal_deviation, normal_mass, NORMAL_CUTOFF};

/// The widest dense intermediate (in cells) an operation allocates; wider ranges are merged
/// into coarser cells first.
pub(crate) const MAX_SPAN: i64 = 1 << 22;

/// The narrowest cell, relative to the magnitude of its centre, that a density keeps: cells this
/// many ulps wide have distinct centres whose grid index survives round-off.
const RESOLVABLE: f64 = 16.0 * f64::EPSILON;

/// A distribution over `f64`, in one of two forms:
/// - exact atoms (`cell_width() == 0`): at most `atom_limit()` values with their masses;
/// - a density (`cell_width() > 0`): cells of that width whose centres lie on one regular grid,
///   each uniform within; cells with no mass are absent.
///
/// Either way the entries are sorted ascending, unique, have mass > 0 summing to 1, and hold no
/// NaN or infinity.
#[derive(Clone, Debug, PartialEq)]
pub struct ProbFloat<S = f64> {
    cells: Vec<(f64, S)>,
    width: f64,
}

/// Masses on consecutive cells `first, first + 1, …` of a grid: the working form of densities.
pub(crate) struct Dense<S> {
    pub grid: Grid,
    pub first: i64,
    pub masses: Vec<S>,
}

impl<S: Scalar> Dense<S> {
    /// Zero masses on cells `first..=last`.
    pub fn zeros(grid: Grid, first: i64, last: i64) -> Self {
        Dense {
            grid,
            first,
            masses: vec![S::zero(); (last - first + 1) as usize],
        }
    }

    pub fn add(&mut self, k: i64, m: S) {
        self.masses[(k - self.first) as usize].accumulate(m);
    }

    /// The largest magnitude of a centre of these cells.
    fn magnitude(&self) -> f64 {
        let last = self.first + self.masses.len() as i64 - 1;
        self.grid
            .centre(self.first)
            .abs()
            .max(self.grid.centre(last).abs())
    }

    /// All cells merged into one covering them.
    fn merged(self) -> Self {
        let last = self.first + self.masses.len() as i64 - 1;
        let grid = Grid {
            origin: (self.grid.centre(self.first) + self.grid.centre(last)) / 2.0,
            width: self.grid.width * self.masses.len() as f64,
        };
        let mut out = Dense::zeros(grid, 0, 0);
        for m in self.masses {
            out.add(0, m);
        }
        out
    }

    /// Cells `j·factor .. (j+1)·factor` merged into cell `j` of the coarser grid.
    fn coarsen(self, factor: i64) -> Self {
        let last = self.first + self.masses.len() as i64 - 1;
        let mut out = Dense::zeros(
            self.grid.coarsen(factor),
            self.first.div_euclid(factor),
            last.div_euclid(factor),
        );
        let mean = self.mean();
        for (i, m) in self.masses.into_iter().enumerate() {
            out.add((self.first + i as i64).div_euclid(factor), m);
        }
        // Merged cells put their mass at the coarse centre, which moves the mean by up to half
        // a coarse cell; a belief coarsened step after step would drift. The grid is shifted
        // back (as `rebinned` does).
        if let (Some(before), Some(after)) = (mean, out.mean()) {
            out.grid.origin += before - after;
        }
        out
    }

    /// The mean of the masses at their centres (`None` if they are all zero).
    fn mean(&self) -> Option<f64> {
        self.centre_moments().map(|(mean, _)| mean)
    }

    /// Mean and variance of the masses (values only, normalised) placed at their cells'
    /// centres; `None` if they are all zero.
    pub(crate) fn centre_moments(&self) -> Option<(f64, f64)> {
        let (mut total, mut sum, mut squares) = (0.0, 0.0, 0.0);
        for (k, m) in self.masses.iter().enumerate() {
            let (v, m) = (self.grid.centre(self.first + k as i64), m.value());
            total += m;
            sum += m * v;
            squares += m * v * v;
        }
        (total > 0.0).then(|| {
            let mean = sum / total;
            (mean, (squares / total - mean * mean).max(0.0))
        })
    }

    /// Drops the outer cells that together hold at most `NEGLIGIBLE_TAIL` of the mass at
    /// either end.
    fn trim_tails(&mut self) {
        let total: f64 = self.masses.iter().map(|m| m.value()).sum();
        let bound = NEGLIGIBLE_TAIL * total;
        let cut = |masses: &mut dyn Iterator<Item = &S>| {
            let mut seen = 0.0;
            masses
                .take_while(|m| {
                    seen += m.value();
                    seen <= bound
                })
                .count()
        };
        let low = cut(&mut self.masses.iter());
        let high = cut(&mut self.masses.iter().rev());
        if low + high >= self.masses.len() {
            return;
        }
        self.masses.truncate(self.masses.len() - high);
        self.masses.drain(..low);
        self.first += low as i64;
    }
}

/// The mass a density's far tails may lose, at either end, before its cells are merged to
/// respect `cell_limit()`: a sum of two `NORMAL1D`s reaches ±12σ of the narrower, whose last
/// cells hold less than this; merging would add a quarter of a cell's width squared to the
/// variance every time.
const NEGLIGIBLE_TAIL: f64 = 1e-9;

impl ProbFloat<f64> {
    /// The same distribution with masses of another scalar type, as constants (the results
    /// of a probloop that computes no gradients, in a program that learns).
    pub fn lifted<T: Scalar>(self) -> ProbFloat<T> {
        ProbFloat {
            cells: self
                .cells
                .into_iter()
                .map(|(v, m)| (v, T::from_f64(m)))
                .collect(),
            width: self.width,
        }
    }
}

impl<S: Scalar> ProbFloat<S> {
    /// All mass on `v`. Panics if `v` is not finite; see [`ProbFloat::try_dirac`].
    pub fn dirac(v: f64) -> Self {
        Self::try_dirac(v).expect("ProbFloat::dirac of a non-finite value")
    }

    /// All mass on `v`: `(probfloat) x`.
    pub fn try_dirac(v: f64) -> Result<Self, Fault> {
        if !v.is_finite() {
            return Err(Fault::NotFinite);
        }
        Ok(ProbFloat {
            cells: vec![(v + 0.0, S::one())],
            width: 0.0,
        })
    }

    /// A CES list `{{v, p}, …}`: exact atoms (a density if there are more than `atom_limit()`).
    pub fn from_list(list: &[(f64, S)]) -> Result<Self, Fault> {
        let cleaned = finite_values(list.to_vec())?;
        Self::bounded(atoms::from_user(&cleaned)?)
    }

    /// `UNIFORM1D(lo, hi)` on `[lo, hi]`: `resolution()` equal cells; `lo == hi` is a Dirac.
    pub fn uniform(lo: f64, hi: f64) -> Result<Self, Fault> {
        if !lo.is_finite() || !hi.is_finite() {
            return Err(Fault::NotFinite);
        }
        if lo > hi {
            return Err(Fault::EmptyInterval);
        }
        let n = resolution();
        let width = (hi - lo) / n as f64;
        if !width.is_finite() {
            return Err(Fault::NotFinite);
        }
        if width == 0.0 {
            return Self::try_dirac(lo + (hi - lo) / 2.0);
        }
        let grid = Grid {
            origin: lo + width / 2.0,
            width,
        };
        let p = S::one() / S::from_f64(n as f64);
        Self::from_dense(Dense {
            grid,
            first: 0,
            masses: vec![p; n],
        })
    }

    /// A density of `masses.len()` equal cells covering `[lo, hi]`, cell `k` getting `masses[k]`
    /// (normalised; empty cells dropped). Function approximators with a `probfloat` output
    /// build their distribution this way (paper eq. 30).
    pub fn from_grid(lo: f64, hi: f64, masses: Vec<S>) -> Result<Self, Fault> {
        if !lo.is_finite() || !hi.is_finite() || masses.iter().any(|m| !m.is_finite()) {
            return Err(Fault::NotFinite);
        }
        if lo >= hi {
            return Err(Fault::EmptyInterval);
        }
        if masses.iter().any(|m| m.value() < 0.0) {
            return Err(Fault::NegativeProbability);
        }
        let width = (hi - lo) / masses.len() as f64;
        let grid = Grid {
            origin: lo + width / 2.0,
            width,
        };
        Self::from_dense(Dense {
            grid,
            first: 0,
            masses,
        })
    }

    /// `NORMAL1D(mean, variance)`: `resolution()` cells over mean ± 6σ, each with its exact
    /// normal mass, renormalised. Variance 0 is a Dirac.
    pub fn normal(mean: f64, variance: f64) -> Result<Self, Fault> {
        let Some(sigma) = normal_deviation(mean, variance)? else {
            return Self::try_dirac(mean);
        };
        let n = resolution();
        let width = 2.0 * NORMAL_CUTOFF * sigma / n as f64;
        if !width.is_finite() || width == 0.0 {
            return Err(Fault::NotFinite);
        }
        let grid = Grid {
            origin: mean - NORMAL_CUTOFF * sigma + width / 2.0,
            width,
        };
        // Cell edges in standard units, so the masses do not depend on the scale.
        let edge = |k: usize| -NORMAL_CUTOFF + 2.0 * NORMAL_CUTOFF * k as f64 / n as f64;
        let masses = (0..n)
            .map(|k| S::from_f64(normal_mass(edge(k), edge(k + 1))))
            .collect();
        Self::from_dense(Dense {
            grid,
            first: 0,
            masses,
        })
    }

    /// Point masses with any non-negative weights: exact while there are at most
    /// `atom_limit()` distinct values, else a density.
    pub(crate) fn from_atoms(list: Vec<(f64, S)>) -> Result<Self, Fault> {
        let mut merged = atoms::merge(finite_values(list)?);
        atoms::normalise(&mut merged)?;
        Self::bounded(merged)
    }

    /// Sorted, unique, normalised atoms, turned into a density if there are too many.
    fn bounded(atoms: Vec<(f64, S)>) -> Result<Self, Fault> {
        if atoms.len() <= atom_limit() {
            Ok(ProbFloat {
                cells: atoms,
                width: 0.0,
            })
        } else {
            density_from_points(&atoms)
        }
    }

    /// The density of some cell masses: round-off negatives clamped, empty cells dropped,
    /// normalised, and adjacent cells merged while more than `cell_limit()` hold mass.
    pub(crate) fn from_dense(dense: Dense<S>) -> Result<Self, Fault> {
        let mut dense = dense;
        for m in dense.masses.iter_mut() {
            if m.value() < 0.0 {
                *m = clamp_nonneg(m.clone());
            }
        }
        if dense.masses.len() > cell_limit() {
            dense.trim_tails();
        }
        loop {
            let occupied = dense.masses.iter().filter(|m| m.value() > 0.0).count();
            // Cells narrower than a few ulps of their position would collapse onto equal
            // centres (NORMAL1D(8, 1e-300), or U(0, 1) shifted by 1e15): they are merged until
            // the grid is resolvable in doubles.
            let needed = (RESOLVABLE * dense.magnitude() / dense.grid.width).ceil();
            // (A NaN `needed` is unresolvable too.)
            let resolvable = needed <= 1.0;
            let unresolvable = occupied > 1 && !resolvable;
            if occupied <= cell_limit() && !unresolvable {
                break;
            }
            let mut factor = occupied.div_ceil(cell_limit()).max(2) as i64;
            if unresolvable {
                // Coarsening by a factor ≥ 2 shrinks a span of ≥ 3 cells; otherwise all cells
                // become one.
                let shrinks = needed < dense.masses.len() as f64 / 2.0;
                if !shrinks {
                    dense = dense.merged();
                    break;
                }
                factor = factor.max(needed as i64);
            }
            dense = dense.coarsen(factor);
        }
        let Dense {
            grid,
            first,
            masses,
        } = dense;
        let mut cells: Vec<(f64, S)> = masses
            .into_iter()
            .enumerate()
            .filter(|(_, m)| m.value() > 0.0)
            .map(|(i, m)| (grid.centre(first + i as i64), m))
            .collect();
        atoms::normalise(&mut cells)?;
        if !grid.width.is_finite() {
            return Err(Fault::NotFinite);
        }
        let density = ProbFloat {
            cells,
            width: grid.width,
        };
        // Every operation works with the cell edges (`range`): they must be finite too. Centres
        // grow with the index, so finite outer edges make every centre finite.
        let (lo, hi) = density.range();
        if !lo.is_finite() || !hi.is_finite() {
            return Err(Fault::NotFinite);
        }
        Ok(density)
    }

    /// The `(value, probability)` pairs, ascending: atoms, or cell centres with cell masses.
    /// This is what a probloop enumerates.
    pub fn support(&self) -> &[(f64, S)] {
        &self.cells
    }

    pub fn len(&self) -> usize {
        self.cells.len()
    }

    /// Always false (a distribution is never empty).
    pub fn is_empty(&self) -> bool {
        false
    }

    /// Whether this is a density (cell width > 0) rather than exact atoms.
    pub fn is_continuous(&self) -> bool {
        self.width > 0.0
    }

    /// The width of every cell; 0 for exact atoms.
    pub fn cell_width(&self) -> f64 {
        self.width
    }

    /// The single value of a Dirac.
    pub(crate) fn as_dirac(&self) -> Option<f64> {
        (self.width == 0.0 && self.cells.len() == 1).then(|| self.cells[0].0)
    }

    pub(crate) fn grid(&self) -> Grid {
        Grid {
            origin: self.cells[0].0,
            width: self.width,
        }
    }

    /// A density's cells as consecutive masses on its own grid.
    pub(crate) fn to_dense(&self) -> Dense<S> {
        let grid = self.grid();
        let last = grid.index(self.cells[self.cells.len() - 1].0);
        if last + 1 == self.cells.len() as i64 {
            // No gaps: cell i is grid cell i.
            return Dense {
                grid,
                first: 0,
                masses: self.cells.iter().map(|(_, m)| m.clone()).collect(),
            };
        }
        let mut dense = Dense::zeros(grid, 0, last);
        for (c, m) in &self.cells {
            dense.add(grid.index(*c), m.clone());
        }
        dense
    }

    /// Adds `weight` × this distribution to `dense`, every entry (atom or cell) spread exactly
    /// over its cells. Mass falling outside `dense`'s cells is dropped: `#` intersects that way,
    /// every other caller sizes `dense` to cover the whole range.
    pub(crate) fn spread_onto(&self, weight: &S, dense: &mut Dense<S>) {
        let mut parts = Vec::new();
        let cells = dense.first..dense.first + dense.masses.len() as i64;
        if self.on_cells_of(&dense.grid) {
            // Each cell is one of the target's: what `Grid::spread` would find, at a fraction
            // of the cost (and without gaps, without computing each cell's index).
            let first = dense.grid.index(self.cells[0].0);
            let last = dense.grid.index(self.cells[self.cells.len() - 1].0);
            let gapless = last - first + 1 == self.cells.len() as i64;
            for (i, (c, m)) in self.cells.iter().enumerate() {
                let k = if gapless {
                    first + i as i64
                } else {
                    dense.grid.index(*c)
                };
                if cells.contains(&k) {
                    dense.add(k, weight.clone() * m.clone());
                }
            }
            return;
        }
        for (c, m) in &self.cells {
            dense
                .grid
                .spread_within(*c, self.width, cells.clone(), &mut parts);
            for &(k, f) in parts.iter().filter(|(k, _)| cells.contains(k)) {
                dense.add(k, weight.clone() * m.clone() * S::from_f64(f));
            }
        }
    }

    /// Whether this is a density whose cells are cells of `grid` (equal width, centres on its
    /// centres up to the snapping tolerance of [`Grid::spread`]).
    fn on_cells_of(&self, grid: &Grid) -> bool {
        if self.width != grid.width {
            return false;
        }
        let t = (self.cells[0].0 - grid.origin) / grid.width;
        (t - round(t)).abs() <= SNAP
    }

    /// Lowest and highest point carrying mass (cell edges for a density).
    pub(crate) fn range(&self) -> (f64, f64) {
        let half = self.width / 2.0;
        (
            self.cells[0].0 - half,
            self.cells[self.cells.len() - 1].0 + half,
        )
    }

    /// This density's masses on a grid of cells of `width` (≥ its own) starting at its own
    /// lowest edge: its own cells when the widths agree, else an exact rebinning.
    pub(crate) fn rebinned(&self, width: f64) -> Result<Dense<S>, Fault> {
        if (width - self.width).abs() <= 1e-12 * width {
            return Ok(self.to_dense());
        }
        let (lo, hi) = self.range();
        let grid = Grid {
            origin: lo + width / 2.0,
            width,
        };
        // Near ±f64::MAX a centre can overflow even though the range is finite.
        let span = ((hi - lo) / width).ceil();
        if !grid.origin.is_finite() || !span.is_finite() {
            return Err(Fault::NotFinite);
        }
        let mut dense = Dense::zeros(grid, 0, span as i64);
        self.spread_onto(&S::one(), &mut dense);
        // Spreading onto coarser cells moves the mass to their centres, which can move the
        // mean by up to half a cell (all of a distribution narrower than a cell lands on one
        // centre): in a sum that bias adds up, step after step. The grid is shifted so that
        // the mean stays the same.
        if let Some(moved) = dense.mean() {
            dense.grid.origin += self.value_moments().0 - moved;
        }
        Ok(dense)
    }

    pub fn mean(&self) -> S {
        atoms::moments(&self.cells, self.width).0
    }

    /// [`Self::mean`] and [`Self::variance`] of the masses' values alone, for decisions about
    /// the representation that take no derivatives (so none are computed).
    pub(crate) fn value_moments(&self) -> (f64, f64) {
        let mean = self
            .cells
            .iter()
            .fold(0.0, |acc, (v, m)| acc + m.value() * v);
        let spread = self.cells.iter().fold(0.0, |acc, (v, m)| {
            let d = v - mean;
            acc + m.value() * d * d
        });
        (mean, spread + self.width * self.width / 12.0)
    }

    /// The variance of the distribution as represented: for a density it includes each cell's
    /// own spread `w²/12`.
    pub fn variance(&self) -> S {
        atoms::moments(&self.cells, self.width).1
    }

    /// The atom, or the centre of the cell, of largest mass (the smallest on ties).
    pub fn ml(&self) -> f64 {
        atoms::most_likely(&self.cells)
    }

    /// The smallest atom whose cumulative probability reaches 1/2, or for a density the point
    /// where the (piecewise-linear) distribution function crosses 1/2.
    pub fn median(&self) -> f64 {
        if !self.is_continuous() {
            return atoms::median(&self.cells);
        }
        let mut below = 0.0;
        for (c, m) in &self.cells {
            let m = m.value();
            if below + m >= 0.5 - CDF_SLACK {
                let within = ((0.5 - below) / m).clamp(0.0, 1.0);
                return c - self.width / 2.0 + within * self.width;
            }
            below += m;
        }
        self.range().1
    }

    /// `P(x ≠ 0)`; a density has no mass at any single point.
    pub fn prob_true(&self) -> S {
        let continuous = self.is_continuous();
        sum(self
            .cells
            .iter()
            .filter(|(v, _)| continuous || *v != 0.0)
            .map(|(_, m)| m))
    }

    /// `(int) x`: C truncation toward zero; a density's cells are split at the integers, so
    /// the mass of each integer is exact.
    pub fn to_int(&self) -> Result<ProbInt<S>, Fault> {
        if !self.is_continuous() {
            let ints = self
                .cells
                .iter()
                .map(|(v, m)| Ok((to_int(*v)?, m.clone())))
                .collect::<Result<_, Fault>>()?;
            return ProbInt::from_weights(ints);
        }
        let (lo, hi) = self.range();
        if hi - lo > MAX_VALUES as f64 {
            return Err(Fault::TooManyValues);
        }
        // Cell k of this grid is [k, k + 1): truncation sends it to k, or k + 1 below zero.
        let unit = Grid {
            origin: 0.5,
            width: 1.0,
        };
        let mut dense = Dense::zeros(
            unit,
            to_int(lo.floor())?.saturating_sub(1),
            to_int(hi.ceil())? + 1,
        );
        self.spread_onto(&S::one(), &mut dense);
        let ints = dense
            .masses
            .into_iter()
            .enumerate()
            .map(|(i, m)| {
                let k = dense.first + i as i64;
                (if k < 0 { k + 1 } else { k }, m)
            })
            .collect();
        ProbInt::from_weights(ints)
    }

    /// `probtrunc(&x, bound)`: cells or atoms below `bound` × the largest mass are dropped.
    pub fn trunc(&self, bound: f64) -> Result<Self, Fault> {
        Ok(ProbFloat {
            cells: atoms::trunc(&self.cells, bound)?,
            width: self.width,
        })
    }

    /// `inverse(x)`: normalised `1/p` at each atom, or per cell of a density (whose cells must
    /// cover its range without gaps: the inverse of a zero density is undefined).
    pub fn inverse(&self) -> Result<Self, Fault> {
        if self.is_continuous() {
            let last = self.grid().index(self.cells[self.cells.len() - 1].0);
            if last + 1 != self.cells.len() as i64 {
                return Err(Fault::InverseOfZero);
            }
        }
        // Equal cells make the inverse density ∝ w/m ∝ 1/m per cell, as for atoms.
        Ok(ProbFloat {
            cells: atoms::inverse(&self.cells)?,
            width: self.width,
        })
    }

    /// `self # other`: the normalised product of the two distributions where both have mass.
    /// Atoms meet atoms at equal values; an atom is weighted by the other's density at it;
    /// two densities multiply cell by cell on the finer of their grids.
    pub fn bayes(&self, other: &Self) -> Result<Self, Fault> {
        match (self.is_continuous(), other.is_continuous()) {
            (false, false) => Ok(ProbFloat {
                cells: atoms::bayes(&self.cells, &other.cells)?,
                width: 0.0,
            }),
            (false, true) => self.weighted_by(other),
            (true, false) => other.weighted_by(self),
            (true, true) => {
                let (fine, coarse) = if other.width < self.width {
                    (other, self)
                } else {
                    (self, other)
                };
                let fine = fine.to_dense();
                let (lo, hi) = coarse.range();
                // Indices of a far-away range saturate; saturating steps keep them in range.
                let first = fine.first.max(fine.grid.index(lo).saturating_sub(1));
                let last = (fine.first + fine.masses.len() as i64 - 1)
                    .min(fine.grid.index(hi).saturating_add(1));
                if first > last {
                    return Err(Fault::NoCommonSupport);
                }
                let mut product = Dense::zeros(fine.grid, first, last);
                coarse.spread_onto(&S::one(), &mut product);
                for (i, m) in product.masses.iter_mut().enumerate() {
                    let k = first + i as i64 - fine.first;
                    *m = m.clone() * fine.masses[k as usize].clone();
                }
                Self::from_dense(product).map_err(|_| Fault::NoCommonSupport)
            }
        }
    }

    /// Atoms (self) each weighted by the mass of `density`'s cell containing it (half of
    /// each neighbour's on a cell edge).
    fn weighted_by(&self, density: &Self) -> Result<Self, Fault> {
        let grid = density.grid();
        let mut parts = Vec::new();
        let mut weighted = Vec::new();
        for (x, m) in &self.cells {
            grid.spread(*x, 0.0, &mut parts);
            let at = parts.iter().fold(S::zero(), |acc, &(k, f)| {
                acc + density.mass_at(k) * S::from_f64(f)
            });
            weighted.push((*x, m.clone() * at));
        }
        atoms::normalise(&mut weighted).map_err(|_| Fault::NoCommonSupport)?;
        Ok(ProbFloat {
            cells: weighted,
            width: 0.0,
        })
    }

    /// The mass of cell `k` of this density's grid (0 where absent).
    fn mass_at(&self, k: i64) -> S {
        let grid = self.grid();
        let i = self.cells.partition_point(|(c, _)| grid.index(*c) < k);
        match self.cells.get(i) {
            Some((c, m)) if grid.index(*c) == k => m.clone(),
            _ => S::zero(),
        }
    }

    /// The `probbool` of `self cmp other` for independent operands; exact for atoms and for
    /// piecewise-constant densities alike.
    pub fn compare(&self, other: &Self, cmp: Cmp) -> ProbInt<S> {
        if !self.is_continuous() && !other.is_continuous() {
            let (less, equal) = atoms::less_and_equal(&self.cells, &other.cells);
            let (greater, _) = atoms::less_and_equal(&other.cells, &self.cells);
            return compare::outcome(cmp, less, greater, equal);
        }
        let less = |x: &Self, y: &Self| {
            let mut total = S::zero();
            for (a, ma) in &x.cells {
                for (b, mb) in &y.cells {
                    let p = less_of_cells(a - x.width / 2.0, x.width, b - y.width / 2.0, y.width);
                    if p > 0.0 {
                        total = total + ma.clone() * mb.clone() * S::from_f64(p);
                    }
                }
            }
            total
        };
        // With a density involved, no two values coincide with positive probability.
        compare::outcome(cmp, less(self, other), less(other, self), S::zero())
    }

    /// `prob(x cmp value)`, e.g. `prob(x < 0.3)` is 0.3 for `UNIFORM1D(0, 1)`.
    pub fn prob(&self, cmp: Cmp, value: f64) -> Result<S, Fault> {
        Ok(self.compare(&Self::try_dirac(value)?, cmp).prob_true())
    }
}

/// Rejects non-finite values and turns -0.0 into 0.0, so equal values compare equal.
fn finite_values<S>(list: Vec<(f64, S)>) -> Result<Vec<(f64, S)>, Fault> {
    list.into_iter()
        .map(|(v, m)| {
            if v.is_finite() {
                Ok((v + 0.0, m))
            } else {
                Err(Fault::NotFinite)
            }
        })
        .collect()
}
