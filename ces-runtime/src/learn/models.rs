//! The four function approximators of `faconfigure`, each computing its outputs for one input
//! vector together with the local Jacobians: outputs by own parameters and by inputs.
//!
//! The networks are a few dozen units at most, so plain loops over row-major slices are used:
//! a linear-algebra crate would add allocation and dispatch per call without making these
//! tiny products faster.

use rand::Rng;
use rand_chacha::ChaCha8Rng;

/// Which approximator, with its structural choice (hidden units, centres, degree).
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Structure {
    /// One hidden layer of sigmoids, sigmoid outputs.
    Net { hidden: usize },
    /// Gaussian bumps with own centre and width, a sigmoid of their weighted sum.
    Rbf { centres: usize },
    /// A sigmoid of a polynomial; each monomial as (input, exponent) pairs, the constant first.
    Poly { monomials: Vec<Vec<(usize, u32)>> },
    /// An affine map clipped to [0, 1].
    Linear,
}

/// An approximator's shape: `inputs` standardised numbers to `outputs` numbers in [0, 1].
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Model {
    pub inputs: usize,
    pub outputs: usize,
    pub structure: Structure,
    /// How many of the inputs, the last ones, are the values `y` of a probabilistic output
    /// scored by eq. 30 (each encoded as `2y - 1`, in [-1, 1]); 0 for `FLOAT` outputs.
    pub scored: usize,
    /// Whether those values are the two integers {0, 1} (encoded ±1) rather than a grid over
    /// [0, 1].
    pub scored_binary: bool,
}

/// Steepness, per unit of the encoded `y ∈ [-1, 1]` and per `params_init_range`, of the
/// initial `y` weights of an eq. 30 scorer's hidden units. A step of slope 5 turns over within
/// about ±0.4 of its threshold (a fifth of the range of `y`): sharp enough that the steps
/// give the score a clear shape in `y`, smooth enough that every unit has a gradient for a
/// band of output values.
pub(crate) const SCORER_STEEPNESS: f64 = 5.0;

/// One evaluation: outputs, and (when asked for) `∂out_k/∂param_p` at `dp[k·P + p]` and
/// `∂out_k/∂input_i` at `du[k·inputs + i]`.
#[derive(Default)]
pub(crate) struct Evaluation {
    pub out: Vec<f64>,
    pub dp: Vec<f64>,
    pub du: Vec<f64>,
    /// Scratch space kept between calls (eq. 30 evaluates a scorer once per output value):
    /// per hidden unit its output, and ∂out/∂(its pre-activation).
    hidden: Vec<f64>,
    back: Vec<f64>,
}

fn sigmoid(t: f64) -> f64 {
    1.0 / (1.0 + (-t).exp())
}

/// The exponent lists of all monomials in `inputs` variables of total degree ≤ `degree`.
pub(crate) fn monomials(inputs: usize, degree: u32) -> Vec<Vec<(usize, u32)>> {
    fn extend(
        from: usize,
        inputs: usize,
        left: u32,
        current: &mut Vec<(usize, u32)>,
        out: &mut Vec<Vec<(usize, u32)>>,
    ) {
        for i in from..inputs {
            for e in 1..=left {
                current.push((i, e));
                out.push(current.clone());
                extend(i + 1, inputs, left - e, current, out);
                current.pop();
            }
        }
    }
    let mut out = vec![Vec::new()];
    extend(0, inputs, degree, &mut Vec::new(), &mut out);
    out
}

/// The number of monomials of degree ≤ `degree` in `inputs` variables, C(inputs + degree,
/// degree), as a float so that absurd configurations are caught before they are enumerated.
pub(crate) fn monomial_count(inputs: usize, degree: u32) -> f64 {
    (1..=degree).fold(1.0, |acc, k| {
        acc * (inputs as f64 + f64::from(k)) / f64::from(k)
    })
}

impl Model {
    pub fn param_count(&self) -> usize {
        let (d, k) = (self.inputs, self.outputs);
        match &self.structure {
            Structure::Net { hidden } => hidden * (d + 1) + k * (hidden + 1),
            Structure::Rbf { centres } => centres * (d + 1) + k * (centres + 1),
            Structure::Poly { monomials } => k * monomials.len(),
            Structure::Linear => k * (d + 1),
        }
    }

