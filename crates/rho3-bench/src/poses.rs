//! The peers benchmark's pose set: random joint vectors in the machine's ranges, their TCP
//! poses by the core's `VTRANP35`, and old values near the solution.
//!
//! "Old values near the solution" means every old axis within ±[`OLD_MAX_DEG`] (±0.01 rad)
//! of the true joint, uniformly: what a controller passes when it calls `RTRANP35` once per
//! interpolation cycle with the previous cycle's axes (±0.57° is 190 °/s at a 3 ms cycle, the
//! fast end of a CP motion). The VTRAN inputs are the true joints, with old O, A, T within the
//! same ±0.573° of the pose's angles.
//!
//! Poses are selected by geometry alone, never by any implementation's success: joints in
//! [`MK_RANGES_DEG`], |axis 5| ≥ [`WRIST_MIN_DEG`] (away from the wrist singularity).
//!
//! ## File format (little endian; read by `bench/c/peers.h`)
//! | bytes | what |
//! |---|---|
//! | 8 | magic `RHO3PSE1` |
//! | 8 | u64 number of poses N |
//! | 248 | the `TTRAN` record every harness passes to `TRAFO_INIT35` (KDL reads the chain from it) |
//! | N × 21 × 8 | per pose, f64: true joints MK1..6 (°), target RK1..6 (mm, °), old MK1..6 (°), old O, A, T for VTRAN (°) |

use std::io::{self, Read, Write};

use rho3_md::MachineData;
use rho3_t35::{REALFELD, T35, TTRAN};
use zerocopy::{FromBytes, IntoBytes};

use crate::rng::SplitMix;

/// Magic of a pose file.
pub const POSES_MAGIC: &[u8; 8] = b"RHO3PSE1";
/// The seed of the pinned set (`bench/peers.sh` passes no other).
pub const SEED: u64 = 0x7435_0000_0000_0010;
/// Old values lie within ± this of the solution, per axis (degrees; 0.01 rad).
pub const OLD_MAX_DEG: f64 = 0.573;
/// Joint ranges of axes 1..6 the set is drawn from (degrees): the core's working ranges.
pub const MK_RANGES_DEG: [(f64, f64); 6] = rho3_t35::fixtures::WORKING_RANGES_DEG;
/// Smallest |axis 5| of the set (degrees): away from the wrist singularity θ5 = 0.
pub const WRIST_MIN_DEG: f64 = 3.0;
/// f64 values per pose record.
pub const RECORD_F64: usize = 21;

/// One pose of the set.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// The true joints MK1..6 (degrees).
    pub mk: [f64; 6],
    /// Their TCP: X, Y, Z (mm), O, A, T (degrees).
    pub rk: [f64; 6],
    /// The old axes passed to RTRAN (degrees).
    pub old_mk: [f64; 6],
    /// The old O, A, T passed to VTRAN (degrees).
    pub old_oat: [f64; 3],
}

/// The machine data and the poses.
#[derive(Clone, Debug)]
pub struct PoseSet {
    /// The record for `TRAFO_INIT35`.
    pub tran: TTRAN,
    /// The poses.
    pub poses: Vec<Pose>,
}

/// `n` poses of the machine data `md` from `seed`.
///
/// # Panics
/// If `md` cannot be installed (it was validated when parsed, so only on a bug).
pub fn generate(md: &MachineData, n: usize, seed: u64) -> PoseSet {
    let mut t35 = T35::default();
    md.install(&mut t35, 1).expect("machine data installs");
    let mut rng = SplitMix(seed);
    let mut poses = Vec::with_capacity(n);
    while poses.len() < n {
        let mut mk = [0.0; 6];
        for (m, (a, b)) in mk.iter_mut().zip(MK_RANGES_DEG) {
            *m = rng.uni(a, b);
        }
        let mut old_mk = [0.0; 6];
        for (o, m) in old_mk.iter_mut().zip(mk) {
            *o = m + rng.uni(-OLD_MAX_DEG, OLD_MAX_DEG);
        }
        let mut old_oat = [0.0; 3];
        for o in old_oat.iter_mut() {
            *o = rng.uni(-OLD_MAX_DEG, OLD_MAX_DEG);
        }
        if mk[4].abs() < WRIST_MIN_DEG {
            continue;
        }
        let mut mkf: REALFELD = [0.0; 20];
        mkf[..6].copy_from_slice(&mk);
        let mut rk: REALFELD = [0.0; 20];
        if t35.vtranp35(&mkf, &mut rk, 1).is_err() {
            continue;
        }
        let mut pose_rk = [0.0; 6];
        pose_rk.copy_from_slice(&rk[..6]);
        for (o, r) in old_oat.iter_mut().zip(&pose_rk[3..]) {
            *o += r;
        }
        poses.push(Pose {
            mk,
            rk: pose_rk,
            old_mk,
            old_oat,
        });
    }
    PoseSet {
        tran: md.to_ttran(),
        poses,
    }
}

