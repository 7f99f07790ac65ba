//! `cesc run`: builds generated Rust against `ces-runtime` with cargo and runs it.
//!
//! Each program gets a small cargo package in the cache directory; all of them share one target
//! directory, so the runtime is compiled once. Finished binaries are kept under a hash of
//! everything that affects them, so running an unchanged program again skips cargo entirely.

use std::hash::{DefaultHasher, Hash, Hasher};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::atomic::{AtomicUsize, Ordering};

#[derive(Clone, Debug, Default)]
pub struct RunOptions {
    /// Unoptimised build: compiles faster, runs slower.
    pub debug: bool,
    /// Show cargo's output even when the build succeeds.
    pub verbose: bool,
}

/// Why a program could not be built.
#[derive(Debug)]
pub struct BuildError(pub String);

/// Where cesc keeps packages and binaries: `$CESC_CACHE_DIR`, else the user's cache directory.
pub fn cache_dir() -> PathBuf {
    if let Some(dir) = std::env::var_os("CESC_CACHE_DIR") {
        return PathBuf::from(dir);
    }
    let base = std::env::var_os("XDG_CACHE_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cache")))
        .unwrap_or_else(std::env::temp_dir);
    base.join("cesc")
}

/// The runtime crate's directory: `$CES_RUNTIME_DIR`, else the one beside this compiler's sources.
pub fn runtime_dir() -> Result<PathBuf, BuildError> {
    let dir = std::env::var_os("CES_RUNTIME_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../ces-runtime"));
    dir.canonicalize().map_err(|e| {
        BuildError(format!(
            "cannot find the runtime crate at {}: {e} (set CES_RUNTIME_DIR)",
            dir.display()
        ))
    })
}

/// The default world of robot programs: `programs/worlds/corridor.toml` of this repository.
pub fn default_world() -> Option<PathBuf> {
    let world = runtime_dir().ok()?.join("../programs/worlds/corridor.toml");
    world.canonicalize().ok()
}

/// Builds (or finds in the cache) the executable for `rust_source` and returns its path.
pub fn build(rust_source: &str, options: &RunOptions) -> Result<PathBuf, BuildError> {
    let runtime = runtime_dir()?;
    let cache = cache_dir();
    let mut hasher = DefaultHasher::new();
    (rust_source, options.debug, env!("CARGO_PKG_VERSION")).hash(&mut hasher);
    fingerprint(&runtime, &mut hasher);
    let key = format!("{:016x}", hasher.finish());
    let binary = cache.join("bin").join(&key);
    if binary.exists() {
        return Ok(binary);
    }
    let package = cache.join("packages").join(&key);
    let io = |e: std::io::Error| {
        BuildError(format!(
            "cannot write to the cache directory {}: {e}",
            cache.display()
        ))
    };
    std::fs::create_dir_all(package.join("src")).map_err(io)?;
    std::fs::create_dir_all(cache.join("bin")).map_err(io)?;
    let name = format!("ces-program-{key}");
    let manifest = format!(
        "[package]\nname = \"{name}\"\nversion = \"0.1.0\"\nedition = \"2021\"\n\n[dependencies]\nces-runtime = {{ path = {:?} }}\n\n[profile.release]\nopt-level = 3\n\n[workspace]\n",
        runtime.display().to_string()
    );
    write_whole(&package.join("Cargo.toml"), &manifest).map_err(io)?;
    // The workspace's lock file pins the runtime's dependencies, so builds work offline.
    write_whole(
        &package.join("Cargo.lock"),
        include_str!("../../Cargo.lock"),
    )
    .map_err(io)?;
    write_whole(&package.join("src/main.rs"), rust_source).map_err(io)?;
    let target = cache.join("target");
    let mut log = String::new();
    let mut built = false;
    for offline in [true, false] {
        let mut cargo = Command::new(std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into()));
        cargo
            .arg("build")
            .arg("--manifest-path")
            .arg(package.join("Cargo.toml"));
        cargo
            .arg("--target-dir")
            .arg(&target)
            .args(["--message-format", "short"]);
        if !options.debug {
            cargo.arg("--release");
        }
        if offline {
            cargo.arg("--offline");
        }
        let output = cargo
            .output()
            .map_err(|e| BuildError(format!("cannot run cargo: {e}")))?;
        log.push_str(&String::from_utf8_lossy(&output.stderr));
        if output.status.success() {
            built = true;
            break;
        }
    }
    if options.verbose || !built {
        eprint!("{log}");
    }
    if !built {
        return Err(BuildError("the generated Rust did not compile (this is a bug in cesc; the messages above say where)".into()));
    }
    let profile = if options.debug { "debug" } else { "release" };
    let produced = target.join(profile).join(&name);
    // Copy, then rename: a concurrent run never sees a half-written binary.
    let partial = partial_path(&binary);
    std::fs::copy(&produced, &partial).map_err(io)?;
    std::fs::rename(&partial, &binary).map_err(io)?;
    Ok(binary)
}

/// Writes `contents` to a file of its own, then renames it to `path`: two `cesc run`s of one
/// program share its package, and a plain write would let one's cargo read the other's
/// half-written `main.rs`.
fn write_whole(path: &Path, contents: &str) -> std::io::Result<()> {
    let partial = partial_path(path);
    std::fs::write(&partial, contents)?;
    std::fs::rename(&partial, path)
}

/// A name beside `path` that no other writer uses: this process's id and a count of its
/// writes (threads of one process write too).
fn partial_path(path: &Path) -> PathBuf {
    static WRITES: AtomicUsize = AtomicUsize::new(0);
    let writer = WRITES.fetch_add(1, Ordering::Relaxed);
    path.with_extension(format!("{}-{writer}.partial", std::process::id()))
}

/// Sizes and modification times of the runtime's sources: a changed runtime means a rebuild.
fn fingerprint(dir: &Path, hasher: &mut DefaultHasher) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    let mut entries: Vec<_> = entries.flatten().collect();
    entries.sort_by_key(|e| e.file_name());
    for entry in entries {
        let path = entry.path();
        if path.file_name().is_some_and(|n| n == "target") {
            continue;
        }
        if path.is_dir() {
            fingerprint(&path, hasher);
        } else if let Ok(meta) = entry.metadata() {
            (path.to_string_lossy(), meta.len(), meta.modified().ok()).hash(hasher);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::write_whole;

    /// Two runs of one program write the same package at once; whoever reads `main.rs` must
    /// see one writer's whole file, never a truncated one.
    #[test]
    fn a_reader_never_sees_a_half_written_file() {
        let dir = std::env::temp_dir().join(format!("cesc-write-whole-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("main.rs");
        let contents = ["fn main() {}\n".repeat(20_000), "// x\n".repeat(50_000)];
        write_whole(&path, &contents[0]).unwrap();
        std::thread::scope(|scope| {
            for text in &contents {
                scope.spawn(|| {
                    for _ in 0..50 {
                        write_whole(&path, text).unwrap();
                    }
                });
            }
            for _ in 0..200 {
                let read = std::fs::read_to_string(&path).unwrap();
                assert!(contents.contains(&read), "read {} bytes", read.len());
            }
        });
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
