//! Trained parameters outlive the run: learn_xor.ces saves them, xor_from_params.ces (which
//! never trains) computes XOR only with them loaded, the same seed gives the same file, and a
//! corrupt or mismatched file is a clear error.

use ces_tests::batch::{build_cesc, Case, CescBatch};
use std::path::{Path, PathBuf};

fn case(dir: &str, name: &str) -> Case {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    Case {
        name: name.to_string(),
        source: root.join(dir).join(format!("{name}.ces")),
    }
}

fn run(batch: &CescBatch, case: &Case, args: &[String]) -> (String, Option<i32>, String) {
    let (outcome, stderr) = batch
        .run_with_args(case, args)
        .unwrap_or_else(|e| panic!("{e}"));
    (outcome.stdout, outcome.status, stderr)
}

#[test]
fn parameters_are_saved_loaded_and_checked() {
    let train = case("ces/run", "learn_xor");
    let evaluate = case("ces/params", "xor_from_params");
    let other = case("ces/params", "xor_other_shape");
    let work = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("learning_params");
    let batch = build_cesc(
        &[train.clone(), evaluate.clone(), other.clone()],
        &work,
        &[],
    )
    .unwrap_or_else(|e| panic!("{e}"));
    assert!(batch.rejected.is_empty(), "{:?}", batch.rejected);
    let saved = work.join("xor.json");
    let again = work.join("xor_again.json");
    let arg = |name: &str, path: &Path| format!("--ces-{name}={}", path.display());

    let xor = "0 xor 0 = 0\n0 xor 1 = 1\n1 xor 0 = 1\n1 xor 1 = 0\n";
    let trained = run(
        &batch,
        &train,
        &[arg("save-params", &saved), "--ces-seed=5".into()],
    );
    assert_eq!((trained.0.as_str(), trained.1), (xor, Some(0)));
    run(
        &batch,
        &train,
        &[arg("save-params", &again), "--ces-seed=5".into()],
    );
    assert_eq!(
        std::fs::read(&saved).unwrap(),
        std::fs::read(&again).unwrap(),
        "the same seed gives the same parameters"
    );

    let untrained = run(&batch, &evaluate, &[]);
    assert_ne!(
        untrained.0, xor,
        "an untrained network does not compute XOR"
    );
    let loaded = run(&batch, &evaluate, &[arg("load-params", &saved)]);
    assert_eq!(
        (loaded.0.as_str(), loaded.1),
        (xor, Some(0)),
        "{}",
        loaded.2
    );

    let corrupt = work.join("corrupt.json");
    std::fs::write(
        &corrupt,
        "{\"format\": \"ces-params\", \"version\": 1, \"approx",
    )
    .unwrap();
    let failed = run(&batch, &evaluate, &[arg("load-params", &corrupt)]);
    assert_eq!(failed.1, Some(70));
    assert!(
        failed.2.contains("not a valid parameter file"),
        "{}",
        failed.2
    );

    let mismatched = run(&batch, &other, &[arg("load-params", &saved)]);
    assert_eq!(mismatched.1, Some(70));
    assert!(
        mismatched
            .2
            .starts_with("xor_other_shape.ces:6: runtime error"),
        "{}",
        mismatched.2
    );
}
