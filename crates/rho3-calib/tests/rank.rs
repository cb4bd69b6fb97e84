//! Rank: the parameters fixed are the expected redundant ones, for both models, positions and
//! full poses; with plain DH between the parallel axes 2 and 3 the condition number blows up
//! as the axes approach parallel, with Hayati's β it does not.

mod common;

use rho3_calib::model::{Model, ModelKind, ModelOpts, Nominal};
use rho3_calib::{fit, ident};

fn fixed(kind: ModelKind, full: bool) -> (Vec<String>, usize, usize) {
    let m = common::model(kind, full);
    let id = fit::structural(&m);
    (
        id.fixed.iter().map(|f| f.name.clone()).collect(),
        id.free.len(),
        id.rank_colpiv,
    )
}

#[test]
fn fixed_parameters_are_the_expected_redundant_ones() {
    let s = |v: &[&str]| v.iter().map(|x| x.to_string()).collect::<Vec<_>>();
    // T35: L1 and z1 against the registration, L7 against tool.z, z6 against the tool offset.
    assert_eq!(
        fixed(ModelKind::T35, false),
        (s(&["L1", "L7", "z1", "z6"]), 18, 18)
    );
    assert_eq!(
        fixed(ModelKind::T35, true),
        (s(&["L1", "L7", "z1", "z6"]), 21, 21)
    );
    // Complete: 4R + 2P + 6 = 30 from full poses, 27 from positions (4 per joint, 6 of the
    // registration, 3 or 6 of the tool, minus 2 at the base and 4 at the last link).
    let c = s(&["dtheta1", "d1", "dtheta6", "d6", "a6", "alpha6"]);
    assert_eq!(fixed(ModelKind::Complete, false), (c.clone(), 27, 27));
    assert_eq!(fixed(ModelKind::Complete, true), (c, 30, 30));
}

#[test]
fn fixed_parameters_say_why() {
    let m = common::model(ModelKind::T35, false);
    let id = fit::structural(&m);
    let why = |n: &str| {
        id.fixed
            .iter()
            .find(|f| f.name == n)
            .unwrap()
            .reason
            .clone()
    };
    assert!(
        why("L1").starts_with("same effect as reg.z"),
        "{}",
        why("L1")
    );
    assert!(
        why("L7").starts_with("same effect as tool.z"),
        "{}",
        why("L7")
    );
    assert!(why("z1").contains("reg.rz"), "{}", why("z1"));
    assert!(
        why("z6").contains("tool.x") && why("z6").contains("tool.y"),
        "{}",
        why("z6")
    );
    // With the reflector on axis 6, z6 has no effect on the points at all.
    let mut nom = Nominal::from_md(&common::md());
    nom.tool_xyz = [0.0, 0.0, 250.0];
    let m = Model::new(ModelOpts::new(ModelKind::T35), &nom);
    let id = fit::structural(&m);
    let z6 = id.fixed.iter().find(|f| f.name == "z6").unwrap();
    assert_eq!(z6.reason, "no effect on the measured points");
}

/// Condition numbers of the scaled Jacobian of `cols` (the parameters identifiable with a
/// clear twist) with the twist α2 between axes 2 and 3 set to each of `alpha2_deg`.
pub fn conds(kind: ModelKind, alpha2_deg: &[f64]) -> Vec<f64> {
    let mut m = common::model(kind, false);
    m.set("alpha2", 5.0);
    let cols = fit::structural(&m).free;
    alpha2_deg
        .iter()
        .map(|&a| {
            m.set("alpha2", a);
            ident::cond_of(&fit::reference_jacobian(&m), &cols)
        })
        .collect()
}

#[test]
fn plain_dh_is_ill_conditioned_near_parallel_axes() {
    let a = [1.0, 0.1, 0.01];
    let (h, d) = (
        conds(ModelKind::Complete, &a),
        conds(ModelKind::CompleteDh, &a),
    );
    println!("alpha2 {a:?} deg: Hayati {h:.1?}, DH {d:?}");
    // Hayati: flat, the nominal robot's own conditioning.
    assert!(
        h.iter()
            .all(|&k| k < 200.0 && (k / h[0] - 1.0).abs() < 0.01),
        "{h:?}"
    );
    // DH: d2 and d3 differ only by a translation across the arm, which dtheta2 and dtheta3
    // nearly make too (two rotations about parallel axes): κ grows as 1/α2².
    for w in d.windows(2) {
        let r = w[1] / w[0];
        assert!((70.0..130.0).contains(&r), "κ ratio per decade of α2: {r}");
    }
    assert!(d[2] > 1e4 * h[2], "DH {} vs Hayati {}", d[2], h[2]);
    // At α2 = 0 DH cannot describe the tilt β at all and d3 duplicates d2: the rank test
    // fixes d3; Hayati keeps all 27.
    let mut m = common::model(ModelKind::CompleteDh, false);
    m.set("alpha2", 0.0);
    let id = fit::structural(&m);
    assert!(id
        .fixed
        .iter()
        .any(|f| f.name == "d3" && f.reason == "same effect as d2"));
    assert_eq!(id.free.len(), 26);
    assert_eq!(
        fit::structural(&common::model(ModelKind::Complete, false))
            .free
            .len(),
        27
    );
}
