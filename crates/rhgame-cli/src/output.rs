//! Writing result files without partial output: everything is rendered in
//! memory first, then each file is written under a temporary name in the
//! output directory and renamed into place.

use std::fs;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};

/// A set of files to write into one directory.
#[derive(Debug, Default)]
pub struct Output {
    files: Vec<(String, Vec<u8>)>,
}

impl Output {
    /// Adds a file (name relative to the output directory).
    pub fn add(&mut self, name: &str, contents: Vec<u8>) {
        self.files.push((name.to_string(), contents));
    }

    /// Writes every file into `dir` (created if missing): first all under
    /// temporary names, then renamed, so a failed write leaves no file of
    /// this run behind.
    pub fn commit(self, dir: &Path) -> Result<Vec<PathBuf>> {
        fs::create_dir_all(dir).with_context(|| format!("cannot create output directory {}", dir.display()))?;
        let mut staged = Vec::new();
        for (name, contents) in &self.files {
            let tmp = dir.join(format!(".{name}.tmp-{}", std::process::id()));
            if let Err(err) = fs::write(&tmp, contents) {
                for (t, _) in &staged {
                    let _ = fs::remove_file(t);
                }
                let _ = fs::remove_file(&tmp);
                return Err(err).with_context(|| format!("cannot write {}", tmp.display()));
            }
            staged.push((tmp, dir.join(name)));
        }
        let mut written = Vec::new();
        for (tmp, target) in staged {
            fs::rename(&tmp, &target).with_context(|| format!("cannot move {} into place", target.display()))?;
            written.push(target);
        }
        Ok(written)
    }
}
