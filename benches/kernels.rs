//! Cost of one evaluation of each kernel coefficient, per decade of its parameter.

use asym::response::{IncompressibleLayer, PoroelasticLayer};
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use std::hint::black_box;

fn incompressible(c: &mut Criterion) {
    let mut g = c.benchmark_group("incompressible_C_i");
    for e in -3..=3 {
        let zeta = 10f64.powi(e);
        g.bench_with_input(
            BenchmarkId::from_parameter(format!("1e{e}")),
            &zeta,
            |b, &z| {
                b.iter(|| {
                    IncompressibleLayer::new(black_box(z))
                        .unwrap()
                        .lift_coefficient()
                })
            },
        );
    }
    g.finish();
}

fn poroelastic(c: &mut Criterion) {
    let mut g = c.benchmark_group("poroelastic_C_p");
    for e in -4..=4 {
        let gamma = 10f64.powi(e);
        g.bench_with_input(
            BenchmarkId::from_parameter(format!("1e{e}")),
            &gamma,
            |b, &x| {
                b.iter(|| {
                    PoroelasticLayer::new(black_box(x), 0.0)
                        .unwrap()
                        .lift_coefficient()
                })
            },
        );
    }
    g.finish();
}

fn slider(c: &mut Criterion) {
    c.bench_function("soft_slider_L3_with_bound", |b| {
        b.iter(|| asym::numeric::slider::slider_lift3(black_box(1000f64.ln())))
    });
}

criterion_group!(benches, incompressible, poroelastic, slider);
criterion_main!(benches);
