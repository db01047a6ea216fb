//! The tables of rhgame's files as Python columns: each column of
//! [`rhgame::format`] by name, with the name of its type and one Python
//! value per row, so that the Python half casts every column by the type
//! the file format gives it (`python/rhgame/_api.py`).

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use rhgame::format::{Column, Value};

use crate::scenario::energy_float;

/// One value as Python holds it: an `int`, a `float` (energies too, and no
/// negative zero, as in the CSV), a `bool` or a `str`.
fn value<'py>(py: Python<'py>, value: &Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match value {
        Value::Integer(i) => i.into_pyobject(py)?.into_any(),
        Value::Float(v) => (v + 0.0).into_pyobject(py)?.into_any(),
        Value::Decimal(e) => energy_float(*e).into_pyobject(py)?.into_any(),
        Value::Bool(b) => b.into_pyobject(py)?.to_owned().into_any(),
        Value::Text(s) | Value::EdgeSet(s) => s.into_pyobject(py)?.into_any(),
    })
}

/// The columns as a dict, in order: name -> (type name, list of values).
pub fn table<'py, 'a>(
    py: Python<'py>,
    columns: impl IntoIterator<Item = (&'a Column, Vec<&'a Value>)>,
) -> PyResult<Bound<'py, PyDict>> {
    let dict = PyDict::new(py);
    for (column, values) in columns {
        let list = PyList::empty(py);
        for v in values {
            list.append(value(py, v)?)?;
        }
        dict.set_item(column.name.as_ref(), (column.ty.name(), list))?;
    }
    Ok(dict)
}
