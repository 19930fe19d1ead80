//! Models read from text at run time: the model language without recompiling.
//!
//! A model file holds exactly what a `human_model! { ... }` invocation holds. It is compiled
//! by the same engine the macro uses (the same parser, checks and dual-number linearization),
//! so a built-in model and the file it is written in give identical matrices.
//!
//! ```
//! use humanvib::Model;
//!
//! let text = r#"
//!     pub model Bouncer {
//!         parameters { m = 70 kg; k = 35 kN/m; }
//!         coordinates { z }
//!         supports { floor }
//!         bodies { body: point(m) at (0 m, z); }
//!         springs { k: body.z - floor.z; }
//!     }"#;
//! let models = humanvib::model_file::load_text("bouncer.hvm", text).unwrap();
//! assert_eq!(models[0].info().name, "bouncer");
//! let err = humanvib::model_file::load_text("bad.hvm", "pub model M { bodies { b: point(1 kgs); } }")
//!     .unwrap_err();
//! assert!(err.to_string().starts_with("bad.hvm:1:"));
//! ```

use crate::system::{LinearSystem, Model, ModelError, ModelInfo};
use humanvib_engine::{Compiled, TextError};
use std::fmt;

/// A model compiled from text at run time.
#[derive(Clone, Debug)]
pub struct FileModel {
    info: &'static ModelInfo,
    system: LinearSystem,
    description: crate::Description,
}

impl Model for FileModel {
    fn info(&self) -> &'static ModelInfo {
        self.info
    }
    fn describe(&self) -> crate::Description {
        self.description.clone()
    }
    fn linear_system(&self) -> LinearSystem {
        self.system.clone()
    }
    fn linearize_default(&self) -> Result<LinearSystem, ModelError> {
        // Compiled through the interpreter, which is this model's run-time path.
        Ok(self.system.clone())
    }
}

/// Why a model file was refused: every mistake, with its position and source line.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LoadError {
    /// The file's name as given.
    pub path: String,
    /// The mistakes, in source order.
    pub errors: Vec<TextError>,
    /// The file's lines, to show the offending ones.
    lines: Vec<String>,
}

impl LoadError {
    fn io(path: &str, e: &std::io::Error) -> LoadError {
        LoadError {
            path: path.to_string(),
            errors: vec![TextError {
                line: 0,
                column: 0,
                message: format!("cannot read the file: {e}"),
            }],
            lines: vec![],
        }
    }
}

impl fmt::Display for LoadError {
    /// `path:line:column: message`, then the line and a caret under the column.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, e) in self.errors.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            let mut parts = e.message.splitn(2, "\n\n");
            let head = parts.next().unwrap_or("");
            if e.line == 0 {
                write!(f, "{}: {head}", self.path)?;
            } else {
                write!(f, "{}:{}:{}: {head}", self.path, e.line, e.column)?;
                if let Some(src) = self.lines.get(e.line - 1) {
                    let pad: String = src
                        .chars()
                        .take(e.column.saturating_sub(1))
                        .map(|c| if c == '\t' { '\t' } else { ' ' })
                        .collect();
                    write!(f, "\n    {src}\n    {pad}^")?;
                }
            }
            if let Some(rest) = parts.next() {
                for l in rest.lines().filter(|l| !l.is_empty()) {
                    write!(f, "\n    {l}")?;
                }
            }
        }
        Ok(())
    }
}

impl std::error::Error for LoadError {}

fn leak(s: &str) -> &'static str {
    Box::leak(s.to_string().into_boxed_str())
}

fn leak_slice<T>(v: Vec<T>) -> &'static [T] {
    Box::leak(v.into_boxed_slice())
}

/// The run-time model of a compiled variant. Its names are kept for the rest of the process
/// (a model file is loaded once; `ModelInfo` holds `'static` names like generated models do).
fn file_model(c: &Compiled) -> FileModel {
    let m = &c.model;
    let names = |v: Vec<&str>| leak_slice(v.into_iter().map(leak).collect());
    let info: &'static ModelInfo = Box::leak(Box::new(ModelInfo {
        name: leak(&m.name),
        description: leak(&m.description),
        coordinates: names(m.coords.iter().map(|c| c.id.name.as_str()).collect()),
        kinds: leak_slice(m.coords.iter().map(|c| c.kind).collect()),
        supports: names(m.supports.iter().map(|s| s.name.as_str()).collect()),
        springs: names(m.springs.iter().map(|s| s.id.name.as_str()).collect()),
        outputs: names(m.outputs.iter().map(|o| o.id.name.as_str()).collect()),
        operating_point: leak_slice(m.q0.clone()),
        allow_free_modes: m.allow_free_modes,
    }));
    FileModel {
        info,
        description: c.description.clone(),
        system: LinearSystem::from_linearization(info, c.linearization.clone()),
    }
}

/// Compiles the model (or family of variants) in `text`; `path` names it in messages.
pub fn load_text(path: &str, text: &str) -> Result<Vec<FileModel>, LoadError> {
    match humanvib_engine::compile_text(text) {
        Ok(family) => Ok(family.members.iter().map(file_model).collect()),
        Err(errors) => Err(LoadError {
            path: path.to_string(),
            errors,
            lines: text.lines().map(str::to_string).collect(),
        }),
    }
}

/// Reads and compiles a model file.
pub fn load_file(path: &str) -> Result<Vec<FileModel>, LoadError> {
    let text = crate::input::read_capped(path, crate::input::MODEL_FILE_LIMIT, "a model file")
        .map_err(|e| LoadError::io(path, &e))?;
    load_text(path, &text)
}
