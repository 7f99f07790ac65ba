//! The front end and checker must never panic: random bytes, and corpus programs (C and CES)
//! with tokens deleted, duplicated or swapped, only ever produce diagnostics.

use cesc::driver::{Options, Session};
use proptest::prelude::*;
use std::path::Path;

fn compile(name: &str, text: String) {
    let mut session = Session::from_text(name.to_string(), None, text);
    let _ = session.compile(&Options::default());
    // Rendering must not panic either: every span points into its file.
    let _ = cesc::diagnostic::render(&session.sources, &session.diagnostics);
}

/// The C corpus and the CES programs, each with the file name its dialect needs.
fn corpus() -> Vec<(&'static str, String)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let dirs = [
        ("../tests/c/run", "c", "mutated.c"),
        ("../tests/ces/run", "ces", "mutated.ces"),
        ("../programs/paper", "ces", "mutated.ces"),
    ];
    let mut programs = Vec::new();
    for (dir, ext, name) in dirs {
        let mut files: Vec<_> = std::fs::read_dir(root.join(dir))
            .unwrap()
            .flatten()
            .map(|e| e.path())
            .filter(|p| p.extension().is_some_and(|x| x == ext))
            .collect();
        files.sort();
        programs.extend(
            files
                .iter()
                .map(|p| (name, std::fs::read_to_string(p).unwrap())),
        );
    }
    programs
}

proptest! {
    // A fixed seed, so that a CI run repeats the last; `PROPTEST_RNG_SEED` explores others.
    #![proptest_config(ProptestConfig {
        cases: 256,
        rng_seed: if std::env::var_os("PROPTEST_RNG_SEED").is_some() {
            ProptestConfig::default().rng_seed
        } else {
            proptest::test_runner::RngSeed::Fixed(1998)
        },
        ..ProptestConfig::default()
    })]

    #[test]
    fn arbitrary_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        compile("fuzz.c", String::from_utf8_lossy(&bytes).into_owned());
        compile("fuzz.ces", String::from_utf8_lossy(&bytes).into_owned());
    }

    #[test]
    fn mutated_programs_never_panic(which in 0usize..1000, edits in proptest::collection::vec((0usize..10_000, 0u8..3), 1..6)) {
        let programs = corpus();
        let (name, text) = &programs[which % programs.len()];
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
        compile(name, words.concat());
    }
}
