//! Regular grids of equal cells: the geometry shared by densities, compounds and accumulators.

/// Positions within this many cell widths of a cell edge or centre count as on it, so that
/// round-off in grid arithmetic does not leak mass into neighbouring cells.
const SNAP: f64 = 1e-9;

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
        ((c - self.origin) / self.width).round() as i64
    }

    /// Position in cell units, so that cell `k` covers `[k, k + 1)`.
    fn units(&self, x: f64) -> f64 {
        snap((x - self.origin) / self.width + 0.5)
    }

    /// The cells of this grid overlapped by a source cell of centre `c` and width `w`, each with
    /// the fraction of the source's (uniform) mass it receives: exact rebinning. An atom (`w` 0)
    /// lands in the cell containing it, or half in each neighbour when it lies on an edge.
    pub fn spread(&self, c: f64, w: f64, out: &mut Vec<(i64, f64)>) {
        out.clear();
        let a = self.units(c - w / 2.0);
        if w == 0.0 {
            let k = a.floor() as i64;
            if a == a.floor() {
                out.extend([(k - 1, 0.5), (k, 0.5)]);
            } else {
                out.push((k, 1.0));
            }
            return;
        }
        let b = self.units(c + w / 2.0);
        for k in a.floor() as i64..b.ceil() as i64 {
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
        let k = t.floor();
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

fn snap(t: f64) -> f64 {
    let r = t.round();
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
    fn spread_splits_by_overlap_and_snaps_aligned_edges() {
        let fine = Grid { origin: 0.05, width: 0.1 };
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
