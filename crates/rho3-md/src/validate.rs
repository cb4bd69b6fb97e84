//! The rules on machine-data values (spec §3): finite numbers, non-negative lengths with
//! L2 > 0, `pm_1` ±1, axes 6..20, `rtyp` 35, L8 = 0, and the `[limits]`, `[joints]` and
//! `[zero]` ranges.
//!
//! They are the rules `TRAFO_INIT35` and `set_limits` apply (code 10), stated per key, so that
//! data that passes here is never rejected by the core.

use rho3_t35::consts::{AXANZ_MAX, AXANZ_MIN, MAX_ITER_LIMIT, MAX_ZERO_OFFSET_DEG, RTYP_T35};
use rho3_t35::domain::{ANGLE_MAX_DEG, KOPPL_MAX, POS_MAX_MM};

use crate::error::{Loc, MdError};
use crate::schema::{MachineData, ToolOrientation};
use crate::tree::fmt_num;

struct Check<'a> {
    loc_of: &'a dyn Fn(&str) -> Loc,
    errors: Vec<MdError>,
}

impl Check<'_> {
    fn fail(&mut self, key: &str, rule: &str, got: Option<String>) {
        self.errors.push(MdError::Invalid {
            loc: (self.loc_of)(key),
            key: key.to_string(),
            rule: rule.to_string(),
            got,
        });
    }

    fn num(&mut self, key: &str, x: f64, ok: bool, rule: &str) {
        if !ok {
            self.fail(key, rule, Some(fmt_num(x)));
        }
    }

    fn finite_all(&mut self, key: &str, v: &[f64], rule: &str) {
        for (i, &x) in v.iter().enumerate() {
            self.num(&format!("{key}[{i}]"), x, x.is_finite(), rule);
        }
    }

    /// The core's input domain (`rho3_t35::domain`, code 14 there): a finite |x| above `max`.
    fn within(&mut self, key: &str, x: f64, max: f64, unit: &str) {
        if x.is_finite() && x.abs() > max {
            let unit = if unit.is_empty() {
                String::new()
            } else {
                format!(" {unit}")
            };
            let rule = format!("must be within ±{}{unit} (the input domain)", fmt_num(max));
            self.fail(key, &rule, Some(fmt_num(x)));
        }
    }

    fn within_all(&mut self, key: &str, v: &[f64], max: f64, unit: &str) {
        for (i, &x) in v.iter().enumerate() {
            self.within(&format!("{key}[{i}]"), x, max, unit);
        }
    }
}

