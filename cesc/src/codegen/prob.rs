//! Code generation for the probabilistic extensions: distributions become values of
//! `ces_runtime::prob`, element-wise operations become its methods (C's integer semantics passed
//! in as closures), and a probloop becomes nested `for` loops over the inputs' cells that feed
//! accumulators.

use super::*;
use crate::sema::types::ProbTy;

/// A probloop being generated, for the ones nested inside it.
pub(super) struct ProbFrame {
    weight: String,
    /// Out-variables recorded when an iteration assigned them.
    flagged: Vec<Flagged>,
}

struct Flagged {
    dual: String,
    flag: String,
    acc: String,
    ty: Type,
    /// The flag says which constant was assigned (see `Binding::constants`).
    constants: bool,
}

impl Gen<'_> {
    pub(super) fn prob_type(&self, ty: &Type) -> String {
        match ty {
            Type::Prob(ProbTy::Float) => self.with_mass("prob::ProbFloat"),
            Type::Prob(_) => self.with_mass("prob::ProbInt"),
            _ => self.with_mass("prob::Compound"),
        }
    }

    /// A distribution type with the program's mass type (the default, `f64`, unwritten).
    fn with_mass(&self, ty: &str) -> String {
        if self.program.learning {
            format!("{ty}<{}>", self.mass_type())
        } else {
            ty.to_string()
        }
    }

    /// A mass read where it is used again later.
    /// A mass as a factor of a probloop's weight: in a `plain` loop (one whose results reach
    /// no `<-`) only its value, so that the loop runs on plain numbers.
    fn weight_factor(&self, mass: &str, plain: bool) -> String {
        if plain {
            format!("{mass}.value()")
        } else {
            self.mass_copy(mass)
        }
    }

    fn mass_copy(&self, mass: &str) -> String {
        if self.program.learning {
            format!("{mass}.clone()")
        } else {
            mass.to_string()
        }
    }

    pub(super) fn prob_zero(&self, ty: &Type) -> String {
        match ty {
            Type::Prob(ProbTy::Float) => "prob::ProbFloat::dirac(0.0)".into(),
            Type::Prob(_) => "prob::ProbInt::dirac(0)".into(),
            Type::Compound(id) => {
                let n = self.structs()[id.0 as usize].fields.len();
                format!(
                    "prob::Compound::dirac(&{}::KINDS, &[0.0; {n}])",
                    self.dual_name(*id)
                )
            }
            _ => unreachable!("only distributions"),
        }
    }

    fn dual_name(&self, compound: crate::sema::types::StructId) -> String {
        let dual = self.structs()[compound.0 as usize]
            .compound_dual
            .expect("a compound has a dual");
        struct_name(self.program, dual.0 as usize)
    }

    /// The conversions between a compound's dual struct and the runtime's points.
    pub(super) fn compound_impl(&mut self, index: usize) {
        let def = &self.structs()[index];
        let Some(dual) = def.compound_dual else {
            return;
        };
        let dual_name = struct_name(self.program, dual.0 as usize);
        let fields = &def.fields;
        let kinds: Vec<&str> = fields
            .iter()
            .map(|f| match f.ty {
                Type::Prob(ProbTy::Float) => "prob::DimKind::Float",
                _ => "prob::DimKind::Int",
            })
            .collect();
        let dual_def = &self.structs()[dual.0 as usize];
        let from: Vec<String> = dual_def
            .fields
            .iter()
            .enumerate()
            .map(|(i, f)| format!("{}: p[{i}] as {}", rust_name(&f.name), self.ty(&f.ty)))
            .collect();
        let to: Vec<String> = dual_def
            .fields
            .iter()
            .map(|f| format!("self.{} as f64", rust_name(&f.name)))
            .collect();
        let n = kinds.len();
        let _ = writeln!(
            self.out,
            "impl {dual_name} {{\n    const KINDS: [prob::DimKind; {n}] = [{}];\n\n    fn from_point(p: &[f64]) -> Self {{\n        Self {{ {} }}\n    }}\n\n    fn to_point(&self) -> [f64; {n}] {{\n        [{}]\n    }}\n}}\n",
            kinds.join(", "),
            from.join(", "),
            to.join(", ")
        );
    }

    /// `call.or_fault(...)`: a runtime fault names the CES line being executed.
    pub(super) fn fallible(&self, call: String) -> Code {
        code(
            format!("{call}.or_fault(SOURCE, {})", self.line),
            Prec::Postfix,
        )
    }

    /// A distribution operand, borrowed.
    fn operand(&mut self, e: &Expr, scope: Option<&FnScope>) -> String {
        if is_place(e) {
            let mut prelude = String::new();
            let p = self.place(e, scope, &mut prelude).at(Prec::Unary);
            if prelude.is_empty() {
                return format!("&{p}");
            }
            return format!("&{{ {prelude}{p}.clone() }}");
        }
        format!("&{}", self.value(e, scope).at(Prec::Unary))
    }

    /// A distribution as the receiver of a method call.
    fn prob_receiver(&mut self, e: &Expr, scope: Option<&FnScope>) -> String {
        if is_place(e) {
            let mut prelude = String::new();
            let p = self.place(e, scope, &mut prelude);
            if prelude.is_empty() {
                return p.at(Prec::Postfix);
            }
            return format!("{{ {prelude}{} }}", p.text);
        }
        if let ExprKind::ProbConst(c) = &e.kind {
            return self.prob_const(c, &e.ty, scope, true).at(Prec::Postfix);
        }
        self.value(e, scope).at(Prec::Postfix)
    }

    /// A probbool operand: float distributions are compared with zero.
    fn truth(&mut self, e: &Expr, scope: Option<&FnScope>) -> String {
        if e.ty == Type::Prob(ProbTy::Float) {
            let r = self.prob_receiver(e, scope);
            return format!("&{r}.compare(&prob::ProbFloat::dirac(0.0), prob::Cmp::Ne)");
        }
        self.operand(e, scope)
    }

    pub(super) fn prob_value(&mut self, e: &Expr, scope: Option<&FnScope>) -> Code {
        let is_float = e.ty == Type::Prob(ProbTy::Float);
        match &e.kind {
            ExprKind::ProbConst(c) => self.prob_const(c, &e.ty, scope, false),
            ExprKind::ProbUnary(op, a) => {
                let r = self.prob_receiver(a, scope);
                let a_float = a.ty == Type::Prob(ProbTy::Float);
                match op {
                    UnOp::Neg if is_float => code(format!("{r}.neg()"), Prec::Postfix),
                    UnOp::Not if a_float => code(
                        format!("{r}.compare(&prob::ProbFloat::dirac(0.0), prob::Cmp::Eq)"),
                        Prec::Postfix,
                    ),
                    UnOp::Not => self.fallible(format!("{r}.map(|v| Some((v == 0) as i64))")),
                    UnOp::Neg => self.fallible(format!(
                        "{r}.map(|v| Some((v as i32).wrapping_neg() as i64))"
                    )),
                    UnOp::BitNot => self.fallible(format!("{r}.map(|v| Some(!(v as i32) as i64))")),
                }
            }
            ExprKind::ProbBinary(op, a, b) if op.is_comparison() => {
                let cmp = match op {
                    BinOp::Lt => "Lt",
                    BinOp::Le => "Le",
                    BinOp::Gt => "Gt",
                    BinOp::Ge => "Ge",
                    BinOp::Eq => "Eq",
                    _ => "Ne",
                };
                let r = self.prob_receiver(a, scope);
                let b = self.operand(b, scope);
                code(format!("{r}.compare({b}, prob::Cmp::{cmp})"), Prec::Postfix)
            }
            ExprKind::ProbBinary(op, a, b) => {
                let r = self.prob_receiver(a, scope);
                let b = self.operand(b, scope);
                if is_float {
                    let call = match op {
                        BinOp::Add => format!("{r}.add({b})"),
                        BinOp::Sub => format!("{r}.sub({b})"),
                        BinOp::Mul => format!("{r}.mul({b})"),
                        BinOp::Div => format!("{r}.div({b})"),
                        _ => format!("{r}.map2({b}, |x, y| x % y)"),
                    };
                    return self.fallible(call);
                }
                self.fallible(format!("{r}.map2({b}, |x, y| {})", int_closure(*op)))
            }
            ExprKind::ProbLogical(and, a, b) => {
                let (a, b) = (self.truth(a, scope), self.truth(b, scope));
                let op = if *and { "&&" } else { "||" };
                self.fallible(format!(
                    "prob::ProbInt::map2({a}, {b}, |x, y| Some((x != 0 {op} y != 0) as i64))"
                ))
            }
            ExprKind::ProbMath(id, args) => {
                let name = rust_name(&self.program.functions[id.0 as usize].name);
                match args.as_slice() {
                    [x] => {
                        let r = self.prob_receiver(x, scope);
                        self.fallible(format!("{r}.map(libc::{name})"))
                    }
                    [x, y] => {
                        let r = self.prob_receiver(x, scope);
                        let y = self.operand(y, scope);
                        self.fallible(format!("{r}.map2({y}, libc::{name})"))
                    }
                    _ => unreachable!("math functions take one or two arguments"),
                }
            }
            ExprKind::ProbConvert(a) => {
                let r = self.prob_receiver(a, scope);
                match (&a.ty, &e.ty) {
                    (Type::Prob(_), Type::Prob(ProbTy::Float)) => {
                        code(format!("{r}.to_float()"), Prec::Postfix)
                    }
                    // As C converts a float to _Bool: 0.05 is true, not truncated to 0.
                    (Type::Prob(ProbTy::Float), Type::Prob(ProbTy::Bool)) => code(
                        format!("{r}.compare(&prob::ProbFloat::dirac(0.0), prob::Cmp::Ne)"),
                        Prec::Postfix,
                    ),
                    (Type::Prob(ProbTy::Float), to) => {
                        let int = self.fallible(format!("{r}.to_int()"));
                        match to {
                            Type::Prob(ProbTy::Int) => int,
                            _ => self.fallible(format!(
                                "{}.map(|v| Some({}))",
                                int.at(Prec::Postfix),
                                narrow(to)
                            )),
                        }
                    }
                    (_, Type::Prob(ProbTy::Int)) => code(format!("{r}.clone()"), Prec::Postfix),
                    (_, to) => self.fallible(format!("{r}.map(|v| Some({}))", narrow(to))),
                }
            }
            ExprKind::ProbStat(stat, a) => {
                let r = self.prob_receiver(a, scope);
                let method = match stat {
                    Stat::Mean => "mean",
                    Stat::Variance => "variance",
                    Stat::Prob => "prob_true",
                    Stat::MaxLikelihood => "ml",
                    Stat::Median => "median",
                };
                code(format!("{r}.{method}()"), Prec::Postfix)
            }
            ExprKind::Bayes(a, b) => {
                let r = self.prob_receiver(a, scope);
                let b = self.operand(b, scope);
                self.fallible(format!("{r}.bayes({b})"))
            }
            ExprKind::Inverse(a) => {
                let r = self.prob_receiver(a, scope);
                self.fallible(format!("{r}.inverse()"))
            }
            ExprKind::Trunc(a, bound) => {
                let r = self.prob_receiver(a, scope);
                let bound = self.value(bound, scope).text;
                self.fallible(format!("{r}.trunc({bound})"))
            }
            ExprKind::Mixture(array, index) => {
                let index = self.operand(index, scope);
                let array = self.operand(array, scope);
                self.fallible(format!("prob::mixture({index}, {array})"))
            }
            ExprKind::Marginal(c, field) => {
                let r = self.prob_receiver(c, scope);
                let which = if is_float { "float" } else { "int" };
                code(
                    format!("{r}.marginal({field}).into_{which}()"),
                    Prec::Postfix,
                )
            }
            ExprKind::SetMarginal(c, field, value) => {
                let which = if value.ty == Type::Prob(ProbTy::Float) {
                    "Float"
                } else {
                    "Int"
                };
                let v = self.value(value, scope).text;
                let mut prelude = String::new();
                let place = self.place(c, scope, &mut prelude).at(Prec::Postfix);
                let call = self.fallible(format!(
                    "{place}.set_marginal({field}, prob::Marginal::{which}({v}))"
                ));
                code(
                    format!("{{ {prelude}{place} = {}; }}", call.text),
                    Prec::Block,
                )
            }
            ExprKind::Resolution => code("prob::resolution() as i32", Prec::Cast),
            ExprKind::SetResolution(v) => {
                let v = self.value(v, scope).text;
                let set = self.fallible("prob::set_resolution(n_ as i64)".into()).text;
                code(format!("{{ let n_ = {v}; {set}; n_ }}"), Prec::Block)
            }
            ExprKind::ProbPrint(a) => {
                let a = self.operand(a, scope);
                code(format!("libc::probprint({a})"), Prec::Postfix)
            }
            _ => unreachable!("not a probabilistic expression"),
        }
    }

    /// A constant; as a method `receiver`, nothing tells Rust its mass type, so the path names
    /// the type with its default (`<prob::ProbFloat>::dirac(…)`).
    fn prob_const(
        &mut self,
        c: &ProbConst,
        ty: &Type,
        scope: Option<&FnScope>,
        receiver: bool,
    ) -> Code {
        let float = *ty == Type::Prob(ProbTy::Float);
        let (kind, scalar) = if float {
            ("ProbFloat", "f64")
        } else {
            ("ProbInt", "i64")
        };
        let kind = if receiver {
            format!("<{}>", self.with_mass(&format!("prob::{kind}")))
        } else {
            format!("prob::{kind}")
        };
        match c {
            ProbConst::Dirac(v) => match literal(v) {
                Some(v) => code(format!("{kind}::dirac({v})"), Prec::Postfix),
                None if float => {
                    let v = self.value(v, scope).at(Prec::Cast);
                    self.fallible(format!("{kind}::try_dirac({v} as f64)"))
                }
                None => {
                    let v = self.value(v, scope).at(Prec::Cast);
                    code(format!("{kind}::dirac({v} as i64)"), Prec::Postfix)
                }
            },
            ProbConst::List(pairs) => {
                let items: Vec<String> = pairs
                    .iter()
                    .map(|(v, p)| {
                        let v = match literal(v) {
                            Some(v) => v,
                            None => format!("{} as {scalar}", self.value(v, scope).at(Prec::Cast)),
                        };
                        let p = match literal(p) {
                            Some(p) => p,
                            None => self.value(p, scope).text,
                        };
                        let p = self.mass(p);
                        format!("({v}, {p})")
                    })
                    .collect();
                self.fallible(format!("{kind}::from_list(&[{}])", items.join(", ")))
            }
            ProbConst::Uniform(lo, hi) | ProbConst::Normal(lo, hi) => {
                let which = if matches!(c, ProbConst::Uniform(..)) {
                    "uniform"
                } else {
                    "normal"
                };
                let (lo, hi) = (self.value(lo, scope), self.value(hi, scope));
                let (lo, hi) = if float || which == "normal" {
                    (lo.text, hi.text)
                } else {
                    (
                        format!("{} as i64", lo.at(Prec::Cast)),
                        format!("{} as i64", hi.at(Prec::Cast)),
                    )
                };
                self.fallible(format!("{kind}::{which}({lo}, {hi})"))
            }
            ProbConst::UniformJoint(bounds) => {
                let Type::Compound(id) = ty else {
                    unreachable!("checked: a compound")
                };
                let bounds: Vec<String> = bounds
                    .iter()
                    .map(|(lo, hi)| {
                        let (lo, hi) = (self.value(lo, scope).text, self.value(hi, scope).text);
                        format!("({lo}, {hi})")
                    })
                    .collect();
                let kinds = format!("{}::KINDS", self.dual_name(*id));
                self.fallible(format!(
                    "prob::Compound::uniform(&{kinds}, &[{}])",
                    bounds.join(", ")
                ))
            }
        }
    }

    /// A probloop: nested `for` loops over the inputs' cells, the body once per combination
    /// with the product of the masses as its weight, and accumulators for the outputs.
    pub(super) fn probloop(&mut self, l: &ProbLoop, scope: &FnScope, out: &mut String) {
        let s = Some(scope);
        // A loop without gradients runs on plain numbers, and so does any loop inside it (the
        // flag is the same for both: see `sema::trained`).
        let plain = self.program.learning && !l.gradients;
        let depth = self.prob_frames.len();
        let weight = format!("weight{depth}_");
        let outer_weight = self.prob_frames.last().map(|f| f.weight.clone());
        let locals = &scope.function.locals;
        let name = |id: LocalId| rust_name(&locals[id.0 as usize].name);
        let _ = writeln!(out, "// line {}: probloop", self.line);
        out.push_str("{\n");
        let mut continuous = Vec::new();
        let mut loops = Vec::new();
        for b in &l.ins {
            let dual = name(b.dual);
            let source = self.prob_receiver(&b.place, s);
            // Borrowed inside the block: a place behind a raw pointer (`data[k].landmark`)
            // cannot be moved out of it.
            let source = if needs_unsafe(&b.place, self.program) {
                format!("unsafe {{ &{source} }}")
            } else {
                source
            };
            let cells = format!("{dual}_cells{depth}_");
            if let Type::Compound(id) = &b.place.ty {
                let _ = writeln!(
                    out,
                    "let {cells}: Vec<(Vec<f64>, {})> = {source}.iter().map(|(p, m)| (p.to_vec(), m.clone())).collect();",
                    self.mass_type()
                );
                let point = format!("{dual}_point_");
                let mass = format!("{dual}_mass_");
                let bind = format!("{dual} = {}::from_point({point});", self.dual_name(*id));
                let header = format!("for ({point}, {mass}) in &{cells} {{");
                let mass = if self.program.learning {
                    self.weight_factor(&mass, plain)
                } else {
                    format!("*{mass}")
                };
                loops.push((header, mass, bind));
                continuous.push(format!("{source}.is_continuous()"));
            } else {
                let _ = writeln!(out, "let {cells} = {source}.support().to_vec();");
                let value = format!("{dual}_value_");
                let mass = format!("{dual}_mass_");
                let dual_ty = self.ty(&locals[b.dual.0 as usize].ty);
                let bind = format!("{dual}: {dual_ty} = {value} as {dual_ty};");
                // Dual masses are not `Copy`: the cells are borrowed and the masses cloned.
                let header = if self.program.learning {
                    format!("for ({value}, {mass}) in {cells}.iter().map(|(v, m)| (*v, m)) {{")
                } else {
                    format!("for &({value}, {mass}) in &{cells} {{")
                };
                loops.push((header, self.weight_factor(&mass, plain), bind));
                if b.place.ty == Type::Prob(ProbTy::Float) {
                    continuous.push(format!("{source}.is_continuous()"));
                }
            }
        }
        let continuous_flag = format!("continuous{depth}_");
        let finish_arg = if continuous.is_empty() {
            "false".to_string()
        } else {
            let _ = writeln!(out, "let {continuous_flag} = {};", continuous.join(" || "));
            continuous_flag.clone()
        };
        let mut accumulators = Vec::new();
        for b in &l.outs {
            let acc = format!("{}_acc{depth}_", name(b.dual));
            let kind = match (&b.place.ty, &b.constants) {
                (Type::Prob(p), Some(values)) => {
                    let values: Vec<String> = values
                        .iter()
                        .map(|v| match p {
                            ProbTy::Float => format!("{v:?}_f64"),
                            _ => format!("{}_i64", *v as i64),
                        })
                        .collect();
                    format!("prob::ConstAccum::new(&[{}])", values.join(", "))
                }
                (Type::Prob(ProbTy::Float), _) => "prob::FloatAccum::new()".to_string(),
                (Type::Prob(_), _) => "prob::IntAccum::new()".to_string(),
                (Type::Compound(id), _) => {
                    format!("prob::CompoundAccum::new(&{}::KINDS)", self.dual_name(*id))
                }
                _ => unreachable!("out-variables are distributions"),
            };
            let _ = writeln!(out, "let mut {acc} = {kind};");
            accumulators.push(acc);
        }
        // Without inputs the body runs once, in a block of its own so that its bindings do not
        // shadow the places the results are stored to.
        if loops.is_empty() {
            out.push_str("{\n");
        }
        // Each level's weight is the product of the enclosing level's and its own mass.
        let weight_type = if plain { "f64" } else { self.mass_type() };
        let mut partial = outer_weight.map(|w| if plain { w } else { self.mass_copy(&w) });
        let invariant = &l.invariant;
        for (level, (header, mass, _)) in loops.iter().enumerate() {
            if level == invariant.level {
                self.invariant_stmts(l, scope, &loops, out);
            }
            let _ = writeln!(out, "{header}");
            let innermost = level + 1 == loops.len();
            if partial.is_none() && !innermost {
                // The outermost mass is its own weight.
                partial = Some(mass.clone());
                continue;
            }
            let level_weight = if innermost {
                weight.clone()
            } else {
                format!("{}_weight{depth}_", name(l.ins[level].dual))
            };
            let value = match &partial {
                Some(p) => format!("{p} * {mass}"),
                None => mass.clone(),
            };
            let _ = writeln!(out, "let {level_weight}: {weight_type} = {value};");
            partial = Some(if plain {
                level_weight
            } else {
                self.mass_copy(&level_weight)
            });
        }
        if loops.is_empty() {
            let one = if plain {
                "1.0".to_string()
            } else {
                self.mass("1.0".to_string())
            };
            let value = partial.unwrap_or(one);
            let _ = writeln!(out, "let {weight}: {weight_type} = {value};");
        }
        private_copies(&l.private, locals, out);
        for (position, (b, (_, _, bind))) in l.ins.iter().zip(&loops).enumerate() {
            let mutable = locals[b.dual.0 as usize].mutable;
            // The invariant statements' inputs are bound already, unless the body changes them.
            if position < invariant.level && !mutable {
                continue;
            }
            let m = if mutable { "mut " } else { "" };
            let _ = writeln!(out, "let {m}{bind}");
        }
        let mut flagged = Vec::new();
        for (b, acc) in l.outs.iter().zip(&accumulators) {
            let dual = name(b.dual);
            let local = &locals[b.dual.0 as usize];
            if !l.ins.iter().any(|i| i.dual == b.dual) {
                let m = if local.mutable { "mut " } else { "" };
                let _ = writeln!(
                    out,
                    "let {m}{dual}: {} = {};",
                    self.ty(&local.ty),
                    self.zero(&local.ty)
                );
            }
            if let Some(flag) = b.assigned {
                let _ = writeln!(out, "let mut {}: u8 = 0;", name(flag));
                flagged.push(Flagged {
                    dual,
                    flag: name(flag),
                    acc: acc.clone(),
                    ty: b.place.ty.clone(),
                    constants: b.constants.is_some(),
                });
            }
        }
        self.prob_frames.push(ProbFrame {
            weight: weight.clone(),
            flagged,
        });
        self.block_stmts(&l.body.stmts[l.invariant.stmts..], scope, out);
        if l.implicit {
            for (b, acc) in l.outs.iter().zip(&accumulators) {
                let record = record(&name(b.dual), &b.place.ty, acc, &self.mass_copy(&weight));
                let _ = writeln!(out, "{record}");
            }
        }
        // Out-variables of this and every enclosing probloop that this iteration assigned; the
        // enclosing ones' flags outlive the iteration and are cleared.
        for (level, frame) in self.prob_frames.iter().enumerate() {
            for f in &frame.flagged {
                let (flag, acc, weight) = (&f.flag, &f.acc, self.mass_copy(&weight));
                let record = if f.constants {
                    format!("{acc}.add({flag}, {weight});")
                } else {
                    record(&f.dual, &f.ty, acc, &weight)
                };
                let clear = if level == depth {
                    String::new()
                } else {
                    format!("\n{flag} = 0;")
                };
                let _ = writeln!(out, "if {flag} != 0 {{\n{record}{clear}\n}}");
            }
        }
        self.prob_frames.pop();
        for _ in 0..loops.len().max(1) {
            out.push_str("}\n");
        }
        for (b, acc) in l.outs.iter().zip(&accumulators) {
            let arg = if b.place.ty == Type::Prob(ProbTy::Int)
                || matches!(b.place.ty, Type::Prob(p) if !p.is_float())
            {
                String::new()
            } else {
                finish_arg.clone()
            };
            let mut prelude = String::new();
            let place = self.place(&b.place, s, &mut prelude).text;
            // Plain masses become the place's (constant) dual ones.
            let lift = if plain { ".map(|d| d.lifted())" } else { "" };
            let finish = self.fallible(format!("{acc}.finish({arg}){lift}")).text;
            let assign = format!("{prelude}{place} = {finish};");
            let assign = if needs_unsafe(&b.place, self.program) {
                format!("unsafe {{ {assign} }}")
            } else {
                assign
            };
            let _ = writeln!(out, "{assign}");
        }
        out.push_str("}\n");
    }

    /// The statements at the start of a probloop's body that read only the inputs whose loops
    /// are open (see `sema::hoist`), on copies of what they write.
    fn invariant_stmts(
        &mut self,
        l: &ProbLoop,
        scope: &FnScope,
        loops: &[(String, String, String)],
        out: &mut String,
    ) {
        let invariant = &l.invariant;
        if invariant.stmts == 0 {
            return;
        }
        private_copies(&invariant.private, &scope.function.locals, out);
        for (_, _, bind) in &loops[..invariant.level] {
            let _ = writeln!(out, "let {bind}");
        }
        self.block_stmts(&l.body.stmts[..invariant.stmts], scope, out);
    }
}

