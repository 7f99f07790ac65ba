//! End-to-end checks of the entry helpers and stdout buffering. The helpers end the process,
//! so each scenario runs in a child: this test binary re-executed with `CES_RUNTIME_CHILD`
//! naming the scenario, which the `child` test then runs instead of returning.

use std::io::{Read, Write};
use std::process::{Command, Output, Stdio};

use ces_runtime::libc::{self, Arg};
use ces_runtime::{run_main, run_main_with_args};

const SCENARIO: &str = "CES_RUNTIME_CHILD";
const LINES: i32 = 20_000;

fn many_lines() -> i32 {
    for i in 0..LINES {
        libc::printf(c"line %d\n".as_ptr(), &[i.into()]);
    }
    3
}

fn print_args(argc: i32, argv: *mut *mut i8) -> i32 {
    for i in 0..=argc as usize {
        // SAFETY: run_main_with_args provides argc + 1 valid entries.
        let arg = unsafe { *argv.add(i) };
        if arg.is_null() {
            libc::puts(c"<null>".as_ptr());
        } else {
            libc::printf(c"[%s]\n".as_ptr(), &[Arg::from(arg)]);
        }
    }
    0
}

fn exits_early() -> i32 {
    libc::printf(c"before exit".as_ptr(), &[]);
    libc::exit(5)
}

fn panics() -> i32 {
    libc::printf(c"before panic\n".as_ptr(), &[]);
    panic!("deliberate");
}

/// Writes until stdout (a closed pipe) reports an error; 7 means printf returned EOF.
fn closed_pipe() -> i32 {
    for _ in 0..100_000 {
        if libc::printf(c"%s\n".as_ptr(), &[c"some filler text".as_ptr().into()]) == libc::EOF {
            return 7;
        }
    }
    0
}

/// Echoes stdin in `fgets` chunks of at most 7 bytes, then checks `getchar` at end of file.
fn echo_stdin() -> i32 {
    let mut buf = [0i8; 8];
    while !libc::fgets(buf.as_mut_ptr(), 8, libc::stdin()).is_null() {
        libc::printf(c"[%s]".as_ptr(), &[buf.as_ptr().into()]);
    }
    libc::printf(c"|%d".as_ptr(), &[libc::getchar().into()]);
    0
}

/// The child side: runs the scenario named by the environment, if any.
#[test]
fn child() {
    match std::env::var(SCENARIO).as_deref() {
        Ok("many_lines") => run_main(many_lines),
        Ok("args") => run_main_with_args(print_args),
        Ok("exit") => run_main(exits_early),
        Ok("panic") => run_main(panics),
        Ok("closed_pipe") => run_main(closed_pipe),
        Ok("stdin") => run_main(echo_stdin),
        _ => {}
    }
}

fn child_command(scenario: &str) -> Command {
    let mut cmd = Command::new(std::env::current_exe().unwrap());
    cmd.args(["--exact", "child", "--nocapture", "--test-threads=1"])
        .env(SCENARIO, scenario);
    cmd
}

fn run_child(scenario: &str) -> Output {
    child_command(scenario).output().unwrap()
}

/// The end of the test harness's own output in a child.
const MARKER: &str = "test child ... ";

/// The child's output after the test harness's own text.
fn program_output(output: &Output) -> String {
    let text = String::from_utf8(output.stdout.clone()).unwrap();
    let start = text.find(MARKER).expect("harness header") + MARKER.len();
    text[start..].to_string()
}

#[test]
fn run_main_flushes_all_output_and_returns_status() {
    let output = run_child("many_lines");
    assert_eq!(output.status.code(), Some(3));
    let expected: String = (0..LINES).map(|i| format!("line {i}\n")).collect();
    // Not assert_eq: a mismatch would print megabytes.
    assert!(
        program_output(&output) == expected,
        "stdout lost or reordered lines"
    );
}

#[test]
fn run_main_with_args_builds_c_argv() {
    let output = run_child("args");
    assert_eq!(output.status.code(), Some(0));
    let lines: Vec<String> = program_output(&output).lines().map(String::from).collect();
    let exe = std::env::current_exe().unwrap();
    assert_eq!(lines[0], format!("[{}]", exe.display()));
    assert_eq!(
        &lines[1..],
        [
            "[--exact]",
            "[child]",
            "[--nocapture]",
            "[--test-threads=1]",
            "<null>"
        ]
    );
}

#[test]
fn exit_flushes_stdout() {
    let output = run_child("exit");
    assert_eq!(output.status.code(), Some(5));
    assert_eq!(program_output(&output), "before exit");
}

#[test]
fn panic_still_flushes_stdout() {
    let output = run_child("panic");
    assert_eq!(output.status.code(), Some(101));
    assert_eq!(program_output(&output), "before panic\n");
}

#[test]
fn closed_pipe_reports_eof_without_panicking() {
    let mut child = child_command("closed_pipe")
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    // The harness prints its header first (and fails on a closed pipe), so read past it.
    let mut stdout = child.stdout.take().unwrap();
    let mut header = Vec::new();
    while !header.ends_with(MARKER.as_bytes()) {
        let mut byte = [0];
        stdout.read_exact(&mut byte).unwrap();
        header.push(byte[0]);
    }
    drop(stdout);
    assert_eq!(child.wait().unwrap().code(), Some(7));
}

#[test]
fn reads_stdin_with_fgets_and_getchar() {
    let mut child = child_command("stdin")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdin = child.stdin.take().unwrap();
    stdin.write_all(b"hello world\nab\nxyz").unwrap();
    drop(stdin);
    let output = child.wait_with_output().unwrap();
    assert_eq!(output.status.code(), Some(0));
    assert_eq!(program_output(&output), "[hello w][orld\n][ab\n][xyz]|-1");
}
