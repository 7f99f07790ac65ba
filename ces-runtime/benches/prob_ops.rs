//! Cost of the distribution runtime against hand-written loops over plain `Vec<f64>` arrays
//! doing the same arithmetic, at `prob_dist_resolution` 10, 100 and 1000:
//! - `sum`: `x + y` of two densities (the runtime convolves; the baseline convolves directly or
//!   by FFT, averages into cells and normalises);
//! - `bayes`: `x # y` of two densities (baseline: pointwise product and normalisation);
//! - `probloop2/3/4`: a probloop over 2, 3 and 4 inputs as generated code writes it (nested
//!   `for` over `support().to_vec()`, weight = product of masses, `FloatAccum::add`, `finish`);
//!   the baseline runs the same loops over arrays and deposits onto a histogram.
//!
//! `cargo bench -p ces-runtime --bench prob_ops -- --warm-up-time 0.5 --measurement-time 2`;
//! each group reports `runtime/n` and `baseline/n`, whose ratio is the runtime's overhead.
//! Every baseline is checked against the runtime's result before it is timed.

use std::hint::black_box;
use std::sync::Arc;

use ces_runtime::prob::{self, set_resolution};
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use rustfft::num_complex::Complex;
use rustfft::{Fft, FftPlanner};

type ProbFloat = prob::ProbFloat<f64>;
type ProbInt = prob::ProbInt<f64>;
type FloatAccum = prob::FloatAccum<f64>;

const RESOLUTIONS: [i64; 3] = [10, 100, 1000];

// ---------------------------------------------------------------------------------------------
// Baselines.
// ---------------------------------------------------------------------------------------------

fn normalise(masses: &mut [f64]) {
    let total: f64 = masses.iter().sum();
    for m in masses {
        *m /= total;
    }
}

fn direct_convolution(a: &[f64], b: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            out[i + j] += x * y;
        }
    }
    out
}

/// Convolution by FFT with the plans made once: both real inputs in one complex transform.
struct FftConvolution {
    forward: Arc<dyn Fft<f64>>,
    inverse: Arc<dyn Fft<f64>>,
    size: usize,
}

impl FftConvolution {
    fn new(len: usize) -> Self {
        let size = len.next_power_of_two();
        let mut planner = FftPlanner::new();
        FftConvolution {
            forward: planner.plan_fft_forward(size),
            inverse: planner.plan_fft_inverse(size),
            size,
        }
    }

    fn convolve(&self, a: &[f64], b: &[f64]) -> Vec<f64> {
        let n = a.len() + b.len() - 1;
        let size = self.size;
        let mut z = vec![Complex::new(0.0, 0.0); size];
        for (k, slot) in z.iter_mut().enumerate() {
            *slot = Complex::new(
                a.get(k).copied().unwrap_or(0.0),
                b.get(k).copied().unwrap_or(0.0),
            );
        }
        self.forward.process(&mut z);
        let mut product = vec![Complex::new(0.0, 0.0); size];
        for k in 0..size {
            let zk = z[k];
            let zc = z[(size - k) % size].conj();
            product[k] = (zk + zc) * 0.5 * ((zk - zc) * Complex::new(0.0, -0.5));
        }
        self.inverse.process(&mut product);
        let scale = 1.0 / size as f64;
        product[..n]
            .iter()
            .map(|c| (c.re * scale).max(0.0))
            .collect()
    }
}

/// Masses of the sum of two densities on equal cells: the convolved masses, each a triangle
/// over two result cells, halved into them; normalised.
fn baseline_sum(a: &[f64], b: &[f64], fft: &FftConvolution) -> Vec<f64> {
    let c = if a.len().min(b.len()) <= 48 {
        direct_convolution(a, b)
    } else {
        fft.convolve(a, b)
    };
    let mut cells = Vec::with_capacity(c.len() + 1);
    let mut before = 0.0;
    for &m in &c {
        cells.push((before + m) * 0.5);
        before = m;
    }
    cells.push(before * 0.5);
    normalise(&mut cells);
    cells
}

/// Masses of `a # b` for densities on one grid, `b` shifted by `shift` cells: the pointwise
/// product over the overlap, normalised.
fn baseline_bayes(a: &[f64], b: &[f64], shift: usize) -> Vec<f64> {
    let mut product: Vec<f64> = a[shift..].iter().zip(b).map(|(x, y)| x * y).collect();
    normalise(&mut product);
    product
}

