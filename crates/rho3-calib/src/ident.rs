//! Identifiability: which parameters the measurements can tell apart.
//!
//! The Jacobian's columns are scaled to unit length (so millimetres and degrees compare), then
//! taken in the model's order of preference ([`crate::model`]: registration, tool, robot). A
//! column is kept when its part orthogonal to the columns kept before it is longer than
//! [`RANK_TOL`] (the last diagonal element of the QR decomposition of the kept columns plus
//! it); otherwise the parameter is fixed at its nominal value, and the reason names the kept
//! parameters whose combination has the same effect. This is QR without pivoting in a chosen
//! order, so that of `L1` and `reg.z` it is `L1` that is fixed, not the registration. A
//! column-pivoted QR of all columns (nalgebra's `ColPivQR`) cross-checks the rank, and the SVD
//! of the kept columns gives the condition number.

use nalgebra::DMatrix;

use crate::model::Model;

/// Rank tolerance on a unit column's distance from the span of the columns kept before it
/// (dimensionless, the sine of the angle). The analytic Jacobian makes exact redundancies
/// 1e-14 or less; the weakest real parameter of a poor pose set stays above 1e-5.
pub const RANK_TOL: f64 = 1e-8;

/// A column shorter than this times the longest is no effect at all (dimensionless).
pub const ZERO_COL: f64 = 1e-12;

/// A fixed parameter and why.
#[derive(Clone, Debug, PartialEq)]
pub struct Fixed {
    /// Parameter index.
    pub index: usize,
    /// Parameter name.
    pub name: String,
    /// Why it cannot be identified.
    pub reason: String,
}

/// The result of the identifiability test.
#[derive(Clone, Debug, PartialEq)]
pub struct Identifiability {
    /// Indices of the free (identifiable) parameters, in model order.
    pub free: Vec<usize>,
    /// The fixed ones.
    pub fixed: Vec<Fixed>,
    /// The column norm of every parameter (residual units per parameter unit); the scale.
    pub col_norm: Vec<f64>,
    /// Numerical rank of all scaled columns by column-pivoted QR.
    pub rank_colpiv: usize,
    /// Condition number of the scaled free columns.
    pub cond: f64,
    /// Singular values of the scaled free columns, largest first.
    pub singular: Vec<f64>,
}

/// Why a known redundancy exists, in words.
fn hint(name: &str) -> Option<&'static str> {
    Some(match name {
        "L1" | "d1" => "the base height moves the whole arm along axis 1, as the registration does",
        "z1" | "dtheta1" => {
            "the axis-1 zero turns the whole arm about axis 1, as the registration does"
        }
        "L7" | "d6" => "the flange distance moves the tool along axis 6, as tool.z does",
        "z6" | "dtheta6" => {
            "the axis-6 zero turns the tool about axis 6, which the tool offset absorbs"
        }
        "a6" | "alpha6" => "the last link's geometry is the tool's",
        _ => return None,
    })
}

/// The identifiability of `model`'s parameters from the Jacobian `j` (all columns).
pub fn analyse(model: &Model, j: &DMatrix<f64>) -> Identifiability {
    let n = j.ncols();
    let col_norm: Vec<f64> = (0..n).map(|c| j.column(c).norm()).collect();
    let longest = col_norm.iter().cloned().fold(0.0, f64::max);
    let mut kept: Vec<usize> = Vec::new();
    let mut fixed = Vec::new();
    let unit = |c: usize| j.column(c) / col_norm[c];
    for c in 0..n {
        let name = &model.params[c].name;
        if col_norm[c] <= ZERO_COL * longest {
            fixed.push(Fixed {
                index: c,
                name: name.clone(),
                reason: "no effect on the measured points".into(),
            });
            continue;
        }
        let mut a = DMatrix::zeros(j.nrows(), kept.len() + 1);
        for (i, &k) in kept.iter().enumerate() {
            a.set_column(i, &unit(k));
        }
        a.set_column(kept.len(), &unit(c));
        let r = a.clone().qr().r();
        let d = r[(kept.len(), kept.len())].abs();
        if d > RANK_TOL {
            kept.push(c);
            continue;
        }
        // The combination of kept columns with the same effect.
        let a = a.columns(0, kept.len()).into_owned();
        let coef = a
            .svd(true, true)
            .solve(&unit(c), 1e-12)
            .unwrap_or_else(|_| nalgebra::DVector::zeros(kept.len()));
        let big = coef.iter().map(|x| x.abs()).fold(0.0, f64::max);
        let mut terms: Vec<(f64, usize)> = coef
            .iter()
            .enumerate()
            .filter(|(_, x)| x.abs() >= 0.05 * big)
            .map(|(i, x)| (x.abs(), kept[i]))
            .collect();
        terms.sort_by(|x, y| y.0.total_cmp(&x.0));
        let names: Vec<&str> = terms
            .iter()
            .take(4)
            .map(|&(_, k)| model.params[k].name.as_str())
            .collect();
        let what = if names.len() == 1 {
            format!("same effect as {}", names[0])
        } else {
            format!(
                "a combination of {}{}",
                names.join(", "),
                if terms.len() > 4 { ", ..." } else { "" }
            )
        };
        let reason = match hint(name) {
            Some(h) => format!("{what}: {h}"),
            None => what,
        };
        fixed.push(Fixed {
            index: c,
            name: name.clone(),
            reason,
        });
    }
    let mut scaled = j.clone();
    for c in 0..n {
        if col_norm[c] > 0.0 {
            scaled.column_mut(c).unscale_mut(col_norm[c]);
        }
    }
    let rdiag = scaled.clone().col_piv_qr().r().diagonal();
    let r0 = rdiag.iter().map(|x| x.abs()).fold(0.0, f64::max);
    let rank_colpiv = rdiag.iter().filter(|x| x.abs() > RANK_TOL * r0).count();
    let free_cols = DMatrix::from_fn(j.nrows(), kept.len(), |r, c| scaled[(r, kept[c])]);
    let (cond, singular) = condition(&free_cols);
    Identifiability {
        free: kept,
        fixed,
        col_norm,
        rank_colpiv,
        cond,
        singular,
    }
}

/// The condition number of the unit-scaled columns `cols` of `j`.
pub fn cond_of(j: &DMatrix<f64>, cols: &[usize]) -> f64 {
    let a = DMatrix::from_fn(j.nrows(), cols.len(), |r, c| {
        j[(r, cols[c])] / j.column(cols[c]).norm()
    });
    condition(&a).0
}

/// The condition number of `a` and its singular values (largest first).
pub fn condition(a: &DMatrix<f64>) -> (f64, Vec<f64>) {
    if a.ncols() == 0 {
        return (1.0, Vec::new());
    }
    let mut s: Vec<f64> = a
        .clone()
        .svd(false, false)
        .singular_values
        .iter()
        .copied()
        .collect();
    s.sort_by(|x, y| y.total_cmp(x));
    let cond = s[0] / s[s.len() - 1];
    (cond, s)
}
