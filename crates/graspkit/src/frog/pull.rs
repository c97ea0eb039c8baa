//! FROG's holding force (thesis §4.2.1, `graspkit frog pull`): grasp the object in hard
//! and/or soft mode, then pull it out of the hand along the approach axis at 1 mm/s and
//! record force against extension until it leaves or 250 N, as the thesis's tension
//! tester did. The object starts just clear of the palm ("lowered into the gripper until
//! just before the object contacts any part of the gripper"), the same place for every
//! mode. Frames and units as [`super::grasp`].

use super::calibrate::{CalibrateRequest, calibrate};
use super::grasp::{
    CloseSetup, FingerContacts, FrogGraspRequest, GraspMode, GraspType, close_setup,
    finger_contacts, grasp_type, link_contacts,
};
use super::plot::{Axes, Series, write_line_svg};
use crate::error::{Error, Result};
pub use graspkit_simulation::holding::{HoldingEnd, HoldingSample};
use graspkit_simulation::holding::{HoldingOptions, MAX_PULL, holding_test};
use graspkit_spatial::PoseJson;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// `graspkit frog pull`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FrogPullRequest {
    /// The close: object, gripper, tensions, calibration, pose or depth (its `mode`,
    /// `record` and `trace` are not used: see `modes`).
    pub grasp: FrogGraspRequest,
    /// One pull per mode, in this order.
    pub modes: Vec<GraspMode>,
    /// Without a pose or depth: the object's top this far below the palm, m.
    pub gap: f64,
    /// Pull speed, m/s.
    pub speed: f64,
    /// Stop once the force passes this, N.
    pub max_force: f64,
    /// Longest pull, m.
    pub max_extension: f64,
    /// Write the curves here as CSV `mode,time,extension,force,tension,links`.
    pub csv: Option<PathBuf>,
    /// Plot the curves here as SVG.
    pub plot: Option<PathBuf>,
}

impl FrogPullRequest {
    /// Hard and soft pulls of `object` by the built-in FROG, as the thesis ran them.
    pub fn new(object: impl Into<PathBuf>) -> FrogPullRequest {
        FrogPullRequest {
            grasp: FrogGraspRequest::new(object),
            modes: GraspMode::ALL.to_vec(),
            gap: DEFAULT_GAP,
            speed: 1.0e-3,
            max_force: 250.0,
            max_extension: 0.2,
            csv: None,
            plot: None,
        }
    }
}

/// The object's top under the palm by default, m.
pub const DEFAULT_GAP: f64 = 0.005;

/// One mode's pull.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PullCurve {
    pub mode: GraspMode,
    /// Soft mode's ε, N.
    pub epsilon: Option<f64>,
    /// Whether the close settled at the motor's cap.
    pub settled: bool,
    /// The grasp before the pull.
    pub grasp_type: GraspType,
    pub fingers: Vec<FingerContacts>,
    /// Sum of the normal forces before the pull, N.
    pub grip_force: f64,
    /// The holding force: the largest force of the pull, N, and its extension, m.
    pub peak: f64,
    pub peak_at: f64,
    pub end: HoldingEnd,
    pub samples: Vec<HoldingSample>,
}

/// What `graspkit frog pull` did.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FrogPullReport {
    pub gripper: String,
    pub object: String,
    pub X_OG: PoseJson,
    pub speed: f64,
    pub max_force: f64,
    pub pulls: Vec<PullCurve>,
    pub csv: Option<String>,
    pub plot: Option<String>,
    /// Wall-clock seconds.
    pub seconds: f64,
}

fn check(req: &FrogPullRequest) -> Result<()> {
    let positive = |x: f64| x.is_finite() && x > 0.0;
    if req.modes.is_empty() {
        return Err(Error::bad_input("name at least one mode to pull in"));
    }
    if !(positive(req.speed) && positive(req.max_force) && positive(req.max_extension)) {
        return Err(Error::bad_input(
            "speed, max force and max extension must be positive",
        ));
    }
    if !(req.gap.is_finite() && (0.0..=1.0).contains(&req.gap)) {
        return Err(Error::bad_input("gap must be within 0..1 m"));
    }
    if req.max_extension / req.speed > MAX_PULL {
        return Err(Error::bad_input(format!(
            "a pull of {:.3e} m at {:.3e} m/s takes longer than the {MAX_PULL} s allowed",
            req.max_extension, req.speed
        )));
    }
    Ok(())
}

