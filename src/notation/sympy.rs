//! SymPy syntax that plain `sympy.sympify(s)` parses to the intended expression.
//!
//! Integers divide exactly under `sympify` (`3/8` is `Rational(3, 8)`), so numbers are
//! written as they read; exponents are always parenthesised unless they are non-negative
//! integers, since `x**-7/2` would parse as $x^{-7}/2$.

use super::{term_sign, write_list, Expr, Function, Precedence};

pub fn render(e: &Expr) -> String {
    let mut s = String::new();
    write(e, &mut s);
    s
}

fn write(e: &Expr, o: &mut String) {
    match e {
        Expr::Integer(n) => o.push_str(&integer(&n.to_string())),
        Expr::Rational(q) => o.push_str(&format!(
            "{}/{}",
            integer(&q.numer().to_string()),
            integer(&q.denom().to_string())
        )),
        Expr::Decimal(v) => o.push_str(&format!("{v:?}")),
        Expr::Infinity => o.push_str("oo"),
        Expr::EulerGamma => o.push_str("EulerGamma"),
        Expr::Pi => o.push_str("pi"),
        Expr::Symbol(s) => o.push_str(s.sympy()),
        Expr::Sum(terms) => {
            for (i, t) in terms.iter().enumerate() {
                let (negative, magnitude) = t.split_sign();
                o.push_str(term_sign(i, negative, false));
                wrap(&magnitude, Precedence::Product, o);
            }
        }
        Expr::Neg(inner) => {
            o.push('-');
            wrap(inner, Precedence::Product, o);
        }
        Expr::Product(_) | Expr::Quotient(..) => match e.as_fraction() {
            Some((up, down)) => {
                if up.is_empty() {
                    o.push('1');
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
            o.push_str("**");
            match exponent.as_rational() {
                Some(q) if q.is_integer() && !q.is_negative() => o.push_str(&q.to_string()),
                _ => {
                    o.push('(');
                    write(exponent, o);
                    o.push(')');
                }
            }
        }
        Expr::Sqrt(inner) => {
            o.push_str("sqrt(");
            write(inner, o);
            o.push(')');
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
            o.push_str("Integral(");
            write(integrand, o);
            o.push_str(&format!(", ({}, ", variable.sympy()));
            write(lower, o);
            o.push_str(", ");
            write(upper, o);
            o.push_str("))");
        }
        Expr::Order(inner) => {
            o.push_str("O(");
            write(inner, o);
            o.push(')');
        }
        Expr::Call(f, args) => {
            o.push_str(f.sympy());
            o.push('(');
            write_list(args, o, write);
            o.push(')');
        }
        Expr::Derivative(inner, v) => {
            o.push_str("Derivative(");
            write(inner, o);
            o.push_str(&format!(", {})", v.sympy()));
        }
        Expr::Abs(inner) => {
            o.push_str("Abs(");
            write(inner, o);
            o.push(')');
        }
        Expr::Series(term, k) => {
            o.push_str("Sum(");
            write(term, o);
            o.push_str(&format!(", ({}, 0, oo))", k.sympy()));
        }
    }
}

/// Python refuses to read an integer literal of more than 4300 digits
/// (`sys.int_max_str_digits`), so a longer integer is written as an exact sum of shorter
/// literals times powers of ten, $a\cdot10^{4000k} + \dots$, which `sympify` evaluates exactly.
pub const MAX_LITERAL_DIGITS: usize = 4000;

fn integer(digits: &str) -> String {
    let (sign, magnitude) = match digits.strip_prefix('-') {
        Some(m) => ("-", m),
        None => ("", digits),
    };
    if magnitude.len() <= MAX_LITERAL_DIGITS {
        return digits.to_string();
    }
    let mut terms = Vec::new();
    let mut end = magnitude.len();
    let mut power = 0;
    while end > 0 {
        let start = end.saturating_sub(MAX_LITERAL_DIGITS);
        // A literal may not start with 0 in Python: the chunk's value without its zeros.
        let chunk = magnitude[start..end].trim_start_matches('0');
        if !chunk.is_empty() {
            terms.push(if power == 0 {
                chunk.to_string()
            } else {
                format!("{chunk}*10**{power}")
            });
        }
        power += end - start;
        end = start;
    }
    terms.reverse();
    format!("{sign}({})", terms.join(" + "))
}

fn factors(f: &[Expr], o: &mut String) {
    for (i, g) in f.iter().enumerate() {
        if i > 0 {
            o.push('*');
        }
        wrap(g, Precedence::Power, o);
    }
}

/// `e`, in parentheses when it binds more loosely than `context`. A rational is a quotient
/// to Python, so it is wrapped wherever a product's factor or a power's base must be atomic.
fn wrap(e: &Expr, context: Precedence, o: &mut String) {
    let tight = match e {
        Expr::Rational(_) => Precedence::Product,
        e => e.precedence(),
    };
    if tight < context {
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
        Function::Gamma => "gamma",
        Function::Beta => "beta",
        Function::Sinh => "sinh",
        Function::Cosh => "cosh",
    }
}
