//! Parity of the CP generator with the Pascal reference: every row of the golden files that
//! `pascal_ref/t35_df_golden.pas` writes (`make -C pascal_ref golden`) recomputed by the Rust
//! core, **bit for bit** (issue 14: the same operations in the same order, and `libm`'s
//! trigonometry on both sides; [`rho3_t35_tests::bits`]):
//!
//! - `df_lin.csv`: Paul's parameters and DF_LIN(r) of random and degenerate segments;
//! - `df_circ.csv`: the circle (centre, radius, angles), DF_CIRC(r), and the refusal codes;
//! - `cp_moves.csv` (with `cp_moves_def.csv`): whole CP moves on piap120, every IPO cycle's
//!   r, target pose and the axes RTRANP35 gives seeded with the previous cycle's.
//!
//! A mismatch prints the case id, the column, the expected (Pascal) and the actual (Rust)
//! value with their bits. `--nocapture` prints per file the values compared, how many are
//! not bit-identical (0) and the largest difference in ulps (0). Angles are compared as
//! they are, not modulo a turn: both sides normalise them with the same operations.

use rho3_t35::consts::DEG_TO_RAD;
use rho3_t35::cp::{cp_step, AxisLimits, AxisState, CpLimits, CpMove, Dyn};
use rho3_t35::df_circ::{circ_params, df_circ, CircError};
use rho3_t35::df_lin::{df_lin, lin_params, Ori};
use rho3_t35::frame::Frame;
use rho3_t35::timelaw::Profile;
use rho3_t35::{REALFELD, T35, TTRAN};
use rho3_t35_tests::bits::{mismatch, Parity};
use rho3_t35_tests::csv::{self, parse_f64};
use rho3_t35_tests::repo_root;

/// Mismatches printed per file at most.
const SHOW_MAX: usize = 20;

struct Cmp {
    file: &'static str,
    parity: Parity,
    bad: Vec<String>,
}

impl Cmp {
    fn new(file: &'static str) -> Cmp {
        Cmp {
            file,
            parity: Parity::default(),
            bad: Vec::new(),
        }
    }

    /// Compares one value bit for bit.
    fn num(&mut self, id: &str, col: &str, exp: f64, act: f64) {
        let at = format!("{id} {col}");
        if !self.parity.see(exp, act, &at) && self.bad.len() < SHOW_MAX {
            self.bad.push(mismatch(&at, exp, act));
        }
    }

    fn finish(self, rows: usize) {
        println!("{}: {rows} rows, {}", self.file, self.parity.summary());
        assert!(
            self.bad.is_empty(),
            "{}: mismatches:\n{}",
            self.file,
            self.bad.join("\n")
        );
    }
}

fn golden(name: &str) -> csv::Csv {
    csv::read(&repo_root().join("fixtures/golden").join(name))
}

fn col(c: &csv::Csv, name: &str) -> usize {
    c.header
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column {name}"))
}

fn nums(row: &[String], from: usize, n: usize) -> Vec<f64> {
    (from..from + n)
        .map(|i| parse_f64(&row[i]).unwrap_or_else(|| panic!("not a number: {}", row[i])))
        .collect()
}

fn frame(v: &[f64]) -> Frame {
    Frame::from_xyz_oat(
        [v[0], v[1], v[2]],
        [v[3] * DEG_TO_RAD, v[4] * DEG_TO_RAD, v[5] * DEG_TO_RAD],
    )
}

fn ori(s: &str) -> Ori {
    match s {
        "var" => Ori::Var,
        "constant" => Ori::Constant,
        "joint" => Ori::Joint,
        "path" => Ori::Path,
        _ => panic!("bad ori {s}"),
    }
}

/// Compares DF (9 rotation entries, 3 position) from `row[from..]`.
fn cmp_df(c: &mut Cmp, id: &str, row: &[String], from: usize, d: &Frame) {
    let exp = nums(row, from, 12);
    for i in 0..3 {
        for j in 0..3 {
            c.num(
                id,
                &format!("d{}{}", i + 1, j + 1),
                exp[3 * i + j],
                d.r[i][j],
            );
        }
    }
    for (i, name) in ["dx", "dy", "dz"].iter().enumerate() {
        c.num(id, name, exp[9 + i], d.p[i]);
    }
}

#[test]
fn df_lin_matches_the_pascal_reference() {
    let g = golden("df_lin.csv");
    assert!(g.rows.len() >= 3600, "{} rows", g.rows.len());
    let (r_col, p_col, d_col) = (col(&g, "r"), col(&g, "p_x"), col(&g, "d11"));
    let mut c = Cmp::new("df_lin.csv");
    for (_, row) in &g.rows {
        let id = &row[0];
        let v = nums(row, 2, 12);
        let p = lin_params(&frame(&v[..6]), &frame(&v[6..]));
        let exp = nums(row, p_col, 6);
        for (k, (name, act)) in [
            ("p_x", p.x),
            ("p_y", p.y),
            ("p_z", p.z),
            ("p_psi", p.psi),
            ("p_theta", p.theta),
            ("p_phi", p.phi),
        ]
        .into_iter()
        .enumerate()
        {
            c.num(id, name, exp[k], act);
        }
        let r = nums(row, r_col, 1)[0];
        cmp_df(&mut c, id, row, d_col, &df_lin(&p, ori(&row[1]), r));
    }
    c.finish(g.rows.len());
}

