//! The checker: walks the AST once, resolving names in C's scopes, typing every expression and
//! making every implicit conversion explicit, and reports what C forbids.

use super::ir::*;
use super::types::{size_align, CType, Field, FunctionType, IntTy, StructDef, StructId, Type, INT};
use crate::diagnostic::Diagnostic;
use crate::source::{SourceMap, Span};
use crate::syntax::ast::{
    self, BinaryOp, DeclSpecifierKind as Spec, StmtKind as S, TypeSpecifier as TS, UnaryOp,
};
use std::collections::HashMap;
use std::rc::Rc;

mod learn;
mod prob;
mod robot;
use learn::FaKey;
use prob::{ProbScope, RESOLUTION};

/// Checks a translation unit. Errors are collected and checking goes on, so that one run reports
/// as many independent mistakes as it can.
/// `ces`: the CES extensions' names (`mean`, `UNIFORM1D`, ...) are known.
pub fn check(
    unit: &ast::TranslationUnit,
    sources: &SourceMap,
    ces: bool,
) -> Result<(Program, Vec<Diagnostic>), Vec<Diagnostic>> {
    let mut checker = Checker {
        sources,
        ces,
        prob_scopes: Vec::new(),
        lifting: false,
        mutation_log: Vec::new(),
        diagnostics: Vec::new(),
        structs: Vec::new(),
        globals: Vec::new(),
        global_consts: Vec::new(),
        functions: Vec::new(),
        defined: Vec::new(),
        calls: Vec::new(),
        scopes: vec![Scope::default()],
        func: None,
        fa_configs: HashMap::new(),
    };
    for item in &unit.items {
        match item {
            ast::ExternalDecl::Function(f) => checker.function_def(f),
            ast::ExternalDecl::Declaration(d) => checker.declaration(d, None),
        }
    }
    checker.finish()
}

#[derive(Clone, Debug)]
enum Symbol {
    Local(LocalId),
    Global(GlobalId),
    Function(FunctionId),
    EnumConst(i128),
    Typedef(Type),
}

#[derive(Default)]
struct Scope {
    names: HashMap<Rc<str>, Symbol>,
    tags: HashMap<Rc<str>, Tag>,
}

#[derive(Clone, Copy)]
enum Tag {
    Struct(StructId),
    Enum,
}

/// State while checking one function body.
struct FnCtx {
    id: FunctionId,
    ret: Type,
    locals: Vec<Local>,
    const_locals: Vec<bool>,
    loops: u32,
    switches: Vec<SwitchCtx>,
}

#[derive(Default)]
struct SwitchCtx {
    values: Vec<i128>,
    has_default: bool,
}

struct Checker<'a> {
    sources: &'a SourceMap,
    ces: bool,
    /// The probloops around the statement being checked, innermost last.
    prob_scopes: Vec<ProbScope>,
    /// The statement being checked is the body of a lifted statement: its condition must not
    /// be probabilistic any more.
    lifting: bool,
    /// Locals marked `mut`, in order, so that a speculative check can be undone.
    mutation_log: Vec<LocalId>,
    diagnostics: Vec<Diagnostic>,
    structs: Vec<StructDef>,
    globals: Vec<Global>,
    global_consts: Vec<bool>,
    functions: Vec<Function>,
    defined: Vec<bool>,
    /// Caller and callee of every call, to find which functions need the program state.
    calls: Vec<(FunctionId, FunctionId)>,
    scopes: Vec<Scope>,
    func: Option<FnCtx>,
    /// What `faconfigure` said about each approximator, in source order.
    fa_configs: HashMap<FaKey, FaConfig>,
}

/// What declaration specifiers say, apart from the declarators.
struct Base {
    ty: Type,
    storage: Option<ast::StorageClass>,
    is_const: bool,
}

/// A declarator applied to a base type.
struct Declared {
    name: Option<ast::Name>,
    ty: Type,
    /// Parameter names and types when the declarator declares a function directly.
    params: Option<Vec<(Option<ast::Name>, Type)>>,
}

type Checked<T> = Option<T>;

impl<'a> Checker<'a> {
    fn error(
        &mut self,
        code: &'static str,
        message: impl Into<String>,
        span: Span,
        label: impl Into<String>,
    ) {
        self.diagnostics
            .push(Diagnostic::error(code, message, span, label));
    }

    fn show(&self, ty: &Type) -> String {
        CType {
            ty,
            structs: &self.structs,
        }
        .to_string()
    }

    fn line(&self, span: Span) -> u32 {
        self.sources.line(span)
    }

    fn is_system(&self, span: Span) -> bool {
        self.sources.file(span.file).is_system
    }

    fn finish(mut self) -> Result<(Program, Vec<Diagnostic>), Vec<Diagnostic>> {
        let main = self
            .functions
            .iter()
            .position(|f| f.name == "main")
            .map(|i| FunctionId(i as u32));
        for (i, f) in self.functions.iter().enumerate() {
            if !f.is_system
                && !self.defined[i]
                && self.calls.iter().any(|(_, callee)| callee.0 as usize == i)
            {
                let d = Diagnostic::error(
                    "E0230",
                    format!(
                        "function `{}` is declared and called but never defined",
                        f.name
                    ),
                    f.span,
                    "declared here",
                );
                self.diagnostics.push(d);
            }
        }
        // A function needs the program state if it touches a global or calls one that does.
        let mut changed = true;
        while changed {
            changed = false;
            for &(caller, callee) in &self.calls {
                if self.functions[callee.0 as usize].uses_state
                    && !self.functions[caller.0 as usize].uses_state
                {
                    self.functions[caller.0 as usize].uses_state = true;
                    changed = true;
                }
            }
        }
        if self.diagnostics.iter().any(Diagnostic::is_error) {
            return Err(self.diagnostics);
        }
        let mut program = Program {
            structs: self.structs,
            globals: self.globals,
            functions: self.functions,
            main,
            learning: false,
        };
        let mut warnings = self.diagnostics;
        warnings.extend(super::grad::differentiate(&mut program));
        super::trained::mark_untrained_probloops(&mut program);
        warnings.extend(super::lint::independence(&program));
        super::hoist::hoist_invariants(&mut program);
        Ok((program, warnings))
    }

    // ---- scopes ----

    fn lookup(&self, name: &str) -> Option<&Symbol> {
        self.scopes.iter().rev().find_map(|s| s.names.get(name))
    }

    fn lookup_tag(&self, name: &str) -> Option<Tag> {
        self.scopes
            .iter()
            .rev()
            .find_map(|s| s.tags.get(name).copied())
    }

    fn bind(&mut self, name: &ast::Name, symbol: Symbol) {
        let scope = self
            .scopes
            .last_mut()
            .expect("the file scope is never popped");
        scope.names.insert(name.text.clone(), symbol);
    }

    /// Reports a second declaration of the same name in one scope, unless both declare the same
    /// function or global (C allows repeating those).
    fn check_redeclaration(&mut self, name: &ast::Name, ty: &Type) -> Option<Symbol> {
        let existing = self
            .scopes
            .last()
            .expect("file scope")
            .names
            .get(&name.text)
            .cloned()?;
        let compatible = match &existing {
            Symbol::Function(id) => Type::Function(Box::new(self.fn_type(*id))) == *ty,
            Symbol::Global(id) => self.globals[id.0 as usize].ty == *ty && self.func.is_none(),
            _ => false,
        };
        if !compatible {
            self.error(
                "E0201",
                format!("redefinition of `{}`", name.text),
                name.span,
                "already declared in this scope",
            );
        }
        Some(existing)
    }

    fn fn_type(&self, id: FunctionId) -> FunctionType {
        let f = &self.functions[id.0 as usize];
        let params = f
            .params
            .iter()
            .map(|p| f.locals[p.0 as usize].ty.clone())
            .collect();
        FunctionType {
            ret: f.ret.clone(),
            params: Some(params),
            variadic: f.variadic,
        }
    }

    // ---- declarations ----

