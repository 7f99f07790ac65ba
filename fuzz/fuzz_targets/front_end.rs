//! Any bytes, read as a `.c` and as a `.ces` file, must come out of the front end (preprocess,
//! parse, check) as a program or as diagnostics that render; libFuzzer reports a panic as a crash.

#![no_main]

use cesc::driver::{with_deep_stack, Options, Session};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|bytes: &[u8]| {
    let text = String::from_utf8_lossy(bytes);
    for name in ["fuzz.c", "fuzz.ces"] {
        let mut session = Session::from_text(name.to_string(), None, text.to_string());
        // The CLI runs the recursive stages on a deep stack too, so nesting depth alone is no bug.
        with_deep_stack(|| session.check(&Options::default()));
        let _ = cesc::diagnostic::render(&session.sources, &session.diagnostics);
    }
});
