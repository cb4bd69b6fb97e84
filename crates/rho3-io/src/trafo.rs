//! VTRANP35 and RTRANP35 over point files: every row of a point stream through the
//! transformation, the result rows in the Pascal golden driver's format, and what the run
//! did (rows per `TRANS_ERR` code, rows outside `[joints]`).
//!
//! | direction | input header | output header |
//! |---|---|---|
//! | VTRAN | `id,kin,mk1..mkN,rk1..rkN` | `id,trans_err,iter,rk1..rkN` |
//! | RTRAN | `id,kin,rk1..rkN,mk1..mkN` or `id,trans_err,iter,rk1..rkN` | `id,trans_err,iter,mk1..mkN` |
//!
//! N (6..20) comes from the header. The second group of the input is the incoming output
//! array (old O, A, T for VTRAN, old axes for RTRAN); on failure it is written back unchanged.

use std::io::Write;

use rho3_md::Joints;
use rho3_t35::{ik, TransErr, REALFELD, T35};

use crate::number::write_f64;
use crate::points::{numbered, point_header_axes, CsvError, CsvReader};

/// A solution inside `[joints]`: its axes, its configuration and free-axis flags, and its
/// distance from the old axes by RTRAN's metric (L∞, L2; rad).
type InLimits = (REALFELD, (ik::Config, u8), (f64, f64));

/// Which transformation a point file runs through.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Direction {
    /// `VTRANP35`: machine axes to the TCP.
    Vtran,
    /// `RTRANP35`: the TCP to machine axes.
    Rtran,
}

impl Direction {
    /// `vtran` or `rtran`.
    pub fn name(self) -> &'static str {
        match self {
            Direction::Vtran => "vtran",
            Direction::Rtran => "rtran",
        }
    }
    /// Input column prefixes: (given, incoming output).
    pub fn prefixes(self) -> (&'static str, &'static str) {
        match self {
            Direction::Vtran => ("mk", "rk"),
            Direction::Rtran => ("rk", "mk"),
        }
    }
}

/// What `rho3 rtran` returns per point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RtranMode {
    /// RTRANP35: the nearest solution.
    Nearest,
    /// Every solution, one row each, nearest first.
    All,
    /// Every solution and every extra 360° turn of an axis that keeps the pose and lies
    /// inside `[joints]`, one row each, nearest first (`rtran --all --in-limits`).
    AllInLimits,
    /// The nearest solution in one configuration (flags, and the branch index when the
    /// flag says so).
    Config(ik::Config, bool),
}

/// What a run did, for the summary line.
#[derive(Debug, Default)]
pub struct RunStats {
    /// Rows transformed.
    pub rows: u64,
    /// Rows per `TRANS_ERR` code (index = code, 0 = ok; codes above 30 counted at 31).
    pub codes: [u64; 32],
    /// Rows outside the `[joints]` ranges, per axis 1..6, and in total.
    pub outside_axis: [u64; 6],
    /// Rows with at least one axis outside.
    pub outside_rows: u64,
    /// Rows checked against `[joints]`.
    pub checked_rows: u64,
}

/// What [`transform`] runs: the slots, the direction and (RTRAN) which solutions.
pub struct Batch<'a> {
    /// The slots; rows call the one their `kin` names.
    pub t35: &'a mut T35,
    /// The slot of rows read from `vtran`'s output, which have no `kin`.
    pub kin: i8,
    /// VTRAN or RTRAN.
    pub dir: Direction,
    /// RTRAN: which solutions.
    pub mode: RtranMode,
    /// The machine data's `[joints]`: rows outside them are counted.
    pub joints: Option<&'a Joints>,
}

/// Why a point file could not be run through.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum TrafoError {
    /// The input is unreadable or malformed.
    #[error(transparent)]
    Csv(#[from] CsvError),
    /// The output failed.
    #[error("{file}: {source}")]
    Write {
        /// The output's name.
        file: String,
        /// The reason.
        source: std::io::Error,
    },
}

