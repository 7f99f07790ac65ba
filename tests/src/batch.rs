//! Differential testing against gcc: many C programs are compiled by gcc one by one and by cesc
//! into one Rust crate (one module each, so rustc runs once), and their behaviour compared.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

/// One C program under test.
#[derive(Clone, Debug)]
pub struct Case {
    /// A Rust-identifier-safe name.
    pub name: String,
    pub source: PathBuf,
}

/// What running a program showed.
#[derive(Debug, PartialEq, Eq)]
pub struct Outcome {
    pub stdout: String,
    pub status: Option<i32>,
}

/// Compiles and runs `case` with gcc.
pub fn run_gcc(case: &Case, work: &Path, include_dirs: &[PathBuf]) -> Result<Outcome, String> {
    let exe = work.join(format!("gcc_{}", case.name));
    let mut gcc = Command::new("gcc");
    gcc.args(["-std=gnu99", "-w", "-O0", "-o"])
        .arg(&exe)
        .arg(&case.source);
    for dir in include_dirs {
        gcc.arg("-I").arg(dir);
    }
    let out = gcc
        .arg("-lm")
        .output()
        .map_err(|e| format!("cannot run gcc: {e}"))?;
    if !out.status.success() {
        return Err(format!(
            "gcc rejected {}:\n{}",
            case.source.display(),
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    run(Command::new(&exe))
}

fn run(command: Command) -> Result<Outcome, String> {
    run_with_stderr(command).map(|(outcome, _)| outcome)
}

fn run_with_stderr(mut command: Command) -> Result<(Outcome, String), String> {
    let out = command
        .stdin(Stdio::null())
        .output()
        .map_err(|e| format!("cannot run: {e}"))?;
    let outcome = Outcome {
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        status: out.status.code(),
    };
    Ok((outcome, String::from_utf8_lossy(&out.stderr).into_owned()))
}

/// The result of building every case with cesc.
pub struct CescBatch {
    binary: PathBuf,
    /// Cases cesc rejected, with its diagnostics.
    pub rejected: Vec<(String, String)>,
}

impl CescBatch {
    /// A failure line for every case cesc rejected, with its diagnostics.
    pub fn rejections(&self) -> Vec<String> {
        self.rejected
            .iter()
            .map(|(name, diagnostics)| format!("{name}: cesc rejected it:\n{diagnostics}"))
            .collect()
    }

    /// Whether cesc compiled `case`, so that it can be run.
    pub fn accepted(&self, case: &Case) -> bool {
        !self.rejected.iter().any(|(name, _)| *name == case.name)
    }

    pub fn run(&self, case: &Case) -> Result<Outcome, String> {
        self.run_with_stderr(case).map(|(outcome, _)| outcome)
    }

    /// Runs `case` and also returns what it wrote to stderr (runtime faults).
    pub fn run_with_stderr(&self, case: &Case) -> Result<(Outcome, String), String> {
        self.run_with_args(case, &[])
    }

    /// Runs `case` with command-line arguments (the runtime's `--ces-…` options among them).
    pub fn run_with_args(&self, case: &Case, args: &[String]) -> Result<(Outcome, String), String> {
        let mut command = Command::new(&self.binary);
        command.env("CES_BATCH_PROGRAM", &case.name).args(args);
        // Robot programs run in the default world, as under `cesc run`.
        let world = Path::new(env!("CARGO_MANIFEST_DIR")).join("../programs/worlds/corridor.toml");
        command.env("CES_WORLD", world);
        run_with_stderr(command)
    }
}

/// Compiles every case with cesc into modules of one crate under `work` and builds it.
pub fn build_cesc(
    cases: &[Case],
    work: &Path,
    include_dirs: &[PathBuf],
) -> Result<CescBatch, String> {
    let crate_dir = work.join("batch");
    // Every batch is its own package, named after its work directory, and all share one
    // target directory beside them: the runtime and its dependencies are built once.
    let package: String = work
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default()
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
        .collect();
    let package = format!("batch_{package}");
    let target_dir = work.parent().unwrap_or(work).join("batch-target");
    let src = crate_dir.join("src");
    std::fs::create_dir_all(&src).map_err(|e| e.to_string())?;
    let mut rejected = Vec::new();
    let mut modules = Vec::new();
    for case in cases {
        let mut session = cesc::driver::Session::open(&case.source).map_err(|e| e.to_string())?;
        let mut options = cesc::driver::Options::default();
        options.preprocess.include_dirs = include_dirs.to_vec();
        match cesc::driver::with_deep_stack(|| session.compile(&options)) {
            Some(rust) => {
                std::fs::write(src.join(format!("{}.rs", case.name)), rust)
                    .map_err(|e| e.to_string())?;
                modules.push(case.name.clone());
            }
            None => rejected.push((
                case.name.clone(),
                cesc::diagnostic::render(&session.sources, &session.diagnostics),
            )),
        }
    }
    let mut main = String::new();
    for m in &modules {
        main.push_str(&format!("mod {m};\n"));
    }
    // The program is chosen by environment, so that its own argc and argv are as under gcc.
    main.push_str(
        "fn main() {\n    match std::env::var(\"CES_BATCH_PROGRAM\").ok().as_deref() {\n",
    );
    for m in &modules {
        main.push_str(&format!("        Some({m:?}) => {m}::main(),\n"));
    }
    main.push_str("        other => panic!(\"no program {other:?}\"),\n    }\n}\n");
    std::fs::write(src.join("main.rs"), main).map_err(|e| e.to_string())?;
    let runtime = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../ces-runtime")
        .canonicalize()
        .map_err(|e| e.to_string())?;
    let manifest = format!(
        // The runtime is optimised (learning programs spend their time in it); the programs
        // themselves build quickly without.
        "[package]\nname = {package:?}\nversion = \"0.1.0\"\nedition = \"2021\"\n\n[dependencies]\nces-runtime = {{ path = {:?} }}\n\n[profile.dev.package.\"*\"]\nopt-level = 2\ndebug = false\n\n[workspace]\n",
        runtime.display().to_string()
    );
    std::fs::write(crate_dir.join("Cargo.toml"), manifest).map_err(|e| e.to_string())?;
    let out = Command::new(std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into()))
        .args([
            "build",
            "--offline",
            "--quiet",
            "--message-format",
            "short",
            "--manifest-path",
        ])
        .arg(crate_dir.join("Cargo.toml"))
        .env("RUSTFLAGS", "-D warnings")
        .env("CARGO_TARGET_DIR", &target_dir)
        .output()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if !out.status.success() {
        return Err(format!(
            "the generated Rust did not compile:\n{}",
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    Ok(CescBatch {
        binary: target_dir.join("debug").join(&package),
        rejected,
    })
}
