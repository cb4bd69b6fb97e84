//! The C ABI against the safe Rust API on every golden input: for every machine-data file of
//! `fixtures/md` and every row of `fixtures/points/<md>_{vtran,rtran}.csv`, `VTRANP35` /
//! `RTRANP35` through the exported symbols must give bit for bit what `T35::vtranp35` /
//! `T35::rtranp35` give (outputs, global and slot `TRANS_ERR`, `IK_ITER`, `TRF_CNT`), whatever
//! the state of the Pascal golden files. Everything runs in one test: the globals are shared.

use std::ffi::CString;
use std::path::{Path, PathBuf};

use rho3_t35::{REALFELD, T35, TTRAFO_GLOBAL};
use rho3_trafo::{RTRANP35, TRAFO_GLOBAL, TRANS_ERR, TRF_CNT, VTRANP35};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn slot(k: usize) -> *mut TTRAFO_GLOBAL {
    (&raw mut TRAFO_GLOBAL)
        .cast::<TTRAFO_GLOBAL>()
        .wrapping_add(k)
}

fn parse(s: &str) -> f64 {
    match s {
        "NaN" => f64::NAN,
        "Inf" | "+Inf" => f64::INFINITY,
        "-Inf" => f64::NEG_INFINITY,
        _ => s.parse().unwrap_or_else(|_| panic!("not a number: {s}")),
    }
}

fn bits(v: &REALFELD) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn c_abi_equals_the_safe_api_on_every_golden_input() {
    let root = root();
    let mut mds: Vec<PathBuf> = std::fs::read_dir(root.join("fixtures/md"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    mds.sort();
    let mut cases = 0usize;
    for md in &mds {
        let name = md.file_stem().unwrap().to_str().unwrap();
        for vtran in [true, false] {
            let pts = root.join("fixtures/points").join(format!(
                "{name}_{}.csv",
                if vtran { "vtran" } else { "rtran" }
            ));
            let Ok(text) = std::fs::read_to_string(&pts) else {
                continue;
            };
            let mut t35 = T35::default();
            rho3_md::load_into(&mut t35, 1, md).unwrap();
            for k in 1..10 {
                // SAFETY: in bounds; all-zero is a valid, uninitialised slot; one test thread.
                unsafe { slot(k).write(TTRAFO_GLOBAL::zeroed()) };
            }
            let c = CString::new(md.to_str().unwrap()).unwrap();
            // SAFETY: valid C string; this test is the only user of the globals.
            assert_eq!(unsafe { rho3_trafo::rho3_md_load_toml(1, c.as_ptr()) }, 0);
            // SAFETY: plain writes/reads of the i16 statics, no call running.
            unsafe { (&raw mut TRF_CNT).write(t35.TRF_CNT) };
            let mut lines = text.lines().filter(|l| !l.trim().is_empty());
            let header: Vec<&str> = lines.next().unwrap().split(',').collect();
            let n = (header.len() - 2) / 2;
            for line in lines {
                let f: Vec<&str> = line.split(',').map(str::trim).collect();
                let kin: i64 = f[1].parse().unwrap();
                let Ok(kin) = i8::try_from(kin) else { continue };
                let (mut a, mut b): (REALFELD, REALFELD) = ([0.0; 20], [0.0; 20]);
                for i in 0..n {
                    a[i] = parse(f[2 + i]);
                    b[i] = parse(f[2 + n + i]);
                }
                let (mut ca, mut cb) = (a, b);
                let r = if vtran {
                    t35.vtranp35(&a, &mut b, kin).map(|_| 0)
                } else {
                    t35.rtranp35(&a, &mut b, kin)
                };
                // SAFETY: valid arrays of 20 doubles; one thread.
                unsafe {
                    if vtran {
                        VTRANP35(&mut ca, &mut cb, kin);
                    } else {
                        RTRANP35(&mut ca, &mut cb, kin);
                    }
                }
                // SAFETY: plain reads of the statics after the call.
                let (err, cnt) =
                    unsafe { ((&raw const TRANS_ERR).read(), (&raw const TRF_CNT).read()) };
                let id = f[0];
                assert_eq!(err, t35.TRANS_ERR, "{name} {id}: TRANS_ERR");
                assert_eq!(r.map_or_else(|e| e.code(), |_| 0), err, "{name} {id}");
                assert_eq!(cnt, t35.TRF_CNT, "{name} {id}: TRF_CNT");
                assert_eq!(bits(&ca), bits(&a), "{name} {id}: input");
                assert_eq!(bits(&cb), bits(&b), "{name} {id}: output");
                if let (Ok(k), Ok(s)) = (rho3_t35::kin_index(kin), t35.slot(kin)) {
                    // SAFETY: in bounds (kin_index); a typed copy (SEMA_TRAFO is 0).
                    let g = unsafe { slot(k).read() };
                    assert_eq!(g.TRANS_ERR, s.TRANS_ERR, "{name} {id}: slot TRANS_ERR");
                    assert_eq!(
                        g.VAR.v34().IK_ITER,
                        s.VAR.v34().IK_ITER,
                        "{name} {id}: IK_ITER"
                    );
                    assert_eq!(
                        g.SINCOS_EXPORT.mat(),
                        s.SINCOS_EXPORT.mat(),
                        "{name} {id}: SINCOS_EXPORT"
                    );
                }
                cases += 1;
            }
        }
    }
    eprintln!("C ABI == safe API on {cases} golden inputs");
    assert!(cases > 0 || !root.join("fixtures/points").exists());
}