    /// Initial parameters: weights uniform in ±range/√fan-in (fan-in counts the bias), except
    /// RBF centres uniform in ±√3·range per coordinate (where standardised inputs lie), RBF
    /// widths √inputs (a typical distance between standardised points), the biases of a
    /// LINEAR approximator 0.5 (the middle of its output range, so it starts unclipped), and
    /// the `y` weights and biases of a NEURONET scorer (see [`Model::spread_thresholds`]).
    pub fn init(&self, rng: &mut ChaCha8Rng, range: f64) -> Vec<f64> {
        let mut uniform = |half: f64, n: usize| -> Vec<f64> {
            (0..n)
                .map(|_| {
                    if half > 0.0 {
                        rng.random_range(-half..half)
                    } else {
                        0.0
                    }
                })
                .collect()
        };
        let (d, k) = (self.inputs, self.outputs);
        let fan = |n: usize| range / (n as f64).sqrt();
        match &self.structure {
            Structure::Net { hidden } => {
                let mut p = uniform(fan(d + 1), hidden * (d + 1));
                p.extend(uniform(fan(hidden + 1), k * (hidden + 1)));
                self.spread_thresholds(&mut p, *hidden, range);
                p
            }
            Structure::Rbf { centres } => {
                let mut p = uniform(3f64.sqrt() * range, centres * d);
                p.extend(std::iter::repeat_n(0.5 * (d as f64).ln(), *centres));
                p.extend(uniform(fan(centres + 1), k * (centres + 1)));
                p
            }
            Structure::Poly { monomials } => uniform(fan(monomials.len()), k * monomials.len()),
            Structure::Linear => {
                let mut p = uniform(fan(d + 1), k * (d + 1));
                for o in 0..k {
                    p[o * (d + 1) + d] = 0.5;
                }
                p
            }
        }
    }

    /// Turns the hidden units of an eq. 30 scorer into steps in `y`, alternately rising and
    /// falling, unit `j` on output coordinate `j mod scored`. On a grid over [0, 1] the
    /// thresholds are spread evenly over the encoded range; for the two values {0, 1} a rising
    /// unit turns over at the top value and a falling one at the bottom value.
    ///
    /// Why: with the generic small weights every hidden unit is nearly linear in `y`, so the
    /// score `f(x, y)` starts almost flat in `y` and — worse — the *dependence of its shape on
    /// x* (what a scorer has to learn) enters the gradient only at third order: the log-odds
    /// of two output values differ by `Σⱼ aⱼ (σ(sⱼ + vⱼ) - σ(sⱼ - vⱼ)) ≈ Σⱼ 2aⱼvⱼ σ'(sⱼ)`, and
    /// `σ'` is flat at the origin. Training then sits on a plateau that learns only the
    /// marginal of `y` (the same output distribution for every input). A step makes the
    /// score depend on `y` from the start, and a unit's input weights shift its threshold,
    /// so moving output mass with `x` is a first-order effect. For two values a step between
    /// them would be an indicator of `y`, the same for every input, which again favours the
    /// marginal; a step turning over *at* a value is instead `σ(w·x + b)` there and about 0
    /// at the other value: an input feature gated to one output value, as in a classifier
    /// with one output per class.
    fn spread_thresholds(&self, p: &mut [f64], hidden: usize, range: f64) {
        let (d, n) = (self.inputs, self.scored);
        if n == 0 {
            return;
        }
        let first_y = d - n;
        for j in 0..hidden {
            let sign = if j % 2 == 0 { 1.0 } else { -1.0 };
            let threshold = if self.scored_binary {
                sign
            } else {
                // The centres of `hidden` equal parts of [-1, 1].
                -1.0 + (2.0 * j as f64 + 1.0) / hidden as f64
            };
            let slope = sign * SCORER_STEEPNESS * range;
            let unit = &mut p[j * (d + 1)..(j + 1) * (d + 1)];
            unit[first_y..d].iter_mut().for_each(|w| *w = 0.0);
            unit[first_y + j % n] = slope;
            unit[d] = -slope * threshold;
        }
    }

