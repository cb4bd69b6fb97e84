//! Random CP moves for the path-speed planner's tests and benchmarks (`cp_vel = "var"`): LINs
//! of 300–1,500 mm on a machine's arm, a third of them through the neighbourhood of a
//! singular set (θ5 = 0, the wrist point near axis 1, the arm near stretched), and CIRCs.
//! Fixed seeds; every case's two ends are reachable from its start axes.

use rho3_md::MachineData;
use rho3_t35::consts::{DEG_TO_RAD, RAD_TO_DEG};
use rho3_t35::cp::pose_rk;
use rho3_t35::frame::{mat_mul, Frame};
use rho3_t35::geom::{norm, rot_axis};
use rho3_t35::reach::measures;
use rho3_t35::{REALFELD, TTRAFO_GLOBAL};

use crate::rng::SplitMix;

/// Where a case's path goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Near {
    /// Anywhere in the workspace.
    Ordinary,
    /// Through the neighbourhood of θ5 = 0.
    Wrist,
    /// With the wrist point passing near axis 1.
    Axis1,
    /// With the arm near stretched.
    Stretched,
}

impl Near {
    /// A short name.
    pub fn name(self) -> &'static str {
        match self {
            Near::Ordinary => "ordinary",
            Near::Wrist => "wrist",
            Near::Axis1 => "axis1",
            Near::Stretched => "stretched",
        }
    }
}

/// One random CP move.
#[derive(Clone, Debug)]
pub struct CpCase {
    /// Its number in the set.
    pub id: usize,
    /// What it passes.
    pub near: Near,
    /// Start axes MK1..MK6 (deg).
    pub start: [f64; 6],
    /// The auxiliary point of a CIRC (mm); `None`: a LIN.
    pub via: Option<[f64; 3]>,
    /// The target pose X, Y, Z (mm), O, A, T (deg).
    pub to: [f64; 6],
    /// Orientation mode (`var` or `constant`).
    pub ori: &'static str,
    /// Path length (mm, the chord of a CIRC).
    pub length_mm: f64,
    /// The closest θ5 (deg) or distance (mm) to the set at the path's middle, for
    /// [`Near::Wrist`], [`Near::Axis1`], [`Near::Stretched`].
    pub nearness: f64,
}

impl CpCase {
    /// The program of this one move at `speed_mm_s`, with `extra` keys on the move.
    pub fn program(&self, profile: &str, speed_mm_s: f64, extra: &str) -> String {
        let a = &self.start;
        let t = &self.to;
        let mut s = format!(
            "[program]\nname = \"case {}\"\nprofile = \"{profile}\"\n[start]\naxes_deg = [{}, {}, {}, {}, {}, {}]\n[[move]]\n",
            self.id, a[0], a[1], a[2], a[3], a[4], a[5]
        );
        match self.via {
            None => s.push_str("type = \"lin\"\n"),
            Some(v) => s.push_str(&format!(
                "type = \"circ\"\nvia = [{}, {}, {}]\n",
                v[0], v[1], v[2]
            )),
        }
        s.push_str(&format!(
            "to = [{}, {}, {}, {}, {}, {}]\nori = \"{}\"\nspeed_mm_s = {speed_mm_s}\n{extra}",
            t[0], t[1], t[2], t[3], t[4], t[5], self.ori
        ));
        s
    }
}

fn realfeld(v: &[f64; 6]) -> REALFELD {
    let mut a = [0.0; 20];
    a[..6].copy_from_slice(v);
    a
}

fn pose(g: &mut TTRAFO_GLOBAL, mk: &REALFELD) -> Option<(Frame, [f64; 6])> {
    let mut rk = [0.0; 20];
    g.vtran(mk, &mut rk).ok()?;
    let f = Frame::from_xyz_oat(
        [rk[0], rk[1], rk[2]],
        [rk[3] * DEG_TO_RAD, rk[4] * DEG_TO_RAD, rk[5] * DEG_TO_RAD],
    );
    Some((f, core::array::from_fn(|i| rk[i])))
}

/// RTRANP35 of `t` from `seed`: the axes and the RK.
fn solve(
    g: &mut TTRAFO_GLOBAL,
    t: &Frame,
    seed: &REALFELD,
    oat: &[f64; 3],
) -> Option<(REALFELD, [f64; 6])> {
    let rk6 = pose_rk(t, oat, g.VAR.v34().EPS_CA).ok()?;
    let mut mk = *seed;
    g.rtran(&realfeld(&rk6), &mut mk).ok()?;
    Some((mk, rk6))
}

