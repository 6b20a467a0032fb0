//! The fitter's unit tests: focus prechecks, the cache, floors, sweeps and scores.

use super::*;
use crate::test_sets::{Bumps, Waves};
use crate::{PreparedSet, StopRule, Trajectory};

/// A wandering curve: loops and straight runs, 120 samples.
fn wandering() -> Trajectory {
    let pts: Vec<[f64; 2]> = (0..120)
        .map(|k| {
            let t = k as f64 / 20.0;
            [t + 0.8 * (1.3 * t).sin(), 0.6 * (0.9 * t).cos() * t]
        })
        .collect();
    Trajectory::from_xy(&pts).unwrap()
}

#[test]
fn the_focus_precheck_never_rejects_what_a_fit_accepts() {
    let prepared = PreparedSet::new(&Bumps::PLAIN).unwrap();
    let (mut pruned, mut total, mut within) = (0, 0, 0);
    for (traj, rule, noise) in [wandering(), wandering_3d()].iter().flat_map(|t| {
        [StopRule::WITHIN, StopRule::Crossing, StopRule::Band]
            .into_iter()
            .flat_map(move |r| [0.0, 0.02].map(|noise| (t, r, noise)))
    }) {
        let fitter = Fitter::new(
            &Bumps::PLAIN,
            &prepared,
            traj,
            Alignment::Best,
            &rule,
            0.3,
            noise,
        );
        let mut scratch = Scratch::default();
        for a in (0..118).step_by(3) {
            for b in (a + 2..120).step_by(5) {
                total += 1;
                if fitter.context.surely_fails(a, b) {
                    pruned += 1;
                    within += usize::from(rule == StopRule::WITHIN);
                    assert!(
                        fitter
                            .context
                            .fit(&mut scratch, &mut Fold::default(), a, b)
                            .needs_work,
                        "{rule:?}: [{a}, {b}] pruned but accepted"
                    );
                }
            }
        }
    }
    // The check must prune something to be worth having, under the `within` rule too (from
    // the level beyond which it rejects every segment).
    assert!(pruned > total / 10, "{pruned} of {total} pruned");
    assert!(
        within > total / 60,
        "{within} of {total} pruned under within"
    );
}

#[test]
fn a_rejected_segment_is_never_fitted_again() {
    let traj = wandering();
    let prepared = PreparedSet::new(&Bumps::PLAIN).unwrap();
    let rule = StopRule::Crossing;
    let mut fitter = Fitter::new(
        &Bumps::PLAIN,
        &prepared,
        &traj,
        Alignment::Best,
        &rule,
        0.3,
        0.0,
    );
    let mut asked = 0;
    for a in (0..118).step_by(7) {
        for b in (a + 2..120).step_by(9) {
            asked += 1;
            let first = fitter.passing(a, b);
            let done = fitter.fits_done();
            // Asked again, in either form: the same answer and no new fit.
            assert_eq!(fitter.passing(a, b), first);
            assert_eq!(fitter.fits_done(), done, "[{a}, {b}] refitted");
            if let Some(f) = first {
                assert_eq!(fitter.fit(a, b), f);
                assert_eq!(fitter.fits_done(), done);
            }
        }
    }
    // Some segments were turned away without a fit.
    assert!(
        fitter.fits_done() < asked,
        "{} of {asked}",
        fitter.fits_done()
    );
}

