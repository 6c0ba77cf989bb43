//! Structured-random scenario and formation documents (issue 7): a fixed seed, a few
//! thousand valid, wrong and broken documents built from the real names, typos of them,
//! random types and values and nested arrays. `Scenario::parse` and
//! `Formation::from_params` never panic, and every rejection is `Error::Scenario` with a
//! message and a field that is "(document)" or a path into the document.

use drillsim::model::{Formation, Params};
use drillsim::scenario::Scenario;
use drillsim::variables::VARIABLES;
use drillsim::Error;
use serde_json::{json, Map, Value};
use std::collections::BTreeSet;

/// The fuzzer's seeded generator (fastrand's wyrand) with the draws the cases need.
struct Rng(fastrand::Rng);
impl Rng {
    fn seeded(seed: u64) -> Self {
        Rng(fastrand::Rng::with_seed(seed))
    }
    fn below(&mut self, n: usize) -> usize {
        self.0.usize(..n)
    }
    fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }
    fn unit(&mut self) -> f64 {
        self.0.f64()
    }
    fn pick<'a, T>(&mut self, v: &'a [T]) -> &'a T {
        &v[self.below(v.len())]
    }
}

/// A name, or a typo of it (a character dropped, doubled, changed, or the case changed).
fn typo(r: &mut Rng, name: &str) -> String {
    typo_p(r, name, 0.2)
}

fn typo_p(r: &mut Rng, name: &str, p: f64) -> String {
    if name.is_empty() || !r.chance(p) {
        return name.to_string();
    }
    let mut c: Vec<char> = name.chars().collect();
    let k = r.below(c.len());
    match r.below(4) {
        0 => {
            c.remove(k);
        }
        1 => c.insert(k, c[k]),
        2 => c[k] = *r.pick(&['x', '.', ' ', '_', 'é']),
        _ => return name.to_uppercase(),
    }
    c.into_iter().collect()
}

fn number(r: &mut Rng, typical: f64) -> Value {
    match r.below(8) {
        0 => json!(*r.pick(&[0.0, -0.0, -1.0, 1e308, -1e308, 5e-324, 1.5, 2.0])),
        1 => json!(*r.pick(&[0i64, -1, 1, 3, 16, i64::MAX, i64::MIN, 4096])),
        2 => json!(-typical * r.unit()),
        _ => json!(typical * (0.5 + r.unit())),
    }
}

/// Any JSON value, nested up to `depth`.
fn any(r: &mut Rng, depth: u32) -> Value {
    match r.below(if depth == 0 { 4 } else { 6 }) {
        0 => Value::Null,
        1 => json!(r.chance(0.5)),
        2 => number(r, 1.0),
        3 => json!(*r.pick(&["", "x", "1", "true", "{}", "[[0,0],[1,1]]", "\u{0}"])),
        4 => Value::Array((0..r.below(4)).map(|_| any(r, depth - 1)).collect()),
        _ => {
            let mut m = Map::new();
            for _ in 0..r.below(4) {
                m.insert(typo(r, "layers"), any(r, depth - 1));
            }
            Value::Object(m)
        }
    }
}

/// A formation object: mostly well-formed, with wrong fields and values now and then.
fn formation(r: &mut Rng) -> Value {
    let mut doc = Map::new();
    if r.chance(0.7) {
        doc.insert(
            typo(r, "top"),
            if r.chance(0.8) {
                json!(r.unit() - 0.3)
            } else {
                any(r, 1)
            },
        );
    }
    if r.chance(0.5) {
        doc.insert(
            typo(r, "repeat"),
            if r.chance(0.8) {
                json!(r.chance(0.5))
            } else {
                any(r, 1)
            },
        );
    }
    if r.chance(0.95) {
        let layers: Vec<Value> = (0..r.below(5))
            .map(|_| {
                if r.chance(0.05) {
                    return any(r, 2);
                }
                let mut l = Map::new();
                for (k, typical) in [
                    ("thickness", 0.3),
                    ("epsilon", 150e6),
                    ("sigma", 150e6),
                    ("mu", 0.75),
                ] {
                    if r.chance(0.95) {
                        let v = match r.below(20) {
                            0 => any(r, 1),
                            1 | 2 => number(r, typical),
                            _ => json!(typical * (0.5 + r.unit())),
                        };
                        l.insert(typo_p(r, k, 0.03), v);
                    }
                }
                Value::Object(l)
            })
            .collect();
        doc.insert(
            typo(r, "layers"),
            if r.chance(0.95) {
                Value::Array(layers)
            } else {
                any(r, 1)
            },
        );
    }
    Value::Object(doc)
}

