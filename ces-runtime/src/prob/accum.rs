//! Accumulators that turn the iterations of a probloop (paper 2.9) into distributions: each
//! iteration adds the value it assigned with the probability of its input combination.

use std::collections::HashMap;

use super::atoms::{merge, AtomBuffer, Value};
use super::compound::{Compound, DimKind};
use super::continuous::{Dense, ProbFloat};
use super::discrete::ProbInt;
use super::fault::Fault;
use super::grid::{floor, round, Grid};
use super::resolution::{atom_limit, cell_limit, resolution};
use super::scalar::Scalar;

/// Collects a `probint` output of a probloop; the result is exact.
pub struct IntAccum<S = f64> {
    values: AtomBuffer<i64, S>,
    bad_weight: bool,
}

impl<S: Scalar> IntAccum<S> {
    pub fn new() -> Self {
        IntAccum {
            values: AtomBuffer::new(),
            bad_weight: false,
        }
    }

    pub fn add(&mut self, value: i64, weight: S) {
        self.bad_weight |= !weight.is_finite();
        self.values.push(value, weight);
    }

    /// Whether no iteration assigned a value.
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    /// The normalised distribution; [`Fault::EmptyResult`] if nothing was added.
    pub fn finish(self) -> Result<ProbInt<S>, Fault> {
        if self.bad_weight {
            return Err(Fault::NotFinite);
        }
        if self.values.is_empty() {
            return Err(Fault::EmptyResult);
        }
        ProbInt::from_weights(self.values.into_merged())
    }
}

impl<S: Scalar> Default for IntAccum<S> {
    fn default() -> Self {
        Self::new()
    }
}

/// Collects an output of a probloop that is only ever assigned constants (cesc finds such
/// outputs: a controller's commands): the iteration names the constant it assigned last by its
/// 1-based slot, and the weight is added to that slot without looking the value up. Finishes
/// as [`FloatAccum`] (values `f64`) or [`IntAccum`] (values `i64`) would with the same values.
pub struct ConstAccum<V, S = f64> {
    values: Vec<V>,
    masses: Vec<S>,
    /// Bit `k` is set once slot `k + 1` has been added to.
    touched: u32,
    not_finite: bool,
}

impl<V: Copy, S: Scalar> ConstAccum<V, S> {
    /// Panics with more than 32 values.
    pub fn new(values: &[V]) -> Self {
        assert!(values.len() <= 32, "at most 32 constants");
        ConstAccum {
            values: values.to_vec(),
            masses: vec![S::zero(); values.len()],
            touched: 0,
            not_finite: false,
        }
    }

    /// Adds `weight` to the constant in `slot` (1-based). Panics if there is no such slot.
    #[inline(always)]
    pub fn add(&mut self, slot: u8, weight: S) {
        let k = slot as usize - 1;
        self.not_finite |= !weight.is_finite();
        self.touched |= 1 << k;
        // 0 + w is w, to the bit (and for a dual, its gradient moved as it is).
        self.masses[k].accumulate(weight);
    }

    /// The constants assigned, with their masses, sorted by value.
    fn points(self) -> Result<Vec<(V, S)>, Fault>
    where
        V: Value,
    {
        if self.not_finite {
            return Err(Fault::NotFinite);
        }
        let touched = self.touched;
        let points: Vec<(V, S)> = self
            .values
            .into_iter()
            .zip(self.masses)
            .enumerate()
            .filter(|(k, _)| touched & (1 << k) != 0)
            .map(|(_, point)| point)
            .collect();
        if points.is_empty() {
            return Err(Fault::EmptyResult);
        }
        Ok(merge(points))
    }
}

impl<S: Scalar> ConstAccum<f64, S> {
    /// As [`FloatAccum::finish`].
    pub fn finish(self, continuous: bool) -> Result<ProbFloat<S>, Fault> {
        let points = self.points()?;
        if continuous {
            density_from_points(&points)
        } else {
            ProbFloat::from_atoms(points)
        }
    }
}

impl<S: Scalar> ConstAccum<i64, S> {
    /// As [`IntAccum::finish`].
    pub fn finish(self) -> Result<ProbInt<S>, Fault> {
        ProbInt::from_weights(self.points()?)
    }
}

/// Collects a `probfloat` output of a probloop.
///
/// The first few thousand values are kept exactly. If they lie on a regular grid (sums of
/// cell centres do), or there are more distinct values than atoms may be kept, later values
/// are binned on a fine grid at O(1) per value; values on the grid's points stay distinct
/// there, others are split linearly between the two nearest points, keeping the mean exact.
pub struct FloatAccum<S = f64> {
    state: FloatState<S>,
    not_finite: bool,
}

