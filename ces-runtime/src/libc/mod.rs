//! The subset of the C standard library that compiled programs call, as
//! `ces_runtime::libc::NAME`.
//!
//! C types map to Rust as `char` -> `i8`, `int` -> `i32`, `long` -> `i64`, `size_t` -> `u64`,
//! `void *` -> `*mut c_void`. Functions taking raw pointers are safe `fn`s implementing C's
//! contract: as in C, pointer validity is the caller's responsibility. Variadic arguments are
//! passed as a slice of [`Arg`].

mod ctype;
mod format;
mod math;
mod stdio;
mod stdlib;
mod string;

pub use ctype::*;
pub use format::*;
pub use math::*;
pub use stdio::*;
pub use stdlib::*;
pub use string::*;

/// A `char` array initialised from a string literal: C's `char s[6] = "hello";`.
pub const fn bytes_as_chars<const N: usize>(bytes: [u8; N]) -> [i8; N] {
    let mut chars = [0i8; N];
    let mut i = 0;
    while i < N {
        chars[i] = bytes[i] as i8;
        i += 1;
    }
    chars
}
