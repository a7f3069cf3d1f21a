//! A standalone LaTeX document (amsmath only; formulas stay within the KaTeX subset).

use super::Report;
use std::fmt::Write;

pub(super) fn render(r: &Report) -> String {
    let mut o = String::new();
    let _ = writeln!(
        o,
        "\\documentclass{{article}}\n\\usepackage{{amsmath,amssymb}}\n\\allowdisplaybreaks\n\\begin{{document}}"
    );
    let _ = writeln!(o, "\\section*{{{}}}", text(&r.title));
    for (latex, _) in &r.model {
        let _ = writeln!(o, "\\[ {latex} \\]");
    }
    for s in &r.series {
        let _ = writeln!(o, "\\subsection*{{{}}}", text(&s.title));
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
            text(&f.title),
            f.latex()
        );
    }
    if !r.checks.is_empty() {
        let _ = writeln!(
            o,
            "\\subsection*{{{}}}\n\\begin{{tabular}}{{r p{{0.12\\textwidth}} p{{0.3\\textwidth}} p{{0.12\\textwidth}} p{{0.2\\textwidth}} l}}\n & source & claim & claimed & ours & verdict \\\\ \\hline",
            text(super::CHECKS_TITLE)
        );
        for (i, c) in r.checks.iter().enumerate() {
            let _ = writeln!(
                o,
                "{} & {} & {} & {} & {} & {} \\\\",
                i + 1,
                text(&c.claim.source),
                text(&c.claim.statement),
                text(&super::claimed(c)),
                text(&super::check_ours(c)),
                c.verdict.word()
            );
        }
        let _ = writeln!(o, "\\end{{tabular}}\n");
        for (i, c) in r.checks.iter().enumerate() {
            if let Some(e) = &c.evidence {
                let _ = writeln!(o, "\\noindent [{}] {}\n", i + 1, text(e));
            }
        }
    }
    for rec in &r.records {
        let _ = writeln!(
            o,
            "\\subsection*{{{}}}\n\\begin{{align*}}",
            text(&rec.title)
        );
        let rows: Vec<String> = rec
            .fields
            .iter()
            .map(|(c, cell)| format!("{} &= {}", c.latex, cell.latex()))
            .collect();
        let _ = writeln!(o, "{}\n\\end{{align*}}", rows.join(" \\\\\n"));
    }
    for t in &r.tables {
        let _ = writeln!(o, "\\subsection*{{{}}}\n{}", text(&t.title), t.latex());
    }
    let _ = writeln!(o, "\\end{{document}}");
    // The scenes' formulas and facts may still hold the Unicode written for people.
    unicode(&o)
}

/// Text as pdflatex and lualatex read it in text mode: the special characters escaped, and the
/// Unicode the reports use for people (η, ², ₀, ≤, −, √ …) written as the LaTeX it stands for,
/// so that a title or a `\text{…}` never stops the document.
pub(super) fn text(s: &str) -> String {
    let mut escaped = String::with_capacity(s.len() + 16);
    for c in s.chars() {
        match c {
            '\\' => escaped.push_str("\\textbackslash{}"),
            '{' | '}' | '&' | '%' | '#' | '$' | '_' => {
                escaped.push('\\');
                escaped.push(c);
            }
            '^' => escaped.push_str("\\textasciicircum{}"),
            '~' => escaped.push_str("\\textasciitilde{}"),
            '<' | '>' | '|' => escaped.push_str(&format!("\\ensuremath{{{c}}}")),
            c => escaped.push(c),
        }
    }
    unicode(&escaped)
}

