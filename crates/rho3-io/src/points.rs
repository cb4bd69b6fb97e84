//! Point files: a streaming CSV reader (the `csv` crate) whose every error names the file,
//! the line and the data row, and the point-file headers.
//!
//! The format is the one shared with the Pascal golden driver: a header line, then one row
//! per line, fields separated by `,` with no quoting (ids are tokens `[A-Za-z0-9_.+-]+`).
//! On input a UTF-8 byte-order mark, a `\r` before the `\n`, blanks around a field and blank
//! lines are ignored.

use std::collections::VecDeque;
use std::fs::File;
use std::io::{self, BufRead, Read};
use std::path::Path;

use crate::number::{parse_f64, parse_i64};

/// An error reading a CSV file. Every one names the file, and the line and data row where
/// there is one: `FILE:LINE: row ROW: ...`.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum CsvError {
    /// The file could not be opened or read (`line` 0: none read yet).
    #[error("{file}{}: {source}", at_line(*.line))]
    Io {
        /// File name.
        file: String,
        /// Line being read (0: none yet).
        line: usize,
        /// Reason.
        source: io::Error,
    },
    /// The file has no header line.
    #[error("{file}: empty file, no header line")]
    Empty {
        /// File name.
        file: String,
    },
    /// The header is not the one expected.
    #[error("{file}:{line}: header: expected {expected}, got `{got}`")]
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
    /// The header lacks columns or has unknown ones.
    #[error("{file}:{line}: header: expected {expected}{}{}", listed("missing", .missing), listed("unknown", .unknown))]
    HeaderColumns {
        /// File name.
        file: String,
        /// Line of the header.
        line: usize,
        /// The headers allowed, as the message shows them.
        expected: String,
        /// Columns the header lacks.
        missing: Vec<String>,
        /// Columns the header has that none of the allowed ones has.
        unknown: Vec<String>,
    },
    /// A row with the wrong number of fields.
    #[error("{file}:{line}: row {row}: expected {expected} fields, got {got}")]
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
    #[error("{file}:{line}: row {row}: column {column}: not {want}: `{value}`")]
    Field {
        /// File name.
        file: String,
        /// Line.
        line: usize,
        /// Data row.
        row: usize,
        /// Column name.
        column: String,
        /// What the column holds: `a number`, `an integer`, `an id token ...`.
        want: &'static str,
        /// The field.
        value: String,
    },
    /// The same id twice in one file.
    #[error("{file}:{line}: row {row}: duplicate id `{id}`{}", first_on(*.first_line))]
    DuplicateId {
        /// File name.
        file: String,
        /// Line.
        line: usize,
        /// Data row.
        row: usize,
        /// The id.
        id: String,
        /// The line the id is first on, where known.
        first_line: Option<usize>,
    },
    /// A header and no row, where rows are needed.
    #[error("{file}:{line}: no {what} rows after the header")]
    NoRows {
        /// File name.
        file: String,
        /// Line of the header.
        line: usize,
        /// What the rows are (`measurement`, `pose`).
        what: &'static str,
    },
}

fn at_line(line: usize) -> String {
    if line == 0 {
        String::new()
    } else {
        format!(":{line}")
    }
}

fn listed(what: &str, cols: &[String]) -> String {
    if cols.is_empty() {
        String::new()
    } else {
        format!("; {what} column(s) {}", cols.join(", "))
    }
}

fn first_on(line: Option<usize>) -> String {
    line.map_or(String::new(), |l| format!(" (first on line {l})"))
}

/// Where a row is: its line in the file and its data row.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RowPos {
    /// Physical line (the header is line 1 unless blank lines precede it).
    pub line: usize,
    /// Data row, 1-based.
    pub row: usize,
}

/// `true` for an id token `[A-Za-z0-9_.+-]+`.
pub fn is_id_token(s: &str) -> bool {
    !s.is_empty()
        && s.bytes()
            .all(|b| b.is_ascii_alphanumeric() || matches!(b, b'_' | b'.' | b'+' | b'-'))
}

/// What [`CsvReader::id_at`] asks of an id.
pub const ID_TOKEN: &str = "an id token [A-Za-z0-9_.+-]+";

/// The input as the `csv` crate reads it, remembering where its line ends are: the crate's
/// own line count starts a record at the blank lines it skipped. Holds the offsets of the
/// newlines not yet behind the current record, so at most one read buffer's worth.
struct Lines {
    inner: Box<dyn BufRead>,
    /// Bytes handed out so far.
    offset: u64,
    /// Offsets of the newlines handed out and not yet counted.
    pending: VecDeque<u64>,
    /// Newlines before the current record's last byte.
    counted: usize,
}

