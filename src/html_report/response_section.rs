//! A model's frequency-response figures: the transmissibility beside the apparent mass, each
//! modulus and phase, captioned with what they show, where they peak and the damping used.

use std::borrow::Cow;
use std::fmt::Write as _;

use humanvib::measured::{MeasuredQuantity, MeasuredSet};
use humanvib::{LinearSystem, Model, ModelInfo};

use super::figure_files::{FigureFile, stem};
use super::markup::escape;
use super::plot::{self, Chart, Curve, ModulusAxis, PlotOptions, Points, SCREEN};
use super::responses::{self, ADDED_DAMPING, PlotDamping, Responses};

/// The section's HTML: its heading, then the figures (drawn as `plot` asks) or why there
/// are none; each plot is also pushed onto `figures` as a figure file,
/// `MODEL-OUTPUT-transmissibility` and `MODEL-apparent-mass`.
pub fn responses_html(
    model: &dyn Model,
    system: &LinearSystem,
    measured: &Measured,
    plot: &PlotOptions,
    figures: &mut Vec<FigureFile>,
) -> Result<String, String> {
    let info = model.info();
    let mut s = String::from("<h3>Frequency response</h3>\n");
    let Some(r) = responses::responses(model, system, plot.frequency_hz)? else {
        s.push_str(
            "<p class=\"note\">No frequency response: the model has no support to move.</p>\n",
        );
        return Ok(s);
    };
    s.push_str("<div class=\"responses\">\n");
    match r.output {
        Some(output) if !r.transmissibility.is_empty() || !r.zero.is_empty() => {
            let points = measured.transmissibility_of(output, true);
            s.push_str(&transmissibility_figure(
                info, output, &r, &points, plot, figures,
            )?);
        }
        _ => {
            let _ = writeln!(
                s,
                "<p class=\"note\">No transmissibility plot: the model has no vertical output \
                 (<code>head_z</code> or a name ending in <code>_z</code>; its outputs: {}).</p>",
                escape(&list(&info.outputs))
            );
        }
    }
    s.push_str(&named_outputs_html(
        model, system, r.output, measured, plot, figures,
    )?);
    if r.apparent_mass.is_empty() {
        let _ = writeln!(
            s,
            "<p class=\"note\">No apparent-mass plot: vertical motion of {} needs no vertical \
             force in this model (zero at every frequency).</p>",
            escape(&r.zero_mass.join(", "))
        );
    } else {
        s.push_str(&apparent_mass_figure(info, &r, measured, plot, figures)?);
    }
    s.push_str("</div>\n");
    Ok(s)
}

/// The transmissibility figures of the outputs measured sets name (`FILE.csv:OUTPUT`) other
/// than `shown`, the one already drawn; a note for each output this model does not have.
fn named_outputs_html(
    model: &dyn Model,
    system: &LinearSystem,
    shown: Option<&str>,
    measured: &Measured,
    plot: &PlotOptions,
    figures: &mut Vec<FigureFile>,
) -> Result<String, String> {
    let info = model.info();
    let mut s = String::new();
    for name in measured.named_outputs() {
        if Some(name) == shown {
            continue;
        }
        let Some(output) = info.outputs.iter().find(|o| *o == name) else {
            let _ = writeln!(
                s,
                "<p class=\"note\">Measured transmissibility of <code>{}</code> not drawn: \
                 this model has no output of that name (its outputs: {}).</p>",
                escape(name),
                escape(&list(&info.outputs))
            );
            continue;
        };
        let Some(r) = responses::responses_for(model, system, Some(output), plot.frequency_hz)?
        else {
            continue;
        };
        let points = measured.transmissibility_of(output, false);
        s.push_str(&transmissibility_figure(
            info, output, &r, &points, plot, figures,
        )?);
    }
    Ok(s)
}

/// Measured points to overlay, by quantity.
#[derive(Default)]
pub struct Measured {
    /// Transmissibility sets (a ratio), each with the output it belongs to: `None` for the
    /// model's vertical output (`head_z`, else the first output ending in `_z`).
    pub transmissibility: Vec<(Option<String>, Points)>,
    /// Apparent-mass sets (kg), impedances among them as apparent masses.
    pub apparent_mass: Vec<Points>,
}

