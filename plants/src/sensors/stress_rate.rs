//! The multi-element stress-rate sensor of §2.2.3: four PVDF strips molded just beneath
//! the surface of a nibbed silicone skin, each read by a current-to-voltage converter
//! (eq 2.1: `v = R_f·dq/dt ∝ dσ/dt`), amplified, and low-passed by two poles at 30 Hz.
//!
//! # Signal chain, per strip `i`, every physics step
//!
//! 1. **Stress under the strip.** The charge on a strip is `q = A·(d₃₃·σₙ + d₃₁·σ∥)`:
//!    the film (parallel to the surface, its more sensitive in-plane axis along the
//!    expected slip) responds to the normal stress through its thickness and to the
//!    in-plane stress along the arc. Both are averaged over the strip's receptive field:
//!    the strip's width `b` blurred by a Gaussian of spread `s` (stress spreading through
//!    the skin above the film), `w(u) = [Φ((u + b/2)/s) − Φ((u − b/2)/s)]/b`. The
//!    contact supplies, from [`ContactPatch`]:
//!    - `σₙ = p(x)`, the contact pressure;
//!    - `σ∥ = σ_t(x) + σ_nib`: the in-plane surface stress of the shear traction
//!      (zero where the skin sticks, largest where it slips: the edges "give way",
//!      §2.4), plus
//!    - the nibs' bending stress (the plucking term, below).
//!
//!    The strip's equivalent normal stress is `σ_eq = ⟨p⟩ + (d₃₁/d₃₃)·(⟨σ_t⟩ + σ_nib)`.
//! 2. **Nib plucking.** Each strip sits under three columns of nibs (hexagonal texture,
//!    0.8 mm pitch) running along the fingertip. A nib whose tip touches the object is
//!    stuck to it; where the skin micro-slips (Mindlin's annulus, or everywhere in gross
//!    slip), the local slip `s(x)` drags the tip and bends the nib by `e += Δs`. When the
//!    bend reaches the nib's release deflection (static-friction excess over the tip's
//!    contact; drawn per nib and per pluck, Gaussian around the mean) the tip breaks free
//!    and slides against kinetic friction until it sticks again: the bend drops by
//!    `(1 − μ_k/μ_s)·(1 + exp(−πζ/√(1−ζ²)))` of itself (the kinetic level plus the
//!    damped rubber's overshoot, 27 % with the defaults;
//!    [`NibTexture::release_drop_fraction`]), not to straight. A nib that leaves the
//!    contact snaps back straight. So each pluck is a quarter of a full bend and the
//!    nibs pluck four times as often: the shot noise of the discrete plucks (their
//!    strip-averaged fluctuation scales as the square root of the pluck's size) stays
//!    at a few mV instead of throwing 10–20 mV clusters. The base bending stress is `σ_b = 3·E·d·e/(2·l²)` (a cylindrical cantilever
//!    of diameter `d`, length `l`); the strip picks up a net fraction `κ` of it
//!    ([`NibTexture::film_coupling`]), averaged over the nibs under the strip:
//!    `σ_nib = κ·(3Ed/2l²)·⟨e⟩`. Its rate is a positive ramp proportional to the
//!    micro-slip velocity while the nibs load, and negative kicks as they release: a
//!    causal stick–slip signal that starts wherever micro-slip starts.
//! 3. **The skin's own inertia.** The skin is not massless: the rubber above the film
//!    and the nibs on it press on the film whenever the skin accelerates along its
//!    normal, an inertial stress `σ_in = μ_f·a_s` with `μ_f = ρ·(h_f + v_nib)` the mass
//!    per area above the film (rubber of depth `h_f` over the film, plus the nibs'
//!    volume per area `v_nib`). The skin rides on the foam over the fingertip mass: a
//!    base-excited oscillator of the whole skin's mass per area `μ_s = ρ·(t + v_nib)` on
//!    the foam's foundation modulus `k_w` with the rubber's damping ratio `ζ`,
//!    `z̈ = −a_c − ω_s²·z − 2ζω_s·ż`, `a_s = a_c + z̈`, driven by the fingertip mass's
//!    absolute acceleration `a_c` (from the lumped finger: the stage's commanded motion
//!    and the transmission's vibration, as the force-sensor flexure passes them). With
//!    the defaults `ω_s/2π` = 410 Hz. A strip feels `σ_in` on the part of its receptive
//!    field that is out of contact (where the object holds the skin, the contact
//!    pressure already carries the fingertip's motion). The nibs' own bending under
//!    acceleration is left out: it needs acceleration *along* the surface (the press
//!    and the vibration are along the normal, within 30° at every strip), and even a
//!    7 m/s² tangential acceleration bends a nib's base by only `m_nib·a·l/2` → 33 Pa,
//!    2.3 Pa on the film after the 10 % coupling and `d₃₁/d₃₃`, against the 5 Pa of
//!    `μ_f·a` normal to it; their 5 kHz resonance (§2.2.3) is far above the band.
//!    So the strips' answer to the finger's own acceleration is computed, not assumed
//!    zero: `G·μ_f·ȧ_s`, small because `μ_f` is 0.72 kg/m² (a 7 m/s² reversal is 5 Pa
//!    against contact stresses of kPa) and because the damped skin mode and the
//!    30 Hz filter keep the fingertip's 808 Hz ringing out.
//! 4. **Current to voltage.** `v_raw = G·dσ_eq/dt` with
//!    `G = d₃₃·(b·L)·R_f·A_v` V per Pa/s (strip area `b·L`, feedback resistor `R_f`, the
//!    following amplifier's gain `A_v`); `dσ_eq/dt` is the backward difference over the
//!    step.
//! 5. **Amplifier noise.** White noise of a fixed spectral density `e_n` (V/√Hz at the
//!    amplifier's output) enters before the filter; each sub-step of length `h` draws
//!    a Gaussian of deviation `e_n/√(2h)` (the density over the sub-steps' Nyquist
//!    band). The filtered output then carries `e_n·√(1.11·f_c)` RMS (a two-pole
//!    Butterworth's noise bandwidth is `π/(2√2)·f_c`): 1.5 mV at 30 Hz, 8.7 mV at
//!    1 kHz, growing as the square root of the bandwidth as the thesis's unfiltered
//!    trace does (Fig 2.11c–d).
//! 6. **Two-pole low pass** ([`LowPass2`], 30 Hz), run at the physics step (steps longer
//!    than `1/(20·f_c)` are split into equal sub-steps at a constant stress rate).
//! 7. **A/D**: a [`SampledChannel`] at 3 kHz (the rate of the thesis's recordings) with
//!    optional quantisation.
//!
//! # Determinism
//!
//! Amplifier noise and nib release thresholds come from two [`NoiseSource`]s on streams
//! `noise_stream` and `noise_stream ^ STICK_SLIP_STREAM_TAG`, reseeded by
//! [`StressRateSensor::reset`]: one seed gives bit-identical output.

