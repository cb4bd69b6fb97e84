//! The error models: which parameters they have, their nominal values from the machine data,
//! and the chain of elementary transforms ([`crate::chain`]) that gives the measured point
//! (and frame) of a pose in the measuring device's frame.
//!
//! Every model is `REG · A1 · … · A6 · TOOL`: the registration (the robot foot in the device
//! frame, a nuisance), the six DH transforms of spec §2 and the tool (the reflector in the
//! flange frame). The parameters come in this order, which is also the order of preference of
//! the identifiability test ([`crate::ident`]): of a redundant set the later ones are fixed,
//! so the registration and the tool absorb what the robot parameters cannot tell apart.
//!
//! - Registration: `reg.x, reg.y, reg.z` (mm), `reg.rz, reg.ry, reg.rx` (deg): a small
//!   `Trans(x, y, z)·Rz·Ry·Rx` after the start frame of the SVD fit (no gimbal lock).
//! - Tool: `tool.x, tool.y, tool.z` (mm, `FLANSCH_KORR[1..3]`); with full poses also
//!   `tool.rz, tool.ry, tool.rx` (deg) after the nominal tool orientation.
//! - T35 model: `L1..L7` (mm), `z1..z6` (deg, the zero offsets: `MK_i + z_i` before the
//!   coupling), on request `F1..F4`.
//! - Complete model: per joint `dtheta_i` (deg), `d_i` (mm), `a_i` (mm), `alpha_i` (deg) of
//!   `Rz(θ)·Tz(d)·Tx(a)·Rx(α)`; joint 2 has Hayati's `beta2` (deg, `·Ry(β)`) instead of `d2`,
//!   because axes 2 and 3 are parallel. [`ModelKind::CompleteDh`] keeps the plain `d2`, to show
//!   why not.

use nalgebra::{DMatrix, DVector, Matrix3, Vector3};
use rho3_md::MachineData;
use rho3_t35::consts::DEG_TO_RAD;

use crate::chain::{self, oat_deg_of, rot_oat_deg, Axis, Kind, Op, Pose};
use crate::meas::Measurement;

/// π/2 (rad).
const H: f64 = core::f64::consts::FRAC_PI_2;

/// Default weight of the orientation residual with full poses (mm per rad): the ratio of a
/// laser tracker's position noise, 0.015 mm, to a 6-DoF probe's orientation noise, 0.01°.
pub const DEFAULT_ORI_WEIGHT_MM_PER_RAD: f64 = 0.015 / (0.01 * DEG_TO_RAD);

/// Which error model.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ModelKind {
    /// What `TTRAN` plus the machine data hold: L1..L7, zero offsets, tool, F1..F4 on request.
    T35,
    /// Four DH errors per joint, Hayati's β between the parallel axes 2 and 3.
    Complete,
    /// As [`ModelKind::Complete`] with the plain DH `d2` in place of β2 (ill-conditioned).
    CompleteDh,
}

impl ModelKind {
    /// `t35`, `complete` or `complete-dh`.
    pub fn name(self) -> &'static str {
        match self {
            ModelKind::T35 => "t35",
            ModelKind::Complete => "complete",
            ModelKind::CompleteDh => "complete-dh",
        }
    }
}

/// Options of a model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModelOpts {
    /// The model.
    pub kind: ModelKind,
    /// Measurements are full poses (position and orientation), not positions only.
    pub full_pose: bool,
    /// T35 model: estimate the coupling factors F1..F4 too.
    pub couplings: bool,
    /// Weight of the orientation residual (mm per rad), full poses only.
    pub ori_weight: f64,
}

impl ModelOpts {
    /// Positions only, no couplings.
    pub fn new(kind: ModelKind) -> ModelOpts {
        ModelOpts {
            kind,
            full_pose: false,
            couplings: false,
            ori_weight: DEFAULT_ORI_WEIGHT_MM_PER_RAD,
        }
    }

    /// Residuals per pose: 3, or 6 with full poses.
    pub fn rows(&self) -> usize {
        if self.full_pose {
            6
        } else {
            3
        }
    }
}

/// The unit of a parameter.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Unit {
    /// Millimetres.
    Mm,
    /// Degrees.
    Deg,
    /// Dimensionless.
    One,
}