impl Measured {
    /// The sets read by `humanvib::measured`, each on the plot of its quantity: a
    /// transmissibility on the transmissibility, an apparent mass on the apparent mass, and a
    /// mechanical impedance Z on the apparent mass as Z / (i w) (modulus |Z| / w, phase
    /// 90 degrees less, its standard deviation over w).
    /// A transmissibility's output, when given, names the plot it goes on.
    pub fn from_sets(sets: &[(MeasuredSet, Option<String>)]) -> Measured {
        let mut m = Measured::default();
        for (set, output) in sets {
            let name = set.path.file_name().map_or_else(
                || set.path.display().to_string(),
                |n| n.to_string_lossy().into(),
            );
            let points = |scale: &dyn Fn(f64) -> f64, shift: f64| {
                set.points
                    .iter()
                    .map(|p| {
                        let s = scale(p.frequency_hz);
                        (
                            p.frequency_hz,
                            p.modulus * s,
                            p.phase_deg.map(|d| d + shift),
                            p.sd.map(|sd| sd * s),
                        )
                    })
                    .collect()
            };
            match set.quantity {
                MeasuredQuantity::Transmissibility => m.transmissibility.push((
                    output.clone(),
                    Points {
                        label: format!("measured: {name}"),
                        points: points(&|_| 1.0, 0.0),
                    },
                )),
                MeasuredQuantity::ApparentMass => m.apparent_mass.push(Points {
                    label: format!("measured: {name}"),
                    points: points(&|_| 1.0, 0.0),
                }),
                MeasuredQuantity::Impedance => m.apparent_mass.push(Points {
                    label: format!("measured impedance / (i w): {name}"),
                    points: points(&|f| 1.0 / (std::f64::consts::TAU * f), -90.0),
                }),
            }
        }
        m
    }

    /// The transmissibility sets drawn on `output`'s plot: those naming it, and, when it is
    /// the model's vertical output (`vertical`), those naming none.
    fn transmissibility_of(&self, output: &str, vertical: bool) -> Vec<Points> {
        self.transmissibility
            .iter()
            .filter(|(o, _)| o.as_deref().map_or(vertical, |o| o == output))
            .map(|(_, p)| p.clone())
            .collect()
    }

    /// The outputs the transmissibility sets name, each once, in order.
    fn named_outputs(&self) -> Vec<&str> {
        let mut names: Vec<&str> = Vec::new();
        for name in self
            .transmissibility
            .iter()
            .filter_map(|(o, _)| o.as_deref())
        {
            if !names.contains(&name) {
                names.push(name);
            }
        }
        names
    }
}

/// The transmissibility plot and its caption, with the measured sets of its output.
fn transmissibility_figure(
    info: &ModelInfo,
    output: &str,
    r: &Responses,
    measured: &[Points],
    plot: &PlotOptions,
    figures: &mut Vec<FigureFile>,
) -> Result<String, String> {
    let (lo, hi) = plot.frequency_hz;
    let mut s = String::from("<figure class=\"transmissibility\">");
    if !r.transmissibility.is_empty() {
        let chart = Chart {
            title: &format!("{}: {output} transmissibility", info.name),
            damping: &r.damping.label,
            modulus: &format!("transmissibility |{output} / support_z|"),
            curves: &r.transmissibility,
            measured,
            frequency_hz: plot.frequency_hz,
            modulus_axis: plot.modulus_axis,
            normalize: false,
        };
        s.push_str(&plot::svg(&chart, &SCREEN)?);
        figures.push(FigureFile {
            stem: stem(&[&info.name, output, "transmissibility"]),
            svg: plot::figure_file(&chart)?,
        });
    }
    let labels: Vec<&str> = r
        .transmissibility
        .iter()
        .map(|c| c.label.as_str())
        .collect();
    let mut caption = if labels.is_empty() {
        format!("Transmissibility of {output} under vertical motion of the supports: no curve. ")
    } else {
        format!(
            "Transmissibility of {output} (its vertical motion over the vertical motion of the \
             supports named), modulus and phase (positive: a lead): {}; logarithmic frequency \
             axis, {lo}-{hi} Hz{}. ",
            labels.join(", "),
            axis_words(plot.modulus_axis)
        )
    };
    if labels.iter().any(|l| l.starts_with("seat to"))
        && info.supports.iter().any(|s| s == "backrest")
    {
        caption.push_str(
            "Seat to head moves the seat alone, the backrest held still (so it stays \
             below 1 at low frequency); seat and backrest to head moves both together. ",
        );
    }
    for label in &r.zero {
        let why = if info.springs.iter().any(|s| s == "k21") {
            ": the legs join the pelvis only fore-and-aft (k21)"
        } else {
            ""
        };
        let _ = write!(
            caption,
            "{label}: zero at every frequency, not drawn (vertical motion of that \
             support does not reach {output} in this model{why}). "
        );
    }
    caption.push_str(&damping_words(&r.damping));
    caption.push_str(&measured_words(measured));
    caption.push_str(&peaks(&r.transmissibility, ""));
    let _ = writeln!(s, "<figcaption>{}</figcaption></figure>", escape(&caption));
    Ok(s)
}

