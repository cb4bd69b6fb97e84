//! The Bosch rho3 record layout of appendix 2, as `#[repr(C)]` mirrors.
//!
//! Free Pascal 3.2 with `{$PACKRECORDS C}` is the reference: `REAL` = `f64`, `INTEGER` and
//! `WORD` = `i16`, `BYTE` = `i8` (the seed declares `BYTE = -128..127`), `BOOLEAN` = one byte.
//! Pascal arrays are 1-based, these are 0-based: `MAT[1,1]` is `MAT[0][0]`.
//!
//! Every `RECORD CASE` becomes a `union`. So that the core can read them without `unsafe`,
//! every case is padded by explicit filler fields (`FILL_*`) to the full size of its union,
//! and zerocopy transmutes between a union and its cases. The fillers change no offset: they
//! sit where Free Pascal leaves padding or after the last field of a case.
//!
//! Every size and offset is pinned at compile time below and compared field by field with the
//! Pascal layout dump (`pascal_ref/t35_layout.pas`) by the test suite.
#![allow(non_snake_case, non_camel_case_types)]

use zerocopy::{FromBytes, FromZeros, Immutable, IntoBytes, KnownLayout};

/// `MAX_ACHS`: the number of axes a `REALFELD` holds.
pub const MAX_ACHS: usize = 20;
/// `MAX_ARMLANG`: the number of arm lengths (and coupling factors) in a `TARM_VEKTOR`.
pub const MAX_ARMLANG: usize = 8;
/// `MAX_KIN`: the number of kinematics slots in `FTRAFO_GLOBAL` (KIN 1..10).
pub const MAX_KIN: usize = 10;

/// `BYTEFELD = ARRAY [1..MAX_ACHS] OF BYTE`.
pub type BYTEFELD = [i8; MAX_ACHS];
/// `KORRFELD = ARRAY [1..6] OF REAL`: a tool correction x, y, z (mm), O, A, T (degrees).
pub type KORRFELD = [f64; 6];
/// `RAUMFELD = ARRAY [1..6] OF REAL`: a frame x, y, z (mm), O, A, T (degrees).
pub type RAUMFELD = [f64; 6];
/// `REALFELD = ARRAY [1..MAX_ACHS] OF REAL`: machine axes (MK) or space coordinates (RK).
pub type REALFELD = [f64; MAX_ACHS];

/// View 1 of `TDREH_MATRIX`: the elements `E11 … E33`, row by row.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, FromBytes, IntoBytes, KnownLayout, Immutable)]
pub struct TDREH_E {
    /// Row 1, column 1.
    pub E11: f64,
    /// Row 1, column 2.
    pub E12: f64,
    /// Row 1, column 3.
    pub E13: f64,
    /// Row 2, column 1.
    pub E21: f64,
    /// Row 2, column 2.
    pub E22: f64,
    /// Row 2, column 3.
    pub E23: f64,
    /// Row 3, column 1.
    pub E31: f64,
    /// Row 3, column 2.
    pub E32: f64,
    /// Row 3, column 3.
    pub E33: f64,
}

/// View 2 of `TDREH_MATRIX`: sines, cosines and angles of three rotations.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, FromBytes, IntoBytes, KnownLayout, Immutable)]
pub struct TDREH_SINCOS {
    /// Sine of angle 1.
    pub SIN1: f64,
    /// Sine of angle 2.
    pub SIN2: f64,
    /// Sine of angle 3.
    pub SIN3: f64,
    /// Cosine of angle 1.
    pub COS1: f64,
    /// Cosine of angle 2.
    pub COS2: f64,
    /// Cosine of angle 3.
    pub COS3: f64,
    /// Angle 1 (rad).
    pub WIN1: f64,
    /// Angle 2 (rad).
    pub WIN2: f64,
    /// Angle 3 (rad).
    pub WIN3: f64,
}

