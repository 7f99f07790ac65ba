//! Every erroneous program in tests/c/diagnostics must be rejected with errors that point at it,
//! every one in tests/c/warnings compiled with warnings, every one in tests/c/clean compiled
//! without a diagnostic; the rendered diagnostics are snapshots (`cargo insta review` after a
//! deliberate change).

use cesc::diagnostic::render;
use cesc::driver::{Options, Session};
use std::path::Path;

/// The file's name and a session holding its text.
fn session_of(path: &Path) -> (String, Session) {
    let text = std::fs::read_to_string(path).unwrap();
    let name = path.file_name().unwrap().to_string_lossy().into_owned();
    let session = Session::from_text(name.clone(), Some(path), text);
    (name, session)
}

#[test]
fn erroneous_programs_are_rejected_with_located_errors() {
    insta::glob!("../../tests/c/diagnostics", "*.{c,ces}", |path| {
        let (name, mut session) = session_of(path);
        let compiled = session.compile(&Options::default());
        assert!(compiled.is_none(), "{name} compiled without errors");
        let first = session
            .diagnostics
            .iter()
            .find(|d| d.is_error())
            .expect("an error");
        assert!(first.primary.span.end >= first.primary.span.start);
        insta::assert_snapshot!(render(&session.sources, &session.diagnostics));
    });
}

#[test]
fn warned_programs_compile_with_located_warnings() {
    insta::glob!("../../tests/c/warnings", "*.{c,ces}", |path| {
        let (name, mut session) = session_of(path);
        assert!(
            session.compile(&Options::default()).is_some(),
            "{name} did not compile:\n{}",
            render(&session.sources, &session.diagnostics)
        );
        assert!(
            !session.diagnostics.is_empty(),
            "{name} compiled without warnings"
        );
        insta::assert_snapshot!(render(&session.sources, &session.diagnostics));
    });
}

#[test]
fn clean_programs_compile_without_diagnostics() {
    insta::glob!("../../tests/c/clean", "*.{c,ces}", |path| {
        let (name, mut session) = session_of(path);
        let compiled = session.compile(&Options::default()).is_some();
        assert!(
            compiled && session.diagnostics.is_empty(),
            "{name}:\n{}",
            render(&session.sources, &session.diagnostics)
        );
    });
}
