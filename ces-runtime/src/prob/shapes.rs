//! Cell masses of the predefined distributions, from closed-form CDFs.

use core::f64::consts::FRAC_1_SQRT_2;

/// `NORMAL1D` keeps the mass within this many standard deviations (all but 2·10⁻⁹) and
/// renormalises.
pub(crate) const NORMAL_CUTOFF: f64 = 6.0;

/// `P(a ≤ Z < b)` for a standard normal `Z`, computed on the tail side so that cells far from
/// the mean keep their relative precision.
pub(crate) fn normal_mass(a: f64, b: f64) -> f64 {
    let upper_tail = |z: f64| 0.5 * libm::erfc(z * FRAC_1_SQRT_2);
    if a >= 0.0 {
        upper_tail(a) - upper_tail(b)
    } else if b <= 0.0 {
        upper_tail(-b) - upper_tail(-a)
    } else {
        1.0 - upper_tail(b) - upper_tail(-a)
    }
}

/// Checks `NORMAL1D`'s arguments; `Ok(None)` is variance 0 (a Dirac), else the deviation.
pub(crate) fn normal_deviation(mean: f64, variance: f64) -> Result<Option<f64>, super::Fault> {
    use super::Fault;
    if !mean.is_finite() || !variance.is_finite() {
        return Err(Fault::NotFinite);
    }
    if variance < 0.0 {
        return Err(Fault::NegativeVariance);
    }
    Ok((variance > 0.0).then(|| variance.sqrt()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normal_masses_are_accurate_in_both_tails() {
        assert!((normal_mass(-1.0, 1.0) - 0.682_689_492_137_085_9).abs() < 1e-15);
        let tail = normal_mass(5.0, 6.0);
        assert!((tail / 2.856_649_842_341_569e-7 - 1.0).abs() < 1e-9);
        assert_eq!(normal_mass(-6.0, -5.0), tail);
    }
}
