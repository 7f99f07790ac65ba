//! A trace of `<-`: per statement run, the trained variable's distribution in each of its
//! dimensions and the target, so that an evaluation can score the whole belief and pictures
//! can show it over time (the paper's Figures 4-6). Off unless [`start_trace`] was called.

use std::cell::RefCell;

use super::dual::Dual;
use crate::prob::{Compound, ProbFloat, ProbInt, Scalar};

/// One `name <- target` as the trace recorded it.
#[derive(Clone, Debug, PartialEq)]
pub struct TraceEntry {
    pub name: String,
    /// Per dimension of the variable, its distribution as `(value, mass)` pairs sorted by
    /// value (a cell's centre for a density); one pair of mass 1 for a plain number.
    pub marginals: Vec<Vec<(f64, f64)>>,
    /// Per dimension, the target's (expected) value; empty when it had no label
    /// ([`trace_unlabelled`]).
    pub target: Vec<f64>,
}

/// Called with each entry once it is recorded; it may end the run by unwinding.
pub type TraceHook = Box<dyn FnMut(&TraceEntry)>;

thread_local! {
    static TRACE: RefCell<Option<Vec<TraceEntry>>> = const { RefCell::new(None) };
    static HOOK: RefCell<Option<TraceHook>> = const { RefCell::new(None) };
}

/// Starts recording every `<-` on this thread, forgetting any earlier trace; `hook` sees each
/// entry as it is recorded.
pub fn start_trace(hook: Option<TraceHook>) {
    TRACE.set(Some(Vec::new()));
    HOOK.set(hook);
}

/// Stops tracing and returns what was recorded (nothing if tracing was off).
pub fn take_trace() -> Vec<TraceEntry> {
    HOOK.set(None);
    TRACE.take().unwrap_or_default()
}

/// What the trace can see of a trained variable or a target.
pub trait Trace {
    /// Per dimension, the distribution as `(value, mass)` pairs sorted by value.
    fn marginals(&self) -> Vec<Vec<(f64, f64)>>;
}

impl Trace for f64 {
    fn marginals(&self) -> Vec<Vec<(f64, f64)>> {
        vec![vec![(*self, 1.0)]]
    }
}

impl Trace for i64 {
    fn marginals(&self) -> Vec<Vec<(f64, f64)>> {
        vec![vec![(*self as f64, 1.0)]]
    }
}

impl Trace for Dual {
    fn marginals(&self) -> Vec<Vec<(f64, f64)>> {
        vec![vec![(self.value(), 1.0)]]
    }
}

impl<T: Trace> Trace for [T] {
    fn marginals(&self) -> Vec<Vec<(f64, f64)>> {
        self.iter().flat_map(Trace::marginals).collect()
    }
}

impl<S: Scalar> Trace for ProbFloat<S> {
    fn marginals(&self) -> Vec<Vec<(f64, f64)>> {
        vec![self
            .support()
            .iter()
            .map(|(v, m)| (*v, m.value()))
            .collect()]
    }
}

impl<S: Scalar> Trace for ProbInt<S> {
    fn marginals(&self) -> Vec<Vec<(f64, f64)>> {
        vec![self
            .support()
            .iter()
            .map(|(v, m)| (*v as f64, m.value()))
            .collect()]
    }
}

impl<S: Scalar> Trace for Compound<S> {
    /// From the plain masses: [`Compound::marginal`] would sum the duals' gradients too.
    fn marginals(&self) -> Vec<Vec<(f64, f64)>> {
        (0..self.dims())
            .map(|d| {
                let mut pairs: Vec<(f64, f64)> =
                    self.iter().map(|(p, m)| (p[d], m.value())).collect();
                pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
                let mut merged: Vec<(f64, f64)> = Vec::with_capacity(pairs.len());
                for (v, m) in pairs {
                    match merged.last_mut() {
                        Some(last) if last.0 == v => last.1 += m,
                        _ => merged.push((v, m)),
                    }
                }
                merged
            })
            .collect()
    }
}