    fn base_type(&mut self, specs: &ast::DeclSpecifiers, implicit_int: bool) -> Checked<Base> {
        let mut storage = None;
        let mut is_const = false;
        let (mut longs, mut shorts, mut signed, mut unsigned) = (0, 0, false, false);
        let mut keyword: Option<(&'static str, Span)> = None;
        let mut named: Option<Type> = None;
        for spec in &specs.items {
            let span = spec.span;
            match &spec.kind {
                Spec::Storage(s) => storage = Some(*s),
                Spec::Qualifier(ast::Qualifier::Const) => is_const = true,
                Spec::Qualifier(_) => {}
                Spec::Type(TS::Long) => longs += 1,
                Spec::Type(TS::Short) => shorts += 1,
                Spec::Type(TS::Signed) => signed = true,
                Spec::Type(TS::Unsigned) => unsigned = true,
                Spec::Type(t) => {
                    let word = match t {
                        TS::Void => "void",
                        TS::Char => "char",
                        TS::Int => "int",
                        TS::Float => "float",
                        TS::Double => "double",
                        TS::Bool => "_Bool",
                        _ => "",
                    };
                    if !word.is_empty() {
                        if keyword.is_some() || named.is_some() {
                            self.error(
                                "E0202",
                                "two or more data types in declaration",
                                span,
                                "second type here",
                            );
                            return None;
                        }
                        keyword = Some((word, span));
                        continue;
                    }
                    if keyword.is_some() || named.is_some() {
                        self.error(
                            "E0202",
                            "two or more data types in declaration",
                            span,
                            "second type here",
                        );
                        return None;
                    }
                    named = Some(self.named_type(t, span)?);
                }
            }
        }
        let modifiers = longs + shorts > 0 || signed || unsigned;
        if let Some(ty) = named {
            if modifiers {
                self.error(
                    "E0202",
                    "`long`, `short`, `signed` or `unsigned` cannot modify this type",
                    specs.span,
                    "here",
                );
                return None;
            }
            return Some(Base {
                ty,
                storage,
                is_const,
            });
        }
        let word = keyword.map(|(w, _)| w);
        let int = |t| Type::Int(t);
        let ty = match (word, longs, shorts, signed, unsigned) {
            (Some("void"), 0, 0, false, false) => Type::Void,
            (Some("float"), 0, 0, false, false) => Type::Float,
            (Some("double"), 0, 0, false, false) => Type::Double,
            (Some("double"), 1, 0, false, false) => {
                self.error(
                    "E0203",
                    "`long double` is not supported",
                    specs.span,
                    "not supported",
                );
                return None;
            }
            (Some("_Bool"), 0, 0, false, false) => int(IntTy::Bool),
            (Some("char"), 0, 0, false, false) => int(IntTy::Char),
            (Some("char"), 0, 0, true, false) => int(IntTy::SChar),
            (Some("char"), 0, 0, false, true) => int(IntTy::UChar),
            (Some("int") | None, 0, 1, _, u) => int(if u { IntTy::UShort } else { IntTy::Short }),
            (Some("int") | None, 1, 0, _, u) => int(if u { IntTy::ULong } else { IntTy::Long }),
            (Some("int") | None, 2, 0, _, u) => {
                int(if u { IntTy::ULongLong } else { IntTy::LongLong })
            }
            (Some("int"), 0, 0, _, u) => int(if u { IntTy::UInt } else { IntTy::Int }),
            (None, 0, 0, s, u) if s || u || implicit_int || storage.is_some() || is_const => {
                int(if u { IntTy::UInt } else { IntTy::Int })
            }
            (None, 0, 0, false, false) => {
                self.error(
                    "E0204",
                    "declaration has no type",
                    specs.span,
                    "expected a type such as `int`",
                );
                return None;
            }
            _ => {
                self.error(
                    "E0202",
                    "invalid combination of type specifiers",
                    specs.span,
                    "these do not form a C type",
                );
                return None;
            }
        };
        if signed && unsigned {
            self.error(
                "E0202",
                "both `signed` and `unsigned` in declaration",
                specs.span,
                "here",
            );
            return None;
        }
        Some(Base {
            ty,
            storage,
            is_const,
        })
    }

    fn named_type(&mut self, spec: &TS, span: Span) -> Checked<Type> {
        match spec {
            TS::TypedefName(name) => match self.lookup(&name.text) {
                Some(Symbol::Typedef(ty)) => Some(ty.clone()),
                _ => {
                    self.error(
                        "E0205",
                        format!("`{}` is not a type", name.text),
                        name.span,
                        "not a type name here",
                    );
                    None
                }
            },
            TS::Struct(s) => self.struct_type(s),
            TS::Enum(e) => self.enum_type(e),
            TS::Union(_) => {
                self.error(
                    "E0206",
                    "unions are not supported by cesc",
                    span,
                    "not supported",
                );
                None
            }
            TS::Prob(kind) => Some(Type::Prob(prob::prob_ty(*kind))),
            TS::Compound(spec) => self.compound_type(spec),
            TS::Fa => Some(Type::Fa),
            _ => unreachable!("keyword types are handled by base_type"),
        }
    }

    fn struct_type(&mut self, spec: &ast::StructSpec) -> Checked<Type> {
        let is_system = self.is_system(spec.span);
        let Some(fields) = &spec.fields else {
            let tag = spec
                .tag
                .as_ref()
                .expect("the grammar requires a tag without a body");
            if let Some(Tag::Struct(id)) = self.lookup_tag(&tag.text) {
                return Some(Type::Struct(id));
            }
            return Some(Type::Struct(self.new_struct(Some(tag), is_system)));
        };
        // A definition: reuse a forward declaration from this scope, so `struct node *next` inside
        // `struct node { ... }` refers to the struct being defined.
        let in_scope = spec.tag.as_ref().and_then(|t| {
            self.scopes
                .last()
                .expect("scope")
                .tags
                .get(&t.text)
                .copied()
        });
        let id = match in_scope {
            Some(Tag::Struct(id)) if !self.structs[id.0 as usize].complete => id,
            Some(_) => {
                let tag = spec.tag.as_ref().expect("in scope by tag");
                self.error(
                    "E0201",
                    format!("redefinition of `struct {}`", tag.text),
                    tag.span,
                    "already defined",
                );
                return None;
            }
            None => self.new_struct(spec.tag.as_ref(), is_system),
        };
        let mut checked = Vec::new();
        for field in fields {
            let base = self.base_type(&field.specifiers, false)?;
            for d in &field.declarators {
                let declared = self.declarator(base.ty.clone(), d)?;
                let name = declared.name.expect("struct fields are named");
                if checked.iter().any(|f: &Field| f.name == *name.text) {
                    self.error(
                        "E0201",
                        format!("duplicate member `{}`", name.text),
                        name.span,
                        "declared twice",
                    );
                }
                if !self.is_complete(&declared.ty) {
                    let what = self.show(&declared.ty);
                    self.error(
                        "E0208",
                        format!("field `{}` has incomplete type `{what}`", name.text),
                        name.span,
                        "incomplete",
                    );
                    return None;
                }
                checked.push(Field {
                    name: name.text.to_string(),
                    ty: declared.ty,
                });
            }
        }
        let def = &mut self.structs[id.0 as usize];
        def.fields = checked;
        def.complete = true;
        Some(Type::Struct(id))
    }

    fn new_struct(&mut self, tag: Option<&ast::Name>, is_system: bool) -> StructId {
        let id = StructId(self.structs.len() as u32);
        let name = match tag {
            Some(t) => t.text.to_string(),
            None => format!("anonymous_{}", id.0),
        };
        self.structs.push(StructDef {
            name,
            fields: Vec::new(),
            complete: false,
            is_system,
            compound_dual: None,
        });
        if let Some(tag) = tag {
            self.scopes
                .last_mut()
                .expect("scope")
                .tags
                .insert(tag.text.clone(), Tag::Struct(id));
        }
        id
    }

    fn enum_type(&mut self, spec: &ast::EnumSpec) -> Checked<Type> {
        let Some(enumerators) = &spec.enumerators else {
            let tag = spec.tag.as_ref().expect("tag");
            if self.lookup_tag(&tag.text).is_none() {
                self.error(
                    "E0209",
                    format!("unknown `enum {}`", tag.text),
                    tag.span,
                    "not declared",
                );
            }
            return Some(INT);
        };
        if let Some(tag) = &spec.tag {
            self.scopes
                .last_mut()
                .expect("scope")
                .tags
                .insert(tag.text.clone(), Tag::Enum);
        }
        let mut next = 0i128;
        for e in enumerators {
            if let Some(value) = &e.value {
                next = self.const_int(value)?;
            }
            self.check_redeclaration(&e.name, &INT);
            self.bind(&e.name, Symbol::EnumConst(next));
            next += 1;
        }
        Some(INT)
    }

    /// Whether a builtin got between `min` and `max` arguments; E0321 if not.
    fn arity_ok(
        &mut self,
        builtin: &str,
        args: &[ast::Expr],
        min: usize,
        max: usize,
        span: Span,
    ) -> bool {
        if (min..=max).contains(&args.len()) {
            return true;
        }
        let expected = if min == max {
            min.to_string()
        } else {
            format!("{min} to {max}")
        };
        let plural = if max == 1 { "" } else { "s" };
        self.error(
            "E0321",
            format!(
                "`{builtin}` takes {expected} argument{plural}, but {} were given",
                args.len()
            ),
            span,
            "in this call",
        );
        false
    }

    fn is_complete(&self, ty: &Type) -> bool {
        match ty {
            Type::Void => false,
            Type::Array(element, n) => n.is_some() && self.is_complete(element),
            Type::Struct(id) => self.structs[id.0 as usize].complete,
            _ => true,
        }
    }

    fn declarator(&mut self, base: Type, d: &ast::Declarator) -> Checked<Declared> {
        use ast::DeclaratorKind as D;
        match &d.kind {
            D::Name(name) => Some(Declared {
                name: name.clone(),
                ty: base,
                params: None,
            }),
            D::Pointer(_, inner) => self.declarator(base.pointer_to(), inner),
            D::Array(inner, size) => {
                let n = match size {
                    Some(e) => {
                        let n = self.const_int(e)?;
                        if n <= 0 {
                            self.error(
                                "E0210",
                                "array size must be positive",
                                e.span,
                                format!("this is {n}"),
                            );
                            return None;
                        }
                        Some(n as u64)
                    }
                    None => None,
                };
                if matches!(base, Type::Function(_)) {
                    self.error(
                        "E0211",
                        "arrays of functions are not allowed",
                        d.span,
                        "here",
                    );
                    return None;
                }
                self.declarator(Type::Array(Box::new(base), n), inner)
            }
            D::Function(inner, params) => {
                if matches!(base, Type::Array(..) | Type::Function(_)) {
                    self.error(
                        "E0211",
                        "a function cannot return an array or a function",
                        d.span,
                        "here",
                    );
                    return None;
                }
                let (params, variadic) = match params {
                    None => (Vec::new(), false),
                    Some(list) => (self.params(list)?, list.variadic),
                };
                let ty = Type::Function(Box::new(FunctionType {
                    ret: base,
                    params: Some(params.iter().map(|(_, t)| t.clone()).collect()),
                    variadic,
                }));
                let direct = matches!(inner.kind, D::Name(_));
                let declared = self.declarator(ty, inner)?;
                if let Type::Pointer(p) = &declared.ty {
                    if matches!(**p, Type::Function(_)) {
                        self.error(
                            "E0212",
                            "function pointers are not supported by cesc",
                            d.span,
                            "not supported",
                        );
                        return None;
                    }
                }
                Some(Declared {
                    params: direct.then_some(params),
                    ..declared
                })
            }
        }
    }

    fn params(&mut self, list: &ast::ParamList) -> Checked<Vec<(Option<ast::Name>, Type)>> {
        let mut params = Vec::new();
        for p in &list.params {
            let base = self.base_type(&p.specifiers, false)?;
            let declared = self.declarator(base.ty, &p.declarator)?;
            // Array and function parameters are adjusted to pointers.
            let ty = match declared.ty {
                Type::Array(element, _) => Type::Pointer(element),
                Type::Function(_) => {
                    self.error(
                        "E0212",
                        "function pointers are not supported by cesc",
                        p.span,
                        "not supported",
                    );
                    return None;
                }
                ty => ty,
            };
            params.push((declared.name, ty));
        }
        if let [(None, Type::Void)] = params.as_slice() {
            params.clear();
        } else if let Some(p) = list
            .params
            .iter()
            .zip(&params)
            .find(|(_, (_, t))| *t == Type::Void)
        {
            self.error(
                "E0213",
                "parameter has type `void`",
                p.0.span,
                "only `(void)` alone means no parameters",
            );
            return None;
        }
        Some(params)
    }

    /// A declaration at file scope (`func` is `None`) or in a block, returning the statements that
    /// initialise its locals.
    fn declaration(&mut self, d: &ast::Declaration, mut out: Option<&mut Vec<Stmt>>) {
        let Some(base) = self.base_type(&d.specifiers, false) else {
            return;
        };
        for init_decl in &d.declarators {
            let Some(declared) = self.declarator(base.ty.clone(), &init_decl.declarator) else {
                continue;
            };
            let Some(name) = declared.name.clone() else {
                continue;
            };
            if d.is_typedef {
                self.bind(&name, Symbol::Typedef(declared.ty));
                continue;
            }
            if base.ty == Type::Fa {
                let registration = self.fa_declaration(&name, &declared, d.span);
                if let (Some(stmt), Some(out)) = (registration, out.as_deref_mut()) {
                    out.push(stmt);
                }
                continue;
            }
            if let Type::Function(ft) = &declared.ty {
                if init_decl.init.is_some() {
                    self.error(
                        "E0214",
                        "a function cannot be initialised",
                        name.span,
                        "this is a function",
                    );
                    continue;
                }
                let params = declared.params.unwrap_or_default();
                self.declare_function(&name, ft, params, self.is_system(d.span));
                continue;
            }
            if declared.ty == Type::Void {
                self.error(
                    "E0215",
                    format!("variable `{}` declared void", name.text),
                    name.span,
                    "has type `void`",
                );
                continue;
            }
            // `const char *p` makes the characters read-only, not `p`; `char *const p` is the reverse.
            let is_const = if declared.ty.is_pointer() {
                init_decl.declarator.is_const_pointer()
            } else {
                base.is_const
            };
            let line = self.line(init_decl.declarator.span);
            let is_static = base.storage == Some(ast::StorageClass::Static);
            if self.func.is_none() || is_static {
                self.global(
                    &name,
                    declared.ty,
                    init_decl.init.as_ref(),
                    is_const,
                    d.span,
                );
                continue;
            }
            if base.storage == Some(ast::StorageClass::Extern) {
                self.error(
                    "E0216",
                    "`extern` declarations inside functions are not supported",
                    d.span,
                    "move it to file scope",
                );
                continue;
            }
            self.check_redeclaration(&name, &declared.ty);
            // The name is in scope in its own initializer: `struct node *n = malloc(sizeof *n);`.
            let ctx = self.func.as_mut().expect("in a function");
            let id = LocalId(ctx.locals.len() as u32);
            ctx.locals.push(Local {
                name: name.text.to_string(),
                ty: declared.ty.clone(),
                mutable: false,
            });
            ctx.const_locals.push(is_const);
            self.bind(&name, Symbol::Local(id));
            let Some((ty, init)) = self.initialised(declared.ty, init_decl.init.as_ref(), &name)
            else {
                continue;
            };
            self.func.as_mut().expect("in a function").locals[id.0 as usize].ty = ty;
            if let Some(out) = out.as_deref_mut() {
                out.push(Stmt {
                    kind: StmtKind::Let(id, init),
                    line,
                });
            }
        }
    }

    fn global(
        &mut self,
        name: &ast::Name,
        ty: Type,
        init: Option<&ast::Initializer>,
        is_const: bool,
        span: Span,
    ) {
        let Some((ty, mut init)) = self.initialised(ty, init, name) else {
            return;
        };
        if let Some((span, is_address)) = init_not_constant(&init) {
            if is_address {
                self.error(
                    "E0217",
                    "address constants in static initializers are not supported by cesc",
                    span,
                    "assign it in `main` instead",
                );
            } else {
                self.error(
                    "E0217",
                    "initializer of a static variable is not a constant",
                    span,
                    "not a constant expression",
                );
            }
            // Still declared, so that its uses do not report it as unknown.
            init = Init::Zero;
        }
        let redeclared = if self.func.is_none() {
            self.check_redeclaration(name, &ty)
        } else {
            None
        };
        if let Some(Symbol::Global(id)) = redeclared {
            if !matches!(init, Init::Zero) {
                self.globals[id.0 as usize].init = init;
            }
            return;
        }
        let rust_name = match &self.func {
            Some(ctx) => format!("{}_{}", self.functions[ctx.id.0 as usize].name, name.text),
            None => name.text.to_string(),
        };
        let id = GlobalId(self.globals.len() as u32);
        self.globals.push(Global {
            name: rust_name,
            ty,
            init,
            exposed: false,
            span,
        });
        self.global_consts.push(is_const);
        self.bind(name, Symbol::Global(id));
    }

    fn declare_function(
        &mut self,
        name: &ast::Name,
        ft: &FunctionType,
        params: Vec<(Option<ast::Name>, Type)>,
        is_system: bool,
    ) -> Option<FunctionId> {
        let ty = Type::Function(Box::new(ft.clone()));
        if let Some(existing) = self.check_redeclaration(name, &ty) {
            return match existing {
                Symbol::Function(id) => Some(id),
                _ => None,
            };
        }
        let id = FunctionId(self.functions.len() as u32);
        let locals = params
            .into_iter()
            .enumerate()
            .map(|(i, (n, ty))| Local {
                name: n.map_or(format!("arg{i}"), |n| n.text.to_string()),
                ty,
                mutable: false,
            })
            .collect::<Vec<_>>();
        self.functions.push(Function {
            name: name.text.to_string(),
            ret: ft.ret.clone(),
            params: (0..locals.len() as u32).map(LocalId).collect(),
            locals,
            body: None,
            is_system,
            variadic: ft.variadic,
            uses_state: false,
            uses_robot: false,
            span: name.span,
        });
        self.defined.push(false);
        self.bind(name, Symbol::Function(id));
        Some(id)
    }

    fn function_def(&mut self, f: &ast::FunctionDef) {
        let Some(base) = self.base_type(&f.specifiers, true) else {
            return;
        };
        let Some(declared) = self.declarator(base.ty, &f.declarator) else {
            return;
        };
        let (Some(name), Type::Function(ft)) = (declared.name.clone(), &declared.ty) else {
            self.error(
                "E0218",
                "expected a function definition",
                f.declarator.span,
                "this does not declare a function",
            );
            return;
        };
        if ft.variadic {
            self.error(
                "E0219",
                "defining variadic functions is not supported by cesc",
                f.declarator.span,
                "uses `...`",
            );
            return;
        }
        let params = declared.params.clone().unwrap_or_default();
        if params.iter().any(|(n, _)| n.is_none()) {
            self.error(
                "E0220",
                "parameter name omitted in a function definition",
                f.declarator.span,
                "every parameter needs a name",
            );
            return;
        }
        let Some(id) = self.declare_function(&name, ft, params.clone(), false) else {
            return;
        };
        if std::mem::replace(&mut self.defined[id.0 as usize], true) {
            self.error(
                "E0201",
                format!("redefinition of function `{}`", name.text),
                name.span,
                "defined twice",
            );
            return;
        }
        // Parameter names come from the definition, even if a prototype named them otherwise.
        let locals: Vec<Local> = params
            .iter()
            .map(|(n, ty)| Local {
                name: n.as_ref().expect("checked").text.to_string(),
                ty: ty.clone(),
                mutable: false,
            })
            .collect();
        let param_count = locals.len();
        self.func = Some(FnCtx {
            id,
            ret: ft.ret.clone(),
            const_locals: vec![false; param_count],
            locals,
            loops: 0,
            switches: Vec::new(),
        });
        self.scopes.push(Scope::default());
        for (i, (n, _)) in params.iter().enumerate() {
            self.bind(
                n.as_ref().expect("checked"),
                Symbol::Local(LocalId(i as u32)),
            );
        }
        let body = self.block_items(&f.body.items);
        self.scopes.pop();
        let ctx = self.func.take().expect("set above");
        let function = &mut self.functions[id.0 as usize];
        function.locals = ctx.locals;
        function.params = (0..param_count as u32).map(LocalId).collect();
        function.body = Some(body);
        function.span = f.span;
    }

    /// Checks an initializer against the declared type, completing `int a[] = {...}`'s size.
    fn initialised(
        &mut self,
        ty: Type,
        init: Option<&ast::Initializer>,
        name: &ast::Name,
    ) -> Checked<(Type, Init)> {
        let ty = match (&ty, init) {
            (Type::Array(element, None), Some(ast::Initializer::List(items, _))) => {
                Type::Array(element.clone(), Some(self.list_length(element, items)))
            }
            (Type::Array(element, None), Some(ast::Initializer::Expr(e)))
                if is_char_array_init(element, e) =>
            {
                let len = string_bytes(e).map_or(0, |b| b.len()) as u64 + 1;
                Type::Array(element.clone(), Some(len))
            }
            _ => ty,
        };
        if !self.is_complete(&ty) {
            let shown = self.show(&ty);
            self.error(
                "E0208",
                format!("variable `{}` has incomplete type `{shown}`", name.text),
                name.span,
                "incomplete type",
            );
            return None;
        }
        let init = match init {
            None => Init::Zero,
            Some(init) => self.initializer(&ty, init)?,
        };
        Some((ty, init))
    }

    /// The number of elements a brace list gives an array, counting elided braces.
    fn list_length(&self, element: &Type, items: &[ast::Initializer]) -> u64 {
        let per = self.scalar_count(element).max(1);
        let mut n = 0;
        let mut pending = 0;
        for item in items {
            match item {
                ast::Initializer::List(..) => {
                    n += 1 + (pending > 0) as u64;
                    pending = 0;
                }
                ast::Initializer::Expr(_) => {
                    pending += 1;
                    if pending == per {
                        n += 1;
                        pending = 0;
                    }
                }
            }
        }
        n + (pending > 0) as u64
    }

    fn scalar_count(&self, ty: &Type) -> u64 {
        match ty {
            Type::Array(e, Some(n)) => self.scalar_count(e) * n,
            Type::Struct(id) => self.structs[id.0 as usize]
                .fields
                .iter()
                .map(|f| self.scalar_count(&f.ty))
                .sum(),
            _ => 1,
        }
    }

    fn initializer(&mut self, ty: &Type, init: &ast::Initializer) -> Checked<Init> {
        if ty.is_probabilistic() {
            let value = match init {
                ast::Initializer::List(items, span) => self.list_constant(items, ty, *span)?,
                ast::Initializer::Expr(e) => self.value_for(e, ty, "initialization")?,
            };
            return Some(Init::Expr(value));
        }
        match init {
            ast::Initializer::Expr(e) => {
                if let Type::Array(element, Some(n)) = ty {
                    if is_char_array_init(element, e) {
                        let mut bytes = string_bytes(e).unwrap_or_default();
                        if bytes.len() as u64 > *n {
                            self.error(
                                "E0221",
                                "initializer string is too long for the array",
                                e.span,
                                format!("the array holds {n}"),
                            );
                            return None;
                        }
                        bytes.truncate(*n as usize);
                        return Some(Init::Str(bytes));
                    }
                }
                if matches!(ty, Type::Array(..)) {
                    self.error(
                        "E0221",
                        "an array must be initialised with a brace-enclosed list",
                        e.span,
                        "not a list",
                    );
                    return None;
                }
                let value = self.rvalue(e)?;
                Some(Init::Expr(self.assign_convert(
                    value,
                    ty,
                    "initialization",
                )?))
            }
            ast::Initializer::List(items, span) => {
                let mut iter = items.iter().peekable();
                let init = self.aggregate(ty, &mut iter, *span)?;
                if let Some(extra) = iter.next() {
                    self.error(
                        "E0222",
                        "excess elements in initializer",
                        extra.span(),
                        "no element left for this",
                    );
                }
                Some(init)
            }
        }
    }

    /// Initialises `ty` from brace-list items, taking as many as it needs (brace elision).
    fn aggregate<'i>(
        &mut self,
        ty: &Type,
        items: &mut std::iter::Peekable<impl Iterator<Item = &'i ast::Initializer>>,
        span: Span,
    ) -> Checked<Init> {
        let element_types: Vec<Type> = match ty {
            Type::Array(element, Some(n)) => vec![(**element).clone(); *n as usize],
            Type::Struct(id) => self.structs[id.0 as usize]
                .fields
                .iter()
                .map(|f| f.ty.clone())
                .collect(),
            scalar => {
                let Some(item) = items.next() else {
                    self.error("E0222", "empty scalar initializer", span, "needs a value");
                    return None;
                };
                return self.initializer(scalar, item);
            }
        };
        let mut out = Vec::new();
        for element in &element_types {
            let Some(item) = items.peek() else { break };
            let aggregate = matches!(element, Type::Array(..) | Type::Struct(_));
            let elided = aggregate
                && matches!(item, ast::Initializer::Expr(e) if !is_char_array_init_ty(element, e));
            if elided {
                let at = item.span();
                out.push(self.aggregate(element, items, at)?);
            } else {
                let item = items.next().expect("peeked");
                out.push(self.initializer(element, item)?);
            }
        }
        Some(Init::List(out))
    }

