//! Front-end throughput, in source lines per second: cesc's preprocess + parse + check run
//! in-process through the driver, beside `gcc -fsyntax-only` on the same file. gcc is a spawned
//! process, so its start-up cost is measured on its own too, for a start-up-corrected figure
//! (docs/benchmarks.md has the figures and how to read them).

use ces_tests::randprog::{generate_with, Config};
use cesc::driver::{Options, Session};
use criterion::{criterion_group, criterion_main, BatchSize, Criterion, Throughput};
use std::path::Path;
use std::process::Command;

/// A fixed seed and a configuration with many functions and phases give one deterministic,
/// well-defined program of over 10,000 lines in the style of the random differential tests.
fn large_program() -> String {
    let config = Config {
        max_funcs: 600,
        phases: 400,
        work_budget: u64::MAX,
        ..Config::default()
    };
    generate_with(7, &config)
}

fn gcc_syntax_only(file: &Path) {
    let status = Command::new("gcc")
        .args(["-std=c99", "-fsyntax-only"])
        .arg(file)
        .status()
        .expect("gcc runs");
    assert!(status.success(), "gcc rejected {}", file.display());
}

fn front_end(c: &mut Criterion) {
    let text = large_program();
    let lines = text.lines().count() as u64;
    assert!(lines >= 10_000, "the program has only {lines} lines");
    eprintln!("the program has {lines} lines, {} bytes", text.len());
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("check_throughput");
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("large.c");
    std::fs::write(&file, &text).unwrap();
    let options = Options::default();
    let session = || Session::from_text("large.c".to_string(), None, text.clone());
    {
        // A program the checker rejects would time the error path instead.
        let mut checked = session();
        assert!(checked.check(&options).is_some(), "cesc rejected it");
    }

    let mut group = c.benchmark_group("front_end");
    group.throughput(Throughput::Elements(lines));
    group.sample_size(20);
    // The stages are cumulative (the driver's `parse` preprocesses first), so the differences
    // between these three tell which stage dominates.
    group.bench_function("cesc preprocess", |b| {
        b.iter_batched(
            session,
            |mut s| s.preprocess(&options).expect("preprocesses"),
            BatchSize::LargeInput,
        )
    });
    group.bench_function("cesc preprocess+parse", |b| {
        b.iter_batched(
            session,
            |mut s| s.parse(&options).expect("parses"),
            BatchSize::LargeInput,
        )
    });
    group.bench_function("cesc preprocess+parse+check", |b| {
        b.iter_batched(
            session,
            |mut s| s.check(&options).expect("checks"),
            BatchSize::LargeInput,
        )
    });
    group.bench_function("gcc -fsyntax-only", |b| b.iter(|| gcc_syntax_only(&file)));
    group.finish();

    // What gcc costs before it reads a line of the program: starting the process, and
    // additionally reading glibc's <stdio.h> (cesc's built-in header is much smaller).
    let empty = dir.join("empty.c");
    std::fs::write(&empty, "").unwrap();
    let stdio = dir.join("stdio_only.c");
    std::fs::write(&stdio, "#include <stdio.h>\n").unwrap();
    let mut group = c.benchmark_group("gcc_startup");
    group.sample_size(20);
    group.bench_function("empty file", |b| b.iter(|| gcc_syntax_only(&empty)));
    group.bench_function("stdio.h only", |b| b.iter(|| gcc_syntax_only(&stdio)));
    group.finish();
}

criterion_group!(benches, front_end);
criterion_main!(benches);
