//! Every program in tests/c/run is compiled by gcc and by cesc; stdout and exit status must match.

use ces_tests::batch::{build_cesc, run_gcc, Case};
use std::path::{Path, PathBuf};

#[test]
fn corpus_matches_gcc() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("c/run");
    let mut cases: Vec<Case> = std::fs::read_dir(&root)
        .expect("tests/c/run exists")
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "c"))
        .map(|source| Case {
            name: format!("p{}", source.file_stem().unwrap().to_string_lossy()),
            source,
        })
        .collect();
    cases.sort_by(|a, b| a.name.cmp(&b.name));
    assert!(cases.len() >= 60, "the corpus has {} programs", cases.len());
    let work = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("corpus");
    let includes = [root.clone()];
    let batch = build_cesc(&cases, &work, &includes).unwrap_or_else(|e| panic!("{e}"));
    let mut failures = batch.rejections();
    for case in &cases {
        if !batch.accepted(case) {
            continue;
        }
        let expected = run_gcc(case, &work, &includes).unwrap_or_else(|e| panic!("{e}"));
        let actual = batch.run(case).unwrap_or_else(|e| panic!("{e}"));
        if expected != actual {
            failures.push(format!(
                "{}: expected {expected:?}\n  got {actual:?}",
                case.name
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
