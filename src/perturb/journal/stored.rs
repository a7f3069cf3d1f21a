//! The closed forms of the journal's soft orders, stored as derived.
//!
//! [`HigherOrders::derive`] and [`TorqueOrders::derive`] recover $F_{t,2}$, $C_2$, $F_{r,3}$,
//! $M_2$ and $M_{o,2}$ as rational functions of $t$ from a few hundred exact solves; that is
//! most of what a single-ε command would wait for, and the result never changes unless the
//! recursion does. So the derived forms are kept in `closed_forms.txt` (this folder) and read
//! back here. They stay correct because the tests re-derive both and require the file to be
//! exactly their rendering ([`render`]); a stale file fails the tests with the command that
//! rewrites it.
//!
//! Format, one item per line, numbers in decimal: a version line; `higher` with the three
//! degree bounds and the count of confirming nodes, then three functions; `torques` likewise
//! with two. A function is `function NAME PI_POWER`, then `numer` and the coefficients of
//! $N(t)$ from $t^0$ (`n` or `n/d`), then `denom` and pairs (factor index, exponent) into
//! $1-t$, $1+t$, $1+t^2$, $t^4+4t^2+1$.

use super::sommerfeld::{t_factors, HigherOrders, TFunction, TorqueOrders};
use crate::exact::{Poly, Rational};

/// The first line: bump it when the format changes.
const VERSION: &str = "asym journal closed forms, format 1";

/// The stored forms, as committed.
pub const STORED: &str = include_str!("closed_forms.txt");

/// The file's text for the given forms.
pub fn render(higher: &HigherOrders, torques: &TorqueOrders) -> String {
    let mut out = String::new();
    out.push_str(VERSION);
    out.push('\n');
    let [a, b, c] = higher.degree_bounds;
    out.push_str(&format!("higher {a} {b} {c} {}\n", higher.confirmed_at));
    for (name, f) in [
        ("force_t2", &higher.force_t2),
        ("load2", &higher.load2),
        ("force_r3", &higher.force_r3),
    ] {
        function(&mut out, name, f);
    }
    let [m, o] = torques.degree_bounds;
    out.push_str(&format!("torques {m} {o} {}\n", torques.confirmed_at));
    for (name, f) in [
        ("torque2", &torques.torque2),
        ("outer_torque2", &torques.outer_torque2),
    ] {
        function(&mut out, name, f);
    }
    out
}

fn function(out: &mut String, name: &str, f: &TFunction) {
    out.push_str(&format!("function {name} {}\nnumer", f.pi_power));
    for c in f.numer.coeffs() {
        out.push_str(&format!(" {c}"));
    }
    out.push_str("\ndenom");
    let factors = t_factors();
    for (d, m) in &f.denom {
        let i = factors
            .iter()
            .position(|x| x == d)
            .expect("a closed form's denominator is one of the substitution's factors");
        out.push_str(&format!(" {i} {m}"));
    }
    out.push('\n');
}

/// Reads forms written by [`render`]; `None` for any other text.
pub fn parse(text: &str) -> Option<(HigherOrders, TorqueOrders)> {
    let mut lines = text.lines();
    if lines.next()? != VERSION {
        return None;
    }
    let mut next = || lines.next();
    let numbers = |line: &str, key: &str| -> Option<Vec<usize>> {
        line.strip_prefix(key)?
            .split_whitespace()
            .map(|w| w.parse().ok())
            .collect()
    };
    let higher = numbers(next()?, "higher")?;
    let [a, b, c, confirmed] = higher[..] else {
        return None;
    };
    let force_t2 = read_function(&mut next, "force_t2")?;
    let load2 = read_function(&mut next, "load2")?;
    let force_r3 = read_function(&mut next, "force_r3")?;
    let torques = numbers(next()?, "torques")?;
    let [m, o, confirmed_torques] = torques[..] else {
        return None;
    };
    let torque2 = read_function(&mut next, "torque2")?;
    let outer_torque2 = read_function(&mut next, "outer_torque2")?;
    if next().is_some() {
        return None;
    }
    Some((
        HigherOrders {
            force_t2,
            load2,
            force_r3,
            degree_bounds: [a, b, c],
            confirmed_at: confirmed,
        },
        TorqueOrders {
            torque2,
            outer_torque2,
            degree_bounds: [m, o],
            confirmed_at: confirmed_torques,
        },
    ))
}

fn read_function<'a>(next: &mut impl FnMut() -> Option<&'a str>, name: &str) -> Option<TFunction> {
    let head = next()?.strip_prefix("function ")?;
    let (n, pi) = head.split_once(' ')?;
    if n != name {
        return None;
    }
    let coeffs: Vec<Rational> = next()?
        .strip_prefix("numer")?
        .split_whitespace()
        .map(|w| w.parse().ok())
        .collect::<Option<_>>()?;
    let pairs: Vec<usize> = next()?
        .strip_prefix("denom")?
        .split_whitespace()
        .map(|w| w.parse().ok())
        .collect::<Option<_>>()?;
    let factors = t_factors();
    let denom = pairs
        .chunks(2)
        .map(|p| match p {
            [i, m] => Some((factors.get(*i)?.clone(), u32::try_from(*m).ok()?)),
            _ => None,
        })
        .collect::<Option<_>>()?;
    Some(TFunction {
        pi_power: pi.parse().ok()?,
        numer: Poly::from_coeffs(&coeffs),
        denom,
    })
}

/// The stored forms, read once per process.
pub fn stored() -> Option<&'static (HigherOrders, TorqueOrders)> {
    static STORED_FORMS: std::sync::OnceLock<Option<(HigherOrders, TorqueOrders)>> =
        std::sync::OnceLock::new();
    STORED_FORMS.get_or_init(|| parse(STORED)).as_ref()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Where the file lives, for the message and for rewriting it.
    const FILE: &str = "src/perturb/journal/closed_forms.txt";

    #[test]
    fn stored_closed_forms_are_what_the_recursion_derives() {
        let higher = HigherOrders::derive().expect("the closed forms derive");
        let torques = TorqueOrders::derive().expect("the torque forms derive");
        let text = render(&higher, &torques);
        if std::env::var_os("ASYM_UPDATE_STORED").is_some() {
            let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(FILE);
            let tmp = path.with_extension("txt.tmp");
            std::fs::write(&tmp, &text).unwrap();
            std::fs::rename(&tmp, &path).unwrap();
            return;
        }
        assert!(
            text == STORED,
            "{FILE} is stale: rewrite it with `ASYM_UPDATE_STORED=1 cargo test --release --lib stored_closed_forms`"
        );
        // And it reads back to the very objects derived.
        assert_eq!(parse(STORED), Some((higher, torques)));
    }

    #[test]
    fn other_text_is_refused() {
        assert!(parse("").is_none());
        assert!(parse(&STORED.replace("format 1", "format 0")).is_none());
        assert!(parse(&STORED.replacen("function load2", "function load3", 1)).is_none());
        assert!(parse(&format!("{STORED}extra\n")).is_none());
    }
}
