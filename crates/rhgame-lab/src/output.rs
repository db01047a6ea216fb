//! Writing result files without partial output: everything is rendered in
//! memory first, then each file is written under a temporary name in the
//! output directory and renamed into place.

use std::fs;
use std::path::{Path, PathBuf};

use crate::LabError;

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
    /// this run behind. Returns the paths written, in the order added.
    ///
    /// # Errors
    /// [`LabError::Io`] naming the directory or file that could not be
    /// created, written or moved into place.
    pub fn commit(self, dir: &Path) -> Result<Vec<PathBuf>, LabError> {
        fs::create_dir_all(dir)
            .map_err(|e| LabError::io(format!("cannot create output directory {}", dir.display()), e))?;
        let mut staged = Vec::new();
        for (name, contents) in &self.files {
            let tmp = dir.join(format!(".{name}.tmp-{}", std::process::id()));
            if let Err(err) = fs::write(&tmp, contents) {
                for (t, _) in &staged {
                    let _ = fs::remove_file(t);
                }
                let _ = fs::remove_file(&tmp);
                return Err(LabError::io(format!("cannot write {}", tmp.display()), err));
            }
            staged.push((tmp, dir.join(name)));
        }
        let mut written = Vec::new();
        for (tmp, target) in staged {
            fs::rename(&tmp, &target)
                .map_err(|e| LabError::io(format!("cannot move {} into place", target.display()), e))?;
            written.push(target);
        }
        Ok(written)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_every_file_or_names_what_failed() {
        let tmp = tempfile::tempdir().unwrap();
        let dir = tmp.path().join("out");
        let mut out = Output::default();
        out.add("a.csv", b"a\n".to_vec());
        out.add("b.svg", b"<svg/>".to_vec());
        let written = out.commit(&dir).unwrap();
        assert_eq!(written, [dir.join("a.csv"), dir.join("b.svg")]);
        assert_eq!(fs::read(dir.join("a.csv")).unwrap(), b"a\n");
        assert_eq!(fs::read_dir(&dir).unwrap().count(), 2, "no temporary file is left");

        let file = tmp.path().join("file");
        fs::write(&file, "").unwrap();
        let err = Output::default().commit(&file.join("sub")).unwrap_err();
        assert!(
            err.to_string().starts_with(&format!("cannot create output directory {}: ", file.join("sub").display()))
        );
        assert!(!err.is_input());
    }
}
