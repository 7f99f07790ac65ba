//! Checking CES's probabilistic extensions (Section 2 of the paper): the duals, constants,
//! element-wise operations under independence, the distribution functions, compounds, `probloop`
//! and the statements lifted into one. The decisions the paper leaves open are in
//! docs/language.md.

use super::*;
use crate::sema::types::ProbTy;

/// The places a `probloop` body sees as conventional values, innermost last.
#[derive(Default)]
pub(super) struct ProbScope {
    bindings: Vec<Binding>,
    /// Locals numbered from here on are declared inside the body.
    first_local: u32,
    implicit: bool,
}

/// The names CES adds, unless the program declares them itself.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Builtin {
    Stat(Stat),
    Trunc,
    Inverse,
    Uniform1,
    Normal1,
    Uniform3,
    Print,
}

fn builtin(name: &str) -> Option<Builtin> {
    Some(match name {
        "mean" => Builtin::Stat(Stat::Mean),
        "ml" => Builtin::Stat(Stat::MaxLikelihood),
        "median" => Builtin::Stat(Stat::Median),
        "variance" => Builtin::Stat(Stat::Variance),
        "prob" => Builtin::Stat(Stat::Prob),
        "probtrunc" => Builtin::Trunc,
        "inverse" => Builtin::Inverse,
        "UNIFORM1D" => Builtin::Uniform1,
        "NORMAL1D" => Builtin::Normal1,
        "UNIFORM3D" => Builtin::Uniform3,
        "probprint" => Builtin::Print,
        _ => return None,
    })
}

pub(super) const RESOLUTION: &str = "prob_dist_resolution";

pub(super) fn prob_ty(kind: ast::ProbKind) -> ProbTy {
    match kind {
        ast::ProbKind::Char => ProbTy::Char,
        ast::ProbKind::Int => ProbTy::Int,
        ast::ProbKind::Float => ProbTy::Float,
        ast::ProbKind::Bool => ProbTy::Bool,
    }
}

