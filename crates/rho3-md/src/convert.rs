//! Machine data to `TTRAN` and back, the resolved `[limits]`, installation into a slot, and
//! writing machine data as TOML (in the subset the Pascal reference reads).

use std::fmt::Write as _;

use rho3_t35::consts::{DEG_TO_RAD, RAD_TO_DEG};
use rho3_t35::frame::{oat_from_rot, rot_zxz};
use rho3_t35::{Limits, TransErr, T35, TTRAFO_GLOBAL, TTRAN};

use crate::error::{Loc, MdError};
use crate::schema::{
    Arm, Base, Coupling, Joints, LimitsSection, MachineData, Robot, Tool, ToolOrientation, Zero,
};

/// Z-X-Z tool angles `[nut, prec, obr]` (degrees, `Rz(nut)·Rx(prec)·Rz(obr)`) as O, A, T
/// (degrees, `Rz(O)·Ry(A)·Rx(T)`).
///
/// The conversion is `oat_from_rot(rot_zxz(..), old = [0, 0, 0], eps_ca)` of the core: of the
/// two A branches the one nearer 0 is taken; at A = ±90° (|cos A| ≤ `eps_ca`) O is 0 and T
/// takes the whole angle. The Pascal reference converts the same way.
pub fn zxz_to_oat_deg(zxz_deg: [f64; 3], eps_ca: f64) -> [f64; 3] {
    let r = rot_zxz(
        zxz_deg[0] * DEG_TO_RAD,
        zxz_deg[1] * DEG_TO_RAD,
        zxz_deg[2] * DEG_TO_RAD,
    );
    match oat_from_rot(&r, [0.0; 3], eps_ca) {
        Some(o) => o.oat.map(|a| a * RAD_TO_DEG),
        // Only for a matrix that is not a rotation: impossible for finite angles.
        None => [f64::NAN; 3],
    }
}

/// A value that fits an `i8`, else 0 (which `TRAFO_INIT35` rejects for every field it is used
/// for), so that unvalidated data never wraps into a valid value.
fn narrow(x: i64) -> i8 {
    i8::try_from(x).unwrap_or(0)
}

impl MachineData {
    /// The IK tolerances and bound: the `[limits]` given, the core's defaults for the rest.
    pub fn limits(&self) -> Limits {
        let d = Limits::default();
        let l = &self.limits;
        Limits {
            tol_pos: l.tol_pos_mm.unwrap_or(d.tol_pos),
            eps_wrist: l.eps_wrist.unwrap_or(d.eps_wrist),
            eps_axis1: l.eps_axis1_mm.unwrap_or(d.eps_axis1),
            eps_axis2: l.eps_axis2_mm.unwrap_or(d.eps_axis2),
            eps_stretched: l.eps_stretched.unwrap_or(d.eps_stretched),
            eps_folded: l.eps_folded.unwrap_or(d.eps_folded),
            eps_ca: l.eps_ca.unwrap_or(d.eps_ca),
            // A bound that does not fit an i16 becomes 0, which set_limits rejects.
            max_iter: match l.max_iter {
                None => d.max_iter,
                Some(n) => i16::try_from(n).unwrap_or(0),
            },
        }
    }

    /// The tool orientation as O, A, T (degrees), converted from `zxz_deg` if given so.
    pub fn tool_oat_deg(&self) -> [f64; 3] {
        match self.tool.orientation {
            ToolOrientation::Oat(a) => a,
            ToolOrientation::Zxz(z) => zxz_to_oat_deg(z, self.limits().eps_ca),
        }
    }