#[test]
fn a_floor_is_never_above_its_fit_and_a_chosen_fit_is_the_fit() {
    let prepared = PreparedSet::new(&Heights::new()).unwrap();
    let (mut tight, mut total, mut surely_failing) = (0, 0, 0);
    let cases = [StopRule::Crossing, StopRule::Within(0.5)]
        .into_iter()
        .flat_map(|rule| [(wandering(), rule), (wandering_3d(), rule)]);
    for (traj, rule) in cases {
        for alignment in [Alignment::Time, Alignment::ArcLength, Alignment::Best] {
            let set = Heights::new();
            let mut floors = Fitter::new(&set, &prepared, &traj, alignment, &rule, 0.3, 0.0);
            let mut direct = Fitter::new(&set, &prepared, &traj, alignment, &rule, 0.3, 0.0);
            for a in (0..110).step_by(3) {
                for b in (a + 2..120).step_by(4) {
                    let (fails, sse) = floors.floor(a, b);
                    // The fit resumed from the cached choice, bit for bit the direct one.
                    let fit = floors.fit(a, b);
                    assert_eq!(fit, direct.fit(a, b), "[{a}, {b}] {alignment:?}");
                    assert!(fails <= u8::from(fit.needs_work), "[{a}, {b}] fails");
                    surely_failing += usize::from(fails);
                    assert!(sse <= fit.sse, "[{a}, {b}]: floor {sse} above {}", fit.sse);
                    // Once fitted, the floor is the fit's own key.
                    assert_eq!(floors.floor(a, b), (u8::from(fit.needs_work), fit.sse));
                    total += 1;
                    if sse >= 0.95 * fit.sse {
                        tight += 1;
                    }
                }
            }
        }
    }
    // Floors far below their fits would prune nothing; under a rule with a level beyond
    // which it rejects, long failing segments are known to fail from their floor.
    assert!(
        tight > total * 3 / 4,
        "{tight} of {total} floors within 5 %"
    );
    assert!(
        surely_failing > total / 10,
        "{surely_failing} of {total} known to fail"
    );
}

#[test]
fn every_primitive_at_once_scores_what_each_scores_alone() {
    let (heights, mirrored) = (Heights::new(), MirroredHeights(Heights::new()));
    for set in [&heights as &dyn PrimitiveSource, &mirrored] {
        sweep_agrees(set);
    }
}

/// The heights, mirror images allowed.
struct MirroredHeights(Heights);
impl PrimitiveSource for MirroredHeights {
    fn name(&self) -> &str {
        "mirrored heights"
    }
    fn precision(&self) -> f64 {
        self.0.precision()
    }
    fn len(&self) -> usize {
        self.0.len()
    }
    fn primitive_name(&self, index: usize) -> &str {
        self.0.primitive_name(index)
    }
    fn eval_into(&self, index: usize, s: &[f64], out: &mut [Vec3]) {
        self.0.eval_into(index, s, out);
    }
    fn allows_mirror(&self) -> bool {
        true
    }
}

fn sweep_agrees(set: &dyn PrimitiveSource) {
    let prepared = PreparedSet::new(set).unwrap();
    let traj = wandering();
    let rule = StopRule::WITHIN;
    let fitter = Fitter::new(set, &prepared, &traj, Alignment::Best, &rule, 0.3, 0.0);
    let c = &fitter.context;
    let (mut u, mut plain, mut mirrored) = (Vec::new(), Vec::new(), Vec::new());
    for a in (0..110).step_by(5) {
        for b in (a + 2..120).step_by(9) {
            let frame = c.base_frame(a, b).unwrap();
            let q: Vec<Vec3> = (a..=b).map(|k| frame.to_chord(traj.point(k))).collect();
            for pairing in [Pairing::ArcLength, Pairing::Time] {
                c.align(pairing, a, b, &mut u);
                let at: Vec<TablePos> = u.iter().map(|&u| TablePos::of(u)).collect();
                let by_arc = pairing == Pairing::ArcLength;
                prepared
                    .sweep(by_arc)
                    .scores(&q, &at, &mut plain, &mut mirrored);
                for i in 0..set.len() {
                    let (e, flip, _, _) = c.score(i, &q, &at, pairing, f64::INFINITY).unwrap();
                    let flipped = set.allows_mirror() && mirrored[i] < plain[i];
                    let swept = if flipped { mirrored[i] } else { plain[i] };
                    assert_eq!(swept.to_bits(), e.to_bits(), "[{a}, {b}] {i} {pairing}");
                    assert_eq!(flipped, flip);
                }
            }
        }
    }
}

