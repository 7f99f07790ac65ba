//! `<stdlib.h>`: heap allocation, number parsing, process exit and glibc's `rand`.

// These are C's functions: the caller guarantees pointer validity, as in C.
#![allow(clippy::not_unsafe_ptr_arg_deref)]

use core::ffi::c_void;
use core::ptr;
use std::alloc::{self, Layout};
use std::sync::Mutex;

use super::ctype::isspace;

/// Largest value returned by [`rand`].
pub const RAND_MAX: i32 = 2147483647;
pub const EXIT_SUCCESS: i32 = 0;
pub const EXIT_FAILURE: i32 = 1;

/// Each block is preceded by a header recording its size, because `free` does not get the size
/// but `std::alloc::dealloc` needs it. The header is as large as the alignment so the block
/// itself stays 16-byte aligned, like glibc's malloc.
const HEADER: usize = 16;

fn block_layout(size: u64) -> Option<Layout> {
    let total = usize::try_from(size).ok()?.checked_add(HEADER)?;
    Layout::from_size_align(total, HEADER).ok()
}

fn allocate(size: u64, zeroed: bool) -> *mut c_void {
    let Some(layout) = block_layout(size) else {
        return ptr::null_mut();
    };
    // SAFETY: the layout has a non-zero size (it includes the header).
    let base = unsafe {
        if zeroed {
            alloc::alloc_zeroed(layout)
        } else {
            alloc::alloc(layout)
        }
    };
    if base.is_null() {
        return ptr::null_mut();
    }
    // SAFETY: the allocation starts with HEADER bytes, aligned for a u64.
    unsafe {
        base.cast::<u64>().write(size);
        base.add(HEADER).cast()
    }
}

/// The start of the allocation holding the block `p`, and the block's size.
///
/// # Safety
/// `p` must be a live block returned by this module's allocation functions.
unsafe fn block_header(p: *mut c_void) -> (*mut u8, u64) {
    let base = p.cast::<u8>().sub(HEADER);
    (base, base.cast::<u64>().read())
}

/// Allocates `size` bytes; `malloc(0)` returns a unique pointer that may be passed to `free`.
pub fn malloc(size: u64) -> *mut c_void {
    allocate(size, false)
}

pub fn calloc(n: u64, size: u64) -> *mut c_void {
    match n.checked_mul(size) {
        Some(total) => allocate(total, true),
        None => ptr::null_mut(),
    }
}

/// Resizes a block. Like glibc, `realloc(p, 0)` frees `p` and returns null; on failure the
/// original block is left untouched.
pub fn realloc(p: *mut c_void, size: u64) -> *mut c_void {
    if p.is_null() {
        return malloc(size);
    }
    if size == 0 {
        free(p);
        return ptr::null_mut();
    }
    let Some(new_layout) = block_layout(size) else {
        return ptr::null_mut();
    };
    // SAFETY: p is a live block (C contract), so its header is valid and its layout was
    // accepted when it was allocated.
    unsafe {
        let (base, old_size) = block_header(p);
        let old_layout = block_layout(old_size).expect("layout was valid at allocation");
        let new_base = alloc::realloc(base, old_layout, new_layout.size());
        if new_base.is_null() {
            return ptr::null_mut();
        }
        new_base.cast::<u64>().write(size);
        new_base.add(HEADER).cast()
    }
}

pub fn free(p: *mut c_void) {
    if p.is_null() {
        return;
    }
    // SAFETY: p is a live block (C contract).
    unsafe {
        let (base, size) = block_header(p);
        alloc::dealloc(
            base,
            block_layout(size).expect("layout was valid at allocation"),
        );
    }
}

/// `abs(INT_MIN)` is undefined in C; it wraps here rather than panicking.
#[inline]
pub fn abs(x: i32) -> i32 {
    x.wrapping_abs()
}

#[inline]
pub fn labs(x: i64) -> i64 {
    x.wrapping_abs()
}

fn byte_at(s: *const i8, i: usize) -> u8 {
    // SAFETY: parsing stops at the terminator, so every index read is inside the C string.
    unsafe { *s.add(i) as u8 }
}

fn skip_space(s: *const i8) -> usize {
    let mut i = 0;
    while isspace(i32::from(byte_at(s, i))) != 0 {
        i += 1;
    }
    i
}

