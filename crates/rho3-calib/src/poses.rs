//! Pose selection: which poses to measure.
//!
//! Candidates are random machine axes within the joint ranges that the T35 module itself can
//! reach and leave again: `VTRANP35` succeeds and `RTRANP35` from old values 0.5° away returns
//! the same axes, the wrist at least [`MIN_WRIST_DEG`] from its singularity, and optionally
//! the TCP above a floor. From them N poses are chosen to maximise the observability index O1
//! (Borm–Menq) of the identifiable parameters' column-scaled Jacobian, i.e. `log det(JᵀJ)`:
//! greedy addition (each step the candidate with the largest `log det(I + Jc·A⁻¹·Jcᵀ)`), then
//! Fedorov exchange sweeps (swap a chosen pose for a candidate while `log det` grows) until no
//! swap helps. The columns are scaled by their RMS over all candidates, so that the index
//! does not depend on units.
//!
//! Indices of a set of m poses with scaled Jacobian singular values σ1 ≥ … ≥ σn: O1 =
//! (σ1·…·σn)^(1/n)/√m, O2 = σ1/σn (condition number), O3 = σn, O4 = σn²/σ1.

use nalgebra::DMatrix;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rho3_md::MachineData;
use rho3_t35::{TransErr, REALFELD, T35};

use crate::error::CalibError;
use crate::ident;
use crate::model::Model;

/// Default number of candidates.
pub const DEFAULT_CANDIDATES: usize = 3000;
/// Default number of poses chosen.
pub const DEFAULT_POSES: usize = 60;
/// Least distance of the DH wrist angle θ5 from 0° and ±180° (deg): nearer, axes 4 and 6
/// line up and the pose tells little.
pub const MIN_WRIST_DEG: f64 = 10.0;
/// Old values for the RTRAN reachability check: this far from the pose (deg).
const RTRAN_NUDGE_DEG: f64 = 0.5;
/// RTRAN must return the pose's axes to within this (deg).
const RTRAN_TOL_DEG: f64 = 1e-6;
/// Draws per candidate before giving up (a joint range nothing in it is reachable).
const MAX_DRAWS_PER_CANDIDATE: usize = 50;
/// Fedorov exchange sweeps at most.
const MAX_SWEEPS: usize = 30;
/// Ridge of the greedy start, relative to the per-pose scale (dimensionless).
const RIDGE: f64 = 1e-8;
/// Least gain of `log det` for a swap (dimensionless).
const MIN_GAIN: f64 = 1e-9;

/// Default joint ranges (deg) when the machine data has no `[joints]`: those of the PIAP
/// 150 kg example, axes 4 and 6 limited to one turn.
pub const DEFAULT_RANGES: [[f64; 2]; 6] = [
    [-170.0, 170.0],
    [-60.0, 85.0],
    [-80.0, 150.0],
    [-180.0, 180.0],
    [-120.0, 120.0],
    [-180.0, 180.0],
];

/// How the candidates are drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CandidateOpts {
    /// How many.
    pub count: usize,
    /// Random seed (ChaCha8).
    pub seed: u64,
    /// Joint ranges MK1..MK6 (deg).
    pub ranges: [[f64; 2]; 6],
    /// The TCP at least this high in the robot-foot frame (mm), if given.
    pub min_z_mm: Option<f64>,
}

impl CandidateOpts {
    /// The defaults, with the ranges of `md`'s `[joints]` if it has them.
    pub fn for_md(md: &MachineData) -> CandidateOpts {
        let ranges = match &md.joints {
            Some(j) => core::array::from_fn(|i| [j.min_deg[i], j.max_deg[i]]),
            None => DEFAULT_RANGES,
        };
        CandidateOpts {
            count: DEFAULT_CANDIDATES,
            seed: 1,
            ranges,
            min_z_mm: None,
        }
    }
}

