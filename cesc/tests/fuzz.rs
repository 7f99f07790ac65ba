//! The front end and checker must never panic: random bytes, and corpus programs with tokens
//! deleted, duplicated or swapped, only ever produce diagnostics.

use cesc::driver::{Options, Session};
use proptest::prelude::*;
use std::path::Path;

fn compile(name: &str, text: String) {
    let mut session = Session::from_text(name.to_string(), None, text);
    let _ = session.compile(&Options::default());
    // Rendering must not panic either: every span points into its file.
    let _ = cesc::diagnostic::render(&session.sources, &session.diagnostics);
}

fn corpus() -> Vec<String> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/c/run");
    let mut files: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .collect();
    files.sort();
    files
        .iter()
        .filter(|p| p.extension().is_some_and(|x| x == "c"))
        .map(|p| std::fs::read_to_string(p).unwrap())
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn arbitrary_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        compile("fuzz.c", String::from_utf8_lossy(&bytes).into_owned());
        compile("fuzz.ces", String::from_utf8_lossy(&bytes).into_owned());
    }

    #[test]
    fn mutated_programs_never_panic(which in 0usize..1000, edits in proptest::collection::vec((0usize..10_000, 0u8..3), 1..6)) {
        let programs = corpus();
        let text = &programs[which % programs.len()];
        // Mutate at the granularity of whitespace-separated words: close to tokens, and cheap.
        let mut words: Vec<&str> = text.split_inclusive(char::is_whitespace).collect();
        for (at, kind) in edits {
            if words.is_empty() { break; }
            let i = at % words.len();
            match kind {
                0 => { words.remove(i); }
                1 => { let w = words[i]; words.insert(i, w); }
                _ => { let j = (at / 7) % words.len(); words.swap(i, j); }
            }
        }
        compile("mutated.c", words.concat());
    }
}