impl Checker<'_> {
    // ---- types ----

    /// `compound { probfloat a, b; probint c; }`: a joint distribution, plus the struct of its
    /// fields' duals that a probloop body reads and writes.
    pub(super) fn compound_type(&mut self, spec: &ast::StructSpec) -> Checked<Type> {
        let Type::Struct(id) = self.struct_type(spec)? else {
            unreachable!("struct_type makes structs")
        };
        let def = &self.structs[id.0 as usize];
        if def.compound_dual.is_some() || !def.complete {
            return Some(Type::Compound(id));
        }
        let mut dual_fields = Vec::new();
        for field in def.fields.clone() {
            let Type::Prob(p) = field.ty else {
                let shown = self.show(&field.ty);
                self.error(
                    "E0350",
                    format!(
                        "field `{}` of a compound is `{shown}`, not probabilistic",
                        field.name
                    ),
                    spec.span,
                    "compounds hold probchar, probint, probfloat or probbool fields",
                );
                return None;
            };
            dual_fields.push(Field {
                name: field.name,
                ty: p.dual(),
            });
        }
        let name = format!("{}_values", self.structs[id.0 as usize].name);
        let dual = StructId(self.structs.len() as u32);
        self.structs.push(StructDef {
            name,
            fields: dual_fields,
            complete: true,
            is_system: false,
            compound_dual: None,
        });
        self.structs[id.0 as usize].compound_dual = Some(dual);
        Some(Type::Compound(id))
    }

    fn dual_type(&self, ty: &Type) -> Type {
        match ty {
            Type::Prob(p) => p.dual(),
            Type::Compound(id) => {
                Type::Struct(self.structs[id.0 as usize].compound_dual.expect("complete"))
            }
            other => other.clone(),
        }
    }

    // ---- probloop bindings ----

    /// Inside a probloop body, a bound probabilistic place stands for its conventional value.
    pub(super) fn substitute(&mut self, e: Expr) -> Expr {
        if !e.ty.is_probabilistic() {
            return self.mark_out_assignment(e);
        }
        for scope in self.prob_scopes.iter().rev() {
            if let Some(b) = scope.bindings.iter().find(|b| same_place(&b.place, &e)) {
                let ty = self.func.as_ref().expect("in a function").locals[b.dual.0 as usize]
                    .ty
                    .clone();
                return Expr {
                    kind: ExprKind::Local(b.dual),
                    ty,
                    span: e.span,
                };
            }
        }
        e
    }

    /// An assignment to an out-variable of an explicit probloop also records that this iteration
    /// assigned it.
    fn mark_out_assignment(&mut self, e: Expr) -> Expr {
        let place = match &e.kind {
            ExprKind::Assign(place, _) | ExprKind::CompoundAssign(_, place, _, _) => place,
            ExprKind::IncDec { place, .. } => place,
            _ => return e,
        };
        let Some(root) = root_local(place) else {
            return e;
        };
        let Some(binding) = self
            .prob_scopes
            .iter_mut()
            .flat_map(|s| &mut s.bindings)
            .find(|b| b.dual == root)
        else {
            return e;
        };
        let Some(flag) = binding.assigned else {
            return e;
        };
        let slot = constant_slot(binding, &e);
        let span = e.span;
        let set = Expr {
            kind: ExprKind::Assign(
                Box::new(Expr {
                    kind: ExprKind::Local(flag),
                    ty: Type::Int(FLAG),
                    span,
                }),
                Box::new(Expr::int(slot, FLAG, span)),
            ),
            ty: Type::Int(FLAG),
            span,
        };
        let ty = e.ty.clone();
        Expr {
            kind: ExprKind::Comma(Box::new(set), Box::new(e)),
            ty,
            span,
        }
    }

    pub(super) fn new_local(&mut self, name: String, ty: Type, mutable: bool) -> LocalId {
        let ctx = self.func.as_mut().expect("in a function");
        let id = LocalId(ctx.locals.len() as u32);
        ctx.locals.push(Local { name, ty, mutable });
        ctx.const_locals.push(false);
        id
    }

    pub(super) fn place_name(&self, place: &Expr) -> String {
        match &place.kind {
            ExprKind::Local(id) => self.func.as_ref().expect("in a function").locals[id.0 as usize]
                .name
                .clone(),
            ExprKind::Global(id) => self.globals[id.0 as usize].name.clone(),
            ExprKind::Member(base, f) => {
                let Type::Struct(s) = base.ty else {
                    return self.place_name(base);
                };
                format!(
                    "{}_{}",
                    self.place_name(base),
                    self.structs[s.0 as usize].fields[*f].name
                )
            }
            ExprKind::Index(base, _) | ExprKind::Deref(base) => self.place_name(base),
            _ => "value".into(),
        }
    }

    // ---- constants and conversions ----

    /// A value for a place of type `to`: list constants and the distribution constants take their
    /// kind from the place (`probint y = UNIFORM1D(0, 10)` is over integers).
    pub(super) fn value_for(
        &mut self,
        value: &ast::Expr,
        to: &Type,
        context: &str,
    ) -> Checked<Expr> {
        if let ast::ExprKind::List(items) = &value.kind {
            return self.list_constant(items, to, value.span);
        }
        if let ast::ExprKind::Call(f, args) = &value.kind {
            if let ast::ExprKind::Ident(name) = &f.kind {
                if let Some(b) = self.builtin_named(&name.text) {
                    if matches!(b, Builtin::Uniform1 | Builtin::Normal1 | Builtin::Uniform3) {
                        let v = self.distribution_constant(b, args, Some(to), value.span)?;
                        return self.assign_convert(v, to, context);
                    }
                }
            }
        }
        let v = self.rvalue(value)?;
        self.assign_convert(v, to, context)
    }

    fn builtin_named(&self, name: &str) -> Option<Builtin> {
        if !self.ces || self.lookup(name).is_some() {
            return None;
        }
        builtin(name)
    }

    pub(super) fn list_constant(
        &mut self,
        items: &[ast::Initializer],
        to: &Type,
        span: Span,
    ) -> Checked<Expr> {
        let Type::Prob(p) = to else {
            let shown = self.show(to);
            self.error(
                "E0351",
                format!(
                    "a list constant `{{{{value, prob}}, ...}}` cannot be assigned to `{shown}`"
                ),
                span,
                "only probabilistic variables take lists",
            );
            return None;
        };
        let mut pairs = Vec::new();
        for item in items {
            let ast::Initializer::List(pair, pair_span) = item else {
                self.error(
                    "E0352",
                    "each element of a list constant is a pair `{value, probability}`",
                    item.span(),
                    "expected `{value, probability}`",
                );
                return None;
            };
            let [ast::Initializer::Expr(v), ast::Initializer::Expr(pr)] = pair.as_slice() else {
                self.error(
                    "E0352",
                    "each element of a list constant is a pair `{value, probability}`",
                    *pair_span,
                    "expected two numbers",
                );
                return None;
            };
            let value = self.rvalue(v)?;
            let value = self.assign_convert(value, &value_type(*p), "list constant")?;
            let value = folded(value);
            let prob = self.rvalue(pr)?;
            if !prob.ty.is_arithmetic() {
                self.error(
                    "E0352",
                    "a probability must be a number",
                    pr.span,
                    "not a number",
                );
                return None;
            }
            if let Some(x) = const_number(&prob) {
                if x < 0.0 {
                    self.error(
                        "E0353",
                        format!("probability {x} is negative"),
                        pr.span,
                        "probabilities must be non-negative",
                    );
                    return None;
                }
            }
            pairs.push((value, folded(convert(prob, &Type::Double))));
        }
        if pairs.is_empty() {
            self.error(
                "E0352",
                "an empty list constant is not a distribution",
                span,
                "needs at least one `{value, probability}`",
            );
            return None;
        }
        Some(Expr {
            kind: ExprKind::ProbConst(ProbConst::List(pairs)),
            ty: to.clone(),
            span,
        })
    }

    fn distribution_constant(
        &mut self,
        b: Builtin,
        args: &[ast::Expr],
        expected: Option<&Type>,
        span: Span,
    ) -> Checked<Expr> {
        let (name, count) = match b {
            Builtin::Uniform1 => ("UNIFORM1D", 2),
            Builtin::Normal1 => ("NORMAL1D", 2),
            _ => ("UNIFORM3D", 6),
        };
        if args.len() != count {
            self.error(
                "E0321",
                format!(
                    "`{name}` takes {count} arguments, but {} were given",
                    args.len()
                ),
                span,
                "in this call",
            );
            return None;
        }
        let mut checked = Vec::new();
        for a in args {
            let v = self.rvalue(a)?;
            checked.push(self.assign_convert(v, &Type::Double, "argument")?);
        }
        if b == Builtin::Uniform3 {
            let ty = match expected {
                Some(t @ Type::Compound(id)) if self.structs[id.0 as usize].fields.len() == 3 => {
                    t.clone()
                }
                _ => {
                    self.error(
                        "E0354",
                        "`UNIFORM3D` is assigned to a compound of three fields",
                        span,
                        "no three-field compound receives this",
                    );
                    return None;
                }
            };
            let mut it = checked.into_iter();
            let mut bounds = Vec::new();
            while let (Some(lo), Some(hi)) = (it.next(), it.next()) {
                bounds.push((lo, hi));
            }
            return Some(Expr {
                kind: ExprKind::ProbConst(ProbConst::UniformJoint(bounds)),
                ty,
                span,
            });
        }
        let p = match expected {
            Some(Type::Prob(p)) if !p.is_float() => ProbTy::Int,
            _ => ProbTy::Float,
        };
        let mut it = checked.into_iter();
        let (a, c) = (Box::new(it.next()?), Box::new(it.next()?));
        let kind = if b == Builtin::Uniform1 {
            ProbConst::Uniform(a, c)
        } else {
            ProbConst::Normal(a, c)
        };
        Some(Expr {
            kind: ExprKind::ProbConst(kind),
            ty: Type::Prob(p),
            span,
        })
    }

    /// A conventional value as a Dirac distribution, or a distribution as another kind.
    fn as_prob(&mut self, e: Expr, to: ProbTy) -> Expr {
        let span = e.span;
        match &e.ty {
            Type::Prob(p) if *p == to => e,
            Type::Prob(_) => Expr {
                kind: ExprKind::ProbConvert(Box::new(e)),
                ty: Type::Prob(to),
                span,
            },
            _ => Expr {
                kind: ExprKind::ProbConst(ProbConst::Dirac(Box::new(folded(convert(
                    e,
                    &value_type(to),
                ))))),
                ty: Type::Prob(to),
                span,
            },
        }
    }

    /// The implicit conversions into and between probabilistic types.
    pub(super) fn prob_convert(&mut self, value: Expr, to: &Type, context: &str) -> Checked<Expr> {
        match (to, &value.ty) {
            (Type::Prob(p), from) if from.is_arithmetic() || matches!(from, Type::Prob(_)) => {
                Some(self.as_prob(value, *p))
            }
            (Type::Compound(a), Type::Compound(b)) if a == b => Some(value),
            (t, Type::Prob(_) | Type::Compound(_)) if t.is_arithmetic() => {
                let (st, sf) = (self.show(to), self.show(&value.ty));
                self.error(
                    "E0355",
                    format!("a `{sf}` is a distribution, not a `{st}`, in {context}"),
                    value.span,
                    format!("write `({st})` for its mean, or ml(), median()"),
                );
                None
            }
            _ => {
                let (st, sf) = (self.show(to), self.show(&value.ty));
                self.error(
                    "E0330",
                    format!("incompatible types in {context}: expected `{st}`, found `{sf}`"),
                    value.span,
                    format!("this is `{sf}`"),
                );
                None
            }
        }
    }

    /// `(probfloat) x` makes a Dirac; `(float) y` takes the mean (Section 2.4).
    pub(super) fn prob_cast(&mut self, to: Type, value: Expr, span: Span) -> Checked<Expr> {
        match (&to, &value.ty) {
            (Type::Prob(p), _) if value.ty.is_arithmetic() || matches!(value.ty, Type::Prob(_)) => {
                let p = *p;
                Some(Expr {
                    span,
                    ..self.as_prob(value, p)
                })
            }
            (t, Type::Prob(_)) if t.is_arithmetic() => {
                let mean = self.stat(Stat::Mean, value, span)?;
                Some(cast(mean, &to, span))
            }
            (Type::Compound(a), Type::Compound(b)) if a == b => Some(value),
            _ => {
                let (st, sv) = (self.show(&to), self.show(&value.ty));
                self.error(
                    "E0314",
                    format!("cannot cast `{sv}` to `{st}`"),
                    span,
                    "invalid conversion",
                );
                None
            }
        }
    }

    fn stat(&mut self, stat: Stat, value: Expr, span: Span) -> Checked<Expr> {
        if !matches!(value.ty, Type::Prob(_)) {
            let shown = self.show(&value.ty);
            let what = if matches!(value.ty, Type::Compound(_)) {
                "take one field's marginal with `.` first"
            } else {
                "needs a probabilistic value"
            };
            self.error(
                "E0356",
                format!("a statistic of `{shown}`, which is not a one-dimensional distribution"),
                value.span,
                what,
            );
            return None;
        }
        Some(Expr {
            kind: ExprKind::ProbStat(stat, Box::new(value)),
            ty: Type::Double,
            span,
        })
    }

    // ---- operators ----

    pub(super) fn prob_unary(&mut self, op: UnaryOp, v: Expr, span: Span) -> Checked<Expr> {
        let Type::Prob(p) = v.ty else {
            return self.not_elementwise(&v, "a unary operator");
        };
        let (op, ty) = match op {
            UnaryOp::Plus => return Some(v),
            UnaryOp::Neg if p != ProbTy::Bool => (UnOp::Neg, Type::Prob(promote(p))),
            UnaryOp::BitNot if !p.is_float() => (UnOp::BitNot, Type::Prob(ProbTy::Int)),
            UnaryOp::Not => (UnOp::Not, Type::Prob(ProbTy::Bool)),
            _ => {
                self.error(
                    "E0325",
                    format!("invalid operand of type `{}` to unary operator", p.c_name()),
                    v.span,
                    "wrong type",
                );
                return None;
            }
        };
        let operand = match op {
            UnOp::Not => v,
            _ => {
                let Type::Prob(to) = ty else { unreachable!() };
                self.as_prob(v, to)
            }
        };
        Some(Expr {
            kind: ExprKind::ProbUnary(op, Box::new(operand)),
            ty,
            span,
        })
    }

    fn not_elementwise<T>(&mut self, v: &Expr, what: &str) -> Checked<T> {
        let shown = self.show(&v.ty);
        self.error(
            "E0357",
            format!("{what} cannot be applied to `{shown}` as a whole"),
            v.span,
            "use probloop to work with its values, or `.` for a marginal",
        );
        None
    }

    /// `a op b` with at least one probabilistic operand: the operation on values, under CES's
    /// independence assumption (Section 2.3).
    pub(super) fn prob_binary(
        &mut self,
        op: BinaryOp,
        a: Expr,
        b: Expr,
        span: Span,
    ) -> Checked<Expr> {
        if op == BinaryOp::Bayes {
            return self.bayes(a, b, span);
        }
        for v in [&a, &b] {
            if matches!(v.ty, Type::Compound(_)) {
                return self.not_elementwise(v, &format!("`{}`", op.symbol()));
            }
            if !v.ty.is_arithmetic() && !matches!(v.ty, Type::Prob(_)) {
                let shown = self.show(&v.ty);
                self.error(
                    "E0329",
                    format!(
                        "invalid operand `{shown}` to `{}` with a distribution",
                        op.symbol()
                    ),
                    v.span,
                    "not a number",
                );
                return None;
            }
        }
        let kind_of = |e: &Expr| match &e.ty {
            Type::Prob(p) => *p,
            t => ProbTy::of(t),
        };
        let (pa, pb) = (kind_of(&a), kind_of(&b));
        let common = if pa.is_float() || pb.is_float() {
            ProbTy::Float
        } else {
            ProbTy::Int
        };
        if matches!(op, BinaryOp::And | BinaryOp::Or) {
            let (a, b) = (self.as_prob(a, pa), self.as_prob(b, pb));
            return Some(Expr {
                kind: ExprKind::ProbLogical(op == BinaryOp::And, Box::new(a), Box::new(b)),
                ty: Type::Prob(ProbTy::Bool),
                span,
            });
        }
        let op = binop(op).expect("logical and Bayes handled above");
        if common.is_float()
            && matches!(
                op,
                BinOp::Shl | BinOp::Shr | BinOp::BitAnd | BinOp::BitOr | BinOp::BitXor
            )
        {
            self.error(
                "E0329",
                format!("invalid operands to binary `{}` (probfloat)", op_symbol(op)),
                span,
                "needs integer distributions",
            );
            return None;
        }
        let (a, b) = (self.as_prob(a, common), self.as_prob(b, common));
        let ty = if op.is_comparison() {
            ProbTy::Bool
        } else {
            common
        };
        Some(Expr {
            kind: ExprKind::ProbBinary(op, Box::new(a), Box::new(b)),
            ty: Type::Prob(ty),
            span,
        })
    }

    fn bayes(&mut self, a: Expr, b: Expr, span: Span) -> Checked<Expr> {
        let ty = match (&a.ty, &b.ty) {
            (Type::Compound(x), Type::Compound(y)) if x == y => a.ty.clone(),
            (Type::Compound(_), _) | (_, Type::Compound(_)) => {
                let (sa, sb) = (self.show(&a.ty), self.show(&b.ty));
                self.error(
                    "E0358",
                    format!("`#` needs distributions over one domain, not `{sa}` and `{sb}`"),
                    span,
                    "different domains",
                );
                return None;
            }
            (Type::Prob(x), Type::Prob(y)) => Type::Prob(if x.is_float() || y.is_float() {
                ProbTy::Float
            } else {
                *x
            }),
            _ => {
                let culprit = if matches!(a.ty, Type::Prob(_)) {
                    &b
                } else {
                    &a
                };
                let shown = self.show(&culprit.ty);
                self.error(
                    "E0358",
                    format!("the Bayes operator `#` multiplies distributions, not `{shown}`"),
                    culprit.span,
                    "not probabilistic",
                );
                return None;
            }
        };
        let (a, b) = match ty {
            Type::Prob(p) => (self.as_prob(a, p), self.as_prob(b, p)),
            _ => (a, b),
        };
        Some(Expr {
            kind: ExprKind::Bayes(Box::new(a), Box::new(b)),
            ty,
            span,
        })
    }

    /// `pri[index]` with a probint index: the mixture of the elements (Section 2.6).
    pub(super) fn mixture(&mut self, array: Expr, index: Expr, span: Span) -> Checked<Expr> {
        let Type::Array(element, _) = &array.ty else {
            let shown = self.show(&array.ty);
            self.error(
                "E0359",
                format!("a probabilistic index selects from an array, not from `{shown}`"),
                array.span,
                "not an array",
            );
            return None;
        };
        let element = (**element).clone();
        if !element.is_probabilistic() {
            self.error(
                "E0359",
                "a probabilistic index needs an array of distributions to mix",
                array.span,
                "the elements are conventional: use probloop over the index",
            );
            return None;
        }
        let index = self.as_prob(index, ProbTy::Int);
        Some(Expr {
            kind: ExprKind::Mixture(Box::new(array), Box::new(index)),
            ty: element,
            span,
        })
    }

    /// `c.f` on a compound: the marginal over `f` (eq. 15).
    pub(super) fn marginal(&mut self, base: Expr, field: &ast::Name, span: Span) -> Checked<Expr> {
        let Type::Compound(id) = base.ty else {
            unreachable!("called for compounds")
        };
        let def = &self.structs[id.0 as usize];
        let Some(index) = def.fields.iter().position(|f| f.name == *field.text) else {
            self.error(
                "E0318",
                format!("the compound has no member named `{}`", field.text),
                field.span,
                "unknown member",
            );
            return None;
        };
        let ty = def.fields[index].ty.clone();
        Some(Expr {
            kind: ExprKind::Marginal(Box::new(base), index),
            ty,
            span,
        })
    }

    /// Calls to CES's functions; `None` if `name` is not one of them.
    pub(super) fn builtin_call(
        &mut self,
        name: &ast::Name,
        args: &[ast::Expr],
        span: Span,
    ) -> Option<Checked<Expr>> {
        let b = self.builtin_named(&name.text)?;
        Some(self.builtin_call_checked(b, name, args, span))
    }

    fn builtin_call_checked(
        &mut self,
        b: Builtin,
        name: &ast::Name,
        args: &[ast::Expr],
        span: Span,
    ) -> Checked<Expr> {
        if matches!(b, Builtin::Uniform1 | Builtin::Normal1 | Builtin::Uniform3) {
            return self.distribution_constant(b, args, None, span);
        }
        let count = if b == Builtin::Trunc { 2 } else { 1 };
        if !self.arity_ok(&name.text, args, count, count, span) {
            return None;
        }
        // The paper writes both `probtrunc(&y, b)` and `probtrunc(y, b)`.
        let first = match (&args[0].kind, b) {
            (ast::ExprKind::Unary(UnaryOp::AddrOf, inner), Builtin::Trunc) => inner,
            _ => &args[0],
        };
        let x = self.rvalue(first)?;
        if !x.ty.is_probabilistic() {
            let shown = self.show(&x.ty);
            self.error(
                "E0360",
                format!("`{}` needs a distribution, not `{shown}`", name.text),
                x.span,
                "not probabilistic",
            );
            return None;
        }
        let ty = x.ty.clone();
        let kind = match b {
            Builtin::Stat(stat) => return self.stat(stat, x, span),
            Builtin::Trunc => {
                let bound = self.rvalue(&args[1])?;
                let bound = self.assign_convert(bound, &Type::Double, "argument")?;
                if let Some(v) = const_number(&bound) {
                    if !(0.0..=1.0).contains(&v) {
                        self.error(
                            "E0361",
                            format!("truncation bound {v} is outside [0, 1]"),
                            bound.span,
                            "a fraction of the largest probability",
                        );
                        return None;
                    }
                }
                ExprKind::Trunc(Box::new(x), Box::new(bound))
            }
            Builtin::Inverse => ExprKind::Inverse(Box::new(x)),
            Builtin::Print => {
                return Some(Expr {
                    kind: ExprKind::ProbPrint(Box::new(x)),
                    ty: Type::Void,
                    span,
                })
            }
            _ => unreachable!("constants handled above"),
        };
        Some(Expr { kind, ty, span })
    }

    /// A C math function called with distributions: applied value by value.
    pub(super) fn prob_math(
        &mut self,
        id: FunctionId,
        args: Vec<Expr>,
        span: Span,
    ) -> Checked<Expr> {
        let f = &self.functions[id.0 as usize];
        let name = f.name.clone();
        let params = self.fn_type(id).params.unwrap_or_default();
        if !f.is_system || params.is_empty() || params.iter().any(|p| !p.is_floating()) {
            let culprit = args
                .iter()
                .find(|a| a.ty.is_probabilistic())
                .expect("called with a distribution");
            let shown = self.show(&culprit.ty);
            self.error(
                "E0362",
                format!("`{name}` takes conventional values, not `{shown}`"),
                culprit.span,
                "use probloop to call it once per value",
            );
            return None;
        }
        let mut converted = Vec::new();
        for a in args {
            if matches!(a.ty, Type::Compound(_)) {
                return self.not_elementwise(&a, &format!("`{name}`"));
            }
            converted.push(self.as_prob(a, ProbTy::Float));
        }
        Some(Expr {
            kind: ExprKind::ProbMath(id, converted),
            ty: Type::Prob(ProbTy::Float),
            span,
        })
    }

    /// Assignment to a probabilistic place (a compound's marginal, the resolution, or a variable).
    pub(super) fn prob_assign(
        &mut self,
        op: Option<BinaryOp>,
        place: Expr,
        value: &ast::Expr,
        span: Span,
    ) -> Checked<Expr> {
        let ty = place.ty.clone();
        let value = match op {
            None => self.value_for(value, &ty, "assignment")?,
            Some(op) => {
                if place.has_side_effects() {
                    self.error(
                        "E0328",
                        "compound assignment to a distribution in a place with side effects is not supported",
                        place.span,
                        "simplify this",
                    );
                    return None;
                }
                let v = self.rvalue(value)?;
                let combined = self.prob_binary(op, place.clone(), v, span)?;
                self.assign_convert(combined, &ty, "assignment")?
            }
        };
        let kind = match place.kind {
            ExprKind::Marginal(compound, field) => {
                ExprKind::SetMarginal(compound, field, Box::new(value))
            }
            _ => ExprKind::Assign(Box::new(place), Box::new(value)),
        };
        Some(Expr {
            kind,
            ty: Type::Void,
            span,
        })
    }

    pub(super) fn resolution_assign(&mut self, value: &ast::Expr, span: Span) -> Checked<Expr> {
        let v = self.rvalue(value)?;
        let v = self.assign_convert(v, &INT, "assignment")?;
        if let Some(n) = const_value(&v) {
            if n < 1 {
                self.error(
                    "E0363",
                    format!("`{RESOLUTION}` must be at least 1, not {n}"),
                    v.span,
                    "the number of cells per dimension",
                );
                return None;
            }
        }
        Some(Expr {
            kind: ExprKind::SetResolution(Box::new(v)),
            ty: INT,
            span,
        })
    }

    // ---- probloop and lifted statements ----

    /// `probloop(ins; outs) body` (Section 2.9).
    pub(super) fn probloop(
        &mut self,
        ins: &[ast::Expr],
        outs: &[ast::Expr],
        body: &ast::Stmt,
        span: Span,
    ) -> Checked<StmtKind> {
        let mut in_places = Vec::new();
        for e in ins {
            let place = self.expr(e)?;
            // The paper lists conventional variables too (`x_goal` in Table 3): they are
            // read as they are.
            if place.ty.is_probabilistic() {
                self.list_place(&place, e.span)?;
                push_unique(&mut in_places, place);
            }
        }
        let mut out_places = Vec::new();
        for e in outs {
            let place = self.expr(e)?;
            if !place.ty.is_probabilistic() {
                let shown = self.show(&place.ty);
                self.error(
                    "E0364",
                    format!("out-variable of type `{shown}` is not probabilistic"),
                    e.span,
                    "a probloop collects distributions",
                );
                return None;
            }
            self.list_place(&place, e.span)?;
            self.mark_mutated(&place, false);
            push_unique(&mut out_places, place);
        }
        let _ = span;
        self.lifted(in_places, out_places, false, |c| {
            let block = c.scoped_block(body);
            Some(block)
        })
    }

    /// A place a probloop list may name: a variable, element or member, not a marginal.
    fn list_place(&mut self, place: &Expr, span: Span) -> Checked<()> {
        if is_lvalue(place) && !matches!(place.kind, ExprKind::Marginal(..)) {
            return Some(());
        }
        self.error(
            "E0365",
            "a probloop list names variables, elements or members",
            span,
            "not a variable",
        );
        None
    }

    /// Checks `body` with `ins` and `outs` bound to conventional locals, then wraps it into a
    /// probloop.
    fn lifted(
        &mut self,
        ins: Vec<Expr>,
        outs: Vec<Expr>,
        implicit: bool,
        body: impl FnOnce(&mut Self) -> Checked<Block>,
    ) -> Checked<StmtKind> {
        let first_local = self.func.as_ref().expect("in a function").locals.len() as u32;
        let mut bindings = Vec::new();
        for place in ins.iter().chain(&outs) {
            if bindings
                .iter()
                .any(|b: &Binding| same_place(&b.place, place))
            {
                continue;
            }
            let name = self.place_name(place);
            let dual_ty = self.dual_type(&place.ty);
            let dual = self.new_local(name, dual_ty, false);
            bindings.push(Binding {
                place: place.clone(),
                dual,
                assigned: None,
                constants: None,
            });
        }
        if !implicit {
            for b in &mut bindings {
                if outs.iter().any(|o| same_place(o, &b.place)) {
                    let name = format!("{}_assigned", self.place_name(&b.place));
                    b.assigned = Some(self.new_local(name, Type::Int(FLAG), true));
                    if matches!(b.place.ty, Type::Prob(_)) {
                        b.constants = Some(Vec::new());
                    }
                }
            }
        }
        self.prob_scopes.push(ProbScope {
            bindings: bindings.clone(),
            first_local,
            implicit,
        });
        // A body is a loop iteration of its own: `break`, `continue` and `return` cannot leave it.
        let ctx = self.func.as_mut().expect("in a function");
        let saved = (ctx.loops, std::mem::take(&mut ctx.switches));
        ctx.loops = 0;
        let mutable_before: Vec<bool> = ctx.locals.iter().map(|l| l.mutable).collect();
        let body = body(self);
        let ctx = self.func.as_mut().expect("in a function");
        ctx.loops = saved.0;
        ctx.switches = saved.1;
        let mut scope = self.prob_scopes.pop().expect("pushed");
        let body = body?;
        for b in &mut scope.bindings {
            // A variable written through a pointer may take any value.
            if b.constants.as_ref().is_some_and(Vec::is_empty) || address_taken(&body, b.dual) {
                b.constants = None;
            }
        }
        let private = self.private_locals(&body, &scope)?;
        // Writes in the body go to the private copies: they do not make the outer variable `mut`.
        let ctx = self.func.as_mut().expect("in a function");
        for id in &private {
            ctx.locals[id.0 as usize].mutable = mutable_before[id.0 as usize];
        }
        // The results are stored to the out-places when the loop ends.
        for place in &outs {
            self.mark_mutated(place, false);
        }
        let bound = |places: &[Expr]| {
            let named = |b: &&Binding| places.iter().any(|p| same_place(p, &b.place));
            scope.bindings.iter().filter(named).cloned().collect()
        };
        Some(StmtKind::ProbLoop(ProbLoop {
            ins: bound(&ins),
            outs: bound(&outs),
            private,
            body,
            implicit,
            gradients: true,
            invariant: Invariant::default(),
        }))
    }

    /// Conventional locals from outside the body that it writes: each iteration gets a copy.
    /// Globals and memory behind pointers cannot be copied, so writing them is an error; a
    /// lifted statement may not write conventional variables at all, as it runs once per value.
    fn private_locals(&mut self, body: &Block, scope: &ProbScope) -> Checked<Vec<LocalId>> {
        let mut written = Vec::new();
        walk_block(body, &mut |e| written_places(e, &mut written));
        let mut private = Vec::new();
        let mut ok = true;
        for place in written {
            let root = place_root(&place);
            match &root.kind {
                ExprKind::Local(id) => {
                    let bound = |b: &Binding| b.dual == *id || b.assigned == Some(*id);
                    let is_binding = scope.bindings.iter().any(bound)
                        || self.prob_scopes.iter().flat_map(|s| &s.bindings).any(bound);
                    if id.0 >= scope.first_local || is_binding || private.contains(id) {
                        continue;
                    }
                    if scope.implicit {
                        let name = self.place_name(root);
                        self.error(
                            "E0366",
                            format!("this statement runs once per value of its distributions, so it cannot assign the conventional variable `{name}`"),
                            place.span,
                            "assigned here",
                        );
                        ok = false;
                    }
                    private.push(*id);
                }
                ExprKind::Global(id) => {
                    let name = self.globals[id.0 as usize].name.clone();
                    self.error(
                        "E0367",
                        format!("a probloop body cannot assign the global variable `{name}`"),
                        place.span,
                        "each iteration would overwrite the others: use a local, or an out-variable",
                    );
                    ok = false;
                }
                _ => {
                    self.error(
                        "E0367",
                        "a probloop body cannot write through a pointer",
                        place.span,
                        "each iteration would overwrite the others",
                    );
                    ok = false;
                }
            }
        }
        ok.then_some(private)
    }

    /// An expression statement that reads one distribution more than once is one implicit
    /// probloop over the distributions it reads (Section 2.9): `z = x - x` is a Dirac at 0.
    pub(super) fn expr_stmt(&mut self, e: &ast::Expr) -> Checked<StmtKind> {
        let snapshot = self.speculate();
        let checked = self.expr(e)?;
        let mut reads = Vec::new();
        elementwise_reads(&checked, &mut reads);
        let repeated = reads
            .iter()
            .enumerate()
            .any(|(i, p)| reads[..i].iter().any(|q| same_place(p, q)));
        if !repeated {
            return Some(StmtKind::Expr(checked));
        }
        self.restore(snapshot);
        let mut writes = Vec::new();
        written_places(&checked, &mut writes);
        writes.retain(|w| w.ty.is_probabilistic());
        let mut ins = Vec::new();
        for r in reads {
            push_unique(&mut ins, r);
        }
        let line = self.line(e.span);
        self.lifted(ins, writes, true, |c| {
            let e = c.expr(e)?;
            Some(Block {
                stmts: vec![Stmt {
                    kind: StmtKind::Expr(e),
                    line,
                }],
            })
        })
    }

    /// A statement whose condition is probabilistic (`if (alpha < 0.0) alpha += M_PI;`) runs as
    /// an implicit probloop over every distribution it reads or writes.
    pub(super) fn lift_stmt(&mut self, stmt: &ast::Stmt, checked: &[Stmt]) -> Checked<StmtKind> {
        let mut reads = Vec::new();
        let mut writes = Vec::new();
        walk_stmts(checked, &mut |e| {
            elementwise_reads(e, &mut reads);
            written_places(e, &mut writes);
        });
        // A nested statement lifted on its own stores its results when its loop ends.
        walk_probloops(checked, &mut |l| {
            for b in &l.outs {
                push_unique(&mut writes, b.place.clone());
            }
        });
        writes.retain(|w| w.ty.is_probabilistic());
        let mut ins = Vec::new();
        for p in reads.into_iter().chain(writes.iter().cloned()) {
            if matches!(p.ty, Type::Array(..)) {
                self.error(
                    "E0368",
                    "a statement with a probabilistic condition cannot run over a whole array of distributions",
                    p.span,
                    "name its elements in an explicit probloop",
                );
                return None;
            }
            push_unique(&mut ins, p);
        }
        let mut outs = Vec::new();
        for w in writes {
            push_unique(&mut outs, w);
        }
        self.lifted(ins, outs, true, |c| {
            let mut out = Vec::new();
            c.lifting = true;
            c.stmt(stmt, &mut out);
            Some(Block { stmts: out })
        })
    }

    /// Checks something only to learn what it reads: the diagnostics and `mut` markings it
    /// leaves are undone by [`Self::restore`].
    pub(super) fn speculate(&self) -> Speculation {
        Speculation {
            diagnostics: self.diagnostics.len(),
            mutations: self.mutation_log.len(),
        }
    }

    pub(super) fn restore(&mut self, s: Speculation) {
        self.diagnostics.truncate(s.diagnostics);
        for id in self.mutation_log.split_off(s.mutations) {
            if let Some(ctx) = self.func.as_mut() {
                ctx.locals[id.0 as usize].mutable = false;
            }
        }
    }
}

