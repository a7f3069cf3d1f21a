//! Exact functions of the eccentricity: the class in which every rigid journal-bearing
//! integral, and the first-order elastic force, live.
//!
//! The class is
//! $$F(\varepsilon) = \pi^{a}\,\varepsilon^{b}\,\frac{N(\varepsilon^2)}{\prod_i D_i(\varepsilon^2)^{m_i}}\,(1-\varepsilon^2)^{-j/2},$$
//! with $N$ over $\mathbb{Q}$ and $D_i$ primitive integer polynomials in $u = \varepsilon^2$.
//! It holds $\int_0^{2\pi}(1+\varepsilon\cos\theta)^{-m}\,d\theta$ for every $m$ (Legendre
//! polynomials, see [`super::gap_integral`]) and is closed under products, quotients, and sums
//! of terms whose powers of $\sqrt{1-\varepsilon^2}$ have one parity.

use crate::exact::{Integer, Poly, Rational};
use crate::notation::{Expr, Symbol};

/// $\pi^{a}\,\varepsilon^{b}\,N(\varepsilon^2)\,/\prod_i D_i(\varepsilon^2)^{m_i}\,(1-\varepsilon^2)^{-j/2}$, canonical.
///
/// Canonical form: $N$ is divisible neither by $u$ nor by any $D_i$; $N$ is divisible by
/// $1-u$ only when $j \le 0$; $j \ge -1$; the $D_i$ are distinct primitive polynomials of
/// positive degree, sorted. Zero has $N = 0$, $a = b = j = 0$ and no $D_i$.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct EccentricityFunction {
    pi_power: u32,
    eps_power: i32,
    numer: Poly,
    denom: Vec<(Poly, u32)>,
    half_power: i32,
}

/// A sum of two terms whose powers of $\sqrt{1-\varepsilon^2}$ differ in parity leaves the class.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ClassError {
    #[error("sum of terms with (1 − ε²)^(−{0}/2) and (1 − ε²)^(−{1}/2) leaves the class")]
    RootParity(i32, i32),
    #[error("sum of terms with π^{0} and π^{1} leaves the class")]
    PiPower(u32, u32),
    #[error("division by zero")]
    DivisionByZero,
}

/// $1 - u$.
fn one_minus_u() -> Poly {
    Poly::from_i64(&[1, -1])
}

/// $a / b$ when $b$ divides $a$ exactly over $\mathbb{Q}$.
pub(crate) fn div_exact(a: &Poly, b: &Poly) -> Option<Poly> {
    let db = b.degree()?;
    let mut r = a.coeffs();
    if r.len() <= db {
        return if a.is_zero() {
            Some(Poly::zero())
        } else {
            None
        };
    }
    let lead = b.coeff(db);
    let bc = b.coeffs();
    let mut q = vec![Rational::zero(); r.len() - db];
    for i in (0..q.len()).rev() {
        let c = &r[i + db] / &lead;
        if !c.is_zero() {
            for (k, bk) in bc.iter().enumerate() {
                r[i + k] -= &(&c * bk);
            }
        }
        q[i] = c;
    }
    r.iter()
        .all(Rational::is_zero)
        .then(|| Poly::from_coeffs(&q))
}

fn eval_f64(p: &Poly, u: f64) -> f64 {
    p.coeffs_f64().iter().rev().fold(0.0, |acc, c| acc * u + c)
}

