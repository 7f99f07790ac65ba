//! Finite distributions as `(value, mass)` lists sorted by value: the operations that `probint`,
//! the atoms of `probfloat` and (where only masses matter) density cells share.

use core::cmp::Ordering;
use core::fmt::Debug;

use super::fault::Fault;
use super::scalar::{sum, Scalar};

/// A value an exact distribution ranges over.
pub(crate) trait Value: Copy + PartialEq + Debug + 'static {
    fn to_f64(self) -> f64;

    /// An integer in the values' order, for sorting.
    fn key(self) -> i64;

    fn order(&self, other: &Self) -> Ordering {
        self.key().cmp(&other.key())
    }
}

impl Value for i64 {
    fn to_f64(self) -> f64 {
        self as f64
    }

    fn key(self) -> i64 {
        self
    }
}

impl Value for f64 {
    fn to_f64(self) -> f64 {
        self
    }

    // The bits of `total_cmp`'s order. Stored values are finite and never -0.0, so that is
    // the numeric one.
    fn key(self) -> i64 {
        let bits = self.to_bits() as i64;
        bits ^ (((bits >> 63) as u64) >> 1) as i64
    }
}

/// Sorts by value and adds up the masses of equal values, in the order they were listed.
pub(crate) fn merge<V: Value, S: Scalar>(mut list: Vec<(V, S)>) -> Vec<(V, S)> {
    // Sorting (value, position) pairs and then moving each mass once is faster than moving
    // (value, mass) pairs around: a dual mass is four words. Ties broken by position give
    // the stable order, so equal values are added up as listed.
    let mut order: Vec<(i64, u32)> = list
        .iter()
        .zip(0..)
        .map(|((v, _), i)| (v.key(), i))
        .collect();
    order.sort_unstable();
    let mut out: Vec<(V, S)> = Vec::with_capacity(list.len());
    for (_, i) in order {
        let (v, m) = (
            list[i as usize].0,
            core::mem::replace(&mut list[i as usize].1, S::zero()),
        );
        match out.last_mut() {
            Some(last) if last.0 == v => last.1.accumulate(m),
            _ => out.push((v, m)),
        }
    }
    out
}

/// The total mass, checked to be one we can divide by.
pub(crate) fn total<'a, S: Scalar>(masses: impl IntoIterator<Item = &'a S>) -> Result<S, Fault> {
    let total = sum(masses);
    if !total.is_finite() {
        Err(Fault::NotFinite)
    } else if total.value() <= 0.0 {
        Err(Fault::ZeroTotal)
    } else {
        Ok(total)
    }
}

/// Drops zero masses and scales the rest to sum to 1.
pub(crate) fn normalise<T, S: Scalar>(list: &mut Vec<(T, S)>) -> Result<(), Fault> {
    list.retain(|(_, m)| m.value() > 0.0);
    let total = total(list.iter().map(|(_, m)| m))?;
    let mut underflow = false;
    for (_, m) in list.iter_mut() {
        *m = m.clone() / total.clone();
        underflow |= m.value() <= 0.0;
    }
    // A mass below 2⁻¹⁰⁷⁴ of the total underflows to 0: it is gone, so its value goes too.
    if underflow {
        list.retain(|(_, m)| m.value() > 0.0);
    }
    Ok(())
}

/// A distribution from probabilities written by the programmer: checked, merged, normalised.
pub(crate) fn from_user<V: Value, S: Scalar>(list: &[(V, S)]) -> Result<Vec<(V, S)>, Fault> {
    for (_, p) in list {
        if !p.is_finite() {
            return Err(Fault::NotFinite);
        }
        if p.value() < 0.0 {
            return Err(Fault::NegativeProbability);
        }
    }
    let mut merged = merge(list.to_vec());
    normalise(&mut merged)?;
    Ok(merged)
}

/// `probtrunc`: drops entries whose mass is below `bound` times the largest, renormalises.
pub(crate) fn trunc<T: Clone, S: Scalar>(
    list: &[(T, S)],
    bound: f64,
) -> Result<Vec<(T, S)>, Fault> {
    if !(0.0..=1.0).contains(&bound) {
        return Err(Fault::ProbabilityRange(bound));
    }
    let threshold = bound * list.iter().map(|(_, m)| m.value()).fold(0.0, f64::max);
    let mut kept: Vec<(T, S)> = list
        .iter()
        .filter(|(_, m)| m.value() >= threshold)
        .cloned()
        .collect();
    normalise(&mut kept)?;
    Ok(kept)
}

/// Normalised `1/p` over the entries (all of which have mass > 0).
pub(crate) fn inverse<T: Clone, S: Scalar>(list: &[(T, S)]) -> Result<Vec<(T, S)>, Fault> {
    let mut inv: Vec<(T, S)> = list
        .iter()
        .map(|(v, m)| (v.clone(), S::one() / m.clone()))
        .collect();
    normalise(&mut inv)?;
    Ok(inv)
}

