//! Taylor coefficients in the softness $\eta$ from the full nonlinear solver,
//! by the Cauchy integral on a circle evaluated with the trapezoid rule
//! (a discrete Fourier transform):
//! $$ a_k \approx \frac{1}{M r^k} \sum_{j=0}^{M-1} f(\eta_j)\, e^{-2\pi i jk/M},
//!    \qquad \eta_j = r e^{2\pi i j/M}, \quad k = 0, \dots, M-1. $$
//!
//! The computed $a_k$ equals $\sum_{m \ge 0} a_{k+mM} r^{mM}$ (aliasing), so the
//! relative aliasing error is about $(r/R)^M$ for a series of radius $R$,
//! while a rounding error $\varepsilon$ in the samples becomes
//! $\varepsilon / r^k$ in $a_k$. Pick $r$ well inside the radius of
//! convergence (e.g. $r \approx 0.15$ with $M = 32$ for the thin layer, whose
//! radius is about 0.4) and trust only the first few coefficients.
//!
//! Since every quantity here is real for real $\eta$,
//! $f(\bar\eta) = \overline{f(\eta)}$; either half of the solves can be saved
//! ([`CauchyCircle::conjugate_symmetry`]) or, by solving on the whole circle,
//! the imaginary parts of the $a_k$ serve as an independent check of the
//! complex solver.

use std::f64::consts::PI;

use faer::c64;
use serde::Serialize;

use super::thin_layer::{solve, SolveError, SolverParams, RIGID_LOAD_CONSTANT, RIGID_TORQUE};

/// The circle $|\eta| = r$ sampled at $M$ equispaced points, $\eta_0 = r$.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CauchyCircle {
    pub radius: f64,
    pub points: usize,
    /// Solve only on the closed upper half circle and fill the lower half by
    /// $f(\bar\eta) = \overline{f(\eta)}$. Halves the cost, but makes the
    /// imaginary parts of the coefficients vanish by construction.
    pub conjugate_symmetry: bool,
}

/// Taylor coefficients $a_0, \dots, a_{M-1}$ of a quantity that is real on
/// the real $\eta$ axis.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TaylorCoefficients {
    pub radius: f64,
    /// $\operatorname{Re} a_k$.
    pub coefficients: Vec<f64>,
    /// $\operatorname{Im} a_k$ (zero up to rounding for a correct solver).
    pub imaginary_parts: Vec<f64>,
    /// $\max_k |\operatorname{Im} a_k|\, r^k$: the imaginary parts on the
    /// scale of the sampled values, so that rounding shows up near $10^{-16}$
    /// for every $k$ instead of being amplified by $r^{-k}$.
    pub max_imaginary_part: f64,
}

impl TaylorCoefficients {
    fn from_complex(a: &[c64], radius: f64) -> Self {
        let mut max_imaginary_part = 0.0f64;
        let mut scale = 1.0;
        for ak in a {
            max_imaginary_part = max_imaginary_part.max(ak.im.abs() * scale);
            scale *= radius;
        }
        TaylorCoefficients {
            radius,
            coefficients: a.iter().map(|z| z.re).collect(),
            imaginary_parts: a.iter().map(|z| z.im).collect(),
            max_imaginary_part,
        }
    }

    /// The coefficients $a_k$, $k < M/2$, as the one result type: each with the error that
    /// the circle supports, $(\text{tail} + \max_k|\operatorname{Im} a_k|r^k)/r^k$ (aliasing
    /// and sample noise on the circle scale, divided back by $r^k$). Evidence, not a proof:
    /// an estimate.
    pub fn estimates(&self) -> Vec<crate::value::Estimate> {
        let noise = self.tail() + self.max_imaginary_part;
        let m = self.coefficients.len();
        (0..m / 2)
            .map(|k| {
                crate::value::Estimate::estimate(
                    self.coefficients[k],
                    noise / self.radius.powi(k as i32),
                    format!(
                        "Cauchy integral on |η| = {}, {m} points (error: upper half of the spectrum and imaginary parts on the circle scale, over r^k)",
                        self.radius
                    ),
                )
            })
            .collect()
    }

    /// $\max_{k \ge M/2} |a_k|\, r^k$: the upper half of the spectrum on the
    /// circle scale. It estimates aliasing plus sample noise; if it is not at
    /// rounding level, the circle is too close to a singularity or $M$ is too
    /// small.
    pub fn tail(&self) -> f64 {
        let m = self.coefficients.len();
        (m / 2..m)
            .map(|k| {
                c64::new(self.coefficients[k], self.imaginary_parts[k]).norm()
                    * self.radius.powi(k as i32)
            })
            .fold(0.0, f64::max)
    }
}