    /// The `TTRAN` record: `RTYP`, `RESERV1_BYTE` = `PM_1`, `RESERV2_BYTE` = `AXANZ`,
    /// `ACHS_LANG` = L1..L8, `KOPPL_FAKTOR` = F1..F4 (F5..F8 = 0), `RK_OFFSET` = base,
    /// `FLANSCH_KORR` = tool (O, A, T). `GK_ERLAUBT`, `RKS_ZUORD` and `RESERVE` are 0.
    pub fn to_ttran(&self) -> TTRAN {
        let a = self.arm.to_array();
        let mut t = TTRAN::t35(
            [a[0], a[1], a[2], a[3], a[4], a[5], a[6]],
            self.coupling.to_array(),
            narrow(self.robot.pm_1),
            narrow(self.robot.axes),
        );
        t.RTYP = narrow(self.robot.rtyp);
        t.ACHS_LANG.vec_mut()[7] = a[7];
        t.RK_OFFSET[..3].copy_from_slice(&self.base.xyz_mm);
        t.RK_OFFSET[3..].copy_from_slice(&self.base.oat_deg);
        t.FLANSCH_KORR[..3].copy_from_slice(&self.tool.xyz_mm);
        t.FLANSCH_KORR[3..].copy_from_slice(&self.tool_oat_deg());
        t
    }

    /// Machine data from a `TTRAN` record, named `name`, with the tool as `oat_deg`, no
    /// `[limits]` and no `[joints]`. Fails when the record breaks a rule (the message names
    /// the file `TTRAN` and the key, without a line) or has non-zero `F5..F8`, which the
    /// TOML form cannot hold.
    pub fn from_ttran(t: &TTRAN, name: &str) -> Result<MachineData, MdError> {
        let f = t.KOPPL_FAKTOR.vec();
        if let Some(i) = (4..8).find(|&i| f[i] != 0.0) {
            return Err(MdError::Invalid {
                loc: Loc::file_only("TTRAN"),
                key: format!("coupling.f{}", i + 1),
                rule: "must be 0 (KOPPL_FAKTOR.F5..F8 are unused)".into(),
                got: Some(crate::tree::fmt_num(f[i])),
            });
        }
        let o = &t.RK_OFFSET;
        let k = &t.FLANSCH_KORR;
        let md = MachineData {
            file: "TTRAN".into(),
            robot: Robot {
                name: name.to_string(),
                rtyp: t.RTYP as i64,
                axes: t.RESERV2_BYTE as i64,
                pm_1: t.RESERV1_BYTE as i64,
            },
            arm: Arm::from_array(*t.ACHS_LANG.vec()),
            coupling: Coupling {
                f1: f[0],
                f2: f[1],
                f3: f[2],
                f4: f[3],
            },
            base: Base {
                xyz_mm: [o[0], o[1], o[2]],
                oat_deg: [o[3], o[4], o[5]],
            },
            tool: Tool {
                xyz_mm: [k[0], k[1], k[2]],
                orientation: ToolOrientation::Oat([k[3], k[4], k[5]]),
            },
            limits: LimitsSection::default(),
            joints: None,
            dynamics: Default::default(),
            zero: Zero::default(),
        };
        md.validate_as("TTRAN")?;
        Ok(md)
    }

    /// Checks every rule of the schema on data not read from a file (built or edited by a
    /// program). Messages name the file `<machine data>` and the key, without a line.
    pub fn validate(&self) -> Result<(), MdError> {
        self.validate_as("<machine data>")
    }

    fn validate_as(&self, file: &str) -> Result<(), MdError> {
        let errs = crate::validate::validate(self, &|_| Loc::file_only(file));
        match errs.into_iter().next() {
            Some(e) => Err(e),
            None => Ok(()),
        }
    }

    /// Initialises one slot: `TRAFO_INIT35` with [`MachineData::to_ttran`], then `set_limits`
    /// with [`MachineData::limits`] and `set_zero_offsets` with `[zero]`. The slot is written
    /// only when all three succeed; a rejection is [`MdError::Core`] naming
    /// [`MachineData::file`].
    pub fn init_slot(&self, slot: &mut TTRAFO_GLOBAL) -> Result<(), MdError> {
        self.core_init(slot).map_err(|err| self.core_error(err))
    }

