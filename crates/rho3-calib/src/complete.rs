//! The complete model as a file (`rho3 calibrate --complete-out COMPLETE.toml`): every
//! parameter with its standard deviation, the registration, the nominal machine data the
//! model's chain is built around, and the T35 machine data written with it (the calibrated
//! file the controller runs, with its registration), so that `rho3 calibrate compensate` can
//! correct targets for that controller.
//!
//! The file is flat TOML, read like machine data ([`crate::spanned`]): every error is
//! `FILE:LINE:COL: KEY: RULE, got VALUE`. Numbers are written in Rust's shortest round-trip
//! form, so a model read back predicts what the fitted one did (to the rounding of the
//! registration's and the tool's O, A, T: 1e-12 mm over 3 m).
//!
//! ```toml
//! [model]
//! kind = "complete"          # or "complete-dh"
//! full_pose = false          # fitted to positions (false) or full poses (true)
//! ori_weight_mm_per_rad = 85.9
//! sigma_mm = 0.0151          # σ of the fit
//! fit_poses = 60
//!
//! [nominal]                  # the machine data the chain is built around
//! file = "piap150.toml"
//! l_mm = [..7]               # L1..L7
//! f = [..4]                  # F1..F4
//! zero_offset_deg = [..6]    # [zero] offset_deg
//! pm_1 = 1
//! tool_xyz_mm = [..3]
//! tool_oat_deg = [..3]
//!
//! [registration]             # the robot foot in the device frame
//! xyz_mm = [..3]
//! oat_deg = [..3]
//!
//! [tool]                     # the reflector (TCP) in the model's flange frame
//! xyz_mm = [..3]
//! oat_deg = [..3]
//!
//! [joints]                   # Rz(θ_i + dtheta_i)·Tz(d_i)·Tx(a_i)·Rx(alpha_i), joint 2 ·Ry(beta2)
//! dtheta_deg = [..6]
//! d_mm = [..6]               # d_mm[1] = 0 with kind "complete" (Hayati's beta2 instead)
//! a_mm = [..6]
//! alpha_deg = [..6]
//! beta2_deg = 0.0
//!
//! [sigma]                    # standard deviations, the keys of the sections above; 0 = fixed
//! registration_xyz_mm = [..3]
//! registration_oat_deg = [..3]
//! tool_xyz_mm = [..3]
//! tool_oat_deg = [..3]       # with full poses
//! dtheta_deg = [..6]
//! d_mm = [..6]
//! a_mm = [..6]
//! alpha_deg = [..6]
//! beta2_deg = 0.0
//!
//! [t35]                      # the T35 machine data written with this model, and its registration
//! file = "calibrated.toml"
//! l_mm = [..7]
//! zero_offset_deg = [..6]
//! f = [..4]
//! tool_xyz_mm = [..3]
//! tool_oat_deg = [..3]
//! registration_xyz_mm = [..3]
//! registration_oat_deg = [..3]
//! ```

use std::fmt::Write as _;

use nalgebra::Vector3;

use crate::chain::{oat_deg_of, rot_oat_deg, Pose};
use crate::error::CalibError;
use crate::fit::FitResult;
use crate::model::{dh_nominal, MdUpdate, Model, ModelKind, ModelOpts, Nominal, REG, TOOL};
use crate::spanned::{Doc, Section};

/// The sections of a complete-model file.
const SECTIONS: &[&str] = &[
    "model",
    "nominal",
    "registration",
    "tool",
    "joints",
    "sigma",
    "t35",
];
const MODEL_KEYS: &[&str] = &[
    "kind",
    "full_pose",
    "ori_weight_mm_per_rad",
    "sigma_mm",
    "fit_poses",
];
const NOMINAL_KEYS: &[&str] = &[
    "file",
    "l_mm",
    "f",
    "zero_offset_deg",
    "pm_1",
    "tool_xyz_mm",
    "tool_oat_deg",
];
const FRAME_KEYS: &[&str] = &["xyz_mm", "oat_deg"];
const JOINT_KEYS: &[&str] = &["dtheta_deg", "d_mm", "a_mm", "alpha_deg", "beta2_deg"];
const SIGMA_KEYS: &[&str] = &[
    "registration_xyz_mm",
    "registration_oat_deg",
    "tool_xyz_mm",
    "tool_oat_deg",
    "dtheta_deg",
    "d_mm",
    "a_mm",
    "alpha_deg",
    "beta2_deg",
];
const T35_KEYS: &[&str] = &[
    "file",
    "l_mm",
    "zero_offset_deg",
    "f",
    "tool_xyz_mm",
    "tool_oat_deg",
    "registration_xyz_mm",
    "registration_oat_deg",
];

