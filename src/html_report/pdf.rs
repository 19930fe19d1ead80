//! A figure's SVG as a one-page PDF of its size (svg2pdf), its text set in DejaVu Sans
//! (shipped inside the program, so a machine without fonts makes the same file) and embedded
//! as text.

use std::sync::{Arc, OnceLock};

use svg2pdf::usvg;
use svg2pdf::usvg::fontdb::Database;

/// The font family every text of a figure is set in.
const FAMILY: &str = "DejaVu Sans";

/// The fonts: DejaVu Sans, as every family (the plots ask for `sans-serif`).
fn fonts() -> Arc<Database> {
    static FONTS: OnceLock<Arc<Database>> = OnceLock::new();
    FONTS
        .get_or_init(|| {
            let mut db = Database::new();
            db.load_font_data(dejavu::sans::regular().to_vec());
            db.set_sans_serif_family(FAMILY);
            db.set_serif_family(FAMILY);
            Arc::new(db)
        })
        .clone()
}

/// The SVG document `svg` as PDF: one page of the SVG's size (its millimetres kept), the
/// drawing as vectors, the text as text in the embedded font.
pub fn pdf(svg: &str) -> Result<Vec<u8>, String> {
    let options = usvg::Options {
        font_family: FAMILY.into(),
        fontdb: fonts(),
        ..usvg::Options::default()
    };
    let tree = usvg::Tree::from_str(svg, &options).map_err(|e| format!("the figure: {e}"))?;
    // usvg gives the size in CSS pixels, 96 to the inch: at 96 dpi the page keeps it.
    svg2pdf::to_pdf(
        &tree,
        svg2pdf::ConversionOptions::default(),
        svg2pdf::PageOptions { dpi: 96.0 },
    )
    .map_err(|e| format!("the figure as PDF: {e}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A page 85 mm wide is 85 / 25.4 * 72 = 240.94 pt wide, and its text is kept.
    #[test]
    fn the_page_has_the_svgs_size_and_its_text() {
        let svg = "<svg width=\"85mm\" height=\"42.5mm\" viewBox=\"0 0 850 425\" \
                   xmlns=\"http://www.w3.org/2000/svg\"><text x=\"10\" y=\"100\" \
                   font-family=\"sans-serif\" font-size=\"30\">frequency</text></svg>";
        let pdf = pdf(svg).unwrap();
        let text = String::from_utf8_lossy(&pdf);
        let media = text.find("/MediaBox").expect("a media box");
        let numbers: Vec<f64> = text[media + 9..]
            .trim_start_matches([' ', '['])
            .split([' ', ']'])
            .take(4)
            .map(|v| v.parse().unwrap())
            .collect();
        let (w, h) = (85.0 / 25.4 * 72.0, 42.5 / 25.4 * 72.0);
        assert!(
            (numbers[2] - w).abs() < 0.01 && (numbers[3] - h).abs() < 0.01,
            "{numbers:?}"
        );
        assert!(text.contains("DejaVu"), "the font is embedded");
    }
}
