//! The scene parser never panics (issue 10): random text, TOML-shaped random text, byte-level
//! mutations of the real `configs/*.toml` and value-level mutations of them (a leaf replaced by
//! a value of any type, including NaN, ±∞, huge, negative and empty ones; a key removed or
//! added) always give `Ok` or a typed [`SceneError`] whose message starts with the file name.
//!
//! 256 cases per property by default; `PROPTEST_CASES=100000 cargo test --release -p pfsph-io
//! --test fuzz_scene` runs a longer campaign.

use pfsph_io::scene::{SceneError, parse};
use proptest::prelude::*;
use std::path::{Path, PathBuf};

/// Cases per property: `PROPTEST_CASES`, or 256 (the bounded run in CI).
fn config() -> ProptestConfig {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(256);
    ProptestConfig {
        cases,
        // The shrinker has little to gain on text and would dominate a failing run.
        max_shrink_iters: 2048,
        ..ProptestConfig::default()
    }
}

const FILE: &str = "fuzz/scene.toml";

/// The real scenes, as text.
fn configs() -> &'static [(PathBuf, String)] {
    static CONFIGS: std::sync::OnceLock<Vec<(PathBuf, String)>> = std::sync::OnceLock::new();
    CONFIGS.get_or_init(|| {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../configs");
        let mut v: Vec<(PathBuf, String)> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|x| x == "toml"))
            .map(|p| {
                let t = std::fs::read_to_string(&p).unwrap();
                (p, t)
            })
            .collect();
        v.sort();
        assert!(v.len() >= 5, "configs/ has too few scenes: {}", v.len());
        v
    })
}

/// Parses `text`; panics (failing the property) only on a panic inside `parse` or on an error
/// that does not name the file.
fn check(text: &str) -> Result<(), TestCaseError> {
    match parse(text, Path::new(FILE)) {
        Ok(loaded) => {
            let _ = loaded.name();
        }
        Err(e) => {
            let msg = e.to_string();
            prop_assert!(
                msg.starts_with(&format!("{FILE}: ")),
                "the error does not name the file: {msg}"
            );
            prop_assert!(
                matches!(e, SceneError::Parse { .. } | SceneError::Invalid { .. }),
                "unexpected error kind: {msg}"
            );
            let _ = e.key();
        }
    }
    Ok(())
}

/// Keys, section names and words of the scene format, to make random text reach past the
/// TOML syntax into the deserialiser and the validator.
const WORDS: &[&str] = &[
    "version",
    "name",
    "body_force",
    "domain",
    "min",
    "max",
    "periodic",
    "resolution",
    "dx",
    "h_over_dx",
    "kernel",
    "viscosity_mean",
    "geometry",
    "walls",
    "fluid",
    "density",
    "viscosity",
    "eos",
    "interface",
    "sigma",
    "theta_deg",
    "wetting",
    "nonwetting",
    "region",
    "shape",
    "rectangle",
    "circle",
    "half_plane",
    "center",
    "radius",
    "point",
    "normal",
    "time",
    "end",
    "max_steps",
    "time_step",
    "acoustic",
    "viscous",
    "force",
    "fixed",
    "output",
    "every",
    "formats",
    "hdf5",
    "vtk",
    "png",
    "series_every_steps",
    "checkpoint_every_steps",
    "validation",
    "kind",
    "poiseuille",
    "couette",
    "tolerance_steady",
    "sound",
    "velocity",
    "inflow",
    "drainage",
    "image",
    "pixel_size",
    "y-",
    "y+",
    "x-",
    "x+",
    "w",
    "n",
    "quintic",
    "harmonic",
    "arithmetic",
    "linear",
    "tait",
    "capillary_number",
    "viscosity_ratio",
];