    pub(crate) fn core_init(&self, slot: &mut TTRAFO_GLOBAL) -> Result<(), TransErr> {
        let mut s = TTRAFO_GLOBAL::zeroed();
        s.trafo_init35(&self.to_ttran())?;
        s.set_limits(&self.limits())?;
        s.set_zero_offsets(&self.zero.offset_deg)?;
        *slot = s;
        Ok(())
    }

    fn core_error(&self, err: TransErr) -> MdError {
        MdError::Core {
            file: self.file.clone(),
            err,
        }
    }

    /// Initialises slot `kin` (1..10) of `t35` as [`MachineData::init_slot`] does and sets
    /// `t35.TRANS_ERR` to 0 or the code (8 for a `kin` outside 1..10).
    pub fn install(&self, t35: &mut T35, kin: i8) -> Result<(), MdError> {
        let r = t35.slot_mut(kin).and_then(|g| self.core_init(g));
        t35.TRANS_ERR = match r {
            Ok(()) => 0,
            Err(e) => e.code(),
        };
        r.map_err(|err| self.core_error(err))
    }

    /// The machine data as TOML, in the subset the Pascal reference reads: `[section]` lines,
    /// `key = number`, `key = "string"`, one-line arrays of numbers, `#` comment lines.
    /// `l8` is written only when non-zero, `[limits]` only with the keys given, `[joints]` only
    /// when present, `[zero]` only when an offset is non-zero. Reading the text back gives the
    /// same data.
    pub fn to_toml(&self) -> String {
        let mut s = String::new();
        let r = &self.robot;
        let _ = writeln!(s, "# T35 machine data (rho3-md)\n[robot]");
        let _ = writeln!(s, "name = {}", toml_str(&r.name));
        let _ = writeln!(s, "rtyp = {}\naxes = {}\npm_1 = {}", r.rtyp, r.axes, r.pm_1);
        let _ = writeln!(s, "\n# ACHS_LANG, mm\n[arm]");
        for (i, x) in self.arm.to_array().iter().enumerate() {
            if i < 7 || *x != 0.0 {
                let _ = writeln!(s, "l{} = {}", i + 1, num(*x));
            }
        }
        let _ = writeln!(s, "\n# KOPPL_FAKTOR\n[coupling]");
        for (i, x) in self.coupling.to_array().iter().enumerate() {
            let _ = writeln!(s, "f{} = {}", i + 1, num(*x));
        }
        let _ = writeln!(s, "\n# RK_OFFSET\n[base]");
        let _ = writeln!(s, "xyz_mm = {}", arr(&self.base.xyz_mm));
        let _ = writeln!(s, "oat_deg = {}", arr(&self.base.oat_deg));
        let _ = writeln!(s, "\n# FLANSCH_KORR\n[tool]");
        let _ = writeln!(s, "xyz_mm = {}", arr(&self.tool.xyz_mm));
        match &self.tool.orientation {
            ToolOrientation::Oat(a) => writeln!(s, "oat_deg = {}", arr(a)),
            ToolOrientation::Zxz(a) => writeln!(s, "zxz_deg = {}", arr(a)),
        }
        .ok();
        let l = &self.limits;
        if !l.is_empty() {
            let _ = writeln!(s, "\n[limits]");
            let keys = [
                ("tol_pos_mm", l.tol_pos_mm),
                ("eps_wrist", l.eps_wrist),
                ("eps_axis1_mm", l.eps_axis1_mm),
                ("eps_axis2_mm", l.eps_axis2_mm),
                ("eps_stretched", l.eps_stretched),
                ("eps_folded", l.eps_folded),
                ("eps_ca", l.eps_ca),
            ];
            for (k, v) in keys {
                if let Some(x) = v {
                    let _ = writeln!(s, "{k} = {}", num(x));
                }
            }
            if let Some(n) = l.max_iter {
                let _ = writeln!(s, "max_iter = {n}");
            }
        }
        if let Some(Joints { min_deg, max_deg }) = &self.joints {
            let _ = writeln!(s, "\n[joints]");
            let _ = writeln!(s, "min_deg = {}", arr(min_deg));
            let _ = writeln!(s, "max_deg = {}", arr(max_deg));
        }
        if !self.dynamics.is_empty() {
            let _ = writeln!(s, "\n[dynamics]");
            for (k, v) in self.dynamics.keys() {
                if let Some(a) = v {
                    let _ = writeln!(s, "{k} = {}", arr(&a));
                }
            }
        }
        if !self.zero.is_zero() {
            let _ = writeln!(s, "\n# axis zero offsets, degrees (ZERO_OFS)\n[zero]");
            let _ = writeln!(s, "offset_deg = {}", arr(&self.zero.offset_deg));
        }
        s
    }
}