impl Unit {
    /// `mm`, `deg` or `1`.
    pub fn symbol(self) -> &'static str {
        match self {
            Unit::Mm => "mm",
            Unit::Deg => "deg",
            Unit::One => "1",
        }
    }
}

/// What a parameter belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Group {
    /// The registration of the device frame (a nuisance).
    Registration,
    /// The tool (reflector).
    Tool,
    /// The robot.
    Robot,
}

/// One parameter of a model.
#[derive(Clone, Debug, PartialEq)]
pub struct Param {
    /// Name: `L2`, `z3`, `alpha4`, `reg.x`, `tool.z`.
    pub name: String,
    /// Unit.
    pub unit: Unit,
    /// Group.
    pub group: Group,
}

/// The values the models are built around, from the machine data.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Nominal {
    /// L1..L7 (mm).
    pub l: [f64; 7],
    /// F1..F4.
    pub f: [f64; 4],
    /// Zero offsets z1..z6 (deg).
    pub z_deg: [f64; 6],
    /// `PM_1`, ±1.
    pub pm: f64,
    /// Tool position in the flange frame (mm).
    pub tool_xyz: [f64; 3],
    /// Tool orientation in the flange frame.
    pub tool_r: Matrix3<f64>,
}

impl Nominal {
    /// From machine data (the tool as O, A, T).
    pub fn from_md(md: &MachineData) -> Nominal {
        let a = md.arm.to_array();
        let o = md.tool_oat_deg();
        Nominal {
            l: [a[0], a[1], a[2], a[3], a[4], a[5], a[6]],
            f: md.coupling.to_array(),
            z_deg: md.zero.offset_deg,
            pm: md.robot.pm_1 as f64,
            tool_xyz: md.tool.xyz_mm,
            tool_r: rot_oat_deg(o),
        }
    }
}

/// Parameter index of the registration (6 values from 0).
pub const REG: usize = 0;
/// Parameter index of the tool position (3 values from 6).
pub const TOOL: usize = 6;

/// An error model with its current parameter values.
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    /// Options.
    pub opts: ModelOpts,
    /// The parameters, in order.
    pub params: Vec<Param>,
    /// Current values (units of `params`).
    pub values: Vec<f64>,
    /// Nominal values (from the machine data; 0 for the increments).
    pub nominal_values: Vec<f64>,
    /// The machine data the model is built around.
    pub nominal: Nominal,
    /// The start frame of the registration (robot foot in the device frame).
    pub reg0: Pose,
    /// The orientation the tool increments start from.
    pub tool_r0: Matrix3<f64>,
    robot0: usize,
}

impl Model {
    /// The model of `kind` around `nominal`, registration start the identity.
    pub fn new(opts: ModelOpts, nominal: &Nominal) -> Model {
        let mut params = Vec::new();
        let mut values = Vec::new();
        let mut push = |name: &str, unit: Unit, group: Group, v: f64| {
            params.push(Param {
                name: name.to_string(),
                unit,
                group,
            });
            values.push(v);
        };
        use Group::*;
        use Unit::*;
        for (n, u) in [
            ("reg.x", Mm),
            ("reg.y", Mm),
            ("reg.z", Mm),
            ("reg.rz", Deg),
            ("reg.ry", Deg),
            ("reg.rx", Deg),
        ] {
            push(n, u, Registration, 0.0);
        }
        for (i, n) in ["tool.x", "tool.y", "tool.z"].iter().enumerate() {
            push(n, Mm, Tool, nominal.tool_xyz[i]);
        }
        if opts.full_pose {
            for n in ["tool.rz", "tool.ry", "tool.rx"] {
                push(n, Deg, Tool, 0.0);
            }
        }
        let robot0 = 6 + if opts.full_pose { 6 } else { 3 };
        match opts.kind {
            ModelKind::T35 => {
                for i in 0..7 {
                    push(&format!("L{}", i + 1), Mm, Robot, nominal.l[i]);
                }
                for i in 0..6 {
                    push(&format!("z{}", i + 1), Deg, Robot, nominal.z_deg[i]);
                }
                if opts.couplings {
                    for i in 0..4 {
                        push(&format!("F{}", i + 1), One, Robot, nominal.f[i]);
                    }
                }
            }
            ModelKind::Complete | ModelKind::CompleteDh => {
                let (d, a, al) = dh_nominal(&nominal.l);
                for i in 0..6 {
                    let j = i + 1;
                    push(&format!("dtheta{j}"), Deg, Robot, 0.0);
                    if i == 1 && opts.kind == ModelKind::Complete {
                        push("beta2", Deg, Robot, 0.0);
                    } else {
                        push(&format!("d{j}"), Mm, Robot, d[i]);
                    }
                    push(&format!("a{j}"), Mm, Robot, a[i]);
                    push(&format!("alpha{j}"), Deg, Robot, al[i]);
                }
            }
        }
        Model {
            opts,
            nominal_values: values.clone(),
            params,
            values,
            nominal: *nominal,
            reg0: Pose::identity(),
            tool_r0: nominal.tool_r,
            robot0,
        }
    }

