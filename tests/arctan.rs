//! `ARC_TAN` against the Pascal reference's own output (fixtures/golden/arctan.txt, written by
//! `make -C pascal_ref golden` from pascal_ref/t35_arctan_check.pas): 107 cases around
//! `EPS_ARC`, signed zeros and all four quadrants.

use rho3_t35::ARC_TAN;
use rho3_t35_tests::repo_root;

/// Free Pascal evaluates `ARCTAN(Z/N) ± PI_` in x87 extended precision and rounds once; Rust
/// rounds the arctangent and the sum separately: at most 2 ulp apart (rad).
fn tolerance(x: f64) -> f64 {
    4.0 * f64::EPSILON * x.abs().max(1.0)
}

#[test]
fn arc_tan_matches_the_pascal_reference_case_by_case() {
    let path = repo_root().join("fixtures/golden/arctan.txt");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut n = 0;
    let mut worst: f64 = 0.0;
    for (line_no, line) in text.lines().enumerate() {
        let f: Vec<f64> = line
            .split_whitespace()
            .map(|t| {
                t.parse()
                    .unwrap_or_else(|e| panic!("line {}: {t:?}: {e}", line_no + 1))
            })
            .collect();
        assert_eq!(f.len(), 3, "line {}: {line:?}", line_no + 1);
        let (z, nn, expected) = (f[0], f[1], f[2]);
        let actual = ARC_TAN(z, nn);
        let dev = (actual - expected).abs();
        assert!(
            dev <= tolerance(expected),
            "case {} (z = {z:e}, n = {nn:e}): expected {expected:e}, actual {actual:e}",
            line_no + 1
        );
        worst = worst.max(dev);
        n += 1;
    }
    eprintln!("ARC_TAN: {n} cases, max deviation {worst:e} rad");
    assert_eq!(n, 107);
}
