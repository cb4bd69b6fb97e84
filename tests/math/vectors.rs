//! `math-vectors OUT.bin`: the arguments and the Rust `libm` results that the Pascal
//! reference's portable math (`pascal_ref/t35_math.pas`) must reproduce bit for bit.
//!
//! `make -C pascal_ref math-check` runs this, then `pascal_ref/build/t35_math_check OUT.bin`,
//! which recomputes every record with `LM_SIN`, `LM_COS`, … and fails on the first bit that
//! differs (issue 14). The file is a test artifact, not a golden file: the golden files stay
//! written by the Pascal reference alone.
//!
//! Format: little-endian records of five `u64`: function id ([`Func`]), the bits of `x`, of `y`
//! (atan2's second argument, else 0), of the result, and of the second result (sincos's
//! cosine, else 0).
//!
//! Arguments: every reduction and polynomial boundary of the msun kernels (the high-word
//! thresholds of sin, cos, tan, atan, atan2, acos, exp, log and `__rem_pio2`) with random low
//! words and their neighbouring doubles, ±0, subnormals, ±inf and NaN, the multiples of π/2
//! up to the medium reduction bound and the doubles next to them, whole degrees up to the
//! input domain (1e6°), and random values over each function's range, uniform and
//! log-uniform. Trigonometric arguments stay below 2^20·π/2, the range the port reduces
//! (beyond it the reference stops by design; `pascal_ref/README.md`, "Portable math").

use std::io::{BufWriter, Write};

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// The functions, as the Pascal checker numbers them.
#[derive(Clone, Copy, Debug)]
#[repr(u64)]
enum Func {
    Sin = 0,
    Cos = 1,
    Sincos = 2,
    Tan = 3,
    Atan = 4,
    Atan2 = 5,
    Acos = 6,
    Exp = 7,
    Log = 8,
}

/// High word at and beyond which `__rem_pio2` needs `__rem_pio2_large` (|x| ≥ 2^20·π/2).
const MEDIUM_HI: u32 = 0x4139_21fb;
/// π/2 as the kernels see it.
const PIO2: f64 = core::f64::consts::FRAC_PI_2;
/// Degrees to radians, the core's factor (`consts::DEG_TO_RAD`).
const DEG_TO_RAD: f64 = core::f64::consts::PI / 180.0;
/// The input domain's angle bound (degrees), `domain::ANGLE_MAX_DEG`.
const ANGLE_MAX_DEG: f64 = 1e6;
/// Random records per function and argument class.
const RANDOM_PER_CLASS: usize = 40_000;

/// The record writer, with a count per function.
struct Out {
    w: BufWriter<std::fs::File>,
    counts: [usize; 9],
}

impl Out {
    fn rec(&mut self, f: Func, x: f64, y: f64, r1: f64, r2: f64) {
        for v in [
            f as u64,
            x.to_bits(),
            y.to_bits(),
            r1.to_bits(),
            r2.to_bits(),
        ] {
            self.w
                .write_all(&v.to_le_bytes())
                .expect("math-vectors: write");
        }
        self.counts[f as usize] += 1;
    }

    /// sin, cos, sincos and tan of `x`, when `x` is inside the reduced range.
    fn trig(&mut self, x: f64) {
        if ((x.to_bits() >> 32) as u32 & 0x7fff_ffff) >= MEDIUM_HI && x.is_finite() {
            return;
        }
        self.rec(Func::Sin, x, 0.0, libm::sin(x), 0.0);
        self.rec(Func::Cos, x, 0.0, libm::cos(x), 0.0);
        let (s, c) = libm::sincos(x);
        self.rec(Func::Sincos, x, 0.0, s, c);
        self.rec(Func::Tan, x, 0.0, libm::tan(x), 0.0);
    }

    fn atan(&mut self, x: f64) {
        self.rec(Func::Atan, x, 0.0, libm::atan(x), 0.0);
    }

    fn atan2(&mut self, y: f64, x: f64) {
        self.rec(Func::Atan2, x, y, libm::atan2(y, x), 0.0);
    }

    fn acos(&mut self, x: f64) {
        self.rec(Func::Acos, x, 0.0, libm::acos(x), 0.0);
    }

    fn exp(&mut self, x: f64) {
        self.rec(Func::Exp, x, 0.0, libm::exp(x), 0.0);
    }

    fn log(&mut self, x: f64) {
        self.rec(Func::Log, x, 0.0, libm::log(x), 0.0);
    }
}

/// The doubles within `k` ulps of `x` (both signs of `x` too).
fn around(x: f64, k: u64) -> impl Iterator<Item = f64> {
    let b = x.abs().to_bits();
    (b.saturating_sub(k)..=b.saturating_add(k))
        .map(f64::from_bits)
        .filter(|v| v.is_finite())
        .flat_map(|v| [v, -v])
}

/// Doubles with high word `hi` (sign cleared) and `n` random low words, plus the extremes.
fn with_high_word(rng: &mut ChaCha8Rng, hi: u32, n: usize) -> Vec<f64> {
    let mut v = vec![0u32, 1, 0xffff_ffff, 0x8000_0000];
    v.extend((0..n).map(|_| rng.gen::<u32>()));
    v.into_iter()
        .map(|lo| f64::from_bits(u64::from(hi) << 32 | u64::from(lo)))
        .flat_map(|x| [x, -x])
        .collect()
}

