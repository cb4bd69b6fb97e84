//! The truth of a result, judged independently of the core: a plain product of the
//! Denavit–Hartenberg matrices of spec §2 with the base and tool frames built from the
//! `TTRAN` values, and the checks every soak call, fuzz input and property case must pass.
//!
//! - A failing call (code ≠ 0) leaves its output bit-identical.
//! - A successful VTRAN writes finite values whose pose is the DH product's within
//!   [`TRUE_TOL_MM`] and [`TRUE_TOL_ROT`] (widened by the rounding of the angles themselves,
//!   [`Model::tolerance`]), O/A/T within ±180° of the old ones, external axes copied.
//! - A successful RTRAN writes finite axes whose DH product is the target pose within the
//!   same tolerances, each within ±180° of its old value, external axes copied.

use rho3_t35::{REALFELD, TTRAN};

/// Largest TCP position error a success may have (mm): the IK stops at 1e-9 mm; this leaves
/// room for the rounding of the two forward products at multi-turn angles up to 1e6°.
pub const TRUE_TOL_MM: f64 = 1e-8;
/// Largest orientation error a success may have (largest |ΔR| entry, ≈ rad): twice the
/// singular-wrist threshold 1e-10 and rounding.
pub const TRUE_TOL_ROT: f64 = 1e-9;
/// Slack on the ±180° unwrapping rule (degrees): rounding at 1e6° is 1.2e-10°.
pub const UNWRAP_SLACK_DEG: f64 = 1e-6;

type M3 = [[f64; 3]; 3];

fn mul(a: &M3, b: &M3) -> M3 {
    let mut m = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            m[i][j] = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    m
}

fn rz(t: f64) -> M3 {
    let (s, c) = t.sin_cos();
    [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
}
fn ry(t: f64) -> M3 {
    let (s, c) = t.sin_cos();
    [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]
}
fn rx(t: f64) -> M3 {
    let (s, c) = t.sin_cos();
    [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]]
}

/// `Rz(O)·Ry(A)·Rx(T)` of angles in degrees, from elementary rotations.
pub fn rot_oat_deg(o: f64, a: f64, t: f64) -> M3 {
    let d = std::f64::consts::PI / 180.0;
    mul(&mul(&rz(o * d), &ry(a * d)), &rx(t * d))
}

/// A rigid frame (rotation, origin in mm).
#[derive(Clone, Copy, Debug)]
struct Fr(M3, [f64; 3]);

impl Fr {
    fn then(&self, o: &Fr) -> Fr {
        let r = mul(&self.0, &o.0);
        let mut p = self.1;
        for (i, pi) in p.iter_mut().enumerate() {
            *pi += (0..3).map(|k| self.0[i][k] * o.1[k]).sum::<f64>();
        }
        Fr(r, p)
    }
    fn of_pose(v: &[f64]) -> Fr {
        Fr(rot_oat_deg(v[3], v[4], v[5]), [v[0], v[1], v[2]])
    }
}

/// The kinematic model of one `TTRAN`, evaluated the slow, obvious way.
#[derive(Clone, Copy, Debug)]
pub struct Model {
    l: [f64; 7],
    f: [f64; 4],
    pm: f64,
    axes: usize,
    base: Fr,
    tool: Fr,
    /// Axis zero offsets (degrees), added to MK before the coupling.
    zero: [f64; 6],
}

/// What is wrong with a call, for the failure message.
pub type Verdict = Result<(), String>;

impl Model {
    /// From the record `TRAFO_INIT35` was given.
    pub fn new(t: &TTRAN) -> Model {
        let mut l = [0.0; 7];
        l.copy_from_slice(&t.ACHS_LANG.vec()[..7]);
        let mut f = [0.0; 4];
        f.copy_from_slice(&t.KOPPL_FAKTOR.vec()[..4]);
        Model {
            l,
            f,
            pm: t.RESERV1_BYTE as f64,
            axes: t.RESERV2_BYTE.clamp(6, 20) as usize,
            base: Fr::of_pose(&t.RK_OFFSET),
            tool: Fr::of_pose(&t.FLANSCH_KORR),
            zero: [0.0; 6],
        }
    }

