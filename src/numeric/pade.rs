//! Resummation of the exact thin-layer lift series: Padé approximants built in exact
//! arithmetic, and the radius of convergence and nearest singularity by Domb–Sykes ratios.
//! (`asym resum` solves its rows in floating point of growing precision,
//! [`super::pade_float`], and uses the exact elimination here as its fallback and check.)
//!
//! The lift is odd in $\eta$ ($p(x; -\eta) = -p(-x; \eta)$), so
//! $$ L(\eta) = \pi\,\eta\,F(w), \qquad F(w) = \sum_{j \ge 0} f_j w^j, \quad
//!    w = \eta^2, \quad f_j = L_{2j+1}/\pi \in \mathbb{Q}. $$
//! The Padé approximant $[l/m]$ of $F$ is $P(w)/Q(w)$, $\deg P = l$, $\deg Q = m$, $Q(0) = 1$,
//! $Q F - P = O(w^{l+m+1})$: the $m$ coefficients of $Q$ solve the exact linear system
//! $\sum_{i=0}^m q_i f_{k-i} = 0$, $k = l+1, \dots, l+m$ (fraction-free elimination over
//! $\mathbb{Z}$), and $p_k = \sum_{i \le k} q_i f_{k-i}$. The diagonal $[m/m]$ uses
//! $L_1, L_3, \dots, L_{4m+1}$. At large $w$, $[m/m]$ makes $L \propto \eta$ and $[m-1/m]$
//! makes $L \propto 1/\eta$; the true lift decays like $\eta^{-2/5}$, so only the
//! subdiagonal sequence can turn over into a maximum at low order.
//!
//! A square-root branch point at $w_0$, $F \sim (1 - w/w_0)^{\nu}$, makes the ratios
//! $r_j = f_j/f_{j-1} = w_0^{-1}\,(1 - (1+\nu)/j + O(j^{-2}))$ linear in $1/j$ (the Domb–Sykes
//! plot); extrapolating $r_j$ to $1/j \to 0$ gives $1/w_0$ and the slope gives $\nu$. The
//! nearest singularities in $\eta$ are $\pm\sqrt{w_0}$ and the radius of convergence of the
//! series in $\eta$ is $\sqrt{|w_0|}$.

use serde::Serialize;

use crate::exact::integer::ratio_to_f64;
use crate::exact::{Integer, Rational};

/// A Padé approximant $[l/m]$ of $F(w)$, exact coefficients.
#[derive(Debug, Clone, PartialEq)]
pub struct Pade {
    /// $p_0..p_m$.
    pub numerator: Vec<Rational>,
    /// $q_0 = 1, q_1..q_m$.
    pub denominator: Vec<Rational>,
}

/// Why an approximant could not be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PadeError {
    #[error("Padé [{l}/{m}] needs {needed} coefficients of F, got {given}")]
    TooFewCoefficients {
        l: usize,
        m: usize,
        needed: usize,
        given: usize,
    },
    #[error("Padé [{l}/{m}] does not exist: the Toeplitz system is singular")]
    Singular { l: usize, m: usize },
}

impl Pade {
    /// $[m/m]$ of $\sum_j f_j w^j$ from $f_0..f_{2m}$, exactly.
    pub fn diagonal(f: &[Rational], m: usize) -> Result<Pade, PadeError> {
        Pade::new(f, m, m)
    }

    /// $[l/m]$ (numerator degree $l$, denominator degree $m$) from $f_0..f_{l+m}$, exactly.
    pub fn new(f: &[Rational], l: usize, m: usize) -> Result<Pade, PadeError> {
        let c = Cleared::solve(f, l, m)?;
        let over = |n: &[Integer], d: &Integer| -> Vec<Rational> {
            n.iter()
                .map(|x| Rational::new(x.clone(), d.clone()))
                .collect()
        };
        Ok(Pade {
            numerator: over(&c.numerator, &c.numerator_denominator),
            denominator: over(&c.weights, &c.det),
        })
    }

    /// $[l/m]$ as `f64` coefficients, each the correctly rounded value of the exact one (so
    /// equal to `Pade::new(f, l, m)?.to_f64()`), without reducing the exact fractions: the
    /// gcds of the huge cleared numbers were most of a resummation that only plots poles.
    pub fn new_f64(f: &[Rational], l: usize, m: usize) -> Result<PadeF64, PadeError> {
        let c = Cleared::solve(f, l, m)?;
        let over = |n: &[Integer], d: &Integer| -> Vec<f64> {
            // ratio_to_f64 needs a positive denominator.
            let (sign, d) = if d.is_negative() {
                (-1.0, -d)
            } else {
                (1.0, d.clone())
            };
            n.iter().map(|x| sign * ratio_to_f64(x, &d)).collect()
        };
        Ok(PadeF64 {
            numerator: over(&c.numerator, &c.numerator_denominator),
            denominator: over(&c.weights, &c.det),
        })
    }
}

