//! `humanvib matrices NAME --state-space --input SUPPORT[,...] [--output OUTPUT,...]`: the
//! state-space form `x' = A x + B w`, `y = C x + D w` of [`humanvib::state_space`], in the
//! formats of the matrices. Inputs are support accelerations along `--axis` (each support
//! one input, `a+b` one input of supports moving together); outputs are the model's
//! outputs' accelerations.

use std::io::Write;

use humanvib::response::{DampedSystem, Excitation};
use humanvib::state_space::{StateInput, StateOutput, StateSpace};
use humanvib::{CoordinateKind, LinearSystem, Model};
use nalgebra::DMatrix;
use serde::Serialize;

use super::args::{MatricesArgs, MatrixFormat};
use super::{Block, csv, matlab_body, matlab_preamble, write_npy};
use crate::error::{CliError, response_error};
use crate::json::row_major;
use crate::output::{emit, json_text};

/// The JSON of `matrices --state-space --format json`.
#[derive(Debug, Serialize)]
struct StateSpaceJson<'a> {
    model: String,
    damping: &'a str,
    states: &'a [String],
    state_units: &'a [String],
    inputs: &'a [String],
    input_units: &'a [String],
    outputs: &'a [String],
    output_units: &'a [String],
    a: Vec<Vec<f64>>,
    b: Vec<Vec<f64>>,
    c: Vec<Vec<f64>>,
    d: Vec<Vec<f64>>,
}

/// The units of the states, of their rates, of the inputs and of the outputs.
struct Units {
    states: Vec<Dim>,
    rates: Vec<Dim>,
    inputs: Vec<Dim>,
    outputs: Vec<Dim>,
}

/// Exports the state-space form for `args.input` and `args.output`.
pub fn run(args: &MatricesArgs, model: &dyn Model, out: &mut dyn Write) -> Result<(), CliError> {
    let name = &*model.info().name;
    let system = model.linear_system();
    let damped =
        DampedSystem::new(&system, args.damping.damping.clone()).map_err(response_error(name))?;
    let inputs: Vec<StateInput> = args
        .input
        .iter()
        .map(|group| {
            StateInput::SupportAcceleration(Excitation::new(
                group.split('+').map(str::trim),
                args.axis.into(),
            ))
        })
        .collect();
    let output_names: Vec<&str> = if args.output.is_empty() {
        system.info.outputs.iter().map(|o| o.as_ref()).collect()
    } else {
        args.output.iter().map(String::as_str).collect()
    };
    let outputs: Vec<StateOutput> = output_names
        .iter()
        .map(|o| StateOutput::Acceleration((*o).into()))
        .collect();
    let ss = StateSpace::new(&damped, &inputs, &outputs).map_err(response_error(name))?;
    let units = units(&system, &ss);
    let blocks = blocks(&ss, &units);
    let (state_units, input_units, output_units) = (
        texts(&units.states),
        texts(&units.inputs),
        texts(&units.outputs),
    );
    let path = args.out.as_deref();
    match args.format {
        MatrixFormat::Json => {
            let json = StateSpaceJson {
                model: name.to_string(),
                damping: &args.damping.text,
                states: &ss.states,
                state_units: &state_units,
                inputs: &ss.inputs,
                input_units: &input_units,
                outputs: &ss.outputs,
                output_units: &output_units,
                a: row_major(&ss.a),
                b: row_major(&ss.b),
                c: row_major(&ss.c),
                d: row_major(&ss.d),
            };
            emit(out, path, json_text(&json).as_bytes())
        }
        MatrixFormat::Csv => emit(out, path, csv(&blocks).as_bytes()),
        MatrixFormat::Matlab => {
            let mut text = matlab_preamble(
                name,
                "state-space form",
                &[
                    "x' = A x + B w, y = C x + D w; states x = [q; q'; u; u'], inputs w the \
                     support accelerations, outputs y the outputs' accelerations.",
                ],
            );
            let names = [
                ("states", &ss.states),
                ("state_units", &state_units),
                ("inputs", &ss.inputs),
                ("outputs", &ss.outputs),
            ];
            matlab_body(&mut text, &names, &blocks);
            emit(out, path, text.as_bytes())
        }
        MatrixFormat::Npy => {
            let names = [
                ("states", &ss.states),
                ("inputs", &ss.inputs),
                ("outputs", &ss.outputs),
            ];
            write_npy(path, &blocks, &names)
        }
    }
}

/// A, B, C and D with their row and column names and the unit of each entry: the unit of
/// the row's quantity (a state's rate, an output) per the column's (a state, an input).
fn blocks<'a>(ss: &'a StateSpace, units: &Units) -> [Block<'a>; 4] {
    let block = |key, what, matrix, rows, columns, row_units: &[Dim], column_units: &[Dim]| Block {
        key,
        matlab: key,
        what,
        matrix,
        rows,
        columns,
        units: row_units
            .iter()
            .flat_map(|r| column_units.iter().map(move |c| r.per(*c).to_string()))
            .collect(),
    };
    [
        block(
            "A",
            "state matrix",
            &ss.a,
            &ss.states,
            &ss.states,
            &units.rates,
            &units.states,
        ),
        block(
            "B",
            "input matrix",
            &ss.b,
            &ss.states,
            &ss.inputs,
            &units.rates,
            &units.inputs,
        ),
        block(
            "C",
            "output matrix",
            &ss.c,
            &ss.outputs,
            &ss.states,
            &units.outputs,
            &units.states,
        ),
        block(
            "D",
            "feedthrough matrix",
            &ss.d,
            &ss.outputs,
            &ss.inputs,
            &units.outputs,
            &units.inputs,
        ),
    ]
}