impl Read for Lines {
    fn read(&mut self, buf: &mut [u8]) -> io::Result<usize> {
        let n = self.inner.read(buf)?;
        for (i, &b) in buf[..n].iter().enumerate() {
            if b == b'\n' {
                self.pending.push_back(self.offset + i as u64);
            }
        }
        self.offset += n as u64;
        Ok(n)
    }
}

impl Lines {
    /// The 1-based line of the byte at `offset` (records are read in order).
    fn line_of(&mut self, offset: u64) -> usize {
        while self.pending.front().is_some_and(|&p| p < offset) {
            self.pending.pop_front();
            self.counted += 1;
        }
        self.counted + 1
    }
}

/// A CSV file read row by row: constant memory whatever its length.
pub struct CsvReader {
    name: String,
    rdr: csv::Reader<Lines>,
    rec: csv::StringRecord,
    line: usize,
    row: usize,
    /// The header's field names, trimmed.
    pub header: Vec<String>,
    header_line: usize,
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
                let r = Self::new(&name, Box::new(io::BufReader::with_capacity(1 << 16, f)))?;
                Ok((r, size))
            }
        }
    }

    /// Reads the header from `inner`; `name` is the file name messages use.
    pub fn new(name: &str, inner: Box<dyn BufRead>) -> Result<CsvReader, CsvError> {
        let lines = Lines {
            inner,
            offset: 0,
            pending: VecDeque::new(),
            counted: 0,
        };
        let rdr = csv::ReaderBuilder::new()
            .has_headers(false)
            .flexible(true)
            .quoting(false)
            .trim(csv::Trim::All)
            .buffer_capacity(1 << 16)
            .from_reader(lines);
        let mut r = CsvReader {
            name: name.to_string(),
            rdr,
            rec: csv::StringRecord::new(),
            line: 0,
            row: 0,
            header: Vec::new(),
            header_line: 0,
        };
        if !r.read_line()? {
            return Err(CsvError::Empty {
                file: r.name.clone(),
            });
        }
        r.header = r.rec.iter().map(str::to_string).collect();
        r.header_line = r.line;
        Ok(r)
    }

    /// The next non-blank line into `rec`; `false` at the end.
    fn read_line(&mut self) -> Result<bool, CsvError> {
        loop {
            let more = match self.rdr.read_record(&mut self.rec) {
                Ok(more) => more,
                Err(e) => {
                    let end = self.rdr.position().byte();
                    let line = self.rdr.get_mut().line_of(end.saturating_sub(1));
                    let source = match e.into_kind() {
                        csv::ErrorKind::Io(e) => e,
                        csv::ErrorKind::Utf8 { .. } => io::Error::new(
                            io::ErrorKind::InvalidData,
                            "stream did not contain valid UTF-8",
                        ),
                        other => io::Error::new(io::ErrorKind::InvalidData, format!("{other:?}")),
                    };
                    return Err(CsvError::Io {
                        file: self.name.clone(),
                        line,
                        source,
                    });
                }
            };
            if !more {
                return Ok(false);
            }
            // The record's last byte is just before where the reader now stands.
            let end = self.rdr.position().byte();
            self.line = self.rdr.get_mut().line_of(end.saturating_sub(1));
            if self.rec.len() == 1 && self.rec[0].is_empty() {
                continue;
            }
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
        if self.rec.len() != self.header.len() {
            return Err(CsvError::Columns {
                file: self.name.clone(),
                line: self.line,
                row: self.row,
                expected: self.header.len(),
                got: self.rec.len(),
            });
        }
        Ok(Some(self.pos()))
    }

    /// Field `i` of the current row, trimmed (`""` past its end).
    pub fn field(&self, i: usize) -> &str {
        self.rec.get(i).unwrap_or("")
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

    /// The line of the header.
    pub fn header_line(&self) -> usize {
        self.header_line
    }

    /// Bytes read so far.
    pub fn bytes_read(&self) -> u64 {
        self.rdr.position().byte()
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

    /// Field `i` as a number (NaN and infinities included).
    pub fn f64_at(&self, i: usize) -> Result<f64, CsvError> {
        parse_f64(self.field(i)).ok_or_else(|| self.field_error(i, "a number"))
    }

    /// Field `i` as a finite number.
    pub fn finite_at(&self, i: usize) -> Result<f64, CsvError> {
        parse_f64(self.field(i))
            .filter(|x| x.is_finite())
            .ok_or_else(|| self.field_error(i, "a finite number"))
    }

    /// Field `i` as an integer.
    pub fn i64_at(&self, i: usize) -> Result<i64, CsvError> {
        parse_i64(self.field(i)).ok_or_else(|| self.field_error(i, "an integer"))
    }

    /// Field `i` as an id token.
    pub fn id_at(&self, i: usize) -> Result<&str, CsvError> {
        let s = self.field(i);
        if is_id_token(s) {
            Ok(s)
        } else {
            Err(self.field_error(i, ID_TOKEN))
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

    /// A duplicate-id error at the current row; `first_line` where the id first appeared.
    pub fn duplicate_id(&self, id: &str, first_line: Option<usize>) -> CsvError {
        CsvError::DuplicateId {
            file: self.name.clone(),
            line: self.line,
            row: self.row,
            id: id.to_string(),
            first_line,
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

#[cfg(test)]
mod tests {
    use super::*;

    fn reader(text: &'static str) -> Result<CsvReader, CsvError> {
        CsvReader::new("t.csv", Box::new(io::Cursor::new(text.as_bytes())))
    }

    #[test]
    fn rows_fields_and_positions() {
        let mut r = reader("\nid, x\r\na,1\n\n  \n b , 2 \n").unwrap();
        assert_eq!(r.header, ["id", "x"]);
        assert_eq!(r.header_line, 2);
        assert_eq!(r.next_row().unwrap(), Some(RowPos { line: 3, row: 1 }));
        assert_eq!((r.field(0), r.f64_at(1).unwrap()), ("a", 1.0));
        assert_eq!(r.next_row().unwrap(), Some(RowPos { line: 6, row: 2 }));
        assert_eq!(r.id_at(0).unwrap(), "b");
        assert_eq!(r.next_row().unwrap(), None);
    }

    #[test]
    fn a_byte_order_mark_and_crlf_are_accepted() {
        let mut r = reader("\u{feff}id,x\r\n\r\na,1\r\nb,2").unwrap();
        assert_eq!(r.header, ["id", "x"]);
        assert_eq!(r.next_row().unwrap(), Some(RowPos { line: 3, row: 1 }));
        assert_eq!(r.next_row().unwrap(), Some(RowPos { line: 4, row: 2 }));
        assert_eq!(r.f64_at(1).unwrap(), 2.0);
        assert_eq!(r.next_row().unwrap(), None);
    }

    #[test]
    fn lines_stay_right_past_the_read_buffer() {
        let mut text = String::from("id,x\n");
        for i in 0..20_000 {
            text.push_str(&format!("r{i},{i}\n"));
            if i % 7 == 0 {
                text.push('\n');
            }
        }
        let mut r =
            CsvReader::new("big.csv", Box::new(io::Cursor::new(text.into_bytes()))).unwrap();
        let mut line = 1;
        for i in 0..20_000 {
            line += 1;
            let p = r.next_row().unwrap().unwrap();
            assert_eq!(
                (p.line, p.row, r.field(0)),
                (line, i + 1, format!("r{i}").as_str())
            );
            if i % 7 == 0 {
                line += 1;
            }
        }
        assert!(r.rdr.get_ref().pending.len() < 1 << 16);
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
        // Quotes are not CSV quoting here: a quoted number is no number.
        let mut r = reader("id,x\na,\"1\"\n").unwrap();
        r.next_row().unwrap();
        assert!(r.f64_at(1).is_err());
        let mut r = reader("id,x\na,NaN\n").unwrap();
        r.next_row().unwrap();
        assert_eq!(
            r.finite_at(1).unwrap_err().to_string(),
            "t.csv:2: row 1: column x: not a finite number: `NaN`"
        );
        assert_eq!(
            r.duplicate_id("a", Some(2)).to_string(),
            "t.csv:2: row 1: duplicate id `a` (first on line 2)"
        );
        let e = CsvReader::new("u.csv", Box::new(io::Cursor::new(b"id\n\xff\n".to_vec())))
            .and_then(|mut r| r.next_row().map(|_| ()))
            .unwrap_err();
        assert!(e.to_string().starts_with("u.csv:2: "), "{e}");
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
}