impl PoseSet {
    /// Writes the file format above.
    pub fn write_to(&self, w: &mut impl Write) -> io::Result<()> {
        w.write_all(POSES_MAGIC)?;
        w.write_all(&(self.poses.len() as u64).to_le_bytes())?;
        w.write_all(self.tran.as_bytes())?;
        for p in &self.poses {
            for x in p.mk.iter().chain(&p.rk).chain(&p.old_mk).chain(&p.old_oat) {
                w.write_all(&x.to_le_bytes())?;
            }
        }
        Ok(())
    }

    /// Reads the file format above.
    pub fn read_from(r: &mut impl Read) -> io::Result<PoseSet> {
        let bad = |m: &str| io::Error::new(io::ErrorKind::InvalidData, m.to_string());
        let mut magic = [0u8; 8];
        r.read_exact(&mut magic)?;
        if &magic != POSES_MAGIC {
            return Err(bad("not a pose file (magic)"));
        }
        let mut n = [0u8; 8];
        r.read_exact(&mut n)?;
        let n = usize::try_from(u64::from_le_bytes(n)).map_err(|_| bad("pose count"))?;
        let mut tb = [0u8; core::mem::size_of::<TTRAN>()];
        r.read_exact(&mut tb)?;
        let tran = TTRAN::read_from_bytes(&tb).map_err(|_| bad("TTRAN"))?;
        let mut poses = Vec::with_capacity(n.min(1 << 24));
        let mut rec = [0u8; RECORD_F64 * 8];
        for _ in 0..n {
            r.read_exact(&mut rec)?;
            let v: Vec<f64> = rec
                .chunks_exact(8)
                .map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes")))
                .collect();
            let arr = |a: usize| -> [f64; 6] { v[a..a + 6].try_into().expect("6") };
            poses.push(Pose {
                mk: arr(0),
                rk: arr(6),
                old_mk: arr(12),
                old_oat: [v[18], v[19], v[20]],
            });
        }
        Ok(PoseSet { tran, poses })
    }
}

#[cfg(test)]
#[allow(clippy::needless_range_loop)]
mod tests {
    use super::*;

    #[test]
    fn pinned_by_the_seed_and_within_the_stated_bounds() {
        let md = rho3_md::piap120();
        let a = generate(&md, 500, SEED);
        let b = generate(&md, 500, SEED);
        assert_eq!(a.poses, b.poses);
        assert_ne!(generate(&md, 500, SEED + 1).poses, a.poses);
        for p in &a.poses {
            assert!(p.mk[4].abs() >= WRIST_MIN_DEG);
            for i in 0..6 {
                let (lo, hi) = MK_RANGES_DEG[i];
                assert!((lo..hi).contains(&p.mk[i]));
                assert!((p.old_mk[i] - p.mk[i]).abs() <= OLD_MAX_DEG);
            }
            for i in 0..3 {
                assert!((p.old_oat[i] - p.rk[3 + i]).abs() <= OLD_MAX_DEG);
            }
        }
    }

    #[test]
    fn file_round_trip_and_refusals() {
        let set = generate(&rho3_md::piap120(), 3, 1);
        let mut bytes = Vec::new();
        set.write_to(&mut bytes).unwrap();
        assert_eq!(bytes.len(), 16 + 248 + 3 * RECORD_F64 * 8);
        let back = PoseSet::read_from(&mut bytes.as_slice()).unwrap();
        assert_eq!(back.poses, set.poses);
        assert_eq!(back.tran.as_bytes(), set.tran.as_bytes());
        assert!(PoseSet::read_from(&mut &bytes[..bytes.len() - 1]).is_err());
        bytes[0] = b'X';
        assert!(PoseSet::read_from(&mut bytes.as_slice()).is_err());
    }
}
