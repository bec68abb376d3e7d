//! Bracketed scalar roots: the Illinois variant of false position.
//!
//! Given a bracket `[a, b]` whose residuals `fa`, `fb` have opposite signs, each step takes the
//! false-position point `m = (a·fb − b·fa) / (fb − fa)` (the root of the chord), or the midpoint
//! when the chord is flat (`fb == fa`, or either residual NaN) or its root does not lie strictly
//! inside the bracket. The end whose residual has the sign of `f(m)` moves to `m` ([`illinois`]:
//! `a` when `f(m)·f(a) > 0`, else `b`; [`illinois_increasing`], for a bracket with `f(a) < 0 <
//! f(b)`: `a` when `f(m) < 0`, else `b` — the two tests differ only where the product
//! underflows, and each is kept as the loops it replaced wrote it); when the same
//! end moves twice in a row the residual kept at the other end is halved (the Illinois
//! modification), which removes the one-sided convergence of plain false position and gives
//! superlinear convergence (order ≈ 1.44) on a simple root.
//!
//! Termination is the caller's: after every evaluation `done(m, f(m), a, b)` is asked (with the
//! bracket before it is updated), and the iteration stops with [`Illinois::Converged`] when it
//! says so, or with [`Illinois::Exhausted`] after `max_iter` evaluations, handing back the
//! final bracket and the last evaluation so that the caller chooses what to return (the midpoint,
//! the last point, …). An evaluation that fails (`None`) stops the iteration with `None`.
//!
//! Reference: M. Dowell and P. Jarratt, "A modified regula falsi method for computing the root
//! of an equation", BIT 11 (1971) 168–174.
//!
//! The arithmetic (the order of the operations, the tests) is that of the hand-written loops it
//! replaced, so their results are bit-for-bit unchanged.

/// How an [`illinois`] iteration ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Illinois {
    /// `done` accepted the point `x` with residual `fx`.
    Converged { x: f64, fx: f64 },
    /// `max_iter` evaluations without `done`: the final bracket `[a, b]` (not ordered) and the
    /// last point evaluated, `x` with residual `fx`.
    Exhausted { a: f64, b: f64, x: f64, fx: f64 },
}

/// Close the bracket `(a, fa)`, `(b, fb)` (residuals of opposite signs) by Illinois false
/// position with a midpoint fallback; see the module documentation. `f` evaluates the residual
/// (`None` aborts), `done(x, fx, a, b)` is the caller's termination test, at most `max_iter`
/// evaluations are made (`max_iter` ≥ 1). The end with the residual of f(m)'s sign is the one
/// with `f(m)·f(a) > 0`.
pub fn illinois(
    a: (f64, f64),
    b: (f64, f64),
    max_iter: usize,
    f: impl FnMut(f64) -> Option<f64>,
    done: impl FnMut(f64, f64, f64, f64) -> bool,
) -> Option<Illinois> {
    run(a, b, max_iter, f, done, |fm, fa| fm * fa > 0.0)
}

/// [`illinois`] for a bracket `(a, fa)`, `(b, fb)` with `fa < 0 < fb`: `a` moves when `f(m) < 0`.
pub fn illinois_increasing(
    a: (f64, f64),
    b: (f64, f64),
    max_iter: usize,
    f: impl FnMut(f64) -> Option<f64>,
    done: impl FnMut(f64, f64, f64, f64) -> bool,
) -> Option<Illinois> {
    run(a, b, max_iter, f, done, |fm, _| fm < 0.0)
}

/// The iteration of [`illinois`] and [`illinois_increasing`]; `at_a(fm, fa)` says whether m
/// replaces a.
fn run(
    (mut a, mut fa): (f64, f64),
    (mut b, mut fb): (f64, f64),
    max_iter: usize,
    mut f: impl FnMut(f64) -> Option<f64>,
    mut done: impl FnMut(f64, f64, f64, f64) -> bool,
    at_a: impl Fn(f64, f64) -> bool,
) -> Option<Illinois> {
    let mut last = 0i8;
    let (mut m, mut fm) = (0.5 * (a + b), f64::NAN);
    for _ in 0..max_iter {
        m = if fb != fa {
            (a * fb - b * fa) / (fb - fa)
        } else {
            0.5 * (a + b)
        };
        if !(m > a.min(b) && m < a.max(b)) {
            m = 0.5 * (a + b);
        }
        fm = f(m)?;
        if done(m, fm, a, b) {
            return Some(Illinois::Converged { x: m, fx: fm });
        }
        if at_a(fm, fa) {
            a = m;
            fa = fm;
            if last == -1 {
                fb *= 0.5;
            }
            last = -1;
        } else {
            b = m;
            fb = fm;
            if last == 1 {
                fa *= 0.5;
            }
            last = 1;
        }
    }
    Some(Illinois::Exhausted { a, b, x: m, fx: fm })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn root_of_a_cubic() {
        let f = |x: f64| Some(x * x * x - 2.0);
        let r = illinois((0.0, -2.0), (2.0, 6.0), 100, f, |_, fx, _, _| {
            fx.abs() < 1e-14
        });
        let Some(Illinois::Converged { x, .. }) = r else {
            panic!("{r:?}")
        };
        assert!((x - 2f64.cbrt()).abs() < 1e-14);
    }

    #[test]
    fn exhausted_and_aborted() {
        let f = |x: f64| Some(x - 0.3);
        let r = illinois((0.0, -0.3), (1.0, 0.7), 2, f, |_, _, _, _| false).unwrap();
        assert!(matches!(r, Illinois::Exhausted { .. }));
        assert!(illinois((0.0, -0.3), (1.0, 0.7), 5, |_| None, |_, _, _, _| true).is_none());
    }
}