    // ---- statements ----

    fn block_items(&mut self, items: &[ast::Stmt]) -> Block {
        let mut out = Vec::new();
        for item in items {
            self.stmt(item, &mut out);
        }
        Block { stmts: out }
    }

    fn scoped_block(&mut self, stmt: &ast::Stmt) -> Block {
        self.scopes.push(Scope::default());
        let block = match &stmt.kind {
            S::Block(b) => self.block_items(&b.items),
            _ => self.block_items(std::slice::from_ref(stmt)),
        };
        self.scopes.pop();
        block
    }

    fn condition(&mut self, e: &ast::Expr) -> Checked<Expr> {
        let c = self.rvalue(e)?;
        if !c.ty.is_scalar() && !matches!(c.ty, Type::Prob(_)) {
            let shown = self.show(&c.ty);
            self.error(
                "E0301",
                format!("used `{shown}` where a scalar is required"),
                e.span,
                "a condition must be a number or pointer",
            );
            return None;
        }
        Some(c)
    }

    fn stmt(&mut self, stmt: &ast::Stmt, out: &mut Vec<Stmt>) {
        let line = self.line(stmt.span);
        let lifting = std::mem::take(&mut self.lifting);
        let speculation = self.speculate();
        let kind = match &stmt.kind {
            S::Decl(d) => return self.declaration(d, Some(out)),
            S::Expr(None) => return,
            S::Expr(Some(e)) => match self.expr_stmt(e) {
                Some(kind) => kind,
                None => return,
            },
            S::Block(b) => {
                self.scopes.push(Scope::default());
                let block = self.block_items(&b.items);
                self.scopes.pop();
                StmtKind::Block(block)
            }
            S::If(c, then, otherwise) => {
                let c = self.condition(c);
                let then = self.scoped_block(then);
                let otherwise = otherwise.as_ref().map(|s| self.scoped_block(s));
                let Some(c) = c else { return };
                StmtKind::If(c, then, otherwise)
            }
            S::While(c, body) => {
                let c = self.condition(c);
                let body = self.loop_body(body);
                let Some(c) = c else { return };
                StmtKind::Loop(Loop {
                    cond: Some(c),
                    body,
                    step: None,
                    test_after: false,
                })
            }
            S::DoWhile(body, c) => {
                let body = self.loop_body(body);
                let Some(c) = self.condition(c) else { return };
                StmtKind::Loop(Loop {
                    cond: Some(c),
                    body,
                    step: None,
                    test_after: true,
                })
            }
            S::For(init, c, step, body) => {
                self.scopes.push(Scope::default());
                let mut stmts = Vec::new();
                if let Some(init) = init {
                    self.stmt(init, &mut stmts);
                }
                let c = c.as_ref().map(|c| self.condition(c));
                let step = step.as_ref().map(|s| self.expr(s));
                let body = self.loop_body(body);
                self.scopes.pop();
                // `Some(None)`: the expression was there but had errors (already reported).
                let (Some(cond), Some(step)) = (present(c), present(step)) else {
                    return;
                };
                stmts.push(Stmt {
                    kind: StmtKind::Loop(Loop {
                        cond,
                        body,
                        step,
                        test_after: false,
                    }),
                    line,
                });
                StmtKind::Block(Block { stmts })
            }
            S::Switch(e, body) => match self.switch(e, body) {
                Some(s) => StmtKind::Switch(s),
                None => return,
            },
            S::Case(..) | S::Default(_) => {
                let message = if self.func.as_ref().is_some_and(|f| !f.switches.is_empty()) {
                    "a `case` label nested inside another statement of the switch is not supported"
                } else {
                    "`case` or `default` label not within a switch statement"
                };
                return self.error("E0302", message, stmt.span, "here");
            }
            S::Break => {
                let ctx = self.func.as_ref().expect("in a function");
                if ctx.loops == 0 && ctx.switches.is_empty() {
                    if !self.prob_scopes.is_empty() {
                        return self.error(
                            "E0303",
                            "`break` cannot leave a probloop body, which runs once per value",
                            stmt.span,
                            "the iteration ends at the end of the body",
                        );
                    }
                    return self.error(
                        "E0303",
                        "`break` statement not within a loop or switch",
                        stmt.span,
                        "nothing to break out of",
                    );
                }
                StmtKind::Break
            }
            S::Continue => {
                if self.func.as_ref().expect("in a function").loops == 0 {
                    if !self.prob_scopes.is_empty() {
                        return self.error(
                            "E0303",
                            "`continue` cannot leave a probloop body, which runs once per value",
                            stmt.span,
                            "the iteration ends at the end of the body",
                        );
                    }
                    return self.error(
                        "E0303",
                        "`continue` statement not within a loop",
                        stmt.span,
                        "no loop to continue",
                    );
                }
                StmtKind::Continue
            }
            S::Return(value) => {
                let ret = self.func.as_ref().expect("in a function").ret.clone();
                match (value, &ret) {
                    (Some(v), Type::Void) => {
                        return self.error(
                            "E0304",
                            "`return` with a value in a function returning void",
                            v.span,
                            "remove this value",
                        );
                    }
                    (Some(v), _) => {
                        if !self.prob_scopes.is_empty() {
                            return self.error(
                                "E0370",
                                "`return` inside a probloop body",
                                stmt.span,
                                "the body runs once per value: assign an out-variable instead",
                            );
                        }
                        let Some(value) = self.value_for(v, &ret, "return") else {
                            return;
                        };
                        StmtKind::Return(Some(value))
                    }
                    (None, _) => StmtKind::Return(None),
                }
            }
            S::Goto(_) | S::Labeled(..) => {
                return self.error(
                    "E0305",
                    "`goto` and labels are not supported by cesc",
                    stmt.span,
                    "not supported",
                );
            }
            S::ProbLoop(ins, outs, body) => match self.probloop(ins, outs, body, stmt.span) {
                Some(kind) => kind,
                None => return,
            },
            S::Train(place, target) => match self.train(place, target) {
                Some(kind) => kind,
                None => return,
            },
        };
        let kind = match probabilistic_condition(&kind) {
            None => kind,
            Some(c) if lifting => {
                let span = c.span;
                return self.error(
                    "E0369",
                    "this condition stays probabilistic even run once per value of the variables it names",
                    span,
                    "test `prob(...)` instead",
                );
            }
            Some(_) => {
                let checked = [Stmt { kind, line }];
                self.restore(speculation);
                match self.lift_stmt(stmt, &checked) {
                    Some(kind) => kind,
                    None => return,
                }
            }
        };
        out.push(Stmt { kind, line });
    }