/// Lift, load constant and torque coefficients from one set of solves.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ThinLayerTaylor {
    /// $L(\eta) = \sum_k L_k \eta^k$ (odd: $L_{2k} = 0$).
    pub lift: TaylorCoefficients,
    /// $C(\eta) = \sum_k C_k \eta^k$ (even, $C_0 = 8$).
    pub load_constant: TaylorCoefficients,
    /// $\Gamma(\eta) = \sum_k \Gamma_k \eta^k$ (even, $\Gamma_0 = \pi$).
    pub torque: TaylorCoefficients,
    /// The loads on the body at the solves' $\omega$ ([`SolverParams::rotation`]), from the
    /// same solves.
    pub loads: LoadTaylor,
    /// Nonlinear solves performed.
    pub solves: usize,
    /// Largest Newton residual over the solves.
    pub max_residual: f64,
}

/// Taylor coefficients in $\eta$ at fixed $\omega$ of the loads of
/// [`crate::numeric::thin_layer::Loads`] (each transformed from its shift, so full relative
/// accuracy, with the rigid value restored in $a_0$): an independent check of the exact
/// $D_k$, $T_k$, $I_k$, $F_k$, $A_k$ that shares no code with the exact engine.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LoadTaylor {
    pub drag: TaylorCoefficients,
    pub axial_torque: TaylorCoefficients,
    pub inverse_gap: TaylorCoefficients,
    pub form: TaylorCoefficients,
    pub asymmetry: TaylorCoefficients,
}

/// $a_k = \frac{1}{M r^k} \sum_j f_j e^{-2\pi i jk/M}$ for samples
/// $f_j = f(r e^{2\pi i j/M})$, $k = 0..M$ (direct DFT, $O(M^2)$).
pub fn taylor_from_circle(values: &[c64], radius: f64) -> Vec<c64> {
    let m = values.len();
    let w = twiddles(m);
    let mut scale = 1.0 / m as f64;
    (0..m)
        .map(|k| {
            let mut sum = c64::new(0.0, 0.0);
            for (j, f) in values.iter().enumerate() {
                sum += f * w[(j * k) % m].conj();
            }
            let ak = sum * scale;
            scale /= radius;
            ak
        })
        .collect()
}

/// $e^{2\pi i m/M}$ for $m = 0..M$, with $e^{2\pi i (M-m)/M}$ set to the
/// exact conjugate so that conjugate-symmetric samples give real sums.
fn twiddles(m: usize) -> Vec<c64> {
    let mut w = vec![c64::new(1.0, 0.0); m];
    for j in 1..=m / 2 {
        let a = 2.0 * PI * j as f64 / m as f64;
        let mut z = c64::new(a.cos(), a.sin());
        if 2 * j == m {
            z = c64::new(-1.0, 0.0);
        } else if 4 * j == m {
            z = c64::new(0.0, 1.0);
        }
        w[j] = z;
        w[m - j] = z.conj();
    }
    w
}

