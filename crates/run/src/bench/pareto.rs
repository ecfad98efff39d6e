//! The decisions a benchmark supports, on plain numbers so that tests can construct them:
//! which variants no other beats on both time and error (the Pareto front), and which is the
//! fastest within an error budget.

/// One candidate: its time (any unit, smaller is better) and its error (smaller is better).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Point {
    /// The cost axis (a time ratio): smaller is better.
    pub time: f64,
    /// The error axis: smaller is better.
    pub error: f64,
}

/// Whether `a` dominates `b`: no slower, no less accurate, and strictly better in one.
pub fn dominates(a: Point, b: Point) -> bool {
    a.time <= b.time && a.error <= b.error && (a.time < b.time || a.error < b.error)
}

/// For every point, whether it is on the Pareto front: no other point dominates it. Equal
/// points are all on the front (neither dominates the other). A point with a NaN time or
/// error is never on the front.
pub fn front(points: &[Point]) -> Vec<bool> {
    points
        .iter()
        .map(|p| {
            !p.time.is_nan()
                && !p.error.is_nan()
                && !points.iter().any(|q| !q.time.is_nan() && dominates(*q, *p))
        })
        .collect()
}

/// The index of the fastest point whose error is at most `budget` (the first of equals),
/// `None` when none fits.
pub fn fastest_within(points: &[Point], budget: f64) -> Option<usize> {
    points
        .iter()
        .enumerate()
        .filter(|(_, p)| p.error <= budget && !p.time.is_nan())
        .min_by(|(_, a), (_, b)| a.time.total_cmp(&b.time))
        .map(|(i, _)| i)
}
