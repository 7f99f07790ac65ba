//! Loop-invariant statements of probloops, run once per combination of the inputs they read.
//!
//! A probloop runs its body once per combination of its inputs' values: three inputs of 36
//! cells make 46,656 runs. Every run starts from the same state but for the inputs' values
//! (the body's writes are private to its run), so a statement at the start of the body that
//! reads only some of the inputs computes the same value for every combination of the others.
//! The mail robot's navigation loop over (θ, x, y) begins with
//! `theta_goal = atan2(y_goal - y, x_goal - x)`, which does not read θ: with the loops over
//! x and y outermost it runs once per (x, y) instead of once per (θ, x, y).
//!
//! The pass takes the longest run of such statements at the start of a body (assignments of
//! pure expressions to plain scalar locals) that leaves at least one input unread, puts the
//! inputs they read first in the loop's nesting order ([`ProbLoop::ins`]) and records them in
//! [`ProbLoop::invariant`]. The results are the same distributions: only the order in which
//! the combinations are visited changes.

use super::grad::{root_local, DIFFERENTIABLE_MATH};
use super::ir::*;
use super::types::Type;

/// Fills in [`ProbLoop::invariant`] of every probloop, nested ones included.
pub fn hoist_invariants(program: &mut Program) {
    let math: Vec<bool> = program
        .functions
        .iter()
        .map(|f| f.is_system && DIFFERENTIABLE_MATH.contains(&f.name.as_str()))
        .collect();
    for f in &mut program.functions {
        let locals = &f.locals;
        if let Some(body) = &mut f.body {
            walk_probloops_mut(&mut body.stmts, &mut |l| hoist(l, locals, &math));
        }
    }
}

fn hoist(l: &mut ProbLoop, locals: &[Local], math: &[bool]) {
    let Some(written) = written_locals(&l.body.stmts, math) else {
        return;
    };
    let scope = Scope {
        l,
        locals,
        math,
        written,
    };
    // Per local assigned so far in the run: which inputs (by position in `ins`) its value reads.
    let mut assigned: Vec<(LocalId, Vec<bool>)> = Vec::new();
    let mut read = vec![false; l.ins.len()];
    let mut count = 0;
    for s in &l.body.stmts {
        let Some((target, value)) = scope.invariant_assignment(s) else {
            break;
        };
        let mut deps = vec![false; l.ins.len()];
        if !scope.reads(value, &assigned, &mut deps) {
            break;
        }
        let widened: Vec<bool> = read.iter().zip(&deps).map(|(a, b)| *a || *b).collect();
        if widened.iter().all(|r| *r) {
            break;
        }
        read = widened;
        assigned.retain(|(id, _)| *id != target);
        assigned.push((target, deps));
        count += 1;
    }
    if count == 0 {
        return;
    }
    // A private local that only the hoisted statements write needs no copy per run.
    let Some(rest_writes) = written_locals(&l.body.stmts[count..], math) else {
        return;
    };
    let private = assigned.iter().map(|(id, _)| *id).collect();
    let ins = std::mem::take(&mut l.ins);
    let (mut outer, inner): (Vec<_>, Vec<_>) = ins
        .into_iter()
        .zip(&read)
        .partition(|(_, is_read)| **is_read);
    let level = outer.len();
    outer.extend(inner);
    l.ins = outer.into_iter().map(|(b, _)| b).collect();
    l.private.retain(|id| rest_writes.contains(id));
    l.invariant = Invariant {
        stmts: count,
        level,
        private,
    };
}

struct Scope<'a> {
    l: &'a ProbLoop,
    locals: &'a [Local],
    math: &'a [bool],
    /// Every local the body writes, by assignment or through its address.
    written: Vec<LocalId>,
}

impl Scope<'_> {
    /// `local = value;` with a plain scalar local that the loop works on a copy of.
    fn invariant_assignment<'e>(&self, s: &'e Stmt) -> Option<(LocalId, &'e Expr)> {
        let StmtKind::Expr(e) = &s.kind else {
            return None;
        };
        let ExprKind::Assign(place, value) = &e.kind else {
            return None;
        };
        let ExprKind::Local(id) = place.kind else {
            return None;
        };
        let scalar = matches!(
            self.locals[id.0 as usize].ty,
            Type::Int(_) | Type::Float | Type::Double
        );
        (scalar && self.l.private.contains(&id)).then_some((id, &**value))
    }

    /// Whether `e` is pure and invariant but for the inputs it reads, which it adds to `deps`.
    fn reads(&self, e: &Expr, assigned: &[(LocalId, Vec<bool>)], deps: &mut [bool]) -> bool {
        use ExprKind::*;
        if matches!(e.ty, Type::Grad) {
            return false;
        }
        match &e.kind {
            Int(_) | Float(_) => true,
            Local(id) => {
                if let Some(position) = self.l.ins.iter().position(|b| b.dual == *id) {
                    deps[position] = true;
                    return true;
                }
                if let Some((_, d)) = assigned.iter().rev().find(|(a, _)| a == id) {
                    deps.iter_mut().zip(d).for_each(|(x, y)| *x |= *y);
                    return true;
                }
                // Out-variables and their flags exist only inside the innermost loop; any other
                // local holds, at the start of every run, what it held before the loop.
                let inner_only = self
                    .l
                    .outs
                    .iter()
                    .any(|b| b.dual == *id || b.assigned == Some(*id));
                !inner_only && (!self.written.contains(id) || self.l.private.contains(id))
            }
            Unary(_, a) | Cast(a) | Member(a, _) => self.reads(a, assigned, deps),
            Binary(_, a, b) | Logical(_, a, b) | Index(a, b) => {
                self.reads(a, assigned, deps) && self.reads(b, assigned, deps)
            }
            Conditional(c, a, b) => {
                self.reads(c, assigned, deps)
                    && self.reads(a, assigned, deps)
                    && self.reads(b, assigned, deps)
            }
            Call(f, args) => {
                self.math[f.0 as usize] && args.iter().all(|a| self.reads(a, assigned, deps))
            }
            _ => false,
        }
    }
}

/// The locals `stmts` write (assigned, incremented, or with their address taken), or `None`
/// when they may write what no local names: through a pointer, a global, a call of a function
/// other than a math one, the robot interface.
fn written_locals(stmts: &[Stmt], math: &[bool]) -> Option<Vec<LocalId>> {
    let mut written = Vec::new();
    let mut opaque = false;
    walk_statements(stmts, &mut |s| {
        if let StmtKind::Let(id, _) = s.kind {
            written.push(id);
        }
    });
    walk_probloops(stmts, &mut |inner| {
        for b in &inner.outs {
            match root_local(&b.place) {
                Some(id) => written.push(id),
                None => opaque = true,
            }
        }
    });
    walk_stmts(stmts, &mut |e| {
        walk_expr(e, &mut |e| {
            let place = match &e.kind {
                ExprKind::Assign(p, _)
                | ExprKind::CompoundAssign(_, p, _, _)
                | ExprKind::IncDec { place: p, .. }
                | ExprKind::AddrOf(p)
                | ExprKind::Decay(p) => p,
                ExprKind::Call(f, _) if !math[f.0 as usize] => {
                    opaque = true;
                    return;
                }
                ExprKind::SetMarginal(p, _, _) => p,
                ExprKind::Hal(..) => {
                    opaque = true;
                    return;
                }
                _ => return,
            };
            match root_local(place) {
                Some(id) => written.push(id),
                None => opaque = true,
            }
        })
    });
    (!opaque).then_some(written)
}
