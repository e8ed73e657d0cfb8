//! What the object can rest on or be pushed into: the table (a half-plane) and the
//! slot's parallels (rectangles, fixed in base). Contacts are found per vertex both
//! ways: each of the object's vertices (or rounding centres) against each shape, and
//! each shape's corners against each of the object's parts. A face lying on a face then
//! touches at its two ends (two-point support, no rocking), and a corner meeting a face
//! (the slot's mouth edge on the peg's side, the peg's chamfer on a wall) is a contact
//! whichever body owns the corner.

use nalgebra::{Isometry2, Vector2};

use super::config::{ContactLaw, SlotConfig, TableConfig};
use super::outline::{Outline, SurfacePoint};

/// An axis-aligned box in base, m.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    /// Lower corner.
    pub min_m: Vector2<f64>,
    /// Upper corner.
    pub max_m: Vector2<f64>,
}

impl Aabb {
    /// The empty box (it overlaps nothing).
    pub fn empty() -> Aabb {
        Aabb {
            min_m: Vector2::repeat(f64::INFINITY),
            max_m: Vector2::repeat(f64::NEG_INFINITY),
        }
    }

    /// Grows the box to hold the disc at `centre_m` of `radius_m`.
    pub fn grow(&mut self, centre_m: &Vector2<f64>, radius_m: f64) {
        let r = Vector2::repeat(radius_m);
        self.min_m = self.min_m.inf(&(centre_m - r));
        self.max_m = self.max_m.sup(&(centre_m + r));
    }

    /// Whether the two boxes overlap (touching counts).
    pub fn overlaps(&self, other: &Aabb) -> bool {
        self.min_m.x <= other.max_m.x
            && other.min_m.x <= self.max_m.x
            && self.min_m.y <= other.max_m.y
            && other.min_m.y <= self.max_m.y
    }

    /// Whether the point is in the box.
    pub fn contains(&self, p_m: &Vector2<f64>) -> bool {
        self.min_m.x <= p_m.x
            && p_m.x <= self.max_m.x
            && self.min_m.y <= p_m.y
            && p_m.y <= self.max_m.y
    }
}

/// One fixed shape of the environment, in base.
#[derive(Clone, Debug, PartialEq)]
pub enum EnvShape {
    /// Solid below `height_m` along base x (the table).
    Table {
        /// Surface height, base x, m.
        height_m: f64,
    },
    /// A convex solid (a parallel).
    Solid(Outline),
}

impl EnvShape {
    /// The nearest surface point to `p_m` (base).
    pub fn query(&self, p_m: &Vector2<f64>) -> SurfacePoint {
        match self {
            EnvShape::Table { height_m } => SurfacePoint {
                distance_m: p_m.x - height_m,
                point_m: Vector2::new(*height_m, p_m.y),
                normal: Vector2::x(),
            },
            EnvShape::Solid(outline) => outline.query(p_m),
        }
    }

    /// The nearest surface point to a disc at `p_m` of `radius_m` if it overlaps the
    /// shape, else `None`.
    pub fn overlap(&self, p_m: &Vector2<f64>, radius_m: f64) -> Option<SurfacePoint> {
        match self {
            EnvShape::Table { .. } => {
                let sp = self.query(p_m);
                (sp.distance_m < radius_m).then_some(sp)
            }
            EnvShape::Solid(outline) => outline.overlap(p_m, radius_m),
        }
    }

    /// The corners that can press into the object (none for the table).
    pub fn vertices_m(&self) -> &[Vector2<f64>] {
        match self {
            EnvShape::Table { .. } => &[],
            EnvShape::Solid(outline) => outline.vertices_m(),
        }
    }

    fn aabb(&self) -> Aabb {
        match self {
            EnvShape::Table { height_m } => Aabb {
                min_m: Vector2::new(f64::NEG_INFINITY, f64::NEG_INFINITY),
                max_m: Vector2::new(*height_m, f64::INFINITY),
            },
            EnvShape::Solid(outline) => {
                let mut b = Aabb::empty();
                for v in outline.vertices_m() {
                    b.grow(v, outline.radius_m());
                }
                b
            }
        }
    }
}

/// Which part of the environment a shape belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EnvPart {
    /// The table.
    Table,
    /// One of the slot's walls.
    SlotWall,
    /// The slot's floor.
    SlotFloor,
}

/// The fixed shapes with their contact laws and bounding boxes.
#[derive(Clone, Debug, PartialEq)]
pub struct Environment {
    /// The shapes, base.
    pub shapes: Vec<EnvShape>,
    /// What each shape is.
    pub parts: Vec<EnvPart>,
    /// Each shape's contact law with the object.
    pub laws: Vec<ContactLaw>,
    /// Each shape's bounding box.
    pub aabbs: Vec<Aabb>,
    /// Every corner of every shape, with its shape's index.
    pub corners: Vec<(Vector2<f64>, usize)>,
}

/// The slot's rectangles in base: the two walls (left at −y, right at +y, seen from
/// above with base x up) and the optional floor, from the config.
pub fn slot_solids(slot: &SlotConfig) -> Vec<(EnvPart, Outline)> {
    let slot_in_base = Isometry2::new(slot.mouth_centre_in_base_m, slot.tilt_rad);
    let size = |v: f64| {
        if v.is_finite() {
            v.abs().max(1e-9)
        } else {
            1e-9
        }
    };
    let half_wall = Vector2::new(0.5 * size(slot.depth_m), 0.5 * size(slot.wall_thickness_m));
    let wall_y = 0.5 * (slot.gap_m + slot.wall_thickness_m);
    let mut out = Vec::with_capacity(3);
    for side in [-1.0, 1.0] {
        let centre = Isometry2::new(Vector2::new(-0.5 * slot.depth_m, side * wall_y), 0.0);
        let Some(wall) = Outline::rectangle(half_wall) else {
            continue;
        };
        out.push((
            EnvPart::SlotWall,
            wall.transformed(&(slot_in_base * centre)),
        ));
    }
    if slot.floor {
        // The lower parallel under the gap, as thick as a wall, its top the slot's floor.
        let half = Vector2::new(
            0.5 * size(slot.wall_thickness_m),
            0.5 * size(slot.gap_m) + size(slot.wall_thickness_m),
        );
        let centre = Isometry2::new(
            Vector2::new(-slot.depth_m - 0.5 * slot.wall_thickness_m, 0.0),
            0.0,
        );
        if let Some(floor) = Outline::rectangle(half) {
            out.push((
                EnvPart::SlotFloor,
                floor.transformed(&(slot_in_base * centre)),
            ));
        }
    }
    out
}

impl Environment {
    /// The environment of a checked config.
    pub fn new(table: Option<&TableConfig>, slot: Option<&SlotConfig>) -> Environment {
        let mut env = Environment {
            shapes: Vec::new(),
            parts: Vec::new(),
            laws: Vec::new(),
            aabbs: Vec::new(),
            corners: Vec::new(),
        };
        if let Some(table) = table {
            env.push(
                EnvPart::Table,
                EnvShape::Table {
                    height_m: table.height_m,
                },
                table.contact,
            );
        }
        if let Some(slot) = slot {
            for (part, outline) in slot_solids(slot) {
                env.push(part, EnvShape::Solid(outline), slot.contact);
            }
        }
        env
    }

    fn push(&mut self, part: EnvPart, shape: EnvShape, law: ContactLaw) {
        let index = self.shapes.len();
        self.corners
            .extend(shape.vertices_m().iter().map(|v| (*v, index)));
        self.aabbs.push(shape.aabb());
        self.shapes.push(shape);
        self.parts.push(part);
        self.laws.push(law);
    }
}
