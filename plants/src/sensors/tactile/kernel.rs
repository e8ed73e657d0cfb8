//! The elastic response at the sensing plane to a unit load on the skin surface,
//! averaged over a taxel's cell, tabulated once so that a frame costs a few table
//! look-ups per load point.
//!
//! # The model
//!
//! The skin is a linear elastic half space (Fearing 1990, Howe & Cutkosky 1993, and
//! Fig 3.4 of the thesis), and a taxel reads the vertical normal strain `ε_z` at depth
//! `d` (the skin thickness) below the surface. For a normal point force `P` at the
//! origin (Boussinesq) and a tangential one `Q` along +x (Cerruti), at horizontal offset
//! `(x, y)` from the force and `ρ² = x² + y² + d²`,
//!
//! ```text
//! ε_z = −(1+ν)/(2πE) · P · (3d³/ρ⁵ − 2νd/ρ³)
//! ε_z = −(1+ν)/(2πE) · Q · x · (3d²/ρ⁵ − 2ν/ρ³)
//! ```
//!
//! A taxel is calibrated with a uniform pressure (eq 3.1), under which the half space
//! strains by `ε_z = −p(1+ν)(1−2ν)/E`, so the reading in pascals is
//! `p = −ε_z · E/((1+ν)(1−2ν))`: the normal kernel below integrates to exactly 1 over
//! the plane, and a uniform pressure reads as itself. Both kernels are independent of
//! the modulus (it cancels) and depend on `ν`, the sensor's *effective* Poisson's ratio
//! (0.12 in Fig 3.4).
//!
//! Consequences worth knowing: the normal response is about 2.7 mm wide at half height
//! for `d` = 2.4 mm, so a point load lights a centre taxel (31 % of the force) and its
//! neighbours (11 % each); the `−2νd/ρ³` term makes the far field slightly tensile, so an
//! array of finite size sums to a few per cent more than the force (+6 % for a centred
//! point load on the default array); and the Cerruti term shifts the response towards
//! the shear, by about 0.3 mm in peak and 0.6 mm in centroid for a force inclined 30°.
//!
//! # The tables
//!
//! Each table holds, for offsets `(o_x, o_y)` = taxel centre − load point on a grid of
//! step `h = pitch/8` out to ±10 pitches, the kernel averaged over the taxel's
//! `pitch × pitch` cell (a midpoint rule on 16 × 16 sub-cells), for the three kinds of
//! load: normal, shear along the arc (x), shear along the axis (y). A second set holds
//! the same integrated along `o_y` from −∞ (for uniform line loads along the axis, which
//! then cost two look-ups, one per end). A load point's response is the bilinear blend of
//! four grid frames; because the taxel pitch is a whole number of steps, the blend
//! weights are the same for all 64 taxels, and the tables are laid out so that each of
//! the four frames is 8 contiguous rows of 8 values.

use std::sync::{Arc, Mutex, OnceLock, Weak};

use super::config::{COLS, ROWS, TaxelMap};

/// Table steps per taxel pitch (even, so that taxel centres fall on the grid).
const STEPS_PER_PITCH: usize = 8;
/// Half-range of tabulated offsets, pitches. At 10 pitches (20 mm) the normal kernel is
/// 1.5 × 10⁻⁴ of its peak.
const HALF_RANGE_PITCHES: usize = 10;
/// Fine sub-cells per table step used for the taxel-area average.
const SUB: usize = 2;

/// What a table entry integrates along the axial offset.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Along {
    /// The point response: zero outside the table.
    Point,
    /// The cumulative response `∫₋∞^{o_y}`: zero below the table, saturated above it.
    Cumulative,
}

impl Along {
    /// The table row for axial grid index `gy` of a grid `n_grid` long, or `None` where
    /// the response is zero: a point response off the table either side, a cumulative
    /// one below it (above it, the cumulative response saturates at the last row).
    fn grid_row(self, gy: i64, n_grid: i64) -> Option<i64> {
        match self {
            Along::Point => (0..n_grid).contains(&gy).then_some(gy),
            Along::Cumulative => (gy >= 0).then(|| gy.min(n_grid - 1)),
        }
    }
}