    /// With the axis zero offsets `deg` of the machine data's `[zero]` (degrees).
    pub fn with_zero(self, deg: [f64; 6]) -> Model {
        Model { zero: deg, ..self }
    }

    /// The tolerance (mm, orientation) of a success at axes `mk` (degrees): [`TRUE_TOL_MM`]
    /// and [`TRUE_TOL_ROT`], plus what the doubles of the angles cannot resolve. A joint
    /// value θ (rad) carries a rounding of up to 2·2⁻⁵³·|θ| (degrees to radians, then the
    /// DH offset) in each of the two products, and every radian of it moves the TCP by at
    /// most the arm's lever (the sum of all lengths and the tool offset): 1e6° on every axis
    /// adds about 7e-8 mm.
    pub fn tolerance(&self, mk: &[f64]) -> (f64, f64) {
        let d = std::f64::consts::PI / 180.0;
        let th = self.joints(mk);
        let s: f64 = th.iter().map(|t| 4.0 * f64::EPSILON * (t * d).abs()).sum();
        let tool = self.tool.1.iter().map(|x| x * x).sum::<f64>().sqrt();
        let lever = self.l.iter().sum::<f64>() + self.l[5] + tool;
        (TRUE_TOL_MM + lever * s, TRUE_TOL_ROT + s)
    }

    fn joints(&self, mk: &[f64]) -> [f64; 6] {
        let (pm, f) = (self.pm, self.f);
        let mk: [f64; 6] = std::array::from_fn(|i| mk[i] + self.zero[i]);
        [
            pm * mk[0],
            pm * mk[1],
            pm * (mk[2] + f[3] * mk[1]),
            pm * mk[3],
            pm * (mk[4] + f[0] * mk[3]),
            pm * (mk[5] + f[1] * mk[3] + f[2] * mk[4]),
        ]
    }

    /// The number of axes the slot moves.
    pub fn axes(&self) -> usize {
        self.axes
    }

    /// The TCP (rotation, mm) of machine axes MK1..6 (degrees): coupling, the six DH
    /// matrices `Rz(θ+θ0)·Tz(d)·Tx(a)·Rx(α)`, base and tool.
    pub fn tcp(&self, mk: &[f64]) -> (M3, [f64; 3]) {
        let d = std::f64::consts::PI / 180.0;
        let th = self.joints(mk);
        let l = self.l;
        let h = std::f64::consts::FRAC_PI_2;
        let dh = [
            (h, l[0], l[2], h),
            (h, 0.0, l[1], 0.0),
            (0.0, 0.0, l[3], h),
            (h, l[4], l[5], h),
            (0.0, 0.0, -l[5], -h),
            (0.0, l[6], 0.0, 0.0),
        ];
        let mut fr = self.base;
        for (i, (t0, di, ai, al)) in dh.iter().enumerate() {
            let rot = mul(&rz(th[i] * d + t0), &rx(*al));
            let (s, c) = (th[i] * d + t0).sin_cos();
            fr = fr.then(&Fr(rot, [ai * c, ai * s, *di]));
        }
        let fr = fr.then(&self.tool);
        (fr.0, fr.1)
    }

    /// Position (mm) and orientation (largest |ΔR| entry) errors of `pose` (X..T) against
    /// the TCP of `mk`.
    pub fn errors(&self, mk: &[f64], pose: &[f64]) -> (f64, f64) {
        let (r, p) = self.tcp(mk);
        let rp = rot_oat_deg(pose[3], pose[4], pose[5]);
        let ep = (0..3).map(|i| (p[i] - pose[i]).powi(2)).sum::<f64>().sqrt();
        let mut er: f64 = 0.0;
        for i in 0..3 {
            for j in 0..3 {
                er = er.max((r[i][j] - rp[i][j]).abs());
            }
        }
        (ep, er)
    }

    /// Checks a VTRAN call: inputs `mk`, `rk_in` (old O, A, T), output `rk_out`, code.
    pub fn check_vtran(
        &self,
        mk: &REALFELD,
        rk_in: &REALFELD,
        rk_out: &REALFELD,
        code: i16,
    ) -> Verdict {
        if code != 0 {
            return untouched(rk_in, rk_out);
        }
        let n = self.axes;
        finite(&rk_out[..n])?;
        let (ep, er) = self.errors(&mk[..6], &rk_out[..6]);
        within(ep, er, self.tolerance(&mk[..6]))?;
        for i in 3..6 {
            unwrapped(rk_out[i], rk_in[i], i)?;
        }
        copied(&mk[6..n], &rk_out[6..n])
    }