use deft_framework::{N_STRESS_STRIPS, Nanos, SampleRate, SampledChannel, Stamped};
use thiserror::Error;

use super::contact_patch::ContactPatch;
use super::low_pass::LowPass2;
use crate::noise::{NoiseSource, quantise};

/// Nib columns under one strip (the strip is as wide as one nib pitch).
pub const NIB_COLUMNS: usize = 3;
/// Most nibs simulated along one column (the fingertip length over the nib pitch is
/// capped at this).
pub const MAX_NIB_ROWS: usize = 64;
/// Quadrature points across one strip's receptive field.
const FIELD_POINTS: usize = 65;
/// Highest low-pass corner accepted, Hz (the analog chain sub-steps at 20 per corner
/// period, so the corner bounds the work per second of simulated time).
pub const MAX_CORNER_HZ: f64 = 20_000.0;
/// XOR-ed into `noise_stream` for the nib release thresholds' stream.
pub const STICK_SLIP_STREAM_TAG: u64 = 1 << 40;
/// Receptive fields are cut off this many spreads beyond the strip's edges.
const FIELD_CUTOFF_SPREADS: f64 = 3.0;
/// Longest step the analog chain takes in one go, in periods of the filter corner.
const MAX_SUB_STEP_CORNER_PERIODS: f64 = 1.0 / 20.0;
/// Equivalent noise bandwidth of a two-pole Butterworth low pass, in corner frequencies:
/// (π/4)/sin(π/4).
pub const BUTTERWORTH2_NOISE_BANDWIDTH: f64 =
    std::f64::consts::PI / (2.0 * std::f64::consts::SQRT_2);
/// Longest step of the skin oscillator, in its natural periods (semi-implicit Euler
/// holds its frequency within 0.1 % there).
const MAX_SKIN_STEP_PERIODS: f64 = 1.0 / 100.0;

/// Highest skin resonance on the foam accepted, Hz: the skin is stepped at 100 sub-steps
/// per period, so its resonance bounds the work per simulated second (the default skin
/// rings at a few hundred Hz; a skin 5e-324 m thick, found by the fuzzer, rang at 1e160
/// Hz and its first step never ended).
pub const MAX_SKIN_HZ: f64 = 100_000.0;

/// Why a stress-rate sensor could not be built.
#[derive(Clone, Copy, Debug, PartialEq, Error)]
pub enum StressRateConfigError {
    /// A parameter that must be positive and finite is not.
    #[error("stress-rate sensor {name} must be positive and finite, got {value}")]
    NotPositive {
        /// The offending field.
        name: &'static str,
        /// Its value.
        value: f64,
    },
    /// A parameter that must be zero or positive (and finite) is not.
    #[error("stress-rate sensor {name} must be zero or positive and finite, got {value}")]
    Negative {
        /// The offending field.
        name: &'static str,
        /// Its value.
        value: f64,
    },
    /// The nib tips' kinetic friction ratio is above 1.
    #[error("stress-rate nib tip kinetic/static friction ratio must be at most 1, got {0}")]
    KineticAboveStatic(f64),
    /// A strip position is not finite.
    #[error("stress-rate strip {strip} centre must be finite, got {value} m")]
    BadStripCentre {
        /// Which strip.
        strip: usize,
        /// Its position.
        value: f64,
    },
    /// The low-pass corner is above [`MAX_CORNER_HZ`].
    #[error(
        "stress-rate low-pass corner {0} Hz is above the {MAX_CORNER_HZ} Hz the model supports"
    )]
    CornerTooHigh(f64),
    /// The skin's resonance on the foam is above what the model steps.
    #[error(
        "stress-rate skin resonance {0:.3e} Hz is above the {MAX_SKIN_HZ} Hz the model supports: the skin is too thin or too light for its foam"
    )]
    SkinResonanceTooHigh(f64),
    /// The sample period is zero.
    #[error("stress-rate sample period must be positive")]
    ZeroSamplePeriod,
}

