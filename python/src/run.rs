//! `rhgame.run` and `rhgame.analyze`: one rolling-horizon run of a scenario
//! (paper Secs. 2.1 and 4) and the paper's theory for it (Secs. 5-7).
//!
//! The run's data leave Rust in the form of the command line's files:
//! `steps.csv` as its columns, typed as [`rhgame::format`] describes them,
//! `trajectory.csv` as rows of floats and `summary.json` as its text, so
//! that Python sees the same values.

use std::sync::Arc;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rhgame::format::run::{EdgeStatus, belief_columns};
use rhgame::format::{Column, ColumnType, Value};
use rhgame::incomplete::Belief;
use rhgame::report::{self, Summary};
use rhgame::rolling::RunError;
use rhgame::rolling::{self, Run};
use rhgame::solver::Monitor;
use rhgame::theory::analysis::Analysis;
use rhgame::theory::check;
use rhgame::{Scenario, SolverKind};

use crate::columns;
use crate::errors;
use crate::interrupt;
use crate::scenario::PyScenario;

/// A rayon pool of `threads` workers (`None`: every core), 1 to 65535 as
/// the command line's `--threads`.
pub fn pool(threads: Option<i64>) -> PyResult<rayon::ThreadPool> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(thread_count(threads)?.unwrap_or(0))
        .build()
        .map_err(|e| PyValueError::new_err(format!("cannot start the search threads: {e}")))
}

/// `threads` checked as the command line's `--threads`: 1 to 65535, or
/// `None` for every core.
///
/// # Errors
/// `ValueError` naming the bounds.
pub fn thread_count(threads: Option<i64>) -> PyResult<Option<usize>> {
    match threads {
        None => Ok(None),
        Some(n) => match u16::try_from(n) {
            Ok(n) if n >= 1 => Ok(Some(usize::from(n))),
            _ => Err(PyValueError::new_err(format!(
                "threads must be between 1 and 65535 (or None for every core), found {n}"
            ))),
        },
    }
}

/// The scenario with the solver `solver` (`None`: the scenario's own),
/// checked as `rhgame run --solver` checks it: a solver that does not cover
/// the scenario's private types or reads none of its anytime settings is
/// refused, naming the key.
fn with_solver(scenario: &PyScenario, solver: Option<&str>) -> PyResult<Arc<Scenario>> {
    match solver {
        None => Ok(Arc::clone(&scenario.scenario)),
        Some(name) => {
            let kind: SolverKind = name.parse().map_err(PyValueError::new_err)?;
            let mut s = (*scenario.scenario).clone();
            s.solver = kind;
            s.check_settings(scenario.file()).map_err(|e| errors::from_scenario(&e))?;
            Ok(Arc::new(s))
        }
    }
}

/// The value of each belief column ([`belief_columns`]) under `belief`:
/// each listed type of the attacker, then of the defender, of a player
/// that lists types.
fn belief_values(scenario: &Scenario, belief: &Belief) -> Vec<Value> {
    let t = &scenario.types;
    let attacker = belief.attacker.iter().filter(|_| t.attacker.declared);
    let defender = belief.defender.iter().filter(|_| t.defender.declared);
    attacker.chain(defender).map(|&p| Value::Float(p)).collect()
}

/// The columns `fixed`, then the belief columns of `scenario`, with the
/// values of `rows` (one row per entry, fixed columns first).
fn with_beliefs<'py>(
    py: Python<'py>,
    scenario: &Scenario,
    fixed: &[Column],
    rows: &[Vec<Value>],
) -> PyResult<Bound<'py, PyDict>> {
    let columns: Vec<Column> = fixed.iter().cloned().chain(belief_columns(&scenario.types)).collect();
    columns::table(py, columns.iter().enumerate().map(|(c, column)| (column, rows.iter().map(|r| &r[c]).collect())))
}

/// Counts the games solved, for progress reports, and keeps the solver's
/// remarks until Python warns of them.
struct GamesDone(Arc<AtomicUsize>, Arc<Mutex<Vec<String>>>);

impl rolling::Observer for GamesDone {
    fn on_game(&mut self, _game: &rolling::GameRecord) {
        self.0.fetch_add(1, Ordering::Relaxed);
    }

    fn on_warning(&mut self, warning: &str) {
        self.1.lock().unwrap_or_else(std::sync::PoisonError::into_inner).push(warning.to_string());
    }
}

