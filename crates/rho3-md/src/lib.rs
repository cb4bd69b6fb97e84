#![forbid(unsafe_code)]
#![deny(missing_docs)]
//! # rho3-md: machine data of the rho3 transformation T35 in TOML
//!
//! Reads, validates and writes the machine data of the PIAP 120/150 kg robot's
//! transformation T35 (spec §3): the arm lengths, coupling factors, sign, number of axes,
//! base and tool frames, optional IK limits, optional joint ranges and optional axis zero
//! offsets. It converts them into
//! the Bosch `TTRAN` record of [`rho3_t35`] and back, and installs them into a
//! kinematics slot (`TRAFO_INIT35` plus the limits and the zero offsets).
//!
//! ## Conventions
//! - Lengths in mm, angles in degrees (radians only inside the core).
//! - `oat_deg = [O, A, T]` means `R = Rz(O)·Ry(A)·Rx(T)` (the RK convention).
//!   `zxz_deg = [nut, prec, obr]` is the 1996 report's tool form, `R = Rz(nut)·Rx(prec)·Rz(obr)`,
//!   converted to O, A, T at load ([`zxz_to_oat_deg`]).
//! - `TTRAN.RESERV1_BYTE` carries `PM_1`, `TTRAN.RESERV2_BYTE` carries `AXANZ`.
//! - `[dynamics]` (optional) holds the axis speed, acceleration and jerk limits A1..A6 that
//!   the motion layer checks every IPO cycle ([`DynamicsSection::axis_limits`], with
//!   documented defaults).
//! - Unknown keys, wrong types, non-finite numbers, negative lengths, `L2 ≤ 0`, `pm_1` other
//!   than ±1, `axes` outside 6..20, `rtyp` other than 35 and a non-zero `l8` are errors. Every
//!   error message names the file, line and column, key path, rule and value:
//!   `piap.toml:7:6: arm.l2: must be a finite length >= 0 mm, got -5`.
//! - Lines and columns are 1-based; columns count characters.
//! - The key-by-key reference, with units, defaults and Pascal fields, is
//!   `docs/machine-data.md`.
//! - [`MachineData::to_c`] writes the data as a C `TTRAN` initialiser and init function for
//!   firmware without a file system (`rho3 md export-c`, docs/ffi.md "Firmware").
//!
//! ## Example
//! ```
//! use rho3_t35::{T35, REALFELD};
//!
//! // The embedded default, fixtures/md/piap120.toml.
//! let md = rho3_md::piap120();
//! assert_eq!(md.arm.l2, 1150.0);
//!
//! // Install it into slot KIN = 1 and run the forward transformation.
//! let mut t35 = T35::default();
//! md.install(&mut t35, 1).unwrap();
//! let mk: REALFELD = [0.0; 20];
//! let mut rk: REALFELD = [0.0; 20];
//! t35.vtranp35(&mk, &mut rk, 1).unwrap();
//!
//! // A bad value is reported with its file, line, column and key.
//! let text = rho3_md::PIAP120_TOML.replace("l2 = 1150.0", "l2 = -5");
//! let line = 1 + text.lines().position(|l| l.starts_with("l2 = ")).unwrap();
//! let err = rho3_md::parse_str(&text, "piap.toml").unwrap_err();
//! assert_eq!(
//!     err.to_string(),
//!     format!("piap.toml:{line}:6: arm.l2: must be a finite length >= 0 mm, got -5")
//! );
//! assert_eq!(err.code(), 10); // TRANS_ERR 10, invalid machine data
//! ```

mod convert;
mod dynamics;
mod error;
mod export_c;
mod schema;
pub mod tree;
mod validate;

use std::path::Path;

pub use convert::zxz_to_oat_deg;
pub use dynamics::{
    DynamicsSection, DEFAULT_ACCEL_DEG_S2, DEFAULT_JERK_DEG_S3, DEFAULT_SPEED_DEG_S,
};
pub use error::{Loc, MdError};
pub use export_c::c_ident;
pub use schema::{
    Arm, Base, Coupling, Joints, LimitsSection, MachineData, Robot, Tool, ToolOrientation, Zero,
    SECTIONS,
};

use rho3_t35::T35;

/// The text of `fixtures/md/piap120.toml`, embedded: the default machine data.
pub const PIAP120_TOML: &str = include_str!("../../../fixtures/md/piap120.toml");

/// The file name messages use for [`PIAP120_TOML`].
pub const PIAP120_NAME: &str = "<embedded piap120.toml>";

/// The embedded default machine data ([`PIAP120_TOML`]): the PIAP 120 kg robot of spec §3.
pub fn piap120() -> MachineData {
    // The embedded file is valid: the unit test `embedded_default_is_valid` proves it.
    parse_str(PIAP120_TOML, PIAP120_NAME).expect("the embedded piap120.toml is valid")
}

