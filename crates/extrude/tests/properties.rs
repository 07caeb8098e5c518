//! Properties on random structures and guides: both solvers satisfy every constraint, the
//! exact cost is never above the greedy cost for the same point sets, and layouts do not
//! move with the guide's density or the clipart's scale.

mod synth;

use clipflip_extrude::Constraint;
use clipflip_extrude::{
    drawing_size, solve, Attribution, Error, Layout, Problem, SolveOptions, Solver,
};
use clipflip_structure::{OrderSource, Structure};
use proptest::prelude::*;
use proptest::test_runner::RngSeed;
use synth::{Rects, Rng};

/// A random scene: rectangles with a hidden true layout, and annotations over them.
#[derive(Clone, Debug)]
pub struct Scene {
    pub rects: Rects,
    pub boxes: Vec<synth::Box3>,
    pub annotations: String,
}

/// `groups`: whether the random constraints may be groups (which the hidden layout does
/// not obey) or only in-front pairs (which it does).
pub fn scene(seed: u64, parts: usize, constraints: usize, locks: bool, groups: bool) -> Scene {
    let mut rng = Rng::new(seed);
    let mut rects = Vec::new();
    let mut boxes = Vec::new();
    for _ in 0..parts {
        let (w, h) = (rng.range(5.0, 40.0), rng.range(5.0, 40.0));
        let r = (rng.range(0.0, 100.0 - w), rng.range(0.0, 100.0 - h), w, h);
        rects.push(r);
        boxes.push((r, rng.range(-20.0, 20.0), rng.range(2.0, 20.0)));
    }
    // Like a drawing: parts painted later have their front faces further front.
    let mut fronts: Vec<f64> = boxes.iter().map(|b| b.1 + 0.5 * b.2).collect();
    fronts.sort_by(f64::total_cmp);
    for (k, (b, f)) in boxes.iter_mut().zip(fronts).enumerate() {
        b.1 = f + k as f64 - 0.5 * b.2;
    }
    let mut same_depth = Vec::new();
    let mut same_thickness = Vec::new();
    let mut in_front = Vec::new();
    let mut parts_json = Vec::new();
    let pick = |rng: &mut Rng| (rng.next_u64() % parts as u64) as usize;
    let copied = rng.next_u64().is_multiple_of(2).then(|| pick(&mut rng));
    if let Some(q) = copied {
        // A part with two copies (two of the same object): the hidden layout has a second
        // box as thick as the first, behind it, with an empty gap clearly above the
        // depth the copies split needs to trust two objects (2 × the wall tolerance of
        // the drawing's size, ≈ 3.4 here): near that threshold the split is rightly
        // refused at one density and taken at another, which is no instability of the
        // solve.
        parts_json.push(format!(r#""p{q}": {{"copies": 2}}"#));
        let (r, z, d) = boxes[q];
        boxes.push((r, z - d - rng.range(6.0, 12.0), d));
    }
    for _ in 0..constraints {
        let (a, b) = (pick(&mut rng), pick(&mut rng));
        if a == b {
            continue;
        }
        match if groups { rng.next_u64() % 3 } else { 2 } {
            0 => same_depth.push(format!(r#"["p{a}", "p{b}"]"#)),
            1 => same_thickness.push(format!(r#"["p{a}", "p{b}"]"#)),
            // Explicit pairs follow the paint order, so no cycle can form, and leave out
            // the copied part, whose second copy the hidden layout puts behind.
            _ if copied == Some(a) || copied == Some(b) => {}
            _ => in_front.push(format!(r#"["p{}", "p{}"]"#, a.max(b), a.min(b))),
        }
    }
    if locks {
        let a = pick(&mut rng);
        parts_json.push(format!(
            r#""p{a}": {{"depth": {:.2}, "thickness": {:.2}}}"#,
            rng.range(-20.0, 20.0),
            rng.range(1.0, 20.0)
        ));
    }
    parts_json.sort();
    parts_json.dedup_by(|a, b| a[..4] == b[..4]);
    let annotations = format!(
        r#"{{"version": 1, "parts": {{{}}}, "same_depth": [{}], "same_thickness": [{}], "in_front": [{}]}}"#,
        parts_json.join(", "),
        same_depth.join(", "),
        same_thickness.join(", "),
        in_front.join(", ")
    );
    Scene {
        rects,
        boxes,
        annotations,
    }
}

/// Every constraint of `s` holds in `l`.
fn check(l: &Layout, s: &Structure, o: &SolveOptions, length: f64) -> Result<(), String> {
    let tol = 1e-6 * length;
    // The user's and the copies' pairs hold with the full margin; default pairs hold as
    // the layout reports them (a default pair the user's constraints made impossible is
    // relaxed to a tie, margin 0, or dropped, with a warning).
    for p in &s.order {
        let (a, b) = (&l.instances[p.front], &l.instances[p.back]);
        let margin = match l.constraints.iter().find_map(|c| match c {
            Constraint::InFront {
                front,
                back,
                margin,
                ..
            } if *front == a.id && *back == b.id => Some(*margin),
            _ => None,
        }) {
            Some(m) => m,
            None if p.source == OrderSource::Default && !l.warnings.is_empty() => continue,
            None => return Err(format!("{} over {} missing from the layout", a.id, b.id)),
        };
        let full = o.order_margin * length;
        if p.source != OrderSource::Default && margin < full - tol {
            return Err(format!(
                "the user's pair {} over {} was relaxed",
                a.id, b.id
            ));
        }
        if a.front() < b.front() + margin - tol {
            return Err(format!("{} not in front of {}", a.id, b.id));
        }
    }
    for g in &s.same_depth {
        let z0 = l.instances[g.members[0]].z;
        if g.members
            .iter()
            .any(|&m| (l.instances[m].z - z0).abs() > tol)
        {
            return Err(format!("{} not equal", g.key));
        }
    }
    for g in &s.same_thickness {
        let d0 = l.instances[g.members[0]].d;
        if g.members
            .iter()
            .any(|&m| (l.instances[m].d - d0).abs() > tol)
        {
            return Err(format!("{} not equal", g.key));
        }
    }
    for (i, inst) in s.instances.iter().enumerate() {
        let li = &l.instances[i];
        if let Some(z) = inst.depth {
            if (li.z - z).abs() > tol {
                return Err(format!("{} depth lock", li.id));
            }
        }
        match inst.thickness {
            Some(d) if (li.d - d).abs() > tol => return Err(format!("{} thickness lock", li.id)),
            None if li.d < o.min_thickness * length - tol => {
                return Err(format!("{} thinner than d_min", li.id))
            }
            _ => {}
        }
    }
    Ok(())
}

fn max_move(a: &Layout, b: &Layout, scale: f64) -> f64 {
    a.instances
        .iter()
        .zip(&b.instances)
        .map(|(x, y)| (x.z * scale - y.z).abs().max((x.d * scale - y.d).abs()))
        .fold(0.0, f64::max)
}

/// The proptest seed: `PROPTEST_RNG_SEED` when set (a number, or `random`), else fixed.
fn seed_from_env() -> RngSeed {
    match std::env::var("PROPTEST_RNG_SEED").as_deref() {
        Ok("random") => RngSeed::Random,
        Ok(n) => n.parse().map(RngSeed::Fixed).unwrap_or(RngSeed::Fixed(1)),
        Err(_) => RngSeed::Fixed(1),
    }
}

proptest! {
    // A fixed seed: CI runs the same 48 scenes each time (PROPTEST_RNG_SEED=random, or
    // any number, explores others).
    #![proptest_config(ProptestConfig {
        cases: 48,
        rng_seed: seed_from_env(),
        .. ProptestConfig::default()
    })]

    #[test]
    fn both_solvers_satisfy_every_constraint(
        seed in any::<u64>(), parts in 1usize..9, constraints in 0usize..8, locks in any::<bool>(),
        attributed in any::<bool>(),
    ) {
        let sc = scene(seed, parts, constraints, locks, true);
        let clipart = synth::svg(&sc.rects, 1.0);
        let Some(structure) = synth::structure(&clipart, &sc.annotations) else {
            return Ok(()); // contradictory locks in a group: rejected by the structure stage
        };
        let guide = synth::guide(&sc.boxes, 0.5, seed ^ 1, 1.0);
        let length = drawing_size(&clipart, &structure);
        let mut results = Vec::new();
        for solver in [Solver::Exact, Solver::Greedy] {
            let o = SolveOptions {
                solver,
                attribution: if attributed { Attribution::Attributed } else { Attribution::Paper },
                ..SolveOptions::default()
            };
            match solve(&clipart, &structure, &guide, &o) {
                Ok(l) => {
                    prop_assert!(l.instances.iter().all(|i| i.z.is_finite() && i.d.is_finite()));
                    if let Err(e) = check(&l, &structure, &o, length) {
                        prop_assert!(false, "{solver:?}: {e}\n{}", sc.annotations);
                    }
                    results.push(true);
                }
                Err(Error::Infeasible { conflict, constraints }) => {
                    // Only locks, or groups that tie an ordered pair together, conflict,
                    // and never through a default pair: those give way.
                    prop_assert!(
                        locks || constraints.iter().any(|c| c.kind.starts_with("same_")),
                        "infeasible without locks or groups: {conflict:?}"
                    );
                    prop_assert!(
                        !constraints.iter().any(|c| c.kind == "paint_order"),
                        "a default pair in the conflict: {conflict:?}"
                    );
                    prop_assert!(!conflict.is_empty());
                    results.push(false);
                }
                Err(e) => prop_assert!(false, "{e}"),
            }
        }
        prop_assert_eq!(results[0], results[1], "one solver found it feasible, the other not");
    }

    #[test]
    fn exact_cost_is_never_above_greedy(
        seed in any::<u64>(), parts in 1usize..9, constraints in 0usize..8, locks in any::<bool>(),
    ) {
        let sc = scene(seed, parts, constraints, locks, true);
        let clipart = synth::svg(&sc.rects, 1.0);
        let Some(structure) = synth::structure(&clipart, &sc.annotations) else { return Ok(()) };
        let guide = synth::guide(&sc.boxes, 0.5, seed ^ 2, 1.0);
        // The paper's point sets, fixed, so both solvers minimise the same function.
        let sets: Vec<Vec<_>> = structure.instances.iter().map(|inst| {
            let r = &clipart.parts[inst.part].region;
            guide.samples.iter().map(|s| s.p)
                .filter(|p| r.contains(clipflip_geom::Point::new(p.x, -p.y))).collect()
        }).collect();
        let o = SolveOptions::default();
        let p = Problem::new(&clipart, &structure, sets, guide.samples.len(), &o).unwrap();
        match (p.solve(Solver::Exact), p.solve(Solver::Greedy)) {
            (Ok(e), Ok(g)) => prop_assert!(
                e.cost.total <= g.cost.total * (1.0 + 1e-7) + 1e-9,
                "exact {:?} > greedy {:?}", e.cost, g.cost
            ),
            (Err(Error::Infeasible { .. }), Err(Error::Infeasible { .. })) => {}
            (e, g) => prop_assert!(false, "exact {:?} vs greedy {:?}", e.err(), g.err()),
        }
    }

    #[test]
    fn layouts_do_not_move_with_density_or_scale(
        seed in any::<u64>(), parts in 1usize..7, constraints in 0usize..5,
    ) {
        let sc = scene(seed, parts, constraints, false, false);
        let clipart = synth::svg(&sc.rects, 1.0);
        let Some(structure) = synth::structure(&clipart, &sc.annotations) else { return Ok(()) };
        let length = drawing_size(&clipart, &structure);
        let o = SolveOptions::default();
        let base = solve(&clipart, &structure, &synth::guide(&sc.boxes, 1.0, seed, 1.0), &o).unwrap();
        let dense = solve(&clipart, &structure, &synth::guide(&sc.boxes, 2.0, seed ^ 9, 1.0), &o).unwrap();
        prop_assert!(max_move(&base, &dense, 1.0) < 0.01 * length,
            "2× density moved by {}", max_move(&base, &dense, 1.0));
        let big = synth::svg(&sc.rects, 10.0);
        let big_s = synth::structure(&big, &sc.annotations).unwrap();
        let scaled = solve(&big, &big_s, &synth::guide(&sc.boxes, 1.0, seed, 10.0), &o).unwrap();
        prop_assert!(max_move(&base, &scaled, 10.0) < 0.01 * 10.0 * length,
            "×10 moved by {}", max_move(&base, &scaled, 10.0));
    }
}