/// A histogram of `n` cells whose end centres are `lo` and `hi`, values split linearly between
/// the two nearest centres (the accumulator's deposit rule).
struct Histogram {
    lo: f64,
    step: f64,
    masses: Vec<f64>,
}

impl Histogram {
    fn new(lo: f64, hi: f64, n: usize) -> Self {
        Histogram {
            lo,
            step: (hi - lo) / (n - 1) as f64,
            masses: vec![0.0; n + 1],
        }
    }

    #[inline]
    fn add(&mut self, v: f64, w: f64) {
        let t = (v - self.lo) / self.step;
        let k = t as usize;
        let f = t - k as f64;
        self.masses[k] += w * (1.0 - f);
        self.masses[k + 1] += w * f;
    }

    fn finish(mut self) -> Vec<f64> {
        normalise(&mut self.masses);
        self.masses
    }

    fn mean(&self) -> f64 {
        let total: f64 = self.masses.iter().sum();
        let first: f64 = self
            .masses
            .iter()
            .enumerate()
            .map(|(k, m)| m * (self.lo + k as f64 * self.step))
            .sum();
        first / total
    }
}

/// Values and masses of a distribution as two plain arrays.
fn arrays(support: &[(f64, f64)]) -> (Vec<f64>, Vec<f64>) {
    support.iter().copied().unzip()
}

fn int_arrays(d: &ProbInt) -> (Vec<f64>, Vec<f64>) {
    d.support().iter().map(|&(v, m)| (v as f64, m)).unzip()
}

fn masses(d: &ProbFloat) -> Vec<f64> {
    d.support().iter().map(|(_, m)| *m).collect()
}

fn assert_close(runtime: &[f64], baseline: &[f64], what: &str) {
    assert_eq!(runtime.len(), baseline.len(), "{what}: cell counts differ");
    for (r, b) in runtime.iter().zip(baseline) {
        assert!((r - b).abs() < 1e-14, "{what}: {r} vs {b}");
    }
}

// ---------------------------------------------------------------------------------------------
// Benchmarks.
// ---------------------------------------------------------------------------------------------

fn sum(c: &mut Criterion) {
    let mut group = c.benchmark_group("sum");
    for n in RESOLUTIONS {
        set_resolution(n).unwrap();
        // Equal variances, so equal cells: the runtime's work is the baseline's plus its
        // bookkeeping (dense form, noise clamp, cell list, normalisation).
        let x = ProbFloat::normal(0.0, 1.0).unwrap();
        let y = ProbFloat::normal(3.0, 1.0).unwrap();
        let (a, b) = (masses(&x), masses(&y));
        let fft = FftConvolution::new(a.len() + b.len() - 1);
        // Cell m of the baseline is centred at x₀ + y₀ - w/2 + m·w; the runtime drops cells
        // whose mass is FFT round-off, so cells are matched by position.
        let expected = baseline_sum(&a, &b, &fft);
        let got = x.add(&y).unwrap();
        let w = x.cell_width();
        assert_eq!(got.cell_width(), w, "sum: cells were merged");
        let origin = x.support()[0].0 + y.support()[0].0 - w / 2.0;
        let mut aligned = vec![0.0; expected.len()];
        for (c, m) in got.support() {
            aligned[((c - origin) / w).round() as usize] = *m;
        }
        assert_close(&aligned, &expected, "sum");
        group.bench_with_input(BenchmarkId::new("runtime", n), &n, |bench, _| {
            bench.iter(|| black_box(&x).add(black_box(&y)).unwrap())
        });
        group.bench_with_input(BenchmarkId::new("baseline", n), &n, |bench, _| {
            bench.iter(|| baseline_sum(black_box(&a), black_box(&b), &fft))
        });
    }
    group.finish();
}

