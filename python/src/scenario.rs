//! `rhgame.Scenario`: a checked scenario (the parameters of the paper's
//! Secs. 2-4), read from a TOML file or text or built from a dict, with the
//! library's checks and messages.
//!
//! The library keeps the TOML table a scenario was checked from
//! (`Scenario::table`), so that [`PyScenario::replace`] can set keys and
//! check the result again (`Scenario::with_values`), and
//! [`PyScenario::to_toml`] can write it out. Tables built in Python are
//! checked by `Scenario::from_table`: the checks and messages of a file,
//! without line numbers.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyString};
use rhgame::Scenario;
use rhgame::game::{AttackerParams, DefenderParams};
use rhgame::incomplete::PlayerTypes;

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

/// A rolling-horizon game scenario, checked: a connected graph with
/// weights summing below one per agent, 1 <= T <= h, exact energies.
#[pyclass(frozen, module = "rhgame", name = "Scenario")]
pub struct PyScenario {
    /// The checked scenario.
    pub scenario: Arc<Scenario>,
    /// The name of each agent in the graph it was built from (NetworkX's
    /// nodes, in agent order), when it has them.
    labels: Option<Vec<Py<PyAny>>>,
}

impl PyScenario {
    fn new(scenario: Scenario) -> Self {
        PyScenario { scenario: Arc::new(scenario), labels: None }
    }

    /// The labels, one per agent, copied (`None`: the scenario has none).
    fn labels_of(&self, py: Python<'_>) -> Option<Vec<Py<PyAny>>> {
        self.labels.as_ref().map(|l| l.iter().map(|o| o.clone_ref(py)).collect())
    }

    /// The file the scenario came from as given, or its name.
    pub fn file(&self) -> &str {
        self.scenario.origin.name()
    }

    /// The scenario read from `source`; `name` names it in messages
    /// (default: the path as given, `<input>` for text) and `dir` is where
    /// the relative paths of text resolve (default: the current directory).
    pub fn load(source: Source, name: Option<String>, dir: Option<PathBuf>) -> PyResult<Self> {
        let checked = match (source, name) {
            (Source::Path(path, _), None) => Scenario::load(&path),
            (Source::Path(path, shown), Some(name)) => match std::fs::read_to_string(&path) {
                Ok(text) => Scenario::from_toml_str_in(&text, &name, path.parent().unwrap_or(Path::new(""))),
                Err(_) => {
                    return Err(Scenario::load(&path).err().map_or_else(
                        || errors::scenario_error(&shown, None, "cannot read scenario file"),
                        |e| errors::from_scenario(&e),
                    ));
                }
            },
            (Source::Text(text), name) => {
                let name = name.unwrap_or_else(|| "<input>".to_string());
                match dir {
                    Some(dir) => Scenario::from_toml_str_in(&text, &name, &dir),
                    None => Scenario::from_toml_str(&text, &name),
                }
            }
        };
        checked.map(Self::new).map_err(|e| errors::from_scenario(&e))
    }
}

#[pymethods]
impl PyScenario {
    /// Reads a scenario from a TOML file (a path) or from TOML text.
    #[staticmethod]
    #[pyo3(signature = (source, *, name = None, dir = None))]
    fn from_toml(source: &Bound<'_, PyAny>, name: Option<String>, dir: Option<PathBuf>) -> PyResult<Self> {
        Self::load(Source::of(source)?, name, dir)
    }

    /// Builds a scenario from a dict with the sections of a scenario file
    /// (a list of dicts is an array of tables, such as a player's private
    /// types, `"types": [{"name": "weak", "prior": 0.9}, ...]`). Relative
    /// paths in it (`graph.file`) resolve against `dir` (default: the
    /// current directory).
    #[staticmethod]
    #[pyo3(signature = (data, *, name = None, dir = None))]
    #[expect(clippy::needless_pass_by_value, reason = "PyO3 hands over arguments by value")]
    fn from_dict(data: &Bound<'_, PyAny>, name: Option<String>, dir: Option<PathBuf>) -> PyResult<Self> {
        let file = name.unwrap_or_else(|| "<dict>".to_string());
        let table = values::table(data, "").map_err(|bad| {
            let key = (!bad.key.is_empty()).then_some(bad.key.as_str());
            errors::scenario_error(&file, key, &bad.message)
        })?;
        Scenario::from_table(&table, &file, dir.as_deref()).map(Self::new).map_err(|e| errors::from_scenario(&e))
    }

    /// The scenario as TOML text.
    fn to_toml(&self) -> String {
        self.scenario.to_toml_string()
    }

