//! Arithmetic on `probfloat` under CES's independence assumption, choosing for each operation
//! the most exact rule the representation allows.

use super::accum::FloatAccum;
use super::continuous::{Dense, ProbFloat};
use super::fault::Fault;
use super::grid::Grid;
use super::mixture::mix_floats;
use super::scalar::Scalar;

#[derive(Clone, Copy, PartialEq)]
enum Op {
    Add,
    Sub,
    Mul,
    Div,
}

impl Op {
    fn apply(self, a: f64, b: f64) -> Option<f64> {
        match self {
            Op::Add => Some(a + b),
            Op::Sub => Some(a - b),
            Op::Mul => Some(a * b),
            Op::Div => (b != 0.0).then(|| a / b),
        }
    }
}

impl<S: Scalar> ProbFloat<S> {
    /// `x + y`. Exact for atoms and for a Dirac operand; two densities use the exact rule for
    /// sums of piecewise-uniform densities; atoms plus a density is a shifted mixture.
    pub fn add(&self, other: &Self) -> Result<Self, Fault> {
        binary(self, other, Op::Add)
    }

    /// `x - y`, as `x + (-y)`.
    pub fn sub(&self, other: &Self) -> Result<Self, Fault> {
        binary(self, other, Op::Sub)
    }

    /// `x * y`. Exact for atoms and for a Dirac operand (the grid is scaled); otherwise the
    /// product of cell centres is deposited onto a result grid.
    pub fn mul(&self, other: &Self) -> Result<Self, Fault> {
        binary(self, other, Op::Mul)
    }

    /// `x / y`; [`Fault::DivisionByZero`] if `y` has mass at 0 (an atom, or a cell centred there).
    pub fn div(&self, other: &Self) -> Result<Self, Fault> {
        binary(self, other, Op::Div)
    }

    /// `-x`, exact.
    pub fn neg(&self) -> Self {
        self.affine(|v| -v, -1.0)
            .expect("negation keeps every value finite")
    }

    /// The distribution of `f(x)`: exact for atoms; a density's cell centres are mapped and
    /// deposited onto a result grid of about `resolution()` cells.
    pub fn map(&self, f: impl Fn(f64) -> f64) -> Result<Self, Fault> {
        let mut acc = FloatAccum::new();
        for (v, m) in self.support() {
            acc.add(f(*v), m.clone());
        }
        acc.finish(self.is_continuous())
    }

    /// The distribution of `f(x, y)` for independent `x` and `y`, by the rule of [`Self::map`].
    pub fn map2(&self, other: &Self, f: impl Fn(f64, f64) -> f64) -> Result<Self, Fault> {
        sample(self, other, |a, b| Some(f(a, b)))
    }

    /// `f` applied to every atom or cell centre, cell widths scaled by `|scale|`: exact for
    /// `f(v) = scale·v + c`.
    fn affine(&self, f: impl Fn(f64) -> f64, scale: f64) -> Result<Self, Fault> {
        let mut cells: Vec<(f64, S)> = self
            .support()
            .iter()
            .map(|(v, m)| (f(*v) + 0.0, m.clone()))
            .collect();
        if scale < 0.0 {
            cells.reverse();
        }
        // Atoms keep width 0 even where `scale` overflows (division by a subnormal).
        let width = if self.is_continuous() {
            self.cell_width() * scale.abs()
        } else {
            0.0
        };
        if cells.iter().any(|(v, _)| !v.is_finite()) || !width.is_finite() {
            return Err(Fault::NotFinite);
        }
        if width == 0.0 {
            // Atoms stay atoms; a density scaled below the smallest double becomes atoms.
            return Self::from_atoms(cells);
        }
        let grid = Grid {
            origin: cells[0].0,
            width,
        };
        let last = grid.index(cells[cells.len() - 1].0);
        let mut dense = Dense::zeros(grid, 0, last);
        for (v, m) in cells {
            dense.add(grid.index(v), m);
        }
        Self::from_dense(dense)
    }
}

fn binary<S: Scalar>(x: &ProbFloat<S>, y: &ProbFloat<S>, op: Op) -> Result<ProbFloat<S>, Fault> {
    if let Some(c) = y.as_dirac() {
        return match op {
            Op::Add => x.affine(|v| v + c, 1.0),
            Op::Sub => x.affine(|v| v - c, 1.0),
            Op::Mul if c == 0.0 => Ok(ProbFloat::dirac(0.0)),
            Op::Mul => x.affine(|v| v * c, c),
            Op::Div if c == 0.0 => Err(Fault::DivisionByZero),
            Op::Div => x.affine(|v| v / c, 1.0 / c),
        };
    }
    if let Some(c) = x.as_dirac() {
        match op {
            Op::Add => return y.affine(|v| c + v, 1.0),
            Op::Sub => return y.affine(|v| c - v, -1.0),
            Op::Mul if c == 0.0 => return Ok(ProbFloat::dirac(0.0)),
            Op::Mul => return y.affine(|v| c * v, c),
            // c / y is not affine in y.
            Op::Div => {}
        }
    }
    match (op, x.is_continuous(), y.is_continuous()) {
        (Op::Sub, true, _) | (Op::Sub, _, true) => binary(x, &y.neg(), Op::Add),
        (Op::Add, true, true) => sum_of_densities(x, y),
        (Op::Add, false, true) => shifted_mixture(x, y),
        (Op::Add, true, false) => shifted_mixture(y, x),
        _ => sample(x, y, |a, b| op.apply(a, b)),
    }
}