/// View 3 of `TDREH_MATRIX`: the rotation sines and cosines under their other names.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, FromBytes, IntoBytes, KnownLayout, Immutable)]
pub struct TDREH_DREH {
    /// Sine of rotation 1.
    pub DREH1_SIN: f64,
    /// Sine of rotation 2.
    pub DREH2_SIN: f64,
    /// Sine of rotation 3.
    pub DREH3_SIN: f64,
    /// Cosine of rotation 1.
    pub DREH1_COS: f64,
    /// Cosine of rotation 2.
    pub DREH2_COS: f64,
    /// Cosine of rotation 3.
    pub DREH3_COS: f64,
    /// Spare 1.
    pub SCW1: f64,
    /// Spare 2.
    pub SCW2: f64,
    /// Spare 3.
    pub SCW3: f64,
}

/// `TDREH_MATRIX = RECORD CASE BYTE OF 0..3`: a 3×3 rotation matrix and its other views.
#[repr(C)]
#[derive(Clone, Copy, FromBytes, IntoBytes, KnownLayout, Immutable)]
pub union TDREH_MATRIX {
    /// Case 0: `MAT[1..3, 1..3]`, row-major.
    pub MAT: [[f64; 3]; 3],
    /// Case 1: `E11 … E33`.
    pub E: TDREH_E,
    /// Case 2: `SIN1 … WIN3`.
    pub SC: TDREH_SINCOS,
    /// Case 3: `DREH1_SIN … SCW3`.
    pub DREH: TDREH_DREH,
}

impl TDREH_MATRIX {
    /// The identity matrix.
    pub const IDENTITY: Self = Self::from_mat([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);

    /// Builds the record from case 0.
    pub const fn from_mat(m: [[f64; 3]; 3]) -> Self {
        Self { MAT: m }
    }
    /// Case 0, `MAT`.
    pub fn mat(&self) -> &[[f64; 3]; 3] {
        zerocopy::transmute_ref!(self)
    }
    /// Case 0, `MAT`, for writing.
    pub fn mat_mut(&mut self) -> &mut [[f64; 3]; 3] {
        zerocopy::transmute_mut!(self)
    }
    /// Case 1, `E11 … E33`.
    pub fn e(&self) -> &TDREH_E {
        zerocopy::transmute_ref!(self)
    }
    /// Case 2, `SIN1 … WIN3`.
    pub fn sc(&self) -> &TDREH_SINCOS {
        zerocopy::transmute_ref!(self)
    }
    /// Case 2, `SIN1 … WIN3`, for writing.
    pub fn sc_mut(&mut self) -> &mut TDREH_SINCOS {
        zerocopy::transmute_mut!(self)
    }
}

impl core::fmt::Debug for TDREH_MATRIX {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("TDREH_MATRIX")
            .field("MAT", self.mat())
            .finish()
    }
}

/// View 1 of `TPOS_VEKTOR`: `V1, V2, V3`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, FromBytes, IntoBytes, KnownLayout, Immutable)]
pub struct TPOS_V {
    /// x (mm).
    pub V1: f64,
    /// y (mm).
    pub V2: f64,
    /// z (mm).
    pub V3: f64,
}

/// View 2 of `TPOS_VEKTOR`: `GR1, GR2, GR3`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, FromBytes, IntoBytes, KnownLayout, Immutable)]
pub struct TPOS_GR {
    /// Component 1.
    pub GR1: f64,
    /// Component 2.
    pub GR2: f64,
    /// Component 3.
    pub GR3: f64,
}

/// `TPOS_VEKTOR = RECORD CASE BYTE OF 0..2`: a position vector (mm).
#[repr(C)]
#[derive(Clone, Copy, FromBytes, IntoBytes, KnownLayout, Immutable)]
pub union TPOS_VEKTOR {
    /// Case 0: `VEC[1..3]`.
    pub VEC: [f64; 3],
    /// Case 1: `V1, V2, V3`.
    pub V: TPOS_V,
    /// Case 2: `GR1, GR2, GR3`.
    pub GR: TPOS_GR,
}

