//! The complex radix-2 FFT shared by the Fourier-spectral solvers (slider, journal).

use num_complex::Complex64;
use std::f64::consts::PI;

/// In-place radix-2 FFT, $X_k = \sum_j x_j e^{\mp 2\pi i jk/N}$ (`inverse` picks $+$, with no
/// factor $1/N$).
pub(crate) fn fft(a: &mut [Complex64], inverse: bool) {
    let n = a.len();
    assert!(n.is_power_of_two());
    crate::exact::modular::bit_reverse(a);
    let sign = if inverse { 1.0 } else { -1.0 };
    let mut len = 2;
    while len <= n {
        // Twiddles computed directly (k/len is exact in binary), not by repeated products
        // whose rounding would grow with the length.
        let tw: Vec<Complex64> = (0..len / 2)
            .map(|k| Complex64::from_polar(1.0, sign * 2.0 * PI * (k as f64 / len as f64)))
            .collect();
        for start in (0..n).step_by(len) {
            for (k, wk) in tw.iter().enumerate() {
                let (u, v) = (a[start + k], a[start + k + len / 2] * wk);
                a[start + k] = u + v;
                a[start + k + len / 2] = u - v;
            }
        }
        len <<= 1;
    }
}
