//! Model families: options, variants, and the selection of one variant's items.
//!
//! A declaration with `options` stands for every combination of their values. Each
//! combination is selected (its guarded items kept where every guard holds), then resolved,
//! linearized and checked on its own, so a mistake that shows in one variant only is still
//! found. Combinations named in `variants` get those names (several names may share one
//! combination); the others are named after their values.

use crate::ast::*;
use crate::diagnostics::Diagnostics;
use std::collections::HashMap;
use syn::Ident;

/// One combination of option values and the types that stand for it.
#[derive(Clone, Debug)]
pub struct Combination {
    /// (option, value) pairs in option order.
    pub choices: Vec<(String, String)>,
    /// The variant types of this combination: (type name, public name, description, rank),
    /// the rank being the variant's place in `variants` (unnamed combinations come last).
    pub names: Vec<(Ident, String, String, usize)>,
}

impl Combination {
    /// How messages name it: `` `Type` (option = value, ...) ``, after its first type.
    pub fn label(&self) -> String {
        let sel = self
            .choices
            .iter()
            .map(|(o, v)| format!("{o} = {v}"))
            .collect::<Vec<_>>()
            .join(", ");
        format!("`{}` ({sel})", self.names[0].0)
    }
}

/// The most combinations of options one declaration may have (each is compiled).
pub const MAX_COMBINATIONS: usize = 256;

fn camel(s: &str) -> String {
    s.split('_')
        .map(|w| {
            let mut c = w.chars();
            match c.next() {
                Some(f) => f.to_uppercase().chain(c).collect::<String>(),
                None => String::new(),
            }
        })
        .collect()
}

/// The options as declared: each name with its values, duplicates reported and dropped.
type Options = Vec<(String, Vec<String>)>;

/// Checks the options, the guards and the variants, and lists every combination; `None`
/// after pushing the problems found into `cx`.
pub fn combinations(ast: &ModelAst, cx: &mut Diagnostics) -> Option<Vec<Combination>> {
    let before = cx.len();
    let options = declared_options(ast, cx);
    check_guards(ast, &options, cx);
    let count: usize = options
        .iter()
        .map(|(_, v)| v.len().max(1))
        .fold(1usize, |a, b| a.saturating_mul(b));
    if count > MAX_COMBINATIONS {
        cx.error(
            Loc::of(&ast.ident),
            format!(
                "the options make {count} combinations; at most {MAX_COMBINATIONS} are compiled"
            ),
            Some("split the family into several declarations"),
        );
        return None;
    }
    let mut out: Vec<Combination> = product(&options)
        .into_iter()
        .map(|choices| Combination {
            choices,
            names: vec![],
        })
        .collect();
    let mut type_names: HashMap<String, Loc> = HashMap::new();
    type_names.insert(ast.ident.to_string(), Loc::of(&ast.ident));
    name_variants(ast, &options, &mut out, &mut type_names, cx);
    name_the_rest(ast, &mut out, &type_names, cx);
    (cx.len() == before).then_some(out)
}

/// The declared options and their values; a duplicate option or value is reported.
fn declared_options(ast: &ModelAst, cx: &mut Diagnostics) -> Options {
    let mut options: Options = Vec::new();
    for o in &ast.options {
        let name = o.name.to_string();
        if options.iter().any(|(n, _)| *n == name) {
            cx.error(
                Loc::of(&o.name),
                format!("option `{name}` is declared twice"),
                None,
            );
            continue;
        }
        let mut values: Vec<String> = Vec::new();
        for v in &o.values {
            let vs = v.to_string();
            if values.contains(&vs) {
                cx.error(
                    Loc::of(v),
                    format!("option `{name}` lists `{vs}` twice"),
                    None,
                );
            } else {
                values.push(vs);
            }
        }
        options.push((name, values));
    }
    if ast.options.is_empty() && !ast.variants.is_empty() {
        cx.error(
            Loc::of(&ast.variants[0].ident),
            "`variants` name combinations of options, but the model declares no `options`",
            Some("declare them: `options { arms: lumped | pendulum; }`"),
        );
    }
    options
}