/// Runs the rows of `r` through VTRANP35 or RTRANP35 into `out` (named `out_name` in
/// messages), one row in memory at a time; `progress(bytes_read)` every 1024 rows. The input
/// header is `id,kin,G1..GN,O1..ON` (G the given array, O the incoming output array), or for
/// RTRAN also `vtran`'s output `id,trans_err,iter,rk1..rkN`.
pub fn transform(
    b: Batch<'_>,
    r: &mut CsvReader,
    out: &mut dyn Write,
    out_name: &str,
    progress: &mut dyn FnMut(u64),
) -> Result<RunStats, TrafoError> {
    let Batch {
        t35,
        kin: slot,
        dir,
        mode,
        joints,
    } = b;
    let werr = |e| TrafoError::Write {
        file: out_name.to_string(),
        source: e,
    };
    let (given, old) = dir.prefixes();
    // RTRAN also reads VTRAN's output: `id,trans_err,iter,rk1..rkN`, in slot --kin from
    // all-zero old axes; a row VTRAN failed keeps its code.
    let chained = dir == Direction::Rtran && point_header_axes(&r.header, "rk", "mk").is_none();
    let n = if chained {
        vtran_output_axes(&r.header)
    } else {
        point_header_axes(&r.header, given, old)
    }
    .ok_or_else(|| {
        r.header_error(match dir {
            Direction::Vtran => "`id,kin,mk1,...,mkN,rk1,...,rkN` with N = 6..20".into(),
            Direction::Rtran => "`id,kin,rk1,...,rkN,mk1,...,mkN` or `id,trans_err,iter,rk1,...,rkN` (vtran's output) with N = 6..20".into(),
        })
    })?;

    let mut line = String::with_capacity(64 + 24 * n);
    line.push_str("id,trans_err,iter");
    if matches!(mode, RtranMode::All | RtranMode::AllInLimits) {
        line.push_str(ALL_COLUMNS);
    }
    for c in numbered(old, n) {
        line.push(',');
        line.push_str(&c);
    }
    line.push('\n');
    out.write_all(line.as_bytes()).map_err(werr)?;

    let mut st = RunStats::default();
    let (mut a, mut b): (REALFELD, REALFELD) = ([0.0; 20], [0.0; 20]);
    while r.next_row()?.is_some() {
        let id = r.id_at(0)?;
        a.fill(0.0);
        b.fill(0.0);
        let kin8 = if chained {
            for (i, x) in a[..n].iter_mut().enumerate() {
                *x = r.f64_at(3 + i)?;
            }
            match r.i64_at(1)? {
                0 => Ok(slot),
                c => Err(TransErr::from_code(c.clamp(0, i16::MAX as i64) as i16)
                    .unwrap_or(TransErr::InvalidMachineData)),
            }
        } else {
            let kin = r.i64_at(1)?;
            for i in 0..n {
                a[i] = r.f64_at(2 + i)?;
                b[i] = r.f64_at(2 + n + i)?;
            }
            i8::try_from(kin).map_err(|_| TransErr::KinOutOfRange)
        };
        let (code, iter) = match dir {
            Direction::Vtran => match kin8.and_then(|k| t35.vtranp35(&a, &mut b, k)) {
                Ok(()) => (0, 0),
                Err(e) => (e.code(), 0),
            },
            Direction::Rtran => match mode {
                RtranMode::Nearest => match kin8.and_then(|k| t35.rtranp35(&a, &mut b, k)) {
                    Ok(it) => (0, it),
                    Err(e) => (e.code(), 0),
                },
                RtranMode::Config(want, with_index) => {
                    match kin8.and_then(|k| t35.rtranp35_cfg(&a, &mut b, want, with_index, k)) {
                        Ok(()) => (0, 0),
                        Err(e) => (e.code(), 0),
                    }
                }
                RtranMode::All | RtranMode::AllInLimits => {
                    let lim = joints.filter(|_| mode == RtranMode::AllInLimits);
                    let rows = all_rows(t35, kin8, id, &a, &b, n, lim);
                    st.rows += 1;
                    let code = rows.0;
                    st.codes[(code.max(0) as usize).min(31)] += 1;
                    out.write_all(rows.1.as_bytes()).map_err(werr)?;
                    if st.rows % 1024 == 0 {
                        progress(r.bytes_read());
                    }
                    continue;
                }
            },
        };
        st.rows += 1;
        st.codes[(code.max(0) as usize).min(31)] += 1;
        if let Some(j) = joints {
            // VTRAN: the axes given; RTRAN: the axes found (failed rows have none).
            let axes = match dir {
                Direction::Vtran => Some(&a),
                Direction::Rtran => (code == 0).then_some(&b),
            };
            if let Some(mk) = axes {
                st.checked_rows += 1;
                let bad = j.outside(&mk[..6]);
                for &ax in &bad {
                    st.outside_axis[ax] += 1;
                }
                st.outside_rows += u64::from(!bad.is_empty());
            }
        }
        line.clear();
        line.push_str(id);
        line.push(',');
        line.push_str(&code.to_string());
        line.push(',');
        line.push_str(&iter.to_string());
        for &x in &b[..n] {
            line.push(',');
            write_f64(&mut line, x);
        }
        line.push('\n');
        out.write_all(line.as_bytes()).map_err(werr)?;
        if st.rows % 1024 == 0 {
            progress(r.bytes_read());
        }
    }
    Ok(st)
}

