//! The thread's function approximators: declaration, configuration, control parameters
//! (paper Table 1), input standardisation and the parameter vectors.

use core::cell::RefCell;
use core::fmt;
use std::collections::HashMap;

use rand_chacha::rand_core::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use super::error::LearnError;
use super::models::{monomial_count, monomials, Model, Structure};
use super::persist::Saved;

/// A declared function approximator (`fa name;`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct FaId(u32);

/// The approximator types of `faconfigure`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "UPPERCASE")]
pub enum FaKind {
    NeuroNet,
    RadialBasis,
    Polynomial,
    Linear,
}

/// The input and output types of `faconfigure`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "UPPERCASE")]
pub enum Elem {
    Float,
    ProbFloat,
    ProbInt,
    ProbChar,
    ProbBool,
}

impl Elem {
    pub fn name(self) -> &'static str {
        match self {
            Elem::Float => "FLOAT",
            Elem::ProbFloat => "PROBFLOAT",
            Elem::ProbInt => "PROBINT",
            Elem::ProbChar => "PROBCHAR",
            Elem::ProbBool => "PROBBOOL",
        }
    }

    pub(crate) fn is_integer(self) -> bool {
        matches!(self, Elem::ProbInt | Elem::ProbChar | Elem::ProbBool)
    }
}

impl FaKind {
    pub fn name(self) -> &'static str {
        match self {
            FaKind::NeuroNet => "NEURONET",
            FaKind::RadialBasis => "RADIALBASIS",
            FaKind::Polynomial => "POLYNOMIAL",
            FaKind::Linear => "LINEAR",
        }
    }
}

/// The control parameters of `faset` (paper Table 1).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Param {
    StepSize,
    Momentum,
    ParamsInitRange,
    MinGradient,
    MaxGradient,
    LearningFlag,
}

impl Param {
    pub fn name(self) -> &'static str {
        match self {
            Param::StepSize => "step_size",
            Param::Momentum => "momentum",
            Param::ParamsInitRange => "params_init_range",
            Param::MinGradient => "min_gradient",
            Param::MaxGradient => "max_gradient",
            Param::LearningFlag => "learning_flag",
        }
    }
}

/// Default hidden units of a NEURONET, as in all of the paper's examples.
pub const DEFAULT_HIDDEN: usize = 5;
/// Default centres of a RADIALBASIS approximator.
pub const DEFAULT_CENTRES: usize = 10;
/// Default degree of a POLYNOMIAL approximator.
pub const DEFAULT_DEGREE: u32 = 2;
/// Calls (with `learning_flag` set) whose inputs update the standardiser; then it is frozen.
pub const STANDARDISE_CALLS: u64 = 1000;
/// The most parameters one approximator may have.
const MAX_PARAMS: f64 = (1u64 << 26) as f64;

/// The configuration given to `faconfigure`, with its extra parameter resolved to the value
/// in force (so that `extra = []` and `extra = [5]` of a NEURONET are the same configuration).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Config {
    pub kind: FaKind,
    pub in_dim: usize,
    pub in_elem: Elem,
    pub out_dim: usize,
    pub out_elem: Elem,
    pub extra: Vec<f64>,
    pub model: Model,
}

impl fmt::Display for Config {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}({}, {}, {}, {}",
            self.kind.name(),
            self.in_dim,
            self.in_elem.name(),
            self.out_dim,
            self.out_elem.name()
        )?;
        for x in &self.extra {
            write!(f, ", {x}")?;
        }
        f.write_str(")")
    }
}

