use super::*;

fn x() -> Expr {
    Expr::symbol(Symbol::X)
}
fn one_plus_x2() -> Expr {
    Expr::one() + Expr::powi(x(), 2)
}

/// p₁ = 3(3 − 5x²)/(5(1 + x²)⁵), as the class renderer builds it.
fn p1() -> Expr {
    Expr::product([
        Expr::ratio(3, 5),
        Expr::int(3) - Expr::int(5) * Expr::powi(x(), 2),
        Expr::powi(one_plus_x2(), -5),
    ])
}

#[test]
fn the_three_notations_of_p1() {
    assert_eq!(p1().to_text(), "3(3 − 5x²)/(5(1 + x²)⁵)");
    assert_eq!(p1().to_sympy(), "3*(3 - 5*x**2)/(5*(1 + x**2)**5)");
    assert_eq!(
        p1().to_latex(),
        "\\frac{3\\left(3 - 5x^{2}\\right)}{5\\left(1 + x^{2}\\right)^{5}}"
    );
}

#[test]
fn a_radical_is_never_read_as_covering_pi() {
    // 351√2π/1568 reads as √(2π); the tree writes the product unambiguously.
    let e = Expr::product([Expr::ratio(351, 1568), Expr::sqrt(Expr::int(2)), Expr::Pi]);
    assert_eq!(e.to_text(), "351√2·π/1568");
    assert_eq!(e.to_sympy(), "351*sqrt(2)*pi/1568");
    assert_eq!(e.to_latex(), "\\frac{351\\sqrt{2}\\,\\pi}{1568}");
    // A negative coefficient times a radical: −273√2π/160, not √2−273π/160.
    let f = Expr::product([Expr::ratio(-273, 160), Expr::sqrt(Expr::int(2)), Expr::Pi]);
    assert_eq!(f.to_text(), "−273√2·π/160");
    assert_eq!(f.to_sympy(), "-273*sqrt(2)*pi/160");
}

#[test]
fn a_cosecant_keeps_its_argument_in_parentheses() {
    // \csc\frac{3\pi}{14}\pi once read as csc(3π²/14).
    let e = Expr::product([
        Expr::ratio(416845, 3630312),
        Expr::Pi,
        Expr::call(Function::Csc, Expr::product([Expr::ratio(3, 14), Expr::Pi])),
    ]);
    assert_eq!(
        e.to_latex(),
        "\\frac{416845\\pi\\,\\csc\\left(\\frac{3\\pi}{14}\\right)}{3630312}"
    );
    assert_eq!(e.to_sympy(), "416845*pi*csc(3*pi/14)/3630312");
    assert_eq!(e.to_text(), "416845π csc(3π/14)/3630312");
}

#[test]
fn negative_and_rational_exponents_go_below_the_bar_and_stay_parenthesised() {
    let e = Expr::product([
        Expr::ratio(3, 4),
        Expr::sqrt(Expr::int(2)),
        Expr::Pi,
        Expr::powi(Expr::symbol(Symbol::VISCOSITY), 2),
        Expr::powq(Expr::symbol(Symbol::RADIUS), &Rational::ratio(3, 2)),
        Expr::powq(Expr::symbol(Symbol::GAP), &Rational::ratio(-7, 2)),
        Expr::powi(
            Expr::int(2) * Expr::symbol(Symbol::SHEAR_MODULUS) + Expr::symbol(Symbol::LAME),
            -1,
        ),
    ]);
    assert_eq!(
        e.to_sympy(),
        "3*sqrt(2)*pi*mu**2*R**(3/2)/(4*h_0**(7/2)*(2*G + lamda))"
    );
    assert_eq!(e.to_text(), "3√2·πμ²R^(3/2)/(4h₀^(7/2)(2G + λ))");
    assert_eq!(
        e.symbols().iter().map(Symbol::sympy).collect::<Vec<_>>(),
        ["mu", "R", "h_0", "G", "lamda"]
    );
}

#[test]
fn numbers_with_exponents_are_typeset_as_powers_of_ten() {
    assert_eq!(latex::decimal(1.5e-13), "1.5\\times10^{-13}");
    assert_eq!(latex::decimal(1e-20), "10^{-20}");
    assert_eq!(latex::decimal(25.063660158376077), "25.063660158376077");
}

