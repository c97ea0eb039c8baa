//! Torque-vs-angle records of a torsion test (the thesis's servo and torque sensor,
//! §4.1.4): the test inputs (the exponential chirp, a step, a ramp and hold), sensor noise,
//! and the CSV form `t,angle,torque` (s, rad, N·m).

use crate::FrogError;
use rand::SeedableRng;
use rand_distr::{Distribution, Normal};
use serde::{Deserialize, Serialize};
use std::f64::consts::{PI, TAU};

/// Most samples a record may hold (a 10 h test at 100 Hz): bounds the memory a CSV can ask
/// for.
pub const MAX_SAMPLES: usize = 4_000_000;

/// A record sampled every `dt` seconds: flexure angle (rad) and torque (N·m).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TorqueRecord {
    pub dt: f64,
    pub angle: Vec<f64>,
    pub torque: Vec<f64>,
}

/// The chirp test of §4.1.4: a quick move from 0 to `center` over `lead_in` s, then
/// `center + amplitude · sin φ(t)` with the frequency falling exponentially from `f_start`
/// to `f_end` (Hz) over `duration` s.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ChirpSpec {
    /// rad.
    pub center: f64,
    /// rad.
    pub amplitude: f64,
    pub f_start: f64,
    pub f_end: f64,
    /// s, of the chirp itself.
    pub duration: f64,
    /// s, of the move from 0 to `center`.
    pub lead_in: f64,
    /// Sample period, s.
    pub dt: f64,
}

impl Default for ChirpSpec {
    /// The thesis's chirp: 45° ± 20°, 0.25 → 0.0005 Hz; 3600 s long (an assumption: the
    /// thesis does not give the length; the last period alone is 2000 s), a 0.5 s lead-in,
    /// sampled at 20 Hz.
    fn default() -> Self {
        ChirpSpec {
            center: 45f64.to_radians(),
            amplitude: 20f64.to_radians(),
            f_start: 0.25,
            f_end: 0.0005,
            duration: 3600.0,
            lead_in: 0.5,
            dt: 0.05,
        }
    }
}

impl ChirpSpec {
    /// The angle at every sample (rad).
    pub fn angles(&self) -> Vec<f64> {
        let n = ((self.lead_in + self.duration) / self.dt).round() as usize + 1;
        let rate = (self.f_end / self.f_start).ln() / self.duration;
        (0..n)
            .map(|k| {
                let t = k as f64 * self.dt;
                if t < self.lead_in {
                    return self.center * t / self.lead_in;
                }
                let s = t - self.lead_in;
                // φ(s) = 2π f0 (e^{rate s} − 1) / rate: the phase of f(s) = f0 e^{rate s}.
                let phase = TAU * self.f_start * (rate * s).exp_m1() / rate;
                self.center + self.amplitude * phase.sin()
            })
            .collect()
    }
}

/// A move from 0 to `to` (rad) over `ramp` s, then held until `duration` s, every `dt`.
pub fn ramp_and_hold(to: f64, ramp: f64, duration: f64, dt: f64) -> Vec<f64> {
    let n = (duration / dt).round() as usize + 1;
    (0..n)
        .map(|k| to * (k as f64 * dt / ramp).min(1.0))
        .collect()
}

/// `values` with Gaussian noise of standard deviation `sigma` added (seeded, so a seed
/// gives the same record).
pub fn with_noise(values: &[f64], sigma: f64, seed: u64) -> Vec<f64> {
    if sigma == 0.0 {
        return values.to_vec();
    }
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let normal = Normal::new(0.0, sigma).expect("a finite, non-negative sigma");
    values.iter().map(|v| v + normal.sample(&mut rng)).collect()
}

/// Every `factor`-th sample (a record simulated finely, read at the sensor's rate).
pub fn decimate(values: &[f64], factor: usize) -> Vec<f64> {
    values.iter().step_by(factor.max(1)).copied().collect()
}

