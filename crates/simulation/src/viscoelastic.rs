//! Viscoelastic flexures (FROG thesis §4.1.4): a Generalized Maxwell spring in place of a
//! flexure's linear one, so a held grasp relaxes as the printed flexures do.
//!
//! The restoring torque about the rest angle is τ = k_∞ (θ − rest) + Σ σ_i with
//! dσ_i/dt = k_i dθ/dt − σ_i / T_i (one spring–dashpot branch each). Over a step h with
//! the angle moving linearly, σ_i ← e^{−h/T_i} σ_i + a_i Δθ, a_i = k_i (T_i/h)(1 −
//! e^{−h/T_i}) (exact for that motion), which is linear in the step's end angle: the
//! flexure stays an implicit rapier position motor, of stiffness K = k_∞ + Σ a_i and a
//! target that carries the branches' decayed stress. Units: N·m/rad, s, rad.

/// Equilibrium stiffness k_∞ of graspkit's reference FROG flexure, N·m/rad (an
/// assumption, the thesis gives no parameters; docs/frog.md): with
/// [`FROG_REFERENCE_BRANCHES`], 0.048 N·m/rad instantaneous, relaxing to ≈ 60 % in 500 s
/// after a 1.5 s ramp to 40°, as the thesis's fitted model predicts.
pub const FROG_REFERENCE_K_INF: f64 = 0.024;

/// The reference flexure's Maxwell branches: (k_i N·m/rad, T_i s), five from 0.7 s to
/// 100 s (the thesis's step test ran "roughly 5x the longest time constant", 500 s).
pub const FROG_REFERENCE_BRANCHES: [(f64, f64); 5] = [
    (0.008, 0.7),
    (0.005, 3.5),
    (0.004, 12.0),
    (0.004, 35.0),
    (0.003, 100.0),
];

/// A flexure's Maxwell model as fractions of the joint's stiffness, so one shape serves
/// flexures of different stiffness: each joint's k_∞ and k_i are these times its spring's
/// stiffness (which is then the flexure's instantaneous stiffness when they sum to 1).
#[derive(Clone, Debug, PartialEq)]
pub struct Viscoelastic {
    /// k_∞ over the joint's stiffness.
    pub relaxed: f64,
    /// (k_i over the joint's stiffness, T_i in s) per branch.
    pub branches: Vec<(f64, f64)>,
}

impl Viscoelastic {
    /// The shape of a model with equilibrium stiffness `k_inf` and `(k_i, T_i)` branches
    /// (N·m/rad, s), normalised by its instantaneous stiffness; None when that is not
    /// positive or a branch is not finite, negative, or has no positive time constant.
    pub fn normalised(k_inf: f64, branches: &[(f64, f64)]) -> Option<Viscoelastic> {
        let k0 = k_inf + branches.iter().map(|b| b.0).sum::<f64>();
        let valid = k_inf.is_finite()
            && k_inf >= 0.0
            && branches
                .iter()
                .all(|&(k, t)| k.is_finite() && k >= 0.0 && t.is_finite() && t > 0.0);
        (valid && k0.is_finite() && k0 > 0.0).then(|| Viscoelastic {
            relaxed: k_inf / k0,
            branches: branches.iter().map(|&(k, t)| (k / k0, t)).collect(),
        })
    }

    /// The shape of graspkit's reference FROG flexure ([`FROG_REFERENCE_K_INF`],
    /// [`FROG_REFERENCE_BRANCHES`]).
    pub fn frog_reference() -> Viscoelastic {
        Viscoelastic::normalised(FROG_REFERENCE_K_INF, &FROG_REFERENCE_BRANCHES)
            .expect("the reference flexure is a valid model")
    }
}

/// One viscoelastic flexure's state in a running simulation.
#[derive(Clone, Debug)]
pub(crate) struct FlexureState {
    rest: f64,
    k_inf: f64,
    /// Per branch: (a_i, e^{−h/T_i}), N·m/rad and 1.
    steps: Vec<(f64, f64)>,
    /// Σ a_i, N·m/rad.
    a: f64,
    /// Branch stresses σ_i, N·m.
    sigma: Vec<f64>,
    /// The angle the stresses were last brought to, rad.
    q: f64,
}

