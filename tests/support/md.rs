//! A test-only reader of the machine-data TOML subset that the Pascal golden driver reads
//! (`pascal_ref/t35_io.pas`, `pascal_ref/README.md` "Machine data: the TOML subset").
//!
//! It accepts exactly what the Pascal reader accepts: `[section]` lines, `key = number`,
//! `key = "string"` (no escapes), `key = [n, n, n]` (six numbers for `zero.offset_deg`), `#`
//! comments and blank lines; the sections and keys of spec §3 with `[limits]`, `[zero]` and
//! an ignored `[joints]`. It is kept
//! independent of `rho3-md` on purpose, so that the golden test checks the core against the
//! Pascal reference and nothing else.

use std::collections::HashMap;
use std::path::Path;

/// The tool orientation as the file gives it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ToolOri {
    /// `oat_deg = [O, A, T]` (degrees).
    Oat([f64; 3]),
    /// `zxz_deg = [nut, prec, obr]` (degrees), converted at load.
    Zxz([f64; 3]),
}

/// The machine data of one file.
#[derive(Clone, Debug, PartialEq)]
pub struct Md {
    /// `robot.name`.
    pub name: String,
    /// `robot.rtyp`.
    pub rtyp: i64,
    /// `robot.axes` (AXANZ).
    pub axes: i64,
    /// `robot.pm_1`.
    pub pm_1: i64,
    /// `arm.l1..l8` (mm); `l8` is 0 when absent.
    pub l: [f64; 8],
    /// `coupling.f1..f4`.
    pub f: [f64; 4],
    /// `base.xyz_mm`.
    pub base_xyz: [f64; 3],
    /// `base.oat_deg`.
    pub base_oat: [f64; 3],
    /// `tool.xyz_mm`.
    pub tool_xyz: [f64; 3],
    /// `tool.oat_deg` or `tool.zxz_deg`.
    pub tool_ori: ToolOri,
    /// `limits.tol_pos_mm, eps_wrist, eps_axis1_mm, eps_axis2_mm, eps_stretched, eps_folded,
    /// eps_ca`, in this order; `None` keeps the default.
    pub limits: [Option<f64>; 7],
    /// `limits.max_iter`.
    pub max_iter: Option<i64>,
    /// `zero.offset_deg` (degrees); all 0 when absent.
    pub zero_deg: [f64; 6],
}

#[derive(Clone, Debug)]
enum Val {
    Num(f64, Option<i64>),
    Str(String),
    Arr(Vec<f64>),
}

const SECTIONS: &[&str] = &[
    "robot", "arm", "coupling", "base", "tool", "limits", "joints", "zero",
];

/// (key path, kind, required); kinds: `S` string, `I` integer, `F` number, `A` 3 numbers,
/// `Z` 6 numbers.
const KEYS: &[(&str, char, bool)] = &[
    ("robot.name", 'S', true),
    ("robot.rtyp", 'I', true),
    ("robot.axes", 'I', true),
    ("robot.pm_1", 'I', true),
    ("arm.l1", 'F', true),
    ("arm.l2", 'F', true),
    ("arm.l3", 'F', true),
    ("arm.l4", 'F', true),
    ("arm.l5", 'F', true),
    ("arm.l6", 'F', true),
    ("arm.l7", 'F', true),
    ("arm.l8", 'F', false),
    ("coupling.f1", 'F', true),
    ("coupling.f2", 'F', true),
    ("coupling.f3", 'F', true),
    ("coupling.f4", 'F', true),
    ("base.xyz_mm", 'A', true),
    ("base.oat_deg", 'A', true),
    ("tool.xyz_mm", 'A', true),
    ("tool.oat_deg", 'A', false),
    ("tool.zxz_deg", 'A', false),
    ("limits.tol_pos_mm", 'F', false),
    ("limits.eps_wrist", 'F', false),
    ("limits.eps_axis1_mm", 'F', false),
    ("limits.eps_axis2_mm", 'F', false),
    ("limits.eps_stretched", 'F', false),
    ("limits.eps_folded", 'F', false),
    ("limits.eps_ca", 'F', false),
    ("limits.max_iter", 'I', false),
    ("zero.offset_deg", 'Z', false),
];