impl Config {
    pub fn new(
        name: &str,
        kind: FaKind,
        in_dim: usize,
        in_elem: Elem,
        out_dim: usize,
        out_elem: Elem,
        extra: &[f64],
    ) -> Result<Config, LearnError> {
        let bad = |reason: String| LearnError::BadConfig {
            name: name.to_owned(),
            reason,
        };
        if in_dim == 0 || out_dim == 0 {
            return Err(bad("input and output dimensions must be at least 1".into()));
        }
        let count = |default: usize, what: &str| -> Result<usize, LearnError> {
            match extra {
                [] => Ok(default),
                [x] if x.fract() == 0.0 && (1.0..=1e6).contains(x) => Ok(*x as usize),
                [x] => Err(bad(format!(
                    "{what} must be a whole number from 1 to 10^6, not {x}"
                ))),
                _ => Err(bad(format!(
                    "{} takes one extra parameter ({what})",
                    kind.name()
                ))),
            }
        };
        // A probabilistic output is scored as an extra input (paper eq. 30).
        let (inputs, outputs) = if out_elem == Elem::Float {
            (in_dim, out_dim)
        } else {
            (in_dim + out_dim, 1)
        };
        let (structure, resolved) = match kind {
            FaKind::NeuroNet => {
                let hidden = count(DEFAULT_HIDDEN, "hidden units")?;
                (Structure::Net { hidden }, vec![hidden as f64])
            }
            FaKind::RadialBasis => {
                let centres = count(DEFAULT_CENTRES, "centres")?;
                (Structure::Rbf { centres }, vec![centres as f64])
            }
            FaKind::Polynomial => {
                let degree = count(DEFAULT_DEGREE as usize, "degree")?;
                let degree = u32::try_from(degree).map_err(|_| bad("degree too large".into()))?;
                if monomial_count(inputs, degree) * outputs as f64 > MAX_PARAMS {
                    return Err(bad(format!(
                        "degree {degree} in {inputs} inputs has too many monomials"
                    )));
                }
                let monomials = monomials(inputs, degree);
                (Structure::Poly { monomials }, vec![f64::from(degree)])
            }
            FaKind::Linear => {
                if !extra.is_empty() {
                    return Err(bad("LINEAR takes no extra parameters".into()));
                }
                (Structure::Linear, Vec::new())
            }
        };
        // Counted in floats, so that absurd sizes are rejected instead of overflowing.
        let (d, k) = (inputs as f64, outputs as f64);
        let size = match &structure {
            Structure::Net { hidden: n } | Structure::Rbf { centres: n } => {
                *n as f64 * (d + 1.0) + k * (*n as f64 + 1.0)
            }
            Structure::Poly { monomials } => monomials.len() as f64 * k,
            Structure::Linear => k * (d + 1.0),
        };
        if size > MAX_PARAMS {
            return Err(bad("too many parameters".into()));
        }
        let model = Model {
            inputs,
            outputs,
            structure,
            scored: inputs - in_dim,
            scored_binary: out_elem.is_integer(),
        };
        Ok(Config {
            kind,
            in_dim,
            in_elem,
            out_dim,
            out_elem,
            extra: resolved,
            model,
        })
    }
}

/// Running, weighted mean and variance of each input (Welford's update), applied as
/// `(x - mean) / sd`. Frozen after [`STANDARDISE_CALLS`] calls; constants for gradients.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub(crate) struct Standardiser {
    pub calls: u64,
    /// Total weight seen (one per call: the input combinations of a call share weight 1).
    pub weight: f64,
    pub mean: Vec<f64>,
    /// Weighted sum of squared deviations from the mean.
    pub m2: Vec<f64>,
}

impl Standardiser {
    pub fn new(inputs: usize) -> Self {
        Standardiser {
            calls: 0,
            weight: 0.0,
            mean: vec![0.0; inputs],
            m2: vec![0.0; inputs],
        }
    }

    pub fn learning(&self) -> bool {
        self.calls < STANDARDISE_CALLS
    }

    pub fn observe(&mut self, x: &[f64], w: f64) {
        if w <= 0.0 {
            return;
        }
        self.weight += w;
        for ((mean, m2), x) in self.mean.iter_mut().zip(&mut self.m2).zip(x) {
            let delta = x - *mean;
            *mean += w / self.weight * delta;
            *m2 += w * delta * (x - *mean);
        }
    }

    /// Per input, the shift and the factor of the standardisation. An input that has not
    /// varied (yet) is only shifted: dividing by a zero deviation would blow it up.
    pub fn transform(&self) -> (Vec<f64>, Vec<f64>) {
        let factor = self
            .m2
            .iter()
            .map(|m2| {
                let var = if self.weight > 0.0 {
                    m2 / self.weight
                } else {
                    0.0
                };
                if var > 1e-12 {
                    1.0 / var.sqrt()
                } else {
                    1.0
                }
            })
            .collect();
        (self.mean.clone(), factor)
    }
}

/// `faset` values, defaults from Table 1.
#[derive(Clone, Debug)]
pub(crate) struct Control {
    pub step_size: f64,
    pub momentum: f64,
    pub init_range: f64,
    pub min_gradient: Option<f64>,
    pub max_gradient: Option<f64>,
    pub learning: bool,
}