impl TPOS_VEKTOR {
    /// The zero vector.
    pub const ZERO: Self = Self { VEC: [0.0; 3] };
    /// Case 0, `VEC`.
    pub fn vec(&self) -> &[f64; 3] {
        zerocopy::transmute_ref!(self)
    }
    /// Case 0, `VEC`, for writing.
    pub fn vec_mut(&mut self) -> &mut [f64; 3] {
        zerocopy::transmute_mut!(self)
    }
    /// Case 1, `V1, V2, V3`.
    pub fn v(&self) -> &TPOS_V {
        zerocopy::transmute_ref!(self)
    }
}

impl core::fmt::Debug for TPOS_VEKTOR {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("TPOS_VEKTOR")
            .field("VEC", self.vec())
            .finish()
    }
}

/// View 1 of `TARM_VEKTOR`: the arm lengths `L1 … L8` (mm).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, FromBytes, IntoBytes, KnownLayout, Immutable)]
pub struct TARM_L {
    /// Base height along axis 1 (spec extension; seed: 0).
    pub L1: f64,
    /// Lower arm, axis 2 to axis 3.
    pub L2: f64,
    /// Shoulder offset, axis 1 to axis 2.
    pub L3: f64,
    /// Forearm offset along x3.
    pub L4: f64,
    /// Forearm length along axis 4.
    pub L5: f64,
    /// Eccentricity of axis 5.
    pub L6: f64,
    /// Flange distance along axis 6 (spec extension; seed: 0).
    pub L7: f64,
    /// Unused; must be 0.
    pub L8: f64,
}

/// View 2 of `TARM_VEKTOR`: the coupling factors `F1 … F8` (dimensionless).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, FromBytes, IntoBytes, KnownLayout, Immutable)]
pub struct TARM_F {
    /// MK5 += F1·MK4.
    pub F1: f64,
    /// MK6 += F2·MK4.
    pub F2: f64,
    /// MK6 += F3·MK5.
    pub F3: f64,
    /// MK3 += F4·MK2.
    pub F4: f64,
    /// Unused.
    pub F5: f64,
    /// Unused.
    pub F6: f64,
    /// Unused.
    pub F7: f64,
    /// Unused.
    pub F8: f64,
}

/// `TARM_VEKTOR = RECORD CASE BYTE OF 0..2`: arm lengths or coupling factors.
#[repr(C)]
#[derive(Clone, Copy, FromBytes, IntoBytes, KnownLayout, Immutable)]
pub union TARM_VEKTOR {
    /// Case 0: `VEC[1..MAX_ARMLANG]`.
    pub VEC: [f64; MAX_ARMLANG],
    /// Case 1: `L1 … L8`.
    pub L: TARM_L,
    /// Case 2: `F1 … F8`.
    pub F: TARM_F,
}

impl TARM_VEKTOR {
    /// All zero.
    pub const ZERO: Self = Self {
        VEC: [0.0; MAX_ARMLANG],
    };
    /// Case 0, `VEC`.
    pub fn vec(&self) -> &[f64; MAX_ARMLANG] {
        zerocopy::transmute_ref!(self)
    }
    /// Case 0, `VEC`, for writing.
    pub fn vec_mut(&mut self) -> &mut [f64; MAX_ARMLANG] {
        zerocopy::transmute_mut!(self)
    }
    /// Case 1, `L1 … L8`.
    pub fn l(&self) -> &TARM_L {
        zerocopy::transmute_ref!(self)
    }
    /// Case 2, `F1 … F8`.
    pub fn f(&self) -> &TARM_F {
        zerocopy::transmute_ref!(self)
    }
}

impl core::fmt::Debug for TARM_VEKTOR {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("TARM_VEKTOR")
            .field("VEC", self.vec())
            .finish()
    }
}

/// `THOMO_TRAMA`: a homogeneous frame, orientation `ORI` and position `POS` (mm).
#[repr(C)]
#[derive(Clone, Copy, Debug, FromBytes, IntoBytes, KnownLayout, Immutable)]
pub struct THOMO_TRAMA {
    /// Orientation.
    pub ORI: TDREH_MATRIX,
    /// Position (mm).
    pub POS: TPOS_VEKTOR,
}

