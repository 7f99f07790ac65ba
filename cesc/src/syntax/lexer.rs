//! The lexer: turns one file's text into tokens, marking where lines start for the preprocessor.

use super::token::{Dialect, Token, TokenKind};
use crate::diagnostic::Diagnostic;
use crate::source::{FileId, Span};
use logos::Logos;
use std::rc::Rc;

#[derive(Logos, Clone, Copy, Debug, PartialEq)]
#[logos(skip r"[ \t\r\n\x0b\x0c]+")]
#[logos(skip r"\\\r?\n")]
#[logos(skip(r"//[^\n]*", allow_greedy = true))]
enum Raw {
    /// Only an unterminated comment becomes a token (to be reported); closed ones are skipped.
    #[token("/*", block_comment)]
    UnterminatedComment,
    #[regex(r"[A-Za-z_][A-Za-z0-9_]*")]
    Word,
    // A preprocessing number: anything digit-led that C could make a constant of; classified below.
    #[regex(r"\.?[0-9]([0-9A-Za-z_.]|[eEpP][+-])*")]
    Number,
    #[regex(r"L?'([^'\\\n]|\\.)*'")]
    Char,
    #[regex(r"L?'([^'\\\n]|\\.)*")]
    UnterminatedChar,
    #[regex(r#"L?"([^"\\\n]|\\.)*""#)]
    Str,
    #[regex(r#"L?"([^"\\\n]|\\.)*"#)]
    UnterminatedStr,
    #[regex(r"\.\.\.|<<=|>>=|->|\+\+|--|<<|>>|<=|>=|==|!=|&&|\|\||\+=|-=|\*=|/=|%=|&=|\|=|\^=|##|<-|[()\[\]{};,.?:+\-*/%&|^~!=<>#]")]
    Punct,
}

/// Skips a block comment; an unterminated one swallows the rest of the file and is reported.
fn block_comment(lex: &mut logos::Lexer<Raw>) -> logos::FilterResult<(), ()> {
    match lex.remainder().find("*/") {
        Some(end) => {
            lex.bump(end + 2);
            logos::FilterResult::Skip
        }
        None => {
            lex.bump(lex.remainder().len());
            logos::FilterResult::Emit(())
        }
    }
}

/// Lexes a whole file. Errors are reported and lexing goes on, so one stray character costs one
/// diagnostic, not the rest of the file.
pub fn lex(file: FileId, text: &str, dialect: Dialect) -> (Vec<Token>, Vec<Diagnostic>) {
    let mut tokens = Vec::new();
    let mut errors = Vec::new();
    let mut lexer = Raw::lexer(text);
    let mut previous_end = 0;
    while let Some(raw) = lexer.next() {
        let range = lexer.span();
        let span = Span::new(file, range.clone());
        let slice = lexer.slice();
        let gap = &text[previous_end..range.start];
        let line_start = tokens.is_empty() || gap_has_newline(gap);
        let space_before = !gap.is_empty();
        let kind = match raw {
            Ok(Raw::UnterminatedComment) => {
                errors.push(Diagnostic::error(
                    "E0003",
                    "unterminated comment",
                    Span::new(file, range.start..range.start + 2),
                    "this comment is never closed with `*/`",
                ));
                None
            }
            Ok(Raw::Word) => Some(TokenKind::keyword(slice, dialect).unwrap_or(TokenKind::Ident)),
            Ok(Raw::Number) => Some(classify_number(slice)),
            Ok(Raw::Char) => Some(TokenKind::CharLit),
            Ok(Raw::Str) => Some(TokenKind::StrLit),
            Ok(Raw::UnterminatedChar) | Ok(Raw::UnterminatedStr) => {
                let what = if raw == Ok(Raw::UnterminatedStr) {
                    "string literal"
                } else {
                    "character constant"
                };
                errors.push(Diagnostic::error(
                    "E0002",
                    format!("unterminated {what}"),
                    span,
                    "missing the closing quote before the end of the line",
                ));
                None
            }
            Ok(Raw::Punct) => TokenKind::punctuator(slice),
            Err(()) => {
                let shown = slice
                    .chars()
                    .next()
                    .map(|c| c.escape_default().to_string())
                    .unwrap_or_default();
                errors.push(Diagnostic::error(
                    "E0001",
                    format!("stray `{shown}` in program"),
                    span,
                    "this character cannot appear in a C program outside a string or comment",
                ));
                None
            }
        };
        previous_end = range.end;
        let Some(kind) = kind else { continue };
        if kind == TokenKind::TrainArrow && dialect == Dialect::C {
            // Plain C has no training operator: `a<-1` is `a < -1`.
            let mid = range.start + 1;
            tokens.push(make(
                TokenKind::Lt,
                "<",
                Span::new(file, range.start..mid),
                line_start,
                space_before,
            ));
            tokens.push(make(
                TokenKind::Minus,
                "-",
                Span::new(file, mid..range.end),
                false,
                false,
            ));
            continue;
        }
        tokens.push(make(kind, slice, span, line_start, space_before));
    }
    (tokens, errors)
}

fn make(kind: TokenKind, text: &str, span: Span, line_start: bool, space_before: bool) -> Token {
    Token {
        kind,
        text: Rc::from(text),
        span,
        line_start,
        space_before,
    }
}

/// Whether the text between two tokens ends a line. Comments were skipped as a whole, so a newline
/// inside one does not count (C replaces a comment by one space before directives are seen).
fn gap_has_newline(gap: &str) -> bool {
    let mut rest = gap;
    while let Some(i) = rest.find(['\n', '/']) {
        let (c, after) = (rest.as_bytes()[i], &rest[i + 1..]);
        if c == b'\n' {
            if !rest[..i].trim_end_matches('\r').ends_with('\\') {
                return true;
            }
            rest = after;
        } else if let Some(body) = after.strip_prefix('*') {
            rest = body.find("*/").map_or("", |e| &body[e + 2..]);
        } else if after.starts_with('/') {
            rest = after.find('\n').map_or("", |e| &after[e..]);
        } else {
            rest = after;
        }
    }
    false
}

fn classify_number(text: &str) -> TokenKind {
    let hex = text.starts_with("0x") || text.starts_with("0X");
    let is_float = if hex {
        text.contains(['p', 'P', '.'])
    } else {
        text.contains(['.', 'e', 'E'])
    };
    if is_float {
        TokenKind::FloatLit
    } else {
        TokenKind::IntLit
    }
}
