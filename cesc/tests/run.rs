//! `cesc run` refuses what it cannot start, before it builds anything.

use std::path::Path;
use std::process::Command;

/// `cesc run ARGS` with a runtime directory that does not exist, so that any build fails
/// loudly (its message names the runtime): the exit code and stderr.
fn run_without_runtime(args: &[&Path], dir: &Path) -> (Option<i32>, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_cesc"))
        .arg("run")
        .args(args)
        .env("CES_RUNTIME_DIR", dir.join("no-runtime"))
        .output()
        .expect("cesc runs");
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn a_file_without_main_is_a_located_error_not_a_failed_build() {
    let dir = std::env::temp_dir().join(format!("cesc-run-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (name, text) in [
        ("empty.ces", ""),
        (
            "functions.ces",
            "probfloat f(probfloat x) { return x + 1.0; }\n",
        ),
        ("misspelt.c", "int mian(void) { return 0; }\n"),
    ] {
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        let (code, stderr) = run_without_runtime(&[&path], &dir);
        assert_eq!(code, Some(1), "{name}: {stderr}");
        assert!(
            stderr.contains(&format!(
                "error[E0231]: `{name}` defines no `main` function"
            )),
            "{name}: {stderr}"
        );
        assert!(stderr.contains(&format!("{name}:1:1")), "{name}: {stderr}");
        assert!(
            !stderr.contains("runtime"),
            "{name} tried to build: {stderr}"
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_world_that_cannot_be_read_is_an_error_before_the_build() {
    let dir = std::env::temp_dir().join(format!("cesc-run-world-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let program = dir.join("hello.ces");
    // No HAL call: the world would never be read, so only cesc's own check can catch it.
    std::fs::write(&program, "int main(void) { return 0; }\n").unwrap();
    let missing = dir.join("no-such-world.toml");
    for (world, expected) in [
        (&missing, "cannot read the world file"),
        (&dir, "is not a file"),
    ] {
        let (code, stderr) = run_without_runtime(&[&program, Path::new("--world"), world], &dir);
        assert_eq!(code, Some(1), "{stderr}");
        assert!(stderr.contains(expected), "{stderr}");
        assert!(
            stderr.contains(&world.display().to_string()),
            "names the world: {stderr}"
        );
        assert!(!stderr.contains("runtime"), "tried to build: {stderr}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