impl Default for Control {
    fn default() -> Self {
        Control {
            step_size: 0.01,
            momentum: 0.9,
            init_range: 1.0,
            min_gradient: None,
            max_gradient: None,
            learning: true,
        }
    }
}

pub(crate) struct Approximator {
    pub name: String,
    pub config: Option<Config>,
    pub params: Vec<f64>,
    pub velocity: Vec<f64>,
    pub control: Control,
    pub standardiser: Standardiser,
}

pub(crate) struct Registry {
    pub fas: Vec<Approximator>,
    by_name: HashMap<String, FaId>,
    seed: u64,
    /// Loaded parameters of approximators not configured yet, by name.
    pub pending: HashMap<String, Saved>,
}

thread_local! {
    static REGISTRY: RefCell<Registry> = RefCell::new(Registry {
        fas: Vec::new(),
        by_name: HashMap::new(),
        seed: 0,
        pending: HashMap::new(),
    });
}

/// Runs `f` on this thread's registry. `f` must not call back into the public API.
pub(crate) fn with<R>(f: impl FnOnce(&mut Registry) -> R) -> R {
    REGISTRY.with(|r| f(&mut r.borrow_mut()))
}

impl Registry {
    pub fn get(&self, fa: FaId) -> &Approximator {
        &self.fas[fa.0 as usize]
    }

    pub fn get_mut(&mut self, fa: FaId) -> &mut Approximator {
        &mut self.fas[fa.0 as usize]
    }

    pub fn find(&self, name: &str) -> Option<FaId> {
        self.by_name.get(name).copied()
    }
}

impl Approximator {
    pub fn config(&self) -> Result<&Config, LearnError> {
        self.config
            .as_ref()
            .ok_or_else(|| LearnError::NotConfigured {
                name: self.name.clone(),
            })
    }

    /// Takes over saved parameters after checking they fit this configuration.
    pub fn adopt(&mut self, saved: &Saved) -> Result<(), LearnError> {
        let config = self.config()?;
        let theirs = saved.config()?;
        if theirs != *config {
            return Err(LearnError::Mismatch {
                name: self.name.clone(),
                saved: theirs.to_string(),
                configured: config.to_string(),
            });
        }
        self.params = saved.params.clone();
        self.velocity = vec![0.0; self.params.len()];
        self.standardiser = saved.standardiser.clone();
        Ok(())
    }
}

/// `fa name;`: declares an approximator, or returns the one already declared with that name.
pub fn declare(name: &str) -> FaId {
    with(|r| {
        if let Some(fa) = r.find(name) {
            return fa;
        }
        let fa = FaId(u32::try_from(r.fas.len()).expect("fewer than 2^32 approximators"));
        r.fas.push(Approximator {
            name: name.to_owned(),
            config: None,
            params: Vec::new(),
            velocity: Vec::new(),
            control: Control::default(),
            standardiser: Standardiser::new(0),
        });
        r.by_name.insert(name.to_owned(), fa);
        fa
    })
}

/// The names of every configured approximator.
pub fn approximators() -> Vec<String> {
    with(|r| {
        r.fas
            .iter()
            .filter(|a| a.config.is_some())
            .map(|a| a.name.clone())
            .collect()
    })
}

/// The name `fa` was declared with.
pub fn name(fa: FaId) -> String {
    with(|r| r.get(fa).name.clone())
}

/// Seeds the initial parameters of approximators configured from now on. Each draws from its
/// own stream, derived from the seed and its name, so adding an approximator changes no other
/// one's start. The default seed is 0.
pub fn set_seed(seed: u64) {
    with(|r| r.seed = seed);
}