    fn loop_body(&mut self, body: &ast::Stmt) -> Block {
        self.func.as_mut().expect("in a function").loops += 1;
        let block = self.scoped_block(body);
        self.func.as_mut().expect("in a function").loops -= 1;
        block
    }

    fn switch(&mut self, e: &ast::Expr, body: &ast::Stmt) -> Checked<Switch> {
        let scrutinee = self.rvalue(e)?;
        let Type::Int(ty) = scrutinee.ty else {
            let shown = self.show(&scrutinee.ty);
            self.error(
                "E0306",
                format!("switch quantity is `{shown}`, not an integer"),
                e.span,
                "must be an integer",
            );
            return None;
        };
        let ty = ty.promote();
        let scrutinee = convert(scrutinee, &Type::Int(ty));
        let items = match &body.kind {
            S::Block(b) => b.items.as_slice(),
            _ => std::slice::from_ref(body),
        };
        self.func
            .as_mut()
            .expect("in a function")
            .switches
            .push(SwitchCtx::default());
        self.scopes.push(Scope::default());
        let mut decls = Vec::new();
        let mut arms: Vec<SwitchArm> = Vec::new();
        for item in items {
            let mut item = item;
            let mut labels = Vec::new();
            loop {
                match &item.kind {
                    S::Case(v, inner) => {
                        labels.push((Some(v), item.span));
                        item = inner;
                    }
                    S::Default(inner) => {
                        labels.push((None, item.span));
                        item = inner;
                    }
                    _ => break,
                }
            }
            if !labels.is_empty() {
                let mut arm = SwitchArm {
                    values: Vec::new(),
                    is_default: false,
                    body: Vec::new(),
                };
                for (value, span) in labels {
                    self.case_label(value, span, ty, &mut arm);
                }
                arms.push(arm);
            }
            match (&item.kind, arms.last_mut()) {
                // Declarations are visible to every case after them: hoist them out of the arms.
                (S::Decl(d), _) => {
                    let mut inits = Vec::new();
                    self.declaration(d, Some(&mut inits));
                    for init in inits {
                        let StmtKind::Let(id, value) = init.kind else {
                            continue;
                        };
                        decls.push(Stmt {
                            kind: StmtKind::Let(id, Init::Zero),
                            line: init.line,
                        });
                        if let Some(assign) = self.init_as_assignment(id, value) {
                            if let Some(arm) = arms.last_mut() {
                                arm.body.push(Stmt {
                                    kind: StmtKind::Expr(assign),
                                    line: init.line,
                                });
                            }
                        }
                    }
                }
                (_, Some(arm)) => {
                    let mut body = std::mem::take(&mut arm.body);
                    self.stmt(item, &mut body);
                    arms.last_mut().expect("checked").body = body;
                }
                // Code before the first label never runs; C allows it.
                (_, None) => {}
            }
        }
        self.scopes.pop();
        self.func.as_mut().expect("in a function").switches.pop();
        Some(Switch {
            scrutinee,
            decls,
            arms,
        })
    }

