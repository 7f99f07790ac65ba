//! The C preprocessor: includes, macros and conditional compilation, on tokens.
//!
//! Expansion follows the classic hide-set algorithm: every token remembers which macros produced it,
//! so a macro never expands inside its own expansion, while rescanning still finds macros that the
//! expansion forms together with the tokens after it.

use super::lexer::lex;
use super::token::{Dialect, Token, TokenKind};
use crate::diagnostic::Diagnostic;
use crate::source::{FileId, SourceMap, Span};
use std::collections::{HashMap, HashSet, VecDeque};
use std::path::{Path, PathBuf};
use std::rc::Rc;

/// Headers the runtime provides, built into the compiler so that `cesc` works from any directory.
const SYSTEM_HEADERS: &[(&str, &str)] = &[
    ("stdio.h", include_str!("../../include/stdio.h")),
    ("stdlib.h", include_str!("../../include/stdlib.h")),
    ("math.h", include_str!("../../include/math.h")),
    ("string.h", include_str!("../../include/string.h")),
    ("ctype.h", include_str!("../../include/ctype.h")),
    ("stddef.h", include_str!("../../include/stddef.h")),
    ("limits.h", include_str!("../../include/limits.h")),
    ("ces.h", include_str!("../../include/ces.h")),
];

/// Deeper than any sane program nests its headers; stops a header that includes itself.
const MAX_INCLUDE_DEPTH: usize = 64;

#[derive(Clone, Debug, Default)]
pub struct PreprocessOptions {
    pub include_dirs: Vec<PathBuf>,
    /// `NAME` or `NAME=VALUE`, as `-D` gives them.
    pub defines: Vec<String>,
}

#[derive(Clone, Debug)]
struct Macro {
    params: Option<Vec<Rc<str>>>,
    body: Vec<Token>,
}

type HideSet = Rc<Vec<Rc<str>>>;

#[derive(Clone, Debug)]
struct PpToken {
    token: Token,
    hide: HideSet,
}

#[derive(Debug)]
struct Conditional {
    /// The enclosing region is being compiled.
    parent_active: bool,
    /// This branch is being compiled.
    active: bool,
    /// Some branch of this `#if` chain was taken already.
    taken: bool,
    seen_else: bool,
    span: Span,
}

/// Runs the preprocessor over `entry` and everything it includes.
pub fn preprocess(
    sources: &mut SourceMap,
    entry: FileId,
    dialect: Dialect,
    options: &PreprocessOptions,
) -> (Vec<Token>, Vec<Diagnostic>) {
    let mut pp = Preprocessor {
        sources,
        dialect,
        options,
        macros: HashMap::new(),
        output: Vec::new(),
        diagnostics: Vec::new(),
        once: HashSet::new(),
        depth: 0,
    };
    pp.predefine();
    if dialect == Dialect::Ces {
        let (name, text) = SYSTEM_HEADERS
            .iter()
            .find(|(n, _)| *n == "ces.h")
            .expect("built in");
        let prelude = pp
            .sources
            .add(format!("<{name}>"), None, text.to_string(), true);
        pp.run_file(prelude);
    }
    pp.run_file(entry);
    (pp.output, pp.diagnostics)
}

struct Preprocessor<'a> {
    sources: &'a mut SourceMap,
    dialect: Dialect,
    options: &'a PreprocessOptions,
    macros: HashMap<Rc<str>, Macro>,
    output: Vec<Token>,
    diagnostics: Vec<Diagnostic>,
    once: HashSet<String>,
    depth: usize,
}

