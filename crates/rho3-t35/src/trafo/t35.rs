//! The whole module state as the Pascal unit has it, the ten slots behind `KIN` 1..10 with the
//! global `TRANS_ERR` and `TRF_CNT`: the Pascal-named entry points and the one way to reach a
//! slot ([`T35::slot`], [`T35::slot_mut`]).

use crate::error::{TransErr, TRANS_OK};
use crate::ik;
use crate::layout::*;

/// The seed's 16-bit call counter step: `TRF_CNT := TRF_CNT + 1`, wrapping from 32767 to
/// −32768 as the unchecked Pascal increment does.
pub const fn trf_cnt_next(c: i16) -> i16 {
    c.wrapping_add(1)
}

/// The index into `FTRAFO_GLOBAL` of a Pascal KIN (1..10), or code 8.
pub fn kin_index(kin: i8) -> Result<usize, TransErr> {
    if kin >= 1 && kin as usize <= MAX_KIN {
        Ok(kin as usize - 1)
    } else {
        Err(TransErr::KinOutOfRange)
    }
}

/// The whole module state as the Pascal unit has it: `TRAFO_GLOBAL`, `TRANS_ERR`, `TRF_CNT`.
///
/// The safe Rust API is reentrant: each `T35` value is independent. The Pascal-named
/// methods take a `KIN` and set the global `TRANS_ERR`; everything else is a method of the
/// slot ([`TTRAFO_GLOBAL`]), reached by [`T35::slot`] or [`T35::slot_mut`].
#[derive(Clone, Debug)]
#[allow(non_snake_case)]
pub struct T35 {
    /// The ten kinematics slots, KIN 1..10 at index 0..9 (reach one with [`T35::slot`]).
    pub TRAFO_GLOBAL: FTRAFO_GLOBAL,
    /// The global `TRANS_ERR` of the last call.
    pub TRANS_ERR: i16,
    /// The VTRAN call counter.
    pub TRF_CNT: i16,
}

impl Default for T35 {
    fn default() -> Self {
        T35 {
            TRAFO_GLOBAL: [TTRAFO_GLOBAL::zeroed(); MAX_KIN],
            TRANS_ERR: TRANS_OK,
            TRF_CNT: 0,
        }
    }
}

impl T35 {
    fn finish<T>(&mut self, r: Result<T, TransErr>) -> Result<T, TransErr> {
        self.TRANS_ERR = match &r {
            Ok(_) => TRANS_OK,
            Err(e) => e.code(),
        };
        r
    }

    /// The slot of `kin` (1..10), or code 8. Sets no `TRANS_ERR`.
    pub fn slot(&self, kin: i8) -> Result<&TTRAFO_GLOBAL, TransErr> {
        kin_index(kin).map(|k| &self.TRAFO_GLOBAL[k])
    }

    /// The slot of `kin` (1..10) for writing, or code 8. Sets no `TRANS_ERR`.
    pub fn slot_mut(&mut self, kin: i8) -> Result<&mut TTRAFO_GLOBAL, TransErr> {
        kin_index(kin).map(|k| &mut self.TRAFO_GLOBAL[k])
    }

    /// `VTRANP35(MK, RK, KIN)` ([`TTRAFO_GLOBAL::vtran`]); counts `TRF_CNT` on every call,
    /// as the seed's first statement.
    pub fn vtranp35(&mut self, mk: &REALFELD, rk: &mut REALFELD, kin: i8) -> Result<(), TransErr> {
        self.TRF_CNT = trf_cnt_next(self.TRF_CNT);
        let r = self.slot_mut(kin).and_then(|g| g.vtran(mk, rk));
        self.finish(r)
    }

    /// `RTRANP35(RK, MK, KIN)` ([`TTRAFO_GLOBAL::rtran`]); returns the outer iterations used.
    pub fn rtranp35(&mut self, rk: &REALFELD, mk: &mut REALFELD, kin: i8) -> Result<i16, TransErr> {
        let r = self.slot_mut(kin).and_then(|g| g.rtran(rk, mk));
        self.finish(r)
    }

