//! `<stdio.h>`: the three standard streams and formatted output.
//!
//! stdout is buffered in a process-global buffer so programs printing many small lines stay
//! fast; like C it is flushed when full, by `fflush`, by `exit` and when `main` returns (see
//! the crate's entry helpers), and after every newline when it is a terminal (C's line
//! buffering). stderr is unbuffered. Write errors such as a closed pipe are reported as `EOF`
//! and never panic.

// These are C's functions: the caller guarantees pointer validity, as in C.
#![allow(clippy::not_unsafe_ptr_arg_deref)]

use core::ffi::CStr;
use core::ptr;
use std::io::{self, BufRead, IsTerminal, Write};
use std::sync::{Mutex, OnceLock};

use super::format::{format, Arg};

/// The value returned for end of file and errors.
pub const EOF: i32 = -1;

#[derive(Clone, Copy, PartialEq, Debug)]
enum Stream {
    Stdin,
    Stdout,
    Stderr,
}

/// C's opaque stream type. Only the three standard streams exist.
pub struct FILE {
    stream: Stream,
}

static STDIN: FILE = FILE {
    stream: Stream::Stdin,
};
static STDOUT: FILE = FILE {
    stream: Stream::Stdout,
};
static STDERR: FILE = FILE {
    stream: Stream::Stderr,
};

pub fn stdin() -> *mut FILE {
    ptr::addr_of!(STDIN).cast_mut()
}

pub fn stdout() -> *mut FILE {
    ptr::addr_of!(STDOUT).cast_mut()
}

pub fn stderr() -> *mut FILE {
    ptr::addr_of!(STDERR).cast_mut()
}

/// Which standard stream `f` is; None for a null pointer.
fn stream_of(f: *mut FILE) -> Option<Stream> {
    // SAFETY: non-null FILE pointers can only come from stdin/stdout/stderr (C contract).
    unsafe { f.as_ref() }.map(|f| f.stream)
}

/// Flush threshold for the stdout buffer.
const STDOUT_CAPACITY: usize = 1 << 15;

static STDOUT_BUFFER: Mutex<Vec<u8>> = Mutex::new(Vec::new());

/// Whether stdout is a terminal and therefore line-buffered, as in C.
fn stdout_is_terminal() -> bool {
    static TERMINAL: OnceLock<bool> = OnceLock::new();
    *TERMINAL.get_or_init(|| io::stdout().is_terminal())
}

/// Writes the buffer out and empties it. On error the data is dropped: retrying a closed pipe
/// forever would only grow the buffer.
fn flush_buffer(buffer: &mut Vec<u8>) -> bool {
    if buffer.is_empty() {
        return true;
    }
    let mut out = io::stdout().lock();
    let ok = out.write_all(buffer).and_then(|()| out.flush()).is_ok();
    buffer.clear();
    ok
}

/// Writes bytes to a stream; false on error (including writing to stdin).
fn write_stream(stream: Stream, bytes: &[u8]) -> bool {
    match stream {
        Stream::Stdout => {
            let mut buffer = STDOUT_BUFFER.lock().unwrap_or_else(|e| e.into_inner());
            buffer.extend_from_slice(bytes);
            if buffer.len() >= STDOUT_CAPACITY || (stdout_is_terminal() && bytes.contains(&b'\n')) {
                flush_buffer(&mut buffer)
            } else {
                true
            }
        }
        Stream::Stderr => io::stderr().write_all(bytes).is_ok(),
        Stream::Stdin => false,
    }
}

/// Writes `bytes` to `stream`, returning the byte count (capped at `i32::MAX`) or `EOF`.
fn write_counted(stream: *mut FILE, bytes: &[u8]) -> i32 {
    match stream_of(stream) {
        Some(s) if write_stream(s, bytes) => i32::try_from(bytes.len()).unwrap_or(i32::MAX),
        _ => EOF,
    }
}

