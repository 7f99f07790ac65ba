//! Function approximators (paper Section 3): `fa` declarations, `faconfigure`, `faset`, calls
//! of approximators and the training operator `<-`. The checker records each approximator's
//! configuration where `faconfigure` states it, so that a call's input and output are checked
//! against it and the call has the configured output's type.

use super::*;
use crate::sema::types::ProbTy;

/// Which approximator a place names, to look its configuration up.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(super) enum FaKey {
    Local(FunctionId, LocalId),
    Global(GlobalId),
}

impl Checker<'_> {
    /// `fa name;` and `fa name();` (the paper writes both) declare an approximator.
    /// For a local, the statement that registers it.
    pub(super) fn fa_declaration(
        &mut self,
        name: &ast::Name,
        declared: &Declared,
        span: Span,
    ) -> Option<Stmt> {
        let plain = match &declared.ty {
            Type::Fa => true,
            Type::Function(ft) => {
                ft.ret == Type::Fa && declared.params.as_ref().is_none_or(Vec::is_empty)
            }
            _ => false,
        };
        if !plain {
            self.error(
                "E0380",
                "an approximator is declared as `fa name;`: arrays of, pointers to and functions returning `fa` are not supported",
                name.span,
                "declare each approximator on its own",
            );
            return None;
        }
        let init = Init::Expr(Expr {
            kind: ExprKind::FaDeclare(name.text.to_string()),
            ty: Type::Fa,
            span: name.span,
        });
        if self.func.is_none() {
            let id = GlobalId(self.globals.len() as u32);
            self.globals.push(Global {
                name: name.text.to_string(),
                ty: Type::Fa,
                init,
                exposed: false,
                span,
            });
            self.global_consts.push(true);
            self.bind(name, Symbol::Global(id));
            return None;
        }
        self.check_redeclaration(name, &Type::Fa);
        let id = self.new_local(name.text.to_string(), Type::Fa, false);
        self.bind(name, Symbol::Local(id));
        Some(Stmt {
            kind: StmtKind::Let(id, init),
            line: self.line(span),
        })
    }

    fn fa_key(&self, place: &Expr) -> Option<FaKey> {
        match place.kind {
            ExprKind::Local(id) => Some(FaKey::Local(self.func.as_ref()?.id, id)),
            ExprKind::Global(id) => Some(FaKey::Global(id)),
            _ => None,
        }
    }

    /// The approximator an argument names: `&f` or `f`.
    fn fa_argument(&mut self, arg: &ast::Expr, builtin: &str) -> Checked<Expr> {
        let inner = match &arg.kind {
            ast::ExprKind::Unary(UnaryOp::AddrOf, inner) => inner,
            _ => arg,
        };
        let fa = self.expr(inner)?;
        if fa.ty != Type::Fa {
            let shown = self.show(&fa.ty);
            self.error(
                "E0381",
                format!("`{builtin}` needs an approximator declared with `fa`, not `{shown}`"),
                fa.span,
                "not an approximator",
            );
            return None;
        }
        Some(fa)
    }

    /// A constant argument of `faconfigure` or `faset` that must be one of `names`.
    fn fa_code(&mut self, arg: &ast::Expr, names: &[&str], what: &str) -> Checked<usize> {
        let value = self.rvalue(arg)?;
        let code = const_value(&value).and_then(|v| usize::try_from(v).ok());
        match code {
            Some(c) if c < names.len() => Some(c),
            _ => {
                self.error(
                    "E0382",
                    format!("the {what} must be one of {}", names.join(", ")),
                    arg.span,
                    "not one of these constants",
                );
                None
            }
        }
    }

    fn fa_dimension(&mut self, arg: &ast::Expr) -> Checked<u64> {
        let value = self.rvalue(arg)?;
        match const_value(&value) {
            Some(n) if n >= 1 => Some(n as u64),
            _ => {
                self.error(
                    "E0382",
                    "an approximator's dimensions must be positive integer constants",
                    arg.span,
                    "not a positive constant",
                );
                None
            }
        }
    }

    /// `faconfigure`, `faset` and calls of approximators; `None` if `name` is none of them.
    pub(super) fn learn_call(
        &mut self,
        name: &ast::Name,
        args: &[ast::Expr],
        span: Span,
    ) -> Option<Checked<Expr>> {
        match &*name.text {
            "faconfigure" if self.lookup("faconfigure").is_none() => {
                Some(self.faconfigure(args, span))
            }
            "faset" if self.lookup("faset").is_none() => Some(self.faset(args, span)),
            _ => match self.lookup(&name.text) {
                Some(Symbol::Local(_) | Symbol::Global(_)) => {
                    let callee = ast::Expr {
                        kind: ast::ExprKind::Ident(name.clone()),
                        span: name.span,
                    };
                    let fa = self.expr(&callee);
                    match fa {
                        Some(fa) if fa.ty == Type::Fa => Some(self.fa_call(fa, args, span)),
                        _ => None,
                    }
                }
                _ => None,
            },
        }
    }

    fn faconfigure(&mut self, args: &[ast::Expr], span: Span) -> Checked<Expr> {
        if !self.arity_ok("faconfigure", args, 6, 7, span) {
            return None;
        }
        let fa = self.fa_argument(&args[0], "faconfigure")?;
        const KINDS: [&str; 4] = ["NEURONET", "RADIALBASIS", "POLYNOMIAL", "LINEAR"];
        const ELEMS: [&str; 5] = ["FLOAT", "PROBFLOAT", "PROBINT", "PROBCHAR", "PROBBOOL"];
        let kind = self.fa_code(&args[1], &KINDS, "approximator type");
        let in_dim = self.fa_dimension(&args[2]);
        let in_elem = self.fa_code(&args[3], &ELEMS, "input type");
        let out_dim = self.fa_dimension(&args[4]);
        let out_elem = self.fa_code(&args[5], &ELEMS, "output type");
        let mut extras = Vec::new();
        for arg in &args[6..] {
            let value = self.rvalue(arg)?;
            extras.push(self.assign_convert(value, &Type::Double, "argument")?);
        }
        let config = FaConfig {
            kind: [
                FaKind::NeuroNet,
                FaKind::RadialBasis,
                FaKind::Polynomial,
                FaKind::Linear,
            ][kind?],
            in_dim: in_dim?,
            in_elem: elem(in_elem?),
            out_dim: out_dim?,
            out_elem: elem(out_elem?),
        };
        if let Some(key) = self.fa_key(&fa) {
            self.fa_configs.insert(key, config);
        }
        Some(Expr {
            kind: ExprKind::FaConfigure(Box::new(fa), config, extras),
            ty: Type::Void,
            span,
        })
    }

    fn faset(&mut self, args: &[ast::Expr], span: Span) -> Checked<Expr> {
        if !self.arity_ok("faset", args, 3, 3, span) {
            return None;
        }
        let fa = self.fa_argument(&args[0], "faset")?;
        const PARAMS: [&str; 6] = [
            "step_size",
            "momentum",
            "params_init_range",
            "min_gradient",
            "max_gradient",
            "learning_flag",
        ];
        let param = self.fa_code(&args[1], &PARAMS, "parameter")?;
        let value = self.rvalue(&args[2])?;
        let value = self.assign_convert(value, &Type::Double, "argument")?;
        let param = [
            FaParam::StepSize,
            FaParam::Momentum,
            FaParam::ParamsInitRange,
            FaParam::MinGradient,
            FaParam::MaxGradient,
            FaParam::LearningFlag,
        ][param];
        Some(Expr {
            kind: ExprKind::FaSet(Box::new(fa), param, Box::new(value)),
            ty: Type::Void,
            span,
        })
    }

    fn fa_call(&mut self, fa: Expr, args: &[ast::Expr], span: Span) -> Checked<Expr> {
        self.fa_call_into(fa, args, span, None)
    }

    /// A call whose result is stored whole in `into` (a compound, for a joint output).
    fn fa_call_into(
        &mut self,
        fa: Expr,
        args: &[ast::Expr],
        span: Span,
        into: Option<&Type>,
    ) -> Checked<Expr> {
        let name = self.place_name(&fa);
        if args.len() != 1 {
            self.error(
                "E0321",
                format!("the approximator `{name}` takes one argument (its input vector), but {} were given", args.len()),
                span,
                "in this call",
            );
            return None;
        }
        let Some(config) = self
            .fa_key(&fa)
            .and_then(|k| self.fa_configs.get(&k).copied())
        else {
            self.error(
                "E0383",
                format!("the approximator `{name}` is used before `faconfigure` configures it"),
                fa.span,
                "configure it first, with constant types and dimensions",
            );
            return None;
        };
        let input = self.expr(&args[0])?;
        self.fa_input(&input, config, &name)?;
        let ty = match (self.fa_output_type(config), into) {
            (Some(ty), _) => ty,
            (None, Some(compound)) => compound.clone(),
            (None, None) => {
                self.error(
                    "E0387",
                    format!("`{name}` has a joint output of {} distributions: assign it whole to a compound of as many fields, `c = {name}(x);`", config.out_dim),
                    span,
                    "used inside an expression",
                );
                return None;
            }
        };
        Some(Expr {
            kind: ExprKind::FaCall(Box::new(fa), Box::new(input)),
            ty,
            span,
        })
    }

    /// The input must have the configured dimension: a float array (or a float, for one
    /// dimension), or a compound of distributions (or one distribution).
    fn fa_input(&mut self, input: &Expr, config: FaConfig, name: &str) -> Checked<()> {
        let n = config.in_dim;
        let (ok, expected) = match config.in_elem {
            FaElem::Float => (
                match &input.ty {
                    Type::Array(t, Some(m)) => t.is_floating() && *m == n,
                    t => n == 1 && t.is_arithmetic(),
                },
                format!("a float array of {n}"),
            ),
            _ => (
                match &input.ty {
                    Type::Compound(id) => self.structs[id.0 as usize].fields.len() as u64 == n,
                    Type::Prob(_) => n == 1,
                    _ => false,
                },
                if n == 1 {
                    "a distribution".to_string()
                } else {
                    format!("a compound of {n} distributions")
                },
            ),
        };
        if !ok {
            let shown = self.show(&input.ty);
            self.error(
                "E0384",
                format!("`{name}` is configured for {expected} as input, not `{shown}`"),
                input.span,
                format!("this is `{shown}`"),
            );
            return None;
        }
        Some(())
    }

    /// `None` for a joint probabilistic output, whose compound type the assignment gives.
    fn fa_output_type(&self, config: FaConfig) -> Option<Type> {
        Some(match (config.out_elem, config.out_dim) {
            (FaElem::Float, 1) => Type::Double,
            (FaElem::Float, n) => Type::Array(Box::new(Type::Float), Some(n)),
            (_, n) if n > 1 => return None,
            (FaElem::ProbFloat, _) => Type::Prob(ProbTy::Float),
            (FaElem::ProbInt, _) => Type::Prob(ProbTy::Int),
            (FaElem::ProbChar, _) => Type::Prob(ProbTy::Char),
            (FaElem::ProbBool, _) => Type::Prob(ProbTy::Bool),
        })
    }

    /// `y = f(x);` with `y` a float array: an approximator's outputs are the one array value
    /// CES assigns. `None` if this is not such an assignment.
    pub(super) fn fa_array_assign(
        &mut self,
        place: &ast::Expr,
        value: &ast::Expr,
        span: Span,
    ) -> Option<Checked<Expr>> {
        let ast::ExprKind::Call(callee, call_args) = &value.kind else {
            return None;
        };
        let ast::ExprKind::Ident(name) = &callee.kind else {
            return None;
        };
        let key = match self.lookup(&name.text)? {
            Symbol::Local(id) => FaKey::Local(self.func.as_ref()?.id, *id),
            Symbol::Global(id) => FaKey::Global(*id),
            _ => return None,
        };
        let config = *self.fa_configs.get(&key)?;
        if config.out_dim == 1 {
            return None;
        }
        if config.out_elem != FaElem::Float {
            return Some(self.fa_joint_assign(place, callee, call_args, config, span));
        }
        let y = self.expr(place);
        let out = self.expr(value);
        let (y, out) = (y?, out?);
        let same_length = matches!((&y.ty, &out.ty),
            (Type::Array(e, n), Type::Array(_, m)) if e.is_floating() && n == m);
        if !is_lvalue(&y) || !same_length {
            let (sy, so) = (self.show(&y.ty), self.show(&out.ty));
            self.error(
                "E0384",
                format!("the approximator's output is `{so}`, which cannot be stored in `{sy}`"),
                y.span,
                "needs a float array of the output's dimension",
            );
            return Some(None);
        }
        self.mark_mutated(&y, false);
        let ty = y.ty.clone();
        Some(Some(Expr {
            kind: ExprKind::Assign(Box::new(y), Box::new(out)),
            ty,
            span,
        }))
    }

    /// `c = f(x);` with a joint probabilistic output: `c` is a compound of `out_dim` fields of
    /// the output's kind.
    fn fa_joint_assign(
        &mut self,
        place: &ast::Expr,
        callee: &ast::Expr,
        args: &[ast::Expr],
        config: FaConfig,
        span: Span,
    ) -> Checked<Expr> {
        let y = self.expr(place)?;
        let fits = match &y.ty {
            Type::Compound(id) => {
                let fields = &self.structs[id.0 as usize].fields;
                fields.len() as u64 == config.out_dim
                    && fields.iter().all(|f| {
                        (f.ty == Type::Prob(ProbTy::Float))
                            == (config.out_elem == FaElem::ProbFloat)
                    })
            }
            _ => false,
        };
        if !is_lvalue(&y) || !fits {
            let shown = self.show(&y.ty);
            let kind = if config.out_elem == FaElem::ProbFloat {
                "probfloat"
            } else {
                "integer distributions"
            };
            self.error(
                "E0384",
                format!(
                    "the approximator's joint output of {} {kind} cannot be stored in `{shown}`",
                    config.out_dim
                ),
                y.span,
                "needs a compound of as many fields of that kind",
            );
            return None;
        }
        let fa = self.expr(callee)?;
        let ty = y.ty.clone();
        let out = self.fa_call_into(fa, args, span, Some(&ty))?;
        self.mark_mutated(&y, false);
        Some(Expr {
            kind: ExprKind::Assign(Box::new(y), Box::new(out)),
            ty,
            span,
        })
    }

    /// `place <- target;`: the error metric of eq. (26) between what `place` holds and the
    /// target, of the same dimension.
    pub(super) fn train(&mut self, place: &ast::Expr, target: &ast::Expr) -> Checked<StmtKind> {
        let y = self.expr(place)?;
        // An array target keeps its length: it is not decayed to a pointer.
        let t = self.expr(target)?;
        let dim = |c: &Self, ty: &Type| -> Option<u64> {
            match ty {
                Type::Array(e, Some(n)) if e.is_arithmetic() => Some(*n),
                Type::Compound(id) => Some(c.structs[id.0 as usize].fields.len() as u64),
                // A record of numbers, as BaLL's `pose <- data[n].target`.
                Type::Struct(id) => {
                    let fields = &c.structs[id.0 as usize].fields;
                    fields
                        .iter()
                        .all(|f| f.ty.is_arithmetic())
                        .then_some(fields.len() as u64)
                }
                t if t.is_arithmetic() || matches!(t, Type::Prob(_)) => Some(1),
                _ => None,
            }
        };
        if !is_lvalue(&y) || dim(self, &y.ty).is_none() {
            let shown = self.show(&y.ty);
            self.error(
                "E0385",
                format!("the training operator needs a variable holding a number, an array or a distribution, not `{shown}`"),
                y.span,
                "trained here",
            );
            return None;
        }
        if dim(self, &y.ty) != dim(self, &t.ty) {
            let (sy, st) = (self.show(&y.ty), self.show(&t.ty));
            let d = Diagnostic::error(
                "E0386",
                format!("`<-` needs a target of the trained variable's dimension: `{sy}` and `{st}` differ"),
                t.span,
                format!("this is `{st}`"),
            )
            .with_secondary(y.span, format!("this is `{sy}`"));
            self.diagnostics.push(d);
            return None;
        }
        Some(StmtKind::Train(y, t))
    }
}

fn elem(code: usize) -> FaElem {
    [
        FaElem::Float,
        FaElem::ProbFloat,
        FaElem::ProbInt,
        FaElem::ProbChar,
        FaElem::ProbBool,
    ][code]
}
