//! Why a learning operation failed.

use core::fmt;

use super::registry::{Elem, Param};
use crate::prob::Fault;

/// Errors of configuring, evaluating, training and persisting function approximators. Generated
/// code ends the program on one with [`crate::prob::OrFault::or_fault`].
#[derive(Clone, Debug, PartialEq)]
pub enum LearnError {
    /// The approximator is used before `faconfigure`.
    NotConfigured {
        name: String,
    },
    /// `faconfigure` again with a different configuration.
    Reconfigured {
        name: String,
    },
    /// A configuration `faconfigure` cannot build.
    BadConfig {
        name: String,
        reason: String,
    },
    /// A control parameter value outside its range.
    BadParam {
        param: Param,
        value: f64,
    },
    InputDimension {
        name: String,
        expected: usize,
        found: usize,
    },
    /// The input's type does not match the configured input type.
    InputType {
        name: String,
        expected: Elem,
        found: &'static str,
    },
    /// The output was asked for as a type other than the configured output type.
    OutputType {
        name: String,
        configured: Elem,
        out_dim: usize,
        requested: &'static str,
    },
    /// Training target and variable have different dimensions.
    TargetDimension {
        expected: usize,
        found: usize,
    },
    /// So many input combinations or output values that evaluation would not finish.
    TooManyCases {
        name: String,
        cases: f64,
    },
    /// A parameter vector of the wrong length.
    ParamCount {
        name: String,
        expected: usize,
        found: usize,
    },
    /// A gradient or error is infinite or NaN; nothing was changed.
    NotFinite,
    /// The probabilistic computation inside an approximator faulted.
    Distribution(Fault),
    Io {
        path: String,
        message: String,
    },
    /// A parameter file that is not a valid `ces-params` file of a supported version.
    Format {
        path: String,
        reason: String,
    },
    /// Saved parameters whose configuration differs from the approximator's.
    Mismatch {
        name: String,
        saved: String,
        configured: String,
    },
}

impl fmt::Display for LearnError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LearnError::NotConfigured { name } => write!(
                f,
                "function approximator '{name}' is used before faconfigure"
            ),
            LearnError::Reconfigured { name } => write!(
                f,
                "function approximator '{name}' is already configured differently"
            ),
            LearnError::BadConfig { name, reason } => {
                write!(f, "faconfigure of '{name}': {reason}")
            }
            LearnError::BadParam { param, value } => {
                write!(f, "faset {}: value {value} is out of range", param.name())
            }
            LearnError::InputDimension {
                name,
                expected,
                found,
            } => write!(
                f,
                "function approximator '{name}' takes {expected} inputs, given {found}"
            ),
            LearnError::InputType {
                name,
                expected,
                found,
            } => write!(
                f,
                "function approximator '{name}' takes {} inputs, given {found}",
                expected.name()
            ),
            LearnError::OutputType {
                name,
                configured,
                out_dim,
                requested,
            } => write!(
                f,
                "function approximator '{name}' has {out_dim} {} outputs, used as {requested}",
                configured.name()
            ),
            LearnError::TargetDimension { expected, found } => write!(
                f,
                "training target has {found} values for a variable of {expected}"
            ),
            LearnError::TooManyCases { name, cases } => write!(
                f,
                "function approximator '{name}' would be evaluated {cases:.3e} times in one call"
            ),
            LearnError::ParamCount {
                name,
                expected,
                found,
            } => write!(
                f,
                "function approximator '{name}' has {expected} parameters, given {found}"
            ),
            LearnError::NotFinite => f.write_str("training error or gradient is infinite or NaN"),
            LearnError::Distribution(fault) => fault.fmt(f),
            LearnError::Io { path, message } => write!(f, "{path}: {message}"),
            LearnError::Format { path, reason } => {
                write!(f, "{path}: not a valid parameter file: {reason}")
            }
            LearnError::Mismatch {
                name,
                saved,
                configured,
            } => write!(
                f,
                "saved parameters of '{name}' are for {saved}, but it is configured as {configured}"
            ),
        }
    }
}

impl std::error::Error for LearnError {}

impl From<Fault> for LearnError {
    fn from(fault: Fault) -> Self {
        LearnError::Distribution(fault)
    }
}
