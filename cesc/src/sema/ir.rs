//! The checked program: names resolved, every expression typed, every conversion explicit. Codegen
//! reads only this.

use super::types::{IntTy, StructDef, Type};
use crate::source::Span;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct LocalId(pub u32);
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct GlobalId(pub u32);
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct FunctionId(pub u32);

#[derive(Debug)]
pub struct Program {
    pub structs: Vec<StructDef>,
    pub globals: Vec<Global>,
    pub functions: Vec<Function>,
    pub main: Option<FunctionId>,
    /// Declares an approximator: masses and some floats carry gradients (see `sema::grad`).
    pub learning: bool,
}

/// A variable of static storage duration: a global or a `static` local.
#[derive(Debug)]
pub struct Global {
    pub name: String,
    pub ty: Type,
    pub init: Init,
    /// Its address is taken, so it must live where a raw pointer may alias it.
    pub exposed: bool,
    pub span: Span,
}

#[derive(Clone, Debug)]
pub enum Init {
    /// All-zero, as C initialises statics (and as cesc initialises locals, see docs/memory-model.md).
    Zero,
    Expr(Expr),
    /// One entry per element or field, zero-filled to the full length.
    List(Vec<Init>),
    /// A char array initialised from a string literal, NUL-padded to the array's length.
    Str(Vec<u8>),
}

#[derive(Debug)]
pub struct Function {
    pub name: String,
    pub ret: Type,
    pub params: Vec<LocalId>,
    pub locals: Vec<Local>,
    /// `None` for functions only declared: those from system headers, provided by the runtime.
    pub body: Option<Block>,
    /// Declared in a system header: provided by `ces_runtime::libc`.
    pub is_system: bool,
    pub variadic: bool,
    /// Reads or writes globals, directly or through its callees: takes the program state.
    pub uses_state: bool,
    /// Calls the robot interface: the program runs under a robot backend.
    pub uses_robot: bool,
    pub span: Span,
}

#[derive(Debug)]
pub struct Local {
    pub name: String,
    pub ty: Type,
    /// Assigned after its initialisation or borrowed mutably: needs `let mut`.
    pub mutable: bool,
}

#[derive(Clone, Debug, Default)]
pub struct Block {
    pub stmts: Vec<Stmt>,
}

#[derive(Clone, Debug)]
pub struct Stmt {
    pub kind: StmtKind,
    /// The CES source line, for comments in the generated code and runtime errors.
    pub line: u32,
}

#[derive(Clone, Debug)]
pub enum StmtKind {
    Let(LocalId, Init),
    Expr(Expr),
    Block(Block),
    If(Expr, Block, Option<Block>),
    /// `while`, `do`, `for`: `cond` is checked before the body unless `test_after`.
    Loop(Loop),
    Switch(Switch),
    Break,
    Continue,
    Return(Option<Expr>),
    /// An explicit `probloop`, or a statement lifted into one (see docs/language.md).
    ProbLoop(ProbLoop),
    /// `place <- target;`: a gradient step for every approximator that `place` depends on.
    Train(Expr, Expr),
}

/// Runs `body` once per combination of the values of `ins`, weighted by its probability, and
/// collects what `outs` hold into new distributions.
#[derive(Clone, Debug)]
pub struct ProbLoop {
    pub ins: Vec<Binding>,
    pub outs: Vec<Binding>,
    /// Conventional locals of the enclosing function that the body writes: each iteration works
    /// on its own copy, so no iteration sees another's writes.
    pub private: Vec<LocalId>,
    pub body: Block,
    /// A lifted statement: every iteration contributes every out-variable, assigned or not.
    pub implicit: bool,
    /// Its weights carry gradients: a result may reach a `<-` (see `sema::trained`). Always
    /// set by the checker; cleared afterwards where no result can.
    pub gradients: bool,
    /// The statements at the start of `body` that run once per combination of the first
    /// inputs only (see `sema::hoist`). Nothing until that pass has run.
    pub invariant: Invariant,
}

/// The first `stmts` statements of a probloop's body read no input after the first `level`
/// of its `ins`, and they alone write `private` (locals the loop works on a copy of).
#[derive(Clone, Debug, Default)]
pub struct Invariant {
    pub stmts: usize,
    pub level: usize,
    pub private: Vec<LocalId>,
}

