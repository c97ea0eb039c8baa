//! The reports as text for a terminal: each report's `Display` is the table `graspkit`
//! prints without `--json` (the JSON is the report's `Serialize`).

use crate::db::ObjectListing;
use crate::design::DesignReport;
use crate::grasp::EvalReport;
use crate::gripper::GripperSummary;
use crate::mesh::MeshInfo;
use crate::plan::PlanSummary;
use crate::quality::QualityReport;
use crate::select::{RankedDetail, SelectionReport};
use crate::simulate::{LiftReport, LiftSummary, PullInReport};
use graspkit_spatial::Xyz;
use std::fmt::{self, Display, Formatter};

fn v(p: Xyz) -> String {
    format!("({:.6}, {:.6}, {:.6})", p.x, p.y, p.z)
}

fn yes(b: bool) -> &'static str {
    if b { "yes" } else { "no" }
}

/// `names` joined, or `none` when empty.
fn list(names: &[String], none: &str) -> String {
    if names.is_empty() {
        none.to_string()
    } else {
        names.join(", ")
    }
}

impl Display for MeshInfo {
    fn fmt(&self, f: &mut Formatter) -> fmt::Result {
        let m = self;
        writeln!(f, "file                 {}", m.file)?;
        writeln!(f, "vertices             {}", m.vertices)?;
        writeln!(
            f,
            "triangles            {} ({} degenerate)",
            m.triangles, m.degenerate_triangles
        )?;
        writeln!(f, "boundary edges       {}", m.boundary_edges)?;
        writeln!(f, "non-manifold edges   {}", m.non_manifold_edges)?;
        writeln!(f, "watertight           {}", yes(m.watertight))?;
        let consistent = if m.orientation_consistent {
            "consistent"
        } else {
            "inconsistent"
        };
        writeln!(f, "orientation          {consistent}")?;
        writeln!(
            f,
            "bounding box         {} .. {} m",
            v(m.bbox_min),
            v(m.bbox_max)
        )?;
        writeln!(f, "area                 {:.6e} m²", m.area)?;
        writeln!(
            f,
            "volume               {:.6e} m³ (from {})",
            m.volume, m.mass_properties_from
        )?;
        writeln!(
            f,
            "mass                 {:.6} kg at {} kg/m³",
            m.mass, m.density
        )?;
        writeln!(f, "centre of mass       {} m", v(m.center_of_mass))?;
        for (i, row) in m.inertia.iter().enumerate() {
            let label = if i == 0 { "inertia (kg·m², CoM)" } else { "" };
            writeln!(
                f,
                "{label:<21}[{:+.6e} {:+.6e} {:+.6e}]",
                row[0], row[1], row[2]
            )?;
        }
        writeln!(
            f,
            "rho                  {:.6} m (torque scale {:.4} 1/m)",
            m.rho, m.torque_scale
        )?;
        let s = &m.bounding_sphere;
        writeln!(
            f,
            "bounding sphere      {} r = {:.6} m",
            v(s.center),
            s.radius
        )?;
        let [a0, a1, a2] = m.principal_axes.axes;
        writeln!(f, "principal axes       {} {} {}", v(a0), v(a1), v(a2))
    }
}

impl Display for QualityReport {
    fn fmt(&self, f: &mut Formatter) -> fmt::Result {
        let q = self;
        writeln!(
            f,
            "contacts        {} (mu {}, {} cone edges)",
            q.contacts, q.mu, q.edges
        )?;
        writeln!(f, "wrenches        {} (rank {})", q.wrenches, q.rank)?;
        writeln!(f, "force closure   {}", yes(q.force_closure))?;
        writeln!(f, "epsilon (L1)    {:.6}", q.epsilon)?;
        writeln!(f, "GWS volume      {:.6e}", q.volume)
    }
}

