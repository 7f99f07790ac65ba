//! Saving and loading trained parameters: a versioned JSON file, written atomically.

use std::fs;
use std::io::Write;
use std::path::Path;

use serde::{Deserialize, Serialize};

use super::error::LearnError;
use super::registry::{self, Config, Elem, FaKind, Standardiser};

const FORMAT: &str = "ces-params";
const VERSION: u64 = 1;

/// One approximator as stored: its configuration, parameters and input standardisation.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Saved {
    pub name: String,
    pub kind: FaKind,
    pub in_dim: usize,
    pub in_elem: Elem,
    pub out_dim: usize,
    pub out_elem: Elem,
    pub extra: Vec<f64>,
    pub params: Vec<f64>,
    pub standardiser: Standardiser,
}

impl Saved {
    /// A configured approximator as it stands (`None` if not configured).
    fn of(a: &registry::Approximator) -> Option<Saved> {
        let c = a.config.as_ref()?;
        Some(Saved {
            name: a.name.clone(),
            kind: c.kind,
            in_dim: c.in_dim,
            in_elem: c.in_elem,
            out_dim: c.out_dim,
            out_elem: c.out_elem,
            extra: c.extra.clone(),
            params: a.params.clone(),
            standardiser: a.standardiser.clone(),
        })
    }

    /// The configuration this entry was saved under.
    pub fn config(&self) -> Result<Config, LearnError> {
        Config::new(
            &self.name,
            self.kind,
            self.in_dim,
            self.in_elem,
            self.out_dim,
            self.out_elem,
            &self.extra,
        )
    }

    /// Checks that the entry is complete for its own configuration.
    fn validate(&self) -> Result<(), String> {
        let config = self.config().map_err(|e| e.to_string())?;
        let expected = config.model.param_count();
        if self.params.len() != expected {
            return Err(format!(
                "'{}' has {} parameters, its configuration needs {expected}",
                self.name,
                self.params.len()
            ));
        }
        let s = &self.standardiser;
        if s.mean.len() != self.in_dim || s.m2.len() != self.in_dim {
            return Err(format!(
                "'{}' has a standardiser of the wrong size",
                self.name
            ));
        }
        if !s.weight.is_finite() || s.weight < 0.0 || s.m2.iter().any(|m| *m < 0.0) {
            return Err(format!("'{}' has an invalid standardiser", self.name));
        }
        Ok(())
    }
}

#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    format: String,
    version: u64,
    approximators: Vec<Saved>,
}

/// Writes the parameters of every configured approximator (and of loaded ones not configured
/// yet) to `path`: first to a temporary file in the same directory, then renamed over `path`,
/// so a crash leaves the old file or the new one, never a mix.
pub fn save_params(path: impl AsRef<Path>) -> Result<(), LearnError> {
    let path = path.as_ref();
    let file = registry::with(|r| {
        let mut approximators: Vec<Saved> = r.fas.iter().filter_map(Saved::of).collect();
        let mut pending: Vec<&Saved> = r.pending.values().collect();
        pending.sort_by(|a, b| a.name.cmp(&b.name));
        approximators.extend(pending.into_iter().cloned());
        File {
            format: FORMAT.to_owned(),
            version: VERSION,
            approximators,
        }
    });
    let text = serde_json::to_string_pretty(&file).expect("parameters serialise");
    let io = |e: std::io::Error| LearnError::Io {
        path: path.display().to_string(),
        message: e.to_string(),
    };
    let name = path.file_name().ok_or_else(|| LearnError::Io {
        path: path.display().to_string(),
        message: "not a file name".into(),
    })?;
    let temp = path.with_file_name(format!(
        ".{}.{}.tmp",
        name.to_string_lossy(),
        std::process::id()
    ));
    let written = (|| {
        let mut f = fs::File::create(&temp)?;
        f.write_all(text.as_bytes())?;
        f.sync_all()?;
        fs::rename(&temp, path)
    })();
    if let Err(e) = written {
        // Best effort: the temporary file may not even exist.
        let _ = fs::remove_file(&temp);
        return Err(io(e));
    }
    Ok(())
}

/// One configured approximator's parameters and input standardisation, kept in memory (a
/// training workflow keeps the best epoch's without writing a file per epoch).
#[derive(Clone, Debug)]
pub struct Snapshot(Saved);

/// The current state of the configured approximator `name`, if there is one.
pub fn snapshot(name: &str) -> Option<Snapshot> {
    registry::with(|r| Saved::of(r.get(r.find(name)?)).map(Snapshot))
}

/// Puts a [`snapshot`] back (momentum restarts from zero). The approximator must still be
/// configured as it was.
pub fn restore(snapshot: &Snapshot) -> Result<(), LearnError> {
    let saved = &snapshot.0;
    registry::with(|r| match r.find(&saved.name) {
        Some(fa) => r.get_mut(fa).adopt(saved),
        None => Err(LearnError::NotConfigured {
            name: saved.name.clone(),
        }),
    })
}

/// Reads parameters saved by [`save_params`]. Each entry goes to the approximator of its name:
/// at once if that is configured (the configuration must match), else when it is configured.
/// Nothing is applied unless the whole file is valid and every configured match fits.
pub fn load_params(path: impl AsRef<Path>) -> Result<(), LearnError> {
    let path = path.as_ref();
    let shown = path.display().to_string();
    let format = |reason: String| LearnError::Format {
        path: shown.clone(),
        reason,
    };
    let text = fs::read_to_string(path).map_err(|e| LearnError::Io {
        path: shown.clone(),
        message: e.to_string(),
    })?;
    // Format and version first, so a newer file is reported as such, not as a field error.
    let value: serde_json::Value =
        serde_json::from_str(&text).map_err(|e| format(e.to_string()))?;
    if value.get("format").and_then(|f| f.as_str()) != Some(FORMAT) {
        return Err(format(format!("no \"format\": \"{FORMAT}\"")));
    }
    match value.get("version").and_then(|v| v.as_u64()) {
        Some(VERSION) => {}
        Some(v) => {
            return Err(format(format!(
                "version {v}; this runtime reads version {VERSION}"
            )))
        }
        None => return Err(format("no version".into())),
    }
    let file: File = serde_json::from_value(value).map_err(|e| format(e.to_string()))?;
    for saved in &file.approximators {
        saved.validate().map_err(format)?;
    }
    registry::with(|r| {
        let (mut now, mut later) = (Vec::new(), Vec::new());
        for saved in file.approximators {
            match r.find(&saved.name) {
                Some(fa) if r.get(fa).config.is_some() => now.push((fa, saved)),
                _ => later.push(saved),
            }
        }
        for (fa, saved) in &now {
            let a = r.get(*fa);
            let (theirs, ours) = (saved.config()?, a.config()?);
            if theirs != *ours {
                return Err(LearnError::Mismatch {
                    name: a.name.clone(),
                    saved: theirs.to_string(),
                    configured: ours.to_string(),
                });
            }
        }
        for (fa, saved) in &now {
            r.get_mut(*fa).adopt(saved)?;
        }
        for saved in later {
            r.pending.insert(saved.name.clone(), saved);
        }
        Ok(())
    })
}
