//! The contact between a compliant cylindrical fingertip (foam core under a rubber skin)
//! and a flat object, resolved along the fingertip's arc: contact width, pressure, shear
//! traction, partial slip and micro-slip (§2.4, Fig 2.13). The stress-rate strips
//! (`stress_rate`) differentiate these fields in time.
//!
//! # Model
//!
//! Positions are arc lengths `x` on the fingertip surface (the percepts' convention:
//! from the θ = 0 line, positive towards +θ); `ξ = x − x₀` is measured from the contact
//! centre `x₀`. The object is rigid and flat, the fingertip a cylinder of radius `R`
//! touching it along a length `L` of its axis, with normal load `P` and tangential load
//! `Q` (the force the object exerts on the fingertip along +x).
//!
//! **Normal contact: Hertz line contact on an effective modulus.** With `P' = P/L`,
//!
//! ```text
//! a  = √(4·P'·R / (π·E*))          contact half-width
//! p₀ = 2·P' / (π·a) = a·E* / (2R)   peak pressure
//! p(ξ) = p₀·√(1 − ξ²/a²)            |ξ| < a
//! ```
//!
//! Hertz was chosen over an empirical foam law because it carries the Cattaneo–Mindlin
//! partial-slip solution with it, so pressure, traction and slip stay mutually
//! consistent. It reproduces Fig 2.13: the contact edge, where the skin bends most,
//! proceeds outwards from the centre as the force grows (a ∝ √P). `E*` is the foam and
//! skin's effective plane-strain modulus. [`ContactPatchConfig::from_foam_indentation`]
//! calibrates it from the §2.2.2 indentation test (980–1270 N/m, ≈ 1100 N/m, under a
//! flat half-inch indentor): that stiffness over the punch area is the foam's foundation
//! modulus `k_w = k/(π·D²/4)` (8.7 MN/m³); a cylinder pressed into such a foundation
//! carries `P = (2/3)·L·k_w·a³/R`, and `E*` is chosen so that Hertz gives the same
//! half-width at a reference load of 1 N (3.6 mm; `E*` = 26.8 kPa, a soft polyester
//! foam). Over 0.5–2 N the two laws then agree on the width within 13 % (the ratio is (P/1 N)^⅙).
//!
//! **Partial slip: Cattaneo–Mindlin.** With `r = |Q|/(μP) < 1` the centre sticks and the
//! edges slip:
//!
//! ```text
//! c = a·√(1 − r)                                              stick half-width
//! q(ξ) = sgn(Q)·μ·p₀·[√(1 − ξ²/a²) − (c/a)·√(1 − ξ²/c²)]      |ξ| < c (stick)
//! q(ξ) = sgn(Q)·μ·p(ξ)                                         c < |ξ| < a (slip)
//! ```
//!
//! The slip annuli `c < |ξ| < a` grow from the edges inward as `r → 1`; at `r ≥ 1` the
//! whole contact slides (gross slip). The relative tangential displacement of the object
//! against the skin (the micro-slip) follows from the half-plane's surface compliance,
//! `∂s/∂x = −σ_t/E*`, integrated from the stick edge:
//!
//! ```text
//! s(ξ) = sgn(Q)·(μ·p₀/(a·E*))·[|ξ|·√(ξ² − c²) − c²·arcosh(|ξ|/c)]    c < |ξ| < a
//! ```
//!
//! where `μ·p₀/(a·E*) = μ/(2R)`: the micro-slip depends only on geometry and friction (at
//! the edge, just before gross slip, `s(a) = μ·a²/(2R)`). During gross slip the object
//! also slides bodily; the plant reports that speed and the patch adds the distance slid.
//!
//! **Surface stress from the shear traction.** The in-plane normal stress the traction
//! induces in the skin surface, `σ_t(x) = −(2/π)·∫ q(s)/(x − s) ds`, is, in closed form,
//!
//! ```text
//! σ_t(ξ) = −sgn(Q)·(2·μ·p₀/a)·[G_a(ξ) − G_c(ξ)],
//! G_b(ξ) = ξ (|ξ| ≤ b),   ξ − sgn(ξ)·√(ξ² − b²) (|ξ| > b)
//! ```
//!
//! It vanishes in the stick zone (the stuck skin moves rigidly) and is largest in the slip
//! annuli: a stress-rate strip sees the edges "give way". Outside the contact the
//! half-plane field falls off only as 1/ξ; the real skin there is traction-free and
//! bonded to a foam far softer than itself, so the surface stress is shared across the
//! skin's thickness and relieved into the foam. The model tapers it by
//! `exp(−(|ξ| − a)/h_skin)` beyond the edge (continuous at the edge), which keeps strips
//! out of contact quiet, as observed (§2.4).
//!
//! **Approximations.** The solution is history-free (Cattaneo's monotonic loading): when
//! `P` falls under a constant `Q`, `r` rises and the slip zone spreads as in a monotonic
//! increase of `Q`, which is what Mindlin–Deresiewicz give for this path; unloading of
//! `Q` (reverse slip) is not modelled. The normal and tangential problems are uncoupled
//! (the object is far stiffer than the foam). When the contact centre moves (rolling),
//! the fields move with it.

