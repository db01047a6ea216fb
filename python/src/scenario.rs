//! `rhgame.Scenario`: a checked scenario (the parameters of the paper's
//! Secs. 2-4), read from a TOML file or text or built from a dict, with the
//! library's checks and messages.
//!
//! A scenario keeps the TOML table it was read from, so that
//! [`PyScenario::replace`] can set keys and check the result again, and
//! [`PyScenario::to_toml`] can write it out.

use std::path::PathBuf;
use std::sync::Arc;

use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString};
use rhgame::Scenario;

use crate::errors;
use crate::values;

/// Where a scenario or sweep comes from.
pub enum Source {
    /// A file, with its name as given.
    Path(PathBuf, String),
    /// TOML text.
    Text(String),
}

impl Source {
    /// A str that contains a newline or `=` is TOML text; any other str,
    /// and any `os.PathLike`, names a file.
    pub fn of(value: &Bound<'_, PyAny>) -> PyResult<Self> {
        if let Ok(s) = value.cast::<PyString>() {
            let s = s.to_string();
            if s.contains('\n') || s.contains('=') {
                return Ok(Source::Text(s));
            }
            return Ok(Source::Path(PathBuf::from(&s), s));
        }
        if value.hasattr("__fspath__")? {
            let path: PathBuf = value.extract()?;
            let shown = path.display().to_string();
            return Ok(Source::Path(path, shown));
        }
        Err(PyTypeError::new_err(format!(
            "expected a file path (str or os.PathLike) or TOML text, found {}",
            value.get_type().name()?
        )))
    }
}

/// A scenario message without the " (line N)" that points into TOML text
/// generated from a dict, where it means nothing to the caller.
fn without_line(message: &str) -> String {
    if let Some(start) = message.rfind(" (line ") {
        let rest = &message[start + 7..];
        if rest.strip_suffix(')').is_some_and(|n| !n.is_empty() && n.bytes().all(|b| b.is_ascii_digit())) {
            return message[..start].to_string();
        }
    }
    message.to_string()
}

/// Checks a table as a scenario named `file` (the table was not written
/// by the user, so messages carry no line numbers).
fn check_table(table: toml::Table, file: &str) -> PyResult<PyScenario> {
    let text = toml::to_string(&table).map_err(|e| errors::scenario_error(file, None, &e.to_string()))?;
    match Scenario::from_toml_str(&text, file) {
        Ok(scenario) => Ok(PyScenario { scenario: Arc::new(scenario), file: file.to_string(), table }),
        Err(err) => Err(errors::scenario_error(&err.file, err.key.as_deref(), &without_line(&err.message))),
    }
}

/// A rolling-horizon game scenario, checked: a connected graph with
/// weights summing below one per agent, 1 <= T <= h, exact energies.
#[pyclass(frozen, module = "rhgame", name = "Scenario")]
pub struct PyScenario {
    /// The checked scenario.
    pub scenario: Arc<Scenario>,
    /// The file it came from as given (`<input>` for text, `<dict>` for a dict).
    pub file: String,
    /// The TOML table it was checked from.
    table: toml::Table,
}

impl PyScenario {
    /// The scenario read from `source`; text is named `name` (default `<input>`).
    pub fn load(source: Source, name: Option<String>) -> PyResult<Self> {
        let (text, file) = match source {
            Source::Path(path, shown) => match std::fs::read_to_string(&path) {
                Ok(text) => (text, name.unwrap_or(shown)),
                // The library words the error.
                Err(_) => {
                    return Err(match Scenario::load(&path) {
                        Err(err) => errors::from_scenario(&err),
                        Ok(_) => errors::scenario_error(&shown, None, "cannot read scenario file"),
                    });
                }
            },
            Source::Text(text) => (text, name.unwrap_or_else(|| "<input>".to_string())),
        };
        let scenario = Scenario::from_toml_str(&text, &file).map_err(|e| errors::from_scenario(&e))?;
        let table = text.parse::<toml::Table>().map_err(|e| errors::scenario_error(&file, None, &e.to_string()))?;
        Ok(PyScenario { scenario: Arc::new(scenario), file, table })
    }
}

#[pymethods]
impl PyScenario {
    /// Reads a scenario from a TOML file (a path) or from TOML text.
    #[staticmethod]
    #[pyo3(signature = (source, *, name = None))]
    fn from_toml(source: &Bound<'_, PyAny>, name: Option<String>) -> PyResult<Self> {
        Self::load(Source::of(source)?, name)
    }

    /// Builds a scenario from a dict with the sections of a scenario file.
    #[staticmethod]
    #[pyo3(signature = (data, *, name = None))]
    fn from_dict(data: &Bound<'_, PyAny>, name: Option<String>) -> PyResult<Self> {
        let file = name.unwrap_or_else(|| "<dict>".to_string());
        let table = values::table(data, "").map_err(|bad| {
            let key = (!bad.key.is_empty()).then_some(bad.key.as_str());
            errors::scenario_error(&file, key, &bad.message)
        })?;
        check_table(table, &file)
    }

    /// The scenario as TOML text.
    fn to_toml(&self) -> PyResult<String> {
        toml::to_string(&self.table).map_err(|e| errors::scenario_error(&self.file, None, &e.to_string()))
    }

