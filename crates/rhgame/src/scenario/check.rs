//! The checks of a scenario that involve several keys: the network (paper
//! Sec. 2: connected, weights summing below one, the graph families and
//! graph files), the
//! initial states, the energy ever available (Sec. 2.2) and 1 <= T <= h
//! (Sec. 2.1); and the paper's assumptions that only earn a warning.

use std::ops::Range;
use std::path::PathBuf;

use super::checker::{Checker, Res, ScenarioError};
use super::graph_file::{self, Format, GraphFile};
use super::read::Values;
use super::schema::{FAMILIES, Family, MAX_TIE_TOLERANCE, Need, SECTIONS, WEIGHTS_SCHEMES, kind_list};
use crate::game::{AttackerParams, DefenderParams, WeightsScheme};
use crate::graph::families::GeometricFailure;
use crate::graph::{Graph, GraphError, MAX_AGENTS, MAX_EDGES, families};
use crate::text::count;

/// Weights, the key they come from and the span of each.
type Listed<'k> = (Vec<f64>, &'k str, Vec<std::ops::Range<usize>>);
/// Each edge's pair of weights, the key they come from, the span of each.
type Weighted = (Vec<(f64, f64)>, &'static str, Vec<Range<usize>>);

/// Draws of `kind = "erdos_renyi"` or `kind = "geometric"` before giving up.
const RANDOM_GRAPH_TRIES: usize = 1000;

impl Family {
    fn name(self) -> &'static str {
        FAMILIES.iter().find(|(_, f)| *f == self).map_or("", |(n, _)| n)
    }

    /// The number of edges of a fixed family on `n >= 1` agents, computed
    /// without building them (`None` for the families with parameters).
    fn edge_count(self, n: usize) -> Option<usize> {
        match self {
            Family::Cycle if n >= 3 => Some(n),
            Family::Path | Family::Star | Family::Cycle => Some(n.saturating_sub(1)),
            Family::Complete => Some(n.saturating_mul(n.saturating_sub(1)) / 2),
            Family::MaxConnectivity | Family::Grid | Family::ErdosRenyi | Family::Geometric => None,
        }
    }

    fn edges(self, n: usize) -> Vec<(usize, usize)> {
        match self {
            Family::Path => families::path(n),
            Family::Cycle => families::cycle(n),
            Family::Complete => families::complete(n),
            Family::Star => families::star(n),
            Family::MaxConnectivity | Family::Grid | Family::ErdosRenyi | Family::Geometric => Vec::new(),
        }
    }
}