use thiserror::Error;

/// Why a contact patch could not be built.
#[derive(Clone, Copy, Debug, PartialEq, Error)]
pub enum ContactPatchError {
    /// A geometric or material parameter is not positive and finite.
    #[error("contact patch {name} must be positive and finite, got {value}")]
    NotPositive {
        /// The offending field.
        name: &'static str,
        /// Its value.
        value: f64,
    },
}

/// The fingertip's contact geometry and material.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactPatchConfig {
    /// Radius of the fingertip's contact surface, m (§2.2.3: 25 mm diameter).
    pub radius_m: f64,
    /// Length of the line contact along the cylinder axis, m (§2.2.3: the 45 mm long
    /// fingertip against a flat wider than it).
    pub length_m: f64,
    /// Effective plane-strain modulus of the foam core and skin against a rigid flat, Pa.
    pub effective_modulus_pa: f64,
    /// Thickness of the rubber skin, m (§2.2.3: 0.8 mm): the length over which the
    /// shear-induced surface stress dies away outside the contact.
    pub skin_thickness_m: f64,
}

impl ContactPatchConfig {
    /// The foam's stiffness under a flat half-inch indentor (§2.2.2, §2.3.1), N/m.
    pub const FOAM_STIFFNESS_N_PER_M: f64 = 1100.0;
    /// Diameter of the flat indentor that stiffness was measured with, m.
    pub const INDENTOR_DIAMETER_M: f64 = 0.0127;

    /// A fingertip whose effective modulus is calibrated from a flat-punch indentation
    /// test of its foam (stiffness `k` under a punch of diameter `D`): with the foundation
    /// modulus `k_w = 4k/(π·D²)`, a cylinder pressed along `L` into the foundation has
    /// half-width `a_w = (3·P·R/(2·L·k_w))^⅓`; `E* = 4·P·R/(π·L·a_w²)` at
    /// `P = reference_load_n` makes the Hertz half-width equal to it there.
    pub fn from_foam_indentation(
        radius_m: f64,
        length_m: f64,
        stiffness_n_per_m: f64,
        indentor_diameter_m: f64,
        reference_load_n: f64,
    ) -> Self {
        let foundation =
            4.0 * stiffness_n_per_m / (std::f64::consts::PI * indentor_diameter_m.powi(2));
        let winkler_half_width =
            (3.0 * reference_load_n * radius_m / (2.0 * length_m * foundation)).cbrt();
        ContactPatchConfig {
            radius_m,
            length_m,
            effective_modulus_pa: 4.0 * reference_load_n * radius_m
                / (std::f64::consts::PI * length_m * winkler_half_width.powi(2)),
            skin_thickness_m: 0.8e-3,
        }
    }