impl TorqueRecord {
    /// A record from arrays: `dt` positive, `angle` (rad) and `torque` (N·m) of one length
    /// between 16 and [`MAX_SAMPLES`], every value finite; `source` names it in errors.
    pub fn new(
        dt: f64,
        angle: Vec<f64>,
        torque: Vec<f64>,
        source: &str,
    ) -> Result<TorqueRecord, FrogError> {
        let bad = |m: String| FrogError::Option(format!("{source}: {m}"));
        if !(dt.is_finite() && dt > 0.0) {
            return Err(bad(format!("dt {dt}: give a positive sample period (s)")));
        }
        if angle.len() != torque.len() {
            return Err(bad(format!(
                "{} angles but {} torques",
                angle.len(),
                torque.len()
            )));
        }
        if angle.len() > MAX_SAMPLES {
            return Err(bad(format!("more than {MAX_SAMPLES} samples")));
        }
        if angle.len() < 16 {
            return Err(FrogError::TooShort {
                file: source.to_string(),
                samples: angle.len(),
            });
        }
        if let Some(k) =
            (0..angle.len()).find(|&k| !(angle[k].is_finite() && torque[k].is_finite()))
        {
            return Err(bad(format!("sample {k} is not finite")));
        }
        Ok(TorqueRecord { dt, angle, torque })
    }

