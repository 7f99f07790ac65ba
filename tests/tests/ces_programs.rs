//! CES programs with known output: the paper's Section 2 examples under programs/paper, the
//! cases under tests/ces/run and the tutorial's steps under docs/tutorial. Each `NAME.ces` has `NAME.expected`, its exact stdout; a
//! `NAME.stderr` beside it means the program must stop with a runtime fault (exit status 70)
//! whose message is that file's content.

use ces_tests::batch::{build_cesc, Case};
use std::path::{Path, PathBuf};

fn cases_in(dir: &Path, prefix: &str) -> Vec<Case> {
    let mut cases: Vec<Case> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "ces"))
        .map(|source| Case {
            name: format!("{prefix}_{}", source.file_stem().unwrap().to_string_lossy()),
            source,
        })
        .collect();
    cases.sort_by(|a, b| a.name.cmp(&b.name));
    cases
}

#[test]
fn ces_programs_print_what_they_should() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut cases = cases_in(&root.join("../programs/paper"), "paper");
    assert!(
        cases.len() >= 10,
        "programs/paper has {} programs",
        cases.len()
    );
    cases.extend(cases_in(&root.join("ces/run"), "run"));
    cases.extend(cases_in(&root.join("../docs/tutorial"), "tutorial"));
    let work = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("ces_programs");
    let batch = build_cesc(&cases, &work, &[]).unwrap_or_else(|e| panic!("{e}"));
    let mut failures = batch.rejections();
    for case in &cases {
        if !batch.accepted(case) {
            continue;
        }
        let expected_stdout = std::fs::read_to_string(case.source.with_extension("expected"))
            .unwrap_or_else(|e| panic!("{}: no .expected file: {e}", case.source.display()));
        let expected_stderr = std::fs::read_to_string(case.source.with_extension("stderr")).ok();
        let expected_status = if expected_stderr.is_some() { 70 } else { 0 };
        let (outcome, stderr) = batch
            .run_with_stderr(case)
            .unwrap_or_else(|e| panic!("{e}"));
        let stderr_ok = expected_stderr.as_ref().is_none_or(|e| *e == stderr);
        if outcome.stdout != expected_stdout
            || outcome.status != Some(expected_status)
            || !stderr_ok
        {
            failures.push(format!(
                "{}:\n  expected stdout {expected_stdout:?}, status {expected_status}, stderr {expected_stderr:?}\n  got      stdout {:?}, status {:?}, stderr {stderr:?}",
                case.name, outcome.stdout, outcome.status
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

/// docs/tutorial.md shows each step's program and output as they are in docs/tutorial/, so
/// that what the reader copies is what the test suite runs.
#[test]
fn tutorial_shows_the_steps_it_runs() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs");
    let doc = std::fs::read_to_string(root.join("tutorial.md")).unwrap();
    let blocks = |fence: &str| -> Vec<String> {
        doc.split(fence)
            .skip(1)
            .map(|rest| rest.split("```").next().unwrap_or_default().to_string())
            .collect()
    };
    let (programs, outputs) = (blocks("```c\n"), blocks("```text\n"));
    let steps = cases_in(&root.join("tutorial"), "tutorial");
    assert!(steps.len() >= 6, "{} tutorial steps", steps.len());
    assert_eq!(programs.len(), steps.len(), "one program block per step");
    for ((step, program), output) in steps.iter().zip(&programs).zip(&outputs) {
        let source = std::fs::read_to_string(&step.source).unwrap();
        assert_eq!(
            *program, source,
            "{}: the page differs from the file",
            step.name
        );
        let expected = std::fs::read_to_string(step.source.with_extension("expected")).unwrap();
        assert_eq!(
            *output, expected,
            "{}: the page shows other output",
            step.name
        );
    }
}
