//! A model's frequency responses for the report: the transmissibility to a vertical output
//! and the apparent mass, modulus and phase, under vertical motion of its supports, computed
//! by `humanvib::response` exactly as `humanvib frf` computes them.

use humanvib::response::{
    Axis, DampedSystem, Damping, Excitation, FrequencyGrid, Input, Method, Quantity,
};
use humanvib::{LinearSystem, Model};
use plotters::style::RGBColor;

use super::plot::Curve;

/// The preferred output of the transmissibility: the head's vertical motion.
pub const OUTPUT: &str = "head_z";
/// The number of frequencies (logarithmically spaced over the plots' frequency axis).
const POINTS: usize = 500;
/// The modal damping ratio given to undamped models.
pub const ADDED_DAMPING: f64 = 0.05;
/// The curves' colours, in order.
pub const COLOURS: [RGBColor; 6] = [
    RGBColor(0x1f, 0x5f, 0xa8),
    RGBColor(0x2e, 0x8b, 0x57),
    RGBColor(0xc0, 0x39, 0x2b),
    RGBColor(0x8e, 0x44, 0xad),
    RGBColor(0xd3, 0x84, 0x00),
    RGBColor(0x55, 0x55, 0x55),
];

/// The supports that move together for the preferred curves, and what the curve is called.
const DRIVES: [(&[&str], &str); 3] = [
    (&["seat"], "seat"),
    (&["seat", "backrest"], "seat and backrest"),
    (&["floor"], "foot (floor)"),
];

/// Supports that move together, vertically, for one curve.
#[derive(Clone, Debug)]
pub struct Drive {
    /// The supports.
    pub supports: Vec<String>,
    /// What the curve is called: `seat`, `seat and backrest`, `foot (floor)` or the support.
    pub name: String,
}

/// The damping a plot is computed with, and its words for the plot's title.
pub struct PlotDamping {
    /// The damping.
    pub damping: Damping,
    /// Its words, for the title: `frf`'s damping label for a model with its own dampers.
    pub label: String,
    /// Whether it was added to an undamped model for the plot.
    pub added: bool,
}

/// A model's responses: its transmissibilities (to `output`) and apparent masses.
pub struct Responses<'a> {
    /// The output of the transmissibilities, if the model has a vertical one.
    pub output: Option<&'a str>,
    /// One transmissibility curve per drive, except those zero at every frequency.
    pub transmissibility: Vec<Curve>,
    /// The drives whose transmissibility is zero at every frequency.
    pub zero: Vec<String>,
    /// One apparent-mass curve per drive, except the seat alone beside a backrest and those
    /// zero at every frequency.
    pub apparent_mass: Vec<Curve>,
    /// The drives whose apparent mass is zero at every frequency (no vertical force).
    pub zero_mass: Vec<String>,
    /// The damping used.
    pub damping: PlotDamping,
}

/// Whether the model declares any damping.
pub fn is_damped(system: &LinearSystem) -> bool {
    system.damping.iter().any(|v| *v != 0.0) || system.support_damping.iter().any(|v| *v != 0.0)
}

/// The model's own dampers, named as `humanvib frf` names them; else a light modal damping,
/// added for the plot and said so.
pub fn plot_damping(model: &dyn Model, system: &LinearSystem) -> Result<PlotDamping, String> {
    if is_damped(system) {
        // The words of `frf --damping none` for this model.
        let label = crate::model_text::own_damping_words(model);
        Ok(PlotDamping {
            damping: Damping::Model,
            label,
            added: false,
        })
    } else {
        Ok(PlotDamping {
            damping: Damping::Modal(ADDED_DAMPING),
            label: format!(
                "{} % modal damping added (the model has no dampers)",
                ADDED_DAMPING * 100.0
            ),
            added: true,
        })
    }
}

/// The drives of a model: the seat (alone, and with the backrest) and the floor where it has
/// them, else each of its supports alone.
pub fn drives(system: &LinearSystem) -> Vec<Drive> {
    let preferred: Vec<Drive> = DRIVES
        .iter()
        .filter(|(supports, _)| supports.iter().all(|s| system.support(s).is_some()))
        .map(|(supports, name)| Drive {
            supports: supports.iter().map(|s| s.to_string()).collect(),
            name: (*name).to_string(),
        })
        .collect();
    if !preferred.is_empty() {
        return preferred;
    }
    system
        .info
        .supports
        .iter()
        .map(|s| Drive {
            supports: vec![s.to_string()],
            name: s.to_string(),
        })
        .collect()
}

