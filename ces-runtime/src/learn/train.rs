//! The training operator `y <- target` (paper 3.2): the error metrics of eq. (26) and the
//! gradient step on every approximator the error depends on.

use super::dual::Dual;
use super::error::LearnError;
use super::registry;
use super::trace::Trace;
use crate::prob::{Compound, ProbFloat, ProbInt, Scalar};

/// A variable that can be trained towards a target of type `Target`. The error is the squared
/// deviation of eq. (26), integrated over the variable's and the target's distributions where
/// they are probabilistic. Targets are constants: their gradients are ignored.
pub trait Trainable<Target: ?Sized> {
    fn error(&self, target: &Target) -> Result<Dual, LearnError>;
}

/// `y <- target`: the error of `y`, then one [`train`] step on it.
pub fn train_to<Y, T>(y: &Y, target: &T) -> Result<(), LearnError>
where
    Y: Trainable<T> + ?Sized,
    T: ?Sized,
{
    train(&y.error(target)?)
}

/// How one trained variable fared: the errors of its `<-` statements since the statistics
/// were last taken.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ErrorStats {
    pub count: u64,
    pub sum: f64,
}

impl ErrorStats {
    pub fn mean(&self) -> Option<f64> {
        (self.count > 0).then(|| self.sum / self.count as f64)
    }

    /// Adds another run's statistics to these.
    pub fn absorb(&mut self, other: ErrorStats) {
        self.count += other.count;
        self.sum += other.sum;
    }
}

/// Which approximators a `name <- target` statement may change.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Credit {
    /// Every approximator its error depends on: the language's `<-`.
    #[default]
    All,
    /// Only the approximators whose teacher it is: an approximator is taught by the first
    /// trained variable whose error depended on it (the first `<-` to step it). This is how
    /// the paper taught its mail robot, in the order it wrote the program: the corridor angle
    /// first (Section 4.1), then x and y on top of a trained heading (4.3). With `All` the
    /// error of y, in cm², would also retrain the heading network through θ.
    FirstTeacher,
}

thread_local! {
    /// Evaluation: `<-` measures its error but takes no step.
    static FROZEN: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
    static CREDIT: std::cell::Cell<Credit> = const { std::cell::Cell::new(Credit::All) };
    /// Under `Credit::FirstTeacher`: approximator name -> the variable teaching it.
    static TEACHERS: std::cell::RefCell<std::collections::BTreeMap<String, String>> =
        Default::default();
    static ERRORS: std::cell::RefCell<std::collections::BTreeMap<String, ErrorStats>> =
        Default::default();
    static ESTIMATES: std::cell::RefCell<
        Option<std::collections::BTreeMap<String, Vec<Estimate>>>,
    > = const { std::cell::RefCell::new(None) };
}

/// Freezes (or thaws) every approximator: a training workflow evaluates on validation data
/// with the program unchanged.
pub fn set_frozen(frozen: bool) {
    FROZEN.set(frozen);
}

/// Sets how `<-` statements share the approximators (for a training workflow); forgets the
/// teachers found so far.
pub fn set_credit(credit: Credit) {
    CREDIT.set(credit);
    TEACHERS.take();
}

/// Under [`Credit::FirstTeacher`], the approximators taught so far with their teachers.
pub fn teachers() -> std::collections::BTreeMap<String, String> {
    TEACHERS.with_borrow(|t| t.clone())
}

/// The error statistics of every trained variable, by name, since the last call.
pub fn take_error_stats() -> std::collections::BTreeMap<String, ErrorStats> {
    ERRORS.take()
}

pub(crate) fn frozen() -> bool {
    FROZEN.get()
}

/// One `name <- target` as recorded by [`record_estimates`]: the variable's expected value
/// and the target's, in the order the statements ran.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Estimate {
    pub estimate: f64,
    pub target: f64,
}

/// Starts (or stops) recording every `<-`'s [`Estimate`] by variable name, for evaluations
/// that need more than the mean error (a heading error in degrees, a classification rate).
/// Starting discards what was recorded.
pub fn record_estimates(on: bool) {
    ESTIMATES.set(on.then(Default::default));
}