    /// Samples' times, s.
    pub fn times(&self) -> impl Iterator<Item = f64> + '_ {
        (0..self.angle.len()).map(|k| k as f64 * self.dt)
    }

    /// CSV text: a header `t,angle,torque` and one line per sample.
    pub fn to_csv(&self) -> String {
        let mut s = String::from("t,angle,torque\n");
        for ((t, a), q) in self.times().zip(&self.angle).zip(&self.torque) {
            s.push_str(&format!("{t},{a},{q}\n"));
        }
        s
    }

    /// Reads CSV `t,angle,torque` (s, rad, N·m; a header line, `#` comments and blank
    /// lines skipped): times must start at 0, rise by a constant step (within 0.1 %) and
    /// every value be finite. `file` names the source in errors, with the line.
    pub fn from_csv(text: &str, file: &str) -> Result<TorqueRecord, FrogError> {
        let bad = |line: usize, message: String| FrogError::Csv {
            file: file.to_string(),
            line,
            message,
        };
        let (mut times, mut angle, mut torque) = (Vec::new(), Vec::new(), Vec::new());
        for (i, raw) in text.lines().enumerate() {
            let line = i + 1;
            let l = raw.trim();
            if l.is_empty() || l.starts_with('#') || (times.is_empty() && l.starts_with('t')) {
                continue;
            }
            if times.len() >= MAX_SAMPLES {
                return Err(bad(line, format!("more than {MAX_SAMPLES} samples")));
            }
            let fields: Vec<&str> = l.split(',').map(str::trim).collect();
            if fields.len() != 3 {
                return Err(bad(
                    line,
                    format!("{} fields, expected t,angle,torque", fields.len()),
                ));
            }
            let mut v = [0.0; 3];
            for (k, f) in fields.iter().enumerate() {
                v[k] = f
                    .parse::<f64>()
                    .ok()
                    .filter(|x| x.is_finite() && x.abs() < 1e12)
                    .ok_or_else(|| bad(line, format!("'{f}' is not a finite number")))?;
            }
            if v[1].abs() > 4.0 * PI {
                return Err(bad(
                    line,
                    format!("angle {} rad: give radians (|angle| ≤ 4π)", v[1]),
                ));
            }
            times.push((line, v[0]));
            angle.push(v[1]);
            torque.push(v[2]);
        }
        let short = FrogError::TooShort {
            file: file.to_string(),
            samples: times.len(),
        };
        if times.len() < 2 {
            return Err(short);
        }
        let dt = times[1].1 - times[0].1;
        if times[0].1.abs() > 1e-9 || dt <= 0.0 {
            return Err(bad(times[0].0, "times must start at 0 and increase".into()));
        }
        for (k, (line, t)) in times.iter().enumerate() {
            if (t - k as f64 * dt).abs() > 1e-3 * dt + 1e-9 * t.abs() {
                return Err(bad(*line, format!("t = {t}: samples must be {dt} s apart")));
            }
        }
        if times.len() < 16 {
            return Err(short);
        }
        Ok(TorqueRecord { dt, angle, torque })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_chirp_sweeps_from_its_start_to_its_end_frequency_around_its_centre() {
        let c = ChirpSpec::default();
        let a = c.angles();
        assert_eq!(a[0], 0.0);
        let lo = a.iter().skip(20).copied().fold(f64::INFINITY, f64::min);
        let hi = a.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        assert!((hi - 65f64.to_radians()).abs() < 1e-3 && (lo - 25f64.to_radians()).abs() < 1e-3);
        // Zero crossings of the first and last 100 s: about 0.25 Hz and far fewer.
        let crossings = |from: usize, to: usize| {
            a[from..to]
                .windows(2)
                .filter(|w| (w[0] - c.center).signum() != (w[1] - c.center).signum())
                .count()
        };
        let per = (100.0 / c.dt) as usize;
        let start = (c.lead_in / c.dt) as usize;
        let first = crossings(start, start + per);
        assert!(
            (45..=51).contains(&first),
            "{first} crossings in the first 100 s"
        );
        assert!(crossings(a.len() - per, a.len()) <= 1);
    }

    #[test]
    fn csv_round_trips_and_names_the_bad_line() {
        let r = TorqueRecord {
            dt: 0.05,
            angle: (0..20).map(|k| 0.01 * k as f64).collect(),
            torque: (0..20).map(|k| 0.001 * k as f64).collect(),
        };
        let back = TorqueRecord::from_csv(&r.to_csv(), "r.csv").unwrap();
        assert_eq!(back.angle, r.angle);
        assert!((back.dt - 0.05).abs() < 1e-12);
        // Line 8 is sample 6 (t = 0.3 s): moved off the grid.
        let mut lines: Vec<String> = r.to_csv().lines().map(String::from).collect();
        lines[7] = "0.31,0.06,0.006".into();
        let text = lines.join("\n");
        let e = TorqueRecord::from_csv(&text, "r.csv")
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("r.csv:8:") && e.contains("0.05 s apart"),
            "{e}"
        );
        for (text, what) in [
            ("t,angle,torque\n0,1,NaN\n", "not a finite number"),
            ("0,1\n", "2 fields"),
            ("0,100,0\n", "give radians"),
            ("0,1,1e308\n", "not a finite number"),
            ("t,angle,torque\n0,0,0\n", "16 samples"),
        ] {
            let e = TorqueRecord::from_csv(text, "x.csv")
                .unwrap_err()
                .to_string();
            assert!(e.contains(what), "{text:?}: {e}");
        }
    }

    #[test]
    fn records_from_arrays_are_checked() {
        let ok = TorqueRecord::new(0.1, vec![0.0; 16], vec![0.0; 16], "a").unwrap();
        assert_eq!(ok.angle.len(), 16);
        for (dt, a, t, what) in [
            (0.0, 16, 16, "positive sample period"),
            (f64::NAN, 16, 16, "positive sample period"),
            (0.1, 16, 17, "16 angles but 17 torques"),
            (0.1, 15, 15, "only 15 samples"),
        ] {
            let e = TorqueRecord::new(dt, vec![0.0; a], vec![0.0; t], "a").unwrap_err();
            assert!(e.to_string().contains(what), "{e}");
        }
        let mut angle = vec![0.0; 20];
        angle[7] = f64::INFINITY;
        let e = TorqueRecord::new(0.1, angle, vec![0.0; 20], "a").unwrap_err();
        assert!(e.to_string().contains("sample 7 is not finite"), "{e}");
    }

    #[test]
    fn noise_is_seeded() {
        let v = vec![0.0; 1000];
        assert_eq!(with_noise(&v, 0.001, 7), with_noise(&v, 0.001, 7));
        assert_ne!(with_noise(&v, 0.001, 7), with_noise(&v, 0.001, 8));
        let n = with_noise(&v, 0.001, 7);
        let rms = (n.iter().map(|x| x * x).sum::<f64>() / 1000.0).sqrt();
        assert!((rms - 0.001).abs() < 1e-4, "{rms}");
    }
}
