//! The machine-data schema (spec §3 and its extensions) as Rust types, and the reader that
//! fills them from a spanned TOML tree: unknown keys and wrong types are errors here, the
//! rules on values are in [`crate::validate`].

use std::collections::HashMap;
use std::ops::Range;

use serde_spanned::Spanned;

use crate::dynamics::{DynamicsSection, DYNAMICS_KEYS};
use crate::error::{Loc, MdError};
use crate::tree::{Node, Source};

/// The top-level sections, in schema order.
pub const SECTIONS: &[&str] = &[
    "robot", "arm", "coupling", "base", "tool", "limits", "joints", "dynamics", "zero",
];
const ROBOT_KEYS: &[&str] = &["name", "rtyp", "axes", "pm_1"];
const ARM_KEYS: &[&str] = &["l1", "l2", "l3", "l4", "l5", "l6", "l7", "l8"];
const COUPLING_KEYS: &[&str] = &["f1", "f2", "f3", "f4"];
const BASE_KEYS: &[&str] = &["xyz_mm", "oat_deg"];
const TOOL_KEYS: &[&str] = &["xyz_mm", "oat_deg", "zxz_deg"];
const LIMITS_KEYS: &[&str] = &[
    "tol_pos_mm",
    "eps_wrist",
    "eps_axis1_mm",
    "eps_axis2_mm",
    "eps_stretched",
    "eps_folded",
    "eps_ca",
    "max_iter",
];
const JOINTS_KEYS: &[&str] = &["min_deg", "max_deg"];
const ZERO_KEYS: &[&str] = &["offset_deg"];

/// The machine data of one T35 kinematics: the sections of the TOML file.
///
/// The fields are public so that programs can build or edit machine data; such data is
/// checked by [`MachineData::validate`], and by `TRAFO_INIT35` when it is installed.
/// Equality compares the data, not [`MachineData::file`].
#[derive(Clone, Debug)]
pub struct MachineData {
    /// The file name messages about this data use (an installation the core rejects): the
    /// name it was read under ([`crate::parse_str`], [`crate::load_file`]), `TTRAN` for
    /// [`MachineData::from_ttran`]. Not machine data: [`MachineData::to_toml`] omits it.
    pub file: String,
    /// `[robot]`.
    pub robot: Robot,
    /// `[arm]`: `TTRAN.ACHS_LANG`.
    pub arm: Arm,
    /// `[coupling]`: `TTRAN.KOPPL_FAKTOR`.
    pub coupling: Coupling,
    /// `[base]`: `TTRAN.RK_OFFSET`.
    pub base: Base,
    /// `[tool]`: `TTRAN.FLANSCH_KORR`.
    pub tool: Tool,
    /// `[limits]` (optional): the IK tolerances and bound, case 34 of the slot.
    pub limits: LimitsSection,
    /// `[joints]` (optional): joint ranges, the motion layer's software limit switches.
    pub joints: Option<Joints>,
    /// `[dynamics]` (optional): axis speed, acceleration and jerk limits of the motion layer.
    pub dynamics: DynamicsSection,
    /// `[zero]` (optional): the axis zero offsets, case 34 of the slot (`ZERO_OFS`).
    pub zero: Zero,
}

impl PartialEq for MachineData {
    fn eq(&self, o: &MachineData) -> bool {
        // Destructured without `..`: a new field must be decided on here.
        let MachineData {
            file: _,
            robot,
            arm,
            coupling,
            base,
            tool,
            limits,
            joints,
            dynamics,
            zero,
        } = self;
        (
            robot, arm, coupling, base, tool, limits, joints, dynamics, zero,
        ) == (
            &o.robot,
            &o.arm,
            &o.coupling,
            &o.base,
            &o.tool,
            &o.limits,
            &o.joints,
            &o.dynamics,
            &o.zero,
        )
    }
}

