//! Arithmetic operators for [`Integer`] and [`Rational`].
//!
//! Each operation is written once, on references; the owned and mixed forms forward to it.

use super::backend as b;
use super::integer::Integer;
use super::rational::Rational;
use std::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

/// Forward `op(A, B)`, `op(&A, B)`, `op(A, &B)` to the by-reference impl.
macro_rules! forward_binop {
    ($t:ty, $tr:ident, $m:ident) => {
        impl $tr<$t> for $t {
            type Output = $t;
            fn $m(self, rhs: $t) -> $t {
                (&self).$m(&rhs)
            }
        }
        impl $tr<&$t> for $t {
            type Output = $t;
            fn $m(self, rhs: &$t) -> $t {
                (&self).$m(rhs)
            }
        }
        impl $tr<$t> for &$t {
            type Output = $t;
            fn $m(self, rhs: $t) -> $t {
                self.$m(&rhs)
            }
        }
    };
}

// ---- Integer: the backend does the work. ----

impl Add<&Integer> for &Integer {
    type Output = Integer;
    fn add(self, rhs: &Integer) -> Integer {
        Integer(b::add(&self.0, &rhs.0))
    }
}
impl Sub<&Integer> for &Integer {
    type Output = Integer;
    fn sub(self, rhs: &Integer) -> Integer {
        Integer(b::sub(&self.0, &rhs.0))
    }
}
impl Mul<&Integer> for &Integer {
    type Output = Integer;
    fn mul(self, rhs: &Integer) -> Integer {
        Integer(b::mul(&self.0, &rhs.0))
    }
}
forward_binop!(Integer, Add, add);
forward_binop!(Integer, Sub, sub);
forward_binop!(Integer, Mul, mul);

impl Neg for &Integer {
    type Output = Integer;
    fn neg(self) -> Integer {
        Integer(b::neg(&self.0))
    }
}
impl Neg for Integer {
    type Output = Integer;
    fn neg(mut self) -> Integer {
        self.neg_in_place();
        self
    }
}
impl AddAssign<&Integer> for Integer {
    fn add_assign(&mut self, rhs: &Integer) {
        b::add_assign(&mut self.0, &rhs.0);
    }
}
impl SubAssign<&Integer> for Integer {
    fn sub_assign(&mut self, rhs: &Integer) {
        b::sub_assign(&mut self.0, &rhs.0);
    }
}
impl MulAssign<&Integer> for Integer {
    fn mul_assign(&mut self, rhs: &Integer) {
        b::mul_assign(&mut self.0, &rhs.0);
    }
}

// ---- Rational: canonical form kept with the fewest and smallest gcds (Knuth, TAOCP 4.5.1). ----

// a/b + c/d = (a·(d/g) + c·(b/g)) / (b·d/g) with g = gcd(b, d); the only common factor the
// numerator can share with the new denominator divides g.
impl Add<&Rational> for &Rational {
    type Output = Rational;
    fn add(self, rhs: &Rational) -> Rational {
        add_signed(self, rhs, false)
    }
}
// a/b − c/d: as addition with −c.
impl Sub<&Rational> for &Rational {
    type Output = Rational;
    fn sub(self, rhs: &Rational) -> Rational {
        add_signed(self, rhs, true)
    }
}

fn add_signed(x: &Rational, y: &Rational, negate_y: bool) -> Rational {
    let (a, bd) = (x.numer(), x.denom());
    let (c, d) = (y.numer(), y.denom());
    let g = bd.gcd(d);
    if g.is_one() {
        let ad = a * d;
        let cb = c * bd;
        let n = if negate_y { ad - cb } else { ad + cb };
        return Rational::from_canonical(n, bd * d);
    }
    let b_g = bd.div_exact(&g);
    let d_g = d.div_exact(&g);
    let ad = a * &d_g;
    let cb = c * &b_g;
    let t = if negate_y { ad - cb } else { ad + cb };
    if t.is_zero() {
        return Rational::zero();
    }
    let g2 = t.gcd(&g);
    if g2.is_one() {
        Rational::from_canonical(t, &b_g * d)
    } else {
        Rational::from_canonical(t.div_exact(&g2), &b_g * &d.div_exact(&g2))
    }
}

// (a/b)(c/d) = (a/g1)(c/g2) / ((b/g2)(d/g1)) with g1 = gcd(a, d), g2 = gcd(c, b).
impl Mul<&Rational> for &Rational {
    type Output = Rational;
    fn mul(self, rhs: &Rational) -> Rational {
        let (a, bd) = (self.numer(), self.denom());
        let (c, d) = (rhs.numer(), rhs.denom());
        if a.is_zero() || c.is_zero() {
            return Rational::zero();
        }
        let g1 = a.gcd(d);
        let g2 = c.gcd(bd);
        let n = &a.div_exact(&g1) * &c.div_exact(&g2);
        let m = &bd.div_exact(&g2) * &d.div_exact(&g1);
        Rational::from_canonical(n, m)
    }
}
// (a/b) / (c/d) = (a/b)(d/c).
impl Div<&Rational> for &Rational {
    type Output = Rational;
    fn div(self, rhs: &Rational) -> Rational {
        assert!(!rhs.is_zero(), "Rational division by zero");
        self * &rhs.recip()
    }
}
forward_binop!(Rational, Add, add);
forward_binop!(Rational, Sub, sub);
forward_binop!(Rational, Mul, mul);
forward_binop!(Rational, Div, div);

impl Neg for &Rational {
    type Output = Rational;
    fn neg(self) -> Rational {
        Rational::from_canonical(-self.numer(), self.denom().clone())
    }
}
impl Neg for Rational {
    type Output = Rational;
    fn neg(self) -> Rational {
        -&self
    }
}
impl AddAssign<&Rational> for Rational {
    fn add_assign(&mut self, rhs: &Rational) {
        *self = &*self + rhs;
    }
}
impl SubAssign<&Rational> for Rational {
    fn sub_assign(&mut self, rhs: &Rational) {
        *self = &*self - rhs;
    }
}
impl MulAssign<&Rational> for Rational {
    fn mul_assign(&mut self, rhs: &Rational) {
        *self = &*self * rhs;
    }
}
