//! Values given on the command line: finite numbers, frequencies, weighting symbols, and the
//! values of `--sine` with their units (`5Hz`, `1m/s^2`, `30deg`), each checked for what it
//! measures.
//!
//! Inside, everything is SI: a value with a unit is converted here, at the edge, and a
//! value whose unit measures something else than the option wants is refused naming both.

use humanvib::iso2631::Weighting;
use humanvib::response::Sine;

/// Parses a finite number.
pub fn parse_finite(text: &str) -> Result<f64, String> {
    let x: f64 = text
        .trim()
        .parse()
        .map_err(|_| format!("`{text}` is not a number"))?;
    if x.is_finite() {
        Ok(x)
    } else {
        Err(format!("`{text}` is not finite"))
    }
}

/// Parses a frequency that must be above 0 Hz (a point of `--at`).
pub fn parse_positive_frequency(text: &str) -> Result<f64, String> {
    let f = parse_finite(text)?;
    if f > 0.0 {
        Ok(f)
    } else {
        Err(format!("frequencies must be positive, not {f} Hz"))
    }
}

/// Parses an end of a frequency range (`--from`, `--to`): not negative (0 Hz is the start
/// of a linear grid; a logarithmic one refuses it with its own message).
pub fn parse_frequency_bound(text: &str) -> Result<f64, String> {
    let f = parse_finite(text)?;
    if f >= 0.0 {
        Ok(f)
    } else {
        Err(format!("frequencies must be positive, not {f} Hz"))
    }
}

/// Parses a frequency of `weighting --at`: 0 Hz or above (a weighting is defined at 0 Hz).
pub fn parse_weighting_frequency(text: &str) -> Result<f64, String> {
    let f = parse_finite(text)?;
    if f >= 0.0 {
        Ok(f)
    } else {
        Err(format!(
            "frequencies must be positive (or 0 Hz), not {f} Hz"
        ))
    }
}

/// Parses a weighting symbol (`Wk`, `wk` or `k`).
pub fn parse_weighting(text: &str) -> Result<Weighting, String> {
    text.parse::<Weighting>()
        .map_err(|_| "expected one of Wk, Wd, Wc, We, Wj, Wf".to_string())
}

/// What a value given with a unit measures.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Measure {
    Frequency,
    Acceleration,
    Angle,
    Displacement,
    Velocity,
    Time,
}

impl Measure {
    /// Its name in a message.
    fn name(self) -> &'static str {
        match self {
            Measure::Frequency => "a frequency",
            Measure::Acceleration => "an acceleration",
            Measure::Angle => "an angle",
            Measure::Displacement => "a displacement",
            Measure::Velocity => "a velocity",
            Measure::Time => "a time",
        }
    }
}

/// The units a command-line value may carry: symbol, what it measures, and the factor to
/// the option's unit (Hz, m/s^2, degrees; SI for the others, which are only recognized to
/// be refused by name).
const UNITS: &[(&str, Measure, f64)] = &[
    ("Hz", Measure::Frequency, 1.0),
    ("m/s^2", Measure::Acceleration, 1.0),
    ("m/s2", Measure::Acceleration, 1.0),
    ("m/s²", Measure::Acceleration, 1.0),
    ("deg", Measure::Angle, 1.0),
    ("rad", Measure::Angle, 180.0 / std::f64::consts::PI),
    ("m", Measure::Displacement, 1.0),
    ("cm", Measure::Displacement, 1e-2),
    ("mm", Measure::Displacement, 1e-3),
    ("m/s", Measure::Velocity, 1.0),
    ("mm/s", Measure::Velocity, 1e-3),
    ("s", Measure::Time, 1.0),
    ("ms", Measure::Time, 1e-3),
];

/// A number as given, with what its unit says it measures (`None` for a plain number) in
/// the option's unit.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Value {
    value: f64,
    measure: Option<Measure>,
}

/// The length of the number at the start of `text`: a sign, digits and a point, an
/// exponent only when digits follow its `e`.
fn number_length(text: &str) -> usize {
    let b = text.as_bytes();
    let mut i = 0;
    if i < b.len() && (b[i] == b'-' || b[i] == b'+') {
        i += 1;
    }
    while i < b.len() && (b[i].is_ascii_digit() || b[i] == b'.') {
        i += 1;
    }
    if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
        let mut j = i + 1;
        if j < b.len() && (b[j] == b'-' || b[j] == b'+') {
            j += 1;
        }
        if j < b.len() && b[j].is_ascii_digit() {
            while j < b.len() && b[j].is_ascii_digit() {
                j += 1;
            }
            i = j;
        }
    }
    i
}

