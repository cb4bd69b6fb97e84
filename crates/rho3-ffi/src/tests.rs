//! Unit tests of the boundary. The globals are shared by the test threads: every test holds
//! `LOCK`.

use super::*;
use core::ptr;
use rho3_t35::T35;
use std::sync::Mutex;

static LOCK: Mutex<()> = Mutex::new(());

fn lock() -> std::sync::MutexGuard<'static, ()> {
    LOCK.lock().unwrap_or_else(|e| e.into_inner())
}

fn trans_err() -> i16 {
    // SAFETY: plain read of the i16 static; the tests hold LOCK, no call runs.
    unsafe { (&raw const TRANS_ERR).read() }
}

fn trf_cnt() -> i16 {
    // SAFETY: as in `trans_err`.
    unsafe { (&raw const TRF_CNT).read() }
}

fn set_trf_cnt(v: i16) {
    // SAFETY: as in `trans_err`.
    unsafe { (&raw mut TRF_CNT).write(v) }
}

fn slot(kin: i8) -> TTRAFO_GLOBAL {
    let k = rho3_t35::kin_index(kin).expect("kin 1..10");
    // SAFETY: k < 10 (kin_index); a typed copy is fine, the tests never put another value than 0/1 into
    // SEMA_TRAFO.
    unsafe {
        (&raw const TRAFO_GLOBAL)
            .cast::<TTRAFO_GLOBAL>()
            .add(k)
            .read()
    }
}

fn sema_ptr(kin: i8) -> *mut u8 {
    let k = rho3_t35::kin_index(kin).expect("kin 1..10");
    // SAFETY: in bounds (kin_index).
    unsafe { (&raw mut TRAFO_GLOBAL[k].SEMA_TRAFO).cast::<u8>() }
}

fn piap() -> TTRAN {
    let mut t = TTRAN::t35(
        [450.0, 1150.0, 350.0, 41.0, 1200.0, 120.0, 80.0],
        [0.0, 0.0, 0.0, 0.0],
        1,
        7,
    );
    t.RK_OFFSET = [100.0, -50.0, 20.0, 10.0, 0.0, 0.0];
    t.FLANSCH_KORR = [0.0, 0.0, 150.0, 0.0, 30.0, 0.0];
    t
}

fn field(v: [f64; 7]) -> REALFELD {
    let mut f = [0.0; 20];
    f[..7].copy_from_slice(&v);
    f
}

const MK: [f64; 7] = [10.0, 20.0, -30.0, 40.0, 50.0, 60.0, 123.5];

fn init(kin: i8) {
    // SAFETY: valid pointer, LOCK held.
    assert_eq!(unsafe { TRAFO_INIT35(&piap(), kin) }, RHO3_TRANS_OK);
}

#[test]
fn texts_match_the_core_and_are_nul_terminated() {
    for code in -3..20 {
        let p = rho3_trans_err_text(code);
        assert!(!p.is_null());
        // SAFETY: a static NUL-terminated string.
        let s = unsafe { CStr::from_ptr(p) }.to_str().unwrap();
        assert_eq!(s, rho3_t35::trans_err_text(code), "code {code}");
    }
}

#[test]
fn c_abi_matches_the_safe_api_bit_for_bit() {
    let _l = lock();
    init(2);
    let mut t35 = T35::default();
    t35.trafo_init35(&piap(), 2).unwrap();

    let mk = field(MK);
    let (mut rk_c, mut rk_r) = ([0.0; 20], [0.0; 20]);
    let mut mk_c = mk;
    // SAFETY: valid pointers, LOCK held.
    unsafe { VTRANP35(&mut mk_c, &mut rk_c, 2) };
    assert_eq!(trans_err(), 0);
    t35.vtranp35(&mk, &mut rk_r, 2).unwrap();
    assert_eq!(rk_c.map(f64::to_bits), rk_r.map(f64::to_bits));
    assert_eq!(rk_c[6], 123.5, "external axis copied");
    assert_eq!(
        slot(2).SINCOS_EXPORT.sc().WIN1,
        t35.slot(2).unwrap().SINCOS_EXPORT.sc().WIN1
    );

    let old = field([11.0, 19.0, -31.0, 41.0, 49.0, 61.0, 0.0]);
    let (mut back_c, mut back_r) = (old, old);
    // SAFETY: as above.
    unsafe { RTRANP35(&mut rk_c, &mut back_c, 2) };
    assert_eq!(trans_err(), 0);
    let it = t35.rtranp35(&rk_r, &mut back_r, 2).unwrap();
    assert_eq!(back_c.map(f64::to_bits), back_r.map(f64::to_bits));
    assert_eq!(slot(2).VAR.v34().IK_ITER, it);
    for i in 0..7 {
        assert!((back_c[i] - MK[i]).abs() < 1e-9, "axis {i}");
    }
}

