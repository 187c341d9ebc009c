//! Objects only: serde's derived `Deserialize` for a struct also accepts a
//! JSON array of its fields in order (`"start": []` is the default start,
//! `"timing": [8, 4, 80]` a timing), which the OpenAPI document does not
//! allow and nobody means. Struct-valued fields of the spec go through
//! these, so an array there is a type error naming the field (found by a
//! schema-driven fuzzer's negative cases).

use std::fmt;
use std::marker::PhantomData;

use serde::de::value::MapAccessDeserializer;
use serde::de::{Deserialize, Deserializer, MapAccess, SeqAccess, Visitor};

struct ObjectVisitor<T>(PhantomData<T>);

/// `TaskSpec` for `nullpath::task::spec::TaskSpec`: the name errors give.
fn short_name<T>() -> &'static str {
    let full = std::any::type_name::<T>();
    full.rsplit("::").next().unwrap_or(full)
}

impl<'de, T: Deserialize<'de>> Visitor<'de> for ObjectVisitor<T> {
    type Value = T;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "a JSON object ({})", short_name::<T>())
    }

    fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<T, A::Error> {
        T::deserialize(MapAccessDeserializer::new(map))
    }
}

/// A struct from a JSON object only.
pub(crate) fn object<'de, D: Deserializer<'de>, T: Deserialize<'de>>(d: D) -> Result<T, D::Error> {
    d.deserialize_map(ObjectVisitor(PhantomData))
}

struct OptionVisitor<T>(PhantomData<T>);

impl<'de, T: Deserialize<'de>> Visitor<'de> for OptionVisitor<T> {
    type Value = Option<T>;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "a JSON object ({}) or null", short_name::<T>())
    }

    fn visit_none<E>(self) -> Result<Option<T>, E> {
        Ok(None)
    }

    fn visit_unit<E>(self) -> Result<Option<T>, E> {
        Ok(None)
    }

    fn visit_some<D: Deserializer<'de>>(self, d: D) -> Result<Option<T>, D::Error> {
        object(d).map(Some)
    }
}

/// An optional struct: a JSON object, `null` or absent (with
/// `#[serde(default)]`).
pub(crate) fn object_opt<'de, D: Deserializer<'de>, T: Deserialize<'de>>(
    d: D,
) -> Result<Option<T>, D::Error> {
    d.deserialize_option(OptionVisitor(PhantomData))
}

/// A `T` deserialised through [`object`] (a list element, a whole body).
pub(crate) struct Object<T>(pub(crate) T);

impl<'de, T: Deserialize<'de>> Deserialize<'de> for Object<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        object(d).map(Object)
    }
}

struct ListVisitor<T>(PhantomData<T>);

impl<'de, T: Deserialize<'de>> Visitor<'de> for ListVisitor<T> {
    type Value = Vec<T>;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("an array of objects")
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Vec<T>, A::Error> {
        // No size hint: the length is the sender's to claim.
        let mut out = Vec::new();
        while let Some(Object(v)) = seq.next_element()? {
            out.push(v);
        }
        Ok(out)
    }
}

/// A list of structs, each from a JSON object only.
pub(crate) fn objects<'de, D: Deserializer<'de>, T: Deserialize<'de>>(
    d: D,
) -> Result<Vec<T>, D::Error> {
    d.deserialize_seq(ListVisitor(PhantomData))
}

#[cfg(test)]
mod tests {
    use serde::Deserialize;

    #[derive(Debug, Default, Deserialize, PartialEq)]
    #[serde(deny_unknown_fields, default)]
    struct Inner {
        a: f64,
    }

    #[derive(Debug, Deserialize, PartialEq)]
    #[serde(deny_unknown_fields)]
    struct Outer {
        #[serde(default, deserialize_with = "super::object")]
        one: Inner,
        #[serde(default, deserialize_with = "super::object_opt")]
        maybe: Option<Inner>,
        #[serde(default, deserialize_with = "super::objects")]
        many: Vec<Inner>,
    }

    #[test]
    fn objects_pass_arrays_in_their_place_fail_naming_the_field() {
        let ok: Outer =
            serde_json::from_str(r#"{"one": {"a": 1}, "maybe": null, "many": [{"a": 2}, {}]}"#)
                .unwrap();
        assert_eq!(ok.one.a, 1.0);
        assert_eq!(ok.maybe, None);
        assert_eq!(ok.many.len(), 2);
        let some: Outer = serde_json::from_str(r#"{"maybe": {"a": 3}}"#).unwrap();
        assert_eq!(some.maybe, Some(Inner { a: 3.0 }));
        for (text, field) in [
            (r#"{"one": []}"#, "one"),
            (r#"{"one": [5]}"#, "one"),
            (r#"{"maybe": [5]}"#, "maybe"),
            (r#"{"many": [[5]]}"#, "many[0]"),
        ] {
            let de = &mut serde_json::Deserializer::from_str(text);
            let e = serde_path_to_error::deserialize::<_, Outer>(de).unwrap_err();
            assert_eq!(e.path().to_string(), field, "{text}");
            assert!(
                e.inner()
                    .to_string()
                    .contains("expected a JSON object (Inner)"),
                "{text}: {e}"
            );
        }
    }
}