impl EccentricityFunction {
    pub fn zero() -> Self {
        EccentricityFunction {
            pi_power: 0,
            eps_power: 0,
            numer: Poly::zero(),
            denom: Vec::new(),
            half_power: 0,
        }
    }
    /// $q\,\pi^a$.
    pub fn constant(q: Rational, pi_power: u32) -> Self {
        Self::new(pi_power, 0, Poly::constant(q), Vec::new(), 0)
    }
    /// $\pi^a \varepsilon^b N(\varepsilon^2) (1-\varepsilon^2)^{-j/2}$ with a polynomial denominator $D$.
    pub fn new(
        pi_power: u32,
        eps_power: i32,
        numer: Poly,
        denom: Vec<(Poly, u32)>,
        half_power: i32,
    ) -> Self {
        let mut f = EccentricityFunction {
            pi_power,
            eps_power,
            numer,
            denom: Vec::new(),
            half_power,
        };
        for (d, m) in denom {
            f.push_denominator(d, m);
        }
        f.normalise();
        f
    }
    fn push_denominator(&mut self, d: Poly, m: u32) {
        if m == 0 {
            return;
        }
        let deg = d.degree().expect("denominator factor is non-zero");
        // Constants go to the numerator, powers of u to ε^b, 1 − u to the root power.
        if deg == 0 {
            self.numer = self.numer.scale(&d.coeff(0).pow(m).recip());
            return;
        }
        let prim = d.scale(&d.content().recip());
        self.numer = self.numer.scale(&d.content().pow(m).recip());
        if prim == Poly::from_i64(&[0, 1]) {
            self.eps_power -= 2 * m as i32;
            return;
        }
        if prim == one_minus_u().scale(&Rational::from(-1)) {
            self.half_power += 2 * m as i32;
            // 1 − u = −(u − 1): the sign of (u − 1)^m.
            if m % 2 == 1 {
                self.numer = self.numer.neg();
            }
            return;
        }
        match self.denom.iter_mut().find(|(p, _)| *p == prim) {
            Some((_, k)) => *k += m,
            None => self.denom.push((prim, m)),
        }
    }
    fn normalise(&mut self) {
        if self.numer.is_zero() {
            *self = EccentricityFunction {
                pi_power: 0,
                eps_power: 0,
                numer: Poly::zero(),
                denom: Vec::new(),
                half_power: 0,
            };
            return;
        }
        let u = Poly::from_i64(&[0, 1]);
        while let Some(q) = div_exact(&self.numer, &u) {
            self.numer = q;
            self.eps_power += 2;
        }
        for (d, m) in self.denom.iter_mut() {
            while *m > 0 {
                match div_exact(&self.numer, d) {
                    Some(q) => {
                        self.numer = q;
                        *m -= 1;
                    }
                    None => break,
                }
            }
        }
        self.denom.retain(|(_, m)| *m > 0);
        self.denom
            .sort_by(|a, b| format!("{:?}", a.0).cmp(&format!("{:?}", b.0)));
        while self.half_power >= 1 {
            match div_exact(&self.numer, &one_minus_u()) {
                Some(q) => {
                    self.numer = q;
                    self.half_power -= 2;
                }
                None => break,
            }
        }
        while self.half_power <= -2 {
            self.numer = self.numer.mul(&one_minus_u());
            self.half_power += 2;
        }
    }

    pub fn is_zero(&self) -> bool {
        self.numer.is_zero()
    }
    pub fn pi_power(&self) -> u32 {
        self.pi_power
    }
    /// $j$ in $(1-\varepsilon^2)^{-j/2}$.
    pub fn root_power(&self) -> i32 {
        self.half_power
    }
    /// $b$ in $\varepsilon^b$.
    pub fn eps_power(&self) -> i32 {
        self.eps_power
    }
    /// The numerator $N(u)$.
    pub fn numerator(&self) -> &Poly {
        &self.numer
    }
    /// The denominator factors $D_i(u)^{m_i}$.
    pub fn denominator(&self) -> &[(Poly, u32)] {
        &self.denom
    }

