//! Random C program generator for differential testing of `cesc` against gcc,
//! in the spirit of csmith but sized for the subset cesc supports.
//!
//! [`generate`] maps a seed to a complete C99 program (only `<stdio.h>`) that
//! mixes all integer types in expressions, so that integer promotions and the
//! usual arithmetic conversions get exercised, and uses if/else, bounded
//! loops, switch with fallthrough, break/continue, nested blocks with
//! shadowing, 1-D and 2-D arrays, structs (with array and struct members),
//! struct assignment, and functions taking and returning integers and structs
//! by value (including bounded recursion). It prints selected variables after
//! each phase and, at the end, a checksum of all globals; `main` returns
//! `checksum & 0x7f`. The output is a pure function of the seed and the
//! [`Config`]: the PRNG is a local splitmix64 and all collections are ordered.
//!
//! # Guarantees
//!
//! The programs are free of undefined and unspecified behaviour on x86-64 gcc
//! (int 32-bit, long 64-bit, plain char signed), by construction:
//!
//! * Every expression carries its exact C type (computed with the C99
//!   promotion and conversion rules) and a conservative bound on its magnitude
//!   (`|v| <= 2^mag`) and sign. Signed `+ - *` and unary `-` are emitted
//!   inline only when the bounds prove they cannot overflow (e.g.
//!   `unsigned char * short` in `int`); otherwise they go through `static`
//!   `safe_*` helpers (emitted at the top, only those used) that return the
//!   left operand when the operation would overflow. Division and modulo
//!   always use helpers that check for zero and `MIN / -1`. Shifts either use
//!   helpers that check the amount and (for signed types) negative or
//!   overflowing left operands, or are inline on an unsigned left operand with
//!   the amount masked by `& (width - 1)`. Unsigned arithmetic is inline since
//!   it wraps; narrow unsigned types promote to `int`, which the type
//!   computation accounts for. The only implementation-defined behaviours
//!   used are conversion to a narrower signed type (gcc wraps) and right
//!   shift of negative values (gcc shifts arithmetically).
//! * Array indexes are constants, loop counters whose range is known to fit,
//!   or `(unsigned int)e % N` / `e & (N - 1)`.
//! * Besides the store of an assignment statement, a full expression contains
//!   at most one side effect (assignment, compound assignment, `++`/`--`),
//!   on a different variable that is read nowhere else in that full
//!   expression (left-hand side included). Functions called inside
//!   expressions never touch globals; functions that do are only called as
//!   statements (`f(...);` or `x = f(...);`) with side-effect-free arguments.
//!   So evaluation order cannot change the result.
//! * `++`/`--` are only applied to unsigned or narrower-than-int objects.
//!   All variables are initialized at their declaration, and a declaration's
//!   initializer never mentions the name being declared.
//! * Expressions gcc could fold to a constant are cast explicitly before an
//!   implicit narrowing conversion, comparisons gcc could decide at compile
//!   time are avoided, and every variable (locals that are never read are
//!   folded into an outer variable with `^=`, or `(void)`-cast), helper and
//!   function is used, so gcc `-Wall` stays quiet.
//!
//! Running time is bounded by construction: loops run a fresh, unmodifiable
//! counter up to (or down from) a small constant, recursion depth is a
//! literal argument checked by the callee, and the generator keeps an
//! estimate of executed statements (loop trip counts multiplied, callee costs
//! included) under [`Config::work_budget`].

use std::collections::BTreeSet;
use std::fmt::Write as _;

/// Knobs for the generator; [`Config::default`] gives 50-200 line programs.
#[derive(Clone, Debug)]
pub struct Config {
    /// Maximum nesting of compound statements (if, loops, switch, blocks).
    pub max_stmt_depth: u32,
    /// Maximum depth of generated expression trees.
    pub max_expr_depth: u32,
    /// Number of phases in `main`; each ends with a `printf`.
    pub phases: usize,
    /// Maximum number of functions besides `main` and the helpers.
    pub max_funcs: usize,
    /// Maximum loop trip count.
    pub max_trip: u64,
    /// Upper bound on the estimated number of statements executed by `main`.
    pub work_budget: u64,
    /// Upper bound on the estimated statements executed by one function call.
    pub func_budget: u64,
}

impl Default for Config {
    fn default() -> Self {
        Config {
            max_stmt_depth: 3,
            max_expr_depth: 3,
            phases: 3,
            max_funcs: 4,
            max_trip: 8,
            work_budget: 40_000,
            func_budget: 2_000,
        }
    }
}

/// The program for `seed` with the default [`Config`].
pub fn generate(seed: u64) -> String {
    generate_with(seed, &Config::default())
}

/// The program for `seed` with the given configuration.
pub fn generate_with(seed: u64, cfg: &Config) -> String {
    Gen::new(seed, cfg).program(seed)
}

/// splitmix64: tiny, fast and identical on every platform.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }

    /// Uniform in `lo..=hi`.
    fn range(&mut self, lo: u64, hi: u64) -> u64 {
        lo + self.below(hi - lo + 1)
    }

    fn chance(&mut self, num: u64, den: u64) -> bool {
        self.below(den) < num
    }

    fn index(&mut self, len: usize) -> usize {
        self.below(len as u64) as usize
    }

    fn pick<T: Clone>(&mut self, items: &[T]) -> T {
        items[self.index(items.len())].clone()
    }
}

#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Debug)]
enum IntTy {
    Char,
    SChar,
    UChar,
    Short,
    UShort,
    Int,
    UInt,
    Long,
    ULong,
    LLong,
    ULLong,
}

use IntTy::*;

impl IntTy {
    const ALL: [IntTy; 11] = [
        Char, SChar, UChar, Short, UShort, Int, UInt, Long, ULong, LLong, ULLong,
    ];

    fn c_name(self) -> &'static str {
        match self {
            Char => "char",
            SChar => "signed char",
            UChar => "unsigned char",
            Short => "short",
            UShort => "unsigned short",
            Int => "int",
            UInt => "unsigned int",
            Long => "long",
            ULong => "unsigned long",
            LLong => "long long",
            ULLong => "unsigned long long",
        }
    }

    /// Short name used in helper function names.
    fn tag(self) -> &'static str {
        match self {
            Char => "char",
            SChar => "schar",
            UChar => "uchar",
            Short => "short",
            UShort => "ushort",
            Int => "int",
            UInt => "uint",
            Long => "long",
            ULong => "ulong",
            LLong => "llong",
            ULLong => "ullong",
        }
    }

    fn bits(self) -> u32 {
        match self {
            Char | SChar | UChar => 8,
            Short | UShort => 16,
            Int | UInt => 32,
            _ => 64,
        }
    }

    fn signed(self) -> bool {
        matches!(self, Char | SChar | Short | Int | Long | LLong)
    }

    fn rank(self) -> u32 {
        match self {
            Char | SChar | UChar => 1,
            Short | UShort => 2,
            Int | UInt => 3,
            Long | ULong => 4,
            LLong | ULLong => 5,
        }
    }

    fn min(self) -> i128 {
        if self.signed() {
            -(1i128 << (self.bits() - 1))
        } else {
            0
        }
    }

    fn max(self) -> i128 {
        if self.signed() {
            (1i128 << (self.bits() - 1)) - 1
        } else {
            (1i128 << self.bits()) - 1
        }
    }

    fn holds(self, v: i128) -> bool {
        self.min() <= v && v <= self.max()
    }

    /// The integer promotions.
    fn promote(self) -> IntTy {
        if self.rank() < 3 {
            Int
        } else {
            self
        }
    }

    fn unsigned_of(self) -> IntTy {
        match self {
            Char | SChar => UChar,
            Short => UShort,
            Int => UInt,
            Long => ULong,
            LLong => ULLong,
            other => other,
        }
    }

    /// printf conversion for a value of this type (after promotion).
    fn printf(self) -> &'static str {
        match self.promote() {
            UInt => "%u",
            Long => "%ld",
            ULong => "%lu",
            LLong => "%lld",
            ULLong => "%llu",
            _ => "%d",
        }
    }

    /// Literal suffix giving a constant exactly this (promoted) type.
    fn suffix(self) -> &'static str {
        match self {
            UInt => "u",
            Long => "L",
            ULong => "UL",
            LLong => "LL",
            ULLong => "ULL",
            _ => "",
        }
    }

    /// Whether every value of `self` is representable in `to`.
    fn fits_in(self, to: IntTy) -> bool {
        if self.signed() {
            to.signed() && to.bits() >= self.bits()
        } else if to.signed() {
            to.bits() > self.bits()
        } else {
            to.bits() >= self.bits()
        }
    }
}

/// The usual arithmetic conversions (C99 6.3.1.8) on x86-64.
fn uac(a: IntTy, b: IntTy) -> IntTy {
    let (a, b) = (a.promote(), b.promote());
    if a == b {
        return a;
    }
    if a.signed() == b.signed() {
        return if a.rank() >= b.rank() { a } else { b };
    }
    let (s, u) = if a.signed() { (a, b) } else { (b, a) };
    if u.rank() >= s.rank() {
        u
    } else if s.bits() > u.bits() {
        s
    } else {
        s.unsigned_of()
    }
}

