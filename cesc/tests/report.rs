//! `cesc report` and `cesc build --report` on a real program: the table, the flags and the
//! exit statuses.

use std::process::{Command, Output};

const PROGRAM: &str = "../programs/embed/src/wall_keeper.ces";

fn cesc(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cesc"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("cesc runs")
}

fn row<'a>(stdout: &'a str, line: &str) -> Vec<&'a str> {
    stdout
        .lines()
        .map(|l| l.split_whitespace().collect::<Vec<_>>())
        .find(|words| {
            words
                .iter()
                .position(|w| *w == line)
                .is_some_and(|i| i <= 1)
        })
        .unwrap_or_else(|| panic!("no row for line {line} in\n{stdout}"))
}

#[test]
fn report_lists_each_probabilistic_statement_and_flags_the_expensive_ones() {
    let out = cesc(&["report", PROGRAM, "--max-combinations", "100"]);
    assert!(out.status.success());
    let stdout = String::from_utf8(out.stdout).unwrap();
    // `prob_dist_resolution = 100;` applies: two 100-cell densities meet in `#`.
    assert_eq!(
        row(&stdout, "14"),
        ["!", "14", "200", "1.6", "KiB", "100", "wall", "=", "a", "#", "b;"]
    );
    assert_eq!(row(&stdout, "12")[..3], ["12", "0", "1.6"]);
    assert!(
        stdout.contains("1 of 4 statements flagged: wall_keeper.ces:14"),
        "{stdout}"
    );

    let relaxed = cesc(&["report", PROGRAM]);
    let stdout = String::from_utf8(relaxed.stdout).unwrap();
    assert!(stdout.contains("0 of 4 statements flagged\n"), "{stdout}");
}

#[test]
fn build_report_goes_to_stderr_beside_the_rust() {
    let out = cesc(&["build", "--report", PROGRAM]);
    assert!(out.status.success());
    let (stdout, stderr) = (
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    );
    assert!(
        stdout.contains("pub fn fuse(first: f64, second: f64) -> f64"),
        "{stdout}"
    );
    assert!(stderr.starts_with("cost of wall_keeper.ces"), "{stderr}");
}

#[test]
fn a_program_with_errors_gets_diagnostics_and_no_report() {
    let dir = std::env::temp_dir().join(format!("cesc-report-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.ces");
    std::fs::write(&bad, "int main(void) { probint x = y; return 0; }\n").unwrap();
    let out = cesc(&["report", bad.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    assert!(out.stdout.is_empty());
    assert!(String::from_utf8_lossy(&out.stderr).contains("bad.ces:1:30"));
}