/// Solve at every point of the circle and transform lift, $C - 8$ and
/// $\Gamma - \pi$ (the shifts keep full relative accuracy), restoring the
/// constants in $a_0$.
pub fn taylor_coefficients(
    circle: &CauchyCircle,
    params: &SolverParams,
) -> Result<ThinLayerTaylor, SolveError> {
    let (r, m) = (circle.radius, circle.points);
    if !(r.is_finite() && r > 0.0) {
        return Err(SolveError::InvalidParameter {
            name: "radius",
            reason: format!("must be positive and finite, got {r}"),
        });
    }
    if m == 0 {
        return Err(SolveError::InvalidParameter {
            name: "points",
            reason: "must be at least 1".into(),
        });
    }
    let w = twiddles(m);
    let zero = c64::new(0.0, 0.0);
    let mut lift = vec![zero; m];
    let mut load = vec![zero; m];
    let mut torque = vec![zero; m];
    // drag, axial torque, inverse gap, form, asymmetry (their shifts).
    let mut loads = vec![vec![zero; m]; 5];
    let mut solves = 0;
    let mut max_residual = 0.0f64;
    let last = if circle.conjugate_symmetry {
        m / 2
    } else {
        m - 1
    };
    for j in 0..=last {
        let eta = w[j] * r;
        // Real points are solved in real arithmetic: exact reality for free.
        let shifts = |l: &crate::numeric::thin_layer::Loads<c64>| {
            [
                l.drag_shift,
                l.axial_torque_shift,
                l.inverse_gap_shift,
                l.form_shift,
                l.asymmetry,
            ]
        };
        let (l, c, g, res, ls) = if eta.im == 0.0 {
            let s = solve(eta.re, params)?;
            let real = s.loads;
            let lc = crate::numeric::thin_layer::Loads {
                inverse_gap: c64::new(real.inverse_gap, 0.0),
                inverse_gap_shift: c64::new(real.inverse_gap_shift, 0.0),
                form: c64::new(real.form, 0.0),
                form_shift: c64::new(real.form_shift, 0.0),
                asymmetry: c64::new(real.asymmetry, 0.0),
                axial_torque: c64::new(real.axial_torque, 0.0),
                axial_torque_shift: c64::new(real.axial_torque_shift, 0.0),
                drag: c64::new(real.drag, 0.0),
                drag_shift: c64::new(real.drag_shift, 0.0),
            };
            (
                c64::new(s.lift, 0.0),
                c64::new(s.load_constant_shift, 0.0),
                c64::new(s.torque_shift, 0.0),
                s.residual,
                shifts(&lc),
            )
        } else {
            let s = solve(eta, params)?;
            let ls = shifts(&s.loads);
            (
                s.lift,
                s.load_constant_shift,
                s.torque_shift,
                s.residual,
                ls,
            )
        };
        for (series, v) in loads.iter_mut().zip(ls) {
            series[j] = v;
            if circle.conjugate_symmetry && j != 0 && 2 * j != m {
                series[m - j] = v.conj();
            }
        }
        solves += 1;
        max_residual = max_residual.max(res);
        lift[j] = l;
        load[j] = c;
        torque[j] = g;
        if circle.conjugate_symmetry && j != 0 && 2 * j != m {
            lift[m - j] = l.conj();
            load[m - j] = c.conj();
            torque[m - j] = g.conj();
        }
    }
    let lift = taylor_from_circle(&lift, r);
    let mut load = taylor_from_circle(&load, r);
    let mut torque = taylor_from_circle(&torque, r);
    load[0] += RIGID_LOAD_CONSTANT * (1.0 + params.rotation);
    torque[0] += RIGID_TORQUE * (1.0 + params.rotation);
    let rigid =
        super::thin_layer::ThinLayerSolution::rigid_loads(params.rigid_gap, params.rotation);
    let rigid = [
        rigid.drag,
        rigid.axial_torque,
        rigid.inverse_gap,
        rigid.form,
        0.0,
    ];
    let mut series = loads.iter().zip(rigid).map(|(v, r0)| {
        let mut a = taylor_from_circle(v, r);
        a[0] += r0;
        TaylorCoefficients::from_complex(&a, r)
    });
    let mut next = || series.next().expect("five loads");
    let loads = LoadTaylor {
        drag: next(),
        axial_torque: next(),
        inverse_gap: next(),
        form: next(),
        asymmetry: next(),
    };
    Ok(ThinLayerTaylor {
        loads,
        lift: TaylorCoefficients::from_complex(&lift, r),
        load_constant: TaylorCoefficients::from_complex(&load, r),
        torque: TaylorCoefficients::from_complex(&torque, r),
        solves,
        max_residual,
    })
}

fn full_circle(radius: f64, points: usize) -> CauchyCircle {
    CauchyCircle {
        radius,
        points,
        conjugate_symmetry: false,
    }
}

/// Taylor coefficients $L_k$ of the lift, $k = 0..M$, from $M$ solves on
/// $|\eta| = r$ (full circle, so `max_imaginary_part` is a genuine check).
pub fn lift_taylor_coefficients(
    radius: f64,
    points: usize,
    params: &SolverParams,
) -> Result<TaylorCoefficients, SolveError> {
    Ok(taylor_coefficients(&full_circle(radius, points), params)?.lift)
}

/// Taylor coefficients $C_k$ of the load constant (see
/// [`lift_taylor_coefficients`]).
pub fn load_constant_taylor_coefficients(
    radius: f64,
    points: usize,
    params: &SolverParams,
) -> Result<TaylorCoefficients, SolveError> {
    Ok(taylor_coefficients(&full_circle(radius, points), params)?.load_constant)
}

/// Taylor coefficients $\Gamma_k$ of the torque (see
/// [`lift_taylor_coefficients`]).
pub fn torque_taylor_coefficients(
    radius: f64,
    points: usize,
    params: &SolverParams,
) -> Result<TaylorCoefficients, SolveError> {
    Ok(taylor_coefficients(&full_circle(radius, points), params)?.torque)
}