/// The expected value of one dimension (NaN without mass).
fn expected(pairs: &[(f64, f64)]) -> f64 {
    let total: f64 = pairs.iter().map(|(_, m)| m).sum();
    pairs.iter().map(|(v, m)| v * m).sum::<f64>() / total
}

/// Records `name <- target` if tracing is on, then runs the hook.
pub(super) fn record<Y: Trace + ?Sized, T: Trace + ?Sized>(name: &str, y: &Y, target: &T) {
    push(name, y, || {
        target.marginals().iter().map(|d| expected(d)).collect()
    });
}

/// `name <- target` where the target had no label this frame (generated code calls this
/// instead of training): traced with an empty target.
pub fn trace_unlabelled<Y: Trace + ?Sized>(name: &str, y: &Y) {
    push(name, y, Vec::new);
}

/// Every `<-` passes here: with tracing off it does nothing, not even compute the target.
fn push<Y: Trace + ?Sized>(name: &str, y: &Y, target: impl FnOnce() -> Vec<f64>) {
    let entry = TRACE.with_borrow_mut(|trace| {
        let trace = trace.as_mut()?;
        trace.push(TraceEntry {
            name: name.to_string(),
            marginals: y.marginals(),
            target: target(),
        });
        // Only a hook needs a copy of the entry.
        let hooked = HOOK.with_borrow(Option::is_some);
        trace.last().filter(|_| hooked).cloned()
    });
    let Some(entry) = entry else { return };
    // Out of its slot while it runs: a hook that unwinds leaves no borrow behind.
    if let Some(mut hook) = HOOK.take() {
        hook(&entry);
        HOOK.set(Some(hook));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::learn::train_named;
    use crate::prob::DimKind;

    #[test]
    fn records_each_assignment_with_its_marginals_and_target() {
        start_trace(None);
        let pose = Compound::<Dual>::uniform(
            &[DimKind::Float, DimKind::Float],
            &[(0.0, 2.0), (10.0, 20.0)],
        )
        .unwrap();
        train_named("pose", &pose, &[1.0, 15.0][..]).unwrap();
        train_named("x", &Dual::constant(3.0), &4.0).unwrap();
        let trace = take_trace();
        assert_eq!(trace.len(), 2);
        assert_eq!(trace[0].name, "pose");
        assert_eq!(trace[0].target, vec![1.0, 15.0]);
        let x = &trace[0].marginals[0];
        assert!(x.windows(2).all(|w| w[0].0 < w[1].0), "sorted, merged");
        let mass: f64 = x.iter().map(|(_, m)| m).sum();
        assert!((mass - 1.0).abs() < 1e-12);
        assert!((expected(x) - 1.0).abs() < 1e-9, "uniform on [0, 2]");
        assert_eq!(trace[1].marginals, vec![vec![(3.0, 1.0)]]);
        assert!(take_trace().is_empty(), "tracing stopped");
    }

    #[test]
    fn off_unless_started_and_the_hook_sees_every_entry() {
        train_named("x", &Dual::constant(3.0), &4.0).unwrap();
        assert!(take_trace().is_empty());
        let seen = std::rc::Rc::new(std::cell::Cell::new(0));
        let counter = seen.clone();
        start_trace(Some(Box::new(move |e| {
            assert_eq!(e.target, vec![4.0]);
            counter.set(counter.get() + 1);
        })));
        for _ in 0..3 {
            train_named("x", &Dual::constant(3.0), &4.0).unwrap();
        }
        assert_eq!(seen.get(), 3);
        assert_eq!(take_trace().len(), 3);
    }

    #[test]
    fn unlabelled_frames_are_traced_without_a_target() {
        start_trace(None);
        trace_unlabelled("x", &Dual::constant(2.0));
        let trace = take_trace();
        assert_eq!(trace.len(), 1);
        assert_eq!(trace[0].marginals, vec![vec![(2.0, 1.0)]]);
        assert!(trace[0].target.is_empty());
    }
}