#[derive(Clone, Copy)]
pub(super) struct Speculation {
    diagnostics: usize,
    mutations: usize,
}

/// The type of the values a constant of `p` is made from: probfloat's are kept as `double`, so
/// that `x = 2.4` is a Dirac at 2.4 and not at the nearest `float`.
fn value_type(p: ProbTy) -> Type {
    if p.is_float() {
        Type::Double
    } else {
        p.dual()
    }
}

/// A constant converted at compile time, so the generated code shows `2.0`, not `2_i32 as f64`.
fn folded(e: Expr) -> Expr {
    let span = e.span;
    match &e.ty {
        Type::Double | Type::Float if !matches!(e.kind, ExprKind::Float(_)) => {
            match const_number(&e) {
                Some(v) => Expr {
                    kind: ExprKind::Float(v),
                    ty: e.ty,
                    span,
                },
                None => e,
            }
        }
        Type::Int(t) if !matches!(e.kind, ExprKind::Int(_)) => match const_value(&e) {
            Some(v) => Expr::int(t.wrap(v), *t, span),
            None => e,
        },
        _ => e,
    }
}

fn promote(p: ProbTy) -> ProbTy {
    if p.is_float() {
        ProbTy::Float
    } else {
        ProbTy::Int
    }
}

fn push_unique(list: &mut Vec<Expr>, place: Expr) {
    if !list.iter().any(|p| same_place(p, &place)) {
        list.push(place);
    }
}

