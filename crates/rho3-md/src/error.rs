//! Errors of machine data: every one names the file, the line and column, the key path and
//! the rule broken.

use std::fmt;

use rho3_t35::TransErr;

/// Where an error is: a file, and a 1-based line and column (in characters) in it.
///
/// `line == 0` means the error has no position, e.g. for data converted from a `TTRAN`;
/// it is then shown as the file name alone.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct Loc {
    /// The file name as given (or `TTRAN`, `<machine data>` for data not read from a file).
    pub file: String,
    /// 1-based line, 0 when there is no position.
    pub line: usize,
    /// 1-based column in characters, 0 when there is no position.
    pub col: usize,
    /// Byte offset in the file (0 when there is no position); orders errors by position.
    pub offset: usize,
}

impl Loc {
    /// A location with no position: the file alone.
    pub fn file_only(file: &str) -> Loc {
        Loc {
            file: file.to_string(),
            line: 0,
            col: 0,
            offset: 0,
        }
    }

    /// Line 1, column 1: the position of errors about the file as a whole (a missing section).
    pub fn at_start(file: &str) -> Loc {
        Loc {
            file: file.to_string(),
            line: 1,
            col: 1,
            offset: 0,
        }
    }
}

impl fmt::Display for Loc {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.line == 0 {
            write!(f, "{}", self.file)
        } else {
            write!(f, "{}:{}:{}", self.file, self.line, self.col)
        }
    }
}

/// An error in machine data. `Display` gives the one-line message
/// `FILE:LINE:COL: KEY.PATH: RULE, got VALUE`.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum MdError {
    /// The file could not be read.
    #[error("{file}: cannot read: {source}")]
    Io {
        /// The file name as given.
        file: String,
        /// The reason.
        source: std::io::Error,
    },
    /// The text is not TOML.
    #[error("{loc}: syntax: {message}")]
    Syntax {
        /// Where `toml` found the error.
        loc: Loc,
        /// `toml`'s message, on one line.
        message: String,
    },
    /// Valid TOML outside the machine-data format: a dotted key, a `[section.sub]` header or a
    /// date-time.
    #[error(
        "{loc}: `{what}`: not machine data: dotted keys, [a.b] sub-tables and date-times are \
         outside the format"
    )]
    Unsupported {
        /// Where it is.
        loc: Loc,
        /// The text there.
        what: String,
    },
    /// A key or section the schema does not have (`deny_unknown_fields`).
    #[error(
        "{loc}: {key}: unknown {} (allowed: {})",
        if *.section { "section" } else { "key" },
        .allowed.join(", ")
    )]
    UnknownKey {
        /// Where the key is.
        loc: Loc,
        /// Its path, e.g. `arm.l9`.
        key: String,
        /// `true` for a top-level section.
        section: bool,
        /// The keys allowed there.
        allowed: &'static [&'static str],
    },
    /// A required key or section is absent.
    #[error("{loc}: {key}: {}", missing_text(.key, *.section))]
    Missing {
        /// The section header for a key, line 1 column 1 for a section.
        loc: Loc,
        /// Its path, e.g. `arm.l2` or `coupling`.
        key: String,
        /// `true` for a top-level section.
        section: bool,
    },
    /// A value of the wrong TOML type.
    #[error("{loc}: {}: must be {expected}, got {got}", with_axis(.key))]
    WrongType {
        /// Where the value is.
        loc: Loc,
        /// Its path.
        key: String,
        /// What the schema wants, e.g. `a number (mm)`.
        expected: &'static str,
        /// What the file has, e.g. `string "350"`.
        got: String,
    },
    /// A value of the right type that breaks a rule (finite, range, sign, exclusivity).
    #[error("{loc}: {}: {rule}{}", with_axis(.key), got_text(.got))]
    Invalid {
        /// Where the value is.
        loc: Loc,
        /// Its path, e.g. `arm.l2` or `base.xyz_mm[1]`.
        key: String,
        /// The rule, e.g. `must be a finite length >= 0 mm`.
        rule: String,
        /// The value, when the rule is about one.
        got: Option<String>,
    },
    /// The core rejected the record (`TRAFO_INIT35` or `set_limits`), or the slot is wrong.
    #[error("{file}: the core rejected the machine data: {err}")]
    Core {
        /// The file the data came from.
        file: String,
        /// The core's code.
        err: TransErr,
    },
}

impl MdError {
    /// The location, when the error has one.
    pub fn loc(&self) -> Option<&Loc> {
        match self {
            MdError::Io { .. } | MdError::Core { .. } => None,
            MdError::Syntax { loc, .. }
            | MdError::Unsupported { loc, .. }
            | MdError::UnknownKey { loc, .. }
            | MdError::Missing { loc, .. }
            | MdError::WrongType { loc, .. }
            | MdError::Invalid { loc, .. } => Some(loc),
        }
    }

