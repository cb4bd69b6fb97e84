//! TOML files of this crate (the simulation's errors, the complete model) read the way machine
//! data is: through `rho3-md`'s spanned tree, so that every message is
//! `FILE:LINE:COL: KEY: RULE, got VALUE` ([`rho3_md::MdError`]) in the user's own words.
//!
//! The files are flat: top-level sections of keys whose values are numbers, strings, booleans
//! or arrays of numbers. A [`Doc`] answers one key at a time and refuses unknown sections and
//! keys with the list of the allowed ones.

use std::ops::Range;

use rho3_md::tree::{fmt_num, parse, Entries, Node, Source};
use rho3_md::{Loc, MdError};
use serde_spanned::Spanned;

/// A parsed flat TOML file.
#[derive(Debug)]
pub struct Doc<'a> {
    src: Source<'a>,
    root: Entries,
}

/// One section: its name and entries (empty when the file lacks it).
#[derive(Clone, Debug)]
pub struct Section<'d> {
    name: &'static str,
    header: Option<Range<usize>>,
    entries: &'d [(Spanned<String>, Spanned<Node>)],
}

impl<'a> Doc<'a> {
    /// Parses `text` (named `file` in messages); every top-level key must be one of
    /// `sections` and a table.
    pub fn parse(
        text: &'a str,
        file: &'a str,
        sections: &'static [&'static str],
    ) -> Result<Doc<'a>, MdError> {
        let src = Source::new(file, text);
        let root = parse(&src)?;
        let doc = Doc { src, root };
        for (k, v) in &doc.root {
            if !sections.contains(&k.get_ref().as_str()) {
                return Err(MdError::UnknownKey {
                    loc: doc.loc(&k.span()),
                    key: k.get_ref().clone(),
                    section: true,
                    allowed: sections,
                });
            }
            if !matches!(v.get_ref(), Node::Table(_)) {
                return Err(MdError::WrongType {
                    loc: doc.loc(&v.span()),
                    key: k.get_ref().clone(),
                    expected: "a table ([section])",
                    got: v.get_ref().describe(),
                });
            }
        }
        Ok(doc)
    }

    /// The location of a byte span.
    pub fn loc(&self, span: &Range<usize>) -> Loc {
        self.src.loc(Some(span))
    }

    /// The section `name` (empty when absent), its keys checked against `keys`.
    pub fn section(
        &self,
        name: &'static str,
        keys: &'static [&'static str],
    ) -> Result<Section<'_>, MdError> {
        let found = self.root.iter().find(|(k, _)| k.get_ref() == name);
        let s = match found {
            Some((k, v)) => match v.get_ref() {
                Node::Table(t) => Section {
                    name,
                    header: Some(k.span()),
                    entries: t,
                },
                _ => unreachable_table(),
            },
            None => Section {
                name,
                header: None,
                entries: &[],
            },
        };
        for (k, _) in s.entries {
            if !keys.contains(&k.get_ref().as_str()) {
                return Err(MdError::UnknownKey {
                    loc: self.loc(&k.span()),
                    key: format!("{name}.{}", k.get_ref()),
                    section: false,
                    allowed: keys,
                });
            }
        }
        Ok(s)
    }

    /// A required section: [`MdError::Missing`] when absent.
    pub fn required(
        &self,
        name: &'static str,
        keys: &'static [&'static str],
    ) -> Result<Section<'_>, MdError> {
        let s = self.section(name, keys)?;
        if s.header.is_none() {
            return Err(MdError::Missing {
                loc: Loc::at_start(self.src.name),
                key: name.to_string(),
                section: true,
            });
        }
        Ok(s)
    }

    fn missing(&self, s: &Section<'_>, key: &str) -> MdError {
        MdError::Missing {
            loc: s
                .header
                .as_ref()
                .map_or_else(|| Loc::at_start(self.src.name), |h| self.loc(h)),
            key: format!("{}.{key}", s.name),
            section: false,
        }
    }

    /// The array of `n` finite numbers at `s.key`, `None` when absent.
    pub fn array(
        &self,
        s: &Section<'_>,
        key: &str,
        n: usize,
        expected: &'static str,
    ) -> Result<Option<Vec<f64>>, MdError> {
        let Some(v) = s.get(key) else {
            return Ok(None);
        };
        let path = format!("{}.{key}", s.name);
        let items = match v.get_ref() {
            Node::Array(items) if items.len() == n => items,
            other => {
                return Err(MdError::WrongType {
                    loc: self.loc(&v.span()),
                    key: path,
                    expected,
                    got: other.describe(),
                })
            }
        };
        let mut out = Vec::with_capacity(n);
        for (i, item) in items.iter().enumerate() {
            out.push(self.finite(item, format!("{path}[{i}]"))?);
        }
        Ok(Some(out))
    }

    /// As [`Doc::array`], required.
    pub fn array_req(
        &self,
        s: &Section<'_>,
        key: &str,
        n: usize,
        expected: &'static str,
    ) -> Result<Vec<f64>, MdError> {
        self.array(s, key, n, expected)?
            .ok_or_else(|| self.missing(s, key))
    }

    /// The finite number at `s.key`, `None` when absent.
    pub fn number(&self, s: &Section<'_>, key: &str) -> Result<Option<f64>, MdError> {
        s.get(key)
            .map(|v| self.finite(v, format!("{}.{key}", s.name)))
            .transpose()
    }

    /// As [`Doc::number`], required.
    pub fn number_req(&self, s: &Section<'_>, key: &str) -> Result<f64, MdError> {
        self.number(s, key)?.ok_or_else(|| self.missing(s, key))
    }

    /// The string at `s.key`, required.
    pub fn string_req(&self, s: &Section<'_>, key: &str) -> Result<String, MdError> {
        let v = s.get(key).ok_or_else(|| self.missing(s, key))?;
        match v.get_ref() {
            Node::Str(x) => Ok(x.clone()),
            other => Err(MdError::WrongType {
                loc: self.loc(&v.span()),
                key: format!("{}.{key}", s.name),
                expected: "a string",
                got: other.describe(),
            }),
        }
    }

    /// The boolean at `s.key`, required.
    pub fn bool_req(&self, s: &Section<'_>, key: &str) -> Result<bool, MdError> {
        let v = s.get(key).ok_or_else(|| self.missing(s, key))?;
        match v.get_ref() {
            Node::Bool(x) => Ok(*x),
            other => Err(MdError::WrongType {
                loc: self.loc(&v.span()),
                key: format!("{}.{key}", s.name),
                expected: "true or false",
                got: other.describe(),
            }),
        }
    }

    /// An error at the value of `s.key` (or the section header when absent).
    pub fn invalid(&self, s: &Section<'_>, key: &str, rule: &str, got: Option<f64>) -> MdError {
        let loc = match (s.get(key), &s.header) {
            (Some(v), _) => self.loc(&v.span()),
            (None, Some(h)) => self.loc(h),
            (None, None) => Loc::at_start(self.src.name),
        };
        MdError::Invalid {
            loc,
            key: format!("{}.{key}", s.name),
            rule: rule.to_string(),
            got: got.map(fmt_num),
        }
    }

    fn finite(&self, v: &Spanned<Node>, key: String) -> Result<f64, MdError> {
        match v.get_ref() {
            Node::Float(x) if x.is_finite() => Ok(*x),
            Node::Int(i) => Ok(*i as f64),
            Node::Float(x) => Err(MdError::Invalid {
                loc: self.loc(&v.span()),
                key,
                rule: "must be a finite number".into(),
                got: Some(fmt_num(*x)),
            }),
            other => Err(MdError::WrongType {
                loc: self.loc(&v.span()),
                key,
                expected: "a number",
                got: other.describe(),
            }),
        }
    }
}