/// A unit as powers of m, rad and s.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Dim {
    m: i32,
    rad: i32,
    s: i32,
}

impl Dim {
    /// A length (`Length`) or angle, differentiated `rates` times in time.
    fn of(kind: CoordinateKind, rates: i32) -> Dim {
        let angle = kind == CoordinateKind::Angle;
        Dim {
            m: i32::from(!angle),
            rad: i32::from(angle),
            s: -rates,
        }
    }

    /// Its rate: one more power of 1/s.
    fn rate(self) -> Dim {
        Dim {
            s: self.s - 1,
            ..self
        }
    }

    /// `self` per `other`.
    fn per(self, other: Dim) -> Dim {
        Dim {
            m: self.m - other.m,
            rad: self.rad - other.rad,
            s: self.s - other.s,
        }
    }
}

impl std::fmt::Display for Dim {
    /// `m/s^2`, `rad/(m*s)`, `1/s`, `s`, `1`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let power = |name: &str, e: i32| match e.abs() {
            1 => name.to_string(),
            e => format!("{name}^{e}"),
        };
        let (mut up, mut down) = (Vec::new(), Vec::new());
        for (name, e) in [("m", self.m), ("rad", self.rad), ("s", self.s)] {
            match e.signum() {
                1 => up.push(power(name, e)),
                -1 => down.push(power(name, e)),
                _ => {}
            }
        }
        let up = if up.is_empty() {
            "1".to_string()
        } else {
            up.join("*")
        };
        match down.len() {
            0 => write!(f, "{up}"),
            1 => write!(f, "{up}/{}", down[0]),
            _ => write!(f, "{up}/({})", down.join("*")),
        }
    }
}

/// The units of the states `[q; q'; u; u']`, of the inputs (support accelerations) and of
/// the outputs' accelerations.
fn units(system: &LinearSystem, ss: &StateSpace) -> Units {
    let n = system.dof();
    let m = (ss.states.len() - 2 * n) / 2;
    let kinds = &system.info.kinds;
    let length = CoordinateKind::Length;
    let states: Vec<Dim> = (kinds.iter().map(|&k| Dim::of(k, 0)))
        .chain(kinds.iter().map(|&k| Dim::of(k, 1)))
        .chain(std::iter::repeat_n(Dim::of(length, 0), m))
        .chain(std::iter::repeat_n(Dim::of(length, 1), m))
        .collect();
    let outputs = ss
        .outputs
        .iter()
        .map(|o| {
            let name = o.trim_start_matches("acc[").trim_end_matches(']');
            let angle = system
                .output(name)
                .is_some_and(|i| output_is_angle(system, i));
            let kind = if angle { CoordinateKind::Angle } else { length };
            Dim::of(kind, 2)
        })
        .collect();
    Units {
        rates: states.iter().map(|d| d.rate()).collect(),
        states,
        inputs: vec![Dim::of(length, 2); ss.inputs.len()],
        outputs,
    }
}

/// Each unit's text.
fn texts(units: &[Dim]) -> Vec<String> {
    units.iter().map(Dim::to_string).collect()
}

/// Whether output `o` is an angle: the model does not say, so it is read from its gradient,
/// an angle when it moves with angle coordinates only and with no support (whose variables
/// are lengths).
fn output_is_angle(system: &LinearSystem, o: usize) -> bool {
    let moves = |m: &DMatrix<f64>, j: usize| m[(o, j)] != 0.0;
    let on_supports =
        (0..system.output_supports.ncols()).any(|j| moves(&system.output_supports, j));
    let kinds = &system.info.kinds;
    let on_angles = (0..kinds.len()).any(|j| moves(&system.output_coordinates, j));
    !on_supports
        && on_angles
        && (0..kinds.len())
            .all(|j| !moves(&system.output_coordinates, j) || kinds[j] == CoordinateKind::Angle)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn units_divide_and_print() {
        let length = |r| Dim::of(CoordinateKind::Length, r);
        let angle = |r| Dim::of(CoordinateKind::Angle, r);
        assert_eq!(length(2).to_string(), "m/s^2");
        assert_eq!(length(1).rate(), length(2));
        assert_eq!(length(1).per(length(0)).to_string(), "1/s");
        assert_eq!(length(2).per(length(2)).to_string(), "1");
        assert_eq!(length(1).per(length(2)).to_string(), "s");
        assert_eq!(angle(2).per(length(0)).to_string(), "rad/(m*s^2)");
        assert_eq!(angle(0).to_string(), "rad");
    }
}