    pub fn mul(&self, o: &Self) -> Self {
        if self.is_zero() || o.is_zero() {
            return Self::zero();
        }
        let mut d = self.denom.clone();
        d.extend(o.denom.iter().cloned());
        Self::new(
            self.pi_power + o.pi_power,
            self.eps_power + o.eps_power,
            self.numer.mul(&o.numer),
            d,
            self.half_power + o.half_power,
        )
    }
    pub fn scale(&self, q: &Rational) -> Self {
        let mut f = self.clone();
        f.numer = f.numer.scale(q);
        f.normalise();
        f
    }
    /// $F / \varepsilon^k$.
    pub fn div_eps(&self, k: i32) -> Self {
        let mut f = self.clone();
        if !f.is_zero() {
            f.eps_power -= k;
        }
        f
    }
    /// $1/F$.
    pub fn recip(&self) -> Result<Self, ClassError> {
        if self.is_zero() {
            return Err(ClassError::DivisionByZero);
        }
        if self.pi_power > 0 {
            // π^(−a) is outside the class (a ≥ 0).
            return Err(ClassError::PiPower(self.pi_power, 0));
        }
        let mut numer = Poly::constant(Rational::one());
        for (d, m) in &self.denom {
            for _ in 0..*m {
                numer = numer.mul(d);
            }
        }
        Ok(Self::new(
            0,
            -self.eps_power,
            numer,
            vec![(self.numer.clone(), 1)],
            -self.half_power,
        ))
    }
    pub fn div(&self, o: &Self) -> Result<Self, ClassError> {
        if o.pi_power > self.pi_power {
            return Err(ClassError::PiPower(self.pi_power, o.pi_power));
        }
        let mut o0 = o.clone();
        o0.pi_power = 0;
        let mut r = self.mul(&o0.recip()?);
        if !r.is_zero() {
            r.pi_power = self.pi_power - o.pi_power;
        }
        Ok(r)
    }
    /// $F + G$ when both have the same power of $\pi$ and the same parity of $j$.
    pub fn add(&self, o: &Self) -> Result<Self, ClassError> {
        if self.is_zero() {
            return Ok(o.clone());
        }
        if o.is_zero() {
            return Ok(self.clone());
        }
        if self.pi_power != o.pi_power {
            return Err(ClassError::PiPower(self.pi_power, o.pi_power));
        }
        if (self.half_power - o.half_power) % 2 != 0 {
            return Err(ClassError::RootParity(self.half_power, o.half_power));
        }
        // Bring both to ε^b with b the smaller one (differences are even), j the larger,
        // and the least common denominator.
        let b = self.eps_power.min(o.eps_power);
        let j = self.half_power.max(o.half_power);
        let mut denom: Vec<(Poly, u32)> = self.denom.clone();
        for (d, m) in &o.denom {
            match denom.iter_mut().find(|(p, _)| p == d) {
                Some((_, k)) => *k = (*k).max(*m),
                None => denom.push((d.clone(), *m)),
            }
        }
        let lift = |f: &Self| -> Poly {
            let mut n = f.numer.shift_up(((f.eps_power - b) / 2) as usize);
            for _ in 0..(j - f.half_power) / 2 {
                n = n.mul(&one_minus_u());
            }
            for (d, m) in &denom {
                let have = f.denom.iter().find(|(p, _)| p == d).map_or(0, |x| x.1);
                for _ in have..*m {
                    n = n.mul(d);
                }
            }
            n
        };
        if (self.eps_power - o.eps_power) % 2 != 0 {
            // ε^b with b of different parity: not expressible over u = ε². Never arises here.
            return Err(ClassError::RootParity(self.eps_power, o.eps_power));
        }
        Ok(Self::new(
            self.pi_power,
            b,
            lift(self).add(&lift(o)),
            denom,
            j,
        ))
    }
    pub fn sub(&self, o: &Self) -> Result<Self, ClassError> {
        self.add(&o.scale(&Rational::from(-1)))
    }

    /// The `f64` value at $\varepsilon$ ($1-\varepsilon^2$ formed as $(1-\varepsilon)(1+\varepsilon)$,
    /// accurate near contact).
    pub fn eval(&self, eps: f64) -> f64 {
        if self.is_zero() {
            return 0.0;
        }
        let u = eps * eps;
        let w = (1.0 - eps) * (1.0 + eps);
        let mut v = eval_f64(&self.numer, u);
        for (d, m) in &self.denom {
            v /= eval_f64(d, u).powi(*m as i32);
        }
        v * std::f64::consts::PI.powi(self.pi_power as i32)
            * eps.powi(self.eps_power)
            * w.powf(-self.half_power as f64 / 2.0)
    }

