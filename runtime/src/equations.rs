//! A model's equations as expressions in its parameters, for a paper: T, V, D and the
//! linearized M, K, C, or the nonlinear M(q) and f of `M(q) q'' = f(q, q', u, u', u'')`, as
//! text or LaTeX (the engine's [`symbolic`](humanvib_engine::symbolic) module, which
//! `humanvib equations` prints).
//!
//! ```
//! use humanvib::equations::{of_text, Form, Style};
//!
//! let text = "pub model B { parameters { m = 70 kg; k = 35 kN/m; } coordinates { z } \
//!     supports { floor } bodies { body: point(m) at (0 m, z); } springs { k: body.z - floor.z; } }";
//! let eq = of_text("b.hvm", text, "b", Form::Linear).unwrap();
//! let printed = eq.render(Style::Text);
//! assert!(printed.contains("\nM[z,z] = m\n") && printed.contains("\nK[z,z] = k\n"), "{printed}");
//! ```

pub use humanvib_engine::symbolic::{
    Equations, EquationsError, Form, NONLINEAR_COORDINATES, Style,
};

/// The equations of the model called `name` (its public name) in the model file `text`
/// (`path` names the file in messages; the file's only model when `name` is not one of its
/// models and it declares one).
pub fn of_text(path: &str, text: &str, name: &str, form: Form) -> Result<Equations, String> {
    let family = humanvib_engine::compile_text(text).map_err(|errors| {
        let lines: Vec<String> = errors
            .iter()
            .map(|e| format!("{path}:{}:{}: {}", e.line, e.column, e.message))
            .collect();
        lines.join("\n")
    })?;
    let members = &family.members;
    let chosen = members
        .iter()
        .find(|m| m.model.name == name)
        .or_else(|| (members.len() == 1).then(|| &members[0]))
        .ok_or_else(|| format!("`{path}` has no model `{name}`"))?;
    humanvib_engine::symbolic::equations(&chosen.model, form).map_err(|e| e.to_string())
}