fn is_int(s: &str) -> bool {
    let d = s.strip_prefix(['+', '-']).unwrap_or(s);
    !d.is_empty() && d.bytes().all(|b| b.is_ascii_digit())
}

/// `[+-] DIGITS [. DIGITS] [(e|E) [+-] DIGITS]`
fn is_toml_float(s: &str) -> bool {
    let b = s.as_bytes();
    let mut i = 0;
    let digits = |i: &mut usize| {
        let s0 = *i;
        while *i < b.len() && b[*i].is_ascii_digit() {
            *i += 1;
        }
        *i > s0
    };
    if i < b.len() && (b[i] == b'+' || b[i] == b'-') {
        i += 1;
    }
    if !digits(&mut i) {
        return false;
    }
    if i < b.len() && b[i] == b'.' {
        i += 1;
        if !digits(&mut i) {
            return false;
        }
    }
    if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
        i += 1;
        if i < b.len() && (b[i] == b'+' || b[i] == b'-') {
            i += 1;
        }
        if !digits(&mut i) {
            return false;
        }
    }
    i == b.len()
}

/// A TOML number: the value, and the integer when it is written as one.
fn number(s: &str) -> Option<(f64, Option<i64>)> {
    match s {
        "inf" | "+inf" => return Some((f64::INFINITY, None)),
        "-inf" => return Some((f64::NEG_INFINITY, None)),
        "nan" | "+nan" | "-nan" => return Some((f64::NAN, None)),
        _ => {}
    }
    if is_int(s) {
        return s.parse::<i64>().ok().map(|i| (i as f64, Some(i)));
    }
    if is_toml_float(s) {
        return s.parse::<f64>().ok().map(|x| (x, None));
    }
    None
}

fn strip_comment(s: &str) -> &str {
    let mut in_str = false;
    for (i, c) in s.char_indices() {
        if c == '"' {
            in_str = !in_str;
        } else if c == '#' && !in_str {
            return &s[..i];
        }
    }
    s
}

/// Reads `path`. `Err` holds a message naming the file, the line and the key.
pub fn load(path: &Path) -> Result<Md, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    parse(&path.display().to_string(), &text)
}