#[test]
fn kin_out_of_range_touches_nothing() {
    let _l = lock();
    for kin in [0i8, 11, -1, 127, -128] {
        let (mut mk, mut rk) = (field(MK), field([7.0; 7]));
        // SAFETY: valid pointers, LOCK held.
        unsafe { VTRANP35(&mut mk, &mut rk, kin) };
        assert_eq!(trans_err(), RHO3_TRANS_ERR_KIN_OUT_OF_RANGE);
        assert_eq!(rk, field([7.0; 7]));
        // SAFETY: as above.
        unsafe { RTRANP35(&mut rk, &mut mk, kin) };
        assert_eq!(trans_err(), RHO3_TRANS_ERR_KIN_OUT_OF_RANGE);
        assert_eq!(mk, field(MK));
        // SAFETY: as above.
        assert_eq!(unsafe { TRAFO_INIT35(&piap(), kin) }, 8);
        // SAFETY: as above.
        assert_eq!(unsafe { rho3_md_load_toml(kin, c"x.toml".as_ptr()) }, 8);
        // SAFETY: NULL pointers are allowed; KIN is checked first.
        unsafe { VTRANP35(ptr::null_mut(), ptr::null_mut(), kin) };
        assert_eq!(trans_err(), 8);
    }
}

#[test]
fn null_pointers_give_11_in_global_and_slot() {
    let _l = lock();
    init(3);
    let mut a = field(MK);
    let before = a;
    let n = core::ptr::null_mut();
    for (mk, rk) in [(n, &raw mut a), (&raw mut a, n), (n, n)] {
        // SAFETY: NULL or valid pointers, LOCK held.
        unsafe { VTRANP35(mk, rk, 3) };
        assert_eq!((trans_err(), slot(3).TRANS_ERR), (11, 11));
        // SAFETY: as above.
        unsafe { RTRANP35(rk, mk, 3) };
        assert_eq!((trans_err(), slot(3).TRANS_ERR), (11, 11));
    }
    assert_eq!(a, before);
    // SAFETY: as above.
    assert_eq!(unsafe { TRAFO_INIT35(ptr::null(), 3) }, 11);
    // SAFETY: as above.
    assert_eq!(unsafe { rho3_md_load_toml(3, ptr::null()) }, 11);
    assert_eq!(slot(3).RTYP, 35, "a failed init keeps the slot");
}

#[test]
fn uninitialised_and_non_finite() {
    let _l = lock();
    let (mut mk, mut rk) = (field(MK), field([1.0; 7]));
    // SAFETY: valid pointers, LOCK held. KIN 10 is never initialised by the tests.
    unsafe { VTRANP35(&mut mk, &mut rk, 10) };
    assert_eq!((trans_err(), slot(10).TRANS_ERR), (9, 9));
    init(4);
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let mut m = field(MK);
        m[4] = bad;
        let mut r = field([1.0; 7]);
        // SAFETY: as above.
        unsafe { VTRANP35(&mut m, &mut r, 4) };
        assert_eq!((trans_err(), slot(4).TRANS_ERR), (7, 7));
        assert_eq!(r, field([1.0; 7]));
        let mut old = field(MK);
        // SAFETY: as above. RK = m holds the non-finite value.
        unsafe { RTRANP35(&mut m, &mut old, 4) };
        assert_eq!((trans_err(), old), (7, field(MK)));
        let mut r = field([1000.0, 0.0, 1500.0, 0.0, bad, 0.0, 0.0]);
        let mut m2 = field(MK);
        // SAFETY: as above.
        unsafe { RTRANP35(&mut r, &mut m2, 4) };
        assert_eq!((trans_err(), slot(4).TRANS_ERR), (7, 7));
        assert_eq!(m2, field(MK));
    }
}

