//! `rho3 vtran`, `rho3 rtran` and `rho3 demo`: the transformation over point files.
//!
//! Input and output are the CSV formats of the Pascal golden driver (docs/cli.md):
//!
//! | command | input header | output header |
//! |---|---|---|
//! | vtran | `id,kin,mk1..mkN,rk1..rkN` | `id,trans_err,iter,rk1..rkN` |
//! | rtran | `id,kin,rk1..rkN,mk1..mkN` | `id,trans_err,iter,mk1..mkN` |
//!
//! N (6..20) comes from the header. The second group of the input is the incoming output
//! array (old O, A, T for VTRAN, old axes for RTRAN); on failure it is written back unchanged.

use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};

use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use rho3_md::MachineData;
use rho3_t35::{ik, trans_err_text, TransErr, REALFELD, T35};

use crate::CliError;
use rho3_io::number::write_f64;
use rho3_io::points::{numbered, CsvReader};
use rho3_io::trafo::{transform, Batch, RunStats};
pub use rho3_io::trafo::{Direction, RtranMode};
use rho3_io::Output;

/// The options `vtran` and `rtran` share.
#[derive(Args, Debug)]
pub struct TrafoArgs {
    /// Machine-data TOML file [default: the embedded fixtures/md/piap120.toml].
    #[arg(long, value_name = "FILE")]
    pub md: Option<PathBuf>,
    /// The KIN slot (1..10) the machine data is loaded into; rows with another kin get
    /// TRANS_ERR 9 (slot not initialised) or 8 (kin out of 1..10).
    #[arg(long, value_name = "N", default_value_t = 1, value_parser = clap::value_parser!(i8).range(1..=10))]
    pub kin: i8,
    /// Input CSV file, `-` or nothing for standard input.
    #[arg(value_name = "INPUT")]
    pub input: Option<PathBuf>,
    /// Output CSV file [default: standard output]. Written to a temporary file in the same
    /// directory and renamed at the end: an error or interruption leaves no partial file.
    #[arg(short, long, value_name = "OUTPUT")]
    pub output: Option<PathBuf>,
}

/// `rho3 vtran`.
#[derive(Args, Debug)]
pub struct VtranArgs {
    #[command(flatten)]
    pub t: TrafoArgs,
    /// One point instead of a file: machine axes MK1,...,MKN (deg, N = 6..20). On a terminal
    /// the result is shown with fixed decimals, else as a CSV row (which `rho3 rtran` reads).
    #[arg(long, value_name = "MK1,...,MK6", value_parser = parse_axes, allow_hyphen_values = true, conflicts_with = "input")]
    pub axes: Option<AxisList>,
}

/// `rho3 rtran`.
#[derive(Args, Debug)]
pub struct RtranArgs {
    #[command(flatten)]
    pub t: TrafoArgs,
    /// Every solution of each pose, nearest first: one output row per solution (id
    /// `ID.RANK`), with columns n, rank, cfg, back, below, wrist_neg, index, kuka_s, kuka_t,
    /// abb_cfx, abb_cf1, abb_cf4, abb_cf6, free after `iter` (free: the machine axes free on a
    /// singular set, bit i for axis i + 1; the row is the continuum's member nearest the old
    /// axes).
    #[arg(long, conflicts_with = "cfg")]
    pub all: bool,
    /// With --all: every solution and every extra 360° turn of an axis inside the machine
    /// data's [joints] (the targets a PTP to the pose may pick), nearest first; n = 0 when none
    /// lies inside.
    #[arg(long, requires = "all")]
    pub in_limits: bool,
    /// The nearest solution in one configuration: `front|back,up|down,pos|neg[,INDEX]`,
    /// `S=<0..7>[,INDEX]` (KUKA Status) or `cfx=<0..7>[,INDEX]` (ABB). Without INDEX any
    /// branch index; a row whose pose has no solution there gets TRANS_ERR 15.
    #[arg(long, value_name = "LABEL", value_parser = parse_cfg)]
    pub cfg: Option<(ik::Config, bool)>,
    /// One pose instead of a file: X,Y,Z,O,A,T (mm, deg). On a terminal the result is shown
    /// with fixed decimals, else as a CSV row.
    #[arg(long, value_name = "X,Y,Z,O,A,T", value_parser = crate::cmd_run::parse_list::<6>, allow_hyphen_values = true, conflicts_with = "input")]
    pub pose: Option<[f64; 6]>,
    /// With --pose: the old axes MK1,...,MK6 the solution is nearest to [default: all 0].
    #[arg(long, value_name = "MK1,...,MK6", value_parser = crate::cmd_run::parse_list::<6>, allow_hyphen_values = true, requires = "pose")]
    pub old: Option<[f64; 6]>,
}