/// The skin's surface texture: protruding cylindrical nibs with spherical ends (§2.2.3).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NibTexture {
    /// Nib length, m (0.8 mm).
    pub length_m: f64,
    /// Nib diameter, m (0.6 mm).
    pub diameter_m: f64,
    /// Centre-to-centre spacing of the hexagonal pattern, m (0.8 mm). Nibs run along the
    /// fingertip at this pitch; columns lie `pitch·√3/2` apart across the arc.
    pub pitch_m: f64,
    /// Young's modulus of the silicone skin and nibs, Pa.
    pub skin_modulus_pa: f64,
    /// Net fraction of a nib's base bending stress that the strip beneath picks up. A
    /// bend puts one side of the base in tension and the other in compression; what
    /// survives averaging over the film is the asymmetry from the strip edges and the
    /// rocking of a nib pushed towards its side: a small number.
    pub film_coupling: f64,
    /// Relative standard deviation of a nib's release deflection from nib to nib and
    /// pluck to pluck (the stick–slip randomness: the tip's real contact with a rough
    /// surface varies). The mean is Coulomb's law at the tip, see
    /// [`NibTexture::release_deflection_m`].
    pub release_spread: f64,
    /// Kinetic over static friction of a nib tip on the object (0.8: the rig's default
    /// slide contact, `plants/src/rig/config.rs`, a usual ratio for rubber on a smooth
    /// hard surface). A released tip slides only until its bend falls back to what
    /// kinetic friction holds, see [`NibTexture::release_drop_fraction`].
    pub tip_kinetic_ratio: f64,
}

impl NibTexture {
    /// Bending stress at a nib's base per metre of tip deflection, Pa/m:
    /// `3·E·d/(2·l²)` for a cylindrical cantilever.
    pub fn base_stress_per_deflection_pa_per_m(&self) -> f64 {
        3.0 * self.skin_modulus_pa * self.diameter_m / (2.0 * self.length_m * self.length_m)
    }

    /// Distance between nib columns across the arc, m.
    pub fn column_spacing_m(&self) -> f64 {
        self.pitch_m * 3f64.sqrt() / 2.0
    }

    /// Lateral stiffness of one nib at its tip, N/m: `3·E·I/l³` with `I = π·d⁴/64`
    /// (a cylindrical cantilever; 37 N/m for the default nib).
    pub fn bending_stiffness_n_per_m(&self) -> f64 {
        let i = std::f64::consts::PI * self.diameter_m.powi(4) / 64.0;
        3.0 * self.skin_modulus_pa * i / self.length_m.powi(3)
    }

    /// Skin area each nib carries in the hexagonal pattern, m² (`pitch²·√3/2`).
    pub fn cell_area_m2(&self) -> f64 {
        self.pitch_m * self.column_spacing_m()
    }

    /// Mean tip deflection at which a dragged nib breaks free, m, under a contact
    /// pressure `pressure_pa` with friction coefficient `mu`: the nib tip sticks while
    /// its bending force stays below static friction on its share of the load,
    /// `k·e < μ·p·A`. So nibs near the contact's edge, where the pressure of a curved
    /// fingertip falls to zero, release after tiny bends and pluck faintly, and the
    /// plucks grow as the slip zone moves in towards the loaded centre (§2.4: "regions
    /// near the edges will give way before the center starts to slip").
    pub fn release_deflection_m(&self, pressure_pa: f64, mu: f64) -> f64 {
        mu.max(0.0) * pressure_pa.max(0.0) * self.cell_area_m2() / self.bending_stiffness_n_per_m()
    }
}

impl NibTexture {
    /// Fraction of its bend a nib loses when its tip breaks free, given the damping
    /// ratio `zeta` of the rubber it is made of. Stick–slip of a spring on a block: the
    /// tip breaks free at static friction (`k·e = μ_s·p·A`) and slides against kinetic
    /// friction, so the spring's rest point is the kinetic level `μ_k/μ_s·e`; the
    /// damped nib overshoots it by the fraction `exp(−πζ/√(1−ζ²))` of a half-cycle
    /// before the tip sticks again at zero speed. The bend therefore drops by
    /// `(1 − μ_k/μ_s)·(1 + exp(−πζ/√(1−ζ²)))` (27 % with the defaults), not to straight:
    /// each pluck is a fraction of the full bend, and the nibs pluck correspondingly
    /// more often under the same micro-slip.
    pub fn release_drop_fraction(&self, zeta: f64) -> f64 {
        let zeta = zeta.clamp(0.0, 0.999_999);
        let overshoot = (-std::f64::consts::PI * zeta / (1.0 - zeta * zeta).sqrt()).exp();
        ((1.0 - self.tip_kinetic_ratio.clamp(0.0, 1.0)) * (1.0 + overshoot)).clamp(0.0, 1.0)
    }
}

impl Default for NibTexture {
    fn default() -> Self {
        NibTexture {
            length_m: 0.8e-3,
            diameter_m: 0.6e-3,
            pitch_m: 0.8e-3,
            skin_modulus_pa: 1.0e6,
            film_coupling: 0.1,
            release_spread: 0.3,
            tip_kinetic_ratio: 0.8,
        }
    }
}