/// The axis count N of VTRAN's output header `id,trans_err,iter,rk1..rkN`.
fn vtran_output_axes(header: &[String]) -> Option<usize> {
    let n = header.len().checked_sub(3)?;
    let ok = (6..=20).contains(&n)
        && header[..3] == ["id", "trans_err", "iter"]
        && header[3..] == numbered("rk", n)[..];
    ok.then_some(n)
}

/// The columns `rho3 rtran --all` adds after `iter`: the number of solutions, the rank
/// (0 = nearest), the configuration byte and its flags, the branch index, KUKA's Status and
/// Turn (bit i set: axis i + 1 < 0), ABB's cfx, the quadrants cf1, cf4, cf6 of the axes and
/// the free axes (bit i: axis i + 1 moves along the continuum the solution is the nearest
/// member of; 0 when isolated).
const ALL_COLUMNS: &str =
    ",n,rank,cfg,back,below,wrist_neg,index,kuka_s,kuka_t,abb_cfx,abb_cf1,abb_cf4,abb_cf6,free";

/// Most extra turns either way `--in-limits` tries per axis.
pub const MAX_EXTRA_TURNS: i32 = 2;
/// A turned variant is the same pose when its TCP is within this of the solution's (mm, and
/// deg for O, A, T modulo 360).
pub const SAME_POSE_TOL: f64 = 1e-6;

/// KUKA's Turn of axes `mk` (deg): bit i set when axis i + 1 is negative.
pub fn kuka_turn(mk: &[f64]) -> u8 {
    (0..6).fold(0u8, |t, i| t | (((mk[i] < 0.0) as u8) << i))
}

/// Every variant of solution `mk` by extra turns (at most [`MAX_EXTRA_TURNS`] per axis) that
/// lies inside `j` and keeps the TCP of `mk` (VTRANP35 in slot `kin`; the coupling can make a
/// turn of one axis move another joint).
fn turned_in_limits(t35: &mut T35, kin: i8, mk: &REALFELD, j: &Joints) -> Vec<REALFELD> {
    let mut base = [0.0; 20];
    if t35.vtranp35(mk, &mut base, kin).is_err() {
        return Vec::new();
    }
    let options: Vec<Vec<f64>> = (0..6)
        .map(|i| {
            (-MAX_EXTRA_TURNS..=MAX_EXTRA_TURNS)
                .map(|k| mk[i] + 360.0 * k as f64)
                .filter(|x| *x >= j.min_deg[i] && *x <= j.max_deg[i])
                .collect()
        })
        .collect();
    let mut out = Vec::new();
    let mut idx = [0usize; 6];
    if options.iter().any(Vec::is_empty) {
        return out;
    }
    loop {
        let mut v = *mk;
        for i in 0..6 {
            v[i] = options[i][idx[i]];
        }
        let mut rk = [0.0; 20];
        rk[3..6].copy_from_slice(&base[3..6]);
        let same = t35.vtranp35(&v, &mut rk, kin).is_ok()
            && (0..6).all(|i| {
                let d = rk[i] - base[i];
                let d = if i >= 3 {
                    d - 360.0 * (d / 360.0).round()
                } else {
                    d
                };
                d.abs() <= SAME_POSE_TOL
            });
        if same {
            out.push(v);
        }
        // The next combination.
        let mut a = 0;
        while a < 6 {
            idx[a] += 1;
            if idx[a] < options[a].len() {
                break;
            }
            idx[a] = 0;
            a += 1;
        }
        if a == 6 {
            return out;
        }
    }
}

