//! Looking models up by name again and again keeps nothing, as the command-line program and
//! the Python package do: a built-in model compiled from its model file, and a model file
//! named by its path, each looked up 3,000 times after 300 to warm up, then dropped. The
//! allocator's bytes handed out and taken back balance to the byte, and the resident memory
//! grows by less than 300 kB (100 bytes a lookup), where the names of a kept model come to
//! about 1 KB. 3,000 lookups, not 100,000: one compiles a model, about 1 ms in the test
//! profile. Alone in its test binary, and one test, since the counts are the whole
//! program's.

use std::alloc::System;

use humanvib::Model;
use humanvib_models::lookup::file_model_named;
use stats_alloc::{INSTRUMENTED_SYSTEM, Region, StatsAlloc};

#[global_allocator]
static GLOBAL: &StatsAlloc<System> = &INSTRUMENTED_SYSTEM;

const LOOKUPS: usize = 3_000;

/// This process's resident memory, kB, where `/proc/self/status` tells it.
fn resident_kb() -> Option<i64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let kb = status.lines().find_map(|l| l.strip_prefix("VmRSS:"))?;
    kb.trim().trim_end_matches("kB").trim().parse().ok()
}

#[test]
fn three_thousand_lookups_of_a_builtin_and_of_a_file_keep_no_memory() {
    let file = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../examples/models/fairley-griffin-1989.hvm"
    );
    for name in ["fairley-griffin-1989", file] {
        let look = || {
            let model = file_model_named(name).unwrap();
            assert_eq!(model.info().name, "fairley-griffin-1989");
            // The program's own model by that name, borrowed: nothing to keep.
            assert!(humanvib_models::find(&model.info().name).is_some());
        };
        (0..LOOKUPS / 10).for_each(|_| look());
        let before = resident_kb();
        let region = Region::new(GLOBAL);
        (0..LOOKUPS).for_each(|_| look());
        let stats = region.change();
        let grown = resident_kb().zip(before).map(|(a, b)| a - b);
        // A reallocation counts its growth as allocated and its shrinking as freed.
        let kept = stats.bytes_allocated as i64 - stats.bytes_deallocated as i64;
        assert_eq!(kept, 0, "{name}: {kept} bytes kept over {LOOKUPS} lookups");
        if let Some(grown) = grown {
            eprintln!("{name}: resident memory grew {grown} kB over {LOOKUPS} lookups");
            assert!(grown < 300, "{name}: grew {grown} kB");
        }
    }
}