/// Stores `s + consumed` through `endptr` unless it is null.
fn set_end(endptr: *mut *mut i8, s: *const i8, consumed: usize) {
    if !endptr.is_null() {
        // SAFETY: a non-null endptr points to a writable `char *` (C contract).
        unsafe { *endptr = s.wrapping_add(consumed).cast_mut() };
    }
}

/// Parses a `long` in `base` (0 = auto-detect `0x` / `0` prefixes). Out-of-range values
/// saturate to `LONG_MIN`/`LONG_MAX`; if no digits are found, `*endptr = s` and 0 is returned.
pub fn strtol(s: *const i8, endptr: *mut *mut i8, base: i32) -> i64 {
    let (value, consumed) = parse_long(s, base);
    set_end(endptr, s, consumed);
    value
}

fn parse_long(s: *const i8, base: i32) -> (i64, usize) {
    let mut i = skip_space(s);
    let negative = byte_at(s, i) == b'-';
    if matches!(byte_at(s, i), b'+' | b'-') {
        i += 1;
    }
    let mut base = base as u32;
    // The "0x" prefix only counts if a hex digit follows; otherwise "0" is the number.
    let hex_prefix = byte_at(s, i) == b'0'
        && matches!(byte_at(s, i + 1), b'x' | b'X')
        && byte_at(s, i + 2).is_ascii_hexdigit();
    if (base == 0 || base == 16) && hex_prefix {
        i += 2;
        base = 16;
    } else if base == 0 {
        base = if byte_at(s, i) == b'0' { 8 } else { 10 };
    }
    if !(2..=36).contains(&base) {
        return (0, 0);
    }
    let start = i;
    let mut magnitude: u64 = 0;
    let mut overflow = false;
    while let Some(d) = char::from(byte_at(s, i)).to_digit(base) {
        match magnitude
            .checked_mul(u64::from(base))
            .and_then(|m| m.checked_add(u64::from(d)))
        {
            Some(m) => magnitude = m,
            None => overflow = true,
        }
        i += 1;
    }
    if i == start {
        return (0, 0);
    }
    let value = match (negative, overflow) {
        (false, false) if magnitude <= i64::MAX as u64 => magnitude as i64,
        (false, _) => i64::MAX,
        (true, false) if magnitude <= i64::MIN.unsigned_abs() => (magnitude as i64).wrapping_neg(),
        (true, _) => i64::MIN,
    };
    (value, i)
}

/// Like glibc, `atoi` is `(int) strtol(s, NULL, 10)`.
pub fn atoi(s: *const i8) -> i32 {
    strtol(s, ptr::null_mut(), 10) as i32
}

pub fn atol(s: *const i8) -> i64 {
    strtol(s, ptr::null_mut(), 10)
}

pub fn atof(s: *const i8) -> f64 {
    strtod(s, ptr::null_mut())
}

/// Parses a decimal floating-point number, `inf`/`infinity` or `nan`/`nan(...)`. The digits
/// are converted by Rust's correctly rounded parser, so results match glibc. Hexadecimal
/// floats (`0x1p3`) are not supported: they parse as `0` followed by the rest.
pub fn strtod(s: *const i8, endptr: *mut *mut i8) -> f64 {
    let (value, consumed) = parse_double(s);
    set_end(endptr, s, consumed);
    value
}

