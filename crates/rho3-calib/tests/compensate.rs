//! Compensation (issue 18): targets compensated with the complete model, solved by RTRAN with
//! the calibrated T35 data, land where the simulated robot (the truth) really is within 1.2×
//! the complete model's own validation RMS; point files and programs keep everything but the
//! Cartesian targets; a target that cannot be compensated is refused with its id.

mod common;

use nalgebra::Vector3;
use rho3_calib::compensate::{Compensator, TOL_MM};
use rho3_calib::complete::CompleteFile;
use rho3_calib::fit::Stats;
use rho3_calib::meas::Measurement;
use rho3_calib::model::{Model, ModelKind, Nominal};
use rho3_calib::{filter, sim, workflow, CalibError};

/// The goal: compensated targets within this factor of the complete model's validation RMS.
const GOAL: f64 = 1.2;

/// piap150 with `[tool]` zero: the reflector is unknown to the nominal file.
fn nominal_text() -> String {
    let t = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../fixtures/md/piap150.toml"
    ))
    .unwrap();
    let i = t.find("[tool]").unwrap();
    let j = i + t[i..].find("xyz_mm = [").unwrap();
    let k = j + t[j..].find(']').unwrap() + 1;
    format!("{}xyz_mm = [0.0, 0.0, 0.0]{}", &t[..j], &t[k..])
}

struct Setup {
    truth: Model,
    cal: rho3_md::MachineData,
    complete: CompleteFile,
    val: Vec<Measurement>,
    val_poses: Vec<[f64; 6]>,
}

/// The case: the robot of `fixtures/calib/errors.toml` with its reflector on a nest
/// 182 mm off the flange, 60 fit poses, 300 validation poses, 15 µm noise; calibrated (T35
/// model written) with the complete model written too.
fn setup() -> Setup {
    let text = nominal_text();
    let md = rho3_md::parse_str(&text, "nominal.toml").unwrap();
    let mut e = sim::Errors::load(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../fixtures/calib/errors.toml"
    )))
    .unwrap();
    e.tool.dxyz_mm = [40.0, -60.0, 167.2];
    let truth = e.truth(&Nominal::from_md(&md), false);
    let fitset = sim::measure(&truth, &common::poses(60, 21), 0.015, 0.0, 1);
    let val_poses = common::poses(300, 22);
    let val = sim::measure(&truth, &val_poses, 0.015, 0.0, 2);
    let out = workflow::calibrate(
        &workflow::CalibrateInput {
            md_text: &text,
            md_name: "nominal.toml",
            meas: &fitset,
            meas_name: "meas.csv",
            validate: Some((&val, "val.csv")),
            output_name: "cal.toml",
            model: ModelKind::T35,
            couplings: false,
            report: false,
            plot: false,
            complete_out: true,
            plot_name: None,
        },
        &mut |_, _, _| {},
    )
    .unwrap();
    let cal = rho3_md::parse_str(&out.calibrated, "cal.toml").unwrap();
    let complete = CompleteFile::parse(&out.complete.unwrap(), "complete.toml").unwrap();
    Setup {
        truth,
        cal,
        complete,
        val,
        val_poses,
    }
}

#[test]
fn compensated_targets_land_within_1_2_times_the_complete_models_validation_rms() {
    let s = setup();
    let mut c = Compensator::new(&s.cal, "cal.toml", &s.complete, "complete.toml").unwrap();
    let complete_val = Stats::model(&s.complete.model, &s.val).rms;
    // The controller's world frame in the device frame: REG_t · B⁻¹ (B = [base] of cal).
    let reg_t = s.complete.t35.registration;
    let base = rho3_calib::sim::registration(s.cal.base.xyz_mm, s.cal.base.oat_deg);
    let to_device = reg_t.mul(&base.inverse());
    let (mut before, mut after, mut model_after) = (Vec::new(), Vec::new(), Vec::new());
    let mut edge = 0;
    for mk in &s.val_poses {
        // The target: where the controller thinks the TCP is at these axes.
        let x = c.vtran(mk, [0.0; 3]).unwrap();
        let want = to_device.apply(&Vector3::new(x[0], x[1], x[2]));
        // A pose at the edge of reach may not be solvable by RTRAN: not a target.
        let Ok(q) = c.rtran(&x, mk) else {
            edge += 1;
            continue;
        };
        // Nor one the compensation moves out of reach (refused, as the tool would refuse it).
        let Ok(k) = c.compensate(&x, mk) else {
            edge += 1;
            continue;
        };
        before.push((s.truth.predict(&q).p - want).norm());
        assert!(k.after_mm < TOL_MM, "{mk:?}: {} mm left", k.after_mm);
        let q2 = c.rtran(&k.rk, mk).unwrap();
        model_after.push(c.error(&q2, &x).0);
        after.push((s.truth.predict(&k.mk).p - want).norm());
    }
    assert!(
        edge <= 3,
        "{edge} of 300 validation poses RTRAN cannot solve"
    );
    let (b, a, m) = (Stats::of(before), Stats::of(after), Stats::of(model_after));
    println!(
        "{} targets ({edge} at the edge of reach left out) against the truth: uncompensated RMS {:.4} mm (max {:.4}), compensated \
         RMS {:.4} mm (max {:.4}); complete model's validation RMS {complete_val:.4} mm, ratio \
         {:.3}; against the complete model after compensation max {:.2e} mm",
        b.errors.len(),
        b.rms,
        b.max,
        a.rms,
        a.max,
        a.rms / complete_val,
        m.max
    );
    assert!(
        a.rms <= GOAL * complete_val,
        "compensated RMS {:.4} mm > {GOAL} × the complete model's validation RMS {complete_val:.4} mm",
        a.rms
    );
    assert!(
        b.rms > 3.0 * a.rms,
        "compensation gains little: {} vs {}",
        b.rms,
        a.rms
    );
    assert!(m.max < TOL_MM, "{}", m.max);
}