/// Log-uniform magnitude between 2^`lo` and 2^`hi`, random sign.
fn log_uniform(rng: &mut ChaCha8Rng, lo: f64, hi: f64) -> f64 {
    let m = libm::exp2(rng.gen_range(lo..hi));
    if rng.gen::<bool>() {
        m
    } else {
        -m
    }
}

/// Any finite double with uniformly random bits.
fn any_finite(rng: &mut ChaCha8Rng) -> f64 {
    loop {
        let x = f64::from_bits(rng.gen());
        if x.is_finite() {
            return x;
        }
    }
}

/// The special values every function sees.
fn specials() -> Vec<f64> {
    let mut v = vec![
        0.0,
        -0.0,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NAN,
        f64::MIN_POSITIVE,
        -f64::MIN_POSITIVE,
        f64::from_bits(1),
        -f64::from_bits(1),
        f64::from_bits(0x000f_ffff_ffff_ffff),
        f64::MAX,
        -f64::MAX,
        1.0,
        -1.0,
        0.5,
        -0.5,
        2.0,
    ];
    // Subnormals.
    v.extend((0..52).map(|k| f64::from_bits(1u64 << k)));
    v.extend((0..52).map(|k| -f64::from_bits((1u64 << k) | 1)));
    v
}

fn trig_vectors(o: &mut Out, rng: &mut ChaCha8Rng) {
    for x in specials() {
        o.trig(x);
    }
    // The high-word thresholds of sin/cos/tan/sincos and of __rem_pio2, with their
    // neighbouring high words.
    let thresholds = [
        0x3e40_0000u32, // 2^-27 (tan)
        0x3e46_a09e,    // 2^-27·√2 (cos, sincos)
        0x3e50_0000,    // 2^-26 (sin)
        0x3fe5_9428,    // 0.6744 (k_tan's big)
        0x3fe9_21fb,    // π/4
        0x3ff9_21fb,    // π/2 (medium case)
        0x4002_d97c,    // 3π/4
        0x4009_21fb,    // π (medium case)
        0x400f_6a7a,    // 5π/4
        0x4012_d97c,    // 3π/2 (medium case)
        0x4015_fdbc,    // 7π/4
        0x4019_21fb,    // 2π (medium case)
        0x401c_463b,    // 9π/4
        0x4139_21fa,    // just below 2^20·π/2
    ];
    for &t in &thresholds {
        for hi in t.saturating_sub(1)..=t + 1 {
            for x in with_high_word(rng, hi, 200) {
                o.trig(x);
            }
        }
    }
    // Multiples of π/2 up to the medium bound, and the doubles right next to them.
    for k in (-64i64..=64).chain((0..2_000).map(|_| rng.gen_range(-(1i64 << 20)..(1i64 << 20)))) {
        for x in around(k as f64 * PIO2, 3) {
            o.trig(x);
        }
    }
    // Whole degrees as users type them, up to the input domain, and just beyond the
    // coupled values the domain still admits.
    for d in (-720i64..=720)
        .chain((0..20_000).map(|_| rng.gen_range(-(ANGLE_MAX_DEG as i64)..=(ANGLE_MAX_DEG as i64))))
    {
        o.trig(d as f64 * DEG_TO_RAD);
    }
    for x in around(ANGLE_MAX_DEG * DEG_TO_RAD, 4) {
        o.trig(x);
    }
    // Random: the working range, a few turns, the whole domain, log-uniform magnitudes.
    for _ in 0..RANDOM_PER_CLASS {
        o.trig(rng.gen_range(-core::f64::consts::PI..core::f64::consts::PI));
        o.trig(rng.gen_range(-20.0..20.0));
        o.trig(rng.gen_range(-17_453.3..17_453.3));
        o.trig(log_uniform(rng, -1074.0, 20.6));
        o.trig(log_uniform(rng, -30.0, 3.0));
    }
}

fn atan_vectors(o: &mut Out, rng: &mut ChaCha8Rng) {
    for x in specials() {
        o.atan(x);
    }
    for &t in &[
        0x3e40_0000u32, // 2^-27
        0x3fdc_0000,    // 7/16
        0x3fe6_0000,    // 11/16
        0x3ff3_0000,    // 19/16
        0x4003_8000,    // 39/16
        0x4410_0000,    // 2^66
    ] {
        for hi in t - 1..=t + 1 {
            for x in with_high_word(rng, hi, 300) {
                o.atan(x);
            }
        }
    }
    for _ in 0..RANDOM_PER_CLASS {
        o.atan(rng.gen_range(-3.0..3.0));
        o.atan(log_uniform(rng, -1074.0, 1023.9));
        o.atan(log_uniform(rng, -40.0, 70.0));
        o.atan(any_finite(rng));
    }
}

