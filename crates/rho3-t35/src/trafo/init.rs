//! `TRAFO_INIT35` on one slot: the machine data checked and turned into the frames and the
//! case-34 constants; the `[limits]` and `[zero]` offsets machine data may add.

use super::{all_finite, check_initialised};
use crate::consts::*;
use crate::dk::ArmModel;
use crate::error::TransErr;
use crate::frame::Frame;
use crate::ik::Limits;
use crate::layout::*;

impl TTRAFO_GLOBAL {
    /// `TRAFO_INIT35`: validates `tran` and fills this slot from it (matrices, case 34,
    /// default tolerances). On error the slot is left untouched.
    ///
    /// Rules: `RTYP` = 35; `PM_1` (`RESERV1_BYTE`) ±1; `AXANZ` (`RESERV2_BYTE`) 6..20; L1..L7
    /// finite and ≥ 0 with L2 > 0 and L4² + L5² > 0; L8 = 0; F1..F4 finite, F5..F8 = 0;
    /// `RK_OFFSET` and `FLANSCH_KORR` finite (code 10); then the domain of [`crate::domain`]
    /// (code 14).
    pub fn trafo_init35(&mut self, tran: &TTRAN) -> Result<(), TransErr> {
        validate_tran(tran)?;
        crate::domain::check_tran(tran)?;
        let mut s = TTRAFO_GLOBAL::zeroed();
        s.GK_ERLAUBT = tran.GK_ERLAUBT;
        s.AXANZ = tran.RESERV2_BYTE as i16;
        s.ARM = tran.ACHS_LANG;
        s.KOPPL = tran.KOPPL_FAKTOR;
        let off = &tran.RK_OFFSET;
        let oat = [
            off[RK_O] * DEG_TO_RAD,
            off[RK_A] * DEG_TO_RAD,
            off[RK_T] * DEG_TO_RAD,
        ];
        (s.X0, s.Y0, s.Z0) = (off[RK_X], off[RK_Y], off[RK_Z]);
        (s.O10, s.O20, s.O30) = (oat[0], oat[1], oat[2]);
        let sc = s.SICO.sc_mut();
        (sc.SIN1, sc.SIN2, sc.SIN3) = (libm::sin(oat[0]), libm::sin(oat[1]), libm::sin(oat[2]));
        (sc.COS1, sc.COS2, sc.COS3) = (libm::cos(oat[0]), libm::cos(oat[1]), libm::cos(oat[2]));
        (sc.WIN1, sc.WIN2, sc.WIN3) = (oat[0], oat[1], oat[2]);
        let base = Frame::from_xyz_oat([off[RK_X], off[RK_Y], off[RK_Z]], oat);
        s.RKSYS = base.to_homo();
        s.I_RKSYS = base.inverse().to_homo();
        s.RKSYS_VEC = *off;
        s.RKS_SA = libm::sin(oat[1]);
        s.RKS_CA = libm::cos(oat[1]);
        let t = &tran.FLANSCH_KORR;
        let tool = Frame::from_xyz_oat(
            [t[RK_X], t[RK_Y], t[RK_Z]],
            [
                t[RK_O] * DEG_TO_RAD,
                t[RK_A] * DEG_TO_RAD,
                t[RK_T] * DEG_TO_RAD,
            ],
        );
        s.G_MATRIX = tool.to_homo();
        s.IG_MATRIX = tool.inverse().to_homo();
        let arm = ArmModel::of(tran.ACHS_LANG.l());
        let v = s.VAR.v34_mut();
        v.L56 = arm.l56;
        v.L2Q = arm.l2 * arm.l2;
        v.L3Q = arm.l56 * arm.l56;
        v.L2_MAL_2 = 2.0 * arm.l2;
        v.PM_1 = tran.RESERV1_BYTE;
        v.EPS_LHW = DEFAULT_EPS_LHW;
        v.EPS_RELI = DEFAULT_EPS_AUSGESTRECKT;
        v.EPS_EINGEKLAFFT = DEFAULT_EPS_EINGEKLAFFT;
        v.EPS_AUSGESTRECKT = DEFAULT_EPS_AUSGESTRECKT;
        v.TOL_POS = DEFAULT_TOL_POS;
        v.EPS_WRIST = DEFAULT_EPS_WRIST;
        v.EPS_AXIS1 = DEFAULT_EPS_AXIS1;
        v.EPS_AXIS2 = DEFAULT_EPS_AXIS2;
        v.EPS_CA = DEFAULT_EPS_CA;
        v.GAMMA = arm.gamma;
        v.R_WRIST = arm.r_wrist();
        v.MAX_ITER = DEFAULT_MAX_ITER;
        v.IK_ITER = 0;
        s.RTYP = RTYP_T35;
        *self = s;
        Ok(())
    }