    /// Number of parameters.
    pub fn len(&self) -> usize {
        self.params.len()
    }

    /// `true` without parameters (never: every model has the registration).
    pub fn is_empty(&self) -> bool {
        self.params.is_empty()
    }

    /// The index of the parameter called `name`.
    pub fn index(&self, name: &str) -> Option<usize> {
        self.params.iter().position(|p| p.name == name)
    }

    /// Sets the parameter `name` (panics on an unknown name: a programming error).
    pub fn set(&mut self, name: &str, v: f64) {
        let i = self
            .index(name)
            .unwrap_or_else(|| panic!("no parameter {name}"));
        self.values[i] = v;
    }

    /// The value of parameter `name`.
    pub fn get(&self, name: &str) -> f64 {
        self.values[self
            .index(name)
            .unwrap_or_else(|| panic!("no parameter {name}"))]
    }

    /// The registration: the robot foot frame in the device frame.
    pub fn registration(&self) -> Pose {
        let v = &self.values[REG..REG + 6];
        self.reg0.mul(&Pose {
            r: rot_zyx_deg(v[3], v[4], v[5]),
            p: Vector3::new(v[0], v[1], v[2]),
        })
    }

    /// The tool orientation in the flange frame.
    pub fn tool_r(&self) -> Matrix3<f64> {
        if self.opts.full_pose {
            let v = &self.values[TOOL + 3..TOOL + 6];
            self.tool_r0 * rot_zyx_deg(v[0], v[1], v[2])
        } else {
            self.tool_r0
        }
    }

    /// Folds the registration and tool-orientation increments into their start frames and
    /// sets them to 0; the modelled poses do not change.
    pub fn rebase(&mut self) {
        self.reg0 = self.registration();
        self.tool_r0 = self.tool_r();
        for v in &mut self.values[REG..REG + 6] {
            *v = 0.0;
        }
        if self.opts.full_pose {
            for v in &mut self.values[TOOL + 3..TOOL + 6] {
                *v = 0.0;
            }
        }
    }

    /// The chain of pose `mk` (machine axes, degrees) at the current values.
    pub fn ops(&self, mk: &[f64; 6]) -> Vec<Op> {
        let v = &self.values;
        let mut ops = Vec::with_capacity(40);
        ops.push(Op::fixed(self.reg0));
        for (k, a) in [(0, Axis::X), (1, Axis::Y), (2, Axis::Z)] {
            ops.push(Op::new(Kind::Trans(a), v[REG + k]).dep(REG + k, 1.0));
        }
        for (k, a) in [(3, Axis::Z), (4, Axis::Y), (5, Axis::X)] {
            ops.push(Op::new(Kind::Rot(a), v[REG + k] * DEG_TO_RAD).dep(REG + k, DEG_TO_RAD));
        }
        match self.opts.kind {
            ModelKind::T35 => self.t35_ops(mk, &mut ops),
            ModelKind::Complete | ModelKind::CompleteDh => self.complete_ops(mk, &mut ops),
        }
        for (k, a) in [(0, Axis::X), (1, Axis::Y), (2, Axis::Z)] {
            ops.push(Op::new(Kind::Trans(a), v[TOOL + k]).dep(TOOL + k, 1.0));
        }
        if self.opts.full_pose {
            ops.push(Op::fixed(Pose {
                r: self.tool_r0,
                p: Vector3::zeros(),
            }));
            for (k, a) in [(3, Axis::Z), (4, Axis::Y), (5, Axis::X)] {
                ops.push(Op::new(Kind::Rot(a), v[TOOL + k] * DEG_TO_RAD).dep(TOOL + k, DEG_TO_RAD));
            }
        }
        ops
    }

