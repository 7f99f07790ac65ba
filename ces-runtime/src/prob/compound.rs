//! Compounds (paper 2.8): joint distributions over several `probint`/`probfloat` dimensions,
//! stored sparsely as cells.

use core::cmp::Ordering;
use core::ops::Range;
use std::collections::{HashMap, HashSet};

use super::atoms;
use super::continuous::{Dense, ProbFloat};
use super::discrete::{to_int, ProbInt};
use super::fault::Fault;
use super::grid::Grid;
use super::resolution::COMPOUND_BUDGET;
use super::scalar::Scalar;

/// The type of one dimension of a compound.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum DimKind {
    Int,
    Float,
}

/// The distribution of one dimension of a compound.
#[derive(Clone, Debug, PartialEq)]
pub enum Marginal<S = f64> {
    Int(ProbInt<S>),
    Float(ProbFloat<S>),
}

impl<S: Scalar> Marginal<S> {
    /// The marginal of an integer dimension (the compiler only asks for it on one).
    pub fn into_int(self) -> ProbInt<S> {
        match self {
            Marginal::Int(d) => d,
            Marginal::Float(_) => unreachable!("integer marginal of a float dimension"),
        }
    }

    /// The marginal as a `probfloat`; an integer dimension converts exactly.
    pub fn into_float(self) -> ProbFloat<S> {
        match self {
            Marginal::Int(d) => d.to_float(),
            Marginal::Float(d) => d,
        }
    }
}

/// A joint distribution over `dims()` dimensions: cells with a point (an exact value per exact
/// dimension, a cell centre per continuous one) and a mass. Invariants as for the
/// one-dimensional types: points sorted lexicographically and unique, masses > 0 summing to 1.
/// A dimension is continuous (cell width > 0) only if it is `Float`.
#[derive(Clone, Debug, PartialEq)]
pub struct Compound<S = f64> {
    kinds: Vec<DimKind>,
    grids: Vec<Option<Grid>>,
    widths: Vec<f64>,
    points: Vec<f64>,
    masses: Vec<S>,
}

/// A cell address: per dimension, an exact value's bits or a grid index.
type Key = Vec<i64>;

fn key_of(grid: &Option<Grid>, x: f64) -> i64 {
    match grid {
        None => (x + 0.0).to_bits() as i64,
        Some(g) => g.index(x),
    }
}

fn coordinate(grid: &Option<Grid>, k: i64) -> f64 {
    match grid {
        None => f64::from_bits(k as u64),
        Some(g) => g.centre(k),
    }
}

/// Calls `f` with every choice of one entry per list.
fn for_each_combination<T: Copy>(lists: &[Vec<T>], f: &mut impl FnMut(&[T])) {
    fn walk<T: Copy>(lists: &[Vec<T>], chosen: &mut Vec<T>, f: &mut impl FnMut(&[T])) {
        match lists.split_first() {
            None => f(chosen),
            Some((head, tail)) => {
                for &item in head {
                    chosen.push(item);
                    walk(tail, chosen, f);
                    chosen.pop();
                }
            }
        }
    }
    walk(lists, &mut Vec::with_capacity(lists.len()), f);
}

fn add_to<S: Scalar>(cells: &mut HashMap<Key, S>, key: &[i64], m: S) {
    if let Some(slot) = cells.get_mut(key) {
        slot.accumulate(m);
    } else {
        cells.insert(key.to_vec(), m);
    }
}

/// A marginal as the keys and masses of one dimension, with its grid (`None`: exact).
/// One dimension of a compound being built: its grid (none if exact) and its keyed masses.
type Axis<S> = (Option<Grid>, Vec<(i64, S)>);

fn axis_of<S: Scalar>(marginal: &Marginal<S>) -> Axis<S> {
    let (grid, support): (Option<Grid>, Vec<(f64, S)>) = match marginal {
        Marginal::Int(p) => (
            None,
            p.support()
                .iter()
                .map(|(v, m)| (*v as f64, m.clone()))
                .collect(),
        ),
        Marginal::Float(p) => (p.is_continuous().then(|| p.grid()), p.support().to_vec()),
    };
    let keys = support
        .into_iter()
        .map(|(x, m)| (key_of(&grid, x), m))
        .collect();
    (grid, keys)
}

