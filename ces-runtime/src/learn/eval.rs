//! Calling a function approximator: `y = fa(x)` for conventional and probabilistic inputs and
//! outputs (paper 3.1 and 3.4).

use super::dual::Dual;
use super::error::LearnError;
use super::models::Evaluation;
use super::registry::{self, Elem, FaId};
use crate::prob::{
    resolution, Compound, CompoundAccum, DimKind, ProbFloat, ProbInt, COMPOUND_BUDGET,
};

/// The argument of an approximator call.
#[derive(Clone, Copy, Debug)]
pub enum FaInput<'a> {
    /// `FLOAT` inputs: one case; gradients flow through the values.
    Floats(&'a [Dual]),
    /// One `PROBFLOAT` input.
    ProbFloat(&'a ProbFloat<Dual>),
    /// One `PROBINT` / `PROBCHAR` / `PROBBOOL` input.
    ProbInt(&'a ProbInt<Dual>),
    /// Independent `PROBFLOAT` inputs (an array): every combination of their values.
    ProbFloats(&'a [ProbFloat<Dual>]),
    /// A compound: one case per cell.
    Compound(&'a Compound<Dual>),
}

impl<'a> From<&'a [Dual]> for FaInput<'a> {
    fn from(x: &'a [Dual]) -> Self {
        FaInput::Floats(x)
    }
}

impl<'a> From<&'a ProbFloat<Dual>> for FaInput<'a> {
    fn from(x: &'a ProbFloat<Dual>) -> Self {
        FaInput::ProbFloat(x)
    }
}

impl<'a> From<&'a ProbInt<Dual>> for FaInput<'a> {
    fn from(x: &'a ProbInt<Dual>) -> Self {
        FaInput::ProbInt(x)
    }
}

impl<'a> From<&'a [ProbFloat<Dual>]> for FaInput<'a> {
    fn from(x: &'a [ProbFloat<Dual>]) -> Self {
        FaInput::ProbFloats(x)
    }
}

impl<'a> From<&'a Compound<Dual>> for FaInput<'a> {
    fn from(x: &'a Compound<Dual>) -> Self {
        FaInput::Compound(x)
    }
}

/// The most model evaluations one call may need (input combinations × output values).
const MAX_EVALUATIONS: f64 = (1u64 << 24) as f64;

/// The input combinations of a call: `points` holds `in_dim` coordinates per case.
struct Cases<'a> {
    points: Vec<f64>,
    weights: Vec<Dual>,
    /// The inputs themselves when they are conventional floats, whose gradients pass on.
    chained: Option<&'a [Dual]>,
}

fn cases<'a>(
    name: &str,
    in_dim: usize,
    in_elem: Elem,
    input: &FaInput<'a>,
) -> Result<Cases<'a>, LearnError> {
    let wrong_type = |found: &'static str| LearnError::InputType {
        name: name.to_owned(),
        expected: in_elem,
        found,
    };
    let check_dim = |found: usize| {
        if found == in_dim {
            Ok(())
        } else {
            Err(LearnError::InputDimension {
                name: name.to_owned(),
                expected: in_dim,
                found,
            })
        }
    };
    let too_many = |cases: f64| LearnError::TooManyCases {
        name: name.to_owned(),
        cases,
    };
    let one = |points: Vec<f64>, weights: Vec<Dual>| Cases {
        points,
        weights,
        chained: None,
    };
    match *input {
        FaInput::Floats(xs) => {
            if in_elem != Elem::Float {
                return Err(wrong_type("FLOAT"));
            }
            check_dim(xs.len())?;
            Ok(Cases {
                points: xs.iter().map(Dual::value).collect(),
                weights: vec![Dual::constant(1.0)],
                chained: Some(xs),
            })
        }
        FaInput::ProbFloat(d) => {
            if in_elem != Elem::ProbFloat {
                return Err(wrong_type("PROBFLOAT"));
            }
            check_dim(1)?;
            let (points, weights) = d.support().iter().cloned().unzip();
            Ok(one(points, weights))
        }
        FaInput::ProbInt(d) => {
            if !in_elem.is_integer() {
                return Err(wrong_type("PROBINT"));
            }
            check_dim(1)?;
            let (points, weights) = d
                .support()
                .iter()
                .map(|(v, m)| (*v as f64, m.clone()))
                .unzip();
            Ok(one(points, weights))
        }
        FaInput::ProbFloats(ds) => {
            if in_elem != Elem::ProbFloat {
                return Err(wrong_type("PROBFLOAT"));
            }
            check_dim(ds.len())?;
            let count: f64 = ds.iter().map(|d| d.len() as f64).product();
            if count > COMPOUND_BUDGET as f64 {
                return Err(too_many(count));
            }
            // Odometer over the supports: every combination, its weight the product of masses.
            let mut points = Vec::with_capacity(count as usize * ds.len());
            let mut weights = Vec::with_capacity(count as usize);
            let mut at = vec![0; ds.len()];
            loop {
                let mut w = Dual::constant(1.0);
                for (d, &i) in ds.iter().zip(&at) {
                    let (x, m) = &d.support()[i];
                    points.push(*x);
                    w *= m.clone();
                }
                weights.push(w);
                let mut dim = 0;
                loop {
                    if dim == ds.len() {
                        return Ok(one(points, weights));
                    }
                    at[dim] += 1;
                    if at[dim] < ds[dim].len() {
                        break;
                    }
                    at[dim] = 0;
                    dim += 1;
                }
            }
        }
        FaInput::Compound(c) => {
            if in_elem == Elem::Float {
                return Err(wrong_type("a compound"));
            }
            if in_elem.is_integer() && c.kinds().contains(&DimKind::Float) {
                return Err(wrong_type("a compound with probfloat fields"));
            }
            check_dim(c.dims())?;
            let mut points = Vec::with_capacity(c.len() * c.dims());
            let mut weights = Vec::with_capacity(c.len());
            for (p, m) in c.iter() {
                points.extend_from_slice(p);
                weights.push(m.clone());
            }
            Ok(one(points, weights))
        }
    }
}

