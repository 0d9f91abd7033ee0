//! A vehicle's signals as NumPy columns: the fields of its `gvf_sim::Sample` rows (the one list
//! of signal columns, through its `Serialize`), gathered by a serde `Serializer` that appends
//! each leaf of a row to its column, so that no Python object is made per sample.

use gvf_sim::Sample;
use gvf_sim::sample::ObstacleSample;
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use serde::Serialize;
use serde::de::value::Error;
use serde::ser::{self, Error as _, Impossible};

/// One column's values.
enum Values {
    Float(Vec<f64>),
    Int(Vec<i64>),
    Bool(Vec<bool>),
    Str(Vec<String>),
}

/// The columns of the rows serialised so far, named as `VehicleResult.signals` documents:
/// nested `{x, y}` as `m_pd_x`, `m_pd_y` and each obstacle's fields as `field[obstacle]`.
#[derive(Default)]
struct Columns {
    columns: Vec<(String, Values)>,
    /// Whether the first row, which makes the columns, is done.
    made: bool,
    /// The column of the next leaf of the row.
    next: usize,
    /// The field being serialised, the field of the nested struct it is in (`m_pd`), and the
    /// obstacle's `[name]` while in the obstacles.
    key: &'static str,
    prefix: &'static str,
    suffix: Option<String>,
}

impl Columns {
    /// The column of the next leaf (made, and named, by the first row).
    fn column(&mut self, make: fn() -> Values) -> Result<&mut Values, Error> {
        if !self.made {
            let sep = if self.prefix.is_empty() { "" } else { "_" };
            let suffix = self.suffix.as_deref().unwrap_or_default();
            let name = format!("{}{sep}{}{suffix}", self.prefix, self.key);
            self.columns.push((name, make()));
        }
        let k = self.next;
        self.next += 1;
        self.columns.get_mut(k).map(|(_, c)| c).ok_or_else(differ)
    }
}

fn differ() -> Error {
    Error::custom("the sample rows have different fields")
}

/// `serialize_bool`, ...: the value appended to its column, of the variant `$v`.
macro_rules! leaves {
    ($($name:ident($t:ty) => $v:ident;)*) => {
        $(fn $name(self, v: $t) -> Result<(), Error> {
            let Values::$v(c) = self.column(|| Values::$v(Vec::new()))? else {
                return Err(differ());
            };
            c.push(v.into());
            Ok(())
        })*
    };
}

macro_rules! unsupported {
    ($($name:ident($($arg:ty),*) -> $ok:ty;)*) => {
        $(fn $name(self, $(_: $arg),*) -> Result<$ok, Error> {
            Err(Error::custom(concat!("a sample row has no ", stringify!($name))))
        })*
    };
}

impl ser::Serializer for &mut Columns {
    type Ok = ();
    type Error = Error;
    type SerializeSeq = Self;
    type SerializeTuple = Impossible<(), Error>;
    type SerializeTupleStruct = Impossible<(), Error>;
    type SerializeTupleVariant = Impossible<(), Error>;
    type SerializeMap = Impossible<(), Error>;
    type SerializeStruct = Self;
    type SerializeStructVariant = Impossible<(), Error>;