/// The rubber skin as a mass: what it and its nibs weigh on the film when the finger
/// accelerates (step 3 of the module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SkinInertia {
    /// Density of the silicone rubber of skin and nibs, kg/m³ (1100: silicone rubbers
    /// are 1.1–1.2 g/cm³).
    pub density_kg_m3: f64,
    /// Thickness of the skin, m (§2.2.3: 0.8 mm): its whole mass rides on the foam.
    pub thickness_m: f64,
    /// Depth of the film below the skin's surface, m (0.25 mm: the strips are molded
    /// "just beneath the surface", §2.2.3; the receptive spread is the same depth).
    pub film_depth_m: f64,
    /// The foam's foundation modulus, Pa/m: pressure per metre of skin displacement
    /// into it (8.7·10⁶: the §2.2.2 stiffness of 1100 N/m under a half-inch punch, over
    /// the punch's area).
    pub foam_modulus_pa_per_m: f64,
    /// Damping ratio of the skin on the foam (0.3: the "high damping coefficient of the
    /// rubber skin" of §2.3.2, a loss factor of 0.6, which filled silicone and
    /// polyester foam both reach). The nibs are the same rubber: their bending mode
    /// takes the same ratio when a released tip overshoots.
    pub damping_ratio: f64,
}

impl Default for SkinInertia {
    fn default() -> Self {
        let punch = std::f64::consts::PI * 0.25 * 0.0127f64.powi(2);
        SkinInertia {
            density_kg_m3: 1100.0,
            thickness_m: 0.8e-3,
            film_depth_m: 0.25e-3,
            foam_modulus_pa_per_m: 1100.0 / punch,
            damping_ratio: 0.3,
        }
    }
}

impl NibTexture {
    /// Nib volume per area of skin, m (a cylinder of the nib's diameter and length per
    /// hexagonal cell of the pitch): the nibs' mass per area over the density.
    pub fn volume_per_area_m(&self) -> f64 {
        let nib = std::f64::consts::PI * 0.25 * self.diameter_m.powi(2) * self.length_m;
        let cell = self.pitch_m * self.pitch_m * 3f64.sqrt() / 2.0;
        nib / cell
    }
}

/// Construction and electronics of one multi-element stress-rate sensor.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StressRateSensorConfig {
    /// Arc position of each strip's centre line on the fingertip surface, m (strip 0 at
    /// the most negative arc, as in the percepts). Default: four strips at 3.2 mm
    /// spacing centred on θ = 0 (±1.6, ±4.8 mm).
    pub strip_centres_m: [f64; N_STRESS_STRIPS],
    /// Strip width across the arc, m (0.8 mm).
    pub strip_width_m: f64,
    /// Active strip length along the fingertip axis, m (the strips run through the
    /// 45 mm fingertip).
    pub strip_length_m: f64,
    /// Spread (standard deviation) of the stress spreading through the skin above the
    /// film, m: how far beyond its edges a strip feels (about the film's depth).
    pub receptive_spread_m: f64,
    /// The skin's nib texture.
    pub nibs: NibTexture,
    /// The skin's mass, damping and the foam under it.
    pub skin: SkinInertia,
    /// PVDF charge per unit stress through the film's thickness, C/N (33 pC/N).
    pub d33_c_per_n: f64,
    /// PVDF charge per unit in-plane stress along the slip direction, C/N (23 pC/N).
    pub d31_c_per_n: f64,
    /// Feedback resistor of the current-to-voltage converter, Ω (eq 2.1).
    pub feedback_resistance_ohm: f64,
    /// Voltage gain of the amplifier after the converter.
    pub amplifier_gain: f64,
    /// −3 dB corner of the two-pole low pass, Hz (30 Hz: optimal for incipient slip; at
    /// most [`MAX_CORNER_HZ`]; the "unfiltered" traces of Fig 2.11 are a corner far
    /// above the band of interest).
    pub low_pass_corner_hz: f64,
    /// Spectral density of the amplifier's white noise at its output, before the
    /// filter, V/√Hz. Its filtered RMS is this times `√(1.11·f_c)`.
    pub noise_density_v_per_rt_hz: f64,
    /// A/D resolution, V (0: ideal converter).
    pub adc_resolution_v: f64,
    /// A/D sample rate and delivery latency.
    pub rate: SampleRate,
    /// Noise stream of this sensor's amplifier (one per sensor in a plant; the nib
    /// thresholds use `noise_stream ^ STICK_SLIP_STREAM_TAG`).
    pub noise_stream: u64,
}

impl Default for StressRateSensorConfig {
    /// The §2.2.3 sensor.
    ///
    /// **Gain.** `G = d₃₃·b·L·R_f·A_v = 33 pC/N · 0.8 mm · 45 mm · 10 MΩ · 100 =
    /// 1.19 µV per Pa/s`, from physical constants and none of them chosen for an
    /// outcome: `d₃₃` is the thesis's (§2.2.3, 33·10⁻¹² (C/m²)/(N/m²)); the strip runs
    /// the 45 mm fingertip (§2.2.3) and is one nib pitch wide (0.8 mm, three nib
    /// columns); the thesis gives no values for the converter, so `R_f` = 10 MΩ and
    /// `A_v` = 100 are assumed: ordinary values for a FET-input current-to-voltage
    /// converter and the gain stage after it, not fitted to any figure. The Fig 2.8 peak (≈ 100 mV) is then a prediction that the contact
    /// scenario checks.
    ///
    /// **Noise.** 0.26 mV/√Hz at the output (1.50 mV RMS at 30 Hz): §2.3.2 set the 15 mV threshold "based on
    /// sensor noise levels to provide reliable contact detection"; a threshold ten
    /// standard deviations above the 30 Hz noise (a false alarm less than once in
    /// 10²⁰ samples) puts that noise at 1.5 mV RMS, and 1.5 mV / √(1.11 · 30 Hz) is
    /// the density. The thermal noise of `R_f` alone, ×100, is 41 µV/√Hz; the rest is
    /// the op-amp's and pickup's.
    ///
    /// Nibs: E = 1 MPa silicone, 10 % net film coupling, release at Coulomb's limit at
    /// the tip ± 30 %, back to the kinetic level (μ_k/μ_s = 0.8) with the rubber's
    /// damped overshoot. Sampling at 3 kHz as in the thesis's recordings; the analog chain and the
    /// A/D add no delay beyond the filter's own.
    fn default() -> Self {
        StressRateSensorConfig {
            strip_centres_m: [-4.8e-3, -1.6e-3, 1.6e-3, 4.8e-3],
            strip_width_m: 0.8e-3,
            strip_length_m: 0.045,
            receptive_spread_m: 0.25e-3,
            nibs: NibTexture::default(),
            skin: SkinInertia::default(),
            d33_c_per_n: 33e-12,
            d31_c_per_n: 23e-12,
            feedback_resistance_ohm: 10e6,
            amplifier_gain: 100.0,
            low_pass_corner_hz: 30.0,
            noise_density_v_per_rt_hz: 0.26e-3,
            adc_resolution_v: 0.0,
            rate: SampleRate {
                period_ns: 333_333,
                latency_ns: 0,
            },
            noise_stream: 0x5354_5245_5353,
        }
    }
}

