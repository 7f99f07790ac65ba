//! The printf formatting engine shared by `printf`, `fprintf`, `sprintf` and `snprintf`.
//!
//! C variadic arguments arrive as a slice of [`Arg`]; each conversion reads the next argument
//! the way `va_arg` would (so `%d` of an `Arg::Int(1 << 32)` sees the low 32 bits only). The
//! output is meant to be byte-identical to glibc's for every well-defined call; the test
//! `tests/printf_vs_gcc.rs` checks that against a program compiled with gcc.

use core::ffi::{c_void, CStr};

/// One C variadic argument after the default argument promotions.
#[derive(Clone, Copy, Debug)]
pub enum Arg {
    /// Any signed integer type, sign-extended.
    Int(i64),
    /// Any unsigned integer type, zero-extended.
    Uint(u64),
    /// `float` (promoted) or `double`.
    Double(f64),
    /// Any pointer.
    Ptr(*const c_void),
}

macro_rules! arg_from {
    ($variant:ident <- $wide:ty: $($t:ty),*) => {
        $(impl From<$t> for Arg {
            fn from(v: $t) -> Self {
                Arg::$variant(<$wide>::from(v))
            }
        })*
    };
}

arg_from!(Int <- i64: i8, i16, i32, i64);
arg_from!(Uint <- u64: u8, u16, u32, u64);
arg_from!(Double <- f64: f32, f64);

impl<T> From<*const T> for Arg {
    fn from(p: *const T) -> Self {
        Arg::Ptr(p.cast())
    }
}

impl<T> From<*mut T> for Arg {
    fn from(p: *mut T) -> Self {
        Arg::Ptr(p.cast_const().cast())
    }
}

impl Arg {
    /// The raw 64-bit pattern an integer conversion starts from (before truncation).
    fn bits(self) -> u64 {
        match self {
            Arg::Int(v) => v as u64,
            Arg::Uint(v) => v,
            // Mismatched arguments are undefined in C; converting the value is the least surprising.
            Arg::Double(d) => d as i64 as u64,
            Arg::Ptr(p) => p as usize as u64,
        }
    }

    fn double(self) -> f64 {
        match self {
            Arg::Int(v) => v as f64,
            Arg::Uint(v) => v as f64,
            Arg::Double(d) => d,
            Arg::Ptr(p) => p as usize as f64,
        }
    }

    fn ptr(self) -> *const c_void {
        match self {
            Arg::Ptr(p) => p,
            Arg::Double(_) => core::ptr::null(),
            other => other.bits() as usize as *const c_void,
        }
    }
}

/// Integer length modifier, reduced to the width it selects.
#[derive(Clone, Copy, PartialEq)]
enum Length {
    Char,
    Short,
    Int,
    Long,
}

/// A parsed conversion specification (everything between `%` and the conversion character).
struct Spec {
    left: bool,
    plus: bool,
    space: bool,
    zero: bool,
    alt: bool,
    width: usize,
    prec: Option<usize>,
    length: Length,
}

/// Hands out the variadic arguments in order; a missing argument reads as zero / null.
struct ArgList<'a> {
    args: core::slice::Iter<'a, Arg>,
}

impl ArgList<'_> {
    fn next(&mut self) -> Arg {
        self.args.next().copied().unwrap_or(Arg::Int(0))
    }
}

/// Formats `fmt` (without its NUL terminator) with `args` the way glibc's printf does.
pub fn format(fmt: &[u8], args: &[Arg]) -> Vec<u8> {
    let mut out = Vec::with_capacity(fmt.len() + 16);
    let mut args = ArgList { args: args.iter() };
    let mut i = 0;
    while i < fmt.len() {
        if fmt[i] != b'%' {
            // Copy the literal run up to the next '%' in one go.
            let end = fmt[i..]
                .iter()
                .position(|&c| c == b'%')
                .map_or(fmt.len(), |p| i + p);
            out.extend_from_slice(&fmt[i..end]);
            i = end;
            continue;
        }
        let start = i;
        i += 1;
        let (spec, conv, next) = parse_spec(fmt, i, &mut args);
        i = next;
        match conv {
            Some(conv) => convert(&mut out, &spec, conv, &mut args, &fmt[start..i]),
            // A truncated specification at the end of the string is copied verbatim.
            None => out.extend_from_slice(&fmt[start..]),
        }
    }
    out
}