/// A C literal of type `t` (narrow types are written as `int` literals).
fn literal_text(t: IntTy, v: i128, hex: bool) -> String {
    let t = t.promote();
    if t.signed() && v == t.min() {
        format!("(-{}{} - 1)", t.max(), t.suffix())
    } else if v < 0 {
        format!("-{}{}", -v, t.suffix())
    } else if hex {
        format!("0x{:X}{}", v, t.suffix())
    } else {
        format!("{}{}", v, t.suffix())
    }
}

/// Smallest `m` with `|v| <= 2^m`.
fn mag_of(v: i128) -> u32 {
    let a = v.unsigned_abs();
    if a <= 1 {
        0
    } else {
        128 - (a - 1).leading_zeros()
    }
}

/// Magnitude bound and sign knowledge for an arbitrary value of type `t`.
fn natural(t: IntTy) -> (u32, bool) {
    if t.signed() {
        (t.bits() - 1, false)
    } else {
        (t.bits(), true)
    }
}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Prec {
    /// Identifier, constant, call, subscript, member, or parenthesized.
    Atom,
    Unary,
    Binary,
    Assign,
    Comma,
}

#[derive(Clone, Debug)]
struct Expr {
    text: String,
    ty: IntTy,
    prec: Prec,
    /// `|value| <= 2^mag`.
    mag: u32,
    /// The value is known to be `>= 0`.
    nonneg: bool,
    /// An integer constant expression.
    konst: bool,
    /// The value, if this is a plain literal.
    lit: Option<i128>,
    /// A truth value (comparison, `!`, `&&`, `||`).
    boolean: bool,
    /// The outermost operator, for gcc's boolean-context warnings.
    top: &'static str,
    /// Contains a literal outside any call, so gcc may fold parts of it.
    has_lit: bool,
}

impl Expr {
    fn atom(text: String, ty: IntTy) -> Expr {
        let (mag, nonneg) = natural(ty);
        Expr {
            text,
            ty,
            prec: Prec::Atom,
            mag,
            nonneg,
            konst: false,
            lit: None,
            boolean: false,
            top: "",
            has_lit: false,
        }
    }

    /// Text usable as the operand of any operator.
    fn operand(&self) -> String {
        if self.prec == Prec::Atom {
            self.text.clone()
        } else {
            format!("({})", self.text)
        }
    }

    /// Text usable as a function argument or assignment right-hand side.
    fn arg(&self) -> String {
        if self.prec == Prec::Comma {
            format!("({})", self.text)
        } else {
            self.text.clone()
        }
    }

    /// Text usable as a controlling expression (no bare assignment).
    fn cond(&self) -> String {
        if self.prec == Prec::Assign {
            format!("({})", self.text)
        } else {
            self.text.clone()
        }
    }
}

/// Whether converting `e` to `r` provably keeps its value.
fn preserves(e: &Expr, r: IntTy) -> bool {
    e.ty.fits_in(r)
        || (r.signed() && e.mag + 2 <= r.bits())
        || (!r.signed() && e.nonneg && e.mag < r.bits())
}

/// Magnitude and sign of `e` after conversion to `r`.
fn conv(e: &Expr, r: IntTy) -> (u32, bool) {
    if preserves(e, r) {
        (e.mag, e.nonneg || !r.signed())
    } else {
        natural(r)
    }
}

fn cast(e: Expr, t: IntTy) -> Expr {
    let (mag, nonneg) = conv(&e, t);
    Expr {
        text: format!("({}){}", t.c_name(), e.operand()),
        ty: t,
        prec: Prec::Unary,
        mag,
        nonneg,
        konst: e.konst,
        lit: e.lit.filter(|&v| t.holds(v)),
        boolean: e.boolean,
        top: e.top,
        has_lit: e.has_lit,
    }
}

/// `e` prepared for implicit conversion to `t`: constants that would change
/// value get an explicit cast (keeps gcc's -Woverflow quiet).
fn convert(e: Expr, t: IntTy) -> Expr {
    let foldable = e.konst || e.has_lit;
    if e.ty == t || !foldable || e.lit.is_some_and(|v| t.holds(v)) {
        e
    } else {
        cast(e, t)
    }
}

/// Whether gcc warns about `e` in a boolean context (-Wint-in-bool-context).
fn risky(e: &Expr) -> bool {
    matches!(e.top, "*" | "<<" | "?:")
}

/// `e` prepared for a boolean context: gcc folds constant parts (even
/// `C & (x ? y : 20)` becomes a `?:` of constants) and then warns, so such
/// values are compared explicitly (`> 0` for `x | C`, where `!= 0` would
/// draw -Wtautological-compare).
fn truth(e: Expr) -> Expr {
    if !e.boolean && (risky(&e) || e.has_lit) {
        let cmp = if e.top == "|" { ">" } else { "!=" };
        Expr {
            text: format!("{} {cmp} 0", e.operand()),
            ty: Int,
            prec: Prec::Binary,
            mag: 0,
            nonneg: true,
            boolean: true,
            top: "!=",
            lit: None,
            ..e
        }
    } else {
        e
    }
}

#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Debug)]
enum Op {
    Add,
    Sub,
    Mul,
    Div,
    Mod,
    Shl,
    Shr,
    And,
    Or,
    Xor,
}

impl Op {
    fn sym(self) -> &'static str {
        match self {
            Op::Add => "+",
            Op::Sub => "-",
            Op::Mul => "*",
            Op::Div => "/",
            Op::Mod => "%",
            Op::Shl => "<<",
            Op::Shr => ">>",
            Op::And => "&",
            Op::Or => "|",
            Op::Xor => "^",
        }
    }

    fn name(self) -> &'static str {
        match self {
            Op::Add => "add",
            Op::Sub => "sub",
            Op::Mul => "mul",
            Op::Div => "div",
            Op::Mod => "mod",
            Op::Shl => "shl",
            Op::Shr => "shr",
            Op::And => "and",
            Op::Or => "or",
            Op::Xor => "xor",
        }
    }
}

const ALL_OPS: [Op; 10] = [
    Op::Add,
    Op::Sub,
    Op::Mul,
    Op::Div,
    Op::Mod,
    Op::Shl,
    Op::Shr,
    Op::And,
    Op::Or,
    Op::Xor,
];

#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Debug)]
enum Helper {
    Bin(Op, IntTy),
    Neg(IntTy),
}

impl Helper {
    fn name(self) -> String {
        match self {
            Helper::Bin(op, t) => format!("safe_{}_{}", op.name(), t.tag()),
            Helper::Neg(t) => format!("safe_neg_{}", t.tag()),
        }
    }

    fn definition(self) -> String {
        let mut s = String::new();
        let name = self.name();
        match self {
            Helper::Neg(t) => {
                let tn = t.c_name();
                let _ = writeln!(
                    s,
                    "static {tn} {name}({tn} a) {{ return a == {min} ? a : -a; }}",
                    min = literal_text(t, t.min(), false)
                );
            }
            Helper::Bin(op, t) => {
                let tn = t.c_name();
                let max = literal_text(t, t.max(), false);
                let min = literal_text(t, t.min(), false);
                let bits = t.bits();
                let (bty, check) = match (op, t.signed()) {
                    (Op::Add, _) => (
                        tn,
                        format!("(b > 0 && a > {max} - b) || (b < 0 && a < {min} - b)"),
                    ),
                    (Op::Sub, _) => (
                        tn,
                        format!("(b < 0 && a > {max} + b) || (b > 0 && a < {min} + b)"),
                    ),
                    (Op::Mul, _) => (
                        tn,
                        format!(
                            "a > 0 ? (b > 0 ? a > {max} / b : b < {min} / a) : (b > 0 ? a < {min} / b : (a != 0 && b < {max} / a))"
                        ),
                    ),
                    (Op::Div | Op::Mod, true) => {
                        (tn, format!("b == 0 || (a == {min} && b == -1)"))
                    }
                    (Op::Div | Op::Mod, false) => (tn, "b == 0".to_string()),
                    (Op::Shl, true) => (
                        "unsigned int",
                        format!("a < 0 || b >= {bits}u || a > ({max} >> b)"),
                    ),
                    (Op::Shl | Op::Shr, _) => ("unsigned int", format!("b >= {bits}u")),
                    (Op::And | Op::Or | Op::Xor, _) => unreachable!("bitwise ops need no helper"),
                };
                let _ = writeln!(
                    s,
                    "static {tn} {name}({tn} a, {bty} b) {{ return ({check}) ? a : a {sym} b; }}",
                    sym = op.sym()
                );
            }
        }
        s
    }
}

/// How a binary operation is emitted.
struct Lowered {
    /// `None`: inline `a op rhs`; `Some`: `helper(a, b)`.
    helper: Option<Helper>,
    /// Right operand text for the inline form.
    rhs: String,
    /// Parameter types of the helper.
    params: (IntTy, IntTy),
    ty: IntTy,
    mag: u32,
    nonneg: bool,
}

