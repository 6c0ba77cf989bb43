//! JSON documents read strictly: as `serde_json` reads them, but a key given twice in one
//! object is an error naming the key (serde_json's own `Value` keeps the last silently,
//! so a scenario with two `hookload`s would run one of them without a word).

use serde::de::{self, DeserializeSeed, MapAccess, SeqAccess, Visitor};
use serde_json::{Map, Value};
use std::fmt;

/// Parses `text` as one JSON value; a duplicate key is an error ("duplicate key `name`",
/// with serde_json's line and column), as is anything serde_json refuses.
pub fn parse(text: &str) -> Result<Value, serde_json::Error> {
    let mut de = serde_json::Deserializer::from_str(text);
    let value = Strict.deserialize(&mut de)?;
    de.end()?;
    Ok(value)
}

/// A JSON value whose objects may not repeat a key.
struct Strict;

impl<'de> DeserializeSeed<'de> for Strict {
    type Value = Value;
    fn deserialize<D: de::Deserializer<'de>>(self, d: D) -> Result<Value, D::Error> {
        d.deserialize_any(self)
    }
}

impl<'de> Visitor<'de> for Strict {
    type Value = Value;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a JSON value")
    }
    fn visit_bool<E>(self, b: bool) -> Result<Value, E> {
        Ok(Value::Bool(b))
    }
    fn visit_i64<E>(self, x: i64) -> Result<Value, E> {
        Ok(Value::from(x))
    }
    fn visit_u64<E>(self, x: u64) -> Result<Value, E> {
        Ok(Value::from(x))
    }
    fn visit_f64<E>(self, x: f64) -> Result<Value, E> {
        Ok(Value::from(x))
    }
    fn visit_str<E>(self, s: &str) -> Result<Value, E> {
        Ok(Value::String(s.to_string()))
    }
    fn visit_string<E>(self, s: String) -> Result<Value, E> {
        Ok(Value::String(s))
    }
    fn visit_unit<E>(self) -> Result<Value, E> {
        Ok(Value::Null)
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Value, A::Error> {
        let mut items = Vec::new();
        while let Some(v) = seq.next_element_seed(Strict)? {
            items.push(v);
        }
        Ok(Value::Array(items))
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Value, A::Error> {
        let mut out = Map::new();
        while let Some(key) = map.next_key::<String>()? {
            if out.contains_key(&key) {
                return Err(de::Error::custom(format!("duplicate key `{key}`")));
            }
            let value = map.next_value_seed(Strict)?;
            out.insert(key, value);
        }
        Ok(Value::Object(out))
    }
}

#[cfg(test)]
mod tests {
    use super::parse;

    /// The same values as serde_json's reader, every float to the bit; a repeated key
    /// refused with its name at any depth; a key repeated in different objects is fine.
    #[test]
    fn duplicates_are_refused_and_everything_else_reads_as_serde_json_does() {
        for text in [
            r#"{"a": [1, -2, 3.5e-300, 1.7976931348623157e308, true, null, "x"], "b": {"c": {}}}"#,
            r#"{"a": {"k": 1}, "b": {"k": 2}}"#,
            "0.1",
            "[]",
        ] {
            let strict = parse(text).unwrap();
            let loose: serde_json::Value = serde_json::from_str(text).unwrap();
            assert_eq!(strict, loose, "{text}");
        }
        for (text, key) in [
            (r#"{"duration": 1, "duration": 2}"#, "duration"),
            (r#"{"inputs": {"hookload": 1, "hookload": 2}}"#, "hookload"),
            (r#"[{"layers": [{"mu": 1, "mu": 1}]}]"#, "mu"),
        ] {
            let e = parse(text).unwrap_err().to_string();
            assert!(e.contains(&format!("duplicate key `{key}`")), "{e}");
        }
        assert!(parse("{} x").is_err());
    }
}