/// A probabilistic place and the conventional local that stands for it inside a probloop body.
#[derive(Clone, Debug)]
pub struct Binding {
    pub place: Expr,
    pub dual: LocalId,
    /// For an out-variable of an explicit probloop: set when an iteration assigns it.
    pub assigned: Option<LocalId>,
    /// For an out-variable every write of which assigns a constant (a controller's commands):
    /// those constants as its accumulator records them (integers exactly), and the flag above
    /// holds the 1-based position of the one an iteration assigned last, so the accumulator
    /// adds the weight to that slot without looking the value up.
    pub constants: Option<Vec<f64>>,
}

#[derive(Clone, Debug)]
pub struct Loop {
    pub cond: Option<Expr>,
    pub body: Block,
    pub step: Option<Expr>,
    pub test_after: bool,
}

#[derive(Clone, Debug)]
pub struct Switch {
    pub scrutinee: Expr,
    /// Declarations at the top of the switch body, visible to every case.
    pub decls: Vec<Stmt>,
    pub arms: Vec<SwitchArm>,
}

/// The statements after one group of case labels, up to the next group. Control falls through to
/// the next arm unless it breaks.
#[derive(Clone, Debug)]
pub struct SwitchArm {
    pub values: Vec<i128>,
    pub is_default: bool,
    pub body: Vec<Stmt>,
}

#[derive(Clone, Debug)]
pub struct Expr {
    pub kind: ExprKind,
    pub ty: Type,
    pub span: Span,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UnOp {
    Neg,
    BitNot,
    /// `!`: its operand is a scalar compared with zero.
    Not,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BinOp {
    Add,
    Sub,
    Mul,
    Div,
    Rem,
    Shl,
    Shr,
    BitAnd,
    BitOr,
    BitXor,
    Lt,
    Gt,
    Le,
    Ge,
    Eq,
    Ne,
}

impl BinOp {
    pub fn is_comparison(self) -> bool {
        use BinOp::*;
        matches!(self, Lt | Gt | Le | Ge | Eq | Ne)
    }
}

#[derive(Clone, Debug)]
pub enum ExprKind {
    Int(i128),
    Float(f64),
    /// A string literal's bytes (without the NUL); its type is `char *`.
    Str(Vec<u8>),
    Local(LocalId),
    Global(GlobalId),
    Unary(UnOp, Box<Expr>),
    /// Operands already converted to one type (for comparisons, to the operand type; the result is int).
    Binary(BinOp, Box<Expr>, Box<Expr>),
    /// `&&` / `||`: operands are scalars tested against zero; the result is int 0 or 1.
    Logical(bool, Box<Expr>, Box<Expr>),
    /// Pointer plus integer (`pointer + n`, `pointer - n` with `n` negated already).
    PtrOffset(Box<Expr>, Box<Expr>),
    /// Pointer minus pointer, in elements, as `long`.
    PtrDiff(Box<Expr>, Box<Expr>),
    Cast(Box<Expr>),
    /// Place, value converted to the place's type.
    Assign(Box<Expr>, Box<Expr>),
    /// `place op= value`: computed in `op_ty`, converted back to the place's type.
    CompoundAssign(BinOp, Box<Expr>, Box<Expr>, Type),
    /// `++`/`--`: prefix yields the new value, postfix the old.
    IncDec {
        place: Box<Expr>,
        increment: bool,
        prefix: bool,
    },
    Conditional(Box<Expr>, Box<Expr>, Box<Expr>),
    Comma(Box<Expr>, Box<Expr>),
    /// Arguments converted to the parameter types; variadic extras promoted.
    Call(FunctionId, Vec<Expr>),
    /// Array place indexed by an integer.
    Index(Box<Expr>, Box<Expr>),
    /// Struct place, field index.
    Member(Box<Expr>, usize),
    Deref(Box<Expr>),
    AddrOf(Box<Expr>),
    /// An array place used as a value: a pointer to its first element.
    Decay(Box<Expr>),
    /// A null pointer constant converted to a pointer type.
    Null,
    /// A distribution made from conventional values; its type is the expression's.
    ProbConst(ProbConst),
    /// Element-wise operations on independent distributions (operands already of `ty`'s kind,
    /// except that comparisons and `!` yield a probbool from operands of one common kind).
    ProbUnary(UnOp, Box<Expr>),
    ProbBinary(BinOp, Box<Expr>, Box<Expr>),
    ProbLogical(bool, Box<Expr>, Box<Expr>),
    /// A math function of the C library applied value by value to probfloat arguments.
    ProbMath(FunctionId, Vec<Expr>),
    /// A distribution converted to another probabilistic type (e.g. probint to probfloat).
    ProbConvert(Box<Expr>),
    /// A statistic of a distribution, as `double`.
    ProbStat(Stat, Box<Expr>),
    /// `a # b`, the Bayes operator.
    Bayes(Box<Expr>, Box<Expr>),
    Inverse(Box<Expr>),
    /// `probtrunc(x, bound)`.
    Trunc(Box<Expr>, Box<Expr>),
    /// An array of distributions indexed by a probint: their mixture.
    Mixture(Box<Expr>, Box<Expr>),
    /// A compound's marginal distribution over one field.
    Marginal(Box<Expr>, usize),
    /// `c.f = value` outside a probloop: the field's marginal replaced, independent of the rest.
    SetMarginal(Box<Expr>, usize, Box<Expr>),
    /// The system variable `prob_dist_resolution`, read and written.
    Resolution,
    SetResolution(Box<Expr>),
    /// `probprint(x)`: prints a distribution in CES's list syntax.
    ProbPrint(Box<Expr>),
    /// The initializer of `fa name;`: registers the approximator under its name.
    FaDeclare(String),
    /// `faconfigure(&f, KIND, in_dim, IN, out_dim, OUT, extra…)`, extras as double.
    FaConfigure(Box<Expr>, FaConfig, Vec<Expr>),
    /// `faset(&f, param, value)`, the value as double.
    FaSet(Box<Expr>, FaParam, Box<Expr>),
    /// `f(x)`: the approximator `f` applied to a float array, a distribution or a compound;
    /// the expression's type is the configured output's.
    FaCall(Box<Expr>, Box<Expr>),
    /// A call of the robot interface; its arguments are the places it fills in (or, for
    /// `SET_VEL`, the two velocities as double).
    Hal(HalCall, Vec<Expr>),
}

/// The robot application interface (paper Sections 4 and 5, docs/simulator.md).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum HalCall {
    Sonar,
    Odometry,
    Image,
    /// `GET_TARGET(&v)`: the label is chosen by the variable's name.
    Target(String),
    SetVel,
    Horn,
    Button,
    LoadData,
}

/// What `faconfigure` fixes about an approximator; the checker knows it at every call.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FaConfig {
    pub kind: FaKind,
    pub in_dim: u64,
    pub in_elem: FaElem,
    pub out_dim: u64,
    pub out_elem: FaElem,
}

