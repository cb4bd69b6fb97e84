//! Streaming CSV: a line reader with row-numbered errors, the point-file headers, and an
//! output that is written to a temporary file and renamed into place at the end.
//!
//! The format is the one shared with the Pascal golden driver: a header line, then one row
//! per line, fields separated by `,` with no quoting (ids are tokens `[A-Za-z0-9_.+-]+`).
//! Lines end with `\n`; a `\r` before it and blanks around a field are ignored on input, and
//! blank lines are skipped.

use std::fmt;
use std::fs::File;
use std::io::{self, BufRead, BufReader, BufWriter, Write};
use std::ops::Range;
use std::path::{Path, PathBuf};

/// An error reading a CSV file. Every one names the file, and the line and data row where
/// there is one.
#[derive(Debug)]
pub enum CsvError {
    /// The file could not be opened or read.
    Io {
        /// File name.
        file: String,
        /// Line being read (0: none yet).
        line: usize,
        /// Reason.
        source: io::Error,
    },
    /// The file has no header line.
    Empty {
        /// File name.
        file: String,
    },
    /// The header is not the one expected.
    Header {
        /// File name.
        file: String,
        /// Line of the header.
        line: usize,
        /// What was expected.
        expected: String,
        /// What the file has.
        got: String,
    },
    /// A row with the wrong number of fields.
    Columns {
        /// File name.
        file: String,
        /// Line.
        line: usize,
        /// Data row (1 = the first row after the header).
        row: usize,
        /// Fields the header has.
        expected: usize,
        /// Fields the row has.
        got: usize,
    },
    /// A field that is not what its column holds.
    Field {
        /// File name.
        file: String,
        /// Line.
        line: usize,
        /// Data row.
        row: usize,
        /// Column name.
        column: String,
        /// What the column holds: `a number`, `an integer`, `an id token`.
        want: &'static str,
        /// The field.
        value: String,
    },
    /// The same id twice in one file.
    DuplicateId {
        /// File name.
        file: String,
        /// Line.
        line: usize,
        /// Data row.
        row: usize,
        /// The id.
        id: String,
    },
}

impl fmt::Display for CsvError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CsvError::Io {
                file,
                line: 0,
                source,
            } => write!(f, "{file}: {source}"),
            CsvError::Io { file, line, source } => write!(f, "{file}:{line}: {source}"),
            CsvError::Empty { file } => write!(f, "{file}: empty file, no header line"),
            CsvError::Header {
                file,
                line,
                expected,
                got,
            } => write!(f, "{file}:{line}: header: expected {expected}, got `{got}`"),
            CsvError::Columns {
                file,
                line,
                row,
                expected,
                got,
            } => write!(
                f,
                "{file}:{line}: row {row}: expected {expected} fields, got {got}"
            ),
            CsvError::Field {
                file,
                line,
                row,
                column,
                want,
                value,
            } => write!(
                f,
                "{file}:{line}: row {row}: column {column}: not {want}: `{value}`"
            ),
            CsvError::DuplicateId {
                file,
                line,
                row,
                id,
            } => {
                write!(f, "{file}:{line}: row {row}: duplicate id `{id}`")
            }
        }
    }
}

impl std::error::Error for CsvError {}

/// Where a row is: file, line and data row.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RowPos {
    /// Physical line (the header is line 1 unless blank lines precede it).
    pub line: usize,
    /// Data row, 1-based.
    pub row: usize,
}

/// A CSV file read line by line: constant memory whatever its length.
pub struct CsvReader {
    name: String,
    inner: Box<dyn BufRead>,
    buf: String,
    fields: Vec<Range<usize>>,
    line: usize,
    row: usize,
    bytes: u64,
    /// The header's field names, trimmed.
    pub header: Vec<String>,
    header_line: usize,
}

/// `true` for an id token `[A-Za-z0-9_.+-]+`.
pub fn is_id_token(s: &str) -> bool {
    !s.is_empty()
        && s.bytes()
            .all(|b| b.is_ascii_alphanumeric() || matches!(b, b'_' | b'.' | b'+' | b'-'))
}

impl CsvReader {
    /// Opens `path` (`-` or `None` for standard input) and reads the header. Also returns the
    /// file's size when known, for a progress bar.
    pub fn open(path: Option<&Path>) -> Result<(CsvReader, Option<u64>), CsvError> {
        match path {
            None => Ok((Self::new("<stdin>", Box::new(io::stdin().lock()))?, None)),
            Some(p) if p == Path::new("-") => {
                Ok((Self::new("<stdin>", Box::new(io::stdin().lock()))?, None))
            }
            Some(p) => {
                let name = p.display().to_string();
                let io_err = |source| CsvError::Io {
                    file: name.clone(),
                    line: 0,
                    source,
                };
                let f = File::open(p).map_err(io_err)?;
                let size = f.metadata().ok().map(|m| m.len());
                let r = Self::new(&name, Box::new(BufReader::with_capacity(1 << 16, f)))?;
                Ok((r, size))
            }
        }
    }

