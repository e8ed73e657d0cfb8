//! The planar hand's world, measured with criterion (target: about 1 µs a step).
//!
//! * `hand_world/peg_in_slot_held`: [`World::step`] with the peg held by two point tips
//!   inside the slot at 10 µm clearance, tilted 4.6° and touching both walls (the
//!   insertion's worst case: two tip contacts, wall and corner contacts, stick and slip).
//! * `hand_world/peg_free_two_tips`: the same grip above the slot (no wall contacts).
//! * `hand_world/block_on_table`: the block resting on the table, tips away.
//!
//! Before measuring, the bench counts heap allocations made by `step` over a simulated
//! second (they must be none) and prints the count.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use deft_plants::hand::tip::{TipState, TipSurface};
use deft_plants::hand::world::{HumanConfig, HumanMotion, World, WorldConfig};
use nalgebra::{Isometry2, Rotation2, Vector2};

#[path = "../tests/counting_alloc/mod.rs"]
mod counting_alloc;

use counting_alloc::allocations;

const DT: f64 = 2e-4;

fn point_tip() -> TipSurface {
    TipSurface {
        radius_m: 0.002,
        normal_stiffness_n_m: 5000.0,
        normal_damping_n_s_m: 5.0,
        tangential_stiffness_n_m: 3000.0,
        friction_coefficient: 1.0,
    }
}

/// Tips squeezing the handle at 1 N, at the handle's current pose.
fn grip(world: &World) -> [TipState; 2] {
    let pose = world.object_pose();
    let y = 0.01 + 0.002 - 1.0 / 5000.0;
    [1.0, -1.0].map(|side| TipState {
        centre_m: (pose * nalgebra::Point2::new(0.0, side * y)).coords,
        velocity_m_s: Vector2::zeros(),
    })
}

/// The peg pushed 12 mm into a 4.6° slot by the human, off by 1°: resting on both walls.
fn peg_in_slot() -> World {
    let tilt = 4.6f64.to_radians();
    let mut config = WorldConfig::peg_insertion();
    let slot = config.slot.as_mut().unwrap();
    slot.tilt_rad = tilt;
    let axis = Rotation2::new(tilt) * Vector2::new(-1.0, 0.0);
    let held = slot.mouth_centre_in_base_m - axis * 0.05;
    config.human = Some(HumanConfig {
        presented_pose: Isometry2::new(held, tilt + 1f64.to_radians()),
        motion: Some(HumanMotion {
            start_s: 0.0,
            duration_s: 2.0,
            displacement_m: axis * 0.017,
            rotation_rad: 0.0,
        }),
        // Never let go: the bench measures the contacts, not the release.
        release_normal_force_n: 1e9,
        ..HumanConfig::default()
    });
    let mut world = World::new(&config);
    let tips = [TipState {
        centre_m: Vector2::new(1.0, 1.0),
        velocity_m_s: Vector2::zeros(),
    }; 2];
    for _ in 0..(2.5 / DT) as usize {
        world.step(DT, &tips, &[point_tip(); 2]);
    }
    world
}

fn count_allocations(world: &mut World, tips: &[TipState; 2]) -> usize {
    let surfaces = [point_tip(); 2];
    let before = allocations();
    for _ in 0..(1.0 / DT) as usize {
        black_box(world.step(DT, tips, &surfaces));
    }
    allocations() - before
}

fn hand_world(c: &mut Criterion) {
    let surfaces = [point_tip(); 2];
    let mut in_slot = peg_in_slot();
    let tips = grip(&in_slot);
    let allocations = count_allocations(&mut in_slot.clone(), &tips);
    let contacts = {
        let mut w = in_slot.clone();
        w.step(DT, &tips, &surfaces);
        w.contacts().len()
    };
    println!(
        "hand_world: heap allocations in 5000 steps: {allocations}; contacts in the slot case: {contacts}"
    );

    let mut group = c.benchmark_group("hand_world");
    let start = in_slot.clone();
    let mut k = 0;
    group.bench_function("peg_in_slot_held", |b| {
        b.iter(|| {
            // Restart now and then so the state stays the loaded one measured.
            k += 1;
            if k % 20_000 == 0 {
                in_slot = start.clone();
            }
            in_slot.step(DT, black_box(&tips), black_box(&surfaces))
        })
    });
    let mut free = World::new(&WorldConfig::peg_insertion());
    let free_tips = grip(&free);
    group.bench_function("peg_free_two_tips", |b| {
        b.iter(|| free.step(DT, black_box(&free_tips), black_box(&surfaces)))
    });
    let mut block = World::new(&WorldConfig::default());
    let away = [TipState {
        centre_m: Vector2::new(1.0, 1.0),
        velocity_m_s: Vector2::zeros(),
    }; 2];
    group.bench_function("block_on_table", |b| {
        b.iter(|| block.step(DT, black_box(&away), black_box(&surfaces)))
    });
    group.finish();
}

criterion_group!(benches, hand_world);
criterion_main!(benches);
