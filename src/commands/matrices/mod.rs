//! `humanvib matrices NAME --format json|csv|matlab|npy [--out FILE]`: a model's matrices
//! for other programs; with `--state-space`, its state-space form A, B, C, D
//! ([`state_space`]).
//!
//! Every format holds M, K, C and the support couplings Mu, Ku, Cu (`LinearSystem`'s
//! `mass`, `stiffness`, `damping`, `support_mass`, `support_stiffness`,
//! `support_damping`), and the support-support blocks Muu, Kuu, Cuu (`support_mass_uu`,
//! ...: the supports' own inertia, e.g. a mass riding rigidly on the seat) in SI units, with the coordinate names (rows) and the support
//! variable names (`seat.x`, `seat.z`, ...: the support matrices' columns). Everything is
//! built in memory first, so nothing is written when the model or the options are wrong.

mod args;
mod json;
mod state_space;

pub use args::MatricesArgs;

use std::fmt::Write as _;
use std::io::Write;
use std::path::{Path, PathBuf};

use humanvib::snapshot::MatrixFamily;
use humanvib::{CoordinateKind, LinearSystem};
use nalgebra::DMatrix;

use crate::error::CliError;
use crate::json::support_variables;
use crate::lookup::lookup;
use crate::output::{emit, exact, json_text, write_files};
use args::MatrixFormat;
use json::MatricesJson;

/// One exported matrix: file stem, JSON key and CSV name; MATLAB variable; what it is; its
/// row and column names and the unit of each entry.
struct Block<'a> {
    key: &'static str,
    matlab: &'static str,
    what: &'static str,
    matrix: &'a DMatrix<f64>,
    rows: &'a [String],
    columns: &'a [String],
    /// The unit of entry `(r, c)` at `r * columns + c`.
    units: Vec<String>,
}

/// The units of an `rows x columns` block of `family`, row-major.
fn family_units(
    family: MatrixFamily,
    rows: &[CoordinateKind],
    columns: &[CoordinateKind],
) -> Vec<String> {
    rows.iter()
        .flat_map(|&r| columns.iter().map(move |&c| family.unit(r, c).to_string()))
        .collect()
}

/// Exports the matrices of the model, or with `--state-space` its state-space form.
pub fn run(args: &MatricesArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let model = lookup(&args.model.name)?;
    let model: &dyn humanvib::Model = &*model;
    if args.state_space {
        return state_space::run(args, model, out);
    }
    if !args.input.is_empty() || !args.output.is_empty() {
        return Err(CliError::Usage(
            "--input and --output choose the inputs and outputs of --state-space; add \
             --state-space"
                .into(),
        ));
    }
    let system = model.linear_system();
    let info = &system.info;
    let coordinates: Vec<String> = info.coordinates.iter().map(|c| c.to_string()).collect();
    let variables = support_variables(info);
    let blocks = blocks(&system, &coordinates, &variables);
    let kinds = &info.kinds;
    let units: Vec<String> = kinds.iter().map(|k| k.unit().to_string()).collect();
    let path = args.out.as_deref();
    match args.format {
        MatrixFormat::Json => emit(out, path, json_text(&MatricesJson::new(&system)).as_bytes()),
        MatrixFormat::Csv => emit(out, path, csv(&blocks).as_bytes()),
        MatrixFormat::Matlab => {
            let mut text = matlab_preamble(
                &info.name,
                "matrices",
                &[
                    "Rows are the coordinates; the columns of Mu, Ku, Cu are the support variables.",
                    "Equations of motion: M q'' + C q' + K q = -(Mu u'' + Cu u' + Ku u).",
                ],
            );
            let names = [
                ("coordinates", &coordinates),
                ("coordinate_units", &units),
                ("support_variables", &variables),
            ];
            matlab_body(&mut text, &names, &blocks);
            text.push_str("[V, D] = eig(K, M);\n");
            text.push_str("f = sqrt(diag(D)) / (2*pi);\n");
            text.push_str("disp('Natural frequencies (Hz):');\n");
            text.push_str("fprintf('%.6f\\n', f);\n");
            emit(out, path, text.as_bytes())
        }
        MatrixFormat::Npy => {
            let names = [
                ("coordinates", &coordinates),
                ("support_variables", &variables),
            ];
            write_npy(path, &blocks, &names)
        }
    }
}

