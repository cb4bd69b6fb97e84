//! The soak: many random `VTRANP35` and `RTRANP35` calls, interleaved, on every KIN slot,
//! each judged by [`crate::oracle`].
//!
//! `cargo run --release -p rho3-bench --bin rho3-soak -- [CALLS] [SEED]` (default 10⁷ calls,
//! seed [`SEED`]). Slots 1..10 hold the six machine-data fixtures in turn. Every call draws:
//!
//! - the operation (half VTRAN, half RTRAN) and the slot; 1 in 200 calls a KIN outside
//!   1..10 (0, 11, −1, 127, −128), which must give code 8 and touch nothing;
//! - VTRAN: axes within ±200°, ±2000° or ±1e6° (multi-turn), old O, A, T likewise;
//! - RTRAN: 70 % a reachable pose (VTRAN of random joints) with old values off by a
//!   log-uniform 1e-9°..90° per axis plus whole turns up to the domain's 1e6°; 20 % a random
//!   pose in a 6 m box (mostly unreachable); external axes random;
//! - 2 % of all calls get one poisoned input: NaN, ±Inf, 1e300, −1e18, the next double
//!   beyond a bound, or a subnormal.
//!
//! A call passes when the oracle accepts it, and for RTRAN its iteration count is within
//! the documented bound `rtran_iteration_bound(MAX_ITER)`. The soak counts codes per
//! operation and the largest errors of the successes, and keeps the first failures.

use std::collections::BTreeMap;
use std::time::Instant;

use rho3_md::MachineData;
use rho3_t35::domain::{ANGLE_MAX_DEG, POS_MAX_MM};
use rho3_t35::{REALFELD, T35, TTRAN};

use crate::oracle::Model;
use crate::rng::SplitMix;

/// The default seed.
pub const SEED: u64 = 0x7435_5041_4b00_0001;
/// The machine data of the slots, in turn.
pub const MD_FILES: [(&str, &str); 6] = [
    ("piap120", include_str!("../../../fixtures/md/piap120.toml")),
    ("piap150", include_str!("../../../fixtures/md/piap150.toml")),
    (
        "piap_ext",
        include_str!("../../../fixtures/md/piap_ext.toml"),
    ),
    (
        "piap_fold",
        include_str!("../../../fixtures/md/piap_fold.toml"),
    ),
    (
        "piap_short",
        include_str!("../../../fixtures/md/piap_short.toml"),
    ),
    (
        "piap_zero",
        include_str!("../../../fixtures/md/piap_zero.toml"),
    ),
];
/// Failures kept for the report.
const KEEP_FAILURES: usize = 20;