/// Parses flags, width, precision and length starting at `fmt[i]`, consuming `*` arguments.
/// Returns the spec, the conversion character (None if the string ends first) and the index
/// just past the specification.
fn parse_spec(fmt: &[u8], mut i: usize, args: &mut ArgList) -> (Spec, Option<u8>, usize) {
    let mut spec = Spec {
        left: false,
        plus: false,
        space: false,
        zero: false,
        alt: false,
        width: 0,
        prec: None,
        length: Length::Int,
    };
    while let Some(&c) = fmt.get(i) {
        match c {
            b'-' => spec.left = true,
            b'+' => spec.plus = true,
            b' ' => spec.space = true,
            b'0' => spec.zero = true,
            b'#' => spec.alt = true,
            // Thousands grouping is a no-op in the "C" locale.
            b'\'' => {}
            _ => break,
        }
        i += 1;
    }
    if fmt.get(i) == Some(&b'*') {
        i += 1;
        let w = args.next().bits() as i32;
        // A negative field width is a '-' flag followed by a positive width.
        if w < 0 {
            spec.left = true;
        }
        spec.width = w.unsigned_abs() as usize;
    } else {
        spec.width = parse_number(fmt, &mut i);
    }
    if fmt.get(i) == Some(&b'.') {
        i += 1;
        if fmt.get(i) == Some(&b'*') {
            i += 1;
            let p = args.next().bits() as i32;
            // A negative precision is taken as if the precision were omitted.
            spec.prec = usize::try_from(p).ok();
        } else {
            spec.prec = Some(parse_number(fmt, &mut i));
        }
    }
    loop {
        match fmt.get(i) {
            Some(b'h') => {
                spec.length = if spec.length == Length::Short {
                    Length::Char
                } else {
                    Length::Short
                }
            }
            Some(b'l' | b'L' | b'q' | b'j' | b'z' | b'Z' | b't') => spec.length = Length::Long,
            _ => break,
        }
        i += 1;
    }
    match fmt.get(i) {
        Some(&c) => (spec, Some(c), i + 1),
        None => (spec, None, i),
    }
}

fn parse_number(fmt: &[u8], i: &mut usize) -> usize {
    let mut n: usize = 0;
    while let Some(d) = fmt.get(*i).filter(|c| c.is_ascii_digit()) {
        n = n.saturating_mul(10).saturating_add(usize::from(d - b'0'));
        *i += 1;
    }
    n
}

/// Performs one conversion; `raw` is the whole specification text, echoed for unknown ones.
fn convert(out: &mut Vec<u8>, spec: &Spec, conv: u8, args: &mut ArgList, raw: &[u8]) {
    match conv {
        b'd' | b'i' => {
            let bits = args.next().bits();
            let v = match spec.length {
                Length::Char => i64::from(bits as i8),
                Length::Short => i64::from(bits as i16),
                Length::Int => i64::from(bits as i32),
                Length::Long => bits as i64,
            };
            let sign: &[u8] = if v < 0 {
                b"-"
            } else if spec.plus {
                b"+"
            } else if spec.space {
                b" "
            } else {
                b""
            };
            integer(out, spec, sign, v.unsigned_abs(), 10, false);
        }
        b'u' | b'o' | b'x' | b'X' => {
            let bits = args.next().bits();
            let v = match spec.length {
                Length::Char => u64::from(bits as u8),
                Length::Short => u64::from(bits as u16),
                Length::Int => u64::from(bits as u32),
                Length::Long => bits,
            };
            let base = match conv {
                b'u' => 10,
                b'o' => 8,
                _ => 16,
            };
            integer(out, spec, b"", v, base, conv == b'X');
        }
        b'p' => {
            let p = args.next().ptr();
            if p.is_null() {
                pad(out, spec, false, b"", b"(nil)");
            } else {
                // glibc prints a pointer as `%#lx`, keeping the '+' and ' ' flags.
                let sign: &[u8] = if spec.plus {
                    b"+"
                } else if spec.space {
                    b" "
                } else {
                    b""
                };
                let alt = Spec { alt: true, ..*spec };
                integer(out, &alt, sign, p as usize as u64, 16, false);
            }
        }
        b'c' => {
            let c = args.next().bits() as u8;
            pad(out, spec, false, b"", &[c]);
        }
        b's' => {
            let p = args.next().ptr().cast::<i8>();
            if p.is_null() {
                // glibc prints "(null)" only if the precision leaves room for all of it.
                let text: &[u8] = if spec.prec.is_none_or(|p| p >= 6) {
                    b"(null)"
                } else {
                    b""
                };
                pad(out, spec, false, b"", text);
            } else {
                let text = c_string_prefix(p, spec.prec);
                pad(out, spec, false, b"", text);
            }
        }
        b'f' | b'F' | b'e' | b'E' | b'g' | b'G' => {
            let x = args.next().double();
            float(out, spec, conv, x);
        }
        b'%' => out.push(b'%'),
        // `%n` would need to write through the pointer; it is consumed and ignored.
        b'n' => {
            args.next();
        }
        _ => out.extend_from_slice(raw),
    }
}