fn atan2_vectors(o: &mut Out, rng: &mut ChaCha8Rng) {
    let sp = specials();
    for &y in &sp {
        for &x in &sp {
            o.atan2(y, x);
        }
    }
    // |y/x| around 2^64 and 2^-64 (the early returns), and x = 1 exactly.
    for _ in 0..2_000 {
        let x = log_uniform(rng, -500.0, 500.0);
        let e = [64.0, -64.0][rng.gen_range(0..2)];
        let y = x * libm::exp2(e) * rng.gen_range(0.5..2.0);
        o.atan2(y, x);
        o.atan2(-y, x);
        o.atan2(x, y);
        o.atan2(y, 1.0);
    }
    for _ in 0..RANDOM_PER_CLASS {
        // Points on circles, as the kinematics forms them.
        let t = rng.gen_range(-core::f64::consts::PI..core::f64::consts::PI);
        let r = log_uniform(rng, -40.0, 17.0).abs();
        o.atan2(r * libm::sin(t), r * libm::cos(t));
        o.atan2(
            rng.gen_range(-2000.0..2000.0),
            rng.gen_range(-2000.0..2000.0),
        );
        o.atan2(
            log_uniform(rng, -1074.0, 1023.9),
            log_uniform(rng, -1074.0, 1023.9),
        );
        o.atan2(any_finite(rng), any_finite(rng));
    }
}

fn acos_vectors(o: &mut Out, rng: &mut ChaCha8Rng) {
    for x in specials() {
        o.acos(x);
    }
    for x in [1.0, 0.5, 1.0 - f64::EPSILON / 2.0] {
        for v in around(x, 40) {
            o.acos(v);
        }
    }
    for &t in &[0x3c60_0000u32, 0x3fe0_0000, 0x3fef_ffff, 0x3ff0_0000] {
        for x in with_high_word(rng, t, 300) {
            o.acos(x);
        }
    }
    for _ in 0..RANDOM_PER_CLASS {
        o.acos(rng.gen_range(-1.0..=1.0));
        o.acos(log_uniform(rng, -70.0, 0.0));
    }
}

fn exp_vectors(o: &mut Out, rng: &mut ChaCha8Rng) {
    for x in specials() {
        o.exp(x);
    }
    // exp.rs's overflow and underflow thresholds, as its literals round.
    for x in [
        f64::from_bits(0x4086_2e42_fefa_39ef), // 709.782712893383973096
        f64::from_bits(0xc086_232b_dd7a_bcd2), // -708.39641853226410622
        f64::from_bits(0xc087_4910_d52d_3051), // -745.13321910194110842
    ] {
        for v in around(x, 20) {
            o.exp(v);
        }
    }
    for &t in &[0x3e30_0000u32, 0x3fd6_2e42, 0x3ff0_a2b2, 0x4086_232b] {
        for hi in t - 1..=t + 1 {
            for x in with_high_word(rng, hi, 300) {
                o.exp(x);
            }
        }
    }
    for _ in 0..RANDOM_PER_CLASS {
        o.exp(rng.gen_range(-746.0..710.0));
        o.exp(rng.gen_range(-30.0..30.0));
        o.exp(log_uniform(rng, -60.0, 0.0));
    }
}

fn log_vectors(o: &mut Out, rng: &mut ChaCha8Rng) {
    for x in specials() {
        o.log(x);
    }
    for v in around(1.0, 200) {
        o.log(v);
    }
    for &t in &[0x0010_0000u32, 0x3fe6_a09e, 0x3ff0_0000, 0x7fef_ffff] {
        for x in with_high_word(rng, t, 300) {
            o.log(x.abs());
        }
    }
    for _ in 0..RANDOM_PER_CLASS {
        o.log(log_uniform(rng, -1074.0, 1023.9).abs());
        o.log(rng.gen_range(0.5..2.0));
        o.log(log_uniform(rng, -40.0, 20.0).abs());
    }
}

fn main() {
    let path = std::env::args_os().nth(1).unwrap_or_else(|| {
        eprintln!("usage: math-vectors OUT.bin");
        std::process::exit(2);
    });
    let file = std::fs::File::create(&path).unwrap_or_else(|e| {
        eprintln!(
            "math-vectors: {}: {e}",
            std::path::Path::new(&path).display()
        );
        std::process::exit(2);
    });
    let mut o = Out {
        w: BufWriter::new(file),
        counts: [0; 9],
    };
    let mut rng = ChaCha8Rng::seed_from_u64(0x7435_6d61_7468);
    trig_vectors(&mut o, &mut rng);
    atan_vectors(&mut o, &mut rng);
    atan2_vectors(&mut o, &mut rng);
    acos_vectors(&mut o, &mut rng);
    exp_vectors(&mut o, &mut rng);
    log_vectors(&mut o, &mut rng);
    o.w.flush().expect("math-vectors: write");
    let names = [
        "sin", "cos", "sincos", "tan", "atan", "atan2", "acos", "exp", "log",
    ];
    let total: usize = o.counts.iter().sum();
    let per: Vec<String> = names
        .iter()
        .zip(o.counts)
        .map(|(n, c)| format!("{n} {c}"))
        .collect();
    println!("math-vectors: {total} records ({})", per.join(", "));
}
