//! [`Equations`] as a whole text: `name = expression` lines under `#` comments, or a LaTeX
//! fragment of `align*` environments (amsmath).

use super::print::{Style, number};
use super::{Equations, Expr, Form, Matrix};

impl Equations {
    /// The equations in `style`: for [`Style::Text`] one `NAME = EXPRESSION` line each
    /// (`T`, `V`, `D`, `M[q1,q2]`, `K[..]`, `C[..]`, `f[q]`) under `#` comment lines; for
    /// [`Style::Latex`] a fragment for a document that loads amsmath.
    pub fn render(&self, style: Style) -> String {
        match style {
            Style::Text => self.text(),
            Style::Latex => self.latex(),
        }
    }

    fn heading(&self) -> String {
        match self.form {
            Form::Linear => format!(
                "{}: T, V, D and the matrices M, K, C linearized at the operating point",
                self.model
            ),
            Form::Nonlinear => format!(
                "{}: T, V, D and the equations of motion M(q) q'' = f(q, q', u, u', u'')",
                self.model
            ),
        }
    }

    fn operating_point_note(&self) -> Option<String> {
        if self.operating_point.is_empty() {
            return None;
        }
        let values: Vec<String> = self
            .operating_point
            .iter()
            .map(|&(k, v)| {
                format!(
                    "{} = {} {}",
                    self.names.coords[k],
                    plain(v),
                    self.coord_units[k]
                )
            })
            .collect();
        let how = if self.settled {
            "the static equilibrium found numerically at the parameters' values as written"
        } else {
            "as declared"
        };
        Some(format!(
            "the matrices contain the operating point's values as numbers: {} ({how})",
            values.join(", ")
        ))
    }

    fn text(&self) -> String {
        let n = &self.names;
        let mut s = format!("# {}\n", self.heading());
        let units = |names: &[String], units: &[&str]| -> String {
            names
                .iter()
                .zip(units)
                .map(|(a, u)| format!("{a} ({u})"))
                .collect::<Vec<_>>()
                .join(", ")
        };
        s.push_str(&format!(
            "# coordinates: {}\n",
            units(&n.coords, &self.coord_units)
        ));
        let pu: Vec<&str> = self.param_units.iter().map(String::as_str).collect();
        s.push_str(&format!("# parameters: {}\n", units(&n.params, &pu)));
        if !n.supports.is_empty() {
            s.push_str(&format!(
                "# supports: {} (S.x, S.z: a support's displacements)\n",
                n.supports.join(", ")
            ));
        }
        s.push_str(
            "# SI units; q' is the rate of q; gravity and constants are numbers (6 significant digits)\n",
        );
        s.push_str(&format!("T = {}\n", n.expr(&self.kinetic, Style::Text)));
        s.push_str(&format!(
            "V = {}\n",
            self.parts(&self.potential, Style::Text)
        ));
        s.push_str(&format!("D = {}\n", n.expr(&self.dissipation, Style::Text)));
        if let Some(note) = self.operating_point_note() {
            s.push_str(&format!("# {note}\n"));
        }
        for m in &self.matrices {
            s.push_str(&self.text_matrix(m));
        }
        for (i, f) in self.forces.iter().enumerate() {
            s.push_str(&format!(
                "f[{}] = {}\n",
                n.coords[i],
                n.expr(f, Style::Text)
            ));
        }
        s
    }

    fn text_matrix(&self, m: &Matrix) -> String {
        let n = &self.names;
        if m.entries.is_empty() {
            return format!("# {} is zero\n", m.name);
        }
        let mut s = format!(
            "# {}: the entries on and above the diagonal that are not zero\n",
            m.name
        );
        for (i, j, e) in &m.entries {
            s.push_str(&format!(
                "{}[{},{}] = {}\n",
                m.name,
                n.coords[*i],
                n.coords[*j],
                n.expr(e, Style::Text)
            ));
        }
        s
    }

    /// Parts of a sum printed side by side.
    fn parts(&self, parts: &[Expr], style: Style) -> String {
        let mut s = String::new();
        for (i, p) in parts.iter().enumerate() {
            let t = self.names.expr(p, style);
            match (i, t.strip_prefix('-')) {
                (0, _) => s.push_str(&t),
                (_, Some(rest)) => s.push_str(&format!(" - {rest}")),
                (_, None) => s.push_str(&format!(" + {t}")),
            }
        }
        if s.is_empty() { "0".to_string() } else { s }
    }

    fn latex(&self) -> String {
        let n = &self.names;
        let mut s = format!("% {}\n", self.heading());
        s.push_str(
            "% SI units; gravity and constants are numbers (6 significant digits); needs amsmath\n",
        );
        let q: Vec<String> = (0..n.coords.len())
            .map(|k| n.atom(&super::Atom::Coord(k as u32), Style::Latex))
            .collect();
        let mut lines = vec![format!(
            "\\mathbf{{q}} &= \\left({}\\right)^{{T}}",
            q.join(", ")
        )];
        lines.push(format!("T &= {}", n.expr(&self.kinetic, Style::Latex)));
        lines.push(format!(
            "V &= {}",
            self.parts(&self.potential, Style::Latex)
        ));
        lines.push(format!("D &= {}", n.expr(&self.dissipation, Style::Latex)));
        s.push_str(&align(&lines));
        if let Some(note) = self.operating_point_note() {
            s.push_str(&format!("% {note}\n"));
        }
        for m in &self.matrices {
            let mut lines = Vec::new();
            for (i, j, e) in &m.entries {
                lines.push(format!(
                    "{}_{{{},{}}} &= {}",
                    m.name,
                    i + 1,
                    j + 1,
                    n.expr(e, Style::Latex)
                ));
            }
            if lines.is_empty() {
                lines.push(format!("\\mathbf{{{}}} &= 0", m.name));
            }
            s.push_str(&format!(
                "\n% {}: the entries on and above the diagonal that are not zero ({} symmetric)\n",
                m.name, m.name
            ));
            s.push_str(&align(&lines));
        }
        if !self.forces.is_empty() {
            let lines: Vec<String> = self
                .forces
                .iter()
                .enumerate()
                .map(|(i, f)| format!("f_{{{}}} &= {}", i + 1, n.expr(f, Style::Latex)))
                .collect();
            s.push_str("\n% M(q) q'' = f(q, q', u, u', u'')\n");
            s.push_str(&align(&lines));
        }
        s
    }
}

fn align(lines: &[String]) -> String {
    format!(
        "\\begin{{align*}}\n{}\n\\end{{align*}}\n",
        lines.join(" \\\\\n")
    )
}

/// A value of the operating point, signed.
fn plain(v: f64) -> String {
    let s = number(v.abs(), Style::Text);
    if v < 0.0 { format!("-{s}") } else { s }
}