    /// Every solution of `rk` ([`TTRAFO_GLOBAL::rtran_all`]).
    pub fn rtranp35_all(
        &mut self,
        rk: &REALFELD,
        mk_old: &REALFELD,
        out: &mut [REALFELD],
        cfg: &mut [ik::Config],
        kin: i8,
    ) -> Result<usize, TransErr> {
        let r = self
            .slot_mut(kin)
            .and_then(|g| g.rtran_all(rk, mk_old, out, cfg));
        self.finish(r)
    }

    /// Every solution with the free machine axes of each
    /// ([`TTRAFO_GLOBAL::rtran_all_free`]).
    pub fn rtranp35_all_free(
        &mut self,
        rk: &REALFELD,
        mk_old: &REALFELD,
        out: &mut [REALFELD],
        cfg: &mut [ik::Config],
        free: &mut [u8],
        kin: i8,
    ) -> Result<usize, TransErr> {
        let r = self
            .slot_mut(kin)
            .and_then(|g| g.rtran_all_free(rk, mk_old, out, cfg, free));
        self.finish(r)
    }

    /// RTRAN in one configuration ([`TTRAFO_GLOBAL::rtran_cfg`]).
    pub fn rtranp35_cfg(
        &mut self,
        rk: &REALFELD,
        mk: &mut REALFELD,
        want: ik::Config,
        with_index: bool,
        kin: i8,
    ) -> Result<(), TransErr> {
        let r = self
            .slot_mut(kin)
            .and_then(|g| g.rtran_cfg(rk, mk, want, with_index));
        self.finish(r)
    }

    /// `TRAFO_INIT35(TRAN, KIN)` ([`TTRAFO_GLOBAL::trafo_init35`]).
    pub fn trafo_init35(&mut self, tran: &TTRAN, kin: i8) -> Result<(), TransErr> {
        let r = self.slot_mut(kin).and_then(|g| g.trafo_init35(tran));
        self.finish(r)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fixtures::ext_tran;

    #[test]
    fn kin_maps_to_its_slot_and_outside_1_to_10_is_code_8() {
        assert_eq!(kin_index(1), Ok(0));
        assert_eq!(kin_index(10), Ok(9));
        for kin in [0, 11, -1, i8::MIN, i8::MAX] {
            assert_eq!(kin_index(kin), Err(TransErr::KinOutOfRange), "kin {kin}");
        }
        let mut t = T35::default();
        t.trafo_init35(&ext_tran(7), 3).unwrap();
        assert_eq!(t.slot(3).unwrap().AXANZ, 7);
        assert_eq!(t.TRAFO_GLOBAL[2].AXANZ, 7);
        assert_eq!(t.slot(2).unwrap().RTYP, 0);
        assert_eq!(t.slot(11).err(), Some(TransErr::KinOutOfRange));
        t.slot_mut(3).unwrap().TRANS_ERR = 5;
        assert_eq!(t.TRAFO_GLOBAL[2].TRANS_ERR, 5);
    }

    #[test]
    fn the_pascal_entry_points_set_the_global_code_and_count_vtran() {
        let mut t = T35::default();
        let (mk, mut rk) = ([0.0; 20], [0.0; 20]);
        assert_eq!(t.vtranp35(&mk, &mut rk, 2), Err(TransErr::NotInitialised));
        assert_eq!(
            (t.TRANS_ERR, t.TRF_CNT, t.TRAFO_GLOBAL[1].TRANS_ERR),
            (9, 1, 9)
        );
        assert_eq!(t.vtranp35(&mk, &mut rk, 0), Err(TransErr::KinOutOfRange));
        assert_eq!(
            (t.TRANS_ERR, t.TRF_CNT),
            (8, 2),
            "counted before the KIN check"
        );
        t.trafo_init35(&ext_tran(6), 2).unwrap();
        assert_eq!(t.TRANS_ERR, 0);
        t.vtranp35(&mk, &mut rk, 2).unwrap();
        let mut back = mk;
        assert!(t.rtranp35(&rk, &mut back, 2).is_ok());
        assert_eq!((t.TRANS_ERR, t.TRF_CNT), (0, 3), "RTRAN does not count");
        t.TRF_CNT = i16::MAX;
        t.vtranp35(&mk, &mut rk, 2).unwrap();
        assert_eq!(t.TRF_CNT, i16::MIN, "wraps as the 16-bit Pascal counter");
    }
}