#[test]
fn the_tables_lie_within_their_deviation() {
    let set = Heights::new();
    let prepared = PreparedSet::new(&set).unwrap();
    for i in 0..set.len() {
        let delta = prepared.deviation(&set, i);
        assert!(delta > 0.0 && delta < 1e-3, "{i}: {delta}");
        let u: Vec<f64> = (0..=5000).map(|k| k as f64 / 5000.0).collect();
        let mut s = Vec::new();
        prepared.params_at_arc(i, &u, &mut s);
        for (by_arc, s) in [(false, &u), (true, &s)] {
            let mut exact = vec![Vec3::zeros(); u.len()];
            set.eval_into(i, s, &mut exact);
            for (&u, e) in u.iter().zip(&exact) {
                let off = (prepared.tabulated(i, TablePos::of(u), by_arc) - e).norm();
                assert!(off <= delta, "{i} at {u} ({by_arc}): {off} > {delta}");
            }
        }
    }
}

/// The wandering curve lifted into 3D (a helix-like climb), 120 samples.
fn wandering_3d() -> Trajectory {
    let pts = wandering()
        .points()
        .iter()
        .enumerate()
        .map(|(k, p)| Vec3::new(p.x, p.y, 0.4 * (k as f64 / 15.0).sin()))
        .collect();
    Trajectory::new(3, pts).unwrap()
}

#[test]
fn a_bounded_score_is_the_score_or_shows_it_exceeds_the_bound() {
    let prepared = PreparedSet::new(&Bumps::PLAIN).unwrap();
    let rule = StopRule::WITHIN;
    let (mut cut, mut total) = (0, 0);
    for traj in [wandering(), wandering_3d()] {
        let fitter = Fitter::new(
            &Bumps::PLAIN,
            &prepared,
            &traj,
            Alignment::Best,
            &rule,
            0.3,
            0.0,
        );
        let c = &fitter.context;
        let mut u = Vec::new();
        for a in (0..110).step_by(4) {
            for b in (a + 2..120).step_by(7) {
                let frame = c.base_frame(a, b).unwrap();
                let q: Vec<Vec3> = (a..=b).map(|k| frame.to_chord(traj.point(k))).collect();
                for pairing in [Pairing::ArcLength, Pairing::Time] {
                    c.align(pairing, a, b, &mut u);
                    let at: Vec<TablePos> = u.iter().map(|&u| TablePos::of(u)).collect();
                    for i in 0..Bumps::PLAIN.len() {
                        let full = c.score(i, &q, &at, pairing, f64::INFINITY).unwrap();
                        for factor in [0.3, 0.9, 1.0, 1.1, 3.0] {
                            let bound = factor * full.0;
                            total += 1;
                            match c.score(i, &q, &at, pairing, bound) {
                                // Whenever it answers, the answer is the full one, bit for bit.
                                Some(s) => assert_eq!(s, full),
                                None => {
                                    cut += 1;
                                    assert!(full.0 > bound, "[{a}, {b}] {i}: cut within its bound");
                                }
                            }
                        }
                    }
                }
            }
        }
    }
    // Bounds below the score must cut it short in most cases to be worth having.
    assert!(cut > total / 4, "{cut} of {total} cut short");
}

/// Sine bumps of nine heights, from -0.4 to 0.4: enough primitives to be screened.
struct Heights(Vec<String>);
impl Heights {
    fn new() -> Self {
        Heights((0..9).map(|k| format!("bump{k}")).collect())
    }
}
impl PrimitiveSource for Heights {
    fn name(&self) -> &str {
        "heights"
    }
    fn precision(&self) -> f64 {
        0.05
    }
    fn len(&self) -> usize {
        self.0.len()
    }
    fn primitive_name(&self, index: usize) -> &str {
        &self.0[index]
    }
    fn eval_into(&self, index: usize, s: &[f64], out: &mut [Vec3]) {
        let h = 0.1 * index as f64 - 0.4;
        for (o, &s) in out.iter_mut().zip(s) {
            *o = Vec3::new(s, h * (std::f64::consts::PI * s).sin(), 0.0);
        }
    }
}