/// The approximator families of Section 3.1; the values are the constants of `ces.h`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FaKind {
    NeuroNet,
    RadialBasis,
    Polynomial,
    Linear,
}

/// Element types of an approximator's input and output.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FaElem {
    Float,
    ProbFloat,
    ProbInt,
    ProbChar,
    ProbBool,
}

/// The control parameters of Table 1.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FaParam {
    StepSize,
    Momentum,
    ParamsInitRange,
    MinGradient,
    MaxGradient,
    LearningFlag,
}

#[derive(Clone, Debug)]
pub enum ProbConst {
    /// A single value with probability 1.
    Dirac(Box<Expr>),
    /// `{{value, prob}, ...}`: values of the dual type, probabilities as double.
    List(Vec<(Expr, Expr)>),
    /// `UNIFORM1D(lo, hi)`
    Uniform(Box<Expr>, Box<Expr>),
    /// `NORMAL1D(mean, variance)`
    Normal(Box<Expr>, Box<Expr>),
    /// `UNIFORM3D(lo, hi, ...)` for a compound: one interval per field.
    UniformJoint(Vec<(Expr, Expr)>),
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stat {
    Mean,
    MaxLikelihood,
    Median,
    Variance,
    /// `prob(e)`: the probability that `e` is non-zero.
    Prob,
}

impl Expr {
    pub fn int(value: i128, ty: IntTy, span: Span) -> Expr {
        Expr {
            kind: ExprKind::Int(value),
            ty: Type::Int(ty),
            span,
        }
    }