/// Every guard names a declared option and one of its values.
fn check_guards(ast: &ModelAst, options: &Options, cx: &mut Diagnostics) {
    let guards = ast
        .parameters
        .iter()
        .map(|g| &g.when)
        .chain(ast.coordinates.iter().map(|g| &g.when))
        .chain(ast.supports.iter().map(|g| &g.when))
        .chain(ast.bodies.iter().map(|g| &g.when))
        .chain(ast.joints.iter().map(|g| &g.when))
        .chain(ast.springs.iter().map(|g| &g.when))
        .chain(ast.dampers.iter().map(|g| &g.when))
        .chain(ast.operating_point.iter().map(|g| &g.when))
        .chain(ast.outputs.iter().map(|g| &g.when));
    for g in guards.flatten() {
        let on = g.option.to_string();
        match options.iter().find(|(n, _)| *n == on) {
            None => cx.error(
                Loc::of(&g.option),
                format!("unknown option `{on}`"),
                Some("conditions test the options declared in `options { ... }`"),
            ),
            Some((_, vals)) if !vals.contains(&g.value.to_string()) => cx.error(
                Loc::of(&g.value),
                format!(
                    "option `{on}` has no value `{}`; its values are {}",
                    g.value,
                    vals.join(", ")
                ),
                None,
            ),
            _ => {}
        }
    }
}

/// Every combination of the options' values, the first option varying slowest.
fn product(options: &Options) -> Vec<Vec<(String, String)>> {
    let mut combos: Vec<Vec<(String, String)>> = vec![vec![]];
    for (name, values) in options {
        combos = combos
            .into_iter()
            .flat_map(|c| {
                values.iter().map(move |v| {
                    let mut c = c.clone();
                    c.push((name.clone(), v.clone()));
                    c
                })
            })
            .collect();
    }
    combos
}

/// Names the combinations that `variants` lists, checking each variant's choices.
fn name_variants(
    ast: &ModelAst,
    options: &Options,
    out: &mut [Combination],
    type_names: &mut HashMap<String, Loc>,
    cx: &mut Diagnostics,
) {
    for (rank, v) in ast.variants.iter().enumerate() {
        let tn = v.ident.to_string();
        if let Some(prev) = type_names.get(&tn).copied() {
            cx.error(
                Loc::of(&v.ident),
                format!("the type name `{tn}` is used twice"),
                None,
            );
            cx.error(prev, format!("`{tn}` first used here"), None);
            continue;
        }
        type_names.insert(tn.clone(), Loc::of(&v.ident));
        let Some(chosen) = variant_choices(v, options, cx) else {
            continue;
        };
        if let Some(c) = out
            .iter_mut()
            .find(|c| c.choices.iter().map(|(_, v)| v).eq(chosen.iter()))
        {
            let public = v
                .public_name
                .as_ref()
                .map_or_else(|| crate::resolve::kebab(&tn), |(n, _)| n.clone());
            let desc = if v.doc.is_empty() {
                describe(ast, &c.choices)
            } else {
                v.doc.clone()
            };
            c.names.push((v.ident.clone(), public, desc, rank));
        }
    }
}

/// The value a variant chooses for each option, in option order; `None` after reporting an
/// unknown option or value, an option chosen twice or one not chosen.
fn variant_choices(
    v: &VariantDecl,
    options: &Options,
    cx: &mut Diagnostics,
) -> Option<Vec<String>> {
    let mut chosen: Vec<Option<String>> = vec![None; options.len()];
    let mut ok = true;
    for (o, val) in &v.choices {
        let on = o.to_string();
        let Some(i) = options.iter().position(|(n, _)| *n == on) else {
            cx.error(Loc::of(o), format!("unknown option `{on}`"), None);
            ok = false;
            continue;
        };
        if !options[i].1.contains(&val.to_string()) {
            cx.error(
                Loc::of(val),
                format!(
                    "option `{on}` has no value `{val}`; its values are {}",
                    options[i].1.join(", ")
                ),
                None,
            );
            ok = false;
        } else if chosen[i].is_some() {
            cx.error(Loc::of(o), format!("option `{on}` is chosen twice"), None);
            ok = false;
        } else {
            chosen[i] = Some(val.to_string());
        }
    }
    let missing: Vec<&str> = options
        .iter()
        .zip(&chosen)
        .filter(|(_, c)| c.is_none())
        .map(|((n, _), _)| n.as_str())
        .collect();
    if ok && !missing.is_empty() {
        cx.error(
            Loc::of(&v.ident),
            format!(
                "variant `{}` does not choose {}",
                v.ident,
                missing.join(", ")
            ),
            Some("a variant gives a value to every option"),
        );
        ok = false;
    }
    ok.then(|| chosen.into_iter().map(|c| c.expect("checked")).collect())
}

