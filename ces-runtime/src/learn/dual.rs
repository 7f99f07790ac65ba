//! Forward-mode dual numbers: a value with its derivatives with respect to the parameters of
//! every function approximator it depends on.

use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

use super::registry::FaId;
use crate::prob::Scalar;

/// A value and its gradient: per approximator it depends on, a dense vector over that
/// approximator's parameters. Gradients of distinct approximators are kept apart, so a value
/// depending on one small network carries only that network's derivatives. A constant has no
/// entries and owns no heap memory.
///
/// Comparisons in generated code use [`Dual::value`]: a comparison has no derivative.
#[derive(Debug, Default, PartialEq)]
pub struct Dual {
    value: f64,
    /// Sorted by `FaId`, at most one entry per approximator, every vector as long as that
    /// approximator's parameter list.
    grads: Vec<(FaId, Vec<f64>)>,
}

impl Clone for Dual {
    /// Inline for constants: a frozen program's distributions clone masses by the thousand a
    /// cycle, and the vector's own clone is an out-of-line call even when empty.
    #[inline]
    fn clone(&self) -> Self {
        if self.grads.is_empty() {
            Dual::constant(self.value)
        } else {
            Dual {
                value: self.value,
                grads: self.grads.clone(),
            }
        }
    }
}

impl Dual {
    /// A number that depends on no parameter.
    pub const fn constant(value: f64) -> Self {
        Dual {
            value,
            grads: Vec::new(),
        }
    }

    /// A number with the given derivatives with respect to `fa`'s parameters (`gradient` must
    /// have one entry per parameter; arithmetic with a differently sized gradient of the same
    /// approximator panics).
    pub fn with_gradient(value: f64, fa: FaId, gradient: Vec<f64>) -> Self {
        Dual {
            value,
            grads: vec![(fa, gradient)],
        }
    }

    pub fn value(&self) -> f64 {
        self.value
    }

    /// The derivatives with respect to `fa`'s parameters; `None` if this does not depend on it.
    pub fn gradient(&self, fa: FaId) -> Option<&[f64]> {
        self.position(fa).ok().map(|i| self.grads[i].1.as_slice())
    }