/// What was recorded since [`record_estimates`] was started (or last taken); recording goes on.
pub fn take_estimates() -> std::collections::BTreeMap<String, Vec<Estimate>> {
    ESTIMATES.with_borrow_mut(|e| e.as_mut().map(std::mem::take).unwrap_or_default())
}

/// The expected value of a trained variable or of a target, where it is one number.
pub trait Point {
    fn point(&self) -> Option<f64>;
}

impl Point for f64 {
    fn point(&self) -> Option<f64> {
        Some(*self)
    }
}

impl Point for i64 {
    fn point(&self) -> Option<f64> {
        Some(*self as f64)
    }
}

impl Point for Dual {
    fn point(&self) -> Option<f64> {
        Some(self.value())
    }
}

impl<S: Scalar> Point for ProbFloat<S> {
    fn point(&self) -> Option<f64> {
        Some(self.mean().value())
    }
}

impl<S: Scalar> Point for ProbInt<S> {
    fn point(&self) -> Option<f64> {
        Some(self.mean().value())
    }
}

impl<T> Point for [T] {
    fn point(&self) -> Option<f64> {
        None
    }
}

impl<S: Scalar> Point for Compound<S> {
    fn point(&self) -> Option<f64> {
        None
    }
}

/// `name <- target` as generated code writes it: [`train_to`], with the error recorded under
/// the variable's name, and no step while frozen.
pub fn train_named<Y, T>(name: &str, y: &Y, target: &T) -> Result<(), LearnError>
where
    Y: Trainable<T> + Point + Trace + ?Sized,
    T: Point + Trace + ?Sized,
{
    let error = y.error(target)?;
    super::trace::record(name, y, target);
    ERRORS.with_borrow_mut(|e| {
        let stats = e.entry(name.to_string()).or_default();
        stats.count += 1;
        stats.sum += error.value();
    });
    ESTIMATES.with_borrow_mut(|e| {
        if let (Some(e), Some(estimate), Some(target)) = (e, y.point(), target.point()) {
            let list = e.entry(name.to_string()).or_default();
            list.push(Estimate { estimate, target });
        }
    });
    if FROZEN.get() {
        return Ok(());
    }
    step(&error, Some(name))
}

/// Σ coefficient·mass: an expectation over a distribution whose masses carry the gradients.
fn expectation<'a>(terms: impl Iterator<Item = (f64, &'a Dual)>) -> Dual {
    let mut total = Dual::constant(0.0);
    for (c, m) in terms {
        total.add_scaled(c, m);
    }
    total
}

/// `E[x]` and `E[x²]` of a constant distribution given as (value, mass) pairs whose entries
/// are cells of `width` (0 for atoms, whose spread within the cell is then nothing).
fn moments<S: Scalar>(support: impl Iterator<Item = (f64, S)>, width: f64) -> (f64, f64) {
    let (mut m1, mut m2) = (0.0, 0.0);
    for (v, m) in support {
        let m = m.value();
        m1 += m * v;
        m2 += m * (v * v + width * width / 12.0);
    }
    (m1, m2)
}

/// `E[(y - x)²]` for a distribution `y` (cells of `width`) and a constant target with moments
/// `(t1, t2)`: per cell `(c² + w²/12) - 2c·t1 + t2`.
fn against_moments<'a>(
    y: impl Iterator<Item = (f64, &'a Dual)>,
    width: f64,
    (t1, t2): (f64, f64),
) -> Dual {
    let spread = width * width / 12.0;
    expectation(y.map(|(c, m)| (c * c + spread - 2.0 * c * t1 + t2, m)))
}

fn squared(y: &Dual, t: f64) -> Dual {
    let d = y.clone() - t;
    d.clone() * d
}

impl Trainable<f64> for Dual {
    fn error(&self, target: &f64) -> Result<Dual, LearnError> {
        Ok(squared(self, *target))
    }
}

