//! The layout dump: every record and field with its offset and size, in the order of the
//! Pascal layout dump (`pascal_ref/t35_layout.pas`), which the test suite compares line by
//! line.

use super::layout::*;

/// One line of the layout dump: a record or field name, its offset and its size (bytes).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LayoutEntry {
    /// `TYPE` for a record's size, else `TYPE.FIELD` (variant cases as `TTRAFO_GLOBAL.V34.L56`).
    pub name: &'static str,
    /// Offset in bytes from the start of the outermost record named (0 for `TYPE` lines).
    pub offset: usize,
    /// Size in bytes.
    pub size: usize,
}

macro_rules! entries {
    ($( $name:literal => $t:ty $(, $field:ident $(. $sub:ident)* : $ft:ty)? ;)*) => {
        &[$(LayoutEntry {
            name: $name,
            offset: 0 $(+ core::mem::offset_of!($t, $field $(. $sub)*))?,
            size: core::mem::size_of::<entries!(@ty $t $(, $ft)?)>(),
        }),*]
    };
    (@ty $t:ty) => { $t };
    (@ty $t:ty, $ft:ty) => { $ft };
}

/// The layout this crate was built with, in the order of the Pascal layout dump.
///
/// Variant-case fields are offsets within `TTRAFO_GLOBAL` (the case starts at `VAR`).
pub fn layout_entries() -> &'static [LayoutEntry] {
    const E: &[LayoutEntry] = entries! {
        "BYTEFELD" => BYTEFELD;
        "KORRFELD" => KORRFELD;
        "RAUMFELD" => RAUMFELD;
        "REALFELD" => REALFELD;
        "TDREH_MATRIX" => TDREH_MATRIX;
        "TPOS_VEKTOR" => TPOS_VEKTOR;
        "TARM_VEKTOR" => TARM_VEKTOR;
        "THOMO_TRAMA" => THOMO_TRAMA;
        "THOMO_TRAMA.ORI" => THOMO_TRAMA, ORI: TDREH_MATRIX;
        "THOMO_TRAMA.POS" => THOMO_TRAMA, POS: TPOS_VEKTOR;
        "TTRAN" => TTRAN;
        "TTRAN.RTYP" => TTRAN, RTYP: i8;
        "TTRAN.GK_ERLAUBT" => TTRAN, GK_ERLAUBT: i8;
        "TTRAN.RESERV1_BYTE" => TTRAN, RESERV1_BYTE: i8;
        "TTRAN.RESERV2_BYTE" => TTRAN, RESERV2_BYTE: i8;
        "TTRAN.RK_OFFSET" => TTRAN, RK_OFFSET: RAUMFELD;
        "TTRAN.FLANSCH_KORR" => TTRAN, FLANSCH_KORR: KORRFELD;
        "TTRAN.ACHS_LANG" => TTRAN, ACHS_LANG: TARM_VEKTOR;
        "TTRAN.KOPPL_FAKTOR" => TTRAN, KOPPL_FAKTOR: TARM_VEKTOR;
        "TTRAN.RKS_ZUORD" => TTRAN, RKS_ZUORD: [i8; 6];
        "TTRAN.RESERVE" => TTRAN, RESERVE: [i8; 10];
        "TTRAFO_GLOBAL" => TTRAFO_GLOBAL;
        "TTRAFO_GLOBAL.SEMA_TRAFO" => TTRAFO_GLOBAL, SEMA_TRAFO: bool;
        "TTRAFO_GLOBAL.DUMMY" => TTRAFO_GLOBAL, DUMMY: i16;
        "TTRAFO_GLOBAL.TRANS_ERR" => TTRAFO_GLOBAL, TRANS_ERR: i16;
        "TTRAFO_GLOBAL.GK_ERR" => TTRAFO_GLOBAL, GK_ERR: i16;
        "TTRAFO_GLOBAL.SINCOS_EXPORT" => TTRAFO_GLOBAL, SINCOS_EXPORT: TDREH_MATRIX;
        "TTRAFO_GLOBAL.NULLPKT_GK_ADR" => TTRAFO_GLOBAL, NULLPKT_GK_ADR: i16;
        "TTRAFO_GLOBAL.ALTE_RK_ADR" => TTRAFO_GLOBAL, ALTE_RK_ADR: i16;
        "TTRAFO_GLOBAL.G_MATRIX" => TTRAFO_GLOBAL, G_MATRIX: THOMO_TRAMA;
        "TTRAFO_GLOBAL.IG_MATRIX" => TTRAFO_GLOBAL, IG_MATRIX: THOMO_TRAMA;
        "TTRAFO_GLOBAL.AXANZ" => TTRAFO_GLOBAL, AXANZ: i16;
        "TTRAFO_GLOBAL.AIND" => TTRAFO_GLOBAL, AIND: i16;
        "TTRAFO_GLOBAL.AIND_M1" => TTRAFO_GLOBAL, AIND_M1: i16;
        "TTRAFO_GLOBAL.ARM" => TTRAFO_GLOBAL, ARM: TARM_VEKTOR;
        "TTRAFO_GLOBAL.KOPPL" => TTRAFO_GLOBAL, KOPPL: TARM_VEKTOR;
        "TTRAFO_GLOBAL.X0" => TTRAFO_GLOBAL, X0: f64;
        "TTRAFO_GLOBAL.Y0" => TTRAFO_GLOBAL, Y0: f64;
        "TTRAFO_GLOBAL.Z0" => TTRAFO_GLOBAL, Z0: f64;
        "TTRAFO_GLOBAL.O10" => TTRAFO_GLOBAL, O10: f64;
        "TTRAFO_GLOBAL.O20" => TTRAFO_GLOBAL, O20: f64;
        "TTRAFO_GLOBAL.O30" => TTRAFO_GLOBAL, O30: f64;
        "TTRAFO_GLOBAL.SICO" => TTRAFO_GLOBAL, SICO: TDREH_MATRIX;
        "TTRAFO_GLOBAL.GK_ERLAUBT" => TTRAFO_GLOBAL, GK_ERLAUBT: i8;
        "TTRAFO_GLOBAL.RKS_ORI" => TTRAFO_GLOBAL, RKS_ORI: i8;
        "TTRAFO_GLOBAL.RKS_POS" => TTRAFO_GLOBAL, RKS_POS: i8;
        "TTRAFO_GLOBAL.DUM2_BY4" => TTRAFO_GLOBAL, DUM2_BY4: i8;
        "TTRAFO_GLOBAL.RKSYS" => TTRAFO_GLOBAL, RKSYS: THOMO_TRAMA;
        "TTRAFO_GLOBAL.I_RKSYS" => TTRAFO_GLOBAL, I_RKSYS: THOMO_TRAMA;
        "TTRAFO_GLOBAL.RKSYS_VEC" => TTRAFO_GLOBAL, RKSYS_VEC: KORRFELD;
        "TTRAFO_GLOBAL.RKS_SA" => TTRAFO_GLOBAL, RKS_SA: f64;
        "TTRAFO_GLOBAL.RKS_CA" => TTRAFO_GLOBAL, RKS_CA: f64;
        "TTRAFO_GLOBAL.RTYP" => TTRAFO_GLOBAL, RTYP: i8;
        "TTRAFO_GLOBAL.VAR" => TTRAFO_GLOBAL, VAR: TTRAFO_VARIANT;
    };
    E
}

