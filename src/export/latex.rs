//! A standalone LaTeX document (amsmath only; formulas stay within the KaTeX subset).

use super::Report;
use std::fmt::Write;

pub(super) fn render(r: &Report) -> String {
    let mut o = String::new();
    let _ = writeln!(
        o,
        "\\documentclass{{article}}\n\\usepackage{{amsmath}}\n\\allowdisplaybreaks\n\\begin{{document}}"
    );
    let _ = writeln!(o, "\\section*{{{}}}", escape(&r.title));
    for (latex, _) in &r.model {
        let _ = writeln!(o, "\\[ {latex} \\]");
    }
    for s in &r.series {
        let _ = writeln!(o, "\\subsection*{{{}}}", escape(&s.title));
        let _ = writeln!(o, "\\[ {} \\]", s.definition);
        let _ = writeln!(o, "\\begin{{align*}}");
        let rows: Vec<String> = s
            .entries
            .iter()
            .enumerate()
            .map(|(k, q)| {
                let arg = if q.value().is_none() { "(x)" } else { "" };
                format!("{}_{{{k}}}{arg} &= {}", s.latex_symbol, q.latex())
            })
            .collect();
        let _ = writeln!(o, "{}", rows.join(" \\\\\n"));
        let _ = writeln!(o, "\\end{{align*}}");
    }
    for f in &r.facts {
        let _ = writeln!(
            o,
            "\\subsection*{{{}}}\n\\[ {} \\]",
            escape(&f.title),
            f.latex
        );
    }
    for rec in &r.records {
        let _ = writeln!(
            o,
            "\\subsection*{{{}}}\n\\begin{{align*}}",
            escape(&rec.title)
        );
        let rows: Vec<String> = rec
            .fields
            .iter()
            .map(|(c, cell)| format!("{} &= {}", c.latex, cell.latex()))
            .collect();
        let _ = writeln!(o, "{}\n\\end{{align*}}", rows.join(" \\\\\n"));
    }
    for t in &r.tables {
        let _ = writeln!(o, "\\subsection*{{{}}}\n{}", escape(&t.title), t.latex());
    }
    let _ = writeln!(o, "\\end{{document}}");
    o
}

fn escape(s: &str) -> String {
    s.replace('&', "\\&")
        .replace('%', "\\%")
        .replace('#', "\\#")
}