impl Preprocessor<'_> {
    fn predefine(&mut self) {
        let mut defines = vec!["__STDC__=1".to_string(), "__cesc__=1".to_string()];
        if self.dialect == Dialect::Ces {
            defines.push("__CES__=1".to_string());
        }
        defines.extend(self.options.defines.iter().cloned());
        for define in defines {
            let (name, value) = define.split_once('=').unwrap_or((&define, "1"));
            let text = format!("{name} {value}");
            let id = self
                .sources
                .add("<command line>".into(), None, text.clone(), true);
            let (tokens, errors) = lex(id, &text, self.dialect);
            self.diagnostics.extend(errors);
            if let Some((name, body)) = tokens.split_first() {
                self.macros.insert(
                    name.text.clone(),
                    Macro {
                        params: None,
                        body: body.to_vec(),
                    },
                );
            }
        }
    }

    fn run_file(&mut self, file: FileId) {
        let text = self.sources.file(file).text.clone();
        let (tokens, errors) = lex(file, &text, self.dialect);
        self.diagnostics.extend(errors);
        let lines = split_lines(tokens);
        let mut conditionals: Vec<Conditional> = Vec::new();
        let mut pending: Vec<Token> = Vec::new();
        for line in lines {
            let active = conditionals.last().is_none_or(|c| c.active);
            if line[0].kind != TokenKind::Hash {
                if active {
                    pending.extend(line);
                }
                continue;
            }
            // A directive ends the run of text lines before it: expand that run first, so that a
            // `#define` affects only what follows it.
            self.flush(&mut pending);
            self.directive(&line, &mut conditionals, active);
        }
        self.flush(&mut pending);
        for open in conditionals {
            self.diagnostics.push(Diagnostic::error(
                "E0010",
                "unterminated conditional directive",
                open.span,
                "this `#if` has no matching `#endif`",
            ));
        }
    }

    fn flush(&mut self, pending: &mut Vec<Token>) {
        if pending.is_empty() {
            return;
        }
        let input = std::mem::take(pending).into_iter().map(plain).collect();
        let expanded = self.expand(input);
        self.output.extend(expanded);
    }

    fn directive(&mut self, line: &[Token], conditionals: &mut Vec<Conditional>, active: bool) {
        let Some(name) = line.get(1) else { return };
        let args = &line[2..];
        let span = line[0].span.to(name.span);
        match &*name.text {
            "if" | "ifdef" | "ifndef" => {
                let taken = active && self.condition(&name.text, args, span);
                conditionals.push(Conditional {
                    parent_active: active,
                    active: taken,
                    taken,
                    seen_else: false,
                    span,
                });
            }
            "elif" | "else" => {
                let Some(top) = conditionals.last_mut() else {
                    return self.error(
                        "E0011",
                        format!("`#{}` without `#if`", name.text),
                        span,
                        "no `#if` is open here",
                    );
                };
                if top.seen_else {
                    let d = Diagnostic::error(
                        "E0011",
                        format!("`#{}` after `#else`", name.text),
                        span,
                        "misplaced",
                    )
                    .with_secondary(top.span, "in the conditional that starts here");
                    self.diagnostics.push(d);
                    return;
                }
                let can_take = top.parent_active && !top.taken;
                let take = if name.text.as_ref() == "else" {
                    top.seen_else = true;
                    can_take
                } else {
                    // Only evaluated when it can matter, as in C.
                    can_take && self.condition("if", args, span)
                };
                let top = conditionals.last_mut().expect("checked above");
                top.active = take;
                top.taken |= take;
            }
            "endif" => {
                if conditionals.pop().is_none() {
                    self.error(
                        "E0011",
                        "`#endif` without `#if`",
                        span,
                        "no `#if` is open here",
                    );
                }
            }
            _ if !active => {}
            "define" => self.define(args, span),
            "undef" => {
                if let Some(name) = args.first() {
                    self.macros.remove(&name.text);
                }
            }
            "include" => self.include(line, args, span),
            "error" => {
                let message = args.iter().map(|t| &*t.text).collect::<Vec<_>>().join(" ");
                self.error(
                    "E0013",
                    format!("#error {message}"),
                    span,
                    "reached this `#error`",
                );
            }
            "pragma" => {
                if args.first().is_some_and(|t| &*t.text == "once") {
                    self.once.insert(self.sources.file(span.file).name.clone());
                }
            }
            "warning" => {}
            other => {
                let other = other.to_string();
                self.error(
                    "E0014",
                    format!("`#{other}` is not supported"),
                    span,
                    "unknown or unsupported directive",
                );
            }
        }
    }

    fn define(&mut self, args: &[Token], span: Span) {
        let Some(name) = args.first().filter(|t| t.kind.is_word()) else {
            return self.error(
                "E0015",
                "macro name missing",
                span,
                "`#define` needs a name",
            );
        };
        let mut rest = &args[1..];
        let params = if rest
            .first()
            .is_some_and(|t| t.kind == TokenKind::LParen && !t.space_before)
        {
            let Some(close) = rest.iter().position(|t| t.kind == TokenKind::RParen) else {
                return self.error(
                    "E0015",
                    "unterminated macro parameter list",
                    name.span,
                    "missing `)`",
                );
            };
            let params: Vec<Rc<str>> = rest[1..close]
                .iter()
                .filter(|t| t.kind != TokenKind::Comma)
                .map(|t| t.text.clone())
                .collect();
            if let Some(bad) = rest[1..close]
                .iter()
                .find(|t| !t.kind.is_word() && t.kind != TokenKind::Comma)
            {
                return self.error(
                    "E0015",
                    "invalid macro parameter",
                    bad.span,
                    "expected a parameter name",
                );
            }
            rest = &rest[close + 1..];
            Some(params)
        } else {
            None
        };
        if let Some(op) = rest
            .iter()
            .find(|t| matches!(t.kind, TokenKind::Hash | TokenKind::HashHash))
        {
            let what = if op.kind == TokenKind::Hash {
                "stringizing (`#`)"
            } else {
                "token pasting (`##`)"
            };
            return self.error(
                "E0016",
                format!("{what} in macros is not supported"),
                op.span,
                "used here",
            );
        }
        self.macros.insert(
            name.text.clone(),
            Macro {
                params,
                body: rest.to_vec(),
            },
        );
    }

    fn include(&mut self, line: &[Token], args: &[Token], span: Span) {
        let file = span.file;
        let text = &self.sources.file(file).text;
        let (target, system) = match args.first().map(|t| t.kind) {
            Some(TokenKind::StrLit) => (args[0].text.trim_matches('"').to_string(), false),
            Some(TokenKind::Lt) => match args.iter().position(|t| t.kind == TokenKind::Gt) {
                Some(end) => (
                    text[args[0].span.end as usize..args[end].span.start as usize].to_string(),
                    true,
                ),
                None => return self.error("E0017", "malformed `#include`", span, "missing `>`"),
            },
            _ => {
                return self.error(
                    "E0017",
                    "malformed `#include`",
                    span,
                    "expected \"FILE\" or <FILE>",
                )
            }
        };
        let whole = line[0].span.to(line[line.len() - 1].span);
        if self.depth >= MAX_INCLUDE_DEPTH {
            return self.error(
                "E0018",
                "`#include` nested too deeply",
                whole,
                "is a header including itself?",
            );
        }
        let Some(found) = self.find_header(file, &target, system) else {
            let d = Diagnostic::error(
                "E0018",
                format!("cannot find header `{target}`"),
                whole,
                "included here",
            )
            .with_note(format!(
                "cesc provides the standard headers {}",
                SYSTEM_HEADERS
                    .iter()
                    .map(|(n, _)| *n)
                    .collect::<Vec<_>>()
                    .join(", ")
            ));
            self.diagnostics.push(d);
            return;
        };
        if self.once.contains(&found.0) {
            return;
        }
        let id = self.sources.add(found.0, found.1, found.2, found.3);
        self.depth += 1;
        self.run_file(id);
        self.depth -= 1;
    }

    /// Name, path, text and whether it is a system header.
    fn find_header(
        &self,
        from: FileId,
        target: &str,
        system: bool,
    ) -> Option<(String, Option<PathBuf>, String, bool)> {
        if system {
            if let Some((name, text)) = SYSTEM_HEADERS.iter().find(|(n, _)| *n == target) {
                return Some((format!("<{name}>"), None, text.to_string(), true));
            }
        }
        let here = self
            .sources
            .file(from)
            .path
            .as_deref()
            .and_then(Path::parent)
            .map(Path::to_path_buf);
        let local = if system { None } else { here };
        let candidates = local
            .into_iter()
            .chain(self.options.include_dirs.iter().cloned());
        for dir in candidates {
            let path = dir.join(target);
            if let Ok(text) = std::fs::read_to_string(&path) {
                return Some((path.display().to_string(), Some(path), text, false));
            }
        }
        None
    }

    fn condition(&mut self, directive: &str, args: &[Token], span: Span) -> bool {
        if directive != "if" {
            let Some(name) = args.first().filter(|t| t.kind.is_word()) else {
                self.error(
                    "E0019",
                    format!("`#{directive}` needs a macro name"),
                    span,
                    "here",
                );
                return false;
            };
            return self.macros.contains_key(&name.text) == (directive == "ifdef");
        }
        // `defined` is resolved before expansion, so that the macros it names stay unexpanded.
        let mut resolved = Vec::new();
        let mut i = 0;
        while i < args.len() {
            let t = &args[i];
            if &*t.text == "defined" {
                let (name, next) = match (args.get(i + 1), args.get(i + 2), args.get(i + 3)) {
                    (Some(open), Some(name), Some(close))
                        if open.kind == TokenKind::LParen && close.kind == TokenKind::RParen =>
                    {
                        (Some(name), i + 4)
                    }
                    (Some(name), _, _) if name.kind.is_word() => (Some(name), i + 2),
                    _ => (None, i + 1),
                };
                let Some(name) = name else {
                    self.error("E0019", "`defined` needs a macro name", t.span, "here");
                    return false;
                };
                let value = if self.macros.contains_key(&name.text) {
                    "1"
                } else {
                    "0"
                };
                resolved.push(synthetic(TokenKind::IntLit, value, t.span));
                i = next;
            } else {
                resolved.push(t.clone());
                i += 1;
            }
        }
        let expanded = self.expand(resolved.into_iter().map(plain).collect());
        match ConstExpr::new(&expanded).evaluate() {
            Ok(value) => value != 0,
            Err((message, at)) => {
                self.error(
                    "E0019",
                    message,
                    at.unwrap_or(span),
                    "in this `#if` expression",
                );
                false
            }
        }
    }

    fn expand(&mut self, input: VecDeque<PpToken>) -> Vec<Token> {
        let mut input = input;
        let mut output = Vec::new();
        while let Some(pt) = input.pop_front() {
            let name = pt.token.text.clone();
            let is_macro = pt.token.kind.is_word() && !pt.hide.contains(&name);
            let Some(mac) = self.macros.get(&name).filter(|_| is_macro).cloned() else {
                output.push(self.builtin(pt.token));
                continue;
            };
            let at = pt.token.span;
            let Some(params) = &mac.params else {
                let hide = with(&pt.hide, &name);
                let body = mac.body.iter().map(|t| relocated(t, at, &pt, &hide));
                for t in body.rev() {
                    input.push_front(t);
                }
                continue;
            };
            if input
                .front()
                .is_none_or(|t| t.token.kind != TokenKind::LParen)
            {
                output.push(pt.token);
                continue;
            }
            let Some((args, close)) = self.collect_args(&mut input, &pt.token) else {
                continue;
            };
            let args = if params.is_empty() && args.len() == 1 && args[0].is_empty() {
                Vec::new()
            } else {
                args
            };
            if args.len() != params.len() {
                let d = Diagnostic::error(
                    "E0020",
                    format!(
                        "macro `{name}` takes {} argument{}, but {} were given",
                        params.len(),
                        plural(params.len()),
                        args.len()
                    ),
                    at.to(close.token.span),
                    "in this macro invocation",
                );
                self.diagnostics.push(d);
                continue;
            }
            let expanded_args: Vec<Vec<Token>> =
                args.into_iter().map(|a| self.expand(a.into())).collect();
            let hide = with(&Rc::new(intersect(&pt.hide, &close.hide)), &name);
            let mut body = Vec::new();
            for t in &mac.body {
                match params.iter().position(|p| *p == t.text) {
                    Some(i) => body.extend(expanded_args[i].iter().map(|a| PpToken {
                        token: a.clone(),
                        hide: hide.clone(),
                    })),
                    None => body.push(relocated(t, at.to(close.token.span), &pt, &hide)),
                }
            }
            for t in body.into_iter().rev() {
                input.push_front(t);
            }
        }
        output
    }

    /// Arguments of a function-like macro call, split at top-level commas, and the closing `)`.
    fn collect_args(
        &mut self,
        input: &mut VecDeque<PpToken>,
        name: &Token,
    ) -> Option<(Vec<Vec<PpToken>>, PpToken)> {
        input.pop_front();
        let mut args = vec![Vec::new()];
        let mut depth = 0;
        while let Some(t) = input.pop_front() {
            match t.token.kind {
                TokenKind::RParen if depth == 0 => return Some((args, t)),
                TokenKind::Comma if depth == 0 => {
                    args.push(Vec::new());
                    continue;
                }
                TokenKind::LParen => depth += 1,
                TokenKind::RParen => depth -= 1,
                _ => {}
            }
            args.last_mut().expect("never empty").push(t);
        }
        self.error(
            "E0020",
            format!("unterminated invocation of macro `{}`", name.text),
            name.span,
            "missing `)`",
        );
        None
    }

    /// `__LINE__` and `__FILE__`.
    fn builtin(&self, token: Token) -> Token {
        match &*token.text {
            "__LINE__" => {
                let line = self.sources.line(token.span).to_string();
                Token {
                    kind: TokenKind::IntLit,
                    text: line.into(),
                    ..token
                }
            }
            "__FILE__" => {
                let name = format!("{:?}", self.sources.file(token.span.file).name);
                Token {
                    kind: TokenKind::StrLit,
                    text: name.into(),
                    ..token
                }
            }
            _ => token,
        }
    }

    fn error(&mut self, code: &'static str, message: impl Into<String>, span: Span, label: &str) {
        self.diagnostics
            .push(Diagnostic::error(code, message, span, label));
    }
}