/// A Padé approximant over common denominators: $q_i = w_i/D$ ($w_0 = D$) and
/// $p_k = n_k/(D\,d)$, with $D$ the Bareiss determinant and $d$ the lcm of the $f$'s
/// denominators.
struct Cleared {
    weights: Vec<Integer>,
    det: Integer,
    numerator: Vec<Integer>,
    numerator_denominator: Integer,
}

/// The augmented Toeplitz system of $[l/m]$: rows $k = l+1 \dots l+m$ of
/// $\sum_{i=1}^m q_i f_{k-i} = -f_k$, from `f` (with $f_j = 0$ for $j < 0$) in whatever number
/// type the caller solves in; refused when fewer than $l + m + 1$ coefficients are given.
pub(super) fn toeplitz_system<T: Clone>(
    f: &[T],
    l: usize,
    m: usize,
    zero: T,
    negate: impl Fn(&T) -> T,
) -> Result<Vec<Vec<T>>, PadeError> {
    if f.len() < l + m + 1 {
        return Err(PadeError::TooFewCoefficients {
            l,
            m,
            needed: l + m + 1,
            given: f.len(),
        });
    }
    let entry = |k: isize| usize::try_from(k).map_or_else(|_| zero.clone(), |k| f[k].clone());
    Ok((0..m)
        .map(|r| {
            let k = (l + 1 + r) as isize;
            let mut row: Vec<T> = (1..=m).map(|i| entry(k - i as isize)).collect();
            row.push(negate(&entry(k)));
            row
        })
        .collect())
}

impl Cleared {
    fn solve(f: &[Rational], l: usize, m: usize) -> Result<Cleared, PadeError> {
        // Rows k = l+1..l+m: sum_{i=1}^m q_i f_{k-i} = -f_k, scaled by the common
        // denominator D to integers and solved by fraction-free (Bareiss) elimination: every
        // intermediate is a minor of the matrix, so the numbers stay as small as the
        // determinants (plain rational elimination is ~100 times slower at m = 15).
        let n = (l + m + 1).min(f.len());
        let mut d = Integer::one();
        for v in &f[..n] {
            d = d.lcm(v.denom());
        }
        let scaled: Vec<Integer> = f[..n]
            .iter()
            .map(|v| v.numer() * &d.div_exact(v.denom()))
            .collect();
        let mut a = toeplitz_system(&scaled, l, m, Integer::zero(), |x| -x)?;
        let mut previous = Integer::one();
        for k in 0..m {
            let pivot = (k..m)
                .find(|&r| !a[r][k].is_zero())
                .ok_or(PadeError::Singular { l, m })?;
            a.swap(k, pivot);
            let (top, rest) = a.split_at_mut(k + 1);
            let pivot_row = &top[k];
            for row in rest.iter_mut() {
                for j in k + 1..=m {
                    let v = &(&row[j] * &pivot_row[k]) - &(&row[k] * &pivot_row[j]);
                    row[j] = v.div_exact(&previous);
                }
                row[k] = Integer::zero();
            }
            previous = a[k][k].clone();
        }
        // Back substitution without fractions: the last Bareiss pivot is the determinant D of
        // the (row-permuted) matrix, and by Cramer's rule y = D·q is an integer vector, so
        // a_ii y_i = D a_im − Σ_{j>i} a_ij y_j divides exactly. Each q_i = y_i/D and each
        // p_k = Σ_i y_i f_{k−i}/D (with y_0 = D, and f = scaled/d) is normalised once: summing
        // the rationals term by term cost a gcd per term, most of a resummation.
        let det = a.last().map_or_else(Integer::one, |row| row[m - 1].clone());
        let mut y = vec![Integer::zero(); m];
        for i in (0..m).rev() {
            let mut acc = &det * &a[i][m];
            for j in i + 1..m {
                acc = &acc - &(&a[i][j] * &y[j]);
            }
            // Exact by Cramer's rule; a remainder would mean a broken elimination, and is
            // reported rather than rounded away.
            let (quotient, remainder) = acc.div_rem(&a[i][i]);
            if !remainder.is_zero() {
                return Err(PadeError::Singular { l, m });
            }
            y[i] = quotient;
        }
        let mut weights = vec![det.clone()];
        weights.extend(y);
        let numerator = (0..=l)
            .map(|k| {
                let mut s = Integer::zero();
                for (i, w) in weights.iter().enumerate().take(k + 1) {
                    s = &s + &(w * &scaled[k - i]);
                }
                s
            })
            .collect();
        Ok(Cleared {
            numerator,
            numerator_denominator: &det * &d,
            weights,
            det,
        })
    }
}

