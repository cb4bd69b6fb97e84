//! The C entry points with arbitrary `REALFELD` bytes, KIN and `TTRAN` records.
//!
//! Every input starts from ten zeroed slots, KIN 1 holding one of the machine-data fixtures,
//! then runs commands drawn from the bytes: `TRAFO_INIT35` with a raw record, `VTRANP35` /
//! `RTRANP35` with raw, angle-like or reachable inputs, NULL pointers, and `mk == rk`. Checks
//! after every call: it returned (no abort, no code 13), the code is the one `TRANS_ERR`
//! holds, a failure left every output bit identical (a failed init the whole slot), and a
//! success is finite and true ([`rho3_bench::oracle`]: the pose of an independent DH product).
#![no_main]

use libfuzzer_sys::fuzz_target;
use rho3_bench::oracle::Model;
use rho3_t35::{REALFELD, TTRAFO_GLOBAL, TTRAN};
use rho3_trafo as ffi;
use zerocopy::{FromBytes, FromZeros, IntoBytes};

const FIXTURES: [&str; 4] = [
    include_str!("../../fixtures/md/piap120.toml"),
    include_str!("../../fixtures/md/piap150.toml"),
    include_str!("../../fixtures/md/piap_ext.toml"),
    include_str!("../../fixtures/md/piap_fold.toml"),
];

/// The input, read front to back; missing bytes read as zero.
struct Bytes<'a>(&'a [u8]);

impl Bytes<'_> {
    fn take<const N: usize>(&mut self) -> [u8; N] {
        let mut out = [0u8; N];
        let n = N.min(self.0.len());
        out[..n].copy_from_slice(&self.0[..n]);
        self.0 = &self.0[n..];
        out
    }
    fn u8(&mut self) -> u8 {
        self.take::<1>()[0]
    }
    fn field(&mut self, mode: u8) -> REALFELD {
        let mut f = [0.0; 20];
        for x in f.iter_mut() {
            *x = match mode % 3 {
                0 => f64::from_le_bytes(self.take::<8>()),
                // an angle or position of up to ±214748: mostly inside the domain
                _ => i32::from_le_bytes(self.take::<4>()) as f64 * 1e-4,
            };
        }
        f
    }
}

fn trans_err() -> i16 {
    // SAFETY: a plain read of the library's i16 global; the fuzzer is single-threaded.
    unsafe { *(&raw const ffi::TRANS_ERR) }
}

fn slot(kin: i8) -> Option<TTRAFO_GLOBAL> {
    let k = (kin as usize).wrapping_sub(1);
    // SAFETY: in bounds (k < 10); a copy of plain data; single-threaded.
    (1..=10)
        .contains(&kin)
        .then(|| unsafe { (*(&raw const ffi::TRAFO_GLOBAL))[k] })
}

/// Every field of a slot as bytes (the record has padding, so not `as_bytes` of the whole).
fn fingerprint(g: &TTRAFO_GLOBAL) -> Vec<u8> {
    let mut v = Vec::new();
    for x in [
        g.DUMMY,
        g.TRANS_ERR,
        g.GK_ERR,
        g.NULLPKT_GK_ADR,
        g.ALTE_RK_ADR,
        g.AXANZ,
        g.AIND,
        g.AIND_M1,
    ] {
        v.extend_from_slice(&x.to_le_bytes());
    }
    v.extend_from_slice(g.SINCOS_EXPORT.as_bytes());
    v.extend_from_slice(g.SICO.as_bytes());
    for h in [&g.G_MATRIX, &g.IG_MATRIX, &g.RKSYS, &g.I_RKSYS] {
        v.extend_from_slice(h.as_bytes());
    }
    v.extend_from_slice(g.ARM.as_bytes());
    v.extend_from_slice(g.KOPPL.as_bytes());
    for x in [g.X0, g.Y0, g.Z0, g.O10, g.O20, g.O30, g.RKS_SA, g.RKS_CA] {
        v.extend_from_slice(&x.to_le_bytes());
    }
    v.extend_from_slice(g.RKSYS_VEC.as_bytes());
    v.extend_from_slice(&[
        g.GK_ERLAUBT as u8,
        g.RKS_ORI as u8,
        g.RKS_POS as u8,
        g.DUM2_BY4 as u8,
        g.RTYP as u8,
    ]);
    v.extend_from_slice(g.VAR.as_bytes());
    v
}

fn bits(a: &REALFELD) -> [u64; 20] {
    a.map(f64::to_bits)
}