#[cfg(test)]
mod tests {
    use super::*;

    const L1: f64 = 3.0 * PI / 8.0;
    const L3: f64 = -2283.0 * PI / 2048.0;
    const L5: f64 = 25095846243.0 * PI / 4037017600.0;
    const C2: f64 = 957.0 / 160.0;
    const C4: f64 = -6006958779.0 / 275968000.0;

    fn rel(a: f64, b: f64) -> f64 {
        (a / b - 1.0).abs()
    }

    #[test]
    fn dft_recovers_polynomial() {
        let r = 0.3;
        let coeffs = [1.0, -2.0, 0.5, 3.0];
        let values: Vec<c64> = twiddles(16)
            .iter()
            .map(|w| {
                let z = w * r;
                coeffs
                    .iter()
                    .rev()
                    .fold(c64::new(0.0, 0.0), |acc, &a| acc * z + a)
            })
            .collect();
        let a = taylor_from_circle(&values, r);
        for (k, ak) in a.iter().enumerate() {
            let exact = coeffs.get(k).copied().unwrap_or(0.0);
            assert!((ak - exact).norm() < 1e-12 / r.powi(k as i32), "k = {k}");
        }
    }

    #[test]
    fn reproduces_exact_series() {
        let params = SolverParams {
            nodes: 129,
            ..SolverParams::default()
        };
        let t = taylor_coefficients(
            &CauchyCircle {
                radius: 0.15,
                points: 32,
                conjugate_symmetry: false,
            },
            &params,
        )
        .unwrap();
        let (l, c, g) = (&t.lift, &t.load_constant, &t.torque);
        let errs = [
            rel(l.coefficients[1], L1),
            rel(l.coefficients[3], L3),
            rel(l.coefficients[5], L5),
            rel(c.coefficients[0], 8.0),
            rel(c.coefficients[2], C2),
            rel(c.coefficients[4], C4),
            rel(g.coefficients[0], PI),
        ];
        let zeros = [
            l.coefficients[0],
            l.coefficients[2],
            l.coefficients[4],
            c.coefficients[1],
            c.coefficients[3],
            g.coefficients[1],
            g.coefficients[3],
        ];
        eprintln!("relative errors L1 L3 L5 C0 C2 C4 G0: {errs:?}");
        eprintln!("parity zeros L0 L2 L4 C1 C3 G1 G3: {zeros:?}");
        eprintln!(
            "max scaled imaginary parts: {:e} {:e} {:e}; tails {:e} {:e} {:e}",
            l.max_imaginary_part,
            c.max_imaginary_part,
            g.max_imaginary_part,
            l.tail(),
            c.tail(),
            g.tail()
        );
        eprintln!("torque coefficients {:?}", &g.coefficients[..7]);
        for e in errs {
            assert!(e < 1e-9, "{errs:?}");
        }
        for z in zeros {
            assert!(z.abs() < 1e-9, "{zeros:?}");
        }
        assert!(l.max_imaginary_part < 1e-14);
        assert!(c.max_imaginary_part < 1e-14);
        assert!(g.max_imaginary_part < 1e-14);
        // As estimates: the exact coefficients within the stated errors, called estimates.
        let est = l.estimates();
        for (k, exact) in [(1, L1), (3, L3), (5, L5)] {
            let e = &est[k];
            assert!(
                (e.value() - exact).abs() <= e.error(),
                "L_{k}: {} ± {:e} against {exact}",
                e.value(),
                e.error()
            );
            assert_eq!(e.kind(), crate::value::ErrorKind::Estimate);
        }
    }

    #[test]
    fn reproduces_exact_series_without_aliasing() {
        // M = 64 pushes aliasing, (r/R)^M with R = 0.299, below rounding;
        // what is left is sample rounding amplified by r^{-k}.
        let t = taylor_coefficients(
            &CauchyCircle {
                radius: 0.15,
                points: 64,
                conjugate_symmetry: true,
            },
            &SolverParams::default(),
        )
        .unwrap();
        let (l, c) = (&t.lift.coefficients, &t.load_constant.coefficients);
        let errs = [
            rel(l[1], L1),
            rel(l[3], L3),
            rel(l[5], L5),
            rel(c[0], 8.0),
            rel(c[2], C2),
            rel(c[4], C4),
        ];
        eprintln!("M = 64: relative errors L1 L3 L5 C0 C2 C4: {errs:?}");
        for e in errs {
            assert!(e < 1e-11, "{errs:?}");
        }
    }

