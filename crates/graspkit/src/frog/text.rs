//! The FROG reports as the CLI prints them.

use super::calibrate::Calibration;
use super::grasp::{FrogGraspReport, GraspMode, GraspType};
use std::fmt::{self, Display, Formatter};

impl Display for Calibration {
    fn fmt(&self, f: &mut Formatter) -> fmt::Result {
        let end = self.position.last().copied().unwrap_or(0.0);
        writeln!(
            f,
            "f_nc(p) of {} from {} contact-free closes at {} rad/s: {} points over 0..{:.1} mm of cable",
            self.gripper,
            self.trials,
            self.spool_speed,
            self.position.len(),
            end * 1e3
        )?;
        writeln!(
            f,
            "  trials' spread (largest standard deviation over the mean): {:.1} % where f_nc >= 0.1 N, {:.1} % where >= 0.3 N; largest max-min {:.1} %",
            100.0 * self.spread,
            100.0 * self.spread_above_offset,
            100.0 * self.range
        )?;
        for k in [0.25, 0.5, 0.75, 1.0] {
            let p = end * k;
            writeln!(f, "  f_nc({:>6.1} mm) = {:.3} N", p * 1e3, self.at(p))?;
        }
        for o in &self.by_orientation {
            writeln!(
                f,
                "  fingers {:<8}: differs by up to {:.3} N (soft mode's c covers 0.3 N)",
                o.fingers, o.largest_difference
            )?;
        }
        Ok(())
    }
}

impl Display for GraspType {
    fn fmt(&self, f: &mut Formatter) -> fmt::Result {
        f.write_str(match self {
            GraspType::None => "none",
            GraspType::Proximal => "proximal",
            GraspType::Distal => "distal",
            GraspType::Both => "both",
        })
    }
}

impl Display for FrogGraspReport {
    fn fmt(&self, f: &mut Formatter) -> fmt::Result {
        let r = self;
        let mode = match (r.mode, r.epsilon) {
            (GraspMode::Soft, Some(e)) => format!("soft (eps {e} N)"),
            _ => "hard".to_string(),
        };
        writeln!(
            f,
            "{} grasp of {} by {}: {} after {:.2} s simulated ({:.2} s)",
            mode,
            r.object,
            r.gripper,
            if r.settled {
                "settled"
            } else {
                "still closing at the time limit"
            },
            r.time,
            r.seconds
        )?;
        writeln!(
            f,
            "  cable {:.1} mm at {:.2} N; largest stiffness {:.0} N/m at {:.1} mm (fingers {:.0} N/m)",
            r.position * 1e3,
            r.tension,
            r.max_stiffness,
            r.max_stiffness_at * 1e3,
            r.max_finger_stiffness
        )?;
        writeln!(
            f,
            "  grasp type {} (total normal force {:.2} N)",
            r.grasp_type, r.total_force
        )?;
        if r.hold > 0.0 {
            writeln!(
                f,
                "  held {:.0} s: total normal force {:.2} N when closed, {:.2} N after ({:+.0} %)",
                r.hold,
                r.closed_force,
                r.total_force,
                100.0 * (r.total_force / r.closed_force.max(1e-12) - 1.0)
            )?;
        }
        writeln!(f, "  finger  proximal (N)  distal (N)  type")?;
        for c in &r.fingers {
            writeln!(
                f,
                "  {:>6}  {:>12.3}  {:>10.3}  {}",
                c.finger, c.proximal, c.distal, c.kind
            )?;
        }
        if let Some(p) = &r.traced {
            writeln!(f, "  traces in {p}")?;
        }
        if let Some(p) = &r.recorded {
            writeln!(f, "  run recorded in {p}")?;
        }
        Ok(())
    }
}

impl Display for super::pull::FrogPullReport {
    fn fmt(&self, f: &mut Formatter) -> fmt::Result {
        writeln!(
            f,
            "{} holding {}, pulled out at {} mm/s (stop above {} N); {:.1} s",
            self.gripper,
            self.object,
            self.speed * 1e3,
            self.max_force,
            self.seconds
        )?;
        for p in &self.pulls {
            let mode = match (p.mode, p.epsilon) {
                (GraspMode::Soft, Some(e)) => format!("soft (epsilon {e} N)"),
                (GraspMode::Soft, None) => "soft".to_string(),
                (GraspMode::Hard, _) => "hard".to_string(),
            };
            let end = match p.end {
                super::pull::HoldingEnd::Left => "the object left the hand",
                super::pull::HoldingEnd::ForceLimit => "stopped at the force limit",
                super::pull::HoldingEnd::Extension => "still held at the longest pull",
            };
            writeln!(
                f,
                "  {mode}: {} grasp, {:.1} N gripping{}; holding force {:.1} N at {:.1} mm; {end}",
                p.grasp_type,
                p.grip_force,
                if p.settled {
                    ""
                } else {
                    " (close not settled)"
                },
                p.peak,
                p.peak_at * 1e3
            )?;
        }
        if let Some(c) = &self.csv {
            writeln!(f, "  curves: {c}")?;
        }
        if let Some(p) = &self.plot {
            writeln!(f, "  plot: {p}")?;
        }
        Ok(())
    }
}