/// The value of a constant number, integer or floating.
fn const_number(e: &Expr) -> Option<f64> {
    match &e.kind {
        ExprKind::Float(v) => Some(*v),
        ExprKind::Cast(inner) => const_number(inner),
        ExprKind::Unary(UnOp::Neg, inner) => const_number(inner).map(|v| -v),
        _ => const_value(e).map(|v| v as f64),
    }
}

/// The type of a probloop's "assigned" flags: 0, or which constant (see `Binding::constants`).
const FLAG: IntTy = IntTy::UChar;

/// Constants an out-variable may take before its accumulator looks values up after all.
const MAX_CONSTANTS: usize = 16;

/// The flag value for `write` (an assignment to `b`'s out-variable): the 1-based position of
/// its constant in `b.constants`, added if new; 1, and no constants, for any other write.
fn constant_slot(b: &mut Binding, write: &Expr) -> i128 {
    let value = match &write.kind {
        ExprKind::Assign(place, value) if matches!(place.kind, ExprKind::Local(id) if id == b.dual) => {
            recorded_constant(value)
        }
        _ => None,
    };
    let slot = match (&mut b.constants, value) {
        (Some(list), Some(v)) => match list.iter().position(|c| c.to_bits() == v.to_bits()) {
            Some(i) => Some(i + 1),
            None if list.len() < MAX_CONSTANTS => {
                list.push(v);
                Some(list.len())
            }
            None => None,
        },
        _ => None,
    };
    match slot {
        Some(slot) => slot as i128,
        None => {
            b.constants = None;
            1
        }
    }
}