    fn case_label(
        &mut self,
        value: Option<&ast::Expr>,
        span: Span,
        ty: IntTy,
        arm: &mut SwitchArm,
    ) {
        let ctx = self
            .func
            .as_mut()
            .expect("in a function")
            .switches
            .last_mut()
            .expect("in a switch");
        let Some(value) = value else {
            if std::mem::replace(&mut ctx.has_default, true) {
                self.error(
                    "E0307",
                    "multiple `default` labels in one switch",
                    span,
                    "second `default`",
                );
            }
            arm.is_default = true;
            return;
        };
        let Some(v) = self.const_int(value) else {
            return;
        };
        let v = ty.wrap(v);
        let ctx = self
            .func
            .as_mut()
            .expect("in a function")
            .switches
            .last_mut()
            .expect("in a switch");
        if ctx.values.contains(&v) {
            self.error(
                "E0307",
                format!("duplicate case value `{v}`"),
                value.span,
                "already used in this switch",
            );
            return;
        }
        ctx.values.push(v);
        arm.values.push(v);
    }

    fn init_as_assignment(&mut self, id: LocalId, init: Init) -> Option<Expr> {
        let ctx = self.func.as_mut().expect("in a function");
        let ty = ctx.locals[id.0 as usize].ty.clone();
        match init {
            Init::Zero => None,
            Init::Expr(value) => {
                ctx.locals[id.0 as usize].mutable = true;
                let span = value.span;
                let place = Expr {
                    kind: ExprKind::Local(id),
                    ty: ty.clone(),
                    span,
                };
                Some(Expr {
                    kind: ExprKind::Assign(Box::new(place), Box::new(value)),
                    ty,
                    span,
                })
            }
            Init::List(_) | Init::Str(_) => {
                self.error(
                    "E0308",
                    "an aggregate declared in a switch body cannot have an initializer",
                    Span::default(),
                    "move it before the switch",
                );
                None
            }
        }
    }

    // ---- expressions ----

    fn const_int(&mut self, e: &ast::Expr) -> Checked<i128> {
        let checked = self.rvalue(e)?;
        match const_value(&checked) {
            Some(v) => Some(v),
            None => {
                self.error(
                    "E0309",
                    "expression is not an integer constant",
                    e.span,
                    "must be known at compile time",
                );
                None
            }
        }
    }

    /// An expression used as a value: arrays decay to pointers to their first element.
    fn rvalue(&mut self, e: &ast::Expr) -> Checked<Expr> {
        let checked = self.expr(e)?;
        Some(self.decay(checked))
    }

    fn decay(&mut self, e: Expr) -> Expr {
        match &e.ty {
            Type::Array(element, _) => {
                self.mark_mutated(&e, true);
                let ty = Type::Pointer(element.clone());
                Expr {
                    span: e.span,
                    kind: ExprKind::Decay(Box::new(e)),
                    ty,
                }
            }
            _ => e,
        }
    }

    fn expr(&mut self, e: &ast::Expr) -> Checked<Expr> {
        let checked = self.expr_unbound(e)?;
        Some(self.substitute(checked))
    }

    fn expr_unbound(&mut self, e: &ast::Expr) -> Checked<Expr> {
        use ast::ExprKind as E;
        let span = e.span;
        let mk = |kind, ty| Some(Expr { kind, ty, span });
        match &e.kind {
            E::IntLit(text) => {
                let Some((value, suffix)) = ast::parse_int_literal(text) else {
                    self.error(
                        "E0310",
                        format!("invalid integer constant `{text}`"),
                        span,
                        "cannot be read as an integer",
                    );
                    return None;
                };
                let decimal = !text.starts_with('0') || text.len() == 1;
                mk(
                    ExprKind::Int(value as i128),
                    Type::Int(int_literal_type(value, suffix, decimal)),
                )
            }
            E::FloatLit(text) => match ast::parse_float_literal(text) {
                Some((v, true)) => mk(ExprKind::Float(v as f32 as f64), Type::Float),
                Some((v, false)) => mk(ExprKind::Float(v), Type::Double),
                None => {
                    self.error(
                        "E0310",
                        format!("invalid floating constant `{text}`"),
                        span,
                        "cannot be read as a number",
                    );
                    None
                }
            },
            E::CharLit(text) => match ast::parse_char_literal(text) {
                Some(v) => mk(ExprKind::Int(v as i128), INT),
                None => {
                    self.error(
                        "E0310",
                        format!("invalid character constant {text}"),
                        span,
                        "unknown escape or empty",
                    );
                    None
                }
            },
            E::StrLit(parts) => {
                let mut bytes = Vec::new();
                for part in parts {
                    let Some(b) = ast::parse_string_literal(part) else {
                        self.error(
                            "E0310",
                            "invalid escape sequence in string literal",
                            span,
                            "here",
                        );
                        return None;
                    };
                    bytes.extend(b);
                }
                mk(ExprKind::Str(bytes), Type::Int(IntTy::Char).pointer_to())
            }
            E::Ident(name) => self.ident(name),
            E::Unary(op, operand) => self.unary(*op, operand, span),
            E::Binary(op, a, b) => self.binary(*op, a, b, span),
            E::Assign(op, place, value) => self.assign(*op, place, value, span),
            E::Conditional(c, a, b) => {
                let c = self.condition(c)?;
                if c.ty.is_probabilistic() {
                    self.error(
                        "E0369",
                        "the condition of `?:` is probabilistic",
                        c.span,
                        "write an `if`, which runs once per value, or test `prob(...)`",
                    );
                    return None;
                }
                let a = self.rvalue(a)?;
                let b = self.rvalue(b)?;
                let ty = if a.ty.is_arithmetic() && b.ty.is_arithmetic() {
                    Type::common_arithmetic(&a.ty, &b.ty)
                } else if a.ty == b.ty
                    || a.ty.is_pointer() && (b.ty.is_pointer() || is_null_constant(&b))
                {
                    a.ty.clone()
                } else if b.ty.is_pointer() && is_null_constant(&a) {
                    b.ty.clone()
                } else {
                    let (sa, sb) = (self.show(&a.ty), self.show(&b.ty));
                    self.error(
                        "E0311",
                        format!("type mismatch in conditional expression: `{sa}` and `{sb}`"),
                        span,
                        "these branches differ",
                    );
                    return None;
                };
                let (a, b) = (convert(a, &ty), convert(b, &ty));
                mk(
                    ExprKind::Conditional(Box::new(c), Box::new(a), Box::new(b)),
                    ty,
                )
            }
            E::Comma(a, b) => {
                let a = self.expr(a)?;
                let b = self.rvalue(b)?;
                let ty = b.ty.clone();
                mk(ExprKind::Comma(Box::new(a), Box::new(b)), ty)
            }
            E::Call(f, args) => self.call(f, args, span),
            E::Index(a, i) => {
                let (a, i) = (self.expr(a)?, self.rvalue(i)?);
                let (a, i) = if a.ty.is_integer() || matches!(a.ty, Type::Prob(_)) {
                    (i, a)
                } else {
                    (a, i)
                };
                if matches!(i.ty, Type::Prob(p) if !p.is_float()) {
                    return self.mixture(a, i, span);
                }
                if !i.ty.is_integer() {
                    self.error(
                        "E0312",
                        "array subscript is not an integer",
                        i.span,
                        "must be an integer",
                    );
                    return None;
                }
                match &a.ty {
                    Type::Array(element, _) => {
                        let ty = (**element).clone();
                        mk(ExprKind::Index(Box::new(a), Box::new(i)), ty)
                    }
                    Type::Pointer(element) if **element != Type::Void => {
                        let ty = (**element).clone();
                        let offset = self.pointer_offset(a, i, false, span);
                        mk(ExprKind::Deref(Box::new(offset)), ty)
                    }
                    _ => {
                        let shown = self.show(&a.ty);
                        self.error("E0312", format!("subscripted value of type `{shown}` is neither an array nor a pointer"), a.span, "cannot be indexed");
                        None
                    }
                }
            }
            E::Member(base, field) => {
                let base = self.expr(base)?;
                self.member(base, field, span)
            }
            E::Arrow(base, field) => {
                let base = self.rvalue(base)?;
                let Some(Type::Struct(_)) = base.ty.pointee() else {
                    let shown = self.show(&base.ty);
                    self.error(
                        "E0313",
                        format!("`->` on `{shown}`, which is not a pointer to a struct"),
                        base.span,
                        "not a struct pointer",
                    );
                    return None;
                };
                let ty = base.ty.pointee().expect("checked").clone();
                let deref = Expr {
                    kind: ExprKind::Deref(Box::new(base)),
                    ty,
                    span,
                };
                self.member(deref, field, span)
            }
            E::Cast(type_name, operand) => {
                let to = self.type_name(type_name)?;
                let value = self.rvalue(operand)?;
                if to.is_probabilistic() || value.ty.is_probabilistic() {
                    return self.prob_cast(to, value, span);
                }
                let ok = match (&to, &value.ty) {
                    (Type::Void, _) => true,
                    (t, v) if t.is_scalar() && v.is_scalar() => {
                        !(t.is_floating() && v.is_pointer() || t.is_pointer() && v.is_floating())
                    }
                    (t, v) => t == v,
                };
                if !ok {
                    let (st, sv) = (self.show(&to), self.show(&value.ty));
                    self.error(
                        "E0314",
                        format!("cannot cast `{sv}` to `{st}`"),
                        span,
                        "invalid conversion",
                    );
                    return None;
                }
                Some(cast(value, &to, span))
            }
            E::SizeofExpr(operand) if matches!(operand.kind, E::StrLit(_)) => {
                // A string literal is an array here, NUL included.
                let len = string_bytes(operand).map_or(0, |b| b.len()) + 1;
                Some(Expr::int(len as i128, IntTy::ULong, span))
            }
            E::SizeofExpr(operand) => {
                // The operand is not evaluated: nothing it seems to write counts.
                let mutability: Option<Vec<bool>> = self
                    .func
                    .as_ref()
                    .map(|f| f.locals.iter().map(|l| l.mutable).collect());
                let operand = self.expr(operand);
                if let (Some(ctx), Some(saved)) = (self.func.as_mut(), mutability) {
                    for (local, was) in ctx.locals.iter_mut().zip(saved) {
                        local.mutable = was;
                    }
                }
                self.size_of(&operand?.ty, span)
            }
            E::SizeofType(type_name) => {
                let ty = self.type_name(type_name)?;
                self.size_of(&ty, span)
            }
            E::List(_) => {
                self.error(
                    "E0351",
                    "a list constant `{{value, prob}, ...}` can only be assigned to a probabilistic variable",
                    span,
                    "not assigned here",
                );
                None
            }
        }
    }