impl THOMO_TRAMA {
    /// The identity frame.
    pub const IDENTITY: Self = Self {
        ORI: TDREH_MATRIX::IDENTITY,
        POS: TPOS_VEKTOR::ZERO,
    };
}

/// `TTRAN`: the machine data of one kinematics, as the controller hands it to the trafo.
///
/// Project mapping of the seed's reserve bytes (the seed does not say where these come from):
/// `RESERV1_BYTE` carries `PM_1` (+1 or −1), `RESERV2_BYTE` carries `AXANZ` (6..20).
#[repr(C)]
#[derive(Clone, Copy, Debug, FromBytes, IntoBytes, KnownLayout, Immutable)]
pub struct TTRAN {
    /// Robot type; 35 for this transformation.
    pub RTYP: i8,
    /// `GK_ERLAUBT`: copied into the slot.
    pub GK_ERLAUBT: i8,
    /// Project use: `PM_1`, +1 or −1.
    pub RESERV1_BYTE: i8,
    /// Project use: `AXANZ`, the number of axes, 6..20.
    pub RESERV2_BYTE: i8,
    /// Free Pascal's padding before the first `REAL`.
    pub FILL_1: [u8; 4],
    /// Robot foot in the RKS: x, y, z (mm), O, A, T (degrees).
    pub RK_OFFSET: RAUMFELD,
    /// TCP in the flange frame: x, y, z (mm), O, A, T (degrees).
    pub FLANSCH_KORR: KORRFELD,
    /// Arm lengths L1..L8 (mm).
    pub ACHS_LANG: TARM_VEKTOR,
    /// Coupling factors F1..F8.
    pub KOPPL_FAKTOR: TARM_VEKTOR,
    /// `RKS_ZUORD[1..6]`: copied, unused by T35.
    pub RKS_ZUORD: [i8; 6],
    /// `RESERVE[7..16]`.
    pub RESERVE: [i8; 10],
}

impl TTRAN {
    /// An all-zero record.
    pub fn zeroed() -> TTRAN {
        FromZeros::new_zeroed()
    }

    /// A T35 record from arm lengths L1..L7 (mm), coupling factors F1..F4, `PM_1` and `AXANZ`,
    /// with no base offset and no tool.
    pub fn t35(l: [f64; 7], f: [f64; 4], pm_1: i8, axanz: i8) -> TTRAN {
        let mut t = TTRAN::zeroed();
        t.RTYP = crate::consts::RTYP_T35;
        t.RESERV1_BYTE = pm_1;
        t.RESERV2_BYTE = axanz;
        t.ACHS_LANG.vec_mut()[..7].copy_from_slice(&l);
        t.KOPPL_FAKTOR.vec_mut()[..4].copy_from_slice(&f);
        t
    }
}

/// Case 0 of the `RTYP` part: `LOC_RESERVE[1..64]`.
#[repr(C)]
#[derive(Clone, Copy, Debug, FromBytes, IntoBytes, KnownLayout, Immutable)]
pub struct TVAR_0 {
    /// `LOC_RESERVE[1..64] OF INTEGER`.
    pub LOC_RESERVE: [i16; 64],
    /// Filler to the union's size.
    pub FILL_END: [u8; 184],
}

/// Case 3 of the `RTYP` part: gantry.
#[repr(C)]
#[derive(Clone, Copy, Debug, FromBytes, IntoBytes, KnownLayout, Immutable)]
pub struct TVAR_3 {
    /// `GANTRY :BYTEFELD`.
    pub GANTRY: BYTEFELD,
    /// Free Pascal's padding.
    pub FILL_1: [u8; 4],
    /// `GANTRY_FAK :REALFELD`.
    pub GANTRY_FAK: REALFELD,
    /// Filler to the union's size.
    pub FILL_END: [u8; 128],
}

