//! Shared helpers of the cross-crate tests under `tests/` (golden files, layout dump).
#![deny(missing_docs)]

use std::path::PathBuf;

/// The repository root (where the workspace `Cargo.toml` is).
pub fn repo_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

pub mod bits;
pub mod csv;
pub mod md;
