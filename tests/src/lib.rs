//! Whole-system tests: they start the project's binaries and Python adapters
//! as processes, as a user would. This library holds what the tests share:
//! where the built binaries and the Python environment are.
//!
//! The binaries are the release build of the workspace (`make test` builds
//! it first); a test that cannot find one says how to build it.

use std::path::{Path, PathBuf};

/// The repository root.
pub fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_default()
}

/// The path of a workspace binary built in the same profile as this test,
/// or an error saying how to build it.
pub fn binary(name: &str) -> Result<PathBuf, String> {
    // The test executable is target/<profile>/deps/<name>-<hash>.
    let exe = std::env::current_exe().map_err(|e| e.to_string())?;
    let profile_dir = exe
        .parent()
        .and_then(Path::parent)
        .ok_or_else(|| format!("unexpected test path {}", exe.display()))?;
    let path = profile_dir.join(name);
    if path.is_file() {
        Ok(path)
    } else {
        Err(format!(
            "{} is missing: build it with `cargo build --release --workspace` (make test does)",
            path.display()
        ))
    }
}

/// The Python interpreter of the project's environment (`.venv/`).
pub fn python() -> Result<PathBuf, String> {
    let path = repo_root().join(".venv/bin/python");
    if path.is_file() {
        Ok(path)
    } else {
        Err(format!("{} is missing: run `make setup`", path.display()))
    }
}