impl Display for EvalReport {
    fn fmt(&self, f: &mut Formatter) -> fmt::Result {
        writeln!(f, "contacts        {}", self.contacts.len())?;
        for c in &self.contacts {
            let (p, n) = (c.point, c.normal);
            writeln!(
                f,
                "  {:<14} at ({:.5}, {:.5}, {:.5}) m, normal ({:.3}, {:.3}, {:.3})",
                c.link, p.x, p.y, p.z, n.x, n.y, n.z
            )?;
        }
        let q = &self.quality;
        writeln!(f, "force closure   {}", yes(q.force_closure))?;
        writeln!(f, "epsilon (L1)    {:.6}", q.epsilon)?;
        writeln!(f, "GWS volume      {:.6e}", q.volume)?;
        for (j, v) in &self.joints {
            writeln!(f, "joint           {j} = {v:.6}")?;
        }
        writeln!(f, "collision       {}", list(&self.collision, "none"))?;
        if self.obstacles_checked {
            writeln!(
                f,
                "obstacles       {}",
                list(&self.obstacle_collision, "clear")
            )?;
        }
        Ok(())
    }
}

/// The table of `graspkit gripper list`.
pub fn gripper_table(rows: &[GripperSummary]) -> String {
    rows.iter()
        .map(|g| {
            format!(
                "{:<16} {} links, {} joints ({} actuated), {} eigengrasps\n",
                g.name, g.links, g.joints, g.actuated, g.eigengrasps
            )
        })
        .collect()
}

/// The table of `graspkit db list`.
pub fn objects_table(objects: &[ObjectListing]) -> String {
    let mut s = String::new();
    for o in objects {
        s.push_str(&format!("{}  ({})\n", o.name, o.mesh));
        for c in &o.grippers {
            s.push_str(&format!(
                "  {:<16} {:>7} grasps  {} accepted  {} rejected",
                c.gripper, c.grasps, c.accepted, c.rejected
            ));
            if c.lift_tested > 0 {
                s.push_str(&format!(
                    "  {} lift-tested, {} held",
                    c.lift_tested, c.lift_held
                ));
            }
            s.push('\n');
        }
    }
    if objects.is_empty() {
        s.push_str("(no objects)\n");
    }
    s
}

impl Display for PlanSummary {
    /// The closing line of a plan (without where the grasps went).
    fn fmt(&self, f: &mut Formatter) -> fmt::Result {
        let s = self;
        write!(
            f,
            "{} on {} with {}: {:.2} s, {} restarts ({}), {} candidates closed, {} force-closure grasps, {} distinct after the relevance filter, {} written",
            s.planner,
            s.object,
            s.gripper,
            s.seconds,
            s.restarts,
            s.stop,
            s.candidates,
            s.force_closure,
            s.relevant,
            s.written
        )
    }
}

impl Display for LiftSummary {
    fn fmt(&self, f: &mut Formatter) -> fmt::Result {
        write!(
            f,
            "lift test: {} of {} held ({:.2} kg, {:.2} s; {} planned in {} round{})",
            self.held,
            self.tested,
            self.mass,
            self.seconds,
            self.planned,
            self.rounds,
            if self.rounds == 1 { "" } else { "s" }
        )?;
        let why: Vec<String> = self
            .failures
            .iter()
            .map(|(k, n)| format!("{n} {k}"))
            .collect();
        if !why.is_empty() {
            write!(f, "; {}", why.join(", "))?;
        }
        Ok(())
    }
}

impl Display for LiftReport {
    fn fmt(&self, f: &mut Formatter) -> fmt::Result {
        writeln!(
            f,
            "{:>6}  {:<20} {:>8} {:>8}  contact links",
            "grasp", "verdict", "slip mm", "push mm"
        )?;
        for g in &self.grasps {
            let verdict = match (g.failure, g.penetration) {
                (None, _) => "held".to_string(),
                (Some("hand in the support"), Some(depth)) => {
                    format!("in the table {:.1} mm", depth * 1e3)
                }
                (Some(_), Some(depth)) => format!("penetrates {:.1} mm", depth * 1e3),
                (Some(why), None) => why.to_string(),
            };
            let links = g.contact_links.join(", ");
            writeln!(
                f,
                "{:>6}  {verdict:<20} {:>8.1} {:>8.1}  {links}",
                g.id,
                g.slip * 1e3,
                g.closing_shift * 1e3
            )?;
        }
        Ok(())
    }
}