    /// θ1..θ6 (rad) of the coupling `PM_1·C·(MK + z)` with their dependencies on the
    /// zero-offset and coupling parameters (`zi`, `fi`: indices, `None` when not estimated).
    fn joints(
        &self,
        mk: &[f64; 6],
        z_deg: &[f64; 6],
        f: &[f64; 4],
        zi: Option<usize>,
        fi: Option<usize>,
    ) -> [Op; 6] {
        let pm = self.nominal.pm;
        let m: [f64; 6] = core::array::from_fn(|i| (mk[i] + z_deg[i]) * DEG_TO_RAD);
        let rz = |x: f64| Op::new(Kind::Rot(Axis::Z), x);
        let d = pm * DEG_TO_RAD;
        let mut g = [
            rz(pm * m[0]),
            rz(pm * m[1]),
            rz(pm * (m[2] + f[3] * m[1])),
            rz(pm * m[3]),
            rz(pm * (m[4] + f[0] * m[3])),
            rz(pm * (m[5] + f[1] * m[3] + f[2] * m[4])),
        ];
        if let Some(z) = zi {
            for (i, op) in g.iter_mut().enumerate() {
                *op = op.dep(z + i, d);
            }
            g[2] = g[2].dep(z + 1, d * f[3]);
            g[4] = g[4].dep(z + 3, d * f[0]);
            g[5] = g[5].dep(z + 3, d * f[1]).dep(z + 4, d * f[2]);
        }
        if let Some(fk) = fi {
            g[2] = g[2].dep(fk + 3, pm * m[1]);
            g[4] = g[4].dep(fk, pm * m[3]);
            g[5] = g[5].dep(fk + 1, pm * m[3]).dep(fk + 2, pm * m[4]);
        }
        g
    }

    fn t35_ops(&self, mk: &[f64; 6], ops: &mut Vec<Op>) {
        let v = &self.values;
        let li = self.robot0;
        let zi = li + 7;
        let l = |i: usize| v[li + i - 1];
        let z: [f64; 6] = core::array::from_fn(|i| v[zi + i]);
        let (f, fi) = if self.opts.couplings {
            let fi = zi + 6;
            ([v[fi], v[fi + 1], v[fi + 2], v[fi + 3]], Some(fi))
        } else {
            (self.nominal.f, None)
        };
        let g = self.joints(mk, &z, &f, Some(zi), fi);
        let tz = |x: f64, i: usize, s: f64| Op::new(Kind::Trans(Axis::Z), x).dep(li + i - 1, s);
        let tx = |x: f64, i: usize, s: f64| Op::new(Kind::Trans(Axis::X), x).dep(li + i - 1, s);
        let rx = |x: f64| Op::new(Kind::Rot(Axis::X), x);
        let shift = |mut o: Op, x: f64| {
            o.value += x;
            o
        };
        ops.extend([
            shift(g[0], H),
            tz(l(1), 1, 1.0),
            tx(l(3), 3, 1.0),
            rx(H),
            shift(g[1], H),
            tx(l(2), 2, 1.0),
            g[2],
            tx(l(4), 4, 1.0),
            rx(H),
            shift(g[3], H),
            tz(l(5), 5, 1.0),
            tx(l(6), 6, 1.0),
            rx(H),
            g[4],
            tx(-l(6), 6, -1.0),
            rx(-H),
            g[5],
            tz(l(7), 7, 1.0),
        ]);
    }

