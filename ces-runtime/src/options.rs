//! The runtime's own command-line options, taken off a compiled program's arguments before its
//! `main` sees them (`cesc run --load-params …` passes them on):
//!
//! - `--ces-load-params=FILE`: approximators take their parameters from FILE when configured;
//! - `--ces-save-params=FILE`: the parameters are saved to FILE when the program ends;
//! - `--ces-seed=N`: the seed of parameter initialisation (default 0).
//!
//! Everything else, and everything after a `--ces--` separator, is the program's.

use std::ffi::OsString;
use std::sync::Mutex;

/// Where to save the parameters when the program ends, however it ends (`main` returning,
/// C's `exit`, a runtime fault): set once the options are applied.
static SAVE_AT_EXIT: Mutex<Option<OsString>> = Mutex::new(None);

#[derive(Debug, Default, PartialEq)]
pub struct Options {
    pub load_params: Option<OsString>,
    pub save_params: Option<OsString>,
    pub seed: Option<u64>,
    /// The arguments left for the program's `main`.
    pub program_args: Vec<OsString>,
}

pub fn parse(args: impl IntoIterator<Item = OsString>) -> Result<Options, String> {
    let mut options = Options::default();
    let mut args = args.into_iter();
    while let Some(arg) = args.next() {
        let Some(text) = arg.to_str().filter(|t| t.starts_with("--ces-")) else {
            options.program_args.push(arg);
            continue;
        };
        if text == "--ces--" {
            options.program_args.extend(args);
            break;
        }
        let (name, value) = text
            .split_once('=')
            .ok_or_else(|| format!("{text} needs =VALUE"))?;
        match name {
            "--ces-load-params" => options.load_params = Some(value.into()),
            "--ces-save-params" => options.save_params = Some(value.into()),
            "--ces-seed" => {
                let seed = value.parse().map_err(|_| {
                    format!("--ces-seed needs a non-negative integer, not {value:?}")
                })?;
                options.seed = Some(seed);
            }
            _ => return Err(format!("unknown runtime option {name}")),
        }
    }
    Ok(options)
}

/// A bad runtime option ends the program before it starts, as a C program's bad usage would.
pub fn usage(message: String) -> Options {
    eprintln!("runtime option error: {message}");
    std::process::exit(2)
}

impl Options {
    /// Sets up the process of a generated program before its `main` runs: faults end it as
    /// C would, and the options take effect.
    pub fn apply_before(&self) {
        crate::prob::set_exit_on_fault(true);
        if let Some(seed) = self.seed {
            crate::learn::set_seed(seed);
        }
        if let Some(path) = &self.load_params {
            if let Err(e) = crate::learn::load_params(path) {
                eprintln!(
                    "cannot load parameters from {}: {e}",
                    path.to_string_lossy()
                );
                std::process::exit(70);
            }
        }
        *SAVE_AT_EXIT.lock().unwrap_or_else(|e| e.into_inner()) = self.save_params.clone();
    }
}

/// Saves the parameters if `--ces-save-params` asked for it; called once, on the way out.
pub fn save_at_exit() {
    let path = SAVE_AT_EXIT
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .take();
    if let Some(path) = path {
        if let Err(e) = crate::learn::save_params(&path) {
            eprintln!("cannot save parameters to {}: {e}", path.to_string_lossy());
            std::process::exit(70);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(list: &[&str]) -> Vec<OsString> {
        list.iter().map(OsString::from).collect()
    }

    #[test]
    fn runtime_options_are_taken_off_the_program_arguments() {
        let o = parse(args(&[
            "a",
            "--ces-seed=7",
            "--ces-save-params=p.json",
            "b",
        ]))
        .unwrap();
        assert_eq!(o.seed, Some(7));
        assert_eq!(o.save_params, Some("p.json".into()));
        assert_eq!(o.program_args, args(&["a", "b"]));
        let o = parse(args(&["--ces--", "--ces-seed=1"])).unwrap();
        assert_eq!(o.program_args, args(&["--ces-seed=1"]));
        assert!(parse(args(&["--ces-seed=x"]))
            .unwrap_err()
            .contains("non-negative"));
        assert!(parse(args(&["--ces-bogus=1"]))
            .unwrap_err()
            .contains("unknown"));
    }
}
