//! Compiling CES from a Cargo build script, in the manner of `cc`, `prost-build` and
//! `lalrpop`: [`compile`] for the common case, [`Config`] for the rest.
//!
//! ```no_run
//! // In build.rs's `fn main`:
//! cesc::build::compile(&["src/controller.ces"]);
//! ```
//!
//! Each file becomes `$OUT_DIR/<stem>.rs`, a module (see [`Form::Module`]) that the
//! crate includes with `ces_runtime::include_ces!(<stem>);`. Cargo is told to rerun the script
//! when any file the compiler read changes, headers included; nothing else goes to stdout, and
//! diagnostics go to stderr. docs/build-rs.md is the guide.

use crate::codegen::{names, Form};
use crate::diagnostic::render;
use crate::driver::{with_deep_stack, Options, Session};
use std::fmt;
use std::io::Write;
use std::path::{Path, PathBuf};

/// Compiles `files` into `$OUT_DIR` with the default configuration; on any error prints the
/// diagnostics and exits with status 1, which fails the build.
pub fn compile(files: &[impl AsRef<Path>]) -> Vec<Generated> {
    let mut config = Config::new();
    for file in files {
        config.file(file);
    }
    config.compile_or_exit()
}

/// What one build-script run compiles, and how.
#[derive(Clone, Debug)]
pub struct Config {
    files: Vec<PathBuf>,
    options: Options,
    out_dir: Option<PathBuf>,
    rerun_directives: bool,
}

/// One compiled file.
#[derive(Clone, Debug)]
pub struct Generated {
    /// The `.ces` (or `.c`) file as given.
    pub source: PathBuf,
    /// The module name `include_ces!` takes: the file stem as a Rust identifier.
    pub module: String,
    /// The Rust file written.
    pub output: PathBuf,
    /// Every file on disk the compiler read for it: the source and its headers.
    pub inputs: Vec<PathBuf>,
    /// Warnings, rendered as `cesc` prints them (empty when there were none).
    pub warnings: String,
}

/// Why a build-script compilation failed.
#[derive(Debug)]
pub enum Error {
    /// Neither [`Config::out_dir`] nor `$OUT_DIR` (set by Cargo for build scripts).
    NoOutDir,
    Read {
        path: PathBuf,
        error: std::io::Error,
    },
    Write {
        path: PathBuf,
        error: std::io::Error,
    },
    /// Two files would make modules of one name.
    SameModule {
        module: String,
        first: PathBuf,
        second: PathBuf,
    },
    /// The program has errors; `rendered` shows them (and any warnings) with their source.
    Diagnostics { source: PathBuf, rendered: String },
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        match self {
            Error::NoOutDir => write!(
                f,
                "no output directory: OUT_DIR is not set (outside a build script, call Config::out_dir)"
            ),
            Error::Read { path, error } => write!(f, "cannot read {}: {error}", path.display()),
            Error::Write { path, error } => write!(f, "cannot write {}: {error}", path.display()),
            Error::SameModule {
                module,
                first,
                second,
            } => write!(
                f,
                "{} and {} would both be module `{module}`: rename one",
                first.display(),
                second.display()
            ),
            Error::Diagnostics { source, rendered } => {
                write!(f, "{rendered}cesc: could not compile {}", source.display())
            }
        }
    }
}

impl std::error::Error for Error {}

impl Default for Config {
    fn default() -> Config {
        Config::new()
    }
}

impl Config {
    pub fn new() -> Config {
        let mut options = Options::default();
        options.codegen.form = Form::Module;
        Config {
            files: Vec::new(),
            options,
            out_dir: None,
            rerun_directives: true,
        }
    }

    /// Adds a `.ces` or `.c` file (relative paths are relative to the package, where Cargo
    /// runs build scripts).
    pub fn file(&mut self, path: impl AsRef<Path>) -> &mut Config {
        self.files.push(path.as_ref().to_path_buf());
        self
    }

    /// Adds a directory to the `#include` search path (`-I`).
    pub fn include_dir(&mut self, dir: impl AsRef<Path>) -> &mut Config {
        let dirs = &mut self.options.preprocess.include_dirs;
        dirs.push(dir.as_ref().to_path_buf());
        self
    }

    /// Defines a macro, `NAME` or `NAME=VALUE` (`-D`).
    pub fn define(&mut self, definition: impl Into<String>) -> &mut Config {
        self.options.preprocess.defines.push(definition.into());
        self
    }