#[test]
fn the_primitive_scored_first_changes_no_fit() {
    let set = Heights::new();
    let prepared = PreparedSet::new(&set).unwrap();
    for traj in [wandering(), wandering_3d()] {
        for alignment in [Alignment::Best, Alignment::ArcLength, Alignment::Time] {
            let rule = StopRule::Crossing;
            let fitter = Fitter::new(&set, &prepared, &traj, alignment, &rule, 0.3, 0.0);
            let mut scratch = Scratch::default();
            // Short segments (every primitive scored in full) and long ones (screened).
            for a in (0..110).step_by(6) {
                for b in (a + 2..120).step_by(11) {
                    let fits: Vec<SegmentFit> = (0..set.len())
                        .map(|hint| {
                            scratch.ranking.hint = hint;
                            fitter.context.fit(&mut scratch, &mut Fold::default(), a, b)
                        })
                        .collect();
                    assert!(fits.iter().all(|f| *f == fits[0]), "[{a}, {b}] {alignment}");
                }
            }
        }
    }
}

/// A long wandering curve in `dim` (2 or 3) dimensions: 600 samples.
fn long_wandering(dim: usize) -> Trajectory {
    let pts = (0..600)
        .map(|k| {
            let t = k as f64 / 40.0;
            let z = if dim == 3 { 0.5 * (0.7 * t).sin() } else { 0.0 };
            Vec3::new(t + 0.8 * (1.3 * t).sin(), 0.6 * (0.9 * t).cos() * t, z)
        })
        .collect();
    if dim <= 3 {
        return Trajectory::new(dim, pts).unwrap();
    }
    // In D > 3 dimensions the 3D curve, turned out of its space and with wandering extra
    // coordinates.
    let rows: Vec<Vec<f64>> = pts
        .iter()
        .enumerate()
        .map(|(k, p)| {
            let t = k as f64 / 40.0;
            let z = 0.5 * (0.7 * t).sin();
            let mut row = vec![p.x, 0.8 * p.y + 0.6 * z, 0.6 * p.y - 0.8 * z];
            row.extend((3..dim).map(|d| 0.4 * (0.5 * t + d as f64).cos()));
            row
        })
        .collect();
    Trajectory::from_rows(&rows).unwrap()
}

#[test]
fn runs_of_samples_answer_as_samples_do() {
    let prepared = PreparedSet::new(&Bumps::PLAIN).unwrap();
    let (mut outside, mut total) = (0, 0);
    for dim in [2, 3] {
        let traj = long_wandering(dim);
        let rule = StopRule::WITHIN;
        let fitter = Fitter::new(
            &Bumps::PLAIN,
            &prepared,
            &traj,
            Alignment::Best,
            &rule,
            0.3,
            0.0,
        );
        let c = &fitter.context;
        let focus = prepared.focus(dim);
        for a in (0..590).step_by(7) {
            for b in (a + 1..600).step_by(11) {
                let Some(frame) = c.base_frame(a, b) else {
                    continue;
                };
                for margin in [0.0, 0.05, 0.3, 2.0] {
                    let one_by_one = (a..=b)
                        .any(|k| focus.clearly_outside(frame.to_chord(traj.point(k)), margin));
                    assert_eq!(c.any_clearly_outside(a, b, &frame, margin), one_by_one);
                    total += 1;
                    outside += usize::from(one_by_one);
                }
            }
        }
    }
    assert!(
        outside > total / 10 && outside < total * 9 / 10,
        "{outside} of {total}"
    );
}

