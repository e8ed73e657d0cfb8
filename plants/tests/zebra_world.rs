//! The Zebra-Zero world's step allocates nothing: a rod squeezed and dragged, and a pen
//! in a moving human hand handed off, under the counting allocator.

use nalgebra::{Isometry3, Rotation3, Translation3, UnitQuaternion, Vector3};

use deft_plants::zebra::interface::{FingertipPose, Occluders};
use deft_plants::zebra::world::{
    HumanPath, ObjectConfig, PenConfig, RandomPath, RodConfig, WorldConfig, ZebraWorld,
};

mod counting_alloc;

use counting_alloc::allocations;

/// Fingertips of a vertical-axis tool at `origin`, jaws along `jaw`, `opening_m` apart.
fn tips(origin: Vector3<f64>, jaw: Vector3<f64>, opening_m: f64) -> [FingertipPose; 2] {
    [1.0, -1.0].map(|side: f64| {
        let x = -jaw * side;
        let z = Vector3::z();
        let r = Rotation3::from_basis_unchecked(&[x, z.cross(&x), z]);
        FingertipPose {
            tip_in_base: Isometry3::from_parts(
                Translation3::from(origin + jaw * side * (0.5 * opening_m + 0.0254)),
                UnitQuaternion::from_rotation_matrix(&r),
            ),
            linear_velocity_m_s: Vector3::new(0.0, 0.0, 0.001),
            angular_velocity_rad_s: Vector3::new(0.0, 0.0, 0.01),
        }
    })
}

#[test]
fn the_world_step_does_not_allocate() {
    let mut pen = PenConfig::default();
    pen.human.path = HumanPath::Random(RandomPath::default());
    let worlds = [
        (
            ObjectConfig::Rod(RodConfig::default()),
            Vector3::new(0.39, 0.0, 0.2),
            Vector3::y(),
            0.009,
        ),
        (
            ObjectConfig::Pen(pen),
            Vector3::new(0.4, 0.0, 0.2),
            Vector3::x(),
            0.006,
        ),
    ];
    for (object, centre, jaw, opening) in worlds {
        let mut world = ZebraWorld::new(&WorldConfig {
            object: Some(object),
            ..WorldConfig::default()
        })
        .unwrap();
        world.reset(3);
        let mut truth = deft_framework::GroundTruth::default();
        let mut occluders = Occluders::new();
        assert!(allocations() > 0, "the counter sees the world being built");
        let before = allocations();
        let mut t_ns = 0;
        for k in 0..4000 {
            let drift = Vector3::new(0.0, 0.0, 1e-6 * k as f64);
            let grip = tips(centre + drift, jaw, opening);
            world.step(t_ns, 0.0005, &grip);
            world.truth(&mut truth);
            world.features();
            occluders.clear();
            world.occluders(&mut occluders);
            t_ns += 500_000;
        }
        assert_eq!(allocations() - before, 0, "the step allocated");
        assert!(
            truth.contact_force_n.iter().all(|f| *f > 0.5),
            "{:?}",
            truth.contact_force_n
        );
    }
}