/// Raises each remark of `remarks` not yet raised (`raised` of them were)
/// as an `rhgame.SolverWarning`, "FILE: remark".
fn warn_remarks(py: Python<'_>, file: &str, remarks: &Mutex<Vec<String>>, raised: &mut usize) -> PyResult<()> {
    let fresh: Vec<String> =
        remarks.lock().unwrap_or_else(std::sync::PoisonError::into_inner).iter().skip(*raised).cloned().collect();
    if fresh.is_empty() {
        return Ok(());
    }
    let category = py.import("rhgame.errors")?.getattr("SolverWarning")?;
    for remark in fresh {
        *raised += 1;
        let message = std::ffi::CString::new(format!("{file}: {remark}")).unwrap_or_default();
        PyErr::warn(py, &category, &message, 2)?;
    }
    Ok(())
}

/// Simulates `scenario` (read from `file`) on `threads` workers,
/// interruptibly, raising the solver's remarks as `rhgame.SolverWarning`s
/// as they come; `progress`
/// (if any) is called about every quarter second with a dict: `games_done`,
/// `games` (the games of the run), `nodes` (visited so far, the count the
/// command line's progress bar shows), `seconds` (since the start), and
/// `lower` and `upper`, the bounded solver's bracket on the game being
/// solved (`None` for the other solvers).
fn simulate(
    py: Python<'_>,
    file: &str,
    scenario: Arc<Scenario>,
    threads: Option<i64>,
    progress: Option<&Bound<'_, PyAny>>,
) -> PyResult<Result<Run, RunError>> {
    let pool = pool(threads)?;
    let done = Arc::new(AtomicUsize::new(0));
    let remarks = Arc::new(Mutex::new(Vec::new()));
    let (counted, noted) = (Arc::clone(&done), Arc::clone(&remarks));
    let games = scenario.steps.div_ceil(scenario.period);
    let file = file.to_string();
    let work = move |monitor: &Monitor| {
        let mut observer = GamesDone(counted, noted);
        pool.install(|| {
            rolling::simulate_monitored(
                scenario.spec(),
                scenario.solver.build().as_ref(),
                &mut [&mut observer],
                Some(monitor),
            )
        })
    };
    let start = Instant::now();
    let mut raised = 0;
    let mut tick = |py: Python<'_>, monitor: &Monitor| -> PyResult<()> {
        warn_remarks(py, &file, &remarks, &mut raised)?;
        let Some(progress) = progress else { return Ok(()) };
        let report = PyDict::new(py);
        report.set_item("games_done", done.load(Ordering::Relaxed).min(games))?;
        report.set_item("games", games)?;
        report.set_item("nodes", monitor.nodes())?;
        report.set_item("seconds", start.elapsed().as_secs_f64())?;
        let bracket = monitor.bracket();
        report.set_item("lower", bracket.map(|b| b.0))?;
        report.set_item("upper", bracket.map(|b| b.1))?;
        progress.call1((report,))?;
        Ok(())
    };
    let run = interrupt::run_watched(py, work, Some(&mut tick))?;
    // A run too short for a tick warns here.
    warn_remarks(py, &file, &remarks, &mut raised)?;
    Ok(run)
}

/// The step column of `Run.beliefs`.
const BELIEF_K: Column = Column::fixed("k", ColumnType::Integer, "the step k, from 0 to K");

/// The columns of `Run.games` before the beliefs.
const GAMES: [Column; 9] = [
    Column::fixed("game", ColumnType::Integer, "the game's index l, from 1"),
    Column::fixed("start", ColumnType::Integer, "its first step t0"),
    Column::fixed(
        "value",
        ColumnType::Float,
        "U^A_l, the attacker's equilibrium utility of the game (the bounded solver: its lower bound L, the value of \
         the actions played)",
    ),
    Column::fixed("lower", ColumnType::Float, "a lower bound L on U^A_l (the exact solvers: U^A_l)"),
    Column::fixed("upper", ColumnType::Float, "an upper bound U on U^A_l (the exact solvers: U^A_l)"),
    Column::fixed("gap", ColumnType::Float, "the relative gap (U - L) / max(1, |U|) (the exact solvers: 0)"),
    Column::fixed(
        "stopped_by",
        ColumnType::Text,
        "what ended the bounded solver's anytime search: gap, time, nodes or exact (empty without one)",
    ),
    Column::fixed("nodes", ColumnType::Integer, "the nodes the solver visited"),
    Column::fixed("seconds", ColumnType::Float, "the solver's wall-clock seconds"),
];

/// The results of one run, as the native half of `rhgame.Run`.
#[pyclass(frozen, module = "rhgame._rhgame")]
pub struct RunData {
    scenario: Arc<Scenario>,
    file: String,
    run: Run,
}