/// Parses the text of a machine-data file named `file`.
pub fn parse(file: &str, text: &str) -> Result<Md, String> {
    let mut vals: HashMap<&'static str, Val> = HashMap::new();
    let mut section = String::new();
    let mut seen: Vec<String> = Vec::new();
    let mut skip = false;
    for (n, raw) in text.lines().enumerate() {
        let lno = n + 1;
        let line = strip_comment(raw).trim();
        if line.is_empty() {
            continue;
        }
        let err = |key: &str, what: &str| format!("{file}:{lno}: {key}: {what}");
        if let Some(rest) = line.strip_prefix('[') {
            let Some(name) = rest.strip_suffix(']') else {
                return Err(err(line, "bad section header"));
            };
            if name.starts_with('[') || name.is_empty() {
                return Err(err(line, "bad section header"));
            }
            let name = name.trim().to_string();
            if seen.contains(&name) {
                return Err(err(&name, "duplicate section"));
            }
            seen.push(name.clone());
            skip = name == "joints";
            if !SECTIONS.contains(&name.as_str()) {
                return Err(err(&name, "unknown section"));
            }
            section = name;
            continue;
        }
        if skip {
            continue;
        }
        let Some((k, v)) = line.split_once('=') else {
            return Err(err(line, "expected key = value"));
        };
        let (k, v) = (k.trim(), v.trim());
        if section.is_empty() {
            return Err(err(k, "key outside a section"));
        }
        let full = format!("{section}.{k}");
        let Some(&(key, kind, _)) = KEYS.iter().find(|(p, _, _)| *p == full) else {
            return Err(err(&full, "unknown key"));
        };
        if vals.contains_key(key) {
            return Err(err(key, "duplicate key"));
        }
        let val = match kind {
            'S' => {
                let inner = v
                    .strip_prefix('"')
                    .and_then(|x| x.strip_suffix('"'))
                    .filter(|x| !x.contains('"') && !x.contains('\\'))
                    .ok_or_else(|| err(key, "expected a string"))?;
                Val::Str(inner.to_string())
            }
            'I' => match number(v) {
                Some((x, Some(i))) => Val::Num(x, Some(i)),
                _ => return Err(err(key, "expected an integer")),
            },
            'F' => match number(v) {
                Some((x, i)) => Val::Num(x, i),
                None => return Err(err(key, "expected a number")),
            },
            _ => {
                let inner = v
                    .strip_prefix('[')
                    .and_then(|x| x.strip_suffix(']'))
                    .ok_or_else(|| err(key, "expected an array"))?;
                let parts: Vec<&str> = inner.split(',').map(str::trim).collect();
                let n = if kind == 'Z' { 6 } else { 3 };
                if parts.len() != n {
                    return Err(err(key, &format!("expected {n} numbers")));
                }
                let mut a = vec![0.0; n];
                for (i, p) in parts.iter().enumerate() {
                    a[i] = number(p).ok_or_else(|| err(key, "expected a number"))?.0;
                }
                Val::Arr(a)
            }
        };
        vals.insert(key, val);
    }
    for (key, _, req) in KEYS {
        if *req && !vals.contains_key(key) {
            return Err(format!("{file}: {key}: missing"));
        }
    }
    let num = |k: &str| match vals.get(k) {
        Some(Val::Num(x, _)) => Some(*x),
        _ => None,
    };
    let int = |k: &str| match vals.get(k) {
        Some(Val::Num(_, Some(i))) => Some(*i),
        _ => None,
    };
    let arr = |k: &str| match vals.get(k) {
        Some(Val::Arr(a)) if a.len() == 3 => Some([a[0], a[1], a[2]]),
        _ => None,
    };
    let zero_deg = match vals.get("zero.offset_deg") {
        Some(Val::Arr(a)) if a.len() == 6 => [a[0], a[1], a[2], a[3], a[4], a[5]],
        _ => [0.0; 6],
    };
    let tool_ori = match (arr("tool.oat_deg"), arr("tool.zxz_deg")) {
        (Some(_), Some(_)) => return Err(format!("{file}: tool: oat_deg and zxz_deg both given")),
        (Some(a), None) => ToolOri::Oat(a),
        (None, Some(z)) => ToolOri::Zxz(z),
        (None, None) => return Err(format!("{file}: tool.oat_deg or tool.zxz_deg: missing")),
    };
    let mut l = [0.0; 8];
    for (i, x) in l.iter_mut().enumerate() {
        *x = num(&format!("arm.l{}", i + 1)).unwrap_or(0.0);
    }
    let mut f = [0.0; 4];
    for (i, x) in f.iter_mut().enumerate() {
        *x = num(&format!("coupling.f{}", i + 1)).unwrap_or(0.0);
    }
    let lim_keys = [
        "limits.tol_pos_mm",
        "limits.eps_wrist",
        "limits.eps_axis1_mm",
        "limits.eps_axis2_mm",
        "limits.eps_stretched",
        "limits.eps_folded",
        "limits.eps_ca",
    ];
    Ok(Md {
        name: match vals.get("robot.name") {
            Some(Val::Str(s)) => s.clone(),
            _ => String::new(),
        },
        rtyp: int("robot.rtyp").unwrap_or(0),
        axes: int("robot.axes").unwrap_or(0),
        pm_1: int("robot.pm_1").unwrap_or(0),
        l,
        f,
        base_xyz: arr("base.xyz_mm").unwrap_or([0.0; 3]),
        base_oat: arr("base.oat_deg").unwrap_or([0.0; 3]),
        tool_xyz: arr("tool.xyz_mm").unwrap_or([0.0; 3]),
        tool_ori,
        limits: lim_keys.map(num),
        max_iter: int("limits.max_iter"),
        zero_deg,
    })
}
