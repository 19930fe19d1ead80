//! The switchings of springs with a clearance or a contact during a run: where an idle
//! spring engages (an impact: a contact made, an end stop hit) and where an engaged one
//! goes idle (a separation), each located in the step that crosses it by bisection on the
//! integrator's continuous extension.

use crate::Model;
use humanvib_core::SpringLaw;

/// What a spring did at an event.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Switch {
    /// An idle spring engaged: a contact made, an end stop hit.
    Impact,
    /// An engaged spring went idle: a contact separated, an end stop left.
    Separation,
}

impl Switch {
    /// `impact` or `separation`.
    pub fn name(self) -> &'static str {
        match self {
            Switch::Impact => "impact",
            Switch::Separation => "separation",
        }
    }
}

/// One switching of a spring's law.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct SpringEvent {
    /// When, s (to about 1e-12 of the step that crosses it).
    pub time: f64,
    /// The spring's name.
    pub spring: String,
    /// What it did.
    pub switch: Switch,
}

/// Bisections per located event: the step's fraction to 2^-50.
const BISECTIONS: usize = 50;

/// The springs with kinks a run watches, and what it found.
pub(super) struct Watch {
    /// (spring index, law) of each watched spring.
    springs: Vec<(usize, SpringLaw)>,
    /// Whether each is engaged at the last accepted time.
    engaged: Vec<bool>,
    pub events: Vec<SpringEvent>,
}

/// Whether `law` is engaged at `s`, its edges counted idle (where the force is zero).
fn engaged(law: &SpringLaw, s: f64) -> bool {
    law.engaged(s).is_some_and(|e| e != 0.0)
}

impl Watch {
    /// The watch of `model` at (q, u): its springs with a gap or a contact, if any (their
    /// stretches could not be had: none).
    pub(super) fn new(model: &dyn Model, q: &[f64], u: &[f64]) -> Option<Watch> {
        let at = model.springs_at(q, u).ok()?;
        let springs: Vec<(usize, SpringLaw)> = at
            .iter()
            .enumerate()
            .filter(|(_, (_, law))| !law.edges().is_empty())
            .map(|(i, (_, law))| (i, *law))
            .collect();
        if springs.is_empty() {
            return None;
        }
        let engaged = springs.iter().map(|&(i, l)| engaged(&l, at[i].0)).collect();
        Some(Watch {
            springs,
            engaged,
            events: Vec::new(),
        })
    }

    /// After a step from `t` of `h`: `state(theta)` gives (q, u) at `t + theta h`.
    /// Records the springs that switched in the step, each at the time bisection finds.
    pub(super) fn step(
        &mut self,
        model: &dyn Model,
        t: f64,
        h: f64,
        state: &mut dyn FnMut(f64) -> (Vec<f64>, Vec<f64>),
    ) {
        let mut stretches = |theta: f64| {
            let (q, u) = state(theta);
            model.springs_at(&q, &u).ok()
        };
        let Some(end) = stretches(1.0) else {
            return;
        };
        let names = &model.info().springs;
        let mut found = Vec::new();
        for (w, &(i, law)) in self.springs.iter().enumerate() {
            let now = engaged(&law, end[i].0);
            if now == self.engaged[w] {
                continue;
            }
            let (mut lo, mut hi) = (0.0, 1.0);
            for _ in 0..BISECTIONS {
                let mid = 0.5 * (lo + hi);
                match stretches(mid) {
                    Some(s) if engaged(&law, s[i].0) == now => hi = mid,
                    _ => lo = mid,
                }
            }
            self.engaged[w] = now;
            found.push(SpringEvent {
                time: t + hi * h,
                spring: names[i].to_string(),
                switch: if now {
                    Switch::Impact
                } else {
                    Switch::Separation
                },
            });
        }
        found.sort_by(|a, b| a.time.total_cmp(&b.time));
        self.events.extend(found);
    }
}
