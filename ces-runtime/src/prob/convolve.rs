//! Convolution of `f64` mass vectors: direct for short inputs, FFT (O(n log n)) for long ones.

use std::cell::RefCell;

use rustfft::num_complex::Complex;
use rustfft::FftPlanner;

use super::scalar::direct_convolve;

/// Below this length of the shorter input the direct sum beats three FFTs.
const DIRECT_LIMIT: usize = 48;

thread_local! {
    // The planner caches twiddle tables, so repeated sums at one resolution plan once.
    static PLANNER: RefCell<FftPlanner<f64>> = RefCell::new(FftPlanner::new());
}

pub(crate) fn convolve_f64(a: &[f64], b: &[f64]) -> Vec<f64> {
    if a.len().min(b.len()) <= DIRECT_LIMIT {
        return direct_convolve(a, b);
    }
    let n = a.len() + b.len() - 1;
    let size = n.next_power_of_two();
    let (forward, inverse) = PLANNER.with(|p| {
        let mut p = p.borrow_mut();
        (p.plan_fft_forward(size), p.plan_fft_inverse(size))
    });
    // One complex transform of a + i·b carries both real spectra.
    let mut z: Vec<Complex<f64>> = (0..size)
        .map(|k| {
            Complex::new(
                a.get(k).copied().unwrap_or(0.0),
                b.get(k).copied().unwrap_or(0.0),
            )
        })
        .collect();
    forward.process(&mut z);
    let mut product = vec![Complex::new(0.0, 0.0); size];
    for k in 0..size {
        let zk = z[k];
        let zc = z[(size - k) % size].conj();
        let fa = (zk + zc) * 0.5;
        let fb = (zk - zc) * Complex::new(0.0, -0.5);
        product[k] = fa * fb;
    }
    inverse.process(&mut product);
    // Values within the FFT's round-off bound of zero are noise, not mass; this also clamps the
    // small negatives round-off produces.
    let noise = 8.0 * f64::EPSILON * (size as f64).log2() * norm(a) * norm(b);
    let scale = 1.0 / size as f64;
    product[..n]
        .iter()
        .map(|c| {
            let x = c.re * scale;
            if x <= noise {
                0.0
            } else {
                x
            }
        })
        .collect()
}

fn norm(x: &[f64]) -> f64 {
    x.iter().map(|v| v * v).sum::<f64>().sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fft_matches_direct_and_has_no_negatives() {
        let a: Vec<f64> = (0..300)
            .map(|i| ((i * 7919) % 101) as f64 / 101.0)
            .collect();
        let b: Vec<f64> = (0..200)
            .map(|i| (-((i as f64 - 100.0) / 20.0).powi(2)).exp())
            .collect();
        let fast = convolve_f64(&a, &b);
        let slow = direct_convolve(&a, &b);
        assert_eq!(fast.len(), slow.len());
        for (x, y) in fast.iter().zip(&slow) {
            assert!(*x >= 0.0);
            assert!((x - y).abs() < 1e-11, "{x} vs {y}");
        }
    }
}
