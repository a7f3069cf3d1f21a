//! Plain text for people: Unicode minus, superscripts, juxtaposition, `√`, `π`.
//!
//! Juxtaposition is used only where it cannot be misread: a factor after a radical or after
//! a parenthesis-free function application is joined by `·` (`351√2·π/1568`, never
//! `351√2π/1568`, which reads as $\sqrt{2\pi}$), and a number after anything by `·`.

use super::{term_sign, write_list, Expr, Function, Precedence};

pub fn render(e: &Expr) -> String {
    let mut s = String::new();
    write(e, &mut s);
    s
}

fn write(e: &Expr, o: &mut String) {
    match e {
        Expr::Integer(n) => {
            if n.is_negative() {
                o.push('−');
            }
            o.push_str(&n.abs().to_string());
        }
        Expr::Rational(q) => {
            if q.is_negative() {
                o.push('−');
            }
            o.push_str(&format!("{}/{}", q.numer().abs(), q.denom()));
        }
        Expr::Decimal(v) => o.push_str(&crate::export::number(*v).replace('-', "−")),
        Expr::Infinity => o.push('∞'),
        Expr::EulerGamma => o.push_str("γ_E"),
        Expr::Pi => o.push('π'),
        Expr::Symbol(s) => o.push_str(s.text()),
        Expr::Sum(terms) => {
            for (i, t) in terms.iter().enumerate() {
                let (negative, magnitude) = t.split_sign();
                o.push_str(term_sign(i, negative, true));
                wrap(&magnitude, Precedence::Product, o);
            }
        }
        Expr::Neg(inner) => {
            o.push('−');
            wrap(inner, Precedence::Product, o);
        }
        Expr::Product(_) | Expr::Quotient(..) => match e.as_fraction() {
            Some((up, down)) => {
                let up_sum = up.len() == 1 && up[0].precedence() == Precedence::Sum;
                if up.is_empty() {
                    o.push('1');
                } else if up_sum {
                    wrap(&up[0], Precedence::Atom, o);
                } else {
                    factors(&up, o);
                }
                o.push('/');
                if down.len() == 1 {
                    wrap(&down[0], Precedence::Power, o);
                } else {
                    o.push('(');
                    factors(&down, o);
                    o.push(')');
                }
            }
            None => match e {
                Expr::Product(f) => factors(f, o),
                _ => unreachable!("a quotient always has a denominator"),
            },
        },
        Expr::Power(base, exponent) => {
            wrap(base, Precedence::Atom, o);
            match exponent.as_rational() {
                Some(q) if q.is_integer() => {
                    let k = q.numer();
                    let digits =
                        crate::exact::pi_multiple::superscript_digits(&k.abs().to_string());
                    if k.is_negative() {
                        o.push('⁻');
                    }
                    o.push_str(&digits);
                }
                _ => match &**exponent {
                    // η^k reads as ηᵏ.
                    Expr::Symbol(s) if superscript_letter(s.text()).is_some() => {
                        o.push(superscript_letter(s.text()).expect("checked"));
                    }
                    _ => {
                        o.push_str("^(");
                        write(exponent, o);
                        o.push(')');
                    }
                },
            }
        }
        Expr::Sqrt(inner) => {
            o.push('√');
            match &**inner {
                Expr::Integer(n) if !n.is_negative() => o.push_str(&n.to_string()),
                Expr::Symbol(_) | Expr::Pi => write(inner, o),
                _ => {
                    o.push('(');
                    write(inner, o);
                    o.push(')');
                }
            }
        }
        Expr::Apply(f, args) => {
            o.push_str(name(*f));
            o.push('(');
            write_list(args, o, write);
            o.push(')');
        }
        Expr::Integral {
            integrand,
            variable,
            lower,
            upper,
        } => {
            o.push_str("∫_");
            wrap(lower, Precedence::Atom, o);
            o.push('^');
            wrap(upper, Precedence::Atom, o);
            o.push(' ');
            wrap(integrand, Precedence::Product, o);
            o.push_str(" d");
            o.push_str(variable.text());
        }
        Expr::Order(inner) => {
            o.push_str("O(");
            write(inner, o);
            o.push(')');
        }
        Expr::Call(f, args) => {
            o.push_str(f.text());
            o.push('(');
            write_list(args, o, write);
            o.push(')');
        }
        // The prime of the paper: p′, (6h + h³p′)′.
        Expr::Derivative(inner, _) => {
            wrap(inner, Precedence::Atom, o);
            o.push('′');
        }
        Expr::Abs(inner) => {
            o.push('|');
            write(inner, o);
            o.push('|');
        }
        Expr::Series(term, k) => {
            o.push_str("Σ_");
            o.push_str(k.text());
            o.push(' ');
            wrap(term, Precedence::Product, o);
        }
    }
}

/// Factors side by side, with `·` wherever juxtaposition could be misread.
fn factors(f: &[Expr], o: &mut String) {
    let mut previous: Option<&Expr> = None;
    for g in f {
        if let Some(p) = previous {
            let starts_with_digit =
                matches!(g, Expr::Integer(_) | Expr::Rational(_) | Expr::Decimal(_));
            let after_radical = matches!(p, Expr::Sqrt(_));
            // `μ²V²` is clear, `G(λ + G)` too; names longer than a letter are spaced.
            let long_name = |e: &Expr| match e {
                Expr::Symbol(s) => letters(s.text()) > 1,
                Expr::Power(b, _) => matches!(&**b, Expr::Symbol(s) if letters(s.text()) > 1),
                _ => false,
            };
            let after_number = matches!(p, Expr::Integer(_) | Expr::Rational(_) | Expr::Decimal(_));
            if starts_with_digit || after_radical || (matches!(g, Expr::Sqrt(_)) && !after_number) {
                o.push('·');
            } else if long_name(p) || long_name(g) || matches!(g, Expr::Apply(..)) {
                o.push(' ');
            }
        }
        wrap(g, Precedence::Power, o);
        previous = Some(g);
    }
}

/// The superscript form of a one-letter index.
fn superscript_letter(name: &str) -> Option<char> {
    match name {
        "k" => Some('ᵏ'),
        "j" => Some('ʲ'),
        "n" => Some('ⁿ'),
        "i" => Some('ⁱ'),
        _ => None,
    }
}

/// The letters of a name (`H_l` has two, `h₀` one).
fn letters(name: &str) -> usize {
    name.chars().filter(|c| c.is_alphabetic()).count()
}

/// `e`, in parentheses when it binds more loosely than `context`.
fn wrap(e: &Expr, context: Precedence, o: &mut String) {
    if e.precedence() < context {
        o.push('(');
        write(e, o);
        o.push(')');
    } else {
        write(e, o);
    }
}

fn name(f: Function) -> &'static str {
    match f {
        Function::Sin => "sin",
        Function::Cos => "cos",
        Function::Csc => "csc",
        Function::Log => "log",
        Function::Exp => "exp",
        Function::Si => "Si",
        Function::Ci => "Ci",
        Function::Gamma => "Γ",
        Function::Beta => "B",
        Function::Sinh => "sinh",
        Function::Cosh => "cosh",
    }
}
