//! A figure file's legend: a strip under the plot, its entries flowing in rows, so that it
//! never covers a curve.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::{Chart, Error, Style, measured_colour};

/// One entry: its label, colour, and whether its sample is a line (a curve) or a dot.
struct Entry<'a> {
    label: &'a str,
    colour: RGBColor,
    line: bool,
}

/// The chart's entries: its curves, then its measured sets.
fn entries<'a>(chart: &'a Chart) -> Vec<Entry<'a>> {
    let curves = chart.curves.iter().map(|c| Entry {
        label: &c.label,
        colour: c.colour,
        line: true,
    });
    let measured = chart.measured.iter().enumerate().map(|(i, m)| Entry {
        label: &m.label,
        colour: measured_colour(i),
        line: false,
    });
    curves.chain(measured).collect()
}

/// An entry's width: its sample, a gap, its label (about 0.6 em a character) and the
/// space before the next.
fn width(entry: &Entry, style: &Style) -> i32 {
    let text = 0.6 * style.legend * entry.label.chars().count() as f64;
    2 * style.legend_line + text as i32
}

/// The entries' rows: as many as fit the width in each, in order.
fn rows<'a>(chart: &'a Chart, style: &Style) -> Vec<Vec<Entry<'a>>> {
    let (left, right, _, _) = style.margin;
    let room = style.size.0 as i32 - left - right;
    let mut rows: Vec<Vec<Entry>> = Vec::new();
    let mut used = room;
    for entry in entries(chart) {
        let w = width(&entry, style);
        if used + w > room {
            rows.push(Vec::new());
            used = 0;
        }
        used += w;
        rows.last_mut().expect("a row").push(entry);
    }
    rows
}

/// The height of the chart's legend strip in `style` (none for a style that draws the
/// legend inside the plot).
pub fn height(chart: &Chart, style: &Style) -> u32 {
    style
        .legend_row
        .map_or(0, |row| row * rows(chart, style).len() as u32)
}

/// Draws the legend strip into `area`.
pub fn draw<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &Chart,
    style: &Style,
) -> Result<(), Error>
where
    DB::ErrorType: 'static,
{
    let Some(row_height) = style.legend_row else {
        return Ok(());
    };
    let font = ("sans-serif", style.font(style.legend))
        .into_font()
        .color(&BLACK)
        .pos(Pos::new(HPos::Left, VPos::Center));
    let sample = style.legend_line;
    for (r, row) in rows(chart, style).iter().enumerate() {
        let y = r as i32 * row_height as i32 + row_height as i32 / 2;
        let mut x = style.margin.0 + style.y_labels as i32 / 2;
        for entry in row {
            let colour = entry.colour;
            if entry.line {
                area.draw(&PathElement::new(
                    vec![(x, y), (x + sample, y)],
                    colour.stroke_width(style.line),
                ))?;
            } else {
                area.draw(&Circle::new(
                    (x + sample / 2, y),
                    style.marker,
                    colour.filled(),
                ))?;
            }
            area.draw(&Text::new(
                entry.label,
                (x + sample + sample / 4, y),
                font.clone(),
            ))?;
            x += width(entry, style);
        }
    }
    Ok(())
}