#[derive(Clone, PartialEq, Eq, Debug)]
enum Ty {
    Int(IntTy),
    Array(Box<Ty>, u32),
    Struct(usize),
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Target {
    Int,
    Struct(usize),
}

#[derive(Clone, Debug)]
struct Var {
    name: String,
    ty: Ty,
    mutable: bool,
    used: bool,
    /// Loop counter whose value is in `0..bound` while the loop runs.
    bound: Option<u64>,
    counter: bool,
}

impl Var {
    fn new(name: String, ty: Ty) -> Var {
        Var {
            name,
            ty,
            mutable: true,
            used: false,
            bound: None,
            counter: false,
        }
    }
}

#[derive(Clone, Copy)]
enum VarRef {
    Local(usize, usize),
    Global(usize),
}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Shape {
    /// Integer function of its parameters only.
    Pure,
    /// Pure recursive function; first parameter is the remaining depth.
    Rec { binary: bool },
    /// Pure function taking and returning a struct.
    StructFn,
    /// Reads and writes globals; only called as a statement.
    Proc,
}

struct Func {
    name: String,
    shape: Shape,
    params: Vec<Ty>,
    ret: Ty,
    /// Estimated statements executed per call (per level for `Rec`).
    cost: u64,
    called: bool,
}

impl Func {
    fn calls_for_depth(&self, d: u64) -> u64 {
        match self.shape {
            Shape::Rec { binary: true } => (1 << (d + 1)) - 1,
            Shape::Rec { binary: false } => d + 1,
            _ => 1,
        }
    }
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum FnKind {
    Main,
    Pure,
    Proc,
}

/// Per-function generation state.
struct FnState {
    kind: FnKind,
    scopes: Vec<Vec<Var>>,
    lines: Vec<String>,
    indent: usize,
    mult: u64,
    work: u64,
    budget: u64,
    loops: u32,
    switches: u32,
    decl_ok: bool,
    /// Names that may not be read in the current full expression.
    forbid: Vec<String>,
    /// Name of the variable the pending side effect should modify.
    pending: Option<String>,
    /// Functions `0..max_func` may be called.
    max_func: usize,
    /// Generating an index expression (whose own indexes must be simple).
    in_index: bool,
}

impl FnState {
    fn new(kind: FnKind, budget: u64, max_func: usize) -> FnState {
        FnState {
            kind,
            scopes: vec![Vec::new()],
            lines: Vec::new(),
            indent: 1,
            mult: 1,
            work: 0,
            budget,
            loops: 0,
            switches: 0,
            decl_ok: true,
            forbid: Vec::new(),
            pending: None,
            max_func,
            in_index: false,
        }
    }
}

struct Gen<'c> {
    rng: Rng,
    cfg: &'c Config,
    structs: Vec<Vec<Ty>>,
    globals: Vec<Var>,
    funcs: Vec<Func>,
    helpers: BTreeSet<Helper>,
    next_id: u32,
    f: FnState,
    /// Emitted functions (and finally `main`), in order.
    func_text: Vec<String>,
}

impl<'c> Gen<'c> {
    fn new(seed: u64, cfg: &'c Config) -> Self {
        Gen {
            rng: Rng(seed ^ 0x5EED_0FC0_DE00_0000),
            cfg,
            structs: Vec::new(),
            globals: Vec::new(),
            funcs: Vec::new(),
            helpers: BTreeSet::new(),
            next_id: 0,
            f: FnState::new(FnKind::Main, 0, 0),
            func_text: Vec::new(),
        }
    }

    fn fresh(&mut self, prefix: &str) -> String {
        self.next_id += 1;
        format!("{}_{}", prefix, self.next_id)
    }

    fn line(&mut self, s: impl AsRef<str>) {
        let text = format!("{}{}", "    ".repeat(self.f.indent), s.as_ref());
        self.f.lines.push(text);
    }

    fn charge(&mut self, n: u64) {
        self.f.work += self.f.mult * n;
    }

    fn affordable(&self, cost: u64) -> bool {
        self.f.work + self.f.mult * cost <= self.f.budget
    }

    // ----- types and values -------------------------------------------------

    fn int_ty(&mut self) -> IntTy {
        self.rng.pick(&IntTy::ALL)
    }

    fn value(&mut self, t: IntTy) -> i128 {
        let (lo, hi) = (t.min(), t.max());
        let v = match self.rng.below(10) {
            0..=4 => self.rng.range(0, 30) as i128 - 10,
            5 | 6 => self
                .rng
                .pick(&[lo, hi, lo + 1, hi - 1, 0, 1, -1, hi / 2, hi / 2 + 1]),
            7 => {
                let p = 1i128 << self.rng.below(u64::from(t.bits()));
                let v = p + self.rng.range(0, 2) as i128 - 1;
                if t.signed() && self.rng.chance(1, 2) {
                    -v
                } else {
                    v
                }
            }
            _ => {
                let bits = t.bits();
                let u = (self.rng.next() as i128) & ((1i128 << bits) - 1);
                if t.signed() && u > hi {
                    u - (1i128 << bits)
                } else {
                    u
                }
            }
        };
        v.clamp(lo, hi)
    }

    fn reaches(&self, ty: &Ty, target: Target) -> bool {
        match (ty, target) {
            (Ty::Int(_), Target::Int) => true,
            (Ty::Int(_), Target::Struct(_)) => false,
            (Ty::Array(e, _), _) => self.reaches(e, target),
            (Ty::Struct(s), Target::Struct(t)) if *s == t => true,
            (Ty::Struct(s), _) => self.structs[*s].iter().any(|f| self.reaches(f, target)),
        }
    }

    fn struct_ids(&self, ty: &Ty) -> Vec<usize> {
        (0..self.structs.len())
            .filter(|&s| self.reaches(ty, Target::Struct(s)))
            .collect()
    }

    fn decl(&self, ty: &Ty, name: &str) -> String {
        let mut dims = String::new();
        let mut t = ty;
        while let Ty::Array(e, n) = t {
            let _ = write!(dims, "[{n}]");
            t = e;
        }
        let base = match t {
            Ty::Int(i) => i.c_name().to_string(),
            Ty::Struct(s) => format!("struct S{s}"),
            Ty::Array(..) => unreachable!(),
        };
        format!("{base} {name}{dims}")
    }

    fn init(&mut self, ty: &Ty) -> String {
        match ty {
            Ty::Int(t) => {
                let v = self.value(*t);
                let hex = !t.signed() && self.rng.chance(1, 4);
                literal_text(*t, v, hex)
            }
            Ty::Array(e, n) => {
                let items: Vec<String> = (0..*n).map(|_| self.init(e)).collect();
                format!("{{{}}}", items.join(", "))
            }
            Ty::Struct(s) => {
                let fields = self.structs[*s].clone();
                let items: Vec<String> = fields.iter().map(|f| self.init(f)).collect();
                format!("{{{}}}", items.join(", "))
            }
        }
    }

    /// A type for a variable: mostly scalars, sometimes arrays or structs.
    fn var_ty(&mut self, aggregates: u64) -> Ty {
        let r = self.rng.below(100);
        if r >= aggregates {
            return Ty::Int(self.int_ty());
        }
        if !self.structs.is_empty() && self.rng.chance(1, 3) {
            let s = self.rng.index(self.structs.len());
            if self.rng.chance(1, 3) {
                return Ty::Array(Box::new(Ty::Struct(s)), self.rng.range(2, 3) as u32);
            }
            return Ty::Struct(s);
        }
        let elem = Ty::Int(self.int_ty());
        if self.rng.chance(1, 3) {
            let inner = Ty::Array(Box::new(elem), self.rng.range(2, 4) as u32);
            Ty::Array(Box::new(inner), self.rng.range(2, 3) as u32)
        } else {
            Ty::Array(Box::new(elem), self.rng.range(2, 6) as u32)
        }
    }

    // ----- variables --------------------------------------------------------

    fn visible(&self) -> Vec<VarRef> {
        let mut seen: Vec<&str> = Vec::new();
        let mut out = Vec::new();
        for (si, scope) in self.f.scopes.iter().enumerate().rev() {
            for (vi, v) in scope.iter().enumerate().rev() {
                if !seen.contains(&v.name.as_str()) {
                    seen.push(&v.name);
                    out.push(VarRef::Local(si, vi));
                }
            }
        }
        if self.f.kind != FnKind::Pure {
            for (gi, g) in self.globals.iter().enumerate() {
                if !seen.contains(&g.name.as_str()) {
                    out.push(VarRef::Global(gi));
                }
            }
        }
        out
    }

    fn var(&self, r: VarRef) -> &Var {
        match r {
            VarRef::Local(s, v) => &self.f.scopes[s][v],
            VarRef::Global(g) => &self.globals[g],
        }
    }

    fn var_mut(&mut self, r: VarRef) -> &mut Var {
        match r {
            VarRef::Local(s, v) => &mut self.f.scopes[s][v],
            VarRef::Global(g) => &mut self.globals[g],
        }
    }