/// Cases 10, 11, 60, 70, 71, 94 of the `RTYP` part.
#[repr(C)]
#[derive(Clone, Copy, Debug, FromBytes, IntoBytes, KnownLayout, Immutable)]
pub struct TVAR_10 {
    /// Tolerance for the singular position.
    pub TOLERANZ: f64,
    /// Coupling of MK4 with MK1, MK2 (inverse).
    pub KOPPLUNG_4_12: f64,
    /// Tolerance, arm 1,2 folded.
    pub TOL_EINGEKLAFFT: f64,
    /// Tolerance, arm 1,2 stretched.
    pub TOL_AUSGESTRECKT: f64,
    /// Filler to the union's size.
    pub FILL_END: [u8; 280],
}

/// Cases 14..17 of the `RTYP` part.
#[repr(C)]
#[derive(Clone, Copy, Debug, FromBytes, IntoBytes, KnownLayout, Immutable)]
pub struct TVAR_14 {
    /// `A02` (`LOC_RESERVE[1..9]`).
    pub A02: TDREH_MATRIX,
    /// `MK_KOEFF`.
    pub MK_KOEFF: TDREH_MATRIX,
    /// `INV_MK_KOEFF`.
    pub INV_MK_KOEFF: TDREH_MATRIX,
    /// `INV_A_MK4`.
    pub INV_A_MK4: TDREH_MATRIX,
    /// `MK_B`.
    pub MK_B: TPOS_VEKTOR,
}

/// Case 34 of the `RTYP` part, which T35 uses, with this project's documented extension.
///
/// The first nine fields are the seed's; their meaning for the PIAP geometry is in
/// `docs/kinematics.md`. The fields from `TOL_POS` on are this project's, in space the seed's
/// union leaves free, and are mirrored by the Pascal reference.
#[repr(C)]
#[derive(Clone, Copy, Debug, FromBytes, IntoBytes, KnownLayout, Immutable)]
pub struct TVAR_34 {
    /// Forearm length from axis 3 to the wrist point, `sqrt(L4² + L5²)` (mm).
    pub L56: f64,
    /// `L2²` (mm²).
    pub L2Q: f64,
    /// `L56²` (mm²).
    pub L3Q: f64,
    /// `2·L2` (mm).
    pub L2_MAL_2: f64,
    /// Sign of all axes, +1 or −1.
    pub PM_1: i8,
    /// Free Pascal's padding.
    pub FILL_1: [u8; 7],
    /// Tolerance on `LHW_QUAD`: unused by the PIAP geometry (code 5 is reserved).
    pub EPS_LHW: f64,
    /// Reach tolerance used by the last RTRAN call (dimensionless, on the elbow sine).
    pub EPS_RELI: f64,
    /// Reach tolerance at the folded arm (dimensionless, on the elbow sine).
    pub EPS_EINGEKLAFFT: f64,
    /// Reach tolerance at the stretched arm (dimensionless, on the elbow sine).
    pub EPS_AUSGESTRECKT: f64,
    /// Extension: IK stops when the TCP position error is at most this (mm).
    pub TOL_POS: f64,
    /// Extension: |sin θ5| at or below which the wrist is singular (dimensionless).
    pub EPS_WRIST: f64,
    /// Extension: distance of the wrist point from axis 1 at or below which θ1 is kept (mm).
    pub EPS_AXIS1: f64,
    /// Extension: distance of the wrist point from axis 2 at or below which RTRAN fails with
    /// code 4 (mm).
    pub EPS_AXIS2: f64,
    /// Extension: |cos A| at or below which O, A, T are singular (dimensionless).
    pub EPS_CA: f64,
    /// Extension: elbow angle offset `atan2(L4, L5)` (rad).
    pub GAMMA: f64,
    /// Extension: the most the wrist point can lie from the flange, `L7 + 2·L6` (mm).
    pub R_WRIST: f64,
    /// Extension: iteration bound of the IK per start (outer iterations); an RTRAN call
    /// makes at most two starts, so at most 2·MAX_ITER; a fallback to every solution adds
    /// the Newton evaluations of each polished root (`rtran_iteration_bound`).
    pub MAX_ITER: i16,
    /// Extension: outer iterations used by the last RTRAN call.
    pub IK_ITER: i16,
    /// Free Pascal's padding.
    pub FILL_2: [u8; 4],
    /// Extension: zero offsets z1..z6 of the axes (rad), `[zero] offset_deg` of the machine
    /// data: the DH joint variables use `MK_i + z_i` in place of `MK_i` before the coupling,
    /// and RTRAN removes them after the decoupling. Zero after `TRAFO_INIT35`.
    pub ZERO_OFS: [f64; 6],
    /// Filler to the union's size.
    pub FILL_END: [u8; 128],
}