impl RtranArgs {
    /// Which solutions.
    pub fn mode(&self) -> RtranMode {
        match (self.all, self.cfg) {
            (true, _) if self.in_limits => RtranMode::AllInLimits,
            (true, _) => RtranMode::All,
            (false, Some((c, i))) => RtranMode::Config(c, i),
            (false, None) => RtranMode::Nearest,
        }
    }
}

/// Machine axes MK1..MKN from the command line (one value for clap, not a list of them).
#[derive(Clone, Debug, PartialEq)]
pub struct AxisList(pub Vec<f64>);

/// `MK1,...,MKN` with N = 6..20.
fn parse_axes(s: &str) -> Result<AxisList, String> {
    let n = s.split(',').count();
    if !(6..=20).contains(&n) {
        return Err(format!("expected 6 to 20 comma-separated numbers, got {n}"));
    }
    let mut v = Vec::with_capacity(n);
    for f in s.split(',').map(str::trim) {
        v.push(
            f.parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| format!("`{f}` is not a finite number"))?,
        );
    }
    Ok(AxisList(v))
}

/// A `--cfg` label, and whether it names a branch index.
fn parse_cfg(s: &str) -> Result<(ik::Config, bool), String> {
    let c = s.parse::<ik::Config>().map_err(|_| {
        format!(
            "{s:?} is no configuration: use front|back,up|down,pos|neg[,INDEX], S=<0..7>[,INDEX] \
             or cfx=<0..7>[,INDEX]"
        )
    })?;
    let parts = s.split(',').count();
    let with_index = if s.starts_with("S=") || s.starts_with("cfx=") {
        parts == 2
    } else {
        parts == 4
    };
    Ok((c, with_index))
}

/// The file name of a point given on the command line.
const POINT: &str = "<command line>";

/// A one-point CSV input: `id,kin,G1..GN,O1..ON` and the row `point,KIN,...`.
fn point_csv(dir: Direction, kin: i8, given: &[f64], old: &[f64]) -> String {
    let (g, o) = dir.prefixes();
    let n = given.len();
    let mut s = String::from("id,kin");
    for c in numbered(g, n).iter().chain(numbered(o, n).iter()) {
        s.push(',');
        s.push_str(c);
    }
    s.push_str(&format!("\npoint,{kin}"));
    for &x in given {
        s.push(',');
        write_f64(&mut s, x);
    }
    for i in 0..n {
        s.push(',');
        write_f64(&mut s, old.get(i).copied().unwrap_or(0.0));
    }
    s.push('\n');
    s
}

/// The CSV result of a point as a table with fixed decimals (a terminal's view).
pub fn readable(csv: &str) -> String {
    let rows: Vec<Vec<&str>> = csv.lines().map(|l| l.split(',').collect()).collect();
    let Some(header) = rows.first() else {
        return String::new();
    };
    let cells: Vec<Vec<String>> = rows
        .iter()
        .map(|r| {
            r.iter()
                .enumerate()
                .map(|(i, f)| {
                    let is_float = header.get(i).is_some_and(|h| {
                        (h.starts_with("mk") || h.starts_with("rk")) && h.len() > 2
                    });
                    match (is_float, rho3_io::number::parse_f64(f)) {
                        (true, Some(x)) => {
                            let x = if x.abs() < 5e-5 { 0.0 } else { x };
                            format!("{x:.4}")
                        }
                        _ => f.to_string(),
                    }
                })
                .collect()
        })
        .collect();
    let cols = header.len();
    let width: Vec<usize> = (0..cols)
        .map(|i| {
            cells
                .iter()
                .map(|r| r.get(i).map_or(0, String::len))
                .max()
                .unwrap_or(0)
        })
        .collect();
    let mut s = String::new();
    for r in &cells {
        let line: Vec<String> = r
            .iter()
            .enumerate()
            .map(|(i, c)| {
                if i == 0 {
                    format!("{c:<w$}", w = width[i])
                } else {
                    format!("{c:>w$}", w = width[i])
                }
            })
            .collect();
        s.push_str(line.join("  ").trim_end());
        s.push('\n');
    }
    s
}