#[test]
fn point_files_keep_ids_and_old_axes_and_refuse_a_target_with_its_id() {
    let s = setup();
    let mut c = Compensator::new(&s.cal, "cal.toml", &s.complete, "complete.toml").unwrap();
    let mut text = String::from("id,kin,rk1,rk2,rk3,rk4,rk5,rk6,mk1,mk2,mk3,mk4,mk5,mk6\n");
    for (i, mk) in s.val_poses.iter().take(5).enumerate() {
        let x = c.vtran(mk, [0.0; 3]).unwrap();
        let f = |v: &[f64]| {
            v.iter()
                .map(|x| format!("{x}"))
                .collect::<Vec<_>>()
                .join(",")
        };
        text.push_str(&format!("t{},1,{},{}\n", 5 - i, f(&x), f(mk)));
    }
    let (out, st) = filter::points(&text, "t.csv", &mut c).unwrap();
    assert_eq!(st.targets, 5);
    assert!(st.after.max < TOL_MM && st.before.max > 0.05, "{st:?}");
    let (ins, outs): (Vec<&str>, Vec<&str>) = (text.lines().collect(), out.lines().collect());
    assert_eq!(ins.len(), outs.len());
    assert_eq!(ins[0], outs[0]);
    for (a, b) in ins[1..].iter().zip(&outs[1..]) {
        let (fa, fb): (Vec<&str>, Vec<&str>) = (a.split(',').collect(), b.split(',').collect());
        assert_eq!(fa[..2], fb[..2], "id and kin kept");
        assert_eq!(fa[8..], fb[8..], "old axes kept as written");
        assert_ne!(fa[2..8], fb[2..8], "targets compensated");
    }
    // Out of reach: refused, with the file, line and id.
    let far = text.replacen("\nt4,1,", "\nt4,1,9", 1);
    match filter::points(&far, "t.csv", &mut c) {
        Err(e @ CalibError::Target { .. }) => {
            let m = e.to_string();
            assert!(
                m.starts_with("t.csv:3: t4: cannot compensate: RTRANP35"),
                "{m}"
            );
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn programs_keep_comments_and_axes_targets_and_machine_data_must_match() {
    let s = setup();
    let mut c = Compensator::new(&s.cal, "cal.toml", &s.complete, "complete.toml").unwrap();
    let prog = "# a program\n[program]\nname = \"t\"\n\n[start]\naxes_deg = [0.0, 0.0, 0.0, 0.0, 45.0, 0.0]\n\n\
                [[move]]\ntype = \"ptp\"   # axes stay\naxes_deg = [10.0, 5.0, 5.0, 0.0, 40.0, 0.0]\n\n\
                [[move]]\ntype = \"lin\"\nto = [1500.0, 300.0, 1400.0, 0.0, 60.0, 0.0]   # keep me\n\n\
                [[move]]\ntype = \"circ\"\nvia = [1500.0, 0.0, 1500.0]\nto = [1500.0, -300.0, 1400.0, 0.0, 60.0, 0.0]\n";
    let (out, st) = filter::program(prog, "p.toml", &mut c).unwrap();
    assert_eq!(st.targets, 3, "lin to, circ via and to");
    assert!(st.after.max < TOL_MM, "{st:?}");
    for keep in [
        "# a program\n",
        "type = \"ptp\"   # axes stay\naxes_deg = [10.0, 5.0, 5.0, 0.0, 40.0, 0.0]\n",
        "axes_deg = [0.0, 0.0, 0.0, 0.0, 45.0, 0.0]\n",
        "   # keep me\n",
    ] {
        assert!(out.contains(keep), "`{keep}` lost in\n{out}");
    }
    assert!(!out.contains("to = [1500.0, 300.0, 1400.0"), "{out}");
    assert!(!out.contains("via = [1500.0, 0.0, 1500.0]"), "{out}");
    rho3_motion::program::parse_program(&out, "p.toml").unwrap();
    // Other machine data: refused, naming the key.
    let mut other = s.cal.clone();
    other.arm.l2 += 0.5;
    let e = Compensator::new(&other, "other.toml", &s.complete, "complete.toml")
        .err()
        .unwrap()
        .to_string();
    assert!(
        e.starts_with("other.toml is not the machine data complete.toml was written with (cal.toml): arm.l2 is "),
        "{e}"
    );
}

/// A complete model fitted to full poses compensates the orientation too, to 1 µrad.
#[test]
fn full_pose_models_compensate_the_orientation_too() {
    let text = nominal_text();
    let md = rho3_md::parse_str(&text, "nominal.toml").unwrap();
    let mut e = common::complete_errors();
    e.tool.dxyz_mm = [40.0, -60.0, 167.2];
    let truth = e.truth(&Nominal::from_md(&md), true);
    let fitset = sim::measure(&truth, &common::poses(60, 23), 0.015, 0.01, 1);
    let out = workflow::calibrate(
        &workflow::CalibrateInput {
            md_text: &text,
            md_name: "nominal.toml",
            meas: &fitset,
            meas_name: "meas.csv",
            validate: None,
            output_name: "cal.toml",
            model: ModelKind::T35,
            couplings: false,
            report: false,
            plot: false,
            complete_out: true,
            plot_name: None,
        },
        &mut |_, _, _| {},
    )
    .unwrap();
    let cal = rho3_md::parse_str(&out.calibrated, "cal.toml").unwrap();
    let complete = CompleteFile::parse(&out.complete.unwrap(), "complete.toml").unwrap();
    assert!(complete.model.opts.full_pose);
    let mut c = Compensator::new(&cal, "cal.toml", &complete, "complete.toml").unwrap();
    assert!(c.orientation());
    let mut worst_before: f64 = 0.0;
    for mk in common::poses(20, 24) {
        let x = c.vtran(&mk, [0.0; 3]).unwrap();
        let Ok(k) = c.compensate(&x, &mk) else {
            continue;
        };
        worst_before = worst_before.max(k.before_deg);
        assert!(
            k.after_mm < TOL_MM && k.after_deg < rho3_calib::compensate::TOL_RAD.to_degrees(),
            "{mk:?}: {} mm, {} deg left",
            k.after_mm,
            k.after_deg
        );
    }
    assert!(
        worst_before > 1e-3,
        "uncompensated orientation error {worst_before} deg"
    );
}

/// The frames: a complete model that is exactly the calibrated T35 data (staged from it, the
/// same registration) reaches what VTRANP35 says, with a `[base]` that is not the identity,
/// so every target compensates to itself.
#[test]
fn a_complete_model_equal_to_the_t35_data_reaches_what_vtran_says_in_any_base() {
    let s = setup();
    let mut cal = s.cal.clone();
    cal.base.xyz_mm = [250.0, -400.0, 120.0];
    cal.base.oat_deg = [30.0, -5.0, 10.0];
    let mut f = s.complete.clone();
    let mut t35 = rho3_calib::model::Model::new(
        rho3_calib::model::ModelOpts::new(ModelKind::T35),
        &Nominal::from_md(&cal),
    );
    t35.reg0 = f.t35.registration;
    f.model = f.model.complete_from_t35(&t35);
    let mut c = Compensator::new(&cal, "cal.toml", &f, "complete.toml").unwrap();
    for mk in s.val_poses.iter().take(40) {
        let x = c.vtran(mk, [0.0; 3]).unwrap();
        let (dp, dr) = c.error(mk, &x);
        assert!(dp < 1e-9 && dr < 1e-9, "{mk:?}: {dp} mm, {dr} deg");
        let k = c.compensate(&x, mk).unwrap();
        assert_eq!(k.iterations, 1, "{mk:?}");
        assert_eq!(k.rk, x);
    }
}
