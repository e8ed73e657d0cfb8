//! The tactile array's mechanics: true contacts in, the pressure each taxel reads out
//! (noise-free, before the electronics).
//!
//! A frame is built in three steps:
//!
//! 1. **Patch** ([`super::contact`]): each contact's normal force is spread over its
//!    Hertz patch (or line), and its shear over the same points.
//! 2. **Spreading through the skin** ([`super::kernel`]): every load point reaches every
//!    taxel through the half-space kernels, averaged over the taxel's cell, so a load
//!    between two taxels reads on both. The shear kernel is scaled by
//!    [`TactileArrayConfig::shear_response_factor`]: the sensor responds to shear much
//!    less than a half space would (Fig 3.4b).
//! 3. **Copper strips**: the strips joining the elements are much stiffer than the
//!    rubber. They (a) carry a fraction
//!    ([`TactileArrayConfig::strip_crosstalk_fraction`]) of each taxel's reading to the
//!    rest of its row and column strips, and (b) carry part of the shear along their
//!    length away from the contact ([`TactileArrayConfig::strip_shear_pickup`]), where
//!    it presses on the elements: a spurious, roughly uniform reading along the strips
//!    under the contact, in proportion to the shear along them, and a small fraction of
//!    the contact's peak. §3.2.2: "small but significant measurements are found many
//!    cells away from the contact location"; this is what biases the plain centroid
//!    under shear (Table 3.1) while the thresholded centroid and the peak, which ignore
//!    small readings, are unaffected. Strips running along the arc (the columns of the
//!    frame) carry the arc shear, strips running along the axis (the rows) the axial
//!    shear, each in proportion to how much of the contact's normal load lies under it.
//!
//! The rubber layer is treated as flat, unrolled at the sensor radius: it is thin
//! (2.4 mm) compared with the fingertip's radius (15.7 mm), and positions along the arc
//! are measured at the sensor radius, so the only curvature effects kept are the
//! fingertip's curvature in the Hertz patch and the scaling of arc lengths between the
//! outer and the sensor surface.

use std::sync::Arc;

use deft_framework::TactileFrame;

use super::config::{COLS, ROWS, TactileArrayConfig, TactileConfigError, TaxelMap};
use super::contact::{
    ContactPatch, ContactShape, DISC_RULE, STRIP_RULE, TactileContact, hertz_patch,
};
use super::imperfections::TaxelOffsets;
use super::kernel::{Along, KernelTables};

/// The mechanics of one tactile array fingertip. Cheap to clone: clones share the
/// response tables (as do arrays built from equal geometry).
#[derive(Clone, Debug)]
pub struct TactileArray {
    config: TactileArrayConfig,
    tables: Arc<KernelTables>,
    /// Contact modulus of a rigid object on the skin, Pa.
    e_star_pa: f64,
    /// Sensor radius over outer radius: arc lengths on the outer surface to the sensor's.
    arc_scale: f64,
}

impl TactileArray {
    /// The array `config` describes (its response tables are built here, once per
    /// geometry in the process: a few milliseconds).
    pub fn new(config: &TactileArrayConfig) -> Result<Self, TactileConfigError> {
        config.validate()?;
        let tables = KernelTables::shared(
            config.pitch_m,
            config.skin_thickness_m,
            config.sensor_poisson_ratio,
        );
        Ok(TactileArray {
            config: *config,
            tables,
            e_star_pa: config.skin_modulus_pa / (1.0 - config.skin_poisson_ratio.powi(2)),
            arc_scale: config.sensor_radius_m() / config.outer_radius_m(),
        })
    }

    /// The array's configuration.
    pub fn config(&self) -> &TactileArrayConfig {
        &self.config
    }

    /// The Hertz patch `contact` makes on the outer surface.
    pub fn patch(&self, contact: &TactileContact) -> ContactPatch {
        hertz_patch(contact, self.config.outer_radius_m(), self.e_star_pa)
    }

    /// The pressure each taxel reads under `contacts`, Pa, noise-free: what a perfectly
    /// calibrated sensor would report. Contacts that do not press (see
    /// [`TactileContact::normal_force_n`]) or have an invalid shape are skipped.
    /// Allocates nothing.
    pub fn load(&self, contacts: &[TactileContact]) -> TaxelMap {
        self.load_with(contacts, &TaxelOffsets::ZERO)
    }

    /// As [`Self::load`], with each taxel's true centre `offsets` off its grid point
    /// (a unit's placement errors). Allocates nothing.
    pub fn load_with(&self, contacts: &[TactileContact], offsets: &TaxelOffsets) -> TaxelMap {
        let mut local = [[0.0; COLS]; ROWS];
        let mut pickup = [[0.0; COLS]; ROWS];
        let offsets = (!offsets.is_zero()).then_some(offsets);
        for contact in contacts.iter().filter(|c| c.is_loading()) {
            self.add_contact(contact, offsets, &mut local, &mut pickup);
        }
        let mut out = self.spread_along_strips(&local);
        for (row, add) in out.iter_mut().zip(&pickup) {
            for (v, a) in row.iter_mut().zip(add) {
                *v += a;
            }
        }
        out
    }