    fn readable(&self, target: Target) -> Vec<VarRef> {
        self.visible()
            .into_iter()
            .filter(|&r| {
                let v = self.var(r);
                !self.f.forbid.contains(&v.name) && self.reaches(&v.ty, target)
            })
            .collect()
    }

    fn writable(&self, target: Target) -> Vec<VarRef> {
        self.readable(target)
            .into_iter()
            .filter(|&r| self.var(r).mutable)
            .collect()
    }

    fn lookup(&self, name: &str) -> VarRef {
        self.visible()
            .into_iter()
            .find(|&r| self.var(r).name == name)
            .expect("pending side-effect target is visible")
    }

    /// Walks from a variable down to a scalar or struct, choosing indexes and
    /// members; `const_idx` restricts indexes to literals.
    fn walk(&mut self, r: VarRef, target: Target, const_idx: bool) -> (String, Ty) {
        let v = self.var(r);
        let mut text = v.name.clone();
        let mut ty = v.ty.clone();
        loop {
            match ty {
                Ty::Int(_) => return (text, ty),
                Ty::Struct(s) if target == Target::Struct(s) => return (text, ty),
                Ty::Struct(s) => {
                    let fields: Vec<usize> = (0..self.structs[s].len())
                        .filter(|&i| self.reaches(&self.structs[s][i], target))
                        .collect();
                    let i = self.rng.pick(&fields);
                    let _ = write!(text, ".f{i}");
                    ty = self.structs[s][i].clone();
                }
                Ty::Array(e, n) => {
                    let idx = if const_idx {
                        self.rng.below(u64::from(n)).to_string()
                    } else {
                        self.index(n)
                    };
                    let _ = write!(text, "[{idx}]");
                    ty = *e;
                }
            }
        }
    }

    fn index(&mut self, n: u32) -> String {
        let counters: Vec<VarRef> = self
            .visible()
            .into_iter()
            .filter(|&r| {
                let v = self.var(r);
                v.bound.is_some_and(|b| b <= u64::from(n)) && !self.f.forbid.contains(&v.name)
            })
            .collect();
        match self.rng.below(10) {
            0..=4 if !counters.is_empty() => {
                let r = self.rng.pick(&counters);
                self.var(r).name.clone()
            }
            _ if self.f.in_index || self.rng.chance(2, 3) => {
                self.rng.below(u64::from(n)).to_string()
            }
            _ => {
                let saved = self.f.pending.take();
                self.f.in_index = true;
                let e = self.expr(1);
                self.f.in_index = false;
                self.f.pending = saved;
                if n.is_power_of_two() {
                    format!("{} & {}", e.operand(), n - 1)
                } else {
                    format!("(unsigned int){} % {}u", e.operand(), n)
                }
            }
        }
    }

    fn read_int(&mut self, const_idx: bool) -> Option<Expr> {
        let cands = self.readable(Target::Int);
        if cands.is_empty() {
            return None;
        }
        let r = self.rng.pick(&cands);
        self.var_mut(r).used = true;
        let bound = self.var(r).bound;
        let (text, ty) = self.walk(r, Target::Int, const_idx);
        let Ty::Int(t) = ty else { unreachable!() };
        let mut e = Expr::atom(text, t);
        if let Some(b) = bound {
            e.mag = mag_of(b as i128);
            e.nonneg = true;
        }
        Some(e)
    }

    fn read_struct(&mut self, s: usize) -> Option<String> {
        let cands = self.readable(Target::Struct(s));
        if cands.is_empty() {
            return None;
        }
        let r = self.rng.pick(&cands);
        self.var_mut(r).used = true;
        Some(self.walk(r, Target::Struct(s), false).0)
    }

    /// A mutable variable that may be the target of a side effect.
    fn pick_target(&mut self) -> Option<String> {
        let cands = self.writable(Target::Int);
        if cands.is_empty() {
            None
        } else {
            let r = self.rng.pick(&cands);
            Some(self.var(r).name.clone())
        }
    }

    // ----- expressions ------------------------------------------------------

    fn literal(&mut self) -> Expr {
        let t = self
            .rng
            .pick(&[Int, Int, Int, Int, UInt, UInt, Long, ULong, LLong, ULLong]);
        let v = self.value(t);
        let hex = !t.signed() && self.rng.chance(1, 3);
        let text = literal_text(t, v, hex);
        let prec = if v < 0 && !text.starts_with('(') {
            Prec::Unary
        } else {
            Prec::Atom
        };
        Expr {
            text,
            ty: t,
            prec,
            mag: mag_of(v),
            nonneg: v >= 0,
            konst: true,
            lit: Some(v),
            boolean: false,
            top: "",
            has_lit: true,
        }
    }

    fn leaf(&mut self) -> Expr {
        if self.f.pending.is_some() && self.rng.chance(1, 3) {
            return self.side_effect();
        }
        if self.rng.chance(3, 10) {
            return self.literal();
        }
        self.read_int(false).unwrap_or_else(|| self.literal())
    }

    fn expr(&mut self, depth: u32) -> Expr {
        if depth == 0 || self.rng.chance(1, 4) {
            return self.leaf();
        }
        let d = depth - 1;
        match self.rng.below(100) {
            0..=27 => {
                let op = self.rng.pick(&[Op::Add, Op::Sub, Op::Mul]);
                let (a, b) = (self.expr(d), self.expr(d));
                self.binary(op, a, b)
            }
            28..=35 => {
                let op = self.rng.pick(&[Op::Div, Op::Mod]);
                let (a, b) = (self.expr(d), self.expr(d));
                self.binary(op, a, b)
            }
            36..=43 => {
                let op = self.rng.pick(&[Op::Shl, Op::Shr]);
                let mut a = self.expr(d);
                let p = a.ty.promote();
                if p.signed() && self.rng.chance(1, 3) {
                    a = cast(a, p.unsigned_of());
                }
                let b = self.expr(d);
                self.binary(op, a, b)
            }
            44..=53 => {
                let op = self.rng.pick(&[Op::And, Op::Or, Op::Xor]);
                let (mut a, mut b) = (self.expr(d), self.expr(d));
                // gcc rewrites `17 ^ !x` as `x ? 16 : 17` and may then warn
                // in a boolean context; a constant holds no reads, so it can
                // simply be replaced.
                if a.boolean && b.konst {
                    b = self.read_int(false).unwrap_or(b);
                } else if b.boolean && a.konst {
                    a = self.read_int(false).unwrap_or(a);
                }
                self.binary(op, a, b)
            }
            54..=63 => {
                let op = self.rng.pick(&["<", "<=", ">", ">=", "==", "!="]);
                let a = self.expr(d);
                let b = self.expr(d);
                // Avoid comparisons gcc can decide (-Wtautological-compare,
                // -Wbool-compare): `x < x`, `(x < y) == 5`, `(x & 4) == 3`.
                let decidable =
                    |a: &Expr, b: &Expr| (a.boolean || matches!(a.top, "&" | "|")) && b.konst;
                if a.text == b.text || decidable(&a, &b) || decidable(&b, &a) {
                    return self.binary(Op::Xor, a, b);
                }
                self.boolean(format!("{} {} {}", a.operand(), op, b.operand()), &[&a, &b])
            }
            64..=68 => {
                let op = self.rng.pick(&["&&", "||"]);
                let (a, b) = (truth(self.expr(d)), truth(self.expr(d)));
                self.boolean(format!("{} {} {}", a.operand(), op, b.operand()), &[&a, &b])
            }
            69..=76 => {
                let a = self.expr(d);
                self.unary(a)
            }
            77..=83 => {
                let t = self.int_ty();
                let a = self.expr(d);
                cast(a, t)
            }
            84..=89 => {
                let (c, a, b) = (truth(self.expr(d)), self.expr(d), self.expr(d));
                let r = uac(a.ty, b.ty);
                let (ma, na) = conv(&a, r);
                let (mb, nb) = conv(&b, r);
                Expr {
                    text: format!("{} ? {} : {}", c.operand(), a.operand(), b.operand()),
                    ty: r,
                    prec: Prec::Binary,
                    mag: ma.max(mb),
                    nonneg: na && nb,
                    konst: c.konst && a.konst && b.konst,
                    lit: None,
                    boolean: false,
                    top: "?:",
                    has_lit: c.has_lit || a.has_lit || b.has_lit,
                }
            }
            90..=95 => self.call_expr(d).unwrap_or_else(|| self.leaf()),
            _ => {
                if self.f.pending.is_some() {
                    let se = self.side_effect();
                    let e = self.expr(d);
                    Expr {
                        text: format!("{}, {}", se.text, e.arg()),
                        prec: Prec::Comma,
                        konst: false,
                        lit: None,
                        top: ",",
                        has_lit: true,
                        ..e
                    }
                } else {
                    self.leaf()
                }
            }
        }
    }

    fn boolean(&mut self, text: String, parts: &[&Expr]) -> Expr {
        Expr {
            text,
            ty: Int,
            prec: Prec::Binary,
            mag: 0,
            nonneg: true,
            konst: parts.iter().all(|p| p.konst),
            lit: None,
            boolean: true,
            top: "bool",
            has_lit: parts.iter().any(|p| p.has_lit),
        }
    }

