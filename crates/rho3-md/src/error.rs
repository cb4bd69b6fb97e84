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
#[derive(Debug)]
#[non_exhaustive]
pub enum MdError {
    /// The file could not be read.
    Io {
        /// The file name as given.
        file: String,
        /// The reason.
        source: std::io::Error,
    },
    /// The text is not TOML.
    Syntax {
        /// Where `toml` found the error.
        loc: Loc,
        /// `toml`'s message, on one line.
        message: String,
    },
    /// Valid TOML outside the machine-data format: a dotted key, a `[section.sub]` header or a
    /// date-time.
    Unsupported {
        /// Where it is.
        loc: Loc,
        /// The text there.
        what: String,
    },
    /// A key or section the schema does not have (`deny_unknown_fields`).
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
    Missing {
        /// The section header for a key, line 1 column 1 for a section.
        loc: Loc,
        /// Its path, e.g. `arm.l2` or `coupling`.
        key: String,
        /// `true` for a top-level section.
        section: bool,
    },
    /// A value of the wrong TOML type.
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

impl fmt::Display for MdError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MdError::Io { file, source } => write!(f, "{file}: cannot read: {source}"),
            MdError::Syntax { loc, message } => write!(f, "{loc}: syntax: {message}"),
            MdError::Unsupported { loc, what } => write!(
                f,
                "{loc}: `{what}`: not machine data: dotted keys, [a.b] sub-tables and \
                 date-times are outside the format"
            ),
            MdError::UnknownKey {
                loc,
                key,
                section,
                allowed,
            } => write!(
                f,
                "{loc}: {key}: unknown {} (allowed: {})",
                if *section { "section" } else { "key" },
                allowed.join(", ")
            ),
            MdError::Missing {
                loc,
                key,
                section: true,
            } => write!(f, "{loc}: {key}: required section [{key}] is missing"),
            MdError::Missing { loc, key, .. } => write!(f, "{loc}: {key}: required key is missing"),
            MdError::WrongType {
                loc,
                key,
                expected,
                got,
            } => write!(f, "{loc}: {key}: must be {expected}, got {got}"),
            MdError::Invalid {
                loc,
                key,
                rule,
                got: Some(got),
            } => write!(f, "{loc}: {key}: {rule}, got {got}"),
            MdError::Invalid { loc, key, rule, .. } => write!(f, "{loc}: {key}: {rule}"),
            MdError::Core { file, err } => {
                write!(f, "{file}: the core rejected the machine data: {err}")
            }
        }
    }
}

impl std::error::Error for MdError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            MdError::Io { source, .. } => Some(source),
            _ => None,
        }
    }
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
    }
}
