//! `humanvib matrices NAME --format json|csv|matlab|npy [--out FILE]`: a model's matrices
//! for other programs.
//!
//! Every format holds M, K, C and the support couplings Mu, Ku, Cu (`LinearSystem`'s
//! `mass`, `stiffness`, `damping`, `support_mass`, `support_stiffness`,
//! `support_damping`), and the support-support blocks Muu, Kuu, Cuu (`support_mass_uu`,
//! ...: the supports' own inertia, e.g. a mass riding rigidly on the seat) in SI units, with the coordinate names (rows) and the support
//! variable names (`seat.x`, `seat.z`, ...: the support matrices' columns). Everything is
//! built in memory first, so nothing is written when the model or the options are wrong.

use std::fmt::Write as _;
use std::io::Write;
use std::path::{Path, PathBuf};

use nalgebra::DMatrix;

use crate::args::{MatricesArgs, MatrixFormat};
use crate::error::CliError;
use crate::json::{MatricesJson, support_variables};
use crate::lookup::lookup;
use crate::output::{emit, exact, json_text, write_files};

/// One exported matrix: file stem and JSON key, MATLAB variable, what it is.
struct Block<'a> {
    key: &'static str,
    matlab: &'static str,
    what: &'static str,
    matrix: &'a DMatrix<f64>,
}

/// Exports the matrices of the model.
pub fn run(args: &MatricesArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let model = lookup(&args.name)?;
    let system = model.linear_system();
    let info = system.info;
    let blocks = [
        Block {
            key: "mass",
            matlab: "M",
            what: "mass matrix (kg, kg*m, kg*m^2)",
            matrix: &system.mass,
        },
        Block {
            key: "stiffness",
            matlab: "K",
            what: "stiffness matrix (N/m, N/rad, N*m/rad)",
            matrix: &system.stiffness,
        },
        Block {
            key: "damping",
            matlab: "C",
            what: "damping matrix, the model's own dampers (N*s/m, N*s/rad, N*m*s/rad)",
            matrix: &system.damping,
        },
        Block {
            key: "support_mass",
            matlab: "Mu",
            what: "support-acceleration coupling",
            matrix: &system.support_mass,
        },
        Block {
            key: "support_stiffness",
            matlab: "Ku",
            what: "support-displacement coupling",
            matrix: &system.support_stiffness,
        },
        Block {
            key: "support_damping",
            matlab: "Cu",
            what: "support-velocity coupling",
            matrix: &system.support_damping,
        },
        Block {
            key: "support_mass_uu",
            matlab: "Muu",
            what: "inertia moving rigidly with the supports (support variables x support variables)",
            matrix: &system.support_mass_uu,
        },
        Block {
            key: "support_stiffness_uu",
            matlab: "Kuu",
            what: "support-support stiffness",
            matrix: &system.support_stiffness_uu,
        },
        Block {
            key: "support_damping_uu",
            matlab: "Cuu",
            what: "support-support damping",
            matrix: &system.support_damping_uu,
        },
    ];
    let coordinates: Vec<String> = info.coordinates.iter().map(|c| c.to_string()).collect();
    let variables = support_variables(&info);
    let units: Vec<&str> = info.kinds.iter().map(|k| k.unit()).collect();
    let path = args.out.as_deref();
    match args.format {
        MatrixFormat::Json => emit(out, path, json_text(&MatricesJson::new(&system)).as_bytes()),
        MatrixFormat::Csv => emit(out, path, csv(&blocks, &coordinates, &variables).as_bytes()),
        MatrixFormat::Matlab => {
            let text = matlab(info.name, &blocks, &coordinates, &units, &variables);
            emit(out, path, text.as_bytes())
        }
        MatrixFormat::Npy => {
            let dir = path.ok_or_else(|| {
                CliError::Usage(
                    "--format npy writes one .npy file per matrix: give the directory with \
                     --out DIR"
                        .into(),
                )
            })?;
            let mut files: Vec<(String, Vec<u8>)> = blocks
                .iter()
                .map(|b| (format!("{}.npy", b.key), npy(b.matrix)))
                .collect();
            files.push(("coordinates.txt".into(), lines(&coordinates).into_bytes()));
            files.push((
                "support_variables.txt".into(),
                lines(&variables).into_bytes(),
            ));
            write_directory(dir, &files)
        }
    }
}

