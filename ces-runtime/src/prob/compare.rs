//! C's comparison operators between distributions: each gives a `probbool`, the distribution of
//! the comparison's 0/1 outcome under independence.

use super::discrete::ProbInt;
use super::scalar::Scalar;

/// A C relational or equality operator.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Cmp {
    Lt,
    Le,
    Gt,
    Ge,
    Eq,
    Ne,
}

/// The `probbool` of `x cmp y` from `P(x < y)`, `P(y < x)` and `P(x = y)`.
pub(crate) fn outcome<S: Scalar>(cmp: Cmp, less: S, greater: S, equal: S) -> ProbInt<S> {
    let (yes, no) = match cmp {
        Cmp::Lt => (less, greater + equal),
        Cmp::Le => (less + equal, greater),
        Cmp::Gt => (greater, less + equal),
        Cmp::Ge => (greater + equal, less),
        Cmp::Eq => (equal, less + greater),
        Cmp::Ne => (less + greater, equal),
    };
    ProbInt::from_weights(vec![(0, no), (1, yes)])
        .expect("the outcomes of a comparison carry all the mass of both operands")
}

/// `P(X < Y)` for independent `X` uniform on `[x, x + wx]` and `Y` uniform on `[y, y + wy]`
/// (a width of 0 is a point): exact, so comparisons of piecewise-constant densities are exact.
pub(crate) fn less_of_cells(x: f64, wx: f64, y: f64, wy: f64) -> f64 {
    if wx == 0.0 && wy == 0.0 {
        return f64::from(x < y);
    }
    // Disjoint cells are decided by their offset alone (±∞ for far-apart huge values), so that
    // huge coordinates never cancel; overlapping ones involve only quantities of the widths' size.
    let d = y - x;
    if d >= wx {
        return 1.0;
    }
    if d + wy <= 0.0 {
        return 0.0;
    }
    if wy == 0.0 {
        return (d / wx).clamp(0.0, 1.0);
    }
    // In units of the larger width every quantity below is at most 2: squares and sums of
    // widths near the largest double do not overflow.
    let unit = wx.max(wy);
    let (d, wx, wy) = (d / unit, wx / unit, wy / unit);
    // G(s) = ∫_{-∞}^{s} P(X - x < t) dt, so P(X < Y) = (G(d + wy) - G(d)) / wy.
    let g = |s: f64| {
        if s <= 0.0 {
            0.0
        } else if s < wx {
            s * s / (2.0 * wx)
        } else {
            wx / 2.0 + (s - wx)
        }
    };
    ((g(d + wy) - g(d)) / wy).clamp(0.0, 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cell_comparison_closed_forms() {
        // Two independent U(0,1): P(X < Y) = 1/2.
        assert!((less_of_cells(0.0, 1.0, 0.0, 1.0) - 0.5).abs() < 1e-15);
        // U(0,1) against the point 0.3.
        assert!((less_of_cells(0.0, 1.0, 0.3, 0.0) - 0.3).abs() < 1e-15);
        // The point 0.3 against U(0,1): P(0.3 < Y) = 0.7.
        assert!((less_of_cells(0.3, 0.0, 0.0, 1.0) - 0.7).abs() < 1e-15);
        // Disjoint cells.
        assert_eq!(less_of_cells(0.0, 1.0, 2.0, 1.0), 1.0);
        assert_eq!(less_of_cells(2.0, 1.0, 0.0, 1.0), 0.0);
        // Huge coordinates far apart do not cancel.
        assert_eq!(less_of_cells(0.0, 0.0, f64::MAX, 33.0), 1.0);
        assert_eq!(less_of_cells(f64::MAX, 33.0, 0.0, 0.0), 0.0);
        assert_eq!(less_of_cells(-f64::MAX, 1.0, f64::MAX, 1.0), 1.0);
    }
}
