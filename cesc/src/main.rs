//! The `cesc` command line: build, check and run CES and C programs.

use cesc::diagnostic::render;
use cesc::driver::{Options, Session};
use cesc::runner::{self, RunOptions};
use cesc::syntax::preprocess::PreprocessOptions;
use clap::{Args, Parser, Subcommand, ValueEnum};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "cesc",
    version,
    about = "The CES compiler: C for Embedded Systems, compiled to Rust"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Compile FILE to Rust source (or show an earlier stage with --emit).
    Build {
        #[command(flatten)]
        input: Input,
        /// Where to write the output; standard output if omitted.
        #[arg(short, long)]
        output: Option<PathBuf>,
        /// What to emit.
        #[arg(long, value_enum, default_value_t = Emit::Rust)]
        emit: Emit,
        /// Also print the cost report (as `cesc report`) to standard error.
        #[arg(long)]
        report: bool,
        #[command(flatten)]
        limits: LimitArgs,
    },
    /// Print, for each probloop and probabilistic statement, the worst-case number of value
    /// combinations it enumerates and the memory its distributions need.
    Report {
        #[command(flatten)]
        input: Input,
        #[command(flatten)]
        limits: LimitArgs,
    },
    /// Check FILE and report diagnostics, without generating code.
    Check {
        #[command(flatten)]
        input: Input,
    },
    /// Compile FILE, build it against ces-runtime and run it, passing ARGS on.
    Run {
        #[command(flatten)]
        input: Input,
        /// Build without optimisations (quicker to build, slower to run).
        #[arg(long)]
        debug: bool,
        /// Show the Rust build's messages even when it succeeds.
        #[arg(short, long)]
        verbose: bool,
        /// Start the program's approximators from the parameters saved in FILE.
        #[arg(long, value_name = "FILE")]
        load_params: Option<PathBuf>,
        /// Save the approximators' parameters to FILE when the program ends.
        #[arg(long, value_name = "FILE")]
        save_params: Option<PathBuf>,
        /// Seed of the approximators' initial parameters.
        #[arg(long, value_name = "N")]
        seed: Option<u64>,
        /// The world file a robot program runs in (default: $CES_WORLD, else
        /// programs/worlds/corridor.toml beside the runtime). With CES_ROBOT=pipeline the
        /// program is trained on a recorded run of this world, then evaluated in it.
        #[arg(long, value_name = "FILE")]
        world: Option<PathBuf>,
        /// How a robot program runs: `sim` (closed loop, the default), `record`, `replay`,
        /// or `pipeline` (record, train with early stopping, evaluate, write a report,
        /// named after FILE unless $CES_OUT says otherwise); sets $CES_ROBOT
        /// (docs/simulator.md).
        #[arg(long, value_name = "MODE")]
        robot: Option<String>,
        /// Arguments for the program.
        #[arg(last = true)]
        args: Vec<String>,
    },
    /// Explain a diagnostic code (as in `error[E0321]`; case does not matter).
    Explain {
        /// The code to explain, such as E0321 or W0390.
        #[arg(required_unless_present = "list")]
        code: Option<String>,
        /// List every code with its title.
        #[arg(long, conflicts_with = "code")]
        list: bool,
    },
}

#[derive(Args)]
struct Input {
    /// A `.ces` or `.c` source file.
    file: PathBuf,
    /// Add a directory to the `#include` search path.
    #[arg(short = 'I', value_name = "DIR")]
    include: Vec<PathBuf>,
    /// Define a macro: NAME or NAME=VALUE.
    #[arg(short = 'D', value_name = "NAME[=VALUE]")]
    define: Vec<String>,
}