impl Compound<f64> {
    /// The same distribution with masses of another scalar type, as constants.
    pub fn lifted<T: Scalar>(self) -> Compound<T> {
        Compound {
            kinds: self.kinds,
            grids: self.grids,
            widths: self.widths,
            points: self.points,
            masses: self.masses.into_iter().map(T::from_f64).collect(),
        }
    }
}

impl<S: Scalar> Compound<S> {
    /// All mass on `point`. Panics if the lengths differ or a coordinate is not finite; see
    /// [`Compound::try_dirac`].
    pub fn dirac(kinds: &[DimKind], point: &[f64]) -> Self {
        Self::try_dirac(kinds, point).expect("Compound::dirac of a bad point")
    }

    pub fn try_dirac(kinds: &[DimKind], point: &[f64]) -> Result<Self, Fault> {
        if kinds.len() != point.len() {
            return Err(Fault::DimensionMismatch);
        }
        if point.iter().any(|x| !x.is_finite()) {
            return Err(Fault::NotFinite);
        }
        Ok(Compound {
            kinds: kinds.to_vec(),
            grids: vec![None; kinds.len()],
            widths: vec![0.0; kinds.len()],
            points: point.iter().map(|x| x + 0.0).collect(),
            masses: vec![S::one()],
        })
    }

    /// The joint distribution of independent marginals (their product). If it would exceed
    /// `COMPOUND_BUDGET` cells, the continuous marginals with most cells are coarsened first;
    /// [`Fault::TooManyValues`] if exact dimensions alone exceed it.
    pub fn independent(marginals: Vec<Marginal<S>>) -> Result<Self, Fault> {
        let kinds: Vec<DimKind> = marginals
            .iter()
            .map(|m| match m {
                Marginal::Int(_) => DimKind::Int,
                Marginal::Float(_) => DimKind::Float,
            })
            .collect();
        let mut axes: Vec<Axis<S>> = marginals.iter().map(axis_of).collect();
        while axes.iter().map(|(_, e)| e.len() as f64).product::<f64>() > COMPOUND_BUDGET as f64 {
            let widest = axes
                .iter_mut()
                .filter(|(g, e)| g.is_some() && e.len() > 1)
                .max_by_key(|(_, e)| e.len())
                .ok_or(Fault::TooManyValues)?;
            *widest = coarsen_axis(widest);
        }
        let mut cells: HashMap<Key, S> = HashMap::from([(Vec::new(), S::one())]);
        for (_, entries) in &axes {
            let mut next = HashMap::with_capacity(cells.len() * entries.len());
            for (key, m) in &cells {
                for (k, md) in entries {
                    let mut key = key.clone();
                    key.push(*k);
                    next.insert(key, m.clone() * md.clone());
                }
            }
            cells = next;
        }
        Self::from_keyed(kinds, axes.into_iter().map(|(g, _)| g).collect(), cells)
    }

    /// `UNIFORM3D` and friends: independent uniforms per dimension (`resolution()` cells per
    /// `Float` dimension, the integers of `[lo, hi)` per `Int` one).
    pub fn uniform(kinds: &[DimKind], bounds: &[(f64, f64)]) -> Result<Self, Fault> {
        if kinds.len() != bounds.len() {
            return Err(Fault::DimensionMismatch);
        }
        let marginals = kinds
            .iter()
            .zip(bounds)
            .map(|(kind, &(lo, hi))| match kind {
                DimKind::Int => Ok(Marginal::Int(ProbInt::uniform(to_int(lo)?, to_int(hi)?)?)),
                DimKind::Float => Ok(Marginal::Float(ProbFloat::uniform(lo, hi)?)),
            })
            .collect::<Result<_, Fault>>()?;
        Self::independent(marginals)
    }

