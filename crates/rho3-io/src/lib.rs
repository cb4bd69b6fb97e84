#![forbid(unsafe_code)]
#![deny(missing_docs)]
//! # rho3-io: point files and outputs of rho3-t35
//!
//! The one CSV layer of the workspace: the command line, the calibration and the fuzz target
//! read point and measurement files through it, and the motion runs write their cycles in its
//! number format.
//!
//! - [`points`]: a streaming CSV reader on the `csv` crate whose errors name the file, the
//!   line and the data row (`pts.csv:3: row 2: column mk3: not a number: `x``), the
//!   point-file headers and the one id-token rule.
//! - [`number`]: the number format shared with the Pascal golden driver
//!   (`1.2345678901234567E+002`, 17 significant digits, read back to the same `f64`).
//! - [`diff`]: a numeric diff of two result files (rows by id, angles modulo 360°, codes
//!   exactly, tolerances as numdiff's), the `rho3 diff` command; with the `clap` feature its
//!   options are a `clap::Args`.
//! - [`trafo`]: VTRANP35 and RTRANP35 over a point stream (`rho3 vtran`, `rho3 rtran`).
//! - [`output`]: files written all or none through a temporary file and a rename, with their
//!   paths checked before any work.
//!
//! ## Conventions
//! A header line, then one row per line, `,` between fields, no quoting; on input a UTF-8
//! byte-order mark, `\r\n`, blanks around a field and blank lines are accepted. Lines are
//! 1-based physical lines, rows 1-based data rows after the header.
//!
//! ## Example
//! ```
//! use std::io::Cursor;
//! use rho3_io::points::CsvReader;
//!
//! let text = "id,kin,x\np1,1,1.5E+000\n\np2,1,x\n";
//! let mut r = CsvReader::new("pts.csv", Box::new(Cursor::new(text))).unwrap();
//! assert_eq!(r.header, ["id", "kin", "x"]);
//! r.next_row().unwrap();
//! assert_eq!((r.id_at(0).unwrap(), r.f64_at(2).unwrap()), ("p1", 1.5));
//! r.next_row().unwrap();
//! let e = r.f64_at(2).unwrap_err();
//! assert_eq!(e.to_string(), "pts.csv:4: row 2: column x: not a number: `x`");
//! assert_eq!(rho3_io::number::f64_str(123.5), "1.2350000000000000E+002");
//! ```

pub mod diff;
pub mod number;
pub mod output;
pub mod points;
pub mod trafo;

pub use output::{Output, OutputError, Outputs};
pub use points::{CsvError, CsvReader, RowPos};
