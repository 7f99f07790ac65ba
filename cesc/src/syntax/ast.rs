//! The abstract syntax tree: what the user wrote, with a span on every node. It knows nothing about
//! types or meaning; the checker (`sema`) gives it those.

use crate::source::Span;
use std::rc::Rc;

#[derive(Clone, Debug, PartialEq)]
pub struct Name {
    pub text: Rc<str>,
    pub span: Span,
}

#[derive(Clone, Debug)]
pub struct TranslationUnit {
    pub items: Vec<ExternalDecl>,
}

#[derive(Clone, Debug)]
pub enum ExternalDecl {
    Function(FunctionDef),
    Declaration(Declaration),
}

#[derive(Clone, Debug)]
pub struct FunctionDef {
    /// Empty for a K&R definition such as `main() { ... }` (implicit `int`).
    pub specifiers: DeclSpecifiers,
    pub declarator: Declarator,
    pub body: Block,
    pub span: Span,
}

#[derive(Clone, Debug)]
pub struct Declaration {
    pub specifiers: DeclSpecifiers,
    pub is_typedef: bool,
    pub declarators: Vec<InitDeclarator>,
    pub span: Span,
}

#[derive(Clone, Debug)]
pub struct DeclSpecifiers {
    pub items: Vec<DeclSpecifier>,
    pub span: Span,
}

#[derive(Clone, Debug)]
pub struct DeclSpecifier {
    pub kind: DeclSpecifierKind,
    pub span: Span,
}