/// What a call returns, as checked against the configuration.
#[derive(Clone, Copy, PartialEq)]
enum Wanted {
    Floats,
    ProbFloat,
    ProbInt,
    Compound,
}

impl Wanted {
    fn name(self) -> &'static str {
        match self {
            Wanted::Floats => "FLOAT",
            Wanted::ProbFloat => "one PROBFLOAT",
            Wanted::ProbInt => "one PROBINT",
            Wanted::Compound => "a compound",
        }
    }

    fn fits(self, elem: Elem, out_dim: usize) -> bool {
        match self {
            Wanted::Floats => elem == Elem::Float,
            Wanted::ProbFloat => elem == Elem::ProbFloat && out_dim == 1,
            Wanted::ProbInt => elem.is_integer() && out_dim == 1,
            Wanted::Compound => elem != Elem::Float,
        }
    }
}

/// The values a probabilistic output ranges over: `resolution()` cell centres of [0, 1] for
/// `PROBFLOAT`, {0, 1} (the integers of [0, 1]) for the integer types.
fn output_values(elem: Elem) -> Vec<f64> {
    if elem == Elem::ProbFloat {
        let n = resolution();
        (0..n).map(|j| (j as f64 + 0.5) / n as f64).collect()
    } else {
        vec![0.0, 1.0]
    }
}

/// Per case, its weight and the approximator's outputs: for a `FLOAT` output the `out_dim`
/// outputs; for a probabilistic one the score `f(x, y)` of every point `y` of `ys` (`out_dim`
/// coordinates each, paper eq. 30).
struct Scored {
    weights: Vec<Dual>,
    outputs: Vec<Vec<Dual>>,
    ys: Vec<f64>,
}

fn run(fa: FaId, input: &FaInput, wanted: Wanted) -> Result<Scored, LearnError> {
    registry::with(|r| {
        let a = r.get_mut(fa);
        let config = a.config()?;
        if !wanted.fits(config.out_elem, config.out_dim) {
            return Err(LearnError::OutputType {
                name: a.name.clone(),
                configured: config.out_elem,
                out_dim: config.out_dim,
                requested: wanted.name(),
            });
        }
        let (in_dim, out_dim, out_elem) = (config.in_dim, config.out_dim, config.out_elem);
        let cases = cases(&a.name, in_dim, config.in_elem, input)?;
        let ys: Vec<f64> = if out_elem == Elem::Float {
            Vec::new()
        } else {
            let values = output_values(out_elem);
            let count = (values.len() as f64).powi(out_dim as i32);
            if count * cases.weights.len() as f64 > MAX_EVALUATIONS {
                return Err(LearnError::TooManyCases {
                    name: a.name.clone(),
                    cases: count * cases.weights.len() as f64,
                });
            }
            let mut ys = Vec::with_capacity(count as usize * out_dim);
            let mut at = vec![0; out_dim];
            'points: loop {
                ys.extend(at.iter().map(|&i| values[i]));
                for slot in at.iter_mut().rev() {
                    *slot += 1;
                    if *slot < values.len() {
                        continue 'points;
                    }
                    *slot = 0;
                }
                break;
            }
            ys
        };
        // Frozen (a training workflow's validation or evaluation), a call neither updates
        // the standardiser nor computes gradients that no step will use.
        let learning = a.control.learning && !super::train::frozen();
        if learning && a.standardiser.learning() {
            for (x, w) in cases.points.chunks(in_dim).zip(&cases.weights) {
                a.standardiser.observe(x, w.value());
            }
            a.standardiser.calls += 1;
        }
        let a = &*a;
        let model = &a.config()?.model;
        let (shift, factor) = a.standardiser.transform();
        let chained = cases
            .chained
            .filter(|xs| xs.iter().any(|x| !x.is_constant()));
        let np = a.params.len();
        let mut ev = Evaluation::default();
        let mut u = vec![0.0; model.inputs];
        let mut score = |x: &[f64], y: &[f64], out: &mut Vec<Dual>| {
            for i in 0..in_dim {
                u[i] = (x[i] - shift[i]) * factor[i];
            }
            // Output values in [0, 1], centred for the model like a standardised input.
            for (slot, y) in u[in_dim..].iter_mut().zip(y) {
                *slot = 2.0 * y - 1.0;
            }
            model.eval(&a.params, &u, learning, chained.is_some(), &mut ev);
            for (k, &value) in ev.out.iter().enumerate() {
                let mut d = if learning {
                    Dual::with_gradient(value, fa, ev.dp[k * np..(k + 1) * np].to_vec())
                } else {
                    Dual::constant(value)
                };
                if let Some(xs) = chained {
                    for (i, x) in xs.iter().enumerate() {
                        d.add_gradient(ev.du[k * model.inputs + i] * factor[i], x);
                    }
                }
                out.push(d);
            }
        };
        let mut outputs = Vec::with_capacity(cases.weights.len());
        for x in cases.points.chunks(in_dim) {
            let mut out = Vec::new();
            if ys.is_empty() {
                score(x, &[], &mut out);
            } else {
                for y in ys.chunks(out_dim) {
                    score(x, y, &mut out);
                }
            }
            outputs.push(out);
        }
        Ok(Scored {
            weights: cases.weights,
            outputs,
            ys,
        })
    })
}