/// Cases 80..82 of the `RTYP` part: gripper with a unit matrix as orientation.
#[repr(C)]
#[derive(Clone, Copy, Debug, FromBytes, IntoBytes, KnownLayout, Immutable)]
pub struct TVAR_80 {
    /// `EINHEITS_GR`.
    pub EINHEITS_GR: THOMO_TRAMA,
    /// Filler to the union's size.
    pub FILL_END: [u8; 216],
}

/// Cases 91..93 of the `RTYP` part.
#[repr(C)]
#[derive(Clone, Copy, Debug, FromBytes, IntoBytes, KnownLayout, Immutable)]
pub struct TVAR_91 {
    /// Coordinate definition via `KOPPL.F1`.
    pub MK_RK_DEF: i8,
    /// Filler to the union's size.
    pub FILL_END: [u8; 311],
}

/// The `CASE RTYP :BYTE OF` part of `TTRAFO_GLOBAL`.
#[repr(C)]
#[derive(Clone, Copy, FromBytes, IntoBytes, KnownLayout, Immutable)]
pub union TTRAFO_VARIANT {
    /// Case 0.
    pub V0: TVAR_0,
    /// Case 3.
    pub V3: TVAR_3,
    /// Cases 10, 11, 60, 70, 71, 94.
    pub V10: TVAR_10,
    /// Cases 14..17.
    pub V14: TVAR_14,
    /// Case 34, used by T35.
    pub V34: TVAR_34,
    /// Cases 80..82.
    pub V80: TVAR_80,
    /// Cases 91..93.
    pub V91: TVAR_91,
}

impl TTRAFO_VARIANT {
    /// Case 34.
    pub fn v34(&self) -> &TVAR_34 {
        zerocopy::transmute_ref!(self)
    }
    /// Case 34, for writing.
    pub fn v34_mut(&mut self) -> &mut TVAR_34 {
        zerocopy::transmute_mut!(self)
    }
    /// Case 0.
    pub fn v0(&self) -> &TVAR_0 {
        zerocopy::transmute_ref!(self)
    }
}

impl core::fmt::Debug for TTRAFO_VARIANT {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("TTRAFO_VARIANT")
            .field("V34", self.v34())
            .finish()
    }
}

