//! Standard output as the process was started with it. A closed standard output must not
//! pass for success: Rust's runtime reopens a closed descriptor 1 on `/dev/null` before
//! `main` (so that nothing else gets that number), and writes there succeed. It opens it
//! read-write, where a shell's `>/dev/null` opens it write-only: that tells the two apart.

use std::io::{self, Write};

/// Whether standard output was closed when the process started.
#[cfg(unix)]
pub fn was_closed() -> bool {
    use rustix::fs::{FileType, OFlags, fcntl_getfl, fstat, stat};
    use std::os::fd::AsFd;
    let out = io::stdout();
    let fd = out.as_fd();
    let (Ok(flags), Ok(st), Ok(null)) = (fcntl_getfl(fd), fstat(fd), stat("/dev/null")) else {
        return false;
    };
    FileType::from_raw_mode(st.st_mode) == FileType::CharacterDevice
        && st.st_rdev == null.st_rdev
        && flags & OFlags::RWMODE == OFlags::RDWR
}

/// Whether standard output was closed when the process started (not told apart here).
#[cfg(not(unix))]
pub fn was_closed() -> bool {
    false
}

/// Standard output that was closed: every write fails, as it would have.
pub struct Closed;

impl Write for Closed {
    fn write(&mut self, _: &[u8]) -> io::Result<usize> {
        Err(io::Error::other("standard output is closed"))
    }
    fn flush(&mut self) -> io::Result<()> {
        Ok(())
    }
}
