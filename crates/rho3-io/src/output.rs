//! Outputs written all or none: each file goes to a hidden temporary file in its target's
//! directory (`.rho3-*.tmp`), renamed onto the target only when everything has been written.
//!
//! [`check_path`] tells before any work whether a path can be written, in the user's words
//! ("directory nodir does not exist"); [`Staged`] is one such file, [`Outputs`] a set of them
//! committed together.

use std::fs;
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

/// An output that cannot be written: the path as given and why.
#[derive(Debug, thiserror::Error)]
#[error("{file}: {problem}")]
pub struct OutputError {
    /// The path as the user gave it.
    pub file: String,
    /// Why it cannot be written.
    pub problem: Problem,
}

/// Why an output cannot be written.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Problem {
    /// The directory it would go into does not exist.
    #[error("directory {0} does not exist")]
    NoDirectory(String),
    /// Something on the way that is not a directory.
    #[error("{0} is not a directory")]
    NotADirectory(String),
    /// The path is a directory.
    #[error("is a directory")]
    IsADirectory,
    /// The file name does not end as the output needs.
    #[error("the file must end in {0}")]
    Extension(&'static str),
    /// The system refused.
    #[error("{0}")]
    Io(#[from] io::Error),
}

impl OutputError {
    /// An error of `path`.
    pub fn new(path: &Path, problem: impl Into<Problem>) -> OutputError {
        OutputError {
            file: path.display().to_string(),
            problem: problem.into(),
        }
    }
}

/// The directory a file `path` goes into (`.` for a bare name).
pub fn parent_dir(path: &Path) -> PathBuf {
    match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// Checks that `path` can be written as a file: its directory exists and it is not a
/// directory itself. `-` (standard output) always can.
pub fn check_path(path: &Path) -> Result<(), OutputError> {
    if path == Path::new("-") {
        return Ok(());
    }
    if path.is_dir() || path.as_os_str().to_string_lossy().ends_with('/') {
        return Err(OutputError::new(path, Problem::IsADirectory));
    }
    let dir = parent_dir(path);
    match fs::metadata(&dir) {
        Ok(m) if m.is_dir() => Ok(()),
        Ok(_) => Err(OutputError::new(
            path,
            Problem::NotADirectory(dir.display().to_string()),
        )),
        Err(e) if e.kind() == io::ErrorKind::NotFound => Err(OutputError::new(
            path,
            Problem::NoDirectory(dir.display().to_string()),
        )),
        Err(e) => Err(OutputError::new(path, e)),
    }
}

/// Checks that `path` ends in one of `exts` (lower case, no dot; case-insensitive); `what`
/// names them in the message (`.svg or .png`). Returns the extension found.
pub fn check_extension(
    path: &Path,
    exts: &[&'static str],
    what: &'static str,
) -> Result<&'static str, OutputError> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    exts.iter()
        .copied()
        .find(|e| ext.as_deref() == Some(*e))
        .ok_or_else(|| OutputError::new(path, Problem::Extension(what)))
}

/// One file being written: a temporary file beside its target, renamed onto it by
/// [`Staged::commit`]; dropped without `commit`, it leaves no file.
pub struct Staged {
    tmp: BufWriter<tempfile::NamedTempFile>,
    target: PathBuf,
}

impl Staged {
    /// Checks `path` ([`check_path`]) and creates the temporary file `.rho3-*.tmp`.
    pub fn create(path: &Path) -> Result<Staged, OutputError> {
        Self::with_suffix(path, ".tmp".into())
    }

    /// As [`Staged::create`], the temporary file ending in the target's extension too
    /// (`.rho3-*.tmp.png`), for encoders that choose the format by it.
    pub fn keeping_extension(path: &Path) -> Result<Staged, OutputError> {
        let ext = path
            .extension()
            .map_or(String::new(), |e| format!(".{}", e.to_string_lossy()));
        Self::with_suffix(path, format!(".tmp{ext}"))
    }

    fn with_suffix(path: &Path, suffix: String) -> Result<Staged, OutputError> {
        check_path(path)?;
        let mut b = tempfile::Builder::new();
        b.prefix(".rho3-").suffix(&suffix);
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            b.permissions(fs::Permissions::from_mode(0o644));
        }
        let tmp = b
            .tempfile_in(parent_dir(path))
            .map_err(|e| OutputError::new(path, e))?;
        Ok(Staged {
            tmp: BufWriter::with_capacity(1 << 16, tmp),
            target: path.to_path_buf(),
        })
    }

    /// The temporary file's path, for writers that open a file by name (the PNG encoder).
    pub fn temp_path(&self) -> &Path {
        self.tmp.get_ref().path()
    }

    /// The target.
    pub fn target(&self) -> &Path {
        &self.target
    }

    /// An error of this output's target.
    pub fn error(&self, e: io::Error) -> OutputError {
        OutputError::new(&self.target, e)
    }

    /// Flushes, syncs and renames the temporary file onto the target.
    pub fn commit(self) -> Result<(), OutputError> {
        let target = self.target;
        let err = |e: io::Error| OutputError::new(&target, e);
        let tmp = self.tmp.into_inner().map_err(|e| err(e.into_error()))?;
        tmp.as_file().sync_all().map_err(err)?;
        tmp.persist(&target).map_err(|e| err(e.error))?;
        Ok(())
    }
}

impl Write for Staged {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        self.tmp.write(buf)
    }
    fn write_all(&mut self, buf: &[u8]) -> io::Result<()> {
        self.tmp.write_all(buf)
    }
    fn flush(&mut self) -> io::Result<()> {
        self.tmp.flush()
    }
}