    /// Reads the header from `inner`; `name` is the file name messages use.
    pub fn new(name: &str, inner: Box<dyn BufRead>) -> Result<CsvReader, CsvError> {
        let mut r = CsvReader {
            name: name.to_string(),
            inner,
            buf: String::new(),
            fields: Vec::new(),
            line: 0,
            row: 0,
            bytes: 0,
            header: Vec::new(),
            header_line: 0,
        };
        if !r.read_line()? {
            return Err(CsvError::Empty {
                file: r.name.clone(),
            });
        }
        r.header = (0..r.fields.len())
            .map(|i| r.field(i).to_string())
            .collect();
        r.header_line = r.line;
        Ok(r)
    }

    /// The next non-blank line into `buf`/`fields`; `false` at the end.
    fn read_line(&mut self) -> Result<bool, CsvError> {
        loop {
            self.buf.clear();
            let n = self
                .inner
                .read_line(&mut self.buf)
                .map_err(|source| CsvError::Io {
                    file: self.name.clone(),
                    line: self.line + 1,
                    source,
                })?;
            if n == 0 {
                return Ok(false);
            }
            self.line += 1;
            self.bytes += n as u64;
            let content = self.buf.trim_end_matches(['\n', '\r']);
            if content.trim().is_empty() {
                continue;
            }
            let end = content.len();
            self.fields.clear();
            let mut start = 0;
            for (i, b) in self.buf[..end].bytes().enumerate() {
                if b == b',' {
                    self.fields.push(start..i);
                    start = i + 1;
                }
            }
            self.fields.push(start..end);
            return Ok(true);
        }
    }

    /// Reads the next data row; `None` at the end of the file. A row whose field count is not
    /// the header's is an error.
    pub fn next_row(&mut self) -> Result<Option<RowPos>, CsvError> {
        if !self.read_line()? {
            return Ok(None);
        }
        self.row += 1;
        if self.fields.len() != self.header.len() {
            return Err(CsvError::Columns {
                file: self.name.clone(),
                line: self.line,
                row: self.row,
                expected: self.header.len(),
                got: self.fields.len(),
            });
        }
        Ok(Some(self.pos()))
    }

    /// Field `i` of the current line, trimmed.
    pub fn field(&self, i: usize) -> &str {
        self.fields
            .get(i)
            .map_or("", |r| self.buf[r.clone()].trim())
    }

    /// The position of the current row.
    pub fn pos(&self) -> RowPos {
        RowPos {
            line: self.line,
            row: self.row,
        }
    }

    /// The file name messages use.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Bytes read so far.
    pub fn bytes_read(&self) -> u64 {
        self.bytes
    }

    /// An error about field `i` of the current row.
    pub fn field_error(&self, i: usize, want: &'static str) -> CsvError {
        CsvError::Field {
            file: self.name.clone(),
            line: self.line,
            row: self.row,
            column: self.header.get(i).cloned().unwrap_or_default(),
            want,
            value: self.field(i).to_string(),
        }
    }

    /// Field `i` as a number.
    pub fn f64_at(&self, i: usize) -> Result<f64, CsvError> {
        crate::fmt::parse_f64(self.field(i)).ok_or_else(|| self.field_error(i, "a number"))
    }

    /// Field `i` as an integer.
    pub fn i64_at(&self, i: usize) -> Result<i64, CsvError> {
        crate::fmt::parse_i64(self.field(i)).ok_or_else(|| self.field_error(i, "an integer"))
    }

    /// Field `i` as an id token.
    pub fn id_at(&self, i: usize) -> Result<&str, CsvError> {
        let s = self.field(i);
        if is_id_token(s) {
            Ok(s)
        } else {
            Err(self.field_error(i, "an id token [A-Za-z0-9_.+-]+"))
        }
    }

    /// A header error.
    pub fn header_error(&self, expected: String) -> CsvError {
        CsvError::Header {
            file: self.name.clone(),
            line: self.header_line,
            expected,
            got: self.header.join(","),
        }
    }
}

/// `prefix1,...,prefixN`.
pub fn numbered(prefix: &str, n: usize) -> Vec<String> {
    (1..=n).map(|i| format!("{prefix}{i}")).collect()
}

/// The axis count N of a header `id,kin,A1..AN,B1..BN`, or `None` when it is not that.
pub fn point_header_axes(header: &[String], a: &str, b: &str) -> Option<usize> {
    let cols = header.len();
    if cols < 2 || (cols - 2) % 2 != 0 {
        return None;
    }
    let n = (cols - 2) / 2;
    if !(6..=20).contains(&n) {
        return None;
    }
    let want: Vec<String> = ["id".to_string(), "kin".to_string()]
        .into_iter()
        .chain(numbered(a, n))
        .chain(numbered(b, n))
        .collect();
    (header == want.as_slice()).then_some(n)
}

