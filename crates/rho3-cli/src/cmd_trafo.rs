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
use rho3_io::points::{numbered, point_header_axes, CsvReader};
use rho3_io::Output;

/// Which transformation a point file runs through.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Direction {
    /// `VTRANP35`: machine axes to the TCP.
    Vtran,
    /// `RTRANP35`: the TCP to machine axes.
    Rtran,
}

impl Direction {
    fn name(self) -> &'static str {
        match self {
            Direction::Vtran => "vtran",
            Direction::Rtran => "rtran",
        }
    }
    /// Input column prefixes: (given, incoming output).
    fn prefixes(self) -> (&'static str, &'static str) {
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
    /// The nearest solution in one configuration (flags, and the branch index when the
    /// flag says so).
    Config(ik::Config, bool),
}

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
    /// `ID.RANK`), with columns n, rank, cfg, back, below, wrist_neg, index, kuka_s, abb_cfx,
    /// abb_cf1, abb_cf4, abb_cf6 after `iter`.
    #[arg(long, conflicts_with = "cfg")]
    pub all: bool,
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
    let text = point_csv(dir, t.kin, given, old);
    let input = CsvReader::new(POINT, Box::new(std::io::Cursor::new(text.into_bytes())))?;
    let terminal = t.output.is_none() && std::io::stdout().is_terminal();
    let mut buf = Vec::new();
    let st = if terminal {
        transform(dir, t, mode, (input, None), Sink::Buffer(&mut buf), true)?
    } else {
        let out = Output::create(t.output.as_deref())?;
        transform(dir, t, mode, (input, None), Sink::Output(out), true)?
    };
    if terminal {
        crate::print(&readable(&String::from_utf8_lossy(&buf)))?;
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

/// Where the result rows go.
enum Sink<'a> {
    /// A file or standard output.
    Output(Output),
    /// Memory (a point shown on a terminal).
    Buffer(&'a mut Vec<u8>),
}

impl Sink<'_> {
    fn write_all(&mut self, b: &[u8]) -> std::io::Result<()> {
        match self {
            Sink::Output(o) => o.write_all(b),
            Sink::Buffer(v) => {
                v.extend_from_slice(b);
                Ok(())
            }
        }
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
    let out = Output::create(t.output.as_deref())?;
    let input = CsvReader::open(t.input.as_deref())?;
    transform(dir, t, mode, input, Sink::Output(out), quiet)
}

/// The rows of `input` through the transformation into `sink`.
fn transform(
    dir: Direction,
    o: &TrafoArgs,
    mode: RtranMode,
    (mut r, size): (CsvReader, Option<u64>),
    mut out: Sink<'_>,
    quiet: bool,
) -> Result<RunStats, CliError> {
    let (md, md_name) = load_md(o.md.as_deref())?;
    let mut t35 = T35::default();
    md.install(&mut t35, o.kin).map_err(|err| {
        CliError::Md(rho3_md::MdError::Core {
            file: md_name.clone(),
            err,
        })
    })?;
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
    let out_name = match &out {
        Sink::Output(o) => o.name(),
        Sink::Buffer(_) => "<stdout>".into(),
    };

    let mut line = String::with_capacity(64 + 24 * n);
    line.push_str("id,trans_err,iter");
    if mode == RtranMode::All {
        line.push_str(ALL_COLUMNS);
    }
    for c in numbered(old, n) {
        line.push(',');
        line.push_str(&c);
    }
    line.push('\n');
    out.write_all(line.as_bytes())
        .map_err(|e| CliError::io(&out_name, e))?;

    let pb = progress(size, quiet);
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
                0 => Ok(o.kin),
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
                RtranMode::All => {
                    let rows = all_rows(&mut t35, kin8, id, &a, &b, n);
                    st.rows += 1;
                    let code = rows.0;
                    st.codes[(code.max(0) as usize).min(31)] += 1;
                    out.write_all(rows.1.as_bytes())
                        .map_err(|e| CliError::io(&out_name, e))?;
                    if st.rows % 1024 == 0 {
                        pb.set_position(r.bytes_read());
                    }
                    continue;
                }
            },
        };
        st.rows += 1;
        st.codes[(code.max(0) as usize).min(31)] += 1;
        if let Some(j) = &md.joints {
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
        out.write_all(line.as_bytes())
            .map_err(|e| CliError::io(&out_name, e))?;
        if st.rows % 1024 == 0 {
            pb.set_position(r.bytes_read());
        }
    }
    pb.finish_and_clear();
    if let Sink::Output(o) = out {
        o.commit()?;
    }
    if !quiet {
        eprintln!("{}", summary(dir, &st, &out_name));
    }
    // A warning about the data, not a summary: shown with -q too.
    if md.joints.is_some() {
        eprintln!("{}", joints_report(&st, &md_name));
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
/// (0 = nearest), the configuration byte and its flags, the branch index, KUKA's Status,
/// ABB's cfx and the quadrants cf1, cf4, cf6 of the axes.
const ALL_COLUMNS: &str =
    ",n,rank,cfg,back,below,wrist_neg,index,kuka_s,abb_cfx,abb_cf1,abb_cf4,abb_cf6";

/// `rho3 rtran --all` for one point: its rows (id `ID.RANK`), and the code.
fn all_rows(
    t35: &mut T35,
    kin: Result<i8, TransErr>,
    id: &str,
    rk: &REALFELD,
    old: &REALFELD,
    n: usize,
) -> (i16, String) {
    let mut sols = [[0.0; 20]; ik::MAX_SOLUTIONS];
    let mut cfg = [ik::Config::from_byte(0); ik::MAX_SOLUTIONS];
    let r = kin.and_then(|k| t35.rtranp35_all(rk, old, &mut sols, &mut cfg, k));
    let mut s = String::new();
    let row = |s: &mut String,
               rank: usize,
               code: i16,
               count: usize,
               c: Option<&ik::Config>,
               mk: &REALFELD| {
        s.push_str(&format!("{id}.{rank},{code},0,{count},{rank}"));
        match c {
            Some(c) => {
                let quadrant = |x: f64| (x / 90.0).floor() as i64;
                s.push_str(&format!(
                    ",{},{},{},{},{},{},{},{},{},{}",
                    c.to_byte(),
                    c.back as u8,
                    c.below as u8,
                    c.wrist_neg as u8,
                    c.index,
                    c.kuka_status(),
                    c.abb_cfx(),
                    quadrant(mk[0]),
                    quadrant(mk[3]),
                    quadrant(mk[5])
                ));
            }
            None => s.push_str(",0,0,0,0,0,0,0,0,0,0"),
        }
        for &x in &mk[..n] {
            s.push(',');
            write_f64(s, x);
        }
        s.push('\n');
    };
    match r {
        Ok(count) => {
            for k in 0..count.min(ik::MAX_SOLUTIONS) {
                row(&mut s, k, 0, count, Some(&cfg[k]), &sols[k]);
            }
            (0, s)
        }
        Err(e) => {
            row(&mut s, 0, e.code(), 0, None, old);
            (e.code(), s)
        }
    }
}

fn summary(dir: Direction, st: &RunStats, out: &str) -> String {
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

fn joints_report(st: &RunStats, md_name: &str) -> String {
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
    md.install(&mut t35, 1).map_err(|err| {
        CliError::Md(rho3_md::MdError::Core {
            file: rho3_md::PIAP120_NAME.into(),
            err,
        })
    })?;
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

    #[test]
    fn summaries_name_codes_and_axes() {
        let mut st = RunStats {
            rows: 3,
            ..RunStats::default()
        };
        st.codes[0] = 1;
        st.codes[2] = 2;
        assert_eq!(
            summary(Direction::Rtran, &st, "o.csv"),
            "rho3 rtran: 3 rows, 1 ok, 2 failed (TRANS_ERR 2: 2) -> o.csv"
        );
        st.checked_rows = 3;
        st.outside_rows = 1;
        st.outside_axis[4] = 1;
        assert_eq!(
            joints_report(&st, "m.toml"),
            "joints: 1 of 3 rows outside the [joints] ranges of m.toml (axis 5: 1)"
        );
    }
}