/// Parses `NUMBER[UNIT]` (a space before the unit allowed): `5`, `5Hz`, `1 m/s^2`.
fn value(text: &str) -> Result<Value, String> {
    let text = text.trim();
    let split = number_length(text);
    let (number, unit) = text.split_at(split);
    let unit = unit.trim();
    if unit.is_empty() {
        return Ok(Value {
            value: parse_finite(number)?,
            measure: None,
        });
    }
    let Some(&(_, measure, factor)) = UNITS.iter().find(|(symbol, _, _)| *symbol == unit) else {
        if number.is_empty() {
            return Err(format!("`{text}` is not a number"));
        }
        return Err(format!(
            "`{text}`: unknown unit `{unit}` (the units here are Hz for the frequency, m/s^2 \
             for the amplitude, deg or rad for the phase)"
        ));
    };
    let number = parse_finite(number).map_err(|_| format!("`{text}` is not a number"))?;
    Ok(Value {
        value: number * factor,
        measure: Some(measure),
    })
}

/// Which value `--sine` takes first when both are plain numbers: `time` takes the
/// frequency first (`F,A`), `simulate` the amplitude (`AMP,FREQ`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum SineOrder {
    /// `F,A[,PHASE]`.
    FrequencyFirst,
    /// `AMP,FREQ[,PHASE]`.
    AmplitudeFirst,
}

/// Parses a `--sine` of support acceleration: a frequency and an amplitude, in either order
/// when they carry units (`5Hz,1m/s^2` or `1m/s^2,5Hz`; a plain number beside a value with
/// a unit is the other one), in `order` when both are plain numbers (Hz and m/s^2), then
/// optionally a phase (degrees, or with `deg` or `rad`). The frequency must be above 0 Hz;
/// an amplitude in a unit of displacement or velocity is refused (the sine is an
/// acceleration).
fn parse_sine(text: &str, order: SineOrder) -> Result<Sine, String> {
    let expected = match order {
        SineOrder::FrequencyFirst => "F,A (frequency in Hz, amplitude in m/s^2)",
        SineOrder::AmplitudeFirst => "AMP,FREQ (amplitude in m/s^2, frequency in Hz)",
    };
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    if !(2..=3).contains(&parts.len()) {
        return Err(format!(
            "expected {expected}, optionally a phase in degrees third; with units in either \
             order, e.g. `5Hz,1m/s^2`"
        ));
    }
    let (a, b) = (value(parts[0])?, value(parts[1])?);
    for (given, v) in [(parts[0], a), (parts[1], b)] {
        if let Some(m) = v.measure
            && !matches!(m, Measure::Frequency | Measure::Acceleration)
        {
            return Err(format!(
                "`{given}` is {}, but the sine is the support's acceleration: its amplitude in \
                 m/s^2, its frequency in Hz (a displacement amplitude X at f Hz is an \
                 acceleration amplitude (2 pi f)^2 X)",
                m.name()
            ));
        }
    }
    let (frequency, amplitude) = match (a.measure, b.measure) {
        (Some(x), Some(y)) if x == y => {
            return Err(format!(
                "`{}` and `{}` are both {}: the sine needs a frequency (Hz) and an amplitude \
                 (m/s^2)",
                parts[0],
                parts[1],
                x.name()
            ));
        }
        (Some(Measure::Frequency), _) | (_, Some(Measure::Acceleration)) => (a.value, b.value),
        (Some(_), _) | (_, Some(_)) => (b.value, a.value),
        (None, None) => match order {
            SineOrder::FrequencyFirst => (a.value, b.value),
            SineOrder::AmplitudeFirst => (b.value, a.value),
        },
    };
    if frequency <= 0.0 {
        return Err(format!("the frequency must be > 0 Hz, not {frequency} Hz"));
    }
    let phase_deg = match parts.get(2) {
        None => 0.0,
        Some(p) => {
            let v = value(p)?;
            match v.measure {
                None | Some(Measure::Angle) => v.value,
                Some(m) => {
                    return Err(format!(
                        "`{p}` is {}, but the third value of --sine is the phase (degrees, or \
                         with `deg` or `rad`)",
                        m.name()
                    ));
                }
            }
        }
    };
    Ok(Sine {
        frequency_hz: frequency,
        amplitude,
        phase_deg,
    })
}