impl Pade {
    /// $(l, m)$.
    pub fn degrees(&self) -> (usize, usize) {
        (self.numerator.len() - 1, self.denominator.len() - 1)
    }

    fn floats(v: &[Rational]) -> Vec<f64> {
        v.iter().map(Rational::to_f64).collect()
    }

    /// $F$ as an `f64` rational function (coefficients rounded once).
    pub fn to_f64(&self) -> PadeF64 {
        PadeF64 {
            numerator: Self::floats(&self.numerator),
            denominator: Self::floats(&self.denominator),
        }
    }
}

/// A Padé approximant with `f64` coefficients, for evaluation.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PadeF64 {
    pub numerator: Vec<f64>,
    pub denominator: Vec<f64>,
}

/// $\sum_k c_k w^k$ and its derivative, by Horner's rule.
fn horner(c: &[f64], w: f64) -> (f64, f64) {
    let mut v = 0.0;
    let mut d = 0.0;
    for &ck in c.iter().rev() {
        d = d * w + v;
        v = v * w + ck;
    }
    (v, d)
}

impl PadeF64 {
    /// $F(w) = P(w)/Q(w)$.
    pub fn at(&self, w: f64) -> f64 {
        horner(&self.numerator, w).0 / horner(&self.denominator, w).0
    }
    /// $L(\eta) = \pi\eta F(\eta^2)$.
    pub fn lift(&self, eta: f64) -> f64 {
        std::f64::consts::PI * eta * self.at(eta * eta)
    }
    /// $dL/d\eta = \pi (F + 2\eta^2 F')$.
    pub fn lift_slope(&self, eta: f64) -> f64 {
        let w = eta * eta;
        let (p, dp) = horner(&self.numerator, w);
        let (q, dq) = horner(&self.denominator, w);
        let f = p / q;
        let df = (dp * q - p * dq) / (q * q);
        std::f64::consts::PI * (f + 2.0 * w * df)
    }
    /// The maximum of $L(\eta)$ in `[from, to]` by Brent's method on $dL/d\eta = 0$
    /// (`None` if $dL/d\eta$ does not change sign from + to − there, or a pole intervenes).
    pub fn lift_maximum(&self, from: f64, to: f64) -> Option<(f64, f64)> {
        if self.real_pole_below(to * to) {
            return None;
        }
        use super::nonlinear::maximum::{maximize, MaximizerParams};
        let mut slope = |eta: f64| Ok::<f64, ()>(self.lift_slope(eta));
        let params = MaximizerParams {
            tolerance: 1e-14,
            ..MaximizerParams::default()
        };
        let eta = maximize(&mut slope, (from, to), (from, to), &params)
            .ok()?
            .at;
        Some((eta, self.lift(eta)))
    }
    /// Whether $Q$ has a positive real root below `w` (a spurious pole on the physical axis).
    pub fn real_pole_below(&self, w: f64) -> bool {
        self.poles()
            .iter()
            .any(|z| z.im.abs() <= 1e-9 * z.norm().max(1.0) && z.re > 0.0 && z.re < w)
    }
    /// Roots of $Q(w)$ (the poles of the approximant in $w = \eta^2$), by the
    /// Durand–Kerner iteration, nearest first.
    pub fn poles(&self) -> Vec<num_complex::Complex64> {
        polynomial_roots(&self.denominator)
    }
}

/// Roots of $\sum_k c_k w^k$ (Durand–Kerner, polished by Newton), sorted by modulus.
pub fn polynomial_roots(c: &[f64]) -> Vec<num_complex::Complex64> {
    use num_complex::Complex64 as C;
    let mut deg = c.len();
    while deg > 0 && c[deg - 1] == 0.0 {
        deg -= 1;
    }
    if deg <= 1 {
        return Vec::new();
    }
    let n = deg - 1;
    let lead = c[n];
    let monic: Vec<f64> = c[..=n].iter().map(|v| v / lead).collect();
    let eval = |z: C| {
        monic
            .iter()
            .rev()
            .fold(C::new(0.0, 0.0), |acc, &a| acc * z + a)
    };
    // Start on a circle of the Cauchy bound's radius.
    let radius = 1.0 + monic[..n].iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let mut z: Vec<C> = (0..n)
        .map(|k| {
            C::from_polar(
                radius.min(10.0),
                0.4 + 2.0 * std::f64::consts::PI * k as f64 / n as f64,
            )
        })
        .collect();
    for _ in 0..2000 {
        let mut change = 0.0f64;
        for i in 0..n {
            let mut den = C::new(1.0, 0.0);
            for j in 0..n {
                if i != j {
                    den *= z[i] - z[j];
                }
            }
            let step = eval(z[i]) / den;
            z[i] -= step;
            change = change.max(step.norm() / z[i].norm().max(1e-300));
        }
        if change < 1e-15 {
            break;
        }
    }
    z.sort_by(|a, b| a.norm().total_cmp(&b.norm()));
    z
}