    /// Taylor coefficients $[c_0, \dots, c_K]$ of $F/\pi^a$ in powers of $\varepsilon$ (exact);
    /// `None` if $F$ has a pole at $\varepsilon = 0$.
    pub fn taylor(&self, order: usize) -> Option<Vec<Rational>> {
        let mut out = vec![Rational::zero(); order + 1];
        if self.is_zero() {
            return Some(out);
        }
        if self.eps_power < 0 {
            return None;
        }
        let m = order / 2 + 1;
        // N(u)/D(u) as a power series in u: D(0) ≠ 0 since u ∤ D_i.
        let mut d = Poly::constant(Rational::one());
        for (p, k) in &self.denom {
            for _ in 0..*k {
                d = d.mul(p);
            }
        }
        let dc = d.coeffs();
        let nc = self.numer.coeffs();
        let mut q = vec![Rational::zero(); m];
        for i in 0..m {
            let mut acc = nc.get(i).cloned().unwrap_or_else(Rational::zero);
            for k in 1..=i.min(dc.len() - 1) {
                acc -= &(&dc[k] * &q[i - k]);
            }
            q[i] = &acc / &dc[0];
        }
        // (1 − u)^(−j/2) = Σ_n (j/2)_n / n! uⁿ.
        let half_j = Rational::ratio(self.half_power as i64, 2);
        let mut r = vec![Rational::one(); m];
        for n in 1..m {
            let f = &(&half_j + &Rational::from((n - 1) as i64)) / &Rational::from(n as i64);
            r[n] = &r[n - 1] * &f;
        }
        for i in 0..m {
            let mut acc = Rational::zero();
            for k in 0..=i {
                acc += &(&q[k] * &r[i - k]);
            }
            let e = 2 * i + self.eps_power as usize;
            if e <= order {
                out[e] = acc;
            }
        }
        Some(out)
    }

    /// Behaviour at contact: $F \sim K\,(1-\varepsilon)^{-j/2}$ as $\varepsilon \to 1$, with
    /// $K = \pi^a\,N(1)/\prod D_i(1)^{m_i}\,2^{-j/2}$ returned as $(q, \text{has }\sqrt2)$ with
    /// $K = q\,\pi^a\,\sqrt2^{\,[\cdot]}$, and the exponent $-j/2$.
    pub fn contact_asymptote(&self) -> (Rational, bool, Rational) {
        let one = Rational::one();
        let mut q = self.numer.eval(&one);
        for (d, m) in &self.denom {
            q = &q / &d.eval(&one).pow(*m);
        }
        // 2^(−j/2): for odd j, 2^(−j/2) = 2^(−(j+1)/2)·√2.
        let j = self.half_power;
        let sqrt2 = j.rem_euclid(2) == 1;
        let k = if sqrt2 { (j + 1) / 2 } else { j / 2 };
        let two = Rational::from(2);
        q = if k >= 0 {
            &q / &two.pow(k as u32)
        } else {
            &q * &two.pow((-k) as u32)
        };
        (q, sqrt2, Rational::ratio(-(j as i64), 2))
    }

    /// The exact value at a rational $\varepsilon$ with $|\varepsilon| < 1$:
    /// $q\,\pi^a\sqrt{r}$ with $r$ a positive integer free of squares of primes below $10^5$.
    pub fn at_rational(&self, eps: &Rational) -> (Rational, Integer) {
        let u = eps * eps;
        if self.eps_power.rem_euclid(2) == 0 {
            return self.at_square(&u).expect("even power of ε");
        }
        let (q, r) = self.div_eps(1).at_square(&u).expect("even power of ε");
        (&q * eps, r)
    }