/// One kind-planar table: `planes[kind][index]`, index `((rx·m + ry)·q + qx)·q + qy`
/// for grid point `(kx, ky) = (qx·m + rx, qy·m + ry)`.
#[derive(Debug)]
struct Table {
    planes: [Vec<f64>; 3],
    /// The same values by grid point, row-major (`gx · n_grid + gy`), the three kinds
    /// side by side: the taxel-by-taxel path reads all three kinds of one grid point
    /// and its axial neighbour, one or two cache lines, where the planes' block layout
    /// (made for the whole-array pass) spreads them over six.
    by_grid: Vec<[f64; 3]>,
}

/// The taxel response tables for one (pitch, depth, Poisson's ratio).
#[derive(Debug)]
pub(crate) struct KernelTables {
    /// Grid step, m.
    step_m: f64,
    /// Blocks of `STEPS_PER_PITCH` grid points per axis.
    blocks: usize,
    /// Grid index of taxel 0's offset from a load at the origin, steps.
    origin_steps: f64,
    point: Table,
    line: Table,
}

/// Identifies a set of tables: the bit patterns of (pitch, depth, ν).
type Key = [u64; 3];

/// The tables alive in the process, by geometry.
type Cache = Mutex<Vec<(Key, Weak<KernelTables>)>>;