    /// Checks that every parameter is positive and finite.
    pub fn validate(&self) -> Result<(), ContactPatchError> {
        for (name, value) in [
            ("radius_m", self.radius_m),
            ("length_m", self.length_m),
            ("effective_modulus_pa", self.effective_modulus_pa),
            ("skin_thickness_m", self.skin_thickness_m),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(ContactPatchError::NotPositive { name, value });
            }
        }
        Ok(())
    }
}

impl Default for ContactPatchConfig {
    /// The §2.2.3 fingertip: 12.5 mm radius, 45 mm long, 0.8 mm skin, its foam
    /// calibrated from 1100 N/m under a half-inch punch at 1 N.
    fn default() -> Self {
        ContactPatchConfig::from_foam_indentation(
            0.0125,
            0.045,
            Self::FOAM_STIFFNESS_N_PER_M,
            Self::INDENTOR_DIAMETER_M,
            1.0,
        )
    }
}

/// The loads on the contact at one physics step, as the plant's contact model finds them.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ContactLoad {
    /// Normal load `P` pressing the object onto the fingertip, N (≤ 0: no contact).
    pub normal_n: f64,
    /// Tangential load `Q` the object exerts on the fingertip along +x (the arc
    /// direction), N.
    pub tangential_n: f64,
    /// Coulomb friction coefficient between skin and object.
    pub friction_coefficient: f64,
    /// Arc position of the contact centre on the fingertip surface, m.
    pub centre_m: f64,
    /// Velocity of the object relative to the fingertip surface along +x while sliding
    /// bodily, m/s (integrated only during gross slip).
    pub sliding_speed_m_s: f64,
}

/// The contact fields at one point of the fingertip surface.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LocalContact {
    /// Contact pressure `p`, Pa (compressive positive).
    pub normal_stress_pa: f64,
    /// Shear traction `q` on the skin along +x, Pa.
    pub shear_traction_pa: f64,
    /// In-plane normal stress `σ_t` the shear traction induces in the skin surface along
    /// x, Pa (tension positive).
    pub shear_surface_stress_pa: f64,
    /// Whether the point touches the object.
    pub in_contact: bool,
    /// Whether the point slips: in a micro-slip annulus, or anywhere in contact during
    /// gross slip.
    pub in_slip_annulus: bool,
    /// Displacement of the object relative to the skin at this point since the contact
    /// began, m along +x (micro-slip, plus the gross slide).
    pub microslip_m: f64,
}

/// The state of one fingertip's contact, updated every physics step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactPatch {
    config: ContactPatchConfig,
    load: ContactLoad,
    /// Contact half-width `a`, m (0 out of contact).
    half_width_m: f64,
    /// Stick half-width `c`, m.
    stick_half_width_m: f64,
    /// Peak pressure `p₀`, Pa.
    peak_pressure_pa: f64,
    /// `|Q|/(μP)` (infinite if the contact cannot carry any shear but `Q ≠ 0`).
    slip_ratio: f64,
    /// +1 or −1: the direction of `Q` (of the slip it drives).
    direction: f64,
    gross_slip: bool,
    /// Distance the object has slid bodily since the contact began, m along +x.
    gross_slide_m: f64,
}

impl ContactPatch {
    /// A patch out of contact.
    pub fn new(config: ContactPatchConfig) -> Result<Self, ContactPatchError> {
        config.validate()?;
        Ok(Self::out_of_contact(config))
    }

    fn out_of_contact(config: ContactPatchConfig) -> Self {
        ContactPatch {
            config,
            load: ContactLoad::default(),
            half_width_m: 0.0,
            stick_half_width_m: 0.0,
            peak_pressure_pa: 0.0,
            slip_ratio: 0.0,
            direction: 1.0,
            gross_slip: false,
            gross_slide_m: 0.0,
        }
    }

