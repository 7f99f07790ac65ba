//! The number type of probability masses: `f64` today, a forward-mode dual number carrying
//! gradients once learning lands. Every mass computation is written against [`Scalar`].

use core::fmt::Debug;
use core::ops::{Add, Div, Mul, Sub};

/// A probability mass. Operations must only use the arithmetic below; [`Scalar::value`] is for
/// decisions (comparisons with zero, thresholds, sorting), never to compute a mass.
pub trait Scalar:
    Clone
    + Debug
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + 'static
{
    fn from_f64(x: f64) -> Self;

    /// The plain number, without derivatives.
    fn value(&self) -> f64;

    fn zero() -> Self {
        Self::from_f64(0.0)
    }

    fn one() -> Self {
        Self::from_f64(1.0)
    }

    /// `*self = *self + m`, taking the old value rather than cloning it: a dual mass's
    /// gradient is a long vector.
    fn accumulate(&mut self, m: Self) {
        *self = core::mem::replace(self, Self::zero()) + m;
    }

    /// Whether the value (and, for a dual, every derivative) is finite.
    fn is_finite(&self) -> bool {
        self.value().is_finite()
    }

    /// Full discrete convolution, `out[k] = Σ a[i]·b[k-i]`, of length `a.len() + b.len() - 1`
    /// (empty if either is). A dual type can override it with component-wise FFTs.
    fn convolve(a: &[Self], b: &[Self]) -> Vec<Self> {
        direct_convolve(a, b)
    }
}

impl Scalar for f64 {
    fn from_f64(x: f64) -> Self {
        x
    }

    fn value(&self) -> f64 {
        *self
    }

    fn convolve(a: &[f64], b: &[f64]) -> Vec<f64> {
        super::convolve::convolve_f64(a, b)
    }
}

/// The O(n·m) convolution: exact up to rounding, fastest for short inputs.
pub fn direct_convolve<S: Scalar>(a: &[S], b: &[S]) -> Vec<S> {
    if a.is_empty() || b.is_empty() {
        return Vec::new();
    }
    let mut out = vec![S::zero(); a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            out[i + j].accumulate(x.clone() * y.clone());
        }
    }
    out
}

/// Sum of masses (`S` has no `Sum` impl so that a dual type needs nothing beyond the trait).
pub(crate) fn sum<'a, S: Scalar>(masses: impl IntoIterator<Item = &'a S>) -> S {
    masses.into_iter().fold(S::zero(), |acc, m| acc + m.clone())
}

/// Round-off can push a mass computed as a difference slightly below zero.
pub(crate) fn clamp_nonneg<S: Scalar>(m: S) -> S {
    if m.value() < 0.0 {
        S::zero()
    } else {
        m
    }
}
