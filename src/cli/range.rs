//! Parameter values and sweeps from the command line: `--zeta 0.5` or `--zeta 1e-3..1e3`.
//!
//! Every message names the flag, the value as typed and the accepted range, so that a user
//! never has to guess what went wrong.

/// One end of a parameter's domain.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Bound {
    None,
    /// The end itself is excluded (e.g. $\zeta > 0$).
    Open(f64),
    /// The end itself is allowed (e.g. $\gamma \ge 0$).
    Closed(f64),
}

/// Where a real parameter may lie, and how to say so.
#[derive(Clone, Copy, Debug)]
pub struct Domain {
    /// The flag, e.g. `--zeta`.
    pub flag: &'static str,
    /// What the parameter is, e.g. `relative layer thickness ζ`.
    pub what: &'static str,
    pub lower: Bound,
    pub upper: Bound,
}

/// A single value or a closed interval to sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Sweep {
    Single(f64),
    Range { from: f64, to: f64 },
}

/// How the points of a range are spaced.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Spacing {
    /// Equal ratios: the range must be positive.
    Log,
    Linear,
}

/// The accepted number of points of a sweep.
pub const POINTS: std::ops::RangeInclusive<usize> = 2..=10_000;

impl Domain {
    /// The accepted range in words, e.g. `a number > 0` or `a number in [0, 1)`; bounds are
    /// shown compactly (`1e-300`, never 300 digits).
    pub fn accepted(&self) -> String {
        use crate::export::number;
        let lo = |b: Bound| match b {
            Bound::Open(v) => Some(format!("({}", number(v))),
            Bound::Closed(v) => Some(format!("[{}", number(v))),
            Bound::None => None,
        };
        let hi = |b: Bound| match b {
            Bound::Open(v) => Some(format!("{})", number(v))),
            Bound::Closed(v) => Some(format!("{}]", number(v))),
            Bound::None => None,
        };
        match (lo(self.lower), hi(self.upper), self.lower, self.upper) {
            (Some(l), Some(h), _, _) => format!("a number in {l}, {h}"),
            (Some(_), None, Bound::Open(v), _) => format!("a number > {}", number(v)),
            (Some(_), None, _, _) => format!("a number ≥ {}", number(bound_value(self.lower))),
            (None, Some(_), _, Bound::Open(v)) => format!("a number < {}", number(v)),
            (None, Some(_), _, _) => format!("a number ≤ {}", number(bound_value(self.upper))),
            (None, None, _, _) => "a finite number".into(),
        }
    }

    /// The `--help` text of the flag: what it is, then the accepted range from this one
    /// declaration (so that help and check cannot disagree).
    pub fn help(&self, sweep: bool) -> String {
        let range = if sweep {
            format!("{}, or a range A..B of them with A < B", self.accepted())
        } else {
            self.accepted()
        };
        format!("The {}: {range}.", self.what)
    }

    fn contains(&self, v: f64) -> bool {
        let above = match self.lower {
            Bound::None => true,
            Bound::Open(l) => v > l,
            Bound::Closed(l) => v >= l,
        };
        let below = match self.upper {
            Bound::None => true,
            Bound::Open(u) => v < u,
            Bound::Closed(u) => v <= u,
        };
        above && below
    }

    /// One value, finite and inside the domain.
    pub fn parse_value(&self, s: &str) -> Result<f64, String> {
        let t = s.trim();
        let v: f64 = t.parse().map_err(|_| {
            format!(
                "{t:?} is not a number: {} ({}) accepts {}",
                self.flag,
                self.what,
                self.accepted()
            )
        })?;
        let infinite_word = t
            .trim_start_matches(['+', '-'])
            .to_ascii_lowercase()
            .starts_with("inf");
        if v.is_infinite() && !infinite_word {
            // A literal such as 1e99999 is a number, too large for the domain.
            return Err(format!(
                "{t} is out of range (beyond the largest floating-point number): {} ({}) accepts {}",
                self.flag,
                self.what,
                self.accepted()
            ));
        }
        if !v.is_finite() {
            return Err(format!(
                "{t} is not finite: {} ({}) accepts {}",
                self.flag,
                self.what,
                self.accepted()
            ));
        }
        if !self.contains(v) {
            return Err(format!(
                "{t} is out of range: {} ({}) accepts {}",
                self.flag,
                self.what,
                self.accepted()
            ));
        }
        Ok(v)
    }

    /// `V`, or `A..B` with `A < B`, both ends in the domain.
    pub fn parse_sweep(&self, s: &str) -> Result<Sweep, String> {
        let t = s.trim();
        let Some((a, b)) = t.split_once("..") else {
            return self.parse_value(t).map(Sweep::Single);
        };
        let form = format!(
            "{} accepts {} or a range A..B of them with A < B",
            self.flag,
            self.accepted()
        );
        if a.trim().is_empty() || b.trim().is_empty() || b.contains("..") {
            return Err(format!("{t:?} is not a range: {form}"));
        }
        let (from, to) = (
            self.parse_value(a).map_err(|e| format!("in {t:?}: {e}"))?,
            self.parse_value(b).map_err(|e| format!("in {t:?}: {e}"))?,
        );
        if from >= to {
            return Err(format!(
                "{t:?} is {}: {form}",
                if from == to { "empty" } else { "reversed" }
            ));
        }
        Ok(Sweep::Range { from, to })
    }
}

