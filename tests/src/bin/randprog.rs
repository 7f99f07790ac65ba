//! `randprog SEED` prints the random C program for SEED.
//!
//! `randprog --check FROM TO [--jobs N] [--keep]` generates the programs for
//! seeds FROM..TO (TO exclusive), compiles each with gcc at `-O0` with
//! ASan/UBSan and at `-O2`, runs both with a 1 s limit and reports every seed
//! where gcc fails or warns, a sanitizer fires, a run times out, or the two
//! builds disagree on output or exit status.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode, Stdio};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

use ces_tests::randprog::generate;

const TIMEOUT: Duration = Duration::from_secs(1);
const O0_FLAGS: &[&str] = &[
    "-std=c99",
    "-O0",
    "-fsanitize=undefined,address",
    "-fno-sanitize-recover=all",
    "-Wall",
];
const O2_FLAGS: &[&str] = &["-std=c99", "-O2"];

fn usage() -> ExitCode {
    eprintln!("usage: randprog SEED\n       randprog --check FROM TO [--jobs N] [--keep]");
    ExitCode::from(2)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.as_slice() {
        [seed] => match seed.parse::<u64>() {
            Ok(seed) => {
                print!("{}", generate(seed));
                ExitCode::SUCCESS
            }
            Err(_) => usage(),
        },
        [flag, from, to, rest @ ..] if flag == "--check" => {
            let (Ok(from), Ok(to)) = (from.parse::<u64>(), to.parse::<u64>()) else {
                return usage();
            };
            let mut jobs = 1;
            let mut keep = false;
            let mut rest = rest.iter();
            while let Some(a) = rest.next() {
                match a.as_str() {
                    "--keep" => keep = true,
                    "--jobs" | "-j" => match rest.next().and_then(|n| n.parse().ok()) {
                        Some(n) if n > 0 => jobs = n,
                        _ => return usage(),
                    },
                    _ => return usage(),
                }
            }
            check(from, to, jobs, keep)
        }
        _ => usage(),
    }
}

struct Run {
    stdout: String,
    stderr: String,
    status: Option<i32>,
    timed_out: bool,
    elapsed: Duration,
}

fn run(exe: &Path) -> std::io::Result<Run> {
    let start = Instant::now();
    let mut child = Command::new(exe)
        .env("ASAN_OPTIONS", "detect_leaks=0")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()?;
    let mut timed_out = false;
    while child.try_wait()?.is_none() {
        if start.elapsed() > TIMEOUT {
            timed_out = true;
            let _ = child.kill();
            break;
        }
        std::thread::sleep(Duration::from_millis(2));
    }
    let out = child.wait_with_output()?;
    Ok(Run {
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
        status: out.status.code(),
        timed_out,
        elapsed: start.elapsed(),
    })
}

fn compile(src: &Path, exe: &Path, flags: &[&str]) -> Result<(), String> {
    let out = Command::new("gcc")
        .args(flags)
        .arg(src)
        .arg("-o")
        .arg(exe)
        .output()
        .map_err(|e| format!("cannot run gcc: {e}"))?;
    let stderr = String::from_utf8_lossy(&out.stderr);
    if !out.status.success() {
        Err(format!("gcc {} failed:\n{stderr}", flags.join(" ")))
    } else if !stderr.trim().is_empty() {
        Err(format!("gcc {} warned:\n{stderr}", flags.join(" ")))
    } else {
        Ok(())
    }
}

struct Outcome {
    lines: usize,
    text_hash: u64,
    output: String,
    elapsed: Duration,
}

fn fnv(s: &str) -> u64 {
    s.bytes().fold(0xCBF2_9CE4_8422_2325, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01B3)
    })
}