/// The T35 machine data a complete model was written with, and its registration.
#[derive(Clone, Debug, PartialEq)]
pub struct T35Record {
    /// The calibrated machine data's name.
    pub file: String,
    /// Its values (`f` and `tool_oat` always given).
    pub update: MdUpdate,
    /// Its registration: the robot foot of that machine data in the device frame.
    pub registration: Pose,
}

/// A complete model with its standard deviations: what `--complete-out` writes.
#[derive(Clone, Debug, PartialEq)]
pub struct CompleteFile {
    /// The model (registration folded into `reg0`, the tool orientation into `tool_r0`).
    pub model: Model,
    /// The nominal machine data's name.
    pub nominal_file: String,
    /// The standard deviation of every parameter of `model` (0 for a fixed one).
    pub sigma: Vec<f64>,
    /// σ of the fit (mm).
    pub sigma_mm: f64,
    /// Poses of the fit.
    pub fit_poses: usize,
    /// The T35 machine data written with it.
    pub t35: T35Record,
}

/// `[a, b, c]` in Rust's shortest round-trip digits.
fn arr(xs: &[f64]) -> String {
    let v: Vec<String> = xs.iter().map(|x| format!("{x:?}")).collect();
    format!("[{}]", v.join(", "))
}

impl CompleteFile {
    /// From a fit of the complete model and the T35 data written with it.
    pub fn of_fit(
        fit: &FitResult,
        nominal_file: &str,
        t35: T35Record,
    ) -> Result<CompleteFile, CalibError> {
        if fit.model.opts.kind == ModelKind::T35 {
            return Err(CalibError::Mixed(
                "a complete-model file needs the complete model".into(),
            ));
        }
        let sigma = fit.estimates.iter().map(|e| e.std.unwrap_or(0.0)).collect();
        Ok(CompleteFile {
            model: fit.model.clone(),
            nominal_file: nominal_file.to_string(),
            sigma,
            sigma_mm: fit.sigma,
            fit_poses: fit.dof.saturating_add(fit.ident.free.len()) / fit.model.opts.rows(),
            t35,
        })
    }

    /// The joint values (dθ, d, a, α per joint, and β2) of the model.
    fn joints(&self, v: &[f64]) -> ([f64; 6], [f64; 6], [f64; 6], [f64; 6], f64) {
        let r0 = self.robot0();
        let hayati = self.model.opts.kind == ModelKind::Complete;
        let mut out = ([0.0; 6], [0.0; 6], [0.0; 6], [0.0; 6], 0.0);
        for i in 0..6 {
            let k = r0 + 4 * i;
            out.0[i] = v[k];
            if i == 1 && hayati {
                out.4 = v[k + 1];
            } else {
                out.1[i] = v[k + 1];
            }
            out.2[i] = v[k + 2];
            out.3[i] = v[k + 3];
        }
        out
    }

    fn robot0(&self) -> usize {
        6 + if self.model.opts.full_pose { 6 } else { 3 }
    }