/// A TOML-ish scalar: valid literals of every type, and near-misses.
fn scalar() -> impl Strategy<Value = String> {
    prop_oneof![
        any::<f64>().prop_map(|x| format!("{x:?}")),
        any::<i64>().prop_map(|x| x.to_string()),
        prop::sample::select(vec![
            "0",
            "-0.0",
            "1e308",
            "1e-320",
            "-1",
            "nan",
            "inf",
            "-inf",
            "+inf",
            "true",
            "false",
            "\"\"",
            "[]",
            "{}",
            "[[]]",
            "1979-05-27",
            "0x10",
            "1_000",
            "1e",
            "\"\\u0000\"",
            "'''",
            "\"\"\"",
            "[1, \"a\"]",
            "{a = 1}",
        ])
        .prop_map(str::to_string),
        prop::sample::select(WORDS).prop_map(|w| format!("\"{w}\"")),
        prop::collection::vec(any::<f64>(), 0..4).prop_map(|v| format!("{v:?}")),
        "[ -~]{0,12}",
    ]
}

/// One TOML-ish line.
fn line() -> impl Strategy<Value = String> {
    let key = prop::sample::select(WORDS);
    prop_oneof![
        4 => (key.clone(), scalar()).prop_map(|(k, v)| format!("{k} = {v}")),
        1 => key.clone().prop_map(|k| format!("[{k}]")),
        1 => key.clone().prop_map(|k| format!("[[{k}]]")),
        1 => (key.clone(), key.clone(), scalar()).prop_map(|(a, b, v)| format!("{a}.{b} = {v}")),
        1 => "[ -~]{0,30}",
    ]
}

/// A scene-like document: usually `version = 1` first, then random lines.
fn toml_ish() -> impl Strategy<Value = String> {
    (
        prop::sample::select(vec![
            "version = 1\n",
            "",
            "version = 2\n",
            "version = \"1\"\n",
        ]),
        prop::collection::vec(line(), 0..40),
    )
        .prop_map(|(head, lines)| format!("{head}{}\n", lines.join("\n")))
}

/// A byte-level edit of a text.
#[derive(Debug, Clone)]
enum Edit {
    Delete(usize, usize),
    Insert(usize, String),
    Replace(usize, u8),
    DuplicateLine(usize),
    SwapLines(usize, usize),
    Truncate(usize),
}

fn edit() -> impl Strategy<Value = Edit> {
    prop_oneof![
        (any::<usize>(), 1usize..40).prop_map(|(a, n)| Edit::Delete(a, n)),
        (any::<usize>(), prop_oneof![line(), scalar(), "\\PC{0,8}"])
            .prop_map(|(a, s)| Edit::Insert(a, s)),
        (any::<usize>(), any::<u8>()).prop_map(|(a, b)| Edit::Replace(a, b)),
        any::<usize>().prop_map(Edit::DuplicateLine),
        (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Edit::SwapLines(a, b)),
        any::<usize>().prop_map(Edit::Truncate),
    ]
}

fn apply(text: &str, e: &Edit) -> String {
    let mut b = text.as_bytes().to_vec();
    let n = b.len().max(1);
    match e {
        Edit::Delete(a, len) => {
            let a = a % n;
            let end = (a + len).min(b.len());
            if a < end {
                b.drain(a..end);
            }
        }
        Edit::Insert(a, s) => {
            let a = a % (b.len() + 1);
            b.splice(a..a, s.bytes());
        }
        Edit::Replace(a, v) => {
            if !b.is_empty() {
                let k = a % b.len();
                b[k] = *v;
            }
        }
        Edit::DuplicateLine(a) | Edit::SwapLines(a, _) => {
            let t = String::from_utf8_lossy(&b).into_owned();
            let mut lines: Vec<&str> = t.lines().collect();
            if !lines.is_empty() {
                let i = a % lines.len();
                if let Edit::SwapLines(_, c) = e {
                    let j = c % lines.len();
                    lines.swap(i, j);
                } else {
                    lines.insert(i, lines[i]);
                }
            }
            return lines.join("\n");
        }
        Edit::Truncate(a) => b.truncate(a % n),
    }
    String::from_utf8_lossy(&b).into_owned()
}