impl StressRateSensorConfig {
    /// Output volts per Pa/s of normal stress rate under a strip, before the filter:
    /// `d₃₃ · strip area · R_f · A_v` (eq 2.1).
    pub fn gain_v_per_pa_per_s(&self) -> f64 {
        self.d33_c_per_n
            * self.strip_width_m
            * self.strip_length_m
            * self.feedback_resistance_ohm
            * self.amplifier_gain
    }

    /// RMS of the amplifier noise at the filter's output, V:
    /// `e_n·√(1.11·f_c)`.
    pub fn filtered_noise_rms_v(&self) -> f64 {
        self.noise_density_v_per_rt_hz
            * (BUTTERWORTH2_NOISE_BANDWIDTH * self.low_pass_corner_hz).sqrt()
    }

    /// Mass per area above the film, kg/m² (rubber over the film and the nibs): what
    /// presses on the film per m/s² of skin acceleration.
    pub fn mass_above_film_kg_m2(&self) -> f64 {
        self.skin.density_kg_m3 * (self.skin.film_depth_m + self.nibs.volume_per_area_m())
    }

    /// Mass per area of the whole skin and nibs on the foam, kg/m².
    pub fn skin_mass_kg_m2(&self) -> f64 {
        self.skin.density_kg_m3 * (self.skin.thickness_m + self.nibs.volume_per_area_m())
    }

    /// Natural frequency of the skin on the foam, rad/s.
    pub fn skin_rate_rad_s(&self) -> f64 {
        (self.skin.foam_modulus_pa_per_m / self.skin_mass_kg_m2()).sqrt()
    }

    /// Nibs simulated along each column: the strip length over the nib pitch, at least
    /// one and at most [`MAX_NIB_ROWS`].
    pub fn nib_rows(&self) -> usize {
        ((self.strip_length_m / self.nibs.pitch_m).round() as usize).clamp(1, MAX_NIB_ROWS)
    }

    /// Checks every parameter.
    pub fn validate(&self) -> Result<(), StressRateConfigError> {
        for (strip, &value) in self.strip_centres_m.iter().enumerate() {
            if !value.is_finite() {
                return Err(StressRateConfigError::BadStripCentre { strip, value });
            }
        }
        let n = &self.nibs;
        for (name, value) in [
            ("strip_width_m", self.strip_width_m),
            ("strip_length_m", self.strip_length_m),
            ("nibs.length_m", n.length_m),
            ("nibs.diameter_m", n.diameter_m),
            ("nibs.pitch_m", n.pitch_m),
            ("nibs.skin_modulus_pa", n.skin_modulus_pa),
            ("d33_c_per_n", self.d33_c_per_n),
            ("feedback_resistance_ohm", self.feedback_resistance_ohm),
            ("amplifier_gain", self.amplifier_gain),
            ("low_pass_corner_hz", self.low_pass_corner_hz),
            ("skin.density_kg_m3", self.skin.density_kg_m3),
            ("skin.thickness_m", self.skin.thickness_m),
            (
                "skin.foam_modulus_pa_per_m",
                self.skin.foam_modulus_pa_per_m,
            ),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(StressRateConfigError::NotPositive { name, value });
            }
        }
        for (name, value) in [
            ("receptive_spread_m", self.receptive_spread_m),
            ("nibs.film_coupling", n.film_coupling),
            ("nibs.release_spread", n.release_spread),
            ("nibs.tip_kinetic_ratio", n.tip_kinetic_ratio),
            ("d31_c_per_n", self.d31_c_per_n),
            ("noise_density_v_per_rt_hz", self.noise_density_v_per_rt_hz),
            ("skin.film_depth_m", self.skin.film_depth_m),
            ("skin.damping_ratio", self.skin.damping_ratio),
            ("adc_resolution_v", self.adc_resolution_v),
        ] {
            if !(value.is_finite() && value >= 0.0) {
                return Err(StressRateConfigError::Negative { name, value });
            }
        }
        if n.tip_kinetic_ratio > 1.0 {
            // Kinetic friction is at most static friction.
            return Err(StressRateConfigError::KineticAboveStatic(
                n.tip_kinetic_ratio,
            ));
        }
        if self.low_pass_corner_hz > MAX_CORNER_HZ {
            return Err(StressRateConfigError::CornerTooHigh(
                self.low_pass_corner_hz,
            ));
        }
        let skin_hz = self.skin_rate_rad_s() / std::f64::consts::TAU;
        if skin_hz.is_nan() || skin_hz > MAX_SKIN_HZ {
            return Err(StressRateConfigError::SkinResonanceTooHigh(skin_hz));
        }
        if self.rate.period_ns == 0 {
            return Err(StressRateConfigError::ZeroSamplePeriod);
        }
        Ok(())
    }

    /// Receptive-field weight at distance `u` from a strip's centre line, per metre (the
    /// box of the strip's width blurred by the spread; integrates to 1).
    pub fn receptive_weight_per_m(&self, u_m: f64) -> f64 {
        let half = 0.5 * self.strip_width_m;
        let s = self.receptive_spread_m;
        let inside = if s > 0.0 {
            let phi = |z: f64| 0.5 * (1.0 + erf(z / (s * std::f64::consts::SQRT_2)));
            phi(u_m + half) - phi(u_m - half)
        } else if u_m.abs() <= half {
            1.0
        } else {
            0.0
        };
        inside / self.strip_width_m
    }
}

