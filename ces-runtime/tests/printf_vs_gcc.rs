//! Checks the printf engine and `rand` against glibc: every case in the table is printed by a
//! C program compiled with gcc at test time, and each output line must equal the runtime's.

use std::ffi::{c_void, CString};
use std::path::PathBuf;
use std::process::Command;

use ces_runtime::libc::{self, Arg};

/// A printf argument, known both as a C expression and as a runtime [`Arg`].
#[derive(Clone, Copy, Debug)]
enum V {
    Int(i32),
    Long(i64),
    Uint(u32),
    Ulong(u64),
    Double(f64),
    Str(&'static str),
    NullStr,
    Ptr(usize),
}

impl V {
    fn c_expr(self) -> String {
        match self {
            V::Int(i32::MIN) => "(-2147483647-1)".into(),
            V::Int(v) => format!("({v})"),
            V::Long(i64::MIN) => "(-9223372036854775807L-1)".into(),
            V::Long(v) => format!("({v}L)"),
            V::Uint(v) => format!("{v}u"),
            V::Ulong(v) => format!("{v}UL"),
            V::Double(d) if d.is_nan() => if d.is_sign_negative() {
                "(-NAN)"
            } else {
                "NAN"
            }
            .into(),
            V::Double(d) if d.is_infinite() => {
                if d < 0.0 { "(-INFINITY)" } else { "INFINITY" }.into()
            }
            // Rust's shortest round-trip form; gcc parses it back to the same double.
            V::Double(d) => format!("({d:e})"),
            V::Str(s) => c_literal(s),
            V::NullStr => "(char *)0".into(),
            V::Ptr(0) => "(void *)0".into(),
            V::Ptr(p) => format!("(void *){p:#x}UL"),
        }
    }