fn plural(n: usize) -> &'static str {
    if n == 1 {
        ""
    } else {
        "s"
    }
}

fn plain(token: Token) -> PpToken {
    PpToken {
        token,
        hide: Rc::new(Vec::new()),
    }
}

fn synthetic(kind: TokenKind, text: &str, span: Span) -> Token {
    Token {
        kind,
        text: text.into(),
        span,
        line_start: false,
        space_before: true,
    }
}

/// A token of a macro body, placed where the macro was invoked: diagnostics then point at the use.
fn relocated(body_token: &Token, at: Span, invocation: &PpToken, hide: &HideSet) -> PpToken {
    let mut token = body_token.clone();
    token.span = at;
    token.line_start = invocation.token.line_start;
    PpToken {
        token,
        hide: hide.clone(),
    }
}

fn with(set: &HideSet, name: &Rc<str>) -> HideSet {
    let mut v = (**set).clone();
    v.push(name.clone());
    Rc::new(v)
}

fn intersect(a: &HideSet, b: &HideSet) -> Vec<Rc<str>> {
    a.iter().filter(|n| b.contains(n)).cloned().collect()
}

/// Groups tokens into lines; a directive is a line whose first token is `#`.
fn split_lines(tokens: Vec<Token>) -> Vec<Vec<Token>> {
    let mut lines: Vec<Vec<Token>> = Vec::new();
    for t in tokens {
        match lines.last_mut() {
            Some(line) if !t.line_start => line.push(t),
            _ => lines.push(vec![t]),
        }
    }
    lines
}