/// Every character outside ASCII and Latin-1 (which the default UTF-8 input handles) written as
/// LaTeX that reads the same in text and in math mode (`\ensuremath` for symbols, text commands
/// for typographic marks); runs of super- or subscript characters become one script. ASCII is
/// left as it is, so this is safe on LaTeX already written. A character without an entry is
/// named by its code point rather than left to stop the document.
pub(super) fn unicode(s: &str) -> String {
    let mut o = String::with_capacity(s.len() + 16);
    let mut chars = s.chars().peekable();
    while let Some(c) = chars.next() {
        if c.is_ascii() {
            o.push(c);
            continue;
        }
        let script = [("^", SUPERSCRIPTS), ("_", SUBSCRIPTS)]
            .into_iter()
            .find_map(|(mark, table)| lookup(table, c).map(|first| (mark, table, first)));
        if let Some((mark, table, first)) = script {
            let mut run = first.to_string();
            while let Some(next) = chars.peek().and_then(|&n| lookup(table, n)) {
                run.push_str(next);
                chars.next();
            }
            o.push_str(&format!("\\ensuremath{{{mark}{{{run}}}}}"));
        } else if let Some(tex) = lookup(MATH_SYMBOLS, c) {
            o.push_str(&format!("\\ensuremath{{{tex}}}"));
        } else if let Some(tex) = lookup(TEXT_MARKS, c) {
            o.push_str(tex);
        } else if (c as u32) < 0x250 && !matches!(c, '±' | '×' | '·' | '°' | '§') {
            o.push(c);
        } else {
            o.push_str(&format!("\\texttt{{U+{:04X}}}", c as u32));
        }
    }
    o
}