/// A replacement for one value of a real scene.
fn any_value() -> impl Strategy<Value = toml::Value> {
    use toml::Value as V;
    let leaf = prop_oneof![
        any::<f64>().prop_map(V::Float),
        prop::sample::select(vec![
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            0.0,
            -0.0,
            -1.0,
            1e-300,
            1e300,
            f64::MAX,
            f64::MIN_POSITIVE,
            1e-12,
            1e12,
        ])
        .prop_map(V::Float),
        any::<i64>().prop_map(V::Integer),
        prop::sample::select(vec![0i64, -1, 1, 2, 3, 4, i64::MAX, i64::MIN]).prop_map(V::Integer),
        any::<bool>().prop_map(V::Boolean),
        prop::sample::select(WORDS).prop_map(|w| V::String(w.to_string())),
        "\\PC{0,12}".prop_map(V::String),
    ];
    leaf.prop_recursive(2, 8, 4, |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 0..4).prop_map(toml::Value::Array),
            prop::collection::btree_map(prop::sample::select(WORDS), inner, 0..3).prop_map(|m| {
                toml::Value::Table(m.into_iter().map(|(k, v)| (k.to_string(), v)).collect())
            }),
        ]
    })
}

/// Every leaf path of a TOML value (keys and array indices).
fn leaves(v: &toml::Value, path: &mut Vec<String>, out: &mut Vec<Vec<String>>) {
    match v {
        toml::Value::Table(t) => {
            for (k, x) in t {
                path.push(k.clone());
                out.push(path.clone());
                leaves(x, path, out);
                path.pop();
            }
        }
        toml::Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                path.push(i.to_string());
                out.push(path.clone());
                leaves(x, path, out);
                path.pop();
            }
        }
        _ => {}
    }
}

fn at<'a>(v: &'a mut toml::Value, path: &[String]) -> Option<&'a mut toml::Value> {
    let mut cur = v;
    for p in path {
        cur = match cur {
            toml::Value::Table(t) => t.get_mut(p)?,
            toml::Value::Array(a) => a.get_mut(p.parse::<usize>().ok()?)?,
            _ => return None,
        };
    }
    Some(cur)
}

#[derive(Debug, Clone)]
enum ValueEdit {
    /// A leaf replaced by a value of the same type (to reach the validator's range checks).
    Retype(usize, f64, i64, &'static str),
    Set(usize, toml::Value),
    Remove(usize),
    Add(usize, &'static str, toml::Value),
}

fn value_edit() -> impl Strategy<Value = ValueEdit> {
    let float = prop_oneof![
        any::<f64>(),
        prop::sample::select(vec![
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            0.0,
            -0.0,
            -1.0,
            1e-300,
            1e300,
            1e-12,
            1e12,
            0.5,
            2.0,
            180.0,
            -90.0,
        ]),
        (-10.0f64..10.0).prop_map(|m| m * 1e-5),
    ];
    let int = prop_oneof![
        any::<i64>(),
        prop::sample::select(vec![0i64, -1, 1, 2, 3, 4, 1_000_000_000_000, i64::MAX]),
    ];
    prop_oneof![
        6 => (any::<usize>(), float, int, prop::sample::select(WORDS))
            .prop_map(|(a, f, i, w)| ValueEdit::Retype(a, f, i, w)),
        4 => (any::<usize>(), any_value()).prop_map(|(a, v)| ValueEdit::Set(a, v)),
        1 => any::<usize>().prop_map(ValueEdit::Remove),
        1 => (any::<usize>(), prop::sample::select(WORDS), any_value())
            .prop_map(|(a, k, v)| ValueEdit::Add(a, k, v)),
    ]
}

fn apply_value(doc: &mut toml::Value, e: &ValueEdit) {
    let mut paths = Vec::new();
    leaves(doc, &mut Vec::new(), &mut paths);
    if paths.is_empty() {
        return;
    }
    match e {
        ValueEdit::Retype(a, f, i, w) => {
            if let Some(x) = at(doc, &paths[a % paths.len()]) {
                match x {
                    toml::Value::Float(v) => *v = *f,
                    toml::Value::Integer(v) => *v = *i,
                    toml::Value::String(v) => *v = w.to_string(),
                    toml::Value::Boolean(v) => *v = !*v,
                    toml::Value::Array(v) => {
                        v.pop();
                    }
                    _ => {}
                }
            }
        }
        ValueEdit::Set(a, v) => {
            if let Some(x) = at(doc, &paths[a % paths.len()]) {
                *x = v.clone();
            }
        }
        ValueEdit::Remove(a) => {
            let p = &paths[a % paths.len()];
            let (last, parent) = p.split_last().unwrap();
            match at(doc, parent) {
                Some(toml::Value::Table(t)) => {
                    t.remove(last);
                }
                Some(toml::Value::Array(arr)) => {
                    if let Ok(i) = last.parse::<usize>()
                        && i < arr.len()
                    {
                        arr.remove(i);
                    }
                }
                _ => {}
            }
        }
        ValueEdit::Add(a, k, v) => {
            let p = &paths[a % paths.len()];
            if let Some(toml::Value::Table(t)) = at(doc, &p[..p.len() - 1]) {
                t.insert(k.to_string(), v.clone());
            }
        }
    }
}

#[test]
fn every_real_config_parses() {
    // The mutations start from valid scenes.
    for (path, text) in configs() {
        parse(text, path).unwrap_or_else(|e| panic!("{e}"));
    }
}

#[test]
fn known_hostile_inputs_give_typed_errors() {
    for text in [
        "",
        "\u{0}",
        "version = 1",
        "version = 1\n[domain]\nmin = [nan, nan]\nmax = [inf, inf]\n",
        "version = 1\n[resolution]\ndx = -0.0\n",
        "version = 9223372036854775807\n",
        "version = 1\n[[fluid]]\n[[fluid]]\n[[fluid]]\n",
        "version = 1\n[output]\nseries_every_steps = 0\n",
        &"[".repeat(10_000),
        &format!("version = 1\nname = \"{}\"\n", "x".repeat(100_000)),
    ] {
        assert!(parse(text, Path::new(FILE)).is_err(), "{text:.60}");
        check(text).unwrap();
    }
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn arbitrary_text_never_panics(text in "\\PC{0,400}") {
        check(&text)?;
    }

    #[test]
    fn arbitrary_bytes_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..600)) {
        check(&String::from_utf8_lossy(&bytes))?;
    }