    fn type_name(&mut self, t: &ast::TypeName) -> Checked<Type> {
        let base = self.base_type(&t.specifiers, false)?;
        Some(self.declarator(base.ty, &t.declarator)?.ty)
    }

    fn size_of(&mut self, ty: &Type, span: Span) -> Checked<Expr> {
        match size_align(ty, &self.structs) {
            Some((size, _)) => Some(Expr::int(size as i128, IntTy::ULong, span)),
            None => {
                let shown = self.show(ty);
                self.error(
                    "E0315",
                    format!("`sizeof` applied to incomplete type `{shown}`"),
                    span,
                    "size unknown",
                );
                None
            }
        }
    }

    fn ident(&mut self, name: &ast::Name) -> Checked<Expr> {
        let span = name.span;
        match self.lookup(&name.text).cloned() {
            Some(Symbol::Local(id)) => {
                let ty = self.func.as_ref().expect("locals only in functions").locals
                    [id.0 as usize]
                    .ty
                    .clone();
                Some(Expr {
                    kind: ExprKind::Local(id),
                    ty,
                    span,
                })
            }
            Some(Symbol::Global(id)) => {
                if let Some(ctx) = &self.func {
                    self.functions[ctx.id.0 as usize].uses_state = true;
                }
                let ty = self.globals[id.0 as usize].ty.clone();
                Some(Expr {
                    kind: ExprKind::Global(id),
                    ty,
                    span,
                })
            }
            Some(Symbol::EnumConst(v)) => Some(Expr::int(v, IntTy::Int, span)),
            Some(Symbol::Function(_)) => {
                self.error(
                    "E0212",
                    format!(
                        "function `{}` used as a value: function pointers are not supported",
                        name.text
                    ),
                    span,
                    "only calls are supported",
                );
                None
            }
            Some(Symbol::Typedef(_)) => {
                self.error(
                    "E0316",
                    format!("`{}` is a type, not a value", name.text),
                    span,
                    "a type name",
                );
                None
            }
            None if self.ces && *name.text == *RESOLUTION => Some(Expr {
                kind: ExprKind::Resolution,
                ty: INT,
                span,
            }),
            None => {
                self.error(
                    "E0317",
                    format!("use of undeclared identifier `{}`", name.text),
                    span,
                    "not declared in this scope",
                );
                None
            }
        }
    }

    fn member(&mut self, base: Expr, field: &ast::Name, span: Span) -> Checked<Expr> {
        if matches!(base.ty, Type::Compound(_)) {
            return self.marginal(base, field, span);
        }
        let Type::Struct(id) = base.ty else {
            let shown = self.show(&base.ty);
            self.error(
                "E0313",
                format!(
                    "request for member `{}` in something that is not a struct (`{shown}`)",
                    field.text
                ),
                base.span,
                "not a struct",
            );
            return None;
        };
        let def = &self.structs[id.0 as usize];
        let Some(index) = def.fields.iter().position(|f| f.name == *field.text) else {
            let name = def.name.clone();
            self.error(
                "E0318",
                format!("`struct {name}` has no member named `{}`", field.text),
                field.span,
                "unknown member",
            );
            return None;
        };
        let ty = def.fields[index].ty.clone();
        Some(Expr {
            kind: ExprKind::Member(Box::new(base), index),
            ty,
            span,
        })
    }

    fn call(&mut self, f: &ast::Expr, args: &[ast::Expr], span: Span) -> Checked<Expr> {
        let ast::ExprKind::Ident(name) = &f.kind else {
            self.error(
                "E0212",
                "calling through an expression is not supported: call a function by name",
                f.span,
                "not a function name",
            );
            return None;
        };
        if let Some(result) = self.learn_call(name, args, span) {
            return result;
        }
        if let Some(result) = self.hal_call(name, args, span) {
            return result;
        }
        if let Some(result) = self.builtin_call(name, args, span) {
            return result;
        }
        let Some(Symbol::Function(id)) = self.lookup(&name.text).cloned() else {
            if self.lookup(&name.text).is_none() {
                self.error(
                    "E0319",
                    format!("call to undeclared function `{}`", name.text),
                    name.span,
                    "declare or define it before this call",
                );
            } else {
                self.error(
                    "E0320",
                    format!("`{}` is not a function", name.text),
                    name.span,
                    "called here",
                );
            }
            return None;
        };
        let ft = self.fn_type(id);
        let params = ft.params.clone().unwrap_or_default();
        let arity_ok = if ft.variadic {
            args.len() >= params.len()
        } else {
            args.len() == params.len()
        };
        if !arity_ok {
            let expected = if ft.variadic {
                format!("at least {}", params.len())
            } else {
                params.len().to_string()
            };
            let d = Diagnostic::error(
                "E0321",
                format!(
                    "function `{}` takes {expected} argument{}, but {} were given",
                    name.text,
                    if params.len() == 1 { "" } else { "s" },
                    args.len()
                ),
                span,
                "in this call",
            )
            .with_secondary(self.functions[id.0 as usize].span, "declared here");
            self.diagnostics.push(d);
            return None;
        }
        let mut values = Vec::new();
        for arg in args {
            values.push(self.rvalue(arg)?);
        }
        let by_value = values.iter().any(|v| v.ty.is_probabilistic())
            && params.iter().all(|p| !p.is_probabilistic());
        if by_value {
            return self.prob_math(id, values, span);
        }
        let mut checked = Vec::new();
        for (i, value) in values.into_iter().enumerate() {
            let value = match params.get(i) {
                Some(p) => self.assign_convert(value, p, "argument")?,
                None => {
                    let promoted = match value.ty {
                        Type::Float => Type::Double,
                        ref t => t.promoted(),
                    };
                    convert(value, &promoted)
                }
            };
            checked.push(value);
        }
        if let Some(ctx) = &self.func {
            self.calls.push((ctx.id, id));
        }
        Some(Expr {
            kind: ExprKind::Call(id, checked),
            ty: ft.ret,
            span,
        })
    }

    fn unary(&mut self, op: UnaryOp, operand: &ast::Expr, span: Span) -> Checked<Expr> {
        let mk = |kind, ty| Some(Expr { kind, ty, span });
        match op {
            UnaryOp::AddrOf => {
                let place = self.expr(operand)?;
                if !is_lvalue(&place) {
                    self.error(
                        "E0322",
                        "cannot take the address of an rvalue",
                        operand.span,
                        "not a variable or element",
                    );
                    return None;
                }
                self.mark_mutated(&place, true);
                let ty = place.ty.clone().pointer_to();
                if let ExprKind::Deref(pointer) = place.kind {
                    // `&*p` and `&p[i]` are the pointers themselves.
                    return Some(Expr { ty, ..*pointer });
                }
                mk(ExprKind::AddrOf(Box::new(place)), ty)
            }
            UnaryOp::Deref => {
                let p = self.rvalue(operand)?;
                match p.ty.pointee() {
                    Some(Type::Void) | None => {
                        let shown = self.show(&p.ty);
                        self.error(
                            "E0323",
                            format!("cannot dereference `{shown}`"),
                            operand.span,
                            "not a pointer to an object",
                        );
                        None
                    }
                    Some(t) => {
                        let ty = t.clone();
                        mk(ExprKind::Deref(Box::new(p)), ty)
                    }
                }
            }
            UnaryOp::PreInc | UnaryOp::PreDec | UnaryOp::PostInc | UnaryOp::PostDec => {
                let place = self.modifiable(operand)?;
                if place.ty.is_probabilistic() {
                    self.error(
                        "E0324",
                        "`++` and `--` on a distribution: write `x = x + 1` (or use probloop)",
                        operand.span,
                        "a distribution",
                    );
                    return None;
                }
                if !place.ty.is_scalar() {
                    let shown = self.show(&place.ty);
                    self.error(
                        "E0324",
                        format!("cannot increment or decrement `{shown}`"),
                        operand.span,
                        "not a number or pointer",
                    );
                    return None;
                }
                let increment = matches!(op, UnaryOp::PreInc | UnaryOp::PostInc);
                let prefix = matches!(op, UnaryOp::PreInc | UnaryOp::PreDec);
                let ty = place.ty.clone();
                mk(
                    ExprKind::IncDec {
                        place: Box::new(place),
                        increment,
                        prefix,
                    },
                    ty,
                )
            }
            UnaryOp::Plus | UnaryOp::Neg | UnaryOp::BitNot => {
                let v = self.rvalue(operand)?;
                if v.ty.is_probabilistic() {
                    return self.prob_unary(op, v, span);
                }
                let ok = if op == UnaryOp::BitNot {
                    v.ty.is_integer()
                } else {
                    v.ty.is_arithmetic()
                };
                if !ok {
                    let shown = self.show(&v.ty);
                    self.error(
                        "E0325",
                        format!("invalid operand of type `{shown}` to unary operator"),
                        operand.span,
                        "wrong type",
                    );
                    return None;
                }
                let ty = v.ty.promoted();
                let v = convert(v, &ty);
                match op {
                    UnaryOp::Plus => Some(v),
                    UnaryOp::Neg => mk(ExprKind::Unary(UnOp::Neg, Box::new(v)), ty),
                    _ => mk(ExprKind::Unary(UnOp::BitNot, Box::new(v)), ty),
                }
            }
            UnaryOp::Not => {
                let v = self.condition(operand)?;
                if v.ty.is_probabilistic() {
                    return self.prob_unary(op, v, span);
                }
                mk(ExprKind::Unary(UnOp::Not, Box::new(v)), INT)
            }
        }
    }

