//! C's types, their sizes under the LP64 model that gcc uses on x86-64, and the conversion rules.

use std::fmt;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum IntTy {
    Bool,
    Char,
    SChar,
    UChar,
    Short,
    UShort,
    Int,
    UInt,
    Long,
    ULong,
    LongLong,
    ULongLong,
}

impl IntTy {
    pub fn size(self) -> u64 {
        use IntTy::*;
        match self {
            Bool | Char | SChar | UChar => 1,
            Short | UShort => 2,
            Int | UInt => 4,
            Long | ULong | LongLong | ULongLong => 8,
        }
    }

    pub fn is_signed(self) -> bool {
        use IntTy::*;
        matches!(self, Char | SChar | Short | Int | Long | LongLong)
    }

    /// Conversion rank (C11 6.3.1.1).
    fn rank(self) -> u8 {
        use IntTy::*;
        match self {
            Bool => 0,
            Char | SChar | UChar => 1,
            Short | UShort => 2,
            Int | UInt => 3,
            Long | ULong => 4,
            LongLong | ULongLong => 5,
        }
    }

    fn to_unsigned(self) -> IntTy {
        use IntTy::*;
        match self {
            Char | SChar => UChar,
            Short => UShort,
            Int => UInt,
            Long => ULong,
            LongLong => ULongLong,
            other => other,
        }
    }

    /// The integer promotions: everything narrower than `int` becomes `int`.
    pub fn promote(self) -> IntTy {
        if self.rank() < IntTy::Int.rank() {
            IntTy::Int
        } else {
            self
        }
    }

    /// The usual arithmetic conversions for two (promoted) integer types.
    pub fn common(a: IntTy, b: IntTy) -> IntTy {
        let (a, b) = (a.promote(), b.promote());
        if a == b {
            return a;
        }
        if a.is_signed() == b.is_signed() {
            return if a.rank() >= b.rank() { a } else { b };
        }
        let (signed, unsigned) = if a.is_signed() { (a, b) } else { (b, a) };
        if unsigned.rank() >= signed.rank() {
            unsigned
        } else if signed.size() > unsigned.size() {
            signed
        } else {
            signed.to_unsigned()
        }
    }

