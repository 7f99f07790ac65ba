//! The cost of carrying gradients: each operation on `f64` masses and on `Dual` masses that
//! depend on a 24-5-1 network (136 parameters with its PROBFLOAT output), in the same run, and
//! the training throughput of a 24-5-1 network.

use std::hint::black_box;
use std::time::Duration;

use ces_runtime::learn::*;
use ces_runtime::prob::*;
use criterion::{criterion_group, criterion_main, Criterion, Throughput};

fn scan(k: usize) -> Vec<Dual> {
    (0..24)
        .map(|i| Dual::constant(50.0 + ((i * 7 + k * 13) % 40) as f64 * 10.0))
        .collect()
}

/// Two `PROBFLOAT` net outputs (gradients in every mass) and their plain twins.
fn operands() -> (
    ProbFloat<Dual>,
    ProbFloat<Dual>,
    ProbFloat<f64>,
    ProbFloat<f64>,
) {
    let net = declare("sonar");
    configure(
        net,
        FaKind::NeuroNet,
        24,
        Elem::Float,
        1,
        Elem::ProbFloat,
        &[5.0],
    )
    .unwrap();
    let p = eval_prob_float(net, &FaInput::Floats(&scan(0))).unwrap();
    let q = eval_prob_float(net, &FaInput::Floats(&scan(1))).unwrap();
    let plain = |d: &ProbFloat<Dual>| {
        ProbFloat::from_grid(
            0.0,
            1.0,
            d.support().iter().map(|(_, m)| m.value()).collect(),
        )
        .unwrap()
    };
    let (pf, qf) = (plain(&p), plain(&q));
    (p, q, pf, qf)
}

fn probloop<S: Scalar>(x: &ProbFloat<S>, y: &ProbFloat<S>) -> ProbFloat<S> {
    let mut acc = FloatAccum::new();
    for (a, ma) in x.support() {
        for (b, mb) in y.support() {
            acc.add(if a > b { a - b } else { a + b }, ma.clone() * mb.clone());
        }
    }
    acc.finish(true).unwrap()
}

fn distribution_ops(c: &mut Criterion) {
    set_resolution(10).unwrap();
    let (p, q, pf, qf) = operands();
    let mut g = c.benchmark_group("bayes");
    g.bench_function("f64", |b| {
        b.iter(|| black_box(&pf).bayes(black_box(&qf)).unwrap())
    });
    g.bench_function("dual", |b| {
        b.iter(|| black_box(&p).bayes(black_box(&q)).unwrap())
    });
    g.finish();
    let mut g = c.benchmark_group("sum");
    g.bench_function("f64", |b| {
        b.iter(|| black_box(&pf).add(black_box(&qf)).unwrap())
    });
    g.bench_function("dual", |b| {
        b.iter(|| black_box(&p).add(black_box(&q)).unwrap())
    });
    g.finish();
    let mut g = c.benchmark_group("probloop");
    g.bench_function("f64", |b| {
        b.iter(|| probloop(black_box(&pf), black_box(&qf)))
    });
    g.bench_function("dual", |b| {
        b.iter(|| probloop(black_box(&p), black_box(&q)))
    });
    g.finish();
    // The dual convolution against the generic one, on the masses a sum convolves.
    let (a, b): (Vec<Dual>, Vec<Dual>) = (
        p.support().iter().map(|(_, m)| m.clone()).collect(),
        q.support().iter().map(|(_, m)| m.clone()).collect(),
    );
    let mut g = c.benchmark_group("convolve");
    g.bench_function("dual override", |bench| {
        bench.iter(|| Dual::convolve(black_box(&a), black_box(&b)))
    });
    g.bench_function("generic", |bench| {
        bench.iter(|| direct_convolve(black_box(&a), black_box(&b)))
    });
    g.finish();
}

fn network(c: &mut Criterion) {
    let net = declare("net");
    configure(
        net,
        FaKind::NeuroNet,
        24,
        Elem::Float,
        1,
        Elem::Float,
        &[5.0],
    )
    .unwrap();
    let x = scan(0);
    let mut g = c.benchmark_group("net 24-5-1");
    set(net, Param::LearningFlag, 0.0).unwrap();
    g.bench_function("plain", |b| {
        b.iter(|| eval_floats(net, &FaInput::Floats(black_box(&x))).unwrap())
    });
    set(net, Param::LearningFlag, 1.0).unwrap();
    g.bench_function("with gradients", |b| {
        b.iter(|| eval_floats(net, &FaInput::Floats(black_box(&x))).unwrap())
    });
    g.finish();

    let mut g = c.benchmark_group("training 24-5-1");
    g.throughput(Throughput::Elements(1));
    let examples: Vec<Vec<Dual>> = (0..64).map(scan).collect();
    let mut k = 0;
    g.bench_function("FLOAT output", |b| {
        b.iter(|| {
            k = (k + 1) % examples.len();
            let y = eval_floats(net, &FaInput::Floats(&examples[k])).unwrap();
            train_to(&y[0], &0.3).unwrap();
        })
    });
    let pnet = declare("pnet");
    configure(
        pnet,
        FaKind::NeuroNet,
        24,
        Elem::Float,
        1,
        Elem::ProbFloat,
        &[5.0],
    )
    .unwrap();
    g.bench_function("PROBFLOAT output", |b| {
        b.iter(|| {
            k = (k + 1) % examples.len();
            let y = eval_prob_float(pnet, &FaInput::Floats(&examples[k])).unwrap();
            train_to(&y, &0.3).unwrap();
        })
    });
    g.finish();
}

fn short() -> Criterion {
    Criterion::default()
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(1))
        .sample_size(20)
}

criterion_group! {
    name = benches;
    config = short();
    targets = distribution_ops, network
}
criterion_main!(benches);