/// The value an accumulator records for `e` assigned to an out-variable (`e` converted to its
/// type already), where the compiler can compute it exactly as the generated code will:
/// literals, negations and conversions, rounded to `float` where the type is `float`.
fn recorded_constant(e: &Expr) -> Option<f64> {
    let v = match &e.kind {
        ExprKind::Int(v) if v.unsigned_abs() <= 1 << 53 => *v as f64,
        ExprKind::Float(v) => *v,
        ExprKind::Unary(UnOp::Neg, a) => -recorded_constant(a)?,
        ExprKind::Cast(a) => {
            let v = recorded_constant(a)?;
            // C and Rust convert a floating value outside an integer type's range differently.
            if a.ty.is_floating() && matches!(e.ty, Type::Int(t) if t.wrap(v as i128) as f64 != v) {
                return None;
            }
            v
        }
        _ => return None,
    };
    let v = match &e.ty {
        Type::Int(t) if v.fract() == 0.0 => t.wrap(v as i128) as f64,
        Type::Float => v as f32 as f64,
        Type::Double => v,
        _ => return None,
    };
    v.is_finite().then_some(v + 0.0)
}

/// Whether `body` takes the address of local `id`.
fn address_taken(body: &Block, id: LocalId) -> bool {
    let mut taken = false;
    walk_block(body, &mut |e| {
        if let ExprKind::AddrOf(place) = &e.kind {
            taken |= root_local(place) == Some(id);
        }
    });
    taken
}