#[derive(Clone, Debug)]
pub enum DeclSpecifierKind {
    Storage(StorageClass),
    Qualifier(Qualifier),
    Type(TypeSpecifier),
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StorageClass {
    Extern,
    Static,
    Auto,
    Register,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Qualifier {
    Const,
    Volatile,
    Restrict,
    Inline,
}

#[derive(Clone, Debug)]
pub enum TypeSpecifier {
    Void,
    Char,
    Short,
    Int,
    Long,
    Float,
    Double,
    Signed,
    Unsigned,
    Bool,
    Struct(StructSpec),
    Union(StructSpec),
    Enum(EnumSpec),
    TypedefName(Name),
    /// `probchar`, `probint`, `probfloat`, `probbool`: the probabilistic duals.
    Prob(ProbKind),
    /// `compound { ... }`: a joint distribution, declared like a struct.
    Compound(StructSpec),
    /// `fa`: a function approximator.
    Fa,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ProbKind {
    Char,
    Int,
    Float,
    Bool,
}

#[derive(Clone, Debug)]
pub struct StructSpec {
    pub tag: Option<Name>,
    /// `None` for a reference such as `struct point p;`.
    pub fields: Option<Vec<StructField>>,
    pub span: Span,
}

#[derive(Clone, Debug)]
pub struct StructField {
    pub specifiers: DeclSpecifiers,
    pub declarators: Vec<Declarator>,
    pub span: Span,
}

#[derive(Clone, Debug)]
pub struct EnumSpec {
    pub tag: Option<Name>,
    pub enumerators: Option<Vec<Enumerator>>,
    pub span: Span,
}

#[derive(Clone, Debug)]
pub struct Enumerator {
    pub name: Name,
    pub value: Option<Expr>,
}

#[derive(Clone, Debug)]
pub struct InitDeclarator {
    pub declarator: Declarator,
    pub init: Option<Initializer>,
}

#[derive(Clone, Debug)]
pub enum Initializer {
    Expr(Expr),
    List(Vec<Initializer>, Span),
}

impl Initializer {
    pub fn span(&self) -> Span {
        match self {
            Initializer::Expr(e) => e.span,
            Initializer::List(_, span) => *span,
        }
    }
}

/// A declarator, as nested as C writes it: `*a[10]` is `Pointer(Array(Name(a), 10))`.
#[derive(Clone, Debug)]
pub struct Declarator {
    pub kind: DeclaratorKind,
    pub span: Span,
}

#[derive(Clone, Debug)]
pub enum DeclaratorKind {
    /// `None` in an abstract declarator (a type name or an unnamed parameter).
    Name(Option<Name>),
    Pointer(Vec<Qualifier>, Box<Declarator>),
    Array(Box<Declarator>, Option<Box<Expr>>),
    /// `None`: `f()`, no prototype.
    Function(Box<Declarator>, Option<ParamList>),
}

impl Declarator {
    pub fn abstract_at(span: Span) -> Declarator {
        Declarator {
            kind: DeclaratorKind::Name(None),
            span,
        }
    }

    /// `* const name`: the declared pointer itself is read-only.
    pub fn is_const_pointer(&self) -> bool {
        match &self.kind {
            DeclaratorKind::Pointer(qualifiers, inner) => match inner.kind {
                DeclaratorKind::Name(_) => qualifiers.contains(&Qualifier::Const),
                _ => inner.is_const_pointer(),
            },
            DeclaratorKind::Name(_) => false,
            DeclaratorKind::Array(inner, _) | DeclaratorKind::Function(inner, _) => {
                inner.is_const_pointer()
            }
        }
    }

    pub fn name(&self) -> Option<&Name> {
        match &self.kind {
            DeclaratorKind::Name(name) => name.as_ref(),
            DeclaratorKind::Pointer(_, inner)
            | DeclaratorKind::Array(inner, _)
            | DeclaratorKind::Function(inner, _) => inner.name(),
        }
    }
}

#[derive(Clone, Debug)]
pub struct ParamList {
    pub params: Vec<ParamDecl>,
    pub variadic: bool,
    pub span: Span,
}

#[derive(Clone, Debug)]
pub struct ParamDecl {
    pub specifiers: DeclSpecifiers,
    pub declarator: Declarator,
    pub span: Span,
}

#[derive(Clone, Debug)]
pub struct TypeName {
    pub specifiers: DeclSpecifiers,
    pub declarator: Declarator,
    pub span: Span,
}

#[derive(Clone, Debug)]
pub struct Block {
    pub items: Vec<Stmt>,
    pub span: Span,
}

#[derive(Clone, Debug)]
pub struct Stmt {
    pub kind: StmtKind,
    pub span: Span,
}

#[derive(Clone, Debug)]
pub enum StmtKind {
    /// `e;`, or `;` alone.
    Expr(Option<Expr>),
    Decl(Declaration),
    Block(Block),
    If(Expr, Box<Stmt>, Option<Box<Stmt>>),
    While(Expr, Box<Stmt>),
    DoWhile(Box<Stmt>, Expr),
    For(Option<Box<Stmt>>, Option<Expr>, Option<Expr>, Box<Stmt>),
    Switch(Expr, Box<Stmt>),
    Case(Expr, Box<Stmt>),
    Default(Box<Stmt>),
    Break,
    Continue,
    Return(Option<Expr>),
    Goto(Name),
    Labeled(Name, Box<Stmt>),
    /// `probloop(in; out) body`.
    ProbLoop(Vec<Expr>, Vec<Expr>, Box<Stmt>),
    /// `target <- value;`: the training operator.
    Train(Expr, Expr),
}

#[derive(Clone, Debug)]
pub struct Expr {
    pub kind: ExprKind,
    pub span: Span,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UnaryOp {
    Neg,
    Plus,
    Not,
    BitNot,
    Deref,
    AddrOf,
    PreInc,
    PreDec,
    PostInc,
    PostDec,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BinaryOp {
    Mul,
    Div,
    Rem,
    Add,
    Sub,
    Shl,
    Shr,
    Lt,
    Gt,
    Le,
    Ge,
    Eq,
    Ne,
    BitAnd,
    BitXor,
    BitOr,
    And,
    Or,
    /// `#`, the Bayes operator.
    Bayes,
}

impl BinaryOp {
    pub fn symbol(self) -> &'static str {
        use BinaryOp::*;
        match self {
            Mul => "*",
            Div => "/",
            Rem => "%",
            Add => "+",
            Sub => "-",
            Shl => "<<",
            Shr => ">>",
            Lt => "<",
            Gt => ">",
            Le => "<=",
            Ge => ">=",
            Eq => "==",
            Ne => "!=",
            BitAnd => "&",
            BitXor => "^",
            BitOr => "|",
            And => "&&",
            Or => "||",
            Bayes => "#",
        }
    }
}

#[derive(Clone, Debug)]
pub enum ExprKind {
    Ident(Name),
    IntLit(Rc<str>),
    FloatLit(Rc<str>),
    CharLit(Rc<str>),
    /// Adjacent literals, concatenated as C does.
    StrLit(Vec<Rc<str>>),
    Unary(UnaryOp, Box<Expr>),
    Binary(BinaryOp, Box<Expr>, Box<Expr>),
    /// `a = b`, or `a op= b` with the operator.
    Assign(Option<BinaryOp>, Box<Expr>, Box<Expr>),
    Conditional(Box<Expr>, Box<Expr>, Box<Expr>),
    Comma(Box<Expr>, Box<Expr>),
    Call(Box<Expr>, Vec<Expr>),
    Index(Box<Expr>, Box<Expr>),
    Member(Box<Expr>, Name),
    Arrow(Box<Expr>, Name),
    Cast(Box<TypeName>, Box<Expr>),
    SizeofExpr(Box<Expr>),
    SizeofType(Box<TypeName>),
    /// A CES list constant `{{value, prob}, ...}`, only as the right side of `=`.
    List(Vec<Initializer>),
}

/// Value and suffix of a C integer constant; `None` if it does not fit 64 bits or is malformed.
pub fn parse_int_literal(text: &str) -> Option<(u64, IntSuffix)> {
    let lower = text.to_ascii_lowercase();
    let digits_end = lower.trim_end_matches(['u', 'l']).len();
    let (digits, suffix) = lower.split_at(digits_end);
    let suffix = match suffix {
        "" => IntSuffix {
            unsigned: false,
            longs: 0,
        },
        "u" => IntSuffix {
            unsigned: true,
            longs: 0,
        },
        "l" => IntSuffix {
            unsigned: false,
            longs: 1,
        },
        "ul" | "lu" => IntSuffix {
            unsigned: true,
            longs: 1,
        },
        "ll" => IntSuffix {
            unsigned: false,
            longs: 2,
        },
        "ull" | "llu" => IntSuffix {
            unsigned: true,
            longs: 2,
        },
        _ => return None,
    };
    let value = if let Some(hex) = digits.strip_prefix("0x") {
        u64::from_str_radix(hex, 16).ok()?
    } else if digits.len() > 1 && digits.starts_with('0') {
        u64::from_str_radix(&digits[1..], 8).ok()?
    } else {
        digits.parse().ok()?
    };
    Some((value, suffix))
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct IntSuffix {
    pub unsigned: bool,
    /// 0, 1 (`l`) or 2 (`ll`).
    pub longs: u8,
}

/// A floating constant's value and whether it is a `float` (`f` suffix).
pub fn parse_float_literal(text: &str) -> Option<(f64, bool)> {
    let is_float = text.ends_with(['f', 'F']);
    let digits = text.trim_end_matches(['f', 'F', 'l', 'L']);
    if digits.starts_with("0x") || digits.starts_with("0X") {
        return None;
    }
    digits.parse().ok().map(|v| (v, is_float))
}

/// The `int` value of a character constant, as gcc computes it (multi-character constants included).
pub fn parse_char_literal(text: &str) -> Option<i32> {
    let bytes = unescape(text.strip_prefix('\'')?.strip_suffix('\'')?)?;
    match bytes.as_slice() {
        [] => None,
        [single] => Some(*single as i8 as i32),
        many => Some(
            many.iter()
                .fold(0i32, |acc, &b| acc.wrapping_shl(8) | b as i32),
        ),
    }
}

/// The bytes of a string literal, without the terminating NUL.
pub fn parse_string_literal(text: &str) -> Option<Vec<u8>> {
    unescape(text.strip_prefix('"')?.strip_suffix('"')?)
}

fn unescape(body: &str) -> Option<Vec<u8>> {
    let bytes = body.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        let b = bytes[i];
        i += 1;
        if b != b'\\' {
            out.push(b);
            continue;
        }
        let escape = *bytes.get(i)?;
        i += 1;
        let value = match escape {
            b'n' => b'\n',
            b't' => b'\t',
            b'r' => b'\r',
            b'a' => 7,
            b'b' => 8,
            b'f' => 12,
            b'v' => 11,
            b'e' => 27,
            b'\\' | b'\'' | b'"' | b'?' => escape,
            b'x' => {
                let start = i;
                while i < bytes.len() && bytes[i].is_ascii_hexdigit() {
                    i += 1;
                }
                u32::from_str_radix(body.get(start..i)?, 16).ok()? as u8
            }
            b'0'..=b'7' => {
                let start = i - 1;
                while i < bytes.len() && i - start < 3 && (b'0'..=b'7').contains(&bytes[i]) {
                    i += 1;
                }
                u32::from_str_radix(&body[start..i], 8).ok()? as u8
            }
            _ => return None,
        };
        out.push(value);
    }
    Some(out)
}