    fn unary(&mut self, a: Expr) -> Expr {
        let r = a.ty.promote();
        let (ma, _) = conv(&a, r);
        // `~` on a truth value draws -Wbool-operation: use `-` instead.
        let which = match self.rng.below(3) {
            1 if a.boolean => 0,
            w => w,
        };
        let (text, top, mag, nonneg) = match which {
            0 if !r.signed() => (format!("-{}", a.operand()), "-", r.bits(), true),
            0 if ma + 2 <= r.bits() => (format!("-{}", a.operand()), "-", ma, false),
            0 => {
                let h = Helper::Neg(r);
                self.helpers.insert(h);
                let text = format!("{}({})", h.name(), convert(a, r).arg());
                return Expr::atom(text, r);
            }
            1 if r.signed() => (
                format!("~{}", a.operand()),
                "~",
                (ma + 1).min(r.bits() - 1),
                false,
            ),
            1 => (format!("~{}", a.operand()), "~", r.bits(), true),
            _ => {
                let a = truth(a);
                return self.boolean(format!("!{}", a.operand()), &[&a]);
            }
        };
        Expr {
            text,
            ty: r,
            prec: Prec::Unary,
            mag,
            nonneg,
            konst: a.konst,
            lit: None,
            boolean: false,
            top: if risky(&a) { a.top } else { top },
            has_lit: a.has_lit,
        }
    }

    /// Decides how `a op b` is emitted and what is known about its value.
    fn lower(&mut self, op: Op, a: &Expr, b: &Expr) -> Lowered {
        let inline = |rhs: String, ty: IntTy, mag: u32, nonneg: bool| Lowered {
            helper: None,
            rhs,
            params: (ty, ty),
            ty,
            mag,
            nonneg,
        };
        let helper =
            |h: Helper, params: (IntTy, IntTy), ty: IntTy, mag: u32, nonneg: bool| Lowered {
                helper: Some(h),
                rhs: String::new(),
                params,
                ty,
                mag,
                nonneg,
            };
        let l = match op {
            Op::Add | Op::Sub | Op::Mul => {
                let r = uac(a.ty, b.ty);
                let (ma, na) = conv(a, r);
                let (mb, nb) = conv(b, r);
                let (mag, nonneg) = match op {
                    Op::Mul => (ma + mb, na && nb),
                    Op::Add => (ma.max(mb) + 1, na && nb),
                    _ => (ma.max(mb) + 1, false),
                };
                if !r.signed() {
                    let (mag, nonneg) = natural(r);
                    inline(b.operand(), r, mag, nonneg)
                } else if mag + 2 <= r.bits() {
                    inline(b.operand(), r, mag, nonneg)
                } else {
                    let (mag, nonneg) = natural(r);
                    helper(Helper::Bin(op, r), (r, r), r, mag, nonneg)
                }
            }
            Op::Div | Op::Mod => {
                let r = uac(a.ty, b.ty);
                let (ma, na) = conv(a, r);
                let (_, nb) = conv(b, r);
                let nonneg = if op == Op::Div { na && nb } else { na };
                helper(Helper::Bin(op, r), (r, r), r, ma, nonneg)
            }
            Op::Shl | Op::Shr => {
                let r = a.ty.promote();
                let (mag, nonneg) = if op == Op::Shl {
                    natural(r)
                } else {
                    conv(a, r)
                };
                if !r.signed() && self.rng.chance(2, 3) {
                    let rhs = format!("({} & {})", b.operand(), r.bits() - 1);
                    inline(rhs, r, mag, nonneg)
                } else {
                    helper(Helper::Bin(op, r), (r, UInt), r, mag, nonneg)
                }
            }
            Op::And | Op::Or | Op::Xor => {
                let r = uac(a.ty, b.ty);
                let (ma, na) = conv(a, r);
                let (mb, nb) = conv(b, r);
                let nonneg = if op == Op::And { na || nb } else { na && nb };
                let bound = if r.signed() { r.bits() - 1 } else { r.bits() };
                let mag = if r.signed() || (na && nb) {
                    (ma.max(mb) + 1).min(bound)
                } else {
                    bound
                };
                inline(b.operand(), r, mag, nonneg || !r.signed())
            }
        };
        if let Some(h) = l.helper {
            self.helpers.insert(h);
        }
        l
    }

    fn binary(&mut self, op: Op, a: Expr, b: Expr) -> Expr {
        let l = self.lower(op, &a, &b);
        match l.helper {
            None => Expr {
                text: format!("{} {} {}", a.operand(), op.sym(), l.rhs),
                ty: l.ty,
                prec: Prec::Binary,
                mag: l.mag,
                nonneg: l.nonneg,
                konst: a.konst && b.konst,
                lit: None,
                boolean: false,
                top: op.sym(),
                // gcc folds `x ^ x`, `x - x`, ... like constants.
                has_lit: a.has_lit || b.has_lit || a.text == b.text,
            },
            Some(h) => Expr {
                text: format!(
                    "{}({}, {})",
                    h.name(),
                    convert(a, l.params.0).arg(),
                    convert(b, l.params.1).arg()
                ),
                mag: l.mag,
                nonneg: l.nonneg,
                ..Expr::atom(String::new(), l.ty)
            },
        }
    }

    /// `place op= e`, or `place = helper(place, e)` when that is not safe.
    fn compound(&mut self, place: &str, t: IntTy, e: Expr) -> String {
        let op = self.rng.pick(&ALL_OPS);
        let a = Expr::atom(place.to_string(), t);
        let l = self.lower(op, &a, &e);
        // gcc folds e.g. `c &= 0x4000000` or `x += ~x` for a narrow `c`/`x`
        // and then warns about the implicit conversion back: spell those out.
        let foldable = e.konst || e.has_lit || e.text.contains(place);
        match l.helper {
            None if foldable && !l.ty.fits_in(t) => format!(
                "{} = ({})({} {} {})",
                place,
                t.c_name(),
                a.operand(),
                op.sym(),
                l.rhs
            ),
            None => format!("{} {}= {}", place, op.sym(), l.rhs),
            Some(h) => format!(
                "{} = {}({}, {})",
                place,
                h.name(),
                convert(a, l.params.0).arg(),
                convert(e, l.params.1).arg()
            ),
        }
    }

    /// The pending side effect, on the variable named in `pending`.
    fn side_effect(&mut self) -> Expr {
        let name = self.f.pending.take().expect("pending side effect");
        let r = self.lookup(&name);
        let (place, ty) = self.walk(r, Target::Int, false);
        let Ty::Int(t) = ty else { unreachable!() };
        let incdec = !t.signed() || t.rank() < 3;
        let (text, prec) = match self.rng.below(10) {
            0..=3 => {
                let e = self.expr(1);
                (format!("{} = {}", place, convert(e, t).arg()), Prec::Assign)
            }
            4..=6 => {
                let e = self.expr(1);
                (self.compound(&place, t, e), Prec::Assign)
            }
            _ if incdec => {
                let op = self.rng.pick(&["++", "--"]);
                if self.rng.chance(1, 2) {
                    (format!("{place}{op}"), Prec::Unary)
                } else {
                    (format!("{op}{place}"), Prec::Unary)
                }
            }
            _ => {
                let e = self.literal();
                (format!("{} = {}", place, convert(e, t).arg()), Prec::Assign)
            }
        };
        Expr {
            prec,
            has_lit: true,
            ..Expr::atom(text, t)
        }
    }

    fn args(&mut self, params: &[Ty], depth: u32) -> Option<Vec<String>> {
        let mut out = Vec::new();
        for p in params {
            match p {
                Ty::Int(t) => {
                    let e = self.expr(depth);
                    out.push(convert(e, *t).arg());
                }
                Ty::Struct(s) => out.push(self.read_struct(*s)?),
                Ty::Array(..) => unreachable!("no array parameters"),
            }
        }
        Some(out)
    }

    /// A call of a pure function (int result or a member of a struct result).
    fn call_expr(&mut self, depth: u32) -> Option<Expr> {
        let cands: Vec<usize> = (0..self.f.max_func)
            .filter(|&i| {
                let f = &self.funcs[i];
                f.shape != Shape::Proc && self.affordable(f.cost) && self.args_available(i)
            })
            .collect();
        if cands.is_empty() {
            return None;
        }
        let fi = self.rng.pick(&cands);
        let text = self.call_text(fi, depth)?;
        match self.funcs[fi].ret.clone() {
            Ty::Int(t) => Some(Expr::atom(text, t)),
            Ty::Struct(s) => {
                let fields: Vec<usize> = (0..self.structs[s].len())
                    .filter(|&i| matches!(self.structs[s][i], Ty::Int(_)))
                    .collect();
                let i = self.rng.pick(&fields);
                let Ty::Int(t) = self.structs[s][i] else {
                    unreachable!()
                };
                Some(Expr::atom(format!("{text}.f{i}"), t))
            }
            Ty::Array(..) => unreachable!(),
        }
    }

