//! The pipeline as one call: read a file, run every stage, collect diagnostics.

use crate::codegen;
use crate::diagnostic::Diagnostic;
use crate::sema::{self, ir::Program};
use crate::source::{FileId, SourceMap, Span};
use crate::syntax::ast::TranslationUnit;
use crate::syntax::preprocess::{preprocess, PreprocessOptions};
use crate::syntax::token::{Dialect, Token};
use crate::syntax::{lexer, parser};
use std::path::Path;

/// Runs `f` on a thread with a stack deep enough for the recursive stages (checker, codegen) on
/// deeply nested expressions; the memory is only reserved, not used, until needed.
pub fn with_deep_stack<T: Send>(f: impl FnOnce() -> T + Send) -> T {
    std::thread::scope(|scope| {
        std::thread::Builder::new()
            .stack_size(512 << 20)
            .spawn_scoped(scope, f)
            .expect("a thread can be started")
            .join()
            .unwrap_or_else(|panic| std::panic::resume_unwind(panic))
    })
}

/// Options for one compilation.
#[derive(Clone, Debug, Default)]
pub struct Options {
    pub preprocess: PreprocessOptions,
    pub codegen: codegen::Options,
}

/// Everything a compilation produced so far, with the sources its diagnostics point into.
pub struct Session {
    pub sources: SourceMap,
    pub diagnostics: Vec<Diagnostic>,
    pub entry: FileId,
    pub dialect: Dialect,
}

impl Session {
    /// Loads `path`; `.ces` files are CES, everything else plain C.
    pub fn open(path: &Path) -> std::io::Result<Session> {
        let bytes = std::fs::read(path)?;
        let text = String::from_utf8_lossy(&bytes).into_owned();
        Ok(Session::from_text(
            path.display().to_string(),
            Some(path),
            text,
        ))
    }

    pub fn from_text(name: String, path: Option<&Path>, text: String) -> Session {
        let dialect = if name.ends_with(".ces") {
            Dialect::Ces
        } else {
            Dialect::C
        };
        let mut sources = SourceMap::new();
        let entry = sources.add(name, path.map(Path::to_path_buf), text, false);
        Session {
            sources,
            diagnostics: Vec::new(),
            entry,
            dialect,
        }
    }

    pub fn has_errors(&self) -> bool {
        self.diagnostics.iter().any(Diagnostic::is_error)
    }

    /// The entry file's tokens, before preprocessing (`--emit tokens`).
    pub fn raw_tokens(&self) -> Vec<Token> {
        let file = self.sources.file(self.entry);
        lexer::lex(self.entry, &file.text, self.dialect).0
    }

    pub fn preprocess(&mut self, options: &Options) -> Option<Vec<Token>> {
        let (tokens, diagnostics) = preprocess(
            &mut self.sources,
            self.entry,
            self.dialect,
            &options.preprocess,
        );
        self.diagnostics.extend(diagnostics);
        (!self.has_errors()).then_some(tokens)
    }

    /// Runs the front end and the checker.
    pub fn check(&mut self, options: &Options) -> Option<Program> {
        let unit = self.parse(options)?;
        match sema::check(&unit, &self.sources, self.dialect == Dialect::Ces) {
            Ok((program, warnings)) => {
                self.diagnostics.extend(warnings);
                Some(program)
            }
            Err(diagnostics) => {
                self.diagnostics.extend(diagnostics);
                None
            }
        }
    }

    /// The whole pipeline: Rust source for the program, or `None` with the errors in `diagnostics`.
    pub fn compile(&mut self, options: &Options) -> Option<String> {
        let program = self.check(options)?;
        Some(self.generate(&program, options))
    }

    /// Whether `program` can be run: an executable starts at `main`. (`check` and `build` also
    /// take a file of functions alone, for a Rust program to call: docs/cli.md.)
    pub fn require_main(&mut self, program: &Program) -> bool {
        if program.main.is_some() {
            return true;
        }
        let start = Span::new(self.entry, 0..0);
        let error = Diagnostic::error(
            "E0231",
            format!("`{}` defines no `main` function", self.file_name()),
            start,
            "a program starts at its `main`, and this file has none",
        )
        .with_note("`cesc run` builds an executable; `cesc build` also compiles functions alone");
        self.diagnostics.push(error);
        false
    }

    /// Rust source for a program [`Session::check`] gave.
    pub fn generate(&self, program: &Program, options: &Options) -> String {
        codegen::generate(program, &self.file_name(), &options.codegen)
    }

    /// The entry file's name without its directories, as generated code and reports name it.
    pub fn file_name(&self) -> String {
        let name = &self.sources.file(self.entry).name;
        Path::new(name)
            .file_name()
            .map_or(name.clone(), |n| n.to_string_lossy().into_owned())
    }

    pub fn parse(&mut self, options: &Options) -> Option<TranslationUnit> {
        let tokens = self.preprocess(options)?;
        match parser::parse(&tokens) {
            Ok(unit) => Some(unit),
            Err(d) => {
                self.diagnostics.push(*d);
                None
            }
        }
    }
}