    /// The file's text, `header` lines on top as comments.
    pub fn to_toml(&self, header: &[String]) -> String {
        let m = &self.model;
        let n = &m.nominal;
        let mut s = String::new();
        for h in header {
            let _ = writeln!(s, "# {h}");
        }
        let _ = writeln!(
            s,
            "# The complete error model (docs/calibration.md, \"The complete model as a file\").\n\
             # Lengths mm, angles deg. rho3 calibrate check / show read it; rho3 calibrate\n\
             # compensate corrects targets for the [t35] machine data with it."
        );
        let _ = writeln!(s, "\n[model]");
        let _ = writeln!(s, "kind = \"{}\"", m.opts.kind.name());
        let _ = writeln!(s, "full_pose = {}", m.opts.full_pose);
        let _ = writeln!(s, "ori_weight_mm_per_rad = {:?}", m.opts.ori_weight);
        let _ = writeln!(s, "sigma_mm = {:?}", self.sigma_mm);
        let _ = writeln!(s, "fit_poses = {}", self.fit_poses);
        let _ = writeln!(
            s,
            "\n[nominal]         # the machine data the chain is built around"
        );
        let _ = writeln!(s, "file = {:?}", self.nominal_file);
        let _ = writeln!(s, "l_mm = {}", arr(&n.l));
        let _ = writeln!(s, "f = {}", arr(&n.f));
        let _ = writeln!(s, "zero_offset_deg = {}", arr(&n.z_deg));
        let _ = writeln!(s, "pm_1 = {}", n.pm as i64);
        let _ = writeln!(s, "tool_xyz_mm = {}", arr(&n.tool_xyz));
        let _ = writeln!(s, "tool_oat_deg = {}", arr(&oat_deg_of(&n.tool_r)));
        let reg = m.registration();
        let _ = writeln!(
            s,
            "\n[registration]    # the robot foot in the device frame"
        );
        let _ = writeln!(s, "xyz_mm = {}", arr(reg.p.as_slice()));
        let _ = writeln!(s, "oat_deg = {}", arr(&oat_deg_of(&reg.r)));
        let v = &m.values;
        let _ = writeln!(
            s,
            "\n[tool]            # the reflector (TCP) in the model's flange frame"
        );
        let _ = writeln!(s, "xyz_mm = {}", arr(&v[TOOL..TOOL + 3]));
        let _ = writeln!(s, "oat_deg = {}", arr(&oat_deg_of(&m.tool_r())));
        let (dt, d, a, al, b2) = self.joints(v);
        let _ = writeln!(
            s,
            "\n[joints]          # Rz(theta + dtheta)·Tz(d)·Tx(a)·Rx(alpha), joint 2 ·Ry(beta2)"
        );
        let _ = writeln!(s, "dtheta_deg = {}", arr(&dt));
        let _ = writeln!(s, "d_mm = {}", arr(&d));
        let _ = writeln!(s, "a_mm = {}", arr(&a));
        let _ = writeln!(s, "alpha_deg = {}", arr(&al));
        let _ = writeln!(s, "beta2_deg = {b2:?}");
        let sg = &self.sigma;
        let (sdt, sd, sa, sal, sb2) = self.joints(sg);
        let _ = writeln!(
            s,
            "\n[sigma]           # standard deviations (0: fixed, not identifiable)"
        );
        let _ = writeln!(s, "registration_xyz_mm = {}", arr(&sg[REG..REG + 3]));
        let _ = writeln!(s, "registration_oat_deg = {}", arr(&sg[REG + 3..REG + 6]));
        let _ = writeln!(s, "tool_xyz_mm = {}", arr(&sg[TOOL..TOOL + 3]));
        if m.opts.full_pose {
            let _ = writeln!(s, "tool_oat_deg = {}", arr(&sg[TOOL + 3..TOOL + 6]));
        }
        let _ = writeln!(s, "dtheta_deg = {}", arr(&sdt));
        let _ = writeln!(s, "d_mm = {}", arr(&sd));
        let _ = writeln!(s, "a_mm = {}", arr(&sa));
        let _ = writeln!(s, "alpha_deg = {}", arr(&sal));
        let _ = writeln!(s, "beta2_deg = {sb2:?}");
        let t = &self.t35;
        let _ = writeln!(
            s,
            "\n[t35]             # the T35 machine data written with this model, and its registration"
        );
        let _ = writeln!(s, "file = {:?}", t.file);
        let _ = writeln!(s, "l_mm = {}", arr(&t.update.l));
        let _ = writeln!(s, "zero_offset_deg = {}", arr(&t.update.z_deg));
        let _ = writeln!(s, "f = {}", arr(&t.update.f.unwrap_or(n.f)));
        let _ = writeln!(s, "tool_xyz_mm = {}", arr(&t.update.tool_xyz));
        let _ = writeln!(
            s,
            "tool_oat_deg = {}",
            arr(&t.update.tool_oat.unwrap_or_else(|| oat_deg_of(&n.tool_r)))
        );
        let _ = writeln!(
            s,
            "registration_xyz_mm = {}",
            arr(t.registration.p.as_slice())
        );
        let _ = writeln!(
            s,
            "registration_oat_deg = {}",
            arr(&oat_deg_of(&t.registration.r))
        );
        s
    }