/// A TOML float that reads back to the same `f64`: `1150.0`, `0.1`, `1e-9`, `nan`, `inf`.
fn num(x: f64) -> String {
    if x.is_nan() {
        "nan".into()
    } else if x.is_infinite() {
        if x > 0.0 { "inf" } else { "-inf" }.into()
    } else {
        format!("{x:?}")
    }
}

fn arr(v: &[f64]) -> String {
    let items: Vec<String> = v.iter().map(|&x| num(x)).collect();
    format!("[{}]", items.join(", "))
}

/// A TOML basic string.
fn toml_str(s: &str) -> String {
    let mut o = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => o.push_str("\\\""),
            '\\' => o.push_str("\\\\"),
            c if c.is_control() => {
                let _ = write!(o, "\\u{:04X}", c as u32);
            }
            c => o.push(c),
        }
    }
    o.push('"');
    o
}

#[cfg(test)]
mod tests {
    use super::*;
    use rho3_t35::frame::rot_oat;

    #[test]
    fn zxz_converts_to_the_same_rotation() {
        for z in [
            [10.0, 20.0, 30.0],
            [-170.0, 95.0, 200.0],
            [0.0, 0.0, 0.0],
            [30.0, 180.0, -45.0],
        ] {
            let oat = zxz_to_oat_deg(z, 1e-14);
            let a = rot_zxz(z[0] * DEG_TO_RAD, z[1] * DEG_TO_RAD, z[2] * DEG_TO_RAD);
            let b = rot_oat(
                oat[0] * DEG_TO_RAD,
                oat[1] * DEG_TO_RAD,
                oat[2] * DEG_TO_RAD,
            );
            for i in 0..3 {
                for j in 0..3 {
                    assert!((a[i][j] - b[i][j]).abs() < 1e-14, "{z:?}: {a:?} vs {b:?}");
                }
            }
        }
        // A pure Rz(nut+obr): O takes it all.
        let oat = zxz_to_oat_deg([10.0, 0.0, 20.0], 1e-14);
        assert!((oat[0] - 30.0).abs() < 1e-12 && oat[1].abs() < 1e-12 && oat[2].abs() < 1e-12);
    }

    #[test]
    fn ttran_round_trip_keeps_every_field() {
        let mut md = crate::piap120();
        md.robot.pm_1 = -1;
        md.robot.axes = 8;
        md.arm.l7 = 90.0;
        md.coupling = Coupling {
            f1: 0.1,
            f2: -0.05,
            f3: 0.02,
            f4: 1.0,
        };
        md.base = Base {
            xyz_mm: [100.0, -200.0, 300.0],
            oat_deg: [10.0, -5.0, 2.5],
        };
        md.tool.xyz_mm = [1.0, 2.0, 250.0];
        md.tool.orientation = ToolOrientation::Oat([0.0, 90.0, 0.0]);
        let t = md.to_ttran();
        assert_eq!(t.RTYP, 35);
        assert_eq!((t.RESERV1_BYTE, t.RESERV2_BYTE), (-1, 8));
        assert_eq!(t.ACHS_LANG.l().L7, 90.0);
        assert_eq!(t.KOPPL_FAKTOR.f().F4, 1.0);
        assert_eq!(t.RK_OFFSET, [100.0, -200.0, 300.0, 10.0, -5.0, 2.5]);
        assert_eq!(t.FLANSCH_KORR, [1.0, 2.0, 250.0, 0.0, 90.0, 0.0]);
        let back = MachineData::from_ttran(&t, &md.robot.name).unwrap();
        assert_eq!(back, md);
    }

