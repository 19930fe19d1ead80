//! Mutations of model texts for the no-panic property tests (the engine's, and the model
//! files' through the runtime): a crude tokenizer that keeps a text close to the language,
//! and edits (delete, insert from a vocabulary, duplicate, swap, replace a number).

#![allow(dead_code)]

use proptest::prelude::*;

pub const VOCAB: &[&str] = &[
    "(",
    ")",
    "{",
    "}",
    ";",
    ",",
    ":",
    "=",
    "+",
    "-",
    "*",
    "/",
    "^",
    ".",
    "|",
    "==",
    "!=",
    "if",
    "else",
    "0",
    "1",
    "2",
    "-1",
    "1e308",
    "1e-308",
    "0.0",
    "3.5",
    "kg",
    "m",
    "cm",
    "N/m",
    "rad",
    "deg",
    "s",
    "N",
    "sin",
    "cos",
    "tan",
    "sqrt",
    "pi",
    "g",
    "x",
    "z",
    "angle",
    "point",
    "rigid",
    "at",
    "pin",
    "slider",
    "from",
    "to",
    "centre",
    "along",
    "absolute",
    "stiffness",
    "damping",
    "parameters",
    "coordinates",
    "bodies",
    "joints",
    "springs",
    "dampers",
    "supports",
    "gravity",
    "options",
    "variants",
    "operating_point",
    "allow",
    "free_modes",
    "m",
    "k",
    "th",
    "body",
    "seat",
    "torso",
    "arm",
    "hand",
    "r#type",
    "self",
    "'a'",
    "\"s\"",
    "#",
    "[",
    "]",
    "@",
];

#[derive(Clone, Debug)]
pub enum Mutation {
    Delete(usize, usize),
    Insert(usize, usize),
    Duplicate(usize, usize),
    Swap(usize, usize),
    Number(usize, f64),
}

pub fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (any::<usize>(), 1..4usize).prop_map(|(a, n)| Mutation::Delete(a, n)),
        (any::<usize>(), any::<usize>()).prop_map(|(a, v)| Mutation::Insert(a, v)),
        (any::<usize>(), 1..8usize).prop_map(|(a, n)| Mutation::Duplicate(a, n)),
        (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Mutation::Swap(a, b)),
        (
            any::<usize>(),
            prop_oneof![
                Just(0.0),
                Just(-1.0),
                Just(1e308),
                Just(1e-300),
                -1e6..1e6f64
            ]
        )
            .prop_map(|(a, v)| Mutation::Number(a, v)),
    ]
}

/// Splits a text into crude tokens (words, numbers, punctuation) so that mutations keep it
/// close to the language.
pub fn words(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    for ch in text.chars() {
        if ch.is_alphanumeric() || ch == '_' || ch == '.' {
            cur.push(ch);
        } else {
            if !cur.is_empty() {
                out.push(std::mem::take(&mut cur));
            }
            if !ch.is_whitespace() {
                out.push(ch.to_string());
            }
        }
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

pub fn apply(mut w: Vec<String>, muts: &[Mutation]) -> String {
    for m in muts {
        let n = w.len().max(1);
        match *m {
            Mutation::Delete(a, k) => {
                let a = a % n;
                let b = (a + k).min(w.len());
                w.drain(a.min(w.len())..b);
            }
            Mutation::Insert(a, v) => w.insert(a % (w.len() + 1), VOCAB[v % VOCAB.len()].into()),
            Mutation::Duplicate(a, k) => {
                let a = a % n;
                let b = (a + k).min(w.len());
                let piece: Vec<String> = w[a.min(w.len())..b].to_vec();
                for (i, p) in piece.into_iter().enumerate() {
                    w.insert(b + i, p);
                }
            }
            Mutation::Swap(a, b) => {
                if !w.is_empty() {
                    let (a, b) = (a % w.len(), b % w.len());
                    w.swap(a, b);
                }
            }
            Mutation::Number(a, v) => {
                let nums: Vec<usize> = (0..w.len())
                    .filter(|&i| w[i].chars().next().is_some_and(|c| c.is_ascii_digit()))
                    .collect();
                if !nums.is_empty() {
                    w[nums[a % nums.len()]] = format!("{v:?}");
                }
            }
        }
    }
    w.join(" ")
}
