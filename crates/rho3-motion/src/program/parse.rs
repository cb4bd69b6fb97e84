//! The TOML form of a program: its keys, their defaults and rules, and the reader that
//! validates a file into a [`Program`], collecting every error.

use rho3_md::tree::{parse, Entries, Node, Source};
use rho3_md::{Loc, MdError};
use rho3_t35::cp::{CpLimits, Dyn};
use rho3_t35::df_lin::Ori;
use rho3_t35::ik::Config;
use rho3_t35::timelaw::{Profile, IPO_DEFAULT_S};

use super::reader::{entry, percent, positive, Reader, Table};
use super::{
    ipo_ms_ok, ori_from_name, ori_name, Move, MoveKind, Program, PtpTarget, DEFAULT_ACCEL_MM_S2,
    DEFAULT_JERK_MM_S3, DEFAULT_ORI_DEG_S, DEFAULT_ORI_DEG_S2, DEFAULT_ORI_DEG_S3,
    DEFAULT_SPEED_MM_S,
};
use crate::approx::{abb_zone, Approx, ABB_ZONES};
use crate::limits::Pin;
use crate::var::CpVel;

const TOP: &[&str] = &["program", "start", "defaults", "move"];
const PROGRAM_KEYS: &[&str] = &["name", "ipo_ms", "profile"];
const START_KEYS: &[&str] = &["axes_deg"];
/// Speed keys allowed in `[defaults]` (and, by kind, in each move).
const DEFAULTS_KEYS: &[&str] = &[
    "speed_mm_s",
    "accel_mm_s2",
    "decel_mm_s2",
    "jerk_mm_s3",
    "ori1_deg_s",
    "ori1_deg_s2",
    "ori2_deg_s",
    "ori2_deg_s2",
    "ori_jerk_deg_s3",
    "speed_pct",
    "accel_pct",
    "override_pct",
    "approx",
    "zone",
    "cp_vel",
    "sing_ori_tol_deg",
];
const PTP_KEYS: &[&str] = &[
    "type",
    "name",
    "axes_deg",
    "pose",
    "cfg",
    "status",
    "turn",
    "speed_pct",
    "accel_pct",
    "override_pct",
    "approx",
    "zone",
];
/// Keys of an `approx` table.
const APPROX_KEYS: &[&str] = &["dis_mm", "ptp_pct", "ori_deg", "vel_pct"];
const LIN_KEYS: &[&str] = &[
    "type",
    "name",
    "to",
    "ori",
    "speed_mm_s",
    "accel_mm_s2",
    "decel_mm_s2",
    "jerk_mm_s3",
    "ori1_deg_s",
    "ori1_deg_s2",
    "ori2_deg_s",
    "ori2_deg_s2",
    "ori_jerk_deg_s3",
    "override_pct",
    "approx",
    "zone",
    "cp_vel",
    "sing_ori_tol_deg",
];
const CIRC_KEYS: &[&str] = &[
    "type",
    "name",
    "via",
    "to",
    "ori",
    "speed_mm_s",
    "accel_mm_s2",
    "decel_mm_s2",
    "jerk_mm_s3",
    "ori1_deg_s",
    "ori1_deg_s2",
    "ori2_deg_s",
    "ori2_deg_s2",
    "ori_jerk_deg_s3",
    "override_pct",
    "approx",
    "zone",
    "cp_vel",
    "sing_ori_tol_deg",
];
const MOVE_TYPES: &[&str] = &["ptp", "lin", "circ"];

const POS: &str = "a finite number > 0";

const MM: &str = "a number (mm/s, mm/s², mm/s³)";
const DEG: &str = "a number (deg/s, deg/s², deg/s³)";
const PERCENT: &str = "a number (percent)";