/// An output that is a file ([`Staged`]) or standard output (`None` or `-`).
pub enum Output {
    /// Standard output.
    Stdout(BufWriter<io::Stdout>),
    /// A file.
    File(Staged),
}

impl Output {
    /// Creates the output (for a file: checks the path and creates its temporary file).
    pub fn create(path: Option<&Path>) -> Result<Output, OutputError> {
        match path {
            None => Ok(Output::Stdout(BufWriter::new(io::stdout()))),
            Some(p) if p == Path::new("-") => Ok(Output::Stdout(BufWriter::new(io::stdout()))),
            Some(p) => Staged::create(p).map(Output::File),
        }
    }

    /// The name messages use: the path, or `<stdout>`.
    pub fn name(&self) -> String {
        match self {
            Output::Stdout(_) => "<stdout>".into(),
            Output::File(s) => s.target.display().to_string(),
        }
    }

    /// Flushes and, for a file, renames the temporary file onto the target.
    pub fn commit(self) -> Result<(), OutputError> {
        match self {
            Output::Stdout(mut w) => w
                .flush()
                .map_err(|e| OutputError::new(Path::new("<stdout>"), e)),
            Output::File(s) => s.commit(),
        }
    }
}

impl Write for Output {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        match self {
            Output::Stdout(w) => w.write(buf),
            Output::File(w) => w.write(buf),
        }
    }
    fn write_all(&mut self, buf: &[u8]) -> io::Result<()> {
        match self {
            Output::Stdout(w) => w.write_all(buf),
            Output::File(w) => w.write_all(buf),
        }
    }
    fn flush(&mut self) -> io::Result<()> {
        match self {
            Output::Stdout(w) => w.flush(),
            Output::File(w) => w.flush(),
        }
    }
}

/// Files written together: every path is checked and staged when it is added, and
/// [`Outputs::commit`] renames them all at the end, so a failure before it leaves none.
#[derive(Default)]
pub struct Outputs {
    staged: Vec<Staged>,
}

impl Outputs {
    /// No file yet.
    pub fn new() -> Outputs {
        Outputs::default()
    }

    /// Checks and stages `path`; returns its index for [`Outputs::get`].
    pub fn add(&mut self, path: &Path) -> Result<usize, OutputError> {
        self.staged.push(Staged::create(path)?);
        Ok(self.staged.len() - 1)
    }