/// `[zero]`: the zero offsets z1..z6 of axes 1..6 (degrees). The DH joint variables use
/// `MK_i + z_i` in place of `MK_i` before the coupling; RTRAN removes them after the
/// decoupling. A calibration (`rho3 calibrate`) identifies them. Default: all 0.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Zero {
    /// `offset_deg = [z1, ..., z6]` (degrees).
    pub offset_deg: [f64; 6],
}

impl Zero {
    /// `true` when every offset is 0 (the section may then be left out).
    pub fn is_zero(&self) -> bool {
        self.offset_deg.iter().all(|&z| z == 0.0)
    }
}

/// `[robot]`. The integers are kept as TOML has them (`i64`) so that an out-of-range value
/// is reported as written.
#[derive(Clone, Debug, PartialEq)]
pub struct Robot {
    /// `name`: free text, shown by `rho3 md show`.
    pub name: String,
    /// `rtyp`: `TTRAN.RTYP`, must be 35.
    pub rtyp: i64,
    /// `axes`: `AXANZ` (`TTRAN.RESERV2_BYTE`), 6..20.
    pub axes: i64,
    /// `pm_1`: `PM_1` (`TTRAN.RESERV1_BYTE`), +1 or −1.
    pub pm_1: i64,
}

/// `[arm]`: the arm lengths L1..L8 (mm), `TTRAN.ACHS_LANG.L1..L8`: the core's arm type.
pub use rho3_t35::dk::Arm;

/// `[coupling]`: the coupling factors F1..F4 (dimensionless), `TTRAN.KOPPL_FAKTOR.F1..F4`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Coupling {
    /// MK5 += F1·MK4.
    pub f1: f64,
    /// MK6 += F2·MK4.
    pub f2: f64,
    /// MK6 += F3·MK5.
    pub f3: f64,
    /// MK3 += F4·MK2.
    pub f4: f64,
}

impl Coupling {
    /// F1..F4.
    pub fn to_array(&self) -> [f64; 4] {
        [self.f1, self.f2, self.f3, self.f4]
    }
}

/// `[base]`: the robot foot in the RKS, `TTRAN.RK_OFFSET`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Base {
    /// x, y, z (mm).
    pub xyz_mm: [f64; 3],
    /// O, A, T (degrees), `R = Rz(O)·Ry(A)·Rx(T)`.
    pub oat_deg: [f64; 3],
}

/// `[tool]`: the TCP in the flange frame, `TTRAN.FLANSCH_KORR`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tool {
    /// x, y, z (mm).
    pub xyz_mm: [f64; 3],
    /// The orientation, in one of two forms.
    pub orientation: ToolOrientation,
}

/// The tool orientation as the file gives it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ToolOrientation {
    /// `oat_deg = [O, A, T]` (degrees), `R = Rz(O)·Ry(A)·Rx(T)`, stored as is.
    Oat([f64; 3]),
    /// `zxz_deg = [nut, prec, obr]` (degrees), the report's form `R = Rz(nut)·Rx(prec)·Rz(obr)`,
    /// converted to O, A, T at load.
    Zxz([f64; 3]),
}

/// `[limits]`: each key is optional; `None` takes the core's default
/// ([`rho3_t35::Limits::default`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LimitsSection {
    /// `tol_pos_mm`: `TOL_POS`, IK stop on the TCP position error (mm).
    pub tol_pos_mm: Option<f64>,
    /// `eps_wrist`: `EPS_WRIST`, singular wrist on |sin θ5|.
    pub eps_wrist: Option<f64>,
    /// `eps_axis1_mm`: `EPS_AXIS1`, wrist point on axis 1 (mm).
    pub eps_axis1_mm: Option<f64>,
    /// `eps_axis2_mm`: `EPS_AXIS2`, wrist point on axis 2, code 4 (mm).
    pub eps_axis2_mm: Option<f64>,
    /// `eps_stretched`: `EPS_AUSGESTRECKT`, reach at the stretched arm.
    pub eps_stretched: Option<f64>,
    /// `eps_folded`: `EPS_EINGEKLAFFT`, reach at the folded arm.
    pub eps_folded: Option<f64>,
    /// `eps_ca`: `EPS_CA`, singular O, A, T on |cos A|.
    pub eps_ca: Option<f64>,
    /// `max_iter`: `MAX_ITER`, the IK iteration bound, 1..200.
    pub max_iter: Option<i64>,
}