/// Domb–Sykes analysis of $f_j$, $j = 1..J$.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DombSykes {
    /// $(j, r_j = f_j/f_{j-1})$.
    pub ratios: Vec<(usize, f64)>,
    /// $1/w_0$ extrapolated to $1/j \to 0$ (second-order Richardson in $1/j$), with $J/2$ times
    /// the change between the last two extrapolants as its error.
    pub inverse_singularity: f64,
    pub inverse_singularity_error: f64,
    /// $w_0$ (nearest singularity of $F$ in $w = \eta^2$).
    pub singularity_w: f64,
    /// Radius of convergence of the series in $\eta$, $\sqrt{|w_0|}$, and its error.
    pub radius: f64,
    pub radius_error: f64,
    /// $\nu$ in $F \sim (1 - w/w_0)^\nu$, from the slope $-(1+\nu)/w_0$.
    pub exponent: f64,
    pub exponent_error: f64,
}

/// Domb–Sykes ratio analysis of $f_0..f_J$ (needs $J \ge 4$).
pub fn domb_sykes(f: &[Rational]) -> Option<DombSykes> {
    if f.len() < 6 || f.iter().any(Rational::is_zero) {
        return None;
    }
    let ratios: Vec<(usize, f64)> = (1..f.len())
        .map(|j| (j, (&f[j] / &f[j - 1]).to_f64()))
        .collect();
    // Richardson in 1/j: r_j = A + B/j + C/j^2 + ...; first order
    // A1_j = j r_j - (j-1) r_{j-1}, second order A2_j = (j^2 A1 stuff) via Neville.
    let neville = |order: usize, upto: usize| -> f64 {
        // Polynomial extrapolation to 1/j = 0 through the last order+1 points ending at upto.
        let pts: Vec<(f64, f64)> = ratios[upto - order..=upto]
            .iter()
            .map(|&(j, r)| (1.0 / j as f64, r))
            .collect();
        let mut p: Vec<f64> = pts.iter().map(|v| v.1).collect();
        for k in 1..=order {
            for i in (k..=order).rev() {
                let (xi, xik) = (pts[i].0, pts[i - k].0);
                p[i] = (xi * p[i - 1] - xik * p[i]) / (xi - xik);
            }
        }
        p[order]
    };
    let last = ratios.len() - 1;
    let a = neville(2, last);
    let a_prev = neville(2, last - 1);
    // Slope B by second-order extrapolation of B_j = j (r_j - A) ... use the local slope
    // j^2 (r_{j-1} - r_j) -> B extrapolated the same way.
    let slopes: Vec<(f64, f64)> = ratios
        .windows(2)
        .map(|w| {
            let (j0, r0) = w[0];
            let (j1, r1) = w[1];
            let x = 0.5 * (1.0 / j0 as f64 + 1.0 / j1 as f64);
            (x, (r1 - r0) / (1.0 / j1 as f64 - 1.0 / j0 as f64))
        })
        .collect();
    let extrapolate_slope = |upto: usize| -> f64 {
        let pts = &slopes[upto - 1..=upto];
        let (x0, y0) = pts[0];
        let (x1, y1) = pts[1];
        (x1 * y0 - x0 * y1) / (x1 - x0)
    };
    let sl = slopes.len() - 1;
    let b = extrapolate_slope(sl);
    let b_prev = extrapolate_slope(sl - 1);
    let w0 = 1.0 / a;
    let radius = w0.abs().sqrt();
    // The extrapolants converge like J^{-3}: the remaining error is about J/3 times the
    // last change; J/2 keeps the estimate on the safe side (checked against J = 30 in tests).
    let tail = ratios.len() as f64 / 2.0;
    let da = (a - a_prev).abs() * tail;
    // nu = -B/A - 1.
    let nu = -b / a - 1.0;
    let nu_prev = -b_prev / a_prev - 1.0;
    Some(DombSykes {
        ratios,
        inverse_singularity: a,
        inverse_singularity_error: da,
        singularity_w: w0,
        radius,
        // radius = |A|^{-1/2}: d radius = radius * dA / (2|A|).
        radius_error: radius * da / (2.0 * a.abs()),
        exponent: nu,
        exponent_error: (nu - nu_prev).abs() * tail,
    })
}