fn check_seed(dir: &Path, seed: u64, keep: bool) -> Result<Outcome, String> {
    let text = generate(seed);
    let src = dir.join(format!("seed{seed}.c"));
    let exe0 = dir.join(format!("seed{seed}-O0"));
    let exe2 = dir.join(format!("seed{seed}-O2"));
    std::fs::write(&src, &text).map_err(|e| format!("write {}: {e}", src.display()))?;
    let result = (|| {
        compile(&src, &exe0, O0_FLAGS)?;
        compile(&src, &exe2, O2_FLAGS)?;
        let r0 = run(&exe0).map_err(|e| format!("run -O0: {e}"))?;
        let r2 = run(&exe2).map_err(|e| format!("run -O2: {e}"))?;
        for (name, r) in [("-O0", &r0), ("-O2", &r2)] {
            if r.timed_out {
                return Err(format!("{name} run exceeded {TIMEOUT:?}"));
            }
            if !r.stderr.is_empty() {
                return Err(format!("{name} run wrote to stderr:\n{}", r.stderr));
            }
            if r.status.is_none() {
                return Err(format!("{name} run was killed by a signal"));
            }
        }
        if r0.stdout != r2.stdout || r0.status != r2.status {
            return Err(format!(
                "-O0 and -O2 disagree:\n--- -O0 (exit {:?})\n{}--- -O2 (exit {:?})\n{}",
                r0.status, r0.stdout, r2.status, r2.stdout
            ));
        }
        Ok(Outcome {
            lines: text.lines().count(),
            text_hash: fnv(&text),
            output: format!("{}exit {:?}\n", r0.stdout, r0.status),
            elapsed: r0.elapsed.max(r2.elapsed),
        })
    })();
    if !keep {
        for p in [&exe0, &exe2] {
            let _ = std::fs::remove_file(p);
        }
        if result.is_ok() {
            let _ = std::fs::remove_file(&src);
        }
    }
    result
}

fn check(from: u64, to: u64, jobs: usize, keep: bool) -> ExitCode {
    let dir: PathBuf = std::env::temp_dir().join(format!("randprog-check-{}", std::process::id()));
    if let Err(e) = std::fs::create_dir_all(&dir) {
        eprintln!("cannot create {}: {e}", dir.display());
        return ExitCode::FAILURE;
    }
    let start = Instant::now();
    let next = AtomicU64::new(from);
    let results: Mutex<Vec<(u64, Result<Outcome, String>)>> = Mutex::new(Vec::new());
    std::thread::scope(|s| {
        for _ in 0..jobs {
            s.spawn(|| loop {
                let seed = next.fetch_add(1, Ordering::Relaxed);
                if seed >= to {
                    break;
                }
                let r = check_seed(&dir, seed, keep);
                if let Err(msg) = &r {
                    eprintln!("FAIL seed {seed}: {msg}");
                }
                results.lock().unwrap().push((seed, r));
            });
        }
    });
    let mut results = results.into_inner().unwrap();
    results.sort_by_key(|(seed, _)| *seed);
    let failures: Vec<u64> = results
        .iter()
        .filter(|(_, r)| r.is_err())
        .map(|(s, _)| *s)
        .collect();
    let ok: Vec<&Outcome> = results
        .iter()
        .filter_map(|(_, r)| r.as_ref().ok())
        .collect();
    println!(
        "checked seeds {from}..{to}: {} ok, {} failed, in {:.1?} ({jobs} job(s))",
        ok.len(),
        failures.len(),
        start.elapsed()
    );
    if !ok.is_empty() {
        let texts: BTreeSet<u64> = ok.iter().map(|o| o.text_hash).collect();
        let outputs: BTreeSet<&str> = ok.iter().map(|o| o.output.as_str()).collect();
        let exits: BTreeSet<&str> = ok.iter().filter_map(|o| o.output.lines().last()).collect();
        let lines: Vec<usize> = ok.iter().map(|o| o.lines).collect();
        println!(
            "distinct programs: {}, distinct outputs: {}, distinct exit statuses: {}",
            texts.len(),
            outputs.len(),
            exits.len()
        );
        println!(
            "program lines: min {}, mean {}, max {}",
            lines.iter().min().unwrap(),
            lines.iter().sum::<usize>() / lines.len(),
            lines.iter().max().unwrap(),
        );
        let slowest = results
            .iter()
            .filter_map(|(seed, r)| r.as_ref().ok().map(|o| (o.elapsed, *seed)))
            .max();
        if let Some((t, seed)) = slowest {
            println!("slowest run: {t:.1?} (seed {seed}, including sanitizer start-up)");
        }
    }
    if failures.is_empty() {
        if !keep {
            let _ = std::fs::remove_dir(&dir);
        }
        ExitCode::SUCCESS
    } else {
        println!(
            "failing seeds: {failures:?} (sources kept in {})",
            dir.display()
        );
        ExitCode::FAILURE
    }
}