/// `rho3 rtran --all` for one point: its rows (id `ID.RANK`), and the code.
fn all_rows(
    t35: &mut T35,
    kin: Result<i8, TransErr>,
    id: &str,
    rk: &REALFELD,
    old: &REALFELD,
    n: usize,
    in_limits: Option<&Joints>,
) -> (i16, String) {
    let mut sols = [[0.0; 20]; ik::MAX_SOLUTIONS];
    let mut cfg = [ik::Config::from_byte(0); ik::MAX_SOLUTIONS];
    let mut free = [0u8; ik::MAX_SOLUTIONS];
    let r = kin.and_then(|k| t35.rtranp35_all_free(rk, old, &mut sols, &mut cfg, &mut free, k));
    let mut s = String::new();
    let row = |s: &mut String,
               rank: usize,
               code: i16,
               count: usize,
               c: Option<(&ik::Config, u8)>,
               mk: &REALFELD| {
        s.push_str(&format!("{id}.{rank},{code},0,{count},{rank}"));
        match c {
            Some((c, f)) => {
                let quadrant = |x: f64| (x / 90.0).floor() as i64;
                s.push_str(&format!(
                    ",{},{},{},{},{},{},{},{},{},{},{},{f}",
                    c.to_byte(),
                    c.back as u8,
                    c.below as u8,
                    c.wrist_neg as u8,
                    c.index,
                    c.kuka_status(),
                    kuka_turn(&mk[..6]),
                    c.abb_cfx(),
                    quadrant(mk[0]),
                    quadrant(mk[3]),
                    quadrant(mk[5])
                ));
            }
            None => s.push_str(",0,0,0,0,0,0,0,0,0,0,0,0"),
        }
        for &x in &mk[..n] {
            s.push(',');
            write_f64(s, x);
        }
        s.push('\n');
    };
    match (r, in_limits) {
        (Ok(count), None) => {
            for k in 0..count.min(ik::MAX_SOLUTIONS) {
                row(&mut s, k, 0, count, Some((&cfg[k], free[k])), &sols[k]);
            }
            (0, s)
        }
        (Ok(count), Some(j)) => {
            let kin = kin.unwrap_or(1);
            let mut v: Vec<InLimits> = Vec::new();
            for k in 0..count.min(ik::MAX_SOLUTIONS) {
                for m in turned_in_limits(t35, kin, &sols[k], j) {
                    let rad = |x: &REALFELD| -> [f64; 6] {
                        core::array::from_fn(|i| x[i] * rho3_t35::consts::DEG_TO_RAD)
                    };
                    let d = rho3_t35::axis_distance(&rad(&m), &rad(old));
                    v.push((m, (cfg[k], free[k]), d));
                }
            }
            // Nearest first by RTRAN's metric (stable: solutions, then turns, in order).
            let mut order: Vec<usize> = (0..v.len()).collect();
            order.sort_by(|&a, &b| {
                if rho3_t35::nearer(v[a].2, v[b].2) {
                    std::cmp::Ordering::Less
                } else if rho3_t35::nearer(v[b].2, v[a].2) {
                    std::cmp::Ordering::Greater
                } else {
                    std::cmp::Ordering::Equal
                }
            });
            if v.is_empty() {
                // No solution inside the ranges: one row, n = 0, the incoming axes.
                row(&mut s, 0, 0, 0, None, old);
            }
            for (rank, &i) in order.iter().enumerate() {
                row(
                    &mut s,
                    rank,
                    0,
                    v.len(),
                    Some((&v[i].1 .0, v[i].1 .1)),
                    &v[i].0,
                );
            }
            (0, s)
        }
        (Err(e), _) => {
            row(&mut s, 0, e.code(), 0, None, old);
            (e.code(), s)
        }
    }
}