    /// Whether struct arguments for function `fi` can be read here.
    fn args_available(&self, fi: usize) -> bool {
        self.funcs[fi].params.iter().all(|p| match p {
            Ty::Struct(s) => !self.readable(Target::Struct(*s)).is_empty(),
            _ => true,
        })
    }

    /// `func(args)`, charging its cost; `None` if arguments are unavailable.
    fn call_text(&mut self, fi: usize, depth: u32) -> Option<String> {
        if !self.args_available(fi) {
            return None;
        }
        let params = self.funcs[fi].params.clone();
        let (args, cost) = if let Shape::Rec { .. } = self.funcs[fi].shape {
            let f = &self.funcs[fi];
            let mut d = self.rng.range(0, 6);
            while d > 0 && !self.affordable(f.cost * f.calls_for_depth(d)) {
                d -= 1;
            }
            let cost = f.cost * f.calls_for_depth(d);
            let mut args = vec![d.to_string()];
            args.extend(self.args(&params[1..], depth)?);
            (args, cost)
        } else {
            (self.args(&params, depth)?, self.funcs[fi].cost)
        };
        self.charge(cost);
        self.funcs[fi].called = true;
        Some(format!("{}({})", self.funcs[fi].name, args.join(", ")))
    }

    /// A full expression, with at most one side effect on an unread variable.
    fn full_expr(&mut self, depth: u32) -> Expr {
        let target = if self.rng.chance(1, 4) {
            self.pick_target()
        } else {
            None
        };
        if let Some(t) = &target {
            self.f.forbid.push(t.clone());
            self.f.pending = Some(t.clone());
        }
        let e = self.expr(depth);
        if target.is_some() {
            self.f.forbid.pop();
        }
        self.f.pending = None;
        e
    }

    // ----- statements -------------------------------------------------------

    fn stmt(&mut self, depth: u32) {
        self.charge(1);
        let nest = depth < self.cfg.max_stmt_depth && !self.rng.chance(u64::from(depth), 3);
        let loop_ok = nest && self.f.mult * 2 <= 256 && self.affordable(8);
        match self.rng.below(100) {
            0..=3 if self.f.loops > 0 => self.jump_stmt(),
            0..=35 => self.assign_stmt(),
            36..=45 if nest => self.if_stmt(depth),
            46..=55 if loop_ok => self.for_stmt(depth),
            56..=60 if loop_ok && self.f.decl_ok => self.while_stmt(depth, false),
            61..=64 if loop_ok && self.f.decl_ok => self.while_stmt(depth, true),
            65..=70 if nest => self.switch_stmt(depth),
            71..=75 if nest => self.block_stmt(depth),
            76..=80 if self.f.loops + self.f.switches > 0 => self.jump_stmt(),
            81..=86 if self.struct_assign() => {}
            87..=94 if self.f.kind != FnKind::Pure && self.proc_call() => {}
            _ => self.assign_stmt(),
        }
    }

    fn assign_stmt(&mut self) {
        let Some(lhs) = self.pick_target() else {
            return;
        };
        let lhs_ref = self.lookup(&lhs);
        // Optionally a second side effect inside the right-hand side, on a
        // different variable that is read nowhere else.
        let inner = if self.rng.chance(1, 4) {
            self.f.forbid.push(lhs.clone());
            let t = self.pick_target();
            self.f.forbid.pop();
            t
        } else {
            None
        };
        if let Some(t) = &inner {
            self.f.forbid.push(t.clone());
        }
        let (place, ty) = self.walk(lhs_ref, Target::Int, false);
        let Ty::Int(t) = ty else { unreachable!() };
        self.f.pending = inner.clone();
        let depth = self.cfg.max_expr_depth;
        let text = match self.rng.below(10) {
            0..=5 => {
                let e = self.expr(depth);
                format!("{} = {}", place, convert(e, t).arg())
            }
            6..=8 => {
                let e = self.expr(depth - 1);
                self.compound(&place, t, e)
            }
            _ if !t.signed() || t.rank() < 3 => {
                format!("{}{}", place, self.rng.pick(&["++", "--"]))
            }
            _ => {
                let e = self.expr(depth);
                format!("{} = {}", place, convert(e, t).arg())
            }
        };
        self.f.pending = None;
        if inner.is_some() {
            self.f.forbid.pop();
        }
        self.line(format!("{text};"));
    }

    fn if_stmt(&mut self, depth: u32) {
        let c = truth(self.full_expr(self.cfg.max_expr_depth));
        self.line(format!("if ({}) {{", c.cond()));
        self.scoped_body(depth + 1);
        if self.rng.chance(1, 2) {
            self.line("} else {");
            self.scoped_body(depth + 1);
        }
        self.line("}");
    }

    fn loop_body(&mut self, depth: u32, trips: u64) {
        let saved = self.f.mult;
        self.f.mult *= trips;
        self.f.loops += 1;
        self.scoped_body(depth + 1);
        self.f.loops -= 1;
        self.f.mult = saved;
    }

    fn for_stmt(&mut self, depth: u32) {
        let k = self.rng.range(1, self.cfg.max_trip);
        let n = self.fresh("i");
        let header = match self.rng.below(4) {
            0 => format!("for (int {n} = {}; {n} >= 0; {n}--) {{", k - 1),
            1 => format!("for (int {n} = 0; {n} < {k}; {n} += 2) {{"),
            _ => format!("for (int {n} = 0; {n} < {k}; {n}++) {{"),
        };
        self.line(header);
        let mut v = Var::new(n, Ty::Int(Int));
        v.mutable = false;
        v.used = true;
        v.counter = true;
        v.bound = Some(k);
        self.f.scopes.push(vec![v]);
        self.loop_body(depth, k);
        self.f.scopes.pop();
        self.line("}");
    }

    /// `while` (or `do`-`while`) with a counter incremented first thing in
    /// the body, so `continue` cannot skip it.
    fn while_stmt(&mut self, depth: u32, do_while: bool) {
        let k = self.rng.range(1, self.cfg.max_trip);
        let n = self.fresh(if do_while { "d" } else { "w" });
        self.line(format!("int {n} = 0;"));
        if do_while {
            self.line("do {");
        } else {
            self.line(format!("while ({n} < {k}) {{"));
        }
        let mut v = Var::new(n.clone(), Ty::Int(Int));
        v.mutable = false;
        v.used = true;
        v.counter = true;
        v.bound = Some(k + 1);
        self.f.scopes.last_mut().unwrap().push(v);
        self.f.indent += 1;
        self.line(format!("{n}++;"));
        self.f.indent -= 1;
        self.loop_body(depth, k);
        let last = self.f.scopes.last_mut().unwrap().last_mut().unwrap();
        last.bound = None;
        if do_while {
            self.line(format!("}} while ({n} < {k});"));
        } else {
            self.line("}");
        }
    }

    fn switch_stmt(&mut self, depth: u32) {
        let e = self.full_expr(2);
        let (ctrl, range) = if self.rng.chance(1, 2) {
            (format!("{} & 7", e.operand()), 8)
        } else {
            let m = self.rng.range(3, 6);
            (format!("(unsigned int){} % {}u", e.operand(), m), m)
        };
        self.line(format!("switch ({ctrl}) {{"));
        let mut values: Vec<u64> = (0..range).collect();
        let ncases = self.rng.range(2, 4.min(range)) as usize;
        while values.len() > ncases {
            let i = self.rng.index(values.len());
            values.remove(i);
        }
        let default = self.rng.chance(2, 3);
        let saved = self.f.decl_ok;
        self.f.decl_ok = false;
        self.f.switches += 1;
        for (i, v) in values.iter().enumerate() {
            self.line(format!("case {v}:"));
            self.f.indent += 1;
            for _ in 0..self.rng.range(1, 2) {
                self.stmt(depth + 1);
            }
            if (i + 1 == values.len() && !default) || self.rng.chance(2, 3) {
                self.line("break;");
            }
            self.f.indent -= 1;
        }
        if default {
            self.line("default:");
            self.f.indent += 1;
            self.stmt(depth + 1);
            self.line("break;");
            self.f.indent -= 1;
        }
        self.f.switches -= 1;
        self.f.decl_ok = saved;
        self.line("}");
    }

    fn block_stmt(&mut self, depth: u32) {
        self.line("{");
        self.scoped_body(depth + 1);
        self.line("}");
    }

    fn jump_stmt(&mut self) {
        let c = truth(self.full_expr(2));
        let word = if self.f.loops > 0 && self.rng.chance(1, 2) {
            "continue"
        } else {
            "break"
        };
        self.line(format!("if ({}) {{", c.cond()));
        self.f.indent += 1;
        self.line(format!("{word};"));
        self.f.indent -= 1;
        self.line("}");
    }