    /// Where the Rust files go; default `$OUT_DIR`.
    pub fn out_dir(&mut self, dir: impl AsRef<Path>) -> &mut Config {
        self.out_dir = Some(dir.as_ref().to_path_buf());
        self
    }

    /// The Rust path by which generated code names the runtime crate; default `ces_runtime`
    /// (e.g. `crate::ces` when the application re-exports the runtime there).
    pub fn runtime_path(&mut self, path: impl Into<String>) -> &mut Config {
        self.options.codegen.runtime_path = path.into();
        self
    }

    /// Whether to print `cargo:rerun-if-changed` for every file read (default: yes).
    pub fn rerun_directives(&mut self, emit: bool) -> &mut Config {
        self.rerun_directives = emit;
        self
    }

    /// Compiles every file, stopping at the first that has errors. Prints nothing but the
    /// rerun directives (also for a file that failed, so that fixing a header reruns).
    pub fn compile(&self) -> Result<Vec<Generated>, Error> {
        self.compile_telling(&mut std::io::stdout().lock())
    }

    /// [`Config::compile`] with the directives for Cargo written to `cargo`.
    fn compile_telling(&self, cargo: &mut dyn Write) -> Result<Vec<Generated>, Error> {
        let out_dir = match &self.out_dir {
            Some(dir) => dir.clone(),
            None => std::env::var_os("OUT_DIR")
                .map(PathBuf::from)
                .ok_or(Error::NoOutDir)?,
        };
        let mut generated: Vec<Generated> = Vec::new();
        for source in &self.files {
            let module = module_name(source);
            if let Some(first) = generated.iter().find(|g| g.module == module) {
                return Err(Error::SameModule {
                    module,
                    first: first.source.clone(),
                    second: source.clone(),
                });
            }
            let output = out_dir.join(format!("{module}.rs"));
            let (inputs, outcome) = with_deep_stack(|| self.compile_one(source));
            if self.rerun_directives {
                for input in &inputs {
                    // Cargo reads this from the script's stdout; a broken pipe leaves nobody to tell.
                    let _ = writeln!(cargo, "cargo:rerun-if-changed={}", input.display());
                }
            }
            let (rust, warnings) = outcome?;
            write_if_changed(&output, &rust)?;
            generated.push(Generated {
                source: source.clone(),
                module,
                output,
                inputs,
                warnings,
            });
        }
        Ok(generated)
    }

    /// [`Config::compile`], printing warnings to stderr; on an error prints it there and
    /// exits with status 1.
    pub fn compile_or_exit(&self) -> Vec<Generated> {
        match self.compile() {
            Ok(generated) => {
                for g in &generated {
                    eprint!("{}", g.warnings);
                }
                generated
            }
            Err(error) => {
                eprintln!("{error}");
                std::process::exit(1)
            }
        }
    }

    /// The files read, and the Rust with its rendered warnings.
    fn compile_one(&self, source: &Path) -> (Vec<PathBuf>, Result<(String, String), Error>) {
        let mut session = match Session::open(source) {
            Ok(session) => session,
            Err(error) => {
                let read = Error::Read {
                    path: source.to_path_buf(),
                    error,
                };
                // A missing file may appear later: Cargo should look again.
                return (vec![source.to_path_buf()], Err(read));
            }
        };
        let rust = session.compile(&self.options);
        let inputs = session
            .sources
            .disk_paths()
            .map(Path::to_path_buf)
            .collect();
        let rendered = render(&session.sources, &session.diagnostics);
        let outcome = match rust {
            Some(rust) => Ok((rust, rendered)),
            None => Err(Error::Diagnostics {
                source: source.to_path_buf(),
                rendered,
            }),
        };
        (inputs, outcome)
    }
}

/// The file stem as a Rust identifier: `gesture-nets.ces` is module `gesture_nets`.
fn module_name(source: &Path) -> String {
    let stem = source
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let mut name: String = stem
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
        .collect();
    if name.is_empty() || name.starts_with(|c: char| c.is_ascii_digit()) {
        name.insert(0, '_');
    }
    if names::is_reserved(&name) {
        name.push('_');
    }
    name
}