    pub fn rust_name(self) -> &'static str {
        use IntTy::*;
        match self {
            Bool => "u8",
            Char | SChar => "i8",
            UChar => "u8",
            Short => "i16",
            UShort => "u16",
            Int => "i32",
            UInt => "u32",
            Long | LongLong => "i64",
            ULong | ULongLong => "u64",
        }
    }

    pub fn c_name(self) -> &'static str {
        use IntTy::*;
        match self {
            Bool => "_Bool",
            Char => "char",
            SChar => "signed char",
            UChar => "unsigned char",
            Short => "short",
            UShort => "unsigned short",
            Int => "int",
            UInt => "unsigned int",
            Long => "long",
            ULong => "unsigned long",
            LongLong => "long long",
            ULongLong => "unsigned long long",
        }
    }

    /// Wraps `value` into this type's range, as a conversion to it does.
    pub fn wrap(self, value: i128) -> i128 {
        if self == IntTy::Bool {
            return (value != 0) as i128;
        }
        let bits = self.size() * 8;
        let masked = value & ((1i128 << bits) - 1);
        if self.is_signed() && masked >= 1i128 << (bits - 1) {
            masked - (1i128 << bits)
        } else {
            masked
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct StructId(pub u32);

#[derive(Clone, Debug, PartialEq)]
pub enum Type {
    Void,
    Int(IntTy),
    Float,
    Double,
    Pointer(Box<Type>),
    /// `None`: an array of unknown size (`extern int a[];`), only before its size is known.
    Array(Box<Type>, Option<u64>),
    Function(Box<FunctionType>),
    Struct(StructId),
    /// `probchar`, `probint`, `probfloat`, `probbool`: a distribution over the dual's values.
    Prob(ProbTy),
    /// A `compound`: a joint distribution over its fields, each itself probabilistic.
    Compound(StructId),
    /// `fa`: a handle to a function approximator.
    Fa,
    /// A `float` or `double` that carries its gradient with respect to approximators'
    /// parameters. Only `sema::grad` gives it to values, after checking.
    Grad,
}

/// The probabilistic types, each the dual of a conventional one.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ProbTy {
    Char,
    Int,
    Float,
    Bool,
}

impl ProbTy {
    /// The conventional type whose values the distribution ranges over.
    pub fn dual(self) -> Type {
        match self {
            ProbTy::Char => Type::Int(IntTy::Char),
            ProbTy::Int => Type::Int(IntTy::Int),
            ProbTy::Float => Type::Float,
            ProbTy::Bool => Type::Int(IntTy::Bool),
        }
    }

    /// The probabilistic type that holds values of an arithmetic type.
    pub fn of(ty: &Type) -> ProbTy {
        match ty {
            Type::Float | Type::Double => ProbTy::Float,
            Type::Int(IntTy::Bool) => ProbTy::Bool,
            Type::Int(IntTy::Char | IntTy::SChar | IntTy::UChar) => ProbTy::Char,
            _ => ProbTy::Int,
        }
    }

    pub fn is_float(self) -> bool {
        self == ProbTy::Float
    }

    pub fn c_name(self) -> &'static str {
        match self {
            ProbTy::Char => "probchar",
            ProbTy::Int => "probint",
            ProbTy::Float => "probfloat",
            ProbTy::Bool => "probbool",
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct FunctionType {
    pub ret: Type,
    /// `None`: declared without a prototype, `f()`.
    pub params: Option<Vec<Type>>,
    pub variadic: bool,
}

pub const INT: Type = Type::Int(IntTy::Int);

impl Type {
    pub fn pointer_to(self) -> Type {
        Type::Pointer(Box::new(self))
    }

    pub fn is_integer(&self) -> bool {
        matches!(self, Type::Int(_))
    }

    pub fn is_floating(&self) -> bool {
        matches!(self, Type::Float | Type::Double)
    }

    pub fn is_arithmetic(&self) -> bool {
        self.is_integer() || self.is_floating()
    }

    pub fn is_pointer(&self) -> bool {
        matches!(self, Type::Pointer(_))
    }

    pub fn is_scalar(&self) -> bool {
        self.is_arithmetic() || self.is_pointer()
    }

    pub fn pointee(&self) -> Option<&Type> {
        match self {
            Type::Pointer(t) => Some(t),
            _ => None,
        }
    }

    /// What an expression of this type becomes when used as a value: arrays decay to pointers,
    /// functions to function pointers.
    pub fn decayed(&self) -> Type {
        match self {
            Type::Array(element, _) => Type::Pointer(element.clone()),
            other => other.clone(),
        }
    }

    /// The usual arithmetic conversions.
    pub fn common_arithmetic(a: &Type, b: &Type) -> Type {
        match (a, b) {
            (Type::Double, _) | (_, Type::Double) => Type::Double,
            (Type::Float, _) | (_, Type::Float) => Type::Float,
            (Type::Int(x), Type::Int(y)) => Type::Int(IntTy::common(*x, *y)),
            _ => a.clone(),
        }
    }

    pub fn is_probabilistic(&self) -> bool {
        matches!(self, Type::Prob(_) | Type::Compound(_))
    }

    /// Values of this type own heap memory (distributions): Rust copies them with `.clone()`.
    pub fn is_copy(&self, structs: &[StructDef]) -> bool {
        match self {
            Type::Prob(_) | Type::Compound(_) | Type::Grad => false,
            Type::Array(element, _) => element.is_copy(structs),
            Type::Struct(id) => structs[id.0 as usize]
                .fields
                .iter()
                .all(|f| f.ty.is_copy(structs)),
            _ => true,
        }
    }

    pub fn promoted(&self) -> Type {
        match self {
            Type::Int(i) => Type::Int(i.promote()),
            other => other.clone(),
        }
    }
}

/// A struct's definition; the checker numbers them and codegen emits one Rust struct each.
#[derive(Clone, Debug)]
pub struct StructDef {
    /// The C tag, or a name made up for an anonymous struct.
    pub name: String,
    pub fields: Vec<Field>,
    pub complete: bool,
    /// Declared in a system header: provided by the runtime (e.g. `FILE`).
    pub is_system: bool,
    /// For a compound: the struct of its fields' duals, which a `probloop` body works with.
    pub compound_dual: Option<StructId>,
}

#[derive(Clone, Debug)]
pub struct Field {
    pub name: String,
    pub ty: Type,
}

/// Sizes and alignments, needed by `sizeof`; the same as gcc's on x86-64 and as Rust's `repr(C)`.
pub fn size_align(ty: &Type, structs: &[StructDef]) -> Option<(u64, u64)> {
    Some(match ty {
        Type::Void
        | Type::Function(_)
        | Type::Prob(_)
        | Type::Compound(_)
        | Type::Fa
        | Type::Grad => return None,
        Type::Int(i) => (i.size(), i.size()),
        Type::Float => (4, 4),
        Type::Double | Type::Pointer(_) => (8, 8),
        Type::Array(element, n) => {
            let (size, align) = size_align(element, structs)?;
            (size * (*n)?, align)
        }
        Type::Struct(id) => {
            let def = &structs[id.0 as usize];
            if !def.complete {
                return None;
            }
            let (mut size, mut align) = (0u64, 1u64);
            for field in &def.fields {
                let (s, a) = size_align(&field.ty, structs)?;
                size = size.div_ceil(a) * a + s;
                align = align.max(a);
            }
            (size.div_ceil(align) * align, align)
        }
    })
}

/// Shows a type the way C writes it, for diagnostics.
pub struct CType<'a> {
    pub ty: &'a Type,
    pub structs: &'a [StructDef],
}

impl fmt::Display for CType<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let show = |ty| CType {
            ty,
            structs: self.structs,
        };
        match self.ty {
            Type::Void => write!(f, "void"),
            Type::Int(i) => write!(f, "{}", i.c_name()),
            Type::Float => write!(f, "float"),
            Type::Double => write!(f, "double"),
            Type::Pointer(t) => write!(f, "{} *", show(t)),
            Type::Array(t, Some(n)) => write!(f, "{}[{n}]", show(t)),
            Type::Array(t, None) => write!(f, "{}[]", show(t)),
            Type::Function(ft) => write!(f, "function returning {}", show(&ft.ret)),
            Type::Struct(id) => write!(f, "struct {}", self.structs[id.0 as usize].name),
            Type::Prob(p) => write!(f, "{}", p.c_name()),
            Type::Fa => write!(f, "fa"),
            Type::Grad => write!(f, "double"),
            Type::Compound(id) => match self.structs[id.0 as usize].name.as_str() {
                name if name.starts_with("anonymous_") => write!(f, "compound"),
                name => write!(f, "compound {name}"),
            },
        }
    }
}
