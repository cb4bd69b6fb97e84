//! The header drift check: `include/rho3_trafo.h` must be exactly what cbindgen 0.27.0
//! generates from this crate and the core's records with `cbindgen.toml`.
//!
//! Regenerate (bless) it with `RHO3_BLESS_HEADER=1 cargo test -p rho3-ffi --test header`.

use std::path::{Path, PathBuf};

fn crate_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn header_path() -> PathBuf {
    crate_dir().join("../../include/rho3_trafo.h")
}

fn generate() -> String {
    let dir = crate_dir();
    let config = cbindgen::Config::from_file(dir.join("cbindgen.toml")).expect("cbindgen.toml");
    let bindings = cbindgen::Builder::new()
        .with_crate(&dir)
        .with_config(config)
        .generate()
        .expect("cbindgen could not generate the header");
    let mut out = Vec::new();
    bindings.write(&mut out);
    String::from_utf8(out).expect("UTF-8 header")
}

/// The first differing line with a few lines of context on each side.
fn diff_start(want: &str, have: &str) -> String {
    let (w, h): (Vec<&str>, Vec<&str>) = (want.lines().collect(), have.lines().collect());
    let i = (0..w.len().max(h.len()))
        .find(|&i| w.get(i) != h.get(i))
        .unwrap_or(0);
    let mut s = format!("first difference at line {}:\n", i + 1);
    for j in i.saturating_sub(3)..(i + 4) {
        if let Some(l) = h.get(j) {
            s += &format!("- {:5} {l}\n", j + 1);
        }
        if let Some(l) = w.get(j) {
            s += &format!("+ {:5} {l}\n", j + 1);
        }
    }
    s
}

#[test]
fn header_is_current() {
    let generated = generate();
    let path = header_path();
    if std::env::var_os("RHO3_BLESS_HEADER").is_some() {
        std::fs::write(&path, &generated).expect("write include/rho3_trafo.h");
        eprintln!("blessed {}", path.display());
        return;
    }
    let current = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        current == generated,
        "include/rho3_trafo.h is stale (- checked in, + generated); regenerate with \
         RHO3_BLESS_HEADER=1 cargo test -p rho3-ffi --test header\n{}",
        diff_start(&generated, &current)
    );
}

#[test]
fn header_has_every_export_and_code() {
    let h = generate();
    for name in [
        "void VTRANP35(REALFELD *mk, REALFELD *rk, int8_t kin);",
        "void RTRANP35(REALFELD *rk, REALFELD *mk, int8_t kin);",
        "double ARC_TAN(double z, double n);",
        "int16_t TRAFO_INIT35(const struct TTRAN *tran, int8_t kin);",
        "int16_t rho3_md_load_toml(int8_t kin, const char *path);",
        "const char *rho3_trans_err_text(int16_t code);",
        "int16_t rho3_rtran_all(int8_t kin, const REALFELD *rk, REALFELD *mk_out, uint8_t *cfg_out, int16_t cap);",
        "#define RHO3_MAX_SOLUTIONS 16",
        "#define RHO3_CFG_BACK 1",
        "extern FTRAFO_GLOBAL TRAFO_GLOBAL;",
        "extern int16_t TRANS_ERR;",
        "extern int16_t TRF_CNT;",
        "typedef double REALFELD[MAX_ACHS];",
        "typedef struct TTRAFO_GLOBAL FTRAFO_GLOBAL[MAX_KIN];",
        "#define MAX_ACHS 20",
        "#define MAX_KIN 10",
        "#define MAX_ARMLANG 8",
        "#define RHO3_TRANS_OK 0",
        "#ifndef RHO3_TRAFO_H",
        "extern \"C\" {",
        "NOT REENTRANT PER KIN",
    ] {
        assert!(h.contains(name), "header lacks {name:?}");
    }
    let codes: Vec<_> = h
        .lines()
        .filter_map(|l| l.strip_prefix("#define RHO3_TRANS_ERR_"))
        .map(|l| l.split_whitespace().nth(1).unwrap().parse::<i16>().unwrap())
        .collect();
    assert_eq!(codes, (1..=15).collect::<Vec<_>>());
    assert!(Path::new(&header_path()).exists());
}