/// The bytes of the C string at `p`, reading at most `limit` bytes (C allows an unterminated
/// array when a precision bounds it).
fn c_string_prefix<'a>(p: *const i8, limit: Option<usize>) -> &'a [u8] {
    match limit {
        None => {
            // SAFETY: the caller passed a NUL-terminated string, as `%s` requires.
            unsafe { CStr::from_ptr(p) }.to_bytes()
        }
        Some(limit) => {
            let mut n = 0;
            // SAFETY: `%.Ns` requires either a NUL within N bytes or N readable bytes.
            while n < limit && unsafe { *p.add(n) } != 0 {
                n += 1;
            }
            // SAFETY: the n bytes were just read.
            unsafe { core::slice::from_raw_parts(p.cast::<u8>(), n) }
        }
    }
}

/// Emits `prefix` + `body` padded to the field width. Zero padding goes between the two.
fn pad(out: &mut Vec<u8>, spec: &Spec, zero: bool, prefix: &[u8], body: &[u8]) {
    let len = prefix.len() + body.len();
    let fill = spec.width.saturating_sub(len);
    if spec.left {
        out.extend_from_slice(prefix);
        out.extend_from_slice(body);
        out.resize(out.len() + fill, b' ');
    } else if zero {
        out.extend_from_slice(prefix);
        out.resize(out.len() + fill, b'0');
        out.extend_from_slice(body);
    } else {
        out.resize(out.len() + fill, b' ');
        out.extend_from_slice(prefix);
        out.extend_from_slice(body);
    }
}

/// Formats the magnitude `v` in `base` with the sign (or sign-like flag) `sign`.
fn integer(out: &mut Vec<u8>, spec: &Spec, sign: &[u8], v: u64, base: u64, upper: bool) {
    let digit_chars: &[u8; 16] = if upper {
        b"0123456789ABCDEF"
    } else {
        b"0123456789abcdef"
    };
    let mut digits = Vec::with_capacity(24);
    // An explicit precision of zero prints no digits at all for the value zero.
    if v != 0 || spec.prec != Some(0) {
        let mut n = v;
        loop {
            digits.push(digit_chars[(n % base) as usize]);
            n /= base;
            if n == 0 {
                break;
            }
        }
    }
    let min_digits = spec.prec.unwrap_or(0);
    if digits.len() < min_digits {
        digits.resize(min_digits, b'0');
    }
    // '#' with octal forces a leading zero (if precision did not already provide one).
    if spec.alt && base == 8 && digits.last() != Some(&b'0') {
        digits.push(b'0');
    }
    digits.reverse();
    let mut prefix = sign.to_vec();
    if spec.alt && base == 16 && v != 0 {
        prefix.extend_from_slice(if upper { b"0X" } else { b"0x" });
    }
    // The '0' flag is ignored when a precision is given.
    let zero = spec.zero && spec.prec.is_none();
    pad(out, spec, zero, &prefix, &digits);
}