    /// The key path, when the error is about a key.
    pub fn key(&self) -> Option<&str> {
        match self {
            MdError::UnknownKey { key, .. }
            | MdError::Missing { key, .. }
            | MdError::WrongType { key, .. }
            | MdError::Invalid { key, .. } => Some(key),
            _ => None,
        }
    }

    /// The `TRANS_ERR` code this error gives at the C boundary: 12 (file not readable or not
    /// machine data in form), 10 (a value breaks a rule) or the core's own code.
    pub fn code(&self) -> i16 {
        match self {
            MdError::Invalid { .. } => TransErr::InvalidMachineData.code(),
            MdError::Core { err, .. } => err.code(),
            _ => TransErr::MachineDataFile.code(),
        }
    }

    /// The [`TransErr`] of [`MdError::code`].
    pub fn trans_err(&self) -> TransErr {
        TransErr::from_code(self.code()).unwrap_or(TransErr::MachineDataFile)
    }

    /// Orders errors by their position in the file.
    pub(crate) fn offset(&self) -> usize {
        self.loc().map_or(0, |l| l.offset)
    }
}

/// The per-axis arrays: their element `i` is axis A(i+1).
const AXIS_ARRAYS: &[&str] = &[
    "min_deg",
    "max_deg",
    "speed_deg_s",
    "accel_deg_s2",
    "jerk_deg_s3",
    "offset_deg",
    "axes_deg",
];

/// A key path, with the axis named after an element of a per-axis array:
/// `dynamics.speed_deg_s[3] (A4)`.
fn with_axis(key: &str) -> String {
    let axis = key
        .strip_suffix(']')
        .and_then(|k| k.rsplit_once('['))
        .and_then(|(arr, i)| {
            let name = arr.rsplit('.').next().unwrap_or(arr);
            let i: usize = i.parse().ok()?;
            (AXIS_ARRAYS.contains(&name) && i < 6).then_some(i + 1)
        });
    match axis {
        Some(a) => format!("{key} (A{a})"),
        None => key.to_string(),
    }
}

fn missing_text(key: &str, section: bool) -> String {
    if section {
        format!("required section [{key}] is missing")
    } else {
        "required key is missing".into()
    }
}

fn got_text(got: &Option<String>) -> String {
    got.as_ref().map_or(String::new(), |g| format!(", got {g}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn loc(line: usize, col: usize) -> Loc {
        Loc {
            file: "piap.toml".into(),
            line,
            col,
            offset: 0,
        }
    }

    #[test]
    fn messages_name_file_line_column_key_rule_and_value() {
        let e = MdError::Invalid {
            loc: loc(7, 6),
            key: "arm.l2".into(),
            rule: "must be a finite length >= 0 mm".into(),
            got: Some("-5".into()),
        };
        assert_eq!(
            e.to_string(),
            "piap.toml:7:6: arm.l2: must be a finite length >= 0 mm, got -5"
        );
        assert_eq!(e.code(), 10);
        let e = MdError::Missing {
            loc: loc(1, 1),
            key: "coupling".into(),
            section: true,
        };
        assert_eq!(
            e.to_string(),
            "piap.toml:1:1: coupling: required section [coupling] is missing"
        );
        assert_eq!(e.trans_err(), TransErr::MachineDataFile);
        let e = MdError::Invalid {
            loc: Loc::file_only("TTRAN"),
            key: "arm.l8".into(),
            rule: "must be 0".into(),
            got: None,
        };
        assert_eq!(e.to_string(), "TTRAN: arm.l8: must be 0");
        let e = MdError::Core {
            file: "x".into(),
            err: TransErr::KinOutOfRange,
        };
        assert_eq!(e.code(), 8);
        let e = MdError::Invalid {
            loc: loc(30, 16),
            key: "dynamics.speed_deg_s[3]".into(),
            rule: "must be a finite limit > 0".into(),
            got: Some("0".into()),
        };
        assert_eq!(
            e.to_string(),
            "piap.toml:30:16: dynamics.speed_deg_s[3] (A4): must be a finite limit > 0, got 0"
        );
        assert_eq!(with_axis("joints.max_deg[2]"), "joints.max_deg[2] (A3)");
        assert_eq!(with_axis("move[2].axes_deg[0]"), "move[2].axes_deg[0] (A1)");
        assert_eq!(with_axis("base.xyz_mm[1]"), "base.xyz_mm[1]");
        assert_eq!(with_axis("arm.l2"), "arm.l2");
    }
}