/// The error function, Abramowitz & Stegun 7.1.26 (absolute error below 1.5·10⁻⁷): only
/// used to lay out receptive-field weights.
fn erf(x: f64) -> f64 {
    let t = 1.0 / (1.0 + 0.327_591_1 * x.abs());
    let poly = t
        * (0.254_829_592
            + t * (-0.284_496_736
                + t * (1.421_413_741 + t * (-1.453_152_027 + t * 1.061_405_429))));
    let y = 1.0 - poly * (-x * x).exp();
    if x >= 0.0 { y } else { -y }
}

/// The nibs under one strip: bend and release deflection of each.
#[derive(Clone, Copy, Debug)]
struct StripNibs {
    /// Tip deflection of each nib, m along +x.
    deflection_m: [[f64; MAX_NIB_ROWS]; NIB_COLUMNS],
    /// Deflection at which each nib next breaks free, m.
    release_factor: [[f64; MAX_NIB_ROWS]; NIB_COLUMNS],
    /// Micro-slip at each column at the previous step, m.
    previous_slip_m: [f64; NIB_COLUMNS],
    /// Sum of each column's deflections, m.
    column_sum_m: [f64; NIB_COLUMNS],
}

/// One fingertip's four-strip stress-rate sensor.
#[derive(Clone, Debug)]
pub struct StressRateSensor {
    config: StressRateSensorConfig,
    /// Receptive field: offsets from a strip's centre line and their weights (sum 1).
    field_offsets_m: [f64; FIELD_POINTS],
    field_weights: [f64; FIELD_POINTS],
    /// Nib columns: offsets from a strip's centre line and their weights (sum 1).
    column_offsets_m: [f64; NIB_COLUMNS],
    column_weights: [f64; NIB_COLUMNS],
    nib_rows: usize,
    /// `κ·3Ed/(2l²)·d₃₁/d₃₃`: equivalent normal stress per metre of mean nib deflection.
    nib_stress_per_m: f64,
    /// `d₃₁/d₃₃`.
    in_plane_ratio: f64,
    gain_v_per_pa_per_s: f64,
    /// `μ_f`, kg/m², and the skin mode's `ω_s`, rad/s.
    mass_above_film_kg_m2: f64,
    skin_rate_rad_s: f64,
    /// Skin displacement relative to the fingertip mass, m, and its rate, m/s.
    skin_z_m: f64,
    skin_z_m_s: f64,
    /// Fingertip-mass acceleration at the end of the last step, m/s².
    last_acceleration_m_s2: f64,
    /// Skin acceleration at the end of the last step, m/s².
    skin_acceleration_m_s2: f64,
    nibs: [StripNibs; N_STRESS_STRIPS],
    previous_stress_pa: [f64; N_STRESS_STRIPS],
    primed: bool,
    filters: [LowPass2; N_STRESS_STRIPS],
    output_v: [f64; N_STRESS_STRIPS],
    amplifier_noise: NoiseSource,
    stick_slip: NoiseSource,
    channel: SampledChannel<[f64; N_STRESS_STRIPS]>,
}

