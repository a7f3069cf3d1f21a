//! Rational functions of one variable recovered exactly from their values, and rendered
//! factored over $\mathbb{Q}$.
//!
//! A rational function $P/Q$ with $\deg P + \deg Q \le s$ is fixed by $s + 1$ values; the
//! reconstruction tries total degrees in increasing order, solves the linear system exactly,
//! and accepts a candidate only if it reproduces *every* supplied value. When the supplied
//! values exceed any a-priori degree bound $D$ of the true function by more than $2D + 1$,
//! agreement proves the identity.

use super::integer::Integer;
use super::poly::Poly;
use super::rational::Rational;
use crate::notation::{Expr, Symbol};

/// $P(n)/Q(n)$ with $Q$ monic.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RationalFunction {
    pub num: Poly,
    pub den: Poly,
}

impl RationalFunction {
    pub fn eval(&self, x: &Rational) -> Rational {
        &self.num.eval(x) / &self.den.eval(x)
    }

    /// The lowest-degree $P/Q$ through all `points`, if one with $\deg P + \deg Q \le$
    /// `max_degree` exists.
    pub fn reconstruct(points: &[(Rational, Rational)], max_degree: usize) -> Option<Self> {
        for s in 0..=max_degree {
            for dq in 0..=s {
                let dp = s - dq;
                let unknowns = dp + 1 + dq;
                if points.len() <= unknowns {
                    return None;
                }
                let Some(f) = solve(&points[..unknowns], dp, dq) else {
                    continue;
                };
                if points.iter().all(|(x, v)| {
                    let q = f.den.eval(x);
                    !q.is_zero() && f.num.eval(x) == v * &q
                }) {
                    return Some(f);
                }
            }
        }
        None
    }

    /// The function as a formula in `var`, factored over $\mathbb{Q}$:
    /// $3(2n-3)(5n-2)/(40n^3(4n-1)^2)$.
    pub fn to_expr(&self, var: &Symbol) -> Expr {
        let (cn, fnum) = factor(&self.num);
        let (cd, fden) = factor(&self.den);
        let c = &cn / &cd;
        let poly =
            |f: &[Integer]| {
                Expr::sum(f.iter().enumerate().rev().map(|(i, a)| {
                    Expr::integer(a) * Expr::powi(Expr::symbol(var.clone()), i as i64)
                }))
            };
        let ups = fnum.iter().map(|(f, e)| Expr::powi(poly(f), i64::from(*e)));
        let downs = fden
            .iter()
            .map(|(f, e)| Expr::powi(poly(f), -i64::from(*e)));
        Expr::product(std::iter::once(Expr::rational(&c)).chain(ups).chain(downs))
    }
}

/// $P(x_i) - v_i Q(x_i) = 0$ with $Q$ monic of degree `dq`, by exact Gaussian elimination.
fn solve(points: &[(Rational, Rational)], dp: usize, dq: usize) -> Option<RationalFunction> {
    let m = dp + 1 + dq;
    let mut a: Vec<Vec<Rational>> = points
        .iter()
        .map(|(x, v)| {
            let mut row = Vec::with_capacity(m + 1);
            let mut xp = Rational::one();
            for _ in 0..=dp {
                row.push(xp.clone());
                xp = &xp * x;
            }
            let mut xq = Rational::one();
            for _ in 0..dq {
                row.push(-(v * &xq));
                xq = &xq * x;
            }
            row.push(v * &xq);
            row
        })
        .collect();
    for col in 0..m {
        let pivot = (col..m).find(|&r| !a[r][col].is_zero())?;
        a.swap(col, pivot);
        let inv = a[col][col].recip();
        for x in a[col][col..].iter_mut() {
            *x = &*x * &inv;
        }
        let pivot_row = a[col].clone();
        for (r, row) in a.iter_mut().enumerate() {
            if r != col && !row[col].is_zero() {
                let f = row[col].clone();
                for (x, p) in row[col..].iter_mut().zip(&pivot_row[col..]) {
                    *x = &*x - &(&f * p);
                }
            }
        }
    }
    let sol: Vec<Rational> = a.iter().map(|row| row[m].clone()).collect();
    let num = Poly::from_coeffs(&sol[..=dp]);
    let mut q = sol[dp + 1..].to_vec();
    q.push(Rational::one());
    Some(RationalFunction {
        num,
        den: Poly::from_coeffs(&q),
    })
}