    /// The operands, in evaluation order.
    pub fn children(&self) -> Vec<&Expr> {
        use ExprKind::*;
        match &self.kind {
            Int(_) | Float(_) | Str(_) | Local(_) | Global(_) | Null | Resolution
            | FaDeclare(_) => vec![],
            FaConfigure(fa, _, extras) => std::iter::once(&**fa).chain(extras).collect(),
            FaSet(a, _, b) | FaCall(a, b) => vec![a, b],
            Unary(_, e)
            | Cast(e)
            | Member(e, _)
            | Deref(e)
            | AddrOf(e)
            | Decay(e)
            | ProbUnary(_, e)
            | ProbConvert(e)
            | ProbStat(_, e)
            | Inverse(e)
            | Marginal(e, _)
            | SetResolution(e)
            | ProbPrint(e) => vec![e],
            Binary(_, a, b)
            | Logical(_, a, b)
            | PtrOffset(a, b)
            | PtrDiff(a, b)
            | Comma(a, b)
            | Index(a, b)
            | Assign(a, b)
            | CompoundAssign(_, a, b, _)
            | ProbBinary(_, a, b)
            | ProbLogical(_, a, b)
            | Bayes(a, b)
            | Trunc(a, b)
            | Mixture(a, b)
            | SetMarginal(a, _, b) => vec![a, b],
            IncDec { place, .. } => vec![place],
            Conditional(c, a, b) => vec![c, a, b],
            Call(_, args) | ProbMath(_, args) | Hal(_, args) => args.iter().collect(),
            ProbConst(c) => match c {
                self::ProbConst::Dirac(e) => vec![e],
                self::ProbConst::Uniform(a, b) | self::ProbConst::Normal(a, b) => vec![a, b],
                self::ProbConst::List(pairs) | self::ProbConst::UniformJoint(pairs) => {
                    pairs.iter().flat_map(|(a, b)| [a, b]).collect()
                }
            },
        }
    }

    /// [`Self::children`], for passes that rewrite them.
    pub fn children_mut(&mut self) -> Vec<&mut Expr> {
        use ExprKind::*;
        match &mut self.kind {
            Int(_) | Float(_) | Str(_) | Local(_) | Global(_) | Null | Resolution
            | FaDeclare(_) => vec![],
            FaConfigure(fa, _, extras) => std::iter::once(&mut **fa).chain(extras).collect(),
            FaSet(a, _, b) | FaCall(a, b) => vec![a, b],
            Unary(_, e)
            | Cast(e)
            | Member(e, _)
            | Deref(e)
            | AddrOf(e)
            | Decay(e)
            | ProbUnary(_, e)
            | ProbConvert(e)
            | ProbStat(_, e)
            | Inverse(e)
            | Marginal(e, _)
            | SetResolution(e)
            | ProbPrint(e) => vec![e],
            Binary(_, a, b)
            | Logical(_, a, b)
            | PtrOffset(a, b)
            | PtrDiff(a, b)
            | Comma(a, b)
            | Index(a, b)
            | Assign(a, b)
            | CompoundAssign(_, a, b, _)
            | ProbBinary(_, a, b)
            | ProbLogical(_, a, b)
            | Bayes(a, b)
            | Trunc(a, b)
            | Mixture(a, b)
            | SetMarginal(a, _, b) => vec![a, b],
            IncDec { place, .. } => vec![place],
            Conditional(c, a, b) => vec![c, a, b],
            Call(_, args) | ProbMath(_, args) | Hal(_, args) => args.iter_mut().collect(),
            ProbConst(c) => match c {
                self::ProbConst::Dirac(e) => vec![e],
                self::ProbConst::Uniform(a, b) | self::ProbConst::Normal(a, b) => vec![a, b],
                self::ProbConst::List(pairs) | self::ProbConst::UniformJoint(pairs) => {
                    pairs.iter_mut().flat_map(|(a, b)| [a, b]).collect()
                }
            },
        }
    }