impl KernelTables {
    /// The tables for `pitch_m`, `depth_m` and Poisson's ratio `nu`, shared with every
    /// other array of the same geometry in the process (built on first use).
    pub(crate) fn shared(pitch_m: f64, depth_m: f64, nu: f64) -> Arc<KernelTables> {
        static CACHE: OnceLock<Cache> = OnceLock::new();
        let key = [pitch_m.to_bits(), depth_m.to_bits(), nu.to_bits()];
        let mut cache = CACHE
            .get_or_init(|| Mutex::new(Vec::new()))
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner());
        cache.retain(|(_, weak)| weak.strong_count() > 0);
        if let Some(tables) = cache
            .iter()
            .find(|(k, _)| *k == key)
            .and_then(|(_, weak)| weak.upgrade())
        {
            return tables;
        }
        let tables = Arc::new(KernelTables::build(pitch_m, depth_m, nu));
        cache.push((key, Arc::downgrade(&tables)));
        tables
    }

    fn build(pitch_m: f64, depth_m: f64, nu: f64) -> KernelTables {
        let m = STEPS_PER_PITCH;
        let half = HALF_RANGE_PITCHES * m;
        let blocks = (2 * half + 1).div_ceil(m);
        let n_grid = blocks * m;
        let h = pitch_m / m as f64;
        let e = h / SUB as f64;
        // Sub-cells per taxel side, and the fine grid: sub-cell n spans
        // [(n − off)·e, (n − off + 1)·e] with off chosen so that grid point k's taxel cell
        // [(k − half)·h − pitch/2, … + pitch/2] starts at sub-cell SUB·k.
        let per_taxel = SUB * m;
        let off = SUB * half + per_taxel / 2;
        let n_fine = SUB * (n_grid - 1) + per_taxel;
        let mid = |n: usize| (n as f64 + 0.5 - off as f64) * e;

        // Kernels per unit force, per m², as pressure readings (see the module docs).
        let norm = 1.0 / (2.0 * std::f64::consts::PI * (1.0 - 2.0 * nu));
        let d = depth_m;
        let kernels = |x: f64, y: f64| -> [f64; 3] {
            let rho2 = x * x + y * y + d * d;
            let inv_rho = 1.0 / rho2.sqrt();
            let inv_rho3 = inv_rho * inv_rho * inv_rho;
            let inv_rho5 = inv_rho3 * inv_rho * inv_rho;
            let normal = norm * (3.0 * d * d * d * inv_rho5 - 2.0 * nu * d * inv_rho3);
            let shear = norm * (3.0 * d * d * inv_rho5 - 2.0 * nu * inv_rho3);
            [normal, x * shear, y * shear]
        };

        // Average over the taxel's extent along x: kx[kind][gx · n_fine + fy].
        let mut along_x: [Vec<f64>; 3] = std::array::from_fn(|_| vec![0.0; n_grid * n_fine]);
        let mut column = vec![[0.0; 3]; n_fine];
        for fy in 0..n_fine {
            let y = mid(fy);
            for (fx, value) in column.iter_mut().enumerate() {
                *value = kernels(mid(fx), y);
            }
            for gx in 0..n_grid {
                let cells = &column[SUB * gx..SUB * gx + per_taxel];
                for (kind, plane) in along_x.iter_mut().enumerate() {
                    let sum: f64 = cells.iter().map(|v| v[kind]).sum();
                    plane[gx * n_fine + fy] = sum / per_taxel as f64;
                }
            }
        }

        // Along y: the cell average for the point table, and the running integral of
        // the running integral (exact for the piecewise-constant sub-cell values) for the
        // cumulative one.
        let mut point = Table::zeros(n_grid);
        let mut line = Table::zeros(n_grid);
        let mut twice = vec![0.0; n_fine + 1];
        for (kind, plane) in along_x.iter().enumerate() {
            for gx in 0..n_grid {
                let row = &plane[gx * n_fine..(gx + 1) * n_fine];
                let (mut once, mut acc) = (0.0, 0.0);
                twice[0] = 0.0;
                for (n, value) in row.iter().enumerate() {
                    let next = once + e * value;
                    acc += 0.5 * e * (once + next);
                    once = next;
                    twice[n + 1] = acc;
                }
                for gy in 0..n_grid {
                    let cells = &row[SUB * gy..SUB * gy + per_taxel];
                    let index = Table::index(m, blocks, gx, gy);
                    point.planes[kind][index] = cells.iter().sum::<f64>() / per_taxel as f64;
                    line.planes[kind][index] =
                        (twice[SUB * gy + per_taxel] - twice[SUB * gy]) / pitch_m;
                }
            }
        }

        point.fill_by_grid(m, blocks);
        line.fill_by_grid(m, blocks);
        KernelTables {
            step_m: h,
            blocks,
            origin_steps: half as f64 - (ROWS as f64 - 1.0) / 2.0 * m as f64,
            point,
            line,
        }
    }

    /// Adds the response of the taxels to a load point at `(x_m, y_m)` (arc, axial, on
    /// the sensor surface) carrying `[normal, shear along arc, shear along axis]` forces
    /// `w` (N for [`Along::Point`], N/m for [`Along::Cumulative`]): the normal part to
    /// `normal`, the shear parts to `shear`.
    #[inline]
    pub(crate) fn add(
        &self,
        along: Along,
        x_m: f64,
        y_m: f64,
        w: [f64; 3],
        normal: &mut TaxelMap,
        shear: &mut TaxelMap,
    ) {
        let table = match along {
            Along::Point => &self.point,
            Along::Cumulative => &self.line,
        };
        let (cx, fx) = self.corner(x_m);
        let (cy, fy) = self.corner(y_m);
        let corners = [
            (cx, cy, (1.0 - fx) * (1.0 - fy)),
            (cx + 1, cy, fx * (1.0 - fy)),
            (cx, cy + 1, (1.0 - fx) * fy),
            (cx + 1, cy + 1, fx * fy),
        ];
        if self.in_block(cx) && self.in_block(cx + 1) && self.in_block(cy) && self.in_block(cy + 1)
        {
            let bases = corners.map(|(kx, ky, _)| {
                Table::index(STEPS_PER_PITCH, self.blocks, kx as usize, ky as usize)
            });
            let weights = corners.map(|(_, _, c)| w.map(|w| c * w));
            self.add_blocks(table, bases, weights, normal, shear);
        } else {
            for (kx, ky, c) in corners {
                if c != 0.0 {
                    self.add_clipped(table, along, kx, ky, w.map(|w| c * w), normal, shear);
                }
            }
        }
    }

    /// The response of taxel `(i, j)` alone to a load point at `(x_m, y_m)` relative to
    /// the taxel's nominal grid point (a taxel off its grid point sees the load shifted
    /// the other way): `[normal, shear along arc, shear along axis]` per unit force
    /// (per unit force per metre for [`Along::Cumulative`]).
    /// (The reference [`Self::add_shifted`] is tested against.)
    #[cfg(test)]
    pub(crate) fn taxel(&self, along: Along, x_m: f64, y_m: f64, i: usize, j: usize) -> [f64; 3] {
        let table = match along {
            Along::Point => &self.point,
            Along::Cumulative => &self.line,
        };
        self.interpolate(table, along, i, j, self.corner(x_m), self.corner(y_m))
    }

    /// Taxel `(i, j)`'s `[normal, shear along arc, shear along axis]` from `table`,
    /// bilinear between the four grid points around its offset, given as each axis's
    /// lower grid corner and the upper corner's weight ([`Self::corner`]); grid points
    /// off the table contribute nothing.
    #[inline]
    fn interpolate(
        &self,
        table: &Table,
        along: Along,
        i: usize,
        j: usize,
        (cx, fx): (i64, f64),
        (cy, fy): (i64, f64),
    ) -> [f64; 3] {
        let m = STEPS_PER_PITCH as i64;
        let n_grid = (self.blocks * STEPS_PER_PITCH) as i64;
        let mut out = [0.0; 3];
        for (kx, ky, c) in [
            (cx, cy, (1.0 - fx) * (1.0 - fy)),
            (cx + 1, cy, fx * (1.0 - fy)),
            (cx, cy + 1, (1.0 - fx) * fy),
            (cx + 1, cy + 1, fx * fy),
        ] {
            let gx = kx + i as i64 * m;
            if c == 0.0 || !(0..n_grid).contains(&gx) {
                continue;
            }
            let Some(gy) = along.grid_row(ky + j as i64 * m, n_grid) else {
                continue;
            };
            let Some(values) = table.by_grid.get((gx * n_grid + gy) as usize) else {
                continue;
            };
            for (o, v) in out.iter_mut().zip(values) {
                *o += c * v;
            }
        }
        out
    }

    /// Adds to every taxel `(i, j)` its response to a load point at `(x_m, y_m)`, the
    /// taxel's centre `arc_m[i][j]`, `axial_m[i][j]` off its grid point, carrying `w`
    /// (as [`Self::add`]): bit for bit what [`Self::taxel`] at the shifted point gives,
    /// `normal += w₀·r₀`, `shear += w₁·r₁ + w₂·r₂`. A row's grid corners are found
    /// first, in a loop without branches the compiler runs two taxels at a time, then
    /// looked up: the taxel-by-taxel path was a quarter of a hand-off's run time.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn add_shifted(
        &self,
        along: Along,
        x_m: f64,
        y_m: f64,
        w: [f64; 3],
        arc_m: &TaxelMap,
        axial_m: &TaxelMap,
        normal: &mut TaxelMap,
        shear: &mut TaxelMap,
    ) {
        let table = match along {
            Along::Point => &self.point,
            Along::Cumulative => &self.line,
        };
        for i in 0..ROWS {
            let mut tx = [0.0; COLS];
            let mut ty = [0.0; COLS];
            let shifts = arc_m[i].iter().zip(&axial_m[i]);
            for ((t_x, t_y), (arc, axial)) in tx.iter_mut().zip(ty.iter_mut()).zip(shifts) {
                *t_x = self.corner_steps(x_m - arc);
                *t_y = self.corner_steps(y_m - axial);
            }
            let fl_x = tx.map(floor_in_range);
            let fl_y = ty.map(floor_in_range);
            for j in 0..COLS {
                let x = (fl_x[j] as i64, tx[j] - fl_x[j]);
                let y = (fl_y[j] as i64, ty[j] - fl_y[j]);
                let out = self.interpolate(table, along, i, j, x, y);
                normal[i][j] += w[0] * out[0];
                shear[i][j] += w[1] * out[1] + w[2] * out[2];
            }
        }
    }

    /// The clamped grid position of taxel 0's offset from a load at `pos_m`, steps: the
    /// first half of [`Self::corner`].
    #[inline]
    fn corner_steps(&self, pos_m: f64) -> f64 {
        let t = self.origin_steps - pos_m / self.step_m;
        t.clamp(-1.0e6, 1.0e6)
    }

    /// Lower grid corner of taxel 0's offset from a load at `pos_m`, and the weight of
    /// the upper corner.
    #[inline]
    fn corner(&self, pos_m: f64) -> (i64, f64) {
        let t = self.origin_steps - pos_m / self.step_m;
        // Far outside the table the exact corner no longer matters: keep the integer
        // conversion in range.
        let t = t.clamp(-1.0e6, 1.0e6);
        let floor = floor_in_range(t);
        (floor as i64, t - floor)
    }

    /// Whether taxels 0..8 at grid index `k`, `k + m`, … all fall inside the table.
    #[inline]
    fn in_block(&self, k: i64) -> bool {
        k >= 0 && (k as usize) / STEPS_PER_PITCH + ROWS.max(COLS) <= self.blocks
    }

    /// The four corner frames of a bilinear blend, each 8 contiguous rows of 8 in every
    /// plane, weighted and added in one pass over the taxels.
    #[inline]
    fn add_blocks(
        &self,
        table: &Table,
        bases: [usize; 4],
        weights: [[f64; 3]; 4],
        normal: &mut TaxelMap,
        shear: &mut TaxelMap,
    ) {
        let q = self.blocks;
        let [pn, pa, px] = &table.planes;
        let row = |plane: &[f64], start: usize| -> [f64; COLS] {
            plane[start..start + COLS].try_into().unwrap_or([0.0; COLS])
        };
        let sheared = weights.iter().any(|w| w[1] != 0.0 || w[2] != 0.0);
        for i in 0..ROWS {
            let out_n = &mut normal[i];
            for (&base, w) in bases.iter().zip(&weights) {
                let r = row(pn, base + i * q);
                for j in 0..COLS {
                    out_n[j] += w[0] * r[j];
                }
            }
            if sheared {
                let out_s = &mut shear[i];
                for (&base, w) in bases.iter().zip(&weights) {
                    let (ra, rx) = (row(pa, base + i * q), row(px, base + i * q));
                    for j in 0..COLS {
                        out_s[j] += w[1] * ra[j] + w[2] * rx[j];
                    }
                }
            }
        }
    }

    /// The general case near and beyond the table's edge, taxel by taxel.
    #[allow(clippy::too_many_arguments)]
    #[cold]
    fn add_clipped(
        &self,
        table: &Table,
        along: Along,
        kx: i64,
        ky: i64,
        ww: [f64; 3],
        normal: &mut TaxelMap,
        shear: &mut TaxelMap,
    ) {
        let m = STEPS_PER_PITCH as i64;
        let n_grid = (self.blocks * STEPS_PER_PITCH) as i64;
        for i in 0..ROWS {
            let gx = kx + i as i64 * m;
            if !(0..n_grid).contains(&gx) {
                continue;
            }
            for j in 0..COLS {
                let Some(gy) = along.grid_row(ky + j as i64 * m, n_grid) else {
                    continue;
                };
                let index = Table::index(STEPS_PER_PITCH, self.blocks, gx as usize, gy as usize);
                normal[i][j] += ww[0] * table.planes[0][index];
                shear[i][j] += ww[1] * table.planes[1][index] + ww[2] * table.planes[2][index];
            }
        }
    }
}