fn bayes(c: &mut Criterion) {
    let mut group = c.benchmark_group("bayes");
    for n in RESOLUTIONS {
        set_resolution(n).unwrap();
        // Cells of 12/n, the second density shifted by 1.2 = n/10 cells: grids aligned.
        let x = ProbFloat::normal(0.0, 1.0).unwrap();
        let y = ProbFloat::normal(1.2, 1.0).unwrap();
        let (a, b) = (masses(&x), masses(&y));
        let shift = n as usize / 10;
        let got = x.bayes(&y).unwrap();
        assert_close(&masses(&got), &baseline_bayes(&a, &b, shift), "bayes");
        group.bench_with_input(BenchmarkId::new("runtime", n), &n, |bench, _| {
            bench.iter(|| black_box(&x).bayes(black_box(&y)).unwrap())
        });
        group.bench_with_input(BenchmarkId::new("baseline", n), &n, |bench, _| {
            bench.iter(|| baseline_bayes(black_box(&a), black_box(&b), shift))
        });
    }
    group.finish();
}

/// The inputs of the probloops: two densities of `n` cells and two small `probint`s.
struct LoopInputs {
    x: ProbFloat,
    y: ProbFloat,
    k: ProbInt,
    j: ProbInt,
}

impl LoopInputs {
    fn new() -> Self {
        LoopInputs {
            x: ProbFloat::normal(0.0, 1.0).unwrap(),
            y: ProbFloat::uniform(0.0, 1.0).unwrap(),
            k: ProbInt::uniform(0, 4).unwrap(),
            j: ProbInt::from_list(&[(1, 0.5), (2, 0.3), (3, 0.2)]).unwrap(),
        }
    }
}

// Generated code for `probloop (x, y; z) { z = x + 2 * y; }` and the 3- and 4-input variants
// `z = x + 2 * y + k` and `z = x + 2 * y + k * j`.

fn probloop2(d: &LoopInputs) -> ProbFloat {
    let x_cells0_ = d.x.support().to_vec();
    let y_cells0_ = d.y.support().to_vec();
    let continuous0_ = d.x.is_continuous() || d.y.is_continuous();
    let mut z_acc0_ = FloatAccum::new();
    for &(x_value_, x_mass_) in &x_cells0_ {
        for &(y_value_, y_mass_) in &y_cells0_ {
            let weight0_: f64 = x_mass_ * y_mass_;
            let x: f64 = x_value_;
            let y: f64 = y_value_;
            let z: f64 = x + 2.0 * y;
            z_acc0_.add(z, weight0_);
        }
    }
    z_acc0_.finish(continuous0_).unwrap()
}

fn probloop3(d: &LoopInputs) -> ProbFloat {
    let x_cells0_ = d.x.support().to_vec();
    let y_cells0_ = d.y.support().to_vec();
    let k_cells0_ = d.k.support().to_vec();
    let continuous0_ = d.x.is_continuous() || d.y.is_continuous();
    let mut z_acc0_ = FloatAccum::new();
    for &(x_value_, x_mass_) in &x_cells0_ {
        for &(y_value_, y_mass_) in &y_cells0_ {
            for &(k_value_, k_mass_) in &k_cells0_ {
                let weight0_: f64 = x_mass_ * y_mass_ * k_mass_;
                let x: f64 = x_value_;
                let y: f64 = y_value_;
                let k: i32 = k_value_ as i32;
                let z: f64 = x + 2.0 * y + f64::from(k);
                z_acc0_.add(z, weight0_);
            }
        }
    }
    z_acc0_.finish(continuous0_).unwrap()
}

fn probloop4(d: &LoopInputs) -> ProbFloat {
    let x_cells0_ = d.x.support().to_vec();
    let y_cells0_ = d.y.support().to_vec();
    let k_cells0_ = d.k.support().to_vec();
    let j_cells0_ = d.j.support().to_vec();
    let continuous0_ = d.x.is_continuous() || d.y.is_continuous();
    let mut z_acc0_ = FloatAccum::new();
    for &(x_value_, x_mass_) in &x_cells0_ {
        for &(y_value_, y_mass_) in &y_cells0_ {
            for &(k_value_, k_mass_) in &k_cells0_ {
                for &(j_value_, j_mass_) in &j_cells0_ {
                    let weight0_: f64 = x_mass_ * y_mass_ * k_mass_ * j_mass_;
                    let x: f64 = x_value_;
                    let y: f64 = y_value_;
                    let k: i32 = k_value_ as i32;
                    let j: i32 = j_value_ as i32;
                    let z: f64 = x + 2.0 * y + f64::from(k * j);
                    z_acc0_.add(z, weight0_);
                }
            }
        }
    }
    z_acc0_.finish(continuous0_).unwrap()
}

