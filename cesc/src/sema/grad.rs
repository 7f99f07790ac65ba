//! Which values carry gradients (paper Section 3.2), decided after checking.
//!
//! In a program with approximators every distribution's masses carry gradients (the runtime
//! computes them at no cost where nothing depends on an approximator). A conventional `float`
//! or `double` local carries one — its type becomes [`Type::Grad`] — when some assignment gives it
//! a value that depends differentiably on an approximator: an approximator's float output, a
//! `mean`, `variance` or `prob` of a distribution, or arithmetic and math functions on such
//! values. Comparisons, casts to integers, `ml`/`median` and conventional control flow are not
//! differentiable (eq. 27); where a gradient-carrying value meets a place that cannot hold one
//! (a global, a struct field, a function argument) it is converted to its plain value.
//!
//! The pass also finds `<-` statements whose target depends on no approximator, or only through
//! code that is not differentiable, and warns about them: no learning happens there.

use super::ir::*;
use super::types::Type;
use crate::diagnostic::Diagnostic;

/// Math functions of the C library that carry gradients through their arguments (pure
/// functions of them).
pub(super) const DIFFERENTIABLE_MATH: &[&str] = &[
    "sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh", "exp", "log",
    "log10", "sqrt", "pow", "fabs", "floor", "ceil", "fmod",
];

/// Marks the program as learning (if it declares an approximator), retypes its
/// gradient-carrying locals, and returns the warnings about `<-` without effect.
pub fn differentiate(program: &mut Program) -> Vec<Diagnostic> {
    let declares_fa = program.globals.iter().any(|g| g.ty == Type::Fa)
        || program
            .functions
            .iter()
            .any(|f| f.locals.iter().any(|l| l.ty == Type::Fa));
    if !declares_fa {
        let no_deps = Deps {
            diff: Vec::new(),
            taint: Vec::new(),
            math: &[],
            changed: false,
        };
        let mut warnings = Vec::new();
        for body in program.functions.iter().filter_map(|f| f.body.as_ref()) {
            warn_untrained(&body.stmts, &no_deps, &mut warnings);
        }
        return warnings;
    }
    program.learning = true;
    let math: Vec<bool> = program
        .functions
        .iter()
        .map(|f| f.is_system && DIFFERENTIABLE_MATH.contains(&f.name.as_str()))
        .collect();
    let params: Vec<Vec<Type>> = program
        .functions
        .iter()
        .map(|f| {
            f.params
                .iter()
                .map(|p| f.locals[p.0 as usize].ty.clone())
                .collect()
        })
        .collect();
    let mut warnings = Vec::new();
    for f in &mut program.functions {
        let Some(body) = &mut f.body else { continue };
        let mut deps = Deps {
            diff: vec![false; f.locals.len()],
            taint: vec![false; f.locals.len()],
            math: &math,
            changed: true,
        };
        while deps.changed {
            deps.changed = false;
            deps.stmts(&body.stmts, false);
        }
        for (i, local) in f.locals.iter_mut().enumerate() {
            if deps.diff[i] && !f.params.contains(&LocalId(i as u32)) {
                local.ty = with_grad(&local.ty);
            }
        }
        let fix = Fixer {
            locals: &f.locals,
            math: &math,
            params: &params,
            ret: f.ret.clone(),
        };
        fix.stmts(&mut body.stmts);
        warn_untrained(&body.stmts, &deps, &mut warnings);
    }
    warnings
}

/// The local's type with its floating-point scalars carrying gradients.
fn with_grad(ty: &Type) -> Type {
    match ty {
        Type::Float | Type::Double => Type::Grad,
        Type::Array(e, n) if e.is_floating() => Type::Array(Box::new(Type::Grad), *n),
        t => t.clone(),
    }
}

/// The local a place belongs to; `None` for a global or memory behind a pointer.
pub(super) fn root_local(place: &Expr) -> Option<LocalId> {
    match &place.kind {
        ExprKind::Local(id) => Some(*id),
        ExprKind::Index(base, _) | ExprKind::Member(base, _) | ExprKind::Marginal(base, _) => {
            root_local(base)
        }
        _ => None,
    }
}

/// Per local: depends differentiably on an approximator (`diff`), or at all (`taint`).
struct Deps<'a> {
    diff: Vec<bool>,
    taint: Vec<bool>,
    math: &'a [bool],
    changed: bool,
}