enum FloatState<S> {
    Exact(AtomBuffer<f64, S>),
    Binned(Bins<S>),
}

/// Snap tolerance, in grid steps, for a value to count as lying on a bin's point.
const ON_POINT: f64 = 1e-6;

struct Bins<S> {
    grid: Grid,
    first: i64,
    masses: Vec<S>,
    /// Every value so far was on a grid point (so the bins are exact atoms).
    on_grid: bool,
    max_bins: usize,
}

impl<S: Scalar> FloatAccum<S> {
    pub fn new() -> Self {
        FloatAccum {
            state: FloatState::Exact(AtomBuffer::new()),
            not_finite: false,
        }
    }

    #[inline(always)]
    pub fn add(&mut self, value: f64, mut weight: S) {
        // The hot paths, small enough to inline into the probloop body: a value binned, or
        // one of the few a controller's command takes (see `AtomBuffer::push`).
        if value.is_finite() && weight.is_finite() {
            match &mut self.state {
                FloatState::Binned(bins) => {
                    bins.add(value, weight);
                    return;
                }
                FloatState::Exact(buffer) => match buffer.add_to_recent(value + 0.0, weight) {
                    Ok(()) => return,
                    Err(w) => weight = w,
                },
            }
        }
        self.add_rest(value, weight);
    }

    /// Everything but the inline paths: a value that is not finite, or a new one for the
    /// exact buffer.
    #[inline(never)]
    fn add_rest(&mut self, value: f64, weight: S) {
        if !value.is_finite() || !weight.is_finite() {
            // Reported by `finish`, so the loop body stays free of error paths.
            self.not_finite = true;
            return;
        }
        match &mut self.state {
            FloatState::Binned(bins) => bins.add(value, weight),
            // `add` found the value among none of the recent ones.
            FloatState::Exact(buffer) => {
                if buffer.push_new(value + 0.0, weight) {
                    if let Some(bins) = Bins::for_values(buffer.merged()) {
                        self.state = FloatState::Binned(bins);
                    }
                }
            }
        }
    }

    /// Whether no iteration assigned a value.
    pub fn is_empty(&self) -> bool {
        match &self.state {
            FloatState::Exact(buffer) => buffer.is_empty(),
            FloatState::Binned(_) => false,
        }
    }

    /// The normalised distribution. With `continuous` (some input of the loop was a density)
    /// it is a density of about `resolution()` cells covering the values, its cell centres on
    /// the values when those form a regular grid of at most `cell_limit()` points (so a density
    /// enumerated at its cell centres comes back unchanged); otherwise exact atoms, unless
    /// there are more than `atom_limit()`.
    pub fn finish(self, continuous: bool) -> Result<ProbFloat<S>, Fault> {
        if self.not_finite {
            return Err(Fault::NotFinite);
        }
        let (points, exact) = match self.state {
            FloatState::Exact(buffer) if buffer.is_empty() => return Err(Fault::EmptyResult),
            FloatState::Exact(buffer) => (buffer.into_merged(), true),
            FloatState::Binned(bins) => {
                let exact = bins.on_grid;
                (bins.into_points(), exact)
            }
        };
        if exact && !continuous {
            ProbFloat::from_atoms(points)
        } else {
            density_from_points(&points)
        }
    }
}

impl<S: Scalar> Default for FloatAccum<S> {
    fn default() -> Self {
        Self::new()
    }
}

impl<S: Scalar> Bins<S> {
    /// Bins for the values seen so far (sorted, unique), or `None` to keep them exact: a
    /// few irregular values may still come out as atoms.
    fn for_values(values: &[(f64, S)]) -> Option<Self> {
        let max_bins = (8 * cell_limit()).max(1 << 16);
        let lo = values[0].0;
        let hi = values[values.len() - 1].0;
        let (grid, on_grid) = match regular_grid(values.iter().map(|(v, _)| *v)) {
            Some(grid) if (hi - lo) / grid.width < max_bins as f64 / 2.0 => (grid, true),
            _ if values.len() > atom_limit() => {
                let bins = 4 * cell_limit();
                let grid = Grid {
                    origin: lo,
                    width: (hi - lo) / bins as f64,
                };
                (grid, false)
            }
            _ => return None,
        };
        let mut bins = Bins {
            grid,
            first: 0,
            masses: Vec::new(),
            on_grid,
            max_bins,
        };
        for (v, m) in values {
            bins.add(*v, m.clone());
        }
        Some(bins)
    }