/// Two places that name the same object, by structure (spans aside).
pub(super) fn same_place(a: &Expr, b: &Expr) -> bool {
    match (&a.kind, &b.kind) {
        (ExprKind::Local(x), ExprKind::Local(y)) => x == y,
        (ExprKind::Global(x), ExprKind::Global(y)) => x == y,
        (ExprKind::Member(x, f), ExprKind::Member(y, g))
        | (ExprKind::Marginal(x, f), ExprKind::Marginal(y, g)) => f == g && same_place(x, y),
        (ExprKind::Index(x, i), ExprKind::Index(y, j)) => same_place(x, y) && same_value(i, j),
        (ExprKind::Deref(x), ExprKind::Deref(y)) => same_value(x, y),
        _ => false,
    }
}

fn same_value(a: &Expr, b: &Expr) -> bool {
    match (&a.kind, &b.kind) {
        (ExprKind::Int(x), ExprKind::Int(y)) => x == y,
        (ExprKind::Cast(x), ExprKind::Cast(y)) => a.ty == b.ty && same_value(x, y),
        (ExprKind::Binary(o, x1, x2), ExprKind::Binary(p, y1, y2)) => {
            o == p && same_value(x1, y1) && same_value(x2, y2)
        }
        (ExprKind::PtrOffset(x1, x2), ExprKind::PtrOffset(y1, y2)) => {
            same_value(x1, y1) && same_value(x2, y2)
        }
        _ => !a.has_side_effects() && same_place(a, b),
    }
}

