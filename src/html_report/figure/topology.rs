//! Where to draw a described model's bodies and supports. Bodies that the model places
//! apart are drawn where they are; a lumped model (every body at the origin) is laid out
//! from its topology: each body stands one level above what its vertical springs rest it
//! on (the first body a stretch reads sits above the second, as in `a.z - b.z`), bodies
//! that hang from one above sit one level below it, bodies side by side are spread
//! sideways, and pendulums hang from their pins with their real lengths.

use humanvib::description::{Anchor, Component, Description, ElementDescription};

/// World coordinates, m: `x` sideways (forward), `z` up.
pub(super) type Point = (f64, f64);

/// Height between levels, m.
const LEVEL: f64 = 0.24;
/// Sideways distance between bodies side by side, m.
const SPREAD: f64 = 0.2;
/// Two bodies closer than this, m, are drawn apart by the topology.
const COINCIDENT: f64 = 0.01;

/// How a support is drawn.
#[derive(Clone, Copy, Debug)]
pub(super) enum Shape {
    /// A surface at height `z` from `x0` to `x1`, bodies resting on it.
    Level { z: f64, x0: f64, x1: f64 },
    /// An upright surface at `x` from `z0` to `z1`, beside the bodies.
    Wall { x: f64, z0: f64, z1: f64 },
    /// A fixed pin at a point.
    Mount { x: f64, z: f64 },
}

/// The drawing's places.
#[derive(Clone, Debug)]
pub(super) struct Layout {
    /// Each body's centre at rest.
    pub centres: Vec<Point>,
    /// Each jointed body's pin (or slider point) at rest.
    pub hinges: Vec<Option<Point>>,
    /// Each support's shape.
    pub supports: Vec<Shape>,
    /// Whether limbs were spread side by side (a picture seen from the front).
    pub limbs: bool,
    /// Whether the layout is the topology's (else the model's own positions).
    pub topological: bool,
}

/// The two ends of an element and the component its stretch reads first.
fn ends(e: &ElementDescription) -> Option<(Anchor, Anchor, Component)> {
    let ends = e.ends();
    Some((*ends.first()?, *ends.get(1)?, e.component()?))
}

/// Node index of an anchor: bodies first, then supports.
fn node(d: &Description, a: Anchor) -> usize {
    match a {
        Anchor::Body(b) => b,
        Anchor::Support(s) => d.bodies.len() + s,
    }
}

impl Layout {
    /// The layout of `d`.
    pub fn new(d: &Description) -> Layout {
        let n = d.bodies.len();
        let real: Vec<Point> = d.bodies.iter().map(|b| (b.x, b.z)).collect();
        let free: Vec<usize> = (0..n).filter(|&i| d.bodies[i].joint.is_none()).collect();
        let coincide = free.iter().enumerate().any(|(k, &i)| {
            free[k + 1..]
                .iter()
                .any(|&j| (real[i].0 - real[j].0).hypot(real[i].1 - real[j].1) < COINCIDENT)
        });
        let mut layout = Layout {
            centres: real.clone(),
            hinges: d
                .bodies
                .iter()
                .map(|b| b.joint.as_ref().and_then(|j| j.hinge))
                .collect(),
            supports: Vec::new(),
            limbs: false,
            topological: coincide,
        };
        if coincide {
            layout.levels(d);
            layout.joints(d);
        }
        layout.supports = (0..d.supports.len())
            .map(|s| layout.support_shape(d, s))
            .collect();
        layout
    }