#[test]
fn df_circ_matches_the_pascal_reference() {
    let g = golden("df_circ.csv");
    assert!(g.rows.len() >= 2700, "{} rows", g.rows.len());
    let (code_col, r_col, c_col, d_col) =
        (col(&g, "code"), col(&g, "r"), col(&g, "cx"), col(&g, "d11"));
    let mut c = Cmp::new("df_circ.csv");
    let mut refused = 0;
    for (_, row) in &g.rows {
        let id = &row[0];
        let v = nums(row, 2, 15);
        let aux = [v[6], v[7], v[8]];
        let got = circ_params(&frame(&v[..6]), &aux, &frame(&v[9..]), ori(&row[1]));
        let code: i32 = row[code_col].parse().unwrap();
        let act_code = match &got {
            Ok(_) => 0,
            Err(CircError::Coincident) => 1,
            Err(CircError::Colinear) => 2,
        };
        assert_eq!(
            act_code, code,
            "{id}: refusal code expected (Pascal) {code}, actual (Rust) {act_code}"
        );
        let Ok(p) = got else {
            refused += 1;
            continue;
        };
        let exp = nums(row, c_col, 6);
        for (k, (name, act)) in [
            ("cx", p.center[0]),
            ("cy", p.center[1]),
            ("cz", p.center[2]),
            ("radius", p.radius),
            ("angle", p.angle),
            ("aux_angle", p.aux_angle),
        ]
        .into_iter()
        .enumerate()
        {
            c.num(id, name, exp[k], act);
        }
        let r = nums(row, r_col, 1)[0];
        cmp_df(&mut c, id, row, d_col, &df_circ(&p, r));
    }
    assert_eq!(refused, 4, "colinear, colinear 1e-4, coincident 1e-8 twice");
    c.finish(g.rows.len());
}

/// The golden CP moves are made on piap120: no base, no tool, default limits.
fn piap120() -> T35 {
    let m = rho3_t35_tests::md::load(&repo_root().join("fixtures/md/piap120.toml")).unwrap();
    assert!(m.base_xyz == [0.0; 3] && m.base_oat == [0.0; 3] && m.tool_xyz == [0.0; 3]);
    assert!(m.limits.iter().all(Option::is_none) && m.max_iter.is_none());
    let l = m.l;
    let t = TTRAN::t35(
        [l[0], l[1], l[2], l[3], l[4], l[5], l[6]],
        m.f,
        m.pm_1 as i8,
        m.axes as i8,
    );
    let mut t35 = T35::default();
    t35.trafo_init35(&t, 1).unwrap();
    t35
}

#[test]
fn whole_cp_moves_match_the_pascal_reference() {
    let defs = golden("cp_moves_def.csv");
    let g = golden("cp_moves.csv");
    let mut t35 = piap120();
    let wide = AxisLimits {
        vel: [1e12; 6],
        acc: [1e15; 6],
        jerk: [1e18; 6],
    };
    let mut c = Cmp::new("cp_moves.csv");
    let mut row_i = 0;
    for (_, d) in &defs.rows {
        let name = &d[0];
        let v = nums(d, 1, 12);
        let circ = d[13] == "1";
        let aux = nums(d, 14, 3);
        let o = ori(&d[17]);
        let x = nums(d, 18, 8);
        let dynv = |vel: f64, acc: f64| Dyn {
            vel,
            acc,
            dec: acc,
            jerk: 1.0,
        };
        let lim = CpLimits {
            path: dynv(x[0], x[1]),
            ori1: dynv(x[2], x[3]),
            ori2: dynv(x[4], x[5]),
        };
        let mut mk: REALFELD = [0.0; 20];
        mk[..6].copy_from_slice(&v[..6]);
        let mut rk: REALFELD = [0.0; 20];
        t35.vtranp35(&mk, &mut rk, 1).unwrap();
        let t1 = frame(&rk[..6]);
        let g1 = t35.slot_mut(1).unwrap();
        let aux3 = [aux[0], aux[1], aux[2]];
        let mv = CpMove::plan(
            g1,
            &mk,
            &t1,
            circ.then_some(&aux3),
            &frame(&v[6..]),
            o,
            &lim,
            &wide,
            Profile::Trapezoid,
            x[6],
            x[7],
        )
        .unwrap_or_else(|e| panic!("{name}: {e}"));
        let mut st = AxisState::at_rest(mk, [rk[3], rk[4], rk[5]]);
        let rows: Vec<&Vec<String>> = g.rows[row_i..]
            .iter()
            .map(|(_, r)| r)
            .take_while(|r| r[0].starts_with(&format!("{name}-k")))
            .collect();
        row_i += rows.len();
        assert_eq!(
            rows.len() as u32,
            mv.law.cycles,
            "{name}: cycles expected (Pascal) {}, actual (Rust) {}",
            rows.len(),
            mv.law.cycles
        );
        for (k, row) in rows.iter().enumerate() {
            let id = &row[0];
            let step = cp_step(g1, &mv, k as u32 + 1, &mut st, &wide);
            let code: i16 = row[1].parse().unwrap();
            assert_eq!(step.cycle.trans_err, code, "{id}: trans_err");
            let e = nums(row, 3, 13);
            c.num(id, "r", e[0], step.cycle.r);
            for i in 0..6 {
                c.num(id, &format!("rk{}", i + 1), e[1 + i], step.cycle.target[i]);
                c.num(id, &format!("mk{}", i + 1), e[7 + i], step.cycle.mk[i]);
            }
        }
    }
    assert_eq!(row_i, g.rows.len(), "rows of unknown moves in cp_moves.csv");
    assert!(defs.rows.len() >= 4);
    c.finish(g.rows.len());
}