    /// The scenario as a dict of sections (the schema of scenario files).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        values::to_python(py, &toml::Value::Table(self.table.clone()))
    }

    /// A new scenario with dotted keys set (`None` removes a key), checked.
    #[pyo3(signature = (**values))]
    fn replace(&self, values: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let mut table = self.table.clone();
        let fail = |key: &str, message: &str| errors::scenario_error(&self.file, Some(key), message);
        for (k, v) in values.into_iter().flat_map(PyDictMethods::iter) {
            let key: String = k.extract()?;
            rhgame::scenario::check_key(&key).map_err(|m| fail(&key, &m))?;
            let (section, name) = key.split_once('.').unwrap_or((key.as_str(), ""));
            if v.is_none() {
                if let Some(toml::Value::Table(t)) = table.get_mut(section) {
                    t.remove(name);
                }
                continue;
            }
            let value = values::to_toml(&v, &key).map_err(|bad| fail(&bad.key, &bad.message))?;
            let entry = table.entry(section.to_string()).or_insert_with(|| toml::Value::Table(toml::Table::new()));
            if let toml::Value::Table(t) = entry {
                t.insert(name.to_string(), value);
            }
        }
        check_table(table, &self.file)
    }

    /// The file the scenario was read from, as given (`<input>` for text,
    /// `<dict>` for a dict, unless named).
    #[getter]
    fn file(&self) -> &str {
        &self.file
    }

    /// Number of agents n.
    #[getter]
    fn n(&self) -> usize {
        self.scenario.model.graph.n()
    }

    /// Number of edges m.
    #[getter]
    fn m(&self) -> usize {
        self.scenario.model.graph.m()
    }

    /// The edges e_0..e_{m-1} as 1-based pairs (i, j), i < j.
    #[getter]
    fn edges(&self) -> Vec<(usize, usize)> {
        self.scenario.model.graph.edges().iter().map(|&(i, j)| (i + 1, j + 1)).collect()
    }

    /// The weights a_ij, one per edge, in edge order.
    #[getter]
    fn weights(&self) -> Vec<f64> {
        self.scenario.model.graph.weights().to_vec()
    }

    /// The initial states x[0].
    #[getter]
    fn x0(&self) -> Vec<f64> {
        self.scenario.x0.clone()
    }

    /// The horizon h.
    #[getter]
    fn horizon(&self) -> usize {
        self.scenario.model.horizon
    }

    /// The game period T.
    #[getter]
    fn period(&self) -> usize {
        self.scenario.period
    }

    /// The number of simulated steps K.
    #[getter]
    fn steps(&self) -> usize {
        self.scenario.steps
    }

    /// The weight a of the state difference z.
    #[getter]
    fn a(&self) -> f64 {
        self.scenario.model.a
    }

    /// The weight b of the agent-group index c.
    #[getter]
    fn b(&self) -> f64 {
        self.scenario.model.b
    }

    /// The solver the scenario asks for, `"exact"` or `"brute"`.
    #[getter]
    fn solver(&self) -> &'static str {
        self.scenario.solver.as_str()
    }

    /// The attacker's kappa, rho, beta and beta_strong (exact decimals as floats).
    #[getter]
    fn attacker<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let p = &self.scenario.model.attacker;
        energies(py, &[("kappa", p.kappa), ("rho", p.rho), ("beta", p.beta), ("beta_strong", p.beta_strong)])
    }

    /// The defender's kappa, rho and beta (exact decimals as floats).
    #[getter]
    fn defender<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let p = &self.scenario.model.defender;
        energies(py, &[("kappa", p.kappa), ("rho", p.rho), ("beta", p.beta)])
    }

    /// W: link clusters are taken over the last W steps.
    #[getter]
    fn cluster_window(&self) -> usize {
        self.scenario.cluster_window
    }

    /// State clusters: final states within this times the initial spread.
    #[getter]
    fn cluster_tol(&self) -> f64 {
        self.scenario.cluster_tol
    }

    /// The search budget per game, in nodes.
    #[getter]
    fn max_nodes(&self) -> u64 {
        self.scenario.max_nodes
    }

    /// Remarks on the paper's assumptions that the parameters break.
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.scenario.warnings.clone()
    }

    /// Pickles as its TOML text and name (see `rhgame._restore_scenario`).
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, (String, String))> {
        let restore = py.import("rhgame")?.getattr("_restore_scenario")?;
        Ok((restore, (self.to_toml()?, self.file.clone())))
    }

    fn __repr__(&self) -> String {
        let s = &self.scenario;
        format!(
            "<rhgame.Scenario {}: n={}, m={}, h={}, T={}, K={}>",
            self.file,
            s.model.graph.n(),
            s.model.graph.m(),
            s.model.horizon,
            s.period,
            s.steps
        )
    }
}

/// Exact energies as floats: the decimal text read as a float, so 2.6 is
/// the float nearest 2.6, as a CSV reader would give.
pub fn energy_float(e: rhgame::Energy) -> f64 {
    e.to_string().parse().unwrap_or(f64::NAN)
}

fn energies<'py>(py: Python<'py>, items: &[(&str, rhgame::Energy)]) -> PyResult<Bound<'py, PyDict>> {
    let dict = PyDict::new(py);
    for &(name, e) in items {
        dict.set_item(name, energy_float(e))?;
    }
    Ok(dict)
}
