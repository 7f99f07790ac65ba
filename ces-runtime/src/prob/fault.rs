//! Runtime faults of probabilistic operations, and the one place where a fault ends the program.

use core::fmt;
use std::sync::atomic::{AtomicBool, Ordering};

use super::resolution::MAX_RESOLUTION;

/// Why a probabilistic operation has no defined result.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Fault {
    NegativeProbability,
    ZeroTotal,
    /// A `probtrunc` bound outside [0, 1].
    ProbabilityRange(f64),
    NoCommonSupport,
    InverseOfZero,
    EmptyResult,
    IndexOutOfRange {
        index: i64,
        len: usize,
    },
    DivisionByZero,
    NotFinite,
    Resolution(i64),
    /// An exact integer distribution (or compound) would need more values than [`MAX_VALUES`].
    TooManyValues,
    /// `UNIFORM1D(lo, hi)` with `lo > hi`.
    EmptyInterval,
    /// `NORMAL1D(mean, variance)` with a negative variance.
    NegativeVariance,
    /// A value does not fit the integer type it is converted to.
    Overflow,
    /// Operands of a compound operation have different dimensions or kinds.
    DimensionMismatch,
    /// `#` of compounds where each is exact in a dimension in which the other is continuous.
    MixedCompoundGrids,
}

/// The most values an exact distribution may hold; beyond it memory, not precision, runs out.
pub const MAX_VALUES: usize = 1 << 24;

/// Exit status of a program stopped by a fault: `EX_SOFTWARE` of BSD's sysexits.h.
pub const FAULT_STATUS: i32 = 70;

impl fmt::Display for Fault {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Fault::NegativeProbability => f.write_str("negative probability in a distribution"),
            Fault::ZeroTotal => f.write_str("the probabilities of a distribution sum to zero"),
            Fault::ProbabilityRange(p) => write!(f, "probability bound {p} is outside [0, 1]"),
            Fault::NoCommonSupport => f.write_str(
                "'#' of distributions that have no value in common (their product is zero everywhere)",
            ),
            Fault::InverseOfZero => {
                f.write_str("inverse() of a distribution that is zero somewhere in its range")
            }
            Fault::EmptyResult => {
                f.write_str("probloop assigned no value to one of its output variables")
            }
            Fault::IndexOutOfRange { index, len } => write!(
                f,
                "probabilistic array index takes the value {index}, outside [0, {len})"
            ),
            Fault::DivisionByZero => {
                f.write_str("division by zero (the divisor has probability at 0)")
            }
            Fault::NotFinite => {
                f.write_str("a distribution would hold an infinite or NaN value (overflow?)")
            }
            Fault::Resolution(n) => write!(
                f,
                "prob_dist_resolution = {n} is outside [1, {MAX_RESOLUTION}]"
            ),
            Fault::TooManyValues => write!(
                f,
                "a distribution would need more than {MAX_VALUES} exact values"
            ),
            Fault::EmptyInterval => {
                f.write_str("UNIFORM1D with a lower bound above its upper bound")
            }
            Fault::NegativeVariance => f.write_str("NORMAL1D with a negative variance"),
            Fault::Overflow => f.write_str("a value is out of range of the integer type"),
            Fault::DimensionMismatch => {
                f.write_str("compound operands have different dimensions or kinds")
            }
            Fault::MixedCompoundGrids => f.write_str(
                "'#' of compounds each exact in a dimension where the other is continuous",
            ),
        }
    }
}

impl std::error::Error for Fault {}

/// Turns a faulting result into a diagnostic at the CES source line, the way generated code
/// handles every probabilistic operation (and every learning one: any error that displays).
pub trait OrFault<T> {
    /// The value, or — on a fault — `{file}:{line}: runtime error: {fault}` on stderr and exit
    /// status [`FAULT_STATUS`] (stdout is flushed first, as C's `exit` does), or a panic with
    /// that message in an embedding ([`set_exit_on_fault`]).
    fn or_fault(self, file: &str, line: u32) -> T;
}

impl<T, E: fmt::Display> OrFault<T> for Result<T, E> {
    fn or_fault(self, file: &str, line: u32) -> T {
        match self {
            Ok(value) => value,
            Err(fault) => fail(file, line, fault),
        }
    }
}

static EXIT_ON_FAULT: AtomicBool = AtomicBool::new(false);

/// Whether a fault ends the process. Generated programs' entry points (`run_main`,
/// `run_robot_main`) say yes, as a C program would exit; in a Rust application that calls
/// generated modules (the default) a fault panics instead, with the same diagnostic as its
/// message, so the application can catch it or let it propagate.
pub fn set_exit_on_fault(exit: bool) {
    EXIT_ON_FAULT.store(exit, Ordering::Relaxed);
}

/// Reports a fault: `{file}:{line}: runtime error: {fault}`, on stderr with exit status
/// [`FAULT_STATUS`], or as a panic (see [`set_exit_on_fault`]).
#[cold]
pub fn fail(file: &str, line: u32, fault: impl fmt::Display) -> ! {
    let diagnostic = format!("{file}:{line}: runtime error: {fault}");
    if !EXIT_ON_FAULT.load(Ordering::Relaxed) {
        panic!("{diagnostic}");
    }
    eprintln!("{diagnostic}");
    crate::libc::exit(FAULT_STATUS)
}