fn lookup(table: &[(char, &'static str)], c: char) -> Option<&'static str> {
    table.iter().find(|(k, _)| *k == c).map(|(_, v)| *v)
}

const SUPERSCRIPTS: &[(char, &str)] = &[
    ('⁰', "0"),
    ('¹', "1"),
    ('²', "2"),
    ('³', "3"),
    ('⁴', "4"),
    ('⁵', "5"),
    ('⁶', "6"),
    ('⁷', "7"),
    ('⁸', "8"),
    ('⁹', "9"),
    ('⁺', "+"),
    ('⁻', "-"),
    ('⁽', "("),
    ('⁾', ")"),
    ('ⁿ', "n"),
    ('ᵏ', "k"),
    ('ˣ', "x"),
    ('ⁱ', "i"),
];

const SUBSCRIPTS: &[(char, &str)] = &[
    ('₀', "0"),
    ('₁', "1"),
    ('₂', "2"),
    ('₃', "3"),
    ('₄', "4"),
    ('₅', "5"),
    ('₆', "6"),
    ('₇', "7"),
    ('₈', "8"),
    ('₉', "9"),
    ('₊', "+"),
    ('₋', "-"),
    ('₍', "("),
    ('₎', ")"),
    ('ₓ', "x"),
    ('ₖ', "k"),
    ('ₙ', "n"),
    ('ᵢ', "i"),
    ('ⱼ', "j"),
    ('ₘ', "m"),
    ('ₚ', "p"),
    ('ₛ', "s"),
    ('ₜ', "t"),
    ('ₗ', "l"),
    ('ₐ', "a"),
    ('ₑ', "e"),
    ('ₒ', "o"),
    ('ᵣ', "r"),
];

/// Symbols set in math (through `\ensuremath`, so also in text).
const MATH_SYMBOLS: &[(char, &str)] = &[
    ('α', "\\alpha"),
    ('β', "\\beta"),
    ('γ', "\\gamma"),
    ('δ', "\\delta"),
    ('ε', "\\varepsilon"),
    ('ζ', "\\zeta"),
    ('η', "\\eta"),
    ('θ', "\\theta"),
    ('ι', "\\iota"),
    ('κ', "\\kappa"),
    ('λ', "\\lambda"),
    ('μ', "\\mu"),
    ('ν', "\\nu"),
    ('ξ', "\\xi"),
    ('π', "\\pi"),
    ('ρ', "\\rho"),
    ('σ', "\\sigma"),
    ('τ', "\\tau"),
    ('υ', "\\upsilon"),
    ('φ', "\\varphi"),
    ('ϕ', "\\phi"),
    ('χ', "\\chi"),
    ('ψ', "\\psi"),
    ('ω', "\\omega"),
    ('Γ', "\\Gamma"),
    ('Δ', "\\Delta"),
    ('Θ', "\\Theta"),
    ('Λ', "\\Lambda"),
    ('Ξ', "\\Xi"),
    ('Π', "\\Pi"),
    ('Σ', "\\Sigma"),
    ('Φ', "\\Phi"),
    ('Ψ', "\\Psi"),
    ('Ω', "\\Omega"),
    ('ℓ', "\\ell"),
    ('∂', "\\partial"),
    ('∇', "\\nabla"),
    ('≤', "\\le"),
    ('≥', "\\ge"),
    ('≠', "\\neq"),
    ('≈', "\\approx"),
    ('∼', "\\sim"),
    ('≪', "\\ll"),
    ('≫', "\\gg"),
    ('∝', "\\propto"),
    ('±', "\\pm"),
    ('∓', "\\mp"),
    ('×', "\\times"),
    ('·', "\\cdot"),
    ('−', "-"),
    ('√', "\\surd"),
    ('∫', "\\int"),
    ('∮', "\\oint"),
    ('∑', "\\sum"),
    ('∏', "\\prod"),
    ('∞', "\\infty"),
    ('∈', "\\in"),
    ('→', "\\to"),
    ('←', "\\leftarrow"),
    ('⇒', "\\Rightarrow"),
    ('↔', "\\leftrightarrow"),
    ('′', "{}^{\\prime}"),
    ('″', "{}^{\\prime\\prime}"),
    ('°', "^{\\circ}"),
    ('ℚ', "\\mathbf{Q}"),
    ('ℝ', "\\mathbf{R}"),
    ('∅', "\\emptyset"),
    ('⊂', "\\subset"),
    ('∩', "\\cap"),
    ('∪', "\\cup"),
    ('⟨', "\\langle"),
    ('⟩', "\\rangle"),
    ('‖', "\\|"),
    ('∣', "\\mid"),
    ('∘', "\\circ"),
    ('≡', "\\equiv"),
    ('⋯', "\\cdots"),
    ('∀', "\\forall"),
];

/// Typographic marks set as text.
const TEXT_MARKS: &[(char, &str)] = &[
    ('–', "--"),
    ('—', "---"),
    ('…', "\\ldots{}"),
    ('‘', "`"),
    ('’', "'"),
    ('“', "``"),
    ('”', "''"),
    ('§', "\\S{}"),
    ('✓', "\\texttt{ok}"),
    ('✗', "\\texttt{x}"),
    ('\u{a0}', "~"),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_escapes_specials_and_writes_unicode_as_latex() {
        assert_eq!(text("C_i(ζ) & 5%"), "C\\_i(\\ensuremath{\\zeta}) \\& 5\\%");
        assert_eq!(text("x^(2n)"), "x\\textasciicircum{}(2n)");
        assert_eq!(
            text("η⁴¹ and h₀"),
            "\\ensuremath{\\eta}\\ensuremath{^{41}} and h\\ensuremath{_{0}}"
        );
        assert_eq!(
            text("a ≤ b − c — d"),
            "a \\ensuremath{\\le} b \\ensuremath{-} c --- d"
        );
        assert_eq!(text("{x} ~ $"), "\\{x\\} \\textasciitilde{} \\$");
    }

    #[test]
    fn unicode_leaves_latex_alone_and_names_what_it_cannot_write() {
        assert_eq!(unicode("\\frac{1}{2} x^{2}"), "\\frac{1}{2} x^{2}");
        assert_eq!(unicode("é"), "é");
        assert_eq!(unicode("☃"), "\\texttt{U+2603}");
        // Every character the tables know turns into ASCII.
        for (c, _) in MATH_SYMBOLS
            .iter()
            .chain(TEXT_MARKS)
            .chain(SUPERSCRIPTS)
            .chain(SUBSCRIPTS)
        {
            assert!(unicode(&c.to_string()).is_ascii(), "{c}");
        }
    }
}