    #[test]
    fn from_ttran_names_the_broken_field() {
        let mut t = crate::piap120().to_ttran();
        t.RESERV1_BYTE = 0;
        let e = MachineData::from_ttran(&t, "x").unwrap_err();
        assert_eq!(
            e.to_string(),
            "TTRAN: robot.pm_1: must be +1 or -1 (PM_1), got 0"
        );
        let mut t = crate::piap120().to_ttran();
        t.KOPPL_FAKTOR.vec_mut()[5] = 1.0;
        let e = MachineData::from_ttran(&t, "x").unwrap_err();
        assert_eq!(e.key(), Some("coupling.f6"));
    }

    #[test]
    fn out_of_range_integers_never_wrap_into_valid_ones() {
        let mut md = crate::piap120();
        md.robot.axes = 256 + 6;
        assert_eq!(md.to_ttran().RESERV2_BYTE, 0);
        let mut t35 = T35::default();
        let e = md.install(&mut t35, 1).unwrap_err();
        assert_eq!(e.trans_err(), TransErr::InvalidMachineData);
        assert_eq!(
            e.to_string(),
            "<embedded piap120.toml>: the core rejected the machine data: TRANS_ERR 10: invalid \
             machine data"
        );
        assert_eq!(t35.TRANS_ERR, 10);
        assert_eq!(t35.slot(1).unwrap().RTYP, 0, "slot untouched");
        md.robot.axes = 6;
        md.limits.max_iter = Some(70000);
        assert_eq!(md.limits().max_iter, 0);
        let e = md.install(&mut t35, 1).unwrap_err();
        assert_eq!(e.trans_err(), TransErr::InvalidMachineData);
        assert_eq!(t35.slot(1).unwrap().RTYP, 0, "slot untouched");
        let mut g = TTRAFO_GLOBAL::zeroed();
        assert_eq!(md.init_slot(&mut g).unwrap_err().code(), 10);
        assert_eq!(g.RTYP, 0, "slot untouched");
    }

    #[test]
    fn install_sets_limits_and_to_toml_reads_back() {
        let mut md = crate::piap120();
        md.limits.max_iter = Some(12);
        md.limits.tol_pos_mm = Some(1e-7);
        md.joints = Some(Joints {
            min_deg: [-180.0; 6],
            max_deg: [180.0; 6],
        });
        md.tool.orientation = ToolOrientation::Zxz([10.0, 20.0, 30.0]);
        md.robot.name = "a \"quoted\" name".into();
        md.zero.offset_deg = [0.5, -0.25, 0.0, 1.0, -2.0, 0.125];
        let mut t35 = T35::default();
        md.install(&mut t35, 3).unwrap();
        let v = t35.slot(3).unwrap().VAR.v34();
        assert_eq!((v.MAX_ITER, v.TOL_POS), (12, 1e-7));
        assert_eq!(v.ZERO_OFS[4], -2.0 * DEG_TO_RAD);
        let e = md.install(&mut t35, 11).unwrap_err();
        assert_eq!((e.trans_err(), t35.TRANS_ERR), (TransErr::KinOutOfRange, 8));
        let text = md.to_toml();
        let back = crate::parse_str(&text, "w.toml").unwrap();
        assert_eq!(back, md);
    }
}