    /// A place that may be assigned: an lvalue, not an array, not `const`.
    fn modifiable(&mut self, e: &ast::Expr) -> Checked<Expr> {
        let place = self.expr(e)?;
        if !is_lvalue(&place) {
            self.error(
                "E0326",
                "expression is not assignable",
                e.span,
                "not a variable, element or member",
            );
            return None;
        }
        if matches!(place.ty, Type::Array(..)) {
            self.error(
                "E0326",
                "arrays cannot be assigned",
                e.span,
                "assign its elements instead",
            );
            return None;
        }
        if let Some(name) = self.const_root(&place) {
            self.error(
                "E0327",
                format!("cannot assign to `{name}`: it is declared `const`"),
                e.span,
                "read-only",
            );
            return None;
        }
        self.mark_mutated(&place, false);
        Some(place)
    }

    fn const_root(&self, place: &Expr) -> Option<String> {
        match &place.kind {
            ExprKind::Local(id) => {
                let ctx = self.func.as_ref()?;
                ctx.const_locals[id.0 as usize].then(|| ctx.locals[id.0 as usize].name.clone())
            }
            ExprKind::Global(id) => {
                self.global_consts[id.0 as usize].then(|| self.globals[id.0 as usize].name.clone())
            }
            ExprKind::Index(base, _) | ExprKind::Member(base, _) => self.const_root(base),
            _ => None,
        }
    }

    /// Records that the variable at the root of `place` is written (needs `let mut`) or, with
    /// `exposed`, that a pointer to it escapes.
    fn mark_mutated(&mut self, place: &Expr, exposed: bool) {
        match &place.kind {
            ExprKind::Local(id) => {
                if let Some(ctx) = self.func.as_mut() {
                    let local = &mut ctx.locals[id.0 as usize];
                    if !local.mutable {
                        local.mutable = true;
                        self.mutation_log.push(*id);
                    }
                }
            }
            ExprKind::Global(id) if exposed => self.globals[id.0 as usize].exposed = true,
            ExprKind::Index(base, _) | ExprKind::Member(base, _) | ExprKind::Marginal(base, _) => {
                self.mark_mutated(base, exposed)
            }
            _ => {}
        }
    }

    fn assign(
        &mut self,
        op: Option<BinaryOp>,
        place: &ast::Expr,
        value: &ast::Expr,
        span: Span,
    ) -> Checked<Expr> {
        if op.is_none() {
            if let Some(result) = self.fa_array_assign(place, value, span) {
                return result;
            }
        }
        let place = self.modifiable(place)?;
        if matches!(place.kind, ExprKind::Resolution) {
            if op.is_some() {
                self.error(
                    "E0363",
                    format!("`{RESOLUTION}` can only be assigned with `=`"),
                    span,
                    "use `=`",
                );
                return None;
            }
            return self.resolution_assign(value, span);
        }
        if place.ty.is_probabilistic() {
            return self.prob_assign(op, place, value, span);
        }
        let value_checked = self.rvalue(value)?;
        let ty = place.ty.clone();
        let Some(op) = op else {
            let value = self.assign_convert(value_checked, &ty, "assignment")?;
            return Some(Expr {
                kind: ExprKind::Assign(Box::new(place), Box::new(value)),
                ty,
                span,
            });
        };
        if ty.is_pointer()
            && matches!(op, BinaryOp::Add | BinaryOp::Sub)
            && value_checked.ty.is_integer()
        {
            if place.has_side_effects() {
                self.error(
                    "E0328",
                    "pointer compound assignment to a place with side effects is not supported",
                    place.span,
                    "simplify this",
                );
                return None;
            }
            let offset =
                self.pointer_offset(place.clone(), value_checked, op == BinaryOp::Sub, span);
            return Some(Expr {
                kind: ExprKind::Assign(Box::new(place), Box::new(offset)),
                ty,
                span,
            });
        }
        let op_ir = binop(op).expect("compound operators are arithmetic");
        let (op_ty, value) = self.arithmetic_operands(op_ir, place.clone(), value_checked, span)?;
        let value = value.1;
        Some(Expr {
            kind: ExprKind::CompoundAssign(op_ir, Box::new(place), Box::new(value), op_ty),
            ty,
            span,
        })
    }

    /// Checks the operands of an arithmetic or bitwise operator and converts them to the operation
    /// type (for shifts, each is promoted on its own).
    fn arithmetic_operands(
        &mut self,
        op: BinOp,
        a: Expr,
        b: Expr,
        span: Span,
    ) -> Checked<(Type, (Expr, Expr))> {
        use BinOp::*;
        let integer_only = matches!(op, Rem | Shl | Shr | BitAnd | BitOr | BitXor);
        let ok = if integer_only {
            a.ty.is_integer() && b.ty.is_integer()
        } else {
            a.ty.is_arithmetic() && b.ty.is_arithmetic()
        };
        if !ok {
            let (sa, sb) = (self.show(&a.ty), self.show(&b.ty));
            let symbol = op_symbol(op);
            self.error(
                "E0329",
                format!("invalid operands to binary `{symbol}` (`{sa}` and `{sb}`)"),
                span,
                "these types cannot be combined",
            );
            return None;
        }
        if matches!(op, Shl | Shr) {
            let ty = a.ty.promoted();
            let b_ty = b.ty.promoted();
            return Some((ty.clone(), (convert(a, &ty), convert(b, &b_ty))));
        }
        let ty = Type::common_arithmetic(&a.ty, &b.ty);
        Some((ty.clone(), (convert(a, &ty), convert(b, &ty))))
    }

    fn pointer_offset(&mut self, pointer: Expr, n: Expr, negate: bool, span: Span) -> Expr {
        let long = Type::Int(IntTy::Long);
        let mut n = convert(n, &long);
        if negate {
            n = Expr {
                span: n.span,
                kind: ExprKind::Unary(UnOp::Neg, Box::new(n)),
                ty: long,
            };
        }
        let ty = pointer.ty.clone();
        Expr {
            kind: ExprKind::PtrOffset(Box::new(pointer), Box::new(n)),
            ty,
            span,
        }
    }

    fn binary(&mut self, op: BinaryOp, a: &ast::Expr, b: &ast::Expr, span: Span) -> Checked<Expr> {
        let (a, b) = (self.rvalue(a), self.rvalue(b));
        let (a, b) = (a?, b?);
        if op == BinaryOp::Bayes || a.ty.is_probabilistic() || b.ty.is_probabilistic() {
            return self.prob_binary(op, a, b, span);
        }
        if matches!(op, BinaryOp::And | BinaryOp::Or) {
            for operand in [&a, &b] {
                if !operand.ty.is_scalar() {
                    let shown = self.show(&operand.ty);
                    self.error(
                        "E0301",
                        format!("used `{shown}` where a scalar is required"),
                        operand.span,
                        "needs a number or pointer",
                    );
                    return None;
                }
            }
            let kind = ExprKind::Logical(op == BinaryOp::And, Box::new(a), Box::new(b));
            return Some(Expr {
                kind,
                ty: INT,
                span,
            });
        }
        let op = binop(op).expect("logical and Bayes handled above");
        let mk = |kind, ty| Some(Expr { kind, ty, span });
        if op.is_comparison() {
            let (a, b) = match (a.ty.is_pointer(), b.ty.is_pointer()) {
                (true, true) => (a, b),
                (true, false) if is_null_constant(&b) => {
                    let ty = a.ty.clone();
                    (a, null(ty, b.span))
                }
                (false, true) if is_null_constant(&a) => {
                    let ty = b.ty.clone();
                    (null(ty, a.span), b)
                }
                _ => self.arithmetic_operands(op, a, b, span)?.1,
            };
            return mk(ExprKind::Binary(op, Box::new(a), Box::new(b)), INT);
        }
        match (op, a.ty.is_pointer(), b.ty.is_pointer()) {
            (BinOp::Add, true, false) if b.ty.is_integer() => {
                return Some(self.pointer_offset(a, b, false, span))
            }
            (BinOp::Add, false, true) if a.ty.is_integer() => {
                return Some(self.pointer_offset(b, a, false, span))
            }
            (BinOp::Sub, true, false) if b.ty.is_integer() => {
                return Some(self.pointer_offset(a, b, true, span))
            }
            (BinOp::Sub, true, true) => {
                if a.ty != b.ty {
                    let (sa, sb) = (self.show(&a.ty), self.show(&b.ty));
                    self.error(
                        "E0329",
                        format!("subtracting pointers of different types (`{sa}` and `{sb}`)"),
                        span,
                        "incompatible",
                    );
                    return None;
                }
                return mk(
                    ExprKind::PtrDiff(Box::new(a), Box::new(b)),
                    Type::Int(IntTy::Long),
                );
            }
            _ => {}
        }
        let (ty, (a, b)) = self.arithmetic_operands(op, a, b, span)?;
        mk(ExprKind::Binary(op, Box::new(a), Box::new(b)), ty)
    }