impl Checker<'_> {
    /// Reads the graph file of `graph.file`, if there is one; its number of
    /// agents becomes `graph.n` when that is not given.
    pub(crate) fn read_graph_file(&self, v: &mut Values) -> Res<Option<(GraphFile, String)>> {
        let Some(name) = v.text("graph.file") else { return Ok(None) };
        let span = v.span("graph.file").cloned();
        let path = match self.dir {
            Some(dir) => dir.join(name),
            None => PathBuf::from(name),
        };
        let shown = path.display().to_string();
        let Some(format) = Format::of(&path) else {
            let message = format!(
                "`graph.file` = \"{name}\": a graph file is read by its extension, .csv (an edge list with columns i, \
                 j and optionally weight) or .graphml"
            );
            return Err(self.fail("graph.file", span.as_ref(), &message));
        };
        let file = graph_file::read(&path, format).map_err(|e| {
            let message = match e.line {
                Some(line) => format!("`graph.file`: {shown} line {line}: {}", e.message),
                None => format!("`graph.file`: {shown}: {}", e.message),
            };
            self.fail("graph.file", span.as_ref(), &message)
        })?;
        match v.count("graph.n") {
            Some(n) if file.declares_nodes && n != file.n => {
                let message = format!(
                    "`graph.n` = {n} but {shown} has {}; set `graph.n` = {} or leave it out",
                    count(file.n, "node"),
                    file.n
                );
                return Err(self.fail("graph.n", v.span("graph.n"), &message));
            }
            Some(_) => {}
            None => v.set_count("graph.n", file.n),
        }
        Ok(Some((file, shown)))
    }

    /// The network, from `graph.edges`, `graph.kind` or the graph file read
    /// by [`Checker::read_graph_file`].
    pub(crate) fn build_graph(&self, v: &Values, file: Option<&(GraphFile, String)>) -> Res<Graph> {
        let n = v.count("graph.n").ok_or_else(|| self.missing("graph.n"))?;
        let span_of = |k: &str| v.span(k).cloned();
        let (edges, edge_key, edge_spans) = match (v.edges("graph.edges"), v.choice("graph.kind", &FAMILIES)) {
            (Some(edges), _) => (edges.to_vec(), "graph.edges", v.items("graph.edges").to_vec()),
            (None, None) if file.is_some() => {
                (file.map(|(f, _)| f.edges.clone()).unwrap_or_default(), "graph.file", Vec::new())
            }
            (None, Some(family)) if family.edge_count(n).is_none() => {
                (self.family_edges(v, family, n)?, "graph.kind", Vec::new())
            }
            (None, Some(family)) => {
                let m = family.edge_count(n).unwrap_or(0);
                if m > MAX_EDGES {
                    let err = GraphError::TooManyEdges(m);
                    let message = format!(
                        "`graph.kind` = \"{}\" with `graph.n` = {n}: {err}; use a smaller n, or list the edges in `graph.edges`",
                        family.name()
                    );
                    return Err(self.fail("graph.kind", span_of("graph.kind").as_ref(), &message));
                }
                (family.edges(n), "graph.kind", Vec::new())
            }
            (None, None) => return Err(self.missing("graph.edges")),
        };
        let (weights, weight_key, weight_spans) = self.weights(v, n, &edges, file)?;
        let source = match (edge_key, file) {
            ("graph.edges", _) => EdgeSource::Listed,
            ("graph.file", Some((f, shown))) => EdgeSource::File { shown, lines: &f.lines },
            _ => EdgeSource::Generated,
        };
        let edge_spans = |index: usize| edge_spans.get(index).cloned().or_else(|| span_of(edge_key));
        Graph::with_agent_weights(n, &edges, &weights).map_err(|err| {
            let place = |index: usize, i: usize, j: usize| source.place(index, i, j);
            let (key, span, message) = match &err {
                GraphError::NoAgents => {
                    ("graph.n", span_of("graph.n"), format!("`graph.n`: {err}; give at least 2 agents"))
                }
                GraphError::EndpointOutOfRange { index, i, j, bad, n } => (
                    edge_key,
                    edge_spans(*index),
                    format!(
                        "{} names agent {bad}, but agents are numbered 1 to {n}; fix the edge or raise `graph.n`",
                        place(*index, *i, *j)
                    ),
                ),
                GraphError::SelfLoop { index, i } => (
                    edge_key,
                    edge_spans(*index),
                    format!("{} is a self-loop; an edge must join two different agents", place(*index, *i, *i)),
                ),
                GraphError::DuplicateEdge { index, first, i, j } => (
                    edge_key,
                    edge_spans(*index),
                    format!("{} repeats {}; list each pair of agents once", place(*index, *i, *j), source.edge(*first)),
                ),
                GraphError::TooManyEdges(_) => {
                    (edge_key, span_of(edge_key), format!("`{edge_key}`: {err}; use a smaller network"))
                }
                GraphError::Disconnected { .. } => (
                    edge_key,
                    span_of(edge_key),
                    format!("`{edge_key}`: {err}; add edges joining them to the rest of the network"),
                ),
                GraphError::WeightCount { weights, edges } => (
                    weight_key,
                    span_of(weight_key),
                    format!("`{weight_key}`: {}; give exactly one weight per edge", weight_count(*weights, *edges)),
                ),
                GraphError::BadWeight { index, i, j, w } => (
                    weight_key,
                    weight_spans.get(*index).cloned().or_else(|| span_of(weight_key)),
                    format!(
                        "`{weight_key}`: the weight of edge {} ({i}-{j}) is {w}; weights must be finite and > 0; use a \
                         positive weight",
                        index + 1
                    ),
                ),
                GraphError::WeightSum { .. } => weight_sum(&err, v, weight_key, file),
            };
            self.fail(key, span.as_ref(), &message)
        })
    }

    /// The weights of the `edges` (a_ij in the update of the first endpoint
    /// as listed, a_ji in that of the second), the key they come from and
    /// the span of each, from `graph.weight`, `graph.weights` or the graph
    /// file, or from `graph.weights_scheme`; times `graph.weight_scale`.
    fn weights(
        &self,
        v: &Values,
        n: usize,
        edges: &[(usize, usize)],
        file: Option<&(GraphFile, String)>,
    ) -> Res<Weighted> {
        let scheme = v.choice("graph.weights_scheme", &WEIGHTS_SCHEMES).unwrap_or_default();
        let scale = v.real("graph.weight_scale").unwrap_or(1.0);
        if scheme == WeightsScheme::Uniform {
            let (weights, key, spans) = self.given_weights(v, edges.len(), file)?;
            #[expect(clippy::float_cmp, reason = "a scale of exactly 1 leaves the weights as written")]
            let scaled = if scale == 1.0 { weights } else { weights.iter().map(|w| w * scale).collect() };
            return Ok((scaled.iter().map(|&w| (w, w)).collect(), key, spans));
        }
        for given in ["graph.weight", "graph.weights"] {
            if v.given(given) {
                let message = format!(
                    "`{given}` is not used with `graph.weights_scheme` = \"{}\", which gives every weight; remove it \
                     (`graph.weight_scale` scales the scheme's weights)",
                    scheme.as_str()
                );
                return Err(self.fail(given, v.span(given), &message));
            }
        }
        let mut degree = vec![0usize; n];
        for &(i, j) in edges {
            if i < n && j < n {
                degree[i] += 1;
                degree[j] += 1;
            }
        }
        #[expect(clippy::cast_precision_loss, reason = "degrees are small")]
        let inverse = |d: usize| scale / (1 + d) as f64;
        let weights = edges
            .iter()
            .map(|&(i, j)| {
                let (di, dj) = (degree.get(i).copied().unwrap_or(0), degree.get(j).copied().unwrap_or(0));
                match scheme {
                    WeightsScheme::Metropolis => (inverse(di.max(dj)), inverse(di.max(dj))),
                    WeightsScheme::OutDegree | WeightsScheme::Uniform => (inverse(di), inverse(dj)),
                }
            })
            .collect();
        Ok((weights, "graph.weights_scheme", Vec::new()))
    }

    /// The weights given by `graph.weight`, `graph.weights` or the graph
    /// file, one per edge.
    fn given_weights(&self, v: &Values, m: usize, file: Option<&(GraphFile, String)>) -> Res<Listed<'static>> {
        let span_of = |k: &str| v.span(k).cloned();
        let file_weights = file.and_then(|(f, _)| f.weights.as_ref());
        match (v.real("graph.weight"), v.reals("graph.weights")) {
            (Some(w), _) => Ok((vec![w; m], "graph.weight", Vec::new())),
            (None, None) if file_weights.is_some() => {
                Ok((file_weights.cloned().unwrap_or_default(), "graph.file", Vec::new()))
            }
            (None, None) if file.is_some() => {
                let shown = file.map_or("", |(_, shown)| shown.as_str());
                let message = format!(
                    "missing key `graph.weight` (the uniform edge weight a_ij, a number > 0) or `graph.weights` (one \
                     weight a_ij > 0 per edge, in edge order); give one of them, or give the weights in {shown} (a \
                     weight column, or a GraphML key named weight)"
                );
                Err(self.error(Some("graph.weight"), message))
            }
            (None, Some(ws)) => {
                if ws.len() != m {
                    let message = format!(
                        "`graph.weights`: {}; give exactly one weight per edge, in edge order",
                        weight_count(ws.len(), m)
                    );
                    return Err(self.fail("graph.weights", span_of("graph.weights").as_ref(), &message));
                }
                Ok((ws.to_vec(), "graph.weights", v.items("graph.weights").to_vec()))
            }
            (None, None) => {
                let message = "missing key `graph.weight` (the uniform edge weight a_ij, a number > 0) or \
                     `graph.weights` (one weight a_ij > 0 per edge, in edge order); give one of them, or derive them \
                     with `graph.weights_scheme` = \"metropolis\" or \"out_degree\""
                    .to_string();
                Err(self.error(Some("graph.weight"), message))
            }
        }
    }

    /// The keys of one family only: each is given with its family and
    /// nowhere else; a grid's n is rows x cols (stored in `v`).
    pub(crate) fn check_family_keys(&self, v: &mut Values) -> Res<()> {
        let kind = if v.given("graph.edges") { None } else { v.choice("graph.kind", &FAMILIES) };
        let graph = &SECTIONS[0];
        let family_keys = || {
            graph.keys.iter().filter_map(|k| match k.need {
                Need::WithKinds(owners) => Some((k, owners)),
                _ => None,
            })
        };
        for (spec, owners) in family_keys() {
            let key = format!("graph.{}", spec.name);
            let given = v.given(&key);
            let owner = kind.map(Family::name).filter(|name| owners.contains(name));
            if given && owner.is_none() {
                let here = match kind {
                    Some(f) => format!("here `graph.kind` = \"{}\"", f.name()),
                    None if v.given("graph.file") => "here the edges come from `graph.file`".to_string(),
                    None => "here the edges are listed in `graph.edges`".to_string(),
                };
                let message =
                    format!("`{key}` is only used with `graph.kind` = {} ({here}); remove it", kind_list(owners));
                return Err(self.fail(&key, v.span(&key), &message));
            }
            if let (false, Some(owner)) = (given, owner) {
                let needs: Vec<String> = family_keys()
                    .filter(|(_, o)| o.contains(&owner))
                    .map(|(k, _)| format!("`graph.{}`", k.name))
                    .collect();
                let message = format!(
                    "missing key `{key}` ({}); `graph.kind` = \"{owner}\" needs {}",
                    spec.what,
                    needs.join(" and ")
                );
                return Err(self.error(Some(&key), message));
            }
        }
        if let (Some(Family::Grid), Some(rows), Some(cols)) = (kind, v.count("graph.rows"), v.count("graph.cols")) {
            let agents = rows.saturating_mul(cols);
            match v.count("graph.n") {
                Some(n) if n != agents => {
                    let message = format!(
                        "`graph.n` = {n} but a {rows} x {cols} grid has {}; set `graph.n` = {agents} or leave it out",
                        count(agents, "agent")
                    );
                    return Err(self.fail("graph.n", v.span("graph.n"), &message));
                }
                _ if agents > MAX_AGENTS => {
                    let m = families::grid_edge_count(rows, cols);
                    let err = GraphError::TooManyEdges(m);
                    let message = format!(
                        "a {rows} x {cols} grid has {agents} agents: {err}; use fewer `graph.rows` or `graph.cols`"
                    );
                    return Err(self.fail("graph.rows", v.span("graph.rows"), &message));
                }
                Some(_) => {}
                None if agents < 2 => {
                    let message = format!(
                        "a {rows} x {cols} grid has {agents} agent and no edge; a game needs at least 2 agents, so \
                         raise `graph.rows` or `graph.cols`"
                    );
                    return Err(self.fail("graph.rows", v.span("graph.rows"), &message));
                }
                None => v.set_count("graph.n", agents),
            }
        }
        Ok(())
    }

    /// The edges of a family with parameters (`max_connectivity`, `grid`,
    /// `erdos_renyi`, `geometric`), after [`Checker::check_family_keys`].
    fn family_edges(&self, v: &Values, family: Family, n: usize) -> Res<Vec<(usize, usize)>> {
        let span_of = |k: &str| v.span(k).cloned();
        match family {
            Family::MaxConnectivity => {
                let m = self.edge_count(v, n)?;
                families::max_connectivity(n, m).ok_or_else(|| self.edge_count_out_of_range(v, n, m))
            }
            Family::Grid => {
                let rows = v.count("graph.rows").ok_or_else(|| self.missing("graph.rows"))?;
                let cols = v.count("graph.cols").ok_or_else(|| self.missing("graph.cols"))?;
                let m = families::grid_edge_count(rows, cols);
                if m > MAX_EDGES {
                    let err = GraphError::TooManyEdges(m);
                    let message = format!("a {rows} x {cols} grid: {err}; use fewer `graph.rows` or `graph.cols`");
                    return Err(self.fail("graph.rows", span_of("graph.rows").as_ref(), &message));
                }
                Ok(families::grid(rows, cols))
            }
            Family::Geometric => {
                let m = self.edge_count(v, n)?;
                let seed = v.whole("graph.seed").ok_or_else(|| self.missing("graph.seed"))?;
                families::geometric(n, m, seed, RANDOM_GRAPH_TRIES).map_err(|failure| match failure {
                    GeometricFailure::EdgeCount => self.edge_count_out_of_range(v, n, m),
                    GeometricFailure::Disconnected { tries } => {
                        let most = (n * (n - 1) / 2).min(MAX_EDGES);
                        let message = format!(
                            "`graph.m` = {m} is too few edges for `graph.kind` = \"geometric\" with n = {n}, seed = \
                             {seed}: in each of {tries} drawings of the points, the {m} closest pairs left the graph \
                             disconnected; raise `graph.m` (at most {most}) or try another `graph.seed`"
                        );
                        self.fail("graph.m", span_of("graph.m").as_ref(), &message)
                    }
                })
            }
            _ => {
                let p = v.real("graph.p").ok_or_else(|| self.missing("graph.p"))?;
                let seed = v.whole("graph.seed").ok_or_else(|| self.missing("graph.seed"))?;
                families::erdos_renyi(n, p, seed, RANDOM_GRAPH_TRIES).map_err(|f| {
                    #[expect(clippy::cast_precision_loss, reason = "n <= 1025")]
                    let nf = n as f64;
                    let hint = if f.too_many_edges > f.disconnected {
                        format!(
                            "lower `graph.p` (about n(n-1)/2 p = {:.1} edges are expected; at most {MAX_EDGES} fit)",
                            nf * (nf - 1.0) / 2.0 * p
                        )
                    } else {
                        format!(
                            "raise `graph.p` (G(n, p) is usually connected once p > ln(n)/n = {:.3}) or try another \
                             `graph.seed`",
                            nf.ln() / nf
                        )
                    };
                    let message = format!(
                        "`graph.kind` = \"erdos_renyi\" with n = {n}, p = {p}, seed = {seed} gave no connected graph \
                         with at most {MAX_EDGES} edges in {} tries ({} disconnected, {} with more than {MAX_EDGES} \
                         edges); {hint}",
                        f.tries, f.disconnected, f.too_many_edges
                    );
                    self.fail("graph.p", span_of("graph.p").as_ref(), &message)
                })
            }
        }
    }

    /// `graph.m` of a family with a number of edges, at most [`MAX_EDGES`].
    fn edge_count(&self, v: &Values, n: usize) -> Res<usize> {
        let m = v.count("graph.m").ok_or_else(|| self.missing("graph.m"))?;
        if m > MAX_EDGES {
            let message = format!("`graph.m` = {m}: at most {MAX_EDGES} edges are supported; lower it");
            return Err(self.fail("graph.m", v.span("graph.m"), &message));
        }
        if m < n.saturating_sub(1) || m > n.saturating_mul(n.saturating_sub(1)) / 2 {
            return Err(self.edge_count_out_of_range(v, n, m));
        }
        Ok(m)
    }

    /// The error of a `graph.m` that no connected graph on `n` agents has.
    fn edge_count_out_of_range(&self, v: &Values, n: usize, m: usize) -> ScenarioError {
        let most = n.saturating_mul(n.saturating_sub(1)) / 2;
        let fewest = n.saturating_sub(1);
        let range = if most == fewest {
            format!("exactly {}", count(most, "edge"))
        } else {
            format!("between {fewest} and {most} edges")
        };
        let message =
            format!("`graph.m` = {m} is out of range for `graph.n` = {n}: a connected graph on {n} agents has {range}");
        self.fail("graph.m", v.span("graph.m"), &message)
    }

    pub(crate) fn check_states(&self, v: &Values) -> Res<()> {
        let n = v.count("graph.n").ok_or_else(|| self.missing("graph.n"))?;
        let x = v.reals("initial.x").ok_or_else(|| self.missing("initial.x"))?;
        if x.len() != n {
            // n is given, or follows from a grid or a graph file.
            let n_is = if v.given("graph.n") {
                format!("`graph.n` = {n}")
            } else {
                format!("the network has {}", count(n, "agent"))
            };
            let message =
                format!("`initial.x` has {} but {n_is}; give one initial state per agent", count(x.len(), "state"));
            return Err(self.fail("initial.x", v.span("initial.x"), &message));
        }
        Ok(())
    }

    /// The energy ever available, kappa + rho K, must fit in an [`Energy`].
    pub(crate) fn check_budget(&self, v: &Values, player: &str) -> Res<()> {
        let steps = v.count("game.steps").ok_or_else(|| self.missing("game.steps"))?;
        let energy = |name: &str| {
            let key = format!("{player}.{name}");
            v.energy(&key).ok_or_else(|| self.missing(&key))
        };
        let (kappa, rho) = (energy("kappa")?, energy("rho")?);
        let fits = u64::try_from(steps)
            .ok()
            .and_then(|k| rho.checked_mul(k))
            .and_then(|total| total.checked_add(kappa))
            .is_some();
        if !fits {
            let dotted = format!("{player}.rho");
            let message = format!(
                "`{dotted}` = {rho} is too large for `game.steps` = {steps}: the energy ever available, \
                 kappa + rho * steps, exceeds the supported range; use smaller energies or fewer steps"
            );
            return Err(self.fail(&dotted, v.span(&dotted), &message));
        }
        Ok(())
    }

    /// A player's own clock: 1 <= T_i <= h_i (each defaults to the game's).
    pub(crate) fn check_clock(&self, v: &Values, player: &str) -> Res<()> {
        let (h_key, t_key) = (format!("{player}.horizon"), format!("{player}.period"));
        let h = v.count(&h_key).ok_or_else(|| self.missing(&h_key))?;
        let t = v.count(&t_key).ok_or_else(|| self.missing(&t_key))?;
        if t > h && (v.given(&h_key) || v.given(&t_key)) {
            let (key, other) = if v.given(&t_key) { (&t_key, &h_key) } else { (&h_key, &t_key) };
            let message = format!(
                "`{t_key}` must satisfy 1 <= T <= h with `{h_key}` (here T = {t}, h = {h}); lower `{t_key}` or raise \
                 `{h_key}`{}",
                if v.given(other) { String::new() } else { format!(" (`{other}` is the game's)") }
            );
            return Err(self.fail(key, v.span(key), &message));
        }
        Ok(())
    }

    /// The `[model]` keys' own ranges.
    pub(crate) fn check_model(&self, v: &Values) -> Res<()> {
        let tol = v.real("model.tie_tolerance").ok_or_else(|| self.missing("model.tie_tolerance"))?;
        if tol > MAX_TIE_TOLERANCE {
            let message = format!(
                "`model.tie_tolerance` must be at most {MAX_TIE_TOLERANCE} (a relative tolerance; 0 means exact \
                 equality), found {tol}"
            );
            return Err(self.fail("model.tie_tolerance", v.span("model.tie_tolerance"), &message));
        }
        Ok(())
    }

    pub(crate) fn check_period(&self, v: &Values) -> Res<()> {
        let h = v.count("game.horizon").ok_or_else(|| self.missing("game.horizon"))?;
        let t = v.count("game.period").ok_or_else(|| self.missing("game.period"))?;
        if t > h {
            let message = format!(
                "`game.period` T must satisfy 1 <= T <= h (here T = {t}, h = {h}); lower `game.period` or raise `game.horizon`"
            );
            return Err(self.fail("game.period", v.span("game.period"), &message));
        }
        Ok(())
    }
}

