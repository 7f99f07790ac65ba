//! `cesc explain`: the table of explanations covers exactly the diagnostic codes the compiler
//! uses, and every example program really produces its code.

use cesc::diagnostic::render;
use cesc::driver::{Options, Session};
use cesc::explain::{codes, explain};
use std::collections::BTreeSet;
use std::path::Path;

/// Every `"E0xxx"` / `"W0xxx"` string literal in the Rust files under `dir`, except explain.rs.
fn codes_in_source(dir: &Path, found: &mut BTreeSet<String>) {
    for entry in std::fs::read_dir(dir).expect("cesc/src is readable") {
        let path = entry.expect("a directory entry").path();
        if path.is_dir() {
            codes_in_source(&path, found);
            continue;
        }
        if path.extension().is_none_or(|e| e != "rs") || path.ends_with("src/explain.rs") {
            continue;
        }
        let text = std::fs::read_to_string(&path).expect("a source file is readable");
        let bytes = text.as_bytes();
        // `"`, `E` or `W`, `0`, three digits, `"`.
        for window in bytes.windows(7) {
            if window[0] == b'"'
                && matches!(window[1], b'E' | b'W')
                && window[2] == b'0'
                && window[3..6].iter().all(u8::is_ascii_digit)
                && window[6] == b'"'
            {
                found.insert(String::from_utf8_lossy(&window[1..6]).into_owned());
            }
        }
    }
}

#[test]
fn every_code_in_the_source_is_explained_and_no_explanation_is_stale() {
    let mut used = BTreeSet::new();
    codes_in_source(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("src"),
        &mut used,
    );
    assert!(used.len() > 50, "the scan found only {used:?}");
    let explained: BTreeSet<String> = codes().map(|e| e.code.to_string()).collect();
    let missing: Vec<_> = used.difference(&explained).collect();
    let stale: Vec<_> = explained.difference(&used).collect();
    assert!(
        missing.is_empty(),
        "codes without an explanation: {missing:?}"
    );
    assert!(stale.is_empty(), "explanations of unused codes: {stale:?}");
    assert_eq!(
        explained.len(),
        codes().count(),
        "a code is explained twice"
    );
}

#[test]
fn explanations_are_complete_and_looked_up_case_insensitively() {
    let mut previous = "";
    for e in codes() {
        assert!(e.code > previous, "{} is out of order", e.code);
        previous = e.code;
        assert!(!e.title.is_empty() && !e.title.ends_with('.'), "{}", e.code);
        assert!(e.text.len() > 80, "{} needs a real explanation", e.code);
        match (&e.example, e.no_example) {
            (Some(_), None) => {}
            (None, Some(reason)) => assert!(!reason.trim().is_empty(), "{}", e.code),
            _ => panic!("{} needs exactly one of an example and a reason", e.code),
        }
        let lower = e.code.to_ascii_lowercase();
        assert_eq!(explain(&lower).map(|x| x.code), Some(e.code));
        assert_eq!(explain(e.code).map(|x| x.code), Some(e.code));
    }
    assert!(explain("E9999").is_none());
    assert!(explain("").is_none());
}

#[test]
fn every_example_produces_its_code() {
    let mut failures = Vec::new();
    for e in codes() {
        let Some(example) = &e.example else { continue };
        let mut session = Session::from_text(
            example.file_name.to_string(),
            None,
            example.source.to_string(),
        );
        let compiled = session.compile(&Options::default()).is_some();
        let produced: Vec<&str> = session.diagnostics.iter().map(|d| d.code).collect();
        // Only that code: an example shows one mistake.
        let has_code = !produced.is_empty() && produced.iter().all(|c| *c == e.code);
        let ok = if e.code.starts_with('W') {
            compiled && has_code
        } else {
            !compiled && has_code
        };
        if !ok {
            failures.push(format!(
                "{} ({}): compiled={compiled}, produced {produced:?}\n{}",
                e.code,
                example.file_name,
                render(&session.sources, &session.diagnostics)
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn the_explain_subcommand_prints_explanations_and_rejects_unknown_codes() {
    let cesc = |args: &[&str]| {
        std::process::Command::new(env!("CARGO_BIN_EXE_cesc"))
            .args(args)
            .output()
            .expect("cesc runs")
    };
    let shown = cesc(&["explain", "e0321"]);
    assert!(shown.status.success());
    let text = String::from_utf8_lossy(&shown.stdout);
    let e = explain("E0321").unwrap();
    assert!(
        text.starts_with(&format!("error[E0321]: {}\n", e.title)),
        "{text}"
    );
    assert!(text.contains("Example (e0321.c):"), "{text}");
    assert!(text.contains("    return add(1);"), "{text}");

    let unknown = cesc(&["explain", "E9999"]);
    assert_eq!(unknown.status.code(), Some(1));
    let message = String::from_utf8_lossy(&unknown.stderr);
    assert!(message.contains("E9999") && message.contains("cesc explain --list"));

    let listed = cesc(&["explain", "--list"]);
    assert!(listed.status.success());
    let listing = String::from_utf8_lossy(&listed.stdout);
    assert_eq!(listing.lines().count(), codes().count());
    for e in codes() {
        assert!(listing.contains(&format!("{}  {}\n", e.code, e.title)));
    }
}