    #[test]
    fn conjugate_symmetry_halves_solves_and_agrees() {
        let params = SolverParams {
            nodes: 65,
            ..SolverParams::default()
        };
        let circle = CauchyCircle {
            radius: 0.15,
            points: 16,
            conjugate_symmetry: true,
        };
        let half = taylor_coefficients(&circle, &params).unwrap();
        let full = taylor_coefficients(
            &CauchyCircle {
                conjugate_symmetry: false,
                ..circle
            },
            &params,
        )
        .unwrap();
        assert_eq!(half.solves, 9);
        assert_eq!(full.solves, 16);
        for k in 0..6 {
            let tol = 1e-13 / 0.15f64.powi(k as i32);
            assert!((half.lift.coefficients[k] - full.lift.coefficients[k]).abs() < tol);
            assert!(
                (half.load_constant.coefficients[k] - full.load_constant.coefficients[k]).abs()
                    < tol
            );
        }
    }

    #[test]
    fn convenience_functions_match() {
        let params = SolverParams {
            nodes: 65,
            ..SolverParams::default()
        };
        // Aliasing error ~ a_{k+M} r^M: about 1e-9 relative for M = 16.
        let l = lift_taylor_coefficients(0.1, 16, &params).unwrap();
        assert!(rel(l.coefficients[1], L1) < 1e-8);
        let c = load_constant_taylor_coefficients(0.1, 16, &params).unwrap();
        assert!(rel(c.coefficients[2], C2) < 1e-8);
        let g = torque_taylor_coefficients(0.1, 16, &params).unwrap();
        assert!(rel(g.coefficients[0], PI) < 1e-8);
        assert!(matches!(
            lift_taylor_coefficients(-1.0, 8, &params),
            Err(SolveError::InvalidParameter { name: "radius", .. })
        ));
    }
}

#[cfg(test)]
mod radius_tests {
    use super::*;

    /// Least squares fit of `y` by a polynomial in `x` (normal equations,
    /// tiny sizes only).
    fn polyfit(x: &[f64], y: &[f64], degree: usize) -> Vec<f64> {
        let m = degree + 1;
        // Augmented normal equations [X^T X | X^T y], Gauss-Jordan.
        let mut a: Vec<Vec<f64>> = (0..m)
            .map(|i| {
                let mut row: Vec<f64> = (0..m)
                    .map(|j| x.iter().map(|xi| xi.powi((i + j) as i32)).sum())
                    .collect();
                row.push(x.iter().zip(y).map(|(xi, yi)| yi * xi.powi(i as i32)).sum());
                row
            })
            .collect();
        for i in 0..m {
            let pivot = a[i].clone();
            for (r, row) in a.iter_mut().enumerate() {
                if r != i {
                    let f = row[i] / pivot[i];
                    for (v, p) in row.iter_mut().zip(&pivot).skip(i) {
                        *v -= f * p;
                    }
                }
            }
        }
        a.iter()
            .enumerate()
            .map(|(i, row)| row[m] / row[i])
            .collect()
    }

    /// Domb-Sykes analysis in $s = \eta^2$: the ratios
    /// $L_{2k+1}/L_{2k-1} \approx -R^{-2}(1 - (1+\beta)/k)$ for a singularity
    /// $(1 + s/R^2)^\beta$. Alternating signs put it on the imaginary axis.
    #[test]
    fn radius_of_convergence_from_taylor_coefficients() {
        let t = taylor_coefficients(
            &CauchyCircle {
                radius: 0.2,
                points: 64,
                conjugate_symmetry: true,
            },
            &SolverParams {
                nodes: 257,
                ..SolverParams::default()
            },
        )
        .unwrap();
        for (name, c, offset) in [
            ("lift", &t.lift.coefficients, 1),
            ("load constant", &t.load_constant.coefficients, 2),
        ] {
            let ks: Vec<usize> = (10..=20).collect();
            let x: Vec<f64> = ks.iter().map(|&k| 1.0 / k as f64).collect();
            let y: Vec<f64> = ks
                .iter()
                .map(|&k| c[2 * k + offset] / c[2 * k + offset - 2])
                .collect();
            assert!(y.iter().all(|r| *r < 0.0), "{name}: signs must alternate");
            let p = polyfit(&x, &y, 2);
            let radius = (-1.0 / p[0]).sqrt();
            let exponent = -p[1] / p[0] - 1.0;
            eprintln!("{name}: radius {radius:.5}, branch exponent {exponent:.3}");
            assert!((radius - 0.2991).abs() < 1e-3, "{name}: radius {radius}");
            assert!((exponent - 0.5).abs() < 0.05, "{name}: exponent {exponent}");
        }
    }
}
