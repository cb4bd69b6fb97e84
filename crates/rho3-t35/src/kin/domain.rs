//! The input domain of every entry point: what `VTRANP35`, `RTRANP35` and `TRAFO_INIT35`
//! accept, and code 14 ([`TransErr::OutOfDomain`]) for any finite value beyond it.
//!
//! Why a domain: a finite but absurd input used to pass as a success. An old axis value of
//! 1e18° cannot be unwrapped onto to 1e-9° (the spacing of doubles there is 128°), so RTRAN
//! returned code 0 with an axis that did not solve the pose. Inside the bounds below every
//! result the core reports as a success is a true answer to the documented tolerances.
//!
//! | what | bound | why |
//! |---|---|---|
//! | angles (MK1..6, RK O/A/T, old values, base and tool O/A/T, and every coupled joint value) | \|x\| ≤ [`ANGLE_MAX_DEG`] = 1e6° | ulp(1e6°) ≈ 1.2e-10°: unwrapping and the result keep 1e-9° |
//! | positions and lengths (RK X/Y/Z, L1..L7, base and tool X/Y/Z) | \|x\| ≤ [`POS_MAX_MM`] = 1e5 mm | ulp(1e5 mm) ≈ 1.5e-11 mm: the IK's 1e-9 mm stays resolvable after the frame products |
//! | coupling factors F1..F4 | \|F\| ≤ [`KOPPL_MAX`] = 10 | gear couplings are ratios near 1; beyond 10 the coupled joints leave the angle bound within a few turns |
//! | external axes (MK/RK 7..AXANZ) | finite | copied bit for bit, never computed with |
//!
//! Results obey the same angle bound ([`check_result`], [`check_oat_result`]): unwrapped
//! near old values close to ±1e6° they could pass it by up to 180°, and the next call would
//! refuse them; the call answers 14 instead. Every success can be fed back.
//!
//! Non-finite values are not this module's business: they keep code 7 (VTRAN, RTRAN) and
//! code 10 (TRAFO_INIT35), checked before the domain. The checks are plain comparisons in a
//! fixed order, which the Pascal reference (`DOMAENE_*` in `pascal_ref/t35.pas`) repeats.

use crate::consts::*;
use crate::error::TransErr;
use crate::layout::*;

/// Largest |angle| any entry point accepts, in and out of the coupling (degrees).
///
/// ulp(1e6°) = 1.16e-10°, so multi-turn values up to ±2777 turns keep the 1e-9° precision.
pub const ANGLE_MAX_DEG: f64 = 1e6;
/// Largest |position| or length any entry point accepts (mm): 100 m.
pub const POS_MAX_MM: f64 = 1e5;
/// Largest |coupling factor| `TRAFO_INIT35` accepts (dimensionless).
pub const KOPPL_MAX: f64 = 10.0;

/// `true` when |x| ≤ `max`. NaN compares false, but callers have refused non-finite values
/// before (codes 7 and 10).
#[inline]
fn within(x: f64, max: f64) -> bool {
    libm::fabs(x) <= max
}

#[inline]
fn all_within(v: &[f64], max: f64) -> bool {
    v.iter().all(|&x| within(x, max))
}

/// The coupled joint values of MK1..6 (degrees), as `Coupling::couple` forms them in radians.
/// Bounding these bounds what the kinematics unwraps.
fn coupled_within(g: &TTRAFO_GLOBAL, mk: &[f64]) -> bool {
    let f = g.KOPPL.f();
    // PM_1 is ±1: it does not change a magnitude.
    within(mk[AX3] + f.F4 * mk[AX2], ANGLE_MAX_DEG)
        && within(mk[AX5] + f.F1 * mk[AX4], ANGLE_MAX_DEG)
        && within(mk[AX6] + f.F2 * mk[AX4] + f.F3 * mk[AX5], ANGLE_MAX_DEG)
}

fn ok_or_14(ok: bool) -> Result<(), TransErr> {
    if ok {
        Ok(())
    } else {
        Err(TransErr::OutOfDomain)
    }
}

/// VTRAN: the axes MK1..6 and their coupled values, and the old O, A, T in `rk`.
pub fn check_vtran(g: &TTRAFO_GLOBAL, mk: &REALFELD, rk: &REALFELD) -> Result<(), TransErr> {
    ok_or_14(
        all_within(&mk[AX1..AX_EXT], ANGLE_MAX_DEG)
            && coupled_within(g, mk)
            && all_within(&rk[RK_O..=RK_T], ANGLE_MAX_DEG),
    )
}