#[derive(Clone, Copy, Default)]
struct Dep {
    diff: bool,
    taint: bool,
}

impl Dep {
    fn or(self, o: Dep) -> Dep {
        Dep {
            diff: self.diff || o.diff,
            taint: self.taint || o.taint,
        }
    }

    /// Depends, but not differentiably.
    fn blocked(self) -> Dep {
        Dep {
            diff: false,
            taint: self.taint,
        }
    }
}

impl Deps<'_> {
    fn mark(&mut self, place: &Expr, dep: Dep) {
        if let Some(id) = root_local(place) {
            self.mark_local(id, dep);
        }
    }

    fn mark_local(&mut self, id: LocalId, dep: Dep) {
        let i = id.0 as usize;
        if dep.diff && !self.diff[i] {
            self.diff[i] = true;
            self.changed = true;
        }
        if dep.taint && !self.taint[i] {
            self.taint[i] = true;
            self.changed = true;
        }
    }

    fn stmts(&mut self, stmts: &[Stmt], control: bool) {
        for s in stmts {
            self.stmt(s, control);
        }
    }

    fn stmt(&mut self, s: &Stmt, control: bool) {
        let ctl = Dep {
            diff: false,
            taint: control,
        };
        match &s.kind {
            StmtKind::Let(id, init) => {
                let dep = self.init(init, control).or(ctl);
                self.mark_local(*id, dep);
            }
            StmtKind::Expr(e) | StmtKind::Return(Some(e)) => {
                self.expr(e, control);
            }
            StmtKind::Train(a, b) => {
                self.expr(a, control);
                self.expr(b, control);
            }
            StmtKind::Block(b) => self.stmts(&b.stmts, control),
            StmtKind::If(c, then, otherwise) => {
                let inner = control || self.expr(c, control).taint;
                self.stmts(&then.stmts, inner);
                if let Some(b) = otherwise {
                    self.stmts(&b.stmts, inner);
                }
            }
            StmtKind::Loop(l) => {
                let cond = l.cond.as_ref().is_some_and(|c| self.expr(c, control).taint);
                let inner = control || cond;
                self.stmts(&l.body.stmts, inner);
                if let Some(step) = &l.step {
                    self.expr(step, inner);
                }
            }
            StmtKind::Switch(sw) => {
                let inner = control || self.expr(&sw.scrutinee, control).taint;
                self.stmts(&sw.decls, inner);
                for arm in &sw.arms {
                    self.stmts(&arm.body, inner);
                }
            }
            StmtKind::ProbLoop(l) => {
                // The outputs' masses are sums of products of the inputs' masses, those of
                // nested probloops included (their weights multiply this loop's).
                let mut ins: Vec<Expr> = l.ins.iter().map(|b| b.place.clone()).collect();
                walk_probloops(&l.body.stmts, &mut |inner| {
                    ins.extend(inner.ins.iter().map(|b| b.place.clone()));
                });
                let mut dep = ctl;
                for place in &ins {
                    dep = dep.or(self.expr(place, control));
                }
                self.stmts(&l.body.stmts, control);
                for b in &l.outs {
                    self.mark(&b.place, dep);
                }
            }
            StmtKind::Break | StmtKind::Continue | StmtKind::Return(None) => {}
        }
    }

    fn init(&mut self, init: &Init, control: bool) -> Dep {
        match init {
            Init::Expr(e) => self.expr(e, control),
            Init::List(items) => items
                .iter()
                .fold(Dep::default(), |d, i| d.or(self.init(i, control))),
            Init::Zero | Init::Str(_) => Dep::default(),
        }
    }

    /// What the value of `e` depends on; assignments inside it are recorded.
    fn expr(&mut self, e: &Expr, control: bool) -> Dep {
        use ExprKind::*;
        let ctl = Dep {
            diff: false,
            taint: control,
        };
        let children: Vec<Dep> = e
            .children()
            .into_iter()
            .map(|c| self.expr(c, control))
            .collect();
        let any = children.iter().fold(Dep::default(), |d, c| d.or(*c));
        let dep = match &e.kind {
            FaCall(..) => Dep {
                diff: true,
                taint: true,
            },
            Local(id) => Dep {
                diff: self.diff[id.0 as usize],
                taint: self.taint[id.0 as usize],
            },
            Assign(place, _) => {
                self.mark(place, children[1].or(ctl));
                children[1]
            }
            CompoundAssign(_, place, _, _) | SetMarginal(place, _, _) => {
                self.mark(place, any.or(ctl));
                any
            }
            IncDec { place, .. } => {
                self.mark(place, any.or(ctl));
                any
            }
            Binary(op, ..) if !is_arithmetic(*op) => any.blocked(),
            Logical(..) | Unary(UnOp::Not | UnOp::BitNot, _) => any.blocked(),
            ProbStat(Stat::MaxLikelihood | Stat::Median, _) => any.blocked(),
            ProbConst(_) => any.blocked(),
            Call(f, _) if !self.math[f.0 as usize] => any.blocked(),
            Conditional(..) => children[1].or(children[2]).or(children[0].blocked()),
            Comma(..) => children[1].or(children[0].blocked()),
            Index(..) => children[0].or(children[1].blocked()),
            _ => any,
        };
        // Integer results carry no gradient, whatever they were computed from.
        if e.ty.is_integer() || matches!(e.ty, Type::Pointer(_)) {
            dep.blocked()
        } else {
            dep
        }
    }
}

