//! `VTRANP35` on one slot: machine axes to the TCP in the RKS, with the coupling, the base
//! and tool frames, the O, A, T branch nearest the old angles and `TRANS_ERR`.

use super::{all_finite, axanz, check_initialised, rad6, record};
use crate::consts::*;
use crate::dk::{dk, Arm};
use crate::error::TransErr;
use crate::frame::{oat_from_rot, Frame};
use crate::kin::coupling::Coupling;
use crate::layout::*;

impl TTRAFO_GLOBAL {
    /// `VTRANP35` on this slot: machine axes `mk` (degrees) to the TCP in the RKS, written to
    /// `rk` (X, Y, Z in mm, O, A, T in degrees, external axes copied).
    ///
    /// The incoming `rk[3..6]` are the old O, A, T. On failure `rk` is left exactly as it
    /// was. Always sets `TRANS_ERR`. Does not count `TRF_CNT`; [`crate::T35::vtranp35`] does.
    pub fn vtran(&mut self, mk: &REALFELD, rk: &mut REALFELD) -> Result<(), TransErr> {
        let r = vtran_inner(self, mk, rk);
        record(self, r)
    }
}

fn vtran_inner(g: &mut TTRAFO_GLOBAL, mk: &REALFELD, rk: &mut REALFELD) -> Result<(), TransErr> {
    check_initialised(g)?;
    let n = axanz(g);
    if !all_finite(&mk[..n]) || !all_finite(&rk[RK_O..=RK_T]) {
        return Err(TransErr::NonFinite);
    }
    crate::domain::check_vtran(g, mk, rk)?;
    let th = Coupling::of(g).couple(&rad6(mk));
    let arm = Arm::from(g.ARM.l());
    let (flange, sc) = dk(&arm, &th);
    let tcp = Frame::from_homo(&g.RKSYS)
        .mul(&flange)
        .mul(&Frame::from_homo(&g.G_MATRIX));
    let old = [
        rk[RK_O] * DEG_TO_RAD,
        rk[RK_A] * DEG_TO_RAD,
        rk[RK_T] * DEG_TO_RAD,
    ];
    let oat =
        oat_from_rot(&tcp.r, old, g.VAR.v34().EPS_CA).ok_or(TransErr::DegenerateOrientation)?;
    let oat_deg = oat.oat.map(|x| x * RAD_TO_DEG);
    crate::domain::check_oat_result(&oat_deg)?;
    let e = g.SINCOS_EXPORT.sc_mut();
    (e.SIN1, e.SIN2, e.SIN3) = (sc.s1, sc.s2, sc.s23);
    (e.COS1, e.COS2, e.COS3) = (sc.c1, sc.c2, sc.c23);
    (e.WIN1, e.WIN2, e.WIN3) = (th[0], th[1], th[1] + th[2]);
    rk[RK_X] = tcp.p[0];
    rk[RK_Y] = tcp.p[1];
    rk[RK_Z] = tcp.p[2];
    rk[RK_O..=RK_T].copy_from_slice(&oat_deg);
    rk[AX_EXT..n].copy_from_slice(&mk[AX_EXT..n]);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fixtures::{ext_tran, PIAP_ARM};

    fn slot(t: &TTRAN) -> TTRAFO_GLOBAL {
        let mut g = TTRAFO_GLOBAL::zeroed();
        g.trafo_init35(t).unwrap();
        g
    }

    fn piap() -> TTRAN {
        let l = PIAP_ARM.to_array();
        TTRAN::t35([l[0], l[1], l[2], l[3], l[4], l[5], l[6]], [0.0; 4], 1, 6)
    }

    #[test]
    fn without_base_and_tool_the_tcp_is_the_direct_kinematics() {
        let mut g = slot(&piap());
        let mut mk: REALFELD = [0.0; 20];
        mk[..6].copy_from_slice(&[10.0, 20.0, -30.0, 40.0, 50.0, 60.0]);
        let mut rk: REALFELD = [0.0; 20];
        assert_eq!(g.vtran(&mk, &mut rk), Ok(()));
        let (f, sc) = dk(&PIAP_ARM, &rad6(&mk));
        assert_eq!(&rk[..3], &f.p[..], "position");
        let oat = oat_from_rot(&f.r, [0.0; 3], DEFAULT_EPS_CA).unwrap().oat;
        for i in 0..3 {
            assert_eq!(rk[RK_O + i], oat[i] * RAD_TO_DEG, "angle {i}");
        }
        assert_eq!(g.TRANS_ERR, 0);
        assert_eq!(g.SINCOS_EXPORT.sc().SIN1, sc.s1);
        assert_eq!(g.SINCOS_EXPORT.sc().WIN2, 20.0 * DEG_TO_RAD);
    }

    #[test]
    fn external_axes_are_copied_and_failures_leave_rk() {
        let mut g = slot(&ext_tran(8));
        let mut mk: REALFELD = [0.0; 20];
        mk[..8].copy_from_slice(&[10.0, 20.0, -30.0, 40.0, 50.0, 60.0, 123.5, -7.25]);
        let mut rk: REALFELD = [0.0; 20];
        rk[8] = 99.0;
        g.vtran(&mk, &mut rk).unwrap();
        assert_eq!(
            (rk[6], rk[7], rk[8]),
            (123.5, -7.25, 99.0),
            "AXANZ 8: axes 7, 8 only"
        );

        let keep = rk;
        mk[2] = f64::NAN;
        assert_eq!(g.vtran(&mk, &mut rk), Err(TransErr::NonFinite));
        assert_eq!((rk, g.TRANS_ERR), (keep, 7));
        mk[2] = 2e6;
        assert_eq!(g.vtran(&mk, &mut rk), Err(TransErr::OutOfDomain));
        assert_eq!((rk, g.TRANS_ERR), (keep, 14));

        let mut empty = TTRAFO_GLOBAL::zeroed();
        assert_eq!(empty.vtran(&mk, &mut rk), Err(TransErr::NotInitialised));
        assert_eq!((rk, empty.TRANS_ERR), (keep, 9));
    }
}