fn parse_double(s: *const i8) -> (f64, usize) {
    let mut i = skip_space(s);
    let negative = byte_at(s, i) == b'-';
    if matches!(byte_at(s, i), b'+' | b'-') {
        i += 1;
    }
    let signed = |v: f64| if negative { -v } else { v };
    let starts_with = |at: usize, word: &[u8]| {
        word.iter()
            .enumerate()
            .all(|(k, &w)| byte_at(s, at + k).eq_ignore_ascii_case(&w))
    };
    if starts_with(i, b"infinity") {
        return (signed(f64::INFINITY), i + 8);
    }
    if starts_with(i, b"inf") {
        return (signed(f64::INFINITY), i + 3);
    }
    if starts_with(i, b"nan") {
        i += 3;
        // An optional "(n-char-sequence)" belongs to the NaN only if it is closed.
        if byte_at(s, i) == b'(' {
            let mut j = i + 1;
            while byte_at(s, j).is_ascii_alphanumeric() || byte_at(s, j) == b'_' {
                j += 1;
            }
            if byte_at(s, j) == b')' {
                i = j + 1;
            }
        }
        return (signed(f64::NAN), i);
    }
    let start = i;
    let mut digits = 0;
    while byte_at(s, i).is_ascii_digit() {
        i += 1;
        digits += 1;
    }
    if byte_at(s, i) == b'.' {
        i += 1;
        while byte_at(s, i).is_ascii_digit() {
            i += 1;
            digits += 1;
        }
    }
    if digits == 0 {
        return (0.0, 0);
    }
    // The exponent belongs to the number only if at least one digit follows it.
    if matches!(byte_at(s, i), b'e' | b'E') {
        let mut j = i + 1;
        if matches!(byte_at(s, j), b'+' | b'-') {
            j += 1;
        }
        if byte_at(s, j).is_ascii_digit() {
            while byte_at(s, j).is_ascii_digit() {
                j += 1;
            }
            i = j;
        }
    }
    // SAFETY: bytes start..i were just scanned inside the string.
    let text = unsafe { core::slice::from_raw_parts(s.add(start).cast::<u8>(), i - start) };
    let text = core::str::from_utf8(text).expect("scanned bytes are ASCII");
    let value: f64 = text.parse().expect("scanned text is a valid float literal");
    (signed(value), i)
}

/// Flushes stdout (as C's `exit` flushes all streams) and terminates the process.
pub fn exit(status: i32) -> ! {
    super::stdio::fflush(ptr::null_mut());
    crate::options::save_at_exit();
    std::process::exit(status)
}

/// Terminates abnormally without flushing, as glibc does.
pub fn abort() -> ! {
    std::process::abort()
}

/// glibc's default `random()` generator (TYPE_3): an additive feedback generator over 31
/// words, `r[i] = r[i-3] + r[i-31]`, returning `r[i] >> 1`.
struct GlibcRandom {
    state: [u32; 31],
    front: usize,
    rear: usize,
}

impl GlibcRandom {
    const fn unseeded() -> Self {
        GlibcRandom {
            state: [0; 31],
            front: 0,
            rear: 0,
        }
    }

    /// glibc's `srandom_r`: fills the state with `16807 * r mod (2^31 - 1)` (Schrage's method,
    /// on the seed reinterpreted as `int32_t`) and discards 310 outputs.
    fn seed(&mut self, seed: u32) {
        let seed = if seed == 0 { 1 } else { seed };
        let mut word = seed as i32;
        self.state[0] = seed;
        for slot in &mut self.state[1..] {
            let (hi, lo) = (i64::from(word) / 127773, i64::from(word) % 127773);
            word = (16807 * lo - 2836 * hi) as i32;
            if word < 0 {
                word += 2147483647;
            }
            *slot = word as u32;
        }
        self.front = 3;
        self.rear = 0;
        for _ in 0..310 {
            self.next();
        }
    }

    fn next(&mut self) -> i32 {
        let value = self.state[self.front].wrapping_add(self.state[self.rear]);
        self.state[self.front] = value;
        self.front = (self.front + 1) % 31;
        self.rear = (self.rear + 1) % 31;
        (value >> 1) as i32
    }
}

/// The generator behind `rand`; `None` until first use, which seeds with 1 as C requires.
static RANDOM: Mutex<Option<GlibcRandom>> = Mutex::new(None);

fn with_random<T>(f: impl FnOnce(&mut GlibcRandom) -> T) -> T {
    let mut guard = RANDOM.lock().unwrap_or_else(|e| e.into_inner());
    let generator = guard.get_or_insert_with(|| {
        let mut g = GlibcRandom::unseeded();
        g.seed(1);
        g
    });
    f(generator)
}

pub fn srand(seed: u32) {
    with_random(|g| g.seed(seed));
}