#[test]
fn aliasing_mk_and_rk_is_safe() {
    let _l = lock();
    init(5);
    let mut one = field(MK);
    let mut rk = [0.0; 20];
    let mut mk = field(MK);
    // SAFETY: valid pointers, LOCK held.
    unsafe { VTRANP35(&mut mk, &mut rk, 5) };
    // The same array as MK and RK: VTRAN reads MK (and the old O, A, T of RK = MK[3..6]).
    let mut expect = [0.0; 20];
    expect[3..6].copy_from_slice(&MK[3..6]);
    // SAFETY: as above.
    unsafe { VTRANP35(&mut mk.clone(), &mut expect, 5) };
    let p = &raw mut one;
    // SAFETY: both pointers are the same valid array.
    unsafe { VTRANP35(p, p, 5) };
    assert_eq!(trans_err(), 0);
    assert_eq!(one.map(f64::to_bits), expect.map(f64::to_bits));
}

#[test]
fn trf_cnt_counts_every_vtran_and_wraps() {
    let _l = lock();
    set_trf_cnt(32766);
    let (mut mk, mut rk) = (field(MK), [0.0; 20]);
    // SAFETY: valid or NULL pointers, LOCK held.
    unsafe {
        VTRANP35(&mut mk, &mut rk, 0);
        assert_eq!(trf_cnt(), 32767);
        VTRANP35(ptr::null_mut(), &mut rk, 1);
        assert_eq!(trf_cnt(), -32768);
        RTRANP35(&mut rk, &mut mk, 1);
        assert_eq!(trf_cnt(), -32768, "RTRAN does not count");
    }
}

#[test]
fn failed_init_keeps_the_slot_and_sema_trafo_is_never_touched() {
    let _l = lock();
    init(6);
    let before = slot(6);
    // SAFETY: in bounds; 1 is a valid bool.
    unsafe { sema_ptr(6).write(1) };
    let mut bad = piap();
    bad.RESERV1_BYTE = 2;
    // SAFETY: valid pointer, LOCK held.
    assert_eq!(unsafe { TRAFO_INIT35(&bad, 6) }, 10);
    let after = slot(6);
    assert_eq!(
        (trans_err(), after.TRANS_ERR),
        (10, 0),
        "the slot is untouched"
    );
    assert_eq!(after.RTYP, 35);
    assert_eq!(after.RKSYS.ORI.mat(), before.RKSYS.ORI.mat());
    init(6);
    // SAFETY: in bounds.
    assert_eq!(unsafe { sema_ptr(6).read() }, 1);
    assert_eq!(slot(6).TRANS_ERR, 0);
    // SAFETY: in bounds.
    unsafe { sema_ptr(6).write(0) };
}

#[test]
fn a_panic_is_caught_and_gives_13() {
    let _l = lock();
    init(7);
    let r = boundary::guard(7, -1i16, || panic!("test panic"));
    assert_eq!(r, -1);
    assert_eq!((trans_err(), slot(7).TRANS_ERR), (13, 13));
    let r = boundary::guard(0, 5u8, || std::panic::panic_any(5u32));
    assert_eq!((r, trans_err()), (5, 13));
}

#[test]
fn arc_tan_is_the_seeds() {
    for (z, n) in [
        (1.0, 1.0),
        (1.0, -1.0),
        (0.0, -1.0),
        (1.0, 0.0),
        (-1.0, 1e-7),
    ] {
        assert_eq!(ARC_TAN(z, n).to_bits(), rho3_t35::ARC_TAN(z, n).to_bits());
    }
}