#[test]
fn the_screen_never_turns_away_a_fit_of_use() {
    let sets: [&dyn PrimitiveSource; 4] = [
        &Bumps::PLAIN,
        &Bumps {
            height: 0.3,
            mirror: true,
        },
        // Many alike primitives: screened group by group.
        &Waves {
            count: 30,
            mirror: true,
        },
        &Waves {
            count: 12,
            mirror: false,
        },
    ];
    let (mut turned, mut total, mut wide) = (0, 0, 0);
    for &set in &sets {
        let prepared = PreparedSet::new(set).unwrap();
        for dim in [2, 3, 5] {
            let traj = long_wandering(dim);
            for rule in [StopRule::WITHIN, StopRule::Crossing, StopRule::Band] {
                for alignment in [Alignment::Best, Alignment::Time, Alignment::ArcLength] {
                    for noise in [0.0, 0.02] {
                        let fitter =
                            Fitter::new(set, &prepared, &traj, alignment, &rule, 0.3, noise);
                        let c = &fitter.context;
                        let mut scratch = Scratch::default();
                        for a in (0..560).step_by(23) {
                            for b in (a + 34..600).step_by(29) {
                                let Some(frame) = c.base_frame(a, b) else {
                                    continue;
                                };
                                let fit = c.fit(&mut scratch, &mut Fold::default(), a, b);
                                for budget in [f64::INFINITY, 2.0 * fit.cost(), fit.cost() * 0.999]
                                {
                                    // No screen without a level or a budget.
                                    let screened = match c.screen_corridor(
                                        &mut scratch.screen,
                                        a,
                                        b,
                                        &frame,
                                        budget,
                                    ) {
                                        Corridor::Unscreened => continue,
                                        Corridor::Fails => Screened::Fails,
                                        Corridor::Open => {
                                            c.screen_placements(&mut scratch, &frame, budget)
                                        }
                                    };
                                    total += 1;
                                    match screened {
                                        Screened::Fails => {
                                            turned += 1;
                                            wide += usize::from(dim > 3);
                                            assert!(fit.needs_work, "[{a}, {b}] fails but passes");
                                        }
                                        Screened::TooCostly => {
                                            turned += 1;
                                            assert!(
                                                fit.needs_work || fit.cost() >= budget,
                                                "[{a}, {b}] too costly at {budget} but {}",
                                                fit.cost()
                                            );
                                        }
                                        Screened::Open => {}
                                    }
                                }
                            }
                        }
                    }
                }
            }
        }
    }
    assert!(turned > total / 10, "{turned} of {total} turned away");
    // Folded segments are screened too (for failing only).
    assert!(wide > 0, "{wide}");
}

/// The corridor test the optimal strategy bounds its distances with ([`CorridorTest`]) never
/// fails a segment whose fit passes, in 2D and 3D, with and without mirror images, many alike
/// primitives or few, under every stop rule and alignment, with and without noise; and it does
/// turn segments away, as the screen's corridor does and more.
#[test]
fn the_corridor_test_never_fails_a_passing_segment() {
    let sets: [&dyn PrimitiveSource; 3] = [
        &Bumps::PLAIN,
        &Bumps {
            height: 0.3,
            mirror: true,
        },
        &Waves {
            count: 30,
            mirror: true,
        },
    ];
    let (mut failed, mut total, mut by_screen) = (0, 0, 0);
    for &set in &sets {
        let prepared = PreparedSet::new(set).unwrap();
        for dim in [2, 3] {
            let traj = long_wandering(dim);
            for rule in [StopRule::WITHIN, StopRule::Crossing, StopRule::Band] {
                for alignment in [Alignment::Best, Alignment::Time, Alignment::ArcLength] {
                    for noise in [0.0, 0.02] {
                        let fitter =
                            Fitter::new(set, &prepared, &traj, alignment, &rule, 0.3, noise);
                        let c = &fitter.context;
                        let Some(test) = c.corridor_test() else {
                            assert!(c.level.is_none());
                            continue;
                        };
                        let mut scratch = Scratch::default();
                        for a in (0..560).step_by(23) {
                            for b in (a + 2..600).step_by(29) {
                                let fails = test.fails(a, b);
                                total += 1;
                                if !fails {
                                    continue;
                                }
                                failed += 1;
                                let fit = c.fit(&mut scratch, &mut Fold::default(), a, b);
                                assert!(fit.needs_work, "[{a}, {b}] fails the test but passes");
                                let frame = c.base_frame(a, b).unwrap();
                                let screen = c.screen_corridor(
                                    &mut scratch.screen,
                                    a,
                                    b,
                                    &frame,
                                    f64::INFINITY,
                                );
                                by_screen += usize::from(screen == Corridor::Fails);
                            }
                        }
                    }
                }
            }
        }
    }
    assert!(failed > total / 10, "{failed} of {total} failed");
    // The groups' boxes turn away segments the corridor alone leaves open.
    assert!(by_screen < failed, "{by_screen} of {failed}");
}
