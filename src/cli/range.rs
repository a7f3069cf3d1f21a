//! Parameter values and sweeps from the command line: `--zeta 0.5` or `--zeta 1e-3..1e3`.
//!
//! Every message names the flag, the value as typed and the accepted range, so that a user
//! never has to guess what went wrong.

use asym::domain::{Domain, IntegerDomain};

/// A real-valued flag: its name on the command line and the library's declared domain of the
/// parameter it sets, which drives the parsing, the messages and the `--help` text.
#[derive(Clone, Copy, Debug)]
pub struct Flag {
    /// The flag, e.g. `--zeta`.
    pub flag: &'static str,
    pub domain: Domain,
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

impl Flag {
    pub const fn new(flag: &'static str, domain: Domain) -> Flag {
        Flag { flag, domain }
    }

    /// The accepted range in words, from the library's declaration.
    pub fn accepted(&self) -> String {
        self.domain.accepted()
    }

    /// The `--help` text of the flag: what it is, then the accepted range from the one
    /// declaration (so that help and check cannot disagree).
    pub fn help(&self, sweep: bool) -> String {
        let range = if sweep {
            format!("{}, or a range A..B of them with A < B", self.accepted())
        } else {
            self.accepted()
        };
        format!("The {}: {range}.", self.domain.what)
    }

    /// A refusal of `shown`, naming the flag, the parameter and the accepted range.
    fn refuse(&self, shown: &str, why: &str) -> String {
        format!(
            "{shown} {why}: {} ({}) accepts {}",
            self.flag,
            self.domain.what,
            self.accepted()
        )
    }

    /// One value, finite and inside the domain.
    pub fn parse_value(&self, s: &str) -> Result<f64, String> {
        let t = s.trim();
        let v: f64 = t
            .parse()
            .map_err(|_| self.refuse(&format!("{t:?}"), "is not a number"))?;
        let infinite_word = t
            .trim_start_matches(['+', '-'])
            .to_ascii_lowercase()
            .starts_with("inf");
        if v.is_infinite() && !infinite_word {
            // A literal such as 1e99999 is a number, too large for the domain.
            return Err(self.refuse(
                t,
                "is out of range (beyond the largest floating-point number)",
            ));
        }
        if !v.is_finite() {
            return Err(self.refuse(t, "is not finite"));
        }
        self.domain
            .check(v)
            .map_err(|_| self.refuse(t, "is out of range"))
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

    /// The clap value parser of a single value.
    pub fn value_parser(self) -> impl Fn(&str) -> Result<f64, String> + Clone + Send + Sync {
        move |s| self.parse_value(s)
    }

    /// The clap value parser of a value or a range `A..B`.
    pub fn sweep_parser(self) -> impl Fn(&str) -> Result<Sweep, String> + Clone + Send + Sync {
        move |s| self.parse_sweep(s)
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
}

/// An integer flag: its name and the library's declared domain. The one integer parser of
/// the command line.
#[derive(Clone, Copy, Debug)]
pub struct IntegerFlag {
    /// The flag, e.g. `--orders`.
    pub flag: &'static str,
    pub domain: IntegerDomain,
    /// A word accepted besides the integers (e.g. `general` for `--n`), for the message.
    pub or: Option<&'static str>,
}

impl IntegerFlag {
    pub const fn new(flag: &'static str, domain: IntegerDomain) -> IntegerFlag {
        IntegerFlag {
            flag,
            domain,
            or: None,
        }
    }

    /// The accepted values in words, e.g. `an integer from 1 to 150`.
    pub fn accepted(&self) -> String {
        let words = self.domain.accepted();
        match self.or {
            Some(w) => format!("{words}, or `{w}`"),
            None => words,
        }
    }

    /// The `--help` text of the flag: `what`, then the accepted values from the declaration.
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
            Ok(n) => self
                .domain
                .check(n)
                .map_err(|_| out_of_range(&n.to_string())),
            Err(_) => Err(out_of_range(&compact_digits(t))),
        }
    }

    /// The clap value parser, into the integer type the program uses (every value of the
    /// domain fits it; a domain that does not is a bug caught by the tests of each flag).
    pub fn parser<T>(self) -> impl Fn(&str) -> Result<T, String> + Clone + Send + Sync
    where
        T: TryFrom<i64>,
    {
        move |s| {
            let n = self.parse(s)?;
            T::try_from(n).map_err(|_| format!("{n} does not fit {}", self.flag))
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

/// `--points N`: how many points a sweep has (a command-line choice, so declared here).
pub const POINTS_FLAG: IntegerFlag = IntegerFlag::new(
    "--points",
    IntegerDomain::new(
        "N",
        "number of points of a sweep",
        *POINTS.start() as i64,
        *POINTS.end() as i64,
    ),
);

#[cfg(test)]
mod tests {
    use super::*;

    use asym::response::{IncompressibleLayer, PoroelasticLayer};

    const ZETA: Flag = Flag::new("--zeta", IncompressibleLayer::ZETA);
    const ALPHA: Flag = Flag::new("--alpha", PoroelasticLayer::ALPHA);

    fn parse_points(s: &str) -> Result<usize, String> {
        POINTS_FLAG.parser::<usize>()(s)
    }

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
                        proptest::prop_assert!(d.domain.contains(v), "{typed} accepted");
                        proptest::prop_assert_eq!(x.to_bits(), v.to_bits());
                    }
                    Err(e) => {
                        proptest::prop_assert!(!d.domain.contains(v), "{typed}: {e}");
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
