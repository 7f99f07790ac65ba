//! The Rust that cesc generates is a user interface: each program in tests/codegen, and each
//! sample program under programs/, is compiled and its Rust kept as a snapshot, so every change
//! to the output is seen in review (`cargo insta review`, or `INSTA_UPDATE=always`, after a
//! deliberate change).

use cesc::codegen::Form;
use cesc::diagnostic::render;
use cesc::driver::{Options, Session};
use std::path::Path;

fn compile_to_rust(path: &Path) -> String {
    compile_as(path, Form::Program)
}

fn compile_as(path: &Path, form: Form) -> String {
    let text = std::fs::read_to_string(path).unwrap();
    let name = path.file_name().unwrap().to_string_lossy().into_owned();
    let mut session = Session::from_text(name.clone(), Some(path), text);
    let mut options = Options::default();
    options.codegen.form = form;
    session.compile(&options).unwrap_or_else(|| {
        panic!(
            "{name} did not compile:\n{}",
            render(&session.sources, &session.diagnostics)
        )
    })
}

#[test]
fn generated_rust() {
    insta::glob!("codegen", "*.{c,ces}", |path| {
        insta::assert_snapshot!(compile_to_rust(path));
    });
}

/// The paper's robot programs among them.
#[test]
fn generated_rust_of_the_sample_programs() {
    insta::glob!("../../programs", "*.ces", |path| {
        insta::assert_snapshot!(compile_to_rust(path));
    });
}

/// The module form that `cesc::build` writes for an application to include.
#[test]
fn generated_module_of_the_embedded_program() {
    insta::glob!("../../programs/embed/src", "*.ces", |path| {
        insta::assert_snapshot!(compile_as(path, Form::Module));
    });
}