fn c_bytes<'a>(s: *const i8) -> &'a [u8] {
    // SAFETY: the caller passed a NUL-terminated string (C contract).
    unsafe { CStr::from_ptr(s) }.to_bytes()
}

/// Flushes stdout (null flushes every stream; stderr is unbuffered). Returns 0 or `EOF`.
pub fn fflush(stream: *mut FILE) -> i32 {
    let needs_flush = stream.is_null() || stream_of(stream) == Some(Stream::Stdout);
    if needs_flush && !flush_buffer(&mut STDOUT_BUFFER.lock().unwrap_or_else(|e| e.into_inner())) {
        return EOF;
    }
    0
}

pub fn printf(fmt: *const i8, args: &[Arg]) -> i32 {
    fprintf(stdout(), fmt, args)
}

pub fn fprintf(stream: *mut FILE, fmt: *const i8, args: &[Arg]) -> i32 {
    write_counted(stream, &format(c_bytes(fmt), args))
}

/// Formats into `buf` (which must be large enough, as in C) and NUL-terminates it.
pub fn sprintf(buf: *mut i8, fmt: *const i8, args: &[Arg]) -> i32 {
    let text = format(c_bytes(fmt), args);
    // SAFETY: buf has room for the output and its terminator (C contract).
    unsafe {
        ptr::copy_nonoverlapping(text.as_ptr().cast::<i8>(), buf, text.len());
        *buf.add(text.len()) = 0;
    }
    i32::try_from(text.len()).unwrap_or(i32::MAX)
}

/// Writes at most `n - 1` bytes plus a terminator; returns the length the full output has.
pub fn snprintf(buf: *mut i8, n: u64, fmt: *const i8, args: &[Arg]) -> i32 {
    let text = format(c_bytes(fmt), args);
    if n > 0 {
        let kept = text.len().min(usize::try_from(n - 1).unwrap_or(usize::MAX));
        // SAFETY: buf has room for n bytes (C contract) and kept < n.
        unsafe {
            ptr::copy_nonoverlapping(text.as_ptr().cast::<i8>(), buf, kept);
            *buf.add(kept) = 0;
        }
    }
    i32::try_from(text.len()).unwrap_or(i32::MAX)
}

/// Writes `s` and a newline to stdout; like glibc, returns the number of bytes written.
pub fn puts(s: *const i8) -> i32 {
    let mut line = c_bytes(s).to_vec();
    line.push(b'\n');
    write_counted(stdout(), &line)
}

/// CES's `probprint(x)`: a distribution in the list syntax of its constants, on a line of its
/// own, through the same buffered stdout as `printf`.
pub fn probprint(value: &dyn std::fmt::Display) -> i32 {
    write_counted(stdout(), format!("{value}\n").as_bytes())
}

/// Like glibc, returns 1 on success.
pub fn fputs(s: *const i8, stream: *mut FILE) -> i32 {
    match write_counted(stream, c_bytes(s)) {
        EOF => EOF,
        _ => 1,
    }
}

/// Writes `c` converted to `unsigned char`, which is also the value returned.
pub fn fputc(c: i32, stream: *mut FILE) -> i32 {
    let byte = c as u8;
    match write_counted(stream, &[byte]) {
        EOF => EOF,
        _ => i32::from(byte),
    }
}

pub fn putc(c: i32, stream: *mut FILE) -> i32 {
    fputc(c, stream)
}

pub fn putchar(c: i32) -> i32 {
    fputc(c, stdout())
}

/// Reads one byte from stdin, or `EOF`. A terminal stdout is flushed first so prompts show
/// before the program blocks, as glibc does for line-buffered streams.
fn read_stdin_byte() -> i32 {
    if stdout_is_terminal() {
        fflush(stdout());
    }
    let mut input = io::stdin().lock();
    match input.fill_buf() {
        Ok([first, ..]) => {
            let c = i32::from(*first);
            input.consume(1);
            c
        }
        _ => EOF,
    }
}