/// `t.floor()` for `|t| ≤ 10⁶` (or NaN), bit for bit, without the call into libm that
/// `f64::floor` is on a target without SSE4.1's `roundsd`: the taxel-by-taxel path
/// takes two floors per taxel per load point, and the call was an eighth of its time.
/// In that range the truncation to `i64` is exact, and stepping down by one where it
/// rounded up (negative non-integers) is the floor; an integer (`-0.0` too) is its own.
#[inline]
fn floor_in_range(t: f64) -> f64 {
    // i32 holds ±10⁶, and SSE2 converts two f64 to i32 at once.
    let truncated = t as i32 as f64;
    if truncated == t {
        t
    } else if truncated > t {
        truncated - 1.0
    } else {
        truncated
    }
}

impl Table {
    fn zeros(n_grid: usize) -> Table {
        Table {
            planes: std::array::from_fn(|_| vec![0.0; n_grid * n_grid]),
            by_grid: Vec::new(),
        }
    }

    /// Copies the planes into [`Table::by_grid`] (once, when the tables are built).
    fn fill_by_grid(&mut self, m: usize, q: usize) {
        let n_grid = m * q;
        self.by_grid = (0..n_grid * n_grid)
            .map(|k| {
                let index = Table::index(m, q, k / n_grid, k % n_grid);
                [0, 1, 2].map(|kind| self.planes[kind][index])
            })
            .collect();
    }