    /// The exact value at $\varepsilon^2 = u \in [0, 1)$ of a function with an even power of
    /// $\varepsilon$ (so a function of $u$): $q\,\pi^a\sqrt{r}$ as in [`Self::at_rational`].
    pub fn at_square(&self, u: &Rational) -> Option<(Rational, Integer)> {
        if self.is_zero() {
            return Some((Rational::zero(), Integer::one()));
        }
        if self.eps_power.rem_euclid(2) != 0 {
            return None;
        }
        let mut v = self.numer.eval(u);
        for (d, m) in &self.denom {
            v = &v / &d.eval(u).pow(*m);
        }
        let k = self.eps_power / 2;
        v = if k >= 0 {
            &v * &u.pow(k as u32)
        } else {
            &v / &u.pow((-k) as u32)
        };
        let w = &Rational::one() - u;
        // w^(−j/2) = w^(−(j+1)/2)·√w for odd j; √(a/b) = √(ab)/b.
        let j = self.half_power;
        let (k, root) = if j.rem_euclid(2) == 1 {
            ((j + 1) / 2, true)
        } else {
            (j / 2, false)
        };
        v = if k >= 0 {
            &v / &w.pow(k as u32)
        } else {
            &v * &w.pow((-k) as u32)
        };
        if !root {
            return Some((v, Integer::one()));
        }
        let (outside, inside) = square_part(&(w.numer() * w.denom()));
        Some((
            &(&v * &Rational::from_integer(outside)) / &Rational::from_integer(w.denom().clone()),
            inside,
        ))
    }

    /// The function as a formula of the one notation in the variable `var`, in the form the
    /// paper writes: $c\,\pi^a\varepsilon^b N(\varepsilon^2) / (\prod_i D_i^{m_i}
    /// (1-\varepsilon^2)^{j/2})$ with $N$, $D_i$ primitive integer polynomials and a square
    /// root written as one, e.g. $12\pi\varepsilon/((2+\varepsilon^2)\sqrt{1-\varepsilon^2})$.
    pub fn to_expr(&self, var: &Symbol) -> Expr {
        if self.is_zero() {
            return Expr::zero();
        }
        let e = || Expr::symbol(var.clone());
        let (mut c, numer) = split_content(&self.numer);
        let mut factors = vec![
            Expr::powi(Expr::Pi, i64::from(self.pi_power)),
            Expr::powi(e(), i64::from(self.eps_power)),
            poly_in_square(&numer, var),
        ];
        for (d, m) in &self.denom {
            // Each D_i as written, lowest coefficient positive: its content goes to c.
            let (dc, dp) = split_content(d);
            c = &c / &dc.pow(*m);
            factors.push(Expr::powi(poly_in_square(&dp, var), -i64::from(*m)));
        }
        factors.insert(0, Expr::rational(&c));
        // (1 − ε²)^(−j/2): an odd j as a power of the square root, so that j = 1 reads √(1 − ε²).
        let w = Expr::one() - Expr::powi(e(), 2);
        let j = i64::from(self.half_power);
        factors.push(if j % 2 == 0 {
            Expr::powi(w, -j / 2)
        } else if j.abs() == 1 {
            Expr::powi(Expr::sqrt(w), -j)
        } else {
            Expr::powq(w, &Rational::ratio(-j, 2))
        });
        Expr::product(factors)
    }
}

/// $P = c \cdot \sum a_i u^i$ with integer $a_i$, gcd 1, lowest non-zero $a_i$ positive.
fn split_content(p: &Poly) -> (Rational, Vec<Integer>) {
    let mut a: Vec<Integer> = p.primitive().to_vec();
    let mut c = p.content().clone();
    if a.iter()
        .find(|x| !x.is_zero())
        .is_some_and(Integer::is_negative)
    {
        a = a.iter().map(|x| -x).collect();
        c = -c;
    }
    (c, a)
}

/// $\sum_i a_i\,v^{2i}$ in ascending powers.
fn poly_in_square(a: &[Integer], var: &Symbol) -> Expr {
    Expr::sum(
        a.iter()
            .enumerate()
            .map(|(i, ai)| Expr::integer(ai) * Expr::powi(Expr::symbol(var.clone()), 2 * i as i64)),
    )
}

/// $n = a^2 b$ with $b$ free of squares of primes below $10^5$ (trial division).
pub(crate) fn square_part(n: &Integer) -> (Integer, Integer) {
    let mut outside = Integer::one();
    let mut inside = n.abs();
    let mut p: i64 = 2;
    while p < 100_000 {
        let pp = Integer::from(p * p);
        if pp > inside {
            break;
        }
        while inside.is_divisible_by(&pp) {
            inside = inside.div_exact(&pp);
            outside = &outside * &Integer::from(p);
        }
        p += if p == 2 { 1 } else { 2 };
    }
    (outside, inside)
}