/// The key, span and message of weights that sum to 1 or more at an agent.
fn weight_sum(
    err: &GraphError,
    v: &Values,
    weight_key: &'static str,
    file: Option<&(GraphFile, String)>,
) -> (&'static str, Option<Range<usize>>, String) {
    let (key, advice) = if v.given("graph.weight_scale") {
        ("graph.weight_scale", "lower `graph.weight_scale`".to_string())
    } else {
        match weight_key {
            "graph.weight" => {
                (weight_key, "lower `graph.weight` (an agent with d neighbours needs weight < 1/d)".to_string())
            }
            "graph.file" => (
                weight_key,
                format!(
                    "lower the weights of that agent's edges in {}, or set `graph.weight`",
                    file.map_or("", |(_, shown)| shown.as_str())
                ),
            ),
            _ => (weight_key, "lower the weights of that agent's edges".to_string()),
        }
    };
    (key, v.span(key).cloned(), format!("`{key}`: {err}; {advice}"))
}

/// Where the edges of the graph come from, for messages.
enum EdgeSource<'a> {
    /// `graph.edges`.
    Listed,
    /// A family of `graph.kind`.
    Generated,
    /// A graph file, as shown in messages, and the line of each edge.
    File { shown: &'a str, lines: &'a [usize] },
}

