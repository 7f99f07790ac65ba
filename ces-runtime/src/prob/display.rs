//! Distributions printed as CES list constants: `{{1, 0.5}, {2, 0.3}, {10, 0.2}}`.

use core::fmt::{self, Display, Formatter};

use super::compound::Compound;
use super::continuous::ProbFloat;
use super::discrete::ProbInt;
use super::scalar::Scalar;
use crate::libc::{format, Arg};

/// `%g`: six significant digits, trailing zeros trimmed, as C's printf would show them.
fn g(x: f64) -> String {
    String::from_utf8(format(b"%g", &[Arg::Double(x)])).expect("printf output is ASCII")
}

fn list<T>(
    f: &mut Formatter<'_>,
    entries: impl Iterator<Item = T>,
    mut entry: impl FnMut(&mut Formatter<'_>, T) -> fmt::Result,
) -> fmt::Result {
    f.write_str("{")?;
    for (i, e) in entries.enumerate() {
        if i > 0 {
            f.write_str(", ")?;
        }
        entry(f, e)?;
    }
    f.write_str("}")
}

impl<S: Scalar> Display for ProbInt<S> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        list(f, self.support().iter(), |f, (v, m)| {
            write!(f, "{{{v}, {}}}", g(m.value()))
        })
    }
}

/// A density prints its cell centres with their masses.
impl<S: Scalar> Display for ProbFloat<S> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        list(f, self.support().iter(), |f, (v, m)| {
            write!(f, "{{{}, {}}}", g(*v), g(m.value()))
        })
    }
}

impl<S: Scalar> Display for Compound<S> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        list(f, self.iter(), |f, (point, m)| {
            f.write_str("{")?;
            list(f, point.iter(), |f, x| f.write_str(&g(*x)))?;
            write!(f, ", {}}}", g(m.value()))
        })
    }
}