/// Evaluates a `#if` expression: C's integer constant expressions, with remaining names as 0.
struct ConstExpr<'a> {
    tokens: &'a [Token],
    pos: usize,
}

type EvalResult = Result<i64, (String, Option<Span>)>;

impl<'a> ConstExpr<'a> {
    fn new(tokens: &'a [Token]) -> ConstExpr<'a> {
        ConstExpr { tokens, pos: 0 }
    }

    fn evaluate(mut self) -> EvalResult {
        let value = self.conditional()?;
        match self.tokens.get(self.pos) {
            None => Ok(value),
            Some(t) => Err((
                format!("unexpected `{}` in `#if` expression", t.text),
                Some(t.span),
            )),
        }
    }

    fn peek(&self) -> Option<TokenKind> {
        self.tokens.get(self.pos).map(|t| t.kind)
    }

    fn conditional(&mut self) -> EvalResult {
        let condition = self.binary(0)?;
        if self.peek() != Some(TokenKind::Question) {
            return Ok(condition);
        }
        self.pos += 1;
        let then = self.conditional()?;
        self.expect(TokenKind::Colon)?;
        let otherwise = self.conditional()?;
        Ok(if condition != 0 { then } else { otherwise })
    }

    fn expect(&mut self, kind: TokenKind) -> Result<(), (String, Option<Span>)> {
        if self.peek() == Some(kind) {
            self.pos += 1;
            Ok(())
        } else {
            Err((
                format!("expected `{}` in `#if` expression", kind.describe()),
                self.tokens.get(self.pos).map(|t| t.span),
            ))
        }
    }

    fn binary(&mut self, min_precedence: u8) -> EvalResult {
        let mut left = self.unary()?;
        while let Some((precedence, kind)) = self
            .peek()
            .and_then(|k| binary_precedence(k).map(|p| (p, k)))
        {
            if precedence < min_precedence {
                break;
            }
            let at = self.tokens[self.pos].span;
            self.pos += 1;
            let right = self.binary(precedence + 1)?;
            left = apply(kind, left, right)
                .ok_or(("division by zero in `#if` expression".to_string(), Some(at)))?;
        }
        Ok(left)
    }

    fn unary(&mut self) -> EvalResult {
        let Some(t) = self.tokens.get(self.pos) else {
            return Err(("`#if` expression ends too early".to_string(), None));
        };
        self.pos += 1;
        match t.kind {
            TokenKind::Bang => Ok((self.unary()? == 0) as i64),
            TokenKind::Tilde => Ok(!self.unary()?),
            TokenKind::Minus => Ok(self.unary()?.wrapping_neg()),
            TokenKind::Plus => self.unary(),
            TokenKind::LParen => {
                let value = self.conditional()?;
                self.expect(TokenKind::RParen)?;
                Ok(value)
            }
            TokenKind::IntLit => crate::syntax::ast::parse_int_literal(&t.text)
                .map(|(v, _)| v as i64)
                .ok_or((
                    format!("invalid integer constant `{}`", t.text),
                    Some(t.span),
                )),
            TokenKind::CharLit => crate::syntax::ast::parse_char_literal(&t.text)
                .map(i64::from)
                .ok_or((
                    format!("invalid character constant {}", t.text),
                    Some(t.span),
                )),
            kind if kind.is_word() => Ok(0),
            _ => Err((
                format!("unexpected `{}` in `#if` expression", t.text),
                Some(t.span),
            )),
        }
    }
}

fn binary_precedence(kind: TokenKind) -> Option<u8> {
    use TokenKind::*;
    Some(match kind {
        OrOr => 1,
        AndAnd => 2,
        Pipe => 3,
        Caret => 4,
        Amp => 5,
        EqEq | Ne => 6,
        Lt | Gt | Le | Ge => 7,
        Shl | Shr => 8,
        Plus | Minus => 9,
        Star | Slash | Percent => 10,
        _ => return None,
    })
}

fn apply(kind: TokenKind, a: i64, b: i64) -> Option<i64> {
    use TokenKind::*;
    Some(match kind {
        OrOr => (a != 0 || b != 0) as i64,
        AndAnd => (a != 0 && b != 0) as i64,
        Pipe => a | b,
        Caret => a ^ b,
        Amp => a & b,
        EqEq => (a == b) as i64,
        Ne => (a != b) as i64,
        Lt => (a < b) as i64,
        Gt => (a > b) as i64,
        Le => (a <= b) as i64,
        Ge => (a >= b) as i64,
        Shl => a.wrapping_shl(b as u32),
        Shr => a.wrapping_shr(b as u32),
        Plus => a.wrapping_add(b),
        Minus => a.wrapping_sub(b),
        Star => a.wrapping_mul(b),
        Slash => a.checked_div(b)?,
        Percent => a.checked_rem(b)?,
        _ => unreachable!("not a binary operator"),
    })
}