/// `TTRAFO_GLOBAL`: the state of one kinematics slot.
#[repr(C)]
#[derive(Clone, Copy, Debug, FromZeros, KnownLayout, Immutable)]
pub struct TTRAFO_GLOBAL {
    /// Semaphore of the slot (unused by T35).
    pub SEMA_TRAFO: bool,
    /// Spare (`RE_LI`).
    pub DUMMY: i16,
    /// Result of the last call on this slot: 0 or a `TRANS_ERR` code.
    pub TRANS_ERR: i16,
    /// Error of the base coordinates (unused by T35).
    pub GK_ERR: i16,
    /// Sines and cosines exported by the last VTRAN (θ1..θ3 as `SIN1..3`, `COS1..3`, `WIN1..3`).
    pub SINCOS_EXPORT: TDREH_MATRIX,
    /// Address of the base zero point (unused by T35).
    pub NULLPKT_GK_ADR: i16,
    /// Address of the old RK values (unused by T35).
    pub ALTE_RK_ADR: i16,
    /// Tool frame: TCP in the flange frame.
    pub G_MATRIX: THOMO_TRAMA,
    /// Inverse of `G_MATRIX`.
    pub IG_MATRIX: THOMO_TRAMA,
    /// Number of axes, 6..20.
    pub AXANZ: i16,
    /// Spare index.
    pub AIND: i16,
    /// Spare index.
    pub AIND_M1: i16,
    /// Arm lengths L1..L8 (mm).
    pub ARM: TARM_VEKTOR,
    /// Coupling factors F1..F8.
    pub KOPPL: TARM_VEKTOR,
    /// Base offset x (mm), as in `RK_OFFSET`.
    pub X0: f64,
    /// Base offset y (mm).
    pub Y0: f64,
    /// Base offset z (mm).
    pub Z0: f64,
    /// Base orientation O (rad).
    pub O10: f64,
    /// Base orientation A (rad).
    pub O20: f64,
    /// Base orientation T (rad).
    pub O30: f64,
    /// Sines and cosines of the base orientation O, A, T.
    pub SICO: TDREH_MATRIX,
    /// Copied from `TTRAN.GK_ERLAUBT`.
    pub GK_ERLAUBT: i8,
    /// Spare.
    pub RKS_ORI: i8,
    /// Spare.
    pub RKS_POS: i8,
    /// Spare.
    pub DUM2_BY4: i8,
    /// Base frame: robot foot in the RKS.
    pub RKSYS: THOMO_TRAMA,
    /// Inverse of `RKSYS`.
    pub I_RKSYS: THOMO_TRAMA,
    /// `RK_OFFSET` as given (mm, degrees).
    pub RKSYS_VEC: KORRFELD,
    /// sin of the base A.
    pub RKS_SA: f64,
    /// cos of the base A.
    pub RKS_CA: f64,
    /// Robot type of the slot; 35 once `TRAFO_INIT35` succeeded, 0 before.
    pub RTYP: i8,
    /// The `CASE RTYP OF` part.
    pub VAR: TTRAFO_VARIANT,
}

impl TTRAFO_GLOBAL {
    /// A slot as the controller's zeroed memory holds it: not initialised.
    pub fn zeroed() -> Self {
        FromZeros::new_zeroed()
    }
}

impl Default for TTRAFO_GLOBAL {
    fn default() -> Self {
        Self::zeroed()
    }
}

/// `FTRAFO_GLOBAL = ARRAY [1..MAX_KIN] OF TTRAFO_GLOBAL`.
pub type FTRAFO_GLOBAL = [TTRAFO_GLOBAL; MAX_KIN];

/// Pins a size and a list of field offsets at compile time.
macro_rules! pin_layout {
    ($t:ty, $size:expr, { $($field:ident $(. $sub:ident)* = $off:expr),* $(,)? }) => {
        const _: () = assert!(core::mem::size_of::<$t>() == $size);
        $(const _: () = assert!(core::mem::offset_of!($t, $field $(. $sub)*) == $off);)*
    };
}