/// An output file written to a temporary file in the target's directory and renamed onto the
/// target by [`Output::commit`]; dropped without `commit`, it leaves no file. `None` or `-`
/// writes to standard output.
pub enum Output {
    /// Standard output.
    Stdout(BufWriter<io::Stdout>),
    /// A temporary file and its target.
    File(BufWriter<tempfile::NamedTempFile>, PathBuf),
}

impl Output {
    /// Creates the output.
    pub fn create(path: Option<&Path>) -> io::Result<Output> {
        match path {
            None => Ok(Output::Stdout(BufWriter::new(io::stdout()))),
            Some(p) if p == Path::new("-") => Ok(Output::Stdout(BufWriter::new(io::stdout()))),
            Some(p) => {
                let dir = match p.parent() {
                    Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
                    _ => PathBuf::from("."),
                };
                let mut b = tempfile::Builder::new();
                b.prefix(".rho3-").suffix(".tmp");
                #[cfg(unix)]
                {
                    use std::os::unix::fs::PermissionsExt;
                    b.permissions(std::fs::Permissions::from_mode(0o644));
                }
                let tmp = b.tempfile_in(dir)?;
                Ok(Output::File(
                    BufWriter::with_capacity(1 << 16, tmp),
                    p.to_path_buf(),
                ))
            }
        }
    }

    /// Flushes and, for a file, renames the temporary file onto the target.
    pub fn commit(self) -> io::Result<()> {
        match self {
            Output::Stdout(mut w) => w.flush(),
            Output::File(w, target) => {
                let tmp = w.into_inner().map_err(|e| e.into_error())?;
                tmp.as_file().sync_all()?;
                tmp.persist(&target).map_err(|e| e.error)?;
                Ok(())
            }
        }
    }
}

impl Write for Output {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        match self {
            Output::Stdout(w) => w.write(buf),
            Output::File(w, _) => w.write(buf),
        }
    }
    fn write_all(&mut self, buf: &[u8]) -> io::Result<()> {
        match self {
            Output::Stdout(w) => w.write_all(buf),
            Output::File(w, _) => w.write_all(buf),
        }
    }
    fn flush(&mut self) -> io::Result<()> {
        match self {
            Output::Stdout(w) => w.flush(),
            Output::File(w, _) => w.flush(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn reader(text: &'static str) -> Result<CsvReader, CsvError> {
        CsvReader::new("t.csv", Box::new(io::Cursor::new(text.as_bytes())))
    }

    #[test]
    fn rows_fields_and_positions() {
        let mut r = reader("\nid, x\r\na,1\n\n b , 2 \n").unwrap();
        assert_eq!(r.header, ["id", "x"]);
        assert_eq!(r.header_line, 2);
        assert_eq!(r.next_row().unwrap(), Some(RowPos { line: 3, row: 1 }));
        assert_eq!((r.field(0), r.f64_at(1).unwrap()), ("a", 1.0));
        assert_eq!(r.next_row().unwrap(), Some(RowPos { line: 5, row: 2 }));
        assert_eq!(r.id_at(0).unwrap(), "b");
        assert_eq!(r.next_row().unwrap(), None);
    }

    #[test]
    fn errors_name_line_and_row() {
        let mut r = reader("id,x\na,1\nb\n").unwrap();
        r.next_row().unwrap();
        let e = r.next_row().unwrap_err();
        assert_eq!(e.to_string(), "t.csv:3: row 2: expected 2 fields, got 1");
        let mut r = reader("id,x\na b,zz\n").unwrap();
        r.next_row().unwrap();
        assert_eq!(
            r.f64_at(1).unwrap_err().to_string(),
            "t.csv:2: row 1: column x: not a number: `zz`"
        );
        assert!(r.id_at(0).is_err());
        assert!(matches!(reader("\n\n"), Err(CsvError::Empty { .. })));
    }

    #[test]
    fn point_headers() {
        let h = |s: &str| s.split(',').map(String::from).collect::<Vec<_>>();
        let v6 = "id,kin,mk1,mk2,mk3,mk4,mk5,mk6,rk1,rk2,rk3,rk4,rk5,rk6";
        assert_eq!(point_header_axes(&h(v6), "mk", "rk"), Some(6));
        assert_eq!(point_header_axes(&h(v6), "rk", "mk"), None);
        assert_eq!(point_header_axes(&h("id,kin,mk1,rk1"), "mk", "rk"), None);
        assert!(is_id_token("p-1.a_b+c") && !is_id_token("a b") && !is_id_token(""));
    }

    #[test]
    fn output_leaves_no_file_unless_committed() {
        let dir = tempfile::tempdir().unwrap();
        let target = dir.path().join("out.csv");
        let mut o = Output::create(Some(&target)).unwrap();
        o.write_all(b"x\n").unwrap();
        drop(o);
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
        let mut o = Output::create(Some(&target)).unwrap();
        o.write_all(b"y\n").unwrap();
        o.commit().unwrap();
        assert_eq!(std::fs::read_to_string(&target).unwrap(), "y\n");
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
    }
}