/// `y = fa(x)` with `FLOAT` outputs: the `out_dim` outputs, each in [0, 1]; for a
/// probabilistic input their average weighted by the probability of each input combination.
pub fn eval_floats(fa: FaId, input: &FaInput) -> Result<Vec<Dual>, LearnError> {
    let Scored {
        weights,
        mut outputs,
        ..
    } = run(fa, input, Wanted::Floats)?;
    if weights.len() == 1 && weights[0].is_constant() && weights[0].value() == 1.0 {
        return Ok(outputs.swap_remove(0));
    }
    let mut total = vec![Dual::constant(0.0); outputs[0].len()];
    for (w, out) in weights.iter().zip(&outputs) {
        for (t, o) in total.iter_mut().zip(out) {
            t.add_product(w, o);
        }
    }
    Ok(total)
}

/// The masses of the output points: eq. 30 per input case, averaged by the cases' probability.
fn output_masses(
    fa: FaId,
    input: &FaInput,
    wanted: Wanted,
) -> Result<(Vec<Dual>, Vec<f64>), LearnError> {
    let Scored {
        weights,
        outputs: scores,
        ys,
    } = run(fa, input, wanted)?;
    let mut masses = vec![Dual::constant(0.0); scores[0].len()];
    for (w, s) in weights.iter().zip(scores) {
        let total = s.iter().fold(Dual::constant(0.0), |acc, x| acc + x.clone());
        if total.value() <= 0.0 {
            // Only a clipped LINEAR approximator can score every value 0.
            return Err(crate::prob::Fault::ZeroTotal.into());
        }
        // x / total, not x * (1 / total): with saturated scores the total can be so small
        // that the derivative of its reciprocal, -1/total², overflows.
        for (m, x) in masses.iter_mut().zip(s) {
            m.add_product(w, &(x / total.clone()));
        }
    }
    Ok((masses, ys))
}

/// `y = fa(x)` with one `PROBFLOAT` output: a density of `resolution()` cells on [0, 1],
/// `P(y|x) = f(x, y) / Σ f(x, ȳ)` over the cell centres (paper eq. 30).
pub fn eval_prob_float(fa: FaId, input: &FaInput) -> Result<ProbFloat<Dual>, LearnError> {
    let (masses, _) = output_masses(fa, input, Wanted::ProbFloat)?;
    Ok(ProbFloat::from_grid(0.0, 1.0, masses)?)
}

/// `y = fa(x)` with one `PROBINT`, `PROBCHAR` or `PROBBOOL` output: a distribution over {0, 1},
/// the integers of the output range [0, 1] (paper eq. 30).
pub fn eval_prob_int(fa: FaId, input: &FaInput) -> Result<ProbInt<Dual>, LearnError> {
    let (masses, _) = output_masses(fa, input, Wanted::ProbInt)?;
    let list: Vec<(i64, Dual)> = (0..).zip(masses).collect();
    Ok(ProbInt::from_list(&list)?)
}

/// `y = fa(x)` with probabilistic outputs of any dimension: the joint distribution over the
/// product of the per-dimension output values (a density of `resolution()` cells per
/// `PROBFLOAT` dimension, {0, 1} per integer one), by eq. 30 over all joint values.
pub fn eval_compound(fa: FaId, input: &FaInput) -> Result<Compound<Dual>, LearnError> {
    let out_elem = registry::with(|r| r.get(fa).config().map(|c| c.out_elem))?;
    let (masses, ys) = output_masses(fa, input, Wanted::Compound)?;
    let dims = ys.len() / masses.len();
    let kind = if out_elem == Elem::ProbFloat {
        DimKind::Float
    } else {
        DimKind::Int
    };
    let mut acc = CompoundAccum::new(&vec![kind; dims]);
    for (y, m) in ys.chunks(dims).zip(masses) {
        acc.add(y, m);
    }
    Ok(acc.finish(kind == DimKind::Float)?)
}
