//! Turning a node test's channel scripts into the percepts of each tick: every channel
//! sampled (and held between samples, stale) as its `Sampling` says.

use deft_framework::{
    N_STRESS_STRIPS, Nanos, Percepts, PlanarWrench, Stamped, TACTILE_COLS, TACTILE_ROWS,
    TactileFrame, ToolState, Wrench, seconds_to_nanos,
};
use deft_plants::noise::NoiseSource;
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

use crate::spec::{ChannelSpec, SamplingSpec, SignalSpec};

/// One channel's script with its sample-and-hold state.
struct Channel {
    spec: ChannelSpec,
    next_sample_ns: Nanos,
    noise: NoiseSource,
    /// Whether a sample has been taken (so the channel is present).
    sampled: bool,
    last_ns: Nanos,
}

/// All channels of a test.
pub struct Script {
    channels: Vec<Channel>,
    percepts: Percepts,
}

impl Script {
    /// The script of `channels`, noise seeded with `seed` (each channel its own stream).
    pub fn new(channels: &[ChannelSpec], seed: u64) -> Self {
        let channels = (channels.iter().enumerate())
            .map(|(i, spec)| Channel {
                next_sample_ns: seconds_to_nanos(sampling(spec).from).unwrap_or(Nanos::MAX),
                spec: spec.clone(),
                noise: NoiseSource::new(seed, i as u64),
                sampled: false,
                last_ns: 0,
            })
            .collect();
        Script {
            channels,
            percepts: Percepts::default(),
        }
    }

    /// The percepts at `now_ns`.
    pub fn at(&mut self, now_ns: Nanos) -> &Percepts {
        self.percepts.time_ns = now_ns;
        for ch in &mut self.channels {
            let s = sampling(&ch.spec);
            let until_ns = s.until.and_then(seconds_to_nanos).unwrap_or(Nanos::MAX);
            let fresh = now_ns >= ch.next_sample_ns && now_ns <= until_ns;
            if fresh {
                ch.sampled = true;
                ch.last_ns = now_ns;
                let every = s.every.and_then(seconds_to_nanos).unwrap_or(1).max(1);
                ch.next_sample_ns = ch.next_sample_ns.saturating_add(every).max(now_ns + 1);
                let t_s = deft_framework::nanos_to_seconds(now_ns);
                write(
                    &mut self.percepts,
                    &ch.spec,
                    t_s,
                    now_ns,
                    s.noise,
                    &mut ch.noise,
                );
            } else if ch.sampled {
                mark_stale(&mut self.percepts, &ch.spec);
            }
        }
        &self.percepts
    }
}

fn sampling(spec: &ChannelSpec) -> &SamplingSpec {
    match spec {
        ChannelSpec::FingerForce(c) => &c.sampling,
        ChannelSpec::Tool(c) => &c.sampling,
        ChannelSpec::Wrist(c) => &c.sampling,
        ChannelSpec::TipWrench(c) => &c.sampling,
        ChannelSpec::Strips(c) => &c.sampling,
        ChannelSpec::Tactile(c) => &c.sampling,
        ChannelSpec::TactileContact(c) => &c.sampling,
        ChannelSpec::Vision(c) => &c.sampling,
    }
}

fn stamp<T>(value: T, now_ns: Nanos) -> Option<Stamped<T>> {
    Some(Stamped {
        value,
        sampled_ns: now_ns,
        fresh: true,
    })
}