    #[test]
    fn toml_shaped_text_never_panics(text in toml_ish()) {
        check(&text)?;
    }

    #[test]
    fn mutated_configs_never_panic(
        which in any::<usize>(),
        edits in prop::collection::vec(edit(), 1..6),
    ) {
        let (_, base) = &configs()[which % configs().len()];
        let mut text = base.clone();
        for e in &edits {
            text = apply(&text, e);
        }
        check(&text)?;
    }

    #[test]
    fn configs_with_mutated_values_never_panic(
        which in any::<usize>(),
        edits in prop::collection::vec(value_edit(), 1..4),
    ) {
        let (_, base) = &configs()[which % configs().len()];
        let mut doc: toml::Value = toml::from_str(base).unwrap();
        for e in &edits {
            apply_value(&mut doc, e);
        }
        // Values TOML cannot write (e.g. a table inside an array after a value) are skipped.
        if let Ok(text) = toml::to_string(&doc) {
            check(&text)?;
        }
    }
}

#[test]
fn value_mutations_reach_the_deserialiser_and_the_validator() {
    // The fuzzer is only worth its time if mutated scenes get past the TOML syntax: classify
    // a fixed-seed sample of value mutations by where they stop.
    use proptest::strategy::ValueTree;
    let mut runner = proptest::test_runner::TestRunner::deterministic();
    let strategy = (any::<usize>(), prop::collection::vec(value_edit(), 1..3));
    let (mut ok, mut parse_errors, mut invalid) = (0, 0, 0);
    for _ in 0..400 {
        let (which, edits) = strategy.new_tree(&mut runner).unwrap().current();
        let (_, base) = &configs()[which % configs().len()];
        let mut doc: toml::Value = toml::from_str(base).unwrap();
        for e in &edits {
            apply_value(&mut doc, e);
        }
        let Ok(text) = toml::to_string(&doc) else {
            continue;
        };
        match parse(&text, Path::new(FILE)) {
            Ok(_) => ok += 1,
            Err(SceneError::Parse { .. }) => parse_errors += 1,
            Err(SceneError::Invalid { .. }) => invalid += 1,
            Err(e) => panic!("{e}"),
        }
    }
    eprintln!("ok {ok}, type/key errors {parse_errors}, validation errors {invalid}");
    assert!(
        ok >= 10 && parse_errors >= 40 && invalid >= 40,
        "ok {ok}, type/key errors {parse_errors}, validation errors {invalid}"
    );
}
