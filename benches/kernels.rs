//! Criterion benchmarks of the step's stages on a fixed-seed bulk packing:
//! the pair forces, the neighbour-list rebuild (with the cell sort) and a whole step.
//! Throughput targets are checked with `thirdbody bench`; these track the kernels.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use thirdbody::config::SceneConfig;
use thirdbody::scene::{build_scene, GeneratePackings};

const BULK: &str = r#"
version = 1
name = "bench-bulk"
seed = 42
[material]
strength = 0.1
critical_length = 0.1
[bulk]
size = [0.2, 0.2, 0.03]
agitation = 0.01
"#;

fn kernels(c: &mut Criterion) {
    let config = SceneConfig::parse(BULK, "bench", &[]).expect("bench scene");
    let scene = build_scene(&config, &mut GeneratePackings, &mut |_| {}).expect("packing");
    let n = scene.sim.len() as u64;
    let mut group = c.benchmark_group("bulk");
    group.throughput(Throughput::Elements(n));
    let mut sim = scene.sim.clone();
    group.bench_function("forces", |b| b.iter(|| sim.evaluate_forces()));
    let mut sim = scene.sim.clone();
    group.bench_function("rebuild", |b| b.iter(|| sim.rebuild()));
    let mut sim = scene.sim.clone();
    group.bench_function("step", |b| b.iter(|| sim.step().expect("stable")));
    group.finish();
}

criterion_group!(benches, kernels);
criterion_main!(benches);