    /// Checks an RTRAN call: inputs `rk`, `mk_in` (old axes), output `mk_out`, code.
    pub fn check_rtran(
        &self,
        rk: &REALFELD,
        mk_in: &REALFELD,
        mk_out: &REALFELD,
        code: i16,
    ) -> Verdict {
        if code != 0 {
            return untouched(mk_in, mk_out);
        }
        let n = self.axes;
        finite(&mk_out[..n])?;
        let (ep, er) = self.errors(&mk_out[..6], &rk[..6]);
        within(ep, er, self.tolerance(&mk_out[..6]))?;
        for i in 0..6 {
            unwrapped(mk_out[i], mk_in[i], i)?;
        }
        copied(&rk[6..n], &mk_out[6..n])
    }
}

fn untouched(a: &REALFELD, b: &REALFELD) -> Verdict {
    match (0..20).find(|&i| a[i].to_bits() != b[i].to_bits()) {
        None => Ok(()),
        Some(i) => Err(format!(
            "failure wrote the output: [{i}] {:e} -> {:e}",
            a[i], b[i]
        )),
    }
}

fn finite(v: &[f64]) -> Verdict {
    match v.iter().position(|x| !x.is_finite()) {
        None => Ok(()),
        Some(i) => Err(format!("success with a non-finite output [{i}] = {}", v[i])),
    }
}

fn within(ep: f64, er: f64, (tp, tr): (f64, f64)) -> Verdict {
    if ep <= tp && er <= tr {
        Ok(())
    } else {
        Err(format!(
            "success that is not true: TCP off by {ep:.3e} mm (tolerance {tp:.3e}), \
             orientation by {er:.3e} ({tr:.3e})"
        ))
    }
}

fn unwrapped(x: f64, old: f64, i: usize) -> Verdict {
    if (x - old).abs() <= 180.0 + UNWRAP_SLACK_DEG {
        Ok(())
    } else {
        Err(format!(
            "[{i}] = {x} is more than 180° from its old value {old}"
        ))
    }
}

fn copied(from: &[f64], to: &[f64]) -> Verdict {
    match from
        .iter()
        .zip(to)
        .position(|(a, b)| a.to_bits() != b.to_bits())
    {
        None => Ok(()),
        Some(i) => Err(format!("external axis {} not copied", i + 7)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rho3_t35::T35;

    #[test]
    fn the_model_agrees_with_the_core_and_catches_lies() {
        let md =
            rho3_md::parse_str(include_str!("../../../fixtures/md/piap_ext.toml"), "ext").unwrap();
        let tran = md.to_ttran();
        let m = Model::new(&tran);
        let mut t = T35::default();
        md.install(&mut t, 1).unwrap();
        let mut mk: REALFELD = [0.0; 20];
        mk[..8].copy_from_slice(&[10.0, 20.0, -30.0, 40.0, 50.0, 60.0, 7.0, -8.0]);
        let rk_in: REALFELD = [0.0; 20];
        let mut rk = rk_in;
        t.vtranp35(&mk, &mut rk, 1).unwrap();
        assert_eq!(m.check_vtran(&mk, &rk_in, &rk, 0), Ok(()));
        let mut lie = rk;
        lie[0] += 1e-7;
        assert!(m
            .check_vtran(&mk, &rk_in, &lie, 0)
            .unwrap_err()
            .contains("not true"));
        // A failure must leave the output as it was.
        assert_eq!(m.check_vtran(&mk, &rk_in, &rk_in, 9), Ok(()));
        assert!(m.check_vtran(&mk, &rk_in, &rk, 9).is_err());
        // RTRAN back, old values near.
        let mut old = mk;
        old[0] += 0.3;
        let mut back = old;
        t.rtranp35(&rk, &mut back, 1).unwrap();
        assert_eq!(m.check_rtran(&rk, &old, &back, 0), Ok(()));
        back[5] += 360.0;
        assert!(m
            .check_rtran(&rk, &old, &back, 0)
            .unwrap_err()
            .contains("180"));
    }
}
