//! Random CES programs over small distributions (see `randprob`): what cesc's program prints must
//! be what exhaustive enumeration of the paper's semantics gives, on every seed.

use ces_tests::batch::{build_cesc, Case};
use ces_tests::randprob::generate;
use std::path::PathBuf;

/// Seeds per run; `CES_RANDOM_SEEDS` raises it for a longer hunt.
fn seed_count() -> u64 {
    std::env::var("CES_RANDOM_SEEDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(150)
}

#[test]
fn random_prob_programs_match_enumeration() {
    let work = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("random_prob");
    std::fs::create_dir_all(&work).unwrap();
    let mut expected = Vec::new();
    let cases: Vec<Case> = (0..seed_count())
        .map(|seed| {
            let program = generate(seed);
            let source = work.join(format!("prob_{seed}.ces"));
            std::fs::write(&source, &program.source).unwrap();
            expected.push(program.expected);
            Case {
                name: format!("prob_{seed}"),
                source,
            }
        })
        .collect();
    let batch = build_cesc(&cases, &work, &[]).unwrap_or_else(|e| panic!("{e}"));
    let mut failures = batch.rejections();
    for (case, expected) in cases.iter().zip(&expected) {
        if !batch.accepted(case) {
            continue;
        }
        let actual = batch.run(case).unwrap_or_else(|e| panic!("{e}"));
        if actual.stdout != *expected || actual.status != Some(0) {
            failures.push(format!(
                "{} ({}): expected {expected:?}\n  got {actual:?}",
                case.name,
                case.source.display()
            ));
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} programs differ:\n{}",
        failures.len(),
        cases.len(),
        failures.join("\n")
    );
}