    #[inline]
    fn index(m: usize, q: usize, kx: usize, ky: usize) -> usize {
        (((kx % m) * m + ky % m) * q + kx / m) * q + ky / m
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn zero() -> TaxelMap {
        [[0.0; COLS]; ROWS]
    }

    /// The kernel integrated by brute force over a taxel cell, for checking the tables.
    fn brute_normal(ox: f64, oy: f64, d: f64, nu: f64, pitch: f64) -> f64 {
        let n = 64;
        let mut sum = 0.0;
        for a in 0..n {
            for b in 0..n {
                let x = ox - pitch / 2.0 + (a as f64 + 0.5) * pitch / n as f64;
                let y = oy - pitch / 2.0 + (b as f64 + 0.5) * pitch / n as f64;
                let rho = (x * x + y * y + d * d).sqrt();
                sum += (3.0 * d.powi(3) / rho.powi(5) - 2.0 * nu * d / rho.powi(3))
                    / (2.0 * std::f64::consts::PI * (1.0 - 2.0 * nu));
            }
        }
        sum / (n * n) as f64
    }

    #[test]
    fn tables_match_a_brute_force_taxel_average() {
        let (pitch, d, nu) = (0.002, 0.0024, 0.12);
        let tables = KernelTables::shared(pitch, d, nu);
        for (x, y) in [(0.0, 0.0), (0.37e-3, -1.3e-3), (-4.1e-3, 2.2e-3)] {
            let (mut n, mut s) = (zero(), zero());
            tables.add(Along::Point, x, y, [1.0, 0.0, 0.0], &mut n, &mut s);
            for (i, j) in [(3, 3), (4, 4), (0, 7), (2, 5)] {
                let ox = (i as f64 - 3.5) * pitch - x;
                let oy = (j as f64 - 3.5) * pitch - y;
                let exact = brute_normal(ox, oy, d, nu, pitch);
                // Bilinear interpolation on a 0.25 mm grid of a response ~3 mm wide.
                assert!(
                    (n[i][j] - exact).abs() < 2e-3 * 0.31 / (pitch * pitch),
                    "({i},{j}) at ({x},{y}): {} vs {exact}",
                    n[i][j]
                );
            }
        }
    }

    #[test]
    fn cumulative_table_is_the_integral_of_the_point_table() {
        let tables = KernelTables::shared(0.002, 0.0024, 0.12);
        // A uniform line load along the whole axis from y0 to y1, by the cumulative table
        // and by many point loads.
        let (y0, y1, x) = (-3.0e-3, 4.5e-3, 0.6e-3);
        let (mut line, mut s) = (zero(), zero());
        tables.add(Along::Cumulative, x, y0, [1.0, 0.0, 0.0], &mut line, &mut s);
        tables.add(
            Along::Cumulative,
            x,
            y1,
            [-1.0, 0.0, 0.0],
            &mut line,
            &mut s,
        );
        let mut points = zero();
        let n = 300;
        let dy = (y1 - y0) / n as f64;
        for k in 0..n {
            let y = y0 + (k as f64 + 0.5) * dy;
            tables.add(Along::Point, x, y, [dy, 0.0, 0.0], &mut points, &mut s);
        }
        for i in 0..ROWS {
            for j in 0..COLS {
                assert!(
                    (line[i][j] - points[i][j]).abs() < 1e-3 * line[3][4].abs(),
                    "({i},{j}) {} vs {}",
                    line[i][j],
                    points[i][j]
                );
            }
        }
    }

    #[test]
    fn the_inline_floor_is_the_floor_bit_for_bit() {
        let mut values = vec![0.0, -0.0, 0.5, -0.5, 1.0, -1.0, 1.0e6, -1.0e6, 999_999.999];
        values.extend((0..2000).map(|k| (k as f64 - 1000.0) * 0.371_3 + 1.0e-9));
        values.extend([f64::EPSILON, -f64::EPSILON, -1.0 + f64::EPSILON / 2.0]);
        for t in values {
            assert_eq!(floor_in_range(t).to_bits(), t.floor().to_bits(), "{t}");
        }
        assert!(floor_in_range(f64::NAN) as i64 == f64::NAN.floor() as i64);
    }

    /// The row-at-a-time shifted path adds what taxel-by-taxel look-ups add, bit for bit,
    /// for points on, near and beyond the table's edge, both kinds of table.
    #[test]
    fn shifted_rows_match_taxel_look_ups_bit_for_bit() {
        let tables = KernelTables::shared(2.54e-3, 2.4e-3, 0.12);
        let mut state = 0x9e37_79b9_7f4a_7c15_u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for k in 0..300 {
            let arc: TaxelMap = std::array::from_fn(|_| std::array::from_fn(|_| next() * 4e-4));
            let axial: TaxelMap = std::array::from_fn(|_| std::array::from_fn(|_| next() * 4e-4));
            let reach = if k % 3 == 0 { 0.06 } else { 0.02 };
            let (x, y) = (next() * reach, next() * reach);
            let w = [next(), next(), next()];
            for along in [Along::Point, Along::Cumulative] {
                let (mut n1, mut s1) = (zero(), zero());
                tables.add_shifted(along, x, y, w, &arc, &axial, &mut n1, &mut s1);
                let (mut n2, mut s2) = (zero(), zero());
                for i in 0..ROWS {
                    for j in 0..COLS {
                        let r = tables.taxel(along, x - arc[i][j], y - axial[i][j], i, j);
                        n2[i][j] += w[0] * r[0];
                        s2[i][j] += w[1] * r[1] + w[2] * r[2];
                    }
                }
                for (a, b) in n1.iter().flatten().zip(n2.iter().flatten()) {
                    assert_eq!(a.to_bits(), b.to_bits());
                }
                for (a, b) in s1.iter().flatten().zip(s2.iter().flatten()) {
                    assert_eq!(a.to_bits(), b.to_bits());
                }
            }
        }
    }

    #[test]
    fn far_outside_the_table_nothing_reads() {
        let tables = KernelTables::shared(0.002, 0.0024, 0.12);
        let (mut n, mut s) = (zero(), zero());
        tables.add(Along::Point, 0.5, -0.3, [1.0, 1.0, 1.0], &mut n, &mut s);
        assert!(
            n.iter()
                .flatten()
                .chain(s.iter().flatten())
                .all(|v| *v == 0.0)
        );
        // Near the edge the clipped path agrees with the block path.
        let (mut a, mut sa) = (zero(), zero());
        tables.add(Along::Point, 12.9e-3, 0.0, [1.0, 0.3, 0.0], &mut a, &mut sa);
        let (mut b, mut sb) = (zero(), zero());
        tables.add(Along::Point, 13.1e-3, 0.0, [1.0, 0.3, 0.0], &mut b, &mut sb);
        assert!(a[7][3] > b[7][3] && b[7][3] > 0.0);
    }
}