fn unit(r: &mut SplitMix) -> [f64; 3] {
    loop {
        let v = [r.uni(-1.0, 1.0), r.uni(-1.0, 1.0), r.uni(-1.0, 1.0)];
        let n = norm(&v);
        if n > 0.1 && n <= 1.0 {
            return [v[0] / n, v[1] / n, v[2] / n];
        }
    }
}

fn axes(r: &mut SplitMix) -> [f64; 6] {
    let mut a5 = r.uni(15.0, 110.0);
    if r.below(2) == 0 {
        a5 = -a5;
    }
    [
        r.uni(-150.0, 150.0),
        r.uni(-35.0, 55.0),
        r.uni(-50.0, 50.0),
        r.uni(-150.0, 150.0),
        a5,
        r.uni(-150.0, 150.0),
    ]
}

/// A move through `mid` (axes): from `mid ∘ Δ(−1)` to `mid ∘ Δ(+1)`, Δ(σ) a rotation by σ·β
/// about `k` and a translation by σ·`half` along `d` (both in the TCP frame when `tool`).
#[allow(clippy::too_many_arguments)]
fn through(
    g: &mut TTRAFO_GLOBAL,
    mid: &REALFELD,
    k: [f64; 3],
    beta: f64,
    d: [f64; 3],
    half: f64,
    tool: bool,
) -> Option<([f64; 6], [f64; 6])> {
    let (tm, rkm) = pose(g, mid)?;
    let at = |s: f64| {
        let rot = rot_axis(&k, s * beta);
        if tool {
            tm.mul(&Frame {
                r: rot,
                p: [s * half * d[0], s * half * d[1], s * half * d[2]],
            })
        } else {
            Frame {
                r: mat_mul(&tm.r, &rot),
                p: [
                    tm.p[0] + s * half * d[0],
                    tm.p[1] + s * half * d[1],
                    tm.p[2] + s * half * d[2],
                ],
            }
        }
    };
    let oat = [rkm[3], rkm[4], rkm[5]];
    let (m1, _) = solve(g, &at(-1.0), mid, &oat)?;
    let (_, rk1) = pose(g, &m1)?;
    let (_, rk2) = solve(g, &at(1.0), &m1, &[rk1[3], rk1[4], rk1[5]])?;
    Some((core::array::from_fn(|i| m1[i]), rk2))
}

/// MK index `i` of `mk` moved (within `lo..hi`, deg) so that `f` reaches `target`, from a
/// scan and a bisection; `None` when the scan finds no crossing.
fn adjust(
    g: &TTRAFO_GLOBAL,
    mk: &mut REALFELD,
    i: usize,
    lo: f64,
    hi: f64,
    target: f64,
    f: impl Fn(&TTRAFO_GLOBAL, &REALFELD) -> f64,
) -> Option<()> {
    let at = |x: f64| {
        let mut m = *mk;
        m[i] = x;
        f(g, &m) - target
    };
    let steps = 400;
    let mut prev = (lo, at(lo));
    for s in 1..=steps {
        let x = lo + (hi - lo) * s as f64 / steps as f64;
        let y = at(x);
        if (y < 0.0) != (prev.1 < 0.0) {
            let (mut a, mut b) = (prev.0, x);
            for _ in 0..80 {
                let m = 0.5 * (a + b);
                if (at(m) < 0.0) == (at(a) < 0.0) {
                    a = m;
                } else {
                    b = m;
                }
            }
            mk[i] = 0.5 * (a + b);
            return Some(());
        }
        prev = (x, y);
    }
    None
}