    /// Checks and stages `path`, its temporary file keeping the extension
    /// ([`Staged::keeping_extension`]).
    pub fn add_keeping_extension(&mut self, path: &Path) -> Result<usize, OutputError> {
        self.staged.push(Staged::keeping_extension(path)?);
        Ok(self.staged.len() - 1)
    }

    /// The staged file `i`.
    pub fn get(&mut self, i: usize) -> &mut Staged {
        &mut self.staged[i]
    }

    /// Writes `bytes` into the staged file `i`.
    pub fn write(&mut self, i: usize, bytes: &[u8]) -> Result<(), OutputError> {
        let s = &mut self.staged[i];
        s.write_all(bytes)
            .map_err(|e| OutputError::new(&s.target, e))
    }

    /// Renames every staged file onto its target.
    pub fn commit(self) -> Result<(), OutputError> {
        for s in self.staged {
            s.commit()?;
        }
        Ok(())
    }
}

/// Writes `bytes` to `path` all or nothing.
pub fn write_file(path: &Path, bytes: &[u8]) -> Result<(), OutputError> {
    let mut s = Staged::create(path)?;
    s.write_all(bytes).map_err(|e| s.error(e))?;
    s.commit()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_staged_file_is_left_only_when_committed() {
        let dir = tempfile::tempdir().unwrap();
        let target = dir.path().join("out.csv");
        let mut o = Output::create(Some(&target)).unwrap();
        o.write_all(b"x\n").unwrap();
        drop(o);
        assert_eq!(fs::read_dir(dir.path()).unwrap().count(), 0);
        let mut o = Output::create(Some(&target)).unwrap();
        o.write_all(b"y\n").unwrap();
        o.commit().unwrap();
        assert_eq!(fs::read_to_string(&target).unwrap(), "y\n");
        assert_eq!(fs::read_dir(dir.path()).unwrap().count(), 1);
    }

    #[test]
    fn paths_are_checked_in_the_users_words() {
        let dir = tempfile::tempdir().unwrap();
        let d = dir.path().display().to_string();
        let e = check_path(&dir.path().join("nodir/x.png")).unwrap_err();
        assert_eq!(
            e.to_string(),
            format!("{d}/nodir/x.png: directory {d}/nodir does not exist")
        );
        assert_eq!(
            check_path(dir.path()).unwrap_err().to_string(),
            format!("{d}: is a directory")
        );
        fs::write(dir.path().join("f"), "").unwrap();
        assert_eq!(
            check_path(&dir.path().join("f/x")).unwrap_err().to_string(),
            format!("{d}/f/x: {d}/f is not a directory")
        );
        assert!(check_path(&dir.path().join("ok.csv")).is_ok());
        assert_eq!(
            check_extension(Path::new("a.JPG"), &["svg", "png"], ".svg or .png")
                .unwrap_err()
                .to_string(),
            "a.JPG: the file must end in .svg or .png"
        );
        assert_eq!(
            check_extension(Path::new("a.PNG"), &["svg", "png"], ".svg or .png").unwrap(),
            "png"
        );
    }

    #[test]
    fn outputs_are_all_or_none() {
        let dir = tempfile::tempdir().unwrap();
        let mut o = Outputs::new();
        let a = o.add(&dir.path().join("a.csv")).unwrap();
        o.write(a, b"a").unwrap();
        assert!(o.add(&dir.path().join("no/b.csv")).is_err());
        drop(o);
        assert_eq!(fs::read_dir(dir.path()).unwrap().count(), 0);
        let mut o = Outputs::new();
        let a = o.add(&dir.path().join("a.csv")).unwrap();
        let b = o.add(&dir.path().join("b.csv")).unwrap();
        o.write(a, b"a").unwrap();
        o.write(b, b"b").unwrap();
        o.commit().unwrap();
        assert_eq!(fs::read_dir(dir.path()).unwrap().count(), 2);
    }
}