#[pymethods]
impl RunData {
    /// The columns of `steps.csv` ([`rhgame::format::run::steps_columns`]),
    /// by name: the name of each column's type and its values, one per
    /// step.
    fn steps_columns<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let columns = report::steps_columns(&self.scenario);
        let rows: Vec<Vec<Value>> =
            self.run.steps.iter().map(|s| report::steps_row(&self.scenario, &self.run, s)).collect();
        columns::table(py, columns.iter().enumerate().map(|(c, column)| (column, rows.iter().map(|r| &r[c]).collect())))
    }

    /// The states x[k] for k = 0..K, one row per k.
    fn trajectory(&self) -> Vec<Vec<f64>> {
        self.run.trajectory.iter().map(|x| x.iter().map(|v| v + 0.0).collect()).collect()
    }

    /// `summary.json`, as the command line writes it.
    fn summary_json(&self) -> String {
        Summary::new(&self.file, &self.scenario, &self.run).to_json()
    }

    /// Each edge's status at each step, as bytes, edge after edge (m rows
    /// of K): the codes of [`EdgeStatus::code`], 0 not attacked, 1
    /// recovered, 2 normally attacked and not recovered, 3 strongly
    /// attacked.
    fn edge_status(&self) -> Vec<u8> {
        let m = self.scenario.model.graph.m();
        let mut out = Vec::with_capacity(m * self.run.steps.len());
        for e in 0..m {
            out.extend(self.run.steps.iter().map(|s| EdgeStatus::of(&s.actions, e).code()));
        }
        out
    }

    /// The run's interactive HTML report, the `report.html` of `rhgame run
    /// --report`. It shows the scenario file's text when the file the
    /// scenario was read from still reads as the scenario, else the
    /// scenario as TOML text.
    fn report_html(&self) -> String {
        let file = std::fs::read_to_string(&self.file)
            .ok()
            .filter(|text| toml::from_str::<toml::Table>(text).is_ok_and(|table| table == self.scenario.table()));
        let text = file.unwrap_or_else(|| self.scenario.to_toml_string());
        rhgame_plot::report_html(&rhgame_plot::ReportData::from_run(&self.file, &text, &self.scenario, &self.run))
    }

    /// The run's size and clock, the default caption of its charts'
    /// titles ("4 agents, 3 edges, h = 2, T = 1, K = 20").
    fn caption(&self) -> String {
        rhgame_plot::run_caption(&self.scenario)
    }

    /// One chart of the run, as `rhgame run` draws it, in `format` (`svg`,
    /// `png` or `pdf`): `kind` is `states`, `edges`, `network` or
    /// `beliefs`; `size` (width, height) in SVG units, `dpi` for a PNG,
    /// `caption` the part of the title in brackets, `steps` the network's
    /// steps, `attacked_only` the edge chart's rows (`None`: as the command
    /// line decides).
    #[pyo3(signature = (kind, format, size = None, dpi = rhgame_plot::SVG_DPI, caption = None, steps = None, attacked_only = None))]
    #[expect(clippy::too_many_arguments, reason = "the keyword arguments of Run.figure")]
    fn figure(
        &self,
        kind: &str,
        format: &str,
        size: Option<(u32, u32)>,
        dpi: f64,
        caption: Option<&str>,
        steps: Option<Vec<usize>>,
        attacked_only: Option<bool>,
    ) -> PyResult<Vec<u8>> {
        use rhgame_plot::RunChart;
        let (scenario, run) = (&self.scenario, &self.run);
        let format = rhgame_plot::Format::from_extension(format)
            .ok_or_else(|| PyValueError::new_err(format!("format: `{format}` is not one of svg, png, pdf")))?;
        let title = |chart| rhgame_plot::run_title(chart, scenario, caption);
        let last = scenario.steps.saturating_sub(1);
        let chart = match kind {
            "states" => rhgame_plot::states_chart(run, &title(RunChart::States)),
            "edges" => {
                let only = attacked_only.unwrap_or(scenario.model.graph.m() > rhgame_plot::ATTACKED_ONLY_ABOVE);
                rhgame_plot::edges_chart_of(scenario, run, &title(RunChart::Edges), only)
            }
            "network" => {
                let mut chosen = steps.unwrap_or_else(|| rhgame_plot::default_network_steps(scenario.steps));
                chosen.dedup();
                if let Some(k) = chosen.iter().find(|&&k| k > last) {
                    return Err(PyValueError::new_err(format!(
                        "steps: step {k} is not in the run, whose steps are 0 to {last}"
                    )));
                }
                rhgame_plot::network_chart(scenario, run, &chosen, &title(RunChart::Network))
            }
            "beliefs" => rhgame_plot::beliefs_chart(scenario, run, &title(RunChart::Beliefs))
                .ok_or_else(|| PyValueError::new_err("kind: `beliefs` needs a scenario with private types"))?,
            other => {
                return Err(PyValueError::new_err(format!(
                    "kind: `{other}` is not one of states, edges, network, beliefs"
                )));
            }
        };
        let chart = match size {
            Some((w, h)) => chart.with_size(w, h),
            None => chart,
        };
        chart.render(format, dpi).map_err(|e| {
            let key = match e {
                rhgame_plot::PlotError::Size { .. } => "size: ",
                rhgame_plot::PlotError::Dpi { .. } => "dpi: ",
                _ => "",
            };
            PyValueError::new_err(format!("{key}{e}"))
        })
    }

    /// The public belief before acting at k, one row per k = 0..K: the
    /// columns `k`, then `belief_attacker_NAME` / `belief_defender_NAME`
    /// (those of `steps.csv`) for each type of a player that lists types;
    /// without private types the run has no beliefs, and no rows.
    fn beliefs_columns<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let rows: Vec<Vec<Value>> = self
            .run
            .beliefs
            .iter()
            .enumerate()
            .map(|(k, b)| std::iter::once(Value::Integer(k as i128)).chain(belief_values(&self.scenario, b)).collect())
            .collect();
        with_beliefs(py, &self.scenario, &[BELIEF_K], &rows)
    }

    /// The games solved, one row per game: `game` (index l), `start`
    /// (t0), `value` (the attacker's equilibrium utility), the bracket
    /// `lower`, `upper`, `gap` and `stopped_by`, `nodes`, `seconds`, and
    /// with private types the belief the game started from,
    /// in the belief columns of `steps.csv`.
    fn games_columns<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let rows: Vec<Vec<Value>> = self
            .run
            .games
            .iter()
            .map(|g| {
                let (lower, upper, gap) = g.bracket.map_or((g.value, g.value, 0.0), |b| (b.lower, b.upper, b.gap()));
                let stopped_by = g.bracket.and_then(|b| b.stopped_by).map_or("", |s| s.as_str());
                let fixed = [
                    Value::Integer(g.index as i128),
                    Value::Integer(g.start as i128),
                    Value::Float(g.value),
                    Value::Float(lower),
                    Value::Float(upper),
                    Value::Float(gap),
                    Value::Text(stopped_by.to_string()),
                    Value::Integer(i128::from(g.nodes)),
                    Value::Float(g.seconds),
                ];
                let beliefs = g.belief.as_ref().map(|b| belief_values(&self.scenario, b)).unwrap_or_default();
                fixed.into_iter().chain(beliefs).collect()
            })
            .collect();
        with_beliefs(py, &self.scenario, &GAMES, &rows)
    }
}