    #[inline]
    fn add(&mut self, value: f64, weight: S) {
        loop {
            let t = (value - self.grid.origin) / self.grid.width;
            // On a point if within ON_POINT of the nearest integer (the fraction is exact).
            let below = floor(t);
            let fraction = t - below;
            let (lo, hi) = if fraction <= ON_POINT {
                (below as i64, below as i64)
            } else if 1.0 - fraction <= ON_POINT {
                (below as i64 + 1, below as i64 + 1)
            } else {
                (below as i64, below as i64 + 1)
            };
            let (i, j) = (
                lo.wrapping_sub(self.first) as usize,
                hi.wrapping_sub(self.first) as usize,
            );
            if i >= self.masses.len() || j >= self.masses.len() {
                self.grow(lo, hi);
                continue;
            }
            if i == j {
                self.masses[i].accumulate(weight);
            } else {
                self.on_grid = false;
                let f = fraction;
                self.masses[i].accumulate(weight.clone() * S::from_f64(1.0 - f));
                self.masses[j].accumulate(weight * S::from_f64(f));
            }
            return;
        }
    }

    /// Makes room for bins `lo..=hi`, or doubles the bin width if the span would be too wide.
    #[cold]
    fn grow(&mut self, lo: i64, hi: i64) {
        if self.masses.is_empty() {
            self.first = lo;
            self.masses = vec![S::zero(); (hi - lo + 1) as usize];
            return;
        }
        let len = self.masses.len() as i64;
        let last = self.first + len - 1;
        let (first, end) = (self.first.min(lo), last.max(hi));
        if (end - first + 1) as usize > self.max_bins {
            self.halve();
            return;
        }
        // Extend by the current size on the side that needs it, so growth is amortised.
        let padded = (
            if lo < self.first { first - len } else { first },
            if hi > last { end + len } else { end },
        );
        let (first, end) = if (padded.1 - padded.0 + 1) as usize <= self.max_bins {
            padded
        } else {
            (first, end)
        };
        let mut masses = vec![S::zero(); (end - first + 1) as usize];
        let offset = (self.first - first) as usize;
        for (i, m) in std::mem::take(&mut self.masses).into_iter().enumerate() {
            masses[offset + i] = m;
        }
        self.first = first;
        self.masses = masses;
    }

    /// Doubles the bin width; a bin between two new points is split half and half, which keeps
    /// the mean exact.
    fn halve(&mut self) {
        let half = S::from_f64(0.5);
        let old = std::mem::take(&mut self.masses);
        let old_first = self.first;
        self.grid.width *= 2.0;
        self.on_grid = false;
        self.first = old_first.div_euclid(2);
        let last = (old_first + old.len() as i64 - 1).div_euclid(2) + 1;
        self.masses = vec![S::zero(); (last - self.first + 1) as usize];
        let mut put = |k: i64, m: S| self.masses[(k - self.first) as usize].accumulate(m);
        for (i, m) in old.into_iter().enumerate() {
            let j = old_first + i as i64;
            if j.rem_euclid(2) == 0 {
                put(j / 2, m);
            } else {
                let h = m * half.clone();
                put(j.div_euclid(2), h.clone());
                put(j.div_euclid(2) + 1, h);
            }
        }
    }

    fn into_points(self) -> Vec<(f64, S)> {
        let grid = self.grid;
        let first = self.first;
        self.masses
            .into_iter()
            .enumerate()
            .filter(|(_, m)| m.value() > 0.0)
            .map(|(i, m)| (grid.centre(first + i as i64), m))
            .collect()
    }
}

/// Values within this fraction of their range of each other count as one grid point.
const SAME_POINT: f64 = 1e-9;

/// The grid through sorted `values` if they all lie on one (up to round-off), with its
/// origin at the smallest; `None` for irregular values or a single point.
fn regular_grid(mut values: impl Iterator<Item = f64> + Clone) -> Option<Grid> {
    let mut rest = values.clone();
    let lo = rest.next()?;
    let hi = values.clone().fold(lo, f64::max);
    let tolerance = SAME_POINT * (hi - lo);
    let mut step = f64::INFINITY;
    let mut previous = lo;
    for v in rest {
        if v - previous > tolerance {
            step = step.min(v - previous);
            previous = v;
        }
    }
    if !step.is_finite() {
        return None;
    }
    let on_grid = values.all(|v| {
        let t = (v - lo) / step;
        (t - round(t)).abs() <= ON_POINT
    });
    on_grid.then_some(Grid {
        origin: lo,
        width: step,
    })
}