    /// Cells from weighted points: exact in dimensions without a grid, deposited linearly on
    /// the two nearest centres in those with one.
    pub(crate) fn from_points(
        kinds: &[DimKind],
        grids: &[Option<Grid>],
        points: Vec<(Vec<f64>, S)>,
    ) -> Result<Self, Fault> {
        let mut cells = HashMap::new();
        let mut lists: Vec<Vec<(i64, f64)>> = vec![Vec::new(); kinds.len()];
        for (point, m) in points {
            for (d, list) in lists.iter_mut().enumerate() {
                list.clear();
                match &grids[d] {
                    None => list.push((key_of(&None, point[d]), 1.0)),
                    Some(g) => {
                        list.extend(g.deposit(point[d]).into_iter().filter(|(_, f)| *f > 0.0))
                    }
                }
            }
            for_each_combination(&lists, &mut |choice: &[(i64, f64)]| {
                let key: Key = choice.iter().map(|(k, _)| *k).collect();
                let f: f64 = choice.iter().map(|(_, f)| f).product();
                add_to(&mut cells, &key, m.clone() * S::from_f64(f));
            });
        }
        Self::from_keyed(kinds.to_vec(), grids.to_vec(), cells)
    }

    /// The central constructor: drops empty cells, coarsens continuous dimensions while over
    /// budget, normalises, sorts.
    fn from_keyed(
        kinds: Vec<DimKind>,
        mut grids: Vec<Option<Grid>>,
        mut cells: HashMap<Key, S>,
    ) -> Result<Self, Fault> {
        cells.retain(|_, m| m.value() > 0.0);
        while cells.len() > COMPOUND_BUDGET {
            let distinct = |d: usize| cells.keys().map(|k| k[d]).collect::<HashSet<_>>().len();
            let d = (0..kinds.len())
                .filter(|&d| grids[d].is_some() && distinct(d) > 1)
                .max_by_key(|&d| distinct(d))
                .ok_or(Fault::TooManyValues)?;
            grids[d] = grids[d].map(|g| g.coarsen(2));
            let mut coarser = HashMap::with_capacity(cells.len() / 2);
            for (mut key, m) in cells {
                key[d] = key[d].div_euclid(2);
                add_to(&mut coarser, &key, m);
            }
            cells = coarser;
        }
        let mut cells: Vec<(Key, S)> = cells.into_iter().collect();
        cells.sort_by(|a, b| a.0.cmp(&b.0));
        let total = atoms::total(cells.iter().map(|(_, m)| m))?;
        let mut entries: Vec<(Vec<f64>, S)> = cells
            .into_iter()
            .map(|(key, m)| {
                let point = key
                    .iter()
                    .zip(&grids)
                    .map(|(k, g)| coordinate(g, *k))
                    .collect();
                (point, m / total.clone())
            })
            .collect();
        if entries
            .iter()
            .any(|(p, _)| p.iter().any(|x| !x.is_finite()))
        {
            return Err(Fault::NotFinite);
        }
        entries.sort_by(|a, b| lexicographic(&a.0, &b.0));
        let widths = grids.iter().map(|g| g.map_or(0.0, |g| g.width)).collect();
        let mut points = Vec::with_capacity(entries.len() * kinds.len());
        let mut masses = Vec::with_capacity(entries.len());
        for (p, m) in entries {
            points.extend(p);
            masses.push(m);
        }
        Ok(Compound {
            kinds,
            grids,
            widths,
            points,
            masses,
        })
    }

    pub fn dims(&self) -> usize {
        self.kinds.len()
    }

    pub fn kinds(&self) -> &[DimKind] {
        &self.kinds
    }

    /// The number of cells.
    pub fn len(&self) -> usize {
        self.masses.len()
    }

    /// Always false (a distribution is never empty).
    pub fn is_empty(&self) -> bool {
        false
    }

    /// Cell `i`: its point (one coordinate per dimension) and mass.
    pub fn cell(&self, i: usize) -> (&[f64], &S) {
        let d = self.dims();
        (&self.points[i * d..(i + 1) * d], &self.masses[i])
    }