impl Trainable<Dual> for Dual {
    fn error(&self, target: &Dual) -> Result<Dual, LearnError> {
        Ok(squared(self, target.value()))
    }
}

fn check_len(expected: usize, found: usize) -> Result<(), LearnError> {
    if expected == found {
        Ok(())
    } else {
        Err(LearnError::TargetDimension { expected, found })
    }
}

impl Trainable<[f64]> for [Dual] {
    fn error(&self, target: &[f64]) -> Result<Dual, LearnError> {
        check_len(self.len(), target.len())?;
        Ok(self
            .iter()
            .zip(target)
            .fold(Dual::constant(0.0), |acc, (y, t)| acc + squared(y, *t)))
    }
}

impl Trainable<[Dual]> for [Dual] {
    fn error(&self, target: &[Dual]) -> Result<Dual, LearnError> {
        let target: Vec<f64> = target.iter().map(Dual::value).collect();
        self.error(target.as_slice())
    }
}

/// A conventional variable against a probabilistic target: `∫ (y - x)² Pr(x) dx`.
impl<S: Scalar> Trainable<ProbFloat<S>> for Dual {
    fn error(&self, target: &ProbFloat<S>) -> Result<Dual, LearnError> {
        let (t1, t2) = moments(target.support().iter().cloned(), target.cell_width());
        Ok(squared(self, t1) + (t2 - t1 * t1))
    }
}

impl<S: Scalar> Trainable<ProbInt<S>> for Dual {
    fn error(&self, target: &ProbInt<S>) -> Result<Dual, LearnError> {
        let (t1, t2) = moments(
            target.support().iter().map(|(v, m)| (*v as f64, m.clone())),
            0.0,
        );
        Ok(squared(self, t1) + (t2 - t1 * t1))
    }
}

/// A distribution against a value: `∫ (y - x)² Pr(y) dy`, exact per cell of a density.
impl Trainable<f64> for ProbFloat<Dual> {
    fn error(&self, target: &f64) -> Result<Dual, LearnError> {
        let support = self.support().iter().map(|(c, m)| (*c, m));
        Ok(against_moments(
            support,
            self.cell_width(),
            (*target, target * target),
        ))
    }
}

impl Trainable<Dual> for ProbFloat<Dual> {
    fn error(&self, target: &Dual) -> Result<Dual, LearnError> {
        self.error(&target.value())
    }
}

/// Two distributions: `∫∫ (y - x)² Pr(x) Pr(y) dx dy`.
impl<S: Scalar> Trainable<ProbFloat<S>> for ProbFloat<Dual> {
    fn error(&self, target: &ProbFloat<S>) -> Result<Dual, LearnError> {
        let t = moments(target.support().iter().cloned(), target.cell_width());
        let support = self.support().iter().map(|(c, m)| (*c, m));
        Ok(against_moments(support, self.cell_width(), t))
    }
}

impl Trainable<f64> for ProbInt<Dual> {
    fn error(&self, target: &f64) -> Result<Dual, LearnError> {
        let support = self.support().iter().map(|(v, m)| (*v as f64, m));
        Ok(against_moments(support, 0.0, (*target, target * target)))
    }
}

impl Trainable<i64> for ProbInt<Dual> {
    fn error(&self, target: &i64) -> Result<Dual, LearnError> {
        self.error(&(*target as f64))
    }
}

impl Trainable<Dual> for ProbInt<Dual> {
    fn error(&self, target: &Dual) -> Result<Dual, LearnError> {
        self.error(&target.value())
    }
}

impl<S: Scalar> Trainable<ProbInt<S>> for ProbInt<Dual> {
    fn error(&self, target: &ProbInt<S>) -> Result<Dual, LearnError> {
        let t = moments(
            target.support().iter().map(|(v, m)| (*v as f64, m.clone())),
            0.0,
        );
        let support = self.support().iter().map(|(v, m)| (*v as f64, m));
        Ok(against_moments(support, 0.0, t))
    }
}