    /// The implicit conversion of assignment, arguments, returns and initialisers.
    fn assign_convert(&mut self, value: Expr, to: &Type, context: &str) -> Checked<Expr> {
        if to.is_probabilistic() || value.ty.is_probabilistic() {
            return self.prob_convert(value, to, context);
        }
        let from = &value.ty;
        let ok = match (to, from) {
            (t, f) if t == f => true,
            (t, f) if t.is_arithmetic() && f.is_arithmetic() => true,
            (Type::Pointer(_), _) if is_null_constant(&value) => {
                return Some(null(to.clone(), value.span))
            }
            (Type::Pointer(t), Type::Pointer(f)) => {
                **t == Type::Void || **f == Type::Void || t == f || pointee_compatible(t, f)
            }
            _ => false,
        };
        if !ok {
            let (st, sf) = (self.show(to), self.show(from));
            self.error(
                "E0330",
                format!("incompatible types in {context}: expected `{st}`, found `{sf}`"),
                value.span,
                format!("this is `{sf}`"),
            );
            return None;
        }
        Some(convert(value, to))
    }
}

/// The condition of an `if` or a loop, if it is a distribution: the statement must be lifted.
fn probabilistic_condition(kind: &StmtKind) -> Option<&Expr> {
    let cond = match kind {
        StmtKind::If(c, ..) => c,
        StmtKind::Loop(Loop { cond: Some(c), .. }) => c,
        StmtKind::Block(b) => match b.stmts.last() {
            // `for` is a block ending in its loop.
            Some(Stmt {
                kind: StmtKind::Loop(Loop { cond: Some(c), .. }),
                ..
            }) => c,
            _ => return None,
        },
        _ => return None,
    };
    cond.ty.is_probabilistic().then_some(cond)
}

/// `const char *` and `char *` are one type to cesc (qualifiers behind pointers are not tracked).
fn present(checked: Option<Option<Expr>>) -> Option<Option<Expr>> {
    match checked {
        None => Some(None),
        Some(None) => None,
        Some(Some(e)) => Some(Some(e)),
    }
}

fn pointee_compatible(a: &Type, b: &Type) -> bool {
    matches!((a, b), (Type::Int(x), Type::Int(y)) if x.size() == y.size() && x.is_signed() == y.is_signed())
}

fn binop(op: BinaryOp) -> Option<BinOp> {
    Some(match op {
        BinaryOp::Mul => BinOp::Mul,
        BinaryOp::Div => BinOp::Div,
        BinaryOp::Rem => BinOp::Rem,
        BinaryOp::Add => BinOp::Add,
        BinaryOp::Sub => BinOp::Sub,
        BinaryOp::Shl => BinOp::Shl,
        BinaryOp::Shr => BinOp::Shr,
        BinaryOp::Lt => BinOp::Lt,
        BinaryOp::Gt => BinOp::Gt,
        BinaryOp::Le => BinOp::Le,
        BinaryOp::Ge => BinOp::Ge,
        BinaryOp::Eq => BinOp::Eq,
        BinaryOp::Ne => BinOp::Ne,
        BinaryOp::BitAnd => BinOp::BitAnd,
        BinaryOp::BitXor => BinOp::BitXor,
        BinaryOp::BitOr => BinOp::BitOr,
        BinaryOp::And | BinaryOp::Or | BinaryOp::Bayes => return None,
    })
}

fn op_symbol(op: BinOp) -> &'static str {
    use BinOp::*;
    match op {
        Add => "+",
        Sub => "-",
        Mul => "*",
        Div => "/",
        Rem => "%",
        Shl => "<<",
        Shr => ">>",
        BitAnd => "&",
        BitOr => "|",
        BitXor => "^",
        Lt => "<",
        Gt => ">",
        Le => "<=",
        Ge => ">=",
        Eq => "==",
        Ne => "!=",
    }
}

fn null(ty: Type, span: Span) -> Expr {
    Expr {
        kind: ExprKind::Null,
        ty,
        span,
    }
}

/// Converts an already checked value; the caller made sure the conversion is allowed.
fn convert(value: Expr, to: &Type) -> Expr {
    if value.ty == *to {
        return value;
    }
    let span = value.span;
    cast(value, to, span)
}

fn cast(value: Expr, to: &Type, span: Span) -> Expr {
    if value.ty == *to && !matches!(to, Type::Void) {
        return value;
    }
    if to.is_pointer() && is_null_constant(&value) {
        return null(to.clone(), span);
    }
    // Constants are folded, so that `(char) 300` is a literal in the generated code.
    if let (ExprKind::Int(v), Type::Int(t)) = (&value.kind, to) {
        return Expr {
            kind: ExprKind::Int(t.wrap(*v)),
            ty: to.clone(),
            span,
        };
    }
    if let (ExprKind::Int(v), Type::Double | Type::Float) = (&value.kind, to) {
        let f = if *to == Type::Float {
            *v as f32 as f64
        } else {
            *v as f64
        };
        return Expr {
            kind: ExprKind::Float(f),
            ty: to.clone(),
            span,
        };
    }
    if let (ExprKind::Float(v), Type::Float) = (&value.kind, to) {
        return Expr {
            kind: ExprKind::Float(*v as f32 as f64),
            ty: Type::Float,
            span,
        };
    }
    Expr {
        kind: ExprKind::Cast(Box::new(value)),
        ty: to.clone(),
        span,
    }
}

fn is_lvalue(e: &Expr) -> bool {
    matches!(
        e.kind,
        ExprKind::Local(_)
            | ExprKind::Global(_)
            | ExprKind::Index(..)
            | ExprKind::Deref(_)
            | ExprKind::Resolution
    ) || matches!(&e.kind, ExprKind::Member(base, _) | ExprKind::Marginal(base, _) if is_lvalue(base))
}

fn is_null_constant(e: &Expr) -> bool {
    match &e.kind {
        ExprKind::Null => true,
        ExprKind::Int(0) => e.ty.is_integer(),
        ExprKind::Cast(inner) => e.ty == Type::Void.pointer_to() && is_null_constant(inner),
        _ => false,
    }
}

/// C's type for an integer constant: the first of its candidate types that holds the value.
fn int_literal_type(value: u64, suffix: ast::IntSuffix, decimal: bool) -> IntTy {
    use IntTy::*;
    let candidates: &[IntTy] = match (suffix.unsigned, suffix.longs, decimal) {
        (false, 0, true) => &[Int, Long],
        (false, 0, false) => &[Int, UInt, Long, ULong],
        (true, 0, _) => &[UInt, ULong],
        (false, _, true) => &[Long],
        (false, _, false) => &[Long, ULong],
        (true, _, _) => &[ULong],
    };
    let fits = |t: IntTy| t.wrap(value as i128) == value as i128;
    candidates
        .iter()
        .copied()
        .find(|t| fits(*t))
        .unwrap_or(ULong)
}

/// The value of an integer constant expression, if it is one.
pub fn const_value(e: &Expr) -> Option<i128> {
    let Type::Int(ty) = e.ty else { return None };
    let v = match &e.kind {
        ExprKind::Int(v) => *v,
        ExprKind::Cast(inner) => match inner.ty {
            Type::Int(_) => const_value(inner)?,
            _ => return None,
        },
        ExprKind::Unary(op, a) => {
            let a = const_value(a)?;
            match op {
                UnOp::Neg => -a,
                UnOp::BitNot => !a,
                UnOp::Not => (a == 0) as i128,
            }
        }
        ExprKind::Logical(and, a, b) => {
            let (a, b) = (const_value(a)? != 0, const_value(b)? != 0);
            (if *and { a && b } else { a || b }) as i128
        }
        ExprKind::Conditional(c, a, b) => {
            if const_value(c)? != 0 {
                const_value(a)?
            } else {
                const_value(b)?
            }
        }
        ExprKind::Binary(op, a, b) => {
            let (a, b) = (const_value(a)?, const_value(b)?);
            use BinOp::*;
            match op {
                Add => a + b,
                Sub => a - b,
                Mul => a.checked_mul(b)?,
                Div => a.checked_div(b)?,
                Rem => a.checked_rem(b)?,
                Shl => a.checked_shl(u32::try_from(b).ok()?)?,
                Shr => a.checked_shr(u32::try_from(b).ok()?)?,
                BitAnd => a & b,
                BitOr => a | b,
                BitXor => a ^ b,
                Lt => (a < b) as i128,
                Gt => (a > b) as i128,
                Le => (a <= b) as i128,
                Ge => (a >= b) as i128,
                Eq => (a == b) as i128,
                Ne => (a != b) as i128,
            }
        }
        _ => return None,
    };
    Some(ty.wrap(v))
}

/// Where a static initializer stops being a constant, if it does, and whether it is an address.
fn init_not_constant(init: &Init) -> Option<(Span, bool)> {
    match init {
        Init::Zero | Init::Str(_) => None,
        Init::List(items) => items.iter().find_map(init_not_constant),
        Init::Expr(e) => (!is_constant(e)).then(|| (e.span, is_address(e))),
    }
}

fn is_address(e: &Expr) -> bool {
    match &e.kind {
        ExprKind::AddrOf(_) | ExprKind::Decay(_) | ExprKind::PtrOffset(..) => true,
        ExprKind::Cast(inner) => is_address(inner),
        _ => false,
    }
}

fn is_constant(e: &Expr) -> bool {
    match &e.kind {
        ExprKind::Int(_) | ExprKind::Float(_) | ExprKind::Str(_) | ExprKind::Null => true,
        ExprKind::Cast(inner) | ExprKind::Unary(_, inner) => is_constant(inner),
        ExprKind::Binary(_, a, b) | ExprKind::Logical(_, a, b) => is_constant(a) && is_constant(b),
        ExprKind::Conditional(c, a, b) => is_constant(c) && is_constant(a) && is_constant(b),
        _ => false,
    }
}

fn string_bytes(e: &ast::Expr) -> Option<Vec<u8>> {
    let ast::ExprKind::StrLit(parts) = &e.kind else {
        return None;
    };
    let mut bytes = Vec::new();
    for part in parts {
        bytes.extend(ast::parse_string_literal(part)?);
    }
    Some(bytes)
}

fn is_char_array_init(element: &Type, e: &ast::Expr) -> bool {
    matches!(
        element,
        Type::Int(IntTy::Char | IntTy::SChar | IntTy::UChar)
    ) && matches!(e.kind, ast::ExprKind::StrLit(_))
}

fn is_char_array_init_ty(ty: &Type, e: &ast::Expr) -> bool {
    matches!(ty, Type::Array(element, _) if is_char_array_init(element, e))
}