    /// The response without the copper strips' effects (steps 1 and 2 of the module
    /// docs): the elastic half space with scaled shear.
    pub fn local_load(&self, contacts: &[TactileContact]) -> TaxelMap {
        let mut local = [[0.0; COLS]; ROWS];
        let mut pickup = [[0.0; COLS]; ROWS];
        for contact in contacts.iter().filter(|c| c.is_loading()) {
            self.add_contact(contact, None, &mut local, &mut pickup);
        }
        local
    }

    /// `pressure_pa` as a frame of this array's geometry.
    pub fn frame(&self, pressure_pa: TaxelMap) -> TactileFrame {
        TactileFrame {
            pressure_pa,
            pitch_m: self.config.pitch_m,
            radius_m: self.config.sensor_radius_m(),
            taxel_area_m2: self.config.taxel_area_m2(),
        }
    }

    fn add_contact(
        &self,
        c: &TactileContact,
        offsets: Option<&TaxelOffsets>,
        local: &mut TaxelMap,
        pickup: &mut TaxelMap,
    ) {
        let mut normal = [[0.0; COLS]; ROWS];
        let mut shear = [[0.0; COLS]; ROWS];
        let s = self.config.shear_response_factor;
        let forces = [c.normal_force_n, s * c.shear_arc_n, s * c.shear_axial_n];
        let tables = &self.tables;
        // One load point, on the exact grid in one block pass, or taxel by taxel at
        // the taxels' true positions.
        let add = |along: Along,
                   x: f64,
                   y: f64,
                   f: [f64; 3],
                   normal: &mut TaxelMap,
                   shear: &mut TaxelMap| match offsets {
            None => tables.add(along, x, y, f, normal, shear),
            Some(o) => tables.add_shifted(along, x, y, f, &o.arc_m, &o.axial_m, normal, shear),
        };
        match (c.shape, self.patch(c)) {
            (
                ContactShape::Point { .. },
                ContactPatch::Ellipse {
                    semi_arc_m,
                    semi_axial_m,
                    ..
                },
            ) => {
                let semi_arc = semi_arc_m * self.arc_scale;
                for &(xi, eta, w) in &DISC_RULE {
                    let x = c.arc_m + xi * semi_arc;
                    let y = c.axial_m + eta * semi_axial_m;
                    let f = forces.map(|f| w * f);
                    add(Along::Point, x, y, f, &mut normal, &mut shear);
                }
            }
            (
                ContactShape::Line { .. },
                ContactPatch::Strip {
                    half_width_m,
                    length_m,
                    ..
                },
            ) => {
                let half_width = half_width_m * self.arc_scale;
                let (y0, y1) = (c.axial_m - 0.5 * length_m, c.axial_m + 0.5 * length_m);
                for &(xi, w) in &STRIP_RULE {
                    let x = c.arc_m + xi * half_width;
                    let f = forces.map(|f| w * f / length_m);
                    add(Along::Cumulative, x, y0, f, &mut normal, &mut shear);
                    add(
                        Along::Cumulative,
                        x,
                        y1,
                        f.map(|f| -f),
                        &mut normal,
                        &mut shear,
                    );
                }
            }
            // `hertz_patch` returns the patch of the contact's own shape.
            _ => return,
        }

        // The strips under the contact, weighted by its (positive) normal load there.
        let mut col_load = [0.0; COLS];
        let mut row_load = [0.0; ROWS];
        for (i, row) in normal.iter().enumerate() {
            for (j, &v) in row.iter().enumerate() {
                let v = v.max(0.0);
                col_load[j] += v;
                row_load[i] += v;
            }
        }
        // Only the part of the contact over the array loads its strips (they end at its
        // edge), so the pickup fades as a contact leaves the array.
        let total: f64 = col_load.iter().sum();
        let area = self.config.taxel_area_m2();
        let (along_arc, along_axis) = if total > 0.0 {
            let on_array = (total * area / c.normal_force_n).min(1.0);
            let k = self.config.strip_shear_pickup * on_array / (total * area);
            (
                k * c.shear_arc_n.abs() / ROWS as f64,
                k * c.shear_axial_n.abs() / COLS as f64,
            )
        } else {
            (0.0, 0.0)
        };
        for i in 0..ROWS {
            for j in 0..COLS {
                local[i][j] += normal[i][j] + shear[i][j];
                pickup[i][j] += along_arc * col_load[j] + along_axis * row_load[i];
            }
        }
    }

    /// Each taxel keeps `1 − 2α` of its reading and gives `α` to the other taxels of its
    /// row strip and `α` to those of its column strip, evenly.
    fn spread_along_strips(&self, local: &TaxelMap) -> TaxelMap {
        let alpha = self.config.strip_crosstalk_fraction;
        let mut row_sum = [0.0; ROWS];
        let mut col_sum = [0.0; COLS];
        for (i, row) in local.iter().enumerate() {
            for (j, &v) in row.iter().enumerate() {
                row_sum[i] += v;
                col_sum[j] += v;
            }
        }
        let to_row = alpha / (COLS as f64 - 1.0);
        let to_col = alpha / (ROWS as f64 - 1.0);
        let mut out = [[0.0; COLS]; ROWS];
        for i in 0..ROWS {
            for j in 0..COLS {
                let v = local[i][j];
                out[i][j] =
                    (1.0 - 2.0 * alpha) * v + to_row * (row_sum[i] - v) + to_col * (col_sum[j] - v);
            }
        }
        out
    }
}