/// The grid a continuous probloop result is deposited on: through the values if they are a
/// regular grid of at most `cell_limit()` points, else `resolution()` cells whose end centres
/// are the smallest and largest value. `None` if all values coincide.
fn output_grid(values: impl Iterator<Item = f64> + Clone) -> Option<Grid> {
    let mut all = values.clone();
    let lo = all.next()?;
    let hi = all.fold(lo, f64::max);
    if hi - lo <= 0.0 {
        return None;
    }
    match regular_grid(values) {
        Some(grid) if (hi - lo) / grid.width < cell_limit() as f64 => Some(grid),
        _ => {
            let n = resolution().max(2);
            Some(Grid {
                origin: lo,
                width: (hi - lo) / (n - 1) as f64,
            })
        }
    }
}

/// A density from weighted points sorted by value (see [`FloatAccum::finish`]); a single
/// point stays a Dirac.
pub(crate) fn density_from_points<S: Scalar>(points: &[(f64, S)]) -> Result<ProbFloat<S>, Fault> {
    let Some(grid) = output_grid(points.iter().map(|(v, _)| *v)) else {
        return ProbFloat::from_atoms(points.to_vec());
    };
    let last = grid.index(points[points.len() - 1].0) + 1;
    let mut dense = Dense::zeros(grid, 0, last);
    for (v, m) in points {
        for (k, f) in grid.deposit(*v) {
            if f > 0.0 {
                dense.add(k, m.clone() * S::from_f64(f));
            }
        }
    }
    ProbFloat::from_dense(dense)
}

/// Collects a compound output of a probloop: exact joint points, or with `continuous` a grid
/// of about `resolution()` cells per `probfloat` dimension, chosen as for [`FloatAccum`].
pub struct CompoundAccum<S = f64> {
    kinds: Vec<DimKind>,
    cells: HashMap<Vec<u64>, S>,
    key: Vec<u64>,
    not_finite: bool,
}

impl<S: Scalar> CompoundAccum<S> {
    pub fn new(kinds: &[DimKind]) -> Self {
        CompoundAccum {
            kinds: kinds.to_vec(),
            cells: HashMap::new(),
            key: Vec::with_capacity(kinds.len()),
            not_finite: false,
        }
    }

    /// Adds one joint value. Panics if `point` does not have one coordinate per dimension.
    pub fn add(&mut self, point: &[f64], weight: S) {
        assert_eq!(
            point.len(),
            self.kinds.len(),
            "compound point of the wrong dimension"
        );
        if !weight.is_finite() || point.iter().any(|x| !x.is_finite()) {
            self.not_finite = true;
            return;
        }
        self.key.clear();
        self.key.extend(point.iter().map(|x| (x + 0.0).to_bits()));
        if let Some(m) = self.cells.get_mut(self.key.as_slice()) {
            m.accumulate(weight);
        } else {
            self.cells.insert(self.key.clone(), weight);
        }
    }

    pub fn is_empty(&self) -> bool {
        self.cells.is_empty()
    }

    pub fn finish(self, continuous: bool) -> Result<Compound<S>, Fault> {
        if self.not_finite {
            return Err(Fault::NotFinite);
        }
        if self.cells.is_empty() {
            return Err(Fault::EmptyResult);
        }
        let mut keyed: Vec<(Vec<u64>, S)> = self.cells.into_iter().collect();
        keyed.sort_by(|a, b| a.0.cmp(&b.0));
        let cells: Vec<(Vec<f64>, S)> = keyed
            .into_iter()
            .map(|(key, m)| (key.into_iter().map(f64::from_bits).collect(), m))
            .collect();
        let has_float = self.kinds.contains(&DimKind::Float);
        let grids: Vec<Option<Grid>> = if continuous || (has_float && cells.len() > atom_limit()) {
            (0..self.kinds.len())
                .map(|d| match self.kinds[d] {
                    DimKind::Int => None,
                    DimKind::Float => {
                        let mut values: Vec<f64> = cells.iter().map(|(p, _)| p[d]).collect();
                        values.sort_by(f64::total_cmp);
                        values.dedup();
                        output_grid(values.into_iter())
                    }
                })
                .collect()
        } else {
            vec![None; self.kinds.len()]
        };
        Compound::from_points(&self.kinds, &grids, cells)
    }
}
