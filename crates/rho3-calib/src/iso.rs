//! Accuracy in the terms of ISO 9283 ("Manipulating industrial robots — Performance criteria
//! and related test methods"): pose accuracy AP and pose repeatability RP of positions.
//!
//! A commanded pose is visited n ≥ 1 times; its attained positions are measured.
//! - `AP = |x̄ − x_c|`: the distance of the barycentre `x̄` of the attained positions from the
//!   commanded one `x_c` (ISO 9283 §7.2.1, AP_P).
//! - `RP = l̄ + 3·S_l`, `l_j = |x_j − x̄|`, `S_l` their standard deviation with n − 1
//!   (§7.2.2); only for poses measured at least twice.
//!
//! Here a commanded pose is a row's axes `mk1..mk6` (rows with the same axes are visits of
//! the same pose), and the commanded position is what a model says the controller commands:
//! the nominal machine data, the calibrated T35 data, the complete model. After compensation
//! the controller is commanded the compensated target, so it drives to axes `q'` near `mk`
//! that were not measured; the attained position there is estimated from the measurement at
//! `mk` plus the complete model's motion from `mk` to `q'` (a fraction of a mm, whose model
//! error is negligible): `x̄ + C(q') − C(mk)`, against the original target.

use nalgebra::Vector3;

use crate::meas::Measurement;

/// The visits of each commanded pose: row indices grouped by identical axes, in file order of
/// their first row.
pub fn poses(meas: &[Measurement]) -> Vec<Vec<usize>> {
    let mut groups: Vec<Vec<usize>> = Vec::new();
    for (i, m) in meas.iter().enumerate() {
        match groups.iter_mut().find(|g| meas[g[0]].mk == m.mk) {
            Some(g) => g.push(i),
            None => groups.push(vec![i]),
        }
    }
    groups
}

/// The barycentre of a pose's attained positions.
pub fn barycentre(meas: &[Measurement], visits: &[usize]) -> Vector3<f64> {
    visits.iter().map(|&i| meas[i].p).sum::<Vector3<f64>>() / visits.len().max(1) as f64
}

/// AP of every pose (mm): `commanded(first row of the pose)` against the barycentre.
pub fn ap(
    meas: &[Measurement],
    poses: &[Vec<usize>],
    commanded: &mut dyn FnMut(&Measurement) -> Option<Vector3<f64>>,
) -> Vec<f64> {
    poses
        .iter()
        .filter_map(|g| commanded(&meas[g[0]]).map(|c| (barycentre(meas, g) - c).norm()))
        .collect()
}

/// RP of every pose visited at least twice (mm).
pub fn rp(meas: &[Measurement], poses: &[Vec<usize>]) -> Vec<f64> {
    poses
        .iter()
        .filter(|g| g.len() >= 2)
        .map(|g| {
            let b = barycentre(meas, g);
            let l: Vec<f64> = g.iter().map(|&i| (meas[i].p - b).norm()).collect();
            let n = l.len() as f64;
            let mean = l.iter().sum::<f64>() / n;
            let s = (l.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
            mean + 3.0 * s
        })
        .collect()
}

/// Mean and maximum of per-pose values (mm); 0 for none.
pub fn mean_max(v: &[f64]) -> (f64, f64) {
    if v.is_empty() {
        return (0.0, 0.0);
    }
    (
        v.iter().sum::<f64>() / v.len() as f64,
        v.iter().cloned().fold(0.0, f64::max),
    )
}

/// The accuracy before calibration, with the T35 data, with the complete model, and after
/// compensation, in ISO 9283's terms (this module).
#[derive(Clone, Debug, PartialEq)]
pub struct Accuracy {
    /// The measurements' name.
    pub set: String,
    /// Commanded poses (rows with the same axes are one pose).
    pub poses: usize,
    /// Rows.
    pub rows: usize,
    /// (state, AP of every pose in mm).
    pub ap: Vec<(String, Vec<f64>)>,
    /// RP of every pose visited at least twice (mm).
    pub rp: Vec<f64>,
    /// Poses the compensation refused (out of reach).
    pub refused: usize,
}

#[cfg(test)]
mod tests {
    use super::*;

    fn m(id: &str, mk0: f64, p: [f64; 3]) -> Measurement {
        Measurement {
            id: id.into(),
            line: 0,
            mk: [mk0, 0.0, 0.0, 0.0, 0.0, 0.0],
            p: Vector3::from(p),
            r: None,
        }
    }

    #[test]
    fn ap_and_rp_follow_iso_9283() {
        // Pose A visited three times around (1, 0, 0), pose B once.
        let meas = vec![
            m("a1", 1.0, [1.0, 0.0, 0.0]),
            m("b1", 2.0, [5.0, 5.0, 5.0]),
            m("a2", 1.0, [1.2, 0.0, 0.0]),
            m("a3", 1.0, [1.1, 0.3, 0.0]),
        ];
        let g = poses(&meas);
        assert_eq!(g, vec![vec![0, 2, 3], vec![1]]);
        let ap = ap(&meas, &g, &mut |x| {
            Some(if x.mk[0] == 1.0 {
                Vector3::zeros()
            } else {
                Vector3::new(5.0, 5.0, 4.0)
            })
        });
        // Barycentre of A: (1.1, 0.1, 0); B: one visit, 1 mm off.
        assert!(
            (ap[0] - (1.1f64.powi(2) + 0.01).sqrt()).abs() < 1e-12,
            "{ap:?}"
        );
        assert!((ap[1] - 1.0).abs() < 1e-12);
        let rp = rp(&meas, &g);
        assert_eq!(rp.len(), 1, "B has one visit: no RP");
        let b = Vector3::new(1.1, 0.1, 0.0);
        let l: Vec<f64> = [[1.0, 0.0, 0.0], [1.2, 0.0, 0.0], [1.1, 0.3, 0.0]]
            .iter()
            .map(|p| (Vector3::from(*p) - b).norm())
            .collect();
        let mean = l.iter().sum::<f64>() / 3.0;
        let s = (l.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / 2.0).sqrt();
        assert!((rp[0] - (mean + 3.0 * s)).abs() < 1e-12);
        assert_eq!(mean_max(&[1.0, 3.0]), (2.0, 3.0));
    }
}