    fn complete_ops(&self, mk: &[f64; 6], ops: &mut Vec<Op>) {
        let v = &self.values;
        let n = &self.nominal;
        let g = self.joints(mk, &n.z_deg, &n.f, None, None);
        let theta0 = [H, H, 0.0, H, 0.0, 0.0];
        for i in 0..6 {
            let k = self.robot0 + 4 * i;
            let mut th = g[i].dep(k, DEG_TO_RAD);
            th.value += theta0[i] + v[k] * DEG_TO_RAD;
            ops.push(th);
            let hayati = i == 1 && self.opts.kind == ModelKind::Complete;
            if !hayati {
                ops.push(Op::new(Kind::Trans(Axis::Z), v[k + 1]).dep(k + 1, 1.0));
            }
            ops.push(Op::new(Kind::Trans(Axis::X), v[k + 2]).dep(k + 2, 1.0));
            ops.push(Op::new(Kind::Rot(Axis::X), v[k + 3] * DEG_TO_RAD).dep(k + 3, DEG_TO_RAD));
            if hayati {
                ops.push(Op::new(Kind::Rot(Axis::Y), v[k + 1] * DEG_TO_RAD).dep(k + 1, DEG_TO_RAD));
            }
        }
    }

    /// The modelled TCP frame of pose `mk` in the device frame.
    pub fn predict(&self, mk: &[f64; 6]) -> Pose {
        chain::eval(&self.ops(mk), 0).end
    }

    /// The residuals `model − measured` of every pose (3 or 6 rows a pose; orientation rows
    /// weighted by `ori_weight`) and, when `jac`, their Jacobian over all parameters.
    pub fn residuals(
        &self,
        meas: &[Measurement],
        jac: bool,
    ) -> (DVector<f64>, Option<DMatrix<f64>>) {
        let k = self.opts.rows();
        let n = self.len();
        let mut r = DVector::zeros(meas.len() * k);
        let mut j = jac.then(|| DMatrix::zeros(meas.len() * k, n));
        for (i, m) in meas.iter().enumerate() {
            let e = chain::eval(&self.ops(&m.mk), if jac { n } else { 0 });
            let d = e.end.p - m.p;
            r.rows_mut(i * k, 3).copy_from(&d);
            let r_meas = (k == 6).then(|| m.r.unwrap_or_else(Matrix3::identity));
            if let Some(rm) = &r_meas {
                let w = self.opts.ori_weight;
                let o = chain::rot_residual(&e.end.r, rm) * w;
                r.rows_mut(i * k + 3, 3).copy_from(&o);
            }
            if let Some(j) = j.as_mut() {
                for c in 0..n {
                    j.view_mut((i * k, c), (3, 1)).copy_from(&e.dp[c]);
                    if let Some(rm) = &r_meas {
                        let w = self.opts.ori_weight;
                        let o = chain::rot_residual_rate(&e.end.r, rm, &e.dw[c]) * w;
                        j.view_mut((i * k + 3, c), (3, 1)).copy_from(&o);
                    }
                }
            }
        }
        (r, j)
    }

    /// The position error of every pose (mm): |model − measured|.
    pub fn position_errors(&self, meas: &[Measurement]) -> Vec<f64> {
        meas.iter()
            .map(|m| (self.predict(&m.mk).p - m.p).norm())
            .collect()
    }