impl LimitsSection {
    /// `true` when no key is given.
    pub fn is_empty(&self) -> bool {
        *self == LimitsSection::default()
    }
}

/// `[joints]`: joint ranges of axes 1..6 (degrees): the software limit switches the motion
/// layer (`rho3-motion`) enforces. The transformation does not (spec §2: joint limits are the
/// controller's job).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Joints {
    /// Lower limits.
    pub min_deg: [f64; 6],
    /// Upper limits.
    pub max_deg: [f64; 6],
}

impl Joints {
    /// The axes (0-based) of `mk[0..6]` outside their range; empty when all are inside.
    pub fn outside(&self, mk: &[f64]) -> Vec<usize> {
        (0..6.min(mk.len()))
            .filter(|&i| !(mk[i] >= self.min_deg[i] && mk[i] <= self.max_deg[i]))
            .collect()
    }
}

/// The spans of every key the reader saw, by key path (`arm.l2`, `base.xyz_mm[1]`, `arm`).
#[derive(Clone, Debug, Default)]
pub(crate) struct Spans(HashMap<String, Range<usize>>);

impl Spans {
    /// The span of `key`, else of its array, else of its section.
    pub(crate) fn find(&self, key: &str) -> Option<&Range<usize>> {
        let base = key.split('[').next().unwrap_or(key);
        let section = key.split('.').next().unwrap_or(key);
        self.0
            .get(key)
            .or_else(|| self.0.get(base))
            .or_else(|| self.0.get(section))
    }
}

type Table = [(Spanned<String>, Spanned<Node>)];

fn entry<'t>(t: &'t Table, key: &str) -> Option<&'t (Spanned<String>, Spanned<Node>)> {
    t.iter().find(|(k, _)| k.get_ref() == key)
}

/// Fills the schema types from the tree, collecting every structural error.
struct Reader<'s> {
    src: &'s Source<'s>,
    errors: Vec<MdError>,
    spans: Spans,
}

impl<'s> Reader<'s> {
    fn loc(&self, span: &Range<usize>) -> Loc {
        self.src.loc(Some(span))
    }

    fn wrong(&mut self, span: &Range<usize>, key: String, expected: &'static str, got: &Node) {
        self.errors.push(MdError::WrongType {
            loc: self.loc(span),
            key,
            expected,
            got: got.describe(),
        });
    }