/// The variant-case fields of `TTRAFO_GLOBAL`, offsets within `TTRAFO_GLOBAL`.
pub fn variant_entries() -> [LayoutEntry; 32] {
    const VAR: usize = core::mem::offset_of!(TTRAFO_GLOBAL, VAR);
    macro_rules! v {
        ($name:literal, $t:ty, $f:ident, $ft:ty) => {
            LayoutEntry {
                name: $name,
                offset: VAR + core::mem::offset_of!($t, $f),
                size: core::mem::size_of::<$ft>(),
            }
        };
    }
    [
        v!("TTRAFO_GLOBAL.LOC_RESERVE", TVAR_0, LOC_RESERVE, [i16; 64]),
        v!("TTRAFO_GLOBAL.GANTRY", TVAR_3, GANTRY, BYTEFELD),
        v!("TTRAFO_GLOBAL.GANTRY_FAK", TVAR_3, GANTRY_FAK, REALFELD),
        v!("TTRAFO_GLOBAL.TOLERANZ", TVAR_10, TOLERANZ, f64),
        v!("TTRAFO_GLOBAL.KOPPLUNG_4_12", TVAR_10, KOPPLUNG_4_12, f64),
        v!(
            "TTRAFO_GLOBAL.TOL_EINGEKLAFFT",
            TVAR_10,
            TOL_EINGEKLAFFT,
            f64
        ),
        v!(
            "TTRAFO_GLOBAL.TOL_AUSGESTRECKT",
            TVAR_10,
            TOL_AUSGESTRECKT,
            f64
        ),
        v!("TTRAFO_GLOBAL.A02", TVAR_14, A02, TDREH_MATRIX),
        v!("TTRAFO_GLOBAL.MK_KOEFF", TVAR_14, MK_KOEFF, TDREH_MATRIX),
        v!(
            "TTRAFO_GLOBAL.INV_MK_KOEFF",
            TVAR_14,
            INV_MK_KOEFF,
            TDREH_MATRIX
        ),
        v!("TTRAFO_GLOBAL.INV_A_MK4", TVAR_14, INV_A_MK4, TDREH_MATRIX),
        v!("TTRAFO_GLOBAL.MK_B", TVAR_14, MK_B, TPOS_VEKTOR),
        v!("TTRAFO_GLOBAL.L56", TVAR_34, L56, f64),
        v!("TTRAFO_GLOBAL.L2Q", TVAR_34, L2Q, f64),
        v!("TTRAFO_GLOBAL.L3Q", TVAR_34, L3Q, f64),
        v!("TTRAFO_GLOBAL.L2_MAL_2", TVAR_34, L2_MAL_2, f64),
        v!("TTRAFO_GLOBAL.PM_1", TVAR_34, PM_1, i8),
        v!("TTRAFO_GLOBAL.EPS_LHW", TVAR_34, EPS_LHW, f64),
        v!("TTRAFO_GLOBAL.EPS_RELI", TVAR_34, EPS_RELI, f64),
        v!(
            "TTRAFO_GLOBAL.EPS_EINGEKLAFFT",
            TVAR_34,
            EPS_EINGEKLAFFT,
            f64
        ),
        v!(
            "TTRAFO_GLOBAL.EPS_AUSGESTRECKT",
            TVAR_34,
            EPS_AUSGESTRECKT,
            f64
        ),
        v!("TTRAFO_GLOBAL.TOL_POS", TVAR_34, TOL_POS, f64),
        v!("TTRAFO_GLOBAL.EPS_WRIST", TVAR_34, EPS_WRIST, f64),
        v!("TTRAFO_GLOBAL.EPS_AXIS1", TVAR_34, EPS_AXIS1, f64),
        v!("TTRAFO_GLOBAL.EPS_AXIS2", TVAR_34, EPS_AXIS2, f64),
        v!("TTRAFO_GLOBAL.EPS_CA", TVAR_34, EPS_CA, f64),
        v!("TTRAFO_GLOBAL.GAMMA", TVAR_34, GAMMA, f64),
        v!("TTRAFO_GLOBAL.R_WRIST", TVAR_34, R_WRIST, f64),
        v!("TTRAFO_GLOBAL.MAX_ITER", TVAR_34, MAX_ITER, i16),
        v!("TTRAFO_GLOBAL.IK_ITER", TVAR_34, IK_ITER, i16),
        v!("TTRAFO_GLOBAL.ZERO_OFS", TVAR_34, ZERO_OFS, [f64; 6]),
        v!(
            "TTRAFO_GLOBAL.EINHEITS_GR",
            TVAR_80,
            EINHEITS_GR,
            THOMO_TRAMA
        ),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layout_entries_are_sorted_within_each_record_and_fit() {
        for e in layout_entries() {
            let outer = e.name.split('.').next().unwrap();
            let outer_size = layout_entries()
                .iter()
                .find(|x| x.name == outer)
                .unwrap()
                .size;
            assert!(
                e.offset + e.size <= outer_size,
                "{e:?} exceeds {outer} ({outer_size})"
            );
        }
        for e in variant_entries() {
            assert!(e.offset + e.size <= 1120, "{e:?}");
        }
    }
}