/// One name per line.
fn lines(names: &[String]) -> String {
    names.iter().map(|n| format!("{n}\n")).collect()
}

/// Creates `dir` if missing (its parent must exist; another run creating it at the same
/// time is fine) and writes the files into it, all or none ([`write_files`]).
fn write_directory(dir: &Path, files: &[(String, Vec<u8>)]) -> Result<(), CliError> {
    match std::fs::create_dir(dir) {
        Err(e) if !(e.kind() == std::io::ErrorKind::AlreadyExists && dir.is_dir()) => {
            return Err(CliError::Write {
                path: dir.to_path_buf(),
                source: e,
            });
        }
        _ => {}
    }
    let paths: Vec<PathBuf> = files.iter().map(|(name, _)| dir.join(name)).collect();
    let files: Vec<(&Path, &[u8])> = paths
        .iter()
        .zip(files)
        .map(|(p, (_, bytes))| (p.as_path(), bytes.as_slice()))
        .collect();
    Ok(write_files(&files)?)
}

/// The labelled CSV blocks: `# key (R x C): what`, `row,COL...`, then the rows.
fn csv(blocks: &[Block], coordinates: &[String], variables: &[String]) -> String {
    let mut s = String::new();
    for (i, b) in blocks.iter().enumerate() {
        if i > 0 {
            s.push('\n');
        }
        let columns = if b.key.starts_with("support") {
            variables
        } else {
            coordinates
        };
        let _ = writeln!(
            s,
            "# {} ({} x {}): {}",
            b.key,
            b.matrix.nrows(),
            b.matrix.ncols(),
            b.what
        );
        let _ = writeln!(s, "row,{}", columns.join(","));
        let rows = if b.key.ends_with("_uu") {
            variables
        } else {
            coordinates
        };
        for (r, name) in rows.iter().enumerate() {
            s.push_str(name);
            for c in 0..b.matrix.ncols() {
                s.push(',');
                s.push_str(&exact(b.matrix[(r, c)]));
            }
            s.push('\n');
        }
    }
    s
}

/// A MATLAB/Octave string literal.
fn quoted(text: &str) -> String {
    format!("'{}'", text.replace('\'', "''"))
}

/// A cell array of strings.
fn cell(names: &[impl AsRef<str>]) -> String {
    let items: Vec<String> = names.iter().map(|n| quoted(n.as_ref())).collect();
    format!("{{{}}}", items.join(", "))
}

/// The runnable script.
fn matlab(
    model: &str,
    blocks: &[Block],
    coordinates: &[String],
    units: &[&str],
    variables: &[String],
) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "% The matrices of the humanvib model {model} (SI units), written by `humanvib matrices`."
    );
    let _ = writeln!(
        s,
        "% Rows are the coordinates; the columns of Mu, Ku, Cu are the support variables."
    );
    let _ = writeln!(
        s,
        "% Equations of motion: M q'' + C q' + K q = -(Mu u'' + Cu u' + Ku u)."
    );
    let _ = writeln!(s, "model = {};", quoted(model));
    let _ = writeln!(s, "coordinates = {};", cell(coordinates));
    let _ = writeln!(s, "coordinate_units = {};", cell(units));
    let _ = writeln!(s, "support_variables = {};", cell(variables));
    for b in blocks {
        let _ = writeln!(s, "% {}: {}", b.key, b.what);
        let (rows, cols) = b.matrix.shape();
        if rows == 0 || cols == 0 {
            let _ = writeln!(s, "{} = zeros({rows}, {cols});", b.matlab);
            continue;
        }
        let _ = writeln!(s, "{} = [", b.matlab);
        for r in 0..rows {
            let row: Vec<String> = (0..cols).map(|c| g17(b.matrix[(r, c)])).collect();
            let _ = writeln!(s, "  {}", row.join(" "));
        }
        let _ = writeln!(s, "];");
    }
    s.push_str("[V, D] = eig(K, M);\n");
    s.push_str("f = sqrt(diag(D)) / (2*pi);\n");
    s.push_str("disp('Natural frequencies (Hz):');\n");
    s.push_str("fprintf('%.6f\\n', f);\n");
    s
}