fn place_root(place: &Expr) -> &Expr {
    match &place.kind {
        ExprKind::Index(base, _) | ExprKind::Member(base, _) | ExprKind::Marginal(base, _) => {
            place_root(base)
        }
        _ => place,
    }
}

fn root_local(place: &Expr) -> Option<LocalId> {
    match place_root(place).kind {
        ExprKind::Local(id) => Some(id),
        _ => None,
    }
}

/// The probabilistic places `e` reads value by value (operands of arithmetic, comparisons and
/// math functions), once per occurrence. Operands of whole-distribution operations (`#`,
/// `mean`, `probtrunc`, ...) are not among them.
fn elementwise_reads(e: &Expr, out: &mut Vec<Expr>) {
    match &e.kind {
        ExprKind::Local(_)
        | ExprKind::Global(_)
        | ExprKind::Index(..)
        | ExprKind::Member(..)
        | ExprKind::Deref(_)
            if e.ty.is_probabilistic() =>
        {
            out.push(e.clone())
        }
        ExprKind::Marginal(compound, _) if is_lvalue(compound) => out.push((**compound).clone()),
        ExprKind::Assign(_, value) | ExprKind::SetMarginal(_, _, value) => {
            elementwise_reads(value, out)
        }
        ExprKind::Bayes(..)
        | ExprKind::Inverse(_)
        | ExprKind::Trunc(..)
        | ExprKind::Mixture(..)
        | ExprKind::ProbStat(..)
        | ExprKind::ProbPrint(_) => {}
        _ => e
            .children()
            .into_iter()
            .for_each(|c| elementwise_reads(c, out)),
    }
}

/// The places `e` assigns (or lets escape by taking their address).
fn written_places(e: &Expr, out: &mut Vec<Expr>) {
    match &e.kind {
        ExprKind::Assign(place, _)
        | ExprKind::CompoundAssign(_, place, _, _)
        | ExprKind::IncDec { place, .. }
        | ExprKind::SetMarginal(place, _, _) => push_unique(out, (**place).clone()),
        ExprKind::AddrOf(place) | ExprKind::Decay(place) if is_lvalue(place) => {
            push_unique(out, (**place).clone())
        }
        _ => {}
    }
    for c in e.children() {
        written_places(c, out);
    }
}
