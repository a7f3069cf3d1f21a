//! What a person reads in a terminal.

use super::{Quantity, Report};
use std::fmt::Write;

pub(super) fn render(r: &Report) -> String {
    let mut o = String::new();
    let _ = writeln!(o, "{}", r.title);
    for (_, text) in &r.model {
        let _ = writeln!(o, "  {text}");
    }
    let _ = writeln!(o, "  ({})", r.parameters_text());
    for s in &r.series {
        let _ = writeln!(o, "\n{}", s.title);
        // Each formula rendered once (the costly part of a large report), over the cores.
        let texts = crate::parallel::map(&s.entries, Quantity::text);
        let width = texts
            .iter()
            .map(|t| t.chars().count())
            .filter(|&w| w <= 60)
            .max()
            .unwrap_or(0);
        for (k, (q, t)) in s.entries.iter().zip(texts).enumerate() {
            let lhs = format!("{}_{k}", s.symbol);
            match q.value() {
                Some(_) if q.estimate().is_some() => {
                    let _ = writeln!(o, "  {lhs:<5} = {t}  [{}]", q.method());
                }
                Some(v) => {
                    let pad = width.saturating_sub(t.chars().count());
                    let _ = writeln!(o, "  {lhs:<5} = {t}{}  ≈ {}", " ".repeat(pad), decimal(v));
                }
                None => {
                    let _ = writeln!(o, "  {lhs:<5} = {t}");
                }
            }
        }
    }
    for f in &r.facts {
        let _ = writeln!(o, "\n{}\n  {}", f.title, f.text());
        if let Some(c) = &f.remark {
            let _ = writeln!(o, "  {c}");
        }
    }
    if !r.checks.is_empty() {
        let t = r.checks_table();
        let _ = write!(o, "\n{}\n{}", t.title, t.text());
        for (i, c) in r.checks.iter().enumerate() {
            if let Some(e) = &c.evidence {
                let _ = writeln!(o, "  [{}] {e}", i + 1);
            }
        }
    }
    for rec in &r.records {
        let _ = writeln!(o, "\n{}", rec.title);
        let width = rec
            .fields
            .iter()
            .map(|(c, _)| c.heading.chars().count())
            .max()
            .unwrap_or(0);
        for (c, cell) in &rec.fields {
            let pad = width - c.heading.chars().count();
            let _ = writeln!(o, "  {}{} = {}", c.heading, " ".repeat(pad), cell.text());
        }
    }
    for t in &r.tables {
        let _ = write!(o, "\n{}\n{}", t.title, t.text());
    }
    if !r.notes.is_empty() {
        let _ = writeln!(o);
        for n in &r.notes {
            let _ = writeln!(o, "note: {n}");
        }
    }
    o
}

/// Shortest round-trip decimal, in scientific notation outside $[10^{-4}, 10^{8})$.
pub(super) fn decimal(v: f64) -> String {
    let a = v.abs();
    if v == 0.0 || (1e-4..1e8).contains(&a) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}
