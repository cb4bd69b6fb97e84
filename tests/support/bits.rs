//! Bit-for-bit parity of the Rust core with the Pascal reference (issue 14).
//!
//! Both sides compute with the same IEEE double operations in the same order and with the
//! same trigonometry (`libm` in Rust, its Pascal port `pascal_ref/t35_math.pas`), so every
//! result is expected to be the same double. The golden files print 17 significant digits,
//! correctly rounded (FPC's `Str`), which Rust's parser reads back to exactly the double the
//! reference held; a parsed golden value is therefore compared by its bits.
//!
//! A difference is measured in ulps: the number of doubles between the two values (0 only
//! for the same value; `+0` against `-0` is a difference of 0 ulps but not bit-identical).

/// `true` when `a` and `b` are the same double, or both NaN (the files spell every NaN
/// `NaN`, so the payload is not compared).
pub fn identical(a: f64, b: f64) -> bool {
    a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
}

/// The doubles between `a` and `b` on the number line (0 for `+0` against `-0`);
/// `u64::MAX` when exactly one of them is NaN.
pub fn ulps(a: f64, b: f64) -> u64 {
    match (a.is_nan(), b.is_nan()) {
        (true, true) => return 0,
        (false, false) => {}
        _ => return u64::MAX,
    }
    // Monotone map of the doubles onto the integers: -0 and +0 both on 0.
    let key = |x: f64| -> i128 {
        let m = i128::from(x.to_bits() & 0x7fff_ffff_ffff_ffff);
        if x.is_sign_negative() {
            -m
        } else {
            m
        }
    };
    u64::try_from((key(a) - key(b)).unsigned_abs()).unwrap_or(u64::MAX)
}

/// The parity of a set of compared values: how many, how many not bit-identical, the
/// largest difference in ulps and where it was.
#[derive(Clone, Debug, Default)]
pub struct Parity {
    /// Values compared.
    pub values: usize,
    /// Values whose bits differ (NaN against NaN counts as identical).
    pub differ: usize,
    /// Largest difference in ulps.
    pub max_ulps: u64,
    /// Case id and column of the largest difference (empty while none).
    pub worst: String,
}

impl Parity {
    /// Counts one comparison of the expected (Pascal) and the actual (Rust) value at `at`
    /// (case id and column); `true` when they are bit-identical.
    pub fn see(&mut self, exp: f64, act: f64, at: &str) -> bool {
        self.values += 1;
        if identical(exp, act) {
            return true;
        }
        self.differ += 1;
        let u = ulps(exp, act);
        if u > self.max_ulps || self.worst.is_empty() {
            self.max_ulps = self.max_ulps.max(u);
            self.worst = at.to_string();
        }
        false
    }

    /// Adds the counts of `other`.
    pub fn merge(&mut self, other: &Parity) {
        self.values += other.values;
        self.differ += other.differ;
        if other.differ > 0 && (other.max_ulps > self.max_ulps || self.worst.is_empty()) {
            self.max_ulps = other.max_ulps;
            self.worst = other.worst.clone();
        }
    }

    /// One line: "N values, D not bit-identical, max U ulp (at)".
    pub fn summary(&self) -> String {
        let mut s = format!(
            "{} values, {} not bit-identical, max {} ulp",
            self.values, self.differ, self.max_ulps
        );
        if self.differ > 0 {
            s += &format!(" ({})", self.worst);
        }
        s
    }
}

/// A mismatch line: the case, the column, both values with their bits, and the ulps.
pub fn mismatch(at: &str, exp: f64, act: f64) -> String {
    format!(
        "{at}: expected (Pascal) {exp:e} [{:016x}], actual (Rust) {act:e} [{:016x}], {} ulp",
        exp.to_bits(),
        act.to_bits(),
        ulps(exp, act)
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ulps_count_the_doubles_between() {
        assert_eq!(ulps(1.0, 1.0), 0);
        assert_eq!(ulps(1.0, f64::from_bits(1.0f64.to_bits() + 3)), 3);
        assert_eq!(ulps(0.0, -0.0), 0);
        assert!(!identical(0.0, -0.0));
        assert_eq!(ulps(f64::from_bits(1), -f64::from_bits(1)), 2);
        assert_eq!(ulps(f64::NAN, 1.0), u64::MAX);
        assert!(identical(f64::NAN, -f64::NAN));
    }

    #[test]
    fn parity_keeps_the_worst() {
        let mut p = Parity::default();
        assert!(p.see(2.0, 2.0, "a"));
        assert!(!p.see(2.0, f64::from_bits(2.0f64.to_bits() + 2), "b"));
        assert!(!p.see(2.0, f64::from_bits(2.0f64.to_bits() + 1), "c"));
        assert_eq!(
            (p.values, p.differ, p.max_ulps, p.worst.as_str()),
            (3, 2, 2, "b")
        );
        let mut q = Parity::default();
        q.merge(&p);
        assert_eq!((q.values, q.differ, q.max_ulps), (3, 2, 2));
    }
}