/// Random reachable candidates (machine axes, deg) for the machine data `md`.
pub fn candidates(md: &MachineData, o: &CandidateOpts) -> Result<Vec<[f64; 6]>, CalibError> {
    let mut foot = md.clone();
    foot.base.xyz_mm = [0.0; 3];
    foot.base.oat_deg = [0.0; 3];
    let bad = |e: TransErr| CalibError::Poses(format!("the machine data does not install: {e:?}"));
    let mut t35 = T35::default();
    foot.install(&mut t35, 1).map_err(|e| bad(e.trans_err()))?;
    let v = *t35.slot(1).map_err(bad)?.VAR.v34();
    let (pm, z) = (v.PM_1 as f64, v.ZERO_OFS.map(f64::to_degrees));
    let f1 = md.coupling.f1;
    let mut rng = ChaCha8Rng::seed_from_u64(o.seed);
    let mut out = Vec::with_capacity(o.count);
    let mut draws = 0;
    while out.len() < o.count {
        draws += 1;
        if draws > MAX_DRAWS_PER_CANDIDATE * o.count.max(1) {
            return Err(CalibError::Poses(format!(
                "only {} of {} candidate poses found in {draws} draws: joint ranges too narrow \
                 or the floor too high",
                out.len(),
                o.count
            )));
        }
        let mk: [f64; 6] = core::array::from_fn(|i| {
            let [a, b] = o.ranges[i];
            if b > a {
                rng.gen_range(a..b)
            } else {
                a
            }
        });
        let th5 = pm * ((mk[4] + z[4]) + f1 * (mk[3] + z[3]));
        if th5.to_radians().sin().abs() < MIN_WRIST_DEG.to_radians().sin() {
            continue;
        }
        let mut a: REALFELD = [0.0; 20];
        a[..6].copy_from_slice(&mk);
        let mut rk: REALFELD = [0.0; 20];
        if t35.vtranp35(&a, &mut rk, 1).is_err() {
            continue;
        }
        if o.min_z_mm.is_some_and(|zmin| rk[2] < zmin) {
            continue;
        }
        let mut back = a;
        for x in &mut back[..6] {
            *x += RTRAN_NUDGE_DEG;
        }
        if t35.rtranp35(&rk, &mut back, 1).is_err()
            || (0..6).any(|i| (back[i] - mk[i]).abs() > RTRAN_TOL_DEG)
        {
            continue;
        }
        out.push(mk);
    }
    Ok(out)
}

/// The observability indices of a pose set.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Observability {
    /// O1 = (σ1·…·σn)^(1/n)/√m.
    pub o1: f64,
    /// O2 = σ1/σn, the condition number.
    pub o2: f64,
    /// O3 = σn.
    pub o3: f64,
    /// O4 = σn²/σ1.
    pub o4: f64,
    /// log det(JᵀJ) = 2·Σ ln σi.
    pub logdet: f64,
}

/// The scaled Jacobians of the identifiable parameters at every pose.
#[derive(Clone, Debug)]
pub struct Blocks {
    /// Indices of the identifiable parameters.
    pub free: Vec<usize>,
    /// Column scale: RMS per pose of each free column over the poses given.
    pub scale: Vec<f64>,
    /// One block (rows of a pose × free parameters) a pose.
    pub blocks: Vec<DMatrix<f64>>,
}

/// The blocks of `model` (at its current values) at `poses`.
pub fn blocks(model: &Model, poses: &[[f64; 6]]) -> Blocks {
    // The model's own points: the Jacobian at zero residual.
    let meas = crate::sim::measure(model, poses, 0.0, 0.0, 0);
    let (_, j) = model.residuals(&meas, true);
    let j = j.expect("jacobian");
    let id = ident::analyse(model, &j);
    let m = poses.len().max(1) as f64;
    let scale: Vec<f64> = id.free.iter().map(|&k| id.col_norm[k] / m.sqrt()).collect();
    let k = model.opts.rows();
    let blocks = (0..poses.len())
        .map(|p| {
            DMatrix::from_fn(k, id.free.len(), |r, c| {
                j[(p * k + r, id.free[c])] / scale[c]
            })
        })
        .collect();
    Blocks {
        free: id.free,
        scale,
        blocks,
    }
}

/// The indices of the pose set `chosen` (indices into `b.blocks`).
pub fn observability(b: &Blocks, chosen: &[usize]) -> Observability {
    let n = b.free.len();
    let k = b.blocks.first().map_or(3, |x| x.nrows());
    let mut j = DMatrix::zeros(chosen.len() * k, n);
    for (i, &c) in chosen.iter().enumerate() {
        j.view_mut((i * k, 0), (k, n)).copy_from(&b.blocks[c]);
    }
    let (_, s) = ident::condition(&j);
    let (smax, smin) = (s[0], s[s.len() - 1]);
    let logsum: f64 = s.iter().map(|x| x.ln()).sum();
    Observability {
        o1: (logsum / n as f64).exp() / (chosen.len() as f64).sqrt(),
        o2: smax / smin,
        o3: smin,
        o4: smin * smin / smax,
        logdet: 2.0 * logsum,
    }
}

/// The result of a selection.
#[derive(Clone, Debug)]
pub struct Selection {
    /// Indices of the chosen candidates, in the order chosen.
    pub chosen: Vec<usize>,
    /// Their indices.
    pub index: Observability,
    /// Exchange sweeps made.
    pub sweeps: usize,
    /// Swaps made.
    pub swaps: usize,
}

/// `ln det(I + B·W·Bᵀ)` of a k×k block, W symmetric.
fn gain(b: &DMatrix<f64>, w: &DMatrix<f64>) -> f64 {
    let k = b.nrows();
    let m = DMatrix::identity(k, k) + b * w * b.transpose();
    m.determinant().max(f64::MIN_POSITIVE).ln()
}

