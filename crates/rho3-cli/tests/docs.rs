//! Docs that run: every ```` ```console ```` example of README.md and docs/cli.md is executed
//! here, command by command, and its output compared with the one shown (issue 15, B8).
//!
//! - A line `$ CMD` is a command (a trailing `\` continues it on the next line); the lines up
//!   to the next command are what it prints, stdout and stderr together.
//! - Each file's commands run in order in one scratch directory holding `fixtures/` and
//!   `pascal_ref/` of the repository (as links), with this build's `rho3` first on `PATH`,
//!   under `bash`. `$?` is the previous command's exit status, so `echo $?` shows it.
//! - Matching: a line `...` stands for any lines (none included); `[..]` in a line for any
//!   text; trailing blanks are ignored. Timings vary: on a line with `µs` the numbers are not
//!   compared.
//! - Commands that need the Pascal reference's build (`pascal_ref/build/`) are skipped when
//!   it is absent, unless `RHO3_DOCS_NEED_PASCAL` is set (CI builds it before the tests).

use std::path::{Path, PathBuf};
use std::process::Command;

mod common;

/// One command of an example and what it should print.
#[derive(Debug)]
struct Case {
    /// `FILE:LINE` of the command.
    at: String,
    cmd: String,
    want: Vec<String>,
}

/// The commands of the console blocks of `text`.
fn cases(file: &str, text: &str) -> Vec<Case> {
    let mut out: Vec<Case> = Vec::new();
    let mut in_block = false;
    let mut cont = false;
    for (i, line) in text.lines().enumerate() {
        let fence = line.trim_start().starts_with("```");
        if !in_block {
            in_block = fence && line.trim() == "```console";
            continue;
        }
        if fence {
            in_block = false;
            continue;
        }
        if cont {
            let c = out.last_mut().expect("a command continues");
            c.cmd.push('\n');
            c.cmd.push_str(line);
            cont = line.ends_with('\\');
        } else if let Some(cmd) = line.strip_prefix("$ ") {
            out.push(Case {
                at: format!("{file}:{}", i + 1),
                cmd: cmd.to_string(),
                want: Vec::new(),
            });
            cont = cmd.ends_with('\\');
        } else if let Some(c) = out.last_mut() {
            c.want.push(line.to_string());
        }
    }
    out
}

/// A line with its numbers masked when it shows timings.
fn masked(line: &str) -> String {
    let line = line.trim_end();
    if !line.contains("µs") {
        return line.to_string();
    }
    let mut s = String::new();
    let mut in_num = false;
    for ch in line.chars() {
        let digit = ch.is_ascii_digit() || (in_num && ch == '.');
        if digit && !in_num {
            s.push('#');
        }
        if !digit {
            s.push(ch);
        }
        in_num = digit;
    }
    s
}

/// `line` against a pattern line with `[..]` wildcards.
fn line_matches(pat: &str, line: &str) -> bool {
    let parts: Vec<&str> = pat.split("[..]").collect();
    if parts.len() == 1 {
        return pat == line;
    }
    let Some(mut rest) = line.strip_prefix(parts[0]) else {
        return false;
    };
    let last = parts[parts.len() - 1];
    for p in &parts[1..parts.len() - 1] {
        match rest.find(p) {
            Some(k) => rest = &rest[k + p.len()..],
            None => return false,
        }
    }
    rest.ends_with(last)
}

/// The output lines against the pattern lines (`...` for any lines).
fn matches(pat: &[String], got: &[String]) -> bool {
    match pat.split_first() {
        None => got.is_empty(),
        Some((p, rest)) if p == "..." => (0..=got.len()).any(|k| matches(rest, &got[k..])),
        Some((p, rest)) => got
            .split_first()
            .is_some_and(|(g, grest)| line_matches(p, g) && matches(rest, grest)),
    }
}

/// A scratch directory for one file's examples.
fn scratch(root: &Path) -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let bin = dir.path().join(".bin");
    std::fs::create_dir(&bin).unwrap();
    std::os::unix::fs::symlink(env!("CARGO_BIN_EXE_rho3"), bin.join("rho3")).unwrap();
    for d in ["fixtures", "pascal_ref"] {
        std::os::unix::fs::symlink(root.join(d), dir.path().join(d)).unwrap();
    }
    (dir, bin)
}

fn run_file(name: &str) -> Vec<String> {
    let root = common::root().canonicalize().unwrap();
    let text = std::fs::read_to_string(root.join(name)).unwrap();
    let cases = cases(name, &text);
    assert!(cases.len() > 3, "{name}: no console examples found");
    let (dir, bin) = scratch(&root);
    let path = format!(
        "{}:{}",
        bin.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let pascal = root.join("pascal_ref/build/t35_golden").exists();
    let need_pascal = std::env::var_os("RHO3_DOCS_NEED_PASCAL").is_some();
    let mut failures = Vec::new();
    let mut status = 0;
    for c in &cases {
        if c.cmd.contains("pascal_ref/build/") && !pascal {
            if need_pascal {
                failures.push(format!(
                    "{}: needs pascal_ref/build (make -C pascal_ref)",
                    c.at
                ));
            } else {
                eprintln!("{}: skipped (no pascal_ref/build): {}", c.at, c.cmd);
            }
            status = 0;
            continue;
        }
        let script = format!("(exit {status}); {{ {}\n}} 2>&1", c.cmd);
        let o = Command::new("bash")
            .arg("-c")
            .arg(&script)
            .current_dir(dir.path())
            .env("PATH", &path)
            .env_remove("CARGO_TERM_COLOR")
            .output()
            .unwrap();
        status = o.status.code().unwrap_or(128);
        let got: Vec<String> = String::from_utf8_lossy(&o.stdout)
            .lines()
            .map(masked)
            .collect();
        let want: Vec<String> = c.want.iter().map(|l| masked(l)).collect();
        if !matches(&want, &got) {
            failures.push(format!(
                "{}: $ {}\n--- expected\n{}\n--- actual (exit {status})\n{}",
                c.at,
                c.cmd,
                want.join("\n"),
                got.join("\n")
            ));
        }
    }
    failures
}

#[test]
fn the_readme_examples_run_as_shown() {
    let f = run_file("README.md");
    assert!(
        f.is_empty(),
        "{} example(s) differ:\n\n{}",
        f.len(),
        f.join("\n\n")
    );
}

#[test]
fn the_cli_reference_examples_run_as_shown() {
    let f = run_file("docs/cli.md");
    assert!(
        f.is_empty(),
        "{} example(s) differ:\n\n{}",
        f.len(),
        f.join("\n\n")
    );
}

#[test]
fn the_matcher_elides_lines_and_text() {
    let v = |s: &[&str]| s.iter().map(|x| x.to_string()).collect::<Vec<_>>();
    assert!(matches(&v(&["a", "...", "d"]), &v(&["a", "b", "c", "d"])));
    assert!(matches(&v(&["a", "...", "b"]), &v(&["a", "b"])));
    assert!(!matches(&v(&["a", "...", "d"]), &v(&["a", "b"])));
    assert!(line_matches("x[..]z", "xyyz") && !line_matches("x[..]z", "xyy"));
    assert_eq!(masked("median 1.03 µs (0.0086 %)"), "median # µs (# %)");
    let c = cases(
        "t.md",
        "```console\n$ a \\\n  b\nout\n$ c\n```\n```sh\n$ d\n```\n",
    );
    assert_eq!(c.len(), 2);
    assert_eq!(
        (c[0].cmd.as_str(), &c[0].want[..]),
        ("a \\\n  b", &["out".to_string()][..])
    );
}