    /// The tolerances and bound stored in case 34 of the slot.
    pub fn limits(&self) -> Limits {
        let v = self.VAR.v34();
        Limits {
            tol_pos: v.TOL_POS,
            eps_wrist: v.EPS_WRIST,
            eps_axis1: v.EPS_AXIS1,
            eps_axis2: v.EPS_AXIS2,
            eps_stretched: v.EPS_AUSGESTRECKT,
            eps_folded: v.EPS_EINGEKLAFFT,
            eps_ca: v.EPS_CA,
            max_iter: v.MAX_ITER,
        }
    }

    /// Writes `lim` into case 34 of this initialised slot. Code 10 and the slot untouched
    /// unless [`Limits::validate`] accepts `lim`.
    pub fn set_limits(&mut self, lim: &Limits) -> Result<(), TransErr> {
        check_initialised(self)?;
        lim.validate()?;
        let v = self.VAR.v34_mut();
        v.TOL_POS = lim.tol_pos;
        v.EPS_WRIST = lim.eps_wrist;
        v.EPS_AXIS1 = lim.eps_axis1;
        v.EPS_AXIS2 = lim.eps_axis2;
        v.EPS_AUSGESTRECKT = lim.eps_stretched;
        v.EPS_EINGEKLAFFT = lim.eps_folded;
        v.EPS_CA = lim.eps_ca;
        v.MAX_ITER = lim.max_iter;
        Ok(())
    }

    /// Writes the axis zero offsets `z_deg` (degrees, `[zero] offset_deg`) into case 34 of
    /// this initialised slot, as `ZERO_OFS` in radians. Every offset must be finite and within
    /// ±[`MAX_ZERO_OFFSET_DEG`]; otherwise code 10 and the slot is untouched.
    pub fn set_zero_offsets(&mut self, z_deg: &[f64; 6]) -> Result<(), TransErr> {
        check_initialised(self)?;
        if z_deg
            .iter()
            .any(|z| !(z.is_finite() && z.abs() <= MAX_ZERO_OFFSET_DEG))
        {
            return Err(TransErr::InvalidMachineData);
        }
        self.VAR.v34_mut().ZERO_OFS = core::array::from_fn(|i| z_deg[i] * DEG_TO_RAD);
        Ok(())
    }
}