/// `graspkit frog pull`.
pub fn pull(req: &FrogPullRequest) -> Result<FrogPullReport> {
    let start = std::time::Instant::now();
    check(req)?;
    if let Some(p) = &req.plot
        && p.extension().is_none_or(|e| !e.eq_ignore_ascii_case("svg"))
    {
        return Err(Error::bad_input(format!(
            "{}: the plot is written as SVG: name it .svg",
            p.display()
        )));
    }
    let mut grasp = FrogGraspRequest {
        record: None,
        trace: None,
        ..req.grasp.clone()
    };
    if grasp.calibration.is_none() && req.modes.contains(&GraspMode::Soft) {
        // One calibration for every soft pull.
        grasp.calibration = Some(calibrate(&CalibrateRequest {
            gripper: grasp.gripper.clone(),
            spool_speed: grasp.spool_speed,
            ..CalibrateRequest::default()
        })?);
    }
    let gap = req.gap;
    let mut pulls = Vec::with_capacity(req.modes.len());
    let mut first = None;
    for &mode in &req.modes {
        let CloseSetup {
            g,
            body,
            X_OG,
            options,
            ..
        } = close_setup(
            &FrogGraspRequest {
                mode,
                ..grasp.clone()
            },
            &|_, half| half + gap,
        )?;
        let out = holding_test(
            &g,
            &body,
            &X_OG,
            &HoldingOptions {
                close: options,
                speed: req.speed,
                max_force: req.max_force,
                max_extension: req.max_extension,
                ..HoldingOptions::default()
            },
        )?;
        let contacts = link_contacts(&g, &out.grasp_contacts);
        let fingers = finger_contacts(&contacts);
        first.get_or_insert((g.name().to_string(), X_OG));
        pulls.push(PullCurve {
            mode,
            epsilon: (mode == GraspMode::Soft).then_some(grasp.epsilon),
            settled: out.settled,
            grasp_type: grasp_type(&fingers),
            grip_force: contacts.iter().map(|c| c.force).sum(),
            fingers,
            peak: out.peak,
            peak_at: out.peak_at,
            end: out.end,
            samples: out.samples,
        });
    }
    let (gripper, X_OG) = first.expect("at least one mode, checked");
    if let Some(path) = &req.csv {
        crate::error::write_file(path, curves_csv(&pulls).as_bytes())?;
    }
    if let Some(path) = &req.plot {
        let title = format!(
            "holding force, {}",
            req.grasp.object.object.file_name().map_or_else(
                || req.grasp.object.object.display().to_string(),
                |n| n.to_string_lossy().into_owned()
            )
        );
        write_line_svg(path, &axes(&title), &series(&pulls, ""))?;
    }
    Ok(FrogPullReport {
        gripper,
        object: req.grasp.object.object.display().to_string(),
        X_OG: X_OG.into(),
        speed: req.speed,
        max_force: req.max_force,
        pulls,
        csv: req.csv.as_ref().map(|p| p.display().to_string()),
        plot: req.plot.as_ref().map(|p| p.display().to_string()),
        seconds: start.elapsed().as_secs_f64(),
    })
}

/// The holding-force plot's axes.
pub fn axes(title: &str) -> Axes<'_> {
    Axes {
        title,
        x: "extension (mm)",
        y: "holding force (N)",
    }
}

/// The pulls as plot series (extension in mm, force in N), named `prefix` + mode.
pub fn series(pulls: &[PullCurve], prefix: &str) -> Vec<Series> {
    pulls
        .iter()
        .map(|p| Series {
            name: format!("{prefix}{}", mode_name(p.mode)),
            points: p
                .samples
                .iter()
                .map(|s| (s.extension * 1e3, s.force))
                .collect(),
            style: super::plot::Style::Line,
        })
        .collect()
}

fn mode_name(mode: GraspMode) -> &'static str {
    match mode {
        GraspMode::Hard => "hard",
        GraspMode::Soft => "soft",
    }
}

/// The curves as CSV `mode,time,extension,force,tension,links` (-, s, m, N, N, count).
pub fn curves_csv(pulls: &[PullCurve]) -> String {
    let mut csv = String::from("mode,time,extension,force,tension,links\n");
    for p in pulls {
        for s in &p.samples {
            csv += &format!(
                "{},{:.4},{:.7},{:.4},{:.4},{}\n",
                mode_name(p.mode),
                s.time,
                s.extension,
                s.force,
                s.tension,
                s.links
            );
        }
    }
    csv
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_pulls_are_refused_before_anything_runs() {
        let ok = FrogPullRequest::new("/nonexistent.stl");
        let cases: [(FrogPullRequest, &str); 5] = [
            (
                FrogPullRequest {
                    modes: vec![],
                    ..ok.clone()
                },
                "at least one mode",
            ),
            (
                FrogPullRequest {
                    speed: f64::NAN,
                    ..ok.clone()
                },
                "speed",
            ),
            (
                FrogPullRequest {
                    gap: -0.01,
                    ..ok.clone()
                },
                "gap",
            ),
            (
                FrogPullRequest {
                    max_extension: 10.0,
                    ..ok.clone()
                },
                "takes longer",
            ),
            (
                FrogPullRequest {
                    plot: Some("curve.png".into()),
                    ..ok.clone()
                },
                "name it .svg",
            ),
        ];
        for (req, message) in cases {
            let e = pull(&req).unwrap_err();
            assert!(e.to_string().contains(message), "{e}");
            assert_eq!(e.kind(), crate::error::ErrorKind::BadInput);
        }
    }

    #[test]
    fn the_csv_has_a_row_per_sample_of_each_mode() {
        let sample = |x: f64| HoldingSample {
            time: x,
            extension: x,
            force: 2.0 * x,
            tension: 10.0,
            links: 5,
            grip: 30.0,
        };
        let curve = |mode, n: usize| PullCurve {
            mode,
            epsilon: None,
            settled: true,
            grasp_type: GraspType::Distal,
            fingers: vec![],
            grip_force: 30.0,
            peak: 0.0,
            peak_at: 0.0,
            end: HoldingEnd::Left,
            samples: (0..n).map(|i| sample(i as f64 * 1e-3)).collect(),
        };
        let csv = curves_csv(&[curve(GraspMode::Hard, 3), curve(GraspMode::Soft, 2)]);
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines.len(), 6);
        assert_eq!(lines[3], "hard,0.0020,0.0020000,0.0040,10.0000,5");
        assert!(lines[5].starts_with("soft,0.0010,"));
    }
}