/// RTRAN: the target X, Y, Z and O, A, T in `rk`, the old axes MK1..6 and their coupled
/// values.
pub fn check_rtran(g: &TTRAFO_GLOBAL, rk: &REALFELD, mk: &REALFELD) -> Result<(), TransErr> {
    ok_or_14(
        all_within(&rk[RK_X..=RK_Z], POS_MAX_MM)
            && all_within(&rk[RK_O..=RK_T], ANGLE_MAX_DEG)
            && all_within(&mk[AX1..AX_EXT], ANGLE_MAX_DEG)
            && coupled_within(g, mk),
    )
}

/// RTRAN's result MK1..6 (degrees), before it is written: unwrapped to within ±180° of old
/// values at the domain's edge, it can leave the domain, and then VTRAN would refuse it. So
/// RTRAN refuses it first (code 14, `mk` untouched): every success lies in the domain.
pub fn check_result(g: &TTRAFO_GLOBAL, mk: &[f64; AX_EXT]) -> Result<(), TransErr> {
    ok_or_14(all_within(mk, ANGLE_MAX_DEG) && coupled_within(g, mk))
}

/// VTRAN's result O, A, T (degrees), before it is written: the same reason as
/// [`check_result`], for old O, A, T near ±1e6°.
pub fn check_oat_result(oat: &[f64; 3]) -> Result<(), TransErr> {
    ok_or_14(all_within(oat, ANGLE_MAX_DEG))
}