#[test]
fn constructors_keep_a_canonical_shape() {
    assert_eq!(
        Expr::product([Expr::int(2), Expr::ratio(1, 2)]),
        Expr::one()
    );
    assert_eq!(Expr::product([Expr::int(0), Expr::Pi]), Expr::zero());
    assert_eq!(Expr::sum([Expr::zero(), Expr::Pi]), Expr::Pi);
    assert_eq!(
        Expr::product([Expr::int(-3), Expr::Pi]),
        Expr::Neg(Box::new(Expr::product([Expr::int(3), Expr::Pi])))
    );
    assert_eq!((-(-Expr::Pi)), Expr::Pi);
    assert_eq!(
        Expr::quotient(Expr::int(3), Expr::int(6)),
        Expr::ratio(1, 2)
    );
}

#[test]
fn a_sum_with_negative_terms_reads_with_minus_signs() {
    let e = Expr::ratio(3, 8) * Expr::Pi - Expr::int(3) / Expr::Pi;
    assert_eq!(e.to_text(), "3π/8 − 3/π");
    assert_eq!(e.to_sympy(), "3*pi/8 - 3/pi");
    assert_eq!(e.to_latex(), "\\frac{3\\pi}{8} - \\frac{3}{\\pi}");
}

#[test]
fn long_formulas_break_into_rows_that_fit() {
    // A 4000-digit numerator over a 4000-digit denominator, times π: every row fits.
    let big = |seed: u64| {
        let digits: String = (0..4000)
            .map(|i| char::from(b'1' + ((i as u64 * 7 + seed) % 9) as u8))
            .collect();
        digits.parse::<Integer>().unwrap()
    };
    let q = Rational::new(big(1), big(2));
    let e = Expr::product([Expr::rational(&q), Expr::Pi]).negate();
    let rows = latex::rows("L_{81}", &e);
    assert!(rows.len() > 100, "{} rows", rows.len());
    for r in &rows {
        assert!(r.len() < 80, "row too long: {r}");
    }
    let joined: String = rows.join("");
    let digits = joined.chars().filter(char::is_ascii_digit).count();
    assert_eq!(digits, 8000 + 2, "every digit appears once (and the 81)");
    // A long polynomial over a short denominator: 1/D (…) with one term group per row.
    let poly = Expr::sum(
        (0..30)
            .map(|k| Expr::product([Expr::int(123456789 * (k + 1)), Expr::powi(x(), 2 * k + 1)])),
    );
    let p = Expr::product([
        Expr::ratio(1, 1381219840000),
        poly,
        Expr::powi(one_plus_x2(), -14),
    ]);
    let rows = latex::rows("p_{4}(x)", &p);
    assert!(rows[0]
        .starts_with("p_{4}(x) &= \\frac{1}{1381219840000\\left(1 + x^{2}\\right)^{14}}\\Bigl("));
    assert!(rows.len() > 3);
    for r in &rows {
        assert!(latex::width(&Expr::zero()) >= 0.0 && r.len() < 200, "{r}");
    }
    assert!(rows.last().unwrap().ends_with("\\Bigr)"));
    // A formula that fits stays on one row.
    assert_eq!(
        latex::rows("L_{1}", &(Expr::ratio(3, 8) * Expr::Pi)),
        ["L_{1} &= \\frac{3\\pi}{8}"]
    );
}

#[test]
fn integers_beyond_pythons_literal_limit_are_written_in_parts() {
    // 9001 digits: 1 followed by 9000 zeros, plus 7.
    let digits = format!("1{}7", "0".repeat(8999));
    let n: Integer = digits.parse().unwrap();
    let s = Expr::integer(&n).to_sympy();
    // Chunks of 4000 digits from the right: the top 1001 digits, a chunk of zeros (left
    // out), and 0…07 read as 7.
    let expected = format!("(1{}*10**8000 + 7)", "0".repeat(1000));
    assert_eq!(s, expected);
    let q = Rational::new(-n.clone(), Integer::from(3));
    assert_eq!(Expr::rational(&q).to_sympy(), format!("-{expected}/3"));
    // A 4500-digit integer with no zeros: two literals, each within the limit.
    let digits: String = (0..4500)
        .map(|i| char::from(b'1' + (i % 9) as u8))
        .collect();
    let s = Expr::integer(&digits.parse::<Integer>().unwrap()).to_sympy();
    let literals: Vec<&str> = s
        .split(|c: char| !c.is_ascii_digit())
        .filter(|t| t.len() > 4)
        .collect();
    assert_eq!(literals.len(), 2, "{s:.60}");
    assert!(literals
        .iter()
        .all(|l| l.len() <= sympy::MAX_LITERAL_DIGITS));
    assert_eq!(literals.concat(), digits);
}
