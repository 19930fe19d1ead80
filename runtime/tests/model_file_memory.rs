//! Loading a model file again and again keeps nothing: a model owns its names and frees them
//! with itself, and the parser's record of the text is forgotten once the positions are
//! read, so a loop of loads (a Monte Carlo study, a notebook) runs in the memory of one
//! load. Two measures, each after a warm-up of 1,000 loads: the bytes the allocator handed
//! out and took back over 100,000 loads of a text and of a file on disk, which must balance
//! to the byte; and the resident memory the system reports, which must grow by less than
//! 1 MB, 10 bytes a load, where a small model's names alone come to about 1 KB a load (and
//! its text to half as much again). About 15 s each on a quiet machine. Alone in its test
//! binary, and one test, since the counts are the whole program's.

use std::alloc::System;
use std::path::Path;

use humanvib::Model;
use humanvib::model_file::{FileModel, LoadError, from_path, from_str};
use stats_alloc::{INSTRUMENTED_SYSTEM, Region, StatsAlloc};

#[global_allocator]
static GLOBAL: &StatsAlloc<System> = &INSTRUMENTED_SYSTEM;

/// A mass on a spring and a damper (one name of each kind), as the tests' data file has it.
const BOUNCER: &str = include_str!("data/one-oscillator.hvm");

const WARM_UP: usize = 1_000;
const LOADS: usize = 100_000;
/// 1 MB: 10 bytes a load over 100,000 loads, where a small model's names are about 1 KB.
const RSS_BOUND_KB: u64 = 1024;

/// The resident memory of this process, kB (`VmRSS` in `/proc/self/status`), where the
/// system reports it.
fn resident_kb() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmRSS:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

/// `load` run `LOADS` times after `WARM_UP` times, each model checked and dropped: the net
/// bytes allocated over the `LOADS` (allocated minus freed) and the growth of the resident
/// memory, kB.
fn loaded_again(load: &dyn Fn() -> Result<Vec<FileModel>, LoadError>) -> (isize, Option<i64>) {
    let once = || {
        let models = load().unwrap();
        assert_eq!(models[0].info().name, "oscillator");
    };
    (0..WARM_UP).for_each(|_| once());
    let before = resident_kb();
    let region = Region::new(GLOBAL);
    (0..LOADS).for_each(|_| once());
    let stats = region.change();
    let after = resident_kb();
    // A reallocation counts its growth as allocated and its shrinking as freed.
    let net = stats.bytes_allocated as isize - stats.bytes_deallocated as isize;
    assert!(stats.allocations >= LOADS, "{stats:?}");
    let grown = before.zip(after).map(|(b, a)| a as i64 - b as i64);
    (net, grown)
}

#[test]
fn ten_thousand_loads_of_a_text_and_of_a_file_keep_no_memory() {
    let dir = tempfile_dir();
    let path = dir.join("bouncer.hvm");
    std::fs::write(&path, BOUNCER).unwrap();
    for (what, load) in [
        (
            "text",
            &(|| from_str(BOUNCER, "bouncer.hvm"))
                as &dyn Fn() -> Result<Vec<FileModel>, LoadError>,
        ),
        ("file", &|| from_path(&path)),
    ] {
        let (net, grown) = loaded_again(load);
        assert_eq!(net, 0, "{what}: {net} bytes kept over {LOADS} loads");
        if let Some(grown) = grown {
            eprintln!("{what}: resident memory grew {grown} kB over {LOADS} loads");
            assert!(grown < RSS_BOUND_KB as i64, "{what}: grew {grown} kB");
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A directory of this test's own under the system's temporary one.
fn tempfile_dir() -> std::path::PathBuf {
    let dir =
        Path::new(&std::env::temp_dir()).join(format!("humanvib-memory-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}