    /// Parses a complete-model file's text; `file` names it in messages.
    pub fn parse(text: &str, file: &str) -> Result<CompleteFile, CalibError> {
        let d = Doc::parse(text, file, SECTIONS)?;
        let a3 = "an array of 3 numbers";
        let a4 = "an array of 4 numbers";
        let a6 = "an array of 6 numbers";
        let a7 = "an array of 7 numbers";
        let fixed = |v: Vec<f64>, n: usize| -> Vec<f64> {
            let mut out = vec![0.0; n];
            out.copy_from_slice(&v[..n]);
            out
        };

        let ms = d.required("model", MODEL_KEYS)?;
        let kind = match d.string_req(&ms, "kind")?.as_str() {
            "complete" => ModelKind::Complete,
            "complete-dh" => ModelKind::CompleteDh,
            other => {
                return Err(CalibError::Md(rho3_md::MdError::WrongType {
                    loc: d.loc(&ms.get("kind").map(|v| v.span()).unwrap_or(0..0)),
                    key: "model.kind".into(),
                    expected: "\"complete\" or \"complete-dh\"",
                    got: format!("string {other:?}"),
                }))
            }
        };
        let full_pose = d.bool_req(&ms, "full_pose")?;
        let ori_weight = d.number_req(&ms, "ori_weight_mm_per_rad")?;
        if ori_weight <= 0.0 {
            return Err(d
                .invalid(
                    &ms,
                    "ori_weight_mm_per_rad",
                    "must be > 0",
                    Some(ori_weight),
                )
                .into());
        }
        let sigma_mm = d.number_req(&ms, "sigma_mm")?;
        if sigma_mm < 0.0 {
            return Err(d
                .invalid(&ms, "sigma_mm", "must be >= 0 mm", Some(sigma_mm))
                .into());
        }
        let fit_poses = d.number_req(&ms, "fit_poses")?;
        if fit_poses < 0.0 || fit_poses.fract() != 0.0 {
            return Err(d
                .invalid(
                    &ms,
                    "fit_poses",
                    "must be a whole number >= 0",
                    Some(fit_poses),
                )
                .into());
        }

        let ns = d.required("nominal", NOMINAL_KEYS)?;
        let nominal_file = d.string_req(&ns, "file")?;
        let l = fixed(d.array_req(&ns, "l_mm", 7, a7)?, 7);
        let f = fixed(d.array_req(&ns, "f", 4, a4)?, 4);
        let z = fixed(d.array_req(&ns, "zero_offset_deg", 6, a6)?, 6);
        let pm = d.number_req(&ns, "pm_1")?;
        if pm != 1.0 && pm != -1.0 {
            return Err(d.invalid(&ns, "pm_1", "must be 1 or -1", Some(pm)).into());
        }
        let nxyz = d.array_req(&ns, "tool_xyz_mm", 3, a3)?;
        let noat = d.array_req(&ns, "tool_oat_deg", 3, a3)?;
        let nominal = Nominal {
            l: core::array::from_fn(|i| l[i]),
            f: core::array::from_fn(|i| f[i]),
            z_deg: core::array::from_fn(|i| z[i]),
            pm,
            tool_xyz: [nxyz[0], nxyz[1], nxyz[2]],
            tool_r: rot_oat_deg([noat[0], noat[1], noat[2]]),
        };
        let frame = |s: &Section<'_>, p: &str, o: &str| -> Result<Pose, CalibError> {
            let xyz = d.array_req(s, p, 3, a3)?;
            let oat = d.array_req(s, o, 3, a3)?;
            Ok(Pose {
                r: rot_oat_deg([oat[0], oat[1], oat[2]]),
                p: Vector3::new(xyz[0], xyz[1], xyz[2]),
            })
        };
        let rs = d.required("registration", FRAME_KEYS)?;
        let reg = frame(&rs, "xyz_mm", "oat_deg")?;
        let ts = d.required("tool", FRAME_KEYS)?;
        let tool = frame(&ts, "xyz_mm", "oat_deg")?;

