//! The cost report (`cesc report`, `cesc build --report`): for every probloop and every
//! statement that computes with distributions, the worst-case number of value combinations the
//! runtime enumerates and the memory its distributions need, at the configured resolution, so
//! that an embedded programmer sees the real-time cost before running.
//!
//! The bounds follow the runtime's representation (docs/distributions.md): a `probfloat`
//! holds at most `max(resolution, 64)` atoms or `2 × resolution` cells, a `probint` at most
//! 2²⁴ values (a `probbool` 2, a `probchar` 256), a compound at most 2²⁰ cells. A binary
//! operation enumerates every pair of its operands' entries; a probloop every combination of
//! its inputs. Each variable is bounded by the largest value any of its assignments can give,
//! found by iterating over the function; what cannot be bounded so (parameters, globals,
//! fields, results of arithmetic in loops) gets its type's limit.

use crate::sema::ir::*;
use crate::sema::types::{ProbTy, StructDef, Type};
use std::fmt::Write;

/// The runtime's default `prob_dist_resolution`.
pub const DEFAULT_RESOLUTION: u32 = 10;
/// The default flags: what a control cycle of about a millisecond can afford.
pub const DEFAULT_MAX_COMBINATIONS: u64 = 100_000;
pub const DEFAULT_MAX_MEMORY_KIB: u64 = 1024;
const MAX_INT_VALUES: f64 = (1u64 << 24) as f64;
const COMPOUND_BUDGET: f64 = (1u64 << 20) as f64;
/// Bytes of one entry: a value and its mass, both 8 bytes (a compound cell: 8 per dimension
/// plus the mass).
const ENTRY_BYTES: f64 = 16.0;

#[derive(Clone, Copy, Debug)]
pub struct Limits {
    /// `prob_dist_resolution` when the program starts; assignments of constants to it in the
    /// program apply from where they are.
    pub resolution: u32,
    /// Flag statements that enumerate more combinations than this...
    pub combinations: f64,
    /// ...or whose distributions need more bytes than this.
    pub memory_bytes: f64,
}

impl Default for Limits {
    fn default() -> Limits {
        Limits {
            resolution: DEFAULT_RESOLUTION,
            combinations: DEFAULT_MAX_COMBINATIONS as f64,
            memory_bytes: DEFAULT_MAX_MEMORY_KIB as f64 * 1024.0,
        }
    }
}

/// The cost of one statement, each time it runs.
#[derive(Clone, Debug, PartialEq)]
pub struct Cost {
    pub function: String,
    pub line: u32,
    /// An explicit `probloop` (not a statement the compiler lifted into one).
    pub probloop: bool,
    pub combinations: f64,
    pub memory_bytes: f64,
    pub resolution: u32,
    pub flagged: bool,
}

/// Every costed statement of `program`, in source order within each function.
pub fn analyse(program: &Program, limits: &Limits) -> Vec<Cost> {
    let mut costs = Vec::new();
    for f in &program.functions {
        let Some(body) = &f.body else { continue };
        let mut a = Analysis {
            program,
            function: f,
            limits,
            sizes: vec![None; f.locals.len()],
            resolution: limits.resolution,
            record: None,
            combinations: 0.0,
            memory: 0.0,
            in_probloop: 1.0,
        };
        a.sizes = (0..f.locals.len())
            .map(|i| a.initial_size(&f.locals[i].ty))
            .collect();
        // Sizes only grow; what still grows after a few passes grows without bound.
        for pass in 0..4 {
            let before = a.sizes.clone();
            a.resolution = limits.resolution;
            a.stmts(&body.stmts);
            if a.sizes == before {
                break;
            }
            if pass == 2 {
                for (i, (old, new)) in before.iter().zip(a.sizes.clone()).enumerate() {
                    if *old != new {
                        a.sizes[i] = a.limit(&f.locals[i].ty);
                    }
                }
            }
        }
        a.resolution = limits.resolution;
        a.record = Some(Vec::new());
        a.stmts(&body.stmts);
        costs.extend(a.record.take().unwrap_or_default());
    }
    costs
}