/// A compound against one value per field: the errors of eq. (26) summed over the fields.
impl Trainable<[f64]> for Compound<Dual> {
    fn error(&self, target: &[f64]) -> Result<Dual, LearnError> {
        check_len(self.dims(), target.len())?;
        let widths = self.cell_widths();
        Ok(expectation(self.iter().map(|(p, m)| {
            let e: f64 = p
                .iter()
                .zip(target)
                .zip(widths)
                .map(|((x, t), w)| (x - t) * (x - t) + w * w / 12.0)
                .sum();
            (e, m)
        })))
    }
}

/// One gradient step for every approximator `error` depends on whose `learning_flag` is set:
/// the gradient clipped to the bounds, then `v = momentum·v - step_size·g; params += v`.
///
/// Bounds act on the Euclidean norm of the approximator's whole gradient: above
/// `max_gradient` it is scaled down to it, a non-zero gradient below `min_gradient` is scaled
/// up to it (so plateaus are still left at a minimum speed). A non-finite error or gradient
/// changes nothing and is reported.
pub fn train(error: &Dual) -> Result<(), LearnError> {
    step(error, None)
}

/// [`train`] for the `<-` of variable `teacher`, which under [`Credit::FirstTeacher`] steps
/// only the approximators it teaches.
fn step(error: &Dual, teacher: Option<&str>) -> Result<(), LearnError> {
    if !error.is_finite() {
        return Err(LearnError::NotFinite);
    }
    let first_teacher = CREDIT.get() == Credit::FirstTeacher;
    registry::with(|r| {
        for (fa, g) in error.partials() {
            let a = r.get_mut(*fa);
            let c = &a.control;
            if !c.learning {
                continue;
            }
            if let (true, Some(teacher)) = (first_teacher, teacher) {
                let taught_by_this = TEACHERS.with_borrow_mut(|t| match t.get(&a.name) {
                    Some(taught_by) => taught_by == teacher,
                    None => {
                        t.insert(a.name.clone(), teacher.to_string());
                        true
                    }
                });
                if !taught_by_this {
                    continue;
                }
            }
            let norm = g.iter().map(|x| x * x).sum::<f64>().sqrt();
            let scale = match (c.min_gradient, c.max_gradient) {
                (_, Some(max)) if norm > max => max / norm,
                (Some(min), _) if norm > 0.0 && norm < min => min / norm,
                _ => 1.0,
            };
            let (momentum, step) = (c.momentum, c.step_size);
            for ((p, v), g) in a.params.iter_mut().zip(&mut a.velocity).zip(g) {
                *v = momentum * *v - step * scale * g;
                *p += *v;
            }
        }
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn absorbed_statistics_weigh_each_error_once() {
        // One log with three errors of 1, another with one of 5: the mean is 2, not 5 or 3.
        let mut pooled = ErrorStats { count: 3, sum: 3.0 };
        pooled.absorb(ErrorStats { count: 1, sum: 5.0 });
        assert_eq!(pooled.mean(), Some(2.0));
        let mut empty = ErrorStats::default();
        empty.absorb(ErrorStats::default());
        assert_eq!(empty.mean(), None);
    }

    #[test]
    fn estimates_are_recorded_only_while_asked_for() {
        let y =
            ProbFloat::<Dual>::from_atoms(vec![(1.0, Dual::from(0.25)), (3.0, Dual::from(0.75))])
                .unwrap();
        set_frozen(true);
        train_named("y", &y, &2.0).unwrap();
        record_estimates(true);
        train_named("y", &y, &2.0).unwrap();
        train_named("k", &Dual::from(4.0), &5.0).unwrap();
        let got = take_estimates();
        assert_eq!(
            got["y"],
            vec![Estimate {
                estimate: 2.5,
                target: 2.0
            }]
        );
        assert_eq!(
            got["k"],
            vec![Estimate {
                estimate: 4.0,
                target: 5.0
            }]
        );
        assert!(take_estimates().is_empty(), "taken");
        record_estimates(false);
        train_named("y", &y, &2.0).unwrap();
        assert!(take_estimates().is_empty());
        set_frozen(false);
        take_error_stats();
    }
}