    /// The parameters of the T35 machine data this model stands for: for the T35 model its
    /// own; for the complete models the part `TTRAN` can hold (L1 = d1, L3 = a1, L2 = a2,
    /// L4 = a3, L5 = d4, L6 = (a4 − a5)/2, L7 = d6; the joint offsets `dtheta` through the
    /// inverse coupling into zero offsets), the rest (twists, β2, the other d's, a5 + a4, a6)
    /// dropped.
    pub fn t35_update(&self) -> MdUpdate {
        let v = &self.values;
        let r0 = self.robot0;
        let tool_xyz = [v[TOOL], v[TOOL + 1], v[TOOL + 2]];
        let tool_oat = self.opts.full_pose.then(|| oat_deg_of(&self.tool_r()));
        match self.opts.kind {
            ModelKind::T35 => MdUpdate {
                l: core::array::from_fn(|i| v[r0 + i]),
                z_deg: core::array::from_fn(|i| v[r0 + 7 + i]),
                f: self
                    .opts
                    .couplings
                    .then(|| core::array::from_fn(|i| v[r0 + 13 + i])),
                tool_xyz,
                tool_oat,
            },
            ModelKind::Complete | ModelKind::CompleteDh => {
                let j = |i: usize, c: usize| v[r0 + 4 * (i - 1) + c];
                let (d, a) = (|i| j(i, 1), |i| j(i, 2));
                // dtheta = PM_1·C·dz with C unit lower triangular: solve forwards (degrees).
                let pm = self.nominal.pm;
                let f = self.nominal.f;
                let t: [f64; 6] = core::array::from_fn(|i| pm * j(i + 1, 0));
                let mut dz = [0.0; 6];
                dz[0] = t[0];
                dz[1] = t[1];
                dz[2] = t[2] - f[3] * dz[1];
                dz[3] = t[3];
                dz[4] = t[4] - f[0] * dz[3];
                dz[5] = t[5] - f[1] * dz[3] - f[2] * dz[4];
                MdUpdate {
                    l: [d(1), a(2), a(1), a(3), d(4), 0.5 * (a(4) - a(5)), d(6)],
                    z_deg: core::array::from_fn(|i| self.nominal.z_deg[i] + dz[i]),
                    f: None,
                    tool_xyz,
                    tool_oat,
                }
            }
        }
    }

    /// This complete model (its options and nominal kept) at the values the T35 model `t35`
    /// stands for: the registration frame and the tool of `t35`, the DH lengths and twists of
    /// its L1..L7 ([`dh_nominal`]), the joint offsets its zero offsets make through the
    /// coupling (`dθ = PM_1·C·(z − z_nominal)`), β2 and the DH errors T35 cannot hold 0. It
    /// predicts what `t35` predicts (the staged start of the complete model: the T35 solution
    /// first, then the errors beyond it). For a T35 model, a copy of `self`.
    pub fn complete_from_t35(&self, t35: &Model) -> Model {
        let mut m = self.clone();
        if self.opts.kind == ModelKind::T35 {
            return m;
        }
        let u = t35.t35_update();
        m.reg0 = t35.registration();
        for v in &mut m.values[REG..REG + 6] {
            *v = 0.0;
        }
        for i in 0..3 {
            m.values[TOOL + i] = u.tool_xyz[i];
        }
        if m.opts.full_pose {
            m.tool_r0 = t35.tool_r();
            for v in &mut m.values[TOOL + 3..TOOL + 6] {
                *v = 0.0;
            }
        }
        let (d, a, al) = dh_nominal(&u.l);
        let n = &self.nominal;
        let dz: [f64; 6] = core::array::from_fn(|i| u.z_deg[i] - n.z_deg[i]);
        let f = n.f;
        let c = [
            dz[0],
            dz[1],
            dz[2] + f[3] * dz[1],
            dz[3],
            dz[4] + f[0] * dz[3],
            dz[5] + f[1] * dz[3] + f[2] * dz[4],
        ];
        for i in 0..6 {
            let k = self.robot0 + 4 * i;
            m.values[k] = n.pm * c[i];
            let hayati = i == 1 && self.opts.kind == ModelKind::Complete;
            m.values[k + 1] = if hayati { 0.0 } else { d[i] };
            m.values[k + 2] = a[i];
            m.values[k + 3] = al[i];
        }
        m
    }

    /// The T35 model with the values of `u` and this model's registration.
    pub fn t35_of(&self, u: &MdUpdate) -> Model {
        let mut nom = self.nominal;
        if let Some(o) = u.tool_oat {
            nom.tool_r = rot_oat_deg(o);
        }
        let mut opts = ModelOpts::new(ModelKind::T35);
        opts.full_pose = self.opts.full_pose;
        opts.ori_weight = self.opts.ori_weight;
        opts.couplings = u.f.is_some();
        let mut m = Model::new(opts, &nom);
        m.reg0 = self.registration();
        for i in 0..7 {
            m.set(&format!("L{}", i + 1), u.l[i]);
        }
        for i in 0..6 {
            m.set(&format!("z{}", i + 1), u.z_deg[i]);
        }
        if let Some(f) = u.f {
            for i in 0..4 {
                m.set(&format!("F{}", i + 1), f[i]);
            }
        }
        for i in 0..3 {
            m.values[TOOL + i] = u.tool_xyz[i];
        }
        m
    }
}