/// The report as `cesc report` prints it.
/// `source` is the text of the file the statements' lines are in.
pub fn render(costs: &[Cost], source: &str, file_name: &str, limits: &Limits) -> String {
    let mut out = format!(
        "cost of {file_name} per execution of each statement (resolution {} unless the program sets it; \
         flagged: above {} combinations or {})\n",
        limits.resolution,
        count(limits.combinations),
        bytes(limits.memory_bytes)
    );
    let mut function = "";
    for c in costs {
        if c.function != function {
            function = &c.function;
            let _ = writeln!(out, "\n{function}():");
            let _ = writeln!(
                out,
                "  {:<1} {:>6} {:>14} {:>10} {:>5}  statement",
                "", "line", "combinations", "memory", "res."
            );
        }
        let text = source
            .lines()
            .nth(c.line.saturating_sub(1) as usize)
            .unwrap_or("")
            .trim();
        let text = if text.chars().count() > 60 {
            let start: String = text.chars().take(59).collect();
            format!("{}…", start.trim_end())
        } else {
            text.to_string()
        };
        let _ = writeln!(
            out,
            "  {:<1} {:>6} {:>14} {:>10} {:>5}  {text}",
            if c.flagged { "!" } else { "" },
            c.line,
            count(c.combinations),
            bytes(c.memory_bytes),
            c.resolution
        );
    }
    let flagged: Vec<String> = costs
        .iter()
        .filter(|c| c.flagged)
        .map(|c| format!("{file_name}:{}", c.line))
        .collect();
    let _ = writeln!(
        out,
        "\n{} of {} statements flagged{}",
        flagged.len(),
        costs.len(),
        if flagged.is_empty() {
            String::new()
        } else {
            format!(": {}", flagged.join(", "))
        }
    );
    out
}

fn count(n: f64) -> String {
    if n < 1e7 {
        let digits = format!("{}", n.round() as u64);
        let mut grouped = String::new();
        for (i, c) in digits.chars().enumerate() {
            if i > 0 && (digits.len() - i) % 3 == 0 {
                grouped.push(',');
            }
            grouped.push(c);
        }
        grouped
    } else {
        format!("{n:.2e}")
    }
}

fn bytes(n: f64) -> String {
    match n {
        n if n < 1024.0 => format!("{n:.0} B"),
        n if n < 1024.0 * 1024.0 => format!("{:.1} KiB", n / 1024.0),
        n if n < 1024.0 * 1024.0 * 1024.0 => format!("{:.1} MiB", n / (1024.0 * 1024.0)),
        n => format!("{:.1} GiB", n / (1024.0 * 1024.0 * 1024.0)),
    }
}

/// A bound on the entries of a distribution: how many, and whether a `probfloat`'s are cells
/// of a density rather than exact atoms.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Size {
    entries: f64,
    continuous: bool,
}

impl Size {
    fn exact(entries: f64) -> Size {
        Size {
            entries,
            continuous: false,
        }
    }

    fn join(self, other: Size) -> Size {
        Size {
            entries: self.entries.max(other.entries),
            continuous: self.continuous || other.continuous,
        }
    }
}

struct Analysis<'p> {
    program: &'p Program,
    function: &'p Function,
    limits: &'p Limits,
    /// Per local: the bound of the distribution it holds (`None` for conventional locals).
    sizes: Vec<Option<Size>>,
    resolution: u32,
    /// Collecting the costs: only in the last pass, when the sizes are final.
    record: Option<Vec<Cost>>,
    /// Of the statement being analysed.
    combinations: f64,
    memory: f64,
    /// The combinations of the enclosing probloops: their bodies run once per combination.
    in_probloop: f64,
}