/// Writes a fresh sample of `spec` at `t_s`.
fn write(
    p: &mut Percepts,
    spec: &ChannelSpec,
    t_s: f64,
    now_ns: Nanos,
    sigma: f64,
    noise: &mut NoiseSource,
) {
    // Every value draws its noise (zero when `sigma` is), so each channel's stream is the
    // same whatever its noise level.
    let mut v = |s: &SignalSpec| s.at(t_s) + noise.gaussian(sigma);
    match spec {
        ChannelSpec::FingerForce(c) => {
            p.fingers[usize::from(c.finger)].contact_force_n = stamp(v(&c.force), now_ns);
        }
        ChannelSpec::Tool(c) => {
            let (x, y, z) = (v(&c.x), v(&c.y), v(&c.z));
            let yaw = v(&c.yaw_deg).to_radians();
            let opening_m = v(&c.opening);
            // Pointing down, as the integrator plant's tool: jaw axis along −base y at yaw 0.
            let down = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI);
            let rotation = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), yaw) * down;
            let pose_in_base = Isometry3::from_parts(Translation3::new(x, y, z), rotation);
            p.tool = stamp(
                ToolState {
                    pose_in_base,
                    opening_m,
                },
                now_ns,
            );
        }
        ChannelSpec::Wrist(c) => {
            let force_n = Vector3::new(v(&c.fx), v(&c.fy), v(&c.fz));
            let w = Wrench {
                force_n,
                torque_nm: Vector3::zeros(),
            };
            p.wrist = stamp(w, now_ns);
        }
        ChannelSpec::TipWrench(c) => {
            let w = PlanarWrench {
                fx_n: v(&c.fx),
                fy_n: v(&c.fy),
                m_nm: v(&c.m),
            };
            p.fingers[usize::from(c.finger)].tip_wrench = stamp(w, now_ns);
        }
        ChannelSpec::Strips(c) => {
            let mut volts = [0.0; N_STRESS_STRIPS];
            for (out, s) in volts.iter_mut().zip(&c.volts) {
                *out = v(s);
            }
            p.fingers[usize::from(c.finger)].stress_rate_v = stamp(volts, now_ns);
        }
        ChannelSpec::Tactile(c) => {
            let scale = c.scale.at(t_s);
            let mut frame = TactileFrame::default();
            for i in 0..TACTILE_ROWS {
                for j in 0..TACTILE_COLS {
                    let pa = c.pressure_pa[i][j] * scale;
                    frame.pressure_pa[i][j] = pa + noise.gaussian(sigma);
                }
            }
            p.fingers[usize::from(c.finger)].tactile = stamp(frame, now_ns);
        }
        ChannelSpec::TactileContact(c) => {
            let (arc, axial, force) = (c.arc.at(t_s), c.axial.at(t_s), c.force.at(t_s));
            let mut frame = TactileFrame::default();
            let spot = |(s, a): (f64, f64)| {
                let d2 = (s - arc).powi(2) + (a - axial).powi(2);
                (-d2 / (2.0 * c.spread * c.spread)).exp()
            };
            let mut sum = 0.0;
            for i in 0..TACTILE_ROWS {
                for j in 0..TACTILE_COLS {
                    let w = spot(frame.taxel_position_m(i, j));
                    frame.pressure_pa[i][j] = w;
                    sum += w;
                }
            }
            // Scaled so that the array's total force is the contact force.
            let scale = if sum > 0.0 {
                force / (sum * frame.taxel_area_m2)
            } else {
                0.0
            };
            for row in &mut frame.pressure_pa {
                for pa in row.iter_mut() {
                    *pa = *pa * scale + noise.gaussian(sigma);
                }
            }
            p.fingers[usize::from(c.finger)].tactile = stamp(frame, now_ns);
        }
        ChannelSpec::Vision(c) => {
            let tool = p.tool.map(|t| t.value.pose_in_base);
            let frame = super::vision::frame(c, tool, t_s, sigma, noise);
            p.vision = stamp(frame, now_ns);
        }
    }
}