/// Parses and validates machine data from TOML text; `name` is the file name messages use.
/// Returns the first error in the file (by position).
pub fn parse_str(text: &str, name: &str) -> Result<MachineData, MdError> {
    parse_str_all(text, name).map_err(|mut v| v.swap_remove(0))
}

/// As [`parse_str`], but returns every error, in document order (never an empty `Vec`).
///
/// Value rules are checked only once the structure (keys, types) is right, so a file with
/// structural errors lists those alone.
pub fn parse_str_all(text: &str, name: &str) -> Result<MachineData, Vec<MdError>> {
    let src = tree::Source::new(name, text);
    let root = tree::parse(&src).map_err(|e| vec![e])?;
    let (md, spans) = schema::read(&src, &root)?;
    let mut errs = validate::validate(&md, &|key| src.loc(spans.find(key)));
    if errs.is_empty() {
        Ok(md)
    } else {
        errs.sort_by_key(MdError::offset);
        Err(errs)
    }
}

/// Reads, parses and validates a machine-data file. Messages name the path as given.
pub fn load_file(path: impl AsRef<Path>) -> Result<MachineData, MdError> {
    let path = path.as_ref();
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|source| MdError::Io {
        file: name.clone(),
        source,
    })?;
    parse_str(&text, &name)
}

/// Loads a machine-data file and installs it into slot `kin` (1..10) of `t35`
/// ([`MachineData::install`]); returns the data.
pub fn load_into(t35: &mut T35, kin: i8, path: impl AsRef<Path>) -> Result<MachineData, MdError> {
    let md = load_file(path)?;
    md.install(t35, kin)?;
    Ok(md)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn embedded_default_is_valid() {
        let md = parse_str(PIAP120_TOML, PIAP120_NAME).unwrap();
        assert_eq!(md.robot.name, "PIAP 120 kg");
        assert_eq!(
            md.arm.to_array(),
            [0.0, 1150.0, 350.0, 41.0, 1200.0, 120.0, 0.0, 0.0]
        );
        assert_eq!((md.robot.axes, md.robot.pm_1, md.robot.rtyp), (6, 1, 35));
        assert_eq!(md.limits(), rho3_t35::Limits::default());
        md.validate().unwrap();
    }

    #[test]
    fn fixtures_are_valid_and_install() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/md");
        for f in [
            "piap120.toml",
            "piap150.toml",
            "piap_ext.toml",
            "examples/piap150_limits_joints.toml",
            "examples/piap120_dynamics.toml",
            "examples/piap120_slow.toml",
        ] {
            let mut t35 = T35::default();
            let md = load_into(&mut t35, 2, dir.join(f)).unwrap_or_else(|e| panic!("{e}"));
            let slot = t35.slot(2).unwrap();
            assert_eq!(slot.RTYP, 35, "{f}");
            assert_eq!(slot.AXANZ as i64, md.robot.axes);
            assert_eq!(md.file, dir.join(f).display().to_string());
        }
        let dynamics = load_file(dir.join("examples/piap120_dynamics.toml")).unwrap();
        assert_eq!(
            dynamics.dynamics.axis_limits(),
            DynamicsSection::default().axis_limits(),
            "the example writes out the defaults"
        );
        assert!(!dynamics.dynamics.is_empty());
        let back = parse_str(&dynamics.to_toml(), "round-trip").unwrap();
        assert_eq!(back, dynamics);
        let ext = load_file(dir.join("piap_ext.toml")).unwrap();
        assert!(matches!(ext.tool.orientation, ToolOrientation::Zxz(_)));
        assert_eq!((ext.robot.pm_1, ext.robot.axes), (-1, 8));
        assert!(ext.coupling.to_array().iter().all(|&f| f != 0.0));
    }

    /// The 1-based line of the first line of `text` starting with `prefix`.
    fn line_of(text: &str, prefix: &str) -> usize {
        1 + text.lines().position(|l| l.starts_with(prefix)).unwrap()
    }

    #[test]
    fn all_errors_in_order_and_io_errors() {
        let text = PIAP120_TOML
            .replace("pm_1 = 1", "pm_1 = 2")
            .replace("l6 = 120.0", "l6 = -1");
        let errs = parse_str_all(&text, "m.toml").unwrap_err();
        let msgs: Vec<String> = errs.iter().map(ToString::to_string).collect();
        assert_eq!(
            msgs,
            [
                format!(
                    "m.toml:{}:8: robot.pm_1: must be +1 or -1 (PM_1), got 2",
                    line_of(&text, "pm_1 =")
                ),
                format!(
                    "m.toml:{}:6: arm.l6: must be a finite length >= 0 mm, got -1",
                    line_of(&text, "l6 =")
                ),
            ]
        );
        let e = load_file("/nonexistent/x.toml").unwrap_err();
        assert!(
            e.to_string()
                .starts_with("/nonexistent/x.toml: cannot read: "),
            "{e}"
        );
        assert_eq!(e.code(), 12);
    }
}