/// Parses `--sine` of `time`: plain numbers frequency first (`F,A[,PHASE]`).
pub fn parse_sine_frequency_first(text: &str) -> Result<Sine, String> {
    parse_sine(text, SineOrder::FrequencyFirst)
}

/// Parses `--sine` of `simulate`: plain numbers amplitude first (`AMP,FREQ[,PHASE]`).
pub fn parse_sine_amplitude_first(text: &str) -> Result<Sine, String> {
    parse_sine(text, SineOrder::AmplitudeFirst)
}

/// `sine F Hz, amplitude A m/s^2, phase P deg`: a sine of support acceleration in a
/// heading.
pub fn sine_words(frequency_hz: f64, amplitude_m_s2: f64, phase_deg: f64) -> String {
    format!("sine {frequency_hz} Hz, amplitude {amplitude_m_s2} m/s^2, phase {phase_deg} deg")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sine(text: &str, order: SineOrder) -> (f64, f64, f64) {
        let s = parse_sine(text, order).unwrap();
        (s.frequency_hz, s.amplitude, s.phase_deg)
    }

    #[test]
    fn plain_numbers_keep_each_commands_order() {
        assert_eq!(sine("4,1", SineOrder::FrequencyFirst), (4.0, 1.0, 0.0));
        assert_eq!(sine("1,4", SineOrder::AmplitudeFirst), (4.0, 1.0, 0.0));
        assert_eq!(sine("4,1,30", SineOrder::FrequencyFirst), (4.0, 1.0, 30.0));
    }

    #[test]
    fn units_decide_the_order() {
        for order in [SineOrder::FrequencyFirst, SineOrder::AmplitudeFirst] {
            assert_eq!(sine("5Hz,2m/s^2", order), (5.0, 2.0, 0.0));
            assert_eq!(sine("2 m/s^2, 5 Hz", order), (5.0, 2.0, 0.0));
            assert_eq!(sine("2,5Hz", order), (5.0, 2.0, 0.0));
            assert_eq!(sine("5Hz,-2", order), (5.0, -2.0, 0.0));
            assert_eq!(sine("2m/s2,5", order), (5.0, 2.0, 0.0));
            let (_, _, phase) = sine("5Hz,2m/s^2,1.5rad", order);
            assert!((phase - 1.5 * 180.0 / std::f64::consts::PI).abs() < 1e-12);
        }
    }

    #[test]
    fn wrong_measures_are_refused_by_name() {
        let e = parse_sine("5Hz,2mm", SineOrder::FrequencyFirst).unwrap_err();
        assert!(e.contains("`2mm` is a displacement"), "{e}");
        assert!(e.contains("m/s^2"), "{e}");
        let e = parse_sine("0.1m/s,5Hz", SineOrder::AmplitudeFirst).unwrap_err();
        assert!(e.contains("`0.1m/s` is a velocity"), "{e}");
        let e = parse_sine("5Hz,6Hz", SineOrder::FrequencyFirst).unwrap_err();
        assert!(e.contains("both a frequency"), "{e}");
        let e = parse_sine("5Hz,1m/s^2,3Hz", SineOrder::FrequencyFirst).unwrap_err();
        assert!(e.contains("the phase"), "{e}");
        let e = parse_sine("5furlong,1", SineOrder::FrequencyFirst).unwrap_err();
        assert!(e.contains("unknown unit `furlong`"), "{e}");
        let e = parse_sine("-5Hz,1", SineOrder::FrequencyFirst).unwrap_err();
        assert!(e.contains("> 0 Hz"), "{e}");
        assert!(parse_sine("5", SineOrder::FrequencyFirst).is_err());
        assert!(parse_sine("x,1", SineOrder::FrequencyFirst).is_err());
    }

    #[test]
    fn numbers_end_where_the_unit_starts() {
        assert_eq!(number_length("1e-3m/s^2"), 4);
        assert_eq!(number_length("5e"), 1);
        assert_eq!(number_length("-2.5Hz"), 4);
    }

    #[test]
    fn frequencies_are_positive() {
        assert_eq!(
            parse_positive_frequency("-1").unwrap_err(),
            "frequencies must be positive, not -1 Hz"
        );
        assert!(parse_positive_frequency("0").is_err());
        assert_eq!(parse_frequency_bound("0"), Ok(0.0));
        assert!(parse_frequency_bound("-0.5").is_err());
        assert!(parse_weighting_frequency("-0.5").is_err());
        assert_eq!(parse_weighting_frequency("0"), Ok(0.0));
    }
}
