//! The TOML document as a tree that keeps the byte span of every key and value, and the
//! translation of byte offsets into 1-based line and column numbers.
//!
//! Public so that other files validated the same way (the motion programs of `rho3-motion`)
//! give the same `FILE:LINE:COL: KEY: RULE, got VALUE` messages.
//!
//! Parsing goes through `toml`'s serde deserializer with [`serde_spanned::Spanned`] keys and
//! values. `toml` 0.8 gives no span to the keys of implicit tables (`[tool.sub]`, dotted keys
//! `a.b = 1`) nor to date-times; none of them is part of the machine-data schema, and a
//! document that has one is reported at the span `toml` names (see [`parse`]).

use std::ops::Range;

use serde::de::{Deserialize, Deserializer, MapAccess, SeqAccess, Visitor};
use serde_spanned::Spanned;

use crate::error::{Loc, MdError};

/// The entries of a table in document order, each key and value with its span.
pub type Entries = Vec<(Spanned<String>, Spanned<Node>)>;

/// A TOML value with the spans of its parts.
#[derive(Clone, Debug, PartialEq)]
pub enum Node {
    /// A table: its entries in document order, each key with its span.
    Table(Entries),
    /// An array, each element with its span.
    Array(Vec<Spanned<Node>>),
    /// A string.
    Str(String),
    /// An integer.
    Int(i64),
    /// A float (NaN and infinities included: TOML has `nan` and `inf`).
    Float(f64),
    /// A boolean.
    Bool(bool),
}

impl Node {
    /// How an error message names this value: `string "350"`, `integer 6`, `table`.
    pub fn describe(&self) -> String {
        match self {
            Node::Table(_) => "a table".to_string(),
            Node::Array(v) => format!("an array of {} elements", v.len()),
            Node::Str(s) => format!("string {s:?}"),
            Node::Int(i) => format!("integer {i}"),
            Node::Float(x) => format!("float {}", fmt_num(*x)),
            Node::Bool(b) => format!("boolean {b}"),
        }
    }
}

/// A number as an error message shows it: Rust's shortest form, `nan`, `inf`, `-inf`
/// (TOML's spelling, so that the message shows what the file says).
pub fn fmt_num(x: f64) -> String {
    if x.is_nan() {
        "nan".to_string()
    } else if x.is_infinite() {
        if x > 0.0 { "inf" } else { "-inf" }.to_string()
    } else if x != 0.0 && !(1e-5..1e16).contains(&x.abs()) {
        // Shortest round-trip digits either way; `{x}` would print 1e300 as 301 digits.
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

impl<'de> Deserialize<'de> for Node {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Node;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str("a TOML value")
            }
            fn visit_bool<E>(self, v: bool) -> Result<Node, E> {
                Ok(Node::Bool(v))
            }
            fn visit_i64<E>(self, v: i64) -> Result<Node, E> {
                Ok(Node::Int(v))
            }
            fn visit_u64<E: serde::de::Error>(self, v: u64) -> Result<Node, E> {
                i64::try_from(v)
                    .map(Node::Int)
                    .map_err(|_| E::custom("integer out of range"))
            }
            fn visit_f64<E>(self, v: f64) -> Result<Node, E> {
                Ok(Node::Float(v))
            }
            fn visit_str<E>(self, v: &str) -> Result<Node, E> {
                Ok(Node::Str(v.to_string()))
            }
            fn visit_string<E>(self, v: String) -> Result<Node, E> {
                Ok(Node::Str(v))
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut a: A) -> Result<Node, A::Error> {
                let mut v = Vec::new();
                while let Some(x) = a.next_element()? {
                    v.push(x);
                }
                Ok(Node::Array(v))
            }
            fn visit_map<A: MapAccess<'de>>(self, mut a: A) -> Result<Node, A::Error> {
                let mut v = Vec::new();
                while let Some(k) = a.next_key::<Spanned<String>>()? {
                    let val = a.next_value()?;
                    v.push((k, val));
                }
                Ok(Node::Table(v))
            }
        }
        d.deserialize_any(V)
    }
}

/// A source text with its name and the offsets of its line starts.
#[derive(Clone, Debug)]
pub struct Source<'a> {
    /// The file name as messages show it.
    pub name: &'a str,
    /// The text.
    pub text: &'a str,
    line_starts: Vec<usize>,
}

impl<'a> Source<'a> {
    /// A source named `name` (as messages show it) with its text.
    pub fn new(name: &'a str, text: &'a str) -> Self {
        let mut line_starts = vec![0];
        line_starts.extend(text.match_indices('\n').map(|(i, _)| i + 1));
        Source {
            name,
            text,
            line_starts,
        }
    }

