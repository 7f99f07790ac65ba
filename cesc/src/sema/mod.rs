//! Semantic analysis: resolves names, computes C's types and conversions, and lowers the AST to the
//! checked program ([`ir`]) in which every conversion is explicit. Codegen reads only that.

pub mod check;
pub mod grad;
pub mod hoist;
pub mod ir;
pub mod lint;
pub mod trained;
pub mod types;

pub use check::check;
