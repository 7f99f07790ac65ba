//! Runtime library for programs compiled by `cesc`.
//!
//! [`libc`] is the C standard library subset the generated Rust calls; [`run_main`] and
//! [`run_main_with_args`] are the process entry points the generated `fn main` delegates to,
//! so that stdout is flushed and the C exit status is honoured.

pub mod learn;
pub mod libc;
pub mod options;
pub mod prob;
pub mod robot;

use core::ptr;

/// Includes the module that `cesc::build` generated from a CES file in the build script:
/// `include_ces!(controller);` declares `pub mod controller` from `$OUT_DIR/controller.rs`
/// (the file stem of `controller.ces`); `include_ces!(controller, "path/to/controller.rs")`
/// takes the file from elsewhere (`cesc::build::Config::out_dir`). Its functions are `pub`
/// Rust functions; a robot program's `main` is `run(&mut dyn Robot)`.
#[macro_export]
macro_rules! include_ces {
    ($module:ident) => {
        $crate::include_ces!(
            $module,
            concat!(env!("OUT_DIR"), "/", stringify!($module), ".rs")
        );
    };
    ($module:ident, $($path:tt)+) => {
        // Generated code keeps C's names and shapes; its warnings are cesc's to fix, not the
        // application's.
        #[allow(warnings, clippy::all, clippy::pedantic)]
        pub mod $module {
            include!($($path)+);
        }
    };
}

/// Runs C's `int main(void)`, flushes stdout and exits with its status. A panic (e.g. an
/// out-of-bounds access) still flushes what the program printed before it, then exits with
/// Rust's panic status 101. The runtime's own options are taken off the command line first
/// (see [`options`]).
pub fn run_main(main: fn() -> i32) -> ! {
    let options = options::parse(std::env::args_os().skip(1)).unwrap_or_else(options::usage);
    options.apply_before();
    finish(std::panic::catch_unwind(main))
}

/// Runs C's `int main(int argc, char **argv)` with the process arguments as NUL-terminated
/// strings (`argv[argc]` is null), then behaves like [`run_main`]. The strings are leaked:
/// like C's they live for the whole program.
pub fn run_main_with_args(main: fn(i32, *mut *mut i8) -> i32) -> ! {
    let mut args = std::env::args_os();
    let program = args.next();
    let options = options::parse(args).unwrap_or_else(options::usage);
    let mut argv: Vec<*mut i8> = program
        .into_iter()
        .chain(options.program_args.iter().cloned())
        .map(|arg| {
            let mut bytes = arg.into_encoded_bytes();
            bytes.push(0);
            Box::leak(bytes.into_boxed_slice())
                .as_mut_ptr()
                .cast::<i8>()
        })
        .collect();
    let argc = i32::try_from(argv.len()).expect("fewer than 2^31 arguments");
    argv.push(ptr::null_mut());
    let argv = Box::leak(argv.into_boxed_slice()).as_mut_ptr();
    options.apply_before();
    finish(std::panic::catch_unwind(|| main(argc, argv)))
}

fn finish(outcome: std::thread::Result<i32>) -> ! {
    libc::exit(outcome.unwrap_or(101))
}

#[cfg(test)]
mod tests {
    use super::libc;

    #[test]
    fn facade_exposes_the_c_names() {
        let len: fn(*const i8) -> u64 = libc::strlen;
        assert_eq!(len(c"abc".as_ptr()), 3);
        assert_eq!(libc::abs(-3), 3);
        assert_eq!(libc::sqrt(4.0), 2.0);
        assert_eq!(libc::toupper(i32::from(b'q')), i32::from(b'Q'));
        assert_eq!(libc::RAND_MAX, i32::MAX);
        assert_eq!(libc::EOF, -1);
        assert!(!libc::stdout().is_null());
    }
}