    /// Back out of contact, forgetting any slide.
    pub fn reset(&mut self) {
        *self = Self::out_of_contact(self.config);
    }

    /// Solves the contact for this step's loads; `dt_s` is the step length (for the
    /// distance slid during gross slip).
    ///
    /// Non-finite loads are treated as zero (the plant's contact model owns validity);
    /// a non-positive normal load breaks the contact and forgets the slide.
    pub fn update(&mut self, load: &ContactLoad, dt_s: f64) {
        let finite = |v: f64| if v.is_finite() { v } else { 0.0 };
        let load = ContactLoad {
            normal_n: finite(load.normal_n),
            tangential_n: finite(load.tangential_n),
            friction_coefficient: finite(load.friction_coefficient).max(0.0),
            centre_m: finite(load.centre_m),
            sliding_speed_m_s: finite(load.sliding_speed_m_s),
        };
        self.load = load;
        if load.normal_n <= 0.0 {
            self.half_width_m = 0.0;
            self.stick_half_width_m = 0.0;
            self.peak_pressure_pa = 0.0;
            self.slip_ratio = 0.0;
            self.gross_slip = false;
            self.gross_slide_m = 0.0;
            return;
        }
        let ContactPatchConfig {
            radius_m: r,
            length_m: l,
            effective_modulus_pa: e,
            ..
        } = self.config;
        let line_load = load.normal_n / l;
        let a = (4.0 * line_load * r / (std::f64::consts::PI * e)).sqrt();
        self.half_width_m = a;
        self.peak_pressure_pa = a * e / (2.0 * r);
        let capacity = load.friction_coefficient * load.normal_n;
        let q = load.tangential_n.abs();
        self.slip_ratio = if q == 0.0 {
            0.0
        } else if capacity > 0.0 {
            q / capacity
        } else {
            f64::INFINITY
        };
        if load.tangential_n != 0.0 {
            self.direction = load.tangential_n.signum();
        }
        self.gross_slip = self.slip_ratio >= 1.0;
        if self.gross_slip {
            self.stick_half_width_m = 0.0;
            if dt_s.is_finite() && dt_s > 0.0 {
                self.gross_slide_m += load.sliding_speed_m_s * dt_s;
            }
        } else {
            self.stick_half_width_m = a * (1.0 - self.slip_ratio).sqrt();
        }
    }

    /// The geometry and material.
    pub fn config(&self) -> &ContactPatchConfig {
        &self.config
    }

    /// The loads of the last update (non-finite entries zeroed).
    pub fn load(&self) -> &ContactLoad {
        &self.load
    }

    /// Whether the fingertip touches the object.
    pub fn in_contact(&self) -> bool {
        self.half_width_m > 0.0
    }

    /// Contact half-width `a`, m.
    pub fn half_width_m(&self) -> f64 {
        self.half_width_m
    }

    /// Half-width `c` of the central stick zone, m (0 in gross slip or out of contact).
    pub fn stick_half_width_m(&self) -> f64 {
        self.stick_half_width_m
    }

    /// Peak (centre) pressure `p₀`, Pa.
    pub fn peak_pressure_pa(&self) -> f64 {
        self.peak_pressure_pa
    }

    /// Arc position of the contact centre, m.
    pub fn centre_m(&self) -> f64 {
        self.load.centre_m
    }

    /// `|Q|/(μP)`: 0 with no shear, 1 at the onset of gross slip.
    pub fn slip_ratio(&self) -> f64 {
        self.slip_ratio
    }

    /// Ground truth: the whole contact slides (`|Q| ≥ μP` while in contact).
    pub fn gross_slip(&self) -> bool {
        self.gross_slip
    }

    /// Distance the object has slid bodily since the contact began, m along +x.
    pub fn gross_slide_m(&self) -> f64 {
        self.gross_slide_m
    }