fn signal(r: &mut Rng, typical: f64) -> Value {
    match r.below(5) {
        0 => number(r, typical),
        1 => any(r, 2),
        _ => {
            let mut t = 0.0;
            Value::Array(
                (0..r.below(5))
                    .map(|_| {
                        t += r.unit() * 10.0 - 1.0;
                        match r.below(12) {
                            0 => any(r, 1),
                            1 => json!([t]),
                            _ => json!([t, typical * r.unit()]),
                        }
                    })
                    .collect(),
            )
        }
    }
}

fn scenario(r: &mut Rng) -> Value {
    let mut doc = Map::new();
    for key in [
        "duration",
        "output_interval",
        "window",
        "parameters",
        "inputs",
        "extra",
    ] {
        if !r.chance(0.5) {
            continue;
        }
        let value = match key {
            "duration" => number(r, 60.0),
            "output_interval" => number(r, 0.01),
            "window" => match r.below(3) {
                0 => any(r, 1),
                _ => json!([number(r, 5.0), number(r, 50.0)]),
            },
            "parameters" => {
                let mut p = Map::new();
                for _ in 0..r.below(6) {
                    let v = r.pick(VARIABLES);
                    let value = match (v.name, r.below(10)) {
                        (_, 0) => any(r, 2),
                        ("formation", k) if k < 7 => formation(r),
                        ("formation", _) => Value::String(formation(r).to_string()),
                        ("bit.profile_table", _) => json!(*r.pick(&[
                            "[[0,0],[1,1]]",
                            "[[0,0],[0.5,0.9],[1,1]]",
                            "[[0,0],[1]]",
                            "x"
                        ])),
                        ("regulator.enabled", _) => json!(r.chance(0.5)),
                        _ => {
                            let typical = 1.0 + 1e3 * r.unit();
                            number(r, typical)
                        }
                    };
                    p.insert(typo(r, v.name), value);
                }
                Value::Object(p)
            }
            "inputs" => {
                let mut p = Map::new();
                for (name, typical) in [
                    ("hookload", 420e3),
                    ("topdrive.speed", 8.0),
                    ("bit.depth", 1.0),
                ] {
                    if r.chance(0.5) {
                        p.insert(typo(r, name), signal(r, typical));
                    }
                }
                if r.chance(0.05) {
                    any(r, 2)
                } else {
                    Value::Object(p)
                }
            }
            _ => any(r, 2),
        };
        doc.insert(typo(r, key), value);
    }
    if r.chance(0.03) {
        any(r, 3)
    } else {
        Value::Object(doc)
    }
}

/// The text of a document, sometimes broken (truncated, a byte replaced, garbage after).
fn text(r: &mut Rng, v: &Value) -> String {
    let s = v.to_string();
    match r.below(12) {
        0 if !s.is_empty() => s.chars().take(r.below(s.chars().count())).collect(),
        1 => {
            let mut c: Vec<char> = s.chars().collect();
            let k = r.below(c.len().max(1));
            if k < c.len() {
                c[k] = *r.pick(&['{', '}', '[', ',', ':', '"', '1', 'e', '\\']);
            }
            c.into_iter().collect()
        }
        2 => s + *r.pick(&["}", " x", ",", " 1e400"]),
        3 => s.replace("0.", "1e400*"),
        _ => s,
    }
}

/// Every path in `v` (`a.b[2].c`), and the paths inside strings that hold JSON (the
/// formation and the profile table), with every prefix of each and the root "".
fn paths(v: &Value, here: &str, out: &mut BTreeSet<String>) {
    out.insert(here.to_string());
    let join = |k: &str| {
        if here.is_empty() {
            k.to_string()
        } else {
            format!("{here}.{k}")
        }
    };
    match v {
        Value::Object(m) => {
            for (k, x) in m {
                // Every dotted prefix of a key (`parameters.string` of `string.M_a`).
                let full = join(k);
                let mut acc = here.to_string();
                for part in k.split('.') {
                    acc = if acc.is_empty() {
                        part.to_string()
                    } else {
                        format!("{acc}.{part}")
                    };
                    out.insert(acc.clone());
                }
                paths(x, &full, out);
            }
        }
        Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                paths(x, &format!("{here}[{i}]"), out);
            }
        }
        Value::String(s) => {
            if let Ok(inner) = serde_json::from_str::<Value>(s) {
                if inner.is_object() || inner.is_array() {
                    paths(&inner, here, out);
                }
            }
        }
        _ => {}
    }
}

