//! Declares the `target_os = "qnx"` that `inventory` (behind pyo3's `multiple-pymethods`)
//! tests in the code its macro expands into this crate, so that the check of `cfg` names
//! does not warn about it.

fn main() {
    println!("cargo::rustc-check-cfg=cfg(target_os, values(\"qnx\"))");
}