/// Leaves an unchanged file alone, so its timestamp does not make Cargo rebuild what uses it.
fn write_if_changed(path: &Path, text: &str) -> Result<(), Error> {
    if std::fs::read_to_string(path).is_ok_and(|old| old == text) {
        return Ok(());
    }
    let write = |error| Error::Write {
        path: path.to_path_buf(),
        error,
    };
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).map_err(write)?;
    }
    std::fs::write(path, text).map_err(write)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A scratch directory of this test's own, emptied first.
    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("cesc-build-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(dir.join("include")).unwrap();
        dir
    }

    #[test]
    fn each_file_becomes_a_module_and_every_file_read_a_rerun_directive() {
        let dir = scratch("modules");
        std::fs::write(dir.join("include/limits.h"), "#define LIMIT 3\n").unwrap();
        std::fs::write(
            dir.join("clamp.ces"),
            "#include <stdio.h>\n#include \"limits.h\"\nint clamp(int v) { return v > LIMIT ? LIMIT : v; }\n",
        )
        .unwrap();
        std::fs::write(dir.join("twice.c"), "int twice(int v) { return 2 * v; }\n").unwrap();
        let mut cargo = Vec::new();
        let generated = Config::new()
            .file(dir.join("clamp.ces"))
            .file(dir.join("twice.c"))
            .include_dir(dir.join("include"))
            .out_dir(dir.join("out"))
            .runtime_path("crate::runtime")
            .compile_telling(&mut cargo)
            .unwrap();
        let modules: Vec<&str> = generated.iter().map(|g| g.module.as_str()).collect();
        assert_eq!(modules, ["clamp", "twice"]);
        // <stdio.h> is built into cesc: there is no file to watch.
        let expected = format!(
            "cargo:rerun-if-changed={}\ncargo:rerun-if-changed={}\ncargo:rerun-if-changed={}\n",
            dir.join("clamp.ces").display(),
            dir.join("include").join("limits.h").display(),
            dir.join("twice.c").display()
        );
        assert_eq!(String::from_utf8(cargo).unwrap(), expected);
        let rust = std::fs::read_to_string(dir.join("out/clamp.rs")).unwrap();
        assert!(
            rust.starts_with("// Generated by cesc from `clamp.ces`."),
            "{rust}"
        );
        assert!(rust.contains("pub fn clamp(v: i32) -> i32"), "{rust}");
        assert!(
            !rust.contains("#!["),
            "an included module has no inner attributes"
        );
        assert!(!rust.contains("fn main"), "a module has no process entry");
        assert!(generated.iter().all(|g| g.warnings.is_empty()));
    }

    #[test]
    fn errors_come_back_rendered_and_still_name_the_files_to_watch() {
        let dir = scratch("errors");
        std::fs::write(dir.join("bad.ces"), "int f(void) { return y; }\n").unwrap();
        let mut cargo = Vec::new();
        let error = Config::new()
            .file(dir.join("bad.ces"))
            .out_dir(dir.join("out"))
            .compile_telling(&mut cargo)
            .unwrap_err();
        let text = error.to_string();
        assert!(text.contains("bad.ces:1:22"), "{text}");
        assert!(text.contains("could not compile"), "{text}");
        assert!(String::from_utf8(cargo).unwrap().contains("bad.ces"));
        assert!(!dir.join("out/bad.rs").exists());

        let missing = Config::new()
            .file(dir.join("missing.ces"))
            .out_dir(dir.join("out"))
            .compile_telling(&mut Vec::new())
            .unwrap_err();
        assert!(matches!(missing, Error::Read { .. }), "{missing}");
    }

    #[test]
    fn two_files_of_one_stem_are_refused() {
        let dir = scratch("stems");
        std::fs::create_dir_all(dir.join("a")).unwrap();
        std::fs::write(dir.join("a/f.c"), "int f(void) { return 1; }\n").unwrap();
        std::fs::write(dir.join("f.ces"), "int g(void) { return 2; }\n").unwrap();
        let error = Config::new()
            .file(dir.join("a/f.c"))
            .file(dir.join("f.ces"))
            .out_dir(dir.join("out"))
            .compile_telling(&mut Vec::new())
            .unwrap_err();
        assert!(matches!(error, Error::SameModule { ref module, .. } if module == "f"));
    }

    #[test]
    fn module_names_are_rust_identifiers() {
        assert_eq!(module_name(Path::new("src/mail_robot.ces")), "mail_robot");
        assert_eq!(module_name(Path::new("gesture-nets.ces")), "gesture_nets");
        assert_eq!(module_name(Path::new("2d.c")), "_2d");
        assert_eq!(module_name(Path::new("loop.ces")), "loop_");
    }
}
