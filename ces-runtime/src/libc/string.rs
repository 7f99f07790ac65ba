//! `<string.h>`: NUL-terminated byte strings and raw memory blocks.
//!
//! Comparisons treat bytes as `unsigned char`, as C requires, and return the difference of the
//! first differing bytes (like glibc's x86-64 implementations).

// These are C's functions: the caller guarantees pointer validity, as in C.
#![allow(clippy::not_unsafe_ptr_arg_deref)]

use core::ffi::c_void;
use core::ptr;

/// Reads the byte at `s + i` as `unsigned char`.
#[inline]
fn byte_at(s: *const i8, i: usize) -> u8 {
    // SAFETY: callers only index within the C string or block they were given.
    unsafe { *s.add(i) as u8 }
}

pub fn strlen(s: *const i8) -> u64 {
    let mut n = 0;
    while byte_at(s, n) != 0 {
        n += 1;
    }
    n as u64
}

pub fn strcpy(dest: *mut i8, src: *const i8) -> *mut i8 {
    let n = strlen(src) as usize + 1;
    // SAFETY: dest has room for src including its terminator (C contract); ranges don't overlap.
    unsafe { ptr::copy_nonoverlapping(src, dest, n) };
    dest
}

/// Copies at most `n` bytes and NUL-fills the rest of the `n`-byte field (no terminator if
/// `src` is `n` bytes or longer), as C specifies.
pub fn strncpy(dest: *mut i8, src: *const i8, n: u64) -> *mut i8 {
    let n = n as usize;
    let mut i = 0;
    while i < n && byte_at(src, i) != 0 {
        i += 1;
    }
    // SAFETY: dest has room for n bytes and src has i readable bytes (C contract).
    unsafe {
        ptr::copy_nonoverlapping(src, dest, i);
        ptr::write_bytes(dest.add(i), 0, n - i);
    }
    dest
}

pub fn strcat(dest: *mut i8, src: *const i8) -> *mut i8 {
    let end = strlen(dest) as usize;
    // SAFETY: dest + end stays within dest's buffer.
    strcpy(unsafe { dest.add(end) }, src);
    dest
}

/// Appends at most `n` bytes of `src` and always a terminator.
pub fn strncat(dest: *mut i8, src: *const i8, n: u64) -> *mut i8 {
    let end = strlen(dest) as usize;
    let n = n as usize;
    let mut i = 0;
    while i < n && byte_at(src, i) != 0 {
        i += 1;
    }
    // SAFETY: dest has room for end + i + 1 bytes (C contract).
    unsafe {
        ptr::copy_nonoverlapping(src, dest.add(end), i);
        *dest.add(end + i) = 0;
    }
    dest
}

pub fn strcmp(a: *const i8, b: *const i8) -> i32 {
    strncmp(a, b, u64::MAX)
}

pub fn strncmp(a: *const i8, b: *const i8, n: u64) -> i32 {
    let mut i = 0;
    while (i as u64) < n {
        let (x, y) = (byte_at(a, i), byte_at(b, i));
        if x != y || x == 0 {
            return i32::from(x) - i32::from(y);
        }
        i += 1;
    }
    0
}

/// Finds the first `c` (converted to `char`); searching for `'\0'` finds the terminator.
pub fn strchr(s: *const i8, c: i32) -> *mut i8 {
    let c = c as u8;
    let mut i = 0;
    loop {
        let b = byte_at(s, i);
        if b == c {
            return s.wrapping_add(i).cast_mut();
        }
        if b == 0 {
            return ptr::null_mut();
        }
        i += 1;
    }
}

pub fn strrchr(s: *const i8, c: i32) -> *mut i8 {
    let c = c as u8;
    let mut found = ptr::null_mut();
    let mut i = 0;
    loop {
        let b = byte_at(s, i);
        if b == c {
            found = s.wrapping_add(i).cast_mut();
        }
        if b == 0 {
            return found;
        }
        i += 1;
    }
}

/// Finds the first occurrence of `needle`; an empty needle matches at `haystack`.
pub fn strstr(haystack: *const i8, needle: *const i8) -> *mut i8 {
    let n = strlen(needle);
    let mut i = 0;
    loop {
        let h = haystack.wrapping_add(i);
        if strncmp(h, needle, n) == 0 {
            return h.cast_mut();
        }
        if byte_at(haystack, i) == 0 {
            return ptr::null_mut();
        }
        i += 1;
    }
}

pub fn memset(p: *mut c_void, c: i32, n: u64) -> *mut c_void {
    // SAFETY: p points to at least n writable bytes (C contract).
    unsafe { ptr::write_bytes(p.cast::<u8>(), c as u8, n as usize) };
    p
}