    /// The approximators this number depends on, in declaration order.
    pub fn depends_on(&self) -> impl Iterator<Item = FaId> + '_ {
        self.grads.iter().map(|(fa, _)| *fa)
    }

    /// Whether no parameter influences this number.
    pub fn is_constant(&self) -> bool {
        self.grads.is_empty()
    }

    pub(crate) fn partials(&self) -> &[(FaId, Vec<f64>)] {
        &self.grads
    }

    fn position(&self, fa: FaId) -> Result<usize, usize> {
        self.grads.binary_search_by_key(&fa, |(id, _)| *id)
    }

    /// Multiplies every derivative by `c`; a zero factor leaves a constant.
    fn scale(&mut self, c: f64) {
        if c == 0.0 {
            self.grads.clear();
        } else if c != 1.0 {
            for (_, d) in &mut self.grads {
                d.iter_mut().for_each(|x| *x *= c);
            }
        }
    }

    /// Adds `c` × `other`'s derivatives to this one's (the value is left alone).
    pub(crate) fn add_gradient(&mut self, c: f64, other: &Dual) {
        if c == 0.0 {
            return;
        }
        for (fa, d) in &other.grads {
            match self.position(*fa) {
                Ok(i) => axpy(&mut self.grads[i].1, c, d),
                Err(i) => self
                    .grads
                    .insert(i, (*fa, d.iter().map(|x| c * x).collect())),
            }
        }
    }

    /// As [`Dual::add_gradient`], moving `other`'s vectors where this has none of them.
    #[inline]
    fn add_gradient_owned(&mut self, c: f64, other: Dual) {
        // Constants (every mass of a program run frozen) take the first exit.
        if c == 0.0 || other.grads.is_empty() {
            return;
        }
        if self.grads.is_empty() {
            self.grads = other.grads;
            self.scale(c);
            return;
        }
        for (fa, mut d) in other.grads {
            match self.position(fa) {
                Ok(i) => axpy(&mut self.grads[i].1, c, &d),
                Err(i) => {
                    if c != 1.0 {
                        d.iter_mut().for_each(|x| *x *= c);
                    }
                    self.grads.insert(i, (fa, d));
                }
            }
        }
    }

    /// `self += a·b`, without the temporaries of `self + a * b`.
    pub(crate) fn add_product(&mut self, a: &Dual, b: &Dual) {
        self.value += a.value * b.value;
        self.add_gradient(b.value, a);
        self.add_gradient(a.value, b);
    }

    /// `self += c·a` for a constant `c`.
    pub(crate) fn add_scaled(&mut self, c: f64, a: &Dual) {
        self.value += c * a.value;
        self.add_gradient(c, a);
    }

    /// The result of a function with derivative `derivative` at `self`, which is `value`.
    #[inline]
    fn chain(mut self, value: f64, derivative: f64) -> Dual {
        self.value = value;
        if !self.grads.is_empty() {
            self.scale(derivative);
        }
        self
    }

    /// The result of a function of `(self, other)` with partial derivatives `da` and `db`.
    #[inline]
    fn chain2(self, other: Dual, value: f64, da: f64, db: f64) -> Dual {
        let mut out = self.chain(value, da);
        out.add_gradient_owned(db, other);
        out
    }

    pub fn sin(self) -> Dual {
        let x = self.value;
        self.chain(x.sin(), x.cos())
    }

    pub fn cos(self) -> Dual {
        let x = self.value;
        self.chain(x.cos(), -x.sin())
    }

    pub fn tan(self) -> Dual {
        let t = self.value.tan();
        self.chain(t, 1.0 + t * t)
    }

    pub fn asin(self) -> Dual {
        let x = self.value;
        self.chain(x.asin(), 1.0 / (1.0 - x * x).sqrt())
    }

    pub fn acos(self) -> Dual {
        let x = self.value;
        self.chain(x.acos(), -1.0 / (1.0 - x * x).sqrt())
    }

    pub fn atan(self) -> Dual {
        let x = self.value;
        self.chain(x.atan(), 1.0 / (1.0 + x * x))
    }

    /// C's `atan2(self, x)`: the angle of the point `(x, self)`.
    pub fn atan2(self, x: impl Into<Dual>) -> Dual {
        let x = x.into();
        let (a, b) = (self.value, x.value);
        let r = a * a + b * b;
        self.chain2(x, a.atan2(b), b / r, -a / r)
    }

    pub fn sinh(self) -> Dual {
        let x = self.value;
        self.chain(x.sinh(), x.cosh())
    }

    pub fn cosh(self) -> Dual {
        let x = self.value;
        self.chain(x.cosh(), x.sinh())
    }

    pub fn tanh(self) -> Dual {
        let t = self.value.tanh();
        self.chain(t, 1.0 - t * t)
    }

    pub fn exp(self) -> Dual {
        let e = self.value.exp();
        self.chain(e, e)
    }

    /// The natural logarithm, C's `log`.
    pub fn log(self) -> Dual {
        let x = self.value;
        self.chain(x.ln(), 1.0 / x)
    }

    pub fn log10(self) -> Dual {
        let x = self.value;
        self.chain(x.log10(), 1.0 / (x * core::f64::consts::LN_10))
    }

    pub fn sqrt(self) -> Dual {
        let s = self.value.sqrt();
        self.chain(s, 0.5 / s)
    }

    /// C's `pow(self, y)`. The derivative in `y` (`x^y·ln x`) is only formed when `y` carries
    /// a gradient, so a constant exponent of a negative base stays finite.
    pub fn pow(self, y: impl Into<Dual>) -> Dual {
        let y = y.into();
        let (a, b) = (self.value, y.value);
        let value = a.powf(b);
        let da = if self.is_constant() {
            0.0
        } else {
            b * a.powf(b - 1.0)
        };
        let db = if y.is_constant() { 0.0 } else { value * a.ln() };
        self.chain2(y, value, da, db)
    }

    /// `|x|`; the derivative at 0 is taken as 0 (the midpoint of the subgradients).
    pub fn fabs(self) -> Dual {
        let x = self.value;
        let sign = if x > 0.0 {
            1.0
        } else if x < 0.0 {
            -1.0
        } else {
            0.0
        };
        self.chain(x.abs(), sign)
    }

    /// Piecewise constant: derivative 0, so the result is a constant.
    pub fn floor(self) -> Dual {
        Dual::constant(self.value.floor())
    }

    /// Piecewise constant: derivative 0, so the result is a constant.
    pub fn ceil(self) -> Dual {
        Dual::constant(self.value.ceil())
    }

    /// C's `fmod(self, y)` = `self - trunc(self / y)·y`, differentiated with the quotient held
    /// fixed (it is piecewise constant).
    pub fn fmod(self, y: impl Into<Dual>) -> Dual {
        let y = y.into();
        let (a, b) = (self.value, y.value);
        self.chain2(y, a % b, 1.0, -(a / b).trunc())
    }
}