/// The DH table of spec §2 ([`rho3_t35::dk::Arm::dh_table`]) as absolute values: d_i, a_i
/// (mm), α_i (deg).
pub fn dh_nominal(l: &[f64; 7]) -> ([f64; 6], [f64; 6], [f64; 6]) {
    let arm = rho3_t35::dk::Arm::from_array([l[0], l[1], l[2], l[3], l[4], l[5], l[6], 0.0]);
    let t = arm.dh_table();
    (t.map(|r| r.d), t.map(|r| r.a), t.map(|r| r.alpha_deg))
}

/// `Rz(a)·Ry(b)·Rx(c)`, degrees.
fn rot_zyx_deg(a: f64, b: f64, c: f64) -> Matrix3<f64> {
    rot_oat_deg([a, b, c])
}

/// What a calibration changes in the T35 machine data.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MdUpdate {
    /// L1..L7 (mm).
    pub l: [f64; 7],
    /// `[zero] offset_deg`.
    pub z_deg: [f64; 6],
    /// F1..F4 when estimated.
    pub f: Option<[f64; 4]>,
    /// `tool.xyz_mm`.
    pub tool_xyz: [f64; 3],
    /// `tool.oat_deg` when estimated (full poses).
    pub tool_oat: Option<[f64; 3]>,
}

#[cfg(test)]
mod tests {
    use super::*;
    use rho3_t35::{REALFELD, T35};