/// Every pair of atoms or cell centres, combined by `f` and accumulated as a probloop would;
/// `None` from `f` is a division by zero.
fn sample<S: Scalar>(
    x: &ProbFloat<S>,
    y: &ProbFloat<S>,
    f: impl Fn(f64, f64) -> Option<f64>,
) -> Result<ProbFloat<S>, Fault> {
    let mut acc = FloatAccum::new();
    for (a, ma) in x.support() {
        for (b, mb) in y.support() {
            acc.add(
                f(*a, *b).ok_or(Fault::DivisionByZero)?,
                ma.clone() * mb.clone(),
            );
        }
    }
    acc.finish(x.is_continuous() || y.is_continuous())
}

/// Σ P(x = a)·(y + a): the sum of atoms `x` and a density `y`, on one grid.
fn shifted_mixture<S: Scalar>(x: &ProbFloat<S>, y: &ProbFloat<S>) -> Result<ProbFloat<S>, Fault> {
    let shifted = x
        .support()
        .iter()
        .map(|(a, m)| Ok((m.clone(), y.affine(|v| v + a, 1.0)?)))
        .collect::<Result<Vec<_>, Fault>>()?;
    let weighted: Vec<(S, &ProbFloat<S>)> = shifted.iter().map(|(m, d)| (m.clone(), d)).collect();
    mix_floats(&weighted)
}

/// The sum of two piecewise-uniform densities: both on cells of the coarser width `w` (the
/// finer one rebinned, its mean kept), the masses convolved, and the result kept to the sum's
/// exact mean and variance.
///
/// Convolving the masses puts each pair's mass at the sum of the two cell centres; the exact
/// sum of two cells is a triangle around that point, of variance `w²/6`. Binning each triangle
/// onto the two cells it straddles (the mass of each cell exactly) adds `w²/6` of spread every
/// time: a filter adding its motion to its belief every step diffuses by that much per step
/// (at 10 cells a belief spread over the whole range within a few dozen steps). Instead each
/// convolved mass stays on its cell, giving `ε` of itself to either neighbour, `ε` chosen so
/// that the variance is `var x + var y` (`1/24` when neither was rebinned).
///
/// A summand whose whole range is narrower than the other's cells is not binned: binned, it
/// would fill a whole cell. The other is shifted by its mean instead and the summand's
/// variance added by the same three-point kernel.
fn sum_of_densities<S: Scalar>(x: &ProbFloat<S>, y: &ProbFloat<S>) -> Result<ProbFloat<S>, Fault> {
    let span = |d: &ProbFloat<S>| {
        let (lo, hi) = d.range();
        hi - lo
    };
    if span(y) <= x.cell_width() {
        return shifted_and_spread(x, y);
    }
    if span(x) <= y.cell_width() {
        return shifted_and_spread(y, x);
    }
    let width = x.cell_width().max(y.cell_width());
    let a = x.rebinned(width)?;
    let b = y.rebinned(width)?;
    // No cells are added for the kernel to spread into: a sum of two fresh densities then
    // keeps within `cell_limit()`, where one more cell would merge them all in pairs.
    let c = S::convolve(&a.masses, &b.masses);
    let mut dense = Dense {
        grid: Grid {
            origin: a.grid.centre(a.first) + b.grid.centre(b.first),
            width,
        },
        first: 0,
        masses: c,
    };
    let wanted = x.value_moments().1 + y.value_moments().1;
    let centres = dense.centre_moments().map_or(0.0, |(_, variance)| variance);
    let epsilon =
        ((wanted - centres - width * width / 12.0) / (2.0 * width * width)).clamp(0.0, 0.25);
    spread(&mut dense, epsilon);
    ProbFloat::from_dense(dense)
}

/// Each cell gives `epsilon` of its mass to either neighbour (a kernel of variance `2εw²`);
/// mass that would leave an end cell stays in it.
fn spread<S: Scalar>(dense: &mut Dense<S>, epsilon: f64) {
    if epsilon == 0.0 {
        return;
    }
    let epsilon = S::from_f64(epsilon);
    let old = dense.masses.clone();
    for (k, m) in dense.masses.iter_mut().enumerate() {
        let mut moved = S::zero();
        for j in [k.wrapping_sub(1), k + 1] {
            if let Some(beside) = old.get(j) {
                moved = moved + epsilon.clone() * (beside.clone() - old[k].clone());
            }
        }
        *m = old[k].clone() + moved;
    }
}

/// `wide + narrow` for a `narrow` density within one of `wide`'s cells: `wide` shifted by the
/// mean of `narrow`, then spread by a kernel of `narrow`'s variance. The support is not
/// widened, so that small steps do not add cells.
fn shifted_and_spread<S: Scalar>(
    wide: &ProbFloat<S>,
    narrow: &ProbFloat<S>,
) -> Result<ProbFloat<S>, Fault> {
    let (shift, variance) = narrow.value_moments();
    let mut dense = wide.affine(|v| v + shift, 1.0)?.to_dense();
    let w = dense.grid.width;
    spread(&mut dense, variance / (2.0 * w * w));
    ProbFloat::from_dense(dense)
}