    /// Whether the surface point at arc position `x_m` touches the object.
    pub fn in_contact_at(&self, x_m: f64) -> bool {
        (x_m - self.load.centre_m).abs() < self.half_width_m
    }

    /// Whether the surface point at `x_m` slips (micro-slip annulus, or gross slip).
    pub fn in_slip_annulus(&self, x_m: f64) -> bool {
        self.in_contact_at(x_m) && (x_m - self.load.centre_m).abs() >= self.stick_half_width_m
    }

    /// Contact pressure at `x_m`, Pa.
    pub fn normal_stress_pa(&self, x_m: f64) -> f64 {
        let a = self.half_width_m;
        let xi = x_m - self.load.centre_m;
        if xi.abs() >= a {
            return 0.0;
        }
        self.peak_pressure_pa * (1.0 - (xi / a).powi(2)).sqrt()
    }

    /// Shear traction on the skin at `x_m`, Pa along +x.
    pub fn shear_traction_pa(&self, x_m: f64) -> f64 {
        let (a, c) = (self.half_width_m, self.stick_half_width_m);
        let xi = x_m - self.load.centre_m;
        if xi.abs() >= a || self.slip_ratio == 0.0 {
            // Out of contact, or no shear load (the Cattaneo field is then zero: c = a).
            return 0.0;
        }
        let mu_p0 = self.load.friction_coefficient * self.peak_pressure_pa;
        let mut q = mu_p0 * (1.0 - (xi / a).powi(2)).sqrt();
        if xi.abs() < c {
            q -= (c / a) * mu_p0 * (1.0 - (xi / c).powi(2)).sqrt();
        }
        self.direction * q
    }

    /// In-plane normal stress the shear traction induces in the skin surface at `x_m`,
    /// Pa (tension positive; zero in the stick zone). Outside the contact the half-plane
    /// field is tapered by `exp(−(|ξ| − a)/skin_thickness)`.
    pub fn shear_surface_stress_pa(&self, x_m: f64) -> f64 {
        let (a, c) = (self.half_width_m, self.stick_half_width_m);
        if a == 0.0 || self.slip_ratio == 0.0 {
            return 0.0;
        }
        let xi = x_m - self.load.centre_m;
        // b·F_b(ξ): the Hilbert transform of an elliptic traction of half-width b.
        let g = |b: f64| {
            if xi.abs() <= b {
                xi
            } else {
                xi - xi.signum() * (xi * xi - b * b).sqrt()
            }
        };
        let mu_p0 = self.load.friction_coefficient * self.peak_pressure_pa;
        let half_plane = -self.direction * 2.0 * mu_p0 / a * (g(a) - g(c));
        let beyond_edge = xi.abs() - a;
        if beyond_edge > 0.0 {
            half_plane * (-beyond_edge / self.config.skin_thickness_m).exp()
        } else {
            half_plane
        }
    }

    /// Displacement of the object relative to the skin at `x_m` since the contact began,
    /// m along +x: Mindlin's micro-slip in the slip annuli (zero in the stick zone), plus
    /// the gross slide. Zero out of contact.
    pub fn microslip_m(&self, x_m: f64) -> f64 {
        let (a, c) = (self.half_width_m, self.stick_half_width_m);
        let xi = (x_m - self.load.centre_m).abs();
        if xi >= a {
            return 0.0;
        }
        let mut s = 0.0;
        if xi > c {
            // μ·p₀/(a·E*), which for Hertz is μ/(2R).
            let compliance = self.load.friction_coefficient * self.peak_pressure_pa
                / (a * self.config.effective_modulus_pa);
            let root = (xi * xi - c * c).sqrt();
            let log_term = if c > 0.0 {
                c * c * (xi / c).acosh()
            } else {
                0.0
            };
            s = self.direction * compliance * (xi * root - log_term);
        }
        s + self.gross_slide_m
    }