/// Content and linear factors $(a x - b)^e$ (primitive, $a > 0$) of a polynomial; an
/// irreducible remainder of degree ≥ 2 is kept as one factor.
fn factor(p: &Poly) -> (Rational, Vec<(Vec<Integer>, u32)>) {
    let mut c = p.content().clone();
    let mut rest: Vec<Integer> = p.primitive().to_vec();
    let mut out: Vec<(Vec<Integer>, u32)> = Vec::new();
    let push = |f: Vec<Integer>, out: &mut Vec<(Vec<Integer>, u32)>| match out
        .iter_mut()
        .find(|(g, _)| *g == f)
    {
        Some((_, e)) => *e += 1,
        None => out.push((f, 1)),
    };
    // Powers of x first.
    while rest.len() > 1 && rest[0].is_zero() {
        rest.remove(0);
        push(vec![Integer::zero(), Integer::one()], &mut out);
    }
    'search: while rest.len() > 2 || (rest.len() == 2 && !rest[0].is_zero()) {
        let (a0, ad) = (rest[0].to_i64(), rest[rest.len() - 1].to_i64());
        let (Some(a0), Some(ad)) = (a0, ad) else {
            break;
        };
        for q in divisors(ad.unsigned_abs()) {
            for p in divisors(a0.unsigned_abs()) {
                for sign in [1i64, -1] {
                    let root = Rational::ratio(sign * p as i64, q as i64);
                    if let Some(quot) = divide_by_root(&rest, &root) {
                        // (q x − p) with the root's sign; the quotient keeps integer coefficients.
                        let f = [-Integer::from(sign * p as i64), Integer::from(q as i64)];
                        let g = f[0].gcd(&f[1]);
                        let f: Vec<Integer> = f.iter().map(|x| x.div_exact(&g)).collect();
                        push(f.clone(), &mut out);
                        // rest = quot / (lead of f) scaled back to integers.
                        let scale = Rational::new(Integer::one(), f[1].clone());
                        let qp = Poly::from_coeffs(&quot).scale(&scale);
                        c = &c * qp.content();
                        rest = qp.primitive().to_vec();
                        continue 'search;
                    }
                }
            }
        }
        break;
    }
    if rest.len() > 1 {
        out.push((rest, 1));
    }
    (c, out)
}

/// Synthetic division of $\sum r_i x^i$ by $(x - \rho)$, if the remainder is zero.
fn divide_by_root(coeffs: &[Integer], rho: &Rational) -> Option<Vec<Rational>> {
    let n = coeffs.len();
    let mut q = vec![Rational::zero(); n - 1];
    let mut acc = Rational::zero();
    for i in (0..n).rev() {
        acc = &(&acc * rho) + &Rational::from_integer(coeffs[i].clone());
        if i > 0 {
            q[i - 1] = acc.clone();
        }
    }
    acc.is_zero().then_some(q)
}

fn divisors(n: u64) -> Vec<u64> {
    if n == 0 || n > 1 << 40 {
        return if n == 0 { vec![] } else { vec![1] };
    }
    let mut d = Vec::new();
    let mut i = 1;
    while i * i <= n {
        if n % i == 0 {
            d.push(i);
            if i * i != n {
                d.push(n / i);
            }
        }
        i += 1;
    }
    d.sort_unstable();
    d
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reconstructs_and_factors_a_known_function() {
        // 3(5n − 2)(2n − 3) / (40 n³ (4n − 1)²)
        let f = |n: i64| {
            Rational::ratio(
                3 * (5 * n - 2) * (2 * n - 3),
                40 * n.pow(3) * (4 * n - 1).pow(2),
            )
        };
        let pts: Vec<_> = (1..=30).map(|n| (Rational::from(n), f(n))).collect();
        let r = RationalFunction::reconstruct(&pts, 12).unwrap();
        assert_eq!(r.eval(&Rational::from(97)), f(97));
        let n = Symbol::N;
        assert_eq!(r.to_expr(&n).to_text(), "3(2n − 3)(5n − 2)/(40n³(4n − 1)²)");
        assert_eq!(
            r.to_expr(&n).to_sympy(),
            "3*(2*n - 3)*(5*n - 2)/(40*n**3*(4*n - 1)**2)"
        );
    }
}
