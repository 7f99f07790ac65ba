//! The parser: preprocessed tokens to the AST, through the LALR grammar in `grammar.lalrpop`.
//!
//! C's grammar needs to know which identifiers name types (`T * x;` declares or multiplies). The
//! grammar records each typedef name the moment its declarator is reduced, and the token stream
//! below consults that set as it hands the parser each token.

use super::ast::TranslationUnit;
use super::token::{Token, TokenKind};
use crate::diagnostic::Diagnostic;
use crate::source::{FileId, Span};
use lalrpop_util::{lalrpop_mod, ParseError};
use std::cell::RefCell;
use std::collections::HashSet;
use std::rc::Rc;

lalrpop_mod!(
    #[allow(clippy::all, clippy::pedantic, unused_parens, unused_imports)]
    grammar,
    "/syntax/grammar.rs"
);

/// What the generated parser sees of a token.
#[derive(Clone, Debug, PartialEq)]
pub enum Tok {
    Plain(TokenKind),
    Word(TokenKind, Rc<str>),
}

/// A position in the preprocessed token stream's sources.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord)]
pub struct Pos {
    file: FileId,
    offset: u32,
}

pub type Typedefs = RefCell<HashSet<Rc<str>>>;

/// The span between two parser positions (a construct that crosses files keeps its start's file).
pub fn span(l: Pos, r: Pos) -> Span {
    let end = if r.file == l.file {
        r.offset.max(l.offset)
    } else {
        l.offset
    };
    Span {
        file: l.file,
        start: l.offset,
        end,
    }
}

/// Parses a whole translation unit. Stops at the first syntax error, as the tokens after it are
/// rarely worth another guess.
pub fn parse(tokens: &[Token]) -> Result<TranslationUnit, Box<Diagnostic>> {
    let typedefs = Typedefs::default();
    let stream = tokens.iter().map(|t| {
        let kind = match t.kind {
            TokenKind::Ident if typedefs.borrow().contains(&t.text) => TokenKind::TypeName,
            kind => kind,
        };
        let tok = match kind {
            TokenKind::Ident
            | TokenKind::TypeName
            | TokenKind::IntLit
            | TokenKind::FloatLit
            | TokenKind::CharLit
            | TokenKind::StrLit => Tok::Word(kind, t.text.clone()),
            kind => Tok::Plain(kind),
        };
        let start = Pos {
            file: t.span.file,
            offset: t.span.start,
        };
        let end = Pos {
            file: t.span.file,
            offset: t.span.end,
        };
        Ok::<_, ()>((start, tok, end))
    });
    grammar::TranslationUnitParser::new()
        .parse(&typedefs, stream)
        .map_err(|e| Box::new(syntax_error(tokens, e)))
}

fn syntax_error(tokens: &[Token], error: ParseError<Pos, Tok, ()>) -> Diagnostic {
    let (at, expected) = match error {
        ParseError::UnrecognizedToken {
            token: (l, _, _),
            expected,
        } => (
            tokens
                .iter()
                .position(|t| t.span.file == l.file && t.span.start == l.offset),
            expected,
        ),
        ParseError::UnrecognizedEof { expected, .. } => (None, expected),
        ParseError::ExtraToken { token: (l, _, _) } => (
            tokens
                .iter()
                .position(|t| t.span.file == l.file && t.span.start == l.offset),
            Vec::new(),
        ),
        ParseError::InvalidToken { .. } | ParseError::User { .. } => (None, Vec::new()),
    };
    let expected: Vec<String> = expected.iter().map(|e| describe_terminal(e)).collect();
    let wants = |s: &str| expected.iter().any(|e| e == s);
    let Some(index) = at else {
        let span = tokens.last().map(|t| t.span).unwrap_or_default();
        let message = if wants("`}`") {
            "unexpected end of file: a `}` is missing"
        } else {
            "unexpected end of file"
        };
        return Diagnostic::error("E0100", message, span, "the input ends after this");
    };
    let found = &tokens[index];
    let found_text = match found.kind {
        TokenKind::StrLit | TokenKind::CharLit | TokenKind::IntLit | TokenKind::FloatLit => {
            found.kind.describe().to_string()
        }
        _ => format!("`{}`", found.text),
    };
    let previous = index.checked_sub(1).map(|i| &tokens[i]);
    if let Some(previous) = previous.filter(|_| wants("`;`")) {
        return Diagnostic::error(
            "E0101",
            format!("expected `;` before {found_text}"),
            previous.span,
            "expected `;` after this",
        )
        .with_secondary(found.span, "found this instead");
    }
    if found.kind == TokenKind::Goto || found.kind == TokenKind::Union {
        let what = found.text.to_string();
        return Diagnostic::error(
            "E0102",
            format!("`{what}` is not supported by cesc"),
            found.span,
            "not supported",
        );
    }
    let message = match expected.as_slice() {
        [] => format!("unexpected {found_text}"),
        [one] => format!("expected {one}, found {found_text}"),
        few if few.len() <= 4 => format!("expected one of {}, found {found_text}", few.join(", ")),
        _ => format!("unexpected {found_text}"),
    };
    Diagnostic::error("E0100", message, found.span, "not expected here")
}

/// lalrpop names terminals as the grammar writes them (`"\";\""`, `Ident`).
fn describe_terminal(terminal: &str) -> String {
    match terminal {
        "IDENT" => "identifier".to_string(),
        "TYPE_NAME" => "type name".to_string(),
        "INT_LIT" | "FLOAT_LIT" | "CHAR_LIT" => "constant".to_string(),
        "STR_LIT" => "string literal".to_string(),
        quoted => format!("`{}`", quoted.trim_matches('"').replace("\\\"", "\"")),
    }
}
