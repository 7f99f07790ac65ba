//! Regular grids of equal cells: the geometry shared by densities, compounds and accumulators.

use core::ops::Range;

/// Positions within this many cell widths of a cell edge or centre count as on it, so that
/// round-off in grid arithmetic does not leak mass into neighbouring cells.
pub(crate) const SNAP: f64 = 1e-9;

/// Cell `k` has centre `origin + k·width` and covers `[centre - width/2, centre + width/2)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Grid {
    pub origin: f64,
    pub width: f64,
}

impl Grid {
    pub fn centre(&self, k: i64) -> f64 {
        self.origin + k as f64 * self.width
    }

    /// The index of the cell centred at `c` (a centre of this grid up to round-off).
    pub fn index(&self, c: f64) -> i64 {
        round((c - self.origin) / self.width) as i64
    }

    /// Position in cell units, so that cell `k` covers `[k, k + 1)`.
    fn units(&self, x: f64) -> f64 {
        snap((x - self.origin) / self.width + 0.5)
    }

    /// The cells of this grid overlapped by a source cell of centre `c` and width `w`, each with
    /// the fraction of the source's (uniform) mass it receives: exact rebinning. An atom (`w` 0)
    /// lands in the cell containing it, or half in each neighbour when it lies on an edge.
    pub fn spread(&self, c: f64, w: f64, out: &mut Vec<(i64, f64)>) {
        self.spread_within(c, w, i64::MIN..i64::MAX, out);
    }

    /// [`Grid::spread`] restricted to the cells `within` (the others are not listed), so a
    /// source cell far wider than this grid's costs only the cells asked for. Indices beyond
    /// the `i64` range saturate.
    pub fn spread_within(&self, c: f64, w: f64, within: Range<i64>, out: &mut Vec<(i64, f64)>) {
        out.clear();
        let a = self.units(c - w / 2.0);
        if w == 0.0 {
            let k = floor(a);
            if a == k {
                out.extend([((k - 1.0) as i64, 0.5), (k as i64, 0.5)]);
            } else {
                out.push((k as i64, 1.0));
            }
            return;
        }
        let b = self.units(c + w / 2.0);
        let first = floor(a).max(within.start as f64) as i64;
        let end = ceil(b).min(within.end as f64) as i64;
        for k in first..end {
            let overlap = b.min((k + 1) as f64) - a.max(k as f64);
            if overlap > 0.0 {
                out.push((k, overlap / (b - a)));
            }
        }
    }

    /// Linear (cloud-in-cell) weights of a point on the two nearest centres: the deposit keeps
    /// the mean exact, and a point on a centre goes to that cell alone (second weight 0).
    pub fn deposit(&self, x: f64) -> [(i64, f64); 2] {
        let t = snap((x - self.origin) / self.width);
        let k = floor(t);
        let f = t - k;
        [(k as i64, 1.0 - f), (k as i64 + 1, f)]
    }

    /// The grid whose cell `j` is the union of this grid's cells `j·factor .. (j+1)·factor`.
    pub fn coarsen(&self, factor: i64) -> Grid {
        Grid {
            origin: self.origin + (factor - 1) as f64 / 2.0 * self.width,
            width: self.width * factor as f64,
        }
    }
}

/// Doubles of at least this magnitude are integers.
const INTEGRAL: f64 = 4_503_599_627_370_496.0; // 2^52

// `f64::round`, `floor` and `ceil` compile to calls into libm on x86-64 without SSE4.1; grid
// arithmetic runs them once or twice per cell or per probloop iteration. These give the same
// values (up to the sign of a zero) through the truncating conversion, an instruction.

/// `x.round()`: halves away from zero.
#[inline]
pub(crate) fn round(x: f64) -> f64 {
    if x.abs() >= INTEGRAL || x.is_nan() {
        return x;
    }
    let t = x as i64 as f64;
    // Exact: the fraction of a double below 2^52.
    let fraction = x - t;
    if fraction >= 0.5 {
        t + 1.0
    } else if fraction <= -0.5 {
        t - 1.0
    } else {
        t
    }
}

/// `x.floor()`.
#[inline]
pub(crate) fn floor(x: f64) -> f64 {
    if x.abs() >= INTEGRAL || x.is_nan() {
        return x;
    }
    let t = x as i64 as f64;
    if t > x {
        t - 1.0
    } else {
        t
    }
}

/// `x.ceil()`.
#[inline]
pub(crate) fn ceil(x: f64) -> f64 {
    if x.abs() >= INTEGRAL || x.is_nan() {
        return x;
    }
    let t = x as i64 as f64;
    if t < x {
        t + 1.0
    } else {
        t
    }
}

fn snap(t: f64) -> f64 {
    let r = round(t);
    if (t - r).abs() <= SNAP {
        r
    } else {
        t
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fast_rounding_matches_std() {
        let specials = [
            0.0,
            -0.0,
            0.5,
            -0.5,
            1.5,
            -1.5,
            2.5,
            -2.5,
            0.49999999999999994,
            -0.49999999999999994,
            1e-300,
            -1e-300,
            4503599627370495.5,
            -4503599627370495.5,
            4503599627370497.0,
            1e300,
            f64::MAX,
            f64::MIN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            9.2e18,
            -9.3e18,
        ];
        let mut x = 0.123_f64;
        let values = specials.into_iter().chain((0..2000).map(|i| {
            x = (x * 7919.0 + 0.271).fract();
            (x - 0.5) * 10f64.powi(i % 20 - 4)
        }));
        for v in values {
            assert_eq!(round(v), v.round(), "round({v})");
            assert_eq!(floor(v), v.floor(), "floor({v})");
            assert_eq!(ceil(v), v.ceil(), "ceil({v})");
        }
        assert!(round(f64::NAN).is_nan() && floor(f64::NAN).is_nan() && ceil(f64::NAN).is_nan());
    }

    #[test]
    fn spread_splits_by_overlap_and_snaps_aligned_edges() {
        let fine = Grid {
            origin: 0.05,
            width: 0.1,
        };
        let coarse = fine.coarsen(2);
        let mut out = Vec::new();
        coarse.spread(fine.centre(3), 0.1, &mut out);
        assert_eq!(out, vec![(1, 1.0)]);
        fine.spread(0.25, 0.2, &mut out);
        let expected = [(1, 0.25), (2, 0.5), (3, 0.25)];
        assert_eq!(out.len(), 3);
        for ((k, f), (ek, ef)) in out.iter().zip(expected) {
            assert_eq!(*k, ek);
            assert!((f - ef).abs() < 1e-12);
        }
        fine.spread(0.2, 0.0, &mut out);
        assert_eq!(out, vec![(1, 0.5), (2, 0.5)]);
        let [(k, a), (_, b)] = fine.deposit(0.08);
        assert_eq!(k, 0);
        assert!((a - 0.7).abs() < 1e-12 && (b - 0.3).abs() < 1e-12);
    }
}