        let nonneg = |s: &Section<'_>, key: &str, xs: &[f64]| -> Result<(), CalibError> {
            match xs.iter().find(|x| **x < 0.0) {
                Some(x) => Err(d
                    .invalid(s, key, "standard deviations must be >= 0", Some(*x))
                    .into()),
                None => Ok(()),
            }
        };
        let mut opts = ModelOpts::new(kind);
        opts.full_pose = full_pose;
        opts.ori_weight = ori_weight;
        let mut model = Model::new(opts, &nominal);
        model.reg0 = reg;
        model.tool_r0 = tool.r;
        for i in 0..3 {
            model.values[TOOL + i] = tool.p[i];
        }
        let hayati = kind == ModelKind::Complete;
        let robot0 = 6 + if full_pose { 6 } else { 3 };
        let put = |values: &mut [f64], s: &Section<'_>, what: &str| -> Result<(), CalibError> {
            let dt = d.array_req(s, "dtheta_deg", 6, a6)?;
            let dd = d.array_req(s, "d_mm", 6, a6)?;
            let aa = d.array_req(s, "a_mm", 6, a6)?;
            let al = d.array_req(s, "alpha_deg", 6, a6)?;
            let b2 = d.number_req(s, "beta2_deg")?;
            if hayati && dd[1] != 0.0 {
                return Err(d
                    .invalid(
                        s,
                        "d_mm",
                        "d_mm[1] must be 0: kind \"complete\" has Hayati's beta2 in place of d2",
                        Some(dd[1]),
                    )
                    .into());
            }
            if !hayati && b2 != 0.0 {
                return Err(d
                    .invalid(
                        s,
                        "beta2_deg",
                        "must be 0: kind \"complete-dh\" has d2 in place of beta2",
                        Some(b2),
                    )
                    .into());
            }
            if what == "sigma" {
                for (key, xs) in [
                    ("dtheta_deg", &dt[..]),
                    ("d_mm", &dd[..]),
                    ("a_mm", &aa[..]),
                    ("alpha_deg", &al[..]),
                    ("beta2_deg", &[b2][..]),
                ] {
                    nonneg(s, key, xs)?;
                }
            }
            for i in 0..6 {
                let k = robot0 + 4 * i;
                values[k] = dt[i];
                values[k + 1] = if i == 1 && hayati { b2 } else { dd[i] };
                values[k + 2] = aa[i];
                values[k + 3] = al[i];
            }
            Ok(())
        };
        let js = d.required("joints", JOINT_KEYS)?;
        put(&mut model.values, &js, "joints")?;

        let ss = d.required("sigma", SIGMA_KEYS)?;
        let mut sigma = vec![0.0; model.len()];
        put(&mut sigma, &ss, "sigma")?;
        let sr = d.array_req(&ss, "registration_xyz_mm", 3, a3)?;
        let so = d.array_req(&ss, "registration_oat_deg", 3, a3)?;
        let st = d.array_req(&ss, "tool_xyz_mm", 3, a3)?;
        nonneg(&ss, "registration_xyz_mm", &sr)?;
        nonneg(&ss, "registration_oat_deg", &so)?;
        nonneg(&ss, "tool_xyz_mm", &st)?;
        sigma[REG..REG + 3].copy_from_slice(&sr);
        sigma[REG + 3..REG + 6].copy_from_slice(&so);
        sigma[TOOL..TOOL + 3].copy_from_slice(&st);
        if full_pose {
            let sto = d.array_req(&ss, "tool_oat_deg", 3, a3)?;
            nonneg(&ss, "tool_oat_deg", &sto)?;
            sigma[TOOL + 3..TOOL + 6].copy_from_slice(&sto);
        }

        let t = d.required("t35", T35_KEYS)?;
        let tfile = d.string_req(&t, "file")?;
        let tl = d.array_req(&t, "l_mm", 7, a7)?;
        let tz = d.array_req(&t, "zero_offset_deg", 6, a6)?;
        let tf = d.array_req(&t, "f", 4, a4)?;
        let txyz = d.array_req(&t, "tool_xyz_mm", 3, a3)?;
        let toat = d.array_req(&t, "tool_oat_deg", 3, a3)?;
        let treg = frame(&t, "registration_xyz_mm", "registration_oat_deg")?;
        Ok(CompleteFile {
            model,
            nominal_file,
            sigma,
            sigma_mm,
            fit_poses: fit_poses as usize,
            t35: T35Record {
                file: tfile,
                update: MdUpdate {
                    l: core::array::from_fn(|i| tl[i]),
                    z_deg: core::array::from_fn(|i| tz[i]),
                    f: Some(core::array::from_fn(|i| tf[i])),
                    tool_xyz: core::array::from_fn(|i| txyz[i]),
                    tool_oat: Some(core::array::from_fn(|i| toat[i])),
                },
                registration: treg,
            },
        })
    }

    /// Reads a complete-model file.
    pub fn load(path: &std::path::Path) -> Result<CompleteFile, CalibError> {
        let name = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|source| CalibError::Io {
            file: name.clone(),
            source,
        })?;
        CompleteFile::parse(&text, &name)
    }

    /// What `rho3 calibrate check` says of a valid file, after `FILE: ok (`.
    pub fn check_line(&self) -> String {
        let free = self.sigma.iter().filter(|s| **s > 0.0).count();
        format!(
            "{} model, {}, {free} of {} parameters identified, sigma {:.4} mm, {} poses; for {}",
            self.model.opts.kind.name(),
            if self.model.opts.full_pose {
                "full poses"
            } else {
                "positions"
            },
            self.model.len(),
            self.sigma_mm,
            self.fit_poses,
            self.t35.file
        )
    }

    /// What `rho3 calibrate show` prints: every parameter with its nominal value, its
    /// estimate, the change and σ; the registration; the T35 data.
    pub fn show(&self) -> String {
        let m = &self.model;
        let mut s = String::new();
        let _ = writeln!(s, "{}", self.check_line());
        let _ = writeln!(s, "nominal machine data: {}", self.nominal_file);
        let reg = m.registration();
        let o = oat_deg_of(&reg.r);
        let _ = writeln!(
            s,
            "registration (robot foot in the device frame): xyz_mm {:.4} {:.4} {:.4}, oat_deg {:.6} {:.6} {:.6}",
            reg.p.x, reg.p.y, reg.p.z, o[0], o[1], o[2]
        );
        let (dn, an, aln) = dh_nominal(&m.nominal.l);
        let _ = writeln!(
            s,
            "\n{:<10} {:>4} {:>14} {:>14} {:>12} {:>10}",
            "parameter", "unit", "nominal", "estimate", "change", "sigma"
        );
        let r0 = self.robot0();
        for (k, p) in m.params.iter().enumerate() {
            if k < TOOL {
                continue;
            }
            let nominal = if k >= r0 {
                let (i, c) = ((k - r0) / 4, (k - r0) % 4);
                let hayati = i == 1 && m.opts.kind == ModelKind::Complete;
                match c {
                    1 if !hayati => dn[i],
                    2 => an[i],
                    3 => aln[i],
                    _ => 0.0,
                }
            } else {
                m.nominal_values[k]
            };
            let v = m.values[k];
            let sg = if self.sigma[k] > 0.0 {
                format!("{:.5}", self.sigma[k])
            } else {
                "fixed".into()
            };
            let _ = writeln!(
                s,
                "{:<10} {:>4} {:>14.5} {:>14.5} {:>+12.5} {:>10}",
                p.name,
                p.unit.symbol(),
                nominal,
                v,
                v - nominal,
                sg
            );
        }
        let t = &self.t35;
        let fmt = |xs: &[f64], d: usize| {
            xs.iter()
                .map(|x| format!("{x:.d$}"))
                .collect::<Vec<_>>()
                .join(" ")
        };
        let _ = writeln!(s, "\nT35 machine data written with it: {}", t.file);
        let _ = writeln!(s, "  arm l1..l7 (mm)     {}", fmt(&t.update.l, 4));
        let _ = writeln!(s, "  zero offset_deg     {}", fmt(&t.update.z_deg, 5));
        let _ = writeln!(s, "  tool xyz_mm         {}", fmt(&t.update.tool_xyz, 4));
        let tr = t.registration;
        let o = oat_deg_of(&tr.r);
        let _ = writeln!(
            s,
            "  registration        xyz_mm {:.4} {:.4} {:.4}, oat_deg {:.6} {:.6} {:.6}",
            tr.p.x, tr.p.y, tr.p.z, o[0], o[1], o[2]
        );
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{fit, sim};

    fn file() -> CompleteFile {
        let md = rho3_md::piap120();
        let nominal = Nominal::from_md(&md);
        let mut e = sim::Errors::default();
        e.arm.dl_mm[1] = 0.8;
        e.dh.alpha_deg[2] = 0.02;
        e.dh.beta2_deg = 0.01;
        e.tool.dxyz_mm = [30.0, -20.0, 150.0];
        e.registration.xyz_mm = [3000.0, 500.0, -200.0];
        e.registration.oat_deg = [150.0, 0.2, -0.1];
        let truth = e.truth(&nominal, false);
        let meas = sim::measure(&truth, &fit::reference_poses()[..60], 0.01, 0.0, 1);
        let model = Model::new(ModelOpts::new(ModelKind::Complete), &nominal);
        let r = fit::calibrate(&model, &meas, &mut |_, _| {}).unwrap();
        let t35 = r.model.t35_update();
        CompleteFile::of_fit(
            &r,
            "piap120.toml",
            T35Record {
                file: "cal.toml".into(),
                update: MdUpdate {
                    f: Some(nominal.f),
                    tool_oat: Some([0.0; 3]),
                    ..t35
                },
                registration: r.model.registration(),
            },
        )
        .unwrap()
    }

    #[test]
    fn round_trips_and_predicts_what_the_fit_did() {
        let f = file();
        let text = f.to_toml(&["test".into()]);
        let back = CompleteFile::parse(&text, "c.toml").unwrap();
        assert_eq!(back.sigma, f.sigma);
        assert_eq!(back.model.values[TOOL..], f.model.values[TOOL..]);
        assert_eq!(back.t35.update, f.t35.update);
        assert_eq!(back.fit_poses, 60);
        for mk in &fit::reference_poses()[..50] {
            let (a, b) = (f.model.predict(mk), back.model.predict(mk));
            assert!((a.p - b.p).norm() < 1e-9, "{mk:?}: {}", (a.p - b.p).norm());
        }
        assert!(f.sigma.iter().filter(|s| **s > 0.0).count() > 20);
        assert_eq!(back.model.nominal, f.model.nominal);
        let show = back.show();
        assert!(show.contains("beta2") && show.contains("alpha3"), "{show}");
        assert!(show.contains("fixed"), "{show}");
        assert!(
            back.check_line().starts_with("complete model, positions, "),
            "{}",
            back.check_line()
        );
    }

    #[test]
    fn bad_files_name_file_line_column_and_key() {
        let text = file().to_toml(&[]);
        let msg = |t: String| CompleteFile::parse(&t, "c.toml").unwrap_err().to_string();
        let line = |key: &str| {
            text.lines()
                .position(|l| l.starts_with(key))
                .map(|i| i + 1)
                .unwrap()
        };
        let e = msg(text.replace("kind = \"complete\"", "kind = \"t35\""));
        assert_eq!(
            e,
            format!(
                "c.toml:{}:8: model.kind: must be \"complete\" or \"complete-dh\", got string \"t35\"",
                line("kind =")
            )
        );
        let e = msg(text.replace("pm_1 = 1", "pm_1 = 2"));
        assert_eq!(
            e,
            format!(
                "c.toml:{}:8: nominal.pm_1: must be 1 or -1, got 2",
                line("pm_1")
            )
        );
        let e = msg(text.replace("[joints]", "[joint]"));
        assert!(
            e.contains(": joint: unknown section (allowed: model, nominal"),
            "{e}"
        );
        let e = msg(text.replace("beta2_deg = ", "beta2 = "));
        assert!(e.contains("joints.beta2: unknown key"), "{e}");
        let i = text.find("\n[t35]").unwrap();
        let e = msg(text[..i].to_string());
        assert_eq!(e, "c.toml:1:1: t35: required section [t35] is missing");
    }
}