/// TRAFO_INIT35: the arm lengths L1..L7, the coupling factors F1..F4, the base `RK_OFFSET`
/// and the tool `FLANSCH_KORR`.
pub fn check_tran(t: &TTRAN) -> Result<(), TransErr> {
    let pose_within = |v: &[f64; 6]| {
        all_within(&v[RK_X..=RK_Z], POS_MAX_MM) && all_within(&v[RK_O..=RK_T], ANGLE_MAX_DEG)
    };
    ok_or_14(
        all_within(&t.ACHS_LANG.vec()[..7], POS_MAX_MM)
            && all_within(&t.KOPPL_FAKTOR.vec()[..4], KOPPL_MAX)
            && pose_within(&t.RK_OFFSET)
            && pose_within(&t.FLANSCH_KORR),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn slot(f: [f64; 4]) -> TTRAFO_GLOBAL {
        let t = TTRAN::t35([0.0, 1150.0, 350.0, 41.0, 1200.0, 120.0, 0.0], f, 1, 6);
        let mut g = TTRAFO_GLOBAL::zeroed();
        g.trafo_init35(&t).unwrap();
        g
    }

    #[test]
    fn bounds_are_inclusive_and_the_next_double_is_out() {
        let g = slot([0.0; 4]);
        let mut mk = [0.0; 20];
        let rk = [0.0; 20];
        for i in 0..6 {
            mk[i] = ANGLE_MAX_DEG;
            assert_eq!(check_vtran(&g, &mk, &rk), Ok(()), "axis {i} at the bound");
            mk[i] = -f64::from_bits(ANGLE_MAX_DEG.to_bits() + 1);
            assert_eq!(check_vtran(&g, &mk, &rk), Err(TransErr::OutOfDomain));
            assert_eq!(check_rtran(&g, &rk, &mk), Err(TransErr::OutOfDomain));
            mk[i] = 0.0;
        }
        let mut rk = [0.0; 20];
        for i in 0..6 {
            let max = if i < 3 { POS_MAX_MM } else { ANGLE_MAX_DEG };
            rk[i] = -max;
            assert_eq!(check_rtran(&g, &rk, &mk), Ok(()), "rk {i} at the bound");
            rk[i] = f64::from_bits(max.to_bits() + 1);
            assert_eq!(check_rtran(&g, &rk, &mk), Err(TransErr::OutOfDomain));
            // VTRAN reads only the old O, A, T from rk.
            assert_eq!(check_vtran(&g, &mk, &rk).is_err(), i >= 3, "rk {i}");
            rk[i] = 0.0;
        }
        // External axes are only copied: any finite value.
        mk[AX_EXT] = 1e300;
        rk[AX_EXT] = -1e300;
        assert_eq!(check_vtran(&g, &mk, &rk), Ok(()));
        assert_eq!(check_rtran(&g, &rk, &mk), Ok(()));
    }

    #[test]
    fn coupled_joint_values_are_bounded_too() {
        let g = slot([0.0, 0.0, 0.0, 2.0]);
        let mut mk = [0.0; 20];
        mk[AX2] = 4e5;
        mk[AX3] = 1.5e5; // G3 = MK3 + 2·MK2 = 9.5e5°: in
        assert_eq!(check_vtran(&g, &mk, &[0.0; 20]), Ok(()));
        mk[AX3] = 2.5e5; // 1.05e6°: out, though every MK is in
        assert_eq!(check_vtran(&g, &mk, &[0.0; 20]), Err(TransErr::OutOfDomain));
        assert_eq!(check_rtran(&g, &[0.0; 20], &mk), Err(TransErr::OutOfDomain));
    }

    #[test]
    fn results_at_the_edge_are_refused_and_leave_the_output() {
        let g = slot([0.0, 0.0, 0.0, 1.0]);
        assert_eq!(check_result(&g, &[0.0, 0.0, 0.0, 0.0, 0.0, 1e6]), Ok(()));
        assert_eq!(
            check_result(&g, &[0.0, 0.0, 0.0, 0.0, 0.0, 1e6 + 100.0]),
            Err(TransErr::OutOfDomain)
        );
        // coupled: G3 = MK3 + MK2
        assert_eq!(
            check_result(&g, &[0.0, 6e5, 6e5, 0.0, 0.0, 0.0]),
            Err(TransErr::OutOfDomain)
        );
        assert_eq!(check_oat_result(&[-1e6, 0.0, 1e6]), Ok(()));
        assert_eq!(
            check_oat_result(&[0.0, -1e6 - 0.1, 0.0]),
            Err(TransErr::OutOfDomain)
        );
        // Through RTRAN: old axis 6 at +1e6°, the pose's own solution 5° above it mod 360
        // (the nearest one: every other axis is exact).
        let mut t35 = crate::T35::default();
        let t = TTRAN::t35(
            [0.0, 1150.0, 350.0, 41.0, 1200.0, 120.0, 0.0],
            [0.0; 4],
            1,
            6,
        );
        t35.trafo_init35(&t, 1).unwrap();
        let mut mk = [0.0; 20];
        mk[..6].copy_from_slice(&[10.0, 20.0, -30.0, 40.0, 50.0, 1e6 + 5.0 - 360.0 * 2778.0]);
        let mut rk = [0.0; 20];
        t35.vtranp35(&mk, &mut rk, 1).unwrap();
        let mut old = mk;
        old[AX6] = 1e6;
        let keep = old;
        assert_eq!(t35.rtranp35(&rk, &mut old, 1), Err(TransErr::OutOfDomain));
        assert_eq!(old, keep);
        old[AX6] = 1e6 - 190.0; // unwrapped near it the solution lies at 1e6 − 355°: inside
        assert!(t35.rtranp35(&rk, &mut old, 1).is_ok());
        assert!(old[AX6] <= ANGLE_MAX_DEG, "{}", old[AX6]);
    }

    #[test]
    fn machine_data_bounds() {
        let good = TTRAN::t35(
            [0.0, 1150.0, 350.0, 41.0, 1200.0, 120.0, 0.0],
            [0.0; 4],
            1,
            6,
        );
        assert_eq!(check_tran(&good), Ok(()));
        let cases: [fn(&mut TTRAN); 6] = [
            |t| t.ACHS_LANG.vec_mut()[1] = 1.000_000_1e5,
            |t| t.ACHS_LANG.vec_mut()[6] = 1e300,
            |t| t.KOPPL_FAKTOR.vec_mut()[3] = -10.5,
            |t| t.RK_OFFSET[RK_Z] = -2e5,
            |t| t.RK_OFFSET[RK_T] = 1.5e6,
            |t| t.FLANSCH_KORR[RK_O] = -1e7,
        ];
        for (k, f) in cases.iter().enumerate() {
            let mut t = good;
            f(&mut t);
            assert_eq!(check_tran(&t), Err(TransErr::OutOfDomain), "case {k}");
        }
        let mut t = good;
        t.KOPPL_FAKTOR.vec_mut()[0] = KOPPL_MAX;
        t.RK_OFFSET[RK_X] = POS_MAX_MM;
        t.FLANSCH_KORR[RK_A] = -ANGLE_MAX_DEG;
        assert_eq!(check_tran(&t), Ok(()));
    }
}