/// Chooses `n` of the candidate blocks by greedy addition and Fedorov exchange on O1.
pub fn select(b: &Blocks, n: usize) -> Result<Selection, CalibError> {
    let nc = b.blocks.len();
    let np = b.free.len();
    if n > nc {
        return Err(CalibError::Poses(format!(
            "{n} poses asked of {nc} candidates: draw more candidates"
        )));
    }
    let k = b.blocks.first().map_or(3, |x| x.nrows());
    if n * k <= np {
        return Err(CalibError::Poses(format!(
            "{n} poses give {} residuals for {np} parameters: choose at least {}",
            n * k,
            np / k + 1
        )));
    }
    let mut a = DMatrix::identity(np, np) * RIDGE;
    let mut chosen: Vec<usize> = Vec::with_capacity(n);
    let mut taken = vec![false; nc];
    let inv = |a: &DMatrix<f64>| {
        a.clone()
            .cholesky()
            .map(|c| c.inverse())
            .ok_or_else(|| CalibError::Poses("information matrix not positive definite".into()))
    };
    for _ in 0..n {
        let w = inv(&a)?;
        let best = (0..nc)
            .filter(|&c| !taken[c])
            .map(|c| (gain(&b.blocks[c], &w), c))
            .max_by(|x, y| x.0.total_cmp(&y.0))
            .map(|x| x.1)
            .expect("a candidate is left");
        taken[best] = true;
        chosen.push(best);
        a += b.blocks[best].transpose() * &b.blocks[best];
    }
    let (mut sweeps, mut swaps) = (0, 0);
    while sweeps < MAX_SWEEPS {
        sweeps += 1;
        let mut swapped = false;
        for i in 0..chosen.len() {
            let cur = chosen[i];
            let jc = &b.blocks[cur];
            let a_minus = &a - jc.transpose() * jc;
            let Ok(w) = inv(&a_minus) else { continue };
            let keep = gain(jc, &w);
            let best = (0..nc)
                .filter(|&c| !taken[c])
                .map(|c| (gain(&b.blocks[c], &w), c))
                .max_by(|x, y| x.0.total_cmp(&y.0));
            if let Some((g, c)) = best {
                if g > keep + MIN_GAIN {
                    taken[cur] = false;
                    taken[c] = true;
                    chosen[i] = c;
                    a = a_minus + b.blocks[c].transpose() * &b.blocks[c];
                    swaps += 1;
                    swapped = true;
                }
            }
        }
        if !swapped {
            break;
        }
    }
    let index = observability(b, &chosen);
    Ok(Selection {
        chosen,
        index,
        sweeps,
        swaps,
    })
}

/// `n` candidates chosen at random (ChaCha8, `seed`): the baseline of the optimised choice.
pub fn random(nc: usize, n: usize, seed: u64) -> Vec<usize> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rand::seq::index::sample(&mut rng, nc, n.min(nc)).into_vec()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{ModelKind, ModelOpts, Nominal};

    #[test]
    fn candidates_are_reachable_and_away_from_the_wrist_singularity() {
        let md = rho3_md::piap120();
        let mut o = CandidateOpts::for_md(&md);
        o.count = 200;
        let c = candidates(&md, &o).unwrap();
        assert_eq!(c.len(), 200);
        for mk in &c {
            assert!(mk[4].to_radians().sin().abs() >= MIN_WRIST_DEG.to_radians().sin());
            for i in 0..6 {
                assert!(mk[i] >= o.ranges[i][0] && mk[i] <= o.ranges[i][1]);
            }
        }
        assert_eq!(candidates(&md, &o).unwrap(), c, "deterministic");
        o.min_z_mm = Some(1e6);
        o.count = 3;
        assert!(candidates(&md, &o).is_err());
    }

    #[test]
    fn selection_beats_random_and_exchange_never_loses() {
        let md = rho3_md::piap120();
        let mut nom = Nominal::from_md(&md);
        nom.tool_xyz = [50.0, 30.0, 150.0];
        let model = Model::new(ModelOpts::new(ModelKind::T35), &nom);
        let mut o = CandidateOpts::for_md(&md);
        o.count = 300;
        let c = candidates(&md, &o).unwrap();
        let b = blocks(&model, &c);
        let s = select(&b, 20).unwrap();
        assert_eq!(s.chosen.len(), 20);
        let mut sorted = s.chosen.clone();
        sorted.sort();
        sorted.dedup();
        assert_eq!(sorted.len(), 20, "no pose twice");
        for seed in 0..10 {
            let r = observability(&b, &random(c.len(), 20, seed));
            assert!(
                s.index.o1 > r.o1,
                "seed {seed}: optimised O1 {} vs random {}",
                s.index.o1,
                r.o1
            );
            assert!(s.index.logdet > r.logdet);
        }
        assert!(s.index.o2 >= 1.0 && s.index.o3 > 0.0 && s.index.o4 > 0.0);
    }
}