/// The field of a rejection must be "(document)", a path of the document, a missing
/// member of one (its parent is a path), a known top-level field (checked against the
/// others), or a parameter named by validation.
fn field_is_sound(field: &str, doc: Option<&Value>) -> bool {
    if field == "(document)" {
        return true;
    }
    let Some(doc) = doc else { return false };
    let mut known = BTreeSet::new();
    paths(doc, "", &mut known);
    if known.contains(field) {
        return true;
    }
    let parent = match field.rfind(['.', '[']) {
        Some(k) => &field[..k],
        None => "",
    };
    if known.contains(parent) && !parent.is_empty() {
        return true;
    }
    if ["duration", "output_interval", "window"].contains(&field) {
        return doc.is_object();
    }
    if let Some(name) = field.strip_prefix("parameters.") {
        // Validation names the parameter (possibly one not given, e.g. mud.density
        // against a given steel density), or a path inside a formation or profile table.
        let base = name.split(['[', ' ']).next().unwrap_or("");
        let var = VARIABLES.iter().any(|v| {
            v.name == base || name.starts_with(&format!("{}.", v.name)) && v.name == "formation"
        });
        return known.contains("parameters") && var;
    }
    false
}

fn check_rejection(what: &str, text: &str, doc: Option<&Value>, e: Error) -> String {
    match e {
        Error::Scenario { field, message } => {
            assert!(
                !field.is_empty() && !message.is_empty(),
                "{what}: empty field or message for {text}"
            );
            assert!(
                field_is_sound(&field, doc),
                "{what}: field `{field}` ({message}) is not in {text}"
            );
            field
        }
        other => panic!("{what}: not a scenario error: {other:?} for {text}"),
    }
}

#[test]
fn random_scenarios_never_panic_and_every_rejection_names_a_field_of_the_document() {
    let mut r = Rng::seeded(0x0DDB_A11C_AFE5_EED5);
    let (mut accepted, mut rejected) = (0, 0);
    let mut fields = BTreeSet::new();
    for _ in 0..4000 {
        let v = scenario(&mut r);
        let t = text(&mut r, &v);
        let doc: Option<Value> = serde_json::from_str(&t).ok();
        let result = std::panic::catch_unwind(|| Scenario::parse(&t))
            .unwrap_or_else(|_| panic!("Scenario::parse panicked on {t}"));
        match result {
            Ok(sc) => {
                accepted += 1;
                assert!(sc.params.validate().is_ok());
                assert!(sc.duration > 0.0 && sc.output_interval > 0.0);
            }
            Err(e) => {
                rejected += 1;
                let f = check_rejection("scenario", &t, doc.as_ref(), e);
                fields.insert(f.split(['.', '[']).next().unwrap().to_string());
            }
        }
    }
    eprintln!(
        "scenarios: {accepted} accepted, {rejected} rejected; {} distinct top-level fields named",
        fields.len()
    );
    assert!(
        accepted > 100 && rejected > 1000,
        "{accepted} accepted, {rejected} rejected"
    );
    assert!(
        fields.contains("parameters") && fields.contains("(document)") && fields.contains("inputs")
    );
}

#[test]
fn random_formations_never_panic_and_every_rejection_names_a_field_of_the_formation() {
    let mut r = Rng::seeded(0x0F04_A710);
    let (mut accepted, mut rejected) = (0, 0);
    for _ in 0..4000 {
        let v = if r.chance(0.05) {
            any(&mut r, 3)
        } else {
            formation(&mut r)
        };
        let t = text(&mut r, &v);
        let p = Params {
            formation: t.clone(),
            ..Params::default()
        };
        let result =
            std::panic::catch_unwind(|| Formation::from_params(&p).map(|f| f.layer_count()))
                .unwrap_or_else(|_| panic!("Formation::from_params panicked on {t}"));
        match result {
            Ok(n) => {
                accepted += 1;
                assert!(n >= 1 || t.trim().is_empty());
            }
            Err(e) => {
                rejected += 1;
                // Formation errors are rooted at `formation`: wrap the document there.
                let doc = serde_json::from_str::<Value>(&t)
                    .ok()
                    .map(|d| json!({ "formation": d }));
                let field = match e {
                    Error::Scenario { field, .. } if field == "formation" && doc.is_none() => {
                        continue
                    }
                    e => check_rejection("formation", &t, doc.as_ref(), e),
                };
                assert!(field.starts_with("formation"), "{field}");
            }
        }
    }
    eprintln!("formations: {accepted} accepted, {rejected} rejected");
    assert!(
        accepted > 200 && rejected > 1000,
        "{accepted} accepted, {rejected} rejected"
    );
}