/// Formats a floating-point conversion (`f F e E g G`).
fn float(out: &mut Vec<u8>, spec: &Spec, conv: u8, x: f64) {
    let upper = conv.is_ascii_uppercase();
    let sign: &[u8] = if x.is_sign_negative() {
        b"-"
    } else if spec.plus {
        b"+"
    } else if spec.space {
        b" "
    } else {
        b""
    };
    if !x.is_finite() {
        let text: &[u8] = match (x.is_nan(), upper) {
            (true, false) => b"nan",
            (true, true) => b"NAN",
            (false, false) => b"inf",
            (false, true) => b"INF",
        };
        // Infinities and NaNs are never zero-padded.
        pad(out, spec, false, sign, text);
        return;
    }
    let a = x.abs();
    let prec = spec.prec.unwrap_or(6);
    let body = match conv.to_ascii_lowercase() {
        b'f' => fixed(a, prec, spec.alt),
        b'e' => exponential(a, prec, spec.alt, upper),
        _ => general(a, prec, spec.alt, upper),
    };
    pad(out, spec, spec.zero, sign, body.as_bytes());
}

/// `%f` of a non-negative finite value. Rust's fixed-precision formatting is correctly rounded
/// (round-half-even on exact ties), exactly like glibc.
fn fixed(a: f64, prec: usize, alt: bool) -> String {
    let mut s = format!("{a:.prec$}");
    if alt && prec == 0 {
        s.push('.');
    }
    s
}

/// Rust's `{:.Ne}` rendering split into mantissa and decimal exponent.
fn rust_exponential(a: f64, prec: usize) -> (String, i32) {
    let s = format!("{a:.prec$e}");
    let (mantissa, exp) = s
        .split_once('e')
        .expect("`{:e}` output always contains 'e'");
    (
        mantissa.to_owned(),
        exp.parse().expect("`{:e}` exponent is an integer"),
    )
}

/// `%e` of a non-negative finite value: C wants a signed exponent of at least two digits.
fn exponential(a: f64, prec: usize, alt: bool, upper: bool) -> String {
    let (mut s, exp) = rust_exponential(a, prec);
    if alt && prec == 0 {
        s.push('.');
    }
    push_exponent(&mut s, exp, upper);
    s
}

fn push_exponent(s: &mut String, exp: i32, upper: bool) {
    s.push(if upper { 'E' } else { 'e' });
    s.push(if exp < 0 { '-' } else { '+' });
    s.push_str(&format!("{:02}", exp.unsigned_abs()));
}

/// `%g` of a non-negative finite value (C11 7.21.6.1): with P significant digits and X the
/// exponent `%e` would use, print `%f` if P > X >= -4, else `%e`; then, unless '#', drop
/// trailing zeros and a trailing decimal point.
fn general(a: f64, prec: usize, alt: bool, upper: bool) -> String {
    let p = prec.max(1);
    let (mantissa, exp) = rust_exponential(a, p - 1);
    let (mut digits, exponent) = if exp < -4 || exp >= p as i32 {
        (mantissa, Some(exp))
    } else {
        (format!("{a:.*}", (p as i32 - 1 - exp) as usize), None)
    };
    if alt {
        if !digits.contains('.') {
            digits.push('.');
        }
    } else if digits.contains('.') {
        let trimmed = digits.trim_end_matches('0').trim_end_matches('.').len();
        digits.truncate(trimmed);
    }
    if let Some(exp) = exponent {
        push_exponent(&mut digits, exp, upper);
    }
    digits
}

#[cfg(test)]
mod tests {
    use super::*;

    fn f(fmt: &str, args: &[Arg]) -> String {
        String::from_utf8(format(fmt.as_bytes(), args)).unwrap()
    }

    #[test]
    fn integers() {
        assert_eq!(
            f(
                "%d|%5d|%-5d|%05d",
                &[1.into(), (-2).into(), 3.into(), (-4).into()]
            ),
            "1|   -2|3    |-0004"
        );
        assert_eq!(
            f(
                "%+d % d %.3d %.0d",
                &[5.into(), 6.into(), 7.into(), 0.into()]
            ),
            "+5  6 007 "
        );
        assert_eq!(f("%d", &[Arg::Int(1 << 32 | 7)]), "7");
        assert_eq!(f("%hhd %hd", &[Arg::Int(255), Arg::Int(65535)]), "-1 -1");
        assert_eq!(
            f("%ld %lu", &[Arg::Int(i64::MIN), Arg::Uint(u64::MAX)]),
            "-9223372036854775808 18446744073709551615"
        );
        assert_eq!(f("%u", &[(-1i32).into()]), "4294967295");
    }