/// `faconfigure(&fa, kind, in_dim, in_elem, out_dim, out_elem, extra…)`.
///
/// `extra`: NEURONET hidden units (default 5); RADIALBASIS centres (default 10); POLYNOMIAL
/// degree (default 2); LINEAR none. Parameters are drawn at random (see [`set_seed`]) unless
/// parameters for this name were loaded with [`super::load_params`], which must then match the
/// configuration. Configuring again identically keeps the parameters; differently is an error.
pub fn configure(
    fa: FaId,
    kind: FaKind,
    in_dim: usize,
    in_elem: Elem,
    out_dim: usize,
    out_elem: Elem,
    extra: &[f64],
) -> Result<(), LearnError> {
    with(|r| {
        let seed = r.seed;
        let pending = r.pending.get(&r.get(fa).name).cloned();
        let a = r.get_mut(fa);
        let config = Config::new(&a.name, kind, in_dim, in_elem, out_dim, out_elem, extra)?;
        if let Some(existing) = &a.config {
            return if *existing == config {
                Ok(())
            } else {
                Err(LearnError::Reconfigured {
                    name: a.name.clone(),
                })
            };
        }
        let mut rng = ChaCha8Rng::seed_from_u64(stream_seed(seed, &a.name));
        let params = config.model.init(&mut rng, a.control.init_range);
        let inputs = config.in_dim;
        a.velocity = vec![0.0; params.len()];
        a.params = params;
        a.standardiser = Standardiser::new(inputs);
        a.config = Some(config);
        if let Some(saved) = pending {
            if let Err(e) = a.adopt(&saved) {
                a.config = None;
                return Err(e);
            }
            r.pending.remove(&r.get(fa).name.clone());
        }
        Ok(())
    })
}

/// FNV-1a of the name mixed with the seed by SplitMix64's finaliser: stable across platforms
/// and Rust versions, unlike `std`'s hasher.
fn stream_seed(seed: u64, name: &str) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in name.bytes() {
        h = (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3);
    }
    let mut z = h ^ seed.wrapping_mul(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// `faset(&fa, param, value)`. Ranges: step size ≥ 0, momentum in [0, 1), init range ≥ 0,
/// gradient bounds ≥ 0 with min ≤ max; the learning flag is on for any non-zero value.
/// `params_init_range` only affects a later `faconfigure`.
pub fn set(fa: FaId, param: Param, value: f64) -> Result<(), LearnError> {
    let bad = LearnError::BadParam { param, value };
    if !value.is_finite() {
        return Err(bad);
    }
    with(|r| {
        let c = &mut r.get_mut(fa).control;
        match param {
            Param::StepSize if value >= 0.0 => c.step_size = value,
            Param::Momentum if (0.0..1.0).contains(&value) => c.momentum = value,
            Param::ParamsInitRange if value >= 0.0 => c.init_range = value,
            Param::MinGradient if value >= 0.0 && c.max_gradient.is_none_or(|m| value <= m) => {
                c.min_gradient = Some(value);
            }
            Param::MaxGradient if value >= 0.0 && c.min_gradient.is_none_or(|m| m <= value) => {
                c.max_gradient = Some(value);
            }
            Param::LearningFlag => c.learning = value != 0.0,
            _ => return Err(bad),
        }
        Ok(())
    })
}

/// A copy of `fa`'s adjustable parameters (weights and biases; layout in `docs/learning.md`).
pub fn params(fa: FaId) -> Result<Vec<f64>, LearnError> {
    with(|r| {
        let a = r.get(fa);
        a.config()?;
        Ok(a.params.clone())
    })
}

/// Replaces `fa`'s adjustable parameters (momentum restarts from zero).
pub fn set_params(fa: FaId, values: &[f64]) -> Result<(), LearnError> {
    with(|r| {
        let a = r.get_mut(fa);
        a.config()?;
        if values.len() != a.params.len() {
            return Err(LearnError::ParamCount {
                name: a.name.clone(),
                expected: a.params.len(),
                found: values.len(),
            });
        }
        a.params = values.to_vec();
        a.velocity.iter_mut().for_each(|v| *v = 0.0);
        Ok(())
    })
}

/// Fixes the standardisation of `fa`'s inputs to `(x - means[i]) / deviations[i]` and freezes
/// it: for inputs of known range, and for reproducible evaluation.
pub fn set_standardiser(fa: FaId, means: &[f64], deviations: &[f64]) -> Result<(), LearnError> {
    with(|r| {
        let a = r.get_mut(fa);
        let inputs = a.config()?.in_dim;
        for len in [means.len(), deviations.len()] {
            if len != inputs {
                return Err(LearnError::InputDimension {
                    name: a.name.clone(),
                    expected: inputs,
                    found: len,
                });
            }
        }
        if means.iter().chain(deviations).any(|x| !x.is_finite())
            || deviations.iter().any(|d| *d <= 0.0)
        {
            return Err(LearnError::NotFinite);
        }
        a.standardiser = Standardiser {
            calls: STANDARDISE_CALLS,
            weight: 1.0,
            mean: means.to_vec(),
            m2: deviations.iter().map(|d| d * d).collect(),
        };
        Ok(())
    })
}
