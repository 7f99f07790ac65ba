//! cesc, the CES compiler: C for Embedded Systems, compiled to Rust.
//!
//! Data flows one way: source → tokens ([`syntax::lexer`]) → preprocessed tokens
//! ([`syntax::preprocess`]) → AST ([`syntax::parser`]) → checked program ([`sema`]) → Rust
//! ([`codegen`]).

pub mod build;
pub mod codegen;
pub mod cost;
pub mod diagnostic;
pub mod driver;
pub mod explain;
pub mod runner;
pub mod sema;
pub mod source;
pub mod syntax;
