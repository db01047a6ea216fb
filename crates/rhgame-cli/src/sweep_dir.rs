//! The layout of a sweep directory that several commands read: its
//! manifest `sweep.json` and the `cases/C/` directories of the case
//! reports.

use std::fs;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use rhgame::sweep::results::Manifest;

/// The manifest's file name in a sweep directory.
pub const MANIFEST: &str = "sweep.json";

/// The subdirectory of a sweep directory that holds the case directories.
pub const CASES_DIR: &str = "cases";

/// The directory of case `case` in the sweep directory `dir`.
#[must_use]
pub fn case_dir(dir: &Path, case: u64) -> PathBuf {
    dir.join(CASES_DIR).join(case.to_string())
}

/// The manifest stored in `dir`, if any.
pub fn read_manifest(dir: &Path) -> Result<Option<Manifest>> {
    let path = dir.join(MANIFEST);
    match fs::read_to_string(&path) {
        Ok(text) => Ok(Some(Manifest::from_json(&text, &path.display().to_string())?)),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
        Err(e) => Err(e).with_context(|| format!("cannot read {}", path.display())),
    }
}