    #[test]
    fn bases_and_alternate_forms() {
        assert_eq!(
            f("%x %X %o", &[255.into(), 255.into(), 8.into()]),
            "ff FF 10"
        );
        assert_eq!(
            f(
                "%#x %#X %#o %#x %#o",
                &[255.into(), 255.into(), 8.into(), 0.into(), 0.into()]
            ),
            "0xff 0XFF 010 0 0"
        );
        assert_eq!(f("%#.3o %#08x", &[8.into(), 255.into()]), "010 0x0000ff");
    }

    #[test]
    fn star_width_and_precision() {
        assert_eq!(
            f(
                "%*d|%-*d|%.*f",
                &[
                    4.into(),
                    1.into(),
                    (-3).into(),
                    2.into(),
                    2.into(),
                    3.14359.into()
                ]
            ),
            "   1|2  |3.14"
        );
        assert_eq!(f("%.*d", &[(-1).into(), 0.into()]), "0");
    }

    #[test]
    fn strings_chars_pointers() {
        let s = c"hello".as_ptr();
        assert_eq!(
            f(
                "%s|%.2s|%-8.3s|%7s",
                &[s.into(), s.into(), s.into(), s.into()]
            ),
            "hello|he|hel     |  hello"
        );
        assert_eq!(
            f(
                "%s %.3s",
                &[Arg::Ptr(core::ptr::null()), Arg::Ptr(core::ptr::null())]
            ),
            "(null) "
        );
        assert_eq!(
            f(
                "%c%3c",
                &[Arg::Int(i64::from(b'a')), Arg::Int(i64::from(b'b'))]
            ),
            "a  b"
        );
        assert_eq!(
            f(
                "%p %p",
                &[
                    Arg::Ptr(core::ptr::null()),
                    Arg::Ptr(0x1234 as *const c_void)
                ]
            ),
            "(nil) 0x1234"
        );
        assert_eq!(f("100%%", &[]), "100%");
    }

    #[test]
    fn floats() {
        assert_eq!(
            f(
                "%f %.2f %.0f %.0f %.0f",
                &[1.5.into(), 2.675.into(), 0.5.into(), 1.5.into(), 2.5.into()]
            ),
            "1.500000 2.67 0 2 2"
        );
        assert_eq!(
            f(
                "%e %E %.0e %#.0e",
                &[12345.678.into(), 0.0.into(), 5.0.into(), 5.0.into()]
            ),
            "1.234568e+04 0.000000E+00 5e+00 5.e+00"
        );
        assert_eq!(f("%e", &[1e300.into()]), "1.000000e+300");
        assert_eq!(
            f(
                "%g %g %g %g",
                &[
                    100000.0.into(),
                    1000000.0.into(),
                    0.0001.into(),
                    0.00001.into()
                ]
            ),
            "100000 1e+06 0.0001 1e-05"
        );
        assert_eq!(
            f("%#g %.10g %G", &[1.0.into(), 0.1.into(), 1e-10.into()]),
            "1.00000 0.1 1E-10"
        );
        assert_eq!(
            f(
                "%f %F %f %+f",
                &[
                    f64::INFINITY.into(),
                    f64::NEG_INFINITY.into(),
                    f64::NAN.into(),
                    (-f64::NAN).into()
                ]
            ),
            "inf -INF nan -nan"
        );
        assert_eq!(
            f(
                "%08.2f %-8.1f| %05f",
                &[(-3.14359).into(), 2.0.into(), f64::INFINITY.into()]
            ),
            "-0003.14 2.0     |   inf"
        );
        assert_eq!(f("%f %d", &[Arg::Int(2), Arg::Double(3.9)]), "2.000000 3");
    }

    #[test]
    fn missing_and_unknown() {
        assert_eq!(f("%d %s", &[]), "0 (null)");
        assert_eq!(f("%y %", &[]), "%y %");
    }
}