/// Each speed key, what it must be, and what it sets.
type Setter = (&'static str, &'static str, fn(&mut Speeds, f64));
const SPEED_SETTERS: &[Setter] = &[
    ("speed_mm_s", MM, |s, x| s.lim.path.vel = x),
    ("accel_mm_s2", MM, |s, x| {
        s.lim.path.acc = x;
        s.lim.path.dec = x;
    }),
    ("decel_mm_s2", MM, |s, x| s.lim.path.dec = x),
    ("jerk_mm_s3", MM, |s, x| s.lim.path.jerk = x),
    ("ori1_deg_s", DEG, |s, x| s.lim.ori1.vel = x),
    ("ori1_deg_s2", DEG, |s, x| {
        s.lim.ori1.acc = x;
        s.lim.ori1.dec = x;
    }),
    ("ori2_deg_s", DEG, |s, x| s.lim.ori2.vel = x),
    ("ori2_deg_s2", DEG, |s, x| {
        s.lim.ori2.acc = x;
        s.lim.ori2.dec = x;
    }),
    ("ori_jerk_deg_s3", DEG, |s, x| {
        s.lim.ori1.jerk = x;
        s.lim.ori2.jerk = x;
    }),
    ("speed_pct", PERCENT, |s, x| s.speed_pct = x),
    ("accel_pct", PERCENT, |s, x| s.accel_pct = x),
    ("override_pct", PERCENT, |s, x| s.override_pct = x),
];
const PCT: &str = "a percentage in 0 < x <= 100";
/// The rule of `sing_ori_tol_deg`.
pub const SING_TOL_RULE: &str = "must be a tolerance in 0 < x <= 10 degrees";
/// The largest orientation tolerance at the wrist singularity (deg): the bend stays a bend.
pub const SING_TOL_MAX_DEG: f64 = 10.0;

/// `sing_ori_tol_deg`'s range, 0 < x ≤ [`SING_TOL_MAX_DEG`].
pub fn sing_tol_ok(x: f64) -> bool {
    x > 0.0 && x <= SING_TOL_MAX_DEG
}

/// The speed settings of `[defaults]` or a move, over a base.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Speeds {
    lim: CpLimits,
    speed_pct: f64,
    accel_pct: f64,
    override_pct: f64,
    cp_vel: CpVel,
    sing_ori_tol_deg: Option<f64>,
}

impl Default for Speeds {
    fn default() -> Self {
        let ori = Dyn {
            vel: DEFAULT_ORI_DEG_S,
            acc: DEFAULT_ORI_DEG_S2,
            dec: DEFAULT_ORI_DEG_S2,
            jerk: DEFAULT_ORI_DEG_S3,
        };
        Speeds {
            lim: CpLimits {
                path: Dyn {
                    vel: DEFAULT_SPEED_MM_S,
                    acc: DEFAULT_ACCEL_MM_S2,
                    dec: DEFAULT_ACCEL_MM_S2,
                    jerk: DEFAULT_JERK_MM_S3,
                },
                ori1: ori,
                ori2: ori,
            },
            speed_pct: 100.0,
            accel_pct: 100.0,
            override_pct: 100.0,
            cp_vel: CpVel::Constant,
            sing_ori_tol_deg: None,
        }
    }
}

/// The default path and orientation limits of a CP move (KUKA's controller defaults).
pub fn default_limits() -> CpLimits {
    Speeds::default().lim
}