impl EdgeSource<'_> {
    /// "edge 3 of `graph.edges` (3-5)": edge `index` (0-based) with 1-based
    /// endpoints, numbered from 1 like the agents.
    fn place(&self, index: usize, i: usize, j: usize) -> String {
        match self {
            EdgeSource::Listed => format!("edge {} of `graph.edges` ({i}-{j})", index + 1),
            EdgeSource::Generated => format!("edge {} ({i}-{j}) of `graph.kind`", index + 1),
            EdgeSource::File { shown, lines } => match lines.get(index) {
                Some(line) => format!("`graph.file`: edge {} of {shown} (line {line}: {i}-{j})", index + 1),
                None => format!("`graph.file`: edge {} of {shown} ({i}-{j})", index + 1),
            },
        }
    }

    /// "edge 1", or "edge 1 (line 2)" in a file.
    fn edge(&self, index: usize) -> String {
        match self {
            EdgeSource::File { lines, .. } if index < lines.len() => {
                format!("edge {} (line {})", index + 1, lines[index])
            }
            _ => format!("edge {}", index + 1),
        }
    }
}

/// "1 weight was given for 3 edges".
fn weight_count(weights: usize, edges: usize) -> String {
    format!(
        "{} {} given for {}",
        count(weights, "weight"),
        if weights == 1 { "was" } else { "were" },
        count(edges, "edge")
    )
}