    fn md() -> MachineData {
        let mut md = rho3_md::parse_str(
            &std::fs::read_to_string(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/../../fixtures/md/piap_zero.toml"
            ))
            .unwrap(),
            "piap_zero.toml",
        )
        .unwrap();
        md.base.xyz_mm = [0.0; 3];
        md.base.oat_deg = [0.0; 3];
        md
    }

    fn poses() -> Vec<[f64; 6]> {
        (0..40)
            .map(|k| {
                let f = k as f64;
                [
                    (f * 37.0) % 300.0 - 150.0,
                    (f * 23.0) % 100.0 - 50.0,
                    (f * 41.0) % 140.0 - 90.0,
                    (f * 53.0) % 340.0 - 170.0,
                    20.0 + (f * 17.0) % 90.0,
                    (f * 61.0) % 340.0 - 170.0,
                ]
            })
            .collect()
    }

    /// The T35 chain at nominal values is the core's VTRAN (zero offsets, coupling, PM_1 −1,
    /// tool), and the complete chain at its nominal values is the same.
    #[test]
    fn nominal_chains_are_the_cores_vtran() {
        let md = md();
        let mut t35 = T35::default();
        md.install(&mut t35, 1).unwrap();
        let nom = Nominal::from_md(&md);
        for kind in [ModelKind::T35, ModelKind::Complete, ModelKind::CompleteDh] {
            let mut o = ModelOpts::new(kind);
            o.full_pose = true;
            let m = Model::new(o, &nom);
            for mk in poses() {
                let mut a: REALFELD = [0.0; 20];
                a[..6].copy_from_slice(&mk);
                let mut rk: REALFELD = [0.0; 20];
                t35.vtranp35(&a, &mut rk, 1).unwrap();
                let p = m.predict(&mk);
                let d = (p.p - Vector3::new(rk[0], rk[1], rk[2])).norm();
                assert!(d < 1e-9, "{kind:?} {mk:?}: position off by {d} mm");
                let r = rot_oat_deg([rk[3], rk[4], rk[5]]);
                assert!((p.r - r).norm() < 1e-12, "{kind:?} {mk:?}: orientation");
            }
        }
    }

    fn meas_of(m: &Model, shift: f64) -> Vec<Measurement> {
        poses()
            .iter()
            .enumerate()
            .map(|(i, mk)| {
                let p = m.predict(mk);
                Measurement {
                    id: format!("p{i}"),
                    line: i + 2,
                    mk: *mk,
                    p: p.p + Vector3::new(shift, -shift, 0.5 * shift),
                    r: Some(chain::rot(Axis::X, 0.01 * shift) * p.r),
                }
            })
            .collect()
    }

    /// The analytic Jacobian of every model equals central differences, away from the
    /// solution (non-zero residuals), positions and full poses, couplings estimated.
    #[test]
    fn analytic_jacobian_equals_finite_differences() {
        let nom = Nominal::from_md(&md());
        for kind in [ModelKind::T35, ModelKind::Complete, ModelKind::CompleteDh] {
            for full in [false, true] {
                let mut o = ModelOpts::new(kind);
                o.full_pose = full;
                o.couplings = true;
                let mut m = Model::new(o, &nom);
                m.reg0 = Pose {
                    r: rot_oat_deg([30.0, -10.0, 5.0]),
                    p: Vector3::new(2000.0, -500.0, 300.0),
                };
                let meas = meas_of(&m, 1.5);
                // Move every value off nominal so that no derivative vanishes by symmetry.
                for (i, v) in m.values.iter_mut().enumerate() {
                    *v += 0.01 * (i as f64 + 1.0).sin();
                }
                let (_, j) = m.residuals(&meas, true);
                let j = j.unwrap();
                let mut worst: f64 = 0.0;
                for c in 0..m.len() {
                    let h = if m.params[c].unit == Unit::One {
                        1e-7
                    } else {
                        1e-5
                    };
                    let (mut a, mut b) = (m.clone(), m.clone());
                    a.values[c] += h;
                    b.values[c] -= h;
                    let fd =
                        (a.residuals(&meas, false).0 - b.residuals(&meas, false).0) / (2.0 * h);
                    let an = j.column(c);
                    let scale = an.norm().max(1.0);
                    let err = (fd - an).norm() / scale;
                    worst = worst.max(err);
                    assert!(
                        err < 1e-6,
                        "{kind:?} full {full}: column {} ({}): |fd - analytic|/|analytic| = {err:e}",
                        c,
                        m.params[c].name
                    );
                }
                println!("{kind:?} full {full}: worst relative deviation {worst:e}");
            }
        }
    }

    #[test]
    fn rebase_keeps_the_poses_and_projection_round_trips() {
        let nom = Nominal::from_md(&md());
        let mut o = ModelOpts::new(ModelKind::Complete);
        o.full_pose = true;
        let mut m = Model::new(o, &nom);
        m.set("reg.x", 10.0);
        m.set("reg.rz", 3.0);
        m.set("tool.ry", -2.0);
        m.set("dtheta3", 0.2);
        m.set("dtheta5", -0.1);
        m.set("a2", m.get("a2") + 0.7);
        let before = m.predict(&[10.0, 20.0, 30.0, 40.0, 50.0, 60.0]);
        m.rebase();
        let after = m.predict(&[10.0, 20.0, 30.0, 40.0, 50.0, 60.0]);
        assert!((before.p - after.p).norm() < 1e-9 && (before.r - after.r).norm() < 1e-13);
        // The staged start of the complete model predicts what the T35 model does.
        let mut t35 = Model::new(
            {
                let mut o = ModelOpts::new(ModelKind::T35);
                o.full_pose = true;
                o
            },
            &nom,
        );
        t35.reg0 = m.reg0;
        t35.set("L2", t35.get("L2") + 0.8);
        t35.set("L6", t35.get("L6") - 0.3);
        t35.set("z3", t35.get("z3") + 0.05);
        t35.set("z5", t35.get("z5") - 0.04);
        t35.set("tool.x", 55.0);
        t35.set("tool.ry", 1.5);
        let staged = m.complete_from_t35(&t35);
        for mk in poses() {
            let (a, b) = (t35.predict(&mk), staged.predict(&mk));
            assert!(
                (a.p - b.p).norm() < 1e-9,
                "staged start {mk:?}: {}",
                (a.p - b.p).norm()
            );
            assert!((a.r - b.r).norm() < 1e-12, "staged start {mk:?}");
        }
        // With only T35-representable errors the projection is exact.
        let t = m.t35_of(&m.t35_update());
        for mk in poses() {
            let (a, b) = (m.predict(&mk), t.predict(&mk));
            assert!((a.p - b.p).norm() < 1e-9, "{mk:?}");
            assert!((a.r - b.r).norm() < 1e-12, "{mk:?}");
        }
    }
}