impl StressRateSensor {
    /// A sensor at rest, seeded with 0 (call [`StressRateSensor::reset`] with the run's
    /// seed).
    pub fn new(config: StressRateSensorConfig) -> Result<Self, StressRateConfigError> {
        config.validate()?;
        let reach = 0.5 * config.strip_width_m + FIELD_CUTOFF_SPREADS * config.receptive_spread_m;
        let mut field_offsets_m = [0.0; FIELD_POINTS];
        let mut field_weights = [0.0; FIELD_POINTS];
        let h = 2.0 * reach / FIELD_POINTS as f64;
        for (j, (u, w)) in field_offsets_m
            .iter_mut()
            .zip(field_weights.iter_mut())
            .enumerate()
        {
            *u = -reach + (j as f64 + 0.5) * h;
            *w = config.receptive_weight_per_m(*u);
        }
        normalise(&mut field_weights);
        let spacing = config.nibs.column_spacing_m();
        let column_offsets_m = [-spacing, 0.0, spacing];
        let mut column_weights = column_offsets_m.map(|u| config.receptive_weight_per_m(u));
        normalise(&mut column_weights);
        let in_plane_ratio = config.d31_c_per_n / config.d33_c_per_n;
        let nib_stress_per_m = config.nibs.film_coupling
            * config.nibs.base_stress_per_deflection_pa_per_m()
            * in_plane_ratio;
        // Designed for the sample rate; re-designed for the physics step on first use.
        let rate_hz = 1e9 / config.rate.period_ns as f64;
        let filter = LowPass2::new(
            config.low_pass_corner_hz,
            rate_hz.max(40.0 * config.low_pass_corner_hz),
        )
        .expect("a validated corner is below the Nyquist frequency of 40 corners");
        let mut sensor = StressRateSensor {
            config,
            field_offsets_m,
            field_weights,
            column_offsets_m,
            column_weights,
            nib_rows: config.nib_rows(),
            nib_stress_per_m,
            in_plane_ratio,
            gain_v_per_pa_per_s: config.gain_v_per_pa_per_s(),
            mass_above_film_kg_m2: config.mass_above_film_kg_m2(),
            skin_rate_rad_s: config.skin_rate_rad_s(),
            skin_z_m: 0.0,
            skin_z_m_s: 0.0,
            last_acceleration_m_s2: 0.0,
            skin_acceleration_m_s2: 0.0,
            nibs: [StripNibs {
                deflection_m: [[0.0; MAX_NIB_ROWS]; NIB_COLUMNS],
                release_factor: [[0.0; MAX_NIB_ROWS]; NIB_COLUMNS],
                previous_slip_m: [0.0; NIB_COLUMNS],
                column_sum_m: [0.0; NIB_COLUMNS],
            }; N_STRESS_STRIPS],
            previous_stress_pa: [0.0; N_STRESS_STRIPS],
            primed: false,
            filters: [filter; N_STRESS_STRIPS],
            output_v: [0.0; N_STRESS_STRIPS],
            amplifier_noise: NoiseSource::new(0, config.noise_stream),
            stick_slip: NoiseSource::new(0, config.noise_stream ^ STICK_SLIP_STREAM_TAG),
            channel: SampledChannel::new(config.rate),
        };
        sensor.reset(0);
        Ok(sensor)
    }

    /// The configuration.
    pub fn config(&self) -> &StressRateSensorConfig {
        &self.config
    }

    /// Starts a run seeded with `seed`: filters at rest, nibs straight, samples
    /// forgotten; the first step after a reset only primes the stress history (a sensor
    /// switched on under load reads no step).
    pub fn reset(&mut self, seed: u64) {
        self.amplifier_noise.reseed(seed);
        self.stick_slip.reseed(seed);
        for filter in &mut self.filters {
            filter.reset();
        }
        let nibs = self.config.nibs;
        for strip in &mut self.nibs {
            strip.deflection_m = [[0.0; MAX_NIB_ROWS]; NIB_COLUMNS];
            strip.previous_slip_m = [0.0; NIB_COLUMNS];
            strip.column_sum_m = [0.0; NIB_COLUMNS];
            for column in &mut strip.release_factor {
                for release in column.iter_mut() {
                    *release = draw_release_factor(&mut self.stick_slip, &nibs);
                }
            }
        }
        self.previous_stress_pa = [0.0; N_STRESS_STRIPS];
        self.output_v = [0.0; N_STRESS_STRIPS];
        self.skin_z_m = 0.0;
        self.skin_z_m_s = 0.0;
        self.last_acceleration_m_s2 = 0.0;
        self.skin_acceleration_m_s2 = 0.0;
        self.primed = false;
        self.channel.reset();
    }

    /// Advances the sensor over a physics step of `dt_s` ending at `now_ns`, in which the
    /// contact reached the state `patch` and the fingertip mass that carries the skin
    /// reached the absolute acceleration `acceleration_m_s2` along the outward normal
    /// (interpolated linearly over the step), and lets the A/D sample if due.
    pub fn step(&mut self, now_ns: Nanos, dt_s: f64, patch: &ContactPatch, acceleration_m_s2: f64) {
        if dt_s.is_finite() && dt_s > 0.0 {
            let a = if acceleration_m_s2.is_finite() {
                acceleration_m_s2
            } else {
                0.0
            };
            self.advance_skin(dt_s, a);
            self.advance_analog(dt_s, patch);
        }
        let (output, resolution) = (self.output_v, self.config.adc_resolution_v);
        self.channel
            .step(now_ns, || output.map(|v| quantise(v, resolution)));
    }

    /// The latest delivered sample of the four filtered strip voltages, V: positive while
    /// the stress under a strip rises (pressing on), negative while it falls (lifting
    /// off), zero-mean noise while it is steady.
    pub fn read(&mut self) -> Option<Stamped<[f64; N_STRESS_STRIPS]>> {
        self.channel.read()
    }

    /// The filtered strip voltages now (before the A/D), V.
    pub fn analog_output_v(&self) -> [f64; N_STRESS_STRIPS] {
        self.output_v
    }

    /// The skin's absolute acceleration along the outward normal at the end of the last
    /// step, m/s² (out of contact).
    pub fn skin_acceleration_m_s2(&self) -> f64 {
        self.skin_acceleration_m_s2
    }