fn axpy(y: &mut [f64], c: f64, x: &[f64]) {
    assert_eq!(
        y.len(),
        x.len(),
        "gradients of one approximator differ in length"
    );
    if c == 1.0 {
        y.iter_mut().zip(x).for_each(|(y, x)| *y += x);
    } else {
        y.iter_mut().zip(x).for_each(|(y, x)| *y += c * x);
    }
}

impl From<f64> for Dual {
    fn from(value: f64) -> Self {
        Dual::constant(value)
    }
}

impl Add for Dual {
    type Output = Dual;
    #[inline]
    fn add(mut self, rhs: Dual) -> Dual {
        self.value += rhs.value;
        self.add_gradient_owned(1.0, rhs);
        self
    }
}

impl Sub for Dual {
    type Output = Dual;
    #[inline]
    fn sub(mut self, rhs: Dual) -> Dual {
        self.value -= rhs.value;
        self.add_gradient_owned(-1.0, rhs);
        self
    }
}

impl Mul for Dual {
    type Output = Dual;
    #[inline]
    fn mul(self, rhs: Dual) -> Dual {
        let (a, b) = (self.value, rhs.value);
        // Inline for constants: a frozen program multiplies masses by the thousand a cycle.
        if self.grads.is_empty() && rhs.grads.is_empty() {
            return Dual::constant(a * b);
        }
        self.chain2(rhs, a * b, b, a)
    }
}

impl Div for Dual {
    type Output = Dual;
    #[inline]
    fn div(self, rhs: Dual) -> Dual {
        let (a, b) = (self.value, rhs.value);
        let q = a / b;
        if self.grads.is_empty() && rhs.grads.is_empty() {
            return Dual::constant(q);
        }
        self.chain2(rhs, q, 1.0 / b, -q / b)
    }
}

impl Neg for Dual {
    type Output = Dual;
    fn neg(self) -> Dual {
        let v = -self.value;
        self.chain(v, -1.0)
    }
}

impl Add<f64> for Dual {
    type Output = Dual;
    fn add(mut self, rhs: f64) -> Dual {
        self.value += rhs;
        self
    }
}

impl Sub<f64> for Dual {
    type Output = Dual;
    fn sub(mut self, rhs: f64) -> Dual {
        self.value -= rhs;
        self
    }
}

impl Mul<f64> for Dual {
    type Output = Dual;
    fn mul(self, rhs: f64) -> Dual {
        let v = self.value * rhs;
        self.chain(v, rhs)
    }
}

impl Div<f64> for Dual {
    type Output = Dual;
    fn div(self, rhs: f64) -> Dual {
        let v = self.value / rhs;
        self.chain(v, 1.0 / rhs)
    }
}

impl Add<Dual> for f64 {
    type Output = Dual;
    fn add(self, rhs: Dual) -> Dual {
        rhs + self
    }
}

impl Sub<Dual> for f64 {
    type Output = Dual;
    fn sub(self, rhs: Dual) -> Dual {
        let v = self - rhs.value;
        rhs.chain(v, -1.0)
    }
}

impl Mul<Dual> for f64 {
    type Output = Dual;
    fn mul(self, rhs: Dual) -> Dual {
        rhs * self
    }
}

impl Div<Dual> for f64 {
    type Output = Dual;
    fn div(self, rhs: Dual) -> Dual {
        let q = self / rhs.value;
        let d = -q / rhs.value;
        rhs.chain(q, d)
    }
}