    /// The table of a section, after reporting its unknown keys. `None` when absent (and
    /// reported if required) or not a table (reported).
    fn section<'t>(
        &mut self,
        root: &'t Table,
        name: &'static str,
        allowed: &'static [&'static str],
        required: bool,
    ) -> Option<(&'t Table, Range<usize>)> {
        let Some((k, v)) = entry(root, name) else {
            if required {
                self.errors.push(MdError::Missing {
                    loc: Loc::at_start(self.src.name),
                    key: name.to_string(),
                    section: true,
                });
            }
            return None;
        };
        self.spans.0.insert(name.to_string(), k.span());
        let Node::Table(t) = v.get_ref() else {
            self.wrong(&v.span(), name.to_string(), "a table", v.get_ref());
            return None;
        };
        for (key, _) in t.iter() {
            if !allowed.contains(&key.get_ref().as_str()) {
                self.errors.push(MdError::UnknownKey {
                    loc: self.loc(&key.span()),
                    key: format!("{name}.{}", key.get_ref()),
                    section: false,
                    allowed,
                });
            }
        }
        Some((t, k.span()))
    }

    /// The value node of `section.key`, recording its span; reports a missing required key
    /// at the section header.
    fn value<'t>(
        &mut self,
        sec: &(&'t Table, Range<usize>),
        section: &str,
        key: &str,
        required: bool,
    ) -> Option<(&'t Node, Range<usize>, String)> {
        let path = format!("{section}.{key}");
        match entry(sec.0, key) {
            Some((_, v)) => {
                self.spans.0.insert(path.clone(), v.span());
                Some((v.get_ref(), v.span(), path))
            }
            None => {
                if required {
                    self.errors.push(MdError::Missing {
                        loc: self.loc(&sec.1),
                        key: path,
                        section: false,
                    });
                }
                None
            }
        }
    }

    fn number(
        &mut self,
        node: &Node,
        span: &Range<usize>,
        path: String,
        expected: &'static str,
    ) -> Option<f64> {
        match node {
            Node::Float(x) => Some(*x),
            Node::Int(i) => Some(*i as f64),
            other => {
                self.wrong(span, path, expected, other);
                None
            }
        }
    }

    fn f64_key(
        &mut self,
        sec: &(&Table, Range<usize>),
        section: &str,
        key: &str,
        expected: &'static str,
        required: bool,
    ) -> Option<f64> {
        let (node, span, path) = self.value(sec, section, key, required)?;
        self.number(node, &span, path, expected)
    }

    fn int_key(
        &mut self,
        sec: &(&Table, Range<usize>),
        section: &str,
        key: &str,
        required: bool,
    ) -> Option<i64> {
        let (node, span, path) = self.value(sec, section, key, required)?;
        match node {
            Node::Int(i) => Some(*i),
            other => {
                self.wrong(&span, path, "an integer", other);
                None
            }
        }
    }

    fn str_key(
        &mut self,
        sec: &(&Table, Range<usize>),
        section: &str,
        key: &str,
    ) -> Option<String> {
        let (node, span, path) = self.value(sec, section, key, true)?;
        match node {
            Node::Str(s) => Some(s.clone()),
            other => {
                self.wrong(&span, path, "a string", other);
                None
            }
        }
    }

    /// An array of exactly `N` numbers; `expected` names the array, `elem` an element.
    fn arr_key<const N: usize>(
        &mut self,
        sec: &(&Table, Range<usize>),
        section: &str,
        key: &str,
        (expected, elem): (&'static str, &'static str),
        required: bool,
    ) -> Option<[f64; N]> {
        let (node, span, path) = self.value(sec, section, key, required)?;
        let Node::Array(items) = node else {
            self.wrong(&span, path, expected, node);
            return None;
        };
        if items.len() != N {
            self.wrong(&span, path, expected, node);
            return None;
        }
        let mut out = [0.0; N];
        let mut ok = true;
        for (i, item) in items.iter().enumerate() {
            let p = format!("{path}[{i}]");
            self.spans.0.insert(p.clone(), item.span());
            match self.number(item.get_ref(), &item.span(), p, elem) {
                Some(x) => out[i] = x,
                None => ok = false,
            }
        }
        ok.then_some(out)
    }
}

const MM3: (&str, &str) = ("an array of 3 numbers (mm)", "a number (mm)");
const DEG3: (&str, &str) = ("an array of 3 numbers (degrees)", "a number (degrees)");
const DEG6: (&str, &str) = ("an array of 6 numbers (degrees)", "a number (degrees)");
const DYN6: (&str, &str) = ("an array of 6 numbers (A1..A6)", "a number");