/// A probloop's own copy of each of `ids` (the writes of one run stay in that run).
fn private_copies(ids: &[LocalId], locals: &[Local], out: &mut String) {
    for id in ids {
        let n = rust_name(&locals[id.0 as usize].name);
        let _ = writeln!(out, "let mut {n} = {n};");
    }
}

/// A constant written so that Rust infers its type from where it stands (`i64` or `f64`).
fn literal(e: &Expr) -> Option<String> {
    match e.kind {
        ExprKind::Int(v) => Some(v.to_string()),
        ExprKind::Float(v) if v.is_finite() => Some(format!("{v:?}")),
        _ => None,
    }
}

/// Adds an out-variable's value at the end of an iteration to its accumulator.
fn record(dual: &str, ty: &Type, acc: &str, weight: &str) -> String {
    match ty {
        Type::Prob(ProbTy::Float) => format!("{acc}.add({dual} as f64, {weight});"),
        Type::Prob(_) => format!("{acc}.add({dual} as i64, {weight});"),
        _ => format!("{acc}.add(&{dual}.to_point(), {weight});"),
    }
}

/// C's `int` arithmetic on two values of probint distributions; `None` for a division by zero.
fn int_closure(op: BinOp) -> String {
    let (a, b) = ("(x as i32)", "(y as i32)");
    match op {
        BinOp::Add => format!("Some({a}.wrapping_add{b} as i64)"),
        BinOp::Sub => format!("Some({a}.wrapping_sub{b} as i64)"),
        BinOp::Mul => format!("Some({a}.wrapping_mul{b} as i64)"),
        BinOp::Div => format!("(y as i32 != 0).then(|| {a}.wrapping_div{b} as i64)"),
        BinOp::Rem => format!("(y as i32 != 0).then(|| {a}.wrapping_rem{b} as i64)"),
        BinOp::Shl => format!("Some({a}.wrapping_shl(y as u32) as i64)"),
        BinOp::Shr => format!("Some({a}.wrapping_shr(y as u32) as i64)"),
        BinOp::BitAnd => format!("Some(({a} & {b}) as i64)"),
        BinOp::BitOr => format!("Some(({a} | {b}) as i64)"),
        BinOp::BitXor => format!("Some(({a} ^ {b}) as i64)"),
        _ => unreachable!("comparisons are generated as compare()"),
    }
}

/// A value converted to a narrower integer distribution's type.
fn narrow(to: &Type) -> &'static str {
    match to {
        Type::Prob(ProbTy::Bool) => "(v != 0) as i64",
        Type::Prob(ProbTy::Char) => "v as i8 as i64",
        _ => "v",
    }
}