impl Reader<'_> {
    /// Reads the speed keys of `t` over `base`. A given `accel_mm_s2` sets the deceleration
    /// too unless `decel_mm_s2` is also given.
    fn speeds(&mut self, t: &Table, path: &str, base: &Speeds) -> Speeds {
        let mut s = *base;
        // The keys applied in this order, so that `decel_mm_s2` wins over the deceleration
        // that `accel_mm_s2` sets.
        for (key, expected, set) in SPEED_SETTERS {
            let (ok, rule): (fn(f64) -> bool, &str) = if key.ends_with("_pct") {
                (percent, PCT)
            } else {
                (positive, POS)
            };
            if let Some(x) = self.num(t, path, key, expected, ok, &format!("must be {rule}")) {
                set(&mut s, x);
            }
        }
        if let Some((name, span)) = self.string(t, path, "cp_vel") {
            match CpVel::from_name(&name) {
                Some(v) => s.cp_vel = v,
                None => self.invalid(
                    &span,
                    &format!("{path}.cp_vel"),
                    "must be constant or var",
                    Some(format!("{name:?}")),
                ),
            }
        }
        if let Some(x) = self.num(
            t,
            path,
            "sing_ori_tol_deg",
            "a number (deg)",
            sing_tol_ok,
            SING_TOL_RULE,
        ) {
            s.sing_ori_tol_deg = Some(x);
        }
        s
    }

    fn pose(&mut self, t: &Table, path: &str, key: &str) -> Option<[f64; 6]> {
        let v = self.array(
            t,
            path,
            key,
            &[6],
            "an array of 6 numbers (X, Y, Z mm, O, A, T deg)",
        )?;
        Some([v[0], v[1], v[2], v[3], v[4], v[5]])
    }

    fn ori(&mut self, t: &Table, path: &str, allowed: &[Ori], default: Ori) -> Ori {
        let Some((name, span)) = self.string(t, path, "ori") else {
            return default;
        };
        match ori_from_name(&name) {
            Some(o) if allowed.contains(&o) => o,
            _ => {
                let names: Vec<&str> = allowed.iter().map(|o| ori_name(*o)).collect();
                self.invalid(
                    &span,
                    &format!("{path}.ori"),
                    &format!("must be one of {}", names.join(", ")),
                    Some(format!("{name:?}")),
                );
                default
            }
        }
    }

    /// `approx = { ... }` or `zone = "zN"` of `t`: `None` when neither is given, `Some(None)`
    /// for `zone = "fine"` (an exact stop). `kind`: `Some(true)` for a PTP move, `Some(false)`
    /// for LIN and CIRC (the keys must fit the kind), `None` in `[defaults]`.
    fn approx(&mut self, t: &Table, path: &str, kind: Option<bool>) -> Option<Option<Approx>> {
        let zone = self.string(t, path, "zone");
        let table = entry(t, "approx");
        if let (Some(_), Some((_, v))) = (&zone, table) {
            self.invalid(
                &v.span(),
                &format!("{path}.approx"),
                "give either approx or zone, not both",
                None,
            );
            return None;
        }
        if let Some((name, span)) = zone {
            if kind == Some(true) {
                self.invalid(
                    &span,
                    &format!("{path}.zone"),
                    "is for LIN and CIRC moves (a PTP move blends with approx = { ptp_pct = ... })",
                    Some(format!("{name:?}")),
                );
                return None;
            }
            return match abb_zone(&name) {
                Ok(a) => Some(a),
                Err(()) => {
                    let names: Vec<&str> = ABB_ZONES.iter().map(|z| z.0).collect();
                    self.invalid(
                        &span,
                        &format!("{path}.zone"),
                        &format!("must be fine or one of ABB's zones {}", names.join(", ")),
                        Some(format!("{name:?}")),
                    );
                    None
                }
            };
        }
        let (k, v) = table?;
        let p = format!("{path}.approx");
        let Node::Table(at) = v.get_ref() else {
            self.errors.push(MdError::WrongType {
                loc: self.loc(&v.span()),
                key: p,
                expected: "a table ({ dis_mm = 50.0 }, { ptp_pct = 50 }, { ori_deg = 10 }, { vel_pct = 60 })",
                got: v.get_ref().describe(),
            });
            return None;
        };
        self.unknown_keys(at, &p, APPROX_KEYS);
        let rule_pos = format!("must be {POS}");
        let rule_pct = format!("must be {PCT}");
        let a = Approx {
            dis_mm: self.num(at, &p, "dis_mm", "a number (mm)", positive, &rule_pos),
            ptp_pct: self.num(at, &p, "ptp_pct", PERCENT, percent, &rule_pct),
            ori_deg: self.num(at, &p, "ori_deg", "a number (deg)", positive, &rule_pos),
            vel_pct: self.num(at, &p, "vel_pct", PERCENT, percent, &rule_pct),
            zone: None,
        };
        let fits = match kind {
            Some(true) => a.ptp_pct.is_some(),
            Some(false) => a.has_cp(),
            None => a.ptp_pct.is_some() || a.has_cp(),
        };
        if !fits
            && at
                .iter()
                .all(|(k, _)| APPROX_KEYS.contains(&k.get_ref().as_str()))
        {
            let rule = match kind {
                Some(true) => "must give ptp_pct: a PTP move blends with C_PTP (dis_mm, ori_deg and vel_pct are for LIN and CIRC)",
                Some(false) => "must give dis_mm, ori_deg or vel_pct: a LIN or CIRC move blends with those (ptp_pct is for PTP)",
                None => "must give at least one of dis_mm, ptp_pct, ori_deg, vel_pct",
            };
            self.invalid(&k.span(), &p, rule, None);
            return None;
        }
        Some(Some(a))
    }

    /// `cfg = "LABEL"` or `status = S`, and `turn = T` of a PTP move.
    fn pin(&mut self, t: &Table, path: &str) -> Pin {
        let mut pin = Pin::default();
        let cfg = self.string(t, path, "cfg");
        let status = self.small_int(t, path, "status", 7);
        if let Some((label, span)) = &cfg {
            if status.is_some() {
                self.invalid(
                    span,
                    &format!("{path}.cfg"),
                    "give either cfg or status, not both",
                    None,
                );
            } else {
                match label.parse::<Config>() {
                    Ok(c) => {
                        let fields = label.split(',').count();
                        let named = !(label.starts_with("S=") || label.starts_with("cfx="));
                        pin.cfg = Some((c, fields == if named { 4 } else { 2 }));
                    }
                    Err(_) => self.invalid(
                        span,
                        &format!("{path}.cfg"),
                        "must be a configuration label: front|back,up|down,pos|neg[,INDEX], S=0..7[,INDEX] (KUKA Status) or cfx=0..7[,INDEX] (ABB)",
                        Some(format!("{label:?}")),
                    ),
                }
            }
        }
        if let Some(s) = status {
            pin.cfg = Some((Config::from_kuka_status(s), false));
        }
        pin.turn = self.small_int(t, path, "turn", 63);
        pin
    }

    fn one_move(
        &mut self,
        t: &Table,
        span: &std::ops::Range<usize>,
        n: usize,
        base: &Speeds,
        base_approx: Option<Approx>,
    ) -> Option<Move> {
        let path = format!("move[{n}]");
        let Some((ty, ty_span)) = self.string(t, &path, "type") else {
            if entry(t, "type").is_none() {
                self.missing(span, format!("{path}.type"));
            }
            return None;
        };
        let allowed = match ty.as_str() {
            "ptp" => PTP_KEYS,
            "lin" => LIN_KEYS,
            "circ" => CIRC_KEYS,
            _ => {
                self.invalid(
                    &ty_span,
                    &format!("{path}.type"),
                    &format!("must be one of {}", MOVE_TYPES.join(", ")),
                    Some(format!("{ty:?}")),
                );
                return None;
            }
        };
        self.unknown_keys(t, &path, allowed);
        let name = self
            .string(t, &path, "name")
            .map(|(s, _)| s)
            .unwrap_or_else(|| format!("{ty} {n}"));
        let s = self.speeds(t, &path, base);
        // A default applies with the criteria that fit the move's kind.
        let fitting = base_approx.filter(|a| {
            if ty == "ptp" {
                a.ptp_pct.is_some()
            } else {
                a.has_cp()
            }
        });
        let approx = self.approx(t, &path, Some(ty == "ptp")).unwrap_or(fitting);
        let kind = match ty.as_str() {
            "ptp" => {
                let axes = self.array(
                    t,
                    &path,
                    "axes_deg",
                    &[6],
                    "an array of 6 numbers (MK1..MK6, deg)",
                );
                let pose = self.pose(t, &path, "pose");
                let target = match (entry(t, "axes_deg"), entry(t, "pose")) {
                    (Some(_), Some(p)) => {
                        self.invalid(
                            &p.0.span(),
                            &format!("{path}.pose"),
                            "give either axes_deg or pose, not both",
                            None,
                        );
                        return None;
                    }
                    (None, None) => {
                        self.missing(span, format!("{path}.axes_deg or {path}.pose"));
                        return None;
                    }
                    (Some(_), None) => {
                        let a = axes?;
                        PtpTarget::Axes([a[0], a[1], a[2], a[3], a[4], a[5]])
                    }
                    (None, Some(_)) => PtpTarget::Pose(pose?),
                };
                let pin = self.pin(t, &path);
                if let (PtpTarget::Axes(_), false) = (&target, pin.is_empty()) {
                    let key = ["cfg", "status", "turn"]
                        .into_iter()
                        .find_map(|k| entry(t, k))
                        .map(|e| e.0.span())
                        .unwrap_or_else(|| span.clone());
                    self.invalid(
                        &key,
                        &format!("{path}.cfg"),
                        "cfg, status and turn pin a pose target (axes_deg are axes already)",
                        None,
                    );
                    return None;
                }
                MoveKind::Ptp {
                    target,
                    speed_pct: s.speed_pct,
                    accel_pct: s.accel_pct,
                    pin,
                }
            }
            "lin" => {
                let ori = self.ori(t, &path, &[Ori::Var, Ori::Constant, Ori::Joint], Ori::Var);
                if entry(t, "to").is_none() {
                    self.missing(span, format!("{path}.to"));
                }
                MoveKind::Lin {
                    to: self.pose(t, &path, "to")?,
                    ori,
                    lim: s.lim,
                }
            }
            _ => {
                let ori = self.ori(
                    t,
                    &path,
                    &[Ori::Path, Ori::Var, Ori::Constant, Ori::Joint],
                    Ori::Path,
                );
                for k in ["via", "to"] {
                    if entry(t, k).is_none() {
                        self.missing(span, format!("{path}.{k}"));
                    }
                }
                let via = self.array(
                    t,
                    &path,
                    "via",
                    &[3, 6],
                    "an array of 3 or 6 numbers (X, Y, Z mm, [O, A, T deg])",
                );
                let to = self.pose(t, &path, "to");
                let via = via?;
                MoveKind::Circ {
                    via: [via[0], via[1], via[2]],
                    to: to?,
                    ori,
                    lim: s.lim,
                }
            }
        };
        Some(Move {
            name,
            loc: self.loc(span),
            kind,
            override_pct: s.override_pct,
            approx,
            cp_vel: s.cp_vel,
            sing_ori_tol_deg: s.sing_ori_tol_deg,
        })
    }
}