impl RunStats {
    /// The summary line: `rho3 rtran: 3 rows, 1 ok, 2 failed (TRANS_ERR 2: 2) -> o.csv`.
    pub fn summary(&self, dir: Direction, out: &str) -> String {
        let st = self;
        let failed = st.rows - st.codes[0];
        let mut s = format!(
            "rho3 {}: {} rows, {} ok, {} failed",
            dir.name(),
            st.rows,
            st.codes[0],
            failed
        );
        if failed > 0 {
            let parts: Vec<String> = (1..32)
                .filter(|&c| st.codes[c] > 0)
                .map(|c| format!("TRANS_ERR {c}: {}", st.codes[c]))
                .collect();
            s.push_str(&format!(" ({})", parts.join(", ")));
        }
        s.push_str(&format!(" -> {out}"));
        s
    }

    /// The `[joints]` line: how many rows lie outside the ranges of `md_name`, per axis.
    pub fn joints_report(&self, md_name: &str) -> String {
        let st = self;
        let mut s = format!(
            "joints: {} of {} rows outside the [joints] ranges of {md_name}",
            st.outside_rows, st.checked_rows
        );
        if st.outside_rows > 0 {
            let parts: Vec<String> = (0..6)
                .filter(|&i| st.outside_axis[i] > 0)
                .map(|i| format!("axis {}: {}", i + 1, st.outside_axis[i]))
                .collect();
            s.push_str(&format!(" ({})", parts.join(", ")));
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(dir: Direction, text: &str) -> (String, RunStats) {
        let md = rho3_md::piap120();
        let mut t35 = T35::default();
        md.install(&mut t35, 1).unwrap();
        let mut r =
            CsvReader::new("p.csv", Box::new(std::io::Cursor::new(text.to_string()))).unwrap();
        let mut out = Vec::new();
        let b = Batch {
            t35: &mut t35,
            kin: 1,
            dir,
            mode: RtranMode::Nearest,
            joints: None,
        };
        let st = transform(b, &mut r, &mut out, "o.csv", &mut |_| {}).unwrap();
        (String::from_utf8(out).unwrap(), st)
    }

    #[test]
    fn vtran_then_rtran_of_its_output_goes_there_and_back() {
        let z = ",0,0,0,0,0,0";
        let (rk, st) = run(
            Direction::Vtran,
            &format!("id,kin,mk1,mk2,mk3,mk4,mk5,mk6,rk1,rk2,rk3,rk4,rk5,rk6\na,1,0,10,-10,0,45,0{z}\nb,2,0,0,0,0,45,0{z}\n"),
        );
        assert_eq!((st.rows, st.codes[0], st.codes[9]), (2, 1, 1));
        assert!(
            rk.starts_with(
                "id,trans_err,iter,rk1,rk2,rk3,rk4,rk5,rk6\na,0,0,3.5147186257614294E+001,"
            ),
            "{rk}"
        );
        let (mk, st) = run(Direction::Rtran, &rk);
        assert_eq!((st.rows, st.codes[0], st.codes[9]), (2, 1, 1), "{mk}");
        let a: Vec<f64> = mk
            .lines()
            .nth(1)
            .unwrap()
            .split(',')
            .skip(3)
            .map(|x| x.parse().unwrap())
            .collect();
        for (got, want) in a.iter().zip([0.0, 10.0, -10.0, 0.0, 45.0, 0.0]) {
            assert!((got - want).abs() < 1e-9, "{a:?}");
        }
        assert!(mk.contains("\nb,9,0,0.0000000000000000E+000,"), "{mk}");
        assert_eq!(
            st.summary(Direction::Rtran, "o.csv"),
            "rho3 rtran: 2 rows, 1 ok, 1 failed (TRANS_ERR 9: 1) -> o.csv"
        );
    }

    #[test]
    fn summaries_name_codes_and_axes() {
        let mut st = RunStats {
            rows: 3,
            ..RunStats::default()
        };
        st.codes[0] = 1;
        st.codes[2] = 2;
        assert_eq!(
            st.summary(Direction::Rtran, "o.csv"),
            "rho3 rtran: 3 rows, 1 ok, 2 failed (TRANS_ERR 2: 2) -> o.csv"
        );
        st.checked_rows = 3;
        st.outside_rows = 1;
        st.outside_axis[4] = 1;
        assert_eq!(
            st.joints_report("m.toml"),
            "joints: 1 of 3 rows outside the [joints] ranges of m.toml (axis 5: 1)"
        );
    }
}