impl Display for PullInReport {
    fn fmt(&self, f: &mut Formatter) -> fmt::Result {
        let limit = self.pull_out_limit;
        let force = |x: f64| {
            if x >= limit {
                format!(">= {limit:.0} N (never let go)")
            } else {
                format!("{x:.1} N")
            }
        };
        writeln!(f, "before: {}", self.contacts_before.join(", "))?;
        writeln!(f, "after:  {}", self.contacts_after.join(", "))?;
        writeln!(f, "moved toward the palm: {:.1} mm", self.travel * 1e3)?;
        let (b, a) = (force(self.pull_out_before), force(self.pull_out_after));
        writeln!(f, "pull-out force: {b} before, {a} after")
    }
}

impl Display for SelectionReport {
    /// The ranked grasps that were checked, best first.
    fn fmt(&self, f: &mut Formatter) -> fmt::Result {
        for g in &self.ranked {
            let (id, cost) = (g.grasp_id, g.cost);
            match &g.detail {
                RankedDetail::Feasible { arm_joints, motion } => {
                    let q: Vec<String> = arm_joints.iter().map(|q| format!("{q:.4}")).collect();
                    let q = q.join(", ");
                    writeln!(
                        f,
                        "grasp {id:>6}  cost {cost:.4}  FEASIBLE  arm joints [{q}]"
                    )?;
                    if let Some(m) = motion {
                        writeln!(
                            f,
                            "              motion {:.2} s: transit {} waypoints, approach {}, lift {} ({} collision checks)",
                            m.duration,
                            m.transit.len(),
                            m.approach.len(),
                            m.lift.len(),
                            m.collision_checks
                        )?;
                    }
                }
                RankedDetail::Rejected { filter, reason } => writeln!(
                    f,
                    "grasp {id:>6}  cost {cost:.4}  rejected by {filter}: {reason}"
                )?,
                RankedDetail::NotEvaluated {} => {}
            }
        }
        Ok(())
    }
}

impl DesignReport {
    /// The paper's Table I: every configuration tried.
    pub fn table(&self) -> String {
        let mut s = format!(
            "{:>9} {:>4} {:>3}  {:<20} {:<10} {:<10}  {:>7} {:>8}\n",
            "iteration", "step", "m", "fingers {x_j}", "base", "assembly", "Q", "time s"
        );
        for t in &self.trials {
            s.push_str(&format!(
                "{:>9} {:>4} {:>3}  {:<20} {:<10} {:<10}  {:>7.4} {:>8.3}\n",
                t.iteration,
                t.step,
                t.modules,
                format!("{:?}", t.fingers),
                t.base,
                assembly_text(&t.orientations),
                t.epsilon,
                t.seconds
            ));
        }
        s.push_str(&self.module_line());
        if let Some(paper) = self.paper_table {
            s.push_str(&paper_table_text(paper));
        }
        s
    }

    /// Eq. 2's M_max and the module it came from, saying which figures are assumed.
    fn module_line(&self) -> String {
        let m = &self.module;
        format!(
            "M_max {} by Eq. 2 for the {} module: {:.0} mm long, {:.0} g, servo {} N·m{}\n",
            self.modules_per_finger.max,
            m.name,
            m.length * 1e3,
            m.mass * 1e3,
            m.torque_limit,
            if m.assumed {
                " (mass and torque assumed: the paper gives neither)"
            } else {
                ""
            }
        )
    }

    /// What was found (or the closest the search came), in a sentence.
    pub fn conclusion(&self) -> String {
        let m = &self.modules_per_finger;
        let n = self.trials.len();
        match &self.found {
            Some(t) => format!(
                "design: {} base, fingers of {:?} modules ({} modules, assembly {}), epsilon {:.4} >= {}; {n} configurations in {:.2} s (M_min {}, M_max {}, M {})",
                t.base,
                t.fingers,
                t.modules,
                assembly_text(&t.orientations),
                t.epsilon,
                self.q_desired,
                self.seconds,
                m.min,
                m.max,
                m.used
            ),
            None => {
                let best = self.best.as_ref().map(|b| {
                    format!(
                        "; the best was {} base with fingers of {:?} modules at epsilon {:.4}",
                        b.base, b.fingers, b.epsilon
                    )
                });
                format!(
                    "no design reached epsilon {} within {} modules ({n} configurations in {:.2} s){}",
                    self.q_desired,
                    self.max_modules,
                    self.seconds,
                    best.unwrap_or_default()
                )
            }
        }
    }
}