/// The apparent-mass plot and its caption.
fn apparent_mass_figure(
    info: &ModelInfo,
    r: &Responses,
    measured: &Measured,
    plot: &PlotOptions,
    figures: &mut Vec<FigureFile>,
) -> Result<String, String> {
    let (lo, hi) = plot.frequency_hz;
    let mut s = String::from("<figure class=\"apparent-mass\">");
    let normalized = plot::normalized_words(lo);
    let chart = Chart {
        title: &format!("{}: apparent mass", info.name),
        damping: &r.damping.label,
        modulus: if plot.normalize {
            &normalized
        } else {
            "apparent mass |F / a| (kg)"
        },
        curves: &r.apparent_mass,
        measured: &measured.apparent_mass,
        frequency_hz: plot.frequency_hz,
        modulus_axis: plot.modulus_axis,
        normalize: plot.normalize,
    };
    s.push_str(&plot::svg(&chart, &SCREEN)?);
    figures.push(FigureFile {
        stem: stem(&[&info.name, "apparent-mass"]),
        svg: plot::figure_file(&chart)?,
    });
    let low: Vec<String> = r
        .apparent_mass
        .iter()
        .map(|c| format!("{} {:.2} kg", c.label, c.modulus[0]))
        .collect();
    let mut caption = format!(
        "Apparent mass: the total vertical force the moving supports exert on the body over \
         their vertical acceleration, modulus (kg) and phase (positive: a lead); supports \
         moving: {}; logarithmic frequency axis, {lo}-{hi} Hz{}. At {lo} Hz{}: {}. ",
        r.apparent_mass
            .iter()
            .map(|c| c.label.as_str())
            .collect::<Vec<_>>()
            .join("; "),
        axis_words(plot.modulus_axis),
        if lo <= 1.0 {
            " (near the mass the supports carry)"
        } else {
            ", the lowest frequency plotted"
        },
        low.join(", ")
    );
    if plot.normalize {
        caption.push_str(
            "Normalized: each curve is drawn over its value at the lowest frequency plotted \
             (those above), each measured set over its own modulus at its lowest frequency \
             plotted, its standard deviations with it; the peaks below are in kg. ",
        );
    }
    if info.supports.iter().any(|s| s == "backrest") && info.supports.iter().any(|s| s == "seat") {
        caption.push_str(
            "The seat alone (the backrest held still) is not shown: its force is mostly the \
             backrest springs' resisting the seat's motion, not the body's apparent mass. ",
        );
    }
    caption.push_str(&damping_words(&r.damping));
    caption.push_str(&measured_words(&measured.apparent_mass));
    caption.push_str(&peaks(&r.apparent_mass, " kg"));
    let _ = writeln!(s, "<figcaption>{}</figcaption></figure>", escape(&caption));
    Ok(s)
}

/// The modulus axis in a caption's words (after the frequency axis's).
fn axis_words(axis: ModulusAxis) -> &'static str {
    match axis {
        ModulusAxis::Log => ", logarithmic modulus axis",
        ModulusAxis::Linear => ", linear modulus axis",
    }
}

/// The damping in a caption's words.
fn damping_words(d: &PlotDamping) -> String {
    if d.added {
        format!(
            "The model is undamped: a light modal damping of {} % in every mode is added for \
             this plot (not part of the model; humanvib frf adds none by default). ",
            ADDED_DAMPING * 100.0
        )
    } else {
        format!("With {}. ", d.label)
    }
}

/// The measured sets overlaid, in a caption's words.
fn measured_words(sets: &[Points]) -> String {
    if sets.is_empty() {
        return String::new();
    }
    let names: Vec<String> = sets
        .iter()
        .map(|p| {
            let points = crate::text::count(p.points.len(), "point", "points");
            format!("{} ({points})", p.label)
        })
        .collect();
    format!(
        "Dots: {}, with their standard deviations as bars where given. ",
        names.join(", ")
    )
}

/// Each curve's peak, `Peaks: LABEL M at F Hz, ...`.
fn peaks(curves: &[Curve], unit: &str) -> String {
    if curves.is_empty() {
        return String::new();
    }
    let peaks: Vec<String> = curves
        .iter()
        .map(|c| {
            let (m, f) = responses::peak(c);
            format!("{} {m:.2}{unit} at {f:.1} Hz", c.label)
        })
        .collect();
    format!("Peaks: {}.", peaks.join(", "))
}

/// Items joined by commas, or `none`.
fn list(items: &[Cow<'_, str>]) -> String {
    if items.is_empty() {
        "none".to_string()
    } else {
        items.join(", ")
    }
}
