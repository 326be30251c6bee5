//! A report field is a finite number or the command fails: serde_json writes NaN and ±∞ as
//! `null`, which a reader cannot tell from a missing value. [`check`] walks any `Serialize`
//! value and names the first non-finite number by its path (e.g. `frames[2].solve_ms`).

use serde::ser::{self, Serialize};
use std::fmt;

/// The path of the first non-finite number, or a serialization error message.
#[derive(Debug)]
pub struct NotFinite(pub String);

impl fmt::Display for NotFinite {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}
impl std::error::Error for NotFinite {}
impl ser::Error for NotFinite {
    fn custom<T: fmt::Display>(msg: T) -> Self {
        NotFinite(msg.to_string())
    }
}

/// `Err(path = value)` for the first NaN or infinite float in `value`.
pub fn check<T: Serialize + ?Sized>(value: &T) -> Result<(), NotFinite> {
    value.serialize(Checker {
        path: String::new(),
    })
}

struct Checker {
    path: String,
}

impl Checker {
    fn child(&self, key: impl fmt::Display) -> Checker {
        Checker {
            path: if self.path.is_empty() {
                key.to_string()
            } else {
                format!("{}.{key}", self.path)
            },
        }
    }
    fn index(&self, i: usize) -> Checker {
        Checker {
            path: format!("{}[{i}]", self.path),
        }
    }
    fn float(&self, v: f64) -> Result<(), NotFinite> {
        if v.is_finite() {
            Ok(())
        } else {
            let at = if self.path.is_empty() {
                "the value"
            } else {
                &self.path
            };
            Err(NotFinite(format!("{at} = {v}")))
        }
    }
}

/// A compound value being checked: counts elements for their index in the path.
struct Compound {
    parent: Checker,
    next: usize,
}

impl Compound {
    fn element<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), NotFinite> {
        let c = self.parent.index(self.next);
        self.next += 1;
        value.serialize(c)
    }
}

macro_rules! ok_scalars {
    ($($name:ident: $ty:ty),*) => {
        $(fn $name(self, _: $ty) -> Result<(), NotFinite> { Ok(()) })*
    };
}

impl ser::Serializer for Checker {
    type Ok = ();
    type Error = NotFinite;
    type SerializeSeq = Compound;
    type SerializeTuple = Compound;
    type SerializeTupleStruct = Compound;
    type SerializeTupleVariant = Compound;
    type SerializeMap = Compound;
    type SerializeStruct = Compound;
    type SerializeStructVariant = Compound;

    ok_scalars!(serialize_bool: bool, serialize_i8: i8, serialize_i16: i16, serialize_i32: i32,
        serialize_i64: i64, serialize_u8: u8, serialize_u16: u16, serialize_u32: u32,
        serialize_u64: u64, serialize_char: char, serialize_str: &str, serialize_bytes: &[u8]);

    fn serialize_f32(self, v: f32) -> Result<(), NotFinite> {
        self.float(v as f64)
    }
    fn serialize_f64(self, v: f64) -> Result<(), NotFinite> {
        self.float(v)
    }
    fn serialize_none(self) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_some<T: Serialize + ?Sized>(self, value: &T) -> Result<(), NotFinite> {
        value.serialize(self)
    }
    fn serialize_unit(self) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_unit_struct(self, _: &'static str) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_unit_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
    ) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_newtype_struct<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        value: &T,
    ) -> Result<(), NotFinite> {
        value.serialize(self)
    }
    fn serialize_newtype_variant<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
        value: &T,
    ) -> Result<(), NotFinite> {
        value.serialize(self.child(variant))
    }
    fn serialize_seq(self, _: Option<usize>) -> Result<Compound, NotFinite> {
        Ok(Compound {
            parent: self,
            next: 0,
        })
    }
    fn serialize_tuple(self, len: usize) -> Result<Compound, NotFinite> {
        self.serialize_seq(Some(len))
    }
    fn serialize_tuple_struct(self, _: &'static str, len: usize) -> Result<Compound, NotFinite> {
        self.serialize_seq(Some(len))
    }
    fn serialize_tuple_variant(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
        len: usize,
    ) -> Result<Compound, NotFinite> {
        self.child(variant).serialize_seq(Some(len))
    }
    fn serialize_map(self, len: Option<usize>) -> Result<Compound, NotFinite> {
        self.serialize_seq(len)
    }
    fn serialize_struct(self, _: &'static str, len: usize) -> Result<Compound, NotFinite> {
        self.serialize_seq(Some(len))
    }
    fn serialize_struct_variant(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
        len: usize,
    ) -> Result<Compound, NotFinite> {
        self.child(variant).serialize_seq(Some(len))
    }
}

impl ser::SerializeSeq for Compound {
    type Ok = ();
    type Error = NotFinite;
    fn serialize_element<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), NotFinite> {
        self.element(value)
    }
    fn end(self) -> Result<(), NotFinite> {
        Ok(())
    }
}
impl ser::SerializeTuple for Compound {
    type Ok = ();
    type Error = NotFinite;
    fn serialize_element<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), NotFinite> {
        self.element(value)
    }
    fn end(self) -> Result<(), NotFinite> {
        Ok(())
    }
}
impl ser::SerializeTupleStruct for Compound {
    type Ok = ();
    type Error = NotFinite;
    fn serialize_field<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), NotFinite> {
        self.element(value)
    }
    fn end(self) -> Result<(), NotFinite> {
        Ok(())
    }
}
impl ser::SerializeTupleVariant for Compound {
    type Ok = ();
    type Error = NotFinite;
    fn serialize_field<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), NotFinite> {
        self.element(value)
    }
    fn end(self) -> Result<(), NotFinite> {
        Ok(())
    }
}
impl ser::SerializeMap for Compound {
    type Ok = ();
    type Error = NotFinite;
    fn serialize_key<T: Serialize + ?Sized>(&mut self, _: &T) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_value<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), NotFinite> {
        self.element(value)
    }
    fn end(self) -> Result<(), NotFinite> {
        Ok(())
    }
}
impl ser::SerializeStruct for Compound {
    type Ok = ();
    type Error = NotFinite;
    fn serialize_field<T: Serialize + ?Sized>(
        &mut self,
        key: &'static str,
        value: &T,
    ) -> Result<(), NotFinite> {
        value.serialize(self.parent.child(key))
    }
    fn end(self) -> Result<(), NotFinite> {
        Ok(())
    }
}
impl ser::SerializeStructVariant for Compound {
    type Ok = ();
    type Error = NotFinite;
    fn serialize_field<T: Serialize + ?Sized>(
        &mut self,
        key: &'static str,
        value: &T,
    ) -> Result<(), NotFinite> {
        value.serialize(self.parent.child(key))
    }
    fn end(self) -> Result<(), NotFinite> {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(serde::Serialize)]
    struct Frame {
        t: f64,
        note: Option<f64>,
    }
    #[derive(serde::Serialize)]
    struct Report {
        total: f64,
        frames: Vec<Frame>,
    }

    #[test]
    fn names_the_first_non_finite_number_and_accepts_missing_values() {
        let mut r = Report {
            total: 1.0,
            frames: vec![
                Frame { t: 0.0, note: None },
                Frame {
                    t: 1.0,
                    note: Some(2.0),
                },
            ],
        };
        assert!(check(&r).is_ok());
        r.frames[1].t = f64::NAN;
        assert_eq!(check(&r).unwrap_err().0, "frames[1].t = NaN");
        r.frames[1].t = 0.5;
        r.frames[0].note = Some(f64::INFINITY);
        assert_eq!(check(&r).unwrap_err().0, "frames[0].note = inf");
    }
}