    /// Evaluates at the (standardised) inputs `u`.
    pub fn eval(&self, p: &[f64], u: &[f64], want_p: bool, want_u: bool, e: &mut Evaluation) {
        let (d, k) = (self.inputs, self.outputs);
        e.out.clear();
        e.out.resize(k, 0.0);
        if want_p {
            e.dp.clear();
            e.dp.resize(k * p.len(), 0.0);
        }
        if want_u {
            e.du.clear();
            e.du.resize(k * d, 0.0);
        }
        let np = p.len();
        match &self.structure {
            Structure::Net { hidden } => {
                let h = *hidden;
                let (w1, rest) = p.split_at(h * (d + 1));
                let (z, back) = (&mut e.hidden, &mut e.back);
                z.clear();
                z.extend((0..h).map(|j| {
                    let row = &w1[j * (d + 1)..(j + 1) * (d + 1)];
                    sigmoid(row[d] + row[..d].iter().zip(u).map(|(w, x)| w * x).sum::<f64>())
                }));
                for o in 0..k {
                    let row = &rest[o * (h + 1)..(o + 1) * (h + 1)];
                    let out =
                        sigmoid(row[h] + row[..h].iter().zip(&*z).map(|(w, z)| w * z).sum::<f64>());
                    e.out[o] = out;
                    let g = out * (1.0 - out);
                    if !(want_p || want_u) {
                        continue;
                    }
                    back.clear();
                    back.extend((0..h).map(|j| g * row[j] * z[j] * (1.0 - z[j])));
                    if want_p {
                        let dp = &mut e.dp[o * np..(o + 1) * np];
                        let (hidden_part, output_part) = dp.split_at_mut(h * (d + 1));
                        for (unit, b) in hidden_part.chunks_mut(d + 1).zip(back.iter()) {
                            unit[..d]
                                .iter_mut()
                                .zip(u)
                                .for_each(|(slot, x)| *slot = b * x);
                            unit[d] = *b;
                        }
                        let own = &mut output_part[o * (h + 1)..(o + 1) * (h + 1)];
                        own[..h]
                            .iter_mut()
                            .zip(z.iter())
                            .for_each(|(slot, z)| *slot = g * z);
                        own[h] = g;
                    }
                    if want_u {
                        let du = &mut e.du[o * d..(o + 1) * d];
                        for j in 0..h {
                            let w = &w1[j * (d + 1)..j * (d + 1) + d];
                            du.iter_mut().zip(w).for_each(|(x, w)| *x += back[j] * w);
                        }
                    }
                }
            }
            Structure::Rbf { centres } => {
                let c = *centres;
                let (mu, rest) = p.split_at(c * d);
                let (log_width, a) = rest.split_at(c);
                // Per centre: squared distance, 1/s², bump value.
                let bumps: Vec<(f64, f64, f64)> = (0..c)
                    .map(|j| {
                        let r: f64 = mu[j * d..(j + 1) * d]
                            .iter()
                            .zip(u)
                            .map(|(m, x)| (x - m) * (x - m))
                            .sum();
                        let inv = (-2.0 * log_width[j]).exp();
                        (r, inv, (-0.5 * r * inv).exp())
                    })
                    .collect();
                for o in 0..k {
                    let row = &a[o * (c + 1)..(o + 1) * (c + 1)];
                    let t = row[c]
                        + row[..c]
                            .iter()
                            .zip(&bumps)
                            .map(|(w, b)| w * b.2)
                            .sum::<f64>();
                    let out = sigmoid(t);
                    e.out[o] = out;
                    let g = out * (1.0 - out);
                    for (j, &(r, inv, phi)) in bumps.iter().enumerate() {
                        // ∂out/∂φ_j · φ_j · 1/s_j², shared by the centre, width and input terms.
                        let s = g * row[j] * phi * inv;
                        for i in 0..d {
                            let diff = u[i] - mu[j * d + i];
                            if want_p {
                                e.dp[o * np + j * d + i] = s * diff;
                            }
                            if want_u {
                                e.du[o * d + i] -= s * diff;
                            }
                        }
                        if want_p {
                            e.dp[o * np + c * d + j] = s * r;
                        }
                    }
                    if want_p {
                        let base = o * np + c * (d + 1) + o * (c + 1);
                        for (j, b) in bumps.iter().enumerate() {
                            e.dp[base + j] = g * b.2;
                        }
                        e.dp[base + c] = g;
                    }
                }
            }
            Structure::Poly { monomials } => {
                let m = monomials.len();
                let values: Vec<f64> = monomials
                    .iter()
                    .map(|mono| mono.iter().map(|&(i, x)| u[i].powi(x as i32)).product())
                    .collect();
                for o in 0..k {
                    let coef = &p[o * m..(o + 1) * m];
                    let out = sigmoid(coef.iter().zip(&values).map(|(c, v)| c * v).sum());
                    e.out[o] = out;
                    let g = out * (1.0 - out);
                    if want_p {
                        for (a, v) in values.iter().enumerate() {
                            e.dp[o * np + o * m + a] = g * v;
                        }
                    }
                    if want_u {
                        for (mono, c) in monomials.iter().zip(coef) {
                            for (f, &(i, x)) in mono.iter().enumerate() {
                                let others: f64 = mono
                                    .iter()
                                    .enumerate()
                                    .filter(|(l, _)| *l != f)
                                    .map(|(_, &(l, y))| u[l].powi(y as i32))
                                    .product();
                                e.du[o * d + i] +=
                                    g * c * f64::from(x) * u[i].powi(x as i32 - 1) * others;
                            }
                        }
                    }
                }
            }
            Structure::Linear => {
                for o in 0..k {
                    let row = &p[o * (d + 1)..(o + 1) * (d + 1)];
                    let t = row[d] + row[..d].iter().zip(u).map(|(w, x)| w * x).sum::<f64>();
                    e.out[o] = t.clamp(0.0, 1.0);
                    // The clip has derivative 0 where it is active.
                    let g = if (0.0..=1.0).contains(&t) { 1.0 } else { 0.0 };
                    if want_p {
                        let dp = &mut e.dp[o * np + o * (d + 1)..o * np + (o + 1) * (d + 1)];
                        dp[..d]
                            .iter_mut()
                            .zip(u)
                            .for_each(|(slot, x)| *slot = g * x);
                        dp[d] = g;
                    }
                    if want_u {
                        let du = &mut e.du[o * d..(o + 1) * d];
                        du.iter_mut()
                            .zip(&row[..d])
                            .for_each(|(slot, w)| *slot = g * w);
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn monomials_are_all_of_bounded_degree() {
        let m = monomials(3, 2);
        assert_eq!(m.len(), 10);
        assert_eq!(monomial_count(3, 2), 10.0);
        assert!(m[0].is_empty());
        assert!(m
            .iter()
            .all(|mono| mono.iter().map(|(_, e)| e).sum::<u32>() <= 2));
        assert_eq!(monomials(1, 5).len(), 6);
    }
}