/// What a soak run saw.
#[derive(Debug, Default)]
pub struct SoakReport {
    /// Calls made.
    pub calls: u64,
    /// Calls per (operation, code).
    pub codes: BTreeMap<(&'static str, i16), u64>,
    /// Calls per KIN 1..10 (index 0..9), and invalid KIN at index 10.
    pub per_kin: [u64; 11],
    /// Largest TCP error of a success per operation (mm): VTRAN, RTRAN.
    pub max_err_mm: [f64; 2],
    /// Largest orientation error of a success per operation.
    pub max_err_rot: [f64; 2],
    /// Most RTRAN iterations seen.
    pub max_iter: i16,
    /// Calls the oracle refused.
    pub failed: u64,
    /// The first refusals, with the call.
    pub failures: Vec<String>,
    /// Wall time (s).
    pub seconds: f64,
}

struct Slot {
    model: Model,
    axes: usize,
    max_iter: i16,
}

fn slots(t35: &mut T35) -> Vec<Slot> {
    (1..=10i8)
        .zip(MD_FILES.iter().cycle())
        .map(|(kin, &(name, text))| {
            let md: MachineData = rho3_md::parse_str(text, name).expect("fixture parses");
            md.install(t35, kin).expect("fixture installs");
            let tran: TTRAN = md.to_ttran();
            Slot {
                model: Model::new(&tran).with_zero(md.zero.offset_deg),
                axes: md.robot.axes as usize,
                max_iter: t35.slot(kin).expect("KIN 1..10").VAR.v34().MAX_ITER,
            }
        })
        .collect()
}

fn angle(r: &mut SplitMix) -> f64 {
    let span = [200.0, 2000.0, ANGLE_MAX_DEG][r.below(3) as usize];
    r.uni(-span, span)
}

/// One poisoned value: non-finite, beyond a bound, or harmless but odd.
fn poison(r: &mut SplitMix) -> f64 {
    let next = |x: f64| f64::from_bits(x.to_bits() + 1);
    match r.below(8) {
        0 => f64::NAN,
        1 => f64::INFINITY,
        2 => f64::NEG_INFINITY,
        3 => 1e300,
        4 => -1e18,
        5 => next(ANGLE_MAX_DEG),
        6 => -next(POS_MAX_MM),
        _ => f64::from_bits(1 + r.below(1 << 52)), // a subnormal: inside the domain
    }
}

/// Runs `calls` calls from `seed`.
pub fn run(calls: u64, seed: u64) -> SoakReport {
    let mut t35 = T35::default();
    let sl = slots(&mut t35);
    let mut r = SplitMix(seed);
    let mut rep = SoakReport::default();
    let t0 = Instant::now();
    for call in 0..calls {
        let bad_kin = r.below(200) == 0;
        let k = r.below(10) as usize;
        let kin: i8 = if bad_kin {
            [0, 11, -1, 127, -128][r.below(5) as usize]
        } else {
            k as i8 + 1
        };
        rep.per_kin[if bad_kin { 10 } else { k }] += 1;
        let s = &sl[k];
        let vtran = r.below(2) == 0;
        let mut a: REALFELD = [0.0; 20];
        let mut b: REALFELD = [0.0; 20];
        for x in a.iter_mut().chain(b.iter_mut()).skip(6) {
            *x = r.uni(-5000.0, 5000.0);
        }
        if vtran {
            for x in a.iter_mut().take(6) {
                *x = angle(&mut r);
            }
            for x in b.iter_mut().take(6).skip(3) {
                *x = angle(&mut r);
            }
        } else {
            let kind = r.below(10);
            if kind < 7 {
                let mut mk: REALFELD = a;
                for m in mk.iter_mut().take(6) {
                    *m = r.uni(-180.0, 180.0);
                }
                let mut pose: REALFELD = [0.0; 20];
                if t35.vtranp35(&mk, &mut pose, k as i8 + 1).is_ok() {
                    a[..6].copy_from_slice(&pose[..6]);
                }
                for i in 0..6 {
                    let off = r.log_uni(1e-9, 90.0) * if r.below(2) == 0 { 1.0 } else { -1.0 };
                    let turns = if r.below(4) == 0 {
                        r.uni(-2700.0, 2700.0).round()
                    } else {
                        0.0
                    };
                    b[i] = mk[i] + off + 360.0 * turns;
                }
            } else {
                for x in a.iter_mut().take(3) {
                    *x = r.uni(-3000.0, 3000.0);
                }
                for x in a.iter_mut().take(6).skip(3) {
                    *x = angle(&mut r);
                }
                for x in b.iter_mut().take(6) {
                    *x = angle(&mut r);
                }
            }
        }
        if r.below(50) == 0 {
            let v = poison(&mut r);
            let i = r.below(s.axes as u64) as usize;
            if r.below(2) == 0 {
                a[i] = v
            } else {
                b[i] = v
            }
        }
        let (inp, old) = (a, b);
        let mut out = old;
        let (code, verdict, iters) = if vtran {
            let c = t35
                .vtranp35(&inp, &mut out, kin)
                .err()
                .map_or(0, |e| e.code());
            (c, s.model.check_vtran(&inp, &old, &out, c), 0)
        } else {
            let res = t35.rtranp35(&inp, &mut out, kin);
            let c = res.err().map_or(0, |e| e.code());
            (
                c,
                s.model.check_rtran(&inp, &old, &out, c),
                res.unwrap_or(0),
            )
        };
        let op = if vtran { "vtran" } else { "rtran" };
        *rep.codes.entry((op, code)).or_default() += 1;
        let mut verdict = verdict;
        if bad_kin && code != 8 {
            verdict = Err(format!("KIN {kin} gave code {code}, not 8"));
        }
        if !vtran && code == 0 {
            rep.max_iter = rep.max_iter.max(iters);
            if iters as i32 > rho3_t35::rtran_iteration_bound(s.max_iter) {
                verdict = Err(format!(
                    "{iters} iterations, beyond the bound (2 + 48)·{}",
                    s.max_iter
                ));
            }
        }
        if code == 0 && !bad_kin && verdict.is_ok() {
            let (ep, er) = if vtran {
                s.model.errors(&inp[..6], &out[..6])
            } else {
                s.model.errors(&out[..6], &inp[..6])
            };
            let o = usize::from(!vtran);
            rep.max_err_mm[o] = rep.max_err_mm[o].max(ep);
            rep.max_err_rot[o] = rep.max_err_rot[o].max(er);
        }
        if let Err(why) = verdict {
            rep.failed += 1;
            if rep.failures.len() < KEEP_FAILURES {
                rep.failures.push(format!(
                    "call {call}: {op} KIN {kin} code {code}: {why}\n  in  {:?}\n  old {:?}",
                    &inp[..s.axes],
                    &old[..s.axes]
                ));
            }
        }
        rep.calls += 1;
    }
    rep.seconds = t0.elapsed().as_secs_f64();
    rep
}

impl SoakReport {
    /// The human summary the binary prints.
    pub fn render(&self) -> String {
        let mut s = format!(
            "soak: {} calls in {:.1} s ({:.2} µs per call, oracle included), {} refused by the oracle\n",
            self.calls,
            self.seconds,
            1e6 * self.seconds / self.calls.max(1) as f64,
            self.failed
        );
        for op in ["vtran", "rtran"] {
            let parts: Vec<String> = self
                .codes
                .iter()
                .filter(|((o, _), _)| *o == op)
                .map(|((_, c), n)| format!("{c}: {n}"))
                .collect();
            s += &format!("  {op} codes: {}\n", parts.join(", "));
        }
        s += &format!(
            "  calls per KIN 1..10: {:?}, invalid KIN: {}\n",
            &self.per_kin[..10],
            self.per_kin[10]
        );
        s += &format!(
            "  largest error of a success: VTRAN {:.2e} mm / {:.2e}, RTRAN {:.2e} mm / {:.2e}; most RTRAN iterations {}\n",
            self.max_err_mm[0], self.max_err_rot[0], self.max_err_mm[1], self.max_err_rot[1], self.max_iter
        );
        for f in &self.failures {
            s += &format!("FAIL {f}\n");
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_short_soak_passes_and_covers_every_slot_and_code_family() {
        let rep = run(20_000, SEED);
        assert_eq!(rep.failed, 0, "{}", rep.render());
        assert!(rep.per_kin.iter().all(|&n| n > 0), "{:?}", rep.per_kin);
        for (op, code) in [
            ("vtran", 0),
            ("vtran", 7),
            ("vtran", 14),
            ("rtran", 0),
            ("rtran", 2),
            ("rtran", 8),
            ("rtran", 14),
        ] {
            assert!(
                rep.codes.get(&(op, code)).copied().unwrap_or(0) > 0,
                "no {op} code {code}: {}",
                rep.render()
            );
        }
    }
}