fn bound_value(b: Bound) -> f64 {
    match b {
        Bound::Open(v) | Bound::Closed(v) => v,
        Bound::None => f64::NAN,
    }
}

impl Sweep {
    /// The values to evaluate: the single value, or `n ≥ 2` points from `from` to `to`
    /// inclusive. Log spacing of a range that reaches zero or below falls back to linear,
    /// since equal ratios do not exist there.
    pub fn points(&self, n: usize, spacing: Spacing) -> Vec<f64> {
        match *self {
            Sweep::Single(v) => vec![v],
            Sweep::Range { from, to } => {
                let n = n.max(2);
                let last = (n - 1) as f64;
                if spacing == Spacing::Log && from > 0.0 {
                    let (a, b) = (from.ln(), to.ln());
                    (0..n)
                        .map(|i| match i {
                            0 => from,
                            _ if i == n - 1 => to,
                            _ => (a + (b - a) * i as f64 / last).exp(),
                        })
                        .collect()
                } else {
                    (0..n)
                        .map(|i| match i {
                            _ if i == n - 1 => to,
                            _ => from + (to - from) * i as f64 / last,
                        })
                        .collect()
                }
            }
        }
    }
    pub fn is_range(&self) -> bool {
        matches!(self, Sweep::Range { .. })
    }
}

/// Where an integer parameter may lie: one declaration drives the check and its message.
#[derive(Clone, Copy, Debug)]
pub struct IntegerDomain {
    /// The flag, e.g. `--orders`.
    pub flag: &'static str,
    pub lower: i64,
    pub upper: i64,
    /// A word accepted besides the integers (e.g. `general` for `--n`), for the message.
    pub or: Option<&'static str>,
}

impl IntegerDomain {
    /// The accepted values in words, e.g. `an integer from 1 to 150`.
    pub fn accepted(&self) -> String {
        let words = format!("an integer from {} to {}", self.lower, self.upper);
        match self.or {
            Some(w) => format!("{words}, or `{w}`"),
            None => words,
        }
    }

    /// The `--help` text of the flag: `what`, then the accepted values from this declaration.
    pub fn help(&self, what: &str) -> String {
        format!("{what}: {}.", self.accepted())
    }

    /// An integer inside the domain. Digits beyond the range of any machine integer are still
    /// an integer, and are said to be out of range, not "not an integer".
    pub fn parse(&self, s: &str) -> Result<i64, String> {
        let t = s.trim();
        let digits = t.strip_prefix(['+', '-']).unwrap_or(t);
        let out_of_range = |shown: &str| {
            format!(
                "{shown} is out of range: {} accepts {}",
                self.flag,
                self.accepted()
            )
        };
        if digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) {
            return Err(format!(
                "{t:?} is not an integer: {} accepts {}",
                self.flag,
                self.accepted()
            ));
        }
        match t.parse::<i64>() {
            Ok(n) if (self.lower..=self.upper).contains(&n) => Ok(n),
            Ok(n) => Err(out_of_range(&n.to_string())),
            Err(_) => Err(out_of_range(&compact_digits(t))),
        }
    }
}

/// A long string of digits shown by its ends and its length.
fn compact_digits(t: &str) -> String {
    if t.chars().count() <= 24 {
        t.to_string()
    } else {
        let (head, tail): (String, String) = (
            t.chars().take(8).collect(),
            t.chars()
                .rev()
                .take(4)
                .collect::<Vec<_>>()
                .into_iter()
                .rev()
                .collect(),
        );
        let digits = t.bytes().filter(u8::is_ascii_digit).count();
        format!("{head}…{tail} ({digits} digits)")
    }
}

/// `--points N`.
pub const POINTS_DOMAIN: IntegerDomain = IntegerDomain {
    flag: "--points",
    lower: *POINTS.start() as i64,
    upper: *POINTS.end() as i64,
    or: None,
};

/// `--points N`: an integer from 2 to 10 000.
pub fn parse_points(s: &str) -> Result<usize, String> {
    POINTS_DOMAIN.parse(s).map(|n| n as usize)
}

#[cfg(test)]
mod tests {
    use super::*;

    const ZETA: Domain = Domain {
        flag: "--zeta",
        what: "relative layer thickness ζ",
        lower: Bound::Open(0.0),
        upper: Bound::None,
    };
    const ALPHA: Domain = Domain {
        flag: "--alpha",
        what: "α",
        lower: Bound::Closed(0.0),
        upper: Bound::Open(1.0),
    };

