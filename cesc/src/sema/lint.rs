//! The independence lint (paper Section 2.7): CES combines two probabilistic variables as
//! independent, so after `y = x;` the statement `z = x - y;` is not the Dirac at 0 that
//! `z = x - x;` is. The checker sees which locals were computed from which, in source order,
//! and warns where one statement combines two that share an origin.

use super::ir::*;
use crate::diagnostic::Diagnostic;
use std::collections::BTreeSet;

pub fn independence(program: &Program) -> Vec<Diagnostic> {
    let mut warnings = Vec::new();
    for f in &program.functions {
        let Some(body) = &f.body else { continue };
        let mut lint = Lint {
            locals: &f.locals,
            origins: (0..f.locals.len() as u32)
                .map(|i| BTreeSet::from([i]))
                .collect(),
            next_origin: f.locals.len() as u32,
            warnings: &mut warnings,
        };
        lint.stmts(&body.stmts);
    }
    warnings
}

struct Lint<'a> {
    locals: &'a [Local],
    /// Per local: the locals whose distributions its value was computed from (itself, for a
    /// distribution of its own).
    origins: Vec<BTreeSet<u32>>,
    /// Origins beyond the locals' own: a distribution made afresh (a constant, an
    /// approximator's output) is related to nothing before it.
    next_origin: u32,
    warnings: &'a mut Vec<Diagnostic>,
}

impl Lint<'_> {
    fn stmts(&mut self, stmts: &[Stmt]) {
        for s in stmts {
            match &s.kind {
                StmtKind::Let(id, Init::Expr(e)) => {
                    self.combined(&[e]);
                    self.derive(*id, e);
                }
                StmtKind::Expr(e) => {
                    self.combined(&[e]);
                    self.assignments(e);
                }
                StmtKind::Block(b) => self.stmts(&b.stmts),
                StmtKind::If(_, then, otherwise) => {
                    self.stmts(&then.stmts);
                    if let Some(b) = otherwise {
                        self.stmts(&b.stmts);
                    }
                }
                StmtKind::Loop(l) => self.stmts(&l.body.stmts),
                StmtKind::Switch(sw) => {
                    for arm in &sw.arms {
                        self.stmts(&arm.body);
                    }
                }
                StmtKind::ProbLoop(l) => {
                    // Its inputs are enumerated independently: copies among them are the trap.
                    let ins: Vec<&Expr> = l.ins.iter().map(|b| &b.place).collect();
                    self.combined(&ins);
                    let from: BTreeSet<u32> = ins.iter().flat_map(|p| self.origins_of(p)).collect();
                    for b in &l.outs {
                        if let ExprKind::Local(id) = b.place.kind {
                            self.origins[id.0 as usize] = from.clone();
                        }
                    }
                }
                StmtKind::Let(..)
                | StmtKind::Train(..)
                | StmtKind::Return(_)
                | StmtKind::Break
                | StmtKind::Continue => {}
            }
        }
    }

    /// The origins of what a probabilistic local holds; nothing for other places.
    fn origins_of(&self, place: &Expr) -> BTreeSet<u32> {
        match place.kind {
            ExprKind::Local(id) if place.ty.is_probabilistic() => {
                self.origins[id.0 as usize].clone()
            }
            _ => BTreeSet::new(),
        }
    }

    /// Warns if two different locals that `exprs` combine value by value share an origin. A
    /// part whose value is not probabilistic (`mean(x)`, a cast, a call's result) ends the
    /// combination: it is checked on its own, so `mean(x) - mean(y)` combines nothing.
    fn combined(&mut self, exprs: &[&Expr]) {
        let mut reads: Vec<(&Expr, u32)> = Vec::new();
        let mut reductions = Vec::new();
        for e in exprs {
            combined_reads(e, &mut reads, &mut reductions);
        }
        if !self.warn_if_shared(&reads) {
            for r in reductions {
                self.combined(&[r]);
            }
        }
    }

    /// Warns (once) if two different locals of `reads` share an origin; whether it warned.
    fn warn_if_shared(&mut self, reads: &[(&Expr, u32)]) -> bool {
        for (i, (later, b)) in reads.iter().enumerate() {
            for (earlier, a) in &reads[..i] {
                if a == b {
                    continue;
                }
                let (oa, ob) = (&self.origins[*a as usize], &self.origins[*b as usize]);
                if oa.intersection(ob).next().is_none() {
                    continue;
                }
                let (na, nb) = (
                    &self.locals[*a as usize].name,
                    &self.locals[*b as usize].name,
                );
                let d = Diagnostic::warning(
                    "W0393",
                    format!("`{na}` and `{nb}` hold copies of one distribution, but CES combines them as independent (Section 2.7)"),
                    later.span,
                    format!("computed from the same distribution as `{na}`"),
                )
                .with_secondary(earlier.span, "combined with this one: enumerate one variable in a probloop, or keep both in a compound, to keep them dependent");
                self.warnings.push(d);
                return true;
            }
        }
        false
    }

    fn assignments(&mut self, e: &Expr) {
        match &e.kind {
            ExprKind::Assign(place, value) => {
                if let ExprKind::Local(id) = place.kind {
                    if place.ty.is_probabilistic() {
                        self.derive(id, value);
                    }
                }
            }
            ExprKind::Comma(a, b) => {
                self.assignments(a);
                self.assignments(b);
            }
            _ => {}
        }
    }

    /// `id` now holds a value computed from the distributions `value` reads.
    fn derive(&mut self, id: LocalId, value: &Expr) {
        if !self.locals[id.0 as usize].ty.is_probabilistic() {
            return;
        }
        let mut reads = Vec::new();
        prob_local_reads(value, &mut reads);
        let from: BTreeSet<u32> = reads
            .iter()
            .flat_map(|(_, r)| self.origins[*r as usize].iter().copied())
            .collect();
        self.origins[id.0 as usize] = if from.is_empty() {
            self.next_origin += 1;
            BTreeSet::from([self.next_origin])
        } else {
            from
        };
    }
}

/// The probabilistic locals that `e` combines value by value, with where; its parts whose
/// value is not probabilistic go to `reductions`. `#`, `inverse` and `probtrunc` are left
/// out, since combining estimates that share a prior is what Bayes updates do (eq. 24
/// divides the shared prior out again).
fn combined_reads<'e>(e: &'e Expr, out: &mut Vec<(&'e Expr, u32)>, reductions: &mut Vec<&'e Expr>) {
    match &e.kind {
        ExprKind::Local(id) if e.ty.is_probabilistic() => out.push((e, id.0)),
        // The place assigned is written, not read.
        ExprKind::Assign(_, value) => combined_reads(value, out, reductions),
        ExprKind::Bayes(..) | ExprKind::Inverse(_) | ExprKind::Trunc(..) => {}
        _ => {
            for c in e.children() {
                if c.ty.is_probabilistic() {
                    combined_reads(c, out, reductions);
                } else {
                    reductions.push(c);
                }
            }
        }
    }
}

/// The probabilistic locals `e` reads, with where.
fn prob_local_reads<'e>(e: &'e Expr, out: &mut Vec<(&'e Expr, u32)>) {
    match &e.kind {
        ExprKind::Local(id) if e.ty.is_probabilistic() => out.push((e, id.0)),
        // The place assigned is written, not read.
        ExprKind::Assign(_, value) => prob_local_reads(value, out),
        _ => e
            .children()
            .into_iter()
            .for_each(|c| prob_local_reads(c, out)),
    }
}
