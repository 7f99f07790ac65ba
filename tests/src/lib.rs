//! Shared machinery of the workspace-level test suites: compiling C with gcc and with cesc, and
//! running both.

pub mod batch;
pub mod randprob;
pub mod randprog;