impl<'d> Section<'d> {
    /// The value of `key`.
    pub fn get(&self, key: &str) -> Option<&'d Spanned<Node>> {
        self.entries
            .iter()
            .find(|(k, _)| k.get_ref() == key)
            .map(|(_, v)| v)
    }

    /// `true` when the file has the section.
    pub fn present(&self) -> bool {
        self.header.is_some()
    }
}

/// [`Doc::parse`] checked that every section is a table.
fn unreachable_table() -> ! {
    unreachable!("Doc::parse checks that every section is a table")
}

#[cfg(test)]
mod tests {
    use super::*;

    const SECTIONS: &[&str] = &["a", "b"];
    const KEYS: &[&str] = &["x", "v", "s"];

    fn doc(text: &'static str) -> Result<Doc<'static>, MdError> {
        Doc::parse(text, "f.toml", SECTIONS)
    }

    fn msg<T>(r: Result<T, MdError>) -> String {
        match r {
            Ok(_) => panic!("no error"),
            Err(e) => e.to_string(),
        }
    }

    #[test]
    fn reads_keys_and_names_file_line_column_and_key() {
        let d = doc("[a]\nx = 2\nv = [1, 2.5, 3]\ns = \"k\"\n").unwrap();
        let a = d.section("a", KEYS).unwrap();
        assert_eq!(d.number_req(&a, "x").unwrap(), 2.0);
        assert_eq!(
            d.array(&a, "v", 3, "3 numbers").unwrap(),
            Some(vec![1.0, 2.5, 3.0])
        );
        assert_eq!(d.string_req(&a, "s").unwrap(), "k");
        assert!(!d.section("b", KEYS).unwrap().present());
        assert_eq!(
            msg(d.array(&a, "v", 2, "an array of 2 numbers")),
            "f.toml:3:5: a.v: must be an array of 2 numbers, got an array of 3 elements"
        );
        assert_eq!(
            msg(d.number_req(&a, "v")),
            "f.toml:3:5: a.v: must be a number, got an array of 3 elements"
        );
        assert_eq!(
            msg(d.number_req(&d.section("a", KEYS).unwrap(), "q")),
            "f.toml:1:2: a.q: required key is missing"
        );
        assert_eq!(
            msg(doc("[a]\nv = [1, nan]\n").and_then(|d| {
                let a = d.section("a", KEYS)?;
                d.array(&a, "v", 2, "x").map(|_| ())
            })),
            "f.toml:2:9: a.v[1]: must be a finite number, got nan"
        );
        assert_eq!(
            msg(doc("[a]\nw = 1\n").and_then(|d| d.section("a", KEYS).map(|_| ()))),
            "f.toml:2:1: a.w: unknown key (allowed: x, v, s)"
        );
        assert_eq!(
            msg(doc("[c]\n")),
            "f.toml:1:2: c: unknown section (allowed: a, b)"
        );
        assert_eq!(
            msg(doc("[a\n")).split(": syntax").next().unwrap(),
            "f.toml:1:3"
        );
        assert_eq!(
            msg(doc("x = 1\n").map(|_| ())),
            "f.toml:1:1: x: unknown section (allowed: a, b)"
        );
        assert_eq!(
            msg(doc("[a]\n").and_then(|d| d.required("b", KEYS).map(|_| ()))),
            "f.toml:1:1: b: required section [b] is missing"
        );
    }
}