/// Every rule broken by `md`, in schema order; `loc_of` gives the location of a key path.
pub(crate) fn validate(md: &MachineData, loc_of: &dyn Fn(&str) -> Loc) -> Vec<MdError> {
    let mut c = Check {
        loc_of,
        errors: Vec::new(),
    };
    let r = &md.robot;
    if r.rtyp != RTYP_T35 as i64 {
        c.fail(
            "robot.rtyp",
            "must be 35 (this is transformation T35)",
            Some(r.rtyp.to_string()),
        );
    }
    if !(AXANZ_MIN as i64..=AXANZ_MAX as i64).contains(&r.axes) {
        c.fail(
            "robot.axes",
            "must be an integer in 6..20 (AXANZ)",
            Some(r.axes.to_string()),
        );
    }
    if r.pm_1 != 1 && r.pm_1 != -1 {
        c.fail(
            "robot.pm_1",
            "must be +1 or -1 (PM_1)",
            Some(r.pm_1.to_string()),
        );
    }

    let l = md.arm.to_array();
    for (i, &x) in l[..7].iter().enumerate() {
        let key = format!("arm.l{}", i + 1);
        c.num(
            &key,
            x,
            x.is_finite() && x >= 0.0,
            "must be a finite length >= 0 mm",
        );
        c.within(&key, x, POS_MAX_MM, "mm");
        if i == 1 && x == 0.0 {
            c.fail(
                &key,
                "must be > 0 mm (the lower arm needs a length)",
                Some(fmt_num(x)),
            );
        }
    }
    if l[3] == 0.0 && l[4] == 0.0 {
        c.fail(
            "arm.l5",
            "must be > 0 when arm.l4 = 0 (the forearm needs a length)",
            Some(fmt_num(l[4])),
        );
    }
    c.num("arm.l8", l[7], l[7] == 0.0, "must be 0 (L8 is unused)");

    for (i, &x) in md.coupling.to_array().iter().enumerate() {
        let key = format!("coupling.f{}", i + 1);
        c.num(&key, x, x.is_finite(), "must be a finite number");
        c.within(&key, x, KOPPL_MAX, "");
    }

    c.finite_all(
        "base.xyz_mm",
        &md.base.xyz_mm,
        "must be a finite offset in mm",
    );
    c.finite_all(
        "base.oat_deg",
        &md.base.oat_deg,
        "must be a finite angle in degrees",
    );
    c.finite_all(
        "tool.xyz_mm",
        &md.tool.xyz_mm,
        "must be a finite offset in mm",
    );
    let (ori_key, ori) = match &md.tool.orientation {
        ToolOrientation::Oat(a) => ("tool.oat_deg", a),
        ToolOrientation::Zxz(a) => ("tool.zxz_deg", a),
    };
    c.finite_all(ori_key, ori, "must be a finite angle in degrees");
    c.within_all("base.xyz_mm", &md.base.xyz_mm, POS_MAX_MM, "mm");
    c.within_all("base.oat_deg", &md.base.oat_deg, ANGLE_MAX_DEG, "degrees");
    c.within_all("tool.xyz_mm", &md.tool.xyz_mm, POS_MAX_MM, "mm");
    c.within_all(ori_key, ori, ANGLE_MAX_DEG, "degrees");

    let lim = &md.limits;
    let tols = [
        ("limits.tol_pos_mm", lim.tol_pos_mm),
        ("limits.eps_wrist", lim.eps_wrist),
        ("limits.eps_axis1_mm", lim.eps_axis1_mm),
        ("limits.eps_axis2_mm", lim.eps_axis2_mm),
        ("limits.eps_stretched", lim.eps_stretched),
        ("limits.eps_folded", lim.eps_folded),
        ("limits.eps_ca", lim.eps_ca),
    ];
    for (key, v) in tols {
        if let Some(x) = v {
            c.num(
                key,
                x,
                x.is_finite() && x > 0.0,
                "must be a finite number > 0",
            );
        }
    }
    if let Some(n) = lim.max_iter {
        if !(1..=MAX_ITER_LIMIT as i64).contains(&n) {
            c.fail(
                "limits.max_iter",
                "must be an integer in 1..200 (MAX_ITER)",
                Some(n.to_string()),
            );
        }
    }

    if let Some(j) = &md.joints {
        c.finite_all(
            "joints.min_deg",
            &j.min_deg,
            "must be a finite angle in degrees",
        );
        c.finite_all(
            "joints.max_deg",
            &j.max_deg,
            "must be a finite angle in degrees",
        );
        for i in 0..6 {
            let (lo, hi) = (j.min_deg[i], j.max_deg[i]);
            if lo.is_finite() && hi.is_finite() && lo > hi {
                c.fail(
                    &format!("joints.max_deg[{i}]"),
                    &format!("must be >= joints.min_deg[{i}] = {}", fmt_num(lo)),
                    Some(fmt_num(hi)),
                );
            }
        }
    }
    for (key, v) in md.dynamics.keys() {
        for (i, &x) in v.iter().flatten().enumerate() {
            c.num(
                &format!("dynamics.{key}[{i}]"),
                x,
                x.is_finite() && x > 0.0,
                "must be a finite limit > 0",
            );
        }
    }
    for (i, &z) in md.zero.offset_deg.iter().enumerate() {
        c.num(
            &format!("zero.offset_deg[{i}]"),
            z,
            z.is_finite() && z.abs() <= MAX_ZERO_OFFSET_DEG,
            "must be a finite angle within +-180 degrees",
        );
    }
    c.errors
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::schema::Joints;

    fn msgs(md: &MachineData) -> Vec<String> {
        validate(md, &|_| Loc::file_only("m"))
            .iter()
            .map(ToString::to_string)
            .collect()
    }

    #[test]
    fn the_default_is_valid_and_each_rule_fires_alone() {
        let good = crate::piap120();
        assert!(msgs(&good).is_empty());

        let mut md = good.clone();
        md.robot.rtyp = 34;
        md.robot.axes = 25;
        md.robot.pm_1 = 2;
        assert_eq!(
            msgs(&md),
            [
                "m: robot.rtyp: must be 35 (this is transformation T35), got 34",
                "m: robot.axes: must be an integer in 6..20 (AXANZ), got 25",
                "m: robot.pm_1: must be +1 or -1 (PM_1), got 2",
            ]
        );

        let mut md = good.clone();
        md.arm.l1 = -1.0;
        md.arm.l2 = 0.0;
        md.arm.l6 = f64::INFINITY;
        md.arm.l8 = 3.0;
        assert_eq!(
            msgs(&md),
            [
                "m: arm.l1: must be a finite length >= 0 mm, got -1",
                "m: arm.l2: must be > 0 mm (the lower arm needs a length), got 0",
                "m: arm.l6: must be a finite length >= 0 mm, got inf",
                "m: arm.l8: must be 0 (L8 is unused), got 3",
            ]
        );

        let mut md = good.clone();
        md.arm.l4 = 0.0;
        md.arm.l5 = 0.0;
        md.coupling.f3 = f64::NAN;
        md.base.oat_deg[2] = f64::NEG_INFINITY;
        assert_eq!(
            msgs(&md),
            [
                "m: arm.l5: must be > 0 when arm.l4 = 0 (the forearm needs a length), got 0",
                "m: coupling.f3: must be a finite number, got nan",
                "m: base.oat_deg[2]: must be a finite angle in degrees, got -inf",
            ]
        );

        let mut md = good.clone();
        md.limits.eps_ca = Some(0.0);
        md.limits.max_iter = Some(0);
        md.joints = Some(Joints {
            min_deg: [-10.0; 6],
            max_deg: [10.0, 10.0, -20.0, 10.0, 10.0, 10.0],
        });
        assert_eq!(
            msgs(&md),
            [
                "m: limits.eps_ca: must be a finite number > 0, got 0",
                "m: limits.max_iter: must be an integer in 1..200 (MAX_ITER), got 0",
                "m: joints.max_deg[2] (A3): must be >= joints.min_deg[2] = -10, got -20",
            ]
        );

        let mut md = good.clone();
        md.zero.offset_deg[1] = f64::NAN;
        md.zero.offset_deg[5] = -200.0;
        assert_eq!(
            msgs(&md),
            [
                "m: zero.offset_deg[1] (A2): must be a finite angle within +-180 degrees, got nan",
                "m: zero.offset_deg[5] (A6): must be a finite angle within +-180 degrees, got -200",
            ]
        );
    }

    #[test]
    fn the_core_domain_is_checked_so_the_core_never_gives_14() {
        let mut md = crate::piap120();
        md.arm.l7 = 1e300;
        md.coupling.f4 = -10.5;
        md.base.xyz_mm[1] = 2e5;
        md.base.oat_deg[0] = 1e18;
        md.tool.xyz_mm[2] = -100000.00000000001;
        assert_eq!(
            msgs(&md),
            [
                "m: arm.l7: must be within ±100000 mm (the input domain), got 1e300",
                "m: coupling.f4: must be within ±10 (the input domain), got -10.5",
                "m: base.xyz_mm[1]: must be within ±100000 mm (the input domain), got 200000",
                "m: base.oat_deg[0]: must be within ±1000000 degrees (the input domain), got 1e18",
                "m: tool.xyz_mm[2]: must be within ±100000 mm (the input domain), got -100000.00000000001",
            ]
        );
        // At the bounds: valid here and in the core.
        let mut md = crate::piap120();
        md.coupling.f1 = 10.0;
        md.base.xyz_mm = [1e5, -1e5, 0.0];
        md.base.oat_deg = [1e6, 0.0, -1e6];
        assert!(msgs(&md).is_empty());
        let mut g = rho3_t35::TTRAFO_GLOBAL::zeroed();
        assert_eq!(g.trafo_init35(&md.to_ttran()), Ok(()));
    }
}