/// $f_j = L_{2j+1}/\pi$ from the exact lift coefficients $L_k/\pi$, $k = 0..K$.
pub fn odd_lift_coefficients(lift_over_pi: &[Rational]) -> Vec<Rational> {
    lift_over_pi.iter().skip(1).step_by(2).cloned().collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn r(n: i64, d: i64) -> Rational {
        Rational::ratio(n, d)
    }

    #[test]
    fn pade_of_a_rational_function_is_exact() {
        // F = (1 + w/2) / (1 - w/3): Taylor coefficients f_0 = 1, f_k = (5/6) 3^{-(k-1)}... check
        // by construction: [1/1] must return exactly these polynomials.
        let mut f = vec![r(1, 1)];
        for k in 1..6 {
            f.push(&r(5, 6) * &r(1, 3).pow(k - 1));
        }
        let p = Pade::diagonal(&f, 1).unwrap();
        assert_eq!(p.numerator, vec![r(1, 1), r(1, 2)]);
        assert_eq!(p.denominator, vec![r(1, 1), r(-1, 3)]);
        // Higher orders of an exactly rational F are degenerate (singular system).
        assert!(matches!(
            Pade::diagonal(&f, 2),
            Err(PadeError::Singular { l: 2, m: 2 })
        ));
    }

    #[test]
    fn pade_matches_taylor_coefficients_to_order_2m() {
        // F = exp(w): [2/2] = (1 + w/2 + w^2/12)/(1 - w/2 + w^2/12).
        let mut f = vec![Rational::one()];
        for k in 1..=4i64 {
            let prev = f.last().unwrap().clone();
            f.push(&prev * &r(1, k));
        }
        let p = Pade::diagonal(&f, 2).unwrap();
        assert_eq!(p.numerator, vec![r(1, 1), r(1, 2), r(1, 12)]);
        assert_eq!(p.denominator, vec![r(1, 1), r(-1, 2), r(1, 12)]);
        let pf = p.to_f64();
        assert!((pf.at(0.3) - 0.3f64.exp()).abs() < 1e-5);
    }

    #[test]
    fn domb_sykes_finds_a_square_root_branch_point() {
        // F = sqrt(1 + w/w1) with w1 = 0.09: branch point at w0 = -0.09, nu = 1/2.
        // f_j = binom(1/2, j) (1/w1)^j, exactly rational for w1 = 9/100.
        let mut f = vec![Rational::one()];
        for j in 1..40i64 {
            let prev = f.last().unwrap().clone();
            // binom(1/2, j) = binom(1/2, j-1) (1/2 - j + 1)/j.
            f.push(&(&prev * &r(3 - 2 * j, 2 * j)) * &r(100, 9));
        }
        let ds = domb_sykes(&f).unwrap();
        assert!((ds.singularity_w + 0.09).abs() < 1e-6, "{ds:?}");
        assert!((ds.radius - 0.3).abs() < 1e-5);
        assert!((ds.exponent - 0.5).abs() < 1e-3, "{}", ds.exponent);
    }

    #[test]
    fn float_table_equals_the_rounded_exact_approximants() {
        // Coefficients with unrelated denominators and both signs (a Bareiss determinant of
        // either sign): the unreduced route rounds to the same f64 as the reduced one.
        let f: Vec<Rational> = (0..13i64)
            .map(|k| Rational::ratio((k * 37 % 23) - 11, 1 + (k * k * 7) % 19))
            .collect();
        for (l, m) in [(0, 1), (1, 1), (2, 3), (5, 6), (6, 6), (4, 0)] {
            let exact = Pade::new(&f, l, m).unwrap().to_f64();
            let fast = Pade::new_f64(&f, l, m).unwrap();
            assert_eq!(exact.numerator, fast.numerator, "[{l}/{m}]");
            assert_eq!(exact.denominator, fast.denominator, "[{l}/{m}]");
        }
    }

    #[test]
    fn polynomial_roots_are_found() {
        // (w - 1)(w + 2)(w - 0.5) = w^3 + 0.5 w^2 - 2.5 w + 1.
        let roots = polynomial_roots(&[1.0, -2.5, 0.5, 1.0]);
        let expect = [0.5, 1.0, -2.0];
        for (z, e) in roots.iter().zip(expect) {
            assert!((z.re - e).abs() < 1e-12 && z.im.abs() < 1e-12, "{roots:?}");
        }
    }
}