/// Reads the tree into [`MachineData`]; every structural error (unknown key or section,
/// missing key or section, wrong type, both tool forms) in `Err`, in document order.
pub(crate) fn read(src: &Source<'_>, root: &Table) -> Result<(MachineData, Spans), Vec<MdError>> {
    let mut r = Reader {
        src,
        errors: Vec::new(),
        spans: Spans::default(),
    };
    for (k, _) in root {
        if !SECTIONS.contains(&k.get_ref().as_str()) {
            r.errors.push(MdError::UnknownKey {
                loc: r.loc(&k.span()),
                key: k.get_ref().clone(),
                section: true,
                allowed: SECTIONS,
            });
        }
    }

    let robot = r.section(root, "robot", ROBOT_KEYS, true).map(|s| {
        let name = r.str_key(&s, "robot", "name");
        let rtyp = r.int_key(&s, "robot", "rtyp", true);
        let axes = r.int_key(&s, "robot", "axes", true);
        let pm_1 = r.int_key(&s, "robot", "pm_1", true);
        (name, rtyp, axes, pm_1)
    });

    let arm = r.section(root, "arm", ARM_KEYS, true).map(|s| {
        let mut l = [Some(0.0); 8];
        for (i, key) in ARM_KEYS.iter().enumerate() {
            l[i] = r.f64_key(&s, "arm", key, "a number (mm)", i < 7);
            if i == 7 && entry(s.0, key).is_none() {
                l[i] = Some(0.0);
            }
        }
        l
    });

    let coupling = r.section(root, "coupling", COUPLING_KEYS, true).map(|s| {
        ["f1", "f2", "f3", "f4"].map(|key| r.f64_key(&s, "coupling", key, "a number", true))
    });

    let base = r.section(root, "base", BASE_KEYS, true).map(|s| {
        (
            r.arr_key::<3>(&s, "base", "xyz_mm", MM3, true),
            r.arr_key::<3>(&s, "base", "oat_deg", DEG3, true),
        )
    });

    let tool = r.section(root, "tool", TOOL_KEYS, true).map(|s| {
        let xyz = r.arr_key::<3>(&s, "tool", "xyz_mm", MM3, true);
        let oat = r.arr_key::<3>(&s, "tool", "oat_deg", DEG3, false);
        let zxz = r.arr_key::<3>(&s, "tool", "zxz_deg", DEG3, false);
        let (has_oat, has_zxz) = (entry(s.0, "oat_deg"), entry(s.0, "zxz_deg"));
        let orientation = match (has_oat, has_zxz) {
            (Some(a), Some(b)) => {
                let later = if a.0.span().start > b.0.span().start {
                    a
                } else {
                    b
                };
                r.errors.push(MdError::Invalid {
                    loc: r.loc(&later.0.span()),
                    key: format!("tool.{}", later.0.get_ref()),
                    rule: "give either tool.oat_deg or tool.zxz_deg, not both".into(),
                    got: None,
                });
                None
            }
            (None, None) => {
                r.errors.push(MdError::Missing {
                    loc: r.loc(&s.1),
                    key: "tool.oat_deg or tool.zxz_deg".into(),
                    section: false,
                });
                None
            }
            (Some(_), None) => oat.map(ToolOrientation::Oat),
            (None, Some(_)) => zxz.map(ToolOrientation::Zxz),
        };
        (xyz, orientation)
    });

    let limits = r.section(root, "limits", LIMITS_KEYS, false).map(|s| {
        let mm = "a number (mm)";
        let num = "a number";
        LimitsSection {
            tol_pos_mm: r.f64_key(&s, "limits", "tol_pos_mm", mm, false),
            eps_wrist: r.f64_key(&s, "limits", "eps_wrist", num, false),
            eps_axis1_mm: r.f64_key(&s, "limits", "eps_axis1_mm", mm, false),
            eps_axis2_mm: r.f64_key(&s, "limits", "eps_axis2_mm", mm, false),
            eps_stretched: r.f64_key(&s, "limits", "eps_stretched", num, false),
            eps_folded: r.f64_key(&s, "limits", "eps_folded", num, false),
            eps_ca: r.f64_key(&s, "limits", "eps_ca", num, false),
            max_iter: r.int_key(&s, "limits", "max_iter", false),
        }
    });

    let joints = r.section(root, "joints", JOINTS_KEYS, false).map(|s| {
        (
            r.arr_key::<6>(&s, "joints", "min_deg", DEG6, true),
            r.arr_key::<6>(&s, "joints", "max_deg", DEG6, true),
        )
    });

    let dynamics = r.section(root, "dynamics", DYNAMICS_KEYS, false).map(|s| {
        let key = |r: &mut Reader<'_>, k| r.arr_key::<6>(&s, "dynamics", k, DYN6, false);
        DynamicsSection {
            speed_deg_s: key(&mut r, "speed_deg_s"),
            accel_deg_s2: key(&mut r, "accel_deg_s2"),
            jerk_deg_s3: key(&mut r, "jerk_deg_s3"),
        }
    });
    let zero = r
        .section(root, "zero", ZERO_KEYS, false)
        .map(|s| r.arr_key::<6>(&s, "zero", "offset_deg", DEG6, true));

    if !r.errors.is_empty() {
        let mut e = r.errors;
        e.sort_by_key(MdError::offset);
        return Err(e);
    }
    // No error was pushed, so every required value is there.
    let build = || -> Option<MachineData> {
        let (name, rtyp, axes, pm_1) = robot?;
        let l = arm?;
        let f = coupling?;
        let (bx, bo) = base?;
        let (tx, to) = tool?;
        let joints = match joints {
            Some((min, max)) => Some(Joints {
                min_deg: min?,
                max_deg: max?,
            }),
            None => None,
        };
        Some(MachineData {
            file: src.name.to_string(),
            robot: Robot {
                name: name?,
                rtyp: rtyp?,
                axes: axes?,
                pm_1: pm_1?,
            },
            arm: Arm::from_array([l[0]?, l[1]?, l[2]?, l[3]?, l[4]?, l[5]?, l[6]?, l[7]?]),
            coupling: Coupling {
                f1: f[0]?,
                f2: f[1]?,
                f3: f[2]?,
                f4: f[3]?,
            },
            base: Base {
                xyz_mm: bx?,
                oat_deg: bo?,
            },
            tool: Tool {
                xyz_mm: tx?,
                orientation: to?,
            },
            limits: limits.unwrap_or_default(),
            joints,
            dynamics: dynamics.unwrap_or_default(),
            zero: match zero {
                Some(z) => Zero { offset_deg: z? },
                None => Zero::default(),
            },
        })
    };
    match build() {
        Some(md) => Ok((md, r.spans)),
        None => Err(vec![MdError::Unsupported {
            loc: Loc::at_start(src.name),
            what: "incomplete machine data".into(),
        }]),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tree::parse;

    fn read_str(text: &str) -> Result<MachineData, Vec<String>> {
        let src = Source::new("t.toml", text);
        let root = parse(&src).map_err(|e| vec![e.to_string()])?;
        read(&src, &root)
            .map(|(md, _)| md)
            .map_err(|v| v.iter().map(ToString::to_string).collect())
    }

    const GOOD: &str = "[robot]\nname = \"r\"\nrtyp = 35\naxes = 6\npm_1 = 1\n\
        [arm]\nl1 = 0\nl2 = 1150\nl3 = 350.0\nl4 = 41\nl5 = 1200\nl6 = 120\nl7 = 0\n\
        [coupling]\nf1 = 0\nf2 = 0\nf3 = 0\nf4 = 0\n\
        [base]\nxyz_mm = [0, 0, 0]\noat_deg = [0, 0, 0]\n\
        [tool]\nxyz_mm = [0, 0, 100]\nzxz_deg = [10, 20, 30]\n";

    #[test]
    fn reads_integers_as_lengths_and_the_zxz_tool() {
        let md = read_str(GOOD).unwrap();
        assert_eq!(md.arm.l2, 1150.0);
        assert_eq!(md.arm.l8, 0.0);
        assert_eq!(
            md.tool.orientation,
            ToolOrientation::Zxz([10.0, 20.0, 30.0])
        );
        assert!(md.limits.is_empty() && md.joints.is_none());
    }

    #[test]
    fn collects_structural_errors_in_document_order() {
        let text = GOOD
            .replace("l3 = 350.0", "l3 = \"350\"")
            .replace("axes = 6", "axes = 6.0\ncolour = 1")
            .replace("[coupling]\nf1 = 0\n", "[coupling]\n");
        let e = read_str(&text).unwrap_err();
        assert_eq!(
            e,
            [
                "t.toml:4:8: robot.axes: must be an integer, got float 6",
                "t.toml:5:1: robot.colour: unknown key (allowed: name, rtyp, axes, pm_1)",
                "t.toml:10:6: arm.l3: must be a number (mm), got string \"350\"",
                "t.toml:15:2: coupling.f1: required key is missing",
            ]
        );
    }

    #[test]
    fn array_lengths_elements_and_tool_forms() {
        let e = read_str(&GOOD.replace("xyz_mm = [0, 0, 0]", "xyz_mm = [0, true]")).unwrap_err();
        assert_eq!(
            e,
            ["t.toml:20:10: base.xyz_mm: must be an array of 3 numbers (mm), got an array of 2 elements"]
        );
        let e =
            read_str(&GOOD.replace("oat_deg = [0, 0, 0]", "oat_deg = [0, \"x\", 0]")).unwrap_err();
        assert_eq!(
            e,
            ["t.toml:21:15: base.oat_deg[1]: must be a number (degrees), got string \"x\""]
        );
        let both = format!("{GOOD}oat_deg = [0, 0, 0]\n");
        let e = read_str(&both).unwrap_err();
        assert_eq!(
            e,
            ["t.toml:25:1: tool.oat_deg: give either tool.oat_deg or tool.zxz_deg, not both"]
        );
        let none = GOOD.replace("zxz_deg = [10, 20, 30]\n", "");
        assert_eq!(
            read_str(&none).unwrap_err(),
            ["t.toml:22:2: tool.oat_deg or tool.zxz_deg: required key is missing"]
        );
    }

    #[test]
    fn sections_unknown_missing_and_not_tables() {
        let e = read_str(&format!("extra = 1\n{}", GOOD.replace("[base]", "[bass]"))).unwrap_err();
        assert!(e[0].starts_with("t.toml:1:1: extra: unknown section (allowed: robot, arm,"));
        assert_eq!(e[1], "t.toml:1:1: base: required section [base] is missing");
        assert!(e[2].starts_with("t.toml:20:2: bass: unknown section"));
        let e = read_str(&format!("joints = 5\n{GOOD}")).unwrap_err();
        assert_eq!(e, ["t.toml:1:10: joints: must be a table, got integer 5"]);
    }

    #[test]
    fn zero_offsets_are_optional_six_angles() {
        assert!(read_str(GOOD).unwrap().zero.is_zero());
        let md = read_str(&format!(
            "{GOOD}[zero]\noffset_deg = [0.5, -1, 0, 0, 0, 2.25]\n"
        ))
        .unwrap();
        assert_eq!(md.zero.offset_deg, [0.5, -1.0, 0.0, 0.0, 0.0, 2.25]);
        let e = read_str(&format!("{GOOD}[zero]\noffset_deg = [0.5, -1]\n")).unwrap_err();
        assert_eq!(
            e,
            ["t.toml:26:14: zero.offset_deg: must be an array of 6 numbers (degrees), got an array of 2 elements"]
        );
        let e = read_str(&format!("{GOOD}[zero]\noffsets = 1\n")).unwrap_err();
        assert_eq!(
            e,
            [
                "t.toml:25:2: zero.offset_deg: required key is missing",
                "t.toml:26:1: zero.offsets: unknown key (allowed: offset_deg)",
            ]
        );
    }

    #[test]
    fn joints_report_axes_outside() {
        let j = Joints {
            min_deg: [-10.0; 6],
            max_deg: [10.0; 6],
        };
        assert!(j.outside(&[0.0; 6]).is_empty());
        assert_eq!(j.outside(&[11.0, 0.0, f64::NAN, 0.0, -10.0, 10.0]), [0, 2]);
    }
}