/// The cost report's settings.
#[derive(Args)]
struct LimitArgs {
    /// `prob_dist_resolution` when the program starts (the runtime's default is 10).
    #[arg(long, value_name = "N", default_value_t = cesc::cost::DEFAULT_RESOLUTION,
          value_parser = clap::value_parser!(u32).range(1..=1 << 20))]
    resolution: u32,
    /// Flag statements that enumerate more combinations than N.
    #[arg(long, value_name = "N", default_value_t = cesc::cost::DEFAULT_MAX_COMBINATIONS)]
    max_combinations: u64,
    /// Flag statements whose distributions need more than N KiB.
    #[arg(long, value_name = "KIB", default_value_t = cesc::cost::DEFAULT_MAX_MEMORY_KIB)]
    max_memory_kib: u64,
}

impl LimitArgs {
    fn limits(&self) -> cesc::cost::Limits {
        cesc::cost::Limits {
            resolution: self.resolution,
            combinations: self.max_combinations as f64,
            memory_bytes: self.max_memory_kib as f64 * 1024.0,
        }
    }
}

#[derive(Clone, Copy, ValueEnum)]
enum Emit {
    Tokens,
    Ast,
    Rust,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match cesc::driver::with_deep_stack(|| run(cli)) {
        Ok(code) => code,
        Err(message) => {
            eprintln!("cesc: {message}");
            ExitCode::from(1)
        }
    }
}

fn run(cli: Cli) -> Result<ExitCode, String> {
    match cli.command {
        Command::Build {
            input,
            output,
            emit,
            report: with_report,
            limits,
        } => {
            let (mut session, options) = open(&input)?;
            let text = match emit {
                Emit::Tokens => Some(
                    session
                        .raw_tokens()
                        .iter()
                        .map(|t| format!("{:?} {:?}\n", t.kind, &*t.text))
                        .collect(),
                ),
                Emit::Ast => session.parse(&options).map(|unit| format!("{unit:#?}\n")),
                Emit::Rust if with_report => session.check(&options).map(|program| {
                    eprint!("{}", cost_report(&session, &program, &limits));
                    session.generate(&program, &options)
                }),
                Emit::Rust => session.compile(&options),
            };
            report(&session);
            let Some(text) = text else {
                return Ok(ExitCode::from(1));
            };
            match output {
                Some(path) => std::fs::write(&path, text)
                    .map_err(|e| format!("cannot write {}: {e}", path.display()))?,
                None => print!("{text}"),
            }
            Ok(ExitCode::SUCCESS)
        }
        Command::Report { input, limits } => {
            let (mut session, options) = open(&input)?;
            let program = session.check(&options);
            report(&session);
            let Some(program) = program else {
                return Ok(ExitCode::from(1));
            };
            print!("{}", cost_report(&session, &program, &limits));
            Ok(ExitCode::SUCCESS)
        }
        Command::Check { input } => {
            let (mut session, options) = open(&input)?;
            let ok = session.check(&options).is_some();
            report(&session);
            Ok(if ok {
                ExitCode::SUCCESS
            } else {
                ExitCode::from(1)
            })
        }
        Command::Run {
            input,
            debug,
            verbose,
            load_params,
            save_params,
            seed,
            world,
            robot,
            args,
        } => {
            // --world beats $CES_WORLD, which beats the default world. A world the user named
            // must exist before anything is built, whether or not the program asks for it.
            let world = match world.or_else(|| std::env::var_os("CES_WORLD").map(PathBuf::from)) {
                Some(path) => Some(readable_world(path)?),
                None => runner::default_world(),
            };
            let (mut session, options) = open(&input)?;
            let program = session
                .check(&options)
                .filter(|program| session.require_main(program));
            let rust = program.map(|program| session.generate(&program, &options));
            report(&session);
            let Some(rust) = rust else {
                return Ok(ExitCode::from(1));
            };
            let binary = runner::build(&rust, &RunOptions { debug, verbose }).map_err(|e| e.0)?;
            // The runtime takes its options off the front; `--ces--` keeps the program's own
            // arguments from being read as such.
            let mut runtime_args = Vec::new();
            if let Some(path) = load_params {
                runtime_args.push(format!("--ces-load-params={}", path.display()));
            }
            if let Some(path) = save_params {
                runtime_args.push(format!("--ces-save-params={}", path.display()));
            }
            if let Some(seed) = seed {
                runtime_args.push(format!("--ces-seed={seed}"));
            }
            runtime_args.push("--ces--".to_string());
            runtime_args.extend(args);
            if let Some(mode) = robot {
                // SAFETY: cesc is single-threaded here, just before it replaces itself.
                unsafe { std::env::set_var("CES_ROBOT", mode) };
            }
            // The training workflow names its files after the program (mail_robot.report.json).
            let pipeline = std::env::var("CES_ROBOT").is_ok_and(|m| m == "pipeline");
            if let (true, None, Some(stem)) = (
                pipeline,
                std::env::var_os("CES_OUT"),
                input.file.file_stem(),
            ) {
                // SAFETY: cesc is single-threaded here, just before it replaces itself.
                unsafe { std::env::set_var("CES_OUT", stem) };
            }
            if let Some(world) = world {
                // SAFETY: cesc is single-threaded here, just before it replaces itself.
                unsafe { std::env::set_var("CES_WORLD", world) };
            }
            exec(&binary, &runtime_args)
        }
        Command::Explain { code, list } => {
            let text = match code.filter(|_| !list) {
                None => cesc::explain::list(),
                Some(code) => match cesc::explain::explain(&code) {
                    Some(explanation) => cesc::explain::render(explanation),
                    None => {
                        let hint = "`cesc explain --list` lists every code";
                        return Err(format!("unknown diagnostic code `{code}` ({hint})"));
                    }
                },
            };
            print!("{text}");
            Ok(ExitCode::SUCCESS)
        }
    }
}