/// Names the combinations no variant names after their values (a declaration without
/// options is its one model, named after the declaration).
fn name_the_rest(
    ast: &ModelAst,
    out: &mut [Combination],
    type_names: &HashMap<String, Loc>,
    cx: &mut Diagnostics,
) {
    let base = ast.public_name.as_ref().map_or_else(
        || crate::resolve::kebab(&ast.ident.to_string()),
        |(n, _)| n.clone(),
    );
    let unnamed_rank = ast.variants.len();
    for (ci, c) in out.iter_mut().enumerate() {
        if c.names.is_empty() && c.choices.is_empty() {
            c.names
                .push((ast.ident.clone(), base.clone(), ast.doc.clone(), 0));
        } else if c.names.is_empty() {
            let tn = format!(
                "{}{}",
                ast.ident,
                c.choices.iter().map(|(_, v)| camel(v)).collect::<String>()
            );
            let public = std::iter::once(base.clone())
                .chain(c.choices.iter().map(|(_, v)| v.replace('_', "-")))
                .collect::<Vec<_>>()
                .join("-");
            if let Some(prev) = type_names.get(&tn).copied() {
                cx.error(
                    prev,
                    format!("`{tn}` is also the generated name of an unnamed combination"),
                    Some("name that combination in `variants`, or choose another type name"),
                );
            }
            let desc = describe(ast, &c.choices);
            c.names.push((
                Ident::new(&tn, ast.ident.span()),
                public,
                desc,
                unnamed_rank + ci,
            ));
        }
    }
}

fn describe(ast: &ModelAst, choices: &[(String, String)]) -> String {
    if choices.is_empty() {
        return ast.doc.clone();
    }
    let sel = choices
        .iter()
        .map(|(o, v)| format!("{o} = {v}"))
        .collect::<Vec<_>>()
        .join(", ");
    if ast.doc.is_empty() {
        format!("Variant {sel}.")
    } else {
        format!("{}\nVariant: {sel}.", ast.doc)
    }
}

fn holds(when: &[Guard], choices: &[(String, String)]) -> bool {
    when.iter().all(|g| {
        let on = g.option.to_string();
        let val = g.value.to_string();
        let chosen = choices.iter().find(|(o, _)| *o == on).map(|(_, v)| v);
        (chosen == Some(&val)) == g.equal
    })
}

fn keep<T: Clone>(v: &[Guarded<T>], choices: &[(String, String)]) -> Vec<Guarded<T>> {
    v.iter()
        .filter(|g| holds(&g.when, choices))
        .map(|g| Guarded {
            when: vec![],
            item: g.item.clone(),
        })
        .collect()
}

/// The model of one combination: its active items only.
pub fn select(ast: &ModelAst, choices: &[(String, String)]) -> ModelAst {
    ModelAst {
        doc: ast.doc.clone(),
        public_name: ast.public_name.clone(),
        vis: ast.vis.clone(),
        ident: ast.ident.clone(),
        parameters: keep(&ast.parameters, choices),
        gravity: ast.gravity.clone(),
        coordinates: keep(&ast.coordinates, choices),
        supports: keep(&ast.supports, choices),
        bodies: keep(&ast.bodies, choices),
        joints: keep(&ast.joints, choices),
        springs: keep(&ast.springs, choices),
        dampers: keep(&ast.dampers, choices),
        operating_point: keep(&ast.operating_point, choices),
        operating_point_mode: ast.operating_point_mode,
        outputs: keep(&ast.outputs, choices),
        allow_free_modes: ast.allow_free_modes,
        options: vec![],
        variants: vec![],
    }
}