/// The paper's assumptions that the parameters break, and settings that
/// make part of the run meaningless (not errors).
pub(crate) fn warnings(attacker: &AttackerParams, defender: &DefenderParams, v: &Values) -> Vec<String> {
    let mut out = Vec::new();
    if attacker.beta_strong <= attacker.beta {
        out.push(format!(
            "attacker.beta_strong = {} is not greater than attacker.beta = {}; the paper assumes \
             beta_strong > beta (a strong attack costs more than a normal one)",
            attacker.beta_strong, attacker.beta
        ));
    }
    if attacker.kappa < attacker.rho {
        out.push(format!(
            "attacker.kappa = {} is less than attacker.rho = {}; the paper assumes kappa >= rho",
            attacker.kappa, attacker.rho
        ));
    }
    if defender.kappa < defender.rho {
        out.push(format!(
            "defender.kappa = {} is less than defender.rho = {}; the paper assumes kappa >= rho",
            defender.kappa, defender.rho
        ));
    }
    if let (Some(window), Some(steps)) = (v.count("game.cluster_window"), v.count("game.steps")) {
        if v.given("game.cluster_window") && window > steps {
            out.push(format!(
                "game.cluster_window = {window} is more than game.steps = {steps}; the window covers the whole run"
            ));
        }
    }
    if v.real("game.a") == Some(0.0) && v.real("game.b") == Some(0.0) {
        out.push(
            "game.a = 0 and game.b = 0; every utility is zero, so only the tie-break decides the moves".to_string(),
        );
    }
    out
}