    /// Every field at `x_m`.
    pub fn local(&self, x_m: f64) -> LocalContact {
        LocalContact {
            normal_stress_pa: self.normal_stress_pa(x_m),
            shear_traction_pa: self.shear_traction_pa(x_m),
            shear_surface_stress_pa: self.shear_surface_stress_pa(x_m),
            in_contact: self.in_contact_at(x_m),
            in_slip_annulus: self.in_slip_annulus(x_m),
            microslip_m: self.microslip_m(x_m),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const CENTRE: f64 = 0.002;

    fn solved(p: f64, q: f64, mu: f64) -> ContactPatch {
        let mut patch = ContactPatch::new(ContactPatchConfig::default()).unwrap();
        patch.update(
            &ContactLoad {
                normal_n: p,
                tangential_n: q,
                friction_coefficient: mu,
                centre_m: CENTRE,
                sliding_speed_m_s: 0.0,
            },
            1e-3,
        );
        patch
    }

    /// ∫ f(x) dx over the contact by the midpoint rule with `n` cells.
    fn integrate(patch: &ContactPatch, n: usize, f: impl Fn(f64) -> f64) -> f64 {
        let a = patch.half_width_m();
        let h = 2.0 * a / n as f64;
        (0..n)
            .map(|i| f(CENTRE - a + (i as f64 + 0.5) * h) * h)
            .sum()
    }

    #[test]
    fn pressure_carries_the_load_and_the_patch_widens_as_the_root_of_force() {
        let cfg = ContactPatchConfig::default();
        for p in [0.05, 0.5, 2.0] {
            let patch = solved(p, 0.0, 1.0);
            let force = integrate(&patch, 20_000, |x| patch.normal_stress_pa(x)) * cfg.length_m;
            assert!((force - p).abs() < 1e-4 * p, "∫p·L = {force} for P = {p}");
            // The calibration: a Winkler foundation of the indentation test's modulus
            // (k over the punch area) gives nearly the same width over 0.5–2 N.
            let k_w = ContactPatchConfig::FOAM_STIFFNESS_N_PER_M
                / (std::f64::consts::PI / 4.0 * ContactPatchConfig::INDENTOR_DIAMETER_M.powi(2));
            let winkler = (3.0 * p * cfg.radius_m / (2.0 * cfg.length_m * k_w)).cbrt();
            let ratio = patch.half_width_m() / winkler;
            if p >= 0.5 {
                assert!(
                    (ratio - 1.0).abs() < 0.13,
                    "Hertz/Winkler width {ratio} at {p} N"
                );
            }
        }
        let (small, large) = (solved(0.5, 0.0, 1.0), solved(2.0, 0.0, 1.0));
        assert!((large.half_width_m() / small.half_width_m() - 2.0).abs() < 1e-12);
        // 1 N gives a 7.3 mm wide patch on the 25 mm fingertip; E* is a soft foam's.
        let one = solved(1.0, 0.0, 1.0);
        assert!(
            (one.half_width_m() - 3.63e-3).abs() < 0.01e-3,
            "{}",
            one.half_width_m()
        );
        assert!((cfg.effective_modulus_pa - 26.8e3).abs() < 0.1e3);
        let a = large.half_width_m();
        assert!(!large.in_contact_at(CENTRE + a + 1e-6) && large.in_contact_at(CENTRE + a - 1e-6));
    }

    #[test]
    fn traction_carries_the_shear_and_is_friction_limited_only_in_the_annuli() {
        let (p, q, mu) = (1.5, 0.6, 0.8);
        let patch = solved(p, q, mu);
        let l = patch.config().length_m;
        let shear = integrate(&patch, 20_000, |x| patch.shear_traction_pa(x)) * l;
        assert!((shear - q).abs() < 1e-3 * q, "∫q·L = {shear}");
        let (a, c) = (patch.half_width_m(), patch.stick_half_width_m());
        assert!((c - a * (1.0 - q / (mu * p)).sqrt()).abs() < 1e-15);
        for i in 1..100 {
            let x = CENTRE - a + 2.0 * a * i as f64 / 100.0;
            let (qx, px) = (patch.shear_traction_pa(x), patch.normal_stress_pa(x));
            if patch.in_slip_annulus(x) {
                assert!((qx - mu * px).abs() < 1e-9 * px.max(1.0));
            } else {
                assert!(
                    qx < mu * px && qx > 0.0,
                    "stick traction {qx} vs limit {}",
                    mu * px
                );
            }
        }
        // Reversing Q mirrors the traction.
        let reversed = solved(p, -q, mu);
        assert_eq!(
            reversed.shear_traction_pa(CENTRE + 1e-3),
            -patch.shear_traction_pa(CENTRE + 1e-3)
        );
    }

    #[test]
    fn slip_spreads_from_the_edges_inward_until_gross_slip() {
        let (p, mu) = (1.0, 0.5);
        let mut previous_c = f64::INFINITY;
        for q in [0.0, 0.1, 0.25, 0.4, 0.49, 0.499] {
            let patch = solved(p, q, mu);
            let (a, c) = (patch.half_width_m(), patch.stick_half_width_m());
            assert!(c < previous_c && c <= a);
            previous_c = c;
            assert!(!patch.gross_slip());
            assert!(!patch.in_slip_annulus(CENTRE));
            if q > 0.0 {
                assert!(patch.in_slip_annulus(CENTRE + 0.999 * a));
                assert!(patch.in_slip_annulus(CENTRE - 0.999 * a));
            }
        }
        for q in [0.5, 0.8] {
            let patch = solved(p, q, mu);
            assert!(patch.gross_slip());
            assert!(patch.in_slip_annulus(CENTRE));
        }
        // No friction: any shear slides.
        assert!(solved(1.0, 0.01, 0.0).gross_slip());
        assert!(!solved(1.0, 0.0, 0.0).gross_slip());
    }

    #[test]
    fn micro_slip_is_zero_in_stick_grows_outward_and_towards_gross_slip() {
        let (p, mu) = (1.0, 0.6);
        let r = ContactPatchConfig::default().radius_m;
        let mut previous_edge_slip = 0.0;
        for q in [0.2, 0.4, 0.55, 0.599] {
            let patch = solved(p, q, mu);
            let (a, c) = (patch.half_width_m(), patch.stick_half_width_m());
            assert_eq!(patch.microslip_m(CENTRE + 0.99 * c), 0.0);
            let mut previous = 0.0;
            for i in 1..=50 {
                let x = c + (a - c) * i as f64 / 50.0 * 0.9999;
                let s = patch.microslip_m(CENTRE + x);
                assert!(s > previous, "slip must grow outward");
                let mirrored = patch.microslip_m(CENTRE - x);
                assert!((mirrored - s).abs() < 1e-9 * s, "symmetric, along Q");
                previous = s;
            }
            assert!(previous > previous_edge_slip);
            previous_edge_slip = previous;
        }
        // At the onset of gross slip the edge has slipped μ·a²/(2R).
        let onset = solved(p, 0.6, mu);
        let a = onset.half_width_m();
        let edge = onset.microslip_m(CENTRE + 0.999_999 * a);
        assert!((edge - mu * a * a / (2.0 * r)).abs() < 1e-3 * edge);
        assert!(
            edge > 0.1e-3,
            "foam fingertips slip visibly at the edge: {edge}"
        );
    }

    #[test]
    fn micro_slip_and_surface_stress_agree_through_the_surface_compliance() {
        // Two independent closed forms: the slip gradient is −σ_t/E* in the annuli.
        let patch = solved(1.2, 0.5, 0.7);
        let e = patch.config().effective_modulus_pa;
        let (a, c) = (patch.half_width_m(), patch.stick_half_width_m());
        let h = 1e-8;
        for f in [0.1, 0.4, 0.8, 0.95] {
            let x = CENTRE + c + f * (a - c);
            let gradient = (patch.microslip_m(x + h) - patch.microslip_m(x - h)) / (2.0 * h);
            let sigma = patch.shear_surface_stress_pa(x);
            assert!(
                (gradient + sigma / e).abs() < 1e-5 * gradient.abs(),
                "{gradient} vs {}",
                -sigma / e
            );
        }
        assert_eq!(patch.shear_surface_stress_pa(CENTRE + 0.5 * c), 0.0);
        // Continuous through the contact edge, dying away within a few skin thicknesses
        // outside it.
        let inside = patch.shear_surface_stress_pa(CENTRE + a * (1.0 - 1e-9));
        let outside = patch.shear_surface_stress_pa(CENTRE + a * (1.0 + 1e-9));
        assert!((inside - outside).abs() < 1e-3 * inside.abs());
        let skin = patch.config().skin_thickness_m;
        let far = patch.shear_surface_stress_pa(CENTRE + a + 3.0 * skin);
        assert!(far.abs() < 0.05 * inside.abs(), "{far} vs {inside}");
    }

    #[test]
    fn gross_slip_adds_the_distance_slid_and_breaking_contact_forgets_it() {
        let mut patch = solved(1.0, 0.6, 0.5);
        let load = ContactLoad {
            normal_n: 1.0,
            tangential_n: 0.6,
            friction_coefficient: 0.5,
            centre_m: CENTRE,
            sliding_speed_m_s: 0.01,
        };
        for _ in 0..10 {
            patch.update(&load, 1e-3);
        }
        assert!((patch.gross_slide_m() - 1e-4).abs() < 1e-12);
        let base = solved(1.0, 0.6, 0.5).microslip_m(CENTRE + 1e-3);
        assert!((patch.microslip_m(CENTRE + 1e-3) - base - 1e-4).abs() < 1e-12);
        patch.update(&ContactLoad::default(), 1e-3);
        assert!(!patch.in_contact() && patch.gross_slide_m() == 0.0);
        assert_eq!(patch.local(CENTRE), LocalContact::default());
    }

    #[test]
    fn moving_the_centre_moves_the_fields() {
        let mut moved = solved(1.0, 0.3, 0.6);
        let here = moved.local(CENTRE + 1.5e-3);
        moved.update(
            &ContactLoad {
                centre_m: CENTRE + 1e-3,
                ..*moved.load()
            },
            1e-3,
        );
        let there = moved.local(CENTRE + 2.5e-3);
        let close = |x: f64, y: f64| (x - y).abs() <= 1e-9 * x.abs().max(y.abs());
        assert!(close(there.normal_stress_pa, here.normal_stress_pa));
        assert!(close(there.shear_traction_pa, here.shear_traction_pa));
        assert!(close(
            there.shear_surface_stress_pa,
            here.shear_surface_stress_pa
        ));
        assert!(close(there.microslip_m, here.microslip_m));
        assert_eq!(
            (there.in_contact, there.in_slip_annulus),
            (here.in_contact, here.in_slip_annulus)
        );
    }

    #[test]
    fn rejects_bad_geometry_and_survives_bad_loads() {
        let bad = ContactPatchConfig {
            radius_m: 0.0,
            ..ContactPatchConfig::default()
        };
        assert!(matches!(
            ContactPatch::new(bad),
            Err(ContactPatchError::NotPositive {
                name: "radius_m",
                ..
            })
        ));
        let mut patch = ContactPatch::new(ContactPatchConfig::default()).unwrap();
        patch.update(
            &ContactLoad {
                normal_n: f64::NAN,
                tangential_n: f64::INFINITY,
                ..ContactLoad::default()
            },
            1e-3,
        );
        assert!(!patch.in_contact() && !patch.gross_slip());
    }
}