pub fn memcpy(dest: *mut c_void, src: *const c_void, n: u64) -> *mut c_void {
    // SAFETY: both blocks are n bytes long and do not overlap (C contract).
    unsafe { ptr::copy_nonoverlapping(src.cast::<u8>(), dest.cast::<u8>(), n as usize) };
    dest
}

pub fn memmove(dest: *mut c_void, src: *const c_void, n: u64) -> *mut c_void {
    // SAFETY: both blocks are n bytes long; they may overlap.
    unsafe { ptr::copy(src.cast::<u8>(), dest.cast::<u8>(), n as usize) };
    dest
}

pub fn memcmp(a: *const c_void, b: *const c_void, n: u64) -> i32 {
    let (a, b) = (a.cast::<i8>(), b.cast::<i8>());
    (0..n as usize)
        .map(|i| (byte_at(a, i), byte_at(b, i)))
        .find(|(x, y)| x != y)
        .map_or(0, |(x, y)| i32::from(x) - i32::from(y))
}

#[cfg(test)]
mod tests {
    use super::*;
    use core::ffi::CStr;

    fn text(p: *const i8) -> &'static str {
        unsafe { CStr::from_ptr(p) }.to_str().unwrap()
    }

    #[test]
    fn length_and_copies() {
        assert_eq!(strlen(c"".as_ptr()), 0);
        assert_eq!(strlen(c"hello".as_ptr()), 5);
        let mut buf = [0x55i8; 16];
        let d = buf.as_mut_ptr();
        assert_eq!(strcpy(d, c"abc".as_ptr()), d);
        assert_eq!(text(d), "abc");
        strcat(d, c"def".as_ptr());
        assert_eq!(text(d), "abcdef");
        strncat(d, c"ghijk".as_ptr(), 2);
        assert_eq!(text(d), "abcdefgh");
        strncpy(d, c"xy".as_ptr(), 5);
        assert_eq!(&buf[..6], &[b'x' as i8, b'y' as i8, 0, 0, 0, b'f' as i8]);
        strncpy(d, c"12345".as_ptr(), 3);
        assert_eq!(&buf[..4], &[b'1' as i8, b'2' as i8, b'3' as i8, 0]);
    }

    #[test]
    fn comparisons() {
        assert_eq!(strcmp(c"abc".as_ptr(), c"abc".as_ptr()), 0);
        assert!(strcmp(c"abc".as_ptr(), c"abd".as_ptr()) < 0);
        assert!(strcmp(c"abc".as_ptr(), c"ab".as_ptr()) > 0);
        assert!(
            strcmp(c"\xff".as_ptr(), c"a".as_ptr()) > 0,
            "bytes compare unsigned"
        );
        assert_eq!(strncmp(c"abcx".as_ptr(), c"abcy".as_ptr(), 3), 0);
        assert!(strncmp(c"abcx".as_ptr(), c"abcy".as_ptr(), 4) < 0);
        let (a, b) = ([1u8, 2, 200], [1u8, 2, 3]);
        assert!(memcmp(a.as_ptr().cast(), b.as_ptr().cast(), 3) > 0);
        assert_eq!(memcmp(a.as_ptr().cast(), b.as_ptr().cast(), 2), 0);
    }

    #[test]
    fn searches() {
        let s = c"hello world".as_ptr();
        assert_eq!(strchr(s, i32::from(b'o')), s.wrapping_add(4).cast_mut());
        assert_eq!(strrchr(s, i32::from(b'o')), s.wrapping_add(7).cast_mut());
        assert_eq!(strchr(s, 0), s.wrapping_add(11).cast_mut());
        assert!(strchr(s, i32::from(b'z')).is_null());
        assert!(strrchr(s, i32::from(b'z')).is_null());
        assert_eq!(strstr(s, c"wor".as_ptr()), s.wrapping_add(6).cast_mut());
        assert_eq!(strstr(s, c"".as_ptr()), s.cast_mut());
        assert!(strstr(s, c"worlds".as_ptr()).is_null());
    }

    #[test]
    fn memory_blocks() {
        let mut buf = [0u8; 8];
        let p = buf.as_mut_ptr().cast::<c_void>();
        memset(p, 0x1ab, 4);
        assert_eq!(buf, [0xab, 0xab, 0xab, 0xab, 0, 0, 0, 0]);
        memcpy(p, [1u8, 2, 3].as_ptr().cast(), 3);
        assert_eq!(buf[..4], [1, 2, 3, 0xab]);
        // Overlapping move to the right.
        memmove(
            buf.as_mut_ptr().wrapping_add(1).cast(),
            buf.as_ptr().cast(),
            4,
        );
        assert_eq!(buf[..5], [1, 1, 2, 3, 0xab]);
    }
}
