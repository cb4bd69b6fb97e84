//! The Rust record layout against the Free Pascal one, field by field.
//!
//! `pascal_ref/t35_layout.pas` prints `NAME OFFSET SIZE` for every record and field as FPC 3.2
//! lays them out with `{$PACKRECORDS C}`: the entries of `layout_entries()`, then those of
//! `variant_entries()`, then `FTRAFO_GLOBAL 0 11200`. `make -C pascal_ref layout` writes
//! `pascal_ref/build/layout.txt` and copies it to the checked-in
//! `fixtures/layout/fpc_layout.txt`. The checked-in copy is compared always (so the test
//! never skips silently), the fresh build output as well when it exists.

use std::path::Path;

use rho3_t35::layout::{layout_entries, variant_entries, FTRAFO_GLOBAL};
use rho3_t35_tests::repo_root;

/// The lines the Pascal dump must have, in order.
fn expected() -> Vec<(String, usize, usize)> {
    let mut v: Vec<(String, usize, usize)> = layout_entries()
        .iter()
        .chain(variant_entries().iter())
        .map(|e| (e.name.to_string(), e.offset, e.size))
        .collect();
    v.push((
        "FTRAFO_GLOBAL".into(),
        0,
        core::mem::size_of::<FTRAFO_GLOBAL>(),
    ));
    v
}

fn parse(path: &Path) -> Vec<(String, usize, usize)> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    text.lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty())
        .map(|(i, l)| {
            let f: Vec<&str> = l.split_whitespace().collect();
            assert_eq!(f.len(), 3, "{}:{}: `{l}`", path.display(), i + 1);
            let num = |s: &str| {
                s.parse::<usize>()
                    .unwrap_or_else(|_| panic!("{}:{}: `{s}`", path.display(), i + 1))
            };
            (f[0].to_string(), num(f[1]), num(f[2]))
        })
        .collect()
}

fn compare(path: &Path) {
    let want = expected();
    let got = parse(path);
    let mut bad = Vec::new();
    for (i, w) in want.iter().enumerate() {
        match got.get(i) {
            Some(g) if g == w => {}
            Some(g) => bad.push(format!(
                "line {}: Rust {} offset {} size {}, Pascal {} offset {} size {}",
                i + 1,
                w.0,
                w.1,
                w.2,
                g.0,
                g.1,
                g.2
            )),
            None => bad.push(format!("line {}: Rust {} missing in the dump", i + 1, w.0)),
        }
    }
    for g in got.iter().skip(want.len()) {
        bad.push(format!("Pascal {} has no Rust entry", g.0));
    }
    eprintln!(
        "{}: {} entries compared, {} differ",
        path.display(),
        want.len(),
        bad.len()
    );
    assert!(bad.is_empty(), "{}:\n{}", path.display(), bad.join("\n"));
}

#[test]
fn checked_in_fpc_layout_matches_layout_rs() {
    compare(&repo_root().join("fixtures/layout/fpc_layout.txt"));
}

#[test]
fn fresh_pascal_build_layout_matches_layout_rs() {
    let p = repo_root().join("pascal_ref/build/layout.txt");
    if p.exists() {
        compare(&p);
    } else {
        eprintln!(
            "{} not built (make -C pascal_ref layout); the checked-in copy is compared",
            p.display()
        );
    }
}