/// Parses and validates a program from TOML text; `name` is the file name messages use.
/// Returns every error, in document order.
pub fn parse_program(text: &str, name: &str) -> Result<Program, Vec<MdError>> {
    let src = Source::new(name, text);
    let root: Entries = parse(&src).map_err(|e| vec![e])?;
    let mut r = Reader {
        src: &src,
        errors: Vec::new(),
    };
    for (k, _) in &root {
        if !TOP.contains(&k.get_ref().as_str()) {
            r.errors.push(MdError::UnknownKey {
                loc: r.loc(&k.span()),
                key: k.get_ref().clone(),
                section: true,
                allowed: TOP,
            });
        }
    }
    let mut prog_name = String::from("program");
    let mut ipo_s = IPO_DEFAULT_S;
    let mut profile = Profile::Trapezoid;
    if let Some((t, _)) = r.table(&root, "program") {
        r.unknown_keys(t, "program", PROGRAM_KEYS);
        if let Some((s, _)) = r.string(t, "program", "name") {
            prog_name = s;
        }
        if let Some(x) = r.num(
            t,
            "program",
            "ipo_ms",
            "a number (ms)",
            ipo_ms_ok,
            "must be an IPO cycle of 0.1 to 100 ms",
        ) {
            ipo_s = x / 1000.0;
        }
        if let Some((p, span)) = r.string(t, "program", "profile") {
            match p.as_str() {
                "trapezoid" => profile = Profile::Trapezoid,
                "scurve" => profile = Profile::SCurve,
                _ => r.invalid(
                    &span,
                    "program.profile",
                    "must be trapezoid or scurve",
                    Some(format!("{p:?}")),
                ),
            }
        }
    }
    let mut start = None;
    match r.table(&root, "start") {
        Some((t, span)) => {
            r.unknown_keys(t, "start", START_KEYS);
            match r.array(
                t,
                "start",
                "axes_deg",
                &[6],
                "an array of 6 numbers (MK1..MK6, deg)",
            ) {
                Some(a) => start = Some([a[0], a[1], a[2], a[3], a[4], a[5]]),
                None if entry(t, "axes_deg").is_none() => r.missing(&span, "start.axes_deg".into()),
                None => {}
            }
        }
        None if entry(&root, "start").is_none() => r.errors.push(MdError::Missing {
            loc: Loc::at_start(name),
            key: "start".into(),
            section: true,
        }),
        None => {}
    }
    let mut base = Speeds::default();
    let mut base_approx = None;
    if let Some((t, _)) = r.table(&root, "defaults") {
        r.unknown_keys(t, "defaults", DEFAULTS_KEYS);
        base = r.speeds(t, "defaults", &Speeds::default());
        base_approx = r.approx(t, "defaults", None).flatten();
    }
    let mut moves = Vec::new();
    match entry(&root, "move") {
        None => r.errors.push(MdError::Missing {
            loc: Loc::at_start(name),
            key: "move".into(),
            section: true,
        }),
        Some((k, v)) => match v.get_ref() {
            Node::Array(items) if !items.is_empty() => {
                let headers = move_headers(text);
                for (i, item) in items.iter().enumerate() {
                    match item.get_ref() {
                        Node::Table(t) => {
                            // Messages about a move as a whole point at its `[[move]]` header.
                            let span = headers.get(i).cloned().unwrap_or_else(|| item.span());
                            if let Some(m) = r.one_move(t, &span, i + 1, &base, base_approx) {
                                moves.push(m);
                            }
                        }
                        other => r.errors.push(MdError::WrongType {
                            loc: r.loc(&item.span()),
                            key: format!("move[{}]", i + 1),
                            expected: "a table ([[move]])",
                            got: other.describe(),
                        }),
                    }
                }
            }
            other => r.errors.push(MdError::WrongType {
                loc: r.loc(&k.span()),
                key: "move".into(),
                expected: "a non-empty array of tables ([[move]])",
                got: other.describe(),
            }),
        },
    }
    if !r.errors.is_empty() {
        let mut e = r.errors;
        e.sort_by_key(|e| e.loc().map_or(0, |l| l.offset));
        return Err(e);
    }
    Ok(Program {
        file: name.to_string(),
        name: prog_name,
        ipo_s,
        profile,
        start: start.unwrap_or([0.0; 6]),
        moves,
    })
}