    /// The scenario as a dict of sections (the schema of scenario files).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        values::to_python(py, &toml::Value::Table(self.scenario.table()))
    }

    /// A new scenario with dotted keys set (`None` removes a key), checked;
    /// a key of one private type is `PLAYER.types.NAME.KEY`
    /// (`defender.types.weak.prior`).
    #[pyo3(signature = (**values))]
    fn replace(&self, values: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let file = self.file();
        let fail = |key: &str, message: &str| errors::scenario_error(file, Some(key), message);
        let mut set: Vec<(String, toml::Value)> = Vec::new();
        let mut removed: Vec<String> = Vec::new();
        for (k, v) in values.into_iter().flat_map(PyDictMethods::iter) {
            let key: String = k.extract()?;
            rhgame::scenario::check_key(&key).map_err(|m| fail(&key, &m))?;
            if v.is_none() {
                removed.push(key);
            } else {
                let value = values::to_toml(&v, &key).map_err(|bad| fail(&bad.key, &bad.message))?;
                set.push((key, value));
            }
        }
        let checked = if removed.is_empty() {
            self.scenario.with_values(&set)
        } else {
            // Removing keys: check the edited table again, as from_dict would.
            let mut table = self.scenario.table();
            for key in &removed {
                edit(&mut table, key, None).map_err(|m| fail(key, &m))?;
            }
            for (key, value) in set {
                edit(&mut table, &key, Some(value)).map_err(|m| fail(&key, &m))?;
            }
            Scenario::from_table(&table, file, self.scenario.origin.dir())
        };
        let n = self.scenario.model.graph.n();
        let labels = Python::attach(|py| self.labels_of(py));
        checked
            .map(|s| {
                let keep = s.model.graph.n() == n;
                PyScenario { labels: labels.filter(|_| keep), ..Self::new(s) }
            })
            .map_err(|e| errors::from_scenario(&e))
    }

    /// The scenario with `labels` naming its agents (one per agent, in
    /// agent order): what `rhgame.from_networkx` attaches.
    fn _with_labels(&self, labels: Vec<Py<PyAny>>) -> PyResult<Self> {
        let n = self.scenario.model.graph.n();
        if labels.len() != n {
            return Err(pyo3::exceptions::PyValueError::new_err(format!(
                "{} labels for {n} agents; give one label per agent",
                labels.len()
            )));
        }
        Ok(PyScenario { scenario: Arc::clone(&self.scenario), labels: Some(labels) })
    }

    /// The name of each agent in the graph the scenario was built from (the
    /// NetworkX nodes of `rhgame.from_networkx`, agent i being
    /// `labels[i - 1]`), or `None`.
    #[getter]
    fn labels(&self, py: Python<'_>) -> Option<Vec<Py<PyAny>>> {
        self.labels_of(py)
    }

    /// The file the scenario was read from, as given (`<input>` for text,
    /// `<dict>` for a dict, unless named).
    #[getter(file)]
    fn file_name(&self) -> &str {
        self.file()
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

    /// Where each agent is drawn, as `rhgame run`'s network chart and HTML
    /// report draw it: a point (x, y) per agent in the unit square, y
    /// upwards (the graph's own coordinates when it has them, else a
    /// deterministic force-directed layout).
    #[getter]
    fn positions(&self) -> Vec<(f64, f64)> {
        rhgame_plot::layout(&self.scenario).points
    }

    /// How [`Self::positions`] were decided, in words.
    #[getter]
    fn layout(&self) -> String {
        rhgame_plot::layout(&self.scenario).method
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

    /// The solver the scenario asks for, `"exact"`, `"brute"` or `"bounded"`.
    #[getter]
    fn solver(&self) -> &'static str {
        self.scenario.solver.as_str()
    }

    /// The attacker's kappa, rho, beta and beta_strong (exact decimals as
    /// floats): those of its section, which its private types override.
    #[getter]
    fn attacker<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        energies(py, &attacker_energies(&self.scenario.model.attacker))
    }

    /// The defender's kappa, rho and beta (exact decimals as floats): those
    /// of its section, which its private types override.
    #[getter]
    fn defender<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        energies(py, &defender_energies(&self.scenario.model.defender))
    }

    /// The private types of each player that lists them (`{}` without):
    /// `{"defender": {"true": "weak", "types": [{"name": "weak", "prior":
    /// 0.9, "true": True, "kappa": 0.2, "rho": 0.1, "beta": 0.9}, ...]}}`,
    /// each type with every energy it plays with (its own or the player's).
    #[getter]
    fn types<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let t = &self.scenario.types;
        let dict = PyDict::new(py);
        if t.attacker.declared {
            dict.set_item("attacker", player_types(py, &t.attacker, attacker_energies)?)?;
        }
        if t.defender.declared {
            dict.set_item("defender", player_types(py, &t.defender, defender_energies)?)?;
        }
        Ok(dict)
    }

    /// `game.seed`: the random stream the true types draw their moves from.
    #[getter]
    fn seed(&self) -> u64 {
        self.scenario.seed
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

    /// The solvers' memory budget per run, in bytes.
    #[getter]
    fn max_memory(&self) -> u64 {
        self.scenario.max_memory
    }

    /// Remarks on the paper's assumptions that the parameters break.
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.scenario.warnings.clone()
    }

    /// Pickles as its TOML text, name and directory (see
    /// `rhgame._restore_scenario`).
    #[expect(clippy::type_complexity, reason = "the shape __reduce__ must have")]
    fn __reduce__<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, (String, String, Option<PathBuf>, Option<Vec<Py<PyAny>>>))> {
        let restore = py.import("rhgame")?.getattr("_restore_scenario")?;
        let dir = self.scenario.origin.dir().map(Path::to_path_buf);
        Ok((restore, (self.to_toml(), self.file().to_string(), dir, self.labels_of(py))))
    }

    fn __repr__(&self) -> String {
        let s = &self.scenario;
        format!(
            "<rhgame.Scenario {}: n={}, m={}, h={}, T={}, K={}>",
            self.file(),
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

/// The attacker's energy keys and values.
fn attacker_energies(p: &AttackerParams) -> Vec<(&'static str, rhgame::Energy)> {
    vec![("kappa", p.kappa), ("rho", p.rho), ("beta", p.beta), ("beta_strong", p.beta_strong)]
}

/// The defender's energy keys and values.
fn defender_energies(p: &DefenderParams) -> Vec<(&'static str, rhgame::Energy)> {
    vec![("kappa", p.kappa), ("rho", p.rho), ("beta", p.beta)]
}

/// One player's types as `Scenario.types` gives them: the true type's
/// name, and each type's name, prior, whether it is the true one and its
/// energies.
fn player_types<'py, P>(
    py: Python<'py>,
    types: &PlayerTypes<P>,
    energies_of: fn(&P) -> Vec<(&'static str, rhgame::Energy)>,
) -> PyResult<Bound<'py, PyDict>> {
    let list = PyList::empty(py);
    for (i, t) in types.types.iter().enumerate() {
        let item = PyDict::new(py);
        item.set_item("name", &t.name)?;
        item.set_item("prior", t.prior)?;
        item.set_item("true", i == types.truth)?;
        for (name, e) in energies_of(&t.params) {
            item.set_item(name, energy_float(e))?;
        }
        list.append(item)?;
    }
    let dict = PyDict::new(py);
    dict.set_item("true", types.types.get(types.truth).map(|t| t.name.as_str()))?;
    dict.set_item("types", list)?;
    Ok(dict)
}

/// A key of one type, `attacker.types.NAME.KEY`, as its player, the type's
/// name and the key.
fn type_key(dotted: &str) -> Option<(&str, &str, &str)> {
    let (player, rest) = dotted.split_once('.')?;
    let (name, key) = rest.strip_prefix("types.")?.split_once('.')?;
    Some((player, name, key))
}

/// Sets (`Some`) or removes (`None`) the key `dotted` of a scenario's
/// table: `section.key`, or a key of one type, `attacker.types.NAME.KEY`,
/// in the table of `attacker.types` named NAME.
///
/// # Errors
/// The message for a key of a type the table does not list.
fn edit(table: &mut toml::Table, dotted: &str, value: Option<toml::Value>) -> Result<(), String> {
    if let Some((player, name, key)) = type_key(dotted) {
        let items = table.get_mut(player).and_then(|t| t.get_mut("types")).and_then(toml::Value::as_array_mut);
        let Some(items) = items else {
            return Err(format!("`{dotted}` names the type \"{name}\", but the scenario has no `{player}.types`"));
        };
        let names: Vec<String> = items
            .iter()
            .filter_map(|i| i.get("name").and_then(toml::Value::as_str))
            .map(|n| format!("\"{n}\""))
            .collect();
        let found = items
            .iter_mut()
            .find(|i| i.get("name").and_then(toml::Value::as_str) == Some(name))
            .and_then(toml::Value::as_table_mut);
        let Some(found) = found else {
            return Err(format!(
                "`{dotted}` names the type \"{name}\", but `{player}.types` has no type of that name; its types are {}",
                names.join(", ")
            ));
        };
        match value {
            Some(v) => found.insert(key.to_string(), v),
            None => found.remove(key),
        };
        return Ok(());
    }
    let (section, name) = dotted.split_once('.').unwrap_or((dotted, ""));
    match value {
        Some(v) => {
            let entry = table.entry(section.to_string()).or_insert_with(|| toml::Value::Table(toml::Table::new()));
            if let toml::Value::Table(t) = entry {
                t.insert(name.to_string(), v);
            }
        }
        None => {
            if let Some(toml::Value::Table(t)) = table.get_mut(section) {
                t.remove(name);
            }
        }
    }
    Ok(())
}
