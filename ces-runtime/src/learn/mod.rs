//! Learning (paper Section 3): function approximators whose parameters are trained by gradient
//! descent through the program.
//!
//! Credit assignment is forward mode: every number that can depend on a parameter is a
//! [`Dual`], carrying its derivatives with respect to the parameters of each approximator it
//! depends on. Distributions over [`Dual`] masses (`ProbFloat<Dual>`, …) make every
//! probabilistic operation differentiable, which is what lets CES learn through branches
//! (eqs. 28-29). An approximator call ([`eval_floats`] and friends) starts gradients; the
//! training operator `y <- target` ([`train_to`]) turns an error metric of eq. (26) into one
//! gradient step. `docs/learning.md` describes the design.

mod dual;
mod error;
mod eval;
mod models;
mod persist;
mod registry;
mod trace;
mod train;

pub use dual::Dual;
pub use error::LearnError;
pub use eval::{eval_compound, eval_floats, eval_prob_float, eval_prob_int, FaInput};
pub use persist::{load_params, restore, save_params, snapshot, Snapshot};
pub use registry::{
    approximators, configure, declare, name, params, set, set_params, set_seed, set_standardiser,
    Elem, FaId, FaKind, Param, DEFAULT_CENTRES, DEFAULT_DEGREE, DEFAULT_HIDDEN, STANDARDISE_CALLS,
};
pub use trace::{start_trace, take_trace, trace_unlabelled, Trace, TraceEntry, TraceHook};
pub use train::{
    record_estimates, set_credit, set_frozen, take_error_stats, take_estimates, teachers, train,
    train_named, train_to, Credit, ErrorStats, Estimate, Point, Trainable,
};