fn validate_tran(t: &TTRAN) -> Result<(), TransErr> {
    let bad = Err(TransErr::InvalidMachineData);
    if t.RTYP != RTYP_T35 || (t.RESERV1_BYTE != 1 && t.RESERV1_BYTE != -1) {
        return bad;
    }
    if !(AXANZ_MIN..=AXANZ_MAX).contains(&(t.RESERV2_BYTE as i16)) {
        return bad;
    }
    let l = t.ACHS_LANG.vec();
    if !all_finite(l) || l[..7].iter().any(|&x| x < 0.0) || l[7] != 0.0 {
        return bad;
    }
    let al = t.ACHS_LANG.l();
    if al.L2 <= 0.0 || al.L4 * al.L4 + al.L5 * al.L5 <= 0.0 {
        return bad;
    }
    let f = t.KOPPL_FAKTOR.vec();
    if !all_finite(f) || f[4..].iter().any(|&x| x != 0.0) {
        return bad;
    }
    if !all_finite(&t.RK_OFFSET) || !all_finite(&t.FLANSCH_KORR) {
        return bad;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fixtures::ext_tran;

    #[test]
    fn init_derives_the_frames_and_the_case_34_constants() {
        let t = ext_tran(8);
        let mut g = TTRAFO_GLOBAL::zeroed();
        g.trafo_init35(&t).unwrap();
        assert_eq!((g.RTYP, g.AXANZ, g.TRANS_ERR), (RTYP_T35, 8, 0));
        let v = g.VAR.v34();
        assert_eq!(v.PM_1, -1);
        assert_eq!(v.L56, (60.0f64 * 60.0 + 1350.0 * 1350.0).sqrt());
        assert_eq!(
            (v.L2Q, v.L2_MAL_2, v.R_WRIST),
            (1250.0 * 1250.0, 2500.0, 90.0 + 300.0)
        );
        assert_eq!(g.limits(), Limits::default());
        // The base frame and its inverse multiply to the identity.
        let i = Frame::from_homo(&g.RKSYS).mul(&Frame::from_homo(&g.I_RKSYS));
        for r in 0..3 {
            assert!((i.r[r][r] - 1.0).abs() < 1e-15 && i.p[r].abs() < 1e-12);
        }
        assert_eq!(*Frame::from_homo(&g.G_MATRIX).p.first().unwrap(), 10.0);
        assert_eq!(g.RKSYS_VEC, t.RK_OFFSET);
    }

    #[test]
    fn a_rejected_record_leaves_the_slot() {
        let mut g = TTRAFO_GLOBAL::zeroed();
        g.trafo_init35(&ext_tran(6)).unwrap();
        let before = g;
        type Case = (fn(&mut TTRAN), TransErr);
        let cases: [Case; 6] = [
            (|t| t.RTYP = 34, TransErr::InvalidMachineData),
            (|t| t.RESERV1_BYTE = 0, TransErr::InvalidMachineData),
            (|t| t.RESERV2_BYTE = 21, TransErr::InvalidMachineData),
            (
                |t| t.ACHS_LANG.vec_mut()[1] = 0.0,
                TransErr::InvalidMachineData,
            ),
            (
                |t| t.KOPPL_FAKTOR.vec_mut()[5] = 0.5,
                TransErr::InvalidMachineData,
            ),
            (|t| t.RK_OFFSET[0] = 2e5, TransErr::OutOfDomain),
        ];
        for (k, (f, e)) in cases.iter().enumerate() {
            let mut t = ext_tran(6);
            f(&mut t);
            assert_eq!(g.trafo_init35(&t), Err(*e), "case {k}");
            assert_eq!(g.VAR.v34().L56, before.VAR.v34().L56, "case {k}");
            assert_eq!(
                (g.RKSYS_VEC, g.AXANZ, g.RTYP),
                (before.RKSYS_VEC, before.AXANZ, before.RTYP),
                "case {k}"
            );
        }
    }

    #[test]
    fn limits_and_zero_offsets_need_an_initialised_slot_and_valid_values() {
        let mut g = TTRAFO_GLOBAL::zeroed();
        let lim = Limits {
            max_iter: 7,
            ..Limits::default()
        };
        assert_eq!(g.set_limits(&lim), Err(TransErr::NotInitialised));
        assert_eq!(g.set_zero_offsets(&[0.0; 6]), Err(TransErr::NotInitialised));
        g.trafo_init35(&ext_tran(6)).unwrap();
        g.set_limits(&lim).unwrap();
        assert_eq!(g.limits(), lim);
        let bad = Limits {
            eps_ca: 0.0,
            ..Limits::default()
        };
        assert_eq!(g.set_limits(&bad), Err(TransErr::InvalidMachineData));
        assert_eq!(g.limits(), lim, "untouched");
        g.set_zero_offsets(&[0.0, 90.0, 0.0, 0.0, 0.0, -180.0])
            .unwrap();
        assert_eq!(g.VAR.v34().ZERO_OFS[1], 90.0 * DEG_TO_RAD);
        assert_eq!(
            g.set_zero_offsets(&[0.0, 0.0, 180.5, 0.0, 0.0, 0.0]),
            Err(TransErr::InvalidMachineData)
        );
        assert_eq!(g.VAR.v34().ZERO_OFS[1], 90.0 * DEG_TO_RAD, "untouched");
    }
}