/// `rho3 vtran` / `rho3 rtran` on a point from the command line. `Ok(true)`: it transformed.
pub fn run_point(
    dir: Direction,
    t: &TrafoArgs,
    mode: RtranMode,
    given: &[f64],
    old: &[f64],
    quiet: bool,
) -> Result<bool, CliError> {
    let mut out = Output::create(t.output.as_deref())?;
    let text = point_csv(dir, t.kin, given, old);
    let mut input = CsvReader::new(POINT, Box::new(std::io::Cursor::new(text.into_bytes())))?;
    let terminal = t.output.is_none() && std::io::stdout().is_terminal();
    let (st, joints) = if terminal {
        let mut buf = Vec::new();
        let r = through(dir, t, mode, &mut input, &mut buf, "<stdout>", None, true)?;
        crate::print(&readable(&String::from_utf8_lossy(&buf)))?;
        r
    } else {
        let name = out.name();
        let r = through(dir, t, mode, &mut input, &mut out, &name, None, true)?;
        out.commit()?;
        r
    };
    if let Some(j) = joints {
        eprintln!("{j}");
    }
    if st.codes[0] < st.rows && !quiet {
        let code = (1..32).find(|&c| st.codes[c] > 0).unwrap_or(0) as i16;
        eprintln!("rho3: {POINT}: TRANS_ERR {code}: {}", trans_err_text(code));
    }
    Ok(st.codes[0] == st.rows)
}

/// Loads the machine data of `--md`, or the embedded default.
pub fn load_md(path: Option<&Path>) -> Result<(MachineData, String), CliError> {
    match path {
        Some(p) => Ok((rho3_md::load_file(p)?, p.display().to_string())),
        None => Ok((rho3_md::piap120(), rho3_md::PIAP120_NAME.to_string())),
    }
}

fn progress(size: Option<u64>, quiet: bool) -> ProgressBar {
    if quiet || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    match size {
        Some(n) => ProgressBar::new(n).with_style(
            ProgressStyle::with_template("{bar:40} {bytes}/{total_bytes} {elapsed} eta {eta}")
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
        ),
        None => ProgressBar::new_spinner(),
    }
}

/// Runs a point file through VTRAN or RTRAN. The output path is checked before the input is
/// read.
pub fn run(
    dir: Direction,
    t: &TrafoArgs,
    mode: RtranMode,
    quiet: bool,
) -> Result<RunStats, CliError> {
    let mut out = Output::create(t.output.as_deref())?;
    let (mut r, size) = CsvReader::open(t.input.as_deref())?;
    let name = out.name();
    let (st, joints) = through(dir, t, mode, &mut r, &mut out, &name, size, quiet)?;
    out.commit()?;
    if !quiet {
        eprintln!("{}", st.summary(dir, &name));
    }
    if let Some(j) = joints {
        eprintln!("{j}");
    }
    Ok(st)
}

/// The rows of `r` through the transformation into `out`, with the progress bar; also the
/// `[joints]` warning when the machine data has ranges (printed with -q too: it is about the
/// data, not a summary).
#[allow(clippy::too_many_arguments)]
fn through(
    dir: Direction,
    t: &TrafoArgs,
    mode: RtranMode,
    r: &mut CsvReader,
    out: &mut dyn Write,
    out_name: &str,
    size: Option<u64>,
    quiet: bool,
) -> Result<(RunStats, Option<String>), CliError> {
    let (md, md_name) = load_md(t.md.as_deref())?;
    if mode == RtranMode::AllInLimits && md.joints.is_none() {
        return Err(CliError::Usage(format!(
            "--in-limits: {md_name} has no [joints] ranges"
        )));
    }
    let mut t35 = T35::default();
    md.install(&mut t35, t.kin)?;
    let pb = progress(size, quiet);
    let batch = Batch {
        t35: &mut t35,
        kin: t.kin,
        dir,
        mode,
        joints: md.joints.as_ref(),
    };
    let st = transform(batch, r, out, out_name, &mut |b| pb.set_position(b));
    pb.finish_and_clear();
    let st = st?;
    let joints = md.joints.is_some().then(|| st.joints_report(&md_name));
    Ok((st, joints))
}

/// The joint vectors of `rho3 demo` (degrees).
const DEMO_MK: [[f64; 6]; 5] = [
    [0.0, 10.0, -10.0, 0.0, 45.0, 0.0],
    [30.0, -20.0, 45.0, 60.0, -30.0, 90.0],
    [-90.0, 15.0, -30.0, -120.0, 45.0, -170.0],
    [150.0, 40.0, 80.0, 10.0, 75.0, 400.0],
    [-45.0, -35.0, 110.0, 170.0, -100.0, 5.0],
];

/// `x` for a table cell: a value that rounds to zero is shown as `0`, never `-0`.
fn cell(x: f64, half_unit: f64) -> f64 {
    if x.abs() < half_unit {
        0.0
    } else {
        x
    }
}