impl Analysis<'_> {
    fn structs(&self) -> &[StructDef] {
        &self.program.structs
    }

    fn r(&self) -> f64 {
        f64::from(self.resolution)
    }

    fn atom_limit(&self) -> f64 {
        self.r().max(64.0)
    }

    fn cell_limit(&self) -> f64 {
        2.0 * self.r()
    }

    /// The most entries a distribution of type `ty` can hold (per element of an array).
    fn limit(&self, ty: &Type) -> Option<Size> {
        match ty {
            Type::Prob(ProbTy::Bool) => Some(Size::exact(2.0)),
            Type::Prob(ProbTy::Char) => Some(Size::exact(256.0)),
            Type::Prob(ProbTy::Int) => Some(Size::exact(MAX_INT_VALUES)),
            Type::Prob(ProbTy::Float) => Some(Size {
                entries: self.atom_limit().max(self.cell_limit()),
                continuous: true,
            }),
            Type::Compound(_) => Some(Size {
                entries: COMPOUND_BUDGET,
                continuous: true,
            }),
            Type::Array(element, _) => self.limit(element),
            _ => None,
        }
    }

    /// A declared, uninitialised distribution is a Dirac at 0.
    fn initial_size(&self, ty: &Type) -> Option<Size> {
        self.limit(ty).map(|_| Size::exact(1.0))
    }

    /// The result of an operation over `combinations` value combinations, of type `ty`.
    fn result(&self, ty: &Type, combinations: f64, continuous: bool) -> Option<Size> {
        let limit = self.limit(ty)?;
        Some(match ty {
            Type::Prob(ProbTy::Float) if continuous => Size {
                entries: combinations.min(self.cell_limit()),
                continuous: true,
            },
            Type::Prob(ProbTy::Float) if combinations > self.atom_limit() => Size {
                entries: self.cell_limit(),
                continuous: true,
            },
            _ => Size {
                entries: combinations.min(limit.entries),
                continuous,
            },
        })
    }

    fn slot(&self, place: &Expr) -> Option<LocalId> {
        match &place.kind {
            ExprKind::Local(id) => Some(*id),
            ExprKind::Index(array, _) | ExprKind::Decay(array) => self.slot(array),
            _ => None,
        }
    }

    fn store(&mut self, place: &Expr, size: Option<Size>) {
        if let (Some(id), Some(size)) = (self.slot(place), size) {
            let old = &mut self.sizes[id.0 as usize];
            *old = Some(old.map_or(size, |o| o.join(size)));
        }
    }

    fn stmts(&mut self, stmts: &[Stmt]) {
        for s in stmts {
            self.stmt(s);
        }
    }

    fn stmt(&mut self, s: &Stmt) {
        match &s.kind {
            StmtKind::Let(id, Init::Expr(e)) => {
                let size = self.costed(s.line, false, |a| a.expr(e));
                let place = Expr {
                    kind: ExprKind::Local(*id),
                    ty: e.ty.clone(),
                    span: e.span,
                };
                self.store(&place, size);
            }
            StmtKind::Let(..) | StmtKind::Break | StmtKind::Continue => {}
            StmtKind::Expr(e) | StmtKind::Return(Some(e)) => {
                self.costed(s.line, false, |a| a.expr(e));
            }
            StmtKind::Return(None) => {}
            StmtKind::Train(y, t) => {
                self.costed(s.line, false, |a| {
                    let y = a.expr(y);
                    a.expr(t);
                    // The error of eq. (26) visits every entry of the trained distribution.
                    a.combinations += y.map_or(0.0, |y| y.entries);
                    y
                });
            }
            StmtKind::Block(b) => self.stmts(&b.stmts),
            StmtKind::If(c, then, otherwise) => {
                self.costed(s.line, false, |a| a.expr(c));
                self.stmts(&then.stmts);
                if let Some(b) = otherwise {
                    self.stmts(&b.stmts);
                }
            }
            StmtKind::Loop(l) => {
                if let Some(c) = &l.cond {
                    self.costed(s.line, false, |a| a.expr(c));
                }
                self.stmts(&l.body.stmts);
                if let Some(step) = &l.step {
                    self.costed(s.line, false, |a| a.expr(step));
                }
            }
            StmtKind::Switch(sw) => {
                self.costed(s.line, false, |a| a.expr(&sw.scrutinee));
                self.stmts(&sw.decls);
                for arm in &sw.arms {
                    self.stmts(&arm.body);
                }
            }
            StmtKind::ProbLoop(l) => self.probloop(s.line, l),
        }
    }

    /// Analyses one statement's expressions with `f` and records its cost if it handles
    /// distributions.
    fn costed(
        &mut self,
        line: u32,
        probloop: bool,
        f: impl FnOnce(&mut Self) -> Option<Size>,
    ) -> Option<Size> {
        let outer = (self.combinations, self.memory);
        (self.combinations, self.memory) = (0.0, 0.0);
        let size = f(self);
        let (combinations, memory) = (self.combinations * self.in_probloop, self.memory);
        (self.combinations, self.memory) = outer;
        if combinations > 0.0 || memory > 0.0 {
            let flagged =
                combinations > self.limits.combinations || memory > self.limits.memory_bytes;
            let cost = Cost {
                function: self.function.name.clone(),
                line,
                probloop,
                combinations,
                memory_bytes: memory,
                resolution: self.resolution,
                flagged,
            };
            if let Some(record) = &mut self.record {
                // Statements sharing a line are one row.
                match record.last_mut() {
                    Some(last) if last.line == line && last.function == cost.function => {
                        last.combinations += cost.combinations;
                        last.memory_bytes += cost.memory_bytes;
                        last.flagged = last.combinations > self.limits.combinations
                            || last.memory_bytes > self.limits.memory_bytes;
                    }
                    _ => record.push(cost),
                }
            }
        }
        size
    }

    fn probloop(&mut self, line: u32, l: &ProbLoop) {
        let mut combinations = 1.0;
        let mut continuous = false;
        let mut memory = 0.0;
        for input in &l.ins {
            if let Some(size) = self.read(&input.place) {
                combinations *= size.entries;
                continuous |= size.continuous;
                // The loop walks a copy of each input's support.
                memory += size.entries * self.entry_bytes(&input.place.ty);
            }
        }
        let outer = self.in_probloop;
        self.in_probloop = outer * combinations;
        self.stmts(&l.body.stmts);
        self.in_probloop = outer;
        // A body with a loop of its own may assign an output any number of times per combination.
        let mut loops = false;
        walk_statements(&l.body.stmts, &mut |s| {
            loops |= matches!(s.kind, StmtKind::Loop(_))
        });
        let contributions = if loops { f64::INFINITY } else { combinations };
        let mut outs = Vec::new();
        for out in &l.outs {
            let ty = &out.place.ty;
            // Float accumulators keep 4096 values exactly, then bin them on 4 × 2R points.
            let kept = match ty {
                Type::Prob(ProbTy::Float) => {
                    contributions.min(4096f64.max(4.0 * self.cell_limit()))
                }
                ty => contributions.min(self.limit(ty).map_or(0.0, |s| s.entries)),
            };
            memory += kept * self.entry_bytes(ty);
            // `finish` grids the results of a continuous input: R cells per float dimension.
            let size = match ty {
                Type::Prob(ProbTy::Float) if continuous => Some(Size {
                    entries: self.r(),
                    continuous: true,
                }),
                Type::Compound(id) if continuous => Some(Size {
                    entries: self
                        .r()
                        .powi(self.structs()[id.0 as usize].fields.len() as i32)
                        .min(COMPOUND_BUDGET),
                    continuous: true,
                }),
                ty => self.result(ty, contributions, continuous),
            };
            outs.push((out.place.clone(), size));
        }
        self.costed(line, !l.implicit, |a| {
            a.combinations += combinations;
            a.memory += memory;
            None
        });
        for (place, size) in outs {
            self.store(&place, size);
        }
    }

    fn entry_bytes(&self, ty: &Type) -> f64 {
        match ty {
            Type::Compound(id) => 8.0 * (self.structs()[id.0 as usize].fields.len() as f64 + 1.0),
            Type::Array(element, _) => self.entry_bytes(element),
            _ => ENTRY_BYTES,
        }
    }

    /// A distribution read from a place.
    fn read(&mut self, place: &Expr) -> Option<Size> {
        match &place.kind {
            ExprKind::Local(id) => self.sizes[id.0 as usize],
            ExprKind::Index(array, index) => {
                self.expr(index);
                self.slot(array)
                    .and_then(|id| self.sizes[id.0 as usize])
                    .or_else(|| self.limit(&place.ty))
            }
            _ => {
                for c in place.children() {
                    self.expr(c);
                }
                self.limit(&place.ty)
            }
        }
    }

    /// Adds the cost of producing `size` (its memory) and returns it.
    fn made(&mut self, ty: &Type, size: Option<Size>) -> Option<Size> {
        if let Some(s) = size {
            self.memory += s.entries * self.entry_bytes(ty);
        }
        size
    }

    /// The bound of `e`'s distribution (`None` for a conventional value), adding what computing
    /// it costs.
    fn expr(&mut self, e: &Expr) -> Option<Size> {
        use ExprKind::*;
        match &e.kind {
            Local(_) | Index(..) | Global(_) | Member(..) | Deref(_) if e.ty.is_probabilistic() => {
                self.read(e)
            }
            ProbConst(c) => {
                for operand in e.children() {
                    self.expr(operand);
                }
                let size = self.constant(c, &e.ty);
                self.made(&e.ty, size)
            }
            ProbUnary(_, x) | Inverse(x) | ProbConvert(x) => {
                let x = self.expr(x);
                let size = match x {
                    Some(x) => {
                        self.combinations += x.entries;
                        // (int) of a density splits its cells at the integers: unbounded here.
                        if x.continuous && !matches!(e.ty, Type::Prob(ProbTy::Float)) {
                            self.limit(&e.ty)
                        } else {
                            self.result(&e.ty, x.entries, x.continuous)
                        }
                    }
                    None => self.result(&e.ty, 1.0, false),
                };
                self.made(&e.ty, size)
            }
            ProbBinary(..) | ProbLogical(..) | ProbMath(..) => {
                let mut combinations = 1.0;
                let mut continuous = false;
                for c in e.children() {
                    if let Some(s) = self.expr(c) {
                        combinations *= s.entries;
                        continuous |= s.continuous;
                    }
                }
                self.combinations += combinations;
                let size = self.result(&e.ty, combinations, continuous);
                self.made(&e.ty, size)
            }
            Bayes(a, b) => {
                let (a, b) = (self.expr(a), self.expr(b));
                let size = match (a, b) {
                    (Some(a), Some(b)) => {
                        self.combinations += a.entries + b.entries;
                        // Two densities meet on the finer grid; atoms keep at most their own.
                        Some(match (a.continuous, b.continuous) {
                            (true, true) => a.join(b),
                            (true, false) => b,
                            (false, true) => a,
                            (false, false) => Size::exact(a.entries.min(b.entries)),
                        })
                    }
                    (a, b) => a.or(b),
                };
                self.made(&e.ty, size)
            }
            Trunc(x, bound) => {
                self.expr(bound);
                let x = self.expr(x);
                self.combinations += x.map_or(0.0, |x| x.entries);
                self.made(&e.ty, x)
            }
            Mixture(array, index) => {
                let element = self.expr(array);
                let index = self.expr(index);
                let (k, s) = (
                    index.map_or(1.0, |i| i.entries),
                    element.map_or(1.0, |s| s.entries),
                );
                self.combinations += k * s;
                let continuous = element.is_some_and(|s| s.continuous);
                let size = self.result(&e.ty, k * s, continuous);
                self.made(&e.ty, size)
            }
            Marginal(x, _) => {
                let x = self.expr(x);
                self.combinations += x.map_or(0.0, |x| x.entries);
                let size = x.and_then(|x| self.result(&e.ty, x.entries, x.continuous));
                self.made(&e.ty, size)
            }
            SetMarginal(x, _, v) => {
                let (x, v) = (self.expr(x), self.expr(v));
                let n = x.map_or(1.0, |x| x.entries) * v.map_or(1.0, |v| v.entries);
                self.combinations += n;
                let continuous = x.is_some_and(|x| x.continuous) || v.is_some_and(|v| v.continuous);
                let size = self.result(&e.ty, n, continuous);
                self.made(&e.ty, size)
            }
            ProbStat(_, x) | ProbPrint(x) => {
                let x = self.expr(x);
                self.combinations += x.map_or(0.0, |x| x.entries);
                None
            }
            FaCall(_, input) => {
                let cases = match &input.ty {
                    Type::Array(element, Some(n)) if element.is_probabilistic() => self
                        .limit(element)
                        .map_or(1.0, |s| s.entries.powi(*n as i32)),
                    _ => 1.0,
                };
                self.expr(input);
                let values = self.output_values(&e.ty);
                self.combinations += cases * values;
                let size = self.output_size(&e.ty);
                self.made(&e.ty, size)
            }
            Assign(place, value) => {
                let size = self.expr(value);
                self.place_children(place);
                if place.ty.is_probabilistic() {
                    self.store(place, size);
                }
                size
            }
            CompoundAssign(_, place, value, _) if place.ty.is_probabilistic() => {
                let (old, new) = (self.read(place), self.expr(value));
                let n = old.map_or(1.0, |s| s.entries) * new.map_or(1.0, |s| s.entries);
                let continuous =
                    old.is_some_and(|s| s.continuous) || new.is_some_and(|s| s.continuous);
                self.combinations += n;
                let size = self.result(&place.ty, n, continuous);
                let size = self.made(&place.ty, size);
                self.store(place, size);
                size
            }
            SetResolution(value) => {
                self.expr(value);
                if let Int(n) = value.kind {
                    if let Ok(n) = u32::try_from(n) {
                        self.resolution = n.max(1);
                    }
                }
                None
            }
            Call(f, args) => {
                for a in args {
                    self.expr(a);
                }
                let callee = &self.program.functions[f.0 as usize];
                self.limit(&callee.ret)
            }
            _ => {
                for c in e.children() {
                    self.expr(c);
                }
                None
            }
        }
    }

    /// The subexpressions of an assigned place that are evaluated (indices), not the place.
    fn place_children(&mut self, place: &Expr) {
        match &place.kind {
            ExprKind::Local(_) | ExprKind::Global(_) => {}
            ExprKind::Index(array, index) => {
                self.place_children(array);
                self.expr(index);
            }
            ExprKind::Member(x, _) | ExprKind::Decay(x) => self.place_children(x),
            _ => {
                for c in place.children() {
                    self.expr(c);
                }
            }
        }
    }

    /// The values an eq. 30 output ranges over: `resolution` cell centres per `probfloat`
    /// dimension, {0, 1} per integer one; one for a conventional output.
    fn output_values(&self, ty: &Type) -> f64 {
        match ty {
            Type::Prob(ProbTy::Float) => self.r(),
            Type::Prob(_) => 2.0,
            Type::Compound(id) => self.structs()[id.0 as usize]
                .fields
                .iter()
                .map(|f| self.output_values(&f.ty))
                .product(),
            _ => 1.0,
        }
    }

    fn output_size(&self, ty: &Type) -> Option<Size> {
        ty.is_probabilistic().then(|| Size {
            entries: self.output_values(ty),
            continuous: matches!(ty, Type::Prob(ProbTy::Float) | Type::Compound(_)),
        })
    }

    fn constant(&self, c: &ProbConst, ty: &Type) -> Option<Size> {
        let float = matches!(ty, Type::Prob(ProbTy::Float));
        let cells = Size {
            entries: self.r(),
            continuous: true,
        };
        match c {
            ProbConst::Dirac(_) => self.result(ty, 1.0, false),
            ProbConst::List(pairs) => self.result(ty, pairs.len() as f64, false),
            ProbConst::Uniform(..) | ProbConst::Normal(..) if float => Some(cells),
            ProbConst::Uniform(lo, hi) => match (number(lo), number(hi)) {
                (Some(lo), Some(hi)) => self.result(ty, (hi - lo).max(1.0), false),
                _ => self.limit(ty),
            },
            ProbConst::Normal(_, variance) => match number(variance) {
                Some(v) => self.result(ty, (12.0 * v.max(0.0).sqrt()).ceil() + 1.0, false),
                None => self.limit(ty),
            },
            ProbConst::UniformJoint(intervals) => Some(Size {
                entries: self.r().powi(intervals.len() as i32).min(COMPOUND_BUDGET),
                continuous: true,
            }),
        }
    }
}