/// The same loops over plain arrays, into a histogram of `n` cells over the known range.
struct Arrays {
    x: (Vec<f64>, Vec<f64>),
    y: (Vec<f64>, Vec<f64>),
    k: (Vec<f64>, Vec<f64>),
    j: (Vec<f64>, Vec<f64>),
    n: usize,
}

impl Arrays {
    fn new(d: &LoopInputs, n: usize) -> Self {
        Arrays {
            x: arrays(d.x.support()),
            y: arrays(d.y.support()),
            k: int_arrays(&d.k),
            j: int_arrays(&d.j),
            n,
        }
    }

    fn range(&self, extra: (f64, f64)) -> (f64, f64) {
        let first = |v: &[f64]| v[0];
        let last = |v: &[f64]| v[v.len() - 1];
        (
            first(&self.x.0) + 2.0 * first(&self.y.0) + extra.0,
            last(&self.x.0) + 2.0 * last(&self.y.0) + extra.1,
        )
    }
}

fn baseline2(a: &Arrays) -> Histogram {
    let (lo, hi) = a.range((0.0, 0.0));
    let mut h = Histogram::new(lo, hi, a.n);
    let ((xv, xm), (yv, ym)) = (&a.x, &a.y);
    for (x, p) in xv.iter().zip(xm) {
        for (y, q) in yv.iter().zip(ym) {
            h.add(x + 2.0 * y, p * q);
        }
    }
    h
}

fn baseline3(a: &Arrays) -> Histogram {
    let ((xv, xm), (yv, ym), (kv, km)) = (&a.x, &a.y, &a.k);
    let (lo, hi) = a.range((kv[0], kv[kv.len() - 1]));
    let mut h = Histogram::new(lo, hi, a.n);
    for (x, p) in xv.iter().zip(xm) {
        for (y, q) in yv.iter().zip(ym) {
            let (v, w) = (x + 2.0 * y, p * q);
            for (k, r) in kv.iter().zip(km) {
                h.add(v + k, w * r);
            }
        }
    }
    h
}

fn baseline4(a: &Arrays) -> Histogram {
    let ((xv, xm), (yv, ym), (kv, km), (jv, jm)) = (&a.x, &a.y, &a.k, &a.j);
    let (lo, hi) = a.range((kv[0] * jv[0], kv[kv.len() - 1] * jv[jv.len() - 1]));
    let mut h = Histogram::new(lo, hi, a.n);
    for (x, p) in xv.iter().zip(xm) {
        for (y, q) in yv.iter().zip(ym) {
            let (v, w) = (x + 2.0 * y, p * q);
            for (k, r) in kv.iter().zip(km) {
                for (j, s) in jv.iter().zip(jm) {
                    h.add(v + k * j, w * r * s);
                }
            }
        }
    }
    h
}

fn probloops(c: &mut Criterion) {
    type Runtime = fn(&LoopInputs) -> ProbFloat;
    type Baseline = fn(&Arrays) -> Histogram;
    let variants: [(&str, Runtime, Baseline); 3] = [
        ("probloop2", probloop2, baseline2),
        ("probloop3", probloop3, baseline3),
        ("probloop4", probloop4, baseline4),
    ];
    for (name, runtime, baseline) in variants {
        let mut group = c.benchmark_group(name);
        group.sample_size(10);
        for n in RESOLUTIONS {
            set_resolution(n).unwrap();
            let inputs = LoopInputs::new();
            let plain = Arrays::new(&inputs, n as usize);
            // Both deposit linearly, which keeps the mean exact.
            let (r, b) = (runtime(&inputs).mean(), baseline(&plain).mean());
            assert!((r - b).abs() < 1e-9, "{name}: mean {r} vs {b}");
            group.bench_with_input(BenchmarkId::new("runtime", n), &n, |bench, _| {
                bench.iter(|| runtime(black_box(&inputs)))
            });
            group.bench_with_input(BenchmarkId::new("baseline", n), &n, |bench, _| {
                bench.iter(|| baseline(black_box(&plain)).finish())
            });
        }
        group.finish();
    }
}

criterion_group!(benches, sum, bayes, probloops);
criterion_main!(benches);
