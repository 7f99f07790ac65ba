//! CES's system variable `prob_dist_resolution` and the size limits derived from it.

use std::cell::Cell;

use super::fault::Fault;

pub const DEFAULT_RESOLUTION: usize = 10;

/// Larger resolutions are rejected: a density that fine is a mistake, not a wish.
pub const MAX_RESOLUTION: i64 = 1 << 20;

/// Cells a compound may hold before its continuous dimensions are coarsened (about 16 MiB of
/// 2-D cells).
pub const COMPOUND_BUDGET: usize = 1 << 20;

thread_local! {
    static RESOLUTION: Cell<usize> = const { Cell::new(DEFAULT_RESOLUTION) };
}

/// Cells of a freshly built density (`UNIFORM1D`, `NORMAL1D`, probloop results).
pub fn resolution() -> usize {
    RESOLUTION.with(Cell::get)
}

/// Assigns `prob_dist_resolution` for this thread.
pub fn set_resolution(n: i64) -> Result<(), Fault> {
    if !(1..=MAX_RESOLUTION).contains(&n) {
        return Err(Fault::Resolution(n));
    }
    RESOLUTION.with(|r| r.set(n as usize));
    Ok(())
}

/// Exact atoms a `probfloat` keeps before it becomes a density.
pub fn atom_limit() -> usize {
    resolution().max(64)
}

/// Cells a computed density may keep (a sum of two fresh densities has twice the resolution);
/// beyond it adjacent cells are merged.
pub fn cell_limit() -> usize {
    2 * resolution()
}