    /// All cells in order: what a probloop over a compound enumerates.
    pub fn iter(&self) -> impl Iterator<Item = (&[f64], &S)> + '_ {
        (0..self.len()).map(|i| self.cell(i))
    }

    /// Per dimension, the cell width (0 where exact).
    pub fn cell_widths(&self) -> &[f64] {
        &self.widths
    }

    pub fn is_continuous(&self) -> bool {
        self.grids.iter().any(Option::is_some)
    }

    fn key(&self, i: usize) -> Key {
        let (point, _) = self.cell(i);
        point
            .iter()
            .zip(&self.grids)
            .map(|(x, g)| key_of(g, *x))
            .collect()
    }

    pub fn mean(&self, d: usize) -> S {
        self.iter()
            .fold(S::zero(), |acc, (p, m)| acc + m.clone() * S::from_f64(p[d]))
    }

    /// `x.field`: the distribution of dimension `d`, summed over the others.
    pub fn marginal(&self, d: usize) -> Marginal<S> {
        const NORMALISED: &str = "a marginal of a normalised compound is normalised";
        let column = || self.iter().map(|(p, m)| (p[d], m.clone()));
        match (self.kinds[d], self.grids[d]) {
            (DimKind::Int, _) => Marginal::Int(
                ProbInt::from_weights(column().map(|(x, m)| (x as i64, m)).collect())
                    .expect(NORMALISED),
            ),
            (DimKind::Float, None) => {
                Marginal::Float(ProbFloat::from_atoms(column().collect()).expect(NORMALISED))
            }
            (DimKind::Float, Some(grid)) => {
                let keys: Vec<(i64, S)> = column().map(|(x, m)| (grid.index(x), m)).collect();
                let first = keys
                    .iter()
                    .map(|(k, _)| *k)
                    .min()
                    .expect("compounds are not empty");
                let last = keys
                    .iter()
                    .map(|(k, _)| *k)
                    .max()
                    .expect("compounds are not empty");
                let mut dense = Dense::zeros(grid, first, last);
                for (k, m) in keys {
                    dense.add(k, m);
                }
                Marginal::Float(ProbFloat::from_dense(dense).expect(NORMALISED))
            }
        }
    }

    /// `x.field = value`: dimension `d` replaced by `value`, independent of the others (whose
    /// joint distribution is kept). The value is converted to the dimension's type as C would.
    pub fn set_marginal(&self, d: usize, value: Marginal<S>) -> Result<Self, Fault> {
        let value = match (self.kinds[d], value) {
            (DimKind::Int, Marginal::Float(f)) => Marginal::Int(f.to_int()?),
            (DimKind::Float, Marginal::Int(i)) => Marginal::Float(i.to_float()),
            (_, same) => same,
        };
        let (grid, entries) = axis_of(&value);
        let mut rest: HashMap<Key, S> = HashMap::new();
        for i in 0..self.len() {
            let mut key = self.key(i);
            key.remove(d);
            add_to(&mut rest, &key, self.masses[i].clone());
        }
        let mut cells = HashMap::with_capacity(rest.len() * entries.len());
        for (key, m) in &rest {
            for (k, md) in &entries {
                let mut key = key.clone();
                key.insert(d, *k);
                cells.insert(key, m.clone() * md.clone());
            }
        }
        let mut grids = self.grids.clone();
        grids[d] = grid;
        Self::from_keyed(self.kinds.clone(), grids, cells)
    }

    /// The cells spread exactly onto per-dimension targets (`None`: keep exact values, only
    /// for dimensions that are exact here), scaled by `weight`, added to `cells`. Target cells
    /// outside `within` (per dimension) are left out where a cell spreads over several.
    fn spread_into(
        &self,
        targets: &[Option<Grid>],
        within: &[Range<i64>],
        weight: &S,
        cells: &mut HashMap<Key, S>,
    ) {
        let mut lists: Vec<Vec<(i64, f64)>> = vec![Vec::new(); self.dims()];
        for i in 0..self.len() {
            let (point, m) = self.cell(i);
            for (d, list) in lists.iter_mut().enumerate() {
                match &targets[d] {
                    None => *list = vec![(key_of(&None, point[d]), 1.0)],
                    Some(g) => g.spread_within(point[d], self.widths[d], within[d].clone(), list),
                }
            }
            for_each_combination(&lists, &mut |choice: &[(i64, f64)]| {
                let key: Key = choice.iter().map(|(k, _)| *k).collect();
                let f: f64 = choice.iter().map(|(_, f)| f).product();
                add_to(cells, &key, weight.clone() * m.clone() * S::from_f64(f));
            });
        }
    }

    /// Σ weight·item over compounds of the same kinds, on one grid per dimension (that of
    /// the finest item continuous there).
    pub(crate) fn mix(weighted: &[(S, &Self)]) -> Result<Self, Fault> {
        let first = weighted.first().ok_or(Fault::ZeroTotal)?.1;
        if weighted.iter().any(|(_, c)| c.kinds != first.kinds) {
            return Err(Fault::DimensionMismatch);
        }
        let targets: Vec<Option<Grid>> = (0..first.dims())
            .map(|d| {
                weighted
                    .iter()
                    .filter_map(|(_, c)| c.grids[d])
                    .min_by(|a, b| a.width.total_cmp(&b.width))
            })
            .collect();
        let everywhere = vec![i64::MIN..i64::MAX; first.dims()];
        let mut cells = HashMap::new();
        for (w, c) in weighted {
            c.spread_into(&targets, &everywhere, w, &mut cells);
        }
        Self::from_keyed(first.kinds.clone(), targets, cells)
    }

    /// `self # other`, by the one-dimensional rules applied per dimension: exact coordinates
    /// must match; an exact coordinate is weighted by the other's density at it; continuous
    /// dimensions multiply cell by cell on the finer grid.
    pub fn bayes(&self, other: &Self) -> Result<Self, Fault> {
        if self.kinds != other.kinds {
            return Err(Fault::DimensionMismatch);
        }
        let exact_in = |a: &Self, b: &Self| {
            (0..a.dims()).any(|d| a.grids[d].is_none() && b.grids[d].is_some())
        };
        let (p, q) = match (exact_in(self, other), exact_in(other, self)) {
            (true, true) => return Err(Fault::MixedCompoundGrids),
            (false, true) => (other, self),
            _ => (self, other),
        };
        // Per dimension: the grid q is keyed on (and p probes), `None` where both are exact.
        let common: Vec<Option<Grid>> = (0..p.dims())
            .map(|d| match (p.grids[d], q.grids[d]) {
                (Some(a), Some(b)) => Some(if a.width < b.width { a } else { b }),
                (_, b) => b,
            })
            .collect();
        // p's exact dimensions stay exact in the result, whatever q is there.
        let result_grids: Vec<Option<Grid>> =
            (0..p.dims()).map(|d| p.grids[d].and(common[d])).collect();
        // Per dimension, the common cells p probes: each of p's cells (an atom where p is
        // exact) spread onto the common grid.
        let probes = |i: usize, d: usize, parts: &mut Vec<(i64, f64)>| {
            let width = if result_grids[d].is_some() {
                p.widths[d]
            } else {
                0.0
            };
            parts.clear();
            if let Some(g) = &common[d] {
                g.spread(p.cell(i).0[d], width, parts);
            }
        };
        // q is spread only over the box of cells p probes: a belief narrow beside a wide
        // estimate probes few of the many fine cells q would spread onto.
        let mut bounds = vec![(i64::MAX, i64::MIN); p.dims()];
        let mut parts = Vec::new();
        for i in 0..p.len() {
            for (d, (lo, hi)) in bounds.iter_mut().enumerate() {
                probes(i, d, &mut parts);
                for &(k, _) in &parts {
                    (*lo, *hi) = ((*lo).min(k), (*hi).max(k));
                }
            }
        }
        let within: Vec<Range<i64>> = bounds
            .iter()
            .map(|&(lo, hi)| lo..hi.saturating_add(1))
            .collect();
        let mut keyed = HashMap::new();
        q.spread_into(&common, &within, &S::one(), &mut keyed);
        let mut cells = HashMap::new();
        let mut lists: Vec<Vec<(i64, i64, f64)>> = vec![Vec::new(); p.dims()];
        for i in 0..p.len() {
            let (point, m) = p.cell(i);
            for (d, list) in lists.iter_mut().enumerate() {
                list.clear();
                let own = key_of(&None, point[d]);
                probes(i, d, &mut parts);
                match (&common[d], &result_grids[d]) {
                    (None, _) => list.push((own, own, 1.0)),
                    (Some(_), None) => list.extend(parts.iter().map(|&(k, f)| (own, k, f))),
                    (Some(_), Some(_)) => list.extend(parts.iter().map(|&(k, f)| (k, k, f))),
                }
            }
            for_each_combination(&lists, &mut |choice: &[(i64, i64, f64)]| {
                let probe: Key = choice.iter().map(|c| c.1).collect();
                if let Some(qm) = keyed.get(&probe) {
                    let key: Key = choice.iter().map(|c| c.0).collect();
                    let f: f64 = choice.iter().map(|c| c.2).product();
                    add_to(&mut cells, &key, m.clone() * qm.clone() * S::from_f64(f));
                }
            });
        }
        Self::from_keyed(p.kinds.clone(), result_grids, cells).map_err(|fault| match fault {
            Fault::ZeroTotal => Fault::NoCommonSupport,
            other => other,
        })
    }

    /// These cells' subset `(index, new mass)`: what `trunc` and `inverse` return.
    fn with_masses(&self, masses: Vec<(usize, S)>) -> Self {
        let d = self.dims();
        let mut points = Vec::with_capacity(masses.len() * d);
        for (i, _) in &masses {
            points.extend_from_slice(self.cell(*i).0);
        }
        Compound {
            points,
            masses: masses.into_iter().map(|(_, m)| m).collect(),
            ..self.clone_shape()
        }
    }

    fn clone_shape(&self) -> Self {
        Compound {
            kinds: self.kinds.clone(),
            grids: self.grids.clone(),
            widths: self.widths.clone(),
            points: Vec::new(),
            masses: Vec::new(),
        }
    }

    fn indexed_masses(&self) -> Vec<(usize, S)> {
        self.masses.iter().cloned().enumerate().collect()
    }

    /// `probtrunc(&x, bound)` over the cells.
    pub fn trunc(&self, bound: f64) -> Result<Self, Fault> {
        Ok(self.with_masses(atoms::trunc(&self.indexed_masses(), bound)?))
    }

    /// `inverse(x)`: normalised `1/p` per cell. A continuous compound must fill the box of its
    /// grid (an absent cell is a zero of the density).
    pub fn inverse(&self) -> Result<Self, Fault> {
        if self.is_continuous() {
            let mut box_cells = 1.0;
            for d in 0..self.dims() {
                let keys: Vec<i64> = (0..self.len())
                    .map(|i| key_of(&self.grids[d], self.cell(i).0[d]))
                    .collect();
                box_cells *= match self.grids[d] {
                    None => keys.iter().collect::<HashSet<_>>().len() as f64,
                    Some(_) => {
                        let lo = keys.iter().min().expect("compounds are not empty");
                        let hi = keys.iter().max().expect("compounds are not empty");
                        (hi - lo + 1) as f64
                    }
                };
            }
            if (self.len() as f64) < box_cells {
                return Err(Fault::InverseOfZero);
            }
        }
        Ok(self.with_masses(atoms::inverse(&self.indexed_masses())?))
    }
}

fn lexicographic(a: &[f64], b: &[f64]) -> Ordering {
    a.iter()
        .zip(b)
        .map(|(x, y)| x.total_cmp(y))
        .find(|o| o.is_ne())
        .unwrap_or(Ordering::Equal)
}

/// Merges pairs of adjacent cells of a continuous axis (sorted keys).
fn coarsen_axis<S: Scalar>(axis: &(Option<Grid>, Vec<(i64, S)>)) -> (Option<Grid>, Vec<(i64, S)>) {
    let (grid, entries) = axis;
    let merged = atoms::merge(
        entries
            .iter()
            .map(|(k, m)| (k.div_euclid(2), m.clone()))
            .collect(),
    );
    (grid.map(|g| g.coarsen(2)), merged)
}