/// `n` LIN cases (every third through a singular set's neighbourhood, in turn the wrist,
/// axis 1 and the stretched arm) and `n_circ` CIRCs on `md`, from `seed`.
pub fn generate(md: &MachineData, n: usize, n_circ: usize, seed: u64) -> Vec<CpCase> {
    let mut g = TTRAFO_GLOBAL::zeroed();
    md.init_slot(&mut g).expect("valid machine data");
    let mut r = SplitMix(seed);
    let mut out = Vec::new();
    let mut tries = 0;
    while out.len() < n + n_circ && tries < 100 * (n + n_circ) {
        tries += 1;
        let id = out.len();
        let circ = id >= n;
        let near = if circ {
            Near::Ordinary
        } else {
            match id % 6 {
                1 => Near::Wrist,
                3 => Near::Axis1,
                5 => Near::Stretched,
                _ => Near::Ordinary,
            }
        };
        let ori = if r.below(2) == 0 { "var" } else { "constant" };
        let length = r.uni(300.0, 1500.0);
        let mut mid = realfeld(&axes(&mut r));
        let (case, nearness) = match near {
            Near::Ordinary => {
                let start = realfeld(&axes(&mut r));
                let Some((t1, rk1)) = pose(&mut g, &start) else {
                    continue;
                };
                let d = unit(&mut r);
                let k = unit(&mut r);
                let rot = rot_axis(&k, r.uni(0.0, 45.0) * DEG_TO_RAD);
                let mut t2 = Frame {
                    r: mat_mul(&t1.r, &rot),
                    p: [
                        t1.p[0] + length * d[0],
                        t1.p[1] + length * d[1],
                        t1.p[2] + length * d[2],
                    ],
                };
                if circ {
                    t2.p = [
                        t1.p[0] + length * d[0],
                        t1.p[1] + length * d[1],
                        t1.p[2] + length * d[2],
                    ];
                }
                let Some((_, rk2)) = solve(&mut g, &t2, &start, &[rk1[3], rk1[4], rk1[5]]) else {
                    continue;
                };
                let via = if circ {
                    // A bulge of 15–35 % of the chord, sideways.
                    let side = unit(&mut r);
                    let h = r.uni(0.15, 0.35) * length;
                    let c = [
                        0.5 * (t1.p[0] + t2.p[0]) + h * side[0],
                        0.5 * (t1.p[1] + t2.p[1]) + h * side[1],
                        0.5 * (t1.p[2] + t2.p[2]) + h * side[2],
                    ];
                    let vt = Frame { r: t1.r, p: c };
                    if solve(&mut g, &vt, &start, &[rk1[3], rk1[4], rk1[5]]).is_none() {
                        continue;
                    }
                    Some(c)
                } else {
                    None
                };
                (
                    CpCase {
                        id,
                        near,
                        start: core::array::from_fn(|i| start[i]),
                        via,
                        to: rk2,
                        ori,
                        length_mm: length,
                        nearness: 0.0,
                    },
                    0.0,
                )
            }
            Near::Wrist => {
                let tilt = r.log_uni(0.005, 3.0) * if r.below(2) == 0 { 1.0 } else { -1.0 };
                mid[4] = tilt;
                let phi = r.uni(0.0, std::f64::consts::TAU);
                let k = [phi.cos(), phi.sin(), 0.0];
                let beta = r.uni(5.0, 25.0) * DEG_TO_RAD;
                let Some((start, to)) = through(&mut g, &mid, k, beta, k, 0.5 * length, true)
                else {
                    continue;
                };
                (
                    CpCase {
                        id,
                        near,
                        start,
                        via: None,
                        to,
                        ori: "var",
                        length_mm: length,
                        nearness: tilt.abs(),
                    },
                    tilt.abs(),
                )
            }
            Near::Axis1 | Near::Stretched => {
                let target = if near == Near::Axis1 {
                    r.uni(5.0, 60.0)
                } else {
                    r.uni(0.005, 0.05)
                };
                let ok = if near == Near::Axis1 {
                    adjust(&g, &mut mid, 1, -60.0, 80.0, target, |g, m| {
                        measures(g, m).shoulder_mm
                    })
                } else {
                    adjust(&g, &mut mid, 2, -90.0, 90.0, target, |g, m| {
                        measures(g, m).elbow
                    })
                };
                if ok.is_none() {
                    continue;
                }
                let d = unit(&mut r);
                let k = unit(&mut r);
                let beta = r.uni(0.0, 15.0) * DEG_TO_RAD;
                let Some((start, to)) = through(&mut g, &mid, k, beta, d, 0.5 * length, false)
                else {
                    continue;
                };
                let x = if near == Near::Stretched {
                    target.asin() * RAD_TO_DEG
                } else {
                    target
                };
                (
                    CpCase {
                        id,
                        near,
                        start,
                        via: None,
                        to,
                        ori,
                        length_mm: length,
                        nearness: x,
                    },
                    x,
                )
            }
        };
        let _ = nearness;
        out.push(case);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cases_are_reproducible_and_of_every_kind() {
        let md = rho3_md::piap120();
        let a = generate(&md, 12, 2, 11);
        let b = generate(&md, 12, 2, 11);
        assert_eq!(a.len(), 14);
        for (x, y) in a.iter().zip(&b) {
            assert_eq!(x.start, y.start);
            assert_eq!(x.to, y.to);
        }
        for near in [Near::Ordinary, Near::Wrist, Near::Axis1, Near::Stretched] {
            assert!(a.iter().any(|c| c.near == near), "{near:?}");
        }
        assert!(a.iter().any(|c| c.via.is_some()));
        let text = a[1].program("trapezoid", 800.0, "cp_vel = \"var\"\n");
        assert!(
            rho3_motion::parse_program(&text, "case.toml").is_ok(),
            "{text}"
        );
    }
}