/// M, K, C, the support couplings and the supports' own blocks, with their names and the
/// units of their entries.
fn blocks<'a>(
    system: &'a LinearSystem,
    coordinates: &'a [String],
    variables: &'a [String],
) -> [Block<'a>; 9] {
    let kinds = &system.info.kinds[..];
    let lengths = vec![CoordinateKind::Length; variables.len()];
    let block = |key, matlab, what, matrix, family: MatrixFamily, uu: bool, support: bool| {
        let (rows, row_kinds) = if uu {
            (&variables, &lengths[..])
        } else {
            (&coordinates, kinds)
        };
        let (columns, column_kinds) = if support {
            (&variables, &lengths[..])
        } else {
            (&coordinates, kinds)
        };
        Block {
            key,
            matlab,
            what,
            matrix,
            rows,
            columns,
            units: family_units(family, row_kinds, column_kinds),
        }
    };
    use MatrixFamily::{Damping, Mass, Stiffness};
    [
        block(
            "mass",
            "M",
            "mass matrix (kg, kg*m, kg*m^2)",
            &system.mass,
            Mass,
            false,
            false,
        ),
        block(
            "stiffness",
            "K",
            "stiffness matrix (N/m, N/rad, N*m/rad)",
            &system.stiffness,
            Stiffness,
            false,
            false,
        ),
        block(
            "damping",
            "C",
            "damping matrix, the model's own dampers (N*s/m, N*s/rad, N*m*s/rad)",
            &system.damping,
            Damping,
            false,
            false,
        ),
        block(
            "support_mass",
            "Mu",
            "support-acceleration coupling",
            &system.support_mass,
            Mass,
            false,
            true,
        ),
        block(
            "support_stiffness",
            "Ku",
            "support-displacement coupling",
            &system.support_stiffness,
            Stiffness,
            false,
            true,
        ),
        block(
            "support_damping",
            "Cu",
            "support-velocity coupling",
            &system.support_damping,
            Damping,
            false,
            true,
        ),
        block(
            "support_mass_uu",
            "Muu",
            "inertia moving rigidly with the supports (support variables x support variables)",
            &system.support_mass_uu,
            Mass,
            true,
            true,
        ),
        block(
            "support_stiffness_uu",
            "Kuu",
            "support-support stiffness",
            &system.support_stiffness_uu,
            Stiffness,
            true,
            true,
        ),
        block(
            "support_damping_uu",
            "Cuu",
            "support-support damping",
            &system.support_damping_uu,
            Damping,
            true,
            true,
        ),
    ]
}

/// Writes every block as `KEY.npy` (lower case) and every list of names as `NAME.txt` into the
/// directory `path` (required).
fn write_npy(
    path: Option<&Path>,
    blocks: &[Block],
    names: &[(&str, &Vec<String>)],
) -> Result<(), CliError> {
    let dir = path.ok_or_else(|| {
        CliError::Usage(
            "--format npy writes one .npy file per matrix: give the directory with --out DIR"
                .into(),
        )
    })?;
    let mut files: Vec<(String, Vec<u8>)> = blocks
        .iter()
        .map(|b| (format!("{}.npy", b.key.to_lowercase()), npy(b.matrix)))
        .collect();
    for (name, list) in names {
        files.push((format!("{name}.txt"), lines(list).into_bytes()));
    }
    write_directory(dir, &files)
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

/// One tidy long table of every block: the header `matrix,row,column,value,unit`, then one
/// line per entry (row-major within a block, blocks in order), numbers exact. Names never
/// hold a comma (they are identifiers, `seat.z`, `z'`, `a[seat.z]`), so no field is quoted.
fn csv(blocks: &[Block]) -> String {
    let mut s = String::from("matrix,row,column,value,unit\n");
    for b in blocks {
        for (r, row) in b.rows.iter().enumerate() {
            for (c, column) in b.columns.iter().enumerate() {
                let value = exact(b.matrix[(r, c)]);
                let unit = &b.units[r * b.columns.len() + c];
                let _ = writeln!(s, "{},{row},{column},{value},{unit}", b.key);
            }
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

/// The script's first comment lines: who wrote it, then `notes`.
fn matlab_preamble(model: &str, what: &str, notes: &[&str]) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "% The {what} of the humanvib model {model} (SI units), written by `humanvib matrices`."
    );
    for note in notes {
        let _ = writeln!(s, "% {note}");
    }
    let _ = writeln!(s, "model = {};", quoted(model));
    s
}

/// Appends the lists of names as cell arrays, then each block as a matrix literal with 17
/// significant digits.
fn matlab_body(s: &mut String, names: &[(&str, &Vec<String>)], blocks: &[Block]) {
    for (name, list) in names {
        let _ = writeln!(s, "{name} = {};", cell(list));
    }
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