fn check(code: i16, what: &str) {
    assert_ne!(code, 13, "{what}: a panic was caught at the C boundary");
    assert_eq!(code, trans_err(), "{what}: returned code is not TRANS_ERR");
}

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes(data);
    // SAFETY: single-threaded; the statics are plain data.
    unsafe {
        (&raw mut ffi::TRAFO_GLOBAL).write([TTRAFO_GLOBAL::new_zeroed(); 10]);
        (&raw mut ffi::TRANS_ERR).write(0);
    }
    let mut models: [Option<Model>; 10] = [None; 10];
    let md = rho3_md::parse_str(FIXTURES[b.u8() as usize % 4], "fixture").expect("fixture");
    let tran = md.to_ttran();
    // SAFETY: a valid record.
    let rc = unsafe { ffi::TRAFO_INIT35(&tran, 1) };
    assert_eq!(rc, 0);
    models[0] = Some(Model::new(&tran));

    for _ in 0..16 {
        if b.0.is_empty() {
            break;
        }
        let cmd = b.u8();
        let kin = b.u8() as i8;
        let k = (kin as usize).wrapping_sub(1);
        let valid_kin = (1..=10).contains(&kin);
        match cmd % 6 {
            0 => {
                // TRAFO_INIT35 with a raw record
                let raw = b.take::<248>();
                let t = TTRAN::read_from_bytes(&raw).expect("248 bytes");
                let before = slot(kin);
                // SAFETY: a valid pointer to a TTRAN.
                let rc = unsafe { ffi::TRAFO_INIT35(&t, kin) };
                check(rc, "TRAFO_INIT35");
                if rc == 0 {
                    assert!(valid_kin);
                    models[k] = Some(Model::new(&t));
                } else if let (Some(a), Some(bb)) = (before, slot(kin)) {
                    assert_eq!(
                        fingerprint(&a),
                        fingerprint(&bb),
                        "failed TRAFO_INIT35 changed the slot"
                    );
                }
            }
            1 | 2 => {
                let mode = b.u8();
                let mut inp = b.field(mode);
                let old = b.field(mode >> 2);
                let vtran = cmd % 6 == 1;
                if !vtran && mode & 0x10 != 0 {
                    // a reachable target: VTRAN of the input as joints
                    let mut pose = old;
                    // SAFETY: valid pointers.
                    unsafe { ffi::VTRANP35(&mut inp.clone(), &mut pose, kin) };
                    if trans_err() == 0 {
                        inp[..6].copy_from_slice(&pose[..6]);
                    }
                }
                let mut io = old;
                let mut src = inp;
                // SAFETY: valid pointers to 20 doubles each.
                unsafe {
                    if vtran {
                        ffi::VTRANP35(&mut src, &mut io, kin)
                    } else {
                        ffi::RTRANP35(&mut src, &mut io, kin)
                    }
                };
                let code = trans_err();
                check(code, if vtran { "VTRANP35" } else { "RTRANP35" });
                assert_eq!(bits(&src), bits(&inp), "the input array was written");
                if valid_kin {
                    assert_eq!(slot(kin).unwrap().TRANS_ERR, code, "slot TRANS_ERR");
                }
                match (code, valid_kin.then(|| models[k]).flatten()) {
                    (0, Some(m)) => {
                        let v = if vtran {
                            m.check_vtran(&inp, &old, &io, 0)
                        } else {
                            m.check_rtran(&inp, &old, &io, 0)
                        };
                        if let Err(why) = v {
                            panic!("KIN {kin}: {why}\n in  {inp:?}\n old {old:?}\n out {io:?}");
                        }
                    }
                    (0, None) => panic!("success on KIN {kin}, which has no machine data"),
                    _ => assert_eq!(bits(&io), bits(&old), "code {code}: output written"),
                }
            }
            3 => {
                // NULL pointers
                let mut a = b.field(0);
                let keep = bits(&a);
                let which = b.u8() % 5;
                // SAFETY: NULL is allowed by the contract; the other pointer is valid.
                unsafe {
                    match which {
                        0 => ffi::VTRANP35(core::ptr::null_mut(), &mut a, kin),
                        1 => ffi::VTRANP35(&mut a, core::ptr::null_mut(), kin),
                        2 => ffi::RTRANP35(core::ptr::null_mut(), &mut a, kin),
                        3 => ffi::RTRANP35(&mut a, core::ptr::null_mut(), kin),
                        _ => {
                            ffi::TRAFO_INIT35(core::ptr::null(), kin);
                        }
                    }
                }
                let code = trans_err();
                assert_eq!(code, if valid_kin { 11 } else { 8 }, "NULL pointer");
                assert_eq!(bits(&a), keep, "NULL pointer call wrote the other array");
            }
            _ => {
                // mk == rk: the inputs are copied before anything is written
                let mode = b.u8();
                let a0 = b.field(mode);
                let mut a = a0;
                let vtran = cmd % 2 == 0;
                let p: *mut REALFELD = &mut a;
                // SAFETY: both pointers are the same valid array (allowed by the contract).
                unsafe {
                    if vtran {
                        ffi::VTRANP35(p, p, kin)
                    } else {
                        ffi::RTRANP35(p, p, kin)
                    }
                };
                let code = trans_err();
                check(code, "aliased call");
                match (code, valid_kin.then(|| models[k]).flatten()) {
                    (0, Some(m)) => {
                        let v = if vtran {
                            m.check_vtran(&a0, &a0, &a, 0)
                        } else {
                            m.check_rtran(&a0, &a0, &a, 0)
                        };
                        if let Err(why) = v {
                            panic!("aliased, KIN {kin}: {why}\n in {a0:?}\n out {a:?}");
                        }
                    }
                    (0, None) => panic!("success on KIN {kin}, which has no machine data"),
                    _ => assert_eq!(bits(&a), bits(&a0), "code {code}: output written"),
                }
            }
        }
    }
});