/// A constant operand's value, through the conversions the checker made explicit.
fn number(e: &Expr) -> Option<f64> {
    match &e.kind {
        ExprKind::Int(n) => Some(*n as f64),
        ExprKind::Float(x) => Some(*x),
        ExprKind::Cast(inner) => number(inner),
        ExprKind::Unary(UnOp::Neg, inner) => number(inner).map(|x| -x),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::driver::{Options, Session};

    fn costs(text: &str, limits: &Limits) -> Vec<(u32, f64, f64, bool)> {
        let mut session = Session::from_text("t.ces".into(), None, text.into());
        let program = session
            .check(&Options::default())
            .expect("the program checks");
        analyse(&program, limits)
            .into_iter()
            .map(|c| (c.line, c.combinations, c.memory_bytes, c.flagged))
            .collect()
    }

    #[test]
    fn operations_enumerate_the_products_of_their_operands_supports() {
        let text = "int main(void) {
            probint a = {{1, 0.5}, {2, 0.5}};
            probint b = UNIFORM1D(0, 10);
            probint c;
            c = a + b;
            probfloat x = NORMAL1D(0.0, 1.0);
            probfloat y, z, w;
            y = x + 1.0;
            probloop(a, b, c; y) { y = a; }
            prob_dist_resolution = 100;
            z = NORMAL1D(0.0, 1.0); w = NORMAL1D(1.0, 1.0);
            y = z * w;
            return 0;
        }";
        let limits = Limits {
            combinations: 5000.0,
            ..Limits::default()
        };
        assert_eq!(
            costs(text, &limits),
            [
                // Two list entries and ten integers, made.
                (2, 0.0, 32.0, false),
                (3, 0.0, 160.0, false),
                // 2 × 10 pairs; as many sums at most.
                (5, 20.0, 320.0, false),
                // Ten cells; shifting them by a Dirac visits each (the Dirac is made too).
                (6, 0.0, 160.0, false),
                (8, 10.0, 16.0 + 160.0, false),
                // 2 × 10 × 20 combinations; the inputs' supports copied, the integer
                // accumulator holding at most that many values.
                (9, 400.0, (2.0 + 10.0 + 20.0 + 400.0) * 16.0, false),
                // At resolution 100: 100 cells each, 100 × 100 products onto 200 cells.
                (11, 0.0, 3200.0, false),
                (12, 10_000.0, 3200.0, true),
            ]
        );
    }

    #[test]
    fn what_grows_in_a_loop_is_bounded_by_its_type() {
        let text = "int main(void) {
            probint a = {{0, 0.5}, {1, 0.5}};
            probint sum;
            probbool odd;
            int i;
            for (i = 0; i < 8; i++) sum = sum + a;
            odd = sum % 2 == 1;
            return 0;
        }";
        let rows = costs(text, &Limits::default());
        let limit = (1u64 << 24) as f64;
        assert_eq!(rows[1], (6, 2.0 * limit, 16.0 * limit, true));
        // `sum % 2` enumerates every value of sum, and `== 1` every value of that: the
        // analysis does not know that `% 2` leaves two.
        assert_eq!(rows[2].1, 2.0 * limit);
    }
}