/// An assembly in a few characters: `parallel`, or each finger with a turned module as
/// `fF:` and its modules' orientations after the first in degrees (`f0:90.0`).
fn assembly_text(orientations: &[Vec<f64>]) -> String {
    let turned: Vec<String> = orientations
        .iter()
        .enumerate()
        .filter(|(_, o)| o.iter().any(|&v| v != 0.0))
        .map(|(f, o)| {
            let degrees: Vec<String> = o.iter().map(|v| format!("{:.0}", v.to_degrees())).collect();
            format!("f{f}:{}", degrees.join("."))
        })
        .collect();
    if turned.is_empty() {
        "parallel".to_string()
    } else {
        turned.join(" ")
    }
}

/// The paper's Table I in the columns of ours (it has no assembly column).
fn paper_table_text(paper: &[graspkit_design::paper::PaperTrial]) -> String {
    let mut s = String::from(
        "\nThe paper's Table I for its ketchup bottle (M = 3; OpenRAVE, Intel i5 2.5 GHz):\n",
    );
    s.push_str(&format!(
        "{:>9} {:>4} {:>3}  {:<20} {:<23} {:>7} {:>8}\n",
        "iteration", "step", "m", "fingers {x_j}", "base", "Q", "time s"
    ));
    for t in paper {
        s.push_str(&format!(
            "{:>9} {:>4} {:>3}  {:<20} {:<23} {:>7.4} {:>8.0}\n",
            t.iteration,
            t.step,
            t.modules,
            format!("{:?}", t.fingers),
            t.base,
            t.epsilon,
            t.seconds
        ));
    }
    s
}

impl Display for crate::frog::FlexureFitReport {
    fn fmt(&self, f: &mut Formatter) -> fmt::Result {
        let r = self;
        writeln!(
            f,
            "Generalized Maxwell fit of {} samples: {} branches, {} iterations, mse {:.3e} N²m²",
            r.samples,
            r.model.branches.len(),
            r.iterations,
            r.mse
        )?;
        writeln!(f, "  k_inf {:.5} N·m/rad", r.model.k_inf)?;
        writeln!(f, "  branch   k (N·m/rad)   T (s)")?;
        for (i, b) in r.model.branches.iter().enumerate() {
            writeln!(
                f,
                "  {i:>6}   {:>11.5}   {:>9.3}",
                b.stiffness, b.time_constant
            )?;
        }
        let list = |v: &[f64]| {
            v.iter()
                .map(|x| format!("{x:.4}"))
                .collect::<Vec<_>>()
                .join(", ")
        };
        writeln!(f, "  poles (1/s)  {}", list(&r.poles))?;
        writeln!(f, "  zeros (1/s)  {}", list(&r.zeros))?;
        writeln!(
            f,
            "relaxation 500 s after a 1.5 s ramp to 40°: {:.3} of the torque at the ramp's end (thesis ≈ 0.6)",
            r.relaxation
        )?;
        writeln!(
            f,
            "soft grasp force after 500 s: {:+.0} % (thesis ≈ +120 % at ε = 0.1 N)",
            100.0 * r.soft_force_increase
        )?;
        if let Some(c) = &r.reference {
            let within = |e: Option<f64>| match e {
                Some(e) => format!("within {:.2} %", 100.0 * e),
                None => format!("{} of {}", r.poles.len(), c.poles.len()),
            };
            writeln!(
                f,
                "against the reference: poles {}, zeros {}; step to 45° (500 s) mse {:.3e} N²m², peak {:+.2} %; reference relaxation {:.3}",
                within(c.pole_error),
                within(c.zero_error),
                c.step.mse,
                100.0 * c.step.peak_error,
                c.relaxation
            )?;
        }
        Ok(())
    }
}