/// `path` if it names a world file that can be opened, else the message saying why not.
fn readable_world(path: PathBuf) -> Result<PathBuf, String> {
    match std::fs::File::open(&path).and_then(|f| f.metadata()) {
        Ok(meta) if meta.is_file() => Ok(path),
        Ok(_) => Err(format!("the world file `{}` is not a file", path.display())),
        Err(e) => Err(format!(
            "cannot read the world file `{}`: {e}",
            path.display()
        )),
    }
}

fn open(input: &Input) -> Result<(Session, Options), String> {
    let session = Session::open(&input.file)
        .map_err(|e| format!("cannot read {}: {e}", input.file.display()))?;
    let options = Options {
        preprocess: PreprocessOptions {
            include_dirs: input.include.clone(),
            defines: input.define.clone(),
        },
        ..Options::default()
    };
    Ok((session, options))
}

fn cost_report(session: &Session, program: &cesc::sema::ir::Program, limits: &LimitArgs) -> String {
    let limits = limits.limits();
    let costs = cesc::cost::analyse(program, &limits);
    let source = &session.sources.file(session.entry).text;
    cesc::cost::render(&costs, source, &session.file_name(), &limits)
}

fn report(session: &Session) {
    if !session.diagnostics.is_empty() {
        eprint!("{}", render(&session.sources, &session.diagnostics));
    }
}

/// Replaces cesc by the program, so stdin, stdout, stderr and the exit status are the program's own.
#[cfg(unix)]
fn exec(binary: &Path, args: &[String]) -> Result<ExitCode, String> {
    use std::os::unix::process::CommandExt;
    let error = std::process::Command::new(binary).args(args).exec();
    Err(format!("cannot run {}: {error}", binary.display()))
}

#[cfg(not(unix))]
fn exec(binary: &Path, args: &[String]) -> Result<ExitCode, String> {
    let status = std::process::Command::new(binary)
        .args(args)
        .status()
        .map_err(|e| format!("cannot run {}: {e}", binary.display()))?;
    Ok(ExitCode::from(status.code().unwrap_or(1) as u8))
}
