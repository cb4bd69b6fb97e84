//! The axis coupling of the slot: measuring-system values MK1..6 to the DH joint variables
//! θ1..θ6 and back (spec §2), with the sign `PM_1`, the coupling factors F1..F4 and the zero
//! offsets of case 34.

use crate::frame::unwrap_near;
use crate::layout::TTRAFO_GLOBAL;

/// Sign, coupling factors and zero offsets of the slot, for the coupling in both directions.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Coupling {
    pub(crate) pm: f64,
    pub(crate) f1: f64,
    pub(crate) f2: f64,
    pub(crate) f3: f64,
    pub(crate) f4: f64,
    /// Zero offsets z1..z6 (rad), `ZERO_OFS` of case 34.
    pub(crate) z: [f64; 6],
}

impl Coupling {
    pub(crate) fn of(g: &TTRAFO_GLOBAL) -> Coupling {
        let f = g.KOPPL.f();
        let v = g.VAR.v34();
        Coupling {
            pm: v.PM_1 as f64,
            f1: f.F1,
            f2: f.F2,
            f3: f.F3,
            f4: f.F4,
            z: v.ZERO_OFS,
        }
    }

    /// Measuring-system values MK1..6 (rad) to DH joint variables G1..G6 (rad): the zero
    /// offsets are added to MK first (`MK_i + z_i` in place of `MK_i`), then the coupling.
    pub(crate) fn couple(&self, mk: &[f64; 6]) -> [f64; 6] {
        let pm = self.pm;
        let m: [f64; 6] = core::array::from_fn(|i| mk[i] + self.z[i]);
        [
            pm * m[0],
            pm * m[1],
            pm * (m[2] + self.f4 * m[1]),
            pm * m[3],
            pm * (m[4] + self.f1 * m[3]),
            pm * (m[5] + self.f2 * m[3] + self.f3 * m[4]),
        ]
    }

    /// The skeleton's `ENTKOPPLUNG`: G1..G6 (rad, unwrapped) to MK1..6 (rad), with the
    /// coupled MK3, MK5, MK6 brought near their old values, then the zero offsets removed.
    ///
    /// Deviation: MK6 is formed after MK5 has been unwrapped. The skeleton forms it before,
    /// which moves G6 by F3·360° whenever MK5 wraps.
    pub(crate) fn decouple(&self, g: &[f64; 6], mk_old: &[f64; 6]) -> [f64; 6] {
        let (pm, z) = (self.pm, &self.z);
        let mk1 = pm * g[0];
        let mk2 = pm * g[1];
        let mk3 = unwrap_near(pm * g[2] - self.f4 * mk2, mk_old[2] + z[2]);
        let mk4 = pm * g[3];
        let mk5 = unwrap_near(pm * g[4] - self.f1 * mk4, mk_old[4] + z[4]);
        let mk6 = unwrap_near(pm * g[5] - self.f2 * mk4 - self.f3 * mk5, mk_old[5] + z[5]);
        [
            mk1 - z[0],
            mk2 - z[1],
            mk3 - z[2],
            mk4 - z[3],
            mk5 - z[4],
            mk6 - z[5],
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn coupling(pm: f64, f: [f64; 4], z: [f64; 6]) -> Coupling {
        Coupling {
            pm,
            f1: f[0],
            f2: f[1],
            f3: f[2],
            f4: f[3],
            z,
        }
    }

    #[test]
    fn couple_follows_the_spec_formulas() {
        let c = coupling(
            -1.0,
            [0.1, -0.05, 0.02, 1.0],
            [0.01, -0.02, 0.03, 0.0, 0.05, -0.06],
        );
        let mk = [0.3, -0.4, 0.9, 1.2, 0.7, -0.5];
        let m: [f64; 6] = core::array::from_fn(|i| mk[i] + c.z[i]);
        let g = c.couple(&mk);
        let want = [
            -m[0],
            -m[1],
            -(m[2] + 1.0 * m[1]),
            -m[3],
            -(m[4] + 0.1 * m[3]),
            -(m[5] - 0.05 * m[3] + 0.02 * m[4]),
        ];
        for i in 0..6 {
            assert_eq!(g[i], want[i], "G{}", i + 1);
        }
    }

    #[test]
    fn decouple_inverts_couple_near_the_old_values() {
        let c = coupling(
            1.0,
            [0.1, -0.05, 0.02, 1.0],
            [0.01, -0.02, 0.03, 0.0, 0.05, -0.06],
        );
        for mk in [
            [0.3, -0.4, 0.9, 1.2, 0.7, -0.5],
            [-3.0, 1.0, -2.5, 3.1, -3.1, 3.0],
            [10.0, -1.0, 7.0, -9.0, 8.0, 12.0],
        ] {
            let back = c.decouple(&c.couple(&mk), &mk);
            for i in 0..6 {
                assert!(
                    (back[i] - mk[i]).abs() < 1e-12,
                    "{mk:?} axis {}: {}",
                    i + 1,
                    back[i]
                );
            }
        }
    }

    #[test]
    fn decouple_unwraps_mk5_before_forming_mk6() {
        // θ5 a full turn away: MK5 comes back near its old value, and MK6 (formed from the
        // unwrapped MK5, the documented deviation from the skeleton) is not moved by F3·360°.
        let c = coupling(1.0, [0.1, 0.0, 0.3, 0.0], [0.0; 6]);
        let mk = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6];
        let mut g = c.couple(&mk);
        g[4] += core::f64::consts::TAU;
        let back = c.decouple(&g, &mk);
        for i in 0..6 {
            assert!(
                (back[i] - mk[i]).abs() < 1e-12,
                "axis {}: {} vs {}",
                i + 1,
                back[i],
                mk[i]
            );
        }
    }
}