/// Runs the rolling-horizon game of `scenario`.
#[pyfunction]
#[pyo3(signature = (scenario, solver = None, threads = None, progress = None))]
pub fn run(
    py: Python<'_>,
    scenario: &PyScenario,
    solver: Option<&str>,
    threads: Option<i64>,
    progress: Option<&Bound<'_, PyAny>>,
) -> PyResult<RunData> {
    let chosen = with_solver(scenario, solver)?;
    let run = simulate(py, scenario.file(), Arc::clone(&chosen), threads, progress)?
        .map_err(|e| errors::from_run(scenario.file(), &e))?;
    Ok(RunData { scenario: chosen, file: scenario.file().to_string(), run })
}

/// The paper's theory for `scenario` as the JSON text of `rhgame analyze --json`.
#[pyfunction]
#[pyo3(signature = (scenario, check = false, theta_budget = rhgame::theory::DEFAULT_THETA_BUDGET, solver = None, threads = None))]
pub fn analyze(
    py: Python<'_>,
    scenario: &PyScenario,
    check: bool,
    theta_budget: u64,
    solver: Option<&str>,
    threads: Option<i64>,
) -> PyResult<String> {
    let chosen = with_solver(scenario, solver)?;
    let file = scenario.file().to_string();
    let worked = Arc::clone(&chosen);
    let worked_file = file.clone();
    let mut analysis =
        interrupt::run(py, move |_monitor: &Monitor| Analysis::new(&worked_file, &worked, theta_budget))?
            .map_err(|e| errors::from_theory(&file, &e))?;
    if check {
        let run = simulate(py, &file, Arc::clone(&chosen), threads, None)?.map_err(|e| errors::from_run(&file, &e))?;
        check::attach(&mut analysis, &chosen, &run);
    }
    Ok(analysis.to_json())
}
