//! serde helpers for the wire formats, below every layer that reads JSON.

use serde::de::{Deserializer, Error, Visitor};
use std::fmt;
use std::marker::PhantomData;

/// An unsigned integer that also comes as an integral JSON float (`500.0`):
/// JSON has one number type and JSON Schema's `integer` includes `500.0`,
/// which serde's derived `usize` / `u64` refuse.
pub(crate) fn uint<'de, D, T>(d: D) -> Result<T, D::Error>
where
    D: Deserializer<'de>,
    T: TryFrom<u64>,
{
    struct V<T>(PhantomData<T>);
    impl<T: TryFrom<u64>> Visitor<'_> for V<T> {
        type Value = T;

        fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
            f.write_str("a non-negative integer")
        }

        fn visit_u64<E: Error>(self, v: u64) -> Result<T, E> {
            T::try_from(v).map_err(|_| E::custom("integer out of range"))
        }

        fn visit_i64<E: Error>(self, v: i64) -> Result<T, E> {
            u64::try_from(v)
                .map_err(|_| E::custom("must be >= 0"))
                .and_then(|v| self.visit_u64(v))
        }

        fn visit_f64<E: Error>(self, v: f64) -> Result<T, E> {
            // 2^64 is the first float past u64::MAX.
            if v.fract() == 0.0 && (0.0..18_446_744_073_709_551_616.0).contains(&v) {
                self.visit_u64(v as u64)
            } else {
                Err(E::custom("must be a non-negative integer"))
            }
        }
    }
    d.deserialize_any(V(PhantomData))
}

/// Triangles as vertex-index triples, whose indices may come as integral
/// floats as in [`uint`]; absent is `None`.
pub(crate) fn opt_index_triples<'de, D>(d: D) -> Result<Option<Vec<[u32; 3]>>, D::Error>
where
    D: Deserializer<'de>,
{
    #[derive(serde::Deserialize)]
    struct Index(#[serde(deserialize_with = "uint")] u32);
    let v: Option<Vec<[Index; 3]>> = serde::Deserialize::deserialize(d)?;
    Ok(v.map(|v| v.into_iter().map(|[a, b, c]| [a.0, b.0, c.0]).collect()))
}

#[cfg(test)]
mod tests {
    #[derive(serde::Deserialize)]
    struct S {
        #[serde(deserialize_with = "super::uint")]
        n: usize,
        #[serde(deserialize_with = "super::uint")]
        m: u32,
    }

    #[derive(serde::Deserialize)]
    struct M {
        #[serde(default, deserialize_with = "super::opt_index_triples")]
        triangles: Option<Vec<[u32; 3]>>,
    }

    #[test]
    fn triangle_indices_may_be_integral_floats() {
        let m: M = serde_json::from_str(r#"{"triangles": [[0, 1.0, 2], [2.0, 3, 4e0]]}"#).unwrap();
        assert_eq!(m.triangles, Some(vec![[0, 1, 2], [2, 3, 4]]));
        assert_eq!(serde_json::from_str::<M>("{}").unwrap().triangles, None);
        for bad in [
            r#"{"triangles": [[0, 1.5, 2]]}"#,
            r#"{"triangles": [[0, -1, 2]]}"#,
            r#"{"triangles": [[0, 1]]}"#,
            r#"{"triangles": [[0, 1, 4294967296]]}"#,
        ] {
            assert!(serde_json::from_str::<M>(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn integral_floats_are_integers_others_are_refused() {
        let s: S = serde_json::from_str(r#"{"n": 3244.0, "m": 7}"#).unwrap();
        assert_eq!((s.n, s.m), (3244, 7));
        for bad in [
            r#"{"n": 1.5, "m": 1}"#,
            r#"{"n": -1, "m": 1}"#,
            r#"{"n": 1, "m": 4294967296}"#,
            r#"{"n": 1e300, "m": 1}"#,
            r#"{"n": "1", "m": 1}"#,
        ] {
            assert!(serde_json::from_str::<S>(bad).is_err(), "{bad}");
        }
    }
}