    /// Evaluating it may change something or call something: it must be evaluated exactly once.
    pub fn has_side_effects(&self) -> bool {
        use ExprKind::*;
        let effect = matches!(
            self.kind,
            Assign(..)
                | CompoundAssign(..)
                | IncDec { .. }
                | Call(..)
                | SetMarginal(..)
                | SetResolution(_)
                | ProbPrint(_)
                | FaDeclare(_)
                | FaConfigure(..)
                | FaSet(..)
                | FaCall(..)
                | Hal(..)
        );
        effect || self.children().into_iter().any(Expr::has_side_effects)
    }
}

pub fn walk_block(block: &Block, f: &mut impl FnMut(&Expr)) {
    walk_stmts(&block.stmts, f)
}

/// Every expression in `stmts`, nested statements included.
pub fn walk_stmts(stmts: &[Stmt], f: &mut impl FnMut(&Expr)) {
    visit_stmts(stmts, f, &mut |_| {});
}

/// `e` and every expression inside it, each before those inside it.
pub fn walk_expr(e: &Expr, f: &mut impl FnMut(&Expr)) {
    f(e);
    for c in e.children() {
        walk_expr(c, f);
    }
}

/// Every probloop in `stmts`, nested ones included, outermost first.
pub fn walk_probloops(stmts: &[Stmt], f: &mut impl FnMut(&ProbLoop)) {
    walk_statements(stmts, &mut |s| {
        if let StmtKind::ProbLoop(l) = &s.kind {
            f(l)
        }
    });
}

/// Every probloop in `stmts`, nested ones included, outermost first, to be changed.
pub fn walk_probloops_mut(stmts: &mut [Stmt], f: &mut impl FnMut(&mut ProbLoop)) {
    for s in stmts {
        match &mut s.kind {
            StmtKind::Block(b) => walk_probloops_mut(&mut b.stmts, f),
            StmtKind::If(_, then, otherwise) => {
                walk_probloops_mut(&mut then.stmts, f);
                if let Some(b) = otherwise {
                    walk_probloops_mut(&mut b.stmts, f);
                }
            }
            StmtKind::Loop(l) => walk_probloops_mut(&mut l.body.stmts, f),
            StmtKind::Switch(sw) => {
                walk_probloops_mut(&mut sw.decls, f);
                for arm in &mut sw.arms {
                    walk_probloops_mut(&mut arm.body, f);
                }
            }
            StmtKind::ProbLoop(l) => {
                f(l);
                walk_probloops_mut(&mut l.body.stmts, f);
            }
            _ => {}
        }
    }
}

/// Every statement in `stmts`, nested ones included, each before those inside it.
pub fn walk_statements(stmts: &[Stmt], f: &mut impl FnMut(&Stmt)) {
    visit_stmts(stmts, &mut |_| {}, f);
}

fn visit_stmts(stmts: &[Stmt], on_expr: &mut impl FnMut(&Expr), on_stmt: &mut impl FnMut(&Stmt)) {
    for s in stmts {
        on_stmt(s);
        match &s.kind {
            StmtKind::Let(_, init) => walk_init(init, on_expr),
            StmtKind::Expr(e) => on_expr(e),
            StmtKind::Block(b) => visit_stmts(&b.stmts, on_expr, on_stmt),
            StmtKind::If(c, then, otherwise) => {
                on_expr(c);
                visit_stmts(&then.stmts, on_expr, on_stmt);
                if let Some(b) = otherwise {
                    visit_stmts(&b.stmts, on_expr, on_stmt);
                }
            }
            StmtKind::Loop(l) => {
                if let Some(c) = &l.cond {
                    on_expr(c);
                }
                visit_stmts(&l.body.stmts, on_expr, on_stmt);
                if let Some(step) = &l.step {
                    on_expr(step);
                }
            }
            StmtKind::Switch(sw) => {
                on_expr(&sw.scrutinee);
                visit_stmts(&sw.decls, on_expr, on_stmt);
                for arm in &sw.arms {
                    visit_stmts(&arm.body, on_expr, on_stmt);
                }
            }
            StmtKind::Return(Some(e)) => on_expr(e),
            StmtKind::Train(place, target) => {
                on_expr(place);
                on_expr(target);
            }
            StmtKind::Break | StmtKind::Continue | StmtKind::Return(None) => {}
            StmtKind::ProbLoop(l) => {
                for b in l.ins.iter().chain(&l.outs) {
                    on_expr(&b.place);
                }
                visit_stmts(&l.body.stmts, on_expr, on_stmt);
            }
        }
    }
}

pub fn walk_init(init: &Init, f: &mut impl FnMut(&Expr)) {
    match init {
        Init::Expr(e) => f(e),
        Init::List(items) => items.iter().for_each(|i| walk_init(i, f)),
        Init::Zero | Init::Str(_) => {}
    }
}