/// Marks the held sample of `spec` as not fresh.
fn mark_stale(p: &mut Percepts, spec: &ChannelSpec) {
    fn stale<T>(s: &mut Option<Stamped<T>>) {
        if let Some(s) = s {
            s.fresh = false;
        }
    }
    match spec {
        ChannelSpec::FingerForce(c) => stale(&mut p.fingers[usize::from(c.finger)].contact_force_n),
        ChannelSpec::Tool(_) => stale(&mut p.tool),
        ChannelSpec::Wrist(_) => stale(&mut p.wrist),
        ChannelSpec::TipWrench(c) => stale(&mut p.fingers[usize::from(c.finger)].tip_wrench),
        ChannelSpec::Strips(c) => stale(&mut p.fingers[usize::from(c.finger)].stress_rate_v),
        ChannelSpec::Tactile(c) => stale(&mut p.fingers[usize::from(c.finger)].tactile),
        ChannelSpec::TactileContact(c) => stale(&mut p.fingers[usize::from(c.finger)].tactile),
        ChannelSpec::Vision(_) => stale(&mut p.vision),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::load::ron_options;

    fn script(text: &str) -> Script {
        let channels: Vec<ChannelSpec> = ron_options().from_str(text).unwrap();
        Script::new(&channels, 1)
    }

    #[test]
    fn a_synthesised_contact_carries_its_force_centred_where_it_is_placed() {
        let mut s = script(
            "[TactileContact(finger: 1, arc: Constant(0.003), axial: Constant(-0.001), force: Constant(0.8))]",
        );
        let frame = s.at(0).fingers[1].tactile.unwrap().value;
        assert!((frame.total_force_n() - 0.8).abs() < 1e-12);
        let (mut arc, mut axial, mut sum) = (0.0, 0.0, 0.0);
        for i in 0..TACTILE_ROWS {
            for j in 0..TACTILE_COLS {
                let (s, a) = frame.taxel_position_m(i, j);
                let p = frame.pressure_pa[i][j];
                (arc, axial, sum) = (arc + s * p, axial + a * p, sum + p);
            }
        }
        // Well inside the array, the centroid lands on the contact.
        assert!((arc / sum - 0.003).abs() < 1e-4 && (axial / sum + 0.001).abs() < 1e-4);
    }

    #[test]
    fn signals_step_ramp_and_interpolate() {
        let s = |text: &str| ron_options().from_str::<SignalSpec>(text).unwrap();
        assert_eq!(s("Step(at: 0.5, from: 1.0, to: 2.0)").at(0.49), 1.0);
        assert_eq!(s("Step(at: 0.5, from: 1.0, to: 2.0)").at(0.5), 2.0);
        assert_eq!(s("Ramp(start: 1.0, end: 2.0, to: 4.0)").at(1.5), 2.0);
        assert_eq!(s("Ramp(start: 1.0, end: 2.0, to: 4.0)").at(3.0), 4.0);
        let p = s("Points([(0.0, 0.0), (1.0, 10.0), (2.0, 0.0)])");
        assert_eq!(
            (p.at(-1.0), p.at(0.25), p.at(1.5), p.at(9.0)),
            (0.0, 2.5, 5.0, 0.0)
        );
    }

    #[test]
    fn a_slow_channel_is_held_stale_between_samples_and_absent_before_its_first() {
        let mut s = script(
            "[FingerForce(finger: 0, force: Ramp(start: 0.0, end: 1.0, to: 1.0), \
              sampling: Sampling(every: 0.1, from: 0.2, until: 0.5))]",
        );
        let force = |s: &mut Script, ms: u64| s.at(ms * 1_000_000).fingers[0].contact_force_n;
        assert_eq!(force(&mut s, 100), None);
        let first = force(&mut s, 200).unwrap();
        assert!(first.fresh && (first.value - 0.2).abs() < 1e-12);
        let held = force(&mut s, 250).unwrap();
        assert!(!held.fresh && held.value == first.value && held.sampled_ns == first.sampled_ns);
        assert!(force(&mut s, 300).unwrap().fresh);
        // After `until` the last sample is held.
        assert!(force(&mut s, 500).unwrap().fresh);
        let late = force(&mut s, 700).unwrap();
        assert!(!late.fresh && (late.value - 0.5).abs() < 1e-12);
    }
}
