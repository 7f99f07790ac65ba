//! Tokens: what the lexer makes, the preprocessor rearranges and the parser reads.

use crate::source::Span;
use std::fmt;
use std::rc::Rc;

/// Which language a file is written in: CES keywords and operators exist only in `.ces` files, so that
/// a plain C program may name a variable `fa` or write `a<-1`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dialect {
    C,
    Ces,
}

macro_rules! token_kinds {
    (
        data { $($data:ident),* $(,)? }
        keywords { $($kw:ident = $kw_text:literal),* $(,)? }
        ces_keywords { $($ces:ident = $ces_text:literal),* $(,)? }
        punct { $($p:ident = $p_text:literal),* $(,)? }
    ) => {
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum TokenKind {
            $($data,)*
            $($kw,)*
            $($ces,)*
            $($p,)*
        }

        impl TokenKind {
            pub fn keyword(text: &str, dialect: Dialect) -> Option<TokenKind> {
                match text {
                    $($kw_text => Some(TokenKind::$kw),)*
                    $($ces_text if dialect == Dialect::Ces => Some(TokenKind::$ces),)*
                    _ => None,
                }
            }

            pub fn punctuator(text: &str) -> Option<TokenKind> {
                match text {
                    $($p_text => Some(TokenKind::$p),)*
                    _ => None,
                }
            }

            pub fn is_keyword(self) -> bool {
                matches!(self, $(TokenKind::$kw)|* $(| TokenKind::$ces)*)
            }

            /// How the token is written, for diagnostics ("expected `;`").
            pub fn describe(self) -> &'static str {
                match self {
                    TokenKind::Ident => "identifier",
                    TokenKind::TypeName => "type name",
                    TokenKind::IntLit => "integer constant",
                    TokenKind::FloatLit => "floating constant",
                    TokenKind::CharLit => "character constant",
                    TokenKind::StrLit => "string literal",
                    TokenKind::Eof => "end of file",
                    $(TokenKind::$kw => $kw_text,)*
                    $(TokenKind::$ces => $ces_text,)*
                    $(TokenKind::$p => $p_text,)*
                }
            }
        }
    };
}

token_kinds! {
    data { Ident, TypeName, IntLit, FloatLit, CharLit, StrLit, Eof }
    keywords {
        Auto = "auto", Break = "break", Case = "case", Char = "char", Const = "const",
        Continue = "continue", Default = "default", Do = "do", Double = "double", Else = "else",
        Enum = "enum", Extern = "extern", Float = "float", For = "for", Goto = "goto", If = "if",
        Inline = "inline", Int = "int", Long = "long", Register = "register", Restrict = "restrict",
        Return = "return", Short = "short", Signed = "signed", Sizeof = "sizeof", Static = "static",
        Struct = "struct", Switch = "switch", Typedef = "typedef", Union = "union",
        Unsigned = "unsigned", Void = "void", Volatile = "volatile", While = "while", Bool = "_Bool",
    }
    ces_keywords {
        ProbChar = "probchar", ProbInt = "probint", ProbFloat = "probfloat", ProbBool = "probbool",
        Compound = "compound", ProbLoop = "probloop", Fa = "fa",
    }
    punct {
        LParen = "(", RParen = ")", LBracket = "[", RBracket = "]", LBrace = "{", RBrace = "}",
        Semi = ";", Comma = ",", Dot = ".", Arrow = "->", Ellipsis = "...", Question = "?",
        Colon = ":", Plus = "+", Minus = "-", Star = "*", Slash = "/", Percent = "%", Amp = "&",
        Pipe = "|", Caret = "^", Tilde = "~", Bang = "!", Assign = "=", Lt = "<", Gt = ">",
        Le = "<=", Ge = ">=", EqEq = "==", Ne = "!=", AndAnd = "&&", OrOr = "||", Shl = "<<",
        Shr = ">>", PlusPlus = "++", MinusMinus = "--", PlusEq = "+=", MinusEq = "-=",
        StarEq = "*=", SlashEq = "/=", PercentEq = "%=", AmpEq = "&=", PipeEq = "|=",
        CaretEq = "^=", ShlEq = "<<=", ShrEq = ">>=", Hash = "#", HashHash = "##",
        TrainArrow = "<-",
    }
}

impl TokenKind {
    /// Identifiers and keywords: what the preprocessor may treat as a macro name.
    pub fn is_word(self) -> bool {
        matches!(self, TokenKind::Ident | TokenKind::TypeName) || self.is_keyword()
    }
}

/// A token with its text and where it came from.
#[derive(Clone, Debug, PartialEq)]
pub struct Token {
    pub kind: TokenKind,
    pub text: Rc<str>,
    pub span: Span,
    /// First token on its source line: a `#` here starts a directive.
    pub line_start: bool,
    /// Whitespace came before it: tells `#define F(x)` from `#define F (x)`.
    pub space_before: bool,
}

impl fmt::Display for Token {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.text)
    }
}