    /// Levels and sideways places from the vertical springs and dampers.
    fn levels(&mut self, d: &Description) {
        let n = d.bodies.len();
        let total = n + d.supports.len();
        // below[i]: the nodes node i rests on; above[i]: the nodes resting on it.
        let mut below: Vec<Vec<usize>> = vec![Vec::new(); total];
        let mut above: Vec<Vec<usize>> = vec![Vec::new(); total];
        for e in d.springs.iter().chain(&d.dampers) {
            if let Some((a, b, Component::Z)) = ends(e) {
                let (a, b) = (node(d, a), node(d, b));
                let jointed = |k: usize| k < n && d.bodies[k].joint.is_some();
                if a != b && !jointed(a) && !jointed(b) && !below[a].contains(&b) {
                    below[a].push(b);
                    above[b].push(a);
                }
            }
        }
        // Grounded nodes (supports, bodies on them, bodies resting on grounded ones): the
        // longest chain down to the ground. Bounded sweeps stop a cycle.
        let mut level: Vec<Option<i32>> = (0..total)
            .map(|k| (k >= n || d.bodies[k].support.is_some()).then_some(0))
            .collect();
        for _ in 0..total {
            let mut changed = false;
            for k in 0..n {
                let l = below[k]
                    .iter()
                    .filter_map(|&b| level[b])
                    .max()
                    .map(|l| l + 1);
                if l.is_some() && l > level[k] && d.bodies[k].support.is_none() {
                    level[k] = l;
                    changed = true;
                }
            }
            if !changed {
                break;
            }
        }
        let grounded: Vec<bool> = level.iter().map(Option::is_some).collect();
        // Hanging bodies: one level below what they hang from.
        for _ in 0..total {
            for k in 0..n {
                if level[k].is_none() {
                    level[k] = above[k]
                        .iter()
                        .filter_map(|&a| level[a])
                        .min()
                        .map(|l| l - 1);
                }
            }
        }
        let mut x: Vec<Option<f64>> = vec![None; total];
        // The ground row: bodies on supports only, bodies on supports, loose bodies.
        let row: Vec<(usize, f64)> = {
            let mut row: Vec<(usize, usize)> = (0..n)
                .filter(|&k| d.bodies[k].joint.is_none())
                .filter(|&k| {
                    below[k].iter().all(|&b| b >= n) && (grounded[k] || above[k].is_empty())
                })
                .map(|k| {
                    let s = d.bodies[k]
                        .support
                        .or_else(|| below[k].first().map(|b| b - n))
                        .unwrap_or(usize::MAX);
                    (s, k)
                })
                .collect();
            row.sort();
            // Bodies on different supports a little further apart, so are their supports.
            let mut at = 0.0;
            let mut placed: Vec<(usize, f64)> = Vec::new();
            for (i, &(s, k)) in row.iter().enumerate() {
                if i > 0 {
                    at += if row[i - 1].0 == s {
                        SPREAD
                    } else {
                        1.5 * SPREAD
                    };
                }
                placed.push((k, at));
            }
            placed.into_iter().map(|(k, x)| (k, x - at / 2.0)).collect()
        };
        for &(k, at) in &row {
            x[k] = Some(at);
            level[k] = Some(
                level[k]
                    .unwrap_or(1)
                    .max(i32::from(d.bodies[k].support.is_none())),
            );
        }
        self.spread(d, &below, &above, &grounded, &level, &mut x);
        for k in 0..n {
            if d.bodies[k].joint.is_some() {
                continue;
            }
            let z = if d.bodies[k].support.is_some() {
                0.05
            } else {
                f64::from(level[k].unwrap_or(1)) * LEVEL
            };
            self.centres[k] = (x[k].unwrap_or(0.0), z);
        }
    }

    /// Sideways places of the bodies above the ground row: over what they rest on, or beside
    /// or under what they hang from, siblings spread.
    fn spread(
        &mut self,
        d: &Description,
        below: &[Vec<usize>],
        above: &[Vec<usize>],
        grounded: &[bool],
        level: &[Option<i32>],
        x: &mut [Option<f64>],
    ) {
        let n = d.bodies.len();
        // Bodies on bodies, level by level upwards: over what they rest on, siblings spread.
        let mut order: Vec<usize> = (0..n).filter(|&k| grounded[k] && x[k].is_none()).collect();
        order.sort_by_key(|&k| level[k]);
        for &k in &order {
            if x[k].is_some() {
                continue;
            }
            let on: Vec<usize> = below[k].iter().copied().filter(|&b| b < n).collect();
            let siblings: Vec<usize> = order
                .iter()
                .copied()
                .filter(|&j| x[j].is_none() && below[j].iter().filter(|&&b| b < n).eq(on.iter()))
                .collect();
            let base = mean(on.iter().filter_map(|&b| x[b])).unwrap_or(0.0);
            self.limbs |= siblings.len() > 1;
            let half = (siblings.len() as f64 - 1.0) / 2.0;
            for (i, &j) in siblings.iter().enumerate() {
                x[j] = Some(base + (i as f64 - half) * SPREAD);
            }
        }
        // Hanging bodies, downwards: beside a body that stands on others, under one that
        // hangs.
        let mut hanging: Vec<usize> = (0..n)
            .filter(|&k| x[k].is_none() && d.bodies[k].joint.is_none())
            .collect();
        hanging.sort_by_key(|&k| std::cmp::Reverse(level[k]));
        for &k in &hanging {
            if x[k].is_some() {
                continue;
            }
            let from: Vec<usize> = above[k].iter().copied().filter(|&a| a < n).collect();
            let siblings: Vec<usize> = hanging
                .iter()
                .copied()
                .filter(|&j| x[j].is_none() && above[j].iter().filter(|&&a| a < n).eq(from.iter()))
                .collect();
            let base = mean(from.iter().filter_map(|&a| x[a])).unwrap_or(0.0);
            let beside = from
                .iter()
                .any(|&a| grounded[a] && below[a].iter().any(|&b| b < n));
            self.limbs |= siblings.len() > 1;
            for (i, &j) in siblings.iter().enumerate() {
                let offset = if beside {
                    // -1, +1, -2, +2, ... (+1 alone): clear of the column below.
                    let step = (i / 2 + 1) as f64;
                    let sign = if siblings.len() == 1 || i % 2 == 1 {
                        1.0
                    } else {
                        -1.0
                    };
                    sign * step * SPREAD
                } else {
                    (i as f64 - (siblings.len() as f64 - 1.0) / 2.0) * SPREAD
                };
                x[j] = Some(base + offset);
            }
        }
    }