/// The output of the transmissibility: `head_z`, else the first output whose name ends in
/// `_z` (a vertical position).
pub fn vertical_output(system: &LinearSystem) -> Option<&str> {
    let outputs = &system.info.outputs;
    outputs
        .iter()
        .find(|o| *o == OUTPUT)
        .or_else(|| outputs.iter().find(|o| o.ends_with("_z")))
        .map(|o| o.as_ref())
}

/// What the output is called in a curve's label: `head` for `head_z`, else its name.
pub fn output_words(output: &str) -> &str {
    if output == OUTPUT { "head" } else { output }
}

/// The model's responses over the frequencies `range` (Hz), the transmissibility to its
/// [`vertical_output`]; `Ok(None)` for a model without supports.
pub fn responses<'a>(
    model: &dyn Model,
    system: &'a LinearSystem,
    range: (f64, f64),
) -> Result<Option<Responses<'a>>, String> {
    responses_for(model, system, vertical_output(system), range)
}

/// The model's responses over the frequencies `range` (Hz), the transmissibility to
/// `output` (none without one); `Ok(None)` for a model without supports.
pub fn responses_for<'a>(
    model: &dyn Model,
    system: &LinearSystem,
    output: Option<&'a str>,
    range: (f64, f64),
) -> Result<Option<Responses<'a>>, String> {
    let drives = drives(system);
    if drives.is_empty() {
        return Ok(None);
    }
    let damping = plot_damping(model, system)?;
    let damped = DampedSystem::new(system, damping.damping.clone()).map_err(|e| e.to_string())?;
    let mut transmissibility = Vec::new();
    let mut zero = Vec::new();
    let mut apparent_mass = Vec::new();
    let mut zero_mass = Vec::new();
    for (i, drive) in drives.iter().enumerate() {
        let colour = COLOURS[i % COLOURS.len()];
        if let Some(output) = output {
            let label = format!("{} to {}", drive.name, output_words(output));
            let quantity = Quantity::Transmissibility {
                output: output.into(),
            };
            let curve = curve(&damped, drive, &quantity, label, colour, range)?;
            if curve.modulus.iter().all(|m| *m < 1e-12) {
                zero.push(curve.label);
            } else {
                transmissibility.push(curve);
            }
        }
        if holds_a_seat_part_still(drive, system) {
            continue;
        }
        let mass = curve(
            &damped,
            drive,
            &Quantity::ApparentMass,
            drive.name.clone(),
            colour,
            range,
        )?;
        if mass.modulus.iter().all(|m| *m < 1e-12) {
            zero_mass.push(mass.label);
        } else {
            apparent_mass.push(mass);
        }
    }
    Ok(Some(Responses {
        output,
        transmissibility,
        zero,
        apparent_mass,
        zero_mass,
        damping,
    }))
}

/// Whether the drive moves the seat while the backrest stays still: the force it needs is
/// then mostly the backrest springs' (a shear of the body between them), not an apparent mass
/// a seat on a vibrator measures, so that curve is left out of the apparent mass.
fn holds_a_seat_part_still(drive: &Drive, system: &LinearSystem) -> bool {
    drive.supports == ["seat"] && system.support("backrest").is_some()
}

/// One curve of `quantity` under the drive's vertical motion, on a logarithmic grid over
/// the frequencies `(lo, hi)` (Hz).
pub fn curve(
    damped: &DampedSystem,
    drive: &Drive,
    quantity: &Quantity,
    label: String,
    colour: RGBColor,
    (lo, hi): (f64, f64),
) -> Result<Curve, String> {
    let grid = FrequencyGrid::log(lo, hi, POINTS).map_err(|e| e.to_string())?;
    let response = damped
        .frequency_response(
            &Input::Support(Excitation::new(drive.supports.iter(), Axis::Z)),
            quantity,
            &grid,
            Method::Auto,
        )
        .map_err(|e| format!("{label}: {e}"))?;
    Ok(Curve {
        label,
        colour,
        modulus: response.magnitude(),
        phase_deg: response.phase_deg(),
        frequency_hz: response.frequency_hz,
    })
}

/// A curve's peak: its largest modulus and the frequency of it, Hz.
pub fn peak(curve: &Curve) -> (f64, f64) {
    curve
        .frequency_hz
        .iter()
        .zip(&curve.modulus)
        .fold(
            (0.0, 0.0),
            |best, (f, m)| if *m > best.0 { (*m, *f) } else { best },
        )
}
