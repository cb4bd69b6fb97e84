//! Reading a parsed TOML tree: typed values at their keys, every error collected with its
//! place (`FILE:LINE:COL: KEY: RULE, got VALUE`).

use rho3_md::tree::{Node, Source};
use rho3_md::{Loc, MdError};

pub(super) type Table = [(serde_spanned::Spanned<String>, serde_spanned::Spanned<Node>)];

pub(super) fn entry<'t>(
    t: &'t Table,
    key: &str,
) -> Option<&'t (serde_spanned::Spanned<String>, serde_spanned::Spanned<Node>)> {
    t.iter().find(|(k, _)| k.get_ref() == key)
}

/// Reads the tree, collecting every error.
pub(super) struct Reader<'s> {
    pub(super) src: &'s Source<'s>,
    pub(super) errors: Vec<MdError>,
}

impl Reader<'_> {
    pub(super) fn loc(&self, span: &std::ops::Range<usize>) -> Loc {
        self.src.loc(Some(span))
    }

    pub(super) fn invalid(
        &mut self,
        span: &std::ops::Range<usize>,
        key: &str,
        rule: &str,
        got: Option<String>,
    ) {
        self.errors.push(MdError::Invalid {
            loc: self.loc(span),
            key: key.to_string(),
            rule: rule.to_string(),
            got,
        });
    }

    pub(super) fn unknown_keys(&mut self, t: &Table, path: &str, allowed: &'static [&'static str]) {
        for (k, _) in t {
            if !allowed.contains(&k.get_ref().as_str()) {
                self.errors.push(MdError::UnknownKey {
                    loc: self.loc(&k.span()),
                    key: format!("{path}.{}", k.get_ref()),
                    section: false,
                    allowed,
                });
            }
        }
    }

    pub(super) fn table<'t>(
        &mut self,
        root: &'t Table,
        name: &str,
    ) -> Option<(&'t Table, std::ops::Range<usize>)> {
        let (k, v) = entry(root, name)?;
        match v.get_ref() {
            Node::Table(t) => Some((t, k.span())),
            other => {
                self.errors.push(MdError::WrongType {
                    loc: self.loc(&v.span()),
                    key: name.to_string(),
                    expected: "a table",
                    got: other.describe(),
                });
                None
            }
        }
    }

    /// A number; `rule` names the admissible range, `ok` checks it.
    pub(super) fn num(
        &mut self,
        t: &Table,
        path: &str,
        key: &str,
        expected: &'static str,
        ok: fn(f64) -> bool,
        rule: &str,
    ) -> Option<f64> {
        let (_, v) = entry(t, key)?;
        let p = format!("{path}.{key}");
        let x = match v.get_ref() {
            Node::Float(x) => *x,
            Node::Int(i) => *i as f64,
            other => {
                self.errors.push(MdError::WrongType {
                    loc: self.loc(&v.span()),
                    key: p,
                    expected,
                    got: other.describe(),
                });
                return None;
            }
        };
        if !ok(x) {
            self.invalid(&v.span(), &p, rule, Some(rho3_md::tree::fmt_num(x)));
            return None;
        }
        Some(x)
    }

    pub(super) fn string(
        &mut self,
        t: &Table,
        path: &str,
        key: &str,
    ) -> Option<(String, std::ops::Range<usize>)> {
        let (_, v) = entry(t, key)?;
        match v.get_ref() {
            Node::Str(s) => Some((s.clone(), v.span())),
            other => {
                self.errors.push(MdError::WrongType {
                    loc: self.loc(&v.span()),
                    key: format!("{path}.{key}"),
                    expected: "a string",
                    got: other.describe(),
                });
                None
            }
        }
    }

    /// An array of `n` finite numbers (`lens` lists the lengths allowed).
    pub(super) fn array(
        &mut self,
        t: &Table,
        path: &str,
        key: &str,
        lens: &[usize],
        expected: &'static str,
    ) -> Option<Vec<f64>> {
        let (_, v) = entry(t, key)?;
        let p = format!("{path}.{key}");
        let Node::Array(items) = v.get_ref() else {
            self.errors.push(MdError::WrongType {
                loc: self.loc(&v.span()),
                key: p,
                expected,
                got: v.get_ref().describe(),
            });
            return None;
        };
        if !lens.contains(&items.len()) {
            self.errors.push(MdError::WrongType {
                loc: self.loc(&v.span()),
                key: p,
                expected,
                got: v.get_ref().describe(),
            });
            return None;
        }
        let mut out = Vec::with_capacity(items.len());
        for (i, item) in items.iter().enumerate() {
            let pi = format!("{p}[{i}]");
            match item.get_ref() {
                Node::Float(x) if x.is_finite() => out.push(*x),
                Node::Int(x) => out.push(*x as f64),
                Node::Float(x) => {
                    self.invalid(
                        &item.span(),
                        &pi,
                        "must be a finite number",
                        Some(rho3_md::tree::fmt_num(*x)),
                    );
                    return None;
                }
                other => {
                    self.errors.push(MdError::WrongType {
                        loc: self.loc(&item.span()),
                        key: pi,
                        expected: "a number",
                        got: other.describe(),
                    });
                    return None;
                }
            }
        }
        Some(out)
    }

    pub(super) fn missing(&mut self, span: &std::ops::Range<usize>, key: String) {
        self.errors.push(MdError::Missing {
            loc: self.loc(span),
            key,
            section: false,
        });
    }

    /// An integer in `0..=max`.
    pub(super) fn small_int(&mut self, t: &Table, path: &str, key: &str, max: i64) -> Option<u8> {
        let (_, v) = entry(t, key)?;
        let p = format!("{path}.{key}");
        match v.get_ref() {
            Node::Int(i) if (0..=max).contains(i) => Some(*i as u8),
            Node::Int(i) => {
                self.invalid(
                    &v.span(),
                    &p,
                    &format!("must be 0 to {max}"),
                    Some(i.to_string()),
                );
                None
            }
            other => {
                self.errors.push(MdError::WrongType {
                    loc: self.loc(&v.span()),
                    key: p,
                    expected: "an integer",
                    got: other.describe(),
                });
                None
            }
        }
    }
}

pub(super) fn positive(x: f64) -> bool {
    x.is_finite() && x > 0.0
}

pub(super) fn percent(x: f64) -> bool {
    x > 0.0 && x <= 100.0
}