#[test]
fn md_file_errors_give_12() {
    let _l = lock();
    let dir = tempfile::tempdir().unwrap();
    let missing = dir.path().join("missing.toml");
    let c = std::ffi::CString::new(missing.to_str().unwrap()).unwrap();
    // SAFETY: valid C string, LOCK held.
    assert_eq!(unsafe { rho3_md_load_toml(8, c.as_ptr()) }, 12);
    assert_eq!((trans_err(), slot(8).TRANS_ERR), (12, 0));
    let junk = dir.path().join("junk.toml");
    std::fs::write(&junk, "[robot\n").unwrap();
    let c = std::ffi::CString::new(junk.to_str().unwrap()).unwrap();
    // SAFETY: as above.
    assert_eq!(unsafe { rho3_md_load_toml(8, c.as_ptr()) }, 12);
    assert_eq!(slot(8).RTYP, 0);
}

fn md_dir() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/md")
}

fn toml_files(dir: &std::path::Path) -> Vec<std::path::PathBuf> {
    let mut v: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    v.sort();
    v
}

fn c_path(p: &std::path::Path) -> std::ffi::CString {
    std::ffi::CString::new(p.to_str().unwrap()).unwrap()
}

#[test]
fn md_fixtures_load_as_rho3_md_installs_them() {
    let _l = lock();
    let files = toml_files(&md_dir());
    assert!(!files.is_empty());
    for f in files {
        let path = c_path(&f);
        // SAFETY: valid C string, LOCK held.
        let rc = unsafe { rho3_md_load_toml(9, path.as_ptr()) };
        assert_eq!(rc, 0, "{f:?}");
        let mut want = TTRAFO_GLOBAL::zeroed();
        rho3_md::load_file(&f)
            .unwrap()
            .init_slot(&mut want)
            .unwrap();
        let have = slot(9);
        assert_eq!(have.RTYP, 35);
        assert_eq!(have.AXANZ, want.AXANZ);
        assert_eq!(have.ARM.vec(), want.ARM.vec());
        assert_eq!(have.KOPPL.vec(), want.KOPPL.vec());
        assert_eq!(have.RKSYS.ORI.mat(), want.RKSYS.ORI.mat());
        assert_eq!(have.I_RKSYS.POS.vec(), want.I_RKSYS.POS.vec());
        assert_eq!(have.G_MATRIX.ORI.mat(), want.G_MATRIX.ORI.mat());
        assert_eq!(have.IG_MATRIX.POS.vec(), want.IG_MATRIX.POS.vec());
        let (h, w) = (have.VAR.v34(), want.VAR.v34());
        assert_eq!(
            (h.L56, h.GAMMA, h.R_WRIST, h.PM_1),
            (w.L56, w.GAMMA, w.R_WRIST, w.PM_1)
        );
        assert_eq!(
            (h.TOL_POS, h.EPS_CA, h.MAX_ITER),
            (w.TOL_POS, w.EPS_CA, w.MAX_ITER)
        );
    }
}

#[test]
fn invalid_md_gives_rho3_md_code_and_keeps_the_slot() {
    let _l = lock();
    // SAFETY: valid C string, LOCK held.
    let ok = unsafe { rho3_md_load_toml(1, c_path(&md_dir().join("piap120.toml")).as_ptr()) };
    assert_eq!(ok, 0);
    let before = slot(1).VAR.v34().L56;
    for f in toml_files(&md_dir().join("invalid")) {
        let want = rho3_md::load_file(&f)
            .map(|md| {
                md.init_slot(&mut TTRAFO_GLOBAL::zeroed())
                    .map_err(|e| e.code())
            })
            .map_err(|e| e.code());
        let want = match want {
            Err(c) | Ok(Err(c)) => c,
            Ok(Ok(())) => panic!("{f:?} is valid"),
        };
        assert!(want == 10 || want == 12, "{f:?}: {want}");
        let path = c_path(&f);
        // SAFETY: as above.
        let rc = unsafe { rho3_md_load_toml(1, path.as_ptr()) };
        assert_eq!(rc, want, "{f:?}");
        assert_eq!((trans_err(), slot(1).TRANS_ERR), (want, 0));
        assert_eq!((slot(1).RTYP, slot(1).VAR.v34().L56), (35, before));
    }
}