pin_layout!(TDREH_MATRIX, 72, {});
pin_layout!(TPOS_VEKTOR, 24, {});
pin_layout!(TARM_VEKTOR, 64, {});
pin_layout!(THOMO_TRAMA, 96, { ORI = 0, POS = 72 });
pin_layout!(TTRAN, 248, {
    RTYP = 0, GK_ERLAUBT = 1, RESERV1_BYTE = 2, RESERV2_BYTE = 3, RK_OFFSET = 8,
    FLANSCH_KORR = 56, ACHS_LANG = 104, KOPPL_FAKTOR = 168, RKS_ZUORD = 232, RESERVE = 238,
});
pin_layout!(TVAR_3, 312, { GANTRY = 0, GANTRY_FAK = 24 });
pin_layout!(TVAR_10, 312, { TOLERANZ = 0, KOPPLUNG_4_12 = 8, TOL_EINGEKLAFFT = 16, TOL_AUSGESTRECKT = 24 });
pin_layout!(TVAR_14, 312, { A02 = 0, MK_KOEFF = 72, INV_MK_KOEFF = 144, INV_A_MK4 = 216, MK_B = 288 });
pin_layout!(TVAR_34, 312, {
    L56 = 0, L2Q = 8, L3Q = 16, L2_MAL_2 = 24, PM_1 = 32, EPS_LHW = 40, EPS_RELI = 48,
    EPS_EINGEKLAFFT = 56, EPS_AUSGESTRECKT = 64, TOL_POS = 72, EPS_WRIST = 80, EPS_AXIS1 = 88,
    EPS_AXIS2 = 96, EPS_CA = 104, GAMMA = 112, R_WRIST = 120, MAX_ITER = 128, IK_ITER = 130,
    ZERO_OFS = 136,
});
pin_layout!(TVAR_80, 312, { EINHEITS_GR = 0 });
pin_layout!(TVAR_91, 312, { MK_RK_DEF = 0 });
pin_layout!(TTRAFO_VARIANT, 312, {});
pin_layout!(TTRAFO_GLOBAL, 1120, {
    SEMA_TRAFO = 0, DUMMY = 2, TRANS_ERR = 4, GK_ERR = 6, SINCOS_EXPORT = 8,
    NULLPKT_GK_ADR = 80, ALTE_RK_ADR = 82, G_MATRIX = 88, IG_MATRIX = 184, AXANZ = 280,
    AIND = 282, AIND_M1 = 284, ARM = 288, KOPPL = 352, X0 = 416, Y0 = 424, Z0 = 432, O10 = 440,
    O20 = 448, O30 = 456, SICO = 464, GK_ERLAUBT = 536, RKS_ORI = 537, RKS_POS = 538,
    DUM2_BY4 = 539, RKSYS = 544, I_RKSYS = 640, RKSYS_VEC = 736, RKS_SA = 784, RKS_CA = 792,
    RTYP = 800, VAR = 808,
});
const _: () = assert!(core::mem::size_of::<FTRAFO_GLOBAL>() == 11200);

pub use super::dump::{layout_entries, variant_entries, LayoutEntry};

#[cfg(test)]
#[allow(clippy::needless_range_loop)]
mod tests {
    use super::*;

    #[test]
    fn views_alias_the_same_storage() {
        let mut m = TDREH_MATRIX::IDENTITY;
        m.mat_mut()[0][1] = 2.5;
        assert_eq!(m.e().E12, 2.5);
        assert_eq!(m.sc().SIN2, 2.5);
        let mut v = TTRAFO_VARIANT {
            V0: TVAR_0 {
                LOC_RESERVE: [0; 64],
                FILL_END: [0; 184],
            },
        };
        v.v34_mut().PM_1 = -1;
        assert_eq!(v.v0().LOC_RESERVE[16], 0x00ff);
    }

    #[test]
    fn t35_record_carries_pm_1_and_axanz_in_the_reserve_bytes() {
        let t = TTRAN::t35(
            [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0],
            [0.1, 0.2, 0.3, 0.4],
            -1,
            8,
        );
        assert_eq!((t.RTYP, t.RESERV1_BYTE, t.RESERV2_BYTE), (35, -1, 8));
        assert_eq!(t.ACHS_LANG.vec(), &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 0.0]);
        assert_eq!(t.KOPPL_FAKTOR.f().F4, 0.4);
        assert_eq!((t.RK_OFFSET, t.FLANSCH_KORR), ([0.0; 6], [0.0; 6]));
        assert_eq!(TTRAN::zeroed().RTYP, 0);
    }

    #[test]
    fn zeroed_slot_is_not_initialised() {
        let g = TTRAFO_GLOBAL::zeroed();
        assert_eq!(g.RTYP, 0);
        assert_eq!(g.VAR.v34().PM_1, 0);
    }
}
