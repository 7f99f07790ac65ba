//! Random well-defined C programs (see `randprog`): cesc must match gcc on every seed.

use ces_tests::batch::{build_cesc, run_gcc, Case};
use ces_tests::randprog::generate;
use std::path::PathBuf;

/// Seeds per run; `CES_RANDOM_SEEDS` raises it for a longer hunt.
fn seed_count() -> u64 {
    std::env::var("CES_RANDOM_SEEDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(300)
}

#[test]
fn random_programs_match_gcc() {
    let work = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("random");
    std::fs::create_dir_all(&work).unwrap();
    let cases: Vec<Case> = (0..seed_count())
        .map(|seed| {
            let source = work.join(format!("seed_{seed}.c"));
            std::fs::write(&source, generate(seed)).unwrap();
            Case {
                name: format!("seed_{seed}"),
                source,
            }
        })
        .collect();
    let batch = build_cesc(&cases, &work, &[]).unwrap_or_else(|e| panic!("{e}"));
    let mut failures = batch.rejections();
    for case in &cases {
        if !batch.accepted(case) {
            continue;
        }
        let expected = run_gcc(case, &work, &[]).unwrap_or_else(|e| panic!("{e}"));
        let actual = batch.run(case).unwrap_or_else(|e| panic!("{e}"));
        if expected != actual {
            failures.push(format!(
                "{} ({}): expected {expected:?}\n  got {actual:?}",
                case.name,
                case.source.display()
            ));
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} seeds differ:\n{}",
        failures.len(),
        cases.len(),
        failures.join("\n")
    );
}