/// `&a op &b` and the mixed forms, for code that keeps its operands; they clone what they
/// borrow.
macro_rules! by_reference {
    ($($trait:ident $method:ident;)*) => {
        $(
            impl $trait<&Dual> for &Dual {
                type Output = Dual;
                fn $method(self, rhs: &Dual) -> Dual {
                    $trait::$method(self.clone(), rhs.clone())
                }
            }

            impl $trait<&Dual> for Dual {
                type Output = Dual;
                fn $method(self, rhs: &Dual) -> Dual {
                    $trait::$method(self, rhs.clone())
                }
            }

            impl $trait<Dual> for &Dual {
                type Output = Dual;
                fn $method(self, rhs: Dual) -> Dual {
                    $trait::$method(self.clone(), rhs)
                }
            }

            impl $trait<f64> for &Dual {
                type Output = Dual;
                fn $method(self, rhs: f64) -> Dual {
                    $trait::$method(self.clone(), rhs)
                }
            }

            impl $trait<&Dual> for f64 {
                type Output = Dual;
                fn $method(self, rhs: &Dual) -> Dual {
                    $trait::$method(self, rhs.clone())
                }
            }
        )*
    };
}

by_reference! {
    Add add;
    Sub sub;
    Mul mul;
    Div div;
}

impl Neg for &Dual {
    type Output = Dual;
    fn neg(self) -> Dual {
        -self.clone()
    }
}

/// `x op= y` for `Dual` and `f64` right-hand sides, as C's compound assignments.
macro_rules! assign {
    ($($trait:ident $method:ident $op:ident;)*) => {
        $(
            impl $trait<Dual> for Dual {
                fn $method(&mut self, rhs: Dual) {
                    *self = core::mem::take(self).$op(rhs);
                }
            }

            impl $trait<&Dual> for Dual {
                fn $method(&mut self, rhs: &Dual) {
                    *self = core::mem::take(self).$op(rhs.clone());
                }
            }

            impl $trait<f64> for Dual {
                fn $method(&mut self, rhs: f64) {
                    *self = core::mem::take(self).$op(rhs);
                }
            }
        )*
    };
}

assign! {
    AddAssign add_assign add;
    SubAssign sub_assign sub;
    MulAssign mul_assign mul;
    DivAssign div_assign div;
}

impl Scalar for Dual {
    fn from_f64(x: f64) -> Self {
        Dual::constant(x)
    }

    fn value(&self) -> f64 {
        self.value
    }

    fn is_finite(&self) -> bool {
        self.value.is_finite()
            && self
                .grads
                .iter()
                .all(|(_, d)| d.iter().all(|x| x.is_finite()))
    }

    /// Values through `f64`'s convolution (FFT for long inputs); each approximator's
    /// derivatives accumulated in one dense buffer, so the O(n·m) pairs cost no allocation.
    fn convolve(a: &[Dual], b: &[Dual]) -> Vec<Dual> {
        if a.is_empty() || b.is_empty() {
            return Vec::new();
        }
        let av: Vec<f64> = a.iter().map(|x| x.value).collect();
        let bv: Vec<f64> = b.iter().map(|x| x.value).collect();
        let mut out: Vec<Dual> = f64::convolve(&av, &bv)
            .into_iter()
            .map(Dual::constant)
            .collect();
        let mut fas: Vec<(FaId, usize)> = a
            .iter()
            .chain(b)
            .flat_map(|x| x.grads.iter().map(|(fa, d)| (*fa, d.len())))
            .collect();
        fas.sort_unstable();
        fas.dedup();
        let n = out.len();
        for (fa, len) in fas {
            let mut buffer = vec![0.0; n * len];
            let mut touched = vec![false; n];
            let mut spread = |own: &[Dual], other: &[f64]| {
                for (i, x) in own.iter().enumerate() {
                    let Some(d) = x.gradient(fa) else { continue };
                    for (j, w) in other.iter().enumerate() {
                        if *w != 0.0 {
                            touched[i + j] = true;
                            axpy(&mut buffer[(i + j) * len..(i + j + 1) * len], *w, d);
                        }
                    }
                }
            };
            spread(a, &bv);
            spread(b, &av);
            for (k, slot) in out.iter_mut().enumerate() {
                if touched[k] {
                    slot.grads
                        .push((fa, buffer[k * len..(k + 1) * len].to_vec()));
                }
            }
        }
        out
    }
}