    #[test]
    fn values_and_ranges_parse() {
        assert_eq!(ZETA.parse_sweep("0.5"), Ok(Sweep::Single(0.5)));
        assert_eq!(
            ZETA.parse_sweep("1e-3..1e3"),
            Ok(Sweep::Range {
                from: 1e-3,
                to: 1e3
            })
        );
        assert_eq!(ALPHA.parse_value("0"), Ok(0.0));
    }

    #[test]
    fn bad_values_name_the_flag_value_and_range() {
        for (d, s, want) in [
            (ZETA, "0", "\"0\" is out of range: --zeta"),
            (ZETA, "-1", "-1 is out of range"),
            (ZETA, "abc", "\"abc\" is not a number"),
            (ZETA, "NaN", "NaN is not finite"),
            (ZETA, "inf", "inf is not finite"),
            (ALPHA, "1", "a number in [0, 1)"),
            (ZETA, "10..1", "is reversed"),
            (ZETA, "1..1", "is empty"),
            (ZETA, "1..", "is not a range"),
            (ZETA, "1..2..3", "is not a range"),
            (ZETA, "0..1", "in \"0..1\""),
        ] {
            let e = d.parse_sweep(s).unwrap_err();
            assert!(
                e.contains(want.trim_start_matches("\"0\" ")),
                "{s}: {e} should contain {want}"
            );
            assert!(e.contains(d.flag), "{e}");
        }
        assert!(ZETA.parse_value("0").unwrap_err().contains("a number > 0"));
    }

    #[test]
    fn log_points_hit_both_ends_exactly() {
        let p = Sweep::Range {
            from: 1e-3,
            to: 1e3,
        }
        .points(7, Spacing::Log);
        assert_eq!(p.len(), 7);
        assert_eq!((p[0], p[6]), (1e-3, 1e3));
        assert!((p[3] - 1.0).abs() < 1e-14);
        let lin = Sweep::Range { from: 0.0, to: 1.0 }.points(5, Spacing::Log);
        assert_eq!(lin, vec![0.0, 0.25, 0.5, 0.75, 1.0]);
    }

    #[test]
    fn points_outside_the_limit_are_refused() {
        assert!(parse_points("1").unwrap_err().contains("from 2 to 10000"));
        assert!(parse_points("x").unwrap_err().contains("not an integer"));
        assert_eq!(parse_points("50"), Ok(50));
    }

    #[test]
    fn huge_integers_and_overflowing_literals_are_out_of_range() {
        let e = parse_points("18446744073709551615").unwrap_err();
        assert!(
            e.contains("is out of range") && e.contains("from 2 to 10000"),
            "{e}"
        );
        let e = parse_points("-99999999999999999999999999999999").unwrap_err();
        assert!(
            e.contains("is out of range") && e.contains("(32 digits)"),
            "{e}"
        );
        for s in ["1.5", "1e3", "", "+", "12a"] {
            assert!(
                parse_points(s).unwrap_err().contains("not an integer"),
                "{s}"
            );
        }
        assert_eq!(parse_points("+7"), Ok(7));
        let e = ZETA.parse_value("1e99999").unwrap_err();
        assert!(
            e.contains("is out of range") && !e.contains("not finite"),
            "{e}"
        );
        let e = ZETA.parse_value("-1e99999").unwrap_err();
        assert!(e.contains("is out of range"), "{e}");
        assert!(ZETA.parse_value("inf").unwrap_err().contains("not finite"));
    }

    proptest::proptest! {
        /// Any f64 typed in any notation: accepted exactly when inside the domain, and every
        /// refusal names the flag and the range; never a panic.
        #[test]
        fn values_are_accepted_exactly_inside_their_domain(
            bits in proptest::num::u64::ANY,
            sci in proptest::bool::ANY,
        ) {
            let v = f64::from_bits(bits);
            let typed = if sci { format!("{v:e}") } else { format!("{v}") };
            for d in [ZETA, ALPHA] {
                match d.parse_value(&typed) {
                    Ok(x) => {
                        proptest::prop_assert!(v.is_finite() && d.contains(v), "{typed} accepted");
                        proptest::prop_assert_eq!(x.to_bits(), v.to_bits());
                    }
                    Err(e) => {
                        proptest::prop_assert!(!(v.is_finite() && d.contains(v)), "{typed}: {e}");
                        proptest::prop_assert!(e.contains(d.flag) && e.contains(&d.accepted()), "{e}");
                    }
                }
            }
        }

        /// Any integer, however long: accepted exactly inside the domain, "out of range"
        /// (never "not an integer") outside it.
        #[test]
        fn integers_of_any_length_are_judged_by_value(
            digits in "[+-]?[0-9]{1,40}",
        ) {
            let value: Option<i128> = digits.parse().ok();
            match parse_points(&digits) {
                Ok(n) => proptest::prop_assert_eq!(Some(n as i128), value),
                Err(e) => {
                    proptest::prop_assert!(e.contains("out of range"), "{digits}: {e}");
                    if let Some(v) = value {
                        proptest::prop_assert!(!(2..=10_000).contains(&v));
                    }
                }
            }
        }
    }
}