fn is_arithmetic(op: BinOp) -> bool {
    matches!(op, BinOp::Add | BinOp::Sub | BinOp::Mul | BinOp::Div)
}

/// Converts `e` so that it can stand where a `want` is expected: gradient-carrying values
/// become plain ones, or plain ones constants with no gradient.
fn coerce(e: &mut Expr, want: &Type) {
    let cast = |e: Expr, to: Type| Expr {
        span: e.span,
        kind: ExprKind::Cast(Box::new(e)),
        ty: to,
    };
    if e.ty == *want {
        return;
    }
    let taken = std::mem::replace(e, placeholder());
    *e = if taken.ty == Type::Grad && want.is_arithmetic() {
        let value = cast(taken, Type::Double);
        if *want == Type::Double {
            value
        } else {
            cast(value, want.clone())
        }
    } else if *want == Type::Grad && taken.ty.is_arithmetic() {
        cast(taken, Type::Grad)
    } else {
        taken
    };
}

fn placeholder() -> Expr {
    Expr {
        kind: ExprKind::Null,
        ty: Type::Void,
        span: crate::source::Span::default(),
    }
}

/// Gives expressions their gradient-carrying types and converts at the boundaries.
struct Fixer<'a> {
    locals: &'a [Local],
    math: &'a [bool],
    params: &'a [Vec<Type>],
    ret: Type,
}

