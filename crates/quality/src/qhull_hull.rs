//! Reference implementation: the full 6-D convex hull by Qhull (reentrant libqhull_r, one
//! independent `qhT` per call, so it is safe from many threads at once).

use crate::wrench::Wrench;

/// Epsilon and volume of the convex hull of `wrenches`, from every facet of the full hull.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HullSummary {
    /// Smallest facet-hyperplane distance from the origin, or 0 if the origin is not
    /// strictly inside.
    pub epsilon: f64,
    /// 6-D volume of the hull (0 when it is not full-dimensional).
    pub volume: f64,
    pub facets: usize,
}

const DEGENERATE: HullSummary = HullSummary {
    epsilon: 0.0,
    volume: 0.0,
    facets: 0,
};

/// Builds the hull with Qhull (`Qt`: triangulated output, so each facet is a simplex for the
/// volume sum) and reads epsilon as the smallest `-offset` over facets. Degenerate input —
/// fewer than 7 points, not full-dimensional, non-finite — gives zeros, never an error.
pub fn hull_summary(wrenches: &[Wrench]) -> HullSummary {
    summary_with(wrenches, "Qt")
}

/// The hull's volume alone, built with Qhull's joggled input (`QJ`): always simplicial and
/// never merging facets, which is about twice as fast on the near-degenerate wrench sets
/// of area contacts (8.4 vs 15.5 ms for 8 contacts × 8 edges). The joggle moves points by
/// about 1e-11 of their range: volumes come out within about 1e-9 of the exact `Qt` hull's
/// (2.8e-10 measured on the unit hypercube), far below their meaning. Epsilon keeps `Qt`.
pub fn hull_volume(wrenches: &[Wrench]) -> f64 {
    summary_with(wrenches, "QJ").volume
}

fn summary_with(wrenches: &[Wrench], option: &str) -> HullSummary {
    if wrenches.len() < 7 || wrenches.iter().flatten().any(|x| !x.is_finite()) {
        return DEGENERATE;
    }
    let built = qhull::Qh::builder()
        .capture_stderr(true)
        .capture_stdout(true)
        .qhull_args([option])
        .map(|b| b.build_from_iter(wrenches.iter().map(|w| w.to_vec())));
    let qh = match built {
        Ok(Ok(qh)) => qh,
        _ => return DEGENERATE,
    };
    let mut centroid = [0.0; 6];
    for w in wrenches {
        for k in 0..6 {
            centroid[k] += w[k] / wrenches.len() as f64;
        }
    }
    let mut epsilon = f64::INFINITY;
    let mut volume = 0.0;
    let mut facets = 0;
    for facet in qh.facets() {
        // A facet without a hyperplane carries no offset.
        if facet.normal().is_none() {
            continue;
        }
        facets += 1;
        // Qhull: normal · x + offset <= 0 inside, unit normal.
        epsilon = epsilon.min(-facet.offset());
        if let Some(vs) = facet.vertices() {
            let pts: Vec<&[f64]> = vs.iter().filter_map(|v| v.point()).collect();
            if pts.len() == 6 {
                volume += simplex_volume(&centroid, &pts);
            }
        }
    }
    if facets == 0 {
        return DEGENERATE;
    }
    HullSummary {
        epsilon: epsilon.max(0.0),
        volume,
        facets,
    }
}

/// Volume of the 6-simplex (apex, 6 points) = |det| / 6!.
fn simplex_volume(apex: &[f64; 6], pts: &[&[f64]]) -> f64 {
    let m = nalgebra::Matrix6::from_fn(|r, c| pts[r][c] - apex[c]);
    m.determinant().abs() / 720.0
}
