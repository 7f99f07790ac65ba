//! `cesc run` refuses what it cannot start, before it builds anything.

use std::process::Command;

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
        let out = Command::new(env!("CARGO_BIN_EXE_cesc"))
            .arg("run")
            .arg(&path)
            // A build would need the runtime: pointing at none makes one fail loudly.
            .env("CES_RUNTIME_DIR", dir.join("no-runtime"))
            .output()
            .expect("cesc runs");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{name}: {stderr}");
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
