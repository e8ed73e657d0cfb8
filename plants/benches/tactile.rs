//! Synthesising tactile array frames, measured with criterion (target: ≤ 5 µs a frame).
//!
//! * `tactile/load_pin`: [`TactileArray::load`] for the §3.4 pin (1.6 mm tip, 7 load
//!   points) with shear: the noise-free pressure at every taxel.
//! * `tactile/load_flat`: the same for a flat face along the axis (a line contact: 3
//!   strips across, 2 ends each).
//! * `tactile/load_two`: two contacts at once.
//! * `tactile/scan`: a whole scan as the sensor takes it: load, electronics (noise for
//!   64 taxels, conversion) and calibration, giving a `TactileFrame`.
//! * `tactile/noise_64_draws`: the 64 Gaussian draws of one scan's electrical noise
//!   alone ([`NoiseSource::gaussian`]), which dominate `scan`.
//! * `tactile/step_sampling`: [`TactileSensor::step`] with a scan due on every call,
//!   plus `read`: the cost on a physics step that samples.
//! * `tactile/step_held`: `step` and `read` on a physics step with no scan due.
//!
//! Before measuring, the bench counts heap allocations made by `load`, `step` and `read`
//! over a simulated second (they must be none) and prints the count.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use deft_plants::noise::NoiseSource;
use deft_plants::sensors::tactile::{
    ContactShape, TactileArray, TactileArrayConfig, TactileContact, TactileSensor,
};

#[path = "../tests/counting_alloc/mod.rs"]
mod counting_alloc;

use counting_alloc::allocations;

fn pin() -> TactileContact {
    TactileContact::normal(-3e-3, 0.4e-3, 2.0, ContactShape::sphere(0.0016)).with_shear(0.6, 0.1)
}

fn flat() -> TactileContact {
    TactileContact::normal(1.2e-3, 0.0, 3.0, ContactShape::flat(0.02)).with_shear(-0.4, 0.0)
}

fn count_allocations(sensor: &mut TactileSensor, array: &TactileArray) -> usize {
    let before = allocations();
    let contacts = [pin()];
    // One simulated second at a 1 ms physics step: 30 scans, 1000 steps and reads.
    for k in 0..1000u64 {
        sensor.step(k * 1_000_000, &contacts);
        black_box(sensor.read());
        black_box(array.load(&contacts));
    }
    allocations() - before
}

fn tactile(c: &mut Criterion) {
    let config = TactileArrayConfig::default();
    let array = TactileArray::new(&config).unwrap();
    let mut sensor = TactileSensor::with_array(array.clone(), 1, 1).unwrap();
    sensor.reset(1);
    let allocations = count_allocations(&mut sensor, &array);
    println!("tactile: heap allocations in 1000 step + read + load calls: {allocations}");

    let mut group = c.benchmark_group("tactile");
    let one_pin = [pin()];
    let one_flat = [flat()];
    let two = [pin(), flat()];
    group.bench_function("load_pin", |b| b.iter(|| array.load(black_box(&one_pin))));
    group.bench_function("load_flat", |b| b.iter(|| array.load(black_box(&one_flat))));
    group.bench_function("load_two", |b| b.iter(|| array.load(black_box(&two))));
    group.bench_function("scan", |b| b.iter(|| sensor.scan(black_box(&one_pin))));
    let mut noise = NoiseSource::new(1, 1);
    group.bench_function("noise_64_draws", |b| {
        b.iter(|| {
            let mut sum = 0.0;
            for _ in 0..64 {
                sum += noise.gaussian(black_box(0.003));
            }
            sum
        })
    });

    let period = sensor.rate().period_ns;
    let mut now = 0;
    sensor.reset(2);
    group.bench_function("step_sampling", |b| {
        b.iter(|| {
            sensor.step(now, black_box(&one_pin));
            now += period;
            sensor.read()
        })
    });
    sensor.reset(3);
    sensor.step(0, &one_pin);
    let mut now = 0;
    group.bench_function("step_held", |b| {
        b.iter(|| {
            // Stay within the first scan period: never due.
            now = (now + 1) % (period - 1) + 1;
            sensor.step(now, black_box(&one_pin));
            sensor.read()
        })
    });
    group.finish();
}

criterion_group!(benches, tactile);
criterion_main!(benches);
