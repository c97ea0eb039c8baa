//! The modular-grasping paper's own results, to print beside ours.

/// One row of the paper's Table I (the ketchup bottle, Y1 modules, M = 3, OpenRAVE on an
/// Intel i5 at 2.5 GHz).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct PaperTrial {
    pub iteration: usize,
    pub step: usize,
    pub modules: usize,
    pub fingers: &'static [usize],
    /// The base as the paper names it.
    pub base: &'static str,
    pub epsilon: f64,
    pub seconds: f64,
}

/// Table I as printed. The paper lists two-finger configurations three times: the linear
/// base, then the circular base and the one-opposable-finger base, which it notes are the
/// same for two fingers, once for each of its rows.
pub const TABLE_I: [PaperTrial; 6] = [
    PaperTrial {
        iteration: 1,
        step: 1,
        modules: 1,
        fingers: &[1],
        base: "-",
        epsilon: 0.0011,
        seconds: 21.0,
    },
    PaperTrial {
        iteration: 2,
        step: 2,
        modules: 2,
        fingers: &[2],
        base: "-",
        epsilon: 0.0028,
        seconds: 38.0,
    },
    PaperTrial {
        iteration: 2,
        step: 3,
        modules: 2,
        fingers: &[1, 1],
        base: "linear",
        epsilon: 0.0459,
        seconds: 49.0,
    },
    PaperTrial {
        iteration: 2,
        step: 4,
        modules: 2,
        fingers: &[1, 1],
        base: "circular or 1-opposable",
        epsilon: 0.0543,
        seconds: 34.0,
    },
    PaperTrial {
        iteration: 2,
        step: 5,
        modules: 2,
        fingers: &[1, 1],
        base: "circular or 1-opposable",
        epsilon: 0.0613,
        seconds: 35.0,
    },
    PaperTrial {
        iteration: 3,
        step: 6,
        modules: 3,
        fingers: &[3],
        base: "-",
        epsilon: 0.127,
        seconds: 47.0,
    },
];