impl FlexureState {
    /// A relaxed flexure at `q0` (stress-free there: the printed flexure's rest is where
    /// the simulation starts it only when `q0 == rest`; else the branches start relaxed at
    /// `q0`), its spring `stiffness` about `rest`, stepping `h` s.
    pub(crate) fn new(model: &Viscoelastic, rest: f64, stiffness: f64, q0: f64, h: f64) -> Self {
        let steps = model
            .branches
            .iter()
            .map(|&(k, t)| {
                let decay = (-h / t).exp();
                (k * stiffness * (t / h) * (1.0 - decay), decay)
            })
            .collect::<Vec<_>>();
        FlexureState {
            rest,
            k_inf: model.relaxed * stiffness,
            a: steps.iter().map(|s| s.0).sum(),
            sigma: vec![0.0; steps.len()],
            steps,
            q: q0,
        }
    }

    /// Brings the branch stresses to the angle `q` the last step ended at.
    pub(crate) fn advance(&mut self, q: f64) {
        let dq = q - self.q;
        for (s, &(a, decay)) in self.sigma.iter_mut().zip(&self.steps) {
            *s = decay * *s + a * dq;
        }
        self.q = q;
    }

    /// The motor for the next step: (target, stiffness) such that the motor's torque
    /// K (target − θ) is minus the restoring torque at the step's end angle θ.
    pub(crate) fn motor(&self) -> (f64, f64) {
        let (a, k) = (self.a, self.k_inf + self.a);
        let decayed: f64 = self
            .sigma
            .iter()
            .zip(&self.steps)
            .map(|(s, st)| st.1 * s)
            .sum();
        ((self.k_inf * self.rest - decayed + a * self.q) / k, k)
    }

    /// The restoring torque at the last angle, N·m.
    #[cfg(test)]
    pub(crate) fn torque(&self) -> f64 {
        self.k_inf * (self.q - self.rest) + self.sigma.iter().sum::<f64>()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_held_step_relaxes_as_the_maxwell_model_says() {
        // Step to 0.5 rad in one step, then hold: τ(t) = 0.5 (k_inf + Σ k_i e^{−t/T_i}).
        let (h, k) = (1.0 / 600.0, 0.048);
        let m = Viscoelastic::frog_reference();
        let mut f = FlexureState::new(&m, 0.0, k, 0.0, h);
        let mut t = 0.0;
        f.advance(0.5);
        for _ in 0..(60.0 / h) as usize {
            f.advance(0.5);
            t += h;
        }
        let exact = 0.5
            * k
            * (m.relaxed
                + m.branches
                    .iter()
                    .map(|&(ki, ti)| ki * (-t / ti).exp())
                    .sum::<f64>());
        // The first step's ramp (h s) relaxes the fast branch a little less than a jump.
        assert!(
            (f.torque() - exact).abs() < 1e-3 * exact,
            "{} vs {exact}",
            f.torque()
        );
        // The motor then holds the angle with that torque: K (target − θ) = −τ.
        let (target, stiffness) = f.motor();
        let decayed: f64 = f.sigma.iter().zip(&f.steps).map(|(s, st)| st.1 * s).sum();
        let expected = f.k_inf * 0.5 + decayed;
        assert!((stiffness * (0.5 - target) - expected).abs() < 1e-12);
    }

    #[test]
    fn the_motor_is_as_stiff_as_the_flexure_at_first_and_a_bad_model_is_refused() {
        let (h, k) = (1.0 / 600.0, 0.048);
        let f = FlexureState::new(&Viscoelastic::frog_reference(), 0.0, k, 0.0, h);
        let (target, stiffness) = f.motor();
        assert!(target.abs() < 1e-15);
        // Over one step the branches barely relax: the step stiffness is ≈ k.
        assert!((stiffness - k).abs() < 0.01 * k && stiffness < k);
        assert!(Viscoelastic::normalised(0.0, &[]).is_none());
        assert!(Viscoelastic::normalised(0.02, &[(0.01, 0.0)]).is_none());
        assert!(Viscoelastic::normalised(0.02, &[(-0.01, 1.0)]).is_none());
        assert!(Viscoelastic::normalised(f64::NAN, &[(0.01, 1.0)]).is_none());
    }
}
