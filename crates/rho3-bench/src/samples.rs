//! The per-call samples every harness of `bench/peers.sh` appends, one file per
//! implementation and operation (`<impl>_<op>.bin` in the run's directory).
//!
//! A record is four little-endian f64 (`bench/c/peers.h` writes them):
//! the call's time (ns, the clock's own overhead subtracted), the result code (0 success,
//! else the implementation's code: `TRANS_ERR`, or KDL's negative error), the TCP position
//! error of the result (mm), and its orientation error (largest |ΔR| entry, ≈ rad). Both
//! errors are measured after the timed call against the set's target pose; NaN where the
//! call failed.

use std::io;
use std::path::Path;

/// Bytes of one record.
pub const RECORD_BYTES: usize = 32;

/// One call.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// Time of the call (ns).
    pub ns: f64,
    /// 0 on success, else the implementation's code.
    pub code: i32,
    /// TCP position error of the result (mm).
    pub err_mm: f64,
    /// Orientation error of the result (largest |ΔR| entry, dimensionless ≈ rad).
    pub err_rot: f64,
}

/// Decodes a sample file's bytes.
pub fn parse(bytes: &[u8]) -> io::Result<Vec<Sample>> {
    if bytes.len() % RECORD_BYTES != 0 {
        return Err(io::Error::new(
            io::ErrorKind::InvalidData,
            format!(
                "{} bytes is no whole number of {RECORD_BYTES}-byte samples",
                bytes.len()
            ),
        ));
    }
    let f = |c: &[u8]| f64::from_le_bytes(c.try_into().expect("8 bytes"));
    Ok(bytes
        .chunks_exact(RECORD_BYTES)
        .map(|r| Sample {
            ns: f(&r[0..8]),
            code: f(&r[8..16]) as i32,
            err_mm: f(&r[16..24]),
            err_rot: f(&r[24..32]),
        })
        .collect())
}

/// Encodes samples (the harnesses' format; used by tests).
pub fn encode(samples: &[Sample]) -> Vec<u8> {
    let mut out = Vec::with_capacity(samples.len() * RECORD_BYTES);
    for s in samples {
        for x in [s.ns, s.code as f64, s.err_mm, s.err_rot] {
            out.extend_from_slice(&x.to_le_bytes());
        }
    }
    out
}

/// The samples of `<dir>/<imp>_<op>.bin`, or `None` if that file does not exist.
pub fn load(dir: &Path, imp: &str, op: &str) -> io::Result<Option<Vec<Sample>>> {
    let path = dir.join(format!("{imp}_{op}.bin"));
    match std::fs::read(&path) {
        Ok(b) => parse(&b)
            .map(Some)
            .map_err(|e| io::Error::new(e.kind(), format!("{}: {e}", path.display()))),
        Err(e) if e.kind() == io::ErrorKind::NotFound => Ok(None),
        Err(e) => Err(io::Error::new(e.kind(), format!("{}: {e}", path.display()))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_and_truncation() {
        let s = [
            Sample {
                ns: 812.5,
                code: 0,
                err_mm: 1e-12,
                err_rot: 2e-16,
            },
            Sample {
                ns: 90.0,
                code: -5,
                err_mm: f64::NAN,
                err_rot: f64::NAN,
            },
        ];
        let b = encode(&s);
        let back = parse(&b).unwrap();
        assert_eq!(back[0], s[0]);
        assert_eq!(back[1].code, -5);
        assert!(back[1].err_mm.is_nan());
        assert!(parse(&b[..40]).is_err());
    }
}