impl Fixer<'_> {
    fn stmts(&self, stmts: &mut [Stmt]) {
        for s in stmts {
            self.stmt(s);
        }
    }

    fn stmt(&self, s: &mut Stmt) {
        match &mut s.kind {
            StmtKind::Let(id, init) => {
                let ty = self.locals[id.0 as usize].ty.clone();
                self.init(init, &ty);
            }
            StmtKind::Expr(e) => self.expr(e),
            StmtKind::Return(Some(e)) => {
                self.expr(e);
                coerce(e, &self.ret);
            }
            StmtKind::Train(place, target) => {
                self.expr(place);
                self.expr(target);
                coerce(target, &Type::Double);
            }
            StmtKind::Block(b) => self.stmts(&mut b.stmts),
            StmtKind::If(c, then, otherwise) => {
                self.condition(c);
                self.stmts(&mut then.stmts);
                if let Some(b) = otherwise {
                    self.stmts(&mut b.stmts);
                }
            }
            StmtKind::Loop(l) => {
                if let Some(c) = &mut l.cond {
                    self.condition(c);
                }
                self.stmts(&mut l.body.stmts);
                if let Some(step) = &mut l.step {
                    self.expr(step);
                }
            }
            StmtKind::Switch(sw) => {
                self.expr(&mut sw.scrutinee);
                self.stmts(&mut sw.decls);
                for arm in &mut sw.arms {
                    self.stmts(&mut arm.body);
                }
            }
            StmtKind::ProbLoop(l) => {
                for b in l.ins.iter_mut().chain(&mut l.outs) {
                    self.expr(&mut b.place);
                }
                self.stmts(&mut l.body.stmts);
            }
            StmtKind::Break | StmtKind::Continue | StmtKind::Return(None) => {}
        }
    }

    fn condition(&self, c: &mut Expr) {
        self.expr(c);
        coerce(c, &Type::Double);
    }

    fn init(&self, init: &mut Init, ty: &Type) {
        match (init, ty) {
            (Init::Expr(e), _) => {
                self.expr(e);
                coerce(e, ty);
            }
            (Init::List(items), Type::Array(element, _)) => {
                for i in items {
                    self.init(i, element);
                }
            }
            (Init::List(items), _) => {
                for i in items {
                    if let Init::Expr(e) = i {
                        self.expr(e);
                        coerce(e, &Type::Double);
                    }
                }
            }
            (Init::Zero | Init::Str(_), _) => {}
        }
    }

    fn expr(&self, e: &mut Expr) {
        use ExprKind::*;
        for c in e.children_mut() {
            self.expr(c);
        }
        let grad = |x: &Expr| x.ty == Type::Grad;
        match &mut e.kind {
            Local(id) => e.ty = self.locals[id.0 as usize].ty.clone(),
            Index(base, _) => {
                if let Type::Array(element, _) = &base.ty {
                    e.ty = (**element).clone();
                }
            }
            // Approximators take gradient-carrying inputs as they are.
            FaCall(..) | ProbStat(Stat::Mean | Stat::Variance | Stat::Prob, _) => {
                e.ty = with_grad(&e.ty)
            }
            // Between floating types a gradient survives; to anything else, the plain value.
            Cast(inner) if grad(inner) => {
                if e.ty.is_floating() {
                    *e = std::mem::replace(&mut **inner, placeholder());
                } else {
                    coerce(inner, &Type::Double);
                }
            }
            Binary(op, a, b) if grad(a) || grad(b) => {
                if is_arithmetic(*op) {
                    coerce(a, &Type::Grad);
                    coerce(b, &Type::Grad);
                    e.ty = Type::Grad;
                } else {
                    coerce(a, &Type::Double);
                    coerce(b, &Type::Double);
                }
            }
            Unary(UnOp::Neg, a) if grad(a) => e.ty = Type::Grad,
            Conditional(c, a, b) => {
                coerce(c, &Type::Double);
                if grad(a) || grad(b) {
                    coerce(a, &Type::Grad);
                    coerce(b, &Type::Grad);
                    e.ty = Type::Grad;
                }
            }
            Comma(_, b) => e.ty = b.ty.clone(),
            Assign(place, value) => {
                let want = place.ty.clone();
                coerce(value, &want);
                e.ty = want;
            }
            CompoundAssign(_, place, value, op_ty) => {
                if grad(place) {
                    *op_ty = Type::Grad;
                    coerce(value, &Type::Grad);
                } else {
                    let want = op_ty.clone();
                    coerce(value, &want);
                }
                e.ty = place.ty.clone();
            }
            IncDec { place, .. } => e.ty = place.ty.clone(),
            Call(f, args) if self.math[f.0 as usize] && args.iter().any(grad) => {
                for a in args.iter_mut() {
                    coerce(a, &Type::Grad);
                }
                e.ty = Type::Grad;
            }
            Call(f, args) => {
                let params = &self.params[f.0 as usize];
                for (i, a) in args.iter_mut().enumerate() {
                    let want = params.get(i).cloned().unwrap_or(Type::Double);
                    coerce(a, &want);
                }
            }
            _ => {
                for c in e.children_mut() {
                    coerce(c, &Type::Double);
                }
            }
        }
    }
}

/// A `<-` whose target does not depend differentiably on any approximator.
fn warn_untrained(stmts: &[Stmt], deps: &Deps, warnings: &mut Vec<Diagnostic>) {
    let mut check = |s: &Stmt| {
        let StmtKind::Train(place, _) = &s.kind else {
            return;
        };
        // Globals are not analysed: their masses carry gradients all the same.
        let Some(id) = root_local(place) else { return };
        let known = |v: &[bool]| v.get(id.0 as usize) == Some(&true);
        let (diff, taint) = (known(&deps.diff), known(&deps.taint));
        if diff {
            return;
        }
        let (message, label) = if taint {
            (
                "no learning can happen here: the trained variable depends on an approximator only through code that is not differentiable",
                "a comparison, a cast to an integer or a plain `if` on a float stops the gradient; use probabilistic variables there",
            )
        } else {
            (
                "no learning can happen here: the trained variable does not depend on any approximator",
                "nothing to train",
            )
        };
        warnings.push(Diagnostic::warning("W0390", message, place.span, label));
    };
    walk_statements(stmts, &mut check);
}