    /// Jointed bodies where their parents are drawn, at their real distances; a pin on a
    /// parent's centre is drawn beside it.
    fn joints(&mut self, d: &Description) {
        let n = d.bodies.len();
        let mut done: Vec<bool> = d.bodies.iter().map(|b| b.joint.is_none()).collect();
        for _ in 0..n {
            for k in 0..n {
                let Some(j) = d.bodies[k].joint.as_ref().filter(|_| !done[k]) else {
                    continue;
                };
                let (drawn, real) = match j.parent {
                    Anchor::Body(p) if done[p] => (self.centres[p], (d.bodies[p].x, d.bodies[p].z)),
                    Anchor::Body(_) => continue,
                    Anchor::Support(_) => ((0.0, 0.0), (0.0, 0.0)),
                };
                let b = &d.bodies[k];
                let hinge_real = j.hinge.unwrap_or((b.x, b.z));
                let mut hinge = (
                    drawn.0 + hinge_real.0 - real.0,
                    drawn.1 + hinge_real.1 - real.1,
                );
                if matches!(j.parent, Anchor::Body(_))
                    && (hinge.0 - drawn.0).hypot(hinge.1 - drawn.1) < COINCIDENT
                {
                    // Beside every unjointed body, so that it hangs clear of them.
                    let right = (0..n)
                        .filter(|&i| d.bodies[i].joint.is_none())
                        .map(|i| self.centres[i].0)
                        .fold(drawn.0, f64::max);
                    hinge = (right + SPREAD, hinge.1 + 0.03);
                }
                self.centres[k] = (hinge.0 + b.x - hinge_real.0, hinge.1 + b.z - hinge_real.1);
                self.hinges[k] = Some(hinge);
                done[k] = true;
            }
        }
    }

    /// A support's shape: a level under the bodies resting on it, a wall beside the bodies it
    /// holds sideways, a mount at the pins hung from it.
    fn support_shape(&self, d: &Description, s: usize) -> Shape {
        let mut rests: Vec<Point> = Vec::new();
        let mut sideways: Vec<Point> = Vec::new();
        let mut vertical: Vec<Point> = Vec::new();
        for (k, b) in d.bodies.iter().enumerate() {
            if b.support == Some(s) {
                rests.push(self.centres[k]);
            }
            if let Some(j) = &b.joint
                && j.parent == Anchor::Support(s)
            {
                let (x, z) = self.hinges[k].unwrap_or(self.centres[k]);
                return Shape::Mount { x, z };
            }
        }
        for e in d.springs.iter().chain(&d.dampers) {
            let Some((a, b, c)) = ends(e) else { continue };
            let other = match (a, b) {
                (Anchor::Body(k), Anchor::Support(t)) | (Anchor::Support(t), Anchor::Body(k))
                    if t == s =>
                {
                    k
                }
                _ => continue,
            };
            match c {
                Component::X => sideways.push(self.centres[other]),
                _ => vertical.push(self.centres[other]),
            }
        }
        let lowest = vertical
            .iter()
            .chain(&rests)
            .map(|p| p.1)
            .fold(f64::INFINITY, f64::min);
        let on_top = !rests.is_empty()
            || (lowest.is_finite() && (!self.topological || lowest <= LEVEL + 1e-9));
        if on_top || sideways.is_empty() {
            let all: Vec<&Point> = rests.iter().chain(&vertical).chain(&sideways).collect();
            let x0 = all.iter().map(|p| p.0).fold(f64::INFINITY, f64::min);
            let x1 = all.iter().map(|p| p.0).fold(f64::NEG_INFINITY, f64::max);
            let z = if rests.is_empty() && lowest.is_finite() {
                lowest - if self.topological { LEVEL } else { 0.15 }
            } else {
                0.0
            };
            if !x0.is_finite() {
                return Shape::Level {
                    z: -0.1 * (s as f64 + 1.0),
                    x0: -0.3,
                    x1: 0.3,
                };
            }
            return Shape::Level {
                z,
                x0: x0 - 0.1,
                x1: x1 + 0.1,
            };
        }
        let x = sideways.iter().map(|p| p.0).fold(f64::INFINITY, f64::min) - 0.3;
        let z0 = sideways
            .iter()
            .chain(&vertical)
            .map(|p| p.1)
            .fold(f64::INFINITY, f64::min);
        let z1 = sideways
            .iter()
            .chain(&vertical)
            .map(|p| p.1)
            .fold(f64::NEG_INFINITY, f64::max);
        Shape::Wall {
            x,
            z0: z0 - 0.25,
            z1: z1 + 0.15,
        }
    }
}

fn mean(v: impl Iterator<Item = f64>) -> Option<f64> {
    let (s, k) = v.fold((0.0, 0), |(s, k), x| (s + x, k + 1));
    (k > 0).then(|| s / f64::from(k))
}