    leaves! {
        serialize_bool(bool) => Bool;
        serialize_i64(i64) => Int;
        serialize_f64(f64) => Float;
    }
    fn serialize_str(self, v: &str) -> Result<(), Error> {
        if self.key == "name" && self.suffix.is_some() {
            // An obstacle's name: the suffix of its columns, not a column.
            self.suffix = Some(format!("[{v}]"));
            return Ok(());
        }
        let Values::Str(c) = self.column(|| Values::Str(Vec::new()))? else {
            return Err(differ());
        };
        c.push(v.to_string());
        Ok(())
    }
    fn serialize_seq(self, _: Option<usize>) -> Result<Self, Error> {
        // The obstacles (the only sequence of a row), each named by its `name`.
        self.suffix = Some(String::new());
        Ok(self)
    }
    fn serialize_struct(self, _: &'static str, _: usize) -> Result<Self, Error> {
        self.prefix = self.key;
        Ok(self)
    }
    fn serialize_some<T: ?Sized + Serialize>(self, _: &T) -> Result<(), Error> {
        Err(Error::custom("a sample row has no optional field"))
    }
    fn serialize_newtype_struct<T: ?Sized + Serialize>(
        self,
        _: &'static str,
        _: &T,
    ) -> Result<(), Error> {
        Err(Error::custom("a sample row has no newtype"))
    }
    fn serialize_newtype_variant<T: ?Sized + Serialize>(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: &T,
    ) -> Result<(), Error> {
        Err(Error::custom("a sample row has no enum"))
    }
    unsupported! {
        serialize_i8(i8) -> (); serialize_i16(i16) -> (); serialize_i32(i32) -> ();
        serialize_u8(u8) -> (); serialize_u16(u16) -> (); serialize_u32(u32) -> ();
        serialize_u64(u64) -> (); serialize_f32(f32) -> (); serialize_char(char) -> ();
        serialize_bytes(&[u8]) -> (); serialize_none() -> (); serialize_unit() -> ();
        serialize_unit_struct(&'static str) -> ();
        serialize_unit_variant(&'static str, u32, &'static str) -> ();
        serialize_tuple(usize) -> Self::SerializeTuple;
        serialize_tuple_struct(&'static str, usize) -> Self::SerializeTupleStruct;
        serialize_tuple_variant(&'static str, u32, &'static str, usize) -> Self::SerializeTupleVariant;
        serialize_map(Option<usize>) -> Self::SerializeMap;
        serialize_struct_variant(&'static str, u32, &'static str, usize) -> Self::SerializeStructVariant;
    }
}

impl ser::SerializeStruct for &mut Columns {
    type Ok = ();
    type Error = Error;
    fn serialize_field<T: ?Sized + Serialize>(
        &mut self,
        key: &'static str,
        value: &T,
    ) -> Result<(), Error> {
        self.key = key;
        value.serialize(&mut **self)
    }
    fn end(self) -> Result<(), Error> {
        self.prefix = "";
        Ok(())
    }
}

impl ser::SerializeSeq for &mut Columns {
    type Ok = ();
    type Error = Error;
    fn serialize_element<T: ?Sized + Serialize>(&mut self, value: &T) -> Result<(), Error> {
        self.key = ""; // an element is not a nested struct's field
        value.serialize(&mut **self)
    }
    fn end(self) -> Result<(), Error> {
        self.suffix = None;
        Ok(())
    }
}

/// One vehicle's signals as 1-D arrays, one entry per sample, so that
/// `pandas.DataFrame(signals)` works as is; a run without samples gives every column empty
/// (float64), with the names a row of `obstacles` would give.
pub(crate) fn signals<'py>(
    py: Python<'py>,
    samples: &[Sample],
    obstacles: &[String],
) -> PyResult<Bound<'py, PyDict>> {
    let template = [Sample {
        obstacles: (obstacles.iter())
            .map(|name| ObstacleSample {
                name: name.clone(),
                ..Default::default()
            })
            .collect(),
        ..Sample::default()
    }];
    let rows = if samples.is_empty() {
        &template[..]
    } else {
        samples
    };
    let mut cols = Columns::default();
    for row in rows {
        row.serialize(&mut cols)
            .map_err(|e| crate::errors::value_error("signals", e))?;
        (cols.made, cols.next) = (true, 0);
    }
    let (numpy, d) = (py.import("numpy")?, PyDict::new(py));
    for (name, values) in cols.columns {
        let array = match values {
            _ if samples.is_empty() => PyArray1::<f64>::zeros(py, 0, false).into_any(),
            Values::Float(v) => PyArray1::from_vec(py, v).into_any(),
            Values::Int(v) => PyArray1::from_vec(py, v).into_any(),
            Values::Bool(v) => PyArray1::from_vec(py, v).into_any(),
            Values::Str(v) => numpy.call_method1("asarray", (v,))?,
        };
        d.set_item(name, array)?;
    }
    Ok(d)
}