    fn arg(self) -> Arg {
        match self {
            V::Int(v) => v.into(),
            V::Long(v) => v.into(),
            V::Uint(v) => v.into(),
            V::Ulong(v) => v.into(),
            V::Double(v) => v.into(),
            // Leaked: the cases live for the whole test anyway.
            V::Str(s) => CString::new(s).unwrap().into_raw().into(),
            V::NullStr => Arg::Ptr(std::ptr::null()),
            V::Ptr(p) => Arg::Ptr(p as *const c_void),
        }
    }
}

fn c_literal(s: &str) -> String {
    format!("\"{}\"", s.escape_default())
}

/// Every format in `formats` combined with every single argument in `values`.
fn cross(cases: &mut Vec<(String, Vec<V>)>, formats: &[&str], values: &[V]) {
    for f in formats {
        for &v in values {
            cases.push((f.to_string(), vec![v]));
        }
    }
}

fn cases() -> Vec<(String, Vec<V>)> {
    let mut cases = Vec::new();
    let ints = [
        0,
        1,
        -1,
        7,
        42,
        -42,
        255,
        300,
        65535,
        123456789,
        i32::MIN,
        i32::MAX,
    ]
    .map(V::Int);
    cross(
        &mut cases,
        &[
            "%d", "%i", "%5d", "%-5d|", "%05d", "%+d", "% d", "%.3d", "%.0d", "%8.3d", "%-+8d|",
            "%+05d", "% 05d", "%-05d|", "%3d", "%hd", "%hhd", "%.12d", "%012d",
        ],
        &ints,
    );
    let uints = [0, 1, 8, 255, 4096, 3735928559, u32::MAX].map(V::Uint);
    cross(
        &mut cases,
        &[
            "%u", "%x", "%X", "%o", "%#x", "%#X", "%#o", "%#.0o", "%#.0x", "%.0x", "%#8x", "%#08x",
            "%-#8o|", "%#.5o", "%hu", "%hhu", "%hx", "%08X", "%-10u|", "%.6x",
        ],
        &uints,
    );
    let longs = [0, -1, 1 << 40, -(1 << 40), i64::MIN, i64::MAX].map(V::Long);
    cross(
        &mut cases,
        &[
            "%ld", "%lld", "%jd", "%td", "%zd", "%20ld", "%-20ld|", "%+ld", "%.25ld", "%li",
        ],
        &longs,
    );
    let ulongs = [0, 1 << 40, u64::MAX, 0xdead_beef_cafe].map(V::Ulong);
    cross(
        &mut cases,
        &[
            "%lu", "%llu", "%zu", "%lx", "%llX", "%lo", "%#lx", "%#llo", "%22lu", "%-22lx|",
        ],
        &ulongs,
    );
    let doubles = [
        0.0,
        -0.0,
        1e-5,
        123456789.0,
        1e300,
        0.1,
        2.675,
        0.5,
        1.5,
        2.5,
        -1.5,
        1.0,
        100000.0,
        1000000.0,
        0.0001,
        0.00001,
        std::f64::consts::PI,
        -123.456,
        9.9999999,
        0.000123456,
        1e15,
        1e16,
        1e22,
        1e-300,
        5e-324,
        f64::MAX,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NAN,
        -f64::NAN,
    ]
    .map(V::Double);
    cross(
        &mut cases,
        &[
            "%f", "%lf", "%.2f", "%.0f", "%#.0f", "%10.3f", "%-10.3f|", "%08.2f", "%+f", "% f",
            "%F", "%.10f", "%.20f", "%e", "%E", "%.0e", "%#.0e", "%+.3e", "%12.4e", "%-12.2E|",
            "%.15e", "%g", "%G", "%.10g", "%#g", "%.0g", "%.1g", "%.3g", "%#.3g", "%10g", "%-10g|",
            "%+g", "%010g", "%.17g", "% .3e", "%#.10G",
        ],
        &doubles,
    );
    let strings = ["", "a", "hello", "hello, world"].map(V::Str);
    cross(
        &mut cases,
        &[
            "%s", "%10s", "%-10s|", "%.2s", "%-8.3s|", "%.0s", "%3s", "%.10s", "[%5.1s]",
        ],
        &strings,
    );
    cross(&mut cases, &["%s", "%10s", "%-8s|"], &[V::NullStr]);
    cross(
        &mut cases,
        &["%p", "%20p", "%-20p|", "%.12p"],
        &[V::Ptr(0x1234), V::Ptr(0x7fff_dead_beef)],
    );
    cross(&mut cases, &["%p", "%10p", "%-10p|"], &[V::Ptr(0)]);
    cross(
        &mut cases,
        &["%c", "%5c", "%-5c|"],
        &[V::Int(65), V::Int(122), V::Int(0x141)],
    );
    let star = [
        ("%*d", vec![V::Int(8), V::Int(42)]),
        ("%-*d|", vec![V::Int(8), V::Int(42)]),
        ("%*d|", vec![V::Int(-8), V::Int(42)]),
        ("%.*d", vec![V::Int(5), V::Int(42)]),
        ("%.*d", vec![V::Int(-5), V::Int(42)]),
        ("%.*f", vec![V::Int(3), V::Double(3.14359)]),
        ("%*.*f", vec![V::Int(10), V::Int(2), V::Double(-2.5)]),
        ("%.*e", vec![V::Int(1), V::Double(12345.0)]),
        ("%.*s", vec![V::Int(3), V::Str("abcdef")]),
        ("%*s|", vec![V::Int(-6), V::Str("ab")]),
        ("%.*g", vec![V::Int(0), V::Double(0.5)]),
    ];
    for (f, args) in star {
        cases.push((f.to_string(), args));
    }
    let mixed = [
        ("100%%", vec![]),
        ("%% %d %%", vec![V::Int(5)]),
        ("plain text", vec![]),
        ("", vec![]),
        (
            "%d %s %f %c %x",
            vec![
                V::Int(-3),
                V::Str("mid"),
                V::Double(0.25),
                V::Int(33),
                V::Uint(48879),
            ],
        ),
        ("%5.2f%%", vec![V::Double(99.555)]),
        ("x=%3d, y=%-3d.", vec![V::Int(1), V::Int(2)]),
        ("%s=%g", vec![V::Str("e"), V::Double(std::f64::consts::E)]),
    ];
    for (f, args) in mixed {
        cases.push((f.to_string(), args));
    }
    cases
}

/// Compiles `source` with gcc into a fresh temporary directory, runs it and returns stdout.
fn run_c(name: &str, source: &str) -> Vec<u8> {
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .unwrap()
        .as_nanos();
    let dir: PathBuf =
        std::env::temp_dir().join(format!("ces-runtime-{name}-{}-{nanos}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (c_file, exe) = (dir.join("prog.c"), dir.join("prog"));
    std::fs::write(&c_file, source).unwrap();
    let gcc = Command::new("gcc")
        // -fno-builtin: gcc would turn `printf("%s\n", NULL)` into a crashing `puts(NULL)`.
        .args(["-w", "-O0", "-fno-builtin", "-o"])
        .arg(&exe)
        .arg(&c_file)
        .arg("-lm")
        .output()
        .expect("gcc must be installed to run this test");
    assert!(
        gcc.status.success(),
        "gcc failed:\n{}",
        String::from_utf8_lossy(&gcc.stderr)
    );
    let run = Command::new(&exe).output().unwrap();
    assert!(
        run.status.success(),
        "{} failed: {}",
        exe.display(),
        run.status
    );
    std::fs::remove_dir_all(&dir).unwrap();
    run.stdout
}

#[test]
fn printf_matches_glibc() {
    let cases = cases();
    assert!(cases.len() >= 150, "only {} cases", cases.len());
    let mut source = String::from("#include <stdio.h>\n#include <math.h>\nint main(void) {\n");
    for (fmt, args) in &cases {
        let mut call = format!("  printf({}", c_literal(&format!("{fmt}\n")));
        for v in args {
            call.push_str(", ");
            call.push_str(&v.c_expr());
        }
        source.push_str(&call);
        source.push_str(");\n");
    }
    source.push_str("  return 0;\n}\n");

    let output = run_c("printf", &source);
    let lines: Vec<&[u8]> = output.split(|&b| b == b'\n').collect();
    // The output ends with a newline, so splitting leaves one empty piece at the end.
    assert_eq!(
        lines.len(),
        cases.len() + 1,
        "gcc printed an unexpected number of lines"
    );
    let failures: Vec<String> = cases
        .iter()
        .zip(&lines)
        .filter_map(|((fmt, args), expected)| {
            let runtime_args: Vec<Arg> = args.iter().map(|v| v.arg()).collect();
            let actual = libc::format(fmt.as_bytes(), &runtime_args);
            (actual != *expected).then(|| {
                format!(
                    "printf({fmt:?}, {args:?}): glibc {:?}, runtime {:?}",
                    expected.escape_ascii().to_string(),
                    actual.escape_ascii().to_string()
                )
            })
        })
        .collect();
    assert!(
        failures.is_empty(),
        "{} of {} cases differ:\n{}",
        failures.len(),
        cases.len(),
        failures.join("\n")
    );
}

/// The only test in this binary using `rand`, so its global state is not shared.
#[test]
fn rand_matches_glibc() {
    let source = "#include <stdio.h>\n#include <stdlib.h>\nint main(void) {\n\
        for (int i = 0; i < 5; i++) printf(\"%d\\n\", rand());\n\
        srand(1); for (int i = 0; i < 20; i++) printf(\"%d\\n\", rand());\n\
        srand(42); for (int i = 0; i < 20; i++) printf(\"%d\\n\", rand());\n\
        srand(4294967295u); for (int i = 0; i < 5; i++) printf(\"%d\\n\", rand());\n\
        return 0;\n}\n";
    let expected = String::from_utf8(run_c("rand", source)).unwrap();

    let mut actual = String::new();
    let mut take = |n: usize| {
        for _ in 0..n {
            actual.push_str(&format!("{}\n", libc::rand()));
        }
    };
    // Before any srand the sequence is the one for seed 1.
    take(5);
    libc::srand(1);
    take(20);
    libc::srand(42);
    take(20);
    libc::srand(u32::MAX);
    take(5);
    assert_eq!(actual, expected);
}