    /// The 1-based line and column (in characters) of a byte offset.
    pub fn line_col(&self, offset: usize) -> (usize, usize) {
        let offset = offset.min(self.text.len());
        let line = self.line_starts.partition_point(|&s| s <= offset) - 1;
        let start = self.line_starts[line];
        let col = self
            .text
            .get(start..offset)
            .map_or(offset - start, |s| s.chars().count());
        (line + 1, col + 1)
    }

    /// The location of a span's start.
    pub fn loc(&self, span: Option<&Range<usize>>) -> Loc {
        match span {
            Some(s) => {
                let (line, col) = self.line_col(s.start);
                Loc {
                    file: self.name.to_string(),
                    line,
                    col,
                    offset: s.start,
                }
            }
            None => Loc::file_only(self.name),
        }
    }
}

/// A `toml` message on one line: `invalid table header, expected `.`, `]``.
fn one_line(msg: &str) -> String {
    msg.lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect::<Vec<_>>()
        .join(", ")
}

/// Parses `src` into a spanned tree (the document's root table).
///
/// A TOML syntax error becomes [`MdError::Syntax`]. A document that is valid TOML but that the
/// spanned tree cannot hold (a dotted key, a `[section.sub]` header, a date-time) becomes
/// [`MdError::Unsupported`] at the span `toml` names.
pub fn parse(src: &Source<'_>) -> Result<Entries, MdError> {
    match toml::from_str::<Node>(src.text) {
        Ok(Node::Table(t)) => Ok(t),
        Ok(other) => Err(MdError::Unsupported {
            loc: Loc::at_start(src.name),
            what: other.describe(),
        }),
        Err(e) => {
            let loc = src.loc(e.span().as_ref());
            // Valid TOML that the spanned tree cannot hold, or a real syntax error?
            if toml::from_str::<toml::Table>(src.text).is_ok() {
                let what = e
                    .span()
                    .and_then(|s| src.text.get(s))
                    .map(|s| s.trim().to_string())
                    .unwrap_or_default();
                Err(MdError::Unsupported { loc, what })
            } else {
                Err(MdError::Syntax {
                    loc,
                    message: one_line(e.message()),
                })
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_col_counts_from_one_in_characters() {
        let s = Source::new("x.toml", "ab\nc = \"ü\" x\n\nz");
        assert_eq!(s.line_col(0), (1, 1));
        assert_eq!(s.line_col(1), (1, 2));
        assert_eq!(s.line_col(3), (2, 1));
        // 'x' after the two-byte 'ü': byte 12, character column 9.
        assert_eq!(s.line_col(12), (2, 9));
        assert_eq!(s.line_col(15), (4, 1));
        assert_eq!(s.line_col(999), (4, 2));
    }

    #[test]
    fn tree_keeps_spans_of_keys_values_and_elements() {
        let text = "[arm]\nl2 = -5\nxyz = [1, 2.5, nan]\n";
        let src = Source::new("t", text);
        let root = parse(&src).unwrap();
        assert_eq!(root[0].0.get_ref(), "arm");
        let Node::Table(arm) = root[0].1.get_ref() else {
            panic!("not a table")
        };
        assert_eq!(src.line_col(arm[0].1.span().start), (2, 6));
        let Node::Array(a) = arm[1].1.get_ref() else {
            panic!("not an array")
        };
        assert!(matches!(a[2].get_ref(), Node::Float(x) if x.is_nan()));
        assert_eq!(src.line_col(a[2].span().start), (3, 16));
    }

    #[test]
    fn syntax_and_unsupported_are_told_apart() {
        let src = Source::new("b.toml", "[robot]\n[arm\n");
        match parse(&src) {
            Err(MdError::Syntax { loc, message }) => {
                assert_eq!((loc.line, loc.col), (2, 5));
                assert!(message.contains("table header"), "{message}");
            }
            other => panic!("{other:?}"),
        }
        let src = Source::new("u.toml", "[arm]\nx = 1\n[tool.sub]\na = 1\n");
        match parse(&src) {
            Err(MdError::Unsupported { loc, what }) => {
                assert_eq!((loc.line, loc.col), (3, 7));
                assert_eq!(what, "sub");
            }
            other => panic!("{other:?}"),
        }
        let src = Source::new("d.toml", "[robot]\nwhen = 1979-05-27\n");
        assert!(matches!(parse(&src), Err(MdError::Unsupported { .. })));
    }
}
