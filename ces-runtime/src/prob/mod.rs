//! Probability distributions for CES's probabilistic types (paper Section 2): `probint` and
//! friends ([`ProbInt`], exact), `probfloat` ([`ProbFloat`], exact atoms or a piecewise-constant
//! density), compounds ([`Compound`]), the probloop accumulators, mixtures and the Bayes
//! operator. Every operation keeps its result normalised, non-negative and finite, or returns
//! a [`Fault`]; generated code ends the program on one with [`OrFault::or_fault`].
//! `docs/distributions.md` describes the representation and its accuracy.

mod accum;
mod arith;
mod atoms;
mod compare;
mod compound;
mod continuous;
mod convolve;
mod discrete;
mod display;
mod fault;
mod grid;
mod mixture;
mod resolution;
mod scalar;
mod shapes;

pub use accum::{CompoundAccum, ConstAccum, FloatAccum, IntAccum};
pub use compare::Cmp;
pub use compound::{Compound, DimKind, Marginal};
pub use continuous::ProbFloat;
pub use discrete::ProbInt;
pub use fault::{fail, set_exit_on_fault, Fault, OrFault, FAULT_STATUS, MAX_VALUES};
pub use mixture::{mixture, Mixable};
pub use resolution::{
    atom_limit, cell_limit, resolution, set_resolution, COMPOUND_BUDGET, DEFAULT_RESOLUTION,
    MAX_RESOLUTION,
};
pub use scalar::{direct_convolve, Scalar};