/// Returns the same sequence as glibc's `rand()` for the same seed.
pub fn rand() -> i32 {
    with_random(GlibcRandom::next)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn allocation_round_trip() {
        let p = malloc(10).cast::<u8>();
        assert!(!p.is_null());
        assert_eq!(p as usize % 16, 0);
        unsafe {
            for i in 0..10 {
                *p.add(i) = i as u8;
            }
        }
        let q = realloc(p.cast(), 1000).cast::<u8>();
        assert!(!q.is_null());
        assert_eq!(
            unsafe { core::slice::from_raw_parts(q, 10) },
            &[0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
        );
        free(q.cast());
        free(ptr::null_mut());
    }

    #[test]
    fn allocation_edge_cases() {
        let (a, b) = (malloc(0), malloc(0));
        assert!(!a.is_null() && !b.is_null() && a != b);
        free(a);
        free(b);
        let z = calloc(4, 8).cast::<u8>();
        assert!(unsafe { core::slice::from_raw_parts(z, 32) }
            .iter()
            .all(|&b| b == 0));
        free(z.cast());
        assert!(calloc(u64::MAX, 2).is_null());
        assert!(malloc(u64::MAX).is_null());
        assert!(realloc(malloc(8), 0).is_null());
        let r = realloc(ptr::null_mut(), 8);
        assert!(!r.is_null());
        free(r);
    }

    #[test]
    fn integer_parsing() {
        let mut end = ptr::null_mut();
        let s = c"  -123abc".as_ptr();
        assert_eq!(strtol(s, &mut end, 10), -123);
        assert_eq!(end, s.wrapping_add(6).cast_mut());
        assert_eq!(strtol(c"0x1f".as_ptr(), ptr::null_mut(), 0), 31);
        assert_eq!(strtol(c"0x1f".as_ptr(), ptr::null_mut(), 16), 31);
        assert_eq!(strtol(c"017".as_ptr(), ptr::null_mut(), 0), 15);
        assert_eq!(strtol(c"zz".as_ptr(), ptr::null_mut(), 36), 1295);
        let s = c"0xg".as_ptr();
        assert_eq!(strtol(s, &mut end, 0), 0);
        assert_eq!(end, s.wrapping_add(1).cast_mut());
        let s = c"  xyz".as_ptr();
        assert_eq!(strtol(s, &mut end, 10), 0);
        assert_eq!(end, s.cast_mut(), "no digits: endptr = s");
        assert_eq!(
            strtol(c"99999999999999999999".as_ptr(), ptr::null_mut(), 10),
            i64::MAX
        );
        assert_eq!(
            strtol(c"-9223372036854775808".as_ptr(), ptr::null_mut(), 10),
            i64::MIN
        );
        assert_eq!(
            strtol(c"-99999999999999999999".as_ptr(), ptr::null_mut(), 10),
            i64::MIN
        );
        assert_eq!(atoi(c"  +42 ".as_ptr()), 42);
        assert_eq!(
            atoi(c"4294967297".as_ptr()),
            1,
            "atoi truncates strtol's long"
        );
        assert_eq!(atol(c"-7".as_ptr()), -7);
        assert_eq!(abs(-5), 5);
        assert_eq!(abs(i32::MIN), i32::MIN);
        assert_eq!(labs(-5), 5);
    }

    #[test]
    fn float_parsing() {
        let mut end = ptr::null_mut();
        let s = c" 1.5e3x".as_ptr();
        assert_eq!(strtod(s, &mut end), 1500.0);
        assert_eq!(end, s.wrapping_add(6).cast_mut());
        let s = c"2.e".as_ptr();
        assert_eq!(strtod(s, &mut end), 2.0);
        assert_eq!(end, s.wrapping_add(2).cast_mut());
        assert_eq!(atof(c".25".as_ptr()), 0.25);
        assert_eq!(atof(c"-0".as_ptr()).to_bits(), (-0.0f64).to_bits());
        assert_eq!(atof(c"0.1".as_ptr()), 0.1);
        assert_eq!(atof(c"-INFINITY".as_ptr()), f64::NEG_INFINITY);
        assert_eq!(atof(c"inf".as_ptr()), f64::INFINITY);
        let s = c"nan(123)z".as_ptr();
        assert!(strtod(s, &mut end).is_nan());
        assert_eq!(end, s.wrapping_add(8).cast_mut());
        let s = c"-.".as_ptr();
        assert_eq!(strtod(s, &mut end), 0.0);
        assert_eq!(end, s.cast_mut());
    }

    #[test]
    fn glibc_random_sequence() {
        // First outputs of glibc's rand() for the default seed 1.
        let mut g = GlibcRandom::unseeded();
        g.seed(1);
        let first: Vec<i32> = (0..5).map(|_| g.next()).collect();
        assert_eq!(
            first,
            [1804289383, 846930886, 1681692777, 1714636915, 1957747793]
        );
        // Seed 0 behaves like seed 1.
        g.seed(0);
        assert_eq!(g.next(), 1804289383);
    }
}