    /// The skin on the foam, driven by the fingertip mass's acceleration ramping from
    /// the last step's to `a_end` (semi-implicit Euler in sub-steps of at most a
    /// hundredth of the skin's period).
    fn advance_skin(&mut self, dt_s: f64, a_end: f64) {
        let w = self.skin_rate_rad_s;
        let zeta = self.config.skin.damping_ratio;
        let max_h = MAX_SKIN_STEP_PERIODS * std::f64::consts::TAU / w;
        let n = (dt_s / max_h).ceil().max(1.0);
        let h = dt_s / n;
        let a_start = self.last_acceleration_m_s2;
        let (mut z, mut zd) = (self.skin_z_m, self.skin_z_m_s);
        for k in 1..=n as usize {
            let a_c = a_start + (a_end - a_start) * (k as f64 / n);
            zd += h * (-w * w * z - 2.0 * zeta * w * zd - a_c);
            z += h * zd;
        }
        // a_s = a_c + z̈ = −ω²z − 2ζωż.
        self.skin_z_m = z;
        self.skin_z_m_s = zd;
        self.last_acceleration_m_s2 = a_end;
        self.skin_acceleration_m_s2 = -w * w * z - 2.0 * zeta * w * zd;
    }

    fn advance_analog(&mut self, dt_s: f64, patch: &ContactPatch) {
        let mut stress = [0.0; N_STRESS_STRIPS];
        for (i, sigma) in stress.iter_mut().enumerate() {
            *sigma = self.strip_stress_pa(i, patch);
        }
        let max_sub_step = MAX_SUB_STEP_CORNER_PERIODS / self.config.low_pass_corner_hz;
        let sub_steps = (dt_s / max_sub_step).ceil().max(1.0);
        let h = dt_s / sub_steps;
        let noise_sigma = self.config.noise_density_v_per_rt_hz / (2.0 * h).sqrt();
        let strips = stress
            .iter()
            .zip(self.previous_stress_pa.iter_mut())
            .zip(self.filters.iter_mut().zip(self.output_v.iter_mut()));
        for ((&sigma, previous), (filter, output)) in strips {
            let rate = if self.primed {
                (sigma - *previous) / dt_s
            } else {
                0.0
            };
            *previous = sigma;
            filter
                .set_sample_rate(1.0 / h)
                .expect("sub-steps keep the corner far below Nyquist");
            for _ in 0..sub_steps as usize {
                let raw =
                    self.gain_v_per_pa_per_s * rate + self.amplifier_noise.gaussian(noise_sigma);
                *output = filter.step(raw);
            }
        }
        self.primed = true;
    }

    /// Strip `i`'s equivalent normal stress (charge over `d₃₃·area`), Pa, updating the
    /// nibs under it.
    fn strip_stress_pa(&mut self, i: usize, patch: &ContactPatch) -> f64 {
        let centre = self.config.strip_centres_m[i];
        let mut field = 0.0;
        // Fraction of the receptive field where the skin is free (out of contact).
        let mut free = 1.0;
        if patch.in_contact() {
            free = 0.0;
            for (u, w) in self.field_offsets_m.iter().zip(&self.field_weights) {
                let x = centre + u;
                field += w
                    * (patch.normal_stress_pa(x)
                        + self.in_plane_ratio * patch.shear_surface_stress_pa(x));
                if !patch.in_contact_at(x) {
                    free += w;
                }
            }
        }
        field += free * self.mass_above_film_kg_m2 * self.skin_acceleration_m_s2;
        let rows = self.nib_rows;
        let nibs = self.config.nibs;
        let strip = &mut self.nibs[i];
        let mut mean_deflection = 0.0;
        for k in 0..NIB_COLUMNS {
            let x = centre + self.column_offsets_m[k];
            let touching = patch.in_contact_at(x);
            let slipping = patch.in_slip_annulus(x);
            let slip = patch.microslip_m(x);
            let slip_step = slip - strip.previous_slip_m[k];
            strip.previous_slip_m[k] = slip;
            let deflections = &mut strip.deflection_m[k][..rows];
            if !touching {
                // Lifted off the object: the nibs spring back straight.
                if strip.column_sum_m[k] != 0.0 || deflections.iter().any(|&e| e != 0.0) {
                    deflections.fill(0.0);
                }
                strip.column_sum_m[k] = 0.0;
            } else if slipping && self.primed {
                let releases = &mut strip.release_factor[k][..rows];
                let release_m = nibs.release_deflection_m(
                    patch.normal_stress_pa(x),
                    patch.load().friction_coefficient,
                );
                let keep = 1.0 - nibs.release_drop_fraction(self.config.skin.damping_ratio);
                let mut sum = 0.0;
                for (e, factor) in deflections.iter_mut().zip(releases.iter_mut()) {
                    *e += slip_step;
                    let threshold = *factor * release_m;
                    if e.abs() >= threshold {
                        // The tip slides until the bend is back at the kinetic level of
                        // the friction it broke free from (less the overshoot).
                        *e = e.signum() * threshold * keep;
                        *factor = draw_release_factor(&mut self.stick_slip, &nibs);
                    }
                    sum += *e;
                }
                strip.column_sum_m[k] = sum;
            }
            // Stuck nibs keep their bend (and the column its sum).
            let sum = strip.column_sum_m[k];
            mean_deflection += self.column_weights[k] * sum / rows as f64;
        }
        field + self.nib_stress_per_m * mean_deflection
    }
}

/// One nib's release deflection over the mean: Gaussian around 1, kept above a fifth.
fn draw_release_factor(source: &mut NoiseSource, nibs: &NibTexture) -> f64 {
    (1.0 + nibs.release_spread * source.gaussian(1.0)).max(0.2)
}

fn normalise<const N: usize>(weights: &mut [f64; N]) {
    let total: f64 = weights.iter().sum();
    if total > 0.0 {
        for w in weights.iter_mut() {
            *w /= total;
        }
    }
}

#[cfg(test)]
mod tests;