/// The byte spans of the `[[move]]` header lines, in order. (`toml` gives the tables of an
/// array of tables no span of their own.)
fn move_headers(text: &str) -> Vec<std::ops::Range<usize>> {
    let mut out = Vec::new();
    let mut off = 0;
    for line in text.split_inclusive('\n') {
        let t = line.trim_start();
        if let Some(rest) = t.strip_prefix("[[") {
            let name = rest.split("]]").next().unwrap_or("").trim();
            if name == "move" {
                let start = off + (line.len() - t.len());
                out.push(start..start + 1);
            }
        }
        off += line.len();
    }
    out
}

/// Reads and parses a program file. Messages name the path as given.
pub fn load_program(path: &std::path::Path) -> Result<Program, Vec<MdError>> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|source| {
        vec![MdError::Io {
            file: name.clone(),
            source,
        }]
    })?;
    parse_program(&text, &name)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn errs(text: &str) -> Vec<String> {
        parse_program(text, "p.toml")
            .unwrap_err()
            .iter()
            .map(ToString::to_string)
            .collect()
    }

    const GOOD: &str = "[program]\nname = \"t\"\n\n[start]\naxes_deg = [0, 0, 0, 0, 30, 0]\n\n\
        [[move]]\ntype = \"ptp\"\naxes_deg = [10, 0, 0, 0, 30, 0]\n\n\
        [[move]]\ntype = \"lin\"\nto = [1000, 0, 1200, 0, 90, 0]\nspeed_mm_s = 500\n\n\
        [[move]]\ntype = \"circ\"\nvia = [1100, 100, 1200]\nto = [1000, 200, 1200, 0, 90, 0]\n";

    #[test]
    fn reads_moves_with_defaults() {
        let p = parse_program(GOOD, "p.toml").unwrap();
        assert_eq!(p.moves.len(), 3);
        assert_eq!(p.moves[0].name, "ptp 1");
        assert_eq!(p.moves[1].loc.line, 11);
        match p.moves[1].kind {
            MoveKind::Lin { ori, lim, .. } => {
                assert_eq!(ori, Ori::Var);
                assert_eq!(lim.path.vel, 500.0);
                assert_eq!(lim.path.acc, DEFAULT_ACCEL_MM_S2);
            }
            _ => panic!(),
        }
        match p.moves[2].kind {
            MoveKind::Circ { ori, .. } => assert_eq!(ori, Ori::Path),
            _ => panic!(),
        }
    }

    #[test]
    fn cp_vel_and_the_wrist_tolerance_are_read_from_defaults_and_moves() {
        let text = GOOD.replace(
            "[start]",
            "[defaults]\ncp_vel = \"var\"\nsing_ori_tol_deg = 0.5\n\n[start]",
        );
        let text = text.replace(
            "speed_mm_s = 500",
            "speed_mm_s = 500\ncp_vel = \"constant\"",
        );
        let p = parse_program(&text, "p.toml").unwrap();
        assert_eq!(p.moves[1].cp_vel, CpVel::Constant);
        assert_eq!(p.moves[2].cp_vel, CpVel::Var);
        assert_eq!(p.moves[2].sing_ori_tol_deg, Some(0.5));
        assert_eq!(
            parse_program(GOOD, "p.toml").unwrap().moves[1].cp_vel,
            CpVel::Constant
        );
        let bad = GOOD.replace(
            "speed_mm_s = 500",
            "speed_mm_s = 500\ncp_vel = \"fast\"\nsing_ori_tol_deg = 20",
        );
        assert_eq!(
            errs(&bad),
            [
                "p.toml:15:10: move[2].cp_vel: must be constant or var, got \"fast\"",
                "p.toml:16:20: move[2].sing_ori_tol_deg: must be a tolerance in 0 < x <= 10 degrees, got 20",
            ]
        );
        // A PTP move has neither.
        let e = errs(&GOOD.replace("type = \"ptp\"", "type = \"ptp\"\ncp_vel = \"var\""));
        assert!(e[0].contains("move[1].cp_vel: unknown key"), "{e:?}");
    }

    #[test]
    fn errors_name_file_line_column_and_key() {
        let bad = GOOD
            .replace("speed_mm_s = 500", "speed_mm_s = -5\ncolour = 1")
            .replace("type = \"circ\"", "type = \"circ\"\nori = \"sideways\"")
            .replace("axes_deg = [10, 0, 0, 0, 30, 0]", "axes_deg = [10, 0, 0]");
        assert_eq!(
            errs(&bad),
            [
                "p.toml:9:12: move[1].axes_deg: must be an array of 6 numbers (MK1..MK6, deg), got an array of 3 elements",
                "p.toml:14:14: move[2].speed_mm_s: must be a finite number > 0, got -5",
                "p.toml:15:1: move[2].colour: unknown key (allowed: type, name, to, ori, speed_mm_s, accel_mm_s2, decel_mm_s2, jerk_mm_s3, ori1_deg_s, ori1_deg_s2, ori2_deg_s, ori2_deg_s2, ori_jerk_deg_s3, override_pct, approx, zone, cp_vel, sing_ori_tol_deg)",
                "p.toml:19:7: move[3].ori: must be one of path, var, constant, joint, got \"sideways\"",
            ]
        );
        let e = errs(&GOOD.replace(
            "type = \"lin\"\nto = [1000, 0, 1200, 0, 90, 0]",
            "type = \"lin\"",
        ));
        assert_eq!(e, ["p.toml:11:1: move[2].to: required key is missing"]);
        let e = errs(&GOOD.replace("[start]\naxes_deg = [0, 0, 0, 0, 30, 0]\n", ""));
        assert_eq!(
            e,
            ["p.toml:1:1: start: required section [start] is missing"]
        );
        let e = errs("[start\n");
        assert!(e[0].starts_with("p.toml:1:7: syntax:"), "{e:?}");
        let e = errs(&GOOD.replace("type = \"ptp\"", "type = \"spline\""));
        assert_eq!(
            e,
            ["p.toml:8:8: move[1].type: must be one of ptp, lin, circ, got \"spline\""]
        );
        let e = errs(&format!("{GOOD}\n[program2]\n"));
        assert!(e[0].starts_with("p.toml:"), "{e:?}");
        let e = errs(&GOOD.replace("name = \"t\"", "name = \"t\"\nipo_ms = 0"));
        assert_eq!(
            e,
            ["p.toml:3:10: program.ipo_ms: must be an IPO cycle of 0.1 to 100 ms, got 0"]
        );
        let e = errs(&GOOD.replace("type = \"lin\"", "type = \"lin\"\nori = \"path\""));
        assert!(
            e[0].contains("move[2].ori: must be one of var, constant, joint"),
            "{e:?}"
        );
    }
}
