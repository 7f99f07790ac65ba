//! C names as Rust names: kept as written, escaped where Rust reserves them.

/// Rust keywords a C program may use as names; written as raw identifiers (`r#match`).
const RUST_KEYWORDS: &[&str] = &[
    "as", "async", "await", "box", "break", "const", "continue", "dyn", "else", "enum", "extern",
    "false", "fn", "for", "gen", "if", "impl", "in", "let", "loop", "macro", "match", "mod",
    "move", "mut", "pub", "ref", "return", "static", "struct", "trait", "true", "try", "type",
    "unsafe", "use", "where", "while", "yield", "abstract", "become", "do", "final", "override",
    "priv", "typeof", "unsized", "virtual",
];

/// Names that cannot be raw identifiers, or that the generated code itself uses.
/// (The generated code's own temporaries end in `_`, which C programs rarely use; `case` is a C keyword.)
const TAKEN: &[&str] = &[
    "self",
    "Self",
    "super",
    "crate",
    "st",
    "State",
    "libc",
    "ces_main",
    "ces_runtime",
    "run",
    "core",
    "std",
];

/// Whether `name` cannot stand as a plain Rust identifier of its own.
pub fn is_reserved(name: &str) -> bool {
    TAKEN.contains(&name) || RUST_KEYWORDS.contains(&name)
}

pub fn rust_name(c_name: &str) -> String {
    if TAKEN.contains(&c_name) {
        format!("{c_name}_")
    } else if RUST_KEYWORDS.contains(&c_name) {
        format!("r#{c_name}")
    } else {
        c_name.to_string()
    }
}
