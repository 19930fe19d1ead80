//! A run observed by `simulate_with` keeps nothing: with an observer that keeps nothing, the
//! allocations of a run 50 times as long, at the same output step (50 times the steps and
//! the reported times), are the same in number and in bytes, while `simulate`, which keeps
//! every state, allocates at least the 8 bytes of each of its numbers more. Alone in its
//! test binary, since the allocator's counts are the whole program's.

use std::alloc::System;
use std::ops::ControlFlow;

use humanvib::simulate::{Initial, SimulateOptions, SupportInput, simulate, simulate_with};
use stats_alloc::{INSTRUMENTED_SYSTEM, Region, Stats, StatsAlloc};

#[path = "common/pendulums.rs"]
mod pendulums;
use pendulums::Pendulum;

#[global_allocator]
static GLOBAL: &StatsAlloc<System> = &INSTRUMENTED_SYSTEM;

fn options(duration: f64) -> SimulateOptions {
    SimulateOptions {
        initial: vec![Initial::value("th", 1.0)],
        output_step: Some(1e-3),
        ..SimulateOptions::new(duration)
    }
}

/// What `f` allocated.
fn allocated(f: impl FnOnce()) -> Stats {
    let region = Region::new(GLOBAL);
    f();
    region.change()
}

#[test]
fn an_observer_that_keeps_nothing_runs_in_memory_that_does_not_grow_with_the_duration() {
    let still = SupportInput::still();
    let observed = |duration| {
        let mut lowest = f64::INFINITY;
        let stats = allocated(|| {
            simulate_with(&Pendulum, &still, &options(duration), |_, sample| {
                lowest = lowest.min(sample.coordinates()[0]);
                ControlFlow::Continue(())
            })
            .unwrap();
        });
        // Released at 1 rad, it swings to -1 rad and back.
        assert!((lowest + 1.0).abs() < 1e-5, "{lowest}");
        stats
    };
    let (short, long) = (observed(2.0), observed(100.0));
    assert_eq!(short.allocations, long.allocations, "{short:?}\n{long:?}");
    assert_eq!(short.bytes_allocated, long.bytes_allocated);
    let kept = |duration| {
        allocated(|| {
            simulate(&Pendulum, &still, &options(duration)).unwrap();
        })
    };
    // Time, coordinate, rate, supports' displacement and acceleration, energy, work,
    // dissipation: 8 numbers of 8 bytes at each of 98,000 more reported times.
    let more = kept(100.0).bytes_allocated - kept(2.0).bytes_allocated;
    assert!(more >= 8 * 8 * 98_000, "{more}");
}