pub fn fgetc(stream: *mut FILE) -> i32 {
    match stream_of(stream) {
        Some(Stream::Stdin) => read_stdin_byte(),
        _ => EOF,
    }
}

pub fn getc(stream: *mut FILE) -> i32 {
    fgetc(stream)
}

pub fn getchar() -> i32 {
    read_stdin_byte()
}

/// Reads up to `n - 1` bytes, stopping after a newline, and NUL-terminates. Returns `buf`, or
/// null if end of file comes before any byte (or `n < 1`).
pub fn fgets(buf: *mut i8, n: i32, stream: *mut FILE) -> *mut i8 {
    if n < 1 {
        return ptr::null_mut();
    }
    let mut len = 0;
    while len < (n - 1) as usize {
        let c = fgetc(stream);
        if c == EOF {
            break;
        }
        // SAFETY: buf has room for n bytes (C contract) and len < n - 1.
        unsafe { *buf.add(len) = c as i8 };
        len += 1;
        if c == i32::from(b'\n') {
            break;
        }
    }
    if len == 0 && n > 1 {
        return ptr::null_mut();
    }
    // SAFETY: len <= n - 1.
    unsafe { *buf.add(len) = 0 };
    buf
}

#[cfg(test)]
mod tests {
    use super::*;

    fn text(buf: &[i8]) -> String {
        String::from_utf8(c_bytes(buf.as_ptr()).to_vec()).unwrap()
    }

    #[test]
    fn streams_are_distinct_and_recognised() {
        assert!(!stdin().is_null());
        assert_ne!(stdin(), stdout());
        assert_ne!(stdout(), stderr());
        assert_eq!(stream_of(stdout()), Some(Stream::Stdout));
        assert_eq!(stream_of(stderr()), Some(Stream::Stderr));
        assert_eq!(stream_of(stdin()), Some(Stream::Stdin));
        assert_eq!(stream_of(ptr::null_mut()), None);
    }

    #[test]
    fn string_formatting() {
        let mut buf = [0x55i8; 32];
        let n = sprintf(
            buf.as_mut_ptr(),
            c"%d-%s".as_ptr(),
            &[42.into(), c"ab".as_ptr().into()],
        );
        assert_eq!((n, text(&buf).as_str()), (5, "42-ab"));
        let n = snprintf(buf.as_mut_ptr(), 4, c"%d".as_ptr(), &[123456.into()]);
        assert_eq!((n, text(&buf).as_str()), (6, "123"));
        buf[0] = 0x55;
        assert_eq!(snprintf(buf.as_mut_ptr(), 0, c"abc".as_ptr(), &[]), 3);
        assert_eq!(buf[0], 0x55, "n = 0 writes nothing");
        assert_eq!(
            snprintf(ptr::null_mut(), 0, c"%5d".as_ptr(), &[1.into()]),
            5
        );
    }

    #[test]
    fn writes_to_standard_streams() {
        assert_eq!(fprintf(stderr(), c"%s".as_ptr(), &[c"".as_ptr().into()]), 0);
        assert_eq!(fputs(c"".as_ptr(), stderr()), 1);
        assert_eq!(fputc(0x100 + i32::from(b'\n'), stderr()), 10);
        assert_eq!(fputs(c"x".as_ptr(), stdin()), EOF, "stdin is not writable");
        assert_eq!(fprintf(ptr::null_mut(), c"x".as_ptr(), &[]), EOF);
        assert_eq!(fflush(ptr::null_mut()), 0);
        assert_eq!(fgetc(stdout()), EOF, "stdout is not readable");
        let mut buf = [0i8; 4];
        assert!(fgets(buf.as_mut_ptr(), 0, stdin()).is_null());
        assert_eq!(fgets(buf.as_mut_ptr(), 1, stdout()), buf.as_mut_ptr());
        assert_eq!(buf[0], 0, "n = 1 stores just the terminator");
    }
}