/// Mean and variance of point masses (or of cells of `width`, whose uniform spread adds
/// `width²/12`).
pub(crate) fn moments<V: Value, S: Scalar>(list: &[(V, S)], width: f64) -> (S, S) {
    let mean = list.iter().fold(S::zero(), |acc, (v, m)| {
        acc + m.clone() * S::from_f64(v.to_f64())
    });
    let spread = list.iter().fold(S::zero(), |acc, (v, m)| {
        let d = S::from_f64(v.to_f64()) - mean.clone();
        acc + m.clone() * d.clone() * d
    });
    (mean, spread + S::from_f64(width * width / 12.0))
}

/// The value of the largest mass; the smallest such value on ties.
pub(crate) fn most_likely<V: Value, S: Scalar>(list: &[(V, S)]) -> V {
    let mut best = &list[0];
    for entry in &list[1..] {
        if entry.1.value() > best.1.value() {
            best = entry;
        }
    }
    best.0
}

/// Rounding lets a cumulative sum that is mathematically 0.5 fall just short of it.
pub(crate) const CDF_SLACK: f64 = 1e-12;

/// The smallest value whose cumulative probability reaches 1/2.
pub(crate) fn median<V: Value, S: Scalar>(list: &[(V, S)]) -> V {
    let mut cdf = 0.0;
    for (v, m) in list {
        cdf += m.value();
        if cdf >= 0.5 - CDF_SLACK {
            return *v;
        }
    }
    list[list.len() - 1].0
}

/// `#` of two exact distributions: the normalised product at the values both hold.
pub(crate) fn bayes<V: Value, S: Scalar>(a: &[(V, S)], b: &[(V, S)]) -> Result<Vec<(V, S)>, Fault> {
    let (mut i, mut j) = (0, 0);
    let mut out = Vec::new();
    while i < a.len() && j < b.len() {
        match a[i].0.order(&b[j].0) {
            Ordering::Less => i += 1,
            Ordering::Greater => j += 1,
            Ordering::Equal => {
                out.push((a[i].0, a[i].1.clone() * b[j].1.clone()));
                i += 1;
                j += 1;
            }
        }
    }
    if out.is_empty() {
        return Err(Fault::NoCommonSupport);
    }
    normalise(&mut out).map_err(|_| Fault::NoCommonSupport)?;
    Ok(out)
}

/// `P(x < y)` and `P(x = y)` for independent exact `x` and `y`, in one sweep.
pub(crate) fn less_and_equal<V: Value, S: Scalar>(x: &[(V, S)], y: &[(V, S)]) -> (S, S) {
    let (mut below, mut less, mut equal) = (S::zero(), S::zero(), S::zero());
    let mut i = 0;
    for (yv, ym) in y {
        while i < x.len() && x[i].0.order(yv) == Ordering::Less {
            below = below + x[i].1.clone();
            i += 1;
        }
        less = less + ym.clone() * below.clone();
        if i < x.len() && x[i].0 == *yv {
            equal = equal + ym.clone() * x[i].1.clone();
        }
    }
    (less, equal)
}

/// Raw entries are merged when the buffer has doubled since the last merge, so memory stays
/// proportional to the number of distinct values while adds stay amortised O(log n).
pub(crate) struct AtomBuffer<V, S> {
    entries: Vec<(V, S)>,
    merge_at: usize,
}

/// Raw entries buffered before the first merge.
pub(crate) const FIRST_MERGE: usize = 4096;

/// How many of the last entries a new one is compared with.
const RECENT: usize = 4;

impl<V: Value, S: Scalar> AtomBuffer<V, S> {
    pub fn new() -> Self {
        AtomBuffer {
            entries: Vec::new(),
            merge_at: FIRST_MERGE,
        }
    }

    /// Adds an entry; true if that triggered a merge (so `entries` is now sorted and unique).
    /// A value equal to one of the last few is added to it at once: a probloop's results often
    /// take a few values over a run of iterations (a controller's commands), and then the buffer
    /// stays short.
    pub fn push(&mut self, v: V, m: S) -> bool {
        match self.add_to_recent(v, m) {
            Ok(()) => false,
            Err(m) => self.push_new(v, m),
        }
    }

    /// [`AtomBuffer::push`] of a value that [`AtomBuffer::add_to_recent`] did not find.
    pub fn push_new(&mut self, v: V, m: S) -> bool {
        self.entries.push((v, m));
        if self.entries.len() < self.merge_at {
            return false;
        }
        self.entries = merge(std::mem::take(&mut self.entries));
        self.merge_at = FIRST_MERGE.max(2 * self.entries.len());
        true
    }

    /// Adds `m` to the entry of value `v` if it is one of the last few; otherwise gives `m`
    /// back.
    #[inline]
    pub fn add_to_recent(&mut self, v: V, m: S) -> Result<(), S> {
        let recent = self.entries.len().saturating_sub(RECENT);
        match self.entries[recent..].iter_mut().rfind(|(u, _)| *u == v) {
            Some((_, mass)) => {
                mass.accumulate(m);
                Ok(())
            }
            None => Err(m),
        }
    }

    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }

    /// The entries right after a merge (see [`AtomBuffer::push`]).
    pub fn merged(&self) -> &[(V, S)] {
        &self.entries
    }

    pub fn into_merged(self) -> Vec<(V, S)> {
        merge(self.entries)
    }
}
