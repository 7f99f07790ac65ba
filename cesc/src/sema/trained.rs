//! Which probloops feed training (paper Section 3.2), decided after [`super::grad`].
//!
//! In a learning program every mass carries the gradients of the approximators it depends on,
//! and a probloop multiplies its inputs' masses once per combination of their values: with
//! gradient vectors that is an allocation and a pass over every parameter per combination.
//! Only values that can reach a `<-` need derivatives. A probloop none of whose results can
//! reach one (a controller turning a belief into motor commands) runs with plain numbers for
//! weights: its results are the same distributions, without gradients.
//!
//! The analysis is per function, flow-insensitive and conservative: a local is *trained* if it
//! is the place of a `<-`, or a value computed from it is assigned to a trained local, returned,
//! passed to a function of the program, stored where a local cannot be followed (a global,
//! memory behind a pointer), or its address is taken other than for the robot interface.

use super::grad::root_local as root;
use super::ir::*;

/// Clears [`ProbLoop::gradients`] where no result of the loop can reach a `<-`.
pub fn mark_untrained_probloops(program: &mut Program) {
    if !program.learning {
        return;
    }
    let system: Vec<bool> = program.functions.iter().map(|f| f.is_system).collect();
    for f in &mut program.functions {
        let Some(body) = &mut f.body else { continue };
        let mut trained = Trained {
            locals: vec![false; f.locals.len()],
            system: &system,
            changed: true,
        };
        for p in &f.params {
            trained.locals[p.0 as usize] = true;
        }
        while trained.changed {
            trained.changed = false;
            trained.stmts(&body.stmts);
        }
        set_gradients(&mut body.stmts, &trained, false);
    }
}

struct Trained<'a> {
    locals: Vec<bool>,
    /// Per function: provided by the runtime (a C library function), not by the program.
    system: &'a [bool],
    changed: bool,
}

impl Trained<'_> {
    fn mark(&mut self, id: LocalId) {
        let slot = &mut self.locals[id.0 as usize];
        if !*slot {
            *slot = true;
            self.changed = true;
        }
    }

    /// Whether the value stored to `place` may reach a `<-`.
    fn feeds_training(&self, place: &Expr) -> bool {
        root(place).is_none_or(|id| self.locals[id.0 as usize])
    }

    /// Marks every local that `e` reads.
    fn mark_reads(&mut self, e: &Expr) {
        walk_expr(e, &mut |e| {
            if let ExprKind::Local(id) = e.kind {
                self.mark(id);
            }
        });
    }

    fn stmts(&mut self, stmts: &[Stmt]) {
        for s in stmts {
            match &s.kind {
                StmtKind::Let(id, init) => {
                    if self.locals[id.0 as usize] {
                        walk_init(init, &mut |e| self.mark_reads(e));
                    }
                    walk_init(init, &mut |e| self.expr(e));
                }
                StmtKind::Expr(e) => self.expr(e),
                StmtKind::Return(Some(e)) => {
                    self.mark_reads(e);
                    self.expr(e);
                }
                StmtKind::Train(place, target) => {
                    if let Some(id) = root(place) {
                        self.mark(id);
                    }
                    self.expr(place);
                    self.expr(target);
                }
                StmtKind::Block(b) => self.stmts(&b.stmts),
                StmtKind::If(c, then, otherwise) => {
                    self.expr(c);
                    self.stmts(&then.stmts);
                    if let Some(b) = otherwise {
                        self.stmts(&b.stmts);
                    }
                }
                StmtKind::Loop(l) => {
                    if let Some(c) = &l.cond {
                        self.expr(c);
                    }
                    self.stmts(&l.body.stmts);
                    if let Some(step) = &l.step {
                        self.expr(step);
                    }
                }
                StmtKind::Switch(sw) => {
                    self.expr(&sw.scrutinee);
                    self.stmts(&sw.decls);
                    for arm in &sw.arms {
                        self.stmts(&arm.body);
                    }
                }
                StmtKind::ProbLoop(l) => {
                    // The results' masses come from the inputs' masses and from those of
                    // every probloop inside the body (their weights multiply this loop's,
                    // even where they have no results of their own); the results' values
                    // come from what the body assigns to the stand-ins.
                    let mut feeds = false;
                    for b in &l.outs {
                        if self.feeds_training(&b.place) {
                            self.mark(b.dual);
                            feeds = true;
                        }
                    }
                    if feeds {
                        l.ins.iter().for_each(|i| self.mark_reads(&i.place));
                        walk_statements(&l.body.stmts, &mut |s| {
                            if let StmtKind::ProbLoop(inner) = &s.kind {
                                inner.ins.iter().for_each(|i| self.mark_reads(&i.place));
                            }
                        });
                    }
                    self.stmts(&l.body.stmts);
                }
                StmtKind::Break | StmtKind::Continue | StmtKind::Return(None) => {}
            }
        }
    }

    /// Follows the assignments, calls and address-takings inside `e`.
    fn expr(&mut self, e: &Expr) {
        match &e.kind {
            ExprKind::Assign(place, value)
            | ExprKind::CompoundAssign(_, place, value, _)
            | ExprKind::SetMarginal(place, _, value)
                if self.feeds_training(place) =>
            {
                self.mark_reads(value);
            }
            ExprKind::Call(f, args) if !self.system[f.0 as usize] => {
                args.iter().for_each(|a| self.mark_reads(a));
            }
            ExprKind::AddrOf(place) => {
                if let Some(id) = root(place) {
                    self.mark(id);
                }
            }
            // The robot interface fills in and reads plain values; it trains nothing.
            ExprKind::Hal(..) => return,
            _ => {}
        }
        for c in e.children() {
            self.expr(c);
        }
    }
}

/// Sets each probloop's flag: it needs gradients if a result of its own or of a probloop
/// inside it may reach a `<-`, if it trains, or if it runs inside one that needs them (its
/// weights multiply the enclosing loop's).
fn set_gradients(stmts: &mut [Stmt], trained: &Trained, enclosing: bool) {
    for s in stmts {
        match &mut s.kind {
            StmtKind::Block(b) => set_gradients(&mut b.stmts, trained, enclosing),
            StmtKind::If(_, then, otherwise) => {
                set_gradients(&mut then.stmts, trained, enclosing);
                if let Some(b) = otherwise {
                    set_gradients(&mut b.stmts, trained, enclosing);
                }
            }
            StmtKind::Loop(l) => set_gradients(&mut l.body.stmts, trained, enclosing),
            StmtKind::Switch(sw) => {
                set_gradients(&mut sw.decls, trained, enclosing);
                for arm in &mut sw.arms {
                    set_gradients(&mut arm.body, trained, enclosing);
                }
            }
            StmtKind::ProbLoop(l) => {
                l.gradients = enclosing || needs_gradients(l, trained);
                set_gradients(&mut l.body.stmts, trained, l.gradients);
            }
            _ => {}
        }
    }
}

fn needs_gradients(l: &ProbLoop, trained: &Trained) -> bool {
    let mut needed = l.outs.iter().any(|b| trained.feeds_training(&b.place));
    walk_statements(&l.body.stmts, &mut |s| match &s.kind {
        StmtKind::Train(..) => needed = true,
        StmtKind::ProbLoop(inner) => {
            needed |= inner.outs.iter().any(|b| trained.feeds_training(&b.place))
        }
        _ => {}
    });
    needed
}