/// `rho3 demo`: VTRAN then RTRAN on a few joint vectors with the embedded piap120, as a table.
pub fn demo() -> Result<String, CliError> {
    use std::fmt::Write as _;
    let md = rho3_md::piap120();
    let mut t35 = T35::default();
    md.install(&mut t35, 1)?;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "rho3 demo: transformation T35 with the embedded machine data \"{}\" (fixtures/md/piap120.toml), KIN 1",
        md.robot.name
    );
    let _ = writeln!(
        s,
        "\nVTRAN: machine axes MK (deg) -> TCP RK: X, Y, Z (mm), O, A, T (deg)"
    );
    let _ = writeln!(
        s,
        "  #     MK1     MK2     MK3     MK4     MK5     MK6 |          X          Y          Z          O          A          T  TRANS_ERR"
    );
    let mut rks = Vec::new();
    for (i, m) in DEMO_MK.iter().enumerate() {
        let mut mk: REALFELD = [0.0; 20];
        mk[..6].copy_from_slice(m);
        let mut rk: REALFELD = [0.0; 20];
        let code = t35
            .vtranp35(&mk, &mut rk, 1)
            .err()
            .map_or(0, TransErr::code);
        let _ = write!(s, "{:>3}", i + 1);
        for x in m {
            let _ = write!(s, " {:>7.1}", cell(*x, 0.05));
        }
        let _ = write!(s, " |");
        for x in &rk[..6] {
            let _ = write!(s, " {:>10.3}", cell(*x, 5e-4));
        }
        let _ = writeln!(s, "  {code:>9}");
        rks.push((mk, rk));
    }

    let _ = writeln!(
        s,
        "\nRTRAN: back from each RK, the IK starting 5 deg away on every axis (old MK = MK + 5)"
    );
    let _ = writeln!(
        s,
        "  #     MK1     MK2     MK3     MK4     MK5     MK6  TRANS_ERR  iter  max |MK - MK_in| (deg)"
    );
    let mut worst: f64 = 0.0;
    for (i, (mk_in, rk)) in rks.iter().enumerate() {
        let mut mk: REALFELD = [0.0; 20];
        for k in 0..6 {
            mk[k] = mk_in[k] + 5.0;
        }
        let (code, iter) = match t35.rtranp35(rk, &mut mk, 1) {
            Ok(it) => (0, it),
            Err(e) => (e.code(), 0),
        };
        let err = (0..6).map(|k| (mk[k] - mk_in[k]).abs()).fold(0.0, f64::max);
        worst = worst.max(err);
        let _ = write!(s, "{:>3}", i + 1);
        for x in &mk[..6] {
            let _ = write!(s, " {:>7.1}", cell(*x, 0.05));
        }
        let _ = writeln!(
            s,
            "  {code:>9}  {iter:>4}  {}",
            rho3_io::number::dev_str(err)
        );
    }
    let _ = writeln!(
        s,
        "\nround trip: max |MK - MK_in| = {} deg over {} points",
        rho3_io::number::dev_str(worst),
        rks.len()
    );

    // A point beyond the arm's reach: RTRAN fails and leaves MK as it was.
    let mut rk: REALFELD = [0.0; 20];
    rk[..6].copy_from_slice(&[5000.0, 0.0, 1000.0, 0.0, 90.0, 0.0]);
    let mut mk: REALFELD = [0.0; 20];
    let code = t35
        .rtranp35(&rk, &mut mk, 1)
        .err()
        .map_or(0, TransErr::code);
    let _ = writeln!(
        s,
        "RTRAN of X = 5000 mm: TRANS_ERR {code} ({}); MK left as it was",
        trans_err_text(code)
    );
    let _ = writeln!(
        s,
        "\nnext: rho3 md show (the machine data and derived matrices), rho3 vtran --help, docs/cli.md"
    );
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn demo_round_trips_and_reports_the_unreachable_point() {
        let s = demo().unwrap();
        assert!(s.contains("round trip: max |MK - MK_in| = "), "{s}");
        assert!(s.contains("X = 5000 mm: TRANS_ERR 2 ("), "{s}");
        let worst = s
            .lines()
            .find_map(|l| l.strip_prefix("round trip: max |MK - MK_in| = "))
            .and_then(|l| l.split(' ').next())
            .unwrap();
        let worst: f64 = worst.parse().unwrap();
        assert!(worst < 1e-8, "{s}");
    }

    #[test]
    fn a_point_on_a_terminal_has_fixed_decimals() {
        let t = readable(
            "id,trans_err,iter,rk1,rk2\npoint,0,0,3.5147186257614294E+001,-0.0000000000000000E+000\n",
        );
        assert_eq!(
            t,
            "id     trans_err  iter      rk1     rk2\npoint          0     0  35.1472  0.0000\n"
        );
        let c = point_csv(Direction::Rtran, 1, &[1.0; 6], &[2.0]);
        assert!(c.starts_with("id,kin,rk1,rk2,rk3,rk4,rk5,rk6,mk1,"), "{c}");
        assert!(c.ends_with(",2.0000000000000000E+000,0.0000000000000000E+000,0.0000000000000000E+000,0.0000000000000000E+000,0.0000000000000000E+000,0.0000000000000000E+000\n"), "{c}");
    }
}