/// `x` as C's `%.17g` prints it: 17 significant digits, trailing zeros removed, exponent
/// form below 1e-4 and from 1e17 on.
pub fn g17(x: f64) -> String {
    if x.is_nan() {
        return "NaN".into();
    }
    if x.is_infinite() {
        return if x > 0.0 { "Inf" } else { "-Inf" }.into();
    }
    if x == 0.0 {
        return if x.is_sign_negative() { "-0" } else { "0" }.into();
    }
    let e = format!("{x:.16e}");
    let (mantissa, exponent) = e.split_once('e').unwrap_or((&e, "0"));
    let exponent: i32 = exponent.parse().unwrap_or(0);
    let strip = |t: &str| -> String {
        if t.contains('.') {
            t.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            t.to_string()
        }
    };
    if !(-4..17).contains(&exponent) {
        let sign = if exponent < 0 { '-' } else { '+' };
        format!("{}e{sign}{:02}", strip(mantissa), exponent.abs())
    } else {
        let decimals = (16 - exponent) as usize;
        strip(&format!("{x:.decimals$}"))
    }
}

/// The `.npy` (format 1.0) bytes of `m`: little-endian float64, C (row-major) order.
pub fn npy(m: &DMatrix<f64>) -> Vec<u8> {
    let (rows, cols) = m.shape();
    let dict = format!("{{'descr': '<f8', 'fortran_order': False, 'shape': ({rows}, {cols}), }}");
    // Magic (6), version (2), header length (2), then the dict padded with spaces and a
    // newline so that the data starts at a multiple of 64 bytes.
    let unpadded = 10 + dict.len() + 1;
    let padding = (64 - unpadded % 64) % 64;
    let header = format!("{dict}{}\n", " ".repeat(padding));
    let mut bytes = Vec::with_capacity(10 + header.len() + 8 * rows * cols);
    bytes.extend_from_slice(b"\x93NUMPY");
    bytes.extend_from_slice(&[1, 0]);
    bytes.extend_from_slice(&(header.len() as u16).to_le_bytes());
    bytes.extend_from_slice(header.as_bytes());
    for r in 0..rows {
        for c in 0..cols {
            bytes.extend_from_slice(&m[(r, c)].to_le_bytes());
        }
    }
    bytes
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn g17_is_c_printf() {
        assert_eq!(g17(209860.0), "209860");
        assert_eq!(g17(18.13), "18.129999999999999");
        assert_eq!(g17(0.1), "0.10000000000000001");
        assert_eq!(g17(-2.5e-7), "-2.4999999999999999e-07");
        assert_eq!(g17(1e20), "1e+20");
        assert_eq!(g17(0.0), "0");
        assert_eq!(g17(1e-4), "0.0001");
        for x in [1.0 / 3.0, -7.25e-300, 6.02e23, 123456.789] {
            assert_eq!(g17(x).parse::<f64>().unwrap(), x);
        }
    }

    #[test]
    fn npy_header_is_aligned() {
        let m = DMatrix::from_row_slice(2, 3, &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
        let b = npy(&m);
        let len = u16::from_le_bytes([b[8], b[9]]) as usize;
        assert_eq!((10 + len) % 64, 0);
        assert_eq!(b[10 + len - 1], b'\n');
        assert_eq!(b.len(), 10 + len + 48);
        assert_eq!(
            f64::from_le_bytes(b[10 + len + 8..10 + len + 16].try_into().unwrap()),
            2.0
        );
    }
}
