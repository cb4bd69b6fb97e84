//! `ARC_TAN` against the Pascal reference's own output (fixtures/golden/arctan.txt, written by
//! `make -C pascal_ref golden` from pascal_ref/t35_arctan_check.pas): 107 cases around
//! `EPS_ARC`, signed zeros and all four quadrants, bit for bit: the reference's `ARC_TAN` uses
//! the port of libm's `atan` (`pascal_ref/t35_math.pas`) and adds the Double `PI_`, as Rust
//! does (issue 14).

use rho3_t35::ARC_TAN;
use rho3_t35_tests::bits::{identical, mismatch};
use rho3_t35_tests::repo_root;

#[test]
fn arc_tan_matches_the_pascal_reference_case_by_case() {
    let path = repo_root().join("fixtures/golden/arctan.txt");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut n = 0;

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
        assert!(
            identical(expected, actual),
            "{}",
            mismatch(
                &format!("case {} (z = {z:e}, n = {nn:e})", line_no + 1),
                expected,
                actual
            )
        );
        n += 1;
    }
    eprintln!("ARC_TAN: {n} cases, every one bit-identical");
    assert_eq!(n, 107);
}
