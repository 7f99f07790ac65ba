//! Function approximators and training: `fa` handles, `faconfigure`, `faset`, calls of
//! approximators and `<-` become calls of `ces_runtime::learn`. In a learning program the
//! masses of every distribution are `learn::Dual`s, so gradients flow through all of them.

use super::*;
use crate::sema::types::ProbTy;

impl Gen<'_> {
    /// The mass type of distributions: plain probabilities, or dual numbers when learning.
    pub(super) fn mass_type(&self) -> &'static str {
        if self.program.learning {
            "learn::Dual"
        } else {
            "f64"
        }
    }

    /// A probability written as `f64` text, as a mass.
    pub(super) fn mass(&self, p: String) -> String {
        if self.program.learning {
            format!("learn::Dual::from({p})")
        } else {
            p
        }
    }

    pub(super) fn learn_value(&mut self, e: &Expr, scope: Option<&FnScope>) -> Code {
        match &e.kind {
            ExprKind::FaDeclare(name) => code(format!("learn::declare({name:?})"), Prec::Postfix),
            ExprKind::FaConfigure(fa, config, extras) => {
                let fa = self.value(fa, scope).text;
                let extras: Vec<String> =
                    extras.iter().map(|x| self.value(x, scope).text).collect();
                let call = format!(
                    "learn::configure({fa}, learn::FaKind::{:?}, {}, learn::Elem::{:?}, {}, learn::Elem::{:?}, &[{}])",
                    config.kind,
                    config.in_dim,
                    config.in_elem,
                    config.out_dim,
                    config.out_elem,
                    extras.join(", ")
                );
                self.fallible(call)
            }
            ExprKind::FaSet(fa, param, value) => {
                let fa = self.value(fa, scope).text;
                let value = self.value(value, scope).text;
                self.fallible(format!(
                    "learn::set({fa}, learn::Param::{param:?}, {value})"
                ))
            }
            ExprKind::FaCall(fa, input) => {
                let fa = self.value(fa, scope).text;
                let input = self.fa_input(input, scope);
                let line = self.line;
                let eval = |which: &str| {
                    format!("learn::eval_{which}({fa}, &{input}).or_fault(SOURCE, {line})")
                };
                let text = match &e.ty {
                    Type::Grad => format!("{}.swap_remove(0)", eval("floats")),
                    Type::Array(_, Some(n)) => format!(
                        "{{ let out_ = {}; std::array::from_fn::<_, {n}, _>(|i| out_[i].clone()) }}",
                        eval("floats")
                    ),
                    Type::Compound(_) => eval("compound"),
                    Type::Prob(ProbTy::Float) => eval("prob_float"),
                    Type::Prob(_) => eval("prob_int"),
                    _ => unreachable!("checked: approximator outputs"),
                };
                code(text, Prec::Postfix)
            }
            _ => unreachable!("only learning expressions"),
        }
    }

    /// An approximator's input: dual numbers for conventional inputs, or a distribution.
    fn fa_input(&mut self, input: &Expr, scope: Option<&FnScope>) -> String {
        let v = self.value(input, scope);
        match &input.ty {
            Type::Array(e, _) if **e == Type::Grad => {
                format!("learn::FaInput::Floats(&{})", v.at(Prec::Unary))
            }
            Type::Array(..) => format!(
                "learn::FaInput::Floats(&{}.map(|x| learn::Dual::from(x as f64)))",
                v.at(Prec::Postfix)
            ),
            Type::Grad => format!("learn::FaInput::Floats(&[{}])", v.text),
            Type::Prob(ProbTy::Float) => {
                format!("learn::FaInput::ProbFloat(&{})", v.at(Prec::Unary))
            }
            Type::Prob(_) => format!("learn::FaInput::ProbInt(&{})", v.at(Prec::Unary)),
            Type::Compound(_) => format!("learn::FaInput::Compound(&{})", v.at(Prec::Unary)),
            _ => format!(
                "learn::FaInput::Floats(&[learn::Dual::from({} as f64)])",
                v.at(Prec::Cast)
            ),
        }
    }

    /// `place <- target;`: the error of eq. (26), then a gradient step.
    pub(super) fn train(&mut self, place: &Expr, target: &Expr, scope: &FnScope, out: &mut String) {
        let s = Some(scope);
        let trainable = matches!(place.ty, Type::Grad | Type::Prob(_) | Type::Compound(_))
            || matches!(&place.ty, Type::Array(e, _) if **e == Type::Grad);
        if !trainable {
            let _ = writeln!(
                out,
                "// line {}: `<-` has no effect: nothing here depends on an approximator",
                self.line
            );
            return;
        }
        let mut prelude = String::new();
        let y = self.place(place, s, &mut prelude).text;
        let t = self.value(target, s);
        let t = match &target.ty {
            Type::Array(..) => format!("{}.map(|x| x as f64)[..]", t.at(Prec::Postfix)),
            Type::Struct(id) => {
                let record = t.at(Prec::Postfix);
                let fields = &self.structs()[id.0 as usize].fields;
                let names: Vec<&str> = match &place.ty {
                    // Fields are matched by name where the compound's all appear, else in order.
                    Type::Compound(c) => {
                        let wanted: Vec<&str> = self.structs()[c.0 as usize]
                            .fields
                            .iter()
                            .map(|f| f.name.as_str())
                            .collect();
                        if wanted.iter().all(|w| fields.iter().any(|f| f.name == *w)) {
                            wanted
                        } else {
                            fields.iter().map(|f| f.name.as_str()).collect()
                        }
                    }
                    _ => fields.iter().map(|f| f.name.as_str()).collect(),
                };
                let items: Vec<String> = names
                    .iter()
                    .map(|n| format!("{record}.{} as f64", rust_name(n)))
                    .collect();
                format!("[{}][..]", items.join(", "))
            }
            ty if ty.is_arithmetic() => format!("({} as f64)", t.at(Prec::Cast)),
            _ => t.text,
        };
        let y = if matches!(place.ty, Type::Array(..)) {
            format!("{y}[..]")
        } else {
            y
        };
        // Named, so that a training workflow can report each trained variable's error.
        let name = self
            .variable_name(place, scope)
            .unwrap_or_else(|| format!("line {}", self.line));
        let mut train = format!(
            "learn::train_named({name:?}, &{y}, &{t}).or_fault(SOURCE, {})",
            self.line
        );
        if let Some(target) = self.hal_target(target, scope) {
            // No label this frame (a replayed log without one, or a live run): no step, but
            // the trace still sees the variable, so that its frames stay in step with a log.
            train = format!(
                "if robot::hal::labelled({target:?}) {{ {train}; }} else {{ learn::trace_unlabelled({name:?}, &{y}); }}"
            );
        }
        if prelude.is_empty() {
            let _ = writeln!(out, "{train};");
        } else {
            let _ = writeln!(out, "{{ {prelude}{train}; }}");
        }
    }
}