    /// `dst = src;` or `dst = func(src, ...);` for some struct type.
    fn struct_assign(&mut self) -> bool {
        let cands: Vec<(VarRef, usize)> = self
            .visible()
            .into_iter()
            .filter(|&r| self.var(r).mutable)
            .flat_map(|r| {
                self.struct_ids(&self.var(r).ty)
                    .into_iter()
                    .map(move |s| (r, s))
            })
            .collect();
        if cands.is_empty() {
            return false;
        }
        let (r, s) = self.rng.pick(&cands);
        let (dst, _) = self.walk(r, Target::Struct(s), false);
        let fns: Vec<usize> = (0..self.f.max_func)
            .filter(|&i| self.funcs[i].ret == Ty::Struct(s) && self.affordable(self.funcs[i].cost))
            .collect();
        let src = if !fns.is_empty() && self.rng.chance(2, 3) {
            let fi = self.rng.pick(&fns);
            self.call_text(fi, 2)
        } else {
            self.read_struct(s)
        };
        let Some(src) = src else { return false };
        self.line(format!("{dst} = {src};"));
        true
    }

    /// `func(args);` or `x = func(args);` for a function touching globals.
    fn proc_call(&mut self) -> bool {
        let fns: Vec<usize> = (0..self.f.max_func)
            .filter(|&i| self.funcs[i].shape == Shape::Proc && self.affordable(self.funcs[i].cost))
            .collect();
        if fns.is_empty() {
            return false;
        }
        let fi = self.rng.pick(&fns);
        let Some(call) = self.call_text(fi, 2) else {
            return false;
        };
        let dsts: Vec<VarRef> = self
            .writable(Target::Int)
            .into_iter()
            .filter(|&r| matches!(self.var(r).ty, Ty::Int(_)))
            .collect();
        if dsts.is_empty() || self.rng.chance(1, 3) {
            self.line(format!("{call};"));
        } else {
            let r = self.rng.pick(&dsts);
            let name = self.var(r).name.clone();
            self.line(format!("{name} = {call};"));
        }
        true
    }

    fn declare_local(&mut self, shadow: bool) {
        let ty = self.var_ty(15);
        let outer: Vec<String> = if shadow {
            let depth = self.f.scopes.len() - 1;
            self.visible()
                .into_iter()
                .filter(|&r| !matches!(r, VarRef::Local(s, _) if s == depth))
                .map(|r| self.var(r))
                .filter(|v| !v.counter)
                .map(|v| v.name.clone())
                .collect()
        } else {
            Vec::new()
        };
        let name = if !outer.is_empty() && self.rng.chance(1, 3) {
            self.rng.pick(&outer)
        } else {
            self.fresh("l")
        };
        // In C the new name is in scope in its own initializer: keep it out.
        self.f.forbid.push(name.clone());
        let init = match &ty {
            Ty::Int(t) if self.rng.chance(1, 2) => {
                let e = self.expr(2);
                convert(e, *t).arg()
            }
            Ty::Struct(s) if self.rng.chance(1, 2) => match self.read_struct(*s) {
                Some(text) => text,
                None => self.init(&ty),
            },
            _ => self.init(&ty),
        };
        self.f.forbid.pop();
        self.line(format!("{} = {};", self.decl(&ty, &name), init));
        self.f.scopes.last_mut().unwrap().push(Var::new(name, ty));
    }

    /// A `{ ... }` body (braces emitted by the caller) with its own scope.
    fn scoped_body(&mut self, depth: u32) {
        self.f.indent += 1;
        self.f.scopes.push(Vec::new());
        let saved = self.f.decl_ok;
        self.f.decl_ok = true;
        let decls = self.rng.pick(&[0, 0, 0, 1, 1, 2]);
        for _ in 0..decls {
            self.declare_local(true);
        }
        let stmts = if depth >= 2 { 1 } else { self.rng.range(1, 3) };
        for _ in 0..stmts {
            self.stmt(depth);
        }
        self.fold_unused();
        self.f.decl_ok = saved;
        self.f.scopes.pop();
        self.f.indent -= 1;
    }

    /// Folds never-read locals of the innermost scope into an outer variable,
    /// so that they are used (and keep gcc's unused warnings quiet).
    fn fold_unused(&mut self) {
        let depth = self.f.scopes.len() - 1;
        let unused: Vec<usize> = (0..self.f.scopes[depth].len())
            .filter(|&i| !self.f.scopes[depth][i].used)
            .collect();
        for i in unused {
            let outer: Vec<VarRef> = self
                .visible()
                .into_iter()
                .filter(|&r| !matches!(r, VarRef::Local(s, _) if s == depth))
                .filter(|&r| self.var(r).mutable)
                .collect();
            self.f.scopes[depth][i].used = true;
            if outer.is_empty() {
                let name = self.f.scopes[depth][i].name.clone();
                self.line(format!("(void){name};"));
                continue;
            }
            let t = self.rng.pick(&outer);
            let (src, _) = self.walk(VarRef::Local(depth, i), Target::Int, true);
            let (dst, _) = self.walk(t, Target::Int, true);
            self.line(format!("{dst} ^= {src};"));
        }
    }

    // ----- top level --------------------------------------------------------

    fn gen_structs(&mut self) {
        for _ in 0..self.rng.range(0, 3) {
            let mut fields = vec![Ty::Int(self.int_ty())];
            for _ in 0..self.rng.range(1, 3) {
                let f = match self.rng.below(10) {
                    0..=5 => Ty::Int(self.int_ty()),
                    6 | 7 => Ty::Array(
                        Box::new(Ty::Int(self.int_ty())),
                        self.rng.range(2, 4) as u32,
                    ),
                    8 => {
                        let inner = Ty::Array(Box::new(Ty::Int(self.int_ty())), 2);
                        Ty::Array(Box::new(inner), 2)
                    }
                    _ if !self.structs.is_empty() => Ty::Struct(self.rng.index(self.structs.len())),
                    _ => Ty::Int(self.int_ty()),
                };
                fields.push(f);
            }
            self.structs.push(fields);
        }
    }

    fn gen_globals(&mut self) {
        let mut tys: Vec<Ty> = (0..self.rng.range(4, 8))
            .map(|_| Ty::Int(self.int_ty()))
            .collect();
        for _ in 0..self.rng.range(1, 3) {
            let t = self.var_ty(100);
            tys.push(t);
        }
        for s in 0..self.structs.len() {
            tys.push(Ty::Struct(s));
        }
        for ty in tys {
            let name = self.fresh("g");
            self.globals.push(Var::new(name, ty));
        }
    }

    fn gen_func(&mut self) {
        let idx = self.funcs.len();
        let name = format!("func_{}", idx + 1);
        let shape = match self.rng.below(10) {
            0..=2 => Shape::Pure,
            3 | 4 => Shape::Rec {
                binary: self.rng.chance(1, 2),
            },
            5 | 6 if !self.structs.is_empty() => Shape::StructFn,
            _ => Shape::Proc,
        };
        let mut params = Vec::new();
        let ret = match shape {
            Shape::StructFn => {
                let s = self.rng.index(self.structs.len());
                params.push(Ty::Struct(s));
                Ty::Struct(s)
            }
            _ => Ty::Int(self.int_ty()),
        };
        if let Shape::Rec { .. } = shape {
            params.push(Ty::Int(Int));
        }
        let min_ints = if shape == Shape::Proc { 0 } else { 1 };
        for _ in 0..self.rng.range(min_ints, 2) {
            params.push(Ty::Int(self.int_ty()));
        }
        let kind = if shape == Shape::Proc {
            FnKind::Proc
        } else {
            FnKind::Pure
        };
        self.f = FnState::new(kind, self.cfg.func_budget, idx);
        let mut plist = Vec::new();
        for (i, p) in params.iter().enumerate() {
            let pname = format!("p_{}", i + 1);
            plist.push(self.decl(p, &pname));
            let mut v = Var::new(pname, p.clone());
            if i == 0 && matches!(shape, Shape::Rec { .. }) {
                v.mutable = false;
            }
            self.f.scopes[0].push(v);
        }
        let plist = if plist.is_empty() {
            "void".to_string()
        } else {
            plist.join(", ")
        };
        let ret_decl = self.decl(&ret, &name);
        self.f.scopes.push(Vec::new());
        for _ in 0..self.rng.range(0, 2) {
            self.declare_local(false);
        }
        for _ in 0..self.rng.range(1, 4) {
            self.stmt(1);
        }
        let depth = self.cfg.max_expr_depth;
        let ret_line = match (&ret, shape) {
            (Ty::Int(t), Shape::Rec { binary }) => {
                let t = *t;
                let base = self.expr(2);
                let base = convert(base, t);
                self.line("if (p_1 <= 0) {");
                self.f.indent += 1;
                self.line(format!("return {};", base.arg()));
                self.f.indent -= 1;
                self.line("}");
                let rec = |g: &mut Self| {
                    let args = g.args(&params[1..], 1).expect("int params");
                    Expr::atom(format!("{name}(p_1 - 1, {})", args.join(", ")), t)
                };
                let mut e = rec(self);
                if binary {
                    let other = rec(self);
                    let op = self.rng.pick(&ALL_OPS);
                    e = self.binary(op, e, other);
                }
                let extra = self.expr(1);
                let op = self.rng.pick(&ALL_OPS);
                let e = self.binary(op, e, extra);
                let e = self.fold_into(e);
                format!("return {};", convert(e, t).arg())
            }
            (Ty::Int(t), _) => {
                let t = *t;
                // The side effect must not hit a variable folded in below.
                let last = self.f.scopes.len() - 1;
                let unused: Vec<String> = self.f.scopes[last]
                    .iter()
                    .filter(|v| !v.used)
                    .map(|v| v.name.clone())
                    .collect();
                let n = unused.len();
                self.f.forbid.extend(unused);
                let e = self.full_expr(depth);
                self.f.forbid.truncate(self.f.forbid.len() - n);
                let e = self.fold_into(e);
                format!("return {};", convert(e, t).arg())
            }
            (Ty::Struct(_), _) => {
                let last = self.f.scopes.len() - 1;
                let unused: Vec<usize> = (0..self.f.scopes[last].len())
                    .filter(|&i| !self.f.scopes[last][i].used)
                    .collect();
                for i in unused {
                    let (src, _) = self.walk(VarRef::Local(last, i), Target::Int, true);
                    let (dst, _) = self.walk(VarRef::Local(0, 0), Target::Int, true);
                    self.line(format!("{dst} ^= {src};"));
                }
                "return p_1;".to_string()
            }
            (Ty::Array(..), _) => unreachable!(),
        };
        self.line(ret_line);
        let mut lines = vec![format!("static {ret_decl}({plist})"), "{".to_string()];
        lines.append(&mut self.f.lines);
        lines.push("}".to_string());
        let cost = self.f.work + 1;
        self.funcs.push(Func {
            name,
            shape,
            params,
            ret,
            cost,
            called: false,
        });
        self.func_text.push(lines.join("\n"));
    }

    /// `e ^ x ^ ...` for every never-read local of the innermost scope.
    fn fold_into(&mut self, mut e: Expr) -> Expr {
        let last = self.f.scopes.len() - 1;
        let unused: Vec<usize> = (0..self.f.scopes[last].len())
            .filter(|&i| !self.f.scopes[last][i].used)
            .collect();
        for i in unused {
            let (src, ty) = self.walk(VarRef::Local(last, i), Target::Int, true);
            let Ty::Int(t) = ty else { unreachable!() };
            e = self.binary(Op::Xor, e, Expr::atom(src, t));
        }
        e
    }

    fn print_line(&mut self, label: &str, items: &[(String, IntTy)]) {
        for chunk in items.chunks(4) {
            let fmt: Vec<String> = chunk
                .iter()
                .map(|(t, ty)| format!("{t} = {}", ty.printf()))
                .collect();
            let args: Vec<&str> = chunk.iter().map(|(t, _)| t.as_str()).collect();
            self.line(format!(
                "printf(\"{label}: {}\\n\", {});",
                fmt.join(", "),
                args.join(", ")
            ));
        }
    }

    fn gen_main(&mut self) {
        self.f = FnState::new(FnKind::Main, self.cfg.work_budget, self.funcs.len());
        for _ in 0..self.rng.range(2, 4) {
            self.declare_local(false);
        }
        for phase in 1..=self.cfg.phases {
            for _ in 0..self.rng.range(2, 3) {
                self.stmt(0);
            }
            let mut items = Vec::new();
            for _ in 0..self.rng.range(2, 4) {
                let e = self.read_int(true).expect("globals exist");
                if !items.iter().any(|(t, _): &(String, IntTy)| *t == e.text) {
                    items.push((e.text, e.ty));
                }
            }
            self.print_line(&format!("phase {phase}"), &items);
        }
        // Make sure every function is called.
        for fi in 0..self.funcs.len() {
            if self.funcs[fi].called {
                continue;
            }
            match self.funcs[fi].ret.clone() {
                Ty::Struct(s) => {
                    let cands = self.writable(Target::Struct(s));
                    let r = self.rng.pick(&cands);
                    let (dst, _) = self.walk(r, Target::Struct(s), true);
                    if let Some(call) = self.call_text(fi, 1) {
                        self.line(format!("{dst} = {call};"));
                    }
                }
                _ if self.funcs[fi].shape == Shape::Proc => {
                    if let Some(call) = self.call_text(fi, 1) {
                        self.line(format!("{call};"));
                    }
                }
                _ => {
                    let cands = self.writable(Target::Int);
                    let r = self.rng.pick(&cands);
                    let (dst, _) = self.walk(r, Target::Int, true);
                    if let Some(call) = self.call_text(fi, 1) {
                        self.line(format!("{dst} ^= {call};"));
                    }
                }
            }
        }
        // Final values of main's locals, then the checksum of all globals.
        let locals = self.f.scopes[0].clone();
        let mut items = Vec::new();
        for (i, _) in locals.iter().enumerate() {
            let (text, ty) = self.walk(VarRef::Local(0, i), Target::Int, true);
            let Ty::Int(t) = ty else { unreachable!() };
            items.push((text, t));
        }
        self.print_line("locals", &items);
        self.line("unsigned long long crc = 0xCBF29CE484222325ULL;");
        let globals = self.globals.clone();
        for g in &globals {
            self.checksum(g.name.clone(), &g.ty);
        }
        self.line("printf(\"checksum = %llu\\n\", crc);");
        self.line("return (int)(crc & 0x7Fu);");
        let mut lines = vec!["int main(void)".to_string(), "{".to_string()];
        lines.append(&mut self.f.lines);
        lines.push("}".to_string());
        self.func_text.push(lines.join("\n"));
    }

    fn checksum(&mut self, text: String, ty: &Ty) {
        match ty {
            Ty::Int(_) => self.line(format!("crc = mix(crc, {text});")),
            Ty::Array(e, n) => {
                let c = self.fresh("c");
                self.line(format!("for (int {c} = 0; {c} < {n}; {c}++) {{"));
                self.f.indent += 1;
                self.checksum(format!("{text}[{c}]"), e);
                self.f.indent -= 1;
                self.line("}");
            }
            Ty::Struct(s) => {
                let fields = self.structs[*s].clone();
                for (i, f) in fields.iter().enumerate() {
                    self.checksum(format!("{text}.f{i}"), f);
                }
            }
        }
    }

    fn program(mut self, seed: u64) -> String {
        self.gen_structs();
        self.gen_globals();
        for _ in 0..self.rng.range(2, self.cfg.max_funcs as u64) {
            self.gen_func();
        }
        self.gen_main();

        let mut out = String::new();
        let _ = writeln!(out, "/* Generated by randprog, seed {seed}. */");
        out.push_str("#include <stdio.h>\n\n");
        for (i, fields) in self.structs.iter().enumerate() {
            let _ = writeln!(out, "struct S{i} {{");
            for (j, f) in fields.iter().enumerate() {
                let _ = writeln!(out, "    {};", self.decl(f, &format!("f{j}")));
            }
            out.push_str("};\n\n");
        }
        out.push_str("/* Operations that would be undefined return their left operand. */\n");
        // Only helpers that survived into the program text (gcc warns about
        // unused static functions).
        for h in &self.helpers {
            let call = format!("{}(", h.name());
            if self.func_text.iter().any(|t| t.contains(&call)) {
                out.push_str(&h.definition());
            }
        }
        out.push('\n');
        out.push_str(
            "static unsigned long long mix(unsigned long long h, unsigned long long v)\n{\n    h = (h ^ v) * 1099511628211ULL;\n    return h ^ (h >> 29);\n}\n\n",
        );
        let globals = std::mem::take(&mut self.globals);
        for g in &globals {
            let init = self.init(&g.ty);
            let _ = writeln!(out, "static {} = {};", self.decl(&g.ty, &g.name), init);
        }
        out.push('\n');
        for text in &self.func_text {
            out.push_str(text);
            out.push_str("\n\n");
        }
        out.pop();
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_seed_same_program() {
        assert_eq!(generate(42), generate(42));
        assert_eq!(generate(0), generate(0));
    }

    #[test]
    fn different_seeds_different_programs() {
        assert_ne!(generate(1), generate(2));
        let distinct: BTreeSet<String> = (0..20).map(generate).collect();
        assert_eq!(distinct.len(), 20);
    }

    #[test]
    fn every_program_has_main() {
        for seed in 0..50 {
            let p = generate(seed);
            assert!(p.contains("int main(void)"), "seed {seed}");
            assert!(p.starts_with("/* Generated by randprog"), "seed {seed}");
        }
    }

    #[test]
    fn usual_arithmetic_conversions() {
        assert_eq!(uac(UChar, UShort), Int);
        assert_eq!(uac(Int, UInt), UInt);
        assert_eq!(uac(Long, UInt), Long);
        assert_eq!(uac(LLong, ULong), ULLong);
        assert_eq!(uac(Char, ULLong), ULLong);
    }

    #[test]
    fn literals_have_their_type() {
        assert_eq!(
            literal_text(Int, i128::from(i32::MIN), false),
            "(-2147483647 - 1)"
        );
        assert_eq!(literal_text(Long, -5, false), "-5L");
        assert_eq!(literal_text(ULLong, 255, true), "0xFFULL");
        assert_eq!(literal_text(Char, -128, false), "-128");
    }
}
